# The wave test of Monaghan (1997), section 7, Fig. 3: a Gaussian velocity pulse in a uniform dusty
# gas (cases/waves.yaml), measured by dustysph.studies.waves, drawn by dustysph.plots.waves. The
# parameters as stated (theta_g = 0.9, rho_d = 100, K = 500) and those for which (7.2) gives the
# paper's 0.712 (theta_g = 0.99, theta_d = 0.01: "consistent"); the consistent run again with one
# choice changed each: a linear pulse (amplitude 0.005, separating the 5 % pulse's nonlinearity),
# zero drag ((7.1)), the pair order the paper leaves open and an exact drag solve, h/dx (the paper:
# "variations of 1% depending on h / dx") and the box length (100 dx each: h / (c t_s) = 26, 2.6,
# 0.26). About 11 s in all on one core.
order: 30                # its report section's place among the declared studies
description: "The wave test (Fig. 3): the Gaussian pulse with the stated and the consistent parameters, over h/dx and the box length, against (7.1), (7.2), the exact linear solution and the linearised SPH operator."
measure: dustysph.studies.waves
plots: dustysph.plots.waves
case: cases/waves.yaml   # the parameters as stated: theta_g = 0.9, rho_d = 100, K = 500
paper: [waves]                # the paper's reported numbers it reads (src/dustysph/data/)
tables: [waves_pulse, waves_pulse_summary, waves_fig3]
figures: {waves_fig3: {}, waves_pulse_speed: {}}
runs:
  stated: {}
  # Claim waves-pulse-splits: the stated run again with the one choice that makes the sweeps symmetric on average
  stated_random_order: {drag.order: random}
  consistent: {gas.theta: 0.99, dust.theta: 0.01, time.t_end: 1.1}   # the pulses (c = 0.71) reach L/2 - 1.5 d
grids:
  # Every grid is the consistent run with one choice changed (its `set`: the consistent parameters).
  variants:
    label: "consistent_{variant}"
    set: {gas.theta: 0.99, dust.theta: 0.01, time.t_end: 1.1}
    axes:
      variant:
        values:
          small_amplitude: {scene.amplitude: 0.005}   # a linear pulse: separates the 5 % pulse's nonlinearity
          zero_drag: {physics.drag: false}            # (7.1)
  drag_variants:         # the pair order the paper leaves open, and an exact drag solve
    label: "consistent_{variant}"
    set: {gas.theta: 0.99, dust.theta: 0.01, time.t_end: 1.1}
    axes:
      variant:
        values:
          random: {drag.order: random}
          colour: {drag.order: colour}
          exact_be: {drag.scheme: exact_be, drag.sweeps: 1}
  h_sweep:               # the paper: "variations of 1% depending on h / dx"; h = 1.3 dx is the consistent run
    label: "consistent_h{h}"
    set: {gas.theta: 0.99, dust.theta: 0.01, time.t_end: 1.1}
    axes:
      h: {key: kernel.h_factor, values: {config: h_factors}}
  box_lengths:           # 100 dx each: h / (c t_s) = 26 (the consistent run, L = 2), 2.6, 0.26
    label: "consistent_{L}"
    set: {gas.theta: 0.99, dust.theta: 0.01}
    axes:
      L:
        values:          # the periodic box [-L/2, L/2), t_end scaled with L (the pulses travel the same widths)
          L0p2: {domain.xmin: -0.1, domain.xmax: 0.1, time.t_end: 0.11}
          L0p02: {domain.xmin: -0.01, domain.xmax: 0.01, time.t_end: 0.011}
config:
  fig3_times:            # the frames Fig. 3 shows (those nearest these times)
    stated: [0.0, 0.5, 1.0, 1.5, 2.0]
    consistent: [0.0, 0.2, 0.4, 0.6, 0.8]
  h_factors: [1, 1.2, 1.5, 2]   # h / dx of the sweep besides the consistent run's own 1.3
