# Claims of the 2D/3D tests (issue 11): the dustybox, the factor s of (3.3), angular momentum, the drag
# rate of streaming phases for each drag kernel, and the dusty wave in 2D and 3D. Checked by the
# declared studies (workflow/studies/dustybox.yaml, dustywave_dims.yaml, dimensions.yaml). These are
# the suite's own checks of the paper's vector form; the paper states only that the generalisation to
# 2D and 3D is straightforward and that the pair forces conserve linear and angular momentum.
- id: dustybox-continuum-rest
  section: dustybox
  statement: "In a dustybox on staggered lattices with the phases nearly at rest relative to each other, the SPH drag (3.3) relaxes the relative velocity at the continuum rate $K (1/\\hat\\rho_\\mathrm{g} + 1/\\hat\\rho_\\mathrm{d})$, in 3D."
  paper: {value: null, text: "Section 3: (3.3) with the factor $s$ makes the pair sum the continuum drag; not tested in 2D or 3D"}
  reference: threshold
  threshold: 1.0
  ours: dustybox.d3_lattice_rest_paper__decay_rate_over_continuum
  compare: rel
  tolerance: 0.01
  tolerance_why: "On the staggered lattice at $h = 1.2\\,\\Delta x$ the summed rate of (3.3) is within 0.7 % of 1 (the suite's lattice sums); the two-stage steps add 1e-5 (the exact-solution claim). 1 % holds both with room for neither to hide a factor."
  note: "1D: {{ m.dustybox.d1_lattice_rest_paper__decay_rate_over_continuum | fmt(4) }}, 2D: {{ m.dustybox.d2_lattice_rest_paper__decay_rate_over_continuum | fmt(4) }} of the continuum rate; the lattice summed rate predicts {{ m.dimensions.summed_rate_lattice_3d | fmt(4) }} in 3D."
  checked_in: "rule study_dustybox; tests/test_dimensions.py::test_the_dustybox_at_rest_decays_at_the_summed_rate"
  robustness:
    from: robustness_dustybox
    variations: [order_random, h_plus, dt_half, n_double]
    convergence: {dt: [base, dt_half], N: [base, n_double]}
    scans:   # the h/Δx scan: the dustyboxes' own h is 1.2 Δx
      kernel.h_factor: {at: {h1p0: 1.0, base: 1.2, h1p5: 1.5, h2p0: 2.0}}

- id: dustybox-exact-sph
  section: dustybox
  statement: "With the phases nearly at rest the dustybox follows the exact solution of its frozen SPH drag system $\\exp(-A t)\\,v_0$, on lattices and jittered particles, for both drag kernels, in 3D."
  paper: {value: null, text: "Sections 3–4: the implicit pair updates solve the SPH drag system; tested by the paper in 1D only (Table I)"}
  reference: zero
  ours: dimensions.check_exact_sph_3d
  compare: abs
  tolerance: 1.0e-4
  tolerance_why: "The two-stage amplification (4.4) is $0.01\\,b^2$ per step away from the exact one, $b = \\mathrm{d}t/t_\\mathrm{s}$ = 0.025: over 120 steps about 1e-4 of $\\Delta v_0$ at most, before the decay $e^{-3}$ shrinks it."
  note: "Largest deviation from the frozen exact solution in units of $\\Delta v_0$: 1D {{ m.dimensions.check_exact_sph_1d | fmt(2) }}, 2D {{ m.dimensions.check_exact_sph_2d | fmt(2) }}, 3D {{ m.dimensions.check_exact_sph_3d | fmt(2) }}."
  checked_in: "rule study_dustybox; tests/test_dimensions.py::test_the_dustybox_follows_its_exact_sph_solution"
  robustness:
    from: robustness_dimensions
    variations: [order_random, h_plus, dt_half]
    convergence: {dt: [base, dt_half], N: [base, n_double]}
    scans:   # the h/Δx scan: the dustyboxes' own h is 1.2 Δx
      kernel.h_factor: {at: {h1p0: 1.0, base: 1.2, h1p5: 1.5, h2p0: 2.0}}

