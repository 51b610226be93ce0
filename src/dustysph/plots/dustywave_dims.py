"""The figure of the dusty wave's particles in 2D (``studies.dustywave_dims``), drawn from the table
of snapshots ``dustywave_dims_snapshots`` alone.

``dustywave_dims_fields``: one row per declared run (the wave along x, along the diagonal), at the
table's last time; in the columns the gas and the dust density perturbation rhohat - <rhohat> (the
mean of the phase at that time) and their velocities along the wave vector, each column on one
diverging colour scale shared by its rows (a colour bar below it).
"""

from __future__ import annotations

import numpy as np

from . import style

COLUMNS = (("drhohat", "gas", r"gas $\delta\hat\rho$"), ("drhohat", "dust", r"dust $\delta\hat\rho$"),
           ("v_k", "gas", "gas v∥"), ("v_k", "dust", "dust v∥"))
BAR_LABELS = {"drhohat": r"$\hat\rho - \langle\hat\rho\rangle$", "v_k": r"$v \cdot k/|k|$"}
ROW_LABELS = {"axis": "$k$ along $x$", "diagonal": "$k$ diagonal"}


def fields_figure(table, runs: list[str], title: str = ""):
    """The runs' particles at the table's last time, coloured by each column's field (module docstring)."""
    from matplotlib import ticker

    plt = style.mpl()
    fig, axes = plt.subplots(len(runs), len(COLUMNS), figsize=(style.TEXT_WIDTH, 1.55 * len(runs) + 1.0),
                             squeeze=False, sharex=True, sharey=True)
    fig.get_layout_engine().set(h_pad=6 / 72)  # the accents of the bars' labels reach below the default 3 pt
    t_last = float(table["t"].max())
    chosen = table[np.isclose(table["t"], t_last)]
    for c, (field, phase, head) in enumerate(COLUMNS):
        parts = [chosen[(chosen["run"] == run) & (chosen["phase"] == phase)] for run in runs]
        top = max(float(np.abs(p[field].to_numpy(dtype=float)).max()) for p in parts) or 1.0
        for r, (run, rows) in enumerate(zip(runs, parts)):
            ax = axes[r][c]
            dots = ax.scatter(rows["x"], rows["y"], c=rows[field], s=1.6, marker="s", linewidths=0, rasterized=True,
                              cmap="coolwarm", vmin=-top, vmax=top)
            ax.set_aspect("equal")
            ax.grid(False)
            ax.set_xlim(0.0, 1.0)
            ax.set_ylim(0.0, 1.0)
            ax.set_xticks([0.0, 0.5, 1.0])
            ax.set_yticks([0.0, 0.5, 1.0])
            if r == 0:
                ax.set_title(head)
            if c == 0:
                direction = "diagonal" if "diagonal" in run else "axis"
                ax.set_ylabel(f"$y$ ({ROW_LABELS[direction]})")
            if r == len(runs) - 1:
                ax.set_xlabel("$x$")
        bar = fig.colorbar(dots, ax=axes[:, c], location="bottom", shrink=0.9, aspect=12)
        bar.ax.xaxis.set_major_locator(ticker.MaxNLocator(nbins=3, symmetric=True))
        bar.formatter.set_powerlimits((0, 0))
        bar.formatter.set_useMathText(True)
        bar.set_label(BAR_LABELS[field])
        bar.ax.grid(False)
    fig.suptitle((f"{title}, " if title else "") + f"$t = {t_last:.3g}$")
    return fig


def figure(name: str, inputs: style.Inputs):
    spec = inputs.decl["figures"][name]
    if name == "dustywave_dims_fields":
        return fields_figure(inputs.table("dustywave_dims_snapshots"), spec["runs"], spec.get("title", ""))
    raise KeyError(f"dustywave_dims: no figure {name!r}")

