# Monaghan (1997), section 5, Figs 1 and 2: a dust stream (v = 0.5) through a gas stream (v = 1.5).
description: Two interpenetrating streams relaxing to the common velocity 1.0.
scene:
  name: two_streams
physics:
  drag: true           # drag only: densities and void fractions held fixed (section 5)
gas: {rho: 1.0, theta: 0.5, v0: 1.5, n: 50}     # rhohat = 0.5
dust: {rho: 1.0, theta: 0.5, v0: 0.5, n: 50}    # rhohat = 0.5
domain: {xmin: -1.0, xmax: 1.0, periodic: false}   # not stated; the same [-1, 1] as Table I, free ends
layout:
  gas_placement: cell_centred
  interleave: staggered  # not stated: dust half a spacing from the gas
kernel: {h_factor: 1.5}  # h = 0.06, spacing 0.04
drag:
  K: 10.0              # Fig. 1: K = 10 (BE); Fig. 2: K = 1000 (workflow variants)
  scheme: backward_euler
  sweeps: 2
  order: gas_major
  eta2: 0.001
time: {dt: 0.003, steps: 15}
output: {every: 1}
