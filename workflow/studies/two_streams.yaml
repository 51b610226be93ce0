# The two streams of Monaghan (1997), section 5, Figs 1 and 2: a dust stream (v = 0.5) through a gas
# stream (v = 1.5) relaxing to the common velocity 1.0 (cases/two_streams.yaml), measured by
# dustysph.studies.two_streams, drawn by dustysph.plots.two_streams. At every K of the config: BE and
# the two-stage scheme against the exact solution of the SPH system (scheme `exact` = exp(-A dt), the
# reference); the same two with the pairs taken nearest first (the counterfactual of claim
# two-streams-two-stage); explicit Euler at the paper's dt (K = 1000 is past its limit). Add a K with
#   snakemake --cores 2 --config 'two_streams={K: [10, 100, 1000]}'
# Under a second of runs in all.
order: 20                 # its report section's place among the declared studies: after Table I
description: "The two streams (Figs 1 and 2): BE and the two-stage scheme against the exact SPH solution at every K, the counterfactual pair order, and explicit Euler past its limit."
measure: dustysph.studies.two_streams
plots: dustysph.plots.two_streams
case: cases/two_streams.yaml
paper: [drag]                # the paper's reported numbers it reads (src/dustysph/data/)
tables: [two_streams_K, two_streams_frames]   # the table of every K; the particle snapshots the figures draw
figures: {two_streams_K10: {}, two_streams_K1000: {}}   # Fig. 1 and Fig. 2 regenerated (K = 10, 1000)
config:
  K: [10, 1000]           # Fig. 1 and Fig. 2 (both required: the claims and the figures); add any other K > 0
  explicit_K: [1000]      # explicit Euler at the paper's dt: K = 1000 is past its limit (claims explicit-*)
config_schema:
  type: object
  additionalProperties: false
  required: [K, explicit_K]
  properties:
    K:
      type: array
      items: {type: number, exclusiveMinimum: 0}
      uniqueItems: true
      allOf: [{contains: {const: 10}}, {contains: {const: 1000}}]   # Figs 1 and 2, the claims
    explicit_K:
      type: array
      items: {type: number, exclusiveMinimum: 0}
      uniqueItems: true
      contains: {const: 1000}
grids:
  schemes:                # exact = exp(-A dt), the reference
    label: "K{K}_{scheme}"
    axes:
      K: {key: drag.K, values: {config: K}}
      scheme: {key: drag.scheme, values: [backward_euler, two_stage, exact]}
  counterfactual:         # BE and two-stage rerun with this one choice changed: pairs nearest first
    label: "K{K}_{scheme}_cf"   # instead of gas-major (claim two-streams-two-stage); it keeps its own
    set: {drag.order: distance} # order under the pair-order variations (a run's own value wins)
    axes:
      K: {key: drag.K, values: {config: K}}
      scheme: {key: drag.scheme, values: [backward_euler, two_stage]}
  explicit:               # explicit Euler, one sweep, at the paper's dt
    label: "K{K}_explicit"
    set: {drag.scheme: explicit, drag.sweeps: 1}
    axes:
      K: {key: drag.K, values: {config: explicit_K}}
robustness:
  # Every run (K = 10 and 1000, the counterfactual, explicit Euler) and the SPH drag matrix rerun under
  # the pair order, h/dx -+ 0.1 (h = 0.06 -+ 0.004), dt/2 (30 steps to the same time) and 2N. A few
  # seconds in all: one job.
  split: false
  variations:
    order_dust_major: {drag.order: dust_major}
    order_distance: {drag.order: distance}
    order_random: {drag.order: random}
    h_minus: {kernel.h_factor: 1.4}
    h_plus: {kernel.h_factor: 1.6}
    dt_half: {time.dt: 0.0015, time.steps: 30}
    n_double: {gas.n: 100, dust.n: 100}
    # the h/dx scan (the claims' scans) besides the case's 1.5: a value, so a run that fixes h keeps it
    h1p0: {kernel.h_factor: 1.0}
    h1p2: {kernel.h_factor: 1.2}
    h2p0: {kernel.h_factor: 2.0}
  labels: {order_dust_major: "order=dust-major", order_distance: "order=distance", order_random: "order=random",
           h_minus: "$h/\\Delta x - 0.1$", h_plus: "$h/\\Delta x + 0.1$", dt_half: "$\\mathrm{d}t/2$", n_double: "$2N$", h1p0: "$h/\\Delta x = 1$", h1p2: "$h/\\Delta x = 1.2$", h2p0: "$h/\\Delta x = 2$"}
