"""The falling dust layer (Monaghan 1997, section 7, Figs 4-7), its walls, and the kinematic theories.

    python -m dustysph.studies.sedimentation layer  --config workflow/config/sedimentation.yaml --out results
    python -m dustysph.studies.sedimentation walls  --config workflow/config/sedimentation.yaml --out results
    python -m dustysph.studies.sedimentation figure --config workflow/config/sedimentation.yaml --out results

``layer`` runs the layer in every variant the report needs (the paper's rest
start with dust density by continuity or summation; the equilibrium starts;
the small-eta and h = 1.5 dp variants), computes the kinematic (Kynch)
theories for constant DeltaV (the paper's) and for the constant K actually
used, and writes

* results/metrics/sedimentation.json          the numbers the claims and the report quote
* results/tables/sedimentation_runs.csv       one row of numbers per run (sedimentation_summary.csv: a few)
* results/tables/sedimentation_frames.csv     particles at t = 0, 0.161, 0.166, 0.433
* results/tables/sedimentation_series.csv     layer edges, DeltaV and gas velocity against time
* results/tables/sedimentation_kynch.csv      the theories' front and rear against time
* results/tables/sedimentation_profiles.csv   the theories' theta_d(x) at t = 0.433
* results/tables/sedimentation_gradient.csv   local gas density gradient at t = 0.161 against (7.7).

``walls`` runs the atmosphere without dust (the walls' test) with the chosen
walls and the alternatives, writing results/metrics/sedimentation_walls.json
and results/tables/sedimentation_walls.csv.  ``figure`` draws every figure
from those tables.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from .. import kernel, paths
from ..scenes import sedimentation as scene
from ..theory import sedimentation as theory
from . import base

SERIES_EVERY = 5  # time series sampled every 5 steps
# "Moves as a unit with sharp front and rear": thickness within 5 % of the initial one (a rear fan
# spreading at 2 DeltaV t would double it by t = 0.1) and the five outermost particles at each edge no
# more than 1.5 interior spacings apart on average (a shock is one spacing; a fan spreads them).
UNIT_THICKNESS = 0.05
UNIT_SPREAD = 1.5
# The compact table the report shows (the full one is sedimentation_runs.csv).
SUMMARY_COLUMNS = ["run", "delta_v", "delta_v_76", "delta_v_late_ratio", "v_gas_layer", "v_gas_quasi_static",
                   "rear", "rear_constant_dv", "rear_constant_k", "follows", "thickness_ratio", "rear_kink",
                   "grad_inside", "grad_inside_theory"]


def _variants(cfg: dict) -> dict:
    eta = cfg["eta2_small"]
    return {
        "rest": {},
        "rest_summation": {"dust.density": "summation"},
        "equilibrium": {"scene.start": "equilibrium"},
        "equilibrium_quasi_static": {"scene.start": "equilibrium", "scene.equilibrium_gas_velocity": "quasi_static"},
        "equilibrium_summation": {"scene.start": "equilibrium", "dust.density": "summation"},
        "rest_eta_small": {"drag.eta2": eta},
        "equilibrium_eta_small": {"scene.start": "equilibrium", "drag.eta2": eta},
        "rest_h_alt": {"kernel.h_factor": cfg["h_factor_alt"]},
    }


def _wall_variants(cfg: dict) -> dict:
    return {
        "hydrostatic": {"dust.n": 0},
        "mirror": {"dust.n": 0, "scene.wall_ghosts": "mirror"},
        "equal_mass": {"dust.n": 0, "scene.gas_lattice": "equal_mass"},
        "h_alt": {"dust.n": 0, "kernel.h_factor": cfg["h_factor_alt"]},
    }


# ---------------------------------------------------------------------------
# Measurements on one frame
# ---------------------------------------------------------------------------


def frame_at(frames, t):
    """The output frame nearest to time t."""
    return min(frames, key=lambda f: abs(f[1] - t))[2]


def edge_spread(x_sorted, k=4):
    """Distance spanned by the k + 1 outermost particles at each end over k interior-median spacings.

    1 for an edge as sharp as the particles allow; larger where the edge spreads into a fan.
    Returns (front, rear).
    """
    dx = np.diff(x_sorted)
    ref = np.median(dx[k:-k]) if dx.size > 2 * k + 2 else np.median(dx)
    return float((x_sorted[k] - x_sorted[0]) / (k * ref)), float((x_sorted[-1] - x_sorted[-1 - k]) / (k * ref))


def rear_kink(state, k=5):
    """Largest relative excess of rhohat_d among the k rearmost dust particles over the interior median."""
    order = np.argsort(state.dust.x[:, 0])
    rh = state.dust.rhohat[order]
    return float(rh[-k:].max() / np.median(rh[k:-k]) - 1.0)


def gas_gradient(case, setup, frames, t):
    """Fitted d rho_g/dx inside and outside the layer at the frame nearest t, and the theories.

    Inside: gas particles more than 2h inside the outermost dust particles.  Outside: the gas
    more than 2h from the layer and from the walls, below and above it (one common slope).
    rho_g = rhohat/theta is the intrinsic density (P = c^2 rho_g).  Theories, averaged over the
    same particles: (7.7), -g (rhohat_g + rhohat_d)/c^2, with rhohat_d the SPH dust field at the
    gas particles; -g rhohat_g/c^2 outside; and the momentum balance of the mixture when it is
    not in its terminal state, c^2 d rho_g/dx = -g (rhohat_g + rhohat_d) - rhohat_g a_g - rhohat_d a_d
    (drag cancels between the phases), with the accelerations a_g, a_d measured from the frames
    two steps either side.
    """
    g, c = case["gravity.g"], case["gas.c"]
    h, h2 = setup.model.h, kernel.SUPPORT * setup.model.h
    i = min(range(len(frames)), key=lambda k: abs(frames[k][1] - t))
    state = frames[i][2]
    before, after = frames[max(i - 2, 0)], frames[min(i + 2, len(frames) - 1)]
    dt = after[1] - before[1]
    gas, dust = state.gas, state.dust
    x = gas.x[:, 0]
    rho = gas.rhohat / gas.theta
    lo, hi = dust.x[:, 0].min(), dust.x[:, 0].max()
    inside = (x > lo + h2) & (x < hi - h2)
    outside = ((x > case["domain.xmin"] + h2) & (x < lo - h2)) | ((x > hi + h2) & (x < case["domain.xmax"] - h2))
    rhohat_d = scene.smoothed(x, dust.x[:, 0], dust.m, h)
    a_g = (after[2].gas.v[:, 0] - before[2].gas.v[:, 0]) / dt
    a_d = (after[2].dust.v[:, 0] - before[2].dust.v[:, 0]) / dt
    rhohat_d_a_d = scene.smoothed(x, dust.x[:, 0], dust.m * a_d, h)
    below, above = outside & (x < lo), outside & (x > hi)
    Xo = np.column_stack([x[outside], below[outside].astype(float), above[outside].astype(float)])
    dyn = -(g * (gas.rhohat + rhohat_d) + gas.rhohat * a_g + rhohat_d_a_d) / c**2
    return {
        "grad_inside": float(np.polyfit(x[inside], rho[inside], 1)[0]),
        "grad_inside_theory": float(np.mean(-g * (gas.rhohat[inside] + rhohat_d[inside]) / c**2)),
        "grad_inside_dynamic": float(np.mean(dyn[inside])),
        "grad_outside": float(np.linalg.lstsq(Xo, rho[outside], rcond=None)[0][0]),
        "grad_outside_theory": float(np.mean(-g * gas.rhohat[outside] / c**2)),
        "grad_outside_dynamic": float(np.mean(dyn[outside])),
        "n_inside": int(inside.sum()),
        "grad_time": float(state.t),
    }


def local_gradient_rows(case, setup, state, run):
    """Finite-difference d rho_g/dx between neighbouring gas particles and (7.7) at their midpoints."""
    g, c = case["gravity.g"], case["gas.c"]
    gas, dust = state.gas, state.dust
    x = gas.x[:, 0]
    rho = gas.rhohat / gas.theta
    xm = 0.5 * (x[1:] + x[:-1])
    rhohat_d = scene.smoothed(xm, dust.x[:, 0], dust.m, setup.model.h)
    rhohat_g = np.interp(xm, x, gas.rhohat)
    return pd.DataFrame({"run": run, "t": state.t, "x": xm, "grad": np.diff(rho) / np.diff(x),
                         "grad_theory": -g * (rhohat_g + rhohat_d) / c**2,
                         "grad_theory_no_dust": -g * rhohat_g / c**2})


def quasi_static_velocity(case, setup, state, X):
    """The quasi-static compressible gas velocity (scenes.sedimentation) for the dust as it is in ``state``."""
    h, rho_d = setup.model.h, case["dust.rho"]
    gas, dust = state.gas, state.dust
    xd = dust.x[:, 0]
    rhohat_dX = scene.smoothed(X, xd, dust.m, h)
    J = scene.smoothed(X, xd, dust.m * dust.v[:, 0], h)
    rho_gX = scene.shepard(X, gas, gas.rhohat / gas.theta, h)
    lam = case["gravity.g"] / case["gas.c"] ** 2
    F, _ = scene.quasi_static_gas_flux(X, 1.0 - rhohat_dX / rho_d, rho_gX, J, rho_d, lam)
    return np.interp(gas.x[:, 0], X, F) / gas.rhohat


# ---------------------------------------------------------------------------
# Kinematic theories
# ---------------------------------------------------------------------------


def mass_quantiles(x_edges, theta, q):
    """Positions below which a fraction q of the dust volume lies (theta cell averages on x_edges)."""
    C = np.concatenate([[0.0], np.cumsum(theta * np.diff(x_edges))])
    return np.interp(np.asarray(q) * C[-1], C, x_edges)


def kynch_theories(case, cfg, t_grid, q, t_profile):
    """Quantile positions [len(t_grid), len(q)] of the constant-DeltaV (analytic) and constant-K (Godunov)
    solutions for the case's top-hat layer, and both profiles theta_d(x) at the grid time nearest t_profile.

    Parameters from (7.6) with theta_hat = dust.theta and rho_g (7.8) at the layer's centre.
    """
    g, c, K, rho_d = case["gravity.g"], case["gas.c"], case["drag.K"], case["dust.rho"]
    lo, hi, th = case["scene.layer_bottom"], case["scene.layer_top"], case["dust.theta"]
    xmin, xmax = case["domain.xmin"], case["domain.xmax"]
    rho_g = float(theory.hydrostatic_gas_density(0.5 * (lo + hi), g, c, case["gas.rho"]))
    dv = float(theory.terminal_relative_velocity(th, g, rho_d, rho_g, K))
    A = float(theory.drag_velocity_scale(g, rho_d, rho_g, K))
    n = cfg["godunov_cells"]
    edges = np.linspace(xmin, xmax, n + 1)
    xc = 0.5 * (edges[1:] + edges[:-1])
    # constant DeltaV: exact, averaged over 8 sub-points per cell
    sub = (np.arange(n * 8) + 0.5) / (n * 8) * (xmax - xmin) + xmin
    layer_dv = theory.top_hat_constant_dv(th, dv, lo, hi)
    q_dv, q_k = [], []
    theta = theory.top_hat_cell_averages(n, th, lo, hi, xmin, xmax)
    t_prev, profile = 0.0, None
    flux = lambda s: theory.kynch_flux_constant_k(s, A)  # noqa: E731
    speed = lambda s: theory.kynch_speed_constant_k(s, A)  # noqa: E731
    for t in t_grid:
        th_dv = layer_dv.theta(sub, t).reshape(n, 8).mean(1) if t > 0 else theory.top_hat_cell_averages(
            n, th, lo, hi, xmin, xmax)
        q_dv.append(mass_quantiles(edges, th_dv, q))
        if t > t_prev:
            theta = theory.solve_godunov(theta, t - t_prev, flux, speed, x_min=xmin, x_max=xmax).theta
            t_prev = t
        q_k.append(mass_quantiles(edges, theta, q))
        if profile is None or abs(t - t_profile) < abs(profile[0] - t_profile):
            profile = (t, th_dv.copy(), theta.copy())
    layer_k = theory.top_hat_constant_k(th, A, lo, hi)
    return {"q_dv": np.array(q_dv), "q_k": np.array(q_k), "x": xc, "profile": profile,
            "delta_v": dv, "A": A, "t_interaction_k": layer_k.t_interaction, "layer_k": layer_k, "edges": edges}


_KYNCH_CACHE: dict = {}


def _kynch_cached(case, cfg, t_grid, q, t_profile):
    """kynch_theories, computed once per set of the parameters it reads (the robustness reruns share them)."""
    key = (tuple(case[k] for k in ("gravity.g", "gas.c", "drag.K", "dust.rho", "scene.layer_bottom",
                                    "scene.layer_top", "dust.theta", "domain.xmin", "domain.xmax", "gas.rho")),
           cfg["godunov_cells"], tuple(np.round(t_grid, 12)), tuple(q), round(t_profile, 12))
    if key not in _KYNCH_CACHE:
        _KYNCH_CACHE[key] = kynch_theories(case, cfg, t_grid, q, t_profile)
    return _KYNCH_CACHE[key]


def effective_time(t, start, tau):
    """Kinematic time: the distance a particle from rest has fallen over its terminal speed.

    From rest, v = -V (1 - e^{-t/tau}) with tau = rhohat_d/K, so x = -V (t - tau (1 - e^{-t/tau})).
    The kinematic theories assume the terminal speed from t = 0; comparing them at this time removes
    the acceleration phase.  For an equilibrium start it is t.
    """
    t = np.asarray(t, dtype=float)
    return t if start == "equilibrium" else t - tau * (1.0 - np.exp(-t / tau))


# ---------------------------------------------------------------------------
# The layer study
# ---------------------------------------------------------------------------


ROW_KEYS = ("start", "dust_density", "eta2", "h_factor", "delta_v", "delta_v_76", "delta_v_ratio", "delta_v_late",
            "delta_v_76_late", "delta_v_late_ratio", "v_gas_layer", "v_gas_710", "v_gas_quasi_static",
            "v_gas_rms_vs_quasi_static", "v_dust", "v_dust_711", "front", "rear", "front_constant_dv",
            "rear_constant_dv", "front_constant_k", "rear_constant_k", "rms_vs_constant_dv", "rms_vs_constant_k",
            "follows", "thickness_ratio", "front_spread", "rear_spread", "rear_kink", "interior_scatter",
            "rhohat_d_min", "rhohat_d_max", "grad_inside", "grad_inside_theory", "grad_inside_dynamic",
            "grad_outside", "grad_outside_theory", "grad_outside_dynamic", "n_inside", "grad_time",
            "momentum_budget_rel", "wall_reflections", "v_gas_max_run")
PER_RUN_DERIVED = ("follows_constant_dv", "follows_constant_k", "moves_as_unit", "rear_kink_clean",
                   "rear_minus_constant_dv", "rear_minus_constant_k")
GRADIENT_RUNS = ("rest", "equilibrium_quasi_static", "rest_eta_small", "rest_summation")
GRADIENT_DERIVED = ("grad_inside_rel_error", "grad_outside_rel_error", "grad_inside_vs_dynamic",
                    "grad_inside_magnitude", "grad_inside_theory_magnitude", "grad_outside_magnitude",
                    "grad_outside_theory_magnitude")
LAYER_METRICS = ("eta_bias_sph", "eta_bias_sph_small", "godunov_check_time", "godunov_vs_exact_constant_k_max",
                 "kynch_A", "kynch_constant_dv_fan_width_final", "kynch_delta_v", "kynch_t_interaction_constant_k",
                 "momentum_budget_rel_max", "paper_gradient_inside", "paper_gradient_inside_theory",
                 "paper_gradient_outside", "paper_rear_kink", "relaxation_factor_final", "tau_dust", "times",
                 "equilibrium_delta_v_late_vs_eta_bias", "rest_delta_v_rel_error", "equilibrium_delta_v_late_rel_error",
                 "equilibrium_eta_small_delta_v_late_rel_error", "equilibrium_quasi_static_v_gas_minus_quasi_static",
                 "rest_v_gas_over_710", "equilibrium_v_gas_over_710", "equilibrium_quasi_static_v_gas_over_710")
WALL_METRICS = ("v_max_over_c", "t_end")
WALL_PER_RUN = ("residual_acceleration_max", "v_max", "diverged", "momentum_budget_rel")


def declared_metrics(config: dict) -> dict[str, set[str]]:
    """The names this module writes, per metrics file (the run names come from the configuration)."""
    cfg = config["sedimentation"]
    names = list(_variants(cfg))
    layer = set(LAYER_METRICS) | base.declare("{r}_{k}", r=names, k=ROW_KEYS + PER_RUN_DERIVED)
    layer |= base.declare("{r}_{k}", r=[n for n in GRADIENT_RUNS if n in names], k=GRADIENT_DERIVED)
    walls = set(WALL_METRICS) | base.declare("{r}_{k}", r=list(_wall_variants(cfg)), k=WALL_PER_RUN)
    return {"sedimentation": layer, "sedimentation_walls": walls}


def run_layer(cfg: dict, out: Path) -> dict:
    L = compute_layer(cfg)
    M, rows, case0, kyn = L["metrics"], L["rows"], L["case0"], L["kyn"]
    base.write_metrics(out, "sedimentation", M, declared_metrics({"sedimentation": cfg})["sedimentation"])
    base.write_csv(paths.table_file("sedimentation_runs", out), pd.DataFrame(rows))
    summary = pd.DataFrame(rows)[SUMMARY_COLUMNS]
    numeric = summary.select_dtypes("number").columns
    summary[numeric] = summary[numeric].apply(lambda col: [float(f"{v:.4g}") for v in col])
    base.write_csv(paths.table_file("sedimentation_summary", out), summary)
    base.write_csv(paths.table_file("sedimentation_frames", out), pd.concat(L["frames_rows"], ignore_index=True))
    base.write_csv(paths.table_file("sedimentation_series", out), pd.DataFrame(L["series_rows"]))
    base.write_csv(paths.table_file("sedimentation_kynch", out), L["kyn_table"])
    t_prof, th_dv, th_k = kyn["profile"]
    th = case0["dust.theta"]
    base.write_csv(paths.table_file("sedimentation_profiles", out),
                   pd.DataFrame({"x": kyn["x"], "t_kinematic": t_prof, "constant_dv": th_dv / th,
                                 "constant_k": th_k / th}))
    base.write_csv(paths.table_file("sedimentation_gradient", out), pd.concat(L["grad_rows"], ignore_index=True))
    return M


def compute_layer(cfg: dict, names=None, extra: dict | None = None) -> dict:
    """Run the layer variants ``names`` (default: all), each with the overrides ``extra`` on top of its own,
    and measure them; the metrics of results/metrics/sedimentation.json that those runs determine."""
    case_path = cfg["case"]
    times = cfg["times"]
    t_fig7, t_fig4, t_end = times
    M, rows, frames_rows, series_rows, grad_rows = {}, [], [], [], []
    runs = {}
    for name, ov in _variants(cfg).items():
        if names is not None and name not in names:
            continue
        case, setup, result = base.run(case_path, {**ov, **(extra or {})})
        if result.diverged:
            raise RuntimeError(f"sedimentation: run {name} {extra or ''} diverged: {result.reason}")
        runs[name] = (case, setup, result)

    first = next(iter(runs))
    case0 = runs[first][0]
    q = (np.arange(case0["dust.n"]) + 0.5) / case0["dust.n"]  # one mass quantile per dust particle
    tau = case0["dust.theta"] * case0["dust.rho"] / case0["drag.K"]
    t_out = np.array([f[1] for f in runs[first][2].frames])
    t_kin = np.unique(np.concatenate([t_out, effective_time(t_out, "rest", tau)]))
    kyn = _kynch_cached(case0, cfg, t_kin, q, float(effective_time(t_end, "rest", tau)))
    kyn_rows = []
    for i, t in enumerate(t_kin):
        kyn_rows.append({"t_kinematic": t, "front_constant_dv": kyn["q_dv"][i, 0], "rear_constant_dv": kyn["q_dv"][i, -1],
                         "median_constant_dv": np.interp(0.5, q, kyn["q_dv"][i]),
                         "front_constant_k": kyn["q_k"][i, 0], "rear_constant_k": kyn["q_k"][i, -1],
                         "median_constant_k": np.interp(0.5, q, kyn["q_k"][i])})
    kyn_table = pd.DataFrame(kyn_rows)
    M["kynch_delta_v"] = kyn["delta_v"]
    M["kynch_A"] = kyn["A"]
    M["kynch_t_interaction_constant_k"] = kyn["t_interaction_k"]
    M["kynch_constant_dv_fan_width_final"] = 2.0 * kyn["delta_v"] * case0["dust.theta"] * t_end
    # Godunov against the analytic constant-K solution before the waves interact (a check of the reference).
    t_chk = 0.9 * kyn["t_interaction_k"]
    i_chk = int(np.argmin(np.abs(t_kin - t_chk)))
    exact_q = mass_quantiles(kyn["edges"], kyn["layer_k"].theta(
        kyn["x"], t_kin[i_chk]), q)
    M["godunov_vs_exact_constant_k_max"] = float(np.abs(kyn["q_k"][i_chk] - exact_q).max())
    M["godunov_check_time"] = float(t_kin[i_chk])

    X = np.linspace(case0["domain.xmin"], case0["domain.xmax"], 4001)
    for name, (case, setup, result) in runs.items():
        frames = result.frames
        start = case["scene.start"]
        final = frames[-1][2]
        ls = scene.layer_state(case, setup, final)
        mb = scene.momentum_budget(setup, frames)
        gr = gas_gradient(case, setup, frames, t_fig7)
        xs = np.sort(final.dust.x[:, 0])
        front_spread, rear_spread = edge_spread(xs)
        x0 = np.sort(frames[0][2].dust.x[:, 0])
        # SPH edges against both theories at kinematic time
        t_eff = float(effective_time(final.t, start, tau))
        q_dv = np.array([np.interp(t_eff, t_kin, kyn["q_dv"][:, k]) for k in range(q.size)])
        q_k = np.array([np.interp(t_eff, t_kin, kyn["q_k"][:, k]) for k in range(q.size)])
        # the rear half of the layer, where the two theories differ (rear shock against rear fan)
        rear_half = slice(q.size // 2, None)
        rms_dv = float(np.sqrt(np.mean((xs - q_dv)[rear_half] ** 2)))
        rms_k = float(np.sqrt(np.mean((xs - q_k)[rear_half] ** 2)))
        v_qs = quasi_static_velocity(case, setup, final, X)
        x_g = final.gas.x[:, 0]
        h2 = kernel.SUPPORT * setup.model.h
        in_layer = (x_g > xs[0] + h2) & (x_g < xs[-1] - h2)
        sampled = frames[::SERIES_EVERY] + ([frames[-1]] if (len(frames) - 1) % SERIES_EVERY else [])
        states = [(t, s, scene.layer_state(case, setup, s)) for _, t, s in sampled]
        # DeltaV averaged over the second half of the run (the particles' noise averaged out)
        late = [st for t, _, st in states if t >= 0.5 * t_end]
        dv_late = np.mean([st["delta_v_interior"] for st in late])
        dv_th_late = np.mean([st["delta_v_theory_interior"] for st in late])
        order = np.argsort(final.dust.x[:, 0])
        rh_int = final.dust.rhohat[order][5:-5]
        r = {
            "run": name, "start": start, "dust_density": case["dust.density"], "eta2": case["drag.eta2"],
            "h_factor": case["kernel.h_factor"],
            "delta_v": ls["delta_v_interior"], "delta_v_76": ls["delta_v_theory_interior"],
            "delta_v_ratio": ls["delta_v_interior"] / ls["delta_v_theory_interior"],
            "delta_v_late": dv_late, "delta_v_76_late": dv_th_late, "delta_v_late_ratio": dv_late / dv_th_late,
            "v_gas_layer": ls["v_gas_layer"], "v_gas_710": ls["v_gas_theory_layer"],
            "v_gas_quasi_static": float(v_qs[in_layer].mean()),
            "v_gas_rms_vs_quasi_static": float(np.sqrt(np.mean((final.gas.v[:, 0] - v_qs) ** 2))),
            "v_dust": ls["v_dust_interior"], "v_dust_711": ls["v_dust_theory_interior"],
            "front": float(xs[0]), "rear": float(xs[-1]),
            "front_constant_dv": float(q_dv[0]), "rear_constant_dv": float(q_dv[-1]),
            "front_constant_k": float(q_k[0]), "rear_constant_k": float(q_k[-1]),
            "rms_vs_constant_dv": rms_dv, "rms_vs_constant_k": rms_k,
            # which theory: the one whose rear (where they differ: shock against fan) is nearer
            "follows": "constant_dv" if abs(xs[-1] - q_dv[-1]) < abs(xs[-1] - q_k[-1]) else "constant_k",
            "thickness_ratio": float((xs[-1] - xs[0]) / (x0[-1] - x0[0])),
            "front_spread": front_spread, "rear_spread": rear_spread,
            "rear_kink": rear_kink(final),
            "interior_scatter": float(np.abs(rh_int / np.median(rh_int) - 1.0).max()),
            "rhohat_d_min": ls["rhohat_dust_min"], "rhohat_d_max": ls["rhohat_dust_max"],
            **gr,
            "momentum_budget_rel": mb["momentum_budget_rel"], "wall_reflections": mb["wall_reflections"],
            "v_gas_max_run": float(max(np.abs(f[2].gas.v[:, 0]).max() for f in frames)),
        }
        rows.append(r)
        for key, val in r.items():
            if key not in ("run",):
                M[f"{name}_{key}"] = val
        # tables for the figures
        for label, t in (("0", 0.0), ("fig7", t_fig7), ("fig4", t_fig4), ("fig5_6", t_end)):
            s = frame_at(frames, t)
            for ph, p in (("gas", s.gas), ("dust", s.dust)):
                frames_rows.append(pd.DataFrame({"run": name, "frame": label, "t": s.t, "phase": ph,
                                                 "x": p.x[:, 0], "v": p.v[:, 0], "rhohat": p.rhohat,
                                                 "theta": p.theta,
                                                 "v_quasi_static": v_qs if (ph == "gas" and label == "fig5_6")
                                                 else np.nan}))
        for t, s, st in states:
            series_rows.append({"run": name, "t": t, "t_kinematic": float(effective_time(t, start, tau)),
                                "front": float(s.dust.x[:, 0].min()), "rear": float(s.dust.x[:, 0].max()),
                                "delta_v": st["delta_v_interior"], "delta_v_76": st["delta_v_theory_interior"],
                                "v_gas_layer": st["v_gas_layer"], "v_gas_max": st["v_gas_max_abs"]})
        if name in ("rest", "equilibrium_quasi_static"):
            grad_rows.append(local_gradient_rows(case, setup, frame_at(frames, t_fig7), name))

    # Headline numbers and derived comparisons (those the runs made determine).
    have = set(runs)
    if "rest" in have:
        M["eta_bias_sph"] = eta_bias(case0, runs["rest"][1])
        M["rest_delta_v_rel_error"] = M["rest_delta_v_ratio"] - 1.0
        M["rest_v_gas_over_710"] = M["rest_v_gas_layer"] / M["rest_v_gas_710"]
    if "rest_eta_small" in have:
        M["eta_bias_sph_small"] = eta_bias(runs["rest_eta_small"][0], runs["rest_eta_small"][1])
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
    for name in (n for n in GRADIENT_RUNS if n in have):
        M[f"{name}_grad_inside_rel_error"] = M[f"{name}_grad_inside"] / M[f"{name}_grad_inside_theory"] - 1.0
        M[f"{name}_grad_outside_rel_error"] = M[f"{name}_grad_outside"] / M[f"{name}_grad_outside_theory"] - 1.0
        M[f"{name}_grad_inside_vs_dynamic"] = M[f"{name}_grad_inside"] / M[f"{name}_grad_inside_dynamic"] - 1.0
        for key in ("grad_inside", "grad_inside_theory", "grad_outside", "grad_outside_theory"):
            M[f"{name}_{key}_magnitude"] = abs(M[f"{name}_{key}"])
    for name in runs:
        M[f"{name}_follows_constant_dv"] = int(M[f"{name}_follows"] == "constant_dv")
        M[f"{name}_follows_constant_k"] = int(M[f"{name}_follows"] == "constant_k")
        M[f"{name}_moves_as_unit"] = int(abs(M[f"{name}_thickness_ratio"] - 1.0) < UNIT_THICKNESS
                                         and max(M[f"{name}_front_spread"], M[f"{name}_rear_spread"]) < UNIT_SPREAD)
        M[f"{name}_rear_minus_constant_dv"] = M[f"{name}_rear"] - M[f"{name}_rear_constant_dv"]
        M[f"{name}_rear_minus_constant_k"] = M[f"{name}_rear"] - M[f"{name}_rear_constant_k"]
        # A kink the interior scatter could make is no measured kink: refuse it rather than quote the noise.
        kink, scatter = M[f"{name}_rear_kink"], M[f"{name}_interior_scatter"]
        if abs(kink) > scatter:
            M[f"{name}_rear_kink_clean"] = kink
        else:
            base.unmeasured(M, f"{name}_rear_kink_clean",
                            f"the rear excess {100 * kink:.3g} % lies within the {100 * scatter:.3g} % scatter of "
                            "the interior densities: no kink can be told from the noise")
    fig7 = base.paper("sedimentation")["fig7"]
    M["paper_gradient_inside"] = fig7["gradient_inside"]
    M["paper_gradient_inside_theory"] = fig7["gradient_inside_theory"]
    M["paper_gradient_outside"] = fig7["gradient_outside"]
    M["paper_rear_kink"] = base.paper("sedimentation")["fig6"]["rear_kink"]
    M["momentum_budget_rel_max"] = max(r["momentum_budget_rel"] for r in rows)
    M["times"] = times
    M["tau_dust"] = tau
    return {"metrics": M, "rows": rows, "frames_rows": frames_rows, "series_rows": series_rows,
            "grad_rows": grad_rows, "kyn_table": kyn_table, "kyn": kyn, "case0": case0}


def eta_bias(case, setup):
    """1/<S>: the factor by which the r^2/(r^2 + eta^2) clipping of (2.17) raises the terminal DeltaV.

    S(x) = sum_a (m_a/rhohat_a) W_aj r^2/(r^2 + eta^2) is the SPH drag sum of a dust particle at x
    (``theory.drag.summed_drag_rate`` times rhohat_d/K); a particle moving through the gas lattice
    faster than it relaxes (the gas spacing is crossed in 0.01, tau = 0.1) feels its mean <S> over
    one lattice spacing, so its terminal DeltaV is (7.6)/<S>.
    """
    from ..theory.drag import summed_drag_rate

    gas = setup.state.gas
    x = gas.x[:, 0]
    i = int(np.argmin(np.abs(x - 0.5 * (case["scene.layer_bottom"] + case["scene.layer_top"]))))
    phases = np.linspace(x[i], x[i + 1], 2001)[:-1]
    S = [summed_drag_rate(p, x, gas.m, gas.rhohat, 1.0, 1.0, setup.model.h, 1, case["drag.eta2"]) for p in phases]
    return float(1.0 / np.mean(S))


# ---------------------------------------------------------------------------
# The walls study
# ---------------------------------------------------------------------------


def run_walls(cfg: dict, out: Path) -> dict:
    M, series = compute_walls(cfg)
    base.write_metrics(out, "sedimentation_walls", M,
                       declared_metrics({"sedimentation": cfg})["sedimentation_walls"])
    base.write_csv(paths.table_file("sedimentation_walls", out), pd.concat(series, ignore_index=True))
    return M


def compute_walls(cfg: dict, names=None, extra: dict | None = None):
    """The dust-free atmosphere in each wall variant ``names`` (default: all), with the overrides ``extra``
    under the variant's own (dust.n = 0 stays: a refinement of the layer's particle counts must not put
    dust into the walls' test)."""
    M, series = {}, []
    for name, ov in _wall_variants(cfg).items():
        if names is not None and name not in names:
            continue
        case, setup, result = base.run(cfg["case"], {**(extra or {}), **ov})
        s0 = setup.state
        rates = setup.model.explicit_rates(s0)
        a = rates.a_g[:, 0] + setup.model.gravity[0]
        vmax = [float(np.abs(f[2].gas.v[:, 0]).max()) for f in result.frames]
        M[f"{name}_residual_acceleration_max"] = float(np.abs(a).max())
        M[f"{name}_v_max"] = max(vmax)
        M[f"{name}_diverged"] = int(result.diverged)
        mb = scene.momentum_budget(setup, result.frames)
        M[f"{name}_momentum_budget_rel"] = mb["momentum_budget_rel"]
        series.append(pd.DataFrame({"run": name, "t": [f[1] for f in result.frames], "v_max": vmax}))
    if "hydrostatic_v_max" in M:
        M["v_max_over_c"] = M["hydrostatic_v_max"] / case["gas.c"]
    M["t_end"] = float(result.frames[-1][1])
    return M, series


