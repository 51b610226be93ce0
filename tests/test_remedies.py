"""The remedies beyond the paper (issue 14), each against its defining equations and its oracle.

* the exact pair update x1 = x0 exp(-beta) (``drag.scheme: exponential``);
* the drag law (2.14): the backward-Euler pair update solves its implicit equation to round-off,
  is the quadratic's root in 1D, and one pair stepped with it converges to the closed form
  dv0 / (1 + a |dv0| t) at first order; the dustybox against ``theory.drag.quadratic_relative_velocity``;
* the midpoint reconstruction: gradients exact for linear fields, the MC limiter, and a drag that
  leaves a common linear velocity field alone (its relative velocity at every pair midpoint is zero);
* the symmetric order: every second sweep is the same pairs backward;
* the Strang stepper: second order in dt on the dusty wave with the exact pair update, falling towards
  first order with the two-stage one (the paper's section-6 step: first), by the claims' order_holds.
(Momentum and angular momentum under all of them: tests/test_hardening_invariants.py.)
"""

from __future__ import annotations

import math
from itertools import pairwise

import numpy as np
import pytest

from dustysph import drag, reconstruction
from dustysph.config import CaseError, load_case
from dustysph.pairs import PairList, cross_pairs, self_pairs
from dustysph.paths import CASES
from dustysph.runner import simulate
from dustysph.theory import drag as theory

EPS = np.finfo(float).eps
RNG = np.random.default_rng(14)


def one_pair(dim: int, r: float = 0.3):
    """A gas particle at r e (e a random unit vector) and a dust particle at the origin: (pairs, e)."""
    e = RNG.normal(size=dim)
    e /= np.linalg.norm(e)
    pairs = cross_pairs(np.array([r * e]), np.zeros((1, dim)), 1.0)
    assert len(pairs) == 1
    return pairs, e


@pytest.mark.parametrize("fast", [True, False])
@pytest.mark.parametrize("dim", [1, 2, 3])
def test_exponential_is_the_exact_solution_of_one_pair(dim, fast):
    """x1 = x0 exp(-beta), beta = dt M s r^2; the transverse relative velocity and the centre of mass kept."""
    pairs, e = one_pair(dim)
    m_g, m_d, s, dt = np.array([0.7]), np.array([1.9]), np.array([3.0]), 0.2
    v_g, v_d = RNG.normal(size=(1, dim)), RNG.normal(size=(1, dim))
    g1, d1 = drag.implicit_drag("exponential", pairs, s, m_g, m_d, v_g, v_d, dt, 1, fast=fast)
    r = pairs.dx[0]
    beta = dt * (m_g[0] + m_d[0]) * s[0] * (r @ r)
    assert (g1[0] - d1[0]) @ r == pytest.approx(((v_g[0] - v_d[0]) @ r) * math.exp(-beta), rel=1e-14)
    np.testing.assert_allclose(m_g * g1 + m_d * d1, m_g * v_g + m_d * v_d, rtol=0, atol=1e-15)
    t0, t1 = v_g[0] - v_d[0], g1[0] - d1[0]
    np.testing.assert_allclose(t1 - (t1 @ e) * e, t0 - (t0 @ e) * e, rtol=0, atol=1e-15)


@pytest.mark.parametrize("w2", [0.0, 1e-6, 0.3, 50.0])
@pytest.mark.parametrize("c", [1e-8, 0.1, 3.0, 1e4, 1e9])
@pytest.mark.parametrize("x0", [1e-7, -0.4, 2.5, 1e3])
def test_quadratic_pair_update_solves_its_implicit_equation(x0, c, w2):
    """x1 (1 + c sqrt(x1^2/r2 + w2)) = x0 to round-off, with the sign of x0 and |x1| <= |x0|."""
    r2 = 0.09
    x1 = drag.quadratic_relative(x0, r2, w2, c)
    assert math.copysign(1.0, x1) == math.copysign(1.0, x0) and abs(x1) <= abs(x0)
    lhs = x1 * (1.0 + c * math.sqrt(x1 * x1 / r2 + w2))
    assert lhs == pytest.approx(x0, rel=8 * EPS)


