"""Atomic outputs, interrupted runs and workflows, determinism, provenance.

* every output is written to a temporary file and renamed into place, and
  summary.json - written last, carrying the SHA-256 of its particles.csv -
  marks a finished run (``runner.finished``);
* a ``dustysph run`` and a ``snakemake`` workflow killed with SIGKILL midway
  leave nothing that looks finished, and the rerun completes with outputs
  byte-identical to those of an uninterrupted run;
* rerunning a case gives byte-identical particles.csv and summary.json (so
  identical figures of merit);
* every summary.json records the git commit, the versions, the resolved case
  and its hash.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest

from dustysph import cli, drag, io, runner
from dustysph.case import case_hash
from dustysph.config import load_case
from dustysph.paths import CASES, ROOT

# A run long enough to be killed in the middle (about a second of stepping),
# with few output frames so that writing is quick.  The paths are those the
# tiny workflow's rule (RUN_RULE) writes, so one reference serves the CLI and
# the workflow test.
# About 1.2 s of stepping on this machine (3000 steps were 0.3 s after issue 13, too short to be
# killed reliably 0.3 s in: the test then raced the run's end).  Without numba the pair sweep is
# the Python loop, about 60 times slower: 240 steps take as long.
LONG_STEPS = 12000 if drag.HAVE_NUMBA else 240
LONG = {"output.every": LONG_STEPS // 3, "time.steps": LONG_STEPS}
LONG_VARIANT = ",".join(f"{k}={v}" for k, v in sorted(LONG.items()))
LONG_OUT = f"results/runs/long/{LONG_VARIANT}"
# A variant that diverges at step 1 (explicit drag at K dt = 3, see test_hardening_divergence).
DIVERGING = "drag.K=1000,drag.scheme=explicit,time.steps=4"


# The rule of a workflow that runs `dustysph run` jobs, as a user's Snakefile would: one run per
# case and variant (the --set overrides, spelt as the directory name), a diverged run (exit 3) kept
# as data.  The suite's own workflow has no such rule since its studies became declarations run in
# process (dustysph.studies.engine); this is the CLI's contract under a workflow manager.
RUN_RULE = """
from dustysph import paths
from dustysph.paths import set_args

rule run_case:
    input:
        case="cases/{case}.yaml",
    output:
        particles=str(paths.run_dir("{case}", "{variant}") / "particles.csv"),
        summary=str(paths.run_dir("{case}", "{variant}") / "summary.json"),
    params:
        sets=lambda wc: set_args(wc.variant),
        out=lambda wc: str(paths.run_dir(wc.case, wc.variant)),
    shell:
        "dustysph run {input.case} --out {params.out} {params.sets} --no-progress || [ $? -eq 3 ]"
"""


def project_with_cases(directory: Path) -> Path:
    (directory / "cases").mkdir(parents=True)
    text = (CASES / "two_streams.yaml").read_text() + "\n# hardening test: a long run\n"
    (directory / "cases" / "long.yaml").write_text(text)
    shutil.copy(CASES / "two_streams.yaml", directory / "cases" / "two_streams.yaml")
    return directory


def long_argv(out=LONG_OUT):
    argv = ["run", "cases/long.yaml", "--out", out, "--no-progress"]
    for k, v in sorted(LONG.items()):
        argv += ["--set", f"{k}={v}"]
    return argv


def outputs(out: Path) -> dict:
    return {name: (out / name).read_bytes() for name in runner.OUTPUTS}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The uninterrupted run of the long case (in this interpreter), as bytes."""
    proj = project_with_cases(tmp_path_factory.mktemp("reference"))
    cwd = os.getcwd()
    os.chdir(proj)
    try:
        assert cli.main(long_argv()) == 0
    finally:
        os.chdir(cwd)
    return outputs(proj / LONG_OUT)


def kill_tree(proc: subprocess.Popen) -> None:
    """SIGKILL a process we started and everything it started."""
    parent = psutil.Process(proc.pid)
    family = parent.children(recursive=True) + [parent]
    for p in family:
        try:
            p.send_signal(signal.SIGKILL)
        except psutil.NoSuchProcess:
            pass
    proc.wait(timeout=30)
    psutil.wait_procs(family, timeout=30)


def wait_for_child_running(proc: subprocess.Popen, name: str, seconds: float, timeout=60.0) -> None:
    """Wait until a descendant whose command line mentions ``name`` has run for ``seconds``."""
    t_end = time.monotonic() + timeout
    while time.monotonic() < t_end:
        assert proc.poll() is None, "the process finished before it could be killed"
        for p in psutil.Process(proc.pid).children(recursive=True) + [psutil.Process(proc.pid)]:
            try:
                if name in " ".join(p.cmdline()) and time.time() - p.create_time() >= seconds:
                    return
            except psutil.NoSuchProcess:
                pass
        time.sleep(0.02)
    raise AssertionError(f"no {name} process ran for {seconds} s")


