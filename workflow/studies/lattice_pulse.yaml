# The pulse of the wave test (cases/waves.yaml at the consistent parameters theta_g = 0.99, theta_d = 0.01,
# for which (7.2) gives the paper's 0.712) over h/dx, beside the same pulse under the linearised SPH
# equations on its lattice (theory.lattice, tracked by the scene's own pulse_track): whether the
# speed's agreement with (7.2) at the paper's h = 1.3 dx rests on the lattice (issue 20).
order: 175
description: "The pulse speed of the wave test over h/Δx, against (7.2) and the linearised SPH operator on the lattice."
measure: dustysph.studies.lattice_pulse
plots: dustysph.plots.lattice
case: cases/waves.yaml
grids:
  pulse:
    label: "pulse_n100_h{h}"
    set: {gas.theta: 0.99, dust.theta: 0.01, time.t_end: 1.1}
    axes:
      h: {key: kernel.h_factor, values: {"1p0": 1.0, "1p1": 1.1, "1p2": 1.2, "1p3": 1.3, "1p5": 1.5, "2p0": 2.0}}
figures:
  lattice_pulse: {series: [pulse]}
report:
  - id: lattice-pulse
    title: "The wave test's pulse over $h/\\Delta x$"
    paragraphs:
      - >-
        The pulse of the wave test at the parameters for which (7.2) gives the paper's value
        ({{ m.lattice_pulse.pulse_n100_h1p3__c_infinite_drag | fmt(4) }}) moves at
        {{ m.lattice_pulse.pulse_n100_h1p0__pulse_speed | fmt(3) }}, {{ m.lattice_pulse.pulse_n100_h1p1__pulse_speed | fmt(3) }},
        {{ m.lattice_pulse.pulse_n100_h1p2__pulse_speed | fmt(3) }}, {{ m.lattice_pulse.pulse_n100_h1p3__pulse_speed | fmt(3) }},
        {{ m.lattice_pulse.pulse_n100_h1p5__pulse_speed | fmt(3) }} and {{ m.lattice_pulse.pulse_n100_h2p0__pulse_speed | fmt(3) }}
        at $h/\Delta x$ = 1, 1.1, 1.2, 1.3, 1.5 and 2. The same pulse under the linearised SPH equations on its lattice
        moves at {{ m.lattice_pulse.pulse_n100_h1p3__pulse_speed_model | fmt(3) }} at the paper's $h = 1.3\Delta x$: the
        lattice alone puts the speed {{ m.lattice_pulse.pulse_n100_h1p3__pulse_speed_model_rel_error_vs_7_2 | fmt(2) }}
        off (7.2), and the run's closeness to (7.2) there ({{ m.lattice_pulse.pulse_n100_h1p3__pulse_speed_rel_error_vs_7_2 | fmt(2) }})
        is that lattice error cancelled by the run's own departure from the linearised equations
        ({{ m.lattice_pulse.pulse_n100_h1p3__pulse_speed_residual | fmt(2) }} of the run against the operator:
        what the time stepping, at $\mathrm{d}t$ far above the stopping time, and the finite amplitude add).
    figures:
      - path: results/figures/lattice_pulse.svg
        caption: "The pulse speed against $h/\\Delta x$: the runs, the linearised SPH operator on the lattice, and (7.2)."
