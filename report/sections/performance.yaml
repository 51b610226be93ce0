# Report sections of issue 6: speed against accuracy (workflow/rules/performance.smk).
- id: performance-work-precision
  title: "Speed against accuracy: work–precision"
  paragraphs:
    - >-
      The paper's case for implicit drag is an efficiency argument, so every drag scheme is charted as
      error against cost. For each scene the drag system is frozen at the initial positions (pairs and
      s_aj of (3.3) fixed), so dv/dt = −A v has the exact solution exp(−A t) v0, computed from the
      eigenmodes of A. Each scheme is then stepped with the library's own drag update to
      t_end = 16 × 0.003 over dt = t_end/2 … t_end/1024: explicit Euler, backward Euler (BE) and the
      two-stage scheme with 1, 2, 4 and 8 sweeps (each sweep dt/n), and the coupled backward Euler
      exact_be (a sparse LU). The error is the largest velocity error over all particles and all
      steps, in units of the initial velocity spread; the cost is the single-core time
      (median step × steps) and, independent of the machine, the pair updates (exact_be counts one
      pass over the pairs per step; its LU is extra). Pairs are taken gas-major.
    - >-
      Cheapest way to an error of 1e-2 and 1e-4, by pair updates (table "work–precision: cheapest"):
      single dust particle at K = 0.1,
      {{ m.work_precision.single_dust_K0p1_cheapest_err1e2_by_updates_method }} and
      {{ m.work_precision.single_dust_K0p1_cheapest_err1e4_by_updates_method }};
      two streams at K = 10, {{ m.work_precision.two_streams_K10_cheapest_err1e2_by_updates_method }}
      and {{ m.work_precision.two_streams_K10_cheapest_err1e4_by_updates_method }}; at K = 1000,
      {{ m.work_precision.two_streams_K1000_cheapest_err1e2_by_updates_method }} for 1e-2 and
      {{ m.work_precision.two_streams_K1000_cheapest_err1e4_by_updates_method }} reaches 1e-4 within
      the dt ladder: the error of the first steps, where λ_max dt is large, dominates the
      whole-trajectory error. Explicit Euler is never the cheapest: at K = 1000 it diverges at every
      dt above its limit and where stable it needs far more work for the same error.
    - >-
      The error splits into time-stepping error (the coupled scheme with the same substeps against the
      exact solution) and pair-splitting error (the sweeps against the coupled scheme); figure
      "split". Measured orders at small dt (table "orders"): BE with two sweeps
      {{ m.work_precision.two_streams_K10_BE_x2_order_time | fmt(3) }} (time-stepping) and
      {{ m.work_precision.two_streams_K10_BE_x2_order_split | fmt(3) }} (splitting) at K = 10;
      the two-stage scheme {{ m.work_precision.two_streams_K10_two_stage_x2_order_time | fmt(3) }} and
      {{ m.work_precision.two_streams_K10_two_stage_x2_order_split | fmt(3) }}: formally first order,
      as (4.4) says (y1 = y0(1 − b + 0.51 b²)), with a time-stepping error
      {{ (m.work_precision.two_streams_K10_BE_x2_error_time_paper_dt / m.work_precision.two_streams_K10_two_stage_x2_error_time_paper_dt) | fmt(2) }}
      times smaller than BE's at the paper's dt. For the two-stage scheme the pair splitting is the
      larger part: at the paper's dt it is {{ m.work_precision.two_streams_K10_two_stage_x2_error_split_paper_dt | fmt(2) }}
      against a time-stepping error of {{ m.work_precision.two_streams_K10_two_stage_x2_error_time_paper_dt | fmt(2) }}
      (K = 10), and {{ m.work_precision.two_streams_K1000_two_stage_x2_error_split_paper_dt | fmt(2) }}
      against {{ m.work_precision.two_streams_K1000_two_stage_x2_error_time_paper_dt | fmt(2) }} at K = 1000.
      So at K = 1000 two-stage with two sweeps (error {{ m.work_precision.two_streams_K1000_two_stage_x2_error_paper_dt | fmt(2) }})
      is less accurate over the first steps than BE with two sweeps
      ({{ m.work_precision.two_streams_K1000_BE_x2_error_paper_dt | fmt(2) }}): its better time stepping
      is lost to the splitting. Checks of the split itself: explicit Euler has no pair splitting
      (largest split error {{ m.work_precision.max_split_error_explicit | fmt(2) }} over its stable runs),
      and exact_be equals the coupled BE ({{ m.work_precision.max_split_error_exact_be | fmt(2) }}).
    - >-
      The wave (figure "dustywave"): the dusty wave at K = {{ m.work_precision_wave.K | fmt(3) }} with
      every term on (predictor–corrector of section 6, 32 particles per phase per wavelength), against
      a run of the same particles with the exact frozen drag at a four times smaller dt (the
      time-stepping and drag error) and, faint, against the exact linear solution (which adds the SPH
      discretisation error, here a floor of {{ m.work_precision_wave.error_floor_linear_theory | fmt(2) }}
      of the amplitude). Explicit drag fails at dt c/h = {{ m.work_precision_wave.explicit_x1_diverged_at_courant | join(", ") }};
      the two-stage scheme with one sweep converges at order {{ m.work_precision_wave.two_stage_x1_order_dt | fmt(2) }},
      with two {{ m.work_precision_wave.two_stage_x2_order_dt | fmt(2) }}. An error of 1e-2 against the
      fine-dt run is reached most cheaply by {{ m.work_precision_wave.cheapest_dt_err1e2_method }} at
      dt c/h = {{ m.work_precision_wave.cheapest_dt_err1e2_courant | fmt(2) }}.
  figures:
    - {path: results/figures/work_precision_single_dust_K0p1.svg, caption: "Work–precision, one dust particle (Table I, K = 0.1): error against time and against pair updates, every scheme over dt = t_end/2 … t_end/1024."}
    - {path: results/figures/work_precision_two_streams_K10.svg, caption: "Work–precision, two streams at K = 10 (Fig. 1)."}
    - {path: results/figures/work_precision_two_streams_K1000.svg, caption: "Work–precision, two streams at K = 1000 (Fig. 2); explicit Euler diverges above its limit (not shown)."}
    - {path: results/figures/work_precision_dustywave_K100.svg, caption: "Work–precision, dusty wave at K = 100, every term on: error against a fine-dt run (faint: against the linear theory)."}
    - {path: results/figures/work_precision_split.svg, caption: "Time-stepping error (solid) and pair-splitting error (dashed) of BE and two-stage with two sweeps, against dt."}
  tables:
    - {path: results/tables/work_precision_cheapest.csv, caption: "Work–precision: the cheapest run reaching each error, by pair updates and by time."}
    - {path: results/tables/work_precision_orders.csv, caption: "Orders: slopes of log error against log dt over the four smallest dt (total, time-stepping, pair-splitting)."}

