# The dusty wave in 1D, 2D and 3D (issue 11, item 4): cases/dustywave.yaml along an axis and along the
# lattice diagonal, at a K where h < c t_s (K = 1) and one past the resolution criterion (K = 30),
# measured by the scene's own metrics (dustysph.scenes.dustywave) through the generic scene study.
#
# Resolutions: 1D at the dispersion study's 32 per wavelength with h = dx (where the M4 lattice sums are
# exact); 2D at 32 per wavelength and 3D at 12, both with h = 2 dx, the one kernel width at which the
# staggered lattices do not couple the phases (measured in 2D at 32 per wavelength: h/dx = 1.0, 1.2,
# 1.5, 2.0 give phase errors of -2.9, +7.4, -13, -0.25 %). 12 per side is the smallest 3D lattice whose
# kernel support 2h = 4 dx is under half the box. Larger resolutions: `snakemake --config` cannot
# change a declaration; edit gas.n/dust.n below (e.g. 64 in 2D, 24 in 3D), which only costs time.
# t_end = 0.4 (0.4 of a period): the phase and the decay are fitted over 21 frames (2D) and 9 (3D).
description: "The dusty wave in 1D, 2D and 3D, along an axis and obliquely, below and past the resolution criterion h = c t_s."
case: cases/dustywave.yaml
runs:
  d1_axis_k1: {domain.dim: 1, gas.n: 32, dust.n: 32, kernel.h_factor: 1.0, drag.K: 1, time.t_end: 0.4, output.every: 2}
  d1_axis_k30: {domain.dim: 1, gas.n: 32, dust.n: 32, kernel.h_factor: 1.0, drag.K: 30, time.t_end: 0.4, output.every: 2}
  d2_axis_k1: {domain.dim: 2, gas.n: 32, dust.n: 32, kernel.h_factor: 2.0, drag.K: 1, time.t_end: 0.4, output.every: 2}
  d2_diagonal_k1: {domain.dim: 2, gas.n: 32, dust.n: 32, kernel.h_factor: 2.0, drag.K: 1, scene.direction: diagonal, time.t_end: 0.4, output.every: 2}
  d2_axis_k30: {domain.dim: 2, gas.n: 32, dust.n: 32, kernel.h_factor: 2.0, drag.K: 30, time.t_end: 0.4, output.every: 2}
  d2_diagonal_k30: {domain.dim: 2, gas.n: 32, dust.n: 32, kernel.h_factor: 2.0, drag.K: 30, scene.direction: diagonal, time.t_end: 0.4, output.every: 2}
  d3_axis_k1: {domain.dim: 3, gas.n: 12, dust.n: 12, kernel.h_factor: 2.0, drag.K: 1, time.t_end: 0.4, output.every: 2}
  d3_diagonal_k1: {domain.dim: 3, gas.n: 12, dust.n: 12, kernel.h_factor: 2.0, drag.K: 1, scene.direction: diagonal, time.t_end: 0.4, output.every: 2}
  d3_axis_k30: {domain.dim: 3, gas.n: 12, dust.n: 12, kernel.h_factor: 2.0, drag.K: 30, time.t_end: 0.4, output.every: 2}
metrics: [phase_speed_rel_error, damping_rate_rel_error, h_over_c_ts, phase_speed, phase_speed_exact, damping_rate,
          damping_rate_exact, max_error_v_gas]
table: [domain.dim, scene.direction, gas.n, kernel.h_factor, drag.K, h_over_c_ts, phase_speed, phase_speed_exact,
        phase_speed_rel_error, damping_rate, damping_rate_exact, damping_rate_rel_error]
report:
  - id: dustywave-dims
    title: "The dusty wave in 2D and 3D"
    paragraphs:
      - >-
        Placeholder.
    tables:
      - path: results/tables/dustywave_dims_runs.csv
        caption: "The dusty wave in each dimension, along an axis and along the lattice diagonal: phase speed and damping rate against the exact dispersion relation, below (K = 1) and past (K = 30) the resolution criterion h = c t_s."
