"""Build the dustysph report, HTML and PDF, from generated files only.

Inputs: a manifest (title, introduction and sections, whose paragraphs are
Jinja2 templates over the metrics ``m['study']['key']``) and its table layout
(``layout:``, report/tables.yaml: the columns each table shows, their headers
with units, which go to the appendix), the claims file, the metrics directory
and the workflow's provenance JSON. Every number in the text is read from those
files.

What the reader gets: a table of contents; a summary that names the claims not
reproduced and the fragile ones first, each linked to its section and figures;
the provenance warnings, if any, at the top; figures printed at the size they
were drawn (never wider than the text), each linked to the CSV of what it draws
and, in the PDF, inside its section: in the text where it fits, else at the top
of the next page (:func:`compile_pdf`);
tables that fit the page (numbers to 4 figures, long text as footnotes, wide
tables transposed or split, long ones in the HTML's appendix (the PDF links their CSV); a table breaks between
rows, its header repeated), each linked to its CSV.

Outputs are written atomically; the PDF is compiled by the Typst compiler in
the ``typst`` wheel, with its bundled fonts only and no document date, so equal
inputs give byte-identical files.

Usage::

    python report/build.py --manifest report/report.yaml --claims report/claims.yaml \
        --metrics results/metrics --provenance results/provenance.json \
        --html report/dustysph.html --pdf report/dustysph.pdf \
        [--root .] [--build-dir report/build]

Bad input (a missing file, bad YAML, a missing metric, ...) exits with status
2 and one ``error: ...`` line on stderr, leaving no output behind.
"""

from __future__ import annotations

import argparse
import base64
import concurrent.futures
import dataclasses
import csv
import io
import json
import math
import os
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

import jinja2
import typst
from markupsafe import Markup, escape

from dustysph.claims import (SLUG, VERDICTS, ClaimResult, ClaimsError, evaluate, load_claims,
                             load_metrics, load_yaml, validate, write_atomic)
from dustysph import mathtext
from dustysph import schema as case_schema
from dustysph import typography, wording
from dustysph.typography import minus_signs
from dustysph import verdicts as verdicts_mod
from dustysph.claims import fmt as claims_fmt

TEMPLATES = Path(__file__).resolve().parent / "templates"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


class BuildError(Exception):
    """Input the report cannot be built from."""


# ---------------------------------------------------------------- numbers in text

_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


# The report prints a sign before a number as a minus (dustysph.typography.minus_signs): the numbers it
# formats (fmt, given, short_number, display_cell) and the text it reads from claims.csv (its prose
# filters, not code, a path or an id); the data files it links keep their ASCII hyphen-minus.


def ascii_minus_problems(text: str) -> list[str]:
    """Each hyphen-minus in a report's plain text that stands as a sign before a number (with its context)."""
    return [f"an ASCII hyphen as a minus: ...{' '.join(text[max(0, m.start() - 40):m.end() + 12].split())}..."
            for m in typography.SIGN.finditer(text)]


def fmt(x, sig: int = 3) -> str:
    """``x`` to ``sig`` significant figures: 0.000123, 0.700, 1.23×10⁶, −2.5 (``dustysph.claims.fmt``,
    which the claims' notes in claims.csv use, with its sign as a minus: this is the report's)."""
    if isinstance(x, jinja2.Undefined):
        x._fail_with_undefined_error()
    return minus_signs(claims_fmt(x, sig))


def num(x, sig: int = 4) -> str:
    """A table cell: ``fmt`` to 4 figures, a dash for no value."""
    return "—" if x is None else fmt(x, sig)


def given(x) -> str:
    """A number typed in the claims file (paper value, tolerance), in short %g form."""
    return "—" if x is None else minus_signs(f"{x:g}")


def short_number(x: float) -> str:
    """A number typed in a claims file, in words a reader takes in: 0.01, 1.8, 1×10⁻¹³, −0.19."""
    text = f"{x:g}"
    mantissa, _, exponent = text.partition("e")
    return minus_signs(f"{mantissa}×10{str(int(exponent)).translate(_SUPERSCRIPT)}" if exponent else mantissa)


def reference_words(kind: str) -> str:
    """What a claim's bold target is, in words, when no theory computes it: "reference 0", "threshold 0.5"."""
    return {"zero": "reference", "threshold": "threshold", "run": "run"}.get(kind, "")


def tolerance_words(tolerance, compare: str, target=None) -> str:
    """A claim's tolerance in words: "± 0.01", "± 2 %", "at least 1.8", "at most 0.5 + 0.1"."""
    if tolerance is None:
        return "—"
    tol = float(tolerance)
    if compare == "rel":
        return f"± {short_number(tol * 100)} %" if tol * 100 >= 1e-3 else f"± {short_number(tol)} relative"
    if compare in ("at_least", "at_most"):
        bound = "at least" if compare == "at_least" else "at most"
        if target is None:
            return f"{bound} the target" + (f", by {short_number(tol)}" if tol else "")
        slack = "" if tol == 0 else (f" − {short_number(tol)}" if compare == "at_least" else f" + {short_number(tol)}")
        return f"{bound} {short_number(float(target))}{slack}"
    return f"± {short_number(tol)}"


class Metrics(dict):
    """All metrics, {study: Study}; a missing study or key fails loudly."""


class Study(dict):
    """One study's metrics, {key: value}, knowing its own name for error messages."""

    def __init__(self, name: str, values: dict):
        super().__init__(values)
        self.study_name = name


class MetricUndefined(jinja2.StrictUndefined):
    """StrictUndefined whose message names the missing study or metric."""

    @property
    def _undefined_message(self) -> str:
        obj, name = self._undefined_obj, self._undefined_name
        if isinstance(obj, Study):
            return f"no metric '{obj.study_name}.{name}'"
        if isinstance(obj, Metrics):
            return f"no metrics file for study '{name}'"
        return super()._undefined_message


# Booleans print as in the JSON files (true/false), not as Python's True/False.
_TEXT_ENV = jinja2.Environment(undefined=MetricUndefined, autoescape=False,
                               finalize=lambda v: str(v).lower() if isinstance(v, bool) else v)
_TEXT_ENV.filters["fmt"] = fmt
_TEXT_ENV.filters["words"] = wording.ids_in_words  # a run's id from the metrics in words (the data keep the id)


def render_text(template: str, context: dict, where: str) -> str:
    """Render one manifest text (a Jinja2 template); whitespace collapses."""
    try:
        text = _TEXT_ENV.from_string(template).render(**context)
    except (jinja2.TemplateError, TypeError, ValueError) as e:
        raise BuildError(f"{where}: {getattr(e, 'message', None) or e}") from None
    text = " ".join(text.split())
    try:  # a formula outside the subset is named here with where it is (the claims' texts: when rendered)
        for formula in mathtext.split_maths(text)[1::2]:
            mathtext.to_typst(formula)
    except mathtext.MathError as e:
        raise BuildError(f"{where}: {e}") from None
    return text


# ---------------------------------------------------------------- page and table geometry

# One source for the page: the Typst template sets its margins from these, the table
# layout fits into the text width, figures are checked against it, and the PDF check
# (tests/test_report_pdf.py) looks for words outside these margins.
PAGE = {"paper": "a4", "width_mm": 210.0, "height_mm": 297.0, "margin_x_mm": 20.0, "margin_y_mm": 16.0}
PT_PER_MM = 72.0 / 25.4
TEXT_WIDTH_PT = (PAGE["width_mm"] - 2 * PAGE["margin_x_mm"]) * PT_PER_MM  # 481.9 pt = 6.69 in
TABLE_FONT_PT = 7.5
CELL_INSET_PT = 3.0       # horizontal padding on each side of a table cell
CHAR_EM = 0.49            # Libertinus Serif advance per character, measured: 0.40 (prose) to 0.48 (identifiers) em
BOLD = 1.10               # headers are bold (measured 1.09-1.10 times wider)
LONG_TABLE_ROWS = 15      # a table with more rows goes to the HTML's appendix, the PDF linking its CSV (unless its layout says)
WRAP_AFTER = re.compile(r"([_+/,;=&])")  # where a long word in a text cell may wrap
# A formula's character in print (Typst's maths font, italic) against one of prose, measured at 7.5 pt:
# h/Δx 1.25, N 1.30, ΔV 1.27 times the width of the same characters in Libertinus Serif.
MATHS_EM = 1.3

VERDICT_MEANING = {  # the ladder of dustysph.claims (judged in the order of claims.LADDER: refuted before explained)
    "reproduced": "error within tolerance",
    "explained": "not within tolerance and not refuted, but the same measurement with one choice the paper "
                 "leaves open changed (the counterfactual) is, against the same reference and tolerance",
    "refuted": "not within tolerance, and an independent model computed by the suite predicts our value "
               "while contradicting the paper's number or stated cause",
    "not reproduced": "none of these, or a measurement that could not be made cleanly",
}
# Claims read first in the summary: the ones not reproduced, then the fragile ones.
_READ_FIRST = {"not reproduced": 0, "refuted": 1}
_EXTRA_CLAIM_FIELDS = (("robustness", "Robustness"), ("holds_for", "Holds for"), ("scans", "Scans"),
                       ("convergence", "Convergence"), ("counterfactual", "Counterfactual"), ("model", "Model"),
                       ("evidence", "Evidence"))

_CAPTIONED = {
    "type": "object", "additionalProperties": False, "required": ["path", "caption"],
    "properties": {"path": {"type": "string", "minLength": 1}, "caption": {"type": "string"}},
}
_TEXTS = {"type": "array", "items": {"type": "string"}}
MANIFEST_SCHEMA = {
    "type": "object", "additionalProperties": False,
    "required": ["title", "introduction", "sections"],
    "properties": {
        "title": {"type": "string", "minLength": 1},
        "layout": {"type": "string", "minLength": 1},
        "references": {"type": "string", "minLength": 1},
        "introduction": _TEXTS,
        "sections": {"type": "array", "items": {
            "type": "object", "additionalProperties": False, "required": ["id", "title"],
            "properties": {
                "id": {"type": "string", "pattern": SLUG},
                "title": {"type": "string", "minLength": 1},
                "paragraphs": _TEXTS,
                "figures": {"type": "array", "items": _CAPTIONED},
                "tables": {"type": "array", "items": _CAPTIONED},
            },
        }},
    },
}
_NAMES = {"type": "array", "minItems": 1, "items": {"type": "string", "minLength": 1}}
_HEADERS = {"type": "object", "additionalProperties": {"type": "string", "minLength": 1}}
LAYOUT_SCHEMA = {
    "type": "object", "additionalProperties": False,
    "properties": {
        "headers": _HEADERS,
        "tables": {"type": "object", "additionalProperties": {
            "type": "object", "additionalProperties": False,
            "properties": {"show": _NAMES, "headers": _HEADERS, "footnotes": _NAMES,
                           "transpose": {"type": "boolean"}, "appendix": {"type": "boolean"},
                           "note": {"type": "string", "minLength": 1},
                           # other files of the same runs the legend links (path: what it holds)
                           "also": _HEADERS},
        }},
    },
}


