"""The SLURM profile (workflow/profiles/slurm) run for real, against stand-ins for SLURM's commands.

In a copy of the project, `snakemake --profile workflow/profiles/slurm figures_table1` builds one cheap
study and its figures (Table I: its measurement, a cluster job, then its figures, a local rule) with
tests/slurm_standin/ first on PATH: sbatch records each submission and runs the job here in the
background, sacct reports its state, srun runs the job step (tests/slurm_standin/slurm_standin.py says
what each answers). The account and partition are set as the README says, by uncommenting them in the
profile. From the records:

* each cluster job was submitted once, with what Snakemake resolved for its rule (mem_mb, runtime and
  threads as --mem, -t and --cpus-per-task), the profile's account and partition as -A and -p, and ran
  as one job step (srun) of that job, on as many CPUs;
* the local rules (the figures, provenance, claims, report, all: `localrules`) were not submitted;
* the profile's other settings reached the run: default-resources, latency-wait and printshellcmds
  in each job's command, `jobs` as Snakemake's remote nodes, slurm-keep-successful-logs: false (the
  finished job's SLURM log deleted); retries and rerun-incomplete act in the submitting Snakemake
  only, on a failed or interrupted job, and are not exercised here;
* Snakemake's job rate limiter stayed on (the Snakefile's onstart turns it off for local runs only);
* every job ended COMPLETED, and the outputs are those the steps recorded (dustysph.chain.verify).

20 to 25 s on two cores: three Snakemake start-ups in a row (the run, the job, its step, 3.5 s each,
and 3 s more for each that validates every case: the copy takes the project's record of the case
check if it has one), the measurement (3 s; 7 s when numba compiles its sweeps: the copy takes the
project's cache of them if it has one) and the figures (3 s). The stand-ins alone (states, exit
codes, scancel) take a second.
"""

from __future__ import annotations

import base64
import json
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from dustysph import workflow as wf
from dustysph.paths import ROOT

pytest.importorskip("snakemake_executor_plugin_slurm", reason="the SLURM executor plugin is not installed "
                    "(it is in the test extra: pip install -e '.[test]')")
pytest.importorskip("snakemake_executor_plugin_slurm_jobstep", reason="the plugin's job step is not installed")
pytestmark = pytest.mark.skipif(shutil.which("git") is None or not (ROOT / ".git").exists(),
                                reason="needs the project's git checkout (the copy is of its tracked files)")

STANDIN = ROOT / "tests" / "slurm_standin"
CHECKED = Path(wf.CHECKED)  # the case check's record (read here before a test redirects it)
PROFILE = Path("workflow/profiles/slurm/config.yaml")
TARGET = "figures_table1"
ACCOUNT = PARTITION = "standin"  # the stand-in cluster's one account and partition (slurm_standin.py)
LOCAL_RULES = ("provenance", "claims", "report", "all")  # and every figures_<study>
# Appended to the copy's Snakefile: after the Snakefile's own onstart, record what the scheduler runs with.
RATE_PROBE = """
import json
import os

_project_onstart = workflow._onstart


def _rate_probe(log):
    _project_onstart(log)
    with open(os.environ["RATE_PROBE"], "w") as f:
        json.dump({"local_exec": workflow.local_exec,
                   "job_rate_limiter": workflow.scheduler.job_rate_limiter is not None}, f)


workflow._onstart = _rate_probe
"""


def is_local(rule: str) -> bool:
    return rule.startswith("figures_") or rule in LOCAL_RULES


def copy_project(dest: Path) -> Path:
    """The project's tracked files but the tests, with their times (a fresh checkout), numba's cache
    of compiled functions where the project has one (it is valid for files of the same times) and the
    record of the case check (``workflow.CHECKED``: valid for the same case files, declarations and
    package, which its digests name relative to the project)."""
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True).stdout
    for name in filter(None, listed.decode().split("\0")):
        if not name.startswith("tests/") and (ROOT / name).is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, dest / name)
    for cached in [*(ROOT / "src").rglob("__pycache__/*.nb[ic]"), *(ROOT / CHECKED).parent.glob(CHECKED.name)]:
        (dest / cached.relative_to(ROOT)).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(cached, dest / cached.relative_to(ROOT))
    return dest


