"""Claims file: schema, the paper's choices, verdict logic, robustness, scans, convergence, CSV and CLI."""

import copy
import csv
import json
import math
from pathlib import Path

import pytest
import yaml

from dustysph import claims as cl
from dustysph import convergence
from dustysph.mathtext import plain
from dustysph import schema
from dustysph.scenes import SCENES

FIXTURE = Path(__file__).parent / "data" / "report"
REPORT_CLAIMS = Path(__file__).resolve().parents[1] / "report" / "claims"

ROW = {
    "id": "wave-speed",
    "section": "waves",
    "statement": "The wave speed approaches the infinite-drag limit.",
    "paper": {"value": 0.712, "text": "SPH 0.712"},
    "reference": "theory",
    "theory": "waves.c_theory",
    "theory_from": {"formula": "(7.2)"},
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


def load_row(tmp_path, **changes):
    return cl.load_claims(write_claims(tmp_path, [{**copy.deepcopy(ROW), **changes}]))[0]


def judge(metrics, **changes):
    row = {**copy.deepcopy(ROW), **changes}
    return cl.evaluate_claim(row, metrics)


def refused(tmp_path, match, **changes):
    """The row with ``changes`` fails loading with one line naming the claim and matching ``match``."""
    with pytest.raises(cl.ClaimsError, match=match) as e:
        load_row(tmp_path, **changes)
    assert "claim 'wave-speed'" in str(e.value) and "\n" not in str(e.value)
    return str(e.value)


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


def test_the_report_claims_load():
    """Every row of report/claims meets the rules (counterfactuals unstated, theory sources, compares)."""
    rows = cl.load_claims(REPORT_CLAIMS)
    assert len(rows) > 50
    for row in rows:
        if "counterfactual" in row:
            assert cl.load_choices().kind(row["counterfactual"]["changes"]) == "unstated", row["id"]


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
    row = {**ROW, "counterfactual": {**COUNTERFACTUAL, "because": 2}}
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
    ({"reference": "paper", "paper": {"value": None, "text": "Fig. 6"}}, "key 'theory' needs reference 'theory'"),
    ({"theory": None}, "key 'theory'"),
    ({"reference": "zero"}, "key 'theory' needs reference 'theory'"),
    ({"reference": "threshold"}, "reference 'threshold' needs key 'threshold'"),
    ({"model": {"name": "m", "statement": "s", "predicts": "waves.alt", "inputs": "computed", "tolerance": 0.1}},
     "'tolerance_why' is a dependency of 'tolerance'"),
])
def test_invalid_values_are_errors(tmp_path, changes, match):
    row = {**ROW, **changes}
    with pytest.raises(cl.ClaimsError, match=match):
        cl.load_claims(write_claims(tmp_path, [row]))


def test_reference_paper_needs_a_number(tmp_path):
    row = {k: v for k, v in ROW.items() if k not in ("theory", "theory_from")}
    with pytest.raises(cl.ClaimsError, match="needs a number in 'paper.value'"):
        cl.load_claims(write_claims(tmp_path, [{**row, "reference": "paper", "paper": {"value": None, "text": "x"}}]))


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


# ---------------------------------------------------------------- the paper's choices (rule 1)

def _case_keys() -> set:
    keys = {k for k, _ in schema.walk(schema.BASE)}
    return keys | {f"scene.{p}" for scene in SCENES.values() for p in scene.PARAMS}


def test_the_choices_file_is_a_labelled_reading_of_the_paper_with_a_reference_per_entry():
    text = cl.CHOICES_FILE.read_text(encoding="utf-8")
    assert "OUR READING OF THE PAPER" in text
    choices, keys = cl.load_choices(), _case_keys()
    for name, (kind, entry) in choices.entries.items():
        assert entry["paper"].strip() and entry["what"].strip(), name
        # a reference to where the reading rests: a section, an equation or a table
        assert any(w in entry["paper"] for w in ("Section", "section", "(", "Table")), name
        if name in keys:  # a case key
            assert "keys" not in entry, name
        else:  # a named choice: no dot, and the case keys it stands for
            assert "." not in name, f"{name}: not a case key"
            assert "keys" in entry and set(entry["keys"]) <= keys, f"{name}: a named choice lists its case keys"


@pytest.mark.parametrize("key, kind", [
    ("drag.order", "unstated"), ("layout.gas_placement", "unstated"), ("layout.interleave", "unstated"),
    ("wave_domain", "unstated"), ("viscosity", "unstated"), ("scene.wall_ghosts", "unstated"),
    ("drag.eta2", "stated"), ("drag.sweep_dt", "stated"), ("scene.dust_mass", "stated"),
    ("kernel.h_factor", "stated"), ("time.dt", "stated"), ("time.courant", "stated"), ("gas.theta", "stated"),
    ("layer_h_factor", "unstated"),
    ("drag.scheme", "method"), ("drag.kernel", "method"), ("drag.law", "method"),
    ("drag.reconstruction", "method"), ("integrator", "method"), ("factor_s", "method"),
])
def test_the_choices_the_issue_names_are_classified(key, kind):
    assert cl.load_choices().kind(key) == kind


