# Fixture manifest: the same format as report/report.yaml.
layout: layout.yaml
title: "Implicit SPH drag and dusty gas dynamics — fixture report"
introduction:
  - >-
    This fixture checks the report builder. Every number in the text is read
    from the metrics files, e.g. dt = {{ m['table1']['dt'] | fmt }} and
    K = {{ m.table1.K[1] }}.
  - "Markup characters must survive: #hash, \\$dollar, [brackets], <angle>, @at, a_b, 2*3 = 6 and // slashes."
sections:
  - id: drag-one-particle
    title: "One dust particle (Table I)"
    paragraphs:
      - >-
        With K = {{ m.table1.K[1] }} the *two-stage* scheme gives
        v = {{ m.table1.two_stage_k0p1[1] | fmt(4) }} after three steps, against
        $e^{-t/\tau}$ = {{ m.table1.exact_k0p1_step3 | fmt(4) }} with
        $t_\mathrm{s}$ the stopping time; pairs are swept {{ m.table1.pair_order }}.
    tables:
      - path: tables/table1_k0p1.csv
        caption: "Table I, K = {{ m.table1.K[1] }}: the paper's columns and ours."
      - path: tables/long.csv
        caption: "Twenty runs, more than fit a page of text: the appendix."
      - path: tables/wide.csv
        caption: "Fifteen columns, wider than the text: split."
  - id: waves
    title: "Waves in a dusty gas"
    paragraphs:
      - >-
        For the stated parameters (7.2) gives c = {{ m.waves.c_theory_infinite_drag_stated | fmt }}
        and the solver {{ m.waves.c_measured_stated | fmt }}, with h/Δx = {{ m.waves.h_over_dx }}.
    figures:
      - path: figures/wave_profile.svg
        caption: "The initial velocity perturbation, {{ m.waves.n_particles }} particles."
  - id: dust-layer
    title: "A dust layer settling through an isothermal atmosphere"
    paragraphs:
      - >-
        ΔV = {{ m.layer.delta_v_theory | fmt }} from (7.6); the layer moves as a unit:
        {{ m.layer.moves_as_unit }}. Small numbers print as {{ 0.000012345 | fmt }} and large
        ones as {{ 123456789 | fmt(2) }}; the gas density gradient inside is {{ m.layer.grad_inside | fmt(3) }}.
