"""The tools of the performance studies against independent computations.

* the exact solution of the frozen drag system (eigenmodes) against expm_multiply;
* the coupled schemes evaluated mode by mode against a sparse-LU backward Euler and a
  dense solve of the two-stage equations (4.2)-(4.3);
* the nearest-neighbour sweep factor against the library's sweep;
* the one-pair run against (4.4) and (4.6);
* order fitting, the economy knobs;
* a regression baseline of the infinite-drag reductions (headline numbers of the sweeps study).
"""


import numpy as np
import pytest
import scipy.linalg
import yaml

from dustysph import drag
from dustysph.paths import ROOT
from dustysph.studies import economy, frozen, stability, sweeps, work_precision
from dustysph.theory import drag as theory

CONFIG = yaml.safe_load((ROOT / "workflow" / "config" / "performance.yaml").read_text())["performance"]
STREAMS = ROOT / "cases" / "two_streams.yaml"


@pytest.fixture(scope="module")
def system():
    case = frozen.load(STREAMS, {"gas.n": 20, "dust.n": 20, "drag.K": 30.0, "gas.v0": 1.3, "dust.v0": 0.2})
    return frozen.freeze(case.scene.build(case))


def test_exact_solution_by_modes_equals_expm_multiply(system):
    A = drag.drag_matrix(system.pairs, system.s, system.m_g, system.m_d)
    v0 = system.stack(system.v_g0, system.v_d0)
    for t in (0.0, 0.003, 0.05):
        np.testing.assert_allclose(system.exact(t), theory.frozen_exact(A, v0, t), rtol=0, atol=1e-13)


def test_coupled_backward_euler_by_modes_equals_sparse_lu(system):
    dt, steps, sub = 0.01, 3, 2
    v_g, v_d = system.v_g0, system.v_d0
    want = [system.stack(v_g, v_d)]
    for _ in range(steps):
        v_g, v_d = drag.exact_be_substeps(system.pairs, system.s, system.m_g, system.m_d, v_g, v_d, dt, sub)
        want.append(system.stack(v_g, v_d))
    np.testing.assert_allclose(system.coupled("backward_euler", dt, steps, sub), np.array(want), rtol=0, atol=1e-13)


def test_coupled_two_stage_by_modes_equals_a_dense_solve_of_4_2_and_4_3(system):
    A = drag.drag_matrix(system.pairs, system.s, system.m_g, system.m_d).toarray()
    I = np.eye(A.shape[0])
    dt = 0.02
    D = 0.5 * dt
    y0 = system.stack(system.v_g0, system.v_d0)
    # (4.2): yt = y0 + D (0.6 f(yt) + 0.4 f(y0)); (4.3): y1 = 1.4 yt - 0.4 y0 + 0.6 D f(y1), f = -A y
    yt = scipy.linalg.solve(I + 0.6 * D * A, (I - 0.4 * D * A) @ y0)
    y1 = scipy.linalg.solve(I + 0.6 * D * A, 1.4 * yt - 0.4 * y0)
    np.testing.assert_allclose(system.coupled("two_stage", dt, 1, 1)[1], y1, rtol=0, atol=1e-13)


def test_nearest_neighbour_factor_equal_masses():
    assert sweeps.nearest_neighbour_factor(1.0, 1.0) == pytest.approx(-1.0 / 3.0, rel=1e-15)


def test_nearest_neighbour_factor_against_the_library_sweep_with_unequal_masses():
    cfg = CONFIG["sweeps"]
    case = frozen.load(cfg["case"], {**cfg["set"], "kernel.h_factor": 0.5, "dust.rho": 3.0, "drag.sweeps": 1,
                                     "drag.order": "gas_major"})
    setup = case.scene.build(case)
    g, d = setup.state.gas, setup.state.dust
    assert g.m[0] != d.m[0]
    v_g, v_d = setup.model.implicit_drag(g, d, g.v, d.v, setup.dt)
    measured = sweeps.velocity_difference(v_g, v_d, True) / sweeps.velocity_difference(g.v, d.v, True)
    assert measured == pytest.approx(sweeps.nearest_neighbour_factor(g.m[0], d.m[0]), rel=1e-8)


