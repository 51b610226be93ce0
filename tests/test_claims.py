"""Claims file: schema, verdict logic, metric references, CSV and CLI."""

import copy
import csv
import json
import math
from pathlib import Path

import pytest
import yaml

from dustysph import claims as cl

FIXTURE = Path(__file__).parent / "data" / "report"

ROW = {
    "id": "wave-speed",
    "section": "waves",
    "statement": "The wave speed approaches the infinite-drag limit.",
    "paper": {"value": 0.712, "text": "SPH 0.712"},
    "reference": "theory",
    "theory": "waves.c_theory",
    "ours": "waves.c_ours",
    "compare": "abs",
    "tolerance": 0.01,
    "tolerance_why": "Finite K and h/dx give about 1 %.",
    "checked_in": "tests/test_waves.py::test_speed",
    "robustness": {"none": "a closed form"},
}


def write_claims(tmp_path, rows):
    path = tmp_path / "claims.yaml"
    path.write_text(yaml.safe_dump(rows, allow_unicode=True), encoding="utf-8")
    return path


def judge(metrics, **changes):
    row = {**copy.deepcopy(ROW), **changes}
    return cl.evaluate_claim(row, metrics)


# ---------------------------------------------------------------- schema

def test_fixture_loads_and_gives_every_verdict():
    results = cl.evaluate(cl.load_claims(FIXTURE / "claims.yaml"), FIXTURE / "metrics")
    verdicts = {r.id: r.verdict for r in results}
    assert verdicts == {
        "table1-two-stage-k0p1": "reproduced",
        "table1-two-stage-vs-exact": "reproduced",
        "table1-backward-euler-k0p1": "explained",
        "waves-speed-stated": "reproduced",
        "waves-speed-paper": "explained",
        "layer-relative-velocity": "reproduced",
        "layer-rear-kink": "not reproduced",
    }


@pytest.mark.parametrize("where, key, shown", [
    ((), "tolerence", "'tolerence'"),
    (("paper",), "page", "'paper.page'"),
])
def test_unknown_key_is_an_error_naming_row_and_key(tmp_path, where, key, shown):
    row = copy.deepcopy(ROW)
    target = row
    for k in where:
        target = target[k]
    target[key] = 1
    with pytest.raises(cl.ClaimsError) as e:
        cl.load_claims(write_claims(tmp_path, [row]))
    message = str(e.value)
    assert "claim 'wave-speed'" in message and f"unknown key {shown}" in message
    assert "\n" not in message


def test_unknown_key_in_counterfactual(tmp_path):
    row = {**ROW, "counterfactual": {"choice": "x", "ours": "waves.alt", "because": 2}}
    with pytest.raises(cl.ClaimsError, match=r"claim 'wave-speed': unknown key 'counterfactual.because'"):
        cl.load_claims(write_claims(tmp_path, [row]))


def test_the_old_explanation_key_is_gone(tmp_path):
    row = {**ROW, "explanation": {"statement": "x", "metric": "waves.alt", "expect": 1.0}}
    with pytest.raises(cl.ClaimsError, match=r"unknown key 'explanation'"):
        cl.load_claims(write_claims(tmp_path, [row]))


@pytest.mark.parametrize("key", ["id", "section", "statement", "paper", "reference", "ours",
                                 "compare", "tolerance", "tolerance_why", "checked_in"])
def test_missing_field_is_an_error(tmp_path, key):
    row = {k: v for k, v in ROW.items() if k != key}
    with pytest.raises(cl.ClaimsError, match=f"missing key '{key}'"):
        cl.load_claims(write_claims(tmp_path, [row]))


