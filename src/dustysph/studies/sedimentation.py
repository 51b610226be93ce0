"""The falling dust layer (Monaghan 1997, section 7, Figs 4-7) across its runs, and the kinematic theories.

The runs are the declaration's (``workflow/studies/sedimentation.yaml``): the paper's rest start with
the dust density by continuity or summation, the equilibrium starts, the small-eta and h = 1.5 dp
variants.  Each run's figures of merit are the scene's (``scenes.sedimentation.metrics``: ΔV against
(7.6), the gas velocity against (7.10) and the quasi-static column, the edges against both kinematic
theories, the shape of the layer, the gradient against (7.7), the momentum budget); :func:`measure`
sets them side by side, adds what only the runs together give (the η bias against the terminal
state, the kinematic theories' own numbers, the largest momentum residual) and writes

* results/metrics/sedimentation.json          the numbers the claims and the report quote
* results/tables/sedimentation_runs.csv       one row of numbers per run (sedimentation_summary.csv: a few)
* results/tables/sedimentation_frames.csv     particles at t = 0, 0.161, 0.166, 0.433
* results/tables/sedimentation_series.csv     layer edges, DeltaV and gas velocity against time
* results/tables/sedimentation_kynch.csv      the theories' front and rear against time
* results/tables/sedimentation_profiles.csv   the theories' theta_d(x) at t = 0.433
* results/tables/sedimentation_gradient.csv   local gas density gradient at t = 0.161 against (7.7).

Its figures: ``dustysph.plots.sedimentation``.  Under a robustness variation only the runs
``robustness.runs`` names are present, and only the numbers they determine are measured.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..scenes import sedimentation as scene
from . import base

# One row per run: each column a figure of merit of the scene (by the scene's name where it differs)
# or a key of the run's case.
CASE_COLUMNS = {"start": "scene.start", "dust_density": "dust.density", "eta2": "drag.eta2",
                "h_factor": "kernel.h_factor"}
ROW_KEYS = ("start", "dust_density", "eta2", "h_factor", "delta_v", "delta_v_76", "delta_v_ratio", "delta_v_late",
            "delta_v_76_late", "delta_v_late_ratio", "v_gas_layer", "v_gas_710", "v_gas_quasi_static",
            "v_gas_rms_vs_quasi_static", "v_dust", "v_dust_711", "front", "rear", "front_constant_dv",
            "rear_constant_dv", "front_constant_k", "rear_constant_k", "rms_vs_constant_dv", "rms_vs_constant_k",
            "follows", "thickness_ratio", "front_spread", "rear_spread", "rear_kink", "interior_scatter",
            "rhohat_d_min", "rhohat_d_max", "grad_inside", "grad_inside_theory", "grad_inside_dynamic",
            "grad_outside", "grad_outside_theory", "grad_outside_dynamic", "n_inside", "grad_time",
            "momentum_budget_rel", "wall_reflections", "v_gas_max_run")
SCENE_NAMES = {"delta_v": "delta_v_interior", "delta_v_76": "delta_v_theory_interior",
               "delta_v_76_late": "delta_v_theory_late", "v_gas_710": "v_gas_theory_layer",
               "v_dust": "v_dust_interior", "v_dust_711": "v_dust_theory_interior", "front": "dust_bottom",
               "rear": "dust_top", "rhohat_d_min": "rhohat_dust_min", "rhohat_d_max": "rhohat_dust_max",
               "v_gas_max_run": "v_gas_max_abs_run"}
PER_RUN_DERIVED = ("follows_constant_dv", "follows_constant_k", "moves_as_unit", "rear_kink_clean",
                   "rear_minus_constant_dv", "rear_minus_constant_k")
# The runs whose gradient comparisons the claims and the report quote, and those Fig. 7's profile draws.
GRADIENT_RUNS = ("rest", "equilibrium_quasi_static", "rest_eta_small", "rest_summation")
GRADIENT_DERIVED = ("grad_inside_rel_error", "grad_outside_rel_error", "grad_inside_vs_dynamic",
                    "grad_inside_magnitude", "grad_inside_theory_magnitude", "grad_outside_magnitude",
                    "grad_outside_theory_magnitude")
GRADIENT_PROFILE_RUNS = ("rest", "equilibrium_quasi_static")
LAYER_METRICS = ("eta_bias_sph", "eta_bias_sph_small", "godunov_check_time", "godunov_vs_exact_constant_k_max",
                 "kynch_A", "kynch_constant_dv_fan_width_final", "kynch_delta_v", "kynch_t_interaction_constant_k",
                 "momentum_budget_rel_max", "paper_gradient_inside", "paper_gradient_inside_theory",
                 "paper_gradient_outside", "paper_rear_kink", "relaxation_factor_final", "tau_dust", "times",
                 "equilibrium_delta_v_late_vs_eta_bias", "rest_delta_v_rel_error", "equilibrium_delta_v_late_rel_error",
                 "equilibrium_eta_small_delta_v_late_rel_error", "equilibrium_quasi_static_v_gas_minus_quasi_static",
                 "rest_v_gas_over_710", "equilibrium_v_gas_over_710", "equilibrium_quasi_static_v_gas_over_710")
# The compact table the report shows (the full one is sedimentation_runs.csv).
SUMMARY_COLUMNS = ["run", "delta_v", "delta_v_76", "delta_v_late_ratio", "v_gas_layer", "v_gas_quasi_static",
                   "rear", "rear_constant_dv", "rear_constant_k", "follows", "thickness_ratio", "rear_kink",
                   "grad_inside", "grad_inside_theory"]


def metric_names(decl: dict) -> set[str]:
    """The names results/metrics/sedimentation.json holds (the run names are the declaration's)."""
    runs = list(decl["runs"])
    names = set(LAYER_METRICS) | base.declare("{r}_{k}", r=runs, k=ROW_KEYS + PER_RUN_DERIVED)
    return names | base.declare("{r}_{k}", r=[r for r in GRADIENT_RUNS if r in runs], k=GRADIENT_DERIVED)


def _put(M: dict, name: str, fom: dict, key: str) -> None:
    """One figure of merit of a run as ``<run>_<name>``, with the scene's reason where it is unmeasured."""
    value = fom[SCENE_NAMES.get(key, key)]
    reason = fom.get(SCENE_NAMES.get(key, key) + base.UNMEASURED)
    if reason is not None:
        base.unmeasured(M, name, reason)
    else:
        M[name] = value


def measure(study) -> dict:
    """The layer's metrics from the declaration's runs; its seven tables."""
    cfg = study.config
    t_fig7, t_fig4, t_end = cfg["times"]
    runs = {label: study.runs[label] for label in study.runs}
    for label, run in runs.items():
        if run.diverged:
            reason = f"sedimentation: run {label} diverged: {run.result.reason}"
            if study.variation is None:
                raise RuntimeError(reason)
            out = {}
            for k in metric_names(study.decl):
                base.unmeasured(out, k, f"{reason} (under {study.variation})")
            return out
        if run.case["scene.gradient_time"] != t_fig7:
            raise ValueError(f"{study.decl['path']}: config times[0] = {t_fig7:g} is Fig. 7's snapshot, but run "
                             f"{label} measures the gradient at scene.gradient_time = {run.case['scene.gradient_time']}")
    M, rows, frames_rows, series_rows, grad_rows = {}, [], [], [], []
    first = next(iter(runs))
    case0 = runs[first].case
    tau = scene.stopping_time(case0)
    t_kin, q, _ = scene.kynch_grid(case0, [f.t for f in runs[first].frames])
    kyn = scene.kynch_theories(case0, t_kin, q, float(scene.effective_time(t_end, "rest", tau)))

    for name, run in runs.items():
        fom, case, frames = run.metrics, run.case, run.frames
        r = {"run": name}
        for key in ROW_KEYS:
            r[key] = case[CASE_COLUMNS[key]] if key in CASE_COLUMNS else fom[SCENE_NAMES.get(key, key)]
        rows.append(r)
        for key in ROW_KEYS + PER_RUN_DERIVED:
            if key in CASE_COLUMNS:
                M[f"{name}_{key}"] = case[CASE_COLUMNS[key]]
            else:
                _put(M, f"{name}_{key}", fom, key)
        if name in GRADIENT_RUNS:
            for key in GRADIENT_DERIVED:
                _put(M, f"{name}_{key}", fom, key)
        # tables for the figures: particles at the four times, the sampled series, the gradient profile
        v_qs = np.asarray(fom["v_gas_quasi_static_profile"])
        for label, t in (("0", 0.0), ("fig7", t_fig7), ("fig4", t_fig4), ("fig5_6", t_end)):
            s = min(frames, key=lambda f: abs(f.t - t)).state
            for ph, p in (("gas", s.gas), ("dust", s.dust)):
                frames_rows.append(pd.DataFrame({"run": name, "frame": label, "t": s.t, "phase": ph,
                                                 "x": p.x[:, 0], "v": p.v[:, 0], "rhohat": p.rhohat,
                                                 "theta": p.theta,
                                                 "v_quasi_static": v_qs if (ph == "gas" and label == "fig5_6")
                                                 else np.nan}))
        series_rows += [{"run": name, "t": t, "t_kinematic": tk, "front": lo, "rear": hi, "delta_v": dv,
                         "delta_v_76": dv_th, "v_gas_layer": vg, "v_gas_max": vmax}
                        for t, tk, lo, hi, dv, dv_th, vg, vmax in zip(
                            *(fom[f"series_{k}"] for k in ("t", "t_kinematic", "front", "rear", "delta_v",
                                                            "delta_v_theory", "v_gas_layer", "v_gas_max")))]
        if name in GRADIENT_PROFILE_RUNS:
            grad_rows.append(pd.DataFrame({"run": name, "t": fom["grad_time"], "x": fom["gradient_profile_x"],
                                           "grad": fom["gradient_profile"], "grad_theory": fom["gradient_profile_theory"],
                                           "grad_theory_no_dust": fom["gradient_profile_theory_no_dust"]}))

    # The kinematic theories themselves: their numbers, and Godunov against the analytic constant-K
    # solution before the waves interact (a check of the reference).
    M["kynch_delta_v"] = kyn["delta_v"]
    M["kynch_A"] = kyn["A"]
    M["kynch_t_interaction_constant_k"] = kyn["t_interaction_k"]
    M["kynch_constant_dv_fan_width_final"] = 2.0 * kyn["delta_v"] * case0["dust.theta"] * t_end
    i_chk = int(np.argmin(np.abs(t_kin - 0.9 * kyn["t_interaction_k"])))
    exact_q = scene.mass_quantiles(kyn["edges"], kyn["layer_k"].theta(kyn["x"], t_kin[i_chk]), q)
    M["godunov_vs_exact_constant_k_max"] = float(np.abs(kyn["q_k"][i_chk] - exact_q).max())
    M["godunov_check_time"] = float(t_kin[i_chk])

    # Headline numbers and derived comparisons (those the runs made determine).
    have = set(runs)
    if "rest" in have:
        M["eta_bias_sph"] = runs["rest"].metrics["eta_bias"]
        M["rest_delta_v_rel_error"] = M["rest_delta_v_ratio"] - 1.0
        M["rest_v_gas_over_710"] = M["rest_v_gas_layer"] / M["rest_v_gas_710"]
    if "rest_eta_small" in have:
        M["eta_bias_sph_small"] = runs["rest_eta_small"].metrics["eta_bias"]
    if {"rest", "equilibrium"} <= have:
        M["equilibrium_delta_v_late_vs_eta_bias"] = M["equilibrium_delta_v_late_ratio"] / M["eta_bias_sph"] - 1.0
    if "equilibrium" in have:
        M["equilibrium_delta_v_late_rel_error"] = M["equilibrium_delta_v_late_ratio"] - 1.0
        M["equilibrium_v_gas_over_710"] = M["equilibrium_v_gas_layer"] / M["equilibrium_v_gas_710"]
    if "equilibrium_eta_small" in have:
        M["equilibrium_eta_small_delta_v_late_rel_error"] = M["equilibrium_eta_small_delta_v_late_ratio"] - 1.0
    if "equilibrium_quasi_static" in have:
        M["equilibrium_quasi_static_v_gas_minus_quasi_static"] = (M["equilibrium_quasi_static_v_gas_layer"]
                                                                  - M["equilibrium_quasi_static_v_gas_quasi_static"])
        M["equilibrium_quasi_static_v_gas_over_710"] = (M["equilibrium_quasi_static_v_gas_layer"]
                                                        / M["equilibrium_quasi_static_v_gas_710"])
    M["relaxation_factor_final"] = float(1.0 - np.exp(-t_end / tau))
    paper = base.paper("sedimentation")
    M["paper_gradient_inside"] = paper["fig7"]["gradient_inside"]
    M["paper_gradient_inside_theory"] = paper["fig7"]["gradient_inside_theory"]
    M["paper_gradient_outside"] = paper["fig7"]["gradient_outside"]
    M["paper_rear_kink"] = paper["fig6"]["rear_kink"]
    M["momentum_budget_rel_max"] = max(r["momentum_budget_rel"] for r in rows)
    M["times"] = cfg["times"]
    M["tau_dust"] = tau
    if study.variation is None:  # a variation writes no tables
        _tables(study, rows, frames_rows, series_rows, grad_rows, kyn, t_kin, q, case0["dust.theta"])
    return M


def _tables(study, rows, frames_rows, series_rows, grad_rows, kyn, t_kin, q, th) -> None:
    study.table("sedimentation_runs", pd.DataFrame(rows))
    summary = pd.DataFrame(rows)[SUMMARY_COLUMNS]
    numeric = summary.select_dtypes("number").columns
    summary[numeric] = summary[numeric].apply(lambda col: [float(f"{v:.4g}") for v in col])
    study.table("sedimentation_summary", summary)
    study.table("sedimentation_frames", pd.concat(frames_rows, ignore_index=True))
    study.table("sedimentation_series", pd.DataFrame(series_rows))
    study.table("sedimentation_kynch", pd.DataFrame([
        {"t_kinematic": t, "front_constant_dv": kyn["q_dv"][i, 0], "rear_constant_dv": kyn["q_dv"][i, -1],
         "median_constant_dv": np.interp(0.5, q, kyn["q_dv"][i]), "front_constant_k": kyn["q_k"][i, 0],
         "rear_constant_k": kyn["q_k"][i, -1], "median_constant_k": np.interp(0.5, q, kyn["q_k"][i])}
        for i, t in enumerate(t_kin)]))
    t_prof, th_dv, th_k = kyn["profile"]
    study.table("sedimentation_profiles", pd.DataFrame({"x": kyn["x"], "t_kinematic": t_prof,
                                                        "constant_dv": th_dv / th, "constant_k": th_k / th}))
    study.table("sedimentation_gradient", pd.concat(grad_rows, ignore_index=True))
