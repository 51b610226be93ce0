"""Robustness variations: a study's measurement rerun with one choice changed (its ``robustness:`` block).

A declaration's ``robustness`` block (``workflow/studies/*.yaml``)::

    robustness:
      variations:                  # label -> --set overrides applied to each run of the measurement
        order_random: {drag.order: random}
        h_minus: {kernel.h_factor: {add: -0.1}}            # relative to the run's resolved value
        dt_half: {time.dt: {scale: 0.5}, time.courant: {scale: 0.5}, time.steps: {scale: 2}}
        n_double: {gas.n: {scale: 2}, dust.n: {scale: 2}}
        start_710: {scene.equilibrium_gas_velocity: {replace: incompressible}}  # even where a run sets it
      labels: {h_minus: "$h/\\Delta x - 0.1$"}  # how the report shows a variation (else LABELS), maths in $...$
      runs: {n_double: [d1_axis_k1], # the runs (or the module's parts) a variation reruns (default: all),
             default: ["*_stated"]}  # labels or patterns; `default` for the variations not named
      large_only: [n_quadruple]      # rerun only under --config 'studies={large: true}' (costly)
      split: false                   # one job for every variation, which joins them too (default: one job each, then `merge`)
      priority: 5                    # the jobs' Snakemake priority (long chains first)

How a variation changes a run (:func:`apply`):

* ``{scale: f}`` multiplies the run's resolved value (an integer stays an integer), ``{add: x}`` adds
  to it, ``{at_least: x}`` raises it to x where it is smaller (the particles per side a periodic box
  needs for a wider kernel: the support 2h must stay under half the box, ``pairs._check_periodic``); a key whose resolved value is null stays null (so one ``dt_half`` serves cases stepped by
  ``time.dt`` and by ``time.courant``, with a fixed ``time.steps`` or a ``time.t_end``);
* a value replaces the case's, but not a value the run sets itself: a run that fixes a choice (a
  counterfactual's pair order, the one-pair test's h) keeps it under every variation of that choice;
* ``{replace: v}`` sets v even where the run sets the key itself: a variation of the very choice a run
  is made to show (the falling layer's equilibrium start with the (7.10) gas velocity in place of the
  quasi-static one its run sets), applied only to the runs ``runs`` names for it.

A study derived from others' metrics (``inputs``) lists its variations as labels: under each it is
recomputed from its inputs' metrics under the same variation (:func:`under`).

The engine (``dustysph.studies.engine``) measures a variation and joins them; a run a variation does
not rerun, and a ``large_only`` variation in the default workflow, give unmeasured metrics with the
reason, never a silent gap.
"""

from __future__ import annotations

import json
import math

from ..case import get
from . import base

# How the report shows a variation when its declaration gives no label: its maths in the report's markup
# (dustysph.mathtext), as the report's texts write h/Δx, dt and N.
LABELS = {
    "order_dust_major": "order=dust-major", "order_distance": "order=distance", "order_random": "order=random",
    "h_minus": r"$h/\Delta x - 0.1$", "h_plus": r"$h/\Delta x + 0.1$", "placement_lattice": "gas placement=lattice",
    "dt_half": r"$\mathrm{d}t/2$", "dt_double": r"$2\,\mathrm{d}t$", "dt_quarter": r"$\mathrm{d}t/4$", "n_half": "$N/2$",
    "n_double": "$2N$", "n_quadruple": "$4N$",
}


class VariationError(ValueError):
    """A variation that cannot be applied to a run (one line, naming the key)."""


def _number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _varied(key: str, value, rule):
    (op, by), = rule.items()
    if value is None:
        return None  # not this run's way of setting it (time.dt when the run uses time.courant)
    if not _number(value):
        raise VariationError(f"{key}: cannot vary {value!r}, not a number")
    new = value * by if op == "scale" else max(value, by) if op == "at_least" else value + by
    if isinstance(value, int) and not isinstance(value, bool):
        if not math.isclose(new, round(new), rel_tol=0, abs_tol=1e-9):
            raise VariationError(f"{key}: {op} {by} of {value} is not a whole number")
        return int(round(new))
    return float(new)


_RESOLVED: dict[tuple, dict] = {}  # (case, overrides) -> the resolved document, per process


def _resolved(case_path, overrides: dict) -> dict:
    key = (str(case_path), json.dumps(overrides, sort_keys=True, default=repr))
    if key not in _RESOLVED:
        _RESOLVED[key] = base.load(case_path, overrides).doc
    return _RESOLVED[key]


def apply(case_path, overrides: dict, variation: dict) -> dict:
    """The run's overrides with the variation on top: relative changes resolved against the run's
    case, values only where the run does not set the key itself."""
    doc = _resolved(case_path, overrides)
    out = dict(overrides)
    for key, rule in variation.items():
        try:
            value = get(doc, key)
        except (KeyError, TypeError):
            raise VariationError(f"{key}: not a key of {case_path}") from None
        if isinstance(rule, dict) and "replace" in rule:
            out[key] = rule["replace"]
        elif isinstance(rule, dict):
            out[key] = _varied(key, value, rule)
        elif key not in overrides:
            out[key] = rule
    return out


def spec(decl: dict) -> dict:
    """The declaration's robustness block, with the variations as {label: overrides} (derived: {label: None})."""
    rob = decl["robustness"]
    variations = rob["variations"]
    if isinstance(variations, list):
        variations = {v: None for v in variations}
    return {**rob, "variations": variations}


def label(decl: dict, variation: str) -> str:
    return decl["robustness"].get("labels", {}).get(variation, LABELS.get(variation, variation))


def under(study: str, rerun: dict, variation: str) -> dict:
    """A study's own metrics (and their ``__unmeasured`` reasons) under one variation, from the
    ``robustness_<study>.json`` it wrote (``rerun``): ``<study>.<key>@<variation>`` as ``<key>``."""
    tail = f"@{variation}"
    return {k[len(study) + 1:].replace(tail, "", 1): v for k, v in rerun.items()
            if k.startswith(study + ".") and k.endswith((tail, tail + base.UNMEASURED))}
