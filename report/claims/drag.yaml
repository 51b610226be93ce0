# Claims of the drag-only tests (Monaghan 1997, section 5), checked by the studies table1 and
# two_streams (workflow/studies/*.yaml), each with its robustness (robustness_table1, robustness_two_streams).
# Table I entries are judged at 0.0015: the paper prints three decimals (±0.0005), and 0.001 more
# covers what the paper leaves unstated about the set-up (the ends of the gas lattice, the dust mass
# rule); the pair order does not matter for one dust particle (robustness column).
- id: table1-exact
  section: table1
  statement: "The exact solution is $v_j = e^{-t/\\tau}$ with $\\tau = \\hat\\rho_j/K = 0.001/K$ (5.1): Table I, Exact, $K$ = 0.1, $t/\\mathrm{d}t$ = 3."
  paper: {value: 0.399, text: "Table I, $K$ = 0.1, $t/\\mathrm{d}t$ = 3, Exact: 0.399"}
  reference: paper
  ours: table1.exact_continuum_K0p1[1]
  compare: abs
  tolerance: 0.0015
  tolerance_why: "(5.1) is evaluated exactly; the paper prints three decimals (±0.0005), and a further 0.001 allows for its own rounding of $t$."
  note: "The paper's Exact column decays at {{ m.table1.paper_exact_implied_rate | fmt(4) }} $K/\\hat\\rho_\\mathrm{d}$ (fitted to its own entries); (5.1) decays at 1 $K/\\hat\\rho_\\mathrm{d}$ and the SPH-summed rate of the gas lattice never exceeds {{ m.table1.summed_rate_max_over_offsets | fmt(4) }} $K/\\hat\\rho_\\mathrm{d}$ at any offset, so neither gives it; we did not find what does."
  checked_in: "study table1; tests/test_drag_regression.py::test_table1"
  robustness: {none: "a closed form, (5.1) at the table's $K$ and times: no discretisation and no unstated choice enters"}

- id: table1-column-exact
  section: table1
  statement: "Table I as a whole, column Exact: (5.1) against every printed entry ($K$ = 0.01, 0.1, 1), largest deviation."
  paper: {value: null, text: "Table I, Exact column, 13 entries"}
  reference: zero
  ours: table1.column_Exact_max_dev
  compare: abs
  tolerance: 0.0015
  tolerance_why: "The same 0.0015 as for one entry (three decimals plus 0.001), for every entry."
  where: table1.column_Exact_max_dev_where
  checked_in: "study table1"
  robustness: {none: "a closed form, (5.1) against the paper's printed column: no discretisation and no unstated choice enters"}

- id: table1-two-stage
  section: table1
  statement: "The two-stage scheme (column A), two sweeps: Table I, A, $K$ = 0.1, $t/\\mathrm{d}t$ = 3."
  paper: {value: 0.401, text: "Table I, $K$ = 0.1, $t/\\mathrm{d}t$ = 3, A: 0.401"}
  reference: paper
  ours: table1.A_K0p1[1]
  compare: abs
  tolerance: 0.0015
  tolerance_why: "Three printed decimals (±0.0005) plus 0.001 for the unstated set-up (lattice ends, dust mass)."
  evidence:   # was the counterfactual: it changes a rule the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: drag.eta2
      choice: "$\\eta$ = 0 (no $r^2/(r^2 + \\eta^2)$ clipping of the drag)"
      ours: table1.A_eta0_K0p1[1]
  note: "Our A follows our exact SPH solution to {{ m.table1.A_vs_exact_sph_max_small_K | fmt(2) }} for $K$ ≤ 0.1 (claim table1-two-stage-accuracy), so the difference from the paper is that of the exact solutions (table1-exact). $\\eta$ = 0, the one cause that can be tested, moves A from {{ m.table1.A_K0p1[1] | fmt(4) }} to {{ m.table1.A_eta0_K0p1[1] | fmt(4) }}, less than half the way to the paper's value."
  robustness:
    from: robustness_table1
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random, placement_lattice, h_minus, h_plus, dt_half, n_double]
  checked_in: "study table1; tests/test_drag_regression.py::test_table1"

