# Two and three dimensions (issue 11): the factor s, the drag kernels, angular momentum, and the 1D
# verdicts checked in 2D and 3D (dustysph.studies.dimensions). It reads the declared dimensional
# studies (dustybox, dustywave_dims) and computes the lattice summed rates by theory code.
description: "The factor s of (3.3), the drag kernels' summed rates, angular momentum, and the 1D checks repeated in 2D and 3D."
module: dustysph.studies.dimensions
inputs: [results/metrics/dustybox.json, results/metrics/dustywave_dims.json]
outputs:
  metrics: [dimensions]
  tables: [dimensions_summed_rate, dimensions_checks]
  figures: [dimensions_summed_rate]
config:
  reads: [dustybox, dustywave_dims]
  # Each check: a quantity measured in 1D, 2D and 3D with the tolerance of its 1D claim. "within": holds
  # when the worst run is within the tolerance of the target; "beyond": when every run is beyond it.
  checks:
    rest_rate:
      what: "dustybox at rest on lattices: decay rate over the continuum's, paper kernel (claims dustybox-rest-*)"
      study: dustybox
      metric: decay_rate_over_continuum
      target: 1.0
      tolerance: 0.01
      expect: within
      runs: {1d: [d1_lattice_rest_paper], 2d: [d2_lattice_rest_paper], 3d: [d3_lattice_rest_paper]}
    exact_sph:
      what: "dustybox at rest: largest deviation of Δv/Δv₀ from the exact solution of the SPH system (as table1-a-vs-exact-sph in 1D)"
      study: dustybox
      metric: frozen_max_deviation
      tolerance: 1.0e-4
      expect: within
      runs: {1d: [d1_lattice_rest_paper, d1_lattice_rest_dh, d1_jitter_rest_paper, d1_jitter_rest_dh], 2d: [d2_lattice_rest_paper, d2_lattice_rest_dh, d2_jitter_rest_paper, d2_jitter_rest_dh], 3d: [d3_lattice_rest_paper, d3_lattice_rest_dh, d3_jitter_rest_paper, d3_jitter_rest_dh]}
    momentum:
      what: "dustybox: linear momentum drift over the momentum scale Σ m|v| (as two-streams momentum in 1D)"
      study: dustybox
      metric: momentum_drift
      tolerance: 1.0e-13
      expect: within
      runs: {1d: [d1_lattice_rest_paper, d1_lattice_rest_dh, d1_lattice_stream_paper, d1_lattice_stream_dh, d1_jitter_rest_paper, d1_jitter_rest_dh, d1_jitter_stream_paper, d1_jitter_stream_dh], 2d: [d2_lattice_rest_paper, d2_lattice_rest_dh, d2_lattice_stream_paper, d2_lattice_stream_dh, d2_jitter_rest_paper, d2_jitter_rest_dh, d2_jitter_stream_paper, d2_jitter_stream_dh], 3d: [d3_lattice_rest_paper, d3_lattice_rest_dh, d3_lattice_stream_paper, d3_lattice_stream_dh, d3_jitter_rest_paper, d3_jitter_rest_dh, d3_jitter_stream_paper, d3_jitter_stream_dh]}
    wave_phase:
      what: "dusty wave where h < c t_s (K = 1): phase speed relative error (waves-dispersion bar 2 %)"
      study: dustywave_dims
      metric: phase_speed_rel_error
      tolerance: 0.02
      expect: within
      runs: {1d: [d1_axis_k1], 2d: [d2_axis_k1, d2_diagonal_k1], 3d: [d3_axis_k1, d3_diagonal_k1]}
    wave_damping:
      what: "dusty wave where h < c t_s (K = 1): damping rate relative error (waves-dispersion bar 2 %)"
      study: dustywave_dims
      metric: damping_rate_rel_error
      tolerance: 0.02
      expect: within
      runs: {1d: [d1_axis_k1], 2d: [d2_axis_k1, d2_diagonal_k1], 3d: [d3_axis_k1, d3_diagonal_k1]}
    overdamping:
      what: "dusty wave past h = c t_s (K = 30): over-damped beyond the 2 % bar (the resolution criterion)"
      study: dustywave_dims
      metric: damping_rate_rel_error
      tolerance: 0.02
      expect: beyond
      runs: {1d: [d1_axis_k30], 2d: [d2_axis_k30, d2_diagonal_k30], 3d: [d3_axis_k30]}
report:
  - id: dimensions
    title: "Two and three dimensions: the factor s, the drag kernels, angular momentum"
    paragraphs:
      - >-
        Placeholder.
    figures:
      - path: results/figures/dimensions_summed_rate.svg
        caption: "The SPH-summed drag rate of a dust particle in a cubic gas lattice against its offset along x (transverse offsets at half a spacing), h = 1.2 Δx, for the paper's kernel and the double hump, over the continuum's."
    tables:
      - path: results/tables/dimensions_checks.csv
        caption: "The 1D checks repeated in 2D and 3D: the worst run's value, the 1D claim's tolerance, and whether the check holds."
      - path: results/tables/dimensions_summed_rate.csv
        caption: "The lattice summed drag rate against the dust offset, per kernel and dimension, with and without the factor s of (3.3)."
