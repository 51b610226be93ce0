"""The dusty wave at every drag strength: phase speed and damping against K (beyond Monaghan 1997).

The runs are the declaration's (``workflow/studies/waves_dispersion.yaml``): the periodic dusty wave
of ``cases/dustywave.yaml`` for every K of the config and without drag (grids ``dispersion`` and
``zero_drag``) at each resolution; K = 10 over three time steps and with an exact frozen drag solve
(grid ``dt_check``: the time stepping's share of the error); a long run at the strongest drag with
each scheme (grid ``stability``).  :func:`measure` sets the measured phase speed and damping rate of
each run (``scenes.dustywave``) beside the exact roots of the cubic, the linearised SPH operator
(``studies.waves_linear``) and the drag-smoothed continuum, and returns the metrics of
results/metrics/waves_dispersion.json; tables waves_dispersion, waves_dispersion_summary and
waves_dispersion_theory (the exact and smoothed curves on a dense grid of K), drawn by
``dustysph.plots.waves``.

Under a robustness variation only the claims' runs are present (``robustness.runs``: the zero-drag
run and the strongest resolved K of one resolution): their metrics are measured, the rest is
unmeasured with the reason.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..theory import waves as theory
from . import base, declaration
from . import waves_linear as lin


def _nan(x):
    return float("nan") if x is None else x


def resolutions(decl: dict) -> list[str]:
    """The resolutions' labels (grid ``dispersion``, axis ``resolution``)."""
    return list(decl["grids"]["dispersion"]["axes"]["resolution"]["values"])


def run_label(resolution: str, K) -> str:
    """The declared run of one resolution at one K of the config, as written there (0: the zero-drag run)."""
    return f"{resolution}_K{declaration.slug(K)}"


def _grid(decl: dict, grid: str) -> list[str]:
    return list(declaration.expand_grid(decl["path"], grid, decl["grids"][grid], decl["config"]))


def stability_schemes(decl: dict) -> list[str]:
    """The drag schemes of the stability runs (grid ``stability``), in its order."""
    return [decl["runs"][label]["drag.scheme"] for label in _grid(decl, "stability")]


def metric_names(decl: dict) -> set[str]:
    """The names of results/metrics/waves_dispersion.json: per resolution, and per stability scheme."""
    return (set(DISPERSION_METRICS)
            | base.declare("{f}_{r}", f=DISPERSION_PER_RESOLUTION, r=resolutions(decl))
            | base.declare("stability_growth_{s}", "stability_dt_over_ts_{s}", s=stability_schemes(decl)))


def dispersion_row(run, K: float) -> dict:
    """One run (``engine.Run``) at drag coefficient K: the measured mode beside the exact root, the
    linearised SPH operator and the drag-smoothed continuum, as one table row."""
    case, setup, result = run.case, run.setup, run.result
    m, k = case.scene.medium(case), case.scene.wavenumber(case)
    sph = lin.sph_wave(setup, m, k)
    smooth = lin.drag_smoothed_wave(m, k, setup.model.h)
    row = {"n": case["gas.n"], "h_over_dx": case["kernel.h_factor"], "K": K, "h": setup.model.h,
           "dt": setup.dt, "diverged": result.diverged}
    fom = run.metrics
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


def strongest_resolved_K(decl: dict, resolution: str):
    """The largest K of the config (as written there) with h < c t_s at a resolution as declared (computed,
    no run): the K of claim waves-large-drag, whatever a variation does to h."""
    case = base.load(decl["case"], decl["runs"][run_label(resolution, 0)])
    m0 = case.scene.medium(case)
    h = case["kernel.h_factor"] * (case["domain.xmax"] - case["domain.xmin"]) / case["gas.n"]
    ok = [K for K in decl["config"]["K"]
          if h / (m0.c_no_drag * theory.WaveMedium(m0.c0, m0.theta_g, m0.rho_g, m0.rho_d, K).stopping_time) < 1.0]
    return max(ok, key=float)


