"""Neighbour pairs within the kernel support.

Pairs are found without an O(N^2) step.  The pair list is an explicit value
passed to every interaction, never hidden state.

* The numpy path (``fast=False``, and the fallback without numba): in 1D a
  sorted search (``np.searchsorted``), in 2D and 3D ``scipy.spatial.cKDTree``.
* The compiled path (numba): in 1D one pass of a sorted search; in 2D and 3D
  a cell list (cells at least the search radius wide, so the neighbours of a
  particle lie in its own and the adjacent cells).  Both return exactly the
  pairs, separations and order of the numpy path.

:func:`brute_force_pairs` (all pairs) is the oracle of both in the tests.

A pair list always comes in the canonical *first-index-major* order (sorted
by the first index, then the second); other sweep orders are permutations of
it (see :func:`order_pairs`).  Separations are dx = x_a - x_b, wrapped to the
minimum image on periodic boxes, and r = sqrt(dx_0^2 + dx_1^2 + ...) summed
in axis order, the same arithmetic on every path.

By rows (:class:`CompactPairs`, :func:`compact_cross_pairs`): the same pairs in the same order as the
partner of each pair and where each row's partners start, without the separations (4 bytes a pair,
where a list of i, j, dx, r takes 40 in 3D); whoever needs the separations takes them from the
positions by the search's own arithmetic (:func:`expand`; the drag sweeps by rows, ``drag.rows_sweeps``).

Storage: a search may be given a ``storage.ArrayPool``, whose arrays it
reuses from one search to the next (a model keeps one), so that a time step
allocates nothing proportional to the number of pairs.  The particle indices
``i``, ``j`` of a list are int32 (``INDEX``: 4 bytes a pair each, where int64
took 8; particle counts stay far below 2^31), the separations float64.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

from .storage import ArrayPool, empty

try:  # the compiled searches are an optional extra; the numpy path is the oracle
    import numba

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised on machines without numba
    HAVE_NUMBA = False

ORDERS = ("gas_major", "dust_major", "distance", "random", "colour", "symmetric")

# Cells are made this much wider than the search radius, so that rounding in the
# cell index of a point (a relative 1e-16 of up to ~1e7 cells) can never put two
# points closer than the radius two cells apart.
CELL_MARGIN = 1e-6
MAX_CELLS_PER_POINT = 4  # a sparse, spread-out set gets coarser cells rather than a huge empty grid
INDEX = np.int32  # the dtype of a pair list's particle indices (a search refuses sets of 2^31 points or more)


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

    Shapes: ``i``, ``j``, ``r`` are [n_pairs] (``i``, ``j`` of dtype ``INDEX``); ``dx`` = r_i - r_j is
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


@dataclass(frozen=True)
class CompactPairs:
    """The pairs of a :class:`PairList` of sets A and B, by rows and without their separations.

    ``by_first``: the rows are the points of A, the pairs in canonical order (by i, then j); else the
    points of B, the pairs by j, then i (the order ``dust_major`` of a gas-dust list).  Row k's
    partners (points of B, resp. A) are ``partner[start[k]:start[k + 1]]``, increasing.  Shapes:
    ``start`` [n_rows + 1] int64, ``partner`` [n_pairs] ``INDEX``.  The separations dx = x_a - x_b and
    r are not held: whoever needs them takes them from the positions by the search's own arithmetic
    (``_separation``; :func:`expand`), so that they are the numbers of the list, bit for bit.  4 bytes
    a pair (and 8 a row) where a PairList holds 8 + 8 (dim + 1): 40 in 3D.
    """

    start: np.ndarray
    partner: np.ndarray
    by_first: bool = True

    def __len__(self) -> int:
        return int(self.partner.size)


def index_array(a) -> np.ndarray:
    """Particle indices for a compiled loop: a pair list's own (``INDEX``, or int64) as they are when
    C-contiguous, anything else as C-contiguous int64 (only then a copy as long as the pairs)."""
    if isinstance(a, np.ndarray) and a.dtype in (np.int32, np.int64) and a.flags.c_contiguous:
        return a
    return np.ascontiguousarray(a, dtype=np.int64)


def _check_periodic(radius: float, box: Box | None) -> None:
    if box is not None and box.periodic and np.any(2.0 * radius >= box.length):
        raise ValueError("pairs: the kernel support 2h must be less than half the periodic box")


def _wrap(dx: np.ndarray, box: Box | None) -> np.ndarray:
    if box is None or not box.periodic:
        return dx
    L = box.length
    return dx - L * np.round(dx / L)


def _distance(dx: np.ndarray) -> np.ndarray:
    """sqrt(dx_0^2 + dx_1^2 + ...), summed in axis order (as the compiled searches do)."""
    r2 = dx[:, 0] * dx[:, 0]
    for d in range(1, dx.shape[1]):
        r2 = r2 + dx[:, d] * dx[:, d]
    return np.sqrt(r2)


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
    _check_periodic(radius, box)
    if xa.shape[0] == 0 or xb.shape[0] == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    if dim == 1:
        a = xa[:, 0]
        b = xb[:, 0]
        index = np.arange(b.size)
        if box is not None and box.periodic:
            lo, hi, L = box.lo[0], box.hi[0], box.length[0]
            a, b = _in_box_1d(a, lo, hi), _in_box_1d(b, lo, hi)
            left = b < lo + radius
            right = b >= hi - radius
            b = np.concatenate([b, b[left] + L, b[right] - L])
            index = np.concatenate([index, index[left], index[right]])
        ia, jb = _sorted_search_1d(a, b, radius)
        return ia, index[jb]
    from scipy.spatial import cKDTree  # (on first use: the numpy path's search; scipy.spatial is half a second)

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
    r = _distance(dx)
    keep = r < radius
    ia, jb, dx, r = ia[keep], jb[keep], dx[keep], r[keep]
    order = np.lexsort((jb, ia))
    return PairList(ia[order].astype(INDEX), jb[order].astype(INDEX), dx[order], r[order])


def _empty(dim: int) -> PairList:
    return PairList(np.zeros(0, INDEX), np.zeros(0, INDEX), np.zeros((0, dim)), np.zeros(0))


if HAVE_NUMBA:

    @numba.njit(cache=True)
    def _is_sorted(x):  # pragma: no cover - compiled
        for k in range(1, x.size):
            if x[k] < x[k - 1]:
                return False
        return True

    @numba.njit(cache=True)
    def _insertion_sort(keys, index, identity, budget):  # pragma: no cover - compiled
        """Sort keys ascending in place, carrying index along (stable); cost O(n + moves).

        ``identity``: index starts as 0, 1, ... (written here).  Meant for
        nearly sorted data (particles that moved a little since the last
        step).  Gives up and returns False after ``budget`` moves.
        """
        if identity:
            for k in range(index.size):
                index[k] = k
        moves = 0
        for k in range(1, keys.size):
            x = keys[k]
            ix = index[k]
            q = k
            while q > 0 and keys[q - 1] > x:
                keys[q] = keys[q - 1]
                index[q] = index[q - 1]
                q -= 1
            moves += k - q
            keys[q] = x
            index[q] = ix
            if moves > budget:
                return False
        return True

    @numba.njit(cache=True)
    def _search_window(xs, xa, radius, perm, lo, hi):  # pragma: no cover - compiled
        """lo, hi with xs[lo:hi] the candidates in [xa - radius, xa + radius], as np.searchsorted.

        One linear merge of the sorted xs with the queries in ascending order:
        xa itself when ``perm`` is empty, else xa[perm].  Returns the number
        of candidates, an upper bound on the number of pairs.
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
        total = 0
        for a in range(xa.size):
            total += hi[a] - lo[a]
        return total

    @numba.njit(cache=True)
    def _search_walk(xs, xa, radius, lo, hi, budget):  # pragma: no cover - compiled
        """As ``_search_window`` for queries in any order: each window edge walks from the last one.

        lo[a] is the first k with xs[k] >= xa[a] - radius, hi[a] the first
        with xs[k] > xa[a] + radius (np.searchsorted left and right).  The
        cost is the distance the edges walk: one pass over xs for queries in
        order, a little more for a few out of place.  Gives up (returns -1)
        after ``budget`` steps; else returns the number of candidates.
        """
        nb = xs.size
        kl = 0
        kh = 0
        moves = 0
        for a in range(xa.size):
            left = xa[a] - radius
            right = xa[a] + radius
            while kl > 0 and xs[kl - 1] >= left:
                kl -= 1
                moves += 1
            while kl < nb and xs[kl] < left:
                kl += 1
                moves += 1
            while kh > 0 and xs[kh - 1] > right:
                kh -= 1
                moves += 1
            while kh < nb and xs[kh] <= right:
                kh += 1
                moves += 1
            lo[a] = kl
            hi[a] = kh
            if moves > budget:
                return -1
        total = 0
        for a in range(xa.size):
            total += hi[a] - lo[a]
        return total

    @numba.njit(cache=True)
    def _fill_1d(xa, xb, xs, idx, lo, hi, radius, L, upper, ia, ja, dx, r):  # pragma: no cover - compiled
        """The pairs |xa[a] - xb[j]| < radius in canonical order (by a, then j); returns their number.

        xs: candidate positions sorted ascending, ``idx`` the index into xb of
        each (periodic images included), or empty when xs is xb itself in
        order; L > 0 wraps separations to the minimum image as ``_wrap`` does;
        ``upper`` keeps only j > a.  The outputs hold at least sum(hi - lo).
        """
        ordered = L == 0.0 and idx.size == 0  # candidates come by increasing j; else sort each group
        p = 0
        for a in range(xa.size):
            start = p
            x = xa[a]
            for k in range(lo[a], hi[a]):
                jb = idx[k] if idx.size else k
                if upper and jb <= a:
                    continue
                if L > 0.0:  # xs holds images: from xb itself, to the minimum image
                    d = x - xb[jb]
                    d = d - L * np.rint(d / L)
                else:  # xs[k] is xb[jb] (a copy, in sorted order): read in order, not gathered
                    d = x - xs[k]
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
        return p

    @numba.njit(cache=True)
    def _bin(x, origin, width, nc, L, periodic, w, cell):  # pragma: no cover - compiled
        """Cell index of every point (row-major over the axes) and its position w relative to the grid.

        w [n, 3]: x - origin, wrapped into [0, L) on periodic boxes, zero on
        the axes beyond dim (so the search below always works on three axes).
        """
        dim = x.shape[1]
        for k in range(x.shape[0]):
            c = 0
            for d in range(3):
                u = 0.0
                q = 0
                if d < dim:
                    u = x[k, d] - origin[d]
                    if periodic:
                        u = u - L[d] * np.floor(u / L[d])
                    q = int(u / width[d])
                    if q < 0:
                        q = 0
                    elif q >= nc[d]:
                        q = nc[d] - 1
                    c = c * nc[d] + q
                w[k, d] = u
            cell[k] = c

    @numba.njit(cache=True)
    def _counting_sort(cell, ncell, start, order):  # pragma: no cover - compiled
        """order: the points grouped by cell, by index within a cell; cell c is order[start[c]:start[c+1]]."""
        start[:] = 0
        for k in range(cell.size):
            start[cell[k] + 1] += 1
        for c in range(ncell):
            start[c + 1] += start[c]
        for k in range(cell.size):  # start[c] runs ahead while filling, then is shifted back
            c = cell[k]
            order[start[c]] = k
            start[c] += 1
        for c in range(ncell, 0, -1):
            start[c] = start[c - 1]
        start[0] = 0

    @numba.njit(cache=True, inline="always")
    def _separation(xa, a, xb, b, L, periodic, out, row):  # pragma: no cover - compiled
        """r^2 of x_a - x_b, its components written to out[row] (minimum image by rint on a periodic box),
        the squares added in axis order: the arithmetic of ``_finish``."""
        r2 = 0.0
        for d in range(xa.shape[1]):
            e = xa[a, d] - xb[b, d]
            if periodic:
                e = _minimum_image(e, L[d])
            out[row, d] = e
            r2 += e * e
        return r2

    @numba.njit(cache=True, inline="always")
    def _minimum_image(e, L):  # pragma: no cover - compiled
        """e - L rint(e / L), the same number, without the division where |e| <= L / 4: there rint gives
        +-0, so the result is e itself, but +0 for e = -0 (-0 - (-0) = +0), which is e + 0.0.
        Inlined into drag.py's sweeps by rows too: numba's cache sees only that file, so after an edit
        here touch it (or clear its __pycache__)."""
        if abs(e) <= 0.25 * L:
            return e + 0.0
        return e - L * np.rint(e / L)

    @numba.njit(cache=True, inline="always")
    def _neighbour_cell(c, nc, periodic, shift_lo, shift_hi):  # pragma: no cover - compiled
        """(cell, shift of a, inside): cell index c along one axis, wrapped on a periodic box."""
        if c < 0:
            return c + nc, shift_lo, periodic
        if c >= nc:
            return c - nc, shift_hi, periodic
        return c, 0.0, True

    @numba.njit(cache=True, inline="always")
    def _grid_offsets(dim, nc, L, periodic):  # pragma: no cover - compiled
        """The cell offsets of ``_fill_cells``' neighbourhoods: (ncp, off_lo, off_hi, shift_lo, shift_hi, Lw,
        use_shift), three axes always (those beyond dim one cell wide)."""
        shift_lo = np.zeros(3)
        shift_hi = np.zeros(3)
        off_lo = np.zeros(3, np.int64)
        off_hi = np.zeros(3, np.int64)
        ncp = np.ones(3, np.int64)
        use_shift = True  # periodic cells come with one image shift each when there are >= 3 per axis
        for d in range(dim):
            ncp[d] = nc[d]
            off_lo[d] = -1
            off_hi[d] = 1
            if periodic:
                shift_lo[d] = L[d]  # a cell below 0 wrapped to the top: a sits one box length above it
                shift_hi[d] = -L[d]
                if nc[d] < 3:  # the wrapped offsets would visit a cell twice: visit each once, wrap by rint
                    off_lo[d] = 0
                    off_hi[d] = nc[d] - 1
                    use_shift = False
        Lw = np.ones(3)
        for d in range(dim):
            Lw[d] = L[d]
        return ncp, off_lo, off_hi, shift_lo, shift_hi, Lw, use_shift

    @numba.njit(cache=True, inline="always")
    def _screen(a, wa, cell_a, wb, order, start, ncp, off_lo, off_hi, shift_lo, shift_hi, Lw, use_shift,
                periodic, lim2, upper, ca, key):  # pragma: no cover - compiled
        """The candidates b of a (screened on the grid positions, see ``_fill_cells``) into key[:m], sorted by
        b; returns m."""
        c = cell_a[a]
        for d in range(2, -1, -1):
            ca[d] = c % ncp[d]
            c //= ncp[d]
        w0 = wa[a, 0]
        w1 = wa[a, 1]
        w2 = wa[a, 2]
        m = 0
        for o0 in range(off_lo[0], off_hi[0] + 1):
            c0, sh0, ok0 = _neighbour_cell(ca[0] + o0, ncp[0], periodic, shift_lo[0], shift_hi[0])
            if not ok0:
                continue
            for o1 in range(off_lo[1], off_hi[1] + 1):
                c1, sh1, ok1 = _neighbour_cell(ca[1] + o1, ncp[1], periodic, shift_lo[1], shift_hi[1])
                if not ok1:
                    continue
                for o2 in range(off_lo[2], off_hi[2] + 1):
                    c2, sh2, ok2 = _neighbour_cell(ca[2] + o2, ncp[2], periodic, shift_lo[2], shift_hi[2])
                    if not ok2:
                        continue
                    cc = (c0 * ncp[1] + c1) * ncp[2] + c2
                    s0 = w0 + sh0  # a moved by the wrap of this cell: b's image near a is wb - sh
                    s1 = w1 + sh1
                    s2 = w2 + sh2
                    # Every candidate is written at the next place and kept by counting it (not a jump past
                    # the write on a test that goes either way: 0.75 times the time in 3D); the two loops
                    # with and without the wrap by rint written out, as the test is made once a cell.
                    if use_shift:
                        for k in range(start[cc], start[cc + 1]):
                            e0 = s0 - wb[k, 0]
                            e1 = s1 - wb[k, 1]
                            e2 = s2 - wb[k, 2]
                            b = order[k]
                            key[m] = b
                            m += (not e0 * e0 + e1 * e1 + e2 * e2 >= lim2) & (not (upper and b <= a))
                    else:
                        for k in range(start[cc], start[cc + 1]):
                            e0 = s0 - wb[k, 0]
                            e1 = s1 - wb[k, 1]
                            e2 = s2 - wb[k, 2]
                            e0 = e0 - Lw[0] * np.rint(e0 / Lw[0])
                            e1 = e1 - Lw[1] * np.rint(e1 / Lw[1])
                            e2 = e2 - Lw[2] * np.rint(e2 / Lw[2])
                            b = order[k]
                            key[m] = b
                            m += (not e0 * e0 + e1 * e1 + e2 * e2 >= lim2) & (not (upper and b <= a))
        for q in range(1, m):  # insertion sort of the candidates by j (a handful, nearly in order)
            kq = key[q]
            t = q
            while t > 0 and key[t - 1] > kq:
                key[t] = key[t - 1]
                t -= 1
            key[t] = kq
        return m

    @numba.njit(cache=True)
    def _fill_cells(xa, wa, cell_a, xb, wb, order, start, nc, L, periodic, radius, slack, upper,
                    ia, ja, dx, r, key, spare):  # pragma: no cover - compiled
        """The pairs of A with the points of B in the 3^dim cells around each a, in canonical order.

        B is grouped by cell: ``order`` its indices, ``start`` the cell
        boundaries (``_counting_sort``), ``wb`` [nb, 3] its grid positions in
        that order; ``wa``, ``cell_a`` those of A (``_bin``).  A candidate is
        screened on the grid positions, shifted by -L, 0 or +L per axis from
        the cell offset (no division per candidate), with a margin ``slack``
        for their rounding; a survivor gets the exact separation and
        distance of ``_finish`` from the original positions and the exact
        test r < radius.  The survivors of a's screen are sorted by j first
        (indices only, in ``key``, scratch as long as B), then given their
        separations in that order, straight into the outputs: the pairs of a
        come out in canonical order.  Writes while there is room in the
        outputs and returns the number of pairs, so that a second call with
        longer outputs completes a first one that ran out (``spare`` [1, dim]:
        the separation of a pair beyond the room).
        """
        cap = ia.size
        lim2 = (radius + slack) * (radius + slack)
        ncp, off_lo, off_hi, shift_lo, shift_hi, Lw, use_shift = _grid_offsets(xa.shape[1], nc, L, periodic)
        ca = np.zeros(3, np.int64)
        p = 0
        for a in range(xa.shape[0]):
            m = _screen(a, wa, cell_a, wb, order, start, ncp, off_lo, off_hi, shift_lo, shift_hi, Lw, use_shift,
                        periodic, lim2, upper, ca, key)
            for q in range(m):  # exact, in canonical order: as _finish, from the original positions
                b = key[q]
                if p < cap:  # (written, and kept by counting it, as in the screen)
                    rr = np.sqrt(_separation(xa, a, xb, b, L, periodic, dx, p))
                    ia[p] = a
                    ja[p] = b
                    r[p] = rr
                else:  # (only counted: a second call with longer outputs writes them)
                    rr = np.sqrt(_separation(xa, a, xb, b, L, periodic, spare, 0))
                p += rr < radius
        return p

    @numba.njit(cache=True)
    def _fill_cells_rows(xa, wa, cell_a, xb, wb, order, start, nc, L, periodic, radius, slack, upper,
                         rows, ja, key, spare):  # pragma: no cover - compiled
        """``_fill_cells`` without the separations: the pairs by rows (``CompactPairs``), rows[a + 1] the
        pairs of a and those before (rows [na + 1]), ja their partners while there is room; returns their
        number.  The same screen and the same exact test r < radius, on the same arithmetic."""
        cap = ja.size
        lim2 = (radius + slack) * (radius + slack)
        ncp, off_lo, off_hi, shift_lo, shift_hi, Lw, use_shift = _grid_offsets(xa.shape[1], nc, L, periodic)
        ca = np.zeros(3, np.int64)
        p = 0
        rows[0] = 0
        for a in range(xa.shape[0]):
            m = _screen(a, wa, cell_a, wb, order, start, ncp, off_lo, off_hi, shift_lo, shift_hi, Lw, use_shift,
                        periodic, lim2, upper, ca, key)
            for q in range(m):
                b = key[q]
                if np.sqrt(_separation(xa, a, xb, b, L, periodic, spare, 0)) < radius:
                    if p < cap:
                        ja[p] = b
                    p += 1
            rows[a + 1] = p
        return p

    @numba.njit(cache=True)
    def _expand_rows(rows, partner, by_first, xa, xb, L, periodic, lo, hi, ia, ja, dx, r):  # pragma: no cover
        """Pairs lo..hi-1 of a ``CompactPairs`` as a PairList's fields (i in A, j in B, dx = x_a - x_b, r),
        by ``_separation``: the numbers of the search."""
        k = np.searchsorted(rows, lo, side="right") - 1
        for p in range(lo, hi):
            while rows[k + 1] <= p:
                k += 1
            if by_first:
                a = k
                b = partner[p]
            else:
                a = partner[p]
                b = k
            q = p - lo
            ia[q] = a
            ja[q] = b
            r[q] = np.sqrt(_separation(xa, a, xb, b, L, periodic, dx, q))


