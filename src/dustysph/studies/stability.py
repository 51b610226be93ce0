"""Stability where methods fail, measured in real runs and set beside theory.

    python -m dustysph.studies.stability drag    --config workflow/config/performance.yaml --out results
    python -m dustysph.studies.stability courant --config workflow/config/performance.yaml --out results

``drag`` (drag-only runs, positions moving, ``runner.simulate``):

* the explicit Euler boundary: bisection on dt of runs of ``steps`` steps
  (a run is stable when the runner records no divergence: no non-finite
  value, no runaway speed, no growth of the kinetic energy, which drag alone
  must dissipate), given as dt K and set beside the paper's 0.5 (two
  streams, section 5) and the exact 2 K / lambda_max of the SPH drag matrix
  A at the initial positions (forward Euler on dv/dt = -A v is stable iff
  dt lambda <= 2 for every eigenvalue);
* the two-stage amplification (4.4), negative for b > 2.5, shown in runs of
  one gas-dust pair (the single-dust case with h so small that the dust
  particle sees one gas particle): the measured ratio of the pair's relative
  velocity over one step against (4.4) and against backward Euler (4.6), the
  b at which the measured ratio changes sign, and a longer run in which the
  relative velocity flips sign every step;
* explicit against implicit at the paper's dt on two streams at K = 1000:
  every run's outcome, divergence included, as data.

``courant`` (the dusty wave, every term on, predictor-corrector of section
6): the largest dt c / h for which the wave survives ``t_end`` (no divergence
and no growth of the largest speed beyond 10 x its initial value), with the
drag implicit (two-stage, two sweeps) and explicit, beside the explicit drag
limit 2 / lambda_max in the same units.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.optimize import minimize_scalar

from .. import drag, paths
from ..pairs import order_pairs
from ..runner import simulate
from ..theory import drag as theory
from . import base, frozen

GROWTH_LIMIT = 10.0  # a wave whose largest speed grows 10-fold has gone unstable (the physical wave decays)


def run(case_path, overrides):
    case = frozen.load(case_path, overrides)
    setup, result = simulate(case, progress=False)
    return case, setup, result


def lambda_max_of(case_path, overrides) -> float:
    case = frozen.load(case_path, overrides)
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

def explicit_boundary(cfg: dict) -> tuple[dict, pd.DataFrame]:
    m, rows = {}, []
    for c in cfg["cases"]:
        sets = dict(c["set"])
        K = float(sets["drag.K"])
        lam = lambda_max_of(c["case"], sets)
        dt_theory = 2.0 / lam

        def stable(dt):
            _, _, res = run(c["case"], {**sets, "drag.scheme": "explicit", "drag.sweeps": 1, "time.dt": dt,
                                        "time.steps": cfg["steps"], "output.every": cfg["steps"]})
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
    s = drag.s_coefficients(pairs, model.drag.K, st.gas.rhohat, st.dust.rhohat, model.h, model.dim, model.drag.eta2)
    a, j = pairs.i[0], pairs.j[0]
    return float(dt * (st.gas.m[a] + st.dust.m[j]) * s[0] * pairs.r[0] ** 2), pairs


def one_pair_ratio(cfg: dict, b: float, scheme: str, steps: int = 1):
    """Run the one-pair case at the K giving b; the pair's relative velocity ratio per step."""
    sets = dict(cfg["set"])
    case = frozen.load(cfg["case"], {**sets, "drag.K": 1.0})
    b1, pairs = one_pair_b(case.scene.build(case))
    K = b / b1  # s_aj, hence b, is proportional to K
    _, setup, res = run(cfg["case"], {**sets, "drag.K": K, "drag.scheme": scheme, "time.steps": steps})
    a, j = pairs.i[0], pairs.j[0]
    rel = np.array([f[2].gas.v[a, 0] - f[2].dust.v[j, 0] for f in res.frames])
    b_run, _ = one_pair_b(setup)
    return rel, b_run, K


def two_stage_amplification(cfg: dict) -> tuple[dict, pd.DataFrame, pd.DataFrame]:
    rows = []
    for b in cfg["b"]:
        for scheme in ("two_stage", "backward_euler"):
            rel, b_run, K = one_pair_ratio(cfg, b, scheme)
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
        rel, _, _ = one_pair_ratio(cfg, b, "two_stage")
        return rel[1] / rel[0] > 0

    lo, hi = bisect(positive, 2.0, 3.0, 20)
    m["two_stage_sign_change_b_measured"] = 0.5 * (lo + hi)
    m["two_stage_sign_change_b_theory"] = 2.5
    # a longer run: the sign flips every step
    b = cfg["oscillation_b"]
    rel, b_run, K = one_pair_ratio(cfg, b, "two_stage", cfg["oscillation_steps"])
    rel_be, _, _ = one_pair_ratio(cfg, b, "backward_euler", cfg["oscillation_steps"])
    osc = pd.DataFrame({"step": np.arange(rel.size), "two_stage": rel / rel[0], "backward_euler": rel_be / rel_be[0],
                        "exact": np.exp(-b_run * np.arange(rel.size))})
    signs = np.sign(rel[1:] / rel[:-1])
    m["oscillation_b"] = b_run
    m["oscillation_sign_flips"] = int(np.sum(signs < 0))
    m["oscillation_steps"] = int(rel.size - 1)
    return m, frame, osc


