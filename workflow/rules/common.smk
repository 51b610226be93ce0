# Shared pieces: the solver source every rule that runs the solver depends on, the report inputs.
# (The studies make their runs in process, dustysph.studies.engine: no rule runs `dustysph run`.)
import os

from dustysph import paths
from dustysph.chain import solver_sources

include: "report_marks.smk"

# Every rule that runs the solver lists its source (the package's .py files except the studies,
# the verdict machinery and the docs; dustysph.chain.solver_sources), so editing drag.py,
# kernel.py, integrators.py, ... replans the runs, the studies, the claims and the report.
SOLVER = sorted(os.path.relpath(p) for p in solver_sources())

# Every topic appends the metrics, figures and tables its report section reads.
REPORT_INPUTS = []
