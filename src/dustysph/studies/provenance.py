"""The provenance record of a workflow run: versions, git commit, and the hash of
every resolved case that was run (from each run's summary.json) and of every
case file.

    python -m dustysph.studies.provenance --results results --out results/provenance.json
"""

from __future__ import annotations

import argparse
import hashlib
import json
from pathlib import Path

from ..io import provenance
from ..layout import CASES
from . import base


def collect(results: Path) -> dict:
    info = provenance()
    info.pop("platform", None)  # the report is about the method, and must build identically elsewhere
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