def measure(study) -> dict:
    """The dispersion metrics from the declaration's runs; under a variation, those of the claims' runs."""
    decl, cfg = study.decl, study.config
    Ks = [0] + list(cfg["K"])  # as the config writes them (the runs' labels); 0: the zero-drag run
    case = study.load(decl["case"])
    m0 = case.scene.medium(case)
    metrics = {"c_no_drag": float(m0.c_no_drag), "c_infinite_drag": float(m0.c_infinite_drag)}
    complete = all(label in study.runs for label in decl["runs"])
    if not complete:  # a variation: the claims' runs of each resolution it reruns
        for res in resolutions(decl):
            K = strongest_resolved_K(decl, res)
            zero, strong = run_label(res, 0), run_label(res, K)
            if zero in study.runs and strong in study.runs:
                metrics.update(claim_metrics(res, dispersion_row(study.runs[zero], 0.0),
                                             dispersion_row(study.runs[strong], float(K)), m0))
        return metrics

    rows = []
    for res in resolutions(decl):
        for K in Ks:
            r = dispersion_row(study.runs[run_label(res, K)], float(K))
            r["label"] = res
            rows.append(r)
    table = pd.DataFrame(rows)
    study.table("waves_dispersion", table)
    summary = table[["label", "K", "h_over_c_ts", "phase_speed_exact", "phase_speed_sph_linear", "phase_speed",
                     "damping_rate_exact", "damping_rate_sph_linear", "damping_rate", "damping_rel_error"]]
    study.table("waves_dispersion_summary", summary.rename(columns={
        "label": "resolution", "h_over_c_ts": "h/(c t_s)", "phase_speed_exact": "c exact",
        "phase_speed_sph_linear": "c linearised SPH", "phase_speed": "c SPH run", "damping_rate_exact": "γ exact",
        "damping_rate_sph_linear": "γ linearised SPH", "damping_rate": "γ SPH run",
        "damping_rel_error": "γ run / exact − 1"}))

    # Exact lines on a dense grid, and the drag-smoothed continuum of each resolution.
    k = case.scene.wavenumber(case)
    L = case["domain.xmax"] - case["domain.xmin"]
    Kg = np.logspace(np.log10(cfg["K_line"][0]), np.log10(cfg["K_line"][1]), cfg["K_line"][2])
    medium = theory.WaveMedium(m0.c0, m0.theta_g, m0.rho_g, m0.rho_d, Kg)
    mode = theory.wave_mode(medium, k)
    th = {"K": Kg, "phase_speed_exact": mode.phase_speed, "damping_rate_exact": mode.damping_rate}
    for res in resolutions(decl):
        rc = study.runs[run_label(res, 0)].case
        h = rc["kernel.h_factor"] * L / rc["gas.n"]
        th[f"h_over_c_ts_{res}"] = h / (m0.c_no_drag * medium.stopping_time)
        sm = [lin.drag_smoothed_wave(theory.WaveMedium(m0.c0, m0.theta_g, m0.rho_g, m0.rho_d, K), k, h) for K in Kg]
        th[f"phase_speed_smoothed_{res}"] = [s["phase_speed"] for s in sm]
        th[f"damping_rate_smoothed_{res}"] = [s["damping_rate"] for s in sm]
    study.table("waves_dispersion_theory", pd.DataFrame(th))

    bar = cfg["quality_bar_rel"]
    metrics.update({"K": [float(K) for K in cfg["K"]], "wavenumber": k,
                    "t_end": study.runs[run_label(resolutions(decl)[0], 0)].case["time.t_end"],
                    "example_K": float(cfg["K_overdamping_example"]),
                    "amplitude": case["scene.amplitude"], "box_length": L, "wavelengths": case["scene.wavelengths"],
                    "c0": case["gas.c"], "theta_g": m0.theta_g, "rho_d": m0.rho_d, "quality_bar_rel": bar,
                    "resolutions": resolutions(decl)})
    for res in resolutions(decl):
        metrics.update(resolution_metrics(res, table[table.label == res], m0, cfg))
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
    metrics.update(dt_check_metrics(study, table))
    metrics.update(stability_metrics(study, table))
    st = base.paper("waves")["stated_parameters"]
    band = theory.overdamped_band(theory.WaveMedium(st["c0"], st["theta_g"], st["rho_g"], st["rho_d"]))
    metrics["overdamped_band_stated"] = list(band or [])
    return metrics


def claim_metrics(lab: str, zero, strong, m0) -> dict:
    """Claims waves-zero-drag and waves-large-drag at one resolution: the wave without drag against (7.1),
    and at the strongest resolved K against (7.2) and the exact root (rows: a mapping or a table row)."""
    return {
        f"zero_drag_phase_speed_{lab}": float(zero["phase_speed"]),
        f"zero_drag_rel_error_vs_7_1_{lab}": float(zero["phase_speed"] / m0.c_no_drag - 1.0),
        f"zero_drag_rel_error_sph_linear_{lab}": float(zero["phase_speed_sph_linear"] / m0.c_no_drag - 1.0),
        f"strong_resolved_K_{lab}": float(strong["K"]),
        f"strong_resolved_phase_speed_{lab}": float(strong["phase_speed"]),
        f"strong_resolved_phase_speed_exact_{lab}": float(strong["phase_speed_exact"]),
        f"strong_resolved_rel_error_vs_7_2_{lab}": float(strong["phase_speed"] / m0.c_infinite_drag - 1.0),
        f"strong_resolved_rel_error_vs_exact_{lab}": float(strong["phase_rel_error"]),
    }


