"""The two-fluid SPH equations linearised on a periodic lattice, in 1, 2 and 3 dimensions.

What the SPH discretisation (2.5), (2.6), (2.11), (2.17), (2.18), (2.19) of
Monaghan (1997) does to a small perturbation of a uniform dusty medium at rest
on a lattice, before any time stepping: the semi-discrete system, written out
by hand from the equations (no finite differences, no particles), as a Bloch
matrix of lattice sums of the M4 kernel.  ``studies.waves_linear`` obtains the
same matrix by central differences of the solver's own rate functions: the
oracle of this module (tests/test_theory_lattice.py).

Set-up (the dusty wave, ``scenes.dustywave``).  A square (cubic) lattice of
spacing dx, each cell l at R_l holding one gas particle at R_l and one dust
particle at R_l + o (``offset`` o in spacings: 1/2 on every axis is the
staggered layout), masses m_g = rhohat_g dx^D, m_d = rhohat_d dx^D, one
smoothing length h.  Each cell carries y = (xi_g [D], v_g [D], rhohat_g,
theta_g, xi_d [D], v_d [D], rhohat_d) (xi the displacement; theta_d =
rhohat_d / rho_d).  A Bloch mode y_l = Y e^{ik.R_l} obeys dY/dt = B(k) Y.
With P theta / rhohat^2 = c^2 / rhohat (P = c^2 rhohat/theta) and
theta_j / rhohat_j = 1 / rho_d, the linearised equations are

    d xi_g/dt     = v_g
    d rhohat_g/dt = m_g S1(k) . v_g                                       (2.5)
    d theta_g/dt  = (m_d / rho_d) [T(0) . v_g - T(k) . v_d]               (2.11)
    d v_g/dt      = -(2 m_g c^2 / R_g) S2(k) xi_g - (m_g c^2 / R_g^2) S1(k) d rhohat_g
                    - (m_d c^2 / (Theta_g rho_d)) [U(0) xi_g - U(k) xi_d]  (2.18)
                    - (s K m_d / (R_g R_d)) [Q(0) v_g - Q(k) v_d]          (2.17)
    d xi_d/dt     = v_d
    d rhohat_d/dt = m_d S1(k) . v_d                                       (2.6)
    d v_d/dt      = -(m_g c^2 / (Theta_g rho_d)) [Z(0) xi_d - Z(k) xi_g]
                    - (m_g c^2 / (Theta_g^2 rho_d)) Y(k) d theta_g        (2.19)
                    + (s K m_g / (R_g R_d)) [P(k) v_g - P(0) v_d]          (2.17)

(R = rhohat, Theta_g = theta_g of the base state), with the lattice sums over
the gas-gas separations R_l (l != 0), the gas-to-dust vectors s_l = R_l + o and
the dust-to-gas vectors u_l = R_l - o:

    S1(k) = sum_l e^{ik.R_l} grad W(R_l),    S2(k) = sum_l (1 - e^{ik.R_l}) H(R_l),
    T(k)  = sum_l e^{ik.R_l} grad W(s_l),    U(k)  = sum_l e^{ik.R_l} H(s_l),
    Y(k)  = sum_l e^{ik.R_l} grad W(u_l),    Z(k)  = sum_l e^{ik.R_l} H(u_l),
    Q(k)  = sum_l e^{ik.R_l} W(s_l) s_l s_l^T / (s_l^2 + eta^2),  P(k) the same over u_l,

grad W(r) = r F(r) (2.8) and H = grad grad W = F I + (F'/r) r r^T.  The
base state is an equilibrium when T(0) = 0 (every offset component 0 or 1/2),
which :func:`lattice_operator` checks.  The static modes of continuity SPH
(lambda = 0) sit beside the two acoustic roots and the damped relative
mode, as in the continuum (``theory.waves``), which B(k) becomes as dx -> 0 at
fixed h only where the lattice sums take their continuum values.

Lattice coupling (the kernel-sum aliasing view).  By Poisson summation every
lattice sum is its continuum integral plus aliases at the reciprocal-lattice
vectors G = 2 pi m / dx: e.g. dx^D U(0) = -sum_{G != 0} G G^T W^(G) e^{-iG.o}.
In the continuum U(0) = 0; on the lattice the relative displacement of the
gas and dust sublattices feels the restoring force U(0), an optical mode of
frequency (:func:`optical_frequency`)

    omega_opt^2 = c^2 (R_g + R_d) dx^D U(0)_xx / (Theta_g rho_d),

which grows as 1/dx at fixed h/dx.  In 1D the M4 transform is
W^(q) = sinc^4(qh/2) (:func:`kernel_transform`), which vanishes with its first
three derivatives at every G exactly when h/dx is a whole number; then every
alias of every sum vanishes at k -> 0 and B(k) converges to the continuum.
Elsewhere two errors stay as dx -> 0: the long-wave sums (S2, S1, Z, U at
small k) keep alias terms of O(W^(G)), a resolution-independent error of the
sound speed; and the optical frequency, rising through the acoustic one
c k as N grows, hybridises with the wave.  The radial M4 of 2D and 3D is no
tensor product of B-splines: its transform (a Hankel transform) has no zeros
on the reciprocal lattice, so no h/dx makes the aliases vanish; they are small
where W^(2 pi / dx) is (h = 2 dx).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.special

from .. import kernel
from . import waves as theory

# |offset component - 0 or 1/2| below which the lattice counts as symmetric (base state in equilibrium)
SYMMETRIC = 1e-12


def variables(dim: int) -> tuple[str, ...]:
    """Names of the Bloch variables, in the order of :func:`bloch_matrix`: 4 dim + 3 of them."""
    ax = "xyz"[:dim]
    return (tuple(f"xi_gas_{a}" for a in ax) + tuple(f"v_gas_{a}" for a in ax) + ("rhohat_gas", "theta_gas")
            + tuple(f"xi_dust_{a}" for a in ax) + tuple(f"v_dust_{a}" for a in ax) + ("rhohat_dust",))


def slices(dim: int) -> dict:
    """Where each block of Bloch variables sits: {'xi_g': slice, 'v_g': ..., 'rh_g': int, ...}."""
    D = dim
    return {"xi_g": slice(0, D), "v_g": slice(D, 2 * D), "rh_g": 2 * D, "th_g": 2 * D + 1,
            "xi_d": slice(2 * D + 2, 3 * D + 2), "v_d": slice(3 * D + 2, 4 * D + 2), "rh_d": 4 * D + 2}


def _hessian_parts(r: np.ndarray, h: float, dim: int) -> tuple[np.ndarray, np.ndarray]:
    """(F, G) with H = grad grad W = F I + G r r^T, G = F'(r)/r = (W'' - F) / r^2 (0 at r = 0)."""
    q = r / h
    f2 = np.where(q < 1.0, -3.0 + 4.5 * q, np.where(q < 2.0, 1.5 * (2.0 - q), 0.0))
    W2 = kernel.SIGMA[dim] * f2 / h ** (dim + 2)
    F = kernel.F(r, h, dim)
    with np.errstate(divide="ignore", invalid="ignore"):
        G = np.where(r > 0.0, (W2 - F) / np.where(r > 0.0, r * r, 1.0), 0.0)
    return F, G


