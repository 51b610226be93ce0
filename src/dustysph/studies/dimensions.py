"""The claim that the method generalises to two and three dimensions (Monaghan 1997, section 9).

    python -m dustysph.studies.dimensions --out results

The suite's tests run in 1D only; until the 2D/3D tests exist (issue 11) the
metric is written as unmeasured, with that reason, so the claim's row stands
in the report as ``not reproduced`` and says why.  Issue 11 replaces this
module's measurement.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from . import base

REASON = "not yet measured: the suite runs 1D only"


def declared_metrics(config: dict | None = None) -> dict[str, set[str]]:
    return {"dimensions": {"generalisation_2d3d"}}


def compute() -> dict:
    m = {}
    base.unmeasured(m, "generalisation_2d3d", REASON)
    return m


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m dustysph.studies.dimensions")
    p.add_argument("--out", default="results", type=Path)
    a = p.parse_args(argv)
    return base.study_main("dimensions", a.out, lambda: base.write_metrics(
        a.out, "dimensions", compute(), declared_metrics()["dimensions"]))


if __name__ == "__main__":
    raise SystemExit(main())
