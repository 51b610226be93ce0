"""Robustness of a declared study: its own measurement rerun under each variation its declaration names.

    python -m dustysph.studies.variations run   --declaration workflow/studies/dustybox.yaml --variation h_minus --out results
    python -m dustysph.studies.variations merge --declaration workflow/studies/dustybox.yaml --out results

(``run`` makes one variation, ``results/robustness/<name>_<variation>.json``, one job each so that
the cores share them; ``merge`` joins them into ``results/metrics/robustness_<name>.json``, where
the claims' ``robustness: {from: robustness_<name>, ...}`` find ``<name>.<key>@<variation>``.)

A declaration's ``robustness`` block (``workflow/studies/*.yaml``)::

    robustness:
      variations:                  # label -> --set overrides applied on top of each run's own
        order_random: {drag.order: random}
        h_minus: {kernel.h_factor: {add: -0.1}}            # relative to the run's resolved value
        dt_half: {time.dt: {scale: 0.5}, time.courant: {scale: 0.5}, time.steps: {scale: 2}}
        n_double: {gas.n: {scale: 2}, dust.n: {scale: 2}}
      labels: {h_minus: "h/Δx−0.1"}  # how the report shows a variation (else the workflow's labels)
      runs: {n_double: [d1_axis_k1]} # the runs a variation reruns (default: every run)
      large_only: [n_quadruple]      # rerun only under --config 'studies={large: true}' (costly)
      split: false                   # one job for every variation (default: one job each)
      priority: 5                    # the jobs' Snakemake priority (long chains first)

``{scale: f}`` multiplies the run's resolved value (an integer stays an integer), ``{add: x}``
adds to it; a key whose resolved value is null stays null (so one ``dt_half`` serves cases
stepped by ``time.dt`` and by ``time.courant``, with a fixed ``time.steps`` or a ``time.t_end``).
So a variation is the same measurement with one choice changed, never a copy of it.

A run a variation does not rerun, a run that diverges under it and a ``large_only`` variation in
the default workflow give unmeasured metrics with the reason, never a silent gap.

The study's module measures: ``robustness_metrics(decl, variation, out)`` returns its own metric
names under the variation.  The generic scene study reruns its runs (``scene.robustness_metrics``);
a study derived from others' metrics (``dimensions``) recomputes from their reruns, listing them in
``robustness.inputs`` and its variations as a list of labels.
"""

from __future__ import annotations

import argparse
import importlib
import math
from pathlib import Path

from .. import paths
from ..config import get
from ..workflow import declarations, load_declaration
from . import base


class VariationError(ValueError):
    """A variation that cannot be applied to a run (one line, naming the key)."""


def _number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _varied(key: str, value, rule):
    if not isinstance(rule, dict):
        return rule
    if value is None:
        return None  # not this run's way of setting it (time.dt when the run uses time.courant)
    if not _number(value):
        raise VariationError(f"{key}: cannot vary {value!r}, not a number")
    (op, by), = rule.items()
    new = value * by if op == "scale" else value + by
    if isinstance(value, int) and not isinstance(value, bool):
        if not math.isclose(new, round(new), rel_tol=0, abs_tol=1e-9):
            raise VariationError(f"{key}: {op} {by} of {value} is not a whole number")
        return int(round(new))
    return float(new)


def apply(case_path, overrides: dict, variation: dict) -> dict:
    """The run's overrides with the variation on top, ``scale``/``add`` resolved against the run's case."""
    doc = base.load(case_path, overrides).doc
    out = dict(overrides)
    for key, rule in variation.items():
        try:
            value = get(doc, key)
        except (KeyError, TypeError):
            raise VariationError(f"{key}: not a key of {case_path}") from None
        out[key] = _varied(key, value, rule)
    return out


def spec(decl: dict) -> dict:
    """The declaration's robustness block, with the variations as {label: overrides} (derived: {label: None})."""
    rob = decl["robustness"]
    variations = rob["variations"]
    if isinstance(variations, list):
        variations = {v: None for v in variations}
    return {**rob, "variations": variations}