- id: factor-s-2d
  section: dimensions
  statement: "The factor $s$ in (3.3) makes the SPH-summed drag rate equal the continuum's in two dimensions (the angular average of $(v \\cdot r)\\,r/r^2$ is $v/s$)."
  paper: {value: null, text: "Section 3: $s_{aj} = s K W/(\\hat\\rho_a \\hat\\rho_j (r^2 + \\eta^2))$, '$s$ is the number of dimensions'"}
  reference: threshold
  threshold: 1.0
  ours: dimensions.summed_rate_lattice_2d
  compare: rel
  tolerance: 0.01
  tolerance_why: "On cubic lattices with the dust at the half diagonal the summed rate is within 0.7 % of 1 for $h/\\Delta x$ between 1 and 2 (the suite's lattice sums); 1 % tells $s$ from 1 (a factor 2) by far."
  evidence:   # was the counterfactual: it changes the method (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: factor_s
      choice: "(3.3) without the factor $s$"
      ours: dimensions.summed_rate_without_s_2d
  checked_in: "rule study_dustybox; rule study_dimensions; tests/test_dimensions.py::test_the_factor_s_makes_the_summed_rate_one"
  robustness:
    from: robustness_dimensions
    variations: [order_random, h_plus, dt_half, n_double]
    convergence: {dt: [base, dt_half], N: [base, n_double]}
    scans:   # the h/Δx scan: the dustyboxes' own h is 1.2 Δx
      kernel.h_factor: {at: {h1p0: 1.0, base: 1.2, h1p5: 1.5, h2p0: 2.0}}

- id: factor-s-3d
  section: dimensions
  statement: "The factor $s$ in (3.3) makes the SPH-summed drag rate equal the continuum's in three dimensions."
  paper: {value: null, text: "Section 3: $s_{aj} = s K W/(\\hat\\rho_a \\hat\\rho_j (r^2 + \\eta^2))$, '$s$ is the number of dimensions'"}
  reference: threshold
  threshold: 1.0
  ours: dimensions.summed_rate_lattice_3d
  compare: rel
  tolerance: 0.01
  tolerance_why: "As in 2D: within 0.7 % of 1 on the staggered lattice (the suite's lattice sums); without $s$ the rate is a third."
  evidence:   # was the counterfactual: it changes the method (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: factor_s
      choice: "(3.3) without the factor $s$"
      ours: dimensions.summed_rate_without_s_3d
  checked_in: "rule study_dustybox; rule study_dimensions; tests/test_dimensions.py::test_the_factor_s_makes_the_summed_rate_one"
  robustness:
    from: robustness_dimensions
    variations: [order_random, h_plus, dt_half, n_double]
    convergence: {dt: [base, dt_half], N: [base, n_double]}
    scans:   # the h/Δx scan: the dustyboxes' own h is 1.2 Δx
      kernel.h_factor: {at: {h1p0: 1.0, base: 1.2, h1p5: 1.5, h2p0: 2.0}}

- id: angular-momentum
  section: dimensions
  statement: "The drag forces act along the line of centres, so they conserve angular momentum: a jittered, non-periodic cloud under drag keeps $\\sum m\\,r \\times v$ for every drag scheme, in 2D and 3D."
  paper: {value: null, text: "Section 2: the drag terms act along the line of centres, so 'linear and angular momentum are conserved'"}
  reference: zero
  ours: dimensions.angular_momentum_drift_max
  compare: abs
  tolerance: 1.0e-13
  tolerance_why: "Round-off: the change of $\\sum m\\,r \\times v$ over $\\sum m\\,|r||v|$ after 10 steps of about 50 pair updates per particle in double precision ($\\varepsilon$ = 2.2e-16) is a few hundred $\\varepsilon$ at most; a torque of any pair update would show at the size of the velocity change, 1e-2."
  note: "Largest drift {{ m.dimensions.angular_momentum_drift_max | fmt(2) }} in run {{ m.dimensions.angular_momentum_drift_max_where | words }} (explicit, backward Euler, two-stage, exact backward Euler and exact, in 2D and 3D)."
  checked_in: "rule study_dustybox; tests/test_dimensions.py::test_every_scheme_keeps_the_angular_momentum_of_a_jittered_cloud"
  robustness:
    from: robustness_dimensions
    variations: [order_random, h_plus, dt_half]
    convergence: {dt: [base, dt_half]}

