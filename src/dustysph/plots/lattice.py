"""Figures of the lattice studies, drawn from their metrics (``studies.lattice``), never from runs.

* :func:`convergence_figure`: |error| against N per side, log axes, one line per h/dx (markers: the
  runs; dashed, same colour: what the linearised SPH operator on the lattice predicts), the fitted slope
  in the legend; one panel per figure of merit (phase speed, damping rate).
* :func:`pulse_figure`: the pulse speed against h/dx, the runs and the operator, with (7.2).
"""

from __future__ import annotations

import numpy as np

from ..studies.lattice import QUANTITIES, parse_label, series_key
from . import style as base

TITLES = {"phase_speed_rel_error": "phase speed", "damping_rate_rel_error": "damping rate"}


def _levels(metrics: dict, series: str) -> dict[float, list[tuple[int, str]]]:
    """{h/dx: [(N, label), ...]} of the levels of one series found in the metrics."""
    out: dict[float, list] = {}
    for key in metrics:
        name, _, rest = key.partition("__")
        if rest != QUANTITIES[0]:
            continue
        try:
            s, n, h = parse_label(name)
        except ValueError:
            continue
        if s == series:
            out.setdefault(h, []).append((n, name))
    return {h: sorted(v) for h, v in sorted(out.items())}


def convergence_figure(metrics: dict, series: str, quantities=QUANTITIES, title: str = ""):
    """|relative error| against N for one series (``studies.lattice`` labels)."""
    plt = base.mpl()
    levels = _levels(metrics, series)
    if not levels:
        raise ValueError(f"lattice figure: no levels of series {series!r} in the metrics")
    fig, axes = plt.subplots(1, len(quantities), figsize=(base.TEXT_WIDTH, 3.4) if len(quantities) > 1 else base.SINGLE,
                             squeeze=False)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, q in zip(axes[0], quantities):
        for c, (h, members) in enumerate(levels.items()):
            col = colours[c % len(colours)]
            ns = np.array([n for n, _ in members], dtype=float)
            run = np.array([np.nan if metrics.get(f"{nm}__{q}") is None else abs(metrics[f"{nm}__{q}"])
                            for _, nm in members])
            mod = np.array([np.nan if metrics.get(f"{nm}__{q}_model") is None else abs(metrics[f"{nm}__{q}_model"])
                            for _, nm in members])
            slope = metrics.get(f"{series_key(series, h)}__{q}_slope")
            tag = rf"$h/\Delta x = {h:g}$: slope {slope:+.2f}" if slope is not None else rf"$h/\Delta x = {h:g}$: no slope"
            ax.plot(ns, run, "o-", color=col, label=tag)
            if np.isfinite(mod).any():
                ax.plot(ns, mod, "--", color=col, linewidth=0.8)
        ax.plot([], [], "k--", linewidth=0.8, label="linearised SPH operator")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("particles per side $N$")
        ax.set_ylabel("|relative error|")
        ax.set_title(TITLES.get(q, q))
        # each panel's own legend below it: the slopes differ between panels
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.25), ncol=2)
    if title:
        fig.suptitle(title)
    return fig


def pulse_figure(metrics: dict, series: str):
    """The pulse speed against h/dx of one series (runs, operator, (7.2))."""
    plt = base.mpl()
    rows = []
    for key in metrics:
        name, _, rest = key.partition("__")
        if rest != "pulse_speed":
            continue
        try:
            s, _, h = parse_label(name)
        except ValueError:
            continue
        if s == series:
            rows.append((h, name))
    if not rows:
        raise ValueError(f"lattice figure: no pulse runs of series {series!r} in the metrics")
    rows.sort()
    hs = np.array([h for h, _ in rows])

    def col(suffix):
        return np.array([np.nan if metrics.get(f"{n}__{suffix}") is None else metrics[f"{n}__{suffix}"]
                         for _, n in rows])

    fig, ax = plt.subplots(figsize=base.SINGLE)
    ax.plot(hs, col("pulse_speed"), "o-", label="SPH run")
    ax.plot(hs, col("pulse_speed_model"), "s--", label="linearised SPH operator")
    ax.axhline(float(col("c_infinite_drag")[0]), color="k", linewidth=0.8, label="(7.2)")
    ax.set_xlabel(r"$h/\Delta x$")
    ax.set_ylabel("pulse speed")
    base.figure_legend(fig, ax, ncol=3)
    return fig


def figure(name: str, inputs: base.Inputs):
    """A figure of a lattice study's declaration: ``figures: {<name>: {series: [<series>], title: ...}}``;
    a pulse study's series is drawn as the pulse speed against h/dx."""
    spec = inputs.decl["figures"][name]
    metrics = inputs.metrics()
    (series,) = spec["series"]
    if inputs.decl["measure"].endswith("lattice_pulse"):
        return pulse_figure(metrics, series)
    return convergence_figure(metrics, series, title=spec.get("title", ""))

