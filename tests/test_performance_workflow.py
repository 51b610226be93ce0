"""The performance studies' rules (generated from their declarations) and the SLURM profile, by dry
runs (nothing is executed).

* the whole workflow dry-runs with the shipped SLURM profile (no cluster needed for -n);
* the declared studies' rules, included into a minimal Snakefile, dry-run with the profile, every
  job asks for mem_mb and runtime, and the figure rules are localrules (on the submitting node);
* the timing studies take every core, record a benchmark, and run with the thread counts their
  declarations set (``resources: threads_env``): one thread for the work-precision CPU times, numba's
  threads for the benchmark's colour-group sweep.
"""

import re
import shutil

import pytest
import yaml

from dustysph.paths import ROOT

PROFILE = ROOT / "workflow" / "profiles" / "slurm"
SNAKEMAKE = shutil.which("snakemake")
pytestmark = pytest.mark.skipif(SNAKEMAKE is None, reason="snakemake is not installed")
PERFORMANCE = ("work_precision", "work_precision_wave", "stability", "stability_courant", "sweeps", "performance",
               "economy")


@pytest.fixture
def dry_run(project_snakemake):
    return lambda *args: project_snakemake("-n", "--nolock", *args)


def test_slurm_profile_is_the_slurm_executor():
    cfg = yaml.safe_load((PROFILE / "config.yaml").read_text())
    assert cfg["executor"] == "slurm"
    assert {"mem_mb", "runtime"} <= set(cfg["default-resources"])


def test_the_workflow_dry_runs_with_the_slurm_profile(dry_run):
    pytest.importorskip("snakemake_executor_plugin_slurm")
    res = dry_run("--profile", str(PROFILE.relative_to(ROOT)))
    assert res.returncode == 0, res.stderr[-2000:]


def test_performance_rules_dry_run_with_resources_and_local_figures(dry_run, tmp_path):
    pytest.importorskip("snakemake_executor_plugin_slurm")
    snakefile = tmp_path / "Snakefile"
    configs = f'configfile: "{ROOT / "config" / "config.yaml"}"\n'  # the workflow's one config file
    snakefile.write_text(
        configs + "".join(f'include: "{ROOT / "workflow" / "rules" / name}.smk"\n'
                          for name in ("config", "common", "studies"))
        + "\nrule all:\n    default_target: True\n    input: REPORT_INPUTS\n")
    res = dry_run("-s", str(snakefile), "--directory", str(ROOT), "--forceall",
                  "--profile", str(PROFILE.relative_to(ROOT)))
    assert res.returncode == 0, res.stderr[-2000:]
    jobs = re.findall(r"^(local)?rule ((?:study|figures|robustness)_\w+):\n(.*?)(?=\n\n|\n\[|\Z)", res.stdout,
                      flags=re.S | re.M)
    names = {name for _, name, _ in jobs}
    assert {f"study_{s}" for s in PERFORMANCE} <= names
    assert {"figures_work_precision", "figures_work_precision_wave", "figures_stability", "figures_sweeps",
            "figures_performance", "robustness_stability", "robustness_sweeps"} <= names
    for _, name, body in jobs:
        assert "mem_mb=" in body and "runtime=" in body, name
    # the cheap figure rules run on the submitting node: studies.smk makes each a localrule (the dry run
    # does not say which jobs are local)
    smk = (ROOT / "workflow" / "rules" / "studies.smk").read_text()
    assert re.search(r'^    if _decl\["figures"\]:\n(?:        #.*\n)*        workflow\.localrules\(f"figures_\{_name\}"\)$',
                     smk, flags=re.M)


TIMING_RULES = {"study_performance": "results/metrics/performance.json",
                "study_work_precision": "results/metrics/work_precision.json"}
# The old rules' shell lines: the work-precision CPU times single-threaded, the benchmark's numba threads
# (its colour-group sweep) and OpenMP on every core, OpenBLAS on one.
THREADS_ENV = {"study_performance": "OMP_NUM_THREADS={n} OPENBLAS_NUM_THREADS=1 NUMBA_NUM_THREADS={n}",
               "study_work_precision": "OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 NUMBA_NUM_THREADS=1"}


@pytest.mark.parametrize("cores", [1, 2])
def test_timing_rules_take_every_core_and_record_a_benchmark(dry_run, cores):
    # threads = workflow.cores: Snakemake runs nothing beside them, so their published timings are clean
    res = dry_run("--cores", str(cores), "--forceall", "--printshellcmds", *TIMING_RULES.values())
    assert res.returncode == 0, res.stderr[-2000:]
    for name in TIMING_RULES:
        body = re.search(rf"^rule {name}:\n(.*?)(?=\n\n|\n\[|\Z)", res.stdout, flags=re.S | re.M).group(1)
        assert f"benchmark: results/benchmarks/{name}.tsv" in body, body
        threads = re.search(r"^\s+threads: (\d+)$", body, flags=re.M)
        assert (int(threads.group(1)) if threads else 1) == cores, body  # (Snakemake does not print 1)
        study = name.removeprefix("study_")
        shell = THREADS_ENV[name].format(n=cores) + f" python -m dustysph.studies measure --declaration " \
                                                    f"workflow/studies/{study}.yaml"
        assert shell in res.stdout, res.stdout[-3000:]


def test_a_bad_value_in_a_studys_config_case_fails_the_dry_run_with_one_line(dry_run):
    # the cases the computations load (here the infinite-drag lattice) are validated when the Snakefile is parsed
    r = dry_run("--config", "sweeps={set: {gas.n: big}}")
    assert r.returncode == 2
    errors = [line for line in (r.stdout + r.stderr).splitlines() if "error" in line.lower()]
    assert errors == ["error: config study sweeps.config: cases/two_streams.yaml: gas.n: must be of type integer, "
                      "got 'big'"], errors
    assert "Traceback" not in r.stderr
