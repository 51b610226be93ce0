"""Gas-dust drag: the explicit SPH rate and its implicit pairwise solutions.

Monaghan (1997), sections 2-4.  For a gas particle a and a dust particle j,

    s_aj = s K_aj W_aj / (rhohat_a rhohat_j (r_aj^2 + eta^2))          (3.3)
    dv_a/dt = - sum_j m_j s_aj (v_aj . r_aj) r_aj                        (3.1)
    dv_j/dt = + sum_a m_a s_aj (v_aj . r_aj) r_aj                        (3.2)

(the drag terms of (2.18) and (2.19)); s is the number of dimensions.  Every
pair interaction acts along the line of centres, so linear and angular
momentum are conserved exactly.

Implicit schemes, one pair at a time (a Gauss-Seidel sweep), x0 = v_aj . r_aj,
M = m_a + m_j:

backward Euler (3.7)-(3.9), beta = dt M s r^2:
    x1 = x0 / (1 + beta);  v_a -= dt m_j s x1 r;  v_j += dt m_a s x1 r
two-stage (4.7)-(4.10), Delta = dt/2, beta' = Delta M s r^2:
    xt = x0 (1 - 0.4 beta') / (1 + 0.6 beta')
    vt_a = v_a - Delta m_j s (0.6 xt + 0.4 x0) r   (and + m_a for j)
    x1 = (1.4 xt - 0.4 x0) / (1 + 0.6 beta')
    v1_a = 1.4 vt_a - 0.4 v_a - 0.6 Delta m_j s x1 r   (and + m_a for j)

With n sweeps each sweep advances dt/n (sections 3 and 4).  Each sweep is
therefore one step of a pairwise operator splitting; ``exact_be`` solves the
coupled backward-Euler system (3.3)/(3.4) directly instead, as the reference
that separates splitting error from time-stepping error, and ``exact``
applies the matrix exponential of the system frozen over the step, the
reference free of both (``frozen_trajectory``, which the scenes' exact
solutions call too).  With the pairs in colour order (``colouring``) a sweep
runs colour group by colour group, on threads (``coloured_drag``), to the same bits.

Beyond the paper (issue 14; the paper's scheme stays the default everywhere):

* ``exponential``: the exact solution of one isolated pair, x1 = x0 exp(-beta),
  beta = dt M s r^2 (the pair update is exact; the sweep is still a pairwise
  splitting);
* reconstruction (``chi``): the relative velocity of each pair is taken at the
  pair's midpoint, x0 - chi_p with chi_p = r^T G r from slope-limited velocity
  gradients (``reconstruction``, after Price & Laibe 2020); the impulses stay
  equal, opposite and along r, so momentum is conserved exactly;
* alternating sweeps (``alternate``, the order ``symmetric``): every second sweep
  visits the same pairs backward, so two sweeps are a symmetric Gauss-Seidel step;
* the drag law (2.14), K = rho_g theta_d C_D |v_g - v_d| / r_d (``law = quadratic``,
  backward Euler only): s holds s_aj at K = rho_g theta_d C_D / r_d, and the pair
  update solves x1 (1 + c |dv1|) = x0, c = dt M s r^2, exactly for the pair
  (``quadratic_relative``; in 1D a quadratic in x1).
"""

from __future__ import annotations

import math
import statistics
import time
from dataclasses import dataclass

import numpy as np

from . import kernel
from .pairs import Box, CompactPairs, PairList, index_array

SCHEMES = ("explicit", "backward_euler", "two_stage", "exponential", "exact_be", "exact")
PAIRWISE = {"backward_euler": 0, "two_stage": 1, "exponential": 2}
QUADRATIC_BE = 3  # the code of backward Euler with the drag law (2.14) in the pair sweeps
LAW_SCHEMES = {"constant": SCHEMES, "quadratic": ("explicit", "backward_euler")}  # the schemes each law supports
NO_CHI = np.zeros(0)  # "no reconstruction" for the compiled sweeps (an empty array: one compiled signature)

try:  # the compiled sweep is an optional extra; the Python loop is the oracle
    import numba

    from .pairs import _minimum_image

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised on machines without numba
    HAVE_NUMBA = False


class DragError(ArithmeticError):
    """The drag update cannot be computed from this state (a coefficient of (3.3) is not finite)."""


@dataclass(frozen=True)
class DragModel:
    """Drag with a constant coefficient K (every test in the paper uses one), or the law (2.14).

    scheme   : one of ``drag.SCHEMES``
    sweeps   : sweeps (pairwise) or substeps (explicit, exact_be), each dt/sweeps
    order    : pair order of a sweep, one of ``pairs.ORDERS`` ('symmetric': gas-major, every
               second sweep backward)
    seed     : seed of the random order (drawn anew each step from (seed, step))
    eta2     : eta^2 / h^2, the clipping constant of (2.16)
    sweep_dt : 'split' (each sweep advances dt/sweeps, as the paper says) or
               'full' (each sweep advances dt: a hypothesis for Table I, B)
    fast     : use the compiled sweep when available
    threads  : threads of the colour-group sweep (order 'colour'); the result
               does not depend on it
    kernel   : 'paper' (W and the eta clipping of (2.16) in (3.3)) or 'double_hump' (``s_coefficients``)
    reconstruction : 'none' (the paper) or 'limited': the pair's relative velocity at its midpoint
               (``reconstruction``, after Price & Laibe 2020)
    law      : 'constant' (K) or 'quadratic', (2.14): K_aj = rho_g theta_d cd |v_a - v_j| / grain_radius,
               rho_g = rhohat_a / theta_a of the gas particle, theta_d = theta_j of the dust particle
    K        : a number, or with several dust species a tuple of one K per species (beyond the paper: its
               section 9's "a fluid for each type of dust"); the pair (a, j) takes the K of j's species
    species_order : with several species, the order in which a sweep visits them: 'interleaved' (the pairs
               in ``order``, every species mixed as it gives them), 'ascending' (every pair of species 1
               first, then species 2, ..., each in ``order``) or 'descending'
    """

    K: float | tuple
    scheme: str = "two_stage"
    sweeps: int = 2
    order: str = "gas_major"
    seed: int = 0
    eta2: float = 0.001
    sweep_dt: str = "split"
    fast: bool = True
    threads: int = 1
    kernel: str = "paper"
    reconstruction: str = "none"
    law: str = "constant"
    cd: float = 1.0
    grain_radius: float = 1.0
    species_order: str = "interleaved"

    @property
    def active(self) -> bool:
        """Whether the drag acts at all: a constant K of 0 does nothing; the law (2.14) always acts."""
        return not (all(k == 0.0 for k in np.atleast_1d(self.K)) and self.law == "constant")


SPECIES_ORDERS = ("interleaved", "ascending", "descending")


def species_ordered(pairs: PairList, species: np.ndarray, species_order: str) -> PairList:
    """The pairs grouped by the species of their dust particle (``DragModel.species_order``): 'ascending'
    species 1 first, 'descending' the last first, each species' pairs in their given order (a stable
    sort); 'interleaved' leaves them as they are."""
    if species_order == "interleaved":
        return pairs
    if species_order not in SPECIES_ORDERS:
        raise ValueError(f"drag: unknown species order {species_order!r}; expected one of {SPECIES_ORDERS}")
    key = species[pairs.j]
    return pairs.take(np.argsort(key if species_order == "ascending" else -key, kind="stable"))


def pair_K(K, pairs: PairList, species: np.ndarray | None):
    """K_aj of every pair: ``K`` itself (one species), or the K of the dust particle's species (``K`` one
    value per species, ``species`` [n_dust] the species index of every dust particle)."""
    if species is None:
        if np.ndim(K):
            raise ValueError("drag: one K per species needs the species of the dust particles")
        return K
    return np.asarray(K, dtype=float)[species[pairs.j]]


