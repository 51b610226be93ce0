# Report sections of the drag-only tests (Monaghan 1997, section 5).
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
