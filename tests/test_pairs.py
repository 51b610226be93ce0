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


# -- the compiled searches (1D sorted, 2D/3D cell lists) against brute force ---------------------

from dustysph import pairs as pairs_module  # noqa: E402
from dustysph.storage import ArrayPool  # noqa: E402

FIELDS = ("i", "j", "dx", "r")


def _assert_identical(got, want, what=""):
    for name in FIELDS:
        a, b = getattr(got, name), getattr(want, name)
        assert a.shape == b.shape, (what, name, a.shape, b.shape)
        np.testing.assert_array_equal(a, b, err_msg=f"{what} {name}")


def _configurations(dim, periodic):
    """(xa, xb, radius, box): random clouds, lattices with exact distances, edge radii, empty sets."""
    rng = np.random.default_rng(100 * dim + periodic)
    L = 2.0
    box = Box(np.full(dim, -1.0), np.full(dim, 1.0), periodic=True) if periodic else None
    side = 6 if dim == 3 else 10
    axis = -1.0 + (np.arange(side) + 0.5) * (L / side)
    lattice = np.stack(np.meshgrid(*([axis] * dim), indexing="ij"), -1).reshape(-1, dim)
    dp = L / side
    out = []
    for radius in (0.3, 0.55, 0.99 if periodic else 1.7):
        out.append((rng.uniform(-1, 1, (70, dim)), rng.uniform(-1, 1, (50, dim)), radius, box))
    for radius in (dp, 2 * dp, np.sqrt(2) * dp, 1.5 * dp):  # distances exactly on the radius
        out.append((lattice, lattice + 0.5 * dp * (np.arange(dim) == 0), radius, box))
        out.append((lattice, lattice, radius, box))
    out.append((rng.uniform(-1, 1, (40, dim)), rng.uniform(-1, 1, (30, dim)), 1e-3, box))  # (almost) no pairs
    if not periodic:  # positions outside any box, far apart clusters (a coarse grid), huge radius
        far = np.concatenate([rng.uniform(0, 1, (20, dim)), 1e6 + rng.uniform(0, 1, (20, dim))])
        out.append((far, far[::-1].copy(), 0.2, None))
        out.append((rng.uniform(-1, 1, (30, dim)), rng.uniform(-1, 1, (30, dim)), 50.0, None))
    else:  # positions outside the box are wrapped; a radius just under half the box
        out.append((rng.uniform(-3, 3, (60, dim)), rng.uniform(-3, 3, (40, dim)), 0.999, box))
    out.append((np.zeros((0, dim)), rng.uniform(-1, 1, (10, dim)), 0.5, box))  # an empty phase
    out.append((rng.uniform(-1, 1, (10, dim)), np.zeros((0, dim)), 0.5, box))
    return out


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("periodic", [False, True])
def test_compiled_search_equals_brute_force_in_value_and_order(dim, periodic):
    if not pairs_module.HAVE_NUMBA:
        pytest.skip("numba is not installed: the compiled searches are not there")
    pool = ArrayPool()
    for k, (xa, xb, radius, box) in enumerate(_configurations(dim, periodic)):
        brute = brute_force_pairs(xa, xb, radius, box)
        _assert_identical(cross_pairs(xa, xb, radius, box), brute, f"cross {k}")
        _assert_identical(cross_pairs(xa, xb, radius, box, pool=pool), brute, f"cross pooled {k}")
        _assert_identical(cross_pairs(xa, xb, radius, box, fast=False), brute, f"numpy {k}")
        upper = brute_force_pairs(xa, xa, radius, box)
        upper = upper.take(upper.i < upper.j)
        _assert_identical(self_pairs(xa, radius, box, pool=pool), upper, f"self {k}")
        _assert_identical(self_pairs(xa, radius, box, fast=False), upper, f"self numpy {k}")


def test_search_results_survive_later_searches_into_the_same_pool():
    # storage is reused only once nothing refers to it: a list that is still held keeps its values
    rng = np.random.default_rng(5)
    pool = ArrayPool()
    x = [rng.uniform(-1, 1, (400, 3)) for _ in range(4)]
    held = [cross_pairs(x[k], x[k + 1], 0.4, pool=pool) for k in range(3)]
    for k in range(3):
        _assert_identical(held[k], brute_force_pairs(x[k], x[k + 1], 0.4), f"held {k}")


def test_radius_zero_or_negative_gives_no_pairs():
    x = np.zeros((3, 2))
    for radius in (0.0, -1.0):
        for fast in (True, False):
            assert len(cross_pairs(x, x, radius, fast=fast)) == 0 and len(self_pairs(x, radius, fast=fast)) == 0


