"""Exact solutions for drag alone.

Monaghan (1997), sections 3-5: the decay of one dust particle (5.1), the
two-fluid relaxation of two streams, the amplification factors of the
implicit schemes (4.4)-(4.6).  Beyond the paper's tests: the dustybox and
the two streams under the drag law (2.14).

The exact solution of the frozen linear SPH drag system dv/dt = -A v (a matrix
exponential), which separates time-stepping error from SPH interpolation
error, is ``drag.frozen_trajectory``, beside the drag matrix A it solves and
the ``exact`` scheme that runs it: this module shares no code with ``drag``.
"""

from __future__ import annotations

import functools
import itertools

import numpy as np

from .. import kernel


def single_particle_velocity(t, K, rhohat_d, v0=1.0):
    """v_j(t) = v_j(0) exp(-t/tau), tau = rhohat_j / K (5.1), gas held at rest."""
    return v0 * np.exp(-np.asarray(t, dtype=float) * K / rhohat_d)


def _pair_weight(r, r2, along2, h, dim, kernel_name, eta2_factor):
    """A pair's share of the summed drag rate (3.3) before m/rho_g: W(r) (r.e)^2 / (r^2 + eta^2), eta^2 =
    eta2_factor h^2 (2.17), or the double hump's W/r^2 (r.e)^2 (Laibe & Price 2012), with r and r2 = r^2
    as the caller computes them (the same rounding as its own formula)."""
    if kernel_name == "double_hump":
        return kernel.double_hump_over_r2(r, h, dim) * along2
    return kernel.W(r, h, dim) * along2 / (r2 + eta2_factor * h * h)


def summed_drag_rate(x_dust, x_gas, m_g, rhohat_g, rhohat_d, K, h, dim, eta2_factor, box_length=None,
                     direction=None, kernel_name="paper"):
    """SPH-summed decay rate of one dust particle in gas held at rest, along a direction e.

    From (3.2) with v_a = 0: the component of dv_j/dt along e is -lambda v_j.e for v_j along e, with
    lambda = (s K / rhohat_j) sum_a (m_a / rhohat_a) W_aj (r_aj.e)^2 / (r_aj^2 + eta^2)   (``paper``),
    lambda = (s K / rhohat_j) sum_a (m_a / rhohat_a) D_aj (r_aj.e)^2 / r_aj^2              (``double_hump``).
    In 1D (r.e)^2 = r^2; in s dimensions the angular average of (r.e)^2 / r^2 is 1/s, which the factor s
    of (3.3) undoes: lambda equals K/rhohat_j where the SPH sum of the kernel is one and the
    neighbourhood is isotropic.  ``x_dust`` [dim] (or a number in 1D), ``x_gas`` [n, dim] (or [n]);
    ``direction`` [dim], default x.  ``box_length``: the period of a periodic domain (a number or
    [dim]), whose separations are taken by the minimum image (the kernel support 2h is less than half
    the box, so each gas particle is seen once, as in the run's pair search).

    Notes: the kernel sums here (and in ``summed_drag_rates``) are written out from (3.2) and (3.3)
    on purpose, not taken from ``drag.coefficients`` or ``drag.s_coefficients``: this is the oracle
    the runs' coefficients are checked against, so it shares no code with them but ``kernel``.
    """
    x_gas = np.asarray(x_gas, dtype=float)
    x_gas = x_gas.reshape(-1, 1) if x_gas.ndim == 1 else x_gas
    dx = x_gas - np.asarray(x_dust, dtype=float).reshape(1, -1)
    if box_length is not None:
        L = np.broadcast_to(np.asarray(box_length, dtype=float), (dx.shape[1],))
        dx = dx - L * np.round(dx / L)
    e = np.zeros(dx.shape[1]) if direction is None else np.asarray(direction, dtype=float)
    if direction is None:
        e[0] = 1.0
    e = e / np.linalg.norm(e)
    r2 = np.einsum("nd,nd->n", dx, dx)
    along2 = (dx @ e) ** 2
    w = _pair_weight(np.sqrt(r2), r2, along2, h, dim, kernel_name, eta2_factor)
    return dim * K / rhohat_d * np.sum(m_g / rhohat_g * w)


PAIR_CHUNK = 1 << 16  # pairs at a time in summed_drag_rates: its temporaries a few MB at any size (6 MB in 3D)


