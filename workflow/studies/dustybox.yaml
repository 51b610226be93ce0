# The dustybox study (issue 11): cases/dustybox.yaml in 1, 2 and 3 dimensions, measured by the
# scene's own metrics (dustysph.scenes.dustybox) through the generic scene study.
#
# Resolutions: the smallest lattices whose kernel support (2h = 2.4 dx) is under half the periodic box
# in 3D (8 per side), and the same number of particles per kernel volume in 1D and 2D (32 and 16 per
# side keep the runs at about a second each). Larger lattices do not change what is measured: on a
# perfect lattice every particle sees the same neighbourhood at any size, and the jittered runs
# measure the spread of the summed rate, which is a property of the jitter, not of the box. The issue's
# 32^2 and 12^3 lattices: large_runs, run with `snakemake --cores 2 --config 'studies={large: true}'`.
# "rest": the dust moves at 1e-4 (its displacement over the run is 1e-4 of a spacing: the particles'
# arrangement is frozen); "stream": at 1 (the dust streams 8 to 30 spacings through the gas: the drag
# averages over the arrangements). The angular-momentum runs (am_*) are free jittered clouds
# (domain.periodic: false), one per drag scheme.
order: 110               # its report section's place among the declared studies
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
large_runs:
  d2_jitter_rest_dh: {domain.dim: 2, gas.n: 32, dust.n: 32, dust.v0: 1.0e-4, drag.kernel: double_hump, layout.jitter: 0.3}
  d2_jitter_rest_paper: {domain.dim: 2, gas.n: 32, dust.n: 32, dust.v0: 1.0e-4, drag.kernel: paper, layout.jitter: 0.3}
  d2_jitter_stream_dh: {domain.dim: 2, gas.n: 32, dust.n: 32, dust.v0: 1.0, drag.kernel: double_hump, layout.jitter: 0.3}
  d2_jitter_stream_paper: {domain.dim: 2, gas.n: 32, dust.n: 32, dust.v0: 1.0, drag.kernel: paper, layout.jitter: 0.3}
  d2_lattice_rest_dh: {domain.dim: 2, gas.n: 32, dust.n: 32, dust.v0: 1.0e-4, drag.kernel: double_hump}
  d2_lattice_rest_paper: {domain.dim: 2, gas.n: 32, dust.n: 32, dust.v0: 1.0e-4, drag.kernel: paper}
  d2_lattice_stream_dh: {domain.dim: 2, gas.n: 32, dust.n: 32, dust.v0: 1.0, drag.kernel: double_hump}
  d2_lattice_stream_paper: {domain.dim: 2, gas.n: 32, dust.n: 32, dust.v0: 1.0, drag.kernel: paper}
  d3_jitter_rest_dh: {domain.dim: 3, gas.n: 12, dust.n: 12, dust.v0: 1.0e-4, drag.kernel: double_hump, layout.jitter: 0.3}
  d3_jitter_rest_paper: {domain.dim: 3, gas.n: 12, dust.n: 12, dust.v0: 1.0e-4, drag.kernel: paper, layout.jitter: 0.3}
  d3_jitter_stream_dh: {domain.dim: 3, gas.n: 12, dust.n: 12, dust.v0: 1.0, drag.kernel: double_hump, layout.jitter: 0.3}
  d3_jitter_stream_paper: {domain.dim: 3, gas.n: 12, dust.n: 12, dust.v0: 1.0, drag.kernel: paper, layout.jitter: 0.3}
  d3_lattice_rest_dh: {domain.dim: 3, gas.n: 12, dust.n: 12, dust.v0: 1.0e-4, drag.kernel: double_hump}
  d3_lattice_rest_paper: {domain.dim: 3, gas.n: 12, dust.n: 12, dust.v0: 1.0e-4, drag.kernel: paper}
  d3_lattice_stream_dh: {domain.dim: 3, gas.n: 12, dust.n: 12, dust.v0: 1.0, drag.kernel: double_hump}
  d3_lattice_stream_paper: {domain.dim: 3, gas.n: 12, dust.n: 12, dust.v0: 1.0, drag.kernel: paper}
