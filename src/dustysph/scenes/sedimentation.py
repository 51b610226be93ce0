"""A dust layer falling through an isothermal atmosphere: Monaghan (1997), section 7, Figs 4-7.

Gas fills [xmin, xmax] between rigid walls (``walls.MirrorWalls``), under
gravity g towards -x; a layer of dust particles occupies
[scene.layer_bottom, scene.layer_top].

Initial conditions
------------------
* dust: ``dust.n`` particles on the cell centres of the layer, spacing
  dp_d, mass m_j = theta_d rho_d dp_d; rhohat_j = theta_d rho_d (continuity,
  as in the paper) or the SPH sum (``dust.density = summation``);
* gas void fraction theta_g(x): (2.10) from the dust particles
  (``scene.gas_theta_init = summation``) or the paper's top hat
  (0.999 inside the layer, 1 outside, ``step``);
* gas density: ``start = rest`` gives the atmosphere of (7.8) with the dust
  neglected, rho_g = rho(0) e^{-lambda x}, lambda = g/c^2, as the paper does;
  ``start = equilibrium`` gives the terminal state with the dust's weight
  carried by the gas, c^2 d rho_g/dx = -g (rhohat_g + rhohat_d) (7.7), with the
  same gas mass, the dust at its terminal velocity (7.11) and the gas at
  (7.10) (``equilibrium_gas_velocity = incompressible``) or at the
  quasi-static compressible velocity below (``quasi_static``);
* gas particles: ``gas.n`` equal masses at the mass medians of the bulk
  density rhohat_g = theta_g rho_g (the volumes m/rhohat then tile the
  column, which the pressure sums need); rhohat_a = theta_a rho_g(x_a).

Theory beside it
----------------
:func:`equilibrium_gas_density` integrates (7.7) for a given dust field;
:func:`quasi_static_gas_flux` is the gas mass flux of a quasi-static
compressible atmosphere through which a dust flux J_d moves: with the gas
kept in the balance (7.7) at every instant, differentiating
c^2 rho_g(x) = c^2 rho_g(0) - g int_0^x (rhohat_g + rhohat_d) in time and
using both continuity equations gives

    dF/dx = -lambda theta_g F - theta_g (d rho_g(0)/dt + lambda J_d) - (rho_g/rho_d) dJ_d/dx,

with F = 0 at both walls fixing d rho_g(0)/dt.  For c -> infinity it
reduces to F = -(rho_g/rho_d) J_d, i.e. v_g = theta_d DeltaV (7.10); at
finite c the layer's weight, which must be handed from gas below the layer to
gas above it as the layer falls, drives an extra gas flow of order
g M_d V / c^2 (M_d the layer's mass per unit area, V its speed).
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import cumulative_trapezoid

from .. import kernel
from ..config import CaseError
from ..pairs import cross_pairs
from ..schema import choice, integer, num
from ..state import Phase, State
from ..theory import sedimentation as theory
from ..walls import MirrorWalls
from .common import make_setup

NAME = "sedimentation"
DIMS = (1,)
# Overrides that make cases/sedimentation.yaml a run of a fraction of a second (the registry test,
# tests/test_scenes.py).
QUICK = {"time.t_end": 0.003, "scene.grid": 1001}
PARAMS = {
    "layer_bottom": num("Lower edge of the initial dust layer.", 0.6, "length"),
    "layer_top": num("Upper edge of the initial dust layer.", 0.8, "length"),
    "start": choice("Initial state: `rest` (the paper's: atmosphere (7.8) neglecting the dust, everything at "
                    "rest) or `equilibrium` (the terminal state: gas density from (7.7) with the dust's weight, "
                    "velocities (7.10)/(7.11)).", ["rest", "equilibrium"], "rest"),
    "equilibrium_gas_velocity": choice("Gas velocity of the `equilibrium` start: `incompressible` (7.10) or "
                                       "`quasi_static` (the compressible flux of this module).",
                                       ["incompressible", "quasi_static"], "incompressible"),
    "gas_theta_init": choice("Initial gas void fraction: `summation` (2.10) from the dust particles, or `step` "
                             "(gas.theta inside the layer, 1 outside).", ["summation", "step"], "summation"),
    "wall_ghosts": choice("Wall ghosts: `hydrostatic` (mirror ghosts with the pressure continued by "
                          "exp(2 g d / c^2)) or `mirror` (plain mirror).", ["hydrostatic", "mirror"], "hydrostatic"),
    "gas_lattice": choice("Gas particles: `uniform` (cell centres of a uniform lattice, spacing (xmax - xmin)/n, "
                          "masses m_a = rhohat_g(x_a) dp) or `equal_mass` (equal masses at the mass medians of "
                          "rhohat_g, the paper's suggestion).", ["uniform", "equal_mass"], "uniform"),
    "grid": integer("Points of the fine grid used to build the initial profiles.", 8001, minimum=101,
                    maximum=1_000_000),
}


def check(doc: dict) -> None:
    sc, dom = doc["scene"], doc["domain"]
    if dom["periodic"]:
        raise CaseError("domain.periodic", "the sedimentation scene has rigid walls; periodic must be false")
    if not dom["xmin"] <= sc["layer_bottom"] < sc["layer_top"]:
        raise CaseError("scene.layer_bottom", "need domain.xmin <= layer_bottom < layer_top")
    if not sc["layer_top"] <= dom["xmax"]:
        raise CaseError("scene.layer_top", "must be <= domain.xmax")
    if not doc["physics"]["pressure"]:
        raise CaseError("physics.pressure", "the sedimentation scene needs the gas pressure")
    if not doc["physics"]["walls"]:
        raise CaseError("physics.walls", "the sedimentation scene needs its rigid walls")
    if sc["start"] == "equilibrium" and not (doc["physics"]["gravity"] and doc["physics"]["drag"]
                                             and doc["drag"]["K"] > 0.0):
        raise CaseError("scene.start", "an equilibrium start needs gravity and drag with K > 0")


# ---------------------------------------------------------------------------
# Theory: the equilibrium gas column and its quasi-static flow
# ---------------------------------------------------------------------------


def equilibrium_gas_density(x, theta_g, rhohat_d, lam, mass):
    """rho_g(x) solving d rho_g/dx = -lambda (theta_g rho_g + rhohat_d), from (7.7) with P = c^2 rho_g.

    x [n] is a fine increasing grid, theta_g and rhohat_d [n] the void
    fraction and dust bulk density on it, lambda = g/c^2; rho_g(x[0]) is set
    so that the gas mass int theta_g rho_g dx equals ``mass``.  With
    rhohat_d = 0 and theta_g = 1 this is (7.8).  Integrating factor
    Lambda = lambda int theta_g:
    rho_g = e^{-Lambda} (rho_0 - lambda int_0^x e^{Lambda} rhohat_d).
    """
    Lam = lam * cumulative_trapezoid(theta_g, x, initial=0.0)
    inner = lam * cumulative_trapezoid(np.exp(Lam) * rhohat_d, x, initial=0.0)
    unit, load = np.exp(-Lam), np.exp(-Lam) * inner  # rho_g = rho_0 unit - load
    rho0 = (mass + np.trapezoid(theta_g * load, x)) / np.trapezoid(theta_g * unit, x)
    return rho0 * unit - load


def quasi_static_gas_flux(x, theta_g, rho_g, J_d, rho_d, lam):
    """Gas mass flux F(x) = rhohat_g v_g of a quasi-static compressible column (module notes).

    Solves dF/dx = -lambda theta_g F - theta_g (r0 + lambda J_d) - (rho_g/rho_d) dJ_d/dx
    with F(x[0]) = 0, and r0 = d rho_g(x[0])/dt chosen so that F(x[-1]) = 0.
    x [n] a fine increasing grid; theta_g, rho_g [n] the gas void fraction and
    intrinsic density; J_d [n] the dust mass flux rhohat_d v_d.  Returns (F, r0).
    """
    Lam = lam * cumulative_trapezoid(theta_g, x, initial=0.0)
    dJ = np.gradient(J_d, x)

    def solve(source):  # F = e^{-Lambda} int e^{Lambda} source, F(x0) = 0
        return np.exp(-Lam) * cumulative_trapezoid(np.exp(Lam) * source, x, initial=0.0)

    F_a = solve(-theta_g * lam * J_d - rho_g / rho_d * dJ)
    F_b = solve(-theta_g)
    r0 = -F_a[-1] / F_b[-1]
    return F_a + r0 * F_b, float(r0)


# ---------------------------------------------------------------------------
# SPH fields used by the initial conditions and the metrics
# ---------------------------------------------------------------------------


def smoothed(x, x_p, q_p, h):
    """sum_p q_p W(x - x_p, h): the SPH field of particle quantities q_p (e.g. m_j for rhohat_d)."""
    x = np.asarray(x, dtype=float)
    out = np.zeros(x.size)
    if x_p.size == 0:
        return out
    pp = cross_pairs(x[:, None], np.asarray(x_p, dtype=float)[:, None], kernel.SUPPORT * h)
    np.add.at(out, pp.i, kernel.W(pp.r, h, 1) * np.asarray(q_p, dtype=float)[pp.j])
    return out


def shepard(x, p: Phase, q, h):
    """Normalised SPH interpolant sum_a V_a q_a W / sum_a V_a W, V_a = m_a/rhohat_a, at points x."""
    V = p.m / p.rhohat
    return smoothed(x, p.x[:, 0], V * q, h) / smoothed(x, p.x[:, 0], V, h)


def dust_theta_field(x, dust: Phase, h, rho_d):
    """theta_d(x) = sum_j m_j W(x - x_j) / rho_d, the dust fraction the gas sees (2.10)."""
    return smoothed(x, dust.x[:, 0], dust.m, h) / rho_d


def interior(x_p, margin):
    """Mask of particles more than ``margin`` inside the lowest and highest particle."""
    return (x_p > x_p.min() + margin) & (x_p < x_p.max() - margin)


def equal_mass_positions(x, rhohat, n):
    """n equal-mass particles at the mass medians of the bulk density rhohat on grid x: (positions, m)."""
    M = cumulative_trapezoid(rhohat, x, initial=0.0)
    m = M[-1] / n
    return np.interp((np.arange(n) + 0.5) * m, M, x), m


# ---------------------------------------------------------------------------
# Scene interface
# ---------------------------------------------------------------------------


def _lam(case) -> float:
    return case["gravity.g"] / case["gas.c"] ** 2 if case["physics.gravity"] else 0.0


def build(case):
    xmin, xmax = case["domain.xmin"], case["domain.xmax"]
    n_g, n_d = case["gas.n"], case["dust.n"]
    lo, hi = case["scene.layer_bottom"], case["scene.layer_top"]
    rho_d, theta_d, K = case["dust.rho"], case["dust.theta"], case["drag.K"]
    g, lam = case["gravity.g"], _lam(case)
    dp = (xmax - xmin) / n_g
    h = case["kernel.h_factor"] * dp

    # Dust: cell centres of the layer, m = rhohat_d dp_d.
    dp_d = (hi - lo) / max(n_d, 1)
    x_d = lo + (np.arange(n_d) + 0.5) * dp_d
    m_d = np.full(n_d, theta_d * rho_d * dp_d)
    rh_d = np.full(n_d, theta_d * rho_d)
    if case["dust.density"] == "summation":
        rh_d = smoothed(x_d, x_d, m_d, h)
    dust = Phase(x=x_d[:, None], v=np.zeros((n_d, 1)), m=m_d, rhohat=rh_d, theta=rh_d / rho_d)

    # Fine-grid fields: dust bulk density and gas void fraction, then the gas density.
    X = np.linspace(xmin, xmax, case["scene.grid"])
    if case["scene.gas_theta_init"] == "summation":
        rhohat_dX = smoothed(X, x_d, m_d, h)
    else:
        rhohat_dX = np.where((X >= lo) & (X <= hi), theta_d * rho_d, 0.0) if n_d else np.zeros_like(X)
    theta_gX = 1.0 - rhohat_dX / rho_d
    rho_gX = case["gas.rho"] * np.exp(-lam * (X - xmin))  # (7.8), the dust neglected
    if case["scene.start"] == "equilibrium":
        mass = np.trapezoid(theta_gX * rho_gX, X)
        rho_gX = equilibrium_gas_density(X, theta_gX, rhohat_dX, lam, mass)
    if case["scene.gas_lattice"] == "uniform":
        x_g = xmin + (np.arange(n_g) + 0.5) * dp
    else:
        x_g, _ = equal_mass_positions(X, theta_gX * rho_gX, n_g)
    if case["scene.gas_theta_init"] == "summation":
        theta_g = 1.0 - smoothed(x_g, x_d, m_d, h) / rho_d  # (2.10)
    else:
        theta_g = np.interp(x_g, X, theta_gX)
    rho_g = np.interp(x_g, X, rho_gX)
    if case["scene.gas_lattice"] == "uniform":
        m_g = theta_g * rho_g * dp
    else:
        m_g = np.full(n_g, np.trapezoid(theta_gX * rho_gX, X) / n_g)
    gas = Phase(x=x_g[:, None], v=np.zeros((n_g, 1)), m=m_g, rhohat=theta_g * rho_g, theta=theta_g)

    if case["scene.start"] == "equilibrium" and n_d:
        rho_g_at_d = np.interp(x_d, X, rho_gX)
        v_d = theory.terminal_dust_velocity(dust.theta, g, rho_d, rho_g_at_d, K)
        dust = dust.with_(v=v_d[:, None])
        if case["scene.equilibrium_gas_velocity"] == "incompressible":
            v_g = theory.terminal_gas_velocity(1.0 - theta_g, g, rho_d, rho_g, K)
        else:
            F, _ = quasi_static_gas_flux(X, theta_gX, rho_gX, smoothed(X, x_d, m_d * v_d, h), rho_d, lam)
            v_g = np.interp(x_g, X, F) / gas.rhohat
        gas = gas.with_(v=v_g[:, None])

    lam_walls = lam if case["scene.wall_ghosts"] == "hydrostatic" else 0.0
    walls = MirrorWalls(xmin, xmax, kernel.SUPPORT * h, lam_walls)
    return make_setup(case, State(gas, dust), dp, boundary=walls)


def layer_state(case, setup, state: State) -> dict:
    """Figures of merit of one frame: the layer's interior velocities against (7.6), (7.10), (7.11)."""
    h = setup.model.h
    g, K, rho_d = case["gravity.g"], case["drag.K"], case["dust.rho"]
    gas, dust = state.gas, state.dust
    out = {"t": state.t, "v_gas_max_abs": float(np.abs(gas.v[:, 0]).max())}
    if not dust.n:
        return out
    x_d = dust.x[:, 0]
    inner = interior(x_d, kernel.SUPPORT * h)
    if not inner.any():  # the layer is thinner than two kernel supports (it has piled up on the wall)
        keys = ("delta_v_interior", "delta_v_theory_interior", "delta_v_rel_error", "v_dust_interior",
                "v_dust_theory_interior", "v_gas_layer", "v_gas_theory_layer")
        why = f"no dust particle lies more than 2h = {kernel.SUPPORT * h:.3g} inside the layer"
        out.update({k: float("nan") for k in keys}, **{f"{k}__unmeasured": why for k in keys})  # null in JSON
        out.update({"dust_bottom": float(x_d.min()), "dust_top": float(x_d.max()),
                    "rhohat_dust_min": float(dust.rhohat.min()), "rhohat_dust_max": float(dust.rhohat.max())})
        return out
    v_g_at_d = shepard(x_d, gas, gas.v[:, 0], h)
    rho_g_at_d = shepard(x_d, gas, gas.rhohat / gas.theta, h)
    dv = v_g_at_d - dust.v[:, 0]
    dv_th = theory.terminal_relative_velocity(dust.theta, g, rho_d, rho_g_at_d, K)
    x_g = gas.x[:, 0]
    in_layer = (x_g > x_d.min() + kernel.SUPPORT * h) & (x_g < x_d.max() - kernel.SUPPORT * h)
    theta_d_g = 1.0 - gas.theta[in_layer]
    out.update({
        "delta_v_interior": float(dv[inner].mean()),
        "delta_v_theory_interior": float(dv_th[inner].mean()),
        "delta_v_rel_error": float(dv[inner].mean() / dv_th[inner].mean() - 1.0),
        "v_dust_interior": float(dust.v[inner, 0].mean()),
        "v_dust_theory_interior": float(theory.terminal_dust_velocity(dust.theta[inner], g, rho_d,
                                                                      rho_g_at_d[inner], K).mean()),
        "v_gas_layer": float(gas.v[in_layer, 0].mean()) if in_layer.any() else float("nan"),
        "v_gas_theory_layer": float(theory.terminal_gas_velocity(
            theta_d_g, g, rho_d, gas.rhohat[in_layer] / gas.theta[in_layer], K).mean()) if in_layer.any()
        else float("nan"),
        "dust_bottom": float(x_d.min()),
        "dust_top": float(x_d.max()),
        "rhohat_dust_min": float(dust.rhohat.min()),
        "rhohat_dust_max": float(dust.rhohat.max()),
    })
    return out


