#!/usr/bin/env python3
"""A stand-in for the SLURM commands snakemake-executor-plugin-slurm (2.x) and its job step
(snakemake-executor-plugin-slurm-jobstep) call, so that `snakemake --profile workflow/profiles/slurm`
runs on one machine: each command records how it was called and the jobs run here, in the background.

The commands are symlinks to this file (it acts on the name it was called by):

  sbatch     --parsable --job-name N --output F --comment C [-A acct] [-p part] -t MIN --mem MB
             --ntasks=1 --cpus-per-task=T -D DIR --wrap="CMD"  (or a script file, /dev/stdin):
             records the submission, starts CMD under /bin/sh in DIR in the background (its own
             session; output to F with %j the job id; SLURM_JOB_ID etc. set) and prints the job id
             (`Submitted batch job <id>` without --parsable). Job arrays (--array) are refused.
  srun       [options] CMD...: records the step, then runs CMD in place (the job step).
  sacct      -X --parsable2 --noheader --format=JobIdRaw,State --name N (or -j ID[,ID]): one row per
             job, `<id>|<state>` (fields JobIdRaw, JobID, JobName, State, ExitCode, Account, Partition,
             NodeList, Reason); a job step (-j ID.STEP) has no row.
  squeue     --format='%i|%T' --states=all --noheader --name N: the same rows (%i, %j, %T).
  scancel    ID...: ends each job's process group (SIGTERM); its state is CANCELLED.
  sinfo      -o %P: the one partition, marked as the default.
  sacctmgr   -n -s list user U format=account%256: the one account.

A status query by --name (the plugin's run id) waits until a job of that name ends that no earlier
answer showed ended (at most WAIT_SECONDS, and not at all when none is pending or running): the plugin
waits 10 s longer before each next query after one that saw no job end, which would otherwise make a
short workflow wait for its polls rather than its jobs. What it answers is the state at that moment.

No scontrol: the plugin then takes its defaults (MinJobAge unknown, MaxArraySize 1000).
The stand-in cluster has one partition and one account, both named `standin` (PARTITION, ACCOUNT).

State lives in the folder $STANDIN_SLURM_DIR (required; not SLURM_*: the job step drops those before srun):
  calls.jsonl      every call, one JSON object a line: {"command", "argv"}; sbatch adds "jobid",
                   "options" (long names, e.g. "mem", "time", "cpus-per-task") and "script";
                   srun adds "jobid" (its SLURM_JOB_ID) and "options".
  jobs/<id>/       job.json (name, account, partition, cwd, output, script), pid (of its session),
                   state (PENDING, RUNNING, COMPLETED, FAILED, CANCELLED), exitcode.
Job ids count from 1001 in the order of submission.
"""

import fcntl
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

PARTITION = "standin"
ACCOUNT = "standin"
FIRST_JOBID = 1001
# Options by command: long names of those that take no value (every other one takes a value, as
# --name=value or --name value), and the short options as their long names (flags: no value).
FLAGS = {"parsable", "requeue", "no-requeue", "noheader", "parsable2", "allocations", "allusers"}
SHORT = {"sbatch": {"A": "account", "p": "partition", "t": "time", "D": "chdir", "C": "constraint",
                    "J": "job-name", "o": "output", "n": "ntasks", "c": "cpus-per-task", "N": "nodes"},
         "sacct": {"X": "allocations", "n": "noheader", "j": "jobs", "o": "format", "u": "user",
                   "a": "allusers", "M": "clusters", "S": "starttime", "E": "endtime", "s": "state"},
         "squeue": {"h": "noheader", "o": "format", "t": "states", "n": "name", "j": "jobs"}}
SHORT["srun"] = SHORT["sbatch"]
SHORT["sinfo"] = {"o": "format"}
SACCT_FIELDS = {"jobidraw": "jobid", "jobid": "jobid", "jobname": "name", "state": "state",
                "exitcode": "exitcode", "account": "account", "partition": "partition",
                "nodelist": "nodelist", "reason": "reason"}
SQUEUE_FIELDS = {"i": "jobid", "j": "name", "T": "state"}
ENDED = ("COMPLETED", "FAILED", "CANCELLED")
WAIT_SECONDS = 20  # the longest a status query by name waits for a job to end (the plugin's timeout: 60 s)


def fail(message: str, status: int = 1):
    print(f"{Path(sys.argv[0]).name}: error: {message}", file=sys.stderr)
    sys.exit(status)


def state_dir() -> Path:
    d = os.environ.get("STANDIN_SLURM_DIR")
    if not d:
        fail("STANDIN_SLURM_DIR is not set (the folder of the stand-in cluster's records)", 2)
    return Path(d)


