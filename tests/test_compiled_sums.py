"""The compiled pair sums (numba) against their numpy forms, bit for bit.

Every case's outputs must be the same bytes with and without numba, so equality here is exact (no
tolerance): the compiled loops do the numpy forms' operations in their order.  Random pair lists in
1, 2 and 3 dimensions (periodic and open, with wall ghosts), including the empty list, the
coincident pair (r = 0) and pairs at the edges of the kernel's branches.
"""

import numpy as np
import pytest

from dustysph import continuity, kernel, pairs, pressure, viscosity
from dustysph.pairs import Box, cross_pairs, self_pairs
from dustysph.state import Phase
from dustysph.walls import MirrorWalls

pytestmark = pytest.mark.skipif(not pairs.HAVE_NUMBA, reason="numba is not installed: only the numpy forms run")


def same(a, b) -> bool:
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


def phases(rng, dim, n_g, n_d, h):
    L = 1.0
    x_g, x_d = rng.uniform(0, L, (n_g, dim)), rng.uniform(0, L, (n_d, dim))
    if n_g > 1:
        x_g[1] = x_g[0]  # a coincident pair: r = 0
    if n_g > 3:  # a pair at r = h and one just inside 2h (the branches of F)
        x_g[3] = x_g[2]
        x_g[3, 0] += h
    v = lambda n: rng.standard_normal((n, dim)) * 10.0 ** rng.integers(-3, 3, (n, 1))
    v_g, v_d = v(n_g), v(n_d)
    if n_g:
        v_g[::5] = -0.0  # signed zeros in the products
    pos = lambda n: rng.uniform(0.5, 2.0, n)
    return (Phase(x_g, v_g, pos(n_g), pos(n_g), rng.uniform(0.9, 1.0, n_g)),
            Phase(x_d, v_d, pos(n_d), pos(n_d), rng.uniform(0.001, 0.01, n_d)))


CASES = [(dim, n, periodic) for dim in (1, 2, 3) for n in (0, 1, 40) for periodic in (False, True)]


