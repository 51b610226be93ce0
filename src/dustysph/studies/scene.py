"""The generic study of a scene: the runs a declaration names, measured by the scene's own metrics.

A declaration served by this module (``measure: dustysph.studies.scene``, the default) names a case
file and its runs; the scene's ``metrics(case, setup, frames)`` measures each.  Written:

* ``results/metrics/<name>.json``: every declared metric of every run, as ``<run>__<metric>``;
* ``results/tables/<name>_runs.csv`` (with ``table:``): one row per run, the declared columns (a
  figure of merit of the run, or a key of its resolved case);
* ``results/tables/<name>_series.csv`` (with ``figures:``): the series each figure draws, one row per
  point (figure, run, series, x, y), which ``dustysph.plots.scene`` plots;
* ``results/tables/<name>_snapshots.csv`` (with a ``snapshot:`` figure): the particles of that run at
  the frame nearest the figure's time (``studies.snapshots``: positions, velocities, ρ̂, θ).

So a new scene needs no study code: its module measures, its declaration says what to run and show.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..case import get
from . import base
from .snapshots import FIELDS as SNAPSHOT_FIELDS
from .snapshots import snapshot_table


def metric_name(run: str, metric: str) -> str:
    return f"{run}__{metric}"


def metric_names(decl: dict) -> set[str]:
    """The names one declaration's metrics file holds: each run's declared metrics."""
    return {metric_name(r, m) for r in decl["runs"] for m in decl["metrics"]}


def _scalar(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _kept(decl: dict, run: str, fom: dict) -> dict:
    m = {}
    for key in decl["metrics"]:
        if key not in fom:
            raise KeyError(f"{decl['name']}: the scene's metrics of run {run} have no '{key}'")
        name = metric_name(run, key)
        m[name] = fom[key]
        if key + base.UNMEASURED in fom:
            base.unmeasured(m, name, fom[key + base.UNMEASURED])
    return m


def _row(decl: dict, run: str, fom: dict, doc: dict) -> dict:
    row = {"run": run}
    for col in decl["table"]:
        value = fom[col] if col in fom else get(doc, col)
        row[col] = value if _scalar(value) or isinstance(value, str) or value is None else str(value)
    return row


def _series(decl: dict, run: str, fom: dict) -> list[dict]:
    """The points of every figure series of this run: (figure, run, series, x, y)."""
    rows = []
    for fig, spec in sorted(decl["figures"].items()):
        if "snapshot" in spec or run not in spec["runs"]:
            continue
        x = np.asarray(fom[spec.get("x", "t")], dtype=float)
        once = spec.get("once", []) if run == spec["runs"][0] else []
        for series in list(spec["series"]) + list(once):
            y = np.array([np.nan if v is None else v for v in fom[series]], dtype=float)
            rows += [{"figure": fig, "run": run, "series": series, "x": a, "y": b} for a, b in zip(x, y)]
    return rows


def measure(study) -> dict:
    """Every run's declared figures of merit (a run that diverges fails the study, and is unmeasured
    under a variation); the table of runs and the figures' series."""
    decl = study.decl
    m, rows, series = {}, [], []
    for label in study.runs:
        run = study.runs[label]
        if run.diverged:
            if study.variation is None:
                raise RuntimeError(f"{decl['name']}: run {label} diverged: {run.result.reason}")
            for key in decl["metrics"]:
                base.unmeasured(m, metric_name(label, key), f"run {label} diverged under {study.variation}: "
                                                            f"{run.result.reason}")
            continue
        fom = run.metrics
        m.update(_kept(decl, label, fom))
        if "table" in decl:
            rows.append(_row(decl, label, fom, run.case.doc))
        if f"{decl['name']}_series" in decl["tables"]:  # figures of the scene study (another module draws its own)
            series += _series(decl, label, fom)
    if "table" in decl:
        study.table(f"{decl['name']}_runs", pd.DataFrame(rows))
    if f"{decl['name']}_series" in decl["tables"]:
        study.table(f"{decl['name']}_series", pd.DataFrame(series, columns=["figure", "run", "series", "x", "y"]))
    if any("snapshot" in spec for spec in decl["figures"].values()):
        study.table(f"{decl['name']}_snapshots", _snapshots(study))
    return m


def _snapshots(study) -> pd.DataFrame:
    """The particles each ``snapshot:`` figure shows: its run at the frame nearest its time, with the
    velocity components, ρ̂ and θ (``studies.snapshots``)."""
    parts = []
    for _, spec in sorted(study.decl["figures"].items()):
        if "snapshot" in spec:
            pic = spec["snapshot"]
            dim = study.runs[pic["run"]].case["domain.dim"] if pic["run"] in study.runs else 1
            fields = {f: SNAPSHOT_FIELDS[f] for f in ("vx", "vy", "vz")[:dim] + ("rhohat", "theta")}
            parts.append(snapshot_table(study, [pic["run"]], [pic["time"]], fields))
    return pd.concat(parts, ignore_index=True).drop_duplicates(ignore_index=True)
