"""No wrong or stale verdict with exit 0 (issue 18, items 4 and 6): each finding of the reliability probe,
checked where it was found.

* a user's run folder cannot become a verdict: the studies make their runs in process and read no
  run folder (the workflow has none);
* every file a study reads is an input of its rule: the audit hook's record of every file a step opened
  (its sidecar's ``sources``, ``dustysph.records``) against the rule's inputs;
* a --config value keeps every digit in the labels of its runs and the names of its metrics;
* --config is read as YAML 1.2 and bounded in size;
* summary.json does not depend on how the case path was typed;
* a deleted result is made again: ``snakemake -n`` plans its step (it said "Nothing to be done");
* a moved project has nothing to do (item 6): a copy of the finished tree elsewhere plans nothing.

The last two, and the sidecars of every step, need the workflow's results (as in .ci/run, after the
workflow); they are skipped on a bare checkout.  (The claims and the built report in the chain:
tests/test_chain.py.)
"""

from __future__ import annotations

import base64
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from snakemake_session import Session

from dustysph import chain, records, runner
from dustysph import workflow as wf
from dustysph.config import load_case
from dustysph.studies import declaration, engine, two_streams

ROOT = Path(__file__).resolve().parents[1]
STUDIES = ROOT / "workflow" / "studies"
RESULTS = ROOT / "results"
METADATA = ROOT / ".snakemake" / "metadata"  # Snakemake's record of each output's job: its rule, its inputs
CHECKED = Path(wf.CHECKED).name  # the case check's record, beside it (read here before a test redirects it)
needs_snakemake = pytest.mark.skipif(shutil.which("snakemake") is None, reason="snakemake not installed")
needs_results = pytest.mark.skipif(not (RESULTS / "claims.csv").is_file() or not (ROOT / "report" / "dustysph.html").is_file()
                                   or not METADATA.is_dir(), reason="the workflow has not run here")


def in_project(cwd: Path) -> Session:
    """snakemake in a project, with its own package (wherever it is), its command lines in one interpreter
    (tests/snakemake_session.py)."""
    return Session(cwd, env={**os.environ, "PYTHONPATH": str(cwd / "src")})


def snakemake(run, *args, timeout=120):
    """``run("--nolock", *args)``: --nolock: dry runs and --report only, and the suite's workers may run them
    in one folder at once (pytest-xdist)."""
    return run("--nolock", *args, timeout=timeout)


def error_lines(r) -> list[str]:
    return [line for line in (r.stdout + r.stderr).splitlines() if "error" in line.lower()]