def resolution_metrics(lab: str, sub: pd.DataFrame, m0, cfg: dict) -> dict:
    """The figures of merit of one resolution: the quality bar where h < c t_s, the limits, the over-damping."""
    bar = cfg["quality_bar_rel"]
    drag = sub[sub.K > 0]
    resolved = drag[(drag.h_over_c_ts < 1.0) & drag.stable]
    zero = sub[sub.K == 0].iloc[0]
    strong = drag[drag.h_over_c_ts < 1.0].sort_values("K").iloc[-1]
    by_K = drag.sort_values("K")
    metrics = {
        f"n_{lab}": int(sub.n.iloc[0]),
        f"h_over_dx_{lab}": float(sub.h_over_dx.iloc[0]),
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
        **claim_metrics(lab, zero, strong, m0),
        f"largest_K_phase_speed_{lab}": float(by_K.phase_speed.iloc[-1]),
        f"largest_K_damping_ratio_{lab}": float(by_K.damping_rate.iloc[-1] / by_K.damping_rate_exact.iloc[-1]),
        f"largest_K_smoothed_damping_ratio_{lab}": float(by_K.damping_rate_smoothed.iloc[-1]
                                                         / by_K.damping_rate_exact.iloc[-1]),
    }
    ex = drag[np.isclose(drag.K, cfg["K_overdamping_example"])].iloc[0]
    metrics.update({
        f"example_K_h_over_c_ts_{lab}": float(ex.h_over_c_ts),
        f"example_K_damping_ratio_{lab}": float(ex.damping_rate / ex.damping_rate_exact),
        f"example_K_damping_ratio_sph_linear_{lab}": float(ex.damping_rate_sph_linear / ex.damping_rate_exact),
        f"example_K_damping_ratio_smoothed_{lab}": float(ex.damping_rate_smoothed / ex.damping_rate_exact),
    })
    # where the measured damping error first exceeds the bar
    d = drag.sort_values("h_over_c_ts")
    over = d[(d.damping_rel_error.abs() > bar) & (d.h_over_c_ts > 1e-2)]
    if len(over):
        metrics[f"h_over_c_ts_first_over_bar_{lab}"] = float(over.h_over_c_ts.iloc[0])
    else:
        base.unmeasured(metrics, f"h_over_c_ts_first_over_bar_{lab}", "no run's damping error exceeds the bar")
    refused = sub[sub.damping_unmeasured.astype(bool) & (sub.K > 0)]
    metrics[f"damping_refused_K_{lab}"] = refused.K.tolist()
    return metrics


def _resolution_of(case, table: pd.DataFrame) -> str:
    """The resolution whose runs have this case's N and h / dx."""
    match = table[(table.n == case["gas.n"]) & (table.h_over_dx == case["kernel.h_factor"])]
    if match.empty:
        raise ValueError(f"waves_dispersion: no resolution has N = {case['gas.n']}, h/dx = {case['kernel.h_factor']}")
    return str(match.label.iloc[0])


def dt_check_metrics(study, table: pd.DataFrame) -> dict:
    """Time-step dependence at one K: the run minus the linearised SPH operator is the time stepping's share."""
    levels = [label for label in _grid(study.decl, "dt_check") if label != "dt_check_exact"]
    runs = [study.runs[label] for label in levels]
    dt_rows = [dispersion_row(run, float(run.case["drag.K"])) for run in runs]
    exact = study.runs["dt_check_exact"]
    exact_row = dispersion_row(exact, float(exact.case["drag.K"]))
    m = {
        "dt_check_K": float(runs[0].case["drag.K"]),
        "dt_check_resolution": _resolution_of(runs[0].case, table),
        "dt_check_courant": [float(run.case["time.courant"]) for run in runs],
        "dt_check_dt_over_ts": [r["dt"] / r["stopping_time"] for r in dt_rows],
        "dt_check_damping_rel_error": [r["damping_rel_error"] for r in dt_rows],
        "dt_check_damping_rel_error_sph_linear": float(dt_rows[0]["damping_rel_error_sph_linear"]),
        "dt_check_time_stepping_share": [r["damping_rel_error"] - r["damping_rel_error_sph_linear"] for r in dt_rows],
        "dt_check_damping_rel_error_exact_drag": exact_row["damping_rel_error"],
        "dt_check_time_stepping_share_exact_drag": exact_row["damping_rel_error"]
        - exact_row["damping_rel_error_sph_linear"],
    }
    share = m["dt_check_time_stepping_share"]
    if share[1] and np.isfinite(share[0] / share[1]):
        m["dt_check_order"] = float(np.log2(abs(share[0] / share[1])))
    else:
        base.unmeasured(m, "dt_check_order", "the time-stepping share does not change between the finest levels")
    return m


def stability_metrics(study, table: pd.DataFrame) -> dict:
    """Long run at the strongest drag: does the section-6 step stay bounded (largest speed over its start)?"""
    runs = [study.runs[label] for label in _grid(study.decl, "stability")]
    m = {}
    for run in runs:
        scheme = run.case["drag.scheme"]
        vmax = [max(np.abs(f.state.gas.v).max(), np.abs(f.state.dust.v).max()) for f in run.frames]
        m[f"stability_growth_{scheme}"] = float(max(vmax) / vmax[0])
        m[f"stability_dt_over_ts_{scheme}"] = float(run.setup.dt / run.case.scene.medium(run.case).stopping_time)
    m.update({"stability_K": float(runs[0].case["drag.K"]), "stability_t_end": float(runs[0].case["time.t_end"]),
              "stability_resolution": _resolution_of(runs[0].case, table),
              "stability_schemes": [run.case["drag.scheme"] for run in runs]})
    return m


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
