"""Gas-dynamics terms: pressure (2.18)-(2.19), continuity (2.5)-(2.6), void fraction (2.10)-(2.11),
viscosity, gravity; each against a direct transcription of its formula, and the invariants."""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from dustysph import continuity, kernel, pressure, viscosity
from dustysph.integrators import STEPPERS
from dustysph.model import DragModel, Model, ViscosityModel
from dustysph.pairs import Box, cross_pairs, self_pairs
from dustysph.state import Phase, State


def random_state(seed, dim, ng=12, nd=9, spread=1.0):
    rng = np.random.default_rng(seed)

    def phase(n, rho):
        rhohat = rng.uniform(0.5, 2.0, n) * rho
        theta = rng.uniform(0.05, 0.95, n)
        return Phase(rng.uniform(0, spread, (n, dim)), rng.normal(size=(n, dim)), rng.uniform(0.5, 2.0, n),
                     rhohat, theta)

    return State(phase(ng, 1.0), phase(nd, 3.0))


def model(dim, h=0.4, **kw):
    return Model(dim=dim, h=h, rho_d=3.0, **kw)


def total_force(state, rates):
    return (state.gas.m[:, None] * rates.a_g).sum(0) + (state.dust.m[:, None] * rates.a_d).sum(0)


# ------------------------------------------------------------------ pressure


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), dim=st.integers(1, 3), visc=st.booleans())
def test_pressure_and_viscosity_conserve_linear_momentum_exactly(seed, dim, visc):
    # Every term of (2.18)-(2.19) is antisymmetric in its pair, so the total force
    # vanishes to round-off: 1e-12 of the sum of |m a| (a few ulp per pair).
    s = random_state(seed, dim)
    m = model(dim, pressure=True, c=1.7, viscosity=ViscosityModel(1.0, 2.0, 0.01) if visc else None)
    r = m.explicit_rates(s)
    scale = np.abs(s.gas.m[:, None] * r.a_g).sum() + np.abs(s.dust.m[:, None] * r.a_d).sum()
    assert scale > 0
    assert np.all(np.abs(total_force(s, r)) <= 1e-12 * scale)


def direct_pressure(state, h, dim, c, rho_d):
    """(2.18) and (2.19) written out as double loops, nothing shared with pressure.py but the kernel."""
    g, d = state.gas, state.dust
    P = c * c * g.rhohat / g.theta
    a_g = np.zeros_like(g.v)
    a_d = np.zeros_like(d.v)
    for a in range(g.n):
        for b in range(g.n):
            r = g.x[a] - g.x[b]
            q = np.linalg.norm(r)
            if a == b or q >= 2 * h:
                continue
            gradW = kernel.dWdr(q, h, dim) * r / q
            a_g[a] -= g.m[b] * (P[a] * g.theta[a] / g.rhohat[a] ** 2 + P[b] * g.theta[b] / g.rhohat[b] ** 2) * gradW
        for j in range(d.n):
            r = g.x[a] - d.x[j]
            q = np.linalg.norm(r)
            if q >= 2 * h or q == 0:
                continue
            gradW = kernel.dWdr(q, h, dim) * r / q  # grad_a W_aj
            a_g[a] -= d.m[j] * P[a] * d.theta[j] / (g.rhohat[a] * d.rhohat[j]) * gradW
            a_d[j] -= d.theta[j] * g.m[a] * P[a] / (d.rhohat[j] * g.rhohat[a]) * (-gradW)  # grad_j W_ja
    return a_g, a_d


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_pressure_terms_match_a_direct_transcription_of_2_18_and_2_19(dim):
    # Same sums in a different order: agreement to 1e-12 relative.
    s = random_state(7 + dim, dim)
    m = model(dim, pressure=True, c=1.3)
    r = m.explicit_rates(s)
    ag, ad = direct_pressure(s, m.h, dim, 1.3, 3.0)
    assert np.allclose(r.a_g, ag, rtol=1e-12, atol=1e-12 * np.abs(ag).max())
    assert np.allclose(r.a_d, ad, rtol=1e-12, atol=1e-12 * np.abs(ad).max())


def test_isothermal_pressure_is_c2_rho_g():
    assert pressure.isothermal_pressure(np.array([0.9]), np.array([0.9]), 2.0)[0] == pytest.approx(4.0, rel=1e-15)