- id: streaming-drag-paper-kernel
  section: dimensions
  statement: "The SPH drag (3.3) relaxes streaming phases at the continuum rate $K (1/\\hat\\rho_\\mathrm{g} + 1/\\hat\\rho_\\mathrm{d})$ (the phases stream many particle spacings through each other), with the paper's kernel $W$ and $\\eta$ clipping."
  paper: {value: null, text: "Sections 2–3: the SPH drag terms (2.17) are the discretisation of (2.12)–(2.13); the paper's tests stream in 1D only"}
  reference: threshold
  threshold: 1.0
  ours: dimensions.streaming_rate_worst_paper
  compare: rel
  tolerance: 0.02
  tolerance_why: "At rest the same lattices relax within 0.6 % of the continuum in every dimension; 2 % adds the jittered runs' spread of the fitted rate."
  evidence:   # was the counterfactual: it changes the method (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: drag.kernel
      choice: "drag.kernel = double_hump (Laibe & Price 2012a)"
      ours: dimensions.streaming_rate_worst_double_hump
  model:
    name: "the lattice summed rate averaged over the dust's offsets along the flow"
    inputs: computed
    statement: "Streaming phases sample every relative arrangement; the average over offsets of the lattice summed rate of (3.3) predicts the slower decay."
    predicts: dimensions.streaming_model_paper_2d
    compare: rel
    tolerance: 0.02
    tolerance_why: "The average is taken with the transverse offsets held at half a spacing, as on the staggered lattices; the runs' fitted rate has a 1 % spread."
  note: "The slowest decay is 2D's; over the continuum rate: 1D {{ m.dimensions.streaming_rate_paper_1d | fmt(3) }}, 2D {{ m.dimensions.streaming_rate_paper_2d | fmt(3) }}, 3D {{ m.dimensions.streaming_rate_paper_3d | fmt(3) }} on lattices; the offset-averaged summed rate gives {{ m.dimensions.streaming_model_paper_1d | fmt(3) }}, {{ m.dimensions.streaming_model_paper_2d | fmt(3) }}, {{ m.dimensions.streaming_model_paper_3d | fmt(3) }}."
  checked_in: "rule study_dustybox; rule study_dimensions; tests/test_dimensions.py::test_the_double_hump_kernel_keeps_the_summed_rate_near_one"
  robustness:
    from: robustness_dimensions
    variations: [order_random, dt_half]
    convergence: {dt: [base, dt_half], N: [base, n_double]}
    scans:   # the h/Δx scan: the dustyboxes' own h is 1.2 Δx
      kernel.h_factor: {at: {h1p0: 1.0, base: 1.2, h1p5: 1.5, h2p0: 2.0}}

- id: streaming-drag-double-hump
  section: dimensions
  statement: "With the double-hump drag kernel the SPH drag relaxes streaming phases at the continuum rate in 1D, 2D and 3D (the suite's own claim: beyond the paper)."
  paper: {value: null, text: "Not in the paper: @laibe2012a, $D(q) \\propto q^2 f(q)$, ∫$D\\,\\mathrm{d}V$ = 1"}
  reference: threshold
  threshold: 1.0
  ours: dimensions.streaming_rate_worst_double_hump
  compare: rel
  tolerance: 0.02
  tolerance_why: "As for the paper's kernel: the same runs, the same bar."
  note: "Over the continuum rate on lattices: 1D {{ m.dimensions.streaming_rate_double_hump_1d | fmt(4) }}, 2D {{ m.dimensions.streaming_rate_double_hump_2d | fmt(4) }}, 3D {{ m.dimensions.streaming_rate_double_hump_3d | fmt(4) }}."
  checked_in: "rule study_dustybox; rule study_dimensions; tests/test_dimensions.py::test_the_double_hump_kernel_keeps_the_summed_rate_near_one"
  robustness:
    from: robustness_dimensions
    variations: [order_random, dt_half]
    convergence: {dt: [base, dt_half], N: [base, n_double]}
    scans:   # the h/Δx scan: the dustyboxes' own h is 1.2 Δx
      kernel.h_factor: {at: {h1p0: 1.0, base: 1.2, h1p5: 1.5, h2p0: 2.0}}

