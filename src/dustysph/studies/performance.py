"""Scaling of the drag step with N in 1D and 3D, the threaded colour sweep, against a compiled C loop.

The declaration is ``workflow/studies/performance.yaml`` (the benchmark's parameters under
``config:``); the 3D slope up to 1e6 per phase (~7 GB, a few minutes) is

    python -m dustysph.studies measure --declaration workflow/studies/performance.yaml --out DIR \
        --config '{"three_d": {"n": [1000, 10000, 100000, 1000000]}}'

(a count the config gives no ``repeat`` for takes its largest count's, one step per sample).

Runs the drag benchmark (``dustysph.bench``, the same code as
``dustysph bench drag``):

* 1D, the two-stream lattice, N = 1e3 ... 1e6 particles per phase: the time
  per step, its pieces and the rates of our sweep, of the numpy colour-group
  sweep and of a single-core ``gcc -O3`` sequential loop;
* 3D (``--dim 3``), the periodic two-stream lattices, N up to ``n_3d``;
* the colour-group sweep at the largest 1D N on ``threads`` threads against
  one thread (``--order colour --threads T``), when the machine has them;
* the symmetric order (issue 14) against gas-major at one N (``--order symmetric``);

with the log-log slopes of time per step against N and the goals of the
speed issue as 0/1 flags (``goal_*``): a whole 1D step at most 2x its sweeps
with a spread under 20 %, in 3D at 1e5 per phase pair finding at most 3x and
the step at most 5x the sweeps, at least 1.5x from two threads, slopes within
1 +- 0.05.  Every number here is a timing of this machine at this moment (the
1-minute load average is recorded beside each row), so the goals are judged
on a quiet machine; the study runs alone for that reason (``resources: exclusive``),
its threads set by its declaration (``threads_env``).  Not a set of case runs:
the benchmark builds its lattices itself, the 1D one from ``cases/two_streams.yaml``.
Writes results/metrics/performance.json and the table scaling (its figure:
``dustysph.plots.performance``).
"""

from __future__ import annotations

import copy
import platform

import numpy as np
import pandas as pd

from .. import bench
from . import base

SAMPLE_KEYS = ("seconds_per_step_samples", "sweeps_seconds_samples", "thread_calls")  # lists, a dict: kept out of the table


def loglog_slope(n, t) -> float:
    return float(np.polyfit(np.log(np.asarray(n, float)), np.log(np.asarray(t, float)), 1)[0])


def _row(result: dict) -> dict:
    return {k: v for k, v in result.items() if k not in SAMPLE_KEYS}


def _series(rows: pd.DataFrame, suffix: str) -> dict:
    """N, the median time per step at each N and the log-log slope (None from one N)."""
    n, t = rows["n_per_phase"], rows["seconds_per_step_median"]
    return {f"n_values{suffix}": [int(x) for x in n], f"seconds_per_step{suffix}": [float(x) for x in t],
            f"slope_seconds_per_step{suffix}": loglog_slope(n, t) if len(rows) > 1 else None}


def _headline(row, suffix: str) -> dict:
    """The figures of the largest N: times (medians), their ratios, the spread, the load."""
    keys = {"n_max": "n_per_phase", "n_pairs_max": "n_pairs"}
    out = {f"{k}{suffix}": int(row[c]) for k, c in keys.items()}
    for key, col in (("seconds_per_step", "seconds_per_step_median"), ("sweeps_seconds", "sweeps_seconds_median"),
                     ("pair_finding_seconds", "pair_finding_seconds_median"), ("step_over_sweeps", "step_over_sweeps"),
                     ("pair_finding_over_sweeps", "pair_finding_over_sweeps"),
                     ("seconds_per_step_spread", "seconds_per_step_spread")):
        out[f"{key}_max_n{suffix}"] = float(row[col])
    out[f"load_average_max_n{suffix}"] = row["load_average"]
    return out