def s_coefficients(pairs: PairList, K: np.ndarray | float, rhohat_g: np.ndarray,
                   rhohat_d: np.ndarray, h: float, dim: int, eta2_factor: float,
                   fast: bool = True, kernel_name: str = "paper", out: np.ndarray | None = None) -> np.ndarray:
    """s_aj of eq. (3.3) for every gas-dust pair; eta^2 = eta2_factor h^2 (2.16).

    ``kernel_name = "double_hump"`` replaces W_aj / (r_aj^2 + eta^2) by
    D_aj / r_aj^2 with the drag kernel D of ``kernel.double_hump`` (Laibe &
    Price 2012a): s_aj = s K D_aj / (rhohat_a rhohat_j r_aj^2), finite at
    r = 0, no eta (eta2_factor is ignored); with ``fast`` its D / r^2 in one compiled pass
    (``kernel.double_hump_over_r2``), the same bits as its numpy expression, the oracle.

    ``K`` is a constant or one value per pair.  ``fast`` evaluates it in one
    compiled pass when numba is present (the same M4 spline as ``kernel.W``,
    equal to the numpy expression to round-off), and without numba by
    ``_s_vectorised``, the same operations in numpy, so the same bits on
    both paths; the numpy expression of ``kernel.W`` is the oracle of both.
    A pair with r^2 + eta^2 = 0 (coincident particles and eta2 = 0)
    gets s = inf (nan if K = 0) on both paths, never an exception: the callers refuse it
    (``runner.check_setup`` before a run, ``Model.implicit_drag`` during one).
    ``out``: an array of len(pairs) to write the result into (a model passes
    reused storage, see ``storage``).
    """
    if kernel_name == "double_hump":
        s = dim * K * kernel.double_hump_over_r2(pairs.r, h, dim, fast=fast) / (rhohat_g[pairs.i] * rhohat_d[pairs.j])
        return s if out is None else _into(out, s)
    eta2 = eta2_factor * h * h
    if fast and np.ndim(K) == 0 and pairs.r.size:
        out = np.empty(pairs.r.size) if out is None else out
        (_s_compiled if HAVE_NUMBA else _s_vectorised)(
            pairs.r, pairs.i, pairs.j, float(K), np.ascontiguousarray(rhohat_g, dtype=float),
            np.ascontiguousarray(rhohat_d, dtype=float), float(h), int(dim), kernel.SIGMA[dim], float(eta2), out)
        return out
    Wp = kernel.W(pairs.r, h, dim, fast=fast)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = dim * K * Wp / (rhohat_g[pairs.i] * rhohat_d[pairs.j] * (pairs.r**2 + eta2))
    return s if out is None else _into(out, s)


def _s_vectorised(r, i, j, K, rhohat_g, rhohat_d, h, dim, sigma, eta2, out):
    """``_s_compiled`` in numpy, the fast path without numba: the same operations in the same order,
    h^dim by repeated products as numba takes an integer power, q^3 as q q q (numpy's q**3 calls pow),
    so that both paths give the same bits."""
    hd = h
    for _ in range(dim - 1):
        hd = hd * h
    q = r / h
    u = 2.0 - q
    f = np.where(q < 1.0, 1.0 - 1.5 * (q * q) + 0.75 * (q * q * q), np.where(q < 2.0, 0.25 * (u * u * u), 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        np.divide((dim * K) * ((sigma / hd) * f), rhohat_g[i] * rhohat_d[j] * (r * r + eta2), out=out)


def _into(out: np.ndarray, values: np.ndarray) -> np.ndarray:
    out[...] = values
    return out


def coefficients(params: DragModel, pairs: PairList, gas, dust, h: float, dim: int,
                 out: np.ndarray | None = None, species: np.ndarray | None = None) -> np.ndarray:
    """s_aj = s K_aj W_aj / (rhohat_a rhohat_j (r_aj^2 + eta^2)), Monaghan (1997), eq. (3.3), for the pairs.

    The one source of the drag coefficients: the runs (``Model.drag_coefficients``) and every
    analysis of the drag system (frozen matrices, amplification factors, linearised operators,
    the benchmark) take them from here, so that they all see the case's ``params.kernel`` (W with
    eta^2 = ``params.eta2`` h^2 of (2.16), or the double hump), ``params.law`` and ``params.fast``.

    K_aj is ``params.K`` for the constant law; for the law (2.14),
    K_aj = rho_g theta_d C_D |v_a - v_j| / r_d, it is taken at |v_a - v_j| = 1,
    K_aj = (rhohat_a / theta_a) theta_j cd / grain_radius (rho_g of the gas particle, theta_d of the
    dust particle), and the sweeps and ``drag_acceleration`` multiply by the relative speed.
    ``gas``, ``dust``: ``state.Phase`` (their ``rhohat`` and ``theta`` [n]); ``out``: storage of
    len(pairs) for the result (``s_coefficients``).  ``species``: with several dust species, the species
    index of every dust particle [n_dust], and ``params.K`` one K per species (``pair_K``).
    """
    quadratic = params.law == "quadratic"
    s = s_coefficients(pairs, 1.0 if quadratic else pair_K(params.K, pairs, species), gas.rhohat, dust.rhohat, h, dim, params.eta2,
                       fast=params.fast, kernel_name=params.kernel, out=out)
    if quadratic:
        s *= (gas.rhohat / gas.theta)[pairs.i] * dust.theta[pairs.j] * (params.cd / params.grain_radius)
    return s


def energy_gain(m_g, m_d, v_g0, v_d0, v_g1, v_d1) -> float:
    """E1/E0 - 1 of the kinetic energy over a drag update, which drag must not make positive.

    Every velocity is divided by the largest initial velocity component
    before it is squared, so the gain is the same at any velocity scale
    (1e-155 or 1e150) and nothing underflows or overflows.  From rest
    (E0 = 0) drag can create no motion: the gain is inf if anything moves
    afterwards, else 0.
    """
    arrays = [np.ascontiguousarray(a, dtype=float) for a in (m_g, m_d, v_g0, v_d0, v_g1, v_d1)]
    with np.errstate(all="ignore"):
        if HAVE_NUMBA:  # compiled, without arrays as long as v (this runs every step)
            scale, e0, e1 = _energies(*arrays)
        else:  # the same sums in numpy, in the same order: the same bits
            scale, e0, e1 = _energies_vectorised(*arrays)
        if scale == 0.0:
            moved = np.any(v_g1 != 0.0) or np.any(v_d1 != 0.0)
            return float("inf") if moved else 0.0
        gain = np.float64(e1) / np.float64(e0) - 1.0  # (numpy floats: a nan or 0/0 gives inf below, no exception)
    return float(gain) if np.isfinite(gain) else float("inf")


def _scaled_energy(m, v, scale) -> float:
    """sum_i m_i |v_i / scale|^2 as ``_scaled_energies`` adds it, row by row and axis by axis (a cumulative
    sum, not numpy's pairwise sum), times 1/scale where that is finite: the same bits as the compiled loop."""
    inv = 1.0 / scale
    w = v / scale if not inv < np.inf else v * inv
    terms = (m[:, None] * (w * w)).reshape(-1)
    return float(np.cumsum(terms)[-1]) if terms.size else 0.0


def _energies_vectorised(m_g, m_d, v_g0, v_d0, v_g1, v_d1):
    """``_energies`` in numpy, the path without numba: (scale, E0, E1), the same bits."""
    scale = max(float(np.abs(v_g0).max(initial=0.0)), float(np.abs(v_d0).max(initial=0.0)))
    if scale == 0.0 or scale != scale:
        return scale, 0.0, 0.0
    return (scale, _scaled_energy(m_g, v_g0, scale) + _scaled_energy(m_d, v_d0, scale),
            _scaled_energy(m_g, v_g1, scale) + _scaled_energy(m_d, v_d1, scale))


def drag_acceleration(pairs: PairList, s: np.ndarray, m_g: np.ndarray, m_d: np.ndarray,
                      v_g: np.ndarray, v_d: np.ndarray, chi: np.ndarray | None = None,
                      law: str = "constant") -> tuple[np.ndarray, np.ndarray]:
    """Explicit drag accelerations (2.17): the drag terms D_a of (2.18), D_j of (2.19).

    ``chi``: the reconstruction offsets (the pair's relative velocity is x - chi); ``law =
    quadratic``: s holds s_aj at K = rho_g theta_d C_D / r_d and is multiplied by |v_a - v_j| (2.14).
    """
    dv = v_g[pairs.i] - v_d[pairs.j]
    x = np.einsum("pd,pd->p", dv, pairs.dx)
    if chi is not None:
        x = x - chi
    if law == "quadratic":
        s = s * np.sqrt(np.einsum("pd,pd->p", dv, dv))
    f = (s * x)[:, None] * pairs.dx
    a_g = np.zeros_like(v_g)
    a_d = np.zeros_like(v_d)
    np.add.at(a_g, pairs.i, -m_d[pairs.j, None] * f)
    np.add.at(a_d, pairs.j, m_g[pairs.i, None] * f)
    return a_g, a_d


def drag_matrix(pairs: PairList, s: np.ndarray, m_g: np.ndarray, m_d: np.ndarray) -> "scipy.sparse.csr_matrix":
    """The matrix A with dv/dt = -A v for v = [v_g; v_d] flattened, [n*dim, n*dim].

    Built from (3.1)/(3.2): each pair adds m s r r^T blocks.  A = M^-1 L with
    L symmetric positive semi-definite, so its eigenvalues are real and >= 0.
    """
    import scipy.sparse as sp  # (on first use: scipy.sparse is a third of a second to import)

    ng, dim = m_g.size, pairs.dx.shape[1]
    n = (ng + m_d.size) * dim
    a = pairs.i
    j = pairs.j + ng
    rows, cols, vals = [], [], []
    for d1 in range(dim):
        for d2 in range(dim):
            rr = s * pairs.dx[:, d1] * pairs.dx[:, d2]
            ra, rj = a * dim + d1, j * dim + d1
            ca, cj = a * dim + d2, j * dim + d2
            wa = m_d[pairs.j] * rr  # acting on gas a
            wj = m_g[pairs.i] * rr  # acting on dust j
            rows += [ra, ra, rj, rj]
            cols += [ca, cj, cj, ca]
            vals += [wa, -wa, wj, -wj]
    A = sp.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))
    return A.tocsr()