- id: dustywave-2d
  section: dustywave-dims
  statement: "In 2D the dusty wave moves at the exact finite-drag phase speed where $h < c\\,t_\\mathrm{s}$, along an axis and along the lattice diagonal (the 1D bar of 2 %)."
  paper: {value: null, text: "Not in the paper (1D only); the suite's 1D dispersion claim at 32 per wavelength"}
  reference: zero
  ours: dimensions.check_wave_phase_2d
  compare: abs
  tolerance: 0.02
  tolerance_why: "The 1D dispersion study's bar where $h < c\\,t_\\mathrm{s}$ (`dispersion.quality_bar_rel` of `workflow/config/waves.yaml`; 1D meets it at 32 per wavelength)."
  checked_in: "rule study_dustywave_dims; rule study_dimensions"
  robustness:
    from: robustness_dimensions
    variations: [h_plus, dt_double, n_double]
    convergence: {dt: [dt_double, base], N: [base, n_double]}
    scans:   # the h/Δx scan (issue 20): where the 2 % bar holds
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}, semi_discrete: dimensions.check_wave_phase_2d_model}

- id: dustywave-3d
  section: dustywave-dims
  statement: "In 3D the dusty wave moves at the exact finite-drag phase speed where $h < c\\,t_\\mathrm{s}$, along an axis and along the lattice diagonal (the 1D bar of 2 %)."
  paper: {value: null, text: "Not in the paper (1D only); the suite's 1D dispersion claim at 32 per wavelength"}
  reference: zero
  ours: dimensions.check_wave_phase_3d
  compare: abs
  tolerance: 0.02
  tolerance_why: "The 1D dispersion study's bar where $h < c\\,t_\\mathrm{s}$ (`dispersion.quality_bar_rel` of `workflow/config/waves.yaml`; 1D meets it at 32 per wavelength)."
  note: "Along the axis {{ m.dustywave_dims.d3_axis_k1__phase_speed_rel_error | fmt(2) }}, along the diagonal {{ m.dustywave_dims.d3_diagonal_k1__phase_speed_rel_error | fmt(2) }}: on the same lattice the diagonal wave is $\\sqrt{3}$ shorter, so it has $\\sqrt{3}$ fewer kernel widths per wavelength. The linearised SPH operator on the same lattices (no time stepping) gives {{ m.dustywave_dims.d3_axis_k1__phase_speed_rel_error_model | fmt(2) }} and {{ m.dustywave_dims.d3_diagonal_k1__phase_speed_rel_error_model | fmt(2) }}: the error is the lattice's."
  checked_in: "rule study_dustywave_dims; rule study_dimensions"
  robustness:
    from: robustness_dimensions
    variations: [h_plus, dt_double]
    convergence: {dt: [dt_double, base], N: [base, n_double_all]}
    scans:   # the h/Δx scan (issue 20): where the 2 % bar holds
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}, semi_discrete: dimensions.check_wave_phase_3d_model}

- id: dustywave-damping-2d-3d
  section: dustywave-dims
  statement: "In 2D and 3D the dusty wave is damped at the exact rate where $h < c\\,t_\\mathrm{s}$ (the 1D bar of 2 %)."
  paper: {value: null, text: "Not in the paper (1D only)"}
  reference: zero
  ours: dimensions.check_wave_damping_2d3d
  compare: abs
  tolerance: 0.02
  tolerance_why: "The 1D dispersion study's bar where $h < c\\,t_\\mathrm{s}$."
  note: "Worst run in 2D {{ m.dimensions.check_wave_damping_2d | fmt(2) }}, in 3D {{ m.dimensions.check_wave_damping_3d | fmt(2) }}."
  checked_in: "rule study_dustywave_dims; rule study_dimensions"
  robustness:
    from: robustness_dimensions
    variations: [h_plus, dt_double]
    convergence: {dt: [dt_double, base], N: [base, n_double_all]}
    scans:   # the h/Δx scan (issue 20): where the 2 % bar holds
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}, semi_discrete: dimensions.check_wave_damping_2d3d_model}

