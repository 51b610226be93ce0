"""How much memory a run needs: a cost model from its counts, checked before anything large is allocated.

A 3D dustybox of 2 x 46^3 particles (under the particle limit) peaked at 10 GB, in ``dustysph
check`` as in ``run``; ``--max-memory`` (``config.Limits``) now refuses what would not fit.  Like
``runner.estimate_seconds`` this is a model, not a measurement, of ``dustysph run``:

    peak = base + held + max(transients)

* base: the interpreter with numpy and scipy, and the compiled loops when numba is there: through
  numba's JIT, whose runtime costs 66 MB at the first call, or compiled ahead (``dustysph.ahead``,
  where ``dustysph compile`` has built them: every loop but the colour order's);
* held to the end of the run: PARTICLE_BYTES a particle (the states a step makes and the frames
  in memory: the first, the last and the one read last, the others are on disk, ``runner.SpilledFrames``;
  the search's scratch), FRAME_BYTES an output frame (its place in the frames' file and the
  summary's figures of it), and each pair list the model keeps, ``pair_bytes`` a pair (i, j,
  dx, r, the drag coefficients, the pool's room; gas-dust, and gas-gas and dust-dust with
  pressure or continuity, counted by ``pairs.count_pairs`` before any list is built), with
  FORCE_PAIR_BYTES more where the pressure, viscosity or continuity sums run over it; under drag
  alone the gas-dust pairs by rows, ``rows_pair_bytes`` a pair (the partner and s: no separations);
* the largest of what is allocated for a while: a piece of particles.csv as it is written
  (``csv_bytes``: the file is formed a piece at a time), the exact drag schemes' matrices
  (``drag.exact_bytes``, ``drag.lu_bytes``), the scene's exact solution (its ``metrics_bytes``;
  only with ``dustysph run --references`` for a scene whose exact solution is one of its
  ``REFERENCES``), the colour order's regrouped copy of the list and its colouring
  (COLOUR_PAIR_BYTES a pair), a skin list's candidate search (``skin_bytes``), the Python loop's
  lists without numba (SWEEP_LIST_BYTES a gas-dust pair), the pairs by rows expanded a piece at a
  time (``piece_bytes``), in 1D the list a search by rows makes before its rows.

The coefficients are peak resident sets of runs on the development machine (Linux x86_64,
Python 3.11, numpy 2.4, numba 0.68), each rounded up: the model is 1.06x to 1.33x the measured
peak on the 13 runs it was checked on with numba (the 3D dustybox from 8,192 to 524,288 particles,
0.2 to 15 million pairs, peaks 0.23 to 1.1 GB; the dustybox in 1D and 2D at as many particles; the
colour order; the dusty wave in 2D and 3D; the two streams with 200,000 output frames and with
the dense exact scheme; the frozen exact solution), and 1.24x on one of them without numba;
with the gas-dust pairs by rows under drag alone, 1.17x to 1.46x on the nine dustybox runs of
``dustysph bench memory`` (1D-3D, 8,192 to 524,288 particles, peaks 0.18 to 0.50 GB) and 1.49x at
2 x 100^3 in 3D (1.42 GB); with the loops compiled ahead (``dustysph.ahead``), particles.csv formed
2,048 rows at a time and the summed rates 65,536 pairs at a time, 1.07x to 1.52x on those nine (peaks
0.13 to 0.44 GB): the coefficients were left as they were, on the safe side.
``tests/test_hardening_memory.py`` checks two.  Units: bytes.
"""

from __future__ import annotations

