"""Studies: many runs or post-processing in one process, writing results/metrics, tables and figures."""