REFERENCES_SCHEMA = {
    "type": "array", "items": {
        "type": "object", "additionalProperties": False,
        "required": ["key", "authors", "year", "title", "journal", "volume", "pages"],
        "properties": {
            "key": {"type": "string", "pattern": r"^[a-z][a-z-]*[0-9]{4}[a-z]?$"},
            "authors": {"type": "array", "minItems": 1, "items": {"type": "string", "pattern": r"^[^,]+, \S"}},
            "year": {"type": "integer"},
            "title": {"type": "string", "minLength": 1},
            "journal": {"type": "string", "minLength": 1},
            "volume": {"type": ["integer", "string"]},
            "pages": {"type": "string", "minLength": 1},
            "doi": {"type": "string", "pattern": r"^10\.[0-9]{4,9}/\S+$"},
        },
    },
}


# A figure's text on a phone: never smaller than 9 CSS px (a legend below that is not read); a figure
# whose text would be scrolls sideways in its own box instead of shrinking further.
MIN_SCREEN_TEXT_PX = 9
MIN_FIGURE_FONT_PT = 7.0   # dustysph.plots.style.MIN_FONT_PT: save_figure refuses smaller text


# ---------------------------------------------------------------- document model

@dataclass
class Figure:
    number: int
    source: str       # path as in the manifest
    name: str         # file name inside the Typst build directory
    caption: str
    data: bytes
    mime: str
    width_pt: float
    height_pt: float
    csv: str          # the CSV of what the figure draws, beside it

    @property
    def width_px(self) -> int:  # CSS px are 1/96 in, pt 1/72 in
        return round(self.width_pt * 4 / 3)

    @property
    def height_px(self) -> int:
        return round(self.height_pt * 4 / 3)

    @property
    def smallest_text_pt(self) -> float:
        """The smallest text of the figure at its print size: an SVG's smallest font-size (user units
        scaled by its viewBox), a text set as maths (matplotlib's mathtext: one <tspan> a glyph) by its
        largest glyph, its sub- and superscripts being 70 % of it as in print; a PNG's text is not read
        back, so the floor dustysph.plots.style holds every figure to (MIN_FONT_PT)."""
        if self.mime != "image/svg+xml":
            return MIN_FIGURE_FONT_PT
        text = self.data.decode("utf-8", "replace")
        box = re.search(r'viewBox="[-\d.]+ [-\d.]+ ([\d.]+) [\d.]+"', text[:4096])
        scale = self.width_pt / float(box.group(1)) if box and float(box.group(1)) > 0 else 1.0
        size = re.compile(r'font-size[:=]\s*"?([\d.]+)')
        sizes = []
        for m in re.finditer(r"<text\b([^>]*)>(.*?)</text>", text, re.DOTALL):
            inner = [float(x) for x in size.findall(m.group(2))]
            own = size.search(m.group(1))
            if inner or own:
                sizes.append(max(inner) if inner else float(own.group(1)))
        return min(sizes) * scale if sizes else MIN_FIGURE_FONT_PT

    @property
    def min_width_px(self) -> int:
        """The narrowest the HTML shows the figure (narrower screens scroll it in its box): where its
        smallest text is MIN_SCREEN_TEXT_PX, and never wider than it was drawn."""
        text_px = self.smallest_text_pt * 4 / 3
        return min(self.width_px, math.ceil(self.width_px * MIN_SCREEN_TEXT_PX / text_px))


@dataclass
class TablePart:
    header: list[str]
    rows: list[list[str]]
    align: list[str]          # "left" or "right", per column
    widths_pt: list[float]    # for the PDF
    wrap_headers: bool = False  # headers that are data (a transposed table) wrap like text


@dataclass
class Table:
    number: int
    caption: str
    csv: str
    parts: list[TablePart]
    n_rows: int
    n_columns: int
    hidden: list[str]
    footnotes: list[str]
    note: str | None
    appendix: bool
    transposed: bool
    also: list[tuple[str, str]] = field(default_factory=list)  # (what it holds, path): other files it links


@dataclass
class Claim:
    """A judged claim (``claims.ClaimResult``) as the report shows it. The columns that
    issue-9 results may carry (robust, robustness, ...) are read when present."""

    result: ClaimResult
    section_number: int
    section_id: str
    section_title: str
    figures: list[int]

    def __getattr__(self, name):
        if name == "result":  # not yet set (copy, pickle): no recursion
            raise AttributeError(name)
        return getattr(self.result, name)

    @property
    def fragile(self) -> bool:
        robust = getattr(self.result, "robust", None)
        return robust is False or str(robust).strip().lower() == "false"

    @property
    def extras(self) -> list[tuple[str, str]]:
        out = []
        for key, label in _EXTRA_CLAIM_FIELDS:
            value = getattr(self.result, key, None)
            if value not in (None, ""):
                out.append((label, str(value)))
        return out

    def _field(self, name: str) -> str:
        value = getattr(self.result, name, None)
        return "" if value is None else str(value)

    @property
    def reruns(self) -> tuple[list[Rerun], str]:
        """The robustness column read back: (reruns, the text that is none)."""
        return parse_reruns(self._field("robustness"), self.verdict)

    @property
    def scan(self) -> tuple[str, list[Rerun]]:
        """The scans column read back: (the quantity scanned, one rerun per value)."""
        return parse_scans(self._field("scans"), self.verdict)

    @property
    def conditional(self) -> bool:
        """Reproduced at some of the values scanned only (``claims.reproduced_groups``)."""
        return self.verdict == "reproduced" and bool(self._field("holds_for"))

    @property
    def in_words(self) -> str:
        return numbers_in_words(self)

    @property
    def paper_number(self) -> str:
        """The paper's number as the card gives it (``given``), a dash where the paper gives none."""
        return given(self.paper_value)

    @property
    def ours_number(self) -> str:
        """Ours as the card's numbers in words give it (``fmt`` to 4 figures), or 'not measured'."""
        return "not measured" if self.ours is None else fmt(self.ours, 4)

    @property
    def passes_if(self) -> str:
        """'' for a claim reproduced; else :func:`would_pass`."""
        return "" if self.verdict == "reproduced" else would_pass(self)

    @property
    def rank(self) -> int:
        if self.verdict in _READ_FIRST:
            return _READ_FIRST[self.verdict]
        return 2 if self.fragile else 3 if self.verdict == "explained" else 4


# ---------------------------------------------------------------- claim cards: the evidence columns read back

# What a rerun of a claim can give (claims.csv's robustness and scans columns): a verdict, or neither.
_RERUN_OUTCOMES = ("not reproduced", "reproduced", "refuted", "explained", "unmeasured", "does not enter")
_RERUN = re.compile(r"(?P<label>.+?): (?P<outcome>" + "|".join(_RERUN_OUTCOMES) + r")(?: \((?P<detail>.*)\))?")
_SCAN_VALUE = re.compile(r"(?P<value>[^\s(]+)(?: \((?P<tags>[^)]*)\))?")
_OUTCOME = re.compile(r"(?P<value>.+?) \((?:error (?P<error>[^,)]+)|ours [^,]+), (?P<within>within|outside)[^)]*\)\s*$")


def split_outside(text: str, sep: str = "; ") -> list[str]:
    """``text`` split at ``sep`` where no parenthesis or bracket is open (a reason in parentheses may
    hold a '; ' of its own)."""
    parts, depth, start, i = [], 0, 0, 0
    while i < len(text):
        ch = text[i]
        depth += ch in "(["
        depth -= ch in ")]" and depth > 0
        if depth == 0 and text.startswith(sep, i):
            parts.append(text[start:i])
            start = i = i + len(sep)
            continue
        i += 1
    parts.append(text[start:])
    return [p.strip() for p in parts if p.strip()]


# claims.csv writes a value that could not be measured as "<metric> unmeasured: <reason>" (the metric of a
# rerun as robustness_<study>.<study>.<key>@<variation>), once per metric, and a solver's message names its
# fields in ASCII (rhohat, theta_g): data for a program. The report prints each reason once, without the
# metric's key, the fields as the paper's symbols and a variation's id in words; the data keep them.
_UNMEASURED_REF = re.compile(r"(?<![\w.])[a-z]\w*(?:\.\w+)+(?:@\w+)? unmeasured: ")
SOLVER_SYMBOLS = {"rhohat": "$\\hat\\rho$", "theta_g": "$\\theta_\\mathrm{g}$", "theta_d": "$\\theta_\\mathrm{d}$"}
_SOLVER_SYMBOL = re.compile(r"(?<![\w\\])(" + "|".join(SOLVER_SYMBOLS) + r")(?!\w)")
_UNDER = re.compile(r"\bunder (\w+)")
_FORMULA = re.compile(r"((?<!\\)\$(?:[^$\\]|\\.)*?(?<!\\)\$|`[^`\n]+`)")  # a formula or a code span


def reason_words(text: str, lead: str = "") -> str:
    """A reason of claims.csv as the report prints it: each '; '-part's "<metric> unmeasured: " prefix as
    ``lead``, a part repeated (the same reason for two metrics) once, the solver's field names as maths
    ("gas density rhohat = -2.03948" → "gas density $\\hat\\rho$ = -2.03948"), "under h1p0" and a run's id
    in words ("consistent_h1: ..." → "consistent, $h/\\Delta x = 1$: ...")."""
    def prose(piece: str) -> str:
        piece = wording.ids_in_words(_SOLVER_SYMBOL.sub(lambda m: SOLVER_SYMBOLS[m.group(1)], piece))
        return _UNDER.sub(lambda m: "under " + (label_words(m.group(1)) if "_" in m.group(1)
                                                 or wording.PARAMETER.fullmatch(m.group(1)) else m.group(1)), piece)

    parts = []
    for part in split_outside(text or ""):
        part = _UNMEASURED_REF.sub(lead, part)
        part = "".join(p if i % 2 else prose(p) for i, p in enumerate(_FORMULA.split(part)))
        if part not in parts:
            parts.append(part)
    return "; ".join(parts)


def note_words(text: str) -> str:
    """A claim's note as printed: its reasons (:func:`reason_words`, a metric's "unmeasured" as "Not
    measured"), ending as a sentence."""
    text = reason_words(text, lead="Not measured: ")
    return text if not text or text.rstrip()[-1] in ".!?)" else text + "."


# A case's setting named in a claim's text ("drag.kernel = double_hump", "[drag.sweep_dt, ...]"): a key a
# reader passes to --config or writes in a case file, printed as code (the sections of dustysph.schema).
_CASE_SECTIONS = [k for k in case_schema.BASE["properties"] if k != "description"]   # drag, kernel, gas, ...
_CONFIG_KEY = re.compile(r"(?<![\w.`/])(?:" + "|".join(_CASE_SECTIONS) + r")\.\w+(?: = [\w.+-]+)?(?![\w/`])")


def config_code(text: str) -> str:
    """``text`` with each case setting in it (:data:`_CONFIG_KEY`) and the key a claim's evidence changes
    ("[factor_s, the method: evidence, ...]") as `code`, outside its formulas and code."""
    def prose(piece: str) -> str:
        piece = _CONFIG_KEY.sub(lambda m: f"`{m.group(0)}`", piece)
        return re.sub(r"(?<=\[)(\w+)(?=, )", r"`\1`", piece)

    return "".join(p if i % 2 else prose(p) for i, p in enumerate(_FORMULA.split(str(text))))


