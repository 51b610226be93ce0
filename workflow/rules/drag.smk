# Drag-only tests: the two streams (Figs 1, 2); Table I is a declared study (workflow/studies/table1.yaml).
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
    str(paths.metrics_file("two_streams")),
    str(paths.table_file("two_streams_K")),
] + figure_inputs(TWO_STREAM_FIGURES)

# Figures are drawn from tables in a second or two: on a cluster, on the submitting node.
localrules:
    two_streams_figures,


rule two_streams_metrics:
    input:
        TWO_STREAM_RUNS,
        SOLVER,
        case=TS["case"],
        paper="src/dustysph/data/paper_drag.yaml",
        code=wf.study_code("src/dustysph/studies/two_streams.py"),
    output:
        metrics=str(paths.metrics_file("two_streams")),
        table=report_table(str(paths.table_file("two_streams_K")), "two_streams", "Drag only"),
        digest=str(paths.digest_file("two_streams_metrics")),
    params:
        config=wf.study_config(config, "drag", "two_streams"),
    conda:
        "../envs/dustysph.yaml"
    group:
        "drag"
    log:
        str(paths.log_file("two_streams_metrics")),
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
        code=wf.study_code("src/dustysph/studies/two_streams.py"),
    output:
        figure_outputs(TWO_STREAM_FIGURES, "two_streams", "Drag only"),
        digest=str(paths.digest_file("two_streams_figure")),
    params:
        config=wf.study_config(config, "drag", "two_streams"),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("two_streams_figures")),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "python -m dustysph.studies.two_streams figure --runs results/runs/two_streams"
        " --config {params.config:q} --out results > {log} 2>&1"
