"""The two streams (Figs 1 and 2) as a declared study: its runs, its config, its measurement and figures."""

from pathlib import Path

import pandas as pd
import pytest
import yaml

from dustysph import paths
from dustysph import workflow as wf
from dustysph.paths import CASES
from dustysph.plots import style
from dustysph.plots import two_streams as plots
from dustysph.studies import base, declaration, engine, two_streams
from dustysph.studies.engine import Study

ROOT = Path(__file__).resolve().parents[1]
DECLARATION = ROOT / "workflow" / "studies" / "two_streams.yaml"


def workflow_config() -> dict:
    config = {}
    for path in sorted((ROOT / "workflow" / "config").glob("*.yaml")):
        config.update(yaml.safe_load(path.read_text(encoding="utf-8")))
    return config


def test_the_runs_are_the_declarations_grids_over_the_configs_K():
    runs = declaration.load(DECLARATION)["runs"]
    assert sorted(runs) == sorted([f"K{K}_{s}" for K in (10, 1000) for s in ("backward_euler", "two_stage", "exact")]
                                  + [f"K{K}_{s}_cf" for K in (10, 1000) for s in ("backward_euler", "two_stage")]
                                  + ["K1000_explicit"])
    assert runs["K1000_explicit"] == {"drag.scheme": "explicit", "drag.sweeps": 1, "drag.K": 1000}
    assert runs["K10_two_stage_cf"] == {"drag.order": "distance", "drag.K": 10, "drag.scheme": "two_stage"}
    more = declaration.load(DECLARATION, config={"K": [10, 100, 1000]})["runs"]
    assert {r for r in more if r.startswith("K100_")} == {"K100_backward_euler", "K100_two_stage", "K100_exact",
                                                         "K100_backward_euler_cf", "K100_two_stage_cf"}
    assert two_streams.metric_names(declaration.load(DECLARATION, config={"K": [10, 100, 1000]})) > \
        {"K100_lambda_max", "K100_two_stage_err_vs_exact_cf"}


def test_the_counterfactual_keeps_its_pair_order_under_every_pair_order_variation(tmp_path):
    decl = declaration.load(DECLARATION)
    case = decl["case"]
    for variation, order in (("order_random", "random"), ("order_dust_major", "dust_major")):
        study = Study(decl, tmp_path, variation)
        assert study.overrides(case, decl["runs"]["K10_backward_euler_cf"])["drag.order"] == "distance"
        assert study.overrides(case, decl["runs"]["K10_backward_euler"])["drag.order"] == order
    assert Study(decl, tmp_path, "dt_half").overrides(case, decl["runs"]["K10_two_stage_cf"]) == \
        {"drag.order": "distance", "drag.K": 10, "drag.scheme": "two_stage", "time.dt": 0.0015, "time.steps": 30}


@pytest.mark.parametrize("config, message", [
    ({"two_streams": {"K": ["ten"]}}, "config two_streams.K[0]: 'ten' is not of type 'number'"),
    ({"two_streams": {"K": [10, 100]}}, "config two_streams.K: [10, 100] must contain 1000"),  # Fig. 2 and the claims
    ({"two_streams": {"K": [10, -1, 1000]}}, "config two_streams.K[1]: -1 is less than or equal to the minimum of 0"),
    ({"two_streams": {"explicit_K": [10]}}, "config two_streams.explicit_K: [10] must contain 1000"),
    ({"two_streams": {"k": [10]}}, "config two_streams: Additional properties are not allowed ('k' was unexpected)"),
    ({"drag": {"two_streams": {"K": [10, 100, 1000]}}}, "config drag: not a study (the studies: "),  # the old name
])
def test_a_bad_config_is_one_line_naming_the_key(config, message):
    # what the Snakefile prints after 'error: ' (workflow/rules/config.smk)
    assert wf.check_cases({**workflow_config(), **config}).startswith(message)


@pytest.fixture(scope="module")
def measured(tmp_path_factory):
    """The study measured as the workflow does (about 3 s: eleven runs of 100 particles, 15 steps)."""
    out = tmp_path_factory.mktemp("two_streams")
    decl = declaration.load(DECLARATION)
    engine.measure(decl, out)
    return decl, out


def test_the_study_writes_its_metrics_and_tables(measured):
    decl, out = measured
    m = base.read_json(paths.metrics_file("two_streams", out))
    assert set(k for k in m if not k.endswith(base.UNMEASURED)) == two_streams.metric_names(decl)
    assert m["K_values"] == [10.0, 1000.0] and m["counterfactual"] == "drag.order = distance"
    # explicit Euler at K dt = 3, six times its limit: the kinetic-energy check stops it at step 1
    assert m["K1000_explicit_diverged"] == 1.0 and m["K1000_explicit_diverged_step"] == 1
    table = pd.read_csv(paths.table_file("two_streams_K", out))
    assert table["K"].tolist() == [10.0, 1000.0]
    frames = pd.read_csv(paths.table_file("two_streams_frames", out))
    n = base.load(CASES / "two_streams.yaml").doc["gas"]["n"] + base.load(CASES / "two_streams.yaml").doc["dust"]["n"]
    for (K, scheme, step), rows in frames.groupby(["K", "scheme", "step"]):
        assert len(rows) == n and rows["t"].iloc[0] == pytest.approx(step * 0.003)
    assert sorted(set(frames["step"])) == list(two_streams.FRAMES)
    assert sorted(set(zip(frames["K"], frames["scheme"]))) == [(K, s) for K in (10.0, 1000.0)
                                                               for s in ("backward_euler", "two_stage")]


def test_the_figures_draw_the_snapshots_of_their_K(measured):
    decl, out = measured
    inputs = style.Inputs(decl, out)
    frames = inputs.table("two_streams_frames")
    for name, K in (("two_streams_K10", 10.0), ("two_streams_K1000", 1000.0)):
        fig = plots.figure(name, inputs)
        titles = [ax.get_title() for ax in fig.axes]
        assert titles == [f"{s}, step {n}" for s in ("BE", "two-stage") for n in two_streams.FRAMES]
        # the first panel's gas points are the BE run's gas particles after step 1 at this K
        gas = frames[(frames["K"] == K) & (frames["scheme"] == "backward_euler") & (frames["step"] == 1)
                     & (frames["phase"] == "gas")]
        assert list(fig.axes[0].get_lines()[0].get_ydata()) == gas["v"].tolist()
    style.save_figure(fig, paths.figure_file(name, out))  # at print size, or it refuses (one: they share a layout)
    with pytest.raises(ValueError, match="two_streams_K7: the study wrote no snapshots"):
        plots.figure("two_streams_K7", inputs)