def test_quadratic_pair_update_in_1d_is_the_root_of_the_quadratic():
    """w2 = 0: x1 + (c / r) x1 |x1| = x0, so x1 = (-1 + sqrt(1 + 4 (c/r) |x0|)) / (2 c / r) sign(x0)."""
    r = 0.3
    for x0, c in [(0.5, 2.0), (-3.0, 0.01), (1e-3, 1e5)]:
        g = c / r
        root = math.copysign((-1.0 + math.sqrt(1.0 + 4.0 * g * abs(x0))) / (2.0 * g), x0)
        assert drag.quadratic_relative(x0, r * r, 0.0, c) == pytest.approx(root, rel=1e-12)


@pytest.mark.parametrize("dim", [1, 3])
def test_one_pair_under_the_quadratic_law_converges_to_the_closed_form(dim):
    """Two particles, d(dv)/dt = -a |dv| dv along r (dv along r): backward Euler, first order in dt.

    With s at |dv| = 1 the pair's a = M s r^2 (the pair's own (3.3) with K / |dv|); the closed
    form dv0 / (1 + a |dv0| t) is ``theory.drag.quadratic_relative_velocity``.
    """
    pairs, e = one_pair(dim)
    m_g, m_d, s = np.array([0.5]), np.array([1.5]), np.array([4.0])
    r2 = float(pairs.dx[0] @ pairs.dx[0])
    a = (m_g[0] + m_d[0]) * s[0] * r2
    dv0, t_end = 2.0, 1.5
    errors = []
    for steps in (50, 100, 200):
        v_g, v_d = dv0 * e[None, :], np.zeros((1, dim))
        for _ in range(steps):
            v_g, v_d = drag.implicit_drag("backward_euler", pairs, s, m_g, m_d, v_g, v_d, t_end / steps, 1,
                                          law="quadratic")
        errors.append(abs((v_g[0] - v_d[0]) @ e - theory.quadratic_relative_velocity(t_end, dv0, a)))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(orders - 1.0) < 0.05), orders


def test_the_quadratic_theory_solves_its_ode_and_keeps_the_barycentre():
    t = np.linspace(0.0, 2.0, 2001)
    dv = theory.quadratic_relative_velocity(t, -1.5, 0.8)
    np.testing.assert_allclose(np.gradient(dv, t)[1:-1], (-0.8 * np.abs(dv) * dv)[1:-1], rtol=1e-5)
    vg, vd = theory.quadratic_two_streams_velocity(t, 0.8, 0.3, 0.6, 2.0, 0.5)
    np.testing.assert_allclose(0.3 * vg + 0.6 * vd, 0.3 * 2.0 + 0.6 * 0.5, rtol=1e-14)
    np.testing.assert_allclose(vg - vd, theory.quadratic_relative_velocity(t, 1.5, 0.8), rtol=1e-14)


def test_the_quadratic_dustybox_decays_as_the_exact_solution():
    """1D lattice, the phases nearly at rest (a |dv0| t_end = 3, the dust moves 0.005 of a spacing):
    the fitted coefficient of 1/dv is the continuum's times the lattice's summed rate (0.994),
    within backward Euler's first-order error (b = dt a |dv| <= 0.025: at most 1.3 %)."""
    case = load_case(CASES / "dustybox.yaml", {"gas.n": 32, "dust.n": 32, "dust.v0": 1e-4, "drag.law": "quadratic",
                                                "drag.scheme": "backward_euler", "drag.grain_radius": 2e-4})
    setup, result = simulate(case, progress=False)
    fom = case.scene.metrics(case, setup, result.frames)
    assert abs(fom["decay_rate_over_continuum"] / fom["summed_rate"] - 1.0) < 0.013
    assert fom["relative_velocity_frozen__unmeasured"]  # no frozen linear system under (2.14)
    assert fom["momentum_drift"] < 1e-13


# -- reconstruction ------------------------------------------------------------------------------------


