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