def test_a_choice_listed_twice_is_an_error(tmp_path):
    data = yaml.safe_load(cl.CHOICES_FILE.read_text(encoding="utf-8"))
    data["method"]["drag.order"] = {"what": "x", "paper": "Section 3"}
    path = tmp_path / "choices.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True), encoding="utf-8")
    with pytest.raises(cl.ClaimsError, match="choice 'drag.order' is both unstated and method"):
        cl.load_choices(path)


COUNTERFACTUAL = {"kind": "unstated", "changes": "drag.order", "choice": "θ_g = 0.99", "ours": "waves.alt"}


def test_a_counterfactual_changes_an_unstated_choice(tmp_path):
    row = load_row(tmp_path, counterfactual=COUNTERFACTUAL)
    assert row["counterfactual"]["changes"] == "drag.order"
    for key in ("kind", "changes"):
        with pytest.raises(cl.ClaimsError, match=f"missing key 'counterfactual.{key}'"):
            load_row(tmp_path, counterfactual={k: v for k, v in COUNTERFACTUAL.items() if k != key})
    refused(tmp_path, r"key 'counterfactual.kind': 'stated': a counterfactual changes a choice the paper leaves open",
            counterfactual={**COUNTERFACTUAL, "kind": "stated"})


@pytest.mark.parametrize("key, why", [
    ("drag.eta2", "a rule the paper states"), ("drag.sweep_dt", "a rule the paper states"),
    ("scene.dust_mass", "a rule the paper states"), ("kernel.h_factor", "a rule the paper states"),
    ("gas.theta", "a rule the paper states"),
    ("drag.kernel", "a method key"), ("drag.scheme", "a method key"), ("integrator", "a method key"),
])
def test_a_counterfactual_may_not_change_a_stated_rule_or_the_method(tmp_path, key, why):
    message = refused(tmp_path, f"key 'counterfactual.changes': '{key}' is {why}",
                      counterfactual={**COUNTERFACTUAL, "changes": key})
    assert "evidence" in message


def test_a_counterfactual_may_not_change_a_choice_the_file_does_not_list(tmp_path):
    refused(tmp_path, r"key 'counterfactual.changes': 'drag.colour' is not a choice of the paper's choices file",
            counterfactual={**COUNTERFACTUAL, "changes": "drag.colour"})


def test_a_counterfactual_may_not_change_a_condition_of_the_statement(tmp_path):
    load_row(tmp_path, conditions=["time.dt"], counterfactual=COUNTERFACTUAL)  # another condition: fine
    refused(tmp_path, r"key 'counterfactual.changes': 'drag.order' is a condition of the claim's own statement",
            conditions=["drag.order"], counterfactual=COUNTERFACTUAL)
    refused(tmp_path, r"key 'conditions\[0\]': 'gas_major' is not a choice", conditions=["gas_major"])


def test_evidence_is_shown_but_explains_nothing(tmp_path):
    evidence = [{"changes": "drag.eta2", "choice": "η = 0", "ours": "waves.c_theory"},  # recovers exactly
                {"changes": ["gas.theta", "drag.kernel"], "choice": "both", "ours": "waves.alt"}]
    row = load_row(tmp_path, tolerance=0.001, evidence=evidence)
    r = cl.evaluate_claim(row, METRICS)
    assert r.verdict == "not reproduced" and r.counterfactual == ""
    first, second = r.evidence.split("; gas.theta")[0], r.evidence
    assert first.startswith("η = 0 [drag.eta2, stated by the paper: evidence, cannot explain]: 1 (error 0, within")
    assert "drag.kernel, the method" in second and "outside" in second
    with pytest.raises(cl.ClaimsError, match=r"key 'evidence\[0\].changes': 'eta' is not a choice"):
        load_row(tmp_path, evidence=[{**evidence[0], "changes": "eta"}])


def test_a_one_sided_compare_is_only_for_a_bound_the_claim_sets(tmp_path):
    """'≈ 10' cannot be one-sided: a factor 729 must not count as recovering it."""
    for ref in ({"reference": "theory"}, {"reference": "paper", "theory": None}):
        row = {**ROW, **ref, "compare": "at_least"}
        row = {k: v for k, v in row.items() if v is not None and not (ref["reference"] == "paper" and k == "theory_from")}
        with pytest.raises(cl.ClaimsError, match="key 'compare': 'at_least' is one-sided"):
            cl.load_claims(write_claims(tmp_path, [row]))
    metrics = {"sweeps": {"gas_major": 1.96, "distance": 729.6}}
    base = {k: v for k, v in ROW.items() if k not in ("theory", "theory_from")}
    cf = {**COUNTERFACTUAL, "ours": "sweeps.distance"}
    close_to_10 = {**base, "reference": "paper", "paper": {"value": 10, "text": "close to 10"}, "ours": "sweeps.gas_major",
                   "compare": "abs", "tolerance": 1.5, "counterfactual": cf}
    r = cl.evaluate_claim(cl.load_claims(write_claims(tmp_path, [close_to_10]))[0], metrics)
    assert r.verdict == "not reproduced" and "729.6 (error 719.6, outside 1.5)" in r.counterfactual
    at_least = {**close_to_10, "reference": "threshold", "threshold": 8.5, "compare": "at_least", "tolerance": 0}
    r = cl.evaluate_claim(cl.load_claims(write_claims(tmp_path, [at_least]))[0], metrics)
    assert r.verdict == "explained"  # a bound the claim sets ("at least 8.5") is met by 729


