"""The workflow's steps started from one interpreter that has imported the libraries already (a fork server).

Every step of the workflow is a Python process that imports numpy, scipy, pandas, numba, matplotlib and the
package, and initialises numba's compiler, before it computes anything: measured from clean, about 1.3 s of
one core a step (1.0 s of imports, 0.3 s of numba's registries and the scipy.linalg they load), about 100 of
the 530 CPU seconds of the workflow's 86 steps. So the Snakefile starts a server (``serve``) before the first
job; it imports all of that once and waits on a Unix socket. A step's command line runs this file as a
script, ``python -I forkserver.py <module> <args>`` (or ``<script.py> <args>``), a client of a few milliseconds
that hands the server its arguments, working directory, environment and standard streams (the log), and
waits: the server forks, and the child runs ``python -m <module> <args>`` as that process would (``runpy``,
``__name__ == "__main__"``), writing to the same log; the client exits with the child's status and passes on
the signals it gets (Snakemake stopping a job), so to Snakemake the step is the same process as before.

What the child computes is what a fresh process computes, so the same inputs give the same bytes; these
make that so:

* the child is served only where nothing the libraries read when they load differs: the environment
  variables of ``STARTUP_PREFIXES`` and ``STARTUP_NAMES`` (thread counts, numpy's, numba's and matplotlib's
  settings, the compiled-ahead modules' (``dustysph.ahead``), ``PYTHONPATH``, ``HOME``, the locale) and the working directory (``sys.path[0]`` of ``python -m``)
  are the server's, and no module of the package the server imported has changed on disk since; otherwise,
  or with no server, the client runs the step itself, as before (``os.execv``: ``python -m <module> <args>``);
* the environment changes the package makes when it is imported (``dustysph.threads``: one BLAS thread) are
  made in the child's environment too, as the import would have made them;
* the server has started no thread (checked: a fork copies only the forking thread) and computes nothing;
  the package's modules read no file when they are imported (checked by a test), so a step's record of the
  files it read (``records.start_tracing``, from its ``main``) is the same as a fresh process's.

A step served this way does not own the time it took to import: its ``usage:`` line (``records``) counts
from the fork, and its peak resident memory counts the pages it shares with the server (a served
two-stream study: 185 MB, 207 MB as its own process). The timing studies (``exclusive`` declarations) are
not served: their benchmark records the process Snakemake started. On a cluster the jobs run elsewhere and
find no server: they run as before.

This file is also the client, run by its path with ``python -I`` (no site packages, no ``PYTHON*``
variables, not the package): it imports the standard library only.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import struct
import sys

ENV_SOCKET = "DUSTYSPH_FORKSERVER"  # the server's socket, in the environment the workflow's jobs inherit
# What the libraries read as they load (thread counts, numba's and matplotlib's configuration, the module
# path, the home and temporary folders, the locale): a step is served only where these are the server's.
STARTUP_PREFIXES = ("PYTHON", "NPY_", "OMP_", "OPENBLAS_", "MKL_", "BLIS_", "GOTO_", "VECLIB_", "NUMEXPR_", "NUMBA_",
                    "KMP_", "GOMP_", "MPL", "LD_", "XDG_", "LC_", "DUSTYSPH_AHEAD")
STARTUP_NAMES = ("HOME", "LANG", "LANGUAGE", "TMPDIR", "TEMPDIR", "TEMP", "TMP", "TZ")
# The libraries the server imports (besides the package's every module): those of the workflow's steps.
PRELOAD = ("numpy", "scipy", "scipy.linalg", "scipy.sparse", "scipy.sparse.linalg", "scipy.optimize",
           "scipy.special", "scipy.integrate", "scipy.interpolate", "scipy.stats", "pandas", "yaml", "jsonschema",
           "jinja2", "numba", "matplotlib", "matplotlib.pyplot")
# What Snakemake sets in the environment of a job of ``threads: 1`` (snakemake.shell): the thread counts, and
# the temporary folder (its ``tmpdir`` resource, by default the system's): the server starts with them, as the
# steps it serves do.
ONE_THREAD = {k: "1" for k in ("OMP_NUM_THREADS", "GOTO_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                               "VECLIB_MAXIMUM_THREADS", "NUMEXPR_NUM_THREADS")}
TMPDIR_VARIABLES = ("TMPDIR", "TMP", "TEMPDIR", "TEMP")
_HEADER = struct.Struct("!I")  # a request: its length, then its JSON
FORWARDED = (signal.SIGTERM, signal.SIGINT, signal.SIGHUP, signal.SIGQUIT)  # what the client passes on to its step


def job_environment(env) -> dict[str, str]:
    """``env`` as Snakemake gives it to a one-thread job with the default temporary folder."""
    import tempfile

    return {**env, **ONE_THREAD, **{k: tempfile.gettempdir() for k in TMPDIR_VARIABLES}}


def startup_environment(env) -> dict[str, str]:
    """The variables of ``env`` the libraries read as they load (``STARTUP_PREFIXES``, ``STARTUP_NAMES``)."""
    return {k: v for k, v in env.items() if k in STARTUP_NAMES or k.startswith(STARTUP_PREFIXES)}


# ------------------------------------------------------------------------------------------- the client

def _recv_exact(conn: socket.socket, n: int) -> bytes:
    data = b""
    while len(data) < n:
        chunk = conn.recv(n - len(data))
        if not chunk:
            raise EOFError
        data += chunk
    return data


def run(argv: list[str]) -> int:
    """``python -m argv[0] argv[1:]`` (``python argv[0] ...`` for a ``.py`` script) in a child of the server, or
    in this process where none serves it."""
    path = os.environ.get(ENV_SOCKET)
    conn = None
    if path:
        try:
            conn = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            conn.connect(path)
            request = json.dumps({"argv": argv, "cwd": os.getcwd(), "env": dict(os.environ)}).encode()
            socket.send_fds(conn, [_HEADER.pack(len(request)) + request], [0, 1, 2])
            answer = _recv_exact(conn, 1)
        except (OSError, EOFError):
            answer = b"R"
        if answer == b"P":
            return _wait(conn)
        conn.close()
    # no server, or not one for this process: the step as it ran before
    os.execv(sys.executable, [sys.executable, *_command(argv)])


def _command(argv: list[str]) -> list[str]:
    """The interpreter's arguments for the step: ``-m module args`` or ``script.py args``."""
    return argv if argv[0].endswith(".py") else ["-m", *argv]


