"""The linearised SPH operator on a lattice (theory.lattice): against the solver's own rates (the
finite-difference oracle of studies.waves_linear), its continuum limit, its predictions of runs,
the initial Bloch vector of the scene, and the kernel-sum aliasing view."""

import numpy as np
import pytest

from dustysph import kernel
from dustysph.runner import simulate
from dustysph.scenes import dustywave
from dustysph.studies import base
from dustysph.studies import lattice as study
from dustysph.studies import waves_linear as wl
from dustysph.theory import lattice as tl
from dustysph.theory import waves as theory

CASE = "cases/dustywave.yaml"


def case_of(**over):
    return base.load(CASE, {k: str(v) for k, v in over.items()})


@pytest.mark.parametrize("dim, n, h, direction", [(1, 16, 1.2, "axis"), (1, 16, 1.5, "axis"), (2, 8, 1.2, "axis"),
                                                  (2, 8, 1.2, "diagonal"), (2, 10, 2.0, "diagonal"),
                                                  (3, 8, 1.2, "diagonal")])
def test_bloch_matrix_is_the_solvers_own_linearisation(dim, n, h, direction):
    # Central differences of the model's rates (eps = 1e-6 of each variable's scale) carry a
    # truncation error O(eps^2) where the kernel is smooth and O(eps) times the jump of the third
    # derivative where a neighbour sits on a joint of the spline (q = 1, 2: at h = 1.5 dx in 1D,
    # h = 2 dx in 2D): measured 5e-7 and 1.6e-6 of the largest entry there, 1e-8 elsewhere; the
    # bar is 1e-5.  Every entry is compared, so a wrong sign or factor anywhere fails.
    case = case_of(**{"domain.dim": dim, "gas.n": n, "dust.n": n, "kernel.h_factor": h, "drag.K": 3.0,
                      "scene.direction": direction})
    setup = dustywave.build(case)
    J, R = wl.cell_response_nd(case, setup)
    kv = dustywave.wave_vector(case)
    op = study.operator_of(case, setup)
    for k in (kv, 2.0 * kv, np.full(dim, np.pi / setup.dp * 0.7)):
        B = tl.bloch_matrix(op, k)
        assert np.abs(wl.bloch_matrix_nd(J, R, k) - B).max() < 1e-5 * np.abs(B).max()


def test_a_wave_along_x_leaves_the_transverse_components_alone():
    # Mirror symmetry y -> -y of the square lattice with the staggered dust: for k along x no
    # entry of B(k) couples an x component to a y component (to round-off), so the longitudinal
    # wave is the 1D-like block of 2D SPH.
    m = theory.WaveMedium(1.0, 0.99, 1.0, 100.0, 1.0)
    op = tl.lattice_operator(m, 2, 1.2, 1.0 / 32, 0.5)
    B = tl.bloch_matrix(op, [2.0 * np.pi, 0.0])
    names = tl.variables(2)
    x = [i for i, v in enumerate(names) if v.endswith("_x") or v.startswith(("rhohat", "theta"))]
    y = [i for i, v in enumerate(names) if v.endswith("_y")]
    assert np.abs(B[np.ix_(x, y)]).max() < 1e-12 * np.abs(B).max()
    assert np.abs(B[np.ix_(y, x)]).max() < 1e-12 * np.abs(B).max()


@pytest.mark.parametrize("h", [1.0, 2.0])
def test_at_whole_h_over_dx_the_1d_operator_converges_to_the_continuum_at_second_order(h):
    # At h/dx = 1 and 2 every alias of the M4 sums vanishes (sinc^4 at 2 pi m / dx), so the SPH
    # operator is the continuum's plus O((kh)^2): with eta = 0 (the clipping of (2.17) aside) the
    # phase and damping errors of the branch fall by 4 per doubling; measured orders within 0.1
    # of 2 from 64 to 512 per wavelength (at 32, kh = 0.4 at h = 2 dx: the order is 1.87).  With eta^2 = 0.001 h^2 the damping stops at the
    # clipping's share instead (-0.36 % at h = dx): the floor the runs show.
    m = theory.WaveMedium(1.0, 0.99, 1.0, 100.0, 1.0)
    k = 2.0 * np.pi
    mode = theory.wave_mode(m, k)
    errs = []
    for n in (64, 128, 256, 512):
        b = tl.branch(tl.lattice_operator(m, 1, h, 1.0 / n, 0.5, eta2=0.0), [k])
        errs.append((tl.speed(b.lam, k) / mode.phase_speed - 1.0, -b.lam.real / mode.damping_rate - 1.0))
    errs = np.abs(np.array(errs))
    orders = np.log2(errs[:-1] / errs[1:])
    assert np.all(np.abs(orders - 2.0) < 0.1), orders


