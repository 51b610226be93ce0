"""Linear sound waves in a dusty gas with void fraction.

Monaghan (1997), section 7, "Waves": the continuum two-fluid model of
eqs. (2.1)-(2.4) and (2.12)-(2.13) (to which the SPH equations (2.18)-(2.19)
reduce), linearised about a uniform state at rest, 1D, isothermal gas
P = c0^2 rho_g, constant intrinsic dust density rho_d:

    d(rhohat_g)/dt + d(rhohat_g v_g)/dx = 0,  d(rhohat_d)/dt + d(rhohat_d v_d)/dx = 0,
    theta_d = rhohat_d / rho_d,  theta_g = 1 - theta_d,  rho_g = rhohat_g / theta_g,
    dv_g/dt = -(dP/dx)/rho_g - (K/rhohat_g)(v_g - v_d),
    dv_d/dt = -(dP/dx)/rho_d - (K/rhohat_d)(v_d - v_g).

Linear operator. For one Fourier mode the fields are Re[y e^{ikx}] with
y = [d rhohat_g, d rhohat_d, v_g, v_d]. Perturbing rhohat_g = theta_g rho_g
with d theta_g = -d theta_d = -d rhohat_d / rho_d gives

    d rho_g = (d rhohat_g + rho_g d rhohat_d / rho_d) / theta_g,

and with R_g = rhohat_g, R_d = rhohat_d of the base state, dy/dt = M y with

    M = [[0,                  0,                     -ik R_g,  0      ],
         [0,                  0,                      0,      -ik R_d ],
         [-ik c0^2/(theta_g rho_g), -ik c0^2/(theta_g rho_d),  -K/R_g,  K/R_g],
         [-ik c0^2/(theta_g rho_d), -ik c0^2 rho_g/(theta_g rho_d^2), K/R_d, -K/R_d]].

The pressure rows have rank one (both multiply d rho_g), so M has the null
vector d rhohat_g = -rho_g d rhohat_d / rho_d, v_g = v_d = 0: a static
void-fraction perturbation in pressure balance (d rho_g = 0), omega = 0.

Dispersion relation. For y ~ exp(-i omega t), continuity gives
d rhohat_g = k R_g v_g / omega, d rhohat_d = k R_d v_d / omega, so
c0^2 d rho_g = (A / k omega) (theta_g v_g + theta_d v_d), A = k^2 c0^2 rho_g / theta_g.
Multiplying the momentum equations by R_g, R_d (R/rho = theta) and by i omega,

    [A theta_g^2 - omega^2 R_g - i K omega] v_g + [A theta_g theta_d + i K omega] v_d = 0,
    [A theta_g theta_d + i K omega] v_g + [A theta_d^2 - omega^2 R_d - i K omega] v_d = 0,

and the determinant, using theta_g + theta_d = 1, is omega times the cubic

    R_g R_d omega^3 + i K (R_g + R_d) omega^2
        - A (R_g theta_d^2 + R_d theta_g^2) omega - i K A = 0.          (*)

Divided by R_g R_d it reads omega^3 + (i/t_s) omega^2 - c_f^2 k^2 omega
- i c_inf^2 k^2 / t_s = 0, with t_s = R_g R_d / (K (R_g + R_d)) the decay time
of v_g - v_d, c_f the zero-drag speed (7.1) and c_inf the infinite-drag speed
(7.2); K = 0 and K -> infinity recover (7.1) and (7.2). In the growth rate
lambda = -i omega the coefficients are real:

    t_s lambda^3 + lambda^2 + t_s c_f^2 k^2 lambda + c_inf^2 k^2 = 0,

so the roots are a conjugate pair (the left- and right-moving waves) and a
real, purely damped root, or three real roots. With z = lambda / (k c_f),
eps = k c_f t_s and r = c_inf^2 / c_f^2 it is eps z^3 + z^2 + eps z + r = 0,
where r = 1 / ((theta_g + theta_d rho_d/rho_g)(theta_g + theta_d rho_g/rho_d)) <= 1.

Notes
-----
Its discriminant, eps^2 (1 + 18 r - 27 r^2) - 4 r - 4 eps^4, is positive (three
real roots: no propagating wave) on a band of eps if and only if r < 1/9
(the maximum over eps^2 is -(3 sqrt(r) - 1)^3 (sqrt(r) + 1) / 4), i.e.
c_inf < c_f / 3. The paper's stated wave medium (theta_g = 0.9, rho_g = 1,
rho_d = 100) has r = 0.1018 < 1/9, so a narrow overdamped band exists there
(see `overdamped_band`); the phase speed is then not monotone in K. The paper
does not discuss this; it only quotes the two limits.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

import numpy as np
import scipy.linalg

__all__ = [
    "sound_speed_no_drag",
    "sound_speed_infinite_drag",
    "WaveMedium",
    "linear_operator",
    "dispersion_cubic",
    "dispersion_roots",
    "WaveMode",
    "wave_mode",
    "overdamped_band",
    "propagate",
    "exact_linear_solution",
    "LinearFields",
    "fields_at",
    "travelling_mode_amplitudes",
    "WaveCandidate",
    "CandidateSpeeds",
    "paper_wave_speed_candidates",
]


# --------------------------------------------------------------------------
# The two limits
# --------------------------------------------------------------------------

def sound_speed_no_drag(c0, theta_g, rho_g, rho_d):
    """c^2 = c0^2 (1 + theta_d rho_g / (theta_g rho_d)), Monaghan (1997), eq. (7.1).

    Parameters
    ----------
    c0 : float or array
        Isothermal sound speed of the gas alone.
    theta_g : float or array
        Gas volume fraction; theta_d = 1 - theta_g, eq. (2.4).
    rho_g, rho_d : float or array
        Intrinsic gas and dust densities.

    Returns
    -------
    c : float or array
        Phase speed of the (undamped, nondispersive) wave at K = 0.
    """
    theta_g = np.asarray(theta_g, dtype=float)
    theta_d = 1.0 - theta_g
    return c0 * np.sqrt(1.0 + theta_d * rho_g / (theta_g * rho_d))


def sound_speed_infinite_drag(c0, theta_g, rho_g, rho_d):
    """c^2 = c0^2 / (theta_g (theta_g + theta_d rho_d / rho_g)), Monaghan (1997), eq. (7.2).

    Parameters are those of `sound_speed_no_drag`.

    Returns
    -------
    c : float or array
        Phase speed of the wave when gas and dust move together (K -> infinity).

    Notes
    -----
    Equivalently c^2 = c0^2 / (theta_g^2 (1 + f)) with f = rhohat_d / rhohat_g
    the dust-to-gas mass ratio; `WaveCandidate` uses that form.
    """
    theta_g = np.asarray(theta_g, dtype=float)
    theta_d = 1.0 - theta_g
    return c0 / np.sqrt(theta_g * (theta_g + theta_d * rho_d / rho_g))


# --------------------------------------------------------------------------
# The medium
# --------------------------------------------------------------------------

@dataclass(frozen=True)
class WaveMedium:
    """Uniform dusty gas at rest about which the equations are linearised.

    Attributes
    ----------
    c0 : float
        Isothermal gas sound speed, P = c0^2 rho_g.
    theta_g : float
        Gas volume fraction, 0 < theta_g < 1.
    rho_g, rho_d : float
        Intrinsic gas and dust densities.
    K : float or array
        Drag coefficient of (2.12)-(2.13), K >= 0 (np.inf allowed). An array
        of K vectorises `dispersion_roots` and `wave_mode`.
    """

    c0: float
    theta_g: float
    rho_g: float
    rho_d: float
    K: float = 0.0

    def __post_init__(self):
        if not np.all((np.asarray(self.theta_g) > 0.0) & (np.asarray(self.theta_g) < 1.0)):
            raise ValueError("theta_g must lie strictly between 0 and 1")
        for name in ("c0", "rho_g", "rho_d"):
            if not np.all(np.asarray(getattr(self, name)) > 0.0):
                raise ValueError(f"{name} must be positive")
        if not np.all(np.asarray(self.K) >= 0.0):
            raise ValueError("K must be non-negative")

    @property
    def theta_d(self):
        """Dust volume fraction theta_d = 1 - theta_g, eq. (2.4)."""
        return 1.0 - np.asarray(self.theta_g, dtype=float)

    @property
    def rhohat_g(self):
        """Bulk gas density rhohat_g = theta_g rho_g, eq. (2.3)."""
        return self.theta_g * self.rho_g

    @property
    def rhohat_d(self):
        """Bulk dust density rhohat_d = theta_d rho_d, eq. (2.3)."""
        return self.theta_d * self.rho_d

    @property
    def mass_ratio(self):
        """Dust-to-gas mass ratio f = rhohat_d / rhohat_g."""
        return self.rhohat_d / self.rhohat_g

    @property
    def relaxation_rate(self):
        """1/t_s = K (1/rhohat_g + 1/rhohat_d): decay rate of v_g - v_d at k = 0."""
        return np.asarray(self.K, dtype=float) * (1.0 / self.rhohat_g + 1.0 / self.rhohat_d)

    @property
    def stopping_time(self):
        """t_s = rhohat_g rhohat_d / (K (rhohat_g + rhohat_d)); infinite at K = 0."""
        with np.errstate(divide="ignore"):
            return 1.0 / self.relaxation_rate

    @property
    def c_no_drag(self):
        """Zero-drag speed c_f, eq. (7.1)."""
        return sound_speed_no_drag(self.c0, self.theta_g, self.rho_g, self.rho_d)

    @property
    def c_infinite_drag(self):
        """Infinite-drag speed c_inf, eq. (7.2)."""
        return sound_speed_infinite_drag(self.c0, self.theta_g, self.rho_g, self.rho_d)

    @property
    def speed_ratio_sq(self):
        """r = c_inf^2 / c_f^2 = 1 / ((theta_g + theta_d R)(theta_g + theta_d / R)), R = rho_d/rho_g."""
        R = np.asarray(self.rho_d, dtype=float) / self.rho_g
        return 1.0 / ((self.theta_g + self.theta_d * R) * (self.theta_g + self.theta_d / R))


# --------------------------------------------------------------------------
# Linear operator and dispersion relation
# --------------------------------------------------------------------------

def linear_operator(medium: WaveMedium, k):
    """M with dy/dt = M y, y = [d rhohat_g, d rhohat_d, v_g, v_d], from (2.1)-(2.4), (2.12)-(2.13).

    The matrix is written out in the module docstring; the fields are
    Re[y e^{ikx}].

    Parameters
    ----------
    medium : WaveMedium
    k : float or array
        Wavenumber (k = 0 leaves drag alone).

    Returns
    -------
    M : complex array, shape broadcast(k, medium fields) + (4, 4)
    """
    k = np.asarray(k, dtype=float)
    m = medium
    shape = np.broadcast_shapes(k.shape, *(np.shape(v) for v in (m.c0, m.theta_g, m.rho_g, m.rho_d, m.K)))
    M = np.zeros(shape + (4, 4), dtype=complex)
    ik = 1j * k
    K = np.asarray(m.K, dtype=float)
    c2 = np.asarray(m.c0, dtype=float) ** 2
    Rg, Rd = m.rhohat_g, m.rhohat_d
    # continuity (2.5)-(2.6) linearised
    M[..., 0, 2] = -ik * Rg
    M[..., 1, 3] = -ik * Rd
    # pressure: -ik c0^2 d rho_g / rho, with d rho_g = (y0 + rho_g y1 / rho_d) / theta_g
    M[..., 2, 0] = -ik * c2 / (m.theta_g * m.rho_g)
    M[..., 2, 1] = -ik * c2 / (m.theta_g * m.rho_d)
    M[..., 3, 0] = -ik * c2 / (m.theta_g * m.rho_d)
    M[..., 3, 1] = -ik * c2 * m.rho_g / (m.theta_g * m.rho_d**2)
    # drag (2.12)-(2.13)
    M[..., 2, 2] = -K / Rg
    M[..., 2, 3] = K / Rg
    M[..., 3, 2] = K / Rd
    M[..., 3, 3] = -K / Rd
    return M


def dispersion_cubic(medium: WaveMedium, k):
    """Coefficients of the dispersion cubic (*) in omega, modes ~ exp(i(kx - omega t)).

    R_g R_d omega^3 + i K (R_g + R_d) omega^2 - A (R_g theta_d^2 + R_d theta_g^2) omega
    - i K A = 0, with A = k^2 c0^2 rho_g / theta_g and R = rhohat; the factor
    omega of det(-i omega - M) = 0 (the static void-fraction mode) removed.
    Derived in the module docstring from (2.1)-(2.4), (2.12)-(2.13); its
    K = 0 and K -> infinity limits are (7.1) and (7.2).

    Returns
    -------
    coeffs : complex array, shape broadcast + (4,)
        Highest power first (the `numpy.polyval` order). Finite K only.
    """
    m = medium
    k = np.asarray(k, dtype=float)
    K = np.asarray(m.K, dtype=float)
    Rg, Rd = m.rhohat_g, m.rhohat_d
    A = k**2 * np.asarray(m.c0, dtype=float) ** 2 * m.rho_g / m.theta_g
    a3 = Rg * Rd
    a2 = 1j * K * (Rg + Rd)
    a1 = -A * (Rg * m.theta_d**2 + Rd * m.theta_g**2)
    a0 = -1j * K * A
    return np.stack(np.broadcast_arrays(a3 + 0j, a2, a1 + 0j, a0), axis=-1)


def _discriminant_sign_form(eps, mu, r):
    """Discriminant of eps z^3 + z^2 + eps z + r (eps <= 1) or z^3 + mu z^2 + z + mu r (mu < 1).

    Both have the sign of Delta = eps^2 (1 + 18 r - 27 r^2) - 4 r - 4 eps^4;
    the second form (Delta / eps^4) is used where eps > 1 so that K = 0 is finite.
    """
    b = 1.0 + 18.0 * r - 27.0 * r**2
    small = eps <= 1.0
    with np.errstate(invalid="ignore", over="ignore"):
        d_small = eps**2 * b - 4.0 * r - 4.0 * eps**4
        d_large = mu**2 * b - 4.0 * mu**4 * r - 4.0
    return np.where(small, d_small, d_large)


def _monic_cubic_roots(c2, c1, c0):
    """Roots of x^3 + c2 x^2 + c1 x + c0 (arrays [n]) -> [n, 3], companion eigenvalues then Newton."""
    n = c2.shape[0]
    C = np.zeros((n, 3, 3), dtype=complex)
    C[:, 0, 0], C[:, 0, 1], C[:, 0, 2] = -c2, -c1, -c0
    C[:, 1, 0] = 1.0
    C[:, 2, 1] = 1.0
    x = np.linalg.eigvals(C)
    c2, c1, c0 = (c[:, None] + 0j for c in (c2, c1, c0))
    for _ in range(3):  # polish: the coefficients are O(1), so each root to rounding
        p = ((x + c2) * x + c1) * x + c0
        dp = (3.0 * x + 2.0 * c2) * x + c1
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(dp != 0, p / dp, 0.0)
        trial = x - step
        p_trial = ((trial + c2) * trial + c1) * trial + c0
        x = np.where(np.abs(p_trial) < np.abs(p), trial, x)
    return x


def _growth_rates(medium: WaveMedium, k):
    """Roots lambda = -i omega of the cubic (*), and whether a propagating pair exists.

    Solved in z = lambda / (k c_f): for eps = k c_f t_s <= 1 as
    r w^3 + eps w^2 + w + eps = 0 in w = 1/z (the damped root is w ~ -eps), for
    eps > 1 as z^3 + mu z^2 + z + mu r = 0 with mu = 1/eps; both have O(1)
    coefficients from K = 0 to K = infinity.

    Returns
    -------
    lam : complex array, shape + (3,)
        [right-moving wave (Im < 0), left-moving wave, damped root] when
        propagating; otherwise three real roots, slowest decay first.
    propagating : bool array
    """
    k = np.asarray(k, dtype=float)
    if np.any(k <= 0.0):
        raise ValueError("wavenumber k must be positive (the relation depends on k^2)")
    m = medium
    shape = np.broadcast_shapes(k.shape, *(np.shape(v) for v in (m.c0, m.theta_g, m.rho_g, m.rho_d, m.K)))
    cf = np.broadcast_to(m.c_no_drag, shape).ravel()
    r = np.broadcast_to(m.speed_ratio_sq, shape).ravel()
    kk = np.broadcast_to(k, shape).ravel()
    mu = np.broadcast_to(m.relaxation_rate, shape).ravel() / (kk * cf)
    with np.errstate(divide="ignore"):
        eps = 1.0 / mu
    small = eps <= 1.0

    z = np.empty(mu.shape + (3,), dtype=complex)
    if np.any(small):
        e, rr = eps[small], r[small]
        w = _monic_cubic_roots(e / rr, 1.0 / rr, e / rr)
        with np.errstate(divide="ignore", invalid="ignore"):
            z[small] = np.where(w == 0, -np.inf + 0j, 1.0 / np.where(w == 0, 1.0, w))
    if np.any(~small):
        u, rr = mu[~small], r[~small]
        z[~small] = _monic_cubic_roots(u, np.ones_like(u), u * rr)

    propagating = _discriminant_sign_form(eps, mu, r) < 0.0
    out = np.empty_like(z)
    # propagating: one real root (smallest |Im|) and a conjugate pair
    iz = np.abs(z.imag)
    order = np.argsort(iz, axis=-1)
    zr = np.take_along_axis(z, order, axis=-1)
    real_root = zr[:, 0].real
    pair = np.where(zr[:, 1].imag < 0, zr[:, 1], np.conj(zr[:, 2]))
    pair_other = np.where(zr[:, 1].imag < 0, zr[:, 2], np.conj(zr[:, 1]))
    right = 0.5 * (pair + np.conj(pair_other))  # enforce exact conjugate symmetry
    right = right.real - 1j * np.abs(right.imag)
    out_p = np.stack([right, np.conj(right), real_root + 0j], axis=-1)
    # overdamped: three real roots, least negative first
    out_o = -np.sort(-z.real, axis=-1) + 0j
    out = np.where(propagating[:, None], out_p, out_o)

    scale = (kk * cf)[:, None]
    lam = np.empty_like(out)
    finite = np.isfinite(out.real)
    lam[finite] = (np.broadcast_to(scale, out.shape)[finite]) * out[finite]
    lam[~finite] = -np.inf
    return lam.reshape(shape + (3,)), propagating.reshape(shape)


def _omega_from_lambda(lam):
    """omega = i lambda, written part by part so lambda = -inf gives omega = -i inf cleanly."""
    omega = np.empty_like(lam)
    omega.real = -lam.imag
    omega.imag = lam.real
    return omega


def dispersion_roots(medium: WaveMedium, k):
    """The three roots omega of the dispersion cubic (*), modes ~ exp(i(kx - omega t)).

    Parameters
    ----------
    medium : WaveMedium
        K may be an array, 0 or np.inf.
    k : float or array, k > 0

    Returns
    -------
    omega : complex array, shape broadcast(k, K) + (3,)
        When a wave propagates: [right-moving (Re omega > 0), left-moving,
        purely damped (Re omega = 0)]; in the overdamped band (three
        imaginary roots, see module Notes) ordered slowest decay first.
        Im omega <= 0 throughout (stable); the fourth root omega = 0 of
        det(-i omega - M) is the static void-fraction mode.
    """
    lam, _ = _growth_rates(medium, k)
    return _omega_from_lambda(lam)


@dataclass(frozen=True)
class WaveMode:
    """The right-moving sound wave of one Fourier mode, ~ exp(i k (x - c t)) exp(-gamma t).

    Attributes
    ----------
    phase_speed : float or array
        c = Re(omega) / k > 0; 0 where no wave propagates.
    damping_rate : float or array
        gamma = -Im(omega) >= 0 of the wave root; in the overdamped band, the
        slowest decay rate.
    damped_rate : float or array
        Decay rate of the purely damped root (0 at K = 0, -> 1/t_s as
        K -> infinity); in the overdamped band, the fastest decay rate.
    propagating : bool or array
        False on the overdamped band.
    """

    phase_speed: np.ndarray
    damping_rate: np.ndarray
    damped_rate: np.ndarray
    propagating: np.ndarray


def wave_mode(medium: WaveMedium, k) -> WaveMode:
    """Phase speed and damping of the right-moving root of the cubic (*).

    Between the limits (7.1) (K = 0) and (7.2) (K -> infinity). Vectorised over
    k and medium.K.
    """
    k = np.asarray(k, dtype=float)
    lam, propagating = _growth_rates(medium, k)
    kb = np.broadcast_to(k, propagating.shape)
    phase = np.where(propagating, -lam[..., 0].imag / kb, 0.0)
    damping = np.maximum(-lam[..., 0].real, 0.0)  # clips rounding at K = 0 only
    damped = -lam[..., 2].real
    squeeze = (lambda a: a[()]) if propagating.ndim == 0 else (lambda a: a)
    return WaveMode(squeeze(phase), squeeze(damping), squeeze(damped), squeeze(propagating))


def overdamped_band(medium: WaveMedium):
    """Range of eps = k c_f t_s on which the cubic (*) has three real roots, or None.

    From the discriminant eps^2 (1 + 18 r - 27 r^2) - 4 r - 4 eps^4 > 0 (module
    Notes), a band exists iff r = c_inf^2 / c_f^2 < 1/9. Scalar medium only;
    K does not enter (it sets eps through t_s).

    Returns
    -------
    (eps_lo, eps_hi) or None
    """
    r = float(medium.speed_ratio_sq)
    b = 1.0 + 18.0 * r - 27.0 * r**2
    disc = b * b - 64.0 * r
    if r >= 1.0 / 9.0 or disc <= 0.0:
        return None
    root = np.sqrt(disc)
    return (float(np.sqrt((b - root) / 8.0)), float(np.sqrt((b + root) / 8.0)))


# --------------------------------------------------------------------------
# Exact linear solution
# --------------------------------------------------------------------------

def propagate(M, y0, t):
    """expm(M t) y0 for a stack of operators: M [nk, m, m], y0 [nk, m], t [nt] -> [nk, nt, m].

    Marches through the sorted times with expm(M (t_{i+1} - t_i)), one matrix
    exponential per distinct increment (output times are usually equally
    spaced), which stays exact where M is defective (K = 0) and stiff (large K).

    ``scipy.linalg.expm`` takes the whole stack and scales each matrix by its own
    norm. Measured on every stack the wave studies exponentiate (93 calls, 7544
    matrices of 4x4 and 7x7): 0.11 s against 0.06 s for the hand-written Taylor
    scaling-and-squaring it replaced, agreeing to 3e-12 relative; the 0.05 s is
    no reason to keep our own exponential.
    """
    t = np.asarray(t, dtype=float)
    nk, m = M.shape[0], M.shape[-1]
    out = np.empty((nk, t.size, m), dtype=complex)
    y = np.array(y0, dtype=complex)
    now, cache = 0.0, {}
    for i in np.argsort(t, kind="stable"):
        step = t[i] - now
        if step != 0.0:
            key = float(f"{step:.12g}")  # equal increments up to the rounding of t
            if key not in cache:
                cache[key] = scipy.linalg.expm(M * step)  # scipy: a stack [nk, m, m], each scaled for itself
            y = np.einsum("kij,kj->ki", cache[key], y)
            now = t[i]
        out[:, i] = y
    return out


def exact_linear_solution(medium: WaveMedium, k: float, y0, t):
    """y(t) = expm(M t) y0, the exact solution of dy/dt = M y (`linear_operator`).

    A matrix exponential rather than an eigen-expansion, because M is
    defective at K = 0 (the static mode and the relative-velocity mode share
    omega = 0) and stiff for large K.

    Parameters
    ----------
    medium : WaveMedium
        Scalar fields.
    k : float
    y0 : complex array, shape (4,)
        [d rhohat_g, d rhohat_d, v_g, v_d] at t = 0.
    t : float or array

    Returns
    -------
    y : complex array, shape t.shape + (4,)
    """
    M = linear_operator(medium, k)
    if M.shape != (4, 4):
        raise ValueError("exact_linear_solution needs a scalar medium and k")
    t = np.asarray(t, dtype=float)
    return propagate(M[None], np.asarray(y0, dtype=complex)[None], t.ravel())[0].reshape(t.shape + (4,))


@dataclass(frozen=True)
class LinearFields:
    """Real perturbation fields Re[y e^{ikx}], each of shape t.shape + x.shape."""

    delta_rhohat_g: np.ndarray
    delta_rhohat_d: np.ndarray
    delta_theta_g: np.ndarray
    delta_rho_g: np.ndarray
    v_g: np.ndarray
    v_d: np.ndarray


def fields_at(medium: WaveMedium, k: float, y0, t, x) -> LinearFields:
    """Evaluate the exact linear solution on a grid: Re[y(t) e^{ikx}].

    d theta_g = -d rhohat_d / rho_d (2.3)-(2.4) and
    d rho_g = (d rhohat_g + rho_g d rhohat_d / rho_d) / theta_g.
    """
    y = exact_linear_solution(medium, k, y0, t)
    x = np.asarray(x, dtype=float)
    phase = np.exp(1j * k * x)
    y = y.reshape(y.shape[:-1] + (1,) * x.ndim + (4,))

    def field(v):
        return (v * phase).real

    d_rg, d_rd = y[..., 0], y[..., 1]
    d_theta_d = d_rd / medium.rho_d
    return LinearFields(
        delta_rhohat_g=field(d_rg),
        delta_rhohat_d=field(d_rd),
        delta_theta_g=field(-d_theta_d),
        delta_rho_g=field((d_rg + medium.rho_g * d_theta_d) / medium.theta_g),
        v_g=field(y[..., 2]),
        v_d=field(y[..., 3]),
    )


def travelling_mode_amplitudes(medium: WaveMedium, k: float, amplitude: float):
    """y0 of the pure right-moving eigenmode of M with gas velocity amplitude `amplitude`.

    For eigenvalue lambda (right-moving root of (*)), eliminating the pressure
    between the momentum rows gives v_d / v_g = (theta_d lambda R_g + K) /
    (theta_g lambda R_d + K), and continuity gives d rhohat = -i k R v / lambda.

    Returns
    -------
    y0 : complex array, shape (4,)
        [d rhohat_g, d rhohat_d, v_g = amplitude, v_d]; v_g(x, 0) = amplitude cos(kx).
    """
    m = medium
    if np.ndim(m.K) or np.ndim(k):
        raise ValueError("travelling_mode_amplitudes needs a scalar medium and k")
    lam, propagating = _growth_rates(m, k)
    if not propagating:
        raise ValueError("no propagating wave at this k and K (overdamped band)")
    lam = lam[0]
    Rg, Rd = m.rhohat_g, m.rhohat_d
    if np.isinf(m.K):
        ratio = 1.0
    else:
        ratio = (m.theta_d * lam * Rg + m.K) / (m.theta_g * lam * Rd + m.K)
    v_g = complex(amplitude)
    v_d = ratio * v_g
    return np.array([-1j * k * Rg * v_g / lam, -1j * k * Rd * v_d / lam, v_g, v_d])


# --------------------------------------------------------------------------
# Which parameters give the paper's 0.707?
# --------------------------------------------------------------------------

@dataclass(frozen=True)
class WaveCandidate:
    """A parameter set to try against the paper's quoted wave speed.

    Attributes
    ----------
    label : str
    theta_g : float
        Gas volume fraction, 0 < theta_g <= 1; theta_g = 1 with mass_ratio > 0
        is the limit theta_d -> 0 at fixed dust-to-gas mass ratio.
    mass_ratio : float
        f = rhohat_d / rhohat_g = theta_d rho_d / (theta_g rho_g).
    c0 : float
    """

    label: str
    theta_g: float
    mass_ratio: float
    c0: float = 1.0

    @classmethod
    def from_densities(cls, label, theta_g, rho_g, rho_d, c0=1.0):
        """Candidate from (theta_g, rho_g, rho_d): f = (1 - theta_g) rho_d / (theta_g rho_g)."""
        return cls(label, theta_g, (1.0 - theta_g) * rho_d / (theta_g * rho_g), c0)


@dataclass(frozen=True)
class CandidateSpeeds:
    """(7.1) and (7.2) for one `WaveCandidate`."""

    candidate: WaveCandidate
    c_no_drag: float
    c_infinite_drag: float


def paper_wave_speed_candidates(candidates: Iterable[WaveCandidate]) -> tuple[CandidateSpeeds, ...]:
    """(7.1) and (7.2) of Monaghan (1997) for each candidate parameter set.

    In terms of f = rhohat_d / rhohat_g:
    (7.2) c^2 = c0^2 / (theta_g^2 (1 + f)) and
    (7.1) c^2 = c0^2 (1 + theta_d^2 / (theta_g^2 f)), which stay finite in the
    limit theta_d -> 0 at fixed f (theta_g = 1), where (7.2) is c0 / sqrt(1 + f).
    A pure function: the candidates (and any reference value) are the caller's.
    """
    out = []
    for cand in candidates:
        tg, f = float(cand.theta_g), float(cand.mass_ratio)
        td = 1.0 - tg
        c_inf = cand.c0 / (tg * np.sqrt(1.0 + f))
        c_f = cand.c0 * np.sqrt(1.0 + (td / tg) ** 2 / f) if f > 0 else cand.c0
        out.append(CandidateSpeeds(cand, float(c_f), float(c_inf)))
    return tuple(out)
