# Beyond the paper (issue 14): the remedies for the failures the suite found. None of these is a claim
# of Monaghan (1997): each states what a remedy should achieve (the issue's goals) and is judged on the
# same ladder, against the suite's own measurements (workflow/studies/remedies.yaml, the
# performance and work-precision studies). The paper's scheme stays the default everywhere.
- id: remedy-reconstruction-operator
  section: remedies
  statement: "Beyond the paper: reconstructing the velocities to each pair's midpoint (MC-limited gradients, after {@price2020}) removes the over-damping of the SPH equations themselves: the linearised SPH operator of the dusty wave at 64 per wavelength, $h = \\Delta x$, damps the $K$ = 100 mode ($h/(c\\,t_\\mathrm{s})$ = 3.1) within 3 % of the exact rate."
  paper: {value: null, text: "Not in the paper (the suite's remedy): the paper's waves test only the limits (7.1), (7.2)"}
  reference: zero
  ours: remedies.operator_reconstruction_k100
  compare: abs
  tolerance: 0.03
  tolerance_why: "The damping within 3 % of the exact mode: at this resolution the paper's scheme is within it at $K$ = 30 and misses it by far at $K$ = 100 (the damping table of this section), so the bar separates a resolved decay from an over-damped one. The reconstruction is exact for linear fields, so what it leaves is $O((kh)^2)$ ≈ 1 % at 64 per wavelength; the paper's operator is off by a factor of 2.7."
  note: "The paper's operator: {{ m.remedies.operator_paper_k30 | fmt(3) }} at $K$ = 30 and {{ m.remedies.operator_paper_k100 | fmt(3) }} at $K$ = 100; with the reconstruction {{ m.remedies.operator_reconstruction_k30 | fmt(2) }} and {{ m.remedies.operator_reconstruction_k100 | fmt(2) }} (no time stepping: `studies.waves_linear`)."
  checked_in: "rule study_remedies; tests/test_remedies.py::test_reconstructed_drag_leaves_a_common_linear_field_alone"
  robustness:
    from: robustness_remedies
    variations: [h_plus, n_double]
    convergence: {N: [base, n_double]}
    scans:   # the h/Δx scan: the part's own h is Δx
      kernel.h_factor: {at: {base: 1.0, h1p2: 1.2, h1p5: 1.5, h2p0: 2.0}}

- id: remedy-damping-k30
  section: remedies
  statement: "Beyond the paper: with the midpoint reconstruction and the Strang coupling (symmetric sweeps) the dusty wave at 64 per wavelength, $h = \\Delta x$, $K$ = 30, at the paper's $\\mathrm{d}t$, damps within 3 % of the exact mode."
  paper: {value: null, text: "Not in the paper (the suite's remedy)"}
  reference: zero
  ours: remedies.damping_remedies_k30
  compare: abs
  tolerance: 0.03
  tolerance_why: "The over-damping remedy's bar: the damping within 3 % of the exact mode (see remedy-reconstruction-operator)."
  model:
    name: "the reconstructed operator's damping times Strang's drift $(b/2) \\coth(b/2)$"
    inputs: computed
    statement: "A split step carries the phases' relative drift at $(b/2) \\coth(b/2)$ of the exact one (theory.drag.strang_drift_factor, $b = \\mathrm{d}t/t_\\mathrm{s}$); the damping of the strongly coupled wave is proportional to it."
    predicts: remedies.model_remedies_k30
    compare: abs
    tolerance: 0.005
    tolerance_why: "The drift model is exact for one stiff pair with a constant force; the wave's force varies over a period, so a few tenths of a percent."
  note: "The paper's scheme {{ m.remedies.damping_paper_k30 | fmt(3) }} (its spatial over-damping {{ m.remedies.operator_paper_k30 | fmt(3) }} and its first-order coupling {{ m.remedies.drift_lie_k30 | fmt(3) }} cancel); the reconstruction alone {{ m.remedies.damping_reconstruction_k30 | fmt(3) }}; Strang alone {{ m.remedies.damping_strang_k30 | fmt(3) }}."
  checked_in: "rule study_remedies"
  robustness:
    from: robustness_remedies
    variations: [h_plus, dt_half, n_double]
    convergence: {dt: [base, dt_half], N: [base, n_double]}
    scans:   # the h/Δx scan: the part's own h is Δx
      kernel.h_factor: {at: {base: 1.0, h1p2: 1.2, h1p5: 1.5, h2p0: 2.0}}

