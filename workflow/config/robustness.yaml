# Robustness of the verdicts: each claim's measurement rerun under the choices the paper leaves
# open and under refinement (rules robustness_* in workflow/rules/robustness.smk).  Each group
# names the case its measurements run and, per variation, the --set overrides applied on top of
# every run of the measurement.  A claim lists the variations it is judged under in its
# `robustness:` entry (report/claims/*.yaml); labels are how a variation is shown.
robustness:
  labels:
    order_dust_major: "order=dust-major"
    order_distance: "order=distance"
    order_random: "order=random"
    h_minus: "h/Δx−0.1"
    h_plus: "h/Δx+0.1"
    h_paper: "h/Δx=1.3 (the paper's)"
    placement_lattice: "gas placement=lattice"
    placement_equal_mass: "gas lattice=equal masses"
    viscosity_off: "viscosity off"
    dt_half: "dt/2"
    dt_double: "2dt"
    dt_quarter: "dt/4"
    n_half: "N/2"
    n_half_dt_half: "N/2 at dt/2"
    n_double: "2N"
    n_quadruple: "4N"
    start_710: "equilibrium start with the (7.10) gas velocity"
  drag:
    two_streams:                    # cases/two_streams.yaml, K = 10 and 1000
      order_dust_major: {drag.order: dust_major}
      order_distance: {drag.order: distance}
      order_random: {drag.order: random}
      h_minus: {kernel.h_factor: 1.4}
      h_plus: {kernel.h_factor: 1.6}
      dt_half: {time.dt: 0.0015, time.steps: 30}
      n_double: {gas.n: 100, dust.n: 100}
  waves:
    pulse:                          # cases/waves.yaml, stated and consistent parameters
      order_dust_major: {drag.order: dust_major}
      order_distance: {drag.order: distance}
      order_random: {drag.order: random}
      h_minus: {kernel.h_factor: 1.2}
      h_plus: {kernel.h_factor: 1.4}
      placement_lattice: {layout.gas_placement: lattice}
      dt_double: {time.courant: 0.6}
      dt_half: {time.courant: 0.15}
      n_double: {gas.n: 200, dust.n: 200, scene.width: 20}
      n_quadruple: {gas.n: 400, dust.n: 400, scene.width: 40}   # N/2 cannot resolve the pulse (d = 5 dx)
    h_sweep: [order_distance, order_random, placement_lattice, dt_double, dt_half, n_double, n_quadruple]
    convergence_only: [n_quadruple]   # only the claims' own runs (stated, consistent, the h sweep)
    dispersion:                     # cases/dustywave.yaml at 64 per wavelength, h = dx (the claims' resolution)
      order_dust_major: {drag.order: dust_major}
      order_distance: {drag.order: distance}
      order_random: {drag.order: random}
      h_minus: {kernel.h_factor: 0.9}
      h_plus: {kernel.h_factor: 1.1}
      h_paper: {kernel.h_factor: 1.3}
      dt_double: {time.courant: 0.6}
      dt_half: {time.courant: 0.15}
      n_half: {gas.n: 32, dust.n: 32}
      n_double: {gas.n: 128, dust.n: 128}
