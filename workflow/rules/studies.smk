# Declared studies: one rule per study declaration, workflow/studies/<name>.yaml (read by
# dustysph.workflow.declarations).  A declaration names the module that runs it (the generic
# scene study by default), the case and runs, the files it writes and the report sections it
# brings, so a new study - a new scene's - adds a declaration and changes no rule.
# `snakemake --config 'studies={large: true}'` runs each declaration's large_runs (larger resolutions)
# in place of the runs of the same label (workflow/config/studies.yaml).

DECLARED = wf.declarations()
REPORT_INPUTS += [d["path"] for d in DECLARED.values()]  # the report takes each one's section

for _name, _decl in DECLARED.items():
    _files = wf.declared_files(_decl)
    REPORT_INPUTS += _files["metrics"] + _files["tables"] + _files["figures"]

    rule:
        name:
            f"study_{_name}"
        input:
            SOLVER,
            _decl["inputs"],
            [_decl["case"]] if "case" in _decl else [],
            declaration=_decl["path"],
            code=_files["code"],
        output:
            _files["metrics"],
            [report_table(t, "study", "Declared studies") for t in _files["tables"]],
            figure_outputs(_decl["outputs"]["figures"], "study", "Declared studies"),
            digest=_files["digest"],
        params:
            module=_decl["module"],
            large="--large" if config["studies"]["large"] else "",
        conda:
            "../envs/dustysph.yaml"
        log:
            _files["log"],
        threads: 1
        resources:
            mem_mb=800,
            runtime=10,
        shell:
            "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads}"
            " python -m {params.module} --declaration {input.declaration} {params.large} --out results > {log} 2>&1"
