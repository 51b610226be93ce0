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
    "results/metrics/work_precision.json",
    "results/metrics/work_precision_wave.json",
    "results/metrics/stability.json",
    "results/metrics/stability_courant.json",
    "results/metrics/sweeps.json",
    "results/metrics/performance.json",
    "results/metrics/economy.json",
    "results/tables/work_precision_cheapest.csv",
    "results/tables/work_precision_orders.csv",
    "results/tables/stability_same_dt_K1000.csv",
    "results/tables/stability_courant.csv",
    "results/tables/sweeps_satisfactory.csv",
    "results/tables/scaling.csv",
    "results/tables/economy_cases.csv",
    "results/tables/economy_cheapest.csv",
] + figure_inputs(PERF_FIGURES)

localrules:
    perf_figures,


rule perf_work_precision_drag:
    """Error against time and pair updates, every drag scheme, three frozen drag scenes."""
    input:
        "cases/single_dust.yaml",
        "cases/two_streams.yaml",
        SOLVER,
        code="src/dustysph/studies/work_precision.py",
    output:
        "results/metrics/work_precision.json",
        "results/tables/work_precision.csv",
        report_table("results/tables/work_precision_cheapest.csv", "perf_work_precision_drag", "Performance"),
        report_table("results/tables/work_precision_orders.csv", "perf_work_precision_drag", "Performance"),
        digest="results/digests/work_precision_drag.json",
    params:
        config=wf.study_config(config, "performance", "work_precision"),
    conda:
        "../envs/dustysph.yaml"
    log:
        "results/logs/perf_work_precision_drag.log",
    benchmark:
        "results/benchmarks/perf_work_precision_drag.tsv"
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
        code="src/dustysph/studies/work_precision.py",
    output:
        "results/metrics/work_precision_wave.json",
        "results/tables/work_precision_wave.csv",
        digest="results/digests/work_precision_wave.json",
    params:
        config=wf.study_config(config, "performance", "work_precision"),
    conda:
        "../envs/dustysph.yaml"
    log:
        "results/logs/perf_work_precision_wave.log",
    benchmark:
        "results/benchmarks/perf_work_precision_wave.tsv"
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
        code="src/dustysph/studies/stability.py",
    output:
        "results/metrics/stability.json",
        "results/tables/stability_explicit_bisection.csv",
        "results/tables/stability_two_stage_one_pair.csv",
        "results/tables/stability_two_stage_oscillation.csv",
        report_table("results/tables/stability_same_dt_K1000.csv", "perf_stability", "Performance"),
        digest="results/digests/stability_drag.json",
    params:
        config=wf.study_config(config, "performance", "stability"),
    conda:
        "../envs/dustysph.yaml"
    log:
        "results/logs/perf_stability_drag.log",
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
        code="src/dustysph/studies/stability.py",
    output:
        "results/metrics/stability_courant.json",
        report_table("results/tables/stability_courant.csv", "perf_stability", "Performance"),
        digest="results/digests/stability_courant.json",
    params:
        config=wf.study_config(config, "performance", "stability"),
    conda:
        "../envs/dustysph.yaml"
    log:
        "results/logs/perf_stability_courant.log",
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
        code="src/dustysph/studies/sweeps.py",
    output:
        "results/metrics/sweeps.json",
        "results/tables/sweeps_infinite_drag.csv",
        report_table("results/tables/sweeps_satisfactory.csv", "perf_sweeps", "Performance"),
        digest="results/digests/sweeps.json",
    params:
        config=wf.study_config(config, "performance", "sweeps"),
    conda:
        "../envs/dustysph.yaml"
    log:
        "results/logs/perf_sweeps.log",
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
        code="src/dustysph/studies/performance.py",
    output:
        "results/metrics/performance.json",
        report_table("results/tables/scaling.csv", "perf_scaling", "Performance"),
        digest="results/digests/performance_scaling.json",
    params:
        config=wf.study_config(config, "performance", "scaling"),
    conda:
        "../envs/dustysph.yaml"
    log:
        "results/logs/perf_scaling.log",
    benchmark:
        "results/benchmarks/perf_scaling.tsv"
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
        code="src/dustysph/studies/economy.py",
    output:
        "results/metrics/economy.json",
        report_table("results/tables/economy_cases.csv", "perf_economy", "Performance"),
        "results/tables/economy_trials.csv",
        report_table("results/tables/economy_cheapest.csv", "perf_economy", "Performance"),
        digest="results/digests/economy.json",
    params:
        config=wf.study_config(config, "performance", "economy"),
    conda:
        "../envs/dustysph.yaml"
    log:
        "results/logs/perf_economy.log",
    benchmark:
        "results/benchmarks/perf_economy.tsv"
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
        "results/tables/work_precision.csv",
        "results/tables/work_precision_wave.csv",
        "results/metrics/stability.json",
        "results/tables/stability_explicit_bisection.csv",
        "results/tables/stability_two_stage_one_pair.csv",
        "results/tables/stability_two_stage_oscillation.csv",
        "results/metrics/sweeps.json",
        "results/tables/sweeps_infinite_drag.csv",
        "results/metrics/performance.json",
        "results/tables/scaling.csv",
        code="src/dustysph/studies/performance_figures.py",
    output:
        figure_outputs(PERF_FIGURES, "perf_figures", "Performance"),
        digest="results/digests/performance_figures_all.json",
    conda:
        "../envs/dustysph.yaml"
    log:
        "results/logs/perf_figures.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "python -m dustysph.studies.performance_figures all --out results > {log} 2>&1"
