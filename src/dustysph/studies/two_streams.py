"""Two streams (Figs 1 and 2): metrics and figures from the runs of rule run_case.

    python -m dustysph.studies.two_streams metrics --runs results/runs/two_streams --out results
    python -m dustysph.studies.two_streams figure  --runs results/runs/two_streams --out results

The runs are the variants ``drag.K=<K>,drag.scheme=<scheme>`` of
cases/two_streams.yaml.  Metrics: interior velocities against the continuum
relaxation and against the exact solution of the SPH system (scheme
``exact``), momentum conservation, and the explicit-Euler stability limit
2/lambda_max of the SPH drag matrix against the continuum 0.5/K.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pandas as pd
import scipy.sparse.linalg as spla

from ..layout import variant_name
from . import base

KS = (10, 1000)
SCHEMES = ("backward_euler", "two_stage", "exact")
FRAMES = (1, 3, 7, 15)


def run_dir(runs: Path, K, scheme) -> Path:
    return runs / variant_name({"drag.K": str(K), "drag.scheme": scheme})


def lambda_max(case_path: Path, K) -> float:
    """Largest eigenvalue of the SPH drag matrix A at the initial state (dv/dt = -A v)."""
    from ..scenes.single_dust import frozen_matrix

    case = base.load(case_path, {"drag.K": K})
    setup = case.scene.build(case)
    A = frozen_matrix(setup, setup.state)
    # ARPACK's own random start vector changes from call to call (1e-14 in lambda_max, so in claims.csv):
    # a seeded one makes it deterministic (not a constant vector: that is the null mode of A)
    v0 = np.random.default_rng(0).random(A.shape[0])
    return float(spla.eigs(A, k=1, which="LR", return_eigenvectors=False, tol=1e-10, v0=v0)[0].real)


def compute(runs: Path, case_path: Path) -> dict:
    paper = base.paper("drag")["two_streams"]
    m = {}
    for K in KS:
        summ = {s: json.loads((run_dir(runs, K, s) / "summary.json").read_text()) for s in SCHEMES}
        ref = summ["exact"]["figures_of_merit"]
        for s in ("backward_euler", "two_stage"):
            f = summ[s]["figures_of_merit"]
            tag = f"K{K}_{s}"
            m[f"{tag}_v_gas_final"] = f["v_gas_interior"][-1]
            m[f"{tag}_v_dust_final"] = f["v_dust_interior"][-1]
            m[f"{tag}_dev_from_1_final"] = max(abs(f["v_gas_interior"][-1] - paper["expected_velocity"]),
                                               abs(f["v_dust_interior"][-1] - paper["expected_velocity"]))
            m[f"{tag}_dev_from_1_step1"] = max(abs(f["v_gas_interior"][1] - paper["expected_velocity"]),
                                               abs(f["v_dust_interior"][1] - paper["expected_velocity"]))
            err = np.abs(np.array(f["v_gas_interior"]) - np.array(ref["v_gas_interior"])).max()
            err = max(err, np.abs(np.array(f["v_dust_interior"]) - np.array(ref["v_dust_interior"])).max())
            m[f"{tag}_err_vs_exact"] = float(err)
            m[f"{tag}_momentum_drift"] = f["momentum_drift"]
        m["reference_error"] = float(np.abs(np.array(ref["v_gas_interior"]) - np.array(ref["v_gas_interior"])).max())
        m[f"K{K}_ts_over_be_error"] = m[f"K{K}_two_stage_err_vs_exact"] / m[f"K{K}_backward_euler_err_vs_exact"]
        m[f"K{K}_exact_dv_final"] = ref["relative_velocity_final"]
        m[f"K{K}_continuum_dv_final"] = ref["relative_velocity_continuum_final"]
        lam = lambda_max(case_path, K)
        dt = summ["exact"]["dt"]
        m[f"K{K}_lambda_max"] = lam
        m[f"K{K}_explicit_dt_limit_sph"] = 2.0 / lam
        m[f"K{K}_explicit_dt_limit_continuum"] = 0.5 / K
        m[f"K{K}_dt_over_explicit_limit_sph"] = dt / (2.0 / lam)
        m[f"K{K}_dt_over_explicit_limit_continuum"] = dt / (0.5 / K)
    ex = json.loads((runs / variant_name({"drag.K": "1000", "drag.scheme": "explicit", "drag.sweeps": "1"})
                     / "summary.json").read_text())
    m["K1000_explicit_diverged"] = 1.0 if ex["diverged"] else 0.0
    m["K1000_explicit_diverged_step"] = ex["diverged_step"]
    m["K1000_explicit_reason"] = ex["divergence_reason"]
    m["v_centre_of_mass"] = summ["exact"]["figures_of_merit"]["v_centre_of_mass"]
    m["momentum_drift_max"] = max(v for k, v in m.items() if k.endswith("momentum_drift"))
    m["paper_expected_velocity"] = paper["expected_velocity"]
    m["paper_explicit_dt_ratio"] = paper["explicit_dt_ratio_K1000"]
    return m


def figure(runs: Path, out: Path) -> None:
    plt = base.mpl()
    for K in KS:
        fig, axes = plt.subplots(2, 4, figsize=(base.TEXT_WIDTH, 3.6), sharex=True, sharey=True)
        for row, scheme in enumerate(("backward_euler", "two_stage")):
            df = pd.read_csv(run_dir(runs, K, scheme) / "particles.csv")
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
        fig.legend(*axes[0][0].get_legend_handles_labels(), loc="outside lower center", ncol=3)
        base.save_figure(fig, out / "figures" / f"two_streams_K{K}.svg")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m dustysph.studies.two_streams")
    p.add_argument("action", choices=["metrics", "figure"])
    p.add_argument("--runs", default="results/runs/two_streams", type=Path)
    p.add_argument("--case", default="cases/two_streams.yaml", type=Path)
    p.add_argument("--out", default="results", type=Path)
    a = p.parse_args(argv)
    if a.action == "metrics":
        base.write_json(a.out / "metrics" / "two_streams.json", compute(a.runs, a.case))
    else:
        figure(a.runs, a.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
