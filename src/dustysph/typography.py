"""Numbers as a reader sees them: a sign before a number set as U+2212 MINUS SIGN (−0.48, not -0.48).

The data files (CSV, JSON, claims.csv) keep the ASCII hyphen-minus their readers parse; what is printed
for a reader converts it: the report's text (report/build.py, where it prints) and a figure's text
(dustysph.plots.style, as it draws; matplotlib already sets its tick labels so, ``axes.unicode_minus``).
A hyphen inside a word, a date or a range ("k1-2", "2026-12-24"), a second hyphen ("--cores 1") and a
formula's ``$...$`` (whose typesetter sets its own minus) are left as they are.
"""

from __future__ import annotations

import re

MINUS = "\u2212"
# A hyphen-minus that is a sign: before a digit, or a point and a digit; not after a word character,
# a point, a closing bracket or another hyphen.
SIGN = re.compile(r"(?<![\w.)\]}\-])-(?=\.?\d)")
_FORMULA = re.compile(r"((?<!\\)\$(?:[^$\\]|\\.)*?(?<!\\)\$)")


def minus_signs(text: str) -> str:
    """``text`` with each sign before a number as U+2212, its ``$...$`` formulas untouched."""
    pieces = _FORMULA.split(text)  # even indices text, odd formulas
    return "".join(p if i % 2 else SIGN.sub(MINUS, p) for i, p in enumerate(pieces))
