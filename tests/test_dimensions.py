"""Two and three dimensions (issue 11): lattices, the pair box, walls per axis, the drag kernels, the
factor s, angular momentum, the dustybox against its exact solutions, the CLI in 3D."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from dustysph import drag, kernel, lattice
from dustysph.config import CaseError, load_case
from dustysph.pairs import Box, PairList, brute_force_pairs, cross_pairs
from dustysph.paths import CASES, ROOT
from dustysph.runner import simulate
from dustysph.scenes.dustybox import angular_momentum
from dustysph.state import Phase
from dustysph.theory import drag as theory
from dustysph.walls import MirrorWalls, walls_for

BOX = CASES / "dustybox.yaml"


def box_case(**over):
    return load_case(BOX, {k.replace("__", "."): v for k, v in over.items()})


# -- lattices -----------------------------------------------------------------------------------------

def test_a_lattice_has_n_per_longest_side_and_whole_sides():
    doc = box_case(domain__dim=2, domain__xmax="[1.0, 0.5]").doc
    dom = lattice.domain(doc)
    dp, counts = lattice.spacing(dom, 16)
    assert dp == 1 / 16 and list(counts) == [16, 8]
    x = lattice.sites(dom, dp, counts, "cell_centred", [0.5, 0.5])
    assert x.shape == (128, 2)
    assert np.all((x >= dom.lo) & (x < dom.hi))  # staggered sites wrapped into the periodic box
    with pytest.raises(CaseError) as err:
        lattice.spacing(dom, 3)  # the short side would be 1.5 spacings
    assert err.value.key == "gas.n"


def test_jitter_is_seeded_and_bounded():
    a = simulate(box_case(domain__dim=3, gas__n=4, dust__n=4, kernel__h_factor=0.9, layout__jitter=0.4,
                          time__steps=0, time__t_end=None), progress=False)[0].state
    b = simulate(box_case(domain__dim=3, gas__n=4, dust__n=4, kernel__h_factor=0.9, layout__jitter=0.4,
                          time__steps=0, time__t_end=None), progress=False)[0].state
    c = simulate(box_case(domain__dim=3, gas__n=4, dust__n=4, kernel__h_factor=0.9, layout__jitter=0.4,
                          layout__seed=1, time__steps=0, time__t_end=None), progress=False)[0].state
    assert np.array_equal(a.gas.x, b.gas.x) and not np.array_equal(a.gas.x, c.gas.x)
    dp = 0.25
    sites = lattice.sites(lattice.domain(box_case(domain__dim=3).doc), dp, np.array([4, 4, 4]))
    d = a.gas.x - sites
    d -= np.round(d)  # the box is [0, 1]^3, periodic
    assert np.abs(d).max() <= 0.2 * dp + 1e-12 and np.abs(d).max() > 0.15 * dp


def test_vectors_and_per_axis_values_come_from_the_case():
    case = box_case(domain__dim=3, dust__v0="[1.0, -2.0, 0.5]", gas__v0=0.25)
    assert list(lattice.vector(case["dust.v0"], 3)) == [1.0, -2.0, 0.5]
    assert list(lattice.vector(case["gas.v0"], 3)) == [0.25, 0.0, 0.0]  # a number is along x
    one = box_case(domain__xmin="[0.0]", domain__xmax="[1.0]")
    assert one["domain.xmin"] == 0.0 and one["domain.xmax"] == 1.0  # one component in 1D is the number


# -- the pair box: periodic on some axes --------------------------------------------------------------

def brute_mixed(xa, xb, radius, lo, hi, periodic) -> PairList:
    """All pairs with the minimum image on the periodic axes only (the oracle of Domain.pair_box)."""
    ia, jb = np.meshgrid(np.arange(len(xa)), np.arange(len(xb)), indexing="ij")
    ia, jb = ia.ravel(), jb.ravel()
    dx = xa[ia] - xb[jb]
    L = hi - lo
    dx = np.where(periodic, dx - L * np.round(dx / L), dx)
    r = np.sqrt((dx**2).sum(1))
    keep = r < radius
    return PairList(ia[keep], jb[keep], dx[keep], r[keep])


@pytest.mark.parametrize("periodic", [[True, False], [False, True], [True, False, True]])
def test_a_box_periodic_on_some_axes_finds_exactly_their_pairs(periodic):
    rng = np.random.default_rng(3)
    dim = len(periodic)
    lo, hi = np.zeros(dim), np.array([1.0, 0.7, 0.9][:dim])
    per = np.array(periodic)
    radius = 0.12
    xa = lo + rng.random((300, dim)) * (hi - lo)
    xb = lo + rng.random((200, dim)) * (hi - lo)
    # ghosts of a wall axis stand up to one support outside the domain
    xb[:20, ~per] = lo[~per] - 0.9 * radius * rng.random((20, 1))
    dom = lattice.Domain(lo, hi, per)
    got = cross_pairs(xa, xb, radius, dom.pair_box(radius))
    want = brute_mixed(xa, xb, radius, lo, hi, per)
    order = np.lexsort((want.j, want.i))
    assert np.array_equal(got.i, want.i[order]) and np.array_equal(got.j, want.j[order])
    np.testing.assert_allclose(got.dx, want.dx[order], atol=1e-14)


# -- walls per axis ----------------------------------------------------------------------------------

def test_walls_mirror_along_their_axis_and_make_corner_ghosts():
    x = np.array([[0.05, 0.05], [0.5, 0.95], [0.5, 0.5]])
    gas = Phase(x=x, v=np.array([[1.0, 2.0]] * 3), m=np.ones(3), rhohat=np.ones(3), theta=np.ones(3))
    y = MirrorWalls(0.0, 1.0, 0.1, axis=1)
    g = y.ghosts(gas)
    assert g.n == 2 and np.allclose(g.x, [[0.05, -0.05], [0.5, 1.05]]) and np.allclose(g.v, [[1.0, -2.0]] * 2)
    both = walls_for(np.zeros(2), np.ones(2), [0, 1], 0.1)
    full, n_real = both.extend(gas)
    assert n_real == 3
    assert any(np.allclose(p, [-0.05, -0.05]) for p in full.x)  # the corner image of the corner particle
    moved = gas.with_(x=np.array([[0.5, -0.01], [0.5, 0.5], [0.5, 1.02]]))
    out = y.enforce(moved)
    assert np.allclose(out.x[:, 1], [0.01, 0.5, 0.98]) and np.allclose(out.v[[0, 2], 1], -2.0)


# -- the drag kernels and the factor s ------------------------------------------------------------------

AREA = {1: lambda r: 2.0, 2: lambda r: 2 * np.pi * r, 3: lambda r: 4 * np.pi * r * r}


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_the_double_hump_is_normalised_and_vanishes_at_the_centre(dim):
    h = 0.37
    total = quad(lambda r: kernel.double_hump(r, h, dim) * AREA[dim](r), 0.0, 2 * h, points=[h])[0]
    assert abs(total - 1.0) < 1e-12
    assert kernel.double_hump(0.0, h, dim) == 0.0
    r = np.array([0.0, 0.1, 0.5]) * h
    np.testing.assert_allclose(kernel.double_hump_over_r2(r[1:], h, dim), kernel.double_hump(r[1:], h, dim) / r[1:] ** 2,
                               rtol=1e-13)


@pytest.mark.parametrize("dim", [2, 3])
def test_the_factor_s_makes_the_summed_rate_one(dim):
    """On a cubic lattice with the dust at the half diagonal the summed rate is within 0.7 % of 1 for
    1 <= h/dx <= 2 (SPEC); without s it is 1/s of that."""
    for h in (1.0, 1.2, 1.5, 2.0):
        rate = theory.lattice_summed_rate([0.5] * dim, h, dim)
        assert abs(rate - 1.0) < 0.007, (h, rate)


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_the_double_hump_kernel_keeps_the_summed_rate_near_one(dim):
    """Laibe & Price (2012a): within about 1 % of 1 at every offset (h = 1.2 dx); the paper's kernel
    spreads from 0.45 to 1.42 over the same offsets."""
    offsets = np.linspace(0.0, 0.5, 11)
    dh = [theory.lattice_summed_rate([o] + [0.5] * (dim - 1), 1.2, dim, "double_hump") for o in offsets]
    w = [theory.lattice_summed_rate(o, 1.2, dim) for o in offsets]
    assert max(abs(r - 1.0) for r in dh) < 0.012
    assert max(w) - min(w) > 0.3


def test_the_pair_sum_of_the_run_is_the_lattice_sum():
    case = box_case(domain__dim=2, gas__n=8, dust__n=8)
    setup = case.scene.build(case)
    g, d, m = setup.state.gas, setup.state.dust, setup.model
    pairs = m.gas_dust_pairs(g.x, d.x)
    rates = theory.summed_drag_rates(pairs, g.m, g.rhohat, d.rhohat, 1.0, m.h, 2, 0.001, d.n) * d.rhohat
    np.testing.assert_allclose(rates, theory.lattice_summed_rate([0.5, 0.5], 1.2, 2), rtol=1e-12)


@pytest.mark.parametrize("kernel_name", ["paper", "double_hump"])
def test_the_summed_rates_a_chunk_at_a_time_are_those_of_the_whole_list(kernel_name, monkeypatch):
    """summed_drag_rates takes its pairs PAIR_CHUNK at a time (its temporaries a few MB at any size): to the
    last bit the sum over the whole list in one pass, the formula written out here (3.2)-(3.3)."""
    rng = np.random.default_rng(11)
    xg, xd = rng.uniform(0, 1, (300, 3)), rng.uniform(0, 1, (200, 3))
    box = Box(np.zeros(3), np.ones(3), periodic=True)
    p = cross_pairs(xg, xd, 0.3, box)
    m_g, rh_g, rh_d = rng.uniform(0.5, 1, 300), rng.uniform(0.5, 1, 300), rng.uniform(0.5, 1, 200)
    e = np.array([1.0, 0.5, 0.0]) / np.linalg.norm([1.0, 0.5, 0.0])
    along2 = (p.dx @ e) ** 2
    w = (kernel.double_hump_over_r2(p.r, 0.15, 3) * along2 if kernel_name == "double_hump"
         else kernel.W(p.r, 0.15, 3) * along2 / (p.r * p.r + 0.001 * 0.15 * 0.15))
    whole = np.zeros(200)
    np.add.at(whole, p.j, m_g[p.i] / rh_g[p.i] * w)
    whole = 3 * 2.0 / rh_d * whole
    monkeypatch.setattr(theory, "PAIR_CHUNK", 97)  # many chunks, none a divisor of the pairs
    got = theory.summed_drag_rates(p, m_g, rh_g, rh_d, 2.0, 0.15, 3, 0.001, 200, direction=[1.0, 0.5, 0.0],
                                   kernel_name=kernel_name)
    assert len(p) > 20 * 97 and got.tobytes() == whole.tobytes()


def test_s_coefficients_of_the_double_hump_need_no_eta():
    pairs = PairList(np.array([0, 0]), np.array([0, 1]), np.array([[0.0, 0.0], [0.3, 0.4]]), np.array([0.0, 0.5]))
    s = drag.s_coefficients(pairs, 2.0, np.ones(1), np.ones(2), 0.4, 2, 0.0, kernel_name="double_hump")
    assert np.all(np.isfinite(s)) and s[0] > s[1] > 0.0


# -- angular momentum -----------------------------------------------------------------------------------

@settings(max_examples=12, deadline=None)
@given(dim=st.sampled_from([2, 3]), scheme=st.sampled_from(drag.SCHEMES), seed=st.integers(0, 2**31 - 1),
       K=st.floats(0.01, 100.0))
def test_every_scheme_keeps_the_angular_momentum_of_a_jittered_cloud(dim, scheme, seed, K):
    """Pair impulses along the line of centres at the mid-step positions: Sigma m r x v is kept to round-off."""
    rng = np.random.default_rng(seed)
    v0 = "[" + ", ".join(f"{c:.6f}" for c in rng.normal(size=dim)) + "]"
    case = box_case(domain__dim=dim, domain__periodic=False, gas__n=3, dust__n=3, layout__jitter=0.5,
                    layout__seed=seed % 1000, dust__v0=v0, gas__v0=0.0, drag__K=K, drag__scheme=scheme,
                    time__steps=3, time__t_end=None, time__dt=0.01, kernel__h_factor=1.2)
    setup, result = simulate(case, progress=False)
    L = np.array([angular_momentum(f.state) for f in result.frames])
    s0 = result.frames[0].state
    scale = sum(float((p.m * np.linalg.norm(p.x, axis=1) * np.linalg.norm(p.v, axis=1)).sum()) for p in (s0.gas, s0.dust))
    assert np.abs(L - L[0]).max() <= 1e-13 * scale


# -- the dustybox against its exact solutions ---------------------------------------------------------------

@pytest.mark.parametrize("dim", [2, 3])
def test_the_dustybox_at_rest_decays_at_the_summed_rate(dim):
    """Nearly at rest on a perfect lattice every dust particle sees the same gas: the relative velocity
    decays at the lattice summed rate times the continuum's, to the two-stage steps' error."""
    n = {2: 8, 3: 6}[dim]
    case = box_case(domain__dim=dim, gas__n=n, dust__n=n, dust__v0=1e-4, time__t_end=1.0)
    setup, result = simulate(case, progress=False)
    fom = case.scene.metrics(case, setup, result.frames)
    assert abs(fom["decay_rate_over_continuum"] - fom["summed_rate"]) < 2e-4
    assert abs(fom["summed_rate"] - 1.0) < 0.007 and fom["summed_rate_spread"] < 1e-12


@pytest.mark.parametrize("kernel_name", ["paper", "double_hump"])
def test_the_dustybox_follows_its_exact_sph_solution(kernel_name):
    case = box_case(domain__dim=2, gas__n=8, dust__n=8, dust__v0="[1.0e-4, 0.5e-4]", layout__jitter=0.3,
                    drag__kernel=kernel_name, time__t_end=1.0)
    setup, result = simulate(case, progress=False)
    fom = case.scene.metrics(case, setup, result.frames)
    assert fom["frozen_max_deviation"] < 1e-4
    assert fom["momentum_drift"] < 1e-13


def test_streaming_phases_decay_more_slowly_with_the_papers_kernel():
    """The issue-11 finding at a glance (the study measures it in every dimension)."""
    out = {}
    for k in ("paper", "double_hump"):
        case = box_case(domain__dim=2, gas__n=8, dust__n=8, drag__kernel=k)
        setup, result = simulate(case, progress=False)
        out[k] = case.scene.metrics(case, setup, result.frames)["decay_rate_over_continuum"]
    assert out["paper"] < 0.95 and abs(out["double_hump"] - 1.0) < 0.01


def test_the_cli_runs_the_dustybox_in_3d(tmp_path):
    out = tmp_path / "box3"
    proc = subprocess.run([sys.executable, "-m", "dustysph", "run", str(BOX), "--set", "domain.dim=3",
                           "--set", "gas.n=6", "--set", "dust.n=6", "--set", "dust.v0=[1, 0.5, 0]",
                           "--out", str(out), "--no-progress"], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    head = (out / "particles.csv").read_text().splitlines()[0]
    assert head == "step,t,phase,id,m,x,y,z,vx,vy,vz,rhohat,theta"
    summ = json.loads((out / "summary.json").read_text())
    assert summ["n_gas"] == 216 and summ["figures_of_merit"]["dim"] == 3


def test_box_of_the_pair_search_is_none_without_periodic_axes():
    dom = lattice.Domain(np.zeros(2), np.ones(2), np.array([False, False]))
    assert dom.pair_box(0.1) is None
    full = lattice.Domain(np.zeros(2), np.ones(2), np.array([True, True])).pair_box(0.1)
    assert isinstance(full, Box) and np.allclose(full.length, 1.0)
    brute = brute_force_pairs(np.zeros((1, 2)), np.array([[0.95, 0.0]]), 0.1, full)
    assert len(brute) == 1


# -- the falling layer in 2D --------------------------------------------------------------------------------

def test_the_2d_layer_is_the_same_in_every_column():
    """A periodic x, walls in y: every gas column starts as every other (the SPH sums (2.10) see the same dust),
    and the horizontal average of the dust field integrates to the layer's mass per unit width."""
    from dustysph.scenes import sedimentation as scene

    case = load_case(CASES / "sedimentation.yaml", {"domain.dim": 2, "domain.xmin": "[0.0, 0.0]",
                                                    "domain.xmax": "[0.2, 1.0]", "domain.periodic": "[true, false]",
                                                    "gas.n": 50, "time.t_end": 0.0})
    setup = case.scene.build(case)
    g = setup.state.gas
    cols = g.theta.reshape(10, 50)  # axis 0 (x) slowest
    assert np.abs(cols - cols[0]).max() < 1e-12 and cols.min() < 1.0
    assert setup.model.box is not None and setup.model.boundary.axis == 1
    X = np.linspace(0.3, 1.0, 7001)
    y_d = 0.6 + (np.arange(25) + 0.5) * 0.008
    prof = scene.layer_profile(X, y_d, np.full(25, 0.001 * 1000.0 * 0.008), 0.04, 2)
    assert abs(np.trapezoid(prof, X) - 0.2 * 0.001 * 1000.0) < 1e-9  # theta_d rho_d times the layer's thickness


