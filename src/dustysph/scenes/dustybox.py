"""A dustybox: uniform gas and dust in a periodic box, drag only, in 1, 2 or 3 dimensions.

Not a test of the paper: the standard test of a two-fluid drag (Laibe &
Price 2011), and the check of the paper's vector form (3.3) in 2D and 3D.

Initial conditions.  Both phases on lattices of n particles per side
(``gas.n``, ``dust.n``) in the box [xmin, xmax]^dim, the dust offset from the
gas by half a spacing along every axis (``layout.interleave: staggered``) or
by ``layout.offset`` spacings, every particle displaced at random by up to
``layout.jitter``/2 spacings per axis (seed ``layout.seed``); masses
m = rhohat dp^dim; velocities ``gas.v0``, ``dust.v0`` (a number is along x).
With a periodic box nothing but drag acts (``physics``: drag only).  With
``domain.periodic: false`` the same lattices are a free cloud (the
angular-momentum test).

Exact solutions (``theory.drag``).
* The continuum: the relative velocity decays as exp(-t/t_s) with
  1/t_s = K (1/rhohat_g + 1/rhohat_d); the barycentric velocity is constant.
* The SPH-summed rate: a dust particle in gas at rest decays at the rate
  lambda_j of ``theory.drag.summed_drag_rate`` along the relative velocity;
  on a perfect lattice every particle sees the same neighbourhood and the
  relative velocity decays exactly as exp(-(lambda rhohat_d / K) t / t_s)
  while the phases stay nearly at rest relative to each other.  Without the
  factor s of (3.3) that rate would be 1/s of it (``summed_rate_without_s``).
* The exact solution of the SPH drag system frozen at the initial positions,
  exp(-A t) v0 (``drag.frozen_trajectory``): the reference of the run
  while the phases are nearly at rest (their relative displacement over the
  run is a small fraction of a spacing); streaming phases leave it, since the
  drag rate depends on how the particles sit (the issue-11 table).

With the drag law (2.14) (``drag.law: quadratic``, beyond the paper) the
continuum relative velocity decays as Delta v0 / (1 + a |Delta v0| t)
(``theory.drag.quadratic_relative_velocity``) and the system has no frozen
linear solution.

Measurement (``metrics``).  The relative velocity Delta v(t) = <v_d> - <v_g>
(mass-weighted means) along its initial direction, over Delta v0; its decay
rate by a least-squares fit of log Delta v against t (under the law (2.14):
of Delta v0 / Delta v - 1 against t, whose slope is a |Delta v0|), over the continuum
rate; the largest deviation from the frozen exact solution; the linear and
angular momentum drifts (angular momentum only for a free cloud: in a
periodic box r x v is not defined by the positions).
"""

from __future__ import annotations

import numpy as np

from .. import lattice
from ..case import CaseError
from ..pairs import compact_cross_pairs, pieces
from ..theory import drag as theory
from .common import lattice_positions, make_setup, uniform_phases
from .drag_only import REFERENCE, frozen_velocities, metrics_bytes, metrics_seconds  # noqa: F401 (the scene's cost hooks)

NAME = "dustybox"
DIMS = (1, 2, 3)
LAWS = ("constant", "quadratic")  # drag.law values whose exact solution the scene has
PARAMS = {}
# Overrides that make cases/dustybox.yaml a run of a fraction of a second in every dimension
# (the registry test, tests/test_scenes.py).
QUICK = {"gas.n": 4, "dust.n": 4, "time.steps": 4, "time.t_end": None, "kernel.h_factor": 0.9}


def check(doc: dict) -> None:
    ph = doc["physics"]
    others = [k for k in ("pressure", "viscosity", "gravity", "continuity", "walls") if ph[k]]
    if others:
        raise CaseError(f"physics.{others[0]}", "the dustybox is drag only")
    if doc["dust"]["n"] < 1:
        raise CaseError("dust.n", "the dustybox needs dust")


def build(case):
    x_g, x_d, dp_g, dp_d = lattice_positions(case)
    return make_setup(case, uniform_phases(case, x_g, x_d, dp_g, dp_d), dp_g)


def relative_velocity(state, e: np.ndarray) -> float:
    """(<v_d> - <v_g>) . e, mass-weighted means."""
    g, d = state.gas, state.dust
    vg = (g.m[:, None] * g.v).sum(0) / g.m.sum()
    vd = (d.m[:, None] * d.v).sum(0) / d.m.sum()
    return float((vd - vg) @ e)


