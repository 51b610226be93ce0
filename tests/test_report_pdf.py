"""The PDF report's text layer: no word outside the margins, none printed over another.

Read with pypdfium2 (the `test` extra: a wheel with PDFium inside, so CI needs no system
package). Every word's box (the union of its characters' tight glyph boxes) is taken from
the text layer, page by page:

* outside the margins: a box beyond the text area of report/build.py's PAGE by more than
  MARGIN_SLACK_PT, except the page number centred in the footer;
* overprinted: two words whose boxes overlap by more than OVERLAP_FRACTION of the smaller
  one (words on neighbouring lines touch at most by a descender), unless the smaller is a
  formula's script or accent set in the other's box (a figure's mathtext places its glyphs
  one by one: the subscript of ρ̂_d and the hat of ρ̂ come apart from the ρ in the text layer).

The check runs on the fixture report (always) and on the real report/dustysph.pdf when the
workflow has built it (CI runs the workflow first); a deliberately broken page shows that the
check does fail.
"""

import unicodedata
from pathlib import Path

import numpy as np
import pytest

pdfium = pytest.importorskip("pypdfium2")
import pypdfium2.raw as pdfium_c  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
REPORT_PDF = REPO / "report" / "dustysph.pdf"

from report_module import build, typst_pdf  # noqa: E402  (report/build.py, loaded once)

MARGIN_SLACK_PT = (1.5, 2.0)  # (x, y): ink may overhang the text area a little: Typst hangs a line's
                              # final comma or full stop into the margin (at most ~0.14 em), and the
                              # first line's ascenders rise above its top edge (the cap height)
OVERLAP_FRACTION = 0.25       # of the smaller word's box
SCRIPT_RATIO = 0.8            # a word at most this font size of the other's is a script (mathtext's and
                              # Typst's are 0.7 of their base; a table cell's words are all one size)


def page_words(page) -> tuple[list[str], np.ndarray, np.ndarray]:
    """The words of a page, their boxes [n, 4] (left, bottom, right, top), in pt, and their font sizes
    (the largest of their characters').

    A word is a run of visible characters in text order, ended by a space, a line break
    or a zero-width space (where a table cell may wrap); its box is the union of the tight
    glyph boxes of its characters, so the ligatures, kerning and accents inside a word
    never count against it.
    """
    text = page.get_textpage()
    words, boxes, sizes, word, box, prev, size = [], [], [], "", None, None, 0.0

    def end():
        nonlocal word, box, prev, size
        if word:
            words.append(word)
            boxes.append(box)
            sizes.append(size)
        word, box, prev, size = "", None, None, 0.0

    n = text.count_chars()
    chars = [chr(pdfium_c.FPDFText_GetUnicode(text.raw, i)) for i in range(n)]
    for i in range(n):
        ch = chars[i]
        if ch.isspace() or not ch.isprintable() or ch == "\u200b":
            end()
            continue
        left, bottom, right, top = text.get_charbox(i)
        if right - left <= 0 or top - bottom <= 0:
            continue
        accent = unicodedata.combining(ch) or (i + 1 < n and unicodedata.combining(chars[i + 1]))
        if accent and prev is not None and left >= prev[0] - 0.1 and right <= prev[2] + 0.1:
            # a mark stacked on its base (ρ̂: the text layer gives the hat its own box over the ρ)
            word += ch
            box = (min(box[0], left), min(box[1], bottom), max(box[2], right), max(box[3], top))
            continue
        if prev is not None and (left < prev[0] - 0.1 or (not prev[1] < 0.5 * (bottom + top) < prev[3]
                                                          and not bottom < 0.5 * (prev[1] + prev[3]) < top)):
            end()  # x went back (a new line, or text placed over text), or another baseline
        word += ch
        size = max(size, pdfium_c.FPDFText_GetFontSize(text.raw, i))
        prev = (left, bottom, right, top)
        box = prev if box is None else (min(box[0], left), min(box[1], bottom), max(box[2], right), max(box[3], top))
    end()
    return words, np.array(boxes, dtype=float).reshape(-1, 4), np.array(sizes, dtype=float)


def outside_margins(words: list[str], boxes: np.ndarray, width: float, height: float) -> list[str]:
    mx = build.PAGE["margin_x_mm"] * build.PT_PER_MM - MARGIN_SLACK_PT[0]
    my = build.PAGE["margin_y_mm"] * build.PT_PER_MM - MARGIN_SLACK_PT[1]
    footer = boxes[:, 3] < my                                   # below the text area
    centred = np.abs(0.5 * (boxes[:, 0] + boxes[:, 2]) - 0.5 * width) < 20
    page_number = footer & centred & np.array([w.isdigit() for w in words], dtype=bool)
    bad = ((boxes[:, 0] < mx) | (boxes[:, 2] > width - mx) | (boxes[:, 3] > height - my) | footer) & ~page_number
    return [f"{words[i]!r} at x = {boxes[i, 0]:.1f}…{boxes[i, 2]:.1f}, y = {boxes[i, 1]:.1f}…{boxes[i, 3]:.1f}"
            for i in np.flatnonzero(bad)]