def _wait(conn: socket.socket) -> int:
    """The served child's exit status; a signal this process gets (a job stopped) is passed on to it, also one
    that came before the child's pid did."""
    child = {"pid": None, "pending": []}

    def forward(signum, _frame):
        if child["pid"] is None:
            child["pending"].append(signum)
            return
        try:
            os.kill(child["pid"], signum)
        except ProcessLookupError:
            pass

    for s in FORWARDED:
        signal.signal(s, forward)
    try:
        (child["pid"],) = struct.unpack("!q", _recv_exact(conn, 8))
    except EOFError:
        print("error: the fork server ended before it started the step", file=sys.stderr)
        return 1
    for signum in child["pending"]:
        forward(signum, None)
    try:
        (status,) = struct.unpack("!i", _recv_exact(conn, 4))
    except EOFError:  # killed before it could say (a signal, the memory's limit)
        print(f"error: the step (process {child['pid']}) ended without an exit status", file=sys.stderr)
        return 1
    return status


# ------------------------------------------------------------------------------------------- the server

def _package_files() -> dict[str, tuple[int, int]]:
    """(mtime, size) of the source of every module of the package imported here."""
    root = os.path.dirname(os.path.abspath(__file__))
    out = {}
    for mod in list(sys.modules.values()):
        f = getattr(mod, "__file__", None)
        if f and os.path.abspath(f).startswith(root + os.sep):
            st = os.stat(f)
            out[f] = (st.st_mtime_ns, st.st_size)
    return out


def _initial_environment() -> dict[str, str] | None:
    """The environment this process started with (``/proc/self/environ``: before the package's import set
    its thread counts in ``os.environ``), or None where the system does not show it."""
    try:
        with open("/proc/self/environ", "rb") as f:
            raw = f.read()
    except OSError:
        return None
    pairs = (item.split(b"=", 1) for item in raw.split(b"\0") if b"=" in item)
    return {os.fsdecode(k): os.fsdecode(v) for k, v in pairs}


def _threads() -> int:
    try:
        return len(os.listdir("/proc/self/task"))
    except OSError:
        import threading

        return threading.active_count()


