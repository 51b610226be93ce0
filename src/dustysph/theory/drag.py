"""Exact solutions for drag alone.

Monaghan (1997), sections 3-5: the decay of one dust particle (5.1), the
two-fluid relaxation of two streams, the amplification factors of the
implicit schemes (4.4)-(4.6), and the exact solution of the frozen linear
SPH drag system dv/dt = -A v (a matrix exponential), which separates
time-stepping error from SPH interpolation error.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse.linalg as spla

from .. import drag, kernel


def single_particle_velocity(t, K, rhohat_d, v0=1.0):
    """v_j(t) = v_j(0) exp(-t/tau), tau = rhohat_j / K (5.1), gas held at rest."""
    return v0 * np.exp(-np.asarray(t, dtype=float) * K / rhohat_d)


def summed_drag_rate(x_dust, x_gas, m_g, rhohat_g, rhohat_d, K, h, dim, eta2_factor, box_length=None):
    """SPH-summed decay rate of one dust particle in gas held at rest.

    From (3.2) with v_a = 0: dv_j/dt = -lambda v_j (1D) with
    lambda = (s K / rhohat_j) sum_a (m_a / rhohat_a) W_aj r^2/(r^2 + eta^2).
    It equals K/rhohat_j only where the SPH sum of the kernel is exactly one.
    ``box_length``: the period of a periodic domain, whose separations are
    taken by the minimum image (the kernel support 2h is less than half the
    box, so each gas particle is seen once, as in the run's pair search).
    """
    dx = np.asarray(x_gas, dtype=float) - float(x_dust)
    if box_length is not None:
        dx = dx - box_length * np.round(dx / box_length)
    r2 = dx**2
    w = kernel.W(np.abs(dx), h, dim)
    eta2 = eta2_factor * h * h
    return dim * K / rhohat_d * np.sum(m_g / rhohat_g * w * r2 / (r2 + eta2))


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


def frozen_exact(A, v0, t):
    """Exact solution v(t) = exp(-A t) v0 of the frozen linear drag system dv/dt = -A v, by expm_multiply.

    Its cost grows with ||A t||_1: beyond ``drag.EXPM_NORM_MAX`` (for systems
    of more than ``drag.DENSE_EXACT_MAX`` unknowns) it raises
    ``drag.TooCostly`` rather than run for hours; small systems are always
    evaluated (independently of the eigendecomposition of ``frozen_trajectory``).
    """
    if A.shape[0] > drag.DENSE_EXACT_MAX:
        drag.check_expm_cost(A, float(t), "the frozen exact solution")
    return spla.expm_multiply(-float(t) * A, v0)


def frozen_trajectory(A, mass, v0, times):
    """exp(-A t) v0 for each of ``times``: [n_t, n]; ``mass`` is the diagonal of M in A = M^-1 L.

    The method is chosen by size, so the cost is bounded at any stiffness:
    up to ``drag.DENSE_EXACT_MAX`` unknowns one symmetric eigendecomposition
    (``drag.frozen_modes``) serves every time, exact whatever K t; larger
    systems march through the sorted times by expm_multiply, refused with
    ``drag.TooCostly`` when ||A t_max||_1 exceeds ``drag.EXPM_NORM_MAX``.
    """
    times = np.asarray(times, dtype=float)
    v0 = np.asarray(v0, dtype=float)
    out = np.empty((times.size, v0.size))
    if A.shape[0] <= drag.DENSE_EXACT_MAX:
        modes = drag.frozen_modes(A, mass)
        for k, t in enumerate(times):
            out[k] = drag.frozen_propagate(modes, v0, t)
        return out
    drag.check_expm_cost(A, float(times.max(initial=0.0)), "the frozen exact solution")
    v, now = v0, 0.0
    for k in np.argsort(times, kind="stable"):
        if times[k] != now:
            v, now = spla.expm_multiply(-(times[k] - now) * A, v), times[k]
        out[k] = v
    return out
