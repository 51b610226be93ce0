"""Relaxed ("glass") particle sets: the disordered, uniform set-up SPH users run on.

A glass here is a minimum of

    U(x) = sum_{a < b} dx^D W(|x_a - x_b|, h)                                    (*)

over the positions of n^D particles in a periodic box: the energy E = sum_a m_a u_a of a gas
with P = kappa rho^2 (u = kappa rho, rho = sum_b m_b W_ab), whose SPH acceleration is
-sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2) grad_a W_ab = -2 kappa sum_b m_b grad_a W_ab: the
particles are pushed apart by that pressure, and the minimiser's damping takes the motion out,
until the density is uniform.  At a minimum every particle has

    sum_b grad_a W_ab = 0,                                                       (**)

the property that makes a lattice an equilibrium.  It makes the uniform dusty medium on the
glass an equilibrium of Monaghan's (1997) equations as well, with uniform rhohat and theta
and the dust on the gas's sites (``layout.interleave: coincident``): with rhohat_a = R_g the
gas-gas sum of (2.18) is -(2 c^2 m / R_g) sum_b grad_a W_ab; with uniform theta the gas-dust
sum of (2.18) and the sum of (2.19) are sums of grad W over the other phase's particles, which
are the gas's own sites, so all three vanish by (**) (the coincident partner adds
grad W(0) = 0), and drag vanishes at rest.

Why coincident.  The dust of (2.19) has no pressure of its own: it is pushed down the SPH
estimate of the gas pressure gradient, which on a disordered set is not zero for a uniform
pressure.  At rest the dust can only sit where the gas's kernel sum sum_a W(x - x_a) is
stationary.  On a relaxed glass those points are few (measured on 32^2 glasses: 5.8, 2.7 and
0.74 per particle at h/dx = 1.2, 1.5, 2, minima, saddles and maxima together): a dust glass of
its own (independent of the gas) starts with static forces far above a linear wave's (velocities
35 times the wave's amplitude within 0.4 time units at 32^2, h = 1.2 dx), and dust relaxed into
the minima piles up in them (78 % sharing a minimum at h = 1.2 dx).  The gas's own sites are
stationary points of every phase's sums at once, and the only set of them as numerous and
as uniform as the dust.  The price is the coincident layout's: the gas-dust pair at r = 0
carries no drag in (2.17) ((v.r) r = 0), so the summed drag rate is short by about dx^D W(0)
(0.68 of the continuum's at h = 1.2 dx in 2D, ``studies.lattice.glass_drag_sum``); and a dust
particle on its gas partner sits near a maximum of the gas's kernel sum, so the relative
displacement of the phases is unstable, as on the 2D lattices at h = 1.2 dx (staggered or
coincident: the optical mode of ``theory.lattice``, 0.8, 2.2 and 5.0 c/L at 32, 64 and 128 per
side coincident): measured on a 64^2 glass from rest, 1.8 c/L.

Which h.  In 2D the M4 kernel's Fourier transform is negative at some |k| (the pairing
instability, Dehnen & Aly 2012, MNRAS 425, 1068): minimising (*) pairs the particles at
h/dx >= 1.3 (0.4-0.8 % of them at 1.3, 80 % at 1.4, 94-100 % at 1.5 and 2, on 32^2 and 64^2
glasses), and :func:`relax` refuses such a glass.  h = 1.2 dx (and below) relaxes without a pair.

How it is made (:func:`relax`), deterministic for a seed: n^D points uniform at random in the box
(``numpy.random.default_rng(seed)``: no memory of any lattice; a start with one random point
per lattice cell relaxes to a glass that keeps weak Bragg peaks there, a structure factor of
3-12 at 2 pi / dx along the axes against about 1 elsewhere), then (*) minimised by L-BFGS
(Nocedal 1980, the two-loop recursion with memory ``MEMORY``, Armijo backtracking) until every
particle's residual |sum_b dx^D grad_a W_ab| is below ``force_tol`` / h (the pressure
acceleration of the isothermal run is 2 c^2 times it: see ``DEFAULT_FORCE_TOL``).  The density
measure is the relative rms deviation of the summation density sum_b dx^D W_ab from its mean
(``density_rms``; its maximum, ``density_max``, beside it): uniform to 1 % is the bar
(``DENSITY_RMS_BAR``), reached at 0.3-0.6 % on 32^2 glasses at h/dx = 1.2-2.

File format (:func:`write_glass`, :func:`read_glass`): UTF-8 text, deterministic bytes.  The
first line ``# dustysph glass 1``; then ``# key: value`` lines (dim, n, h_over_dx, seed,
force_tol and the relaxation's statistics, JSON values, sorted); then the header ``x,y[,z]``
and one row per particle, coordinates in units of the box side (in [0, 1)), written with
``repr`` (they read back bit for bit).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import kernel
from .pairs import HAVE_NUMBA, Box, self_pairs

FORMAT = "# dustysph glass 1"
# Residual of (**) at which the minimisation stops, as max_a |sum_b dx^D grad_a W_ab| h.  The
# isothermal run's pressure acceleration is 2 c^2 times sum_b dx^D grad_a W_ab, so the residual
# acceleration is 2e-9 c^2/h; a dusty wave of amplitude A = 1e-4 c accelerates the gas by about
# A c k = 2 pi A (h / L) c^2/h = 6e-6 c^2/h at h/L = 0.01 (128 per side): 3e-4 of it.
DEFAULT_FORCE_TOL = 1e-9
DENSITY_RMS_BAR = 0.01   # the brief's bar: the summation density uniform to 1 % (rms)
MEMORY = 10              # L-BFGS memory
SKIN = 0.3               # Verlet skin of the candidate pairs, in h
ROUNDOFF = 1e-12         # relative change of U below which the line search trusts the gradient alone
# A pair closer than this (in dx) has collapsed: on relaxed glasses without pairing the nearest
# neighbour is 0.6-0.75 dx away; paired particles sit 1e-14 dx apart.
PAIR_BAR = 0.3


@dataclass(frozen=True)
class Glass:
    """A relaxed particle set in the unit box [0, 1)^D (scale it to the domain).

    x    : [n^D, D] positions
    meta : how it was made (dim, n, h_over_dx, seed, force_tol) and what it reached
           (iterations, force_residual, density_rms, density_max)
    """

    x: np.ndarray
    meta: dict = field(default_factory=dict)


def _unit_box(dim: int) -> Box:
    return Box(np.zeros(dim), np.ones(dim), periodic=True)


def _scatter(index: np.ndarray, values: np.ndarray, n: int) -> np.ndarray:
    """out[i] = sum of values[p] over index[p] = i, [n] or [n, D] (np.bincount: deterministic)."""
    if values.ndim == 1:
        return np.bincount(index, weights=values, minlength=n)
    return np.stack([np.bincount(index, weights=values[:, d], minlength=n) for d in range(values.shape[1])], axis=1)


def energy_numpy(x: np.ndarray, ci: np.ndarray, cj: np.ndarray, h: float, dx: float):
    """(U, grad U [n, D]) of (*) over the candidate pairs (ci < cj), those with r < 2h counted:
    the oracle of :func:`energy`.  Minimum image in the unit box."""
    dim = x.shape[1]
    d = x[ci] - x[cj]
    d -= np.round(d)
    r = np.sqrt((d * d).sum(1))
    keep = r < kernel.SUPPORT * h
    i, j, d, r = ci[keep], cj[keep], d[keep], r[keep]
    V = dx**dim
    U = V * float(np.sum(kernel.W(r, h, dim)))
    f = (V * kernel.F(r, h, dim))[:, None] * d        # dx^D grad_a W_ab
    n = x.shape[0]
    return U, _scatter(i, f, n) - _scatter(j, f, n)


if HAVE_NUMBA:  # pragma: no branch - the numpy path is the oracle (tests compare the two)
    import numba

    @numba.njit(cache=True)
    def _energy_compiled(x, ci, cj, h, sigma, V, grad):  # pragma: no cover - compiled
        n, dim = x.shape
        for a in range(n):
            for c in range(dim):
                grad[a, c] = 0.0
        U = 0.0
        support = 2.0 * h
        hd = h**dim
        d = np.empty(dim)
        for p in range(ci.size):
            a, b = ci[p], cj[p]
            r2 = 0.0
            for c in range(dim):
                t = x[a, c] - x[b, c]
                t -= np.floor(t + 0.5)      # minimum image, as np.round except at exact halves
                d[c] = t
                r2 += t * t
            r = np.sqrt(r2)
            if r >= support:
                continue
            q = r / h
            if q < 1.0:
                w = 1.0 - 1.5 * q * q + 0.75 * q * q * q
                fq = -3.0 + 2.25 * q
            else:
                w = 0.25 * (2.0 - q) ** 3
                fq = -0.75 * (2.0 - q) ** 2 / q
            U += V * sigma * w / hd
            F = V * sigma * fq / (hd * h * h)
            for c in range(dim):
                grad[a, c] += F * d[c]
                grad[b, c] -= F * d[c]
        return U


def energy(x: np.ndarray, ci: np.ndarray, cj: np.ndarray, h: float, dx: float, fast: bool = True):
    """(U, grad U) of (*): compiled when numba is present (equal to :func:`energy_numpy` to round-off)."""
    if fast and HAVE_NUMBA:
        grad = np.empty_like(x)
        U = _energy_compiled(np.ascontiguousarray(x), ci.astype(np.int64), cj.astype(np.int64), float(h),
                             kernel.SIGMA[x.shape[1]], float(dx ** x.shape[1]), grad)
        return U, grad
    return energy_numpy(x, ci, cj, h, dx)


class _Candidates:
    """Pairs within 2h + skin (a Verlet list), searched again once a particle has moved skin/2."""

    def __init__(self, h: float, dim: int):
        self.radius = (kernel.SUPPORT + SKIN) * h
        self.skin = SKIN * h
        self.box = _unit_box(dim)
        self.ref = None

    def pairs(self, x: np.ndarray):
        if self.ref is not None:
            d = x - self.ref
            d -= np.round(d)
            if float(np.sqrt((d * d).sum(1)).max()) <= 0.5 * self.skin:
                return self.i, self.j
        p = self_pairs(x, self.radius, self.box)
        self.i, self.j, self.ref = p.i.astype(np.int64), p.j.astype(np.int64), x.copy()
        return self.i, self.j


def _lbfgs(x0: np.ndarray, fun, tol: float, max_iter: int):
    """Minimise fun(x) -> (U, grad) over x [n, D] in the unit box by L-BFGS (Nocedal 1980).

    The two-loop recursion with the last MEMORY steps, the initial Hessian scaled by
    s.y / y.y, and Armijo backtracking (c1 = 1e-4, halving) from the unit step; the positions
    are wrapped into the box after each step (U is periodic).  Stops when max_a |grad_a| <= tol.
    Returns (x, iterations, max_a |grad_a|).
    """
    x = np.mod(x0, 1.0)
    U, g = fun(x)
    S, Y = [], []
    for it in range(max_iter):
        gmax = float(np.sqrt((g * g).sum(1)).max())
        if gmax <= tol:
            return x, it, gmax
        q = g.ravel().copy()
        alphas = []
        for s, y in zip(reversed(S), reversed(Y)):
            a = float(s @ q) / float(y @ s)
            alphas.append(a)
            q -= a * y
        if S:
            q *= float(S[-1] @ Y[-1]) / float(Y[-1] @ Y[-1])
        else:
            q *= 1e-3 / max(gmax, 1e-300)   # a first step of at most 1e-3 of the box
        for (s, y), a in zip(zip(S, Y), reversed(alphas)):
            b = float(y @ q) / float(y @ s)
            q += (a - b) * s
        p = -q.reshape(x.shape)
        slope = float(g.ravel() @ p.ravel())
        if slope >= 0.0:  # not a descent direction: forget the memory, go down the gradient
            S, Y = [], []
            p = -g * (1e-3 / max(gmax, 1e-300))
            slope = float(g.ravel() @ p.ravel())
        step = 1.0
        for _ in range(40):
            x1 = np.mod(x + step * p, 1.0)
            U1, g1 = fun(x1)
            if U1 <= U + 1e-4 * step * slope:
                break
            # Near the minimum U changes by less than its round-off (|U| eps per pair): accept a
            # step that does not overshoot the minimum along p by more than half the slope.
            if abs(U1 - U) <= ROUNDOFF * abs(U) and float(g1.ravel() @ p.ravel()) <= -0.5 * slope:
                break
            step *= 0.5
        else:
            return x, it, gmax  # no decrease and no descent left: the minimum within round-off
        s = (step * p).ravel()
        y = (g1 - g).ravel()
        if float(s @ y) > 0.0:
            S.append(s)
            Y.append(y)
            if len(S) > MEMORY:
                S.pop(0)
                Y.pop(0)
        x, U, g = x1, U1, g1
    gmax = float(np.sqrt((g * g).sum(1)).max())
    return x, max_iter, gmax


def summation_density(x: np.ndarray, h: float, dx: float) -> np.ndarray:
    """sum_b dx^D W_ab (b = a included) in the unit box: 1 on a uniform set."""
    dim = x.shape[1]
    p = self_pairs(x, kernel.SUPPORT * h, _unit_box(dim))
    w = kernel.W(p.r, h, dim)
    rho = np.full(x.shape[0], kernel.W(np.zeros(1), h, dim)[0])
    np.add.at(rho, p.i, w)
    np.add.at(rho, p.j, w)
    return rho * dx**dim


def nearest_neighbour(x: np.ndarray) -> np.ndarray:
    """Each particle's distance to its nearest neighbour in the unit box, [n]."""
    from scipy.spatial import cKDTree

    d, _ = cKDTree(np.mod(x, 1.0), boxsize=1.0).query(np.mod(x, 1.0), k=2)
    return d[:, 1]


