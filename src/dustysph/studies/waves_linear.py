"""The linear dispersion of the SPH equations themselves, on a periodic lattice.

The continuum theory (``theory.waves``) says what the two-fluid model should
do; this module says what its SPH discretisation (2.5), (2.6), (2.11), (2.17),
(2.18), (2.19) does for small perturbations of a uniform periodic lattice,
before any time stepping.  The semi-discrete system dy/dt = f(y), with
y = (x, v, rhohat, theta) of every gas particle and (x, v, rhohat) of every
dust particle and the drag written explicitly (2.17), is linearised about
the lattice at rest by central differences of the model's own rate
functions (the drag coefficients of the case's kernel and law, ``drag.coefficients``;
with ``drag.reconstruction`` the drag's midpoint reconstruction in its
unlimited, linear form).  The lattice is invariant under a shift by one spacing (one gas
and one dust particle per cell), so a Fourier mode e^{ik x_l} of the cell
index l obeys dy/dt = B(k) y with the 7 x 7 Bloch matrix

    B(k) = sum_l J[l, 0] exp(-i k l dp),

J[l, 0] the response of cell l to the variables of cell 0.  Its eigenvalues
are the SPH dispersion relation: the acoustic pair, the damped mode, and
static modes (lambda = 0) that continuity SPH adds (rhohat and theta are
variables beside the positions).  Comparing simulation with B(k) isolates
the time stepping; comparing B(k) with the continuum isolates the kernel.

``drag_smoothed_operator`` is the closed-form long-wave part of the kernel
error: at h = dp and 2 dp the lattice sums of the M4 kernel are exact
(B-spline partition of unity), and the SPH drag (2.17) then acts as
K (v_g - W^(k) v_d) with W^(k) = sinc^4(kh/2) the kernel's Fourier
transform; to O(k^2) that is the continuum drag plus a viscosity
K h^2 / 6 on each phase, the over-damping of strong drag.

``cell_response_nd`` and ``bloch_matrix_nd`` do the same in any dimension, with every
component of the positions and velocities as a variable (4 dim + 3 per cell): the
finite-difference oracle of ``theory.lattice``, which writes B(k) out from the equations.

    python -m dustysph.studies.waves_linear --case cases/dustywave.yaml [--set K=V ...]
"""

from __future__ import annotations

import argparse

import numpy as np

from .. import drag as drag_mod
from ..state import State
from ..theory import waves as theory

VARIABLES = ("x_gas", "v_gas", "rhohat_gas", "theta_gas", "x_dust", "v_dust", "rhohat_dust")


def _rates(model, state: State) -> np.ndarray:
    """f(y) of the semi-discrete system, [7, n]: dx/dt, dv/dt, d rhohat/dt, d theta/dt per variable."""
    r = model.explicit_rates(state)
    a_g, a_d = r.a_g[:, 0].copy(), r.a_d[:, 0].copy()
    if model.drag is not None and model.drag.active:
        pairs = model.gas_dust_pairs(state.gas.x, state.dust.x)
        s = drag_mod.coefficients(model.drag, pairs, state.gas, state.dust, model.h, model.dim)
        chi = None
        if model.drag.reconstruction != "none":  # unlimited: the MC limiter is not linear (reconstruction)
            chi = model.reconstruction_offsets(state.gas, state.dust, state.gas.v, state.dust.v, pairs, "mean")
        dg, dd = drag_mod.drag_acceleration(pairs, s, state.gas.m, state.dust.m, state.gas.v, state.dust.v, chi,
                                            model.drag.law)
        a_g += dg[:, 0]
        a_d += dd[:, 0]
    n = state.gas.n
    zero = np.zeros(n)
    return np.array([state.gas.v[:, 0], a_g, zero if r.R_g is None else r.R_g, zero if r.T_g is None else r.T_g,
                     state.dust.v[:, 0], a_d, zero if r.R_d is None else r.R_d])


