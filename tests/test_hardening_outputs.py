"""Clean faults and one run per output folder (issue 10, items 5, 6, 7, 9): write failures are one
``error:`` line and leave nothing half-written; the output folder is opened once, written relative to
its descriptor without following links, and locked; SIGTERM and interrupts leave neither this run's
nor the previous run's outputs; summary.json is strict JSON.
"""

from __future__ import annotations

import errno
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest

from dustysph import io, runner
from dustysph.paths import CASES

from test_hardening_atomic import LONG_OUT, long_argv, project_with_cases

CASE = str(CASES / "single_dust.yaml")


def one_error_line(rc, err, starts):
    assert rc == 2, err
    assert err.count("\n") == 1 and err.startswith(starts), err


@pytest.fixture
def previous_run(tmp_path, monkeypatch, cli_main):
    """A working directory holding a finished run in out/."""
    monkeypatch.chdir(tmp_path)
    rc, _, err = cli_main(["run", CASE, "--out", "out", "--no-progress", "--set", "time.steps=2"])
    assert rc == 0 and runner.finished(tmp_path / "out"), err
    return tmp_path / "out"


# -- write-time faults: one line, exit 2, nothing half-written --------------------------------------


@pytest.mark.parametrize("failing", ["particles.csv", "summary.json"])
def test_a_full_disk_is_one_line_and_leaves_nothing(failing, previous_run, cli_main, monkeypatch):
    """ENOSPC while writing (before: a traceback after the whole computation, and a half-written run)."""
    real = io._write_all
    first = b"step," if failing == "particles.csv" else b"{"

    def full(fd, data):
        if bytes(data[:len(first)]) == first:
            real(fd, data[:100])  # part of it, then the disk is full
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return real(fd, data)

    monkeypatch.setattr(io, "_write_all", full)
    rc, out, err = cli_main(["run", CASE, "--out", "out", "--no-progress"])
    one_error_line(rc, err, f"error: --out: cannot write {failing} in {previous_run}: No space left on device")
    assert out == "" and os.listdir(previous_run) == []  # neither the new nor the previous outputs


def test_a_full_disk_during_the_write_itself_removes_the_temporary(tmp_path):
    """The atomic writer: a failing write() removes its temporary and names the target."""
    fd = os.open(tmp_path, os.O_RDONLY | os.O_DIRECTORY)
    real = io._write_all
    try:
        io._write_all = lambda f, data: (real(f, data[:10]), (_ for _ in ()).throw(OSError(errno.ENOSPC, "full")))
        with pytest.raises(OSError) as exc:
            io._replace_atomically(fd, "particles.csv", b"x" * 100)
    finally:
        io._write_all = real
        os.close(fd)
    assert exc.value.errno == errno.ENOSPC and exc.value.filename == "particles.csv"
    assert os.listdir(tmp_path) == []


