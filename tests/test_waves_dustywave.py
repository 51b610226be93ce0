"""The periodic dusty wave against the exact linear solution, the measurement method, and the
linearised SPH operator (studies.waves_linear) in its limits."""

import numpy as np
import pytest

from dustysph.runner import Frame, simulate
from dustysph.scenes import dustywave
from dustysph.state import State
from dustysph.studies import base, waves_linear as wl
from dustysph.theory import drag as theory_drag
from dustysph.theory import waves as theory

CASE = "cases/dustywave.yaml"


def load(**over):
    return base.load(CASE, {k: str(v) for k, v in over.items()})


def test_short_run_agrees_with_the_exact_linear_solution_at_resolved_drag():
    # K = 1: h / (c t_s) = 0.03 at 64 particles per wavelength, h = dx.  What the method should
    # reach there: the kernel error O((kh)^2) = 1e-2 times a small coefficient (the linearised
    # SPH operator gives +0.05 % in c and -0.3 % in gamma) plus the first-order pressure/drag
    # splitting, dt / t_s = 0.02 (test_waves_stepper).  Tolerances: phase speed 0.5 %,
    # damping 2 % (the bar), fields pointwise 1 % of the wave's amplitude, (kh)^2,
    # over 0.4 periods.
    case = load(**{"drag.K": 1.0, "time.t_end": 0.4})
    setup, res = simulate(case, progress=False)
    f = dustywave.metrics(case, setup, res.frames)
    assert abs(f["phase_speed_rel_error"]) < 0.005
    assert abs(f["damping_rate_rel_error"]) < 0.02
    for key in ("max_error_v_gas", "max_error_v_dust", "max_error_rhohat_gas", "max_error_rhohat_dust"):
        assert f[key] < 0.01, (key, f[key])


def exact_frames(case, times):
    """Frames whose fields are the exact linear solution sampled at the particle sites."""
    setup = dustywave.build(case)
    m, k = dustywave.medium(case), dustywave.wavenumber(case)
    y0 = dustywave.initial_amplitudes(case)
    y = theory.exact_linear_solution(m, k, y0, times)
    s0 = setup.state
    frames = []
    for n, t in enumerate(times):
        def f(idx, x):
            return (y[n, idx] * np.exp(1j * k * x[:, 0])).real

        g = s0.gas.with_(v=f(2, s0.gas.x)[:, None], rhohat=m.rhohat_g + f(0, s0.gas.x))
        d = s0.dust.with_(v=f(3, s0.dust.x)[:, None], rhohat=m.rhohat_d + f(1, s0.dust.x))
        frames.append(Frame(n, t, State(g, d, t, n)))
    return setup, frames


@pytest.mark.parametrize("K", [0.01, 3.0, 300.0])
def test_mode_projection_recovers_the_exact_root_from_exact_fields(K):
    # Fed the exact fields, the left-eigenvector projection and the log-linear fit return the root
    # of the cubic: the fields are sampled at slightly displaced particles (amplitude 1e-4), so
    # the projection errs at O(amplitude) = 1e-4 relative.
    case = load(**{"drag.K": K})
    _, frames = exact_frames(case, np.linspace(0.0, 0.5, 11))
    meas = dustywave.measure(case, frames)
    assert meas["phase_speed"] == pytest.approx(meas["phase_speed_exact"], rel=3e-4)
    assert meas["damping_rate"] == pytest.approx(meas["damping_rate_exact"], rel=3e-4,
                                                 abs=3e-4 * meas["phase_speed_exact"])


def test_initial_fields_are_the_travelling_eigenmode():
    # The built state's Fourier amplitudes are y0 of theory.travelling_mode_amplitudes, to
    # O(amplitude) from the displaced sampling and O((kh)^2) from the summation densities.
    case = load(**{"drag.K": 3.0})
    setup = dustywave.build(case)
    y = dustywave.fourier_amplitudes(setup.state, dustywave.medium(case), dustywave.wavenumber(case))
    y0 = dustywave.initial_amplitudes(case)
    assert np.allclose(y, y0, rtol=0, atol=5e-3 * np.abs(y0).max())


def test_void_fraction_by_summation_and_by_rate_agree():
    # (2.11) is the time derivative of (2.10) (test_waves_terms), so the two options differ by
    # the time discretisation only: phase speed and damping agree to 1e-4 relative.
    out = {}
    for vf in ("rate", "summation"):
        case = load(**{"drag.K": 3.0, "time.t_end": 0.3, "density.void_fraction": vf})
        setup, res = simulate(case, progress=False)
        out[vf] = dustywave.measure(case, res.frames)
    assert out["rate"]["phase_speed"] == pytest.approx(out["summation"]["phase_speed"], rel=1e-4)
    assert out["rate"]["damping_rate"] == pytest.approx(out["summation"]["damping_rate"], rel=1e-4)


