# Robustness of the verdicts (issue 9): each claim's measurement rerun under the choices the paper
# leaves open and under refinement, by the topic's own measurement code with the variation's --set
# overrides (workflow/config/robustness.yaml).  One rule per topic, so that they run in parallel.


ROBUSTNESS_CODE = {
    "drag": ["src/dustysph/studies/two_streams.py"],
    "waves": WAVES_CODE,
}
ROBUSTNESS_CASES = {
    "drag": [config["drag"]["two_streams"]["case"]],
    "waves": [config["waves"]["pulse"]["case"], config["waves"]["dispersion"]["case"]],
}

REPORT_INPUTS += expand(str(paths.metrics_file("robustness_{topic}")), topic=ROBUSTNESS_CODE)


rule robustness_part:
    """Reruns of one topic's claim measurements under the variations of one part (choices, refinement)."""
    input:
        SOLVER,
        lambda wc: ROBUSTNESS_CODE[wc.topic],
        lambda wc: ROBUSTNESS_CASES[wc.topic],
        code=wf.study_code("src/dustysph/studies/robustness.py"),
    output:
        part=str(paths.robustness_part("{topic}", "{part}")),
        digest=str(paths.digest_file("robustness_{topic}_{part}")),
    wildcard_constraints:
        topic="drag|waves",
        part="choices|refinement",
    params:
        config=lambda wc: wf.robustness_config(config, wc.topic),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("robustness_{topic}_{part}")),
    threads: 1
    resources:
        mem_mb=800,
        runtime=10,
    shell:
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads}"
        " python -m dustysph.studies.robustness run {wildcards.topic} --part {wildcards.part}"
        " --config {params.config:q} --out results > {log} 2>&1"


rule robustness:
    """One topic's robustness metrics: its parts joined, checked against the declaration."""
    input:
        expand(str(paths.robustness_part("{{topic}}", "{part}")), part=("choices", "refinement")),
        code=wf.study_code("src/dustysph/studies/robustness.py"),
    output:
        metrics=str(paths.metrics_file("robustness_{topic}")),
        digest=str(paths.digest_file("robustness_{topic}")),
    wildcard_constraints:
        topic="drag|waves",
    params:
        config=lambda wc: wf.robustness_config(config, wc.topic),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("robustness_{topic}")),
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    shell:
        "python -m dustysph.studies.robustness merge {wildcards.topic} --config {params.config:q} --out results"
        " > {log} 2>&1"
