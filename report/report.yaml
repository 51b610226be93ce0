# The report: its title, its introduction, and where its sections come from (each declared
# study's `report:` in workflow/studies/<name>.yaml); the claims are in report/claims/<topic>.yaml.
# Every number in the text is read from results/metrics/*.json by a Jinja2 expression, never typed.
layout: tables.yaml   # how each table is shown: columns, headers with units, appendix
references: references.yaml   # the works cited, by key: [@key], @key, {@key}
title: "dustysph: a verification of Monaghan (1997), Implicit SPH Drag and Dusty Gas Dynamics"
introduction:
  - >-
    This report reruns every test of @monaghan1997, *Implicit SPH drag and dusty gas dynamics*,
    with the dustysph solver, and sets each of the paper's
    claims beside theory computed by code and our own numbers, with a verdict judged in this order.
    *Reproduced*: our value is within the claim's tolerance of the reference. *Refuted*: an independent
    model computed by the suite, never fed with the run's own result, predicts our value and
    contradicts the paper's number or its stated cause. *Explained*: the same measurement with one
    choice the paper leaves open changed (a counterfactual; the choices and which of them the paper
    states are listed in src/dustysph/data/choices.yaml) recovers the paper's value within the same
    tolerance; changing the method, a condition the claim states or a rule the paper states is shown
    as evidence and explains nothing. Otherwise *not reproduced*. Each verdict is rerun under the
    choices the paper leaves open and under refinement of $\mathrm{d}t$ and $N$: a verdict that changes under one
    that enters is *fragile*, and a rerun that leaves the value bit-identical "does not enter". Where
    a claim's number depends on a resolution choice it is scanned ($h/\Delta x \in \{1, 1.2, 1.5, 2\}$), and the
    verdict says where it holds; a value reproduced only at the claim's own $h/\Delta x$ rests on errors that
    cancel, and is not reproduced, where the SPH equations themselves (no time stepping) miss there or,
    where those are not computed, where the deviation from the reference changes sign across that
    $h/\Delta x$; otherwise it holds there only, and the verdict says so. An order of
    convergence is observed over at least five levels refined by 2, and a claimed order holds only if
    the last two observed orders meet it. The paper's reported numbers are kept in data files labelled
    as the paper's (src/dustysph/data/paper_*.yaml). Every measured or computed number quoted in this
    text is read from the files the workflow generated; the set-up parameters are those of the case
    files.
  - >-
    Where the paper leaves a choice open (gas placement, how the phases interleave, the pair order,
    $\eta$, boundaries, the viscosity), the case files in cases/ name the choice, and the sections below
    say which choice was made and measure its effect where it matters.
sections:
  - declared: ../workflow/studies   # the report sections of the declared studies (workflow/studies/*.yaml)