def summed_drag_rates(pairs, m_g, rhohat_g, rhohat_d, K, h, dim, eta2_factor, n_dust, direction=None,
                      kernel_name="paper"):
    """``summed_drag_rate`` of every dust particle at once, from the gas-dust pair list of the run
    (``pairs.i`` gas, ``pairs.j`` dust, minimum-image separations): [n_dust].  Re-derived from (3.3),
    independently of ``drag.coefficients`` (see ``summed_drag_rate``).  Memory: one array as long as the
    pairs, the rest PAIR_CHUNK pairs at a time.

    ``pairs`` may also be the list in pieces (an iterable of PairLists, in order; every piece but the last
    of PAIR_CHUNK pairs, ``pairs.pieces``): then nothing is as long as the whole list.  The same numbers:
    the sums run pair by pair in the same order, and a matrix product over rows starting at multiples of
    PAIR_CHUNK (2^18) rounds as over the whole list (OpenBLAS's gemv treats blocks of rows alike; a
    product over rows from an odd start may not, hence whole pieces; ``test_compact_pairs``)."""
    e = np.eye(dim)[0] if direction is None else np.asarray(direction, dtype=float) / np.linalg.norm(direction)
    out = np.zeros(n_dust)
    for piece in ((pairs,) if hasattr(pairs, "dx") else pairs):
        along2 = piece.dx @ e  # (of the whole piece: where a matrix product's blocks start could change its rounding)
        along2 *= along2  # (r.e)^2, as ** 2 squares
        for lo in range(0, len(piece), PAIR_CHUNK):  # the rest pair by pair, a chunk at a time: the same numbers
            sl = slice(lo, lo + PAIR_CHUNK)
            r, i = piece.r[sl], piece.i[sl]
            w = _pair_weight(r, r * r, along2[sl], h, dim, kernel_name, eta2_factor)
            np.add.at(out, piece.j[sl], m_g[i] / rhohat_g[i] * w)  # (in the pairs' order, as over the whole list)
    return dim * K / np.asarray(rhohat_d, dtype=float) * out


def lattice_summed_rate(offset, h_over_dp, dim, kernel_name="paper", eta2_factor=0.001, direction=None):
    """The summed rate lambda rhohat_j / K of ``summed_drag_rate`` for one dust particle in an infinite
    cubic gas lattice of unit spacing and unit volumes (m_a / rhohat_a = dp^dim = 1), the dust offset by
    ``offset`` spacings ([dim] or a number along x) from a gas site.  1 is the continuum; 1/s of it is
    what (3.3) would give without its factor s (``with_s = False`` of the studies)."""
    reach = int(np.ceil(2.0 * h_over_dp)) + 1
    axes = [np.arange(-reach, reach + 1, dtype=float)] * dim
    grid = np.stack([g.ravel() for g in np.meshgrid(*axes, indexing="ij")], axis=1)
    off = np.zeros(dim)
    if np.ndim(offset):
        off[:] = offset
    else:
        off[0] = offset
    n = grid.shape[0]
    return summed_drag_rate(off, grid, np.ones(n), np.ones(n), 1.0, 1.0, h_over_dp, dim, eta2_factor,
                            direction=direction, kernel_name=kernel_name)


def lattice_summed_rates(offsets, h_over_dp, dim, kernel_name="paper", eta2_factor=0.001, direction=None):
    """``lattice_summed_rate`` at many offsets at once: offsets [k, dim] (or [k] along x) -> [k]."""
    offsets = np.asarray(offsets, dtype=float)
    if offsets.ndim == 1:
        offsets = np.column_stack([offsets] + [np.zeros(offsets.size)] * (dim - 1))
    reach = int(np.ceil(2.0 * h_over_dp)) + 1
    axes = [np.arange(-reach, reach + 1, dtype=float)] * dim
    grid = np.stack([g.ravel() for g in np.meshgrid(*axes, indexing="ij")], axis=1)
    e = np.eye(dim)[0] if direction is None else np.asarray(direction, dtype=float) / np.linalg.norm(direction)
    out = np.empty(offsets.shape[0])
    for start in range(0, offsets.shape[0], 256):  # [256, sites, dim] at a time
        dx = grid[None, :, :] - offsets[start:start + 256, None, :]
        r2 = np.einsum("ksd,ksd->ks", dx, dx)
        along2 = (dx @ e) ** 2
        out[start:start + 256] = dim * _pair_weight(np.sqrt(r2), r2, along2, h_over_dp, dim, kernel_name, eta2_factor).sum(1)
    return out


