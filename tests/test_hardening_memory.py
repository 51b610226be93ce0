"""Memory is a limit like the others (issue 18, item 5).

A 3D dustybox of 2 x 46^3 = 194,672 particles (under the particle limit) peaked at 10.1 GB, in
``dustysph check`` as in ``run``: nearly all of it the time estimate, which built the sparse drag
matrix to take its norm.  Now the norm comes from the pairs (``drag.drag_matrix_norm1``), the pairs
are counted before any list is built (``pairs.count_pairs``), and the estimated peak
(``runner.estimate_bytes``) is refused beyond ``--max-memory`` (default half the machine's memory)
before anything large is allocated.
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from dustysph import drag, memory, pairs, runner
from dustysph.config import Limits, load_case, machine_memory_mb
from dustysph.paths import CASES, ROOT

AT_THE_LIMIT = ["--set", "domain.dim=3", "--set", "gas.n=46", "--set", "dust.n=46", "--set", "output.every=40"]


def child_peak_rss(argv, **kwargs):
    """(process, peak resident set of the child in bytes): run ``argv`` as the only child of a fresh
    interpreter, so that RUSAGE_CHILDREN is its own."""
    code = ("import json, resource, subprocess, sys\n"
            "p = subprocess.run(json.loads(sys.argv[1]), capture_output=True, text=True)\n"
            "print(json.dumps([p.returncode, p.stdout, p.stderr, "
            "resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024]))\n")
    proc = subprocess.run([sys.executable, "-c", code, json.dumps(argv)], cwd=ROOT, capture_output=True, text=True,
                          timeout=300, **kwargs)
    assert proc.returncode == 0, proc.stderr
    rc, out, err, rss = json.loads(proc.stdout)
    return rc, out, err, rss


def test_check_at_the_particle_limit_refuses_what_would_not_fit_before_listing_a_pair():
    """12 GB estimated (the sparse frozen solution of 5.4 million pairs) against 2000 MB: refused with one
    line naming the key, the estimate and the flag, from the pair counts alone (the lists would be 0.3 GB)."""
    cmd = [sys.executable, "-m", "dustysph", "check", str(CASES / "dustybox.yaml"), *AT_THE_LIMIT,
           "--max-memory", "2000", "--references"]
    rc, out, err, rss = child_peak_rss(cmd)
    assert rc == 2 and out == "", err
    assert err.startswith("error: gas.n: asks for about ") and err.count("\n") == 1, err
    assert "GB of memory (estimated peak), more than the limit 2000 MB (raise it with --max-memory" in err
    assert 10e9 < float(err.split("about ")[1].split(" GB")[0]) * 1e9 < 15e9
    assert rss < 300e6  # the particles and a kd-tree; before, the check itself took 10.1 GB


@pytest.mark.parametrize("n, references", [(14, True), (24, False)])
def test_the_memory_estimate_is_above_the_measured_peak_and_not_far_above(n, references, tmp_path):
    """A 3D dustybox of 2 x 14^3 particles, 153,664 pairs, whose frozen solution takes expm_multiply
    (--references), and one of 2 x 24^3, 774,144 pairs, as dustysph run makes it (the pair list, the
    particles): the estimate must not be below the peak (it would not protect) nor far above it (it
    would refuse what fits). Measured 1.06 to 1.33 times on the runs of ``memory``."""
    sets = {"domain.dim": 3, "gas.n": n, "dust.n": n, "time.steps": 3, "time.t_end": None, "output.every": 3}
    case = load_case(CASES / "dustybox.yaml", sets)
    setup = runner.build(case)
    estimate, key = runner.estimate_bytes(case, setup, runner.count_pairs(setup), references=references)
    assert key == "gas.n"
    argv = [a for k, v in sets.items() for a in ("--set", f"{k}={'' if v is None else v}")]
    python = [sys.executable] if drag.HAVE_NUMBA else [sys.executable, str(ROOT / "tests" / "without_numba.py")]
    cmd = [*python, "-m", "dustysph", "run", str(CASES / "dustybox.yaml"), *argv, "--out", str(tmp_path),
           "--no-progress", *(["--references"] if references else [])]
    rc, _, err, rss = child_peak_rss(cmd)
    assert rc == 0, err
    assert rss <= estimate <= 1.6 * rss, (rss, estimate)


@pytest.mark.skipif(not drag.HAVE_NUMBA, reason="the pairs by rows are compiled")
def test_under_drag_alone_the_estimate_holds_the_gas_dust_pairs_by_rows():
    """The dustybox sweeps its pairs by rows (``Model.compact_drag``): the estimate counts its partner and s
    (``memory.rows_pair_bytes``, 15 bytes a pair with the pool's room) where the list took ``pair_bytes``
    (60 in 3D), and the pieces it expands (``memory.piece_bytes``); the dusty wave, whose pressure and
    continuity sum over the list itself, still holds the list."""
    case = load_case(CASES / "dustybox.yaml", {"domain.dim": 3, "gas.n": 24, "dust.n": 24})
    setup = runner.build(case)
    counts = runner.count_pairs(setup)
    by_rows, _ = runner.estimate_bytes(case, setup, counts)
    assert setup.model.compact_drag()
    original = runner.memory.rows_pair_bytes
    try:
        runner.memory.rows_pair_bytes = lambda: memory.pair_bytes(3)
        listed, _ = runner.estimate_bytes(case, setup, counts)
    finally:
        runner.memory.rows_pair_bytes = original
    assert listed - by_rows == pytest.approx((memory.pair_bytes(3) - memory.rows_pair_bytes()) * counts.gas_dust)
    assert memory.rows_pair_bytes() == 15.0 and memory.pair_bytes(3) == 60.0
    wave = load_case(CASES / "dustywave.yaml", {"domain.dim": 2, "gas.n": 12, "dust.n": 12})
    assert not runner.build(wave).model.compact_drag()


def test_the_pair_counts_are_those_of_the_lists():
    rng = np.random.default_rng(4)
    for dim in (1, 2, 3):
        for box in (None, pairs.Box(np.zeros(dim), np.ones(dim), periodic=True)):
            xa, xb = rng.random((300, dim)), rng.random((250, dim))
            radius = 0.05 if dim == 1 else 0.2
            for fast in (True, False):  # the compiled search's count, scipy's kd-tree
                assert pairs.count_pairs(xa, xb, radius, box, fast) == len(pairs.cross_pairs(xa, xb, radius, box))
                assert pairs.count_pairs(xa, None, radius, box, fast) == len(pairs.self_pairs(xa, radius, box))
    assert pairs.count_pairs(np.zeros((0, 2)), np.zeros((3, 2)), 1.0) == 0


def test_the_count_before_the_run_is_the_run_s_pair_list():
    case = load_case(CASES / "dustywave.yaml", {"domain.dim": 2, "gas.n": 12, "dust.n": 12})
    setup = runner.prepare(case)
    counts = runner.count_pairs(setup)
    st, m = setup.state, setup.model
    assert counts.gas_dust == len(m.gas_dust_pairs(st.gas.x, st.dust.x))
    assert counts.gas_gas == len(m.same_phase_pairs(st.gas.x))
    assert counts.dust_dust == len(m.same_phase_pairs(st.dust.x, "dust"))


def test_the_norm_from_the_pairs_is_the_norm_of_the_matrix():
    """||A||_1 without A (the cost checks) against abs(A).sum(0).max() of the matrix itself."""
    rng = np.random.default_rng(5)
    for dim in (1, 2, 3):
        xg, xd = rng.random((80, dim)), rng.random((70, dim))
        p = pairs.cross_pairs(xg, xd, 0.3 if dim > 1 else 0.05)
        m_g, m_d, s = rng.random(80) + 0.1, rng.random(70) + 0.1, rng.random(len(p)) * 100
        A = drag.drag_matrix(p, s, m_g, m_d)
        assert drag.drag_matrix_norm1(p, s, m_g, m_d) == pytest.approx(drag.expm_cost(A, 1.0), rel=1e-13)


def test_the_memory_limit_is_a_limit_like_the_others(monkeypatch, cli_main):
    assert 0 < Limits().memory <= machine_memory_mb()
    monkeypatch.setenv("DUSTYSPH_MAX_MEMORY", "7")
    assert Limits.from_env().memory == 7
    assert Limits.from_env(memory=9).memory == 9
    monkeypatch.delenv("DUSTYSPH_MAX_MEMORY")
    # the output frames alone are checked from the document, before the particles are built
    rc, out, err = cli_main(["check", str(CASES / "two_streams.yaml"), "--set", "time.steps=1000000",
                             "--set", "output.every=1", "--set", "gas.n=1", "--set", "dust.n=1", "--max-rows",
                             "100000000", "--max-memory", "100"])
    assert rc == 2 and err.startswith("error: output.every: asks for about ") and "--max-memory" in err, err
    rc, out, err = cli_main(["check", str(CASES / "two_streams.yaml")])
    assert rc == 0 and " MB of memory" in out, err


@pytest.mark.skipif(not drag.HAVE_NUMBA, reason="compares the estimate with numba and without")
def test_without_numba_the_sweep_is_estimated_at_the_python_loop_s_cost(monkeypatch):
    """A run estimated at 0.54 s took 23.3 s without numba (issue 18): the estimate now models the loop
    (2e-6 (1 + dim) s a pair update; measured 2.7-9.6 us on the loaded machine, 0.01 us compiled)."""
    case = load_case(CASES / "dustybox.yaml", {"domain.dim": 3, "gas.n": 8, "dust.n": 8})
    setup = runner.prepare(case)
    n_pairs = len(setup.model.gas_dust_pairs(setup.state.gas.x, setup.state.dust.x))
    compiled, _ = runner.estimate_seconds(case, setup, n_pairs)
    monkeypatch.setattr(drag, "HAVE_NUMBA", False)
    python, _ = runner.estimate_seconds(case, setup, n_pairs)
    updates = setup.steps * case["drag.sweeps"] * n_pairs
    assert python - compiled == pytest.approx(setup.steps * 1e-6 * n_pairs + 2e-6 * 4 * updates, rel=1e-9)
    assert python > 20 * compiled


def test_the_run_s_frames_on_disk_are_its_frames_bit_for_bit(tmp_path):
    """runner.SpilledFrames (dustysph run keeps its output frames in an unlinked file): every frame, read
    back, is the in-memory frame to the bit; negative indices and slices as a list's; the arrays the first
    frame shares with the others (masses, and rhohat and theta under drag alone) written once."""
    case = load_case(CASES / "dustywave.yaml", {"domain.dim": 2, "gas.n": 8, "dust.n": 8, "time.t_end": 0.4,
                                                 "output.every": 2})
    _, kept = runner.simulate(case, progress=False)
    with open(tmp_path / "frames", "w+b") as f:
        _, spilled = runner.simulate(case, progress=False, frames=runner.SpilledFrames(f.fileno()))
        frames = spilled.frames
        assert len(frames) == len(kept.frames) > 4
        for a, b in zip(kept.frames, [*frames, frames[-1]][:len(frames)]):
            assert (a.step, a.t, a.state.step, a.state.t) == (b.step, b.t, b.state.step, b.state.t)
            for p, q in ((a.state.gas, b.state.gas), (a.state.dust, b.state.dust)):
                for name in runner.SpilledFrames.FIELDS:
                    assert getattr(p, name).tobytes() == getattr(q, name).tobytes(), name
        assert frames[-2].step == kept.frames[-2].step and [f.step for f in frames[1:3]] == \
            [f.step for f in kept.frames[1:3]]
        with pytest.raises(IndexError):
            frames[len(frames)]
        n, dim = 64, 2  # per phase: x and v change, m does not (rhohat and theta do, by continuity)
        middle = len(frames) - 2
        assert f.seek(0, 2) == middle * 2 * n * 8 * (2 * dim + 2)


def test_dustysph_run_streams_its_outputs_and_gives_the_bytes_of_the_run_in_memory(tmp_path):
    """The command keeps its frames on disk and writes particles.csv a piece at a time (io.particle_chunks,
    hashed on the way): the same bytes as the frames in memory written whole, with pieces of 7 rows too."""
    from dustysph import io

    sets = {"domain.dim": 3, "gas.n": 6, "dust.n": 6, "layout.jitter": 0.3, "time.t_end": 0.5}
    argv = [a for k, v in sets.items() for a in ("--set", f"{k}={v}")]
    proc = subprocess.run([sys.executable, "-m", "dustysph", "run", str(CASES / "dustybox.yaml"), *argv, "--out",
                           str(tmp_path / "cli"), "--no-progress"], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in (tmp_path / "cli").iterdir()) == ["particles.csv", "summary.json"]
    case = load_case(CASES / "dustybox.yaml", sets)
    setup, result = runner.simulate(case, progress=False)
    runner.write_outputs(tmp_path / "mem", case, setup, result)
    for name in ("particles.csv", "summary.json"):
        assert (tmp_path / "cli" / name).read_bytes() == (tmp_path / "mem" / name).read_bytes(), name
    whole = io.particle_rows(result.frames)
    g = lambda v: format(v, ".17g")  # noqa: E731 (every number with 17 significant digits: the bits, read back)
    rows = [f"{s},{g(t)},{ph},{i},{g(m)},{','.join(map(g, x))},{','.join(map(g, v))},{g(rh)},{g(th)}"
            for s, t, st in result.frames for ph, p in (("gas", st.gas), ("dust", st.dust))
            for i, (m, x, v, rh, th) in enumerate(zip(p.m.tolist(), p.x.tolist(), p.v.tolist(), p.rhohat.tolist(),
                                                       p.theta.tolist()))]
    assert whole == ",".join(io.particle_columns(3)) + "\n" + "\n".join(rows) + "\n"
    import dustysph.io as io_module

    small = pytest.MonkeyPatch()
    small.setattr(io_module, "CSV_CHUNK_ROWS", 7)
    try:
        pieces = list(io.particle_chunks(result.frames))
    finally:
        small.undo()
    assert len(pieces) > 2 * len(result.frames) * 216 // 7 and "".join(pieces) == whole
