"""The dusty wave in 1D, 2D and 3D (``workflow/studies/dustywave_dims.yaml``): each run's own figures of
merit (the generic scene study, ``studies.scene``), and beside them what the run's semi-discrete
equations predict it measures.

The prediction is ``studies.lattice.model_prediction``: the linearised SPH equations (2.5), (2.6),
(2.11), (2.17)-(2.19) on the run's own lattice, N, h and K (``theory.lattice``, the Bloch operator of
1D-3D lattices), the run's initial state evolved by expm(B(k) t) to its frame times and fitted as the
scene fits the run.  It has no time stepping, so ``<run>__<q>_residual`` (run minus model) is the time
stepping's share of the run's error, and the model is what claims judge a run against where the SPH
equations themselves, not the continuum, set the value (the over-damping past h = c t_s).

Per run, besides the scene's declared metrics: ``<run>__<q>_model`` and ``<run>__<q>_residual`` for
q in :data:`QUANTITIES`, and ``<run>__damping_rate_model`` (the model's damping rate,
damping_rate_exact (1 + its relative error)).  A run that diverged under a variation, or whose model
fit is refused (a mode amplitude that is not monotone), leaves them unmeasured with the reason.
"""

from __future__ import annotations

import math

from . import base, scene
from .lattice import model_prediction

QUANTITIES = ("phase_speed_rel_error", "damping_rate_rel_error")
PER_RUN = tuple(f"{q}_{kind}" for q in QUANTITIES for kind in ("model", "residual")) + ("damping_rate_model",)


def metric_names(decl: dict) -> set[str]:
    return scene.metric_names(decl) | {scene.metric_name(r, k) for r in decl["runs"] for k in PER_RUN}


def _finite(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def model_metrics(label: str, run) -> dict:
    """The model's prediction of one run, and the run's residual against it (module docstring)."""
    pred = model_prediction(run.case, run.setup, [f.t for f in run.frames])
    fom, out = run.metrics, {}
    for q in QUANTITIES:
        model, ours = pred.get(q), fom.get(q)
        name = scene.metric_name(label, q)
        if _finite(model):
            out[f"{name}_model"] = float(model)
        else:
            base.unmeasured(out, f"{name}_model", pred.get(q + base.UNMEASURED) or "the model's fit is not finite")
        if _finite(model) and _finite(ours) and not fom.get(q + base.UNMEASURED):
            out[f"{name}_residual"] = float(ours) - float(model)
        else:
            base.unmeasured(out, f"{name}_residual", fom.get(q + base.UNMEASURED) or
                            out.get(f"{name}_model{base.UNMEASURED}") or "the run's value is not finite")
    rate, damping = scene.metric_name(label, "damping_rate_model"), scene.metric_name(label, "damping_rate_rel_error")
    if f"{damping}_model" in out and out[f"{damping}_model"] is not None:
        out[rate] = float(fom["damping_rate_exact"]) * (1.0 + out[f"{damping}_model"])
    else:
        base.unmeasured(out, rate, out[f"{damping}_model{base.UNMEASURED}"])
    return out


def measure(study) -> dict:
    """The scene study's metrics of every run, and each run's model and residual."""
    m = scene.measure(study)
    for label in study.runs:
        run = study.runs[label]
        if run.diverged:  # under a variation (the scene study fails the study itself)
            for key in PER_RUN:
                base.unmeasured(m, scene.metric_name(label, key), f"run {label} diverged under {study.variation}")
            continue
        m.update(model_metrics(label, run))
    return m
