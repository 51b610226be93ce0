# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, the `slurm` extra:
# pip install -e .[slurm]).  Use from the repository root:
#
#   snakemake --profile workflow/profiles/slurm                 # submit every job with sbatch
#   snakemake --profile workflow/profiles/slurm -n              # dry run, no cluster needed
#
# Every rule declares threads, mem_mb and runtime (minutes), which the plugin turns into
# --cpus-per-task, --mem and --time; the cheap rules (figures, tables, the report) are listed
# in `localrules:` in their .smk files and run on the submitting node.  Set your account and
# partition below (or with --default-resources on the command line); numba's compiled-code
# cache lives in src/dustysph/__pycache__, so a shared file system lets jobs reuse it.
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