def _perturbed(state: State, var: int, eps: float, rho_d: float) -> State:
    g, d = state.gas, state.dust
    if var == 0:
        g = g.with_(x=g.x + np.eye(g.n, 1, 0) * eps)
    elif var == 1:
        g = g.with_(v=g.v + np.eye(g.n, 1, 0) * eps)
    elif var == 2:
        g = g.with_(rhohat=g.rhohat + np.eye(1, g.n, 0)[0] * eps)
    elif var == 3:
        g = g.with_(theta=g.theta + np.eye(1, g.n, 0)[0] * eps)
    elif var == 4:
        d = d.with_(x=d.x + np.eye(d.n, 1, 0) * eps)
    elif var == 5:
        d = d.with_(v=d.v + np.eye(d.n, 1, 0) * eps)
    else:
        rh = d.rhohat + np.eye(1, d.n, 0)[0] * eps
        d = d.with_(rhohat=rh, theta=rh / rho_d)
    return State(g, d, state.t, state.step)


def _snapped(x: np.ndarray, dp: float) -> np.ndarray:
    """Particle l moved to x_ref + l dp, x_ref the mean of x_l - l dp (undoes a zero-mean displacement).

    Assumes particles indexed in lattice order (as the scenes build them),
    positions not yet wrapped past the box ends by more than the displacement.
    """
    l = np.arange(x.shape[0])
    off = x[:, 0] - l * dp
    ref = off[0] + np.mean((off - off[0] + 0.5 * dp) % dp - 0.5 * dp)
    return (ref + l * dp)[:, None]


def cell_response(setup, eps: float | None = None) -> np.ndarray:
    """J[l, i, j] = d f_i(cell l) / d y_j(cell 0), [n_cells, 7, 7], about the setup's lattice at rest.

    The state is taken from ``setup`` with its velocities set to zero and its
    densities and void fractions uniform (the base state of the linear theory).
    """
    s0 = setup.state
    if s0.gas.n != s0.dust.n:
        raise ValueError("waves_linear: one gas and one dust particle per cell are needed")
    g = s0.gas.with_(x=_snapped(s0.gas.x, setup.dp), v=np.zeros_like(s0.gas.v),
                     rhohat=np.full(s0.gas.n, np.median(s0.gas.rhohat)), theta=np.full(s0.gas.n, np.median(s0.gas.theta)))
    rh_d = np.full(s0.dust.n, np.median(s0.dust.rhohat))
    d = s0.dust.with_(x=_snapped(s0.dust.x, setup.dp), v=np.zeros_like(s0.dust.v), rhohat=rh_d,
                      theta=rh_d / setup.model.rho_d)
    box = setup.model.box
    if box is not None and box.periodic:  # the snapped lattice back inside [lo, hi)
        g = g.with_(x=box.lo + np.mod(g.x - box.lo, box.length))
        d = d.with_(x=box.lo + np.mod(d.x - box.lo, box.length))
    base = State(g, d)
    scale = {0: setup.dp, 1: setup.model.c, 2: g.rhohat[0], 3: 1.0, 4: setup.dp, 5: setup.model.c, 6: rh_d[0]}
    J = np.empty((g.n, 7, 7))
    for j in range(7):
        e = (eps or 1e-6) * scale[j]
        plus = _rates(setup.model, _perturbed(base, j, e, setup.model.rho_d))
        minus = _rates(setup.model, _perturbed(base, j, -e, setup.model.rho_d))
        J[:, :, j] = ((plus - minus) / (2.0 * e)).T
    return J


def bloch_matrix(J: np.ndarray, k: float, dp: float) -> np.ndarray:
    """B(k) = sum_l J[l] exp(-i k l dp), the 7 x 7 operator of a Fourier mode of the cell index."""
    phase = np.exp(-1j * k * dp * np.arange(J.shape[0]))
    return np.einsum("l,lij->ij", phase, J)


def continuum_fields(vec: np.ndarray, k: float = 0.0, offset: float = 0.0) -> np.ndarray:
    """[d rhohat_g, d rhohat_d, v_g, v_d] of a 7-vector of Bloch variables, as fields Re[y e^{ikx}].

    ``offset`` = x(dust of cell 0) - x(gas of cell 0): the dust of cell l sits
    at x_l + offset, so its field amplitude is its Bloch amplitude times e^{-ik offset}.
    """
    rot = np.exp(-1j * k * offset)
    return np.array([vec[2], vec[6] * rot, vec[1], vec[5] * rot])


