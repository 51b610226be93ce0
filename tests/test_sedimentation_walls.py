"""Rigid walls (walls.MirrorWalls) and the hydrostatic atmosphere of the falling-layer test.

The walls must hold an isothermal atmosphere (7.8) in equilibrium: with no dust,
an atmosphere set up at rest stays at rest for the duration of the test.
"""

from pathlib import Path

import numpy as np
import pytest

from dustysph.config import CaseError, apply_override, read_case_file, validate
from dustysph.runner import simulate
from dustysph.state import Phase
from dustysph.walls import MirrorWalls

CASE = Path(__file__).resolve().parents[1] / "cases" / "sedimentation.yaml"


def load(**overrides):
    doc = read_case_file(CASE)
    for k, v in overrides.items():
        apply_override(doc, f"{k}={v}")
    return validate(doc, str(CASE))


def residual_acceleration(case):
    setup = case.scene.build(case)
    r = setup.model.explicit_rates(setup.state)
    return r.a_g[:, 0] + setup.model.gravity[0], setup


def kernel_smoothing_bias(g, c, h):
    """Pressure acceleration minus g for the exact (7.8) on a uniform lattice with h = 2 dp.

    The cubic spline is the cubic B-spline of knot spacing h, so on a lattice of spacing h/2 its
    sums are exact quadratures and the SPH gradient of e^{-lambda x} is the kernel-smoothed one:
    the kernel's Fourier transform at i lambda, (sinh(u)/u)^4 with u = lambda h / 2, times the
    exact gradient.  Nothing else should remain, the walls included.
    """
    u = g / c**2 * h / 2.0
    return g * ((np.sinh(u) / u) ** 4 - 1.0)


def test_hydrostatic_walls_leave_only_the_kernel_smoothing_bias():
    case = load(**{"dust.n": 0})
    res, setup = residual_acceleration(case)
    bias = kernel_smoothing_bias(case["gravity.g"], case["gas.c"], setup.model.h)
    # bias = 6.7e-6 for the paper's parameters; round-off on sums of c^2/rhohat ~ 100 is ~1e-12
    assert np.abs(res - bias).max() < 1e-9


def test_plain_mirror_does_not_hold_the_atmosphere():
    """A plain mirror makes the pressure even about the wall: the first particle is not held up."""
    res, _ = residual_acceleration(load(**{"dust.n": 0, "scene.wall_ghosts": "mirror"}))
    assert res[0] < -1.0 and res[-1] < -1.0  # a sizeable fraction of g = 10, pulling down at both walls


def test_atmosphere_at_rest_stays_at_rest():
    case = load(**{"dust.n": 0})
    setup, result = simulate(case, progress=False)
    assert not result.diverged
    vmax = max(np.abs(f.state.gas.v).max() for f in result.frames)
    t_end = result.frames[-1].t
    assert t_end == pytest.approx(0.433)
    # The only force left is the smoothing bias a = 6.7e-6 (test above): it cannot drive more than
    # a t_end = 2.9e-6.  Measured: 3.1e-7.
    bound = kernel_smoothing_bias(case["gravity.g"], case["gas.c"], setup.model.h) * t_end
    assert vmax < bound


def test_ghosts_mirror_positions_and_continue_the_pressure():
    lam, lo, hi, radius = 0.1, 0.0, 1.0, 0.04
    x = np.array([0.01, 0.03, 0.5, 0.97, 0.995])
    gas = Phase(x=x[:, None], v=np.array([[1.0], [2.0], [3.0], [4.0], [5.0]]), m=np.full(5, 0.01),
                rhohat=np.exp(-lam * x), theta=np.array([1.0, 0.9, 1.0, 0.8, 1.0]))
    walls = MirrorWalls(lo, hi, radius, lam)
    gh = walls.ghosts(gas)
    assert np.allclose(gh.x[:, 0], [-0.01, -0.03, 1.03, 1.005])
    assert np.allclose(gh.v[:, 0], [-1.0, -2.0, -4.0, -5.0])
    assert np.allclose(gh.theta, [1.0, 0.9, 0.8, 1.0])
    P = gas.rhohat / gas.theta
    P_gh = gh.rhohat / gh.theta
    d = np.array([0.01, 0.03, 0.03, 0.005])
    assert np.allclose(P_gh, P[[0, 1, 3, 4]] * np.exp(lam * d * np.array([2, 2, -2, -2])), rtol=1e-14)
    assert np.allclose(gh.m / gh.rhohat, gas.m[[0, 1, 3, 4]] / gas.rhohat[[0, 1, 3, 4]], rtol=1e-14)
    full, n_real = walls.extend(gas)
    assert n_real == 5 and full.n == 9


def test_enforce_reflects_and_records_the_impulse():
    walls = MirrorWalls(0.0, 1.0, 0.04)
    p = Phase(x=np.array([[-0.01], [0.5], [1.02]]), v=np.array([[-2.0], [1.0], [3.0]]), m=np.array([1.0, 1.0, 2.0]),
              rhohat=np.ones(3), theta=np.ones(3))
    q = walls.enforce(p)
    assert np.allclose(q.x[:, 0], [0.01, 0.5, 0.98])
    assert np.allclose(q.v[:, 0], [2.0, 1.0, -3.0])
    assert walls.counters["reflection_impulse"] == pytest.approx(1.0 * 4.0 + 2.0 * -6.0)
    assert walls.counters["reflections"] == 2


@pytest.mark.parametrize("key,value", [("domain.periodic", "true"), ("physics.walls", "false"),
                                       ("scene.layer_top", "1.5"), ("physics.pressure", "false")])
def test_bad_setups_name_the_key(key, value):
    with pytest.raises(CaseError) as err:
        load(**{key: value})
    assert err.value.key.split(".")[0] in (key.split(".")[0], "scene", "physics")


def test_the_walls_study_reads_each_run_s_figures_of_merit(tmp_path):
    """The walls' study (dustysph.studies.sedimentation_walls) through the engine, its runs cut to 20 steps:
    the residual acceleration it reports is the hydrostatic walls' kernel-smoothing bias, the plain mirror's
    an unbalanced pull, and the largest speed is the scene's, over c."""
    import json

    from dustysph.studies import declaration, engine

    decl = declaration.load(Path(__file__).resolve().parents[1] / "workflow" / "studies" / "sedimentation_walls.yaml")
    decl = {**decl, "runs": {k: {**decl["runs"][k], "time.t_end": 0.02} for k in ("hydrostatic", "mirror")}}
    engine.measure(decl, tmp_path)
    m = json.loads((tmp_path / "metrics" / "sedimentation_walls.json").read_text())
    case = load(**decl["runs"]["hydrostatic"])
    res, setup = residual_acceleration(case)
    assert m["hydrostatic_residual_acceleration_max"] == float(np.abs(res).max())
    bias = kernel_smoothing_bias(case["gravity.g"], case["gas.c"], setup.model.h)
    assert abs(m["hydrostatic_residual_acceleration_max"] - bias) < 1e-9
    assert m["mirror_residual_acceleration_max"] > 1.0
    assert m["v_max_over_c"] == m["hydrostatic_v_max"] / case["gas.c"] and m["hydrostatic_diverged"] == 0
    assert m["t_end"] == pytest.approx(0.02)