@functools.lru_cache(maxsize=64)  # a pure function of numbers: a study's runs share a few values
def offset_mean_summed_rate(h_over_dp, dim=1, kernel_name="paper", eta2_factor=0.001, transverse=0.5, n=2000):
    """<S>: the lattice summed rate averaged over the dust's offsets along x in [0, 1) spacings (the transverse
    offsets held at ``transverse``), by the trapezoidal rule on n points (periodic: exact for its harmonics
    below n).  What dust streaming along x through a gas lattice feels on average: it drifts under a steady
    force at Delta a t_s / <S> (``theory.drift``).  In 1D it is the continuum integral
    ``clipped_rate_1d`` at every h/dx (the average over offsets of a lattice sum is the integral)."""
    x = np.arange(n) / n
    off = np.column_stack([x] + [np.full(n, transverse)] * (dim - 1))
    return float(lattice_summed_rates(off, h_over_dp, dim, kernel_name, eta2_factor).mean())


def clipped_rate_1d(eta2_factor=0.001) -> float:
    """int W(x, h) x^2/(x^2 + eta^2) dx in 1D, eta^2 = eta2_factor h^2: the summed rate (3.3) of the continuum.

    Below 1 by the eta clipping of (2.16): about pi W(0) eta = (2 pi / 3) sqrt(eta2_factor) (0.066 at the
    paper's 0.001), the same at every h (with q = x/h it is int (2/3) f(q) q^2/(q^2 + eta2_factor) dq).
    By quadrature, the clipping's scale split out as a break point.
    """
    from scipy.integrate import quad

    def integrand(q):
        return kernel.W(q, 1.0, 1) * q * q / (q * q + eta2_factor)

    e = float(np.sqrt(eta2_factor))
    pieces = [0.0, min(10.0 * e, 1.0), 1.0, 2.0] if e > 0 else [0.0, 1.0, 2.0]
    total = sum(quad(integrand, a, b, epsabs=1e-14, epsrel=1e-13, limit=200)[0] for a, b in itertools.pairwise(pieces) if b > a)
    return 2.0 * total


def streaming_relative_velocity(t, dv0, t_s, dp, h_over_dp, dim, offset0, direction=None, kernel_name="paper",
                                eta2_factor=0.001, n=401):
    """Delta v(t) of phases streaming through each other on perfect lattices, the drag rate following the offset.

    On perfect lattices every dust particle sees the same gas, so the relative velocity obeys one equation,
    d Delta v/dt = -S(xi) Delta v / t_s, where S is the lattice summed rate (``lattice_summed_rate``) at the
    dust's offset ``offset0`` + xi e (in spacings, e = ``direction``) and d xi/dt = Delta v / dp.  In xi it is
    a quadrature: Delta v(xi) = dv0 - (dp/t_s) int_0^xi S, t(xi) = dp int_0^xi dxi'/Delta v(xi').  The cumulative
    trapezoidal rule on n points of xi up to the distance streamed by max(t) at dv0 (second order, as the kinks
    of the spline's sums allow any rule), Delta v at ``t`` by linear interpolation: 6e-8 of dv0 on the 3D
    dustybox's path at the default n.
    The model of a dustybox's decay when the rate depends on where the dust sits (the paper's kernel).
    """
    from scipy.integrate import cumulative_trapezoid

    t = np.asarray(t, dtype=float)
    e = np.eye(dim)[0] if direction is None else np.asarray(direction, dtype=float) / np.linalg.norm(direction)
    xi = np.linspace(0.0, 1.05 * dv0 * float(t.max()) / dp, n)
    S = lattice_summed_rates(np.asarray(offset0, dtype=float)[None, :] + xi[:, None] * e[None, :], h_over_dp, dim,
                             kernel_name, eta2_factor, direction=e)
    dv = dv0 - (dp / t_s) * cumulative_trapezoid(S, x=xi, initial=0.0)
    if not np.all(dv > 0):
        raise ValueError("theory.drag: the relative velocity of the streaming model reached zero within the run")
    time = dp * cumulative_trapezoid(1.0 / dv, x=xi, initial=0.0)
    return np.interp(t, time, dv)


def two_fluid_relative_decay_rate(K, rhohat_g, rhohat_d):
    """Continuum relative-velocity decay rate K (1/rhohat_g + 1/rhohat_d), from (2.12)-(2.13)."""
    return K * (1.0 / rhohat_g + 1.0 / rhohat_d)


