"""The PDF report's pages as a referee sees them: no blank band, and every figure inside its section.

* A blank band is a run of pixel rows with no ink inside the text area (report/build.py's PAGE less
  its margins: the page number below it is not counted): between the first and the last inked rows
  of a page, and, on any page but the document's last, from the last inked row to the bottom of the
  text area (the blank a block leaves when it does not fit and moves on). None may exceed
  MAX_BAND of the text area's height.
* A figure prints between its section's heading and the next heading (PDF outline), read from where
  its caption ("Figure N. ...") starts in the text layer; its section is the one the HTML report, built
  from the same manifest, has it in.

Checked on the fixture report (always) and on the real report/dustysph.pdf when the workflow has
built it; a made-up document shows that both checks do fail.
"""

import re
import shutil
from pathlib import Path

import numpy as np
import pytest

pdfium = pytest.importorskip("pypdfium2")
import pypdfium2.raw as pdfium_c  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
FIXTURE = REPO / "tests" / "data" / "report"
REPORT = REPO / "report"

from report_module import build, typst_pdf  # noqa: E402  (report/build.py, loaded once)

MAX_BAND = 0.10     # of the text area's height (26.5 mm of A4): a referee sees a gap, not spacing. The
                    # widest spacing the template sets, above a heading, is under 3 % (blank rows from
                    # the line above to the heading's capitals); more is room a page could not fill
SCALE = 0.5         # pixels per pt: a row is 2 pt, well below the 75 pt the limit allows, and
                    # 38 pages render in under half a second
INK = 250           # a pixel darker than this (of 255) is ink: the lightest the report prints is a
                    # 0.5 pt rule in luma(190), which a 2 pt pixel averages to about 240


def text_area_rows(page) -> tuple[np.ndarray, float]:
    """Which pixel rows of the page's text area hold ink (top to bottom), and the pt per row."""
    _, height = page.get_size()
    rows = np.asarray(page.render(scale=SCALE, grayscale=True).to_pil().convert("L"))
    margin = build.PAGE["margin_y_mm"] * build.PT_PER_MM
    top, bottom = int(np.floor(margin * SCALE)), int(np.ceil((height - margin) * SCALE))
    return (rows[top:bottom] < INK).any(axis=1), 1.0 / SCALE


def widest_band(inked: np.ndarray, to_the_bottom: bool) -> tuple[int, int]:
    """The widest run of blank rows, as (first row, end row): between inked rows, and from the last inked
    row to the bottom when ``to_the_bottom``. A page with no ink at all is one band."""
    ink = np.flatnonzero(inked)
    if len(ink) == 0:
        return 0, len(inked)
    starts, ends = ink[:-1] + 1, ink[1:]
    if to_the_bottom:
        starts, ends = np.append(starts, ink[-1] + 1), np.append(ends, len(inked))
    if len(starts) == 0:
        return 0, 0
    k = int(np.argmax(ends - starts))
    return int(starts[k]), int(ends[k])


def blank_bands(path: Path) -> list[str]:
    """Every page (but the last) with a blank band over MAX_BAND of its text area, as 'page N: ...'."""
    problems = []
    pdf = pdfium.PdfDocument(str(path))
    try:
        margin = build.PAGE["margin_y_mm"] * build.PT_PER_MM
        for number, page in enumerate(pdf, start=1):
            inked, pt = text_area_rows(page)
            start, end = widest_band(inked, to_the_bottom=number < len(pdf))
            if end - start > MAX_BAND * len(inked):
                problems.append(
                    f"page {number}: blank from {(margin + start * pt) / build.PT_PER_MM:.0f} mm to "
                    f"{(margin + end * pt) / build.PT_PER_MM:.0f} mm below the page's top, "
                    f"{(end - start) / len(inked):.1%} of the text area")
    finally:
        pdf.close()
    return problems


def figure_sections(html: str) -> dict[int, int]:
    """Figure number -> the number of the section the HTML report prints it in."""
    sections, section = {}, None
    for m in re.finditer(r'<h2 id="[^"]*">(\d+)\. |<h2[ >]|<figcaption>Figure (\d+)\. ', html):
        if m.group(0).startswith("<h2"):
            section = int(m.group(1)) if m.group(1) else None
        elif section is not None:
            sections[int(m.group(2))] = section
    return sections


