# Monaghan (1997), section 7, Figs 4-7: a dust layer falling through an isothermal atmosphere.
description: A dust layer (theta_d = 0.001, rho_d = 1000) in 0.6 <= x <= 0.8 falling through gas between rigid walls.
scene:
  name: sedimentation
  layer_bottom: 0.6            # "the dust layer initially occupies 0.6 <= x <= 0.8"
  layer_top: 0.8
  start: rest                  # the paper's: gas in (7.8) with the dust neglected, all at rest
  equilibrium_gas_velocity: incompressible   # used only with start: equilibrium
  gas_theta_init: summation    # not stated: theta_g by (2.10) from the dust particles (0.999 inside)
  wall_ghosts: hydrostatic     # not stated: mirror ghosts with the pressure continued hydrostatically
  grid: 8001                   # fine grid for building the initial profiles (not physics)
physics:
  drag: true
  pressure: true
  viscosity: true              # the paper uses a viscosity but gives no form
  gravity: true
  continuity: true
  walls: true                  # "we assume the boundaries are rigid"
integrator: predictor_corrector   # section 6
gas:
  rho: 1.0                     # rho_g = 1 at x = 0
  theta: 0.999                 # inside the layer
  c: 10.0
  n: 100                       # 100 SPH gas particles, equal masses
dust:
  rho: 1000.0
  theta: 0.001
  n: 25                        # 25 SPH dust particles, spacing 0.008
  density: continuity          # (2.6), as in the paper; `summation` as the alternative
domain: {xmin: 0.0, xmax: 1.0, periodic: false}
kernel:
  h_factor: 2.0                # not stated for this test: h = 2 dp, see the report (1.5 as in section 5 is a variant)
drag:
  K: 10.0
  scheme: two_stage            # section 6: two-stage, two sweeps
  sweeps: 2
  order: gas_major             # not stated by the paper
  eta2: 0.001
viscosity: {alpha: 1.0, beta: 2.0, eta2: 0.01}   # not stated: the usual Monaghan values
gravity: {g: 10.0}             # towards x = 0
density:
  void_fraction: rate          # (2.11), the form used in the tests
time:
  dt: 0.001                    # not stated: the times quoted (0.161, 0.166, 0.433) are whole multiples of 0.001; c dt / h = 0.5 with h = 0.02
  t_end: 0.433
output: {every: 1}
