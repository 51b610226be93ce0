"""``dustysph compile``: build the extension modules of ``dustysph.ahead`` (see there).

A module of its own, apart from ``dustysph.ahead``: it imports the modules whose loops it compiles,
and they import ``dustysph.ahead`` to install them.
"""

from __future__ import annotations

import importlib.machinery
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from . import (
    ahead,
    continuity,
    drag,
    kernel,
    pairs,
    pressure,
    reconstruction,
    runner,
    viscosity,
    walls,
)
from .ahead import DISABLE, EXPORTS, PARTS, digest, module_path, part_of, symbol
from .bench import find_compiler

MODULES = {m.__name__.rpartition(".")[2]: m for m in (continuity, drag, kernel, pairs, pressure, reconstruction, runner,
                                                        viscosity, walls)}


def exports_of(part: str) -> dict[str, dict[str, str]]:
    """The exports of ``EXPORTS`` in module ``part`` (``ahead.PARTS``)."""
    out = {}
    for module, functions in EXPORTS.items():
        for fn, signature in functions.items():
            if part_of(module, dispatcher_of(module, fn)) == part:
                out.setdefault(module, {})[fn] = signature
    return out


def dispatcher_of(module: str, fn: str):
    value = MODULES[module].__dict__[fn]
    return getattr(value, "dispatcher", value)  # (under its Ahead)


def build(part: str, path: Path | None = None) -> Path:
    """Compile the exports of module ``part`` into the extension module at ``path`` (default
    ``module_path(part)``), written in a temporary directory beside it and moved into place when complete."""
    from numba.core import compiler as numba_compiler
    from numba.pycc import CC
    from numba.pycc import compiler as pycc_compiler

    path = module_path(part) if path is None else Path(path)
    name = path.name[: -len(importlib.machinery.EXTENSION_SUFFIXES[0])]
    cc = CC(name)
    cc.verbose = False
    cc.target_cpu = "host"  # (the JIT's target; the digest names the CPU: ahead.host_cpu)
    for module, functions in exports_of(part).items():
        for fn, signature in functions.items():
            cc.export(symbol(module, fn), signature)(dispatcher_of(module, fn).py_func)

    class Flags(numba_compiler.Flags):  # pycc makes one Flags() for the module: the dispatchers' error model
        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            self.error_model = PARTS[part]

    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="dustysph-ahead-", dir=path.parent) as tmp:
        cc.output_dir = tmp
        saved, pycc_compiler.Flags = pycc_compiler.Flags, Flags
        try:
            cc.compile()
        finally:
            pycc_compiler.Flags = saved
        os.replace(Path(tmp) / path.name, path)
    return path


def prune(keep: list[Path]) -> list[Path]:
    """Remove the modules of other digests (stale after an edit) from the directory of ``keep``."""
    kept = {p.resolve() for p in keep}
    gone = sorted(p for p in keep[0].parent.glob("_ahead_*") if p.is_file() and p.resolve() not in kept)
    for p in gone:
        p.unlink()
    return gone


def _cmd_compile(args) -> int:
    try:
        import numba  # noqa: F401
    except ImportError:
        print('error: dustysph compile: needs numba (python -m pip install -e ".[fast]")', file=sys.stderr)
        return 2
    key = digest()
    paths = [module_path(part, key) for part in PARTS]
    if all(p.exists() for p in paths) and not args.force:
        print(f"dustysph compile: up to date ({', '.join(p.name for p in paths)})")
        return 0
    if find_compiler() is None:  # ($CC or gcc, as the benchmark's C reference loop; pycc links with gcc here)
        print("error: dustysph compile: needs a C compiler ($CC or gcc) to link the modules", file=sys.stderr)
        return 2
    t0 = time.perf_counter()
    env = {**os.environ, DISABLE: "0"}  # (built from the dispatchers themselves)
    jobs = [subprocess.Popen([sys.executable, "-m", "dustysph.ahead_build", part, str(p)], env=env,
                             stderr=subprocess.PIPE, text=True) for part, p in zip(PARTS, paths)]  # a process each
    failed = [(part, j.communicate()[1]) for part, j in zip(PARTS, jobs) if j.wait() != 0]
    if failed:
        for part, err in failed:
            last = (err.strip().splitlines() or ["(no output)"])[-1]
            print(f"error: dustysph compile: the {part} module failed: {last}", file=sys.stderr)
        return 1
    prune(paths)
    count = sum(len(f) for f in EXPORTS.values())
    print(f"dustysph compile: {count} loops into {', '.join(p.name for p in paths)} ({paths[0].parent}) in "
          f"{time.perf_counter() - t0:.1f} s")
    return 0


def add_parser(subparsers):
    p = subparsers.add_parser("compile", help="compile the paper's schemes' loops ahead of time (runs then need "
                              "no numba runtime: about 66 MB less)", description=ahead.__doc__.split("\n\n")[0])
    p.add_argument("--force", action="store_true", help="rebuild even when the modules are up to date")
    p.set_defaults(func=_cmd_compile)
    return p


if __name__ == "__main__":  # (one module: python -m dustysph.ahead_build PART PATH, from _cmd_compile)
    build(sys.argv[1], Path(sys.argv[2]))