def test_uniform_periodic_lattice_is_in_equilibrium():
    # A uniform lattice at rest: every pressure sum cancels by symmetry (1e-13 of one pair's term).
    n, L = 40, 1.0
    dp = L / n
    xg = ((np.arange(n) + 0.5) * dp)[:, None]
    xd = xg + 0.5 * dp
    gas = Phase(xg, np.zeros((n, 1)), np.full(n, 0.9 * dp), np.full(n, 0.9), np.full(n, 0.9))
    dust = Phase(xd % L, np.zeros((n, 1)), np.full(n, 10 * dp), np.full(n, 10.0), np.full(n, 0.1))
    m = Model(dim=1, h=1.3 * dp, rho_d=100.0, box=Box(np.array([0.0]), np.array([L]), True), pressure=True,
              continuity=True)
    r = m.explicit_rates(State(gas, dust))
    one_pair = 2 * 1.0 / 0.9 * np.abs(kernel.F(np.array([dp]), m.h, 1)).max() * dp * 0.9 * dp
    for arr in (r.a_g, r.a_d, r.R_g, r.R_d, r.T_g):
        assert np.abs(arr).max() < 1e-13 * one_pair / dp


# ------------------------------------------------------------------ continuity and void fraction


@pytest.mark.parametrize("dim", [1, 2])
def test_continuity_rates_match_direct_sums_2_5_and_2_6(dim):
    s = random_state(3, dim)
    m = model(dim, continuity=True)
    r = m.explicit_rates(s)
    for p, R in ((s.gas, r.R_g), (s.dust, r.R_d)):
        direct = np.zeros(p.n)
        for a in range(p.n):
            for b in range(p.n):
                rr = p.x[a] - p.x[b]
                q = np.linalg.norm(rr)
                if a != b and q < 2 * m.h:
                    direct[a] += p.m[b] * np.dot(p.v[a] - p.v[b], kernel.dWdr(q, m.h, dim) * rr / q)
        assert np.allclose(R, direct, rtol=1e-12, atol=1e-12 * np.abs(direct).max())


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_void_fraction_rate_2_11_is_the_time_derivative_of_the_summation_2_10(dim):
    # d/dt of (2.10) along the particle paths is (2.11) exactly; a central difference with
    # eps = 1e-6 leaves O(eps^2 |v|^2 W''') ~ 1e-10 of the rate.
    s = random_state(11, dim, spread=0.8)
    m = model(dim, continuity=True)
    T = m.explicit_rates(s).T_g
    eps = 1e-6

    def theta(sign):
        xg = s.gas.x + sign * eps * s.gas.v
        xd = s.dust.x + sign * eps * s.dust.v
        gd = cross_pairs(xg, xd, m.radius)
        return continuity.void_fraction_summation(gd, s.dust.m, m.rho_d, m.h, dim, s.gas.n)

    fd = (theta(+1) - theta(-1)) / (2 * eps)
    assert np.allclose(T, fd, rtol=1e-6, atol=1e-7 * np.abs(T).max())


def test_void_fraction_summation_of_a_uniform_lattice_is_theta_g():
    # (2.10) on a lattice with h = dx: the M4 sum is exact (B-spline partition of unity), so
    # theta = 1 - theta_d to round-off.
    n, L, dp = 50, 1.0, 0.02
    xg = ((np.arange(n) + 0.5) * dp)[:, None]
    xd = (np.arange(n) * dp)[:, None]
    box = Box(np.array([0.0]), np.array([L]), True)
    gd = cross_pairs(xg, xd, 2 * dp, box)
    theta = continuity.void_fraction_summation(gd, np.full(n, 10.0 * dp), 100.0, dp, 1, n)
    assert np.allclose(theta, 0.9, rtol=0, atol=1e-14)


# ------------------------------------------------------------------ viscosity


