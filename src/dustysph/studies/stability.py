"""Stability where methods fail, measured in real runs and set beside theory.

The declaration is ``workflow/studies/stability.yaml``; the Courant limit on the wave is
``stability_courant`` (``studies.stability_courant``).  Drag-only runs, positions moving
(``runner.simulate``, every one made through the study, so a variation reaches it):

* the explicit Euler boundary (config ``explicit``): bisection on dt of runs of ``steps`` steps
  (a run is stable when the runner records no divergence: no non-finite value, no runaway speed,
  no growth of the kinetic energy, which drag alone must dissipate), given as dt K and set beside
  the paper's 0.5 (two streams, section 5) and the exact 2 K / lambda_max of the SPH drag matrix A
  at the initial positions (forward Euler on dv/dt = -A v is stable iff dt lambda <= 2 for every
  eigenvalue); each case is a part ``explicit_<name>`` of the measurement;
* the two-stage amplification (4.4) (config ``two_stage``, part ``two_stage``), negative for
  b > 2.5, shown in runs of one gas-dust pair (the single-dust case with h so small that the dust
  particle sees one gas particle): the measured ratio of the pair's relative velocity over one step
  against (4.4) and against backward Euler (4.6), the b at which the measured ratio changes sign,
  and a longer run in which the relative velocity flips sign every step;
* explicit against implicit at the paper's dt on two streams at K = 1000 (the declaration's runs,
  labelled as their metrics: ``<scheme>_x<sweeps>_dt<dt>``): every run's outcome, divergence
  included, as data.

Under a robustness variation only the parts ``robustness.runs`` names are measured (the K = 1000
explicit boundary under h/dx -+ 0.1).  Writes results/metrics/stability.json and the tables
stability_explicit_bisection, stability_two_stage_one_pair, stability_two_stage_oscillation and
stability_same_dt_K1000 (its figures: ``dustysph.plots.stability``).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.optimize import minimize_scalar

from .. import drag
from ..pairs import order_pairs
from ..theory import drag as theory
from . import base, frozen


def lambda_max_of(study, case_path, overrides) -> float:
    """The largest eigenvalue of the SPH drag matrix A of a case at its initial positions."""
    case = study.load(case_path, overrides)
    return frozen.freeze(case.scene.build(case)).lambda_max


def bisect(stable, lo: float, hi: float, n: int) -> tuple[float, float]:
    """(largest stable, smallest unstable) after n halvings of [lo, hi]; lo stable, hi not."""
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        if stable(mid):
            lo = mid
        else:
            hi = mid
    return lo, hi


# ------------------------------------------------------------------ explicit Euler boundary

def explicit_boundary(study, cfg: dict) -> tuple[dict, pd.DataFrame]:
    """The explicit Euler boundary of each case the measurement includes (part ``explicit_<name>``)."""
    m, rows = {}, []
    for c in cfg["cases"]:
        if not study.wants(f"explicit_{c['name']}"):
            continue
        sets = dict(c["set"])
        K = float(sets["drag.K"])
        lam = lambda_max_of(study, c["case"], sets)
        dt_theory = 2.0 / lam

        def stable(dt):
            res = study.run(c["case"], {**sets, "drag.scheme": "explicit", "drag.sweeps": 1, "time.dt": dt,
                                        "time.steps": cfg["steps"], "output.every": cfg["steps"]}).result
            rows.append({"case": c["name"], "dt": dt, "dt_K": dt * K, "dt_lambda_max": dt * lam,
                         "diverged": res.diverged, "diverged_step": res.diverged_step, "reason": res.reason})
            return not res.diverged

        lo, hi = bisect(stable, 0.0, 2.0 * dt_theory, cfg["bisections"])
        n = c["name"]
        m[f"{n}_lambda_max"] = lam
        m[f"{n}_dtK_measured"] = lo * K
        m[f"{n}_dtK_measured_upper"] = hi * K
        m[f"{n}_dtK_theory_sph"] = dt_theory * K
        m[f"{n}_dtK_paper"] = 0.5
        m[f"{n}_measured_over_theory"] = lo / dt_theory
        m[f"{n}_paper_over_theory"] = (0.5 / K) / dt_theory
        m[f"{n}_paper_dt_over_measured_limit"] = 0.003 / lo
    return m, pd.DataFrame(rows)


# ------------------------------------------------------------------ two-stage amplification

def one_pair_b(setup) -> tuple[float, object]:
    """b = dt (m_a + m_j) s_aj r^2 of the one pair at the half-step positions, and the pair list."""
    model, st, dt = setup.model, setup.state, setup.dt
    x_g = st.gas.x + 0.5 * dt * st.gas.v
    x_d = st.dust.x + 0.5 * dt * st.dust.v
    pairs = order_pairs(model.gas_dust_pairs(x_g, x_d), model.drag.order)
    if len(pairs) != 1:
        raise ValueError(f"stability: the one-pair case has {len(pairs)} pairs; adjust kernel.h_factor or scene.x0")
    s = drag.coefficients(model.drag, pairs, st.gas, st.dust, model.h, model.dim)
    a, j = pairs.i[0], pairs.j[0]
    return float(dt * (st.gas.m[a] + st.dust.m[j]) * s[0] * pairs.r[0] ** 2), pairs


def one_pair_ratio(study, cfg: dict, b: float, scheme: str, steps: int = 1):
    """Run the one-pair case at the K giving b: the pair's relative velocity at every step, the b of
    the run and its K."""
    sets = dict(cfg["set"])
    case = study.load(cfg["case"], {**sets, "drag.K": 1.0})
    b1, pairs = one_pair_b(case.scene.build(case))
    K = b / b1  # s_aj, hence b, is proportional to K
    run = study.run(cfg["case"], {**sets, "drag.K": K, "drag.scheme": scheme, "time.steps": steps})
    setup, res = run.setup, run.result
    a, j = pairs.i[0], pairs.j[0]
    rel = np.array([f.state.gas.v[a, 0] - f.state.dust.v[j, 0] for f in res.frames])
    b_run, _ = one_pair_b(setup)
    return rel, b_run, K


def two_stage_amplification(study, cfg: dict) -> tuple[dict, pd.DataFrame, pd.DataFrame]:
    rows = []
    for b in cfg["b"]:
        for scheme in ("two_stage", "backward_euler"):
            rel, b_run, K = one_pair_ratio(study, cfg, b, scheme)
            ratio = rel[1] / rel[0]
            theory_ratio = (theory.amplification_two_stage(b_run) if scheme == "two_stage"
                            else theory.amplification_backward_euler(b_run))
            rows.append({"b": b_run, "scheme": scheme, "K": K, "ratio": ratio, "theory": float(theory_ratio),
                         "exact": float(np.exp(-b_run))})
    frame = pd.DataFrame(rows)
    ts = frame[frame["scheme"] == "two_stage"]
    m = {
        "one_pair_max_abs_diff_from_4p4": float(np.abs(ts["ratio"] - ts["theory"]).max()),
        "one_pair_max_abs_diff_from_4p6": float(np.abs(frame.loc[frame["scheme"] == "backward_euler", "ratio"]
                                                       - frame.loc[frame["scheme"] == "backward_euler", "theory"]).max()),
        "two_stage_negative_for_b_above_2p5": int(bool(np.all((ts["ratio"] < 0) == (ts["b"] > 2.5)))),
        "backward_euler_always_positive": int(bool(np.all(frame.loc[frame["scheme"] == "backward_euler", "ratio"] > 0))),
        "two_stage_min_ratio": float(ts["ratio"].min()),
        "two_stage_min_ratio_b": float(ts.loc[ts["ratio"].idxmin(), "b"]),
        "two_stage_min_ratio_theory": float(minimize_scalar(theory.amplification_two_stage, bounds=(2.5, 50.0),
                                                            method="bounded", options={"xatol": 1e-10}).fun),
    }

    # the b where the measured ratio changes sign, by bisection on runs
    def positive(b):
        rel, _, _ = one_pair_ratio(study, cfg, b, "two_stage")
        return rel[1] / rel[0] > 0

    lo, hi = bisect(positive, 2.0, 3.0, 20)
    m["two_stage_sign_change_b_measured"] = 0.5 * (lo + hi)
    m["two_stage_sign_change_b_theory"] = 2.5
    # a longer run: the sign flips every step
    b = cfg["oscillation_b"]
    rel, b_run, K = one_pair_ratio(study, cfg, b, "two_stage", cfg["oscillation_steps"])
    rel_be, _, _ = one_pair_ratio(study, cfg, b, "backward_euler", cfg["oscillation_steps"])
    osc = pd.DataFrame({"step": np.arange(rel.size), "two_stage": rel / rel[0], "backward_euler": rel_be / rel_be[0],
                        "exact": np.exp(-b_run * np.arange(rel.size))})
    signs = np.sign(rel[1:] / rel[:-1])
    m["oscillation_b"] = b_run
    m["oscillation_sign_flips"] = int(np.sum(signs < 0))
    m["oscillation_steps"] = int(rel.size - 1)
    return m, frame, osc


# ------------------------------------------------------------------ explicit against implicit, same dt

def same_dt_key(case) -> str:
    """A same-dt run's name, as its metrics and its label say it: explicit_x6_dt0p003."""
    return f"{case['drag.scheme']}_x{case['drag.sweeps']}_dt{case['time.dt']:g}".replace(".", "p").replace("-", "m")


