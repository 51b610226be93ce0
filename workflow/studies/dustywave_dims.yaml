# The dusty wave in 1D, 2D and 3D (issue 11, item 4): cases/dustywave.yaml along an axis and along the
# lattice diagonal, at a K where h < c t_s (K = 1) and one past the resolution criterion (K = 30),
# measured by the scene's own metrics (dustysph.scenes.dustywave) and, beside each run, the linearised
# SPH operator on its lattice (dustysph.studies.dustywave_dims: the run without time stepping).
#
# Resolutions: 1D at the dispersion study's 32 per wavelength with h = dx (where the M4 lattice sums are
# exact); 2D at 32 per wavelength and 3D at 12, both with h = 2 dx, the kernel width at which the
# staggered lattices couple the phases least. The numbers behind that choice are generated, never
# typed: this study's own scan over h/dx = 1, 1.2, 1.5 (robustness variations h1p0, h1p2, h1p5 of the
# 2D and 3D runs, in robustness_dustywave_dims.json and in the scans column of the claims
# dustywave-2d, dustywave-3d, dustywave-damping-2d-3d), and the lattice study's 2D series at 16, 32, 64
# per side (lattice.d2axis_n32_h<H>__phase_speed_rel_error, workflow/studies/lattice.yaml); the
# report's section quotes both. 12 per side is the smallest 3D lattice whose kernel support 2h = 4 dx
# is under half the box. Larger resolutions (64 per side in 2D, 24 in 3D: the
# diagonal 3D wave at the 2D resolution per wavelength, about 15 minutes): large_runs, run with
# `snakemake --cores 2 --config 'studies={large: true}'`.
# t_end = 0.4 (0.4 of a period): the phase and the decay are fitted over 21 frames (2D) and 9 (3D).
order: 120               # its report section's place among the declared studies
priority: 10              # the Snakemake priority of its job: long chains start first
description: "The dusty wave in 1D, 2D and 3D, along an axis and obliquely, below and past the resolution criterion h = c t_s."
measure: dustysph.studies.dustywave_dims
plots: dustysph.plots.dustywave_dims
tables: [dustywave_dims_snapshots]   # the 2D K = 1 runs' particles at t = 0, 0.2, 0.4 (studies.snapshots)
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
  split: 2       # two variations a job (each job's start-up, a second or two, paid half as often)
  # The runs rerun at h = 2.1 dx (the lattice coupling of non-integer h/dx, see the report) and at twice
  # the step (dt c/h = 0.6); at 2N per side the K = 1 runs of 1D and 2D (64^2), and every run only under
  # --config 'studies={large: true}' (whose base runs are the large_runs: 2N is then 128^2 and 48^3,
  # far longer than the default workflow's five minutes).
  # The h/dx scan (issue 20): the 2D and 3D runs (those of the claims) at h/dx = 1, 1.2, 1.5 besides
  # their own 2 ({replace: v}: the runs set h themselves), at the claims' sizes; the 1D runs are no
  # claim's and are not rerun. dt/2: the K = 30 runs of 2D and 3D, the time stepping's share of their
  # over-damping against the lattice operator (claim resolution-criterion-2d-3d).
  # First among the ready jobs: the remedies' 2D/3D part waits for it.
  priority: 10
  variations:
    h_plus: {kernel.h_factor: {add: 0.1}}
    dt_double: {time.courant: {scale: 2}}
    dt_half: {time.courant: {scale: 0.5}}
    n_double: {gas.n: {scale: 2}, dust.n: {scale: 2}}
    n_double_all: {gas.n: {scale: 2}, dust.n: {scale: 2}}
    h1p0: {kernel.h_factor: {replace: 1.0}}
    h1p2: {kernel.h_factor: {replace: 1.2}}
    h1p5: {kernel.h_factor: {replace: 1.5}}
  runs:
    n_double: [d1_axis_k1, d1_axis_k30, d2_axis_k1, d2_diagonal_k1]
    dt_half: [d2_axis_k30, d2_diagonal_k30, d3_axis_k30]
    h1p0: ["d2_*", "d3_*"]
    h1p2: ["d2_*", "d3_*"]
    h1p5: ["d2_*", "d3_*"]
  large_only: [n_double_all]
  labels: {h_plus: "$h/\\Delta x + 0.1$", dt_double: "$2\\,\\mathrm{d}t$", dt_half: "$\\mathrm{d}t/2$", n_double: "$2N$ per side (1D, 2D)",
           n_double_all: "$2N$ per side", h1p0: "$h/\\Delta x = 1$", h1p2: "$h/\\Delta x = 1.2$", h1p5: "$h/\\Delta x = 1.5$"}