- id: resolution-criterion-2d-3d
  section: dustywave-dims
  statement: "Past the resolution criterion $h = c\\,t_\\mathrm{s}$ the two-fluid SPH wave is over-damped in 2D and 3D, as in 1D [@laibe2012a], by as much as the linearised SPH equations on the run's own lattice predict: its damping rate over the exact one, for the run farthest from its prediction."
  paper: {value: null, text: "Not in the paper; the suite's 1D over-damping finding"}
  reference: theory   # was threshold 0.02 with at_least: any scheme that damps too much met it (issue 20, item 7)
  theory: dimensions.overdamping_factor_model_2d3d
  theory_from: {computed: "the linearised SPH equations (2.5), (2.6), (2.11), (2.17)-(2.19) on the run's own lattice, $N$, $h$ and $K$ (theory.lattice, the Bloch operator): the run's initial state evolved by expm(B(k) t) to its frame times, without time stepping, and fitted as the run is (studies.dustywave_dims)"}
  ours: dimensions.overdamping_factor_2d3d
  compare: rel
  tolerance: 0.25
  tolerance_why: >-
    What the time stepping adds, and nothing else: the operator has no time stepping, and the section-6 step kicks the pressure
    and then solves the drag, a splitting whose error is first order in $\mathrm{d}t/t_\mathrm{s}$, which is largest ($\mathrm{d}t/t_\mathrm{s} = 0.3\,h/(c\,t_\mathrm{s})$) in the 3D
    run. Measured as the run's rate over the operator's at the run's $\mathrm{d}t$ and at $\mathrm{d}t/2$ (robustness $\mathrm{d}t/2$; the convergence column,
    $2\,\mathrm{d}t$, $\mathrm{d}t$, $\mathrm{d}t/2$): the shortfall nearly halves with each halving of $\mathrm{d}t$, so it is the splitting's, and at the runs' $\mathrm{d}t$ it stays
    under a quarter of the rate at every $h/\Delta x$ scanned (note). A quarter refuses a scheme that misses the predicted over-damping
    (a factor of a few in 2D, tens in 3D) by more than that, where the former bar (≥ 2 % too high) admitted any scheme that damps
    too much. At $2\,\mathrm{d}t$ the splitting's share exceeds it: a refinement level, shown in the convergence column, not a perturbation.
  note: >-
    At $K$ = 30 ($h/(c\,t_\mathrm{s})$ = {{ m.dustywave_dims.d2_axis_k30__h_over_c_ts | fmt(3) }} in 2D, {{ m.dustywave_dims.d3_axis_k30__h_over_c_ts | fmt(3) }} in 3D)
    the damping rate is {{ m.dimensions.overdamping_factor_2d | fmt(3) }} (2D) and {{ m.dimensions.overdamping_factor_3d | fmt(3) }} (3D) times
    the exact one, against {{ m.dimensions.overdamping_factor_model_2d | fmt(3) }} and {{ m.dimensions.overdamping_factor_model_3d | fmt(3) }}
    from the lattice operator (runs {{ m.dimensions.overdamping_where_2d | words }} and {{ m.dimensions.overdamping_where_3d | words }}). The run's rate over
    the operator's, minus 1 (the time stepping's share), is {{ m.dimensions.overdamping_residual_2d3d | fmt(3) }} at the runs' $\mathrm{d}t$ and
    {{ m.robustness_dimensions["dimensions.overdamping_residual_2d3d@dt_half"] | fmt(3) }} at $\mathrm{d}t/2$
    ({{ m.robustness_dimensions["dimensions.overdamping_residual_2d3d@dt_double"] | fmt(3) }} at $2\,\mathrm{d}t$); over the $h/\Delta x$ scan
    {{ m.robustness_dimensions["dimensions.overdamping_residual_2d3d@h1p0"] | fmt(3) }},
    {{ m.robustness_dimensions["dimensions.overdamping_residual_2d3d@h1p2"] | fmt(3) }} and
    {{ m.robustness_dimensions["dimensions.overdamping_residual_2d3d@h1p5"] | fmt(3) }} at $h/\Delta x$ = 1, 1.2, 1.5. The former bar:
    the least over-damped run is {{ m.dimensions.check_overdamping_2d3d | fmt(3) }} too high.
  checked_in: "rule study_dustywave_dims; rule study_dimensions"
  robustness:
    from: robustness_dimensions
    variations: [h_plus, dt_half]
    convergence: {dt: [dt_double, base, dt_half], N: [base, n_double_all]}
    scans:   # the h/Δx scan (issue 20): h/(c t_s), the lattice and the operator's prediction all change with h
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}

