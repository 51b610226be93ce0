"""The benchmarks: ``dustysph bench drag`` (the speed of a drag step), ``dustysph bench step`` (the cost of a
run's whole step, in parts) and ``dustysph bench memory`` (the memory of a run, also spelled
``dustysph bench --memory``).

The drag benchmark: ``dustysph bench drag --n N --scheme two_stage --sweeps 2 [--dim D] [--threads T]``.

In 1D it builds the two-stream lattice of ``cases/two_streams.yaml``
(Monaghan 1997, section 5, Fig. 2: K = 1000, dt = 0.003, h = 1.5 dp) with N
particles per phase in [-1, 1]; with ``--dim 2`` or ``3``, the same streams
(gas at 1.5, dust at 0.5 along x) on cubic lattices of about N particles per
phase in the periodic box [-1, 1]^dim, the dust half a spacing off the gas
along every axis, h = 1.2 dp (the lattices of the multi-D issue).  It times
the pieces of one drag-only step and prints JSON:

* ``seconds_per_step``      a whole ``integrators.drag_only_step``: the
                            position shifts, pair finding, sweep order,
                            coefficients (3.3) and the sweeps (the samples
                            continue one run, so ``Model``'s pair cache never
                            hits, as in a real run), after WARM_UP_ROUNDS rounds
                            of every sample that fill the storage
                            (``first_step_seconds``: the first step of the run);
* ``sweeps_seconds``        the sweeps alone (``drag.pairwise_sweeps``, or for
                            ``--order colour`` the colour-group sweep on
                            ``--threads`` threads, its output copies included),
                            and ``pair_updates_per_s`` = sweeps x pairs / that;
* ``pair_finding_seconds``, ``ordering_seconds``, ``coefficients_seconds``
                            the other pieces, each timed on its own (the search
                            into reused storage, as a model does);
* ``step_over_sweeps``, ``pair_finding_over_sweeps``: ratios of the medians;
  ``*_spread``: (max - min) / median of the samples;
* ``sweeps_seconds_one_thread``, ``thread_speedup``  with ``--threads T > 1``
                            the same sweep on one thread, interleaved with the
                            T-thread samples, and the ratio of the medians; the
                            T-thread sweep chooses its count call by call as a
                            model does (``drag.ThreadChoice``: at most T, one
                            where T loses), ``threads_chosen``, ``thread_fallback``;
                            ``forced_thread_speedup``: every call on T threads;
                            ``--compete N`` runs N busy processes beside it;
* ``pair_storage_bytes``    what the model's ``storage.ArrayPool`` holds after the steps
                            (its one cached list, the coefficients and the search
                            scratch), against ``pair_list_bytes`` of one list;
* ``colouring_seconds``     the edge colouring of the pair graph and its
                            colour order (``colouring``), with the rate of the
                            numpy colour-group sweep (``coloured_*``);
* ``reference_c_*``         (1D) the same sweep, same pairs, same order, by a
                            plain sequential C loop compiled at run time with
                            ``gcc -O3`` (single core), loaded with ctypes; its
                            rate, our rate over its rate (``ratio_to_reference_c``)
                            and the largest difference of the velocities
                            (``reference_c_max_abs_difference``; 0 when the two
                            loops do the same arithmetic in the same order).
                            Null, with the reason, when no compiler is found
                            (or in 2D/3D, where there is no C loop).

Every time ``x`` is reported as the minimum over ``--repeat`` samples (the
least disturbed one) and ``x_median``; the ratios use the medians.  The
samples of the step, of the sweeps and of the C loop are interleaved, so all
see the same machine.  ``load_average`` is the 1-minute load when the
benchmark started.  Timings are of this machine at this moment; nothing here
is used by a test.

The step benchmark: ``dustysph bench step [--case cases/dustywave.yaml] [--dim 3] [--n 32]``.
It runs the case at n particles per side per phase for ``--warm-up`` steps, then ``--repeat`` samples
of ``--steps`` steps (one run throughout), timing each step on the CPU clock of the process
(``time.process_time``) in the parts of ``STEP_PARTS``, each the exclusive time of the calls listed in
``STEP_CALLS`` (``PartClock``: a call's time less that of the timed calls it makes; bookkeeping is the
step's own, ``runner.advance``, less all the others), so that the parts add up to the step.  It prints
JSON: ``us_per_particle_step`` and ``parts_us_per_particle_step`` of the sample whose total is the
median, ``slowest_part``, ``part_medians_us_per_particle_step``, every sample.  Wrapping costs a
microsecond or so a call, a few dozen calls a step.

The memory benchmark: ``dustysph bench memory [--sizes 16,32,64] [--dims 1,2,3] [--steps 10]``.
It runs ``cases/dustybox.yaml`` as it stands (the paper's scheme: two-stage sweeps, two of them,
gas-major; drag only, h = 1.2 dx, the dust staggered in a periodic box) with ``dustysph run`` for
``--steps`` steps, each run in a fresh interpreter of its own, at n^3 particles per phase in 3D for
each n of ``--sizes`` and at the same particles per phase in 2D (round(n^1.5)^2) and 1D (n^3), and
prints JSON:

* ``baseline_bytes``        the peak resident set of ``python -m dustysph --version`` (the
                            interpreter with the package: what no run can go below);
* ``fixed_bytes``           that of the smallest run (1D, 16 particles per phase, as many steps):
                            the baseline and what any run loads besides (scipy's modules, the
                            compiled loops: about 17 MB with ``dustysph compile``'s modules, 66
                            MB more without them, numba's runtime, ``dustysph.ahead``);
* ``compiled_ahead``        those modules, or why none (``ahead.describe``; the runs load the same);
* ``runs``                  one row per run: ``dim``, ``n_per_side``, ``particles`` (both phases),
                            ``peak_rss_bytes`` (the child's own ``ru_maxrss``, by ``os.wait4``),
                            ``bytes_per_particle`` = (peak - baseline) / particles,
                            ``marginal_bytes_per_particle`` = (peak - fixed) / particles, ``pairs``
                            (gas-dust, from the summary's pair updates), ``bytes_per_pair`` likewise,
                            ``seconds`` (wall, the whole process), ``status`` ('ok' or the run's
                            error line, then null figures).

The summary's exact references are not asked for (``dustysph run --references``), as a user's run;
``--max-particles`` and ``--max-rows`` are raised to the run's (the other limits are the defaults).
A peak is of this machine, these library versions and this run's length (the frames it keeps);
nothing in the workflow runs it (about a minute and a half, most of it at 64^3).
"""