@dataclass
class Rerun:
    """One rerun of a claim as claims.csv records it: a variation of a choice or a refinement
    (robustness), or one value of a scan; ``outcome`` is its verdict, 'unmeasured' or 'does not enter'."""

    label: str
    outcome: str
    detail: str = ""      # the error, or why it is unmeasured
    own: str = ""         # a scan value's tags: "this claim's", "the paper's"
    flip: bool = False    # a verdict other than the claim's

    @property
    def quiet(self) -> bool:
        return self.outcome in ("does not enter", "unmeasured")

    @property
    def shown_detail(self) -> str:
        """The detail as printed: a reason once, in words (:func:`reason_words`)."""
        return reason_words(self.detail)


def parse_reruns(text: str, verdict: str) -> tuple[list[Rerun], str]:
    """claims.csv's ``robustness``: ("variation: verdict; ..."), read back as reruns, and the text that
    is no rerun ("not applicable: a closed form ...", "robust n/a: no variation enters")."""
    reruns, notes = [], []
    for part in split_outside(text or ""):
        m = _RERUN.fullmatch(part)
        if m is None or m["label"] in ("not applicable", "robust n/a"):
            notes.append(part)
            continue
        outcome = m["outcome"]
        reruns.append(Rerun(m["label"], outcome, m["detail"] or "",
                            flip=outcome not in ("does not enter", "unmeasured") and outcome != verdict))
    return reruns, "; ".join(notes)


def parse_scans(text: str, verdict: str) -> tuple[str, list[Rerun]]:
    """claims.csv's ``scans`` ("h/Δx: 1: not reproduced (error 0.2388); 1.2 (this row's): ..."):
    the quantity scanned and one rerun per value."""
    if not text:
        return "", []
    quantity, _, rest = text.partition(": ")
    out = []
    for part in split_outside(rest):
        m = _RERUN.fullmatch(part)
        value = _SCAN_VALUE.fullmatch(m["label"]) if m else None
        if m is None or value is None:
            raise BuildError(f"scans '{text[:60]}...': cannot read '{part[:60]}'")
        tags = (value["tags"] or "").replace("this row's", "this claim's")
        outcome = m["outcome"]
        out.append(Rerun(value["value"], outcome, m["detail"] or "", tags,
                         flip=outcome not in ("does not enter", "unmeasured") and outcome != verdict))
    return quantity, out


def passing_choices(text: str) -> list[str]:
    """The reruns of a ``counterfactual`` or ``evidence`` column ("label [key, ...]: value (error e,
    within t)") whose value is within the tolerance, by their labels."""
    out = []
    for part in split_outside(text or ""):
        m = _OUTCOME.fullmatch(part)
        if m and m["within"] == "within":
            out.append(re.sub(r"\s*(?:\[[^\]]*\])?: [^:]*$", "", m["value"]))  # the label, less key and value
    return out


_REFERENCE_NAMES = {"paper": "the paper's", "theory": "the theory", "zero": "the reference",
                    "threshold": "the threshold", "run": "the run"}


def numbers_in_words(c) -> str:
    """A claim's numbers as a sentence: 'ours 0.8336, 17 % from the threshold 1, allowed ± 2 %'."""
    if c.ours is None:
        return "ours not measured"
    value = {"paper": c.paper_value, "theory": c.theory}.get(c.reference, c.target)
    reference = _REFERENCE_NAMES.get(c.reference, "the reference")
    if value is not None:
        reference += f" {short_number(value) if c.reference != 'theory' else fmt(value, 4)}"
    allowed = tolerance_words(c.tolerance, c.compare, c.target)
    ours = f"ours {fmt(c.ours, 4)}"
    if c.compare in ("at_least", "at_most"):
        if not c.error:
            return f"{ours}, {allowed} asked: met"
        side = "short of" if c.compare == "at_least" else "over"
        return f"{ours}, {fmt(c.error, 2)} {side} the bar: {allowed} asked"
    if c.error is None:
        return f"{ours}, against {reference}, allowed {allowed}"
    if c.error == 0:
        return f"{ours}, equal to {reference}, allowed {allowed}"
    gap = f"{fmt(c.error * 100, 2)} %" if c.compare == "rel" else fmt(c.error, 2)
    return f"{ours}, {gap} from {reference}, allowed {allowed}"


def would_pass(c) -> str:
    """For a claim not reproduced: the tested choices under which its value is within the tolerance,
    read from claims.csv (robustness reruns, scan values, the counterfactual; the method's evidence
    labelled as such), 'no tested choice passes', or 'nothing is rerun' (a closed form, with its reason)."""
    reruns, note = parse_reruns(c.robustness, c.verdict)
    quantity, scans = parse_scans(c.scans, c.verdict)
    if not (reruns or scans or c.counterfactual or c.evidence):
        reason = re.sub(r"^(?:not applicable|robust n/a): ", "", note)
        return "nothing is rerun" + (f" ({reason})" if reason else "")
    parts = []
    under = [r.label for r in reruns if r.outcome == "reproduced"]
    if under:
        parts.append("reproduced under " + ", ".join(under))
    at = [s.label for s in scans if s.outcome == "reproduced" and not s.own]
    if at:
        parts.append(f"reproduced at {quantity} = " + ", ".join(at))
    own = [s.label for s in scans if s.outcome == "reproduced" and s.own]
    if own:
        parts.append(f"within at its own {quantity} = {own[0]} but not counted ({c.holds_for or 'errors that cancel'})")
    counterfactual = passing_choices(c.counterfactual)
    if counterfactual:
        parts.append("within with " + ", ".join(counterfactual) + " (the counterfactual)")
    method = passing_choices(c.evidence)
    if method:
        parts.append("within with the method changed, " + ", ".join(method) + " (evidence only: explains nothing)")
    return "; ".join(parts) if parts else "no tested choice passes"


# The summary table at a glance: its columns and counts are dustysph.verdicts' (the CLI's too).
GLANCE_COLUMNS = verdicts_mod.COLUMNS
tally = verdicts_mod.tally


@dataclass
class GlanceRow:
    label: str
    section_id: str | None   # None: the total
    counts: dict[str, int]

    @property
    def words(self) -> str:
        """The row in words, as a phone shows it in place of the columns (and the terminal prints it)."""
        return verdicts_mod.in_words(self.counts)


@dataclass
class Glance:
    figure: Figure
    rows: list[GlanceRow]
    source: str               # the verdicts file the counts and the figure come from


@dataclass
class Section:
    number: int
    id: str
    title: str
    paragraphs: list[str]
    figures: list[Figure] = field(default_factory=list)
    tables: list[Table] = field(default_factory=list)
    claims: list[Claim] = field(default_factory=list)

    def count(self, verdict: str) -> int:
        return sum(c.verdict == verdict for c in self.claims)


@dataclass
class Report:
    title: str
    introduction: list[str]
    sections: list[Section]
    provenance: list[tuple[str, str]]
    warnings: list[str]
    facts: list[tuple[str, str]]   # what the results came from, for the line under the title
    glance: Glance | None = None
    citations: Citations = field(default_factory=lambda: Citations({}))
    provenance_source: str = ""   # the provenance file, root-relative (the report links its copy)

    @property
    def data_files(self) -> list[str]:
        """Every file the report links (root-relative): the CSVs behind its figures and tables, the verdicts,
        the provenance. The build copies them into the report's own data folder (:func:`data_name`)."""
        paths = [f.csv for f in self.figures] + [t.csv for s in self.sections for t in s.tables]
        paths += [path for s in self.sections for t in s.tables for _, path in t.also]
        paths += [self.glance.source] if self.glance and self.glance.source else []
        paths += [self.provenance_source] if self.provenance_source else []
        return list(dict.fromkeys(p for p in paths if p))

    @property
    def figures(self) -> list[Figure]:
        """Every figure the PDF embeds: the glance figure first, then the sections' in order."""
        return ([self.glance.figure] if self.glance else []) + [f for s in self.sections for f in s.figures]

    @property
    def claims(self) -> list[Claim]:
        return [c for s in self.sections for c in s.claims]

    @property
    def claims_read_first(self) -> list[Claim]:
        """Every claim, the ones not reproduced and the fragile ones first (stable otherwise)."""
        return sorted(self.claims, key=lambda c: c.rank)

    @property
    def verdicts(self) -> list[str]:
        seen = {c.verdict for c in self.claims}
        return list(VERDICTS) + sorted(seen - set(VERDICTS))

    def count(self, verdict: str) -> int:
        return sum(c.verdict == verdict for c in self.claims)

    @property
    def robustness_known(self) -> bool:
        return any(getattr(c.result, "robust", None) not in (None, "") for c in self.claims)

    @property
    def n_fragile(self) -> int:
        return sum(c.fragile for c in self.claims)

    @property
    def n_not_applicable(self) -> int:
        """Claims no choice or refinement enters (a closed form, an identity of one pair): robust ``n/a``."""
        robust = [getattr(c.result, "robust", "") for c in self.claims]
        return sum(r is None or str(r).strip().lower() == "n/a" for r in robust)

    @property
    def convergence_paragraph(self) -> int:
        """The introduction paragraph that defines convergence (the claim cards link it), or -1."""
        return next((i for i, p in enumerate(self.introduction) if "convergence" in p), -1)

    @property
    def appendix(self) -> list[Table]:
        return [t for s in self.sections for t in s.tables if t.appendix]


# ---------------------------------------------------------------- references

LISTED_AUTHORS = 8  # a reference list prints up to this many authors


@dataclass
class Reference:
    """One entry of report/references.yaml."""

    key: str
    authors: list[str]
    year: int
    title: str
    journal: str
    volume: str
    pages: str
    doi: str | None = None

    @property
    def names(self) -> str:
        """The authors as a citation names them: "Monaghan", "Laibe & Price", "Dehnen et al."."""
        surnames = [a.split(",")[0].strip() for a in self.authors]
        if len(surnames) > 2:
            return f"{surnames[0]} et al."
        return " & ".join(surnames)

    @property
    def author_list(self) -> str:
        """The authors as the reference list prints them: "Laibe G., Price D. J."; beyond LISTED_AUTHORS, the
        first three and "et al." (as MNRAS prints a long list; references.yaml keeps them all)."""
        shown = self.authors if len(self.authors) <= LISTED_AUTHORS else self.authors[:3]
        text = ", ".join(f"{a.split(',')[0].strip()} {a.split(',', 1)[1].strip()}" for a in shown)
        return text if len(shown) == len(self.authors) else text + " et al."

    def text(self, form: str) -> str:
        return {"paren": f"{self.names} {self.year}", "bare": f"{self.names} {self.year}",
                "textual": f"{self.names} ({self.year})"}[form]


