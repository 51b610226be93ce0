"""The loops compiled ahead of time (``dustysph.ahead``, ``dustysph compile``): the same bytes as the JIT,
no numba runtime in a run of the paper's schemes, any other argument types to the JIT, and a module of
another source never loaded.

The modules are in a directory of the tests' own (``DUSTYSPH_AHEAD_DIR``): the checkout's, copied, where
``dustysph compile`` has built them for this source, else built there (about 20 s on two cores).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from dustysph import ahead, bench, drag

pytestmark = pytest.mark.skipif(not drag.HAVE_NUMBA, reason="numba is not installed: nothing is compiled")

ROOT = Path(__file__).resolve().parents[1]

# Runs of the paper's schemes in a fresh interpreter; then the dispatchers that compiled or loaded code
# (numba's runtime starts with the first of them).
DRIVER = r"""
import json, sys
from dustysph import cli
from numba.core.registry import CPUDispatcher
out, runs = sys.argv[1], json.loads(sys.argv[2])
for name, (case, sets) in runs.items():
    argv = ["run", case, "--out", f"{out}/{name}", "--no-progress"]
    assert cli.main(argv + [a for s in sets for a in ("--set", s)]) == 0
jit = sorted(f"{m}.{k}" for m, mod in list(sys.modules.items()) if m.startswith("dustysph")
             for k, v in vars(mod).items() if isinstance(getattr(v, "dispatcher", v), CPUDispatcher)
             and getattr(v, "dispatcher", v).signatures)
