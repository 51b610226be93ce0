"""Many `snakemake` command lines in one interpreter: the tests' dry runs without a start-up each.

A Snakemake process spends about 2.5 CPU-s before it reads the Snakefile (its imports and its plugin
registry, numba and scipy through the project's package); the suite's twenty-odd dry runs paid it
twenty-odd times. A :class:`Session` starts one interpreter in a project folder and hands it command
lines one at a time; each still goes through Snakemake's command-line entry point
(``snakemake.cli.main``) with its own ``sys.argv``, parses the Snakefile afresh (the configuration,
the case check, the rules) and builds its own DAG, and its exit status and what it wrote on file
descriptors 1 and 2 come back as ``subprocess.run(..., capture_output=True, text=True)`` returns
them. Between two command lines the working directory and the environment are put back as they were.

What a fresh process would see and a session does not: modules are imported once, so a cache a
module keeps of a file by its name (``dustysph.codebase``'s import graph of each source file) is
not read again after an edit of that file. The dry runs here run in projects whose files do not
change, or change by a comment line (tests/test_replanning.py), which changes no import.
"""

from __future__ import annotations

import json
import os
import select
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path


class Session:
    """One Snakemake interpreter in ``cwd`` (with ``env``), started at the first :meth:`run`."""

    def __init__(self, cwd, env: dict | None = None):
        self.cwd, self.env, self.proc = Path(cwd), env, None

    def run(self, *args: str, timeout: float = 120) -> subprocess.CompletedProcess:
        """``snakemake ARGS`` in the session's folder: (exit status, stdout, stderr), as subprocess.run."""
        argv = [str(a) for a in args]
        if self.proc is None or self.proc.poll() is not None:
            self.proc = subprocess.Popen([sys.executable, __file__], cwd=self.cwd, env=self.env, text=True,
                                         stdin=subprocess.PIPE, stdout=subprocess.PIPE)
        self.proc.stdin.write(json.dumps(argv) + "\n")
        self.proc.stdin.flush()
        t_end = time.monotonic() + timeout
        while not select.select([self.proc.stdout], [], [], max(0.0, t_end - time.monotonic()))[0]:
            if time.monotonic() >= t_end:
                self.close()
                raise subprocess.TimeoutExpired(["snakemake", *argv], timeout)
        line = self.proc.stdout.readline()
        if not line:  # the interpreter died (what it said went to the test's stderr)
            self.close()
            raise RuntimeError(f"the Snakemake session ended during: snakemake {' '.join(argv)}")
        got = json.loads(line)
        return subprocess.CompletedProcess(["snakemake", *argv], got["rc"], got["stdout"], got["stderr"])

    def close(self) -> None:
        if self.proc is not None:
            if self.proc.poll() is None:
                self.proc.stdin.close()
                try:
                    self.proc.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    self.proc.kill()
                    self.proc.wait()
            self.proc.stdout.close()
            self.proc = None


def _serve() -> None:
    """Read command lines (JSON lists, one a line) on stdin; answer each with one JSON line."""
    import snakemake.cli

    answers = os.fdopen(os.dup(1), "w")
    program = shutil.which("snakemake") or "snakemake"
    for line in sys.stdin:
        argv = json.loads(line)
        cwd, environ = os.getcwd(), dict(os.environ)
        with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
            saved = os.dup(1), os.dup(2)
            os.dup2(out.fileno(), 1)
            os.dup2(err.fileno(), 2)
            sys.argv = [program, *argv]
            try:
                snakemake.cli.main(argv)
                rc = 0
            except SystemExit as exc:  # main() ends with sys.exit; the Snakefile's errors exit 2
                rc = exc.code if isinstance(exc.code, int) else 0 if exc.code is None else 1
            except BaseException:  # noqa: BLE001  (as an uncaught exception ends a process: its traceback, status 1)
                import traceback

                traceback.print_exc()
                rc = 1
            finally:
                sys.stdout.flush()
                sys.stderr.flush()
                os.dup2(saved[0], 1)
                os.dup2(saved[1], 2)
                for fd in saved:
                    os.close(fd)
                os.chdir(cwd)
                os.environ.clear()
                os.environ.update(environ)
            out.seek(0)
            err.seek(0)
            answer = {"rc": rc, "stdout": out.read().decode(errors="replace"),
                      "stderr": err.read().decode(errors="replace")}
        answers.write(json.dumps(answer) + "\n")
        answers.flush()


if __name__ == "__main__":
    here = Path(__file__).resolve().parent  # the script's folder, first on sys.path: the tests' modules, not Snakemake's
    sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != here]
    _serve()