def preload() -> None:
    """Import the libraries and every module of the package (not their ``__main__``), and initialise numba's
    compiler (its registries, which load scipy.linalg): what every step would do first."""
    import importlib
    import pkgutil

    import dustysph

    for name in PRELOAD:
        try:
            importlib.import_module(name)
        except ImportError:  # (numba is optional)
            pass
    for info in pkgutil.walk_packages(dustysph.__path__, "dustysph."):
        if not info.name.endswith(".__main__"):
            importlib.import_module(info.name)
    if "numba" in sys.modules:
        numba = sys.modules["numba"]
        numba.njit(lambda x: x + 1)(1)  # (not cached: it only loads the compiler's registries)


def serve(path: str) -> int:
    """Preload, then serve the steps that connect to ``path`` until the parent process ends, the socket is removed,
    or a SIGTERM."""
    parent = os.getppid()
    before = _initial_environment()
    if before is None:
        print("fork server: no /proc/self/environ, serving nothing", file=sys.stderr)
        return 0
    preload()
    after = dict(os.environ)
    changes = {k: v for k, v in after.items() if before.get(k) != v}  # what importing the package set
    removed = [k for k in before if k not in after]
    startup = startup_environment(before)
    files = _package_files()
    cwd = os.getcwd()
    if _threads() != 1:  # a fork copies one thread: nothing may run in another (the clients run their steps)
        print(f"fork server: {_threads()} threads after the imports, serving nothing", file=sys.stderr)
        return 0
    signal.signal(signal.SIGCHLD, signal.SIG_IGN)  # the children are reaped by the kernel
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    tmp = f"{path}.{os.getpid()}"
    listener.bind(tmp)
    listener.listen(16)
    os.replace(tmp, path)  # (clients see a socket that accepts, or none)
    listener.settimeout(1.0)
    try:
        while os.getppid() == parent and os.path.exists(path):  # (its starter gone, or its socket removed)
            try:
                conn, _ = listener.accept()
            except TimeoutError:
                continue
            conn.settimeout(None)
            try:
                _handle(conn, listener, startup, files, cwd, changes, removed)
            except (OSError, EOFError, ValueError):
                pass
            finally:
                conn.close()
    finally:
        try:
            os.unlink(path)
        except OSError:
            pass
    return 0


def _refusal(request: dict, startup: dict, files: dict, cwd: str) -> str:
    if request["cwd"] != cwd:
        return "another working directory"
    theirs = startup_environment(request["env"])
    if theirs != startup:
        differ = sorted(k for k in theirs.keys() | startup.keys() if theirs.get(k) != startup.get(k))
        return "another start-up environment: " + ", ".join(
            f"{k}={theirs.get(k)!r} (the server's {startup.get(k)!r})" for k in differ[:3])
    for f, stamp in files.items():
        try:
            st = os.stat(f)
        except OSError:
            return f"{f} is gone"
        if (st.st_mtime_ns, st.st_size) != stamp:
            return f"{f} changed"
    return ""


def _handle(conn, listener, startup, files, cwd, changes, removed) -> None:
    data, fds, _flags, _addr = socket.recv_fds(conn, 1 << 16, 3)
    try:
        if len(data) < _HEADER.size or len(fds) != 3:
            raise ValueError("a malformed request")
        (size,) = _HEADER.unpack(data[:_HEADER.size])
        body = data[_HEADER.size:]
        if len(body) < size:
            body += _recv_exact(conn, size - len(body))
        request = json.loads(body)
        why = _refusal(request, startup, files, cwd)
        if why:
            print(f"fork server: not serving {' '.join(request['argv'])}: {why}", file=sys.stderr, flush=True)
            conn.sendall(b"R")
            return
        pid = os.fork()
        if pid == 0:
            listener.close()
            _child(conn, fds, request, changes, removed)  # never returns
    finally:
        for fd in fds:
            os.close(fd)


def _child(conn, fds, request, changes, removed) -> None:
    """Become the step: its streams, folder, environment and arguments; run its module; report its status."""
    status = 1
    try:
        for s in (signal.SIGCHLD, *FORWARDED):
            signal.signal(s, signal.SIG_DFL)
        conn.sendall(b"P" + struct.pack("!q", os.getpid()))
        sys.stdout.flush()
        sys.stderr.flush()
        for target, fd in enumerate(fds):
            os.dup2(fd, target)
        for fd in fds:
            if fd > 2:
                os.close(fd)
        os.chdir(request["cwd"])
        env = {k: v for k, v in request["env"].items() if k not in removed}
        env.update(changes)
        os.environ.clear()
        os.environ.update(env)
        status = _run_module(request["argv"], conn)
    finally:
        _report(conn, status)