def parse(argv, command, stop_at_positional=True):
    """Options as {long name: value (True for a flag)} and the positional arguments. Parsing stops at
    the first positional argument for sbatch and srun (the script, the command) and not otherwise."""
    short = SHORT.get(command, {})
    opts, rest, i = {}, [], 0
    while i < len(argv):
        a = argv[i]
        if a.startswith("--") and len(a) > 2:
            name, eq, value = a[2:].partition("=")
            if not eq and name not in FLAGS:
                i += 1
                if i == len(argv):
                    fail(f"--{name} needs a value")
                value = argv[i]
            opts[name] = value if eq or name not in FLAGS else True
        elif a.startswith("-") and len(a) > 1 and a[1] in short:
            for k, letter in enumerate(a[1:], start=2):  # -nu U: a flag, then an option with its value
                name = short.get(letter) or fail(f"unknown option -{letter}")
                if name in FLAGS:
                    opts[name] = True
                    continue
                if k < len(a):  # -n1
                    opts[name] = a[k:]
                else:
                    i += 1
                    if i == len(argv):
                        fail(f"-{letter} needs a value")
                    opts[name] = argv[i]
                break
        elif stop_at_positional:
            return opts, argv[i:]
        else:
            rest.append(a)
        i += 1
    return opts, rest


def record(entry: dict) -> None:
    d = state_dir()
    d.mkdir(parents=True, exist_ok=True)
    with open(d / "calls.jsonl", "a", encoding="utf-8") as f:
        fcntl.flock(f, fcntl.LOCK_EX)  # the plugin submits from two threads at once
        f.write(json.dumps(entry, sort_keys=True) + "\n")


def write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def jobs_dir() -> Path:
    return state_dir() / "jobs"


def read_job(jobdir: Path) -> dict:
    job = json.loads((jobdir / "job.json").read_text())
    job["jobid"] = jobdir.name
    job["state"] = (jobdir / "state").read_text().strip()
    rc = int((jobdir / "exitcode").read_text()) if (jobdir / "exitcode").exists() else 0
    job["exitcode"] = f"{rc}:0" if rc >= 0 else f"0:{-rc}"  # SLURM's <exit status>:<signal>
    job["nodelist"] = "localhost"
    job["reason"] = "None"
    return job


def all_jobs():
    d = jobs_dir()
    # (a job whose sbatch has not yet written its state is not there yet)
    found = sorted((p for p in d.iterdir() if (p / "state").exists()), key=lambda p: int(p.name)) if d.exists() else []
    return [read_job(p) for p in found]


def jobs_by_name(names):
    """The jobs of these names, once one of them has ended that no earlier answer showed ended, or
    none is pending or running, or after WAIT_SECONDS (the plugin asks by name, its run id)."""
    memo = state_dir() / "ended-shown.json"
    shown = set(json.loads(memo.read_text())) if memo.exists() else set()
    deadline = time.monotonic() + WAIT_SECONDS
    while True:
        rows = [j for j in all_jobs() if j["name"] in names]
        ended = {j["jobid"] for j in rows if j["state"] in ENDED}
        if ended - shown or len(ended) == len(rows) or time.monotonic() > deadline:
            write_atomic(memo, json.dumps(sorted(shown | ended)))
            return rows
        time.sleep(0.05)


def sbatch(argv):
    opts, positional = parse(argv, "sbatch")
    if "array" in opts:
        fail("the stand-in runs no job arrays (--array)")
    if "wrap" in opts:
        script = f"#!/bin/sh\n{opts['wrap']}\n"
    elif positional:
        script = sys.stdin.read() if positional[0] in ("-", "/dev/stdin") else Path(positional[0]).read_text()
    else:
        fail("no --wrap and no script")
    jobs_dir().mkdir(parents=True, exist_ok=True)
    n = FIRST_JOBID + len(list(jobs_dir().iterdir()))
    while True:  # the next free id: mkdir is atomic, so two sbatch at once take different ids
        try:
            (jobs_dir() / str(n)).mkdir()
            break
        except FileExistsError:
            n += 1
    jobid, jobdir = str(n), jobs_dir() / str(n)
    cwd = opts.get("chdir", os.getcwd())
    output = os.path.join(cwd, opts.get("output", "slurm-%j.out").replace("%j", jobid))
    job = {"name": opts.get("job-name", "sbatch"), "account": opts.get("account", ""),
           "partition": opts.get("partition", PARTITION), "cwd": cwd, "output": output, "script": script}
    (jobdir / "job.json").write_text(json.dumps(job, sort_keys=True))
    write_atomic(jobdir / "state", "PENDING")
    record({"command": "sbatch", "argv": argv, "jobid": jobid, "options": opts, "script": script})
    env = {**os.environ, "SLURM_JOB_ID": jobid, "SLURM_JOBID": jobid, "SLURM_JOB_NAME": job["name"],
           "SLURM_SUBMIT_DIR": os.getcwd(), "SLURM_JOB_PARTITION": job["partition"],
           "SLURM_CPUS_PER_TASK": str(opts.get("cpus-per-task", 1)), "SLURM_NTASKS": str(opts.get("ntasks", 1))}
    if job["account"]:
        env["SLURM_JOB_ACCOUNT"] = job["account"]
    proc = subprocess.Popen([sys.executable, os.path.realpath(__file__), "_job", str(jobdir)], env=env, cwd=cwd,
                            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)  # never holds the plugin's pipe open
    (jobdir / "pid").write_text(str(proc.pid))
    print(jobid if opts.get("parsable") else f"Submitted batch job {jobid}")


