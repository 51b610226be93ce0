"""Measurements of the lattice study (issue 20): does the dusty wave's error converge with N at fixed h/dx,
and what on the lattice makes it stall where it does not.

Pure functions for a study engine.  They take the runs already made, as a mapping from a label to a
:class:`Run` (the case, its setup, its frames, the scene's own metrics ``scene.metrics(case, setup,
frames)`` and, if measured, the run's wall time), and return flat dicts of metrics (floats, lists of
floats, or None with the reason as a string under ``<name>__unmeasured``, ``base.UNMEASURED``).
Nothing here runs a simulation or writes a file; the figures (``plots.lattice``) are drawn from the
metrics.

Labels (:func:`label`): ``<series>_n<N>_h<H>``, e.g. ``d1case_n64_h1p2``: a series (a medium, a
dimension and direction, a layout), the particles per side N and h/dx written with ``p`` for the point.
Levels of one series and one h/dx form a convergence sequence in N.

Per run (:func:`level_metrics`), for the two figures of merit of the dusty wave
(``QUANTITIES``: the relative errors of the phase speed and of the damping rate against the exact
dispersion relation, ``theory.waves``):

* ``<label>__<q>``: the run's (the scene's measurement);
* ``<label>__<q>_model``: what the linearised SPH operator on the lattice predicts the run measures
  (:func:`model_prediction`: ``theory.lattice`` evolves the run's initial Bloch vector to the run's
  frame times, and the scene's own projection and fit are applied: the run without time stepping);
* ``<label>__<q>_branch``: the eigenvalue of the acoustic branch of B(k) (the error the lattice
  would give over long times), with ``<label>__branch_overlap`` (1: the branch has the continuum
  mode's shape; below about 0.9 a lattice mode has hybridised with it) and ``<label>__branch_weight``
  (the share of the initial wave it carries);
* ``<label>__<q>_residual``: run minus model, the time stepping's share;
* ``<label>__optical_over_ck``: the lattice's optical frequency (the gas and dust sublattices
  displaced against each other, ``theory.lattice.optical_frequency``) over the wave's c k;
  ``<label>__steps``, ``__frames`` (its size; its wall time is the benchmark's business, not a metric);
* on a glass (``layout.kind: glass``) the lattice model does not apply (refused, with the reason);
  instead ``<label>__drag_sum`` (the glass's summed drag rate along k, :func:`glass_drag_sum`) and
  ``<label>__<q>_effective_drag``: the continuum's error at K_eff = drag_sum K, i.e. what the
  coincident partner's missing drag alone would do.

Per series and h/dx (:func:`series_metrics`): ``<series>_h<H>__levels`` (the N), and for each q
``__<q>_slope`` (least squares of log|error| on log N over the measured levels: -p for an error
~ N^-p, about 0 for an error that stalls), ``__<q>_orders`` (successive log2 |e_i / e_i+1| between
levels), ``__<q>_self_orders`` (the SPEC's self-convergence orders of the measured quantity itself,
log2 |q_i - q_i+1| / |q_i+1 - q_i+2|), ``__<q>_finest``, ``__<q>_model_slope``, ``__<q>_model_finest``,
``__<q>_max_residual`` (largest |run - model| over the levels), ``__<q>_model_limit`` (the branch's
error at N = LIMIT_N per side, where it goes as N grows at this h/dx, with
``__<q>_model_limit_overlap``); and the lattice's own numbers: ``__optical_crossing_n`` (the N per
side at which the optical frequency reaches c k: a lattice mode crosses the wave there),
``__gas_sound_speed_error`` (the long-wave sound speed of the gas alone on the lattice against c,
along k: the error that stays at every N where no optical mode couples), ``__max_growth_rate``
(the largest Re lambda of B(k) over the box's wave vectors at the finest level: positive, the
lattice is linearly unstable) and ``__growth_e_folds`` (it times the run's duration).

The pulse over h/dx (:func:`pulse_metrics`, labels ``<series>_n<N>_h<H>`` of ``cases/waves.yaml``
runs): the run's pulse speed, the lattice operator's (:func:`lattice_linear_pulse`, tracked by the
scene's own ``pulse_track``), the continuum's at the run's K and (7.2).

Names: :func:`declared_names` and :func:`pulse_declared_names` give, for a set of labels, exactly
the names the functions write (their reasons aside), for a study's declaration.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from .. import kernel
from ..theory import lattice as tl
from ..theory import waves as theory
from .base import UNMEASURED

QUANTITIES = ("phase_speed_rel_error", "damping_rate_rel_error")
LABEL = re.compile(r"^(?P<series>[A-Za-z0-9]+(?:_[A-Za-z0-9]+)*?)_n(?P<n>[0-9]+)_h(?P<h>[0-9]+(?:p[0-9]+)?)$")
# |omega_opt dx| / c below which the optical frequency is round-off (sqrt of a curvature that vanishes
# identically for 0.75 < h/dx < 1.25 and at whole h/dx; elsewhere it is 1e-3 and more).
FLAT = 1e-6
PER_RUN = ("steps", "frames", "optical_over_ck", "branch_overlap", "branch_weight", "drag_sum")
PER_QUANTITY_RUN = ("", "_model", "_branch", "_residual", "_effective_drag")
PER_SERIES = ("levels", "optical_crossing_n", "gas_sound_speed_error", "max_growth_rate", "growth_e_folds")
PER_QUANTITY_SERIES = ("_slope", "_orders", "_self_orders", "_finest", "_model_slope", "_model_finest",
                       "_max_residual", "_model_limit", "_model_limit_overlap")
LIMIT_N = 65536   # the N per side at which the branch's error is taken as its N -> infinity limit


def h_slug(h_over_dx: float) -> str:
    """1.2 -> '1p2', 2.0 -> '2p0' (a label's h part)."""
    text = f"{float(h_over_dx):.6g}"
    return (text if "." in text else text + ".0").replace(".", "p")


def label(series: str, n: int, h_over_dx: float) -> str:
    """The label of one level: ``<series>_n<N>_h<H>``."""
    return f"{series}_n{int(n)}_h{h_slug(h_over_dx)}"


def parse_label(text: str) -> tuple[str, int, float]:
    """(series, N, h/dx) of a label; ValueError naming it when it is not one."""
    m = LABEL.match(text)
    if m is None:
        raise ValueError(f"lattice study: {text!r} is not a label <series>_n<N>_h<H> (e.g. d1case_n64_h1p2)")
    return m["series"], int(m["n"]), float(m["h"].replace("p", "."))


def series_key(series: str, h_over_dx: float) -> str:
    """``<series>_h<H>``: the prefix of the per-series metrics."""
    return f"{series}_h{h_slug(h_over_dx)}"


@dataclass(frozen=True)
class Run:
    """One run as the study engine made it.

    case, setup : the validated case and its built setup (``scenes.common.Setup``)
    frames      : a ``runner.Frame`` (step, t, state) per output (``runner.RunResult.frames``)
    metrics     : the scene's ``metrics(case, setup, frames)``
    seconds     : its wall time, when measured
    """

    case: object
    setup: object
    frames: list
    metrics: dict
    seconds: float | None = None


def as_run(obj) -> Run:
    """A :class:`Run` from a Run, a tuple (case, setup, frames, metrics[, seconds]) or a dict of those keys."""
    if isinstance(obj, Run):
        return obj
    if isinstance(obj, dict):
        return Run(obj["case"], obj["setup"], obj["frames"], obj["metrics"], obj.get("seconds"))
    return Run(*obj)


def _put(out: dict, name: str, value, reason: str = "") -> None:
    """out[name] = value, or None with ``reason`` under name__unmeasured when value is None or not finite."""
    bad = value is None or (isinstance(value, float) and not math.isfinite(value))
    if bad:
        out[name] = None
        out[name + UNMEASURED] = reason or "not a finite number"
    else:
        out[name] = value


# ------------------------------------------------------------------ the model of one run

def operator_of(case, setup) -> tl.LatticeOperator:
    """The ``theory.lattice`` operator of a dusty-wave case on its lattice (ValueError on a glass)."""
    from .. import lattice

    if case["layout.kind"] != "lattice":
        raise ValueError("the lattice operator describes lattices, not a glass")
    return tl.lattice_operator(case.scene.medium(case), case["domain.dim"], case["kernel.h_factor"], setup.dp,
                               lattice.dust_offset(case.doc), case["drag.eta2"])


def fitted_errors(case, times, a: np.ndarray) -> dict:
    """The scene's fit (``scenes.dustywave.fit_growth``, and its refusal of a non-monotone modulus) of a
    mode amplitude a(t), as the relative errors of phase speed and damping rate against the exact root."""
    scene = case.scene
    m, k = scene.medium(case), scene.wavenumber(case)
    lam = scene.fit_growth(np.asarray(times, dtype=float), a)
    mode = theory.wave_mode(m, k)
    c, g = float(mode.phase_speed), float(mode.damping_rate)
    out = {"phase_speed_rel_error": (-lam.imag / k - c) / c}
    d = np.diff(np.abs(a))
    if np.all(d < 0.0) or np.all(d > 0.0):
        out["damping_rate_rel_error"] = (-lam.real - g) / g
    else:
        out["damping_rate_rel_error"] = None
        out["damping_rate_rel_error" + UNMEASURED] = (
            f"the model's mode amplitude is not monotone ({int((d > 0).sum())} rises, {int((d < 0).sum())} falls): "
            "no exponential to fit, as in the scene's measurement")
    return out


def model_prediction(case, setup, times) -> dict:
    """What the linearised SPH equations on the case's lattice predict for a run measured at ``times``.

    The initial Bloch vector of the scene's wave (``theory.lattice.initial_vector``) is evolved by
    expm(B(k) t) (no time stepping), projected onto the continuum's right-moving mode like the
    scene's fields (``scenes.dustywave.right_mode``), and fitted like them: keys ``<q>`` (as
    :func:`fitted_errors`), ``<q>_branch`` (from the branch's eigenvalue), ``branch_overlap``,
    ``branch_weight``, ``optical_over_ck``.
    """
    scene = case.scene
    op = operator_of(case, setup)
    m = scene.medium(case)
    kv = scene.wave_vector(case)
    k = float(np.linalg.norm(kv))
    Y0 = tl.initial_vector(op, kv, scene.initial_amplitudes(case), case["scene.density_init"])
    Y = tl.evolve(op, kv, Y0, times)
    _, e, left = scene.right_mode(m, k)
    a = tl.measured_fields(op, Y, kv) @ left / (left @ e)
    out = fitted_errors(case, times, a)
    br = tl.branch(op, kv, Y0)
    mode = theory.wave_mode(m, k)
    c, g = float(mode.phase_speed), float(mode.damping_rate)
    out["phase_speed_rel_error_branch"] = (tl.speed(br.lam, k) - c) / c
    out["damping_rate_rel_error_branch"] = (-br.lam.real - g) / g
    out["branch_overlap"], out["branch_weight"] = br.overlap, br.weight
    out["optical_over_ck"] = tl.optical_frequency(op) / (k * c)
    return out


def glass_drag_sum(setup, kvec) -> float:
    """Mean over the gas of s sum_j (m_j / rhohat_j) W_aj (r_aj.khat)^2 / (r_aj^2 + eta^2), the summed rate of
    (2.17) for a relative velocity along k in units of the continuum's K / rhohat_g (1 in the continuum;
    the drag of a run's initial positions).  Brute force over the model's gas-dust pairs."""
    model, st = setup.model, setup.state
    k = np.atleast_1d(np.asarray(kvec, dtype=float))
    khat = k / np.linalg.norm(k)
    pairs = model.gas_dust_pairs(st.gas.x, st.dust.x)
    r2 = pairs.r**2
    proj = (pairs.dx @ khat) ** 2
    w = kernel.W(pairs.r, model.h, model.dim)
    vol = st.dust.m[pairs.j] / st.dust.rhohat[pairs.j]
    eta2 = model.drag.eta2 * model.h**2
    per_gas = np.bincount(pairs.i, weights=model.dim * vol * w * proj / (r2 + eta2), minlength=st.gas.n)
    return float(per_gas.mean())


def effective_drag_errors(case, drag_sum: float) -> dict:
    """The continuum's relative errors in phase speed and damping at K_eff = drag_sum K against K."""
    m, k = case.scene.medium(case), case.scene.wavenumber(case)
    exact = theory.wave_mode(m, k)
    eff = theory.wave_mode(theory.WaveMedium(m.c0, m.theta_g, m.rho_g, m.rho_d, float(m.K) * drag_sum), k)
    c, g = float(exact.phase_speed), float(exact.damping_rate)
    return {"phase_speed_rel_error": (float(eff.phase_speed) - c) / c,
            "damping_rate_rel_error": (float(eff.damping_rate) - g) / g}


def _frame_times(run: Run) -> np.ndarray:
    return np.array([f.t for f in run.frames], dtype=float)


def level_metrics(runs: dict) -> dict:
    """The per-run metrics of every labelled run (module docstring)."""
    out = {}
    for name, raw in sorted(runs.items()):
        parse_label(name)
        run = as_run(raw)
        case = run.case
        out[f"{name}__steps"] = int(run.setup.steps)
        out[f"{name}__frames"] = len(run.frames)
        glass = case["layout.kind"] == "glass"
        if glass:
            reason = "the lattice operator (theory.lattice) describes lattices, not a glass"
            model = {}
            S = glass_drag_sum(run.setup, case.scene.wave_vector(case))
            out[f"{name}__drag_sum"] = S
            eff = effective_drag_errors(case, S)
            for key in ("optical_over_ck", "branch_overlap", "branch_weight"):
                _put(out, f"{name}__{key}", None, reason)
        else:
            reason = ""
            model = model_prediction(case, run.setup, _frame_times(run))
            _put(out, f"{name}__drag_sum", None, "on a lattice the summed drag is part of the model (B(k))")
            for key in ("optical_over_ck", "branch_overlap", "branch_weight"):
                out[f"{name}__{key}"] = float(model[key])
        for q in QUANTITIES:
            value = run.metrics.get(q)
            _put(out, f"{name}__{q}", None if value is None else float(value),
                 run.metrics.get(q + UNMEASURED, "not measured by the scene"))
            if glass:
                _put(out, f"{name}__{q}_model", None, reason)
                _put(out, f"{name}__{q}_branch", None, reason)
                _put(out, f"{name}__{q}_residual", None, reason)
                out[f"{name}__{q}_effective_drag"] = eff[q]
                continue
            _put(out, f"{name}__{q}_model", model.get(q), model.get(q + UNMEASURED, ""))
            _put(out, f"{name}__{q}_branch", float(model[q + "_branch"]))
            _put(out, f"{name}__{q}_effective_drag", None, "on a lattice the summed drag is part of the model (B(k))")
            run_v, mod_v = out[f"{name}__{q}"], out[f"{name}__{q}_model"]
            _put(out, f"{name}__{q}_residual", None if run_v is None or mod_v is None else run_v - mod_v,
                 "the run or the model gives no value")
    return out


# ------------------------------------------------------------------ convergence in N

def convergence(ns, errors) -> dict:
    """Observed convergence of errors e_i at levels N_i (increasing): {'slope', 'orders', 'self_orders'}.

    slope       : least-squares slope of log|e| on log N over the levels with a finite, non-zero
                  error (None with a reason when fewer than two): -p for e ~ N^-p;
    orders      : log2 |e_i| / |e_i+1| per pair of successive levels, divided by log2 (N_i+1 / N_i)
                  (the order p between them; None where a level has no value);
    self_orders : log2 (|e_i - e_i+1| / |e_i+1 - e_i+2|) / log2 (N_i+1 / N_i), the order of the
                  quantity's own convergence (SPEC, "Self-convergence"), whatever its limit.
    Reasons under '<key>__unmeasured'.
    """
    ns = np.asarray(ns, dtype=float)
    if ns.size and np.any(np.diff(ns) <= 0):
        raise ValueError("convergence: the levels must increase")
    e = [None if v is None or not math.isfinite(v) else float(v) for v in errors]
    out = {}
    good = [(n, abs(v)) for n, v in zip(ns, e) if v is not None and v != 0.0]
    if len(good) >= 2:
        x, y = np.log([g[0] for g in good]), np.log([g[1] for g in good])
        out["slope"] = float(np.polyfit(x, y, 1)[0])
    else:
        out["slope"] = None
        out["slope" + UNMEASURED] = f"{len(good)} level(s) with a measured, non-zero error: a slope needs two"
    orders, missing = [], False
    for i in range(len(e) - 1):
        if e[i] is None or e[i + 1] is None or e[i] == 0.0 or e[i + 1] == 0.0:
            orders.append(None)
            missing = True
        else:
            orders.append(float(np.log(abs(e[i]) / abs(e[i + 1])) / np.log(ns[i + 1] / ns[i])))
    out["orders"] = orders
    if missing:
        out["orders" + UNMEASURED] = "a level gives no error (None), or an error of exactly 0"
    selfo, missing = [], False
    for i in range(len(e) - 2):
        vals = e[i:i + 3]
        if any(v is None for v in vals) or vals[1] == vals[2] or vals[0] == vals[1]:
            selfo.append(None)
            missing = True
        else:
            selfo.append(float(np.log(abs(vals[0] - vals[1]) / abs(vals[1] - vals[2])) / np.log(ns[i + 1] / ns[i])))
    out["self_orders"] = selfo
    if missing:
        out["self_orders" + UNMEASURED] = "a level gives no value, or two successive levels agree exactly"
    return out


def _branch_at(case, setup, n: int) -> dict:
    """The branch's relative errors (and overlap) of the case's wave on its lattice with n per side."""
    from .. import lattice

    m = case.scene.medium(case)
    L = float(setup.dp * case["gas.n"])
    op = tl.lattice_operator(m, case["domain.dim"], case["kernel.h_factor"], L / n, lattice.dust_offset(case.doc),
                             case["drag.eta2"])
    kv = case.scene.wave_vector(case)
    k = float(np.linalg.norm(kv))
    br = tl.branch(op, kv)
    mode = theory.wave_mode(m, k)
    c, g = float(mode.phase_speed), float(mode.damping_rate)
    return {"phase_speed_rel_error": (tl.speed(br.lam, k) - c) / c, "damping_rate_rel_error": (-br.lam.real - g) / g,
            "overlap": br.overlap}


def gas_sound_speed_error(dim: int, h_over_dx: float, direction) -> float:
    """c_lattice / c - 1 of a gas alone on the lattice at long wavelength along ``direction`` (by
    ``theory.lattice``: a medium of negligible dust, far below the optical crossing)."""
    m = theory.WaveMedium(1.0, 1.0 - 1e-9, 1.0, 1.0, 0.0)
    n = 4096
    op = tl.lattice_operator(m, dim, h_over_dx, 1.0 / n, 0.5)
    d = np.asarray(direction, dtype=float)
    kv = 2.0 * np.pi * d / np.linalg.norm(d)
    return tl.speed(tl.branch(op, kv).lam, float(np.linalg.norm(kv))) / float(m.c_no_drag) - 1.0


def series_metrics(runs: dict, levels: dict | None = None) -> dict:
    """The per-series metrics (module docstring) of labelled runs grouped by (series, h/dx); ``levels``:
    their :func:`level_metrics` when already computed."""
    groups: dict[tuple[str, float], list[tuple[int, str]]] = {}
    for name in runs:
        series, n, h = parse_label(name)
        groups.setdefault((series, h), []).append((n, name))
    levels = level_metrics(runs) if levels is None else levels
    out = {}
    for (series, h), members in sorted(groups.items()):
        members.sort()
        key = series_key(series, h)
        ns = [n for n, _ in members]
        out[f"{key}__levels"] = ns
        first = as_run(runs[members[0][1]])
        case = first.case
        lattice_layout = case["layout.kind"] == "lattice"
        for q in QUANTITIES:
            run_e = [levels[f"{name}__{q}"] for _, name in members]
            conv = convergence(ns, run_e)
            for part in ("slope", "orders", "self_orders"):
                _put(out, f"{key}__{q}_{part}", conv[part], conv.get(part + UNMEASURED, ""))
                if conv.get(part + UNMEASURED) and conv[part] is not None:
                    out[f"{key}__{q}_{part}{UNMEASURED}"] = conv[part + UNMEASURED]
            _put(out, f"{key}__{q}_finest", run_e[-1], levels.get(f"{members[-1][1]}__{q}{UNMEASURED}", ""))
            mod_e = [levels[f"{name}__{q}_model"] for _, name in members]
            mconv = convergence(ns, mod_e)
            _put(out, f"{key}__{q}_model_slope", mconv["slope"], mconv.get("slope" + UNMEASURED, "")
                 if lattice_layout else "the lattice operator describes lattices, not a glass")
            _put(out, f"{key}__{q}_model_finest", mod_e[-1],
                 levels.get(f"{members[-1][1]}__{q}_model{UNMEASURED}", ""))
            if lattice_layout:
                lim = _branch_at(case, first.setup, LIMIT_N)
                out[f"{key}__{q}_model_limit"] = lim[q]
                out[f"{key}__{q}_model_limit_overlap"] = lim["overlap"]
            else:
                _put(out, f"{key}__{q}_model_limit", None, "the lattice operator describes lattices, not a glass")
                _put(out, f"{key}__{q}_model_limit_overlap", None, "the lattice operator describes lattices, not a glass")
            res = [levels[f"{name}__{q}_residual"] for _, name in members]
            finite = [abs(r) for r in res if r is not None]
            _put(out, f"{key}__{q}_max_residual", max(finite) if finite else None,
                 "no level has both a run and a model value")
        if lattice_layout:
            op = operator_of(case, first.setup)
            kv = case.scene.wave_vector(case)
            mode = theory.wave_mode(case.scene.medium(case), float(np.linalg.norm(kv)))
            w_dx = tl.optical_frequency(op) * first.setup.dp                 # omega_opt dx: fixed at fixed h/dx
            L = float(first.setup.dp * case["gas.n"])
            ck = float(mode.phase_speed) * float(np.linalg.norm(kv))
            flat = abs(w_dx) <= FLAT * float(case["gas.c"])
            _put(out, f"{key}__optical_crossing_n", None if flat else ck * L / abs(w_dx),
                 "no optical frequency on this lattice (the dust lattice's kernel sum has no curvature at the "
                 "gas, to round-off): no crossing")
            out[f"{key}__gas_sound_speed_error"] = gas_sound_speed_error(case["domain.dim"], h, kv)
            last = as_run(runs[members[-1][1]])
            rate, _ = tl.max_growth_rate(operator_of(last.case, last.setup), last.case["gas.n"])
            out[f"{key}__max_growth_rate"] = rate
            out[f"{key}__growth_e_folds"] = rate * last.setup.steps * last.setup.dt
        else:
            reason = "the lattice operator describes lattices, not a glass"
            for p in ("optical_crossing_n", "gas_sound_speed_error", "max_growth_rate", "growth_e_folds"):
                _put(out, f"{key}__{p}", None, reason)
    return out


def lattice_study_metrics(runs: dict) -> dict:
    """Every metric of the lattice study for the labelled runs: :func:`level_metrics` and :func:`series_metrics`."""
    out = level_metrics(runs)
    out.update(series_metrics(runs, out))
    return out


def declared_names(labels) -> set[str]:
    """The metric names :func:`lattice_study_metrics` writes for runs with these labels (the reasons aside)."""
    names = set()
    series = set()
    for name in labels:
        s, _, h = parse_label(name)
        series.add(series_key(s, h))
        names |= {f"{name}__{p}" for p in PER_RUN}
        names |= {f"{name}__{q}{suffix}" for q in QUANTITIES for suffix in PER_QUANTITY_RUN}
    for key in series:
        names |= {f"{key}__{p}" for p in PER_SERIES}
        names |= {f"{key}__{q}{suffix}" for q in QUANTITIES for suffix in PER_QUANTITY_SERIES}
    return names


# ------------------------------------------------------------------ the pulse over h/dx

PULSE = ("pulse_speed", "pulse_speed_model", "pulse_speed_linear_theory", "c_infinite_drag",
         "pulse_speed_rel_error_vs_7_2", "pulse_speed_model_rel_error_vs_7_2", "pulse_speed_residual")


def lattice_linear_pulse(case, setup, times) -> np.ndarray:
    """Gas velocities [nt, n] of the 1D pulse scene (``scenes.waves``) under the linearised SPH equations
    on its lattice: each Fourier mode of the cell index advanced by expm(B(k) t) of ``theory.lattice``
    (densities uniform at t = 0, the scene's initial velocities)."""
    op = operator_of(case, setup)
    s0 = setup.state
    n, dp = s0.gas.n, setup.dp
    ks = 2.0 * np.pi * np.fft.fftfreq(n, d=dp)
    sl = tl.slices(1)
    Vg, Vd = np.fft.fft(s0.gas.v[:, 0]) / n, np.fft.fft(s0.dust.v[:, 0]) / n
    B = np.array([tl.bloch_matrix(op, [kk]) for kk in ks])
    y0 = np.zeros((n, 7), dtype=complex)
    y0[:, sl["v_g"].start], y0[:, sl["v_d"].start] = Vg, Vd
    y = theory.propagate(B, y0, np.asarray(times, dtype=float))      # [nk, nt, 7]
    return np.fft.ifft(y[:, :, sl["v_g"].start].T * n, axis=1).real


def pulse_metrics(runs: dict) -> dict:
    """Per labelled pulse run (``cases/waves.yaml`` at some h/dx): the run's pulse speed, the lattice
    operator's (:func:`lattice_linear_pulse` tracked by the scene's own ``pulse_track``), the continuum's
    at the run's K, (7.2), and the relative errors against (7.2) and of the run against the model."""
    out = {}
    for name, raw in sorted(runs.items()):
        parse_label(name)
        run = as_run(raw)
        case, setup, fom = run.case, run.setup, run.metrics
        times = _frame_times(run)
        v = lattice_linear_pulse(case, setup, times)
        x0 = setup.state.gas.x[:, 0]
        track = case.scene.pulse_track(case, times, [x0] * len(times), list(v))
        c_inf = float(fom["c_infinite_drag"])
        speed = fom.get("pulse_speed")
        _put(out, f"{name}__pulse_speed", speed, fom.get("pulse_speed" + UNMEASURED, ""))
        _put(out, f"{name}__pulse_speed_model", track["speed"], track["unmeasured"])
        _put(out, f"{name}__pulse_speed_linear_theory", fom.get("pulse_speed_linear_theory"),
             fom.get("pulse_speed_linear_theory" + UNMEASURED, ""))
        out[f"{name}__c_infinite_drag"] = c_inf
        sp, md = out[f"{name}__pulse_speed"], out[f"{name}__pulse_speed_model"]
        _put(out, f"{name}__pulse_speed_rel_error_vs_7_2", None if sp is None else sp / c_inf - 1.0, "no run speed")
        _put(out, f"{name}__pulse_speed_model_rel_error_vs_7_2", None if md is None else md / c_inf - 1.0,
             "no model speed")
        _put(out, f"{name}__pulse_speed_residual", None if sp is None or md is None else sp / md - 1.0,
             "the run or the model gives no speed")
    return out


def pulse_declared_names(labels) -> set[str]:
    """The names :func:`pulse_metrics` writes for these labels (the reasons aside)."""
    return {f"{name}__{p}" for name in labels for p in PULSE}


# ------------------------------------------------------------------ the study engine's interface


def runs_of(study) -> dict:
    """{label: Run} of the study's runs (``engine.Study.runs``; under a variation the ones it reruns)."""
    return {label: Run(r.case, r.setup, r.frames, r.metrics) for label, r in
            ((label, study.runs[label]) for label in study.runs)}


def metric_names(decl: dict) -> set[str]:
    """The lattice study's names for the declaration's runs (``workflow/studies/lattice.yaml``, ``glass.yaml``)."""
    return declared_names(decl["runs"])


def measure(study) -> dict:
    return lattice_study_metrics(runs_of(study))

