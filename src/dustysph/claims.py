"""The paper's claims, each judged against a number the workflow measured.

A claims file (``report/claims/*.yaml``) is a YAML list of rows; each row states
one thing Monaghan (1997) reports, the value our run is judged against (a
computed theory value, the paper's own number, or zero), the metric we
measured, and a tolerance with the reason for it. Metrics are flat JSON
objects written by the studies to ``<metrics_dir>/<study>.json``; a metric
reference ``"study.key"`` (or ``"study.key[i]"`` for a list) names one entry.

The verdict ladder (first that applies):

- ``reproduced``     ours is within the tolerance of the reference;
- ``explained``      it is not, but the row's ``counterfactual`` (the same
                     measurement with one named choice changed) is, judged
                     against the same reference with the same tolerance;
- ``refuted``        it is not, but the row's ``model`` (an independent model
                     computed by the suite) predicts ours within the model's
                     tolerance, while the model's own prediction fails the
                     claim: the model contradicts the paper's number or cause;
- ``not reproduced`` everything else, including a metric that could not be
                     measured cleanly (``null``, with its reason under
                     ``<name>__unmeasured``), which is never a pass.

``compare`` is ``abs`` or ``rel`` (|ours - reference|, over |reference| for
``rel``), or ``at_least`` / ``at_most`` (the shortfall below / excess above
the reference) for one-sided claims. ``reference: zero`` is a zero target: no
theory metric, error |ours|; ``reference: threshold`` is a number the claim
itself sets for a qualitative statement ("seriously in error"), justified in
``tolerance_why``.

Robustness (every row has one): a row's ``robustness`` names a metrics file
(``from``) and the variations (unstated choices, refinement) under which the
measurement was rerun; the value of ``study.key`` under variation ``v`` is
``<from>.study.key@v``, and likewise for the theory, counterfactual and model
metrics of the row (except those the row lists in ``fixed``: closed forms that
the variations do not change, taken as they are). Each variation is judged with the same ladder; the row is
``robust`` when every variation gives the row's verdict. ``convergence``
names three levels (coarse to fine, refinement ratio 2) in dt and in N; the
observed order is log2(|q1 - q2|/|q2 - q3|); two levels give the change on
refining (where a third level costs too much, or the value should not move).
``robustness: {none: why}`` is for a value no choice or refinement enters (a
closed form, an identity of one pair update): ``robust`` is then ``n/a``.

A row's ``note`` is a Jinja2 template over the metrics (``{{ m.study.key | fmt(3) }}``), so the
numbers it quotes are read from the files like every other number of the report.

A missing metric is an error, never a pass.

CLI::

    python -m dustysph.claims --claims report/claims --metrics results/metrics \
        --out results/claims.csv [--verify results]

``--claims`` may also be a directory; its ``*.yaml`` files are read in name
order. ``--verify`` first checks the chain of digests (``dustysph.chain``).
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

VERDICTS = ("reproduced", "explained", "refuted", "not reproduced")
UNMEASURED = "__unmeasured"

SLUG = r"^[a-z0-9]+(?:[-_][a-z0-9]+)*$"
_METRIC_REF = re.compile(r"^(?P<study>[A-Za-z0-9_-]+)\.(?P<key>[A-Za-z0-9_.@-]+?)(?P<index>(?:\[-?\d+\])*)$")

_PATTERN_NAMES = {SLUG: "a slug (lower-case words joined by - or _)",
                  _METRIC_REF.pattern: "a metric reference 'study.key' or 'study.key[i]'"}

_TEXT = {"type": "string", "minLength": 1}
_REF = {"type": "string", "pattern": _METRIC_REF.pattern}
_NUMBER = {"type": "number"}
_LEVELS = {"type": "array", "minItems": 2, "maxItems": 3, "items": {"type": "string", "pattern": SLUG}}

CLAIM_SCHEMA = {
    "type": "object",
    "additionalProperties": False,
    "required": ["id", "section", "statement", "paper", "reference", "ours",
                 "compare", "tolerance", "tolerance_why", "checked_in", "robustness"],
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
        "reference": {"enum": ["theory", "paper", "zero", "threshold"]},
        "theory": _REF,
        "threshold": _NUMBER,
        "ours": _REF,
        "compare": {"enum": ["abs", "rel", "at_least", "at_most"]},
        "tolerance": {"type": "number", "minimum": 0},
        "tolerance_why": _TEXT,
        "counterfactual": {
            "type": "object",
            "additionalProperties": False,
            "required": ["choice", "ours"],
            "properties": {"choice": _TEXT, "ours": _REF, "theory": _REF},
        },
        "model": {
            "type": "object",
            "additionalProperties": False,
            "required": ["name", "statement", "predicts"],
            "properties": {
                "name": _TEXT, "statement": _TEXT, "predicts": _REF,
                "compare": {"enum": ["abs", "rel"]},
                "tolerance": {"type": "number", "minimum": 0},
                "tolerance_why": _TEXT,
            },
            "dependentRequired": {"tolerance": ["tolerance_why"], "compare": ["tolerance"]},
        },
        "robustness": {"oneOf": [
            {
                "type": "object",
                "additionalProperties": False,
                "required": ["from", "variations"],
                "properties": {
                    "from": {"type": "string", "pattern": r"^[A-Za-z0-9_-]+$"},
                    "variations": {"type": "array", "minItems": 1, "uniqueItems": True,
                                   "items": {"type": "string", "pattern": SLUG}},
                    "convergence": {"type": "object", "additionalProperties": False, "minProperties": 1,
                                    "properties": {"dt": _LEVELS, "N": _LEVELS}},
                    # the row's references that are closed forms the variations do not change (taken as they are)
                    "fixed": {"type": "array", "uniqueItems": True, "items": {"enum": ["theory", "model", "cf_theory"]}},
                },
            },
            {   # a value no unstated choice or refinement enters (a closed form, an identity of one pair)
                "type": "object",
                "additionalProperties": False,
                "required": ["none"],
                "properties": {"none": _TEXT},
            },
        ]},
        "note": _TEXT,
        "where": _REF,
        "checked_in": _TEXT,
    },
}


class ClaimsError(ValueError):
    """A claims file, manifest or metrics file that cannot be used as given."""


class MetricError(ClaimsError):
    """A metric reference that names no measured value."""


@dataclass(frozen=True)
class ClaimResult:
    """One claim judged. ``error`` is |ours - reference| (or that over |reference|, or a shortfall).

    ``ours`` and ``error`` are None when the metric could not be measured
    (the reason is in ``note``). The last five fields are the evidence columns
    of ``results/claims.csv``: ``counterfactual`` ("choice: result"), ``model``
    ("name: prediction"), ``robustness`` ("variation: verdict; ..."),
    ``robust`` (every variation gives ``verdict``) and ``convergence``
    ("dt: p; N: p", observed orders).
    """

    id: str
    section: str
    statement: str
    paper_value: float | None
    paper_text: str
    theory: float | None
    ours: float | None
    error: float | None
    tolerance: float
    verdict: str
    note: str
    reference: str
    compare: str
    tolerance_why: str
    checked_in: str
    counterfactual: str = ""
    model: str = ""
    robustness: str = ""
    robust: bool | None = True  # None: no variation applies (robustness ``none``), written "n/a"
    convergence: str = ""
    target: float | None = None  # the reference of a zero or threshold claim (no theory value is computed)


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
            if (row["reference"] == "threshold") != ("threshold" in row):
                raise ClaimsError(f"{file}: claim '{cid}': reference 'threshold' and key 'threshold' go together")
            if row["reference"] != "theory" and "theory" in row:
                raise ClaimsError(f"{file}: claim '{cid}': key 'theory' needs reference 'theory'")
            if row["reference"] != "theory" and "theory" in row.get("counterfactual", {}):
                raise ClaimsError(f"{file}: claim '{cid}': key 'counterfactual.theory' needs reference 'theory'")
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
        if value is None:  # an unmeasured list: its entries are unmeasured too (the reason is the list's)
            return None
        if not isinstance(value, list):
            raise MetricError(f"metric '{ref}': cannot index a {type(value).__name__}")
        try:
            value = value[int(index)]
        except IndexError:
            raise MetricError(f"metric '{ref}': index {index} out of range (length {len(value)})") from None
    return value


class Unmeasured(Exception):
    """A metric written as null, with the study's reason."""

    def __init__(self, ref: str, reason: str):
        super().__init__(f"{ref} unmeasured: {reason}")
        self.ref, self.reason = ref, reason