config_schema:
  type: object
  additionalProperties: false
  required: [fig3_times, h_factors]
  properties:
    fig3_times:
      type: object
      additionalProperties: false
      required: [stated, consistent]
      properties:
        stated: {type: array, items: {type: number, minimum: 0}}
        consistent: {type: array, items: {type: number, minimum: 0}}
    h_factors:           # 1.3 is the consistent run itself (the sweep's reference), not a run of the sweep
      type: array
      items: {type: number, exclusiveMinimum: 0}
      minItems: 1
      uniqueItems: true
      not: {contains: {const: 1.3}}
robustness:
  # The claims' runs (stated, its random-order counterfactual, consistent) rerun in each pair order, at
  # h/dx -+ 0.1 (1.2, 1.4), with the gas on the lattice, at 2dt and dt/2 and with 2N, 4N particles (the
  # pulse width kept in length units; N/2 cannot resolve the pulse, d = 5 dx). The h/dx sweep only
  # under the variations that do not change h itself (claim waves-h-variation); under 4N only the
  # claims' own runs (stated, consistent, the h sweep), no counterfactual. About 40 s in all on one
  # core: one job per variation.
  # The h/dx scan of the claims (issue 20): the claims' runs (stated, its random-order counterfactual,
  # consistent) at h/dx = 1, 1.2, 1.5, 2 besides their own 1.3 (h1p2 is the value h_minus also sets:
  # a scanned value is a condition, the -0.1 a perturbation, and a claim reads one or the other).
  split: false   # one job for all fourteen (each process's start-up and the scheduler's bookkeeping cost a second or more a job)
  priority: 8    # a long job: started early, so that it does not run alone at the end
  variations:
    order_dust_major: {drag.order: dust_major}
    order_distance: {drag.order: distance}
    order_random: {drag.order: random}
    h_minus: {kernel.h_factor: 1.2}
    h_plus: {kernel.h_factor: 1.4}
    placement_lattice: {layout.gas_placement: lattice}
    dt_double: {time.courant: 0.6}
    dt_half: {time.courant: 0.15}
    n_double: {gas.n: 200, dust.n: 200, scene.width: 20}
    n_quadruple: {gas.n: 400, dust.n: 400, scene.width: 40}
    h1p0: {kernel.h_factor: 1.0}
    h1p2: {kernel.h_factor: 1.2}
    h1p5: {kernel.h_factor: 1.5}
    h2p0: {kernel.h_factor: 2.0}
  runs:
    default: [stated, stated_random_order, consistent]
    order_distance: [stated, stated_random_order, consistent, "consistent_h*"]
    order_random: [stated, stated_random_order, consistent, "consistent_h*"]
    placement_lattice: [stated, stated_random_order, consistent, "consistent_h*"]
    dt_double: [stated, stated_random_order, consistent, "consistent_h*"]
    dt_half: [stated, stated_random_order, consistent, "consistent_h*"]
    n_double: [stated, stated_random_order, consistent, "consistent_h*"]
    n_quadruple: [stated, consistent, "consistent_h*"]   # convergence: the claims' own runs
  labels: {order_dust_major: "order=dust-major", order_distance: "order=distance", order_random: "order=random",
           h_minus: "$h/\\Delta x - 0.1$", h_plus: "$h/\\Delta x + 0.1$", placement_lattice: "gas placement=lattice", dt_double: "$2\\,\\mathrm{d}t$",
           dt_half: "$\\mathrm{d}t/2$", n_double: "$2N$", n_quadruple: "$4N$", h1p0: "$h/\\Delta x = 1$", h1p2: "$h/\\Delta x = 1.2$", h1p5: "$h/\\Delta x = 1.5$",
           h2p0: "$h/\\Delta x = 2$"}