@dataclass(frozen=True)
class _Neighbours:
    """One family of lattice vectors (R_l for gas-gas, s_l, u_l): cell vectors R [n, D] and pair vectors r [n, D]."""

    R: np.ndarray
    r: np.ndarray
    W: np.ndarray
    grad: np.ndarray    # [n, D]
    H: np.ndarray       # [n, D, D]
    drag: np.ndarray    # [n, D, D]: W r r^T / (r^2 + eta^2)


def _neighbours(cells: np.ndarray, dx: float, shift: np.ndarray, h: float, dim: int, eta2: float,
                skip_zero: bool) -> _Neighbours:
    R = cells * dx
    r = R + shift
    dist = np.sqrt(np.sum(r * r, axis=1))
    keep = dist < kernel.SUPPORT * h
    if skip_zero:
        keep &= np.any(cells != 0, axis=1)
    R, r, dist = R[keep], r[keep], dist[keep]
    W = kernel.W(dist, h, dim)
    F, G = _hessian_parts(dist, h, dim)
    eye = np.eye(dim)
    rr = r[:, :, None] * r[:, None, :]
    H = F[:, None, None] * eye + G[:, None, None] * rr
    with np.errstate(divide="ignore", invalid="ignore"):
        dr = np.where((dist * dist + eta2 * h * h)[:, None, None] > 0.0,
                      W[:, None, None] * rr / (dist * dist + eta2 * h * h)[:, None, None], 0.0)
    return _Neighbours(R, r, W, r * F[:, None], H, dr)


