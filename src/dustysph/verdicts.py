"""The verdicts counted as the report's summary counts them: per section and in total.

    dustysph verdicts results/claims.csv [--report report/dustysph.html]

The reproduced claims are split by ``dustysph.claims.reproduced_groups`` (robust, fragile,
conditional, nothing varies), the others counted by verdict; report/build.py's table at a glance and
this command's lines come from :func:`tally`, so the two cannot count differently.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

from .claims import reproduced_groups

# (key, the header over it, the header): the columns of the summary at a glance.
COLUMNS = (("robust", "reproduced", "robust"), ("fragile", "reproduced", "fragile"),
           ("conditional", "reproduced", "conditional"), ("robust n/a", "reproduced", "nothing varies"),
           ("explained", "", "explained"), ("refuted", "", "refuted"),
           ("not reproduced", "", "not reproduced"), ("total", "", "total"))
NEEDED = ("id", "section", "verdict", "robust", "holds_for")


def tally(rows) -> dict[str, int]:
    """The counts of COLUMNS for ``rows`` (claims.csv rows or ClaimResults)."""
    rows = list(rows)
    verdict = [r["verdict"] if isinstance(r, dict) else r.verdict for r in rows]
    counts = dict(reproduced_groups(rows))
    counts.update({v: verdict.count(v) for v in ("explained", "refuted", "not reproduced")})
    counts["total"] = len(rows)
    return counts


def read(path) -> list[dict]:
    """The rows of a verdicts file; ValueError naming the problem."""
    path = Path(path)
    try:
        text = path.read_bytes().decode("utf-8")
    except OSError as e:
        raise ValueError(f"{path}: {e.strerror or e}") from None
    except UnicodeDecodeError as e:
        raise ValueError(f"{path}: not UTF-8 text: {e}") from None
    try:
        reader = csv.DictReader(io.StringIO(text))
        rows = list(reader)
    except csv.Error as e:
        raise ValueError(f"{path}: {e}") from None
    missing = [c for c in NEEDED if c not in (reader.fieldnames or [])]
    if missing:
        raise ValueError(f"{path}: no column {', '.join(missing)} (is it the claims step's claims.csv?)")
    return rows


def in_words(counts: dict[str, int], total_width: int = 0) -> str:
    """The counts of one section (or of all) in words, the columns that are 0 left out: "12 claims:
    4 reproduced (2 robust, 1 fragile, 1 nothing varies), 8 not reproduced" (the total right-aligned in
    ``total_width`` characters). The terminal's lines and the report's summary on a phone read this."""
    reproduced = sum(counts[k] for k, over, _ in COLUMNS if over)
    groups = ", ".join(f"{counts[k]} {head}" for k, over, head in COLUMNS if over and counts[k])
    rest = ", ".join(f"{counts[k]} {k}" for k, over, _ in COLUMNS if not over and k != "total" and counts[k])
    parts = [f"{reproduced} reproduced" + (f" ({groups})" if groups else "")] if reproduced else []
    noun = "claim" if counts["total"] == 1 else "claims"
    return f"{counts['total']:>{total_width}} {noun}: " + ", ".join(parts + ([rest] if rest else []))


def _line(label: str, counts: dict[str, int], width: int) -> str:
    return f"{label:<{width}}  " + in_words(counts, 3)


def summary(rows: list[dict]) -> list[str]:
    """One line per section (in the file's order) with its counts, and a line for all."""
    sections = list(dict.fromkeys(r["section"] for r in rows))
    width = max([len(s) for s in sections] + [3])
    lines = [_line(s, tally(r for r in rows if r["section"] == s), width) for s in sections]
    return lines + [_line("all", tally(rows), width)]
