"""The same bytes on any thread count, and without numba (issue 18).

A shell has all the cores, Snakemake gives each job one thread, and numba may be missing: the
results must not depend on any of it.  Each configuration runs the cases in a fresh interpreter
(thread counts are read when the libraries load), and particles.csv and summary.json are
compared byte for byte:

* BLAS and OpenMP on 1 thread and on 2 (``OPENBLAS_NUM_THREADS``, ``OMP_NUM_THREADS``), numba on
  1 and on 2 (``NUMBA_NUM_THREADS``; the dusty wave's colour-group sweep runs on numba's whole
  pool, the only loop numba threads).  Before the fix (``dustysph.threads``) the two-stream
  frozen solution, the ``exact`` scheme's velocities and the 3D dustybox's figures of merit
  differed in their last bits between 1 and 2 BLAS threads.
* numba made unimportable (``tests/without_numba.py``: ``import numba`` fails as on a machine
  without it, so every module takes its numpy path; ``NUMBA_DISABLE_JIT`` would not):
  the numpy path does the compiled path's arithmetic in the same order, so the bytes are the
  same, but for the numba version summary.json records (null).

The cases: the two streams with the frozen exact solution and with ``drag.scheme: exact``, a 3D
dustybox on jittered particles (its frozen solution by a 1296-unknown eigendecomposition), a
dusty wave in the colour order, and a 3D box of three dust species (per-pair K, descending species order).  About 15 s on two cores.

And the CPU: once dustysph is imported numpy's loops are its baseline ones, the C library's
functions bit for bit, whatever SIMD the machine has, and OpenBLAS's kernels are the same ones
whatever kernels it would choose for the CPU (the last four tests).
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys

import pytest

from dustysph import drag
from dustysph.paths import CASES, ROOT

CASE_SETS = {
    "two_streams_frozen": ("two_streams.yaml", {"time.steps": 1200, "output.every": 400}),
    "two_streams_exact": ("two_streams.yaml", {"drag.scheme": "exact", "time.steps": 60, "output.every": 20}),
    "dustybox_3d_jittered": ("dustybox.yaml", {"domain.dim": 3, "gas.n": 6, "dust.n": 6, "layout.jitter": 0.3,
                                               "time.t_end": 0.5}),
    "dustywave_colour": ("dustywave.yaml", {"drag.order": "colour", "time.t_end": 0.5}),
    # three dust species on jittered particles, swept in descending species order (per-pair K, issue 22)
    "dustybox_multi_3d": ("dustybox_multi.yaml", {"domain.dim": 3, "gas.n": 6, "dust.n": 6, "layout.jitter": 0.3,
                                                  "drag.K": "[1.0, 0.3, 0.1]", "drag.species_order": "descending",
                                                  "time.t_end": 0.25}),
}

# Run in a fresh interpreter: argv[1] the output root, argv[2] the cases.  Writes each case as `dustysph run
# --references` does (runner.simulate into runner.SpilledFrames, runner.write_outputs); the colour sweep is
# given numba's whole pool.
DRIVER = r"""
import json, sys, tempfile
from dataclasses import replace
from pathlib import Path

from dustysph import colouring, drag, pairs, runner
from dustysph.config import load_case

compiled = {m.__name__: m.HAVE_NUMBA for m in (drag, pairs, colouring)}
assert len(set(compiled.values())) == 1, compiled
threads = 1
if drag.HAVE_NUMBA:
    import numba
    threads = numba.get_num_threads()
for name, (path, sets) in json.loads(sys.argv[2]).items():
    case = load_case(path, sets)
    setup = runner.prepare(case)
    if case["drag.order"] == "colour":  # the colour-group sweep on every thread of numba's pool
        setup = replace(setup, model=replace(setup.model, drag=replace(setup.model.drag, threads=threads)))
    with tempfile.TemporaryFile() as scratch:  # the frames on disk until they are written, as the command keeps them
        setup, result = runner.simulate(case, setup, progress=False, frames=runner.SpilledFrames(scratch.fileno()))
        runner.write_outputs(Path(sys.argv[1]) / name, case, setup, result, references=True)
