"""Table I: one dust particle, and what reproduces each of the paper's columns.

    python -m dustysph.studies.table1 run    --case cases/single_dust.yaml --out results
    python -m dustysph.studies.table1 figure --out results

``run`` reruns the test for K = 0.01, 0.1, 1 with the two-stage scheme (A) and
backward Euler (B) under every combination of the choices the paper leaves
open (gas placement; the time advanced by each sweep), computes the
candidate "exact" solutions, and writes

* results/tables/table1.csv             our Exact, A, B beside the paper's
* results/tables/table1_hypotheses.csv  each candidate's deviation from each paper column
* results/metrics/table1.json           the numbers the report and claims quote.

Our default configuration is the paper's stated one: two sweeps, each of
dt/2 (``drag.sweep_dt = split``), gas on cell centres, gas-major pair order.
"""

from __future__ import annotations

import argparse
import itertools
from pathlib import Path

import numpy as np
import pandas as pd

from . import base

KS = ("0.01", "0.1", "1")
PLACEMENTS = ("cell_centred", "lattice")
SWEEP_DT = ("split", "full")
COLUMNS = {"A": "two_stage", "B": "backward_euler"}
DEFAULT = {"placement": "cell_centred", "sweep_dt": "split"}


def _dev(ours, paper_col):
    """Max and RMS |ours - paper| over the entries the paper prints."""
    p = np.array([np.nan if v is None else v for v in paper_col], dtype=float)
    d = np.abs(np.asarray(ours) - p)[~np.isnan(p)]
    return float(d.max()), float(np.sqrt(np.mean(d**2)))


def implied_rate(paper_table) -> float:
    """Decay rate of the paper's Exact column in units of K/rhohat_d (least squares on log v, K <= 0.1)."""
    num, den = 0.0, 0.0
    for k in ("0.01", "0.1"):
        tau_over_dt = 0.001 / float(k) / 0.003  # tau = rhohat_d/K, dt = 0.003 (section 5)
        for n, v in zip(paper_table["steps"], paper_table["K"][k]["exact"]):
            if v:  # zero entries carry no rate information
                x = n / tau_over_dt
                num += x * -np.log(v)
                den += x * x
    return num / den