- id: table1-column-a
  section: table1
  statement: "Table I as a whole, column A (two-stage, two sweeps): every printed entry, largest deviation from the paper."
  paper: {value: null, text: "Table I, column A, 13 entries"}
  reference: zero
  ours: table1.column_A_max_dev
  compare: abs
  tolerance: 0.0015
  tolerance_why: "The same 0.0015 as for one entry, for every entry."
  evidence:   # was the counterfactual: it changes a rule the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: drag.eta2
      choice: "$\\eta$ = 0"
      ours: table1.column_A_eta0_max_dev
  where: table1.column_A_max_dev_where
  robustness:
    from: robustness_table1
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random, placement_lattice, h_minus, h_plus, dt_half, n_double]
  checked_in: "study table1"

- id: table1-backward-euler
  section: table1
  statement: "Backward Euler (column B), two sweeps: Table I, B, $K$ = 0.1, $t/\\mathrm{d}t$ = 3."
  paper: {value: 0.192, text: "Table I, $K$ = 0.1, $t/\\mathrm{d}t$ = 3, B: 0.192"}
  reference: paper
  ours: table1.B_K0p1[1]
  compare: abs
  tolerance: 0.0015
  tolerance_why: "Three printed decimals (±0.0005) plus 0.001 for the unstated set-up."
  evidence:   # was the counterfactual: it changes a rule the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: drag.sweep_dt
      choice: "each of the two sweeps advances the full $\\mathrm{d}t$ (drag.sweep_dt = full)"
      ours: table1.B_full_K0p1[1]
  note: "Each sweep advancing the full $\\mathrm{d}t$ brings B from {{ m.table1.B_K0p1[1] | fmt(3) }} to {{ m.table1.B_full_K0p1[1] | fmt(3) }}, within {{ m.table1.column_B_full_max_dev | fmt(2) }} of every entry of the paper's column, but not within the table's precision."
  robustness:
    from: robustness_table1
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random, placement_lattice, h_minus, h_plus, dt_half, n_double]
  checked_in: "study table1; tests/test_drag_regression.py::test_table1"

- id: table1-column-b
  section: table1
  statement: "Table I as a whole, column B (backward Euler, two sweeps): every printed entry, largest deviation from the paper."
  paper: {value: null, text: "Table I, column B, 13 entries"}
  reference: zero
  ours: table1.column_B_max_dev
  compare: abs
  tolerance: 0.0015
  tolerance_why: "The same 0.0015 as for one entry, for every entry."
  evidence:   # was the counterfactual: it changes a rule the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: drag.sweep_dt
      choice: "each of the two sweeps advances the full $\\mathrm{d}t$"
      ours: table1.column_B_full_max_dev
  where: table1.column_B_max_dev_where
  robustness:
    from: robustness_table1
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random, placement_lattice, h_minus, h_plus, dt_half, n_double]
  checked_in: "study table1"

- id: table1-anomaly-k0p1-t15
  section: table1
  statement: "Table I anomaly: at $K$ = 0.1, $t/\\mathrm{d}t$ = 15 the paper's A is 0.019, almost twice its Exact 0.010."
  paper: {value: 0.019, text: "Table I, $K$ = 0.1, $t/\\mathrm{d}t$ = 15, A: 0.019 (Exact 0.010)"}
  reference: paper
  ours: table1.A_K0p1[4]
  compare: abs
  tolerance: 0.0015
  tolerance_why: "Three printed decimals plus 0.001, as for every entry."
  evidence:   # was the counterfactual: it changes a rule the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: scene.dust_mass
      choice: "dust mass from the intrinsic density, $m_j = \\rho_j\\,\\Delta p$"
      ours: table1.A_intrinsic_K0p1[4]
  robustness:
    from: robustness_table1
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random, placement_lattice, h_minus, h_plus, dt_half, n_double]
  checked_in: "study table1"