def same_dt(study) -> tuple[dict, pd.DataFrame]:
    """Every declared run (two streams at K = 1000, each scheme at its dt, to the same end time): its
    outcome and its error against the exact solution of the frozen system (interior means, last frame)."""
    rows, m = [], {}
    for label in study.runs:
        run = study.runs[label]
        case, setup, res = run.case, run.setup, run.result
        if label != same_dt_key(case):  # the metric names are the declared labels'
            raise ValueError(f"{study.decl['path']}: run '{label}' is {same_dt_key(case)}: label it so")
        fom = run.metrics if not res.diverged else {}
        err = (max(np.abs(np.subtract(fom["v_gas_interior"], fom["v_gas_frozen"])).max(),
                   np.abs(np.subtract(fom["v_dust_interior"], fom["v_dust_frozen"])).max()) if fom else float("inf"))
        sub = case["time.dt"] / case["drag.sweeps"]
        rows.append({"scheme": case["drag.scheme"], "sweeps": case["drag.sweeps"], "dt": case["time.dt"],
                     "dt_sub_K": sub * case["drag.K"],
                     "steps": setup.steps, "pair_updates": res.counters.get("pair_updates", 0),
                     "seconds": res.wall_time, "diverged": res.diverged, "diverged_step": res.diverged_step,
                     "reason": res.reason, "dv_final": fom.get("relative_velocity_final", float("nan")),
                     "error_vs_exact_interior": err})
        m[f"{label}_diverged"] = int(res.diverged)
        m[f"{label}_diverged_step"] = res.diverged_step if res.diverged else -1
        m[f"{label}_error"] = err
    return m, pd.DataFrame(rows)


