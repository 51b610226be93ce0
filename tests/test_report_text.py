"""The report's text as a referee reads it: no internal wording, no claim that does not exist, a sign
before a number printed as a minus (U+2212, not the data's ASCII hyphen), and a clean PDF text layer (no
zero-width spaces or word joiners, which a search or a copy would carry).

Checked on the fixture report (always) and on the real report/dustysph.html and .pdf when the
workflow has built them; a made-up text shows that the checks do fail.
"""

import csv
from pathlib import Path

import pytest

pdfium = pytest.importorskip("pypdfium2")

REPO = Path(__file__).resolve().parents[1]
FIXTURE = REPO / "tests" / "data" / "report"
REPORT = REPO / "report"

from report_module import build  # noqa: E402  (report/build.py, loaded once)

INVISIBLE = {"\u200b": "zero-width space", "\u2060": "word joiner", "\u00ad": "soft hyphen", "\ufeff": "BOM"}


def pdf_text(path: Path) -> str:
    """The PDF's text. PDFium reads a hyphen that ends a line as U+FFFE (it cannot tell a word's own hyphen
    from a soft one), or as the hyphen and a line end: a name broken after its hyphen ("dustybox-continuum-/rest")
    reads back whole, on one page or over a page break (each page's text ends with its number, the footer,
    which the running text skips)."""
    import re

    doc = pdfium.PdfDocument(str(path))
    pages = [doc[i].get_textpage().get_text_range() for i in range(len(doc))]
    text = "\n".join(re.sub(rf"(?<!\d){i + 1}\s*$", "", page) for i, page in enumerate(pages))
    text = re.sub(r"\ufffe\r?\n?", "-", text)
    # a name broken at one of its own hyphens, which PDFium keeps as a hyphen and a line end ("table1-k1-/floor")
    return re.sub(r"(?<=[a-z0-9])-\r?\n(?=[a-z0-9])", "-", text)


def problems(html: Path, pdf: Path, claim_ids) -> list[str]:
    found = []
    for name, text in (("HTML", build.plain_text(html.read_text(encoding="utf-8"))), ("PDF", pdf_text(pdf))):
        found += [f"{name}: {p}" for p in build.wording_problems(text, claim_ids)]
        found += [f"{name}: {p}" for p in build.ascii_minus_problems(text)]  # a sign printed as a minus
        found += [f"{name}: {what} ({text.count(ch)})" for ch, what in INVISIBLE.items() if ch in text]
    return found


@pytest.fixture(scope="module")
def fixture_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("text")
    argv = ["--manifest", str(FIXTURE / "report.yaml"), "--claims", str(FIXTURE / "claims.yaml"),
            "--metrics", str(FIXTURE / "metrics"), "--provenance", str(FIXTURE / "provenance.json"),
            "--root", str(FIXTURE), "--html", str(out / "r.html"), "--pdf", str(out / "r.pdf"),
            "--build-dir", str(out / "build")]
    assert build.main(argv) == 0
    return out


def test_the_fixture_report_reads_clean(fixture_report):
    from dustysph.claims import load_claims

    ids = [row["id"] for row in load_claims(FIXTURE / "claims.yaml")]
    assert problems(fixture_report / "r.html", fixture_report / "r.pdf", ids) == []
    # the fixture's long ids and paths do wrap (in boxes), and read back whole
    text = pdf_text(fixture_report / "r.pdf")
    assert "table1-two-stage-k0p1" in text and "tables/table1_k0p1.csv" in text
    # a negative number of the metrics reads with its minus sign in both (the check above sees one)
    html = build.plain_text((fixture_report / "r.html").read_text(encoding="utf-8"))
    assert "the gas density gradient inside is \u22120.183." in " ".join(html.split())
    assert "the gas density gradient inside is \u22120.183." in " ".join(text.split())


@pytest.mark.skipif(not (REPORT / "dustysph.pdf").exists() or not (REPO / "results" / "claims.csv").exists(),
                    reason="report/dustysph.pdf not built (run the workflow)")
def test_the_report_reads_clean():
    ids = [row["id"] for row in csv.DictReader((REPO / "results" / "claims.csv").open(encoding="utf-8"))]
    found = problems(REPORT / "dustysph.html", REPORT / "dustysph.pdf", ids)
    assert not found, "\n".join(found[:20])


