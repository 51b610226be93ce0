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
from .pairs import PairList, scatter_add


def _self_rate(pp: PairList, m, v, h, dim, F=None):
    F = kernel.F(pp.r, h, dim) if F is None else F
    vr = np.einsum("pd,pd->p", v[pp.i] - v[pp.j], pp.dx) * F
    return scatter_add(m.size, (pp.i, m[pp.j] * vr), (pp.j, m[pp.i] * vr))  # v_ji . r_ji = v_ij . r_ij


def continuity_rate(pp: PairList, m, v, h, dim, F=None) -> np.ndarray:
    """d rhohat/dt within one phase, eq. (2.5) for the gas and (2.6) for the dust.

    ``F`` optionally supplies kernel.F(pp.r, h, dim) already computed for these pairs.
    """
    return _self_rate(pp, m, v, h, dim, F)


def void_fraction_rate(gd: PairList, m_d, v_g, v_d, rho_d: float, h, dim, n_gas: int, F=None) -> np.ndarray:
    """d theta_a/dt of the gas, eq. (2.11); ``F`` as in :func:`continuity_rate`."""
    F = kernel.F(gd.r, h, dim) if F is None else F
    vr = np.einsum("pd,pd->p", v_g[gd.i] - v_d[gd.j], gd.dx) * F
    return scatter_add(n_gas, (gd.i, -m_d[gd.j] * vr / rho_d))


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