# ------------------------------------------------------------------ dispersion limits


def test_exact_dispersion_limits_are_7_1_and_7_2_for_the_case_medium():
    case = load(**{"drag.K": 1.0})
    m, k = dustywave.medium(case), dustywave.wavenumber(case)
    lo = theory.wave_mode(theory.WaveMedium(m.c0, m.theta_g, m.rho_g, m.rho_d, 1e-9), k)
    hi = theory.wave_mode(theory.WaveMedium(m.c0, m.theta_g, m.rho_g, m.rho_d, 1e9), k)
    # O(eps^2) corrections: eps = k c t_s = 1e-7 at K = 1e9; 1 / eps ~ 2e-9 at K = 1e-9
    assert float(lo.phase_speed) == pytest.approx(float(m.c_no_drag), rel=1e-12)
    assert float(hi.phase_speed) == pytest.approx(float(m.c_infinite_drag), rel=1e-12)


def sph_wave(n, h_over_dx, K, drag=True):
    over = {"gas.n": n, "dust.n": n, "kernel.h_factor": h_over_dx, "drag.K": K}
    if not drag:
        over["physics.drag"] = "false"
    case = load(**over)
    setup = dustywave.build(case)
    return wl.sph_wave(setup, dustywave.medium(case), dustywave.wavenumber(case)), case, setup


def test_linearised_sph_converges_to_7_1_at_second_order_with_h_equal_dx():
    # No drag, h = dx (exact lattice sums): the SPH error is O((kh)^2); measured order within
    # 0.3 of 2 between 32, 64 and 128 particles per wavelength.
    c_f = None
    err = []
    for n in (32, 64, 128):
        w, case, _ = sph_wave(n, 1.0, 0.0, drag=False)
        c_f = float(dustywave.medium(case).c_no_drag)
        err.append(abs(w["phase_speed"] / c_f - 1.0))
    orders = np.log2(np.array(err[:-1]) / np.array(err[1:]))
    assert np.all(np.abs(orders - 2.0) < 0.3), (err, orders)


def test_lattice_sum_formula_predicts_the_pure_gas_sound_speed_at_h_1p3_dx():
    # At h = 1.3 dx the M4 lattice sums are not exact: the long-wave speed of a (nearly) pure gas
    # is c * lattice_sound_speed_ratio(1.3) = 0.957 c, independent of resolution.  The Bloch
    # operator of the full SPH equations (theta_d = 1e-6) agrees to 0.2 % at 128 per wavelength.
    over = {"gas.n": 128, "dust.n": 128, "kernel.h_factor": 1.3, "physics.drag": "false",
            "gas.theta": 0.999999, "dust.theta": 0.000001}
    case = base.load(CASE, over)
    setup = dustywave.build(case)
    w = wl.sph_wave(setup, dustywave.medium(case), dustywave.wavenumber(case))
    assert w["phase_speed"] / 1.0 == pytest.approx(wl.lattice_sound_speed_ratio(1.3), rel=2e-3)
    assert wl.lattice_sound_speed_ratio(1.0) == pytest.approx(1.0, abs=1e-12)
    assert wl.lattice_sound_speed_ratio(2.0) == pytest.approx(1.0, abs=1e-12)
    assert wl.lattice_ripple(1.0) < 1e-14 and wl.lattice_ripple(1.3) > 1e-3


def test_drag_smoothed_theory_explains_the_over_damping_of_the_sph_operator():
    # At K = 100 (h / (c t_s) = 3) the SPH operator damps the wave 2.7 times faster than the
    # continuum; the kernel-smoothed drag reproduces that to 1 %, and its long-wave form
    # nu k^2 / 2, nu = K h^2 / (3 (rhohat_g + rhohat_d)), to 2 %.
    w, case, setup = sph_wave(64, 1.0, 100.0)
    m, k = dustywave.medium(case), dustywave.wavenumber(case)
    exact = float(theory.wave_mode(m, k).damping_rate)
    assert w["damping_rate"] > 2.0 * exact
    smooth = wl.drag_smoothed_wave(m, k, setup.model.h)
    assert smooth["damping_rate"] == pytest.approx(w["damping_rate"], rel=0.01)
    assert exact + wl.drag_viscosity_damping(m, k, setup.model.h) == pytest.approx(w["damping_rate"], rel=0.02)
    # and as h -> 0 the smoothed operator is the continuum one
    assert np.allclose(wl.drag_smoothed_operator(m, k, 1e-9), theory.linear_operator(m, k), rtol=1e-12, atol=0)


