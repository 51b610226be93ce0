"""A dust stream passing through a gas stream: Monaghan (1997), section 5, Figs 1 and 2.

Both phases on lattices of the same spacing in [xmin, xmax], the dust
staggered by half a spacing (``layout.interleave``); masses m = rhohat dp.
The ends are free, so particles near them see a truncated kernel sum.
Theory (``theory.drag``): the continuum relaxation of the relative velocity,
exp(-K (1/rhohat_g + 1/rhohat_d) t), to the centre-of-mass velocity; and the
frozen linear SPH system exp(-A t) v0.  With the drag law (2.14) (``drag.law:
quadratic``, beyond the paper) the continuum relative velocity is
dv0 / (1 + a |dv0| t) and there is no frozen linear system; the decay rate over
the continuum's is then that of 1/dv (a |dv0| in the continuum).
"""

from __future__ import annotations

import numpy as np

from ..case import CaseError
from ..kernel import SUPPORT
from ..theory import drag as theory
from .common import lattice, make_setup, uniform_phases
from .drag_only import REFERENCE, frozen_velocities, metrics_bytes, metrics_seconds  # noqa: F401 (the scene's cost hooks)

NAME = "two_streams"
DIMS = (1,)
LAWS = ("constant", "quadratic")  # drag.law values whose exact solution the scene has
# Overrides that make cases/two_streams.yaml a run of a fraction of a second (the registry test,
# tests/test_scenes.py).
QUICK = {"gas.n": 10, "dust.n": 10, "time.steps": 2}
PARAMS = {}
# The exact references among the metrics (the frozen linear SPH system), computed only where asked
# (``metrics(..., references=False)``: unmeasured, with the reason; ``scenes.measure``).
REFERENCES = ("v_gas_frozen", "v_dust_frozen")


def check(doc: dict) -> None:
    if doc["dust"]["n"] < 1:
        raise CaseError("dust.n", "two_streams needs at least one dust particle")


def build(case):
    xmin, xmax = case["domain.xmin"], case["domain.xmax"]
    x_g, dp = lattice(xmin, xmax, case["gas.n"], case["layout.gas_placement"])
    x_d, dp_d = lattice(xmin, xmax, case["dust.n"], case["layout.gas_placement"])
    if case["layout.interleave"] == "staggered":
        x_d = x_d + 0.5 * dp_d
    state = uniform_phases(case, x_g, x_d, dp, dp_d)
    return make_setup(case, state, dp)


def interior(x, xmin, xmax, margin):
    return (x > xmin + margin) & (x < xmax - margin)


def metrics(case, setup, frames, references: bool = True) -> dict:
    s0 = frames[0].state
    t = np.array([f.t for f in frames])
    margin = 2 * SUPPORT * setup.model.h  # free edges: keep two kernel supports away
    xmin, xmax = case["domain.xmin"], case["domain.xmax"]
    ig0 = interior(s0.gas.x[:, 0], xmin, xmax, margin)
    id0 = interior(s0.dust.x[:, 0], xmin, xmax, margin)
    rh_g, rh_d = s0.gas.rhohat[0], s0.dust.rhohat[0]
    K = case["drag.K"]
    quadratic = case["drag.law"] == "quadratic"
    if quadratic:
        a = theory.quadratic_rate_coefficient(case["gas.rho"], case["dust.theta"], case["drag.cd"],
                                              case["drag.grain_radius"], rh_g, rh_d)
        vg_th, vd_th = theory.quadratic_two_streams_velocity(t, a, rh_g, rh_d, case["gas.v0"], case["dust.v0"])
    else:
        vg_th, vd_th = theory.two_streams_velocity(t, K, rh_g, rh_d, case["gas.v0"], case["dust.v0"])
    p = np.array([f.state.momentum()[0] for f in frames])
    scale = float((s0.gas.m * np.abs(s0.gas.v[:, 0])).sum() + (s0.dust.m * np.abs(s0.dust.v[:, 0])).sum())
    drift = float(np.abs(p - p[0]).max())
    out = {
        "t": t.tolist(),
        "v_gas_continuum": np.broadcast_to(vg_th, t.shape).tolist(),
        "v_dust_continuum": np.broadcast_to(vd_th, t.shape).tolist(),
        "v_centre_of_mass": float((rh_g * case["gas.v0"] + rh_d * case["dust.v0"]) / (rh_g + rh_d)),
        # relative to the momentum scale sum m |v| (= |p| when every particle moves the same way)
        "momentum_drift": drift / scale if scale > 0.0 else (0.0 if drift == 0.0 else float("inf")),
        "relative_velocity_continuum_final": float(vg_th[-1] - vd_th[-1]),
    }
    # Figures that cannot be measured are NaN in memory (what the studies test against) with the reason
    # beside them; summary.json writes them as null (io.json_safe).
    nan = np.full(t.size, np.nan)
    interior_keys = ("v_gas_interior", "v_dust_interior", "v_gas_frozen", "v_dust_frozen", "relative_velocity_final",
                     "decay_rate_over_continuum")
    if not (ig0.any() and id0.any()):
        why = f"no gas or no dust particle lies more than 2 kernel supports ({margin:.3g}) from both free ends"
        out.update({k: (nan.tolist() if k not in ("relative_velocity_final", "decay_rate_over_continuum")
                        else float("nan")) for k in interior_keys})
        out.update({f"{k}__unmeasured": why for k in interior_keys})
        return out
    vg = np.array([f.state.gas.v[ig0, 0].mean() for f in frames])
    vd = np.array([f.state.dust.v[id0, 0].mean() for f in frames])
    out.update({"v_gas_interior": vg.tolist(), "v_dust_interior": vd.tolist(),
                "relative_velocity_final": float(vg[-1] - vd[-1])})
    # The interior's mean decay rate over the run against the continuum's: log(dv/dv0) over -K(1/rhohat_g + 1/rhohat_d) t
    dv0, dv1 = vg[0] - vd[0], vg[-1] - vd[-1]
    if dv0 != 0.0 and dv1 / dv0 > 0.0 and t[-1] > 0.0 and quadratic:  # the slope of 1/dv over a |dv0|
        out["decay_rate_over_continuum"] = float((dv0 / dv1 - 1.0) / t[-1] / (a * abs(dv0)))
    elif dv0 != 0.0 and dv1 / dv0 > 0.0 and t[-1] > 0.0:
        out["decay_rate_over_continuum"] = float(-np.log(dv1 / dv0) / t[-1]
                                                 / theory.two_fluid_relative_decay_rate(K, rh_g, rh_d))
    else:
        out["decay_rate_over_continuum"] = float("nan")
        out["decay_rate_over_continuum__unmeasured"] = ("the interior relative velocity changed sign or vanished: "
                                                        "no exponential decay to measure")
    ng = s0.gas.n
    frozen, why = frozen_velocities(setup, s0, t, references)
    if frozen is None:
        out.update({"v_gas_frozen": nan.tolist(), "v_dust_frozen": nan.tolist(),
                    "v_gas_frozen__unmeasured": why, "v_dust_frozen__unmeasured": why})
    else:
        out.update({"v_gas_frozen": frozen[:, :ng][:, ig0].mean(axis=1).tolist(),
                    "v_dust_frozen": frozen[:, ng:][:, id0].mean(axis=1).tolist()})
    return out
