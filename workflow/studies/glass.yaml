# The dusty wave on relaxed ("glass") particles, the set-up SPH users run on (issue 20): does its error
# converge with N where the lattices' does not? Glasses relaxed once by their own rules (glasses:,
# dustysph glass: seeded, deterministic, the summation density uniform to 1 %), the dust on the gas's
# own sites (layout.interleave: coincident: the one placement in which the uniform medium at rest is
# an equilibrium of (2.18)-(2.19) on a disordered set, dustysph.glass), measured as the lattice study
# measures its runs (dustysph.studies.glass). In 2D an M4 glass exists only at h/dx <= 1.2: at 1.3 and
# above the minimisation pairs the particles (the M4 pairing instability); `pairing` measures it.
# 128 per side (a relaxation of about a minute and runs of minutes): large_runs.
order: 180
description: "The dusty wave on relaxed glass particles in 2D, and the h/Δx at which an M4 glass exists."
measure: dustysph.studies.glass
plots: dustysph.plots.lattice
case: cases/dustywave.yaml
glasses:
  g_n32_h1p2_s1: {domain.dim: 2, gas.n: 32, dust.n: 32, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1}
  g_n64_h1p2_s1: {domain.dim: 2, gas.n: 64, dust.n: 64, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1}
runs:
  d2glassaxis_n32_h1p2: {domain.dim: 2, gas.n: 32, dust.n: 32, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1, layout.glass_file: results/glass/glass/g_n32_h1p2_s1.glass, drag.K: 1.0, time.t_end: 0.2, output.every: 2, scene.direction: axis}
  d2glassdiagonal_n32_h1p2: {domain.dim: 2, gas.n: 32, dust.n: 32, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1, layout.glass_file: results/glass/glass/g_n32_h1p2_s1.glass, drag.K: 1.0, time.t_end: 0.2, output.every: 2, scene.direction: diagonal}
  d2glassaxis_n64_h1p2: {domain.dim: 2, gas.n: 64, dust.n: 64, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1, layout.glass_file: results/glass/glass/g_n64_h1p2_s1.glass, drag.K: 1.0, time.t_end: 0.2, output.every: 2, scene.direction: axis}
  d2glassdiagonal_n64_h1p2: {domain.dim: 2, gas.n: 64, dust.n: 64, kernel.h_factor: 1.2, layout.kind: glass, layout.interleave: coincident, layout.seed: 1, layout.glass_file: results/glass/glass/g_n64_h1p2_s1.glass, drag.K: 1.0, time.t_end: 0.2, output.every: 2, scene.direction: diagonal}
config:
  pairing: {n: 32, seed: 1, h_over_dx: [1.2, 1.3, 1.5, 2.0]}
figures:
  glass_d2glassaxis: {series: [d2glassaxis], title: "2D glass (h = 1.2 Δx), the wave along x"}
  glass_d2glassdiagonal: {series: [d2glassdiagonal], title: "2D glass (h = 1.2 Δx), the wave along the diagonal"}