from __future__ import annotations

import argparse
import contextlib
import ctypes
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from . import ahead, colouring, continuity, drag, pressure, runner, viscosity
from .arguments import Parser
from .config import Limits, load_case
from .drag import DragModel
from .integrators import drag_only_step
from .model import Model
from .pairs import Box, cross_pairs, order_pairs
from .paths import CASES
from .state import Phase, State
from .storage import ArrayPool, empty

BENCH_SCHEMES = ("two_stage", "backward_euler")

C_SOURCE = r"""
#include <stdint.h>
/* n Gauss-Seidel sweeps of Monaghan (1997) (3.7)-(3.9) (scheme 0) or (4.7)-(4.10)
   (scheme 1) over the pairs in the given order (every second sweep backward when
   alternate: the order symmetric), 1D: the reference loop. */
void sweeps_1d(int64_t np_, const int64_t *restrict I, const int64_t *restrict J,
               const double *restrict dx, const double *restrict s,
               const double *restrict mg, const double *restrict md,
               double *restrict vg, double *restrict vd, double dt, int64_t n, int scheme, int alternate) {
  double h = dt / n;
  for (int64_t k = 0; k < n; k++) {
    int backward = alternate && (k % 2 == 1);
    for (int64_t q = 0; q < np_; q++) {
      int64_t p = backward ? np_ - 1 - q : q;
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
                                        ctypes.c_int, ctypes.c_int]
        self._lib.sweeps_1d.restype = None

    def sweeps(self, i, j, dx, s, m_g, m_d, v_g, v_d, dt, n, scheme, out=None, alternate=False):
        """Same signature and result as ``drag.pairwise_sweeps`` (1D): new arrays, or written into ``out``."""
        D, L = ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_int64)
        v_g, v_d = drag._outputs(v_g, v_d, out)
        keep = [np.ascontiguousarray(i, dtype=np.int64), np.ascontiguousarray(j, dtype=np.int64),
                np.ascontiguousarray(dx[:, 0], dtype=float), np.ascontiguousarray(s, dtype=float),
                np.ascontiguousarray(m_g, dtype=float), np.ascontiguousarray(m_d, dtype=float)]
        ptrs = [a.ctypes.data_as(L if a.dtype == np.int64 else D) for a in keep]
        self._lib.sweeps_1d(keep[0].size, *ptrs, v_g.ctypes.data_as(D), v_d.ctypes.data_as(D),
                            float(dt), int(n), int(scheme), int(bool(alternate)))
        return v_g, v_d

    def close(self):
        self._dir.cleanup()


def max_threads() -> int:
    """Threads the colour-group sweep can use: numba's pool (one per core by default), 1 without numba."""
    if not colouring.HAVE_NUMBA:
        return 1
    import numba

    return int(numba.config.NUMBA_NUM_THREADS)