# ---------------------------------------------------------------- verdicts

METRICS = {"waves": {"c_theory": 1.0, "c_ours": 1.008, "alt": 0.7115, "ok": True, "list": [0.5, 1.5],
                     "model": 1.0075, "model_far": 1.05, "gone": None,
                     "gone__unmeasured": "the fit refused: too few frames"}}
MODEL = {"name": "linear model", "statement": "The model predicts ours.", "predicts": "waves.model",
         "inputs": "computed"}


@pytest.mark.parametrize("compare, tolerance, ours, verdict", [
    ("abs", 0.01, "waves.c_ours", "reproduced"),       # |1.008 - 1| = 0.008
    ("abs", 0.005, "waves.c_ours", "not reproduced"),
    ("rel", 0.01, "waves.c_ours", "reproduced"),       # 0.008 / 1
    ("rel", 0.5, "waves.list[0]", "reproduced"),       # |0.5 - 1| / 1 = 0.5, at the edge
    ("rel", 0.49, "waves.list[0]", "not reproduced"),
])
def test_verdict_without_evidence(compare, tolerance, ours, verdict):
    r = judge(METRICS, compare=compare, tolerance=tolerance, ours=ours)
    assert r.verdict == verdict and r.note == "" and r.counterfactual == r.model == r.evidence == ""
    assert r.robustness == "not applicable: a closed form" and r.robust is None and r.convergence == ""
    assert r.theory_from == "formula: (7.2)" and r.holds_for == r.scans == ""


@pytest.mark.parametrize("compare, tolerance, ours, verdict", [
    ("at_least", 0.0, "waves.list[1]", "reproduced"),  # 1.5 >= 1
    ("at_least", 0.4, "waves.list[0]", "not reproduced"),  # 0.5 falls 0.5 short of 1
    ("at_most", 0.0, "waves.list[0]", "reproduced"),
    ("at_most", 0.4, "waves.list[1]", "not reproduced"),
])
def test_one_sided_verdicts_against_a_threshold(compare, tolerance, ours, verdict):
    row = {k: v for k, v in ROW.items() if k not in ("theory", "theory_from")}
    r = cl.evaluate_claim({**row, "reference": "threshold", "threshold": 1.0, "compare": compare,
                           "tolerance": tolerance, "ours": ours}, METRICS)
    assert r.verdict == verdict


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
    row = {k: v for k, v in ROW.items() if k not in ("theory", "theory_from")}
    r = judge(METRICS, **{**row, "reference": "zero", "ours": "waves.list[0]", "tolerance": 0.5})
    assert r.verdict == "reproduced" and r.theory is None and r.target == 0.0 and r.error == 0.5
    r = cl.evaluate_claim({**row, "reference": "threshold", "threshold": 1.0, "compare": "at_least",
                           "tolerance": 0.0, "ours": "waves.c_ours"}, METRICS)
    assert r.verdict == "reproduced" and r.target == 1.0


