"""How every figure of the report looks, and how it is saved: at print size, text as text, with its data.

The plotting modules (``dustysph.plots.<study>``) draw from what the studies wrote (metrics and
tables), never from runs, and only they import this module: restyling a figure reruns no
simulation and no measurement (the figure rules list the plotting code, the study rules do not).

:class:`Inputs` is what a plotting module reads: a study's tables and metrics, each read recorded
for the chain of digests (``dustysph.chain``).
"""

from __future__ import annotations

import contextlib
import csv
import io
import re
from pathlib import Path

import numpy as np

from .. import records as base

# ---------------------------------------------------------------- figures
#
# Every figure is drawn at the size the report prints it (at 100 %, never scaled):
# at most TEXT_WIDTH wide, the A4 text column of report/templates/report.typ.j2
# (210 mm less two 20 mm margins = 6.69 in, less a little), with every text at
# least MIN_FONT_PT at that size. save_figure checks both, and that no two tick
# labels of an axis collide, so a figure that would print unreadably fails to be
# written at all.

TEXT_WIDTH = 6.5      # inches: a full-width figure
WIDE = (TEXT_WIDTH, 2.7)   # the usual row of two panels
SINGLE = (4.6, 3.0)   # one panel
MIN_FONT_PT = 7.0
MIN_TICK_GAP_PT = 2.0  # between neighbouring tick labels

_RC = {
    "figure.figsize": SINGLE, "figure.constrained_layout.use": True,
    "font.size": 8, "axes.titlesize": 8, "axes.labelsize": 8, "figure.titlesize": 8,
    "xtick.labelsize": 7, "ytick.labelsize": 7, "legend.fontsize": 7, "legend.title_fontsize": 7,
    "legend.framealpha": 0.85, "legend.borderaxespad": 0.3, "legend.handlelength": 1.8,
    "legend.labelspacing": 0.3, "axes.grid": True, "grid.alpha": 0.3, "grid.linewidth": 0.5,
    "axes.linewidth": 0.6, "lines.linewidth": 1.0, "lines.markersize": 3.5,
    "xtick.major.width": 0.6, "ytick.major.width": 0.6,
    # Text as text (selectable, searchable, seen by the PDF's text-layer checks) in one family that
    # matplotlib ships, so the layout it measures is the one printed: DejaVu Sans (FONT_FAMILY).
    # A browser without it falls back to its sans-serif; typst finds it in FONT_DIR (font_paths).
    # Deterministic vector output: ids from a fixed salt instead of random ones, and (save_figure) no date.
    "svg.fonttype": "none", "font.family": "sans-serif", "font.sans-serif": ["DejaVu Sans"],
    "mathtext.fontset": "dejavusans", "svg.hashsalt": "dustysph", "savefig.dpi": 200,
}
FONT_FAMILY = "DejaVu Sans"


def font_dir() -> Path:
    """The folder of the fonts matplotlib ships (DejaVu Sans among them), for a typesetter that
    embeds the SVG figures (typst: ``font_paths=[style.font_dir()]``) to print their text in the
    family it was laid out in."""
    import matplotlib

    return Path(matplotlib.get_data_path()) / "fonts" / "ttf"


