"""Divergence: every scheme can be driven past its stability limit; the run stops
at the first failing step, exits 3 and records it; the workflow keeps the run.

How each scheme is driven past its limit:

* ``explicit``: drag alone on the two streams at K = 1000, dt = 0.003, so
  K dt = 3 is six times the explicit limit 0.5 (SPEC.md, test 2).  The
  kinetic-energy check of the drag update (drag must dissipate) catches it at
  step 1, in either stepper.
* ``backward_euler``, ``two_stage``, ``exact_be``, ``exact``: under drag alone
  they are unconditionally stable - every update is dissipative, the kinetic
  energy never grows whatever K dt (tested below on random configurations, up
  to K dt = 10^6), so drag alone cannot drive them past a limit.  What limits
  a full run is the Courant condition of the explicit pressure step of the
  section-6 predictor-corrector, dt < ~h/c.  The wave case (periodic, with a
  pulse) at dt = 10 h/c diverges with every scheme: the gas void fraction
  leaves (0, 1] within a few steps (the unphysical-state check catches it
  before the speeds run away).  The drag
  is weakened there to K = 1: at the case's K = 500 the heavy dust (rho_d =
  100) is locked to the gas, and exact_be and exact then damp the pressure
  instability (they stay bounded at dt = 10 h/c), while the pairwise schemes
  still diverge - a difference worth knowing, not a way to drive a scheme
  past its limit.

A diverged run is data: exit 3 with its outputs written, so a workflow's rule that accepts exit 3
keeps it (tested in test_hardening_atomic.py::test_kill_a_workflow_midway_then_rerun); the suite's
studies, which run in process, record it as a metric (tests/test_two_streams.py).
"""

from __future__ import annotations

import json
import numpy as np
import pandas as pd
import pytest
from hypothesis import given
from hypothesis import strategies as st

from dustysph import cli, drag
from dustysph.config import load_case
from dustysph.paths import CASES
from dustysph.pairs import ORDERS, order_pairs
from dustysph.runner import advance, prepare, simulate
from test_hardening_invariants import EPS, SETTINGS, abs_momentum, configs

# scheme -> (case, --set overrides that drive it past its limit, the check expected to fire)
BEYOND_COURANT = ("waves", {"time.courant": 10.0, "time.t_end": None, "time.steps": 30, "drag.K": 1.0},
                  "unphysical state")
UNSTABLE = {
    "explicit": ("two_streams", {"drag.K": 1000}, "kinetic energy grew"),
    "backward_euler": BEYOND_COURANT,
    "two_stage": BEYOND_COURANT,
    "exponential": BEYOND_COURANT,
    "exact_be": BEYOND_COURANT,
    "exact": BEYOND_COURANT,
}


def test_every_scheme_has_an_unstable_setting():
    assert set(UNSTABLE) == set(drag.SCHEMES), "add how to drive the new scheme past its stability limit"


def sets(scheme):
    _, overrides, _ = UNSTABLE[scheme]
    return {"drag.scheme": scheme, **overrides}


