"""`snakemake --report` carries every figure of the report, with its caption (after the workflow ran).

Like tests/test_report_pdf.py this needs the workflow's results, so it runs where the workflow
has built the report (CI runs the workflow first) and is skipped on a bare checkout.
"""

import re
import shutil
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BUILT = (ROOT / "report" / "dustysph.pdf").exists() and (ROOT / ".snakemake").is_dir()


@pytest.mark.skipif(shutil.which("snakemake") is None or not BUILT, reason="the workflow has not run here")
def test_snakemake_report_carries_every_figure_and_table_of_the_report(project_snakemake, tmp_path):
    out = tmp_path / "snakemake-report.zip"  # the files as they are, zipped: the .html form base64-embeds 17 MB
    res = project_snakemake("--report", str(out), timeout=300)
    assert res.returncode == 0, res.stderr[-2000:]
    added = set(re.findall(r"^Adding (\S+) \(", res.stdout + res.stderr, flags=re.M))
    sections = "\n".join(p.read_text(encoding="utf-8") for p in sorted((ROOT / "report" / "sections").glob("*.yaml"))
                         + sorted((ROOT / "workflow" / "studies").glob("*.yaml")))  # the declared studies' sections
    shown = set(re.findall(r"path: results/(?:figures|tables)/([\w.-]+\.(?:svg|png|csv))", sections))
    assert shown and shown <= added, sorted(shown - added)
    assert {"dustysph.html", "dustysph.pdf", "claims.csv"} <= added
    # under 5 MB to download and open (the report's figures are SVG; the HTML form is 17 MB of base64)
    assert out.stat().st_size < 5e6, out.stat().st_size
    with zipfile.ZipFile(out) as z:
        main = [n for n in z.namelist() if n.endswith("/report.html")]
        html = z.read(main[0]).decode("utf-8", errors="replace")
    # its introduction (workflow/report/workflow.rst) names every topic of the report
    # (its text sits JSON-escaped in a script: "h/Δx" reads "h/\\u0394x", so the topic is matched without it)
    for topic in ("drag only", "waves", "falling dust layer", "two and three dimensions", "convergence at fixed h/",
                  "speed against accuracy", "beyond the paper"):
        assert topic in html, topic
    # every study's figures and tables carry the study caption (workflow/report/study.rst), which sends the
    # reader to the declaration's report section
    assert "A figure or table of a declared study" in html
