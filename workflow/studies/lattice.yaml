# Convergence with N at fixed h/dx (issue 20): the periodic dusty wave of cases/dustywave.yaml on lattices,
# against the exact dispersion relation (theory.waves), beside what the linearised SPH equations on
# the same lattice predict (theory.lattice: the run without time stepping), measured by
# dustysph.studies.lattice. On a lattice the SPH sums see the kernel's transform at k + 2 pi m/dx,
# which vanishes only where h/dx is whole: elsewhere the error need not shrink with N.
#
# 1D: the case's medium (theta_g = 0.99, rho_d = 100, K = 1: h < c t_s) and a dilute one (theta_d =
# 1e-4, dust-to-gas ratio 0.0101, K = 0.02: the same stopping time, so only the loading changes; the
# dust's coupling to the lattice scales with theta_d, so it isolates the gas lattice's own error),
# N = 32 ... 256 per wavelength x h/dx = 1, 1.1, 1.2, 1.3, 1.5, 2. t_end = 0.6 (0.6 of a period):
# against the case's 2.0 the phase error moves by at most 0.05 % and the damping at whole h/dx by
# 0.002 % (checked with the model and runs); the frames keep the phase advance between them under pi.
# 2D: the wave along x and along the lattice diagonal, N = 16, 32, 64 per side x h/dx = 1, 1.2, 1.5,
# 2, t_end = 0.2 (at h = 2 dx the same to 0.01 % as 0.4; elsewhere the window changes the beat,
# which the model tracks). 2D lattices are linearly unstable (theory.lattice.max_growth_rate: the
# growth from round-off is measured, and harmless over these windows).
order: 170
description: "Convergence with N at fixed h/Δx: the dusty wave on 1D and 2D lattices against the exact dispersion relation, beside the linearised SPH operator on the lattice."
measure: dustysph.studies.lattice
plots: dustysph.plots.lattice
case: cases/dustywave.yaml
grids:
  d1case:
    label: "d1case_n{n}_h{h}"
    set: {drag.K: 1.0, time.t_end: 0.6}
    axes:
      n: {values: {"32": {gas.n: 32, dust.n: 32}, "64": {gas.n: 64, dust.n: 64}, "128": {gas.n: 128, dust.n: 128}, "256": {gas.n: 256, dust.n: 256}}}
      h: {key: kernel.h_factor, values: {"1p0": 1.0, "1p1": 1.1, "1p2": 1.2, "1p3": 1.3, "1p5": 1.5, "2p0": 2.0}}
  d1dilute:
    label: "d1dilute_n{n}_h{h}"
    set: {drag.K: 0.02, gas.theta: 0.9999, dust.theta: 0.0001, time.t_end: 0.6}
    axes:
      n: {values: {"32": {gas.n: 32, dust.n: 32}, "64": {gas.n: 64, dust.n: 64}, "128": {gas.n: 128, dust.n: 128}, "256": {gas.n: 256, dust.n: 256}}}
      h: {key: kernel.h_factor, values: {"1p0": 1.0, "1p1": 1.1, "1p2": 1.2, "1p3": 1.3, "1p5": 1.5, "2p0": 2.0}}
  d2axis:
    label: "d2axis_n{n}_h{h}"
    set: {domain.dim: 2, drag.K: 1.0, time.t_end: 0.2, output.every: 2, scene.direction: axis}
    axes:
      n: {values: {"16": {gas.n: 16, dust.n: 16}, "32": {gas.n: 32, dust.n: 32}, "64": {gas.n: 64, dust.n: 64}}}
      h: {key: kernel.h_factor, values: {"1p0": 1.0, "1p2": 1.2, "1p5": 1.5, "2p0": 2.0}}
  d2diagonal:
    label: "d2diagonal_n{n}_h{h}"
    set: {domain.dim: 2, drag.K: 1.0, time.t_end: 0.2, output.every: 2, scene.direction: diagonal}
    axes:
      n: {values: {"16": {gas.n: 16, dust.n: 16}, "32": {gas.n: 32, dust.n: 32}, "64": {gas.n: 64, dust.n: 64}}}
      h: {key: kernel.h_factor, values: {"1p0": 1.0, "1p2": 1.2, "1p5": 1.5, "2p0": 2.0}}
figures:
  lattice_d1case: {series: [d1case], title: "1D lattice, the case's medium (θ_d = 0.01, K = 1)"}
  lattice_d1dilute: {series: [d1dilute], title: "1D lattice, a dilute medium (θ_d = 10⁻⁴)"}
  lattice_d2axis: {series: [d2axis], title: "2D lattice, the wave along x"}
  lattice_d2diagonal: {series: [d2diagonal], title: "2D lattice, the wave along the diagonal"}
