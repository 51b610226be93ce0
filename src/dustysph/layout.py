"""The one module that knows the folder layout of generated results."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]  # the repository (editable install)
CASES = ROOT / "cases"
RESULTS = ROOT / "results"
RUNS = RESULTS / "runs"          # runs/<case>/<variant>/{particles.csv,summary.json}
METRICS = RESULTS / "metrics"    # metrics/<study>.json, the numbers the claims and the report quote
FIGURES = RESULTS / "figures"    # figures/<name>.svg and <name>.csv (the data it draws)
TABLES = RESULTS / "tables"      # tables/<name>.csv
LOGS = RESULTS / "logs"          # logs/<rule>/<wildcards>.log
REPORT = ROOT / "report"
PAPER_DATA = Path(__file__).resolve().parent / "data"  # the paper's reported numbers, labelled as such


def variant_name(overrides: dict) -> str:
    """A stable directory name for a set of --set overrides: key=value joined by commas, sorted."""
    if not overrides:
        return "default"
    return ",".join(f"{k}={v}" for k, v in sorted(overrides.items()))


def parse_variant(name: str) -> dict:
    """Inverse of :func:`variant_name`."""
    if name == "default":
        return {}
    return dict(item.split("=", 1) for item in name.split(","))


def set_args(variant: str) -> str:
    """`--set` arguments of a variant directory name (key=value,key=value), shell-quoted."""
    import shlex

    return " ".join(f"--set {shlex.quote(k + '=' + v)}" for k, v in sorted(parse_variant(variant).items()))
