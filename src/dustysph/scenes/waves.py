"""A Gaussian velocity pulse in a uniform dusty gas: Monaghan (1997), section 7, Fig. 3.

Initial conditions.  Gas and dust on periodic lattices of one spacing dp in
[xmin, xmax) (the paper: "100 particles", "Delta x the spacing between
particles of the same type"; the domain, its boundaries and the interleave
are not stated and are chosen in the case file), masses m = rhohat dp,
uniform density and void fraction, and the velocity perturbation (7.3)

    v = A c0 exp(-(x - x0)^2 / d^2),   d = ``scene.width`` dp,

given to the phases named by ``scene.perturb``.

Measurement of the pulse speed (``pulse_track``).  At every output time the
gas velocity of the particles is fitted, by nonlinear least squares, with
two Gaussians (each with its own amplitude, centre and width, and their
periodic images), one per half-pulse.  The speed is the slope of a
straight-line fit of the half-separation of the two centres against time,
over the frames in which both fitted centres lie between ``scene.fit_from``
widths from the start and ``scene.fit_from`` widths from the antipode of
the box (so that the two halves have separated and have not yet met
across the periodic boundary).

Theory.  (7.1), (7.2), and the exact linear solution of the same initial
condition at the case's finite K (``linear_pulse``): every Fourier mode of
the periodic box evolved by expm(M t) of ``theory.waves``, then measured by
the same fit, so that the theory speed carries the same method bias.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import least_squares

from ..config import CaseError
from ..schema import choice, num
from ..state import State
from ..theory import waves as theory
from .common import lattice, make_setup, phase

NAME = "waves"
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

def _two_gaussians(p, x, L):
    out = np.zeros_like(x)
    for amp, centre, width in (p[0:3], p[3:6]):
        for image in (-L, 0.0, L):
            out += amp * np.exp(-((x - centre - image) / width) ** 2)
    return out


def fit_half_pulses(x, v, L, guess) -> np.ndarray:
    """[A1, X1, w1, A2, X2, w2]: two periodic Gaussians fitted to v(x) by least squares."""
    res = least_squares(lambda p: _two_gaussians(p, x, L) - v, guess, method="lm", xtol=1e-12, ftol=1e-12)
    return res.x


def pulse_track(case, times, positions, velocities) -> dict:
    """Fitted half-pulse centres at each time and the speed of their linear fit (module docstring).

    positions, velocities: sequences of [n] arrays (gas particles) at ``times``.
    """
    L, x0 = box_length(case), case["scene.x0"]
    d = case["scene.width"] * spacing(case)
    A = case["scene.amplitude"] * case["gas.c"]
    c_guess = float(medium(case).c_infinite_drag)
    rows = []
    prev = None
    for t, x, v in zip(times, positions, velocities):
        s = x - x0
        s = s - L * np.round(s / L)  # coordinates centred on the pulse origin, in [-L/2, L/2)
        if prev is None or t == 0.0:
            X = max(c_guess * t, 0.5 * d)
            guess = np.array([0.5 * A, X, d, 0.5 * A, -X, d])
        else:
            guess = prev
        p = fit_half_pulses(s, v, L, guess)
        if p[1] < p[4]:  # keep the right-moving half first
            p = np.concatenate([p[3:6], p[0:3]])
        prev = p
        rows.append((t, *p))
    rows = np.array(rows)
    t, X_right, X_left = rows[:, 0], rows[:, 2], rows[:, 5]
    half_sep = 0.5 * (X_right - X_left)
    margin = case["scene.fit_from"] * d
    window = (np.minimum(X_right, -X_left) >= margin) & (np.maximum(X_right, -X_left) <= 0.5 * L - margin)
    out = {"t": t, "X_right": X_right, "X_left": X_left, "amp_right": rows[:, 1], "amp_left": rows[:, 4],
           "width_right": rows[:, 3], "width_left": rows[:, 6], "window": window,
           "speed": float("nan"), "speed_right": float("nan"), "speed_left": float("nan"), "n_fit": int(window.sum())}
    if window.sum() >= 3:
        tw = t[window]
        out["speed"] = float(np.polyfit(tw, half_sep[window], 1)[0])
        out["speed_right"] = float(np.polyfit(tw, X_right[window], 1)[0])
        out["speed_left"] = float(-np.polyfit(tw, X_left[window], 1)[0])
    return out


def linear_pulse(case, times, n_grid: int = 512):
    """Exact linear evolution of the case's initial pulse at its finite K: (x, v_gas [nt, n_grid]).

    Each Fourier mode of the periodic box is advanced by expm(M t) (``theory.waves``);
    the initial densities are uniform and the velocities those of ``build``.
    """
    L, xmin = box_length(case), case["domain.xmin"]
    x = xmin + np.arange(n_grid) * L / n_grid
    vg0 = pulse(case, x)
    vd0 = vg0 if case["scene.perturb"] == "both" else np.zeros_like(x)
    Vg, Vd = np.fft.rfft(vg0), np.fft.rfft(vd0)
    m = medium(case)
    k = 2.0 * np.pi * np.fft.rfftfreq(n_grid, d=L / n_grid)
    times = np.asarray(times, dtype=float)
    out = np.zeros((times.size, k.size), dtype=complex)
    out[:, 0] = Vg[0]  # k = 0: drag alone would mix the means; both means are zero-mean-free here
    for i in range(1, k.size):
        if abs(Vg[i]) < 1e-16 * abs(Vg).max() and abs(Vd[i]) < 1e-16 * abs(Vd).max():
            continue
        y = theory.exact_linear_solution(m, k[i], np.array([0.0, 0.0, Vg[i], Vd[i]]), times)
        out[:, i] = y[:, 2]
    if case["scene.perturb"] == "gas" and m.K > 0:  # the k = 0 means relax to the centre of mass
        lam = float(m.relaxation_rate)
        vcm = (m.rhohat_g * Vg[0] + m.rhohat_d * Vd[0]) / (m.rhohat_g + m.rhohat_d)
        out[:, 0] = vcm + (Vg[0] - vcm) * np.exp(-lam * times)
    return x, np.fft.irfft(out, n=n_grid, axis=1)


def metrics(case, setup, frames) -> dict:
    m = medium(case)
    times = [f[1] for f in frames]
    track = pulse_track(case, times, [f[2].gas.x[:, 0] for f in frames], [f[2].gas.v[:, 0] for f in frames])
    xg, vlin = linear_pulse(case, times)
    lin = pulse_track(case, times, [xg] * len(times), list(vlin))
    c_inf, c_f = float(m.c_infinite_drag), float(m.c_no_drag)
    s = track["speed"]
    return {
        "pulse_speed": s,
        "pulse_speed_right": track["speed_right"],
        "pulse_speed_left": track["speed_left"],
        "pulse_speed_linear_theory": lin["speed"],
        "c_no_drag": c_f,
        "c_infinite_drag": c_inf,
        "rel_error_vs_infinite_drag": (s - c_inf) / c_inf,
        "rel_error_vs_linear_theory": (s - lin["speed"]) / lin["speed"],
        "n_frames_fitted": track["n_fit"],
        "fit_t_first": float(np.array(times)[track["window"]].min()) if track["n_fit"] else float("nan"),
        "fit_t_last": float(np.array(times)[track["window"]].max()) if track["n_fit"] else float("nan"),
        "h": setup.model.h,
        "dt": setup.dt,
        "stopping_time": float(m.stopping_time),
        "h_over_c_ts": float(setup.model.h / (c_f * m.stopping_time)),
        "t": list(times),
        "X_right": track["X_right"].tolist(),
        "X_left": track["X_left"].tolist(),
        "amp_right": track["amp_right"].tolist(),
        "amp_right_linear_theory": lin["amp_right"].tolist(),
    }