def compute(case_path: Path) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    paper = base.paper("drag")["table1"]
    steps = paper["steps"]
    rows, hyp, metrics = [], [], {}
    runs = {}
    for k, placement, sweep_dt, (col, scheme) in itertools.product(KS, PLACEMENTS, SWEEP_DT, COLUMNS.items()):
        case, setup, result = base.run(case_path, {"drag.K": k, "drag.scheme": scheme,
                                                   "layout.gas_placement": placement, "drag.sweep_dt": sweep_dt})
        fom = case.scene.metrics(case, setup, result.frames)
        runs[k, placement, sweep_dt, col] = np.array(fom["v_dust"])
        runs[k, placement, "exact_continuum"] = np.array(fom["exact_continuum"])
        runs[k, placement, "exact_summed"] = np.array(fom["exact_summed"])
        metrics[f"summed_rate_{placement}"] = fom["summed_rate_over_continuum"]
        metrics.setdefault("max_gas_speed", 0.0)
        metrics["max_gas_speed"] = max(metrics["max_gas_speed"], fom["max_gas_speed"])
    for k, placement in itertools.product(KS, PLACEMENTS):
        # The reference: the same moving configuration with each step's frozen drag solved exactly.
        case, setup, result = base.run(case_path, {"drag.K": k, "drag.scheme": "exact",
                                                   "layout.gas_placement": placement})
        runs[k, placement, "exact_stepped"] = np.array(case.scene.metrics(case, setup, result.frames)["v_dust"])

    sel = np.array(steps)
    for k in KS:
        p = paper["K"][k]
        d = DEFAULT
        for i, n in enumerate(steps):
            rows.append({
                "K": float(k), "t/dt": n,
                "paper_exact": p["exact"][i], "paper_A": p["A"][i], "paper_B": p["B"][i],
                "exact_continuum": runs[k, d["placement"], "exact_continuum"][n],
                "exact_sph": runs[k, d["placement"], "exact_stepped"][n],
                "A": runs[k, d["placement"], d["sweep_dt"], "A"][n],
                "B": runs[k, d["placement"], d["sweep_dt"], "B"][n],
            })
        # candidates for each paper column
        for placement in PLACEMENTS:
            for name in ("exact_continuum", "exact_summed", "exact_stepped"):
                mx, rms = _dev(runs[k, placement, name][sel], p["exact"])
                hyp.append({"column": "Exact", "K": float(k), "placement": placement, "sweep_dt": "",
                            "candidate": name, "max_dev": mx, "rms_dev": rms})
            for sweep_dt, col in itertools.product(SWEEP_DT, COLUMNS):
                mx, rms = _dev(runs[k, placement, sweep_dt, col][sel], p[col])
                hyp.append({"column": col, "K": float(k), "placement": placement, "sweep_dt": sweep_dt,
                            "candidate": COLUMNS[col], "max_dev": mx, "rms_dev": rms})
        lam = implied_rate(paper)
        t = np.array(steps) * 0.003
        mx, rms = _dev(np.exp(-lam * float(k) / 0.001 * t), p["exact"])
        hyp.append({"column": "Exact", "K": float(k), "placement": "", "sweep_dt": "",
                    "candidate": "exp(-r K t/rhohat_d), r fitted to the paper's column", "max_dev": mx, "rms_dev": rms})
    table = pd.DataFrame(rows)
    hyps = pd.DataFrame(hyp)

    # Headline numbers.
    def col_dev(ours, paper_name, ks=KS):
        sub = table[table["K"].isin([float(k) for k in ks])]
        d = (sub[ours] - sub[paper_name]).abs().dropna()
        return float(d.max())

    metrics["paper_exact_implied_rate"] = implied_rate(paper)
    # the exact reference against itself: zero, the target of the accuracy claims
    metrics["reference_error"] = col_dev("exact_sph", "exact_sph")
    # leading-order error ratio of BE to two-stage, (4.4)-(4.6), from the amplification factors
    from ..theory.drag import amplification_backward_euler, amplification_exact, amplification_two_stage

    b = 1e-3
    metrics["theory_error_ratio"] = float((amplification_backward_euler(b) - amplification_exact(b))
                                          / (amplification_two_stage(b) - amplification_exact(b)))
    metrics["A_vs_paper_A_max"] = col_dev("A", "paper_A")
    metrics["B_vs_paper_B_max"] = col_dev("B", "paper_B")
    metrics["exact_sph_vs_paper_exact_max"] = col_dev("exact_sph", "paper_exact")
    metrics["exact_continuum_vs_paper_exact_max"] = col_dev("exact_continuum", "paper_exact")
    metrics["A_vs_exact_sph_max"] = col_dev("A", "exact_sph")
    metrics["B_vs_exact_sph_max"] = col_dev("B", "exact_sph")
    metrics["A_vs_exact_sph_max_small_K"] = col_dev("A", "exact_sph", ("0.01", "0.1"))
    metrics["B_vs_exact_sph_max_small_K"] = col_dev("B", "exact_sph", ("0.01", "0.1"))
    metrics["B_over_A_error_ratio"] = metrics["B_vs_exact_sph_max"] / max(metrics["A_vs_exact_sph_max"], 1e-300)
    # paper's own error ratio between its columns, K <= 0.1 (where both are printed non-zero)
    pa = table[table["K"] <= 0.1]
    metrics["paper_B_over_A_error_ratio"] = float((pa["paper_B"] - pa["paper_exact"]).abs().max()
                                                  / (pa["paper_A"] - pa["paper_exact"]).abs().max())
    for col in ("Exact", "A", "B"):
        sub = hyps[hyps["column"] == col].groupby(["candidate", "placement", "sweep_dt"], as_index=False)["rms_dev"]
        agg = sub.apply(lambda s: float(np.sqrt(np.mean(np.square(s))))).sort_values("rms_dev", kind="stable")
        best = agg.iloc[0]
        metrics[f"best_{col}_candidate"] = str(best["candidate"])
        metrics[f"best_{col}_placement"] = str(best["placement"])
        metrics[f"best_{col}_sweep_dt"] = str(best["sweep_dt"])
        metrics[f"best_{col}_rms"] = float(best["rms_dev"])
        for _, r in agg.iterrows():
            key = "_".join(filter(None, [col, str(r["candidate"]).split(",")[0].split(" ")[0], r["placement"],
                                         r["sweep_dt"]]))
            metrics[f"rms_{key}"] = float(r["rms_dev"])
    # B with full dt per sweep, our placement: max deviation from the paper's B
    b_full = np.concatenate([runs[k, "cell_centred", "full", "B"][sel] for k in KS])
    b_paper = np.concatenate([paper["K"][k]["B"] for k in KS])
    ok = np.array([v is not None for v in b_paper])
    metrics["B_full_dt_vs_paper_B_max"] = float(np.abs(b_full[ok] - b_paper[ok].astype(float)).max())
    # The tail at K = 1: the dust velocity stops at the velocity its gas neighbours
    # picked up, a floor set by the dust-to-gas mass ratio.  Which dust mass gives the paper's floor?
    for dust_mass in ("bulk", "intrinsic"):
        case, setup, result = base.run(case_path, {"drag.K": "1", "drag.scheme": "two_stage",
                                                   "scene.dust_mass": dust_mass})
        metrics[f"A_K1_floor_{dust_mass}_mass"] = float(case.scene.metrics(case, setup, result.frames)["v_dust"][5])
    metrics["paper_A_K1_floor"] = paper["K"]["1"]["A"][2]
    metrics["steps"] = steps
    for k in KS:
        for col in ("A", "B", "exact_sph", "exact_continuum"):
            metrics[f"{col}_K{k.replace('.', 'p')}"] = table[table["K"] == float(k)][col].tolist()
    return table, hyps, metrics


