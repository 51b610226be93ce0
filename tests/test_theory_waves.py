"""Linear theory of dusty-gas sound waves, Monaghan (1997) section 7, eqs. (7.1)-(7.2).

Layers: the two closed-form limits; the hand-derived operator against an
independent numerical linearisation of the nonlinear continuum equations;
the cubic against the operator's eigenvalues and determinant; asymptotics of
the roots in both drag limits (with measured order); the exact solution
against its ODE and the k = 0 drag decay; the paper's stated parameters.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dustysph.theory import waves
from dustysph.theory.waves import WaveCandidate, WaveMedium

K_WAVE = 2.0 * np.pi  # one wavelength per unit length


def paper_medium(K=500.0):
    """The wave medium as stated in the paper's text: theta_g = 0.9, rho_g = 1, rho_d = 100, c0 = 1."""
    return WaveMedium(c0=1.0, theta_g=0.9, rho_g=1.0, rho_d=100.0, K=K)


def near_unit_ratio_medium(K=500.0):
    """theta_g = 0.99, rho_d = 100: dust-to-gas mass ratio ~1, r = c_inf^2/c_f^2 ~ 0.51."""
    return WaveMedium(c0=1.0, theta_g=0.99, rho_g=1.0, rho_d=100.0, K=K)


def K_for_eps(medium, k, eps):
    """Drag coefficient giving eps = k c_f t_s (t_s = R_g R_d / (K (R_g + R_d)))."""
    Rg, Rd = medium.rhohat_g, medium.rhohat_d
    t_s = eps / (k * medium.c_no_drag)
    return Rg * Rd / ((Rg + Rd) * t_s)


def with_K(medium, K):
    return WaveMedium(medium.c0, medium.theta_g, medium.rho_g, medium.rho_d, K)


# ---------------------------------------------------------------- limits

def test_closed_forms_match_formulas_written_here():
    # Independent transcription of (7.1), (7.2); same arithmetic up to
    # reordering, so agreement to a few ulp (1e-14).
    tg, rg, rd, c0 = 0.7, 1.3, 40.0, 2.0
    td = 1.0 - tg
    assert waves.sound_speed_no_drag(c0, tg, rg, rd) == pytest.approx(
        np.sqrt(c0**2 * (1 + td * rg / (tg * rd))), rel=1e-14)
    assert waves.sound_speed_infinite_drag(c0, tg, rg, rd) == pytest.approx(
        np.sqrt(c0**2 / (tg * (tg + td * rd / rg))), rel=1e-14)


def test_infinite_drag_speed_is_mixture_sound_speed():
    # Derivation check of (7.2): one fluid of density theta_g rho_g + theta_d rho_d
    # with d rho_g / dt = -(rho_g/theta_g) dv/dx gives c^2 = c0^2 rho_g / (theta_g rho_mix).
    # Rounding only: 1e-14.
    m = paper_medium()
    rho_mix = m.rhohat_g + m.rhohat_d
    assert m.c_infinite_drag == pytest.approx(np.sqrt(m.c0**2 * m.rho_g / (m.theta_g * rho_mix)), rel=1e-14)


def test_wave_mode_at_zero_drag_is_eq_7_1():
    # At K = 0 the cubic is omega (omega^2 - c_f^2 k^2) exactly, solved in the
    # scaled variable with O(1) coefficients: 1e-13 leaves only rounding.
    for m in (paper_medium(0.0), near_unit_ratio_medium(0.0)):
        mode = waves.wave_mode(m, K_WAVE)
        assert mode.propagating
        assert mode.phase_speed == pytest.approx(m.c_no_drag, rel=1e-13)
        assert mode.damping_rate == 0.0
        assert mode.damped_rate == pytest.approx(0.0, abs=1e-13 * K_WAVE * m.c_no_drag)


@pytest.mark.parametrize("medium", [paper_medium(), near_unit_ratio_medium()])
def test_wave_mode_at_large_drag_is_eq_7_2(medium):
    # At eps = k c_f t_s = 1e-7 the phase speed differs from (7.2) by O(eps^2) = 1e-14
    # (module docstring: the O(eps) correction to the root is real), so a
    # 1e-10 tolerance is far inside the brief's 1e-6 and still cannot hide an O(eps) error.
    m = with_K(medium, K_for_eps(medium, K_WAVE, 1e-7))
    assert K_WAVE * m.c0 * m.stopping_time == pytest.approx(1e-7 / m.c_no_drag, rel=1e-12)
    mode = waves.wave_mode(m, K_WAVE)
    assert mode.phase_speed == pytest.approx(m.c_infinite_drag, rel=1e-10)


