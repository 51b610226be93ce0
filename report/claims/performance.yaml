# Claims on speed, stability and sweep convergence (Monaghan 1997, sections 3-5), checked by the
# declared studies stability and sweeps (workflow/studies/stability.yaml, sweeps.yaml).
- id: perf-explicit-limit-paper
  section: performance-stability
  statement: "Explicit Euler on the two streams is stable only for $\\mathrm{d}t < 0.5/K$: the boundary measured by bisection on $\\mathrm{d}t$ in real runs ($K$ = 1000), in units of $1/K$."
  paper: {value: 0.5, text: "the explicit Euler requires a time step $< 0.5/K$ for stability"}
  reference: paper
  ours: stability.two_streams_K1000_dtK_measured
  compare: rel
  tolerance: 0.02
  tolerance_why: "$0.5/K$ is the continuum limit $2/(K(1/\\hat\\rho_\\mathrm{g} + 1/\\hat\\rho_\\mathrm{d}))$; the SPH drag matrix replaces the continuum rate by kernel sums over the lattice, which for $h = 1.5\\,\\mathrm{d}p$ are 1 to within 2 %."
  robustness:
    from: robustness_stability
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [h_minus, h_plus]
  checked_in: "study stability"

- id: perf-explicit-limit-sph
  section: performance-stability
  statement: "The measured explicit boundary is the exact $2/\\lambda_\\mathrm{max}$ of the SPH drag matrix at the initial positions ($K$ = 1000)."
  paper: {value: null, text: "(not in the paper) forward Euler on $\\mathrm{d}v/\\mathrm{d}t = -A v$ is stable iff $\\mathrm{d}t\\,\\lambda \\le 2$ for every eigenvalue $\\lambda$ of $A$"}
  reference: theory
  theory: stability.two_streams_K1000_dtK_theory_sph
  theory_from: {computed: "$2/\\lambda_\\mathrm{max}$ of the SPH drag matrix at the initial positions, in units of $1/K$ (no time stepping)"}
  ours: stability.two_streams_K1000_dtK_measured
  compare: rel
  tolerance: 0.003
  tolerance_why: "The bisection brackets the boundary to 2⁻¹⁰ of $[0, 4/\\lambda_\\mathrm{max}]$, i.e. 0.2 % of $2/\\lambda_\\mathrm{max}$; the two streams reach their common velocity within a few steps, after which the lattice moves almost rigidly, so $A$ hardly changes over the 200 steps."
  robustness:
    from: robustness_stability
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [h_minus, h_plus]
  checked_in: "study stability"

- id: perf-two-sweeps-tenfold-nn
  section: performance-sweeps
  statement: "With infinite drag and alternate, equally spaced gas and dust coupled to their nearest neighbours, two sweeps (gas-major) reduce the velocity difference by a factor close to 10: measured with the library's sweep on a periodic lattice."
  paper: {value: 10, text: "after two sweeps with infinite drag, the velocity difference between the dust and gas fluids is reduced by a factor close to 10"}
  reference: theory
  theory: sweeps.nn_theory_reduction_two_sweeps
  theory_from: {formula: "the nearest-neighbour chain's reduction after two sweeps, $1/f^2$ with $f$ the one-sweep factor of the particles' masses"}
  ours: sweeps.nearest_gas_major_sweeps2_reduction
  compare: rel
  tolerance: 1.0e-6
  tolerance_why: "The chain calculation gives exactly $(1 - w + w^2)^2/(w(1 - w))^2$ = 9 for equal masses; $K$ = 1e16 leaves each pair a relative velocity below 1e-10 of its start, and the middle half of a 64-particle periodic lattice is the infinite chain."
  robustness:
    from: robustness_sweeps
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random]
  checked_in: "study sweeps; tests/test_performance_studies.py"