def paired_fraction(x: np.ndarray, dx: float) -> float:
    """The fraction of particles with a neighbour closer than PAIR_BAR dx (paired by the M4 pairing instability)."""
    return float(np.mean(nearest_neighbour(x) < PAIR_BAR * dx))


def relax(n: int, h_over_dx: float, seed: int = 0, dim: int = 2, force_tol: float = DEFAULT_FORCE_TOL,
          max_iter: int = 20000, fast: bool = True, refuse: bool = True) -> Glass:
    """The glass of n^D particles in the unit box: a minimum of (*) at h = h_over_dx / n (module docstring).

    Raises RuntimeError when particles have paired, when (**) is not reached to ``force_tol`` within
    ``max_iter`` iterations, or the summation density is not uniform to DENSITY_RMS_BAR rms; with
    ``refuse=False`` it returns the minimum found instead, its statistics in ``meta`` (to measure how
    far from a glass it is: the pairing study).
    """
    if dim not in (2, 3):
        raise ValueError(f"glass.relax: dim must be 2 or 3, got {dim}")
    dx = 1.0 / n
    h = h_over_dx * dx
    if (kernel.SUPPORT + SKIN) * h >= 0.5:
        raise ValueError(f"glass.relax: the kernel support 2h = {2 * h:g} is not well under half the box")
    x0 = np.random.default_rng(seed).uniform(0.0, 1.0, size=(n**dim, dim))
    cand = _Candidates(h, dim)
    x, iterations, gmax = _lbfgs(x0, lambda x: energy(x, *cand.pairs(x), h, dx, fast), force_tol / h, max_iter)
    rho = summation_density(x, h, dx)
    dev = rho / rho.mean() - 1.0
    meta = {"dim": dim, "n": n, "h_over_dx": float(h_over_dx), "seed": int(seed), "force_tol": float(force_tol),
            "iterations": iterations, "force_residual": gmax * h,
            "density_rms": float(np.sqrt(np.mean(dev * dev))), "density_max": float(np.abs(dev).max()),
            "nearest_min": nearest_neighbour(x).min() / dx, "paired_fraction": paired_fraction(x, dx)}
    if not refuse:
        return Glass(x, meta)
    if meta["paired_fraction"] > 0.0:
        raise RuntimeError(f"glass.relax: {100 * meta['paired_fraction']:.3g} % of the particles have paired (a "
                           f"neighbour within {PAIR_BAR} dx; the M4 pairing instability at h/dx = {h_over_dx:g} in "
                           f"{dim}D): no glass at this h/dx")
    if gmax * h > force_tol:
        raise RuntimeError(f"glass.relax: (**) reached only {gmax * h:.3g} (asked {force_tol:g}) in {iterations} "
                           "iterations")
    if meta["density_rms"] > DENSITY_RMS_BAR:
        raise RuntimeError(f"glass.relax: summation density uniform to {meta['density_rms']:.3g} rms, above "
                           f"{DENSITY_RMS_BAR}")
    return Glass(x, meta)