if HAVE_NUMBA:

    @numba.njit(cache=True, inline="always")
    def relative_dot(va, a, vb, b, dx, p):  # pragma: no cover - compiled
        """(va[a] - vb[b]) . dx[p] summed as np.einsum("pd,pd->p", va[i] - vb[j], dx) sums it.

        einsum's inner loop (numpy's two-lane SIMD sum of products) adds the products t_d into
        two lanes and then the lanes, into a zero: 0 + t_0, 0 + (t_0 + t_1), 0 + ((t_0 + t_2) + t_1)
        (the tests check it against einsum, bit for bit, in 1, 2 and 3 dimensions).
        Inlined into continuity.py's and viscosity.py's compiled loops: numba's cache sees only
        their own files, so after an edit here touch those files (or clear their __pycache__).
        """
        dim = dx.shape[1]
        t0 = (va[a, 0] - vb[b, 0]) * dx[p, 0]
        if dim == 1:
            return 0.0 + t0
        t1 = (va[a, 1] - vb[b, 1]) * dx[p, 1]
        if dim == 2:
            return 0.0 + (t0 + t1)
        t2 = (va[a, 2] - vb[b, 2]) * dx[p, 2]
        return 0.0 + ((t0 + t2) + t1)


def wrap_into_box(x: np.ndarray, box: Box, out: np.ndarray | None = None) -> np.ndarray:
    """box.lo + np.mod(x - box.lo, box.length) for positions x [n, dim] (into ``out``, which may be x).

    Compiled where numba is present, the same numbers: numpy's float remainder is fmod(a, L), moved by +L
    where its sign differs from L's, and +0 where it is zero (npy_divmod); a in [0, L) (almost every
    point after a step) is its own remainder (+0 for -0: a + 0.0), with no fmod at all."""
    out = np.empty_like(x) if out is None else out
    lo = np.asarray(box.lo, dtype=float)
    L = np.asarray(box.length, dtype=float)
    if HAVE_NUMBA and x.dtype == np.float64 and x.ndim == 2 and out.dtype == np.float64:
        _wrap_compiled(x, lo, L, out)
        return out
    np.subtract(x, lo, out=out)
    np.mod(out, L, out=out)
    out += lo
    return out


