# dustysph: regenerate every test of Monaghan (1997), its figures and tables, and the report.
#
#   snakemake --cores all          everything, then report/dustysph.html and report/dustysph.pdf
#   snakemake -n                   dry run
#   snakemake --report             Snakemake's own report: every figure and table, captioned
#
# Simulation and study rules write data under results/; separate figure and
# table rules read it, so restyling a plot never reruns a simulation.  Each
# topic's rules live in workflow/rules/<topic>.smk and its parameters (the
# variants) in workflow/config/<topic>.yaml.

# What `snakemake --report` says about the workflow; each marked result has its own caption.
report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/drag.smk"
include: "workflow/rules/waves.smk"
include: "workflow/rules/sedimentation.smk"
include: "workflow/rules/performance.smk"
include: "workflow/rules/report.smk"


localrules:
    all,


rule all:
    default_target: True
    input:
        "report/dustysph.html",
        "report/dustysph.pdf",
