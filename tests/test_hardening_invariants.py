"""Invariants of every drag scheme on random configurations (hypothesis).

For every scheme in ``drag.SCHEMES``, in 1D, 2D and 3D, with random masses,
densities, positions and velocities, random K and dt:

* linear momentum is conserved to round-off (every pair interaction acts
  along the line of centres with equal and opposite impulses, (3.1)/(3.2));
* infinite drag sends one pair in 1D to its centre-of-mass velocity (3.10),
  for the implicit schemes; explicit Euler has no such limit, its relative
  velocity is multiplied by (1 - beta/n)^n, which is tested instead;
* a mirror-symmetric configuration stays mirror-symmetric for the schemes that
  update all pairs at once (explicit, exact_be, exact) in any order, and for
  the pairwise Gauss-Seidel schemes (backward_euler, two_stage) when each pair
  is followed by its mirror image - which the ``distance`` order does whenever
  no two pairs that are not mirror images have the same separation.  On a
  lattice (many equal separations) every built-in order breaks the symmetry;
  that is tested too, as what is true;
* the fast paths (compiled s_aj and the compiled sweep) agree with the
  reference paths (numpy s_aj and the Python loop) to round-off, visiting the
  pairs in the same order.

Round-off bounds.  eps = 2^-52.  An update v <- v - c r rounds each velocity
component with a relative error of order eps, so a quantity built from W
such updates (and sums of them) is exact to about W eps times its scale.  The
tolerances below are ``8 eps W scale`` with W counted from the work actually
done (sweeps x pairs + particles, times 1 + ||dt A||_1 for the two schemes
that solve or exponentiate the matrix, whose rounding grows with its norm).
A real defect (a lost mass factor, a wrong sign, an update applied to one
particle only) shows at the size of the velocities themselves, orders of
magnitude above these bounds.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from dustysph import drag
from dustysph.pairs import ORDERS, PairList, cross_pairs, order_pairs

EPS = np.finfo(float).eps
H = 1.0
ETA2 = 0.001
MATRIX_SCHEMES = ("exact_be", "exact")
PAIRWISE = tuple(drag.PAIRWISE)
SIMULTANEOUS = tuple(s for s in drag.SCHEMES if s not in PAIRWISE)
SETTINGS = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def test_scheme_lists_cover_the_registry():
    assert set(PAIRWISE) | set(SIMULTANEOUS) == set(drag.SCHEMES)
    assert {"explicit", "backward_euler", "two_stage", "exact_be"} <= set(drag.SCHEMES)


# -- random configurations --------------------------------------------------------------


class Config:
    """Gas and dust particles with everything a drag update needs."""

    def __init__(self, x_g, v_g, m_g, rh_g, x_d, v_d, m_d, rh_d, K, dt, sweeps):
        self.x_g, self.v_g, self.m_g, self.rh_g = x_g, v_g, m_g, rh_g
        self.x_d, self.v_d, self.m_d, self.rh_d = x_d, v_d, m_d, rh_d
        self.K, self.dt, self.sweeps = K, dt, sweeps
        self.dim = x_g.shape[1]
        self.pairs = cross_pairs(x_g, x_d, 2.0 * H)

    def s(self, pairs=None, fast=True):
        return drag.s_coefficients(pairs or self.pairs, self.K, self.rh_g, self.rh_d, H, self.dim, ETA2, fast=fast)

    def update(self, scheme, pairs=None, fast=True):
        pairs = pairs or self.pairs
        return drag.implicit_drag(scheme, pairs, self.s(pairs, fast), self.m_g, self.m_d, self.v_g, self.v_d,
                                  self.dt, self.sweeps, fast=fast)

    def norm_dtA(self) -> float:
        A = drag.drag_matrix(self.pairs, self.s(), self.m_g, self.m_d)
        return float(self.dt * abs(A).sum(axis=0).max())

    def work(self, scheme) -> float:
        w = self.sweeps * (len(self.pairs) + self.m_g.size + self.m_d.size)
        return w * (1.0 + self.norm_dtA()) if scheme in MATRIX_SCHEMES else w


def _phase(rng, n, dim, box):
    x = rng.uniform(0.0, box, (n, dim))
    v = rng.uniform(-1.0, 1.0, (n, dim))
    m = 10.0 ** rng.uniform(-1.0, 1.0, n)
    rh = 10.0 ** rng.uniform(-1.0, 1.0, n)
    return x, v, m, rh


@st.composite
def configs(draw, max_kdt=2.0):
    """1D/2D/3D, 1-6 particles per phase within a few h, K dt up to 10^max_kdt."""
    dim = draw(st.sampled_from([1, 2, 3]))
    n_g, n_d = draw(st.integers(1, 6)), draw(st.integers(1, 6))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    K = 10.0 ** draw(st.floats(-2.0, max_kdt))
    dt = 10.0 ** draw(st.floats(-3.0, 0.0))
    sweeps = draw(st.integers(1, 3))
    box = 1.5 * H
    cfg = Config(*_phase(rng, n_g, dim, box), *_phase(rng, n_d, dim, box), K, dt, sweeps)
    assume(len(cfg.pairs) > 0)
    return cfg


def momentum(m_g, v_g, m_d, v_d):
    return (m_g[:, None] * v_g).sum(0) + (m_d[:, None] * v_d).sum(0)


def abs_momentum(m_g, v_g, m_d, v_d):
    return float((m_g[:, None] * np.abs(v_g)).sum() + (m_d[:, None] * np.abs(v_d)).sum())


# -- momentum -----------------------------------------------------------------------------


@pytest.mark.parametrize("scheme", drag.SCHEMES)
@SETTINGS
@given(cfg=configs(), order=st.sampled_from(ORDERS))
def test_momentum_is_conserved_to_round_off(scheme, cfg, order):
    pairs = order_pairs(cfg.pairs, order, seed=7)
    v_g, v_d = cfg.update(scheme, pairs)
    p0 = momentum(cfg.m_g, cfg.v_g, cfg.m_d, cfg.v_d)
    p1 = momentum(cfg.m_g, v_g, cfg.m_d, v_d)
    scale = max(abs_momentum(cfg.m_g, cfg.v_g, cfg.m_d, cfg.v_d), abs_momentum(cfg.m_g, v_g, cfg.m_d, v_d))
    assert np.all(np.isfinite(p1))
    assert np.abs(p1 - p0).max() <= 8 * EPS * cfg.work(scheme) * scale


# -- infinite drag: one pair in 1D --------------------------------------------------------


def one_pair(seed: int, beta: float, sweeps: int) -> Config:
    """One gas and one dust particle in 1D with K chosen so that beta = dt M s r^2."""
    rng = np.random.default_rng(seed)
    r = rng.uniform(0.05, 1.9) * H
    m_g, m_d = 10.0 ** rng.uniform(-1, 1, 2)
    rh_g, rh_d = 10.0 ** rng.uniform(-1, 1, 2)
    v_g, v_d = rng.uniform(-1, 1, 2)
    dt = 10.0 ** rng.uniform(-3, 0)
    cfg = Config(np.array([[r]]), np.array([[v_g]]), np.array([m_g]), np.array([rh_g]),
                 np.array([[0.0]]), np.array([[v_d]]), np.array([m_d]), np.array([rh_d]), 1.0, dt, sweeps)
    beta_per_K = dt * (m_g + m_d) * cfg.s()[0] * r * r
    cfg.K = beta / beta_per_K
    return cfg


# beta = dt M s r^2 of the whole step.  The pairwise schemes leave a relative
# velocity of order (n/beta)^n (BE) or (4.5 n/beta)^n (two-stage, from (4.4)),
# and their pair formulas stay well conditioned, so beta = 1e12 reaches the
# limit to round-off.  The matrix schemes leave (1 + beta/n)^-n (exact_be) and
# e^-beta (exact), but their solves round with the condition number ~ beta:
# the error is about n/beta + beta eps, so they are tested at beta = 1e6
# (exact_be) and 60 (exact, e^-60 ~ 1e-26; expm_multiply's cost grows with beta).
INFINITE = {"backward_euler": 1e12, "two_stage": 1e12, "exponential": 1e12, "exact_be": 1e6, "exact": 60.0}


@pytest.mark.parametrize("scheme", [s for s in drag.SCHEMES if s != "explicit"])
@SETTINGS
@given(seed=st.integers(0, 2**32 - 1), sweeps=st.integers(1, 3))
def test_infinite_drag_gives_the_centre_of_mass_velocity(scheme, seed, sweeps):
    """Monaghan (1997), (3.10): with K -> infinity both particles move with the centre of mass."""
    assert scheme in INFINITE, f"add the infinite-drag beta of the new scheme {scheme!r}"
    beta = INFINITE[scheme]
    cfg = one_pair(seed, beta, sweeps)
    v_g, v_d = cfg.update(scheme)
    m_g, m_d = cfg.m_g[0], cfg.m_d[0]
    v_com = (m_g * cfg.v_g[0, 0] + m_d * cfg.v_d[0, 0]) / (m_g + m_d)
    rel0 = abs(cfg.v_g[0, 0] - cfg.v_d[0, 0])
    limit_error = (4.5 * sweeps / beta) ** sweeps * rel0 if scheme == "two_stage" else (sweeps / beta) * rel0
    conditioning = 1.0 + beta if scheme in MATRIX_SCHEMES else 1.0
    tol = limit_error + 16 * EPS * conditioning * max(abs(cfg.v_g[0, 0]), abs(cfg.v_d[0, 0]))
    assert abs(v_g[0, 0] - v_com) <= tol
    assert abs(v_d[0, 0] - v_com) <= tol


@SETTINGS
@given(seed=st.integers(0, 2**32 - 1), sweeps=st.integers(1, 3), log_beta=st.floats(0.5, 3.0))
def test_explicit_drag_has_no_infinite_drag_limit(seed, sweeps, log_beta):
    """Forward Euler multiplies the pair's relative velocity by (1 - beta/n)^n: beyond beta/n = 2 it grows."""
    beta = 10.0**log_beta
    cfg = one_pair(seed, beta, sweeps)
    v_g, v_d = cfg.update("explicit")
    rel0 = cfg.v_g[0, 0] - cfg.v_d[0, 0]
    factor = (1.0 - beta / sweeps) ** sweeps
    rel1 = v_g[0, 0] - v_d[0, 0]
    # Each substep computes x (1 - beta/n) as x - (beta/n) x: its rounding is relative to |x| (1 + beta/n),
    # so relative to the result it is amplified by 1/|1 - beta/n| (the cancellation near beta/n = 1).
    conditioning = 1.0 / min(1.0, abs(1.0 - beta / sweeps))
    assert rel1 == pytest.approx(factor * rel0, rel=64 * EPS * sweeps * (1 + beta) * conditioning, abs=1e-300)
    if beta / sweeps > 2.0:
        assert abs(rel1) > abs(rel0)