- id: performance-stability
  title: "Stability where methods fail"
  paragraphs:
    - >-
      Explicit Euler, bisection on dt in real two-stream runs (200 steps, positions moving; a run is
      unstable when the runner records a divergence, including any growth of the kinetic energy, which
      drag alone must dissipate): at K = 1000 the boundary is dt K = {{ m.stability.two_streams_K1000_dtK_measured | fmt(4) }}
      against the paper's 0.5 and the exact 2K/λ_max = {{ m.stability.two_streams_K1000_dtK_theory_sph | fmt(4) }}
      of the SPH drag matrix (λ_max = {{ m.stability.two_streams_K1000_lambda_max | fmt(4) }}). The paper's rule is
      {{ ((1 - m.stability.two_streams_K1000_paper_over_theory) * 100) | fmt(2) }} % conservative; its dt = 0.003 is
      {{ m.stability.two_streams_K1000_paper_dt_over_measured_limit | fmt(3) }} times the measured limit
      (the paper: 6). At K = 10 the measured boundary is {{ m.stability.two_streams_K10_dtK_measured | fmt(4) }}
      ({{ m.stability.two_streams_K10_measured_over_theory | fmt(4) }} × 2K/λ_max: at dt ≈ 0.05 the 200 steps
      last 10 time units and the free ends of the lattice spread, so A changes). For the single dust
      particle (K = 1) the boundary is dt K = {{ m.stability.single_dust_K1_dtK_measured | fmt(3) }}, the
      exact {{ m.stability.single_dust_K1_dtK_theory_sph | fmt(3) }}: 0.5/K is a rule for the two streams
      only, the light dust particle relaxing {{ m.stability.single_dust_K1_paper_over_theory | fmt(3) }} times faster.
    - >-
      The two-stage scheme's amplification (4.4) is negative for b > 2.5, shown in runs of one gas–dust
      pair (the Table I case with h = 0.3 dp and the dust at x = 0.01, so that it sees exactly one gas
      particle; one sweep): the measured ratio of the pair's relative velocity over one step equals (4.4)
      to {{ m.stability.one_pair_max_abs_diff_from_4p4 | fmt(2) }} and BE's (4.6) to
      {{ m.stability.one_pair_max_abs_diff_from_4p6 | fmt(2) }}; it changes sign at
      b = {{ m.stability.two_stage_sign_change_b_measured | fmt(6) }} and reaches
      {{ m.stability.two_stage_min_ratio | fmt(3) }} at b = {{ m.stability.two_stage_min_ratio_b | fmt(2) }}
      (the minimum of (4.4) is {{ m.stability.two_stage_min_ratio_theory | fmt(4) }}). At b = 4 the pair's
      relative velocity flips sign at {{ m.stability.oscillation_sign_flips }} of {{ m.stability.oscillation_steps }}
      steps while decaying; BE stays positive. Stable, then, but oscillating: with n sweeps each sub-step
      has b/n, which is why more sweeps tame it.
    - >-
      Explicit against implicit at the same dt, two streams at K = 1000 (table "same dt"): explicit Euler
      at dt = 0.003 diverges at step {{ m.stability.same_dt_explicit_x1_dt0p003_diverged_step }}
      (recorded as data); with 6 substeps (dt K = 0.5 per substep, just below its measured limit {{ m.stability.two_streams_K1000_dtK_measured | fmt(3) }}) it survives
      but is still ringing (error {{ m.stability.same_dt_explicit_x6_dt0p003_error | fmt(2) }} at the end), with
      7 it is at {{ m.stability.same_dt_explicit_x7_dt0p003_error | fmt(2) }}; BE, two-stage (two sweeps) and
      exact_be at dt = 0.003 end within {{ m.stability.same_dt_backward_euler_x2_dt0p003_error | fmt(2) }},
      {{ m.stability.same_dt_two_stage_x2_dt0p003_error | fmt(2) }} and {{ m.stability.same_dt_exact_be_x1_dt0p003_error | fmt(2) }}
      of the exact solution of the frozen system (interior means, final frame).
    - >-
      The Courant limit of the predictor–corrector, measured on the dusty wave (32 particles per phase,
      h = 1.3 dp; a run of 40 steps is unstable when it diverges or its largest speed grows ten-fold):
      with the drag implicit (two-stage, two sweeps) dt c/h < {{ m.stability_courant.K1_implicit_courant_limit | fmt(3) }}
      at K = 1 and < {{ m.stability_courant.K100_implicit_courant_limit | fmt(3) }} at K = 100. With explicit drag the
      limit is the smaller of that and the drag limit 2/λ_max in the same units:
      at K = 1 the drag limit is {{ m.stability_courant.K1_drag_limit_courant | fmt(3) }} and the measured limit
      {{ m.stability_courant.K1_explicit_courant_limit | fmt(3) }} is the Courant one; at K = 100 the drag limit is
      {{ m.stability_courant.K100_drag_limit_courant | fmt(3) }} and the measured
      {{ m.stability_courant.K100_explicit_courant_limit | fmt(3) }} is the drag one
      ({{ m.stability_courant.K100_explicit_over_min_of_limits | fmt(3) }} × the smaller limit; bisection resolution
      {{ m.stability_courant.bisection_resolution | fmt(2) }}). Implicit drag removes the drag limit and
      leaves the Courant limit unchanged.
  figures:
    - {path: results/figures/stability_explicit.svg, caption: "Explicit Euler: the runs of the bisection on dt, in units of the exact limit 2/λ_max; bars: the paper's 0.5/K."}
    - {path: results/figures/stability_two_stage.svg, caption: "One gas–dust pair: measured one-step ratio against (4.4), (4.6) and exp(−b); right, b = 4 over several steps."}
  tables:
    - {path: results/tables/stability_same_dt_K1000.csv, caption: "Same dt: explicit against implicit schemes on two streams at K = 1000 (divergence is data)."}
    - {path: results/tables/stability_courant.csv, caption: "Courant limit bisection on the dusty wave, drag implicit and explicit."}