def _stack(v_g, v_d):
    return np.concatenate([v_g, v_d]).ravel()


def _unstack(v, ng, dim):
    v = v.reshape(-1, dim)
    return v[:ng].copy(), v[ng:].copy()


def explicit_substeps(pairs, s, m_g, m_d, v_g, v_d, dt, n, chi=None, law="constant"):
    """Forward Euler on (3.1)/(3.2), n substeps of dt/n at fixed positions (``drag_acceleration``)."""
    for _ in range(n):
        a_g, a_d = drag_acceleration(pairs, s, m_g, m_d, v_g, v_d, chi, law)
        v_g = v_g + (dt / n) * a_g
        v_d = v_d + (dt / n) * a_d
    return v_g, v_d


def exact_be_substeps(pairs, s, m_g, m_d, v_g, v_d, dt, n):
    """The coupled backward Euler (3.3)/(3.4), (I + dt/n A) v1 = v0, n times, by sparse LU."""
    import scipy.sparse as sp
    import scipy.sparse.linalg as spla

    ng, dim = v_g.shape
    A = drag_matrix(pairs, s, m_g, m_d)
    lu = spla.splu((sp.identity(A.shape[0], format="csc") + (dt / n) * A).tocsc())
    v = _stack(v_g, v_d)
    for _ in range(n):
        v = lu.solve(v)
    return _unstack(v, ng, dim)


DENSE_EXACT_MAX = 3000  # unknowns up to which exp(-A dt) is taken by a symmetric eigendecomposition
EXPM_NORM_MAX = 1e3     # ||A t||_1 up to which expm_multiply is used beyond DENSE_EXACT_MAX unknowns


class TooCostly(ValueError):
    """An exact solution whose cost would be unbounded (expm_multiply far into the stiff range)."""


def exact_seconds(unknowns: int, nnz: int, norm: float = EXPM_NORM_MAX) -> float:
    """Estimated seconds of one exact solution exp(-A t) v (``runner.estimate_seconds``).

    Measured on the development machine: the dense eigendecomposition costs
    1.3e-10 k^3 s for k unknowns (numpy eigh: 3.4 s at k = 3000, 0.12 s at
    1000); expm_multiply about 6 ||A t||_1 + 60 sparse products of 5e-9 s per
    nonzero of A (bounded by EXPM_NORM_MAX).
    """
    if unknowns <= DENSE_EXACT_MAX:
        return 1.3e-10 * unknowns**3
    return (6.0 * min(norm, EXPM_NORM_MAX) + 60.0) * 5e-9 * nnz


def exact_bytes(unknowns: int, entries: int, n_times: int = 1) -> float:
    """Estimated peak bytes of one exact solution exp(-A t) v at ``n_times`` times (``memory``).

    Measured on the development machine: the dense path holds about 6 copies of a k x k matrix
    (A, B, its symmetric part, the modes; 4.2 measured at k = 3000, rounded up to 7); expm_multiply
    about 110 bytes per stored entry of A (its assembly from 4 dim^2 triplets per pair, the CSR
    matrix, the scaled and shifted copies expm_multiply makes; 107 measured in 3D, 126 in 2D),
    and both the [n_times, k] trajectory.
    """
    trajectory = 32.0 * unknowns * n_times
    if unknowns <= DENSE_EXACT_MAX:
        return 56.0 * unknowns**2 + trajectory
    return 110.0 * entries + trajectory


# The sparse LU of exact_be, (I + dt/n A) by scipy's splu, per dimension: (k0, stored entries of L + U at k0,
# their growth exponent, seconds of one factorization at k0, its growth exponent), fitted to k = 1296..10368
# unknowns in 3D, 1600..14400 in 2D, 4000..40000 in 1D (a 3D dustybox of 10368 unknowns: 36 million entries,
# 125 s).  The fill grows faster than k in 2D and 3D, so a step costs far more than the solves.
LU_FIT = {1: (40000, 321684, 1.0, 0.38, 1.0), 2: (1600, 670949, 1.5, 0.29, 1.8), 3: (1296, 977190, 1.73, 0.59, 2.6)}


def lu_entries(unknowns: int, dim: int) -> float:
    """Estimated stored entries of the sparse LU factors of exact_be's matrix (``LU_FIT``)."""
    k0, entries, p, _, _ = LU_FIT[dim]
    return entries * (unknowns / k0) ** p


def lu_seconds(unknowns: int, dim: int) -> float:
    """Estimated seconds of one sparse LU factorization of exact_be's matrix (``LU_FIT``)."""
    k0, _, _, seconds, q = LU_FIT[dim]
    return seconds * (unknowns / k0) ** q


def lu_bytes(unknowns: int, dim: int, entries: int) -> float:
    """Estimated peak bytes of exact_be's factorization: the LU factors (12 bytes an entry) and A (``exact_bytes``)."""
    return 12.0 * lu_entries(unknowns, dim) + 110.0 * entries


def matrix_entries(n_pairs: int, dim: int, n_particles: int) -> int:
    """The entries ``drag_matrix`` stores, at most: 2 dim^2 per pair and a dim x dim diagonal block per particle."""
    return (2 * n_pairs + n_particles) * dim * dim


def expm_cost(A, t: float) -> float:
    """||A t||_1, which sets the cost of expm_multiply: about 6 ||A t||_1 + 60 products with A."""
    return float(abs(A).sum(axis=0).max() * t) if A.shape[0] else 0.0


NORM_CHUNK = 1 << 18  # pairs per pass of drag_matrix_norm1: its temporaries stay a few MB at any size


def drag_matrix_norm1(pairs: PairList, s: np.ndarray, m_g: np.ndarray, m_d: np.ndarray) -> float:
    """||A||_1 of ``drag_matrix`` (its largest column sum of |A|) from the pairs, without forming A.

    A column (a, e) of gas particle a holds its diagonal block G_a = sum_j m_j s_aj r_aj r_aj^T
    (summed over a's pairs) and, for each pair, the entries -m_a s_aj r_d r_e of the rows (j, d), so
        colsum(a, e) = sum_d |G_a[d, e]| + m_a sum_j s_aj |r_e| sum_d |r_d|,
    and likewise for a dust column with m_a and m_j exchanged (s_aj >= 0, each pair listed once).
    Memory O(n dim^2), the pairs taken NORM_CHUNK at a time, where A takes O(n_pairs dim^2): the cost
    checks run before A is built (``runner.check_setup``, the scenes' ``frozen_velocities``).  Equal
    to ``expm_cost(A, 1)`` to round-off (the sums are taken in another order).
    """
    ng, nd, dim = m_g.size, m_d.size, pairs.dx.shape[1]
    block_g, block_d = np.zeros((dim, dim, ng)), np.zeros((dim, dim, nd))  # G_a[d, e], D_j[d, e]
    off_g, off_d = np.zeros((dim, ng)), np.zeros((dim, nd))  # sum_j s |r_e| sum_d |r_d| (times m_a, m_j below)
    for lo in range(0, len(pairs), NORM_CHUNK):
        sl = slice(lo, lo + NORM_CHUNK)
        i, j, r, sp = pairs.i[sl], pairs.j[sl], pairs.dx[sl], s[sl]
        spread = sp * np.abs(r).sum(axis=1)
        wg, wd = m_d[j] * sp, m_g[i] * sp
        for e in range(dim):
            off = spread * np.abs(r[:, e])
            off_g[e] += np.bincount(i, weights=off, minlength=ng)
            off_d[e] += np.bincount(j, weights=off, minlength=nd)
            for d in range(dim):
                rr = r[:, d] * r[:, e]
                block_g[d, e] += np.bincount(i, weights=wg * rr, minlength=ng)
                block_d[d, e] += np.bincount(j, weights=wd * rr, minlength=nd)
    col_g = np.abs(block_g).sum(axis=0) + m_g * off_g  # [dim, ng]: column (a, e)
    col_d = np.abs(block_d).sum(axis=0) + m_d * off_d
    return max(float(col_g.max(initial=0.0)), float(col_d.max(initial=0.0)))


def check_expm_norm(norm: float, unknowns: int, what: str = "expm_multiply") -> None:
    """Raise TooCostly when ||A t||_1 = ``norm`` would make expm_multiply take more than EXPM_NORM_MAX-worth of
    products (``norm`` from ``expm_cost``, or ``drag_matrix_norm1`` times t before A is built)."""
    if not norm <= EXPM_NORM_MAX:
        raise TooCostly(f"{what}: ||A t||_1 = {norm:.3g} exceeds {EXPM_NORM_MAX:g} for {unknowns} unknowns "
                        f"(more than {DENSE_EXACT_MAX} unknowns, where the dense eigendecomposition is not used); "
                        "its cost grows with ||A t||_1")


def check_expm_cost(A, t: float, what: str = "expm_multiply") -> None:
    """Raise TooCostly when expm_multiply of -A t would take more than EXPM_NORM_MAX-worth of products."""
    check_expm_norm(expm_cost(A, t), A.shape[0], what)


