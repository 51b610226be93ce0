"""Two streams (Figs 1 and 2): the implicit schemes against the exact SPH solution, and explicit Euler.

The runs are the declaration's (``workflow/studies/two_streams.yaml``): for every K of its config,
cases/two_streams.yaml with BE, the two-stage scheme and the exact solution of the SPH system
(scheme ``exact``, the reference), the same BE and two-stage runs with the counterfactual pair
order, and explicit Euler (one sweep) at the K of ``explicit_K``.  :func:`measure` computes the
interior velocities against the continuum relaxation and against the exact solution, momentum
conservation, the explicit-Euler stability limit 2/lambda_max of the SPH drag matrix against the
continuum 0.5/K, and the largest pair b of one sweep (where (4.4) would turn negative), and writes

* results/metrics/two_streams.json    the numbers the report and the claims quote;
* results/tables/two_streams_K.csv    one row per K;
* results/tables/two_streams_frames.csv  the particles after steps 1, 3, 7, 15 of BE and the two-stage
  scheme at the K of each declared figure (``two_streams_K<K>``), which ``dustysph.plots.two_streams``
  draws.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import scipy.sparse.linalg as spla

from .. import drag
from ..pairs import cross_pairs
from . import base
from .declaration import slug, value_text

SCHEMES = ("backward_euler", "two_stage", "exact")
IMPLICIT = ("backward_euler", "two_stage")  # the schemes measured against the exact one
FRAMES = (1, 3, 7, 15)  # the steps Figs 1 and 2 show
PAPER_DT = 0.003  # the paper's step: "after one step" and the frames are at multiples of it
FIGURE = "two_streams_"  # a figure's name: this prefix and the ktag of its K (two_streams_K10)
PER_SCHEME = ("v_gas_final", "v_dust_final", "dev_from_1_final", "dev_from_1_step1", "err_vs_exact",
              "momentum_drift")
PER_K = ("ts_over_be_error", "exact_dv_final", "continuum_dv_final", "lambda_max", "explicit_dt_limit_sph",
         "explicit_dt_limit_continuum", "dt_over_explicit_limit_sph", "dt_over_explicit_limit_continuum",
         "pair_b_max_per_sweep")


def ktag(K) -> str:
    """K as it appears in metric names, every digit kept (``declaration.slug``): K10, K1000, K0p5, K1234p5678."""
    return f"K{slug(K)}"


def label(K, scheme: str, counterfactual: bool = False) -> str:
    """The declaration's label of a run (its grids ``schemes``, ``counterfactual``, ``explicit``)."""
    return f"{ktag(K)}_{scheme}" + ("_cf" if counterfactual else "")


def metric_names(decl: dict) -> set[str]:
    """The names this module writes, for the declaration's config."""
    cfg = decl["config"]
    tags = [ktag(K) for K in cfg["K"]]
    names = base.declare("{k}_{s}_{f}", k=tags, s=IMPLICIT, f=PER_SCHEME)
    names |= base.declare("{k}_{f}", k=tags, f=PER_K)
    names |= base.declare("{k}_{s}_err_vs_exact_cf", k=tags, s=IMPLICIT)
    names |= base.declare("{k}_ts_over_be_error_cf", k=tags)
    names |= base.declare("{k}_explicit_diverged", "{k}_explicit_diverged_step", "{k}_explicit_reason",
                          k=[ktag(K) for K in cfg["explicit_K"]])
    names |= {"v_centre_of_mass", "momentum_drift_max", "paper_expected_velocity", "paper_explicit_dt_ratio",
              "K_values", "ts_over_be_error_max", "ts_over_be_error_max_cf", "counterfactual"}
    return names


