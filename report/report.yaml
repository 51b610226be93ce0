# The report: its title, introduction, and the order of the topic sections.
# Each topic keeps its sections in report/sections/<topic>.yaml and its claims
# in report/claims/<topic>.yaml.  Every number in the text is read from
# results/metrics/*.json by a Jinja2 expression, never typed.
layout: tables.yaml   # how each table is shown: columns, headers with units, appendix
title: "dustysph: a verification of Monaghan (1997), Implicit SPH Drag and Dusty Gas Dynamics"
introduction:
  - >-
    This report reruns every test of J. J. Monaghan, *Implicit SPH drag and dusty gas dynamics*,
    J. Comput. Phys. 138, 801–820 (1997), with the dustysph solver, and sets each of the paper's
    claims beside theory computed by code and our own numbers, with a verdict on a ladder: reproduced
    (within tolerance), explained (the same measurement with one named choice changed recovers the
    paper's value within the same tolerance), refuted (an independent model computed by the suite
    predicts our value and contradicts the paper's number or its stated cause) or not reproduced. Each
    verdict is rerun under the choices the paper leaves open and under refinement of dt and N; a verdict
    that changes under any of them is marked fragile. The paper's reported numbers are kept in data
    files labelled as the paper's (src/dustysph/data/paper_*.yaml). Every measured or computed number
    quoted in this text is read from the files the workflow generated; the set-up parameters are those
    of the case files.
  - >-
    Where the paper leaves a choice open (gas placement, how the phases interleave, the pair order,
    η, boundaries, the viscosity), the case files in cases/ name the choice, and the sections below
    say which choice was made and measure its effect where it matters.
sections:
  - declared: ../workflow/studies   # the report sections of the declared studies (workflow/studies/*.yaml)