def momentum_budget(setup, frames) -> dict:
    """Total momentum change against the gravity impulse and the walls' impulse, over the run."""
    s0, s1 = frames[0][2], frames[-1][2]
    model = setup.model
    g = 0.0 if model.gravity is None else float(model.gravity[0])
    mass = float(s0.gas.m.sum() + s0.dust.m.sum())
    dp = float(s1.momentum()[0] - s0.momentum()[0])
    gravity_impulse = mass * g * (s1.t - s0.t)
    wall = model.counters.get("wall_impulse", np.zeros(1))
    wall_impulse = float(np.asarray(wall).ravel()[0]) + float(model.boundary.counters["reflection_impulse"])
    return {
        "momentum_change": dp,
        "gravity_impulse": gravity_impulse,
        "wall_impulse": wall_impulse,
        "momentum_budget_residual": dp - gravity_impulse - wall_impulse,
        "momentum_budget_rel": abs(dp - gravity_impulse - wall_impulse) / abs(gravity_impulse or 1.0),
        "wall_reflections": int(model.boundary.counters["reflections"]),
    }


def metrics(case, setup, frames) -> dict:
    out = layer_state(case, setup, frames[-1][2])
    out["v_gas_max_abs_run"] = float(max(np.abs(f[2].gas.v[:, 0]).max() for f in frames))
    out.update(momentum_budget(setup, frames))
    return out
