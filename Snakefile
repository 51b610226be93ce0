# dustysph: regenerate every test of Monaghan (1997), its figures and tables, and the report.
#
#   snakemake --cores all          everything, then report/dustysph.html and report/dustysph.pdf
#   snakemake -n                   dry run
#   snakemake --report             Snakemake's own report: every figure and table, captioned
#
# Simulation and study rules write data under results/; separate figure and
# table rules read it, so restyling a plot never reruns a simulation.  Each
# topic's rules live in workflow/rules/<topic>.smk and its parameters (the
# variants) in workflow/config/<topic>.yaml, read here through Snakemake's
# config: --config and --configfile override them, workflow/schemas/ validates
# them, and every variant's case is validated before any job is planned.
#
# Every rule that runs the solver lists the solver's source as an input, and
# every study records the digests of what it read and wrote
# (results/digests/, dustysph.chain); the claims, provenance and report steps
# verify them, so a stale, hand-edited or truncated result fails the build with
# one line naming the file.

# What `snakemake --report` says about the workflow; each marked result has its own caption.
report: "workflow/report/workflow.rst"

configfile: "workflow/config/drag.yaml"
configfile: "workflow/config/waves.yaml"
configfile: "workflow/config/sedimentation.yaml"
configfile: "workflow/config/robustness.yaml"
configfile: "workflow/config/studies.yaml"


include: "workflow/rules/config.smk"
include: "workflow/rules/common.smk"
include: "workflow/rules/drag.smk"
include: "workflow/rules/waves.smk"
include: "workflow/rules/sedimentation.smk"
include: "workflow/rules/robustness.smk"
include: "workflow/rules/studies.smk"
include: "workflow/rules/report.smk"


localrules:
    all,


rule all:
    default_target: True
    input:
        "report/dustysph.html",
        "report/dustysph.pdf",
