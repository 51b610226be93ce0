"""The performance rules and the SLURM profile, by dry runs (nothing is executed).

* the whole workflow dry-runs with the shipped SLURM profile (no cluster needed for -n);
* the performance rules, included into a minimal Snakefile, dry-run with the profile, and
  every one of their jobs asks for mem_mb and runtime; the figure rule is a localrule.
"""

import re
import shutil
import subprocess

import pytest
import yaml

from dustysph.paths import ROOT

PROFILE = ROOT / "workflow" / "profiles" / "slurm"
SNAKEMAKE = shutil.which("snakemake")
pytestmark = pytest.mark.skipif(SNAKEMAKE is None, reason="snakemake is not installed")


def dry_run(*args, cwd=ROOT):
    return subprocess.run([SNAKEMAKE, "-n", "--nolock", *args], cwd=cwd, capture_output=True, text=True, timeout=120)


def test_slurm_profile_is_the_slurm_executor():
    cfg = yaml.safe_load((PROFILE / "config.yaml").read_text())
    assert cfg["executor"] == "slurm"
    assert {"mem_mb", "runtime"} <= set(cfg["default-resources"])


def test_the_workflow_dry_runs_with_the_slurm_profile():
    pytest.importorskip("snakemake_executor_plugin_slurm")
    res = dry_run("--profile", str(PROFILE.relative_to(ROOT)))
    assert res.returncode == 0, res.stderr[-2000:]


def test_performance_rules_dry_run_with_resources_and_local_figures(tmp_path):
    pytest.importorskip("snakemake_executor_plugin_slurm")
    snakefile = tmp_path / "Snakefile"
    configs = "".join(f'configfile: "{p}"\n' for p in sorted((ROOT / "workflow" / "config").glob("*.yaml")))
    snakefile.write_text(
        configs + "".join(f'include: "{ROOT / "workflow" / "rules" / name}.smk"\n'
                          for name in ("config", "common", "performance"))
        + "\nrule all:\n    default_target: True\n    input: REPORT_INPUTS\n")
    res = dry_run("-s", str(snakefile), "--directory", str(ROOT), "--forceall",
                  "--profile", str(PROFILE.relative_to(ROOT)))
    assert res.returncode == 0, res.stderr[-2000:]
    jobs = re.findall(r"^(local)?rule (perf_\w+):\n(.*?)(?=\n\n|\n\[|\Z)", res.stdout, flags=re.S | re.M)
    names = {name for _, name, _ in jobs}
    assert {"perf_work_precision_drag", "perf_stability_drag", "perf_sweeps", "perf_scaling", "perf_economy",
            "perf_figures"} <= names
    for _, name, body in jobs:
        assert "mem_mb=" in body and "runtime=" in body, name
    # the cheap rule runs on the submitting node: it is in the localrules of the .smk
    smk = (ROOT / "workflow" / "rules" / "performance.smk").read_text()
    local = re.search(r"^localrules:\n((?:    \w+,\n)+)", smk, flags=re.M)
    assert local and re.findall(r"\w+", local.group(1)) == ["perf_figures"]


TIMING_RULES = {"perf_scaling": "results/metrics/performance.json",
                "perf_work_precision_drag": "results/metrics/work_precision.json"}


@pytest.mark.parametrize("cores", [1, 2])
def test_timing_rules_take_every_core_and_record_a_benchmark(cores):
    # threads = workflow.cores: Snakemake runs nothing beside them, so their published timings are clean
    res = dry_run("--cores", str(cores), "--forceall", *TIMING_RULES.values())
    assert res.returncode == 0, res.stderr[-2000:]
    for name in TIMING_RULES:
        body = re.search(rf"^rule {name}:\n(.*?)(?=\n\n|\n\[|\Z)", res.stdout, flags=re.S | re.M).group(1)
        assert f"benchmark: results/benchmarks/{name}.tsv" in body, body
        threads = re.search(r"^\s+threads: (\d+)$", body, flags=re.M)
        assert (int(threads.group(1)) if threads else 1) == cores, body  # (Snakemake does not print 1)