report:
  - id: two-streams
    title: "Two streams (Figs 1 and 2)"
    paragraphs:
      - >-
        A dust stream ($v$ = 0.5) moves through a gas stream ($v$ = 1.5), both with $\rho$ = 1 and $\hat\rho$ = 0.5, 50
        particles each in [−1, 1] (the paper gives the spacing 0.04 and $h$ = 0.06 but not the extent; we
        keep Table I's), the dust staggered half a spacing from the gas, free ends, $\mathrm{d}t$ = 0.003. The
        centre-of-mass velocity is {{ m.two_streams.v_centre_of_mass | fmt(3) }}.
        At $K$ = 10 the interior velocities after 15 steps are {{ m.two_streams.K10_backward_euler_v_gas_final | fmt(4) }}
        (gas) and {{ m.two_streams.K10_backward_euler_v_dust_final | fmt(4) }} (dust) with BE, within
        {{ m.two_streams.K10_backward_euler_err_vs_exact | fmt(2) }} of the exact solution of the SPH system.
        The remaining relative velocity, {{ m.two_streams.K10_exact_dv_final | fmt(3) }}, is larger than the
        continuum's {{ m.two_streams.K10_continuum_dv_final | fmt(3) }} because the streams slide through each
        other: the dust starts half a spacing from the gas, so after half a spacing of relative motion each
        dust particle passes a gas particle, where the $\eta$-clipped pair force vanishes, and the SPH relaxation
        rate averages below $K(1/\hat\rho_\mathrm{g} + 1/\hat\rho_\mathrm{d})$.
      - >-
        At $K$ = 1000 the transition is rapid: after one BE step the interior velocities are within
        {{ m.two_streams.K1000_backward_euler_dev_from_1_step1 | fmt(2) }} of 1.0. The two-stage scheme is
        *not* more accurate there: its first-step error is {{ m.two_streams.K1000_two_stage_dev_from_1_step1 | fmt(2) }}
        and its error over the 15 steps {{ m.two_streams.K1000_ts_over_be_error | fmt(3) }} times BE's. The cause is not
        (4.4) turning negative: although $\lambda_\mathrm{max}\,\mathrm{d}t$ = {{ (m.two_streams.K1000_lambda_max * 0.003) | fmt(3) }}, the largest $b$ of
        one pair in one sweep is {{ m.two_streams.K1000_pair_b_max_per_sweep | fmt(3) }}, below the 2.5 where (4.4)
        changes sign. It is the gas-major pair splitting: taken nearest first (drag.order = distance) the same two
        runs give a two-stage error {{ m.two_streams.K1000_ts_over_be_error_cf | fmt(2) }} times BE's, so the paper's
        "always much higher" holds in that order and fails in ours (claim two-streams-two-stage: {{ claims['two-streams-two-stage'].verdict }}).
        At $K$ = 10 the two-stage interior mean velocities are {{ (1.0 / m.two_streams.K10_ts_over_be_error) | fmt(3) }} times
        closer to the exact SPH solution than BE's (the interior: the free edges are excluded from both).
      - >-
        Explicit Euler at the same $\mathrm{d}t$: the largest eigenvalue of the SPH drag matrix is
        $\lambda_\mathrm{max}$ = {{ m.two_streams.K1000_lambda_max | fmt(4) }} at $K$ = 1000, so forward Euler is stable
        only for $\mathrm{d}t < 2/\lambda_\mathrm{max}$ = {{ m.two_streams.K1000_explicit_dt_limit_sph | fmt(3) }} (the continuum
        $0.5/K$ = {{ m.two_streams.K1000_explicit_dt_limit_continuum | fmt(3) }}); $\mathrm{d}t$ = 0.003 is
        {{ m.two_streams.K1000_dt_over_explicit_limit_sph | fmt(3) }} times that limit, the paper's "6 times".
        Run at $\mathrm{d}t$ = 0.003 it diverges at step {{ m.two_streams.K1000_explicit_diverged_step }}
        ({{ m.two_streams.K1000_explicit_reason }}). Total momentum is conserved to a relative
        {{ m.two_streams.momentum_drift_max | fmt(2) }} over every run.
    figures:
      - path: results/figures/two_streams_K10.svg
        caption: "Fig. 1 regenerated: $K$ = 10, velocities against $x$ after steps 1, 3, 7, 15, BE (top) and two-stage (bottom)."
      - path: results/figures/two_streams_K1000.svg
        caption: "Fig. 2 regenerated: $K$ = 1000, as Fig. 1."
    tables:
      - path: results/tables/two_streams_K.csv
        caption: "The two streams at every $K$ of the configuration (the study's configured $K$; another is added with `snakemake --config 'two_streams={K: [10, 100, 1000]}'`): $\\lambda_\\mathrm{max}\\,\\mathrm{d}t$, the largest pair $b$ of one sweep, the errors of BE and two-stage against the exact SPH solution and their ratio, BE after one step, and $\\mathrm{d}t$ over the explicit limit."