- id: table1-k1-floor
  section: table1
  statement: "Table I anomaly: at $K$ = 1 the paper's A stalls at 0.004 ($t/\\mathrm{d}t$ = 5) while the exact decay is 0.000: the dust stops at the velocity its gas neighbours picked up."
  paper: {value: 0.004, text: "Table I, $K$ = 1, $t/\\mathrm{d}t$ = 5, A: 0.004"}
  reference: paper
  ours: table1.A_K1[2]
  compare: abs
  tolerance: 0.0015
  tolerance_why: "Three printed decimals plus 0.001, as for every entry."
  evidence:   # was the counterfactual: it changes a rule the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: scene.dust_mass
      choice: "dust mass from the intrinsic density, $m_j = \\rho_j\\,\\Delta p$"
      ours: table1.A_intrinsic_K1[2]
  robustness:
    from: robustness_table1
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random, placement_lattice, h_minus, h_plus, dt_half, n_double]
  checked_in: "study table1"

- id: table1-two-stage-accuracy
  section: table1
  statement: "The two-stage integrator reproduces the exact decay for $K$ = 0.01 and 0.1 ($\\mathrm{d}t \\ll \\tau$), to the table's precision: largest deviation of A from the exact solution of the SPH system."
  paper: {value: null, text: "A and Exact agree to ±0.002 for $K$ ≤ 0.1 except $t/\\mathrm{d}t$ = 15 at $K$ = 0.1"}
  reference: zero
  ours: table1.A_vs_exact_sph_max_small_K
  compare: abs
  tolerance: 0.0015
  tolerance_why: "The table's precision: three decimals (±0.0005) plus 0.001. (4.4) predicts a step error $0.01\\,b^2 v$, below 1e-3 for $b = K\\,\\mathrm{d}t/\\hat\\rho_j$ ≤ 0.3."
  robustness:
    from: robustness_table1
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random, placement_lattice, h_minus, h_plus, dt_half, n_double]
  checked_in: "study table1"

- id: table1-two-stage-vs-be
  section: table1
  statement: "The two-stage integrator is much more accurate than backward Euler: its error is (4.4)'s $0.01\\,b^2$ against BE's $0.5\\,b^2$, fifty times smaller. Measured at $K$ = 0.01 ($b$ = 0.03, where the leading terms hold) as the ratio of the largest errors of B and A against the exact SPH solution, against the same ratio of the two schemes' one-step errors (two sweeps of $b/2$ each)."
  paper: {value: 50, text: "an error which is a factor 50 smaller than the BE scheme"}
  reference: theory
  theory: table1.theory_error_ratio_K0p01
  theory_from: {formula: "the amplification factors (4.4) and (4.6) of two sweeps of $b/2$ against $e^{-b}$, at $b = K\\,\\mathrm{d}t/\\hat\\rho_\\mathrm{d}$"}
  ours: table1.error_ratio_K0p01
  compare: rel
  tolerance: 0.05
  tolerance_why: "The formulas describe one isolated pair with the gas at rest; the dust's two to three gas neighbours and the momentum they pick up (the gas reaches a few 1e-4) change both errors by a few per cent."
  note: "At $K$ = 0.1 ($b$ = 0.3) the measured ratio is {{ m.table1.error_ratio_K0p1 | fmt(3) }} against {{ m.table1.theory_error_ratio_K0p1 | fmt(3) }} from the same formulas: there the pair splitting, common to both schemes, dominates the two-stage error."
  robustness:
    from: robustness_table1
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random, placement_lattice, h_minus, h_plus, dt_half, n_double]
  checked_in: "study table1"

