# Two and three dimensions (issue 11): the factor s, the drag kernels, angular momentum, and the 1D
# verdicts checked in 2D and 3D (dustysph.studies.dimensions). It reads the declared dimensional
# studies (dustybox, dustywave_dims, layer_2d) and computes the lattice summed rates by theory code.
order: 150               # its report section's place among the declared studies
description: "The factor s of (3.3), the drag kernels' summed rates, angular momentum, and the 1D checks repeated in 2D and 3D."
measure: dustysph.studies.dimensions
plots: dustysph.plots.dimensions
inputs: [dustybox, dustywave_dims, layer_2d]
tables: [dimensions_summed_rate, dimensions_checks]
figures:
  dimensions_summed_rate: {}
robustness:
  # Recomputed from the reruns of the studies it reads (their robustness blocks); a study that does not
  # define a variation leaves what it enters unmeasured under it. A second in all: one job.
  # h1p0, h1p2, h1p5, h2p0: the h/dx scans of the dusty waves (dustywave_dims, whose own h is 2) and of
  # the dustyboxes (dustybox, whose own h is 1.2): the claims' scans.
  split: false
  variations: [order_random, h_plus, dt_half, dt_double, n_double, n_double_all, h1p0, h1p2, h1p5, h2p0]
  labels: {order_random: "order=random", h_plus: "$h/\\Delta x + 0.1$", dt_half: "$\\mathrm{d}t/2$", dt_double: "$2\\,\\mathrm{d}t$", n_double: "$2N$ per side",
           n_double_all: "$2N$ per side (every run)", h1p0: "$h/\\Delta x = 1$", h1p2: "$h/\\Delta x = 1.2$", h1p5: "$h/\\Delta x = 1.5$",
           h2p0: "$h/\\Delta x = 2$"}