def set_account_and_partition(project: Path) -> dict:
    """Uncomment the profile's slurm_account and slurm_partition (what the README tells a cluster user)."""
    path = project / PROFILE
    text = path.read_text()
    for key, value in (("slurm_account", ACCOUNT), ("slurm_partition", PARTITION)):
        text, n = re.subn(rf"^(\s+)# {key}: .*$", rf'\g<1>{key}: "{value}"', text, flags=re.M)
        assert n == 1, f"{PROFILE}: no commented `{key}:` line under default-resources"
    path.write_text(text)
    return yaml.safe_load(text)


def kill_jobs(state: Path) -> None:
    """End the jobs the stand-in started that still run (after a failure): each is its own session."""
    for pid in state.glob("jobs/*/pid"):
        if (pid.parent / "state").read_text().strip() in ("PENDING", "RUNNING"):
            try:
                os.killpg(int(pid.read_text()), signal.SIGTERM)
            except ProcessLookupError:
                pass


def standin_env(state: Path, **extra) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("SLURM_", "SBATCH_", "SRUN_"))}
    env.pop("SNAKEMAKE_PROFILE", None)
    # the stand-ins first, then this interpreter (the jobs' `python -m snakemake`, `python -m dustysph`)
    env["PATH"] = os.pathsep.join([str(STANDIN), str(Path(sys.executable).parent), env.get("PATH", "")])
    return {**env, "STANDIN_SLURM_DIR": str(state), **extra}


def calls(state: Path, command: str) -> list[dict]:
    lines = (state / "calls.jsonl").read_text().splitlines()
    return [c for c in map(json.loads, lines) if c["command"] == command]


def jobs_in_log(log: str) -> dict[str, dict]:
    """Snakemake's account of each job it ran: {rule: {local, jobid, threads, resources}}."""
    jobs = {}
    for local, rule, body in re.findall(r"^(local)?rule (\w+):\n(.*?)(?=\n\S|\Z)", log, flags=re.S | re.M):
        fields = dict(re.findall(r"^    (\w+): (.*)$", body, flags=re.M))
        resources = dict(item.split("=", 1) for item in fields["resources"].split(", "))
        assert rule not in jobs, f"{rule} ran twice"
        jobs[rule] = {"local": bool(local), "jobid": fields["jobid"], "threads": int(fields.get("threads", 1)),
                      "resources": resources}
    return jobs


def decoded_default_resources(command: list[str]) -> dict:
    """The --default-resources a job's Snakemake gets (each NAME=VALUE base64-encoded by Snakemake)."""
    i = command.index("--default-resources") + 1
    values = []
    while i < len(command) and command[i].startswith("base64//"):
        values.append(base64.b64decode(command[i].removeprefix("base64//")).decode())
        i += 1
    return dict(v.split("=", 1) for v in values)


@pytest.fixture(scope="module")
def cluster_run(tmp_path_factory):
    """The run: the project copy, the stand-ins' state folder, Snakemake's log, the profile as run,
    and what the rate probe found."""
    base = tmp_path_factory.mktemp("slurm")
    project = copy_project(base / "project")
    profile = set_account_and_partition(project)
    with open(project / "Snakefile", "a") as f:
        f.write(RATE_PROBE)
    state = base / "standin"
    env = standin_env(state, PYTHONPATH=str(project / "src"), RATE_PROBE=str(base / "rate.json"))
    try:
        # between status queries with no job to ask about, the plugin waits init-seconds-before-status-checks
        # (40 s by default): the job would be asked about only then
        res = subprocess.run([sys.executable, "-m", "snakemake", "--profile", str(PROFILE.parent),
                              "--slurm-init-seconds-before-status-checks", "1", TARGET], cwd=project, env=env,
                             capture_output=True, text=True, timeout=240)
    finally:
        kill_jobs(state)
    log = res.stdout + res.stderr
    assert res.returncode == 0, log[-4000:]
    return {"project": project, "state": state, "log": log, "profile": profile,
            "rate": json.loads((base / "rate.json").read_text())}


