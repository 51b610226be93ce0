"""A Gaussian velocity pulse in a uniform dusty gas: Monaghan (1997), section 7, Fig. 3.

Initial conditions.  Gas and dust on periodic lattices of one spacing dp in
[xmin, xmax) (the paper: "100 particles", "Delta x the spacing between
particles of the same type"; the domain, its boundaries and the interleave
are not stated and are chosen in the case file), masses m = rhohat dp,
uniform density and void fraction, and the velocity perturbation (7.3)

    v = A c0 exp(-(x - x0)^2 / d^2),   d = ``scene.width`` dp,

given to the phases named by ``scene.perturb``.

Measurement of the pulse speed (``pulse_track``).  At every output time the
peak of each half-pulse of the gas velocity is located: the right one in
(x0, x0 + L/2), the left one in (x0 - L/2, x0), each as the vertex of a
least-squares parabola through the particles within d/2 of the fastest
particle of that half.  The speed is the slope of a straight-line fit of the
half-separation of the two peaks against time, over the frames in which
both peaks lie at least ``scene.fit_from`` d from the origin and from its
antipode (the two halves have separated and have not yet met across the
periodic boundary).

Theory.  (7.1), (7.2), and the exact linear solution of the same initial
condition at the case's finite K (``linear_pulse``): every Fourier mode of
the periodic box evolved by expm(M t) of ``theory.waves``, then measured by
the same fit, so that the theory speed carries the same method bias.
"""

from __future__ import annotations

import numpy as np

from ..case import CaseError
from ..schema import choice, num
from ..state import State
from ..theory import waves as theory
from .common import lattice, make_setup, phase

NAME = "waves"
DIMS = (1,)
# Overrides that make cases/waves.yaml a run of a fraction of a second (the registry test,
# tests/test_scenes.py).
QUICK = {"time.t_end": 0.03}
PARAMS = {
    "amplitude": num("Pulse amplitude A in units of gas.c, (7.3).", 0.05, "gas.c", exclusive_minimum=0.0),
    "width": num("Pulse width d in units of the particle spacing, (7.3).", 10.0, "dp", exclusive_minimum=0.0),
    "x0": num("Pulse centre.", 0.0, "length"),
    "perturb": choice("Which phases carry the initial velocity pulse.", ["both", "gas"], "both"),
    "fit_from": num("The speed fit uses frames whose half-pulse centres lie at least this many widths d "
                    "from the pulse origin and from its antipode.", 1.5, "d", exclusive_minimum=0.0),
}


def check(doc: dict) -> None:
    if not doc["domain"]["periodic"]:
        raise CaseError("domain.periodic", "the waves scene needs a periodic domain")
    if doc["dust"]["n"] != doc["gas"]["n"]:
        raise CaseError("dust.n", f"the waves scene puts both phases on lattices of one spacing: dust.n must "
                                  f"equal gas.n = {doc['gas']['n']}")
    if not doc["physics"]["pressure"]:
        raise CaseError("physics.pressure", "a sound pulse needs physics.pressure")
    L = doc["domain"]["xmax"] - doc["domain"]["xmin"]
    d = doc["scene"]["width"] * L / doc["gas"]["n"]
    if 4.0 * doc["scene"]["fit_from"] * d >= L:
        raise CaseError("scene.fit_from", f"the fit window is empty: 4 fit_from d = {4 * doc['scene']['fit_from'] * d:g}"
                                          f" >= the box length {L:g}")


def medium(case) -> theory.WaveMedium:
    K = case["drag.K"] if case["physics.drag"] else 0.0
    return theory.WaveMedium(c0=case["gas.c"], theta_g=case["gas.theta"], rho_g=case["gas.rho"],
                             rho_d=case["dust.rho"], K=K)


def box_length(case) -> float:
    return case["domain.xmax"] - case["domain.xmin"]


def spacing(case) -> float:
    return box_length(case) / case["gas.n"]


def pulse(case, x) -> np.ndarray:
    """(7.3) on the periodic box: the nearest image of the pulse centre."""
    L = box_length(case)
    d = case["scene.width"] * spacing(case)
    s = x - case["scene.x0"]
    s = s - L * np.round(s / L)
    return case["scene.amplitude"] * case["gas.c"] * np.exp(-(s / d) ** 2)


def build(case):
    xmin, xmax = case["domain.xmin"], case["domain.xmax"]
    x_g, dp = lattice(xmin, xmax, case["gas.n"], case["layout.gas_placement"])
    x_d = x_g + (0.5 * dp if case["layout.interleave"] == "staggered" else 0.0)
    x_d = xmin + np.mod(x_d - xmin, xmax - xmin)
    rh_g = case["gas.rho"] * case["gas.theta"]
    rh_d = case["dust.rho"] * case["dust.theta"]
    v_d = pulse(case, x_d) if case["scene.perturb"] == "both" else 0.0
    gas = phase(x_g, pulse(case, x_g), rh_g * dp, rh_g, case["gas.theta"])
    dust = phase(x_d, v_d, rh_d * dp, rh_d, case["dust.theta"])
    return make_setup(case, State(gas, dust), dp)