def assert_nothing_looks_finished(out: Path) -> None:
    assert not runner.finished(out)
    assert not (out / "summary.json").exists()
    for leftover in (out.iterdir() if out.is_dir() else []):
        assert leftover.name == "particles.csv" or leftover.name.endswith(".tmp"), leftover


# -- atomic writes ---------------------------------------------------------------------------


def test_atomic_write_replaces_or_keeps(tmp_path, monkeypatch):
    path = tmp_path / "f.txt"
    io.atomic_write_text(path, "old\n")
    assert path.read_text() == "old\n"
    assert oct(path.stat().st_mode & 0o777) == oct(0o666 & ~io._umask())  # not mkstemp's 0600

    def crash(*args, **kwargs):  # a crash after the data is written, before the rename
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "replace", crash)
    with pytest.raises(KeyboardInterrupt):
        io.atomic_write_text(path, "new and longer\n")
    assert path.read_text() == "old\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f.txt"]  # the temporary file is gone too


def test_atomic_write_under_sigkill(tmp_path):
    """Kill a writer of 64 MB while its temporary file exists: the target is still the old file."""
    path = tmp_path / "big.bin"
    path.write_bytes(b"old")
    code = ("import sys; from dustysph.io import atomic_write_bytes; "
            f"atomic_write_bytes({str(path)!r}, b'x' * (64 << 20)); print('done')")
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE)
    t_end = time.monotonic() + 60
    while not list(tmp_path.glob(".big.bin.*.tmp")) and proc.poll() is None and time.monotonic() < t_end:
        time.sleep(0.001)
    caught_mid_write = proc.poll() is None
    kill_tree(proc)
    data = path.read_bytes()
    assert data in (b"old", b"x" * (64 << 20))  # never a partial file
    if caught_mid_write and list(tmp_path.glob(".big.bin.*.tmp")):
        assert data == b"old"


def test_an_interrupted_rewrite_never_pairs_an_old_summary_with_new_particles(tmp_path, monkeypatch):
    """A crash between particles.csv and summary.json, over a finished earlier run."""
    out = tmp_path / "out"
    case_a = load_case(CASES / "two_streams.yaml", {"time.steps": 3})
    setup, result = runner.simulate(case_a, progress=False)
    runner.write_outputs(out, case_a, setup, result)
    assert runner.finished(out)

    case_b = load_case(CASES / "two_streams.yaml", {"time.steps": 4})
    setup, result = runner.simulate(case_b, progress=False)
    real = io.OutputDir.write_bytes

    def crash_on_summary(self, name, data):
        if name == "summary.json":
            raise KeyboardInterrupt
        real(self, name, data)

    monkeypatch.setattr(io.OutputDir, "write_bytes", crash_on_summary)
    with pytest.raises(KeyboardInterrupt):
        runner.write_outputs(out, case_b, setup, result)
    assert_nothing_looks_finished(out)


def test_finished_checks_the_particles_hash(tmp_path):
    case = load_case(CASES / "single_dust.yaml", {"time.steps": 2})
    setup, result = runner.simulate(case, progress=False)
    summ = runner.write_outputs(tmp_path, case, setup, result)
    assert runner.finished(tmp_path)
    assert summ["particles_sha256"] == hashlib.sha256((tmp_path / "particles.csv").read_bytes()).hexdigest()
    with open(tmp_path / "particles.csv", "ab") as fh:
        fh.write(b"0,0,gas,99,1,1,1,1,1\n")
    assert not runner.finished(tmp_path)


# -- killing a run and a workflow midway --------------------------------------------------------