- id: remedy-damping-k100
  section: remedies
  statement: "Beyond the paper: with the midpoint reconstruction and the Strang coupling (symmetric sweeps) the dusty wave at 64 per wavelength, $h = \\Delta x$, $K$ = 100 ($h/(c\\,t_\\mathrm{s})$ = 3.1), at the paper's $\\mathrm{d}t$, damps within 3 % of the exact mode."
  paper: {value: null, text: "Not in the paper (the suite's remedy)"}
  reference: zero
  ours: remedies.damping_remedies_k100
  compare: abs
  tolerance: 0.03
  tolerance_why: "The over-damping remedy's bar: the damping within 3 % of the exact mode (see remedy-reconstruction-operator)."
  evidence:   # was the counterfactual: it changes a rule the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: time.courant
      choice: "$\\mathrm{d}t/2$ ($\\mathrm{d}t\\,c/h$ = 0.15)"
      ours: remedies.damping_remedies_dt_half_k100
  model:
    name: "the reconstructed operator's damping times Strang's drift $(b/2) \\coth(b/2)$"
    inputs: computed
    statement: "At $b = \\mathrm{d}t/t_\\mathrm{s}$ = 0.94 the Strang split carries the relative drift at $(b/2) \\coth(b/2)$ = 1.07 of the exact one: a time-step error, second order, that the reconstruction does not touch."
    predicts: remedies.model_remedies_k100
    compare: abs
    tolerance: 0.005
    tolerance_why: "The drift model is exact for one stiff pair with a constant force; the wave's force varies over a period, so a few tenths of a percent."
  note: "The paper's scheme {{ m.remedies.damping_paper_k100 | fmt(3) }}; the reconstruction alone {{ m.remedies.damping_reconstruction_k100 | fmt(3) }} (the paper's first-order coupling drifts at {{ m.remedies.drift_lie_k100 | fmt(3) }}); at $\\mathrm{d}t/2$ the drift model predicts {{ m.remedies.model_remedies_dt_half_k100 | fmt(3) }}."
  checked_in: "rule study_remedies; study economy (case dustywave_k100)"
  robustness:
    from: robustness_remedies
    variations: [h_plus, dt_half, n_double]
    convergence: {dt: [base, dt_half], N: [base, n_double]}
    scans:   # the h/Δx scan: the part's own h is Δx
      kernel.h_factor: {at: {base: 1.0, h1p2: 1.2, h1p5: 1.5, h2p0: 2.0}}

- id: remedy-k1-unchanged
  section: remedies
  statement: "Beyond the paper: where the wave is resolved ($K$ = 1, $h/(c\\,t_\\mathrm{s})$ = 0.03) the midpoint reconstruction leaves its damping as it was."
  paper: {value: null, text: "Not in the paper (the suite's remedy)"}
  reference: zero
  ours: remedies.k1_change_reconstruction
  compare: abs
  tolerance: 0.002
  tolerance_why: "A tenth of the 2 % bar of the resolved dusty wave (waves-dispersion): a change the dispersion table would not show. The reconstruction acts only where both phases' slopes agree, and then removes only the part of the relative velocity the field's gradient makes across the pair."
  note: "Damping error at $K$ = 1: {{ m.remedies.damping_paper_k1 | fmt(3) }} with the paper's scheme, {{ m.remedies.damping_reconstruction_k1 | fmt(3) }} with the reconstruction ({{ m.remedies.damping_remedies_k1 | fmt(3) }} with the Strang coupling too, whose own time error differs from the section-6 step's)."
  checked_in: "rule study_remedies"
  robustness:
    from: robustness_remedies
    variations: [h_plus, dt_half, n_double]
    convergence: {dt: [base, dt_half], N: [base, n_double]}
    scans:   # the h/Δx scan: the part's own h is Δx
      kernel.h_factor: {at: {base: 1.0, h1p2: 1.2, h1p5: 1.5, h2p0: 2.0}}