@pytest.mark.parametrize("text, expected", [
    ("This closes the issue's goal.", "internal wording 'issue'"),
    ("See the README for the set-up.", "internal wording 'README'"),
    ("as issue 14 found", "internal wording 'issue'"),
    ("(claims dustybox-rest-*)", "no claim 'dustybox-rest-*'"),
    ("the claim lattice-gone explains", "no claim 'lattice-gone'"),
    ("claims lattice-pulse-speed and lattice-gone", "no claim 'lattice-gone'"),
    ("(as lattice-a-vs-exact in 1D)", "no claim 'lattice-a-vs-exact'"),
])
def test_the_check_finds_internal_wording_and_unknown_claims(text, expected):
    found = build.wording_problems(text, ["lattice-pulse-speed", "lattice-pulse-order", "centre-of-mass-drift"])
    assert len(found) == 1 and found[0].startswith(expected), found


@pytest.mark.parametrize("text", [
    "claims lattice-pulse-speed and lattice-pulse-*", "the centre-of-mass velocity", "a two-stage scheme",
    "the tissue of the dust-to-gas ratio", "claim lattice-pulse-order holds",
])
def test_the_check_passes_existing_claims_and_ordinary_words(text):
    assert build.wording_problems(text, ["lattice-pulse-speed", "lattice-pulse-order", "centre-of-mass-drift"]) == []


def test_the_build_refuses_internal_wording(tmp_path, capsys):
    import shutil

    data = tmp_path / "data"
    shutil.copytree(FIXTURE, data)
    manifest = data / "report.yaml"
    text = manifest.read_text(encoding="utf-8")
    manifest.write_text(text.replace("introduction:\n", "introduction:\n  - As the README says.\n", 1),
                        encoding="utf-8")
    argv = ["--manifest", str(manifest), "--claims", str(data / "claims.yaml"), "--metrics", str(data / "metrics"),
            "--provenance", str(data / "provenance.json"), "--root", str(data), "--html", str(tmp_path / "r.html"),
            "--pdf", str(tmp_path / "r.pdf"), "--build-dir", str(tmp_path / "build")]
    assert build.main(argv) == 2
    assert "internal wording 'README'" in capsys.readouterr().err
    assert not (tmp_path / "r.html").exists() and not (tmp_path / "r.pdf").exists()


# ---------------------------------------------------------------- run ids as words

def prose_ids(html: Path, pdf: Path) -> list[str]:
    """The snake_case ids (``equilibrium_quasi_static``) a reader meets as prose: in the HTML outside code,
    data links, claim ids, maths and the provenance table; in the PDF in every character not set in the
    monospaced font of code (figures' text included). File names, dotted keys and hyphenated names are none."""
    import ctypes
    import re

    import pypdfium2.raw as raw

    text = re.sub(r'<code\b.*?</code>|<a class="(?:data|id)"[^>]*>.*?</a>|<span class="id">.*?</span>'
                  r'|<table class="provenance">.*?</table>|<math\b.*?</math>', " ", html.read_text(encoding="utf-8"),
                  flags=re.S)
    found = [f"HTML: {i}" for i in build.snake_case_ids(build.plain_text(text))]
    doc, font, flags = pdfium.PdfDocument(str(pdf)), ctypes.create_string_buffer(128), ctypes.c_int()
    for number in range(len(doc)):
        page = doc[number].get_textpage()
        chars = []
        for k in range(raw.FPDFText_CountChars(page.raw)):
            raw.FPDFText_GetFontInfo(page.raw, k, font, len(font), ctypes.byref(flags))
            chars.append(" " if b"Mono" in font.value else chr(raw.FPDFText_GetUnicode(page.raw, k)))
        found += [f"PDF p. {number + 1}: {i}" for i in build.snake_case_ids("".join(chars))]
    return found


@pytest.mark.parametrize("text, ids", [
    ("SPH front, rest_summation", ["rest_summation"]), ("two_streams_K1000", ["two_streams_K1000"]),
    ("run consistent_h1.2: flat", ["consistent_h1.2"]), ("the constant_dv theory", ["constant_dv"]),
    ("data/tables/sedimentation_runs.csv", []), ("drag.sweep_dt = full", []), ("table1-k1-floor", []),
    ("$t_\\mathrm{s}$ and $h/(c\\,t_\\mathrm{s})$", []), ("`scenes.sedimentation.quasi_static_gas_flux`", []),
    ("one dust particle, $K = 0.1$", []),
])
def test_the_check_finds_a_runs_id_in_prose_and_passes_names_and_maths(text, ids):
    assert build.snake_case_ids(text) == ids


