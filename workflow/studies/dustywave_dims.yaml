# The dusty wave in 1D, 2D and 3D (issue 11, item 4): cases/dustywave.yaml along an axis and along the
# lattice diagonal, at a K where h < c t_s (K = 1) and one past the resolution criterion (K = 30),
# measured by the scene's own metrics (dustysph.scenes.dustywave) through the generic scene study.
#
# Resolutions: 1D at the dispersion study's 32 per wavelength with h = dx (where the M4 lattice sums are
# exact); 2D at 32 per wavelength and 3D at 12, both with h = 2 dx, the one kernel width at which the
# staggered lattices do not couple the phases (measured in 2D at 32 per wavelength: h/dx = 1.0, 1.2,
# 1.5, 2.0 give phase errors of -2.9, +7.4, -13, -0.25 %). 12 per side is the smallest 3D lattice whose
# kernel support 2h = 4 dx is under half the box. Larger resolutions (64 per side in 2D, 24 in 3D: the
# diagonal 3D wave at the 2D resolution per wavelength, about 15 minutes): large_runs, run with
# `snakemake --cores 2 --config 'studies={large: true}'`.
# t_end = 0.4 (0.4 of a period): the phase and the decay are fitted over 21 frames (2D) and 9 (3D).
order: 120               # its report section's place among the declared studies
priority: 10              # the Snakemake priority of its job: long chains start first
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
large_runs:
  d2_axis_k1: {domain.dim: 2, gas.n: 64, dust.n: 64, kernel.h_factor: 2.0, drag.K: 1, time.t_end: 0.4, output.every: 4}
  d2_diagonal_k1: {domain.dim: 2, gas.n: 64, dust.n: 64, kernel.h_factor: 2.0, drag.K: 1, scene.direction: diagonal, time.t_end: 0.4, output.every: 4}
  d3_axis_k1: {domain.dim: 3, gas.n: 24, dust.n: 24, kernel.h_factor: 2.0, drag.K: 1, time.t_end: 0.4, output.every: 2}
  d3_diagonal_k1: {domain.dim: 3, gas.n: 24, dust.n: 24, kernel.h_factor: 2.0, drag.K: 1, scene.direction: diagonal, time.t_end: 0.4, output.every: 2}
robustness:
  # The runs rerun at h = 2.1 dx (the lattice coupling of non-integer h/dx, see the report) and at twice
  # the step (dt c/h = 0.6); at 2N per side the K = 1 runs of 1D and 2D (64^2), and every run only under
  # --config 'studies={large: true}' (whose base runs are the large_runs: 2N is then 128^2 and 48^3,
  # far longer than the default workflow's five minutes). About 45 s in all on one core.
  # First among the ready jobs: the remedies' 2D/3D part waits for it.
  priority: 10
  variations:
    h_plus: {kernel.h_factor: {add: 0.1}}
    dt_double: {time.courant: {scale: 2}}
    n_double: {gas.n: {scale: 2}, dust.n: {scale: 2}}
    n_double_all: {gas.n: {scale: 2}, dust.n: {scale: 2}}
  runs:
    n_double: [d1_axis_k1, d1_axis_k30, d2_axis_k1, d2_diagonal_k1]
  large_only: [n_double_all]
  labels: {h_plus: "h/Δx+0.1", dt_double: "2dt", n_double: "2N per side (1D, 2D)", n_double_all: "2N per side"}
metrics: [phase_speed_rel_error, damping_rate_rel_error, h_over_c_ts, phase_speed, phase_speed_exact, damping_rate,
          damping_rate_exact, max_error_v_gas]
table: [domain.dim, scene.direction, gas.n, kernel.h_factor, drag.K, h_over_c_ts, phase_speed, phase_speed_exact,
        phase_speed_rel_error, damping_rate, damping_rate_exact, damping_rate_rel_error]
