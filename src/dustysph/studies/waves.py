"""Waves in a dusty gas: Monaghan (1997), section 7, Fig. 3, and the finite-drag dispersion.

    python -m dustysph.studies.waves pulse      --config workflow/config/waves.yaml --out results
    python -m dustysph.studies.waves dispersion --config workflow/config/waves.yaml --out results
    python -m dustysph.studies.waves figures    --out results

``pulse`` runs the Gaussian pulse of Fig. 3 (``cases/waves.yaml``) with the
parameters the paper states and with those that make its numbers consistent,
over h/dx and over the box length (which sets h / (c t_s)), and measures each
pulse speed (``scenes.waves.pulse_track``) beside three references measured
the same way: the exact linear solution of the continuum at the case's K
(``scenes.waves.linear_pulse``), the linearised SPH equations on the same
lattice (``studies.waves_linear``), and the limits (7.1), (7.2).  Writes
results/metrics/waves.json, results/tables/waves_pulse.csv and the Fig. 3
profiles results/tables/waves_fig3.csv.

``dispersion`` runs the periodic dusty wave (``cases/dustywave.yaml``) for
every K of the configuration at each resolution, and writes the measured
phase speed and damping rate beside the exact roots of the cubic, the
linearised SPH operator and the drag-smoothed continuum
(results/metrics/waves_dispersion.json, results/tables/waves_dispersion.csv,
results/tables/waves_dispersion_theory.csv).

``figures`` draws results/figures/waves_fig3.svg, waves_pulse_speed.svg,
waves_dispersion.svg and waves_overdamping.svg (each with the CSV of what it draws) from those tables alone.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from .. import paths
from ..theory import waves as theory
from . import base
from . import waves_linear as lin

# ------------------------------------------------------------------ the pulse (Fig. 3)


def _fmt(v) -> str:
    return f"{v:.10g}" if isinstance(v, float) else str(v)


def _overrides(d: dict) -> dict:
    return {k: _fmt(v) for k, v in d.items()}


def box(L: float) -> dict:
    """Overrides for a periodic box [-L/2, L/2)."""
    return {"domain.xmin": -0.5 * L, "domain.xmax": 0.5 * L}


def _nan(x):
    return float("nan") if x is None else x


def relative_velocity_max(case, frames) -> float:
    """Largest |v_g - v_d| over the run, the dust velocity interpolated to each gas particle, over the
    pulse amplitude: how far the phases are from "moving together" (Fig. 3)."""
    L, amp = case.scene.box_length(case), case["scene.amplitude"] * case["gas.c"]
    worst = 0.0
    for _, _, s in frames:
        o = np.argsort(s.dust.x[:, 0])
        xd, vd = s.dust.x[o, 0], s.dust.v[o, 0]
        vi = np.interp(s.gas.x[:, 0], np.concatenate([xd - L, xd, xd + L]), np.concatenate([vd, vd, vd]))
        worst = max(worst, float(np.abs(s.gas.v[:, 0] - vi).max()))
    return worst / amp


def pulse_run(case_path, overrides: dict, label: str, keep_profiles=False) -> tuple[dict, dict | None]:
    """One pulse run: its measured speeds and the three references, as one table row.

    A speed the fit refuses (``scenes.waves.fit_refusal``) is NaN in the row, with the reason
    under ``unmeasured``.
    """
    case, setup, result = base.run(case_path, _overrides(overrides))
    if result.diverged:
        raise RuntimeError(f"waves: pulse run {label} diverged: {result.reason}")
    scene = case.scene
    fom = scene.metrics(case, setup, result.frames)
    times = [f[1] for f in result.frames]
    s0 = setup.state
    v_sph = lin.sph_linear_evolution(setup, s0.gas.v[:, 0], s0.dust.v[:, 0], times)
    sph = scene.pulse_track(case, times, [s0.gas.x[:, 0]] * len(times), list(v_sph))
    m = scene.medium(case)
    track = scene.pulse_track(case, times, [f[2].gas.x[:, 0] for f in result.frames],
                              [f[2].gas.v[:, 0] for f in result.frames])
    w = track["window"]
    speed = _nan(fom["pulse_speed"])
    row = {
        "label": label,
        "theta_g": case["gas.theta"],
        "rho_d": case["dust.rho"],
        "K": float(m.K),
        "h_over_dx": case["kernel.h_factor"],
        "box_length": scene.box_length(case),
        "amplitude": case["scene.amplitude"],
        "order": case["drag.order"],
        "h_over_c_ts": fom["h_over_c_ts"],
        "c_no_drag": fom["c_no_drag"],
        "c_infinite_drag": fom["c_infinite_drag"],
        "speed_linear_theory": _nan(fom["pulse_speed_linear_theory"]),
        "speed_sph_linear": sph["speed"],
        "speed": speed,
        "speed_right": _nan(fom["pulse_speed_right"]),
        "speed_left": _nan(fom["pulse_speed_left"]),
        "rel_error_vs_7_2": _nan(fom["rel_error_vs_infinite_drag"]),
        "rel_error_vs_linear_theory": _nan(fom["rel_error_vs_linear_theory"]),
        "rel_error_vs_sph_linear": speed / sph["speed"] - 1.0,
        "amp_right_end": fom["amp_right"][-1],
        "amp_right_end_linear_theory": fom["amp_right_linear_theory"][-1],
        "amp_right_end_sph_linear": float(sph["amp_right"][-1]),
        # the two disturbances at the last fitted frame: equal amplitudes for a symmetric splitting
        "amp_asymmetry": (float(abs(track["amp_right"][w][-1] - track["amp_left"][w][-1])
                                / (0.5 * (track["amp_right"][w][-1] + track["amp_left"][w][-1])))
                          if w.any() else float("nan")),
        "relative_velocity_max": relative_velocity_max(case, result.frames),
        "t_fit_first": _nan(fom["fit_t_first"]),
        "t_fit_last": _nan(fom["fit_t_last"]),
        "frames_fitted": fom["n_frames_fitted"],
        "steps": setup.steps,
        "unmeasured": fom.get("pulse_speed__unmeasured", ""),
    }
    profiles = None
    if keep_profiles:
        profiles = {"case": case, "setup": setup, "frames": result.frames, "v_sph": v_sph}
    return row, profiles


def h_spread(h_rows: list[dict], ref_row: dict) -> dict:
    """The largest relative change of the speed over h/dx, of the runs and of the linearised SPH operator."""
    c_h = np.array([r["speed"] for r in h_rows])
    c_h_sph = np.array([r["speed_sph_linear"] for r in h_rows])
    return {"h_spread_max_rel": float(np.max(np.abs(c_h / ref_row["speed"] - 1.0))),
            "h_spread_sph_linear_max_rel": float(np.max(np.abs(c_h_sph / ref_row["speed_sph_linear"] - 1.0))),
            "h_sim_vs_sph_linear_max_rel": float(np.max(np.abs(c_h / c_h_sph - 1.0)))}


def h_rows_for(case_path, consistent: dict, h_factors, cons_row: dict, extra: dict) -> list[dict]:
    rows = []
    for hf in h_factors:
        if hf == cons_row["h_over_dx"] and not extra:
            r = dict(cons_row)
        else:
            r = pulse_run(case_path, {**consistent, **extra, "kernel.h_factor": hf}, f"consistent_h{hf:g}")[0]
        r["label"] = f"consistent_h{hf:g}"
        rows.append(r)
    return rows


def _refusals(rows: list[dict]) -> str:
    return "; ".join(f"{r['label']}: {r['unmeasured']}" for r in rows if r["unmeasured"])


def pulse_claim_metrics(cfg: dict, extra: dict, h_sweep: bool = True, counterfactuals: bool = True) -> dict:
    """The pulse metrics the claims judge, every run with the overrides ``extra`` (robustness reruns).

    Keys are those of results/metrics/waves.json; a refused fit gives ``None`` and a reason.
    """
    case_path, consistent = cfg["case"], dict(cfg["consistent"])
    stated = pulse_run(case_path, extra, "stated")[0]
    cons = pulse_run(case_path, {**consistent, **extra}, "consistent")[0]
    m = {"pulse_speed_stated": stated["speed"], "pulse_speed_consistent": cons["speed"],
         "c_infinite_drag_consistent": cons["c_infinite_drag"],
         "amp_asymmetry_stated": stated["amp_asymmetry"], "amp_asymmetry_consistent": cons["amp_asymmetry"],
         "relative_velocity_max_stated": stated["relative_velocity_max"],
         "relative_velocity_max_consistent": cons["relative_velocity_max"]}
    if counterfactuals:  # the counterfactual's own choice wins over the variation's
        m["amp_asymmetry_stated_cf"] = pulse_run(case_path, {**extra, **SPLIT_COUNTERFACTUAL}, "stated_cf")[0]["amp_asymmetry"]
    if h_sweep:
        h_rows = h_rows_for(case_path, consistent, cfg["h_factors"], cons, extra)
        m.update({k: v for k, v in h_spread(h_rows, cons).items() if k != "h_sim_vs_sph_linear_max_rel"})
        _refuse(m, ("h_spread_max_rel",), _refusals(h_rows + [cons]))
    _refuse(m, ("pulse_speed_stated", "amp_asymmetry_stated"), _refusals([stated]))
    _refuse(m, ("pulse_speed_consistent", "amp_asymmetry_consistent"), _refusals([cons]))
    return m


# Claim waves-pulse-splits: the stated run again with the one choice that makes the sweeps symmetric on average
SPLIT_COUNTERFACTUAL = {"drag.order": "random"}


def _refuse(m: dict, keys, reason: str) -> None:
    """Turn the non-finite values among ``keys`` into null with ``reason`` (the fit's refusal)."""
    for key in keys:
        if key in m and reason and not (isinstance(m[key], float) and np.isfinite(m[key])):
            base.unmeasured(m, key, reason)


def fig3_rows(label, case, frames, times_wanted, v_sph) -> list[dict]:
    """Profiles of gas and dust velocity at the frames nearest the wanted times, with both linear references."""
    times = np.array([f[1] for f in frames])
    picks = sorted({int(np.argmin(np.abs(times - t))) for t in times_wanted})
    x_lin, v_lin = case.scene.linear_pulse(case, times[picks])
    rows = []
    for n, i in enumerate(picks):
        s = frames[i][2]
        t = float(times[i])
        for phase, p in (("gas", s.gas), ("dust", s.dust)):
            for x, v in zip(p.x[:, 0], p.v[:, 0]):
                rows.append({"variant": label, "t": t, "curve": phase, "x": x, "v": v})
        for x, v in zip(frames[0][2].gas.x[:, 0], v_sph[i]):  # linear: the particles stay on their sites
            rows.append({"variant": label, "t": t, "curve": "sph_linear", "x": x, "v": v})
        for x, v in zip(x_lin, v_lin[n]):
            rows.append({"variant": label, "t": t, "curve": "linear_theory", "x": x, "v": v})
    return rows


def run_pulse(config: dict, out: Path) -> dict:
    cfg = config["pulse"]
    case_path = cfg["case"]
    paper = base.paper("waves")
    consistent = dict(cfg["consistent"])
    rows, fig3 = [], []

    stated_row, stated = pulse_run(case_path, {}, "stated", keep_profiles=True)
    rows.append(stated_row)
    split_cf = pulse_run(case_path, SPLIT_COUNTERFACTUAL, "stated_random_order")[0]
    fig3 += fig3_rows("stated", stated["case"], stated["frames"], cfg["fig3_times"]["stated"], stated["v_sph"])
    cons_row, cons = pulse_run(case_path, consistent, "consistent", keep_profiles=True)
    rows.append(cons_row)
    fig3 += fig3_rows("consistent", cons["case"], cons["frames"], cfg["fig3_times"]["consistent"], cons["v_sph"])

    for extra, label in ((cfg["small_amplitude"], "consistent_small_amplitude"),
                         (cfg["zero_drag"], "consistent_zero_drag")):
        rows.append(pulse_run(case_path, {**consistent, **extra}, label)[0])

    order_rows = []
    for extra in cfg["drag_variants"]:
        label = "consistent_" + "_".join(f"{v}" for v in extra.values() if v not in (1, "1"))
        r = pulse_run(case_path, {**consistent, **extra}, label)[0]
        r["variant"] = ", ".join(f"{k} = {v}" for k, v in extra.items())
        order_rows.append(r)
    rows += order_rows

    h_rows = h_rows_for(case_path, consistent, cfg["h_factors"], cons_row, {})
    rows += [r for r in h_rows if r["h_over_dx"] != cons_row["h_over_dx"]]

    L_rows = []
    L0 = cons_row["box_length"]
    for L in cfg["box_lengths"]:
        if L == L0:
            r = dict(cons_row)
        else:
            t_end = consistent["time.t_end"] * L / L0
            r = pulse_run(case_path, {**consistent, **box(L), "time.t_end": t_end}, f"consistent_L{L:g}")[0]
        r["label"] = f"consistent_L{L:g}"
        L_rows.append(r)
    rows += [r for r in L_rows if r["box_length"] != L0]

    table = pd.DataFrame(rows).drop(columns=["unmeasured"])
    base.write_csv(paths.table_file("waves_pulse", out), table)
    summary = table[["label", "theta_g", "h_over_dx", "box_length", "amplitude", "h_over_c_ts", "c_infinite_drag",
                     "speed_linear_theory", "speed_sph_linear", "speed", "speed_right", "speed_left"]]
    base.write_csv(paths.table_file("waves_pulse_summary", out), summary.rename(columns={
        "label": "run", "theta_g": "θ_g", "h_over_dx": "h/Δx", "box_length": "L", "amplitude": "A/c0",
        "h_over_c_ts": "h/(c t_s)", "c_infinite_drag": "(7.2)", "speed_linear_theory": "exact linear",
        "speed_sph_linear": "linearised SPH", "speed": "SPH run", "speed_right": "right half",
        "speed_left": "left half"}))
    base.write_csv(paths.table_file("waves_fig3", out), pd.DataFrame(fig3))

    # The open question: which parameters give the paper's numbers?
    st = paper["stated_parameters"]
    cands = theory.paper_wave_speed_candidates([
        theory.WaveCandidate.from_densities("stated", st["theta_g"], st["rho_g"], st["rho_d"], st["c0"]),
        theory.WaveCandidate.from_densities("consistent", float(consistent["gas.theta"]), st["rho_g"], st["rho_d"],
                                            st["c0"]),
        theory.WaveCandidate("dilute_mass_ratio_1", 1.0, 1.0, st["c0"]),  # theta_d -> 0 at mass ratio 1
    ])
    speeds = {c.candidate.label: c for c in cands}
    by = {r["label"]: r for r in rows}
    hs = np.array([r["h_over_dx"] for r in h_rows])
    c_h = np.array([r["speed"] for r in h_rows])
    c_h_sph = np.array([r["speed_sph_linear"] for r in h_rows])
    ratio = np.array([lin.lattice_sound_speed_ratio(h) for h in hs])
    metrics = {
        "paper_theory_speed": paper["reported"]["theory_speed"],
        "paper_sph_speed": paper["reported"]["sph_speed"],
        "paper_h_variation": paper["reported"]["h_variation"],
        "n_particles_per_phase": int(stated["case"]["gas.n"]),
        "amplitude": stated["case"]["scene.amplitude"],
        "width_in_dx": stated["case"]["scene.width"],
        "theta_g_stated": stated["case"]["gas.theta"],
        "rho_g": stated["case"]["gas.rho"],
        "rho_d": stated["case"]["dust.rho"],
        "c0": stated["case"]["gas.c"],
        "width_over_h": stated["case"]["scene.width"] / stated["case"]["kernel.h_factor"],
        "box_length": L0,
        "dx": L0 / stated["case"]["gas.n"],
        "h_over_dx": stated["case"]["kernel.h_factor"],
        "courant": stated["case"]["time.courant"],
        "K": stated_row["K"],
        "fit_from_widths": stated["case"]["scene.fit_from"],
        # theory
        "c_no_drag_stated": speeds["stated"].c_no_drag,
        "c_infinite_drag_stated": speeds["stated"].c_infinite_drag,
        "c_no_drag_consistent": speeds["consistent"].c_no_drag,
        "c_infinite_drag_consistent": speeds["consistent"].c_infinite_drag,
        "c_infinite_drag_dilute_mass_ratio_1": speeds["dilute_mass_ratio_1"].c_infinite_drag,
        "mass_ratio_stated": speeds["stated"].candidate.mass_ratio,
        "mass_ratio_consistent": speeds["consistent"].candidate.mass_ratio,
        "theta_g_consistent": consistent["gas.theta"],
        "stopping_time_stated": float(theory.WaveMedium(st["c0"], st["theta_g"], st["rho_g"], st["rho_d"],
                                                        stated_row["K"]).stopping_time),
        "h_over_c_ts_stated": stated_row["h_over_c_ts"],
        "h_over_c_ts_consistent": cons_row["h_over_c_ts"],
        # stated parameters
        "pulse_speed_stated": stated_row["speed"],
        "pulse_speed_stated_right": stated_row["speed_right"],
        "pulse_speed_stated_left": stated_row["speed_left"],
        "pulse_speed_stated_linear_theory": stated_row["speed_linear_theory"],
        "pulse_speed_stated_sph_linear": stated_row["speed_sph_linear"],
        "rel_error_stated_vs_7_2": stated_row["rel_error_vs_7_2"],
        # consistent parameters, the paper's set-up otherwise
        "pulse_speed_consistent": cons_row["speed"],
        "pulse_speed_consistent_right": cons_row["speed_right"],
        "pulse_speed_consistent_left": cons_row["speed_left"],
        "pulse_speed_consistent_linear_theory": cons_row["speed_linear_theory"],
        "pulse_speed_consistent_sph_linear": cons_row["speed_sph_linear"],
        "rel_error_consistent_vs_7_2": cons_row["rel_error_vs_7_2"],
        "abs_rel_error_consistent_vs_7_2": abs(cons_row["rel_error_vs_7_2"]),
        "rel_error_consistent_vs_paper_sph": cons_row["speed"] / paper["reported"]["sph_speed"] - 1.0,
        "rel_error_consistent_vs_sph_linear": cons_row["rel_error_vs_sph_linear"],
        "half_pulse_asymmetry_consistent": (cons_row["speed_right"] - cons_row["speed_left"]) / cons_row["speed"],
        "amp_right_end_consistent": cons_row["amp_right_end"],
        "amp_right_end_consistent_linear_theory": cons_row["amp_right_end_linear_theory"],
        "amp_right_end_consistent_sph_linear": cons_row["amp_right_end_sph_linear"],
        "amp_ratio_consistent_to_linear_theory": cons_row["amp_right_end"] / cons_row["amp_right_end_linear_theory"],
        "amp_ratio_stated_to_linear_theory": stated_row["amp_right_end"] / stated_row["amp_right_end_linear_theory"],
        "t_end_consistent": float(consistent["time.t_end"]),
        "t_fit_first_consistent": cons_row["t_fit_first"],
        "t_fit_last_consistent": cons_row["t_fit_last"],
        "pulse_speed_consistent_small_amplitude": by["consistent_small_amplitude"]["speed"],
        "small_amplitude": by["consistent_small_amplitude"]["amplitude"],
        "half_pulse_asymmetry_small_amplitude": (by["consistent_small_amplitude"]["speed_right"]
                                                 - by["consistent_small_amplitude"]["speed_left"])
        / by["consistent_small_amplitude"]["speed"],
        "pulse_speed_consistent_zero_drag": by["consistent_zero_drag"]["speed"],
        "rel_error_zero_drag_vs_7_1": by["consistent_zero_drag"]["speed"] / speeds["consistent"].c_no_drag - 1.0,
        "rel_error_zero_drag_vs_sph_linear": by["consistent_zero_drag"]["rel_error_vs_sph_linear"],
        # the pair order and the drag solve
        "drag_variants": [r["variant"] for r in order_rows],
        "drag_variant_speed": [r["speed"] for r in order_rows],
        "drag_variant_asymmetry": [(r["speed_right"] - r["speed_left"]) / r["speed"] for r in order_rows],
        "drag_variant_speed_spread": float(max(abs(r["speed"] / cons_row["speed"] - 1.0) for r in order_rows)),
        # h / dx
        "h_factors": hs.tolist(),
        "pulse_speed_h": c_h.tolist(),
        "pulse_speed_h_sph_linear": c_h_sph.tolist(),
        **h_spread(h_rows, cons_row),
        # Fig. 3: two equal disturbances, gas and dust moving together
        "amp_asymmetry_stated": stated_row["amp_asymmetry"],
        "amp_asymmetry_stated_cf": split_cf["amp_asymmetry"],
        "amp_asymmetry_consistent": cons_row["amp_asymmetry"],
        "relative_velocity_max_stated": stated_row["relative_velocity_max"],
        "relative_velocity_max_consistent": cons_row["relative_velocity_max"],
        "h_lattice_sound_speed_ratio": ratio.tolist(),
        "lattice_sound_speed_ratio_h1p3": lin.lattice_sound_speed_ratio(1.3),
        "lattice_ripple_h1p3": lin.lattice_ripple(1.3),
        "lattice_ripple_h1": lin.lattice_ripple(1.0),
        # box length: resolving the stopping length
        "box_lengths": [r["box_length"] for r in L_rows],
        "box_h_over_c_ts": [r["h_over_c_ts"] for r in L_rows],
        "box_pulse_speed": [r["speed"] for r in L_rows],
        "box_pulse_speed_linear_theory": [r["speed_linear_theory"] for r in L_rows],
        "box_pulse_speed_sph_linear": [r["speed_sph_linear"] for r in L_rows],
        "box_rel_error_vs_linear_theory": [r["rel_error_vs_linear_theory"] for r in L_rows],
        "box_rel_error_vs_sph_linear": [r["rel_error_vs_sph_linear"] for r in L_rows],
        "box_amp_ratio_to_linear_theory": [r["amp_right_end"] / r["amp_right_end_linear_theory"] for r in L_rows],
    }
    resolved = [r for r in L_rows if r["h_over_c_ts"] < 1.0]
    if resolved:
        best = min(resolved, key=lambda r: r["h_over_c_ts"])
        metrics.update({f"resolved_{k}": best[v] for k, v in RESOLVED.items()})
    else:
        for k in RESOLVED:
            base.unmeasured(metrics, f"resolved_{k}", "no box length of the configuration resolves h < c t_s")
    _refuse(metrics, [k for k in metrics if "stated" in k], _refusals([stated_row]))
    _refuse(metrics, [k for k in metrics if "consistent" in k], _refusals([cons_row] + rows[2:4]))
    _refuse(metrics, [k for k in metrics if k.startswith(("h_", "pulse_speed_h"))], _refusals(h_rows))
    _refuse(metrics, [k for k in metrics if k.startswith("box_")], _refusals(L_rows))
    _refuse(metrics, [k for k in metrics if k.startswith("drag_variant")], _refusals(order_rows))
    base.write_metrics(out, "waves", metrics, declared_metrics(None)["waves"])
    return metrics


RESOLVED = {"box_length": "box_length", "h_over_c_ts": "h_over_c_ts", "pulse_speed": "speed",
            "speed_linear_theory": "speed_linear_theory", "speed_sph_linear": "speed_sph_linear",
            "rel_error_vs_linear_theory": "rel_error_vs_linear_theory",
            "rel_error_vs_sph_linear": "rel_error_vs_sph_linear"}


# ------------------------------------------------------------------ the dispersion relation


def dispersion_run(case_path, K: float, extra: dict) -> dict:
    over = {**extra, "drag.K": K}
    if K == 0.0:
        over["physics.drag"] = "false"
    case, setup, result = base.run(case_path, _overrides(over))
    m, k = case.scene.medium(case), case.scene.wavenumber(case)
    sph = lin.sph_wave(setup, m, k)
    smooth = lin.drag_smoothed_wave(m, k, setup.model.h)
    row = {"n": case["gas.n"], "h_over_dx": case["kernel.h_factor"], "K": K, "h": setup.model.h,
           "dt": setup.dt, "diverged": result.diverged}
    fom = case.scene.metrics(case, setup, result.frames)
    for key in ("phase_speed", "phase_speed_exact", "damping_rate", "damping_rate_exact", "h_over_c_ts",
                "stopping_time", "max_error_v_gas"):
        row[key] = _nan(fom[key])
    row["damping_unmeasured"] = fom.get("damping_rate__unmeasured", "")
    grew = fom["damping_rate_exact"] > 0.0 and fom["mode_amplitude_abs"][-1] > 2.0 * fom["mode_amplitude_abs"][0]
    fom = {**fom, "damping_rate": row["damping_rate"]}
    row.update({
        "stable": bool(not result.diverged and not grew),
        "phase_speed_sph_linear": sph["phase_speed"],
        "damping_rate_sph_linear": sph["damping_rate"],
        "phase_speed_smoothed": smooth["phase_speed"],
        "damping_rate_smoothed": smooth["damping_rate"],
        "phase_rel_error": fom["phase_speed"] / fom["phase_speed_exact"] - 1.0,
        "damping_rel_error": (fom["damping_rate"] / fom["damping_rate_exact"] - 1.0
                              if fom["damping_rate_exact"] > 0 else float("nan")),
        "damping_error_over_omega": (fom["damping_rate"] - fom["damping_rate_exact"]) / (k * fom["phase_speed_exact"]),
        "damping_rel_error_sph_linear": (sph["damping_rate"] / fom["damping_rate_exact"] - 1.0
                                         if fom["damping_rate_exact"] > 0 else float("nan")),
        "damping_rel_error_smoothed": (smooth["damping_rate"] / fom["damping_rate_exact"] - 1.0
                                       if fom["damping_rate_exact"] > 0 else float("nan")),
    })
    return row


def run_dispersion(config: dict, out: Path) -> dict:
    cfg = config["dispersion"]
    case_path = cfg["case"]
    rows = []
    for res in cfg["resolutions"]:
        extra = {"gas.n": res["n"], "dust.n": res["n"], "kernel.h_factor": res["h_over_dx"],
                 "time.t_end": cfg["t_end"]}
        for K in [0.0] + list(cfg["K"]):
            r = dispersion_run(case_path, float(K), extra)
            r["label"] = res["label"]
            rows.append(r)
    table = pd.DataFrame(rows)
    base.write_csv(paths.table_file("waves_dispersion", out), table)
    summary = table[["label", "K", "h_over_c_ts", "phase_speed_exact", "phase_speed_sph_linear", "phase_speed",
                     "damping_rate_exact", "damping_rate_sph_linear", "damping_rate", "damping_rel_error"]]
    base.write_csv(paths.table_file("waves_dispersion_summary", out), summary.rename(columns={
        "label": "resolution", "h_over_c_ts": "h/(c t_s)", "phase_speed_exact": "c exact",
        "phase_speed_sph_linear": "c linearised SPH", "phase_speed": "c SPH run", "damping_rate_exact": "γ exact",
        "damping_rate_sph_linear": "γ linearised SPH", "damping_rate": "γ SPH run",
        "damping_rel_error": "γ run / exact − 1"}))

    # Time-step dependence at one K: sim minus linearised SPH is the time stepping's share.
    dtc = cfg["dt_check"]
    res = next(r for r in cfg["resolutions"] if r["label"] == dtc["resolution"])
    dt_rows = [dispersion_run(case_path, float(dtc["K"]), {
        "gas.n": res["n"], "dust.n": res["n"], "kernel.h_factor": res["h_over_dx"], "time.t_end": cfg["t_end"],
        "time.courant": c}) for c in dtc["courant"]]
    exact_row = dispersion_run(case_path, float(dtc["K"]), {
        "gas.n": res["n"], "dust.n": res["n"], "kernel.h_factor": res["h_over_dx"], "time.t_end": cfg["t_end"],
        "time.courant": dtc["courant"][0], "drag.scheme": "exact"})

    # Exact lines on a dense grid, and the drag-smoothed continuum of each resolution.
    case = base.load(case_path)
    m0 = case.scene.medium(case)
    k = case.scene.wavenumber(case)
    L = case["domain.xmax"] - case["domain.xmin"]
    Kg = np.logspace(np.log10(cfg["K_line"][0]), np.log10(cfg["K_line"][1]), cfg["K_line"][2])
    medium = theory.WaveMedium(m0.c0, m0.theta_g, m0.rho_g, m0.rho_d, Kg)
    mode = theory.wave_mode(medium, k)
    th = {"K": Kg, "phase_speed_exact": mode.phase_speed, "damping_rate_exact": mode.damping_rate}
    for res in cfg["resolutions"]:
        h = res["h_over_dx"] * L / res["n"]
        th[f"h_over_c_ts_{res['label']}"] = h / (m0.c_no_drag * medium.stopping_time)
        sm = [lin.drag_smoothed_wave(theory.WaveMedium(m0.c0, m0.theta_g, m0.rho_g, m0.rho_d, K), k, h) for K in Kg]
        th[f"phase_speed_smoothed_{res['label']}"] = [s["phase_speed"] for s in sm]
        th[f"damping_rate_smoothed_{res['label']}"] = [s["damping_rate"] for s in sm]
    base.write_csv(paths.table_file("waves_dispersion_theory", out), pd.DataFrame(th))

    bar = cfg["quality_bar_rel"]
    metrics = {"K": [float(K) for K in cfg["K"]], "wavenumber": k, "t_end": cfg["t_end"],
               "example_K": float(cfg["K_overdamping_example"]),
               "amplitude": case["scene.amplitude"], "box_length": L, "wavelengths": case["scene.wavelengths"],
               "c0": case["gas.c"],
               "c_no_drag": float(m0.c_no_drag), "c_infinite_drag": float(m0.c_infinite_drag),
               "theta_g": m0.theta_g, "rho_d": m0.rho_d, "quality_bar_rel": bar,
               "resolutions": [r["label"] for r in cfg["resolutions"]]}
    for res in cfg["resolutions"]:
        lab = res["label"]
        sub = table[table.label == lab]
        drag = sub[sub.K > 0]
        resolved = drag[(drag.h_over_c_ts < 1.0) & drag.stable]
        zero = sub[sub.K == 0].iloc[0]
        strong = drag[drag.h_over_c_ts < 1.0].sort_values("K").iloc[-1]
        metrics.update({
            f"n_{lab}": int(res["n"]),
            f"h_over_dx_{lab}": float(res["h_over_dx"]),
            f"phase_speed_{lab}": drag.phase_speed.tolist(),
            f"damping_rate_{lab}": drag.damping_rate.tolist(),
            f"h_over_c_ts_{lab}": drag.h_over_c_ts.tolist(),
            f"stable_{lab}": [bool(s) for s in drag.stable],
            f"n_unstable_{lab}": int((~drag.stable.astype(bool)).sum()),
            f"max_abs_phase_rel_error_resolved_{lab}": float(resolved.phase_rel_error.abs().max()),
            f"max_abs_damping_rel_error_resolved_{lab}": float(resolved.damping_rel_error.abs().max()),
            f"K_max_resolved_{lab}": float(resolved.K.max()),
            f"K_of_max_damping_error_resolved_{lab}": float(resolved.K.iloc[int(np.nanargmax(
                resolved.damping_rel_error.abs().to_numpy()))]),
            f"max_abs_damping_rel_error_sph_linear_resolved_{lab}": float(resolved.damping_rel_error_sph_linear.abs().max()),
            f"max_abs_damping_rel_error_smoothed_resolved_{lab}": float(resolved.damping_rel_error_smoothed.abs().max()),
            f"meets_bar_{lab}": int(bool(resolved.phase_rel_error.abs().max() <= bar
                                         and resolved.damping_rel_error.abs().max() <= bar)),
            f"zero_drag_phase_speed_{lab}": float(zero.phase_speed),
            f"zero_drag_rel_error_vs_7_1_{lab}": float(zero.phase_speed / m0.c_no_drag - 1.0),
            f"zero_drag_rel_error_sph_linear_{lab}": float(zero.phase_speed_sph_linear / m0.c_no_drag - 1.0),
            f"strong_resolved_K_{lab}": float(strong.K),
            f"strong_resolved_phase_speed_{lab}": float(strong.phase_speed),
            f"strong_resolved_phase_speed_exact_{lab}": float(strong.phase_speed_exact),
            f"strong_resolved_rel_error_vs_7_2_{lab}": float(strong.phase_speed / m0.c_infinite_drag - 1.0),
            f"strong_resolved_rel_error_vs_exact_{lab}": float(strong.phase_rel_error),
            f"largest_K_phase_speed_{lab}": float(drag.sort_values("K").phase_speed.iloc[-1]),
            f"largest_K_damping_ratio_{lab}": float(drag.sort_values("K").damping_rate.iloc[-1]
                                                    / drag.sort_values("K").damping_rate_exact.iloc[-1]),
            f"largest_K_smoothed_damping_ratio_{lab}": float(drag.sort_values("K").damping_rate_smoothed.iloc[-1]
                                                             / drag.sort_values("K").damping_rate_exact.iloc[-1]),
        })
        ex = drag[np.isclose(drag.K, cfg["K_overdamping_example"])].iloc[0]
        metrics.update({
            f"example_K_h_over_c_ts_{lab}": float(ex.h_over_c_ts),
            f"example_K_damping_ratio_{lab}": float(ex.damping_rate / ex.damping_rate_exact),
            f"example_K_damping_ratio_sph_linear_{lab}": float(ex.damping_rate_sph_linear / ex.damping_rate_exact),
            f"example_K_damping_ratio_smoothed_{lab}": float(ex.damping_rate_smoothed / ex.damping_rate_exact),
        })
        # where the measured damping error first exceeds the bar, and where the smoothed drag predicts it
        d = drag.sort_values("h_over_c_ts")
        over = d[(d.damping_rel_error.abs() > bar) & (d.h_over_c_ts > 1e-2)]
        if len(over):
            metrics[f"h_over_c_ts_first_over_bar_{lab}"] = float(over.h_over_c_ts.iloc[0])
        else:
            base.unmeasured(metrics, f"h_over_c_ts_first_over_bar_{lab}", "no run's damping error exceeds the bar")
        refused = sub[sub.damping_unmeasured.astype(bool) & (sub.K > 0)]
        metrics[f"damping_refused_K_{lab}"] = refused.K.tolist()
    # predicted threshold: the h / (c t_s) at which the drag-smoothed damping first exceeds the exact by the bar
    ref = cfg["reference_resolution"]
    ratio = np.array(th[f"damping_rate_smoothed_{ref}"]) / np.array(th["damping_rate_exact"]) - 1.0
    hct = np.array(th[f"h_over_c_ts_{ref}"])
    above = np.flatnonzero(ratio > bar)
    metrics["reference_resolution"] = ref
    if above.size:
        metrics["predicted_h_over_c_ts_at_bar"] = float(hct[above[0]])
    else:
        base.unmeasured(metrics, "predicted_h_over_c_ts_at_bar", "the drag-smoothed damping never exceeds the bar")
    metrics.update({
        "dt_check_K": float(dtc["K"]),
        "dt_check_resolution": dtc["resolution"],
        "dt_check_courant": [float(c) for c in dtc["courant"]],
        "dt_check_dt_over_ts": [r["dt"] / r["stopping_time"] for r in dt_rows],
        "dt_check_damping_rel_error": [r["damping_rel_error"] for r in dt_rows],
        "dt_check_damping_rel_error_sph_linear": float(dt_rows[0]["damping_rel_error_sph_linear"]),
        "dt_check_time_stepping_share": [r["damping_rel_error"] - r["damping_rel_error_sph_linear"] for r in dt_rows],
        "dt_check_damping_rel_error_exact_drag": exact_row["damping_rel_error"],
        "dt_check_time_stepping_share_exact_drag": exact_row["damping_rel_error"]
        - exact_row["damping_rel_error_sph_linear"],
    })
    # Long run at the strongest drag: does the section-6 step stay bounded?
    stc = cfg["stability_check"]
    res = next(r for r in cfg["resolutions"] if r["label"] == stc["resolution"])
    for scheme in stc["schemes"]:
        case_s, setup_s, result_s = base.run(case_path, _overrides({
            "gas.n": res["n"], "dust.n": res["n"], "kernel.h_factor": res["h_over_dx"], "drag.K": stc["K"],
            "time.t_end": stc["t_end"], "drag.scheme": scheme}))
        vmax = [max(np.abs(f[2].gas.v).max(), np.abs(f[2].dust.v).max()) for f in result_s.frames]
        metrics[f"stability_growth_{scheme}"] = float(max(vmax) / vmax[0])
        metrics[f"stability_dt_over_ts_{scheme}"] = float(setup_s.dt / case_s.scene.medium(case_s).stopping_time)
    metrics.update({"stability_K": float(stc["K"]), "stability_t_end": float(stc["t_end"]),
                    "stability_resolution": stc["resolution"], "stability_schemes": list(stc["schemes"])})
    share = metrics["dt_check_time_stepping_share"]
    if share[1] and np.isfinite(share[0] / share[1]):
        metrics["dt_check_order"] = float(np.log2(abs(share[0] / share[1])))
    else:
        base.unmeasured(metrics, "dt_check_order", "the time-stepping share does not change between the finest levels")
    st = base.paper("waves")["stated_parameters"]
    band = theory.overdamped_band(theory.WaveMedium(st["c0"], st["theta_g"], st["rho_g"], st["rho_d"]))
    metrics["overdamped_band_stated"] = list(band or [])
    base.write_metrics(out, "waves_dispersion", metrics, declared_metrics({"waves": config})["waves_dispersion"])
    return metrics


def dispersion_claim_metrics(cfg: dict, extra: dict) -> dict:
    """The dusty-wave metrics the claims judge (64 per wavelength, h = dx, no drag and the strongest
    resolved K), every run with the overrides ``extra`` (robustness reruns)."""
    res = next(r for r in cfg["resolutions"] if r["label"] == CLAIM_RESOLUTION)
    base_over = {"gas.n": res["n"], "dust.n": res["n"], "kernel.h_factor": res["h_over_dx"], "time.t_end": cfg["t_end"]}
    K_strong = strongest_resolved_K(cfg, res)
    zero = dispersion_run(cfg["case"], 0.0, {**base_over, **extra})
    strong = dispersion_run(cfg["case"], K_strong, {**base_over, **extra})
    case = base.load(cfg["case"], _overrides({**base_over, **extra}))
    medium = case.scene.medium(case)
    lab = CLAIM_RESOLUTION
    return {f"zero_drag_phase_speed_{lab}": zero["phase_speed"], "c_no_drag": float(medium.c_no_drag),
            f"strong_resolved_phase_speed_{lab}": strong["phase_speed"],
            "c_infinite_drag": float(medium.c_infinite_drag)}


CLAIM_RESOLUTION = "n64_h1"  # the resolution of claims waves-zero-drag and waves-large-drag


def strongest_resolved_K(cfg: dict, res: dict) -> float:
    """The largest K of the configuration with h < c t_s at a resolution (computed, no run)."""
    case = base.load(cfg["case"], {"gas.n": res["n"], "dust.n": res["n"], "kernel.h_factor": res["h_over_dx"]})
    m0 = case.scene.medium(case)
    h = res["h_over_dx"] * (case["domain.xmax"] - case["domain.xmin"]) / res["n"]
    ok = [float(K) for K in cfg["K"]
          if h / (m0.c_no_drag * theory.WaveMedium(m0.c0, m0.theta_g, m0.rho_g, m0.rho_d, K).stopping_time) < 1.0]
    return max(ok)


# ------------------------------------------------------------------ figures


def figures(out: Path) -> None:
    plt = base.mpl()
    pulse = pd.read_csv(paths.table_file("waves_pulse", out))
    fig3 = pd.read_csv(paths.table_file("waves_fig3", out))
    disp = pd.read_csv(paths.table_file("waves_dispersion", out))
    th = pd.read_csv(paths.table_file("waves_dispersion_theory", out))

    # Fig. 3 regenerated
    fig, axes = plt.subplots(2, 1, figsize=(base.TEXT_WIDTH, 4.4), sharex=True)
    paper = base.paper("waves")["reported"]
    first = {r.label: r for r in pulse.itertuples()}
    titles = {v: f"{'stated' if v == 'stated' else 'consistent'}: θ_g = {first[v].theta_g:g}, "
                 f"ρ_d = {first[v].rho_d:g}, K = {first[v].K:g}" for v in ("stated", "consistent")}
    for ax, variant in zip(axes, ("stated", "consistent")):
        sub = fig3[fig3.variant == variant]
        for i, t in enumerate(sorted(sub.t.unique())):
            col = f"C{i}"
            g = sub[(sub.t == t) & (sub.curve == "gas")].sort_values("x")
            d = sub[(sub.t == t) & (sub.curve == "dust")].sort_values("x")
            lt = sub[(sub.t == t) & (sub.curve == "linear_theory")].sort_values("x")
            ax.plot(g.x, g.v, "o-", ms=2.5, lw=0.8, color=col, label=f"gas, t = {t:.2f}")
            ax.plot(d.x, d.v, "x", ms=2.5, color=col)
            ax.plot(lt.x, lt.v, "--", lw=0.8, color=col)
        ax.set_title(titles[variant])
        ax.set_ylabel("velocity v / c0")
        ax.legend(ncol=2, loc="upper right")
    axes[1].set_xlabel("x")
    axes[0].text(0.01, 0.95, "dots: gas, x: dust, dashed: exact linear theory", transform=axes[0].transAxes,
                 fontsize=7, va="top")
    base.save_figure(fig, paths.figure_file("waves_fig3", out))

    # pulse speed against h/dx and against h / (c t_s)
    cons = pulse[pulse.label.str.startswith("consistent_h") | (pulse.label == "consistent")]
    cons = cons.drop_duplicates("h_over_dx").sort_values("h_over_dx")
    boxes = pulse[pulse.label.str.startswith("consistent_L") | (pulse.label == "consistent")]
    boxes = boxes.drop_duplicates("box_length").sort_values("h_over_c_ts")
    c72 = float(cons.c_infinite_drag.iloc[0])
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(base.TEXT_WIDTH, 3.0))
    a1.plot(cons.h_over_dx, cons.speed, "o-", label="SPH run (half-separation)")
    a1.plot(cons.h_over_dx, cons.speed_right, "^", ms=3, label="right half")
    a1.plot(cons.h_over_dx, cons.speed_left, "v", ms=3, label="left half")
    a1.plot(cons.h_over_dx, cons.speed_sph_linear, "s--", ms=3, label="linearised SPH")
    a1.axhline(c72, color="k", lw=0.8, label="(7.2)")
    a1.axhline(float(cons.speed_linear_theory.iloc[0]), color="k", ls=":", lw=0.8, label="exact linear, K = 500")
    c_p, dv = paper["sph_speed"], paper["h_variation"]
    a1.axhspan(c_p * (1 - dv), c_p * (1 + dv), color="0.85", label=f"paper: {c_p:g} ± {100 * dv:g} %")
    a1.set_xlabel("h / Δx")
    a1.set_ylabel("pulse speed / c0")
    a1.set_title(f"θ_g = {first['consistent'].theta_g:g}, box length {first['consistent'].box_length:g}")
    a1.legend()
    a2.semilogx(boxes.h_over_c_ts, boxes.speed, "o-", label="SPH run")
    a2.semilogx(boxes.h_over_c_ts, boxes.speed_sph_linear, "s--", ms=3, label="linearised SPH")
    a2.semilogx(boxes.h_over_c_ts, boxes.speed_linear_theory, "k:", label="exact linear, K = 500")
    a2.axhline(c72, color="k", lw=0.8, label="(7.2)")
    a2.set_xlabel("h / (c_f t_s)  (box length varied)")
    a2.set_ylabel("pulse speed / c0")
    a2.set_title(f"h = {first['consistent'].h_over_dx:g} Δx")
    a2.legend()
    base.save_figure(fig, paths.figure_file("waves_pulse_speed", out))

    # dispersion curves
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(base.TEXT_WIDTH, 5.2), sharex=True)
    a1.semilogx(th.K, th.phase_speed_exact, "k-", lw=1.2, label="exact (cubic)")
    a2.loglog(th.K, th.damping_rate_exact, "k-", lw=1.2, label="exact (cubic)")
    marks = {0: "o", 1: "s", 2: "^", 3: "D"}
    for i, lab in enumerate(disp.label.unique()):
        sub = disp[(disp.label == lab) & (disp.K > 0)]
        col = f"C{i}"
        n, hx = int(sub.n.iloc[0]), float(sub.h_over_dx.iloc[0])
        name = f"SPH, {n} per wavelength, h = {hx:g} Δx"
        ok = sub[sub.stable.astype(bool)]
        bad = sub[~sub.stable.astype(bool)]
        a1.semilogx(ok.K, ok.phase_speed, marks[i % 4], color=col, ms=4, mfc="none", label=name)
        a2.loglog(ok.K, ok.damping_rate, marks[i % 4], color=col, ms=4, mfc="none", label=name)
        if len(bad):
            a2.loglog(bad.K, np.abs(bad.damping_rate), "x", color=col, ms=6, label=f"{name}: unstable (|rate|)")
        key = f"damping_rate_smoothed_{lab}"
        if key in th:
            a1.semilogx(th.K, th[f"phase_speed_smoothed_{lab}"], "--", color=col, lw=0.8)
            a2.loglog(th.K, th[key], "--", color=col, lw=0.8, label=f"drag-smoothed theory, {n}, h = {hx:g} Δx")
    a1.axhline(float(th.phase_speed_exact.iloc[0]), color="0.5", lw=0.5)
    a1.set_ylabel("phase speed / c0")
    a2.set_ylabel("damping rate γ (1/time)")
    a2.set_xlabel("drag coefficient K")
    base.figure_legend(fig, (a1, a2), ncol=2)
    base.save_figure(fig, paths.figure_file("waves_dispersion", out))

    # over-damping: relative damping error against h / (c t_s)
    fig, ax = plt.subplots(figsize=(base.TEXT_WIDTH, 3.3))
    for i, lab in enumerate(disp.label.unique()):
        sub = disp[(disp.label == lab) & (disp.K > 0) & disp.stable.astype(bool)].sort_values("h_over_c_ts")
        n, hx = int(sub.n.iloc[0]), float(sub.h_over_dx.iloc[0])
        ax.loglog(sub.h_over_c_ts, np.abs(sub.damping_rel_error), marks[i % 4] + "-", color=f"C{i}", ms=4,
                  label=f"SPH run, {n} per wavelength, h = {hx:g} Δx")
        ax.loglog(sub.h_over_c_ts, np.abs(sub.damping_rel_error_sph_linear), ":", color=f"C{i}", lw=0.8)
        r = np.array(th[f"damping_rate_smoothed_{lab}"]) / np.array(th.damping_rate_exact) - 1.0
        ax.loglog(th[f"h_over_c_ts_{lab}"], np.abs(r), "--", color=f"C{i}", lw=0.6)
    ax.axhline(0.02, color="r", lw=0.8, label="2 % bar")
    ax.axvline(1.0, color="0.5", lw=0.8, label="h = c t_s")
    ax.set_xlabel("h / (c_f t_s)")
    ax.set_ylabel("|γ_SPH / γ_exact − 1|")
    ax.set_title("dotted: linearised SPH operator (no time stepping); dashed: drag-smoothed theory")
    ax.legend()
    base.save_figure(fig, paths.figure_file("waves_overdamping", out))


