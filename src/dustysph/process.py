"""How a workflow step's process starts and ends: its package's bytecode compiled once for every step
(:func:`compile_package`), and at once, once its work is done and its outputs are written (:func:`exit_now`).

Every step imports 30-60 of the package's modules. Where ``PYTHONDONTWRITEBYTECODE`` is set (as in this
project's CI environment) Python never writes their ``__pycache__/*.pyc`` and compiles each module's source
again in every step: measured on the workflow from clean, about 0.15 s a step, 13 CPU seconds over its 86
steps. A regular (non-editable) install compiles them when it installs; an editable one does not, so the
workflow compiles them before its first job (the Snakefile's ``onstart``) and the tests before they start.
Python reads a ``.pyc`` only while its source's size and time stamp match, so an edited module is compiled
from its source again until the next compilation.

After its last output a step's Python process spent 0.2-0.4 s in the interpreter's teardown (freeing the
objects of every module it imported: numba's, llvmlite's, scipy's, matplotlib's), which no output depends
on: measured on the workflow from clean, 25 CPU seconds over its 86 steps, about 12 s of its wall time on two
cores (a step's ``usage:`` line against Snakemake's record of its start and end). Every file a step writes
is complete and closed before it returns (``io.atomic_write_bytes``; the C reference's temporary directory
is removed by ``bench``), so :func:`exit_now` flushes the two streams its log gets and leaves without the
teardown. A step that fails with an exception takes the ordinary way out (the traceback, then the teardown).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import NoReturn


def compile_package() -> None:
    """Write the bytecode of every module of the package that lacks it or whose source changed since
    (``compileall``; the bytecode of the others is left as it is)."""
    import compileall

    compileall.compile_dir(Path(__file__).resolve().parent, quiet=2)


def exit_now(code: int | None) -> NoReturn:
    """Leave the process with ``code`` (None: 0, as ``SystemExit``), its stdout and stderr flushed, without
    the interpreter's teardown (``os._exit``)."""
    status = 0 if code is None else int(code)
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (AttributeError, OSError, ValueError):  # closed or replaced: nothing left to flush
            pass
    os._exit(status)
