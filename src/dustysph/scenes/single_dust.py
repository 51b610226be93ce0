"""One dust particle moving through gas at rest: Monaghan (1997), section 5, Table I.

Initial conditions: n gas particles on a lattice of spacing dp in
[xmin, xmax], one dust particle at ``scene.x0`` with velocity dust.v0.
Masses m = rhohat dp (section 5).  Exact solutions (``theory.drag``): the
continuum decay exp(-K t / rhohat_d) (5.1); the same with the SPH-summed rate
lambda of the actual gas placement; and the frozen linear SPH system.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..case import CaseError
from ..schema import choice, num
from ..theory import drag as theory
from .common import lattice, make_setup, uniform_phases
from .drag_only import REFERENCE, frozen_velocities, metrics_bytes, metrics_seconds  # noqa: F401 (the scene's cost hooks)

NAME = "single_dust"
DIMS = (1,)
# Overrides that make cases/single_dust.yaml a run of a fraction of a second (the registry test,
# tests/test_scenes.py).
QUICK = {"time.steps": 2}
# The exact reference among the metrics (the frozen linear SPH system), computed only where asked
# (``metrics(..., references=False)``: unmeasured, with the reason; ``scenes.measure``).
REFERENCES = ("exact_frozen",)
PARAMS = {
    "x0": num("Initial position of the dust particle.", 0.0, "length"),
    "dust_mass": choice("Dust particle mass: `bulk` m = rhohat_d dp (section 5's rule) or `intrinsic` "
                        "m = rho_d dp (a hypothesis for the tail of Table I at K = 1).",
                        ["bulk", "intrinsic"], "bulk"),
}


def check(doc: dict) -> None:
    if doc["dust"]["n"] != 1:
        raise CaseError("dust.n", f"the single_dust scene has exactly one dust particle, got {doc['dust']['n']}")
    if not doc["domain"]["xmin"] <= doc["scene"]["x0"] <= doc["domain"]["xmax"]:
        raise CaseError("scene.x0", "must lie inside the domain")


def build(case):
    x_g, dp = lattice(case["domain.xmin"], case["domain.xmax"], case["gas.n"], case["layout.gas_placement"])
    state = uniform_phases(case, x_g, np.array([case["scene.x0"]]), dp, dp)
    if case["scene.dust_mass"] == "intrinsic":
        state = replace(state, dust=state.dust.with_(m=np.full(1, case["dust.rho"] * dp)))
    return make_setup(case, state, dp)


def metrics(case, setup, frames, references: bool = True) -> dict:
    s0 = frames[0].state
    t = np.array([f.t for f in frames])
    v = np.array([f.state.dust.v[0, 0] for f in frames])
    v0 = s0.dust.v[0, 0]
    K, rh_d = case["drag.K"], s0.dust.rhohat[0]
    box = setup.model.box
    lam = theory.summed_drag_rate(s0.dust.x[0, 0], s0.gas.x[:, 0], s0.gas.m, s0.gas.rhohat, rh_d, K,
                                  setup.model.h, 1, case["drag.eta2"],
                                  box_length=float(box.length[0]) if box is not None and box.periodic else None)
    frozen, why = frozen_velocities(setup, s0, t, references)
    out = {
        "t": t.tolist(),
        "v_dust": v.tolist(),
        "exact_continuum": theory.single_particle_velocity(t, K, rh_d, v0).tolist(),
        "exact_summed": (v0 * np.exp(-lam * t)).tolist(),
        "exact_frozen": (np.full(t.size, np.nan) if frozen is None else frozen[:, -1]).tolist(),
        "summed_rate_over_continuum": float(lam * rh_d / K),
        "max_gas_speed": float(np.abs(frames[-1].state.gas.v).max()),
    }
    if frozen is None:
        out["exact_frozen__unmeasured"] = why
    return out
