"""The drag benchmark: ``dustysph bench drag --n N --scheme two_stage --sweeps 2``.

It builds the 1D two-stream lattice of ``cases/two_streams.yaml`` (Monaghan
1997, section 5, Fig. 2: K = 1000, dt = 0.003, h = 1.5 dp) with N particles
per phase in [-1, 1], times the pieces of one drag-only step and prints JSON:

* ``seconds_per_step``      a whole ``integrators.drag_only_step``: the
                            position shifts, pair finding, sweep order,
                            coefficients (3.3) and the sweeps (the samples
                            continue one run, so ``Model``'s cache of recent
                            pair lists never hits);
* ``pair_updates_per_s``    sweeps x pairs / the time of the sweeps alone
                            (``drag.pairwise_sweeps``, its output copies included);
* ``pair_finding_seconds``, ``ordering_seconds``, ``coefficients_seconds``,
  ``sweeps_seconds``        the pieces, each timed on its own;
* ``colouring_seconds``     the edge colouring of the pair graph and its
                            colour order (``colouring``), with the rate of the
                            numpy colour-group sweep (``coloured_*``);
* ``reference_c_*``         the same sweep, same pairs, same order, by a plain
                            sequential C loop compiled at run time with
                            ``gcc -O3`` (single core), loaded with ctypes; its
                            rate, our rate over its rate (``ratio_to_reference_c``)
                            and the largest difference of the velocities
                            (``reference_c_max_abs_difference``; 0 when the two
                            loops do the same arithmetic in the same order).
                            Null, with the reason, when no compiler is found.

Every time is the minimum over ``--repeat`` samples (the least disturbed
one; the medians are reported too), our loop and the C loop interleaved so
both see the same machine.  Timings are of this machine at this moment;
nothing here is used by a test.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from . import colouring, drag
from .config import load_case
from .integrators import drag_only_step
from .paths import CASES
from .pairs import cross_pairs, order_pairs

BENCH_SCHEMES = ("two_stage", "backward_euler")

C_SOURCE = r"""
#include <stdint.h>
/* n Gauss-Seidel sweeps of Monaghan (1997) (3.7)-(3.9) (scheme 0) or (4.7)-(4.10)
   (scheme 1) over the pairs in the given order, 1D: the reference loop. */
