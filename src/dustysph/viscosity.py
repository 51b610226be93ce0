"""Artificial viscosity of the gas, the Pi_ab of eq. (2.18).

The paper uses a viscosity but gives no form.  This is the usual Monaghan
form (Monaghan 1992, ARA&A 30, 543, eq. 4.2), written for the bulk
densities that appear in (2.18):

    Pi_ab = (-alpha c mu_ab + beta mu_ab^2) / rhohat_ab   if v_ab . r_ab < 0, else 0,
    mu_ab = h v_ab . r_ab / (r_ab^2 + eta^2),

with rhohat_ab the mean bulk density of the pair.  Notes: dividing by the
bulk rather than the intrinsic density keeps Pi_ab in the units of the
pressure terms P theta / rhohat^2 beside it.
"""

from __future__ import annotations

import numpy as np

from .pairs import PairList


def monaghan_pi(gg: PairList, v_g, rhohat_g, c: float, h: float, alpha: float, beta: float,
                eta2_factor: float) -> np.ndarray:
    """Pi_ab for every gas-gas pair (zero for receding pairs)."""
    vr = np.einsum("pd,pd->p", v_g[gg.i] - v_g[gg.j], gg.dx)
    mu = h * vr / (gg.r**2 + eta2_factor * h * h)
    rho_bar = 0.5 * (rhohat_g[gg.i] + rhohat_g[gg.j])
    return np.where(vr < 0.0, (-alpha * c * mu + beta * mu * mu) / rho_bar, 0.0)
