"""The provenance record of a workflow run: versions, git commit, the workflow's
tools (Snakemake, matplotlib, typst), the date and the CPU model, and the hash
of every resolved case that was run (from each run's summary.json) and of every
case file.

    python -m dustysph.studies.provenance --results results --out results/provenance.json

The date is the only field that changes from one run to the next on the same
machine. It is ``SOURCE_DATE_EPOCH`` when that is set (the reproducible-builds
convention), else the time of writing, and it lives here only: each run's
summary.json stays byte-deterministic. The report is a pure function of its
input files, so equal results and an equal provenance.json give byte-identical
reports; a rerun from clean with ``SOURCE_DATE_EPOCH`` set gives the same bytes
again (on the same kind of CPU).
"""

from __future__ import annotations

import argparse
import datetime
import hashlib
import json
import os
import platform
from importlib import metadata
from pathlib import Path

from ..io import provenance
from ..layout import CASES
from . import base

WORKFLOW_TOOLS = ("snakemake", "matplotlib", "typst")


def _version(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


def cpu_model(cpuinfo: Path = Path("/proc/cpuinfo")) -> str:
    """The CPU's model name (Linux /proc/cpuinfo), else what the platform module knows."""
    try:
        for line in cpuinfo.read_text(errors="replace").splitlines():
            key, _, value = line.partition(":")
            if key.strip() in ("model name", "Model", "Processor") and value.strip():
                return value.strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


def run_date(environ=os.environ) -> str:
    """UTC date and time of this record: SOURCE_DATE_EPOCH if set, else now (ISO 8601)."""
    epoch = environ.get("SOURCE_DATE_EPOCH")
    when = (datetime.datetime.fromtimestamp(int(epoch), datetime.timezone.utc) if epoch
            else datetime.datetime.now(datetime.timezone.utc))
    return when.replace(microsecond=0).isoformat()


def collect(results: Path, environ=os.environ) -> dict:
    info = provenance()
    info.pop("platform", None)  # the report is about the method, and must build identically elsewhere
    info.update({tool: _version(tool) for tool in WORKFLOW_TOOLS})
    info.update({"date": run_date(environ), "cpu": cpu_model()})
    runs = {}
    for summary in sorted((results / "runs").glob("*/*/summary.json")):
        s = json.loads(summary.read_text())
        runs[f"{summary.parent.parent.name}/{summary.parent.name}"] = "sha256:" + s["case_hash"][:16]
    cases = {p.name: "sha256:" + hashlib.sha256(p.read_bytes()).hexdigest()[:16] for p in sorted(CASES.glob("*.yaml"))}
    return {**info, "case_files": cases, "runs": runs}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m dustysph.studies.provenance")
    p.add_argument("--results", default="results", type=Path)
    p.add_argument("--out", default="results/provenance.json", type=Path)
    a = p.parse_args(argv)
    base.write_json(a.out, collect(a.results))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