def _report(conn, status: int) -> None:
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            pass
    try:
        conn.sendall(struct.pack("!i", status))
    except OSError:
        pass
    os._exit(status)


def _run_module(argv: list[str], conn) -> int:
    """``python -m argv[0] argv[1:]`` (or ``python argv[0] argv[1:]`` for a script): its status (``SystemExit``'s,
    ``process.exit_now``'s, 1 on an exception)."""
    import runpy
    import traceback
    import warnings

    from dustysph import process

    process.exit_now = lambda code: _report(conn, 0 if code is None else int(code))
    sys.argv = [argv[0], *argv[1:]]
    try:
        if argv[0].endswith(".py"):  # (as `python script.py`: its folder first on the path)
            sys.path[0] = os.path.dirname(os.path.abspath(argv[0]))
            runpy.run_path(argv[0], run_name="__main__")
        else:
            # (the server imported the module already, a fresh ``python -m`` has not: runpy's warning of it is not
            # the step's, and a fresh process would not write it to the log)
            warnings.filterwarnings("ignore", message=r"'[\w.]+' found in sys\.modules after import of package",
                                    category=RuntimeWarning, module="runpy")
            runpy.run_module(argv[0], run_name="__main__", alter_sys=True)
        status = 0
    except SystemExit as e:
        status = e.code if isinstance(e.code, int) else 0 if e.code is None else 1
        if not isinstance(e.code, (int, type(None))):
            print(e.code, file=sys.stderr)
    except BaseException:  # noqa: BLE001 (anything uncaught: reported as the interpreter reports it)
        traceback.print_exc()
        return 1
    import atexit

    atexit._run_exitfuncs()  # (the interpreter's exit runs them)
    return status


def start(folder, env=None, log=None) -> tuple[object, str]:
    """Start a server (``python -m dustysph.forkserver serve``) on a socket in ``folder``, in the environment
    ``env`` (this process's) as Snakemake gives it to a one-thread job (:func:`job_environment`); returns the process
    and the socket's path, which the caller puts in the environment of its jobs (``ENV_SOCKET``). Its messages
    (each step it would not serve, and why) go to ``log`` (``folder``/server.log). The jobs that start before it
    listens (it takes a few seconds to import) run as before."""
    import subprocess

    path = os.path.join(str(folder), "socket")
    env = job_environment(os.environ if env is None else env)
    env.pop(ENV_SOCKET, None)
    with open(log or os.path.join(str(folder), "server.log"), "ab") as out:
        proc = subprocess.Popen([sys.executable, "-m", "dustysph.forkserver", "serve", path],
                                stdin=subprocess.DEVNULL, stdout=out, stderr=out, env=env)
    return proc, path


def stop(proc) -> None:
    """End a server ``start`` started (its socket goes with it)."""
    import subprocess

    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()


_SERVER: list = []  # (process, folder) of the server start_for_jobs started


def start_for_jobs(log) -> bool:
    """Start a server for the jobs this process starts from now on (its socket in a new temporary folder, named
    in ``os.environ[ENV_SOCKET]``, its messages appended to ``log``); False where none can serve here (not
    Linux) or ``DUSTYSPH_NO_FORK_SERVER`` is set. Ended by :func:`stop_for_jobs` (or at this process's exit)."""
    import atexit
    import tempfile

    if _SERVER or os.environ.get("DUSTYSPH_NO_FORK_SERVER") or not os.path.exists("/proc/self/environ"):
        return False
    folder = tempfile.mkdtemp(prefix="dustysph-steps-")
    proc, path = start(folder, log=log)
    _SERVER.append((proc, folder))
    os.environ[ENV_SOCKET] = path
    atexit.register(stop_for_jobs)
    return True


def stop_for_jobs() -> None:
    """End the server of :func:`start_for_jobs` and remove its folder."""
    import shutil

    os.environ.pop(ENV_SOCKET, None)
    while _SERVER:
        proc, folder = _SERVER.pop()
        stop(proc)
        shutil.rmtree(folder, ignore_errors=True)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) == 2 and argv[0] == "serve":
        return serve(argv[1])
    if not argv:
        print("usage: python -I forkserver.py MODULE [ARGS...] | python -m dustysph.forkserver serve SOCKET",
              file=sys.stderr)
        return 2
    return run(argv)


if __name__ == "__main__":
    sys.exit(main())