- id: table1-be-serious-k1
  section: table1
  statement: "For $K$ = 1 ($\\mathrm{d}t$ no longer $\\ll \\tau$) the BE results are seriously in error: relative error of B against the exact SPH solution at $t/\\mathrm{d}t$ = 1."
  paper: {value: null, text: "for $K$ = 1.0 this is no longer the case and the BE results are seriously in error"}
  reference: threshold
  threshold: 0.5
  ours: table1.B_K1_rel_error_step1
  compare: at_least
  tolerance: 0
  tolerance_why: "'Seriously in error' is read as a relative error of at least 50 % after one step."
  note: "The paper's own B is {{ (100 * m.table1.paper_B_K1_rel_error_step1) | fmt(2) }} % off its Exact there (too fast); ours is too slow, and with the full $\\mathrm{d}t$ per sweep {{ (100 * m.table1.B_full_K1_rel_error_step1) | fmt(2) }} % off. Not rerun at $\\mathrm{d}t$/2: the claim is about the paper's $\\mathrm{d}t$ being too large for $K$ = 1."
  robustness:
    from: robustness_table1
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random, placement_lattice, h_minus, h_plus, n_double]
  checked_in: "study table1"

- id: centre-of-mass-limit
  section: table1
  statement: "With infinite drag one pair update sets both particles to the pair's centre-of-mass velocity (3.10): one gas–dust pair, $K$ = 1e16, one sweep, BE and two-stage, largest deviation from $v_\\mathrm{cm}$ over the initial relative velocity."
  paper: {value: null, text: "(3.10): $v^1_a = v^1_j = (m_a v^0_a + m_j v^0_j)/(m_a + m_j)$, the centre of mass velocity of the pair"}
  reference: zero
  ours: table1.cm_limit_rel_dev_max
  compare: abs
  tolerance: 1.0e-12
  tolerance_why: "The residual relative velocity is $1/(1 + \\beta)$ of the initial one with $\\beta \\sim K\\,\\mathrm{d}t\\,M s r^2$ ≈ 1e16 (two-stage: $1/\\beta$), plus round-off of the velocities (1e-16): 1e-12 leaves four orders of margin and would still catch the catastrophic cancellation of the literal two-stage update (4.8) at this $\\beta$."
  checked_in: "study table1; tests/test_drag_schemes.py"
  robustness: {none: "an identity of one pair update (3.10) at $K = 10^{16}$: one pair and one sweep, so neither the pair order nor $h$, $\\mathrm{d}t$ or $N$ enters (the update depends on them only through $b$, which is infinite here)"}

- id: two-streams-k10
  section: two-streams
  statement: "Fig. 1: at $K$ = 10 (BE) the interior velocities converge smoothly towards 1.0; over 15 steps they follow the exact solution of the SPH drag system (largest error of the interior mean velocities)."
  paper: {value: null, text: "The particle velocities smoothly converge to the expected value of 1.0, except near the edges"}
  reference: zero
  ours: two_streams.K10_backward_euler_err_vs_exact
  compare: abs
  tolerance: 0.005
  tolerance_why: "BE's step error $0.5\\,b^2 \\Delta v$ with $b = \\lambda\\,\\mathrm{d}t$ = 0.12 and $\\Delta v$ ≤ 1 is 0.007 per step relative to the relaxing part; over the decay it accumulates to below 0.005 in the interior mean."
  robustness:
    from: robustness_two_streams
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, dt_half, n_double]
  checked_in: "study two_streams"

- id: two-streams-k1000
  section: two-streams
  statement: "Fig. 2: at $K$ = 1000 the transition to the uniform velocity 1.0 is rapid: after one step of the paper's $\\mathrm{d}t$ (BE) the interior velocities are within 0.05 of 1.0."
  paper: {value: 1.0, text: "Note the rapid transition to uniform velocity."}
  reference: zero
  ours: two_streams.K1000_backward_euler_dev_from_1_step1
  compare: abs
  tolerance: 0.05
  tolerance_why: "$\\lambda\\,\\mathrm{d}t$ = 12 at $K$ = 1000: exact relaxation leaves $e^{-12}$ ≈ 6e-6; 'rapid' is read as 95 % of the way in one step."
  robustness:
    from: robustness_two_streams
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, dt_half, n_double]
  checked_in: "study two_streams"