print(json.dumps(jit))
"""

RUNS = {  # the dustybox (drag alone, pairs by rows), the dusty wave (pressure, continuity, drag), the falling
    # layer (walls, viscosity), the reconstruction
    "box1": ("cases/dustybox.yaml", ["gas.n=64", "dust.n=64", "time.steps=4", "time.t_end="]),
    "box3": ("cases/dustybox.yaml", ["domain.dim=3", "gas.n=10", "dust.n=10", "time.steps=4", "time.t_end="]),
    "wave2": ("cases/dustywave.yaml", ["domain.dim=2", "gas.n=16", "dust.n=16", "time.steps=4", "time.t_end="]),
    "layer": ("cases/sedimentation.yaml", ["time.steps=4", "time.t_end="]),  # (walls, viscosity)
    "limited2": ("cases/dustybox.yaml", ["domain.dim=2", "gas.n=16", "dust.n=16", "time.steps=4", "time.t_end=",
                                         "drag.reconstruction=limited"]),
}


def env_with(**extra) -> dict:
    return {**os.environ, **extra}


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> Path:
    """A directory of the modules of this source: copies of the checkout's where ``dustysph compile`` has
    built them (as the README's first command does), else built here."""
    where = tmp_path_factory.mktemp("ahead")
    own = [ahead.PACKAGE / "__pycache__" / ahead.module_path(part).name for part in ahead.PARTS]
    if all(p.is_file() for p in own):
        for p in own:
            shutil.copy2(p, where / p.name)
        return where
    if bench.find_compiler() is None:
        pytest.skip("no C compiler here: dustysph compile cannot link the modules (it says so: the last test)")
    proc = subprocess.run(check=False, args=[sys.executable, "-m", "dustysph", "compile"], cwd=ROOT, capture_output=True, text=True,
                          env=env_with(DUSTYSPH_AHEAD_DIR=str(where)), timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert sorted(p.name for p in where.iterdir()) == sorted(ahead.module_path(m, ahead.digest()).name
                                                             for m in ahead.PARTS)
    return where


def run(out: Path, env: dict, runs=RUNS) -> list[str]:
    cases = {name: (str(ROOT / case), sets) for name, (case, sets) in runs.items()}
    proc = subprocess.run(check=False, args=[sys.executable, "-c", DRIVER, str(out), json.dumps(cases)], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.splitlines()[-1])


def summary_but_ahead(path: Path) -> dict:
    doc = json.loads(path.read_text())
    del doc["provenance"]["compiled_ahead"]
    return doc


def test_runs_give_the_bytes_of_the_jit_without_its_runtime(built, tmp_path):
    jitted = run(tmp_path / "ahead", env_with(DUSTYSPH_AHEAD_DIR=str(built)))
    assert jitted == []  # not one loop through numba: its runtime never started
    through_jit = run(tmp_path / "jit", env_with(DUSTYSPH_AHEAD_DIR=str(built), DUSTYSPH_AHEAD="0"))
    assert len(through_jit) >= 10  # (the same runs through numba's dispatchers: the comparison is of two paths)
    for name in RUNS:
        a, j = tmp_path / "ahead" / name, tmp_path / "jit" / name
        assert (a / "particles.csv").read_bytes() == (j / "particles.csv").read_bytes(), name
        assert summary_but_ahead(a / "summary.json") == summary_but_ahead(j / "summary.json"), name
        assert json.loads((a / "summary.json").read_text())["provenance"]["compiled_ahead"].startswith(
            f"{sum(map(len, ahead.EXPORTS.values()))} loops by numba.pycc for ")
        assert json.loads((j / "summary.json").read_text())["provenance"]["compiled_ahead"] == \
            "none: disabled (DUSTYSPH_AHEAD=0)"


# Calls of one export with its signature's types, then with others: which went to numba's dispatcher.
CALLS = r"""
import json
import numpy as np
from dustysph import pairs
f = pairs._is_sorted
x = np.array([0.0, 1.0, 3.0])
seen = []
def call(value):
    before = len(f.dispatcher.signatures)
    got = bool(f(value))
    seen.append([got, len(f.dispatcher.signatures) > before])
call(x)                                       # float64, C-contiguous, writeable: the export
call(x[::-1].copy())                          # the same types, another answer
call(np.array([0, 1, 3]))                     # int64: the JIT
readonly = x.copy(); readonly.flags.writeable = False
call(readonly)                                # read-only (numba types it apart): the JIT
call(np.array([[3.0, 1.0], [0.0, 2.0]])[:, 0]) # strided (3, 0): the JIT
print(json.dumps(seen))
"""


def test_other_argument_types_go_to_the_jit(built):
    proc = subprocess.run(check=False, args=[sys.executable, "-c", CALLS], cwd=ROOT, capture_output=True, text=True, timeout=300,
                          env=env_with(DUSTYSPH_AHEAD_DIR=str(built)))
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert json.loads(proc.stdout) == [[True, False], [False, False], [True, True], [True, True], [False, True]]


def test_every_export_is_installed_over_its_dispatcher():
    from numba.core.registry import CPUDispatcher

    from dustysph import ahead_build

    assert sorted(ahead_build.MODULES) == sorted(ahead.EXPORTS)
    symbols = set()
    for module, functions in ahead.EXPORTS.items():
        for name, signature in functions.items():
            wrapped = ahead_build.MODULES[module].__dict__[name]
            assert isinstance(wrapped, ahead.Ahead) and isinstance(wrapped.dispatcher, CPUDispatcher), name
            assert wrapped.signature == signature and not wrapped.dispatcher.targetoptions.get("parallel"), name
            symbols.add(wrapped.symbol)
    assert len(symbols) == sum(map(len, ahead.EXPORTS.values()))


def test_the_samples_have_the_signatures_types():
    """What a call must match (the samples' fingerprints) is the signature the module was compiled for."""
    import numba
    from numba.core import sigutils

    for functions in ahead.EXPORTS.values():
        for name, signature in functions.items():
            args, _ = sigutils.normalize_signature(signature)
            assert tuple(numba.typeof(v) for v in ahead.samples(signature)) == tuple(args), name


@pytest.mark.parametrize("signature", ["void(f8[:, :])", "void(f8[::1, :])", "void(f4)", "i8(c16[::1])", "f8"])
def test_a_signature_the_calls_cannot_match_is_refused(signature):
    with pytest.raises(ValueError):
        ahead.samples(signature)


def test_another_source_has_another_name(tmp_path, monkeypatch):
    for path in ahead.PACKAGE.glob("*.py"):
        (tmp_path / path.name).write_bytes(path.read_bytes())
    monkeypatch.setattr(ahead, "PACKAGE", tmp_path)
    same = ahead.digest()
    assert same == ahead.digest()
    with open(tmp_path / "kernel.py", "a") as f:
        f.write("\n# an edit\n")
    assert ahead.digest() != same


def test_a_module_of_another_source_is_not_loaded(built, tmp_path):
    """A module named by another digest (the source edited since) is there, none of this one's: the JIT."""
    for path in built.iterdir():
        (tmp_path / path.name.replace(ahead.digest(), "0" * 16)).write_bytes(path.read_bytes())
    code = "from dustysph import ahead; print(ahead.describe())"
    proc = subprocess.run(check=False, args=[sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120,
                          env=env_with(DUSTYSPH_AHEAD_DIR=str(tmp_path)))
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("none: not built for this source"), proc.stdout


def test_compile_again_is_up_to_date(built):
    proc = subprocess.run(check=False, args=[sys.executable, "-m", "dustysph", "compile"], cwd=ROOT, capture_output=True, text=True,
                          env=env_with(DUSTYSPH_AHEAD_DIR=str(built)), timeout=300)
    assert proc.returncode == 0 and proc.stdout.startswith("dustysph compile: up to date"), proc.stderr


def test_a_build_removes_the_modules_of_other_sources(tmp_path):
    from dustysph import ahead_build

    keep = [tmp_path / ahead.module_path(m).name for m in ahead.PARTS]
    stale = [tmp_path / p.name.replace(ahead.digest(), "0" * 16) for p in keep]
    other = tmp_path / "kernel._spline_compiled-128.py311.1.nbc"  # (numba's cache beside them stays)
    for p in [*keep, *stale, other]:
        p.write_bytes(b"")
    assert ahead_build.prune(keep) == sorted(stale)
    assert sorted(tmp_path.iterdir()) == sorted([*keep, other])


def test_compile_without_a_c_compiler_says_so(tmp_path):
    empty = tmp_path / "bin"
    empty.mkdir()
    out = tmp_path / "modules"
    proc = subprocess.run(check=False, args=[sys.executable, "-m", "dustysph", "compile"], cwd=ROOT, capture_output=True, text=True,
                          env=env_with(DUSTYSPH_AHEAD_DIR=str(out), PATH=str(empty), CC=""), timeout=300)
    assert proc.returncode == 2
    assert proc.stderr.startswith("error: dustysph compile: needs a C compiler") and proc.stderr.count("\n") == 1
    assert not out.exists() or not any(out.iterdir())