@pytest.mark.parametrize("b", [0.5, 2.0, 4.0, 10.0])
@pytest.mark.parametrize("scheme", ["two_stage", "backward_euler"])
def test_one_pair_run_follows_the_amplification_factor(b, scheme):
    rel, b_run, _ = stability.one_pair_ratio(CONFIG["stability"]["two_stage"], b, scheme)
    assert b_run == pytest.approx(b, rel=1e-12)
    g = theory.amplification_two_stage(b) if scheme == "two_stage" else theory.amplification_backward_euler(b)
    assert rel[1] / rel[0] == pytest.approx(float(g), abs=1e-13)


def test_fitted_order_recovers_a_power_law_and_skips_the_preasymptotic_range():
    dt = np.array([1e-1, 5e-2, 2.5e-2, 1.25e-2, 6.25e-3])
    err = 3.0 * dt**1.7
    assert work_precision.fitted_order(dt, err) == pytest.approx(1.7, abs=1e-12)
    assert np.isnan(work_precision.fitted_order(dt, err, b_max=dt * 1e3))  # no point with lambda dt <= 0.5


def test_economy_knobs_keep_the_end_time():
    case = frozen.load(STREAMS)
    over = economy.knob_overrides(case, 0.5, 4.0, 1)
    assert over["gas.n"] == case["gas.n"] // 2 and over["dust.n"] == case["dust.n"] // 2
    assert over["time.dt"] == 4.0 * case["time.dt"]
    assert over["time.steps"] * over["time.dt"] == pytest.approx(case["time.steps"] * case["time.dt"], rel=0.1)


def test_economy_check_fails_on_a_missing_run_and_on_nan():
    check = {"kind": "rel_diff", "a": "x", "reference": "default"}
    assert economy.evaluate(check, {}, {"x": 1.0}, None, 0.1) == (float("inf"), False)
    assert economy.evaluate(check, {"x": float("nan")}, {"x": 1.0}, None, 0.1)[1] is False
    assert economy.evaluate(check, {"x": 1.05}, {"x": 1.0}, None, 0.1)[1] is True


def test_infinite_drag_reductions_regression(num_regression):
    cfg = {**CONFIG["sweeps"], "sweeps": [1, 2], "random_seeds": [0, 1]}
    _, frame = sweeps.infinite_drag(cfg)
    frame = frame.sort_values(["coupling", "order", "seed", "sweeps"]).reset_index(drop=True)
    # residuals of a pure sweep: reproducible to round-off; K = 1e16 leaves < 1e-10 per pair
    num_regression.check({"residual_middle": frame["residual_middle"].to_numpy(),
                          "residual_all": frame["residual_all"].to_numpy()},
                         default_tolerance={"rtol": 1e-8, "atol": 1e-12})


def test_work_precision_steps_the_colour_order_and_times_the_whole_step(system, monkeypatch):
    import dustysph.model as model_module
    from dustysph.pairs import order_pairs

    # the paper's gas-major order, the colour order (issue 13) and the symmetric remedy (issue 14)
    assert {order for *_, order in work_precision.methods()} == {"gas_major", "colour", "symmetric"}
    case = frozen.load(STREAMS, {"gas.n": 20, "dust.n": 20, "drag.K": 30.0, "gas.v0": 1.3, "dust.v0": 0.2})
    setup = case.scene.build(case)
    searches = []
    search = model_module.cross_pairs
    monkeypatch.setattr(model_module, "cross_pairs", lambda *a, **k: searches.append(1) or search(*a, **k))
    dt, steps = 0.01, 3
    traj, seconds = work_precision.step_frozen(system, setup, "two_stage", 2, "colour", dt, steps)
    assert len(searches) == steps and seconds > 0  # every timed step searched its pairs
    # the colour order is the sequential sweep over the colour-ordered pairs (the Python oracle here)
    p = order_pairs(system.pairs, "colour")
    g, d = setup.state.gas, setup.state.dust
    s = drag.s_coefficients(p, 30.0, g.rhohat, d.rhohat, setup.model.h, 1, setup.model.drag.eta2, fast=False)
    v_g, v_d = system.v_g0, system.v_d0
    for k in range(steps):
        v_g, v_d = drag.pairwise_sweeps_python(p.i, p.j, p.dx, s, g.m, d.m, v_g, v_d, dt, 2, 1)
        np.testing.assert_allclose(traj[k + 1], system.stack(v_g, v_d), rtol=1e-13, atol=1e-14)
    gas_major, _ = work_precision.step_frozen(system, setup, "two_stage", 2, "gas_major", dt, steps)
    assert np.abs(gas_major - traj).max() > 1e-6  # a different sweep order: a different answer