@pytest.mark.parametrize("tolerance, counterfactual, model, verdict", [
    (0.001, COUNTERFACTUAL, None, "explained"),            # |1.008 - 1| fails, but the cf recovers 1.0 ...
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


def test_refuted_is_judged_before_explained_and_both_are_shown():
    """Rule 2: a counterfactual that recovers the reference does not hide a model that refutes it."""
    r = judge(METRICS, ours="waves.c_ours", tolerance=0.005, model=MODEL,
              counterfactual={**COUNTERFACTUAL, "ours": "waves.c_theory"})
    assert r.verdict == "refuted"
    assert "within" in r.counterfactual and r.model.startswith("linear model: 1.008 (ours 1.008, within 0.005")
    assert "The model predicts ours." in r.note


def test_a_model_fed_with_the_runs_measured_values_cannot_refute():
    """Rule 3: inputs: measured is shown, and supports nothing on the ladder."""
    measured = {**MODEL, "inputs": "measured"}
    r = judge(METRICS, ours="waves.c_ours", tolerance=0.005, model=measured)
    assert r.verdict == "not reproduced" and "cannot refute" in r.model and "within 0.005" in r.model
    r = judge(METRICS, ours="waves.c_ours", tolerance=0.005, model=measured,
              counterfactual={**COUNTERFACTUAL, "ours": "waves.c_theory"})
    assert r.verdict == "explained"


def test_a_model_says_what_it_is_fed_with(tmp_path):
    with pytest.raises(cl.ClaimsError, match="missing key 'model.inputs'"):
        load_row(tmp_path, model={k: v for k, v in MODEL.items() if k != "inputs"})
    refused(tmp_path, "key 'model.inputs'", model={**MODEL, "inputs": "independent"})


def test_the_theory_says_where_it_comes_from_and_is_never_a_run(tmp_path):
    """Rule 3: reference theory needs theory_from; a run as the source is refused; runs compare as reference run."""
    row = {k: v for k, v in ROW.items() if k != "theory_from"}
    with pytest.raises(cl.ClaimsError, match="claim 'wave-speed': reference 'theory' needs key 'theory_from'"):
        cl.load_claims(write_claims(tmp_path, [row]))
    refused(tmp_path, "key 'theory_from': the theory column may not be one of our own runs",
            theory_from={"run": "the phases at rest"})
    refused(tmp_path, "key 'theory_from'", theory_from={"formula": "a", "computed": "b"})  # exactly one source
    assert load_row(tmp_path, theory_from={"measured": "(7.7) with the run's densities"})
    row = {k: v for k, v in ROW.items() if k not in ("theory", "theory_from")}
    r = cl.evaluate_claim(cl.load_claims(write_claims(tmp_path, [{**row, "reference": "run", "run": "waves.c_theory"}]))[0],
                          METRICS)
    assert r.verdict == "reproduced" and r.theory is None and r.target == 1.0 and r.reference == "run"
    with pytest.raises(cl.ClaimsError, match="reference 'run' needs key 'run'"):
        cl.load_claims(write_claims(tmp_path, [{**row, "reference": "run"}]))


def test_a_study_that_lists_its_solver_free_metrics_is_checked():
    """Where a study's metrics say which of them are computed without the solver, a formula or computed
    theory must be one of them (the declaration a study will write: computed_without_solver)."""
    listed = {"waves": {**METRICS["waves"], cl.SOLVER_FREE: ["c_theory"]}}
    assert judge(listed).verdict == "reproduced"
    unlisted = {"waves": {**METRICS["waves"], cl.SOLVER_FREE: ["model"]}}
    with pytest.raises(cl.MetricError, match=r"theory_from says formula, but study 'waves' does not list 'c_theory'"):
        judge(unlisted)
    assert judge(unlisted, theory_from={"measured": "from the run's state"}).verdict == "reproduced"


def test_a_counterfactual_that_misses_explains_nothing():
    r = judge(METRICS, tolerance=0.001, counterfactual=COUNTERFACTUAL)  # 0.7115 is not 1.0
    assert r.verdict == "not reproduced" and "outside" in r.counterfactual


def test_an_unmeasured_metric_is_not_reproduced_with_its_reason():
    r = judge(METRICS, ours="waves.gone")
    assert r.verdict == "not reproduced" and r.ours is None and r.error is None
    assert "waves.gone unmeasured: the fit refused: too few frames" in r.note
    r = judge(METRICS, ours="waves.gone", counterfactual={**COUNTERFACTUAL, "ours": "waves.c_theory"})
    assert r.verdict == "not reproduced"  # nothing measured, nothing to explain


def test_a_null_without_reason_is_an_error():
    with pytest.raises(cl.MetricError, match="null without a reason"):
        judge({"waves": {**METRICS["waves"], "gone__unmeasured": ""}}, ours="waves.gone")


# ---------------------------------------------------------------- robustness (rule 4)

ROBUST = {"waves.c_ours@order_random": 1.002, "waves.c_theory@order_random": 1.0,
          "waves.c_ours@dt_half": 1.02, "waves.c_theory@dt_half": 1.0,
          "waves.c_ours@dt_quarter": 1.0, "waves.c_theory@dt_quarter": 1.0,
          "waves.c_ours@same": 1.008, "waves.c_theory@same": 1.0,
          "waves.c_ours@same2": 1.008, "waves.c_theory@same2": 1.0,
          "waves.c_ours@theory_moves": 1.008, "waves.c_theory@theory_moves": 1.5,
          "variation_labels": {"order_random": "order=random", "dt_half": "dt/2"}}


def test_robustness_judges_every_variation_with_the_ladder():
    metrics = {**METRICS, "robust": ROBUST}
    r = judge(metrics, robustness={"from": "robust", "variations": ["order_random", "dt_half"]})
    assert r.verdict == "reproduced"
    assert r.robustness == "order=random: reproduced; dt/2: not reproduced" and r.robust is False
    r = judge(metrics, robustness={"from": "robust", "variations": ["order_random"]})
    assert r.robust is True


def test_a_variation_that_leaves_the_value_bit_identical_does_not_enter():
    """Rule 4: an identical rerun is no pass; robust rests only on the variations that enter."""
    metrics = {**METRICS, "robust": ROBUST}
    r = judge(metrics, robustness={"from": "robust", "variations": ["same", "dt_half"]})
    assert r.robustness == "same: does not enter; dt/2: not reproduced" and r.robust is False
    r = judge(metrics, robustness={"from": "robust", "variations": ["same", "order_random"]})
    assert r.robustness == "same: does not enter; order=random: reproduced" and r.robust is True
    r = judge(metrics, robustness={"from": "robust", "variations": ["same", "same2"]})
    assert r.robust is None and r.robustness.endswith("robust n/a: no variation enters")
    # the theory is part of the measured value where it is varied ...
    r = judge(metrics, robustness={"from": "robust", "variations": ["theory_moves"]})
    assert r.robustness == "theory_moves: not reproduced" and r.robust is False
    # ... and not where it is fixed
    r = judge(metrics, robustness={"from": "robust", "variations": ["theory_moves"], "fixed": ["theory"]})
    assert r.robust is None and "does not enter" in r.robustness
    # a fixed theory with ours moved: enters
    fixed = {**METRICS, "robust": {"waves.c_ours@order_random": 1.002}}
    r = judge(fixed, robustness={"from": "robust", "variations": ["order_random"], "fixed": ["theory"]})
    assert r.robustness == "order_random: reproduced" and r.robust is True  # no labels: the key


def test_the_csv_writes_a_robust_flag_nothing_enters_as_na(tmp_path):
    metrics = {**METRICS, "robust": ROBUST}
    r = judge(metrics, robustness={"from": "robust", "variations": ["same"]})
    out = tmp_path / "claims.csv"
    cl.write_claims_csv([r], out)
    assert next(csv.DictReader(out.open(encoding="utf-8")))["robust"] == "n/a"


def test_fixed_references_are_taken_as_they_are_under_a_variation():
    """A closed-form theory value the variations do not change is listed in ``fixed``: read unvaried."""
    metrics = {**METRICS, "robust": {k: v for k, v in ROBUST.items() if "c_theory" not in k}}
    with pytest.raises(cl.MetricError, match="c_theory@order_random"):
        judge(metrics, robustness={"from": "robust", "variations": ["order_random"]})
    r = judge(metrics, robustness={"from": "robust", "variations": ["order_random"], "fixed": ["theory"]})
    assert r.robustness == "order=random: reproduced" and r.robust is True


def test_every_row_states_its_robustness(tmp_path):
    """A row without ``robustness`` is refused: a verdict must say how robust it is, or why nothing varies."""
    row = {k: v for k, v in ROW.items() if k != "robustness"}
    with pytest.raises(cl.ClaimsError, match="claim 'wave-speed': missing key 'robustness'"):
        cl.load_claims(write_claims(tmp_path, [row]))
    with pytest.raises(cl.ClaimsError, match="wave-speed"):  # neither form: variations and a reason at once
        cl.load_claims(write_claims(tmp_path, [{**row, "robustness": {"none": "x", "from": "r", "variations": ["a"]}}]))
    refused(tmp_path, "key 'robustness': needs 'variations' or 'scans'", robustness={"from": "r"})
    results = cl.evaluate(cl.load_claims(write_claims(tmp_path, [ROW])), {"waves": {"c_theory": 1.0, "c_ours": 1.0}})
    out = tmp_path / "claims.csv"
    cl.write_claims_csv(results, out)
    row_out = next(csv.DictReader(out.open(encoding="utf-8")))
    assert row_out["robust"] == "n/a" and row_out["robustness"] == "not applicable: a closed form"


def test_a_variation_metric_that_is_missing_is_an_error():
    metrics = {**METRICS, "robust": ROBUST}
    with pytest.raises(cl.MetricError, match="c_ours@n_double"):
        judge(metrics, robustness={"from": "robust", "variations": ["n_double"]})


# ---------------------------------------------------------------- convergence (rule 5)

def test_observed_orders_over_five_levels():
    second = [1 + (0.5 ** i) ** 2 for i in range(5)]  # q = 1 + h², h halved per level
    assert [round(p, 12) for p in cl.observed_orders(second)] == [2.0, 2.0, 2.0]
    # in the report's maths markup (dustysph.mathtext), read back as plain text
    assert cl.convergence_text("dt", second) == r"$\mathrm{d}t$: $p$ = 2.00, 2.00, 2.00 (5 levels)"
    assert plain(cl.convergence_text("dt", second)) == "dt: p = 2.00, 2.00, 2.00 (5 levels)"
    first = [1 + 0.5 ** i for i in range(3)]
    assert plain(cl.convergence_text("N", first)) == "N: p = 1.00 (3 levels; too few for an asymptotic order)"
    wobbly = [1.0, 1.5, 1.25, 1.375, 1.3125]
    assert cl.convergence_text("dt", wobbly).endswith("differences change sign at $p_1$, $p_2$, $p_3$)")
    assert plain(cl.convergence_text("dt", wobbly)) == \
        "dt: p = 1.00, 1.00, 1.00 (5 levels; differences change sign at p₁, p₂, p₃)"
    assert plain(cl.convergence_text("dt", [1.0, 0.5, 0.5, 0.5])) == \
        "dt: p = ∞, 0/0 (4 levels; too few for an asymptotic order)"
    assert convergence._p(-math.inf) == "−∞"


def test_a_claimed_order_holds_only_if_the_last_two_observed_orders_meet_it():
    def levels(orders, q0=1.0, d0=0.5):
        q, d = [q0, q0 - d0], d0
        for p in orders:
            d /= 2 ** p
            q.append(q[-1] - d)
        return q

    assert [round(p, 9) for p in cl.observed_orders(levels([1.0, 2.0, 2.0]))] == [1.0, 2.0, 2.0]
    assert cl.order_holds(levels([1.0, 2.0, 2.0]), 1.8)          # pre-asymptotic start, then 2
    assert not cl.order_holds(levels([2.0, 2.0, 1.0]), 1.8)      # falls to first order at the finest level
    assert not cl.order_holds(levels([2.0, 1.7, 2.0]), 1.8)      # one of the last two misses
    assert not cl.order_holds(levels([2.0, 2.0]), 1.8)           # 4 levels: too few
    assert not cl.order_holds([1.0, 1.5, 1.25, 1.3125, 1.296875], 1.0)  # differences change sign at the end
    assert not cl.order_holds([1.0] * 5, 2.0)                    # no change at all: no order


def test_the_convergence_column_over_the_levels_of_a_row():
    metrics = {**METRICS, "robust": ROBUST}
    # ours 1.008, 1.02, 1.0: differences -0.012 and 0.02 change sign
    r = judge(metrics, robustness={"from": "robust", "variations": ["dt_half"],
                                   "convergence": {"dt": ["base", "dt_half", "dt_quarter"]}})
    assert plain(r.convergence) == \
        "dt: p = −0.74 (3 levels; too few for an asymptotic order; differences change sign at p₁)"
    unmeasured = {**METRICS, "robust": {**ROBUST, "waves.c_ours@dt_quarter": None,
                                        "waves.c_ours@dt_quarter__unmeasured": "too costly"}}
    unmeasured["robust"]["waves.c_ours@dt_quarter__unmeasured"] = "too costly"
    r = judge(unmeasured, robustness={"from": "robust", "variations": ["dt_half"],
                                      "convergence": {"dt": ["base", "dt_half", "dt_quarter"]}})
    assert r.convergence == r"$\mathrm{d}t$: unmeasured (dt_quarter: too costly)"


def test_two_levels_give_the_change_on_refining():
    assert cl.convergence_text("N", [1.0, 1.0]) == r"$N$: $\Delta$ = 0 (2 levels)"
    assert plain(cl.convergence_text("N", [2.0, 2.01])) == "N: Δ = 0.0100, 0.0050 relative (2 levels)"
    assert plain(cl.convergence_text("dt", [0.0, 0.5])) == "dt: Δ = 0.500 (2 levels)"
    metrics = {**METRICS, "robust": ROBUST}
    r = judge(metrics, robustness={"from": "robust", "variations": ["dt_half"], "convergence": {"N": ["base", "dt_half"]}})
    assert plain(r.convergence) == "N: Δ = 0.0120, 0.012 relative (2 levels)"  # ours 1.008, then 1.02


# ---------------------------------------------------------------- scans and where a verdict holds (rules 6, 7)

SCAN = {"waves.c_ours@h1p0": 1.03, "waves.c_theory@h1p0": 1.0,
        "waves.c_ours@h1p5": 1.002, "waves.c_theory@h1p5": 1.0,
        "waves.c_ours@h2p0": 0.97, "waves.c_theory@h2p0": 1.0,
        "waves.c_ours@same": 1.008, "waves.c_theory@same": 1.0}


def scanned(at, paper=None, **row):
    scan = {"at": at, **({"paper": paper} if paper is not None else {})}
    return judge({**METRICS, "robust": SCAN}, **{"robustness": {"from": "robust", "scans": {"kernel.h_factor": scan}},
                                                 **row})


def test_holds_for_is_derived_from_the_scans():
    r = scanned({"base": 1.3, "h1p5": 1.5})
    assert r.verdict == "reproduced" and r.holds_for == ""  # holds at every value scanned
    assert r.scans == r"$h/\Delta x$: 1.3 (this row's): reproduced (error 0.008); 1.5: reproduced (error 0.002)"
    assert r.robust is None and r.robustness == "robust n/a: no variations, only scans"
    r = scanned({"h1p0": 1.0, "base": 1.3, "h1p5": 1.5, "h2p0": 2.0})
    assert r.holds_for == r"$h/\Delta x \in \{1.3, 1.5\}$" and r.verdict == "reproduced"
    assert plain(r.holds_for) == "h/Δx ∈ {1.3, 1.5}"
    assert plain(r.scans).startswith("h/Δx: 1: not reproduced (error 0.03); 1.3 (this row's): reproduced")
    assert "reproduced only at h/Δx ∈ {1.3, 1.5} of the h/Δx scanned, not at 1, 2" in plain(r.note)
    r = scanned({"h1p0": 1.0, "base": 1.3, "h2p0": 2.0}, tolerance=0.005)  # not reproduced anywhere
    assert r.verdict == "not reproduced" and r.holds_for == "" and r.note == ""
    r = scanned({"base": 1.3, "same": 1.4})
    assert r.scans.endswith("1.4: does not enter")


def test_reproduced_only_at_its_own_value_by_a_cancellation_is_not_reproduced():
    """Rule 7 (issue 20): reproduced at the row's h (the paper's) and at no other value scanned, with no
    semi-discrete value to show the equations accurate there, or one outside the tolerance: the agreement
    rests on errors that cancel, and the row is not reproduced; holds_for says where the run agreed."""
    r = scanned({"h1p0": 1.0, "base": 1.3, "h2p0": 2.0}, paper=1.3)
    assert r.verdict == "not reproduced" and plain(r.holds_for) == "reproduced only at h/Δx ∈ {1.3}, by errors that cancel"
    assert "1.3 (this row's, the paper's): reproduced" in r.scans  # the ladder's verdict there, shown
    assert r"reproduced at this row's $h/\Delta x = 1.3$ (the paper's) only, not at 1, 2" in r.note
    # no semi-discrete value: the scan shows the cancellation, the deviation crossing zero at 1.3
    assert ("the deviation from the reference changes sign across it (0.03 at 1, -0.03 at 2)" in r.note
            and r.ours == 1.008 and r.error == pytest.approx(0.008))
    assert cl.reproduced_groups([r]) == {"robust": 0, "fragile": 0, "conditional": 0, "robust n/a": 0}
    # the semi-discrete equations alone miss the reference there (1.05 against 1, tolerance 0.01)
    r = judge({**METRICS, "robust": SCAN}, robustness={"from": "robust", "scans": {"kernel.h_factor": {
        "at": {"h1p0": 1.0, "base": 1.3, "h2p0": 2.0}, "paper": 1.3, "semi_discrete": "waves.model_far"}}})
    assert r.verdict == "not reproduced" and plain(r.holds_for).startswith("reproduced only at h/Δx ∈ {1.3}")
    assert "the semi-discrete equations (no time stepping) give 1.05 there, error 0.05, outside 0.01" in r.note
    # robust is judged against the final verdict: a variation that reproduces (the same cancellation) differs
    r = judge({**METRICS, "robust": {**SCAN, **ROBUST}}, robustness={
        "from": "robust", "variations": ["order_random", "dt_half"],
        "scans": {"kernel.h_factor": {"at": {"h1p0": 1.0, "base": 1.3, "h2p0": 2.0}}}})
    assert r.verdict == "not reproduced" and r.robust is False
    assert r.robustness == "order=random: reproduced; dt/2: not reproduced"
    r = scanned({"h1p0": 1.0, "base": 1.3}, paper=1.2)
    assert plain(r.scans).endswith("; the paper's h/Δx = 1.2 is not scanned") and "(the paper's)" not in r.note


def test_reproduced_only_at_its_own_value_without_a_crossing_is_conditional():
    """Naming no semi-discrete value, a row reproduced only at its own value is a cancellation only where
    the scan shows one (the deviation changing sign across that value). Both neighbours on one side, or
    the row's value at an end of the scan: the method needs that value; reproduced, conditional."""
    one_side = {**SCAN, "waves.c_ours@h2p0": 1.02}  # +0.03 at 1, +0.008 at 1.3, +0.02 at 2
    r = judge({**METRICS, "robust": one_side}, robustness={"from": "robust", "scans": {"kernel.h_factor": {
        "at": {"h1p0": 1.0, "base": 1.3, "h2p0": 2.0}}}})
    assert r.verdict == "reproduced" and plain(r.holds_for) == "h/Δx ∈ {1.3}"
    assert "the deviations at 1 and 2 lie on the same side of the reference (0.03, 0.02)" in r.note
    assert "the method needs this h/Δx" in plain(r.note)
    assert cl.reproduced_groups([r]) == {"robust": 0, "fragile": 0, "conditional": 1, "robust n/a": 0}
    r = scanned({"h1p0": 1.0, "base": 1.3})  # at the end of the scan
    assert r.verdict == "reproduced" and "this row's value is at an end of the values scanned" in r.note


def test_reproduced_only_where_the_semi_discrete_equations_are_accurate_is_conditional():
    """The other way to rest on one value: the equations themselves (no time stepping) are within the
    tolerance there (1.0075 against 1), so no cancellation is needed: reproduced, conditional."""
    r = judge({**METRICS, "robust": SCAN}, robustness={"from": "robust", "scans": {"kernel.h_factor": {
        "at": {"h1p0": 1.0, "base": 1.3, "h2p0": 2.0}, "semi_discrete": "waves.model"}}})
    assert r.verdict == "reproduced" and plain(r.holds_for) == "h/Δx ∈ {1.3}"
    assert "the equations are accurate there, no cancellation" in r.note
    assert "there, error 0.0075, within 0.01" in r.note  # the semi-discrete value's error, not the run's 0.008
    assert cl.reproduced_groups([r]) == {"robust": 0, "fragile": 0, "conditional": 1, "robust n/a": 0}
    # an unmeasured semi-discrete value shows nothing: the rule bites
    r = judge({**METRICS, "robust": SCAN}, robustness={"from": "robust", "scans": {"kernel.h_factor": {
        "at": {"h1p0": 1.0, "base": 1.3, "h2p0": 2.0}, "semi_discrete": "waves.gone"}}})
    assert r.verdict == "not reproduced" and "unmeasured (the fit refused: too few frames)" in r.note


def test_an_unmeasured_scanned_value_takes_no_part_in_where_it_holds():
    """A large_only scan in the default workflow: shown as unmeasured, neither a failure nor a pass."""
    scan = {**SCAN, "waves.c_ours@h1p2": None, "waves.c_ours@h1p2__unmeasured": "rerun only with large",
            "waves.c_theory@h1p2": None, "waves.c_theory@h1p2__unmeasured": "rerun only with large"}
    r = judge({**METRICS, "robust": scan}, robustness={"from": "robust", "scans": {"kernel.h_factor": {
        "at": {"base": 1.3, "h1p2": 1.2, "h1p5": 1.5}}}})
    assert r.verdict == "reproduced" and r.holds_for == ""
    assert "1.2: unmeasured (robust.waves.c_ours@h1p2 unmeasured: rerun only with large" in r.scans
    r = judge({**METRICS, "robust": scan}, robustness={"from": "robust", "scans": {"kernel.h_factor": {
        "at": {"base": 1.3, "h1p2": 1.2}}}})
    assert r.verdict == "reproduced" and r.holds_for == "" and r.note == ""  # no value measured but its own


def test_a_scan_is_declared_over_a_choice_with_its_own_value(tmp_path):
    def scans(at, **extra):
        return {"robustness": {"from": "robust", **extra, "scans": {"kernel.h_factor": {"at": at}}}}

    assert load_row(tmp_path, **scans({"base": 1.3, "h1p0": 1.0}))
    refused(tmp_path, r"key 'robustness.scans.kernel.h_factor.at': needs 'base'", **scans({"h1p2": 1.2, "h1p0": 1.0}))
    refused(tmp_path, "variation 'h1p0' is also in robustness.variations",
            **scans({"base": 1.3, "h1p0": 1.0}, variations=["h1p0"]))
    refused(tmp_path, "two variations give the same value", **scans({"base": 1.3, "h1p3": 1.3}))
    with pytest.raises(cl.ClaimsError, match="'h_over_dx' is not a choice"):
        load_row(tmp_path, robustness={"from": "robust", "scans": {"h_over_dx": {"at": {"base": 1.3, "a": 1}}}})


def test_reproduced_groups_count_robust_fragile_conditional():
    results = [cl.ClaimResult("a", "s", "x", None, "t", None, 1.0, 0.0, 0.1, "reproduced", "", "zero", "abs",
                              "w", "c", robust=r, holds_for=h) for r, h in
               ((True, ""), (False, ""), (True, "h/Δx ∈ {1.3}"), (None, ""), (True, ""))]
    assert cl.reproduced_groups(results) == {"robust": 2, "fragile": 1, "conditional": 1, "robust n/a": 1}
    rows = [{"verdict": "reproduced", "robust": "false", "holds_for": ""},
            {"verdict": "explained", "robust": "true", "holds_for": ""}]  # rows of claims.csv
    assert cl.reproduced_groups(rows) == {"robust": 0, "fragile": 1, "conditional": 0, "robust n/a": 0}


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
    ({"evidence": [{"changes": "drag.eta2", "choice": "x", "ours": "waves.missing"}]},
     "claim 'wave-speed' \\(evidence\\[0\\]\\): metric 'waves.missing'"),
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
    assert lines[0].endswith(",counterfactual,model,robustness,robust,convergence,target,evidence,scans,holds_for,"
                             "theory_from")
    assert len(lines) == 1 + len(results)


def test_cli(tmp_path, capsys):
    out = tmp_path / "claims.csv"
    argv = ["--claims", str(FIXTURE / "claims.yaml"), "--metrics", str(FIXTURE / "metrics"), "--out", str(out)]
    assert cl.main(argv) == 0 and out.exists()
    assert ("4 reproduced (0 robust, 0 fragile, 0 conditional, 4 robust n/a), 2 explained, 0 refuted, "
            "1 not reproduced") in capsys.readouterr().out

    out.unlink()
    argv[3] = str(tmp_path / "no-metrics")
    assert cl.main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1
    assert not out.exists()


def test_cli_refuses_a_counterfactual_that_changes_a_stated_rule(tmp_path, capsys):
    rows = yaml.safe_load((FIXTURE / "claims.yaml").read_text(encoding="utf-8"))
    rows[2]["counterfactual"]["changes"] = "drag.sweep_dt"
    path = write_claims(tmp_path, rows)
    assert cl.main(["--claims", str(path), "--metrics", str(FIXTURE / "metrics"), "--out", str(tmp_path / "o.csv")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "claim 'table1-backward-euler-k0p1': key 'counterfactual.changes': " \
        "'drag.sweep_dt' is a rule the paper states" in err
    assert not (tmp_path / "o.csv").exists()


# Claims varied by h/Δx ± 0.1 (so their number depends on h) that are not scanned over h/Δx, and why.
UNSCANNED = {
    "angular-momentum": "conserved pair by pair at any h: the ± 0.1 shows it does not enter",
    "generalisation-2d-3d": "an aggregate of checks whose runs have different own h (the dustybox's 1.2 Δx, the waves' 2 Δx); "
                            "each check's own claim is scanned",
    "remedy-damping-2d": "the remedies' 2D/3D runs (their paper-scheme twins are scanned in the dustywave_dims study)",
}


def test_every_claim_whose_number_depends_on_h_is_scanned_over_h():
    """Issue 20, item 3: a claim varied by h/Δx ± 0.1 is also judged at h/Δx = 1, 1.2, 1.5, 2 (its own value among
    them), so that its verdict says where it holds; at least three values where a costly one is left out (the
    declaration says which and why), and the exceptions above."""
    missing, short = [], []
    for path in sorted(REPORT_CLAIMS.glob("*.yaml")):
        for row in yaml.safe_load(path.read_text(encoding="utf-8")):
            rob = row.get("robustness") or {}
            if not {"h_plus", "h_minus"} & set(rob.get("variations", [])) or row["id"] in UNSCANNED:
                continue
            at = rob.get("scans", {}).get("kernel.h_factor", {}).get("at", {})
            if not at:
                missing.append(row["id"])
            elif len(at) < 3 or "base" not in at:
                short.append(row["id"])
    assert missing == [] and short == []
