# Speed against accuracy (issue 6), stability where methods fail: the explicit Euler boundary by
# bisection on dt in real runs, the two-stage amplification (4.4) in runs of one gas-dust pair, and
# explicit against implicit at the paper's dt (dustysph.studies.stability, drawn by
# dustysph.plots.stability). The bisections and the one-pair runs are computations on cases, not a set
# of runs: their parameters are under config; the runs at the same dt are the runs below. The Courant
# limit on the wave is stability_courant; both are in this section of the report.
order: 102               # its report section's place among the declared studies
description: "Stability: the explicit Euler boundary, the two-stage negative amplification, explicit against implicit at one dt."
measure: dustysph.studies.stability
plots: dustysph.plots.stability
case: cases/two_streams.yaml
cases: [cases/single_dust.yaml, cases/two_streams.yaml]
tables: [stability_explicit_bisection, stability_two_stage_one_pair, stability_two_stage_oscillation,
         stability_same_dt_K1000]
figures: {stability_two_stage: {}, stability_explicit: {}}
resources:
  # one BLAS thread per job (threads: 1); the dense eigen-solves here are small
  threads_env: {OMP_NUM_THREADS: threads, OPENBLAS_NUM_THREADS: threads}
grids:
  # Explicit against implicit at the paper's dt on two streams, K = 1000 (divergence is data), each run
  # to the case's own end time, 15 steps of dt = 0.003 (first and last frames); labelled as its metrics.
  same_dt:
    label: "{run}"
    set: {drag.K: 1000, time.steps: null, time.t_end: 0.045, output.every: 1000000}
    axes:
      run:
        values:
          explicit_x1_dt0p003: {drag.scheme: explicit, drag.sweeps: 1, time.dt: 0.003}
          explicit_x6_dt0p003: {drag.scheme: explicit, drag.sweeps: 6, time.dt: 0.003}
          explicit_x7_dt0p003: {drag.scheme: explicit, drag.sweeps: 7, time.dt: 0.003}
          explicit_x1_dt0p0005: {drag.scheme: explicit, drag.sweeps: 1, time.dt: 0.0005}
          explicit_x1_dt0p000375: {drag.scheme: explicit, drag.sweeps: 1, time.dt: 0.000375}
          backward_euler_x2_dt0p003: {drag.scheme: backward_euler, drag.sweeps: 2, time.dt: 0.003}
          two_stage_x2_dt0p003: {drag.scheme: two_stage, drag.sweeps: 2, time.dt: 0.003}
          exact_be_x1_dt0p003: {drag.scheme: exact_be, drag.sweeps: 1, time.dt: 0.003}
          exact_x1_dt0p003: {drag.scheme: exact, drag.sweeps: 1, time.dt: 0.003}
robustness:
  # Robustness of the explicit-limit claims: the K = 1000 boundary (part explicit_two_streams_K1000)
  # rerun at h/dx -+ 0.1 (h = 0.06 -+ 0.004): the boundary depends on h/dx through the kernel sums of A.
  # A few seconds each: one job.
  split: false
  variations:
    h_minus: {kernel.h_factor: {add: -0.1}}
    h_plus: {kernel.h_factor: {add: 0.1}}
    # the h/dx scan (the claims' scans) besides the case's 1.5: a value, so a run that fixes h keeps it
    h1p0: {kernel.h_factor: 1.0}
    h1p2: {kernel.h_factor: 1.2}
    h2p0: {kernel.h_factor: 2.0}
  runs: {default: [explicit_two_streams_K1000]}
  labels: {h_minus: "$h/\\Delta x - 0.1$", h_plus: "$h/\\Delta x + 0.1$", h1p0: "$h/\\Delta x = 1$", h1p2: "$h/\\Delta x = 1.2$", h2p0: "$h/\\Delta x = 2$"}
