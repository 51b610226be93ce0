# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, the `slurm` extra:
# pip install -e .[slurm]).  Use from the repository root:
#
#   snakemake --profile workflow/profiles/slurm                 # submit the jobs with sbatch
#   snakemake --profile workflow/profiles/slurm -n              # dry run, no cluster needed
#
# Every rule declares threads, mem_mb and runtime (minutes), which the plugin turns into
# --cpus-per-task, --mem and --time.  What goes where:
#
# * local: every figure rule, provenance, claims and the report (and `all`) are listed in
#   `localrules:` in their .smk files and run on the submitting node; they read metrics and
#   tables and take a second or two each.
# * one SLURM job each: every study's measurement, each of its robustness variations (or all of
#   them, for a study whose declaration says `split: false`), each relaxed glass. The timing
#   studies (a declaration's `resources: {exclusive: true}`) take every core Snakemake is given,
#   but a cluster run gives it none (no --cores): here they ask for one CPU like the others, and
#   share their node.
#
# Set your account and partition below (or with --default-resources on the command line, which
# takes the place of this whole list).  tests/test_slurm_standin.py runs this profile against
# stand-ins for sbatch, sacct and srun and checks what reaches them.
# numba's compiled-code cache lives in src/dustysph/__pycache__, so a shared file system lets
# jobs reuse it.
executor: slurm
jobs: 100                    # at most this many jobs queued or running at once
latency-wait: 60             # seconds to wait for outputs to appear on a shared file system
retries: 1
rerun-incomplete: true
printshellcmds: true
default-resources:
  mem_mb: 1000
  runtime: 10
  # slurm_account: "my_account"
  # slurm_partition: "short"
slurm-keep-successful-logs: false