- id: performance-sweeps
  title: "Sweeps and pair order"
  paragraphs:
    - >-
      At infinite drag every pair update sets the pair to its centre-of-mass velocity (3.10), so only the
      pair graph and the order count. Measured with the library's sweep (BE at K = 1e16) on a periodic
      lattice of alternating gas and dust, uniform streams, reduction factor = |Δv before|/|Δv after| over
      the middle half of the lattice. Nearest-neighbour coupling (two pairs per particle), gas-major:
      two sweeps reduce Δv by {{ m.sweeps.nearest_gas_major_sweeps2_reduction | fmt(4) }}; the chain
      calculation gives exactly {{ m.sweeps.nn_theory_reduction_two_sweeps | fmt(4) }} (each sweep multiplies Δv by
      {{ m.sweeps.nn_theory_factor_one_sweep | fmt(4) }}: it overshoots). This is the paper's "factor close to 10".
      Dust-major and distance order give the same on this chain; a random order gives a median of
      {{ m.sweeps.nearest_random_sweeps2_reduction | fmt(3) }}; the colour order (all pairs of a perfect
      matching first) equalises uniform streams in one sweep.
    - >-
      With the paper's h = 1.5 dp ({{ m.sweeps.real_pairs_per_particle | fmt(2) }} pairs per particle) the result
      depends strongly on the order: gas-major (and dust-major) reduce Δv only by
      {{ m.sweeps.real_gas_major_sweeps2_reduction | fmt(3) }} in two sweeps, because each particle meets its
      far neighbours on one side last and passes the difference along; by distance (nearest pairs first)
      {{ m.sweeps.real_distance_sweeps2_reduction | fmt(3) }}, random {{ m.sweeps.real_random_sweeps2_reduction | fmt(3) }}
      (median of 8 seeds, at least {{ m.sweeps.real_random_sweeps2_reduction_min | fmt(3) }}). The paper's order is
      not stated; our cases use gas-major, the worst of these, so the "close to 10" holds only in the other orders
      (claim perf-two-sweeps-tenfold-real: explained by the order).
    - >-
      What "two sweeps are satisfactory" means in numbers (table "satisfactory"): the largest error over
      every step at the paper's dt against the exact solution of the SPH system, per scene. Two-stage, two
      sweeps: Table I K = 0.01 {{ m.sweeps.single_dust_K0p01_two_stage_error_sweeps2 | fmt(2) }},
      K = 0.1 {{ m.sweeps.single_dust_K0p1_two_stage_error_sweeps2 | fmt(2) }},
      K = 1 {{ m.sweeps.single_dust_K1_two_stage_error_sweeps2 | fmt(2) }}; two streams K = 10
      {{ m.sweeps.two_streams_K10_two_stage_error_sweeps2 | fmt(2) }}, K = 1000
      {{ m.sweeps.two_streams_K1000_two_stage_error_sweeps2 | fmt(2) }} (BE:
      {{ m.sweeps.two_streams_K1000_backward_euler_error_sweeps2 | fmt(2) }}). {{ m.sweeps.two_stage_two_sweeps_scenes_satisfactory }}
      of {{ m.sweeps.two_stage_scenes }} scenes are within 1 % of the velocity spread at every step; at K = 1000
      the first step leaves {{ m.sweeps.two_streams_K1000_two_stage_error_sweeps2 | fmt(2) }} of the spread, and by
      the last frame every scene is within {{ m.sweeps.two_stage_two_sweeps_error_final_max_over_scenes | fmt(2) }}.
      The claim is about every step, so it is not reproduced; with the pairs taken nearest first the largest
      error over every step and scene falls to {{ m.sweeps.two_stage_two_sweeps_error_max_over_scenes_cf | fmt(2) }},
      still above 1 %. Going from two to eight sweeps
      cuts the two-stream K = 10 error by a factor {{ m.sweeps.two_streams_K10_two_stage_two_over_eight | fmt(2) }}, at four
      times the cost. For the wave see the work–precision section: its error is dominated by the
      pressure stepping, not by the sweeps.
  figures:
    - {path: results/figures/sweeps_orders.svg, caption: "Infinite drag: remaining velocity difference after n sweeps, every pair order; left nearest neighbours (dotted: 3⁻ⁿ), right h = 1.5 dp; band: 8 random orders."}
  tables:
    - {path: results/tables/sweeps_satisfactory.csv, caption: "Error of 1, 2, 4, 8 sweeps at the paper's dt, every drag scene, with its time-stepping and pair-splitting parts."}