- id: remedy-strang-order
  section: remedies
  statement: "Beyond the paper: the Strang coupling (half a drag step, the section-6 step without drag, half a drag step) with symmetric sweeps of the paper's two-stage update is second order in time: on the dusty wave at $K$ = 10 (64 per wavelength, $h = \\Delta x$) the mode's decay and phase converge in $\\mathrm{d}t$ at an observed order of at least 1.8, judged on the last two orders of six levels ($\\mathrm{d}t\\,c/h$ = 0.4 to 0.0125, ratio 2)."
  paper: {value: null, text: "Section 6 couples pressure and drag to first order (the suite's observed orders of the paper's step are in the note); no second-order coupling is proposed"}
  reference: threshold
  threshold: 1.8
  ours: remedies.order_strang
  compare: at_least
  tolerance: 0.0
  tolerance_why: "1.8 is the allowance below 2 for a measured order of a second-order scheme. Ours is the smaller of the last two observed orders of the mode's decay $|a(t)/a(0)|$ and of its phase (`studies.remedies.asymptotic_order`), so ours ≥ 1.8 is `claims.order_holds` on both ladders: the claims' one definition of an asymptotic order (at least 5 levels, the last two orders decide)."
  model:
    name: "a first-order term $B\\,\\mathrm{d}t$ beside Strang's $A\\,\\mathrm{d}t^2$ ($r = B/(A\\,\\mathrm{d}t)$ from the first observed order)"
    inputs: measured
    statement: "The two-stage update's local error $0.01\\,b^2$ of (4.4) is first order in the end: an error $A\\,\\mathrm{d}t^2 + B\\,\\mathrm{d}t$ has observed orders $\\log_2(4 (3 + 2r)/(3 + 4r))$, $r = B/(A\\,\\mathrm{d}t)$ doubling per level, falling from near 2 towards 1. Fitted to the first observed order of each ladder, it predicts the last two."
    predicts: remedies.order_strang_two_term
    compare: abs
    tolerance: 0.01
    tolerance_why: "The expansion drops the dt³ term. In the same runs with the exact pair update, where only Strang's own terms remain, that term moves no observed order by more than a fifth of this (remedy-strang-order-exponential, shown in the note)."
  note: "Observed orders ($p_i$ over $\\mathrm{d}t\\,c/h$ = 0.4 … 0.0125; the last two decide): decay {{ m.remedies.order_strang_amplitude_convergence }}, phase {{ m.remedies.order_strang_phase_convergence }}; the two-term model, $r$ fitted to the first order, predicts the rest as {{ m.remedies.order_strang_amplitude_two_term[1:] | map('fmt', 3) | join(', ') }} (decay) and {{ m.remedies.order_strang_phase_two_term[1:] | map('fmt', 3) | join(', ') }} (phase). With the exact pair update (remedy-strang-order-exponential): decay {{ m.remedies.order_strang_exponential_amplitude_convergence }}, phase {{ m.remedies.order_strang_exponential_phase_convergence }}. The paper's step: decay {{ m.remedies.order_paper_amplitude_convergence }}; Strang with gas-major sweeps: {{ m.remedies.order_strang_gas_major_amplitude_convergence }}; with the reconstruction too: {{ m.remedies.order_remedies_amplitude_convergence }}."
  checked_in: "rule study_remedies; tests/test_remedies.py::test_the_two_stage_update_under_strang_falls_towards_first_order"
  robustness:
    from: robustness_remedies
    variations: [h_plus]
    scans:   # the h/Δx scan: the part's own h is Δx
      kernel.h_factor: {at: {base: 1.0, h1p2: 1.2, h1p5: 1.5, h2p0: 2.0}}

- id: remedy-strang-order-exponential
  section: remedies
  statement: "Beyond the paper: the Strang coupling with symmetric sweeps of the exact pair update (drag.scheme: exponential) is second order in time: on the dusty wave at $K$ = 10 (64 per wavelength, $h = \\Delta x$) the mode's decay and phase converge in $\\mathrm{d}t$ at an observed order of at least 1.8, judged on the last two orders of six levels ($\\mathrm{d}t\\,c/h$ = 0.4 to 0.0125, ratio 2)."
  paper: {value: null, text: "Not in the paper: the exact pair update is that of @loren2014; the paper's pair update is the two-stage scheme (4.7)–(4.10)"}
  reference: threshold
  threshold: 1.8
  ours: remedies.order_strang_exponential
  compare: at_least
  tolerance: 0.0
  tolerance_why: "As for the two-stage update (remedy-strang-order): 1.8 is the allowance below 2, and ours ≥ 1.8 is `claims.order_holds` on the decay's and the phase's ladders."
  note: "Observed orders: decay {{ m.remedies.order_strang_exponential_amplitude_convergence }}, phase {{ m.remedies.order_strang_exponential_phase_convergence }}; the paper's two-stage update in the same runs: decay {{ m.remedies.order_strang_amplitude_convergence }}, phase {{ m.remedies.order_strang_phase_convergence }}."
  checked_in: "rule study_remedies; tests/test_remedies.py::test_strang_with_symmetric_exact_pair_updates_is_second_order"
  robustness:
    from: robustness_remedies
    variations: [h_plus]
    scans:   # the h/Δx scan: the part's own h is Δx
      kernel.h_factor: {at: {base: 1.0, h1p2: 1.2, h1p5: 1.5, h2p0: 2.0}}

