"""The robustness of the declared studies (dustysph.studies.variations): a variation is the study's own
measurement with one choice changed, resolved against each run's case; what is not rerun says why."""

import json
import textwrap
from pathlib import Path

import pytest

from dustysph import paths
from dustysph.paths import CASES
from dustysph.studies import base, declaration, engine, scene, variations
from dustysph.workflow import check_cases, declarations, load_declaration

DUSTYBOX = str(CASES / "dustybox.yaml")
WAVE = str(CASES / "dustywave.yaml")


def test_scale_and_add_act_on_the_runs_resolved_value():
    over = variations.apply(DUSTYBOX, {"gas.n": 8, "domain.dim": 2},
                            {"gas.n": {"scale": 2}, "kernel.h_factor": {"add": 0.1}, "drag.order": "random"})
    assert over == {"gas.n": 16, "domain.dim": 2, "kernel.h_factor": pytest.approx(1.3), "drag.order": "random"}
    assert isinstance(over["gas.n"], int)
    # the case's own value when the run does not set it (dust.n = 16 in the case file)
    assert variations.apply(DUSTYBOX, {}, {"dust.n": {"scale": 0.5}})["dust.n"] == 8


def test_at_least_raises_a_smaller_value_and_keeps_a_larger_one():
    """{at_least: 10}: the 3D lattices of 8 per side grow to 10, the 2D ones of 16 stay (h = 2 dx needs
    the support 4 dx under half the box)."""
    wide = {"kernel.h_factor": {"replace": 2.0}, "gas.n": {"at_least": 10}, "dust.n": {"at_least": 10}}
    assert variations.apply(DUSTYBOX, {"gas.n": 8, "dust.n": 8, "domain.dim": 3}, wide) == {
        "gas.n": 10, "dust.n": 10, "domain.dim": 3, "kernel.h_factor": 2.0}
    kept = variations.apply(DUSTYBOX, {"gas.n": 16, "dust.n": 16, "domain.dim": 2}, wide)
    assert (kept["gas.n"], kept["dust.n"]) == (16, 16) and isinstance(kept["gas.n"], int)


def test_a_null_stays_null_so_one_dt_variation_serves_both_ways_of_setting_dt():
    dt_half = {"time.dt": {"scale": 0.5}, "time.courant": {"scale": 0.5}, "time.steps": {"scale": 2}}
    box = variations.apply(DUSTYBOX, {}, dt_half)    # time.dt = 0.025, t_end given
    assert box["time.dt"] == pytest.approx(0.0125) and box["time.courant"] is None and box["time.steps"] is None
    wave = variations.apply(WAVE, {}, dt_half)       # time.courant = 0.3
    assert wave["time.courant"] == pytest.approx(0.15) and wave["time.dt"] is None
    assert base.load(WAVE, wave).doc["time"]["courant"] == pytest.approx(0.15)


def test_a_run_keeps_its_own_choice_unless_the_variation_replaces_it():
    """A value leaves a key the run sets itself (its counterfactual) alone; ``{replace:}`` changes it
    (the falling layer's quasi-static start under start_710), and sets it where the run does not."""
    run = {"scene.start": "equilibrium", "scene.equilibrium_gas_velocity": "quasi_static"}
    layer = str(CASES / "sedimentation.yaml")
    kept = variations.apply(layer, run, {"scene.equilibrium_gas_velocity": "incompressible"})
    assert kept == run
    replaced = variations.apply(layer, run, {"scene.equilibrium_gas_velocity": {"replace": "incompressible"}})
    assert replaced == {"scene.start": "equilibrium", "scene.equilibrium_gas_velocity": "incompressible"}
    assert variations.apply(layer, {}, {"drag.order": {"replace": "random"}}) == {"drag.order": "random"}


@pytest.mark.parametrize("change, message", [
    ({"gas.n": {"scale": 1.3}}, "gas.n: scale 1.3 of 16 is not a whole number"),
    ({"drag.order": {"scale": 2}}, "drag.order: cannot vary 'gas_major', not a number"),
    ({"drag.nonsense": {"add": 1}}, "drag.nonsense: not a key of"),
])
def test_a_variation_that_cannot_apply_is_one_line_naming_the_key(change, message):
    with pytest.raises(variations.VariationError, match=message):
        variations.apply(DUSTYBOX, {}, change)