def benchmark_config(config: dict) -> dict:
    """The study's config with its per-N samples keyed by int (a --config override's JSON keys are
    strings); a 3D count without its own takes the largest count's repeats and one step per sample."""
    cfg = copy.deepcopy(config)
    for section in (cfg, cfg["three_d"]):
        section["repeat"] = {int(k): int(v) for k, v in section["repeat"].items()}
        section["steps_per_sample"] = {int(k): int(v) for k, v in section["steps_per_sample"].items()}
    c3 = cfg["three_d"]
    for n in c3["n"]:
        c3["repeat"].setdefault(n, c3["repeat"][max(c3["repeat"])])
        c3["steps_per_sample"].setdefault(n, 1)
    missing = [n for n in cfg["n"] if n not in cfg["repeat"] or n not in cfg["steps_per_sample"]]
    if missing:
        raise ValueError(f"config performance.repeat: no repeat or steps_per_sample for n = {missing[0]}")
    return cfg


def measure(study) -> dict:
    """The benchmark at every N, the threads and the symmetric order; the table scaling."""
    cfg = benchmark_config(study.config)
    rows = []
    for n in cfg["n"]:
        rows.append(_row(bench.run_drag_bench(n, cfg["scheme"], cfg["sweeps"], "gas_major", cfg["K"], cfg["repeat"][n],
                                              reference=True, coloured=n <= cfg["coloured_up_to"],
                                              steps_per_sample=cfg["steps_per_sample"][n])))
    c3 = cfg["three_d"]
    for n in c3["n"]:
        rows.append(_row(bench.run_drag_bench(n, cfg["scheme"], cfg["sweeps"], "gas_major", cfg["K"], c3["repeat"][n],
                                              reference=False, coloured=False,
                                              steps_per_sample=c3["steps_per_sample"][n], dim=3)))
    ct = cfg["colour_threads"]
    threads = min(int(ct["threads"]), bench.max_threads())
    if threads > 1:
        rows.append(_row(bench.run_drag_bench(ct["n"], cfg["scheme"], cfg["sweeps"], "colour", cfg["K"], ct["repeat"],
                                              reference=False, coloured=False, threads=threads)))
    frame = pd.DataFrame(rows)
    sym = symmetric_cost(cfg)
    one = frame[(frame["dim"] == 1) & (frame["order"] == "gas_major")]
    three = frame[frame["dim"] == 3]
    big = one.iloc[-1]
    m = {"machine": platform.processor() or platform.machine(), **_series(one, ""), **_headline(big, "")}
    m.update({
        "slope_sweeps": loglog_slope(one["n_per_phase"], one["sweeps_seconds_median"]),
        "pair_updates_per_s": float(big["pair_updates_per_s"]),
        "sweeps_seconds_spread_max_n": float(big["sweeps_seconds_spread"]),
        "repeat_max_n": int(big["repeat"]),
        "coefficients_seconds_max_n": float(big["coefficients_seconds"]),
        "ordering_seconds_max_n": float(big["ordering_seconds"]),
        "overhead_seconds_per_step_max_n": float(big["seconds_per_step_median"] - big["sweeps_seconds_median"]),
        "overhead_in_sweeps_max_n": float((big["step_over_sweeps"] - 1.0) * big["sweeps"]),
        "pair_finding_in_sweeps_max_n": float(big["pair_finding_over_sweeps"] * big["sweeps"]),
        "pair_storage_bytes_max_n": int(big["pair_storage_bytes"]),
        "pair_list_bytes_max_n": int(big["pair_list_bytes"]),
        "reference_c_status": str(big["reference_c_status"]),
        "compiled_sweep": bool(big["compiled_sweep"]),
    })
    if not three.empty:
        m.update({**_series(three, "_3d"), **_headline(three.iloc[-1], "_3d"),
                  "pairs_per_particle_3d": float(three.iloc[-1]["pairs_per_particle"])})
    col = frame[frame["order"] == "colour"]
    if not col.empty:
        c = col.iloc[-1]
        m.update({"threads": int(c["threads"]), "n_threads_row": int(c["n_per_phase"]),
                  "colour_sweeps_seconds_threads": float(c["sweeps_seconds_median"]),
                  "colour_sweeps_seconds_one_thread": float(c["sweeps_seconds_one_thread_median"]),
                  "thread_speedup": float(c["thread_speedup"]),
                  # every call on `threads` threads (drag.ThreadChoice not asked), and the count the choice kept
                  "forced_thread_speedup": float(c["forced_thread_speedup"]),
                  "threads_chosen": int(c["threads_chosen"]),
                  "threads_max_abs_difference": float(c["threads_max_abs_difference"]),
                  "colour_seconds_per_step": float(c["seconds_per_step_median"]),
                  "colour_ordering_seconds": float(c["ordering_seconds"]),
                  "load_average_threads": c["load_average"]})
    if big.get("ratio_to_reference_c") is not None and np.isfinite(big["ratio_to_reference_c"]):
        m["reference_c_pair_updates_per_s"] = float(big["reference_c_pair_updates_per_s"])
        m["ratio_to_reference_c"] = float(big["ratio_to_reference_c"])
        m["reference_c_max_abs_difference"] = float(big["reference_c_max_abs_difference"])
        m["ratios_to_reference_c"] = [float(x) for x in one["ratio_to_reference_c"]]
    if "coloured_pair_updates_per_s" in one and np.isfinite(big.get("coloured_pair_updates_per_s", np.nan)):
        m["coloured_pair_updates_per_s"] = float(big["coloured_pair_updates_per_s"])
        m["coloured_over_reference_c"] = float(big["coloured_pair_updates_per_s"] / big["reference_c_pair_updates_per_s"])
        m["colouring_seconds_max_n"] = float(big["colouring_seconds"])
        m["colours"] = int(big["colours"])
        m["max_degree"] = int(big["max_degree"])
        m["coloured_max_abs_difference"] = float(big["coloured_max_abs_difference"])
    m.update(sym)
    goals = cfg["goals"]
    m["quality_rate_ratio_ok"] = int(m.get("ratio_to_reference_c", 0.0) >= goals["rate_ratio_to_c"])
    m["quality_slope_ok"] = int(abs(m["slope_seconds_per_step"] - 1.0) <= goals["slope_tolerance"])
    m["goal_step_over_sweeps_ok"] = int(m["step_over_sweeps_max_n"] <= goals["step_over_sweeps"]
                                        and m["seconds_per_step_spread_max_n"] < goals["spread"])
    if "n_max_3d" in m:
        m["goal_3d_pair_finding_ok"] = int(m["pair_finding_over_sweeps_max_n_3d"] <= goals["pair_finding_over_sweeps_3d"])
        m["goal_3d_step_ok"] = int(m["step_over_sweeps_max_n_3d"] <= goals["step_over_sweeps_3d"])
        if m["slope_seconds_per_step_3d"] is not None:
            m["goal_slope_3d_ok"] = int(abs(m["slope_seconds_per_step_3d"] - 1.0) <= goals["slope_tolerance"])
    if "thread_speedup" in m:
        m["goal_thread_speedup_ok"] = int(m["thread_speedup"] >= goals["thread_speedup"])
    reasons = [(REFERENCE_C, f"no reference C loop ({m['reference_c_status']})"),
               (COLOURED, "the coloured sweep was not measured at the largest N"),
               (THREE_D, "no 3D row (performance.scaling.three_d.n)"),
               (THREADS, f"one thread only here (numba's pool: {bench.max_threads()})"),
               (LOADS + ("symmetric_load_average",), "no load average on this system")]
    if "n_max_3d" in m and m["slope_seconds_per_step_3d"] is None:
        base.unmeasured(m, "slope_seconds_per_step_3d", "one 3D size only: no slope")
    for keys, reason in reasons:
        for key in keys:
            if m.get(key) is None and key + "__unmeasured" not in m:
                base.unmeasured(m, key, reason)
    study.table("scaling", frame)
    return m


