"""The cubic-spline (M4) smoothing kernel in 1, 2 and 3 dimensions.

Monaghan (1997), section 2 and eq. (2.8); the kernel itself is the standard
M4 spline (Monaghan 1992, ARA&A 30, 543):

    W(r, h) = sigma_D h^-D f(q),  q = r / h,
    f(q) = 1 - 1.5 q^2 + 0.75 q^3   for 0 <= q < 1,
           0.25 (2 - q)^3           for 1 <= q < 2,
           0                        otherwise,

with sigma_1 = 2/3, sigma_2 = 10/(7 pi), sigma_3 = 1/pi.  The support radius
is 2h.  grad_a W_ab = r_ab F_ab with F = W'(r)/r <= 0 (2.8).

The drag kernel of Laibe & Price (2012a), the "double hump"
D(r, h) = tau_D h^-D q^2 f(q), normalised so that int D dV = 1:
tau_1 = 2, tau_2 = 70/(31 pi), tau_3 = 10/(9 pi) (from int_0^2 q^(D+1) f dq
= 1/4, 31/140, 9/40).  It vanishes at r = 0, so a drag term D (v.r) r / r^2
needs no eta clipping.
"""

from __future__ import annotations

import numpy as np

try:  # the compiled F is an optional extra; the numpy expression is its oracle
    import numba

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised on machines without numba
    HAVE_NUMBA = False

SUPPORT = 2.0  # kernel support in units of h

SIGMA = {1: 2.0 / 3.0, 2: 10.0 / (7.0 * np.pi), 3: 1.0 / np.pi}
SIGMA_DOUBLE_HUMP = {1: 2.0, 2: 70.0 / (31.0 * np.pi), 3: 10.0 / (9.0 * np.pi)}


def _sigma(dim: int) -> float:
    try:
        return SIGMA[dim]
    except KeyError:
        raise ValueError(f"kernel: dimension must be 1, 2 or 3, got {dim}") from None


def _compiled_arguments(r, h) -> bool:
    """Whether the compiled passes take these arguments: numba present, a scalar h, a 1D float64 r (the
    pair lists' r)."""
    return HAVE_NUMBA and (type(h) is float or np.ndim(h) == 0) and isinstance(r, np.ndarray) \
        and r.dtype == np.float64 and r.ndim == 1


def W(r: np.ndarray, h: np.ndarray | float, dim: int, fast: bool = True) -> np.ndarray:
    """Kernel value W(r, h) for separations r >= 0.

    ``fast``: one compiled pass when numba is present, for a scalar h and a float64 r (``F``'s
    conditions); the same operations in the same order as the numpy expression below, its oracle
    (q**2 as q q, as numpy squares; q**3 by pow, as numpy computes it), so the same bits.
    """
    if fast and _compiled_arguments(r, h):
        out = np.empty(r.size)
        _spline_compiled(r, float(h), _sigma(dim), float(np.power(h, dim)), out)
        return out
    q = np.asarray(r, dtype=float) / h
    f = np.where(
        q < 1.0,
        1.0 - 1.5 * q**2 + 0.75 * q**3,
        np.where(q < 2.0, 0.25 * (2.0 - q) ** 3, 0.0),
    )
    return _sigma(dim) * f / np.power(h, dim)


def dWdr(r: np.ndarray, h: np.ndarray | float, dim: int) -> np.ndarray:
    """Radial derivative dW/dr (<= 0)."""
    q = np.asarray(r, dtype=float) / h
    df = np.where(
        q < 1.0,
        -3.0 * q + 2.25 * q**2,
        np.where(q < 2.0, -0.75 * (2.0 - q) ** 2, 0.0),
    )
    return _sigma(dim) * df / np.power(h, dim + 1)