def load_references(path: Path | None) -> dict[str, Reference]:
    if path is None:
        return {}
    data = load_yaml(path) or []
    validate(data, REFERENCES_SCHEMA, str(path), "reference")
    keys = [r["key"] for r in data]
    if len(set(keys)) != len(keys):
        raise BuildError(f"{path}: duplicate key {sorted(k for k in keys if keys.count(k) > 1)[0]!r}")
    refs = {r["key"]: Reference(**{**r, "volume": str(r["volume"])}) for r in data}
    seen = {}
    for r in refs.values():  # two entries that would print the same citation cannot be told apart
        if (r.names, r.year) in seen:
            raise BuildError(f"{path}: '{seen[r.names, r.year]}' and '{r.key}' both cite as {r.text('bare')}")
        seen[r.names, r.year] = r.key
    return refs


# [@a] or [@a; @b]: "(A 2011; B 2012)"; @a: "A (2011)"; {@a}: "A 2011" (inside an open parenthesis).
_CITE_KEY = r"[a-z][a-z-]*[0-9]{4}[a-z]?"
_CITE = re.compile(rf"\[(@{_CITE_KEY}(?:\s*;\s*@{_CITE_KEY})*)\]|\{{@({_CITE_KEY})\}}|(?<![\w@.])@({_CITE_KEY})\b")


class Citations:
    """The references a report may cite, and the keys its text has cited so far (``used``)."""

    def __init__(self, refs: dict[str, Reference]):
        self.refs = refs
        self.used: set[str] = set()
        # A plain author-year mention of an entry ("Laibe & Price (2012a)", "Laibe & Price 2012a") in text the
        # report quotes from elsewhere is cited as if marked up; a letter after the year is the source's own.
        self._plain = [(re.compile(rf"(?<!\w){re.escape(r.names)} \({r.year}[a-z]?\)"), f"@{r.key}")
                       for r in refs.values()]
        self._plain += [(re.compile(rf"(?<!\w){re.escape(r.names)},? {r.year}[a-z]?(?!\w)"), f"{{@{r.key}}}")
                        for r in refs.values()]

    def marked(self, text: str) -> str:
        """``text`` with plain mentions of an entry turned into citation markup."""
        for pattern, markup in self._plain:
            text = pattern.sub(markup, text)
        return text

    def split(self, text: str) -> list[tuple[str, list[str] | None, str | None]]:
        """``text`` as pieces (plain text, None, None) and citations ("", keys, form)."""
        source = self.marked(text) if self.refs else text
        out, pos = [], 0
        for m in _CITE.finditer(source):
            out.append((source[pos:m.start()], None, None))
            if m.group(1):
                keys, form = [k.strip().lstrip("@") for k in m.group(1).split(";")], "paren"
            else:
                keys, form = [m.group(2) or m.group(3)], "bare" if m.group(2) else "textual"
            unknown = [k for k in keys if k not in self.refs]
            if unknown:
                raise BuildError(f"citation '@{unknown[0]}' is not in the references"
                                 + ("" if self.refs else " (the manifest names no references file)"))
            self.used.update(keys)
            out.append(("", keys, form))
            pos = m.end()
        out.append((source[pos:], None, None))
        return out

    def cited(self) -> list[Reference]:
        """The entries cited, as the reference list prints them: by first author, then year."""
        return sorted((self.refs[k] for k in self.used), key=lambda r: (r.author_list.lower(), r.year))


# ---------------------------------------------------------------- reading inputs

def _read(path: Path, what: str) -> bytes:
    try:
        return path.read_bytes()
    except OSError as e:
        raise BuildError(f"{what} {path}: {e.strerror or e}") from None


def read_csv_table(path: Path) -> tuple[list[str], list[list[str]]]:
    """Header and rows of a CSV file, cells as written."""
    try:
        rows = list(csv.reader(io.StringIO(_read(path, "table").decode("utf-8"))))
    except (UnicodeDecodeError, csv.Error) as e:
        raise BuildError(f"table {path}: {e}") from None
    if not rows:
        raise BuildError(f"table {path}: empty file")
    return rows[0], rows[1:]


def flatten(obj, prefix: str = "") -> list[tuple[str, str]]:
    """Nested JSON as (dotted key, value) rows, in file order."""
    if isinstance(obj, dict) and obj:
        return [row for k, v in obj.items() for row in flatten(v, f"{prefix}.{k}" if prefix else str(k))]
    if isinstance(obj, list) and obj:
        return [row for i, v in enumerate(obj) for row in flatten(v, f"{prefix}[{i}]")]
    return [(prefix, obj if isinstance(obj, str) else json.dumps(obj))]


_PROVENANCE_LABELS = {"git_commit": "commit", "source_sha256": "solver source", "case_files": "case files",
                      "cpu": "CPU", "blas": "BLAS", "numpy_dispatch": "numpy's CPU-dispatched loops",
                      "compiled_ahead": "loops compiled ahead of time",
                      "date": "results date", "config_overrides": "config overrides"}


def compact_provenance(data: dict) -> list[tuple[str, str]]:
    """The provenance as one short table: versions and machine one row each, the commit and solver source once;
    the studies and runs each study and run was made from grouped by commit (their code digests stay in the
    JSON file, which the report links), a short list of files with their digests on one row."""
    rows = []
    for key, value in data.items():
        label = _PROVENANCE_LABELS.get(key, key.replace("_", " "))
        if isinstance(value, dict) and value and all(isinstance(v, dict) for v in value.values()):
            commits = {}
            for item in value.values():
                commit = str(item.get("git_commit", "unknown commit"))
                commits[commit] = commits.get(commit, 0) + 1
            rows.append((label, "; ".join(f"{n} made at commit {c}" for c, n in
                                          sorted(commits.items(), key=lambda kv: (-kv[1], kv[0])))))
        elif isinstance(value, dict) and len(value) > 8:
            rows.append((label, f"{len(value)} (each with its digest in the provenance file)"))
        elif isinstance(value, dict):
            rows.append((label, "; ".join(f"{k} {v}" for k, v in value.items()) or "none"))
        elif isinstance(value, list):
            rows.append((label, "; ".join(map(str, value)) or "none"))
        else:
            rows.append((label, value if isinstance(value, str) else json.dumps(value)))
    return rows


def figure_fonts():
    """The fonts the figures' SVG text is laid out in (DejaVu Sans, which matplotlib ships: the figures keep
    their text as text), so that typst prints it in that family; the machine's own fonts stay ignored."""
    from dustysph.plots.style import font_dir

    return font_dir()


def build_date() -> str:
    """The day of the build (UTC), or of SOURCE_DATE_EPOCH when it is set (a reproducible rebuild)."""
    import datetime

    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    try:
        when = datetime.datetime.fromtimestamp(int(epoch), datetime.timezone.utc) if epoch else \
            datetime.datetime.now(datetime.timezone.utc)
    except ValueError:
        raise BuildError(f"SOURCE_DATE_EPOCH '{epoch}' is not a whole number of seconds") from None
    return when.strftime("%Y-%m-%d")


