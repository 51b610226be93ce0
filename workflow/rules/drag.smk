# Drag-only tests: Table I (one dust particle) and the two streams (Figs 1, 2).
configfile: "workflow/config/drag.yaml"

TWO_STREAM_RUNS = [
    f"results/runs/two_streams/drag.K={K},drag.scheme={s}/summary.json"
    for K in config["two_streams"]["K"]
    for s in config["two_streams"]["schemes"]
] + [
    f"results/runs/two_streams/drag.K={K},drag.scheme=explicit,drag.sweeps=1/summary.json"
    for K in config["two_streams"]["explicit"]["K"]
]

REPORT_INPUTS += [
    "results/metrics/table1.json",
    "results/tables/table1.csv",
    "results/tables/table1_hypotheses.csv",
    "results/metrics/two_streams.json",
] + figure_inputs(["table1", "two_streams_K10", "two_streams_K1000"])

# Figures are drawn from tables in a second or two: on a cluster, on the submitting node.
localrules:
    table1_figure,
    two_streams_figures,


rule table1:
    """Table I: every variant of the one-particle test, in one process (tiny runs)."""
    input:
        case="cases/single_dust.yaml",
        paper="src/dustysph/data/paper_drag.yaml",
        code="src/dustysph/studies/table1.py",
    output:
        table=report_table("results/tables/table1.csv", "table1", "Drag only"),
        hypotheses=report_table("results/tables/table1_hypotheses.csv", "table1", "Drag only"),
        metrics="results/metrics/table1.json",
    conda:
        "../envs/dustysph.yaml"
    group:
        "drag"
    log:
        "results/logs/table1.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "python -m dustysph.studies.table1 run --case {input.case} --out results > {log} 2>&1"


rule table1_figure:
    input:
        "results/tables/table1.csv",
        code="src/dustysph/studies/table1.py",
    output:
        figure_outputs(["table1"], "table1", "Drag only"),
    conda:
        "../envs/dustysph.yaml"
    log:
        "results/logs/table1_figure.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "python -m dustysph.studies.table1 figure --out results > {log} 2>&1"


rule two_streams_metrics:
    input:
        TWO_STREAM_RUNS,
        case="cases/two_streams.yaml",
        paper="src/dustysph/data/paper_drag.yaml",
        code="src/dustysph/studies/two_streams.py",
    output:
        "results/metrics/two_streams.json",
    conda:
        "../envs/dustysph.yaml"
    group:
        "drag"
    log:
        "results/logs/two_streams_metrics.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "python -m dustysph.studies.two_streams metrics --runs results/runs/two_streams"
        " --case {input.case} --out results > {log} 2>&1"


rule two_streams_figures:
    input:
        [p.replace("summary.json", "particles.csv") for p in TWO_STREAM_RUNS],
        code="src/dustysph/studies/two_streams.py",
    output:
        figure_outputs(["two_streams_K10", "two_streams_K1000"], "two_streams", "Drag only"),
    conda:
        "../envs/dustysph.yaml"
    log:
        "results/logs/two_streams_figures.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "python -m dustysph.studies.two_streams figure --runs results/runs/two_streams --out results > {log} 2>&1"