def test_at_h_1p2_dx_the_1d_operator_stalls_at_the_gas_lattice_sound_speed():
    # At h = 1.2 dx the 1D kernel-sum curvature at the staggered dust vanishes (no optical mode)
    # and the error that stays is the gas's own long-wave lattice sound speed, sqrt(2 (1 + alpha)
    # - (1 + beta)^2) of the lattice sums (waves_linear.lattice_sound_speed_ratio): in a nearly
    # pure gas the branch reproduces it to 1e-6 at 4096 per wavelength (O((kh)^2) = 1e-5 left).
    m = theory.WaveMedium(1.0, 1.0 - 1e-9, 1.0, 1.0, 0.0)
    for h in (1.1, 1.2, 1.3):
        op = tl.lattice_operator(m, 1, h, 1.0 / 4096, 0.5)
        b = tl.branch(op, [2.0 * np.pi])
        assert tl.speed(b.lam, 2.0 * np.pi) == pytest.approx(wl.lattice_sound_speed_ratio(h), rel=1e-5)


def test_the_optical_frequency_is_the_aliased_kernel_sum_curvature():
    # dx U(0)_xx by Poisson summation over the reciprocal lattice against the real-space sum:
    # the alias series' tail after 20000 terms is below 1e-4 of its first term (terms ~ m^-2;
    # measured 4e-6 absolute at h = 1.5 dx, where the series converges slowest); zero at whole h/dx
    # and, in 1D, identically on 0.75 < h/dx < 1.25 (the two neighbour shells' W'' cancel).
    m = theory.WaveMedium(1.0, 0.99, 1.0, 100.0, 1.0)
    for h in (1.0, 1.1, 1.2, 1.3, 1.5, 1.7, 2.0):
        op = tl.lattice_operator(m, 1, h, 1.0, 0.5)
        U0 = float(np.sum(op.gd.H[:, 0, 0]))
        assert tl.kernel_sum_curvature_aliased(h) == pytest.approx(U0, abs=1e-5 * max(1.0, abs(U0)))
    assert abs(tl.optical_frequency(tl.lattice_operator(m, 1, 1.2, 1.0, 0.5))) < 1e-6
    w = tl.optical_frequency(tl.lattice_operator(m, 1, 1.3, 1.0 / 64, 0.5))
    expected = np.sqrt(float(m.c0) ** 2 * float(m.rhohat_g + m.rhohat_d) * tl.kernel_sum_curvature_aliased(1.3)
                       / (float(m.theta_g) * float(m.rho_d))) * 64
    assert w == pytest.approx(expected, rel=1e-5)


def test_initial_vector_is_the_scenes_initial_state():
    # The Bloch amplitudes of the built state (each variable's Fourier coefficient over the cells)
    # against the linearised construction: O(amplitude) = 1e-4 relative from the nonlinear terms
    # of the displaced summations.
    case = case_of(**{"domain.dim": 2, "gas.n": 12, "dust.n": 12, "kernel.h_factor": 1.3, "drag.K": 3.0,
                      "scene.direction": "diagonal"})
    setup = dustywave.build(case)
    rest = wl.rest_lattice(case, setup)
    kv = dustywave.wave_vector(case)
    R = rest.gas.x - rest.gas.x[0]
    phase = np.exp(-1j * (R @ kv)) / rest.gas.n
    s, r = setup.state, rest
    fields = [s.gas.x - r.gas.x, s.gas.v, (s.gas.rhohat - r.gas.rhohat)[:, None], (s.gas.theta - r.gas.theta)[:, None],
              s.dust.x - r.dust.x, s.dust.v, (s.dust.rhohat - r.dust.rhohat)[:, None]]
    L = setup.model.box.length
    fields[0] -= L * np.round(fields[0] / L)
    fields[4] -= L * np.round(fields[4] / L)
    Y = np.concatenate([2.0 * (phase @ f) for f in fields])
    op = study.operator_of(case, setup)
    # the fields are Re[y0 e^{ik.q}] at the sites q; theory.lattice puts the gas of cell 0 at the
    # origin, the scene at x_g(0): a common phase e^{ik.x_g(0)}
    Y0 = tl.initial_vector(op, kv, dustywave.initial_amplitudes(case), "summation") * np.exp(1j * (kv @ r.gas.x[0]))
    for name, idx in tl.slices(2).items():
        got, want = np.atleast_1d(Y[idx]), np.atleast_1d(Y0[idx])
        assert np.abs(got - want).max() < 2e-4 * np.abs(want).max(), name