robustness:
  priority: 6    # four jobs of 10-35 s: started before the short ones, so that none runs alone at the end
  split: 2       # two variations a job (each job's start-up, a second or two, paid half as often)
  # the frozen exact solution (a third of a rerun's time) only where a claim reads it under the
  # variations: the at-rest runs (dimensions' exact_sph check); the streaming and free-cloud runs' is
  # measured in the study itself
  references: ["*_rest_*"]
  # The runs rerun under the choices the case leaves open (the pair order, h/dx) and refined in dt and
  # N (dustysph.studies.variations), about 10 s a variation on one core. 2N per side: a perfect lattice
  # sees the same neighbourhood at any size, so the at-rest rates should not move; in 3D only the two
  # lattice runs of the claims are refined (8x the particles; the frozen exact solution is past its
  # size limit at 16^3 and is unmeasured there), and the free clouds are not (their exact scheme's
  # matrix grows as N^2).
  variations:
    order_random: {drag.order: random}
    h_plus: {kernel.h_factor: {add: 0.1}}
    dt_half: {time.dt: {scale: 0.5}, time.steps: {scale: 2}}
    n_double: {gas.n: {scale: 2}, dust.n: {scale: 2}}
    h1p0: {kernel.h_factor: {replace: 1.0}}
    h1p5: {kernel.h_factor: {replace: 1.5}}
    h2p0: {kernel.h_factor: {replace: 2.0}, gas.n: {at_least: 10}, dust.n: {at_least: 10}}
  # The h/dx scan (1, 1.5, 2 besides the case's 1.2; the claims' scans): the runs of the summed-rate and
  # streaming claims (not the free clouds, whose angular momentum is conserved pair by pair at any h).
  # At h = 2 dx the 3D lattices grow to 10 per side, the smallest whose support 4 dx is under half the
  # box (on a perfect periodic lattice the summed rate does not depend on the box); there only the
  # paper kernel's lattice at rest is rerun (each 3D run at 10^3 with 270 neighbours costs ~10 s), so
  # the streaming claims' worst rate and the exact-solution check are unmeasured in 3D at h = 2 dx.
  runs:
    h1p0: ["d1_*", "d2_*", "d3_*"]
    h1p5: ["d1_*", "d2_*", "d3_*"]
    h2p0: ["d1_*", "d2_*", "d3_lattice_rest_paper"]
    n_double: [d1_lattice_rest_paper, d1_lattice_rest_dh, d1_lattice_stream_paper, d1_lattice_stream_dh,
               d1_jitter_rest_paper, d1_jitter_rest_dh, d1_jitter_stream_paper, d1_jitter_stream_dh,
               d2_lattice_rest_paper, d2_lattice_rest_dh, d2_lattice_stream_paper, d2_lattice_stream_dh,
               d2_jitter_rest_paper, d2_jitter_rest_dh, d2_jitter_stream_paper, d2_jitter_stream_dh,
               d3_lattice_rest_paper, d3_lattice_stream_paper]
  labels: {order_random: "order=random", h_plus: "$h/\\Delta x + 0.1$", dt_half: "$\\mathrm{d}t/2$", n_double: "$2N$ per side",
           h1p0: "$h/\\Delta x = 1$", h1p5: "$h/\\Delta x = 1.5$", h2p0: "$h/\\Delta x = 2$"}
metrics: [decay_rate_over_continuum, summed_rate, summed_rate_without_s, summed_rate_spread, frozen_max_deviation,
          relative_displacement, momentum_drift, angular_momentum_drift]
table: [domain.dim, layout.jitter, dust.v0, drag.kernel, drag.scheme, decay_rate_over_continuum, summed_rate,
        summed_rate_without_s, frozen_max_deviation, relative_displacement, momentum_drift, angular_momentum_drift]
