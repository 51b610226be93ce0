"""Figures of the performance studies, drawn from their tables (no simulation here).

    python -m dustysph.studies.performance_figures all --out results
    python -m dustysph.studies.performance_figures work_precision --out results
    python -m dustysph.studies.performance_figures stability --out results
    python -m dustysph.studies.performance_figures sweeps --out results
    python -m dustysph.studies.performance_figures scaling --out results
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pandas as pd

from .. import paths
from . import base

STYLE = {"explicit": ("k", "o"), "BE": ("C3", "s"), "two-stage": ("C0", "^"), "exact_be": ("C2", "D"),
         "exact": ("C2", "D"), "exponential": ("C4", "v")}
DASH = {1: ":", 2: "-", 4: "--", 8: "-."}
# the remedies beyond the paper (issue 14) in a label's words: their own colours (the Strang stepper,
# the reconstruction, both), marker "*" with the reconstruction
REMEDY_COLOURS = {"strang": "C5", "reconstruction": "C1", "strang reconstruction": "C6"}


def _style(method: str):
    """(colour, marker, line style, marker face) of a method label "family xN[ words]"; words are an
    order (colour, symmetric: open markers) and the remedies (strang, reconstruction)."""
    family, _, n = method.partition(" x")
    n, _, words = n.partition(" ")
    words = words.split()
    colour, marker = STYLE.get(family, ("C7", "."))
    remedy = " ".join(w for w in ("strang", "reconstruction") if w in words)
    if remedy:
        colour = REMEDY_COLOURS[remedy]
        marker = "*" if "reconstruction" in words else marker
    face = "none" if ("colour" in words or "symmetric" in words) else colour  # other orders: open markers
    return colour, marker, DASH.get(int(n) if n.isdigit() else 1, "-"), face


def _work_precision_axes(axes, frame, err_col, x_cols, x_labels):
    for method, g in frame.groupby("method", sort=False):
        g = g[~g["diverged"] & np.isfinite(g[err_col]) & (g[err_col] > 0)]
        if g.empty:
            continue
        colour, marker, dash, face = _style(method)
        for ax, x in zip(axes, x_cols):
            ax.loglog(g[x], g[err_col], dash, color=colour, marker=marker, mfc=face, ms=3.5, lw=1.1, label=method)
    for ax, lab in zip(axes, x_labels):
        ax.set_xlabel(lab)
        for tol in (1e-2, 1e-4):
            ax.axhline(tol, color="0.6", lw=0.7, ls=":")


def work_precision(out: Path) -> None:
    plt = base.mpl()
    frame = pd.read_csv(paths.table_file("work_precision", out))
    for scene, f in frame.groupby("scene", sort=False):
        fig, axes = plt.subplots(1, 2, figsize=(base.TEXT_WIDTH, 3.3), sharey=True)
        _work_precision_axes(axes, f, "error", ["seconds", "pair_updates"],
                             ["whole drag steps to t_end, one core [s]", "pair updates to t_end"])
        axes[0].set_ylabel("max error / initial velocity spread")
        n_div = int(f["diverged"].sum())
        axes[0].set_title(f"{scene}: error against time" + (f" ({n_div} diverged runs not shown)" if n_div else ""))
        axes[1].set_title("against pair updates (open: colour or symmetric order)", loc="right")
        base.figure_legend(fig, axes[1], ncol=5)  # not over the data
        base.save_figure(fig, paths.figure_file(f"work_precision_{scene}", out))

    # time-stepping against pair-splitting error
    scenes = list(dict.fromkeys(frame["scene"]))
    fig, axes = plt.subplots(1, len(scenes), figsize=(base.TEXT_WIDTH, 3.3), sharey=True)
    for ax, scene in zip(np.atleast_1d(axes), scenes):
        f = frame[(frame["scene"] == scene) & frame["method"].isin(["BE x2", "two-stage x2"])]
        for method, g in f.groupby("method", sort=False):
            colour, marker, _, _ = _style(method)
            ax.loglog(g["dt"], g["error_time"], "-", color=colour, marker=marker, ms=3.5, label=f"{method}: time-stepping")
            ax.loglog(g["dt"], g["error_split"], "--", color=colour, marker=marker, ms=3.5, mfc="none",
                      label=f"{method}: pair splitting")
        dt = np.array([f["dt"].min(), f["dt"].max()])
        ax.loglog(dt, 0.3 * f["error_split"].max() * dt / dt.max(), "k:", lw=0.8, label="slope 1")
        ax.set_title(scene)
        ax.set_xlabel("dt")
    np.atleast_1d(axes)[0].set_ylabel("max error / initial velocity spread")
    base.figure_legend(fig, np.atleast_1d(axes)[0], ncol=3)
    base.save_figure(fig, paths.figure_file("work_precision_split", out))

    wave_path = paths.table_file("work_precision_wave", out)
    if wave_path.exists():
        w = pd.read_csv(wave_path)
        fig, axes = plt.subplots(1, 2, figsize=(base.TEXT_WIDTH, 3.3), sharey=True)
        _work_precision_axes(axes, w, "error_dt", ["seconds", "pair_updates"],
                             ["time to t_end, single core [s]", "drag pair updates to t_end"])
        for method, g in w.groupby("method", sort=False):
            g = g[~g["diverged"]]
            colour, marker, dash, _ = _style(method)
            axes[0].loglog(g["seconds"], g["error"], dash, color=colour, lw=0.6, alpha=0.4)
        axes[0].set_ylabel("max velocity error / wave amplitude")
        axes[0].set_title(f"{w['scene'].iloc[0]}: against a fine-dt run (faint: against linear theory)")
        axes[1].set_title("error against drag pair updates")
        base.figure_legend(fig, axes[1], ncol=3)  # not over the data
        base.save_figure(fig, paths.figure_file(f"work_precision_{w['scene'].iloc[0]}", out))


def stability(out: Path) -> None:
    plt = base.mpl()
    amp = pd.read_csv(paths.table_file("stability_two_stage_one_pair", out))
    osc = pd.read_csv(paths.table_file("stability_two_stage_oscillation", out))
    fig, axes = plt.subplots(1, 2, figsize=(base.TEXT_WIDTH, 3.0))
    b = np.linspace(0.0, amp["b"].max(), 400)
    ax = axes[0]
    ax.plot(b, (1 - 0.4 * b) / (1 + 0.3 * b) ** 2, "C0-", lw=1, label="(4.4) two-stage")
    ax.plot(b, 1 / (1 + b), "C3-", lw=1, label="(4.6) backward Euler")
    ax.plot(b, np.exp(-b), "k:", lw=1, label="exact exp(-b)")
    for scheme, colour, marker in (("two_stage", "C0", "^"), ("backward_euler", "C3", "s")):
        g = amp[amp["scheme"] == scheme]
        ax.plot(g["b"], g["ratio"], marker, color=colour, ms=5, mfc="none", label=f"run: {scheme.replace('_', ' ')}")
    ax.axhline(0, color="0.5", lw=0.7)
    ax.axvline(2.5, color="0.5", lw=0.7, ls="--")
    ax.set_xscale("log")
    ax.set_xlabel("b = dt (m_a + m_j) s_aj r² (one pair)")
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
    ax.set_title("b = 4: the sign flips every step")  # the longer title ran past the right edge
    ax.legend(loc="lower left")
    base.save_figure(fig, paths.figure_file("stability_two_stage", out))

    bis = pd.read_csv(paths.table_file("stability_explicit_bisection", out))
    m = json.loads((paths.metrics_file("stability", out)).read_text())
    fig, ax = plt.subplots(figsize=(base.TEXT_WIDTH, 2.6))
    cases = list(dict.fromkeys(bis["case"]))
    for k, case in enumerate(cases):
        g = bis[bis["case"] == case]
        x = g["dt_lambda_max"] / 2.0
        ok = ~g["diverged"].astype(bool)
        ax.plot(x[ok], np.full(ok.sum(), k), "o", color="C2", mfc="none", ms=6, label="stable run" if k == 0 else None)
        ax.plot(x[~ok], np.full((~ok).sum(), k), "x", color="C3", ms=6, label="diverged run" if k == 0 else None)
        if case.startswith("two_streams"):  # the paper's rule dt < 0.5/K is stated for the two streams
            ax.plot(m[f"{case}_paper_over_theory"], k, "k|", ms=16, mew=2,
                    label="the paper's 0.5/K" if k == len(cases) - 1 else None)
    ax.axvline(1.0, color="k", lw=0.8, ls="--", label="exact limit 2/λ_max")
    ax.set_yticks(range(len(cases)), cases)
    ax.set_xlim(0.4, 1.6)
    ax.set_xlabel("dt / (2/λ_max), λ_max the largest eigenvalue of the SPH drag matrix")
    ax.set_title("explicit Euler: bisection on dt in real runs (positions moving)")
    ax.legend(loc="upper left")
    base.save_figure(fig, paths.figure_file("stability_explicit", out))


def sweeps(out: Path) -> None:
    plt = base.mpl()
    f = pd.read_csv(paths.table_file("sweeps_infinite_drag", out))
    m = json.loads((paths.metrics_file("sweeps", out)).read_text())
    couplings = list(dict.fromkeys(f["coupling"]))
    fig, axes = plt.subplots(1, len(couplings), figsize=(base.TEXT_WIDTH, 3.1), sharey=True)
    floor = 1e-13
    for ax, c in zip(np.atleast_1d(axes), couplings):
        g = f[f["coupling"] == c]
        for k, (order, go) in enumerate(g.groupby("order", sort=False)):
            med = go.groupby("sweeps")["residual_middle"].median().clip(lower=floor)
            ax.semilogy(med.index, med.values, "o-", color=f"C{k}", ms=4, label=order)
            if order == "random":
                lo = go.groupby("sweeps")["residual_middle"].min().clip(lower=floor)
                hi = go.groupby("sweeps")["residual_middle"].max().clip(lower=floor)
                ax.fill_between(med.index, lo.values, hi.values, color=f"C{k}", alpha=0.2)
        n = np.array(sorted(g["sweeps"].unique()))
        if c == "nearest":
            ax.semilogy(n, abs(m["nn_theory_factor_one_sweep"]) ** n, "k:", lw=1.2, label="theory, gas-major: 3⁻ⁿ")
        ax.axhline(0.1, color="0.5", lw=0.7, ls="--")
        ax.set_title(f"{c}: {m[f'{c}_pairs_per_particle']:.0f} pairs per particle")
        ax.set_xlabel("sweeps n")
    # one line (two ran past the left edge): Δv_n after n sweeps over Δv_0 before, at infinite drag
    np.atleast_1d(axes)[0].set_ylabel("|Δv_n| / |Δv_0| at infinite drag")
    base.figure_legend(fig, np.atleast_1d(axes)[0], ncol=6)
    base.save_figure(fig, paths.figure_file("sweeps_orders", out))


def scaling(out: Path) -> None:
    plt = base.mpl()
    frame = pd.read_csv(paths.table_file("scaling", out))
    m = json.loads((paths.metrics_file("performance", out)).read_text())
    f = frame[(frame["dim"] == 1) & (frame["order"] == "gas_major")]
    f3 = frame[frame["dim"] == 3]
    n = f["n_per_phase"]
    fig, axes = plt.subplots(1, 2, figsize=(base.TEXT_WIDTH, 3.6))
    ax = axes[0]
    ax.loglog(n, f["seconds_per_step_median"], "ko-", label=f"1D whole step (slope {m['slope_seconds_per_step']:.3f})")
    ax.loglog(n, f["sweeps_seconds_median"], "C0^-", label=f"1D sweeps (slope {m['slope_sweeps']:.3f})")
    ax.loglog(n, f["pair_finding_seconds_median"], "C1s--", label="1D pair finding")
    ax.loglog(n, f["coefficients_seconds"], "C4d--", label="1D coefficients (3.3)")
    if "reference_c_seconds" in f and f["reference_c_seconds"].notna().all():
        ax.loglog(n, f["reference_c_seconds"], "C3x:", label="1D C reference sweeps (gcc -O3)")
    if not f3.empty:
        slope3 = m.get("slope_seconds_per_step_3d")
        ax.loglog(f3["n_per_phase"], f3["seconds_per_step_median"], "ko-", mfc="none",
                  label="3D whole step" + (f" (slope {slope3:.3f})" if slope3 is not None else ""))
        ax.loglog(f3["n_per_phase"], f3["sweeps_seconds_median"], "C0^-", mfc="none", label="3D sweeps")
        ax.loglog(f3["n_per_phase"], f3["pair_finding_seconds_median"], "C1s--", mfc="none", label="3D pair finding")
    ax.loglog(n, f["seconds_per_step_median"].iloc[-1] * n / n.iloc[-1], color="0.6", lw=0.8, ls=":", label="slope 1")
    ax.set_xlabel("particles per phase N")
    ax.set_ylabel("seconds per step (median)")
    ax.set_title(f"two-stream lattices, {f['scheme'].iloc[0].replace('_', '-')}, {f['sweeps'].iloc[0]} sweeps")
    ax = axes[1]
    ax.semilogx(n, f["pair_updates_per_s"], "C0^-", label="1D ours (numba, sequential)")
    if "reference_c_pair_updates_per_s" in f and f["reference_c_pair_updates_per_s"].notna().all():
        ax.semilogx(n, f["reference_c_pair_updates_per_s"], "C3x:", label="1D C loop, gcc -O3, one core")
    if "coloured_pair_updates_per_s" in f:
        g = f[f["coloured_pair_updates_per_s"].notna()]
        ax.semilogx(g["n_per_phase"], g["coloured_pair_updates_per_s"], "C2o--", label="1D numpy, colour groups")
    if m.get("thread_speedup") is not None:
        c = frame[frame["order"] == "colour"].iloc[-1]
        updates = c["sweeps"] * c["n_pairs"]
        ax.semilogx([c["n_per_phase"]], [updates / c["sweeps_seconds_one_thread_median"]], "C5v", ms=5,
                    label="1D numba, colour groups, 1 thread")
        ax.semilogx([c["n_per_phase"]], [updates / c["sweeps_seconds_median"]], "C5^", ms=5,
                    label=f"1D numba, colour groups, {int(c['threads'])} threads")
    if not f3.empty:
        ax.semilogx(f3["n_per_phase"], f3["pair_updates_per_s"], "C0^-", mfc="none", label="3D ours (numba, sequential)")
    ax.set_xlabel("particles per phase N")
    ax.set_ylabel("pair updates per second")
    ax.set_ylim(bottom=0)
    ax.set_title("sweep rate (timings of this machine)")
    base.figure_legend(fig, axes, ncol=3)
    base.save_figure(fig, paths.figure_file("scaling", out))


FIGURES = {"work_precision": work_precision, "stability": stability, "sweeps": sweeps, "scaling": scaling}


def all_figures(out: Path) -> None:
    for draw in FIGURES.values():
        draw(out)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m dustysph.studies.performance_figures")
    p.add_argument("what", choices=["all", *sorted(FIGURES)])
    p.add_argument("--out", default="results")
    a = p.parse_args(argv)
    return base.study_main(f"performance_figures_{a.what}", Path(a.out),
                           lambda: (all_figures if a.what == "all" else FIGURES[a.what])(Path(a.out)))


if __name__ == "__main__":
    raise SystemExit(main())
