"""No silent wrong answers (issue 10, items 1, 2, 5, 8, 9): divergence is detected alike in every
stepper and at any velocity scale; unphysical states stop a run (exit 3) or are refused before it
(exit 2); degenerate setups are refused; the drag coefficient never raises; the periodic summed rate.

Each test drives the CLI or the runner with the input the issue reported, and states what happened
before the fix.
"""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from dustysph import drag, runner
from dustysph.config import load_case
from dustysph.paths import CASES
from dustysph.state import State

EXPLICIT_PC = {"drag.scheme": "explicit", "drag.K": 1000, "drag.sweeps": 1, "time.steps": 2,
               "integrator": "predictor_corrector"}


@pytest.fixture
def run_cli(cli_main):
    """(case name, --set dict, --out) -> (exit status, stderr)."""
    def run(case, sets, out):
        argv = ["run", str(CASES / f"{case}.yaml"), "--out", str(out), "--no-progress"]
        for k, v in sets.items():
            argv += ["--set", f"{k}={'' if v is None else v}"]
        rc, _, err = cli_main(argv)
        return rc, err

    return run


def summary(out):
    return json.loads((out / "summary.json").read_text())


# -- 1. the same divergence detection in every stepper, relative to the state's own scale -----------


def test_explicit_drag_in_the_predictor_corrector_diverges(tmp_path, run_cli):
    """The issue's run: exit 0 and diverged: false before, with a relative velocity of 117.6 (exact ~1e-5)."""
    rc, err = run_cli("two_streams", EXPLICIT_PC, tmp_path / "out")
    assert rc == 3, err
    s = summary(tmp_path / "out")
    assert s["stepper"] == "predictor_corrector"
    assert s["diverged"] is True and s["diverged_step"] == 1
    assert "kinetic energy grew" in s["divergence_reason"] and "drag update at step 1" in s["divergence_reason"]


@pytest.mark.parametrize("integrator", ["drag_only", "predictor_corrector"])
def test_divergence_is_the_same_at_any_velocity_scale(integrator):
    """Explicit drag at K dt = 3 on the streams, with the velocities multiplied by 1e-155 (the issue's
    tiny velocities), 1e-50, 1e-3 and 1.

    The drag system is linear, so while the positions hardly move the run is the same up to the scale:
    the same step must fail, by the same factor.  Before the fix the tiny run passed the energy check
    (its absolute 1e-300 floor) and was only caught a step later, by the runaway speed.
    """
    found = {}
    for scale in (1e-155, 1e-50, 1e-3, 1.0):
        case = load_case(CASES / "two_streams.yaml", {"drag.scheme": "explicit", "drag.K": 1000, "drag.sweeps": 1,
                                                      "integrator": integrator, "gas.v0": 1.5 * scale,
                                                      "dust.v0": 0.5 * scale})
        _, result = runner.simulate(case, progress=False)
        assert result.diverged and result.diverged_step == 1, (scale, result.reason)
        found[scale] = float(result.reason.split("factor ")[1].split()[0])
    assert found[1e-155] == found[1e-50]
    # at 1e-3 the positions move 4.5e-6 in a step, at 1 by 0.0045 (a tenth of a spacing): the pairs differ a little
    assert found[1e-3] == pytest.approx(found[1e-155], rel=1e-4)
    assert found[1.0] == pytest.approx(found[1e-155], rel=1e-2)


def test_energy_gain_is_scale_free():
    rng = np.random.default_rng(3)
    m_g, m_d = rng.random(7) + 0.5, rng.random(5) + 0.5
    v = [rng.standard_normal((n, 1)) for n in (7, 5, 7, 5)]
    base = drag.energy_gain(m_g, m_d, *v)
    for scale in (1e-160, 1e-100, 1e100, 1e150):
        assert drag.energy_gain(m_g, m_d, *(scale * x for x in v)) == pytest.approx(base, rel=1e-13)
    zero = [np.zeros((7, 1)), np.zeros((5, 1))]
    assert drag.energy_gain(m_g, m_d, *zero, *zero) == 0.0
    assert drag.energy_gain(m_g, m_d, *zero, v[2] * 1e-300, zero[1]) == np.inf  # drag cannot start a motion


def test_the_stable_runs_are_not_stopped():
    """The control: the paper's runs, every stepper, pass every check (the stepper-wide energy check too)."""
    for name in ("two_streams", "single_dust", "waves", "dustywave"):
        case = load_case(CASES / f"{name}.yaml", {"time.t_end": None, "time.steps": 40})
        _, result = runner.simulate(case, progress=False)
        assert not result.diverged, (name, result.reason)