def test_kill_a_run_midway_then_rerun(tmp_path, reference):
    proj = project_with_cases(tmp_path / "proj")
    out = proj / LONG_OUT
    # The directory already holds a finished run of other values, which must not survive as "finished".
    cwd = os.getcwd()
    os.chdir(proj)
    try:
        assert cli.main(long_argv()[:-4] + ["--set", "time.steps=2"]) == 0
    finally:
        os.chdir(cwd)
    assert runner.finished(out)

    cmd = [sys.executable, "-m", "dustysph", *long_argv()]
    proc = subprocess.Popen(cmd, cwd=proj, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    t_end = time.monotonic() + 60
    while (out / "summary.json").exists() and time.monotonic() < t_end:  # the run has validated and started
        assert proc.poll() is None
        time.sleep(0.005)
    time.sleep(0.2)  # well inside the stepping (about a second)
    assert proc.poll() is None, "the run finished before it could be killed"
    kill_tree(proc)
    assert proc.returncode == -signal.SIGKILL
    assert_nothing_looks_finished(out)

    rerun = subprocess.run(cmd, cwd=proj, capture_output=True, text=True, timeout=120)
    assert rerun.returncode == 0, rerun.stderr
    assert runner.finished(out)
    assert outputs(out) == reference
    assert sorted(p.name for p in out.iterdir()) == ["particles.csv", "summary.json"]  # no temporaries left


@pytest.mark.skipif(shutil.which("snakemake") is None, reason="needs snakemake")
def test_kill_a_workflow_midway_then_rerun(tmp_path, reference):
    """A tiny workflow: a rule of `dustysph run` jobs (RUN_RULE) asked for the long run and for a
    diverging variant.  SIGKILL snakemake and its job during the long run, rerun, compare with the
    uninterrupted run; the diverged run (exit 3) is kept as data."""
    proj = project_with_cases(tmp_path / "wf")
    targets = [f"{LONG_OUT}/summary.json", f"results/runs/two_streams/{DIVERGING}/summary.json"]
    (proj / "Snakefile").write_text(f"rule all:\n    input: {targets!r}\n" + RUN_RULE)
    snakemake = [sys.executable, "-m", "snakemake", "--quiet"]
    proc = subprocess.Popen(snakemake + ["--cores", "1"], cwd=proj, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    wait_for_child_running(proc, "cases/long.yaml", 0.9)
    kill_tree(proc)
    out = proj / LONG_OUT
    assert_nothing_looks_finished(out)

    # After a SIGKILL snakemake keeps a stale lock and marks the job's outputs incomplete.  The
    # way back: `snakemake --unlock`, then rerun with --rerun-incomplete; here (one invocation
    # less) --nolock, which is safe because we know no other snakemake runs in this directory.
    rerun = subprocess.run(snakemake + ["--cores", "2", "--rerun-incomplete", "--nolock"], cwd=proj,
                           capture_output=True, text=True, timeout=180)
    assert rerun.returncode == 0, rerun.stderr[-3000:]
    assert runner.finished(out)
    assert outputs(out) == reference

    diverged = json.loads((proj / targets[1]).read_text())
    assert diverged["diverged"] is True and diverged["diverged_step"] == 1
    assert runner.finished((proj / targets[1]).parent)


# -- determinism and provenance -------------------------------------------------------------------


@pytest.mark.parametrize("case_name,sets", [
    ("single_dust", {}),
    ("two_streams", {"drag.order": "random", "drag.seed": 12345, "drag.scheme": "two_stage"}),
])
def test_rerunning_gives_the_same_bytes(case_name, sets, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    shutil.copy(CASES / f"{case_name}.yaml", tmp_path / "case.yaml")
    argv = ["run", "case.yaml", "--no-progress"] + [a for k, v in sets.items() for a in ("--set", f"{k}={v}")]
    assert cli.main(argv + ["--out", "first"]) == 0
    assert cli.main(argv + ["--out", "second"]) == 0
    first, second = outputs(tmp_path / "first"), outputs(tmp_path / "second")
    assert first == second
    fom = json.loads(first["summary.json"])["figures_of_merit"]
    assert fom and fom == json.loads(second["summary.json"])["figures_of_merit"]


def test_summary_records_provenance(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    shutil.copy(CASES / "two_streams.yaml", tmp_path / "case.yaml")
    assert cli.main(["run", "case.yaml", "--out", "a", "--no-progress", "--set", "time.steps=2"]) == 0
    assert cli.main(["run", "case.yaml", "--out", "b", "--no-progress", "--set", "time.steps=3"]) == 0
    a = json.loads((tmp_path / "a" / "summary.json").read_text())
    b = json.loads((tmp_path / "b" / "summary.json").read_text())

    # the resolved case: every key with its default filled in, the --set applied
    resolved = load_case("case.yaml", ["time.steps=2"]).doc
    assert a["case"] == resolved
    assert a["case"]["time"]["steps"] == 2 and a["case"]["run"]["runaway_factor"] == 100.0
    assert a["case_hash"] == case_hash(resolved) != b["case_hash"]
    assert a["particles_sha256"] == hashlib.sha256((tmp_path / "a" / "particles.csv").read_bytes()).hexdigest()

    prov = a["provenance"]
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    if head:
        assert prov["git_commit"] in (head, head + "-dirty")
    import importlib.metadata

    import numpy
    import scipy

    import dustysph

    assert prov["numpy"] == numpy.__version__ and prov["scipy"] == scipy.__version__
    assert prov["dustysph"] == dustysph.__version__
    assert prov["python"] == ".".join(map(str, sys.version_info[:3]))
    assert prov["jsonschema"] == importlib.metadata.version("jsonschema")
    assert prov["pyyaml"] == importlib.metadata.version("PyYAML")
    for key in ("numba", "platform"):
        assert key in prov
    assert "wall_time_s" not in a  # nothing that differs between identical runs