def test_a_variations_value_does_not_replace_a_value_the_run_sets_itself():
    """A run that fixes a choice (a counterfactual's pair order, the one-pair test's h) keeps it under a
    variation of that choice; relative changes still act on it."""
    over = variations.apply(DUSTYBOX, {"drag.order": "distance", "kernel.h_factor": 0.3},
                            {"drag.order": "random", "kernel.h_factor": {"add": 0.1}})
    assert over["drag.order"] == "distance" and over["kernel.h_factor"] == pytest.approx(0.4)
    assert variations.apply(DUSTYBOX, {}, {"drag.order": "random"})["drag.order"] == "random"


def _declaration(tmp_path, robustness: str, metrics: str = "decay_rate_over_continuum, summed_rate"):
    """A toy declaration, named relative to tmp_path (the working directory of these tests)."""
    path = Path("toy.yaml")
    path.write_text(textwrap.dedent(f"""\
        description: "a toy"
        case: {DUSTYBOX}
        runs:
          a: {{gas.n: 8, dust.n: 8, time.t_end: 0.1}}
          b: {{gas.n: 8, dust.n: 8, time.t_end: 0.1, drag.kernel: double_hump}}
        metrics: [{metrics}]
        report: [{{id: toy, title: Toy}}]
        """) + textwrap.dedent(robustness), encoding="utf-8")
    return path


@pytest.mark.parametrize("robustness, message", [
    ("robustness: {variations: {h: {kernel.h_factor: {add: 0.1}}}, runs: {h: [c]}}",
     "robustness.runs.h: 'c' matches none of its runs"),
    ("robustness: {variations: {h: {kernel.h_factor: {add: 0.1}}}, runs: {h: ['x*']}}",
     "robustness.runs.h: 'x\\*' matches none of its runs"),
    ("robustness: {variations: {h: {kernel.h_factor: {add: 0.1}}}, large_only: [g]}",
     "robustness.large_only: 'g' is not one of its variations"),
    ("robustness: {variations: [h]}", "a list of labels is for a study derived from others"),
    ("robustness: {variations: {h: {kernel.h_factor: {times: 2}}}}", "robustness.variations"),
])
def test_a_bad_robustness_block_is_refused_with_one_line(tmp_path, monkeypatch, robustness, message):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ValueError, match=message):
        load_declaration(_declaration(tmp_path, robustness))