def _number(metrics, ref: str, claim_id: str, what: str) -> float:
    """The number ``ref`` names; raises :class:`Unmeasured` for a null with a reason."""
    try:
        value = resolve(metrics, ref)
    except MetricError as e:
        raise MetricError(f"claim '{claim_id}' ({what}): {e}") from None
    if value is None:
        match = _METRIC_REF.match(ref)
        key = match["key"] if match else ref
        reason = metrics.get(match["study"] if match else "", {}).get(key + UNMEASURED)
        if not isinstance(reason, str) or not reason:
            raise MetricError(f"claim '{claim_id}' ({what}): metric '{ref}' is null without a reason "
                              f"('{key}{UNMEASURED}')")
        raise Unmeasured(ref, reason)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise MetricError(f"claim '{claim_id}' ({what}): metric '{ref}' is {value!r}, not a number")
    if not math.isfinite(value):
        raise MetricError(f"claim '{claim_id}' ({what}): metric '{ref}' is {value!r}, not a finite number")
    return float(value)


def claim_error(ours: float, reference: float, compare: str) -> float:
    """|ours - reference| (``abs``), over |reference| (``rel``); the shortfall below
    (``at_least``) or the excess above (``at_most``) the reference."""
    if compare == "at_least":
        return max(0.0, reference - ours)
    if compare == "at_most":
        return max(0.0, ours - reference)
    diff = abs(ours - reference)
    if compare == "abs":
        return diff
    if reference == 0:
        return 0.0 if diff == 0 else math.inf
    return diff / abs(reference)


