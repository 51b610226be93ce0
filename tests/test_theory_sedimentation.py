"""The dust-layer theory of Monaghan (1997), section 7: atmosphere, terminal state, Kynch waves.

Layers: closed-form checks of the isothermal atmosphere (7.8) and its particle
placement; the terminal state (7.6), (7.7), (7.10), (7.11) against the steady
continuum equations it solves; the analytic Kynch solutions against their own
defining relations (Rankine-Hugoniot, f'(theta) = xi, entropy condition); and
the Godunov reference solver against the analytic solutions, with measured
convergence order.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
from scipy import integrate

from dustysph.theory import sedimentation as sed

EPS = np.finfo(float).eps

# Paper parameters (Monaghan 1997, section 7): used as test data only.
PAPER = dict(c=10.0, g=10.0, K=10.0, rho_d=1000.0, theta_d=0.001, x_front0=0.6, x_rear0=0.8)

# Synthetic layers with resolvable wave structure (theta_hat = 0.001 makes the
# paper's fan narrower than a cell): delta_v for (a), A for (b).
DV, A = 1.0, 5.0
X_FRONT0, X_REAR0 = 0.6, 0.8


def constant_dv_problem(theta_hat, delta_v=DV):
    layer = sed.top_hat_constant_dv(theta_hat, delta_v, X_FRONT0, X_REAR0)
    return (
        layer,
        lambda th: sed.kynch_flux_constant_dv(th, delta_v),
        lambda th: sed.kynch_speed_constant_dv(th, delta_v),
    )


def constant_k_problem(theta_hat, A_=A):
    layer = sed.top_hat_constant_k(theta_hat, A_, X_FRONT0, X_REAR0)
    return (
        layer,
        lambda th: sed.kynch_flux_constant_k(th, A_),
        lambda th: sed.kynch_speed_constant_k(th, A_),
    )


# (problem builder, theta_hat, t_end): t_end below each layer's t_valid().
# (b) covers all three structures: simple (0.2 < theta_i), compound rear
# (theta_i < 0.3 <= 1/3) and compound front and rear (0.4 > 1/3).
CASES = {
    "dv-0.2": (constant_dv_problem, 0.2, 0.5),
    "dv-0.6": (constant_dv_problem, 0.6, 0.3),
    "k-0.2": (constant_k_problem, 0.2, 0.5),
    "k-0.3": (constant_k_problem, 0.3, 0.5),
    "k-0.4": (constant_k_problem, 0.4, 0.5),
}


def godunov(problem, theta_hat, t_end, n):
    layer, flux, speed = problem(theta_hat)
    theta0 = sed.top_hat_cell_averages(n, theta_hat, X_FRONT0, X_REAR0)
    return layer, sed.solve_godunov(theta0, t_end, flux, speed)


def exact_cell_averages(layer, t, n, n_sub=16):
    """Cell averages of the exact solution by a 16-point midpoint rule per cell.

    Its error is at most one jump * dx/16 per discontinuity, well below the
    scheme's O(dx) error, so it does not pollute the measured order.
    """
    xs = (np.arange(n * n_sub) + 0.5) / (n * n_sub)
    return layer.theta(xs, t).reshape(n, n_sub).mean(axis=1)


# ---------------------------------------------------------------------------
# Isothermal atmosphere (7.8)
# ---------------------------------------------------------------------------


def test_column_mass_is_the_integral_of_the_density():
    g, c, rho0 = PAPER["g"], PAPER["c"], 1.3
    for x0, x in [(0.0, 1.0), (0.3, 0.31), (-0.5, 2.0)]:
        quad, _ = integrate.quad(lambda s: sed.hydrostatic_gas_density(s, g, c, rho0), x0, x, epsabs=0, epsrel=1e-13)
        # Quadrature asked for 1e-13 (quad's floor is 50 eps); the expm1 form is a few ulps.
        assert sed.hydrostatic_column_mass(x, g, c, rho0, x0) == pytest.approx(quad, rel=1e-13)
        # hydrostatic_height inverts it: round trip to a few ulps of the height span.
        assert sed.hydrostatic_height(quad, g, c, rho0, x0) == pytest.approx(x, abs=1e-14 * (abs(x) + abs(x0)))


def test_density_is_hydrostatic():
    # c^2 d rho/dx = -g rho; the exponential ratio over a step is exact to round-off.
    g, c = PAPER["g"], PAPER["c"]
    x = np.linspace(0.0, 1.0, 11)
    rho = sed.hydrostatic_gas_density(x, g, c)
    assert rho[0] == 1.0
    np.testing.assert_allclose(rho[1:] / rho[:-1], np.exp(-g * 0.1 / c**2), rtol=1e-14)


def test_median_positions_give_equal_masses_and_reproduce_the_density():
    g, c, rho0, n = PAPER["g"], PAPER["c"], 1.0, 100
    x, m = sed.hydrostatic_positions(n, 0.0, 1.0, g, c, rho0)
    M = sed.hydrostatic_column_mass(x, g, c, rho0)
    M_tot = sed.hydrostatic_column_mass(1.0, g, c, rho0)
    assert m == pytest.approx(M_tot / n, rel=1e-15)
    # Masses between neighbours are m and between the end particles and the walls m/2:
    # differences of M ~ 1 carry ~1e-16 absolute error, i.e. ~1e-14 of m = 0.0095.
    np.testing.assert_allclose(np.diff(M), m, rtol=1e-12)
    assert M[0] == pytest.approx(m / 2, rel=1e-12)
    assert M_tot - M[-1] == pytest.approx(m / 2, rel=1e-12)
    # Positions reproduce the density: for rho ~ e^{-x/H}, the exact mass between
    # neighbours gives m/dx = rho(midpoint) sinh(u)/u, u = dx/(2H), to round-off.
    dx = np.diff(x)
    mid = 0.5 * (x[1:] + x[:-1])
    u = dx / (2.0 * c**2 / g)
    np.testing.assert_allclose(m / dx, sed.hydrostatic_gas_density(mid, g, c, rho0) * np.sinh(u) / u, rtol=1e-12)
    # Independent of exactness: m/dx is within the O(u^2) = 2e-7 of rho(midpoint).
    np.testing.assert_allclose(m / dx, sed.hydrostatic_gas_density(mid, g, c, rho0), rtol=1e-6)


def test_centroid_positions_are_cell_centres_of_mass():
    g, c, rho0, n = 4.0, 1.0, 2.0, 20  # strong stratification, H = 0.25, so the two conventions differ
    x_c, m = sed.hydrostatic_positions(n, 0.0, 1.0, g, c, rho0, centre="centroid")
    x_m, _ = sed.hydrostatic_positions(n, 0.0, 1.0, g, c, rho0, centre="median")
    edges = sed.hydrostatic_height(np.arange(n + 1) * m, g, c, rho0, 0.0)
    for k in range(n):
        a, b = edges[k], edges[k + 1]
        first_moment, _ = integrate.quad(
            lambda s: (s - x_c[k]) * sed.hydrostatic_gas_density(s, g, c, rho0), a, b, epsabs=1e-14 * m * (b - a)
        )
        # Zero first moment about x_c relative to m * (cell width): round-off level.
        assert abs(first_moment) <= 1e-12 * m * (b - a)
        # Density falls with height, so the centre of mass lies above the mass median,
        # by (b - a)^2/(24 H) up to a relative O((b - a)/H) <= 0.05 in the bottom cell.
        assert a < x_m[k] < x_c[k] < b
    H, width = c**2 / g, edges[1] - edges[0]
    assert x_c[0] - x_m[0] == pytest.approx(width**2 / (24 * H), rel=0.05)


# ---------------------------------------------------------------------------
# Terminal state (7.6), (7.7), (7.10), (7.11)
# ---------------------------------------------------------------------------


@pytest.fixture
def random_states():
    rng = np.random.default_rng(1997)
    n = 1000
    return dict(
        theta_d=rng.uniform(1e-4, 0.999, n),
        g=rng.uniform(0.5, 20.0, n),
        rho_d=10.0 ** rng.uniform(-1.0, 4.0, n),
        rho_g=10.0 ** rng.uniform(-1.0, 1.0, n),
        K=10.0 ** rng.uniform(-1.0, 2.0, n),
    )


def test_terminal_state_solves_the_steady_continuum_equations(random_states):
    s = random_states
    th_d = s["theta_d"]
    th_g = 1.0 - th_d
    dV = sed.terminal_relative_velocity(th_d, s["g"], s["rho_d"], s["rho_g"], s["K"])
    P_x = sed.terminal_pressure_gradient(th_d, s["g"], s["rho_d"], s["rho_g"])
    # dv_g/dt and dv_d/dt of the continuum model, gravity -g, at the terminal state.
    gas = [-P_x / s["rho_g"], -s["K"] * dV / (th_g * s["rho_g"]), -s["g"] * np.ones_like(th_d)]
    dust = [-P_x / s["rho_d"], s["K"] * dV / (th_d * s["rho_d"]), -s["g"] * np.ones_like(th_d)]
    for terms in (gas, dust):
        scale = np.max(np.abs(terms), axis=0)
        # Each term is a handful of roundings: residual ~ 10 eps * largest term.
        assert np.all(np.abs(np.sum(terms, axis=0)) <= 50 * EPS * scale)


def test_terminal_velocities_have_zero_volume_flux_and_the_relative_velocity(random_states):
    s = random_states
    args = (s["theta_d"], s["g"], s["rho_d"], s["rho_g"], s["K"])
    th_d = s["theta_d"]
    v_g, v_d = sed.terminal_gas_velocity(*args), sed.terminal_dust_velocity(*args)
    dV = sed.terminal_relative_velocity(*args)
    flux_scale = (1 - th_d) * np.abs(v_g) + th_d * np.abs(v_d)
    # Two products and a sum: round-off is a few eps of the larger volume flux.
    assert np.all(np.abs((1 - th_d) * v_g + th_d * v_d) <= 10 * EPS * flux_scale)
    assert np.all(np.abs((v_g - v_d) - dV) <= 10 * EPS * np.abs(dV))
    # Sign convention: heavy dust falls (v_d < 0), displaced gas rises.
    heavy = s["rho_d"] > s["rho_g"]
    assert np.all(dV[heavy] > 0) and np.all(v_d[heavy] < 0) and np.all(v_g[heavy] > 0)


def test_terminal_state_matches_the_papers_numbers():
    p = PAPER
    g, c, K, rho_d, th = p["g"], p["c"], p["K"], p["rho_d"], p["theta_d"]
    rho_g = sed.hydrostatic_gas_density(0.7, g, c)  # layer centre at t = 0
    dV = sed.terminal_relative_velocity(th, g, rho_d, rho_g, K)
    # The paper quotes DeltaV = 1.0 to two figures: half a unit in the last digit.
    assert abs(dV - 1.0) <= 0.05
    # The paper: "the velocity of the gas within the dust layer is negligible".
    assert sed.terminal_gas_velocity(th, g, rho_d, rho_g, K) <= 1e-3 * dV
    # Fig. 7 at t = 0.161: the layer has fallen ~0.16, centre near x = 0.54.
    rho_g = sed.hydrostatic_gas_density(0.54, g, c)
    inside = sed.terminal_gas_density_gradient(th, g, c, rho_d, rho_g)
    outside = sed.terminal_gas_density_gradient(0.0, g, c, rho_d, rho_g)
    # Paper's theory value 0.20 (two figures, +-0.005) and atmosphere value 0.1 (one figure, +-0.05).
    # With the local rho_g = 0.947 theory gives 0.195, which rounds to 0.19; the
    # paper's 0.20 is what rho_g = rho(0) = 1 gives (0.1999), i.e. it neglects the
    # atmosphere's stratification in (7.7) as it does in (7.9).
    assert -0.20 <= inside <= -0.19
    assert abs(sed.terminal_gas_density_gradient(th, g, c, rho_d, 1.0) + 0.20) <= 0.005
    assert abs(outside + 0.1) <= 0.05
    # Outside the layer it is the hydrostatic gradient of (7.8) exactly.
    assert outside == pytest.approx(-g / c**2 * rho_g, rel=1e-15)


# ---------------------------------------------------------------------------
# Kynch fluxes and the analytic wave structures
# ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    "flux, speed, scale",
    [
        (sed.kynch_flux_constant_dv, sed.kynch_speed_constant_dv, DV),
        (sed.kynch_flux_constant_k, sed.kynch_speed_constant_k, A),
    ],
)
def test_speed_is_the_derivative_of_the_flux(flux, speed, scale):
    theta = np.linspace(0.0, 1.0, 101)
    h = 1e-5
    fd = (flux(theta + h, scale) - flux(theta - h, scale)) / (2 * h)
    # Central difference error: |f'''| h^2/6 <= 12 A * 1e-10/6, plus round-off eps*A/h ~ 1e-11 A.
    np.testing.assert_allclose(speed(theta, scale), fd, atol=1e-9 * scale)
    assert sed.kynch_speed_constant_dv(0.0, DV) == -DV  # (7.12): advection speed DeltaV (2 theta - 1)


def test_constant_k_fan_inverse_on_both_branches():
    # Away from theta_i (where f'' = 0 and the inverse is ill-conditioned) both
    # branches invert f' to round-off: |d theta/d xi| = 1/|f''| <= 1/(0.08 A).
    for branch, theta in [("dilute", np.linspace(0.0, 0.2, 41)), ("middle", np.linspace(0.22, 0.5, 41))]:
        inv = sed._inverse_speed_constant_k(A, branch)
        np.testing.assert_allclose(inv(sed.kynch_speed_constant_k(theta, A)), theta, atol=1e-12)


def test_constant_k_tangent_points():
    f = lambda th: sed.kynch_flux_constant_k(th, A)  # noqa: E731
    assert sed._tangent_point_constant_k(0.0) == pytest.approx(1.0 / 3.0, rel=1e-15)
    assert sed._tangent_point_constant_k(sed.THETA_INFLECTION_CONSTANT_K) == pytest.approx(
        sed.THETA_INFLECTION_CONSTANT_K, rel=1e-12
    )
    for th_b in [0.0, 0.25, 0.3, 0.4, 0.5]:
        a = sed._tangent_point_constant_k(th_b)
        chord = (f(th_b) - f(a)) / (th_b - a)
        # Tangency f'(a) = chord slope; both are O(A) and differ by round-off.
        assert sed.kynch_speed_constant_k(a, A) == pytest.approx(chord, abs=1e-13 * A)


ALL_PROBLEMS = [constant_dv_problem(th) for th in (0.001, 0.2, 0.5, 0.6, 1.0)] + [
    constant_k_problem(th) for th in (0.001, 0.2, 0.25, 0.3, 1.0 / 3.0, 0.4, 0.5)
]
PROBLEM_IDS = [f"dv-{th}" for th in (0.001, 0.2, 0.5, 0.6, 1.0)] + [
    f"k-{th:.3g}" for th in (0.001, 0.2, 0.25, 0.3, 1.0 / 3.0, 0.4, 0.5)
]


@pytest.mark.parametrize("layer, flux, speed", ALL_PROBLEMS, ids=PROBLEM_IDS)
def test_analytic_waves_satisfy_their_defining_relations(layer, flux, speed):
    for riemann in (layer.front, layer.rear):
        states = [riemann.theta_left]
        for w in riemann.waves:
            assert w.theta_left == states[-1]  # waves join continuously
            states.append(w.theta_right)
            if isinstance(w, sed.Shock):
                rh = (flux(w.theta_right) - flux(w.theta_left)) / (w.theta_right - w.theta_left)
                assert w.speed == pytest.approx(rh, abs=1e-13)  # Rankine-Hugoniot to round-off
                # Oleinik entropy condition: f lies on the correct side of the chord.
                s = np.linspace(min(w.theta_left, w.theta_right), max(w.theta_left, w.theta_right), 201)
                chord = flux(w.theta_left) + w.speed * (s - w.theta_left)
                sign = 1.0 if w.theta_left < w.theta_right else -1.0
                assert np.all(sign * (flux(s) - chord) >= -1e-13)
            else:
                assert w.speed_left == pytest.approx(speed(w.theta_left), abs=1e-13)
                assert w.speed_right == pytest.approx(speed(w.theta_right), abs=1e-13)
                xi = np.linspace(w.speed_left, w.speed_right, 51)
                np.testing.assert_allclose(speed(w.theta_of_speed(xi)), xi, atol=1e-12)
                assert np.all(np.diff(xi) >= 0)
        assert states[-1] == riemann.theta_right
    # Exact mass conservation before interaction: midpoint rule on 2e5 points has
    # error <= theta_hat * dx per discontinuity, 2.5e-5 of the layer's mass.
    t = 0.99 * min(layer.t_interaction, 0.3)
    x = (np.arange(200_000) + 0.5) / 200_000 * 4.0 - 2.0  # [-2, 2]: room for waves, walls ignored
    mass = layer.theta(x, t).sum() * 4.0 / x.size
    assert mass == pytest.approx(layer.theta_hat * (X_REAR0 - X_FRONT0), rel=1e-4)


def test_paper_kynch_positions_and_interaction_time():
    th, L = 0.2, X_REAR0 - X_FRONT0
    layer = sed.top_hat_constant_dv(th, DV, X_FRONT0, X_REAR0)
    t = 0.37
    p = layer.wave_positions(t)
    assert p.front_lower == pytest.approx(X_FRONT0 - DV * t, abs=1e-15)  # fan leading edge
    assert p.front_upper == pytest.approx(X_FRONT0 + DV * (2 * th - 1) * t, abs=1e-15)  # fan trailing edge
    assert p.rear_lower == p.rear_upper == pytest.approx(X_REAR0 - DV * (1 - th) * t, abs=1e-15)  # shock
    # The front spreads over 2 DeltaV theta_hat t, as the paper states after (7.12).
    assert p.front_upper - p.front_lower == pytest.approx(2 * DV * th * t, rel=1e-13)
    assert layer.t_interaction == pytest.approx(L / (DV * th), rel=1e-14)
    p = layer.wave_positions(layer.t_interaction)
    assert p.front_upper == pytest.approx(p.rear_lower, abs=1e-14)


def test_constant_k_positions_and_interaction_time():
    th, L = 0.2, X_REAR0 - X_FRONT0
    layer = sed.top_hat_constant_k(th, A, X_FRONT0, X_REAR0)
    t = 0.37
    p = layer.wave_positions(t)
    assert p.front_lower == p.front_upper == pytest.approx(X_FRONT0 - A * th * (1 - th) ** 2 * t, abs=1e-15)
    assert p.rear_lower == pytest.approx(X_REAR0 - 2 * A * th * (1 - th) * (1 - 2 * th) * t, abs=1e-15)
    assert p.rear_upper == X_REAR0  # dilute dust does not settle under constant K
    assert layer.t_interaction == pytest.approx(L / (A * th * (1 - th) * (1 - 3 * th)), rel=1e-14)
    # With the paper's parameters the rear fan overtakes the front shock at t ~ 0.2,
    # before the paper's frames at 0.433.
    g, c, K, rho_d, th = (PAPER[k] for k in ("g", "c", "K", "rho_d", "theta_d"))
    A_paper = sed.drag_velocity_scale(g, rho_d, sed.hydrostatic_gas_density(0.7, g, c), K)
    paper = sed.top_hat_constant_k(th, A_paper, PAPER["x_front0"], PAPER["x_rear0"])
    assert 0.19 < paper.t_interaction < 0.21


def test_sign_structure_of_the_analytic_solutions():
    # (a) convex flux: fan at the front, shock at the rear, for every theta_hat.
    for th in (0.001, 0.2, 0.6):
        layer = constant_dv_problem(th)[0]
        assert [type(w) for w in layer.front.waves] == [sed.Fan]
        assert [type(w) for w in layer.rear.waves] == [sed.Shock]
    # (b) reversed for theta_hat <= theta_i; compound waves above it.
    for th in (0.001, 0.2):
        layer = constant_k_problem(th)[0]
        assert [type(w) for w in layer.front.waves] == [sed.Shock]
        assert [type(w) for w in layer.rear.waves] == [sed.Fan]
    layer = constant_k_problem(0.3)[0]
    assert [type(w) for w in layer.front.waves] == [sed.Shock]
    assert [type(w) for w in layer.rear.waves] == [sed.Shock, sed.Fan]
    layer = constant_k_problem(0.4)[0]
    assert [type(w) for w in layer.front.waves] == [sed.Shock, sed.Fan]
    assert [type(w) for w in layer.rear.waves] == [sed.Shock, sed.Fan]


# ---------------------------------------------------------------------------
# Layer edges
# ---------------------------------------------------------------------------


def test_layer_edges_interpolates_crossings():
    x = np.linspace(0.0, 1.0, 11)
    theta = np.clip(np.minimum((x - 0.2) / 0.2, (0.9 - x) / 0.1), 0.0, 1.0) * 0.5  # ramp up, plateau, ramp down
    front, rear = sed.layer_edges(theta, x, 0.5, theta_hat=0.5)
    # Linear profile between samples: interpolation is exact to round-off.
    assert front == pytest.approx(0.3, abs=1e-15) and rear == pytest.approx(0.85, abs=1e-15)
    perm = np.random.default_rng(0).permutation(x.size)
    assert sed.layer_edges(theta[perm], x[perm], 0.5) == (front, rear)  # order-free, default theta_hat = max
    assert all(np.isnan(sed.layer_edges(np.zeros(5), np.arange(5.0), 0.5, theta_hat=1.0)))


# ---------------------------------------------------------------------------
# Godunov reference solver
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("flux, scale", [(sed.kynch_flux_constant_dv, DV), (sed.kynch_flux_constant_k, A)])
def test_unimodal_godunov_flux_matches_brute_force_extremum(flux, scale):
    rng = np.random.default_rng(7)
    tl, tr = rng.uniform(0, 1, (2, 500))
    f = lambda th: flux(th, scale)  # noqa: E731
    exact = sed.godunov_flux_unimodal(tl, tr, f)
    n = 4001
    sampled = sed.godunov_flux_sampled(tl, tr, f, n_samples=n)
    # Sampling misses an interior extremum by at most max|f''| (1/(n-1))^2 / 8, max|f''| <= 2 A.
    bound = 2 * scale / (n - 1) ** 2 / 8 + 1e-15
    assert np.all(np.abs(exact - sampled) <= bound)
    # The sampled min is never below, the sampled max never above, the exact extremum.
    up = tl <= tr
    assert np.all(sampled[up] >= exact[up] - 1e-15) and np.all(sampled[~up] <= exact[~up] + 1e-15)
    np.testing.assert_array_equal(sed.godunov_flux_unimodal(tl, tl, f), f(tl))  # consistency F(u, u) = f(u)


@pytest.mark.parametrize("name", list(CASES))
def test_godunov_conserves_mass_and_bounds(name):
    problem, th, t_end = CASES[name]
    _, r = godunov(problem, th, t_end, 500)
    assert r.t == t_end
    # Zero-flux walls and a conservative update: mass changes only by round-off.
    assert r.theta.sum() / r.theta.size == pytest.approx(th * (X_REAR0 - X_FRONT0), rel=1e-12)
    # Monotone scheme, no wall contact yet: 0 <= theta <= theta_hat up to round-off.
    assert r.theta.min() >= -1e-15 and r.theta.max() <= th * (1 + 1e-12)


def test_godunov_with_sampled_flux_agrees_with_the_exact_flux():
    # theta_hat = 0.6 straddles the flux minimum at 1/2, so sampling is inexact there.
    th, t_end, n_samples = 0.6, 0.3, 2001
    _, flux, speed = constant_dv_problem(th)
    theta0 = sed.top_hat_cell_averages(200, th, X_FRONT0, X_REAR0)
    exact = sed.solve_godunov(theta0, t_end, flux, speed)
    sampled = sed.solve_godunov(
        theta0, t_end, flux, speed, numerical_flux=lambda tl, tr: sed.godunov_flux_sampled(tl, tr, flux, n_samples)
    )
    # Per face the sampled flux is within f'' (0.6/2000)^2/8 = 2.3e-8 (f'' = 2 DV); two
    # faces, dt/dx <= 0.9/DV, 67 steps: at most 2.7e-6 (measured 1.6e-9).
    diff = np.abs(sampled.theta - exact.theta).max()
    assert 0.0 < diff <= 2.7e-6


@pytest.mark.parametrize("name", list(CASES))
def test_godunov_layer_edges_match_the_analytic_solution(name):
    problem, th, t_end = CASES[name]
    n = 2000
    layer, r = godunov(problem, th, t_end, n)
    exact = layer.theta(r.x, t_end)
    dx = 1.0 / n
    # Half-height edges: shocks are smeared over ~2 cells symmetrically about the
    # true position, fans are resolved, so the measured edge lies within 3 cells.
    for a, b in zip(sed.layer_edges(r.theta, r.x, 0.5, th), sed.layer_edges(exact, r.x, 0.5, th)):
        assert abs(a - b) <= 3 * dx
    # 10 % and 90 % levels sit near fan corners, which a first-order scheme rounds
    # over O(sqrt(dx t)) (measured <= 4.9 cells at n = 2000): allow 6 cells.
    for thr in (0.1, 0.9):
        for a, b in zip(sed.layer_edges(r.theta, r.x, thr, th), sed.layer_edges(exact, r.x, thr, th)):
            assert abs(a - b) <= 6 * dx


@pytest.mark.parametrize("name", list(CASES))
def test_godunov_l1_error_decreases_with_resolution(name):
    problem, th, t_end = CASES[name]
    errors = []
    for n in (250, 500, 1000, 2000):
        layer, r = godunov(problem, th, t_end, n)
        errors.append(np.abs(r.theta - exact_cell_averages(layer, t_end, n)).mean())
    orders = np.log2(np.array(errors[:-1]) / errors[1:])
    # Whole-profile order of first-order Godunov from discontinuous data is below 1
    # (rounded fan corners, weak contact-like shocks); measured 0.70-0.88.
    assert np.all(orders > 0.55), orders
    assert np.mean(orders) > 0.7, orders


@pytest.mark.parametrize(
    "problem, th, t_end, window",
    [
        (constant_dv_problem, 0.2, 0.3, (0.48, 0.7)),  # (a): rear shock at 0.56, fan ends at 0.42
        (constant_k_problem, 0.2, 0.3, (0.33, 0.46)),  # (b): front shock at 0.408, fan starts at 0.512
    ],
)
def test_godunov_is_first_order_at_the_shock(problem, th, t_end, window):
    errors = []
    for n in (250, 500, 1000, 2000):
        layer, r = godunov(problem, th, t_end, n)
        inside = (r.x > window[0]) & (r.x < window[1])
        errors.append(np.abs(r.theta - exact_cell_averages(layer, t_end, n))[inside].sum() / n)
    orders = np.log2(np.array(errors[:-1]) / errors[1:])
    # A compressive shock is a travelling profile a fixed number of cells wide, so
    # its L1 error is C dx: order 1 (measured 0.997-1.003).
    np.testing.assert_allclose(orders, 1.0, atol=0.1)


@pytest.mark.parametrize(
    "problem, front_is_fan",
    [(constant_dv_problem, True), (constant_k_problem, False)],
    ids=["constant-dv", "constant-k"],
)
def test_godunov_shows_the_sign_structure(problem, front_is_fan):
    th, t_end = 0.2, 0.5

    def widths(theta, x):  # 10 %-90 % widths of the front and rear
        f1, r1 = sed.layer_edges(theta, x, 0.1, th)
        f9, r9 = sed.layer_edges(theta, x, 0.9, th)
        return np.array([f9 - f1, r1 - r9])

    (layer, coarse), (_, fine) = godunov(problem, th, t_end, 1000), godunov(problem, th, t_end, 2000)
    w_coarse, w_fine = widths(coarse.theta, coarse.x), widths(fine.theta, fine.x)
    w_exact = widths(layer.theta(fine.x, t_end), fine.x)
    fan, shock = (0, 1) if front_is_fan else (1, 0)
    # The fan's width is physical: resolution-independent and within 5 % of exact
    # (the scheme rounds its corners by ~5 cells = 1.5 % of its width).
    assert w_fine[fan] == pytest.approx(w_exact[fan], rel=0.05)
    # The shock's width is numerical: a few cells, halving as the grid is refined.
    assert w_fine[shock] <= 4 / 2000
    assert w_coarse[shock] / w_fine[shock] == pytest.approx(2.0, rel=0.15)


def test_paper_layer_half_height_edges():
    # With the paper's theta_hat = 0.001 the Godunov half-height edges agree with
    # both analytic solutions to within 1 cell (measured <= 0.35 cell).
    g, c, K, rho_d, th = (PAPER[k] for k in ("g", "c", "K", "rho_d", "theta_d"))
    rho_g = sed.hydrostatic_gas_density(0.7, g, c)
    dV = sed.terminal_relative_velocity(th, g, rho_d, rho_g, K)
    A_paper = sed.drag_velocity_scale(g, rho_d, rho_g, K)
    n = 2000
    for problem, t_end in ((constant_dv_problem(th, dV), 0.5), (constant_k_problem(th, A_paper), 0.19)):
        layer, flux, speed = problem
        assert t_end < layer.t_valid()
        r = sed.solve_godunov(sed.top_hat_cell_averages(n, th, X_FRONT0, X_REAR0), t_end, flux, speed)
        measured = sed.layer_edges(r.theta, r.x, 0.5, th)
        exact = sed.layer_edges(layer.theta(r.x, t_end), r.x, 0.5, th)
        np.testing.assert_allclose(measured, exact, atol=1.0 / n)


def test_godunov_2000_cells_to_half_a_time_unit_is_fast():
    _, flux, speed = constant_dv_problem(0.2)
    theta0 = sed.top_hat_cell_averages(2000, 0.2, X_FRONT0, X_REAR0)
    start = time.perf_counter()
    sed.solve_godunov(theta0, 0.5, flux, speed)
    # Measured ~0.03 s; the brief asks for well under a second.
    assert time.perf_counter() - start < 1.0
