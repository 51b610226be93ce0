"""Work-precision on the dusty wave: the whole predictor-corrector step (section 6) over a ladder of dt.

The runs are the declaration's (``workflow/studies/work_precision_wave.yaml``): the dusty wave at
K = 100 with every term on (pressure, continuity, drag), each method -- a drag scheme and its sweeps,
and beyond the paper (issue 14) the remedies: the Strang stepper, the symmetric order and the
midpoint reconstruction -- at each dt of the ladder (runs ``<n>_<method>``, dt = t_end / n), and the
references at a finer dt (runs ``reference_<method>``).  Each run is measured against two references
at t_end, in units of the wave's velocity amplitudes:

* ``error``: the exact linear solution of the continuum model (the SPH discretisation error
  included: a floor no dt removes);
* ``error_dt``: the same particles stepped with the exact frozen drag at the finer dt (the
  time-stepping and drag-splitting error alone), or for a remedy the same method at that dt (the
  reconstruction changes the SPH equations, and the Strang coupling converges at second order to a
  limit the section-6 step reaches only at first).

A method is named by its run's case (:func:`method_label`), so the table and the metric names follow
the declared runs.  Writes results/metrics/work_precision_wave.json and the table
work_precision_wave (its figure: ``dustysph.plots.work_precision_wave``).  Wall times are of this
machine; everything else is deterministic.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from . import base
from .work_precision import _slug, cheapest, fitted_order, tag

REFERENCE = "reference_"  # the label prefix of the fine-dt reference runs
EXACT = "exact x1"        # the reference of the paper's schemes: the exact frozen drag
# How the remedies' case keys (issue 14) name a method of the wave chart: "two-stage x2 strang symmetric".
REMEDY_WORDS = {("integrator", "strang"): "strang", ("drag.order", "symmetric"): "symmetric",
                ("drag.reconstruction", "limited"): "reconstruction"}


def method_label(case) -> str:
    """A run's method as the chart names it: its scheme and sweeps ("BE x2"), then the remedies it
    switches on, in REMEDY_WORDS's order ("two-stage x2 strang symmetric")."""
    scheme = case["drag.scheme"]
    label = f"{'BE' if scheme == 'backward_euler' else scheme.replace('_', '-')} x{case['drag.sweeps']}"
    return " ".join([label, *(word for (key, value), word in REMEDY_WORDS.items() if case[key] == value)])


def is_remedy(label: str) -> bool:
    return len(label.split()) > 2


def measure(study) -> dict:
    """The wave's work-precision metrics from the declaration's runs; the table work_precision_wave."""
    cfg = study.config
    # The references first (as the chart's runs were always made): the exact drag, and each remedy.
    references = {}
    for label in [r for r in study.runs if r.startswith(REFERENCE)]:
        run = study.runs[label]
        references[method_label(run.case)] = run.frames[-1].state
    rows, K = [], set()
    for label in [r for r in study.runs if not r.startswith(REFERENCE)]:
        run = study.runs[label]
        case, setup, result = run.case, run.setup, run.result
        method = method_label(case)
        if label.split("_", 1)[1] != _slug(method):  # the metric names are the declared labels'
            raise ValueError(f"{study.decl['path']}: run '{label}' is method '{method}': label it <n>_{_slug(method)}")
        K.add(float(case["drag.K"]))
        remedy = is_remedy(method)
        ref_state = references[method if remedy else EXACT]
        diverged = result.diverged
        fom = {} if diverged else run.metrics
        err = max(fom["max_error_v_gas"], fom["max_error_v_dust"]) if fom else float("inf")
        y0 = np.abs(case.scene.initial_amplitudes(case))
        if diverged:
            err_dt = float("inf")
        else:
            s = result.frames[-1].state
            err_dt = max(np.abs(s.gas.v - ref_state.gas.v).max() / y0[2],
                         np.abs(s.dust.v - ref_state.dust.v).max() / y0[3])
        rows.append({"scene": cfg["name"], "method": method, "scheme": case["drag.scheme"],
                     "sweeps": case["drag.sweeps"], "reference": "the same method" if remedy else "exact drag",
                     "dt": setup.dt, "courant": setup.dt * case["gas.c"] / setup.model.h, "steps": setup.steps,
                     "dt_K": setup.dt * case["drag.K"],
                     "pair_updates": result.counters.get("pair_updates", 0),
                     "seconds": result.wall_time if not diverged else float("nan"),
                     "error": err, "error_dt": float(err_dt),
                     "phase_speed_rel_error": fom.get("phase_speed_rel_error", float("nan")),
                     # a run the runner let through but whose error exceeds the wave itself has failed too
                     "diverged": bool(diverged or not err_dt <= 1.0)})
    if len(K) != 1:
        raise ValueError(f"{study.decl['path']}: the ladder's runs must share one drag.K, not {sorted(K)}")
    frame = pd.DataFrame(rows)
    m = {"scene": cfg["label"], "n_runs": int(len(frame)), "K": K.pop()}
    for tol in cfg["tolerances"]:
        row = cheapest(frame.assign(error=frame["error_dt"]), tol, "pair_updates")
        m[f"cheapest_dt_{tag(tol)}_method"] = row["method"] if row else "none"
        m[f"cheapest_dt_{tag(tol)}_courant"] = row["courant"] if row else None
    m["error_floor_linear_theory"] = float(frame.loc[~frame["diverged"], "error"].min())
    for label, g in frame.groupby("method", sort=False):
        slug = _slug(label)
        m[f"{slug}_order_dt"] = fitted_order(g["dt"].to_numpy(), g["error_dt"].to_numpy())
        ok = g.loc[~g["diverged"], "error"]  # the whole error, SPH discretisation included (its floor)
        m[f"{slug}_error_linear_theory_min"] = float(ok.min()) if len(ok) else float("nan")
        m[f"{slug}_diverged_at_courant"] = [float(c) for c in g.loc[g["diverged"], "courant"]]
    study.table("work_precision_wave", frame)
    for key, value in list(m.items()):
        if value is None and key.startswith("cheapest_"):
            base.unmeasured(m, key, r"no run of the $\mathrm{d}t$ ladder reaches this error")
        elif isinstance(value, float) and not np.isfinite(value):
            base.unmeasured(m, key, "fewer than two stable runs: no order fitted")
    return m


def metric_names(decl: dict) -> set[str]:
    """The names this module writes: per method of the ladder (its slug: the run label after ``<n>_``)."""
    methods = sorted({label.split("_", 1)[1] for label in decl["runs"] if not label.startswith(REFERENCE)})
    tags = [tag(t) for t in decl["config"]["tolerances"]]
    names = base.declare("cheapest_dt_{t}_method", "cheapest_dt_{t}_courant", t=tags)
    names |= base.declare("{m}_order_dt", "{m}_diverged_at_courant", "{m}_error_linear_theory_min", m=methods)
    return names | {"scene", "n_runs", "K", "error_floor_linear_theory"}
