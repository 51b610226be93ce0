"""report/build.py: the fixture report builds, reproducibly, and bad input fails cleanly."""

import re
import shutil
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

REPO = Path(__file__).resolve().parents[1]
FIXTURE = REPO / "tests" / "data" / "report"

from report_module import build  # noqa: E402  (report/build.py, loaded once)


def argv(data: Path, out: Path) -> list[str]:
    return ["--manifest", str(data / "report.yaml"), "--claims", str(data / "claims.yaml"),
            "--metrics", str(data / "metrics"), "--provenance", str(data / "provenance.json"),
            "--root", str(data), "--html", str(out / "r.html"), "--pdf", str(out / "r.pdf"),
            "--build-dir", str(out / "build")]


def write_verdicts(data: Path, path: Path) -> Path:
    """The claims step's verdicts file (results/claims.csv) for the claims and metrics in ``data``."""
    from dustysph.claims import evaluate, load_claims, write_claims_csv

    write_claims_csv(evaluate(load_claims(data / "claims.yaml"), data / "metrics"), path)
    return path


@pytest.fixture(scope="module")
def verdicts(tmp_path_factory):
    return write_verdicts(FIXTURE, tmp_path_factory.mktemp("verdicts") / "claims.csv")


@pytest.fixture(scope="module")
def two_builds(tmp_path_factory, verdicts):
    """The fixture report built twice, into different directories, with its verdicts file."""
    outs = [tmp_path_factory.mktemp(name) for name in ("first", "second")]
    for out in outs:
        assert build.main(argv(FIXTURE, out) + ["--verdicts", str(verdicts)]) == 0
    return outs


def test_builds_are_byte_identical(two_builds):
    a, b = two_builds
    assert (a / "r.html").read_bytes() == (b / "r.html").read_bytes()
    assert (a / "r.pdf").read_bytes() == (b / "r.pdf").read_bytes()
    assert (a / "r.pdf").read_bytes().startswith(b"%PDF-")
    assert b"CreationDate" not in (a / "r.pdf").read_bytes()
    assert sorted(p.name for p in a.iterdir()) == ["build", "data", "r.html", "r.pdf"]  # no temporaries
    assert sorted(p.relative_to(a).as_posix() for p in (a / "data").rglob("*.*")) == sorted(
        p.relative_to(b).as_posix() for p in (b / "data").rglob("*.*"))


def test_html_is_self_contained(two_builds):
    """Figures inline; the only links out of the file are relative ones to the copies of the data files in the
    report's own data folder (the report folder travels: nothing links into results/ or above it)."""
    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    assert html.count('src="data:image/svg+xml;base64,') == 2  # the glance figure and the section's one
    assert not re.search(r"<script|<link|src=\"(?!data:)", html)
    outside = set(re.findall(r'href="(?!#)([^"]*)"', html))
    assert outside and all(h.startswith("data/") and h.endswith((".csv", ".json")) and ".." not in h for h in outside)
    assert "data/provenance.json" in outside and "data/claims.csv" in outside
    for href in outside:  # they resolve from where the HTML is, to copies of the files
        assert (two_builds[0] / href).is_file(), href
    typ = (two_builds[0] / "build" / "r.typ").read_text(encoding="utf-8")
    pdf_links = set(re.findall(r'#link\("([^"]*)"\)', typ))
    assert pdf_links and all(h.startswith("data/") for h in pdf_links) and "results/" not in "".join(pdf_links)


