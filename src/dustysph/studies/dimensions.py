"""Two and three dimensions (issue 11): the factor s, the drag kernels, angular momentum, and whether
the 1D verdicts hold in 2D and 3D.

Reads the metrics of the declared dimensional studies (``workflow/studies/dustybox.yaml``,
``dustywave_dims.yaml``) and computes by theory code (``theory.drag.lattice_summed_rate``):

* the SPH-summed drag rate of one dust particle in a cubic gas lattice against the dust's offset
  along x (the transverse offsets at half a spacing, the staggered lattices of the runs), for each
  drag kernel and dimension, with and without the factor s of (3.3);
* its average over the offsets, the rate streaming phases see as the dust slides along x: a model
  of the streaming dustybox's decay rate;
* the checks of the 1D claims in each dimension (``config.checks``): each a quantity, its tolerance
  and the runs it is measured on; ``generalisation_2d3d`` counts the 2D and 3D checks whose verdict
  differs from the 1D one.  A check with ``semi_discrete: true`` also gives the same worst value of the
  runs' semi-discrete predictions (``<metric>_model``: the linearised SPH operator on each run's
  lattice, no time stepping) as ``check_<name>_<d>d_model`` and ``check_<name>_2d3d_model``, counted in
  no verdict: what the SPH equations alone give where a claim holds at one h/dx only;
* the over-damping past h = c t_s against the lattice operator (``config.overdamping_vs_model``): per
  dimension, of the runs the one whose damping rate is farthest from the operator's (relative),
  ``overdamping_factor_<d>`` (its damping rate over the exact one), ``overdamping_factor_model_<d>``
  (the operator's), ``overdamping_residual_<d>`` (the run's rate over the operator's, minus 1: the time
  stepping's share) and ``overdamping_where_<d>`` (the run), d = 2d, 3d and 2d3d (the worse of the two).

Writes ``results/metrics/dimensions.json``, ``results/tables/dimensions_summed_rate.csv`` and
``results/tables/dimensions_checks.csv`` (its figure: ``dustysph.plots.dimensions``).  Under a
robustness variation it is recomputed from its inputs' metrics under the same variation.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..theory import drag as theory
from . import base

KERNELS = ("paper", "double_hump")
DIMS = (1, 2, 3)
H_OVER_DX = 1.2      # the dustybox's h
OFFSETS = 51         # points of the offset curve over [0, 1/2] spacing
AVERAGE_POINTS = 64  # offsets over one spacing in the streaming average


def metric_names(decl: dict) -> set[str]:
    checks = decl["config"]["checks"]
    names = base.declare("summed_rate_{k}_{d}d_{w}", k=KERNELS, d=DIMS, w=("coincident", "half", "diagonal"))
    names |= base.declare("summed_rate_{k}_{d}d_spread", k=KERNELS, d=DIMS)
    names |= base.declare("streaming_model_{k}_{d}d", k=KERNELS, d=DIMS)
    names |= base.declare("streaming_rate_{k}_{d}d", k=KERNELS, d=DIMS)
    names |= base.declare("streaming_rate_worst_{k}", k=KERNELS)
    names |= base.declare("streaming_model_error_max_{k}", k=KERNELS)
    names |= base.declare("summed_rate_lattice_{d}d", d=DIMS)
    names |= base.declare("summed_rate_without_s_{d}d", d=DIMS)
    for c, check in checks.items():
        names |= {f"check_{c}_{d}" for d in check["runs"]}
    names |= base.declare("check_{c}_2d3d", c=list(checks))
    for c, check in checks.items():
        if check.get("semi_discrete"):
            names |= {f"check_{c}_{d}_model" for d in check["runs"] if d != "1d"} | {f"check_{c}_2d3d_model"}
    names |= base.declare("overdamping_{q}_{d}", q=("factor", "factor_model", "residual", "where"),
                          d=("2d", "3d", "2d3d"))
    names |= {"angular_momentum_drift_max", "angular_momentum_drift_max_where", "generalisation_2d3d",
              "generalisation_checks", "generalisation_mismatches", "h_over_dx"}
    return names


def offset_curve(dim: int, kernel_name: str, offsets: np.ndarray, transverse: float = 0.5) -> np.ndarray:
    """The lattice summed rate at dust offsets (x, t, t, ...) spacings, t = ``transverse``, h = H_OVER_DX dx."""
    return np.array([theory.lattice_summed_rate([x] + [transverse] * (dim - 1), H_OVER_DX, dim, kernel_name)
                     for x in offsets])


def theory_part(m: dict) -> pd.DataFrame:
    rows = []
    x = np.linspace(0.0, 0.5, OFFSETS)
    ring = np.arange(AVERAGE_POINTS) / AVERAGE_POINTS
    for k in KERNELS:
        for d in DIMS:
            rate = offset_curve(d, k, x)
            for t in (0.5, 0.0) if d > 1 else (0.5,):
                curve = rate if t == 0.5 else offset_curve(d, k, x, t)
                rows += [{"dim": d, "kernel": k, "offset_transverse": t if d > 1 else None, "offset_x": float(o),
                          "summed_rate": float(r), "summed_rate_without_s": float(r) / d} for o, r in zip(x, curve)]
                if t == 0.0:
                    rate = np.concatenate([rate, curve])  # the spread over both families of offsets
            m[f"summed_rate_{k}_{d}d_coincident"] = float(theory.lattice_summed_rate(0.0, H_OVER_DX, d, k))
            m[f"summed_rate_{k}_{d}d_half"] = float(theory.lattice_summed_rate(0.5, H_OVER_DX, d, k))
            m[f"summed_rate_{k}_{d}d_diagonal"] = float(theory.lattice_summed_rate([0.5] * d, H_OVER_DX, d, k))
            m[f"summed_rate_{k}_{d}d_spread"] = float(rate.max() - rate.min())
            m[f"streaming_model_{k}_{d}d"] = float(offset_curve(d, k, ring).mean())
    m["h_over_dx"] = H_OVER_DX
    return pd.DataFrame(rows)


def check_rows(cfg: dict, metrics: dict) -> tuple[pd.DataFrame, dict]:
    """Each check in each dimension: value, tolerance, pass; and the count of 2D/3D verdicts unlike 1D's."""
    rows, m, mismatches, counted = [], {}, [], 0
    for name, check in cfg["checks"].items():
        verdict_1d = None
        dims = sorted(int(key[0]) for key in check["runs"])  # the dimensions the check has runs in
        counted += len(dims) - 1
        for d in dims:
            runs = check["runs"][f"{d}d"]
            values = [metrics[check["study"]][f"{r}__{check['metric']}"] for r in runs]
            value = None if any(v is None for v in values) else _worst(check, values)
            passed = None if value is None else (value <= check["tolerance"]) == (check["expect"] == "within")
            m[f"check_{name}_{d}d"] = value
            if value is None:
                m[f"check_{name}_{d}d__unmeasured"] = "a run of the check was not measured"
            rows.append({"check": name, "dim": d, "quantity": check["what"], "runs": " ".join(runs),
                         "value": value, "tolerance": check["tolerance"], "expect": check["expect"],
                         "holds": passed})
            if d == 1:
                verdict_1d = passed
            elif passed != verdict_1d:
                say = {True: "holds", False: "fails", None: "unmeasured"}
                mismatches.append(f"{name} {d}D (1D {say[verdict_1d]}, {d}D {say[passed]})")
        multi = [m[f"check_{name}_{d}d"] for d in dims if d > 1]  # the worse of 2D and 3D
        m[f"check_{name}_2d3d"] = None if None in multi else (max(multi) if check["expect"] == "within" else min(multi))
        if None in multi:
            m[f"check_{name}_2d3d__unmeasured"] = "a run of the check was not measured"
    m["generalisation_2d3d"] = len(mismatches)
    m["generalisation_checks"] = counted
    m["generalisation_mismatches"] = "; ".join(mismatches) if mismatches else "none"
    if any(v is None for k, v in m.items() if k.startswith("check_")):
        for k in ("generalisation_2d3d", "generalisation_mismatches"):
            base.unmeasured(m, k, "a check is unmeasured")
    return pd.DataFrame(rows), m