- id: performance-fast-sweep
  title: "A fast sweep, and the benchmark"
  paragraphs:
    - >-
      The pair-by-pair update is sequential. Two ways to make it fast were built and measured on the
      two-stream lattice: (a) an edge colouring of the bipartite gas–dust pair graph with exactly Δ
      colours (Δ = {{ m.performance.max_degree }} here, {{ m.performance.colours }} colours used; alternating-path method,
      König's theorem), whose colour groups numpy updates at once, exactly a sequential sweep in the
      colour order (largest difference {{ m.performance.coloured_max_abs_difference | fmt(2) }}); (b) the loop
      compiled by numba, the same arithmetic in the same order as the Python oracle. At
      N = {{ m.performance.n_max | fmt(2) }} per phase ({{ m.performance.n_pairs_max | fmt(3) }} pairs) the compiled sweep does
      {{ m.performance.pair_updates_per_s | fmt(3) }} pair updates per second, {{ m.performance.ratio_to_reference_c | fmt(3) }}
      times a single-core C loop compiled with gcc -O3 in the same run
      ({{ m.performance.reference_c_pair_updates_per_s | fmt(3) }}/s, identical results to
      {{ m.performance.reference_c_max_abs_difference | fmt(2) }}); the numpy colour sweep does
      {{ m.performance.coloured_pair_updates_per_s | fmt(3) }}/s, {{ m.performance.coloured_over_reference_c | fmt(2) }} of C,
      and its colouring costs {{ m.performance.colouring_seconds_max_n | fmt(2) }} s. So the compiled loop is the
      fast path (numba an optional extra; without it the Python loop runs, and the colour order with the
      numpy sweep is the vectorised alternative).
    - >-
      A whole drag-only step at N = {{ m.performance.n_max | fmt(2) }} takes {{ m.performance.seconds_per_step_max_n | fmt(3) }} s:
      sweeps {{ m.performance.sweeps_seconds_max_n | fmt(3) }} s, pair finding (a compiled sorted search)
      {{ m.performance.pair_finding_seconds_max_n | fmt(3) }} s ({{ m.performance.pair_finding_in_sweeps_max_n | fmt(2) }} sweeps' worth),
      coefficients (3.3) {{ m.performance.coefficients_seconds_max_n | fmt(3) }} s; the per-step overhead beyond the
      sweeps is {{ m.performance.overhead_seconds_per_step_max_n | fmt(3) }} s ({{ m.performance.overhead_in_sweeps_max_n | fmt(2) }}
      sweeps' worth). Time per step against N = 10³ … 10⁶ has a log–log slope of
      {{ m.performance.slope_seconds_per_step | fmt(3) }} (sweeps alone {{ m.performance.slope_sweeps | fmt(3) }}). All of these are timings of
      the machine that ran the workflow; `dustysph bench drag --n 1e6` repeats them.
    - >-
      The whole step against its sweeps (medians of {{ m.performance.repeat_max_n }} steps; the timing rules run
      alone). In 1D at N = {{ m.performance.n_max | fmt(2) }} a step costs {{ m.performance.step_over_sweeps_max_n | fmt(3) }}
      times its sweeps (goal at most 2), its samples {{ (m.performance.seconds_per_step_spread_max_n * 100) | fmt(2) }} % apart
      (goal under 20 %): nothing is allocated per step, the model's reused storage holding
      {{ (m.performance.pair_storage_bytes_max_n / 1e6) | fmt(3) }} MB against {{ (m.performance.pair_list_bytes_max_n / 1e6) | fmt(3) }} MB
      for one pair list. In 3D (periodic lattice, {{ m.performance.n_max_3d }} particles per phase,
      {{ m.performance.pairs_per_particle_3d | fmt(3) }} pairs each) the compiled cell-list search costs
      {{ m.performance.pair_finding_over_sweeps_max_n_3d | fmt(3) }} times the sweeps (goal at most 3) and the whole step
      {{ m.performance.step_over_sweeps_max_n_3d | fmt(3) }} times (goal at most 5); time per step against N has slope
      {{ m.performance.slope_seconds_per_step_3d | fmt(3) }} in 3D up to that N (1e6 per phase: `dustysph bench drag --dim 3 --n 1e6`).
      {% if m.performance.thread_speedup is not none %}The colour-group sweep on {{ m.performance.threads }} threads runs
      {{ m.performance.thread_speedup | fmt(3) }} times as fast as on one at N = {{ m.performance.n_threads_row | fmt(2) }},
      with the same velocities (largest difference {{ m.performance.threads_max_abs_difference | fmt(2) }}); its colouring
      costs {{ m.performance.colour_ordering_seconds | fmt(2) }} s a step. Its accuracy, a different sweep order from
      gas-major, is on the work–precision charts (open markers).{% else %}The colour-group sweep on threads was not
      measured: the machine that ran the workflow offered one thread.{% endif %}
  figures:
    - {path: results/figures/scaling.svg, caption: "Time per step and its pieces against N (left) and pair updates per second (right): ours, the gcc -O3 loop, the numpy colour sweep."}
  tables:
    - {path: results/tables/scaling.csv, caption: "The benchmark at each N (JSON fields of dustysph bench drag)."}

- id: performance-economy
  title: "Model no more than a scene needs"
  paragraphs:
    - >-
      Every case as it stands (table "cases"): the physics switched on, particle counts, steps, drag pair
      updates and wall time on this machine ({{ m.economy.wall_seconds_all_cases | fmt(2) }} s for all
      {{ m.economy.cases | length }} cases). For the cases with checks, the knobs (resolution, dt at a fixed end
      time, sweeps) are tried from the least work up and the first configuration that passes every check
      is the cheapest (table "cheapest"): Table I's test needs {{ m.economy.single_dust_cheapest_n_gas }} gas particles,
      dt × {{ m.economy.single_dust_cheapest_dt_factor | fmt(2) }} and {{ m.economy.single_dust_cheapest_sweeps }} sweep
      ({{ (m.economy.single_dust_cheapest_work_fraction * 100) | fmt(2) }} % of the work); the two streams
      {{ m.economy.two_streams_cheapest_n_gas }} particles per phase, dt × {{ m.economy.two_streams_cheapest_dt_factor | fmt(2) }},
      {{ m.economy.two_streams_cheapest_sweeps }} sweeps ({{ (m.economy.two_streams_cheapest_work_fraction * 100) | fmt(2) }} %);
      the dusty wave {{ m.economy.dustywave_cheapest_n_gas }} per phase, dt × {{ m.economy.dustywave_cheapest_dt_factor | fmt(2) }},
      {{ m.economy.dustywave_cheapest_sweeps }} sweep ({{ (m.economy.dustywave_cheapest_work_fraction * 100) | fmt(2) }} %);
      the dust layer needs its full dt (doubling it diverges) but {{ m.economy.sedimentation_cheapest_sweeps }} sweep
      is enough. Checks use the tolerances of the claims they stand for, read from the claims files.
  tables:
    - {path: results/tables/economy_cases.csv, caption: "Every case: physics on, particle counts, steps, pair updates, wall time."}
    - {path: results/tables/economy_cheapest.csv, caption: "The cheapest configuration passing each case's checks."}