def test_the_header_records_commit_overrides_and_build_date(tmp_path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1767225600")  # 2026-01-01T00:00:00Z
    assert build.main(argv(FIXTURE, tmp_path)) == 0
    html = (tmp_path / "r.html").read_text(encoding="utf-8")
    facts = re.search(r'<p class="facts">(.*?)</p>', html, re.S).group(1)
    assert "commit 3f9c2a1d0b7e4c6a8f1e2d3c4b5a69788796a5b4" in facts
    assert "config overrides none recorded" in facts and "report built 2026-01-01" in facts


def test_html_claims_tables_carry_the_verdicts(two_builds):
    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    expected = {"table1-two-stage-k0p1": "reproduced", "table1-backward-euler-k0p1": "explained",
                "waves-speed-paper": "explained", "layer-rear-kink": "not reproduced"}
    for cid, verdict in expected.items():
        card = re.search(rf'<article class="claim-card [^"]*" id="claim-{cid}">(.*?)</article>', html, re.S).group(1)
        assert f'<span class="verdict v-{verdict.replace(" ", "-")}">{verdict}</span>' in card.split("</header>")[0]
        assert ('class="would-pass"' in card) == (verdict != "reproduced")  # what would pass, for those not reproduced
    assert html.count('<div class="claim-cards">') == 3  # one set of cards per section with claims
    assert 'class="claims"' not in html  # the cards replace the claims tables
    glance = html[html.index('id="glance"'):html.index('<nav class="toc"')]
    # reproduced robust, fragile, conditional, nothing varies (the fixture's rows), explained, refuted,
    # not reproduced, total
    assert "<tr><th>all</th>" + "".join(f'<th class="num">{n}</th>' for n in (0, 0, 0, 4, 2, 0, 1, 7)) in glance


def test_text_numbers_come_from_metrics_and_markup_is_escaped(two_builds):
    out = two_builds[0]
    html = (out / "r.html").read_text(encoding="utf-8")
    assert "v = 0.4012 after three steps" in html
    assert re.search(r'against <math [^>]*>.*?&#x003C4;.*?</math> = 0.4066 with <math ', html)  # e^{-t/tau}
    assert "<em>two-stage</em>" in html and "moves as a unit: true" in html
    assert "#hash, $dollar, [brackets], &lt;angle&gt;, @at, a_b, 2*3 = 6" in html
    assert "<td>packages</td><td>dustysph 0.1.0;<wbr> numpy 1.26.4;<wbr> typst 0.15.2</td>" in html
    assert "<td>git dirty</td><td>false</td>" in html and "<td>commit</td>" in html
    typ = (out / "build" / "r.typ").read_text(encoding="utf-8")
    assert r"\#hash, \$dollar, \[brackets\], \<angle\>, \@at, a\_b, 2\*3 \= 6 and \/\/ slashes" in typ
    assert "#emph[two" in typ


@pytest.mark.parametrize("x, sig, text", [
    (0.7, 3, "0.700"), (0.40123, 4, "0.4012"), (100, 3, "100"), (0.003, 3, "0.00300"),
    (1.2345e-5, 3, "1.23×10⁻⁵"), (123456789, 2, "1.2×10⁸"), (-2.5, 2, "−2.5"), (-0.00042, 2, "−0.00042"),
])
def test_fmt_significant_figures(x, sig, text):
    """The report's ``fmt`` filter: what its text prints, a negative number with a minus sign (U+2212)."""
    assert build.fmt(x, sig) == text


def test_the_data_keep_the_ascii_hyphen_the_report_prints_a_minus():
    """``dustysph.claims.fmt`` writes the notes of claims.csv, which is data: an ASCII hyphen-minus. The
    report prints the same number with a minus sign, both its own numbers and the text it reads from claims.csv."""
    from dustysph.claims import fmt as data_fmt

    assert data_fmt(-2.5, 2) == "-2.5" and build.fmt(-2.5, 2) == "\u22122.5"
    assert build.given(-0.19) == "\u22120.19" and build.short_number(-1e-13) == "\u22121×10⁻¹³"
    note = "dt: 0.55; N: -0.48 (error -2.4 %, within)"
    assert str(build.html_breakable(note)) == "dt: 0.55;<wbr> N: \u22120.48 (error \u22122.4 %,<wbr> within)"
    assert str(build.typst_breakable(note)).count("\u2212") == 2 and "\\-" not in str(build.typst_breakable(note))
    assert str(build.html_literal("g_n32_h1-2/-1.csv")) == "g_<wbr>n32_<wbr>h1-2/<wbr>-1.csv"  # a path: as it is


def test_a_commit_wraps_in_the_pdfs_provenance_table():
    """A 40-digit commit has no place to break: in the PDF it is boxes of 8 digits, between which a line may
    break (it ran over the next column before); the text layer keeps the digits in order, nothing added."""
    commit = "a2db423a51a5f13ee6cd64087aac77fe637ecf41"
    printed = str(build.typst_literal(commit))
    assert printed == "".join(f"#box[{commit[i:i + 8]}];" for i in range(0, 32, 8)) + commit[32:]
    assert str(build.typst_literal("sha256:75e190a23833aabc")) == "sha256:75e190a23833aabc"  # short: whole


@pytest.mark.parametrize("text, printed", [
    ("ours -0.183 against -0.193 (-5.5 %)", "ours −0.183 against −0.193 (−5.5 %)"),
    ("[-3, -.5]; x=-1", "[−3, −.5]; x=−1"),
    ("k1-2, 2026-12-24, order=dust-major, --cores 1, -n 0", "k1-2, 2026-12-24, order=dust-major, --cores 1, -n 0"),
    ("$10^{-6}$ and -1", "$10^{-6}$ and −1"),  # a formula's minus is its typesetter's
])
def test_a_sign_before_a_number_is_a_minus_and_nothing_else_changes(text, printed):
    assert build.minus_signs(text) == printed
    if "$" not in text:  # the check reads a report's plain text, whose formulas are typeset already
        assert build.ascii_minus_problems(printed) == []
        assert len(build.ascii_minus_problems(text)) == text.count("-") - printed.count("-")  # finds each one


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
    ("report.yaml", "figures/wave_profile.svg", "figures/missing.svg", "missing.svg"),
    ("report.yaml", "path: tables/long.csv", "path: tables/table1_k0p1.csv",
     "table layout names tables the report does not show: tables/long.csv"),
    ("layout.yaml", "show: [case, K, steps, note]", "show: [case, K, stepz]",
     "table tables/long.csv: the layout names columns not in the CSV: stepz"),
    ("layout.yaml", "    footnotes: [note]", "    footnote: [note]", "unknown key 'tables.tables/long.csv.footnote'"),
    ("layout.yaml", "    footnotes: [note]", "    footnotes: [note]\n    also: {tables/gone.csv: every run}",
     "table tables/long.csv: the layout links tables/gone.csv, which does not exist"),
    ("provenance.json", '"warnings": [', '"warnings": [1, ', "'warnings' must be a list of strings"),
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


# ---------------------------------------------------------------- figures at print size

def test_figure_without_its_data_or_wider_than_the_text_is_refused(tmp_path, capsys):
    data = broken_copy(tmp_path, "report.yaml", "layout: layout.yaml", "layout: layout.yaml")
    (data / "figures" / "wave_profile.csv").unlink()
    assert build.main(argv(data, tmp_path / "out")) == 2
    assert "wave_profile.csv (the CSV of what it draws)" in capsys.readouterr().err
    (data / "figures" / "wave_profile.csv").write_text("panel,x,y\n", encoding="utf-8")
    svg = data / "figures" / "wave_profile.svg"
    svg.write_text(re.sub(r'width="[0-9.]+pt"', 'width="600pt"', svg.read_text(encoding="utf-8"), count=1),
                   encoding="utf-8")
    assert build.main(argv(data, tmp_path / "out")) == 2
    assert "wider than the text (6.69 in)" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def test_a_truncated_figure_is_refused(tmp_path, capsys):
    """The header of an SVG gave its size, so a file cut after it was embedded (issue 18, item 4)."""
    data = broken_copy(tmp_path, "report.yaml", "layout: layout.yaml", "layout: layout.yaml")
    svg = data / "figures" / "wave_profile.svg"
    svg.write_bytes(svg.read_bytes()[: len(svg.read_bytes()) // 2])
    assert build.main(argv(data, tmp_path / "out")) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: figure ") and err.count("\n") == 1 and "not a well-formed SVG" in err
    assert not (tmp_path / "out").exists()


def test_figures_are_printed_at_the_size_they_were_drawn(two_builds):
    svg = (FIXTURE / "figures" / "wave_profile.svg").read_bytes()
    mime, width, height = build.figure_size(svg, "fixture")
    assert mime == "image/svg+xml" and (width, height) == (230.4, 144.0)  # 3.2 in x 2 in
    typ = (two_builds[0] / "build" / "r.typ").read_text(encoding="utf-8")
    assert 'image("figure-01.svg", width: 230.40pt)' in typ
    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    assert 'width="307" height="192"' in html  # CSS px: 96 per inch
    assert 'Data: <a class="data" href="' in html and "figures/wave_profile.csv" in html
    assert 'Data: #link("' in typ and "figures/wave_profile.csv" in typ


def test_png_figures_need_their_print_size():
    import struct
    import zlib

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    ihdr = chunk(b"IHDR", struct.pack(">IIBBBBB", 200, 100, 8, 0, 0, 0, 0))
    png = build.PNG_SIGNATURE + ihdr + chunk(b"IEND", b"")
    with pytest.raises(build.BuildError, match="without its print size"):
        build.figure_size(png, "x.png")
    phys = chunk(b"pHYs", struct.pack(">IIB", 3937, 3937, 1))  # 100 dpi
    mime, width, height = build.figure_size(build.PNG_SIGNATURE + ihdr + phys + chunk(b"IEND", b""), "x.png")
    assert mime == "image/png" and width == pytest.approx(144.0, rel=1e-3) and height == pytest.approx(72.0, rel=1e-3)


# ---------------------------------------------------------------- tables that fit

def test_tables_are_laid_out_by_the_layout_file(two_builds):
    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    typ = (two_builds[0] / "build" / "r.typ").read_text(encoding="utf-8")
    # headers with units from the layout; text columns left, numbers right
    assert '<th class="num">step t/<wbr>dt</th>' in html and "first quantity [length/<wbr>time]" in html
    assert '<td class="text">run 00</td><td class="num">0.01</td>' in html  # the CSV's run_00, in words
    # the long table: a pointer in its section, the table itself in the HTML's appendix; the PDF points to
    # the CSV (it has no appendix: the PDF is the report to read, the HTML and the CSV the data)
    pointer = html.index('id="table-2-pointer"')
    assert pointer < html.index('id="appendix"') < html.index('id="table-2"')
    assert "Every row in the HTML report's appendix and in the CSV: #link(\"data/tables/long.csv\")" in typ
    assert "<tab-2>" not in typ and "Appendix" not in typ
    # long text as numbered footnotes; the columns not shown are named, the CSV linked
    assert "<td class=\"text\">(1)</td>" in html and "(1) kinetic energy grew by a factor 23.8 at step 1" in html
    assert "1 more columns (wall time [s])" in html  # named by their headers
    # the wide table is split, each part within the text width, its first column repeated
    assert "Table 3 (continued)." in html and "Table 3 (continued)]" in typ


def test_a_table_links_the_other_files_of_its_runs_from_the_reports_own_data_folder(tmp_path):
    """A table's layout may name other files of the same runs (``also``): its legend links the report's own
    copy of each (data/...), as it links its CSV, never a path of the results tree."""
    data = broken_copy(tmp_path, "layout.yaml", "    footnotes: [note]",
                       "    footnotes: [note]\n    also: {tables/wide.csv: every column of every run}")
    out = tmp_path / "out"
    assert build.main(argv(data, out)) == 0
    html = (out / "r.html").read_text(encoding="utf-8")
    assert ('Data: <a class="data" href="data/tables/long.csv">data/<wbr>tables/<wbr>long.csv</a>; every column of every '
            'run: <a class="data" href="data/tables/wide.csv">') in html
    typ = (out / "build" / "r.typ").read_text(encoding="utf-8")
    assert '\\; every column of every run: #link("data/tables/wide.csv")' in typ  # a ; after a link ends its code: escaped
    assert (out / "data" / "tables" / "wide.csv").read_bytes() == (data / "tables" / "wide.csv").read_bytes()
    pdf = pytest.importorskip("pypdfium2").PdfDocument(str(out / "r.pdf"))
    text = " ".join(" ".join(pdf[i].get_textpage().get_text_range() for i in range(len(pdf))).split())
    assert "data/tables/long.csv; every column of every run: data/tables/wide.csv." in text.replace("/ ", "/")


def test_a_cell_may_wrap_after_an_en_dash_between_words():
    """"predictor–corrector" (the words of the id predictor_corrector) breaks after its dash as the id broke
    after its underscore: the table keeps its width (a split table for one word otherwise)."""
    assert build._words("predictor–corrector") == ["predictor–", "corrector"]
    assert build._words("double-hump") == ["double-hump"] and build._words("−0.5–1") == ["−0.5–1"]


def test_the_columns_a_table_leaves_out_are_named_by_their_headers_or_as_code():
    """The legend lists the columns a table does not show: by their headers in words, or, where the layout
    gives none, by the CSV's own name as code (a name to look for in the CSV, not a phrase)."""
    assert build.column_name("pair_updates_per_s") and build.column_name("h_over_dp")
    assert not any(build.column_name(h) for h in ("wall time [s]", "$K$", "scheme", "dimensions"))
    assert str(build.html_column("pair_updates_per_s")) == "<code>pair_<wbr>updates_<wbr>per_<wbr>s</code>"
    assert build.typst_column("steps_per_sample") == "#mono[#box[steps\\_];#box[per\\_];sample]"
    assert "<math" in str(build.html_column("$K$"))


def test_wide_tables_split_into_parts_that_fit_the_text_width():
    header = ["run"] + [f"quantity {k}" for k in range(20)]
    rows = [[f"variant_{r}"] + [f"{(r + 1) * (k + 1) * 1.2345678e-3:.6g}" for k in range(20)] for r in range(3)]
    table = build.build_table(1, "wide", "wide.csv", header, rows, {}, {})
    assert len(table.parts) >= 2
    for part in table.parts:
        assert part.header[0] == "run" and sum(part.widths_pt) <= build.TEXT_WIDTH_PT + 1e-6
    assert [h for part in table.parts for h in part.header[1:]] == header[1:]
    transposed = build.build_table(1, "t", "t.csv", header[:4], [r[:4] for r in rows], {"transpose": True}, {})
    assert transposed.parts[0].header == ["run", "variant 0", "variant 1", "variant 2"]  # the runs' ids in words
    assert [r[0] for r in transposed.parts[0].rows] == header[1:4]


@pytest.mark.parametrize("label, words", [
    ("rest", "rest"), ("rest_summation", "rest summation"), ("equilibrium_quasi_static", "equilibrium quasi-static"),
    ("rest_eta_small", "rest $\\eta$ small"), ("rest_h_alt", "rest $h$ alt"), ("Delta_v", "$\\Delta v$"),
    ("theta_d", "$\\theta$ $d$"), ("beta", "$\\beta$"), ("metal_run", "metal run"),
    ("d1_axis_k1", "1D axis, $K = 1$"), ("single_dust_K0p1", "one dust particle, $K = 0.1$"),
    ("two_streams_K1000", "two streams, $K = 1000$"), ("n64_h1p3", "$N = 64$, $h/\\Delta x = 1.3$"),
    ("consistent_h1.2", "consistent, $h/\\Delta x = 1.2$"), ("consistent_L0.02", "consistent, $L = 0.02$"),
    ("d2_axis_k30_dt_half", "2D axis, $K = 30$, $\\mathrm{d}t/2$"), ("d1_lattice_rest_dh", "1D lattice rest double-hump"),
    ("backward_euler", "backward Euler"), ("exact_be", "exact backward Euler"), ("two_stage", "two-stage"),
    ("constant_dv", "constant $\\Delta V$"), ("constant_k", "constant $K$"), ("strang_gas_major", "Strang gas-major"),
])
def test_a_runs_label_in_words(label, words):
    assert build.label_words(label) == words
    assert build.id_words(label) == (words if "_" in label else label)  # a word alone is no id


def test_a_cell_of_ids_reads_as_words_and_other_text_as_it_is():
    assert build.id_words("d1_rest d3_rest") == "1D rest; 3D rest"
    for text in ("stated", "two-stage x1", "tables/table1_k0p1.csv", "0.5", "(1)", "run d2 diverged", "—"):
        assert build.id_words(text) == text


def test_a_tables_ids_read_as_words_and_the_data_keep_them():
    """Every cell that is a snake_case id (a run's, a scene's, a scheme's) is printed in words; the CSV the
    table links keeps it (the builder changes what it prints only)."""
    rows = [["single_dust_K0p1", "two_stage", "0.001"], ["two_streams_K10", "backward_euler", "0.002"]]
    table = build.build_table(1, "t", "t.csv", ["scene", "scheme", "error"], [list(r) for r in rows], {}, {})
    assert [r[:2] for r in table.parts[0].rows] == [["one dust particle, $K = 0.1$", "two-stage"],
                                                    ["two streams, $K = 10$", "backward Euler"]]
    assert rows[0][0] == "single_dust_K0p1"


def test_a_transposed_tables_run_labels_are_headers_in_words_and_ids_in_the_data():
    """The runs of a transposed table head its columns in words (their maths typeset); the CSV the table links
    keeps the ids: the builder changes what it prints only."""
    rows = [["rest_summation", "0.7691"], ["rest_eta_small", "0.9725"]]
    table = build.build_table(1, "t", "t.csv", ["run", "delta_v"], [list(r) for r in rows], {"transpose": True}, {})
    assert table.parts[0].header == ["run", "rest summation", "rest $\\eta$ small"]
    assert rows == [["rest_summation", "0.7691"], ["rest_eta_small", "0.9725"]]
    assert "rest <math" in str(build.html_header_breaks(table.parts[0].header[2]))
    assert str(build.typst_header(table.parts[0].header[2])) == "rest $eta$ small"


@pytest.mark.parametrize("cell, shown", [
    ("0.970446", "0.9704"), ("26190", "26190"), ("1.32363e+08", "1.324×10⁸"), ("9.216e-06", "9.216×10⁻⁶"),
    ("-2.7304e-05", "−2.73×10⁻⁵"), ("inf", "∞"), ("", "—"), ("True", "yes"), ("false", "no"), ("two_stage", "two_stage"),
    ("0.003", "0.003"),
])
def test_table_cells_show_numbers_to_four_figures(cell, shown):
    assert build.display_cell(cell) == shown


# ---------------------------------------------------------------- navigation

def test_contents_and_links_to_every_claim_section_and_figure(two_builds):
    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    toc = html[html.index('<nav class="toc"'):html.index("</nav>")]
    for anchor in ("summary", "drag-one-particle", "waves", "dust-layer", "appendix", "provenance"):
        assert f'href="#{anchor}"' in toc and f'id="{anchor}"' in html
    for target in set(re.findall(r'href="#([^"]+)"', html)):
        assert f'id="{target}"' in html, target
    typ = (two_builds[0] / "build" / "r.typ").read_text(encoding="utf-8")
    assert "outline(title: [Contents]" in typ
    for label in set(re.findall(r"#link\(<([^>]+)>\)", typ)):
        assert re.search(rf"<{re.escape(label)}>(?!\))", typ.replace(f"#link(<{label}>)", "")), label


def test_summary_names_the_claims_not_reproduced_first(two_builds):
    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    index = html[html.index('id="claims-index"'):html.index('id="drag-one-particle"')]
    ids = re.findall(r'href="#claim-([^"]+)"', index)
    assert ids[0] == "layer-rear-kink" and len(ids) == 7  # the one not reproduced, then the rest
    assert ids.index("table1-backward-euler-k0p1") < ids.index("table1-two-stage-k0p1")  # explained before reproduced
    assert '<a href="#drag-one-particle">§1</a>' in index and '<a href="#figure-1">1</a>' in index


def test_the_claims_index_shows_the_papers_number_and_ours(two_builds):
    """Each index row carries the paper's number and ours as the claim's card gives them (given, fmt to 4
    figures; 'not measured' for a value the suite could not measure), in the HTML (a phone shows them with
    their names) and under the verdict in the PDF."""
    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    index = html[html.index('id="claims-index"'):html.index('id="drag-one-particle"')]
    rows = re.findall(r'<tr><td>.*?href="#claim-([^"]+)".*?<td class="num paper"><span class="key">paper </span>'
                      r'(.*?)</td><td class="num ours"><span class="key">ours </span>(.*?)</td>', index)
    numbers = {cid: (paper, ours) for cid, paper, ours in rows}
    assert len(numbers) == 7
    report = build.assemble(FIXTURE / "report.yaml", FIXTURE / "claims.yaml", FIXTURE / "metrics",
                            FIXTURE / "provenance.json", root=FIXTURE)
    for c in report.claims:
        paper = build.given(c.paper_value)
        ours = "not measured" if c.ours is None else build.fmt(c.ours, 4)
        assert numbers[c.id] == (paper, ours), c.id
        if c.ours is not None:
            assert f"ours {ours}" in c.in_words  # the card's own number
    assert numbers["table1-two-stage-k0p1"][0] == "0.401"
    typ = (two_builds[0] / "build" / "r.typ").read_text(encoding="utf-8")
    block = typ[typ.index("Every claim, the ones not reproduced"):typ.index("#legend[Under each verdict")]
    for c in report.claims:
        ours = "not measured" if c.ours is None else build.fmt(c.ours, 4)
        assert f"\\ {build.typst_escape(build.given(c.paper_value))} / {build.typst_escape(ours)}]" in block, c.id


def test_provenance_warnings_are_shown_at_the_top(two_builds):
    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    warn = html.index("2 runs were made at another commit")
    assert html.index('id="warnings"') < warn < html.index('<nav class="toc"')
    assert "<td>warnings" not in html  # shown once, at the top
    assert "Results of commit 3f9c2a1d0b7e4c6a8f1e2d3c4b5a69788796a5b4; date 2026-01-02T03:04:05+00:00; CPU Example" in html
    typ = (two_builds[0] / "build" / "r.typ").read_text(encoding="utf-8")
    assert typ.index("Warnings from the workflow") < typ.index("outline(title: [Contents]")


def _claim(cid, verdict, **extra):
    result = SimpleNamespace(id=cid, verdict=verdict, **extra)
    return build.Claim(result, 1, "s", "S", [])


def test_fragile_and_refuted_claims_are_read_first():
    """The columns issue 9 adds (robust, robustness, ... and the verdict 'refuted') are shown when there."""
    claims = [_claim("a", "reproduced", robust="true"), _claim("b", "explained", robust=False),
              _claim("c", "refuted", robust="true"), _claim("d", "not reproduced", robust="true"),
              _claim("e", "reproduced", robust="false", robustness="h: not reproduced", convergence="dt: 1.02")]
    section = build.Section(1, "s", "S", [], claims=claims)
    report = build.Report("t", [], [section], [], [], [])
    assert [c.id for c in report.claims_read_first] == ["d", "c", "b", "e", "a"]
    assert report.robustness_known and report.n_fragile == 2
    assert "refuted" in report.verdicts and report.count("refuted") == 1
    assert claims[4].extras == [("Robustness", "h: not reproduced"), ("Convergence", "dt: 1.02")]
    old = build.Report("t", [], [build.Section(1, "s", "S", [], claims=[_claim("x", "reproduced")])], [], [], [])
    assert not old.robustness_known and old.claims[0].extras == [] and not old.claims[0].fragile


def test_a_claim_nothing_varies_is_counted_not_fragile():
    claims = [_claim("a", "reproduced", robust=None, robustness="not applicable: a closed form"),
              _claim("b", "reproduced", robust="n/a"), _claim("c", "reproduced", robust=True)]
    report = build.Report("t", [], [build.Section(1, "s", "S", [], claims=claims)], [], [], [])
    assert report.n_not_applicable == 2 and report.n_fragile == 0 and report.robustness_known


def test_backticks_are_code_in_both_targets():
    html = build._inline("set `drag.order: symmetric` *here*", str, lambda s: f"<em>{s}</em>", lambda s: f"<code>{s}</code>")
    assert html == "set <code>drag.order: symmetric</code> <em>here</em>"
    typ = build._inline("a `x_1 *y*` b", build.typst_escape, lambda s: f"#emph[{s}];", lambda s: f"#raw({s!r});")
    assert typ == "a #raw('x_1 *y*'); b"  # no escaping or emphasis inside code


def test_declared_studies_bring_their_sections_in_order(tmp_path):
    """A manifest entry {declared: FOLDER} takes the report sections of every study declaration there,
    by their 'order', then by name (docs/adding-a-scene.md)."""
    (tmp_path / "studies").mkdir()
    for name, order in (("b_study", 1), ("a_study", 2), ("c_study", 1)):
        (tmp_path / "studies" / f"{name}.yaml").write_text(
            f"order: {order}\ndescription: x\nreport:\n  - {{id: {name}, title: {name}}}\n", encoding="utf-8")
    manifest = {"title": "t", "introduction": [], "sections": [{"id": "first", "title": "f"}, {"declared": "studies"}]}
    out = build.expand_includes(manifest, tmp_path / "report.yaml")
    assert [s["id"] for s in out["sections"]] == ["first", "b_study", "c_study", "a_study"]


# ---------------------------------------------------------------- at a glance

def test_the_glance_counts_are_those_of_the_verdicts_file_by_the_claims_rule(two_builds, verdicts):
    """The first page's table counts claims.csv with dustysph.claims.reproduced_groups (one rule),
    one row per section with claims, and a total; the figure and the table come before the contents."""
    import csv

    from dustysph.claims import reproduced_groups

    rows = list(csv.DictReader(verdicts.open(encoding="utf-8")))
    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    glance = html[html.index('id="glance"'):html.index('<nav class="toc"')]
    assert glance.index('id="figure-glance"') < glance.index('<table class="glance">')
    for sid in {r["section"] for r in rows}:
        mine = [r for r in rows if r["section"] == sid]
        groups = reproduced_groups(mine)
        expected = [groups[g] for g in ("robust", "fragile", "conditional", "robust n/a")] + [
            sum(r["verdict"] == v for r in mine) for v in ("explained", "refuted", "not reproduced")] + [len(mine)]
        row = re.search(rf'<tr><td class="text"><a href="#{sid}">.*?</tr>', glance).group(0)
        assert re.findall(r'<td class="num[^"]*">(\d+)</td>', row) == [str(n) for n in expected]
    typ = (two_builds[0] / "build" / "r.typ").read_text(encoding="utf-8")
    assert typ.index("[At a glance] <glance>") < typ.index('image("glance.svg"') < typ.index("outline(title: [Contents]")


def test_the_glance_is_on_the_first_page_of_the_pdf(two_builds):
    pdfium = pytest.importorskip("pypdfium2")
    first = pdfium.PdfDocument(str(two_builds[0] / "r.pdf"))[0].get_textpage().get_text_range()
    assert "At a glance" in first and "nothing varies" in first and "not reproduced" in first
    assert "one-sided" in first  # the figure's text is text in the PDF, not paths


def test_a_stale_verdicts_file_is_refused(tmp_path, capsys, verdicts):
    text = verdicts.read_text(encoding="utf-8")
    stale = tmp_path / "claims.csv"
    stale.write_text(text.replace(",explained,", ",reproduced,", 1), encoding="utf-8")
    assert build.main(argv(FIXTURE, tmp_path / "out") + ["--verdicts", str(stale)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: verdicts ") and "stale: claim " in err and "has verdict 'reproduced' there" in err
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").glob("r.*"))
    dropped = "\n".join(line for line in text.splitlines() if not line.startswith("waves-speed-paper,")) + "\n"
    stale.write_text(dropped, encoding="utf-8")
    assert build.main(argv(FIXTURE, tmp_path / "out") + ["--verdicts", str(stale)]) == 2
    assert "claims missing: waves-speed-paper" in capsys.readouterr().err


@pytest.mark.parametrize("row, expected", [
    ({"error": "0.002", "tolerance": "0.01", "compare": "abs"}, (0.2, None)),
    ({"error": "0.5", "tolerance": "0.1", "compare": "rel"}, (5.0, None)),
    ({"error": "0.0", "tolerance": "0.01", "compare": "abs"}, (None, "exact match")),
    ({"error": "2.0", "tolerance": "0.0", "compare": "abs"}, (None, "tolerance 0, missed")),
    ({"error": "0.0", "tolerance": "0.0", "compare": "at_least"}, (None, "one-sided bar")),
    ({"error": "0.2", "tolerance": "0.0", "compare": "at_most"}, (None, "one-sided bar")),
    ({"error": "", "tolerance": "0.02", "compare": "abs"}, (None, "not measured")),
])
def test_the_glance_ratio_and_the_claims_shown_apart(row, expected):
    from dustysph.plots import glance

    q, apart = glance.ratio(row)
    assert apart == expected[1] and (q is None if expected[0] is None else q == pytest.approx(expected[0]))


def test_the_glance_marks_fragile_and_conditional_claims():
    from dustysph.plots import glance

    assert glance.fragile({"robust": "false"}) and not glance.fragile({"robust": "n/a"})
    assert glance.conditional({"holds_for": "h/Δx ∈ {2}"}) and not glance.conditional({"holds_for": ""})
    rows = [{"id": f"c{i}", "section": "s", "verdict": v, "robust": r, "holds_for": h, "error": "0.01",
             "tolerance": "0.1", "compare": "abs"}
            for i, (v, r, h) in enumerate([("reproduced", "true", ""), ("reproduced", "false", ""),
                                           ("reproduced", "true", "h/Δx ∈ {2}"), ("refuted", "n/a", "")])]
    svg = glance.svg(glance.figure(rows, [("s", "1. A section")])).decode("utf-8")
    assert "<text" in svg and "1. A section" in svg  # text kept as text
    assert svg == glance.svg(glance.figure(rows, [("s", "1. A section")])).decode("utf-8")  # deterministic
    counts = build.tally(rows)
    assert [counts[k] for k, _, _ in build.GLANCE_COLUMNS] == [1, 1, 1, 0, 0, 1, 0, 4]


def _svg_texts(svg: str) -> list[str]:
    import html as html_lib

    return [" ".join(html_lib.unescape(re.sub(r"<[^>]+>", "", t)).split())
            for t in re.findall(r"<text\b[^>]*>(.*?)</text>", svg, re.S)]


ASCII_MATHS = re.compile(r"[$\\^{}]|_[A-Za-z{]|\b(?:Delta|eta|tau|theta|rho)\b")  # $..$, \Delta, t_s, e^x


def test_the_glance_labels_are_a_sections_title_in_unicode_not_its_markup():
    """The glance figure's row labels are text of the SVG, which the report sets in its serif: a title's
    formulas read as Unicode (ΔV, η, h/Δx), never as their markup, in both formats (one SVG)."""
    rows = [{"id": f"c{i}", "section": sid, "verdict": "reproduced", "robust": "true", "holds_for": "",
             "error": "0.01", "tolerance": "0.1", "compare": "abs"} for i, sid in enumerate(("a", "b"))]
    sections = [build.Section(1, "a", "Velocities (Fig. 5): $\\Delta V$, the $\\eta$ clipping", []),
                build.Section(2, "b", "Convergence with $N$ at fixed $h/\\Delta x$", [])]
    labels = _svg_texts(build.make_glance(rows, sections, "").figure.data.decode("utf-8"))
    assert "1. Velocities (Fig. 5): ΔV, the η …" in labels and "2. Convergence with N at fixed h/Δx" in labels
    assert not [t for t in labels if ASCII_MATHS.search(t)]


@pytest.mark.skipif(not (REPO / "report" / "dustysph.html").exists(), reason="report/dustysph.html not built")
def test_the_reports_glance_labels_read_as_unicode():
    import base64

    html = (REPO / "report" / "dustysph.html").read_text(encoding="utf-8")
    glance = html[html.index('id="figure-glance"'):]
    svg = base64.b64decode(re.search(r'src="data:image/svg\+xml;base64,([^"]+)"', glance).group(1)).decode("utf-8")
    labels = [t for t in _svg_texts(svg) if re.match(r"\d+\. ", t)]
    assert len(labels) >= 10 and not [t for t in labels if ASCII_MATHS.search(t)]


# ---------------------------------------------------------------- readable tables

RAW_KEY = re.compile(r"[A-Za-z0-9][._][A-Za-z]{2,}|^[a-z0-9]+(?:[._][a-z0-9]+)+$")  # domain.dim, h_over_c_ts


def raw_headers(html: str) -> list[str]:
    """Headers of a report's data tables that are CSV keys, not words (a transposed table's too, its runs'
    labels), read as words (their maths, MathML, by its text)."""
    found = []
    for table in re.findall(r'<table class="data-table"[^>]*>(.*?)</table>', html, re.S):
        heads = [" ".join(build.plain_text(h).split()) for h in re.findall(r"<th[^>]*>(.*?)</th>", table)]
        found += [h for h in heads if RAW_KEY.search(h)]
    return found


def test_the_check_finds_raw_keys():
    assert [h for h in ["domain.dim", "h_over_c_ts", "gas.n", "h / (c tₛ)", "N per side", "dρ_g/dx [mass/length²]",
                        "(7.2) / c0", "observed order pᵢ of |a|"] if RAW_KEY.search(h)] == ["domain.dim", "h_over_c_ts", "gas.n"]


@pytest.mark.skipif(not (REPO / "report" / "dustysph.html").exists(), reason="report/dustysph.html not built")
def test_the_reports_table_headers_are_words():
    """Every header of the real report's tables is in words with units (report/tables.yaml's one mapping),
    every true/false shown as yes/no, and the claims tables' targets and tolerances in words."""
    html = (REPO / "report" / "dustysph.html").read_text(encoding="utf-8")
    assert raw_headers(html) == []  # the sedimentation runs of a transposed table too, in words
    assert not re.search(r'<td class="(?:num|text)">(?:True|False|true|false)</td>', html)
    claims = "".join(re.findall(r'<p class="in-words">(.*?)</p>', html, re.S))
    assert not re.search(r"\((?:zero|threshold|run|abs|rel|at_least|at_most)\)", claims)
    assert "from the reference 0, allowed ± 0.01" in claims and "at least 1.8 asked" in claims
    assert "from the threshold 1, allowed ± 1 %" in claims and "from the paper&#39;s 0.399" in claims


@pytest.mark.parametrize("tolerance, compare, target, words", [
    (0.01, "abs", None, "± 0.01"), (0.02, "rel", None, "± 2 %"), (1e-6, "rel", None, "± 1×10⁻⁶ relative"),
    (1e-13, "abs", 0.0, "± 1×10⁻¹³"), (0.0, "at_least", 1.8, "at least 1.8"), (0.0, "at_most", 0.5, "at most 0.5"),
    (0.1, "at_least", 1.8, "at least 1.8 − 0.1"),
])
def test_tolerances_in_words(tolerance, compare, target, words):
    assert build.tolerance_words(tolerance, compare, target) == words


# ---------------------------------------------------------------- claim cards

def _judged(cid="c", verdict="not reproduced", **extra):
    fields = dict(ours=0.8336, error=0.1664, tolerance=0.02, compare="rel",
                  reference="threshold", target=1.0, paper_value=None, theory=None, robustness="", scans="",
                  counterfactual="", evidence="", holds_for="")
    return _claim(cid, verdict, **{**fields, **extra})


def test_the_evidence_columns_read_back_with_flips_marked():
    """claims.csv's robustness and scans, read back per rerun: a '; ' inside a reason's parentheses
    does not split, a verdict other than the claim's is a flip, 'does not enter' and 'unmeasured' are none."""
    reruns, note = build.parse_reruns("order=dust-major: does not enter; order=random: reproduced; "
                                      "dt/2: not reproduced; equilibrium start with the (7.10) gas: refuted",
                                      "not reproduced")
    assert [(r.label, r.outcome, r.flip) for r in reruns] == [
        ("order=dust-major", "does not enter", False), ("order=random", "reproduced", True),
        ("dt/2", "not reproduced", False), ("equilibrium start with the (7.10) gas", "refuted", True)]
    assert note == "" and reruns[0].quiet and not reruns[1].quiet
    reruns, note = build.parse_reruns("not applicable: a closed form, (5.1) at the table's K", "reproduced")
    assert reruns == [] and note.startswith("not applicable: a closed form")
    quantity, scans = build.parse_scans(
        "h/Δx: 1: unmeasured (run d2 diverged; at step 11); 1.5 (this row's, the paper's): reproduced "
        "(error 0.002622); 2: not reproduced (error 0.277)", "reproduced")
    assert quantity == "h/Δx"
    assert [(s.label, s.outcome, s.own, s.detail, s.flip) for s in scans] == [
        ("1", "unmeasured", "", "run d2 diverged; at step 11", False),
        ("1.5", "reproduced", "this claim's, the paper's", "error 0.002622", False),
        ("2", "not reproduced", "", "error 0.277", True)]
    with pytest.raises(build.BuildError, match="cannot read"):
        build.parse_scans("h/Δx: 1: fine", "reproduced")


def test_a_reruns_reason_prints_once_with_the_papers_symbols_and_without_the_metrics_key():
    """claims.csv repeats a reason for each metric it left unmeasured, after the metric's key, and the solver
    names its fields in ASCII: the report prints the reason once, ρ̂ as maths, a variation's id in words."""
    reason = ("run rest diverged: unphysical state at step 11: gas density rhohat = -2.03948 at particle 51, "
              "which must be > 0 (9 gas particles) (under h1p0)")
    detail = "; ".join(f"robustness_sedimentation.sedimentation.{key}@h1p0 unmeasured: {reason}"
                       for key in ("rest_delta_v", "kynch_delta_v"))
    shown = ("run rest diverged: unphysical state at step 11: gas density $\\hat\\rho$ = -2.03948 at particle 51, "
             "which must be > 0 (9 gas particles) (under $h/\\Delta x = 1.0$)")
    assert build.reason_words(detail) == shown
    _, scans = build.parse_scans(f"h/Δx: 1: unmeasured ({detail}); 2 (this row's): reproduced (error 0)", "reproduced")
    assert scans[0].detail == detail and scans[0].shown_detail == shown  # the data keep the ASCII
    assert build.reason_words("void fraction theta_g = 1.2; `rhohat` as code; $\\hat\\rho$ = 1; consistent_h1: flat") == (
        "void fraction $\\theta_\\mathrm{g}$ = 1.2; `rhohat` as code; $\\hat\\rho$ = 1; consistent, $h/\\Delta x = 1$: flat")
    assert build.note_words("A 4 % kink. sedimentation.rest_rear_kink_clean unmeasured: within the scatter") == (
        "A 4 % kink. Not measured: within the scatter.")


def test_a_case_setting_in_a_claims_text_prints_as_code():
    assert build.config_code("the kernel (drag.kernel = double_hump) [drag.kernel, the method: evidence]: 0.99") == (
        "the kernel (`drag.kernel = double_hump`) [`drag.kernel`, the method: evidence]: 0.99")
    assert build.config_code("[factor_s, the method: evidence, cannot explain]") == (
        "[`factor_s`, the method: evidence, cannot explain]")
    for text in ("tables/drag.kernel.csv", "`drag.order = distance`", "$drag.x$", "claims.csv", "studies.waves_linear"):
        assert build.config_code(text) == text


def test_would_pass_names_the_tested_choices_that_pass():
    nothing = _judged(robustness="dt/2: not reproduced", scans="h/Δx: 1: not reproduced (error 0.3)")
    assert nothing.passes_if == "no tested choice passes"
    some = _judged(robustness="order=random: not reproduced; dt/2: reproduced; 2N: reproduced",
                   scans="h/Δx: 1 (this row's): not reproduced (error 0.2); 1.5: reproduced (error 0.001); "
                         "2: unmeasured (diverged)",
                   counterfactual="pairs taken nearest first (drag.order = distance): 0.99 (error 0.01, within 0.02)",
                   evidence="drag.kernel = double_hump [drag.kernel, the method: evidence, cannot explain]: "
                            "0.9985 (error 0.0015, within 0.02)")
    assert some.passes_if == ("reproduced under dt/2, 2N; reproduced at h/Δx = 1.5; within with pairs taken "
                              "nearest first (drag.order = distance) (the counterfactual); within with the method "
                              "changed, drag.kernel = double_hump (evidence only: explains nothing)")
    missed = _judged(evidence="η = 0 [drag.eta2, stated by the paper: evidence, cannot explain]: 0.408 "
                              "(error 0.007, outside 0.0015)")
    assert missed.passes_if == "no tested choice passes"
    assert _judged(verdict="reproduced", robustness="dt/2: not reproduced").passes_if == ""
    closed = _judged(robustness="not applicable: a closed form, (5.1) at the table's K")
    assert closed.passes_if == "nothing is rerun (a closed form, (5.1) at the table's K)"


@pytest.mark.parametrize("extra, words", [
    ({}, "ours 0.8336, 17 % from the threshold 1, allowed ± 2 %"),
    (dict(ours=0.4066, error=0.0076, tolerance=0.0015, compare="abs", reference="paper", paper_value=0.399),
     "ours 0.4066, 0.0076 from the paper's 0.399, allowed ± 0.0015"),
    (dict(ours=1.5749, error=0.2251, tolerance=0.0, compare="at_least", target=1.8),
     "ours 1.575, 0.23 short of the bar: at least 1.8 asked"),
    (dict(ours=2.0, error=0.0, tolerance=0.0, compare="at_least", target=1.8), "ours 2.000, at least 1.8 asked: met"),
    (dict(ours=None, error=None), "ours not measured"),
])
def test_a_claims_numbers_in_words(extra, words):
    assert _judged(**extra).in_words == words


# ---------------------------------------------------------------- a phone

def test_below_600_px_the_cards_are_one_column_and_nothing_widens_the_page(two_builds):
    """The phone layout: a media query at 600 px puts a card's evidence under its claim and the reruns one
    per line; data tables scroll inside their own box; headers never break inside a word; every figure
    is in a box that scrolls, with a min-width at which its smallest text is 9 px."""
    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    style = html[html.index("<style>"):html.index("</style>")]
    phone = style[style.index("@media (max-width: 600px)"):]
    phone = phone[:phone.index("\n}\n")]
    assert ".card-body { grid-template-columns: minmax(0, 1fr); }" in phone
    assert "ul.grid { grid-template-columns: minmax(0, 1fr); }" in phone
    assert re.search(r"h1, h2, h3, th, \.card-head \{ overflow-wrap: normal; word-break: normal; hyphens: manual; \}", style)
    assert ".table-wrap { max-width: 100%; overflow-x: auto;" in style and ".figure-scroll { max-width: 100%; overflow-x: auto;" in style
    assert html.count('<table class="data-table">') == html.count('<div class="table-wrap">\n<table class="data-table">')
    images = re.findall(r'<div class="figure-scroll"><img [^>]*width="(\d+)" height="\d+" style="min-width: (\d+)px"', html)
    assert images and len(images) == html.count("<img ")
    assert all(int(low) <= int(width) for width, low in images)
    assert '<div class="claim-cards">' in html and "<table class=\"claims\">" not in html


def _media(style: str, query: str) -> str:
    block = style[style.index(f"@media ({query})"):]
    return block[:block.index("\n}\n")]


def test_below_640_px_the_summary_at_a_glance_reads_as_cards_in_words(two_builds, verdicts):
    """The summary's nine columns need about 610 px: narrower, each row is a card, its section and its counts
    in words (dustysph.verdicts.in_words, the terminal's), the columns and headers hidden (none can break);
    wider, the words are hidden and the columns shown."""
    from dustysph import verdicts as verdicts_mod

    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    style = html[html.index("<style>"):html.index("</style>")]
    phone = _media(style, "max-width: 640px")
    assert style.index("\ntable.glance .words { display: none; }\n") < style.index(phone)  # outside the query
    assert "table.glance, table.glance tbody, table.glance tr { display: block; }" in phone
    assert "table.glance thead, table.glance td.num, table.glance th.num { display: none; }" in phone
    assert "table.glance .words { display: block;" in phone
    glance = html[html.index('id="glance"'):html.index('<nav class="toc"')]
    rows = build.verdicts_mod.read(verdicts)
    words = re.findall(r'<t[dh] class="words">(.*?)</t[dh]>', glance)
    assert words[-1] == verdicts_mod.in_words(verdicts_mod.tally(rows))
    assert words[-1] == "7 claims: 4 reproduced (4 nothing varies), 2 explained, 1 not reproduced"
    assert len(words) == glance.count("<tr>") - 2  # every row but the two of the header


def test_below_600_px_the_claims_index_reads_as_cards(two_builds):
    html = (two_builds[0] / "r.html").read_text(encoding="utf-8")
    style = html[html.index("<style>"):html.index("</style>")]
    phone = _media(style, "max-width: 600px")
    cards = "table.claims-index, table.claims-index tbody, table.claims-index tr, table.claims-index td"
    assert cards + " { display: block; }" in phone
    assert "table.claims-index thead { display: none; }" in phone
    assert "table.provenance td { overflow-wrap: anywhere; }" in phone  # a digest wraps rather than widen its table


def test_a_figure_scrolls_rather_than_shrink_its_text_below_9_px():
    svg = (b'<svg width="468pt" height="100pt" viewBox="0 0 468 100" xmlns="http://www.w3.org/2000/svg">'
           b'<text style="font-size: 8px">a</text><text style="font-size: 7px">b</text></svg>')
    fig = build.Figure(1, "f", "f.svg", "", svg, "image/svg+xml", 468.0, 100.0, "f.csv")
    assert fig.smallest_text_pt == 7.0 and fig.width_px == 624
    assert fig.min_width_px == 602  # 624 px × 9 / (7 pt = 9.33 px): its 7 pt text at 9 px
    big = build.Figure(1, "f", "f.svg", "", svg.replace(b"7px", b"14px").replace(b"8px", b"14px"),
                       "image/svg+xml", 468.0, 100.0, "f.csv")
    assert big.min_width_px == 301  # 14 pt text (18.7 px) may shrink to 9 px


def test_headers_break_only_at_spaces_slashes_and_underscores():
    assert str(build.html_header_breaks("dρ_g/dx [mass/length²]")) == "dρ_<wbr>g/<wbr>dx [mass/<wbr>length²]"
    assert str(build.html_header_breaks("h < c")) == "h &lt; c"


# ---------------------------------------------------------------- the PDF's length

def test_the_pdf_claims_are_one_row_each_with_what_would_pass(two_builds, verdicts):
    """The PDF keeps each claim as one row of its section's grid (verdict, id, numbers in words) and, for a
    claim not reproduced, the 'would pass if' line; it says once where the full text is."""
    import csv

    typ = (two_builds[0] / "build" / "r.typ").read_text(encoding="utf-8")
    rows = list(csv.DictReader(verdicts.open(encoding="utf-8")))
    assert typ.count("_Would pass if:_") == sum(r["verdict"] != "reproduced" for r in rows) > 0
    assert all(f"<claim-{r['id']}>" in typ for r in rows)
    assert "are in the HTML report and in #link(\"data/claims.csv\")" in typ
    assert "tolerance: " not in typ  # the tolerance notes are the HTML's (and claims.csv's)


@pytest.mark.skipif(not (REPO / "report" / "dustysph.pdf").exists(), reason="report/dustysph.pdf not built")
def test_the_report_pdf_has_at_most_40_pages():
    import pypdfium2

    pdf = pypdfium2.PdfDocument(str(REPO / "report" / "dustysph.pdf"))
    try:
        assert len(pdf) <= 40
    finally:
        pdf.close()