@pytest.mark.parametrize("changes, match", [
    ({"compare": "ratio"}, "key 'compare'"),
    ({"tolerance": -1}, "key 'tolerance'"),
    ({"ours": "no_dot_here"}, "key 'ours'"),
    ({"reference": "paper", "paper": {"value": None, "text": "Fig. 6"}}, "needs a number in 'paper.value'"),
    ({"theory": None}, "key 'theory'"),
    ({"reference": "zero"}, "key 'theory' needs reference 'theory'"),
    ({"reference": "threshold"}, "reference 'threshold' and key 'threshold' go together"),
    ({"model": {"name": "m", "statement": "s", "predicts": "waves.alt", "tolerance": 0.1}},
     "'tolerance_why' is a dependency of 'tolerance'"),
])
def test_invalid_values_are_errors(tmp_path, changes, match):
    row = {**ROW, **changes}
    with pytest.raises(cl.ClaimsError, match=match):
        cl.load_claims(write_claims(tmp_path, [row]))


def test_reference_theory_needs_theory(tmp_path):
    row = {k: v for k, v in ROW.items() if k != "theory"}
    with pytest.raises(cl.ClaimsError, match="reference 'theory' needs key 'theory'"):
        cl.load_claims(write_claims(tmp_path, [row]))


def test_claims_directory_is_read_in_name_order(tmp_path):
    (tmp_path / "b.yaml").write_text(yaml.safe_dump([{**ROW, "id": "first"}]), encoding="utf-8")
    (tmp_path / "a.yaml").write_text(yaml.safe_dump([{**ROW, "id": "second"}]), encoding="utf-8")
    assert [r["id"] for r in cl.load_claims(tmp_path)] == ["second", "first"]
    (tmp_path / "c.yaml").write_text(yaml.safe_dump([{**ROW, "id": "first"}]), encoding="utf-8")
    with pytest.raises(cl.ClaimsError, match="c.yaml: claim 'first': duplicate id"):
        cl.load_claims(tmp_path)


def test_duplicate_id_and_bad_yaml(tmp_path):
    with pytest.raises(cl.ClaimsError, match="claim 'wave-speed': duplicate id"):
        cl.load_claims(write_claims(tmp_path, [ROW, copy.deepcopy(ROW)]))  # no YAML aliases
    bad = tmp_path / "bad.yaml"
    bad.write_text("- id: [unclosed\n", encoding="utf-8")
    with pytest.raises(cl.ClaimsError, match="invalid YAML at line"):
        cl.load_claims(bad)


def test_claims_files_are_read_strictly(tmp_path):
    """The case files' strict reader: a duplicate key (which plain YAML lets the last one win) fails."""
    text = yaml.safe_dump([ROW], allow_unicode=True)
    path = tmp_path / "dup.yaml"
    path.write_text(text.replace("  tolerance:", "  tolerance: 99\n  tolerance:", 1), encoding="utf-8")
    with pytest.raises(cl.ClaimsError, match=r"dup.yaml: invalid YAML at key '0.tolerance': duplicate key"):
        cl.load_claims(path)
    path.write_text("- &row " + text[2:], encoding="utf-8")
    with pytest.raises(cl.ClaimsError, match="anchors are not allowed"):
        cl.load_claims(path)


# ---------------------------------------------------------------- verdicts

METRICS = {"waves": {"c_theory": 1.0, "c_ours": 1.008, "alt": 0.7115, "ok": True, "list": [0.5, 1.5],
                     "model": 1.0075, "model_far": 1.05, "gone": None,
                     "gone__unmeasured": "the fit refused: too few frames"}}
COUNTERFACTUAL = {"choice": "θ_g = 0.99", "ours": "waves.alt"}
MODEL = {"name": "linear model", "statement": "The model predicts ours.", "predicts": "waves.model"}