def caption_places(pdf) -> dict[int, tuple[int, float]]:
    """Figure number -> (page index, pt from the page's top) of its caption, a line opening 'Figure N.'."""
    places = {}
    for index, page in enumerate(pdf):
        _, height = page.get_size()
        text = page.get_textpage()
        chars = "".join(chr(pdfium_c.FPDFText_GetUnicode(text.raw, i)) for i in range(text.count_chars()))
        for m in re.finditer(r"(?:^|(?<=\n))Figure (\d+)\. ", chars):
            places.setdefault(int(m.group(1)), (index, height - text.get_charbox(m.start())[3]))
    return places


def misplaced_figures(path: Path, sections: dict[int, int]) -> list[str]:
    """Every figure whose caption is not between its section's heading and the next heading."""
    pdf = pdfium.PdfDocument(str(path))
    try:
        headings = []  # (title, page index, pt from the top) in document order
        for mark in pdf.get_toc():
            dest = mark.get_dest()
            height = pdf[dest.get_index()].get_size()[1]
            headings.append((mark.get_title(), dest.get_index(), height - dest.get_view()[1][1]))
        numbered = {int(m.group(1)): k for k, (title, _, _) in enumerate(headings)
                    if (m := re.match(r"(\d+)\. ", title))}
        places = caption_places(pdf)
        problems = []
        for figure, section in sorted(sections.items()):
            if figure not in places or section not in numbered:
                problems.append(f"figure {figure}: no caption or no heading of section {section} found")
                continue
            k = numbered[section]
            at = places[figure]
            if at < headings[k][1:]:
                where = "above its section's heading"
            elif k + 1 < len(headings) and at > headings[k + 1][1:]:
                where = f"below the next heading, {headings[k + 1][0]!r} (page {headings[k + 1][1] + 1})"
            else:
                continue
            problems.append(f"figure {figure} of section {headings[k][0]!r} (page {headings[k][1] + 1}) prints "
                            f"on page {at[0] + 1} at {at[1] / build.PT_PER_MM:.0f} mm, {where}")
        return problems
    finally:
        pdf.close()


def _report(problems: list[str]) -> str:
    return f"{len(problems)} problems:\n" + "\n".join(problems)


def fixture_argv(data: Path, out: Path) -> list[str]:
    return ["--manifest", str(data / "report.yaml"), "--claims", str(data / "claims.yaml"),
            "--metrics", str(data / "metrics"), "--provenance", str(data / "provenance.json"),
            "--root", str(data), "--html", str(out / "r.html"), "--pdf", str(out / "r.pdf"),
            "--build-dir", str(out / "build")]


def test_the_fixture_report_has_no_blank_band_and_its_figures_in_their_sections(tmp_path):
    out = tmp_path / "out"
    assert build.main(fixture_argv(FIXTURE, out)) == 0
    assert '#section_figure("fig-1", true' in (out / "build" / "r.typ").read_text(encoding="utf-8")
    sections = figure_sections((out / "r.html").read_text(encoding="utf-8"))
    assert sections == {1: 2}
    problems = blank_bands(out / "r.pdf") + misplaced_figures(out / "r.pdf", sections)
    assert not problems, _report(problems)


def five_figures(tmp_path: Path) -> Path:
    """The fixture with five copies of section 2's figure (each about 190 pt with its caption): more than
    the rest of the page holds."""
    data = tmp_path / "data"
    shutil.copytree(FIXTURE, data)
    manifest = data / "report.yaml"
    figure = ('      - path: figures/wave_profile.svg\n'
              '        caption: "The initial velocity perturbation, {{ m.waves.n_particles }} particles."\n')
    text = manifest.read_text(encoding="utf-8")
    assert figure in text
    manifest.write_text(text.replace(figure, figure * 5), encoding="utf-8")
    return data