@dataclass(frozen=True)
class LatticeOperator:
    """The linearised SPH dusty medium on a lattice: medium, geometry and the precomputed neighbour sums.

    medium    : the uniform medium (``theory.waves.WaveMedium``; its K is the drag coefficient)
    dim       : number of dimensions D
    dx        : lattice spacing
    h         : smoothing length
    offset    : [D] dust offset from the gas, in spacings
    eta2      : eta^2 / h^2 of the drag (2.16)
    gg, gd, dg: the neighbour families R_l (gas-gas), s_l (gas to dust), u_l (dust to gas)
    """

    medium: theory.WaveMedium
    dim: int
    dx: float
    h: float
    offset: np.ndarray
    eta2: float
    gg: _Neighbours
    gd: _Neighbours
    dg: _Neighbours

    @property
    def h_over_dx(self) -> float:
        return self.h / self.dx


def lattice_operator(medium: theory.WaveMedium, dim: int, h_over_dx: float, dx: float = 1.0,
                     offset=0.5, eta2: float = 0.001) -> LatticeOperator:
    """The :class:`LatticeOperator` of a medium on a D-dimensional square lattice of spacing dx, h = h_over_dx dx.

    ``offset``: the dust lattice's offset from the gas lattice in spacings, one number for every
    axis or one per axis (1/2: staggered, 0: coincident).  Raises ValueError unless every
    component is 0 or 1/2 (mod 1): elsewhere the uniform lattice is not an equilibrium of (2.18).
    """
    if dim not in (1, 2, 3):
        raise ValueError(f"lattice_operator: dim must be 1, 2 or 3, got {dim}")
    off = np.broadcast_to(np.asarray(offset, dtype=float), (dim,)).copy()
    frac = np.mod(off, 1.0)
    if not np.all((np.abs(frac) < SYMMETRIC) | (np.abs(frac - 0.5) < SYMMETRIC) | (np.abs(frac - 1.0) < SYMMETRIC)):
        raise ValueError(f"lattice_operator: offset {off.tolist()} is not 0 or 1/2 on every axis: the uniform "
                         "lattice is then not in equilibrium (the dust lattice pushes the gas)")
    h = float(h_over_dx) * dx
    M = int(np.ceil(kernel.SUPPORT * h / dx)) + 1
    axes = [np.arange(-M, M + 1)] * dim
    cells = np.stack([g.ravel() for g in np.meshgrid(*axes, indexing="ij")], axis=1).astype(float)
    o = off * dx
    gg = _neighbours(cells, dx, np.zeros(dim), h, dim, eta2, skip_zero=True)
    gd = _neighbours(cells, dx, o, h, dim, eta2, skip_zero=False)
    dg = _neighbours(cells, dx, -o, h, dim, eta2, skip_zero=False)
    return LatticeOperator(medium, dim, float(dx), h, off, float(eta2), gg, gd, dg)


