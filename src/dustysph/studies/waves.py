"""The wave test: Monaghan (1997), section 7, Fig. 3 -- the Gaussian pulse.

The runs are the declaration's (``workflow/studies/waves.yaml``): the pulse of ``cases/waves.yaml``
with the parameters the paper states (``stated``) and with those that make its numbers consistent
(``consistent``, theta_g = 0.99), and the consistent run with one choice changed each: a small
amplitude, zero drag, the pair order and the drag solve (grid ``drag_variants``), h/dx (grid
``h_sweep``; h = 1.3 dx is the consistent run itself) and the box length, which sets h / (c t_s)
(grid ``box_lengths``); and the stated run in random pair order, the counterfactual of claim
waves-pulse-splits.  Each pulse speed is measured by ``scenes.waves.pulse_track`` beside three
references measured the same way: the exact linear solution of the continuum at the case's K
(``scenes.waves.linear_pulse``), the linearised SPH equations on the same lattice
(``studies.waves_linear``), and the limits (7.1), (7.2).  :func:`measure` returns the metrics of
results/metrics/waves.json and writes the tables waves_pulse, waves_pulse_summary and the Fig. 3
profiles waves_fig3 (drawn by ``dustysph.plots.waves``).

Under a robustness variation only the runs ``robustness.runs`` names are present: each group of
metrics is measured where its runs are (the stated and consistent runs always; the h/dx sweep
only under the variations that rerun it), the rest is unmeasured with the reason.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..theory import waves as theory
from . import base, declaration
from . import waves_linear as lin


def _nan(x):
    return float("nan") if x is None else x


def grid_labels(decl: dict, grid: str) -> list[str]:
    """The run labels of one of the declaration's grids, in its order."""
    return list(declaration.expand_grid(decl["path"], grid, decl["grids"][grid], decl["config"]))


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


def pulse_row(run, label: str) -> tuple[dict, np.ndarray]:
    """One pulse run (``engine.Run``): its measured speeds and the three references, as one table row,
    and the linearised SPH gas velocities at its output times (Fig. 3's reference).

    A speed the fit refuses (``scenes.waves.fit_refusal``) is NaN in the row, with the reason
    under ``unmeasured``.
    """
    case, setup, frames = run.case, run.setup, run.frames
    scene = case.scene
    fom = run.metrics
    times = [f.t for f in frames]
    s0 = setup.state
    v_sph = lin.sph_linear_evolution(setup, s0.gas.v[:, 0], s0.dust.v[:, 0], times)
    sph = scene.pulse_track(case, times, [s0.gas.x[:, 0]] * len(times), list(v_sph))
    m = scene.medium(case)
    track = scene.pulse_track(case, times, [f.state.gas.x[:, 0] for f in frames], [f.state.gas.v[:, 0] for f in frames])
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
        "relative_velocity_max": relative_velocity_max(case, frames),
        "t_fit_first": _nan(fom["fit_t_first"]),
        "t_fit_last": _nan(fom["fit_t_last"]),
        "frames_fitted": fom["n_frames_fitted"],
        "steps": setup.steps,
        "unmeasured": fom.get("pulse_speed__unmeasured", ""),
    }
    return row, v_sph


def h_spread(h_rows: list[dict], ref_row: dict) -> dict:
    """The largest relative change of the speed over h/dx, of the runs and of the linearised SPH operator."""
    c_h = np.array([r["speed"] for r in h_rows])
    c_h_sph = np.array([r["speed_sph_linear"] for r in h_rows])
    return {"h_spread_max_rel": float(np.max(np.abs(c_h / ref_row["speed"] - 1.0))),
            "h_spread_sph_linear_max_rel": float(np.max(np.abs(c_h_sph / ref_row["speed_sph_linear"] - 1.0))),
            "h_sim_vs_sph_linear_max_rel": float(np.max(np.abs(c_h / c_h_sph - 1.0)))}


def _refusals(rows: list[dict]) -> str:
    return "; ".join(f"{r['label']}: {r['unmeasured']}" for r in rows if r["unmeasured"])