@pytest.mark.parametrize("dim, n, periodic", CASES)
def test_the_compiled_sums_are_the_numpy_forms(dim, n, periodic):
    rng = np.random.default_rng(100 * dim + n + periodic)
    h = 0.1 if dim < 3 else 0.2
    box = Box(np.zeros(dim), np.ones(dim), periodic) if periodic else None
    gas, dust = phases(rng, dim, n, n + 3 if n else 0, h)
    if not periodic:  # wall ghosts on the last axis, as the layer's walls add them
        gas, _ = MirrorWalls(0.0, 1.0, 2 * h, lam=0.3, axis=dim - 1).extend(gas)
    gg = self_pairs(gas.x, 2 * h, box)
    gd = cross_pairs(gas.x, dust.x, 2 * h, box)
    dd = self_pairs(dust.x, 2 * h, box)
    for pp in (gg, gd, dd):
        assert same(kernel.F(pp.r, h, dim), kernel.F(pp.r, h, dim, fast=False))
    F_gg, F_gd, F_dd = (kernel.F(pp.r, h, dim) for pp in (gg, gd, dd))
    for pp, F, p in ((gg, F_gg, gas), (dd, F_dd, dust)):
        assert same(continuity.continuity_rate(pp, p.m, p.v, h, dim, F=F),
                    continuity.continuity_rate(pp, p.m, p.v, h, dim, F=F, fast=False))
    assert same(continuity.void_fraction_rate(gd, dust.m, gas.v, dust.v, 100.0, h, dim, gas.n, F=F_gd),
                continuity.void_fraction_rate(gd, dust.m, gas.v, dust.v, 100.0, h, dim, gas.n, F=F_gd, fast=False))
    Pi = viscosity.monaghan_pi(gg, gas.v, gas.rhohat, 1.3, h, 1.0, 2.0, 0.01)
    assert same(Pi, viscosity.monaghan_pi(gg, gas.v, gas.rhohat, 1.3, h, 1.0, 2.0, 0.01, fast=False))
    P = pressure.isothermal_pressure(gas.rhohat, gas.theta, 1.3)
    for pi in (None, Pi):
        assert same(pressure.gas_gas_acceleration(gg, gas.m, gas.rhohat, gas.theta, P, h, dim, pi, F=F_gg),
                    pressure.gas_gas_acceleration(gg, gas.m, gas.rhohat, gas.theta, P, h, dim, pi, F=F_gg,
                                                  fast=False))
    fast = pressure.gas_dust_acceleration(gd, gas.m, dust.m, gas.rhohat, dust.rhohat, dust.theta, P, h, dim, F=F_gd)
    slow = pressure.gas_dust_acceleration(gd, gas.m, dust.m, gas.rhohat, dust.rhohat, dust.theta, P, h, dim,
                                          F=F_gd, fast=False)
    assert same(fast[0], slow[0]) and same(fast[1], slow[1])


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_the_compiled_F_and_W_are_the_numpy_expressions(dim):
    rng = np.random.default_rng(dim)
    for h in (0.02, 1.0, 0.37):
        r = np.concatenate([rng.uniform(0, 2.5 * h, 20000), [0.0, h, np.nextafter(h, 0), 2 * h, np.nextafter(2 * h, 0)]])
        assert same(kernel.F(r, h, dim), kernel.F(r, h, dim, fast=False))
        assert same(kernel.W(r, h, dim), kernel.W(r, h, dim, fast=False))
        assert same(kernel.W(r[::3], np.float64(h), dim), kernel.W(r[::3], h, dim, fast=False))  # (a strided r)
    assert same(kernel.F(np.zeros(0), 0.1, dim), kernel.F(np.zeros(0), 0.1, dim, fast=False))
    assert same(kernel.W(np.zeros(0), 0.1, dim), kernel.W(np.zeros(0), 0.1, dim, fast=False))


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_the_compiled_wall_ghosts_are_the_numpy_forms(dim):
    """MirrorWalls.extend compiled against its numpy form: ghosts at both walls, at neither, a particle within the
    support of both (a box narrower than two supports), one on a wall (d = 0) and one at d = radius (no ghost),
    with and without the hydrostatic factor, on each axis."""
    rng = np.random.default_rng(7 + dim)
    gas, _ = phases(rng, dim, 60, 0, 0.1)
    x = gas.x.copy()
    x[0, :], x[1, :] = 0.0, 0.2  # on the lower wall; at d_lo = radius exactly
    gas = gas.with_(x=x)
    for axis in range(dim):
        for lo, hi, radius, lam in ((0.0, 1.0, 0.2, 0.3), (0.0, 1.0, 0.2, 0.0), (0.0, 1.0, 0.7, 0.3),
                                    (-5.0, 5.0, 0.01, 0.3)):
            walls = MirrorWalls(lo, hi, radius, lam=lam, axis=axis)
            fast, n_fast = walls.extend(gas)
            slow, n_slow = walls.extend(gas, fast=False)
            assert n_fast == n_slow == gas.n
            for name in ("x", "v", "m", "rhohat", "theta"):
                assert same(getattr(fast, name), getattr(slow, name)), (axis, lo, hi, radius, lam, name)


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_the_compiled_double_hump_coefficients_are_the_numpy_expression(dim):
    """s_aj of the double hump (drag.s_coefficients, kernel_name="double_hump"): the compiled pass against
    its numpy expression, bit for bit, over both branches of f, their edges (q = 1, 2 and just under),
    r = 0 and beyond the support, for two K (one whose dim K is not a power of two) and three h."""
    from dustysph import drag

    rng = np.random.default_rng(10 + dim)
    n_g, n_d, n = 50, 70, 30000
    rg, rd = rng.uniform(0.5, 2.0, n_g), rng.uniform(0.001, 1.0, n_d)
    for h in (0.02, 1.0, 0.37):
        r = np.concatenate([rng.uniform(0, 2.5 * h, n), [0.0, h, np.nextafter(h, 0), 2 * h, np.nextafter(2 * h, 0)]])
        m = r.size
        pl = pairs.PairList(rng.integers(0, n_g, m).astype(pairs.INDEX), rng.integers(0, n_d, m).astype(pairs.INDEX),
                            np.zeros((m, dim)), r)
        for K in (0.25, 1.0 / 3.0):
            got = drag.s_coefficients(pl, K, rg, rd, h, dim, 0.001, kernel_name="double_hump")
            want = drag.s_coefficients(pl, K, rg, rd, h, dim, 0.001, fast=False, kernel_name="double_hump")
            assert same(got, want)
            assert np.count_nonzero(got) < m  # (the pairs beyond 2h are in the list)
