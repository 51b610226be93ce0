"""The lattice study's measurement functions (studies.lattice) on synthetic errors of known order and on
short runs, and its figure (plots.lattice)."""

import numpy as np
import pytest

from dustysph import glass
from dustysph.plots import lattice as lattice_figures
from dustysph.plots import style
from dustysph.studies import base
from dustysph.studies import lattice as study
from dustysph.studies import waves_linear as wl
from dustysph.studies.base import UNMEASURED

CASE = "cases/dustywave.yaml"


def test_convergence_recovers_known_orders():
    ns = [32, 64, 128, 256]
    e = [3.0 * n**-2.0 for n in ns]
    c = study.convergence(ns, e)
    assert c["slope"] == pytest.approx(-2.0, abs=1e-12)
    assert c["orders"] == pytest.approx([2.0, 2.0, 2.0], abs=1e-12)
    assert c["self_orders"] == pytest.approx([2.0, 2.0], abs=1e-12)
    # an error that stalls at 4 %: the slope tends to 0 while the quantity itself converges at order 1
    e = [0.04 + 0.5 / n for n in ns]
    c = study.convergence(ns, e)
    assert -0.35 < c["slope"] < 0.0 and c["orders"][-1] < 0.1
    assert c["self_orders"] == pytest.approx([1.0, 1.0], abs=1e-12)
    # unmeasured levels: None entries with a reason; a slope from what remains
    c = study.convergence(ns, [0.1, None, 0.025, 0.0125])
    assert c["orders"][0] is None and UNMEASURED in "".join(k for k in c if k.startswith("orders"))
    assert c["slope"] == pytest.approx(np.polyfit(np.log([32, 128, 256]), np.log([0.1, 0.025, 0.0125]), 1)[0])
    c = study.convergence([32, 64], [None, 0.1])
    assert c["slope"] is None and "two" in c["slope" + UNMEASURED]
    with pytest.raises(ValueError):
        study.convergence([64, 32], [0.1, 0.2])


def test_labels_round_trip_and_bad_labels_are_refused():
    assert study.label("d1case", 64, 1.2) == "d1case_n64_h1p2"
    assert study.parse_label("d2_axis_n16_h2p0") == ("d2_axis", 16, 2.0)
    assert study.series_key("d1case", 1.0) == "d1case_h1p0"
    for bad in ("d1case_64_h1p2", "n64_h1p2", "d1case_n64_h1.2"):
        with pytest.raises(ValueError, match="label"):
            study.parse_label(bad)


@pytest.fixture(scope="module")
def short_runs():
    runs = {}
    for h in (1.0, 1.3):
        for n in (16, 32):
            case, setup, res = base.run(CASE, {"gas.n": n, "dust.n": n, "kernel.h_factor": h, "drag.K": 1.0,
                                               "time.t_end": 0.5})
            runs[study.label("d1", n, h)] = (case, setup, res.frames, case.scene.metrics(case, setup, res.frames), 0.1)
    return runs


def test_the_study_writes_exactly_its_declared_names_and_the_model_explains_the_runs(short_runs):
    m = study.lattice_study_metrics(short_runs)
    names = {k for k in m if not k.endswith(UNMEASURED)}
    assert names == study.declared_names(short_runs)
    assert all(m[k[: -len(UNMEASURED)]] is None or isinstance(m[k[: -len(UNMEASURED)]], list)
               for k in m if k.endswith(UNMEASURED))
    # the run minus the operator's prediction is the time stepping's share: under 1 % of the
    # phase speed at 16 and 32 per wavelength (0.3 % measured at 32 with h = dx, first order in dt)
    for lab in short_runs:
        assert abs(m[f"{lab}__phase_speed_rel_error_residual"]) < 0.01
    assert m["d1_h1p0__levels"] == [16, 32]
    assert m["d1_h1p0__optical_crossing_n"] is None and "round-off" in m["d1_h1p0__optical_crossing_n" + UNMEASURED]
    assert 100 < m["d1_h1p3__optical_crossing_n"] < 300      # 165 per wavelength at h = 1.3 dx
    assert m["d1_h1p3__gas_sound_speed_error"] == pytest.approx(wl.lattice_sound_speed_ratio(1.3) - 1.0, abs=1e-5)


def test_a_glass_run_gets_the_drag_sum_instead_of_the_lattice_model(tmp_path):
    g = glass.relax(12, 1.2, seed=0)
    f = tmp_path / "g.glass"
    glass.write_glass(f, g)
    case, setup, res = base.run(CASE, {"domain.dim": 2, "gas.n": 12, "dust.n": 12, "kernel.h_factor": 1.2,
                                       "layout.kind": "glass", "layout.interleave": "coincident",
                                       "layout.glass_file": str(f), "time.t_end": 0.05})
    runs = {"g2_n12_h1p2": study.Run(case, setup, res.frames, case.scene.metrics(case, setup, res.frames))}
    m = study.lattice_study_metrics(runs)
    assert {k for k in m if not k.endswith(UNMEASURED)} == study.declared_names(runs)
    assert m["g2_n12_h1p2__phase_speed_rel_error_model"] is None
    assert "glass" in m["g2_n12_h1p2__phase_speed_rel_error_model" + UNMEASURED]
    # the coincident partner carries no drag: the sum falls short of 1 by about dx^2 W(0) = 0.32
    # at h = 1.2 dx (the rest of the neighbourhood, disordered, within 10 % of its continuum share)
    assert 0.6 < m["g2_n12_h1p2__drag_sum"] < 0.75
    assert not any(k.endswith("__seconds") for k in m)  # a wall time is no metric: the bytes would differ


def test_the_pulse_through_the_lattice_operator_is_the_solvers_linearisation():
    # The 1D pulse (cases/waves.yaml) evolved by theory.lattice against waves_linear's finite-difference
    # operator of the solver's rates: the same gas velocities to 1e-6 of the pulse amplitude.
    case = base.load("cases/waves.yaml", {"kernel.h_factor": 1.3, "gas.n": 50, "dust.n": 50, "scene.width": 5.0})
    setup = case.scene.build(case)
    times = [0.0, 0.3, 0.6]
    v = study.lattice_linear_pulse(case, setup, times)
    s0 = setup.state
    ref = wl.sph_linear_evolution(setup, s0.gas.v[:, 0], s0.dust.v[:, 0], times)
    assert np.abs(v - ref).max() < 1e-6 * case["scene.amplitude"]


def test_the_convergence_figure_is_drawn_from_metrics(short_runs, tmp_path):
    m = study.lattice_study_metrics(short_runs)
    path = tmp_path / "lattice_d1.svg"
    style.save_figure(lattice_figures.convergence_figure(m, "d1", title="1D"), path)
    assert path.exists() and path.with_suffix(".csv").exists()
    csv = path.with_suffix(".csv").read_text()
    assert "slope" in csv  # the legend's series names carry the slopes
    with pytest.raises(ValueError, match="no levels"):
        lattice_figures.convergence_figure(m, "nothing")