def sph_right_mode(J, k: float, dp: float, medium: theory.WaveMedium, offset: float = 0.0):
    """(lambda, vector) of B(k) closest in shape to the continuum right-moving wave.

    The eigenvector whose fields [d rhohat_g, d rhohat_d, v_g, v_d] have the
    largest normalised overlap with the continuum eigenmode is taken, so that
    the branch is followed even where SPH over-damps it.
    """
    B = bloch_matrix(J, k, dp)
    w, V = np.linalg.eig(B)
    e = theory.travelling_mode_amplitudes(medium, k, 1.0)
    scale = np.array([medium.rhohat_g, medium.rhohat_d, medium.c0, medium.c0])
    e = e / scale
    e = e / np.linalg.norm(e)
    best, score = 0, -1.0
    for i in range(w.size):
        f = continuum_fields(V[:, i], k, offset) / scale
        nf = np.linalg.norm(f)
        if nf == 0.0:
            continue
        ov = abs(np.vdot(e, f)) / nf
        if ov > score:
            best, score = i, ov
    return w[best], V[:, best]


def dust_offset(setup) -> float:
    """x(dust 0) - x(gas 0) on the rest lattice, wrapped to [-dp/2, dp/2)."""
    o = float(_snapped(setup.state.dust.x, setup.dp)[0, 0] - _snapped(setup.state.gas.x, setup.dp)[0, 0])
    L = setup.dp * setup.state.gas.n
    return o - L * np.round(o / L)


def sph_wave(setup, medium: theory.WaveMedium, k: float, J=None) -> dict:
    """Phase speed and damping rate of the SPH acoustic branch at wavenumber k."""
    J = cell_response(setup) if J is None else J
    lam, _ = sph_right_mode(J, k, setup.dp, medium, dust_offset(setup))
    return {"phase_speed": float(-lam.imag / k), "damping_rate": float(-lam.real), "lambda": complex(lam)}


# ------------------------------------------------------------------ any dimension: the oracle of theory.lattice

def _rates_nd(model, state: State) -> np.ndarray:
    """f(y) per particle, [n, 4 dim + 3]: the variables of ``theory.lattice.variables`` (drag explicit)."""
    r = model.explicit_rates(state)
    a_g, a_d = r.a_g.copy(), r.a_d.copy()
    if model.drag is not None and model.drag.active:
        pairs = model.gas_dust_pairs(state.gas.x, state.dust.x)
        s = drag_mod.coefficients(model.drag, pairs, state.gas, state.dust, model.h, model.dim)
        dg, dd = drag_mod.drag_acceleration(pairs, s, state.gas.m, state.dust.m, state.gas.v, state.dust.v,
                                            law=model.drag.law)
        a_g += dg
        a_d += dd
    n = state.gas.n
    zero = np.zeros((n, 1))

    def col(a):
        return zero if a is None else a[:, None]

    return np.hstack([state.gas.v, a_g, col(r.R_g), col(r.T_g), state.dust.v, a_d, col(r.R_d)])


def rest_lattice(case, setup) -> State:
    """The setup's particles back on their lattice sites, at rest, with the uniform fields of the medium."""
    from .. import lattice

    dom = lattice.domain(case.doc)
    dp, counts = lattice.spacing(dom, case["gas.n"], "gas.n")
    q_g = lattice.sites(dom, dp, counts, case["layout.gas_placement"])
    q_d = lattice.sites(dom, dp, counts, case["layout.gas_placement"], lattice.dust_offset(case.doc))
    m = case.scene.medium(case)
    s0 = setup.state
    g = s0.gas.with_(x=q_g, v=np.zeros_like(s0.gas.v), rhohat=np.full(s0.gas.n, m.rhohat_g),
                     theta=np.full(s0.gas.n, m.theta_g))
    d = s0.dust.with_(x=q_d, v=np.zeros_like(s0.dust.v), rhohat=np.full(s0.dust.n, m.rhohat_d),
                      theta=np.full(s0.dust.n, m.theta_d))
    return State(g, d)