def test_figures_that_do_not_fit_float_to_the_next_page_in_order_and_inside_their_section(tmp_path):
    out = tmp_path / "out"
    assert build.main(fixture_argv(five_figures(tmp_path), out)) == 0
    typ = (out / "build" / "r.typ").read_text(encoding="utf-8")
    in_text = [m.group(2) == "true" for m in re.finditer(r'#section_figure\("fig-(\d+)", (true|false)', typ)]
    # the first ones print in the text after the section's paragraph, the rest float after them
    assert len(in_text) == 5 and in_text[0] and not in_text[-1] and in_text == sorted(in_text, reverse=True)
    pdf = pdfium.PdfDocument(str(out / "r.pdf"))
    try:
        places = caption_places(pdf)
    finally:
        pdf.close()
    assert sorted(places) == [1, 2, 3, 4, 5] and [places[n] for n in range(1, 6)] == sorted(places.values())
    sections = figure_sections((out / "r.html").read_text(encoding="utf-8"))
    assert sections == dict.fromkeys(range(1, 6), 2)
    assert misplaced_figures(out / "r.pdf", sections) == []


def test_a_layout_that_does_not_settle_is_kept_with_a_warning(tmp_path, monkeypatch, capsys):
    """One layout only: the first floats every figure, and the fixture's one figure lands on its
    paragraph's page, so it would move into the text; the build keeps that first layout and says so."""
    monkeypatch.setattr(build, "LAYOUT_ROUNDS", 1)
    out = tmp_path / "out"
    assert build.main(fixture_argv(FIXTURE, out)) == 0
    err = capsys.readouterr().err
    assert "warning: the figures' places did not settle in 1 layouts (figures 1 still moving)" in err
    assert '#section_figure("fig-1", false' in (out / "build" / "r.typ").read_text(encoding="utf-8")


@pytest.mark.skipif(not (REPORT / "dustysph.pdf").exists(), reason="report/dustysph.pdf not built (run the workflow)")
def test_the_report_pdf_has_no_blank_band():
    problems = blank_bands(REPORT / "dustysph.pdf")
    assert not problems, _report(problems)


@pytest.mark.skipif(not (REPORT / "dustysph.pdf").exists() or not (REPORT / "dustysph.html").exists(),
                    reason="report/dustysph.pdf and .html not built (run the workflow)")
def test_the_report_pdf_prints_every_figure_in_its_section():
    sections = figure_sections((REPORT / "dustysph.html").read_text(encoding="utf-8"))
    assert len(sections) > 10
    problems = misplaced_figures(REPORT / "dustysph.pdf", sections)
    assert not problems, _report(problems)


def test_the_checks_find_blank_bands_and_a_figure_outside_its_section(tmp_path):
    """Page 1: a band of 120 pt between two paragraphs; page 2: section 1's last lines, section 2 with its
    figure floated to the top, above section 1's lines, and a page break (the rest of the text area blank);
    page 3, the last, as short."""
    page = build.PAGE
    pdf = typst_pdf(tmp_path, (
        f'#set page(paper: "a4", margin: (x: {page["margin_x_mm"]}mm, y: {page["margin_y_mm"]}mm))\n'
        '#set text(font: "Libertinus Serif", size: 10pt)\n#set heading(numbering: "1.")\n'
        '= One\n#lorem(60)\n#v(120pt)\n#lorem(800)\n'
        '= Two\n#lorem(30)\n#figure(rect(width: 50%, height: 40pt), placement: top, numbering: none,'
        ' caption: [Figure 1. A box.])\n#lorem(30)\n#pagebreak()\n'
        '= Three\n#lorem(30)\n'))

    bands = blank_bands(pdf)
    assert [p.split(":")[0] for p in bands] == ["page 1", "page 2"], bands
    # page 1's band is the 120 pt and the blank of the leading about it (under 1 em): 120-130 of 751 pt
    assert 0.159 < float(re.search(r"([\d.]+)% of the text area", bands[0]).group(1)) / 100 < 0.174, bands

    html = '<h2 id="a">1. One</h2> <h2 id="b">2. Two</h2> <figcaption>Figure 1. A box.</figcaption>'
    assert figure_sections(html) == {1: 2}
    misplaced = misplaced_figures(pdf, figure_sections(html))
    assert len(misplaced) == 1 and misplaced[0].startswith("figure 1 of section '2. Two' (page 2) prints on page 2")
    assert misplaced[0].endswith("above its section's heading"), misplaced
    assert misplaced_figures(pdf, {1: 1}) == []  # above section 2's heading: in section 1
