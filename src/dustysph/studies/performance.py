"""Scaling of the drag step with N, against a compiled C reference loop.

    python -m dustysph.studies.performance scaling --config workflow/config/performance.yaml --out results

Runs the drag benchmark (``dustysph.bench``, the same code as
``dustysph bench drag``) on the 1D two-stream lattice for N = 1e3 ... 1e6
particles per phase and writes the time per step, its pieces and the rates
of our sweep, of the numpy colour-group sweep and of a single-core
``gcc -O3`` sequential loop, with the log-log slope of time per step
against N.  Every number here is a timing of this machine at this moment:
the quality bars (rate >= 0.8 x the C loop at N = 1e6, slope within 10 %
of 1) are judged on a quiet machine.
"""

from __future__ import annotations

import argparse
import platform
from pathlib import Path

import numpy as np
import pandas as pd

from .. import bench
from . import base


def loglog_slope(n, t) -> float:
    return float(np.polyfit(np.log(np.asarray(n, float)), np.log(np.asarray(t, float)), 1)[0])


def scaling_study(cfg: dict, out: Path) -> dict:
    rows = []
    for n in cfg["n"]:
        r = bench.run_drag_bench(n, cfg["scheme"], cfg["sweeps"], "gas_major", cfg["K"], cfg["repeat"][n],
                                 reference=True, coloured=n <= cfg["coloured_up_to"],
                                 steps_per_sample=cfg["steps_per_sample"][n])
        rows.append(r)
    frame = pd.DataFrame(rows)
    big = frame.iloc[-1]
    m = {
        "machine": platform.processor() or platform.machine(),
        "n_values": [int(x) for x in frame["n_per_phase"]],
        "seconds_per_step": [float(x) for x in frame["seconds_per_step"]],
        "slope_seconds_per_step": loglog_slope(frame["n_per_phase"], frame["seconds_per_step"]),
        "slope_sweeps": loglog_slope(frame["n_per_phase"], frame["sweeps_seconds"]),
        "n_max": int(big["n_per_phase"]),
        "n_pairs_max": int(big["n_pairs"]),
        "pair_updates_per_s": float(big["pair_updates_per_s"]),
        "seconds_per_step_max_n": float(big["seconds_per_step"]),
        "sweeps_seconds_max_n": float(big["sweeps_seconds"]),
        "pair_finding_seconds_max_n": float(big["pair_finding_seconds"]),
        "coefficients_seconds_max_n": float(big["coefficients_seconds"]),
        "ordering_seconds_max_n": float(big["ordering_seconds"]),
        "overhead_seconds_per_step_max_n": float(big["overhead_seconds_per_step"]),
        "overhead_in_sweeps_max_n": float(big["overhead_in_sweeps"]),
        "pair_finding_in_sweeps_max_n": float(big["pair_finding_in_sweeps"]),
        "reference_c_status": str(big["reference_c_status"]),
        "compiled_sweep": bool(big["compiled_sweep"]),
    }
    if big.get("ratio_to_reference_c") is not None and np.isfinite(big["ratio_to_reference_c"]):
        m["reference_c_pair_updates_per_s"] = float(big["reference_c_pair_updates_per_s"])
        m["ratio_to_reference_c"] = float(big["ratio_to_reference_c"])
        m["reference_c_max_abs_difference"] = float(big["reference_c_max_abs_difference"])
        m["ratios_to_reference_c"] = [float(x) for x in frame["ratio_to_reference_c"]]
    if "coloured_pair_updates_per_s" in frame and np.isfinite(big.get("coloured_pair_updates_per_s", np.nan)):
        m["coloured_pair_updates_per_s"] = float(big["coloured_pair_updates_per_s"])
        m["coloured_over_reference_c"] = float(big["coloured_pair_updates_per_s"] / big["reference_c_pair_updates_per_s"])
        m["colouring_seconds_max_n"] = float(big["colouring_seconds"])
        m["colours"] = int(big["colours"])
        m["max_degree"] = int(big["max_degree"])
        m["coloured_max_abs_difference"] = float(big["coloured_max_abs_difference"])
    m["quality_rate_ratio_ok"] = int(m.get("ratio_to_reference_c", 0.0) >= 0.8)
    m["quality_slope_ok"] = int(abs(m["slope_seconds_per_step"] - 1.0) <= 0.1)
    for key in REFERENCE_C:
        if key not in m:
            base.unmeasured(m, key, f"no reference C loop ({m['reference_c_status']})")
    for key in COLOURED:
        if key not in m:
            base.unmeasured(m, key, "the coloured sweep was not measured at the largest N")
    base.write_csv(out / "tables" / "scaling.csv", frame)
    base.write_metrics(out, "performance", m, declared_metrics(None)["performance"])
    return m


REFERENCE_C = ("reference_c_pair_updates_per_s", "ratio_to_reference_c", "reference_c_max_abs_difference",
               "ratios_to_reference_c")
COLOURED = ("coloured_pair_updates_per_s", "coloured_over_reference_c", "colouring_seconds_max_n", "colours",
            "max_degree", "coloured_max_abs_difference")


def declared_metrics(config) -> dict[str, set[str]]:
    """The names this module writes (results/metrics/performance.json)."""
    return {"performance": {
        "machine", "n_values", "seconds_per_step", "slope_seconds_per_step", "slope_sweeps", "n_max", "n_pairs_max",
        "pair_updates_per_s", "seconds_per_step_max_n", "sweeps_seconds_max_n", "pair_finding_seconds_max_n",
        "coefficients_seconds_max_n", "ordering_seconds_max_n", "overhead_seconds_per_step_max_n",
        "overhead_in_sweeps_max_n", "pair_finding_in_sweeps_max_n", "reference_c_status", "compiled_sweep",
        "quality_rate_ratio_ok", "quality_slope_ok", *REFERENCE_C, *COLOURED}}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m dustysph.studies.performance")
    p.add_argument("what", choices=["scaling"])
    p.add_argument("--config", required=True,
                   help="JSON {'performance': {'scaling': ...}} or a YAML file holding it")
    p.add_argument("--out", default="results")
    a = p.parse_args(argv)
    cfg = base.load_config(a.config)["performance"]["scaling"]
    cfg["repeat"] = {int(k): int(v) for k, v in cfg["repeat"].items()}
    cfg["steps_per_sample"] = {int(k): int(v) for k, v in cfg["steps_per_sample"].items()}
    return base.study_main("performance_scaling", Path(a.out), lambda: scaling_study(cfg, Path(a.out)))


if __name__ == "__main__":
    raise SystemExit(main())