def _sum(nb: _Neighbours, field: np.ndarray, kvec: np.ndarray) -> np.ndarray:
    """sum_l e^{ik.R_l} field_l over a neighbour family."""
    phase = np.exp(1j * (nb.R @ kvec))
    # np.tensordot(phase, field, axes=(0, 0)) without its Python-level bookkeeping (147,316 calls in the
    # lattice study): the same reshapes and the same np.dot, so the same bits
    rest = field.shape[1:]
    return np.dot(phase.reshape(1, -1), field.reshape(field.shape[0], math.prod(rest))).reshape(rest)


def bloch_matrix(op: LatticeOperator, kvec) -> np.ndarray:
    """B(k) [4D+3, 4D+3] of the linearised SPH equations (the module docstring), dY/dt = B(k) Y.

    Monaghan (1997), eqs. (2.5), (2.6), (2.11), (2.17) with the explicit drag rate,
    (2.18), (2.19) without viscosity; ``kvec`` a wave vector [D] (or a number in 1D).
    """
    D = op.dim
    k = np.atleast_1d(np.asarray(kvec, dtype=float)).reshape(D)
    m = op.medium
    c2 = float(m.c0) ** 2
    Rg, Rd, Th = float(m.rhohat_g), float(m.rhohat_d), float(m.theta_g)
    rho_d = float(m.rho_d)
    V = op.dx ** D
    mg, md = Rg * V, Rd * V
    K = float(m.K)
    S1 = _sum(op.gg, op.gg.grad, k)
    S2 = _sum(op.gg, op.gg.H, np.zeros(D)) - _sum(op.gg, op.gg.H, k)
    T, T0 = _sum(op.gd, op.gd.grad, k), _sum(op.gd, op.gd.grad, np.zeros(D))
    U, U0 = _sum(op.gd, op.gd.H, k), _sum(op.gd, op.gd.H, np.zeros(D))
    Y = _sum(op.dg, op.dg.grad, k)
    Z, Z0 = _sum(op.dg, op.dg.H, k), _sum(op.dg, op.dg.H, np.zeros(D))
    Q, Q0 = _sum(op.gd, op.gd.drag, k), _sum(op.gd, op.gd.drag, np.zeros(D))
    P, P0 = _sum(op.dg, op.dg.drag, k), _sum(op.dg, op.dg.drag, np.zeros(D))
    s = slices(D)
    B = np.zeros((4 * D + 3, 4 * D + 3), dtype=complex)
    eye = np.eye(D)
    B[s["xi_g"], s["v_g"]] = eye
    B[s["xi_d"], s["v_d"]] = eye
    B[s["rh_g"], s["v_g"]] = mg * S1
    B[s["rh_d"], s["v_d"]] = md * S1
    B[s["th_g"], s["v_g"]] = (md / rho_d) * T0
    B[s["th_g"], s["v_d"]] = -(md / rho_d) * T
    B[s["v_g"], s["xi_g"]] = -(2.0 * mg * c2 / Rg) * S2 - (md * c2 / (Th * rho_d)) * U0
    B[s["v_g"], s["xi_d"]] = (md * c2 / (Th * rho_d)) * U
    B[s["v_g"], s["rh_g"]] = -(mg * c2 / Rg**2) * S1
    B[s["v_g"], s["th_g"]] = -(md * c2 / (Th**2 * rho_d)) * T0  # zero in equilibrium
    B[s["v_d"], s["xi_d"]] = -(mg * c2 / (Th * rho_d)) * Z0
    B[s["v_d"], s["xi_g"]] = (mg * c2 / (Th * rho_d)) * Z
    B[s["v_d"], s["th_g"]] = -(mg * c2 / (Th**2 * rho_d)) * Y
    if K > 0.0:
        drag = D * K / (Rg * Rd)
        B[s["v_g"], s["v_g"]] = -drag * md * Q0
        B[s["v_g"], s["v_d"]] = drag * md * Q
        B[s["v_d"], s["v_g"]] = drag * mg * P
        B[s["v_d"], s["v_d"]] = -drag * mg * P0
    return B


# ------------------------------------------------------------------ the wave on the lattice

