# The dustybox study (issue 11): cases/dustybox.yaml in 1, 2 and 3 dimensions, measured by the
# scene's own metrics (dustysph.scenes.dustybox) through the generic scene study.
#
# Resolutions: the smallest lattices whose kernel support (2h = 2.4 dx) is under half the periodic box
# in 3D (8 per side), and the same number of particles per kernel volume in 1D and 2D (32 and 16 per
# side keep the runs at about a second each). Larger lattices do not change what is measured: on a
# perfect lattice every particle sees the same neighbourhood at any size, and the jittered runs
# measure the spread of the summed rate, which is a property of the jitter, not of the box.
# "rest": the dust moves at 1e-4 (its displacement over the run is 1e-4 of a spacing: the particles'
# arrangement is frozen); "stream": at 1 (the dust streams 8 to 30 spacings through the gas: the drag
# averages over the arrangements). The angular-momentum runs (am_*) are free jittered clouds
# (domain.periodic: false), one per drag scheme.
description: "The dustybox in 1D, 2D and 3D: lattices and jittered particles, at rest and streaming, both drag kernels; free clouds for angular momentum."
case: cases/dustybox.yaml
runs:
  d1_lattice_rest_paper: {domain.dim: 1, gas.n: 32, dust.n: 32, dust.v0: 1.0e-4, drag.kernel: paper}
  d1_lattice_rest_dh: {domain.dim: 1, gas.n: 32, dust.n: 32, dust.v0: 1.0e-4, drag.kernel: double_hump}
  d1_lattice_stream_paper: {domain.dim: 1, gas.n: 32, dust.n: 32, dust.v0: 1.0, drag.kernel: paper}
  d1_lattice_stream_dh: {domain.dim: 1, gas.n: 32, dust.n: 32, dust.v0: 1.0, drag.kernel: double_hump}
  d1_jitter_rest_paper: {domain.dim: 1, gas.n: 32, dust.n: 32, dust.v0: 1.0e-4, drag.kernel: paper, layout.jitter: 0.3}
  d1_jitter_rest_dh: {domain.dim: 1, gas.n: 32, dust.n: 32, dust.v0: 1.0e-4, drag.kernel: double_hump, layout.jitter: 0.3}
  d1_jitter_stream_paper: {domain.dim: 1, gas.n: 32, dust.n: 32, dust.v0: 1.0, drag.kernel: paper, layout.jitter: 0.3}
  d1_jitter_stream_dh: {domain.dim: 1, gas.n: 32, dust.n: 32, dust.v0: 1.0, drag.kernel: double_hump, layout.jitter: 0.3}
  d2_lattice_rest_paper: {domain.dim: 2, gas.n: 16, dust.n: 16, dust.v0: 1.0e-4, drag.kernel: paper}
  d2_lattice_rest_dh: {domain.dim: 2, gas.n: 16, dust.n: 16, dust.v0: 1.0e-4, drag.kernel: double_hump}
  d2_lattice_stream_paper: {domain.dim: 2, gas.n: 16, dust.n: 16, dust.v0: 1.0, drag.kernel: paper}
  d2_lattice_stream_dh: {domain.dim: 2, gas.n: 16, dust.n: 16, dust.v0: 1.0, drag.kernel: double_hump}
  d2_jitter_rest_paper: {domain.dim: 2, gas.n: 16, dust.n: 16, dust.v0: 1.0e-4, drag.kernel: paper, layout.jitter: 0.3}
  d2_jitter_rest_dh: {domain.dim: 2, gas.n: 16, dust.n: 16, dust.v0: 1.0e-4, drag.kernel: double_hump, layout.jitter: 0.3}
  d2_jitter_stream_paper: {domain.dim: 2, gas.n: 16, dust.n: 16, dust.v0: 1.0, drag.kernel: paper, layout.jitter: 0.3}
  d2_jitter_stream_dh: {domain.dim: 2, gas.n: 16, dust.n: 16, dust.v0: 1.0, drag.kernel: double_hump, layout.jitter: 0.3}
  d3_lattice_rest_paper: {domain.dim: 3, gas.n: 8, dust.n: 8, dust.v0: 1.0e-4, drag.kernel: paper}
  d3_lattice_rest_dh: {domain.dim: 3, gas.n: 8, dust.n: 8, dust.v0: 1.0e-4, drag.kernel: double_hump}
  d3_lattice_stream_paper: {domain.dim: 3, gas.n: 8, dust.n: 8, dust.v0: 1.0, drag.kernel: paper}
  d3_lattice_stream_dh: {domain.dim: 3, gas.n: 8, dust.n: 8, dust.v0: 1.0, drag.kernel: double_hump}
  d3_jitter_rest_paper: {domain.dim: 3, gas.n: 8, dust.n: 8, dust.v0: 1.0e-4, drag.kernel: paper, layout.jitter: 0.3}
  d3_jitter_rest_dh: {domain.dim: 3, gas.n: 8, dust.n: 8, dust.v0: 1.0e-4, drag.kernel: double_hump, layout.jitter: 0.3}
  d3_jitter_stream_paper: {domain.dim: 3, gas.n: 8, dust.n: 8, dust.v0: 1.0, drag.kernel: paper, layout.jitter: 0.3}
  d3_jitter_stream_dh: {domain.dim: 3, gas.n: 8, dust.n: 8, dust.v0: 1.0, drag.kernel: double_hump, layout.jitter: 0.3}
  am_d2_explicit: {domain.dim: 2, gas.n: 8, dust.n: 8, domain.periodic: false, layout.jitter: 0.3, dust.v0: [1.0, 0.5], drag.scheme: explicit, time.steps: 10, time.t_end: null}
  am_d2_backward_euler: {domain.dim: 2, gas.n: 8, dust.n: 8, domain.periodic: false, layout.jitter: 0.3, dust.v0: [1.0, 0.5], drag.scheme: backward_euler, time.steps: 10, time.t_end: null}
  am_d2_two_stage: {domain.dim: 2, gas.n: 8, dust.n: 8, domain.periodic: false, layout.jitter: 0.3, dust.v0: [1.0, 0.5], drag.scheme: two_stage, time.steps: 10, time.t_end: null}
  am_d2_exact_be: {domain.dim: 2, gas.n: 8, dust.n: 8, domain.periodic: false, layout.jitter: 0.3, dust.v0: [1.0, 0.5], drag.scheme: exact_be, time.steps: 10, time.t_end: null}
  am_d2_exact: {domain.dim: 2, gas.n: 8, dust.n: 8, domain.periodic: false, layout.jitter: 0.3, dust.v0: [1.0, 0.5], drag.scheme: exact, time.steps: 10, time.t_end: null}
  am_d3_explicit: {domain.dim: 3, gas.n: 5, dust.n: 5, domain.periodic: false, layout.jitter: 0.3, dust.v0: [1.0, 0.5, 0.25], drag.scheme: explicit, time.steps: 10, time.t_end: null}
  am_d3_backward_euler: {domain.dim: 3, gas.n: 5, dust.n: 5, domain.periodic: false, layout.jitter: 0.3, dust.v0: [1.0, 0.5, 0.25], drag.scheme: backward_euler, time.steps: 10, time.t_end: null}
  am_d3_two_stage: {domain.dim: 3, gas.n: 5, dust.n: 5, domain.periodic: false, layout.jitter: 0.3, dust.v0: [1.0, 0.5, 0.25], drag.scheme: two_stage, time.steps: 10, time.t_end: null}
  am_d3_exact_be: {domain.dim: 3, gas.n: 5, dust.n: 5, domain.periodic: false, layout.jitter: 0.3, dust.v0: [1.0, 0.5, 0.25], drag.scheme: exact_be, time.steps: 10, time.t_end: null}
  am_d3_exact: {domain.dim: 3, gas.n: 5, dust.n: 5, domain.periodic: false, layout.jitter: 0.3, dust.v0: [1.0, 0.5, 0.25], drag.scheme: exact, time.steps: 10, time.t_end: null}