def test_each_cluster_job_is_submitted_once_with_its_rules_resources(cluster_run):
    jobs = jobs_in_log(cluster_run["log"])
    assert set(jobs) == {"study_table1", "figures_table1"}, sorted(jobs)  # a fresh copy: both run
    for rule, job in jobs.items():
        assert job["local"] == is_local(rule), f"{rule}: local {job['local']}, `localrules` says {is_local(rule)}"
    remote = {rule: job for rule, job in jobs.items() if not job["local"]}
    submitted = calls(cluster_run["state"], "sbatch")
    by_rule = {}
    for s in submitted:
        rule = re.fullmatch(r"rule_(\w+?)(?:_wildcards_.*)?", s["options"]["comment"]).group(1)
        by_rule.setdefault(rule, []).append(s)
    assert sorted(by_rule) == sorted(remote), "submitted: " + ", ".join(sorted(by_rule))  # no local rule
    run_ids = {s["options"]["job-name"] for s in submitted}
    assert len(run_ids) == 1, run_ids  # one run id: the name the plugin's status queries ask for
    for rule, job in remote.items():
        assert len(by_rule[rule]) == 1, f"{rule} submitted {len(by_rule[rule])} times"
        opts = by_rule[rule][0]["options"]
        res = job["resources"]
        assert opts["mem"] == res["mem_mb"], (rule, opts["mem"], res["mem_mb"])          # MB
        assert opts["time"] == res["runtime"], (rule, opts["time"], res["runtime"])      # minutes
        assert opts["cpus-per-task"] == str(job["threads"]), (rule, opts["cpus-per-task"], job["threads"])
        assert opts["ntasks"] == "1" and opts["parsable"] is True, opts
        assert (opts["account"], opts["partition"]) == (ACCOUNT, PARTITION), opts
        assert Path(opts["chdir"]) == cluster_run["project"]
        command = shlex.split(opts["wrap"])
        assert command[command.index("--target-jobs") + 1] == f"{rule}:", command
        assert f"Job {job['jobid']} has been submitted with SLURM jobid {by_rule[rule][0]['jobid']}" \
            in cluster_run["log"]


def test_each_job_runs_one_job_step_on_its_cpus_and_completes(cluster_run):
    state = cluster_run["state"]
    submitted = {s["jobid"]: s for s in calls(state, "sbatch")}
    steps = calls(state, "srun")
    assert sorted(s["jobid"] for s in steps) == sorted(submitted)  # each job's step, inside that job
    for step in steps:
        assert step["options"]["cpus-per-task"] == submitted[step["jobid"]]["options"]["cpus-per-task"]
        rule = submitted[step["jobid"]]["options"]["comment"].removeprefix("rule_")
        assert step["argv"][step["argv"].index("--allowed-rules") + 1] == rule
    for jobid in submitted:
        assert (state / "jobs" / jobid / "state").read_text() == "COMPLETED"
        assert (state / "jobs" / jobid / "exitcode").read_text() == "0"
    queries = calls(state, "sacct") + calls(state, "squeue")
    assert queries, "the plugin never asked for the jobs' states"
    run_id = next(iter(submitted.values()))["options"]["job-name"]
    assert all(q["argv"][q["argv"].index("--name") + 1] == run_id for q in queries if "--name" in q["argv"])


def test_the_profiles_settings_reach_the_jobs(cluster_run):
    profile = cluster_run["profile"]
    want = {k: str(v) for k, v in profile["default-resources"].items()}
    for s in calls(cluster_run["state"], "sbatch"):
        command = shlex.split(s["options"]["wrap"])
        got = decoded_default_resources(command)
        assert {k: got.get(k) for k in want} == want, got
        assert command[command.index("--latency-wait") + 1] == str(profile["latency-wait"])
        assert ("--printshellcmds" in command) == profile["printshellcmds"]
        # slurm-keep-successful-logs: false: the finished job's SLURM log (sbatch --output) is deleted
        assert profile["slurm-keep-successful-logs"] is False
        log = Path(s["options"]["output"].replace("%j", s["jobid"]))
        assert log.is_relative_to(cluster_run["project"] / ".snakemake" / "slurm_logs") and not log.exists()
    assert f"Provided remote nodes: {profile['jobs']}" in cluster_run["log"]