- id: remedy-symmetric-asymmetry
  section: remedies
  statement: "Beyond the paper: a symmetric sweep (forward, then the same pairs backward) makes the two halves of the Fig. 3 pulse ($\\theta_\\mathrm{g}$ = 0.99) move at speeds within 0.5 % of each other."
  paper: {value: null, text: "Section 3 leaves the pair order open; the suite finds the gas-major pulse lopsided"}
  reference: zero
  ours: remedies.pulse_asymmetry_symmetric
  compare: abs
  tolerance: 0.005
  tolerance_why: "The asymmetry below 0.5 %, a fifth of the gas-major sweep's: a remedy must remove most of the defect it is for."
  note: "Gas-major: right {{ m.remedies.pulse_speed_right_gas_major | fmt(4) }}, left {{ m.remedies.pulse_speed_left_gas_major | fmt(4) }} ({{ m.remedies.pulse_asymmetry_gas_major | fmt(2) }}); symmetric: {{ m.remedies.pulse_speed_right_symmetric | fmt(4) }} and {{ m.remedies.pulse_speed_left_symmetric | fmt(4) }}, with {{ m.remedies.pulse_pair_updates_symmetric }} pair updates against {{ m.remedies.pulse_pair_updates_gas_major }}."
  checked_in: "rule study_remedies; tests/test_remedies.py::test_the_symmetric_order_sweeps_the_same_pairs_backward"
  robustness:
    from: robustness_remedies
    variations: [h_plus, dt_half]
    convergence: {dt: [base, dt_half]}
    scans:   # the h/Δx scan: the pulse's own h is 1.3 Δx, the paper's (Fig. 3)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.3, h1p5: 1.5, h2p0: 2.0}, paper: 1.3}

- id: remedy-symmetric-cost
  section: remedies
  statement: "Beyond the paper: the symmetric sweep costs the same as two gas-major sweeps (the benchmark's sweeps, dustysph bench drag --order symmetric)."
  paper: {value: null, text: "Not in the paper (the suite's remedy)"}
  reference: threshold
  threshold: 1.0
  ours: performance.symmetric_sweeps_over_gas_major
  compare: rel
  tolerance: 0.1
  tolerance_why: "The same pair updates (counted equal); 10 % is what separates the medians of two benchmark runs of the same sweep on a shared machine (their spread is up to 20 %)."
  timing: "A cost on this machine at this moment: the best of 7 interleaved samples of each order's sweeps in CPU seconds (performance.symmetric_cost) leaves out the time other processes held the core, not their share of the caches and memory (from 0.99 to 1.06 at load 2.7), so its verdict is not pinned by tests/test_verdicts.py (its robust flag and holds_for are)."
  note: "At {{ m.performance.symmetric_n }} particles per phase: {{ m.performance.symmetric_sweeps_seconds | fmt(3) }} s against {{ m.performance.symmetric_gas_major_sweeps_seconds | fmt(3) }} s (the best of interleaved samples, CPU time); the whole step {{ m.performance.symmetric_step_over_gas_major | fmt(3) }} times (medians, wall clock); pair updates {{ m.performance.symmetric_pair_updates }} and {{ m.performance.gas_major_pair_updates }}."
  checked_in: "study performance"
  robustness: {none: "a cost ratio from the benchmark (performance.symmetric_*), not a discretised quantity: both orders make the same pair updates, counted in the note, and the timing is the best of interleaved samples (its spread: the timing key)"}