metrics: [decay_rate_over_continuum, summed_rate, summed_rate_without_s, summed_rate_spread, frozen_max_deviation,
          relative_displacement, momentum_drift, angular_momentum_drift]
table: [domain.dim, layout.jitter, dust.v0, drag.kernel, drag.scheme, decay_rate_over_continuum, summed_rate,
        summed_rate_without_s, frozen_max_deviation, relative_displacement, momentum_drift, angular_momentum_drift]
figures:
  dustybox_decay:
    runs: [d3_lattice_rest_paper, d3_lattice_stream_paper, d3_lattice_stream_dh]
    series: [relative_velocity, relative_velocity_continuum]
    xlabel: "t [time]"
    ylabel: "Δv / Δv₀"
    yscale: log
    title: "3D dustybox, 8³ per phase"
report:
  - id: dustybox
    title: "The dustybox in 1D, 2D and 3D"
    paragraphs:
      - >-
        Placeholder.
    figures:
      - path: results/figures/dustybox_decay.svg
        caption: "The relative velocity of the 3D dustybox against time, at rest and streaming, with the continuum decay."
    tables:
      - path: results/tables/dustybox_runs.csv
        caption: "Every dustybox run: the measured decay rate over the continuum's, the SPH-summed drag rate with and without the factor s, the deviation from the exact solution of the SPH system, and the momentum drifts."