@dataclass(frozen=True)
class FrozenModes:
    """The modes of A = M^-1 L (``drag_matrix``), L symmetric positive semi-definite, M = diag(mass).

    B = M^(1/2) A M^(-1/2) is symmetric, B = V Lambda V^T, so the M-orthonormal modes are
    Phi = M^(-1/2) V and exp(-A t) = Phi exp(-Lambda t) Phi^T M: exact at any stiffness, for the cost
    of one dense eigendecomposition, about (n dim)^3.

    lam [k] the eigenvalues (>= 0; the conserved ones, the centre-of-mass velocity of each connected
    group of pairs, exactly 0), phi [k, k] the modes (columns), mass [k].
    """

    lam: np.ndarray
    phi: np.ndarray
    mass: np.ndarray

    @classmethod
    def of(cls, A, mass: np.ndarray) -> "FrozenModes":
        root_m = np.sqrt(mass)
        dense = A.toarray() if hasattr(A, "toarray") else np.asarray(A)
        B = (root_m[:, None] * dense) / root_m[None, :]
        lam, V = np.linalg.eigh(0.5 * (B + B.T))
        # The eigenvalues carry round-off of about k eps max(lam): below that a mode is a conserved one,
        # and is kept exactly, at any K.
        floor = lam.size * np.finfo(float).eps * float(np.abs(lam).max(initial=0.0))
        return cls(np.where(lam > floor, lam, 0.0), V / root_m[:, None], np.asarray(mass, dtype=float))

    def modal(self, v: np.ndarray) -> np.ndarray:
        """Mode amplitudes c = Phi^T M v."""
        return self.phi.T @ (self.mass * v)

    def evolve(self, v0: np.ndarray, times) -> np.ndarray:
        """exp(-A t) v0 for each t of ``times``: [n_t, k] (exp(-inf) = 0 where lam t overflows)."""
        c0 = self.modal(np.asarray(v0, dtype=float))
        t = np.atleast_1d(np.asarray(times, dtype=float))
        with np.errstate(over="ignore", under="ignore"):
            return (np.exp(-np.outer(t, self.lam)) * c0) @ self.phi.T


def frozen_trajectory(A, mass, v0, times, what: str = "the frozen exact solution", method: str = "auto"):
    """exp(-A t) v0 for each of ``times``: [n_t, n]; ``mass`` is the diagonal of M in A = M^-1 L.

    The one implementation of the exact solution of the frozen linear SPH drag system dv/dt = -A v
    (the ``exact`` drag scheme, the scenes' exact solutions and the studies' references all call it).
    The method is chosen by size (``method = "auto"``), so the cost is bounded at any stiffness: up to
    ``DENSE_EXACT_MAX`` unknowns one symmetric eigendecomposition (:class:`FrozenModes`) serves
    every time, exact whatever K t; larger systems march through the sorted times by expm_multiply,
    refused with ``TooCostly`` when ||A t_max||_1 exceeds ``EXPM_NORM_MAX``.
    ``method = "expm_multiply"`` takes that path at any size (an independent evaluation, for tests).
    """
    times = np.asarray(times, dtype=float)
    v0 = np.asarray(v0, dtype=float)
    if method == "auto" and A.shape[0] <= DENSE_EXACT_MAX:
        return FrozenModes.of(A, mass).evolve(v0, times)
    if A.shape[0] > DENSE_EXACT_MAX:
        check_expm_cost(A, float(times.max(initial=0.0)), what)
    import scipy.sparse.linalg as spla

    out = np.empty((times.size, v0.size))
    v, now = v0, 0.0
    for k in np.argsort(times, kind="stable"):
        if times[k] != now:
            v, now = spla.expm_multiply(-(times[k] - now) * A, v), times[k]
        out[k] = v
    return out


def frozen_exact(A, v0, t):
    """exp(-A t) v0 at one time by expm_multiply (``frozen_trajectory``'s independent path)."""
    return frozen_trajectory(A, None, v0, [float(t)], method="expm_multiply")[0]


def exact_frozen(pairs, s, m_g, m_d, v_g, v_d, dt):
    """The exact solution exp(-A dt) v0 of the drag system frozen over the step (a reference).

    By ``frozen_trajectory``: up to DENSE_EXACT_MAX unknowns by a symmetric
    eigendecomposition, exact and cheap for small systems at any stiffness;
    larger systems by scipy's expm_multiply, whose cost grows with ||A dt||_1,
    refused with TooCostly beyond EXPM_NORM_MAX (``runner.check_setup``
    refuses such a case before it runs).
    """
    ng, dim = v_g.shape
    A = drag_matrix(pairs, s, m_g, m_d)
    mass = np.repeat(np.concatenate([m_g, m_d]), dim)
    return _unstack(frozen_trajectory(A, mass, _stack(v_g, v_d), [dt], what="drag.scheme exact")[0], ng, dim)


def _two_stage_kick(x0: float, beta: float) -> float:
    """The two-stage pair update (4.7)-(4.10) as one kick, divided by Delta s_aj.

    Solving (4.7)/(4.8) for xt = x0 (1 - 0.4 b')/(1 + 0.6 b') and (4.9)/(4.10)
    for x1 = (1.4 xt - 0.4 x0)/(1 + 0.6 b') gives
        v1_a = v0_a - Delta m_j s_aj (1.4 y + 0.6 x1) r_aj,  y = 0.6 xt + 0.4 x0,
    and likewise for j.  Notes: y is computed as x0/(1 + 0.6 b'), which it
    equals exactly; the literal 0.6 xt + 0.4 x0 cancels catastrophically when
    b' is large and loses the centre-of-mass limit (3.10) to round-off.
    """
    q = 1.0 / (1.0 + 0.6 * beta)
    xt = x0 * (1.0 - 0.4 * beta) * q
    return 1.4 * x0 * q + 0.6 * (1.4 * xt - 0.4 * x0) * q


def exponential_factor(beta: float) -> float:
    """(1 - exp(-beta)) / beta (1 at beta = 0): the exact pair update as a kick.

    One isolated pair under (3.1)/(3.2) has dx/dt = -M s r^2 x, so x1 = x0 exp(-beta), beta = h M s r^2,
    and v_a -= h m_j s x0 phi(beta) r, v_j += h m_a s x0 phi(beta) r, phi = (1 - exp(-beta)) / beta
    (finite at beta = 0, unlike (x0 - x1) / (M r^2) for coincident particles).
    """
    return -math.expm1(-beta) / beta if beta > 0.0 else 1.0


MAX_NEWTON = 200  # iterations of quadratic_relative; monotone Newton stops on its own long before


def quadratic_relative(x0: float, r2: float, w2: float, c: float) -> float:
    """x1 with x1 (1 + c sqrt(x1^2 / r2 + w2)) = x0: the backward-Euler pair update of the law (2.14).

    x = dv . r (dv = v_a - v_j), w2 = |dv|^2 - x^2 / r2 the squared relative speed across r (which
    the pair update does not change), c = h M s r^2 with s = s_aj at K = rho_g theta_d C_D / r_d, so
    that beta = c |dv1| is backward Euler's (3.7) with K taken at the new relative speed.  The root
    has the sign of x0 and |x1| <= |x0|.  With w2 = 0 (always in 1D) it is the quadratic
    x1 + (c / r) x1 |x1| = x0: |x1| = 2 |x0| / (1 + sqrt(1 + 4 c |x0| / r)).  Otherwise Newton on
    f(y) = y (1 + c sqrt(y^2/r2 + w2)) - |x0|, convex and increasing for y >= 0, from that value
    (an upper bound of the root, since w2 > 0 only makes f larger): the iterates decrease
    monotonically to the root, and the loop stops when they stop decreasing (round-off).
    One pure function for the Python loop and, compiled, for the sweeps.
    """
    X = abs(x0)
    if X == 0.0 or c == 0.0:
        return x0
    y = 2.0 * X / (1.0 + math.sqrt(1.0 + 4.0 * c * X / math.sqrt(r2)))
    if w2 > 0.0:
        for _ in range(MAX_NEWTON):
            q = math.sqrt(y * y / r2 + w2)
            f = y * (1.0 + c * q) - X
            fp = 1.0 + c * q + c * y * y / (r2 * q)
            y_new = y - f / fp
            if not y_new < y:  # no further decrease: the root to round-off
                break
            y = y_new
    return math.copysign(y, x0)


