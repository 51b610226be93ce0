"""The threads results depend on: BLAS runs on one thread, so the same inputs give the same bytes.

OpenBLAS (and MKL, BLIS) share a large dot product, a matrix product or the steps of an
eigendecomposition among their threads, and the partial sums they add depend on that split: the
same ``numpy.linalg.eigh`` gives different last bits on one thread and on two.  Issue 18 found it
in the two streams' frozen exact solution (``v_dust_frozen[0]`` 0.4999999999999999 on one thread,
0.49999999999999983 on two), the 3D dustybox's figures of merit and the velocities of the
``exact`` drag scheme.  So importing dustysph limits every BLAS library of the process to
``BLAS_THREADS`` = 1 (threadpoolctl), once, before anything is computed: every entry point (the
``dustysph`` command, ``python -m dustysph.studies...``, the Snakefile, the tests) imports the
package first; scipy's own OpenBLAS (its wheels bring one beside numpy's) is limited by
threadpoolctl if it is loaded already, and by ``OPENBLAS_NUM_THREADS=1`` (set here) when it loads later.  The workflow's jobs run on one thread anyway (Snakemake sets
``OMP_NUM_THREADS`` and ``OPENBLAS_NUM_THREADS`` to a job's ``threads:``), so this costs it
nothing, and a shell with all cores computes what the workflow computes.

numba's threads need no limit: the one threaded loop, the colour-group sweep
(``drag._coloured_sweeps_compiled``), updates pairs that share no particle and reduces
nothing, so any split among its threads writes the same numbers.  OpenMP is not limited either:
nothing here uses it but numba's ``omp`` threading layer, which sets its own thread count.  Its
threads wait at the end of each colour group passively (``OMP_WAIT_POLICY=passive``, set here
unless the environment sets it): spinning there, they lost the core to a competing process and the
two-thread sweep ran at a median 0.66x one thread (0.51x to 1.04x, seven interleaved rounds at 3e5
pairs a phase, 1D, ``dustysph bench drag --order colour --threads 2 --compete 1``, every call on two
threads); waiting passively, 1.01x (0.99x to 1.36x), and 1.79x without the competing process
(1.27x spinning: the machine had other load).  The wait changes the time, never a number.

numpy's loops are its baseline ones, whatever the CPU.  numpy chooses among several compiled
versions of a loop by the CPU it runs on (``numpy.show_runtime()``: ``X86_V3`` is AVX2, ``X86_V4``
and ``AVX512_*`` AVX-512), and the versions of exp, log, expm1, log1p, arctan, tanh and of a
power such as ``q**3`` are not the same function: on an AMD EPYC with AVX-512, numpy 2.4.6 gave
other last bits than the C library's ``pow`` in 10,849 of 200,000 values of ``q**3`` (q uniform
in [0, 2.5)), and of exp in 9,232 of 200,000; an AVX2 machine differs in tanh only, and with the
baseline loops every one of them is the C library's (``tests/test_reproducible_bytes.py``).  So
importing dustysph enables none of numpy's dispatched loops (``NPY_ENABLE_CPU_FEATURES``, set here before
numpy is first imported, and inherited by the processes this one starts), and a run on an
AVX-512 machine computes the bytes of one without.  It costs the workflow little: its arrays are
short and its time goes to compiled code and linear algebra.  ``numpy_dispatch`` names the loops
numpy still dispatches (none, unless something imported numpy before dustysph), which every run
records.

OpenBLAS's kernels are the same on every x86-64 CPU.  OpenBLAS (numpy's and scipy's wheels each
bring one, built for many CPUs) chooses its kernels by the CPU, and each family adds in another
order: on the AMD EPYC above, the SkylakeX kernels it chose and the Haswell ones an AVX2-only
machine gets gave different bytes for the eigenvalues of one 600 x 600 symmetric matrix, its
eigenvectors and a matrix product, and so did every other family tried.  A 2D glass, a
minimisation from a seeded start, ended 2.6 % apart in its wave's phase error (0.01098 and
0.01070, against a tolerance of 0.01).  So importing dustysph sets ``OPENBLAS_CORETYPE=Prescott``
on x86-64 before numpy loads its BLAS, over any value the environment gives (the machine above
set Haswell): the kernels of the oldest x86-64 OpenBLAS knows (it names them Katmai), which every
x86-64 CPU runs.  They take 2.5 times as long for an eigendecomposition of 1296 unknowns (0.49 s;
0.20 s with the SkylakeX kernels); the whole workflow took 141 s with them, 137 s and 141 s with
the Haswell ones, within its run-to-run scatter.  MKL, where numpy is built on it, is given its
reproducible mode (``MKL_CBWR=COMPATIBLE``).

What is not promised: the bytes still depend on the C library's own choice of its exp and pow by
CPU (glibc's variants for CPUs with FMA), on other architectures' kernels (AArch64 is left to
OpenBLAS), and on the library versions.  ``blas_libraries`` names the libraries, kernels and
thread counts, which every run records (``io.provenance``).  A BLAS that threadpoolctl cannot
control (Apple's Accelerate) keeps its own thread count.
"""