def jittered(n: int, dim: int, seed: int) -> np.ndarray:
    side = int(round(n ** (1.0 / dim)))
    axis = (np.arange(side) + 0.5) / side
    x = np.stack(np.meshgrid(*([axis] * dim), indexing="ij"), -1).reshape(-1, dim)
    return x + np.random.default_rng(seed).uniform(-0.15, 0.15, x.shape) / side


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_velocity_gradient_is_exact_for_linear_fields(dim):
    """G = A for v = A x + b on jittered particles (interior ones: the boundary ones see a one-sided sum,
    still exact, since the normalisation L_a makes any neighbourhood exact for a linear field)."""
    from dustysph import kernel

    x = jittered({1: 40, 2: 225, 3: 512}[dim], dim, dim)
    h = 1.3 * x.shape[0] ** (-1.0 / dim)
    A, b = RNG.normal(size=(dim, dim)), RNG.normal(size=dim)
    pairs = self_pairs(x, 2.0 * h)
    m, rhohat = RNG.uniform(0.5, 2.0, x.shape[0]), RNG.uniform(0.5, 2.0, x.shape[0])
    G = reconstruction.velocity_gradient(pairs, m, rhohat, x @ A.T + b, kernel.F(pairs.r, h, dim), x.shape[0])
    np.testing.assert_allclose(G, np.broadcast_to(A, G.shape), rtol=0, atol=1e-12 * np.abs(A).max())


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_the_compiled_gradients_and_offsets_are_numpy_s_bit_for_bit(dim):
    """reconstruction's compiled sums (velocity_gradient's M and L, midpoint_offsets' slopes) against their
    numpy forms (np.bincount in the pairs' order, np.einsum), on jittered particles with random fields."""
    from dustysph import kernel

    if not reconstruction.HAVE_NUMBA:
        pytest.skip("numba is not installed: there is no compiled path")
    x = jittered({1: 40, 2: 225, 3: 343}[dim], dim, 10 + dim)
    h = 1.3 * x.shape[0] ** (-1.0 / dim)
    pairs = self_pairs(x, 2.0 * h)
    rng = np.random.default_rng(dim)
    m, rhohat, v = rng.uniform(0.5, 2.0, x.shape[0]), rng.uniform(0.5, 2.0, x.shape[0]), rng.normal(size=x.shape)
    F = kernel.F(pairs.r, h, dim)
    G = [reconstruction.velocity_gradient(pairs, m, rhohat, v, F, x.shape[0], fast) for fast in (True, False)]
    assert G[0].tobytes() == G[1].tobytes() and np.abs(G[0]).max() > 0.0
    chi = [reconstruction.midpoint_offsets(pairs, G[0], G[0][::-1].copy(), limiter, fast)
           for limiter in ("mc", "mean") for fast in (True, False)]
    assert chi[0].tobytes() == chi[1].tobytes() and chi[2].tobytes() == chi[3].tobytes()


def test_the_mc_limiter():
    a = np.array([1.0, 1.0, 1.0, -2.0, 1.0, 0.0, 3.0])
    b = np.array([1.0, 3.0, -1.0, -1.0, 10.0, 1.0, 1.2])
    np.testing.assert_array_equal(reconstruction.mc_limiter(a, b), [1.0, 2.0, 0.0, -1.5, 2.0, 0.0, 2.1])
    np.testing.assert_array_equal(reconstruction.mc_limiter(a, b), reconstruction.mc_limiter(b, a))


@pytest.mark.parametrize("scheme", drag.PAIRWISE)
@pytest.mark.parametrize("dim", [1, 2])
def test_reconstructed_drag_leaves_a_common_linear_field_alone(scheme, dim):
    """Gas and dust both moving with v = A x + b (A symmetric positive: the slopes agree along every r):
    at every pair's midpoint the two reconstructed velocities are equal, so the drag changes nothing
    (the paper's drag damps the difference across r: it does change them)."""
    from dustysph import kernel

    n = {1: 24, 2: 144}[dim]
    x_g, x_d = jittered(n, dim, 1), jittered(n, dim, 2)
    h = 1.3 * n ** (-1.0 / dim)
    B = RNG.normal(size=(dim, dim))
    A, b = B @ B.T + dim * np.eye(dim), RNG.normal(size=dim)
    v_g, v_d = x_g @ A.T + b, x_d @ A.T + b
    m = np.full(n, 1.0 / n)
    gd = cross_pairs(x_g, x_d, 2.0 * h)

    def gradient(x, v):
        pp = self_pairs(x, 2.0 * h)
        return reconstruction.velocity_gradient(pp, m, np.ones(n), v, kernel.F(pp.r, h, dim), n)

    chi = reconstruction.midpoint_offsets(gd, gradient(x_g, v_g), gradient(x_d, v_d))
    s = drag.s_coefficients(gd, 50.0, np.ones(n), np.ones(n), h, dim, 0.001)
    g1, d1 = drag.implicit_drag(scheme, gd, s, m, m, v_g, v_d, 0.1, 2, chi=chi)
    np.testing.assert_allclose(g1, v_g, rtol=0, atol=1e-10)
    np.testing.assert_allclose(d1, v_d, rtol=0, atol=1e-10)
    g0, _ = drag.implicit_drag(scheme, gd, s, m, m, v_g, v_d, 0.1, 2)
    assert np.abs(g0 - v_g).max() > 1e-3


