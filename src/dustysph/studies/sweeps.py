"""Sweeps and pair order: the paper's "two sweeps cut the velocity difference ten-fold".

Monaghan (1997), section 3: "Direct analytical calculation of the velocity
with alternate and equi-spaced gas and dust particles shows that, after two
sweeps with infinite drag, the velocity difference between the dust and gas
fluids is reduced by a factor close to 10."  With infinite drag every pair
update sets the pair to its centre-of-mass velocity (3.10), whatever s_aj
is, so only the pair graph and the order matter.  Measured here with the
library's own sweep (``Model.implicit_drag``, backward Euler at K = 1e16,
where x1 = x0 / (1 + beta) is below 1e-10 x0 for every pair) on a periodic lattice of
alternating gas and dust, for nearest-neighbour coupling (h = 0.5 dp: each
particle has its two neighbours) and for the paper's h = 1.5 dp (six), in
every pair order, for 1 to 8 sweeps.  The reduction factor is
R_n = |dv_0| / |dv_n| with dv the mean gas velocity minus the mean dust
velocity; its sign says whether the sweep overshoots.

Theory (:func:`nearest_neighbour_factor`): on an infinite chain in
gas-major order each gas particle a meets its left dust neighbour, then its
right one; with w = m_a / (m_a + m_j) the uniform state maps to a uniform
state and dv' = f dv with f = -w (1 - w) / (1 - w + w^2): f = -1/3 for equal
masses, so two sweeps give R_2 = 9 -- the paper's "close to 10".

The second part measures "two sweeps are satisfactory" for every drag scene
at the paper's dt: the error of 1, 2, 4, 8 sweeps against the exact
solution of the frozen SPH system, split into time-stepping and
pair-splitting error (``frozen``).

The declaration is ``workflow/studies/sweeps.yaml``: one drag step of a built case and the frozen
drag systems are computations on cases, not runs, so their parameters are its ``config``; every case
is loaded through the study (``study.load``), so a variation reaches each computation that does not
fix the choice itself.  Under a pair-order variation, the sweeps in the case's own order (labelled
gas_major: the order is not set) and the satisfactory scenes take the varied order (a random order
with each of ``random_seeds``, as the random order's own sweeps); the other orders and the
counterfactual (pairs nearest first) keep theirs.  Writes results/metrics/sweeps.json and the tables
sweeps_infinite_drag and sweeps_satisfactory (its figure: ``dustysph.plots.sweeps``).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .. import drag
from . import base, frozen

SCHEMES = ("two_stage", "backward_euler")
SATISFACTORY_SWEEPS = (1, 2, 4, 8)


def nearest_neighbour_factor(m_g: float, m_d: float) -> float:
    """dv after one gas-major sweep at infinite drag over dv before, on the infinite NN chain.

    Gas a first meets dust a-1 (already updated by gas a-1), then dust a
    (not yet touched): c1 = w g + (1 - w) c2', c2 = w c1 + (1 - w) d, whose
    steady state is c2 = (w^2 g + (1 - w) d)/(1 - w + w^2).  Afterwards gas
    a holds c2 and dust a holds the c1 of gas a+1, so dv' = c2 - c1 = w (c2 - g).
    """
    w = m_g / (m_g + m_d)
    return -w * (1.0 - w) / (1.0 - w + w * w)


def velocity_difference(v_g, v_d, middle: bool) -> float:
    """Mean gas minus mean dust velocity; ``middle``: over the middle half of the indices only."""
    if middle:
        n_g, n_d = len(v_g), len(v_d)
        v_g, v_d = v_g[n_g // 4: 3 * n_g // 4], v_d[n_d // 4: 3 * n_d // 4]
    return float(v_g[:, 0].mean() - v_d[:, 0].mean())


def infinite_drag(study, cfg: dict) -> tuple[dict, pd.DataFrame]:
    """One drag step at infinite drag of every coupling, pair order (``orders``: label -> order, null for
    the case's own) and sweep count; a random order once per seed of ``random_seeds``."""
    rows = []
    for coupling in cfg["couplings"]:
        for order, value in cfg["orders"].items():
            over = {**cfg["set"], "kernel.h_factor": coupling["h_factor"]}
            if value is not None:
                over["drag.order"] = value
            seeds = cfg["random_seeds"] if study.load(cfg["case"], over)["drag.order"] == "random" else [0]
            for seed in seeds:
                for n in cfg["sweeps"]:
                    case = study.load(cfg["case"], {**over, "drag.sweeps": n, "drag.seed": seed})
                    setup = case.scene.build(case)
                    g, d = setup.state.gas, setup.state.dust
                    v_g, v_d = setup.model.implicit_drag(g, d, g.v, d.v, setup.dt, step=0)
                    pairs = setup.model.gas_dust_pairs(g.x, d.x)
                    row = {"coupling": coupling["name"], "order": order, "seed": seed, "sweeps": n,
                           "pairs_per_particle": len(pairs) / g.n}
                    for middle in (False, True):
                        dv0 = velocity_difference(g.v, d.v, middle)
                        dv = velocity_difference(v_g, v_d, middle)
                        row[f"factor_{'middle' if middle else 'all'}"] = dv / dv0
                    rows.append(row)
    frame = pd.DataFrame(rows)
    case = study.load(cfg["case"], cfg["set"])
    st = case.scene.build(case).state
    f1 = nearest_neighbour_factor(st.gas.m[0], st.dust.m[0])
    m = {"nn_theory_factor_one_sweep": f1, "nn_theory_reduction_two_sweeps": 1.0 / f1**2,
         "paper_reduction_two_sweeps": 10.0}
    # residual = |dv_n / dv_0| (0 when the sweeps converge exactly); reduction = 1 / residual
    for key in ("middle", "all"):
        frame[f"residual_{key}"] = frame[f"factor_{key}"].abs()
    frame["reduction_middle"] = 1.0 / frame["residual_middle"].where(frame["residual_middle"] > 0)
    for (coupling, order), g in frame.groupby(["coupling", "order"], sort=False):
        for n, gn in g.groupby("sweeps"):
            key = f"{coupling}_{order}_sweeps{n}"
            res = gn["residual_middle"]
            m[f"{key}_residual"] = float(res.median())
            m[f"{key}_residual_all"] = float(gn["residual_all"].median())
            m[f"{key}_reduction"] = _reduction(res.median())
            m[f"{key}_overshoots"] = int(bool((gn["factor_middle"] < 0).all()))
            if order == "random":
                m[f"{key}_reduction_min"] = _reduction(res.max())
                m[f"{key}_reduction_max"] = _reduction(res.min())
        m[f"{coupling}_pairs_per_particle"] = float(g["pairs_per_particle"].iloc[0])
    two = frame[(frame["sweeps"] == 2)]
    for coupling, g in two.groupby("coupling", sort=False):
        m[f"{coupling}_two_sweeps_reduction_min_over_orders"] = _reduction(g["residual_middle"].max())
        m[f"{coupling}_two_sweeps_worst_order"] = str(g.loc[g["residual_middle"].idxmax(), "order"])
        for order, go in g.groupby("order", sort=False):  # 1 when every run of this order is at least ten-fold
            m[f"{coupling}_{order}_two_sweeps_at_least_tenfold"] = int(bool((go["residual_middle"] <= 0.1).all()))
    return m, frame


def _reduction(residual: float) -> float | None:
    """1 / residual, or None (JSON null) when the sweeps converged exactly (residual 0)."""
    return float(1.0 / residual) if residual > 0 else None


def satisfactory(study, cfg: dict) -> tuple[dict, pd.DataFrame]:
    """Errors of n sweeps at the paper's dt, every drag scene, against the frozen exact solution."""
    rows, reference_errors = [], []
    for scene in cfg["satisfactory_scenes"]:
        case = study.load(scene["case"], scene["set"])
        setup = case.scene.build(case)
        system = frozen.freeze(setup, case["drag.order"], case["drag.seed"])
        scale = frozen.velocity_scale(system)
        dt, steps = setup.dt, setup.steps
        exact = system.exact(dt * np.arange(steps + 1))
        # the reference checked against an independent evaluation, expm_multiply of A (drag.frozen_exact)
        A = drag.drag_matrix(system.pairs, system.s, system.m_g, system.m_d)
        v0 = system.stack(system.v_g0, system.v_d0)
        reference_errors.append(max(float(np.abs(drag.frozen_exact(A, v0, dt * k) - exact[k]).max()) / scale
                                    for k in range(steps + 1)))
        for scheme in SCHEMES:
            for n in SATISFACTORY_SWEEPS:
                traj = [system.stack(system.v_g0, system.v_d0)]
                v_g, v_d = system.v_g0, system.v_d0
                for _ in range(steps):
                    v_g, v_d = drag.implicit_drag(scheme, system.pairs, system.s, system.m_g, system.m_d,
                                                  v_g, v_d, dt, n)
                    traj.append(system.stack(v_g, v_d))
                traj = np.array(traj)
                coupled = system.coupled(scheme, dt, steps, n)
                rows.append({"scene": scene["name"], "scheme": scheme, "sweeps": n, "dt": dt, "steps": steps,
                             "b_max": system.lambda_max * dt,
                             "error": float(np.abs(traj - exact).max() / scale),
                             "error_final": float(np.abs(traj[-1] - exact[-1]).max() / scale),
                             "error_time": float(np.abs(coupled - exact).max() / scale),
                             "error_split": float(np.abs(traj - coupled).max() / scale)})
    frame = pd.DataFrame(rows)
    thr = cfg["satisfactory_threshold"]
    m = {"satisfactory_threshold": thr, "exact_reference_error": max(reference_errors)}
    for (scene, scheme), g in frame.groupby(["scene", "scheme"], sort=False):
        e = dict(zip(g["sweeps"], g["error"]))
        key = f"{scene}_{scheme}"
        for n in SATISFACTORY_SWEEPS:
            m[f"{key}_error_sweeps{n}"] = e[n]
        m[f"{key}_error_final_sweeps2"] = float(g.loc[g["sweeps"] == 2, "error_final"].iloc[0])
        m[f"{key}_split_share_sweeps2"] = float(g.loc[g["sweeps"] == 2, "error_split"].iloc[0] / max(e[2], 1e-300))
        m[f"{key}_two_over_eight"] = e[2] / e[8]
        m[f"{key}_two_sweeps_satisfactory"] = int(e[2] <= thr)
        m[f"{key}_b_max"] = float(g["b_max"].iloc[0])
    for scheme in SCHEMES:
        f = frame[(frame["scheme"] == scheme) & (frame["sweeps"] == 2)]
        m[f"{scheme}_two_sweeps_error_max_over_scenes"] = float(f["error"].max())
        m[f"{scheme}_two_sweeps_worst_scene"] = str(f.loc[f["error"].idxmax(), "scene"])
        m[f"{scheme}_two_sweeps_error_final_max_over_scenes"] = float(f["error_final"].max())
        m[f"{scheme}_two_sweeps_scenes_satisfactory"] = int((f["error"] <= thr).sum())
        m[f"{scheme}_scenes"] = int(len(f))
    return m, frame


COUNTERFACTUAL_ORDER = "distance"  # "two sweeps are satisfactory" with the pairs taken nearest first


def satisfactory_error_max(study, cfg: dict, order: str) -> float:
    """Largest error over every step and scene of the two-stage scheme with two sweeps, pair order ``order``."""
    worst = 0.0
    for scene in cfg["satisfactory_scenes"]:
        case = study.load(scene["case"], {**scene["set"], "drag.order": order})
        setup = case.scene.build(case)
        system = frozen.freeze(setup, order, case["drag.seed"])
        scale = frozen.velocity_scale(system)
        dt, steps = setup.dt, setup.steps
        exact = system.exact(dt * np.arange(steps + 1))
        v_g, v_d = system.v_g0, system.v_d0
        traj = [system.stack(v_g, v_d)]
        for _ in range(steps):
            v_g, v_d = drag.implicit_drag("two_stage", system.pairs, system.s, system.m_g, system.m_d, v_g, v_d, dt, 2)
            traj.append(system.stack(v_g, v_d))
        worst = max(worst, float(np.abs(np.array(traj) - exact).max() / scale))
    return worst


def measure(study) -> dict:
    """The sweep metrics: infinite drag in every order, two sweeps in every drag scene, and the
    counterfactual; the tables sweeps_infinite_drag and sweeps_satisfactory."""
    cfg = study.config
    m1, inf = infinite_drag(study, cfg)
    m2, sat = satisfactory(study, cfg)
    study.table("sweeps_infinite_drag", inf)
    study.table("sweeps_satisfactory", sat)
    m = {**m1, **m2}
    m["two_stage_two_sweeps_error_max_over_scenes_cf"] = satisfactory_error_max(study, cfg, COUNTERFACTUAL_ORDER)
    for key, value in list(m.items()):
        if value is None and key.endswith(("_reduction", "_reduction_min", "_reduction_max")):
            m[key + base.UNMEASURED] = "the sweeps converged exactly (residual 0): no finite reduction factor"
    return m


def metric_names(decl: dict) -> set[str]:
    """The names this module writes (results/metrics/sweeps.json), for the declaration's config."""
    cfg = decl["config"]
    couplings = [c["name"] for c in cfg["couplings"]]
    names = {"nn_theory_factor_one_sweep", "nn_theory_reduction_two_sweeps", "paper_reduction_two_sweeps",
             "satisfactory_threshold", "exact_reference_error", "two_stage_two_sweeps_error_max_over_scenes_cf"}
    names |= base.declare("{c}_{o}_sweeps{n}_{f}", c=couplings, o=list(cfg["orders"]), n=cfg["sweeps"],
                          f=("residual", "residual_all", "reduction", "overshoots"))
    if "random" in cfg["orders"]:
        names |= base.declare("{c}_random_sweeps{n}_{f}", c=couplings, n=cfg["sweeps"],
                              f=("reduction_min", "reduction_max"))
    names |= base.declare("{c}_pairs_per_particle", "{c}_two_sweeps_reduction_min_over_orders",
                          "{c}_two_sweeps_worst_order", c=couplings)
    names |= base.declare("{c}_{o}_two_sweeps_at_least_tenfold", c=couplings, o=list(cfg["orders"]))
    scenes = [s["name"] for s in cfg["satisfactory_scenes"]]
    names |= base.declare("{s}_{k}_error_sweeps{n}", s=scenes, k=SCHEMES, n=SATISFACTORY_SWEEPS)
    names |= base.declare("{s}_{k}_{f}", s=scenes, k=SCHEMES,
                          f=("error_final_sweeps2", "split_share_sweeps2", "two_over_eight",
                             "two_sweeps_satisfactory", "b_max"))
    names |= base.declare("{k}_{f}", k=SCHEMES, f=("two_sweeps_error_max_over_scenes", "two_sweeps_worst_scene",
                                                   "two_sweeps_error_final_max_over_scenes",
                                                   "two_sweeps_scenes_satisfactory", "scenes"))
    return names