def test_not_enough_free_space_is_refused_before_computing(tmp_path, cli_main, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(io, "free_bytes", lambda path: 1000)
    monkeypatch.setattr(runner, "simulate", lambda *a, **k: pytest.fail("simulate() was called"))
    rc, _, err = cli_main(["run", CASE, "--out", "out", "--no-progress"])
    one_error_line(rc, err, "error: --out: particles.csv (and the frames kept on disk until it is written) needs at least")
    assert not (tmp_path / "out").exists()


# -- interrupted runs ----------------------------------------------------------------------------------


def test_an_interrupted_run_leaves_no_previous_particles(previous_run, cli_main, monkeypatch):
    """Before, the previous run's particles.csv stayed behind an interrupted rerun."""
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(runner, "simulate", interrupted)
    rc, _, err = cli_main(["run", CASE, "--out", "out"])
    assert rc == 130 and err == "error: interrupted\n"
    assert os.listdir(previous_run) == []


def test_a_run_that_fails_removes_the_directories_it_created(tmp_path, cli_main, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(runner, "simulate", lambda *a, **k: (_ for _ in ()).throw(KeyboardInterrupt))
    rc, _, _ = cli_main(["run", CASE, "--out", "a/b/c", "--no-progress"])
    assert rc == 130 and list(tmp_path.iterdir()) == []


def test_sigterm_is_a_clean_exit(tmp_path):
    """SIGTERM midway: exit 143, one line, no outputs (before: no handler, killed where it stood)."""
    proj = project_with_cases(tmp_path / "proj")
    out = proj / LONG_OUT
    out.mkdir(parents=True)
    (out / "particles.csv").write_text("the previous run's\n")
    proc = subprocess.Popen([sys.executable, "-m", "dustysph", *long_argv()], cwd=proj,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t_end = time.monotonic() + 60
    while (out / "particles.csv").exists() and time.monotonic() < t_end:  # validated, invalidated: stepping
        assert proc.poll() is None
        time.sleep(0.005)
    time.sleep(0.2)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143, err
    assert err == "error: terminated (SIGTERM); nothing was kept\n"
    assert os.listdir(out) == []


# -- one run per folder ----------------------------------------------------------------------------------


def held_by_another(directory) -> bool:
    """Whether another process holds the lock of ``directory`` (False if it does not exist yet)."""
    import fcntl

    try:
        fd = os.open(directory, os.O_RDONLY | os.O_DIRECTORY)
    except FileNotFoundError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return True
    finally:
        os.close(fd)  # closing releases a lock taken here
    return False


def test_two_runs_into_one_folder_at_once(tmp_path, cli_main, monkeypatch):
    """The second run is refused while the first holds the folder, and the first finishes untouched.

    Before, one run's clean-up deleted the other's temporary file (a traceback), or a finished run was
    silently overwritten.  The first run is a real process; the second runs in this interpreter, so
    that it starts within milliseconds.
    """
    proj = project_with_cases(tmp_path / "proj")
    out = proj / LONG_OUT
    first = subprocess.Popen([sys.executable, "-m", "dustysph", *long_argv()], cwd=proj,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t_end = time.monotonic() + 60
    while not held_by_another(out) and time.monotonic() < t_end:
        assert first.poll() is None
        time.sleep(0.002)
    monkeypatch.chdir(proj)
    rc, _, err = cli_main(long_argv())
    assert first.poll() is None, "the first run finished before the second was refused: no overlap tested"
    assert rc == 2 and err == (f"error: --out: {out} is in use by another dustysph run; wait for it to finish "
                               "or choose another --out\n")
    _, err = first.communicate(timeout=120)
    assert first.returncode == 0, err
    assert runner.finished(out) and sorted(os.listdir(out)) == ["particles.csv", "summary.json"]


# -- the folder is opened once, and links are not followed -------------------------------------------------


def _swap_mid_run(monkeypatch, swap):
    real = runner.simulate

    def simulate(*args, **kwargs):
        swap()
        return real(*args, **kwargs)

    monkeypatch.setattr(runner, "simulate", simulate)


def test_a_link_swapped_in_mid_run_is_not_followed(tmp_path, cli_main, monkeypatch):
    """The folder is renamed and a link to elsewhere put in its place while the run computes: the outputs
    still go to the folder that was checked and opened (before, they followed the link)."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "elsewhere").mkdir()
    (tmp_path / "out").mkdir()

    def swap():
        (tmp_path / "out").rename(tmp_path / "moved")
        (tmp_path / "out").symlink_to(tmp_path / "elsewhere")

    _swap_mid_run(monkeypatch, swap)
    rc, _, err = cli_main(["run", CASE, "--out", "out", "--no-progress"])
    assert rc == 0, err
    assert os.listdir(tmp_path / "elsewhere") == []
    assert runner.finished(tmp_path / "moved")


def test_a_folder_removed_mid_run_is_not_recreated(tmp_path, cli_main, monkeypatch):
    """Before, every write ran mkdir(parents=True) and recreated whatever path had gone."""
    monkeypatch.chdir(tmp_path)
    _swap_mid_run(monkeypatch, lambda: shutil.rmtree(tmp_path / "results"))
    rc, _, err = cli_main(["run", CASE, "--out", "results/mine", "--no-progress"])
    one_error_line(rc, err, "error: --out: cannot write particles.csv in ")
    assert not (tmp_path / "results").exists()


def test_opening_stops_at_a_component_that_became_a_link(tmp_path):
    (tmp_path / "a").mkdir()
    target = io.check_out_dir("a/b", cwd=tmp_path)
    (tmp_path / "a").rename(tmp_path / "a0")
    (tmp_path / "a").symlink_to(tmp_path / "a0")
    with pytest.raises(OSError):
        io.OutputDir.open(target)
    assert os.listdir(tmp_path / "a0") == []


def test_at_most_max_new_dirs_are_created(tmp_path):
    deep = tmp_path.joinpath(*["d"] * (io.MAX_NEW_DIRS + 1))
    with pytest.raises(OSError):
        io.OutputDir.open(deep)
    assert os.listdir(tmp_path) == []
    with io.OutputDir.open(deep.parent) as od:
        od.write_bytes("f", b"x")
    assert (deep.parent / "f").read_bytes() == b"x"


# -- strict JSON ------------------------------------------------------------------------------------------------


def strict(text: str):
    def refuse(name):
        raise ValueError(f"{name} in JSON")

    return json.loads(text, parse_constant=refuse)


def test_summary_is_strict_json_with_reasons(tmp_path, cli_main, monkeypatch):
    """A wave run too short to fit a speed: NaN in summary.json before (strict parsers refuse it)."""
    monkeypatch.chdir(tmp_path)
    rc, _, err = cli_main(["run", str(CASES / "waves.yaml"), "--out", "out", "--no-progress",
                           "--set", "time.t_end=", "--set", "time.steps=2"])
    assert rc == 0, err
    fom = strict((tmp_path / "out" / "summary.json").read_text())["figures_of_merit"]
    assert fom["pulse_speed"] is None  # the fit refuses (scenes.waves.fit_refusal) and says why
    assert fom["pulse_speed__unmeasured"].startswith("only 0 frames with both half-pulses inside the fit window")
    assert fom["rel_error_vs_infinite_drag"] is None and fom["rel_error_vs_infinite_drag__unmeasured"]


def test_json_safe():
    obj = {"a": float("nan"), "b": [1.0, float("inf"), 2.0], "c": {"d": -float("inf")}, "e": 1.5,
           "f": float("nan"), "f__unmeasured": "the producer's own reason"}
    out = io.json_safe(obj)
    assert out == {"a": None, "a__unmeasured": "not finite (nan)", "b": [1.0, None, 2.0],
                   "b__unmeasured": "1 of 3 entries not finite (at 1), written as null",
                   "c": {"d": None, "d__unmeasured": "not finite (-inf)"}, "e": 1.5,
                   "f": None, "f__unmeasured": "the producer's own reason"}
    strict(io.canonical_json(out))
    with pytest.raises(ValueError):
        io.canonical_json({"x": float("nan")})


# -- determinism of claims.csv's lambda_max ------------------------------------------------------------------


def test_lambda_max_is_deterministic():
    """ARPACK's random start made lambda_max differ at 1e-14 between calls, and so claims.csv's bytes."""
    from dustysph.studies.two_streams import lambda_max

    first = [lambda_max(CASES / "two_streams.yaml", K) for K in (10, 1000)]
    again = [lambda_max(CASES / "two_streams.yaml", K) for K in (10, 1000)]
    assert [x.hex() for x in first] == [x.hex() for x in again]


def test_rounding_of_t_end_over_dt_is_half_up():
    """t_end / dt = 2.5 gives 3 steps (round() gave 2: halves to even), and the limits count the same."""
    from dustysph.config import Limits, load_case, step_count

    assert [step_count(t, 1.0) for t in (2.5, 3.5, 2.4999, 0.5, 0.0)] == [3, 4, 2, 1, 0]
    case = load_case(CASES / "two_streams.yaml", {"time.steps": None, "time.t_end": 1.25, "time.dt": 0.5})
    setup = runner.prepare(case)
    assert setup.steps == 3
    with pytest.raises(Exception, match="steps = 3"):
        Limits(steps=2).check_document(case.doc)
    _, result = runner.simulate(case, setup, progress=False)
    summ = runner.summary(case, setup, result)
    assert summ["t_final"] == 1.5 and summ["steps"] == 3


def test_reruns_stay_byte_identical(tmp_path, cli_main, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for out in ("a", "b"):
        rc, _, err = cli_main(["run", str(CASES / "two_streams.yaml"), "--out", out, "--no-progress"])
        assert rc == 0, err
    for name in runner.OUTPUTS:
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
    assert "wall_time" not in json.loads((tmp_path / "a" / "summary.json").read_text())