def test_the_scene_study_reruns_each_run_and_says_why_where_it_does_not(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    decl = load_declaration(_declaration(tmp_path, """\
        robustness:
          variations:
            h_plus: {kernel.h_factor: {add: 0.1}}
            n_big: {gas.n: {scale: 2}, dust.n: {scale: 2}}
          runs: {h_plus: [a]}
          large_only: [n_big]
        """))
    measured = scene.measure(engine.Study(decl, tmp_path))
    part = engine.measure_under(decl, "h_plus", tmp_path)
    # run a: the same measurement at h = 1.3 dx (the summed rate depends on h: it moved)
    again = variations.apply(DUSTYBOX, decl["runs"]["a"], {"kernel.h_factor": {"add": 0.1}})
    case, setup, result = base.run(DUSTYBOX, again)
    assert part["toy.a__summed_rate@h_plus"] == case.scene.metrics(case, setup, result.frames)["summed_rate"]
    assert part["toy.a__summed_rate@h_plus"] != measured["a__summed_rate"]
    # run b is not rerun under h_plus: unmeasured, with the reason
    assert part["toy.b__summed_rate@h_plus"] is None
    assert "not rerun under $h/\\Delta x + 0.1$" in part["toy.b__summed_rate@h_plus__unmeasured"]  # its label
    part = engine.measure_under(decl, "n_big", tmp_path)
    assert part["toy.a__summed_rate@n_big"] is None
    assert "studies={large: true}" in part["toy.a__summed_rate@n_big__unmeasured"]


def test_every_declared_variation_resolves_for_every_run_it_reruns():
    """What `snakemake -n` checks (workflow.check_cases): each variation applied to each of its runs is a valid case."""
    assert check_cases(_workflow_config()) == ""
    with_robustness = [n for n, d in declarations().items() if "robustness" in d]
    assert {"dustybox", "dustywave_dims", "layer_2d", "two_streams_kernels", "dimensions", "remedies"} <= set(with_robustness)


def _workflow_config():
    import yaml

    config = {}
    for p in sorted((paths.ROOT / "workflow" / "config").glob("*.yaml")):
        config.update(yaml.safe_load(p.read_text(encoding="utf-8")))
    return config


def test_merge_writes_every_declared_name_and_the_labels(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    decl = load_declaration(_declaration(tmp_path, """\
        robustness:
          variations: {h_plus: {kernel.h_factor: {add: 0.1}}}
          runs: {h_plus: [a]}
          labels: {h_plus: "h/Δx+0.1"}
        """))
    out = tmp_path / "results"
    base.write_json(paths.robustness_part("toy", "h_plus", out), engine.measure_under(decl, "h_plus", out))
    engine.merge(decl, out)
    m = json.loads(paths.metrics_file("robustness_toy", out).read_text(encoding="utf-8"))
    names = {f"toy.{r}__{k}@h_plus" for r in ("a", "b") for k in decl["metrics"]}
    assert {k for k in m if not k.endswith("__unmeasured")} == names | {"variation_labels"}
    assert m["variation_labels"] == {"h_plus": "h/Δx+0.1"}
    assert m["toy.a__summed_rate@h_plus"] > 0 and m["toy.b__summed_rate@h_plus"] is None
    assert "not rerun under h/Δx+0.1" in m["toy.b__summed_rate@h_plus__unmeasured"]  # the declaration's label


def test_a_variation_naming_no_key_fails_the_dry_run_check(tmp_path, monkeypatch):
    """What `snakemake -n` prints for a misspelt key in a declaration's robustness block: one line."""
    import dustysph.workflow as wf

    monkeypatch.chdir(tmp_path)
    decl = load_declaration(_declaration(tmp_path, "robustness: {variations: {h: {kernel.h_factr: {add: 0.1}}}}"))
    monkeypatch.setattr(wf, "declarations", lambda config=None, folder=None: {"toy": decl})
    monkeypatch.chdir(paths.ROOT)  # the workflow's own cases are named relative to the project
    assert check_cases(_workflow_config()) == f"study toy.robustness.h.a: kernel.h_factr: not a key of {DUSTYBOX}"


def test_a_non_finite_number_under_a_variation_is_null_with_a_reason(tmp_path, monkeypatch):
    """As in the study's own metrics file (records.write_metrics): a variation's part holds JSON, so a
    NaN becomes null with the reason, and a list's NaN entries null (a fit the variation refuses)."""
    from types import SimpleNamespace

    from dustysph.studies import engine

    decl = {"name": "toy", "path": "toy.yaml", "case": WAVE, "runs": {}, "config": {}, "large": False,
            "measure": "toy", "inputs": [], "robustness": {"variations": {"v": {"drag.order": "random"}}}}
    toy = SimpleNamespace(metric_names=lambda d: {"a", "b", "c"},
                          measure=lambda study: {"a": float("nan"), "b": [1.0, float("nan")], "c": 2.0})
    monkeypatch.setattr(engine, "module", lambda d, role="measure": toy)
    part = engine.measure_under(decl, "v", tmp_path)
    assert part["toy.a@v"] is None and "nan" in part["toy.a@v__unmeasured"]
    assert part["toy.b@v"] == [1.0, None] and part["toy.c@v"] == 2.0
    base.write_json(tmp_path / "part.json", part)  # strict JSON: it would raise on a NaN


def test_split_k_reruns_k_variations_a_job_each_part_the_same_bytes(tmp_path, monkeypatch):
    """`split: 2`: the variations in jobs of two in the declared order (the last alone), each job one step
    sealed as robustness_<name>_<v1>__<v2>, writing each variation's part as its own job would have."""
    monkeypatch.chdir(tmp_path)
    block = """\
        robustness:
          split: {split}
          variations:
            h_plus: {{kernel.h_factor: {{add: 0.1}}}}
            h_minus: {{kernel.h_factor: {{add: -0.1}}}}
            k_half: {{drag.K: {{scale: 0.5}}}}
          runs: {{h_plus: [a], h_minus: [a], k_half: [a]}}
        """
    decl = load_declaration(_declaration(tmp_path, block.format(split=2)))
    assert declaration.jobs(decl) == [("h_plus", "h_minus"), ("k_half",)]
    assert declaration.job_step("toy", ("h_plus", "h_minus")) == "robustness_toy_h_plus__h_minus"
    one = load_declaration(_declaration(tmp_path, block.format(split="true")))
    assert declaration.jobs(one) == [("h_plus",), ("h_minus",), ("k_half",)]
    assert declaration.jobs(load_declaration(_declaration(tmp_path, block.format(split="false")))) is None
    with pytest.raises(ValueError, match="robustness"):
        load_declaration(_declaration(tmp_path, block.format(split=1)))  # 1 is `true`; 0 and 1 are refused
    grouped, single = tmp_path / "grouped", tmp_path / "single"
    assert engine.run_verb("vary", decl, grouped, "h_plus,h_minus") == 0
    for v in ("h_plus", "h_minus"):
        assert engine.run_verb("vary", one, single, v) == 0
        assert (paths.robustness_part("toy", v, grouped).read_bytes()
                == paths.robustness_part("toy", v, single).read_bytes())
    assert paths.digest_file("robustness_toy_h_plus__h_minus", grouped).is_file()
    assert not paths.robustness_part("toy", "k_half", grouped).exists()


def test_the_exact_references_are_recomputed_under_a_variation_only_for_the_runs_asked(tmp_path, monkeypatch):
    """robustness.references: the frozen exact solution of the dustybox (its scene's REFERENCES) under a
    variation only for the runs listed; the others' reference metrics unmeasured with the reason, their other
    metrics measured as before. The study itself measures every run's."""
    from dustysph.scenes import drag_only

    monkeypatch.chdir(tmp_path)
    decl = load_declaration(_declaration(tmp_path, """\
        robustness:
          variations: {h_plus: {kernel.h_factor: {add: 0.1}}}
          references: [a]
        """, metrics="decay_rate_over_continuum, frozen_max_deviation"))
    own = scene.measure(engine.Study(decl, tmp_path))
    assert all(isinstance(own[f"{r}__frozen_max_deviation"], float) for r in "ab")  # measured (a number)
    part = engine.measure_under(decl, "h_plus", tmp_path)
    assert isinstance(part["toy.a__frozen_max_deviation@h_plus"], float)
    assert part["toy.b__frozen_max_deviation@h_plus"] is None
    assert part["toy.b__frozen_max_deviation@h_plus__unmeasured"] == drag_only.NOT_ASKED
    everyone = load_declaration(_declaration(tmp_path, """\
        robustness:
          variations: {h_plus: {kernel.h_factor: {add: 0.1}}}
        """, metrics="decay_rate_over_continuum, frozen_max_deviation"))
    again = engine.measure_under(everyone, "h_plus", tmp_path)
    assert isinstance(again["toy.b__frozen_max_deviation@h_plus"], float)
    for k in ("a__decay_rate_over_continuum", "b__decay_rate_over_continuum", "a__frozen_max_deviation"):
        assert part[f"toy.{k}@h_plus"] == again[f"toy.{k}@h_plus"]  # the same numbers where measured
    with pytest.raises(ValueError, match="robustness.references: 'c' matches none of its runs"):
        load_declaration(_declaration(tmp_path, "robustness: {variations: {h: {kernel.h_factor: {add: 0.1}}}, "
                                                "references: [c]}"))
