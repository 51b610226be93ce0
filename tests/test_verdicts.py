"""Every claim's verdict and robust flag, pinned: a change that flips a verdict fails CI until the
baseline is regenerated (python -m pytest tests/test_verdicts.py --force-regen) and the commit says why.

Checked whenever results/claims.csv exists, as it does in .ci/run after the workflow; skipped otherwise
(the tests must also run without results/).
"""

import csv
from pathlib import Path

import pytest

from dustysph.claims import VERDICTS

CLAIMS_CSV = Path(__file__).resolve().parents[1] / "results" / "claims.csv"


@pytest.mark.skipif(not CLAIMS_CSV.is_file(), reason="no results/claims.csv: run the workflow first")
def test_verdicts_are_pinned(data_regression):
    rows = list(csv.DictReader(CLAIMS_CSV.open(encoding="utf-8")))
    assert rows and all(r["verdict"] in VERDICTS for r in rows)
    assert all(r["robust"] in ("true", "false", "n/a") for r in rows)  # n/a: robustness {none: why}
    data_regression.check({r["id"]: {"verdict": r["verdict"], "robust": {"true": True, "false": False}.get(r["robust"], "n/a")}
                           for r in rows})