figures:
  dustywave_dims_fields: {runs: [d2_axis_k1, d2_diagonal_k1]}
metrics: [phase_speed_rel_error, damping_rate_rel_error, h_over_c_ts, phase_speed, phase_speed_exact, damping_rate,
          damping_rate_exact, max_error_v_gas]
table: [domain.dim, scene.direction, gas.n, kernel.h_factor, drag.K, h_over_c_ts, phase_speed, phase_speed_exact,
        phase_speed_rel_error, damping_rate, damping_rate_exact, damping_rate_rel_error]
report:
  - id: dustywave-dims
    title: "The dusty wave in 2D and 3D"
    paragraphs:
      - >-
        The periodic dusty wave of the dispersion study ($\theta_\mathrm{g}$ = 0.99, $\rho_\mathrm{d}$ = 100, one wavelength in the box $[0, 1]^s$, the right-moving
        eigenmode of the linear theory, velocities along the wave vector) is run in 2D and 3D with the wave vector along $x$ and along
        the lattice diagonal ($k = 2\pi\,(1, 1[, 1])$, a wavelength $\sqrt{s}$ shorter), against the same exact dispersion relation: the linear
        theory along $k$ does not depend on the dimension. 2D uses 32 particles per side, 3D 12, both with $h = 2\Delta x$: at non-integer
        $h/\Delta x$ the two staggered lattices couple through the kernel sums (the lattice error of the pulse study), in 2D as in 1D,
        and the radial kernel's 2D and 3D transform vanishes at no reciprocal-lattice wavenumber, so even $h = \Delta x$ is not exact.
        The $h/\Delta x$ scan of the claims shows it: along $x$ at $K$ = 1 the 2D phase error is {{ m.robustness_dustywave_dims["dustywave_dims.d2_axis_k1__phase_speed_rel_error@h1p0"] | fmt(2) }},
        {{ m.robustness_dustywave_dims["dustywave_dims.d2_axis_k1__phase_speed_rel_error@h1p2"] | fmt(2) }} and {{ m.robustness_dustywave_dims["dustywave_dims.d2_axis_k1__phase_speed_rel_error@h1p5"] | fmt(2) }} at $h/\Delta x$ = 1, 1.2 and 1.5, against
        {{ m.dustywave_dims.d2_axis_k1__phase_speed_rel_error | fmt(2) }} at 2 (3D: {{ m.robustness_dustywave_dims["dustywave_dims.d3_axis_k1__phase_speed_rel_error@h1p0"] | fmt(2) }}, {{ m.robustness_dustywave_dims["dustywave_dims.d3_axis_k1__phase_speed_rel_error@h1p2"] | fmt(2) }},
        {{ m.robustness_dustywave_dims["dustywave_dims.d3_axis_k1__phase_speed_rel_error@h1p5"] | fmt(2) }} and {{ m.dustywave_dims.d3_axis_k1__phase_speed_rel_error | fmt(2) }}); the linearised SPH operator
        on the same lattice, which has no time stepping, gives {{ m.robustness_dustywave_dims["dustywave_dims.d2_axis_k1__phase_speed_rel_error_model@h1p2"] | fmt(2) }}
        at $h = 1.2\Delta x$ in 2D, so the error is the lattice's, not the time stepping's. Whether it shrinks with $N$ is the lattice study's 2D series (its own
        window, $t$ = 0.2): at 16, 32 and 64 per side it gives {{ m.lattice.d2axis_n16_h1p2__phase_speed_rel_error | fmt(2) }}, {{ m.lattice.d2axis_n32_h1p2__phase_speed_rel_error | fmt(2) }}, {{ m.lattice.d2axis_n64_h1p2__phase_speed_rel_error | fmt(2) }} at $h/\Delta x$ = 1.2,
        {{ m.lattice.d2axis_n16_h1p5__phase_speed_rel_error | fmt(2) }}, {{ m.lattice.d2axis_n32_h1p5__phase_speed_rel_error | fmt(2) }}, {{ m.lattice.d2axis_n64_h1p5__phase_speed_rel_error | fmt(2) }} at 1.5 and {{ m.lattice.d2axis_n16_h2p0__phase_speed_rel_error | fmt(2) }}, {{ m.lattice.d2axis_n32_h2p0__phase_speed_rel_error | fmt(2) }}, {{ m.lattice.d2axis_n64_h2p0__phase_speed_rel_error | fmt(2) }} at 2.
        1D is run at the dispersion study's 32 per wavelength with $h = \Delta x$.
      - >-
        Where $h < c\,t_\mathrm{s}$ ($K$ = 1, $h/(c\,t_\mathrm{s})$ = {{ m.dustywave_dims.d1_axis_k1__h_over_c_ts | fmt(2) }},
        {{ m.dustywave_dims.d2_axis_k1__h_over_c_ts | fmt(2) }}, {{ m.dustywave_dims.d3_axis_k1__h_over_c_ts | fmt(2) }} in 1D, 2D,
        3D) the phase speed is off by {{ m.dustywave_dims.d1_axis_k1__phase_speed_rel_error | fmt(2) }} (1D),
        {{ m.dustywave_dims.d2_axis_k1__phase_speed_rel_error | fmt(2) }} and {{ m.dustywave_dims.d2_diagonal_k1__phase_speed_rel_error | fmt(2) }}
        (2D, axis and diagonal), {{ m.dustywave_dims.d3_axis_k1__phase_speed_rel_error | fmt(2) }} and
        {{ m.dustywave_dims.d3_diagonal_k1__phase_speed_rel_error | fmt(2) }} (3D), relative, and the damping rate by
        {{ m.dustywave_dims.d1_axis_k1__damping_rate_rel_error | fmt(2) }}, {{ m.dustywave_dims.d2_axis_k1__damping_rate_rel_error | fmt(2) }},
        {{ m.dustywave_dims.d2_diagonal_k1__damping_rate_rel_error | fmt(2) }}, {{ m.dustywave_dims.d3_axis_k1__damping_rate_rel_error | fmt(2) }},
        {{ m.dustywave_dims.d3_diagonal_k1__damping_rate_rel_error | fmt(2) }}. The 3D diagonal wave has $\sqrt{3}$ fewer kernel widths per
        wavelength than the axis wave on the same 12³ lattice; it is the one run outside the 1D bar of 2 %.
      - >-
        Past the resolution criterion ($K$ = 30, $h/(c\,t_\mathrm{s})$ = {{ m.dustywave_dims.d1_axis_k30__h_over_c_ts | fmt(2) }},
        {{ m.dustywave_dims.d2_axis_k30__h_over_c_ts | fmt(2) }}, {{ m.dustywave_dims.d3_axis_k30__h_over_c_ts | fmt(2) }}) the wave is
        over-damped in every dimension, as in 1D: the damping rate is {{ m.dustywave_dims.d1_axis_k30__damping_rate_rel_error | fmt(2) }},
        {{ m.dustywave_dims.d2_axis_k30__damping_rate_rel_error | fmt(2) }} and {{ m.dustywave_dims.d3_axis_k30__damping_rate_rel_error | fmt(2) }}
        too high (relative; 2D diagonal {{ m.dustywave_dims.d2_diagonal_k30__damping_rate_rel_error | fmt(2) }}): the drag couples
        velocities a kernel width apart, an effective viscosity that grows with $h^2 K$. The linearised SPH operator on each
        run's own lattice predicts it: {{ m.dustywave_dims.d2_axis_k30__damping_rate_rel_error_model | fmt(2) }} (2D) and
        {{ m.dustywave_dims.d3_axis_k30__damping_rate_rel_error_model | fmt(2) }} (3D) too high without time stepping; the runs damp
        less than that by the time stepping's share, which halves with $\mathrm{d}t$ (claim resolution-criterion-2d-3d).
    figures:
      - path: results/figures/dustywave_dims_fields.svg
        caption: "The particles of the 2D dusty wave at $K$ = 1 (32² gas and 32² dust particles, $h = 2\\Delta x$) at the last frame of the fitted window ($t$ ≈ 0.4): the wave vector along $x$ (top) and along the lattice diagonal (bottom: two crests across the box, a wavelength $\\sqrt{2}$ shorter). Each square is a particle, coloured by its density perturbation $\\hat\\rho$ − ⟨$\\hat\\rho$⟩ (the phase's mean at that time) and by its velocity along the wave vector, gas and dust in columns of their own; each column has one colour scale for both rows, symmetric about 0. The dust's velocity is smaller than the gas's and its crest trails the gas's (the wave moves towards $+k$): the drag couples the phases with a finite stopping time. The crests are straight and perpendicular to $k$ in both directions: the lattice's anisotropy is in the numbers above (the phase and damping errors along the axis and the diagonal), not in the shape of the wave."
    tables:
      - path: results/tables/dustywave_dims_runs.csv
        caption: "The dusty wave in each dimension, along an axis and along the lattice diagonal: phase speed and damping rate against the exact dispersion relation, below ($K$ = 1) and past ($K$ = 30) the resolution criterion $h = c\\,t_\\mathrm{s}$."