print(json.dumps({"numba": drag.HAVE_NUMBA, "threads": threads}))
"""
WITHOUT_NUMBA = ROOT / "tests" / "without_numba.py"

THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS")


def run_cases(out, threads: int | None, numba: bool = True) -> dict:
    """The cases in a fresh interpreter, every thread count set to ``threads`` (None: the machine's defaults);
    ``numba = False``: with numba unimportable (``tests/without_numba.py``)."""
    env = {k: v for k, v in os.environ.items() if k not in THREAD_VARIABLES}
    if threads is not None:
        env.update({k: str(threads) for k in THREAD_VARIABLES})
    cases = json.dumps({name: (str(CASES / path), sets) for name, (path, sets) in CASE_SETS.items()})
    python = [sys.executable] if numba and drag.HAVE_NUMBA else [sys.executable, str(WITHOUT_NUMBA)]
    proc = subprocess.run([*python, "-c", DRIVER, str(out), cases], cwd=ROOT, env=env, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    info = json.loads(proc.stdout.splitlines()[-1])
    assert info["numba"] == (numba and drag.HAVE_NUMBA)
    return info


def outputs(out) -> dict:
    return {(name, f): (out / name / f).read_bytes() for name in CASE_SETS for f in ("particles.csv", "summary.json")}


def without_numba_version(summary: bytes) -> dict:
    doc = json.loads(summary)
    del doc["provenance"]["numba"], doc["provenance"]["compiled_ahead"]  # (with numba only: dustysph.ahead)
    return doc


@pytest.fixture(scope="module")
def one_thread(tmp_path_factory):
    """The cases on one thread everywhere: what the workflow computes (Snakemake gives a job one thread)."""
    out = tmp_path_factory.mktemp("one_thread")
    run_cases(out, 1)
    return outputs(out)


def differing(got: dict, want: dict) -> list:
    return [k for k in want if got[k] != want[k]]


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="one core: OpenBLAS and numba start no second thread")
def test_two_threads_give_the_bytes_of_one(one_thread, tmp_path):
    """BLAS, OpenMP and numba on 2 threads (the colour sweep really on 2 when numba is there)."""
    info = run_cases(tmp_path, 2)
    assert info["threads"] == (2 if drag.HAVE_NUMBA else 1)
    assert differing(outputs(tmp_path), one_thread) == []


@pytest.mark.skipif(os.cpu_count() == 2, reason="the machine's default is 2 threads here: the test above")
def test_the_default_thread_counts_give_the_bytes_of_one(one_thread, tmp_path):
    """The machine's defaults (all its cores, as in a shell): what a user runs by hand."""
    run_cases(tmp_path, None)
    assert differing(outputs(tmp_path), one_thread) == []


@pytest.mark.skipif(not drag.HAVE_NUMBA, reason="numba is not installed: every run here is the numpy path already")
def test_without_numba_the_same_bytes(one_thread, tmp_path):
    """The fallback: particles.csv identical, summary.json identical but for provenance.numba and
    .compiled_ahead (null)."""
    run_cases(tmp_path, None, numba=False)
    got = outputs(tmp_path)
    for name in CASE_SETS:
        assert got[name, "particles.csv"] == one_thread[name, "particles.csv"], name
        assert json.loads(got[name, "summary.json"])["provenance"]["numba"] is None
        assert json.loads(got[name, "summary.json"])["provenance"]["compiled_ahead"] is None
        assert without_numba_version(got[name, "summary.json"]) == \
            without_numba_version(one_thread[name, "summary.json"]), name


# numpy's float64 loops whose compiled versions for AVX2 or AVX-512 are other functions than the C
# library's (dustysph.threads): each is compared bit for bit with Python's math module (the C
# library) on values like the runs' (kernel q in [0, 2.5), drag exponents, phases).
NUMPY_AGAINST_LIBM = r"""
import json, math
import dustysph  # first: numpy's loops are then its baseline ones
import numpy as np
from dustysph.threads import numpy_dispatch

x = np.random.default_rng(7).uniform(-3.0, 3.0, 50000)
q = np.abs(x) * 2.5 / 3.0
pairs = {
    "q**3": (q**3, [v**3.0 for v in q]), "q**1.5": (q**1.5, [v**1.5 for v in q]),
    "exp": (np.exp(x), [math.exp(v) for v in x]), "log": (np.log(q + 1e-3), [math.log(v + 1e-3) for v in q]),
    "expm1": (np.expm1(x), [math.expm1(v) for v in x]), "log1p": (np.log1p(q), [math.log1p(v) for v in q]),
    "tanh": (np.tanh(x), [math.tanh(v) for v in x]), "arctan": (np.arctan(x), [math.atan(v) for v in x]),
    "sin": (np.sin(x), [math.sin(v) for v in x]), "cos": (np.cos(x), [math.cos(v) for v in x]),
}
bad = {k: int((a != np.array(b)).sum()) for k, (a, b) in pairs.items()}
print(json.dumps({"dispatch": numpy_dispatch(), "differ": {k: n for k, n in bad.items() if n}}))
"""


def fresh_json(code: str, env: dict | None = None):
    """What ``code``, run in a fresh interpreter from the project folder (in ``env``: this one's by default),
    prints as JSON."""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                         env=os.environ if env is None else env, check=True).stdout
    return json.loads(out)


