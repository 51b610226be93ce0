"""Table I: one dust particle, and what reproduces each of the paper's columns.

The runs are the declaration's (``workflow/studies/table1.yaml``): for K = 0.01, 0.1, 1 the
two-stage scheme (A) and backward Euler (B) under every combination of the choices the paper leaves
open (gas placement; the time advanced by each sweep), the reference (each step's frozen drag solved
exactly on the same moving configuration), the counterfactuals the claims name (eta = 0; each sweep
advancing the full dt; the intrinsic dust mass), and the centre-of-mass limit (3.10) on one gas-dust
pair.  :func:`measure` computes the candidate "exact" solutions, scores each of the paper's columns
over all of its printed entries, and writes

* results/tables/table1.csv             our Exact, A, B beside the paper's
* results/tables/table1_hypotheses.csv  each candidate's deviation from each paper column
* results/metrics/table1.json           the numbers the report and claims quote.

Our default configuration is the paper's stated one: two sweeps, each of dt/2
(``drag.sweep_dt = split``), gas on cell centres, gas-major pair order.  Values are compared at the
paper's times t = n 0.003, whatever dt a run uses (the robustness reruns halve it).  Under a
robustness variation only the stated gas placement is rerun (``robustness.runs``): the metrics of
the on-lattice runs are then unmeasured.
"""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd

from ..case import CaseError
from . import base

KS = ("0.01", "0.1", "1")
PLACEMENTS = ("cell_centred", "lattice")
SWEEP_DT = ("split", "full")
COLUMNS = {"A": "two_stage", "B": "backward_euler"}
DEFAULT = {"placement": "cell_centred", "sweep_dt": "split"}
PAPER_DT = 0.003  # Table I's time step: entries are at t = n PAPER_DT
EXACT_CANDIDATES = ("exact_continuum", "exact_summed", "exact_stepped")
COUNTERFACTUALS = ("A_eta0", "A_intrinsic", "B_full_eta0")


def ktag(k: str) -> str:
    return "K" + k.replace(".", "p")


def metric_names(decl: dict | None = None, placements=PLACEMENTS) -> set[str]:
    """The names this module writes (Table I is the paper's table: nothing depends on the config)."""
    names = base.declare("summed_rate_{p}", p=placements)
    names |= base.declare("{c}_{k}", c=("A", "B", "exact_sph", "exact_continuum", "A_eta0", "B_full",
                                         "A_intrinsic", "B_full_eta0"), k=[ktag(k) for k in KS])
    names |= base.declare("rms_Exact_{c}_{p}", c=EXACT_CANDIDATES, p=placements)
    names |= base.declare("rms_{col}_{s}_{p}_{d}", col=("A",), s=("two_stage",), p=placements, d=SWEEP_DT)
    names |= base.declare("rms_{col}_{s}_{p}_{d}", col=("B",), s=("backward_euler",), p=placements, d=SWEEP_DT)
    names |= base.declare("best_{col}_{f}", col=("Exact", "A", "B"), f=("candidate", "placement", "sweep_dt", "rms"))
    names |= base.declare("column_{col}_{f}", col=("Exact", "A", "B", "A_eta0", "B_full"),
                          f=("max_dev", "max_dev_where", "rms_dev"))
    names |= {
        "rms_Exact_fitted_rate", "max_gas_speed", "summed_rate_max_over_offsets", "paper_exact_implied_rate", "theory_error_ratio",
        "theory_error_ratio_K0p01", "error_ratio_K0p01", "error_ratio_K0p1", "theory_error_ratio_K0p1",
        "A_vs_paper_A_max", "B_vs_paper_B_max", "exact_sph_vs_paper_exact_max", "exact_continuum_vs_paper_exact_max",
        "A_vs_exact_sph_max", "B_vs_exact_sph_max", "A_vs_exact_sph_max_small_K", "B_vs_exact_sph_max_small_K",
        "B_over_A_error_ratio", "paper_B_over_A_error_ratio", "B_full_dt_vs_paper_B_max",
        "A_K1_floor_bulk_mass", "A_K1_floor_intrinsic_mass", "paper_A_K1_floor", "paper_A_K0p1_t15", "steps",
        "B_K1_rel_error_step1", "B_full_K1_rel_error_step1", "paper_B_K1_rel_error_step1",
        "cm_limit_rel_dev_backward_euler", "cm_limit_rel_dev_two_stage", "cm_limit_rel_dev_max",
    }
    return names