- id: layer-2d-delta-v
  section: layer-2d
  statement: "In 2D (a periodic $x$, walls in $y$) the relative velocity in the falling layer at $t$ = 0.433 is that of (7.6) within 1 % (the 1D quality bar)."
  paper: {value: null, text: "Section 7: $\\Delta V = g (\\rho_\\mathrm{d} - \\rho_\\mathrm{g}) \\theta_\\mathrm{g} \\theta_\\mathrm{d} / K$ (7.6), 'close to 1.0' at $t$ = 0.433 (1D)"}
  reference: zero
  ours: layer_2d.d2__delta_v_rel_error
  compare: abs
  tolerance: 0.01
  tolerance_why: "The 1D claim's bar (sed-bar-delta-v): the layer's relative velocity is a mean over its interior, resolved to far better than 1 %."
  note: "1D at the same resolution: {{ (100 * m.layer_2d.d1__delta_v_rel_error) | fmt(2) }} %, which the $\\eta$ clipping of (2.16) explains in 1D; in 2D it is {{ (100 * m.layer_2d.d2__delta_v_rel_error) | fmt(2) }} %, with the layer no longer one column: a horizontal gas flow of rms {{ m.layer_2d.d2__v_gas_horizontal_rms | fmt(2) }} has grown across it (section: the falling dust layer in 2D)."
  checked_in: "rule study_layer_2d; tests/test_scenes.py"
  robustness:
    from: robustness_layer_2d
    variations: [h_plus]   # dt/2 and 2N: convergence, rerun only under studies={large: true}
    convergence: {dt: [base, dt_half], N: [base, n_double]}
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp, the 1D layer's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}

- id: layer-2d-gradient
  section: layer-2d
  statement: "In 2D the gas density gradient inside the falling layer at $t$ = 0.161 is that of the pressure gradient (7.7) within 5 % (the 1D quality bar)."
  paper: {value: 0.22, text: "Fig. 7: the gradient inside the layer is 0.22 against 0.20 from (7.7) (1D)"}
  reference: zero
  ours: layer_2d.d2__grad_inside_rel_error
  compare: abs
  tolerance: 0.05
  tolerance_why: "The 1D claim's bar (sed-gradient-inside): a least-squares slope over the gas inside the layer."
  note: "1D: {{ (100 * m.layer_2d.d1__grad_inside_rel_error) | fmt(2) }} %; 2D: {{ (100 * m.layer_2d.d2__grad_inside_rel_error) | fmt(2) }} %."
  checked_in: "rule study_layer_2d"
  robustness:
    from: robustness_layer_2d
    variations: [h_plus]   # dt/2 and 2N: convergence, rerun only under studies={large: true}
    convergence: {dt: [base, dt_half], N: [base, n_double]}
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp, the 1D layer's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}

- id: two-streams-kernel
  section: two-streams-kernels
  statement: "The streaming phases of Fig. 1 relax at the rate the same drag gives phases nearly at rest (the same scheme, $\\mathrm{d}t$ and lattices), with the paper's kernel."
  paper: {value: null, text: "Section 5, Fig. 1: the streams relax to the common velocity; the paper does not compare the rate with the continuum's"}
  reference: run   # was theory: the value is another of our runs (phases at rest), not a theory
  run: two_streams_kernels.rest_paper__decay_rate_over_continuum
  ours: two_streams_kernels.stream_paper__decay_rate_over_continuum
  compare: rel
  tolerance: 0.02
  tolerance_why: "Both runs share backward Euler's time error (two sweeps of $b/2$, $b$ = 0.12, relax a coupled mode at $2 \\ln(1 + b/2)/b$ = 0.97 of the exact rate): what is left is how the pair sums change as the particles slide; 2 % is the dustybox's bar for streaming phases."
  evidence:   # was the counterfactual: it changes the method (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: drag.kernel
      choice: "drag.kernel = double_hump (Laibe & Price 2012a)"
      ours: two_streams_kernels.stream_dh__decay_rate_over_continuum
      theory: two_streams_kernels.rest_dh__decay_rate_over_continuum
  note: "In 1D, after 15 steps the SPH $\\Delta v$ is {{ m.two_streams_kernels.stream_paper__relative_velocity_final | fmt(3) }} against the continuum's {{ m.two_streams_kernels.stream_paper__relative_velocity_continuum_final | fmt(3) }} (double hump: {{ m.two_streams_kernels.stream_dh__relative_velocity_final | fmt(3) }})."
  checked_in: "rule study_two_streams_kernels; tests/test_dimensions.py::test_streaming_phases_decay_more_slowly_with_the_papers_kernel"
  robustness:
    from: robustness_two_streams_kernels
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_random, h_minus, h_plus, dt_half, n_double]
    convergence: {dt: [base, dt_half, dt_quarter], N: [base, n_double, n_quadruple]}