- id: two-streams-two-stage
  section: two-streams
  statement: "The two-stage integrator gives similar results to BE, but its accuracy is always much higher: the larger, over $K$ = 10 and 1000, of the two-stage error over the BE error (each against the exact SPH solution over 15 steps)."
  paper: {value: null, text: "The two-stage integrator gives similar results, but the accuracy is always much higher."}
  reference: threshold
  threshold: 0.5
  ours: two_streams.ts_over_be_error_max
  compare: at_most
  tolerance: 0
  tolerance_why: "'Much higher accuracy' is read as at most half BE's error, at every $K$; (4.4) against (4.6) give a factor 50 for one isolated pair at small $b$."
  counterfactual:
    kind: unstated
    changes: drag.order
    choice: "pairs taken nearest first (drag.order = distance)"
    ours: two_streams.ts_over_be_error_max_cf
  note: "In the gas-major order the two-stage error at $K$ = 1000 is {{ m.two_streams.K1000_ts_over_be_error | fmt(3) }} times BE's. The cause is the pair splitting, not (4.4) turning negative: the largest pair $b$ of one sweep is {{ m.two_streams.K1000_pair_b_max_per_sweep | fmt(3) }}, below 2.5; taking the pairs nearest first the ratio is {{ m.two_streams.K1000_ts_over_be_error_cf | fmt(2) }}."
  robustness:
    from: robustness_two_streams
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, dt_half, n_double]
  checked_in: "study two_streams"

- id: explicit-dt-ratio
  section: two-streams
  statement: "At $K$ = 1000 explicit Euler needs a time step 6 times smaller than $\\mathrm{d}t$ = 0.003 (its limit $0.5/K$); measured by the exact limit $2/\\lambda_\\mathrm{max}$ of the SPH drag matrix."
  paper: {value: 6, text: "the explicit Euler scheme requires a time step 6 times smaller than the one we use"}
  reference: paper
  ours: two_streams.K1000_dt_over_explicit_limit_sph
  compare: rel
  tolerance: 0.05
  tolerance_why: "$0.5/K$ is the continuum limit; the SPH matrix's $\\lambda_\\mathrm{max}$ differs from $K(1/\\hat\\rho_\\mathrm{g} + 1/\\hat\\rho_\\mathrm{d})$ by the kernel sum (within a few %)."
  robustness:
    from: robustness_two_streams
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [h_minus, h_plus, n_double]
  checked_in: "study two_streams; tests/test_drag_schemes.py"

- id: explicit-diverges
  section: two-streams
  statement: "Explicit Euler at the paper's $\\mathrm{d}t$ = 0.003 and $K$ = 1000 is unstable (a diverged run is recorded as data, 1 = diverged)."
  paper: {value: 1, text: "explicit Euler requires a time step $< 0.5/K$ for stability"}
  reference: paper
  ours: two_streams.K1000_explicit_diverged
  compare: abs
  tolerance: 0
  tolerance_why: "A yes/no outcome."
  robustness:
    from: robustness_two_streams
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [h_minus, h_plus, dt_half, n_double]
  checked_in: "study two_streams (a diverged run is data)"

- id: momentum-conservation
  section: two-streams
  statement: "The pairwise implicit drag conserves linear momentum exactly (relative drift of the total momentum over 15 steps, all schemes and $K$)."
  paper: {value: null, text: "This process conserves linear and angular momentum because the interaction is along the line of centres."}
  reference: zero
  ours: two_streams.momentum_drift_max
  compare: abs
  tolerance: 1.0e-13
  tolerance_why: "Round-off: 15 steps × 2 sweeps × ~150 pair updates in double precision, each exact in exact arithmetic, accumulate ~100 $\\varepsilon$ ≈ 2e-14."
  robustness:
    from: robustness_two_streams
    scans:   # the h/Δx scan: the case's own h is 1.5 Δx (h = 0.06, the paper's)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, base: 1.5, h2p0: 2.0}, paper: 1.5}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, dt_half, n_double]
  checked_in: "study two_streams; tests/test_drag_schemes.py (hypothesis)"