report:
  - id: waves
    title: "Waves: the Gaussian pulse (Fig. 3)"
    paragraphs:
      - >-
        *Set-up.* A uniform dusty gas at rest, $c_0$ = {{ m.waves.c0 }}, $\rho_\mathrm{g}$ = {{ m.waves.rho_g }}, $\rho_\mathrm{d}$ = {{ m.waves.rho_d | fmt }},
        $K$ = {{ m.waves.K | fmt }}, is given the velocity pulse (7.3), $v$ = {{ m.waves.amplitude }} $c_0 \exp(-x^2/d^2)$ with
        $d$ = {{ m.waves.width_in_dx | fmt }}$\Delta x$, in both phases; $h$ = {{ m.waves.h_over_dx }}$\Delta x$,
        $\mathrm{d}t$ = {{ m.waves.courant }} $h/c_0$, {{ m.waves.n_particles_per_phase }} particles of each phase, pressure by (2.18)–(2.19),
        densities by (2.5)–(2.6), $\theta_\mathrm{g}$ by (2.11), the section-6 predictor–corrector with the two-stage two-sweep
        drag, pairs gas-major. The paper does not state the domain, the boundaries or how the phases interleave.
        We use the periodic box [−1, 1) (length {{ m.waves.box_length | fmt }}, so $\Delta x$ = {{ m.waves.dx | fmt }}: the
        interval of the section-5 tests, and periodic so that the pulses travel through uniform gas with no
        wall to reflect from), gas on cell centres and dust half a spacing from the gas (so both lattices are
        mirror-symmetric about the pulse centre), and no artificial viscosity (a pulse this weak forms no
        shock). These choices are in cases/waves.yaml.
      - >-
        *How the speed is measured.* At every output time the peak of each half-pulse of the gas velocity is
        located as the vertex of a least-squares parabola through the particles within $d/2$ of the fastest particle
        of that half (right half in $(0, L/2)$, left half in $(-L/2, 0)$). The speed is the slope of a straight-line fit
        of the half-separation of the two peaks against time, over the frames in which both peaks are at least
        {{ m.waves.fit_from_widths }} $d$ from the origin and from its antipode (for the consistent run
        $t$ = {{ m.waves.t_fit_first_consistent | fmt(2) }} to {{ m.waves.t_fit_last_consistent | fmt(2) }}). The same
        measurement is applied to two references: the exact linear solution of the continuum equations at the
        run's finite $K$ (every Fourier mode of the box advanced by $\exp(M t)$), and the exact solution of the
        *linearised SPH equations* on the same lattice (`studies.waves_linear`: the Bloch matrix of the SPH
        rates, no time stepping). The first says what the physics should do, the second what the kernel
        discretisation does.
      - >-
        *The open question: which parameters give 0.707 and 0.712?* With the parameters as stated
        ($\theta_\mathrm{g}$ = {{ m.waves.theta_g_stated }}, dust-to-gas mass ratio {{ m.waves.mass_ratio_stated | fmt }}), (7.2) gives
        {{ m.waves.c_infinite_drag_stated | fmt(4) }} and (7.1) {{ m.waves.c_no_drag_stated | fmt(4) }}; neither is
        near 0.707. Our run with the stated parameters moves its pulses at {{ m.waves.pulse_speed_stated | fmt(4) }}
        (exact linear theory {{ m.waves.pulse_speed_stated_linear_theory | fmt(4) }}, linearised SPH
        {{ m.waves.pulse_speed_stated_sph_linear | fmt(4) }}), so the paper's numbers cannot come from the stated
        medium. Two computed values match the paper's: (7.2) in the limit $\theta_\mathrm{d} \to 0$ at a dust-to-gas mass ratio of 1
        is $1/\sqrt{2}$ = {{ m.waves.c_infinite_drag_dilute_mass_ratio_1 | fmt(4) }} (the paper's "theory 0.707"), and (7.2)
        with $\theta_\mathrm{g}$ = {{ m.waves.theta_g_consistent }} ($\rho_\mathrm{d}$ = {{ m.waves.rho_d | fmt }}, mass ratio
        {{ m.waves.mass_ratio_consistent | fmt(3) }}) is {{ m.waves.c_infinite_drag_consistent | fmt(4) }} (the
        paper's "SPH {{ m.waves.paper_sph_speed }}"). Our answer: the paper's run most likely had
        $\theta_\mathrm{g}$ = {{ m.waves.theta_g_consistent }} rather than {{ m.waves.theta_g_stated }}, its SPH speed agreed with the full (7.2), and its
        quoted theory value is the dilute-limit formula $c_0/\sqrt{1 + f}$ at a mass ratio $f$ of one.
        The solver supports this: with $\theta_\mathrm{g}$ = {{ m.waves.theta_g_consistent }} and everything else as in the paper it gives
        {{ m.waves.pulse_speed_consistent | fmt(4) }}, {{ (m.waves.rel_error_consistent_vs_7_2 * 100) | fmt(2) }} %
        from (7.2) and {{ (m.waves.rel_error_consistent_vs_paper_sph * 100) | fmt(2) }} % from the paper's {{ m.waves.paper_sph_speed }}.
      - >-
        *Why that agreement is partly luck.* Three effects of comparable size are at work, each measured.
        (1) The kernel at $h = 1.3\Delta x$: the M4 lattice sums are exact only at $h/\Delta x$ = 1 and 2 (the B-spline
        partition of unity); at 1.3 the long-wave sound speed of continuity SPH is
        {{ m.waves.lattice_sound_speed_ratio_h1p3 | fmt(4) }} $c$ (from the lattice sums), and the dust volume fraction
        that the second sum of (2.18) sees ripples by {{ m.waves.lattice_ripple_h1p3 | fmt(2) }} with the offset
        from the dust lattice. (2) Over-damping: here $h/(c\,t_\mathrm{s})$ = {{ m.waves.h_over_c_ts_consistent | fmt(3) }}, far
        beyond the $h \lesssim c\,t_\mathrm{s}$ that strong drag needs (section "Where the scheme over-damps"), so the pulses spread
        like a diffusing wave: at $t$ = {{ m.waves.t_end_consistent }} the right pulse's peak is
        {{ m.waves.amp_ratio_consistent_to_linear_theory | fmt(2) }} of the exact linear one, and the linearised SPH
        operator predicts the same peak ({{ m.waves.amp_right_end_consistent_sph_linear | fmt(3) }} against
        {{ m.waves.amp_right_end_consistent | fmt(3) }} run). The peak of such a pulse does not move at a sound
        speed: the linearised SPH operator puts it at {{ m.waves.pulse_speed_consistent_sph_linear | fmt(4) }}.
        (3) Time stepping: the run differs from the linearised SPH by
        {{ (m.waves.rel_error_consistent_vs_sph_linear * 100) | fmt(2) }} %, and its right and left half-pulses differ
        by {{ (m.waves.half_pulse_asymmetry_consistent * 100) | fmt(2) }} % (the same at amplitude
        {{ m.waves.small_amplitude }}: {{ (m.waves.half_pulse_asymmetry_small_amplitude * 100) | fmt(2) }} %, so not
        nonlinearity). The asymmetry comes from the Gauss–Seidel pair order: with the random order, the edge
        colouring and an exact coupled solve it is {{ (m.waves.drag_variant_asymmetry[0] * 100) | fmt(2) }},
        {{ (m.waves.drag_variant_asymmetry[1] * 100) | fmt(2) }} and {{ (m.waves.drag_variant_asymmetry[2] * 100) | fmt(2) }} %,
        and the mean speed moves by up to {{ (m.waves.drag_variant_speed_spread * 100) | fmt(2) }} %.
      - >-
        *Dependence on* $h/\Delta x$*.* The paper reports variations of {{ (m.waves.paper_h_variation * 100) | fmt(1) }} % with $h/\Delta x$. Over $h/\Delta x$ = {{ m.waves.h_factors[0] }} to
        {{ m.waves.h_factors[-1] }} our speed varies by up to {{ (m.waves.h_spread_max_rel * 100) | fmt(2) }} % about the
        $h = 1.3\Delta x$ value; the linearised SPH operator predicts a spread of
        {{ (m.waves.h_spread_sph_linear_max_rel * 100) | fmt(2) }} % and follows the runs to within
        {{ (m.waves.h_sim_vs_sph_linear_max_rel * 100) | fmt(2) }} % at every $h$. We therefore do not reproduce the
        paper's ±{{ (m.waves.paper_h_variation * 100) | fmt(1) }} %; the spread is the kernel's lattice error combined with the over-damping of an under-resolved
        stopping length, both properties of the SPH equations (2.17)–(2.19) and not of our implementation.
      - >-
        *Resolving the stopping length.* Shrinking the box (still 100 particles per phase) lowers $h/(c\,t_\mathrm{s})$:
        at $h/(c\,t_\mathrm{s})$ = {{ m.waves.box_h_over_c_ts[1] | fmt(2) }} and {{ m.waves.box_h_over_c_ts[2] | fmt(2) }} the runs follow the
        linearised SPH operator to {{ (m.waves.box_rel_error_vs_sph_linear[1] * 100) | fmt(2) }} and
        {{ (m.waves.box_rel_error_vs_sph_linear[2] * 100) | fmt(2) }} %, and both sit
        {{ (m.waves.box_rel_error_vs_linear_theory[1] * 100) | fmt(2) }} and
        {{ (m.waves.box_rel_error_vs_linear_theory[2] * 100) | fmt(2) }} % from the exact linear theory: once the
        drag is resolved, what remains is the $h = 1.3\Delta x$ lattice error. (In the smallest box the pulse is no longer
        in the infinite-drag limit: its exact linear speed is {{ m.waves.resolved_speed_linear_theory | fmt(4) }}.)
        With {{ m.waves.n_particles_per_phase }} particles per phase and $d$ = {{ m.waves.width_in_dx | fmt }}$\Delta x$, the pulse cannot be both
        resolved ($h < c\,t_\mathrm{s}$) and effectively at infinite drag ($k c\,t_\mathrm{s} \ll 1$), since $d/h$ is only
        {{ m.waves.width_over_h | fmt(2) }}.
      - >-
        *Zero drag.* With $K$ = 0 the gas pulses move at {{ m.waves.pulse_speed_consistent_zero_drag | fmt(4) }}
        against (7.1) = {{ m.waves.c_no_drag_consistent | fmt(4) }}, {{ (m.waves.rel_error_zero_drag_vs_7_1 * 100) | fmt(2) }} %;
        the linearised SPH operator accounts for all but {{ (m.waves.rel_error_zero_drag_vs_sph_linear * 100) | fmt(2) }} %
        (the lattice error of $h = 1.3\Delta x$ again).
    figures:
      - path: results/figures/waves_fig3.svg
        caption: >-
          Fig. 3 regenerated: gas (dots) and dust (crosses) velocity at several times, with the exact linear
          solution (dashed). Top: the parameters as stated ($\theta_\mathrm{g}$ = {{ m.waves.theta_g_stated }}); bottom: $\theta_\mathrm{g}$ = {{ m.waves.theta_g_consistent }}.
          The pulse splits into two; at $h/(c\,t_\mathrm{s})$ = {{ m.waves.h_over_c_ts_consistent | fmt(2) }} (bottom) the SPH pulses
          spread far more than the physics allows.
      - path: results/figures/waves_pulse_speed.svg
        caption: >-
          Measured pulse speed against $h/\Delta x$ (left) and against $h/(c\,t_\mathrm{s})$ by shrinking the box (right), beside (7.2),
          the exact linear solution and the linearised SPH operator measured the same way.
    tables:
      - path: results/tables/waves_pulse_summary.csv
        caption: "Every pulse run: parameters, the references and the measured speeds (half-separation, right, left)."