def load_provenance(path: Path) -> tuple[list[tuple[str, str]], list[str], list[tuple[str, str]]]:
    """(rows of the provenance table, its warnings, the facts for the line under the title: what the results
    came from, the config overrides the workflow ran with, the day the report was built)."""
    try:
        data = json.loads(_read(path, "provenance").decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise BuildError(f"provenance {path}: invalid JSON: {e}") from None
    if not isinstance(data, dict):
        raise BuildError(f"provenance {path}: must be a JSON object")
    warnings = data.pop("warnings", [])
    if not isinstance(warnings, list) or not all(isinstance(w, str) for w in warnings):
        raise BuildError(f"provenance {path}: 'warnings' must be a list of strings")
    facts = [(label, str(data[key])) for key, label in
             (("dustysph", "dustysph"), ("git_commit", "commit"), ("date", "date"), ("cpu", "CPU"))
             if data.get(key) not in (None, "")]
    overrides = data.get("config_overrides")
    facts.append(("config overrides", "none recorded" if overrides is None else
                  (", ".join(f"{k}={v}" for k, v in overrides.items()) if isinstance(overrides, dict)
                   else str(overrides)) or "none"))
    facts.append(("report built", build_date()))
    return compact_provenance(data), warnings, facts


def expand_includes(manifest, manifest_path: Path):
    """Replace each ``{include: FILE}`` entry of ``sections`` by the list of sections in FILE.

    Each topic keeps its sections in report/sections/<topic>.yaml; the
    manifest only orders them.  A ``{declared: FOLDER}`` entry is replaced by
    the ``report`` sections of every study declaration in FOLDER
    (``workflow/studies/*.yaml``), in name order, so a declared study brings
    its own section.
    """
    if not isinstance(manifest, dict) or not isinstance(manifest.get("sections"), list):
        return manifest
    out = []
    for entry in manifest["sections"]:
        if isinstance(entry, dict) and set(entry) == {"include"}:
            path = manifest_path.parent / str(entry["include"])
            included = load_yaml(path)
            if not isinstance(included, list):
                raise BuildError(f"{path}: must hold a list of sections")
            out.extend(included)
        elif isinstance(entry, dict) and set(entry) == {"declared"}:
            found = []
            for path in sorted((manifest_path.parent / str(entry["declared"])).glob("*.yaml")):
                declaration = load_yaml(path)
                if not isinstance(declaration, dict) or not isinstance(declaration.get("report", []), list):
                    raise BuildError(f"{path}: a study declaration's 'report' is a list of sections")
                found.append((declaration.get("order", 0), path.stem, declaration.get("report", [])))
            for _, _, sections in sorted(found, key=lambda f: (f[0], f[1])):  # by 'order', then name
                out.extend(sections)
        else:
            out.append(entry)
    return {**manifest, "sections": out}


_SVG_ROOT = re.compile(rb"<svg\b[^>]*>", re.S)
_LENGTH = re.compile(r"^\s*([0-9.]+)\s*(pt|in|px|mm|cm)?\s*$")
_PT_PER = {"pt": 1.0, "in": 72.0, "px": 0.75, "mm": PT_PER_MM, "cm": 10 * PT_PER_MM, None: 0.75}


def figure_size(data: bytes, where: str) -> tuple[str, float, float]:
    """(MIME type, width pt, height pt): the size a figure was drawn at, from its file (a whole one:
    a truncated or ill-formed figure is refused, ``dustysph.chain.figure_problem``)."""
    from dustysph.chain import figure_problem

    if data.startswith(PNG_SIGNATURE):
        if figure_problem(data, ".png"):
            raise BuildError(f"figure {where}: {figure_problem(data, '.png')}")
        pos = len(PNG_SIGNATURE)
        width = height = None
        while pos + 8 <= len(data):
            length, kind = int.from_bytes(data[pos:pos + 4], "big"), data[pos + 4:pos + 8]
            body = data[pos + 8:pos + 8 + length]
            if kind == b"IHDR":
                width, height = int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big")
            elif kind == b"pHYs" and body[8] == 1 and width:  # pixels per metre
                ppm_x, ppm_y = int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big")
                return "image/png", width / ppm_x / 0.0254 * 72, height / ppm_y / 0.0254 * 72
            pos += 12 + length
        raise BuildError(f"figure {where}: a PNG without its print size (pHYs); save it with a dpi")
    root = _SVG_ROOT.search(data[:4096])
    if root is None:
        raise BuildError(f"figure {where}: neither an SVG nor a PNG file")
    problem = figure_problem(data, ".svg")  # a truncated SVG is not embedded
    if problem:
        raise BuildError(f"figure {where}: {problem}")
    size = []
    for attr in ("width", "height"):
        m = re.search(rb'\s' + attr.encode() + rb'="([^"]*)"', root.group(0))
        length = _LENGTH.match(m.group(1).decode("ascii", "replace")) if m else None
        if length is None:
            raise BuildError(f"figure {where}: the SVG states no {attr} in pt, in, px, mm or cm")
        size.append(float(length.group(1)) * _PT_PER[length.group(2)])
    return "image/svg+xml", size[0], size[1]


def load_layout(path: Path | None) -> dict:
    if path is None:
        return {"headers": {}, "tables": {}}
    layout = load_yaml(path) or {}
    validate(layout, LAYOUT_SCHEMA, str(path), "table")
    return {"headers": layout.get("headers", {}), "tables": layout.get("tables", {})}


# ---------------------------------------------------------------- tables that fit

def _is_number(cell: str) -> bool:
    try:
        float(cell)
    except ValueError:
        return False
    return True


def display_cell(cell: str) -> str:
    """A CSV cell as shown: numbers to 4 significant figures (×10ⁿ for small and large ones),
    true/false as yes/no, an empty cell as a dash."""
    if cell == "":
        return "—"
    if cell.strip().lower() in ("true", "false"):
        return "yes" if cell.strip().lower() == "true" else "no"
    if not _is_number(cell):
        return cell
    x = float(cell)
    if math.isnan(x):
        return "NaN"
    if math.isinf(x):
        return "∞" if x > 0 else "−∞"
    if re.fullmatch(r"-?\d+", cell.strip()) and abs(x) < 1e7:
        return cell.strip()          # counts stay whole
    text = f"{x:.4g}"
    mantissa, _, exponent = text.partition("e")
    text = f"{mantissa}×10{str(int(exponent)).translate(_SUPERSCRIPT)}" if exponent else mantissa
    return minus_signs(text)


def _measured(text: str) -> str:
    """``text`` as the table measures it: each formula as its Unicode form, every character MATHS_EM wide
    (``$h/\\Delta x + 0.1$``: the 10 characters of "h/Δx + 0.1", not its 18 of markup), and wrapping
    where Typst may break it, at the spaces about its relations and operators (not at a thin space)."""
    pieces = mathtext.split_maths(text)
    return "".join(" ".join("M" * math.ceil(MATHS_EM * len(w)) for w in mathtext.formula_plain(p).split(" "))
                   if i % 2 else p for i, p in enumerate(pieces))


def _width(text: str, bold: bool = False) -> float:
    return len(_measured(text)) * CHAR_EM * TABLE_FONT_PT * (BOLD if bold else 1.0)


# An en dash between words ("predictor–corrector"), after which a line breaks in print and on screen
# (Unicode's line breaking). A hyphen is kept whole: a table laid out to keep "double-hump" on one line keeps it.
_DASH_BREAK = re.compile(r"(?<=[A-Za-z])(–)(?=[A-Za-z])")


def _words(text: str) -> list[str]:
    """The pieces a cell can wrap into: words, and long words after _ + / , ; = & and after an en dash
    between words (outside its formulas, which print whole)."""
    return [w for w in _DASH_BREAK.sub(r"\1 ", WRAP_AFTER.sub(r"\1 ", _measured(text))).split() if w] or [""]


def _fit_widths(header: list[str], rows: list[list[str]], numeric: list[bool],
                wrap_headers: bool = False) -> list[tuple[float, float, float]]:
    """Per column, in pt: (smallest, unwrapped data, unwrapped data and header) width.
    Numbers never wrap; text may, at spaces and after _ + / , ; = &; headers at spaces
    (or as text, ``wrap_headers``: the headers of a transposed table are its first column)."""
    out = []
    for j, head in enumerate(header):
        cells = [r[j] for r in rows]
        head_words = [_width(w, True) for w in (_words(head) if wrap_headers else _measured(head).split() or [""])]
        if numeric[j]:
            narrow = max([_width(c) for c in cells] + head_words)
        else:
            narrow = max([_width(w) for c in cells for w in _words(c)] + head_words)
        data = max([narrow] + [_width(c) for c in cells])
        whole = max(data, _width(head, True))
        out.append(tuple(w + 2 * CELL_INSET_PT for w in (narrow, data, whole)))
    return out


def _part(header, rows, numeric, cols, fits, wrap_headers=False) -> TablePart:
    """The columns ``cols`` as one table: each at its smallest width, then widened with the
    space left, first so that no cell wraps, then so that no header does."""
    widths = [fits[j][0] for j in cols]
    for level in (1, 2):
        spare = TEXT_WIDTH_PT - sum(widths)
        want = [max(0.0, fits[j][level] - w) for j, w in zip(cols, widths)]
        if spare <= 0 or sum(want) <= 0:
            continue
        share = min(1.0, spare / sum(want))
        widths = [w + share * d for w, d in zip(widths, want)]
    return TablePart([header[j] for j in cols], [[r[j] for j in cols] for r in rows],
                     ["right" if numeric[j] else "left" for j in cols], [round(w, 2) for w in widths],
                     wrap_headers)


def split_columns(low: list[float], keys: int = 1) -> list[list[int]]:
    """Column groups that each fit the text width, every group led by the first ``keys`` columns."""
    lead = list(range(min(keys, len(low))))
    groups, current = [], list(lead)
    for j in range(len(lead), len(low)):
        if len(current) > len(lead) and sum(low[k] for k in current + [j]) > TEXT_WIDTH_PT:
            groups.append(current)
            current = list(lead)
        current.append(j)
    groups.append(current)
    return groups


# A run's id (``rest_eta_small``) as a header or a cell reads it: dustysph.wording, which the figures'
# legends use too. The data files keep the id.
label_words = wording.label_words
id_words = wording.id_words


def build_table(number: int, caption: str, path: str, header: list[str], rows: list[list[str]],
                spec: dict, headers: dict) -> Table:
    """A CSV as the report shows it: the chosen columns with their headers (units), numbers to
    4 figures, long text as footnotes, transposed or split so that every part fits the text width."""
    named = spec.get("show", []) + spec.get("footnotes", []) + list(spec.get("headers", {}))
    unknown = sorted({c for c in named if c not in header})
    if unknown:
        raise BuildError(f"table {path}: the layout names columns not in the CSV: {', '.join(unknown)}")
    shown = spec.get("show") or header
    idx = [header.index(c) for c in shown]
    footnote_cols, footnotes = set(spec.get("footnotes", [])), []
    body = []
    for r, row in enumerate(rows):
        if len(row) != len(header):
            raise BuildError(f"table {path}: row {r + 2} has {len(row)} cells, the header {len(header)}")
        cells = []
        for i in idx:
            if header[i] in footnote_cols and row[i]:
                if row[i] not in footnotes:
                    footnotes.append(row[i])
                cells.append(f"({footnotes.index(row[i]) + 1})")
            else:
                cells.append(row[i])
        body.append(cells)
    labels = [spec.get("headers", {}).get(c) or headers.get(c) or c for c in shown]
    if spec.get("transpose"):  # the runs' labels become the headers, in words
        labels, body = [labels[0]] + [label_words(r[0]) for r in body], [[labels[j]] + [r[j] for r in body]
                                                                          for j in range(1, len(labels))]
    numeric = []
    for j in range(len(labels)):
        cells = [r[j] for r in body if r[j] != ""]
        numeric.append(bool(cells) and sum(_is_number(c) for c in cells) * 2 > len(cells)
                       and not (spec.get("transpose") and j == 0))
    body = [[id_words(display_cell(c)) for c in r] for r in body]  # a run's or a choice's id in words
    for text in [*labels, *(c for r in body for c in r), *footnotes]:
        try:
            mathtext.plain(text)
        except mathtext.MathError as e:
            raise BuildError(f"table {path}: {e}") from None
    fits = _fit_widths(labels, body, numeric, wrap_headers=bool(spec.get("transpose")))
    parts = [_part(labels, body, numeric, cols, fits, bool(spec.get("transpose")))
             for cols in split_columns([f[0] for f in fits])]
    appendix = spec.get("appendix", len(rows) > LONG_TABLE_ROWS)
    return Table(number, caption, path, parts, len(rows), len(header),
                 [spec.get("headers", {}).get(c) or headers.get(c) or c
                  for c in header if c not in shown and c not in footnote_cols], footnotes,
                 spec.get("note"), appendix, bool(spec.get("transpose")),
                 [(what, other) for other, what in spec.get("also", {}).items()])


# ---------------------------------------------------------------- assembling

def read_verdicts(path: Path, results: list[ClaimResult]) -> list[dict]:
    """The rows of the claims step's verdicts file (results/claims.csv), checked against the claims
    judged here from the same metrics: the counts and the glance figure come from the file, the
    text from the judgement, and a file that disagrees (stale, or edited) is refused."""
    try:
        rows = list(csv.DictReader(io.StringIO(_read(path, "verdicts").decode("utf-8"))))
    except (UnicodeDecodeError, csv.Error) as e:
        raise BuildError(f"verdicts {path}: {e}") from None
    need = {"id", "section", "verdict", "robust", "holds_for", "error", "tolerance", "compare"}
    if rows and not need <= set(rows[0]):
        raise BuildError(f"verdicts {path}: no column {', '.join(sorted(need - set(rows[0])))}")
    judged = {r.id: r for r in results}
    ids = [r["id"] for r in rows]
    if sorted(ids) != sorted(judged):
        extra, missing = sorted(set(ids) - set(judged)), sorted(set(judged) - set(ids))
        raise BuildError(f"verdicts {path}: stale: " + "; ".join(
            part for part in (f"claims not in the claims files: {', '.join(extra)}" if extra else "",
                              f"claims missing: {', '.join(missing)}" if missing else "") if part))
    for row in rows:
        r = judged[row["id"]]
        robust = "n/a" if r.robust is None else str(r.robust).lower()
        for key, now in (("verdict", r.verdict), ("robust", robust), ("holds_for", r.holds_for),
                         ("section", r.section)):
            if row[key] != now:
                raise BuildError(f"verdicts {path}: stale: claim '{row['id']}' has {key} '{row[key]}' there, "
                                 f"'{now}' judged from the metrics now (rerun the claims step)")
    order = {cid: i for i, cid in enumerate(judged)}
    return sorted(rows, key=lambda row: order[row["id"]])


_WORD = re.compile(r"(?:(?<!\\)\$(?:[^$\\]|\\.)+?\$|\S)+")  # a word: non-space characters and whole formulas


def _printed_length(text: str) -> float:
    """About how many characters of prose ``text`` takes in print: a formula's characters (its Unicode
    form) each MATHS_EM."""
    pieces = mathtext.split_maths(text)
    return sum(MATHS_EM * mathtext.shown_length(f"${p}$") if i % 2 else len(p) for i, p in enumerate(pieces))


def _short(title: str, limit: int = 36) -> str:
    """A section title cut at a word to fit the glance figure's row labels: about ``limit`` characters as
    printed, the " …" that ends a cut title among them (:func:`_printed_length`; a formula is never cut)."""
    if _printed_length(title) <= limit:
        return title
    kept = ""
    for word in _WORD.findall(title):
        if _printed_length((f"{kept} {word}" if kept else word) + " …") > limit:
            break
        kept = f"{kept} {word}" if kept else word
    return kept.rstrip(",:;") + " …"


def make_glance(rows: list[dict], sections: list[Section], source: str) -> Glance:
    """The summary on the first page: the figure of every claim's error over its tolerance
    (``dustysph.plots.glance``) and the counts per section, both from the verdicts ``rows``."""
    from dustysph.plots import glance

    shown = [s for s in sections if any(r["section"] == s.id for r in rows)]
    try:
        # the figure's labels are plain text (dustysph.plots.glance), measured so
        data = glance.svg(glance.figure(rows, [(s.id, f"{s.number}. {_short(mathtext.plain(s.title))}")
                                               for s in shown]))
    except ValueError as e:  # the print-size checks of dustysph.plots.style
        raise BuildError(f"glance figure: {e}") from None
    mime, width, height = figure_size(data, "glance figure")
    caption = ("Every claim's error |ours − reference| over its tolerance (the error of the claims tables), "
               "by section. Colour: verdict; black ring: fragile; triangle: conditional. Right: claims "
               "the ratio does not describe (an error of exactly 0, a tolerance of 0 missed, a one-sided bar "
               "whose error is the shortfall, a value not measured).")
    figure = Figure(0, "glance figure", "glance.svg", caption, data, mime, width, height, source)
    table = [GlanceRow(f"{s.number}. {_short(s.title, 46)}", s.id, tally(r for r in rows if r["section"] == s.id))
             for s in shown]
    table.append(GlanceRow("all", None, tally(rows)))
    return Glance(figure, table, source)


def assemble(manifest_path, claims_path, metrics_dir, provenance_path, root=".", verdicts=None) -> Report:
    """Read every input and render the manifest's texts: the format-free report. ``verdicts``: the
    claims step's CSV, which the summary at a glance counts (default: the claims as judged here)."""
    root = Path(root)
    manifest = expand_includes(load_yaml(manifest_path), Path(manifest_path))
    validate(manifest, MANIFEST_SCHEMA, str(manifest_path), "section")
    layout = load_layout(Path(manifest_path).parent / manifest["layout"] if "layout" in manifest else None)
    refs = load_references(Path(manifest_path).parent / manifest["references"] if "references" in manifest else None)
    raw = load_metrics(metrics_dir)
    results = evaluate(load_claims(claims_path), raw)
    metrics = Metrics({name: Study(name, values) for name, values in raw.items()})
    context = {"m": metrics, "claims": {r.id: r for r in results}}

    ids = [s["id"] for s in manifest["sections"]]
    if len(set(ids)) != len(ids):
        raise BuildError(f"{manifest_path}: duplicate section id")
    for r in results:
        if r.section not in ids:
            raise BuildError(f"claim '{r.id}': section '{r.section}' is not in {manifest_path}")
    paths = [t["path"] for s in manifest["sections"] for t in s.get("tables", [])]
    stale = sorted(set(layout["tables"]) - set(paths))
    if stale:
        raise BuildError(f"table layout names tables the report does not show: {', '.join(stale)}")

    intro = [render_text(t, context, f"introduction paragraph {i + 1}")
             for i, t in enumerate(manifest["introduction"])]
    sections, n_fig, n_tab = [], 0, 0
    for number, spec in enumerate(manifest["sections"], start=1):
        sid = spec["id"]
        section = Section(number, sid, spec["title"],
                          [render_text(t, context, f"section '{sid}' paragraph {i + 1}")
                           for i, t in enumerate(spec.get("paragraphs", []))])
        for fig in spec.get("figures", []):
            n_fig += 1
            data = _read(root / fig["path"], "figure")
            mime, width, height = figure_size(data, str(root / fig["path"]))
            if width > TEXT_WIDTH_PT + 0.5:
                raise BuildError(f"figure {root / fig['path']}: drawn {width / 72:.2f} in wide, wider than the "
                                 f"text ({TEXT_WIDTH_PT / 72:.2f} in); draw it at the size it is printed")
            data_csv = str(Path(fig["path"]).with_suffix(".csv"))
            if not (root / data_csv).is_file():
                raise BuildError(f"figure {root / fig['path']}: no {root / data_csv} (the CSV of what it draws)")
            ext = "svg" if mime == "image/svg+xml" else "png"
            section.figures.append(Figure(n_fig, fig["path"], f"figure-{n_fig:02d}.{ext}",
                                          render_text(fig["caption"], context, f"section '{sid}' figure {n_fig}"),
                                          data, mime, width, height, data_csv))
        for tab in spec.get("tables", []):
            n_tab += 1
            header, rows = read_csv_table(root / tab["path"])
            for other in layout["tables"].get(tab["path"], {}).get("also", {}):
                if not (root / other).is_file():
                    raise BuildError(f"table {tab['path']}: the layout links {other}, which does not exist")
            section.tables.append(build_table(
                n_tab, render_text(tab["caption"], context, f"section '{sid}' table {n_tab}"), tab["path"],
                header, rows, layout["tables"].get(tab["path"], {}), layout["headers"]))
        section.claims = [Claim(r, number, sid, spec["title"], [f.number for f in section.figures])
                          for r in results if r.section == sid]
        sections.append(section)
    provenance, warnings, facts = load_provenance(Path(provenance_path))
    if verdicts is not None:
        rows = read_verdicts(Path(verdicts), results)
        source = os.path.relpath(Path(verdicts).resolve(), root.resolve()).replace(os.sep, "/")
    else:
        rows, source = [{**vars(r), "robust": "n/a" if r.robust is None else str(r.robust).lower()}
                        for r in results], ""
    glance = make_glance(rows, sections, source) if rows else None
    prov_source = os.path.relpath(Path(provenance_path).resolve(), root.resolve()).replace(os.sep, "/")
    return Report(manifest["title"], intro, sections, provenance, warnings, facts, glance, Citations(refs),
                  prov_source if not prov_source.startswith("..") else "")


# ---------------------------------------------------------------- HTML

_EMPHASIS = re.compile(r"\*([^*\n]+?)\*")
_CODE = re.compile(r"`([^`\n]+)`")


def _inline(text: str, escape, emph, code=None, cite=None, maths=None) -> str:
    """Escape plain text for a target, turning *word* into emphasis, `key: value` into code, $x_a$ into
    maths (``maths``, a formula's converter: dustysph.mathtext) and a citation ([@key], @key, {@key}) into
    a link to its reference: ``cite`` is (Citations, link), link(ref, text) the target's link to the entry
    (the text escaped inside it)."""
    if code is not None:
        pieces = _CODE.split(text)  # even indices text, odd code (emphasis is not looked for inside code)
        return "".join(code(p) if i % 2 else _inline(p, escape, emph, cite=cite, maths=maths)
                       for i, p in enumerate(pieces))
    if maths is not None:
        try:
            pieces = mathtext.split_maths(text)  # even indices text, odd formulas
            return "".join(maths(p) if i % 2 else _inline(p, escape, emph, cite=cite) for i, p in enumerate(pieces))
        except mathtext.MathError as e:
            short = " ".join(text.split())
            raise BuildError(f"the text '{short[:70]}{'...' if len(short) > 70 else ''}': {e}") from None
    if cite is not None:
        citations, link = cite
        out = []
        for plain, keys, form in citations.split(text):
            if keys is None:
                out.append(_inline(plain, escape, emph))
            elif form == "paren":
                out.append(escape("(") + escape("; ").join(link(citations.refs[k], citations.refs[k].text(form))
                                                           for k in keys) + escape(")"))
            else:
                out.append(link(citations.refs[keys[0]], citations.refs[keys[0]].text(form)))
        return "".join(out)
    parts = _EMPHASIS.split(text)  # even indices plain, odd emphasised
    return "".join(emph(escape(p)) if i % 2 else escape(p) for i, p in enumerate(parts))


def with_maths(text, prose, formula) -> str:
    """A generated text (a table's cell or header, a rerun's label, where a verdict holds, a title) for a
    target: its prose through ``prose``, its ``$...$`` formulas through ``formula`` (the path the human
    texts' maths takes, :func:`_inline`); a formula outside the subset stops the build naming the text."""
    text = str(text)
    try:
        pieces = mathtext.split_maths(text)
        return "".join(formula(p) if i % 2 else prose(p) for i, p in enumerate(pieces) if p)
    except mathtext.MathError as e:
        short = " ".join(text.split())
        raise BuildError(f"the text '{short[:70]}{'...' if len(short) > 70 else ''}': {e}") from None


def _common_filters(env) -> None:
    env.filters.update(num=num, given=given, meaning=lambda v: VERDICT_MEANING.get(v, ""), datafile=data_name,
                       reasons=note_words, detail=reason_words, keys=config_code,
                       refwords=reference_words, tolwords=lambda c: tolerance_words(c.tolerance, c.compare, c.target),
                       slug=lambda v: re.sub(r"[^a-z0-9]+", "-", str(v).lower()).strip("-"))


def html_literal(text) -> Markup:
    """Escaped text that may wrap after _ + / , ; = & (a <wbr> there; split before escaping, so that
    no <wbr> lands inside an entity such as &#39;), with no maths: a path, an id, a digest."""
    return Markup("".join(str(escape(p)) + ("<wbr>" if WRAP_AFTER.fullmatch(p) else "")
                          for p in WRAP_AFTER.split(str(text)) if p))


def html_breakable(text) -> Markup:
    """:func:`html_literal` for a generated text (its signs as minus signs), its ``$...$`` formulas as
    MathML (each whole)."""
    return Markup(with_maths(text, lambda p: html_literal(minus_signs(p)), mathtext.to_mathml))


def html_maths(text) -> Markup:
    """Escaped text (its signs as minus signs), its ``$...$`` formulas as MathML."""
    return Markup(with_maths(text, lambda p: str(escape(minus_signs(p))), mathtext.to_mathml))


def html_header_breaks(text) -> Markup:
    """A header escaped, breakable at spaces and after '/' and '_' only (a <wbr> there): never inside
    a word (the CSS sets overflow-wrap: normal and hyphens: manual on headers); its formulas as MathML."""
    def prose(text):
        return "".join(str(escape(p)) + ("<wbr>" if p in ("/", "_") else "")
                       for p in re.split(r"([/_])", minus_signs(text)) if p)

    return Markup(with_maths(text, prose, mathtext.to_mathml))


def column_name(header: str) -> bool:
    """Whether a table's header is a CSV column's own name, no header in words given (``pair_updates_per_s``):
    the legend that lists the columns a table leaves out prints it as code, a name to look for in the CSV."""
    return "$" not in header and "_" in header and re.fullmatch(r"[\w.]+", header) is not None


def html_column(header: str) -> Markup:
    return Markup(f"<code>{html_literal(header)}</code>") if column_name(header) else html_maths(header)


def _html_cite(ref: Reference, text: str) -> str:
    return f'<a class="cite" href="#ref-{ref.key}">{escape(text)}</a>'


def render_html(report: Report, link_prefix: str = "") -> str:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), autoescape=True,
                             undefined=jinja2.StrictUndefined, trim_blocks=True, lstrip_blocks=True)
    _common_filters(env)
    env.filters.update(
        inline=lambda t: Markup(_inline(t, lambda s: str(escape(minus_signs(s))), lambda s: f"<em>{s}</em>",
                                        lambda s: f"<code>{escape(s)}</code>", (report.citations, _html_cite),
                                        mathtext.to_mathml)),
        b64=lambda b: base64.b64encode(b).decode("ascii"),
        breakable=html_breakable, header_breaks=html_header_breaks, literal=html_literal, maths=html_maths,
        column=html_column,
        plain=lambda t: mathtext.plain(str(t)), tex=lambda f: Markup(mathtext.to_mathml(f)),
    )
    return env.get_template("report.html.j2").render(report=report, link=link_prefix,
                                                     glance_columns=GLANCE_COLUMNS)