def test_large_drag_is_robust_up_to_infinity():
    # K = 1e6 ... 1e15 and inf: finite roots, (7.2) to 1e-10 (O(eps^2) corrections,
    # eps <= 3e-6 here), the wave damping vanishing like t_s and the damped root -> 1/t_s.
    m = near_unit_ratio_medium(np.array([1e6, 1e9, 1e12, 1e15, np.inf]))
    mode = waves.wave_mode(m, K_WAVE)
    assert np.all(mode.propagating)
    np.testing.assert_allclose(mode.phase_speed, m.c_infinite_drag, rtol=1e-10)
    assert np.all(np.isfinite(mode.damping_rate))
    # K = inf: the wave root is +-i sqrt(r) up to rounding (1e-15 of k c_inf)
    assert mode.damping_rate[-1] <= 1e-15 * K_WAVE * m.c_infinite_drag
    assert np.isinf(mode.damped_rate[-1])
    np.testing.assert_allclose(mode.damped_rate[:-1] * m.stopping_time[:-1], 1.0, rtol=1e-8)


def test_transition_is_monotone_for_mass_ratio_one():
    # r = 0.51 > 1/5: the speed falls monotonically from (7.1) to (7.2) (leading
    # correction c_inf (1 + eps^2 (r-1)(1-5r)/(8r)) is positive). Monotone to rounding (1e-14).
    K = np.concatenate([[0.0], np.logspace(-6, 12, 400)])
    m = near_unit_ratio_medium(K)
    c = waves.wave_mode(m, K_WAVE).phase_speed
    assert np.all(np.diff(c) <= 1e-14)
    assert c[0] == pytest.approx(m.c_no_drag, rel=1e-13)
    assert c[-1] == pytest.approx(m.c_infinite_drag, rel=1e-10)
    assert np.all((c <= m.c_no_drag * (1 + 1e-14)) & (c >= m.c_infinite_drag * (1 - 1e-14)))


def test_transition_is_not_monotone_for_the_stated_paper_medium():
    # r = 0.1018 < 1/9: an overdamped band exists (module Notes). There the
    # speed is exactly 0, so "between (7.1) and (7.2)" fails for the stated medium.
    m = paper_medium()
    assert m.speed_ratio_sq == pytest.approx(1.0 / ((0.9 + 0.1 * 100) * (0.9 + 0.1 / 100)), rel=1e-14)
    assert m.speed_ratio_sq < 1.0 / 9.0
    band = waves.overdamped_band(m)
    assert band is not None
    lo, hi = band
    centre = 0.5 * (lo + hi)
    inside = waves.wave_mode(with_K(m, K_for_eps(m, K_WAVE, centre)), K_WAVE)
    assert not inside.propagating and inside.phase_speed == 0.0
    # Independent check with numpy.roots on the real lambda-form
    # eps z^3 + z^2 + eps z + r: all roots real inside (|Im| tiny relative to 1),
    # a complex pair 1 % outside each edge (the band is 1 % wide).
    r = m.speed_ratio_sq
    for eps, real_expected in ((centre, True), (lo * 0.99, False), (hi * 1.01, False)):
        z = np.roots([eps, 1.0, eps, r])
        assert (np.max(np.abs(z.imag)) < 1e-6) == real_expected
        mode = waves.wave_mode(with_K(m, K_for_eps(m, K_WAVE, eps)), K_WAVE)
        assert mode.propagating == (not real_expected)


def test_band_exists_iff_speed_ratio_below_one_ninth():
    # theta_g = 0.9: r(rho_d/rho_g) crosses 1/9 between R = 90 and R = 100.
    assert waves.overdamped_band(WaveMedium(1.0, 0.9, 1.0, 90.0)) is None
    assert WaveMedium(1.0, 0.9, 1.0, 90.0).speed_ratio_sq > 1.0 / 9.0
    assert waves.overdamped_band(near_unit_ratio_medium()) is None


# ---------------------------------------------------------------- operator

