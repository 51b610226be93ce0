"""The falling dust layer (scenes.sedimentation): its theory helpers, the momentum budget, and a
regression on the terminal relative velocity."""

from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid

from dustysph.config import apply_override, read_case_file, validate
from dustysph.runner import simulate
from dustysph.scenes import sedimentation as scene
from dustysph.theory import sedimentation as theory

CASE = Path(__file__).resolve().parents[1] / "cases" / "sedimentation.yaml"
G, C, K, RHO_D = 10.0, 10.0, 10.0, 1000.0
LAM = G / C**2


def load(**overrides):
    doc = read_case_file(CASE)
    for k, v in overrides.items():
        apply_override(doc, f"{k}={v}")
    return validate(doc, str(CASE))


def top_hat(x, lo=0.6, hi=0.8, theta_d=0.001):
    return np.where((x >= lo) & (x <= hi), theta_d * RHO_D, 0.0)


def test_equilibrium_density_without_dust_is_7_8():
    x = np.linspace(0.0, 1.0, 4001)
    mass = float(theory.hydrostatic_column_mass(1.0, G, C))
    rho = scene.equilibrium_gas_density(x, np.ones_like(x), np.zeros_like(x), LAM, mass)
    assert np.allclose(rho, theory.hydrostatic_gas_density(x, G, C), rtol=1e-7)  # trapezoid error ~ (dx lam)^2


def test_equilibrium_density_solves_7_7_and_keeps_the_mass():
    x = np.linspace(0.0, 1.0, 20001)
    rhohat_d = top_hat(x)
    theta_g = 1.0 - rhohat_d / RHO_D
    rho = scene.equilibrium_gas_density(x, theta_g, rhohat_d, LAM, 0.95)
    assert np.trapezoid(theta_g * rho, x) == pytest.approx(0.95, rel=1e-12)
    # c^2 rho(x) = c^2 rho(0) - g int (rhohat_g + rhohat_d): the integral form of (7.7)
    P = C**2 * rho
    rhs = P[0] - G * cumulative_trapezoid(theta_g * rho + rhohat_d, x, initial=0.0)
    assert np.abs(P - rhs).max() < 1e-6 * P[0]
    # the jump of the gradient across the layer is the dust's weight: rho_d theta_d g / c^2 = 0.1
    inside = (x > 0.65) & (x < 0.75)
    grad = np.gradient(rho, x)
    assert np.allclose(grad[inside], theory.terminal_gas_density_gradient(0.001, G, C, RHO_D, rho[inside]),
                       rtol=1e-6)


def test_quasi_static_flux_is_7_10_for_an_incompressible_gas():
    """As c -> infinity (lambda -> 0) the flux is F = -(rho_g/rho_d) J_d, i.e. v_g = theta_d DeltaV (7.10)."""
    x = np.linspace(0.0, 1.0, 4001)
    rhohat_d = scene.smoothed(x, 0.6 + (np.arange(25) + 0.5) * 0.008, np.full(25, 0.008), 0.02)
    theta_g = 1.0 - rhohat_d / RHO_D
    dv = 1.0
    v_d = -theta_g * dv  # (7.11) with DeltaV held at 1
    F, _ = scene.quasi_static_gas_flux(x, theta_g, np.ones_like(x), rhohat_d * v_d, RHO_D, 0.0)
    v_g = F / theta_g
    assert np.allclose(v_g, (1.0 - theta_g) * dv, atol=1e-6)  # second-order gradient of a smooth field


def test_quasi_static_flux_closes_at_both_walls_and_is_of_order_g_M_V_over_c2():
    x = np.linspace(0.0, 1.0, 8001)
    rhohat_d = top_hat(x)
    theta_g = 1.0 - rhohat_d / RHO_D
    rho = scene.equilibrium_gas_density(x, theta_g, rhohat_d, LAM, 0.95)
    F, r0 = scene.quasi_static_gas_flux(x, theta_g, rho, -1.0 * rhohat_d, RHO_D, LAM)
    assert F[0] == 0.0 and abs(F[-1]) < 1e-12
    assert r0 > 0.0  # a falling layer compresses the gas at the bottom wall
    scale = LAM * 0.2 * 1.0  # g M_d V / c^2 with M_d = 0.2, V = 1
    assert 0.2 * scale < np.abs(F).max() < 2.0 * scale


