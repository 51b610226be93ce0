"""The generic study of a scene: the runs a declaration names, the scene's own measurement, a table, figures.

    python -m dustysph.studies.scene --declaration workflow/studies/dustybox.yaml --out results

A study declaration (``workflow/studies/<name>.yaml``, read by ``dustysph.workflow``) names a case
file and its runs (a label and the ``--set`` overrides of each).  Each run is made in this process;
the scene's ``metrics(case, setup, frames)`` measures it.  Written:

* ``results/metrics/<name>.json``: every declared metric of every run, as ``<run>__<metric>``;
* ``results/tables/<name>_runs.csv`` (with ``table:``): one row per run, the declared columns;
* ``results/figures/<figure>.svg`` (with ``figures:``): the declared series of the declared runs
  against ``t`` (or another list-valued metric), one line each.

So a new scene needs no study code: its module measures, its declaration says what to run and show.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from .. import paths
from ..config import get
from ..workflow import SCENE_STUDY, declarations, load_declaration
from . import base


def metric_name(run: str, metric: str) -> str:
    return f"{run}__{metric}"


def metric_names(decl: dict) -> set[str]:
    """The names one declaration's metrics file holds: each run's declared metrics."""
    return {metric_name(r, m) for r in decl["runs"] for m in decl["metrics"]}


def declared_metrics(config: dict | None = None) -> dict[str, set[str]]:
    """The names every declaration served by this module writes."""
    return {name: metric_names(d) for name, d in declarations().items() if d["module"] == SCENE_STUDY}


def measure(decl: dict) -> tuple[dict[str, dict], dict[str, dict]]:
    """({run: the scene's figures of merit}, {run: the resolved case}) for every run of the
    declaration, made in this process."""
    out, cases = {}, {}
    for run, over in decl["runs"].items():
        case, setup, result = base.run(decl["case"], over)
        if result.diverged:
            raise RuntimeError(f"{decl['name']}: run {run} diverged: {result.reason}")
        out[run], cases[run] = case.scene.metrics(case, setup, result.frames), case.doc
    return out, cases


def _scalar(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def metrics_of(decl: dict, measured: dict) -> dict:
    m = {}
    for run, fom in measured.items():
        for key in decl["metrics"]:
            if key not in fom:
                raise KeyError(f"{decl['name']}: the scene's metrics of run {run} have no '{key}'")
            name = metric_name(run, key)
            m[name] = fom[key]
            if key + base.UNMEASURED in fom:
                base.unmeasured(m, name, fom[key + base.UNMEASURED])
    return m


def table_of(decl: dict, measured: dict, cases: dict) -> pd.DataFrame:
    """One row per run: each column a figure of merit of the run, or a key of its resolved case."""
    rows = []
    for run, fom in measured.items():
        row = {"run": run}
        for col in decl["table"]:
            value = fom[col] if col in fom else get(cases[run], col)
            row[col] = value if _scalar(value) or isinstance(value, str) or value is None else str(value)
        rows.append(row)
    return pd.DataFrame(rows)


def figure(decl: dict, name: str, measured: dict, out: Path) -> None:
    spec = decl["figures"][name]
    plt = base.mpl()
    fig, ax = plt.subplots(figsize=base.SINGLE)
    x_key = spec.get("x", "t")
    for n, run in enumerate(spec["runs"]):
        fom = measured[run]
        x = np.asarray(fom[x_key], dtype=float)
        for series in spec["series"]:
            y = np.array([np.nan if v is None else v for v in fom[series]], dtype=float)
            ax.plot(x, y, marker=".", label=f"{run}: {series}")
        for series in spec.get("once", []) if n == 0 else ():  # the same for every run (a theory curve)
            y = np.array([np.nan if v is None else v for v in fom[series]], dtype=float)
            ax.plot(x, y, linestyle="--", color="0.3", label=series)
    ax.set_xlabel(spec.get("xlabel", x_key))
    ax.set_ylabel(spec["ylabel"])
    ax.set_yscale(spec.get("yscale", "linear"))
    if "title" in spec:
        ax.set_title(spec["title"])
    ax.legend(ncol=1)
    base.save_figure(fig, paths.figure_file(name, out))


def robustness_metrics(decl: dict, variation: str, out: Path) -> dict:
    """The declared metrics of every run under one variation of the declaration's ``robustness``
    (``dustysph.studies.variations``): each run rerun with the variation on top of its overrides."""
    from . import variations

    rob = variations.spec(decl)
    rerun = rob.get("runs", {}).get(variation, list(decl["runs"]))
    m = {}
    for run, over in decl["runs"].items():
        names = [metric_name(run, key) for key in decl["metrics"]]
        if run not in rerun:
            for name in names:
                base.unmeasured(m, name, f"run {run} is not rerun under {variation} (robustness.runs)")
            continue
        case, setup, result = base.run(decl["case"], variations.apply(decl["case"], over, rob["variations"][variation]))
        if result.diverged:
            for name in names:
                base.unmeasured(m, name, f"run {run} diverged under {variation}: {result.reason}")
            continue
        m.update(metrics_of(decl, {run: case.scene.metrics(case, setup, result.frames)}))
    return m


def run_study(decl: dict, out: Path) -> None:
    measured, cases = measure(decl)
    base.write_metrics(out, decl["name"], metrics_of(decl, measured), metric_names(decl))
    if "table" in decl:
        base.write_csv(paths.table_file(f"{decl['name']}_runs", out), table_of(decl, measured, cases))
    for name in sorted(decl.get("figures", {})):
        figure(decl, name, measured, out)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m dustysph.studies.scene")
    p.add_argument("--declaration", required=True, type=Path)
    p.add_argument("--out", default="results", type=Path)
    p.add_argument("--large", action="store_true", help="the declaration's large_runs in place of its runs")
    a = p.parse_args(argv)
    decl = load_declaration(a.declaration, large=a.large)
    return base.study_main(decl["name"], a.out, lambda: run_study(decl, a.out))


if __name__ == "__main__":
    raise SystemExit(main())
