"""report/build.py: the fixture report builds, reproducibly, and bad input fails cleanly."""

import importlib.util
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
FIXTURE = REPO / "tests" / "data" / "report"

_spec = importlib.util.spec_from_file_location("report_build", REPO / "report" / "build.py")
build = importlib.util.module_from_spec(_spec)
sys.modules["report_build"] = build  # dataclasses look their module up here
_spec.loader.exec_module(build)


def argv(data: Path, out: Path) -> list[str]:
    return ["--manifest", str(data / "report.yaml"), "--claims", str(data / "claims.yaml"),
            "--metrics", str(data / "metrics"), "--provenance", str(data / "provenance.json"),
            "--root", str(data), "--html", str(out / "r.html"), "--pdf", str(out / "r.pdf"),
            "--build-dir", str(out / "build")]


@pytest.fixture(scope="module")
def two_builds(tmp_path_factory):
    """The fixture report built twice, into different directories."""
    outs = [tmp_path_factory.mktemp(name) for name in ("first", "second")]
    for out in outs:
        assert build.main(argv(FIXTURE, out)) == 0
    return outs


def test_builds_are_byte_identical(two_builds):
    a, b = two_builds
    assert (a / "r.html").read_bytes() == (b / "r.html").read_bytes()
    assert (a / "r.pdf").read_bytes() == (b / "r.pdf").read_bytes()
    assert (a / "r.pdf").read_bytes().startswith(b"%PDF-")
    assert b"CreationDate" not in (a / "r.pdf").read_bytes()
    assert sorted(p.name for p in a.iterdir()) == ["build", "r.html", "r.pdf"]  # no temporaries


def test_html_is_self_contained(two_builds):
    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    assert html.count('src="data:image/png;base64,') == 1
    assert not re.search(r"<script|<link|(src|href)=\"(?!data:|#)", html)


def test_html_claims_tables_carry_the_verdicts(two_builds):
    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    expected = {"table1-two-stage-k0p1": "reproduced", "table1-backward-euler-k0p1": "explained",
                "waves-speed-paper": "explained", "layer-rear-kink": "not reproduced"}
    for cid, verdict in expected.items():
        row = re.search(rf'<tr id="claim-{cid}">(.*?)</tr>', html, re.S).group(1)
        assert f'<span class="verdict v-{verdict.replace(" ", "-")}">{verdict}</span>' in row
    headers = "<th>claim</th><th>paper</th><th>theory</th><th>ours</th><th>error</th><th>tolerance</th><th>verdict</th>"
    assert html.count(headers) == 3  # one claims table per section with claims
    summary = html[html.index('id="summary"'):html.index('id="drag-one-particle"')]
    assert ('<th>all</th><th class="num">4</th><th class="num">2</th><th class="num">0</th><th class="num">1</th>'
            '<th class="num">7</th>') in summary  # reproduced, explained, refuted, not reproduced, total


def test_text_numbers_come_from_metrics_and_markup_is_escaped(two_builds):
    out = two_builds[0]
    html = (out / "r.html").read_text(encoding="utf-8")
    assert "v = 0.4012 after three steps" in html and "e^(−t/τ) = 0.4066" in html
    assert "<em>two-stage</em>" in html and "moves as a unit: true" in html
    assert "#hash, $dollar, [brackets], &lt;angle&gt;, @at, a_b, 2*3 = 6" in html
    assert "<td>packages.numpy</td><td>1.26.4</td>" in html and "<td>git_dirty</td><td>false</td>" in html
    typ = (out / "build" / "r.typ").read_text(encoding="utf-8")
    assert r"\#hash, \$dollar, \[brackets\], \<angle\>, \@at, a\_b, 2\*3 \= 6 and \/\/ slashes" in typ
    assert "#emph[two" in typ


@pytest.mark.parametrize("x, sig, text", [
    (0.7, 3, "0.700"), (0.40123, 4, "0.4012"), (100, 3, "100"), (0.003, 3, "0.00300"),
    (1.2345e-5, 3, "1.23×10⁻⁵"), (123456789, 2, "1.2×10⁸"), (-2.5, 2, "-2.5"),
])
def test_fmt_significant_figures(x, sig, text):
    assert build.fmt(x, sig) == text


def test_fmt_rejects_non_numbers():
    with pytest.raises(TypeError):
        build.fmt(True)


def broken_copy(tmp_path, file, old, new):
    data = tmp_path / "data"
    shutil.copytree(FIXTURE, data)
    path = data / file
    text = path.read_text(encoding="utf-8")
    assert old in text
    path.write_text(text.replace(old, new), encoding="utf-8")
    return data


@pytest.mark.parametrize("file, old, new, message", [
    ("report.yaml", "sections:", "sections: [", "invalid YAML"),
    ("report.yaml", "    figures:", "    figure:", "section 'waves': unknown key 'figure'"),
    ("report.yaml", "m.waves.c_measured_stated", "m.waves.c_nope",
     "section 'waves' paragraph 1: no metric 'waves.c_nope'"),
    ("report.yaml", "m.table1.pair_order", "m.tableX.pair_order", "no metrics file for study 'tableX'"),
    ("report.yaml", "figures/wave_profile.png", "figures/missing.png", "missing.png"),
    ("report.yaml", "- id: dust-layer", "- id: dust-layers", "claim 'layer-relative-velocity': section 'dust-layer'"),
    ("claims.yaml", "ours: layer.rear_kink", "ours: layer.rear_kinks", "claim 'layer-rear-kink' (ours)"),
    ("provenance.json", '"python"', 'python', "provenance"),
])
def test_bad_input_exits_2_and_writes_nothing(tmp_path, capsys, file, old, new, message):
    data = broken_copy(tmp_path, file, old, new)
    out = tmp_path / "out"
    assert build.main(argv(data, out)) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and message in err
    assert not out.exists()


def test_bad_manifest_from_the_command_line(tmp_path):
    data = broken_copy(tmp_path, "report.yaml", "title:", "titel:")
    out = tmp_path / "out"
    out.mkdir()
    proc = subprocess.run([sys.executable, str(REPO / "report" / "build.py"), *argv(data, out)],
                          capture_output=True, text=True, cwd=REPO)
    assert proc.returncode == 2
    assert proc.stderr.startswith("error: ") and proc.stderr.count("\n") == 1
    assert "Traceback" not in proc.stderr and "unknown key 'titel'" in proc.stderr
    assert list(out.iterdir()) == []
