# Monaghan (1997), section 5, Table I: one dust particle decelerating in gas at rest.
description: One dust particle (rho_d = 0.01, theta_d = 0.1, v = 1) in 50 gas particles at rest.
scene:
  name: single_dust
  x0: 0.0              # the dust particle is "placed at the centre"
physics:
  drag: true           # drag only: densities and void fractions held fixed (section 5)
gas:
  rho: 1.0
  theta: 0.9
  v0: 0.0
  n: 50                # spacing 0.04 in [-1, 1]
dust:
  rho: 0.01
  theta: 0.1           # rhohat_d = 0.001, so tau = 0.001 / K
  v0: 1.0
  n: 1
domain: {xmin: -1.0, xmax: 1.0, periodic: false}
layout:
  gas_placement: cell_centred   # not stated by the paper: gas at +-0.02, +-0.06, ...; `lattice` puts one on x = 0
kernel:
  h_factor: 1.5        # h = 0.06 with spacing 0.04
drag:
  K: 0.1               # Table I has K = 0.01, 0.1, 1 (workflow variants)
  scheme: two_stage    # A = two_stage, B = backward_euler
  sweeps: 2
  order: gas_major     # not stated by the paper
  eta2: 0.001          # eta^2 = 0.001 h^2
time: {dt: 0.003, steps: 15}
output: {every: 1}
