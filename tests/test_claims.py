"""Claims file: schema, verdict logic, metric references, CSV and CLI."""

import copy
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


def test_unknown_key_in_explanation(tmp_path):
    row = {**ROW, "explanation": {"statement": "x", "metric": "waves.alt", "expect": 1.0, "because": 2}}
    with pytest.raises(cl.ClaimsError, match=r"claim 'wave-speed': unknown key 'explanation.because'"):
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

METRICS = {"waves": {"c_theory": 1.0, "c_ours": 1.008, "alt": 0.7115, "ok": True, "list": [0.5, 1.5]}}
EXPLANATION = {"statement": "Other parameters give the paper's value.", "metric": "waves.alt",
               "expect": 0.712, "atol": 0.001}


@pytest.mark.parametrize("compare, tolerance, ours, verdict", [
    ("abs", 0.01, "waves.c_ours", "reproduced"),       # |1.008 - 1| = 0.008
    ("abs", 0.005, "waves.c_ours", "not reproduced"),
    ("rel", 0.01, "waves.c_ours", "reproduced"),       # 0.008 / 1
    ("rel", 0.5, "waves.list[0]", "reproduced"),       # |0.5 - 1| / 1 = 0.5, at the edge
    ("rel", 0.49, "waves.list[0]", "not reproduced"),
])
def test_verdict_without_explanation(compare, tolerance, ours, verdict):
    r = judge(METRICS, compare=compare, tolerance=tolerance, ours=ours)
    assert r.verdict == verdict and r.note == ""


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
    assert r.theory == 1.0 and r.paper_value == 0.712


@pytest.mark.parametrize("explanation, verdict", [
    (EXPLANATION, "explained"),
    ({**EXPLANATION, "atol": 0.0001}, "not reproduced"),
    ({**EXPLANATION, "metric": "waves.ok", "expect": True}, "explained"),
    ({**EXPLANATION, "metric": "waves.ok", "expect": False}, "not reproduced"),
])
def test_explanation_decides_only_a_failed_claim(explanation, verdict):
    r = judge(METRICS, tolerance=0.001, explanation=explanation)
    assert r.verdict == verdict
    assert EXPLANATION["statement"] in r.note
    assert ("check fails" in r.note) == (verdict == "not reproduced")
    # Within tolerance the explanation is not consulted.
    assert judge(METRICS, tolerance=0.01, explanation=explanation).verdict == "reproduced"


# ---------------------------------------------------------------- missing metrics

@pytest.mark.parametrize("changes, match", [
    ({"ours": "layer.v"}, "claim 'wave-speed' \\(ours\\): metric 'layer.v': no metrics file for study 'layer'"),
    ({"theory": "waves.c_exact"}, "claim 'wave-speed' \\(theory\\): metric 'waves.c_exact': study 'waves' has no key"),
    ({"ours": "waves.list[2]"}, "index 2 out of range"),
    ({"ours": "waves.list"}, "is \\[0.5, 1.5\\], not a number"),
    ({"ours": "waves.ok"}, "is True, not a number"),
    ({"tolerance": 0.0, "explanation": {**EXPLANATION, "metric": "waves.gone"}},
     "claim 'wave-speed' \\(explanation\\): metric 'waves.gone'"),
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
    assert len(lines) == 1 + len(results)


def test_cli(tmp_path, capsys):
    out = tmp_path / "claims.csv"
    argv = ["--claims", str(FIXTURE / "claims.yaml"), "--metrics", str(FIXTURE / "metrics"), "--out", str(out)]
    assert cl.main(argv) == 0 and out.exists()
    assert "4 reproduced, 2 explained, 1 not reproduced" in capsys.readouterr().out

    out.unlink()
    argv[3] = str(tmp_path / "no-metrics")
    assert cl.main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1
    assert not out.exists()
