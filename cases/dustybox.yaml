# A dustybox (Laibe & Price 2011): uniform gas and dust in a periodic box, the dust moving through gas at
# rest, drag only. Not a test of Monaghan (1997) itself: the check of its vector form (3.3) in 1, 2 and
# 3 dimensions (`--set domain.dim=3`), against the continuum decay 1/t_s = K (1/rhohat_g + 1/rhohat_d),
# the SPH-summed drag rate and the exact solution of the SPH drag system (theory.drag).
description: Dust streaming through gas at rest in a periodic box; the relative velocity decays at 1/t_s = 1.
scene:
  name: dustybox
physics:
  drag: true             # drag only: densities and void fractions held fixed (section 5)
gas: {rho: 1.0, theta: 0.5, v0: 0.0, n: 16}     # rhohat_g = 0.5; 16 particles per side
dust: {rho: 1.0, theta: 0.5, v0: 1.0, n: 16}    # rhohat_d = 0.5; moving along x (a list gives every component)
domain: {dim: 1, xmin: 0.0, xmax: 1.0, periodic: true}   # the box [0, 1]^dim
layout:
  gas_placement: cell_centred
  interleave: staggered  # the dust at the centres of the gas cells (half a spacing along every axis)
  jitter: 0.0            # a fraction of the spacing; e.g. 0.3 with layout.seed for jittered particles
  seed: 0
kernel: {h_factor: 1.2}  # h = 1.2 dx, the issue-11 table's
drag:
  kernel: paper          # W with the eta clipping (2.16); double_hump: Laibe & Price (2012a)
  K: 0.25                # 1/t_s = K (1/0.5 + 1/0.5) = 1, t_s = 1
  scheme: two_stage      # section 4: two-stage, two sweeps
  sweeps: 2
  order: gas_major
  eta2: 0.001
time: {dt: 0.025, t_end: 3.0}   # dt = t_s / 40, three stopping times; at v0 = 1 the dust streams t_s v0 = 16 spacings
output: {every: 10}
