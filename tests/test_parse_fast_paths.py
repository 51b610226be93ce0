"""The fast paths of parsing the workflow, each against its slow oracle.

Every step of the workflow reads YAML (its declaration, its cases) and lists the code it runs
(``codebase``), and ``snakemake -n`` validates every planned case: the faster readers must give what
the slow ones give, on every file of the project.
"""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from dustysph import codebase, config, paths, workflow

ROOT = paths.ROOT


def _yaml_files() -> list[Path]:
    skip = {".snakemake", "results", ".git"}
    return sorted(p for p in ROOT.rglob("*") if p.suffix in (".yaml", ".yml") and not skip & set(p.relative_to(ROOT).parts))


def _read(text, loader):
    try:
        return yaml.load(text, Loader=loader)
    except Exception as e:  # noqa: BLE001 - the two readers must fail on the same texts
        return ("fails", type(e).__name__)


@pytest.mark.skipif(config._FastStrictLoader is None, reason="PyYAML without libyaml: the Python reader only")
def test_libyaml_events_give_the_documents_of_the_python_reader():
    files = _yaml_files()
    assert len(files) > 100  # the cases, declarations, claims, paper data and the bad-case fixtures
    for path in files:
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:  # a fixture that is not UTF-8 on purpose
            continue
        slow, fast = _read(text, config._StrictLoader), _read(text, config._FastStrictLoader)
        assert repr(fast) == repr(slow), path  # repr: nan == nan, and 1 is not 1.0


def test_a_text_that_does_not_parse_is_said_as_the_python_reader_says_it():
    with pytest.raises(config.CaseError) as e:
        config.parse_yaml("scene: {name: two_streams\ngas: 1\n")
    assert "expected ',' or '}'" in str(e.value)  # PyYAML's wording, not libyaml's "did not find expected"
    with pytest.raises(config.CaseError, match="leading zero"):
        config.parse_yaml("n: 010\n")  # the YAML 1.2 checks act on libyaml's plain scalars too


def test_the_import_scanner_finds_what_the_syntax_tree_finds():
    files = sorted((ROOT / "src" / "dustysph").rglob("*.py")) + [ROOT / "report" / "build.py"]
    for path in files:
        text = path.read_text(encoding="utf-8")
        assert sorted(codebase._import_statements(text), key=repr) == \
            sorted(codebase._import_statements_ast(text), key=repr), path
    text = "import numpy as np, dustysph.kernel\nfrom .. import (a,  # a comment (with parentheses)\n    b as c)\n"
    assert sorted(codebase._import_statements(text), key=repr) == \
        sorted(codebase._import_statements_ast(text), key=repr)


def test_the_case_check_is_not_repeated_for_the_same_inputs(tmp_path, monkeypatch):
    calls = []
    monkeypatch.setattr(workflow, "_check_cases", lambda cfg: calls.append(cfg) or "")
    monkeypatch.setattr(workflow, "CHECKED", str(tmp_path / "checked"))
    monkeypatch.setattr(workflow.paths, "ROOT", ROOT)
    cfg = {"studies": {"large": False}}
    assert workflow.check_cases(cfg) == "" and workflow.check_cases(cfg) == ""
    assert len(calls) == 1
    assert workflow.check_cases({"studies": {"large": True}}) == ""  # another configuration: checked
    assert len(calls) == 2
    assert workflow.check_cases(cfg) == ""  # the first again: its check is still on record
    assert len(calls) == 2


def test_the_case_check_keeps_the_last_checks_on_record(tmp_path, monkeypatch):
    calls = []
    monkeypatch.setattr(workflow, "_check_cases", lambda cfg: calls.append(cfg) or "")
    monkeypatch.setattr(workflow, "CHECKED", str(tmp_path / "checked"))
    monkeypatch.setattr(workflow.paths, "ROOT", ROOT)
    monkeypatch.setattr(workflow, "CHECKED_KEPT", 3)  # (each digest reads the whole package: a few will do)
    configs = [{"two_streams": {"K": [k]}} for k in range(workflow.CHECKED_KEPT + 1)]
    for cfg in configs:
        assert workflow.check_cases(cfg) == ""
    kept = (tmp_path / "checked").read_text().split()
    assert kept == [workflow._check_digest(cfg) for cfg in reversed(configs[1:])]  # the most recent first
    for cfg in configs[1:]:
        workflow.check_cases(cfg)
    assert len(calls) == len(configs)
    workflow.check_cases(configs[0])  # the oldest was dropped: checked again
    assert len(calls) == len(configs) + 1


def test_a_failed_check_is_repeated(tmp_path, monkeypatch):
    calls = []
    monkeypatch.setattr(workflow, "_check_cases", lambda cfg: calls.append(cfg) or "config x: bad")
    monkeypatch.setattr(workflow, "CHECKED", str(tmp_path / "checked"))
    assert workflow.check_cases({}) == "config x: bad" and workflow.check_cases({}) == "config x: bad"
    assert len(calls) == 2


def test_the_check_digest_follows_a_case_file(tmp_path, monkeypatch):
    for sub in ("cases", "workflow/studies", "src/dustysph"):
        (tmp_path / sub).mkdir(parents=True)
    (tmp_path / "cases" / "a.yaml").write_text("x: 1\n")
    monkeypatch.setattr(workflow.paths, "ROOT", tmp_path)
    monkeypatch.setattr(workflow.paths, "STUDY_DECLARATIONS", tmp_path / "workflow" / "studies")
    before = workflow._check_digest({})
    (tmp_path / "cases" / "a.yaml").write_text("x: 2\n")
    assert workflow._check_digest({}) != before
