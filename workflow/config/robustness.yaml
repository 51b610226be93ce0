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
  sedimentation:
    layer:                          # cases/sedimentation.yaml; every run of the layer claims
      order_dust_major: {drag.order: dust_major}
      order_distance: {drag.order: distance}
      order_random: {drag.order: random}
      h_minus: {kernel.h_factor: 1.9}
      h_plus: {kernel.h_factor: 2.1}
      placement_equal_mass: {scene.gas_lattice: equal_mass}
      viscosity_off: {physics.viscosity: false}
      dt_half: {time.dt: 0.0005}
      dt_quarter: {time.dt: 0.00025}
      n_double: {gas.n: 200, dust.n: 50, time.dt: 0.0005}       # c dt/h kept at 0.5
      # the N levels at one dt (dt/2): N/2 (12 dust particles, 12.5 would be half), N (= dt_half), 2N
      n_half_dt_half: {gas.n: 50, dust.n: 12, time.dt: 0.0005}
      start_710: {scene.equilibrium_gas_velocity: incompressible}
    runs:                           # the layer runs a variation reruns, where not every claim needs it
      dt_quarter: [rest, equilibrium, equilibrium_quasi_static, rest_summation]   # convergence: the claims' own runs
      n_half_dt_half: [rest, equilibrium, equilibrium_quasi_static, rest_summation]
      start_710: [equilibrium_quasi_static]
    walls: [h_minus, h_plus, placement_equal_mass, dt_half, dt_quarter, n_double, n_half_dt_half]