def symmetric_cost(cfg: dict) -> dict:
    """The symmetric order (issue 14: a forward sweep, then the same pairs backward) against two
    gas-major sweeps at one N.  The sweeps (claim remedy-symmetric-cost): the same pairs swept in both
    orders in turn, ``repeat`` rounds, the best CPU time of each (``bench.order_cost``; the medians of two
    benchmark runs one after the other came out 1.07 and 1.16 apart on a loaded machine).  The whole
    step: the benchmark in each order, ratio of the medians (its wall clock, as the benchmark's)."""
    c = cfg["symmetric"]
    runs = {order: bench.run_drag_bench(c["n"], cfg["scheme"], cfg["sweeps"], order, cfg["K"], c["repeat"],
                                        reference=False, coloured=False) for order in ("gas_major", "symmetric")}
    gm, sy = runs["gas_major"], runs["symmetric"]
    best = bench.order_cost(c["n"], cfg["scheme"], cfg["sweeps"], cfg["K"], c["repeat"])["best"]
    return {"symmetric_n": int(sy["n_per_phase"]), "symmetric_pair_updates": int(sy["n_pairs"] * sy["sweeps"]),
            "gas_major_pair_updates": int(gm["n_pairs"] * gm["sweeps"]),
            "symmetric_sweeps_seconds": float(best["symmetric"]),
            "symmetric_gas_major_sweeps_seconds": float(best["gas_major"]),
            "symmetric_sweeps_over_gas_major": float(best["symmetric"] / best["gas_major"]),
            "symmetric_step_over_gas_major": float(sy["seconds_per_step_median"] / gm["seconds_per_step_median"]),
            "symmetric_load_average": sy["load_average"]}


