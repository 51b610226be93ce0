"""Beyond the paper (issue 14): each remedy on the test where the paper's scheme fails.

What is run is the declaration's ``config`` (every run a case file and ``--set`` overrides):

* ``damping`` -- the over-damping remedy.  The dusty wave (``cases/dustywave.yaml``) at 64
  particles per wavelength, h = dx, the paper's dt (dt c / h = 0.3), for each K and each
  configuration (the paper's scheme, ``drag.reconstruction: limited``, ``integrator: strang``
  with symmetric sweeps, both, both at dt/2): the damping and phase errors against the exact
  mode (``scenes.dustywave``), beside the linearised SPH operator with and without the
  reconstruction (``studies.waves_linear``: no time stepping), and the drift model of the time
  splitting (``theory.drag.strang_drift_factor``, ``lie_drift_factor``, b = dt / t_s).
* ``order`` -- the second-order coupling.  The dusty wave at K = 10 over the declared step sizes
  (ratio 2, at least five for an order) for each configuration, every level ending at the same
  time (the coarsest level's step count, doubled per level).  What converges is the wave itself:
  the right-moving mode's a(t_end) / a(0) (``mode_at_end``, the scene's own projection), whose
  modulus (the decay) and argument (the phase) are each a ladder q_1 ... q_k; their observed
  orders and whether an order holds are the claims engine's one definition
  (``convergence.observed_orders``, ``convergence.order_holds``: the last two orders decide), and a
  configuration's order is the smaller of the two ladders' (``asymptotic_order``).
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


def _scene_value(m: dict, key: str, fom: dict, metric: str, run: str) -> None:
    """m[key] = the scene's metric of a run, or unmeasured with the scene's own reason (a wave mode whose
    amplitude rises and falls has no damping rate), named by the run."""
    if fom.get(metric + base.UNMEASURED):
        base.unmeasured(m, key, f"{run}: {fom[metric + base.UNMEASURED]}")
    else:
        m[key] = fom[metric]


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
            _scene_value(m, f"damping_{name}_{k}", fom, "damping_rate_rel_error", f"run {name} at $K = {K}$")
            _scene_value(m, f"phase_{name}_{k}", fom, "phase_speed_rel_error", f"run {name} at $K = {K}$")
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
        a, b0 = m[f"damping_{name}_{k1}"], m[f"damping_paper_{k1}"]
        if a is None or b0 is None:
            base.unmeasured(m, f"{k1}_change_{name}", "a damping rate it differences is unmeasured")
        else:
            m[f"{k1}_change_{name}"] = a - b0
    return m, pd.DataFrame(rows)


# ------------------------------------------------------------------ order


def asymptotic_order(levels: list[float]) -> tuple[float | None, str]:
    """The order a self-convergence ladder q_1 ... q_k (coarse to fine, ratio 2) shows, by the claims
    engine's one definition (``convergence.observed_orders``, ``convergence.order_holds``): the smaller of its last
    two observed orders, which is the largest order that holds on it, so that a claim "order >= p" on this
    number is ``order_holds(levels, p)``; (None, why) where no order holds (too few levels, differences
    that change sign over the last three, no change at all)."""
    from .. import convergence  # the claims engine's one definition of an order

    if len(levels) < convergence.MIN_ORDER_LEVELS:
        return None, f"{len(levels)} levels: too few for an asymptotic order (at least {convergence.MIN_ORDER_LEVELS})"
    p = min(convergence.observed_orders(levels)[-2:])
    if not convergence.order_holds(levels, p):
        return None, f"no asymptotic order: {convergence.convergence_text('dt', levels)}"
    return float(p), ""


def mode_at_end(case, frames) -> complex:
    """a(t_end) / a(0): the right-moving mode's component (the scene's measurement, ``scenes.dustywave``:
    each field's Fourier coefficient at the current positions, along the mode's left eigenvector) at the
    last frame over the first. Its modulus is the wave's decay over the run, its argument its phase."""
    sc = case.scene
    medium, k, kv = sc.medium(case), sc.wavenumber(case), sc.wave_vector(case)
    _, e, left = sc.right_mode(medium, k)
    a = [complex(sc.fourier_amplitudes(frames[n].state, medium, kv) @ left / (left @ e)) for n in (0, -1)]
    return a[1] / a[0]


