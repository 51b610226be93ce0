"""Neighbour pairs within the kernel support.

Pairs are found without an O(N^2) step: in 1D by a sorted search
(``np.searchsorted``), in 2D and 3D with ``scipy.spatial.cKDTree``.  The pair
list is an explicit value passed to every interaction, never hidden state.

In 1D, when numba is installed, one compiled pass does the sorted search, the
distance test and the canonical ordering together (``_pairs_1d_compiled``);
it returns exactly the pairs, separations and order of the numpy path, which
stays as the fallback and the test oracle (``cross_pairs(..., fast=False)``).

A pair list always comes in the canonical *first-index-major* order (sorted
by the first index, then the second); other sweep orders are permutations of
it (see :func:`order_pairs`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

try:  # the compiled 1D search is an optional extra; the numpy path is the oracle
    import numba

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised on machines without numba
    HAVE_NUMBA = False

ORDERS = ("gas_major", "dust_major", "distance", "random", "colour")


@dataclass(frozen=True)
class Box:
    """Domain [lo, hi) per dimension; ``periodic`` marks wrapped axes."""

    lo: np.ndarray  # [dim]
    hi: np.ndarray  # [dim]
    periodic: bool = False

    @property
    def length(self) -> np.ndarray:
        return self.hi - self.lo


@dataclass(frozen=True)
class PairList:
    """Pairs (i, j) of a first set A and a second set B with |r_i - r_j| < radius.

    Shapes: ``i``, ``j``, ``r`` are [n_pairs]; ``dx`` = r_i - r_j is
    [n_pairs, dim] (minimum image on periodic axes).
    """

    i: np.ndarray
    j: np.ndarray
    dx: np.ndarray
    r: np.ndarray

    def __len__(self) -> int:
        return int(self.i.size)

    def take(self, idx: np.ndarray) -> "PairList":
        return PairList(self.i[idx], self.j[idx], self.dx[idx], self.r[idx])


def _wrap(dx: np.ndarray, box: Box | None) -> np.ndarray:
    if box is None or not box.periodic:
        return dx
    L = box.length
    return dx - L * np.round(dx / L)


def _sorted_search_1d(xa: np.ndarray, xb: np.ndarray, radius: float) -> tuple[np.ndarray, np.ndarray]:
    order = np.argsort(xb, kind="stable")
    xs = xb[order]
    lo = np.searchsorted(xs, xa - radius, side="left")
    hi = np.searchsorted(xs, xa + radius, side="right")
    counts = hi - lo
    ia = np.repeat(np.arange(xa.size), counts)
    starts = np.repeat(lo - (np.cumsum(counts) - counts), counts)
    jb = order[starts + np.arange(ia.size)]
    return ia, jb


def _candidates(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None):
    """Candidate (ia, jb) index pairs, with periodic images handled."""
    dim = xa.shape[1]
    if box is not None and box.periodic and np.any(2.0 * radius >= box.length):
        raise ValueError("pairs: the kernel support 2h must be less than half the periodic box")
    if dim == 1:
        a = xa[:, 0]
        b = xb[:, 0]
        index = np.arange(b.size)
        if box is not None and box.periodic:
            lo, hi, L = box.lo[0], box.hi[0], box.length[0]
            left = b < lo + radius
            right = b >= hi - radius
            b = np.concatenate([b, b[left] + L, b[right] - L])
            index = np.concatenate([index, index[left], index[right]])
        ia, jb = _sorted_search_1d(a, b, radius)
        return ia, index[jb]
    if box is not None and box.periodic:
        L = box.length
        ta = cKDTree(np.mod(xa - box.lo, L), boxsize=L)
        tb = cKDTree(np.mod(xb - box.lo, L), boxsize=L)
    else:
        ta, tb = cKDTree(xa), cKDTree(xb)
    coo = ta.sparse_distance_matrix(tb, radius, output_type="coo_matrix")
    return coo.row.astype(np.int64), coo.col.astype(np.int64)


def _finish(xa, xb, ia, jb, radius, box) -> PairList:
    dx = _wrap(xa[ia] - xb[jb], box)
    r = np.sqrt(np.einsum("pd,pd->p", dx, dx))
    keep = r < radius
    ia, jb, dx, r = ia[keep], jb[keep], dx[keep], r[keep]
    order = np.lexsort((jb, ia))
    return PairList(ia[order], jb[order], dx[order], r[order])


if HAVE_NUMBA:

    @numba.njit(cache=True)
    def _pairs_1d_compiled(xa, xb, xs, idx, radius, L, upper):  # pragma: no cover - compiled
        """Pairs (a, j) with |xa[a] - xb[j]| < radius in canonical order.

        xs, idx: candidate positions sorted ascending and the index into xb of
        each (periodic images included); L > 0 wraps separations to the
        minimum image as ``_wrap`` does; ``upper`` keeps only j > a.
        """
        na = xa.size
        lo = np.searchsorted(xs, xa - radius, side="left")
        hi = np.searchsorted(xs, xa + radius, side="right")
        counts = np.zeros(na, np.int64)
        for a in range(na):
            c = 0
            for k in range(lo[a], hi[a]):
                jb = idx[k]
                if upper and jb <= a:
                    continue
                d = xa[a] - xb[jb]
                if L > 0.0:
                    d = d - L * np.rint(d / L)
                if np.sqrt(d * d) < radius:
                    c += 1
            counts[a] = c
        n = 0
        for a in range(na):
            n += counts[a]
        ia = np.empty(n, np.int64)
        ja = np.empty(n, np.int64)
        dx = np.empty(n)
        r = np.empty(n)
        p = 0
        for a in range(na):
            start = p
            for k in range(lo[a], hi[a]):
                jb = idx[k]
                if upper and jb <= a:
                    continue
                d = xa[a] - xb[jb]
                if L > 0.0:
                    d = d - L * np.rint(d / L)
                rr = np.sqrt(d * d)
                if rr < radius:
                    ia[p] = a
                    q = p  # insertion by j: a group is a handful of pairs, already sorted unless wrapped
                    while q > start and ja[q - 1] > jb:
                        ja[q] = ja[q - 1]
                        dx[q] = dx[q - 1]
                        r[q] = r[q - 1]
                        q -= 1
                    ja[q] = jb
                    dx[q] = d
                    r[q] = rr
                    p += 1
        return ia, ja, dx, r


def _pairs_1d_fast(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None, upper: bool) -> PairList:
    a = np.ascontiguousarray(xa[:, 0], dtype=float)
    b = np.ascontiguousarray(xb[:, 0], dtype=float)
    index = np.arange(b.size)
    L = 0.0
    if box is not None and box.periodic:
        if np.any(2.0 * radius >= box.length):
            raise ValueError("pairs: the kernel support 2h must be less than half the periodic box")
        lo, hi, L = box.lo[0], box.hi[0], float(box.length[0])
        left = b < lo + radius
        right = b >= hi - radius
        b_ext = np.concatenate([b, b[left] + L, b[right] - L])
        index = np.concatenate([index, index[left], index[right]])
    else:
        b_ext = b
    if b_ext.size > 1 and not np.all(b_ext[1:] >= b_ext[:-1]):  # a lattice is usually sorted already
        order = np.argsort(b_ext, kind="stable")
        b_ext, index = b_ext[order], index[order]
    ia, jb, dx, r = _pairs_1d_compiled(a, b, b_ext, index, float(radius), L, upper)
    return PairList(ia, jb, dx.reshape(-1, 1), r)


def cross_pairs(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None = None,
                fast: bool = True) -> PairList:
    """All pairs (a in A, b in B) closer than ``radius``; xa [na, dim], xb [nb, dim].

    ``fast`` uses the compiled 1D search when numba is present; both paths
    give identical pair lists.
    """
    if fast and HAVE_NUMBA and xa.shape[1] == 1:
        return _pairs_1d_fast(xa, xb, radius, box, upper=False)
    ia, jb = _candidates(xa, xb, radius, box)
    return _finish(xa, xb, ia, jb, radius, box)


def self_pairs(x: np.ndarray, radius: float, box: Box | None = None, fast: bool = True) -> PairList:
    """Unordered pairs (i < j) within one set closer than ``radius``."""
    if fast and HAVE_NUMBA and x.shape[1] == 1:
        return _pairs_1d_fast(x, x, radius, box, upper=True)
    ia, jb = _candidates(x, x, radius, box)
    keep = ia < jb
    return _finish(x, x, ia[keep], jb[keep], radius, box)


def brute_force_pairs(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None = None) -> PairList:
    """The O(N^2) all-pairs search: the test oracle for :func:`cross_pairs`."""
    ia, jb = np.meshgrid(np.arange(len(xa)), np.arange(len(xb)), indexing="ij")
    return _finish(xa, xb, ia.ravel(), jb.ravel(), radius, box)


def order_pairs(pairs: PairList, order: str, seed: int = 0) -> PairList:
    """Return the pairs in the named sweep order.

    gas_major : by gas index, then dust index (the canonical order);
    dust_major: by dust index, then gas index;
    distance  : by increasing separation (ties by gas, then dust index);
    random    : a permutation drawn from ``seed`` (deterministic);
    colour    : grouped by an edge colouring (pairs of one colour share no
                particle), colours in increasing order, canonical order within.
    """
    n = len(pairs)
    if order == "gas_major":
        return pairs
    if order == "dust_major":
        idx = np.lexsort((pairs.i, pairs.j))
    elif order == "distance":
        idx = np.lexsort((pairs.j, pairs.i, pairs.r))
    elif order == "random":
        idx = np.random.default_rng(seed).permutation(n)
    elif order == "colour":
        from .colouring import edge_colouring

        colour = edge_colouring(pairs.i, pairs.j)
        idx = np.lexsort((np.arange(n), colour))
    else:
        raise ValueError(f"pairs: unknown order {order!r}; expected one of {ORDERS}")
    return pairs.take(idx)