def test_periodic_box_must_exceed_twice_the_radius_in_every_path():
    box = Box(np.zeros(3), np.ones(3), periodic=True)
    x = np.full((2, 3), 0.5)
    for fast in (True, False):
        with pytest.raises(ValueError, match="half the periodic box"):
            cross_pairs(x, x, 0.5, box, fast=fast)


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("periodic", [False, True])
@pytest.mark.parametrize("upper", [False, True])
def test_a_skin_list_gives_the_bytes_of_a_new_search_as_the_points_move(dim, periodic, upper):
    """pairs.SkinList against a new search after every move, bit for bit (pairs, order, dx, r): moves
    below half the skin (the candidates filtered), across the periodic edge, above it (a new search),
    a point added (a new search), and points leaving and entering the list's reach."""
    from dustysph.pairs import SkinList, cross_pairs, self_pairs

    rng = np.random.default_rng(10 * dim + 2 * periodic + upper)
    n, radius = {1: 60, 2: 150, 3: 200}[dim], {1: 0.05, 2: 0.12, 3: 0.25}[dim]
    box = Box(np.zeros(dim), np.ones(dim), periodic=periodic)
    xa, xb = rng.uniform(0, 1, (n, dim)), rng.uniform(0, 1, (n + 7, dim))
    skin = SkinList(radius, box if periodic else None, upper)
    steps = 0
    for move in [0.0] + [0.02 * radius] * 12 + [0.6 * radius, 0.01 * radius, "grow"] + [0.1 * radius] * 4:
        if move == "grow":
            xa = np.concatenate([xa, rng.uniform(0, 1, (1, dim))])
        else:
            xa = xa + rng.uniform(-move, move, xa.shape)
            xb = xb + rng.uniform(-move, move, xb.shape)
            if periodic:
                xa, xb = np.mod(xa, 1.0), np.mod(xb, 1.0)
        got = skin(xa) if upper else skin(xa, xb)
        want = (self_pairs(xa, radius, box if periodic else None) if upper
                else cross_pairs(xa, xb, radius, box if periodic else None))
        for f in ("i", "j", "dx", "r"):
            g, w = getattr(got, f), getattr(want, f)
            assert g.shape == w.shape and g.dtype == w.dtype and g.tobytes() == w.tobytes(), (move, f)
        steps += 1
    assert 3 <= skin.searches < steps / 2  # the small moves reuse the candidates, the large ones do not


@pytest.mark.parametrize("dim", [1, 2])
def test_the_numpy_filter_is_the_compiled_one(dim):
    from dustysph import pairs as pairs_module

    if not pairs_module.HAVE_NUMBA:
        pytest.skip("numba is not installed")
    rng = np.random.default_rng(dim)
    x = rng.uniform(0, 1, (300, dim))
    for box in (None, Box(np.zeros(dim), np.ones(dim), periodic=True)):
        cand = pairs_module.self_pairs(x, 0.15, box)
        y = np.mod(x + rng.uniform(-0.01, 0.01, x.shape), 1.0)
        fast = pairs_module._filtered(y, y, cand.i, cand.j, 0.1, box, None)
        slow = pairs_module._filtered_numpy(y, y, cand.i, cand.j, 0.1, box)
        for f in ("i", "j", "dx", "r"):
            assert getattr(fast, f).tobytes() == getattr(slow, f).tobytes()
        # outputs sized from the last count: too short (made again), and enough (as long as the pairs and a little)
        for last in (1, len(slow)):
            sized = pairs_module._filtered(y, y, cand.i, cand.j, 0.1, box, None, last=last)
            assert all(getattr(sized, f).tobytes() == getattr(slow, f).tobytes() for f in ("i", "j", "dx", "r"))
            assert sized.r.base.size <= len(slow) + len(slow) // 16 + 16 < cand.r.size


def test_a_skin_list_of_fast_particles_gives_up_its_skin_and_still_the_bytes_of_a_search():
    from dustysph.pairs import SkinList

    rng = np.random.default_rng(5)
    box = Box(np.zeros(2), np.ones(2), periodic=True)
    x = rng.uniform(0, 1, (200, 2))
    skin = SkinList(0.1, box, True)
    for step in range(8):  # every step further than half the skin
        x = np.mod(x + rng.uniform(-0.05, 0.05, x.shape), 1.0)
        got, want = skin(x), self_pairs(x, 0.1, box)
        assert all(getattr(got, f).tobytes() == getattr(want, f).tobytes() for f in ("i", "j", "dx", "r"))
    assert skin.plain and skin.searches == 2  # two candidate sets that served one list each, then plain


