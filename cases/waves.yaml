# Monaghan (1997), section 7, Fig. 3: a Gaussian velocity pulse splitting into two sound pulses.
# The parameters as the paper states them (theta_g = 0.9, rho_g = 1, rho_d = 100, K = 500);
# the workflow also runs theta_g = 0.99 (see report: the parameters that make 0.707/0.712 consistent).
description: Gaussian velocity pulse in a uniform dusty gas, 100 particles of each phase.
scene:
  name: waves
  amplitude: 0.05      # v = 0.05 c0 exp(-x^2/d^2), (7.3)
  width: 10.0          # d = 10 dx
  x0: 0.0              # pulse at the centre of the box
  perturb: both        # not stated: both phases get the pulse ("K effectively infinite": they move together)
  fit_from: 1.5        # speed fitted while both half-pulses are >= 1.5 d from the origin and its antipode
physics:
  drag: true
  pressure: true
  continuity: true     # rhohat by (2.5), (2.6); theta_g by (2.11)
  viscosity: false     # not stated; a 5 % linear pulse forms no shock, so none is used (report: the effect of alpha = 1)
gas:
  c: 1.0               # c0 = 1
  rho: 1.0
  theta: 0.9
  n: 100               # "100 particles": read as 100 of each phase
dust:
  rho: 100.0
  theta: 0.1
  n: 100
domain: {xmin: -1.0, xmax: 1.0, periodic: true}   # not stated: 100 dx = 2 periodic, the [-1, 1] of section 5
layout:
  gas_placement: cell_centred   # gas at +-0.01, +-0.03, ...: symmetric about the pulse centre
  interleave: staggered         # not stated: dust half a spacing from the gas (dust on x = 0)
kernel:
  h_factor: 1.3        # h = 1.3 dx
drag:
  K: 500.0
  scheme: two_stage    # section 6: two-stage, two-sweep implicit drag
  sweeps: 2
  order: gas_major     # not stated
  eta2: 0.001
density:
  void_fraction: rate  # (2.11)
time:
  courant: 0.3         # dt = 0.3 h / c0
  t_end: 2.4           # the pulses (c = 0.32) reach 0.7 = L/2 - 1.5 d
output: {every: 2}