report:
  - id: dustywave-dims
    title: "The dusty wave in 2D and 3D"
    paragraphs:
      - >-
        The periodic dusty wave of the dispersion study (θ_g = 0.99, ρ_d = 100, one wavelength in the box [0, 1]^s, the right-moving
        eigenmode of the linear theory, velocities along the wave vector) is run in 2D and 3D with the wave vector along x and along
        the lattice diagonal (k = 2π (1, 1[, 1]), a wavelength √s shorter), against the same exact dispersion relation: the linear
        theory along k does not depend on the dimension. 2D uses 32 particles per side, 3D 12, both with h = 2Δx: at non-integer
        h/Δx the two staggered lattices couple through the kernel sums (the lattice error of the pulse study), in 2D as in 1D,
        and h = Δx leaves too few neighbours in 2D and 3D (the declaration's comment gives the exploratory runs).
        1D is run at the dispersion study's 32 per wavelength with h = Δx.
      - >-
        Where h < c t_s (K = 1, h/(c t_s) = {{ m.dustywave_dims.d1_axis_k1__h_over_c_ts | fmt(2) }},
        {{ m.dustywave_dims.d2_axis_k1__h_over_c_ts | fmt(2) }}, {{ m.dustywave_dims.d3_axis_k1__h_over_c_ts | fmt(2) }} in 1D, 2D,
        3D) the phase speed is off by {{ m.dustywave_dims.d1_axis_k1__phase_speed_rel_error | fmt(2) }} (1D),
        {{ m.dustywave_dims.d2_axis_k1__phase_speed_rel_error | fmt(2) }} and {{ m.dustywave_dims.d2_diagonal_k1__phase_speed_rel_error | fmt(2) }}
        (2D, axis and diagonal), {{ m.dustywave_dims.d3_axis_k1__phase_speed_rel_error | fmt(2) }} and
        {{ m.dustywave_dims.d3_diagonal_k1__phase_speed_rel_error | fmt(2) }} (3D), relative, and the damping rate by
        {{ m.dustywave_dims.d1_axis_k1__damping_rate_rel_error | fmt(2) }}, {{ m.dustywave_dims.d2_axis_k1__damping_rate_rel_error | fmt(2) }},
        {{ m.dustywave_dims.d2_diagonal_k1__damping_rate_rel_error | fmt(2) }}, {{ m.dustywave_dims.d3_axis_k1__damping_rate_rel_error | fmt(2) }},
        {{ m.dustywave_dims.d3_diagonal_k1__damping_rate_rel_error | fmt(2) }}. The 3D diagonal wave has √3 fewer kernel widths per
        wavelength than the axis wave on the same 12³ lattice; it is the one run outside the 1D bar of 2 %.
      - >-
        Past the resolution criterion (K = 30, h/(c t_s) = {{ m.dustywave_dims.d1_axis_k30__h_over_c_ts | fmt(2) }},
        {{ m.dustywave_dims.d2_axis_k30__h_over_c_ts | fmt(2) }}, {{ m.dustywave_dims.d3_axis_k30__h_over_c_ts | fmt(2) }}) the wave is
        over-damped in every dimension, as in 1D: the damping rate is {{ m.dustywave_dims.d1_axis_k30__damping_rate_rel_error | fmt(2) }},
        {{ m.dustywave_dims.d2_axis_k30__damping_rate_rel_error | fmt(2) }} and {{ m.dustywave_dims.d3_axis_k30__damping_rate_rel_error | fmt(2) }}
        too high (relative; 2D diagonal {{ m.dustywave_dims.d2_diagonal_k30__damping_rate_rel_error | fmt(2) }}): the drag couples
        velocities a kernel width apart, an effective viscosity that grows with h² K.
    tables:
      - path: results/tables/dustywave_dims_runs.csv
        caption: "The dusty wave in each dimension, along an axis and along the lattice diagonal: phase speed and damping rate against the exact dispersion relation, below (K = 1) and past (K = 30) the resolution criterion h = c t_s."
