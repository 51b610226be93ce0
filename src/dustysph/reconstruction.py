"""Velocities reconstructed to the pair midpoint: the over-damping remedy (after Price & Laibe 2020).

Beyond the paper (issue 14; ``drag.reconstruction: limited``, the default ``none`` is the paper).
The pair drag (3.1)/(3.2) acts on x = (v_a - v_j) . r_aj, the velocities of two particles a
distance r apart.  Where the velocity field varies, that difference holds r^T G r, the change of
the field across the pair, which the drag damps as if it were a relative velocity of the phases:
an effective viscosity K h^2 / (3 (rhohat_g + rhohat_d)) that over-damps waves once h > c t_s
(Laibe & Price 2012a).  Both velocities reconstructed to the pair's midpoint, v_a - G_a r / 2 and
v_j + G_j r / 2, remove it:

    x* = x - chi,    chi = mc(r^T G_a r, r^T G_j r),

with mc the MC (monotonised central) limiter of van Leer in its two-slope form,

    mc(a, b) = minmod(2a, (a + b) / 2, 2b),

applied to the two particles' slopes along r (each times r^2): where they agree it is their mean,
the unlimited midpoint value; where they differ in sign it is 0 (the paper's pair term); it never
exceeds twice the smaller.  Price & Laibe (2020) found the MC limiter the best of those they tried;
this two-slope form of it is the suite's choice.

Gradients (``velocity_gradient``): G_a = [sum_b V_b (v_b - v_a) (F_ab r_ab)^T] L_a^-1 with
L_a = -sum_b V_b F_ab r_ab r_ab^T, V_b = m_b / rhohat_b, over the particles of a's own phase
(F_ab = W'(r_ab)/r_ab of (2.8)): exact for a linear field on any arrangement of the particles.
A particle whose L_a is singular or nearly so (no neighbours, or all of them on a line in 2D/3D)
gets G = 0, i.e. no reconstruction at its pairs.

Notes.  chi is computed once per drag update from the velocities that enter it, and held while
the sweeps run: the drag then relaxes each pair towards x = chi, the difference a smooth common
velocity field has across r.  The impulses keep their form (equal, opposite, along r), so linear
and angular momentum are conserved exactly; the particles' kinetic energy need not fall pair by
pair, because the drag now damps the relative velocity of the reconstructed fields.
"""

from __future__ import annotations

import numpy as np

from .pairs import PairList, index_array

try:
    import numba

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised on machines without numba
    HAVE_NUMBA = False

LIMITERS = ("mc", "mean")  # mean: the unlimited midpoint value (a linear map, for the linearised SPH operator)
SINGULAR = 1e-8  # smallest/largest eigenvalue of L_a below which the gradient of particle a is taken as 0


