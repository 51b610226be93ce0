"""Figs 1 and 2 of the paper regenerated: the particles' velocities against x after steps 1, 3, 7, 15,
BE (top row) and the two-stage scheme (bottom row), from the snapshots the study wrote
(``two_streams_frames``).  A figure ``two_streams_K<K>`` draws the snapshots at that K."""

from __future__ import annotations

from ..studies.declaration import slug
from . import style

SCHEMES = {"backward_euler": "BE", "two_stage": "two-stage"}


def _ktag(K: float) -> str:
    """K as the study's names show it, every digit kept (``studies.two_streams.ktag``)."""
    return f"K{slug(K)}"


def figure(name: str, inputs: style.Inputs):
    frames = inputs.table("two_streams_frames")
    at_K = frames[[f"two_streams_{_ktag(K)}" == name for K in frames["K"]]]
    if at_K.empty:
        raise ValueError(f"{name}: the study wrote no snapshots at its K (two_streams_frames)")
    v_cm = inputs.metrics()["v_centre_of_mass"]
    plt = style.mpl()
    steps = sorted(at_K["step"].unique())
    fig, axes = plt.subplots(len(SCHEMES), len(steps), figsize=(style.TEXT_WIDTH, 3.6), sharex=True, sharey=True,
                             squeeze=False)
    for row, (scheme, title) in enumerate(SCHEMES.items()):
        for ax, step in zip(axes[row], steps):
            fr = at_K[(at_K["scheme"] == scheme) & (at_K["step"] == step)]
            g, d = fr[fr["phase"] == "gas"], fr[fr["phase"] == "dust"]
            ax.plot(g["x"], g["v"], "o", mfc="none", ms=3, mew=0.6, label="gas")
            ax.plot(d["x"], d["v"], ".", color="k", ms=3, label="dust")
            ax.axhline(v_cm, color="0.6", lw=0.8, ls="--", label="centre of mass")
            ax.set_title(f"{title}, step {step}")
            if row == len(SCHEMES) - 1:
                ax.set_xlabel("$x$")
        axes[row][0].set_ylabel("velocity $v$")
    style.figure_legend(fig, axes[0][0], ncol=3)
    return fig
