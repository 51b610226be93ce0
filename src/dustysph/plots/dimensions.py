"""The figure of the dimensions study: the lattice summed drag rate against the dust's offset."""

from __future__ import annotations

from .. import wording
from . import style

DIMS = (1, 2, 3)


def figure(name: str, inputs: style.Inputs):
    if name != "dimensions_summed_rate":
        raise KeyError(name)
    curve = inputs.table("dimensions_summed_rate")
    h_over_dx = inputs.metrics()["h_over_dx"]
    plt = style.mpl()
    fig, axes = plt.subplots(1, 3, figsize=style.WIDE, sharey=True)
    for ax, d in zip(axes, DIMS):
        for k, color in (("paper", "C0"), ("double_hump", "C1")):
            for t, line in ((0.5, "-"), (0.0, ":")):
                c = curve[(curve["dim"] == d) & (curve["kernel"] == k)
                          & ((curve["offset_transverse"] == t) if d > 1 else True)]
                if c.empty or (d == 1 and t == 0.0):
                    continue
                ax.plot(c["offset_x"], c["summed_rate"], line, color=color,
                        label=f"{wording.label_words(k)} kernel" + ("" if t == 0.5 else ", transverse offset 0"))
        ax.axhline(1.0, color="0.4", linewidth=0.6, label="continuum")
        ax.set_title(rf"{d}D, $h = {h_over_dx:g}\,\Delta x$")
        ax.set_xlabel(r"dust offset along $x$ [$\Delta x$]")
    axes[0].set_ylabel("summed drag rate / continuum")
    style.figure_legend(fig, axes, ncol=3)  # solid: the transverse offsets at 1/2 (the runs' lattices)
    return fig