def cell_response_nd(case, setup, eps: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
    """(J, R): J[l, i, j] = d f_i(cell l) / d y_j(cell 0), [n_cells, 4D+3, 4D+3], and R[l] = the
    cell's lattice vector from cell 0 [n_cells, D] (minimum image), by central differences of
    the model's own rates about :func:`rest_lattice` (drag explicit, (2.17)).

    The brute-force oracle of ``theory.lattice.bloch_matrix``: every variable of cell 0 (gas
    particle 0 and dust particle 0, which share the cell) is moved by +-eps in its scale.
    """
    from ..theory.lattice import slices

    model = setup.model
    base_state = rest_lattice(case, setup)
    g0, d0 = base_state.gas, base_state.dust
    D = g0.x.shape[1]
    sl = slices(D)
    nv = 4 * D + 3
    c = model.c
    scale = np.empty(nv)
    scale[sl["xi_g"]] = scale[sl["xi_d"]] = setup.dp
    scale[sl["v_g"]] = scale[sl["v_d"]] = c
    scale[sl["rh_g"]], scale[sl["th_g"]], scale[sl["rh_d"]] = g0.rhohat[0], 1.0, d0.rhohat[0]

    def moved(j, e):
        """The rest state with variable j of cell 0 moved by e."""
        g, d = g0, d0
        if j < 2 * D + 2:
            if j < 2 * D:
                field = "x" if j < D else "v"
                arr = getattr(g, field).copy()
                arr[0, j % D] += e
                g = g.with_(**{field: arr})
            else:
                field = "rhohat" if j == sl["rh_g"] else "theta"
                arr = getattr(g, field).copy()
                arr[0] += e
                g = g.with_(**{field: arr})
        else:
            jj = j - (2 * D + 2)
            if jj < 2 * D:
                field = "x" if jj < D else "v"
                arr = getattr(d, field).copy()
                arr[0, jj % D] += e
                d = d.with_(**{field: arr})
            else:
                rh = d.rhohat.copy()
                rh[0] += e
                d = d.with_(rhohat=rh, theta=rh / model.rho_d)
        return State(g, d)

    J = np.empty((g0.n, nv, nv))
    for j in range(nv):
        e = eps * scale[j]
        J[:, :, j] = (_rates_nd(model, moved(j, e)) - _rates_nd(model, moved(j, -e))) / (2.0 * e)
    R = g0.x - g0.x[0]
    box = model.box
    if box is not None and box.periodic:
        R = R - box.length * np.round(R / box.length)
    return J, R


def bloch_matrix_nd(J: np.ndarray, R: np.ndarray, kvec) -> np.ndarray:
    """B(k) = sum_l J[l] exp(-i k.R_l) (the convention of :func:`bloch_matrix`, in any dimension)."""
    k = np.atleast_1d(np.asarray(kvec, dtype=float))
    return np.einsum("l,lij->ij", np.exp(-1j * (R @ k)), J)


# ------------------------------------------------------------------ closed-form kernel correction

def kernel_transform(k, h):
    """Fourier transform of the 1D M4 kernel, sinc^4(kh/2) (a cubic B-spline of knot spacing h)."""
    u = 0.5 * np.asarray(k, dtype=float) * h
    return np.sinc(u / np.pi) ** 4


def drag_smoothed_operator(medium: theory.WaveMedium, k: float, h: float) -> np.ndarray:
    """The continuum operator with the SPH drag's kernel smoothing: K v_d -> K W^(k) v_d (and g <-> d)."""
    M = theory.linear_operator(medium, k).copy()
    Wk = kernel_transform(k, h)
    M[..., 2, 3] *= Wk
    M[..., 3, 2] *= Wk
    return M


def drag_smoothed_wave(medium: theory.WaveMedium, k: float, h: float) -> dict:
    """Phase speed and damping of the right-moving root of ``drag_smoothed_operator``."""
    M = drag_smoothed_operator(medium, k, h)
    w, V = np.linalg.eig(M)
    e = theory.travelling_mode_amplitudes(medium, k, 1.0)
    scale = np.array([medium.rhohat_g, medium.rhohat_d, medium.c0, medium.c0])
    ov = [abs(np.vdot(e / scale, V[:, i] / scale)) / np.linalg.norm(V[:, i] / scale) for i in range(4)]
    lam = w[int(np.argmax(ov))]
    return {"phase_speed": float(-lam.imag / k), "damping_rate": float(-lam.real)}


def drag_viscosity_damping(medium: theory.WaveMedium, k: float, h: float) -> float:
    """Long-wave estimate of the extra damping: nu k^2 / 2 with nu = K h^2 / (3 (rhohat_g + rhohat_d)).

    Both phases moving together (v_g = v_d = v), the O(k^2) term of the
    smoothed drag is (K sigma^2 / 2) v'' on each phase, sigma^2 = h^2 / 3 the
    kernel's variance; the total momentum then diffuses with nu, and a sound
    wave damps at nu k^2 / 2.
    """
    nu = float(medium.K) * h * h / (3.0 * (medium.rhohat_g + medium.rhohat_d))
    return 0.5 * nu * k * k


def lattice_sound_speed_ratio(h_over_dp: float, n_terms: int = 8) -> float:
    """Long-wave sound speed of 1D continuity-SPH gas on a lattice over c, from the M4 lattice sums.

    With (2.18) for one phase, P = c^2 rho, the discrete relation at small k
    is omega^2 = c^2 k^2 [2 (1 + alpha) - (1 + beta)^2] with
    1 + alpha = sum_b dp W''(x_b) x_b^2 / 2 and 1 + beta = -sum_b dp W'(x_b) x_b
    (the continuum values are 1).  Exact at h/dp = 1 and 2.
    """
    from .. import kernel

    h = float(h_over_dp)
    b = np.arange(-n_terms, n_terms + 1, dtype=float)
    b = b[b != 0]
    r = np.abs(b)
    q = r / h
    f2 = np.where(q < 1.0, -3.0 + 4.5 * q, np.where(q < 2.0, 1.5 * (2.0 - q), 0.0))
    W2 = kernel.SIGMA[1] * f2 / h**3
    W1 = np.sign(b) * kernel.dWdr(r, h, 1)
    one_alpha = 0.5 * np.sum(W2 * b * b)
    one_beta = -np.sum(W1 * b)
    return float(np.sqrt(2.0 * one_alpha - one_beta**2))


def lattice_ripple(h_over_dp: float, n_offsets: int = 64, n_terms: int = 8) -> float:
    """Peak-to-peak variation of sum_j dp W(x - j dp) over the offset x, relative to 1.

    The dust volume fraction a gas particle sees through the second sum of
    (2.18) depends on its offset from the dust lattice by this much; its
    gradient couples the two lattices.  Zero at h/dp = 1 and 2 (B-spline
    partition of unity).
    """
    from .. import kernel

    off = np.arange(n_offsets) / n_offsets
    j = np.arange(-n_terms, n_terms + 1)
    s = np.array([kernel.W(np.abs(o - j), h_over_dp, 1).sum() for o in off])
    return float(s.max() - s.min())


# ------------------------------------------------------------------ a pulse through the SPH operator

def sph_linear_evolution(setup, v_gas0: np.ndarray, v_dust0: np.ndarray, times, J=None) -> np.ndarray:
    """Gas velocities [nt, n] of the linearised SPH system from initial velocities (densities uniform).

    Every Fourier mode of the cell index is advanced by expm(B(k) t) (by its
    eigen-expansion, or ``scipy.linalg.expm`` where B is defective).
    """
    J = cell_response(setup) if J is None else J
    n, dp = J.shape[0], setup.dp
    k = 2.0 * np.pi * np.fft.fftfreq(n, d=dp)
    Vg, Vd = np.fft.fft(v_gas0) / n, np.fft.fft(v_dust0) / n
    B = np.array([bloch_matrix(J, kk, dp) for kk in k])
    y0 = np.zeros((n, 7), dtype=complex)
    y0[:, 1], y0[:, 5] = Vg, Vd
    t = np.asarray(times, dtype=float)
    y = theory.propagate(B, y0, t)                         # [nk, nt, 7]
    return np.fft.ifft(y[:, :, 1].T * n, axis=1).real


def main(argv=None) -> int:
    from . import base

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--case", default="cases/dustywave.yaml")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    a = p.parse_args(argv)
    case = base.load(a.case, dict(s.split("=", 1) for s in a.set))
    setup = case.scene.build(case)
    m = case.scene.medium(case)
    k = case.scene.wavenumber(case)
    sph = sph_wave(setup, m, k)
    mode = theory.wave_mode(m, k)
    print(f"continuum: c = {float(mode.phase_speed):.6f}, gamma = {float(mode.damping_rate):.6e}")
    print(f"SPH      : c = {sph['phase_speed']:.6f}, gamma = {sph['damping_rate']:.6e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
