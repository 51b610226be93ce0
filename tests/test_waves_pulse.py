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


def test_speed_changes_with_h_over_dx_as_the_linearised_sph_predicts(tmp_path):
    # theta_g = 0.99, K = 500: at h = 1.0 dx and 1.5 dx the speeds differ by far more than the
    # paper's 1 % (the M4 lattice error plus the over-damping), and each run is within 3 % of the
    # linearised SPH equations measured the same way (the rest is the first-order pressure/drag
    # splitting at dt/t_s ~ 8, which the linear operator does not contain). The runs are the
    # study's own, from its declaration (grid h_sweep).
    from dustysph.studies import declaration, engine
    from dustysph.studies import waves as study

    runs = engine.Study(declaration.load("workflow/studies/waves.yaml"), tmp_path).runs
    rows = [study.pulse_row(runs[label], label)[0] for label in ("consistent_h1", "consistent_h1p5")]
    assert [r["h_over_dx"] for r in rows] == [1.0, 1.5] and all(r["theta_g"] == 0.99 for r in rows)
    assert abs(rows[0]["speed"] / rows[1]["speed"] - 1.0) > 0.05
    for r in rows:
        assert abs(r["rel_error_vs_sph_linear"]) < 0.03, r


def test_each_variation_reruns_the_runs_of_the_claims_it_judges():
    # The claims' runs (stated, its random-order counterfactual, consistent) under every variation;
    # the h/dx sweep (claim waves-h-variation) only under those that leave h alone (not the +-0.1
    # perturbations, nor the h/dx scan h1p0 ... h2p0, which sets h itself); under 4N only the
    # claims' own runs, no counterfactual. Read from the declaration as the engine plans it.
    from dustysph.studies import declaration, engine

    decl = declaration.load("workflow/studies/waves.yaml")
    claims = {"stated", "stated_random_order", "consistent"}
    sweep = {"consistent_h1", "consistent_h1p2", "consistent_h1p5", "consistent_h2"}
    for v in decl["robustness"]["variations"]:
        plan = set(engine.Study(decl, "results", v).plan())
        if v in ("order_dust_major", "h_minus", "h_plus", "h1p0", "h1p2", "h1p5", "h2p0"):
            assert plan == claims, v
        elif v == "n_quadruple":
            assert plan == (claims - {"stated_random_order"}) | sweep, v
        else:
            assert plan == claims | sweep, v


def test_the_h_sweep_is_the_consistent_run_at_each_h_and_refuses_its_own_h():
    # The sweep's h = 1.3 dx is the consistent run itself (the case's h): a config that lists it
    # again would measure one h twice, and fails with one line naming the key.
    from dustysph.studies import declaration

    decl = declaration.load("workflow/studies/waves.yaml")
    for h in decl["config"]["h_factors"]:
        label = f"consistent_h{declaration.slug(h)}"
        assert decl["runs"][label] == {**decl["runs"]["consistent"], "kernel.h_factor": h}
    assert base.load(CASE)["kernel.h_factor"] == 1.3
    with pytest.raises(ValueError, match="^config waves.h_factors: "):
        declaration.load("workflow/studies/waves.yaml", config={"h_factors": [1, 1.3]})


def test_peak_parabola_is_numpy_polyfit_to_round_off():
    # The oracle: np.polyfit (an SVD of the scaled Vandermonde matrix). The closed form solves the
    # normal equations, whose condition number is the square of polyfit's; on the few nearly even
    # points around a peak (3 to 20, spacings 1e-4 to 0.1, jittered by 30 %) that is still ~1e3, so
    # the vertices agree to well under 1e-9 of a spacing (measured: 6e-13), far below the 1e-7
    # relative of the speeds' regression above.
    rng = np.random.default_rng(7)
    for _ in range(500):
        n, dx = int(rng.integers(3, 20)), 10 ** rng.uniform(-4, -1)
        u = (np.arange(n) - rng.integers(0, n)) * dx * (1 + 0.3 * rng.uniform(-1, 1, n))
        v = 0.01 * (1 - ((u - rng.uniform(-dx, dx)) / (n * dx)) ** 2) + 1e-6 * rng.normal(size=n)
        a, b = waves.parabola(u, v)
        A, B, _ = np.polyfit(u, v, 2)
        assert abs(-0.5 * b / a + 0.5 * B / A) < 1e-9 * dx
        assert abs(a - A) <= 1e-9 * abs(A)
    assert np.isnan(waves.parabola(np.zeros(3), np.ones(3))[0])  # no spread: no parabola