- id: remedy-quadratic-1d
  section: remedies
  statement: "Beyond the paper: with the drag law (2.14), $K = \\rho_\\mathrm{g} \\theta_\\mathrm{d} C_\\mathrm{D} |v_\\mathrm{g} - v_\\mathrm{d}| / r_\\mathrm{d}$, solved exactly for each pair by backward Euler, a 1D dustybox nearly at rest decays as the exact $\\Delta v_0/(1 + a|\\Delta v_0|\\,t)$, $a = (\\rho_\\mathrm{g} \\theta_\\mathrm{d} C_\\mathrm{D}/r_\\mathrm{d})(1/\\hat\\rho_\\mathrm{g} + 1/\\hat\\rho_\\mathrm{d})$."
  paper: {value: null, text: "Section 2 gives (2.14) but every test of the paper uses a constant $K$"}
  reference: threshold
  threshold: 1.0
  ours: remedies.quad_d1_rest_decay_over_continuum
  compare: rel
  tolerance: 0.01
  tolerance_why: "The constant-$K$ dustybox's bar (dustybox-continuum-rest): the lattice's summed rate (0.994 in 1D at $h = 1.2\\,\\Delta x$) and backward Euler's first-order error ($b = \\mathrm{d}t\\,a|\\Delta v|$ ≤ 0.025, about half a percent over the decay)."
  note: "Fitted coefficient of $1/\\Delta v$ over the continuum's $a|\\Delta v_0|$; the lattice's summed rate {{ m.remedies.quad_d1_rest_summed_rate | fmt(4) }}; largest deviation of $\\Delta v/\\Delta v_0$ from the exact solution {{ m.remedies.quad_d1_rest_deviation | fmt(2) }}; momentum drift {{ m.remedies.quad_d1_rest_momentum_drift | fmt(2) }}."
  checked_in: "rule study_remedies; tests/test_remedies.py::test_the_quadratic_dustybox_decays_as_the_exact_solution"
  robustness:
    from: robustness_remedies
    variations: [order_random, h_plus, dt_half]
    convergence: {dt: [base, dt_half]}
    scans:   # the h/Δx scan: the dustybox's own h is 1.2 Δx (h = 2 Δx not rerun: see the declaration)
      kernel.h_factor: {at: {h1p0: 1.0, base: 1.2, h1p5: 1.5}}

- id: remedy-quadratic-3d
  section: remedies
  statement: "Beyond the paper: with the drag law (2.14) a 3D dustybox nearly at rest decays as the exact $\\Delta v_0/(1 + a|\\Delta v_0|\\,t)$."
  paper: {value: null, text: "Section 2 gives (2.14) but every test of the paper uses a constant $K$"}
  reference: threshold
  threshold: 1.0
  ours: remedies.quad_d3_rest_decay_over_continuum
  compare: rel
  tolerance: 0.01
  tolerance_why: "As in 1D: the staggered lattice's summed rate (within 0.7 % of 1) and backward Euler's first-order error."
  note: "The lattice's summed rate {{ m.remedies.quad_d3_rest_summed_rate | fmt(4) }}; largest deviation of $\\Delta v/\\Delta v_0$ from the exact solution {{ m.remedies.quad_d3_rest_deviation | fmt(2) }}."
  checked_in: "rule study_remedies; tests/test_remedies.py::test_quadratic_pair_update_solves_its_implicit_equation"
  robustness:
    from: robustness_remedies
    variations: [order_random, h_plus, dt_half]
    convergence: {dt: [base, dt_half]}
    scans:   # the h/Δx scan: the dustybox's own h is 1.2 Δx (h = 2 Δx not rerun: see the declaration)
      kernel.h_factor: {at: {h1p0: 1.0, base: 1.2, h1p5: 1.5}}

- id: remedy-quadratic-streaming
  section: remedies
  statement: "Beyond the paper: with the drag law (2.14), streaming phases in a 3D dustybox (the dust streaming 11 spacings through the gas) decay as the exact $\\Delta v_0/(1 + a|\\Delta v_0|\\,t)$, with the paper's drag kernel."
  paper: {value: null, text: "Section 2 gives (2.14) but every test of the paper uses a constant $K$"}
  reference: threshold
  threshold: 1.0
  ours: remedies.quad_d3_stream_paper_decay_over_continuum
  compare: rel
  tolerance: 0.02
  tolerance_why: "The constant-$K$ streaming claim's bar (streaming-drag-paper-kernel): 0.6 % at rest plus the spread of the fitted rate."
  evidence:   # was the counterfactual: it changes the method (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: drag.kernel
      choice: "drag.kernel = double_hump (Laibe & Price 2012a)"
      ours: remedies.quad_d3_stream_dh_decay_over_continuum
  model:
    name: "the lattice summed rate averaged over the dust's offsets along the flow"
    inputs: computed
    statement: "Streaming phases sample every arrangement of the particles, with (2.14) as with a constant $K$: the offset-averaged summed rate of (3.3) predicts the slower decay."
    predicts: dimensions.streaming_model_paper_3d
    compare: rel
    tolerance: 0.02
    tolerance_why: "As for the constant-K streaming claim: the average is taken with the transverse offsets at half a spacing."
  note: "1D: {{ m.remedies.quad_d1_stream_paper_decay_over_continuum | fmt(3) }} (double hump {{ m.remedies.quad_d1_stream_dh_decay_over_continuum | fmt(4) }}); the constant-$K$ streaming dustybox: {{ m.dimensions.streaming_rate_paper_3d | fmt(3) }} in 3D."
  checked_in: "rule study_remedies"
  robustness:
    from: robustness_remedies
    variations: [order_random, dt_half]
    fixed: [model]   # the offset-averaged summed rate at h = 1.2 dx: a closed form (studies.dimensions)
    convergence: {dt: [base, dt_half]}
    scans:   # the h/Δx scan: the dustybox's own h is 1.2 Δx (h = 2 Δx not rerun: see the declaration)
      kernel.h_factor: {at: {h1p0: 1.0, base: 1.2, h1p5: 1.5}}

