"""The figures of the falling dust layer (Figs 4-7 regenerated, the kinematic theories, the gradient) and
of its walls, from the tables the studies ``sedimentation`` and ``sedimentation_walls`` wrote."""

from __future__ import annotations

import numpy as np

from .. import wording
from . import style


def figure(name: str, inputs: style.Inputs):
    draw = {"sedimentation_fig4": lambda: _densities(inputs, "fig4"),
            "sedimentation_fig6": lambda: _densities(inputs, "fig5_6"),
            "sedimentation_fig5": lambda: _velocities(inputs), "sedimentation_fig7": lambda: _close_up(inputs),
            "sedimentation_kynch": lambda: _kynch(inputs), "sedimentation_gradient": lambda: _gradient(inputs),
            "sedimentation_walls": lambda: _walls(inputs, name)}
    if name not in draw:
        raise KeyError(name)
    return draw[name]()


def _frames(inputs: style.Inputs):
    fr = inputs.table("sedimentation_frames")

    def sel(run, frame, phase):
        d = fr[(fr.run == run) & (fr.frame == frame) & (fr.phase == phase)]
        return d.sort_values("x")

    return sel


def _densities(inputs, label):
    """Figs 4 and 6: densities at t = 0.166 and 0.433."""
    sel = _frames(inputs)
    plt = style.mpl()
    fig, ax = plt.subplots()
    g, d = sel("rest", label, "gas"), sel("rest", label, "dust")
    g0, d0 = sel("rest", "0", "gas"), sel("rest", "0", "dust")
    ax.plot(g0.x, g0.rhohat / g0.theta, color="0.6", lw=0.8, ls="--", label="gas, $t = 0$")
    ax.plot(d0.x, d0.rhohat, color="0.6", lw=0.8, ls=":", label="dust, $t = 0$")
    ax.plot(g.x, g.rhohat / g.theta, ".-", ms=3, lw=0.8, label=r"gas $\rho_\mathrm{g}$")
    ax.plot(d.x, d.rhohat, "o-", ms=3, lw=0.8, label=r"dust $\hat\rho_\mathrm{d}$ (continuity)")
    ds = sel("rest_summation", label, "dust")
    ax.plot(ds.x, ds.rhohat, "s-", ms=2, lw=0.6, alpha=0.7, label=r"dust $\hat\rho_\mathrm{d}$ (summation)")
    ax.set_xlabel("$x$ (length)")
    ax.set_ylabel("density (mass/length)")
    ax.set_title(f"Densities at $t = {g.t.iloc[0]:.3f}$ (rest start)")
    ax.legend(loc="lower left")
    return fig


def _velocities(inputs):
    """Fig 5: velocities at 0.433, rest and equilibrium starts; gas (top) and dust (bottom) each on its own
    velocity range (on one axis the gap between them left half the panel blank)."""
    sel = _frames(inputs)
    offset = float(inputs.config["velocity_offset"])
    plt = style.mpl()
    fig, axes = plt.subplots(2, 2, figsize=(style.TEXT_WIDTH, 3.9), sharex=True, sharey="row")
    for col, (run, title) in enumerate((("rest", "rest start (the paper's)"),
                                        ("equilibrium_quasi_static", "equilibrium start"))):
        g, d = sel(run, "fig5_6", "gas"), sel(run, "fig5_6", "dust")
        top, bottom = axes[0][col], axes[1][col]
        top.plot(g.x, g.v + offset, ".-", ms=3, lw=0.8, label=rf"gas $v_\mathrm{{g}} + {offset:g}$")
        top.plot(g.x, g.v_quasi_static + offset, "k--", lw=0.8, label=rf"quasi-static $v_\mathrm{{g}} + {offset:g}$")
        top.axhline(offset, color="0.5", lw=0.5)
        bottom.plot(d.x, d.v + offset, "o", color="C1", ms=3, label=rf"dust $v_\mathrm{{d}} + {offset:g}$")
        bottom.set_xlabel("$x$ (length)")
        top.set_title(f"{title}, $t = {g.t.iloc[0]:.3f}$")
    axes[0][0].set_ylabel(rf"gas $v_\mathrm{{g}} + {offset:g}$ (length/time)")  # one line: two ran past the left edge
    axes[1][0].set_ylabel(rf"dust $v_\mathrm{{d}} + {offset:g}$ (length/time)")
    axes[0][0].legend(loc="lower center")
    axes[1][0].legend(loc="lower right")
    return fig


def _close_up(inputs):
    """Fig 7: close-up of the gas density at 0.161 with the fitted and (7.7) gradients."""
    sel = _frames(inputs)
    runs = inputs.table("sedimentation_runs").set_index("run")
    plt = style.mpl()
    fig, ax = plt.subplots()
    g, d = sel("rest", "fig7", "gas"), sel("rest", "fig7", "dust")
    lo, hi = d.x.min(), d.x.max()
    win = (g.x > lo - 0.15) & (g.x < hi + 0.15)
    ax.plot(g.x[win], (g.rhohat / g.theta)[win], "o", ms=3, label=r"gas $\rho_\mathrm{g}$ (SPH)")
    r = runs.loc["rest"]
    xm = 0.5 * (lo + hi)
    rho_m = float(np.interp(xm, g.x, g.rhohat / g.theta))
    xx = np.linspace(lo, hi, 10)
    ax.plot(xx, rho_m + r.grad_inside_theory * (xx - xm), "k-", lw=1, label=f"(7.7): slope {r.grad_inside_theory:.3f}")
    ax.plot(xx, rho_m + r.grad_inside * (xx - xm), "r--", lw=1, label=f"fit inside: slope {r.grad_inside:.3f}")
    ax.axvspan(lo, hi, color="C1", alpha=0.1, label="dust layer")
    ax.set_xlabel("$x$ (length)")
    ax.set_ylabel(r"gas density $\rho_\mathrm{g}$ (mass/length)")
    ax.set_title(f"Close-up at $t = {g.t.iloc[0]:.3f}$ (outside: fit {r.grad_outside:.3f}, "
                 f"theory {r.grad_outside_theory:.3f})")
    ax.legend(loc="lower left")
    return fig