# ------------------------------------------------------------------ measurement

def peak_position(s, v, half_window) -> float:
    """Vertex of a least-squares parabola through the points within ``half_window`` of the largest v."""
    i = int(np.argmax(v))
    near = np.abs(s - s[i]) <= half_window
    if near.sum() < 3:
        return float(s[i])
    a, b = parabola(s[near] - s[i], v[near])
    if not a < 0.0:  # (a nan from three points on a vertical line, too: no vertex)
        return float(s[i])
    return float(s[i] - 0.5 * b / a)


def parabola(u, v) -> tuple[float, float]:
    """(a, b) of the least-squares parabola v = a u^2 + b u + c through >= 3 points.

    The normal equations [S4 S3 S2; S3 S2 S1; S2 S1 S0] (a, b, c) = (T2, T1, T0), S_k = sum u^k and
    T_k = sum u^k v, solved by Cramer's rule: np.polyfit's answer (its SVD, the oracle in the tests) to
    round-off for the few, centred points of a peak, at a tenth of its cost (a pulse is fitted at
    every frame of every run).
    """
    u, v = np.asarray(u, dtype=float), np.asarray(v, dtype=float)
    scale = float(np.abs(u).max())  # fitted in u / scale, of order one (np.polyfit scales its columns too)
    if not scale > 0.0:
        return float("nan"), float("nan")
    u = u / scale
    u2 = u * u
    s0, s1, s2, s3, s4 = float(u.size), float(u.sum()), float(u2.sum()), float((u2 * u).sum()), float((u2 * u2).sum())
    t0, t1, t2 = float(v.sum()), float((u * v).sum()), float((u2 * v).sum())
    det = s4 * (s2 * s0 - s1 * s1) - s3 * (s3 * s0 - s1 * s2) + s2 * (s3 * s1 - s2 * s2)
    if det == 0.0:
        return float("nan"), float("nan")
    a = (t2 * (s2 * s0 - s1 * s1) - s3 * (t1 * s0 - s1 * t0) + s2 * (t1 * s1 - s2 * t0)) / det
    b = (s4 * (t1 * s0 - t0 * s1) - t2 * (s3 * s0 - s1 * s2) + s2 * (s3 * t0 - t1 * s2)) / det
    return a / (scale * scale), b / scale


def pulse_track(case, times, positions, velocities) -> dict:
    """Fitted peak of each half-pulse at each time, and the speed of their linear fit.

    positions, velocities: sequences of [n] arrays (gas particles) at ``times``.
    The right half-pulse is looked for in (x0, x0 + L/2), the left one in
    (x0 - L/2, x0); each peak is the vertex of a parabola fitted to the gas
    velocities within d/2 of the fastest particle of that half.
    """
    L, x0 = box_length(case), case["scene.x0"]
    d = case["scene.width"] * spacing(case)
    X_right, X_left, A_right, A_left = [], [], [], []
    for x, v in zip(positions, velocities):
        s = x - x0
        s = s - L * np.round(s / L)  # centred on the pulse origin, in [-L/2, L/2]
        right, left = s > 0.0, s < 0.0
        X_right.append(peak_position(s[right], v[right], 0.5 * d))
        X_left.append(peak_position(s[left], v[left], 0.5 * d))
        A_right.append(float(v[right].max()))
        A_left.append(float(v[left].max()))
    t = np.asarray(times, dtype=float)
    X_right, X_left = np.array(X_right), np.array(X_left)
    margin = case["scene.fit_from"] * d
    near, far = np.minimum(X_right, -X_left), np.maximum(X_right, -X_left)
    window = (near >= margin) & (far <= 0.5 * L - margin)
    out = {"t": t, "X_right": X_right, "X_left": X_left, "amp_right": np.array(A_right),
           "amp_left": np.array(A_left), "window": window, "n_fit": int(window.sum()),
           "speed": float("nan"), "speed_right": float("nan"), "speed_left": float("nan"),
           "unmeasured": fit_refusal(t[window], 0.5 * (X_right - X_left)[window], spacing(case))}
    if not out["unmeasured"]:
        tw = t[window]
        out["speed"] = float(np.polyfit(tw, 0.5 * (X_right - X_left)[window], 1)[0])
        out["speed_right"] = float(np.polyfit(tw, X_right[window], 1)[0])
        out["speed_left"] = float(-np.polyfit(tw, X_left[window], 1)[0])
    return out


MIN_FIT_FRAMES = 5        # a straight line through fewer frames says nothing about its own scatter
MAX_FIT_SCATTER = 1.0     # rms of the peak positions about the line, in particle spacings: beyond one
                          # spacing the vertex of the fitted parabola is not following a clean peak


