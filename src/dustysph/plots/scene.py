"""The figures of a scene study: the declared series of the declared runs, one line each.

Drawn from ``results/tables/<name>_series.csv`` (``dustysph.studies.scene``); the declaration's
``figures:`` entry gives the runs, the series (``once``: a curve shared by every run, such as a
theory, drawn dashed once), the axis labels, the scale and the title, and ``labels`` how a run or a
series is named in the legend. A ``snapshot:`` figure is a picture of one run's particles at the frame
nearest its time (``plots.particles.scatter_figure``; a 3D run: a slice through the middle), from
``results/tables/<name>_snapshots.csv``.
"""

from __future__ import annotations

import numpy as np

from . import particles, style


def figure(name: str, inputs: style.Inputs):
    spec = inputs.decl["figures"][name]
    if "snapshot" in spec:
        return _picture(spec, inputs.table(f"{inputs.decl['name']}_snapshots"))
    names = spec.get("labels", {})
    points = inputs.table(f"{inputs.decl['name']}_series")
    points = points[points["figure"] == name]
    plt = style.mpl()
    fig, ax = plt.subplots(figsize=style.SINGLE)
    once = set(spec.get("once", []))
    for run in spec["runs"]:
        for series in list(spec["series"]) + (sorted(once) if run == spec["runs"][0] else []):
            sel = points[(points["run"] == run) & (points["series"] == series)]
            if series in once:
                ax.plot(sel["x"], sel["y"], linestyle="--", color="0.3", label=names.get(series, series))
            else:
                label = names.get(run, run) if len(spec["series"]) == 1 else \
                    f"{names.get(run, run)}: {names.get(series, series)}"
                ax.plot(sel["x"], sel["y"], marker=".", label=label)
    ax.set_xlabel(spec.get("xlabel", spec.get("x", "t")))
    ax.set_ylabel(spec["ylabel"])
    ax.set_yscale(spec.get("yscale", "linear"))
    if "title" in spec:
        ax.set_title(spec["title"])
    ax.legend(ncol=1)
    return fig


def _picture(spec: dict, table):
    pic = spec["snapshot"]
    rows = table[table["run"] == pic["run"]]
    steps = particles.frame_steps(rows)
    t = np.array([float(rows[rows["step"] == s]["t"].iloc[0]) for s in steps])
    return particles.scatter_figure(rows, pic["field"], int(np.argmin(np.abs(t - pic["time"]))), spec.get("title", ""),
                                    deviation=pic.get("deviation", False))
