# Table I of Monaghan (1997), section 5: one dust particle decelerating in gas at rest
# (cases/single_dust.yaml), measured by dustysph.studies.table1, drawn by dustysph.plots.table1.
# Column A is the two-stage scheme and B backward Euler, both with two sweeps, at the table's
# K = 0.01, 0.1, 1 (the paper's table, not variants). The runs a column is scored against: the
# paper's stated set-up and the two choices it leaves open whose effect the table shows (gas on
# cell centres or on the dust, `layout.gas_placement`; each sweep advancing dt/2 or the full dt,
# `drag.sweep_dt`); the reference, the same moving configuration with each step's frozen drag
# solved exactly (`drag.scheme: exact`); the counterfactuals the claims name (eta = 0; the
# intrinsic dust mass); and the centre-of-mass limit (3.10) on one gas-dust pair.
order: 10
description: "Table I: one dust particle, the two-stage scheme and backward Euler against the exact solutions, and what reproduces each of the paper's columns."
measure: dustysph.studies.table1
plots: dustysph.plots.table1
case: cases/single_dust.yaml
paper: [drag]                # the paper's reported numbers it reads (src/dustysph/data/)
tables: [table1, table1_hypotheses]
figures: {table1: {}}
grids:
  columns:                 # null: the case's own (stated) value
    label: "{column}_{K}_{placement}_{sweep}"
    axes:
      column: {key: drag.scheme, values: {A: two_stage, B: backward_euler}}
      K: {key: drag.K, values: {K0p01: 0.01, K0p1: 0.1, K1: 1}}
      placement: {key: layout.gas_placement, values: {cell_centred: null, lattice: lattice}}
      sweep: {key: drag.sweep_dt, values: {split: null, full: full}}
  exact:
    label: "exact_{K}_{placement}"
    set: {drag.scheme: exact}
    axes:
      K: {key: drag.K, values: {K0p01: 0.01, K0p1: 0.1, K1: 1}}
      placement: {key: layout.gas_placement, values: {cell_centred: null, lattice: lattice}}
  counterfactuals:
    label: "{cf}_{K}"
    axes:
      cf:
        values:
          A_eta0: {drag.scheme: two_stage, drag.eta2: 0.0}
          A_intrinsic: {drag.scheme: two_stage, scene.dust_mass: intrinsic}
          B_full_eta0: {drag.scheme: backward_euler, drag.sweep_dt: full, drag.eta2: 0.0}
      K: {key: drag.K, values: {K0p01: 0.01, K0p1: 0.1, K1: 1}}
runs:
  # (3.10): the dust particle at x0 = 0.01 with h = 0.3 dp sees exactly one gas particle (at 0.02);
  # at K = 1e16 one sweep of either scheme must leave both at the pair's centre-of-mass velocity.
  cm_backward_euler: {kernel.h_factor: 0.3, scene.x0: 0.01, drag.sweeps: 1, time.steps: 1, drag.K: 1.0e16, drag.scheme: backward_euler}
  cm_two_stage: {kernel.h_factor: 0.3, scene.x0: 0.01, drag.sweeps: 1, time.steps: 1, drag.K: 1.0e16, drag.scheme: two_stage}
robustness:
  # The claims' runs (the stated gas placement, its reference and counterfactuals, the one-pair limit)
  # rerun under the pair order, the gas placement, h/dx -+ 0.1 (h = 0.06 -+ 0.004), dt/2 (compared at
  # the paper's times t = n 0.003) and 2N. The on-lattice runs are a variation of their own. A few
  # seconds each: one job.
  split: false
  variations:
    order_dust_major: {drag.order: dust_major}
    order_distance: {drag.order: distance}
    order_random: {drag.order: random}
    placement_lattice: {layout.gas_placement: lattice}
    h_minus: {kernel.h_factor: 1.4}
    h_plus: {kernel.h_factor: 1.6}
    dt_half: {time.dt: 0.0015, time.steps: 30}
    n_double: {gas.n: 100}
    # the h/dx scan (the claims' scans) besides the case's 1.5: a value, so a run that fixes h keeps it
    h1p0: {kernel.h_factor: 1.0}
    h1p2: {kernel.h_factor: 1.2}
    h2p0: {kernel.h_factor: 2.0}
  runs:
    default: ["*_cell_centred_*", "exact_*_cell_centred", "A_eta0_*", "A_intrinsic_*", "B_full_eta0_*", "cm_*"]
  labels: {order_dust_major: "order=dust-major", order_distance: "order=distance", order_random: "order=random",
           placement_lattice: "gas placement=lattice", h_minus: "$h/\\Delta x - 0.1$", h_plus: "$h/\\Delta x + 0.1$", dt_half: "$\\mathrm{d}t/2$",
           n_double: "$2N$", h1p0: "$h/\\Delta x = 1$", h1p2: "$h/\\Delta x = 1.2$", h2p0: "$h/\\Delta x = 2$"}
