"""Figures at print size (dustysph.plots.style): refused when they would print unreadably,
deterministic SVG, and the CSV of what they draw beside them."""

import csv
import io
import re

import numpy as np
import pytest

from dustysph.plots import style as base


@pytest.fixture
def plt():
    return base.mpl()


def _figure(plt, width=3.0, **text):
    fig, ax = plt.subplots(figsize=(width, 2.0))
    ax.plot([0, 1, 2], [1.0, 0.5, 0.25], "o-", label="ours")
    ax.axhline(0.5, color="k", label="reference")
    ax.fill_between([0, 1], [0.1, 0.2], [0.3, 0.4], label="band")
    ax.set_xlabel("x [length]", **text)
    ax.set_ylabel("v")
    ax.set_title("panel")
    return fig


def test_a_figure_is_refused_wider_than_the_text_or_with_small_text(plt, tmp_path):
    with pytest.raises(ValueError, match="6.6 in wide; the report prints at most 6.5 in"):
        base.save_figure(_figure(plt, width=6.6), tmp_path / "wide.svg")
    with pytest.raises(ValueError, match="'x \\[length\\]' is 6 pt; at least 7.0 pt"):
        base.save_figure(_figure(plt, fontsize=6), tmp_path / "small.svg")
    fig, ax = plt.subplots(figsize=(1.5, 1.0))
    ax.plot([0, 1e6], [0, 1])
    ax.set_xticks(np.linspace(0, 1e6, 9))
    with pytest.raises(ValueError, match="tick labels .* closer than 2.0 pt"):
        base.save_figure(fig, tmp_path / "crowded.svg")
    assert not list(tmp_path.iterdir())  # nothing written


def test_svg_bytes_are_deterministic_and_undated(plt, tmp_path):
    base.save_figure(_figure(plt), tmp_path / "a.svg")
    base.save_figure(_figure(plt), tmp_path / "b.svg")
    a = (tmp_path / "a.svg").read_bytes()
    assert a == (tmp_path / "b.svg").read_bytes()
    assert b"<dc:date>" not in a and b'width="216pt" height="144pt"' in a
    assert b"<text" in a and b"panel</text>" in a  # text as text (selectable, searchable)
    assert set(re.findall(rb"font-family: ([^;\"]*)", a)) <= {b"'DejaVu Sans'", b"'DejaVu Sans', sans-serif"}


def test_figure_text_prints_as_text_in_the_family_it_was_laid_out_in(plt, tmp_path):
    """typst, given the fonts matplotlib ships (style.font_dir), prints the SVG's text as text in
    DejaVu Sans: a PDF's text layer holds it (searchable, and seen by the overprint check)."""
    typst = pytest.importorskip("typst")
    pdfium = pytest.importorskip("pypdfium2")
    base.save_figure(_figure(plt), tmp_path / "f.svg")
    (tmp_path / "m.typ").write_text('#set page(width: 4in, height: 3in, margin: 0.2in)\n#image("f.svg")\n')
    pdf = typst.compile(str(tmp_path / "m.typ"), root=str(tmp_path), font_paths=[str(base.font_dir())],
                        ignore_system_fonts=True, format="pdf")
    assert re.search(rb"/BaseFont\s*/[A-Z]{6}\+DejaVuSans\b", pdf)
    text = "".join(pdfium.PdfDocument(pdf)[0].get_textpage().get_text_range().split())  # placed glyph by glyph
    assert "panel" in text and "x[length]" in text


def test_the_csv_beside_a_figure_holds_what_it_draws(plt, tmp_path):
    base.save_figure(_figure(plt), tmp_path / "f.svg")
    rows = list(csv.DictReader(io.StringIO((tmp_path / "f.csv").read_text(encoding="utf-8"))))
    ours = [(float(r["x"]), float(r["y"])) for r in rows if r["series"] == "ours"]
    assert ours == [(0.0, 1.0), (1.0, 0.5), (2.0, 0.25)]
    assert {r["panel"] for r in rows} == {"1: panel"} and {r["x_axis"] for r in rows} == {"x [length]"}
    reference = [r for r in rows if r["series"] == "reference"]
    assert {float(r["y"]) for r in reference} == {0.5} and len(reference) == 2  # axhline, in data coordinates
    assert {r["kind"] for r in rows} == {"line", "area"}