# ---------------------------------------------------------------- Typst / PDF

_TYPST_SPECIAL = re.compile(r"([\\#*_`$<>@\[\]~=\-+/\"'])")


class TypstMarkup(str):
    """Text already in Typst markup; the template leaves it as it is."""


def typst_escape(text: str) -> str:
    """Plain text as Typst markup: every markup character backslash-escaped."""
    return _TYPST_SPECIAL.sub(r"\\\1", text)


def typst_string(text: str) -> TypstMarkup:
    """A Typst string literal (for code arguments such as file names)."""
    return TypstMarkup(json.dumps(text, ensure_ascii=False))


def typst_formula(tex: str) -> str:
    """One formula as inline Typst maths."""
    return f"${mathtext.to_typst(tex)}$"


def typst_maths(text) -> TypstMarkup:
    """Escaped text (its signs as minus signs), its ``$...$`` formulas as Typst maths."""
    return TypstMarkup(with_maths(text, lambda p: typst_escape(minus_signs(p)), typst_formula))


def typst_header(text: str) -> TypstMarkup:
    """Escaped header text that wraps at spaces only: a word with a / in it is kept whole in a box
    (no character is added to the text layer); its formulas as Typst maths (each whole)."""
    def prose(text):
        return " ".join(f"#box[{typst_escape(w)}];" if "/" in w else typst_escape(w)
                        for w in minus_signs(text).split(" "))

    return TypstMarkup(with_maths(text, prose, typst_formula))