def run_job(jobdir: Path):
    """The batch job itself (sbatch starts it in its own session): RUNNING, the script, then its end."""
    job = json.loads((jobdir / "job.json").read_text())
    write_atomic(jobdir / "state", "RUNNING")
    (jobdir / "script.sh").write_text(job["script"])
    try:
        with open(job["output"], "ab") as log:
            rc = subprocess.call(["/bin/sh", str(jobdir / "script.sh")], cwd=job["cwd"], stdout=log,
                                 stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    except OSError:  # no folder for its output: SLURM fails the job too
        rc = 1
    write_atomic(jobdir / "exitcode", str(rc))
    if (jobdir / "state").read_text().strip() != "CANCELLED":
        write_atomic(jobdir / "state", "COMPLETED" if rc == 0 else "FAILED")


def srun(argv):
    opts, command = parse(argv, "srun")
    if not command:
        fail("no command")
    record({"command": "srun", "argv": argv, "jobid": os.environ.get("SLURM_JOB_ID"), "options": opts})
    os.execvp(command[0], command)


def sacct(argv):
    opts, _ = parse(argv, "sacct", stop_at_positional=False)
    record({"command": "sacct", "argv": argv})
    fields = [f.split("%")[0].lower() for f in str(opts.get("format", "JobID,JobName,State")).split(",")]
    if unknown := [f for f in fields if f not in SACCT_FIELDS]:
        fail(f"the stand-in knows no field {unknown[0]!r}")
    rows = jobs_by_name(opts["name"].split(",")) if "name" in opts else all_jobs()
    if "jobs" in opts:  # a step (ID.STEP) is no job: no row
        rows = [j for j in rows if j["jobid"] in opts["jobs"].split(",")]
    sep = "|" if "parsable2" in opts else " "
    if "noheader" not in opts:
        print(sep.join(f.capitalize() for f in fields))
    for j in rows:
        print(sep.join(str(j[SACCT_FIELDS[f]]) for f in fields))


def squeue(argv):
    opts, _ = parse(argv, "squeue", stop_at_positional=False)
    record({"command": "squeue", "argv": argv})
    fmt = opts.get("format", "%i|%j|%T")
    tokens = fmt.split("|")
    if unknown := [t for t in tokens if t[1:] not in SQUEUE_FIELDS]:
        fail(f"the stand-in knows no format {unknown[0]!r}")
    rows = jobs_by_name(opts["name"].split(",")) if "name" in opts else all_jobs()
    if "noheader" not in opts:
        print("|".join(SQUEUE_FIELDS[t[1:]].upper() for t in tokens))
    for j in rows:
        print("|".join(str(j[SQUEUE_FIELDS[t[1:]]]) for t in tokens))


def scancel(argv):
    _, ids = parse(argv, "scancel", stop_at_positional=False)
    record({"command": "scancel", "argv": argv})
    for jobid in ids:
        jobdir = jobs_dir() / jobid
        if not (jobdir / "pid").exists():
            fail(f"Invalid job id specified: {jobid}")
        if read_job(jobdir)["state"] in ("PENDING", "RUNNING"):
            write_atomic(jobdir / "state", "CANCELLED")
            try:
                os.killpg(int((jobdir / "pid").read_text()), signal.SIGTERM)
            except ProcessLookupError:
                pass


def sinfo(argv):
    opts, _ = parse(argv, "sinfo", stop_at_positional=False)
    record({"command": "sinfo", "argv": argv})
    if opts.get("format", "%P") != "%P":
        fail("the stand-in prints only -o %P")
    print(f"PARTITION\n{PARTITION}*")


def sacctmgr(argv):
    record({"command": "sacctmgr", "argv": argv})
    if "list" not in argv or not any(a.lower().startswith("format=account") for a in argv):
        fail("the stand-in answers only: sacctmgr -n -s list user U format=account")
    print(f"{ACCOUNT:<256}")


COMMANDS = {"sbatch": sbatch, "srun": srun, "sacct": sacct, "squeue": squeue, "scancel": scancel,
            "sinfo": sinfo, "sacctmgr": sacctmgr}

if __name__ == "__main__":
    name = Path(sys.argv[0]).name
    if name == "slurm_standin.py" and sys.argv[1:2] == ["_job"]:
        run_job(Path(sys.argv[2]))
    elif name in COMMANDS:
        COMMANDS[name](sys.argv[1:])
    else:
        fail(f"called as {name!r}: call it as one of {', '.join(COMMANDS)}", 2)
