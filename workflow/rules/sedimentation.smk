# The falling dust layer (Monaghan 1997, section 7, Figs 4-7): the walls, the layer, the kinematic theories.
# Parameters: config["sedimentation"] (workflow/config/sedimentation.yaml, or --config).

SED_CODE = [
    "src/dustysph/studies/sedimentation.py",
    "src/dustysph/scenes/sedimentation.py",
    "src/dustysph/theory/sedimentation.py",
    "src/dustysph/walls.py",
]
SED_TABLES = [
    str(paths.table_file(f"sedimentation_{name}"))
    for name in ("runs", "summary", "frames", "series", "kynch", "profiles", "gradient")
]
SED_FIGURES = [
    f"sedimentation_{name}" for name in ("fig4", "fig5", "fig6", "fig7", "kynch", "gradient", "walls")
]

REPORT_INPUTS += [
    str(paths.metrics_file("sedimentation")),
    str(paths.metrics_file("sedimentation_walls")),
    str(paths.table_file("sedimentation_summary")),
] + figure_inputs(SED_FIGURES)

localrules:
    sedimentation_figures,


rule sedimentation_layer:
    """Every variant of the falling layer in one process, and both kinematic theories."""
    input:
        SED_CODE,
        SOLVER,
        case=config["sedimentation"]["case"],
        paper="src/dustysph/data/paper_sedimentation.yaml",
    output:
        [report_table(t, "sedimentation_layer", "Dust layer") if t.endswith("_summary.csv") else t for t in SED_TABLES],
        metrics=str(paths.metrics_file("sedimentation")),
        digest=str(paths.digest_file("sedimentation_layer")),
    params:
        config=wf.study_config(config, "sedimentation"),
    conda:
        "../envs/dustysph.yaml"
    group:
        "sedimentation"
    log:
        str(paths.log_file("sedimentation_layer")),
    threads: 1
    resources:
        mem_mb=800,
        runtime=5,
    shell:
        "python -m dustysph.studies.sedimentation layer --config {params.config:q} --out results > {log} 2>&1"


rule sedimentation_walls:
    """The dust-free atmosphere between the walls: hydrostatic ghosts and the alternatives."""
    input:
        SED_CODE,
        SOLVER,
        case=config["sedimentation"]["case"],
    output:
        table=str(paths.table_file("sedimentation_walls")),
        metrics=str(paths.metrics_file("sedimentation_walls")),
        digest=str(paths.digest_file("sedimentation_walls")),
    params:
        config=wf.study_config(config, "sedimentation"),
    conda:
        "../envs/dustysph.yaml"
    group:
        "sedimentation"
    log:
        str(paths.log_file("sedimentation_walls")),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "python -m dustysph.studies.sedimentation walls --config {params.config:q} --out results > {log} 2>&1"


rule sedimentation_figures:
    """Figs 4-7, the kinematic comparison, the gradient and the walls, from the tables only."""
    input:
        SED_TABLES,
        str(paths.table_file("sedimentation_walls")),
        code=wf.study_code("src/dustysph/studies/sedimentation.py"),
    output:
        figure_outputs(SED_FIGURES, "sedimentation_figures", "Dust layer"),
        digest=str(paths.digest_file("sedimentation_figure")),
    params:
        config=wf.study_config(config, "sedimentation"),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("sedimentation_figures")),
    threads: 1
    resources:
        mem_mb=800,
        runtime=5,
    shell:
        "python -m dustysph.studies.sedimentation figure --config {params.config:q} --out results > {log} 2>&1"
