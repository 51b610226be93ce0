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
    claims beside theory computed by code and our own numbers, with a verdict: reproduced, explained
    (the difference is understood and a second measurement shows why) or not reproduced.
    The paper's reported numbers are kept in data files labelled as the paper's
    (src/dustysph/data/paper_*.yaml). Every number quoted in this text is read from the files the
    workflow generated.
  - >-
    Where the paper leaves a choice open (gas placement, how the phases interleave, the pair order,
    η, boundaries, the viscosity), the case files in cases/ name the choice, and the sections below
    say which choice was made and measure its effect where it matters.
sections:
  - include: sections/drag.yaml
  - include: sections/waves.yaml
  - include: sections/sedimentation.yaml
  - include: sections/performance.yaml
