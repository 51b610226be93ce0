"""The benchmark's figure: time per step and its pieces against N (1D and 3D), and the sweep rates:
ours, the gcc -O3 loop, the numpy colour-group sweep and the threaded one (from the table scaling)."""

from __future__ import annotations

from .. import wording
from . import style


def figure(name: str, inputs: style.Inputs):
    frame = inputs.table("scaling")
    m = inputs.metrics()
    plt = style.mpl()
    f = frame[(frame["dim"] == 1) & (frame["order"] == "gas_major")]
    f3 = frame[frame["dim"] == 3]
    n = f["n_per_phase"]
    fig, axes = plt.subplots(1, 2, figsize=(style.TEXT_WIDTH, 3.6))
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
    ax.set_xlabel("particles per phase $N$")
    ax.set_ylabel("seconds per step (median)")
    ax.set_title(f"two-stream lattices, {wording.label_words(f['scheme'].iloc[0])}, {f['sweeps'].iloc[0]} sweeps")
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
    ax.set_xlabel("particles per phase $N$")
    ax.set_ylabel("pair updates per second")
    ax.set_ylim(bottom=0)
    ax.set_title("sweep rate (timings of this machine)")
    style.figure_legend(fig, axes, ncol=3)
    return fig