# ---------------------------------------------------------------------------
# Figures (read the tables only)
# ---------------------------------------------------------------------------


def figures(cfg: dict, out: Path) -> None:
    plt = base.mpl()
    tables, figs = paths.tables_dir(out), paths.figures_dir(out)
    fr = pd.read_csv(tables / "sedimentation_frames.csv")
    se = pd.read_csv(tables / "sedimentation_series.csv")
    ky = pd.read_csv(tables / "sedimentation_kynch.csv")
    pr = pd.read_csv(tables / "sedimentation_profiles.csv")
    gr = pd.read_csv(tables / "sedimentation_gradient.csv")
    wa = pd.read_csv(tables / "sedimentation_walls.csv")
    offset = float(cfg["velocity_offset"])

    def sel(run, frame, phase):
        d = fr[(fr.run == run) & (fr.frame == frame) & (fr.phase == phase)]
        return d.sort_values("x")

    # Figs 4 and 6: densities at t = 0.166 and 0.433.
    for label, fname in (("fig4", "sedimentation_fig4"), ("fig5_6", "sedimentation_fig6")):
        fig, ax = plt.subplots()
        g, d = sel("rest", label, "gas"), sel("rest", label, "dust")
        g0, d0 = sel("rest", "0", "gas"), sel("rest", "0", "dust")
        ax.plot(g0.x, g0.rhohat / g0.theta, color="0.6", lw=0.8, ls="--", label="gas, t = 0")
        ax.plot(d0.x, d0.rhohat, color="0.6", lw=0.8, ls=":", label="dust, t = 0")
        ax.plot(g.x, g.rhohat / g.theta, ".-", ms=3, lw=0.8, label="gas ρ_g")
        ax.plot(d.x, d.rhohat, "o-", ms=3, lw=0.8, label="dust ρ̂_d (continuity)")
        ds = sel("rest_summation", label, "dust")
        ax.plot(ds.x, ds.rhohat, "s-", ms=2, lw=0.6, alpha=0.7, label="dust ρ̂_d (summation)")
        ax.set_xlabel("x (length)")
        ax.set_ylabel("density (mass/length)")
        ax.set_title(f"Densities at t = {g.t.iloc[0]:.3f} (rest start)")
        ax.legend(loc="lower left")
        base.save_figure(fig, figs / f"{fname}.svg")

    # Fig 5: velocities at 0.433, rest and equilibrium starts; gas (top) and dust (bottom)
    # each on its own velocity range (on one axis the gap between them left half the panel blank).
    fig, axes = plt.subplots(2, 2, figsize=(base.TEXT_WIDTH, 3.9), sharex=True, sharey="row")
    for col, (run, title) in enumerate((("rest", "rest start (the paper's)"),
                                        ("equilibrium_quasi_static", "equilibrium start"))):
        g, d = sel(run, "fig5_6", "gas"), sel(run, "fig5_6", "dust")
        top, bottom = axes[0][col], axes[1][col]
        top.plot(g.x, g.v + offset, ".-", ms=3, lw=0.8, label=f"gas v_g + {offset:g}")
        top.plot(g.x, g.v_quasi_static + offset, "k--", lw=0.8, label=f"quasi-static v_g + {offset:g}")
        top.axhline(offset, color="0.5", lw=0.5)
        bottom.plot(d.x, d.v + offset, "o", color="C1", ms=3, label=f"dust v_d + {offset:g}")
        bottom.set_xlabel("x (length)")
        top.set_title(f"{title}, t = {g.t.iloc[0]:.3f}")
    axes[0][0].set_ylabel(f"gas v_g + {offset:g} (length/time)")  # one line: two ran past the left edge
    axes[1][0].set_ylabel(f"dust v_d + {offset:g} (length/time)")
    axes[0][0].legend(loc="lower center")
    axes[1][0].legend(loc="lower right")
    base.save_figure(fig, figs / "sedimentation_fig5.svg")

    # Fig 7: close-up of the gas density at 0.161 with the fitted and (7.7) gradients.
    runs = pd.read_csv(tables / "sedimentation_runs.csv").set_index("run")
    fig, ax = plt.subplots()
    g, d = sel("rest", "fig7", "gas"), sel("rest", "fig7", "dust")
    lo, hi = d.x.min(), d.x.max()
    win = (g.x > lo - 0.15) & (g.x < hi + 0.15)
    ax.plot(g.x[win], (g.rhohat / g.theta)[win], "o", ms=3, label="gas ρ_g (SPH)")
    r = runs.loc["rest"]
    xm = 0.5 * (lo + hi)
    rho_m = float(np.interp(xm, g.x, g.rhohat / g.theta))
    xx = np.linspace(lo, hi, 10)
    ax.plot(xx, rho_m + r.grad_inside_theory * (xx - xm), "k-", lw=1, label=f"(7.7): slope {r.grad_inside_theory:.3f}")
    ax.plot(xx, rho_m + r.grad_inside * (xx - xm), "r--", lw=1, label=f"fit inside: slope {r.grad_inside:.3f}")
    ax.axvspan(lo, hi, color="C1", alpha=0.1, label="dust layer")
    ax.set_xlabel("x (length)")
    ax.set_ylabel("gas density ρ_g (mass/length)")
    ax.set_title(f"Close-up at t = {g.t.iloc[0]:.3f} (outside: fit {r.grad_outside:.3f}, "
                 f"theory {r.grad_outside_theory:.3f})")
    ax.legend(loc="lower left")
    base.save_figure(fig, figs / "sedimentation_fig7.svg")

    # Front and rear against time, and the profiles at 0.433, against both kinematic theories.
    fig, axes = plt.subplots(1, 2, figsize=(base.TEXT_WIDTH, 3.7))
    ax = axes[0]
    for run, style in (("rest", "-"), ("rest_summation", "-."), ("equilibrium", ":")):
        s = se[se.run == run]
        ax.plot(s.t_kinematic, s.front, "C0" + style, lw=1.2, label=f"SPH front, {run}")
        ax.plot(s.t_kinematic, s.rear, "C3" + style, lw=1.2, label=f"SPH rear, {run}")
    ax.plot(ky.t_kinematic, ky.front_constant_dv, "k--", lw=0.8, label="constant ΔV (7.12)")
    ax.plot(ky.t_kinematic, ky.rear_constant_dv, "k--", lw=0.8)
    ax.plot(ky.t_kinematic, ky.front_constant_k, color="0.5", lw=2, alpha=0.6, label="constant K")
    ax.plot(ky.t_kinematic, ky.rear_constant_k, color="0.5", lw=2, alpha=0.6)
    ax.set_xlabel("kinematic time t − τ(1 − e^(−t/τ)) (time)")
    ax.set_ylabel("x of the lowest / highest dust particle (length)")
    ax.set_title("Front and rear of the layer")
    ax = axes[1]
    ax.plot(pr.x, pr.constant_dv, "k--", lw=0.8, label="constant ΔV (7.12)")
    ax.plot(pr.x, pr.constant_k, color="0.5", lw=2, alpha=0.6, label="constant K (Godunov)")
    for run, mk in (("rest", "o"), ("rest_summation", "s")):
        d = sel(run, "fig5_6", "dust")
        ax.plot(d.x, d.theta / 0.001, mk, ms=3, label=f"SPH θ_d/θ̂, {run}")
    ax.set_xlim(0.0, 1.0)
    ax.set_xlabel("x (length)")
    ax.set_ylabel("θ_d / θ̂_d")
    ax.set_title(f"Dust fraction at t = 0.433 (kinematic time {pr.t_kinematic.iloc[0]:.3f})")
    base.figure_legend(fig, axes, ncol=3)
    base.save_figure(fig, figs / "sedimentation_kynch.svg")

    # Gas density gradient inside and outside the layer against (7.7); the legend below
    # the axes (inside, it covered the data).
    fig, ax = plt.subplots(figsize=(base.SINGLE[0], 3.6))
    for run, mk, col in (("rest", "o", "C0"), ("equilibrium_quasi_static", "s", "C1")):
        d = gr[gr.run == run]
        ax.plot(d.x, -d.grad, mk, color=col, ms=3, label=f"SPH −dρ_g/dx, {run} start")
        ax.plot(d.x, -d.grad_theory, "-", color=col, lw=1, label=f"(7.7): g(ρ̂_g + ρ̂_d)/c², {run} start")
    d = gr[gr.run == "rest"]
    ax.plot(d.x, -d.grad_theory_no_dust, "k:", lw=1, label="(7.8): g ρ_g/c²")
    ax.set_xlabel("x (length)")
    ax.set_ylabel("−dρ_g/dx (mass/length²)")
    ax.set_title(f"Gas density gradient at t = {d.t.iloc[0]:.3f}")
    base.figure_legend(fig, ax, ncol=1)
    base.save_figure(fig, figs / "sedimentation_gradient.svg")

    # The walls: largest gas speed of the dust-free atmosphere.
    fig, ax = plt.subplots()
    labels = {"hydrostatic": "hydrostatic ghosts, uniform lattice, h = 2 dp (used)",
              "mirror": "plain mirror ghosts", "equal_mass": "equal masses (h = 2 dp mean spacing)",
              "h_alt": f"h = {cfg['h_factor_alt']:g} dp"}
    for run in wa.run.unique():
        d = wa[wa.run == run]
        ax.semilogy(d.t, np.maximum(d.v_max, 1e-16), label=labels.get(run, run))
    ax.set_xlabel("t (time)")
    ax.set_ylabel("max |v_g| (length/time)")
    ax.set_title("Atmosphere without dust between the walls")
    ax.legend()
    base.save_figure(fig, figs / "sedimentation_walls.svg")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m dustysph.studies.sedimentation")
    p.add_argument("action", choices=["layer", "walls", "figure"])
    p.add_argument("--config", default="workflow/config/sedimentation.yaml",
                   help="JSON {'sedimentation': ...} as the workflow passes it, or a YAML file holding it")
    p.add_argument("--out", default="results", type=Path)
    a = p.parse_args(argv)
    cfg = base.load_config(a.config)["sedimentation"]
    action = {"layer": run_layer, "walls": run_walls, "figure": figures}[a.action]
    return base.study_main(f"sedimentation_{a.action}", a.out, lambda: action(cfg, a.out))


if __name__ == "__main__":
    raise SystemExit(main())
