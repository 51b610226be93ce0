# dustysph: regenerate every test of Monaghan (1997), its figures and tables, and the report.
#
#   snakemake --cores all          everything, then report/dustysph.html and report/dustysph.pdf
#   snakemake -n                   dry run
#   snakemake --report             Snakemake's own report: every figure and table, captioned
#
# Every study is a declaration (workflow/studies/<name>.yaml): the runs it needs, its measurement,
# its robustness, its tables, figures and report sections. Its rules are generated from it
# (workflow/rules/studies.smk): the measurement writes metrics and tables, separate figure rules draw
# them, so restyling a plot never reruns a simulation. Each rule lists the code it runs
# (dustysph.codebase), so an edit replans what it can change and nothing else. The configuration is
# config/config.yaml (a study's parameters: its declaration's config, overridden by
# --config '<study>={...}'), validated by workflow/schemas/config.schema.yaml.
#
# Every step records the digests of what it read, wrote and ran (results/digests/, dustysph.chain);
# the claims, provenance and report steps verify them, so a stale, hand-edited or truncated result
# fails the build with one line naming the file.

# What `snakemake --report` says about the workflow; each marked result has its own caption.
report: "workflow/report/workflow.rst"

configfile: "config/config.yaml"


include: "workflow/rules/config.smk"
include: "workflow/rules/common.smk"
include: "workflow/rules/studies.smk"
include: "workflow/rules/report.smk"


localrules:
    all,


rule all:
    default_target: True
    input:
        "report/dustysph.html",
        "report/dustysph.pdf",
        OUTPUTS,  # every step's outputs (workflow/rules/common.smk): a deleted one is made again


# Run on this machine, the scheduler needs no rate limit: the cores bound the jobs, and a job's end wakes
# the scheduler. Snakemake's default limit (--max-jobs-per-timespan 100/1s) also wakes it every second,
# and each wake stats the inputs of every job that is ready (each lists the code it runs, about 40 files):
# measured here, that was 117 of the 127 CPU seconds Snakemake's own process took over a run from clean
# (9 with the limit off). On a cluster (a profile's executor) the limit stays as given.
#
# Before the first job, the package's bytecode (dustysph.process.compile_package): every job imports its
# modules, and where PYTHONDONTWRITEBYTECODE is set each job would compile them from source again. And, run
# on this machine, the server that starts the steps from an interpreter that has imported the libraries
# already (dustysph.forkserver: 1.3 s of each step's start-up; DUSTYSPH_NO_FORK_SERVER=1 turns it off).
onstart:
    from dustysph import forkserver as _forkserver, process as _process

    _process.compile_package()
    if workflow.local_exec and getattr(workflow, "scheduler", None) is not None:
        workflow.scheduler.job_rate_limiter = None
    if workflow.local_exec:
        _forkserver.start_for_jobs(log=".snakemake/dustysph-fork-server.log")


# At the end of a successful run: the verdicts, one line per section, and where the report is
# (the same counts as the report's summary at a glance: dustysph.verdicts).
onsuccess:
    from dustysph import forkserver as _forkserver, verdicts as _verdicts

    _forkserver.stop_for_jobs()

    try:
        print("\n".join(_verdicts.summary(_verdicts.read(paths.claims_file()))))
        print("the report: report/dustysph.html or report/dustysph.pdf")
    except ValueError as _e:  # a dry run, or a target that stops before the claims
        print(f"no verdicts to show: {_e}")


onerror:
    from dustysph import forkserver as _forkserver

    _forkserver.stop_for_jobs()