def measured_fields(op: LatticeOperator, vec: np.ndarray, kvec) -> np.ndarray:
    """[d rhohat_g, d rhohat_d, v_g . khat, v_d . khat] of Bloch amplitudes, as the fields Re[y e^{ik.x}].

    The gas of cell l sits at R_l, the dust at R_l + o: the dust field amplitude is its Bloch
    amplitude times e^{-ik.o} (what ``scenes.dustywave.fourier_amplitudes`` measures).
    ``vec`` [..., 4D+3].
    """
    D = op.dim
    k = np.atleast_1d(np.asarray(kvec, dtype=float)).reshape(D)
    khat = k / np.linalg.norm(k)
    rot = np.exp(-1j * (op.offset * op.dx) @ k)
    s = slices(D)
    vec = np.asarray(vec)
    return np.stack([vec[..., s["rh_g"]], vec[..., s["rh_d"]] * rot, vec[..., s["v_g"]] @ khat,
                     (vec[..., s["v_d"]] @ khat) * rot], axis=-1)


def initial_vector(op: LatticeOperator, kvec, y0, density_init: str = "summation") -> np.ndarray:
    """The Bloch amplitudes Y0 of the dusty wave's initial state (``scenes.dustywave.build``), linearised.

    y0 = [d rhohat_g, d rhohat_d, v_g, v_d] are the field amplitudes of Re[y0 e^{ik.q}] at the
    lattice sites q.  Each particle is displaced along k by xi = i d rhohat / (|k| rhohat) (the
    Lagrangian displacement of continuity); with ``summation`` rhohat and theta_g are the scene's
    summation values over the displaced particles scaled by their lattice values, i.e. to first
    order the continuity rates (2.5), (2.6), (2.11) applied to the displacements, divided by the
    lattice sums sum_l dx^D W (gas-gas with l = 0, gas-dust); with ``analytic`` the exact fields
    at the sites (d theta_g = -d rhohat_d / rho_d at the gas).
    """
    D = op.dim
    k = np.atleast_1d(np.asarray(kvec, dtype=float)).reshape(D)
    kk = float(np.linalg.norm(k))
    khat = k / kk
    m = op.medium
    Rg, Rd = float(m.rhohat_g), float(m.rhohat_d)
    y0 = np.asarray(y0, dtype=complex)
    rot = np.exp(1j * (op.offset * op.dx) @ k)  # dust field at R_l + o -> Bloch amplitude at R_l
    s = slices(D)
    Y = np.zeros(4 * D + 3, dtype=complex)
    Y[s["xi_g"]] = 1j * y0[0] / (kk * Rg) * khat
    Y[s["xi_d"]] = 1j * y0[1] / (kk * Rd) * khat * rot
    Y[s["v_g"]] = y0[2] * khat
    Y[s["v_d"]] = y0[3] * khat * rot
    if density_init == "analytic":
        Y[s["rh_g"]] = y0[0]
        Y[s["rh_d"]] = y0[1] * rot
        Y[s["th_g"]] = -y0[1] / float(m.rho_d)
        return Y
    if density_init != "summation":
        raise ValueError(f"initial_vector: density_init must be summation or analytic, got {density_init!r}")
    # The rates with the displacements as velocities are the first-order changes of the summations.
    B = bloch_matrix(op, k)
    disp = np.zeros_like(Y)
    disp[s["v_g"]], disp[s["v_d"]] = Y[s["xi_g"]], Y[s["xi_d"]]
    rates = B @ disp
    V = op.dx ** D
    Sgg = V * (kernel.W(0.0, op.h, D) + op.gg.W.sum())
    Sgd = V * op.gd.W.sum()
    Y[s["rh_g"]] = rates[s["rh_g"]] / Sgg
    Y[s["rh_d"]] = rates[s["rh_d"]] / Sgg
    Y[s["th_g"]] = rates[s["th_g"]] / Sgd
    return Y


def evolve(op: LatticeOperator, kvec, Y0, times) -> np.ndarray:
    """Y(t) = expm(B(k) t) Y0 at the given times, [nt, 4D+3] (``theory.waves.propagate``)."""
    B = bloch_matrix(op, kvec)
    return theory.propagate(B[None], np.asarray(Y0, dtype=complex)[None], np.asarray(times, dtype=float))[0]


