"""Edge colouring of the bipartite gas-dust pair graph: the colour order of a pair list.

A sweep of the pairwise drag (Monaghan 1997, sections 3 and 4) is
sequential: each pair update reads the velocities the previous updates
wrote.  Pairs that share no particle commute, so if the pairs are ordered
colour by colour, where no two pairs of one colour share a particle, every
colour group can be updated at once and the result is *exactly* the
sequential sweep in that order (the same arithmetic on the same numbers).

The pair graph is bipartite (gas on one side, dust on the other), so by
Koenig's edge-colouring theorem it can be coloured with exactly Delta
colours, Delta its maximum degree; no proper colouring has fewer, because
the Delta pairs of the busiest particle all need different colours.
:func:`edge_colouring` reaches Delta by the alternating-path method: colour
the pairs one at a time; if the colour ``a`` free at the gas end is taken at
the dust end, where ``b`` is free, swap ``a`` and ``b`` along the path of
alternating ``a``/``b`` pairs that starts at the dust end.  In a bipartite
graph that path never returns to the gas end, so afterwards ``a`` is free at
both (e.g. Schrijver, Combinatorial Optimization, 2003, section 20.1).
Cost: O(P) per swap path in the worst case; on an SPH lattice the paths are
a few pairs long, so it is close to linear in the number of pairs P.

The loop is plain Python, compiled by numba when it is installed (the same
function either way, so both give the same colouring).  The sweep over the
colour groups, threaded, is the drag's (``drag.coloured_drag``); this module
knows pair lists only (``pairs.order_pairs`` takes its colour order from here).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .storage import empty

try:
    import numba

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised on machines without numba
    HAVE_NUMBA = False


def _alternating_path_colouring(u, w, colour, at_u, at_w, path):
    """Colour the edges (u[e], w[e]) of a bipartite graph with delta colours, into ``colour``.

    ``at_u[x, c]`` / ``at_w[y, c]`` [n_vertices, delta] hold the edge of
    colour c at a vertex, or -1; ``path`` is scratch as long as u.  All four
    are given uninitialised (storage reused from one call to the next).
    """
    n = u.size
    colour[:] = -1
    at_u[:, :] = -1
    at_w[:, :] = -1
    for e in range(n):
        x = u[e]
        y = w[e]
        a = 0
        while at_u[x, a] != -1:  # a colour free at the gas end (one exists: degree <= delta)
            a += 1
        if at_w[y, a] != -1:
            b = 0
            while at_w[y, b] != -1:  # a colour free at the dust end
                b += 1
            if at_u[x, b] == -1:
                a = b  # free at both ends already
            else:
                # The a/b alternating path from y: y -a- . -b- . -a- ...; it cannot reach x.
                m = 0
                side = 1  # 1: at a dust vertex, looking for colour c; 0: at a gas vertex
                v = y
                c = a
                while True:
                    f = at_w[v, c] if side == 1 else at_u[v, c]
                    if f == -1:
                        break
                    path[m] = f
                    m += 1
                    v = u[f] if side == 1 else w[f]
                    side = 1 - side
                    c = b if c == a else a
                for k in range(m):  # clear, then re-enter with the colours swapped
                    f = path[k]
                    at_u[u[f], colour[f]] = -1
                    at_w[w[f], colour[f]] = -1
                for k in range(m):
                    f = path[k]
                    c = b if colour[f] == a else a
                    colour[f] = c
                    at_u[u[f], c] = f
                    at_w[w[f], c] = f
        colour[e] = a
        at_u[x, a] = e
        at_w[y, a] = e


if HAVE_NUMBA:
    _colouring_kernel = numba.njit(cache=True)(_alternating_path_colouring)
else:  # pragma: no cover
    _colouring_kernel = _alternating_path_colouring


def max_degree(i: np.ndarray, j: np.ndarray) -> int:
    """Delta: the largest number of pairs any gas or dust particle belongs to."""
    if i.size == 0:
        return 0
    return int(max(np.bincount(i).max(), np.bincount(j).max()))


def edge_colouring(i: np.ndarray, j: np.ndarray, compiled: bool = True, pool=None) -> np.ndarray:
    """A proper edge colouring of the pairs (i[p], j[p]) with exactly Delta colours.

    i : [n_pairs] gas indices, j : [n_pairs] dust indices (one pair at most
    once).  Returns colour[p] in 0 .. Delta-1; pairs of one colour share no
    particle.  Deterministic: it depends only on the pairs and their order.
    ``pool``: a ``storage.ArrayPool`` to take the storage from.
    """
    i, j = (np.ascontiguousarray(a if a.dtype in (np.int32, np.int64) else a.astype(np.int64))
            for a in (np.asarray(i), np.asarray(j)))  # a pair list's own indices (int32) without a copy
    if i.size == 0:
        return np.zeros(0, np.int64)
    delta = max_degree(i, j)
    n_u, n_w = int(i.max()) + 1, int(j.max()) + 1
    colour, path = empty(pool, i.size, np.int64), empty(pool, i.size, np.int64)
    at_u, at_w = empty(pool, (n_u, delta), np.int64), empty(pool, (n_w, delta), np.int64)
    (_colouring_kernel if compiled else _alternating_path_colouring)(i, j, colour, at_u, at_w, path)
    return colour


def colour_groups(colour: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The colour order and its group boundaries.

    Returns (order, bounds): ``order`` sorts the pairs by colour, keeping the
    given order within a colour (the ``colour`` order of ``pairs.order_pairs``);
    colour c is order[bounds[c]:bounds[c + 1]].
    """
    key = colour.astype(np.int16) if colour.size and colour.max() < 2**15 else colour
    order = np.argsort(key, kind="stable")  # = lexsort((arange, colour)); radix sort on int16
    bounds = np.concatenate([[0], np.cumsum(np.bincount(colour))]) if colour.size else np.zeros(1, np.int64)
    return order, bounds.astype(np.int64)