def mpl():
    """matplotlib.pyplot, headless, with the report's print-size style."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update(_RC)
    _share_mathtext_parser()
    return plt


_SHARED_PARSES = 1024  # distinct (text, size) a process keeps parsed: a study's figures have under 200


def _share_mathtext_parser() -> None:
    """One mathtext parser for every renderer of the process, with a cache of its parses.

    matplotlib's text-to-path converter (which measures and draws the SVG's maths) makes a new
    ``MathTextParser`` for every renderer, and its parse cache is keyed by the parser, so a figure's
    labels were parsed again at every layout pass and every save: 220 parses of 68 distinct strings in
    the sedimentation figures, a quarter of their job.  A parse is a pure function of (text, dpi, font
    properties), so sharing it changes no byte of any figure (tests/test_figures.py)."""
    import functools

    from matplotlib import mathtext, textpath

    if getattr(textpath.TextToPath, "_dustysph_shared", False):
        return
    cached = mathtext.MathTextParser._parse_cached
    mathtext.MathTextParser._parse_cached = functools.lru_cache(_SHARED_PARSES)(getattr(cached, "__wrapped__", cached))
    shared = mathtext.MathTextParser("path")

    def init(self):
        self.mathtext_parser = shared
        self._texmanager = None

    textpath.TextToPath.__init__ = init
    textpath.TextToPath._dustysph_shared = True


def plain_ticks(axis, minor: bool = False) -> None:
    """Tick labels as plain numbers ("0.1", "−10": ``%g`` with a sign printed as a minus), not the
    formulas a log or symlog axis sets; minor ticks unlabelled unless ``minor``."""
    from matplotlib import ticker

    from ..typography import minus_signs

    axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: minus_signs(f"{v:g}")))
    if not minor:
        axis.set_minor_formatter(ticker.NullFormatter())


def _tidy_log_axes(fig) -> None:
    """A log axis spanning under two decades gets plain labels at 1, 2, 5 × 10^k, and
    no minor labels: matplotlib's default labels every minor tick there, and they collide."""
    from matplotlib import ticker

    for ax in fig.axes:
        for axis, (lo, hi) in ((ax.xaxis, ax.get_xlim()), (ax.yaxis, ax.get_ylim())):
            if axis.get_scale() != "log" or min(lo, hi) <= 0 or abs(np.log10(hi / lo)) >= 2:
                continue
            axis.set_major_locator(ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
            axis.set_minor_locator(ticker.LogLocator(base=10, subs=np.arange(2, 10) * 1.0))
            plain_ticks(axis)


def _figures(fig):
    """The figure and its subfigures, nested ones too."""
    yield fig
    for sub in fig.subfigs:
        yield from _figures(sub)


def check_print_size(fig, drawn: bool = False) -> None:
    """Refuse a figure wider than the text, with text under MIN_FONT_PT or cut off at the figure's
    edge, with panel titles (or a suptitle) that overprint each other, or with tick labels closer
    than MIN_TICK_GAP_PT (or overlapping).

    ``drawn``: the figure was just saved as SVG, which laid it out with the SVG renderer's text metrics at
    72 dpi (its unit, the pt); it is measured with those, as laid out and as printed (the raster renderer
    rounds a formula's box and a hinted glyph to whole pixels of its own dpi: a formula measured so can
    overhang the layout by a pixel)."""
    width, _ = fig.get_size_inches()
    if width > TEXT_WIDTH + 1e-9:
        raise ValueError(f"figure is {width:g} in wide; the report prints at most {TEXT_WIDTH} in")
    if not drawn:  # lay the figure out (save_figure checks after saving, which drew it)
        fig.draw_without_rendering()
        _check_layout(fig, fig.canvas.get_renderer())
        return
    from matplotlib.backends.backend_svg import RendererSVG

    dpi = fig.dpi
    fig.set_dpi(72)
    try:
        _check_layout(fig, RendererSVG(*(fig.get_size_inches() * 72), io.StringIO()))
    finally:
        fig.set_dpi(dpi)


def _check_layout(fig, renderer) -> None:
    """The checks of :func:`check_print_size` on the figure as laid out, measured by ``renderer``."""
    from matplotlib.text import Text
    edge = fig.bbox.padded(1.0)  # a pixel of slack for antialiasing
    undrawn = set()  # tick labels outside the axis limits: matplotlib keeps them but does not draw them
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            lo, hi = sorted(axis.get_view_interval())
            span = (hi - lo) * 1e-9
            undrawn |= {id(label) for tick in axis.get_major_ticks() + axis.get_minor_ticks()
                        if not lo - span <= tick.get_loc() <= hi + span for label in (tick.label1, tick.label2)}
    for text in fig.findobj(Text):
        if not (text.get_visible() and text.get_text().strip()):
            continue
        if text.get_fontsize() < MIN_FONT_PT - 1e-9:
            raise ValueError(f"text {text.get_text()!r} is {text.get_fontsize():g} pt; at least {MIN_FONT_PT} pt")
        if id(text) in undrawn:
            continue
        box = text.get_window_extent(renderer)
        over = max(edge.x0 - box.x0, box.x1 - edge.x1, edge.y0 - box.y0, box.y1 - edge.y1)
        if over > 0:
            raise ValueError(f"text {text.get_text()!r} runs {over * 72 / fig.dpi:.1f} pt past the figure's "
                             "edge (cut off in print)")
    titles = [t for ax in fig.axes for t in (ax.title, ax._left_title, ax._right_title)]
    titles += [f._suptitle for f in _figures(fig) if f._suptitle is not None]
    titles = [t for t in titles if t.get_visible() and t.get_text().strip()]
    boxes = [t.get_window_extent(renderer) for t in titles]
    for i in range(len(boxes)):
        for j in range(i + 1, len(boxes)):
            if boxes[i].overlaps(boxes[j]):
                raise ValueError(f"titles {titles[i].get_text()!r} and {titles[j].get_text()!r} overprint each other")
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            lo, hi = sorted(axis.get_view_interval())
            span = (hi - lo) * 1e-9
            labels = [tick.label1 for tick in axis.get_major_ticks() + axis.get_minor_ticks()
                      if tick.label1.get_visible() and tick.label1.get_text() and lo - span <= tick.get_loc() <= hi + span]
            gap = fig.dpi / 72 * MIN_TICK_GAP_PT / 2  # display units (pixels) per side
            boxes = [t.get_window_extent(renderer).padded(gap) for t in labels]
            for i in range(len(boxes)):
                for j in range(i + 1, len(boxes)):
                    if boxes[i].overlaps(boxes[j]):
                        raise ValueError(f"tick labels {labels[i].get_text()!r} and {labels[j].get_text()!r} "
                                         f"are closer than {MIN_TICK_GAP_PT} pt")


def figure_legend(fig, axes, ncol: int) -> None:
    """One legend below the panels, every label of ``axes`` once (inside, legends cover data)."""
    handles, labels = [], []
    for ax in np.atleast_1d(axes).ravel():
        for handle, label in zip(*ax.get_legend_handles_labels()):
            if label not in labels:
                handles.append(handle)
                labels.append(label)
    fig.legend(handles, labels, loc="outside lower center", ncol=ncol)


def _data_rows(fig) -> list[list]:
    """Every line, point set and shaded area of the figure, in data coordinates, as drawn; its titles,
    axis labels and series as plain text (their $...$ maths in Unicode, ``dustysph.mathtext.plain``)."""
    from matplotlib.collections import PolyCollection

    from ..mathtext import plain

    rows = []
    for number, ax in enumerate(fig.axes, start=1):
        panel = f"{number}: {ax.get_title()}" if ax.get_title() else str(number)
        head = [plain(" ".join(t.split())) for t in (panel, ax.get_xlabel(), ax.get_ylabel())]
        to_data = ax.transData.inverted()

        def as_drawn(artist, xy):
            if artist.get_transform() == ax.transData:
                return np.asarray(xy, dtype=float)
            return to_data.transform(artist.get_transform().transform(xy))  # e.g. axhline: x spans the axes

        def label(artist, kind):
            name = artist.get_label()
            return kind if not name or name.startswith("_") else plain(name)

        for line in ax.get_lines():
            xy = np.column_stack([np.asarray(line.get_xdata(), dtype=float), np.asarray(line.get_ydata(), dtype=float)])
            rows += [head + [label(line, "line"), "line", x, y] for x, y in as_drawn(line, xy)]
        for coll in ax.collections:
            if isinstance(coll, PolyCollection):  # fill_between bands
                for path in coll.get_paths():
                    rows += [head + [label(coll, "area"), "area", x, y] for x, y in as_drawn(coll, path.vertices)]
            else:  # scatter
                rows += [head + [label(coll, "points"), "points", x, y] for x, y in np.asarray(coll.get_offsets())]
        for patch in ax.patches:
            xy = patch.get_patch_transform().transform(patch.get_path().vertices)
            rows += [head + [label(patch, "area"), "area", x, y] for x, y in as_drawn(patch, xy)]
    return rows


def figure_data_csv(fig) -> str:
    """The CSV of what a figure draws: one row per point, tagged with its panel and series."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(["panel", "x_axis", "y_axis", "series", "kind", "x", "y"])
    for row in _data_rows(fig):
        writer.writerow(row[:5] + ["" if not np.isfinite(v) else f"{v:.10g}" for v in row[5:]])
    return buf.getvalue()


def _texts_but_ticks(artist):
    """The texts of ``artist`` and its children, less the axes' tick labels and offset texts: ``findobj``
    without making every tick of every axis (a log axis's minor ticks are a third of a figure's draw).
    The draw sets the tick labels from the axis's formatter, so a text written into one would not last."""
    from matplotlib.axis import Axis
    from matplotlib.text import Text

    for child in artist.get_children():
        if isinstance(child, Axis):
            yield child.label
            continue
        if isinstance(child, Text):
            yield child
        yield from _texts_but_ticks(child)


@contextlib.contextmanager
def _printed_minus(fig):
    """While the figure is drawn, its texts (titles, labels, legends, notes) set a sign before a number
    as a minus (``dustysph.typography``: "slope −0.28", as matplotlib sets its tick labels); after, they
    read as written again, so the CSV beside the figure keeps the ASCII hyphen-minus of the data."""
    from ..typography import minus_signs

    changed = [(t, t.get_text()) for t in _texts_but_ticks(fig) if minus_signs(t.get_text()) != t.get_text()]
    try:
        for t, text in changed:
            t.set_text(minus_signs(text))
        yield
    finally:
        for t, text in changed:
            t.set_text(text)


# A coordinate of an SVG written as "-0": a value that rounds to zero from below. Constrained layout with
# nested subfigures (layer_2d_flow) puts a subfigure's edge at 0 or at -0 (or a few 1e-17 below), depending
# on the interpreter's hash seed (PYTHONHASHSEED 0 and 5 drew different bytes), so it is written as 0.
_NEGATIVE_ZERO = re.compile(rb'(?<=[\s,"(])-0(?=[\s,")])')


def figure_bytes(fig, suffix: str) -> bytes:
    """The figure as ``.svg`` or ``.png`` bytes, deterministic (no date, no software stamp, fixed SVG
    ids, no coordinate -0: ``_NEGATIVE_ZERO``), its signs printed as minus signs, after the print-size
    checks (:func:`check_print_size`, on the layout just drawn)."""
    if suffix not in (".svg", ".png"):
        raise ValueError(f"a figure is .svg or .png, not {suffix or 'a name without a suffix'}")
    _tidy_log_axes(fig)
    buf = io.BytesIO()
    with _printed_minus(fig):
        if suffix == ".svg":
            fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
        else:
            fig.savefig(buf, format="png", metadata={"Software": None})
        # on the layout just drawn (SVG), or laid out again at the figure's own dpi (a PNG is drawn at
        # savefig.dpi, and the text boxes matplotlib keeps from it are in that dpi's pixels)
        check_print_size(fig, drawn=suffix == ".svg")
    return _NEGATIVE_ZERO.sub(b"0", buf.getvalue()) if suffix == ".svg" else buf.getvalue()


def save_figure(fig, path) -> None:
    """The figure at print size (:func:`figure_bytes`), and beside it (same name, .csv) the data it
    draws; nothing is written if a check fails."""
    import matplotlib.pyplot as plt

    path = Path(path)
    if path.suffix not in (".svg", ".png"):
        raise ValueError(f"{path}: a figure is .svg or .png")
    data = figure_bytes(fig, path.suffix)
    base.write_bytes(path.with_suffix(".csv"), figure_data_csv(fig).encode("utf-8"))
    base.write_bytes(path, data)
    plt.close(fig)


class Inputs:
    """What a plotting module reads: the tables and metrics its study wrote (each read recorded)."""

    def __init__(self, decl: dict, out):
        self.decl = decl
        self.config = decl["config"]
        self.out = Path(out)

    def table(self, name: str):
        """A table the study wrote, as a DataFrame."""
        import pandas as pd

        from .. import paths

        return pd.read_csv(io.BytesIO(base.read_bytes(paths.table_file(name, self.out))))

    def metrics(self, study: str | None = None) -> dict:
        """A study's metrics file (default: this figure's own study)."""
        from .. import paths

        return base.read_json(paths.metrics_file(study or self.decl["name"], self.out))

    def paper(self, topic: str) -> dict:
        """The paper's reported numbers for a topic (labelled as the paper's)."""
        return base.paper(topic)
