"""The gas-dust pairs by rows (``pairs.CompactPairs``) against the pair list, its oracle (issue 23).

Drag alone sweeps its pairs by rows: the partner of each pair and its coefficient s_aj, the
separations taken from the positions inside the sweep by the search's arithmetic.  Everything here
is compared bit for bit with the PairList path (itself checked against brute force in test_pairs):
the rows against the brute-force list made into rows, the separations they give back, the skin
list by rows, whole runs in every order that uses them, and the bytes a pair they hold.
"""

from __future__ import annotations

import tracemalloc
from dataclasses import replace

import numpy as np
import pytest

from dustysph import drag, pairs, runner
from dustysph import model as model_module
from dustysph.config import load_case
from dustysph.pairs import Box, CompactPairs, brute_force_pairs, compact_cross_pairs, compact_of, expand
from dustysph.paths import CASES
from test_pairs import _configurations

FIELDS = ("i", "j", "dx", "r")


def _same_rows(got: CompactPairs, want: CompactPairs, what: str) -> None:
    assert got.by_first == want.by_first, what
    np.testing.assert_array_equal(got.start, want.start, err_msg=f"{what} start")
    np.testing.assert_array_equal(got.partner, want.partner, err_msg=f"{what} partner")
    assert got.partner.dtype == pairs.INDEX and got.start.dtype == np.int64, what


def _same_list(got, want, what: str) -> None:
    for name in FIELDS:
        a, b = getattr(got, name), getattr(want, name)
        assert a.shape == b.shape and a.dtype == b.dtype, (what, name)
        assert a.tobytes() == b.tobytes(), (what, name)  # the bits, signed zeros included


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("periodic", [False, True])
@pytest.mark.parametrize("compiled", [True, False])
def test_the_rows_are_the_brute_force_list_by_rows_and_give_back_its_separations(dim, periodic, compiled,
                                                                                  monkeypatch):
    if not compiled:
        monkeypatch.setattr(pairs, "HAVE_NUMBA", False)
    for k, (xa, xb, radius, box) in enumerate(_configurations(dim, periodic)):
        brute = brute_force_pairs(xa, xb, radius, box)
        for by_first in (True, False):
            rows = compact_cross_pairs(xa, xb, radius, box, by_first=by_first)
            n_rows = xa.shape[0] if by_first else xb.shape[0]
            _same_rows(rows, compact_of(brute, n_rows, by_first), f"{k} by_first={by_first}")
            ordered = brute if by_first else brute.take(np.lexsort((brute.i, brute.j)))
            _same_list(expand(rows, xa, xb, box), ordered, f"{k} by_first={by_first}")
            if len(rows) > 5:  # a piece from the middle of a row: the same pairs
                _same_list(expand(rows, xa, xb, box, 3, len(rows) - 2), ordered.take(slice(3, len(rows) - 2)),
                           f"{k} piece")


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("compiled", [True, False])
def test_a_skin_list_by_rows_gives_the_rows_of_a_new_search_as_the_points_move(dim, compiled, monkeypatch):
    if not compiled:  # the numpy path (as without numba): the list made into rows
        monkeypatch.setattr(pairs, "HAVE_NUMBA", False)
    rng = np.random.default_rng(7 + dim)
    box = Box(np.zeros(dim), np.ones(dim), periodic=True)
    xa, xb = rng.random((300, dim)), rng.random((250, dim))
    radius = 0.15
    skin = pairs.SkinList(radius, box, False, rows=True)
    for step in range(12):
        got = skin(xa, xb)
        _same_rows(got, compact_cross_pairs(xa, xb, radius, box), f"step {step}")
        _same_rows(got, compact_of(brute_force_pairs(xa, xb, radius, box), xa.shape[0]), f"brute {step}")
        xa = xa + 0.004 * rng.standard_normal(xa.shape)
        xb = xb + 0.004 * rng.standard_normal(xb.shape)
    assert skin.searches < 12  # (the candidates served several lists)


def _frames(over: dict, rows: bool, monkeypatch):
    """The frames of a dustybox run, by rows or (rows False) on the pair list."""
    with monkeypatch.context() as m:
        if not rows:
            m.setattr(model_module.Model, "compact_drag", lambda self: False)
        case = load_case(CASES / "dustybox.yaml", over)
        setup, result = runner.simulate(case, progress=False)
    return setup, result