def measure(study) -> dict:
    """The stability metrics of the parts this measurement includes; the four tables."""
    cfg = study.config
    m, boundary = explicit_boundary(study, cfg["explicit"])
    if study.wants("two_stage"):
        m2, amp, osc = two_stage_amplification(study, cfg["two_stage"])
        m.update(m2)
        study.table("stability_two_stage_one_pair", amp)
        study.table("stability_two_stage_oscillation", osc)
    m3, same = same_dt(study)
    m.update({f"same_dt_{k}": v for k, v in m3.items()})
    study.table("stability_explicit_bisection", boundary)
    study.table("stability_same_dt_K1000", same)
    for key in [k for k, v in m.items() if isinstance(v, float) and not np.isfinite(v)]:
        if key.startswith("same_dt_") and key.endswith("_error"):
            base.unmeasured(m, key, "the run diverged: no error against the exact solution")
    return m


def metric_names(decl: dict) -> set[str]:
    """The names this module writes, for the declaration's config and runs."""
    cfg = decl["config"]
    names = base.declare("{n}_{f}", n=[c["name"] for c in cfg["explicit"]["cases"]],
                         f=("lambda_max", "dtK_measured", "dtK_measured_upper", "dtK_theory_sph", "dtK_paper",
                            "measured_over_theory", "paper_over_theory", "paper_dt_over_measured_limit"))
    names |= {"one_pair_max_abs_diff_from_4p4", "one_pair_max_abs_diff_from_4p6", "backward_euler_always_positive",
              "two_stage_negative_for_b_above_2p5", "two_stage_sign_change_b_measured", "two_stage_sign_change_b_theory",
              "two_stage_min_ratio", "two_stage_min_ratio_b", "two_stage_min_ratio_theory", "oscillation_b",
              "oscillation_sign_flips", "oscillation_steps"}
    return names | base.declare("same_dt_{k}_{f}", k=list(decl["runs"]), f=("diverged", "diverged_step", "error"))
