# Drag-only tests: Table I (one dust particle) and the two streams (Figs 1, 2).
# Parameters: config["drag"] (workflow/config/drag.yaml, or --config).
TS = config["drag"]["two_streams"]
two_stream_run = wf.two_stream_run

TWO_STREAM_RUNS = [two_stream_run(K, s) for K in TS["K"] for s in TS["schemes"]] + [
    two_stream_run(K, "explicit", explicit=True) for K in TS["explicit"]["K"]
] + [two_stream_run(K, s, extra=TS["counterfactual"]) for K in TS["K"] for s in ("backward_euler", "two_stage")]
TWO_STREAM_FIGURES = [f"two_streams_K{K}" for K in TS["figures"]]
TWO_STREAM_FIGURE_RUNS = [two_stream_run(K, s).replace("summary.json", "particles.csv")
                          for K in TS["figures"] for s in ("backward_euler", "two_stage")]

REPORT_INPUTS += [
    "results/metrics/table1.json",
    "results/tables/table1.csv",
    "results/tables/table1_hypotheses.csv",
    "results/metrics/two_streams.json",
    "results/tables/two_streams_K.csv",
] + figure_inputs(["table1"] + TWO_STREAM_FIGURES)

# Figures are drawn from tables in a second or two: on a cluster, on the submitting node.
localrules:
    table1_figure,
    two_streams_figures,


rule table1:
    """Table I: every variant of the one-particle test, in one process (tiny runs)."""
    input:
        SOLVER,
        case=config["drag"]["table1"]["case"],
        paper="src/dustysph/data/paper_drag.yaml",
        code="src/dustysph/studies/table1.py",
    output:
        table=report_table("results/tables/table1.csv", "table1", "Drag only"),
        hypotheses=report_table("results/tables/table1_hypotheses.csv", "table1", "Drag only"),
        metrics="results/metrics/table1.json",
        digest="results/digests/table1_run.json",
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
        digest="results/digests/table1_figure.json",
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
        SOLVER,
        case=TS["case"],
        paper="src/dustysph/data/paper_drag.yaml",
        code="src/dustysph/studies/two_streams.py",
    output:
        metrics="results/metrics/two_streams.json",
        table=report_table("results/tables/two_streams_K.csv", "two_streams", "Drag only"),
        digest="results/digests/two_streams_metrics.json",
    params:
        config=wf.study_config(config, "drag", "two_streams"),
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
        " --config {params.config:q} --out results > {log} 2>&1"


rule two_streams_figures:
    input:
        TWO_STREAM_FIGURE_RUNS,
        code="src/dustysph/studies/two_streams.py",
    output:
        figure_outputs(TWO_STREAM_FIGURES, "two_streams", "Drag only"),
        digest="results/digests/two_streams_figure.json",
    params:
        config=wf.study_config(config, "drag", "two_streams"),
    conda:
        "../envs/dustysph.yaml"
    log:
        "results/logs/two_streams_figures.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "python -m dustysph.studies.two_streams figure --runs results/runs/two_streams"
        " --config {params.config:q} --out results > {log} 2>&1"