def test_numpy_computes_the_c_librarys_values_whatever_the_cpu():
    """With dustysph imported, numpy's exp, log, powers, ... are the C library's bit for bit, and no
    dispatched loop is left: on an AVX-512 machine numpy's own differ in 2 to 30 % of these values."""
    assert fresh_json(NUMPY_AGAINST_LIBM) == {"dispatch": [], "differ": {}}


@pytest.mark.parametrize("env", [{"NPY_ENABLE_CPU_FEATURES": "X86_V3"}, {"NPY_DISABLE_CPU_FEATURES": "X86_V2"},
                                 {"NPY_DISABLE_CPU_FEATURES": "AVX512F", "NPY_ENABLE_CPU_FEATURES": "AVX2"}])
def test_the_baseline_loops_whatever_the_environment_asks(env):
    """numpy's own variables in the environment (an AVX2 loop asked for; the baseline disabled, which makes
    numpy refuse to load; both variables at once, which it refuses too) are replaced as dustysph is imported."""
    code = "import json, dustysph\nfrom dustysph.threads import numpy_dispatch\nprint(json.dumps(numpy_dispatch()))"
    assert fresh_json(code, {**os.environ, **env}) == []


def test_this_test_process_runs_numpys_baseline_loops():
    """The bit-for-bit oracles of the compiled loops (test_compiled_sums.py) compare with numpy here."""
    from dustysph.threads import numpy_dispatch

    assert numpy_dispatch() == []


# An eigendecomposition, a matrix product and scipy's eigh (its own OpenBLAS) of one matrix, hashed,
# with the BLAS libraries' kernels: what OpenBLAS's choice of kernels by CPU changes.
BLAS_BYTES = r"""
import hashlib, json
import dustysph  # first: OpenBLAS then loads its pinned kernels
import numpy as np
import scipy.linalg
from dustysph.threads import blas_libraries

rng = np.random.default_rng(3)
a = rng.standard_normal((300, 300))
a = a + a.T
w, v = np.linalg.eigh(a)
got = (w, v, a @ a, scipy.linalg.eigh(a, eigvals_only=True))
print(json.dumps({"blas": blas_libraries(), "bytes": [hashlib.sha256(t.tobytes()).hexdigest() for t in got]}))
"""


@pytest.mark.skipif(platform.machine().lower() not in ("x86_64", "amd64"), reason="the kernels are pinned on x86-64")
def test_openblas_computes_the_same_bytes_whatever_kernels_the_cpu_would_choose():
    """OpenBLAS told to take the AVX-512 (SkylakeX) or the AVX2 (Haswell) kernels, as it does by itself on
    such CPUs, takes the pinned ones (dustysph.threads): the same bytes.  Without the pin the three
    hashes differ on a machine that runs both (an AMD EPYC with AVX-512: checked)."""
    seen = []
    for coretype in ("SkylakeX", "Haswell", None):
        env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_CORETYPE"}
        if coretype:
            env["OPENBLAS_CORETYPE"] = coretype
        seen.append(fresh_json(BLAS_BYTES, env))
    assert all(s == seen[0] for s in seen), seen
    assert seen[0]["blas"] and all(" Katmai, " in lib for lib in seen[0]["blas"] if lib.startswith("openblas")), seen[0]