def _refuse(m: dict, keys, reason: str) -> None:
    """Turn the non-finite values among ``keys`` into null with ``reason`` (the fit's refusal)."""
    for key in keys:
        if key in m and reason and not (isinstance(m[key], float) and np.isfinite(m[key])):
            base.unmeasured(m, key, reason)


def fig3_rows(label, case, frames, times_wanted, v_sph) -> list[dict]:
    """Profiles of gas and dust velocity at the frames nearest the wanted times, with both linear references."""
    times = np.array([f.t for f in frames])
    picks = sorted({int(np.argmin(np.abs(times - t))) for t in times_wanted})
    x_lin, v_lin = case.scene.linear_pulse(case, times[picks])
    rows = []
    for n, i in enumerate(picks):
        s = frames[i].state
        t = float(times[i])
        for phase, p in (("gas", s.gas), ("dust", s.dust)):
            for x, v in zip(p.x[:, 0], p.v[:, 0]):
                rows.append({"variant": label, "t": t, "curve": phase, "x": x, "v": v})
        for x, v in zip(frames[0].state.gas.x[:, 0], v_sph[i]):  # linear: the particles stay on their sites
            rows.append({"variant": label, "t": t, "curve": "sph_linear", "x": x, "v": v})
        for x, v in zip(x_lin, v_lin[n]):
            rows.append({"variant": label, "t": t, "curve": "linear_theory", "x": x, "v": v})
    return rows


def metric_names(decl: dict | None = None) -> set[str]:
    """The names of results/metrics/waves.json (the same for any configuration)."""
    return set(PULSE_METRICS)


def measure(study) -> dict:
    """The pulse metrics from the declaration's runs (those present: all, or a variation's reruns);
    the tables waves_pulse, waves_pulse_summary and waves_fig3 (the study itself only)."""
    decl = study.decl
    for label in study.runs:  # a diverged run fails the study; under a variation it leaves it unmeasured
        result = study.runs[label].result
        if result.diverged:
            reason = f"waves: pulse run {label} diverged: {result.reason}"
            if study.variation is None:
                raise RuntimeError(reason)
            out = {}
            for key in metric_names(decl):
                base.unmeasured(out, key, reason)
            return out
    rows, v_sph = {}, {}
    for label in study.runs:
        rows[label], v_sph[label] = pulse_row(study.runs[label], label)
    stated, cons = rows["stated"], rows["consistent"]
    metrics = setup_metrics(study.runs["stated"].case, stated, cons)
    metrics.update(run_metrics(stated, cons))
    metrics["t_end_consistent"] = float(study.runs["consistent"].case["time.t_end"])
    if "stated_random_order" in rows:  # claim waves-pulse-splits: the one choice that makes the sweeps symmetric
        metrics["amp_asymmetry_stated_cf"] = rows["stated_random_order"]["amp_asymmetry"]
    refused_consistent = [cons]
    variants = {}
    for name in ("small_amplitude", "zero_drag"):
        if f"consistent_{name}" in rows:
            variants[name] = rows[f"consistent_{name}"]
            refused_consistent.append(variants[name])
    metrics.update(variant_metrics(variants, metrics))
    order_rows = _present(rows, grid_labels(decl, "drag_variants"))
    if order_rows:
        runs = decl["runs"]
        for r in order_rows:  # what each variant changes from the consistent run
            r["variant"] = ", ".join(f"{k} = {v}" for k, v in runs[r["label"]].items()
                                     if runs["consistent"].get(k) != v)
        metrics.update(drag_variant_metrics(order_rows, cons))
    h_rows = _present(rows, grid_labels(decl, "h_sweep"))
    if h_rows:  # the consistent run is the sweep's own h (1.3 dx), in increasing h
        h_rows = sorted(h_rows + [dict(cons)], key=lambda r: r["h_over_dx"])
        for r in h_rows:
            r["label"] = f"consistent_h{declaration.value_text(r['h_over_dx'])}"
        metrics.update(h_metrics(h_rows, cons))
    L_rows = _present(rows, grid_labels(decl, "box_lengths"))
    if L_rows:  # the consistent run's box first: the paper's
        L_rows = [dict(cons)] + L_rows
        for r in L_rows:
            r["label"] = f"consistent_L{declaration.value_text(r['box_length'])}"
        metrics.update(box_metrics(L_rows))
    _refuse(metrics, [k for k in metrics if "stated" in k], _refusals([stated]))
    _refuse(metrics, [k for k in metrics if "consistent" in k], _refusals(refused_consistent))
    _refuse(metrics, [k for k in metrics if k.startswith(("h_", "pulse_speed_h"))], _refusals(h_rows))
    _refuse(metrics, [k for k in metrics if k.startswith("box_")], _refusals(L_rows))
    _refuse(metrics, [k for k in metrics if k.startswith("drag_variant")], _refusals(order_rows))
    if study.variation is None:
        write_tables(study, rows, order_rows, h_rows, L_rows, v_sph)
    return metrics


