"""Identifiers as a reader reads them: a run's, a scene's or a choice's snake_case id of the data files
(``equilibrium_quasi_static``, ``single_dust_K0p1``, ``backward_euler``) in words, its maths as ``$...$``
("equilibrium quasi-static", "one dust particle, $K = 0.1$", "backward Euler").

The data files (CSV, JSON, claims.csv) keep the ids their readers parse; what is printed for a reader
converts them: the report's tables, legends and texts (report/build.py) and a figure's legend
(dustysph.plots). The words are the suite's own: the choices' names as the paper and the report write them
(two-stage, backward Euler, double-hump kernel, gas-major), the dimensions as 1D/2D/3D, and a parameter
with its value as the run ids spell it (``K0p1``, ``k30``, ``h1p3`` or ``h1.2``, ``n32``, ``L0.02``) as
its formula, after a comma ("$K = 0.1$", "$h/\\Delta x = 1.3$", "$N = 32$", "$L = 0.02$").
"""

from __future__ import annotations

import re
import unicodedata

from . import mathtext

# Pairs of words that are one term (longest first among those that start alike).
PHRASES = {
    ("backward", "euler"): "backward Euler",
    ("two", "stage"): "two-stage",
    ("double", "hump"): "double-hump",
    ("gas", "major"): "gas-major",
    ("dust", "major"): "dust-major",
    ("quasi", "static"): "quasi-static",
    ("cell", "centred"): "cell-centred",
    ("predictor", "corrector"): "predictor–corrector",
    ("single", "dust"): "one dust particle",
    ("constant", "dv"): "constant $\\Delta V$",
    ("constant", "k"): "constant $K$",
    ("delta", "v"): "$\\Delta v$",
}
# Words of a run's id that abbreviate.
WORDS = {"d1": "1D", "d2": "2D", "d3": "3D", "dh": "double-hump", "be": "backward Euler", "sph": "SPH",
         "am": "angular momentum", "strang": "Strang", "dustywave": "dusty wave"}
# Settings, each after a comma: dt_half, dt_double.
SETTINGS = {("dt", "half"): "$\\mathrm{d}t/2$", ("dt", "double"): "$2\\,\\mathrm{d}t$"}
# A parameter with its value as dustysph.studies.declaration.slug writes it: K0p1, k30, h1p3, h1.2, n32,
# L0.02, Km1, K1e16, K1em3 (p the decimal point, m a minus sign).
PARAMETER = re.compile(r"(?P<name>[Kkhn]|L)(?P<value>m?\d+(?:[p.]\d+)?(?:em?\d+)?)")
_FORMULA = {"K": "K", "k": "K", "h": "h/\\Delta x", "n": "N", "L": "L"}
# A snake_case id: two or more words of letters, digits and points joined by underscores.
SNAKE_ID = re.compile(r"[A-Za-z0-9.]+(?:_[A-Za-z0-9.]+)+")


def greek(name: str) -> bool:
    """Whether ``name`` is a Greek letter's name that the report's maths knows (eta, tau, Delta)."""
    case = "CAPITAL" if name[:1].isupper() else "SMALL"
    try:
        unicodedata.lookup(f"GREEK {case} LETTER {name.upper()}")
    except KeyError:
        return False
    return name in mathtext.SYMBOLS


def _value(slug: str) -> str:
    """A slug's number as maths: 0p01 -> 0.01, m1 -> -1, 1e16 -> 1\\times 10^{16}, 1em3 -> 1\\times 10^{-3}."""
    number = slug.replace("p", ".").replace("em", "e-")
    number = "-" + number[1:] if number.startswith("m") else number
    mantissa, _, exponent = number.partition("e")
    return f"{mantissa}\\times 10^{{{exponent}}}" if exponent else number


def label_words(label: str) -> str:
    """A snake_case id in words: its terms (PHRASES, WORDS) apart, a parameter with its value or a setting
    after a comma as its formula, a Greek letter's name and a one-letter name as maths ("rest $\\eta$ small",
    "rest $h$ alt", "2D axis, $K = 30$, $\\mathrm{d}t/2$"). The data files keep the id."""
    tokens = [t for t in str(label).split("_") if t]
    out: list[tuple[str, bool]] = []   # (words, set after a comma)
    i = 0
    while i < len(tokens):
        pair = tuple(t.lower() for t in tokens[i:i + 2])
        if pair in SETTINGS:
            out.append((SETTINGS[pair], True))
            i += 2
            continue
        if pair in PHRASES:
            out.append((PHRASES[pair], False))
            i += 2
            continue
        word = tokens[i]
        m = PARAMETER.fullmatch(word)
        if m:
            out.append((f"${_FORMULA[m['name']]} = {_value(m['value'])}$", True))
        elif word.lower() in WORDS:
            out.append((WORDS[word.lower()], False))
        elif greek(word):
            out.append((f"$\\{word}$", False))
        elif len(word) == 1 and word.isalpha():
            out.append((f"${word}$", False))
        else:
            out.append((word, False))
        i += 1
    text = ""
    for k, (words, setting) in enumerate(out):
        text += ("" if k == 0 else ", " if setting else " ") + words
    return text


def id_words(text: str) -> str:
    """A table cell or a legend's run as printed: a snake_case id (or several, space-separated) in words
    (:func:`label_words`; several joined by '; '), any other text as it is."""
    parts = str(text).split()
    if parts and all(SNAKE_ID.fullmatch(p) for p in parts):
        return "; ".join(label_words(p) for p in parts)
    return str(text)


# A snake_case id inside a text: words of letters and digits (a point only inside a number, h1.2) joined by
# underscores, not part of a path, a dotted key (drag.sweep_dt) or a hyphenated name.
ID_IN_TEXT = re.compile(r"(?<![\w./-])[A-Za-z0-9]+(?:\.\d+)?(?:_[A-Za-z0-9]+(?:\.\d+)?)+(?![\w/-]|\.\w)")


def ids_in_words(text) -> str:
    """A text (a metric's words in a sentence: "wave_phase 3D (1D holds, 3D fails)") with each snake_case id
    in it in words (:func:`label_words`): the ``words`` filter of the report's and the claims' texts."""
    return ID_IN_TEXT.sub(lambda m: label_words(m.group(0)), str(text))