def pairwise_sweeps_python(i, j, dx, s, m_g, m_d, v_g, v_d, dt, n, scheme, chi=None, alternate=False):
    """n Gauss-Seidel sweeps of (3.7)-(3.9), (4.7)-(4.10), the exact pair update or the law (2.14)
    in the given pair order (every second sweep backward when ``alternate``); the pair's relative
    velocity is x0 - chi_p with reconstruction offsets ``chi``.

    The plain loop, on Python floats: the oracle for the compiled path, and the path without numba.
    Each pair's arithmetic is that of the compiled sweeps, the dot products summed in axis order
    (in 2D and 3D from 0.0, as ``_pair_update`` does), so the two agree bit for bit.  Returns new arrays.
    """
    v_g = np.array(v_g, dtype=float)
    v_d = np.array(v_d, dtype=float)
    dim = v_g.shape[1] if v_g.ndim == 2 else 1
    vg, vd = v_g.reshape(-1, dim).tolist(), v_d.reshape(-1, dim).tolist()  # rows of Python floats, updated in place
    I, J, S = np.asarray(i).tolist(), np.asarray(j).tolist(), np.asarray(s, dtype=float).tolist()
    R = np.asarray(dx, dtype=float).reshape(-1, dim).tolist()
    MG, MD = np.asarray(m_g, dtype=float).tolist(), np.asarray(m_d, dtype=float).tolist()
    C = None if chi is None else np.asarray(chi, dtype=float).tolist()
    axes = range(dim)
    h = dt / n
    D = 0.5 * h
    for sweep in range(n):
        for p in (range(len(I) - 1, -1, -1) if alternate and sweep % 2 else range(len(I))):
            ga, db, r, sp = vg[I[p]], vd[J[p]], R[p], S[p]
            ma, mj = MG[I[p]], MD[J[p]]
            if dim == 1 and scheme != QUADRATIC_BE:  # the compiled 1D loop: one product, no sum
                x0 = (ga[0] - db[0]) * r[0]
                r2 = r[0] * r[0]
            else:
                x0 = r2 = vv = 0.0
                for d in axes:
                    dvd = ga[d] - db[d]
                    x0 += dvd * r[d]
                    r2 += r[d] * r[d]
                    vv += dvd * dvd
            if scheme == QUADRATIC_BE:  # backward Euler with the law (2.14), see quadratic_relative
                if not r2 > 0.0:
                    continue
                w2 = max(vv - x0 * x0 / r2, 0.0) if dim > 1 else 0.0  # the transverse relative speed
                if C is not None:
                    x0 = x0 - C[p]
                x1 = quadratic_relative(x0, r2, w2, h * (ma + mj) * sp * r2)
                kick = h * sp * math.sqrt(x1 * x1 / r2 + w2) * x1
                ca, cj = mj * kick, ma * kick
            else:
                if C is not None:
                    x0 = x0 - C[p]
                if scheme == 0:  # backward Euler (3.7)-(3.9)
                    x1 = x0 / (1.0 + h * (ma + mj) * sp * r2)
                    ca, cj = h * mj * sp * x1, h * ma * sp * x1
                elif scheme == 1:  # two-stage (4.7)-(4.10) with Delta = h/2, see _two_stage_kick
                    kick = D * sp * _two_stage_kick(x0, D * (ma + mj) * sp * r2)
                    ca, cj = mj * kick, ma * kick
                else:  # the exact pair update, see exponential_factor
                    kick = h * sp * exponential_factor(h * (ma + mj) * sp * r2) * x0
                    ca, cj = mj * kick, ma * kick
            for d in axes:
                ga[d] -= ca * r[d]
                db[d] += cj * r[d]
    return np.array(vg, dtype=float).reshape(v_g.shape), np.array(vd, dtype=float).reshape(v_d.shape)


