"""Two streams (Figs 1 and 2): metrics and figures from the runs of rule run_case.

    python -m dustysph.studies.two_streams metrics --runs results/runs/two_streams --config CFG --out results
    python -m dustysph.studies.two_streams figure  --runs results/runs/two_streams --config CFG --out results

CFG is the JSON the workflow passes (``{"drag": {"two_streams": ...}}``, from
Snakemake's config) or a YAML file with that content (workflow/config/drag.yaml).
The runs are the variants ``drag.K=<K>,drag.scheme=<scheme>`` of
cases/two_streams.yaml for every K of the configuration.  Metrics: interior
velocities against the continuum relaxation and against the exact solution of
the SPH system (scheme ``exact``), momentum conservation, the explicit-Euler
stability limit 2/lambda_max of the SPH drag matrix against the continuum
0.5/K, and the largest pair b of one sweep (where (4.4) would turn negative).
Writes results/metrics/two_streams.json and results/tables/two_streams_K.csv
(one row per K).

:func:`measure` computes the same numbers from in-process runs with extra
overrides, for the robustness reruns (``studies.robustness``).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
import scipy.sparse.linalg as spla

from .. import drag, paths
from ..paths import variant_name
from ..pairs import cross_pairs
from ..runner import summary
from . import base

SCHEMES = ("backward_euler", "two_stage", "exact")
FRAMES = (1, 3, 7, 15)
PAPER_DT = 0.003  # the paper's step: "after one step" and the frames are at multiples of it
PER_SCHEME = ("v_gas_final", "v_dust_final", "dev_from_1_final", "dev_from_1_step1", "err_vs_exact",
              "momentum_drift")
PER_K = ("ts_over_be_error", "exact_dv_final", "continuum_dv_final", "lambda_max", "explicit_dt_limit_sph",
         "explicit_dt_limit_continuum", "dt_over_explicit_limit_sph", "dt_over_explicit_limit_continuum",
         "pair_b_max_per_sweep")


def ktag(K) -> str:
    """K as it appears in metric names: K10, K1000, K0p5."""
    return "K" + f"{float(K):g}".replace(".", "p")


def _v(v) -> str:
    return f"{v:g}" if isinstance(v, float) else str(v)


def run_dir(runs: Path, K, scheme, extra: dict | None = None) -> Path:
    return runs / variant_name({"drag.K": f"{float(K):g}", "drag.scheme": scheme,
                                **{k: _v(v) for k, v in (extra or {}).items()}})


def explicit_dir(runs: Path, K) -> Path:
    return runs / variant_name({"drag.K": f"{float(K):g}", "drag.scheme": "explicit", "drag.sweeps": "1"})


def declared_metrics(config: dict) -> dict[str, set[str]]:
    """The names this module writes, per metrics file, for the workflow config."""
    ts = config["drag"]["two_streams"]
    tags = [ktag(K) for K in ts["K"]]
    names = base.declare("{k}_{s}_{f}", k=tags, s=("backward_euler", "two_stage"), f=PER_SCHEME)
    names |= base.declare("{k}_{f}", k=tags, f=PER_K)
    names |= base.declare("{k}_{s}_err_vs_exact_cf", k=tags, s=("backward_euler", "two_stage"))
    names |= base.declare("{k}_ts_over_be_error_cf", k=tags)
    names |= base.declare("{k}_explicit_diverged", "{k}_explicit_diverged_step", "{k}_explicit_reason",
                          k=[ktag(K) for K in ts["explicit"]["K"]])
    names |= {"v_centre_of_mass", "momentum_drift_max", "paper_expected_velocity", "paper_explicit_dt_ratio",
              "K_values", "ts_over_be_error_max", "ts_over_be_error_max_cf", "counterfactual"}
    return {"two_streams": names}


def lambda_max(case, K=None) -> float:
    """Largest eigenvalue of the SPH drag matrix A at the initial state (dv/dt = -A v) of a case
    (or of a case file at drag coefficient K)."""
    from ..scenes.single_dust import frozen_matrix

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
    s = drag.s_coefficients(pairs, m.drag.K, st.gas.rhohat, st.dust.rhohat, m.h, m.dim, m.drag.eta2)
    M = st.gas.m[pairs.i] + st.dust.m[pairs.j]
    return float((setup.dt / case["drag.sweeps"] * M * s * pairs.r**2).max())


def _index(summ: dict, t: float) -> int:
    """The frame of a run nearest to time t (frames are written every step)."""
    return int(round(t / summ["dt"]))


def compute(summaries: dict, cases: dict, config: dict) -> dict:
    """The metrics from run summaries {(K, scheme): summary} and the cases {K: case} (drag.K = K)."""
    paper = base.paper("drag")["two_streams"]
    v1 = paper["expected_velocity"]
    m = {}
    for K in config["K"]:
        k = ktag(K)
        ref = summaries[K, "exact"]["figures_of_merit"]
        step1 = _index(summaries[K, "exact"], PAPER_DT)
        for s in ("backward_euler", "two_stage"):
            f = summaries[K, s]["figures_of_merit"]
            tag = f"{k}_{s}"
            m[f"{tag}_v_gas_final"] = f["v_gas_interior"][-1]
            m[f"{tag}_v_dust_final"] = f["v_dust_interior"][-1]
            m[f"{tag}_dev_from_1_final"] = max(abs(f["v_gas_interior"][-1] - v1), abs(f["v_dust_interior"][-1] - v1))
            m[f"{tag}_dev_from_1_step1"] = max(abs(f["v_gas_interior"][step1] - v1),
                                               abs(f["v_dust_interior"][step1] - v1))
            err = np.abs(np.array(f["v_gas_interior"]) - np.array(ref["v_gas_interior"])).max()
            err = max(err, np.abs(np.array(f["v_dust_interior"]) - np.array(ref["v_dust_interior"])).max())
            m[f"{tag}_err_vs_exact"] = float(err)
            m[f"{tag}_momentum_drift"] = f["momentum_drift"]
        m[f"{k}_ts_over_be_error"] = m[f"{k}_two_stage_err_vs_exact"] / m[f"{k}_backward_euler_err_vs_exact"]
        # the same two runs with the counterfactual pair order (config drag.two_streams.counterfactual)
        for s in ("backward_euler", "two_stage"):
            f = summaries[K, s, "cf"]["figures_of_merit"]
            m[f"{k}_{s}_err_vs_exact_cf"] = float(max(
                np.abs(np.array(f["v_gas_interior"]) - np.array(ref["v_gas_interior"])).max(),
                np.abs(np.array(f["v_dust_interior"]) - np.array(ref["v_dust_interior"])).max()))
        m[f"{k}_ts_over_be_error_cf"] = m[f"{k}_two_stage_err_vs_exact_cf"] / m[f"{k}_backward_euler_err_vs_exact_cf"]
        m[f"{k}_exact_dv_final"] = ref["relative_velocity_final"]
        m[f"{k}_continuum_dv_final"] = ref["relative_velocity_continuum_final"]
        lam = lambda_max(cases[K])
        dt = summaries[K, "exact"]["dt"]
        m[f"{k}_lambda_max"] = lam
        m[f"{k}_explicit_dt_limit_sph"] = 2.0 / lam
        m[f"{k}_explicit_dt_limit_continuum"] = 0.5 / K
        m[f"{k}_dt_over_explicit_limit_sph"] = dt / (2.0 / lam)
        m[f"{k}_dt_over_explicit_limit_continuum"] = dt / (0.5 / K)
        m[f"{k}_pair_b_max_per_sweep"] = pair_b_max(cases[K, "two_stage"])
    for K in config["explicit"]["K"]:
        ex = summaries[K, "explicit"]
        k = ktag(K)
        m[f"{k}_explicit_diverged"] = 1.0 if ex["diverged"] else 0.0
        if ex["diverged"]:
            m[f"{k}_explicit_diverged_step"] = ex["diverged_step"]
            m[f"{k}_explicit_reason"] = ex["divergence_reason"]
        else:
            base.unmeasured(m, f"{k}_explicit_diverged_step", "the explicit run did not diverge")
            base.unmeasured(m, f"{k}_explicit_reason", "the explicit run did not diverge")
    m["v_centre_of_mass"] = ref["v_centre_of_mass"]
    m["momentum_drift_max"] = max(v for key, v in m.items() if key.endswith("momentum_drift"))
    m["paper_expected_velocity"] = v1
    m["paper_explicit_dt_ratio"] = paper["explicit_dt_ratio_K1000"]
    m["K_values"] = [float(K) for K in config["K"]]
    # "The two-stage integrator gives similar results, but the accuracy is always much higher": every K
    m["ts_over_be_error_max"] = max(m[f"{ktag(K)}_ts_over_be_error"] for K in config["K"])
    m["ts_over_be_error_max_cf"] = max(m[f"{ktag(K)}_ts_over_be_error_cf"] for K in config["K"])
    m["counterfactual"] = ", ".join(f"{k} = {v}" for k, v in config["counterfactual"].items())
    return m


def table(m: dict, config: dict) -> pd.DataFrame:
    rows = []
    for K in config["K"]:
        k = ktag(K)
        rows.append({"K": float(K), "λ_max dt": m[f"{k}_lambda_max"] * PAPER_DT,
                     "largest pair b per sweep": m[f"{k}_pair_b_max_per_sweep"],
                     "BE error vs exact SPH": m[f"{k}_backward_euler_err_vs_exact"],
                     "two-stage error vs exact SPH": m[f"{k}_two_stage_err_vs_exact"],
                     "two-stage / BE": m[f"{k}_ts_over_be_error"],
                     "BE |v − 1| after one step": m[f"{k}_backward_euler_dev_from_1_step1"],
                     "dt / explicit limit 2/λ_max": m[f"{k}_dt_over_explicit_limit_sph"]})
    return pd.DataFrame(rows)


def _read(runs: Path, config: dict):
    summaries, cases = {}, {}
    case_path = config["case"]
    for K in config["K"]:
        for s in SCHEMES:
            summaries[K, s] = base.read_summary(run_dir(runs, K, s))
        for s in ("backward_euler", "two_stage"):
            summaries[K, s, "cf"] = base.read_summary(run_dir(runs, K, s, config["counterfactual"]))
        cases[K] = base.load(case_path, {"drag.K": K})
        cases[K, "two_stage"] = base.load(case_path, {"drag.K": K, "drag.scheme": "two_stage"})
    for K in config["explicit"]["K"]:
        summaries[K, "explicit"] = base.read_summary(explicit_dir(runs, K))
    return summaries, cases


def measure(config: dict, extra: dict) -> dict:
    """The metrics of :func:`compute` from in-process runs, every run with the overrides ``extra``."""
    summaries, cases = {}, {}
    case_path = config["case"]
    for K in config["K"]:
        for s in SCHEMES:
            case, setup, result = base.run(case_path, {**extra, "drag.K": K, "drag.scheme": s})
            summaries[K, s] = summary(case, setup, result)
        for s in ("backward_euler", "two_stage"):  # the counterfactual's own choice wins over the variation's
            case, setup, result = base.run(case_path, {**extra, "drag.K": K, "drag.scheme": s,
                                                       **config["counterfactual"]})
            summaries[K, s, "cf"] = summary(case, setup, result)
        cases[K] = base.load(case_path, {**extra, "drag.K": K})
        cases[K, "two_stage"] = base.load(case_path, {**extra, "drag.K": K, "drag.scheme": "two_stage"})
    for K in config["explicit"]["K"]:
        case, setup, result = base.run(case_path, {**extra, "drag.K": K, "drag.scheme": "explicit",
                                                   "drag.sweeps": 1})
        summaries[K, "explicit"] = summary(case, setup, result)
    return compute(summaries, cases, config)


def figure(runs: Path, out: Path, config: dict) -> None:
    plt = base.mpl()
    for K in config["figures"]:
        fig, axes = plt.subplots(2, 4, figsize=(base.TEXT_WIDTH, 3.6), sharex=True, sharey=True)
        for row, scheme in enumerate(("backward_euler", "two_stage")):
            df = base.read_particles(run_dir(runs, K, scheme))
            for ax, step in zip(axes[row], FRAMES):
                fr = df[df["step"] == step]
                g, d = fr[fr["phase"] == "gas"], fr[fr["phase"] == "dust"]
                ax.plot(g["x"], g["v"], "o", mfc="none", ms=3, mew=0.6, label="gas")
                ax.plot(d["x"], d["v"], ".", color="k", ms=3, label="dust")
                ax.axhline(1.0, color="0.6", lw=0.8, ls="--", label="centre of mass")
                ax.set_title(f"{'BE' if scheme == 'backward_euler' else 'two-stage'}, step {step}")
                if row == 1:
                    ax.set_xlabel("x")
            axes[row][0].set_ylabel("velocity v")
        base.figure_legend(fig, axes[0][0], ncol=3)
        base.save_figure(fig, paths.figure_file(f"two_streams_K{K}", out))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m dustysph.studies.two_streams")
    p.add_argument("action", choices=["metrics", "figure"])
    p.add_argument("--runs", default="results/runs/two_streams", type=Path)
    p.add_argument("--config", default="workflow/config/drag.yaml",
                   help="JSON {'drag': {'two_streams': ...}} or a YAML file holding it")
    p.add_argument("--out", default="results", type=Path)
    a = p.parse_args(argv)
    full = base.load_config(a.config)
    cfg = full["drag"]["two_streams"]

    def metrics():
        m = compute(*_read(a.runs, cfg), cfg)
        base.write_metrics(a.out, "two_streams", m, declared_metrics(full)["two_streams"])
        base.write_csv(paths.table_file("two_streams_K", a.out), table(m, cfg))

    if a.action == "metrics":
        return base.study_main("two_streams_metrics", a.out, metrics)
    return base.study_main("two_streams_figure", a.out, lambda: figure(a.runs, a.out, cfg))


if __name__ == "__main__":
    raise SystemExit(main())