def _present(rows: dict, labels: list[str]) -> list[dict]:
    """The rows of a group of runs, if every one of them was run (else none)."""
    return [rows[label] for label in labels] if all(label in rows for label in labels) else []


def setup_metrics(case, stated: dict, cons: dict) -> dict:
    """The set-up (the stated run's case), the paper's numbers and the candidate theories of 0.707 and 0.712."""
    paper = base.paper("waves")
    st = paper["stated_parameters"]
    cands = theory.paper_wave_speed_candidates([
        theory.WaveCandidate.from_densities("stated", st["theta_g"], st["rho_g"], st["rho_d"], st["c0"]),
        theory.WaveCandidate.from_densities("consistent", float(cons["theta_g"]), st["rho_g"], st["rho_d"], st["c0"]),
        theory.WaveCandidate("dilute_mass_ratio_1", 1.0, 1.0, st["c0"]),  # theta_d -> 0 at mass ratio 1
    ])
    speeds = {c.candidate.label: c for c in cands}
    L0 = cons["box_length"]
    return {
        "paper_theory_speed": paper["reported"]["theory_speed"],
        "paper_sph_speed": paper["reported"]["sph_speed"],
        "paper_h_variation": paper["reported"]["h_variation"],
        "n_particles_per_phase": int(case["gas.n"]),
        "amplitude": case["scene.amplitude"],
        "width_in_dx": case["scene.width"],
        "theta_g_stated": case["gas.theta"],
        "rho_g": case["gas.rho"],
        "rho_d": case["dust.rho"],
        "c0": case["gas.c"],
        "width_over_h": case["scene.width"] / case["kernel.h_factor"],
        "box_length": L0,
        "dx": L0 / case["gas.n"],
        "h_over_dx": case["kernel.h_factor"],
        "courant": case["time.courant"],
        "K": stated["K"],
        "fit_from_widths": case["scene.fit_from"],
        # theory
        "c_no_drag_stated": speeds["stated"].c_no_drag,
        "c_infinite_drag_stated": speeds["stated"].c_infinite_drag,
        "c_no_drag_consistent": speeds["consistent"].c_no_drag,
        "c_infinite_drag_consistent": speeds["consistent"].c_infinite_drag,
        "c_infinite_drag_dilute_mass_ratio_1": speeds["dilute_mass_ratio_1"].c_infinite_drag,
        "mass_ratio_stated": speeds["stated"].candidate.mass_ratio,
        "mass_ratio_consistent": speeds["consistent"].candidate.mass_ratio,
        "theta_g_consistent": cons["theta_g"],
        "stopping_time_stated": float(theory.WaveMedium(st["c0"], st["theta_g"], st["rho_g"], st["rho_d"],
                                                        stated["K"]).stopping_time),
        "h_over_c_ts_stated": stated["h_over_c_ts"],
        "h_over_c_ts_consistent": cons["h_over_c_ts"],
        "lattice_sound_speed_ratio_h1p3": lin.lattice_sound_speed_ratio(1.3),
        "lattice_ripple_h1p3": lin.lattice_ripple(1.3),
        "lattice_ripple_h1": lin.lattice_ripple(1.0),
    }


