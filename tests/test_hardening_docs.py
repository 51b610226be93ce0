"""cases/README.md is generated from the schema and must be current; the schema documents every key."""

from __future__ import annotations

from pathlib import Path

import pytest

from dustysph import cli, schema
from dustysph.docs import case_reference_markdown
from dustysph.scenes import SCENES

README = Path(__file__).resolve().parents[1] / "cases" / "README.md"


def test_case_reference_is_current():
    assert README.read_text() == case_reference_markdown(), (
        "cases/README.md is stale: regenerate it with `dustysph schema --markdown > cases/README.md`")


def test_schema_command_prints_the_reference(capsys):
    assert cli.main(["schema", "--markdown"]) == 0
    assert capsys.readouterr().out == case_reference_markdown()


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_every_key_is_described_and_documented(scene):
    text = README.read_text()
    full = schema.build_schema(SCENES[scene].PARAMS)
    required = {"scene.name"}
    for key, sub in schema.walk(full):
        assert sub.get("description"), f"{key} has no description"
        assert "default" in sub or key in required, f"{key} has neither a default nor is required"
        assert f"`{key}`" in text, f"{key} is missing from cases/README.md"
        if sub.get("type") in ("number", "integer", ["number", "null"], ["integer", "null"]):
            for bound in ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"):
                if bound in sub:
                    assert str(sub[bound]) in text


def test_every_section_forbids_unknown_keys():
    def sections(node, path="case"):
        if node.get("type") == "object":
            yield path, node
            for k, sub in node.get("properties", {}).items():
                yield from sections(sub, f"{path}.{k}")

    for name, module in SCENES.items():
        for path, node in sections(schema.build_schema(module.PARAMS)):
            assert node.get("additionalProperties") is False, f"{name}: {path} accepts unknown keys"
