"""The wave figures, from the tables of the wave test (``workflow/studies/waves.yaml``) and of the
dusty-wave dispersion study (``workflow/studies/waves_dispersion.yaml``):

* ``waves_fig3``         Fig. 3 regenerated: gas and dust velocity profiles with the exact linear solution;
* ``waves_pulse_speed``  the pulse speed against h/dx and against h / (c t_s) (box length varied);
* ``waves_dispersion``   phase speed and damping rate against K, runs beside the exact and smoothed theory;
* ``waves_overdamping``  the relative damping error against h / (c t_s).
"""

from __future__ import annotations

import numpy as np

from . import style

MARKS = {0: "o", 1: "s", 2: "^", 3: "D"}


def figure(name: str, inputs: style.Inputs):
    return {"waves_fig3": fig3, "waves_pulse_speed": pulse_speed, "waves_dispersion": dispersion,
            "waves_overdamping": overdamping}[name](inputs)


def _first(pulse) -> dict:
    return {r.label: r for r in pulse.itertuples()}


def fig3(inputs: style.Inputs):
    pulse, profiles = inputs.table("waves_pulse"), inputs.table("waves_fig3")
    plt = style.mpl()
    fig, axes = plt.subplots(2, 1, figsize=(style.TEXT_WIDTH, 4.4), sharex=True)
    first = _first(pulse)
    titles = {v: f"{'stated' if v == 'stated' else 'consistent'}: $\\theta_\\mathrm{{g}} = {first[v].theta_g:g}$, "
                 f"$\\rho_\\mathrm{{d}} = {first[v].rho_d:g}$, $K = {first[v].K:g}$" for v in ("stated", "consistent")}
    for ax, variant in zip(axes, ("stated", "consistent")):
        sub = profiles[profiles.variant == variant]
        for i, t in enumerate(sorted(sub.t.unique())):
            col = f"C{i}"
            g = sub[(sub.t == t) & (sub.curve == "gas")].sort_values("x")
            d = sub[(sub.t == t) & (sub.curve == "dust")].sort_values("x")
            lt = sub[(sub.t == t) & (sub.curve == "linear_theory")].sort_values("x")
            ax.plot(g.x, g.v, "o-", ms=2.5, lw=0.8, color=col, label=f"gas, $t = {t:.2f}$")
            ax.plot(d.x, d.v, "x", ms=2.5, color=col)
            ax.plot(lt.x, lt.v, "--", lw=0.8, color=col)
        ax.set_title(titles[variant])
        ax.set_ylabel("velocity $v/c_0$")
        ax.legend(ncol=2, loc="upper right")
    axes[1].set_xlabel("$x$")
    axes[0].text(0.01, 0.95, "dots: gas, x: dust, dashed: exact linear theory", transform=axes[0].transAxes,
                 fontsize=7, va="top")
    return fig


def pulse_speed(inputs: style.Inputs):
    """Pulse speed against h/dx (left) and against h / (c t_s) by shrinking the box (right)."""
    pulse = inputs.table("waves_pulse")
    paper = inputs.paper("waves")["reported"]
    first = _first(pulse)
    plt = style.mpl()
    cons = pulse[pulse.label.str.startswith("consistent_h") | (pulse.label == "consistent")]
    cons = cons.drop_duplicates("h_over_dx").sort_values("h_over_dx")
    boxes = pulse[pulse.label.str.startswith("consistent_L") | (pulse.label == "consistent")]
    boxes = boxes.drop_duplicates("box_length").sort_values("h_over_c_ts")
    c72 = float(cons.c_infinite_drag.iloc[0])
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(style.TEXT_WIDTH, 3.0))
    a1.plot(cons.h_over_dx, cons.speed, "o-", label="SPH run (half-separation)")
    a1.plot(cons.h_over_dx, cons.speed_right, "^", ms=3, label="right half")
    a1.plot(cons.h_over_dx, cons.speed_left, "v", ms=3, label="left half")
    a1.plot(cons.h_over_dx, cons.speed_sph_linear, "s--", ms=3, label="linearised SPH")
    a1.axhline(c72, color="k", lw=0.8, label="(7.2)")
    a1.axhline(float(cons.speed_linear_theory.iloc[0]), color="k", ls=":", lw=0.8, label="exact linear, $K = 500$")
    c_p, dv = paper["sph_speed"], paper["h_variation"]
    a1.axhspan(c_p * (1 - dv), c_p * (1 + dv), color="0.85", label=f"paper: {c_p:g} ± {100 * dv:g} %")
    a1.set_xlabel(r"$h/\Delta x$")
    a1.set_ylabel("pulse speed / $c_0$")
    a1.set_title(rf"$\theta_\mathrm{{g}} = {first['consistent'].theta_g:g}$, box length {first['consistent'].box_length:g}")
    a1.legend()
    a2.semilogx(boxes.h_over_c_ts, boxes.speed, "o-", label="SPH run")
    a2.semilogx(boxes.h_over_c_ts, boxes.speed_sph_linear, "s--", ms=3, label="linearised SPH")
    a2.semilogx(boxes.h_over_c_ts, boxes.speed_linear_theory, "k:", label="exact linear, $K = 500$")
    a2.axhline(c72, color="k", lw=0.8, label="(7.2)")
    a2.set_xlabel(r"$h/(c_\mathrm{f}\,t_\mathrm{s})$ (box length varied)")
    a2.set_ylabel("pulse speed / $c_0$")
    a2.set_title(rf"$h = {first['consistent'].h_over_dx:g}\,\Delta x$")
    a2.legend()
    return fig


