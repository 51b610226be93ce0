"""Drag: each update against its defining equations, the stiff limit, momentum (drag.py)."""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from dustysph import drag, kernel
from dustysph.pairs import cross_pairs
from dustysph.state import Phase
from dustysph.theory import drag as theory


def pair_system(dim=1, seed=0, K=3.0):
    rng = np.random.default_rng(seed)
    xg = rng.uniform(0, 1, (1, dim))
    xd = xg + rng.uniform(-0.3, 0.3, (1, dim))
    p = cross_pairs(xg, xd, 10.0)
    m_g, m_d = rng.uniform(0.5, 2, 1), rng.uniform(0.5, 2, 1)
    s = drag.s_coefficients(p, K, np.array([0.9]), np.array([0.4]), 0.5, dim, 0.001)
    return p, s, m_g, m_d, rng.normal(size=(1, dim)), rng.normal(size=(1, dim))


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("fast", [False, True])
def test_backward_euler_pair_satisfies_3_5_and_3_6(dim, fast):
    p, s, mg, md, vg, vd = pair_system(dim, seed=dim)
    dt = 0.37
    g1, d1 = drag.implicit_drag("backward_euler", p, s, mg, md, vg, vd, dt, 1, fast=fast)
    r = p.dx[0]
    x1 = np.dot(g1[0] - d1[0], r)
    assert np.allclose(g1[0], vg[0] - dt * r * md[0] * s[0] * x1, rtol=0, atol=1e-14)  # (3.5)
    assert np.allclose(d1[0], vd[0] + dt * r * mg[0] * s[0] * x1, rtol=0, atol=1e-14)  # (3.6)


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("fast", [False, True])
def test_two_stage_pair_satisfies_4_7_to_4_10(dim, fast):
    p, s, mg, md, vg, vd = pair_system(dim, seed=10 + dim)
    dt = 0.41
    D = dt / 2
    r, S = p.dx[0], s[0]
    rr = np.outer(r, r)
    I = np.eye(dim)
    # (4.7)-(4.8) as one linear system for (vt_a, vt_j): vt_a + 0.6 D m_j S rr (vt_a - vt_j) = v_a - 0.4 D m_j S rr v0_aj
    v0aj = vg[0] - vd[0]
    A = np.block([[I + 0.6 * D * md[0] * S * rr, -0.6 * D * md[0] * S * rr],
                  [-0.6 * D * mg[0] * S * rr, I + 0.6 * D * mg[0] * S * rr]])
    b = np.concatenate([vg[0] - 0.4 * D * md[0] * S * rr @ v0aj, vd[0] + 0.4 * D * mg[0] * S * rr @ v0aj])
    vt = np.linalg.solve(A, b)
    # (4.9)-(4.10): v1_a + 0.6 D m_j S rr (v1_a - v1_j) = 1.4 vt_a - 0.4 v0_a
    A2 = np.block([[I + 0.6 * D * md[0] * S * rr, -0.6 * D * md[0] * S * rr],
                   [-0.6 * D * mg[0] * S * rr, I + 0.6 * D * mg[0] * S * rr]])
    b2 = np.concatenate([1.4 * vt[:dim] - 0.4 * vg[0], 1.4 * vt[dim:] - 0.4 * vd[0]])
    v1 = np.linalg.solve(A2, b2)
    g1, d1 = drag.implicit_drag("two_stage", p, s, mg, md, vg, vd, dt, 1, fast=fast)
    assert np.allclose(np.concatenate([g1[0], d1[0]]), v1, rtol=0, atol=1e-13)


@pytest.mark.parametrize("scheme,amp", [("backward_euler", theory.amplification_backward_euler),
                                        ("two_stage", theory.amplification_two_stage)])
@pytest.mark.parametrize("b", [0.01, 0.3, 1.0, 2.5, 4.0, 30.0])
def test_single_pair_reproduces_4_4_and_4_6(scheme, amp, b):
    p, s, mg, md, vg, vd = pair_system(1, seed=2)
    lam = (mg[0] + md[0]) * s[0] * p.r[0] ** 2  # relative-velocity decay rate of the pair
    g1, d1 = drag.implicit_drag(scheme, p, s, mg, md, vg, vd, b / lam, 1)
    ratio = (g1[0, 0] - d1[0, 0]) / (vg[0, 0] - vd[0, 0])
    assert ratio == pytest.approx(float(amp(b)), rel=1e-12)


