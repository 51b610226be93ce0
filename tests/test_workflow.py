"""The Snakemake workflow: the dry run and the linter are clean (no results/ needed)."""

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.skipif(shutil.which("snakemake") is None, reason="snakemake not installed")


def snakemake(*args, cwd=ROOT):
    return subprocess.run(["snakemake", *args], cwd=cwd, capture_output=True, text=True, timeout=120)


def test_dry_run_plans_the_report():
    r = snakemake("-n", "--forceall", "--quiet", "rules")
    assert r.returncode == 0, r.stderr[-2000:]
    out = r.stdout + r.stderr
    for rule in ("run_case", "table1", "two_streams_figures", "claims", "report"):
        assert rule in out


def test_lint_is_clean():
    r = snakemake("--lint")
    # --lint exits non-zero when it has findings; the only finding we accept is the advice to add
    # conda/container environments, which this project replaces with pyproject.toml.
    text = r.stdout + r.stderr
    findings = [l for l in text.splitlines() if l.strip().startswith("*") and "conda" not in l.lower()
                and "container" not in l.lower() and "Specify" not in l]
    assert not findings, text[-3000:]