def _within(ours: float, reference: float, compare: str, tolerance: float) -> tuple[bool, float]:
    error = claim_error(ours, reference, compare)
    # The slack absorbs only the rounding of the subtraction (0.4025 - 0.401 > 0.0015).
    slack = 4 * sys.float_info.epsilon * max(abs(ours), abs(reference))
    if compare == "rel" and reference != 0:
        slack /= abs(reference)
    return error <= tolerance + slack, error


def _g(x: float) -> str:
    return f"{x:.4g}"


def _variant_ref(ref: str, source: str, variation: str) -> str:
    """``study.key[i]`` under a variation: ``<source>.study.key@<variation>[i]``."""
    m = _METRIC_REF.match(ref)
    return f"{source}.{m['study']}.{m['key']}@{variation}{m['index']}"


@dataclass
class _Judged:
    verdict: str
    ours: float | None
    reference: float | None
    error: float | None
    counterfactual: str
    model: str
    reasons: list


def _judge(row: dict, metrics, refs: dict) -> _Judged:
    """The ladder for one configuration; ``refs`` maps 'ours', 'theory', 'cf_ours', 'cf_theory',
    'model' to the metric references of that configuration."""
    cid, compare, tol = row["id"], row["compare"], float(row["tolerance"])
    reasons = []

    def number(what):
        try:
            return _number(metrics, refs[what], cid, what)
        except Unmeasured as u:
            reasons.append(f"{u.ref} unmeasured: {u.reason}")
            return None

    def reference_for(theory_key):
        if row["reference"] == "zero":
            return 0.0
        if row["reference"] == "threshold":
            return float(row["threshold"])
        if row["reference"] == "paper":
            return float(row["paper"]["value"])
        return number(theory_key)

    ours, ref = number("ours"), reference_for("theory")
    verdict, error = "not reproduced", None
    if ours is not None and ref is not None:
        ok, error = _within(ours, ref, compare, tol)
        if ok:
            verdict = "reproduced"
    cf_text = model_text = ""
    if (cf := row.get("counterfactual")) is not None:
        cf_ours = number("cf_ours")
        cf_ref = reference_for("cf_theory") if "theory" in cf else ref
        if cf_ours is None or cf_ref is None:
            cf_text = f"{cf['choice']}: unmeasured"
        else:
            ok, cf_err = _within(cf_ours, cf_ref, compare, tol)
            cf_text = (f"{cf['choice']}: {_g(cf_ours)} (error {_g(cf_err)}, "
                       f"{'within' if ok else 'outside'} {_g(tol)})")
            if ok and verdict == "not reproduced":
                verdict = "explained"
    if (model := row.get("model")) is not None:
        pred = number("model")
        if pred is None or ours is None:
            model_text = f"{model['name']}: unmeasured"
        else:
            m_cmp, m_tol = model.get("compare", compare if compare in ("abs", "rel") else "abs"), \
                float(model.get("tolerance", tol))
            ok, m_err = _within(ours, pred, m_cmp, m_tol)
            contradicts = ref is not None and not _within(pred, ref, compare, tol)[0]
            model_text = (f"{model['name']}: {_g(pred)} (ours {_g(ours)}, "
                          f"{'within' if ok else 'outside'} {_g(m_tol)} {m_cmp}"
                          f"{'' if contradicts else '; does not contradict the reference'})")
            if ok and contradicts and verdict == "not reproduced":
                verdict = "refuted"
    return _Judged(verdict, ours, ref, error, cf_text, model_text, reasons)