def _nonlinear_rates(m, rhohat_g, rhohat_d, v_g, v_d, k_grid):
    """Eulerian rates of (2.1)-(2.4), (2.12)-(2.13), periodic, spectral d/dx (written independently)."""
    def ddx(f):
        return np.fft.ifft(1j * k_grid * np.fft.fft(f)).real

    theta_d = rhohat_d / m.rho_d
    rho_g = rhohat_g / (1.0 - theta_d)
    P = m.c0**2 * rho_g
    dP = ddx(P)
    return (
        -ddx(rhohat_g * v_g),
        -ddx(rhohat_d * v_d),
        -v_g * ddx(v_g) - dP / rho_g - m.K / rhohat_g * (v_g - v_d),
        -v_d * ddx(v_d) - dP / m.rho_d - m.K / rhohat_d * (v_d - v_g),
    )


@pytest.mark.parametrize("K", [0.0, 3.0, 500.0])
def test_operator_is_the_linearisation_of_the_continuum_equations(K):
    # Central difference in the amplitude delta cancels the quadratic terms
    # (advection, pressure/density products); error O(delta^2) ~ 1e-12 plus
    # rounding 1e-16/delta ~ 1e-10 relative to the O(1) rates: 1e-8.
    m = WaveMedium(c0=1.3, theta_g=0.8, rho_g=1.1, rho_d=7.0, K=K)
    k = K_WAVE
    n = 32
    x = np.arange(n) / n  # one wavelength
    k_grid = 2.0 * np.pi * np.fft.fftfreq(n, d=1.0 / n)
    y = np.array([0.3 - 0.2j, -0.1 + 0.4j, 0.5 + 0.1j, -0.2 - 0.3j])
    M = waves.linear_operator(m, k)
    expected = ((M @ y)[:, None] * np.exp(1j * k * x)).real
    base = np.array([m.rhohat_g, m.rhohat_d, 0.0, 0.0])[:, None]
    pert = (y[:, None] * np.exp(1j * k * x)).real
    delta = 1e-6
    plus = np.array(_nonlinear_rates(m, *(base + delta * pert), k_grid))
    minus = np.array(_nonlinear_rates(m, *(base - delta * pert), k_grid))
    got = (plus - minus) / (2 * delta)
    np.testing.assert_allclose(got, expected, atol=1e-8 * np.max(np.abs(expected)))


def test_static_void_fraction_mode_is_the_null_vector():
    # d rho_g = 0, v = 0: exactly stationary; M entries O(10), so rounding 1e-13.
    m = paper_medium()
    y = np.array([-m.rho_g / m.rho_d, 1.0, 0.0, 0.0])
    np.testing.assert_allclose(waves.linear_operator(m, K_WAVE) @ y, 0.0, atol=1e-13)


# ---------------------------------------------------------------- cubic

@pytest.mark.parametrize("K", [0.0, 0.1, 10.0, 500.0, 1e4])
def test_cubic_times_omega_is_the_characteristic_polynomial(K):
    # det(omega I - i M) is monic of degree 4 and equals omega * cubic / a3 at
    # every omega; 4x4 LU determinants of O(|omega|^4) terms: rounding 1e-12 relative.
    m = paper_medium(K)
    M = waves.linear_operator(m, K_WAVE)
    a = waves.dispersion_cubic(m, K_WAVE)
    rng = np.random.default_rng(1)
    for omega in rng.normal(size=5) * 10 + 1j * rng.normal(size=5) * 10:
        det = np.linalg.det(omega * np.eye(4) - 1j * M)
        poly = omega * np.polyval(a, omega) / a[0]
        assert abs(det - poly) <= 1e-12 * max(abs(det), abs(omega) ** 4)


@pytest.mark.parametrize("K", [0.1, 1.0, 10.0, 500.0, 1e4])
def test_roots_and_zero_are_i_times_eigenvalues(K):
    # eig is backward stable: error ~ eps * ||M|| (||M|| ~ K/rhohat_d <= 1e3 here),
    # so compare to 1e-10 relative to max(|omega|, k c_f) per root. K = 0 is left
    # out: there M is defective (double omega = 0) and eig is accurate only to sqrt(eps).
    m = paper_medium(K)
    omega = np.append(waves.dispersion_roots(m, K_WAVE), 0.0)
    eig = list(1j * np.linalg.eigvals(waves.linear_operator(m, K_WAVE)))
    for w in omega:
        j = int(np.argmin([abs(w - e) for e in eig]))
        assert abs(w - eig[j]) <= 1e-10 * max(abs(w), K_WAVE * m.c_no_drag)
        eig.pop(j)