@pytest.mark.parametrize("scheme", drag.SCHEMES)
def test_diverged_run_exits_3_and_records_the_first_failing_step(scheme, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    case_path = CASES / f"{UNSTABLE[scheme][0]}.yaml"
    argv = ["run", str(case_path), "--out", "out", "--no-progress"]
    for k, v in sets(scheme).items():
        argv += ["--set", f"{k}={'' if v is None else v}"]
    rc = cli.main(argv)
    err = capsys.readouterr().err
    assert rc == 3, err
    assert "Traceback" not in err and "diverged:" in err
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["diverged"] is True
    n = summary["diverged_step"]
    assert isinstance(n, int) and 1 <= n <= summary["steps"]
    assert UNSTABLE[scheme][2] in summary["divergence_reason"]
    assert f"at step {n}" in summary["divergence_reason"]
    assert summary["steps_done"] == n - 1

    # The frames stop at the last good step, and they are finite.
    table = pd.read_csv(tmp_path / "out" / "particles.csv")
    assert table["step"].max() == n - 1
    assert np.isfinite(table[["x", "v", "rhohat", "theta"]].to_numpy()).all()

    # "First": replaying the steps, every step before n passes the checks and step n fails.
    case = load_case(case_path, sets(scheme))
    setup = prepare(case)
    state = setup.state
    for k in range(1, n + 1):
        new, reason = advance(setup, state, case["run.runaway_factor"], case["run.energy_rtol"])
        assert bool(reason) == (k == n), f"step {k}: {reason!r}"
        state = new


@pytest.mark.parametrize("scheme", [s for s in drag.SCHEMES if s != "explicit"])
def test_implicit_schemes_survive_the_setting_that_breaks_explicit(scheme):
    """The control of the explicit case: drag alone at K dt = 3 is no problem for the implicit schemes."""
    case = load_case(CASES / "two_streams.yaml", {"drag.scheme": scheme, **UNSTABLE["explicit"][1]})
    _, result = simulate(case, progress=False)
    assert not result.diverged, result.reason


@pytest.mark.parametrize("scheme", [s for s in drag.SCHEMES if UNSTABLE[s] is BEYOND_COURANT])
def test_the_same_run_within_the_courant_limit_stays_bounded(scheme):
    """The control of BEYOND_COURANT: the same 30 steps at dt = 0.3 h/c (the case's own) do not diverge."""
    case = load_case(CASES / "waves.yaml", {**sets(scheme), "time.courant": 0.3})
    _, result = simulate(case, progress=False)
    assert not result.diverged, result.reason


@pytest.mark.parametrize("scheme", [s for s in drag.SCHEMES if s != "explicit"])
@SETTINGS
@given(cfg=configs(max_kdt=6.0), order=st.sampled_from(ORDERS))
def test_implicit_drag_never_adds_kinetic_energy(scheme, cfg, order):
    """The evidence for unconditional stability under drag alone, up to K = 10^6 (K dt up to 10^6)."""
    if scheme == "exact" and cfg.norm_dtA() > 1e4:  # expm_multiply's cost grows with ||dt A||
        cfg.dt *= 1e4 / cfg.norm_dtA()
    pairs = order_pairs(cfg.pairs, order, seed=5)
    v_g, v_d = cfg.update(scheme, pairs)

    def ke(vg, vd):
        return 0.5 * float((cfg.m_g * (vg**2).sum(1)).sum() + (cfg.m_d * (vd**2).sum(1)).sum())

    ke0, ke1 = ke(cfg.v_g, cfg.v_d), ke(v_g, v_d)
    scale = max(abs_momentum(cfg.m_g, cfg.v_g, cfg.m_d, cfg.v_d), abs_momentum(cfg.m_g, v_g, cfg.m_d, v_d))
    vmax = max(np.abs(cfg.v_g).max(), np.abs(cfg.v_d).max())
    assert ke1 <= ke0 + 8 * EPS * cfg.work(scheme) * scale * vmax


def test_explicit_drag_adds_kinetic_energy_beyond_its_limit():
    """The contrast: forward Euler on the streams at K dt = 3 multiplies the energy (see UNSTABLE)."""
    case = load_case(CASES / "two_streams.yaml", {"drag.scheme": "explicit", "drag.K": 1000, "time.steps": 1,
                                                  "run.energy_rtol": 1e300})
    _, result = simulate(case, progress=False)
    ke = [f.state.kinetic_energy() for f in result.frames]
    assert ke[-1] > 10 * ke[0]


# A workflow keeping a diverged run (a rule that accepts exit 3) is tested in
# test_hardening_atomic.py::test_kill_a_workflow_midway_then_rerun, whose tiny workflow asks
# its rule run_case for a diverging variant beside the long run it kills.