@pytest.mark.parametrize("scheme", ["backward_euler", "two_stage", "exact_be", "exact"])
def test_infinite_drag_gives_centre_of_mass_velocity_3_10(scheme):
    # K = 1e9 makes b ~ 1e9: the pair is left with a relative velocity ~ 1/b of the initial one;
    # the coupled solve of exact_be loses ~ eps * cond = 1e-16 * 1e9 to round-off.
    p, s, mg, md, vg, vd = pair_system(1, seed=5, K=1e9)
    g1, d1 = drag.implicit_drag(scheme, p, s, mg, md, vg, vd, 1.0, 2)
    vcm = theory.centre_of_mass_velocity(mg[0], vg[0, 0], md[0], vd[0, 0])
    assert g1[0, 0] == pytest.approx(vcm, rel=1e-6) and d1[0, 0] == pytest.approx(vcm, rel=1e-6)


def test_two_stage_amplification_properties():
    b = np.linspace(0, 50, 2001)
    a = theory.amplification_two_stage(b)
    assert np.all(np.abs(a) <= 1.0 + 1e-15)
    assert np.all(a[b > 2.5] < 0) and np.all(a[b < 2.5] > 0)
    # series (4.4): 1 - b + 0.51 b^2; BE (4.6): 1 - b + b^2; exact 1 - b + 0.5 b^2
    small = 1e-3
    # the next term is O(b^3) = 1e-9 with an order-one coefficient
    assert (theory.amplification_two_stage(small) - (1 - small + 0.51 * small**2)) == pytest.approx(0, abs=1e-9)
    assert abs(theory.amplification_two_stage(small) - (1 - small + 0.50 * small**2)) > 5e-9  # 0.01 b^2 is real
    err_ratio = ((theory.amplification_backward_euler(small) - np.exp(-small))
                 / (theory.amplification_two_stage(small) - np.exp(-small)))
    assert err_ratio == pytest.approx(50, rel=0.01)  # "a factor 50 smaller", to O(b)


def random_system(dim, seed, n_g=12, n_d=9, K=5.0):
    rng = np.random.default_rng(seed)
    xg = rng.uniform(0, 1, (n_g, dim))
    xd = rng.uniform(0, 1, (n_d, dim))
    p = cross_pairs(xg, xd, 0.6)
    m_g, m_d = rng.uniform(0.1, 2, n_g), rng.uniform(0.1, 2, n_d)
    s = drag.s_coefficients(p, K, rng.uniform(0.2, 2, n_g), rng.uniform(0.2, 2, n_d), 0.3, dim, 0.001)
    return p, s, m_g, m_d, rng.normal(size=(n_g, dim)), rng.normal(size=(n_d, dim))


def momentum(m_g, m_d, vg, vd):
    return (m_g[:, None] * vg).sum(0) + (m_d[:, None] * vd).sum(0)


@settings(max_examples=40, deadline=None)
@given(dim=st.integers(1, 3), seed=st.integers(0, 2**31), dt=st.floats(1e-4, 1.0),
       sweeps=st.integers(1, 4), scheme=st.sampled_from(drag.SCHEMES))
def test_momentum_conserved_to_round_off(dim, seed, dt, sweeps, scheme):
    p, s, mg, md, vg, vd = random_system(dim, seed)
    g1, d1 = drag.implicit_drag(scheme, p, s, mg, md, vg, vd, dt, sweeps)
    if not (np.all(np.isfinite(g1)) and np.all(np.isfinite(d1))):
        assert scheme == "explicit"  # forward Euler past its limit may overflow; it still conserves below that
        return
    scale = (mg[:, None] * np.abs(g1)).sum() + (md[:, None] * np.abs(d1)).sum() + 1.0
    # each pair update is exactly momentum-conserving; round-off grows with pairs x sweeps
    assert np.allclose(momentum(mg, md, g1, d1), momentum(mg, md, vg, vd), rtol=0, atol=1e-13 * scale)


@pytest.mark.parametrize("scheme", ["backward_euler", "two_stage"])
def test_compiled_sweep_matches_the_python_oracle(scheme):
    p, s, mg, md, vg, vd = random_system(2, 7)
    fast = drag.implicit_drag(scheme, p, s, mg, md, vg, vd, 0.2, 3, fast=True)
    slow = drag.implicit_drag(scheme, p, s, mg, md, vg, vd, 0.2, 3, fast=False)
    for a, b in zip(fast, slow):
        assert np.allclose(a, b, rtol=0, atol=1e-13)