# -- the dusty wave against its lattice operator (claim resolution-criterion-2d-3d) ---------------------

def _wave_run(**over):
    from dustysph.studies import base
    from dustysph.studies.engine import Run

    case = base.load(CASES / "dustywave.yaml", {"domain.dim": 2, "gas.n": 16, "dust.n": 16, "kernel.h_factor": 2.0,
                                                "drag.K": 30, "time.t_end": 0.4, "output.every": 2, **over})
    setup, result = simulate(case, progress=False)
    return Run("d2_axis_k30", case, setup, result)


def test_the_time_stepping_is_the_runs_shortfall_against_its_lattice_operator():
    """Past h = c t_s the run damps less than the linearised SPH operator on its lattice (which has no time
    stepping) predicts, by a share first order in dt: halving dt halves it (the tolerance of the claim)."""
    from dustysph.studies.dustywave_dims import model_metrics

    shares = []
    for courant in (0.3, 0.15):
        run = _wave_run(**{"time.courant": courant})
        m = model_metrics("d2_axis_k30", run)
        fom = run.metrics
        assert m["d2_axis_k30__damping_rate_rel_error_model"] > 1.0  # over-damped: more than twice the exact rate
        assert m["d2_axis_k30__damping_rate_model"] == pytest.approx(
            fom["damping_rate_exact"] * (1 + m["d2_axis_k30__damping_rate_rel_error_model"]), rel=1e-12)
        assert m["d2_axis_k30__damping_rate_rel_error_residual"] == pytest.approx(
            fom["damping_rate_rel_error"] - m["d2_axis_k30__damping_rate_rel_error_model"], abs=1e-12)
        shares.append(fom["damping_rate"] / m["d2_axis_k30__damping_rate_model"] - 1.0)
    assert shares[0] < shares[1] < 0.0
    assert 1.6 < shares[0] / shares[1] < 2.2  # first order in dt (ratio 2 asymptotically)