def _refs(row: dict, variation: str | None = None) -> dict:
    refs = {"ours": row["ours"]}
    if "theory" in row:
        refs["theory"] = row["theory"]
    if (cf := row.get("counterfactual")) is not None:
        refs["cf_ours"] = cf["ours"]
        if "theory" in cf:
            refs["cf_theory"] = cf["theory"]
    if (model := row.get("model")) is not None:
        refs["model"] = model["predicts"]
    if variation is not None:  # the refs named in ``fixed`` are closed forms no variation changes
        source, fixed = row["robustness"]["from"], row["robustness"].get("fixed", [])
        refs = {k: v if k in fixed else _variant_ref(v, source, variation) for k, v in refs.items()}
    return refs


def _label(metrics, source: str, variation: str) -> str:
    """How a variation is shown: the ``variation_labels`` of its metrics file, else of any file, else its key."""
    for study in [source] + sorted(metrics):
        labels = metrics.get(study, {}).get("variation_labels")
        if isinstance(labels, dict) and variation in labels:
            return labels[variation]
    return variation


def _order(values: list) -> str:
    """Observed order log2(|q1 - q2| / |q2 - q3|) of three levels, coarse to fine; of two, the change."""
    if any(v is None for v in values):
        return "unmeasured"
    if len(values) == 2:  # no order from two levels: how much the finer one moves the value
        d = values[1] - values[0]
        if d == 0.0:
            return "no change on refining"
        rel = f", {abs(d / values[0]):.2g} relative" if values[0] else ""
        return f"change {fmt(d)} on refining{rel}"
    d1, d2 = values[0] - values[1], values[1] - values[2]
    if d2 == 0.0:
        return "no change between the finest levels" if d1 else "no change"
    if d1 == 0.0:
        return "no change between the coarsest levels"
    p = math.log2(abs(d1 / d2))
    return f"{p:.2f}" + ("" if d1 * d2 > 0 else " (differences change sign)")


def fmt(x, sig: int = 3) -> str:
    """``x`` to ``sig`` significant figures (0.000123, 0.700, 1.23e+06 as 1.23×10⁶)."""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise TypeError(f"fmt needs a number, got {x!r}")
    if not math.isfinite(x):
        return str(x)
    mantissa, _, exponent = f"{x:#.{sig}g}".partition("e")
    mantissa = mantissa.rstrip(".")
    sup = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")
    return f"{mantissa}×10{str(int(exponent)).translate(sup)}" if exponent else mantissa