figures:
  dustybox_decay:
    runs: [d3_lattice_rest_paper, d3_lattice_stream_paper, d3_lattice_stream_dh]
    series: [relative_velocity]
    once: [relative_velocity_continuum]
    labels: {d3_lattice_rest_paper: "at rest, paper kernel", d3_lattice_stream_paper: "streaming, paper kernel",
             d3_lattice_stream_dh: "streaming, double hump", relative_velocity_continuum: "continuum"}
    xlabel: "$t$ [time]"
    ylabel: "$\\Delta v/\\Delta v_0$"
    yscale: log
    title: "3D dustybox, 8³ per phase"
  dustybox_slice:
    # the jittered 3D box streaming, one stopping time in: each dust particle's drag sum differs
    snapshot: {run: d3_jitter_stream_paper, time: 1.0, field: vx, deviation: true}
    title: "3D dustybox, jittered, streaming"
report:
  - id: dustybox
    title: "The dustybox in 1D, 2D and 3D"
    paragraphs:
      - >-
        The dustybox test of @laibe2011: uniform gas and dust ($\rho$ = 1 and $\theta$ = 0.5 each, so $\hat\rho_\mathrm{g} = \hat\rho_\mathrm{d} = 0.5$) fill the periodic box $[0, 1]^s$ on
        lattices of 32, 16 and 8 particles per side in 1D, 2D and 3D, the dust at the centres of the gas cells,
        $h = 1.2\,\Delta x$, $K$ = 0.25, so that the continuum relaxes the relative velocity at $1/t_\mathrm{s} = K (1/\hat\rho_\mathrm{g} + 1/\hat\rho_\mathrm{d}) = 1$.
        Drag only, stepped as in section 5 (two-stage, two sweeps, $\mathrm{d}t = t_\mathrm{s}/40$, three stopping times). The gas
        starts at rest and the dust at $\Delta v_0$ = 10⁻⁴ ("at rest": the particles' arrangement is frozen over the run)
        or 1 ("streaming": the dust slides {{ m.dustybox.d3_lattice_stream_paper__relative_displacement | fmt(2) }}
        spacings through the gas in 3D, {{ m.dustybox.d1_lattice_stream_paper__relative_displacement | fmt(2) }}
        in 1D). Jittered runs move every particle at random by up to 0.15 spacing along each axis (seeded). Each
        run is compared with the continuum decay, with the SPH-summed drag rate of (3.3) at its initial
        positions, and with the exact solution of its own SPH drag system $\exp(-A t)\,v_0$ frozen at those positions.
      - >-
        *At rest* the lattice runs decay at {{ m.dustybox.d1_lattice_rest_paper__decay_rate_over_continuum | fmt(4) }},
        {{ m.dustybox.d2_lattice_rest_paper__decay_rate_over_continuum | fmt(4) }} and
        {{ m.dustybox.d3_lattice_rest_paper__decay_rate_over_continuum | fmt(4) }} of the continuum rate (1D, 2D, 3D),
        which are the lattice summed rates {{ m.dustybox.d1_lattice_rest_paper__summed_rate | fmt(4) }},
        {{ m.dustybox.d2_lattice_rest_paper__summed_rate | fmt(4) }}, {{ m.dustybox.d3_lattice_rest_paper__summed_rate | fmt(4) }}:
        on a perfect lattice every dust particle sees the same gas, so the SPH system decays as one mode.
        Without the factor $s$ of (3.3) the same sums would be {{ m.dustybox.d2_lattice_rest_paper__summed_rate_without_s | fmt(3) }}
        in 2D and {{ m.dustybox.d3_lattice_rest_paper__summed_rate_without_s | fmt(3) }} in 3D. Jittered particles
        no longer see one neighbourhood (the summed rate spreads by {{ m.dustybox.d3_jitter_rest_paper__summed_rate_spread | fmt(2) }}
        over the dust particles in 3D) and the mean relative velocity decays at
        {{ m.dustybox.d3_jitter_rest_paper__decay_rate_over_continuum | fmt(3) }} of the continuum's; the runs still follow the exact
        solution of their SPH system to {{ m.dimensions.check_exact_sph_3d | fmt(2) }} of $\Delta v_0$ (3D, the worst of the lattice,
        jittered and both kernels), the two-stage time-stepping error.
      - >-
        *Streaming*, the paper's kernel drags the phases apart more weakly: the lattice runs relax at
        {{ m.dustybox.d1_lattice_stream_paper__decay_rate_over_continuum | fmt(3) }},
        {{ m.dustybox.d2_lattice_stream_paper__decay_rate_over_continuum | fmt(3) }} and
        {{ m.dustybox.d3_lattice_stream_paper__decay_rate_over_continuum | fmt(3) }} of the continuum rate, the jittered ones at
        {{ m.dustybox.d1_jitter_stream_paper__decay_rate_over_continuum | fmt(3) }},
        {{ m.dustybox.d2_jitter_stream_paper__decay_rate_over_continuum | fmt(3) }} and
        {{ m.dustybox.d3_jitter_stream_paper__decay_rate_over_continuum | fmt(3) }}. The pair term weights $W$ by $(v \cdot r)\,r/r^2$, so the
        summed rate depends on where the dust sits in the gas lattice (section "Two and three dimensions"), and streaming phases
        average it over every arrangement; the frozen exact solution, which keeps the initial arrangement, is then
        {{ m.dustybox.d3_lattice_stream_paper__frozen_max_deviation | fmt(2) }} of $\Delta v_0$ away (3D). With the double-hump kernel the same
        runs relax at {{ m.dustybox.d1_lattice_stream_dh__decay_rate_over_continuum | fmt(4) }},
        {{ m.dustybox.d2_lattice_stream_dh__decay_rate_over_continuum | fmt(4) }} and
        {{ m.dustybox.d3_lattice_stream_dh__decay_rate_over_continuum | fmt(4) }} (jittered:
        {{ m.dustybox.d3_jitter_stream_dh__decay_rate_over_continuum | fmt(4) }} in 3D).
      - >-
        Momentum is conserved to {{ m.dimensions.check_momentum_3d | fmt(2) }} of $\sum m|v|$ in every run. Free jittered clouds
        (the same lattices, not periodic, the dust moving obliquely) keep their angular momentum $\sum m\,r \times v$ to
        {{ m.dimensions.angular_momentum_drift_max | fmt(2) }} of $\sum m\,|r||v|$ under every drag scheme in 2D and 3D: the pair
        impulses act along the line of centres at the mid-step positions, and the section-5 position update is trapezoidal.
    figures:
      - path: results/figures/dustybox_decay.svg
        caption: "The relative velocity of the 3D dustybox against time, at rest and streaming, with the continuum decay."
      - path: results/figures/dustybox_slice.svg
        caption: "The particles of the jittered 3D dustybox (8³ gas and 8³ dust, $h = 1.2\\,\\Delta x$, the dust streaming at $\\Delta v_0 = 1$ through gas at rest) one stopping time in, in a slice through the middle of the box: gas (left) and dust (right), each particle coloured by its velocity along $x$ less the mean of its phase in the slice. On jittered particles each dust particle's SPH drag sum (3.3) differs from its neighbours', so each relaxes towards the gas at a rate of its own and the gas it pushes takes up the difference: the velocities scatter about the phases' means, with no pattern at the scale of the box (the colour bars give the scatter)."
    tables:
      - path: results/tables/dustybox_runs.csv
        caption: "Every dustybox run: the measured decay rate over the continuum's, the SPH-summed drag rate with and without the factor $s$, the deviation from the exact solution of the SPH system, and the momentum drifts."
