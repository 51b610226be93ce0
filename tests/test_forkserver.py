"""The fork server (``dustysph.forkserver``): a step it serves is the process it replaces.

A served step writes the bytes a fresh process writes, exits with its status, writes its streams to the
same files; a step whose start-up environment differs from the server's, or with no server, runs as its
own process; a stopped client stops its step; the package's modules read no file as they are imported (so
the server's imports hide nothing from a step's record of what it read).
"""

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from dustysph import forkserver

ROOT = Path(__file__).resolve().parents[1]
CLIENT = ROOT / "src" / "dustysph" / "forkserver.py"
pytestmark = pytest.mark.skipif(not os.path.exists("/proc/self/environ"), reason="the fork server needs Linux")

PROBE = textwrap.dedent("""
    import os, sys, time
    print("argv", sys.argv[1:], "parent", os.getppid(), "omp", os.environ.get("OMP_NUM_THREADS"))
    print("to stderr", file=sys.stderr)
    if sys.argv[1:] == ["sleep"]:
        time.sleep(60)
    if sys.argv[1:] == ["raise"]:
        raise RuntimeError("the step failed")
    sys.exit(3)
""")


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """A server started in the project folder, as the Snakefile starts it: (process, socket, log)."""
    folder = tmp_path_factory.mktemp("fork")
    log = folder / "server.log"
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        proc, path = forkserver.start(folder, log=str(log))
    finally:
        os.chdir(cwd)
    deadline = time.monotonic() + 60
    while not os.path.exists(path):
        assert proc.poll() is None, log.read_text()
        assert time.monotonic() < deadline, "the server did not listen within a minute"
        time.sleep(0.1)
    yield proc, path, log
    forkserver.stop(proc)
    assert not os.path.exists(path)


def _client(args, socket_path, tmp_path, name, env_extra=None, wait=True):
    env = {**forkserver.job_environment(os.environ), **(env_extra or {})}
    if socket_path is None:
        env.pop(forkserver.ENV_SOCKET, None)
    else:
        env[forkserver.ENV_SOCKET] = socket_path
    with open(tmp_path / f"{name}.out", "w") as out, open(tmp_path / f"{name}.err", "w") as err:
        proc = subprocess.Popen([sys.executable, "-I", str(CLIENT), *args], cwd=ROOT, env=env, stdout=out, stderr=err)
    if not wait:
        return proc
    rc = proc.wait(timeout=120)
    return rc, (tmp_path / f"{name}.out").read_text(), (tmp_path / f"{name}.err").read_text()


@pytest.fixture
def probe(tmp_path):
    p = tmp_path / "probe.py"
    p.write_text(PROBE)
    return str(p)


def test_a_served_step_is_a_child_of_the_server_with_its_status_and_streams(server, probe, tmp_path):
    proc, path, _ = server
    rc, out, err = _client([probe, "a b", "c"], path, tmp_path, "served")
    assert rc == 3
    assert out.strip() == f"argv ['a b', 'c'] parent {proc.pid} omp 1"
    assert err.strip() == "to stderr"


def test_a_served_step_that_raises_exits_1_with_its_traceback(server, probe, tmp_path):
    proc, path, _ = server
    rc, out, err = _client([probe, "raise"], path, tmp_path, "raised")
    assert rc == 1 and f"parent {proc.pid} " in out
    assert "Traceback (most recent call last)" in err and err.strip().endswith("RuntimeError: the step failed")


def test_another_start_up_environment_runs_as_its_own_process(server, probe, tmp_path):
    proc, path, log = server
    rc, out, err = _client([probe], path, tmp_path, "refused", env_extra={"OMP_NUM_THREADS": "2"})
    assert rc == 3 and err.strip() == "to stderr"
    assert f"parent {proc.pid} " not in out and out.strip().endswith("omp 2")
    assert "another start-up environment: OMP_NUM_THREADS='2' (the server's '1')" in log.read_text()


