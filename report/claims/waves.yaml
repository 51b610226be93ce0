# Claims of the wave test (Monaghan 1997, section 7, Fig. 3) and of the dusty-wave dispersion study,
# checked by studies waves and waves_dispersion (workflow/studies/waves.yaml, waves_dispersion.yaml),
# each with its robustness and convergence (robustness_waves, robustness_waves_dispersion).  The pulse
# runs are rerun in each pair order, at h/dx -+ 0.1, with the gas on the lattice, at 2dt and dt/2 and
# with 2N, 4N particles (the pulse width kept in length units; N/2 cannot resolve it); the dusty wave
# at 2dt, dt/2, N/2, 2N.
- id: waves-theory-speed
  section: waves
  statement: For the wave test's parameters the infinite-drag theory (7.2) gives a wave speed of 0.707.
  paper: {value: 0.707, text: "Section 7: 'the theoretical speed of wave propagation is 0.707' ($\\theta_\\mathrm{g}$ = 0.9, $\\rho_\\mathrm{g}$ = 1, $\\rho_\\mathrm{d}$ = 100)"}
  reference: paper
  ours: waves.c_infinite_drag_stated
  compare: rel
  tolerance: 0.001
  tolerance_why: A computed formula against a value printed to three figures (±0.0005 of 0.707).
  evidence:   # was the counterfactual: it changes parameters the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: [dust.theta, dust.rho]
      choice: "dust-to-gas mass ratio 1 in the dilute limit $\\theta_\\mathrm{d} \\to 0$ (the formula $c_0/\\sqrt{1 + f}$)"
      ours: waves.c_infinite_drag_dilute_mass_ratio_1
  note: "For the stated $\\theta_\\mathrm{g}$ = {{ m.waves.theta_g_stated }} (mass ratio {{ m.waves.mass_ratio_stated | fmt(3) }}) (7.2) gives less than half of 0.707."
  checked_in: tests/test_waves_pulse.py::test_stated_parameters_cannot_give_the_papers_speed
  robustness: {none: "a closed form, (7.2) at the stated parameters: no discretisation and no unstated choice enters"}

- id: waves-sph-speed
  section: waves
  statement: The SPH calculation of the wave test gives a pulse speed of 0.712.
  paper: {value: 0.712, text: "Section 7: 'The SPH calculation gives 0.712'"}
  reference: paper
  ours: waves.pulse_speed_stated
  compare: rel
  tolerance: 0.01
  tolerance_why: The paper's own spread with $h/\Delta x$ (±1 %).
  evidence:   # was the counterfactual: it changes a parameter the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: gas.theta
      choice: "$\\theta_\\mathrm{g}$ = 0.99 ($\\theta_\\mathrm{d}$ = 0.01), for which (7.2) rounds to 0.712"
      ours: waves.pulse_speed_consistent
  robustness:
    from: robustness_waves
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_lattice, dt_half, n_double]
    convergence: {dt: [dt_double, base, dt_half], N: [base, n_double, n_quadruple]}
    scans:   # the h/Δx scan (issue 20); h/Δx ± 0.1 stays a perturbation
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.3, h1p5: 1.5, h2p0: 2.0}, paper: 1.3, semi_discrete: waves.pulse_speed_stated_sph_linear}
  checked_in: tests/test_waves_pulse.py::test_consistent_parameters_give_a_speed_near_the_papers

- id: waves-sph-matches-theory
  section: waves
  statement: >-
    At $K$ = 500 the drag is effectively infinite and the SPH pulse speed agrees with the infinite-drag speed (7.2)
    (0.712 against 0.707); $\theta_\mathrm{g}$ = 0.99, for which the paper's numbers are consistent.
  paper: {value: 0.712, text: "Section 7: SPH 0.712 against theory 0.707, '$K$ is effectively infinite'"}
  reference: theory
  theory: waves.c_infinite_drag_consistent
  theory_from: {formula: "(7.2) at $\\theta_\\mathrm{g} = 0.99$, $\\rho_\\mathrm{g} = 1$, $\\rho_\\mathrm{d} = 100$"}
  ours: waves.pulse_speed_consistent
  compare: rel
  tolerance: 0.005
  tolerance_why: >-
    Half a per cent, for consistent parameters and 100 particles per phase: the exact linear pulse at $K$ = 500
    moves within 0.03 % of (7.2), and the speed measurement itself is good to 0.1 %.
  note: >-
    The agreement rests on errors that cancel, and so is not a reproduction: the linearised SPH equations on the
    same lattice (no time stepping) move the pulse at {{ m.waves.pulse_speed_consistent_sph_linear | fmt(4) }} at
    $h = 1.3\Delta x$ (the $h = 1.3\Delta x$ lattice error, {{ m.waves.lattice_sound_speed_ratio_h1p3 | fmt(4) }} $c$ at long
    wavelengths, and the over-damping of an unresolved stopping length, $h/(c\,t_\mathrm{s})$ =
    {{ m.waves.h_over_c_ts_consistent | fmt(3) }}), {{ (100 * m.waves.pulse_speed_consistent_sph_linear / m.waves.c_infinite_drag_consistent - 100) | fmt(2) }} %
    from (7.2), and the time stepping at $\mathrm{d}t$ far above the stopping time puts the run
    {{ (100 * m.waves.rel_error_consistent_vs_sph_linear) | fmt(2) }} % from the equations, back onto (7.2); the scan over
    $h/\Delta x$ (the scans column) finds the agreement at 1.3 only.
  robustness:
    from: robustness_waves
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_lattice, dt_half, n_double]
    convergence: {dt: [dt_double, base, dt_half], N: [base, n_double, n_quadruple]}
    scans:   # the h/Δx scan (issue 20); h/Δx ± 0.1 stays a perturbation
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.3, h1p5: 1.5, h2p0: 2.0}, paper: 1.3, semi_discrete: waves.pulse_speed_consistent_sph_linear}
  checked_in: tests/test_waves_pulse.py::test_consistent_parameters_give_a_speed_near_the_papers

