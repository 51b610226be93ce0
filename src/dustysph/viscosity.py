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

from .pairs import HAVE_NUMBA, PairList

if HAVE_NUMBA:
    import numba

    from .pairs import relative_dot


def monaghan_pi(gg: PairList, v_g, rhohat_g, c: float, h: float, alpha: float, beta: float,
                eta2_factor: float, fast: bool = True) -> np.ndarray:
    """Pi_ab for every gas-gas pair (zero for receding pairs).

    ``fast``: one compiled pass when numba is present, the numpy form's operations in its order
    (the same bits; the scalar factors -alpha c and eta2 h h are formed as the expression forms them).
    """
    if fast and HAVE_NUMBA:
        out = np.empty(len(gg))
        _monaghan_pi_compiled(gg.i, gg.j, gg.dx, gg.r, v_g, rhohat_g, -alpha * c, float(h), float(beta),
                              eta2_factor * h * h, out)
        return out
    vr = np.einsum("pd,pd->p", v_g[gg.i] - v_g[gg.j], gg.dx)
    mu = h * vr / (gg.r**2 + eta2_factor * h * h)
    rho_bar = 0.5 * (rhohat_g[gg.i] + rhohat_g[gg.j])
    return np.where(vr < 0.0, (-alpha * c * mu + beta * mu * mu) / rho_bar, 0.0)


if HAVE_NUMBA:

    @numba.njit(cache=True)
    def _monaghan_pi_compiled(i, j, dx, r, v, rhohat, minus_alpha_c, h, beta, eta2, out):  # pragma: no cover
        for p in range(i.size):
            vr = relative_dot(v, i[p], v, j[p], dx, p)
            mu = h * vr / (r[p] * r[p] + eta2)
            rho_bar = 0.5 * (rhohat[i[p]] + rhohat[j[p]])
            out[p] = (minus_alpha_c * mu + beta * mu * mu) / rho_bar if vr < 0.0 else 0.0

if HAVE_NUMBA:  # the paper schemes' loops compiled ahead of time, where built (dustysph.ahead)
    from . import ahead

    ahead.install(globals())