@pytest.mark.parametrize("compare, tolerance, ours, verdict", [
    ("abs", 0.01, "waves.c_ours", "reproduced"),       # |1.008 - 1| = 0.008
    ("abs", 0.005, "waves.c_ours", "not reproduced"),
    ("rel", 0.01, "waves.c_ours", "reproduced"),       # 0.008 / 1
    ("rel", 0.5, "waves.list[0]", "reproduced"),       # |0.5 - 1| / 1 = 0.5, at the edge
    ("rel", 0.49, "waves.list[0]", "not reproduced"),
    ("at_least", 0.0, "waves.list[1]", "reproduced"),  # 1.5 >= 1
    ("at_least", 0.4, "waves.list[0]", "not reproduced"),  # 0.5 falls 0.5 short of 1
    ("at_most", 0.0, "waves.list[0]", "reproduced"),
    ("at_most", 0.4, "waves.list[1]", "not reproduced"),
])
def test_verdict_without_evidence(compare, tolerance, ours, verdict):
    r = judge(METRICS, compare=compare, tolerance=tolerance, ours=ours)
    assert r.verdict == verdict and r.note == "" and r.counterfactual == r.model == ""
    assert r.robustness == "not applicable: a closed form" and r.robust is None and r.convergence == ""


def test_rel_error_divides_by_the_reference():
    metrics = {"waves": {"c_theory": 4.0, "c_ours": 4.2}}
    assert math.isclose(judge(metrics, compare="rel").error, 0.05)
    assert math.isclose(judge(metrics, compare="abs").error, 0.2)


def test_tolerance_boundary_survives_decimal_rounding():
    metrics = {"waves": {"c_theory": 0.401, "c_ours": 0.4025}}  # 0.4025 - 0.401 = 0.0015000000000000013
    assert judge(metrics, tolerance=0.0015).verdict == "reproduced"
    assert judge(metrics, tolerance=0.00149).verdict == "not reproduced"


def test_reference_paper_uses_paper_value():
    r = judge(METRICS, reference="paper", ours="waves.alt", tolerance=0.001)
    assert r.verdict == "reproduced" and math.isclose(r.error, 0.0005)
    assert r.theory is None and r.paper_value == 0.712


def test_zero_and_threshold_references_are_not_computed():
    row = {k: v for k, v in ROW.items() if k != "theory"}
    r = judge(METRICS, **{**row, "reference": "zero", "ours": "waves.list[0]", "tolerance": 0.5})
    assert r.verdict == "reproduced" and r.theory is None and r.target == 0.0 and r.error == 0.5
    r = cl.evaluate_claim({**row, "reference": "threshold", "threshold": 1.0, "compare": "at_least",
                           "tolerance": 0.0, "ours": "waves.c_ours"}, METRICS)
    assert r.verdict == "reproduced" and r.target == 1.0


@pytest.mark.parametrize("tolerance, counterfactual, model, verdict", [
    (0.001, COUNTERFACTUAL, None, "explained"),            # |0.7115 - 1| fails, but the cf must recover 1.0 ...
    (0.01, None, None, "reproduced"),                      # within tolerance: evidence not needed
    (0.005, None, MODEL, "refuted"),                       # model predicts 1.0075 within 0.005 of ours 1.008
    (0.005, None, {**MODEL, "predicts": "waves.model_far"}, "not reproduced"),  # the model misses ours
    (0.005, None, {**MODEL, "predicts": "waves.c_theory"}, "not reproduced"),   # agrees with the reference
])
def test_the_ladder(tolerance, counterfactual, model, verdict):
    extra = {"ours": "waves.c_ours", "tolerance": tolerance}
    if counterfactual:
        extra["counterfactual"] = {**counterfactual, "ours": "waves.c_theory"}  # recovers the reference exactly
    if model:
        extra["model"] = model
    r = judge(METRICS, **extra)
    assert r.verdict == verdict
    if counterfactual:
        assert r.counterfactual.startswith("θ_g = 0.99: 1") and "within" in r.counterfactual
    if model:
        assert r.model.startswith("linear model: ")


def test_a_counterfactual_that_misses_explains_nothing():
    r = judge(METRICS, tolerance=0.001, counterfactual=COUNTERFACTUAL)  # 0.7115 is not 1.0
    assert r.verdict == "not reproduced" and "outside" in r.counterfactual


