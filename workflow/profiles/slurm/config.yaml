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
#   `localrules:` in their .smk files and run on the submitting node; they read tables and
#   take a second or two each.
# * grouped: the small simulations and studies take seconds each, so each topic's are one
#   SLURM job: the `group:` of the rules (drag, waves), with every connected
#   component of a group merged by `group-components` below.  A group job asks for the sum of
#   the threads and memory of the jobs it runs side by side and the sum of the runtimes of
#   those it runs in turn.
# * alone: the speed-against-accuracy rules (performance.smk) measure time, and each is its
#   own job.
#
# Set your account and partition below (or with --default-resources on the command line).
# numba's compiled-code cache lives in src/dustysph/__pycache__, so a shared file system lets
# jobs reuse it.
executor: slurm
jobs: 100                    # at most this many jobs queued or running at once
latency-wait: 60             # seconds to wait for outputs to appear on a shared file system
retries: 1
rerun-incomplete: true
printshellcmds: true
group-components:
  - drag=100
  - waves=100
default-resources:
  mem_mb: 1000
  runtime: 10
  # slurm_account: "my_account"
  # slurm_partition: "short"
slurm-keep-successful-logs: false