def test_the_check_finds_a_runs_id_in_a_tables_cell_and_a_figures_legend():
    """What the builder prints in words (a table's cells: build_table) passes; an id that reached a table
    another way, or a figure's legend drawn from a run's id, is named."""
    table = build.build_table(1, "t", "t.csv", ["run", "scheme"], [["rest_summation", "two_stage"]], {}, {})
    svg = (b'<svg xmlns="http://www.w3.org/2000/svg" width="100pt" height="50pt"><g><text>two_streams_K10</text>'
           b'<!-- SPH $-\\mathrm{d}\\rho_\\mathrm{g}/\\mathrm{d}x$, equilibrium_quasi_static start --></g></svg>')
    figure = build.Figure(1, "figures/f.svg", "figure-01.svg", "", svg, "image/svg+xml", 100.0, 50.0, "f.csv")
    section = build.Section(1, "s", "S", [], [figure], [table])
    report = build.Report("t", [], [section], [], [], [])
    found = build.id_problems(report)
    assert len(found) == 2 and found[0] == "figures/f.svg prints the id 'two_streams_K10' ('two_streams_K10')"
    assert found[1].startswith("figures/f.svg prints the id 'equilibrium_quasi_static' ('SPH $-\\mathrm{d}")
    table.parts[0].rows[0][0] = "rest_summation"  # an id the builder did not print in words
    assert build.id_problems(report)[0] == "table 1 prints the id 'rest_summation' ('rest_summation')"


def test_the_build_refuses_a_figure_whose_legend_prints_a_runs_id(tmp_path, capsys):
    import shutil

    data = tmp_path / "data"
    shutil.copytree(FIXTURE, data)
    svg = data / "figures" / "wave_profile.svg"
    text = svg.read_text(encoding="utf-8")
    assert "<!-- gas -->" in text
    svg.write_text(text.replace("<!-- gas -->", "<!-- gas, rest_summation -->"), encoding="utf-8")
    argv = ["--manifest", str(data / "report.yaml"), "--claims", str(data / "claims.yaml"), "--metrics",
            str(data / "metrics"), "--provenance", str(data / "provenance.json"), "--root", str(data),
            "--html", str(tmp_path / "r.html"), "--pdf", str(tmp_path / "r.pdf"), "--build-dir", str(tmp_path / "build")]
    assert build.main(argv) == 2
    assert "figures/wave_profile.svg prints the id 'rest_summation'" in capsys.readouterr().err
    assert not (tmp_path / "r.html").exists()


@pytest.mark.skipif(not (REPORT / "dustysph.pdf").exists(), reason="report/dustysph.pdf not built (run the workflow)")
def test_the_report_prints_no_runs_id_and_the_solvers_fields_as_symbols():
    """Every run's, scene's and choice's id of the data prints in words (tables, legends, prose, reasons),
    and a solver's message its fields as the paper's symbols (ρ̂, not rhohat): nowhere but in code."""
    assert prose_ids(REPORT / "dustysph.html", REPORT / "dustysph.pdf") == []
    html = build.plain_text((REPORT / "dustysph.html").read_text(encoding="utf-8"))
    assert not any(name in html.split() or f"{name} =" in html for name in build.SOLVER_SYMBOLS)


# ---------------------------------------------------------------- references

REFERENCES = """\
- key: monaghan1997
  authors: ["Monaghan, J. J."]
  year: 1997
  title: "Implicit SPH drag and dusty gas dynamics"
  journal: "J. Comput. Phys."
  volume: 138
  pages: "801–820"
  doi: "10.1006/jcph.1997.5846"
- key: laibe2011
  authors: ["Laibe, G.", "Price, D. J."]
  year: 2011
  title: "DUSTYBOX and DUSTYWAVE"
  journal: "Mon. Not. R. Astron. Soc."
  volume: 418
  pages: "1491"
"""


def cited_fixture(tmp_path, sentence: str, references: str = REFERENCES):
    """The fixture report with a references file and ``sentence`` first in its introduction; (exit
    status, output folder)."""
    import shutil

    data = tmp_path / "data"
    shutil.copytree(FIXTURE, data)
    (data / "references.yaml").write_text(references, encoding="utf-8")
    manifest = data / "report.yaml"
    text = manifest.read_text(encoding="utf-8").replace("layout: layout.yaml\n", "layout: layout.yaml\nreferences: references.yaml\n")
    manifest.write_text(text.replace("introduction:\n", f"introduction:\n  - \"{sentence}\"\n", 1), encoding="utf-8")
    argv = ["--manifest", str(manifest), "--claims", str(data / "claims.yaml"), "--metrics", str(data / "metrics"),
            "--provenance", str(data / "provenance.json"), "--root", str(data), "--html", str(tmp_path / "r.html"),
            "--pdf", str(tmp_path / "r.pdf"), "--build-dir", str(tmp_path / "build")]
    return build.main(argv), tmp_path