if HAVE_NUMBA:

    @numba.njit(cache=True)
    def _wrap_compiled(x, lo, L, out):  # pragma: no cover - compiled
        for k in range(x.shape[0]):
            for d in range(x.shape[1]):
                a = x[k, d] - lo[d]
                b = L[d]
                if 0.0 <= a < b:
                    m = a + 0.0
                else:
                    m = np.fmod(a, b)
                    if m != 0.0:
                        if (b < 0.0) != (m < 0.0):
                            m += b
                    else:
                        m = np.copysign(0.0, b)
                out[k, d] = lo[d] + m


def _sort_with_index(x: np.ndarray, index: np.ndarray, pool: ArrayPool | None):
    """(x sorted, index carried along; index empty means 0, 1, ...), in storage from ``pool``.

    A few particles out of place (the usual case between steps) are put back
    by an insertion sort, in time linear in n; a stronger disorder is sorted
    by numpy (any ascending order of the candidates will do: the fill puts
    each group in canonical order).
    """
    keys = empty(pool, x.size)
    keys[:] = x
    carried = empty(pool, x.size, np.int64)
    if index.size:
        carried[:] = index
    if _insertion_sort(keys, carried, index.size == 0, 16 * x.size + 64):
        return keys, carried
    order = np.argsort(x, kind="stable")
    return x[order], (index[order] if index.size else order)