def _worst(check: dict, values: list) -> float:
    """The worst run of a check: farthest from the target (within), closest to it (beyond)."""
    dev = [abs(v - check.get("target", 0.0)) for v in values]
    return float(max(dev) if check["expect"] == "within" else min(dev))


def semi_discrete_rows(cfg: dict, metrics: dict) -> dict:
    """``check_<name>_<d>d_model``: a check's worst value over its runs' semi-discrete predictions (2D, 3D)."""
    m = {}
    for name, check in cfg["checks"].items():
        if not check.get("semi_discrete"):
            continue
        multi = []
        for d in sorted(int(key[0]) for key in check["runs"] if key != "1d"):
            values = [metrics[check["study"]][f"{r}__{check['metric']}_model"] for r in check["runs"][f"{d}d"]]
            key = f"check_{name}_{d}d_model"
            if any(v is None for v in values):
                base.unmeasured(m, key, "the semi-discrete prediction of a run of the check was not measured")
            else:
                m[key] = _worst(check, values)
            multi.append(m[key])
        if None in multi:
            base.unmeasured(m, f"check_{name}_2d3d_model", "a semi-discrete prediction was not measured")
        else:
            m[f"check_{name}_2d3d_model"] = max(multi) if check["expect"] == "within" else min(multi)
    return m


