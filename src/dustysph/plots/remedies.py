"""The figures of the remedies study: damping against K, the self-convergence in dt, the drag law (2.14)."""

from __future__ import annotations

import numpy as np

from . import style

LABELS = {"paper": "the paper's scheme", "reconstruction": "reconstruction", "strang": "Strang, symmetric sweeps",
          "remedies": "reconstruction + Strang", "remedies_dt_half": r"reconstruction + Strang, $\mathrm{d}t/2$",
          "strang_exponential": "Strang, symmetric, exact pair update", "strang_gas_major": "Strang, gas-major sweeps"}


def damping(inputs: style.Inputs):
    cfg = inputs.config["damping"]
    table = inputs.table("remedies_damping")
    plt = style.mpl()
    fig, ax = plt.subplots(figsize=style.SINGLE)
    for n, name in enumerate(cfg["configurations"]):
        d = table[table["configuration"] == name].sort_values("K")
        ax.loglog(d["K"], np.abs(d["damping_rel_error"]), "o-", color=f"C{n}", ms=3.5, label=LABELS.get(name, name))
    for name, line in (("paper", "k--"), ("reconstruction", "k:")):
        d = table[table["configuration"] == f"linearised SPH operator, {name}"].sort_values("K")
        ax.loglog(d["K"], np.abs(d["damping_rel_error"]), line, lw=0.9, label=f"linearised SPH, {LABELS[name]}")
    ax.axhline(cfg["bar"], color="r", lw=0.7, label=f"{100 * cfg['bar']:g} % bar")
    ax.set_xlabel("drag coefficient $K$")
    ax.set_ylabel(r"$|\gamma/\gamma_\mathrm{exact} - 1|$")
    ax.set_title(r"dusty wave, 64 per wavelength, $h = \Delta x$, $\mathrm{d}t\,c/h = 0.3$")
    ax.legend(ncol=1)
    return fig


def order(inputs: style.Inputs):
    """|q_i - q_{i+1}| against dt_i for the mode's decay |a(t_end)/a(0)| and phase arg a(t_end)/a(0), one line
    per configuration, labelled with the last two observed orders of each (the ones an order is judged on)."""
    cfg = inputs.config["order"]
    m = inputs.metrics()
    table = inputs.table("remedies_order")
    plt = style.mpl()
    fig, axes = plt.subplots(1, 2, figsize=(style.WIDE[0], style.WIDE[1] + 1.5))  # the legend's rows below
    names = {"amplitude": "decay $|a(t)/a(0)|$", "phase": r"phase $\arg a(t)/a(0)$"}

    def last_two(name, q):
        return ", ".join(f"{p:.2f}" for p in m[f"order_{name}_{q}_orders"][-2:])

    for ax, q in zip(axes, ("amplitude", "phase")):
        for n, name in enumerate(cfg["configurations"]):
            d = table[table["configuration"] == name].dropna(subset=[f"{q}_difference_to_next"])
            label = f"{LABELS.get(name, name)}: decay {last_two(name, 'amplitude')}; phase {last_two(name, 'phase')}"
            ax.loglog(d["dt"], d[f"{q}_difference_to_next"], "o-", color=f"C{n}", ms=3.5, label=label)
        measured = table.dropna(subset=[f"{q}_difference_to_next"])
        dt = np.array([measured["dt"].min(), measured["dt"].max()])
        low = measured[measured["dt"] == dt.min()][f"{q}_difference_to_next"].min()
        ax.loglog(dt, 0.2 * low * dt / dt.min(), "k:", lw=0.8, label="slope 1")  # guides below the lines
        ax.loglog(dt, 0.2 * low * (dt / dt.min()) ** 2, "k--", lw=0.8, label="slope 2")
        ax.set_xlabel(r"$\mathrm{d}t$ [time]")
        ax.set_title(names[q] + r": $|q(\mathrm{d}t) - q(\mathrm{d}t/2)|$")
    axes[0].set_ylabel(r"change on halving $\mathrm{d}t$")
    fig.suptitle(f"dusty wave, $K = {cfg['set']['drag.K']:g}$: self-convergence (legend: the last two observed orders)")
    style.figure_legend(fig, list(axes), ncol=1)  # the labels carry their orders: two columns ran past the edge
    return fig


def quadratic(inputs: style.Inputs):
    curves = inputs.table("remedies_quadratic_curves")
    plt = style.mpl()
    fig, axes = plt.subplots(1, 2, figsize=style.WIDE, sharey=True)
    names = {"rest": "nearly at rest", "stream_paper": "streaming, paper kernel", "stream_dh": "streaming, double hump"}
    for ax, dim in zip(axes, (1, 3)):
        runs = list(dict.fromkeys(curves[curves["dim"] == dim]["run"]))
        first = curves[curves["run"] == runs[0]]  # the same a |dv0| in every run
        ax.plot(first["t"], first["exact"], "k-", lw=0.8, label=r"exact, $\Delta v_0/(1 + a|\Delta v_0|\,t)$")
        for n, run in enumerate(runs):
            c = curves[curves["run"] == run]
            ax.plot(c["t"], c["ratio"], "osx"[n % 3], color=f"C{n}", ms=3.5, mfc="none", label=names.get(run[3:], run))
        ax.set_title(f"{dim}D dustybox under the drag law (2.14)")
        ax.set_xlabel("$t$ [time]")
    axes[0].set_ylabel(r"$\Delta v/\Delta v_0$")
    style.figure_legend(fig, axes, ncol=3)
    return fig


FIGURES = {"remedies_damping": damping, "remedies_order": order, "remedies_quadratic": quadratic}


def figure(name: str, inputs: style.Inputs):
    return FIGURES[name](inputs)
