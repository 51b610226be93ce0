# A periodic dusty sound wave against the exact finite-drag linear theory (goes past Monaghan 1997,
# which checks only the limits (7.1), (7.2)). Medium: the parameters that make the paper's wave
# numbers consistent (theta_g = 0.99, rho_d = 100: dust-to-gas mass ratio 1.01), so that the
# zero-drag (7.1) and infinite-drag (7.2) speeds differ by 30 %.
description: One travelling Fourier mode of a dusty sound wave, K overridable through drag.K.
scene:
  name: dustywave
  amplitude: 1.0e-4     # v_g amplitude in units of c: linear (nonlinear terms ~1e-4 relative)
  wavelengths: 1
  mode: travelling      # the exact right-moving eigenmode: all four fields perturbed
physics:
  drag: true
  pressure: true
  continuity: true      # rhohat by (2.5), (2.6); theta_g by (2.11)
  viscosity: false      # a linear wave needs none; Pi_ab would only add damping
gas:
  c: 1.0
  rho: 1.0
  theta: 0.99
  n: 64                 # particles per phase (one wavelength)
dust:
  rho: 100.0
  theta: 0.01
  n: 64
domain: {xmin: 0.0, xmax: 1.0, periodic: true}   # one wavelength, periodic
layout:
  gas_placement: cell_centred
  interleave: staggered # dust half a spacing from the gas, as in the wave test
kernel:
  h_factor: 1.0         # M4 lattice sums exact at h = dx (and 2 dx); at 1.3 dx they are not (report: waves-dispersion)
drag:
  K: 1.0                # swept from 1e-2 to 1e4 by the waves study
  scheme: two_stage     # section 6: two-stage, two-sweep implicit drag
  sweeps: 2
  order: gas_major
  eta2: 0.001
density:
  void_fraction: rate   # (2.11), as in the paper's tests
time:
  courant: 0.3          # dt = 0.3 h / c, as in the paper's wave test
  t_end: 2.0            # about two periods at c = 1 (2.8 at c = 0.71)
output: {every: 4}