report:
  - id: table1
    title: "One dust particle (Table I)"
    paragraphs:
      - >-
        A dust particle ($\rho_\mathrm{d}$ = 0.01, $\theta_\mathrm{d}$ = 0.1, so $\hat\rho_\mathrm{d}$ = 0.001, $v$ = 1) moves through 50 gas particles at
        rest ($\rho_\mathrm{g}$ = 1, $\theta_\mathrm{g}$ = 0.9) in [−1, 1], spacing 0.04, $h$ = 0.06, $\mathrm{d}t$ = 0.003; drag only, densities
        held fixed, positions stepped by the trapezoidal rule of section 5. Column A is the two-stage
        scheme, column B backward Euler, both with two sweeps, pairs taken gas-major. The paper does not
        say where the gas sits relative to the dust; we put the gas on cell centres (±0.02, ±0.06, …), so
        the dust starts midway between two gas particles. Our reference ("exact, SPH") solves each step's
        frozen drag system exactly (a matrix exponential) on the same moving configuration, so it differs
        from A and B only by their time-stepping and pair-splitting error.
      - >-
        The two-stage scheme follows that reference to {{ m.table1.A_vs_exact_sph_max_small_K | fmt(2) }}
        for $K$ ≤ 0.1 and to {{ m.table1.A_vs_exact_sph_max | fmt(2) }} at $K$ = 1, backward Euler to
        {{ m.table1.B_vs_exact_sph_max_small_K | fmt(2) }} and {{ m.table1.B_vs_exact_sph_max | fmt(2) }}:
        B's error is {{ m.table1.B_over_A_error_ratio | fmt(2) }} times A's, against the factor
        {{ m.table1.theory_error_ratio | fmt(2) }} of the leading terms of (4.4) and (4.6).
        The gas stays nearly at rest, as the paper says: its largest speed is
        {{ m.table1.max_gas_speed | fmt(2) }}.
      - >-
        *The Table I open question.* Three findings, each from a computed comparison
        (table "Table I hypotheses").
        (1) The paper's Exact column is not $e^{-Kt/\hat\rho_\mathrm{d}}$: fitted to its own entries it decays at
        {{ m.table1.paper_exact_implied_rate | fmt(4) }} $K/\hat\rho_\mathrm{d}$. The SPH-summed drag rate of the actual
        gas lattice cannot supply that: it is {{ m.table1.summed_rate_cell_centred | fmt(4) }} $K/\hat\rho_\mathrm{d}$ with
        the dust midway between gas particles and {{ m.table1.summed_rate_lattice | fmt(3) }} $K/\hat\rho_\mathrm{d}$ with the
        dust on a gas particle (there the nearest pair has $r$ = 0 and contributes nothing through the
        $r^2/(r^2 + \eta^2)$ factor); it never exceeds {{ m.table1.summed_rate_max_over_offsets | fmt(4) }} $K/\hat\rho_\mathrm{d}$ for
        any offset. Our continuum $e^{-Kt/\hat\rho_\mathrm{d}}$ is within
        {{ m.table1.exact_continuum_vs_paper_exact_max | fmt(2) }} of the paper's Exact entries; the
        fitted exponential within rms {{ m.table1.best_Exact_rms | fmt(2) }}. We could not find what
        produces the extra {{ (100 * (m.table1.paper_exact_implied_rate - 1)) | fmt(2) }} %.
        (2) Column A is best matched by the paper's stated method with the gas on cell centres
        (rms {{ m.table1.rms_A_two_stage_cell_centred_split | fmt(2) }}; on-lattice gas gives
        {{ m.table1.rms_A_two_stage_lattice_split | fmt(2) }}), and the remaining difference is the
        exact-solution rate of (1): our A tracks our exact solution as closely as the paper's A tracks its.
        The one cause of that rate the suite can test, the $\eta$ clipping, does not account for it: with $\eta$ = 0
        column A comes within {{ m.table1.column_A_eta0_max_dev | fmt(2) }} of the paper's (largest at
        {{ m.table1.column_A_eta0_max_dev_where }}) instead of {{ m.table1.column_A_max_dev | fmt(2) }}
        ({{ m.table1.column_A_max_dev_where }}), still outside the table's 0.0015.
        (3) Column B is not backward Euler with $\mathrm{d}t/2$ per sweep (rms
        {{ m.table1.rms_B_backward_euler_cell_centred_split | fmt(2) }}): it comes closest when each of the
        two sweeps advances the full $\mathrm{d}t$ (rms {{ m.table1.rms_B_backward_euler_cell_centred_full | fmt(2) }},
        largest deviation {{ m.table1.B_full_dt_vs_paper_B_max | fmt(2) }} at {{ m.table1.column_B_full_max_dev_where }}),
        i.e. B integrated for $2\,\mathrm{d}t$ per step, which is why B "decays much faster than backward Euler should at
        small $K\,\mathrm{d}t$"; but not to the table's precision, so column B is not reproduced either.
        (4) At $K$ = 1 the paper's A stalls at {{ m.table1.paper_A_K1_floor | fmt(2) }}: the dust stops at
        the velocity its gas neighbours picked up. With $m_j = \hat\rho_j\,\Delta p$ (section 5) that floor is
        {{ m.table1.A_K1_floor_bulk_mass | fmt(2) }}; with $m_j = \rho_j\,\Delta p$ (intrinsic density) it is
        {{ m.table1.A_K1_floor_intrinsic_mass | fmt(2) }}, which suggests the paper's dust mass used the
        intrinsic density; the dust mass is a rule the paper states (section 5), so this explains nothing (claim
        table1-k1-floor: {{ claims['table1-k1-floor'].verdict }}). The same choice does not give the paper's A at
        $K$ = 0.1, $t/\mathrm{d}t$ = 15 ({{ m.table1.A_intrinsic_K0p1[4] | fmt(3) }} against
        {{ m.table1.paper_A_K0p1_t15 | fmt(3) }}).
      - >-
        *Two-stage against BE, and the limits.* At $K$ = 0.01 ($b$ = 0.03) B's error is
        {{ m.table1.error_ratio_K0p01 | fmt(3) }} times A's, against {{ m.table1.theory_error_ratio_K0p01 | fmt(3) }}
        from the one-step errors of (4.6) and (4.4) with two sweeps of $b/2$ ({{ m.table1.theory_error_ratio | fmt(3) }}
        as $b \to 0$, the paper's "factor 50"). At $K$ = 0.1 ($b$ = 0.3) the measured ratio is
        {{ m.table1.error_ratio_K0p1 | fmt(3) }} against {{ m.table1.theory_error_ratio_K0p1 | fmt(3) }}: there the
        pair splitting, the same for both schemes, is most of A's error. At $K$ = 1 BE is seriously in error, as
        the paper says, but in the other direction: after one step our B is {{ (100 * m.table1.B_K1_rel_error_step1) | fmt(2) }} %
        above the exact solution (BE's $1/(1 + b)$ decays too slowly), the paper's {{ (100 * m.table1.paper_B_K1_rel_error_step1) | fmt(2) }} %
        below its Exact. At infinite drag ($K = 10^{16}$, one gas–dust pair, one sweep) both schemes leave the pair at
        its centre-of-mass velocity (3.10) to {{ m.table1.cm_limit_rel_dev_max | fmt(2) }} of the initial relative velocity.
    figures:
      - path: results/figures/table1.svg
        caption: "Table I: dust velocity against step, ours (lines) and the paper's (symbols), for $K$ = 0.01, 0.1, 1."
    tables:
      - path: results/tables/table1.csv
        caption: "Table I regenerated: the paper's Exact, A, B beside our continuum exact, our SPH exact, A and B, and the two counterfactuals: A with $\\eta$ = 0 (`A_eta0`) and B with each sweep advancing the full $\\mathrm{d}t$ (`B_full`)."
      - path: results/tables/table1_hypotheses.csv
        caption: "Table I hypotheses: each candidate's largest and rms deviation from each of the paper's columns, per $K$."
