# Speed against accuracy (issue 6): work-precision, stability where methods fail, sweeps and
# pair order, scaling against a compiled C loop, and the cheapest configuration of every case.
# Parameters: config["performance"] (workflow/config/performance.yaml, or --config); each study gets
# its own section as JSON.  Studies write data; rule perf_figures (cheap, kept local on a cluster)
# draws it.  Timings are of the machine that runs the rule.
# The rules whose timings are published take every core (threads: wf.every_core), so that
# Snakemake runs nothing beside them, and record their own cost (benchmark:, results/benchmarks/).
PERF_WP = config["performance"]["work_precision"]
PERF_WP_SCENES = [s["name"] for s in PERF_WP["scenes"]] + [PERF_WP["wave"]["name"]]
PERF_FIGURES = [f"work_precision_{scene}" for scene in PERF_WP_SCENES] + [
    "work_precision_split", "stability_two_stage", "stability_explicit", "sweeps_orders", "scaling",
]

REPORT_INPUTS += [
    str(paths.metrics_file("work_precision")),
    str(paths.metrics_file("work_precision_wave")),
    str(paths.metrics_file("stability")),
    str(paths.metrics_file("stability_courant")),
    str(paths.metrics_file("sweeps")),
    str(paths.metrics_file("performance")),
    str(paths.metrics_file("economy")),
    str(paths.table_file("work_precision_cheapest")),
    str(paths.table_file("work_precision_orders")),
    str(paths.table_file("stability_same_dt_K1000")),
    str(paths.table_file("stability_courant")),
    str(paths.table_file("sweeps_satisfactory")),
    str(paths.table_file("scaling")),
    str(paths.table_file("economy_cases")),
    str(paths.table_file("economy_cheapest")),
] + figure_inputs(PERF_FIGURES)

localrules:
    perf_figures,


rule perf_work_precision_drag:
    """Error against time and pair updates, every drag scheme, three frozen drag scenes."""
    input:
        "cases/single_dust.yaml",
        "cases/two_streams.yaml",
        SOLVER,
        code=wf.study_code("src/dustysph/studies/work_precision.py"),
    output:
        str(paths.metrics_file("work_precision")),
        str(paths.table_file("work_precision")),
        report_table(str(paths.table_file("work_precision_cheapest")), "perf_work_precision_drag", "Performance"),
        report_table(str(paths.table_file("work_precision_orders")), "perf_work_precision_drag", "Performance"),
        digest=str(paths.digest_file("work_precision_drag")),
    params:
        config=wf.study_config(config, "performance", "work_precision"),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("perf_work_precision_drag")),
    benchmark:
        str(paths.benchmark_file("perf_work_precision_drag"))
    # its CPU times are the x axis of the work-precision charts: run alone (every core), single-threaded
    threads: wf.every_core(workflow)
    resources:
        mem_mb=800,
        runtime=10,
    shell:
        "OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 NUMBA_NUM_THREADS=1"
        " python -m dustysph.studies.work_precision drag --config {params.config:q} --out results > {log} 2>&1"


rule perf_work_precision_wave:
    """The dusty wave, every term on, over a ladder of dt."""
    input:
        "cases/dustywave.yaml",
        SOLVER,
        code=wf.study_code("src/dustysph/studies/work_precision.py"),
    output:
        str(paths.metrics_file("work_precision_wave")),
        str(paths.table_file("work_precision_wave")),
        digest=str(paths.digest_file("work_precision_wave")),
    params:
        config=wf.study_config(config, "performance", "work_precision"),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("perf_work_precision_wave")),
    benchmark:
        str(paths.benchmark_file("perf_work_precision_wave"))
    threads: 1
    resources:
        mem_mb=800,
        runtime=10,
    shell:
        # one BLAS thread per job (threads: 1); the dense eigen-solves here are small
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads}"
        " python -m dustysph.studies.work_precision wave --config {params.config:q} --out results > {log} 2>&1"


rule perf_stability_drag:
    """Explicit Euler boundary, two-stage negative amplification, explicit vs implicit at one dt."""
    input:
        "cases/single_dust.yaml",
        "cases/two_streams.yaml",
        SOLVER,
        code=wf.study_code("src/dustysph/studies/stability.py"),
    output:
        str(paths.metrics_file("stability")),
        str(paths.table_file("stability_explicit_bisection")),
        str(paths.table_file("stability_two_stage_one_pair")),
        str(paths.table_file("stability_two_stage_oscillation")),
        report_table(str(paths.table_file("stability_same_dt_K1000")), "perf_stability", "Performance"),
        digest=str(paths.digest_file("stability_drag")),
    params:
        config=wf.study_config(config, "performance", "stability"),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("perf_stability_drag")),
    threads: 1
    resources:
        mem_mb=800,
        runtime=10,
    shell:
        # one BLAS thread per job (threads: 1); the dense eigen-solves here are small
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads}"
        " python -m dustysph.studies.stability drag --config {params.config:q} --out results > {log} 2>&1"


