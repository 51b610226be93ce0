"""Bounded cost (issue 10, item 4): the frozen exact solution is chosen by size, so it never hangs or
overflows at any stiffness; what cannot be bounded is refused before the run (and ``check`` says so);
the limits bound the estimated computing time as well as memory.

No test here measures time (speed is the benchmark's business): they check which method is used,
what the estimate refuses, and the answers.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import scipy.sparse.linalg as spla

from dustysph import drag, runner
from dustysph.config import Limits, load_case
from dustysph.paths import CASES

STREAMS = CASES / "two_streams.yaml"


@pytest.fixture
def bounded_expm(monkeypatch):
    """expm_multiply may only be called where its cost is bounded (||A t||_1 <= drag.EXPM_NORM_MAX).

    Before the fix the metrics called it at K = 1e7 with ||A t|| ~ 1e9 (which runs for hours) and at
    K = 1e300 (which raised OverflowError).
    """
    real = spla.expm_multiply
    calls = []

    def guarded(A, v, *args, **kwargs):
        norm = float(abs(A).sum(axis=0).max())
        calls.append(norm)
        assert norm <= drag.EXPM_NORM_MAX, f"expm_multiply called with ||A t||_1 = {norm:.3g}"
        return real(A, v, *args, **kwargs)

    monkeypatch.setattr(spla, "expm_multiply", guarded)
    return calls


@pytest.mark.parametrize("K", [1e7, 1e300])
def test_stiff_frozen_solution_is_exact_and_bounded(K, tmp_path, cli_main, bounded_expm, monkeypatch):
    monkeypatch.chdir(tmp_path)
    rc, _, err = cli_main(["run", str(STREAMS), "--out", "out", "--no-progress", "--set", f"drag.K={K}",
                           "--references"])
    assert rc == 0, err
    fom = json.loads((tmp_path / "out" / "summary.json").read_text())["figures_of_merit"]
    # At K t >= 1e7 * 0.003 every relative motion has decayed: the exact solution is the centre of mass.
    for key in ("v_gas_frozen", "v_dust_frozen"):
        assert fom[key][0] == pytest.approx(1.5 if "gas" in key else 0.5, abs=1e-14)
        np.testing.assert_allclose(fom[key][1:], fom["v_centre_of_mass"], rtol=0, atol=1e-12)


def test_a_large_stiff_system_is_unmeasured_not_hung(bounded_expm):
    """4000 unknowns at K = 1e7: too large for the dense path, too stiff for expm_multiply: null, with why."""
    case = load_case(STREAMS, {"gas.n": 2000, "dust.n": 2000, "drag.K": 1e7, "time.steps": 2})
    setup, result = runner.simulate(case, progress=False)
    fom = runner.summary(case, setup, result, references=True)["figures_of_merit"]
    assert all(v is None for v in fom["v_gas_frozen"] + fom["v_dust_frozen"])  # JSON null
    assert "exceeds" in fom["v_gas_frozen__unmeasured"] and "||A t||_1" in fom["v_gas_frozen__unmeasured"]
    assert np.isfinite(fom["v_gas_interior"]).all()  # the run itself is measured


def test_frozen_trajectory_agrees_with_expm_multiply():
    """The dense modal path against scipy's expm_multiply where the latter is cheap."""
    case = load_case(STREAMS, {"gas.n": 30, "dust.n": 30, "drag.K": 30.0})
    setup = runner.prepare(case)
    from dustysph.scenes.drag_only import frozen_matrix

    st = setup.state
    A = frozen_matrix(setup, st)
    mass = np.concatenate([st.gas.m, st.dust.m])
    v0 = np.concatenate([st.gas.v, st.dust.v]).ravel()
    times = np.array([0.0, 0.003, 0.01, 0.045])
    traj = drag.frozen_trajectory(A, mass, v0, times)
    for k, t in enumerate(times):
        np.testing.assert_allclose(traj[k], spla.expm_multiply(-t * A, v0), rtol=0, atol=1e-13)


def test_frozen_exact_refuses_unbounded_cost():
    case = load_case(STREAMS, {"gas.n": 2000, "dust.n": 2000, "drag.K": 1e7})
    setup = runner.prepare(case)
    from dustysph.scenes.drag_only import frozen_matrix

    A = frozen_matrix(setup, setup.state)
    with pytest.raises(drag.TooCostly, match="exceeds"):
        drag.frozen_exact(A, np.ones(A.shape[0]), 0.003)


# -- what check and run refuse before computing -----------------------------------------------------


CHECKS = [
    # the exact scheme beyond the dense size and far into the stiff range: expm_multiply every step
    ({"gas.n": 2000, "dust.n": 2000, "drag.scheme": "exact", "drag.K": 1e5}, [], "drag.scheme", "||A dt||_1"),
    # 3000 unknowns by the dense path take seconds a step: a million steps is weeks
    ({"gas.n": 1500, "dust.n": 1500, "drag.scheme": "exact", "time.steps": 1000000, "output.every": 1000000}, [],
     "drag.scheme", "estimated"),
    # a million cheap steps, with a small time limit
    ({"time.steps": 1000000, "output.every": 1000000}, ["--max-seconds", "10"], "time.steps", "estimated"),
]


@pytest.mark.parametrize("sets,flags,key,words", CHECKS, ids=["exact-stiff", "exact-dense-long", "long-cheap"])
@pytest.mark.parametrize("command", ["check", "run"])
def test_check_refuses_what_run_refuses(command, sets, flags, key, words, tmp_path, cli_main, monkeypatch):
    """Before the fix `check` accepted all three, and `run` started them (and hung)."""
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(runner, "simulate", lambda *a, **k: pytest.fail("simulate() was called"))
    argv = [command, str(STREAMS), *flags] + [a for k, v in sets.items() for a in ("--set", f"{k}={v}")]
    if command == "run":
        argv += ["--out", "out", "--no-progress"]
    rc, out, err = cli_main(argv)
    assert rc == 2 and out == "" and err.startswith(f"error: {key}: ") and words in err, err
    assert list(tmp_path.iterdir()) == []


def test_check_reports_the_estimate_and_accepts_the_same_case_with_a_larger_limit(cli_main):
    sets = ["--set", "time.steps=1000000", "--set", "output.every=1000000"]
    rc, out, err = cli_main(["check", str(STREAMS), *sets, "--max-seconds", "100000"])
    assert rc == 0, err
    seconds = float(out.split("about ")[1].split(" s")[0])
    assert 10 < seconds < 100000


def test_the_estimate_grows_with_the_work():
    """The cost model is monotone in what costs: steps, particles, and the exact scheme's k^3."""
    def estimate(sets):
        case = load_case(STREAMS, sets)
        setup = runner.prepare(case)
        return runner.check_setup(case, setup)

    base = estimate({})
    assert 1.8 * base < estimate({"time.steps": 30}) <= 2 * base  # twice the steps, the same post-processing
    assert estimate({"gas.n": 5000, "dust.n": 5000}) > 5 * base
    assert estimate({"drag.scheme": "exact"}) > 1.5 * base
    big_exact = estimate({"drag.scheme": "exact", "gas.n": 1500, "dust.n": 1500})
    assert big_exact > 20 * estimate({"drag.scheme": "exact", "gas.n": 500, "dust.n": 500})


def test_the_time_limit_is_a_limit_like_the_others(monkeypatch):
    assert Limits().seconds == 600
    monkeypatch.setenv("DUSTYSPH_MAX_SECONDS", "7")
    assert Limits.from_env().seconds == 7
    assert Limits.from_env(seconds=9).seconds == 9