- id: waves-h-variation
  section: waves
  statement: The SPH wave speed varies by about 1 % with the ratio of $h$ to the particle spacing (largest relative change over $h/\Delta x$ = 1 to 2, $\theta_\mathrm{g}$ = 0.99).
  paper: {value: 0.01, text: "Section 7: 'with variations of 1% depending on the ratio of $h$ to the particle spacing'"}
  reference: paper
  ours: waves.h_spread_max_rel
  compare: abs
  tolerance: 0.005
  tolerance_why: The largest relative change of the speed over $h/\Delta x$ = 1 to 2 against the paper's 1 %, to half a point.
  model:
    name: "linearised SPH equations on the same lattice (no time stepping)"
    inputs: computed
    statement: >-
      The exact solution of the linearised SPH operator, measured the same way, predicts the spread we measure:
      the M4 lattice error (exact only at $h/\Delta x$ = 1 and 2) and the over-damping of an unresolved stopping length
      are properties of the SPH equations (2.17)–(2.19), and they contradict the paper's 1 %.
    predicts: waves.h_spread_sph_linear_max_rel
    compare: rel
    tolerance: 0.1
    tolerance_why: >-
      The operator has no time stepping; the runs differ from it by the first-order pressure/drag splitting at
      dt/t_s ≈ 8 (a few per cent per speed), which moves a spread of tens of per cent by up to a tenth of itself.
  robustness:
    from: robustness_waves
    variations: [order_distance, order_random, placement_lattice, dt_half, n_double]
    convergence: {dt: [dt_double, base, dt_half], N: [base, n_double, n_quadruple]}
  checked_in: tests/test_waves_pulse.py::test_speed_changes_with_h_over_dx_as_the_linearised_sph_predicts

- id: waves-pulse-splits
  section: waves
  statement: "Fig. 3: the initial pulse splits into two equal disturbances, one propagating to the left and one to the right (stated parameters): relative difference of the two peak amplitudes at the last fitted frame."
  paper: {value: null, text: "An initial gaussian velocity perturbation has split into two disturbances, one propagating to the left and one to the right."}
  reference: zero
  ours: waves.amp_asymmetry_stated
  compare: abs
  tolerance: 0.01
  tolerance_why: "The initial state and both lattices are mirror-symmetric about the pulse centre, so the equations give two equal disturbances; 1 % of the amplitude is what Fig. 3 can show."
  counterfactual:
    kind: unstated
    changes: drag.order
    choice: "pairs in random order (drag.order = random) instead of gas-major"
    ours: waves.amp_asymmetry_stated_cf
  note: "A Gauss–Seidel sweep in gas-major order treats left and right differently; the speeds of the two halves also differ (consistent parameters: {{ (100 * m.waves.half_pulse_asymmetry_consistent) | fmt(2) }} %)."
  robustness:
    from: robustness_waves
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_lattice, dt_half, n_double]
    convergence: {dt: [dt_double, base, dt_half], N: [base, n_double, n_quadruple]}
    scans:   # the h/Δx scan (issue 20); h/Δx ± 0.1 stays a perturbation
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.3, h1p5: 1.5, h2p0: 2.0}, paper: 1.3}
  checked_in: "study waves"

