# Every study is a declaration (workflow/studies/<name>.yaml, dustysph.studies.declaration); its rules
# are generated here, the same four for every study:
#
#   study_<name>              its measurement: results/metrics/<name>.json and its tables
#   robustness_<name>_<v>     the same measurement under one robustness variation (or several: `split: k`,
#                             robustness_<name>_<v1>__<v2>; or all, for cheap studies)
#   robustness_<name>         the variations joined: results/metrics/robustness_<name>.json
#   figures_<name>            its figures, from its metrics and tables alone (dustysph.plots)
#
# A rule's code is the code it runs (dustysph.codebase): the measurement rules list the engine, the
# study's measurement module and the scenes of its cases with what they import; the figure rules list
# the plotting modules.  So an edit replans what it can change and nothing else.
# `snakemake --config 'studies={large: true}'` runs each declaration's large_runs (larger resolutions);
# `--config '<name>={...}'` overrides a study's parameters (its `config:`).
# A declaration's `resources: {threads_env: {...}}` sets the thread counts the libraries start with
# (OMP, OpenBLAS, numba) in its measure and vary steps: its timings depend on them.

from dustysph.studies import declaration as _declarations

DECLARED = wf.declarations(config)
# Snakemake priorities (a declaration's own lie above both): the timing studies hold every core, so they run
# once no other measurement waits (a 1-core job fits beside a running one, they do not); first, on a fresh
# clone they paid numba's compilation of everything (20 s) with the other core idle. The figures last
# (seconds each), beside the last measurements and after the timing studies'.
EXCLUSIVE, FIGURES_LAST = -5, -10
LARGE = "--large" if config["studies"]["large"] else ""
REPORT_INPUTS += [d["path"] for d in DECLARED.values()]  # the report takes each one's sections