def test_roots_satisfy_vieta_in_lambda_form():
    # lambda = -i omega solves t_s l^3 + l^2 + t_s c_f^2 k^2 l + c_inf^2 k^2 = 0:
    # sum of roots -1/t_s, product -c_inf^2 k^2 / t_s. Scaled roots are
    # accurate to rounding, 1e-10 relative allows for the 1e4 spread of magnitudes.
    K = np.array([1e-3, 0.1, 1.0, 10.0, 500.0, 1e6])
    m = paper_medium(K)
    lam = -1j * waves.dispersion_roots(m, K_WAVE)
    np.testing.assert_allclose(lam.sum(axis=-1), -1.0 / m.stopping_time, rtol=1e-10)
    np.testing.assert_allclose(lam.prod(axis=-1), -m.c_infinite_drag**2 * K_WAVE**2 / m.stopping_time, rtol=1e-10)


def test_small_drag_asymptotics():
    # mu = 1/(k c_f t_s) = 1e-6: gamma = (1 - r)/(2 t_s), damped root r/t_s, both with
    # relative corrections O(mu^2) = 1e-12 (checked to 1e-9), c = c_f (1 + O(mu^2)).
    m0 = paper_medium()
    m = with_K(m0, K_for_eps(m0, K_WAVE, 1e6))
    mode = waves.wave_mode(m, K_WAVE)
    r, t_s = m.speed_ratio_sq, m.stopping_time
    assert mode.damping_rate == pytest.approx((1 - r) / (2 * t_s), rel=1e-9)
    assert mode.damped_rate == pytest.approx(r / t_s, rel=1e-9)
    assert mode.phase_speed == pytest.approx(m.c_no_drag, rel=1e-10)


@pytest.mark.parametrize("medium", [paper_medium(), near_unit_ratio_medium()])
def test_large_drag_asymptotics(medium):
    # eps = k c_f t_s small. Perturbing eps z^3 + z^2 + eps z + r = 0 about
    # z0 = -i sqrt(r): z1 = (r-1)/2, z2 = -i (r-1)(1-5r)/(8 sqrt r), z3 = (r-1)(1-2r)/2, so
    #   gamma = t_s k^2 (c_f^2 - c_inf^2)/2 (1 + (1-2r) eps^2 + O(eps^4)),
    #   c = c_inf (1 + (r-1)(1-5r)/(8r) eps^2 + O(eps^4)).
    # At eps <= 4e-3 the O(eps^4) remainders are <= 3e-10 relative: tolerance 1e-9.
    # Dropping the eps^2 terms would miss by up to 2.4e-7 (r = 0.51 damping) and fail.
    r = medium.speed_ratio_sq
    eps = np.array([1e-3, 2e-3, 4e-3])
    m = with_K(medium, K_for_eps(medium, K_WAVE, eps))
    mode = waves.wave_mode(m, K_WAVE)
    gamma0 = m.stopping_time * K_WAVE**2 * (m.c_no_drag**2 - m.c_infinite_drag**2) / 2
    np.testing.assert_allclose(mode.damping_rate, gamma0 * (1 + (1 - 2 * r) * eps**2), rtol=1e-9)
    C = (r - 1) * (1 - 5 * r) / (8 * r)
    np.testing.assert_allclose(mode.phase_speed, m.c_infinite_drag * (1 + C * eps**2), rtol=1e-9)


media = st.builds(
    lambda tg, logR, logeps, logk: (WaveMedium(1.0, tg, 1.0, 10.0**logR), logeps, 10.0**logk),
    st.floats(0.05, 0.99), st.floats(-2, 3), st.floats(-8, 8), st.floats(-1, 2),
)


@settings(max_examples=60, deadline=None)
@given(media)
def test_roots_are_stable_and_bounded(case):
    # For any medium, k and drag: Im omega <= 0 (no growth; 1e-12 of the root scale
    # allows rounding), the phase speed never exceeds (7.1), and the wave's
    # damping is below 1/t_s (trace: sum of decay rates = 1/t_s).
    base, logeps, k = case
    m = with_K(base, K_for_eps(base, k, 10.0**logeps))
    omega = waves.dispersion_roots(m, k)
    scale = np.max(np.abs(omega))
    assert np.all(omega.imag <= 1e-12 * scale)
    mode = waves.wave_mode(m, k)
    assert mode.phase_speed <= m.c_no_drag * (1 + 1e-12)
    assert mode.damping_rate <= (1 + 1e-10) / m.stopping_time