def overprinted(words: list[str], boxes: np.ndarray, sizes: np.ndarray | None = None) -> list[str]:
    """Pairs of words whose boxes overlap by more than OVERLAP_FRACTION (a sweep over x), a formula's
    script or accent in its base's box aside (``sizes``: the words' font sizes)."""
    if len(boxes) < 2:
        return []
    sizes = np.ones(len(boxes)) if sizes is None else np.asarray(sizes, dtype=float)
    marks = np.array([all(unicodedata.combining(c) for c in w) for w in words], dtype=bool)
    order = np.argsort(boxes[:, 0], kind="stable")
    b = boxes[order]
    area = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
    # b is sorted by left edge: every box that can overlap box p starts before p's right edge
    reach = np.searchsorted(b[:, 0], b[:, 2], side="left") - np.arange(len(b))
    found = []
    for k in range(1, int(reach.max()) + 1):
        i = np.arange(len(b) - k)
        j = i + k
        dx = np.minimum(b[i, 2], b[j, 2]) - np.maximum(b[i, 0], b[j, 0])
        dy = np.minimum(b[i, 3], b[j, 3]) - np.maximum(b[i, 1], b[j, 1])
        hit = (dx > 0) & (dy > 0) & (dx * dy > OVERLAP_FRACTION * np.minimum(area[i], area[j]))
        p, q = order[i], order[j]
        first = np.where(marks[p] | marks[q], marks[p], sizes[p] <= sizes[q])  # p is the script (or mark)
        small, large = np.where(first, i, j), np.where(first, j, i)  # it and its base, in b's order
        within = (b[small, 0] >= b[large, 0] - 1.0) & (b[small, 2] <= b[large, 2] + 1.0)  # in the base's x range
        script = (np.minimum(sizes[p], sizes[q]) <= SCRIPT_RATIO * np.maximum(sizes[p], sizes[q])) | marks[p] | marks[q]
        hit &= ~(script & within)
        found += [tuple(sorted((order[p], order[q]))) for p, q in zip(i[hit], j[hit])]
    return [f"{words[p]!r} and {words[q]!r} at x = {boxes[p, 0]:.1f}, y = {boxes[p, 1]:.1f}"
            for p, q in sorted(found)]


def check_pdf(path: Path) -> list[str]:
    """Every problem of the text layer, as 'page N: ...' lines."""
    problems = []
    pdf = pdfium.PdfDocument(str(path))
    try:
        for number, page in enumerate(pdf, start=1):
            width, height = page.get_size()
            words, boxes, sizes = page_words(page)
            problems += [f"page {number}: outside the margins: {p}" for p in outside_margins(words, boxes, width, height)]
            problems += [f"page {number}: overprinted: {p}" for p in overprinted(words, boxes, sizes)]
    finally:
        pdf.close()
    return problems


def _report(problems: list[str]) -> str:
    return f"{len(problems)} problems, e.g.\n" + "\n".join(problems[:40])


@pytest.mark.skipif(not REPORT_PDF.exists(), reason="report/dustysph.pdf not built (run the workflow)")
def test_the_report_pdf_keeps_every_word_inside_the_margins_and_apart():
    problems = check_pdf(REPORT_PDF)
    assert not problems, _report(problems)


def test_the_fixture_report_pdf_passes_the_text_layer_check(tmp_path):
    out = tmp_path / "out"
    argv = ["--manifest", str(REPO / "tests/data/report/report.yaml"),
            "--claims", str(REPO / "tests/data/report/claims.yaml"),
            "--metrics", str(REPO / "tests/data/report/metrics"),
            "--provenance", str(REPO / "tests/data/report/provenance.json"),
            "--root", str(REPO / "tests/data/report"), "--html", str(out / "r.html"),
            "--pdf", str(out / "r.pdf"), "--build-dir", str(out / "build")]
    assert build.main(argv) == 0
    problems = check_pdf(out / "r.pdf")
    assert not problems, _report(problems)


def test_the_check_finds_overprinted_and_outside_text(tmp_path):
    """A page with two words set over each other (as an overfull table cell runs into the next)
    and one pushed past the right margin. (PDFium drops a word drawn twice at the same place,
    the fake-bold trick, so the two words differ.)"""
    pdf = typst_pdf(tmp_path, (
        '#set page(paper: "a4", margin: (x: 20mm, y: 22mm))\n'
        '#set text(font: "Libertinus Serif", size: 10pt)\n'
        'Plain words. #place(dx: 0pt, dy: 0pt)[Overprinted] #place(dx: 4pt, dy: 0.5pt)[Collision]\n'
        '#place(dx: 480pt, dy: 40pt)[Outside]\n'))
    problems = check_pdf(pdf)
    assert [p for p in problems if "overprinted" in p] == [
        p for p in problems if "'Overprinted' and 'Collision'" in p or "'Collision' and 'Overprinted'" in p] != []
    assert [p.split(" at ")[0] for p in problems if "outside" in p] == ["page 1: outside the margins: 'Outside'"]
