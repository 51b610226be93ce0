"""The walls of the falling-layer test: the dust-free atmosphere (7.8) between them, across its runs.

The runs are the declaration's (``workflow/studies/sedimentation_walls.yaml``): the chosen walls and
lattice (hydrostatic ghosts, uniform lattice, h = 2 dp) and the alternatives, each with no dust.  Each
run's figures of merit are the scene's (``scenes.sedimentation.metrics``: the gas's residual
acceleration at the start, its largest speed at every frame, the momentum budget); :func:`measure`
sets them side by side and writes

* results/metrics/sedimentation_walls.json   the numbers the claims and the report quote
* results/tables/sedimentation_walls.csv     the largest gas speed of each run against time.

Its figure: ``dustysph.plots.sedimentation``.
"""

from __future__ import annotations

import pandas as pd

from . import base

WALL_METRICS = ("v_max_over_c", "t_end")
WALL_PER_RUN = ("residual_acceleration_max", "v_max", "diverged", "momentum_budget_rel")


def metric_names(decl: dict) -> set[str]:
    return set(WALL_METRICS) | base.declare("{r}_{k}", r=list(decl["runs"]), k=WALL_PER_RUN)


def measure(study) -> dict:
    """Each run's residual acceleration, largest gas speed, divergence and momentum budget; the largest
    speed of the chosen walls (``hydrostatic``) over c; the table of the largest speed against time."""
    M, series, last = {}, [], None
    for name in study.runs:
        run = study.runs[name]
        fom = run.metrics
        M[f"{name}_residual_acceleration_max"] = fom["residual_acceleration_max"]
        M[f"{name}_v_max"] = fom["v_gas_max_abs_run"]
        M[f"{name}_diverged"] = int(run.diverged)
        M[f"{name}_momentum_budget_rel"] = fom["momentum_budget_rel"]
        series.append(pd.DataFrame({"run": name, "t": fom["frames_t"], "v_max": fom["frames_v_gas_max"]}))
        last = run
    if "hydrostatic_v_max" in M:
        M["v_max_over_c"] = M["hydrostatic_v_max"] / study.runs["hydrostatic"].case["gas.c"]
    M["t_end"] = float(last.frames[-1].t)
    study.table("sedimentation_walls", pd.concat(series, ignore_index=True))
    return M