def mc_limiter(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """minmod(2a, (a + b)/2, 2b): the MC limiter of two slopes (0 where they differ in sign)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    size = np.minimum(np.minimum(2.0 * np.abs(a), 2.0 * np.abs(b)), 0.5 * np.abs(a + b))
    return np.where(a * b > 0.0, np.sign(a) * size, 0.0)


def _moment_sums(pairs: PairList, F, v, V, n: int):
    """(M, L) [n, dim, dim] of the module docstring: each pair's terms summed into both of its particles (numpy:
    ``np.bincount``, which adds in the pairs' order; the oracle of ``_moment_sums_compiled``)."""
    dim = v.shape[1]
    Fr = F[:, None] * pairs.dx                          # F_ab r_ab                [P, dim]
    dv = v[pairs.j] - v[pairs.i]                        # v_b - v_a for a = i     [P, dim]
    wi, wj = V[pairs.j], V[pairs.i]                     # the weight at i is V_j, at j V_i
    M = np.empty((n, dim, dim))
    L = np.empty((n, dim, dim))
    for k in range(dim):
        for q in range(dim):
            o = dv[:, k] * Fr[:, q]                     # the same at i and j: (v_i - v_j)(F r_ji) = (v_j - v_i)(F r_ij)
            c = -Fr[:, k] * pairs.dx[:, q]
            M[:, k, q] = np.bincount(pairs.i, wi * o, n) + np.bincount(pairs.j, wj * o, n)
            L[:, k, q] = np.bincount(pairs.i, wi * c, n) + np.bincount(pairs.j, wj * c, n)
    return M, L


if HAVE_NUMBA:

    @numba.njit(cache=True)
    def _moment_sums_compiled(i, j, dx, F, v, V, n):  # pragma: no cover - compiled
        """``_moment_sums`` in one pass over the pairs: the same products, each particle's sum over the pairs
        where it is i and the one where it is j kept apart in the pairs' order and added at the end, as the
        two bincounts and their sum do (the same bits)."""
        dim = v.shape[1]
        Mi, Mj = np.zeros((n, dim, dim)), np.zeros((n, dim, dim))
        Li, Lj = np.zeros((n, dim, dim)), np.zeros((n, dim, dim))
        for p in range(i.size):
            a, b = i[p], j[p]
            wi, wj = V[b], V[a]
            for k in range(dim):
                dvk = v[b, k] - v[a, k]
                frk = F[p] * dx[p, k]
                for q in range(dim):
                    o = dvk * (F[p] * dx[p, q])
                    c = -frk * dx[p, q]
                    Mi[a, k, q] += wi * o
                    Mj[b, k, q] += wj * o
                    Li[a, k, q] += wi * c
                    Lj[b, k, q] += wj * c
        return Mi + Mj, Li + Lj

    @numba.njit(cache=True)
    def _slopes_compiled(r, G, idx, out):  # pragma: no cover - compiled
        """r^T G[idx] r of each pair, summed over i then k from 0, as ``np.einsum("pi,pik,pk->p")`` does
        (the same bits; tests/test_remedies.py), without gathering G[idx] [P, dim, dim]."""
        for p in range(r.shape[0]):
            a = idx[p]
            acc = 0.0
            for s in range(r.shape[1]):
                for k in range(r.shape[1]):
                    acc += r[p, s] * G[a, s, k] * r[p, k]
            out[p] = acc
        return out


def velocity_gradient(pairs: PairList, m: np.ndarray, rhohat: np.ndarray, v: np.ndarray, F: np.ndarray,
                      n: int, fast: bool = True) -> np.ndarray:
    """G [n, dim, dim], G[a, i, k] = d v_i / d x_k at particle a, from the pairs i < j of one phase.

    The normalised SPH gradient of the module docstring: ``pairs`` from ``pairs.self_pairs`` (dx =
    x_i - x_j), ``F`` = kernel.F of their separations, V = m / rhohat.  Exact for v linear in x.
    ``fast``: the sums M and L in one compiled pass (numba), else by numpy; the same bits.
    """
    dim = v.shape[1]
    V = m / rhohat
    if fast and HAVE_NUMBA:
        M, L = _moment_sums_compiled(index_array(pairs.i), index_array(pairs.j), np.ascontiguousarray(pairs.dx),
                                     np.ascontiguousarray(F), np.ascontiguousarray(v), V, n)
    else:
        M, L = _moment_sums(pairs, F, v, V, n)
    G = np.zeros((n, dim, dim))
    if dim == 1:
        ok = L[:, 0, 0] > 0.0
        G[ok, 0, 0] = M[ok, 0, 0] / L[ok, 0, 0]
        return G
    ev = np.linalg.eigvalsh(L)                          # L is symmetric positive semi-definite
    ok = (ev[:, -1] > 0.0) & (ev[:, 0] > SINGULAR * ev[:, -1])
    G[ok] = M[ok] @ np.linalg.inv(L[ok])
    return G


def midpoint_offsets(pairs: PairList, G_g: np.ndarray, G_d: np.ndarray, limiter: str = "mc",
                     fast: bool = True) -> np.ndarray:
    """chi [n_pairs] = mc(r^T G_a r, r^T G_j r) for gas-dust pairs (a = pairs.i, j = pairs.j, r = x_a - x_j).

    The pair's relative velocity at its midpoint is x - chi (module docstring).  ``limiter = "mean"``:
    the unlimited (r^T G_a r + r^T G_j r) / 2, linear in the velocities (``studies.waves_linear``
    linearises the SPH equations with it; in a smooth wave the two agree except at the few pairs
    where the slopes change sign).
    """
    if limiter not in LIMITERS:
        raise ValueError(f"reconstruction: unknown limiter {limiter!r}; expected one of {LIMITERS}")
    r = pairs.dx
    if fast and HAVE_NUMBA:
        r = np.ascontiguousarray(r, dtype=float)
        slope_g = _slopes_compiled(r, np.ascontiguousarray(G_g), index_array(pairs.i), np.empty(len(pairs)))
        slope_d = _slopes_compiled(r, np.ascontiguousarray(G_d), index_array(pairs.j), np.empty(len(pairs)))
    else:
        slope_g = np.einsum("pi,pik,pk->p", r, G_g[pairs.i], r)
        slope_d = np.einsum("pi,pik,pk->p", r, G_d[pairs.j], r)
    return mc_limiter(slope_g, slope_d) if limiter == "mc" else 0.5 * (slope_g + slope_d)

if HAVE_NUMBA:  # the paper schemes' loops compiled ahead of time, where built (dustysph.ahead)
    from . import ahead

    ahead.install(globals())