config:
  # Each check: a quantity measured in 1D, 2D and 3D with the tolerance of its 1D claim. "within": holds
  # when the worst run is within the tolerance of the target; "beyond": when every run is beyond it.
  checks:
    rest_rate:
      what: "dustybox at rest on lattices: decay rate over the continuum's, paper kernel (claim dustybox-continuum-rest)"
      study: dustybox
      metric: decay_rate_over_continuum
      target: 1.0
      tolerance: 0.01
      expect: within
      runs: {1d: [d1_lattice_rest_paper], 2d: [d2_lattice_rest_paper], 3d: [d3_lattice_rest_paper]}
    exact_sph:
      what: "dustybox at rest: largest deviation of $\\Delta v/\\Delta v_0$ from the exact solution of the SPH system (claim dustybox-exact-sph; in 1D claim table1-two-stage-accuracy)"
      study: dustybox
      metric: frozen_max_deviation
      tolerance: 1.0e-4
      expect: within
      runs: {1d: [d1_lattice_rest_paper, d1_lattice_rest_dh, d1_jitter_rest_paper, d1_jitter_rest_dh], 2d: [d2_lattice_rest_paper, d2_lattice_rest_dh, d2_jitter_rest_paper, d2_jitter_rest_dh], 3d: [d3_lattice_rest_paper, d3_lattice_rest_dh, d3_jitter_rest_paper, d3_jitter_rest_dh]}
    momentum:
      what: "dustybox: linear momentum drift over the momentum scale $\\sum m|v|$ (as two-streams momentum in 1D)"
      study: dustybox
      metric: momentum_drift
      tolerance: 1.0e-13
      expect: within
      runs: {1d: [d1_lattice_rest_paper, d1_lattice_rest_dh, d1_lattice_stream_paper, d1_lattice_stream_dh, d1_jitter_rest_paper, d1_jitter_rest_dh, d1_jitter_stream_paper, d1_jitter_stream_dh], 2d: [d2_lattice_rest_paper, d2_lattice_rest_dh, d2_lattice_stream_paper, d2_lattice_stream_dh, d2_jitter_rest_paper, d2_jitter_rest_dh, d2_jitter_stream_paper, d2_jitter_stream_dh], 3d: [d3_lattice_rest_paper, d3_lattice_rest_dh, d3_lattice_stream_paper, d3_lattice_stream_dh, d3_jitter_rest_paper, d3_jitter_rest_dh, d3_jitter_stream_paper, d3_jitter_stream_dh]}
    wave_phase:
      what: "dusty wave where $h < c\\,t_\\mathrm{s}$ ($K$ = 1): phase speed relative error (waves-dispersion bar 2 %)"
      study: dustywave_dims
      metric: phase_speed_rel_error
      tolerance: 0.02
      expect: within
      semi_discrete: true   # the runs' linearised SPH operator too (the claims' scans)
      runs: {1d: [d1_axis_k1], 2d: [d2_axis_k1, d2_diagonal_k1], 3d: [d3_axis_k1, d3_diagonal_k1]}
    wave_damping:
      what: "dusty wave where $h < c\\,t_\\mathrm{s}$ ($K$ = 1): damping rate relative error (waves-dispersion bar 2 %)"
      study: dustywave_dims
      metric: damping_rate_rel_error
      tolerance: 0.02
      expect: within
      semi_discrete: true   # the runs' linearised SPH operator too (the claims' scans)
      runs: {1d: [d1_axis_k1], 2d: [d2_axis_k1, d2_diagonal_k1], 3d: [d3_axis_k1, d3_diagonal_k1]}
    overdamping:
      what: "dusty wave past $h = c\\,t_\\mathrm{s}$ ($K$ = 30): over-damped beyond the 2 % bar (the resolution criterion)"
      study: dustywave_dims
      metric: damping_rate_rel_error
      tolerance: 0.02
      expect: beyond
      runs: {1d: [d1_axis_k30], 2d: [d2_axis_k30, d2_diagonal_k30], 3d: [d3_axis_k30]}
    layer_delta_v:
      what: "falling layer at t = 0.433: relative velocity in the layer against (7.6) (claim sed-bar-delta-v in 1D, bar 1 %)"
      study: layer_2d
      metric: delta_v_rel_error
      tolerance: 0.01
      expect: within
      runs: {1d: [d1], 2d: [d2]}
    layer_gradient:
      what: "falling layer at t = 0.161: gas density gradient inside the layer against (7.7) (claim sed-gradient-inside in 1D, bar 5 %)"
      study: layer_2d
      metric: grad_inside_rel_error
      tolerance: 0.05
      expect: within
      runs: {1d: [d1], 2d: [d2]}
  # Claim resolution-criterion-2d-3d: past h = c t_s, each run's damping rate against the one the
  # linearised SPH operator on its own lattice, N, h and K predicts (dustywave_dims: <run>__*_model).
  overdamping_vs_model:
    study: dustywave_dims
    runs: {2d: [d2_axis_k30, d2_diagonal_k30], 3d: [d3_axis_k30]}