@pytest.mark.parametrize("upper", [False, True])
def test_a_skin_list_narrows_its_skin_for_slow_points_and_widens_it_again(upper):
    """The skin sized from the points' speed (pairs.SkinList): a lattice whose points barely move narrows its
    skin after SKIN_ADAPT_AFTER lists (its next shell of neighbours, just beyond the radius, then falls out
    of the candidates), and when the points speed up a new search widens it again; every list is the bytes
    of a new search."""
    from dustysph import pairs as pairs_module
    from dustysph.pairs import SKIN_ADAPT_AFTER, SKIN_MIN, SkinList

    rng = np.random.default_rng(7 + upper)
    side, dim = 8, 3
    box = Box(np.zeros(dim), np.ones(dim), periodic=True)
    axis = (np.arange(side) + 0.5) / side
    xa = np.stack(np.meshgrid(*([axis] * dim), indexing="ij"), -1).reshape(-1, dim)
    xb = np.mod(xa + 0.5 / side, 1.0)
    radius = 2.0 / side  # the lattice's next shell lies at sqrt(5)/side: within 1.25 radius, beyond 1.05
    skin = SkinList(radius, box, upper)
    candidates = []
    moves = [1e-7] * (SKIN_ADAPT_AFTER + 4) + [0.05 * radius] * 3 + [1e-7] * 4
    for move in moves:
        xa = np.mod(xa + rng.uniform(-move, move, xa.shape), 1.0)
        xb = np.mod(xb + rng.uniform(-move, move, xb.shape), 1.0)
        got = skin(xa) if upper else skin(xa, xb)
        want = self_pairs(xa, radius, box) if upper else cross_pairs(xa, xb, radius, box)
        for f in ("i", "j", "dx", "r"):
            g, w = getattr(got, f), getattr(want, f)
            assert g.shape == w.shape and g.dtype == w.dtype and g.tobytes() == w.tobytes(), (move, f)
        candidates.append((skin.skin, skin._ci.size))
    assert skin.narrowings >= 1
    first, narrowed = candidates[0], candidates[SKIN_ADAPT_AFTER + 1]
    assert first[0] == pairs_module.SKIN * radius and narrowed[0] == pytest.approx(SKIN_MIN * radius)
    assert narrowed[1] < first[1]  # fewer candidates to filter
    assert candidates[SKIN_ADAPT_AFTER + 6][0] > narrowed[0]  # the fast moves widened it


def test_the_compiled_wrap_into_the_box_is_numpys_remainder_bit_for_bit():
    """pairs.wrap_into_box against box.lo + np.mod(x - box.lo, box.length) (the integrators' wrap before it),
    on points inside, just outside, far outside, on the edges, -0, tiny and huge values, nan and inf."""
    from dustysph.pairs import wrap_into_box

    rng = np.random.default_rng(11)
    special = np.array([0.0, -0.0, 1.0, -1.0, 2.0, -2.0, 1 - 1e-17, -1e-17, 1e-300, -5e-324, 3.0, 1e17, -1e17,
                        np.nan, np.inf, -np.inf])
    for lo, hi in (([0.0, 0.0, 0.0], [1.0, 1.0, 1.0]), ([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]),
                   ([0.0, -0.5, 0.3], [1.0, 2.5, 1.0])):
        box = Box(np.array(lo), np.array(hi), periodic=True)
        for x in (rng.uniform(-0.1, 1.1, (3000, 3)), rng.uniform(-1e3, 1e3, (3000, 3)),
                  rng.normal(0.0, 1e-16, (300, 3)), np.stack([special, special[::-1], np.roll(special, 3)], 1)):
            with np.errstate(invalid="ignore"):
                want = box.lo + np.mod(x - box.lo, box.length)
            got = wrap_into_box(x, box)
            assert got.tobytes() == want.tobytes() or np.array_equal(got, want, equal_nan=True) and (
                np.signbit(got) == np.signbit(want))[~np.isnan(want)].all()
            inplace = x.copy()
            assert wrap_into_box(inplace, box, inplace) is inplace and inplace.tobytes() == got.tobytes()


@pytest.mark.parametrize("dim", [1, 3])
def test_a_skin_list_keeps_its_candidates_while_every_point_streams_alike(dim):
    """pairs.SkinList measures the moves from the points' common displacement: a periodic box streaming as
    a whole (each step further than the skin) keeps its candidates, and every list is a new search's."""
    from dustysph.pairs import SkinList

    rng = np.random.default_rng(20 + dim)
    box = Box(np.zeros(dim), np.ones(dim), periodic=True)
    radius = 0.05 if dim == 1 else 0.2
    xa, xb = rng.uniform(0, 1, (80, dim)), rng.uniform(0, 1, (90, dim))
    skin = SkinList(radius, box, False)
    drift = np.full(dim, 0.7 * radius)  # more than the widest skin a step
    for step in range(10):
        jiggle = rng.uniform(-1e-3, 1e-3, (2, dim)) * radius  # the points' own moves, far under the skin
        xa, xb = np.mod(xa + drift + jiggle[0], 1.0), np.mod(xb + drift + jiggle[1], 1.0)
        got, want = skin(xa, xb), cross_pairs(xa, xb, radius, box)
        assert all(getattr(got, f).tobytes() == getattr(want, f).tobytes() for f in ("i", "j", "dx", "r"))
    assert skin.searches - skin.narrowings == 1 and not skin.plain  # (a narrowing: the points barely move)
    # one set streaming against the other: the relative move counts (half of it each side of c)
    xa = np.mod(xa + 0.6 * radius, 1.0)
    got, want = skin(xa, xb), cross_pairs(xa, xb, radius, box)
    assert all(getattr(got, f).tobytes() == getattr(want, f).tobytes() for f in ("i", "j", "dx", "r"))
    assert skin.searches - skin.narrowings == 2