def angular_momentum(state) -> np.ndarray:
    """sum m r x v over both phases: [1] in 2D (the z component), [3] in 3D, [0] in 1D."""
    out = []
    for p in (state.gas, state.dust):
        if p.x.shape[1] == 2:
            out.append((p.m * (p.x[:, 0] * p.v[:, 1] - p.x[:, 1] * p.v[:, 0])).sum(keepdims=True))
        elif p.x.shape[1] == 3:
            out.append((p.m[:, None] * np.cross(p.x, p.v)).sum(0))
        else:
            out.append(np.zeros(0))
    return out[0] + out[1]


def decay_rate(t: np.ndarray, ratio: np.ndarray, law: str = "constant") -> float:
    """-slope of a least-squares line through log(ratio) against t (ratio > 0), or NaN; for the
    law (2.14) the slope of 1/ratio - 1 against t (a |Delta v0| of ``quadratic_relative_velocity``)."""
    ok = ratio > 0.0
    if ok.sum() < 2:
        return float("nan")
    if law == "quadratic":
        return float(np.polyfit(t[ok], 1.0 / ratio[ok] - 1.0, 1)[0])
    return float(-np.polyfit(t[ok], np.log(ratio[ok]), 1)[0])


def continuum(case, t: np.ndarray, rhohat_g: float, rhohat_d: float, speed0: float):
    """(decay rate, Delta v / Delta v0 of the continuum at t): exp(-t/t_s), or the law (2.14)."""
    if case["drag.law"] == "quadratic":
        a = theory.quadratic_rate_coefficient(case["gas.rho"], case["dust.theta"], case["drag.cd"],
                                              case["drag.grain_radius"], rhohat_g, rhohat_d)
        return a * speed0, theory.quadratic_relative_velocity(t, speed0, a) / speed0
    rate = theory.two_fluid_relative_decay_rate(case["drag.K"], rhohat_g, rhohat_d)
    return rate, np.exp(-rate * t)


def particle_errors(case, frames) -> dict:
    """Every particle's velocity against the continuum's, in units of Delta v0 (Phantom's DUSTYBOX check).

    The continuum keeps the barycentric velocity and relaxes the relative one along its initial direction
    (``theory.drag.two_streams_velocity``, or its law (2.14) form): each gas particle is compared with
    v_g(t), each dust particle with v_d(t), by |v - v_exact|.  Returns the largest over every frame and
    particle (``particle_error_max``; ``_gas``, ``_dust`` for each phase, ``_time`` where it is reached)
    and the largest over the particles at each frame (``particle_error``, against ``t``).  Phantom
    (Price et al. 2018, PASA 35, e031; its test_dust) checks it at every step to 1e-4.
    """
    s0 = frames[0].state
    dim = s0.dim
    v_g0, v_d0 = lattice.vector(case["gas.v0"], dim), lattice.vector(case["dust.v0"], dim)
    speed0 = float(np.linalg.norm(v_d0 - v_g0))
    e = (v_d0 - v_g0) / speed0 if speed0 > 0 else np.eye(dim)[0]
    rh_g, rh_d = float(s0.gas.rhohat[0]), float(s0.dust.rhohat[0])
    M = rh_g + rh_d
    v_cm = (rh_g * v_g0 + rh_d * v_d0) / M
    t = np.array([f.t for f in frames])
    ratio = continuum(case, t, rh_g, rh_d, speed0)[1]  # Delta v(t) / Delta v0
    worst = {"gas": np.zeros(t.size), "dust": np.zeros(t.size)}
    for k, f in enumerate(frames):
        dv = ratio[k] * speed0 * e
        for name, p, exact in (("gas", f.state.gas, v_cm - rh_d / M * dv), ("dust", f.state.dust, v_cm + rh_g / M * dv)):
            worst[name][k] = float(np.linalg.norm(p.v - exact, axis=1).max()) / (speed0 or 1.0)
    both = np.maximum(worst["gas"], worst["dust"])
    return {"t": t.tolist(), "particle_error": both.tolist(), "particle_error_max": float(both.max()),
            "particle_error_max_gas": float(worst["gas"].max()), "particle_error_max_dust": float(worst["dust"].max()),
            "particle_error_max_time": float(t[int(np.argmax(both))])}


# The exact references among the metrics: the exact solution of the frozen SPH drag system (dearer than the
# run itself: a dense eigendecomposition or expm_multiply of the whole system), computed only where asked
# (``metrics(..., references=False)``: unmeasured, with the reason).
REFERENCES = ("relative_velocity_frozen", "frozen_max_deviation")


