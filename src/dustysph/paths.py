"""The one module that knows the folder layout: where cases, generated results and the report live.

The studies (``--out results``) and the workflow rules (``workflow/rules/*.smk``) both name their
files through these functions, so a file is named in one place.  Every function takes the results
folder (default ``results``, relative to the repository, as the rules and the studies' ``--out``
use it) and returns a path under it; ``rel`` turns a path into the repository-relative string a
Snakemake rule names.
"""

from __future__ import annotations

import shlex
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
STUDY_DECLARATIONS = ROOT / "workflow" / "studies"  # <study>.yaml: what a declared study runs and shows
PAPER_DATA = Path(__file__).resolve().parent / "data"  # the paper's reported numbers, labelled as such


def tables_dir(results="results") -> Path:
    return Path(results) / "tables"


def figures_dir(results="results") -> Path:
    return Path(results) / "figures"


def metrics_file(stem: str, results="results") -> Path:
    return Path(results) / "metrics" / f"{stem}.json"


def table_file(name: str, results="results") -> Path:
    return tables_dir(results) / f"{name}.csv"


def figure_file(name: str, results="results", ext: str = "svg") -> Path:
    return figures_dir(results) / f"{name}.{ext}"


def digest_file(name: str, results="results") -> Path:
    return Path(results) / "digests" / f"{name}.json"


def log_file(name: str, results="results") -> Path:
    return Path(results) / "logs" / f"{name}.log"


def benchmark_file(name: str, results="results") -> Path:
    """Snakemake's ``benchmark:`` record of a timing rule."""
    return Path(results) / "benchmarks" / f"{name}.tsv"


def run_dir(case: str, variant: str, results="results") -> Path:
    return Path(results) / "runs" / case / variant


def robustness_part(topic: str, part: str, results="results") -> Path:
    """One part of a topic's robustness reruns, before ``merge`` joins them."""
    return Path(results) / "robustness" / f"{topic}_{part}.json"


def glass_file(study: str, name: str, results="results") -> Path:
    """A relaxed particle set a study's runs start on (made by its own rule, ``dustysph glass``)."""
    return Path(results) / "glass" / study / f"{name}.glass"


def claims_file(results="results") -> Path:
    return Path(results) / "claims.csv"


def provenance_file(results="results") -> Path:
    return Path(results) / "provenance.json"


def rel(path) -> str:
    """A path as the repository-relative POSIX string a rule names (relative paths are kept as they are)."""
    path = Path(path)
    return (path.relative_to(ROOT) if path.is_absolute() else path).as_posix()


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
    return " ".join(f"--set {shlex.quote(k + '=' + v)}" for k, v in sorted(parse_variant(variant).items()))
