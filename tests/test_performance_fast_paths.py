"""The fast paths against their oracles: compiled pair search, coefficients and sweeps,
the edge colouring and the coloured numpy sweep.

Every fast path must reproduce its plain oracle in the same pair order to
round-off: the compiled loops do the same floating-point operations in the same
order, so in 1D they agree bit for bit (asserted exactly); in 2D and 3D the dot
products may be summed differently, so there we allow 1e-13 relative, a few
units in the last place over a few hundred chained updates.
"""

import numpy as np
import pytest

from dustysph import colouring, drag
from dustysph.pairs import ORDERS, Box, brute_force_pairs, cross_pairs, order_pairs, self_pairs

RNG_SEEDS = range(6)


def _system(seed, dim, n_g=40, n_d=30):
    rng = np.random.default_rng(seed)
    x_g = rng.uniform(-1.0, 1.0, (n_g, dim))
    x_d = rng.uniform(-1.0, 1.0, (n_d, dim))
    h = 0.15 if dim == 1 else 0.3
    pairs = cross_pairs(x_g, x_d, 2 * h)
    m_g = rng.uniform(0.5, 2.0, n_g) * 0.01
    m_d = rng.uniform(0.5, 2.0, n_d) * 0.01
    rh_g = rng.uniform(0.5, 1.5, n_g)
    rh_d = rng.uniform(0.5, 1.5, n_d)
    v_g = rng.normal(size=(n_g, dim))
    v_d = rng.normal(size=(n_d, dim))
    return pairs, h, m_g, m_d, rh_g, rh_d, v_g, v_d