def test_the_compiled_ahead_modules_turned_off_run_as_their_own_process(server, probe, tmp_path):
    """The server's processes load the compiled-ahead loops (dustysph.ahead); a step that turns them off
    must not be served by it."""
    proc, path, log = server
    rc, out, err = _client([probe], path, tmp_path, "refused-ahead", env_extra={"DUSTYSPH_AHEAD": "0"})
    assert rc == 3 and err.strip() == "to stderr" and f"parent {proc.pid} " not in out
    assert "another start-up environment: DUSTYSPH_AHEAD='0' (the server's None)" in log.read_text()


def test_without_a_server_the_step_runs_as_its_own_process(probe, tmp_path):
    for name, socket_path in (("unset", None), ("gone", str(tmp_path / "no-such-socket"))):
        rc, out, err = _client([probe], socket_path, tmp_path, name)
        assert rc == 3 and out.startswith("argv []") and err.strip() == "to stderr"


def test_a_stopped_client_stops_its_step(server, probe, tmp_path):
    _, path, _ = server
    client = _client([probe, "sleep"], path, tmp_path, "stopped", wait=False)
    deadline = time.monotonic() + 30
    while "parent" not in (tmp_path / "stopped.out").read_text():
        assert time.monotonic() < deadline and client.poll() is None
        time.sleep(0.05)
    client.send_signal(signal.SIGTERM)
    assert client.wait(timeout=30) == 1
    assert "ended without an exit status" in (tmp_path / "stopped.err").read_text()


def test_a_changed_source_is_not_served(tmp_path):
    f = tmp_path / "module.py"
    f.write_text("x = 1\n")
    st = f.stat()
    files = {str(f): (st.st_mtime_ns, st.st_size)}
    request = {"cwd": "/here", "env": {"OMP_NUM_THREADS": "1", "PATH": "/a"}}
    startup = {"OMP_NUM_THREADS": "1"}
    assert forkserver._refusal(request, startup, files, "/here") == ""
    assert forkserver._refusal(request, startup, files, "/elsewhere") == "another working directory"
    f.write_text("x = 22\n")
    assert forkserver._refusal(request, startup, files, "/here").endswith("changed")


def test_a_served_study_writes_the_bytes_of_its_own_process(server, tmp_path):
    """The two streams' study, served and as its own process: the same metrics, tables and digests."""
    _, path, log = server
    seen = len(log.read_text())
    outs = {}
    for name, socket_path in (("served", path), ("own", None)):
        out = tmp_path / name
        rc, _, err = _client(["dustysph.studies", "measure", "--declaration", "workflow/studies/two_streams.yaml",
                              "--out", str(out)], socket_path, tmp_path, name)
        assert rc == 0, err
        outs[name] = {p.relative_to(out): p.read_bytes() for p in sorted(out.rglob("*")) if p.is_file()}
    assert "not serving" not in log.read_text()[seen:]
    assert outs["served"].keys() == outs["own"].keys() and len(outs["own"]) >= 3
    assert outs["served"] == outs["own"]


def test_a_served_module_of_the_package_writes_what_its_own_process_writes(server, tmp_path):
    """``python -m dustysph.claims``, a module the server imported already: served, no runpy warning that the
    module was in sys.modules (its own process writes none), the same streams and status."""
    _, path, _ = server
    got = {name: _client(["dustysph.claims", "--help"], socket_path, tmp_path, name)
           for name, socket_path in (("served", path), ("own", None))}
    assert got["served"] == got["own"] and got["own"][0] == 0 and got["own"][2] == ""


def test_the_package_reads_no_file_as_it_is_imported():
    """What the server imports for a step opens no file of the project but code: a step's record of the files
    it read (dustysph.records) starts in its main, and would miss one."""
    code = textwrap.dedent(f"""
        import sys
        opened = []
        sys.addaudithook(lambda ev, args: opened.append(args[0]) if ev == "open" and isinstance(args[0], str) else None)
        from dustysph import forkserver
        forkserver.preload()
        root = {str(ROOT)!r}
        bad = sorted({{p for p in opened if p.startswith(root) and not p.endswith((".py", ".pyc"))
                       and "__pycache__" not in p}})
        print(bad)
    """)
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120,
                         check=False)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"