def continuum_right_mode(medium: theory.WaveMedium, k: float):
    """(lambda, e, l) of the continuum's right-moving root: eigenvalue, right and left eigenvectors of M."""
    import scipy.linalg

    mode = theory.wave_mode(medium, k)
    lam_exact = -1j * k * mode.phase_speed - mode.damping_rate
    w, vl, vr = scipy.linalg.eig(theory.linear_operator(medium, k), left=True, right=True)
    i = int(np.argmin(np.abs(w - lam_exact)))
    return w[i], vr[:, i], vl[:, i].conj()


@dataclass(frozen=True)
class Branch:
    """The SPH acoustic branch at one wave vector.

    lam      : its eigenvalue of B(k) (growth rate; phase speed -Im lam / |k|, damping -Re lam)
    overlap  : |<e, f>| / |f| of its fields f with the continuum right-moving mode e (1: the same shape)
    weight   : the fraction of the initial state's mode amplitude it carries (1: a pure mode)
    """

    lam: complex
    overlap: float
    weight: float


def branch(op: LatticeOperator, kvec, Y0=None) -> Branch:
    """The eigenvalue of B(k) that is the right-moving acoustic wave, by the shape of its fields.

    The continuum eigenvector e of the right-moving root is compared (in fields scaled by
    rhohat_g, rhohat_d, c, c) with the field part of every eigenvector of B(k); the closest in
    direction is the branch.  Where a lattice mode hybridises with the wave two eigenvectors
    share the wave's shape: ``overlap`` falls below 1, and ``weight`` (with ``Y0``, the initial
    Bloch vector) says how much of the initial wave the chosen one carries.
    """
    B = bloch_matrix(op, kvec)
    k = float(np.linalg.norm(np.atleast_1d(kvec)))
    w, V = np.linalg.eig(B)
    m = op.medium
    _, e, l = continuum_right_mode(m, k)
    scale = np.array([m.rhohat_g, m.rhohat_d, m.c0, m.c0], dtype=float)
    en = (e / scale) / np.linalg.norm(e / scale)
    f = measured_fields(op, V.T, kvec) / scale          # [n_modes, 4]
    nf = np.linalg.norm(f, axis=1)
    ov = np.where(nf > 0.0, np.abs(f @ en.conj()) / np.where(nf > 0.0, nf, 1.0), 0.0)
    i = int(np.argmax(ov))
    weight = float("nan")
    if Y0 is not None:
        c = np.linalg.solve(V, np.asarray(Y0, dtype=complex))   # Y0 = sum_n c_n V_n
        amp = (measured_fields(op, V.T, kvec) @ l) * c        # each mode's share of a(0) = l . y
        weight = float(abs(amp[i]) / np.sum(np.abs(amp)))
    return Branch(complex(w[i]), float(ov[i]), weight)


# ------------------------------------------------------------------ the kernel-sum aliasing view

def kernel_transform(q, h: float, dim: int = 1):
    """W^(q) = int W(|r|, h) e^{iq.r} d^D r of the M4 kernel, at |q| (W^(0) = 1).

    1D: sinc^4(qh/2) (the M4 is a cubic B-spline of knot spacing h).  2D and 3D: the Hankel
    transforms 2 pi int W J0(qr) r dr and 4 pi int W sin(qr)/(qr) r^2 dr, by adaptive quadrature
    over the kernel's three polynomial pieces (0, h), (h, 2h).
    """
    q = np.atleast_1d(np.asarray(q, dtype=float))
    if dim == 1:
        out = np.sinc(0.5 * q * h / np.pi) ** 4
    elif dim in (2, 3):
        out = np.empty(q.shape)

        def integrand(r, qq):
            if dim == 2:
                return 2.0 * np.pi * kernel.W(r, h, 2) * scipy.special.j0(qq * r) * r
            return 4.0 * np.pi * kernel.W(r, h, 3) * np.sinc(qq * r / np.pi) * r * r

        import scipy.integrate  # (on first use: a fifth of a second to import, for this quadrature only)

        for n, qq in enumerate(q.ravel()):
            lim = max(50, int(4 * qq * h))
            out.flat[n] = sum(scipy.integrate.quad(integrand, a, b, args=(qq,), limit=lim, epsabs=1e-13,
                                                   epsrel=1e-11)[0] for a, b in ((0.0, h), (h, 2.0 * h)))
    else:
        raise ValueError(f"kernel_transform: dim must be 1, 2 or 3, got {dim}")
    return out if np.ndim(q) and out.size > 1 else float(out.ravel()[0])