def two_term_orders(p1: float, k: int) -> list[float]:
    """The observed orders p_1 ... p_k of a ladder whose error is e(dt) = A dt^2 + B dt, from its first.

    With r = B / (A dt) at the first level, q_i - q_{i+1} = (3/4) A dt^2 + (1/2) B dt and the next difference
    is (3/16) A dt^2 + (1/4) B dt, so p = log2(4 (3 + 2r) / (3 + 4r)), r doubling per level: 2 where B = 0,
    falling to 1 as the first-order term takes over. p_1 in (1, 2) gives r = 3 (4 - 2^p1) / (4 (2^p1 - 2)).
    """
    if not 1.0 < p1 < 2.0:
        raise ValueError(f"two_term_orders: p1 = {p1} is outside (1, 2), where A dt^2 + B dt (A, B > 0) has none")
    R = 2.0**p1
    r = 3.0 * (4.0 - R) / (4.0 * (R - 2.0))
    return [float(np.log2(4.0 * (3.0 + 2.0 * r * 2**i) / (3.0 + 4.0 * r * 2**i))) for i in range(k)]


QUANTITIES = ("amplitude", "phase")  # of a(t_end)/a(0): each a ladder of its own


def order_part(study, cfg: dict) -> tuple[dict, pd.DataFrame]:
    """Self-convergence in dt: per configuration and level the mode's a(t_end)/a(0) (``mode_at_end``), its
    modulus and argument each a ladder judged by ``asymptotic_order``; the configuration's order is the
    smaller of the two (None where either has none). Beside it, ``two_term_orders``: the orders that a
    first-order term B dt beside a second-order A dt^2 would give after each ladder's first observed order
    (a model fed with that measured order, so it can show the cause and cannot refute)."""
    from .. import convergence  # the claims engine's one definition of an order

    courant = [float(c) for c in cfg["courant"]]
    if any(not np.isclose(a / b, 2.0) for a, b in zip(courant, courant[1:])):
        raise ValueError(f"remedies: order.courant {courant} must halve from level to level")
    m, rows = {"order_courant": courant}, []
    for name, extra in cfg["configurations"].items():
        ratios, dts, bs, steps = [], [], [], None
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
            ratios.append(mode_at_end(case, result.frames))
            dts.append(setup.dt)
            bs.append(setup.dt / float(case.scene.medium(case).stopping_time))
        ladders = {"amplitude": [abs(a) for a in ratios], "phase": [float(np.angle(a)) for a in ratios]}
        found, why, model, model_why = [], [], [], []
        for q, values in ladders.items():
            p, reason = asymptotic_order(values)
            orders = convergence.observed_orders(values)
            m[f"order_{name}_{q}"] = values
            m[f"order_{name}_{q}_orders"] = orders
            m[f"order_{name}_{q}_convergence"] = convergence.convergence_text("dt", values)
            found.append(p)
            why += [f"{q}: {reason}"] if p is None else []
            # the model A dt^2 + B dt, its r fitted to this ladder's first order: the orders it predicts after it
            if orders and 1.0 < orders[0] < 2.0:
                m[f"order_{name}_{q}_two_term"] = two_term_orders(orders[0], len(orders))
                model.append(min(m[f"order_{name}_{q}_two_term"][-2:]))
            else:
                reason = (f"{q}: its first observed order {orders[0]:.4f} is outside (1, 2), where "
                          r"$A\,\mathrm{d}t^2 + B\,\mathrm{d}t$ ($A, B > 0$) has none" if orders
                          else f"{q}: no observed order (fewer than 3 levels)")
                base.unmeasured(m, f"order_{name}_{q}_two_term", reason)
                model_why.append(reason)
        if why:
            base.unmeasured(m, f"order_{name}", "; ".join(why))
        else:
            m[f"order_{name}"] = min(found)
        if model_why:
            base.unmeasured(m, f"order_{name}_two_term", "; ".join(model_why))
        else:
            m[f"order_{name}_two_term"] = min(model)
        for n, (c, dt, b) in enumerate(zip(courant, dts, bs)):
            row = {"configuration": name, "courant": c, "dt": dt, "b": b}
            for q, values in ladders.items():
                orders = m[f"order_{name}_{q}_orders"]
                row[q] = values[n]
                row[f"{q}_difference_to_next"] = abs(values[n] - values[n + 1]) if n + 1 < len(values) else None
                row[f"{q}_order"] = orders[n] if n < len(orders) else None
            rows.append(row)
    m["order_dt"] = [float(x) for x in dts]
    m["order_b"] = [float(x) for x in bs]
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
        _scene_value(m, f"dims_{label}_damping", fom, "damping_rate_rel_error", f"run {label}")
        _scene_value(m, f"dims_{label}_phase", fom, "phase_speed_rel_error", f"run {label}")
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
    names |= base.declare("order_{c}", "order_{c}_two_term", c=list(o["configurations"]))
    names |= base.declare("order_{c}_{q}", "order_{c}_{q}_orders", "order_{c}_{q}_convergence",
                          "order_{c}_{q}_two_term", c=list(o["configurations"]), q=QUANTITIES)
    names |= {"order_courant", "order_dt", "order_b"}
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