- id: perf-two-sweeps-tenfold-real
  section: performance-sweeps
  statement: "The ten-fold reduction after two sweeps at infinite drag also holds for the paper's smoothing length $h = 1.5\\,\\mathrm{d}p$ (six pairs per particle) in the gas-major order."
  paper: {value: 10, text: "after two sweeps with infinite drag, the velocity difference ... is reduced by a factor close to 10"}
  reference: paper
  ours: sweeps.real_gas_major_sweeps2_reduction
  compare: abs
  tolerance: 1.5
  tolerance_why: "'Close to 10': within 1.5 of it, which the nearest-neighbour chain's exact 9 meets. Two-sided: 'close to 10' bounds the factor from above as well as below, which a one-sided bar ('at least 8.5') could not judge."
  counterfactual:
    kind: unstated
    changes: drag.order
    choice: "pairs taken nearest first (drag.order = distance)"
    ours: sweeps.real_distance_sweeps2_reduction
  note: "In gas-major (and dust-major) order each particle meets its far neighbours on one side last and passes the difference along the chain."
  robustness:
    from: robustness_sweeps
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random]
  checked_in: "study sweeps"

- id: perf-two-sweeps-satisfactory
  section: performance-sweeps
  statement: "Two sweeps of the two-stage scheme give satisfactory convergence for all the drag tests (Table I at $K$ = 0.01, 0.1, 1; two streams at $K$ = 10 and 1000): largest error over every step, against the exact solution of the SPH drag system, in units of the initial velocity spread."
  paper: {value: null, text: "As before two complete sweeps give satisfactory convergence."}
  reference: zero
  ours: sweeps.two_stage_two_sweeps_error_max_over_scenes
  compare: abs
  tolerance: 0.01
  tolerance_why: "'Satisfactory' is read as invisible in the paper's velocity plots: 1 % of the velocity range is about the width of a plotted symbol."
  counterfactual:
    kind: unstated
    changes: drag.order
    choice: "pairs taken nearest first (drag.order = distance)"
    ours: sweeps.two_stage_two_sweeps_error_max_over_scenes_cf
  note: "The largest error is the first step at $K$ = 1000 ($\\lambda_\\mathrm{max}\\,\\mathrm{d}t$ ≈ 12) in the scene {{ m.sweeps.two_stage_two_sweeps_worst_scene | words }}; by the last frame every scene is within {{ m.sweeps.two_stage_two_sweeps_error_final_max_over_scenes | fmt(2) }}, but the criterion is every step."
  robustness:
    from: robustness_sweeps
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random]
  checked_in: "study sweeps"

- id: perf-two-stage-negative
  section: performance-stability
  statement: "The two-stage amplification (4.4) changes sign at $b$ = 2.5 (measured in runs of one gas-dust pair, one sweep, by bisection on $b$)."
  paper: {value: null, text: "(4.4): $y^1 = y^0 (1 - 0.4b)/(1 + 0.3b)^2$, stated for small $b$; the paper does not discuss $b$ > 2.5"}
  reference: theory
  theory: stability.two_stage_sign_change_b_theory
  theory_from: {formula: "the root b = 2.5 of the numerator 1 − 0.4b of (4.4)"}
  ours: stability.two_stage_sign_change_b_measured
  compare: rel
  tolerance: 1.0e-5
  tolerance_why: "The bisection on $b$ runs 20 halvings of [2, 3] (1e-6); the pair update is (4.4) exactly, so only the bisection limits the agreement."
  checked_in: "study stability; tests/test_performance_studies.py"
  robustness: {none: "a property of the one-pair amplification factor (4.4): one pair and one sweep, so it depends on $\\mathrm{d}t$, $K$ and $h$ only through $b$, the quantity bisected"}

- id: generalisation-2d-3d
  section: dimensions
  statement: "The generalisation to multiphase problems in two and three dimensions is straightforward because all the SPH equations are in vector form."
  paper: {value: null, text: "Section 9: 'generalisation to multiphase problems in two and three dimensions is straightforward'"}
  reference: zero
  ours: dimensions.generalisation_2d3d
  compare: abs
  tolerance: 0
  tolerance_why: "A count: every 1D check repeated in 2D and 3D (the dustybox at rest against the continuum and against the exact SPH solution, momentum, the dusty wave's phase and damping below $h = c\\,t_\\mathrm{s}$ and its over-damping past it) must give its 1D verdict."
  note: "{{ m.dimensions.generalisation_2d3d }} of {{ m.dimensions.generalisation_checks }} checks differ from 1D: {{ m.dimensions.generalisation_mismatches | words }} (table: the 1D checks repeated in 2D and 3D)."
  checked_in: "rule study_dimensions; tests/test_scenes.py"
  robustness:
    from: robustness_dimensions
    variations: [h_plus]