def module_of(decl: dict):
    module = importlib.import_module(decl["module"])
    if not hasattr(module, "robustness_metrics"):
        raise ValueError(f"{decl['path']}: robustness: {decl['module']} has no robustness_metrics")
    return module


def own_names(decl: dict, config: dict | None = None) -> set[str]:
    """The study's own metric names (the scene study's: each run's declared metrics)."""
    module = module_of(decl)
    if hasattr(module, "metric_names"):
        return module.metric_names(decl)
    return module.declared_metrics(config)[decl["name"]]


def names(decl: dict, config: dict | None = None) -> set[str]:
    """Every name ``robustness_<name>.json`` holds: each declared metric of the study under each variation."""
    own = own_names(decl, config)
    return {f"{decl['name']}.{k}@{v}" for k in own for v in spec(decl)["variations"]} | {"variation_labels"}


def declared_metrics(config: dict | None = None) -> dict[str, set[str]]:
    return {f"robustness_{name}": names(d, config) for name, d in declarations().items() if "robustness" in d}


def under(study: str, rerun: dict, variation: str) -> dict:
    """A study's own metrics (and their ``__unmeasured`` reasons) under one variation, from the
    ``robustness_<study>.json`` it wrote (``rerun``): ``<study>.<key>@<variation>`` as ``<key>``."""
    tail = f"@{variation}"
    return {k[len(study) + 1:].replace(tail, "", 1): v for k, v in rerun.items()
            if k.startswith(study + ".") and k.endswith((tail, tail + base.UNMEASURED))}


def run_variation(decl: dict, variation: str, out: Path, large: bool) -> dict:
    """One variation's part: ``<name>.<key>@<variation>`` for every metric of the study."""
    rob = spec(decl)
    if variation not in rob["variations"]:
        raise ValueError(f"{decl['path']}: robustness: no variation '{variation}'")
    module = module_of(decl)
    own = own_names(decl)
    if variation in rob.get("large_only", []) and not large:
        m = {}
        for k in own:
            base.unmeasured(m, k, "rerun only with --config 'studies={large: true}' (costly)")
    else:
        m = module.robustness_metrics(decl, variation, out)
    part = {}
    for k in own:
        part[f"{decl['name']}.{k}@{variation}"] = m.get(k)
        reason = m.get(k + base.UNMEASURED)
        if m.get(k) is None:
            part[f"{decl['name']}.{k}@{variation}" + base.UNMEASURED] = reason or "not measured under this variation"
    return part


def merge(decl: dict, out: Path) -> None:
    rob = spec(decl)
    m = {}
    for v in rob["variations"]:
        m.update(base.read_json(paths.robustness_part(decl["name"], v, out)))
    m["variation_labels"] = {v: rob.get("labels", {}).get(v, v) for v in rob["variations"]}
    base.write_metrics(out, f"robustness_{decl['name']}", m, names(decl))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m dustysph.studies.variations")
    p.add_argument("action", choices=("run", "merge"))
    p.add_argument("--declaration", required=True, type=Path)
    p.add_argument("--variation", help="run: the variation to make")
    p.add_argument("--out", default="results", type=Path)
    p.add_argument("--large", action="store_true", help="the declaration's large_runs, and its large_only variations")
    a = p.parse_args(argv)
    decl = load_declaration(a.declaration, large=a.large)
    if a.action == "merge":
        return base.study_main(f"robustness_{decl['name']}", a.out, lambda: merge(decl, a.out))
    if not a.variation:
        p.error("run needs --variation (or 'all': every variation, one after the other)")
    chosen = list(spec(decl)["variations"]) if a.variation == "all" else [a.variation]

    def action():
        for v in chosen:
            base.write_json(paths.robustness_part(decl["name"], v, a.out), run_variation(decl, v, a.out, a.large))

    return base.study_main(f"robustness_{decl['name']}_{a.variation}", a.out, action)


if __name__ == "__main__":
    raise SystemExit(main())