def test_the_job_rate_limiter_stays_on_with_the_slurm_executor(cluster_run):
    # Snakefile onstart: off for local runs (the cores bound the jobs); a cluster keeps its limit
    assert cluster_run["rate"] == {"local_exec": False, "job_rate_limiter": True}


def test_the_targets_outputs_are_those_its_steps_recorded(cluster_run):
    project = cluster_run["project"]
    verify = ("import sys; from dustysph import chain; "
              "found = chain.verify('results', steps=sys.argv[1:]); print(sorted(found['studies']))")
    res = subprocess.run([sys.executable, "-c", verify, "study_table1", "figures_table1"], cwd=project,
                         env={**os.environ, "PYTHONPATH": str(project / "src")}, capture_output=True, text=True,
                         timeout=120)
    assert res.returncode == 0, res.stderr[-2000:]
    assert res.stdout.split() == ["['figures_table1',", "'study_table1']"]
    assert (project / "results" / "figures" / "table1.svg").stat().st_size > 0


# -- the stand-ins alone --------------------------------------------------------------------------------


def standin(state: Path, command: str, *args: str) -> str:
    res = subprocess.run([str(STANDIN / command), *args], env=standin_env(state), capture_output=True, text=True,
                         timeout=60)
    assert res.returncode == 0, res.stderr
    return res.stdout


def wait_until_ended(state: Path, jobid: str) -> str:
    for _ in range(200):
        s = (state / "jobs" / jobid / "state").read_text()
        if s not in ("PENDING", "RUNNING"):
            return s
        time.sleep(0.05)
    raise AssertionError(f"job {jobid} still {s}")


def test_the_standin_reports_running_completed_failed_and_cancelled_jobs(tmp_path):
    state = tmp_path / "standin"
    try:
        ok = standin(state, "sbatch", "--parsable", "--job-name", "run", "-D", str(tmp_path), "--wrap", "sleep 0.3")
        bad = standin(state, "sbatch", "--job-name", "run", "-D", str(tmp_path), "--wrap", "exit 3")
        long = standin(state, "sbatch", "--parsable", "--job-name", "other", "-D", str(tmp_path), "--wrap",
                       "sleep 60")
        assert ok.strip() == "1001" and bad == "Submitted batch job 1002\n" and long.strip() == "1003"
        sacct = ["-X", "--parsable2", "--noheader", "--format=JobIdRaw,State,ExitCode"]
        # asked by name, it answers once a job ends that it has not shown ended: here 1002 (exit 3)
        assert wait_until_ended(state, "1002") == "FAILED"
        assert standin(state, "sacct", *sacct, "--name", "run") in ("1001|RUNNING|0:0\n1002|FAILED|3:0\n",
                                                                   "1001|COMPLETED|0:0\n1002|FAILED|3:0\n")
        assert standin(state, "sacct", *sacct, "--name", "run") == "1001|COMPLETED|0:0\n1002|FAILED|3:0\n"
        assert standin(state, "squeue", "--format=%i|%T", "--noheader", "--states=all") \
            == "1001|COMPLETED\n1002|FAILED\n1003|RUNNING\n"
        standin(state, "scancel", "1003")
        assert standin(state, "sacct", *sacct, "-j", "1003") == "1003|CANCELLED|0:0\n"
        assert standin(state, "sacct", "-j", "1002.0", "--format=Reason", "--noheader") == ""  # no job steps
        assert (tmp_path / "slurm-1002.out").exists()
        assert standin(state, "sinfo", "-o", "%P") == f"PARTITION\n{PARTITION}*\n"
        assert standin(state, "sacctmgr", "-n", "-s", "list", "user", "u", "format=account%256").strip() == ACCOUNT
    finally:
        kill_jobs(state)
    refused = subprocess.run([str(STANDIN / "sbatch"), "--array=1-2", "--wrap", "true"], env=standin_env(state),
                             capture_output=True, text=True, timeout=60)
    assert refused.returncode == 1 and refused.stderr == "sbatch: error: the stand-in runs no job arrays (--array)\n"