def test_kernel_transform_is_the_fourier_transform_of_the_m4_kernel():
    # Trapezoidal quadrature of the compactly supported, C2 kernel: 1e-10.
    from dustysph import kernel

    h = 0.7
    x = np.linspace(-2 * h, 2 * h, 4001)
    for k in (0.3, 2.0, 7.0):
        ft = np.trapezoid(kernel.W(np.abs(x), h, 1) * np.cos(k * x), x)
        assert wl.kernel_transform(k, h) == pytest.approx(ft, abs=1e-10)


# ------------------------------------------------------------------ the study's declaration


DISPERSION = "workflow/studies/waves_dispersion.yaml"


def test_every_variation_reruns_the_claims_own_runs():
    # Claims waves-zero-drag and waves-large-drag: 64 per wavelength, h = dx, no drag and the largest
    # K of the config with h < c t_s (K = 30: h / (c t_s) = 0.94; K = 100 gives 3.1). Each variation
    # reruns exactly those two runs; a config whose strongest resolved K is not rerun would leave the
    # claim unmeasured under every variation, so it fails here.
    from dustysph.studies import declaration, engine
    from dustysph.studies import waves_dispersion as study

    decl = declaration.load(DISPERSION)
    assert study.strongest_resolved_K(decl, "n64_h1") == 30
    for v in decl["robustness"]["variations"]:
        plan = engine.Study(decl, "results", v).plan()
        assert sorted(plan) == ["n64_h1_K0", "n64_h1_K30"], v
        assert not {"gas.n", "kernel.h_factor"} & set(plan["n64_h1_K30"])  # the variation's N and h apply


def test_under_a_variation_the_claims_metrics_are_measured_and_the_rest_is_not(tmp_path):
    # N/2 (32 per wavelength): the two claim runs at n = 32 are the n32_h1 runs of the study itself
    # (the case's n64 halved, h = dx, t_end 0.6, the case's dt), so the rerun's values equal those the
    # study's own measurement gives there: the same runs, measured by the same function.
    from dustysph.studies import declaration, engine
    from dustysph.studies import waves_dispersion as study

    decl = declaration.load(DISPERSION)
    part = engine.measure_under(decl, "n_half", tmp_path)
    own = engine.Study(decl, tmp_path).runs
    zero, strong = study.dispersion_row(own["n32_h1_K0"], 0.0), study.dispersion_row(own["n32_h1_K30"], 30.0)
    assert part["waves_dispersion.zero_drag_phase_speed_n64_h1@n_half"] == zero["phase_speed"]
    assert part["waves_dispersion.strong_resolved_phase_speed_n64_h1@n_half"] == strong["phase_speed"]
    assert part["waves_dispersion.c_no_drag@n_half"] == float(dustywave.medium(load()).c_no_drag)
    assert part["waves_dispersion.phase_speed_n32_h1@n_half"] is None
    # the variation by its label
    assert part["waves_dispersion.phase_speed_n32_h1@n_half__unmeasured"] == "not rerun under $N/2$"


@pytest.mark.parametrize("kernel_name", ["paper", "double_hump"])
def test_the_linearised_operator_takes_the_case_drag_kernel(kernel_name):
    # Issue 19: the linearised operator rebuilt s_aj (3.3) with the paper's kernel whatever drag.kernel
    # said.  Its dust-velocity column is the drag alone (no viscosity; the pressure terms do not depend
    # on v), so -J[0, 5, 5] is the summed drag rate (3.2) of the dust particle of cell 0, which
    # theory.drag.summed_drag_rate sums on its own from the kernel of the case.  Central differences
    # of a term linear in v are exact but for round-off: eps = 1e-6 c against rates of order 10 leaves
    # a relative 1e-9 at most, the tolerance.  The dust sits on the gas's sites (interleave: coincident):
    # there the two kernels' summed rates differ by a factor 3 (measured: +200 %; on the wave study's
    # staggered lattice at h = dx only by 0.4 %), so the wrong kernel fails by nine orders of magnitude.
    case = load(**{"drag.K": 10.0, "drag.kernel": kernel_name, "gas.n": 16, "dust.n": 16,
                   "layout.interleave": "coincident"})
    setup = dustywave.build(case)
    J = wl.cell_response(setup)
    g, d, n = setup.state.gas, setup.state.dust, setup.state.gas.n
    rates = {name: theory_drag.summed_drag_rate(wl.dust_offset(setup), np.arange(n) * setup.dp, g.m,
                                                np.full(n, np.median(g.rhohat)), np.median(d.rhohat), 10.0,
                                                setup.model.h, 1, case["drag.eta2"], box_length=n * setup.dp,
                                                kernel_name=name)
             for name in ("paper", "double_hump")}
    assert abs(rates["double_hump"] / rates["paper"] - 1.0) > 1.0
    np.testing.assert_allclose(-J[0, 5, 5], rates[kernel_name], rtol=1e-9)
    np.testing.assert_array_equal(J[1:, 5, 5], 0.0)  # one dust particle per cell: only its own velocity