- id: waves-phases-together
  section: waves
  statement: "Fig. 3: the drag is large enough to keep the dust and gas moving together (stated parameters): largest $|v_\\mathrm{g} - v_\\mathrm{d}|$ over the run, the dust velocity interpolated to the gas particles, over the pulse amplitude."
  paper: {value: null, text: "The drag factor is sufficiently large to keep the dust and gas moving together."}
  reference: zero
  ours: waves.relative_velocity_max_stated
  compare: abs
  tolerance: 0.01
  tolerance_why: "'Together' to the precision of the figure, 1 % of the amplitude; the continuum relative velocity at $K$ = 500 is of order $\\omega\\,t_\\mathrm{s}$ ≈ 0.4 % of it."
  evidence:   # was the counterfactual: it changes a parameter the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: gas.theta
      choice: "$\\theta_\\mathrm{g}$ = 0.99 ($\\theta_\\mathrm{d}$ = 0.01), the parameters of the paper's 0.712"
      ours: waves.relative_velocity_max_consistent
  robustness:
    from: robustness_waves
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_lattice, dt_half, n_double]
    convergence: {dt: [dt_double, base, dt_half], N: [base, n_double, n_quadruple]}
    scans:   # the h/Δx scan (issue 20); h/Δx ± 0.1 stays a perturbation
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.3, h1p5: 1.5, h2p0: 2.0}, paper: 1.3}
  checked_in: "study waves"

- id: waves-zero-drag
  section: waves-dispersion
  statement: With zero drag sound travels at the speed (7.1) (periodic dusty wave, 64 particles per wavelength, $h = \Delta x$).
  paper: {value: null, text: "Section 7, (7.1): $c^2 = c_0^2 (1 + \\theta_\\mathrm{d} \\rho_\\mathrm{g}/(\\theta_\\mathrm{g} \\rho_\\mathrm{d}))$ when the drag is zero"}
  reference: theory
  theory: waves_dispersion.c_no_drag
  theory_from: {formula: "(7.1) at the dusty wave's $\\theta_\\mathrm{g}$, $\\rho_\\mathrm{g}$, $\\rho_\\mathrm{d}$"}
  ours: waves_dispersion.zero_drag_phase_speed_n64_h1
  compare: rel
  tolerance: 0.01
  tolerance_why: The $O((kh)^2)$ kernel error at 64 particles per wavelength, $(kh)^2$ = 0.0096, with $h = \Delta x$.
  robustness:
    from: robustness_waves_dispersion
    variations: [h_minus, h_plus, dt_half, n_double]
    convergence: {dt: [dt_double, base, dt_half], N: [n_half, base, n_double]}
    scans:   # the h/Δx scan (issue 20); the paper's 1.3 is a scanned value, h/Δx ± 0.1 a perturbation
      kernel.h_factor: {at: {base: 1.0, h1p2: 1.2, h_paper: 1.3, h1p5: 1.5, h2p0: 2.0}, paper: 1.3}
  checked_in: tests/test_waves_dustywave.py::test_linearised_sph_converges_to_7_1_at_second_order_with_h_equal_dx

- id: waves-large-drag
  section: waves-dispersion
  statement: With large drag sound travels at the speed (7.2) (the largest $K$ with $h < c\,t_\mathrm{s}$, $K$ = 30, at 64 particles per wavelength and $h = \Delta x$).
  paper: {value: null, text: "Section 7, (7.2): $c^2 = c_0^2/(\\theta_\\mathrm{g} (\\theta_\\mathrm{g} + \\theta_\\mathrm{d} \\rho_\\mathrm{d}/\\rho_\\mathrm{g}))$ when the drag is infinite"}
  reference: theory
  theory: waves_dispersion.c_infinite_drag
  theory_from: {formula: "(7.2) at the dusty wave's $\\theta_\\mathrm{g}$, $\\rho_\\mathrm{g}$, $\\rho_\\mathrm{d}$"}
  ours: waves_dispersion.strong_resolved_phase_speed_n64_h1
  compare: rel
  tolerance: 0.01
  tolerance_why: >-
    At the largest $K$ with $h < c\,t_\mathrm{s}$ (64 per wavelength, $h = \Delta x$) the exact root still sits a few tenths of a per cent
    above (7.2) ($k c\,t_\mathrm{s}$ is not small there), plus the $O((kh)^2)$ kernel error, $(kh)^2$ = 0.0096.
  note: "At the paper's $h = 1.3\\Delta x$ the strongest resolved drag is $K$ = {{ m.waves_dispersion.strong_resolved_K_n64_h1p3 | int }}, whose speed is {{ (100 * m.waves_dispersion.strong_resolved_rel_error_vs_7_2_n64_h1p3) | fmt(2) }} % from (7.2)."
  robustness:
    from: robustness_waves_dispersion
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, dt_half, n_double]
    convergence: {dt: [dt_double, base, dt_half], N: [n_half, base, n_double]}
    scans:   # the h/Δx scan (issue 20); the paper's 1.3 is a scanned value, h/Δx ± 0.1 a perturbation
      kernel.h_factor: {at: {base: 1.0, h1p2: 1.2, h_paper: 1.3, h1p5: 1.5, h2p0: 2.0}, paper: 1.3}
  checked_in: tests/test_waves_dustywave.py::test_exact_dispersion_limits_are_7_1_and_7_2_for_the_case_medium