# -- mirror symmetry ------------------------------------------------------------------------


def mirror_config(seed: int, dim: int, n_half_g: int, n_half_d: int, K: float, dt: float, sweeps: int) -> Config:
    """Particles i < n and their mirror images i + n under x -> -x (first axis), no particle on x = 0."""
    rng = np.random.default_rng(seed)

    def phase(n):
        x, v, m, rh = _phase(rng, n, dim, 1.0)
        x[:, 0] = rng.uniform(0.02, 0.75, n) * H
        if dim > 1:
            x[:, 1:] -= 0.5
        flip = np.ones(dim)
        flip[0] = -1.0
        return np.vstack([x, x * flip]), np.vstack([v, v * flip]), np.tile(m, 2), np.tile(rh, 2)

    return Config(*phase(n_half_g), *phase(n_half_d), K, dt, sweeps)


def mirror_asymmetry(v: np.ndarray) -> float:
    n = v.shape[0] // 2
    flip = np.ones(v.shape[1])
    flip[0] = -1.0
    return float(np.abs(v[:n] - v[n:] * flip).max()) if n else 0.0


def mirror_couples(cfg: Config) -> PairList:
    """The canonical pairs reordered so that each is followed at once by its mirror image.

    A pair and its mirror share no particle (none sits on the mirror plane), so
    they commute, and the mirrored sweep is the same sweep: symmetry is kept.
    """
    n_g, n_d = cfg.m_g.size // 2, cfg.m_d.size // 2
    index = {(a, j): p for p, (a, j) in enumerate(zip(cfg.pairs.i.tolist(), cfg.pairs.j.tolist()))}
    order, placed = [], set()
    for p, (a, j) in enumerate(zip(cfg.pairs.i.tolist(), cfg.pairs.j.tolist())):
        if p in placed:
            continue
        q = index[((a + n_g) % (2 * n_g), (j + n_d) % (2 * n_d))]
        order += [p, q]
        placed |= {p, q}
    return cfg.pairs.take(np.array(order))