PULSE_METRICS = (
    "K", "abs_rel_error_consistent_vs_7_2", "amp_ratio_consistent_to_linear_theory", "amp_ratio_stated_to_linear_theory",
    "amp_right_end_consistent", "amp_right_end_consistent_linear_theory", "amp_right_end_consistent_sph_linear",
    "amplitude", "box_amp_ratio_to_linear_theory", "box_h_over_c_ts", "box_length", "box_lengths", "box_pulse_speed",
    "box_pulse_speed_linear_theory", "box_pulse_speed_sph_linear", "box_rel_error_vs_linear_theory",
    "box_rel_error_vs_sph_linear", "c0", "c_infinite_drag_consistent", "c_infinite_drag_dilute_mass_ratio_1",
    "c_infinite_drag_stated", "c_no_drag_consistent", "c_no_drag_stated", "courant", "drag_variant_asymmetry",
    "drag_variant_speed", "drag_variant_speed_spread", "drag_variants", "dx", "fit_from_widths", "h_factors",
    "h_lattice_sound_speed_ratio", "h_over_c_ts_consistent", "h_over_c_ts_stated", "h_over_dx",
    "h_sim_vs_sph_linear_max_rel", "h_spread_max_rel", "h_spread_sph_linear_max_rel", "half_pulse_asymmetry_consistent",
    "half_pulse_asymmetry_small_amplitude", "lattice_ripple_h1", "lattice_ripple_h1p3", "lattice_sound_speed_ratio_h1p3",
    "mass_ratio_consistent", "mass_ratio_stated", "n_particles_per_phase", "paper_h_variation", "paper_sph_speed",
    "paper_theory_speed", "pulse_speed_consistent", "pulse_speed_consistent_left", "pulse_speed_consistent_linear_theory",
    "pulse_speed_consistent_right", "pulse_speed_consistent_small_amplitude", "pulse_speed_consistent_sph_linear",
    "pulse_speed_consistent_zero_drag", "pulse_speed_h", "pulse_speed_h_sph_linear", "pulse_speed_stated",
    "pulse_speed_stated_left", "pulse_speed_stated_linear_theory", "pulse_speed_stated_right",
    "pulse_speed_stated_sph_linear", "rel_error_consistent_vs_7_2", "rel_error_consistent_vs_paper_sph",
    "rel_error_consistent_vs_sph_linear", "rel_error_stated_vs_7_2", "rel_error_zero_drag_vs_7_1",
    "rel_error_zero_drag_vs_sph_linear", "rho_d", "rho_g", "small_amplitude", "stopping_time_stated",
    "t_end_consistent", "t_fit_first_consistent", "t_fit_last_consistent", "theta_g_consistent", "theta_g_stated",
    "width_in_dx", "width_over_h", "amp_asymmetry_stated", "amp_asymmetry_stated_cf", "amp_asymmetry_consistent", "relative_velocity_max_stated",
    "relative_velocity_max_consistent",
) + tuple(f"resolved_{k}" for k in RESOLVED)
DISPERSION_PER_RESOLUTION = (
    "K_max_resolved", "K_of_max_damping_error_resolved", "damping_rate", "example_K_damping_ratio",
    "example_K_damping_ratio_smoothed", "example_K_damping_ratio_sph_linear", "example_K_h_over_c_ts", "h_over_c_ts",
    "h_over_c_ts_first_over_bar", "h_over_dx", "largest_K_damping_ratio", "largest_K_phase_speed",
    "largest_K_smoothed_damping_ratio", "max_abs_damping_rel_error_resolved", "max_abs_damping_rel_error_smoothed_resolved",
    "max_abs_damping_rel_error_sph_linear_resolved", "max_abs_phase_rel_error_resolved", "meets_bar", "n", "n_unstable",
    "phase_speed", "stable", "strong_resolved_K", "strong_resolved_phase_speed", "strong_resolved_phase_speed_exact",
    "strong_resolved_rel_error_vs_7_2", "strong_resolved_rel_error_vs_exact", "zero_drag_phase_speed",
    "zero_drag_rel_error_sph_linear", "zero_drag_rel_error_vs_7_1", "damping_refused_K",
)
DISPERSION_METRICS = (
    "K", "amplitude", "box_length", "c0", "c_infinite_drag", "c_no_drag", "dt_check_K", "dt_check_courant",
    "dt_check_damping_rel_error", "dt_check_damping_rel_error_exact_drag", "dt_check_damping_rel_error_sph_linear",
    "dt_check_dt_over_ts", "dt_check_order", "dt_check_resolution", "dt_check_time_stepping_share",
    "dt_check_time_stepping_share_exact_drag", "example_K", "overdamped_band_stated", "predicted_h_over_c_ts_at_bar",
    "quality_bar_rel", "reference_resolution", "resolutions", "rho_d", "stability_K", "stability_resolution",
    "stability_schemes", "stability_t_end", "t_end", "theta_g", "wavelengths", "wavenumber",
)