SYMMETRIC = ("symmetric_n", "symmetric_pair_updates", "gas_major_pair_updates", "symmetric_sweeps_seconds",
             "symmetric_gas_major_sweeps_seconds", "symmetric_sweeps_over_gas_major", "symmetric_step_over_gas_major",
             "symmetric_load_average")
REFERENCE_C = ("reference_c_pair_updates_per_s", "ratio_to_reference_c", "reference_c_max_abs_difference",
               "ratios_to_reference_c")
COLOURED = ("coloured_pair_updates_per_s", "coloured_over_reference_c", "colouring_seconds_max_n", "colours",
            "max_degree", "coloured_max_abs_difference")
HEADLINE = ("n_max", "n_pairs_max", "seconds_per_step_max_n", "sweeps_seconds_max_n", "pair_finding_seconds_max_n",
            "step_over_sweeps_max_n", "pair_finding_over_sweeps_max_n", "seconds_per_step_spread_max_n",
            "load_average_max_n", "n_values", "seconds_per_step", "slope_seconds_per_step")
THREE_D = tuple(f"{k}_3d" for k in HEADLINE) + ("pairs_per_particle_3d", "goal_3d_pair_finding_ok", "goal_3d_step_ok",
                                                "goal_slope_3d_ok")
THREADS = ("threads", "n_threads_row", "colour_sweeps_seconds_threads", "colour_sweeps_seconds_one_thread",
           "thread_speedup", "threads_max_abs_difference", "colour_seconds_per_step", "colour_ordering_seconds",
           "load_average_threads", "goal_thread_speedup_ok", "forced_thread_speedup", "threads_chosen")
LOADS = ("load_average_max_n", "load_average_max_n_3d", "load_average_threads")


def metric_names(decl: dict) -> set[str]:
    """The names this module writes (results/metrics/performance.json): the same for every config."""
    return {"machine", *HEADLINE, "slope_sweeps", "pair_updates_per_s", "sweeps_seconds_spread_max_n", "repeat_max_n",
            "coefficients_seconds_max_n", "ordering_seconds_max_n", "overhead_seconds_per_step_max_n",
            "overhead_in_sweeps_max_n", "pair_finding_in_sweeps_max_n", "pair_storage_bytes_max_n",
            "pair_list_bytes_max_n", "reference_c_status", "compiled_sweep", "quality_rate_ratio_ok", "quality_slope_ok",
            "goal_step_over_sweeps_ok", *REFERENCE_C, *COLOURED, *THREE_D, *THREADS, *SYMMETRIC}