def lambda_max(case, K=None) -> float:
    """Largest eigenvalue of the SPH drag matrix A at the initial state (dv/dt = -A v) of a case
    (or of a case file at drag coefficient K)."""
    from ..scenes.drag_only import frozen_matrix

    if K is not None:
        case = base.load(case, {"drag.K": K})

    setup = case.scene.build(case)
    A = frozen_matrix(setup, setup.state)
    # ARPACK's own random start vector changes from call to call (1e-14 in lambda_max, so in claims.csv):
    # a seeded one makes it deterministic (not a constant vector: that is the null mode of A)
    v0 = np.random.default_rng(0).random(A.shape[0])
    return float(spla.eigs(A, k=1, which="LR", return_eigenvectors=False, tol=1e-10, v0=v0)[0].real)


def pair_b_max(case) -> float:
    """Largest b = (dt/n) (m_a + m_j) s_aj r_aj^2 of one sweep at the initial state: (4.4) is negative for b > 2.5."""
    setup = case.scene.build(case)
    m, st = setup.model, setup.state
    pairs = cross_pairs(st.gas.x, st.dust.x, m.radius, m.box)
    s = drag.coefficients(m.drag, pairs, st.gas, st.dust, m.h, m.dim)
    M = st.gas.m[pairs.i] + st.dust.m[pairs.j]
    return float((setup.dt / case["drag.sweeps"] * M * s * pairs.r**2).max())


def _index(dt: float, t: float) -> int:
    """The frame of a run nearest to time t (frames are written every step)."""
    return int(round(t / dt))


def _err(fom: dict, ref: dict) -> float:
    """Largest difference of the interior mean velocities (gas and dust) from the reference's, over the run."""
    return float(max(np.abs(np.array(fom["v_gas_interior"]) - np.array(ref["v_gas_interior"])).max(),
                     np.abs(np.array(fom["v_dust_interior"]) - np.array(ref["v_dust_interior"])).max()))