def two_streams_velocity(t, K, rhohat_g, rhohat_d, v_g0, v_d0):
    """Continuum gas and dust velocities of two uniform interpenetrating streams.

    The centre-of-mass velocity (rhohat_g v_g + rhohat_d v_d)/(rhohat_g + rhohat_d)
    is constant; v_g - v_d decays as exp(-K (1/rhohat_g + 1/rhohat_d) t).
    """
    t = np.asarray(t, dtype=float)
    M = rhohat_g + rhohat_d
    v_cm = (rhohat_g * v_g0 + rhohat_d * v_d0) / M
    dv = (v_g0 - v_d0) * np.exp(-two_fluid_relative_decay_rate(K, rhohat_g, rhohat_d) * t)
    return v_cm + rhohat_d / M * dv, v_cm - rhohat_g / M * dv


def quadratic_rate_coefficient(rho_g, theta_d, cd, grain_radius, rhohat_g, rhohat_d):
    """a = (rho_g theta_d C_D / r_d)(1/rhohat_g + 1/rhohat_d) of the law (2.14).

    With K = rho_g theta_d C_D |v_g - v_d| / r_d in (2.12)-(2.13) and no pressure gradient the
    relative velocity obeys d(dv)/dt = -a |dv| dv (SPEC, "Dustybox").
    """
    return rho_g * theta_d * cd / grain_radius * (1.0 / rhohat_g + 1.0 / rhohat_d)


def quadratic_relative_velocity(t, dv0, a):
    """dv(t) = dv0 / (1 + a |dv0| t): the exact dustybox under the law (2.14) (a: ``quadratic_rate_coefficient``)."""
    return dv0 / (1.0 + a * abs(dv0) * np.asarray(t, dtype=float))


def quadratic_two_streams_velocity(t, a, rhohat_g, rhohat_d, v_g0, v_d0):
    """``two_streams_velocity`` under the law (2.14): the centre-of-mass velocity constant, v_g - v_d
    decaying as ``quadratic_relative_velocity``."""
    M = rhohat_g + rhohat_d
    v_cm = (rhohat_g * v_g0 + rhohat_d * v_d0) / M
    dv = quadratic_relative_velocity(t, v_g0 - v_d0, a)
    return v_cm + rhohat_d / M * dv, v_cm - rhohat_g / M * dv


def lie_drift_factor(b):
    """b / (e^b - 1): the mean relative drift of a first-order split step over the exact one, b = dt / t_s.

    A stiff relaxation du/dt = -u / t_s + f, f constant, drifts at u = f t_s.  A step that kicks
    by dt f and then relaxes exactly over dt (the drag after the explicit forces, Monaghan 1997,
    section 6) settles at u = dt f / (e^b - 1) after every drag update; its trapezoidal position
    update uses those post-drag velocities at both ends, so the drift it carries is
    f t_s b / (e^b - 1) = f t_s (1 - b/2 + b^2/12 - ...): first order in dt.  The damping of a
    strongly coupled dusty wave is proportional to this drift (``studies.remedies``).
    """
    b = np.asarray(b, dtype=float)
    return b / np.expm1(b)


def strang_drift_factor(b):
    """(b/2) coth(b/2): the same for the Strang split, relax dt/2, kick dt f, relax dt/2 (``integrators.strang_step``).

    Its steady state after a step is u = dt f e^(-b/2) / (1 - e^(-b)); the middle step moves the
    positions with the mean of the velocities entering and leaving the kick,
    u e^(-b/2) + dt f / 2 = f t_s (b/2) coth(b/2) = f t_s (1 + b^2/12 - ...): second order in dt.
    """
    half = 0.5 * np.asarray(b, dtype=float)
    return half / np.tanh(half)


def centre_of_mass_velocity(m_a, v_a, m_j, v_j):
    """Pair velocity under infinite drag in 1D: (m_j v_j + m_a v_a)/(m_j + m_a), eq. (3.10)."""
    return (m_j * v_j + m_a * v_a) / (m_j + m_a)


def amplification_exact(b):
    """Exact amplification exp(-b) of dy/dt = -lambda y over one step, b = lambda dt (4.5)."""
    return np.exp(-np.asarray(b, dtype=float))


def amplification_two_stage(b):
    """Two-stage scheme: y1/y0 = (1 - 0.4 b)/(1 + 0.3 b)^2, eq. (4.4); negative for b > 2.5."""
    b = np.asarray(b, dtype=float)
    return (1.0 - 0.4 * b) / (1.0 + 0.3 * b) ** 2


def amplification_backward_euler(b):
    """Backward Euler: y1/y0 = 1/(1 + b), eq. (4.6)."""
    return 1.0 / (1.0 + np.asarray(b, dtype=float))


def amplification_explicit_euler(b):
    """Forward Euler: y1/y0 = 1 - b; stable only for b <= 2."""
    return 1.0 - np.asarray(b, dtype=float)