@st.composite
def mirror_configs(draw):
    cfg = mirror_config(draw(st.integers(0, 2**32 - 1)), draw(st.sampled_from([1, 2, 3])),
                        draw(st.integers(1, 4)), draw(st.integers(1, 4)), 10.0 ** draw(st.floats(-1.0, 2.0)),
                        10.0 ** draw(st.floats(-3.0, -0.5)), draw(st.integers(1, 3)))
    assume(len(cfg.pairs) > 0)
    return cfg


def _assert_symmetric(cfg, scheme, v_g, v_d):
    scale = max(np.abs(cfg.v_g).max(), np.abs(cfg.v_d).max(), np.abs(v_g).max(), np.abs(v_d).max())
    tol = 8 * EPS * cfg.work(scheme) * scale
    assert np.all(np.isfinite(v_g)) and np.all(np.isfinite(v_d))
    assert mirror_asymmetry(v_g) <= tol
    assert mirror_asymmetry(v_d) <= tol


@pytest.mark.parametrize("scheme", SIMULTANEOUS)
@SETTINGS
@given(cfg=mirror_configs(), order=st.sampled_from(ORDERS))
def test_simultaneous_schemes_keep_mirror_symmetry_in_any_order(scheme, cfg, order):
    pairs = order_pairs(cfg.pairs, order, seed=3)
    _assert_symmetric(cfg, scheme, *cfg.update(scheme, pairs))


