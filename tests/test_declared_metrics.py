"""Every claim and every number of the report's text resolves against the metrics the studies declare.

Nothing is run: each study declares the names it writes (``metric_names(decl)`` of its module, and its
robustness file's names), checked against what it actually writes by ``records.write_metrics``, so a
renamed or removed metric fails here, not in the middle of the workflow.
"""

from pathlib import Path

import jinja2
import pytest
import yaml
from jinja2 import nodes

from dustysph import claims as cl
from dustysph.studies import engine
from dustysph.workflow import declarations

ROOT = Path(__file__).resolve().parents[1]


def workflow_config() -> dict:
    """The workflow's default configuration, as the Snakefile loads it."""
    return yaml.safe_load((ROOT / "config" / "config.yaml").read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def declared() -> dict[str, set[str]]:
    """Every metrics file's names: each study's (``workflow/studies/*.yaml``: ``metric_names`` of its
    module) and its robustness file's."""
    config, out = workflow_config(), {}
    # the declared studies (workflow/studies/*.yaml): their metrics and their robustness files
    for name, decl in declarations(config).items():
        files = {name: engine.metric_names(decl)}
        if "robustness" in decl:
            files[f"robustness_{name}"] = engine.robustness_names(decl)
        for stem, names in files.items():
            assert stem not in out, f"metrics file {stem} declared twice"
            out[stem] = set(names)
    return out


def check_ref(declared, ref: str, where: str) -> None:
    m = cl._METRIC_REF.match(ref)
    assert m, f"{where}: bad reference {ref!r}"
    assert m["study"] in declared, f"{where}: no study declares metrics file '{m['study']}' ({ref})"
    assert m["key"] in declared[m["study"]], f"{where}: '{m['study']}' declares no metric '{m['key']}' ({ref})"


def metric_refs(template: str) -> list[str]:
    """Every m.study.key (or m.study['key']) a Jinja2 template reads."""
    env = jinja2.Environment()
    refs = []

    def walk(node):
        if isinstance(node, (nodes.Getattr, nodes.Getitem)):
            inner = node.node
            if isinstance(inner, (nodes.Getattr, nodes.Getitem)) and isinstance(inner.node, nodes.Name) \
                    and inner.node.name == "m":
                study = inner.attr if isinstance(inner, nodes.Getattr) else inner.arg.value
                key = node.attr if isinstance(node, nodes.Getattr) else node.arg.value
                refs.append(f"{study}.{key}")
                return
        for child in node.iter_child_nodes():
            walk(child)

    walk(env.parse(template))
    return refs


CLAIMS = cl.load_claims(ROOT / "report" / "claims")


@pytest.mark.parametrize("row", CLAIMS, ids=[r["id"] for r in CLAIMS])
def test_every_claim_resolves_against_the_declarations(declared, row):
    refs = cl._refs(row)
    for what, ref in refs.items():
        check_ref(declared, ref, f"claim '{row['id']}' ({what})")
    if "where" in row:
        check_ref(declared, row["where"], f"claim '{row['id']}' (where)")
    for ref in metric_refs(row.get("note", "")):
        check_ref(declared, ref, f"claim '{row['id']}' (note)")
    rob = row["robustness"]  # every row states its robustness (claims.CLAIM_SCHEMA)
    if "none" not in rob:
        for v in cl.row_variations(row):  # the robustness variations and the scanned values
            for what, ref in cl._refs(row, v).items():
                check_ref(declared, ref, f"claim '{row['id']}' ({what} under {v})")
        for key, scan in rob.get("scans", {}).items():
            if "semi_discrete" in scan:
                check_ref(declared, scan["semi_discrete"], f"claim '{row['id']}' (scans.{key}.semi_discrete)")
        for axis, levels in rob.get("convergence", {}).items():
            for level in levels:
                if level != "base":
                    check_ref(declared, cl._variant_ref(row["ours"], rob["from"], level),
                              f"claim '{row['id']}' (convergence in {axis})")


def report_texts():
    manifest = yaml.safe_load((ROOT / "report" / "report.yaml").read_text(encoding="utf-8"))
    for i, text in enumerate(manifest["introduction"]):
        yield f"introduction {i + 1}", text
    for entry in manifest["sections"]:
        if "declared" in entry:
            sections = [s for p in sorted((ROOT / "report" / entry["declared"]).glob("*.yaml"))
                        for s in yaml.safe_load(p.read_text(encoding="utf-8")).get("report", [])]  # any order will do
        else:
            sections = yaml.safe_load((ROOT / "report" / entry["include"]).read_text(encoding="utf-8"))
        for s in sections:
            for i, text in enumerate(s.get("paragraphs", [])):
                yield f"section '{s['id']}' paragraph {i + 1}", text
            for kind in ("figures", "tables"):
                for item in s.get(kind, []):
                    yield f"section '{s['id']}' {kind} {item['path']}", item["caption"]


TEXTS = list(report_texts())


@pytest.mark.parametrize("where, text", TEXTS, ids=[w for w, _ in TEXTS])
def test_every_number_in_the_sections_resolves_against_the_declarations(declared, where, text):
    for ref in metric_refs(text):
        check_ref(declared, ref, where)


def test_the_resolver_finds_what_a_template_reads():
    assert metric_refs("{{ m.a.b | fmt(2) }} and {{ (1 / m.c.d) }} {{ m.e['f@g'] }}") == ["a.b", "c.d", "e.f@g"]


def test_a_renamed_metric_is_caught(declared):
    with pytest.raises(AssertionError, match="declares no metric 'pulse_speed_renamed'"):
        check_ref(declared, "waves.pulse_speed_renamed", "test")


@pytest.mark.parametrize("row", CLAIMS, ids=[r["id"] for r in CLAIMS])
def test_every_cited_test_exists(row):
    """A claim's checked_in names tests that exist (no dangling citation)."""
    import re

    for path, name in re.findall(r"(tests/[A-Za-z0-9_]+\.py)(?:::([A-Za-z0-9_]+))?", row["checked_in"]):
        assert (ROOT / path).is_file(), f"claim '{row['id']}' cites {path}, which does not exist"
        if name:
            assert re.search(rf"^def {name}\b", (ROOT / path).read_text(encoding="utf-8"), re.M), \
                f"claim '{row['id']}' cites {path}::{name}, which does not exist"