if HAVE_NUMBA:

    @numba.njit(cache=True, error_model="numpy")  # x/0 is inf as in numpy, never a ZeroDivisionError
    def _s_compiled(r, i, j, K, rhohat_g, rhohat_d, h, dim, sigma, eta2, out):  # pragma: no cover - compiled
        """(3.3) pair by pair, with W = sigma h^-dim f(r/h) the M4 spline of ``kernel``.

        Both branches of f are evaluated and one selected (no jumps, so the loop vectorises).
        """
        norm = sigma / h**dim
        c0 = dim * K
        for p in range(r.size):
            out[p] = _s_pair(r[p], rhohat_g[i[p]], rhohat_d[j[p]], c0, norm, h, eta2)

    @numba.njit(cache=True, error_model="numpy", inline="always")
    def _s_pair(r, rg, rd, c0, norm, h, eta2):  # pragma: no cover - compiled
        """s_aj of (3.3) of one pair at distance r: c0 = dim K, norm = sigma h^-dim (``_s_compiled``)."""
        q = r / h
        u = 2.0 - q
        inner = 1.0 - 1.5 * (q * q) + 0.75 * (q * q * q)
        outer = 0.25 * (u * u * u)
        f = inner if q < 1.0 else (outer if q < 2.0 else 0.0)
        return c0 * (norm * f) / (rg * rd * (r * r + eta2))

    @numba.njit(cache=True, inline="always")
    def _gap(u, w, L, periodic):  # pragma: no cover - compiled
        """u - w, to the minimum image on a periodic box: a component of ``pairs._separation``."""
        e = u - w
        if periodic:
            e = _minimum_image(e, L)
        return e

    @numba.njit(cache=True, error_model="numpy")
    def _s_rows_compiled(rows, partner, by_first, x_g, x_d, L, periodic, K, rhohat_g, rhohat_d, h, dim, sigma,
                         eta2, out):  # pragma: no cover - compiled
        """``_s_compiled`` for pairs by rows (``pairs.CompactPairs`` of gas x_g and dust x_d), r from the
        positions by the search's arithmetic (``pairs._separation``): the same numbers.  Rows of dust take
        the separation from the dust particle, x_j - x_a: the minimum image of a negated difference is the
        negated image, so its square, r and s_aj (rhohat_a rhohat_j in either order) are the same bits."""
        norm = sigma / h**dim
        c0 = dim * K
        nd = x_g.shape[1]
        L0 = L[0]
        L1 = L[1] if nd > 1 else 1.0
        L2 = L[2] if nd > 2 else 1.0
        if by_first:
            x_row, x_other, rho_row, rho_other = x_g, x_d, rhohat_g, rhohat_d
        else:
            x_row, x_other, rho_row, rho_other = x_d, x_g, rhohat_d, rhohat_g
        for k in range(rows.size - 1):  # (the row's position read once, as in _rows_sweeps_compiled)
            y0 = x_row[k, 0]
            y1 = x_row[k, 1] if nd > 1 else 0.0
            y2 = x_row[k, 2] if nd > 2 else 0.0
            rk = rho_row[k]
            for p in range(rows[k], rows[k + 1]):
                c = partner[p]
                e = _gap(y0, x_other[c, 0], L0, periodic)
                r2 = e * e  # (0.0 + e e: the same number, as _separation adds them)
                if nd > 1:
                    e = _gap(y1, x_other[c, 1], L1, periodic)
                    r2 += e * e
                if nd > 2:
                    e = _gap(y2, x_other[c, 2], L2, periodic)
                    r2 += e * e
                out[p] = _s_pair(np.sqrt(r2), rk, rho_other[c], c0, norm, h, eta2)

    @numba.njit(cache=True)
    def _max_abs(v):  # pragma: no cover - compiled
        """max |v| (0 when empty), nan when v holds a nan, as np.abs(v).max(initial=0.0)."""
        top = 0.0
        for x in v.ravel():
            a = abs(x)
            if a > top:
                top = a
            elif a != a:
                return a
        return top

    @numba.njit(cache=True)
    def _scaled_energies(m, v0, v1, scale):  # pragma: no cover - compiled
        """sum_i m_i |v0_i / scale|^2 and the same of v1, in one pass.

        Times 1/scale where that is finite (a normal scale): within an ulp
        of the quotient, without a division per element.
        """
        inv = 1.0 / scale
        exact = not inv < np.inf  # a subnormal scale: 1/scale overflows, divide
        e0 = 0.0
        e1 = 0.0
        for i in range(v0.shape[0]):
            for d in range(v0.shape[1]):
                if exact:
                    a = v0[i, d] / scale
                    b = v1[i, d] / scale
                else:
                    a = v0[i, d] * inv
                    b = v1[i, d] * inv
                e0 += m[i] * (a * a)
                e1 += m[i] * (b * b)
        return e0, e1

    @numba.njit(cache=True)
    def _energies(m_g, m_d, v_g0, v_d0, v_g1, v_d1):  # pragma: no cover - compiled
        """(scale, E0, E1) of ``energy_gain``: the largest initial |v|, and sum m |v / scale|^2 before, after."""
        scale = max(_max_abs(v_g0), _max_abs(v_d0))
        if scale == 0.0 or scale != scale:
            return scale, 0.0, 0.0
        e0_g, e1_g = _scaled_energies(m_g, v_g0, v_g1, scale)
        e0_d, e1_d = _scaled_energies(m_d, v_d0, v_d1, scale)
        return scale, e0_g + e0_d, e1_g + e1_d

    _exponential_factor = numba.njit(cache=True, inline="always")(exponential_factor)
    _quadratic_relative = numba.njit(cache=True, inline="always")(quadratic_relative)

    @numba.njit(cache=True, inline="always")
    def _pair_coefficients(x0, r2, ma, mj, sp_, h, scheme):  # pragma: no cover - compiled
        """One pair update of the compiled sweeps: v_a -= ca r_aj, v_j += cj r_aj.

        Backward Euler (3.7)-(3.9), the two-stage scheme in the kick form of
        ``_two_stage_kick``, or the exact pair update (``exponential_factor``); the
        products are taken in the Python oracle's order, so both paths agree bit for bit.
        """
        if scheme == 0:
            beta = h * (ma + mj) * sp_ * r2
            x1 = x0 / (1.0 + beta)
            return h * mj * sp_ * x1, h * ma * sp_ * x1
        if scheme == 1:
            D = 0.5 * h
            beta = D * (ma + mj) * sp_ * r2
            q = 1.0 / (1.0 + 0.6 * beta)
            xt = x0 * (1.0 - 0.4 * beta) * q
            kick = D * sp_ * (1.4 * x0 * q + 0.6 * (1.4 * xt - 0.4 * x0) * q)
            return mj * kick, ma * kick
        beta = h * (ma + mj) * sp_ * r2
        kick = h * sp_ * _exponential_factor(beta) * x0
        return mj * kick, ma * kick

    @numba.njit(cache=True, inline="always")
    def _pair_update_1d(p, i, j, dx, s, m_g, m_d, v_g, v_d, h, scheme, offset):  # pragma: no cover - compiled
        """Update pair p in place on flat 1D arrays (|dv| = |x| / |r|: no transverse speed);
        ``offset``: chi_p, or 0.0 (x0 - 0.0 is x0 exactly)."""
        a = i[p]
        b = j[p]
        r = dx[p]
        x0 = (v_g[a] - v_d[b]) * r - offset
        ca, cj = _pair_coefficients(x0, r * r, m_g[a], m_d[b], s[p], h, scheme)
        v_g[a] -= ca * r
        v_d[b] += cj * r

    @numba.njit(cache=True)
    def _sweeps_compiled_1d(i, j, dx, s, m_g, m_d, v_g, v_d, dt, n, scheme, chi, alternate):  # pragma: no cover
        """The loop below for dim = 1 on flat arrays: the same arithmetic in the same order.

        Each of the four loops (forward or backward, with or without offsets) is written out, so
        that no test is made per pair (one made per pair slowed the sweep tenfold).
        """
        h = dt / n
        P = i.size
        for sweep in range(n):
            back = alternate and sweep % 2 == 1
            if chi.size and back:
                for p in range(P - 1, -1, -1):
                    _pair_update_1d(p, i, j, dx, s, m_g, m_d, v_g, v_d, h, scheme, chi[p])
            elif chi.size:
                for p in range(P):
                    _pair_update_1d(p, i, j, dx, s, m_g, m_d, v_g, v_d, h, scheme, chi[p])
            elif back:
                for p in range(P - 1, -1, -1):
                    _pair_update_1d(p, i, j, dx, s, m_g, m_d, v_g, v_d, h, scheme, 0.0)
            else:
                for p in range(P):
                    _pair_update_1d(p, i, j, dx, s, m_g, m_d, v_g, v_d, h, scheme, 0.0)

    @numba.njit(cache=True, inline="always")
    def _pair_update(p, i, j, dx, s, m_g, m_d, v_g, v_d, h, scheme, offset):  # pragma: no cover - compiled
        """Update pair p in place, any dimension: the dot products summed in axis order.

        ``offset``: the reconstruction offset chi_p, or 0.0.
        """
        a = i[p]
        b = j[p]
        x0 = 0.0
        r2 = 0.0
        for d in range(dx.shape[1]):
            x0 += (v_g[a, d] - v_d[b, d]) * dx[p, d]
            r2 += dx[p, d] * dx[p, d]
        ca, cj = _pair_coefficients(x0 - offset, r2, m_g[a], m_d[b], s[p], h, scheme)
        for d in range(dx.shape[1]):
            v_g[a, d] -= ca * dx[p, d]
            v_d[b, d] += cj * dx[p, d]

    @numba.njit(cache=True, inline="always")
    def _quadratic_pair_update(p, i, j, dx, s, m_g, m_d, v_g, v_d, h, offset):  # pragma: no cover - compiled
        """Backward Euler with the law (2.14) for pair p (``quadratic_relative``), any dimension."""
        a = i[p]
        b = j[p]
        x0 = 0.0
        r2 = 0.0
        vv = 0.0
        for d in range(dx.shape[1]):
            dvd = v_g[a, d] - v_d[b, d]
            x0 += dvd * dx[p, d]
            r2 += dx[p, d] * dx[p, d]
            vv += dvd * dvd
        if r2 > 0.0:
            w2 = max(vv - x0 * x0 / r2, 0.0) if dx.shape[1] > 1 else 0.0
            x0 -= offset
            x1 = _quadratic_relative(x0, r2, w2, h * (m_g[a] + m_d[b]) * s[p] * r2)
            kick = h * s[p] * math.sqrt(x1 * x1 / r2 + w2) * x1
            for d in range(dx.shape[1]):
                v_g[a, d] -= m_d[b] * kick * dx[p, d]
                v_d[b, d] += m_g[a] * kick * dx[p, d]

    @numba.njit(cache=True)
    def _quadratic_sweeps_compiled(i, j, dx, s, m_g, m_d, v_g, v_d, dt, n, chi, alternate):  # pragma: no cover
        """n sweeps of ``_quadratic_pair_update``, any dimension (the order and offsets as below)."""
        h = dt / n
        P = i.size
        for sweep in range(n):
            back = alternate and sweep % 2 == 1
            for q in range(P):
                p = P - 1 - q if back else q
                _quadratic_pair_update(p, i, j, dx, s, m_g, m_d, v_g, v_d, h, chi[p] if chi.size else 0.0)

    @numba.njit(cache=True)
    def _sweeps_compiled(i, j, dx, s, m_g, m_d, v_g, v_d, dt, n, scheme, chi, alternate):  # pragma: no cover
        """Any dimension; the four loops written out as in ``_sweeps_compiled_1d``."""
        h = dt / n
        P = i.size
        for sweep in range(n):
            back = alternate and sweep % 2 == 1
            if chi.size and back:
                for p in range(P - 1, -1, -1):
                    _pair_update(p, i, j, dx, s, m_g, m_d, v_g, v_d, h, scheme, chi[p])
            elif chi.size:
                for p in range(P):
                    _pair_update(p, i, j, dx, s, m_g, m_d, v_g, v_d, h, scheme, chi[p])
            elif back:
                for p in range(P - 1, -1, -1):
                    _pair_update(p, i, j, dx, s, m_g, m_d, v_g, v_d, h, scheme, 0.0)
            else:
                for p in range(P):
                    _pair_update(p, i, j, dx, s, m_g, m_d, v_g, v_d, h, scheme, 0.0)


if HAVE_NUMBA:

    @numba.njit(cache=True, inline="always")
    def _rows_pair_update(a, b, p, e0, e1, e2, dim, s, m_g, m_d, v_g, v_d, h, scheme):  # pragma: no cover
        """``_pair_update`` (``_pair_update_1d`` in 1D) of gas a and dust b, pair p, separated by (e0, e1, e2):
        the same arithmetic in the same order."""
        if dim == 1:  # (the 1D sweep's: one product, no sum from 0.0)
            x0 = (v_g[a, 0] - v_d[b, 0]) * e0 - 0.0
            r2 = e0 * e0
        else:
            x0 = 0.0
            x0 += (v_g[a, 0] - v_d[b, 0]) * e0
            x0 += (v_g[a, 1] - v_d[b, 1]) * e1
            r2 = 0.0
            r2 += e0 * e0
            r2 += e1 * e1
            if dim > 2:
                x0 += (v_g[a, 2] - v_d[b, 2]) * e2
                r2 += e2 * e2
            x0 = x0 - 0.0
        ca, cj = _pair_coefficients(x0, r2, m_g[a], m_d[b], s[p], h, scheme)
        v_g[a, 0] -= ca * e0
        v_d[b, 0] += cj * e0
        if dim > 1:
            v_g[a, 1] -= ca * e1
            v_d[b, 1] += cj * e1
        if dim > 2:
            v_g[a, 2] -= ca * e2
            v_d[b, 2] += cj * e2

    @numba.njit(cache=True)
    def _rows_sweeps_compiled(rows, partner, by_first, x_g, x_d, L, periodic, s, m_g, m_d, v_g, v_d, dt, n, scheme,
                              alternate):  # pragma: no cover - compiled
        """``_sweeps_compiled`` (no offsets) for pairs by rows (``pairs.CompactPairs``): the pairs in the list's
        order (every second sweep backward when ``alternate``), each updated as there.

        The row's position is read once a row, into scalars (the velocity updates could alias it, and it
        would be read again at every pair: 2.5 times the time), and the separation of each pair is written
        out here in both loops (rows of gas, rows of dust): through one more inlined function the sweep
        took 2.5 times as long too (numba 0.68).
        """
        h = dt / n
        nr = rows.size - 1
        dim = x_g.shape[1]
        L0 = L[0]
        L1 = L[1] if dim > 1 else 1.0
        L2 = L[2] if dim > 2 else 1.0
        e1 = 0.0
        e2 = 0.0
        for sweep in range(n):
            back = alternate and sweep % 2 == 1
            for q in range(nr):
                k = nr - 1 - q if back else q
                lo = rows[k]
                hi = rows[k + 1]
                if by_first:  # rows of gas: x_a - x_b = y - x_d[c]
                    y0 = x_g[k, 0]
                    y1 = x_g[k, 1] if dim > 1 else 0.0
                    y2 = x_g[k, 2] if dim > 2 else 0.0
                    for t in range(hi - lo):
                        p = hi - 1 - t if back else lo + t
                        c = partner[p]
                        e0 = _gap(y0, x_d[c, 0], L0, periodic)
                        if dim > 1:
                            e1 = _gap(y1, x_d[c, 1], L1, periodic)
                        if dim > 2:
                            e2 = _gap(y2, x_d[c, 2], L2, periodic)
                        _rows_pair_update(k, c, p, e0, e1, e2, dim, s, m_g, m_d, v_g, v_d, h, scheme)
                else:  # rows of dust: x_a - x_b = x_g[c] - y
                    y0 = x_d[k, 0]
                    y1 = x_d[k, 1] if dim > 1 else 0.0
                    y2 = x_d[k, 2] if dim > 2 else 0.0
                    for t in range(hi - lo):
                        p = hi - 1 - t if back else lo + t
                        c = partner[p]
                        e0 = _gap(x_g[c, 0], y0, L0, periodic)
                        if dim > 1:
                            e1 = _gap(x_g[c, 1], y1, L1, periodic)
                        if dim > 2:
                            e2 = _gap(x_g[c, 2], y2, L2, periodic)
                        _rows_pair_update(c, k, p, e0, e1, e2, dim, s, m_g, m_d, v_g, v_d, h, scheme)


