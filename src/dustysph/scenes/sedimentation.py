"""A dust layer falling through an isothermal atmosphere: Monaghan (1997), section 7, Figs 4-7.

Gas fills [xmin, xmax] between rigid walls (``walls.MirrorWalls``), under
gravity g towards -x; a layer of dust particles occupies
[scene.layer_bottom, scene.layer_top].

In 2D the vertical is the last axis (y, the axis of gravity and of the walls)
and x is periodic: a horizontal layer across the box, the same column
repeated along x.  ``gas.n`` counts the gas particles along the longest side
(the column, as in 1D) and ``dust.n`` the dust particles across the layer's
thickness; the box's width must be a whole number of both spacings.  The
fine-grid profiles of the dust use the kernel integrated over the horizontal
(``projected_kernel``), which is the kernel itself in 1D.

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

import functools

import numpy as np
from scipy.integrate import cumulative_trapezoid

from .. import kernel, lattice
from ..config import CaseError
from ..pairs import cross_pairs
from ..schema import choice, integer, num
from ..state import Phase, State
from ..theory import sedimentation as theory
from ..walls import walls_for
from .common import make_setup

NAME = "sedimentation"
DIMS = (1, 2)
# Overrides that make cases/sedimentation.yaml a run of a fraction of a second (the registry test,
# tests/test_scenes.py).
QUICK = {"time.t_end": 0.003, "scene.grid": 1001}
QUICK_BY_DIM = {2: {"domain.xmin": "[0.0, 0.0]", "domain.xmax": "[0.2, 1.0]", "domain.periodic": "[true, false]",
                    "gas.n": 50}}  # a strip of the layer: 10 gas columns, 25 of dust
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
    "gradient_time": num("Time of the output frame at which the gas density gradient inside the layer is measured "
                         "against (7.7) (the frame nearest to it; null: the last frame). Fig. 7: 0.161.", None, "time",
                         minimum=0.0, nullable=True),
}


def check(doc: dict) -> None:
    sc = doc["scene"]
    dom = lattice.domain(doc)
    if dom.periodic[-1] or not dom.periodic[:-1].all():
        raise CaseError("domain.periodic", "the sedimentation scene has rigid walls on its vertical (last) axis and "
                                           "a periodic horizontal: periodic must be false in 1D, [true, false] in 2D")
    if not dom.lo[-1] <= sc["layer_bottom"] < sc["layer_top"]:
        raise CaseError("scene.layer_bottom", "need domain.xmin <= layer_bottom < layer_top (the vertical axis)")
    if not sc["layer_top"] <= dom.hi[-1]:
        raise CaseError("scene.layer_top", "must be <= domain.xmax (the vertical axis)")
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


def _points(x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    return x[:, None] if x.ndim == 1 else x


def smoothed(x, x_p, q_p, h, box=None):
    """sum_p q_p W(x - x_p, h): the SPH field of particle quantities q_p (e.g. m_j for rhohat_d).

    x [m] or [m, dim] points, x_p [n] or [n, dim] particles; ``box``: the pair search's box
    (periodic axes)."""
    x, x_p = _points(x), _points(x_p)
    out = np.zeros(x.shape[0])
    if x_p.shape[0] == 0:
        return out
    pp = cross_pairs(x, x_p, kernel.SUPPORT * h, box)
    np.add.at(out, pp.i, kernel.W(pp.r, h, x.shape[1]) * np.asarray(q_p, dtype=float)[pp.j])
    return out


def shepard(x, p: Phase, q, h, box=None):
    """Normalised SPH interpolant sum_a V_a q_a W / sum_a V_a W, V_a = m_a/rhohat_a, at points x."""
    V = p.m / p.rhohat
    return smoothed(x, p.x, V * q, h, box) / smoothed(x, p.x, V, h, box)


def dust_theta_field(x, dust: Phase, h, rho_d, box=None):
    """theta_d(x) = sum_j m_j W(x - x_j) / rho_d, the dust fraction the gas sees (2.10)."""
    return smoothed(x, dust.x, dust.m, h, box) / rho_d


def projected_kernel(y, h, dim):
    """The kernel integrated over the horizontal axes, a function of the vertical offset y: W itself in
    1D; int W(sqrt(x^2 + y^2)) dx in 2D (the field of a uniform row of particles, per unit mass and
    length).  From a table of q = |y|/h over the support (``_projected_table``), linearly interpolated."""
    y = np.asarray(y, dtype=float)
    if dim == 1:
        return kernel.W(np.abs(y), h, 1)
    q, table = _projected_table(dim)
    return np.interp(np.abs(y) / h, q, table, right=0.0) * kernel.SIGMA[dim] / h


@functools.lru_cache(maxsize=None)
def _projected_table(dim: int, points: int = 2001):
    """(q, F(q)) with F(q) = int f(sqrt(u^2 + q^2)) du over the support, f the M4 spline (2D: W = sigma f / h^2,
    so the row's field is sigma F(|y|/h) / h).  Trapezoidal rule on 4001 points in u."""
    if dim != 2:
        raise ValueError("the projected kernel is tabulated for 2D layers")
    q = np.linspace(0.0, kernel.SUPPORT, points)
    u = np.linspace(-kernel.SUPPORT, kernel.SUPPORT, 4001)
    r = np.sqrt(u[None, :] ** 2 + q[:, None] ** 2)
    f = kernel.W(r, 1.0, 2) / kernel.SIGMA[2]
    return q, np.trapezoid(f, u, axis=1)


def layer_profile(X, y_d, m_d_per_area, h, dim):
    """sum over the dust rows j of (m_j / area) W_projected(X - y_j): the horizontal average of the dust's
    bulk density on the vertical grid X (``smoothed`` in 1D)."""
    if dim == 1:
        return smoothed(X, y_d, m_d_per_area, h)
    out = np.zeros(np.size(X))
    for y, m in zip(np.asarray(y_d, dtype=float), np.asarray(m_d_per_area, dtype=float)):
        near = np.abs(X - y) < kernel.SUPPORT * h
        out[near] += m * projected_kernel(X[near] - y, h, dim)
    return out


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
    dom = lattice.domain(case.doc)
    dim, v = dom.dim, dom.dim - 1  # v: the vertical axis (gravity, walls)
    xmin, xmax = float(dom.lo[v]), float(dom.hi[v])
    n_g, n_d = case["gas.n"], case["dust.n"]
    lo, hi = case["scene.layer_bottom"], case["scene.layer_top"]
    rho_d, theta_d, K = case["dust.rho"], case["dust.theta"], case["drag.K"]
    g, lam = case["gravity.g"], _lam(case)
    dp, counts = lattice.spacing(dom, n_g, "gas.n")  # 1D: (xmax - xmin) / n
    h = case["kernel.h_factor"] * dp
    width = dom.length[:v]  # the horizontal sides (none in 1D)

    # Dust: cell centres of the layer, m = rhohat_d dp_d^dim; across the horizontal at the same spacing.
    dp_d = (hi - lo) / max(n_d, 1)
    y_d = lo + (np.arange(n_d) + 0.5) * dp_d
    across = np.rint(width / dp_d).astype(int) if n_d else np.zeros(v, int)
    if n_d and np.any(np.abs(width / dp_d - across) > 1e-9 * np.maximum(across, 1)):
        raise CaseError("dust.n", f"= {n_d} across the layer gives the dust spacing {dp_d:.6g}; the box's width "
                                  f"{width.min():.6g} must be a whole number of it")
    axes = [dom.lo[a] + (np.arange(across[a]) + 0.5) * dp_d for a in range(v)] + [y_d]
    x_d = np.stack([c.ravel() for c in np.meshgrid(*axes, indexing="ij")], axis=1) if n_d else np.zeros((0, dim))
    m_d = np.full(x_d.shape[0], theta_d * rho_d * dp_d**dim)
    rh_d = np.full(x_d.shape[0], theta_d * rho_d)
    box = dom.pair_box(kernel.SUPPORT * h)
    if case["dust.density"] == "summation":
        rh_d = smoothed(x_d, x_d, m_d, h, box)
    dust = Phase(x=x_d, v=np.zeros((x_d.shape[0], dim)), m=m_d, rhohat=rh_d, theta=rh_d / rho_d)

    # Fine-grid fields along the vertical: dust bulk density and gas void fraction, then the gas density.
    X = np.linspace(xmin, xmax, case["scene.grid"])
    if case["scene.gas_theta_init"] == "summation":
        rhohat_dX = layer_profile(X, y_d, np.full(n_d, theta_d * rho_d * dp_d), h, dim)
    else:
        rhohat_dX = np.where((X >= lo) & (X <= hi), theta_d * rho_d, 0.0) if n_d else np.zeros_like(X)
    theta_gX = 1.0 - rhohat_dX / rho_d
    rho_gX = case["gas.rho"] * np.exp(-lam * (X - xmin))  # (7.8), the dust neglected
    if case["scene.start"] == "equilibrium":
        mass = np.trapezoid(theta_gX * rho_gX, X)
        rho_gX = equilibrium_gas_density(X, theta_gX, rhohat_dX, lam, mass)
    if case["scene.gas_lattice"] == "uniform":
        y_g = xmin + (np.arange(counts[v]) + 0.5) * dp
    else:
        y_g, _ = equal_mass_positions(X, theta_gX * rho_gX, counts[v])
    axes = [dom.lo[a] + (np.arange(counts[a]) + 0.5) * dp for a in range(v)] + [y_g]
    grid = np.meshgrid(*axes, indexing="ij")
    x_g = np.stack([c.ravel() for c in grid], axis=1)
    y = x_g[:, v]
    if case["scene.gas_theta_init"] == "summation":
        theta_g = 1.0 - smoothed(x_g, x_d, m_d, h, box) / rho_d  # (2.10)
    else:
        theta_g = np.interp(y, X, theta_gX)
    rho_g = np.interp(y, X, rho_gX)
    if case["scene.gas_lattice"] == "uniform":
        m_g = theta_g * rho_g * dp**dim
    else:
        m_g = np.full(y.size, np.trapezoid(theta_gX * rho_gX, X) / counts[v] * dp ** (dim - 1))
    gas = Phase(x=x_g, v=np.zeros((y.size, dim)), m=m_g, rhohat=theta_g * rho_g, theta=theta_g)

    if case["scene.start"] == "equilibrium" and n_d:
        rho_g_at_d = np.interp(x_d[:, v], X, rho_gX)
        v_d = np.zeros((x_d.shape[0], dim))
        v_d[:, v] = theory.terminal_dust_velocity(dust.theta, g, rho_d, rho_g_at_d, K)
        dust = dust.with_(v=v_d)
        v_g = np.zeros((y.size, dim))
        if case["scene.equilibrium_gas_velocity"] == "incompressible":
            v_g[:, v] = theory.terminal_gas_velocity(1.0 - theta_g, g, rho_d, rho_g, K)
        else:
            per_row = theta_d * rho_d * dp_d * v_d[:n_d, v]  # the first column: one dust particle per row
            F, _ = quasi_static_gas_flux(X, theta_gX, rho_gX, layer_profile(X, y_d, per_row, h, dim), rho_d, lam)
            v_g[:, v] = np.interp(y, X, F) / gas.rhohat
        gas = gas.with_(v=v_g)

    lam_walls = lam if case["scene.wall_ghosts"] == "hydrostatic" else 0.0
    walls = walls_for(dom.lo, dom.hi, [v], kernel.SUPPORT * h, lam_walls, gravity_axis=v)
    return make_setup(case, State(gas, dust), dp, boundary=walls)


def layer_state(case, setup, state: State) -> dict:
    """Figures of merit of one frame: the layer's interior velocities against (7.6), (7.10), (7.11).

    Along the vertical (the last axis); in 2D every column of the layer counts alike."""
    h, box = setup.model.h, setup.model.box
    v = state.dim - 1
    g, K, rho_d = case["gravity.g"], case["drag.K"], case["dust.rho"]
    gas, dust = state.gas, state.dust
    out = {"t": state.t, "v_gas_max_abs": float(np.abs(gas.v[:, v]).max())}
    if not dust.n:
        return out
    x_d = dust.x[:, v]
    inner = interior(x_d, kernel.SUPPORT * h)
    if not inner.any():  # the layer is thinner than two kernel supports (it has piled up on the wall)
        keys = ("delta_v_interior", "delta_v_theory_interior", "delta_v_rel_error", "v_dust_interior",
                "v_dust_theory_interior", "v_gas_layer", "v_gas_theory_layer")
        why = f"no dust particle lies more than 2h = {kernel.SUPPORT * h:.3g} inside the layer"
        out.update({k: float("nan") for k in keys}, **{f"{k}__unmeasured": why for k in keys})  # null in JSON
        out.update({"dust_bottom": float(x_d.min()), "dust_top": float(x_d.max()),
                    "rhohat_dust_min": float(dust.rhohat.min()), "rhohat_dust_max": float(dust.rhohat.max())})
        return out
    v_g_at_d = shepard(dust.x, gas, gas.v[:, v], h, box)
    rho_g_at_d = shepard(dust.x, gas, gas.rhohat / gas.theta, h, box)
    dv = v_g_at_d - dust.v[:, v]
    dv_th = theory.terminal_relative_velocity(dust.theta, g, rho_d, rho_g_at_d, K)
    x_g = gas.x[:, v]
    in_layer = (x_g > x_d.min() + kernel.SUPPORT * h) & (x_g < x_d.max() - kernel.SUPPORT * h)
    theta_d_g = 1.0 - gas.theta[in_layer]
    out.update({
        "delta_v_interior": float(dv[inner].mean()),
        "delta_v_theory_interior": float(dv_th[inner].mean()),
        "delta_v_rel_error": float(dv[inner].mean() / dv_th[inner].mean() - 1.0),
        "v_dust_interior": float(dust.v[inner, v].mean()),
        "v_dust_theory_interior": float(theory.terminal_dust_velocity(dust.theta[inner], g, rho_d,
                                                                      rho_g_at_d[inner], K).mean()),
        "v_gas_layer": float(gas.v[in_layer, v].mean()) if in_layer.any() else float("nan"),
        "v_gas_theory_layer": float(theory.terminal_gas_velocity(
            theta_d_g, g, rho_d, gas.rhohat[in_layer] / gas.theta[in_layer], K).mean()) if in_layer.any()
        else float("nan"),
        "dust_bottom": float(x_d.min()),
        "dust_top": float(x_d.max()),
        "rhohat_dust_min": float(dust.rhohat.min()),
        "rhohat_dust_max": float(dust.rhohat.max()),
    })
    out.update(gradient_inside(case, setup, state))
    return out


def gradient_inside(case, setup, state: State) -> dict:
    """The gas density gradient inside the layer against (7.7): a least-squares slope of rho_g = rhohat/theta
    against the height over the gas particles more than 2h inside the outermost dust, and the mean of
    -g (rhohat_g + rhohat_d) / c^2 over them (rhohat_d the SPH dust field at the gas, (2.10))."""
    h, box = setup.model.h, setup.model.box
    v = state.dim - 1
    gas, dust = state.gas, state.dust
    y, y_d = gas.x[:, v], dust.x[:, v]
    inside = (y > y_d.min() + kernel.SUPPORT * h) & (y < y_d.max() - kernel.SUPPORT * h)
    if inside.sum() < 3:
        why = "fewer than 3 gas particles lie more than 2h inside the layer"
        return {"grad_inside": float("nan"), "grad_inside_theory": float("nan"), "grad_inside_rel_error": float("nan"),
                "grad_inside__unmeasured": why, "grad_inside_theory__unmeasured": why,
                "grad_inside_rel_error__unmeasured": why}
    rho = gas.rhohat / gas.theta
    rhohat_d = smoothed(gas.x[inside], dust.x, dust.m, h, box)
    grad = float(np.polyfit(y[inside], rho[inside], 1)[0])
    theory_grad = float(np.mean(-case["gravity.g"] * (gas.rhohat[inside] + rhohat_d) / case["gas.c"] ** 2))
    return {"grad_inside": grad, "grad_inside_theory": theory_grad, "grad_inside_rel_error": grad / theory_grad - 1.0}


def momentum_budget(setup, frames) -> dict:
    """Total momentum change along the vertical against the gravity impulse and the walls' impulse, over the run."""
    s0, s1 = frames[0][2], frames[-1][2]
    model = setup.model
    v = s0.dim - 1
    g = 0.0 if model.gravity is None else float(model.gravity[v])
    mass = float(s0.gas.m.sum() + s0.dust.m.sum())
    dp = float(s1.momentum()[v] - s0.momentum()[v])
    gravity_impulse = mass * g * (s1.t - s0.t)
    wall = model.counters.get("wall_impulse", np.zeros(s0.dim))
    wall_impulse = float(np.asarray(wall).ravel()[v]) + float(model.boundary.counters["reflection_impulse"])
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
    at = case["scene.gradient_time"]
    if at is not None:  # the gradient at the frame nearest the asked time (Fig. 7: 0.161), not the last one
        frame = min(frames, key=lambda f: abs(f[1] - at))[2]
        for key in ("grad_inside", "grad_inside_theory", "grad_inside_rel_error"):
            out.pop(f"{key}__unmeasured", None)
        out.update(gradient_inside(case, setup, frame))
        out["grad_time"] = float(frame.t)
    else:
        out["grad_time"] = float(frames[-1][1])
    v = frames[-1][2].dim - 1
    out["v_gas_max_abs_run"] = float(max(np.abs(f[2].gas.v[:, v]).max() for f in frames))
    last = frames[-1][2]
    if v:  # across the layer: a 1D column has none; in 2D the columns stay alike only while nothing breaks the symmetry
        out["v_gas_horizontal_rms"] = float(np.sqrt(np.mean(last.gas.v[:, :v] ** 2)))
        at = frames[-1][2] if case["scene.gradient_time"] is None else \
            min(frames, key=lambda f: abs(f[1] - case["scene.gradient_time"]))[2]
        out["v_gas_horizontal_rms_at_gradient_time"] = float(np.sqrt(np.mean(at.gas.v[:, :v] ** 2)))
        s0 = frames[0][2]  # how far the gas columns differ at the start: theta_g against its mean over each row
        _, row = np.unique(s0.gas.x[:, v], return_inverse=True)  # the rows of the initial lattice
        mean = np.bincount(row, weights=s0.gas.theta) / np.bincount(row)
        out["theta_gas_column_spread"] = float(np.abs(s0.gas.theta - mean[row]).max())
    else:
        why = "a 1D column has no horizontal velocity"
        for key in ("v_gas_horizontal_rms", "v_gas_horizontal_rms_at_gradient_time", "theta_gas_column_spread"):
            out[key] = float("nan")
            out[f"{key}__unmeasured"] = why
    if last.dust.n:
        out["layer_thickness"] = float(last.dust.x[:, v].max() - last.dust.x[:, v].min())
    out.update(momentum_budget(setup, frames))
    return out