def figure(out: Path) -> None:
    plt = base.mpl()
    table = pd.read_csv(out / "tables" / "table1.csv")
    fig, axes = plt.subplots(1, 3, figsize=(base.TEXT_WIDTH, 2.75))
    for ax, (k, sub) in zip(axes, table.groupby("K")):
        n = sub["t/dt"]
        ax.plot(n, sub["exact_sph"], "k-", label="exact (SPH system)")
        ax.plot(n, sub["exact_continuum"], "k:", label="exp(−Kt/ρ̂_d)")
        ax.plot(n, sub["A"], "o-", color="C0", ms=3, label="A two-stage (ours)")
        ax.plot(n, sub["B"], "s-", color="C3", ms=3, label="B backward Euler (ours)")
        ax.plot(n, sub["paper_A"], "x", color="C0", ms=6, label="A (paper)")
        ax.plot(n, sub["paper_B"], "+", color="C3", ms=7, label="B (paper)")
        ax.plot(n, sub["paper_exact"], "*", color="k", ms=5, label="Exact (paper)")
        ax.set_title(f"K = {k:g}")
        ax.set_xlabel("step t/dt (dt = 0.003)")
        if k >= 1:
            # Log scale, limited to the data: the continuum exp(-Kt/ρ̂_d) falls to 1e-20 and
            # leaves the panel. The paper prints 0.000 (below 0.0005) where ours is ~3e-4.
            ours = sub[["exact_sph", "A", "B"]].to_numpy().ravel()
            ax.set_yscale("log")
            ax.set_ylim(0.3 * ours[ours > 0].min(), 2.0 * sub[["exact_sph", "A", "B"]].to_numpy().max())
            for col, colour in (("paper_A", "C0"), ("paper_B", "C3"), ("paper_exact", "k")):
                zero = sub[col] == 0
                ax.plot(n[zero], np.full(zero.sum(), 5e-4), "v", color=colour, mfc="none", ms=4,
                        label="paper 0.000, drawn at 5e-4" if col == "paper_exact" else None)
    axes[0].set_ylabel("dust velocity v_j (v_j(0) = 1)")
    base.figure_legend(fig, axes, ncol=4)
    base.save_figure(fig, out / "figures" / "table1.svg")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m dustysph.studies.table1")
    p.add_argument("action", choices=["run", "figure"])
    p.add_argument("--case", default="cases/single_dust.yaml")
    p.add_argument("--out", default="results", type=Path)
    a = p.parse_args(argv)
    if a.action == "run":
        table, hyps, metrics = compute(Path(a.case))
        base.write_csv(a.out / "tables" / "table1.csv", table)
        base.write_csv(a.out / "tables" / "table1_hypotheses.csv", hyps)
        base.write_json(a.out / "metrics" / "table1.json", metrics)
    else:
        figure(a.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