def fit_refusal(t: np.ndarray, X: np.ndarray, dx: float) -> str:
    """Why the half-separation X(t) cannot give a speed, or '' when it can.

    Refused: fewer than MIN_FIT_FRAMES frames in the window; peaks that do
    not move monotonically outwards (no clean peak to follow, e.g. a pulse
    diffused into the background at K = 5000); peak positions scattering by
    more than MAX_FIT_SCATTER spacings about the fitted line.
    """
    if t.size < MIN_FIT_FRAMES:
        return f"only {t.size} frames with both half-pulses inside the fit window (at least {MIN_FIT_FRAMES} needed)"
    if np.any(np.diff(X) <= 0.0):
        return "the fitted peaks do not move monotonically outwards: no clean peak to follow"
    resid = X - np.polyval(np.polyfit(t, X, 1), t)
    scatter = float(np.sqrt(np.mean(resid**2))) / dx
    if scatter > MAX_FIT_SCATTER:
        return f"the peak positions scatter by {scatter:.2g} spacings about the fitted line (limit {MAX_FIT_SCATTER:g})"
    return ""


def linear_pulse(case, times, n_grid: int = 400):
    """Exact linear evolution of the case's initial pulse at its finite K: (x [n_grid], v_gas [nt, n_grid]).

    Each Fourier mode of the periodic box is advanced by expm(M t)
    (``theory.waves.linear_operator``); the initial densities are uniform and
    the velocities those of ``build``.  The mean (k = 0) velocities relax to
    the centre-of-mass velocity under drag alone.
    """
    L, xmin = box_length(case), case["domain.xmin"]
    x = xmin + np.arange(n_grid) * L / n_grid
    vg0 = pulse(case, x)
    vd0 = vg0 if case["scene.perturb"] == "both" else np.zeros_like(x)
    Vg, Vd = np.fft.rfft(vg0), np.fft.rfft(vd0)
    m = medium(case)
    k = 2.0 * np.pi * np.fft.rfftfreq(n_grid, d=L / n_grid)
    t = np.asarray(times, dtype=float)
    keep = np.flatnonzero((np.abs(Vg) + np.abs(Vd)) > 1e-14 * np.abs(Vg).max())
    keep = keep[keep > 0]
    y0 = np.zeros((keep.size, 4), dtype=complex)
    y0[:, 2], y0[:, 3] = Vg[keep], Vd[keep]
    out = np.zeros((t.size, k.size), dtype=complex)
    out[:, keep] = theory.propagate(theory.linear_operator(m, k[keep]), y0, t)[..., 2].T  # the gas velocity
    lam = float(m.relaxation_rate)
    vcm = (m.rhohat_g * Vg[0] + m.rhohat_d * Vd[0]) / (m.rhohat_g + m.rhohat_d)
    out[:, 0] = vcm + (Vg[0] - vcm) * np.exp(-lam * t)
    return x, np.fft.irfft(out, n=n_grid, axis=1)


def metrics(case, setup, frames) -> dict:
    m = medium(case)
    times = [f.t for f in frames]
    track = pulse_track(case, times, [f.state.gas.x[:, 0] for f in frames], [f.state.gas.v[:, 0] for f in frames])
    xg, vlin = linear_pulse(case, times)
    lin = pulse_track(case, times, [xg] * len(times), list(vlin))
    c_inf, c_f = float(m.c_infinite_drag), float(m.c_no_drag)
    nan = float("nan")
    s = track["speed"]  # NaN where the fit refuses (fit_refusal): the reason goes beside it
    out = {
        "pulse_speed": s,
        "pulse_speed_right": track["speed_right"],
        "pulse_speed_left": track["speed_left"],
        "pulse_speed_linear_theory": lin["speed"],
        "c_no_drag": c_f,
        "c_infinite_drag": c_inf,
        "rel_error_vs_infinite_drag": (s - c_inf) / c_inf,
        "rel_error_vs_linear_theory": (s - lin["speed"]) / lin["speed"],
        "n_frames_fitted": track["n_fit"],
        "fit_t_first": float(np.array(times)[track["window"]].min()) if track["n_fit"] else nan,
        "fit_t_last": float(np.array(times)[track["window"]].max()) if track["n_fit"] else nan,
        "h": setup.model.h,
        "dt": setup.dt,
        "stopping_time": float(m.stopping_time),
        "h_over_c_ts": float(setup.model.h / (c_f * m.stopping_time)),
        "t": list(times),
        "X_right": track["X_right"].tolist(),
        "X_left": track["X_left"].tolist(),
        "amp_right": track["amp_right"].tolist(),
        "amp_right_linear_theory": lin["amp_right"].tolist(),
        "X_right_linear_theory": lin["X_right"].tolist(),
    }
    for key in ("pulse_speed", "pulse_speed_right", "pulse_speed_left") if track["unmeasured"] else ():
        out[f"{key}__unmeasured"] = track["unmeasured"]
    if lin["unmeasured"]:
        out["pulse_speed_linear_theory__unmeasured"] = lin["unmeasured"]
    return out
