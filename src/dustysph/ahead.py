"""The paper's schemes' compiled loops, compiled ahead of time: a run without numba's runtime.

numba compiles a loop at its first call, or loads it from its cache; either way the first call
initialises numba's runtime: its typing and lowering registries (some 300 modules, scipy.linalg
among them) and LLVM's code generator, which touches about 30 MB of libllvmlite's code.  Measured
on a one-line cached function: 66 MB of resident memory above an interpreter that has imported
numba, whatever the size of the run, which is as much as a 3D run of 32^3 particles a phase needs
for its data.

``dustysph compile`` builds the loops the paper's schemes call (``EXPORTS``: the pair search, the
drag coefficients and sweeps, the pair sums of pressure and continuity, the kernel) into one
extension module with numba's ahead-of-time compiler (``numba.pycc``): the same Python functions,
typed by the same signatures, lowered by the same LLVM, so the same arithmetic in the same order
and the same bits as the just-in-time code (``tests/test_ahead.py`` compares whole runs byte for
byte).  Its code is for the generic x86-64 (no instruction the JIT might pick for this CPU but
the compiled module's reader lacks); without fast-math no instruction set changes a result.  The
module needs neither numba nor LLVM to run, and costs about 1 MB.

Each exported function replaces, in its module, the name the Python code calls (``install``), by
an ``Ahead``: a call whose arguments have exactly the types of the export's signature (as numba
would type them: dtype, dimensions, layout, writeable, aligned) runs the module's code; any
other call, or every call when the module is missing, stale or disabled, goes to numba's
dispatcher as before.  The module's code reads its arguments as the signature says and does not
check them, so the types are checked here, before every call (a microsecond or so).

The module is named by a digest of the package's source (every ``src/dustysph/*.py``) and of the
versions of Python, numpy, numba and llvmlite, and lives beside numba's cache in
``src/dustysph/__pycache__/`` (or ``$DUSTYSPH_AHEAD_DIR``): after an edit, or another numba, there is no module of that name
and the JIT runs until ``dustysph compile`` is run again.  ``DUSTYSPH_AHEAD=0`` disables it.
Only functions no compiled function calls are exported (an ``Ahead`` is not a numba type).
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.machinery
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

PACKAGE = Path(__file__).resolve().parent
CACHE = Path(os.environ.get("DUSTYSPH_AHEAD_DIR") or PACKAGE / "__pycache__")  # (another place: the tests' builds)
DISABLE = "DUSTYSPH_AHEAD"  # "0": every call goes to numba's dispatcher

# module -> {function: its signature, as numba.pycc takes it}.  Each is the one signature the
# paper's schemes call it with (the dustybox and the dusty wave in 1D, 2D and 3D); the
# dispatchers recorded these after such runs.  Shorthand: f8 float64, i8 int64, i4 int32, b1 bool,
# [::1] a C-contiguous array, [:, ::1] a C-contiguous 2D array.
EXPORTS: dict[str, dict[str, str]] = {
    "continuity": {
        "_self_rate_compiled": "void(i4[::1], i4[::1], f8[:, ::1], f8[::1], f8[::1], f8[:, ::1], f8[::1])",
        "_void_fraction_rate_compiled":
            "void(i4[::1], i4[::1], f8[:, ::1], f8[::1], f8[::1], f8[:, ::1], f8[:, ::1], f8, f8[::1])",
    },
    "drag": {
        "_s_compiled": "void(f8[::1], i4[::1], i4[::1], f8, f8[::1], f8[::1], f8, i8, f8, f8, f8[::1])",
        "_s_rows_compiled": "void(i8[::1], i4[::1], b1, f8[:, ::1], f8[:, ::1], f8[::1], b1, f8, f8[::1], f8[::1], "
                            "f8, i8, f8, f8, f8[::1])",
        "_energies": "UniTuple(f8, 3)(f8[::1], f8[::1], f8[:, ::1], f8[:, ::1], f8[:, ::1], f8[:, ::1])",
        "_sweeps_compiled_1d": "void(i4[::1], i4[::1], f8[::1], f8[::1], f8[::1], f8[::1], f8[::1], f8[::1], f8, i8, "
                               "i8, f8[::1], b1)",
        "_sweeps_compiled": "void(i4[::1], i4[::1], f8[:, ::1], f8[::1], f8[::1], f8[::1], f8[:, ::1], f8[:, ::1], f8, "
                            "i8, i8, f8[::1], b1)",
        "_rows_sweeps_compiled": "void(i8[::1], i4[::1], b1, f8[:, ::1], f8[:, ::1], f8[::1], b1, f8[::1], f8[::1], "
                                 "f8[::1], f8[:, ::1], f8[:, ::1], f8, i8, i8, b1)",
    },
    "kernel": {
        "_spline_compiled": "void(f8[::1], f8, f8, f8, f8[::1])",
        "_F_compiled": "void(f8[::1], f8, f8, f8, f8[::1])",
    },
    "pairs": {
        "_is_sorted": "b1(f8[::1])",
        "_insertion_sort": "b1(f8[::1], i8[::1], b1, i8)",
        "_search_walk": "i8(f8[::1], f8[::1], f8, i8[::1], i8[::1], i8)",
        "_fill_1d": "i8(f8[::1], f8[::1], f8[::1], i8[::1], i8[::1], i8[::1], f8, f8, b1, i4[::1], i4[::1], f8[::1], "
                    "f8[::1])",
        "_bin": "void(f8[:, ::1], f8[::1], f8[::1], i8[::1], f8[::1], b1, f8[:, ::1], i8[::1])",
        "_counting_sort": "void(i8[::1], i8, i8[::1], i8[::1])",
        "_fill_cells": "i8(f8[:, ::1], f8[:, ::1], i8[::1], f8[:, ::1], f8[:, ::1], i8[::1], i8[::1], i8[::1], f8[::1], "
                       "b1, f8, f8, b1, i4[::1], i4[::1], f8[:, ::1], f8[::1], i8[::1], f8[:, ::1])",
        "_fill_cells_rows": "i8(f8[:, ::1], f8[:, ::1], i8[::1], f8[:, ::1], f8[:, ::1], i8[::1], i8[::1], i8[::1], "
                            "f8[::1], b1, f8, f8, b1, i8[::1], i4[::1], i8[::1], f8[:, ::1])",
        "_expand_rows": "void(i8[::1], i4[::1], b1, f8[:, ::1], f8[:, ::1], f8[::1], b1, i8, i8, i4[::1], i4[::1], "
                        "f8[:, ::1], f8[::1])",
        "_wrap_compiled": "void(f8[:, ::1], f8[::1], f8[::1], f8[:, ::1])",
        "_filter_compiled": "i8(f8[:, ::1], f8[:, ::1], i4[::1], i4[::1], f8[::1], b1, f8, i4[::1], i4[::1], "
                            "f8[:, ::1], f8[::1])",
        "_filter_rows_compiled": "i8(f8[:, ::1], f8[:, ::1], i8[::1], i4[::1], f8[::1], b1, f8, i8[::1], i4[::1])",
        "_same_values_compiled": "b1(f8[:, ::1], f8[:, ::1])",
        "_relative_move_compiled": "f8(f8[:, ::1], f8[:, ::1], f8[:, ::1], f8[:, ::1], f8[::1], b1)",
    },
    "pressure": {
        "_gas_gas_compiled": "void(i4[::1], i4[::1], f8[:, ::1], f8[::1], f8[::1], f8[::1], f8[::1], f8[:, ::1])",
        "_gas_dust_compiled": "void(i4[::1], i4[::1], f8[:, ::1], f8[::1], f8[::1], f8[::1], f8[::1], f8[::1], "
                              "f8[::1], f8[::1], f8[:, ::1], f8[:, ::1])",
    },
    "runner": {
        "_physical_compiled": "b1(f8[:, ::1], f8[:, ::1], f8[::1], f8[::1], f8[::1], f8)",
    },
}

_DTYPES = {"f8": "<f8", "i8": "<i8", "i4": "<i4", "b1": "|b1"}
_SCALARS = {bool: "b1", np.bool_: "b1", int: "i8", np.int64: "i8", np.int32: "i4", float: "f8", np.float64: "f8"}
_ARG = re.compile(r"(\w+)(?:\[([^\]]*)\])?")


def argument_types(signature: str) -> tuple:
    """The types of a signature's arguments as ``argument_type`` gives them for the values it takes:
    "f8" for a float, ("<f8", 2, "C") for a C-contiguous 2D float64 array."""
    head, _, args = signature.rpartition("(")  # the arguments are the last parenthesised group
    if not head or not args.endswith(")"):
        raise ValueError(f"not a signature: {signature!r}")
    types = []
    for name, dims in _ARG.findall(args[:-1]):
        if name not in _DTYPES:
            raise ValueError(f"{signature!r}: {name!r} is none of {sorted(_DTYPES)}")
        if not dims:
            types.append(name)
            continue
        axes = [a.strip() for a in dims.split(",")]
        layout = "C" if axes[-1] == "::1" and all(a == ":" for a in axes[:-1]) else "A"
        if layout == "A" and not all(a == ":" for a in axes):
            raise ValueError(f"{signature!r}: only C-contiguous ([..., ::1]) or any ([:, :]) arrays")
        types.append((_DTYPES[name], len(axes), layout))
    return tuple(types)


def argument_type(value):
    """What numba's dispatcher would compile for ``value``, in ``argument_types``' terms; None where no
    export can take it (another type; a read-only or unaligned array, which numba types apart)."""
    kind = _SCALARS.get(type(value))
    if kind is not None:
        return kind
    if type(value) is np.ndarray:
        flags = value.flags
        if not (flags.writeable and flags.aligned):
            return None
        layout = "C" if flags.c_contiguous else ("F" if flags.f_contiguous else "A")
        return (value.dtype.str, value.ndim, layout)
    return None


def digest() -> str:
    """What the module is named by: the package's top-level sources, ``EXPORTS`` among them, and the
    versions of what compiles and runs it."""
    h = hashlib.sha256()
    for path in sorted(PACKAGE.glob("*.py")):
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    versions = [sys.version, np.__version__]
    for name in ("numba", "llvmlite"):
        try:
            versions.append(importlib.import_module(name).__version__)
        except ImportError:
            versions.append("-")
    h.update("\0".join(versions).encode())
    return h.hexdigest()[:16]


MODELS = ("python", "numpy")  # numba's error models: x/0 raises ZeroDivisionError, or is inf as in numpy


def error_model(dispatcher) -> str:
    return dispatcher.targetoptions.get("error_model", "python")


def module_name(model: str, key: str | None = None) -> str:
    return f"_ahead_{key or digest()}_{model}"


def module_path(model: str, key: str | None = None) -> Path:
    return CACHE / (module_name(model, key) + importlib.machinery.EXTENSION_SUFFIXES[0])


_loaded: dict = {}  # model: the extension module once loaded, or None; "reason": why one is not


def _load(model: str):
    if model in _loaded:
        return _loaded[model]
    module = None
    if os.environ.get(DISABLE, "1") == "0":
        _loaded["reason"] = f"disabled ({DISABLE}=0)"
    else:
        path = module_path(model)
        if not path.exists():
            _loaded["reason"] = f"not built for this source ({path.name}; dustysph compile builds it)"
        else:
            spec = importlib.util.spec_from_file_location(module_name(model), path)
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
    _loaded[model] = module
    return module


def status() -> dict:
    """Whether the compiled-ahead modules are in use in this process, and if not why (for provenance)."""
    modules = [_load(m) for m in MODELS]
    if all(modules):
        return {"modules": [Path(m.__file__).name for m in modules], "reason": None}
    return {"modules": [], "reason": _loaded.get("reason")}


class Ahead:
    """A compiled loop: the ahead-of-time export where the arguments' types are its signature's, else
    numba's dispatcher (see the module)."""

    __slots__ = ("_export", "dispatcher", "symbol", "types")

    def __init__(self, dispatcher, symbol: str, signature: str):
        self.dispatcher = dispatcher
        self.symbol = symbol
        self.types = argument_types(signature)
        self._export = None  # resolved at the first call: the export, or False

    def __call__(self, *args):
        export = self._export
        if export is None:
            module = _load(error_model(self.dispatcher))
            export = self._export = getattr(module, self.symbol, False) if module is not None else False
        if export and len(args) == len(self.types) and tuple(map(argument_type, args)) == self.types:
            return export(*args)
        return self.dispatcher(*args)

    @property
    def py_func(self):
        return self.dispatcher.py_func


