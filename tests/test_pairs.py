"""Pair finding against the brute-force all-pairs oracle (pairs.py)."""

import numpy as np
import pytest

from dustysph.pairs import Box, brute_force_pairs, cross_pairs, order_pairs, self_pairs


def _as_set(p):
    return {(int(i), int(j)) for i, j in zip(p.i, p.j)}


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("periodic", [False, True])
def test_cross_pairs_match_brute_force(dim, periodic):
    rng = np.random.default_rng(dim + 10 * periodic)
    L = 5.0
    xa = rng.uniform(0, L, (80, dim))
    xb = rng.uniform(0, L, (60, dim))
    box = Box(np.zeros(dim), np.full(dim, L), periodic=True) if periodic else None
    fast = cross_pairs(xa, xb, 0.9, box)
    slow = brute_force_pairs(xa, xb, 0.9, box)
    assert _as_set(fast) == _as_set(slow)
    assert np.array_equal(fast.i, slow.i) and np.array_equal(fast.j, slow.j)  # same canonical order
    assert np.allclose(fast.dx, slow.dx, atol=1e-15)
    assert np.all(fast.r < 0.9)


@pytest.mark.parametrize("dim", [1, 2])
def test_self_pairs_are_the_upper_triangle(dim):
    rng = np.random.default_rng(3)
    x = rng.uniform(0, 4, (70, dim))
    p = self_pairs(x, 0.7)
    slow = brute_force_pairs(x, x, 0.7)
    expect = {(i, j) for i, j in _as_set(slow) if i < j}
    assert _as_set(p) == expect


def test_periodic_wraps_across_the_ends():
    box = Box(np.array([0.0]), np.array([1.0]), periodic=True)
    p = cross_pairs(np.array([[0.02]]), np.array([[0.97]]), 0.1, box)
    assert len(p) == 1 and p.dx[0, 0] == pytest.approx(0.05)


def test_orders_are_permutations():
    rng = np.random.default_rng(0)
    p = cross_pairs(rng.uniform(0, 1, (30, 1)), rng.uniform(0, 1, (30, 1)), 0.15)
    for order in ("gas_major", "dust_major", "distance", "random"):
        q = order_pairs(p, order, seed=4)
        assert _as_set(q) == _as_set(p)
    d = order_pairs(p, "dust_major")
    assert np.all(np.diff(d.j) >= 0)
    assert np.all(np.diff(order_pairs(p, "distance").r) >= 0)
    assert np.array_equal(order_pairs(p, "random", 4).i, order_pairs(p, "random", 4).i)  # deterministic
    with pytest.raises(ValueError):
        order_pairs(p, "sideways")
