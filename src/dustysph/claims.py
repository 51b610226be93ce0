"""The paper's claims, each judged against a number the workflow measured.

A claims file (``report/claims.yaml``) is a YAML list of rows; each row states
one thing Monaghan (1997) reports, the value our run is judged against (a
computed theory value or the paper's own number), the metric we measured, and a
tolerance with the reason for it. Metrics are flat JSON objects written by the
studies to ``<metrics_dir>/<study>.json``; a metric reference ``"study.key"``
(or ``"study.key[i]"`` for a list) names one entry.

Verdicts:

- ``reproduced``     error <= tolerance;
- ``explained``      otherwise, if the row gives an ``explanation`` whose own
                     measured check holds (|metric - expect| <= atol);
- ``not reproduced`` otherwise.

A metric that is missing is an error, never a pass.

CLI::

    python -m dustysph.claims --claims report/claims.yaml \
        --metrics results/metrics --out results/claims.csv

``--claims`` may also be a directory; its ``*.yaml`` files are read in name order.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import os
import re
import sys
from dataclasses import astuple, dataclass, fields
from pathlib import Path

import jsonschema

from .config import CaseError, parse_yaml
from .io import atomic_write_bytes

VERDICTS = ("reproduced", "explained", "not reproduced")

SLUG = r"^[a-z0-9]+(?:[-_][a-z0-9]+)*$"
_METRIC_REF = re.compile(r"^(?P<study>[A-Za-z0-9_-]+)\.(?P<key>[A-Za-z0-9_.-]+?)(?P<index>(?:\[-?\d+\])*)$")

_PATTERN_NAMES = {SLUG: "a slug (lower-case words joined by - or _)",
                  _METRIC_REF.pattern: "a metric reference 'study.key' or 'study.key[i]'"}

_TEXT = {"type": "string", "minLength": 1}
_REF = {"type": "string", "pattern": _METRIC_REF.pattern}
_NUMBER = {"type": "number"}

CLAIM_SCHEMA = {
    "type": "object",
    "additionalProperties": False,
    "required": ["id", "section", "statement", "paper", "reference", "ours",
                 "compare", "tolerance", "tolerance_why", "checked_in"],
    "properties": {
        "id": {"type": "string", "pattern": SLUG},
        "section": {"type": "string", "pattern": SLUG},
        "statement": _TEXT,
        "paper": {
            "type": "object",
            "additionalProperties": False,
            "required": ["value", "text"],
            "properties": {"value": {"type": ["number", "null"]}, "text": _TEXT},
        },
        "reference": {"enum": ["theory", "paper"]},
        "theory": _REF,
        "ours": _REF,
        "compare": {"enum": ["abs", "rel"]},
        "tolerance": {"type": "number", "minimum": 0},
        "tolerance_why": _TEXT,
        "explanation": {
            "type": "object",
            "additionalProperties": False,
            "required": ["statement", "metric", "expect"],
            "properties": {
                "statement": _TEXT,
                "metric": _REF,
                "expect": {"type": ["number", "boolean"]},
                "atol": {"type": "number", "minimum": 0},
            },
        },
        "checked_in": _TEXT,
    },
}


class ClaimsError(ValueError):
    """A claims file, manifest or metrics file that cannot be used as given."""


class MetricError(ClaimsError):
    """A metric reference that names no measured value."""


@dataclass(frozen=True)
class ClaimResult:
    """One claim judged. ``error`` is |ours - reference| (or that over |reference|)."""

    id: str
    section: str
    statement: str
    paper_value: float | None
    paper_text: str
    theory: float | None
    ours: float
    error: float
    tolerance: float
    verdict: str
    note: str
    reference: str
    compare: str
    tolerance_why: str
    checked_in: str


# ---------------------------------------------------------------- files

def write_atomic(path: str | os.PathLike, data: str | bytes) -> None:
    """Write ``data`` to ``path`` atomically (``dustysph.io.atomic_write_bytes``)."""
    atomic_write_bytes(path, data.encode("utf-8") if isinstance(data, str) else data)


def load_yaml(path: str | os.PathLike):
    """Parse a YAML file strictly (``config.parse_yaml``); problems become a one-line :class:`ClaimsError`."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise ClaimsError(f"{path}: {e.strerror or e}") from None
    try:
        return parse_yaml(text)  # the case files' strict reader: duplicate keys, aliases, tags fail
    except CaseError as e:
        where = "" if e.key == "case" else f" at key '{e.key}'"
        problem = e.problem.removeprefix("YAML does not parse")
        raise ClaimsError(f"{path}: invalid YAML{where}{problem if problem.startswith(' at') else ': ' + problem}") from None


