"""The Gaussian pulse of Fig. 3: the speed measurement, its linear reference, and a regression on
the measured wave speeds (stated and consistent parameters)."""

import numpy as np
import pytest

from dustysph.runner import simulate
from dustysph.scenes import waves
from dustysph.studies import base

CASE = "cases/waves.yaml"
CONSISTENT = {"gas.theta": "0.99", "dust.theta": "0.01", "time.t_end": "1.1"}


def test_pulse_track_recovers_the_speed_of_translating_gaussians():
    # Two exact Gaussians at x0 +- c t (with periodic images), sampled at a lattice of spacing
    # dx = d / 10: the vertex of the parabola through the samples within d/2 of the peak is off
    # by up to 2.5e-3 d, depending on where the peak falls between samples, so over the ~0.5
    # travelled in the fit window the fitted speed can be off by up to 1e-3 relative.
    case = base.load(CASE, CONSISTENT)
    L, d = waves.box_length(case), case["scene.width"] * waves.spacing(case)
    x = np.linspace(-1.0, 1.0, 200, endpoint=False) + 0.005
    c = 0.6789
    times = np.linspace(0.0, 1.2, 60)

    def v(t):
        out = np.zeros_like(x)
        for X in (c * t, -c * t):
            for img in (-L, 0.0, L):
                out += 0.025 * np.exp(-((x - X - img) / d) ** 2)
        return out

    tr = waves.pulse_track(case, times, [x] * times.size, [v(t) for t in times])
    assert tr["n_fit"] > 10
    assert tr["speed"] == pytest.approx(c, rel=1e-3)
    assert tr["speed_right"] == pytest.approx(c, rel=1e-3) and tr["speed_left"] == pytest.approx(c, rel=1e-3)


def test_linear_theory_pulse_moves_at_7_2_when_the_drag_is_effectively_infinite():
    # K = 500 and theta_g = 0.99: eps = k c t_s ~ 5e-3 at the pulse's wavenumbers, so the
    # exact linear pulse moves at (7.2) to O(eps^2) plus the fit's bias: 0.1 %.
    case = base.load(CASE, CONSISTENT)
    times = np.linspace(0.0, 1.1, 56)
    x, vl = waves.linear_pulse(case, times)
    tr = waves.pulse_track(case, times, [x] * times.size, list(vl))
    assert tr["speed"] == pytest.approx(float(waves.medium(case).c_infinite_drag), rel=1e-3)


def test_linear_pulse_at_zero_time_is_the_initial_condition():
    case = base.load(CASE)
    x, vl = waves.linear_pulse(case, [0.0])
    assert np.allclose(vl[0], waves.pulse(case, x), rtol=0, atol=1e-15)


@pytest.fixture(scope="module")
def runs():
    out = {}
    for label, over in (("stated", {}), ("consistent", CONSISTENT)):
        case = base.load(CASE, over)
        setup, res = simulate(case, progress=False)
        out[label] = waves.metrics(case, setup, res.frames)
    return out


def test_measured_wave_speeds_regression(runs, num_regression):
    # The runs are deterministic (fixed pair order, compiled sweep); rtol 1e-7 leaves room for
    # a different BLAS or compiler in the last digits and nothing else.
    num_regression.check(
        {f"{label}_{key}": np.array([runs[label][key]])
         for label in ("stated", "consistent")
         for key in ("pulse_speed", "pulse_speed_right", "pulse_speed_left", "pulse_speed_linear_theory")},
        default_tolerance={"rtol": 1e-7, "atol": 0.0},
    )


def test_stated_parameters_cannot_give_the_papers_speed(runs):
    # The stated medium (theta_g = 0.9, rho_d = 100) moves its pulses near (7.2) = 0.319, not
    # near the paper's 0.707/0.712: within 5 % of 0.319 (the h = 1.3 dx lattice error is -4 %,
    # report: waves), and more than 50 % below 0.707.
    paper = base.paper("waves")["reported"]
    s = runs["stated"]
    assert s["pulse_speed"] == pytest.approx(s["c_infinite_drag"], rel=0.05)
    assert s["pulse_speed"] < 0.5 * paper["theory_speed"]


def test_consistent_parameters_give_a_speed_near_the_papers(runs):
    # theta_g = 0.99 (dust-to-gas mass ratio 1.01): (7.2) = 0.7125; the run's speed within 2 %
    # of it (the spread of the measured speed over the pair orders and drag solves is 1 %;
    # report: waves).
    s = runs["consistent"]
    assert s["c_infinite_drag"] == pytest.approx(0.7125, abs=1e-4)
    assert s["pulse_speed"] == pytest.approx(s["c_infinite_drag"], rel=0.02)


def test_speed_changes_with_h_over_dx_as_the_linearised_sph_predicts():
    # theta_g = 0.99, K = 500: at h = 1.0 dx and 1.5 dx the speeds differ by far more than the
    # paper's 1 % (the M4 lattice error plus the over-damping), and each run is within 3 % of the
    # linearised SPH equations measured the same way (the rest is the first-order pressure/drag
    # splitting at dt/t_s ~ 8, which the linear operator does not contain).
    from dustysph.studies import waves as study

    rows = [study.pulse_run(CASE, {**CONSISTENT, "kernel.h_factor": h}, f"h{h}")[0] for h in (1.0, 1.5)]
    assert abs(rows[0]["speed"] / rows[1]["speed"] - 1.0) > 0.05
    for r in rows:
        assert abs(r["rel_error_vs_sph_linear"]) < 0.03, r
