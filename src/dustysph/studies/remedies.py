"""Beyond the paper (issue 14): each remedy on the test where the paper's scheme fails.

What is run is the declaration's ``config`` (every run a case file and ``--set`` overrides):

* ``damping`` -- the over-damping remedy.  The dusty wave (``cases/dustywave.yaml``) at 64
  particles per wavelength, h = dx, the paper's dt (dt c / h = 0.3), for each K and each
  configuration (the paper's scheme, ``drag.reconstruction: limited``, ``integrator: strang``
  with symmetric sweeps, both, both at dt/2): the damping and phase errors against the exact
  mode (``scenes.dustywave``), beside the linearised SPH operator with and without the
  reconstruction (``studies.waves_linear``: no time stepping), and the drift model of the time
  splitting (``theory.drag.strang_drift_factor``, ``lie_drift_factor``, b = dt / t_s).
* ``order`` -- the second-order coupling.  The dusty wave at K = 10 over four step sizes for
  each configuration; self-convergence: e_k = max |v(dt_k) - v(dt_{k+1})| over both phases at
  the end (every level at the same time: the coarsest level's step count for t_end, doubled per
  level), over the wave's velocity amplitude, and the orders p_k = log2(e_k / e_{k+1}); the
  measured order is the smaller of the two p_k (and the slope of log e against log dt beside it).
* ``pulse`` -- the symmetric sweep.  The Gaussian pulse of Fig. 3 at the consistent parameters
  in gas-major and in symmetric order: (right - left) / speed of the two half-pulses
  (``scenes.waves.pulse_track``) and the pair updates of each (the cost itself: the benchmark,
  ``studies.performance``).
* ``quadratic`` -- the drag law (2.14).  Dustyboxes in 1D and 3D, nearly at rest and streaming,
  with both drag kernels, and the two streams of Fig. 1, against the exact solution
  dv0 / (1 + a |dv0| t) (``theory.drag.quadratic_relative_velocity``): the fitted decay over the
  continuum's (``decay_rate_over_continuum`` of the scenes) and the largest deviation of
  dv / dv0 from the exact solution.
* ``dims`` -- the remedies in 2D and 3D: runs of ``workflow/studies/dustywave_dims.yaml`` (their
  overrides read from it) with the remedies added, beside that study's own numbers for the
  paper's scheme (read from its metrics).

Writes results/metrics/remedies.json and the tables remedies_damping, remedies_order,
remedies_quadratic, remedies_quadratic_curves and remedies_dims (its figures:
``dustysph.plots.remedies``).  Under a robustness variation each part it reruns
(``robustness.runs`` names the parts) makes every run with the variation on top.  Wall times are
not measured here.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..paths import STUDY_DECLARATIONS
from ..theory import drag as theory
from ..theory import waves as wave_theory
from . import base, declaration
from . import waves_linear as lin

def _k(K) -> str:
    """K as it appears in metric names, every digit kept: k30, k0p5, k1234p5678."""
    return f"k{declaration.slug(K)}"


# ------------------------------------------------------------------ damping


def damping_part(study, cfg: dict) -> tuple[dict, pd.DataFrame]:
    m, rows = {}, []
    for K in cfg["K"]:
        k = _k(K)
        for name, extra in cfg["configurations"].items():
            run = study.run(cfg["case"], {**cfg["set"], **extra, "drag.K": K})
            case, setup, result = run.case, run.setup, run.result
            if result.diverged:
                raise RuntimeError(f"remedies: damping run {name} at K = {K} diverged: {result.reason}")
            fom = case.scene.metrics(case, setup, result.frames)
            medium = case.scene.medium(case)
            b = setup.dt / float(medium.stopping_time)
            m[f"damping_{name}_{k}"] = fom["damping_rate_rel_error"]
            m[f"phase_{name}_{k}"] = fom["phase_speed_rel_error"]
            m[f"b_{name}_{k}"] = b
            rows.append({"K": K, "configuration": name, "h_over_c_ts": fom["h_over_c_ts"], "b": b,
                         "damping_rel_error": fom["damping_rate_rel_error"], "phase_rel_error": fom["phase_speed_rel_error"]})
        # the linearised SPH operator (no time stepping), with and without the reconstruction
        for name, extra in (("paper", {}), ("reconstruction", {"drag.reconstruction": "limited"})):
            case = study.load(cfg["case"], {**cfg["set"], **extra, "drag.K": K})
            setup = case.scene.build(case)
            medium, kk = case.scene.medium(case), case.scene.wavenumber(case)
            sph = lin.sph_wave(setup, medium, kk)
            exact = wave_theory.wave_mode(medium, kk)
            m[f"operator_{name}_{k}"] = float(sph["damping_rate"] / exact.damping_rate - 1.0)
            rows.append({"K": K, "configuration": f"linearised SPH operator, {name}", "h_over_c_ts": None, "b": None,
                         "damping_rel_error": m[f"operator_{name}_{k}"],
                         "phase_rel_error": float(sph["phase_speed"] / exact.phase_speed - 1.0)})
        b = m[f"b_paper_{k}"]
        m[f"drift_lie_{k}"] = float(theory.lie_drift_factor(b) - 1.0)
        m[f"drift_strang_{k}"] = float(theory.strang_drift_factor(b) - 1.0)
        m[f"drift_strang_dt_half_{k}"] = float(theory.strang_drift_factor(m[f"b_remedies_dt_half_{k}"]) - 1.0)
        op = m[f"operator_reconstruction_{k}"]  # the drift model times the reconstructed operator's damping
        m[f"model_reconstruction_{k}"] = (1.0 + op) * theory.lie_drift_factor(b) - 1.0
        m[f"model_remedies_{k}"] = (1.0 + op) * theory.strang_drift_factor(b) - 1.0
        m[f"model_remedies_dt_half_{k}"] = (1.0 + op) * theory.strang_drift_factor(m[f"b_remedies_dt_half_{k}"]) - 1.0
    k1 = _k(cfg["K_unchanged"])
    for name in ("reconstruction", "remedies"):
        m[f"{k1}_change_{name}"] = m[f"damping_{name}_{k1}"] - m[f"damping_paper_{k1}"]
    return m, pd.DataFrame(rows)


# ------------------------------------------------------------------ order


def order_part(study, cfg: dict) -> tuple[dict, pd.DataFrame]:
    courant = [float(c) for c in cfg["courant"]]
    if any(not np.isclose(a / b, 2.0) for a, b in zip(courant, courant[1:])):
        raise ValueError(f"remedies: order.courant {courant} must halve from level to level")
    m, rows = {"order_courant": courant}, []
    for name, extra in cfg["configurations"].items():
        finals, dts, steps = [], [], None
        for level, c in enumerate(courant):
            # Every level ends at the same time: the coarsest level's steps (t_end / dt rounded), doubled
            # per level. With t_end for each, a dt that does not divide it ends the levels up to dt/2
            # apart, a first-order difference that is not the scheme's (it showed at h/dx = 1.1, 1.2, 1.5).
            over = {**cfg["set"], **extra, "time.courant": c}
            if steps is not None:
                over.update({"time.steps": steps * 2**level, "time.t_end": None})
            run = study.run(cfg["case"], over)
            case, setup, result = run.case, run.setup, run.result
            if result.diverged:
                raise RuntimeError(f"remedies: order run {name} at dt c/h = {c} diverged: {result.reason}")
            steps = setup.steps if steps is None else steps
            s = result.frames[-1].state
            finals.append(np.concatenate([s.gas.v.ravel(), s.dust.v.ravel()]))
            dts.append(setup.dt)
        amplitude = case["scene.amplitude"] * case["gas.c"]
        diffs = np.array([np.abs(finals[n] - finals[n + 1]).max() / amplitude for n in range(len(finals) - 1)])
        ratios = np.log2(diffs[:-1] / diffs[1:])
        m[f"order_{name}"] = float(ratios.min())
        m[f"order_{name}_fit"] = float(np.polyfit(np.log(dts[:-1]), np.log(diffs), 1)[0])
        m[f"order_{name}_ratios"] = ratios.tolist()
        m[f"order_{name}_differences"] = diffs.tolist()
        rows += [{"configuration": name, "courant": c, "dt": dt, "difference_to_next": d,
                  "order_to_next": (float(ratios[n]) if n < ratios.size else None)}
                 for n, (c, dt, d) in enumerate(zip(cfg["courant"], dts, diffs))]
    m["order_dt"] = [float(x) for x in dts]
    return m, pd.DataFrame(rows)


# ------------------------------------------------------------------ pulse


def pulse_part(study, cfg: dict) -> dict:
    m = {}
    for name, extra in cfg["configurations"].items():
        run = study.run(cfg["case"], {**cfg["set"], **extra})
        fom, result = run.metrics, run.result
        right, left, speed = fom["pulse_speed_right"], fom["pulse_speed_left"], fom["pulse_speed"]
        m[f"pulse_asymmetry_{name}"] = (right - left) / speed
        m[f"pulse_speed_{name}"], m[f"pulse_speed_right_{name}"], m[f"pulse_speed_left_{name}"] = speed, right, left
        m[f"pulse_pair_updates_{name}"] = int(result.counters.get("pair_updates", 0))
        if fom.get("pulse_speed__unmeasured"):
            for key in ("pulse_asymmetry", "pulse_speed", "pulse_speed_right", "pulse_speed_left"):
                base.unmeasured(m, f"{key}_{name}", fom["pulse_speed__unmeasured"])
    return m


# ------------------------------------------------------------------ the drag law (2.14)


def quadratic_part(study, cfg: dict) -> tuple[dict, pd.DataFrame, pd.DataFrame]:
    m, rows, curves = {}, [], []
    for group in ("dustybox", "two_streams"):
        g = cfg[group]
        for run, extra in g["runs"].items():
            made = study.run(g["case"], {**g["set"], **extra})
            case, result = made.case, made.result
            if result.diverged:
                raise RuntimeError(f"remedies: quadratic run {run} diverged: {result.reason}")
            fom = made.metrics
            key = f"quad_{run}"
            m[f"{key}_decay_over_continuum"] = fom["decay_rate_over_continuum"]
            m[f"{key}_momentum_drift"] = fom["momentum_drift"]
            row = {"run": run, "scene": case.scene.NAME, "dim": case["domain.dim"], "kernel": case["drag.kernel"],
                   "dv0": float(abs(np.subtract(case["dust.v0"], case["gas.v0"]))),
                   "decay_over_continuum": fom["decay_rate_over_continuum"], "momentum_drift": fom["momentum_drift"]}
            if group == "dustybox":
                ratio, exact = np.array(fom["relative_velocity"]), np.array(fom["relative_velocity_continuum"])
                m[f"{key}_deviation"] = float(np.abs(ratio - exact).max())
                m[f"{key}_summed_rate"] = fom["summed_rate"]
                m[f"{key}_relative_displacement"] = fom["relative_displacement"]
                row.update(summed_rate=fom["summed_rate"], deviation=m[f"{key}_deviation"],
                           relative_displacement=fom["relative_displacement"])
                curves += [{"run": run, "dim": case["domain.dim"], "t": t, "ratio": r, "exact": e}
                           for t, r, e in zip(fom["t"], ratio, exact)]
            else:
                m[f"{key}_relative_velocity_final"] = fom["relative_velocity_final"]
                m[f"{key}_relative_velocity_continuum_final"] = fom["relative_velocity_continuum_final"]
                row.update(relative_velocity_final=fom["relative_velocity_final"],
                           relative_velocity_continuum_final=fom["relative_velocity_continuum_final"])
            rows.append(row)
    return m, pd.DataFrame(rows), pd.DataFrame(curves, columns=["run", "dim", "t", "ratio", "exact"])


# ------------------------------------------------------------------ 2D and 3D


def dims_part(study, cfg: dict) -> tuple[dict, pd.DataFrame]:
    """The remedies in 2D and 3D beside the paper's scheme in the same runs (the dustywave_dims study's
    own numbers; under a robustness variation its reruns under the same variation)."""
    decl = declaration.load(STUDY_DECLARATIONS / f"{cfg['study']}.yaml", study.decl["large"])
    paper = study.metrics_of(cfg["study"])
    m, rows = {}, []
    for label, spec in cfg["runs"].items():
        run, extra = spec["run"], spec["set"]
        made = study.run(decl["case"], {**decl["runs"][run], **extra})
        case, result = made.case, made.result
        if result.diverged:
            raise RuntimeError(f"remedies: 2D/3D run {label} diverged: {result.reason}")
        fom = made.metrics
        m[f"dims_{label}_damping"] = fom["damping_rate_rel_error"]
        m[f"dims_{label}_phase"] = fom["phase_speed_rel_error"]
        m[f"dims_{label}_damping_paper"] = paper.get(f"{run}__damping_rate_rel_error")  # None: not rerun
        m[f"dims_{label}_h_over_c_ts"] = fom["h_over_c_ts"]
        rows.append({"run": label, "dim": case["domain.dim"], "direction": case["scene.direction"],
                     "n_per_side": case["gas.n"], "h_over_dx": case["kernel.h_factor"], "K": case["drag.K"],
                     "h_over_c_ts": fom["h_over_c_ts"], "courant": case["time.courant"],
                     "damping_rel_error_paper": m[f"dims_{label}_damping_paper"],
                     "damping_rel_error_remedies": fom["damping_rate_rel_error"],
                     "phase_rel_error_remedies": fom["phase_speed_rel_error"]})
    return m, pd.DataFrame(rows)


# ------------------------------------------------------------------ declared metrics


def metric_names(decl: dict) -> set[str]:
    """The names the declaration's metrics file holds (its config: the runs of each part)."""
    cfg = decl["config"]
    d, o, p, q = cfg["damping"], cfg["order"], cfg["pulse"], cfg["quadratic"]
    ks = [_k(K) for K in d["K"]]
    names = base.declare("damping_{c}_{k}", "phase_{c}_{k}", "b_{c}_{k}", c=list(d["configurations"]), k=ks)
    names |= base.declare("operator_{c}_{k}", c=("paper", "reconstruction"), k=ks)
    names |= base.declare("drift_lie_{k}", "drift_strang_{k}", "drift_strang_dt_half_{k}", "model_reconstruction_{k}",
                          "model_remedies_{k}", "model_remedies_dt_half_{k}", k=ks)
    names |= base.declare("{k}_change_{c}", k=[_k(d["K_unchanged"])], c=("reconstruction", "remedies"))
    names |= base.declare("order_{c}", "order_{c}_fit", "order_{c}_ratios", "order_{c}_differences",
                          c=list(o["configurations"]))
    names |= {"order_courant", "order_dt"}
    names |= base.declare("pulse_{k}_{c}", k=("asymmetry", "speed", "speed_right", "speed_left", "pair_updates"),
                          c=list(p["configurations"]))
    names |= base.declare("quad_{r}_{k}", r=list(q["dustybox"]["runs"]),
                          k=("decay_over_continuum", "momentum_drift", "deviation", "summed_rate",
                             "relative_displacement"))
    names |= base.declare("quad_{r}_{k}", r=list(q["two_streams"]["runs"]),
                          k=("decay_over_continuum", "momentum_drift", "relative_velocity_final",
                             "relative_velocity_continuum_final"))
    names |= base.declare("dims_{r}_{k}", r=list(cfg["dims"]["runs"]), k=("damping", "phase", "damping_paper",
                                                                           "h_over_c_ts"))
    return names


PARTS = ("damping", "order", "pulse", "quadratic", "dims")  # robustness.runs names these


def measure(study) -> dict:
    """Every part the measurement includes (under a variation: those ``robustness.runs`` names)."""
    cfg, m = study.config, {}
    if study.wants("damping"):
        md, damping = damping_part(study, cfg["damping"])
        m.update(md)
        study.table("remedies_damping", damping)
    if study.wants("order"):
        mo, order = order_part(study, cfg["order"])
        m.update(mo)
        study.table("remedies_order", order)
    if study.wants("pulse"):
        m.update(pulse_part(study, cfg["pulse"]))
    if study.wants("quadratic"):
        mq, quadratic, curves = quadratic_part(study, cfg["quadratic"])
        m.update(mq)
        study.table("remedies_quadratic", quadratic)
        study.table("remedies_quadratic_curves", curves)
    if study.wants("dims"):
        mdims, dims = dims_part(study, cfg["dims"])
        m.update(mdims)
        study.table("remedies_dims", dims)
    return m