def validate(data, schema: dict, source: str, row_name: str = "row") -> None:
    """Validate against ``schema``; raise one line naming the row id and key.

    A row is any object with an ``id`` inside a list (a claim, a manifest
    section); the first error in document order is reported.
    """
    def order(err):
        return [(0, p, "") if isinstance(p, int) else (1, 0, str(p)) for p in err.absolute_path]

    errors = sorted(jsonschema.Draft202012Validator(schema).iter_errors(data), key=order)
    if not errors:
        return
    err = errors[0]
    row, key = _where(data, list(err.absolute_path), row_name)
    if err.validator == "additionalProperties":
        extra = sorted(set(err.instance) - set(err.schema.get("properties", {})))
        names = ", ".join(f"'{key + '.' if key else ''}{k}'" for k in extra)
        raise ClaimsError(f"{source}: {row}: unknown key {names}")
    if err.validator == "required":
        missing = next(k for k in err.validator_value if k not in err.instance)
        raise ClaimsError(f"{source}: {row}: missing key '{key + '.' if key else ''}{missing}'")
    message = err.message if len(err.message) <= 160 else err.message[:157] + "..."
    if err.validator == "pattern" and err.validator_value in _PATTERN_NAMES:
        message = f"{err.instance!r} is not {_PATTERN_NAMES[err.validator_value]}"
    raise ClaimsError(f"{source}: {row}: " + (f"key '{key}': " if key else "") + message)


def _where(data, path: list, row_name: str) -> tuple[str, str]:
    """(row, key) for a JSON path, e.g. ("claim 'wave-speed'", "paper.value")."""
    row, key, node = "top level", "", data
    for p in path:
        node = node[p]
        named = isinstance(node, dict) and isinstance(node.get("id"), str)
        if isinstance(p, int) and isinstance(node, dict) and (named or row == "top level"):
            row = f"{row_name} '{node['id']}'" if named else f"{row_name} #{p + 1}"
            key = ""
        elif isinstance(p, int):
            key += f"[{p}]"
        else:
            key += f".{p}" if key else str(p)
    return row, key


def load_claims(path: str | os.PathLike) -> list[dict]:
    """Read and validate a claims file, or every ``*.yaml`` in a directory (sorted)."""
    path = Path(path)
    files = sorted(path.glob("*.yaml")) if path.is_dir() else [path]
    if not files:
        raise ClaimsError(f"{path}: no claims files (*.yaml) in directory")
    rows, seen = [], {}
    for file in files:
        file_rows = load_yaml(file)
        validate(file_rows, {"type": "array", "minItems": 1, "items": CLAIM_SCHEMA}, str(file), "claim")
        for row in file_rows:
            cid = row["id"]
            if cid in seen:
                raise ClaimsError(f"{file}: claim '{cid}': duplicate id (also in {seen[cid]})")
            seen[cid] = file
            if row["reference"] == "theory" and "theory" not in row:
                raise ClaimsError(f"{file}: claim '{cid}': reference 'theory' needs key 'theory'")
            if row["reference"] == "paper" and row["paper"]["value"] is None:
                raise ClaimsError(f"{file}: claim '{cid}': reference 'paper' needs a number in 'paper.value'")
        rows += file_rows
    return rows


def load_metrics(metrics_dir: str | os.PathLike) -> dict[str, dict]:
    """All ``<study>.json`` files of a directory, as {study: {key: value}}."""
    metrics_dir = Path(metrics_dir)
    if not metrics_dir.is_dir():
        raise ClaimsError(f"{metrics_dir}: no such metrics directory")
    metrics = {}
    for path in sorted(metrics_dir.glob("*.json")):
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except json.JSONDecodeError as e:
            raise ClaimsError(f"{path}: invalid JSON at line {e.lineno}: {e.msg}") from None
        if not isinstance(data, dict):
            raise ClaimsError(f"{path}: a metrics file must hold one JSON object")
        metrics[path.stem] = data
    return metrics


# ---------------------------------------------------------------- judging

def resolve(metrics: dict[str, dict], ref: str):
    """The value a metric reference ``study.key`` or ``study.key[i]`` names."""
    match = _METRIC_REF.match(ref)
    if not match:
        raise MetricError(f"bad metric reference '{ref}'")
    study, key = match["study"], match["key"]
    if study not in metrics:
        raise MetricError(f"metric '{ref}': no metrics file for study '{study}'")
    if key not in metrics[study]:
        raise MetricError(f"metric '{ref}': study '{study}' has no key '{key}'")
    value = metrics[study][key]
    for index in re.findall(r"\[(-?\d+)\]", match["index"]):
        if not isinstance(value, list):
            raise MetricError(f"metric '{ref}': cannot index a {type(value).__name__}")
        try:
            value = value[int(index)]
        except IndexError:
            raise MetricError(f"metric '{ref}': index {index} out of range (length {len(value)})") from None
    return value