# the interpreter, the modules and the compiled loops: through numba's JIT (its runtime), compiled ahead
# (dustysph.ahead), without numba: measured 184-192, 121, 81 (the smallest dustybox)
BASE_BYTES = {"jit": 210e6, "ahead": 135e6, "numpy": 90e6}
PARTICLE_BYTES = {1: 180, 2: 240, 3: 300}  # a particle: measured 153, 229, 278 (the 1D-3D dustybox, 524,288)
FRAME_BYTES = 1000  # an output frame: measured 870 (two streams, 200,000 frames of 20 particles)
FORCE_PAIR_BYTES = 8  # F of (2.8), kept with a list the pressure, viscosity or continuity sums use
COLOUR_PAIR_BYTES = 16  # the colour order: the colouring (colour, path), beside its regrouped list
SWEEP_LIST_BYTES = 300  # without numba: Python lists of the pairs for the plain loop (measured 280 in 3D)
CSV_FACTOR = 2.5  # a piece of particles.csv is held about 2-2.5 times (its strings, the text, the bytes)
CSV_CHUNK_ROWS = 1 << 11  # rows of particles.csv formed at a time (io.CSV_CHUNK_ROWS): 1 << 14 peaked 18 MB higher
SKIN_CANDIDATES = 1.3  # a skin list's candidates a pair, over the volume ratio 1.25^dim (2.43 measured in 3D: 1.25)
FRAMES_HELD = 3  # frames in memory at once (runner.SpilledFrames: the first, the last, the one read last)
PIECE_PAIRS = 1 << 18  # pairs of a piece of a list by rows (runner.CHECK_CHUNK, theory.drag.PAIR_CHUNK)


def pair_bytes(dim: int) -> float:
    """A listed pair: i and j (int32), dx (dim floats), r and the drag coefficient s, and the pool's room
    (1/16), its growth and the temporaries of a step (measured 51 to 60 bytes in 3D)."""
    return 1.25 * (4 + 4 + 8 * dim + 8 + 8)


def rows_pair_bytes() -> float:
    """A gas-dust pair by rows (``Model.compact_drag``: drag alone, ``pairs.CompactPairs``): its partner (int32)
    and drag coefficient s (float64), the pool's room (1/16) and growth, as ``pair_bytes`` (measured 13.8
    traced a pair in 3D, tests/test_compact_pairs.py; the row starts, 8 bytes a row, are in PARTICLE_BYTES)."""
    return 1.25 * (4 + 8)


def piece_bytes(n_pairs: int, dim: int) -> float:
    """The list by rows expanded a piece at a time (``pairs.pieces``: the checks before a run, the dustybox's
    summed rate): at most PIECE_PAIRS pairs of a list, and as much again of their temporaries."""
    return min(n_pairs, PIECE_PAIRS) * 2 * pair_bytes(dim)


def skin_bytes(candidates: int, dim: int) -> float:
    """A skin list's candidate search (``pairs.SkinList``, at most SKIN_MAX_CANDIDATES of them): its list
    while the candidates' indices are copied."""
    return candidates * (4 + 4 + 8 * dim + 8 + 8)


def frame_bytes(rows: int, dim: int) -> float:
    """Output frames in memory: m, x, v, rhohat, theta, (3 + 2 dim) floats a row (particle x frame)."""
    return 8.0 * (3 + 2 * dim) * rows


def csv_row_chars(dim: int) -> int:
    """An upper estimate of a particles.csv row: step, t, phase, id and (3 + 2 dim) numbers (measured 101-192)."""
    return 30 + 18 * (3 + 2 * dim)


def csv_bytes(rows: int, dim: int) -> float:
    """Memory while particles.csv is formed and written: a piece of at most CSV_CHUNK_ROWS rows."""
    return CSV_FACTOR * min(rows, CSV_CHUNK_ROWS) * csv_row_chars(dim)


def output_bytes(particles: int, frames: int, dim: int) -> float:
    """What the outputs alone need, known from the case document before anything is built: the frames
    in memory, every frame's own bytes, a piece of particles.csv."""
    return frame_bytes(FRAMES_HELD * particles, dim) + FRAME_BYTES * frames + csv_bytes(particles * frames, dim)


def megabytes(n_bytes: float) -> str:
    """'123 MB' or '4.5 GB' for an error message or ``dustysph check``."""
    return f"{n_bytes / 1e9:.3g} GB" if n_bytes >= 1e9 else f"{n_bytes / 1e6:.3g} MB"
