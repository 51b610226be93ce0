# The claims verdicts, the provenance record, and the HTML and PDF reports.
import json

OUTPUTS += [str(paths.provenance_file()), str(paths.claims_file()), str(paths.digest_file("claims")),
            str(paths.digest_file("report"))]


# Seconds each, reading only files: on a cluster, on the submitting node.
localrules:
    provenance,
    claims,
    report,


rule provenance:
    """Git commit, versions, solver source; the commit and source of every run and study the report rests
    on (warnings where a commit differs; a different solver source fails: a stale result)."""
    input:
        REPORT_INPUTS,
        code=wf.study_code("src/dustysph/studies/provenance.py"),
    output:
        str(paths.provenance_file()),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("provenance")),
    params:
        # the config keys --config or --configfile changed (the report's header shows them)
        overrides=json.dumps(wf.config_overrides(config), sort_keys=True),
    threads: 1
    resources:
        mem_mb=300,
        runtime=2,
    shell:
        f"{SERVED} dustysph.studies.provenance --results results --overrides {{params.overrides:q}} --out {{output}}"
        " > {log} 2>&1"


rule claims:
    """Every claim judged on the verdict ladder, after verifying the chain of digests (dustysph.chain)."""
    input:
        METRICS,  # the measurements alone: restyling a figure does not rejudge a claim
        expand("report/claims/{name}.yaml", name=glob_wildcards("report/claims/{name}.yaml").name),
        "src/dustysph/data/choices.yaml",
        code=wf.study_code("src/dustysph/claims.py", "src/dustysph/chain.py"),
    output:
        csv=report(str(paths.claims_file()), caption="../report/claims.rst", category="Report"),
        digest=str(paths.digest_file("claims")),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("claims")),
    threads: 1
    resources:
        mem_mb=300,
        runtime=2,
    shell:
        f"{SERVED} dustysph.claims --claims report/claims --metrics results/metrics --out {{output.csv}}"
        " --verify results > {log} 2>&1"


rule report:
    """Both reports from the same generated data: Jinja2 HTML and Typst PDF."""
    input:
        REPORT_INPUTS,
        str(paths.provenance_file()),
        "report/report.yaml",
        "report/tables.yaml",
        "report/references.yaml",
        "report/build.py",
        "report/templates/report.html.j2",
        "report/templates/report.typ.j2",
        expand("report/claims/{name}.yaml", name=glob_wildcards("report/claims/{name}.yaml").name),
        code=wf.study_code("src/dustysph/chain.py", "report/build.py", "src/dustysph/plots/glance.py"),
        verdicts=str(paths.claims_file()),  # the summary at a glance counts them
    output:
        html=report("report/dustysph.html", caption="../report/report.rst", category="Report"),
        pdf=report("report/dustysph.pdf", caption="../report/report.rst", category="Report"),
        digest=str(paths.digest_file("report")),
    conda:
        "../envs/dustysph.yaml"
    log:
        str(paths.log_file("report")),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    shell:
        f"{SERVED} dustysph.chain verify results --before-report > {{log}} 2>&1 &&"
        f" {SERVED} report/build.py --manifest report/report.yaml --claims report/claims"
        " --metrics results/metrics --provenance results/provenance.json --verdicts {input.verdicts}"
        " --html {output.html} --pdf {output.pdf} --root . --build-dir results/report-build --seal results >> {log} 2>&1"