def _in_box_1d(x: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """x itself when every point lies in [lo, hi), else a copy wrapped into it (positions only: the
    separations are always taken from the original positions, to the minimum image)."""
    if x.size == 0 or (x.min() >= lo and x.max() < hi):
        return x
    return lo + np.mod(x - lo, hi - lo)


def _pairs_1d_fast(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None, upper: bool,
                   pool: ArrayPool | None, limit: int | None = None) -> PairList | None:
    """The compiled 1D search: one merge for the candidate windows, one pass to fill (None beyond ``limit``)."""
    a = np.ascontiguousarray(xa[:, 0], dtype=float)  # a view when xa is a C-contiguous [n, 1] array
    b = np.ascontiguousarray(xb[:, 0], dtype=float)
    radius = float(radius)
    L = 0.0
    index = np.zeros(0, np.int64)  # empty: xs is b itself
    aw = a  # the positions the candidates are searched with (wrapped into the box if periodic)
    if box is not None and box.periodic:
        _check_periodic(radius, box)
        lo_box, hi_box, L = float(box.lo[0]), float(box.hi[0]), float(box.length[0])
        aw, bw = _in_box_1d(a, lo_box, hi_box), _in_box_1d(b, lo_box, hi_box)
        right = np.flatnonzero(bw >= hi_box - radius)
        left = np.flatnonzero(bw < lo_box + radius)
        # images below, b, images above: sorted whenever b is
        n_xs = b.size + right.size + left.size
        xs, index = empty(pool, n_xs), empty(pool, n_xs, np.int64)
        xs[:right.size] = bw[right] - L
        xs[right.size:right.size + b.size] = bw
        xs[right.size + b.size:] = bw[left] + L
        index[:right.size] = right
        index[right.size:right.size + b.size] = np.arange(b.size)
        index[right.size + b.size:] = left
    else:
        xs = b
    if not _is_sorted(xs):  # particles have crossed
        xs, index = _sort_with_index(xs, index, pool)
    lo, hi = empty(pool, a.size, np.int64), empty(pool, a.size, np.int64)
    bound = _search_walk(xs, aw, radius, lo, hi, 4 * (a.size + xs.size) + 64)
    if bound < 0:  # the queries are far from sorted: merge them in sorted order
        _, perm = _sort_with_index(aw, np.zeros(0, np.int64), pool)
        bound = _search_window(xs, aw, radius, perm, lo, hi)
    ia, ja = empty(pool, bound, INDEX), empty(pool, bound, INDEX)
    dx, r = empty(pool, bound), empty(pool, bound)
    n = _fill_1d(a, b, xs, index, lo, hi, radius, L, upper, ia, ja, dx, r)
    if limit is not None and n > limit:
        return None
    return PairList(ia[:n], ja[:n], dx[:n].reshape(n, 1), r[:n])


def cell_grid(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None):
    """(origin, width, nc, periodic) of a grid of cells at least ``radius`` wide covering both sets.

    Periodic boxes are divided evenly (floor(L / radius) cells per axis);
    otherwise the grid spans the bounding box of the points, made coarser
    if it would have more than MAX_CELLS_PER_POINT cells per point.
    """
    wide = radius * (1.0 + CELL_MARGIN)
    if box is not None and box.periodic:
        origin = np.asarray(box.lo, dtype=float)
        extent = np.asarray(box.length, dtype=float)
    else:
        origin = np.minimum(xa.min(axis=0), xb.min(axis=0))
        extent = np.maximum(xa.max(axis=0), xb.max(axis=0)) - origin
    nc = np.maximum(1, np.floor(extent / wide)).astype(np.int64)
    limit = MAX_CELLS_PER_POINT * (len(xa) + len(xb)) + 27
    while np.prod(nc.astype(float)) > limit:
        nc = np.maximum(1, nc // 2)
    width = np.where(nc > 1, extent / nc, np.maximum(extent, wide) * 2.0)  # one cell: any width will do
    return origin, width, nc, bool(box is not None and box.periodic)


class _Binned(NamedTuple):
    """Both sets binned on the cell grid for the compiled cell searches (``_fill_cells``, ``_fill_cells_rows``)."""

    wa: np.ndarray      # [na, 3] xa's grid positions
    cell_a: np.ndarray  # [na] xa's cells
    wb: np.ndarray      # [nb, 3] xb's grid positions, in the cell order
    order: np.ndarray   # [nb] xb's points in the cell order
    start: np.ndarray   # [ncell + 1] each cell's first place in ``order``
    nc: np.ndarray      # [dim] cells per axis
    L: np.ndarray       # [dim] the box's lengths (ones without a periodic box)
    periodic: bool
    slack: float        # the screen's margin on the rounded grid positions
    scratch: tuple      # the fill's scratch arrays


def _binned(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None, pool: ArrayPool | None):
    """(xa, xb as C-contiguous floats, their :class:`_Binned` grid): the set-up both cell searches share."""
    dim = xa.shape[1]
    na, nb = xa.shape[0], xb.shape[0]
    xa = np.ascontiguousarray(xa, dtype=float)
    xb = np.ascontiguousarray(xb, dtype=float)
    origin, width, nc, periodic = cell_grid(xa, xb, radius, box)
    L = np.asarray(box.length, dtype=float) if periodic else np.ones(dim)
    # the screen works on rounded grid positions: a margin of a few ulp of the largest coordinate
    scale = max(-float(xa.min()), float(xa.max()), -float(xb.min()), float(xb.max()),
                float(np.abs(origin).max()), float(L.max()))
    slack = 1e-12 * radius + 64.0 * np.finfo(float).eps * scale
    ncell = int(np.prod(nc))
    cell_a, cell_b = empty(pool, na, np.int64), empty(pool, nb, np.int64)
    wa, wb0 = empty(pool, (na, 3)), empty(pool, (nb, 3))
    _bin(xa, origin, width, nc, L, periodic, wa, cell_a)
    _bin(xb, origin, width, nc, L, periodic, wb0, cell_b)
    start, order = empty(pool, ncell + 1, np.int64), empty(pool, nb, np.int64)
    _counting_sort(cell_b, ncell, start, order)
    wb = empty(pool, (nb, 3))
    np.take(wb0, order, axis=0, out=wb)
    del wb0
    scratch = (empty(pool, nb, np.int64), np.empty((1, dim)))
    return xa, xb, _Binned(wa, cell_a, wb, order, start, nc, L, periodic, slack, scratch)


def _pairs_cells_fast(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None, upper: bool,
                      pool: ArrayPool | None, limit: int | None = None, count: bool = False) -> PairList | int | None:
    """The compiled cell-list search (2D, 3D); None when there are more than ``limit`` pairs, found by a
    counting pass (outputs of length 0) before any output as long as the pairs is allocated; with
    ``count`` only that pass, and the number of pairs (memory proportional to the points)."""
    dim = xa.shape[1]
    radius = float(radius)
    _check_periodic(radius, box)
    na, nb = xa.shape[0], xb.shape[0]
    if na == 0 or nb == 0:
        return _empty(dim)
    xa, xb, grid = _binned(xa, xb, radius, box, pool)
    key = (na, nb, dim, upper)
    hints = pool.hints if pool is not None else {}
    last = hints.get(key)
    cap = 0 if last is None or count else last + last // 16 + 16  # the last count and a little: no second pass
    if limit is not None:
        cap = min(cap, limit)
    while True:
        ia, ja = empty(pool, cap, INDEX), empty(pool, cap, INDEX)
        dx, r = empty(pool, (cap, dim)), empty(pool, cap)
        n = _fill_cells(xa, grid.wa, grid.cell_a, xb, grid.wb, grid.order, grid.start, grid.nc, grid.L,
                        grid.periodic, radius, grid.slack, upper, ia, ja, dx, r, *grid.scratch)
        if count:
            return int(n)
        if n <= cap:
            break
        del ia, ja, dx, r  # release the short arrays before asking for long ones
        if limit is not None and n > limit:
            return None
        cap = n
    hints[key] = n
    return PairList(ia[:n], ja[:n], dx[:n], r[:n])


def _rows_cells_fast(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None,
                     pool: ArrayPool | None, limit: int | None = None) -> CompactPairs | None:
    """``_pairs_cells_fast`` by rows (``_fill_cells_rows``): no array as long as the pairs but the partners.
    The same grid, screen and exact test, so the same pairs in the same order (None beyond ``limit``)."""
    dim = xa.shape[1]
    radius = float(radius)
    _check_periodic(radius, box)
    na, nb = xa.shape[0], xb.shape[0]
    rows = np.zeros(na + 1, np.int64)
    if na == 0 or nb == 0:
        return CompactPairs(rows, np.zeros(0, INDEX))
    xa, xb, grid = _binned(xa, xb, radius, box, pool)
    key = ("rows", na, nb, dim)
    hints = pool.hints if pool is not None else {}
    last = hints.get(key)
    cap = 0 if last is None else last + last // 16 + 16
    if limit is not None:
        cap = min(cap, limit)
    while True:
        ja = empty(pool, cap, INDEX)
        n = _fill_cells_rows(xa, grid.wa, grid.cell_a, xb, grid.wb, grid.order, grid.start, grid.nc, grid.L,
                             grid.periodic, radius, grid.slack, False, rows, ja, *grid.scratch)
        if n <= cap:
            break
        del ja
        if limit is not None and n > limit:
            return None
        cap = n
    hints[key] = n
    return CompactPairs(rows, ja[:n])


def compact_of(pairs: PairList, n_rows: int, by_first: bool = True) -> CompactPairs:
    """The pairs of a list (canonical order) by rows: of its first set (``by_first``, n_rows points) or of its
    second (the pairs by j, then i).  The oracle of :func:`compact_cross_pairs`."""
    i, j = pairs.i, pairs.j
    if not by_first:
        idx = np.lexsort((i, j))
        i, j = j[idx], i[idx]
    rows = np.zeros(n_rows + 1, np.int64)
    np.cumsum(np.bincount(i, minlength=n_rows), out=rows[1:])
    return CompactPairs(rows, np.ascontiguousarray(j, dtype=INDEX), by_first)


def compact_cross_pairs(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None = None,
                        by_first: bool = True, pool: ArrayPool | None = None,
                        limit: int | None = None) -> CompactPairs | None:
    """The pairs of ``cross_pairs(xa, xb, radius, box)`` as :class:`CompactPairs`, by rows of xa
    (``by_first``) or of xb.

    In 2D and 3D with numba the cell search fills the rows directly (``_fill_cells_rows``): nothing as long
    as the pairs is made but the partners.  Rows of xb are the search of (xb, xa): the distances of
    x_b - x_a are those of x_a - x_b (a difference and its minimum image change sign exactly, the
    squares not at all), so it finds the same pairs, in the order by j, then i.  Elsewhere (1D, or
    without numba) the list itself, made into rows (``compact_of``): a transient of the list's size.
    ``limit``: None instead of more pairs than that (counted first, as ``cross_pairs``).
    """
    rows_x, other = (xa, xb) if by_first else (xb, xa)
    if HAVE_NUMBA and xa.shape[1] in (2, 3) and radius > 0.0:
        if max(xa.shape[0], xb.shape[0]) >= np.iinfo(INDEX).max:
            raise ValueError(f"pairs: {max(xa.shape[0], xb.shape[0])} points are more than the pair lists' "
                             f"{np.dtype(INDEX).name} indices hold")
        found = _rows_cells_fast(rows_x, other, radius, box, pool, limit)
    else:
        listed = cross_pairs(rows_x, other, radius, box, pool=pool, limit=limit)
        found = None if listed is None else compact_of(listed, rows_x.shape[0], True)
    return None if found is None else replace(found, by_first=by_first)


def expand(pairs: CompactPairs, xa: np.ndarray, xb: np.ndarray, box: Box | None, lo: int = 0,
           hi: int | None = None) -> PairList:
    """Pairs lo..hi-1 of ``pairs`` (of the sets xa, xb) as a PairList in their order: i in A, j in B, the
    separations and distances the search gives them (compiled ``_separation``, or ``_wrap`` and
    ``_distance`` without numba, as the numpy search)."""
    hi = len(pairs) if hi is None else min(hi, len(pairs))
    lo = min(lo, hi)
    n, dim = hi - lo, xa.shape[1]
    ia, ja = np.empty(n, INDEX), np.empty(n, INDEX)
    dx, r = np.empty((n, dim)), np.empty(n)
    if HAVE_NUMBA:
        periodic = box is not None and box.periodic
        L = np.asarray(box.length, dtype=float) if periodic else _UNIT[dim]
        _expand_rows(pairs.start, pairs.partner, pairs.by_first, np.ascontiguousarray(xa, dtype=float),
                     np.ascontiguousarray(xb, dtype=float), L, periodic, lo, hi, ia, ja, dx, r)
        return PairList(ia, ja, dx, r)
    row = np.searchsorted(pairs.start, np.arange(lo, hi), side="right") - 1
    part = pairs.partner[lo:hi]
    a, b = (row, part) if pairs.by_first else (part, row)
    dx = _wrap(xa[a] - xb[b], box)
    return PairList(a.astype(INDEX), b.astype(INDEX), dx, _distance(dx))


def pieces(pairs: CompactPairs, xa: np.ndarray, xb: np.ndarray, box: Box | None, size: int):
    """The pairs as PairLists of at most ``size`` pairs (``expand``), in order: a sum over them pair by pair
    visits the pairs of the whole list in its order."""
    for lo in range(0, len(pairs), size):
        yield expand(pairs, xa, xb, box, lo, lo + size)


def _fast(fast: bool, dim: int) -> bool:
    return fast and HAVE_NUMBA and dim in (1, 2, 3)


def _search(xa, xb, radius, box, upper, fast, pool, limit=None) -> PairList | None:
    dim = xa.shape[1]
    if max(xa.shape[0], xb.shape[0]) >= np.iinfo(INDEX).max:
        raise ValueError(f"pairs: {max(xa.shape[0], xb.shape[0])} points are more than the pair lists' "
                         f"{np.dtype(INDEX).name} indices hold")
    if not radius > 0.0:
        return _empty(dim)
    if _fast(fast, dim):
        return (_pairs_1d_fast if dim == 1 else _pairs_cells_fast)(xa, xb, radius, box, upper, pool, limit)
    ia, jb = _candidates(xa, xb, radius, box)
    if upper:
        keep = ia < jb
        ia, jb = ia[keep], jb[keep]
    found = _finish(xa, xb, ia, jb, radius, box)
    return None if limit is not None and len(found) > limit else found


def cross_pairs(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None = None,
                fast: bool = True, pool: ArrayPool | None = None, limit: int | None = None) -> PairList | None:
    """All pairs (a in A, b in B) closer than ``radius``; xa [na, dim], xb [nb, dim].

    ``fast`` uses the compiled search when numba is present; both paths give
    identical pair lists.  ``pool``: storage to reuse (``storage.ArrayPool``).
    ``limit``: None instead of a list of more pairs than that (in 2D and 3D the compiled
    search counts them first, so that such a list is never allocated).
    """
    return _search(xa, xb, radius, box, False, fast, pool, limit)


def self_pairs(x: np.ndarray, radius: float, box: Box | None = None, fast: bool = True,
               pool: ArrayPool | None = None, limit: int | None = None) -> PairList | None:
    """Unordered pairs (i < j) within one set closer than ``radius`` (``limit`` as for :func:`cross_pairs`)."""
    return _search(x, x, radius, box, True, fast, pool, limit)


_UNIT = {d: np.ones(d) for d in (1, 2, 3)}  # the compiled filters' box lengths where no axis is periodic (unused)


def same_values(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether a and b have the same shape and equal elements (``(a == b).all()``; compiled, stopping at the
    first difference, when numba is present: a step asks this of its positions several times)."""
    if a.shape != b.shape:
        return False
    if HAVE_NUMBA and a.dtype == np.float64 and b.dtype == np.float64 and a.ndim == 2:
        return _same_values_compiled(a, b)
    return bool((a == b).all())


SKIN = 0.25  # a SkinList's skin, in units of the search radius (at most; see SkinList)
SKIN_MIN = 0.05  # the least skin, in units of the search radius
SKIN_LIFE = 64  # lists a skin is sized to serve, at the speed the points have moved (see SkinList)
SKIN_ADAPT_AFTER = 8  # lists served before a skin much wider than SKIN_LIFE needs is narrowed
SKIN_MAX_CANDIDATES = 1 << 20  # more candidates: plain searches (their copies, 16 MB, beside memory.BASE_BYTES)


def _filtered(xa, xb, ci, cj, radius, box, pool, last: int | None = None) -> PairList:
    """The candidates (ci, cj) closer than radius, with the separations and distances of ``_finish``
    (the numpy path; ``_filter_compiled`` is the compiled one); the candidates' order is kept.

    ``last``: the number of pairs the last filter of these candidates kept; the outputs are made that
    long and a little (the pairs change little from one step to the next), not as long as the
    candidates (about 2.4 times the pairs in 3D), and made again of the right length when too short."""
    if HAVE_NUMBA:
        dim = xa.shape[1]
        periodic = box is not None and box.periodic
        L = np.asarray(box.length, dtype=float) if periodic else _UNIT[dim]
        cap = ci.size if last is None else min(ci.size, last + last // 16 + 16)
        while True:
            ia, ja = empty(pool, cap, INDEX), empty(pool, cap, INDEX)
            dx, r = empty(pool, (cap, dim)), empty(pool, cap)
            n = _filter_compiled(xa, xb, ci, cj, L, periodic, float(radius), ia, ja, dx, r)
            if n <= cap:
                return PairList(ia[:n], ja[:n], dx[:n], r[:n])
            del ia, ja, dx, r
            cap = n
    return _filtered_numpy(xa, xb, ci, cj, radius, box)


def _filtered_rows(xa, xb, starts, partners, radius, box, pool, last: int | None = None) -> CompactPairs:
    """``_filtered`` by rows of xa, of candidates by rows (``starts``, ``partners``: a ``CompactPairs``'s): the
    same pairs, without their separations (``_filter_rows_compiled``; without numba ``_filtered_numpy`` made
    into rows)."""
    if not HAVE_NUMBA:
        ci = np.repeat(np.arange(xa.shape[0]), np.diff(starts))
        return compact_of(_filtered_numpy(xa, xb, ci, partners, radius, box), xa.shape[0])
    dim = xa.shape[1]
    periodic = box is not None and box.periodic
    L = np.asarray(box.length, dtype=float) if periodic else _UNIT[dim]
    cap = partners.size if last is None else min(partners.size, last + last // 16 + 16)
    rows = np.zeros(xa.shape[0] + 1, np.int64)
    while True:
        ja = empty(pool, cap, INDEX)
        n = _filter_rows_compiled(xa, xb, starts, partners, L, periodic, float(radius), rows, ja)
        if n <= cap:
            return CompactPairs(rows, ja[:n])
        del ja
        cap = n


def _filtered_numpy(xa, xb, ci, cj, radius, box) -> PairList:
    dx = _wrap(xa[ci] - xb[cj], box)
    r = _distance(dx)
    keep = r < radius
    return PairList(ci[keep], cj[keep], dx[keep], r[keep])


def _relative_move(xa, x0a, xb, x0b, box: Box | None, L=None) -> float:
    """The largest distance of a point of xa or xb from the same point of x0a or x0b (minimum image), less
    the points' common displacement c: the mean of the two sets' mean displacements (of xa's alone when xb
    is empty).  0 for no points, nan where a distance is nan.  ``L``: the box's lengths, when the caller
    has them at hand."""
    periodic = box is not None and box.periodic
    if L is None:
        L = np.asarray(box.length, dtype=float) if periodic else _UNIT[xa.shape[1]]
    if HAVE_NUMBA:
        return _relative_move_compiled(xa, x0a, xb, x0b, L, periodic)
    da, db = _wrap(xa - x0a, box), _wrap(xb - x0b, box)
    c = np.zeros(xa.shape[1])
    if da.size:
        c = da.mean(axis=0) if not db.size else 0.5 * (da.mean(axis=0) + db.mean(axis=0))
    d = np.concatenate([_distance(da - c), _distance(db - c), np.zeros(1)])
    return float(np.nan if np.isnan(d).any() else d.max())


class SkinList:
    """Pairs closer than ``radius`` from a list of candidates closer than radius + skin (Verlet's list).

    The candidates are found by the search (:func:`cross_pairs`, :func:`self_pairs`) at radius + skin
    and kept with the positions they were found at.  While no point has moved by more than half the
    skin, every pair now closer than radius is among them (each of its points has moved by less than
    half the skin), so the pairs are the candidates closer than radius: the same pairs in the same
    (canonical) order as a new search, with the separations and distances of ``_finish``, the same
    arithmetic as every search.  A margin ``slack`` of the rounding of the distances and
    displacements (as the cell search's) is taken off the half skin.  A point that moved further, a
    changed number of points or other radius: a new search.

    The skin is at most SKIN radius, at least SKIN_MIN radius, and sized at each candidate search to last
    SKIN_LIFE lists at the speed the points moved while the last candidates served (SKIN radius at the
    first search); candidates that have served SKIN_ADAPT_AFTER lists, whose skin is more than twice
    what that speed needs, are searched again with the narrower skin (fewer candidates to filter: slowly
    moving points, a lattice whose next shell of neighbours lies just beyond the radius).  A first search
    with more than SKIN_MAX_CANDIDATES candidates is made again at SKIN_MIN radius.  The skin chooses
    which candidates are filtered, never the pairs.

    Where the candidates serve fewer than two lists twice running (particles faster than a quarter
    skin a step: the search with the skin would cost more than plain ones), or there are more than
    SKIN_MAX_CANDIDATES, the list gives up its skin and every call is a plain search.  The candidate
    search takes no storage from the pool: its lists would stay there, idle and as long as the
    candidates, for the rest of the run (a 3D dustybox of 32^3 per phase kept 314 MB of them); beyond
    SKIN_MAX_CANDIDATES it is only counted (``limit``).

    ``rows``: the pairs (of two sets) as :class:`CompactPairs` by rows of xa, and the candidates by rows
    too (their row starts and partners, 4 bytes a candidate where their indices took 8, and no list of
    them as a transient: ``compact_cross_pairs``).
    """

    def __init__(self, radius: float, box: Box | None, upper: bool, skin: float | None = None,
                 pool: ArrayPool | None = None, rows: bool = False):
        self.radius, self.box, self.upper, self.pool = float(radius), box, upper, pool
        self._L = None if box is None or not box.periodic else np.asarray(box.length, dtype=float)
        self._none = {d: np.zeros((0, d)) for d in (1, 2, 3)}  # (no second set: a self list)
        self.rows = rows  # CompactPairs by rows of xa (cross pairs only) instead of PairLists
        if rows and upper:
            raise ValueError("pairs: a skin list by rows is of cross pairs")
        self.widest = SKIN * self.radius if skin is None else float(skin)
        if box is not None and box.periodic:  # the candidates' radius must pass _check_periodic too
            self.widest = max(0.0, min(self.widest, 0.5 * (0.5 * float(np.min(box.length)) - self.radius)))
        self.narrowest = min(self.widest, SKIN_MIN * self.radius) if skin is None else self.widest
        self.skin = self.widest
        self._moved = 0.0  # the largest move since the candidates were searched
        self.narrowings = 0  # searches made only to narrow the skin (the tests count them)
        self._narrowed = False  # whether the current candidates were checked for a narrower skin
        self._x0: tuple | None = None
        self.searches = 0  # how many candidate searches were made (the tests count them)
        self.plain = False  # True once the skin is given up
        self._served = 0  # lists made from the current candidates
        self._kept = None  # pairs the last filter kept (the length of the next one's outputs)
        self._strikes = 0  # candidate sets in a row that served fewer than two lists

    def __call__(self, xa: np.ndarray, xb: np.ndarray | None = None) -> PairList:
        if self.plain:
            if xb is None:
                return self_pairs(xa, self.radius, self.box, pool=self.pool)
            if self.rows:
                return compact_cross_pairs(xa, xb, self.radius, self.box, pool=self.pool)
            return cross_pairs(xa, xb, self.radius, self.box, pool=self.pool)
        if self._x0 is None or not self._still(xa, xb):
            if self._x0 is not None:
                self._strikes = self._strikes + 1 if self._served < 2 else 0
                self.skin = self._needed()
            if self._strikes >= 2:
                self.plain, self._x0, self._ci, self._cj = True, None, None, None
                return self(xa, xb)
            if not self._search(xa, xb) and not (self._x0 is None and self._narrower(xa, xb)):
                self.plain, self._x0, self._ci, self._cj = True, None, None, None
                return self(xa, xb)
        elif self._served >= SKIN_ADAPT_AFTER and not self._narrowed:
            self._narrowed = True
            if self._needed() < 0.5 * self.skin:
                self.skin = self._needed()
                self.narrowings += 1
                self._search(xa, xb)  # (fewer candidates than the wider skin's: within the limit)
        self._served += 1
        filtered = _filtered_rows if self.rows else _filtered
        found = filtered(xa, xa if xb is None else xb, self._ci, self._cj, self.radius, self.box, self.pool,
                         self._kept)
        self._kept = len(found)
        return found

    def _still(self, xa, xb) -> bool:
        x0a, x0b, limit = self._x0
        if x0a.shape != xa.shape or (xb is None) != (x0b is None) or (xb is not None and x0b.shape != xb.shape):
            return False
        # A distance is the same after any common translation c of every point: a pair's distance has
        # changed by at most |d_i - c| + |d_j - c| (d a point's displacement), so the moves are measured
        # from c, the mean of the two sets' mean displacements (a box streaming as a whole keeps its pairs).
        none = self._none[xa.shape[1]]
        moved = _relative_move(xa, x0a, none if xb is None else xb, none if xb is None else x0b, self.box,
                               L=self._L)
        if moved > self._moved:  # (the move that ends the candidates' life too: the next skin's speed)
            self._moved = moved
        return moved <= limit  # (nan: never still)

    def _needed(self) -> float:
        """The skin that lasts SKIN_LIFE lists at the speed of the current candidates' life (half of it
        is the allowed move), within [narrowest, widest]."""
        speed = self._moved / max(1, self._served)
        return min(self.widest, max(self.narrowest, 2.0 * SKIN_LIFE * speed))

    def _narrower(self, xa, xb) -> bool:
        """The first search had too many candidates: once more at the narrowest skin."""
        if self.skin <= self.narrowest:
            return False
        self.skin = self.narrowest
        return self._search(xa, xb)

    def _search(self, xa, xb) -> bool:
        """Search the candidates at the given positions; False when there are more than SKIN_MAX_CANDIDATES."""
        reach = self.radius + self.skin
        self.searches += 1
        self._moved, self._narrowed = 0.0, False
        if xb is None:
            cand = self_pairs(xa, reach, self.box, limit=SKIN_MAX_CANDIDATES)
        elif self.rows:  # (by rows too: the row starts and partners, no list of the candidates)
            cand = compact_cross_pairs(xa, xb, reach, self.box, limit=SKIN_MAX_CANDIDATES)
        else:
            cand = cross_pairs(xa, xb, reach, self.box, limit=SKIN_MAX_CANDIDATES)
        if cand is None:
            return False
        if self.rows:  # _ci, _cj: the candidates' row starts and partners
            self._ci, self._cj = cand.start.copy(), cand.partner.copy()
        else:
            self._ci, self._cj = cand.i.copy(), cand.j.copy()  # (of their length: the search's arrays may be longer)
        self._served = 0
        scale = max([float(np.abs(x).max()) for x in (xa, xb) if x is not None and x.size] + [reach])
        if self.box is not None:
            scale = max(scale, float(np.abs(self.box.lo).max()), float(np.abs(self.box.hi).max()))
        slack = 1e-9 * self.radius + 64.0 * np.finfo(float).eps * scale
        self._x0 = (xa.copy(), None if xb is None else xb.copy(), 0.5 * max(0.0, self.skin - slack))
        return True


if HAVE_NUMBA:

    @numba.njit(cache=True, inline="always")
    def _separation_scalars(xa, a, xb, b, L0, L1, L2, periodic, dim):  # pragma: no cover - compiled
        """``_separation`` into scalars: (r^2, e0, e1, e2), the components beyond dim 0.0 (L0, L1, L2 the box's
        lengths); the same arithmetic in the same order.  For a dim known where it is inlined (``_filter_dims``):
        the axes then stay in registers."""
        e0 = xa[a, 0] - xb[b, 0]
        if periodic:
            e0 = _minimum_image(e0, L0)
        r2 = 0.0
        r2 += e0 * e0
        e1 = 0.0
        e2 = 0.0
        if dim > 1:
            e1 = xa[a, 1] - xb[b, 1]
            if periodic:
                e1 = _minimum_image(e1, L1)
            r2 += e1 * e1
        if dim > 2:
            e2 = xa[a, 2] - xb[b, 2]
            if periodic:
                e2 = _minimum_image(e2, L2)
            r2 += e2 * e2
        return r2, e0, e1, e2

    @numba.njit(cache=True, inline="always")
    def _filter_dims(xa, xb, ci, cj, L0, L1, L2, periodic, radius, ia, ja, dx, r, dim):  # pragma: no cover
        """``_filter_compiled`` for a constant dim.  Every candidate is written at the next free place and
        kept by counting it: the test r < radius decides the count, not a jump past the writes (a jump on a
        test that goes either way took half the loop's time: in 3D about 40 % of the candidates are kept)."""
        cap = ia.size
        n = 0
        for p in range(ci.size):
            a = ci[p]
            b = cj[p]
            r2, e0, e1, e2 = _separation_scalars(xa, a, xb, b, L0, L1, L2, periodic, dim)
            rr = np.sqrt(r2)
            if n < cap:  # (else only counted: a second call with longer outputs writes them)
                ia[n] = a
                ja[n] = b
                r[n] = rr
                dx[n, 0] = e0
                if dim > 1:
                    dx[n, 1] = e1
                if dim > 2:
                    dx[n, 2] = e2
            n += rr < radius
        return n

    @numba.njit(cache=True)
    def _filter_compiled(xa, xb, ci, cj, L, periodic, radius, ia, ja, dx, r):  # pragma: no cover - compiled
        """``_filtered_numpy`` pair by pair: dx wrapped by rint, r from the squares added in axis order.
        Writes while there is room in the outputs and returns the number of pairs (as ``_fill_cells``).
        One loop for each dim (``_filter_dims``): 1.3 to 2 times as fast as one loop over the axes."""
        dim = xa.shape[1]
        L0 = L[0]
        L1 = L[1] if dim > 1 else 1.0
        L2 = L[2] if dim > 2 else 1.0
        if dim == 1:
            return _filter_dims(xa, xb, ci, cj, L0, L1, L2, periodic, radius, ia, ja, dx, r, 1)
        if dim == 2:
            return _filter_dims(xa, xb, ci, cj, L0, L1, L2, periodic, radius, ia, ja, dx, r, 2)
        return _filter_dims(xa, xb, ci, cj, L0, L1, L2, periodic, radius, ia, ja, dx, r, 3)

    @numba.njit(cache=True, inline="always")
    def _filter_rows_dims(xa, xb, starts, partners, L0, L1, L2, periodic, radius, rows, ja, dim):  # pragma: no cover
        """``_filter_rows_compiled`` for a constant dim, kept by counting as in ``_filter_dims``."""
        cap = ja.size
        n = 0
        rows[0] = 0
        for a in range(xa.shape[0]):
            for k in range(starts[a], starts[a + 1]):
                b = partners[k]
                if n < cap:
                    ja[n] = b
                n += np.sqrt(_separation_scalars(xa, a, xb, b, L0, L1, L2, periodic, dim)[0]) < radius
            rows[a + 1] = n
        return n

    @numba.njit(cache=True)
    def _filter_rows_compiled(xa, xb, starts, partners, L, periodic, radius, rows, ja):  # pragma: no cover
        """``_filter_compiled`` by rows: the candidates of each a (partners[starts[a]:starts[a + 1]]) closer than
        radius, rows[a + 1] the pairs of a and those before, ja their partners while there is room; returns
        their number."""
        dim = xa.shape[1]
        L0 = L[0]
        L1 = L[1] if dim > 1 else 1.0
        L2 = L[2] if dim > 2 else 1.0
        if dim == 1:
            return _filter_rows_dims(xa, xb, starts, partners, L0, L1, L2, periodic, radius, rows, ja, 1)
        if dim == 2:
            return _filter_rows_dims(xa, xb, starts, partners, L0, L1, L2, periodic, radius, rows, ja, 2)
        return _filter_rows_dims(xa, xb, starts, partners, L0, L1, L2, periodic, radius, rows, ja, 3)

    @numba.njit(cache=True)
    def _same_values_compiled(a, b):  # pragma: no cover - compiled
        for k in range(a.shape[0]):
            for d in range(a.shape[1]):
                if not a[k, d] == b[k, d]:
                    return False
        return True

    @numba.njit(cache=True)
    def _relative_move_compiled(xa, x0a, xb, x0b, L, periodic):  # pragma: no cover - compiled
        dim = xa.shape[1]
        c = np.zeros(dim)
        if xa.shape[0]:
            for x, x0, w in ((xa, x0a, 1.0 if not xb.shape[0] else 0.5), (xb, x0b, 0.5)):
                if x.shape[0]:
                    for d in range(dim):
                        total = 0.0
                        for k in range(x.shape[0]):
                            e = x[k, d] - x0[k, d]
                            if periodic:
                                e = _minimum_image(e, L[d])
                            total += e
                        c[d] += w * (total / x.shape[0])
        most = 0.0
        for x, x0 in ((xa, x0a), (xb, x0b)):
            for k in range(x.shape[0]):
                r2 = 0.0
                for d in range(dim):
                    e = x[k, d] - x0[k, d]
                    if periodic:
                        e = _minimum_image(e, L[d])
                    e -= c[d]
                    r2 += e * e
                if np.isnan(r2):
                    return np.nan
                most = max(most, np.sqrt(r2))
        return most


def count_pairs(xa: np.ndarray, xb: np.ndarray | None, radius: float, box: Box | None = None,
                fast: bool = True) -> int:
    """How many pairs ``cross_pairs(xa, xb, ...)`` finds (``self_pairs(xa, ...)`` when xb is None), without
    listing them: memory O(n), where the list takes 48 bytes a pair in 3D (the memory estimate of
    ``runner.estimate_bytes``, made before any list is built).

    With numba, the compiled search's count (its counting pass in 2D and 3D; in 1D, where a point has a few
    pairs, its list); without (or ``fast=False``), scipy's kd-tree, which counts the pairs with r <= the
    largest float below ``radius``, that is r < radius, from distances it rounds its own way: a pair at
    r = radius to round-off may be counted differently (the estimate only, never a result).
    """
    if not radius > 0.0 or xa.shape[0] == 0 or (xb is not None and xb.shape[0] == 0):
        return 0
    _check_periodic(radius, box)
    if _fast(fast, xa.shape[1]):  # the compiled search's own count: exactly the pairs it would list
        if xa.shape[1] == 1:  # (in 1D listed: a few pairs a point, as much memory as the points)
            return len(_pairs_1d_fast(xa, xa if xb is None else xb, radius, box, xb is None, None))
        return _pairs_cells_fast(xa, xa if xb is None else xb, radius, box, xb is None, None, count=True)
    from scipy.spatial import cKDTree

    def tree(x):
        if box is None or not box.periodic:
            return cKDTree(x)
        L = np.asarray(box.length, dtype=float)
        w = np.mod(x - box.lo, L)
        w = np.where(w >= L, w - L, w)  # np.mod(-tiny, L) rounds to L itself
        return cKDTree(w, boxsize=L)

    below = float(np.nextafter(radius, 0.0))
    ta = tree(xa)
    if xb is None:  # every unordered pair twice, and each point with itself
        return (int(ta.count_neighbors(ta, below)) - xa.shape[0]) // 2
    return int(ta.count_neighbors(tree(xb), below))


def brute_force_pairs(xa: np.ndarray, xb: np.ndarray, radius: float, box: Box | None = None) -> PairList:
    """The O(N^2) all-pairs search: the test oracle for :func:`cross_pairs`."""
    ia, jb = np.meshgrid(np.arange(len(xa)), np.arange(len(xb)), indexing="ij")
    return _finish(xa, xb, ia.ravel(), jb.ravel(), radius, box)


def scatter_add(n: int, *terms) -> np.ndarray:
    """out[k] = sum of w[p] over idx[p] = k for the terms (idx, w) in turn: the pair sums of (2.5), (2.18).

    The same numbers as ``out = np.zeros(...)`` followed by ``np.add.at(out, idx, w)`` for each term
    in turn (``scatter_add_at``, the oracle): np.bincount adds its weights into zeros one after the
    other in index order, as np.add.at does, so the terms are concatenated rather than summed.
    w is [p] (out [n]) or [p, dim] (out [n, dim]).
    """
    if len(terms) == 1:
        idx, w = terms[0]
    else:
        idx = np.concatenate([t[0] for t in terms])
        w = np.concatenate([t[1] for t in terms])
    if w.ndim == 1:
        return np.bincount(idx, weights=w, minlength=n)
    out = np.empty((n, w.shape[1]))
    for d in range(w.shape[1]):  # (one index for every axis: cheaper than a flattened [p * dim] index)
        out[:, d] = np.bincount(idx, weights=w[:, d], minlength=n)
    return out


def scatter_add_at(n: int, *terms) -> np.ndarray:
    """The oracle of :func:`scatter_add`: np.add.at of each term in turn into zeros."""
    out = np.zeros((n,) + terms[0][1].shape[1:])
    for idx, w in terms:
        np.add.at(out, idx, w)
    return out


def order_pairs(pairs: PairList, order: str, seed: int = 0) -> PairList:
    """Return the pairs in the named sweep order.

    gas_major : by gas index, then dust index (the canonical order);
    dust_major: by dust index, then gas index;
    distance  : by increasing separation (ties by gas, then dust index);
    random    : a permutation drawn from ``seed`` (deterministic);
    colour    : grouped by an edge colouring (pairs of one colour share no
                particle), colours in increasing order, canonical order within;
    symmetric : gas-major (the sweeps visit it forward and backward in turn, ``drag.pairwise_sweeps``).
    """
    n = len(pairs)
    if order in ("gas_major", "symmetric"):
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

if HAVE_NUMBA:  # the paper schemes' loops compiled ahead of time, where built (dustysph.ahead)
    from . import ahead

    ahead.install(globals())