def rows_sweeps(pairs: CompactPairs, x_g, x_d, box: Box | None, s, m_g, m_d, v_g, v_d, dt, n, scheme: str,
                out=None, alternate: bool = False):
    """n Gauss-Seidel sweeps of (3.7)-(3.9), (4.7)-(4.10) or the exact pair update, Monaghan (1997) sections 3
    and 4, over gas-dust pairs by rows (``pairs.CompactPairs`` of x_g, x_d): ``pairwise_sweeps`` (compiled, no
    reconstruction), the separation r_aj of each pair taken from the positions as the search takes it, in
    every sweep, instead of read from a list: the same numbers as ``implicit_drag`` on the list in this order
    (rows of gas: gas_major; of dust: dust_major; ``alternate``: symmetric).  ``scheme``: one of ``PAIRWISE``;
    ``out`` as for ``pairwise_sweeps``.  Needs numba."""
    v_g, v_d = _outputs(v_g, v_d, out)
    dim = v_g.shape[1]
    periodic = box is not None and box.periodic
    L = np.asarray(box.length, dtype=float) if periodic else np.ones(dim)
    _rows_sweeps_compiled(pairs.start, pairs.partner, bool(pairs.by_first), np.ascontiguousarray(x_g, dtype=float),
                          np.ascontiguousarray(x_d, dtype=float), L, periodic, np.ascontiguousarray(s, dtype=float),
                          np.ascontiguousarray(m_g, dtype=float), np.ascontiguousarray(m_d, dtype=float), v_g, v_d,
                          float(dt), int(n), int(PAIRWISE[scheme]), bool(alternate))
    return v_g, v_d


def rows_coefficients(params: DragModel, pairs: CompactPairs, gas, dust, h: float, dim: int, box: Box | None,
                      out: np.ndarray | None = None) -> np.ndarray:
    """s_aj = s K W_aj / (rhohat_a rhohat_j (r_aj^2 + eta^2)), Monaghan (1997), eq. (3.3), for gas-dust pairs by
    rows (``pairs.CompactPairs``), in their order: ``coefficients`` with the paper's kernel and one constant
    K, r_aj from the positions as the search takes it, so the same numbers (``_s_compiled``'s, pair by
    pair).  Needs numba."""
    out = np.empty(len(pairs)) if out is None else out
    periodic = box is not None and box.periodic
    L = np.asarray(box.length, dtype=float) if periodic else np.ones(dim)
    _s_rows_compiled(pairs.start, pairs.partner, bool(pairs.by_first), np.ascontiguousarray(gas.x, dtype=float),
                     np.ascontiguousarray(dust.x, dtype=float), L, periodic, float(params.K),
                     np.ascontiguousarray(gas.rhohat, dtype=float), np.ascontiguousarray(dust.rhohat, dtype=float),
                     float(h), int(dim), kernel.SIGMA[dim], float(params.eta2 * h * h), out)
    return out


def _outputs(v_g, v_d, out):
    """Copies of v_g, v_d to update in place: new arrays, or written into ``out`` = (for v_g, for v_d)."""
    if out is None:
        return np.array(v_g, dtype=float, order="C"), np.array(v_d, dtype=float, order="C")
    np.copyto(out[0], v_g)
    np.copyto(out[1], v_d)
    return out


def pairwise_sweeps(i, j, dx, s, m_g, m_d, v_g, v_d, dt, n, scheme, fast=True, out=None, chi=None,
                    alternate=False):
    """n pairwise sweeps; the compiled loop when numba is present, else the Python loop.

    Both visit the pairs in exactly the given order, so they agree to round-off.
    ``out``: two C-contiguous float arrays shaped like v_g and v_d to hold
    the result (a model passes reused storage); else new arrays.  ``scheme``: a code of
    ``PAIRWISE`` or QUADRATIC_BE; ``chi``: reconstruction offsets [n_pairs] (or None);
    ``alternate``: every second sweep backward (see ``pairwise_sweeps_python``).
    """
    if fast and HAVE_NUMBA:
        extra = (NO_CHI if chi is None else np.ascontiguousarray(chi, dtype=float), bool(alternate))
        v_g, v_d = _outputs(v_g, v_d, out)
        dx = np.ascontiguousarray(dx, dtype=float)
        args = (np.ascontiguousarray(s, dtype=float), np.ascontiguousarray(m_g, dtype=float),
                np.ascontiguousarray(m_d, dtype=float))
        i, j = index_array(i), index_array(j)
        if scheme == QUADRATIC_BE:
            _quadratic_sweeps_compiled(i, j, dx, *args, v_g, v_d, float(dt), int(n), *extra)
        elif dx.shape[1] == 1:  # flat arrays: the inner loop over dimensions costs a third here
            # reshape(-1) of a C-contiguous [n, 1] array is a contiguous view (typed as such by numba)
            _sweeps_compiled_1d(i, j, dx.reshape(-1), *args, v_g.reshape(-1), v_d.reshape(-1), float(dt), int(n),
                                int(scheme), *extra)
        else:
            _sweeps_compiled(i, j, dx, *args, v_g, v_d, float(dt), int(n), int(scheme), *extra)
        return v_g, v_d
    v_g, v_d = pairwise_sweeps_python(i, j, dx, s, m_g, m_d, v_g, v_d, dt, n, scheme, chi, alternate)
    return (v_g, v_d) if out is None else _outputs(v_g, v_d, out)


def implicit_drag(scheme: str, pairs: PairList, s, m_g, m_d, v_g, v_d, dt: float, sweeps: int,
                  fast: bool = True, out=None, chi=None, alternate: bool = False, law: str = "constant"):
    """Advance the velocities by dt under drag alone with the named scheme.

    ``pairs`` must already be in the chosen sweep order.  ``sweeps`` is the
    number of sweeps (pairwise schemes) or substeps (explicit, exact_be), each
    of dt/sweeps.  ``out``: storage for the result of the pairwise schemes
    (see ``pairwise_sweeps``); the others return new arrays.  ``chi``
    (reconstruction offsets), ``alternate`` (the symmetric order) and ``law``
    (``quadratic``: the law (2.14), s at K = rho_g theta_d C_D / r_d) are for the
    pairwise schemes and explicit Euler (``LAW_SCHEMES``); the matrix schemes refuse them.
    """
    if scheme not in LAW_SCHEMES.get(law, ()):
        raise ValueError(f"drag: the {law} law has no scheme {scheme!r}; expected one of {LAW_SCHEMES.get(law)}")
    if chi is not None and scheme in ("exact_be", "exact"):
        raise ValueError(f"drag: {scheme} solves the frozen linear system: no reconstruction")
    if scheme == "explicit":
        return explicit_substeps(pairs, s, m_g, m_d, v_g, v_d, dt, sweeps, chi, law)
    if scheme == "exact_be":
        return exact_be_substeps(pairs, s, m_g, m_d, v_g, v_d, dt, sweeps)
    if scheme == "exact":
        return exact_frozen(pairs, s, m_g, m_d, v_g, v_d, dt)
    code = QUADRATIC_BE if law == "quadratic" else PAIRWISE[scheme]
    return pairwise_sweeps(pairs.i, pairs.j, pairs.dx, s, m_g, m_d, v_g, v_d, dt, sweeps, code, fast=fast, out=out,
                           chi=chi, alternate=alternate)


# -- the sweep in colour groups (pairs in ``colouring.colour_order``), on threads ------------------------