# -- 2. unphysical states --------------------------------------------------------------------------


def test_a_case_implying_negative_masses_is_refused(tmp_path, run_cli):
    """The issue's falling layer of 2 dust particles in 1000 gas: exit 0 before, with 12 negative
    gas masses and theta_g = -14; now refused before anything runs, naming the key and the cause."""
    sets = {"gas.n": 1000, "dust.n": 2, "gas.theta": 0.5, "dust.theta": 0.5, "time.steps": 3, "time.t_end": None,
            "time.dt": 1e-5}
    rc, err = run_cli("sedimentation", sets, tmp_path / "out")
    assert rc == 2 and err.count("\n") == 1
    assert err.startswith("error: dust.theta: the initial state is unphysical: gas void fraction theta_g = -")
    assert "(12 gas particles)" in err
    assert "dust.n" in err
    assert not (tmp_path / "out").exists()


def test_a_negative_density_stops_the_run(tmp_path, run_cli):
    """The issue's wave of amplitude 40 c: rhohat = -6.7 after one step, and exit 0, before."""
    rc, err = run_cli("waves", {"scene.amplitude": 40}, tmp_path / "out")
    assert rc == 3, err
    s = summary(tmp_path / "out")
    assert s["diverged"] is True and s["diverged_step"] == 1 and s["steps_done"] == 0
    assert s["divergence_reason"].startswith("unphysical state at step 1: gas ")
    table = np.loadtxt(tmp_path / "out" / "particles.csv", delimiter=",", skiprows=1, usecols=(0, 7, 8))
    assert (table[:, 0] == 0).all() and (table[:, 1] > 0).all()  # only the initial, physical frame is kept


def _state_with(setup, **gas):
    return State(setup.state.gas.with_(**gas), setup.state.dust, 0.0, 1)


@pytest.mark.parametrize("field,value,ok", [
    ("theta", 0.0, False), ("theta", -1e-12, False), ("theta", 1.0, True), ("theta", 1.0 + 0.99e-3, True),
    ("theta", 1.0 + 1.01e-3, False), ("rhohat", 0.0, False), ("rhohat", 1e-300, True), ("m", -1.0, False),
    ("v", np.nan, False), ("x", np.inf, False),
])
def test_the_bounds_of_a_physical_state(field, value, ok):
    setup = runner.prepare(load_case(CASES / "two_streams.yaml"))
    arr = getattr(setup.state.gas, field).copy()
    arr[3] = value
    reason = runner.divergence(_state_with(setup, **{field: arr}), setup, 100.0, 1e-9)
    assert (reason == "") == ok, reason
    if not ok:
        assert "particle 3" in reason and "at step 1" in reason


def test_the_rate_form_overshoots_one_by_far_less_than_the_slack():
    """Why theta_g may exceed 1 by VOID_FRACTION_SLACK: (2.11) does not keep theta_g <= 1 exactly.

    The paper's falling layer overshoots 1, by 2e-8 over its 433 steps: the slack (1e-3) is 5e4 times that.
    """
    case = load_case(CASES / "sedimentation.yaml")
    _, result = runner.simulate(case, progress=False)
    assert not result.diverged, result.reason
    top = max(float(f.state.gas.theta.max()) for f in result.frames)
    assert 1.0 < top < 1.0 + 1e-3 * runner.VOID_FRACTION_SLACK


def test_the_documented_bounds_are_the_code_s():
    from dustysph import schema

    assert f"(0, {1 + runner.VOID_FRACTION_SLACK:g}]" in schema.BASE["properties"]["run"]["description"]


# -- 5. the drag coefficient never raises; coincident particles -------------------------------------


def test_coincident_particles_without_eta_are_refused(tmp_path, run_cli):
    """Before: a ZeroDivisionError from the compiled _s_compiled (a traceback), after the run began."""
    for fast in ("true", "false"):
        rc, err = run_cli("two_streams", {"layout.interleave": "coincident", "drag.eta2": 0, "run.fast": fast},
                          tmp_path / f"out{fast}")
        assert rc == 2 and err.startswith("error: drag.eta2: is 0 while gas particle 0 and dust particle 0 coincide")


