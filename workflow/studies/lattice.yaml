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
priority: 6               # an 18 s job: started before the short ones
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
  lattice_d1case: {series: [d1case], title: "1D lattice, the case's medium ($\\theta_\\mathrm{d} = 0.01$, $K = 1$)"}
  lattice_d1dilute: {series: [d1dilute], title: "1D lattice, a dilute medium ($\\theta_\\mathrm{d} = 10^{-4}$)"}
  lattice_d2axis: {series: [d2axis], title: "2D lattice, the wave along $x$"}
  lattice_d2diagonal: {series: [d2diagonal], title: "2D lattice, the wave along the diagonal"}
robustness:
  priority: 6    # a 17 s job: started before the short ones
  # The finest level of each series rerun at half the step: the stalls are not the time stepping's
  # (the model, which has none, predicts them; here the runs show it). One job.
  split: false
  variations:
    dt_half: {time.courant: {scale: 0.5}, time.dt: {scale: 0.5}, time.steps: {scale: 2}}
  runs: {dt_half: ["d1case_n256_*", "d1dilute_n256_*", "d2axis_n64_*"]}
  labels: {dt_half: "$\\mathrm{d}t/2$"}
report:
  - id: lattice
    title: "Convergence with $N$ at fixed $h/\\Delta x$: the dusty wave on lattices"
    paragraphs:
      - >-
        A referee asks of any SPH result whether it converges as the particles get more at a fixed $h/\Delta x$. The
        periodic dusty wave of the dispersion study ($\theta_\mathrm{g}$ = 0.99, $\rho_\mathrm{d}$ = 100, $K$ = 1, so $h < c\,t_\mathrm{s}$) is run on
        lattices of $N$ = 32, 64, 128 and 256 particles per wavelength in 1D, at $h/\Delta x$ = 1, 1.1, 1.2, 1.3, 1.5 and 2,
        and its phase-speed and damping errors against the exact dispersion relation are set beside what the
        linearised SPH equations on the same lattice predict without any time stepping (the lattice operator:
        one Bloch matrix per wavenumber, the run's own initial state evolved to the run's frame times and
        fitted as the run is). A dilute medium ($\theta_\mathrm{d}$ = 10⁻⁴, $K$ = 0.02, the same stopping time) isolates the gas
        lattice's own error, since the dust's coupling to the lattice scales with $\theta_\mathrm{d}$.
      - >-
        *1D.* At $h = \Delta x$ the phase error falls from {{ m.lattice.d1case_n32_h1p0__phase_speed_rel_error | fmt(2) }}
        at $N$ = 32 to {{ m.lattice.d1case_n256_h1p0__phase_speed_rel_error | fmt(2) }} at 256, and at $h = 2\Delta x$ from
        {{ m.lattice.d1case_n32_h2p0__phase_speed_rel_error | fmt(2) }} to {{ m.lattice.d1case_n256_h2p0__phase_speed_rel_error | fmt(2) }};
        the damping error goes to the lattice's own limit, {{ m.lattice.d1case_h1p0__damping_rate_rel_error_model_limit | fmt(2) }}
        and {{ m.lattice.d1case_h2p0__damping_rate_rel_error_model_limit | fmt(2) }} (the $\eta$ clipping of close pairs).
        At $h = 1.1\Delta x$ and $1.2\Delta x$ the phase error stalls: {{ m.lattice.d1case_n256_h1p1__phase_speed_rel_error | fmt(3) }}
        and {{ m.lattice.d1case_n256_h1p2__phase_speed_rel_error | fmt(3) }} at $N$ = 256, slopes in $N$ of
        {{ m.lattice.d1case_h1p1__phase_speed_rel_error_slope | fmt(2) }} and {{ m.lattice.d1case_h1p2__phase_speed_rel_error_slope | fmt(2) }};
        the dilute medium stalls at {{ m.lattice.d1dilute_n256_h1p1__phase_speed_rel_error | fmt(3) }} and
        {{ m.lattice.d1dilute_n256_h1p2__phase_speed_rel_error | fmt(3) }}, the gas's own lattice sound-speed
        error ({{ m.lattice.d1dilute_h1p1__gas_sound_speed_error | fmt(3) }}, {{ m.lattice.d1dilute_h1p2__gas_sound_speed_error | fmt(3) }}).
        At $h = 1.3\Delta x$ and $1.5\Delta x$ the error does not converge at all: a mode of the lattice in which gas and dust
        move against each other (its frequency grows with $N$) crosses the wave at $N$ ≈
        {{ m.lattice.d1case_h1p3__optical_crossing_n | fmt(3) }} and {{ m.lattice.d1case_h1p5__optical_crossing_n | fmt(3) }}
        per wavelength and hybridises with it. The cubic spline's transform, a power of $\mathrm{sinc}(kh/2)$, vanishes at
        every reciprocal-lattice wavenumber $2\pi m/\Delta x$ only where $h/\Delta x$ is whole: elsewhere the SPH sums see the
        wave's image at $k + 2\pi m/\Delta x$ at an amplitude that does not shrink with $N$. The lattice operator predicts
        every one of these runs (the phase to {{ m.lattice.d1case_h1p2__phase_speed_rel_error_max_residual | fmt(2) }}
        at $h = 1.2\Delta x$ over all $N$, the time stepping's share): the error belongs to the equations on the
        lattice, not to the time integration.
      - >-
        *2D.* The radial M4 kernel's 2D transform is zero at no reciprocal-lattice wavenumber, so no $h/\Delta x$ is
        exact; at $h = 2\Delta x$ the error along $x$ stays at {{ m.lattice.d2axis_n64_h2p0__phase_speed_rel_error | fmt(2) }}
        at 64 per side (diagonal {{ m.lattice.d2diagonal_n64_h2p0__phase_speed_rel_error | fmt(2) }}), against
        {{ m.lattice.d2axis_n64_h1p2__phase_speed_rel_error | fmt(2) }} at $1.2\Delta x$ and
        {{ m.lattice.d2axis_n64_h1p5__phase_speed_rel_error | fmt(2) }} at $1.5\Delta x$: this scan is why the 2D and 3D
        dusty waves of the dimension study run at $h = 2\Delta x$. 2D lattices are linearly unstable: the lattice
        operator's largest growth rate at 64 per side is {{ m.lattice.d2axis_h2p0__max_growth_rate | fmt(3) }} $c/L$
        at $h = 2\Delta x$ ({{ m.lattice.d2axis_h2p0__growth_e_folds | fmt(2) }} e-folds over these runs, from round-off:
        harmless here, not in longer or finer runs).
    figures:
      - path: results/figures/lattice_d1case.svg
        caption: "1D lattices, the case's medium: |phase-speed| and |damping| error against $N$ per wavelength, one line per $h/\\Delta x$ (markers: the runs; dashed: the lattice operator), with the fitted slope."
      - path: results/figures/lattice_d1dilute.svg
        caption: "1D lattices, a dilute medium ($\\theta_\\mathrm{d}$ = 10⁻⁴): the same; the stall at non-whole $h/\\Delta x$ is the gas lattice's own sound-speed error."
      - path: results/figures/lattice_d2axis.svg
        caption: "2D lattices, the wave along $x$: error against $N$ per side, one line per $h/\\Delta x$."
      - path: results/figures/lattice_d2diagonal.svg
        caption: "2D lattices, the wave along the diagonal."