def run_metrics(stated: dict, cons: dict) -> dict:
    """The stated and the consistent runs against the paper and the references; Fig. 3's two claims."""
    paper = base.paper("waves")["reported"]
    return {
        # stated parameters
        "pulse_speed_stated": stated["speed"],
        "pulse_speed_stated_right": stated["speed_right"],
        "pulse_speed_stated_left": stated["speed_left"],
        "pulse_speed_stated_linear_theory": stated["speed_linear_theory"],
        "pulse_speed_stated_sph_linear": stated["speed_sph_linear"],
        "rel_error_stated_vs_7_2": stated["rel_error_vs_7_2"],
        # consistent parameters, the paper's set-up otherwise
        "pulse_speed_consistent": cons["speed"],
        "pulse_speed_consistent_right": cons["speed_right"],
        "pulse_speed_consistent_left": cons["speed_left"],
        "pulse_speed_consistent_linear_theory": cons["speed_linear_theory"],
        "pulse_speed_consistent_sph_linear": cons["speed_sph_linear"],
        "rel_error_consistent_vs_7_2": cons["rel_error_vs_7_2"],
        "abs_rel_error_consistent_vs_7_2": abs(cons["rel_error_vs_7_2"]),
        "rel_error_consistent_vs_paper_sph": cons["speed"] / paper["sph_speed"] - 1.0,
        "rel_error_consistent_vs_sph_linear": cons["rel_error_vs_sph_linear"],
        "half_pulse_asymmetry_consistent": (cons["speed_right"] - cons["speed_left"]) / cons["speed"],
        "amp_right_end_consistent": cons["amp_right_end"],
        "amp_right_end_consistent_linear_theory": cons["amp_right_end_linear_theory"],
        "amp_right_end_consistent_sph_linear": cons["amp_right_end_sph_linear"],
        "amp_ratio_consistent_to_linear_theory": cons["amp_right_end"] / cons["amp_right_end_linear_theory"],
        "amp_ratio_stated_to_linear_theory": stated["amp_right_end"] / stated["amp_right_end_linear_theory"],
        "t_fit_first_consistent": cons["t_fit_first"],
        "t_fit_last_consistent": cons["t_fit_last"],
        # Fig. 3: two equal disturbances, gas and dust moving together
        "amp_asymmetry_stated": stated["amp_asymmetry"],
        "amp_asymmetry_consistent": cons["amp_asymmetry"],
        "relative_velocity_max_stated": stated["relative_velocity_max"],
        "relative_velocity_max_consistent": cons["relative_velocity_max"],
    }


def variant_metrics(variants: dict, m: dict) -> dict:
    """The consistent run at a small amplitude (its nonlinearity) and without drag ((7.1))."""
    out = {}
    if "small_amplitude" in variants:
        small = variants["small_amplitude"]
        out.update({"pulse_speed_consistent_small_amplitude": small["speed"], "small_amplitude": small["amplitude"],
                    "half_pulse_asymmetry_small_amplitude":
                        (small["speed_right"] - small["speed_left"]) / small["speed"]})
    if "zero_drag" in variants:
        zero = variants["zero_drag"]
        out.update({"pulse_speed_consistent_zero_drag": zero["speed"],
                    "rel_error_zero_drag_vs_7_1": zero["speed"] / m["c_no_drag_consistent"] - 1.0,
                    "rel_error_zero_drag_vs_sph_linear": zero["rel_error_vs_sph_linear"]})
    return out


def drag_variant_metrics(order_rows: list[dict], cons: dict) -> dict:
    """The pair order and the drag solve: the speed and the asymmetry of the two half-pulses of each."""
    return {"drag_variants": [r["variant"] for r in order_rows],
            "drag_variant_speed": [r["speed"] for r in order_rows],
            "drag_variant_asymmetry": [(r["speed_right"] - r["speed_left"]) / r["speed"] for r in order_rows],
            "drag_variant_speed_spread": float(max(abs(r["speed"] / cons["speed"] - 1.0) for r in order_rows))}


