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
    "results/metrics/waves.json",
    "results/metrics/waves_dispersion.json",
    "results/tables/waves_pulse_summary.csv",
    "results/tables/waves_dispersion_summary.csv",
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
        metrics="results/metrics/waves.json",
        table="results/tables/waves_pulse.csv",
        summary=report_table("results/tables/waves_pulse_summary.csv", "waves_pulse", "Waves"),
        profiles="results/tables/waves_fig3.csv",
        digest="results/digests/waves_pulse.json",
    params:
        config=wf.study_config(config, "waves"),
    conda:
        "../envs/dustysph.yaml"
    group:
        "waves"
    log:
        "results/logs/waves_pulse.log",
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
        metrics="results/metrics/waves_dispersion.json",
        table="results/tables/waves_dispersion.csv",
        summary=report_table("results/tables/waves_dispersion_summary.csv", "waves_dispersion", "Waves"),
        theory="results/tables/waves_dispersion_theory.csv",
        digest="results/digests/waves_dispersion.json",
    params:
        config=wf.study_config(config, "waves"),
    conda:
        "../envs/dustysph.yaml"
    group:
        "waves"
    log:
        "results/logs/waves_dispersion.log",
    threads: 1
    resources:
        mem_mb=600,
        runtime=5,
    shell:
        "python -m dustysph.studies.waves dispersion --config {params.config:q} --out results > {log} 2>&1"


rule waves_figures:
    """The wave figures, drawn from the tables alone (restyling reruns no simulation)."""
    input:
        "results/tables/waves_pulse.csv",
        "results/tables/waves_fig3.csv",
        "results/tables/waves_dispersion.csv",
        "results/tables/waves_dispersion_theory.csv",
        paper="src/dustysph/data/paper_waves.yaml",
        code="src/dustysph/studies/waves.py",
    output:
        figure_outputs(WAVES_FIGURES, "waves_figures", "Waves"),
        digest="results/digests/waves_figures.json",
    conda:
        "../envs/dustysph.yaml"
    log:
        "results/logs/waves_figures.log",
    threads: 1
    resources:
        mem_mb=600,
        runtime=5,
    shell:
        "python -m dustysph.studies.waves figures --out results > {log} 2>&1"
