"""Pressure accelerations of the gas and the dust, and the isothermal equation of state.

Monaghan (1997), eqs. (2.18) and (2.19) without drag, viscosity or gravity:

    dv_a/dt = - sum_b m_b (P_a theta_a/rhohat_a^2 + P_b theta_b/rhohat_b^2) r_ab F_ab
              - sum_j m_j P_a theta_j / (rhohat_a rhohat_j) r_aj F_aj
    dv_j/dt = - theta_j sum_a m_a P_a / (rhohat_j rhohat_a) r_ja F_ja

Every term is antisymmetric in its pair, so the pressure forces conserve linear
momentum exactly (up to round-off).  The gas is isothermal, P = c^2 rho_g with
rho_g = rhohat_g / theta_g.
"""

from __future__ import annotations

import numpy as np

from . import kernel
from .pairs import HAVE_NUMBA, PairList, scatter_add

if HAVE_NUMBA:
    import numba


def isothermal_pressure(rhohat_g: np.ndarray, theta_g: np.ndarray, c: float) -> np.ndarray:
    """P = c^2 rho_g, rho_g = rhohat_g/theta_g (section 6; (2.3))."""
    return c * c * rhohat_g / theta_g


def gas_gas_acceleration(gg: PairList, m_g, rhohat_g, theta_g, P, h, dim, Pi=None, F=None,
                         fast: bool = True) -> np.ndarray:
    """First sum of (2.18), with the artificial viscosity Pi_ab added to the bracket when given.

    ``F`` optionally supplies kernel.F(gg.r, h, dim) already computed for these pairs.  ``fast``: one
    compiled pass when numba is present, the numpy form's operations in its order (the same bits).
    """
    A = P * theta_g / rhohat_g**2
    if fast and HAVE_NUMBA:
        F = kernel.F(gg.r, h, dim) if F is None else F
        out = np.zeros((m_g.size, gg.dx.shape[1]))
        _gas_gas_compiled(gg.i, gg.j, gg.dx, F, A, _NO_PI if Pi is None else Pi, m_g, out)
        return out
    bracket = A[gg.i] + A[gg.j]
    if Pi is not None:
        bracket = bracket + Pi
    F = kernel.F(gg.r, h, dim) if F is None else F
    f = (bracket * F)[:, None] * gg.dx
    return scatter_add(m_g.size, (gg.i, -m_g[gg.j, None] * f), (gg.j, m_g[gg.i, None] * f))


def gas_dust_acceleration(gd: PairList, m_g, m_d, rhohat_g, rhohat_d, theta_d, P, h, dim, F=None,
                          fast: bool = True):
    """Second sum of (2.18) (on the gas) and the sum of (2.19) (on the dust); ``F``, ``fast`` as above."""
    F = kernel.F(gd.r, h, dim) if F is None else F
    if fast and HAVE_NUMBA:
        acc_g, acc_d = np.zeros((m_g.size, gd.dx.shape[1])), np.zeros((m_d.size, gd.dx.shape[1]))
        _gas_dust_compiled(gd.i, gd.j, gd.dx, F, m_g, m_d, rhohat_g, rhohat_d, theta_d, P, acc_g, acc_d)
        return acc_g, acc_d
    c = (P[gd.i] / (rhohat_g[gd.i] * rhohat_d[gd.j]) * theta_d[gd.j] * F)[:, None] * gd.dx
    acc_g = scatter_add(m_g.size, (gd.i, -m_d[gd.j, None] * c))
    acc_d = scatter_add(m_d.size, (gd.j, m_g[gd.i, None] * c))  # r_ja = -r_aj
    return acc_g, acc_d


_NO_PI = np.zeros(0)  # "no viscosity" for the compiled sum (an empty array: one compiled signature)

if HAVE_NUMBA:
    # The numpy forms above pair by pair: np.bincount adds in index order into zeros, so do these
    # loops, axis by axis; the two terms of a symmetric sum are added one after the other.

    @numba.njit(cache=True, inline="always")
    def _bracket_F(i, j, F, A, Pi, p):  # pragma: no cover - compiled
        """(A_a + A_b [+ Pi_ab]) F_ab of pair p, as the numpy form computes it."""
        bracket = A[i[p]] + A[j[p]]
        if Pi.size > 0:
            bracket = bracket + Pi[p]
        return bracket * F[p]

    @numba.njit(cache=True)
    def _gas_gas_compiled(i, j, dx, F, A, Pi, m, out):  # pragma: no cover - compiled
        dim = dx.shape[1]
        for p in range(i.size):  # the a terms of every pair, then the b terms (the numpy form's order)
            bF = _bracket_F(i, j, F, A, Pi, p)
            for d in range(dim):
                out[i[p], d] += -m[j[p]] * (bF * dx[p, d])
        for p in range(i.size):
            bF = _bracket_F(i, j, F, A, Pi, p)
            for d in range(dim):
                out[j[p], d] += m[i[p]] * (bF * dx[p, d])

    @numba.njit(cache=True)
    def _gas_dust_compiled(i, j, dx, F, m_g, m_d, rhohat_g, rhohat_d, theta_d, P, acc_g, acc_d):  # pragma: no cover
        dim = dx.shape[1]
        for p in range(i.size):
            a, b = i[p], j[p]
            c = P[a] / (rhohat_g[a] * rhohat_d[b]) * theta_d[b] * F[p]
            for d in range(dim):
                cd = c * dx[p, d]
                acc_g[a, d] += -m_d[b] * cd
                acc_d[b, d] += m_g[a] * cd

if HAVE_NUMBA:  # the paper schemes' loops compiled ahead of time, where built (dustysph.ahead)
    from . import ahead

    ahead.install(globals())