# ------------------------------------------------------------------ explicit against implicit, same dt

def same_dt(cfg: dict) -> tuple[dict, pd.DataFrame]:
    rows, m = [], {}
    t_end = None
    for r in cfg["runs"]:
        sets = {**cfg["set"], "drag.scheme": r["scheme"], "drag.sweeps": r["sweeps"], "time.dt": r["dt"]}
        case0 = frozen.load(cfg["case"], cfg["set"])
        t_end = case0["time.steps"] * case0["time.dt"] if t_end is None else t_end
        sets.update({"time.steps": None, "time.t_end": t_end, "output.every": 10**6})  # first and last frames
        case, setup, res = run(cfg["case"], sets)
        fom = case.scene.metrics(case, setup, res.frames) if not res.diverged else {}
        err = (max(np.abs(np.subtract(fom["v_gas_interior"], fom["v_gas_frozen"])).max(),
                   np.abs(np.subtract(fom["v_dust_interior"], fom["v_dust_frozen"])).max()) if fom else float("inf"))
        sub = r["dt"] / r["sweeps"]
        rows.append({"scheme": r["scheme"], "sweeps": r["sweeps"], "dt": r["dt"], "dt_sub_K": sub * case["drag.K"],
                     "steps": setup.steps, "pair_updates": res.counters.get("pair_updates", 0),
                     "seconds": res.wall_time, "diverged": res.diverged, "diverged_step": res.diverged_step,
                     "reason": res.reason, "dv_final": fom.get("relative_velocity_final", float("nan")),
                     "error_vs_exact_interior": err})
        key = _same_dt_key(r)
        m[f"{key}_diverged"] = int(res.diverged)
        m[f"{key}_diverged_step"] = res.diverged_step if res.diverged else -1
        m[f"{key}_error"] = err
    return m, pd.DataFrame(rows)


def drag_study(cfg: dict, out: Path) -> dict:
    m1, boundary = explicit_boundary(cfg["explicit"])
    m2, amp, osc = two_stage_amplification(cfg["two_stage"])
    m3, same = same_dt(cfg["same_dt"])
    m = {**m1, **m2, **{f"same_dt_{k}": v for k, v in m3.items()}}
    m.update(robustness(cfg))
    base.write_csv(paths.table_file("stability_explicit_bisection", out), boundary)
    base.write_csv(paths.table_file("stability_two_stage_one_pair", out), amp)
    base.write_csv(paths.table_file("stability_two_stage_oscillation", out), osc)
    base.write_csv(paths.table_file("stability_same_dt_K1000", out), same)
    for key in [k for k, v in m.items() if isinstance(v, float) and not np.isfinite(v)]:
        if key.startswith("same_dt_") and key.endswith("_error"):
            base.unmeasured(m, key, "the run diverged: no error against the exact solution")
    base.write_metrics(out, "stability", m, declared_metrics({"performance": {"stability": cfg}})["stability"])
    return m


# ------------------------------------------------------------------ Courant limit on the wave

def courant_study(cfg: dict, out: Path) -> dict:
    c = cfg["courant"]
    rows, m = [], {}
    for K in c["K"]:
        sets = {**c["set"], "drag.K": K}
        case = frozen.load(c["case"], sets)
        setup = case.scene.build(case)
        lam = frozen.freeze(setup).lambda_max
        h, cs = setup.model.h, case["gas.c"]
        m[f"K{K:g}_drag_limit_courant"] = 2.0 / lam * cs / h  # explicit drag alone: dt < 2 / lambda_max
        v0 = setup.state.max_speed()
        for label, scheme, sweeps in (("implicit", "two_stage", 2), ("explicit", "explicit", 1)):
            def stable(courant):
                _, _, res = run(c["case"], {**sets, "time.courant": courant, "drag.scheme": scheme,
                                            "drag.sweeps": sweeps})
                grown = res.frames[-1][2].max_speed() > GROWTH_LIMIT * v0
                rows.append({"K": K, "drag": label, "courant": courant, "steps": res.frames[-1][0],
                             "diverged": res.diverged, "grown": bool(grown)})
                return not (res.diverged or grown)

            lo, hi = bisect(stable, 0.0, c["courant_hi"], c["bisections"])
            m[f"K{K:g}_{label}_courant_limit"] = lo
            m[f"K{K:g}_{label}_courant_limit_upper"] = hi
        m[f"K{K:g}_explicit_over_min_of_limits"] = (m[f"K{K:g}_explicit_courant_limit"]
                                                    / min(m[f"K{K:g}_implicit_courant_limit"],
                                                          m[f"K{K:g}_drag_limit_courant"]))
    m["bisection_resolution"] = c["courant_hi"] / 2 ** c["bisections"]
    base.write_csv(paths.table_file("stability_courant", out), pd.DataFrame(rows))
    base.write_metrics(out, "stability_courant", m,
                       declared_metrics({"performance": {"stability": cfg}})["stability_courant"])
    return m