def test_citations_link_to_the_reference_list_in_both_formats(tmp_path):
    status, out = cited_fixture(tmp_path, "As @monaghan1997 shows [@laibe2011; @monaghan1997], {@laibe2011}.")
    assert status == 0
    html = (out / "r.html").read_text(encoding="utf-8")
    assert '<a class="cite" href="#ref-monaghan1997">Monaghan (1997)</a> shows (' in html
    assert '(<a class="cite" href="#ref-laibe2011">Laibe &amp; Price 2011</a>; ' in html
    assert '<li id="ref-laibe2011">Laibe G., Price D. J. (2011). DUSTYBOX and DUSTYWAVE.' in html
    assert 'href="https://doi.org/10.1006/jcph.1997.5846"' in html
    text = " ".join(pdf_text(out / "r.pdf").split())
    assert "As Monaghan (1997) shows (Laibe & Price 2011; Monaghan 1997), Laibe & Price 2011." in text
    assert "Monaghan J. J. (1997). Implicit SPH drag and dusty gas dynamics. J. Comput. Phys. 138, 801–820." in text
    assert text.rindex("References") > text.index("As Monaghan (1997)")  # the list at the end


def test_a_plain_mention_of_an_entry_is_cited_too(tmp_path):
    status, out = cited_fixture(tmp_path, "As Monaghan (1997) and Laibe & Price 2011a show.")
    assert status == 0
    html = (out / "r.html").read_text(encoding="utf-8")
    assert '<a class="cite" href="#ref-monaghan1997">Monaghan (1997)</a> and ' in html
    assert '<a class="cite" href="#ref-laibe2011">Laibe &amp; Price 2011</a> show.' in html


@pytest.mark.parametrize("sentence, references, expected", [
    ("As [@monaghan1997] and @nobody2001 show.", REFERENCES, "citation '@nobody2001' is not in the references"),
    ("As [@monaghan1997] shows.", REFERENCES, "references never cited in the report: laibe2011"),
    ("As [@monaghan1997] and @laibe2011 and Lehmann & Wardle (2018) show.", REFERENCES,
     "a work cited that is not in the references: 'Lehmann & Wardle (2018)'"),
    ("As [@monaghan1997] shows.", REFERENCES.replace('"801–820"', '"801"').replace("  doi: \"10.1006/jcph.1997.5846\"\n", "  doi: \"jcph\"\n"),
     "key 'doi'"),
])
def test_the_build_refuses_a_citation_it_cannot_resolve(tmp_path, capsys, sentence, references, expected):
    status, out = cited_fixture(tmp_path, sentence, references)
    err = capsys.readouterr().err
    assert status == 2 and expected in err, err
    assert err.startswith("error: ") and err.count("\n") == 1
    assert not (out / "r.html").exists() and not (out / "r.pdf").exists()


def test_the_references_file_is_all_cited_and_complete():
    """report/references.yaml: each entry the report's text cites (the build checks it on the real text);
    here: every key is cited somewhere in the texts the report prints, and every doi is well formed."""
    import re

    from dustysph.claims import load_yaml

    refs = load_yaml(REPORT / "references.yaml")
    texts = "".join(p.read_text(encoding="utf-8") for pattern in ("report/report.yaml", "report/claims/*.yaml",
                                                                   "workflow/studies/*.yaml")
                    for p in sorted(REPO.glob(pattern)))
    for r in refs:
        assert re.search(rf"@{r['key']}\b", texts), f"{r['key']} is never cited"
        assert "doi" not in r or re.fullmatch(r"10\.\d{4,9}/\S+", r["doi"])


TYPED_VERDICT = r"claims? [a-z0-9]+(?:-[a-z0-9]+)+(?::\s*|\s*\()(?:not reproduced|reproduced|refuted|explained)\b"


@pytest.mark.parametrize("path", sorted([*(REPO / "workflow" / "studies").glob("*.yaml"), REPORT / "report.yaml"]),
                         ids=lambda p: p.name)
def test_a_verdict_in_the_prose_is_read_not_typed(path):
    """The report's text names a claim's verdict through {{ claims['id'].verdict }}: a typed one goes stale
    when the verdict changes (three sections said 'explained' of claims regraded to not reproduced)."""
    import re

    text = " ".join(path.read_text(encoding="utf-8").split())
    assert re.findall(TYPED_VERDICT, text) == []


def test_the_typed_verdict_pattern_finds_what_it_must():
    import re

    found = [t for t in ("(claim sed-gas-velocity: not reproduced)", "claim table1-k1-floor: explained",
                         "of claim sed-relative-velocity (not reproduced)",
                         "(claim sed-bar-delta-v: {{ claims['sed-bar-delta-v'].verdict }})")
             if re.search(TYPED_VERDICT, t)]
    assert len(found) == 3