def test_exact_be_solves_its_system_and_explicit_is_minus_A_v():
    p, s, mg, md, vg, vd = random_system(2, 11)
    A = drag.drag_matrix(p, s, mg, md)
    v0 = np.concatenate([vg, vd]).ravel()
    g1, d1 = drag.implicit_drag("exact_be", p, s, mg, md, vg, vd, 0.3, 1)
    v1 = np.concatenate([g1, d1]).ravel()
    assert np.allclose(v1 + 0.3 * (A @ v1), v0, atol=1e-12)  # (3.3)/(3.4) as one system
    ag, ad = drag.drag_acceleration(p, s, mg, md, vg, vd)
    assert np.allclose(np.concatenate([ag, ad]).ravel(), -(A @ v0), atol=1e-12)


def test_many_sweeps_converge_to_the_exact_solution():
    # n sweeps of dt/n: pairwise splitting -> exact as n grows (first order in dt/n)
    p, s, mg, md, vg, vd = random_system(1, 3)
    ref = np.concatenate(drag.implicit_drag("exact", p, s, mg, md, vg, vd, 0.5, 1)).ravel()
    errs = []
    for n in (8, 16, 32):
        v = np.concatenate(drag.implicit_drag("two_stage", p, s, mg, md, vg, vd, 0.5, n)).ravel()
        errs.append(np.abs(v - ref).max())
    order = np.log2(errs[0] / errs[1]), np.log2(errs[1] / errs[2])
    assert min(order) > 0.8  # at least first order


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("kernel_name", ["paper", "double_hump"])
@pytest.mark.parametrize("fast", [False, True])
def test_coefficients_follow_the_drag_law_2_14(dim, kernel_name, fast):
    # drag.coefficients against (3.3) written out pair by pair: with law 'quadratic' K_aj is
    # rho_g theta_d cd / grain_radius at |v_a - v_j| = 1 (2.14), rho_g = rhohat_a / theta_a of the gas
    # particle and theta_d = theta_j of the dust particle, different for every pair here, and drag.K (7)
    # plays no part.  Tolerance: a dozen floating-point operations per pair (the compiled path
    # multiplies in another order), a few 1e-16 relative; 1e-13 is far below the factors of order 1
    # that a law ignored, a kernel ignored, or rho_g taken as rhohat would leave.
    rng = np.random.default_rng(40 + dim)
    n_g, n_d, h, eta2 = 10, 8, 0.3, 0.001
    xg, xd = rng.uniform(0, 1, (n_g, dim)), rng.uniform(0, 1, (n_d, dim))
    gas = Phase(xg, np.zeros((n_g, dim)), np.ones(n_g), rng.uniform(0.5, 2, n_g), rng.uniform(0.3, 0.9, n_g))
    dust = Phase(xd, np.zeros((n_d, dim)), np.ones(n_d), rng.uniform(0.01, 0.5, n_d), rng.uniform(0.01, 0.2, n_d))
    pairs = cross_pairs(xg, xd, 2 * h)
    assert len(pairs) > 5
    params = drag.DragModel(K=7.0, law="quadratic", cd=0.8, grain_radius=0.05, eta2=eta2, kernel=kernel_name,
                            fast=fast)
    s = drag.coefficients(params, pairs, gas, dust, h, dim)
    expected = []
    for a, j in zip(pairs.i, pairs.j):
        r = float(np.linalg.norm(xg[a] - xd[j]))
        K_aj = gas.rhohat[a] / gas.theta[a] * dust.theta[j] * 0.8 / 0.05
        if kernel_name == "paper":
            shape = kernel.W(np.array([r]), h, dim)[0] / (r * r + eta2 * h * h)
        else:
            shape = kernel.double_hump(np.array([r]), h, dim)[0] / (r * r)
        expected.append(dim * K_aj * shape / (gas.rhohat[a] * dust.rhohat[j]))
    np.testing.assert_allclose(s, expected, rtol=1e-13, atol=0)
    constant = drag.coefficients(drag.DragModel(K=7.0, eta2=eta2, kernel=kernel_name, fast=fast), pairs, gas, dust,
                                 h, dim)
    np.testing.assert_array_equal(constant, drag.s_coefficients(pairs, 7.0, gas.rhohat, dust.rhohat, h, dim, eta2,
                                                                fast=fast, kernel_name=kernel_name))