config:
  explicit:
    # bisection on dt of real runs (drag_only, positions moving) with explicit Euler
    cases:
      - {name: two_streams_K1000, case: cases/two_streams.yaml, set: {drag.K: 1000}}
      - {name: two_streams_K10, case: cases/two_streams.yaml, set: {drag.K: 10}}
      - {name: single_dust_K1, case: cases/single_dust.yaml, set: {drag.K: 1}}
    steps: 200                  # a run of this many steps that does not diverge is stable
    bisections: 10              # the dt bracket [0, 4/lambda_max] shrinks to 2^-10 of its width
  two_stage:
    # one gas-dust pair: the dust particle at x0 = 0.01 sees only the gas particle at 0.02
    case: cases/single_dust.yaml
    set: {kernel.h_factor: 0.3, scene.x0: 0.01, drag.sweeps: 1, time.steps: 1}
    b: [0.25, 0.5, 1.0, 1.5, 2.0, 2.25, 2.4, 2.6, 2.75, 3.0, 4.0, 6.0, 8.0, 10.0, 20.0]
    oscillation_b: 4.0          # a longer run at this b shows the sign flipping every step
    oscillation_steps: 8
config_schema:
  type: object
  additionalProperties: false
  required: [explicit, two_stage]
  $defs:
    case: {enum: [cases/single_dust.yaml, cases/two_streams.yaml]}   # the declared cases
  properties:
    explicit:
      type: object
      additionalProperties: false
      required: [cases, steps, bisections]
      properties:
        cases:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [name, case, set]
            properties:
              name: {type: string, pattern: "^[A-Za-z0-9_]+$"}
              case: {$ref: "#/$defs/case"}
              set: {type: object, required: [drag.K]}
        steps: {type: integer, minimum: 1}
        bisections: {type: integer, minimum: 1}
    two_stage:
      type: object
      additionalProperties: false
      required: [case, set, b, oscillation_b, oscillation_steps]
      properties:
        case: {$ref: "#/$defs/case"}
        set: {type: object}
        b: {type: array, items: {type: number, exclusiveMinimum: 0}}
        oscillation_b: {type: number, exclusiveMinimum: 0}
        oscillation_steps: {type: integer, minimum: 1}