def is_proper(i: np.ndarray, j: np.ndarray, colour: np.ndarray) -> bool:
    """True when no two pairs of one colour share a gas or a dust particle."""
    n = int(colour.max()) + 1 if colour.size else 1
    key_i = i.astype(np.int64) * n + colour
    key_j = j.astype(np.int64) * n + colour
    return np.unique(key_i).size == i.size and np.unique(key_j).size == j.size


# -- the colour order of a pair list ----------------------------------------------------------------

if HAVE_NUMBA:

    @numba.njit(cache=True)
    def _group_by_colour(colour, n_colours, i, j, dx, r, bounds, gi, gj, gdx, gr):  # pragma: no cover - compiled
        """The pairs regrouped by colour, keeping their order within a colour (a stable counting sort).

        The same permutation as ``colour_groups``; bounds [n_colours + 1].
        """
        bounds[:] = 0
        for p in range(colour.size):
            bounds[colour[p] + 1] += 1
        for c in range(n_colours):
            bounds[c + 1] += bounds[c]
        for p in range(colour.size):
            c = colour[p]
            q = bounds[c]
            gi[q] = i[p]
            gj[q] = j[p]
            for d in range(dx.shape[1]):
                gdx[q, d] = dx[p, d]
            gr[q] = r[p]
            bounds[c] = q + 1
        for c in range(n_colours, 0, -1):
            bounds[c] = bounds[c - 1]
        bounds[0] = 0


def colour_order(pairs, pool=None):
    """(pairs in the colour order of ``pairs.order_pairs``, group bounds): colour c is [bounds[c], bounds[c+1]).

    ``pool``: a ``storage.ArrayPool`` for the storage of the colouring and
    of the reordered list (the compiled path writes into it; the numpy path
    is ``colour_groups`` and ``PairList.take``).
    """
    return group_by_colour(pairs, edge_colouring(pairs.i, pairs.j, compiled=HAVE_NUMBA, pool=pool), pool)


def group_by_colour(pairs, colour, pool=None):
    """The pairs regrouped colour by colour, their order kept within a colour, and the group bounds
    (the same kind of pair list, ``pairs.PairList``, with its arrays regrouped)."""
    if not HAVE_NUMBA or not colour.size:
        order, bounds = colour_groups(colour)
        return pairs.take(order), bounds
    n, dim = len(pairs), pairs.dx.shape[1]
    n_colours = int(colour.max()) + 1
    bounds = np.empty(n_colours + 1, np.int64)
    gi, gj = empty(pool, n, pairs.i.dtype), empty(pool, n, pairs.j.dtype)
    gdx, gr = empty(pool, (n, dim)), empty(pool, n)
    _group_by_colour(colour, n_colours, pairs.i, pairs.j, np.ascontiguousarray(pairs.dx), pairs.r, bounds,
                     gi, gj, gdx, gr)
    return replace(pairs, i=gi, j=gj, dx=gdx, r=gr), bounds
