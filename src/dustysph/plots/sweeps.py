"""The sweeps figure: the velocity difference left after n sweeps at infinite drag, every pair order,
for each coupling (from the table sweeps_infinite_drag; the nearest-neighbour theory 3^-n beside)."""

from __future__ import annotations

import numpy as np

from .. import wording
from . import style


def figure(name: str, inputs: style.Inputs):
    f = inputs.table("sweeps_infinite_drag")
    m = inputs.metrics()
    plt = style.mpl()
    couplings = list(dict.fromkeys(f["coupling"]))
    fig, axes = plt.subplots(1, len(couplings), figsize=(style.TEXT_WIDTH, 3.1), sharey=True)
    floor = 1e-13
    for ax, c in zip(np.atleast_1d(axes), couplings):
        g = f[f["coupling"] == c]
        for k, (order, go) in enumerate(g.groupby("order", sort=False)):
            med = go.groupby("sweeps")["residual_middle"].median().clip(lower=floor)
            ax.semilogy(med.index, med.values, "o-", color=f"C{k}", ms=4, label=wording.label_words(order))  # gas-major, not the key's gas_major
            if order == "random":
                lo = go.groupby("sweeps")["residual_middle"].min().clip(lower=floor)
                hi = go.groupby("sweeps")["residual_middle"].max().clip(lower=floor)
                ax.fill_between(med.index, lo.values, hi.values, color=f"C{k}", alpha=0.2)
        n = np.array(sorted(g["sweeps"].unique()))
        if c == "nearest":
            ax.semilogy(n, abs(m["nn_theory_factor_one_sweep"]) ** n, "k:", lw=1.2, label="theory, gas-major: $3^{-n}$")
        ax.axhline(0.1, color="0.5", lw=0.7, ls="--")
        ax.set_title(f"{c}: {m[f'{c}_pairs_per_particle']:.0f} pairs per particle")
        ax.set_xlabel("sweeps $n$")
    # one line (two ran past the left edge): Δv_n after n sweeps over Δv_0 before, at infinite drag
    np.atleast_1d(axes)[0].set_ylabel(r"$|\Delta v_n|/|\Delta v_0|$ at infinite drag")
    style.figure_legend(fig, np.atleast_1d(axes)[0], ncol=6)
    return fig