def find_compiler() -> str | None:
    """gcc (or $CC) when it is on the PATH and can build the reference loop."""
    for name in (os.environ.get("CC"), "gcc"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def _best(samples):
    return min(samples), statistics.median(samples)


def _spread(samples) -> float:
    """(max - min) / median: how far apart the samples are."""
    return (max(samples) - min(samples)) / statistics.median(samples)


def _timed(fn, *args, **kwargs):
    t0 = time.perf_counter()
    out = fn(*args, **kwargs)
    return time.perf_counter() - t0, out


def build_lattice(n: int, scheme: str, sweeps: int, order: str, K: float):
    """The two-stream case with n particles per phase (dt, h, K as in Fig. 2)."""
    case = load_case(CASES / "two_streams.yaml",
                     [f"gas.n={n}", f"dust.n={n}", f"drag.K={K}", f"drag.scheme={scheme}",
                      f"drag.sweeps={sweeps}", f"drag.order={order}", "time.steps=1"])
    return case, case.scene.build(case)


LATTICE_H = 1.2  # h / dp of the 2D and 3D lattices
WARM_UP_ROUNDS = 2  # rounds of (step, sweeps, C loop) before the samples (the ends of the streams cross by the third step)


def build_lattice_nd(n: int, dim: int, scheme: str, sweeps: int, order: str, K: float):
    """The two streams on cubic lattices of round(n^(1/dim))^dim particles per phase, periodic [-1, 1]^dim.

    Gas on cell centres moving at 1.5 along x, dust half a spacing off along
    every axis moving at 0.5; rhohat = 0.5 for both, m = rhohat dp^dim,
    h = LATTICE_H dp, dt = 0.003.  Returns (model, state, dt).
    """
    side = max(2, int(round(n ** (1.0 / dim))))
    dp = 2.0 / side
    axis = -1.0 + (np.arange(side) + 0.5) * dp
    x_g = np.stack(np.meshgrid(*([axis] * dim), indexing="ij"), -1).reshape(-1, dim)
    x_d = x_g + 0.5 * dp
    x_d = -1.0 + np.mod(x_d + 1.0, 2.0)
    count = x_g.shape[0]

    def phase(x, v):
        vel = np.zeros((count, dim))
        vel[:, 0] = v
        return Phase(x=x, v=vel, m=np.full(count, 0.5 * dp**dim), rhohat=np.full(count, 0.5),
                     theta=np.full(count, 0.5))

    box = Box(np.full(dim, -1.0), np.full(dim, 1.0), periodic=True)
    model = Model(dim=dim, h=LATTICE_H * dp, rho_d=1.0, box=box,
                  drag=DragModel(K=K, scheme=scheme, sweeps=sweeps, order=order))
    return model, State(phase(x_g, 1.5), phase(x_d, 0.5)), 0.003


def _sweeper(order: str, threads: int, pool: ArrayPool, choice: "drag.ThreadChoice | None" = None):
    """The sweep of the step for this order: f(pairs, bounds, s, m_g, m_d, v_g, v_d, dt, sweeps, code).

    Its outputs come from ``pool``, as a model's do.  ``choice``: the colour-group sweep's thread count
    chosen call by call, as a model chooses it (``drag.ThreadChoice``); without it, always ``threads``.
    """
    def sweep(p, bounds, s, m_g, m_d, v_g, v_d, dt, n, code):
        out = empty(pool, v_g.shape), empty(pool, v_d.shape)
        if order == "colour":
            scheme = next(k for k, v in drag.PAIRWISE.items() if v == code)
            return drag.coloured_drag(scheme, p, bounds, s, m_g, m_d, v_g, v_d, dt, n, threads=threads, out=out,
                                      choice=choice)
        return drag.pairwise_sweeps(p.i, p.j, p.dx, s, m_g, m_d, v_g, v_d, dt, n, code, out=out,
                                    alternate=order == "symmetric")
    return sweep


def _ordered(pairs, order: str, pool=None):
    """(pairs in the sweep order, colour bounds or None), as ``Model.implicit_drag`` orders them."""
    if order == "colour":
        return colouring.colour_order(pairs, pool)
    return order_pairs(pairs, order, seed=0), None


def run_drag_bench(n: int, scheme: str = "two_stage", sweeps: int = 2, order: str = "gas_major",
                   K: float = 1000.0, repeat: int = 3, reference: bool = True, coloured: bool = True,
                   steps_per_sample: int = 1, dim: int = 1, threads: int = 1) -> dict:
    """Time one drag-only step on the two-stream lattice and its pieces; a flat dict."""
    if scheme not in BENCH_SCHEMES:
        raise ValueError(f"bench: scheme must be one of {BENCH_SCHEMES}, got {scheme!r}")
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else None
    t0 = time.perf_counter()
    if dim == 1:
        _, setup = build_lattice(n, scheme, sweeps, order, K)
        model, state, dt = setup.model, setup.state, setup.dt
    else:
        model, state, dt = build_lattice_nd(n, dim, scheme, sweeps, order, K)
    model = replace(model, drag=replace(model.drag, threads=threads))
    build_seconds = time.perf_counter() - t0
    code = drag.PAIRWISE[scheme]
    g, d = state.gas, state.dust
    outputs = ArrayPool()  # the outputs of the sweeps and of the C loop, reused as a model reuses its own
    # --threads T: the model's choice (at most T, never slower than one thread, drag.ThreadChoice), and T
    # forced, both timed
    choice = drag.ThreadChoice(threads) if threads > 1 else None
    sweep = _sweeper(order, threads, outputs, choice)

    # The inputs of the sweep, as a step makes them (positions at the half step).
    xg_mid, xd_mid = g.x + 0.5 * dt * g.v, d.x + 0.5 * dt * d.v
    if model.box is not None and model.box.periodic:
        xg_mid = model.box.lo + np.mod(xg_mid - model.box.lo, model.box.length)
        xd_mid = model.box.lo + np.mod(xd_mid - model.box.lo, model.box.length)
    raw = cross_pairs(xg_mid, xd_mid, model.radius, model.box, pool=outputs)
    pairs, bounds = _ordered(raw, order, outputs)
    s = drag.coefficients(model.drag, pairs, g, d, model.h, model.dim, out=outputs.take(len(pairs)))
    sweep_args = (pairs, bounds, s, g.m, d.m, g.v, d.v, dt, sweeps, code)
    sweep(*sweep_args)  # warm-up: loads the compiled code
    one_thread = _sweeper(order, 1, outputs) if threads > 1 else None
    forced = _sweeper(order, threads, outputs) if threads > 1 else None
    if choice is not None:  # the choice's first calls try both counts: made before the samples
        while choice.calls < 2 * choice.PROBES:
            sweep(*sweep_args)

    ref, ref_info = None, {}
    compiler = find_compiler() if reference and dim == 1 else None
    if reference and dim != 1:
        ref_info["reference_c_status"] = "skipped: the C reference loop is 1D"
    elif reference and compiler is None:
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

    def sample_round(st):
        """One sample of each: the step(s), our sweeps (and on one thread), the C loop."""
        t1 = time.perf_counter()
        for _ in range(steps_per_sample):
            st = drag_only_step(model, st, dt)
        times = [(time.perf_counter() - t1) / steps_per_sample]
        outs = []
        for fn in (sweep, one_thread, forced):
            if fn is not None:
                t, v = _timed(fn, *sweep_args)
                times.append(t)
                outs.append(v)
        if ref is not None:
            t, v = _timed(ref.sweeps, pairs.i, pairs.j, pairs.dx, s, g.m, d.m, g.v, d.v, dt, sweeps, code,
                          out=(empty(outputs, g.v.shape), empty(outputs, d.v.shape)), alternate=order == "symmetric")
            times.append(t)
            outs.append(v)
        return st, times, outs

    # The samples continue one run, so no step sees positions twice.  The first rounds fill the
    # model's storage and bring the heap to its working size; they are not sampled (the first step
    # is timed apart).
    first_step, st = _timed(drag_only_step, model, state, dt)
    for _ in range(WARM_UP_ROUNDS):
        st = sample_round(st)[0]  # (keeping none of its outputs, whose storage the next rounds reuse)
    samples, outs = [], None
    for _ in range(repeat):
        outs = None  # (the last round's outputs: their storage is reused by this one)
        st, times, outs = sample_round(st)
        samples.append(times)
    columns = list(zip(*samples))
    step_t, sweep_t = list(columns[0]), list(columns[1])
    one_t = list(columns[2]) if one_thread is not None else []
    forced_t = list(columns[3]) if forced is not None else []
    ref_t = list(columns[-1]) if ref is not None else []
    ours = outs[0]
    single = outs[1] if one_thread is not None else None
    theirs = outs[-1] if ref is not None else None
    del raw
    storage = model.pool.nbytes
    pf_t, ord_t, s_t = [], [], []
    model._pair_cache.clear()  # its storage is now idle:
    pool = model.pool  # the search into the storage the steps used, as a model does
    for k in range(repeat + 1):
        # the search itself, not Model's cache of recent pair lists
        tp, found = _timed(cross_pairs, xg_mid, xd_mid, model.radius, model.box, pool=pool)
        to, _ = _timed(_ordered, found, order, pool)
        tc, _ = _timed(drag.coefficients, model.drag, pairs, g, d, model.h, model.dim, out=pool.take(len(pairs)))
        if k:  # the first fills the storage
            pf_t.append(tp)
            ord_t.append(to)
            s_t.append(tc)
        del found

    n_pairs = len(pairs)
    updates = sweeps * n_pairs
    step_min, step_med = _best(step_t)
    sw_min, sw_med = _best(sweep_t)
    pf_min, pf_med = _best(pf_t)
    out = {
        "n_per_phase": int(g.n),
        "dim": dim,
        "n_pairs": n_pairs,
        "pairs_per_particle": n_pairs / g.n,
        "scheme": scheme,
        "sweeps": sweeps,
        "order": order,
        "threads": threads,
        "K": K,
        "dt": dt,
        "h_over_dp": LATTICE_H if dim > 1 else model.h / setup.dp,
        "periodic": bool(model.box is not None and model.box.periodic),
        "repeat": repeat,
        "steps_per_sample": steps_per_sample,
        "load_average": load,
        "compiled_sweep": bool(drag.HAVE_NUMBA),
        "first_step_seconds": first_step,
        "seconds_per_step": step_min,
        "seconds_per_step_median": step_med,
        "seconds_per_step_spread": _spread(step_t),
        "seconds_per_step_samples": step_t,
        "sweeps_seconds": sw_min,
        "sweeps_seconds_median": sw_med,
        "sweeps_seconds_spread": _spread(sweep_t),
        "sweeps_seconds_samples": sweep_t,
        "pair_updates_per_s": updates / sw_min,
        "pair_finding_seconds": pf_min,
        "pair_finding_seconds_median": pf_med,
        "ordering_seconds": min(ord_t),
        "coefficients_seconds": min(s_t),
        "step_over_sweeps": step_med / sw_med,
        "pair_finding_over_sweeps": pf_med / sw_med,
        "overhead_seconds_per_step": step_min - sw_min,
        "overhead_in_sweeps": (step_min - sw_min) / sw_min * sweeps,
        "pair_finding_in_sweeps": pf_min / sw_min * sweeps,
        "pair_storage_bytes": storage,
        "pair_list_bytes": int(sum(a.nbytes for a in (pairs.i, pairs.j, pairs.dx, pairs.r))),
        "build_seconds": build_seconds,
    }
    if one_t:
        o_min, o_med = _best(one_t)
        out.update({"sweeps_seconds_one_thread": o_min, "sweeps_seconds_one_thread_median": o_med,
                    "thread_speedup": o_med / sw_med,
                    # the threads every call forced to T, against one thread (what the choice guards against)
                    "sweeps_seconds_forced_threads_median": statistics.median(forced_t),
                    "forced_thread_speedup": o_med / statistics.median(forced_t),
                    "threads_chosen": choice.best(), "thread_fallback": choice.fell_back,
                    "thread_calls": {str(k): v for k, v in sorted(choice.used.items())},
                    "threads_max_abs_difference": float(max(np.abs(single[0] - ours[0]).max(),
                                                            np.abs(single[1] - ours[1]).max()))})
    else:
        out.update({"sweeps_seconds_one_thread": None, "thread_speedup": None})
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
        tcol, colour = _timed(colouring.edge_colouring, pairs.i, pairs.j, True, outputs)
        tgrp, (cp, cbounds) = _timed(colouring.group_by_colour, pairs, colour, outputs)
        cs = drag.coefficients(model.drag, cp, g, d, model.h, model.dim)
        args = (cp.i, cp.j, cp.dx, cs, cbounds, g.m, d.m, g.v, d.v, dt, sweeps, code)
        tcs, vc = _timed(drag.coloured_sweeps, *args)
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


def order_cost(n: int, scheme: str = "two_stage", sweeps: int = 2, K: float = 1000.0, repeat: int = 7,
               orders=("gas_major", "symmetric")) -> dict:
    """The sweeps of one drag step in each pair order, on the same pairs of the 1D two-stream lattice, timed
    in CPU seconds of this thread (``time.thread_time``: what the sweep itself spent, not the time other
    processes held the core) and interleaved: ``repeat`` rounds, each sweeping in every order, the first
    order of a round turning round by round.  Returns {order: best CPU seconds}, {order: the samples} and
    the pair updates of one sweep set; the best of interleaved samples on the CPU clock is what a busy
    machine leaves of the cost (its wall-clock medians came out 1.07 and 1.16 apart for the same work)."""
    _, setup = build_lattice(n, scheme, sweeps, "gas_major", K)
    model, state, dt = setup.model, setup.state, setup.dt
    g, d = state.gas, state.dust
    pool = ArrayPool()
    xg_mid, xd_mid = g.x + 0.5 * dt * g.v, d.x + 0.5 * dt * d.v
    pairs = order_pairs(cross_pairs(xg_mid, xd_mid, model.radius, model.box, pool=pool), "gas_major")
    s = drag.s_coefficients(pairs, K, g.rhohat, d.rhohat, model.h, model.dim, model.drag.eta2)
    sweepers = {order: _sweeper(order, 1, pool) for order in orders}
    args = (pairs, None, s, g.m, d.m, g.v, d.v, dt, sweeps, drag.PAIRWISE[scheme])
    for sweep in sweepers.values():  # warm-up: loads the compiled code, fills the storage
        sweep(*args)
    samples = {order: [] for order in orders}
    for k in range(repeat):
        for order in orders[k % len(orders):] + orders[:k % len(orders)]:
            t0 = time.thread_time()
            sweepers[order](*args)
            samples[order].append(time.thread_time() - t0)
    return {"best": {o: min(v) for o, v in samples.items()}, "samples": samples, "pair_updates": sweeps * len(pairs)}


STEP_PARTS = ("pair_finding", "density", "forces", "drag_sweeps", "bookkeeping")
# What each part of ``step_bench`` times (exclusive: a part's calls into another part count there):
STEP_CALLS = {
    "pair_finding": ((Model, "_cached_pairs"),),  # the cached lists, the skin list's filter or a new search
    "density": ((Model, "kernel_F"), (Model, "summation_fields")),  # F of (2.8); (2.10) and dust summation
    "forces": ((pressure, "isothermal_pressure"), (pressure, "gas_gas_acceleration"),
               (pressure, "gas_dust_acceleration"), (viscosity, "monaghan_pi"),
               (continuity, "continuity_rate"), (continuity, "void_fraction_rate")),  # (2.5), (2.6), (2.11)
    "drag_sweeps": ((Model, "implicit_drag"),),  # sweep order, coefficients (3.3), the sweeps, the energy check
    "bookkeeping": ((runner, "advance"),),  # the whole step: what no other part holds (updates, checks, storage)
}


class PartClock:
    """Exclusive CPU time per part of a step: each wrapped call's time less that of the wrapped calls
    it makes, so that the parts of a step add up to the step (the outermost call, ``runner.advance``)."""

    def __init__(self, clock=time.process_time):
        self.clock = clock
        self.seconds = dict.fromkeys(STEP_PARTS, 0.0)
        self.total = 0.0  # the outermost calls' own times
        self._stack: list[list] = []  # [part, start, time of the wrapped calls inside]

    def wrap(self, fn, part: str):
        def timed(*args, **kwargs):
            self._stack.append([part, self.clock(), 0.0])
            try:
                return fn(*args, **kwargs)
            finally:
                name, t0, inner = self._stack.pop()
                elapsed = self.clock() - t0
                self.seconds[name] += elapsed - inner
                if self._stack:
                    self._stack[-1][2] += elapsed
                else:
                    self.total += elapsed
        return timed

    @contextlib.contextmanager
    def installed(self):
        """The calls of STEP_CALLS timed for the duration (their module and class attributes replaced)."""
        saved = [(owner, name, owner.__dict__[name]) for calls in STEP_CALLS.values() for owner, name in calls]
        try:
            for part, calls in STEP_CALLS.items():
                for owner, name in calls:
                    setattr(owner, name, self.wrap(owner.__dict__[name], part))
            yield self
        finally:
            for owner, name, fn in saved:
                setattr(owner, name, fn)


def step_setup(case_path: Path, dim: int, n: int, sets=()):
    """The case at n particles per side per phase in ``dim`` dimensions (``--set`` overrides after)."""
    case = load_case(case_path, [f"domain.dim={dim}", f"gas.n={n}", f"dust.n={n}", *sets])
    return runner.build(case)


def step_bench(setup, steps: int = 3, repeat: int = 5, warm_up: int = 2) -> dict:
    """CPU time of the steps of a run, in microseconds per particle-step, split into STEP_PARTS.

    The run continues from sample to sample (as a real run: the pair lists' cache and skin lists
    see new positions every step), after ``warm_up`` steps that compile and fill the storage.
    Returns the samples (``repeat`` of ``steps`` steps each) and the sample whose total is the median
    (its parts add up to it); see the module docstring.
    """
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else None
    case_factor, rtol = 1e3, 1e-6  # (the runaway checks of a run; their values do not change the cost)
    state = setup.state
    vref = runner.reference_speed(setup)
    particles = state.gas.n + state.dust.n

    def advance(st):
        new, reason = runner.advance(setup, st, case_factor, rtol, vref)
        if reason:
            raise RuntimeError(f"the run diverged: {reason}")
        return new

    with np.errstate(all="ignore"):
        for _ in range(warm_up):
            state = advance(state)
        samples = []
        for _ in range(repeat):
            clock = PartClock()
            with clock.installed():
                for _ in range(steps):
                    state = advance(state)
            scale = 1e6 / (particles * steps)
            samples.append({"total": clock.total * scale, **{p: clock.seconds[p] * scale for p in STEP_PARTS}})
    totals = [s["total"] for s in samples]
    median = sorted(range(repeat), key=lambda k: totals[k])[(repeat - 1) // 2]
    parts = {p: samples[median][p] for p in STEP_PARTS}
    return {
        "particles": particles, "steps_per_sample": steps, "repeat": repeat, "warm_up_steps": warm_up,
        "clock": "process_time (CPU seconds of this process, every thread)",
        "us_per_particle_step": samples[median]["total"], "parts_us_per_particle_step": parts,
        "slowest_part": max(parts, key=parts.get),
        "part_medians_us_per_particle_step": {p: statistics.median(s[p] for s in samples) for p in STEP_PARTS},
        "total_median_us_per_particle_step": statistics.median(totals), "total_spread": _spread(totals),
        "samples": samples, "load_average": load, "compiled": bool(drag.HAVE_NUMBA),
    }


def _at_least(minimum: int, words: str):
    """An argparse type: a whole number >= minimum (``words`` names it in the error)."""
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {words}, got {text!r}") from None
        if v < minimum:
            raise argparse.ArgumentTypeError(f"expected {words}, got {v}")
        return v
    return parse


_positive_int = _at_least(1, "a positive integer")
_count = _at_least(0, "a whole number >= 0")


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


@contextlib.contextmanager
def competing(n: int):
    """n busy processes (a Python loop each, on any core) for the duration: a loaded machine, for
    ``--compete`` (the colour sweep's threads must not lose to one thread there, ``drag.ThreadChoice``)."""
    procs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(n)]
    try:
        yield procs
    finally:
        for p in procs:
            p.kill()
        for p in procs:
            p.wait()


MEMORY_SIZES = (16, 32, 64)  # per side in 3D: 8,192 to 524,288 particles


def comparable_side(n3: int, dim: int) -> int:
    """Particles per side in ``dim`` dimensions for about ``n3``^3 particles per phase (n^3 in 1D, round(n^1.5) in 2D)."""
    return {1: n3**3, 2: round(n3**1.5), 3: n3}[dim]


# A fresh interpreter that runs argv[1] (JSON) as its only child: RUSAGE_CHILDREN is then that child's alone.
_PEAK_OF_CHILD = (  # (a line of its own for each statement, none at the start of a line of this file: the
    # import scanner of dustysph.codebase reads this module's imports from its text)
    "import json, resource, subprocess, sys\n"
    "argv, timeout = json.loads(sys.argv[1]), float(sys.argv[2])\n"
    "try:\n"
    "    p = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, timeout=timeout)\n"
    "    rc, err = p.returncode, p.stderr\n"
    "except subprocess.TimeoutExpired:\n"
    "    rc, err = -1, f'stopped after {timeout:g} s (--timeout)'\n"
    "lines = err.strip().splitlines()\n"
    "print(json.dumps([rc, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024, "
    "lines[-1] if lines else '']))\n")


def _child_peak(argv: list[str], timeout: float) -> tuple[int, int, str, float]:
    """(exit status, peak resident set in bytes, last stderr line, wall seconds) of ``argv`` in a process of its own."""
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", _PEAK_OF_CHILD, json.dumps(argv), str(timeout)],
                          capture_output=True, text=True)
    seconds = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"the memory probe failed: {proc.stderr.strip().splitlines()[-1:]}")
    rc, peak, last = json.loads(proc.stdout)
    return rc, peak, last, seconds