report:
  - id: dimensions
    title: "Two and three dimensions: the factor s, the drag kernels, angular momentum"
    paragraphs:
      - >-
        The paper states that its equations generalise to two and three dimensions because they are in vector form;
        the drag of (3.3) carries the number of dimensions $s$ explicitly. In $s$ dimensions the angular average of
        $(v \cdot r)\,r/r^2$ is $v/s$, which $s$ undoes: a dust particle in gas at rest decays at the SPH-summed rate
        $\lambda = (s K/\hat\rho_j) \sum_a (m_a/\hat\rho_a) W_{aj} x_{aj}^2/(r_{aj}^2 + \eta^2)$, the continuum's $K/\hat\rho_j$ when the neighbourhood is
        isotropic and the kernel sums to one. With the dust at the centre of a gas cell ($h$ = {{ m.dimensions.h_over_dx }} $\Delta x$)
        the sum is {{ m.dimensions.summed_rate_paper_1d_diagonal | fmt(4) }}, {{ m.dimensions.summed_rate_paper_2d_diagonal | fmt(4) }}
        and {{ m.dimensions.summed_rate_paper_3d_diagonal | fmt(4) }} of the continuum's in 1D, 2D and 3D; without $s$ it would be
        {{ m.dimensions.summed_rate_without_s_2d | fmt(3) }} and {{ m.dimensions.summed_rate_without_s_3d | fmt(3) }} in 2D and 3D.
      - >-
        The same sum depends on where the dust sits (figure): with the dust on a gas site it is
        {{ m.dimensions.summed_rate_paper_1d_coincident | fmt(3) }}, {{ m.dimensions.summed_rate_paper_2d_coincident | fmt(3) }},
        {{ m.dimensions.summed_rate_paper_3d_coincident | fmt(3) }} (1D, 2D, 3D; the $\eta$ clipping removes the nearest pair), half a
        spacing away along $x$ {{ m.dimensions.summed_rate_paper_1d_half | fmt(3) }}, {{ m.dimensions.summed_rate_paper_2d_half | fmt(3) }},
        {{ m.dimensions.summed_rate_paper_3d_half | fmt(3) }}. Streaming phases see the average over these arrangements,
        {{ m.dimensions.streaming_model_paper_1d | fmt(3) }}, {{ m.dimensions.streaming_model_paper_2d | fmt(3) }} and
        {{ m.dimensions.streaming_model_paper_3d | fmt(3) }} of the continuum rate, which the streaming dustybox follows to
        {{ m.dimensions.streaming_model_error_max_paper | fmt(2) }} (claim streaming-drag-paper-kernel). The double-hump drag
        kernel of @laibe2012a, $D(q) \propto q^2 f(q)$ with ∫$D\,\mathrm{d}V$ = 1 and $s_{aj} = s K D_{aj}/(\hat\rho_a \hat\rho_j r^2)$, puts the $r^2$ in the
        kernel and needs no $\eta$: its sum varies by {{ m.dimensions.summed_rate_double_hump_1d_spread | fmt(2) }},
        {{ m.dimensions.summed_rate_double_hump_2d_spread | fmt(2) }} and {{ m.dimensions.summed_rate_double_hump_3d_spread | fmt(2) }}
        over the offsets (the paper's kernel: {{ m.dimensions.summed_rate_paper_1d_spread | fmt(2) }},
        {{ m.dimensions.summed_rate_paper_2d_spread | fmt(2) }}, {{ m.dimensions.summed_rate_paper_3d_spread | fmt(2) }}), and the
        streaming dustybox relaxes at the continuum rate with it. The paper's kernel stays the default (`drag.kernel: paper`).
      - >-
        *The 1D verdicts in 2D and 3D.* Each 1D check that has a counterpart in more dimensions is repeated there with the same
        tolerance (table): the dustybox at rest against the continuum and against its exact SPH solution, momentum, and the
        dusty wave's phase speed and damping where $h < c\,t_\mathrm{s}$ and its over-damping past $h = c\,t_\mathrm{s}$, and the falling layer against
        (7.6) and (7.7) (in 2D).
        {{ m.dimensions.generalisation_2d3d }} of the {{ m.dimensions.generalisation_checks }} 2D and 3D checks differ from
        1D ({{ m.dimensions.generalisation_mismatches | words }}). Nothing else in the solver changed for 2D and 3D: the dimension is
        data (`domain.dim`) from the case file to particles.csv.
    figures:
      - path: results/figures/dimensions_summed_rate.svg
        caption: "The SPH-summed drag rate of a dust particle in a cubic gas lattice against its offset along $x$, $h = 1.2\\,\\Delta x$, for the paper's kernel and the double hump, over the continuum's: solid with the transverse offsets at half a spacing (the staggered lattices of the runs), dotted with none (the dust on a gas lattice line)."
    tables:
      - path: results/tables/dimensions_checks.csv
        caption: "The 1D checks repeated in 2D and 3D: the worst run's value, the 1D claim's tolerance, and whether the check holds."
      - path: results/tables/dimensions_summed_rate.csv
        caption: "The lattice summed drag rate against the dust offset, per kernel and dimension, with and without the factor $s$ of (3.3)."