def _kynch(inputs):
    """Front and rear against time, and the profiles at 0.433, against both kinematic theories."""
    sel = _frames(inputs)
    se, ky, pr = (inputs.table(f"sedimentation_{t}") for t in ("series", "kynch", "profiles"))
    plt = style.mpl()
    fig, axes = plt.subplots(1, 2, figsize=(style.TEXT_WIDTH, 3.7))
    ax = axes[0]
    for run, line in (("rest", "-"), ("rest_summation", "-."), ("equilibrium", ":")):
        s = se[se.run == run]
        ax.plot(s.t_kinematic, s.front, "C0" + line, lw=1.2, label=f"SPH front, {wording.label_words(run)}")
        ax.plot(s.t_kinematic, s.rear, "C3" + line, lw=1.2, label=f"SPH rear, {wording.label_words(run)}")
    ax.plot(ky.t_kinematic, ky.front_constant_dv, "k--", lw=0.8, label=r"constant $\Delta V$ (7.12)")
    ax.plot(ky.t_kinematic, ky.rear_constant_dv, "k--", lw=0.8)
    ax.plot(ky.t_kinematic, ky.front_constant_k, color="0.5", lw=2, alpha=0.6, label="constant $K$")
    ax.plot(ky.t_kinematic, ky.rear_constant_k, color="0.5", lw=2, alpha=0.6)
    ax.set_xlabel(r"kinematic time $t - \tau(1 - e^{-t/\tau})$ (time)")
    ax.set_ylabel("$x$ of the lowest / highest dust particle (length)")
    ax.set_title("Front and rear of the layer")
    ax = axes[1]
    ax.plot(pr.x, pr.constant_dv, "k--", lw=0.8, label=r"constant $\Delta V$ (7.12)")
    ax.plot(pr.x, pr.constant_k, color="0.5", lw=2, alpha=0.6, label="constant $K$ (Godunov)")
    for run, mk in (("rest", "o"), ("rest_summation", "s")):
        d = sel(run, "fig5_6", "dust")
        ax.plot(d.x, d.theta / 0.001, mk, ms=3,
                label=r"SPH $\theta_\mathrm{d}/\hat\theta$, " + wording.label_words(run))
    ax.set_xlim(0.0, 1.0)
    ax.set_xlabel("$x$ (length)")
    ax.set_ylabel(r"$\theta_\mathrm{d}/\hat\theta_\mathrm{d}$")
    ax.set_title(f"Dust fraction at $t = 0.433$ (kinematic time {pr.t_kinematic.iloc[0]:.3f})")
    style.figure_legend(fig, axes, ncol=3)
    return fig


def _gradient(inputs):
    """Gas density gradient inside and outside the layer against (7.7); the legend below the axes
    (inside, it covered the data)."""
    gr = inputs.table("sedimentation_gradient")
    plt = style.mpl()
    fig, ax = plt.subplots(figsize=(style.SINGLE[0], 3.6))
    for run, mk, col in (("rest", "o", "C0"), ("equilibrium_quasi_static", "s", "C1")):
        d = gr[gr.run == run]
        start = f"{wording.label_words(run)} start"  # "equilibrium quasi-static start", not the run's id
        ax.plot(d.x, -d.grad, mk, color=col, ms=3, label=r"SPH $-\mathrm{d}\rho_\mathrm{g}/\mathrm{d}x$, " + start)
        ax.plot(d.x, -d.grad_theory, "-", color=col, lw=1,
                label=r"(7.7): $g(\hat\rho_\mathrm{g} + \hat\rho_\mathrm{d})/c^2$, " + start)
    d = gr[gr.run == "rest"]
    ax.plot(d.x, -d.grad_theory_no_dust, "k:", lw=1, label=r"(7.8): $g\,\rho_\mathrm{g}/c^2$")
    ax.set_xlabel("$x$ (length)")
    ax.set_ylabel(r"$-\mathrm{d}\rho_\mathrm{g}/\mathrm{d}x$ (mass/length²)")
    ax.set_title(f"Gas density gradient at $t = {d.t.iloc[0]:.3f}$")
    style.figure_legend(fig, ax, ncol=1)
    return fig


def _walls(inputs, name):
    """The walls: the largest gas speed of the dust-free atmosphere, each run labelled as its declaration
    labels it (``figures.sedimentation_walls.labels``)."""
    wa = inputs.table("sedimentation_walls")
    labels = inputs.decl["figures"][name].get("labels", {})
    plt = style.mpl()
    fig, ax = plt.subplots()
    for run in wa.run.unique():
        d = wa[wa.run == run]
        ax.semilogy(d.t, np.maximum(d.v_max, 1e-16), label=labels.get(run, run))
    ax.set_xlabel("$t$ (time)")
    ax.set_ylabel(r"max $|v_\mathrm{g}|$ (length/time)")
    ax.set_title("Atmosphere without dust between the walls")
    ax.legend()
    return fig