def _dev(ours, paper_col):
    """Max and RMS |ours - paper| over the entries the paper prints."""
    p = np.array([np.nan if v is None else v for v in paper_col], dtype=float)
    d = np.abs(np.asarray(ours) - p)[~np.isnan(p)]
    return float(d.max()), float(np.sqrt(np.mean(d**2)))


def implied_rate(paper_table) -> float:
    """Decay rate of the paper's Exact column in units of K/rhohat_d (least squares on log v, K <= 0.1)."""
    num, den = 0.0, 0.0
    for k in ("0.01", "0.1"):
        tau_over_dt = 0.001 / float(k) / PAPER_DT  # tau = rhohat_d/K, dt = 0.003 (section 5)
        for n, v in zip(paper_table["steps"], paper_table["K"][k]["exact"]):
            if v:  # zero entries carry no rate information
                x = n / tau_over_dt
                num += x * -np.log(v)
                den += x * x
    return num / den


def _at_paper_times(fom, key, case, steps) -> np.ndarray:
    """The values of ``fom[key]`` at t = n PAPER_DT for n in ``steps`` (frames are written every step)."""
    per = PAPER_DT / case["time.dt"]
    idx = [int(round(n * per)) for n in steps]
    if any(abs(i - n * per) > 1e-9 for i, n in zip(idx, steps)):
        raise ValueError(f"table1: dt = {case['time.dt']} does not divide the paper's step {PAPER_DT}")
    return np.array(fom[key])[idx]


def score_column(table: pd.DataFrame, ours: str, paper_col: str) -> dict:
    """Largest and rms |ours - paper| over every printed entry of a column, and where the largest is."""
    d = (table[ours] - table[paper_col]).abs()
    ok = table[paper_col].notna()
    if d[ok].isna().any():
        return {"max_dev": float("nan"), "rms_dev": float("nan"), "max_dev_where": None}
    i = d[ok].idxmax()
    return {"max_dev": float(d[ok].max()), "rms_dev": float(np.sqrt(np.mean(d[ok] ** 2))),
            # in the report's maths markup (dustysph.mathtext), as its texts write K and t/dt
            "max_dev_where": f"$K = {table.loc[i, 'K']:g}$, $t/\\mathrm{{d}}t = {int(table.loc[i, 't/dt'])}$"}


def measure(study) -> dict:
    """The Table I metrics from the declaration's runs; the tables ``table1`` and ``table1_hypotheses``."""
    table, hyps, metrics = compute(study.runs)
    study.table("table1", table)
    study.table("table1_hypotheses", hyps)
    return metrics


