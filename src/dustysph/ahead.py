"""The paper's schemes' compiled loops, compiled ahead of time: a run without numba's runtime.

numba compiles a loop at its first call, or loads it from its cache; either way the first call
initialises numba's runtime: its typing and lowering registries (some 300 modules, scipy.linalg
among them) and LLVM's code generator, which touches about 30 MB of libllvmlite's code.  Measured
on a one-line cached function: 66 MB of resident memory above an interpreter that has imported
numba, whatever the size of the run, which is as much as a 3D run of 32^3 particles a phase needs
for its data.

``dustysph compile`` (``dustysph.ahead_build``) builds the loops the paper's schemes call
(``EXPORTS``: the pair search, the drag coefficients and sweeps, the pair sums of pressure and
continuity, the kernel, the walls' ghosts) into three extension modules (``PARTS``), with numba's
ahead-of-time compiler (``numba.pycc``): the same Python functions, typed by
the same signatures, lowered by the same LLVM with the same error model, so the same arithmetic in
the same order and the same bits as the just-in-time code (``tests/test_ahead.py`` compares whole
runs byte for byte).  Like the JIT's, their code is for this machine's CPU (LLVM's name of it, e.g.
znver5): for the generic x86-64 (no AVX) the density sums of the 3D dusty wave took 4 times as long
and the pair search 1.3 times (``dustysph bench step``); without fast-math
no instruction set changes a result, and a module is named by the CPU too, so that another CPU
model sharing the folder runs the JIT.  They need neither numba's runtime nor LLVM, and cost about
2 MB.

Each exported function replaces, in its module, the name the Python code calls (``install``), by
an ``Ahead``: a call whose arguments have the types of the export's signature (numba's own
fingerprints of them: dtype, dimensions, layout, read-only; a Python float, int or bool for a
scalar) runs the module's code; any other call, or every call when the module is missing, stale
or disabled, goes to numba's dispatcher as before.  The module's code reads its arguments as the
signature says and does not check them, so they are checked here, before every call (1.2 us for
19 arguments).

The modules are named by a digest of the package's source (every ``src/dustysph/*.py``), of the
versions of Python, numpy, numba and llvmlite, and of the CPU, and live beside numba's cache in
``src/dustysph/__pycache__/`` (or ``$DUSTYSPH_AHEAD_DIR``): after an edit, or with another numba,
there are none of that name and the JIT runs until ``dustysph compile`` is run again.
``DUSTYSPH_AHEAD=0`` turns them off.  Only functions that no compiled function calls are exported
(an ``Ahead`` is not a numba type).
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.machinery
import importlib.util
import os
import re
import sys
from pathlib import Path

import numpy as np

try:  # numba's own fingerprint of an argument's type (C: 1.2 us for 19 arguments)
    from numba._dispatcher import compute_fingerprint
except ImportError:  # pragma: no cover - without numba nothing is installed
    compute_fingerprint = None

PACKAGE = Path(__file__).resolve().parent
CACHE = Path(os.environ.get("DUSTYSPH_AHEAD_DIR") or PACKAGE / "__pycache__")  # (another place: the tests' builds)
DISABLE = "DUSTYSPH_AHEAD"  # "0": every call goes to numba's dispatcher

# module -> {function: its signature, as numba.pycc takes it}.  Each is the one signature the
# cases call it with (the dustybox and the dusty wave in 1D, 2D and 3D, the falling layer, the dusty
# shock, the reconstruction); the dispatchers recorded these after such runs.  The colour order's
# loops are not here: they run on numba's threads (parallel=True), which pycc does not compile.
# Shorthand: f8 float64, i8 int64, i4 int32, b1 bool, [::1] a C-contiguous array, [:, ::1] 2D.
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
    "reconstruction": {  # (drag.reconstruction: limited)
        "_moment_sums_compiled": "UniTuple(f8[:, :, ::1], 2)(i4[::1], i4[::1], f8[:, ::1], f8[::1], f8[:, ::1], "
                                 "f8[::1], i8)",
        "_slopes_compiled": "f8[::1](f8[:, ::1], f8[:, :, ::1], i4[::1], f8[::1])",
    },
    "runner": {
        "_physical_compiled": "b1(f8[:, ::1], f8[:, ::1], f8[::1], f8[::1], f8[::1], f8)",
    },
    "viscosity": {  # (the falling layer, the dusty shock)
        "_monaghan_pi_compiled": "void(i4[::1], i4[::1], f8[:, ::1], f8[::1], f8[:, ::1], f8[::1], f8, f8, f8, f8, "
                                 "f8[::1])",
    },
    "walls": {  # (the falling layer, the dusty shock)
        "_near_walls": "Tuple((i8[::1], f8[::1], i8))(f8[:, ::1], i8, f8, f8, f8)",
        "_with_ghosts": "Tuple((f8[:, ::1], f8[:, ::1], f8[::1], f8[::1], f8[::1]))(f8[:, ::1], f8[:, ::1], f8[::1], "
                        "f8[::1], f8[::1], i8[::1], i8, f8[::1], i8, f8, f8)",
    },
}

_DTYPES = {"f8": np.float64, "i8": np.int64, "i4": np.int32, "b1": np.bool_}
_SCALARS = {"f8": 1.0, "i8": 1, "b1": True}  # the Python values the callers pass (float(), int(), bool())
_ARG = re.compile(r"(\w+)(?:\[([^\]]*)\])?")


def samples(signature: str) -> tuple:
    """A value of each argument type of ``signature``, as the callers pass them: a Python float, int
    or bool for f8, i8, b1; a C-contiguous array of the dtype and dimensions for f8[::1], i4[:, ::1], ...
    Their fingerprints (numba's own, ``numba._dispatcher.compute_fingerprint``, which tells dtypes,
    dimensions, layouts and read-only apart) are what a call must match to run the export."""
    head, _, args = signature.rpartition("(")  # the arguments are the last parenthesised group
    if not head or not args.endswith(")"):
        raise ValueError(f"not a signature: {signature!r}")
    out = []
    for name, dims in _ARG.findall(args[:-1]):
        if not dims:
            if name not in _SCALARS:
                raise ValueError(f"{signature!r}: a scalar {name!r} is none of {sorted(_SCALARS)}")
            out.append(_SCALARS[name])
            continue
        axes = [a.strip() for a in dims.split(",")]
        if name not in _DTYPES or axes[-1] != "::1" or any(a != ":" for a in axes[:-1]):
            raise ValueError(f"{signature!r}: {name}[{dims}] is not a C-contiguous array of {sorted(_DTYPES)}")
        out.append(np.zeros((2,) * len(axes), dtype=_DTYPES[name]))
    return tuple(out)


def host_cpu() -> tuple[str, str]:
    """The CPU the modules are compiled for, as LLVM names it and its features (the JIT's target too):
    a module built here is not loaded on another CPU model (a cluster's nodes sharing the folder)."""
    try:
        import llvmlite.binding as ll
    except ImportError:
        return ("-", "-")
    return ll.get_host_cpu_name(), ll.get_host_cpu_features().flatten()


def digest() -> str:
    """What the modules are named by: the package's top-level sources, ``EXPORTS`` among them, the
    versions of what compiles and runs them, and the CPU they are compiled for."""
    h = hashlib.sha256()
    for path in sorted(PACKAGE.glob("*.py")):
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    versions = [sys.version, np.__version__]
    for name in ("numba", "llvmlite"):
        try:
            versions.append(importlib.import_module(name).__version__)
        except ImportError:
            versions.append("-")
    h.update("\0".join(versions + list(host_cpu())).encode())
    return h.hexdigest()[:16]


# The modules ("parts"), each built by a process of its own (dustysph compile: the three take 13, 17 and
# 6 s alone, about 20 s on two cores): pycc compiles a module with one error model of numba's (x/0 raises
# ZeroDivisionError, "python", or is inf as in numpy, "numpy"), the dispatchers' own.
PARTS = {"search": "python", "sums": "python", "numpy": "numpy"}  # part: its error model
SEARCH_MODULES = ("pairs",)


def error_model(dispatcher) -> str:
    return dispatcher.targetoptions.get("error_model", "python")


def part_of(module: str, dispatcher) -> str:
    if error_model(dispatcher) == "numpy":
        return "numpy"
    return "search" if module in SEARCH_MODULES else "sums"


def module_name(part: str, key: str | None = None) -> str:
    return f"_ahead_{key or digest()}_{part}"


def module_path(part: str, key: str | None = None) -> Path:
    return CACHE / (module_name(part, key) + importlib.machinery.EXTENSION_SUFFIXES[0])


# part: the extension module once loaded, or None; "key": the digest they were looked for by (once a process);
# "reason": why one is not loaded
_loaded: dict = {}


def _load(part: str):
    if part in _loaded:
        return _loaded[part]
    module = None
    if os.environ.get(DISABLE, "1") == "0":
        _loaded["reason"] = f"disabled ({DISABLE}=0)"
    else:
        if "key" not in _loaded:
            _loaded["key"] = digest()
        path = module_path(part, _loaded["key"])
        if not path.exists():
            _loaded["reason"] = f"not built for this source ({path.name}; dustysph compile builds it)"
        else:
            spec = importlib.util.spec_from_file_location(module_name(part, _loaded["key"]), path)
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
    _loaded[part] = module
    return module


def status() -> dict:
    """Whether the compiled-ahead modules are in use in this process, and if not why."""
    modules = [_load(part) for part in PARTS]
    if all(modules):
        return {"modules": [Path(m.__file__).name for m in modules], "reason": None}
    return {"modules": [], "reason": _loaded.get("reason")}


def describe() -> str:
    """``status`` in a line (the provenance's ``compiled_ahead``): the modules' digest, or why none."""
    st = status()
    if st["modules"]:  # (the digest of the modules loaded, not recomputed: the source may change meanwhile)
        return (f"{sum(map(len, EXPORTS.values()))} loops by numba.pycc for {host_cpu()[0]} "
                f"(modules {module_name('*', _loaded['key'])})")
    return f"none: {st['reason']}"


class Ahead:
    """A compiled loop: the ahead-of-time export where the arguments' types are its signature's, else
    numba's dispatcher (see the module)."""

    __slots__ = ("_export", "dispatcher", "fingerprints", "part", "signature", "symbol")

    def __init__(self, dispatcher, symbol: str, signature: str, part: str):
        self.dispatcher = dispatcher
        self.part = part
        self.symbol = symbol
        self.signature = signature
        self.fingerprints = tuple(map(compute_fingerprint, samples(signature)))
        self._export = None  # resolved at the first call: the export, or False

    def __call__(self, *args):
        export = self._export
        if export is None:
            module = _load(self.part)
            export = self._export = getattr(module, self.symbol, False) if module is not None else False
        if export and tuple(map(compute_fingerprint, args)) == self.fingerprints:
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
        namespace[name] = Ahead(namespace[name], symbol(module, name), signature, part_of(module, namespace[name]))