def test_an_unmeasured_metric_is_not_reproduced_with_its_reason():
    r = judge(METRICS, ours="waves.gone")
    assert r.verdict == "not reproduced" and r.ours is None and r.error is None
    assert "waves.gone unmeasured: the fit refused: too few frames" in r.note


def test_a_null_without_reason_is_an_error():
    with pytest.raises(cl.MetricError, match="null without a reason"):
        judge({"waves": {**METRICS["waves"], "gone__unmeasured": ""}}, ours="waves.gone")


ROBUST = {"waves.c_ours@order_random": 1.002, "waves.c_theory@order_random": 1.0,
          "waves.c_ours@dt_half": 1.02, "waves.c_theory@dt_half": 1.0,
          "waves.c_ours@dt_quarter": 1.0, "waves.c_theory@dt_quarter": 1.0,
          "variation_labels": {"order_random": "order=random", "dt_half": "dt/2"}}


def test_robustness_judges_every_variation_with_the_ladder():
    metrics = {**METRICS, "robust": ROBUST}
    r = judge(metrics, robustness={"from": "robust", "variations": ["order_random", "dt_half"]})
    assert r.verdict == "reproduced"
    assert r.robustness == "order=random: reproduced; dt/2: not reproduced" and r.robust is False
    r = judge(metrics, robustness={"from": "robust", "variations": ["order_random"]})
    assert r.robust is True


def test_observed_convergence_order_from_three_levels():
    metrics = {**METRICS, "robust": ROBUST}
    # ours 1.008, 1.02, 1.0: differences -0.012 and 0.02 change sign
    r = judge(metrics, robustness={"from": "robust", "variations": ["dt_half"],
                                   "convergence": {"dt": ["base", "dt_half", "dt_quarter"]}})
    assert r.convergence.startswith("dt: ") and "differences change sign" in r.convergence
    assert cl._order([1.0, 0.5, 0.25]) == "1.00" and cl._order([1.0, 0.25, 0.0625]) == "2.00"
    assert cl._order([1.0, None, 0.5]) == "unmeasured"


def test_fixed_references_are_taken_as_they_are_under_a_variation():
    """A closed-form theory value the variations do not change is listed in ``fixed``: read unvaried."""
    metrics = {**METRICS, "robust": {k: v for k, v in ROBUST.items() if "c_theory" not in k}}
    with pytest.raises(cl.MetricError, match="c_theory@order_random"):
        judge(metrics, robustness={"from": "robust", "variations": ["order_random"]})
    r = judge(metrics, robustness={"from": "robust", "variations": ["order_random"], "fixed": ["theory"]})
    assert r.robustness == "order=random: reproduced" and r.robust is True


def test_two_levels_give_the_change_on_refining():
    assert cl._order([1.0, 1.0]) == "no change on refining"
    assert cl._order([2.0, 2.01]) == "change 0.0100 on refining, 0.005 relative"
    assert cl._order([0.0, 0.5]) == "change 0.500 on refining" and cl._order([None, 0.5]) == "unmeasured"
    metrics = {**METRICS, "robust": ROBUST}
    r = judge(metrics, robustness={"from": "robust", "variations": ["dt_half"], "convergence": {"N": ["base", "dt_half"]}})
    assert r.convergence == "N: change 0.0120 on refining, 0.012 relative"  # ours 1.008, then 1.02