def test_monaghan_viscosity_single_pair_value_and_switch():
    # One approaching pair: Pi = (-alpha c mu + beta mu^2)/rhohat_bar with mu = h v.r/(r^2 + eta^2 h^2).
    x = np.array([[0.0], [0.3]])
    v = np.array([[1.0], [-0.5]])
    gg = self_pairs(x, 1.0)
    h, c, alpha, beta, eta2 = 0.5, 2.0, 1.0, 2.0, 0.01
    rho = np.array([1.0, 3.0])
    mu = h * (1.5 * -0.3) / (0.09 + eta2 * h * h)
    expect = (-alpha * c * mu + beta * mu * mu) / 2.0
    assert viscosity.monaghan_pi(gg, v, rho, c, h, alpha, beta, eta2)[0] == pytest.approx(expect, rel=1e-14)
    assert viscosity.monaghan_pi(gg, -v, rho, c, h, alpha, beta, eta2)[0] == 0.0  # receding
    assert viscosity.monaghan_pi(gg, v, rho, c, h, 0.0, 0.0, eta2)[0] == 0.0


def test_viscosity_only_dissipates():
    # sum_a m_a v_a . a_a of the viscous part alone is <= 0 (Pi >= 0 on approaching pairs).
    s = random_state(5, 2)
    with_v = model(2, pressure=True, c=1.0, viscosity=ViscosityModel(1.0, 2.0, 0.01)).explicit_rates(s)
    without = model(2, pressure=True, c=1.0).explicit_rates(s)
    power = (s.gas.m[:, None] * s.gas.v * (with_v.a_g - without.a_g)).sum()
    assert power < 0


# ------------------------------------------------------------------ switched off means not computed


def test_a_drag_only_model_evaluates_no_pressure_and_no_continuity(monkeypatch):
    def boom(*a, **k):
        raise AssertionError("computed a term that is switched off")

    for mod, name in ((pressure, "gas_gas_acceleration"), (pressure, "gas_dust_acceleration"),
                      (pressure, "isothermal_pressure"), (continuity, "continuity_rate"),
                      (continuity, "void_fraction_rate"), (viscosity, "monaghan_pi")):
        monkeypatch.setattr(mod, name, boom)
    s = random_state(1, 1)
    m = model(1, drag=DragModel(K=1.0))
    r = m.explicit_rates(s)
    assert not r.a_g.any() and r.R_g is None and r.T_g is None
    for stepper in STEPPERS.values():
        stepper(m, s, 0.01)


def test_pressure_without_continuity_evaluates_no_density_rates(monkeypatch):
    monkeypatch.setattr(continuity, "continuity_rate", lambda *a, **k: (_ for _ in ()).throw(AssertionError))
    s = random_state(2, 1)
    r = model(1, pressure=True).explicit_rates(s)
    assert r.R_g is None and r.R_d is None


# ------------------------------------------------------------------ gravity


def test_gravity_alone_is_integrated_exactly_by_the_predictor_corrector():
    # With only a constant g the step is v1 = v0 + g dt, x1 = x0 + dt (v0 + v1)/2: exact for
    # uniform acceleration, so after 7 steps v = v0 + g t and x = x0 + v0 t + g t^2 / 2 to round-off.
    s = random_state(4, 2)
    g = np.array([0.3, -9.8])
    m = model(2, gravity=g)
    dt, n = 0.013, 7
    out = s
    for _ in range(n):
        out = STEPPERS["predictor_corrector"](m, out, dt)
    t = n * dt
    for p0, p1 in ((s.gas, out.gas), (s.dust, out.dust)):
        assert np.allclose(p1.v, p0.v + g * t, rtol=0, atol=1e-13)
        assert np.allclose(p1.x, p0.x + p0.v * t + 0.5 * g * t * t, rtol=0, atol=1e-13)


def test_pair_cache_returns_the_pairs_of_the_given_positions_only():
    # The model keeps the last pair lists keyed by position values; a moved particle, or a model
    # copied with another h, must never get a stale list (compared with a fresh search).
    from dataclasses import replace

    s = random_state(9, 1)
    m = model(1, pressure=True)
    first = m.gas_dust_pairs(s.gas.x, s.dust.x)
    assert m.gas_dust_pairs(s.gas.x.copy(), s.dust.x.copy()) is first  # equal values: cached
    moved = s.gas.x.copy()
    moved[0] += 1e-3
    fresh = cross_pairs(moved, s.dust.x, m.radius)
    got = m.gas_dust_pairs(moved, s.dust.x)
    assert np.array_equal(got.i, fresh.i) and np.array_equal(got.j, fresh.j) and np.array_equal(got.r, fresh.r)
    small = replace(m, h=0.05)
    assert len(small.gas_dust_pairs(s.gas.x, s.dust.x)) == len(cross_pairs(s.gas.x, s.dust.x, small.radius))
