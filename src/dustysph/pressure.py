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
from .pairs import PairList, scatter_add


def isothermal_pressure(rhohat_g: np.ndarray, theta_g: np.ndarray, c: float) -> np.ndarray:
    """P = c^2 rho_g, rho_g = rhohat_g/theta_g (section 6; (2.3))."""
    return c * c * rhohat_g / theta_g


def gas_gas_acceleration(gg: PairList, m_g, rhohat_g, theta_g, P, h, dim, Pi=None, F=None) -> np.ndarray:
    """First sum of (2.18), with the artificial viscosity Pi_ab added to the bracket when given.

    ``F`` optionally supplies kernel.F(gg.r, h, dim) already computed for these pairs.
    """
    A = P * theta_g / rhohat_g**2
    bracket = A[gg.i] + A[gg.j]
    if Pi is not None:
        bracket = bracket + Pi
    F = kernel.F(gg.r, h, dim) if F is None else F
    f = (bracket * F)[:, None] * gg.dx
    return scatter_add(m_g.size, (gg.i, -m_g[gg.j, None] * f), (gg.j, m_g[gg.i, None] * f))


def gas_dust_acceleration(gd: PairList, m_g, m_d, rhohat_g, rhohat_d, theta_d, P, h, dim, F=None):
    """Second sum of (2.18) (on the gas) and the sum of (2.19) (on the dust); ``F`` as above."""
    F = kernel.F(gd.r, h, dim) if F is None else F
    c = (P[gd.i] / (rhohat_g[gd.i] * rhohat_d[gd.j]) * theta_d[gd.j] * F)[:, None] * gd.dx
    acc_g = scatter_add(m_g.size, (gd.i, -m_d[gd.j, None] * c))
    acc_d = scatter_add(m_d.size, (gd.j, m_g[gd.i, None] * c))  # r_ja = -r_aj
    return acc_g, acc_d