# -- the symmetric order and the Strang stepper ------------------------------------------------------


def test_the_symmetric_order_sweeps_the_same_pairs_backward():
    """Two alternating sweeps = one forward sweep of dt/2, then one over the reversed pair list."""
    x_g, x_d = jittered(12, 1, 3), jittered(12, 1, 4)
    pairs = cross_pairs(x_g, x_d, 0.3)
    rev = PairList(pairs.i[::-1], pairs.j[::-1], pairs.dx[::-1], pairs.r[::-1])
    s = drag.s_coefficients(pairs, 30.0, np.ones(12), np.ones(12), 0.15, 1, 0.001)
    m, v_g, v_d = np.full(12, 1 / 12), RNG.normal(size=(12, 1)), RNG.normal(size=(12, 1))
    both = drag.implicit_drag("two_stage", pairs, s, m, m, v_g, v_d, 0.2, 2, alternate=True)
    half = drag.implicit_drag("two_stage", pairs, s, m, m, v_g, v_d, 0.1, 1)
    back = drag.implicit_drag("two_stage", rev, s[::-1], m, m, *half, 0.1, 1)
    np.testing.assert_array_equal(both[0], back[0])
    np.testing.assert_array_equal(both[1], back[1])


def order_config(t_end: float, configurations: list[str]) -> tuple[dict, dict]:
    """The study's own order part (its case, its levels, its configurations) made cheap: 32 per wavelength
    (b = dt/t_s = 0.25 at the coarsest level), its first five levels, 4 to 64 steps at t_end = 0.05."""
    import copy

    from dustysph.paths import STUDY_DECLARATIONS
    from dustysph.workflow import load_declaration

    decl = load_declaration(STUDY_DECLARATIONS / "remedies.yaml")
    cfg = copy.deepcopy(decl["config"]["order"])
    cfg["set"] = {**cfg["set"], "gas.n": 32, "dust.n": 32, "time.t_end": t_end}
    cfg["courant"] = cfg["courant"][:5]
    cfg["configurations"] = {name: cfg["configurations"][name] for name in configurations}
    return decl, cfg


@pytest.fixture(scope="module")
def small_orders() -> dict:
    from dustysph.studies import engine, remedies

    decl, cfg = order_config(0.05, ["paper", "strang", "strang_exponential"])
    m, table = remedies.order_part(engine.Study(decl, "results"), cfg)
    assert len(table) == 3 * 5 and set(table["configuration"]) == {"paper", "strang", "strang_exponential"}
    return m


def test_strang_with_symmetric_exact_pair_updates_is_second_order(small_orders):
    """Only Strang's own splitting is left: 2 at every level, decay and phase (within 0.01: Strang's dt^3 term
    at b = 0.25 on the coarsest level); the claims engine's order_holds says so too."""
    from dustysph import claims

    for q in ("amplitude", "phase"):
        orders = small_orders[f"order_strang_exponential_{q}_orders"]
        assert len(orders) == 3 and all(abs(p - 2.0) < 0.01 for p in orders), (q, orders)
        assert claims.order_holds(small_orders[f"order_strang_exponential_{q}"], 1.8)
    assert small_orders["order_strang_exponential"] == pytest.approx(2.0, abs=0.01)


def test_the_paper_step_is_first_order(small_orders):
    """The section-6 step: the orders approach 1 from below, the gap about halving per level (a second-order
    remainder beside the first-order error), the last within 0.05 of 1."""
    for q in ("amplitude", "phase"):
        orders = small_orders[f"order_paper_{q}_orders"]
        gaps = [1.0 - p for p in orders]
        assert all(0.0 < g2 < g1 for g1, g2 in pairwise(gaps)) and gaps[-1] < 0.05, (q, orders)