@pytest.mark.parametrize("seed", RNG_SEEDS)
@pytest.mark.parametrize("periodic", [False, True])
def test_compiled_1d_pair_search_equals_numpy_and_brute_force(seed, periodic):
    rng = np.random.default_rng(seed)
    box = Box(np.array([-1.0]), np.array([1.0]), periodic=periodic)
    x_a = rng.uniform(-1, 1, (rng.integers(1, 80), 1))
    x_b = rng.uniform(-1, 1, (rng.integers(1, 80), 1))
    if seed % 2:  # lattice-like positions: ties and exact distances
        x_a, x_b = np.round(x_a * 25) / 25, np.round(x_b * 25) / 25
    radius = float(rng.uniform(0.02, 0.45))
    b = box if periodic else None
    for fast_pl, slow_pl in [(cross_pairs(x_a, x_b, radius, b, fast=True), cross_pairs(x_a, x_b, radius, b, fast=False)),
                             (self_pairs(x_a, radius, b, fast=True), self_pairs(x_a, radius, b, fast=False))]:
        for name in ("i", "j", "dx", "r"):
            np.testing.assert_array_equal(getattr(fast_pl, name), getattr(slow_pl, name), err_msg=name)
    brute = brute_force_pairs(x_a, x_b, radius, b)
    fast_pl = cross_pairs(x_a, x_b, radius, b)
    np.testing.assert_array_equal(fast_pl.i, brute.i)
    np.testing.assert_array_equal(fast_pl.j, brute.j)


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_compiled_coefficients_equal_numpy(dim):
    pairs, h, m_g, m_d, rh_g, rh_d, *_ = _system(1, dim)
    fast = drag.s_coefficients(pairs, 7.0, rh_g, rh_d, h, dim, 0.001, fast=True)
    slow = drag.s_coefficients(pairs, 7.0, rh_g, rh_d, h, dim, 0.001, fast=False)
    # q**3 (numpy) and q*q*q (compiled) may round differently: a few ulp
    np.testing.assert_allclose(fast, slow, rtol=4e-15, atol=0)


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("scheme", drag.SCHEMES)
@pytest.mark.parametrize("dim", [1, 2, 3])
def test_fast_sweep_equals_python_oracle_in_the_same_order(order, scheme, dim):
    pairs, h, m_g, m_d, rh_g, rh_d, v_g, v_d = _system(2, dim)
    pairs = order_pairs(pairs, order, seed=5)
    s = drag.s_coefficients(pairs, 50.0, rh_g, rh_d, h, dim, 0.001, fast=False)
    fast = drag.implicit_drag(scheme, pairs, s, m_g, m_d, v_g, v_d, 0.01, 3, fast=True)
    slow = drag.implicit_drag(scheme, pairs, s, m_g, m_d, v_g, v_d, 0.01, 3, fast=False)
    if dim == 1:
        np.testing.assert_array_equal(fast[0], slow[0])
        np.testing.assert_array_equal(fast[1], slow[1])
    else:
        np.testing.assert_allclose(fast[0], slow[0], rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose(fast[1], slow[1], rtol=1e-13, atol=1e-13)
    # the sweep really depends on the order (so the check above is not vacuous)
    if scheme in drag.PAIRWISE and order == "random":
        other = drag.implicit_drag(scheme, order_pairs(pairs, "distance"), s, m_g, m_d, v_g, v_d, 0.01, 3)
        assert np.abs(other[0] - fast[0]).max() > 1e-8


def _random_bipartite(seed, n_u=30, n_w=25, n_e=250):
    rng = np.random.default_rng(seed)
    edges = np.unique(np.stack([rng.integers(0, n_u, n_e), rng.integers(0, n_w, n_e)], 1), axis=0)
    return edges[rng.permutation(len(edges))].T


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_edge_colouring_is_proper_with_max_degree_colours(seed):
    i, j = _random_bipartite(seed)
    colour = colouring.edge_colouring(i, j)
    assert colouring.is_proper(i, j, colour)
    assert colour.max() + 1 == colouring.max_degree(i, j)
    # the compiled kernel and the plain Python function give the same colouring
    np.testing.assert_array_equal(colour, colouring.edge_colouring(i, j, compiled=False))
    pairs = _system(seed, 1, 200, 200)[0]
    colour = colouring.edge_colouring(pairs.i, pairs.j)
    assert colouring.is_proper(pairs.i, pairs.j, colour)
    assert colour.max() + 1 == colouring.max_degree(pairs.i, pairs.j)


def test_is_proper_detects_a_clash():
    i, j = np.array([0, 0, 1]), np.array([0, 1, 1])
    assert not colouring.is_proper(i, j, np.array([0, 0, 1]))
    assert colouring.is_proper(i, j, np.array([0, 1, 0]))


@pytest.mark.parametrize("scheme", sorted(drag.PAIRWISE))
@pytest.mark.parametrize("dim", [1, 2, 3])
def test_coloured_numpy_sweep_equals_sequential_sweep_in_colour_order(scheme, dim):
    pairs, h, m_g, m_d, rh_g, rh_d, v_g, v_d = _system(3, dim, 60, 50)
    order, bounds = colouring.colour_groups(colouring.edge_colouring(pairs.i, pairs.j))
    cp = pairs.take(order)
    np.testing.assert_array_equal(cp.i, order_pairs(pairs, "colour").i)  # the same order as order_pairs
    s = drag.s_coefficients(cp, 80.0, rh_g, rh_d, h, dim, 0.001, fast=False)
    code = drag.PAIRWISE[scheme]
    got = drag.coloured_sweeps(cp.i, cp.j, cp.dx, s, bounds, m_g, m_d, v_g, v_d, 0.01, 2, code)
    want = drag.pairwise_sweeps_python(cp.i, cp.j, cp.dx, s, m_g, m_d, v_g, v_d, 0.01, 2, code)
    np.testing.assert_array_equal(got[0], want[0])  # the same arithmetic in the same order, in any dimension
    np.testing.assert_array_equal(got[1], want[1])


# -- the per-step checks: the compiled passes against their numpy oracles --------------------------


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_compiled_equality_of_positions_equals_numpy(seed):
    from dustysph import pairs

    rng = np.random.default_rng(seed)
    a = rng.normal(size=(rng.integers(1, 50), rng.integers(1, 4)))
    for b, expect in ((a.copy(), True), (a[:-1].copy(), False), (a.T.copy(), a.shape == a.T.shape)):
        assert pairs.same_values(a, b) is expect is bool((a.shape == b.shape) and (a == b).all())
    b = a.copy()
    k = rng.integers(a.size)
    b.flat[k] = np.nextafter(b.flat[k], np.inf) if seed % 2 else b.flat[k] + 1.0  # one element: a ulp, or more
    assert pairs.same_values(a, b) is False
    c = a.copy()
    c[0, 0] = np.nan  # NaN equals nothing, itself included, as (a == b).all() says
    assert pairs.same_values(c, c.copy()) is False


def _phase(rng, n, dim):
    from dustysph.state import Phase

    return Phase(x=rng.normal(size=(n, dim)), v=rng.normal(size=(n, dim)), m=rng.uniform(0.1, 1.0, n),
                 rhohat=rng.uniform(0.1, 1.0, n), theta=rng.uniform(0.1, 1.0, n))


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_compiled_physical_check_equals_numpy(seed, monkeypatch):
    """Each way a phase can be unphysical (a non-finite value in any field, a mass or density <= 0, a
    fraction outside (0, top]) is caught by the compiled pass exactly where the numpy pass catches it."""
    from dustysph import runner

    rng = np.random.default_rng(seed)
    dim = 1 + seed % 3
    bad = [("x", np.inf), ("v", np.nan), ("m", 0.0), ("m", np.inf), ("rhohat", -1.0), ("rhohat", np.nan),
           ("theta", 0.0), ("theta", 1.0 + 2e-3), ("theta", np.nan)]
    cases = [(_phase(rng, 20, dim), True)]
    for field, value in bad:
        p = _phase(rng, 20, dim)
        arr = getattr(p, field).copy()
        arr.flat[rng.integers(arr.size)] = value
        cases.append((p.with_(**{field: arr}), False))
    for p, expect in cases:
        compiled = runner._physical(p, 1.0 + 1e-3)
        monkeypatch.setattr(runner, "HAVE_NUMBA", False)
        oracle = runner._physical(p, 1.0 + 1e-3)
        monkeypatch.setattr(runner, "HAVE_NUMBA", True)
        assert compiled is expect and oracle is expect