def measure(study) -> dict:
    """The two-stream metrics from the declaration's runs; the tables ``two_streams_K`` and ``two_streams_frames``."""
    cfg = study.config
    runs = study.runs
    paper = base.paper("drag")["two_streams"]
    v1 = paper["expected_velocity"]
    m = {}
    for K in cfg["K"]:
        k = ktag(K)
        exact = runs[label(K, "exact")]
        ref, dt = exact.metrics, exact.setup.dt
        step1 = _index(dt, PAPER_DT)
        for s in IMPLICIT:
            f = runs[label(K, s)].metrics
            tag = f"{k}_{s}"
            m[f"{tag}_v_gas_final"] = f["v_gas_interior"][-1]
            m[f"{tag}_v_dust_final"] = f["v_dust_interior"][-1]
            m[f"{tag}_dev_from_1_final"] = max(abs(f["v_gas_interior"][-1] - v1), abs(f["v_dust_interior"][-1] - v1))
            m[f"{tag}_dev_from_1_step1"] = max(abs(f["v_gas_interior"][step1] - v1),
                                               abs(f["v_dust_interior"][step1] - v1))
            m[f"{tag}_err_vs_exact"] = _err(f, ref)
            m[f"{tag}_momentum_drift"] = f["momentum_drift"]
        m[f"{k}_ts_over_be_error"] = m[f"{k}_two_stage_err_vs_exact"] / m[f"{k}_backward_euler_err_vs_exact"]
        # the same two runs with the counterfactual pair order (the declaration's grid `counterfactual`)
        for s in IMPLICIT:
            m[f"{k}_{s}_err_vs_exact_cf"] = _err(runs[label(K, s, counterfactual=True)].metrics, ref)
        m[f"{k}_ts_over_be_error_cf"] = m[f"{k}_two_stage_err_vs_exact_cf"] / m[f"{k}_backward_euler_err_vs_exact_cf"]
        m[f"{k}_exact_dv_final"] = ref["relative_velocity_final"]
        m[f"{k}_continuum_dv_final"] = ref["relative_velocity_continuum_final"]
        # the SPH drag matrix of the initial state at K (the BE run's case: the case at K, the scheme its own)
        lam = lambda_max(runs[label(K, "backward_euler")].case)
        m[f"{k}_lambda_max"] = lam
        m[f"{k}_explicit_dt_limit_sph"] = 2.0 / lam
        m[f"{k}_explicit_dt_limit_continuum"] = 0.5 / K
        m[f"{k}_dt_over_explicit_limit_sph"] = dt / (2.0 / lam)
        m[f"{k}_dt_over_explicit_limit_continuum"] = dt / (0.5 / K)
        m[f"{k}_pair_b_max_per_sweep"] = pair_b_max(runs[label(K, "two_stage")].case)
    for K in cfg["explicit_K"]:
        ex = runs[label(K, "explicit")].result
        k = ktag(K)
        m[f"{k}_explicit_diverged"] = 1.0 if ex.diverged else 0.0
        if ex.diverged:
            m[f"{k}_explicit_diverged_step"] = ex.diverged_step
            m[f"{k}_explicit_reason"] = ex.reason
        else:
            base.unmeasured(m, f"{k}_explicit_diverged_step", "the explicit run did not diverge")
            base.unmeasured(m, f"{k}_explicit_reason", "the explicit run did not diverge")
    m["v_centre_of_mass"] = ref["v_centre_of_mass"]
    m["momentum_drift_max"] = max(v for key, v in m.items() if key.endswith("momentum_drift"))
    m["paper_expected_velocity"] = v1
    m["paper_explicit_dt_ratio"] = paper["explicit_dt_ratio_K1000"]
    m["K_values"] = [float(K) for K in cfg["K"]]
    # "The two-stage integrator gives similar results, but the accuracy is always much higher": every K
    m["ts_over_be_error_max"] = max(m[f"{ktag(K)}_ts_over_be_error"] for K in cfg["K"])
    m["ts_over_be_error_max_cf"] = max(m[f"{ktag(K)}_ts_over_be_error_cf"] for K in cfg["K"])
    m["counterfactual"] = ", ".join(f"{k} = {v}" for k, v in study.decl["grids"]["counterfactual"]["set"].items())
    study.table("two_streams_K", table(m, cfg["K"]))
    study.table("two_streams_frames", frames(runs, [K for K in cfg["K"] if FIGURE + ktag(K) in study.decl["figures"]]))
    return m


def table(m: dict, Ks) -> pd.DataFrame:
    """One row per K: the numbers of the report's table."""
    rows = []
    for K in Ks:
        k = ktag(K)
        rows.append({"K": value_text(K), "λ_max dt": m[f"{k}_lambda_max"] * PAPER_DT,
                     "largest pair b per sweep": m[f"{k}_pair_b_max_per_sweep"],
                     "BE error vs exact SPH": m[f"{k}_backward_euler_err_vs_exact"],
                     "two-stage error vs exact SPH": m[f"{k}_two_stage_err_vs_exact"],
                     "two-stage / BE": m[f"{k}_ts_over_be_error"],
                     "BE |v − 1| after one step": m[f"{k}_backward_euler_dev_from_1_step1"],
                     "dt / explicit limit 2/λ_max": m[f"{k}_dt_over_explicit_limit_sph"]})
    return pd.DataFrame(rows)


def frames(runs, Ks) -> pd.DataFrame:
    """The particles (x, v) of BE and the two-stage scheme after the steps of FRAMES, at each K of ``Ks``."""
    rows = []
    for K in Ks:
        for s in IMPLICIT:
            for step, t, state in runs[label(K, s)].frames:
                if step not in FRAMES:
                    continue
                for phase, p in (("gas", state.gas), ("dust", state.dust)):
                    rows += [{"K": value_text(K), "scheme": s, "step": step, "t": t, "phase": phase, "id": i,
                              "x": p.x[i, 0], "v": p.v[i, 0]} for i in range(p.n)]
    return pd.DataFrame(rows, columns=["K", "scheme", "step", "t", "phase", "id", "x", "v"])