# ------------------------------------------------------------------ the file

META_KEYS = ("dim", "n", "h_over_dx", "seed", "force_tol")


def glass_bytes(g: Glass) -> bytes:
    """The file of a glass (module docstring): the same glass gives the same bytes."""
    lines = [FORMAT]
    for key in sorted(g.meta):
        lines.append(f"# {key}: {json.dumps(g.meta[key], sort_keys=True)}")
    dim = g.x.shape[1]
    lines.append(",".join("xyz"[:dim]))
    lines.extend(",".join(repr(float(v)) for v in row) for row in g.x)
    return ("\n".join(lines) + "\n").encode("utf-8")


def write_glass(path, g: Glass) -> None:
    """Write a glass file atomically (``io.atomic_write_bytes``)."""
    from .io import atomic_write_bytes

    atomic_write_bytes(Path(path), glass_bytes(g))


class GlassFileError(ValueError):
    """A glass file that cannot be read."""


def read_glass(path) -> Glass:
    """A glass file back (bit for bit); GlassFileError (one line) when it is not one."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise GlassFileError(f"cannot read {path}: {getattr(exc, 'strerror', None) or exc}") from None
    lines = text.splitlines()
    if not lines or lines[0] != FORMAT:
        raise GlassFileError(f"{path} is not a dustysph glass file (its first line is not {FORMAT!r})")
    meta, k = {}, 1
    while k < len(lines) and lines[k].startswith("# "):
        key, _, value = lines[k][2:].partition(": ")
        try:
            meta[key] = json.loads(value)
        except json.JSONDecodeError:
            raise GlassFileError(f"{path}, line {k + 1}: the value of {key!r} is not JSON") from None
        k += 1
    missing = [m for m in META_KEYS if m not in meta]
    if missing:
        raise GlassFileError(f"{path} lacks the header key {missing[0]!r}")
    try:
        dim, count = int(meta["dim"]), int(meta["n"]) ** int(meta["dim"])
    except (TypeError, ValueError):
        raise GlassFileError(f"{path}: dim and n must be integers") from None
    if dim not in (2, 3) or k >= len(lines) or lines[k] != ",".join("xyz"[:dim]):
        raise GlassFileError(f"{path}, line {k + 1}: expected the header {','.join('xyz'[:max(dim, 1)])} of dim 2 or 3")
    rows = lines[k + 1:]
    if len(rows) != count:
        raise GlassFileError(f"{path} holds {len(rows)} particles, not the {count} of n = {meta['n']} in {dim}D")
    try:
        x = np.array([[float(v) for v in row.split(",")] for row in rows])
    except ValueError:
        raise GlassFileError(f"{path}: a coordinate is not a number") from None
    if x.shape != (count, dim):
        raise GlassFileError(f"{path}: every row must hold {dim} coordinates")
    if not np.all((x >= 0.0) & (x < 1.0)):
        raise GlassFileError(f"{path}: coordinates must lie in [0, 1)")
    return Glass(x, meta)
