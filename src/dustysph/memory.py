"""How much memory a run needs: a cost model from its counts, checked before anything large is allocated.

A 3D dustybox of 2 x 46^3 particles (under the particle limit) peaked at 10 GB, in ``dustysph
check`` as in ``run``; ``--max-memory`` (``config.Limits``) now refuses what would not fit.  Like
``runner.estimate_seconds`` this is a model, not a measurement:

    peak = base + held + max(transients)

* base: the interpreter with numpy and scipy, and numba's compiled sweeps when it is there;
* held to the end of the run: every output frame, (3 + 2 dim) floats a particle
  (``frame_bytes``), and each pair list the model keeps, PAIR_BYTES a pair (the list, the drag
  coefficients, the reused storage; gas-dust, and gas-gas and dust-dust with pressure or
  continuity, counted by ``pairs.count_pairs`` before any list is built);
* the largest of what is allocated for a while: the text of particles.csv as it is written
  (``csv_bytes``), the exact drag schemes' matrices (``drag.exact_bytes``, ``drag.lu_bytes``), the
  scene's exact solution (its ``metrics_bytes``; only with ``dustysph run --references`` for a
  scene whose exact solution is one of its ``REFERENCES``), the Python loop's lists without numba
  (SWEEP_LIST_BYTES a gas-dust pair).

The coefficients are peak resident sets of runs on the development machine (Linux x86_64,
Python 3.11, numpy 2.4, numba 0.68), each rounded up: the model is 1.10 to 1.40 times the
measured peak on the 14 runs it was checked on with numba (3D dustyboxes of 2,000 to 128,000
particles, 0.06 to 3.7 million pairs, peaks 0.34 to 7.1 GB; the dusty wave in 2D and 3D; the two
streams with 2 million output rows and with the dense exact scheme), 1.05 to 1.40 times on 6 of
them without numba; ``tests/test_hardening_memory.py`` checks one.  Units: bytes.
"""

from __future__ import annotations

BASE_BYTES = {True: 250e6, False: 100e6}  # with numba (its compiled code loaded), without: measured 203-250, 98
PAIR_BYTES = 150  # measured 110-160 a listed pair (1D-3D); the colour order adds its regrouped copy (~40)
SWEEP_LIST_BYTES = 300  # without numba: Python lists of the pairs for the plain loop (measured 280 in 3D)
CSV_FACTOR = 2.5  # writing particles.csv holds about 2-2.5 times its text (the text, the joined copy, the bytes)


def frame_bytes(rows: int, dim: int) -> float:
    """The output frames a run keeps: m, x, v, rhohat, theta, (3 + 2 dim) floats a row (particle x frame)."""
    return 8.0 * (3 + 2 * dim) * rows


def csv_row_chars(dim: int) -> int:
    """An upper estimate of a particles.csv row: step, t, phase, id and (3 + 2 dim) numbers (measured 101-192)."""
    return 30 + 18 * (3 + 2 * dim)


def csv_bytes(rows: int, dim: int) -> float:
    """Memory while particles.csv is formed and written."""
    return CSV_FACTOR * rows * csv_row_chars(dim)


def output_bytes(rows: int, dim: int) -> float:
    """What the outputs alone need, known from the case document before anything is built."""
    return frame_bytes(rows, dim) + csv_bytes(rows, dim)


def megabytes(n_bytes: float) -> str:
    """'123 MB' or '4.5 GB' for an error message or ``dustysph check``."""
    return f"{n_bytes / 1e9:.3g} GB" if n_bytes >= 1e9 else f"{n_bytes / 1e6:.3g} MB"
