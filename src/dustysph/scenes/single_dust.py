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

from .. import drag
from ..case import CaseError
from ..pairs import cross_pairs
from ..schema import choice, num
from ..theory import drag as theory
from .common import lattice, make_setup, uniform_phases

NAME = "single_dust"
DIMS = (1,)
# Overrides that make cases/single_dust.yaml a run of a fraction of a second (the registry test,
# tests/test_scenes.py).
QUICK = {"time.steps": 2}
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


def frozen_system(setup, state):
    """(pairs, s_aj) of the SPH drag system at the given positions (``frozen_matrix`` builds A from them)."""
    m = setup.model
    pairs = cross_pairs(state.gas.x, state.dust.x, m.radius, m.box)
    return pairs, drag.coefficients(m.drag, pairs, state.gas, state.dust, m.h, m.dim)


def frozen_matrix(setup, state):
    """The SPH drag matrix A (dv/dt = -A v) at the given positions."""
    pairs, s = frozen_system(setup, state)
    return drag.drag_matrix(pairs, s, state.gas.m, state.dust.m)


NONLINEAR = "the drag law (2.14) is nonlinear: the SPH drag system has no frozen linear solution exp(-A t) v0"


def metrics_seconds(case, setup) -> float:
    """Estimated seconds of the frozen exact solution in ``metrics`` (for ``runner.estimate_seconds``).

    Beyond the dense size the cost of expm_multiply grows with ||A t||_1 over the run, taken from the
    initial pairs without forming A (``drag.drag_matrix_norm1``), so the estimate costs the memory of
    one pair list.
    """
    st, m = setup.state, setup.model
    if not (st.gas.n and st.dust.n and m.drag is not None) or m.drag.law != "constant":
        return 0.0
    unknowns = (st.gas.n + st.dust.n) * m.dim
    if unknowns <= drag.DENSE_EXACT_MAX:
        return drag.exact_seconds(unknowns, 0)
    pairs = m.gas_dust_pairs(st.gas.x, st.dust.x)  # the list the checks before a run hold already
    s = drag.coefficients(m.drag, pairs, st.gas, st.dust, m.h, m.dim)
    norm = drag.drag_matrix_norm1(pairs, s, st.gas.m, st.dust.m) * setup.dt * setup.steps
    return drag.exact_seconds(unknowns, drag.matrix_entries(len(pairs), m.dim, st.gas.n + st.dust.n), norm)


def metrics_bytes(case, setup, n_pairs: int) -> float:
    """Estimated peak bytes of the frozen exact solution in ``metrics`` (for ``runner.estimate_bytes``),
    from the gas-dust pair count: a dense eigendecomposition, or A for expm_multiply (``drag.exact_bytes``)."""
    st, m = setup.state, setup.model
    if not (st.gas.n and st.dust.n and m.drag is not None) or m.drag.law != "constant":
        return 0.0
    n = st.gas.n + st.dust.n
    frames = setup.steps // case["output.every"] + 2
    return drag.exact_bytes(n * m.dim, drag.matrix_entries(n_pairs, m.dim, n), frames)


def frozen_velocities(setup, state, times):
    """The exact solution of the SPH drag system frozen at ``state``: ([n_t, n] stacked velocities, reason).

    The velocities are None, with the reason, when the exact solution would
    cost more than ``drag.TooCostly`` allows (a large, very stiff system: judged
    from the pairs, before A is built), or when the drag law is not linear
    (``drag.law: quadratic``).
    """
    if setup.model.drag is not None and setup.model.drag.law != "constant":
        return None, NONLINEAR
    pairs, s = frozen_system(setup, state)
    mass = np.repeat(np.concatenate([state.gas.m, state.dust.m]), state.dim)
    v0 = np.concatenate([state.gas.v, state.dust.v]).ravel()
    what = "the frozen exact solution"
    try:
        if mass.size > drag.DENSE_EXACT_MAX:
            t_max = float(np.max(times, initial=0.0))
            drag.check_expm_norm(drag.drag_matrix_norm1(pairs, s, state.gas.m, state.dust.m) * t_max, mass.size, what)
        A = drag.drag_matrix(pairs, s, state.gas.m, state.dust.m)
        del pairs, s
        return drag.frozen_trajectory(A, mass, v0, times, what=what), ""
    except drag.TooCostly as exc:
        return None, str(exc)


def metrics(case, setup, frames) -> dict:
    s0 = frames[0].state
    t = np.array([f.t for f in frames])
    v = np.array([f.state.dust.v[0, 0] for f in frames])
    v0 = s0.dust.v[0, 0]
    K, rh_d = case["drag.K"], s0.dust.rhohat[0]
    box = setup.model.box
    lam = theory.summed_drag_rate(s0.dust.x[0, 0], s0.gas.x[:, 0], s0.gas.m, s0.gas.rhohat, rh_d, K,
                                  setup.model.h, 1, case["drag.eta2"],
                                  box_length=float(box.length[0]) if box is not None and box.periodic else None)
    frozen, why = frozen_velocities(setup, s0, t)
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