def render_note(text: str, metrics: dict, claim_id: str) -> str:
    """A note's template rendered over the metrics; an unknown study or key is a MetricError."""
    import jinja2

    env = jinja2.Environment(undefined=jinja2.StrictUndefined, autoescape=False)
    env.filters["fmt"] = fmt
    try:
        out = env.from_string(text).render(m=metrics)
    except (jinja2.TemplateError, TypeError) as e:
        raise MetricError(f"claim '{claim_id}' (note): {getattr(e, 'message', None) or e}") from None
    return " ".join(out.split())


def evaluate_claim(row: dict, metrics: dict[str, dict]) -> ClaimResult:
    """Judge one validated claims row against the measured metrics."""
    cid = row["id"]
    j = _judge(row, metrics, _refs(row))
    notes = ([render_note(row["note"], metrics, cid)] if "note" in row else []) + j.reasons
    if j.verdict == "refuted":
        notes.append(row["model"]["statement"].strip())
    if "where" in row:  # where the largest deviation of a scored column is
        try:
            where = resolve(metrics, row["where"])
        except MetricError as e:
            raise MetricError(f"claim '{cid}' (where): {e}") from None
        if where is not None:
            notes.append(f"largest at {where}")
    if j.error is not None and not math.isfinite(j.error):
        notes.append("error is not finite")
    robustness, robust, convergence = "", True, ""
    if (rob := row.get("robustness")) is not None and "none" in rob:
        robustness, robust = "not applicable: " + " ".join(rob["none"].split()), None
    elif rob is not None:
        parts = []
        for v in rob["variations"]:
            vj = _judge(row, metrics, _refs(row, v))
            parts.append(f"{_label(metrics, rob['from'], v)}: {vj.verdict}")
            robust = robust and vj.verdict == j.verdict
        robustness = "; ".join(parts)
        orders = []
        for axis, levels in rob.get("convergence", {}).items():
            vals, missing = [], []
            for level in levels:
                ref = row["ours"] if level == "base" else _variant_ref(row["ours"], rob["from"], level)
                try:
                    vals.append(_number(metrics, ref, cid, f"convergence {axis}"))
                except Unmeasured as u:
                    vals.append(None)
                    missing.append(f"{_label(metrics, rob['from'], level)}: {u.reason}")
            orders.append(f"{axis}: {_order(vals)}" + (f" ({'; '.join(missing)})" if missing else ""))
        convergence = "; ".join(orders)
    paper_value = row["paper"]["value"]
    return ClaimResult(
        id=cid, section=row["section"], statement=row["statement"],
        paper_value=None if paper_value is None else float(paper_value),
        paper_text=row["paper"]["text"], theory=j.reference if row["reference"] == "theory" else None,
        ours=j.ours, error=j.error, tolerance=float(row["tolerance"]), verdict=j.verdict,
        note="; ".join(notes), reference=row["reference"], compare=row["compare"],
        tolerance_why=row["tolerance_why"], checked_in=row["checked_in"],
        counterfactual=j.counterfactual, model=j.model, robustness=robustness, robust=robust,
        convergence=convergence,
        target=j.reference if row["reference"] in ("zero", "threshold") else None,
    )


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
        row = ["" if v is None else str(v).lower() if isinstance(v, bool)
               else repr(v) if isinstance(v, float) else v for v in astuple(r)]
        if r.robust is None:
            row[[f.name for f in fields(ClaimResult)].index("robust")] = "n/a"
        writer.writerow(row)
    write_atomic(path, buf.getvalue())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m dustysph.claims", description=__doc__.split("\n")[0])
    parser.add_argument("--claims", required=True, help="claims YAML file, or a directory of them")
    parser.add_argument("--metrics", required=True, help="directory of <study>.json metrics")
    parser.add_argument("--out", required=True, help="CSV file to write")
    parser.add_argument("--verify", metavar="RESULTS", help="first check the chain of digests under RESULTS")
    args = parser.parse_args(argv)
    try:
        if args.verify:
            from .chain import ChainError, verify

            try:
                verify(args.verify)
            except ChainError as e:
                raise ClaimsError(str(e)) from None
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