def symbol(module: str, name: str) -> str:
    return f"{module}__{name.lstrip('_')}"


def install(namespace: dict) -> None:
    """Replace each exported function of the module whose globals are ``namespace`` by its ``Ahead``
    (a module calls this after defining its compiled functions, when numba is present)."""
    module = namespace["__name__"].rpartition(".")[2]
    for name, signature in EXPORTS.get(module, {}).items():
        namespace[name] = Ahead(namespace[name], symbol(module, name), signature)


def exports_of(model: str, exports: dict[str, dict[str, str]] | None = None) -> dict[str, dict[str, str]]:
    """The exports whose dispatchers use numba's error model ``model`` (one module each: pycc
    compiles every function of a module with one set of flags)."""
    out = {}
    for module, functions in (EXPORTS if exports is None else exports).items():
        mod = importlib.import_module(f"dustysph.{module}")
        for fn, signature in functions.items():
            dispatcher = getattr(mod.__dict__[fn], "dispatcher", mod.__dict__[fn])
            if error_model(dispatcher) == model:
                out.setdefault(module, {})[fn] = signature
    return out


def build(model: str, path: Path | None = None, exports: dict[str, dict[str, str]] | None = None) -> Path:
    """Compile the exports of error model ``model`` (of ``exports``, default ``EXPORTS``) into the
    extension module at ``path`` (default ``module_path(model)``), written in a temporary directory
    beside it and moved into place when complete."""
    from numba.core import compiler as numba_compiler
    from numba.pycc import CC
    from numba.pycc import compiler as pycc_compiler

    path = module_path(model) if path is None else Path(path)
    name = path.name[: -len(importlib.machinery.EXTENSION_SUFFIXES[0])]
    cc = CC(name)
    cc.verbose = False
    for module, functions in exports_of(model, exports).items():
        mod = importlib.import_module(f"dustysph.{module}")
        for fn, signature in functions.items():
            dispatcher = getattr(mod.__dict__[fn], "dispatcher", mod.__dict__[fn])
            cc.export(symbol(module, fn), signature)(dispatcher.py_func)

    class Flags(numba_compiler.Flags):  # pycc makes one Flags() for the module: the dispatchers' error model
        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            self.error_model = model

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
    """Remove the modules of other digests (stale after an edit) beside those of ``keep``."""
    kept = {p.resolve() for p in keep}
    gone = [p for p in CACHE.glob("_ahead_*") if p.is_file() and p.resolve() not in kept]
    for p in gone:
        p.unlink()
    return gone