# ---------------------------------------------------------------- exact solution

def test_exact_solution_satisfies_its_ode():
    # Central difference with step h = 1e-3 / |lambda|_max: truncation
    # (h |lambda|)^2 / 6 ~ 2e-7 relative to |lambda|_max |y|; tolerance 1e-6.
    m = paper_medium(10.0)
    k = K_WAVE
    M = waves.linear_operator(m, k)
    lam_max = np.max(np.abs(np.linalg.eigvals(M)))
    y0 = np.array([0.01, -0.002, 0.05, 0.0], dtype=complex)
    t = np.array([0.0, 0.1, 0.7, 2.0])
    h = 1e-3 / lam_max
    y = waves.exact_linear_solution(m, k, y0, t)
    dydt = (waves.exact_linear_solution(m, k, y0, t + h) - waves.exact_linear_solution(m, k, y0, t - h)) / (2 * h)
    scale = lam_max * np.max(np.abs(y0))
    np.testing.assert_allclose(dydt, y @ M.T, atol=1e-6 * scale)
    np.testing.assert_allclose(y[0], y0, atol=1e-15)


@pytest.mark.parametrize("K", [0.0, 1.0, 500.0, 1e6])
def test_k_zero_relative_velocity_decays_exactly(K):
    # k = 0 leaves drag alone: v_g - v_d = (v_g - v_d)_0 exp(-t/t_s), momentum
    # rhohat_g v_g + rhohat_d v_d and densities constant. expm of a 2x2 relaxation
    # block is accurate to rounding: 1e-13 relative (absolute 1e-15 once decayed).
    m = paper_medium(K)
    y0 = np.array([0.0, 0.0, 1.5, 0.5], dtype=complex)
    t = np.linspace(0.0, 5.0 * min(m.stopping_time, 1.0), 11)
    y = waves.exact_linear_solution(m, 0.0, y0, t)
    decay = np.exp(-t / m.stopping_time)
    np.testing.assert_allclose((y[:, 2] - y[:, 3]).real, 1.0 * decay, rtol=1e-13, atol=1e-15)
    momentum = m.rhohat_g * y[:, 2] + m.rhohat_d * y[:, 3]
    np.testing.assert_allclose(momentum, m.rhohat_g * 1.5 + m.rhohat_d * 0.5, rtol=1e-13)
    np.testing.assert_allclose(y[:, :2], 0.0, atol=0.0)


@pytest.mark.parametrize("K", [0.0, 2.0, 500.0])
def test_travelling_mode_is_an_eigenvector_and_travels(K):
    # M y0 = lambda y0 to rounding of an O(|lambda|) matrix (1e-12 relative);
    # then v_g(x, t) = A exp(-gamma t) cos(k (x - c t)) to 1e-10 of A (expm at t|lambda| ~ 10).
    m = near_unit_ratio_medium(K)
    k, A = K_WAVE, 0.05
    y0 = waves.travelling_mode_amplitudes(m, k, A)
    assert y0[2] == A
    lam = -1j * waves.dispersion_roots(m, k)[0]
    M = waves.linear_operator(m, k)
    np.testing.assert_allclose(M @ y0, lam * y0, atol=1e-12 * np.max(np.abs(lam * y0)))
    mode = waves.wave_mode(m, k)
    x = np.linspace(0.0, 1.0, 17)
    t = np.array([0.0, 0.3, 1.7])
    f = waves.fields_at(m, k, y0, t, x)
    expected = A * np.exp(-mode.damping_rate * t)[:, None] * np.cos(k * (x[None, :] - mode.phase_speed * t[:, None]))
    np.testing.assert_allclose(f.v_g, expected, atol=1e-10 * A)