def test_the_two_stage_update_under_strang_falls_towards_first_order(small_orders):
    """Strang with symmetric sweeps of the two-stage update (4.7)-(4.10): every observed order below the one
    before, decay and phase (its local error 0.01 b^2 of (4.4) is a first-order term that grows against
    Strang's second-order one as dt shrinks), and the decay's as a first-order term B dt beside A dt^2
    predicts from the first order (two_term_orders). Within 0.01: the model drops the dt^3 term, which in
    the same runs with the exact pair update moves the decay's orders by less than 0.001, and r fitted to
    the first order carries it on. (The phase's dt^3 term is larger at this b: there only the fall is checked.)"""
    for q in ("amplitude", "phase"):
        orders = small_orders[f"order_strang_{q}_orders"]
        assert all(b < a for a, b in pairwise(orders)), (q, orders)
    np.testing.assert_allclose(small_orders["order_strang_amplitude_two_term"],
                               small_orders["order_strang_amplitude_orders"], rtol=0, atol=0.01)
    assert small_orders["order_strang"] < small_orders["order_strang_exponential"] - 0.05


def test_the_observed_orders_do_not_depend_on_t_end(small_orders):
    """The mode's a(t_end)/a(0) = exp(lambda_dt t_end) converges at the order of the step's own amplification
    of the mode, whatever t_end: the levels at twice the t_end give the same orders, so a short run measures
    them (within 0.005: at leading order the differences are proportional to t_end, their ratios not)."""
    from dustysph.studies import engine, remedies

    decl, cfg = order_config(0.1, ["strang"])
    m, _ = remedies.order_part(engine.Study(decl, "results"), cfg)
    for q in ("amplitude", "phase"):
        np.testing.assert_allclose(m[f"order_strang_{q}_orders"], small_orders[f"order_strang_{q}_orders"],
                                   rtol=0, atol=0.005)


def test_asymptotic_order_is_the_claims_engines_order_holds():
    """ours >= p on asymptotic_order's number is order_holds(levels, p): the smaller of the last two orders; none
    from 4 levels, from differences that change sign in the last three, or from levels that do not move."""
    from dustysph import claims
    from dustysph.studies.remedies import asymptotic_order, two_term_orders

    def ladder(orders, d0=1.0):
        diffs = [d0]
        for p in orders:
            diffs.append(diffs[-1] / 2.0**p)
        return [sum(diffs[n:]) for n in range(len(diffs))] + [0.0]

    falling = ladder([1.9, 1.8, 1.7, 1.5])
    assert [round(p, 9) for p in claims.observed_orders(falling)] == [1.9, 1.8, 1.7, 1.5]
    p, why = asymptotic_order(falling)
    assert p == pytest.approx(1.5, abs=1e-9) and why == ""
    for threshold in (1.0, 1.49, 1.5 - 1e-9, 1.5 + 1e-9, 1.8):
        assert claims.order_holds(falling, threshold) == (p >= threshold)
    assert asymptotic_order(ladder([2.0, 2.0]))[0] is None                      # 4 levels: too few
    assert "too few" in asymptotic_order(ladder([2.0, 2.0]))[1]
    assert asymptotic_order([1.0, 1.5, 1.25, 1.3125, 1.296875])[0] is None      # the last differences change sign
    assert asymptotic_order([1.0] * 5)[0] is None                               # no change: 0/0
    # two_term_orders: A dt^2 + B dt with r = B / (A dt) = 0.5 at the first level, computed level by level
    A, B, dts = 1.0, 0.5 * 0.1, [0.1 / 2**n for n in range(6)]
    errors = [A * dt**2 + B * dt for dt in dts]
    orders = claims.observed_orders(errors)
    np.testing.assert_allclose(two_term_orders(orders[0], len(orders)), orders, rtol=1e-12)
    with pytest.raises(ValueError):
        two_term_orders(2.0, 3)


# -- the case keys ------------------------------------------------------------------------------------


@pytest.mark.parametrize("overrides, key", [
    ({"drag.law": "quadratic"}, "drag.scheme"),                               # two_stage: no quadratic solve
    ({"drag.reconstruction": "limited", "drag.scheme": "exact"}, "drag.reconstruction"),
    ({"drag.reconstruction": "limited", "drag.order": "colour"}, "drag.reconstruction"),
    ({"drag.order": "symmetric", "drag.sweeps": 3}, "drag.sweeps"),
])
def test_remedy_keys_that_do_not_go_together(overrides, key):
    with pytest.raises(CaseError) as err:
        load_case(CASES / "dustybox.yaml", overrides)
    assert err.value.key == key