def optical_frequency(op: LatticeOperator) -> float:
    """omega_opt of the rigid relative displacement of the gas and dust lattices along x (k = 0).

    omega_opt^2 = c^2 (R_g + R_d) dx^D U(0)_xx / (Theta_g rho_d), U(0) = sum_l H(R_l + o) the
    curvature of the dust lattice's kernel sum at the gas; drag aside.  Zero in the continuum;
    negative omega_opt^2 (returned as -sqrt|.|) is an unstable lattice.
    """
    m = op.medium
    U0 = _sum(op.gd, op.gd.H, np.zeros(op.dim)).real[0, 0]
    w2 = float(m.c0) ** 2 * float(m.rhohat_g + m.rhohat_d) * op.dx ** op.dim * U0 / (float(m.theta_g) * float(m.rho_d))
    return float(np.sign(w2) * np.sqrt(abs(w2)))


def kernel_sum_curvature_aliased(h_over_dx: float, offset: float = 0.5, n_terms: int = 20000) -> float:
    """dx U(0)_xx in 1D by Poisson summation: -sum_{m != 0} G_m^2 sinc^4(G_m h / 2) cos(G_m o), G_m = 2 pi m / dx.

    In units dx = 1.  Each term vanishes exactly when h/dx is a whole number (sin(pi m h/dx) = 0);
    the terms fall as m^-2, so the tail beyond ``n_terms`` is below 2 / n_terms of the first term.
    """
    m = np.arange(1, n_terms + 1, dtype=float)
    G = 2.0 * np.pi * m
    return float(-2.0 * np.sum(G * G * np.sinc(0.5 * G * h_over_dx / np.pi) ** 4 * np.cos(G * offset)))


def speed(lam: complex, k: float) -> float:
    """Phase speed -Im lambda / k of a growth rate lambda of a right-moving wave e^{i(kx - omega t)}."""
    return float(-complex(lam).imag / k)


def max_growth_rate(op: LatticeOperator, n_cells: int) -> tuple[float, np.ndarray]:
    """(max Re lambda, the k [D] where it is) over every Bloch wave vector of a periodic box of n_cells per side.

    Positive: the uniform lattice is linearly unstable there (in 2D the M4 transform is negative
    at some |k|, the pairing instability of Dehnen & Aly 2012; or the optical mode of the two
    sublattices where the kernel-sum curvature has the wrong sign); the run then grows round-off
    as exp(max Re lambda t).  Drag and the static modes give Re lambda <= 0 elsewhere.
    """
    L = op.dx * n_cells
    # Re lambda(k) is even in every component of k: B(-k) is the conjugate of B(k), and the lattice with
    # offsets 0 or 1/2 is symmetric under each axis's mirror; the components >= 0 suffice.
    m = np.arange(0, n_cells // 2 + 1)
    grids = np.meshgrid(*[m] * op.dim, indexing="ij")
    ks = 2.0 * np.pi / L * np.stack([g.ravel() for g in grids], axis=1)
    best, where = -np.inf, ks[0]
    for k in ks:
        if not np.any(k):
            continue  # k = 0: the rigid and static modes, and the optical one (seen at the smallest k)
        lam = np.linalg.eigvals(bloch_matrix(op, k)).real.max()
        if lam > best:
            best, where = float(lam), k
    return best, where
