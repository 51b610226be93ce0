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
            code=wf.study_code(*_files["code"]),
        output:
            _files["metrics"],
            [report_table(t, "study", "Declared studies") for t in _files["tables"]],
            figure_outputs(_decl["outputs"]["figures"], "study", "Declared studies"),
            digest=_files["digest"],
        params:
            module=_decl["module"],
            large="--large" if config["studies"]["large"] else "",
        priority: _decl.get("priority", 0)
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

    # The study's robustness (its `robustness:` block, dustysph.studies.variations): its measurement
    # rerun under each variation, one job per variation so that the cores share them, then joined
    # into results/metrics/robustness_<name>.json for the claims' robustness and convergence columns.
    if "robustness" in _decl:
        _variations = list(_decl["robustness"]["variations"])
        _rob_code = wf.study_code(*_files["code"], "src/dustysph/studies/variations.py")
        REPORT_INPUTS += [str(paths.metrics_file(f"robustness_{_name}"))]

        _split = _decl["robustness"].get("split", True)  # one job per variation, or one for all

        rule:
            name:
                f"robustness_{_name}_variation"
            input:
                SOLVER,
                _decl["robustness"].get("inputs", []),
                [_decl["case"]] if "case" in _decl else [],
                declaration=_decl["path"],
                code=_rob_code,
            output:
                part=str(paths.robustness_part(_name, "{variation}")) if _split
                else [str(paths.robustness_part(_name, v)) for v in _variations],
                digest=str(paths.digest_file(f"robustness_{_name}_{{variation}}" if _split else f"robustness_{_name}_all")),
            wildcard_constraints:
                variation="|".join(_variations),
            params:
                large="--large" if config["studies"]["large"] else "",
                variation=(lambda wc: wc.variation) if _split else "all",
            priority: _decl["robustness"].get("priority", 0)
            conda:
                "../envs/dustysph.yaml"
            log:
                str(paths.log_file(f"robustness_{_name}_{{variation}}" if _split else f"robustness_{_name}_all")),
            threads: 1
            resources:
                mem_mb=800,
                runtime=10,
            shell:
                "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads}"
                " python -m dustysph.studies.variations run --declaration {input.declaration}"
                " --variation {params.variation} {params.large} --out results > {log} 2>&1"

        rule:
            name:
                f"robustness_{_name}"
            input:
                [str(paths.robustness_part(_name, v)) for v in _variations],
                declaration=_decl["path"],
                code=_rob_code,
            output:
                metrics=str(paths.metrics_file(f"robustness_{_name}")),
                digest=str(paths.digest_file(f"robustness_{_name}")),
            params:
                large="--large" if config["studies"]["large"] else "",
            conda:
                "../envs/dustysph.yaml"
            log:
                str(paths.log_file(f"robustness_{_name}")),
            threads: 1
            resources:
                mem_mb=500,
                runtime=2,
            shell:
                "python -m dustysph.studies.variations merge --declaration {input.declaration} {params.large}"
                " --out results > {log} 2>&1"