def compute(runs_by_label) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """Every Table I quantity from the runs (``engine.Runs``: label -> run).  The placements measured
    are those whose runs are all present (the stated one first: the default of every other choice)."""
    paper = base.paper("drag")["table1"]
    steps = paper["steps"]
    placements = [p for p in PLACEMENTS if all(f"{c}_{ktag(k)}_{p}_{d}" in runs_by_label
                                               for c in COLUMNS for k in KS for d in SWEEP_DT)]
    hyp, rows, metrics = [], [], {}
    runs = {}

    for k, placement, sweep_dt, col in itertools.product(KS, placements, SWEEP_DT, COLUMNS):
        run = runs_by_label[f"{col}_{ktag(k)}_{placement}_{sweep_dt}"]
        case, fom = run.case, run.metrics
        runs[k, placement, sweep_dt, col] = _at_paper_times(fom, "v_dust", case, steps)
        runs[k, placement, "exact_continuum"] = _at_paper_times(fom, "exact_continuum", case, steps)
        runs[k, placement, "exact_summed"] = _at_paper_times(fom, "exact_summed", case, steps)
        metrics[f"summed_rate_{placement}"] = fom["summed_rate_over_continuum"]
        if (k, placement, sweep_dt, col) == (KS[0], "cell_centred", "split", "A"):
            metrics["summed_rate_max_over_offsets"] = summed_rate_max_over_offsets(case, run.setup)
        metrics["max_gas_speed"] = max(metrics.get("max_gas_speed", 0.0), fom["max_gas_speed"])
    for k, placement in itertools.product(KS, placements):
        # The reference: the same moving configuration with each step's frozen drag solved exactly.
        run = runs_by_label[f"exact_{ktag(k)}_{placement}"]
        runs[k, placement, "exact_stepped"] = _at_paper_times(run.metrics, "v_dust", run.case, steps)
    # The counterfactuals the claims name, each one choice away from the stated configuration.
    failed = {}
    for k in KS:
        for name in COUNTERFACTUALS:
            label = f"{name}_{ktag(k)}"
            try:
                run = runs_by_label[label] if label in runs_by_label else None
            except CaseError as e:  # eta = 0 with a gas particle on the dust particle: (3.3) is 0/0 for that pair
                failed[name] = f"this counterfactual cannot run here: {e}"
                runs[k, name] = np.full(len(steps), np.nan)
                continue
            if run is None:
                failed[name] = "this counterfactual is not rerun here"
                runs[k, name] = np.full(len(steps), np.nan)
            else:
                runs[k, name] = _at_paper_times(run.metrics, "v_dust", run.case, steps)

    d = DEFAULT
    for k in KS:
        p = paper["K"][k]
        for i, n in enumerate(steps):
            rows.append({
                "K": float(k), "t/dt": n,
                "paper_exact": p["exact"][i], "paper_A": p["A"][i], "paper_B": p["B"][i],
                "exact_continuum": runs[k, d["placement"], "exact_continuum"][i],
                "exact_sph": runs[k, d["placement"], "exact_stepped"][i],
                "A": runs[k, d["placement"], d["sweep_dt"], "A"][i],
                "B": runs[k, d["placement"], d["sweep_dt"], "B"][i],
            })
        # candidates for each paper column
        for placement in placements:
            for name in EXACT_CANDIDATES:
                mx, rms = _dev(runs[k, placement, name], p["exact"])
                hyp.append({"column": "Exact", "K": float(k), "placement": placement, "sweep_dt": "",
                            "candidate": name, "max_dev": mx, "rms_dev": rms})
            for sweep_dt, col in itertools.product(SWEEP_DT, COLUMNS):
                mx, rms = _dev(runs[k, placement, sweep_dt, col], p[col])
                hyp.append({"column": col, "K": float(k), "placement": placement, "sweep_dt": sweep_dt,
                            "candidate": COLUMNS[col], "max_dev": mx, "rms_dev": rms})
        lam = implied_rate(paper)
        t = np.array(steps) * PAPER_DT
        mx, rms = _dev(np.exp(-lam * float(k) / 0.001 * t), p["exact"])
        hyp.append({"column": "Exact", "K": float(k), "placement": "", "sweep_dt": "",
                    "candidate": "fitted_rate", "max_dev": mx, "rms_dev": rms})
    table = pd.DataFrame(rows)
    hyps = pd.DataFrame(hyp)
    for name in ("A_eta0", "B_full"):
        table[name] = np.concatenate([runs[k, name] if name == "A_eta0" else runs[k, "cell_centred", "full", "B"]
                                      for k in KS])

    def col_dev(ours, paper_name, ks=KS):
        sub = table[table["K"].isin([float(k) for k in ks])]
        return float((sub[ours] - sub[paper_name]).abs().dropna().max())

    metrics["paper_exact_implied_rate"] = implied_rate(paper)
    # error ratio of BE to two-stage, (4.4)-(4.6): per step, two sweeps of b/2 each, against the exact decay
    from ..theory.drag import amplification_backward_euler, amplification_exact, amplification_two_stage

    def theory_ratio(b):
        return float((amplification_backward_euler(b / 2) ** 2 - amplification_exact(b))
                     / (amplification_two_stage(b / 2) ** 2 - amplification_exact(b)))

    metrics["theory_error_ratio"] = theory_ratio(1e-3)  # the b -> 0 limit: 50
    for k in ("0.01", "0.1"):
        b = float(k) * PAPER_DT / 0.001  # b = K dt / rhohat_d
        metrics[f"theory_error_ratio_{ktag(k)}"] = theory_ratio(b)
        metrics[f"error_ratio_{ktag(k)}"] = col_dev("B", "exact_sph", (k,)) / col_dev("A", "exact_sph", (k,))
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
    # Table I as a whole: each column scored over every printed entry
    for col, ours in (("Exact", "exact_continuum"), ("A", "A"), ("B", "B"), ("A_eta0", "A_eta0"), ("B_full", "B_full")):
        paper_col = {"Exact": "paper_exact", "A_eta0": "paper_A", "B_full": "paper_B"}.get(col, f"paper_{col}")
        for key, value in score_column(table, ours, paper_col).items():
            metrics[f"column_{col}_{key}"] = value
    for col in ("Exact", "A", "B"):
        sub = hyps[hyps["column"] == col].groupby(["candidate", "placement", "sweep_dt"], as_index=False)["rms_dev"]
        agg = sub.apply(lambda s: float(np.sqrt(np.mean(np.square(s))))).sort_values("rms_dev", kind="stable")
        best = agg.iloc[0]
        metrics[f"best_{col}_candidate"] = str(best["candidate"])
        metrics[f"best_{col}_placement"] = str(best["placement"])
        metrics[f"best_{col}_sweep_dt"] = str(best["sweep_dt"])
        metrics[f"best_{col}_rms"] = float(best["rms_dev"])
        for _, r in agg.iterrows():
            key = "_".join(filter(None, [col, str(r["candidate"]), r["placement"], r["sweep_dt"]]))
            metrics[f"rms_{key}"] = float(r["rms_dev"])
    metrics["B_full_dt_vs_paper_B_max"] = metrics["column_B_full_max_dev"]
    # The tail at K = 1: the dust velocity stops at the velocity its gas neighbours picked up, a floor
    # set by the dust-to-gas mass ratio; the last printed entry (t/dt = 5) is the floor.
    metrics["A_K1_floor_bulk_mass"] = float(runs["1", "cell_centred", "split", "A"][2])
    metrics["A_K1_floor_intrinsic_mass"] = float(runs["1", "A_intrinsic"][2])
    metrics["paper_A_K1_floor"] = paper["K"]["1"]["A"][2]
    metrics["paper_A_K0p1_t15"] = paper["K"]["0.1"]["A"][4]
    # "for K = 1.0 ... the BE results are seriously in error": relative error at t/dt = 1
    ex1 = runs["1", "cell_centred", "exact_stepped"][0]
    metrics["B_K1_rel_error_step1"] = abs(runs["1", "cell_centred", "split", "B"][0] / ex1 - 1.0)
    metrics["B_full_K1_rel_error_step1"] = abs(runs["1", "cell_centred", "full", "B"][0] / ex1 - 1.0)
    metrics["paper_B_K1_rel_error_step1"] = abs(paper["K"]["1"]["B"][0] / paper["K"]["1"]["exact"][0] - 1.0)
    metrics["steps"] = steps
    for k in KS:
        sub = table[table["K"] == float(k)]
        for col in ("A", "B", "exact_sph", "exact_continuum"):
            metrics[f"{col}_{ktag(k)}"] = sub[col].tolist()
        metrics[f"B_full_{ktag(k)}"] = runs[k, "cell_centred", "full", "B"].tolist()
        for name in ("A_eta0", "A_intrinsic", "B_full_eta0"):
            metrics[f"{name}_{ktag(k)}"] = runs[k, name].tolist()
    metrics.update(centre_of_mass_limit(runs_by_label))
    for name, reason in failed.items():
        for key in [key for key in metrics if key.startswith((f"{name}_K", f"column_{name}_"))]:
            base.unmeasured(metrics, key, reason)
    return table, hyps, metrics