def dispersion(inputs: style.Inputs):
    """Phase speed (top) and damping rate (bottom) against K: exact, runs, and the drag-smoothed theory."""
    disp, th = inputs.table("waves_dispersion"), inputs.table("waves_dispersion_theory")
    plt = style.mpl()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(style.TEXT_WIDTH, 5.2), sharex=True)
    a1.semilogx(th.K, th.phase_speed_exact, "k-", lw=1.2, label="exact (cubic)")
    a2.loglog(th.K, th.damping_rate_exact, "k-", lw=1.2, label="exact (cubic)")
    for i, lab in enumerate(disp.label.unique()):
        sub = disp[(disp.label == lab) & (disp.K > 0)]
        col = f"C{i}"
        n, hx = int(sub.n.iloc[0]), float(sub.h_over_dx.iloc[0])
        name = rf"SPH, {n} per wavelength, $h = {hx:g}\,\Delta x$"
        ok = sub[sub.stable.astype(bool)]
        bad = sub[~sub.stable.astype(bool)]
        a1.semilogx(ok.K, ok.phase_speed, MARKS[i % 4], color=col, ms=4, mfc="none", label=name)
        a2.loglog(ok.K, ok.damping_rate, MARKS[i % 4], color=col, ms=4, mfc="none", label=name)
        if len(bad):
            a2.loglog(bad.K, np.abs(bad.damping_rate), "x", color=col, ms=6, label=f"{name}: unstable (|rate|)")
        key = f"damping_rate_smoothed_{lab}"
        if key in th:
            a1.semilogx(th.K, th[f"phase_speed_smoothed_{lab}"], "--", color=col, lw=0.8)
            a2.loglog(th.K, th[key], "--", color=col, lw=0.8, label=rf"drag-smoothed theory, {n}, $h = {hx:g}\,\Delta x$")
    a1.axhline(float(th.phase_speed_exact.iloc[0]), color="0.5", lw=0.5)
    a1.set_ylabel("phase speed / $c_0$")
    a2.set_ylabel(r"damping rate $\gamma$ (1/time)")
    a2.set_xlabel("drag coefficient $K$")
    style.figure_legend(fig, (a1, a2), ncol=2)
    return fig


def overdamping(inputs: style.Inputs):
    """|γ_SPH / γ_exact − 1| against h / (c t_s): runs, the linearised SPH operator, the drag-smoothed theory."""
    disp, th = inputs.table("waves_dispersion"), inputs.table("waves_dispersion_theory")
    bar = inputs.metrics()["quality_bar_rel"]
    plt = style.mpl()
    fig, ax = plt.subplots(figsize=(style.TEXT_WIDTH, 3.3))
    for i, lab in enumerate(disp.label.unique()):
        sub = disp[(disp.label == lab) & (disp.K > 0) & disp.stable.astype(bool)].sort_values("h_over_c_ts")
        n, hx = int(sub.n.iloc[0]), float(sub.h_over_dx.iloc[0])
        ax.loglog(sub.h_over_c_ts, np.abs(sub.damping_rel_error), MARKS[i % 4] + "-", color=f"C{i}", ms=4,
                  label=rf"SPH run, {n} per wavelength, $h = {hx:g}\,\Delta x$")
        ax.loglog(sub.h_over_c_ts, np.abs(sub.damping_rel_error_sph_linear), ":", color=f"C{i}", lw=0.8)
        r = np.array(th[f"damping_rate_smoothed_{lab}"]) / np.array(th.damping_rate_exact) - 1.0
        ax.loglog(th[f"h_over_c_ts_{lab}"], np.abs(r), "--", color=f"C{i}", lw=0.6)
    ax.axhline(bar, color="r", lw=0.8, label=f"{100 * bar:g} % bar")
    ax.axvline(1.0, color="0.5", lw=0.8, label=r"$h = c\,t_\mathrm{s}$")
    ax.set_xlabel(r"$h/(c_\mathrm{f}\,t_\mathrm{s})$")
    ax.set_ylabel(r"$|\gamma_\mathrm{SPH}/\gamma_\mathrm{exact} - 1|$")
    ax.set_title("dotted: linearised SPH operator (no time stepping); dashed: drag-smoothed theory")
    ax.legend()
    return fig
