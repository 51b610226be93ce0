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
    def _is_sorted(x):  # pragma: no cover - compiled
        for k in range(1, x.size):
            if x[k] < x[k - 1]:
                return False
        return True

    @numba.njit(cache=True)
    def _search_window(xs, xa, radius, perm, lo, hi):  # pragma: no cover - compiled
        """lo, hi with xs[lo:hi] the candidates in [xa - radius, xa + radius], as np.searchsorted.

        One linear merge of the sorted xs with the queries in ascending order:
        xa itself when ``perm`` is empty, else xa[perm].
        """
        nb = xs.size
        kl = 0
        kh = 0
        for k in range(xa.size):
            a = perm[k] if perm.size else k
            left = xa[a] - radius
            right = xa[a] + radius
            while kl < nb and xs[kl] < left:
                kl += 1
            while kh < nb and xs[kh] <= right:
                kh += 1
            lo[a] = kl
            hi[a] = kh

    @numba.njit(cache=True)
    def _count_1d(xa, xb, xs, idx, lo, hi, radius, L, upper):  # pragma: no cover - compiled
        """Number of pairs |xa[a] - xb[j]| < radius among the candidates xs[lo:hi] of each a.

        xs, idx: candidate positions sorted ascending and the index into xb of
        each (periodic images included); L > 0 wraps separations to the
        minimum image as ``_wrap`` does; ``upper`` keeps only j > a.
        """
        n = 0
        for a in range(xa.size):
            for k in range(lo[a], hi[a]):
                jb = idx[k]
                if upper and jb <= a:
                    continue
                d = xa[a] - xb[jb]
                if L > 0.0:
                    d = d - L * np.rint(d / L)
                if np.sqrt(d * d) < radius:
                    n += 1
        return n

    @numba.njit(cache=True)
    def _fill_1d(xa, xb, xs, idx, lo, hi, radius, L, upper, ia, ja, dx, r):  # pragma: no cover - compiled
        """Write the pairs counted by ``_count_1d`` in canonical order (by a, then j)."""
        # Candidates come by increasing j when xs is xb itself, in order; else sort each group.
        ordered = L == 0.0 and xs.size == xb.size
        for k in range(idx.size):
            if idx[k] != k:
                ordered = False
                break
        p = 0
        for a in range(xa.size):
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
                    q = p
                    if not ordered:  # insertion by j: a group is a handful of pairs
                        while q > start and ja[q - 1] > jb:
                            ja[q] = ja[q - 1]
                            dx[q] = dx[q - 1]
                            r[q] = r[q - 1]
                            q -= 1
                    ja[q] = jb
                    dx[q] = d
                    r[q] = rr
                    p += 1


def _pairs_1d_fast(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None, upper: bool) -> PairList:
    """The compiled 1D search; every large array is allocated by numpy (which asks for huge pages)."""
    a = np.ascontiguousarray(xa[:, 0], dtype=float)
    b = np.ascontiguousarray(xb[:, 0], dtype=float)
    radius = float(radius)
    L = 0.0
    if box is not None and box.periodic:
        if np.any(2.0 * radius >= box.length):
            raise ValueError("pairs: the kernel support 2h must be less than half the periodic box")
        lo_box, hi_box, L = float(box.lo[0]), float(box.hi[0]), float(box.length[0])
        right = np.flatnonzero(b >= hi_box - radius)
        left = np.flatnonzero(b < lo_box + radius)
        # images below, b, images above: sorted whenever b is
        xs = np.concatenate([b[right] - L, b, b[left] + L])
        index = np.concatenate([right, np.arange(b.size), left])
    else:
        xs, index = b, np.arange(b.size)
    if not _is_sorted(xs):  # particles have crossed; timsort is linear on nearly sorted data
        order = np.argsort(xs, kind="stable")
        xs, index = xs[order], index[order]
    perm = np.empty(0, np.int64) if _is_sorted(a) else np.argsort(a, kind="stable")
    lo, hi = np.empty(a.size, np.int64), np.empty(a.size, np.int64)
    _search_window(xs, a, radius, perm, lo, hi)
    args = (a, b, xs, index, lo, hi, radius, L, upper)
    n = _count_1d(*args)
    ia, jb, dx, r = np.empty(n, np.int64), np.empty(n, np.int64), np.empty(n), np.empty(n)
    _fill_1d(*args, ia, jb, dx, r)
    return PairList(ia, jb, dx.reshape(n, 1), r)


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
        from .colouring import colour_groups, edge_colouring

        idx, _ = colour_groups(edge_colouring(pairs.i, pairs.j))
    else:
        raise ValueError(f"pairs: unknown order {order!r}; expected one of {ORDERS}")
    return pairs.take(idx)
