# The wave test (Monaghan 1997, section 7, Fig. 3) and the dusty-wave dispersion study.
# Parameters: config["waves"] (workflow/config/waves.yaml, or --config).

WAVES_CODE = [
    "src/dustysph/studies/waves.py",
    "src/dustysph/studies/waves_linear.py",
    "src/dustysph/scenes/waves.py",
    "src/dustysph/scenes/dustywave.py",
    "src/dustysph/theory/waves.py",
]

WAVES_FIGURES = ["waves_fig3", "waves_pulse_speed", "waves_dispersion", "waves_overdamping"]

REPORT_INPUTS += [
    str(paths.metrics_file("waves")),
    str(paths.metrics_file("waves_dispersion")),
    str(paths.table_file("waves_pulse_summary")),
    str(paths.table_file("waves_dispersion_summary")),
] + figure_inputs(WAVES_FIGURES)

localrules:
    waves_figures,


rule waves_pulse:
    """Fig. 3: the Gaussian pulse, stated and consistent parameters, over h/dx and the box length."""
    input:
        WAVES_CODE,
        SOLVER,
        case=config["waves"]["pulse"]["case"],
        paper="src/dustysph/data/paper_waves.yaml",
    output:
        metrics=str(paths.metrics_file("waves")),
        table=str(paths.table_file("waves_pulse")),
        summary=report_table(str(paths.table_file("waves_pulse_summary")), "waves_pulse", "Waves"),
        profiles=str(paths.table_file("waves_fig3")),
        digest=str(paths.digest_file("waves_pulse")),
    params:
        config=wf.study_config(config, "waves"),
    conda:
        "../envs/dustysph.yaml"
    group:
        "waves"
    log:
        str(paths.log_file("waves_pulse")),
    threads: 1
    resources:
        mem_mb=600,
        runtime=5,
    shell:
        "python -m dustysph.studies.waves pulse --config {params.config:q} --out results > {log} 2>&1"


rule waves_dispersion:
    """Phase speed and damping of the periodic dusty wave against K, at each resolution."""
    input:
        WAVES_CODE,
        SOLVER,
        case=config["waves"]["dispersion"]["case"],
    output:
        metrics=str(paths.metrics_file("waves_dispersion")),
        table=str(paths.table_file("waves_dispersion")),
        summary=report_table(str(paths.table_file("waves_dispersion_summary")), "waves_dispersion", "Waves"),
        theory=str(paths.table_file("waves_dispersion_theory")),
        digest=str(paths.digest_file("waves_dispersion")),
    params:
        config=wf.study_config(config, "waves"),
    conda:
        "../envs/dustysph.yaml"
    group:
        "waves"
    log:
        str(paths.log_file("waves_dispersion")),
    threads: 1
    resources:
        mem_mb=600,
        runtime=5,
    shell:
        "python -m dustysph.studies.waves dispersion --config {params.config:q} --out results > {log} 2>&1"


rule waves_figures:
    """The wave figures, drawn from the tables alone (restyling reruns no simulation)."""
    input:
        str(paths.table_file("waves_pulse")),
        str(paths.table_file("waves_fig3")),
        str(paths.table_file("waves_dispersion")),
        str(paths.table_file("waves_dispersion_theory")),
        paper="src/dustysph/data/paper_waves.yaml",
        code=wf.study_code("src/dustysph/studies/waves.py"),
    output:
        figure_outputs(WAVES_FIGURES, "waves_figures", "Waves"),
        digest=str(paths.digest_file("waves_figures")),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("waves_figures")),
    threads: 1
    resources:
        mem_mb=600,
        runtime=5,
    shell:
        "python -m dustysph.studies.waves figures --out results > {log} 2>&1"