def _cmd_compile(args) -> int:
    try:
        import numba  # noqa: F401
    except ImportError:
        print('error: dustysph compile: needs numba (python -m pip install -e ".[fast]")', file=sys.stderr)
        return 2
    paths = [module_path(m) for m in MODELS]
    if all(p.exists() for p in paths) and not args.force:
        print(f"dustysph compile: up to date ({', '.join(p.name for p in paths)})")
        return 0
    if not any(shutil.which(c) for c in (os.environ.get("CC") or "cc", "gcc")):
        print("error: dustysph compile: needs a C compiler (cc or gcc) to link the modules", file=sys.stderr)
        return 2
    t0 = time.perf_counter()
    env = {**os.environ, DISABLE: "0"}  # (built from the dispatchers themselves)
    jobs = [subprocess.Popen([sys.executable, "-m", "dustysph.ahead", m, str(p)], env=env, stderr=subprocess.PIPE,
                             text=True) for m, p in zip(MODELS, paths)]  # one process a module: two cores
    failed = [(m, j.communicate()[1]) for m, j in zip(MODELS, jobs) if j.wait() != 0]
    if failed:
        for m, err in failed:
            last = (err.strip().splitlines() or ["(no output)"])[-1]
            print(f"error: dustysph compile: the {m} module failed: {last}", file=sys.stderr)
        return 1
    prune(paths)
    count = sum(len(f) for f in EXPORTS.values())
    print(f"dustysph compile: {count} loops into {', '.join(p.name for p in paths)} ({CACHE}) in "
          f"{time.perf_counter() - t0:.1f} s")
    return 0


def add_parser(subparsers):
    p = subparsers.add_parser("compile", help="compile the paper's schemes' loops ahead of time (runs then need "
                              "no numba runtime: about 66 MB less)", description=__doc__.split("\n\n")[0])
    p.add_argument("--force", action="store_true", help="rebuild even when the modules are up to date")
    p.set_defaults(func=_cmd_compile)
    return p


if __name__ == "__main__":  # (one module: python -m dustysph.ahead MODEL PATH, from _cmd_compile)
    build(sys.argv[1], Path(sys.argv[2]))