@pytest.mark.skipif(not drag.HAVE_NUMBA, reason="the sweep by rows is compiled")
@pytest.mark.parametrize("over", [
    {"domain.dim": 3, "gas.n": 6, "dust.n": 6},  # the paper's scheme, gas-major, staggered
    {"domain.dim": 3, "gas.n": 6, "dust.n": 6, "drag.order": "dust_major", "layout.jitter": 0.3},
    {"domain.dim": 3, "gas.n": 5, "dust.n": 5, "drag.order": "symmetric", "domain.periodic": False,
     "layout.jitter": 0.3, "dust.v0": "[1.0, 0.5, 0.25]"},
    {"domain.dim": 2, "gas.n": 8, "dust.n": 8, "drag.scheme": "backward_euler", "drag.order": "dust_major",
     "layout.jitter": 0.3},
    {"domain.dim": 1, "gas.n": 24, "dust.n": 24, "drag.scheme": "exponential", "layout.jitter": 0.3},
])
def test_a_run_by_rows_is_the_run_on_the_list_bit_for_bit(over, monkeypatch):
    over = {**over, "time.steps": 8, "time.t_end": None, "output.every": 4}
    setup_rows, by_rows = _frames(over, True, monkeypatch)
    setup_list, on_list = _frames(over, False, monkeypatch)
    assert setup_rows.model.compact_drag()
    assert any(k.endswith("-rows") for k in setup_rows.model._skin_lists)  # (the rows were used)
    assert not any(k.endswith("-rows") for k in setup_list.model._skin_lists)
    assert len(by_rows.frames) == len(on_list.frames) == 3
    for a, b in zip(by_rows.frames, on_list.frames):
        for phase in ("gas", "dust"):
            p, q = getattr(a.state, phase), getattr(b.state, phase)
            assert p.v.tobytes() == q.v.tobytes() and p.x.tobytes() == q.x.tobytes(), (a.step, phase)
    assert by_rows.counters["pair_updates"] == on_list.counters["pair_updates"] > 0


@pytest.mark.skipif(not drag.HAVE_NUMBA, reason="the sweep by rows is compiled")
def test_the_rows_serve_only_drag_alone_in_the_orders_they_keep():
    def model(**over):
        return runner.build(load_case(CASES / "dustybox.yaml", {"domain.dim": 2, "gas.n": 6, "dust.n": 6,
                                                                **over})).model

    assert model().compact_drag()
    for over in ({"drag.order": "colour"}, {"drag.order": "random"}, {"drag.order": "distance"},
                 {"drag.scheme": "exact_be"}, {"drag.kernel": "double_hump"}, {"drag.reconstruction": "limited"},
                 {"drag.law": "quadratic", "drag.scheme": "backward_euler"}):
        assert not model(**over).compact_drag(), over
    m = model()
    assert not replace(m, drag=replace(m.drag, fast=False)).compact_drag()  # the numpy path keeps the list
    wave = runner.build(load_case(CASES / "dustywave.yaml", {"domain.dim": 2, "gas.n": 8, "dust.n": 8})).model
    assert not wave.compact_drag()  # pressure and continuity sum over the gas-dust list itself


def _traced_peak(fn) -> tuple[int, object]:
    tracemalloc.start()
    try:
        out = fn()
        return tracemalloc.get_traced_memory()[1], out
    finally:
        tracemalloc.stop()


