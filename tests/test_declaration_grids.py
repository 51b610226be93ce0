"""Grids of a study declaration (dustysph.studies.declaration): an axis's values from the study's config."""

import textwrap
from pathlib import Path

import pytest

from dustysph.paths import CASES
from dustysph.studies import declaration


@pytest.fixture(autouse=True)
def _in_tmp(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # a declaration is named relative to the working directory


def _toy(values: str) -> Path:
    path = Path("toy.yaml")
    path.write_text(textwrap.dedent(f"""\
        description: "a toy"
        measure: dustysph.studies.waves
        case: {CASES / "waves.yaml"}
        config: {{hs: [1, 1.5]}}
        grids:
          sweep:
            label: "h{{h}}"
            axes:
              h: {{key: kernel.h_factor, values: {values}}}
        """), encoding="utf-8")
    return path


def test_an_axis_takes_its_values_from_the_config_and_a_config_override_changes_the_runs():
    path = _toy("{config: hs}")
    assert declaration.load(path)["runs"] == {"h1": {"kernel.h_factor": 1}, "h1p5": {"kernel.h_factor": 1.5}}
    assert list(declaration.load(path, config={"hs": [2]})["runs"]) == ["h2"]


def test_a_mapping_with_a_label_config_beside_others_is_a_mapping_of_labels():
    runs = declaration.load(_toy("{config: 1.2, other: 1.4}"))["runs"]
    assert runs == {"hconfig": {"kernel.h_factor": 1.2}, "hother": {"kernel.h_factor": 1.4}}


def test_a_config_name_that_is_not_a_list_is_refused_with_one_line():
    with pytest.raises(ValueError, match=r"grids.sweep.axes.h: config 'nope' is not a non-empty list"):
        declaration.load(_toy("{config: nope}"))


def _toy_large(extra: str) -> Path:
    path = Path("toy_large.yaml")
    path.write_text(textwrap.dedent(f"""\
        description: "a toy"
        case: {CASES / "dustybox.yaml"}
        runs:
          n8: {{gas.n: 8, dust.n: 8}}
        metrics: [summed_rate]
        """) + textwrap.dedent(extra), encoding="utf-8")
    return path


def test_a_large_build_adds_the_large_added_runs_and_their_glasses_and_only_it():
    path = _toy_large("""\
        large_runs: {n8: {gas.n: 12, dust.n: 12}}
        large_added_runs: {n16: {gas.n: 16, dust.n: 16}}
        large_glasses: {g16: {domain.dim: 2, gas.n: 16, dust.n: 16, layout.kind: glass}}
        """)
    small, large = declaration.load(path), declaration.load(path, large=True)
    assert small["runs"] == {"n8": {"gas.n": 8, "dust.n": 8}} and small["glasses"] == {}
    assert large["runs"] == {"n8": {"gas.n": 12, "dust.n": 12}, "n16": {"gas.n": 16, "dust.n": 16}}
    assert list(large["glasses"]) == ["g16"]


@pytest.mark.parametrize("extra, message", [
    ("large_added_runs: {n8: {gas.n: 16}}\n", "large_added_runs: 'n8' is a run already"),
    ("large_runs: {n16: {gas.n: 16}}\n", "large_runs: 'n16' replaces no run of the same label"),
])
def test_a_large_run_that_clashes_or_replaces_nothing_is_refused_with_one_line(extra, message):
    with pytest.raises(ValueError, match=message):
        declaration.load(_toy_large(extra))