for _name, _decl in DECLARED.items():
    _files = wf.declared_files(_decl)
    _params = wf.study_params(config, _name)
    _code = wf.measure_code(_decl)
    _cases = wf.case_files(_decl)  # (its code names the scenes of its cases: every step reads them)
    _glasses = [str(paths.glass_file(_name, g)) for g in _decl["glasses"]]
    _res = _decl.get("resources", {})
    # snakemake --report: the first section's title, its maths as plain text (dustysph.mathtext)
    _category = wf.plain_title(_decl["report"][0]["title"]) if _decl.get("report") else _name
    # A shell directive's text is evaluated again when its job runs, with the names as the loop left them (the
    # last declaration's), so what differs from study to study reaches the command line through params:
    # its environment (a function of the job's threads) and how its Python starts.
    _env = wf.threads_env_param(_res.get("threads_env", {}))
    _python = "python -m" if _res.get("exclusive") else SERVED  # (the timing studies: their own process)
    REPORT_INPUTS += _files["metrics"] + _files["tables"] + _files["figures"]
    METRICS += _files["metrics"]
    OUTPUTS += _files["metrics"] + _files["tables"] + [_files["digest"]] + _glasses

    _inputs = wf.study_inputs(_decl, DECLARED)  # its cases, files, the metrics it reads, its glasses
    _outputs = _files["metrics"] + [report_table(t, "study", _category) for t in _files["tables"]]

    if _res.get("exclusive"):
        # a timing study: every core, and its own process, whose time and memory Snakemake's sampler records
        # (its benchmark); the other steps print theirs as the last line of their logs
        # (dustysph.records.study_main), as the sampler costs Snakemake's own process a scan of the job's
        # process tree every half second
        rule:
            name:
                f"study_{_name}"
            input:
                _inputs,
                declaration=_decl["path"],
                code=_code,
            output:
                _outputs,
                digest=_files["digest"],
            params:
                config=_params,
                large=LARGE,
                env=_env,
                python=_python,
            priority: EXCLUSIVE
            conda:
                "../envs/dustysph.yaml"
            log:
                _files["log"],
            benchmark:
                _files["benchmark"]
            threads: wf.every_core(workflow)
            resources:
                mem_mb=_res.get("mem_mb", 800),
                runtime=_res.get("runtime", 10),
            shell:
                "{params.env}{params.python} dustysph.studies measure --declaration {input.declaration}"
                " --config {params.config:q} {params.large} --out results > {log} 2>&1"

    else:

        rule:
            name:
                f"study_{_name}"
            input:
                _inputs,
                declaration=_decl["path"],
                code=_code,
            output:
                _outputs,
                digest=_files["digest"],
            params:
                config=_params,
                large=LARGE,
                env=_env,
                python=_python,
            priority: _decl.get("priority", 0)
            conda:
                "../envs/dustysph.yaml"
            log:
                _files["log"],
            threads: 1
            resources:
                mem_mb=_res.get("mem_mb", 800),
                runtime=_res.get("runtime", 10),
            shell:
                "{params.env}{params.python} dustysph.studies measure --declaration {input.declaration}"
                " --config {params.config:q} {params.large} --out results > {log} 2>&1"

    for _glass, _over in _decl["glasses"].items():

        rule:
            name:
                f"glass_{_name}_{_glass}"
            input:
                case=_decl["case"],
                code=wf.study_code("src/dustysph/cli.py"),
            output:
                str(paths.glass_file(_name, _glass)),
            params:
                sets=wf.set_options(_over),
            conda:
                "../envs/dustysph.yaml"
            log:
                str(paths.log_file(f"glass_{_name}_{_glass}")),
            threads: 1
            resources:
                mem_mb=500,
                runtime=10,
            shell:
                "mkdir -p $(dirname {output}) && dustysph glass {input.case} {params.sets} --out {output} > {log} 2>&1"

    if _decl["figures"]:
        # seconds, reading only the study's files: on a cluster, on the submitting node (localrules)
        workflow.localrules(f"figures_{_name}")
        OUTPUTS += _files["figures"] + [str(paths.digest_file(f"figures_{_name}"))]

        rule:
            name:
                f"figures_{_name}"
            input:
                _files["metrics"],
                _files["tables"],
                [str(paths.PAPER_DATA.relative_to(paths.ROOT) / f"paper_{t}.yaml") for t in _decl["paper"]],
                declaration=_decl["path"],
                code=wf.plot_code(_decl),
            output:
                figure_outputs(sorted(_decl["figures"]), "study", _category),
                digest=str(paths.digest_file(f"figures_{_name}")),
            params:
                config=_params,
                large=LARGE,
            conda:
                "../envs/dustysph.yaml"
            log:
                str(paths.log_file(f"figures_{_name}")),
            # seconds each: after the long jobs, filling the cores at the end (longest jobs first)
            priority: FIGURES_LAST
            threads: 1
            resources:
                mem_mb=500,
                runtime=5,
            shell:
                f"{SERVED} dustysph.plots --declaration {{input.declaration}} --config {{params.config:q}}"
                " {params.large} --out results > {log} 2>&1"

    # Its robustness (its `robustness:` block, dustysph.studies.variations): the measurement rerun under
    # each variation, one job per variation (or per `split: k` variations) so that the cores share them,
    # then joined (robustness_<name>); or, with `split: false` (cheap studies), one job robustness_<name>
    # that reruns all and joins them.
    if "robustness" in _decl:
        _variations = list(_decl["robustness"]["variations"])
        _jobs = _declarations.jobs(_decl)  # [(variations of one job), ...], or None: one job for all
        _split = _jobs is not None
        _joined = str(paths.metrics_file(f"robustness_{_name}"))
        REPORT_INPUTS += [_joined]
        METRICS += [_joined]
        OUTPUTS += [str(paths.robustness_part(_name, v)) for v in _variations]
        OUTPUTS += [str(paths.digest_file(_declarations.job_step(_name, j))) for j in _jobs or []]
        OUTPUTS += [_joined, str(paths.digest_file(f"robustness_{_name}"))]

        for _job in _jobs or [None]:
            _step = _declarations.job_step(_name, _job) if _job else f"robustness_{_name}"

            rule:
                name:
                    _step
                input:
                    wf.study_inputs(_decl, DECLARED, robustness=True),
                    declaration=_decl["path"],
                    code=_code,
                output:
                    parts=[str(paths.robustness_part(_name, v)) for v in (_job or _variations)],
                    metrics=[] if _job else _joined,
                    digest=str(paths.digest_file(_step)),
                params:
                    config=_params,
                    large=LARGE,
                    variation=",".join(_job) if _job else "all",
                    env=_env,
                    python=_python,
                priority: _decl["robustness"].get("priority", 0)
                conda:
                    "../envs/dustysph.yaml"
                log:
                    str(paths.log_file(_step)),
                threads: 1
                resources:
                    mem_mb=_res.get("mem_mb", 800),
                    runtime=_res.get("runtime", 10),
                shell:
                    "{params.env}{params.python} dustysph.studies vary --declaration {input.declaration}"
                    " --variation {params.variation}"
                    " --config {params.config:q} {params.large} --out results > {log} 2>&1"

        if _split:

            rule:
                name:
                    f"robustness_{_name}"
                input:
                    [str(paths.robustness_part(_name, v)) for v in _variations],
                    _cases,
                    declaration=_decl["path"],
                    code=_code,
                output:
                    metrics=_joined,
                    digest=str(paths.digest_file(f"robustness_{_name}")),
                params:
                    config=_params,
                    large=LARGE,
                # as its parts: a study reading this one's robustness (remedies reads dustywave_dims') waits
                # for it, and a priority-0 join ran last of all
                priority: _decl["robustness"].get("priority", 0)
                conda:
                    "../envs/dustysph.yaml"
                log:
                    str(paths.log_file(f"robustness_{_name}")),
                threads: 1
                resources:
                    mem_mb=500,
                    runtime=2,
                shell:
                    f"{SERVED} dustysph.studies merge --declaration {{input.declaration}} --config {{params.config:q}}"
                    " {params.large} --out results > {log} 2>&1"