@pytest.mark.parametrize("scheme", PAIRWISE)
@SETTINGS
@given(cfg=mirror_configs())
def test_pairwise_schemes_keep_mirror_symmetry_with_mirror_couples(scheme, cfg):
    _assert_symmetric(cfg, scheme, *cfg.update(scheme, mirror_couples(cfg)))


@pytest.mark.parametrize("scheme", PAIRWISE)
@SETTINGS
@given(cfg=mirror_configs())
def test_distance_order_keeps_mirror_symmetry_without_ties(scheme, cfg):
    """Random positions: only mirror images share a separation, so ``distance`` sorts them side by side."""
    r = np.round(cfg.pairs.r, 12)
    assume(len(np.unique(r)) == len(r) // 2)  # no ties but the mirror couples
    _assert_symmetric(cfg, scheme, *cfg.update(scheme, order_pairs(cfg.pairs, "distance")))


def symmetric_lattice(K=10.0, dt=0.1, sweeps=2) -> Config:
    """1D: 10 gas particles at +-0.1, +-0.3, ..., 9 dust at 0, +-0.2, ...; an odd velocity field."""
    x_g = np.concatenate([-(np.arange(5)[::-1] + 0.5) * 0.2, (np.arange(5) + 0.5) * 0.2])[:, None]
    x_d = (np.arange(-4, 5) * 0.2)[:, None]
    cfg = Config(x_g, x_g**3, np.ones(10), np.ones(10), x_d, -x_d, np.ones(9), np.ones(9), K, dt, sweeps)
    cfg.pairs = cross_pairs(x_g, x_d, 2 * 0.3)
    return cfg


def lattice_asymmetry(v, x) -> float:
    u = v[np.argsort(x[:, 0]), 0]
    return float(np.abs(u + u[::-1]).max())


@pytest.mark.parametrize("scheme", PAIRWISE)
@pytest.mark.parametrize("order", ORDERS)
def test_every_builtin_order_breaks_mirror_symmetry_on_a_lattice(scheme, order):
    """What is true: a one-directional Gauss-Seidel sweep is not mirror-symmetric.

    On the lattice many pairs share a separation, so even ``distance`` cannot
    keep mirror images side by side; the asymmetry is of the order of the
    velocity change itself (here K dt = 1), not round-off.  Simultaneous
    schemes on the same lattice stay symmetric (checked alongside).
    """
    cfg = symmetric_lattice()
    # the configuration is symmetric to start with, and exact_be keeps it so
    assert lattice_asymmetry(cfg.v_g, cfg.x_g) < 1e-15 and lattice_asymmetry(cfg.v_d, cfg.x_d) < 1e-15
    exact = cfg.update("exact_be")
    assert max(lattice_asymmetry(exact[0], cfg.x_g), lattice_asymmetry(exact[1], cfg.x_d)) < 1e-13
    pairs = order_pairs(cfg.pairs, order, seed=3)
    v_g, v_d = cfg.update(scheme, pairs)
    assert max(lattice_asymmetry(v_g, cfg.x_g), lattice_asymmetry(v_d, cfg.x_d)) > 1e-3


# -- fast and reference paths -----------------------------------------------------------------


@SETTINGS
@given(cfg=configs(max_kdt=6.0))
def test_fast_s_coefficients_agree_with_numpy(cfg):
    """(3.3) by the compiled pass and by numpy: a handful of flops each, so a few ulp apart."""
    fast, ref = cfg.s(fast=True), cfg.s(fast=False)
    np.testing.assert_allclose(fast, ref, rtol=16 * EPS, atol=0.0)


@pytest.mark.parametrize("scheme", PAIRWISE)
@SETTINGS
@given(cfg=configs(max_kdt=6.0), order=st.sampled_from(ORDERS))
def test_compiled_sweep_agrees_with_the_python_loop(scheme, cfg, order):
    """The same pairs in the same order with the same s: the same arithmetic in the same order
    (the dot products summed in axis order on both), so bit for bit in every dimension (issue 18:
    the path without numba gives the compiled path's bytes)."""
    pairs = order_pairs(cfg.pairs, order, seed=11)
    s = cfg.s(pairs)
    args = (pairs.i, pairs.j, pairs.dx, s, cfg.m_g, cfg.m_d, cfg.v_g, cfg.v_d, cfg.dt, cfg.sweeps,
            drag.PAIRWISE[scheme])
    fast = drag.pairwise_sweeps(*args, fast=True)
    ref = drag.pairwise_sweeps_python(*args)
    np.testing.assert_array_equal(fast[0], ref[0])
    np.testing.assert_array_equal(fast[1], ref[1])


@pytest.mark.skipif(not drag.HAVE_NUMBA, reason="the fast path is the compiled one")
def test_the_fast_path_is_really_compiled():
    assert drag.pairwise_sweeps.__module__ == "dustysph.drag"
    assert hasattr(drag, "_sweeps_compiled")


@pytest.mark.parametrize("scheme", drag.SCHEMES)
def test_whole_run_fast_and_reference_agree(scheme):
    """The two-stream case for every scheme with run.fast true and false (15 steps, stable K dt = 0.03)."""
    from dustysph.config import load_case
    from dustysph.paths import CASES
    from dustysph.runner import simulate

    finals = []
    for fast in ("true", "false"):
        case = load_case(CASES / "two_streams.yaml", {"drag.scheme": scheme, "run.fast": fast, "gas.n": 20,
                                                      "dust.n": 20})
        setup, result = simulate(case, progress=False)
        assert not result.diverged
        state = result.frames[-1].state
        finals.append(np.concatenate([state.gas.v.ravel(), state.dust.v.ravel()]))
    updates = setup.steps * case["drag.sweeps"] * 8  # steps x sweeps x (pairs of one particle, at most 8 here)
    np.testing.assert_allclose(finals[0], finals[1], rtol=0, atol=8 * EPS * updates * 1.5)


# -- the remedies beyond the paper (issue 14) -----------------------------------------------------
# Reconstruction offsets chi (the pair's relative velocity is x - chi), alternating sweeps (the order
# ``symmetric``) and the drag law (2.14) change how large each pair's impulse is, never its form:
# equal, opposite, along r.  So linear momentum, and in 2D and 3D angular momentum about the origin
# (r_aj x r_aj = 0), are conserved to round-off whatever the offsets, the order or the law.


def angular_momentum(cfg, v_g, v_d) -> np.ndarray:
    def L(x, m, v):
        if x.shape[1] == 2:
            return np.array([(m * (x[:, 0] * v[:, 1] - x[:, 1] * v[:, 0])).sum()])
        return (m[:, None] * np.cross(x, v)).sum(0)
    return L(cfg.x_g, cfg.m_g, v_g) + L(cfg.x_d, cfg.m_d, v_d)


def _assert_conserved(cfg, v_g, v_d, work):
    p0, p1 = momentum(cfg.m_g, cfg.v_g, cfg.m_d, cfg.v_d), momentum(cfg.m_g, v_g, cfg.m_d, v_d)
    scale = max(abs_momentum(cfg.m_g, cfg.v_g, cfg.m_d, cfg.v_d), abs_momentum(cfg.m_g, v_g, cfg.m_d, v_d))
    assert np.all(np.isfinite(v_g)) and np.all(np.isfinite(v_d))
    assert np.abs(p1 - p0).max() <= 8 * EPS * work * scale
    if cfg.dim > 1:  # sum m |r| |v|, the scale of r x v (positions within 1.5 h of the origin)
        size = 1.5 * H * np.sqrt(cfg.dim)
        l0, l1 = angular_momentum(cfg, cfg.v_g, cfg.v_d), angular_momentum(cfg, v_g, v_d)
        assert np.abs(l1 - l0).max() <= 8 * EPS * work * size * scale


@pytest.mark.parametrize("scheme", PAIRWISE)
@SETTINGS
@given(cfg=configs(), seed=st.integers(0, 2**32 - 1), alternate=st.booleans())
def test_reconstruction_and_symmetric_sweeps_conserve_momentum(scheme, cfg, seed, alternate):
    """Any offsets chi (here random, of the size of the pairs' x itself), forward or alternating sweeps."""
    x = np.einsum("pd,pd->p", cfg.v_g[cfg.pairs.i] - cfg.v_d[cfg.pairs.j], cfg.pairs.dx)
    chi = np.random.default_rng(seed).normal(size=x.size) * (np.abs(x).max() + 1e-300)
    v_g, v_d = drag.implicit_drag(scheme, cfg.pairs, cfg.s(), cfg.m_g, cfg.m_d, cfg.v_g, cfg.v_d, cfg.dt,
                                  cfg.sweeps, chi=chi, alternate=alternate)
    _assert_conserved(cfg, v_g, v_d, cfg.work(scheme))


@pytest.mark.parametrize("scheme", drag.LAW_SCHEMES["quadratic"])
@SETTINGS
@given(cfg=configs(max_kdt=4.0), alternate=st.booleans())
def test_the_quadratic_law_conserves_momentum(scheme, cfg, alternate):
    """(2.14): s holds the coefficient at |dv| = 1 (any positive number will do for the invariant)."""
    assume(scheme == "backward_euler" or cfg.K * cfg.dt < 1.0)  # explicit Euler: within its stability
    v_g, v_d = drag.implicit_drag(scheme, cfg.pairs, cfg.s(), cfg.m_g, cfg.m_d, cfg.v_g, cfg.v_d, cfg.dt,
                                  cfg.sweeps, alternate=alternate and scheme != "explicit", law="quadratic")
    _assert_conserved(cfg, v_g, v_d, cfg.work(scheme))


@pytest.mark.parametrize("scheme", [*PAIRWISE, "quadratic"])
@SETTINGS
@given(cfg=configs(max_kdt=6.0), seed=st.integers(0, 2**32 - 1), alternate=st.booleans())
def test_compiled_remedies_agree_with_the_python_loop(scheme, cfg, seed, alternate):
    """Offsets, alternating sweeps and the law (2.14) by the compiled loop and by the oracle."""
    code = drag.QUADRATIC_BE if scheme == "quadratic" else drag.PAIRWISE[scheme]
    x = np.einsum("pd,pd->p", cfg.v_g[cfg.pairs.i] - cfg.v_d[cfg.pairs.j], cfg.pairs.dx)
    chi = np.random.default_rng(seed).normal(size=x.size) * np.abs(x).max()
    args = (cfg.pairs.i, cfg.pairs.j, cfg.pairs.dx, cfg.s(), cfg.m_g, cfg.m_d, cfg.v_g, cfg.v_d, cfg.dt,
            cfg.sweeps, code)
    fast = drag.pairwise_sweeps(*args, fast=True, chi=chi, alternate=alternate)
    ref = drag.pairwise_sweeps_python(*args, chi, alternate)
    # the same arithmetic in the same order: bit for bit, in every dimension
    np.testing.assert_array_equal(fast[0], ref[0])
    np.testing.assert_array_equal(fast[1], ref[1])