def h_metrics(h_rows: list[dict], cons: dict) -> dict:
    """The speed over h/dx (the paper's "variations of 1%"), of the runs and of the linearised SPH operator."""
    hs = np.array([r["h_over_dx"] for r in h_rows])
    return {"h_factors": hs.tolist(),
            "pulse_speed_h": [r["speed"] for r in h_rows],
            "pulse_speed_h_sph_linear": [r["speed_sph_linear"] for r in h_rows],
            **h_spread(h_rows, cons),
            "h_lattice_sound_speed_ratio": [lin.lattice_sound_speed_ratio(h) for h in hs]}


def box_metrics(L_rows: list[dict]) -> dict:
    """The box length: resolving the stopping length (h / (c t_s) below 1 at the smallest box)."""
    m = {"box_lengths": [r["box_length"] for r in L_rows],
         "box_h_over_c_ts": [r["h_over_c_ts"] for r in L_rows],
         "box_pulse_speed": [r["speed"] for r in L_rows],
         "box_pulse_speed_linear_theory": [r["speed_linear_theory"] for r in L_rows],
         "box_pulse_speed_sph_linear": [r["speed_sph_linear"] for r in L_rows],
         "box_rel_error_vs_linear_theory": [r["rel_error_vs_linear_theory"] for r in L_rows],
         "box_rel_error_vs_sph_linear": [r["rel_error_vs_sph_linear"] for r in L_rows],
         "box_amp_ratio_to_linear_theory": [r["amp_right_end"] / r["amp_right_end_linear_theory"] for r in L_rows]}
    resolved = [r for r in L_rows if r["h_over_c_ts"] < 1.0]
    if resolved:
        best = min(resolved, key=lambda r: r["h_over_c_ts"])
        m.update({f"resolved_{k}": best[v] for k, v in RESOLVED.items()})
    else:
        for k in RESOLVED:
            base.unmeasured(m, f"resolved_{k}", r"no box length of the configuration resolves $h < c\,t_\mathrm{s}$")
    return m


def write_tables(study, rows: dict, order_rows, h_rows, L_rows, v_sph) -> None:
    """Every pulse run (waves_pulse and its summary) and the Fig. 3 profiles (waves_fig3)."""
    cons = rows["consistent"]
    table_rows = [rows["stated"], cons, rows["consistent_small_amplitude"], rows["consistent_zero_drag"]]
    table_rows += order_rows
    table_rows += [r for r in h_rows if r["h_over_dx"] != cons["h_over_dx"]]
    table_rows += [r for r in L_rows if r["box_length"] != cons["box_length"]]
    table = pd.DataFrame(table_rows).drop(columns=["unmeasured"])
    study.table("waves_pulse", table)
    summary = table[["label", "theta_g", "h_over_dx", "box_length", "amplitude", "h_over_c_ts", "c_infinite_drag",
                     "speed_linear_theory", "speed_sph_linear", "speed", "speed_right", "speed_left"]]
    study.table("waves_pulse_summary", summary.rename(columns={
        "label": "run", "theta_g": "θ_g", "h_over_dx": "h/Δx", "box_length": "L", "amplitude": "A/c0",
        "h_over_c_ts": "h/(c t_s)", "c_infinite_drag": "(7.2)", "speed_linear_theory": "exact linear",
        "speed_sph_linear": "linearised SPH", "speed": "SPH run", "speed_right": "right half",
        "speed_left": "left half"}))
    times = study.config["fig3_times"]
    fig3 = []
    for label in ("stated", "consistent"):
        run = study.runs[label]
        fig3 += fig3_rows(label, run.case, run.frames, times[label], v_sph[label])
    study.table("waves_fig3", pd.DataFrame(fig3))


RESOLVED = {"box_length": "box_length", "h_over_c_ts": "h_over_c_ts", "pulse_speed": "speed",
            "speed_linear_theory": "speed_linear_theory", "speed_sph_linear": "speed_sph_linear",
            "rel_error_vs_linear_theory": "rel_error_vs_linear_theory",
            "rel_error_vs_sph_linear": "rel_error_vs_sph_linear"}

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
    "width_in_dx", "width_over_h", "amp_asymmetry_stated", "amp_asymmetry_stated_cf", "amp_asymmetry_consistent",
    "relative_velocity_max_stated", "relative_velocity_max_consistent",
) + tuple(f"resolved_{k}" for k in RESOLVED)