@pytest.mark.skipif(not drag.HAVE_NUMBA, reason="the search and sweep by rows are compiled")
def test_the_rows_allocate_about_12_bytes_a_pair_where_the_list_takes_four_times_that():
    """The search, the coefficients (3.3) and two sweeps of a 3D dustybox of 2 x 12^3 particles (about 100,000
    pairs), traced by tracemalloc (numpy reports its arrays to it): by rows the partner (int32) and s (float64)
    are all that is as long as the pairs: 12 bytes a pair, 12.75 with the pool's room of 1/16 (storage.ArrayPool),
    and what the particles take (the search's cell scratch, the row starts: about 1 byte a pair here).
    One more int32 a pair (4 bytes) fails it.
    The list path (i, j, dx, r and s: 48 bytes) is measured the same way, as the comparison."""
    case = load_case(CASES / "dustybox.yaml", {"domain.dim": 3, "gas.n": 12, "dust.n": 12})
    setup = runner.build(case)
    model, st = setup.model, setup.state
    gas, dust = st.gas, st.dust
    for _ in range(2):  # (compiled, and numba's own first-call allocations made, before tracing)
        rows = compact_cross_pairs(gas.x, dust.x, model.radius, model.box, pool=model.pool)
        s = drag.rows_coefficients(model.drag, rows, gas, dust, model.h, model.dim, model.box)
        drag.rows_sweeps(rows, gas.x, dust.x, model.box, s, gas.m, dust.m, gas.v, dust.v, setup.dt, 2, "two_stage")
        listed = pairs.cross_pairs(gas.x, dust.x, model.radius, model.box)
        s = drag.coefficients(model.drag, listed, gas, dust, model.h, model.dim)
        drag.implicit_drag("two_stage", listed, s, gas.m, dust.m, gas.v, dust.v, setup.dt, 2)
    del rows, listed, s
    n_pairs = pairs.count_pairs(gas.x, dust.x, model.radius, model.box)
    assert n_pairs > 90_000

    def by_rows():
        found = compact_cross_pairs(gas.x, dust.x, model.radius, model.box, pool=model.pool)
        coef = drag.rows_coefficients(model.drag, found, gas, dust, model.h, model.dim, model.box,
                                      out=model.pool.take(len(found)))
        return drag.rows_sweeps(found, gas.x, dust.x, model.box, coef, gas.m, dust.m, gas.v, dust.v, setup.dt, 2,
                                "two_stage")

    def on_list():
        found = pairs.cross_pairs(gas.x, dust.x, model.radius, model.box)
        coef = drag.coefficients(model.drag, found, gas, dust, model.h, model.dim)
        return drag.implicit_drag("two_stage", found, coef, gas.m, dust.m, gas.v, dust.v, setup.dt, 2)

    model.pool.release()
    model.pool.hints.clear()  # (a first search: the counting pass and the outputs made to measure)
    rows_peak, v_rows = _traced_peak(by_rows)
    list_peak, v_list = _traced_peak(on_list)
    assert v_rows[0].tobytes() == v_list[0].tobytes() and v_rows[1].tobytes() == v_list[1].tobytes()
    assert rows_peak / n_pairs <= 15.0, rows_peak / n_pairs  # measured 13.8 (13.0 + the particles' 0.8)
    assert list_peak / n_pairs >= 48.0, list_peak / n_pairs  # measured 48.9: the comparison measures what it should


@pytest.mark.parametrize("direction", [None, [1.0, 0.5, 0.25]])
def test_the_summed_rate_of_the_pieces_is_that_of_the_whole_list(direction):
    """The dustybox's summed drag rate (theory.drag.summed_drag_rates) from the list a piece at a time, as a
    run by rows gives it (``pairs.pieces`` of PAIR_CHUNK pairs), bit for bit the rate of the whole list: on
    more than two pieces (600,000 pairs), along x and along a direction of three components (a matrix product
    per piece)."""
    from dustysph.theory import drag as theory

    rng = np.random.default_rng(11)
    box = Box(np.zeros(3), np.ones(3), periodic=True)
    x_g, x_d = rng.random((12000, 3)), rng.random((10000, 3))
    radius = 0.107
    whole = pairs.cross_pairs(x_g, x_d, radius, box)
    assert len(whole) > 2 * theory.PAIR_CHUNK + 1000
    m_g, rh_g, rh_d = rng.random(12000) + 0.5, rng.random(12000) + 0.5, rng.random(10000) + 0.5
    args = (m_g, rh_g, rh_d, 0.25, radius / 2, 3, 0.001, 10000)
    want = theory.summed_drag_rates(whole, *args, direction=direction)
    rows = compact_cross_pairs(x_g, x_d, radius, box)
    got = theory.summed_drag_rates(pairs.pieces(rows, x_g, x_d, box, theory.PAIR_CHUNK), *args, direction=direction)
    assert got.tobytes() == want.tobytes()
