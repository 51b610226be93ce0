"""The work-precision chart of the dusty wave: error against a fine-dt run (faint: against the linear
theory), against time and against drag pair updates (from the table work_precision_wave)."""

from __future__ import annotations

from . import style
from .work_precision import method_style, scene_title, work_precision_axes


def figure(name: str, inputs: style.Inputs):
    w = inputs.table("work_precision_wave")
    if name != f"work_precision_{w['scene'].iloc[0]}":  # the figure is named after the scene (config: name)
        raise ValueError(f"work_precision_wave: figure '{name}' is not the chart of scene '{w['scene'].iloc[0]}'")
    plt = style.mpl()
    fig, axes = plt.subplots(1, 2, figsize=(style.TEXT_WIDTH, 3.3), sharey=True)
    work_precision_axes(axes, w, "error_dt", ["seconds", "pair_updates"],
                        [r"time to $t_\mathrm{end}$, single core [s]", r"drag pair updates to $t_\mathrm{end}$"])
    for method, g in w.groupby("method", sort=False):
        g = g[~g["diverged"]]
        colour, marker, dash, _ = method_style(method)
        axes[0].loglog(g["seconds"], g["error"], dash, color=colour, lw=0.6, alpha=0.4)
    axes[0].set_ylabel("max velocity error / wave amplitude")
    fig.suptitle(f"{scene_title(w['scene'].iloc[0])}: error against a fine-" r"$\mathrm{d}t$ run (faint: against the "
                 "linear theory)")
    axes[0].set_title("against CPU time")
    axes[1].set_title("against drag pair updates")
    style.figure_legend(fig, axes[1], ncol=3)  # not over the data
    return fig
