# Shared pieces: the report's inputs, which every study's rules append to.
# (The studies make their runs in process, dustysph.studies.engine: no rule runs `dustysph run`.)

from dustysph import paths

include: "report_marks.smk"

# Every metrics file the claims read, and everything the report shows (metrics, tables, figures,
# the declarations whose sections it prints).
METRICS = []
REPORT_INPUTS = []
