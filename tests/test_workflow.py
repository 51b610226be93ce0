"""The Snakemake workflow: the dry run and the linter are clean (no results/ needed)."""

import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.skipif(shutil.which("snakemake") is None, reason="snakemake not installed")


@pytest.fixture
def snakemake(project_snakemake):
    # --nolock: dry runs only, and the suite runs on several workers at once (pytest-xdist), whose
    # dry runs in the same project would otherwise find it locked by one another
    return lambda *args: project_snakemake("--nolock", *args)


def test_dry_run_plans_the_report(snakemake):
    r = snakemake("-n", "--forceall", "--quiet", "rules")
    assert r.returncode == 0, r.stderr[-2000:]
    out = r.stdout + r.stderr
    for rule in ("study_table1", "study_two_streams", "figures_two_streams", "robustness_two_streams", "claims",
                 "report"):
        assert rule in out


def test_lint_is_clean(snakemake):
    r = snakemake("--lint")
    # --lint exits non-zero when it has findings; the only finding we accept is the advice to add
    # conda/container environments, which this project replaces with pyproject.toml.
    text = r.stdout + r.stderr
    findings = [l for l in text.splitlines() if l.strip().startswith("*") and "conda" not in l.lower()
                and "container" not in l.lower() and "Specify" not in l]
    assert not findings, text[-3000:]


def test_a_bad_config_value_fails_the_dry_run_with_one_line(snakemake):
    r = snakemake("-n", "--config", "two_streams={K: [ten]}")
    assert r.returncode == 2
    errors = [l for l in (r.stdout + r.stderr).splitlines() if "error" in l.lower()]
    assert errors == ["error: config two_streams.K[0]: 'ten' is not of type 'number'"]
    assert "Traceback" not in r.stderr


def test_a_bad_value_in_a_planned_runs_case_fails_the_dry_run_with_one_line(snakemake):
    """A value the study's config schema takes (a positive h/dx) but that makes one of its runs an invalid
    case: the run it plans is named, with the case file and the key."""
    r = snakemake("-n", "--config", "waves={h_factors: [1, 1.2, 11]}")
    assert r.returncode == 2
    errors = [l for l in (r.stdout + r.stderr).splitlines() if "error" in l.lower()]
    assert errors == ["error: config study waves.runs.consistent_h11: cases/waves.yaml: kernel.h_factor: "
                      "must be <= 10.0, got 11"]


def test_a_config_for_no_study_fails_the_dry_run_with_one_line(snakemake):
    r = snakemake("-n", "--config", "drag={two_streams: {K: [10, 100, 1000]}}")  # the old form of the override
    assert r.returncode == 2
    errors = [l for l in (r.stdout + r.stderr).splitlines() if "error" in l.lower()]
    assert len(errors) == 1 and errors[0].startswith("error: config drag: not a study")


def test_a_config_override_reaches_the_study(snakemake):
    r = snakemake("-n", "--forceall", "--printshellcmds", "--config", "two_streams={K: [10, 100, 1000]}")
    assert r.returncode == 0, r.stderr[-2000:]
    out = r.stdout + r.stderr
    # the JSON the two-streams study's measure, vary and figures steps get as --config (its runs at
    # K = 100 follow from it: tests/test_two_streams.py)
    # (a step's module and arguments, started by the fork server's client: dustysph.forkserver)
    assert "python -I src/dustysph/forkserver.py dustysph.studies measure --declaration" \
        " workflow/studies/two_streams.yaml --config '{\"K\":[10,100,1000]}'" in out



def test_no_shell_line_reads_a_name_the_rule_loop_changes():
    """Snakemake evaluates a shell directive's text again when the job runs, with the Snakefile's names as they
    are then: one made by a loop over the declarations (``_env``, ``_python``) is the last declaration's by
    then, so the timing studies ran with another study's thread counts. What differs by study reaches the
    shell line through ``params`` (``{params.env}``); an f-string there may name only constants (SERVED)."""
    import re

    loop_name = re.compile(r"""f["'][^"']*\{_\w+""")
    found = []
    for smk in sorted((ROOT / "workflow" / "rules").glob("*.smk")):
        lines = smk.read_text().splitlines()
        for n, line in enumerate(lines):
            if line.strip() != "shell:":
                continue
            indent = len(line) - len(line.lstrip())
            for k in range(n + 1, len(lines)):
                body = lines[k]
                if body.strip() and len(body) - len(body.lstrip()) <= indent:
                    break
                if loop_name.search(body):
                    found.append(f"{smk.name}:{k + 1}: {body.strip()}")
    assert not found, found