void sweeps_1d(int64_t np_, const int64_t *restrict I, const int64_t *restrict J,
               const double *restrict dx, const double *restrict s,
               const double *restrict mg, const double *restrict md,
               double *restrict vg, double *restrict vd, double dt, int64_t n, int scheme) {
  double h = dt / n;
  for (int64_t k = 0; k < n; k++) {
    for (int64_t p = 0; p < np_; p++) {
      int64_t a = I[p], b = J[p];
      double r = dx[p], sp = s[p], ma = mg[a], mj = md[b];
      double x0 = (vg[a] - vd[b]) * r;
      double r2 = r * r;
      if (scheme == 0) {
        double beta = h * (ma + mj) * sp * r2;
        double x1 = x0 / (1.0 + beta);
        vg[a] -= h * mj * sp * x1 * r;
        vd[b] += h * ma * sp * x1 * r;
      } else {  /* the kick form of drag._two_stage_kick */
        double D = 0.5 * h;
        double beta = D * (ma + mj) * sp * r2;
        double q = 1.0 / (1.0 + 0.6 * beta);
        double xt = x0 * (1.0 - 0.4 * beta) * q;
        double kick = D * sp * (1.4 * x0 * q + 0.6 * (1.4 * xt - 0.4 * x0) * q);
        vg[a] -= mj * kick * r;
        vd[b] += ma * kick * r;
      }
    }
  }
}
"""

C_FLAGS = ("-O3", "-shared", "-fPIC")


class ReferenceLoop:
    """The C reference sweep, compiled into a temporary directory (kept open while in use)."""

    def __init__(self, compiler: str):
        self._dir = tempfile.TemporaryDirectory(prefix="dustysph-bench-")
        src = Path(self._dir.name) / "sweep.c"
        lib = Path(self._dir.name) / "libsweep.so"
        src.write_text(C_SOURCE)
        subprocess.run([compiler, *C_FLAGS, "-o", str(lib), str(src)], check=True, capture_output=True, timeout=120)
        self.compiler = compiler
        self.version = subprocess.run([compiler, "--version"], capture_output=True, text=True).stdout.splitlines()[0]
        self._lib = ctypes.CDLL(str(lib))
        D, L = ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_int64)
        self._lib.sweeps_1d.argtypes = [ctypes.c_int64, L, L, D, D, D, D, D, D, ctypes.c_double, ctypes.c_int64,
                                        ctypes.c_int]
        self._lib.sweeps_1d.restype = None

    def sweeps(self, i, j, dx, s, m_g, m_d, v_g, v_d, dt, n, scheme):
        """Same signature and result as ``drag.pairwise_sweeps`` (1D); returns new arrays."""
        D, L = ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_int64)
        v_g = np.array(v_g, dtype=float, order="C")
        v_d = np.array(v_d, dtype=float, order="C")
        keep = [np.ascontiguousarray(i, dtype=np.int64), np.ascontiguousarray(j, dtype=np.int64),
                np.ascontiguousarray(dx[:, 0], dtype=float), np.ascontiguousarray(s, dtype=float),
                np.ascontiguousarray(m_g, dtype=float), np.ascontiguousarray(m_d, dtype=float)]
        ptrs = [a.ctypes.data_as(L if a.dtype == np.int64 else D) for a in keep]
        self._lib.sweeps_1d(keep[0].size, *ptrs, v_g.ctypes.data_as(D), v_d.ctypes.data_as(D),
                            float(dt), int(n), int(scheme))
        return v_g, v_d

    def close(self):
        self._dir.cleanup()


def find_compiler() -> str | None:
    """gcc (or $CC) when it is on the PATH and can build the reference loop."""
    for name in (os.environ.get("CC"), "gcc"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def _best(samples):
    return min(samples), statistics.median(samples)


def _timed(fn, *args):
    t0 = time.perf_counter()
    out = fn(*args)
    return time.perf_counter() - t0, out


def build_lattice(n: int, scheme: str, sweeps: int, order: str, K: float):
    """The two-stream case with n particles per phase (dt, h, K as in Fig. 2)."""
    case = load_case(CASES / "two_streams.yaml",
                     [f"gas.n={n}", f"dust.n={n}", f"drag.K={K}", f"drag.scheme={scheme}",
                      f"drag.sweeps={sweeps}", f"drag.order={order}", "time.steps=1"])
    return case, case.scene.build(case)


def run_drag_bench(n: int, scheme: str = "two_stage", sweeps: int = 2, order: str = "gas_major",
                   K: float = 1000.0, repeat: int = 3, reference: bool = True, coloured: bool = True,
                   steps_per_sample: int = 1) -> dict:
    """Time one drag-only step on the two-stream lattice and its pieces; a flat dict."""
    if scheme not in BENCH_SCHEMES:
        raise ValueError(f"bench: scheme must be one of {BENCH_SCHEMES}, got {scheme!r}")
    t0 = time.perf_counter()
    case, setup = build_lattice(n, scheme, sweeps, order, K)
    model, state, dt = setup.model, setup.state, setup.dt
    build_seconds = time.perf_counter() - t0
    code = drag.PAIRWISE[scheme]
    g, d = state.gas, state.dust

    # The inputs of the sweep, as a step makes them (positions at the half step).
    xg_mid, xd_mid = g.x + 0.5 * dt * g.v, d.x + 0.5 * dt * d.v
    pairs = order_pairs(model.gas_dust_pairs(xg_mid, xd_mid), order, seed=0)
    s = drag.s_coefficients(pairs, K, g.rhohat, d.rhohat, model.h, model.dim, model.drag.eta2)
    sweep_args = (pairs.i, pairs.j, pairs.dx, s, g.m, d.m, g.v, d.v, dt, sweeps, code)
    drag.pairwise_sweeps(*sweep_args)  # warm-up: loads the compiled code

    ref, ref_info = None, {}
    compiler = find_compiler() if reference else None
    if reference and compiler is None:
        ref_info["reference_c_status"] = "skipped: no C compiler (gcc or $CC) on the PATH"
    elif reference:
        try:
            ref = ReferenceLoop(compiler)
            ref_info["reference_c_status"] = "ok"
            ref_info["reference_c_compiler"] = f"{ref.version} {' '.join(C_FLAGS)}"
        except (OSError, subprocess.SubprocessError) as exc:
            ref_info["reference_c_status"] = f"skipped: the C reference did not build ({exc})"
    else:
        ref_info["reference_c_status"] = "not requested"

    step_t, sweep_t, ref_t = [], [], []
    st = drag_only_step(model, state, dt)  # the samples continue one run: no step sees positions twice
    for _ in range(repeat):
        t1 = time.perf_counter()
        for _ in range(steps_per_sample):
            st = drag_only_step(model, st, dt)
        step_t.append((time.perf_counter() - t1) / steps_per_sample)
        ts, ours = _timed(drag.pairwise_sweeps, *sweep_args)
        sweep_t.append(ts)
        if ref is not None:
            tr, theirs = _timed(ref.sweeps, *sweep_args)
            ref_t.append(tr)
    pf_t, ord_t, s_t = [], [], []
    for _ in range(repeat):
        # the search itself, not Model's cache of recent pair lists
        tp, raw = _timed(cross_pairs, xg_mid, xd_mid, model.radius, model.box)
        pf_t.append(tp)
        to, _ = _timed(order_pairs, raw, order, 0)
        ord_t.append(to)
        tc, _ = _timed(drag.s_coefficients, pairs, K, g.rhohat, d.rhohat, model.h, model.dim, model.drag.eta2)
        s_t.append(tc)

    n_pairs = len(pairs)
    updates = sweeps * n_pairs
    step_min, step_med = _best(step_t)
    sw_min, sw_med = _best(sweep_t)
    out = {
        "n_per_phase": n,
        "n_pairs": n_pairs,
        "pairs_per_particle": n_pairs / n,
        "scheme": scheme,
        "sweeps": sweeps,
        "order": order,
        "K": K,
        "dt": dt,
        "repeat": repeat,
        "steps_per_sample": steps_per_sample,
        "compiled_sweep": bool(drag.HAVE_NUMBA),
        "seconds_per_step": step_min,
        "seconds_per_step_median": step_med,
        "sweeps_seconds": sw_min,
        "sweeps_seconds_median": sw_med,
        "pair_updates_per_s": updates / sw_min,
        "pair_finding_seconds": min(pf_t),
        "ordering_seconds": min(ord_t),
        "coefficients_seconds": min(s_t),
        "overhead_seconds_per_step": step_min - sw_min,
        "overhead_in_sweeps": (step_min - sw_min) / sw_min * sweeps,
        "pair_finding_in_sweeps": min(pf_t) / sw_min * sweeps,
        "build_seconds": build_seconds,
    }
    out.update(ref_info)
    if ref is not None:
        rmin, rmed = _best(ref_t)
        out["reference_c_seconds"] = rmin
        out["reference_c_seconds_median"] = rmed
        out["reference_c_pair_updates_per_s"] = updates / rmin
        out["ratio_to_reference_c"] = rmin / sw_min
        out["reference_c_max_abs_difference"] = float(max(np.abs(theirs[0] - ours[0]).max(),
                                                          np.abs(theirs[1] - ours[1]).max()))
        ref.close()
    else:
        for key in ("reference_c_seconds", "reference_c_pair_updates_per_s", "ratio_to_reference_c",
                    "reference_c_max_abs_difference"):
            out[key] = None
    if coloured:
        tcol, colour = _timed(colouring.edge_colouring, pairs.i, pairs.j)
        tgrp, (corder, bounds) = _timed(colouring.colour_groups, colour)
        cp = pairs.take(corder)
        cs = s[corder]
        args = (cp.i, cp.j, cp.dx, cs, bounds, g.m, d.m, g.v, d.v, dt, sweeps, code)
        tcs, vc = _timed(colouring.coloured_sweeps, *args)
        seq = drag.pairwise_sweeps(cp.i, cp.j, cp.dx, cs, g.m, d.m, g.v, d.v, dt, sweeps, code)
        out.update({
            "colours": int(colour.max()) + 1 if colour.size else 0,
            "max_degree": colouring.max_degree(pairs.i, pairs.j),
            "colouring_seconds": tcol + tgrp,
            "colouring_graph_seconds": tcol,
            "colour_order_seconds": tgrp,
            "coloured_sweeps_seconds": tcs,
            "coloured_pair_updates_per_s": updates / tcs,
            "coloured_max_abs_difference": float(max(np.abs(vc[0] - seq[0]).max(), np.abs(vc[1] - seq[1]).max())),
        })
    else:
        out["colouring_seconds"] = None
    return out


def _positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {v}")
    return v


def _lattice_size(text: str) -> int:
    """Particles per phase; 1e6 and 1000000 both accepted."""
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of particles, got {text!r}") from None
    if not v.is_integer() or v < 10:
        raise argparse.ArgumentTypeError(f"expected a whole number of particles >= 10, got {text}")
    return int(v)


def _positive_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (v > 0 and np.isfinite(v)):
        raise argparse.ArgumentTypeError(f"expected a positive finite number, got {text}")
    return v


def _cmd_drag(args) -> int:
    try:
        result = run_drag_bench(args.n, args.scheme, args.sweeps, args.order, args.K, args.repeat,
                                reference=not args.no_reference, coloured=not args.no_colouring)
    except MemoryError:
        print(f"error: --n: not enough memory for {args.n} particles per phase", file=sys.stderr)
        return 2
    print(json.dumps(result, indent=2, sort_keys=True))
    return 0


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Add ``bench`` (with its ``drag`` benchmark) to the CLI's subparsers."""
    from .pairs import ORDERS

    bench = subparsers.add_parser("bench", help="benchmarks (prints JSON)")
    sub = bench.add_subparsers(dest="benchmark", required=True, parser_class=type(bench))
    p = sub.add_parser("drag", help="one drag step on the 1D two-stream lattice, against a C reference loop")
    p.add_argument("--n", type=_lattice_size, default=100_000, help="particles per phase (default 1e5)")
    p.add_argument("--scheme", choices=BENCH_SCHEMES, default="two_stage")
    p.add_argument("--sweeps", type=_positive_int, default=2)
    p.add_argument("--order", choices=ORDERS, default="gas_major", help="pair order of a sweep")
    p.add_argument("--K", type=_positive_float, default=1000.0, help="drag coefficient (default 1000, Fig. 2)")
    p.add_argument("--repeat", type=_positive_int, default=3, help="timing samples; the minimum is reported")
    p.add_argument("--no-reference", action="store_true", help="skip the compiled C reference loop")
    p.add_argument("--no-colouring", action="store_true", help="skip the edge colouring and the numpy sweep")
    p.set_defaults(func=_cmd_drag)
    return bench


def main(argv=None) -> int:
    """``python -m dustysph.bench drag ...``: the same as ``dustysph bench drag ...``."""
    from .cli import _Parser

    parser = _Parser(prog="dustysph bench")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    add_parser(sub)
    args = parser.parse_args(["bench", *(sys.argv[1:] if argv is None else argv)])
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
