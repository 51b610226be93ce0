"""The figure of Table I: the dust velocity against step, ours (lines) and the paper's (symbols)."""

from __future__ import annotations

import numpy as np

from . import style


def figure(name: str, inputs: style.Inputs):
    table = inputs.table("table1")
    plt = style.mpl()
    fig, axes = plt.subplots(1, 3, figsize=(style.TEXT_WIDTH, 2.75))
    for ax, (k, sub) in zip(axes, table.groupby("K")):
        n = sub["t/dt"]
        ax.plot(n, sub["exact_sph"], "k-", label="exact (SPH system)")
        ax.plot(n, sub["exact_continuum"], "k:", label=r"$\exp(-Kt/\hat\rho_\mathrm{d})$")
        ax.plot(n, sub["A"], "o-", color="C0", ms=3, label="A two-stage (ours)")
        ax.plot(n, sub["B"], "s-", color="C3", ms=3, label="B backward Euler (ours)")
        ax.plot(n, sub["paper_A"], "x", color="C0", ms=6, label="A (paper)")
        ax.plot(n, sub["paper_B"], "+", color="C3", ms=7, label="B (paper)")
        ax.plot(n, sub["paper_exact"], "*", color="k", ms=5, label="Exact (paper)")
        ax.set_title(f"$K = {k:g}$")
        ax.set_xlabel(r"step $t/\mathrm{d}t$ ($\mathrm{d}t = 0.003$)")
        if k >= 1:
            # Log scale, limited to the data: the continuum exp(-Kt/ρ̂_d) falls to 1e-20 and
            # leaves the panel. The paper prints 0.000 (below 0.0005) where ours is ~3e-4.
            ours = sub[["exact_sph", "A", "B"]].to_numpy().ravel()
            ax.set_yscale("log")
            ax.set_ylim(0.3 * ours[ours > 0].min(), 2.0 * sub[["exact_sph", "A", "B"]].to_numpy().max())
            for col, colour in (("paper_A", "C0"), ("paper_B", "C3"), ("paper_exact", "k")):
                zero = sub[col] == 0
                ax.plot(n[zero], np.full(zero.sum(), 5e-4), "v", color=colour, mfc="none", ms=4,
                        label=r"paper 0.000, drawn at $5 \times 10^{-4}$" if col == "paper_exact" else None)
    axes[0].set_ylabel("dust velocity $v_j$ ($v_j(0) = 1$)")
    style.figure_legend(fig, axes, ncol=4)
    return fig