def measure(name: str, out: Path) -> dict:
    """A study's measure step, as its rule runs it (in the project, a process of its own); its sidecar."""
    r = subprocess.run([sys.executable, "-m", "dustysph.studies", "measure", "--declaration",
                        f"workflow/studies/{name}.yaml", "--out", str(out)], cwd=ROOT, capture_output=True, text=True,
                       timeout=120, check=False)
    assert r.returncode == 0, r.stderr[-2000:]
    return json.loads((out / "digests" / f"study_{name}.json").read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def kernels_measured(tmp_path_factory):
    """The two streams with both kernels (a study of 4 runs of 15 steps) measured into a results folder
    that holds, where the workflow used to keep the run of its label stream_paper, a user's run of the
    same case at K = 1 (as `dustysph run ... --out results/runs/two_streams/<variant> --set drag.K=1`)."""
    out = tmp_path_factory.mktemp("kernels") / "results"
    decl = declaration.load(STUDIES / "two_streams_kernels.yaml")
    planted = out / "runs" / "two_streams" / ",".join(f"{k}={v}" for k, v in sorted(decl["runs"]["stream_paper"].items()))
    case = load_case(ROOT / decl["case"], [f"{k}={v}" for k, v in decl["runs"]["stream_paper"].items()] + ["drag.K=1"])
    runner.write_outputs(planted, case, *runner.simulate(case, progress=False))
    return out, decl, measure("two_streams_kernels", out)


# -- a run folder is never read -----------------------------------------------------------------------------

def test_a_user_run_in_a_run_folder_is_never_read(kernels_measured):
    """The audit hook records every file the step opened: none under results/runs (the planted K = 1 run),
    nothing of the results folder at all (this study reads no other study), and the chain reads no run."""
    out, _, sidecar = kernels_measured
    assert sidecar["inputs"] == {}
    assert not [f for f in sidecar["sources"] if "runs/" in f]
    found = chain.verify(out, steps=["study_two_streams_kernels"])
    assert found["runs"] == {}
    # the run it measured is its own, at the declaration's K = 10 (the planted one is at K = 1)
    table = (out / "tables" / "two_streams_kernels_runs.csv").read_text(encoding="utf-8")
    assert table.splitlines()[1].startswith("stream_paper,paper,")


@needs_results
def test_no_step_of_the_workflow_read_a_run_folder():
    found = chain.verify(RESULTS, steps=chain.expected_steps(claims=True, report=True))
    assert found["runs"] == {}  # the runs a step recorded reading: none
    for doc in found["studies"].values():
        assert not [f for f in list(doc.get("inputs", {})) + list(doc.get("sources", {})) if f.startswith(("runs/", "results/runs/"))]


# -- every file a study reads is an input of its rule ---------------------------------------------------------

def test_a_studys_sources_are_inputs_of_its_rule(kernels_measured):
    """What the audit hook saw the step open, against what its rule lists (workflow.study_inputs, its
    declaration and its code)."""
    _, decl, sidecar = kernels_measured
    rule_inputs = set(wf.study_inputs(decl, wf.declarations())) | {decl["path"]} | set(wf.measure_code(decl))
    assert set(sidecar["sources"]) == {"cases/two_streams.yaml", "workflow/studies/two_streams_kernels.yaml"}
    assert set(sidecar["sources"]) <= rule_inputs and set(sidecar["code"]) <= rule_inputs


def test_every_case_a_studys_config_names_is_an_input_of_its_rules():
    """A study that loads cases beside its runs' (a config's {case: ..., set: ...}) names them in ``cases:``:
    the remedies study loads cases/waves.yaml, dustybox.yaml and two_streams.yaml (changing K in waves.yaml
    left results/metrics/remedies.json as it was)."""
    declared = wf.declarations()
    for name, decl in declared.items():
        named = {case for case, _, _ in wf.config_cases(decl["config"], name)}
        assert named <= set(wf.study_inputs(decl, declared)), name
        if "robustness" in decl:
            assert named <= set(wf.study_inputs(decl, declared, robustness=True)), name
    assert {"cases/waves.yaml", "cases/dustybox.yaml", "cases/two_streams.yaml"} <= \
        set(wf.study_inputs(declared["remedies"], declared))


def _metadata() -> dict[str, dict]:
    """{output file: Snakemake's record of the job that wrote it} (.snakemake/metadata, names base64)."""
    records_ = {}
    for f in METADATA.iterdir():
        try:
            records_[base64.b64decode(f.name).decode()] = json.loads(f.read_text(encoding="utf-8"))
        except (ValueError, UnicodeDecodeError):
            continue
    return records_


@needs_results
def test_every_file_each_step_read_is_an_input_of_its_job():
    """For every sidecar: the files its step opened (sources) and the results it read (inputs) are inputs of
    the job that wrote it, as Snakemake recorded that job (so an edit of any of them replans it)."""
    jobs = _metadata()
    for step in chain.expected_steps(claims=True, report=True):
        doc = json.loads((RESULTS / "digests" / f"{step}.json").read_text(encoding="utf-8"))
        job = jobs.get(f"results/digests/{step}.json")
        assert job is not None, f"{step}: no Snakemake record of the job that sealed it"
        assert "sources" in doc, f"{step}: its sidecar records no sources"
        read = set(doc["sources"]) | {os.path.normpath(f"results/{f}") for f in doc.get("inputs", {})}
        missing = sorted(read - set(job["input"]))
        assert not missing, f"rule {job['rule']} read {missing} without them among its inputs"
    remedies = json.loads((RESULTS / "digests" / "study_remedies.json").read_text(encoding="utf-8"))
    assert {"cases/waves.yaml", "cases/dustybox.yaml", "cases/two_streams.yaml"} <= set(remedies["sources"])


# -- --config values keep every digit ------------------------------------------------------------------

TYPED = [1234.5678, 100.00001, 100.00002]  # 6 significant digits made 1234.57, and 100 of both others


def test_config_values_keep_every_digit_in_run_labels():
    decl = declaration.load(STUDIES / "two_streams.yaml", config={"K": [10, 1000, *TYPED]})
    for K, tag in zip(TYPED, ("K1234p5678", "K100p00001", "K100p00002")):
        for scheme in ("backward_euler", "two_stage", "exact"):
            assert decl["runs"][f"{tag}_{scheme}"]["drag.K"] == K  # its own run, at the value typed
    assert len(decl["runs"]) == len(set(decl["runs"])) == 5 * 5 + 1  # 3 schemes + 2 counterfactual a K, explicit


@pytest.mark.parametrize("study, config, reference", [
    ("two_streams", {"K": [10, 1000, *TYPED]}, "K10"),
    ("remedies", {"damping": {"K": [1, 30, 100, *TYPED]}}, "k100"),
    ("stability_courant", {"K": [1, 100, *TYPED]}, "K100"),
])
def test_config_values_keep_every_digit_in_metric_names(study, config, reference):
    """Each value has its own metrics, as many as a default K's, named by its every digit (under 6 digits
    100.00001 and 100.00002 were one name, the second K's numbers overwriting the first's)."""
    names = engine.metric_names(declaration.load(STUDIES / f"{study}.yaml", config=config))
    prefix = reference.rstrip("0123456789")

    def count(tag):
        return sum(tag in name.split("_") for name in names)

    assert count(reference) > 0
    for value in TYPED:
        assert count(prefix + declaration.slug(value)) == count(reference), value


def test_the_two_streams_table_has_one_row_per_typed_value_carrying_it(tmp_path):
    Ks = [10, 1000, *TYPED]
    decl = declaration.load(STUDIES / "two_streams.yaml", config={"K": Ks})
    metrics = {name: float(i) for i, name in enumerate(sorted(engine.metric_names(decl)))}
    records.write_csv(tmp_path / "t.csv", two_streams.table(metrics, Ks))
    rows = (tmp_path / "t.csv").read_text(encoding="utf-8").splitlines()[1:]
    assert [r.split(",")[0] for r in rows] == ["10", "1000", "1234.5678", "100.00001", "100.00002"]
    assert len({r.split(",", 1)[1] for r in rows}) == len(rows)  # each row its own K's numbers


@pytest.mark.parametrize("value", [1234.5678, 100.00001, 100.00002, 0.1 + 0.2, 1e-05, 3.0e300, 10.0, 7])
def test_a_label_reads_back_as_the_value(value):
    assert float(declaration.value_text(value)) == value
    assert declaration.slug(value) == declaration.value_text(value).replace("+", "").replace(".", "p").replace("-", "m")
    assert declaration.slug(100.00001) != declaration.slug(100.00002)


# -- --config: YAML 1.2, bounded --------------------------------------------------------------------------

def test_config_strings_are_read_as_yaml_1_2():
    """Snakemake hands --config values over as text; each is read as a YAML 1.2 scalar."""
    typed = wf.typed({"two_streams": {"K": ["10", "1000", "1234.5678", "1e3", "0o10"]}, "studies": {"large": "false"}})
    assert typed == {"two_streams": {"K": [10, 1000, 1234.5678, 1000.0, 8]}, "studies": {"large": False}}
    assert [type(v) for v in typed["two_streams"]["K"]] == [int, int, float, float, int]
    assert wf.typed({"waves": {"h_factors": ["1:30", "on"]}}) == {"waves": {"h_factors": ["1:30", "on"]}}  # text
    with pytest.raises(wf.ConfigValueError, match=r"^config two_streams\.K\[2\]: .*leading zero.*YAML 1\.1 reads it "
                                                  r"as octal 8"):
        wf.typed({"two_streams": {"K": ["10", "1000", "010"]}})


def test_config_size_is_bounded():
    at_most = {"two_streams": {"K": list(range(1, wf.MAX_CONFIG_LIST + 1))}}
    assert wf.config_size_problem(at_most) == ""
    one_more = {"two_streams": {"K": list(range(1, wf.MAX_CONFIG_LIST + 2))}}
    assert wf.config_size_problem(one_more) == (f"config two_streams.K: a list of {wf.MAX_CONFIG_LIST + 1} values; "
                                                f"at most {wf.MAX_CONFIG_LIST}")
    many = {f"s{i}": {"K": list(range(wf.MAX_CONFIG_LIST))} for i in range(wf.MAX_CONFIG_SCALARS // wf.MAX_CONFIG_LIST + 1)}
    assert wf.config_size_problem(many) == f"config: more than {wf.MAX_CONFIG_SCALARS} values in all"


@needs_snakemake
@pytest.mark.parametrize("config, error", [
    ("two_streams={K: [10, 1000, 010]}",
     ("error: config two_streams.K[2]: the integer '010' has a leading zero: YAML 1.1 reads it as octal 8, YAML 1.2 "
      "as 10; write 10 (or 0o10 for octal) (line 1)")),
    ("two_streams={K: [" + ", ".join(str(k) for k in range(1, 2003)) + "]}",
     "error: config two_streams.K: a list of 2002 values; at most 64"),
], ids=["octal_010", "2002_values"])
def test_the_dry_run_refuses_a_yaml_1_1_number_and_a_config_too_large(project_snakemake, config, error):
    """Refused when the Snakefile is parsed, in one line (a K = 8 run was planned; 2,002 values planned for
    over 10 minutes)."""
    r = snakemake(project_snakemake, "-n", "--config", config, timeout=60)
    assert r.returncode == 2 and error_lines(r) == [error] and "Traceback" not in r.stderr


# -- summary.json does not depend on how the case path was typed ------------------------------------------------

def test_summary_json_is_the_same_however_the_case_path_was_typed(tmp_path, cli_main, monkeypatch):
    """Relative, ./, absolute, through ..: the same bytes, naming the case relative to the project; a case
    outside it by its file name, from any folder. No absolute path in it (it held the path as typed)."""
    def summary(typed, where):
        monkeypatch.chdir(where)
        out = tmp_path / f"run{len(list(tmp_path.glob('run*')))}"
        rc, _, err = cli_main(["run", typed, "--out", str(out), "--no-progress", "--set", "time.steps=3"])
        assert rc == 0, err
        return (out / "summary.json").read_bytes()

    inside = {summary(typed, ROOT) for typed in ("cases/two_streams.yaml", "./cases/two_streams.yaml",
                                                 str(ROOT / "cases" / "two_streams.yaml"), "src/../cases/two_streams.yaml")}
    inside.add(summary("../cases/two_streams.yaml", ROOT / "src"))
    assert len(inside) == 1
    text = inside.pop().decode("utf-8")
    assert json.loads(text)["source"] == "cases/two_streams.yaml"
    mine = tmp_path / "mine" / "two.yaml"
    mine.parent.mkdir()
    shutil.copy(ROOT / "cases" / "two_streams.yaml", mine)
    outside = {summary("two.yaml", mine.parent), summary(str(mine), ROOT), summary("mine/two.yaml", tmp_path)}
    assert len(outside) == 1
    other = outside.pop().decode("utf-8")
    assert json.loads(other)["source"] == "two.yaml"
    for doc in (text, other):
        assert str(tmp_path) not in doc and str(ROOT) not in doc and '"/' not in doc  # no absolute path


# -- a deleted result is made again; a moved project has nothing to do ---------------------------------------

def planned(r) -> dict[str, int]:
    """{rule: jobs} a dry run plans ({} for "Nothing to be done")."""
    assert r.returncode == 0, r.stderr[-2000:]
    text = r.stdout + r.stderr
    if "Nothing to be done" in text:
        return {}
    lines = text[text.index("Job stats:"):].splitlines()[3:]
    jobs = {}
    for line in lines:
        name, _, count = line.rpartition(" ")
        if name.strip() == "total" or not count.isdigit():
            break
        jobs[name.strip()] = int(count)
    return jobs


@pytest.fixture(scope="module")
def moved(tmp_path_factory):
    """The finished project copied to another folder (`cp -a`: contents and times) with its results,
    reports, Snakemake's records and the case check's (``workflow.CHECKED``: its digest names the files
    relative to the project, so it holds there too), without the repository's history, caches and locks;
    what `snakemake -n` plans there, and the Snakemake session there."""
    copy = tmp_path_factory.mktemp("elsewhere") / "dustysph"
    skip = {".git", ".hypothesis", ".pytest_cache", ".benchmarks", "__pycache__", ".ruff_cache"}
    kept = {"metadata", CHECKED}
    shutil.copytree(ROOT, copy, symlinks=True, ignore=lambda d, names: [
        n for n in names if n in skip or (Path(d) == ROOT / ".snakemake" and n not in kept)])
    there = in_project(copy)
    try:
        yield copy, planned(snakemake(there.run, "-n")), there.run
    finally:
        there.close()


@needs_results
@needs_snakemake
def test_a_moved_project_has_nothing_to_do(moved, project_snakemake):
    """Nothing in the rules' inputs, params or code depends on where the project is (a copy of a
    finished tree planned the whole workflow: "Rules with provenance triggered jobs")."""
    copy, jobs, _ = moved
    if jobs and planned(snakemake(project_snakemake, "-n")) == jobs:
        pytest.skip("the workflow here is not up to date (it plans the same jobs): run it first")
    assert jobs == {}
    verified = subprocess.run([sys.executable, "-m", "dustysph.chain", "verify", "results"], cwd=copy, capture_output=True,
                              text=True, timeout=120, check=False, env={**os.environ, "PYTHONPATH": str(copy / "src")})
    assert verified.returncode == 0, verified.stderr  # its sidecars name the project's files relative to it


@needs_results
@needs_snakemake
def test_a_deleted_result_is_made_again(moved):
    """A metrics file (or a step's seal) deleted is a missing output Snakemake makes again, and what rests on
    it after it: it said "Nothing to be done" while the chain named the file missing."""
    copy, jobs, there = moved
    if jobs:
        pytest.skip("the workflow here is not up to date: run it first")
    deleted = {"results/metrics/remedies.json": "study_remedies",
               "results/digests/figures_two_streams.json": "figures_two_streams"}
    for path in deleted:
        (copy / path).rename(copy / f"{path}.away")
    try:
        again = planned(snakemake(there, "-n"))
    finally:
        for path in deleted:
            (copy / f"{path}.away").rename(copy / path)
    for step in [*deleted.values(), "claims", "report"]:
        assert again.get(step) == 1, (step, again)


@needs_results
@needs_snakemake
def test_snakemake_report_refuses_a_truncated_figure(moved):
    """A figure cut in half, its step's seal made to match: `snakemake --report` exits 2 naming it, and
    writes no report (it embedded the truncated SVG and exited 0). (That the chain refuses the figure
    itself, whatever the seals say: tests/test_chain.py.)"""
    copy, _, there = moved
    sidecar = copy / "results" / "digests" / "figures_two_streams.json"
    doc = json.loads(sidecar.read_text(encoding="utf-8"))
    rel = next(f for f in sorted(doc["outputs"]) if f.endswith(".svg"))
    svg = copy / "results" / rel
    kept = {p: (p.read_bytes(), p.stat()) for p in (svg, sidecar)}
    try:
        cut = kept[svg][0][: len(kept[svg][0]) // 2]
        svg.write_bytes(cut)
        sidecar.write_text(json.dumps({**doc, "outputs": {**doc["outputs"], rel: chain.sha256_bytes(cut)}}),
                           encoding="utf-8")
        r = snakemake(there, "--report", str(copy / "embedded.html"))
    finally:
        for p, (data, st) in kept.items():  # as it was, times too (the other tests plan from them)
            p.write_bytes(data)
            os.utime(p, ns=(st.st_atime_ns, st.st_mtime_ns))
    assert r.returncode == 2, (r.stdout + r.stderr)[-2000:]
    errors = [line for line in (r.stdout + r.stderr).splitlines() if line.startswith("error:")]
    assert len(errors) == 1 and f"results/{rel}: " in errors[0], errors  # (its seal, or what the report read)
    assert not (copy / "embedded.html").exists()