def overdamping_vs_model(spec: dict, metrics: dict) -> dict:
    """The damping rates past h = c t_s over the exact ones, of the runs and of the lattice operator on
    each run's lattice; per dimension the run farthest from the operator (module docstring)."""
    study = metrics[spec["study"]]
    m, worst = {}, {}
    for d, runs in spec["runs"].items():
        rows = []
        for r in runs:
            ours, model = study[f"{r}__damping_rate_rel_error"], study[f"{r}__damping_rate_rel_error_model"]
            if ours is None or model is None:
                rows = None
                break
            rows.append((abs((1.0 + ours) / (1.0 + model) - 1.0), r, 1.0 + ours, 1.0 + model))
        worst[d] = None if rows is None else max(rows)
    worst["2d3d"] = None if None in worst.values() else max(worst.values())
    for d, row in worst.items():
        keys = [f"overdamping_{q}_{d}" for q in ("factor", "factor_model", "residual", "where")]
        if row is None:
            for k in keys:
                base.unmeasured(m, k, "a run (or its operator's prediction) of the over-damping was not measured")
            continue
        _, run, factor, model = row
        m.update(dict(zip(keys, (factor, model, factor / model - 1.0, run))))
    return m


def _inputs(study) -> dict:
    """The metrics of the studies it reads; under a variation that one of them does not define, that
    study's metrics are all unmeasured (and so is what they enter)."""
    metrics = {}
    for name in study.decl["inputs"]:
        metrics[name] = study.metrics_of(name)
        if study.variation is not None and not metrics[name]:
            metrics[name] = dict.fromkeys(_input_names(study.decl, name))
    return metrics


def _input_names(decl: dict, name: str) -> set[str]:
    from ..paths import STUDY_DECLARATIONS
    from . import declaration, engine

    return engine.metric_names(declaration.load(STUDY_DECLARATIONS / f"{name}.yaml", decl["large"]))


def measure(study) -> dict:
    m, curve, checks = compute_from(study.decl, _inputs(study))
    study.table("dimensions_summed_rate", curve)
    study.table("dimensions_checks", checks)
    return m


def _stream_part(m: dict, box: dict) -> None:
    """The streaming dustyboxes' decay rates against the continuum and the offset-averaged model.

    A run unmeasured (not rerun under a robustness variation) leaves the values it enters null."""
    for k, tag in (("paper", "paper"), ("double_hump", "dh")):
        rates = {(d, p): box[f"d{d}_{p}_stream_{tag}__decay_rate_over_continuum"] for d in DIMS
                 for p in ("lattice", "jitter")}
        for d in DIMS:
            m[f"streaming_rate_{k}_{d}d"] = rates[d, "lattice"]
        if any(v is None for v in rates.values()):
            for name in (f"streaming_rate_worst_{k}", f"streaming_model_error_max_{k}"):
                base.unmeasured(m, name, "a streaming run is unmeasured")
            for d in DIMS:
                if rates[d, "lattice"] is None:
                    base.unmeasured(m, f"streaming_rate_{k}_{d}d", "the streaming run is unmeasured")
            continue
        # the rate farthest from the continuum's, as a ratio (1 - worst when slower)
        slow, fast = min(rates.values()), max(rates.values())
        m[f"streaming_rate_worst_{k}"] = slow if 1.0 - slow >= fast - 1.0 else fast
        m[f"streaming_model_error_max_{k}"] = max(abs(rates[d, "lattice"] - m[f"streaming_model_{k}_{d}d"])
                                                  for d in DIMS)


def compute_from(decl: dict, metrics: dict) -> tuple[dict, pd.DataFrame, pd.DataFrame]:
    """The metrics, the summed-rate curves and the check rows from the reads' metrics."""
    cfg = decl["config"]
    box = metrics["dustybox"]
    m = {}
    curve = theory_part(m)
    _stream_part(m, box)
    for d in DIMS:
        m[f"summed_rate_lattice_{d}d"] = box[f"d{d}_lattice_rest_paper__summed_rate"]
        m[f"summed_rate_without_s_{d}d"] = box[f"d{d}_lattice_rest_paper__summed_rate_without_s"]
    drifts = {k.split("__")[0]: v for k, v in box.items() if k.startswith("am_") and k.endswith("__angular_momentum_drift")}
    if None in drifts.values():
        base.unmeasured(m, "angular_momentum_drift_max", "a free-cloud run is unmeasured")
        base.unmeasured(m, "angular_momentum_drift_max_where", "a free-cloud run is unmeasured")
    else:
        where = max(drifts, key=lambda k: drifts[k])
        m["angular_momentum_drift_max"], m["angular_momentum_drift_max_where"] = drifts[where], where
    checks, cm = check_rows(cfg, metrics)
    m.update(cm)
    m.update(semi_discrete_rows(cfg, metrics))
    m.update(overdamping_vs_model(cfg["overdamping_vs_model"], metrics))
    return m, curve, checks