def test_every_row_states_its_robustness(tmp_path):
    """A row without ``robustness`` is refused: a verdict must say how robust it is, or why nothing varies."""
    row = {k: v for k, v in ROW.items() if k != "robustness"}
    with pytest.raises(cl.ClaimsError, match="claim 'wave-speed': missing key 'robustness'"):
        cl.load_claims(write_claims(tmp_path, [row]))
    with pytest.raises(cl.ClaimsError, match="wave-speed"):  # neither form: variations and a reason at once
        cl.load_claims(write_claims(tmp_path, [{**row, "robustness": {"none": "x", "from": "r", "variations": ["a"]}}]))
    results = cl.evaluate(cl.load_claims(write_claims(tmp_path, [ROW])), {"waves": {"c_theory": 1.0, "c_ours": 1.0}})
    out = tmp_path / "claims.csv"
    cl.write_claims_csv(results, out)
    row_out = next(csv.DictReader(out.open(encoding="utf-8")))
    assert row_out["robust"] == "n/a" and row_out["robustness"] == "not applicable: a closed form"


def test_a_variation_metric_that_is_missing_is_an_error():
    metrics = {**METRICS, "robust": ROBUST}
    with pytest.raises(cl.MetricError, match="c_ours@n_double"):
        judge(metrics, robustness={"from": "robust", "variations": ["n_double"]})


def test_notes_are_templates_over_the_metrics():
    r = judge(METRICS, note="ours is {{ m.waves.c_ours | fmt(2) }} and {{ m.waves.list[1] }}")
    assert r.note == "ours is 1.0 and 1.5"
    with pytest.raises(cl.MetricError, match="claim 'wave-speed' \\(note\\)"):
        judge(METRICS, note="{{ m.waves.nope }}")


# ---------------------------------------------------------------- missing metrics

@pytest.mark.parametrize("changes, match", [
    ({"ours": "layer.v"}, "claim 'wave-speed' \\(ours\\): metric 'layer.v': no metrics file for study 'layer'"),
    ({"theory": "waves.c_exact"}, "claim 'wave-speed' \\(theory\\): metric 'waves.c_exact': study 'waves' has no key"),
    ({"ours": "waves.list[2]"}, "index 2 out of range"),
    ({"ours": "waves.list"}, "is \\[0.5, 1.5\\], not a number"),
    ({"ours": "waves.ok"}, "is True, not a number"),
    ({"tolerance": 0.0, "counterfactual": {**COUNTERFACTUAL, "ours": "waves.missing"}},
     "claim 'wave-speed' \\(cf_ours\\): metric 'waves.missing'"),
])
def test_missing_or_unusable_metric_raises(changes, match):
    with pytest.raises(cl.MetricError, match=match):
        judge(METRICS, **changes)


def test_missing_metric_raises_even_when_within_tolerance_elsewhere(tmp_path):
    (tmp_path / "waves.json").write_text(json.dumps({"c_ours": 1.0}))
    with pytest.raises(cl.MetricError, match="waves.c_theory"):
        cl.evaluate([ROW], tmp_path)


# ---------------------------------------------------------------- CSV and CLI

def test_claims_csv_is_deterministic_and_atomic(tmp_path):
    results = cl.evaluate(cl.load_claims(FIXTURE / "claims.yaml"), FIXTURE / "metrics")
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    cl.write_claims_csv(results, a)
    cl.write_claims_csv(results, b)
    assert a.read_bytes() == b.read_bytes()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.csv", "b.csv"]
    lines = a.read_text(encoding="utf-8").splitlines()
    assert lines[0].startswith("id,section,statement,paper_value,paper_text,theory,ours,error,tolerance,verdict,note")
    assert ",counterfactual,model,robustness,robust,convergence," in lines[0]
    assert len(lines) == 1 + len(results)


def test_cli(tmp_path, capsys):
    out = tmp_path / "claims.csv"
    argv = ["--claims", str(FIXTURE / "claims.yaml"), "--metrics", str(FIXTURE / "metrics"), "--out", str(out)]
    assert cl.main(argv) == 0 and out.exists()
    assert "4 reproduced, 2 explained, 0 refuted, 1 not reproduced" in capsys.readouterr().out

    out.unlink()
    argv[3] = str(tmp_path / "no-metrics")
    assert cl.main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1
    assert not out.exists()