- id: remedy-quadratic-two-streams
  section: remedies
  statement: "Beyond the paper: the two streams of Fig. 1 under the drag law (2.14) ($K$ = 10 at the initial $\\Delta v_0$ = 1, backward Euler) relax as the continuum's $\\Delta v_0/(1 + a|\\Delta v_0|\\,t)$."
  paper: {value: null, text: "Section 5, Figs 1–2 use a constant $K$"}
  reference: threshold
  threshold: 1.0
  ours: remedies.quad_two_streams_paper_decay_over_continuum
  compare: rel
  tolerance: 0.02
  tolerance_why: "As for the constant-$K$ two streams (two-streams-kernel): backward Euler's error at $b$ ≤ 0.12 shared with the continuum comparison, 2 % for how the pair sums change as the particles slide."
  evidence:   # was the counterfactual: it changes the method (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: drag.kernel
      choice: "drag.kernel = double_hump (Laibe & Price 2012a)"
      ours: remedies.quad_two_streams_dh_decay_over_continuum
  note: "After 15 steps $\\Delta v$ = {{ m.remedies.quad_two_streams_paper_relative_velocity_final | fmt(3) }} against the continuum's {{ m.remedies.quad_two_streams_paper_relative_velocity_continuum_final | fmt(3) }} (double hump {{ m.remedies.quad_two_streams_dh_relative_velocity_final | fmt(3) }}); momentum drift {{ m.remedies.quad_two_streams_paper_momentum_drift | fmt(2) }}."
  checked_in: "rule study_remedies"
  robustness:
    from: robustness_remedies
    variations: [order_random, h_plus, dt_half]
    convergence: {dt: [base, dt_half]}
    scans:   # the h/Δx scan: the two streams' own h is 1.5 Δx, the paper's (Fig. 1)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5}, paper: 1.5}

- id: remedy-damping-2d
  section: remedies
  statement: "Beyond the paper: the reconstruction and the Strang coupling bring the 2D dusty wave past the resolution criterion ($K$ = 30, 32 per side, $h = 2\\Delta x$, $h/(c\\,t_\\mathrm{s})$ = 3.8) within 3 % of the exact damping, as in 1D."
  paper: {value: null, text: "Not in the paper (the suite's remedy); the paper runs 1D only"}
  reference: zero
  ours: remedies.dims_d2_axis_k30_damping
  compare: abs
  tolerance: 0.03
  tolerance_why: "The over-damping remedy's 1D bar (the damping within 3 % of the exact mode), carried to 2D."
  evidence:   # was the counterfactual: it changes a rule the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: time.courant
      choice: "$\\mathrm{d}t/2$ ($\\mathrm{d}t\\,c/h$ = 0.15)"
      ours: remedies.dims_d2_axis_k30_dt_half_damping
  note: "The paper's scheme {{ m.remedies.dims_d2_axis_k30_damping_paper | fmt(3) }}; the diagonal wave {{ m.remedies.dims_d2_diagonal_k30_damping_paper | fmt(3) }} → {{ m.remedies.dims_d2_diagonal_k30_damping | fmt(2) }}; 3D (12 per side) {{ m.remedies.dims_d3_axis_k30_damping_paper | fmt(3) }} → {{ m.remedies.dims_d3_axis_k30_damping | fmt(3) }}; 1D at 32 per wavelength {{ m.remedies.dims_d1_axis_k30_damping_paper | fmt(3) }} → {{ m.remedies.dims_d1_axis_k30_damping | fmt(2) }}. At $kh$ = 0.39 the reconstruction's second-order residual stays."
  checked_in: "rule study_remedies"
  robustness:
    from: robustness_remedies
    variations: [h_plus]