def metrics(case, setup, frames, references: bool = True) -> dict:
    s0 = frames[0].state
    model = setup.model
    dim = s0.dim
    t = np.array([f.t for f in frames])
    v_rel0 = lattice.vector(case["dust.v0"], dim) - lattice.vector(case["gas.v0"], dim)
    speed0 = float(np.linalg.norm(v_rel0))
    e = v_rel0 / speed0 if speed0 > 0 else np.eye(dim)[0]
    rh_g, rh_d = s0.gas.rhohat[0], s0.dust.rhohat[0]
    K = case["drag.K"] if case["drag.law"] == "constant" else 1.0  # (the summed rate over K does not depend on K)
    rate_c, continuum_ratio = continuum(case, t, rh_g, rh_d, speed0)
    dv = np.array([relative_velocity(f.state, e) for f in frames])
    ratio = dv / dv[0] if dv[0] != 0.0 else np.full(t.size, np.nan)
    rate = decay_rate(t, ratio, case["drag.law"])
    box = model.box
    if model.compact_drag():  # the list a piece at a time, as the run had it (by rows): no list of all the pairs
        rows = compact_cross_pairs(s0.gas.x, s0.dust.x, model.radius, box, pool=model.pool)
        pairs = pieces(rows, s0.gas.x, s0.dust.x, box, theory.PAIR_CHUNK)
    else:
        pairs = model.gas_dust_pairs(s0.gas.x, s0.dust.x)
    summed = theory.summed_drag_rates(pairs, s0.gas.m, s0.gas.rhohat, s0.dust.rhohat, K, model.h, dim,
                                      case["drag.eta2"], s0.dust.n, direction=e,
                                      kernel_name=case["drag.kernel"]) * s0.dust.rhohat / K
    frozen, why = frozen_velocities(setup, s0, t, references)
    n_g = s0.gas.n
    if frozen is not None:
        fv = frozen.reshape(t.size, -1, dim)
        fg = (s0.gas.m[None, :, None] * fv[:, :n_g]).sum(1) / s0.gas.m.sum()
        fd = (s0.dust.m[None, :, None] * fv[:, n_g:]).sum(1) / s0.dust.m.sum()
        frozen_ratio = ((fd - fg) @ e) / dv[0]
    else:
        frozen_ratio = np.full(t.size, np.nan)
    p = np.array([f.state.momentum() for f in frames])
    scale_p = float((s0.gas.m * np.linalg.norm(s0.gas.v, axis=1)).sum()
                    + (s0.dust.m * np.linalg.norm(s0.dust.v, axis=1)).sum()) or 1.0
    out = {
        "dim": dim,
        "t": t.tolist(),
        "relative_velocity": ratio.tolist(),
        "relative_velocity_continuum": continuum_ratio.tolist(),
        "relative_velocity_frozen": frozen_ratio.tolist(),
        "decay_rate": rate,
        "decay_rate_continuum": float(rate_c),
        "decay_rate_over_continuum": rate / rate_c,
        "summed_rate": float(summed.mean()),  # lambda rhohat_d / K, mean over the dust particles
        "summed_rate_spread": float(summed.max() - summed.min()),
        "summed_rate_without_s": float(summed.mean()) / dim,
        "frozen_max_deviation": float(np.abs(ratio - frozen_ratio).max()),
        "relative_displacement": float(abs(np.trapezoid(dv, t)) / setup.dp),  # in spacings, over the run
        "momentum_drift": float(np.abs(p - p[0]).max()) / scale_p,
    }
    if frozen is None:
        for key in ("relative_velocity_frozen", "frozen_max_deviation"):
            out[f"{key}__unmeasured"] = why
    if box is None and dim > 1:
        Lz = np.array([angular_momentum(f.state) for f in frames])
        scale_l = float(sum((q.m * np.linalg.norm(q.x, axis=1) * np.linalg.norm(q.v, axis=1)).sum()
                            for q in (s0.gas, s0.dust))) or 1.0
        out["angular_momentum_drift"] = float(np.abs(Lz - Lz[0]).max()) / scale_l
    else:
        out["angular_momentum_drift"] = float("nan")
        out["angular_momentum_drift__unmeasured"] = ("in a periodic box r x v depends on where the box is cut"
                                                     if box is not None else "no angular momentum in 1D")
    return out
