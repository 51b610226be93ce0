# Report sections of the drag-only tests (Monaghan 1997, section 5).
- id: table1
  title: "One dust particle (Table I)"
  paragraphs:
    - >-
      A dust particle (ρ_d = 0.01, θ_d = 0.1, so ρ̂_d = 0.001, v = 1) moves through 50 gas particles at
      rest (ρ_g = 1, θ_g = 0.9) in [−1, 1], spacing 0.04, h = 0.06, dt = 0.003; drag only, densities
      held fixed, positions stepped by the trapezoidal rule of section 5. Column A is the two-stage
      scheme, column B backward Euler, both with two sweeps, pairs taken gas-major. The paper does not
      say where the gas sits relative to the dust; we put the gas on cell centres (±0.02, ±0.06, …), so
      the dust starts midway between two gas particles. Our reference ("exact, SPH") solves each step's
      frozen drag system exactly (a matrix exponential) on the same moving configuration, so it differs
      from A and B only by their time-stepping and pair-splitting error.
    - >-
      The two-stage scheme follows that reference to {{ m.table1.A_vs_exact_sph_max_small_K | fmt(2) }}
      for K ≤ 0.1 and to {{ m.table1.A_vs_exact_sph_max | fmt(2) }} at K = 1, backward Euler to
      {{ m.table1.B_vs_exact_sph_max_small_K | fmt(2) }} and {{ m.table1.B_vs_exact_sph_max | fmt(2) }}:
      B's error is {{ m.table1.B_over_A_error_ratio | fmt(2) }} times A's, against the factor
      {{ m.table1.theory_error_ratio | fmt(2) }} of the leading terms of (4.4) and (4.6).
      The gas stays nearly at rest, as the paper says: its largest speed is
      {{ m.table1.max_gas_speed | fmt(2) }}.
    - >-
      *The Table I open question.* Three findings, each from a computed comparison
      (table "Table I hypotheses").
      (1) The paper's Exact column is not e^(−Kt/ρ̂_d): fitted to its own entries it decays at
      {{ m.table1.paper_exact_implied_rate | fmt(4) }} K/ρ̂_d. The SPH-summed drag rate of the actual
      gas lattice cannot supply that: it is {{ m.table1.summed_rate_cell_centred | fmt(4) }} K/ρ̂_d with
      the dust midway between gas particles and {{ m.table1.summed_rate_lattice | fmt(3) }} K/ρ̂_d with the
      dust on a gas particle (there the nearest pair has r = 0 and contributes nothing through the
      r²/(r² + η²) factor); it never exceeds {{ m.table1.summed_rate_max_over_offsets | fmt(4) }} K/ρ̂_d for
      any offset. Our continuum e^(−Kt/ρ̂_d) is within
      {{ m.table1.exact_continuum_vs_paper_exact_max | fmt(2) }} of the paper's Exact entries; the
      fitted exponential within rms {{ m.table1.best_Exact_rms | fmt(2) }}. We could not find what
      produces the extra {{ (100 * (m.table1.paper_exact_implied_rate - 1)) | fmt(2) }} %.
      (2) Column A is best matched by the paper's stated method with the gas on cell centres
      (rms {{ m.table1.rms_A_two_stage_cell_centred_split | fmt(2) }}; on-lattice gas gives
      {{ m.table1.rms_A_two_stage_lattice_split | fmt(2) }}), and the remaining difference is the
      exact-solution rate of (1): our A tracks our exact solution as closely as the paper's A tracks its.
      The one cause of that rate the suite can test, the η clipping, does not account for it: with η = 0
      column A comes within {{ m.table1.column_A_eta0_max_dev | fmt(2) }} of the paper's (largest at
      {{ m.table1.column_A_eta0_max_dev_where }}) instead of {{ m.table1.column_A_max_dev | fmt(2) }}
      ({{ m.table1.column_A_max_dev_where }}), still outside the table's 0.0015.
      (3) Column B is not backward Euler with dt/2 per sweep (rms
      {{ m.table1.rms_B_backward_euler_cell_centred_split | fmt(2) }}): it comes closest when each of the
      two sweeps advances the full dt (rms {{ m.table1.rms_B_backward_euler_cell_centred_full | fmt(2) }},
      largest deviation {{ m.table1.B_full_dt_vs_paper_B_max | fmt(2) }} at {{ m.table1.column_B_full_max_dev_where }}),
      i.e. B integrated for 2 dt per step, which is why B "decays much faster than backward Euler should at
      small K dt"; but not to the table's precision, so column B is not reproduced either.
      (4) At K = 1 the paper's A stalls at {{ m.table1.paper_A_K1_floor | fmt(2) }}: the dust stops at
      the velocity its gas neighbours picked up. With m_j = ρ̂_j Δp (section 5) that floor is
      {{ m.table1.A_K1_floor_bulk_mass | fmt(2) }}; with m_j = ρ_j Δp (intrinsic density) it is
      {{ m.table1.A_K1_floor_intrinsic_mass | fmt(2) }}, which suggests the paper's dust mass used the
      intrinsic density (claim table1-k1-floor: explained). The same choice does not give the paper's A at
      K = 0.1, t/dt = 15 ({{ m.table1.A_intrinsic_K0p1[4] | fmt(3) }} against
      {{ m.table1.paper_A_K0p1_t15 | fmt(3) }}).
    - >-
      *Two-stage against BE, and the limits.* At K = 0.01 (b = 0.03) B's error is
      {{ m.table1.error_ratio_K0p01 | fmt(3) }} times A's, against {{ m.table1.theory_error_ratio_K0p01 | fmt(3) }}
      from the one-step errors of (4.6) and (4.4) with two sweeps of b/2 ({{ m.table1.theory_error_ratio | fmt(3) }}
      as b → 0, the paper's "factor 50"). At K = 0.1 (b = 0.3) the measured ratio is
      {{ m.table1.error_ratio_K0p1 | fmt(3) }} against {{ m.table1.theory_error_ratio_K0p1 | fmt(3) }}: there the
      pair splitting, the same for both schemes, is most of A's error. At K = 1 BE is seriously in error, as
      the paper says, but in the other direction: after one step our B is {{ (100 * m.table1.B_K1_rel_error_step1) | fmt(2) }} %
      above the exact solution (BE's 1/(1 + b) decays too slowly), the paper's {{ (100 * m.table1.paper_B_K1_rel_error_step1) | fmt(2) }} %
      below its Exact. At infinite drag (K = 1e16, one gas–dust pair, one sweep) both schemes leave the pair at
      its centre-of-mass velocity (3.10) to {{ m.table1.cm_limit_rel_dev_max | fmt(2) }} of the initial relative velocity.
  figures:
    - path: results/figures/table1.svg
      caption: "Table I: dust velocity against step, ours (lines) and the paper's (symbols), for K = 0.01, 0.1, 1."
  tables:
    - path: results/tables/table1.csv
      caption: "Table I regenerated: the paper's Exact, A, B beside our continuum exact, our SPH exact, A and B, and the two counterfactuals: A with η = 0 (A_eta0) and B with each sweep advancing the full dt (B_full)."
    - path: results/tables/table1_hypotheses.csv
      caption: "Table I hypotheses: each candidate's largest and rms deviation from each of the paper's columns, per K."

- id: two-streams
  title: "Two streams (Figs 1 and 2)"
  paragraphs:
    - >-
      A dust stream (v = 0.5) moves through a gas stream (v = 1.5), both with ρ = 1 and ρ̂ = 0.5, 50
      particles each in [−1, 1] (the paper gives the spacing 0.04 and h = 0.06 but not the extent; we
      keep Table I's), the dust staggered half a spacing from the gas, free ends, dt = 0.003. The
      centre-of-mass velocity is {{ m.two_streams.v_centre_of_mass | fmt(3) }}.
      At K = 10 the interior velocities after 15 steps are {{ m.two_streams.K10_backward_euler_v_gas_final | fmt(4) }}
      (gas) and {{ m.two_streams.K10_backward_euler_v_dust_final | fmt(4) }} (dust) with BE, within
      {{ m.two_streams.K10_backward_euler_err_vs_exact | fmt(2) }} of the exact solution of the SPH system.
      The remaining relative velocity, {{ m.two_streams.K10_exact_dv_final | fmt(3) }}, is larger than the
      continuum's {{ m.two_streams.K10_continuum_dv_final | fmt(3) }} because the streams slide through each
      other: the dust starts half a spacing from the gas, so after half a spacing of relative motion each
      dust particle passes a gas particle, where the η-clipped pair force vanishes, and the SPH relaxation
      rate averages below K(1/ρ̂_g + 1/ρ̂_d).
    - >-
      At K = 1000 the transition is rapid: after one BE step the interior velocities are within
      {{ m.two_streams.K1000_backward_euler_dev_from_1_step1 | fmt(2) }} of 1.0. The two-stage scheme is
      *not* more accurate there: its first-step error is {{ m.two_streams.K1000_two_stage_dev_from_1_step1 | fmt(2) }}
      and its error over the 15 steps {{ m.two_streams.K1000_ts_over_be_error | fmt(3) }} times BE's. The cause is not
      (4.4) turning negative: although λ_max dt = {{ (m.two_streams.K1000_lambda_max * 0.003) | fmt(3) }}, the largest b of
      one pair in one sweep is {{ m.two_streams.K1000_pair_b_max_per_sweep | fmt(3) }}, below the 2.5 where (4.4)
      changes sign. It is the gas-major pair splitting: taken nearest first (drag.order = distance) the same two
      runs give a two-stage error {{ m.two_streams.K1000_ts_over_be_error_cf | fmt(2) }} times BE's, so the paper's
      "always much higher" holds in that order and fails in ours (claim two-streams-two-stage: explained).
      At K = 10 the two-stage interior mean velocities are {{ (1.0 / m.two_streams.K10_ts_over_be_error) | fmt(3) }} times
      closer to the exact SPH solution than BE's (the interior: the free edges are excluded from both).
    - >-
      Explicit Euler at the same dt: the largest eigenvalue of the SPH drag matrix is
      λ_max = {{ m.two_streams.K1000_lambda_max | fmt(4) }} at K = 1000, so forward Euler is stable
      only for dt < 2/λ_max = {{ m.two_streams.K1000_explicit_dt_limit_sph | fmt(3) }} (the continuum
      0.5/K = {{ m.two_streams.K1000_explicit_dt_limit_continuum | fmt(3) }}); dt = 0.003 is
      {{ m.two_streams.K1000_dt_over_explicit_limit_sph | fmt(3) }} times that limit, the paper's "6 times".
      Run at dt = 0.003 it diverges at step {{ m.two_streams.K1000_explicit_diverged_step }}
      ({{ m.two_streams.K1000_explicit_reason }}). Total momentum is conserved to a relative
      {{ m.two_streams.momentum_drift_max | fmt(2) }} over every run.
  figures:
    - path: results/figures/two_streams_K10.svg
      caption: "Fig. 1 regenerated: K = 10, velocities against x after steps 1, 3, 7, 15, BE (top) and two-stage (bottom)."
    - path: results/figures/two_streams_K1000.svg
      caption: "Fig. 2 regenerated: K = 1000, as Fig. 1."
  tables:
    - path: results/tables/two_streams_K.csv
      caption: "The two streams at every K of the configuration (workflow config drag.two_streams.K; add one with --config, see the README): λ_max dt, the largest pair b of one sweep, the errors of BE and two-stage against the exact SPH solution and their ratio, BE after one step, and dt over the explicit limit."