# Robustness of the explicit-limit claims: the boundary depends on h/dx through the kernel sums of A.
ROBUST_H = {"h_minus": -0.1, "h_plus": 0.1}
ROBUST_CASE = "two_streams_K1000"
ROBUST_KEYS = ("dtK_measured", "dtK_theory_sph")


def robustness(cfg: dict) -> dict:
    """The K = 1000 explicit boundary rerun at h/dx -+ 0.1: "stability.<key>@h_minus" and "@h_plus"."""
    entry = next(c for c in cfg["explicit"]["cases"] if c["name"] == ROBUST_CASE)
    r = {"variation_labels": {"h_minus": "h/Δx−0.1", "h_plus": "h/Δx+0.1"}}
    for v, dh in ROBUST_H.items():
        h = frozen.load(entry["case"], entry["set"])["kernel.h_factor"] + dh
        sub = {**cfg["explicit"], "cases": [{**entry, "set": {**entry["set"], "kernel.h_factor": round(h, 12)}}]}
        mv, _ = explicit_boundary(sub)
        for key in ROBUST_KEYS:
            r[f"stability.{ROBUST_CASE}_{key}@{v}"] = mv[f"{ROBUST_CASE}_{key}"]
    return r


def _same_dt_key(r: dict) -> str:
    return f"{r['scheme']}_x{r['sweeps']}_dt{r['dt']:g}".replace(".", "p").replace("-", "m")


def declared_metrics(config: dict) -> dict[str, set[str]]:
    """The names this module writes, per metrics file, for the workflow config."""
    cfg = config["performance"]["stability"]
    names = base.declare("{n}_{f}", n=[c["name"] for c in cfg["explicit"]["cases"]],
                         f=("lambda_max", "dtK_measured", "dtK_measured_upper", "dtK_theory_sph", "dtK_paper",
                            "measured_over_theory", "paper_over_theory", "paper_dt_over_measured_limit"))
    names |= {"one_pair_max_abs_diff_from_4p4", "one_pair_max_abs_diff_from_4p6", "backward_euler_always_positive",
              "two_stage_negative_for_b_above_2p5", "two_stage_sign_change_b_measured", "two_stage_sign_change_b_theory",
              "two_stage_min_ratio", "two_stage_min_ratio_b", "two_stage_min_ratio_theory", "oscillation_b",
              "oscillation_sign_flips", "oscillation_steps"}
    names |= base.declare("same_dt_{k}_{f}", k=[_same_dt_key(r) for r in cfg["same_dt"]["runs"]],
                          f=("diverged", "diverged_step", "error"))
    names |= base.declare("stability.{c}_{k}@{v}", c=[ROBUST_CASE], k=ROBUST_KEYS, v=list(ROBUST_H))
    names.add("variation_labels")
    courant = base.declare("K{K}_{f}", K=[f"{K:g}" for K in cfg["courant"]["K"]],
                           f=("drag_limit_courant", "implicit_courant_limit", "implicit_courant_limit_upper",
                              "explicit_courant_limit", "explicit_courant_limit_upper", "explicit_over_min_of_limits"))
    return {"stability": names, "stability_courant": courant | {"bisection_resolution"}}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m dustysph.studies.stability")
    p.add_argument("what", choices=["drag", "courant"])
    p.add_argument("--config", required=True,
                   help="JSON {'performance': {'stability': ...}} or a YAML file holding it")
    p.add_argument("--out", default="results")
    a = p.parse_args(argv)
    cfg = base.load_config(a.config)["performance"]["stability"]
    study = drag_study if a.what == "drag" else courant_study
    return base.study_main(f"stability_{a.what}", Path(a.out), lambda: study(cfg, Path(a.out)))


if __name__ == "__main__":
    raise SystemExit(main())