from __future__ import annotations

import os
import platform
import warnings

# A BLAS library loaded after this point (scipy's, when something first imports scipy.linalg) reads
# its thread count from the environment as it loads; one already loaded is limited by pin_blas below.
# Importing scipy.linalg here only to limit it cost every step of the workflow 0.7 s.
for _var in ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS"):
    os.environ[_var] = "1"  # = BLAS_THREADS; also in the processes this one starts
# read by OpenMP (numba's omp layer) when it loads, at the first threaded sweep: see the module docstring
os.environ.setdefault("OMP_WAIT_POLICY", "passive")

# read by OpenBLAS (numpy's, and scipy's when scipy.linalg loads) and MKL as they load: see the docstring
if platform.machine().lower() in ("x86_64", "amd64"):
    os.environ["OPENBLAS_CORETYPE"] = "Prescott"
os.environ["MKL_CBWR"] = "COMPATIBLE"

# numpy enables, besides its baseline, the dispatch targets NPY_ENABLE_CPU_FEATURES lists: a name that no
# numpy of any architecture dispatches enables none (with an ImportWarning, ignored below). Not
# NPY_DISABLE_CPU_FEATURES, which must list the targets themselves (their names changed in numpy 2.4),
# refuses to load numpy if one is in the baseline of that build, and may not be set beside the other.
NUMPY_ENABLED = "DUSTYSPH_BASELINE_ONLY"
os.environ.pop("NPY_DISABLE_CPU_FEATURES", None)
os.environ["NPY_ENABLE_CPU_FEATURES"] = NUMPY_ENABLED

with warnings.catch_warnings():
    warnings.simplefilter("ignore", ImportWarning)  # ("You cannot enable CPU features (DUSTYSPH_BASELINE_ONLY)")
    import numpy  # noqa: E402,F401  (loads numpy's BLAS, so that threadpoolctl finds it)
from threadpoolctl import threadpool_info, threadpool_limits  # noqa: E402

BLAS_THREADS = 1


def pin_blas() -> None:
    """Limit every BLAS library loaded in this process to BLAS_THREADS threads (kept until changed)."""
    threadpool_limits(limits=BLAS_THREADS, user_api="blas")


def numpy_dispatch() -> list[str]:
    """numpy's dispatch targets still enabled in this process: [] when its loops are the baseline ones."""
    try:
        from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__
    except ImportError:  # numpy < 2
        from numpy.core._multiarray_umath import __cpu_dispatch__, __cpu_features__

    return [name for name in __cpu_dispatch__ if __cpu_features__.get(name)]


def blas_libraries() -> list[str]:
    """Each BLAS library loaded: 'openblas 0.3.31 Haswell, 1 thread' (API, version, kernels, threads)."""
    out = []
    for lib in threadpool_info():
        if lib.get("user_api") != "blas":
            continue
        kernels = f" {lib['architecture']}" if lib.get("architecture") else ""
        n = lib.get("num_threads")
        out.append(f"{lib.get('internal_api')} {lib.get('version')}{kernels}, {n} thread{'' if n == 1 else 's'}")
    return sorted(out)


pin_blas()