LONG_RUN, LONG_RUN_PIECE = 24, 8  # (a 40-digit commit is five boxes; a 12-digit digest stays whole)


def typst_literal(text: str) -> TypstMarkup:
    """Escaped text that may wrap at its spaces and after _ + / , ; = &: in a word with one of them each
    piece up to it is a box, and a line may break between boxes (no zero-width space enters the text
    layer); the spaces stay outside the boxes (a box neither breaks at nor keeps a space at its edge).
    A run of more than LONG_RUN characters with none of them (a commit, a digest) is boxes of
    LONG_RUN_PIECE characters, so that it wraps inside a table's column rather than run over the next.
    No maths (a path, an id)."""
    out = []
    for word in re.split(r"( +)", str(text)):
        pieces, current = [], ""
        for p in WRAP_AFTER.split(word):
            current += p
            if WRAP_AFTER.fullmatch(p):
                pieces.append(current)
                current = ""
        if len(current) > LONG_RUN:
            cut = (len(current) - 1) // LONG_RUN_PIECE * LONG_RUN_PIECE
            pieces += [current[i:i + LONG_RUN_PIECE] for i in range(0, cut, LONG_RUN_PIECE)]
            current = current[cut:]
        out.append("".join(f"#box[{typst_escape(p)}];" for p in pieces) + typst_escape(current))
    return TypstMarkup("".join(out))


def typst_id(text: str) -> TypstMarkup:
    """A claim id that may wrap after each hyphen, a digit after it too (Unicode's line breaking keeps
    "2d-3d" whole, which overran a narrow column of the claims index): each piece up to a hyphen a box."""
    pieces = re.findall(r"[^-]*-|[^-]+$", str(text))
    return TypstMarkup("".join(f"#box[{typst_escape(p)}];" for p in pieces))


def typst_breakable(text: str) -> TypstMarkup:
    """:func:`typst_literal` for a generated text (its signs as minus signs), its ``$...$`` formulas as
    Typst maths (each whole)."""
    return TypstMarkup(with_maths(text, lambda p: typst_literal(minus_signs(p)), typst_formula))


def typst_column(header: str) -> TypstMarkup:
    """A left-out column in a table's legend: a CSV column's own name as code (:func:`column_name`)."""
    return TypstMarkup(f"#mono[{typst_literal(header)}]") if column_name(header) else typst_breakable(header)


def typst_label(name) -> TypstMarkup:
    """The name inside a Typst label <...>: ids are slugs, numbers are numbers."""
    text = str(name)
    if not re.fullmatch(r"[A-Za-z0-9_-]+", text):
        raise BuildError(f"'{text}' cannot be a Typst label")
    return TypstMarkup(text)


def _typst_cite(ref: Reference, text: str) -> str:
    return f"#link(<ref-{typst_label(ref.key)}>)[{typst_escape(text)}];"


def render_typst(report: Report, link_prefix: str = "", in_text: frozenset[int] = frozenset()) -> str:
    """The report as Typst; ``in_text``: the figures printed in the text where their section's first
    paragraph ends, the others floated (see :func:`compile_pdf`)."""
    # Every {{ }} output is escaped unless a filter has already made it markup.
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES), autoescape=False, undefined=jinja2.StrictUndefined,
        trim_blocks=True, lstrip_blocks=True,
        finalize=lambda v: v if isinstance(v, TypstMarkup) else typst_escape(str(v)))
    _common_filters(env)
    env.filters.update(
        num=lambda x, sig=4: TypstMarkup(typst_escape(num(x, sig))),
        given=lambda x: TypstMarkup(typst_escape(given(x))),
        inline=lambda t: TypstMarkup(_inline(t, lambda s: typst_escape(minus_signs(s)), lambda s: f"#emph[{s}];",
                                             lambda s: f"#raw({json.dumps(s, ensure_ascii=False)});",
                                             (report.citations, _typst_cite), typst_formula)),
        tstr=typst_string, breakable=typst_breakable, claim_id=typst_id, header=typst_header, literal=typst_literal,
        maths=typst_maths, column=typst_column,
        plain=lambda t: mathtext.plain(str(t)), tex=lambda f: TypstMarkup(typst_formula(f)),
        pt=lambda x: TypstMarkup(f"{float(x):.2f}pt"), lbl=typst_label,
        markup=TypstMarkup,  # a macro's output: its expressions were escaped inside it
    )
    return env.get_template("report.typ.j2").render(report=report, link=link_prefix, page=PAGE,
                                                    table_font=TABLE_FONT_PT, inset=CELL_INSET_PT,
                                                    glance_columns=GLANCE_COLUMNS, in_text=in_text)


LAYOUT_ROUNDS = 6  # layouts compile_pdf makes at most; the real report settles in 2 (one move)


def compile_pdf(render, report: Report, build_dir: Path, stem: str) -> bytes:
    """Write the .typ file and figures into ``build_dir``; return the PDF bytes.

    ``render(in_text)`` gives the Typst source with the figures ``in_text`` printed in the text and the
    others floated. A section's figures follow its first paragraph; floated, Typst sets each at the top
    of the first page with room for it. A figure that lands on the paragraph's own page is printed in
    the text there instead (the same room, so no other page break moves), and the source laid out
    again, until no figure moves: the first layout floats every figure, and the probes in the source
    (``<layout-probe>``: a key and the page it printed on) say where each landed. Should that not settle
    in LAYOUT_ROUNDS layouts, the last one is kept, with a warning naming the figures still moving."""
    for fig in report.figures:
        write_atomic(build_dir / fig.name, fig.data)
    main = build_dir / f"{stem}.typ"
    anchors = {f"fig-{f.number}": (f.number, f"sec-{s.id}") for s in report.sections for f in s.figures}
    in_text: frozenset[int] = frozenset()
    for _ in range(LAYOUT_ROUNDS):
        write_atomic(main, render(in_text))
        try:
            compiler = typst.Compiler(str(main), root=str(build_dir), font_paths=[str(figure_fonts())],
                                      ignore_system_fonts=True)
            pdf, warnings = compiler.compile_with_warnings(format="pdf")
            probes = json.loads(compiler.query("<layout-probe>", field="value"))
        except typst.TypstError as e:
            where = re.search(r"┌─ (\S+)", getattr(e, "diagnostic", "") or "")
            raise BuildError(f"typst ({where.group(1) if where else main}): {e.message}") from None
        page = {p["key"]: p["page"] for p in probes}
        landed = frozenset(number for key, (number, anchor) in anchors.items() if page[key] == page[anchor])
        if landed == in_text:
            break
        moving, in_text = sorted(landed ^ in_text), landed
    else:
        print(f"warning: the figures' places did not settle in {LAYOUT_ROUNDS} layouts (figures "
              f"{', '.join(map(str, moving))} still moving): kept the last", file=sys.stderr)
    for w in warnings:
        print(f"warning: typst: {w.message}", file=sys.stderr)
    return pdf


# ---------------------------------------------------------------- the wording a reader gets

# Words of the project's own bookkeeping that a referee cannot follow: a tracker's "issue", and a
# pointer to the README in place of the report's own text.
_INTERNAL = re.compile(r"\b(issues?)\b|(README)", re.I)
# A claim named in the text: "claim ID" or "claims ID, ID and ID-*" (a * ends a prefix).
_CLAIM_REF = re.compile(r"\bclaims?\b[\s(:]*((?:[a-z0-9]+-)+[a-z0-9*]+(?:(?:,\s*|\s+and\s+|\s+or\s+)"
                        r"(?:[a-z0-9]+-)+[a-z0-9*]+)*)", re.I)
_SLUG_REF = re.compile(r"(?:[a-z0-9]+-)+[a-z0-9*]+")


def plain_text(html_text: str) -> str:
    """The words of an HTML report as a reader sees them (no tags, no inline figures, entities decoded)."""
    import html as html_lib

    text = re.sub(r"<(style|script)\b.*?</\1>|<img\b[^>]*>", " ", html_text, flags=re.S | re.I)
    return html_lib.unescape(re.sub(r"<wbr>", "", re.sub(r"<(?!wbr>)[^>]+>", " ", text)))


# An author-year mention: "Monaghan (1997)", "Laibe & Price 2012a", "Dehnen et al. 2012".
_AUTHOR_YEAR = re.compile(r"\b[A-Z][\w'-]+(?: (?:&|and) [A-Z][\w'-]+| et al\.)?,? \(?(?:1[89]|20)[0-9]{2}[a-z]?\b\)?")