def test_a_scene_without_the_law_refuses_it():
    with pytest.raises(CaseError) as err:
        load_case(CASES / "dustywave.yaml", {"drag.law": "quadratic", "drag.scheme": "backward_euler"})
    assert err.value.key == "drag.law"


def test_every_run_of_the_remedies_study_is_a_valid_case():
    """The study's runs are made from its configuration (no declared runs): every one is a valid case."""
    from dustysph.paths import ROOT, STUDY_DECLARATIONS
    from dustysph.workflow import load_declaration

    cfg = load_declaration(STUDY_DECLARATIONS / "remedies.yaml")["config"]
    runs = [(cfg["damping"]["case"], {**cfg["damping"]["set"], **extra, "drag.K": K})
            for K in cfg["damping"]["K"] for extra in cfg["damping"]["configurations"].values()]
    runs += [(cfg["order"]["case"], {**cfg["order"]["set"], **extra, "time.courant": c})
             for c in cfg["order"]["courant"] for extra in cfg["order"]["configurations"].values()]
    runs += [(cfg["pulse"]["case"], {**cfg["pulse"]["set"], **extra}) for extra in cfg["pulse"]["configurations"].values()]
    for group in ("dustybox", "two_streams"):
        g = cfg["quadratic"][group]
        runs += [(g["case"], {**g["set"], **extra}) for extra in g["runs"].values()]
    dims = load_declaration(STUDY_DECLARATIONS / f"{cfg['dims']['study']}.yaml")
    runs += [(dims["case"], {**dims["runs"][spec["run"]], **spec["set"]}) for spec in cfg["dims"]["runs"].values()]
    for case, over in runs:
        load_case(ROOT / case, {k: ("null" if v is None else v) for k, v in over.items()})


def test_the_self_convergence_levels_end_at_the_same_time(monkeypatch):
    """Where dt does not divide t_end (h = 1.1 dx here) each level run to its nearest step would end up
    to dt/2 apart, a first-order difference of the measurement; the levels share the coarsest end time."""
    import copy

    from dustysph.paths import STUDY_DECLARATIONS
    from dustysph.studies import engine, remedies
    from dustysph.workflow import load_declaration

    decl = load_declaration(STUDY_DECLARATIONS / "remedies.yaml")
    cfg = copy.deepcopy(decl["config"]["order"])
    cfg["set"] = {**cfg["set"], "kernel.h_factor": 1.1, "drag.K": 1.0e-3}
    cfg["configurations"] = {"strang": {"integrator": "strang", "drag.order": "symmetric"}}
    cfg["courant"] = cfg["courant"][:3]  # one observed order per ladder: too few levels for an asymptotic one
    finals = []
    run = engine.Study.run

    def spy(self, case, over=None, label=""):
        out = run(self, case, over, label)
        finals.append(out.frames[-1].t)  # the time of the last frame
        return out

    monkeypatch.setattr(engine.Study, "run", spy)
    m, _ = remedies.order_part(engine.Study(decl, "results"), cfg)
    assert max(finals) - min(finals) < 1e-12 * max(finals)
    # the pressure step with Strang and no drag: second order
    assert m["order_strang_amplitude_orders"][0] > 1.8 and m["order_strang_phase_orders"][0] > 1.8
    assert m["order_strang"] is None and "too few" in m["order_strang__unmeasured"]


def test_the_pre_run_checks_use_the_law_the_run_uses(tmp_path, monkeypatch, capsys):
    """The law (2.14) acts whatever drag.K says: its overflowing coefficients are refused up front (exit 2),
    named by its own key, as the constant K's are (they were skipped when drag.K was 0)."""
    from dustysph import cli

    monkeypatch.chdir(tmp_path)
    sets = ["drag.law=quadratic", "drag.scheme=backward_euler", "drag.K=0", "drag.cd=1e300", "drag.grain_radius=1e-10"]
    argv = ["run", str(CASES / "dustybox.yaml"), "--out", "out", "--no-progress"]
    rc = cli.main(argv + [a for s in sets for a in ("--set", s)])
    err = capsys.readouterr().err
    assert rc == 2 and err.startswith("error: drag.cd: = 1e+300 makes the drag coefficients (3.3) overflow")
    assert err.count("\n") == 1 and not (tmp_path / "out").exists()