report:
  - id: performance-stability
    title: "Stability where methods fail"
    paragraphs:
      - >-
        Explicit Euler, bisection on $\mathrm{d}t$ in real two-stream runs (200 steps, positions moving; a run is
        unstable when the runner records a divergence, including any growth of the kinetic energy, which
        drag alone must dissipate): at $K$ = 1000 the boundary is $\mathrm{d}t\,K$ = {{ m.stability.two_streams_K1000_dtK_measured | fmt(4) }}
        against the paper's 0.5 and the exact $2K/\lambda_\mathrm{max}$ = {{ m.stability.two_streams_K1000_dtK_theory_sph | fmt(4) }}
        of the SPH drag matrix ($\lambda_\mathrm{max}$ = {{ m.stability.two_streams_K1000_lambda_max | fmt(4) }}). The paper's rule is
        {{ ((1 - m.stability.two_streams_K1000_paper_over_theory) * 100) | fmt(2) }} % conservative; its $\mathrm{d}t$ = 0.003 is
        {{ m.stability.two_streams_K1000_paper_dt_over_measured_limit | fmt(3) }} times the measured limit
        (the paper: 6). At $K$ = 10 the measured boundary is {{ m.stability.two_streams_K10_dtK_measured | fmt(4) }}
        ({{ m.stability.two_streams_K10_measured_over_theory | fmt(4) }} × $2K/\lambda_\mathrm{max}$: at $\mathrm{d}t$ ≈ 0.05 the 200 steps
        last 10 time units and the free ends of the lattice spread, so $A$ changes). For the single dust
        particle ($K$ = 1) the boundary is $\mathrm{d}t\,K$ = {{ m.stability.single_dust_K1_dtK_measured | fmt(3) }}, the
        exact {{ m.stability.single_dust_K1_dtK_theory_sph | fmt(3) }}: $0.5/K$ is a rule for the two streams
        only, the light dust particle relaxing {{ m.stability.single_dust_K1_paper_over_theory | fmt(3) }} times faster.
      - >-
        The two-stage scheme's amplification (4.4) is negative for $b$ > 2.5, shown in runs of one gas–dust
        pair (the Table I case with $h = 0.3\,\mathrm{d}p$ and the dust at $x$ = 0.01, so that it sees exactly one gas
        particle; one sweep): the measured ratio of the pair's relative velocity over one step equals (4.4)
        to {{ m.stability.one_pair_max_abs_diff_from_4p4 | fmt(2) }} and BE's (4.6) to
        {{ m.stability.one_pair_max_abs_diff_from_4p6 | fmt(2) }}; it changes sign at
        $b$ = {{ m.stability.two_stage_sign_change_b_measured | fmt(6) }} and reaches
        {{ m.stability.two_stage_min_ratio | fmt(3) }} at $b$ = {{ m.stability.two_stage_min_ratio_b | fmt(2) }}
        (the minimum of (4.4) is {{ m.stability.two_stage_min_ratio_theory | fmt(4) }}). At $b$ = 4 the pair's
        relative velocity flips sign at {{ m.stability.oscillation_sign_flips }} of {{ m.stability.oscillation_steps }}
        steps while decaying; BE stays positive. Stable, then, but oscillating: with $n$ sweeps each sub-step
        has $b/n$, which is why more sweeps tame it.
      - >-
        Explicit against implicit at the same $\mathrm{d}t$, two streams at $K$ = 1000 (table "same $\mathrm{d}t$"): explicit Euler
        at $\mathrm{d}t$ = 0.003 diverges at step {{ m.stability.same_dt_explicit_x1_dt0p003_diverged_step }}
        (recorded as data); with 6 substeps ($\mathrm{d}t\,K$ = 0.5 per substep, just below its measured limit {{ m.stability.two_streams_K1000_dtK_measured | fmt(3) }}) it survives
        but is still ringing (error {{ m.stability.same_dt_explicit_x6_dt0p003_error | fmt(2) }} at the end), with
        7 it is at {{ m.stability.same_dt_explicit_x7_dt0p003_error | fmt(2) }}; BE, two-stage (two sweeps) and
        exact backward Euler at $\mathrm{d}t$ = 0.003 end within {{ m.stability.same_dt_backward_euler_x2_dt0p003_error | fmt(2) }},
        {{ m.stability.same_dt_two_stage_x2_dt0p003_error | fmt(2) }} and {{ m.stability.same_dt_exact_be_x1_dt0p003_error | fmt(2) }}
        of the exact solution of the frozen system (interior means, final frame).
      - >-
        The Courant limit of the predictor–corrector, measured on the dusty wave (32 particles per phase,
        $h = 1.3\,\mathrm{d}p$; a run of 40 steps is unstable when it diverges or its largest speed grows ten-fold):
        with the drag implicit (two-stage, two sweeps) $\mathrm{d}t\,c/h$ < {{ m.stability_courant.K1_implicit_courant_limit | fmt(3) }}
        at $K$ = 1 and < {{ m.stability_courant.K100_implicit_courant_limit | fmt(3) }} at $K$ = 100. With explicit drag the
        limit is the smaller of that and the drag limit $2/\lambda_\mathrm{max}$ in the same units:
        at $K$ = 1 the drag limit is {{ m.stability_courant.K1_drag_limit_courant | fmt(3) }} and the measured limit
        {{ m.stability_courant.K1_explicit_courant_limit | fmt(3) }} is the Courant one; at $K$ = 100 the drag limit is
        {{ m.stability_courant.K100_drag_limit_courant | fmt(3) }} and the measured
        {{ m.stability_courant.K100_explicit_courant_limit | fmt(3) }} is the drag one
        ({{ m.stability_courant.K100_explicit_over_min_of_limits | fmt(3) }} × the smaller limit; bisection resolution
        {{ m.stability_courant.bisection_resolution | fmt(2) }}). Implicit drag removes the drag limit and
        leaves the Courant limit unchanged.
    figures:
      - {path: results/figures/stability_explicit.svg, caption: "Explicit Euler: the runs of the bisection on $\\mathrm{d}t$, in units of the exact limit $2/\\lambda_\\mathrm{max}$; bars: the paper's $0.5/K$."}
      - {path: results/figures/stability_two_stage.svg, caption: "One gas–dust pair: measured one-step ratio against (4.4), (4.6) and $\\exp(-b)$; right, $b$ = 4 over several steps."}
    tables:
      - {path: results/tables/stability_same_dt_K1000.csv, caption: "Same $\\mathrm{d}t$: explicit against implicit schemes on two streams at $K$ = 1000 (divergence is data)."}
      - {path: results/tables/stability_courant.csv, caption: "Courant limit bisection on the dusty wave, drag implicit and explicit."}