def unlinked_citations(html_text: str, title: str) -> list[str]:
    """Author-year mentions in an HTML report that are not citations of its references (a work cited
    that the reference list lacks); the title, which names the paper, aside."""
    text = plain_text(re.sub(r'<a class="cite"[^>]*>.*?</a>', " ", html_text, flags=re.S)).replace(title, " ")
    text = " ".join(text.split())
    return [f"a work cited that is not in the references: '{m.group(0)}': ..."
            f"{text[max(0, m.start() - 40):m.end() + 20]}..." for m in _AUTHOR_YEAR.finditer(text)]


def wording_problems(text: str, claim_ids) -> list[str]:
    """What a referee could not follow in ``text``: the word "issue", a pointer to the README, and a
    claim named that does not exist (each with its context)."""
    ids = set(claim_ids)

    def context(m):
        return " ".join(text[max(0, m.start() - 50):m.end() + 30].split())

    problems = [f"internal wording '{m.group(0)}': ...{context(m)}..." for m in _INTERNAL.finditer(text)]
    for m in _CLAIM_REF.finditer(text):
        for name in _SLUG_REF.findall(m.group(1)):
            known = (any(i.startswith(name[:-1]) for i in ids) if name.endswith("*") else name in ids)
            if not known:
                problems.append(f"no claim '{name}': ...{context(m)}...")
    # An id-like name in the claims' own scheme (a claim's first word, three words or more) that names no
    # claim and begins none: a claim renamed since the text was written.
    heads = {i.split("-")[0] for i in ids}
    for m in re.finditer(r"(?<![\w/.-])(?:[a-z0-9]+-){2,}[a-z0-9]+(?![\w/-])", text):
        name = m.group(0)
        if name.split("-")[0] in heads and name not in ids and not any(i.startswith(name + "-") for i in ids):
            problems.append(f"no claim '{name}': ...{context(m)}...")
    return problems


# A run's id where a reader meets it as an id: in a table (the builder prints ids in words: a cell that
# still holds one came another way) or in a figure's text (a legend, a label, a title, drawn by the study's
# plotting module from the run ids of its tables).
_SVG_TEXT = re.compile(r"<!-- (.*?) -->|<text\b[^>]*>([^<]*)</text>", re.S)


def snake_case_ids(text: str) -> list[str]:
    """The snake_case ids (``equilibrium_quasi_static``, ``single_dust_K0p1``) in a printed text, outside
    its formulas and code spans (a file's name, a dotted key and a hyphenated name are none)."""
    return [m.group(0) for i, p in enumerate(_FORMULA.split(str(text))) if not i % 2
            for m in wording.ID_IN_TEXT.finditer(p)]


def figure_text(data: bytes) -> list[str]:
    """The texts of an SVG figure as matplotlib writes them: each plain ``<text>``'s string, and each label
    set with maths by its source (the comment before its glyphs); none for a PNG."""
    import html as html_lib

    if not data.lstrip().startswith((b"<?xml", b"<svg", b"<!--")):
        return []
    return [html_lib.unescape(comment or text) for comment, text in _SVG_TEXT.findall(data.decode("utf-8"))]


def id_problems(report: Report) -> list[str]:
    """Each snake_case id a table's cell (or a transposed table's header: its runs) or a figure's text prints,
    with where it is. (A header is a column's name: the layout gives it in words, or it is the CSV's own.)"""
    problems = []
    for s in report.sections:
        for t in s.tables:
            for part in t.parts:
                for cell in [*(part.header[1:] if t.transposed else []), *(c for row in part.rows for c in row)]:
                    problems += [f"table {t.number} prints the id '{i}' ('{cell[:60]}')" for i in snake_case_ids(cell)]
    for f in report.figures:
        for text in figure_text(f.data):
            problems += [f"{f.source} prints the id '{i}' ('{text[:60]}')" for i in snake_case_ids(text)]
    return list(dict.fromkeys(problems))


# ---------------------------------------------------------------- entry point

DATA_DIR = "data"   # beside the HTML and PDF: the copies of the files they link


def data_name(path: str) -> str:
    """Where the report's copy of a linked file is, relative to the report: results/tables/x.csv →
    data/tables/x.csv (the results folder's layout below it; a file from outside the root by its name)."""
    rel = re.sub(r"^results/", "", str(path).replace(os.sep, "/"))
    if rel.startswith("../") or rel.startswith("/") or "/../" in rel:  # a file from outside the root: by its name
        rel = rel.rsplit("/", 1)[-1]
    return f"{DATA_DIR}/{rel}"


def copy_data(report: Report, root: Path, out_dirs) -> None:
    """Copy every linked file into each output folder's data folder (so that the report folder travels with
    its data); files left there by an earlier build that the report no longer links are removed."""
    wanted = {data_name(p): root / p for p in report.data_files}
    contents = {name: _read(src, "linked file") for name, src in wanted.items()}
    for out in dict.fromkeys(Path(d).resolve() for d in out_dirs):
        folder = out / DATA_DIR
        for name, data in contents.items():
            target = out / name
            if not target.is_file() or target.read_bytes() != data:
                target.parent.mkdir(parents=True, exist_ok=True)
                write_atomic(target, data)
        if folder.is_dir():
            for old in sorted(folder.rglob("*"), reverse=True):
                rel = old.relative_to(out).as_posix()
                if old.is_file() and rel not in contents:
                    old.unlink()
                elif old.is_dir() and not any(old.iterdir()):
                    old.rmdir()


def _link_prefix(root: Path, out_dir: Path) -> str:
    """How a link written in ``out_dir`` reaches a path relative to ``root``."""
    rel = os.path.relpath(root.resolve(), out_dir.resolve())
    return "" if rel == "." else rel.replace(os.sep, "/") + "/"


def report_inputs(results: Path, root: Path) -> tuple[dict[str, str], dict[str, str]]:
    """The report's inputs and their digests: ({results-relative: sha256} of the metrics, tables,
    figures, verdicts and provenance; {root-relative: sha256} of the manifest, layout, templates,
    claims files and study declarations whose sections it prints)."""
    from dustysph import chain

    results, root = Path(results).resolve(), Path(root).resolve()
    made = [p for d in ("metrics", "tables", "figures") for p in sorted((results / d).glob("*")) if p.is_file()]
    made += [p for p in (results / "claims.csv", results / "provenance.json") if p.is_file()]
    source = [p for pattern in ("report/*.yaml", "report/templates/*", "report/claims/*.yaml", "workflow/studies/*.yaml")
              for p in sorted(root.glob(pattern)) if p.is_file()]
    return ({p.relative_to(results).as_posix(): chain.sha256_file(p) for p in made},
            {p.relative_to(root).as_posix(): chain.sha256_file(p) for p in source})


def inputs_digest(inputs: dict, sources: dict) -> str:
    """One digest of every input of the report (what it prints, and ``chain verify`` recomputes)."""
    import hashlib

    text = "".join(f"{k}\0{v}\0" for d in (inputs, sources) for k, v in sorted(d.items()))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def build(manifest, claims, metrics, provenance, html, pdf, root=".", build_dir=None, seal=None,
          verdicts=None) -> Report:
    """Build both outputs; neither is written unless both could be made.

    With ``seal`` (the results folder) the report prints the digest of its inputs
    (:func:`inputs_digest`) and the step's sidecar records them and the two outputs
    (``dustysph.chain``), so that ``chain verify`` catches a hand-edited report and one built from
    other inputs."""
    html, pdf = Path(html), Path(pdf)
    report = assemble(manifest, claims, metrics, provenance, root, verdicts)
    if seal is not None:
        inputs, sources = report_inputs(Path(seal), Path(root))
        report.facts.append(("inputs", "sha256:" + inputs_digest(inputs, sources)[:16]))
    # The PDF is laid out (typst, which releases the GIL) while the HTML is rendered and checked: a second
    # or two of the report step. Its text keeps its own record of the citations, so that the HTML's
    # check below reads the HTML's alone, whatever the order of the two.
    prefix = _link_prefix(Path(root), pdf.parent)
    pdf_report = dataclasses.replace(report, citations=Citations(report.citations.refs))
    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as pool:
        pdf_job = pool.submit(compile_pdf, lambda in_text: render_typst(pdf_report, prefix, in_text), pdf_report,
                              Path(build_dir) if build_dir else pdf.parent / "build", pdf.stem)
        try:
            html_text = render_html(report, _link_prefix(Path(root), html.parent))
            uncited = sorted(set(report.citations.refs) - report.citations.used)
            if uncited:
                raise BuildError(f"references never cited in the report: {', '.join(uncited)}")
            problems = list(dict.fromkeys(wording_problems(plain_text(html_text), [c.id for c in report.claims])
                                          + unlinked_citations(html_text, report.title) + id_problems(report)))
            if problems:
                more = f" (and {len(problems) - 3} more)" if len(problems) > 3 else ""
                raise BuildError("the report's text: " + "; ".join(problems[:3]) + more)
        except BaseException:
            pdf_job.cancel()
            raise
        pdf_bytes = pdf_job.result()
    copy_data(report, Path(root), (html.parent, pdf.parent))
    write_atomic(html, html_text)
    write_atomic(pdf, pdf_bytes)
    if seal is not None:
        from dustysph import chain
        from dustysph.codebase import study_code

        results = Path(seal).resolve()
        outputs = {os.path.relpath(p.resolve(), results): chain.sha256_file(p) for p in (html, pdf)}
        chain.write_sidecar(results, chain.REPORT_STEP, inputs, outputs, study_code("report/build.py"), sources)
    return report


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python report/build.py", description=__doc__.split("\n")[0])
    parser.add_argument("--manifest", required=True, help="report manifest YAML")
    parser.add_argument("--claims", required=True, help="claims YAML file, or a directory of them")
    parser.add_argument("--metrics", required=True, help="directory of <study>.json metrics")
    parser.add_argument("--provenance", required=True, help="provenance JSON from the workflow")
    parser.add_argument("--html", required=True, help="HTML file to write")
    parser.add_argument("--pdf", required=True, help="PDF file to write")
    parser.add_argument("--verdicts", help="the claims step's verdicts (results/claims.csv), which the summary "
                        "at a glance counts; checked against the claims judged from the metrics")
    parser.add_argument("--root", default=".", help="base of the manifest's figure and table paths (default .)")
    parser.add_argument("--build-dir", help="where the .typ source goes (default: <pdf dir>/build)")
    parser.add_argument("--seal", metavar="RESULTS", help="print the digest of the report's inputs and record "
                        "them and the outputs in RESULTS/digests/report.json (dustysph.chain)")
    args = parser.parse_args(argv)
    try:
        report = build(args.manifest, args.claims, args.metrics, args.provenance,
                       args.html, args.pdf, args.root, args.build_dir, args.seal, args.verdicts)
    except (BuildError, ClaimsError, OSError) as e:
        print("error: " + " ".join(str(e).split()), file=sys.stderr)
        return 2
    print(f"wrote {args.html} and {args.pdf}: " + ", ".join(f"{report.count(v)} {v}" for v in report.verdicts))
    return 0


if __name__ == "__main__":
    from dustysph.process import exit_now

    exit_now(main())  # (no interpreter teardown: dustysph.process)
