"""Neighbour pairs within the kernel support.

Pairs are found without an O(N^2) step: in 1D by a sorted search
(``np.searchsorted``), in 2D and 3D with ``scipy.spatial.cKDTree``.  The pair
list is an explicit value passed to every interaction, never hidden state.

A pair list always comes in the canonical *first-index-major* order (sorted
by the first index, then the second); other sweep orders are permutations of
it (see :func:`order_pairs`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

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


def cross_pairs(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None = None) -> PairList:
    """All pairs (a in A, b in B) closer than ``radius``; xa [na, dim], xb [nb, dim]."""
    ia, jb = _candidates(xa, xb, radius, box)
    return _finish(xa, xb, ia, jb, radius, box)


def self_pairs(x: np.ndarray, radius: float, box: Box | None = None) -> PairList:
    """Unordered pairs (i < j) within one set closer than ``radius``."""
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