def test_a_figure_prints_its_signs_as_minus_signs_and_its_csv_keeps_the_hyphen(plt, tmp_path):
    """Legend, title and labels print "slope −0.28" (U+2212, as matplotlib prints its tick labels); the
    CSV beside the figure, which is data, keeps the ASCII "-0.28" of the label as written; a hyphen in a
    word or a formula's own minus is left alone."""
    fig, ax = plt.subplots(figsize=(3.0, 2.0))
    ax.plot([0, 1], [1.0, 0.5], label="fit: slope -0.28")
    ax.plot([0, 1], [0.8, 0.4], label="gas-major, $10^{-3}$")
    ax.legend()
    ax.set_title("outside: fit -0.100")
    ax.set_xlabel("x [length]")
    base.save_figure(fig, tmp_path / "f.svg")
    svg = (tmp_path / "f.svg").read_text(encoding="utf-8")
    assert "fit: slope \u22120.28" in svg and "outside: fit \u22120.100" in svg
    assert "slope -0.28" not in svg and "fit -0.100" not in svg and "gas-major" in svg
    rows = list(csv.DictReader(io.StringIO((tmp_path / "f.csv").read_text(encoding="utf-8"))))
    assert {r["series"] for r in rows} == {"fit: slope -0.28", "gas-major, 10⁻³"}
    assert {r["panel"] for r in rows} == {"1: outside: fit -0.100"}
    assert ax.get_title() == "outside: fit -0.100"  # the figure reads as written after it is drawn


def test_a_coordinate_rounded_to_minus_zero_is_written_as_zero(plt):
    """An edge a hair below 0 (constrained layout puts a nested subfigure's there or at 0, by the hash
    seed) is written "0", not "-0"; -0.5, -01 and the like are left alone."""
    fig = plt.figure(figsize=(2.0, 2.0), layout="none")
    ax = fig.add_axes([-1e-17, 0.25, 0.5, 0.5])
    ax.plot([-0.5, 0.5], [0.0, 1.0])
    ax.set_axis_off()  # (its tick labels would run past the figure's edge)
    svg = base.figure_bytes(fig, ".svg")
    assert b"M 0 " in svg and not re.search(rb'[\s,"(]-0[\s,")]', svg)
    assert base._NEGATIVE_ZERO.sub(b"0", b'd="M -0 35.1 L -0.5 -0\nL -01 -0,2 (-0)"') == b'd="M 0 35.1 L -0.5 0\nL -01 0,2 (0)"'


def test_short_log_axes_get_plain_labels_that_do_not_collide(plt, tmp_path):
    def draw():
        fig, ax = plt.subplots(figsize=(2.2, 2.0))
        ax.loglog([0.02, 0.19], [1e-2, 1e-1])
        return fig, ax

    fig, _ = draw()
    with pytest.raises(ValueError, match="closer than"):  # matplotlib's own labels: 2x10^-2, 3x10^-2, ...
        base.check_print_size(fig)
    fig, ax = draw()
    base.save_figure(fig, tmp_path / "log.svg")
    labels = [t.get_text() for t in ax.xaxis.get_majorticklabels()
              if ax.get_xlim()[0] <= t.get_position()[0] <= ax.get_xlim()[1]]
    assert labels == ["0.02", "0.05", "0.1", "0.2"]


def test_text_cut_off_at_the_figure_edge_is_refused(plt, tmp_path):
    """A legend too wide for its figure prints cut off (the remedies' order legend in two columns did)."""
    fig, ax = plt.subplots(figsize=(3.0, 2.5), layout="constrained")
    for n in range(4):
        ax.plot([0, 1], [n, n + 1], label=f"a rather long series label number {n}: order 1.82")
    base.figure_legend(fig, [ax], ncol=2)
    with pytest.raises(ValueError, match="pt past the figure's edge"):
        base.save_figure(fig, tmp_path / "wide.svg")
    assert not (tmp_path / "wide.svg").exists() and not (tmp_path / "wide.csv").exists()
    fig, ax = plt.subplots(figsize=(3.0, 2.5), layout="constrained")
    for n in range(4):
        ax.plot([0, 1], [n, n + 1], label=f"series {n}")
    base.figure_legend(fig, [ax], ncol=2)
    base.save_figure(fig, tmp_path / "fits.svg")