def test_equilibrium_start_carries_the_dust_weight():
    """The equilibrium start puts the gas in (7.7): the initial pressure acceleration balances gravity
    outside the layer and carries the dust's weight through the drag inside it."""
    case = load(**{"scene.start": "equilibrium"})
    setup = case.scene.build(case)
    s = setup.state
    assert np.allclose(s.dust.v[:, 0], theory.terminal_dust_velocity(0.001, G, RHO_D, 0.93, K), rtol=2e-3)
    x = s.gas.x[:, 0]
    outside = (x > 0.05) & (x < 0.5)
    r = setup.model.explicit_rates(s)
    # outside the layer the gas is hydrostatic to the kernel-smoothing bias (~1e-5 g)
    assert np.abs(r.a_g[outside, 0] - G).max() < 1e-3 * G


def test_momentum_budget_closes():
    """Change in total momentum = gravity impulse + wall impulse: drag and the gas-dust pressure forces
    are pairwise, so round-off is all that may remain."""
    case = load(**{"time.t_end": 0.06})
    setup, result = simulate(case, progress=False)
    b = scene.momentum_budget(setup, result.frames)
    assert abs(b["gravity_impulse"]) > 0.5 and abs(b["wall_impulse"]) > 0.5
    assert abs(b["momentum_budget_residual"]) < 1e-12 * abs(b["gravity_impulse"])


@pytest.fixture(scope="module")
def default_run():
    case = load()
    setup, result = simulate(case, progress=False)
    return case, setup, result


def test_terminal_relative_velocity_regression(default_run, num_regression):
    case, setup, result = default_run
    m = scene.layer_state(case, setup, result.frames[-1].state)
    # Deterministic run: the tolerances allow for platform round-off only (a chaotic
    # pressureless dust column amplifies it, so not machine precision).
    num_regression.check(
        {"delta_v_interior": m["delta_v_interior"], "v_dust_interior": m["v_dust_interior"],
         "v_gas_layer": m["v_gas_layer"], "dust_bottom": m["dust_bottom"], "dust_top": m["dust_top"]},
        default_tolerance={"rtol": 1e-6, "atol": 1e-9},
    )


def test_terminal_relative_velocity_against_7_6(default_run):
    """Physics check beside the regression: at t = 0.433 from rest the interior DeltaV is (7.6) times
    the relaxation 1 - e^{-t/tau} = 0.987 times the r^2/(r^2 + eta^2) bias 1/<S> = 1.068 of the
    paper's eta^2 = 0.001 h^2, i.e. 1.054 (7.6), within the 3 % scatter the dust-density noise gives."""
    case, setup, result = default_run
    m = scene.layer_state(case, setup, result.frames[-1].state)
    expected = m["delta_v_theory_interior"] * (1.0 - np.exp(-0.433 / 0.1)) * 1.068
    assert m["delta_v_interior"] == pytest.approx(expected, rel=0.03)


# -- the layer study (dustysph.studies.sedimentation) through the engine -------------------------------------

ROOT = Path(__file__).resolve().parents[1]
SHORT = {"time.t_end": 0.02, "scene.gradient_time": 0.01}  # 20 steps: the study's plumbing, not its physics


def short_layer(runs=("rest", "rest_eta_small", "equilibrium", "equilibrium_eta_small", "equilibrium_quasi_static")):
    """The layer's declaration with its runs cut to t = 0.02 (the figures' snapshots inside it)."""
    from dustysph.studies import declaration

    decl = declaration.load(ROOT / "workflow" / "studies" / "sedimentation.yaml")
    return {**decl, "config": {**decl["config"], "times": [0.01, 0.015, 0.02]},
            "runs": {k: {**decl["runs"][k], **SHORT} for k in runs}}