if HAVE_NUMBA:

    @numba.njit(cache=True, parallel=True)
    def _coloured_sweeps_compiled(i, j, dx, s, bounds, m_g, m_d, v_g, v_d, dt, n, scheme):  # pragma: no cover
        """n sweeps, one colour group at a time, the pairs of a group shared among the threads.

        Within a group no particle repeats, so its pair updates are
        independent: any split among threads gives the same numbers, and each
        update is ``_pair_update``, that of the sequential compiled sweep,
        so the result equals that sweep in colour order bit for bit.
        """
        h = dt / n
        for _ in range(n):
            for c in range(bounds.size - 1):
                for p in numba.prange(bounds[c], bounds[c + 1]):
                    _pair_update(p, i, j, dx, s, m_g, m_d, v_g, v_d, h, scheme, 0.0)


def axis_sum(u: np.ndarray, w: np.ndarray) -> np.ndarray:
    """sum_d u[:, d] w[:, d] added in axis order from 0.0: the dot products of ``_pair_update``, bit for bit."""
    out = np.zeros(u.shape[0])
    for d in range(u.shape[1]):
        out += u[:, d] * w[:, d]
    return out


def coloured_sweeps(i, j, dx, s, bounds, m_g, m_d, v_g, v_d, dt, n, scheme):
    """n sweeps of (3.7)-(3.9) (scheme 0), (4.7)-(4.10) (scheme 1) or the exact pair update (scheme 2,
    ``exponential_factor``), one colour group at a time.

    The pairs (i, j, dx, s) must be in colour order with group boundaries
    ``bounds`` (see ``colouring.colour_groups``).  Within a group no particle
    repeats, so the vectorised update of the group is the sequential update
    of its pairs in any order: the result equals
    ``pairwise_sweeps_python`` on the same pair order bit for bit (the factors
    that do not depend on the velocities are formed once, in the loop's own
    association order, and the dot products are summed in axis order, ``axis_sum``,
    so the arithmetic is the same).  Pure numpy.
    Returns new arrays.
    """
    dim = dx.shape[1]
    flat = dim == 1  # 1D: flat arrays, no broadcasting over a length-1 axis
    v_g = np.array(v_g, dtype=float)
    v_d = np.array(v_d, dtype=float)
    vg = v_g[:, 0] if flat else v_g
    vd = v_d[:, 0] if flat else v_d
    h = dt / n
    D = 0.5 * h
    groups = []
    for c in range(bounds.size - 1):  # each group's velocity-independent factors, once for all sweeps
        sl = slice(bounds[c], bounds[c + 1])
        a, b, r, sp = i[sl], j[sl], dx[sl], s[sl]
        ma, mj = m_g[a], m_d[b]
        r2 = r[:, 0] * r[:, 0] if flat else axis_sum(r, r)
        if flat:
            r = r[:, 0]
        if scheme == 0:
            beta = h * (ma + mj) * sp * r2
            groups.append((a, b, r, 1.0 + beta, h * mj * sp, h * ma * sp))
        elif scheme == 2:  # the exact pair update (exponential_factor)
            beta = h * (ma + mj) * sp * r2
            phi = np.array([exponential_factor(b_) for b_ in beta])
            groups.append((a, b, r, h * sp * phi, mj, ma))
        else:
            beta = D * (ma + mj) * sp * r2
            q = 1.0 / (1.0 + 0.6 * beta)
            groups.append((a, b, r, 1.0 - 0.4 * beta, q, D * sp, mj, ma))

    def along(coef, r):  # coef [P] times the separation r: [P] in 1D, [P, dim] otherwise
        return coef * r if flat else coef[:, None] * r

    for _ in range(n):
        for g in groups:
            a, b, r = g[0], g[1], g[2]
            va, vj = vg[a], vd[b]
            x0 = (va - vj) * r if flat else axis_sum(va - vj, r)
            if scheme == 0:
                den, ca, cj = g[3:]
                x1 = x0 / den
                vg[a] = va - along(ca * x1, r)
                vd[b] = vj + along(cj * x1, r)
            elif scheme == 2:
                hsphi, mj, ma = g[3:]
                kick = hsphi * x0
                vg[a] = va - along(mj * kick, r)
                vd[b] = vj + along(ma * kick, r)
            else:  # the kick form of _two_stage_kick
                num, q, Ds, mj, ma = g[3:]
                xt = x0 * num * q
                kick = Ds * (1.4 * x0 * q + 0.6 * (1.4 * xt - 0.4 * x0) * q)
                vg[a] = va - along(mj * kick, r)
                vd[b] = vj + along(ma * kick, r)
    return v_g, v_d


class ThreadChoice:
    """How many threads the colour-group sweep runs on, chosen by its own timings: never slower than one.

    On a loaded machine a threaded sweep can lose to one thread: each colour group ends at a barrier,
    and a thread that another process holds off its core stalls every group (measured: 0.70x one
    thread at 1e6 pairs with a competing process; 1.93x on a quiet machine).  So the first
    ``2 PROBES`` calls alternate between ``threads`` and one thread; after them each call uses the
    count whose recent calls took less time per pair update (the median of its last ``PROBES``), and
    every ``EVERY``-th call tries the other count, so that a change of load is followed.  Any count
    gives the same numbers (``_coloured_sweeps_compiled``): the choice changes the time, never a bit.
    """

    PROBES = 3
    EVERY = 16

    def __init__(self, threads: int):
        self.threads = int(threads)
        self.seconds: dict[int, list[float]] = {self.threads: [], 1: []}
        self.calls = 0
        self.used = {self.threads: 0, 1: 0}

    def best(self) -> int:
        """The count with the smaller median time per pair update so far (the requested one on a tie)."""
        t = {k: statistics.median(v[-self.PROBES:]) for k, v in self.seconds.items() if v}
        if len(t) < 2:
            return self.threads
        return 1 if t[1] < t[self.threads] else self.threads

    def next(self) -> int:
        """The thread count of the next call."""
        if self.threads <= 1:
            return 1
        k = self.calls
        if k < 2 * self.PROBES:
            return self.threads if k % 2 == 0 else 1
        best = self.best()
        if k % self.EVERY == 0:
            return 1 if best == self.threads else self.threads
        return best

    def record(self, threads: int, seconds: float, updates: int) -> None:
        self.calls += 1
        self.used[threads] = self.used.get(threads, 0) + 1
        self.seconds.setdefault(threads, []).append(seconds / max(updates, 1))
        del self.seconds[threads][:-self.PROBES]

    @property
    def fell_back(self) -> bool:
        """Whether one thread is now the faster (the requested count lost on this machine, at this load)."""
        return self.threads > 1 and self.best() == 1


def coloured_drag(scheme: str, pairs, bounds, s, m_g, m_d, v_g, v_d, dt: float, sweeps: int,
                  threads: int = 1, fast: bool = True, out=None, choice: ThreadChoice | None = None):
    """``implicit_drag`` for pairs in colour order (``colouring.colour_order``), the sweeps on ``threads`` threads.

    The pairwise schemes run colour group by colour group: compiled and
    threaded when numba is present, else the numpy ``coloured_sweeps``; both
    equal the sequential sweep in this order.  The other schemes do not
    depend on the order and are ``implicit_drag`` itself.  ``out``:
    storage for the result, as in ``pairwise_sweeps``.  ``choice``: a
    :class:`ThreadChoice` that picks the count call by call (at most ``threads``), timing each call.
    """
    if scheme not in PAIRWISE:
        return implicit_drag(scheme, pairs, s, m_g, m_d, v_g, v_d, dt, sweeps, fast=fast)
    code = PAIRWISE[scheme]
    if not (fast and HAVE_NUMBA):
        v_g, v_d = coloured_sweeps(pairs.i, pairs.j, pairs.dx, s, bounds, m_g, m_d, v_g, v_d, dt, sweeps, code)
        return (v_g, v_d) if out is None else _outputs(v_g, v_d, out)
    v_g, v_d = _outputs(v_g, v_d, out)
    if choice is not None:
        threads = choice.next()
    previous = numba.get_num_threads()
    numba.set_num_threads(max(1, min(int(threads), numba.config.NUMBA_NUM_THREADS)))
    t0 = time.perf_counter()
    try:
        _coloured_sweeps_compiled(index_array(pairs.i), index_array(pairs.j),
                                  np.ascontiguousarray(pairs.dx, dtype=float), np.ascontiguousarray(s, dtype=float),
                                  np.ascontiguousarray(bounds, dtype=np.int64),
                                  np.ascontiguousarray(m_g, dtype=float), np.ascontiguousarray(m_d, dtype=float),
                                  v_g, v_d, float(dt), int(sweeps), int(code))
    finally:
        numba.set_num_threads(previous)
    if choice is not None:
        choice.record(threads, time.perf_counter() - t0, sweeps * len(pairs))
    return v_g, v_d

if HAVE_NUMBA:  # the paper schemes' loops compiled ahead of time, where built (dustysph.ahead)
    from . import ahead

    ahead.install(globals())
