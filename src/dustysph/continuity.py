"""Density and void-fraction evolution.

Monaghan (1997):
    gas continuity (2.5)      d rhohat_a/dt = sum_b m_b v_ab . r_ab F_ab
    dust continuity (2.6)     d rhohat_j/dt = sum_k m_k v_jk . r_jk F_jk
    gas void fraction (2.11)  d theta_a/dt  = -(1/rho_d) sum_j m_j v_aj . r_aj F_aj
    its summation form (2.10) theta_a       = 1 - (1/rho_d) sum_j m_j W_aj
    dust summation density    rhohat_j      = sum_k m_k W_jk (including k = j)
The dust volume fraction follows from theta_j = rhohat_j / rho_d (2.3).
"""

from __future__ import annotations

import numpy as np

from . import kernel
from .pairs import HAVE_NUMBA, PairList, scatter_add

if HAVE_NUMBA:
    import numba

    from .pairs import relative_dot


def _self_rate(pp: PairList, m, v, h, dim, F=None, fast=True):
    F = kernel.F(pp.r, h, dim) if F is None else F
    if fast and HAVE_NUMBA and pp.i.size:  # (np.bincount of no pairs gives int64 zeros: left to it)
        out = np.zeros(m.size)
        _self_rate_compiled(pp.i, pp.j, pp.dx, F, m, v, out)
        return out
    vr = np.einsum("pd,pd->p", v[pp.i] - v[pp.j], pp.dx) * F
    return scatter_add(m.size, (pp.i, m[pp.j] * vr), (pp.j, m[pp.i] * vr))  # v_ji . r_ji = v_ij . r_ij


def continuity_rate(pp: PairList, m, v, h, dim, F=None, fast: bool = True) -> np.ndarray:
    """d rhohat/dt within one phase, eq. (2.5) for the gas and (2.6) for the dust.

    ``F`` optionally supplies kernel.F(pp.r, h, dim) already computed for these pairs.  ``fast``: one
    compiled pass when numba is present, the numpy form's operations in its order (the same bits).
    """
    return _self_rate(pp, m, v, h, dim, F, fast)


def void_fraction_rate(gd: PairList, m_d, v_g, v_d, rho_d: float, h, dim, n_gas: int, F=None,
                       fast: bool = True) -> np.ndarray:
    """d theta_a/dt of the gas, eq. (2.11); ``F`` and ``fast`` as in :func:`continuity_rate`."""
    F = kernel.F(gd.r, h, dim) if F is None else F
    if fast and HAVE_NUMBA and gd.i.size:
        out = np.zeros(n_gas)
        _void_fraction_rate_compiled(gd.i, gd.j, gd.dx, F, m_d, v_g, v_d, float(rho_d), out)
        return out
    vr = np.einsum("pd,pd->p", v_g[gd.i] - v_d[gd.j], gd.dx) * F
    return scatter_add(n_gas, (gd.i, -m_d[gd.j] * vr / rho_d))


if HAVE_NUMBA:
    # The numpy forms above pair by pair: np.bincount adds in index order into zeros, so do these
    # loops; the two terms of a symmetric sum are added one after the other, as scatter_add does.

    @numba.njit(cache=True)
    def _self_rate_compiled(i, j, dx, F, m, v, out):  # pragma: no cover - compiled
        for p in range(i.size):
            out[i[p]] += m[j[p]] * (relative_dot(v, i[p], v, j[p], dx, p) * F[p])
        for p in range(i.size):
            out[j[p]] += m[i[p]] * (relative_dot(v, i[p], v, j[p], dx, p) * F[p])

    @numba.njit(cache=True)
    def _void_fraction_rate_compiled(i, j, dx, F, m_d, v_g, v_d, rho_d, out):  # pragma: no cover - compiled
        for p in range(i.size):
            out[i[p]] += -m_d[j[p]] * (relative_dot(v_g, i[p], v_d, j[p], dx, p) * F[p]) / rho_d


def void_fraction_summation(gd: PairList, m_d, rho_d: float, h, dim, n_gas: int) -> np.ndarray:
    """theta_a = 1 - (1/rho_d) sum_j m_j W_aj, eq. (2.10)."""
    s = scatter_add(n_gas, (gd.i, m_d[gd.j] * kernel.W(gd.r, h, dim)))
    return 1.0 - s / rho_d


def summation_density(pp: PairList, m, h, dim) -> np.ndarray:
    """rhohat_j = sum_k m_k W_jk over one phase, the self term included."""
    w = kernel.W(pp.r, h, dim)
    rho = m * kernel.W(np.zeros(1), h, dim)[0]
    np.add.at(rho, pp.i, m[pp.j] * w)
    np.add.at(rho, pp.j, m[pp.i] * w)
    return rho

if HAVE_NUMBA:  # the paper schemes' loops compiled ahead of time, where built (dustysph.ahead)
    from . import ahead

    ahead.install(globals())
