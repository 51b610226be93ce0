# Shared pieces: the solver source every run depends on, the generic run rule, the report inputs.
# (Included on its own by tests/test_hardening_atomic.py: it needs no configuration.)
import os

from dustysph import paths
from dustysph.chain import solver_sources
from dustysph.paths import set_args

include: "report_marks.smk"

# Every rule that runs the solver lists its source (the package's .py files except the studies,
# the verdict machinery and the docs; dustysph.chain.solver_sources), so editing drag.py,
# kernel.py, integrators.py, ... replans the runs, the studies, the claims and the report.
SOLVER = sorted(os.path.relpath(p) for p in solver_sources())

# Every topic appends the metrics, figures and tables its report section reads.
REPORT_INPUTS = []


rule run_case:
    """One simulation: dustysph run. A diverged run (exit 3) is data, not a failed job."""
    input:
        SOLVER,
        case="cases/{case}.yaml",
    output:
        particles=str(paths.run_dir("{case}", "{variant}") / "particles.csv"),
        summary=str(paths.run_dir("{case}", "{variant}") / "summary.json"),
    params:
        sets=lambda wc: set_args(wc.variant),
        out=lambda wc: str(paths.run_dir(wc.case, wc.variant)),
    conda:
        "../envs/dustysph.yaml"
    group:
        "drag"  # seconds each; on a cluster one job with the drag studies (the drag tests are its only users)
    log:
        str(paths.log_file("run/{case}/{variant}")),
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    shell:
        "dustysph run {input.case} --out {params.out} {params.sets} --no-progress > {log} 2>&1"
        " || [ $? -eq 3 ]"