def test_the_model_predicts_a_short_2d_run_at_a_non_integer_h():
    # 2D, h = 1.2 dx, 16 per side: the run's phase error (+7 %, the lattice's) is what the operator
    # predicts for the same frames to within the time stepping's share (0.5 % measured at 16 per
    # side, first order in dt), and far from the continuum.
    case = case_of(**{"domain.dim": 2, "gas.n": 16, "dust.n": 16, "kernel.h_factor": 1.2, "drag.K": 1.0,
                      "time.t_end": 0.4, "output.every": 2})
    setup, res = simulate(case, progress=False)
    run = dustywave.metrics(case, setup, res.frames)
    model = study.model_prediction(case, setup, [f.t for f in res.frames])
    assert run["phase_speed_rel_error"] > 0.05
    assert abs(run["phase_speed_rel_error"] - model["phase_speed_rel_error"]) < 0.01


def test_kernel_transform_in_2d_and_3d_is_the_fourier_transform_of_the_radial_m4():
    # Brute force: the 2D transform as a double integral on a grid of spacing h/200 (the kernel is
    # C2, the trapezoid error ~1e-9); the 3D one at q = 0 is the kernel's normalisation.
    h = 0.5
    x = np.linspace(-2 * h, 2 * h, 801)
    X, Yg = np.meshgrid(x, x, indexing="ij")
    Wg = kernel.W(np.hypot(X, Yg), h, 2)
    for q in (0.0, 3.0, 9.0):
        brute = np.trapezoid(np.trapezoid(Wg * np.cos(q * X), x, axis=1), x)
        assert tl.kernel_transform(q, h, 2) == pytest.approx(brute, abs=1e-6)
    assert tl.kernel_transform(0.0, h, 3) == pytest.approx(1.0, abs=1e-10)
    assert tl.kernel_transform(np.pi / h * 2, h, 1) == pytest.approx(0.0, abs=1e-15)  # sinc^4 zero


def test_a_lattice_offset_that_is_no_equilibrium_is_refused():
    m = theory.WaveMedium(1.0, 0.99, 1.0, 100.0, 1.0)
    with pytest.raises(ValueError, match="equilibrium"):
        tl.lattice_operator(m, 1, 1.2, 1.0, 0.25)


def test_the_predicted_instability_of_the_2d_lattice_grows_in_a_run():
    # 2D, h = 1.5 dx: B(k) has Re lambda > 0 (the radial M4's transform is negative at some |k|:
    # the pairing instability), 2.9 c/L at 8 per side.  A run from round-off grows at 2.7: the
    # predictor-corrector at dt lambda = 0.16 and the mixture of modes in the largest speed take
    # 8 % off; the bar is 15 %.  (At 32 per side: 13.0 predicted, 11.9 measured.)
    case = case_of(**{"domain.dim": 2, "gas.n": 8, "dust.n": 8, "kernel.h_factor": 1.5, "drag.K": 1.0,
                      "scene.amplitude": "1e-14", "time.t_end": 6.0, "output.every": 4})
    setup, res = simulate(case, progress=False)
    t = np.array([f.t for f in res.frames])
    v = np.array([f.state.max_speed() for f in res.frames])
    grown = v > 100.0 * v[0]
    assert grown.sum() >= 5
    measured = np.polyfit(t[grown], np.log(v[grown]), 1)[0]
    predicted, _ = tl.max_growth_rate(study.operator_of(case, setup), 8)
    assert predicted > 1.0
    assert measured == pytest.approx(predicted, rel=0.15)
    # and the 1D staggered lattice at h = dx has no growing mode (round-off)
    m = theory.WaveMedium(1.0, 0.99, 1.0, 100.0, 1.0)
    assert tl.max_growth_rate(tl.lattice_operator(m, 1, 1.0, 1.0 / 32, 0.5), 32)[0] < 1e-10