def test_fields_are_consistent_with_the_void_fraction_relations():
    # theta_d = rhohat_d / rho_d and rhohat_g = theta_g rho_g, linearised; same
    # arithmetic rearranged: rounding, 1e-15 absolute on O(1e-2) fields.
    m = paper_medium(500.0)
    y0 = waves.travelling_mode_amplitudes(m, K_WAVE, 0.05)
    f = waves.fields_at(m, K_WAVE, y0, np.array([0.0, 0.5]), np.linspace(0, 1, 9))
    assert f.v_g.shape == (2, 9)
    np.testing.assert_allclose(f.delta_theta_g, -f.delta_rhohat_d / m.rho_d, atol=1e-15)
    np.testing.assert_allclose(
        f.delta_rhohat_g, m.theta_g * f.delta_rho_g + m.rho_g * f.delta_theta_g, atol=1e-15)


# ---------------------------------------------------------------- the paper's numbers

PAPER_QUOTED_THEORY = 0.707  # data: the paper's quoted theoretical speed (section 7)
PAPER_QUOTED_SPH = 0.712     # data: the paper's quoted SPH speed


def test_stated_paper_parameters_give_0_3193_not_0_707():
    # (7.2) with theta_g = 0.9, rho_g = 1, rho_d = 100, c0 = 1, formula written
    # here: 1/sqrt(0.9 (0.9 + 10)) = 0.31928 (rounding: 1e-14). The K = 500 value
    # at this k agrees with (7.2) to 1e-3 (eps = k c_f t_s = 0.01).
    m = paper_medium(500.0)
    expected = 1.0 / np.sqrt(0.9 * (0.9 + 0.1 * 100.0 / 1.0))
    assert m.c_infinite_drag == pytest.approx(expected, rel=1e-14)
    assert round(float(m.c_infinite_drag), 4) == 0.3193
    assert abs(m.c_infinite_drag - PAPER_QUOTED_THEORY) > 0.38
    assert waves.wave_mode(m, K_WAVE).phase_speed == pytest.approx(expected, rel=1e-3)


def test_candidate_speeds_are_pure_and_match_the_density_forms():
    cands = [
        WaveCandidate.from_densities("stated", 0.9, 1.0, 100.0),
        WaveCandidate.from_densities("theta_d=0.01", 0.99, 1.0, 100.0),
        WaveCandidate("theta_d->0, f=1", 1.0, 1.0),
    ]
    out = waves.paper_wave_speed_candidates(cands)
    assert [o.candidate for o in out] == cands
    # mass-ratio form vs density form (7.1)/(7.2): same quantity, rounding 1e-14
    assert out[0].c_infinite_drag == pytest.approx(waves.sound_speed_infinite_drag(1.0, 0.9, 1.0, 100.0), rel=1e-14)
    assert out[0].c_no_drag == pytest.approx(waves.sound_speed_no_drag(1.0, 0.9, 1.0, 100.0), rel=1e-14)
    # theta_g = 0.99, rho_d = 100: 1/sqrt(0.99 (0.99 + 0.01 * 100)) = 0.71245, near the paper's 0.712
    assert out[1].c_infinite_drag == pytest.approx(1.0 / np.sqrt(0.99 * 1.99), rel=1e-14)
    assert round(out[1].c_infinite_drag, 4) == 0.7125
    assert abs(out[1].c_infinite_drag - PAPER_QUOTED_SPH) < 1e-3
    # theta_d -> 0 at mass ratio 1: 1/sqrt(2) = 0.7071, the paper's 0.707
    assert out[2].c_infinite_drag == pytest.approx(1.0 / np.sqrt(2.0), rel=1e-15)
    assert out[2].c_no_drag == 1.0
    assert round(out[2].c_infinite_drag, 3) == PAPER_QUOTED_THEORY
    # pure: same inputs, same outputs
    assert waves.paper_wave_speed_candidates(cands) == out


@settings(max_examples=50, deadline=None)
@given(st.floats(0.01, 0.999), st.floats(1e-3, 1e4), st.floats(0.1, 10.0))
def test_candidate_forms_agree_everywhere(tg, R, c0):
    # c^2 = c0^2/(theta_g^2 (1+f)) is (7.2) rewritten; rounding only: 1e-12.
    c = waves.paper_wave_speed_candidates([WaveCandidate.from_densities("x", tg, 1.0, R, c0)])[0]
    assert c.c_infinite_drag == pytest.approx(waves.sound_speed_infinite_drag(c0, tg, 1.0, R), rel=1e-12)
    assert c.c_no_drag == pytest.approx(waves.sound_speed_no_drag(c0, tg, 1.0, R), rel=1e-12)
