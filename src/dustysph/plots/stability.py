"""The stability figures: the one-pair amplification against (4.4), (4.6) and exp(-b), and the runs of
the explicit Euler bisection in units of the exact limit 2/lambda_max (from the stability tables)."""

from __future__ import annotations

import numpy as np

from .. import wording
from . import style


def two_stage(inputs: style.Inputs):
    amp = inputs.table("stability_two_stage_one_pair")
    osc = inputs.table("stability_two_stage_oscillation")
    plt = style.mpl()
    fig, axes = plt.subplots(1, 2, figsize=(style.TEXT_WIDTH, 3.0))
    b = np.linspace(0.0, amp["b"].max(), 400)
    ax = axes[0]
    ax.plot(b, (1 - 0.4 * b) / (1 + 0.3 * b) ** 2, "C0-", lw=1, label="(4.4) two-stage")
    ax.plot(b, 1 / (1 + b), "C3-", lw=1, label="(4.6) backward Euler")
    ax.plot(b, np.exp(-b), "k:", lw=1, label=r"exact $\exp(-b)$")
    for scheme, colour, marker in (("two_stage", "C0", "^"), ("backward_euler", "C3", "s")):
        g = amp[amp["scheme"] == scheme]
        ax.plot(g["b"], g["ratio"], marker, color=colour, ms=5, mfc="none", label=f"run: {wording.label_words(scheme)}")
    ax.axhline(0, color="0.5", lw=0.7)
    ax.axvline(2.5, color="0.5", lw=0.7, ls="--")
    ax.set_xscale("log")
    ax.set_xlabel(r"$b = \mathrm{d}t\,(m_a + m_j)\,s_{aj} r^2$ (one pair)")
    ax.set_ylabel("relative velocity after one step / before")
    ax.set_title("one gas-dust pair, one sweep")
    ax.legend()
    ax = axes[1]
    ax.semilogy(osc["step"], np.abs(osc["two_stage"]), "C0^-", label="|two-stage|")
    neg = osc["two_stage"] < 0
    ax.semilogy(osc["step"][neg], np.abs(osc["two_stage"][neg]), "C0v", ms=9, mfc="none", label="two-stage < 0")
    ax.semilogy(osc["step"], osc["backward_euler"], "C3s-", label="backward Euler")
    ax.semilogy(osc["step"], osc["exact"], "k:", label="exact")
    ax.set_xlabel("step")
    ax.set_ylabel("|relative velocity| / initial")
    ax.set_title("$b = 4$: the sign flips every step")  # the longer title ran past the right edge
    ax.legend(loc="lower left")
    return fig


def explicit(inputs: style.Inputs):
    bis = inputs.table("stability_explicit_bisection")
    m = inputs.metrics()
    plt = style.mpl()
    fig, ax = plt.subplots(figsize=(style.TEXT_WIDTH, 2.6))
    cases = list(dict.fromkeys(bis["case"]))
    for k, case in enumerate(cases):
        g = bis[bis["case"] == case]
        x = g["dt_lambda_max"] / 2.0
        ok = ~g["diverged"].astype(bool)
        ax.plot(x[ok], np.full(ok.sum(), k), "o", color="C2", mfc="none", ms=6, label="stable run" if k == 0 else None)
        ax.plot(x[~ok], np.full((~ok).sum(), k), "x", color="C3", ms=6, label="diverged run" if k == 0 else None)
        if case.startswith("two_streams"):  # the paper's rule dt < 0.5/K is stated for the two streams
            ax.plot(m[f"{case}_paper_over_theory"], k, "k|", ms=16, mew=2,
                    label="the paper's $0.5/K$" if k == len(cases) - 1 else None)
    ax.axvline(1.0, color="k", lw=0.8, ls="--", label=r"exact limit $2/\lambda_\mathrm{max}$")
    ax.set_yticks(range(len(cases)), [wording.label_words(c) for c in cases])  # two streams, $K = 10$
    ax.set_xlim(0.4, 1.6)
    ax.set_xlabel(r"$\mathrm{d}t/(2/\lambda_\mathrm{max})$, $\lambda_\mathrm{max}$ the largest eigenvalue of the SPH "
                  "drag matrix")
    ax.set_title(r"explicit Euler: bisection on $\mathrm{d}t$ in real runs (positions moving)")
    ax.legend(loc="upper left")
    return fig


FIGURES = {"stability_two_stage": two_stage, "stability_explicit": explicit}


def figure(name: str, inputs: style.Inputs):
    return FIGURES[name](inputs)
