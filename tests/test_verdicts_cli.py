"""`dustysph verdicts results/claims.csv`: one line per section, the total, where the report is; the
counts are the report's (dustysph.verdicts.tally, on dustysph.claims.reproduced_groups)."""

from __future__ import annotations

import csv

import pytest

from dustysph import verdicts
from dustysph.claims import reproduced_groups

COLUMNS = ["id", "section", "verdict", "robust", "holds_for", "error", "tolerance", "compare"]
ROWS = [("a1", "alpha", "reproduced", "true", ""), ("a2", "alpha", "reproduced", "false", ""),
        ("a3", "alpha", "not reproduced", "true", ""), ("b1", "beta", "reproduced", "false", r"$h/\Delta x \in \{2\}$"),
        ("b2", "beta", "reproduced", "n/a", ""), ("b3", "beta", "refuted", "true", ""),
        ("b4", "beta", "explained", "false", "")]


@pytest.fixture
def claims_csv(tmp_path):
    path = tmp_path / "claims.csv"
    with path.open("w", encoding="utf-8", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        w.writerows([list(r) + ["0.1", "1", "abs"] for r in ROWS])
    return path


def test_one_line_per_section_then_the_total_then_the_report(claims_csv, tmp_path, cli_main):
    report = tmp_path / "r.html"
    report.write_text("<html></html>", encoding="utf-8")
    rc, out, err = cli_main(["verdicts", str(claims_csv), "--report", str(report)])
    assert rc == 0 and err == ""
    lines = out.splitlines()
    assert lines == [
        "alpha    3 claims: 2 reproduced (1 robust, 1 fragile), 1 not reproduced",
        "beta     4 claims: 2 reproduced (1 conditional, 1 nothing varies), 1 explained, 1 refuted",
        "all      7 claims: 4 reproduced (1 robust, 1 fragile, 1 conditional, 1 nothing varies), 1 explained, "
        "1 refuted, 1 not reproduced",
        f"the report: {report}",
    ]
    assert "$" not in out and "\\" not in out  # the terminal reads no maths markup (claims.csv's holds_for has it)


def test_the_counts_are_reproduced_groups(claims_csv):
    rows = verdicts.read(claims_csv)
    counts = verdicts.tally(rows)
    groups = reproduced_groups(rows)
    assert {k: counts[k] for k in groups} == groups
    assert counts["total"] == len(ROWS) == sum(counts[k] for k, _, _ in verdicts.COLUMNS if k != "total")


def test_no_report_yet_is_said(claims_csv, tmp_path, cli_main):
    rc, out, _ = cli_main(["verdicts", str(claims_csv), "--report", str(tmp_path / "none.html")])
    assert rc == 0 and out.splitlines()[-1] == f"no report built yet ({tmp_path / 'none.html'})"


@pytest.mark.parametrize("text, problem", [(None, "No such file"), ("id,verdict\nx,reproduced\n", "no column section")])
def test_bad_verdicts_file_is_one_error_line(tmp_path, cli_main, text, problem):
    path = tmp_path / "claims.csv"
    if text is not None:
        path.write_text(text, encoding="utf-8")
    rc, out, err = cli_main(["verdicts", str(path)])
    assert rc == 2 and out == "" and err.startswith("error: claims: ") and problem in err
    assert len(err.strip().splitlines()) == 1
