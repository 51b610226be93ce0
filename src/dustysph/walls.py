"""Rigid walls at the ends of a non-periodic axis: hydrostatic mirror ghosts.

Monaghan (1997), section 7, puts the gas of the falling-layer test between
rigid walls at x = 0 and x = 1 but does not say how they are made.  This
module makes them with *mirror ghost* gas particles.  Every real gas particle
a within the kernel support 2h of a wall, at distance d from it, gets a
ghost at the mirror point (x_w - d below the lower wall, x_w + d above the
upper one) with

    v_ghost      = -v_a                  (no flow through the wall),
    theta_ghost  = theta_a,
    rhohat_ghost = rhohat_a exp(+-2 lambda d),
    m_ghost      = m_a exp(+-2 lambda d) (so m/rhohat, the particle's volume, is mirrored),

with the + sign at the lower wall, - at the upper, and lambda = g/c^2 the
inverse scale height of the isothermal atmosphere (7.8).  The ghost pressure
P = c^2 rhohat/theta is then the real particle's pressure continued
hydrostatically across the wall, P(x_w - d) = P(x_w + d) e^{2 lambda d},
which is exact for (7.8); with lambda = 0 this is the plain mirror.

Why mirror ghosts, and why the hydrostatic factor:

* ghosts enter the same symmetric pair sums (2.18), (2.5) as real particles,
  so the wall force is a sum of pair forces, its impulse is measurable
  (``Model`` accumulates it in ``counters['wall_impulse']``) and the
  momentum budget closes to round-off;
* a pressure perturbation is mirrored evenly and the velocity oddly, the
  reflection conditions of a rigid wall for sound;
* a plain mirror makes the pressure even about the wall, i.e. a zero
  pressure gradient there, so the first few particles would not be held up
  against gravity and the atmosphere would start to move; the hydrostatic
  factor removes that error (the tests measure both).

In 2D and 3D a wall is a plane normal to one axis (``MirrorWalls.axis``);
ghosts are mirrored along that axis and keep the other coordinates (a
periodic axis along the wall wraps them like real particles).  Walls on
several axes (:class:`Walls`) are applied one axis after the other, so the
ghosts of the first axis get ghosts at the second (the corner images).  The
hydrostatic factor belongs to the axis of gravity (the last axis); walls
normal to the other axes are plain mirrors.

Notes: only the gas gets ghosts (the model's pressure and continuity sums
between gas particles); dust within 2h of a wall sees no image.  The falling
layer never comes that close in the paper's test.  Particles that cross a
wall are reflected by :meth:`MirrorWalls.enforce`; the momentum this changes
is kept in ``reflection_impulse`` (zero in every test run so far).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .state import Phase

try:  # the compiled ghosts are an optional extra; the numpy expressions are their oracle
    import numba

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised on machines without numba
    HAVE_NUMBA = False


@dataclass(frozen=True)
class MirrorWalls:
    """Rigid walls at x_axis = lo and x_axis = hi made of hydrostatic mirror ghosts.

    lo, hi : wall positions
    radius : kernel support 2h; real particles closer than this to a wall get a ghost
    lam    : g/c^2, the hydrostatic extrapolation factor (0 for a plain mirror)
    axis   : the axis the walls are normal to (0 in 1D)
    """

    lo: float
    hi: float
    radius: float
    lam: float = 0.0
    axis: int = 0
    counters: dict = field(default_factory=lambda: {"reflection_impulse": 0.0, "reflections": 0},
                           compare=False)

    def ghosts(self, gas: Phase) -> Phase:
        """The ghost particles of ``gas`` (lower wall first), as a Phase."""
        ax = self.axis
        x = gas.x[:, ax]
        d_lo, d_hi = x - self.lo, self.hi - x
        near_lo = np.flatnonzero(d_lo < self.radius)
        near_hi = np.flatnonzero(d_hi < self.radius)
        idx = np.concatenate([near_lo, near_hi])
        x_ghost = np.concatenate([self.lo - d_lo[near_lo], self.hi + d_hi[near_hi]])
        factor = np.exp(2.0 * self.lam * np.concatenate([d_lo[near_lo], -d_hi[near_hi]]))
        pos = gas.x[idx].copy()
        pos[:, ax] = x_ghost
        vel = gas.v[idx].copy()
        vel[:, ax] = -vel[:, ax]
        return Phase(x=pos, v=vel, m=gas.m[idx] * factor, rhohat=gas.rhohat[idx] * factor,
                     theta=gas.theta[idx].copy())

    def extend(self, gas: Phase, fast: bool = True) -> tuple[Phase, int]:
        """(gas with its ghosts appended, number of real particles).

        ``fast``: two compiled passes when numba is present (a 1D column's step extends its gas three
        times, and the two dozen small numpy calls of :meth:`ghosts` were a sixth of the step); the same
        arithmetic, and numpy's exp for the hydrostatic factor, so the same bits as the numpy path, its oracle.
        """
        if fast and HAVE_NUMBA and gas.x.dtype == np.float64:
            return self._extend_compiled(gas), gas.n
        g = self.ghosts(gas)
        full = Phase(x=np.concatenate([gas.x, g.x]), v=np.concatenate([gas.v, g.v]),
                     m=np.concatenate([gas.m, g.m]), rhohat=np.concatenate([gas.rhohat, g.rhohat]),
                     theta=np.concatenate([gas.theta, g.theta]))
        return full, gas.n

    def _extend_compiled(self, gas: Phase) -> Phase:
        x = np.ascontiguousarray(gas.x, dtype=float)
        idx, d, n_lo = _near_walls(x, self.axis, float(self.lo), float(self.hi), float(self.radius))
        factor = np.exp(2.0 * self.lam * d)  # (numpy's exp, as in ``ghosts``)
        arrays = (np.ascontiguousarray(gas.v, dtype=float), np.ascontiguousarray(gas.m, dtype=float),
                  np.ascontiguousarray(gas.rhohat, dtype=float), np.ascontiguousarray(gas.theta, dtype=float))
        return Phase(*_with_ghosts(x, *arrays, idx, n_lo, factor, self.axis, float(self.lo), float(self.hi)))

    def enforce(self, p: Phase) -> Phase:
        """Reflect particles that crossed a wall (position mirrored, normal velocity reversed)."""
        ax = self.axis
        x = p.x[:, ax]
        out = (x < self.lo) | (x > self.hi)
        if not out.any():
            return p
        pos, vel = p.x.copy(), p.v.copy()
        pos[:, ax] = np.where(x < self.lo, 2.0 * self.lo - x, np.where(x > self.hi, 2.0 * self.hi - x, x))
        vel[out, ax] = -vel[out, ax]
        self.counters["reflection_impulse"] += float((p.m[out] * (vel[out, ax] - p.v[out, ax])).sum())
        self.counters["reflections"] += int(out.sum())
        return p.with_(x=pos, v=vel)


@dataclass(frozen=True)
class Walls:
    """Walls on several axes: ``MirrorWalls`` applied one axis after the other (ghosts of ghosts at corners)."""

    walls: tuple

    def extend(self, gas: Phase) -> tuple[Phase, int]:
        full = gas
        for w in self.walls:
            full, _ = w.extend(full)
        return full, gas.n

    def enforce(self, p: Phase) -> Phase:
        for w in self.walls:
            p = w.enforce(p)
        return p

    @property
    def counters(self) -> dict:
        """Reflections summed over the axes; reflection_impulse is per axis ([dim] along the walls' axes)."""
        return {"reflections": sum(w.counters["reflections"] for w in self.walls),
                "reflection_impulse": {w.axis: w.counters["reflection_impulse"] for w in self.walls}}


if HAVE_NUMBA:

    @numba.njit(cache=True)
    def _near_walls(x, ax, lo, hi, radius):  # pragma: no cover - compiled
        """``ghosts``' selection: the particles within ``radius`` of the lower wall, then of the upper one
        (each in index order), their signed distances (d_lo, then -d_hi) for the hydrostatic factor, and how
        many are the lower wall's."""
        n = x.shape[0]
        k = 0
        for a in range(n):
            k += (x[a, ax] - lo) < radius
        for a in range(n):
            k += (hi - x[a, ax]) < radius
        idx = np.empty(k, dtype=np.int64)
        d = np.empty(k)
        k = 0
        for a in range(n):
            d_lo = x[a, ax] - lo
            if d_lo < radius:
                idx[k] = a
                d[k] = d_lo
                k += 1
        n_lo = k
        for a in range(n):
            d_hi = hi - x[a, ax]
            if d_hi < radius:
                idx[k] = a
                d[k] = -d_hi
                k += 1
        return idx, d, n_lo

    @numba.njit(cache=True)
    def _with_ghosts(x, v, m, rhohat, theta, idx, n_lo, factor, ax, lo, hi):  # pragma: no cover - compiled
        """The gas and its ghosts appended (``extend`` of ``ghosts``): ghost g of particle idx[g] at the mirror
        point (lo - d_lo for the first n_lo, the lower wall's; hi + d_hi after), its normal velocity reversed,
        its mass and rhohat times factor[g], its theta kept."""
        n, dim = x.shape
        k = idx.size
        X = np.empty((n + k, dim))
        V = np.empty((n + k, dim))
        M = np.empty(n + k)
        R = np.empty(n + k)
        T = np.empty(n + k)
        X[:n] = x
        V[:n] = v
        M[:n] = m
        R[:n] = rhohat
        T[:n] = theta
        for g in range(k):
            a = idx[g]
            for c in range(dim):
                X[n + g, c] = x[a, c]
                V[n + g, c] = v[a, c]
            if g < n_lo:
                X[n + g, ax] = lo - (x[a, ax] - lo)
            else:
                X[n + g, ax] = hi + (hi - x[a, ax])
            V[n + g, ax] = -v[a, ax]
            M[n + g] = m[a] * factor[g]
            R[n + g] = rhohat[a] * factor[g]
            T[n + g] = theta[a]
        return X, V, M, R, T


def walls_for(lo, hi, axes, radius: float, lam: float = 0.0, gravity_axis: int | None = None):
    """The walls of a domain [lo, hi] on the given axes: one ``MirrorWalls``, or ``Walls`` for several.

    ``lam`` (the hydrostatic factor) applies to the walls normal to ``gravity_axis`` only.
    """
    walls = tuple(MirrorWalls(float(lo[a]), float(hi[a]), radius, lam if a == gravity_axis else 0.0, axis=a)
                  for a in axes)
    return walls[0] if len(walls) == 1 else Walls(walls)

if HAVE_NUMBA:  # the paper schemes' loops compiled ahead of time, where built (dustysph.ahead)
    from . import ahead

    ahead.install(globals())
