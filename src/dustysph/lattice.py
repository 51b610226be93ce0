"""Where particles sit, in 1, 2 and 3 dimensions: the domain, lattices, offsets, jitter.

The number of dimensions is data (``domain.dim``), never a copy of the code:
every function here returns positions shaped [n, dim].

* The domain is the box [xmin, xmax]^dim, or per-axis bounds when ``xmin``
  and ``xmax`` are lists; each axis is periodic or not (``domain.periodic``,
  one switch or a list).
* A lattice of n particles per side has the spacing dp = (longest side) / n,
  and every side must be a whole number of spacings (so the lattice tiles a
  periodic box exactly).  In 1D that is the n sites of spacing L/n of
  Monaghan (1997), section 5.
* A lattice may be offset by a fraction of the spacing along each axis (the
  dust relative to the gas: ``layout.interleave`` or ``layout.offset``), and
  every particle may be displaced by a random fraction of the spacing
  (``layout.jitter``, seeded by ``layout.seed``): uniform in
  [-jitter/2, jitter/2] dp along each axis, independently per particle.
* Or the particles start on a glass (``layout.kind: glass``, :func:`glass_sites`): a relaxed
  disordered set of n^dim particles per phase (``glass``), read from ``layout.glass_file`` or
  relaxed when the case is built, scaled from the unit box to the (cubic, periodic) domain.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .case import CaseError, per_axis
from .pairs import Box

# A side is a whole number of spacings when it is within this relative amount of one (round-off of L/dp).
WHOLE = 1e-9


@dataclass(frozen=True)
class Domain:
    """The box [lo, hi] per axis and which axes are periodic.

    lo, hi   : [dim] bounds
    periodic : [dim] bool
    """

    lo: np.ndarray
    hi: np.ndarray
    periodic: np.ndarray

    @property
    def dim(self) -> int:
        return int(self.lo.size)

    @property
    def length(self) -> np.ndarray:
        return self.hi - self.lo

    def pair_box(self, radius: float) -> Box | None:
        """The box of the pair search (``pairs.Box``), or None when no axis is periodic.

        ``pairs.Box`` wraps every axis or none.  When only some axes are
        periodic, each other axis is given a period longer than the domain by
        three kernel supports (1.5 on each side): particles within one support
        of the domain (real ones and wall ghosts alike) are then at least one
        support apart across that period, so no pair forms across it and the
        pairs are exactly those of a box periodic on its periodic axes alone.
        """
        if not self.periodic.any():
            return None
        pad = np.where(self.periodic, 0.0, 1.5 * radius)
        return Box(self.lo - pad, self.hi + pad, periodic=True)

    def wrap(self, x: np.ndarray) -> np.ndarray:
        """Positions wrapped into the box along the periodic axes."""
        if not self.periodic.any():
            return x
        wrapped = self.lo + np.mod(x - self.lo, self.length)
        return np.where(self.periodic, wrapped, x)


def domain(doc: dict) -> Domain:
    """The domain of a resolved case document (``case.doc``)."""
    dom = doc["domain"]
    dim = dom["dim"]
    return Domain(np.array(per_axis(dom["xmin"], dim), dtype=float), np.array(per_axis(dom["xmax"], dim), dtype=float),
                  np.array(per_axis(dom["periodic"], dim), dtype=bool))


def vector(value, dim: int) -> np.ndarray:
    """A velocity (``gas.v0``, ``dust.v0``) as [dim]: a number is along x, a list gives every component."""
    if isinstance(value, (list, tuple, np.ndarray)):
        return np.asarray(value, dtype=float).reshape(dim)
    out = np.zeros(dim)
    out[0] = float(value)
    return out


def spacing(dom: Domain, n: int, key: str = "gas.n") -> tuple[float, np.ndarray]:
    """(dp, per-axis counts) of a lattice with n particles along the longest side.

    Refused (CaseError on ``key``) when a side is not a whole number of spacings.
    """
    L = dom.length
    dp = float(L.max()) / n
    counts = L / dp
    whole = np.rint(counts)
    bad = np.flatnonzero((np.abs(counts - whole) > WHOLE * np.maximum(counts, 1.0)) | (whole < 1))
    if bad.size:
        a = int(bad[0])
        raise CaseError(key, f"= {n} per side gives the spacing {dp:.6g}, and side {a} of the domain "
                             f"(length {L[a]:.6g}) is {counts[a]:.6g} spacings, not a whole number: choose n or the "
                             "domain bounds so that every side is a whole number of spacings")
    return dp, whole.astype(np.int64)


def sites(dom: Domain, dp: float, counts: np.ndarray, placement: str = "cell_centred",
          offset=0.0) -> np.ndarray:
    """The lattice sites [prod(counts), dim]: lo + (i + c + offset) dp per axis, c = 1/2 (cell_centred) or 0.

    ``offset`` is a fraction of the spacing, one number for every axis or one per axis.  Sites
    moved past the upper end of a periodic axis are wrapped into the box.  Axis 0 varies
    slowest (in 1D: the sites in increasing x).
    """
    c = 0.5 if placement == "cell_centred" else 0.0
    off = np.broadcast_to(np.asarray(offset, dtype=float), (dom.dim,))
    axes = [dom.lo[a] + (np.arange(counts[a]) + c + off[a]) * dp for a in range(dom.dim)]
    grid = np.meshgrid(*axes, indexing="ij")
    x = np.stack([g.ravel() for g in grid], axis=1)
    return dom.wrap(x)


def dust_offset(doc: dict) -> np.ndarray:
    """The dust lattice's offset from the gas lattice, in spacings, per axis: ``layout.offset`` when
    given (a number is along x), else half a spacing along every axis (``staggered``) or none."""
    dim = doc["domain"]["dim"]
    given = doc["layout"]["offset"]
    if given is not None:
        return vector(given, dim)
    return np.full(dim, 0.5 if doc["layout"]["interleave"] == "staggered" else 0.0)


def jittered(x: np.ndarray, dp: float, fraction: float, rng: np.random.Generator) -> np.ndarray:
    """x displaced by uniform random fractions of the spacing in [-fraction/2, fraction/2] along each axis."""
    if fraction == 0.0 or x.size == 0:
        return x
    return x + (rng.uniform(-0.5, 0.5, size=x.shape) * fraction) * dp


def glass_of(doc: dict):
    """The ``glass.Glass`` a resolved case document asks for (``layout.kind: glass``).

    From ``layout.glass_file`` when given, checked against the case (domain.dim, gas.n,
    kernel.h_factor, layout.seed: CaseError on layout.glass_file naming the first that
    differs); else relaxed now (``glass.relax``).
    """
    from . import glass

    want = {"dim": doc["domain"]["dim"], "n": doc["gas"]["n"], "h_over_dx": float(doc["kernel"]["h_factor"]),
            "seed": doc["layout"]["seed"]}
    keys = {"dim": "domain.dim", "n": "gas.n", "h_over_dx": "kernel.h_factor", "seed": "layout.seed"}
    path = doc["layout"]["glass_file"]
    if path is None:
        try:
            return glass.relax(want["n"], want["h_over_dx"], want["seed"], want["dim"])
        except (ValueError, RuntimeError) as exc:
            raise CaseError("layout.kind", f"no glass for this case: {exc}") from None
    try:
        g = glass.read_glass(path)
    except glass.GlassFileError as exc:
        raise CaseError("layout.glass_file", str(exc)) from None
    for key, value in want.items():
        if g.meta.get(key) != value:
            raise CaseError("layout.glass_file", f"{path} is the glass of {keys[key]} = {g.meta.get(key)!r}, "
                                                 f"but the case has {value!r}")
    return g


def glass_sites(doc: dict, dom: Domain) -> np.ndarray:
    """The positions [n^dim, dim] of ``layout.kind: glass``, scaled from the unit box to the (cubic) domain."""
    g = glass_of(doc)
    return dom.wrap(dom.lo + g.x * float(dom.length[0]))
