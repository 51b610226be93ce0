# Shared pieces: the report's inputs, which every study's rules append to.
# (The studies make their runs in process, dustysph.studies.engine: no rule runs `dustysph run`.)

from dustysph import paths

include: "report_marks.smk"

# How a step's Python runs: `python -m <module>` from the fork server's interpreter, which has imported the
# libraries already (dustysph.forkserver, started by the Snakefile's onstart), or as its own process where
# none serves it (a cluster, another environment). The timing studies run as their own process.
SERVED = f"python -I {paths.rel(paths.ROOT / 'src/dustysph/forkserver.py')}"

# Every metrics file the claims read, and everything the report shows (metrics, tables, figures,
# the declarations whose sections it prints).
METRICS = []
REPORT_INPUTS = []
# Every file a step writes (but its log): what `rule all` asks for, so that a deleted one is a missing
# output that Snakemake makes again. (A file only other rules' inputs ask for is an intermediate: with
# the report newer than it, Snakemake would not remake it and said "Nothing to be done", while the
# chain named it missing.)
OUTPUTS = []