def run_memory_bench(sizes=MEMORY_SIZES, dims=(1, 2, 3), steps: int = 10, timeout: float = 1800.0) -> dict:
    """The peak memory of the dustybox at each size and dimension, each in a fresh interpreter (see the module)."""
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else None
    python = [sys.executable, "-m", "dustysph"]
    rc, baseline, last, _ = _child_peak([*python, "--version"], timeout)
    if rc != 0:
        raise RuntimeError(f"python -m dustysph --version failed: {last}")
    case = CASES / "dustybox.yaml"
    every = load_case(case)["output.every"]
    rows = []
    with tempfile.TemporaryDirectory(prefix="dustysph-bench-memory-") as tmp:

        def run(dim, n):
            out = Path(tmp) / f"d{dim}_n{n}"
            sets = {"domain.dim": dim, "gas.n": n, "dust.n": n, "time.steps": steps, "time.t_end": ""}
            rows = 2 * n**dim * (steps // every + 2)
            argv = [*python, "run", str(case), "--out", str(out), "--no-progress",
                    "--max-particles", str(max(Limits.particles, 2 * n**dim)), "--max-rows", str(max(Limits.rows, rows)),
                    *(a for k, v in sets.items() for a in ("--set", f"{k}={v}"))]
            return out, *_child_peak(argv, timeout)

        _, rc, fixed, last, _ = run(1, 16)
        if rc != 0:
            raise RuntimeError(f"the smallest run (1D, 16 particles per phase) failed: {last}")
        for n3 in sizes:
            for dim in dims:
                n = comparable_side(n3, dim)
                out, rc, peak, last, seconds = run(dim, n)
                particles = 2 * n**dim
                row = {"dim": dim, "n_per_side": n, "particles": particles, "steps": steps,
                       "seconds": round(seconds, 2), "status": "ok" if rc == 0 else (last or f"exit status {rc}"),
                       "peak_rss_bytes": None, "bytes_per_particle": None, "marginal_bytes_per_particle": None,
                       "pairs": None, "bytes_per_pair": None}
                if rc == 0:
                    summary = json.loads((out / "summary.json").read_text())
                    drag = summary["case"]["drag"]
                    pairs = summary["pair_updates"] // (drag["sweeps"] * steps) if steps else 0
                    above = peak - baseline
                    row.update(peak_rss_bytes=peak, bytes_per_particle=round(above / particles, 1), pairs=pairs,
                               marginal_bytes_per_particle=round((peak - fixed) / particles, 1),
                               bytes_per_pair=round(above / pairs, 1) if pairs else None)
                shutil.rmtree(out, ignore_errors=True)  # (the next run's disk, not its memory)
                rows.append(row)
    return {"benchmark": "memory", "case": "cases/dustybox.yaml", "steps": steps, "baseline_bytes": baseline,
            "fixed_bytes": fixed, "compiled_ahead": ahead.describe(),
            "baseline_command": "python -m dustysph --version", "runs": rows, "load_average": load}


def _sizes(text: str) -> tuple[int, ...]:
    """'16,32,64': particles per side in 3D, each >= 5 (the case's kernel, 2h = 2.4 dx, within half the box)."""
    try:
        sizes = tuple(int(t) for t in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected sizes per side like 16,32,64, got {text!r}") from None
    if not sizes or min(sizes) < 5:
        raise argparse.ArgumentTypeError(f"expected sizes per side >= 5 (2h = 2.4 dx must be less than half the "
                                         f"box), got {text!r}")
    return sizes


def _dims(text: str) -> tuple[int, ...]:
    dims = tuple(t.strip() for t in text.split(","))
    if not dims or any(d not in ("1", "2", "3") for d in dims):
        raise argparse.ArgumentTypeError(f"expected dimensions among 1,2,3, got {text!r}")
    return tuple(int(d) for d in dims)


def _cmd_memory(args) -> int:
    try:
        result = run_memory_bench(args.sizes, args.dims, args.steps, args.timeout)
    except RuntimeError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(json.dumps(result, indent=2, sort_keys=True))
    return 0


def _add_memory_arguments(p) -> None:
    p.add_argument("--sizes", type=_sizes, default=MEMORY_SIZES,
                   help="particles per side in 3D, comma-separated; 1D and 2D runs take the same particles per "
                        "phase (default 16,32,64)")
    p.add_argument("--dims", type=_dims, default=(1, 2, 3), help="dimensions, comma-separated (default 1,2,3)")
    p.add_argument("--steps", type=_nonnegative_int, default=10, help="steps of each run (default 10)")
    p.add_argument("--timeout", type=_positive_float, default=1800.0,
                   help="seconds a run may take before it is stopped (default 1800)")


def _nonnegative_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if v < 0:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 0, got {v}")
    return v


def _cmd_bench(args) -> int:
    """``dustysph bench --memory`` (the memory benchmark with its defaults), ``--species`` (``species_bench``),
    else a benchmark's name is needed."""
    if args.species is not None:
        from . import species_bench

        return species_bench.command(args)
    if not args.memory:
        args.bench_parser.error("name a benchmark (drag, step, memory) or give --memory or --species")
    return _cmd_memory(args)


def _cmd_step(args) -> int:
    from .case import CaseError

    if not args.case.is_file():
        print(f"error: --case: no such case file: {args.case}", file=sys.stderr)
        return 2
    try:
        setup = step_setup(args.case, args.dim, args.n, args.set)
        result = step_bench(setup, args.steps, args.repeat, args.warm_up)
    except CaseError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except MemoryError:
        print(f"error: --n: not enough memory for {args.n}^{args.dim} particles per phase", file=sys.stderr)
        return 2
    except RuntimeError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    result.update(case=str(args.case), dim=args.dim, n_per_side=args.n, sets=list(args.set))
    print(json.dumps(result, indent=2, sort_keys=True))
    return 0


def _cmd_drag(args) -> int:
    if args.threads > 1 and args.order != "colour":
        args.parser.error("--threads: only the colour-group sweep runs on threads (use it with --order colour)")
    if args.threads > max_threads():
        args.parser.error(f"--threads: at most {max_threads()} threads here (numba's pool), got {args.threads}")
    try:
        with competing(args.compete):
            result = run_drag_bench(args.n, args.scheme, args.sweeps, args.order, args.K, args.repeat,
                                    reference=not args.no_reference, coloured=not args.no_colouring,
                                    dim=args.dim, threads=args.threads)
    except MemoryError:
        print(f"error: --n: not enough memory for {args.n} particles per phase", file=sys.stderr)
        return 2
    result["competing_processes"] = args.compete
    print(json.dumps(result, indent=2, sort_keys=True))
    return 0


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Add ``bench`` (with its ``drag`` benchmark) to the CLI's subparsers."""
    from .pairs import ORDERS

    bench = subparsers.add_parser("bench", help="benchmarks (prints JSON)")
    bench.add_argument("--memory", action="store_true",
                       help="the memory benchmark with its defaults (the same as dustysph bench memory)")
    _add_memory_arguments(bench)
    from . import species_bench

    species_bench.add_arguments(bench, _at_least)
    bench.set_defaults(func=_cmd_bench, bench_parser=bench)
    sub = bench.add_subparsers(dest="benchmark", required=False, parser_class=type(bench))
    p = sub.add_parser("drag", help="one drag step on the two-stream lattice, against a C reference loop (1D)")
    p.add_argument("--n", type=_lattice_size, default=100_000,
                   help="particles per phase (default 1e5; in 2D/3D rounded to a square/cubic lattice)")
    p.add_argument("--dim", type=int, choices=(1, 2, 3), default=1, help="dimensions (default 1)")
    p.add_argument("--threads", type=_positive_int, default=1,
                   help="threads of the colour-group sweep, --order colour (default 1)")
    p.add_argument("--scheme", choices=BENCH_SCHEMES, default="two_stage")
    p.add_argument("--sweeps", type=_positive_int, default=2)
    p.add_argument("--order", choices=ORDERS, default="gas_major", help="pair order of a sweep")
    p.add_argument("--K", type=_positive_float, default=1000.0, help="drag coefficient (default 1000, Fig. 2)")
    p.add_argument("--repeat", type=_positive_int, default=3, help="timing samples; the minimum is reported")
    p.add_argument("--no-reference", action="store_true", help="skip the compiled C reference loop")
    p.add_argument("--no-colouring", action="store_true", help="skip the edge colouring and the numpy sweep")
    p.add_argument("--compete", type=_count, default=0, metavar="N",
                   help="run N busy processes beside the benchmark (a loaded machine; default 0)")
    p.set_defaults(func=_cmd_drag, parser=p)
    st = sub.add_parser("step", help="the CPU time of a run's whole steps in microseconds per particle-step, "
                                     "split into pair finding, density, forces, drag sweeps and bookkeeping")
    st.add_argument("--case", type=Path, default=CASES / "dustywave.yaml",
                    help="the case file (default cases/dustywave.yaml)")
    st.add_argument("--dim", type=int, choices=(1, 2, 3), default=3, help="dimensions (default 3)")
    st.add_argument("--n", type=_at_least(2, "particles per side >= 2"), default=32,
                    help="particles per side per phase (default 32: 32^3 per phase in 3D)")
    st.add_argument("--steps", type=_positive_int, default=3, help="steps of each sample (default 3)")
    st.add_argument("--repeat", type=_positive_int, default=5, help="samples; the median is reported (default 5)")
    st.add_argument("--warm-up", type=_count, default=2, help="steps before the samples (default 2)")
    st.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a case key")
    st.set_defaults(func=_cmd_step)
    m = sub.add_parser("memory", help="the peak memory of the 3D dustybox at 16^3, 32^3, 64^3 per phase (and 1D, "
                                      "2D at as many particles), each run in a fresh interpreter, in bytes per "
                                      "particle above the interpreter's")
    _add_memory_arguments(m)
    m.set_defaults(func=_cmd_memory)
    return bench


def main(argv=None) -> int:
    """``python -m dustysph.bench drag ...``: the same as ``dustysph bench drag ...`` (``memory``, ``--memory`` too)."""
    parser = Parser(prog="dustysph bench")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    add_parser(sub)
    args = parser.parse_args(["bench", *(sys.argv[1:] if argv is None else argv)])
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