def test_the_layer_study_sets_the_scene_s_figures_of_merit_side_by_side(tmp_path):
    """Each run's numbers are the scene's figures of merit of that run (under the study's names), the
    kinematic theories' table starts from the top hat, and every declared name is written."""
    import json

    from dustysph.studies import engine

    decl = short_layer()
    engine.measure(decl, tmp_path)  # checks the names written against metric_names(decl)
    m = json.loads((tmp_path / "metrics" / "sedimentation.json").read_text())
    case = load(**{**decl["runs"]["rest_eta_small"]})
    setup, result = simulate(case, progress=False)
    ls = scene.layer_state(case, setup, result.frames[-1].state)
    assert m["rest_eta_small_delta_v"] == ls["delta_v_interior"]
    assert m["rest_eta_small_v_gas_710"] == ls["v_gas_theory_layer"]
    assert m["rest_eta_small_rear"] == result.frames[-1].state.dust.x[:, 0].max()
    assert m["rest_eta_small_eta2"] == 1e-6 and m["rest_eta2"] == 0.001
    assert m["eta_bias_sph_small"] == scene.eta_bias(case, setup)
    assert m["rest_eta_small_grad_time"] == pytest.approx(0.01, abs=1e-12)
    # at t = 0 both theories are the top hat: one mass quantile per dust particle, the first at
    # 0.6 + 0.2 * 0.5/25 (the edges 0.6 and 0.8 fall on cell boundaries, so the cell averages are exact)
    kynch = np.genfromtxt(tmp_path / "tables" / "sedimentation_kynch.csv", delimiter=",", names=True)
    assert kynch["t_kinematic"][0] == 0.0
    assert kynch["front_constant_dv"][0] == pytest.approx(0.604, abs=1e-12)
    assert kynch["front_constant_k"][0] == pytest.approx(0.604, abs=1e-12)
    assert kynch["rear_constant_k"][0] == pytest.approx(0.796, abs=1e-12)


def test_the_figures_snapshot_must_be_the_time_the_gradient_is_measured_at(tmp_path):
    """Fig. 7 draws the snapshot at config times[0] with the slopes measured at scene.gradient_time."""
    from dustysph.studies import engine
    from dustysph.studies import sedimentation as study

    decl = short_layer(("rest",))
    decl["runs"]["rest"]["scene.gradient_time"] = 0.012
    with pytest.raises(ValueError, match=r"config times\[0\] = 0.01 is Fig. 7's snapshot, but run rest"):
        study.measure(engine.Study(decl, tmp_path))


def test_start_710_replaces_the_quasi_static_run_s_gas_velocity(tmp_path):
    """Under start_710 the quasi-static run starts with the (7.10) gas velocity instead (``{replace:}``): it is
    then the equilibrium run; the runs it does not rerun are unmeasured, with the reason."""
    from dustysph.studies import engine

    decl = short_layer()
    part = engine.measure_under(decl, "start_710", tmp_path)
    own = engine.Study(decl, tmp_path)
    equilibrium = own.runs["equilibrium"].metrics
    assert part["sedimentation.equilibrium_quasi_static_v_gas_layer@start_710"] == equilibrium["v_gas_layer"]
    assert part["sedimentation.equilibrium_quasi_static_delta_v@start_710"] == equilibrium["delta_v_interior"]
    assert own.runs["equilibrium_quasi_static"].metrics["v_gas_layer"] != equilibrium["v_gas_layer"]
    assert part["sedimentation.rest_delta_v@start_710"] is None
    assert part["sedimentation.rest_delta_v@start_710__unmeasured"] == \
        "not rerun under equilibrium start with the (7.10) gas velocity"  # the variation by its label
