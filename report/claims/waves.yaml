# Claims of the wave test (Monaghan 1997, section 7, Fig. 3), each judged against our numbers.
- id: waves-theory-speed
  section: waves
  statement: For the wave test's parameters the infinite-drag theory (7.2) gives a wave speed of 0.707.
  paper: {value: 0.707, text: "Section 7: 'the theoretical speed of wave propagation is 0.707' (θ_g = 0.9, ρ_g = 1, ρ_d = 100)"}
  reference: paper
  ours: waves.c_infinite_drag_stated
  compare: rel
  tolerance: 0.001
  tolerance_why: A computed formula against a value printed to three figures (±0.0005 of 0.707).
  explanation:
    statement: >-
      0.707 is 1/√2, (7.2) for a dust-to-gas mass ratio of 1 in the limit θ_d → 0 (the dilute formula
      c0/√(1 + f)); for the stated θ_g = 0.9 (mass ratio 10/0.9) (7.2) gives less than half of it.
    metric: waves.c_infinite_drag_dilute_mass_ratio_1
    expect: 0.707
    atol: 0.0005
  checked_in: tests/test_waves_pulse.py::test_stated_parameters_cannot_give_the_papers_speed

- id: waves-sph-speed
  section: waves
  statement: The SPH calculation of the wave test gives a pulse speed of 0.712.
  paper: {value: 0.712, text: "Section 7: 'The SPH calculation gives 0.712'"}
  reference: paper
  ours: waves.pulse_speed_stated
  compare: rel
  tolerance: 0.01
  tolerance_why: The paper's own spread with h/Δx (±1 %).
  explanation:
    statement: >-
      With θ_g = 0.99 (θ_d = 0.01, dust-to-gas mass ratio 1/0.99), for which (7.2) rounds to 0.712, and everything
      else as stated, the solver gives a speed within the paper's 1 % of 0.712.
    metric: waves.pulse_speed_consistent
    expect: 0.712
    atol: 0.00712
  checked_in: tests/test_waves_pulse.py::test_consistent_parameters_give_a_speed_near_the_papers

- id: waves-sph-matches-theory
  section: waves
  statement: >-
    At K = 500 the drag is effectively infinite and the SPH pulse speed agrees with the infinite-drag speed (7.2)
    (0.712 against 0.707).
  paper: {value: 0.712, text: "Section 7: SPH 0.712 against theory 0.707, 'K is effectively infinite'"}
  reference: theory
  theory: waves.c_infinite_drag_consistent
  ours: waves.pulse_speed_consistent
  compare: rel
  tolerance: 0.005
  tolerance_why: >-
    The issue's target for consistent parameters and 100 particles per phase; the exact linear pulse at K = 500
    moves within 0.03 % of (7.2), and the speed measurement itself is good to 0.1 %.
  checked_in: tests/test_waves_pulse.py::test_consistent_parameters_give_a_speed_near_the_papers

- id: waves-h-variation
  section: waves
  statement: The SPH wave speed varies by about 1 % with the ratio of h to the particle spacing.
  paper: {value: 0.01, text: "Section 7: 'with variations of 1% depending on the ratio of h to the particle spacing'"}
  reference: paper
  ours: waves.h_spread_max_rel
  compare: abs
  tolerance: 0.005
  tolerance_why: The largest relative change of the speed over h/Δx = 1 to 2 against the paper's 1 %, to half a point.
  explanation:
    statement: >-
      The spread is the M4 kernel's lattice error (exact only at h/Δx = 1 and 2) combined with the over-damping of an
      unresolved stopping length (h ≫ c t_s): the linearised SPH equations on the same lattice, with no time
      stepping, predict the measured speed at every h/Δx to within 3 % (the rest is the first-order pressure/drag
      splitting at dt/t_s ≈ 8 and the pair order, which the linear operator does not contain).
    metric: waves.h_sim_vs_sph_linear_max_rel
    expect: 0.0
    atol: 0.03
  checked_in: tests/test_waves_pulse.py::test_speed_changes_with_h_over_dx_as_the_linearised_sph_predicts

- id: waves-zero-drag
  section: waves-dispersion
  statement: With zero drag sound travels at the speed (7.1).
  paper: {value: null, text: "Section 7, (7.1): c² = c0² (1 + θ_d ρ_g/(θ_g ρ_d)) when the drag is zero"}
  reference: theory
  theory: waves_dispersion.c_no_drag
  ours: waves_dispersion.zero_drag_phase_speed_n64_h1
  compare: rel
  tolerance: 0.01
  tolerance_why: The O((kh)²) kernel error at 64 particles per wavelength, (kh)² = 0.0096, with h = Δx.
  checked_in: tests/test_waves_dustywave.py::test_linearised_sph_converges_to_7_1_at_second_order_with_h_equal_dx

- id: waves-large-drag
  section: waves-dispersion
  statement: With large drag sound travels at the speed (7.2).
  paper: {value: null, text: "Section 7, (7.2): c² = c0²/(θ_g (θ_g + θ_d ρ_d/ρ_g)) when the drag is infinite"}
  reference: theory
  theory: waves_dispersion.c_infinite_drag
  ours: waves_dispersion.strong_resolved_phase_speed_n64_h1
  compare: rel
  tolerance: 0.01
  tolerance_why: >-
    At the largest K with h < c t_s (64 per wavelength, h = Δx) the exact root still sits a few tenths of a per cent
    above (7.2) (k c t_s is not small there), plus the O((kh)²) kernel error, (kh)² = 0.0096.
  checked_in: tests/test_waves_dustywave.py::test_exact_dispersion_limits_are_7_1_and_7_2_for_the_case_medium