def test_the_overdamping_check_takes_the_run_farthest_from_its_operator():
    from dustysph.studies.dimensions import overdamping_vs_model

    study = {"a__damping_rate_rel_error": 2.0, "a__damping_rate_rel_error_model": 2.3,    # 3 / 3.3
             "b__damping_rate_rel_error": 1.0, "b__damping_rate_rel_error_model": 1.5,    # 2 / 2.5
             "c__damping_rate_rel_error": 9.0, "c__damping_rate_rel_error_model": 11.0}   # 10 / 12
    spec = {"study": "w", "runs": {"2d": ["a", "b"], "3d": ["c"]}}
    m = overdamping_vs_model(spec, {"w": study})
    assert m["overdamping_where_2d"] == "b" and m["overdamping_factor_2d"] == 2.0
    assert m["overdamping_factor_model_2d"] == 2.5 and m["overdamping_residual_2d"] == pytest.approx(-0.2)
    assert m["overdamping_where_2d3d"] == "b" and m["overdamping_residual_3d"] == pytest.approx(10 / 12 - 1)
    m = overdamping_vs_model(spec, {"w": {**study, "c__damping_rate_rel_error_model": None}})
    assert m["overdamping_factor_3d"] is None and m["overdamping_where_2d3d"] is None
    assert "not measured" in m["overdamping_factor_2d3d__unmeasured"] and m["overdamping_where_2d"] == "b"