def declared_metrics(config: dict | None) -> dict[str, set[str]]:
    """The names this module writes, per metrics file; the dispersion's depend on config["waves"]."""
    out = {"waves": set(PULSE_METRICS)}
    if config is not None:
        d = config["waves"]["dispersion"]
        out["waves_dispersion"] = (set(DISPERSION_METRICS)
                                   | base.declare("{f}_{r}", f=DISPERSION_PER_RESOLUTION,
                                                  r=[r["label"] for r in d["resolutions"]])
                                   | base.declare("stability_growth_{s}", "stability_dt_over_ts_{s}",
                                                  s=d["stability_check"]["schemes"]))
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("command", choices=["pulse", "dispersion", "figures"])
    p.add_argument("--config", default="workflow/config/waves.yaml",
                   help="JSON {'waves': ...} as the workflow passes it, or a YAML file holding it")
    p.add_argument("--out", default="results")
    a = p.parse_args(argv)
    out = Path(a.out)
    if a.command == "figures":
        return base.study_main("waves_figures", out, lambda: figures(out))
    config = base.load_config(a.config)["waves"]
    if a.command == "pulse":
        return base.study_main("waves_pulse", out, lambda: run_pulse(config, out))
    return base.study_main("waves_dispersion", out, lambda: run_dispersion(config, out))


if __name__ == "__main__":
    raise SystemExit(main())