def _number(metrics, ref: str, claim_id: str, what: str) -> float:
    try:
        value = resolve(metrics, ref)
    except MetricError as e:
        raise MetricError(f"claim '{claim_id}' ({what}): {e}") from None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise MetricError(f"claim '{claim_id}' ({what}): metric '{ref}' is {value!r}, not a number")
    return float(value)


def claim_error(ours: float, reference: float, compare: str) -> float:
    """|ours - reference|, divided by |reference| when ``compare == 'rel'``."""
    diff = abs(ours - reference)
    if compare == "abs":
        return diff
    if reference == 0:
        return 0.0 if diff == 0 else math.inf
    return diff / abs(reference)


def evaluate_claim(row: dict, metrics: dict[str, dict]) -> ClaimResult:
    """Judge one validated claims row against the measured metrics."""
    cid = row["id"]
    ours = _number(metrics, row["ours"], cid, "ours")
    theory = _number(metrics, row["theory"], cid, "theory") if "theory" in row else None
    paper_value = row["paper"]["value"]
    reference = theory if row["reference"] == "theory" else float(paper_value)
    error = claim_error(ours, reference, row["compare"])
    note = ""
    # The slack absorbs only the rounding of the subtraction (0.4025 - 0.401 > 0.0015).
    slack = 4 * sys.float_info.epsilon * max(abs(ours), abs(reference))
    if row["compare"] == "rel" and reference != 0:
        slack /= abs(reference)
    if error <= row["tolerance"] + slack:
        verdict = "reproduced"
    elif (expl := row.get("explanation")) is not None:
        holds, measured = _explanation_holds(expl, metrics, cid)
        verdict = "explained" if holds else "not reproduced"
        note = (f"{expl['statement']} ({expl['metric']} = {measured!r}, expected {expl['expect']!r}"
                f"{'' if isinstance(expl['expect'], bool) else ' ± ' + repr(expl.get('atol', 0))}"
                f"{'' if holds else '; check fails'})")
    else:
        verdict = "not reproduced"
    if not math.isfinite(error):
        note = (note + "; " if note else "") + "error is not finite"
    return ClaimResult(
        id=cid, section=row["section"], statement=row["statement"],
        paper_value=None if paper_value is None else float(paper_value),
        paper_text=row["paper"]["text"], theory=theory, ours=ours, error=error,
        tolerance=float(row["tolerance"]), verdict=verdict, note=note,
        reference=row["reference"], compare=row["compare"],
        tolerance_why=row["tolerance_why"], checked_in=row["checked_in"],
    )


def _explanation_holds(expl: dict, metrics, claim_id: str):
    expect = expl["expect"]
    try:
        measured = resolve(metrics, expl["metric"])
    except MetricError as e:
        raise MetricError(f"claim '{claim_id}' (explanation): {e}") from None
    if isinstance(expect, bool):
        if not isinstance(measured, bool):
            raise MetricError(f"claim '{claim_id}' (explanation): metric '{expl['metric']}' "
                              f"is {measured!r}, not a boolean")
        return measured is expect, measured
    measured = _number(metrics, expl["metric"], claim_id, "explanation")
    return abs(measured - expect) <= expl.get("atol", 0), measured


def evaluate(claims: list[dict], metrics_dir: str | os.PathLike | dict) -> list[ClaimResult]:
    """Judge every claim; ``metrics_dir`` is a directory or an already loaded dict."""
    metrics = metrics_dir if isinstance(metrics_dir, dict) else load_metrics(metrics_dir)
    return [evaluate_claim(row, metrics) for row in claims]


def write_claims_csv(results: list[ClaimResult], path: str | os.PathLike) -> None:
    """One row per claim, columns as the :class:`ClaimResult` fields; floats as repr."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow([f.name for f in fields(ClaimResult)])
    for r in results:
        writer.writerow(["" if v is None else repr(v) if isinstance(v, float) else v
                         for v in astuple(r)])
    write_atomic(path, buf.getvalue())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustysph.claims", description=__doc__.split("\n")[0])
    parser.add_argument("--claims", required=True, help="claims YAML file, or a directory of them")
    parser.add_argument("--metrics", required=True, help="directory of <study>.json metrics")
    parser.add_argument("--out", required=True, help="CSV file to write")
    args = parser.parse_args(argv)
    try:
        results = evaluate(load_claims(args.claims), args.metrics)
        write_claims_csv(results, args.out)
    except (ClaimsError, OSError) as e:
        print("error: " + " ".join(str(e).split()), file=sys.stderr)
        return 2
    counts = {v: sum(r.verdict == v for r in results) for v in VERDICTS}
    print(", ".join(f"{n} {v}" for v, n in counts.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