def summed_rate_max_over_offsets(case, setup, samples: int = 2001) -> float:
    """The largest SPH-summed drag rate (over K/rhohat_d) of the dust particle at any offset from the gas lattice."""
    from ..theory.drag import summed_drag_rate

    gas, dust = setup.state.gas, setup.state.dust
    x = gas.x[:, 0]
    i = int(np.argmin(np.abs(x - dust.x[0, 0])))
    K, rh_d = case["drag.K"], dust.rhohat[0]
    rates = [summed_drag_rate(p, x, gas.m, gas.rhohat, rh_d, K, setup.model.h, 1, case["drag.eta2"])
             for p in np.linspace(x[i], x[i + 1], samples)]
    return float(max(rates) * rh_d / K)


def centre_of_mass_limit(runs) -> dict:
    """(3.10): one gas-dust pair at K = 1e16, one sweep: both particles at the pair's centre-of-mass velocity.

    Deviation of each particle from v_cm, over the initial relative velocity, largest of the two.
    """
    out = {}
    for scheme in COLUMNS.values():
        result = runs[f"cm_{scheme}"].result
        s0, s1 = result.frames[0].state, result.frames[-1].state
        a = int(np.argmin(np.abs(s0.gas.x[:, 0] - s0.dust.x[0, 0])))  # the one gas neighbour
        m_a, m_j = s0.gas.m[a], s0.dust.m[0]
        v_cm = (m_a * s0.gas.v[a, 0] + m_j * s0.dust.v[0, 0]) / (m_a + m_j)
        dv0 = abs(s0.gas.v[a, 0] - s0.dust.v[0, 0])
        out[f"cm_limit_rel_dev_{scheme}"] = float(max(abs(s1.gas.v[a, 0] - v_cm), abs(s1.dust.v[0, 0] - v_cm)) / dv0)
    out["cm_limit_rel_dev_max"] = max(out.values())
    return out