def test_particles_meeting_during_a_run_stop_it_with_the_reason():
    """A pair that becomes coincident mid-run with eta2 = 0: exit 3 and why, never an exception."""
    case = load_case(CASES / "two_streams.yaml", {"drag.eta2": 0})
    setup = runner.prepare(case)
    dust = setup.state.dust
    x = dust.x.copy()
    x[4] = setup.state.gas.x[4] - 0.5 * setup.dt * dust.v[4]  # on gas particle 4 at the half step
    state = State(setup.state.gas.with_(v=np.zeros_like(setup.state.gas.v)), dust.with_(x=x))
    new, reason = runner.advance(replace(setup, state=state), state, 100.0, 1e-9)
    assert new is None
    assert reason.startswith("arithmetic failure at step 1: the drag coefficient (3.3) of gas particle 4 and dust "
                             "particle 4 is inf")


@pytest.mark.skipif(not drag.HAVE_NUMBA, reason="the compiled path needs numba")
def test_both_coefficient_paths_give_inf_for_a_zero_denominator():
    from dustysph.pairs import PairList

    pairs = PairList(np.array([0, 0]), np.array([0, 1]), np.array([[0.0], [0.01]]), np.array([0.0, 0.01]))
    ones = np.ones(2)
    fast = drag.s_coefficients(pairs, 1.0, ones, ones, 0.1, 1, 0.0, fast=True)
    slow = drag.s_coefficients(pairs, 1.0, ones, ones, 0.1, 1, 0.0, fast=False)
    assert fast[0] == slow[0] == np.inf
    assert fast[1] == pytest.approx(slow[1], rel=1e-14)


def test_run_fast_false_never_calls_the_compiled_coefficients(monkeypatch):
    """Before, Model.implicit_drag called s_coefficients without run.fast, so the compiled pass ran anyway."""
    def compiled(*args):
        raise AssertionError("the compiled s_aj ran with run.fast = false")

    monkeypatch.setattr(drag, "_s_compiled", compiled, raising=False)
    for name in ("two_streams", "single_dust"):
        case = load_case(CASES / f"{name}.yaml", {"run.fast": False, "time.steps": 2})
        setup, result = runner.simulate(case, progress=False)
        runner.summary(case, setup, result)  # the metrics too
        assert not result.diverged


def test_overflowing_drag_coefficients_are_refused(tmp_path, run_cli):
    rc, err = run_cli("two_streams", {"drag.K": 1e307}, tmp_path / "out")
    assert rc == 2 and err.startswith("error: drag.K: = 1e+307 makes the drag coefficients (3.3) overflow")


# -- 9. degenerate setups ---------------------------------------------------------------------------------


@pytest.mark.parametrize("case,sets,key,words", [
    ("single_dust", {"kernel.h_factor": 0.1}, "kernel.h_factor", "no gas-dust pair"),
    ("waves", {"kernel.h_factor": 0.4}, "kernel.h_factor", "no gas-gas pair"),
    ("two_streams", {"gas.n": 5, "dust.n": 5, "kernel.h_factor": 4}, "kernel.h_factor", "wider than the domain"),
    ("two_streams", {"domain.xmin": 1e15, "domain.xmax": 1e15 + 2.0}, "domain.xmax", "lose their precision"),
    ("two_streams", {"domain.xmin": -1e15 - 2.0, "domain.xmax": -1e15}, "domain.xmin", "lose their precision"),
])
def test_degenerate_setups_are_refused(case, sets, key, words, tmp_path, run_cli):
    """All of these ran before (a domain at 1e15 put 100 particles on 17 positions)."""
    rc, err = run_cli(case, sets, tmp_path / "out")
    assert rc == 2 and err.startswith(f"error: {key}: ") and words in err, err


def test_a_domain_far_from_zero_with_a_coarse_enough_spacing_runs(tmp_path, run_cli):
    """The control of the precision check: at 1e6 the spacing 0.04 is resolved to 3e-9 of itself."""
    rc, err = run_cli("two_streams", {"domain.xmin": 1e6 - 1.0, "domain.xmax": 1e6 + 1.0}, tmp_path / "o")
    assert rc == 0, err


# -- 8. the summed drag rate of a periodic domain ----------------------------------------------------------


def test_summed_rate_sees_the_periodic_images(tmp_path, run_cli):
    """The dust particle at the periodic boundary x0 = -1: 0.494 before (half its neighbours missed)."""
    rates = {}
    for name, sets in (("centre", {}), ("edge", {"domain.periodic": "true", "scene.x0": -1})):
        rc, err = run_cli("single_dust", sets, tmp_path / name)
        assert rc == 0, err
        rates[name] = summary(tmp_path / name)["figures_of_merit"]["summed_rate_over_continuum"]
    # both sit midway between two gas particles of the same lattice: the same sum, to round-off
    assert rates["edge"] == pytest.approx(rates["centre"], rel=1e-12)
    assert rates["edge"] == pytest.approx(0.9888, abs=1e-4)