rule perf_stability_courant:
    """The Courant limit of the predictor-corrector on the wave, drag implicit and explicit."""
    input:
        "cases/dustywave.yaml",
        SOLVER,
        code=wf.study_code("src/dustysph/studies/stability.py"),
    output:
        str(paths.metrics_file("stability_courant")),
        report_table(str(paths.table_file("stability_courant")), "perf_stability", "Performance"),
        digest=str(paths.digest_file("stability_courant")),
    params:
        config=wf.study_config(config, "performance", "stability"),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("perf_stability_courant")),
    threads: 1
    resources:
        mem_mb=800,
        runtime=10,
    shell:
        # one BLAS thread per job (threads: 1); the dense eigen-solves here are small
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads}"
        " python -m dustysph.studies.stability courant --config {params.config:q} --out results > {log} 2>&1"


rule perf_sweeps:
    """Sweeps and pair order at infinite drag; 'two sweeps are satisfactory' in numbers."""
    input:
        "cases/single_dust.yaml",
        "cases/two_streams.yaml",
        SOLVER,
        code=wf.study_code("src/dustysph/studies/sweeps.py"),
    output:
        str(paths.metrics_file("sweeps")),
        str(paths.table_file("sweeps_infinite_drag")),
        report_table(str(paths.table_file("sweeps_satisfactory")), "perf_sweeps", "Performance"),
        digest=str(paths.digest_file("sweeps")),
    params:
        config=wf.study_config(config, "performance", "sweeps"),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("perf_sweeps")),
    threads: 1
    resources:
        mem_mb=800,
        runtime=10,
    shell:
        # one BLAS thread per job (threads: 1); the dense eigen-solves here are small
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads}"
        " python -m dustysph.studies.sweeps run --config {params.config:q} --out results > {log} 2>&1"


rule perf_scaling:
    """Time per step against N (1D to 1e6, 3D to 1e5 per phase), threads, the C loop (dustysph bench drag)."""
    input:
        "cases/two_streams.yaml",
        "src/dustysph/bench.py",
        SOLVER,
        code=wf.study_code("src/dustysph/studies/performance.py"),
    output:
        str(paths.metrics_file("performance")),
        report_table(str(paths.table_file("scaling")), "perf_scaling", "Performance"),
        digest=str(paths.digest_file("performance_scaling")),
    params:
        config=wf.study_config(config, "performance", "scaling"),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("perf_scaling")),
    benchmark:
        str(paths.benchmark_file("perf_scaling"))
    # the published timings: run alone (every core); the colour-group sweep may use them all
    threads: wf.every_core(workflow)
    resources:
        mem_mb=3000,
        runtime=10,
    shell:
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS=1 NUMBA_NUM_THREADS={threads}"
        " python -m dustysph.studies.performance scaling --config {params.config:q} --out results > {log} 2>&1"


rule perf_economy:
    """Every case: physics, particle counts, wall time; the cheapest configuration passing its checks."""
    input:
        expand("cases/{name}.yaml", name=glob_wildcards("cases/{name}.yaml").name),
        expand("report/claims/{name}.yaml", name=glob_wildcards("report/claims/{name}.yaml").name),
        SOLVER,
        code=wf.study_code("src/dustysph/studies/economy.py"),
    output:
        str(paths.metrics_file("economy")),
        report_table(str(paths.table_file("economy_cases")), "perf_economy", "Performance"),
        str(paths.table_file("economy_trials")),
        report_table(str(paths.table_file("economy_cheapest")), "perf_economy", "Performance"),
        digest=str(paths.digest_file("economy")),
    params:
        config=wf.study_config(config, "performance", "economy"),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("perf_economy")),
    benchmark:
        str(paths.benchmark_file("perf_economy"))
    threads: 1
    resources:
        mem_mb=800,
        runtime=10,
    shell:
        # one BLAS thread per job (threads: 1); the dense eigen-solves here are small
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads}"
        " python -m dustysph.studies.economy run --config {params.config:q} --out results > {log} 2>&1"


rule perf_figures:
    """Every figure of the performance studies, from their tables (cheap: one process, kept local)."""
    input:
        str(paths.table_file("work_precision")),
        str(paths.table_file("work_precision_wave")),
        str(paths.metrics_file("stability")),
        str(paths.table_file("stability_explicit_bisection")),
        str(paths.table_file("stability_two_stage_one_pair")),
        str(paths.table_file("stability_two_stage_oscillation")),
        str(paths.metrics_file("sweeps")),
        str(paths.table_file("sweeps_infinite_drag")),
        str(paths.metrics_file("performance")),
        str(paths.table_file("scaling")),
        code=wf.study_code("src/dustysph/studies/performance_figures.py"),
    output:
        figure_outputs(PERF_FIGURES, "perf_figures", "Performance"),
        digest=str(paths.digest_file("performance_figures_all")),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("perf_figures")),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "python -m dustysph.studies.performance_figures all --out results > {log} 2>&1"