def F(r: np.ndarray, h: np.ndarray | float, dim: int, fast: bool = True) -> np.ndarray:
    """F = W'(r)/r of eq. (2.8), finite at r = 0 (where it is -3 sigma/h^(D+2)).

    ``fast``: one compiled pass when numba is present, for a scalar h and a float64 r (the pair
    lists' r); the same operations in the same order as the numpy expression below, its oracle,
    so the same bits.
    """
    if fast and _compiled_arguments(r, h):
        out = np.empty(r.size)
        _F_compiled(r, float(h), _sigma(dim), float(np.power(h, dim + 2)), out)
        return out
    q = np.asarray(r, dtype=float) / h
    with np.errstate(divide="ignore", invalid="ignore"):
        outer = -0.75 * (2.0 - q) ** 2 / q
    f_over_q = np.where(q < 1.0, -3.0 + 2.25 * q, np.where(q < 2.0, outer, 0.0))
    return _sigma(dim) * f_over_q / np.power(h, dim + 2)


def _f(q: np.ndarray) -> np.ndarray:
    return np.where(q < 1.0, 1.0 - 1.5 * q**2 + 0.75 * q**3, np.where(q < 2.0, 0.25 * (2.0 - q) ** 3, 0.0))


def double_hump(r: np.ndarray, h: np.ndarray | float, dim: int) -> np.ndarray:
    """The drag kernel D(r, h) = tau_D h^-D q^2 f(q) of Laibe & Price (2012a), int D dV = 1."""
    _sigma(dim)
    q = np.asarray(r, dtype=float) / h
    return SIGMA_DOUBLE_HUMP[dim] * q**2 * _f(q) / np.power(h, dim)


def double_hump_over_r2(r: np.ndarray, h: np.ndarray | float, dim: int, fast: bool = True) -> np.ndarray:
    """D(r, h) / r^2 = tau_D h^-(D+2) f(q), finite at r = 0 (the drag pair term of the double hump).

    ``fast``: one compiled pass on ``F``'s conditions, the operations of the numpy expression below, its
    oracle, in its order, so the same bits.
    """
    _sigma(dim)
    if fast and _compiled_arguments(r, h):
        out = np.empty(r.size)
        _spline_compiled(r, float(h), SIGMA_DOUBLE_HUMP[dim], float(np.power(h, dim + 2)), out)
        return out
    q = np.asarray(r, dtype=float) / h
    return SIGMA_DOUBLE_HUMP[dim] * _f(q) / np.power(h, dim + 2)


if HAVE_NUMBA:

    @numba.njit(cache=True)
    def _spline_compiled(r, h, sigma, h_power, out):  # pragma: no cover - compiled
        """sigma f(r/h) / h_power pair by pair, in the operations of ``_f`` and their order (q**2 as q q,
        as numpy squares; q**3 as pow(q, 3.0), as numpy computes it): ``W`` with sigma = sigma_D and
        h_power = np.power(h, dim), ``double_hump_over_r2`` with tau_D and np.power(h, dim + 2), each
        h_power computed by numpy as the expression does."""
        for p in range(r.size):
            q = r[p] / h
            if q < 1.0:
                f = 1.0 - 1.5 * (q * q) + 0.75 * q**3.0
            elif q < 2.0:
                f = 0.25 * (2.0 - q) ** 3.0
            else:  # (and nan: numpy's where takes neither branch)
                f = 0.0
            out[p] = sigma * f / h_power

    @numba.njit(cache=True)
    def _F_compiled(r, h, sigma, h_power, out):  # pragma: no cover - compiled
        """``F`` pair by pair: h_power = np.power(h, dim + 2), computed by numpy as the expression does."""
        for p in range(r.size):
            q = r[p] / h
            if q < 1.0:
                f_over_q = -3.0 + 2.25 * q
            elif q < 2.0:
                u = 2.0 - q
                f_over_q = -0.75 * (u * u) / q
            else:
                f_over_q = 0.0
            out[p] = sigma * f_over_q / h_power

if HAVE_NUMBA:  # the paper schemes' loops compiled ahead of time, where built (dustysph.ahead)
    from . import ahead

    ahead.install(globals())
