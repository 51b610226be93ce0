# Speed against accuracy (issue 6), sweeps and pair order: the paper's "two sweeps cut the velocity
# difference ten-fold" at infinite drag, and "two sweeps are satisfactory" in numbers
# (dustysph.studies.sweeps, drawn by dustysph.plots.sweeps). One drag step of a built lattice and the
# frozen drag systems are computations on cases, not runs: their parameters are under config.
order: 104               # its report section's place among the declared studies
description: "Sweeps and pair order at infinite drag; 'two sweeps are satisfactory' in numbers."
measure: dustysph.studies.sweeps
plots: dustysph.plots.sweeps
cases: [cases/single_dust.yaml, cases/two_streams.yaml]
tables: [sweeps_infinite_drag, sweeps_satisfactory]
figures: {sweeps_orders: {}}
resources:
  # one BLAS thread per job (threads: 1); the dense eigen-solves here are small
  threads_env: {OMP_NUM_THREADS: threads, OPENBLAS_NUM_THREADS: threads}
robustness:
  # The pair orders the paper leaves open, in every computation that does not fix its own: the
  # infinite-drag sweeps in the case's order (gas_major; a random order once per seed, as the random
  # order's own) and the satisfactory scenes; the other orders and the counterfactual (pairs nearest
  # first) keep theirs. A few seconds each: one job.
  split: false
  variations:
    order_dust_major: {drag.order: dust_major}
    order_distance: {drag.order: distance}
    order_random: {drag.order: random}
    # the h/dx scan (the claims' scans) besides the case's 1.5: a value, so a run that fixes h keeps it
    h1p0: {kernel.h_factor: 1.0}
    h1p2: {kernel.h_factor: 1.2}
    h2p0: {kernel.h_factor: 2.0}
  labels: {order_dust_major: "order=dust-major", order_distance: "order=distance", order_random: "order=random", h1p0: "$h/\\Delta x = 1$", h1p2: "$h/\\Delta x = 1.2$", h2p0: "$h/\\Delta x = 2$"}
config:
  # infinite drag: every pair update sets the pair to its centre-of-mass velocity (3.10)
  case: cases/two_streams.yaml
  set: {gas.n: 64, dust.n: 64, domain.periodic: true, drag.K: 1.0e16, drag.scheme: backward_euler}
  couplings:
    - {name: nearest, label: "nearest neighbours (h = 0.5 dp)", h_factor: 0.5}
    - {name: real, label: "the paper's h = 1.5 dp", h_factor: 1.5}
  # label -> drag.order; null: the case's own (gas-major), not set, so that a pair-order variation reaches it
  orders: {gas_major: null, dust_major: dust_major, distance: distance, random: random, colour: colour}
  random_seeds: [0, 1, 2, 3, 4, 5, 6, 7]
  sweeps: [1, 2, 3, 4, 8]
  # "two sweeps are satisfactory": error of n sweeps at the paper's dt, every drag scene
  satisfactory_threshold: 1.0e-2   # of the initial velocity spread: what a velocity plot shows
  satisfactory_scenes:
    - {name: single_dust_K0p01, case: cases/single_dust.yaml, set: {drag.K: 0.01}}
    - {name: single_dust_K0p1, case: cases/single_dust.yaml, set: {drag.K: 0.1}}
    - {name: single_dust_K1, case: cases/single_dust.yaml, set: {drag.K: 1}}
    - {name: two_streams_K10, case: cases/two_streams.yaml, set: {drag.K: 10}}
    - {name: two_streams_K1000, case: cases/two_streams.yaml, set: {drag.K: 1000}}
config_schema:
  type: object
  additionalProperties: false
  required: [case, set, couplings, orders, random_seeds, sweeps, satisfactory_threshold, satisfactory_scenes]
  $defs:
    case: {enum: [cases/single_dust.yaml, cases/two_streams.yaml]}   # the declared cases
  properties:
    case: {$ref: "#/$defs/case"}
    set: {type: object}
    couplings:
      type: array
      items:
        type: object
        required: [name, h_factor]
        properties: {name: {type: string, pattern: "^[a-z0-9]+$"}, label: {type: string},
                     h_factor: {type: number, exclusiveMinimum: 0}}
    orders:
      type: object
      propertyNames: {enum: [gas_major, dust_major, distance, random, colour]}
      additionalProperties: {enum: [null, gas_major, dust_major, distance, random, colour]}
    random_seeds: {type: array, items: {type: integer, minimum: 0}, minItems: 1}
    sweeps: {type: array, items: {type: integer, minimum: 1}, contains: {const: 2}}   # the claims' two sweeps
    satisfactory_threshold: {type: number, exclusiveMinimum: 0}
    satisfactory_scenes:
      type: array
      items:
        type: object
        additionalProperties: false
        required: [name, case, set]
        properties: {name: {type: string, pattern: "^[A-Za-z0-9_]+$"}, case: {$ref: "#/$defs/case"},
                     set: {type: object}}
report:
  - id: performance-sweeps
    title: "Sweeps and pair order"
    paragraphs:
      - >-
        At infinite drag every pair update sets the pair to its centre-of-mass velocity (3.10), so only the
        pair graph and the order count. Measured with the library's sweep (BE at $K = 10^{16}$) on a periodic
        lattice of alternating gas and dust, uniform streams, reduction factor = $|\Delta v \text{ before}|/|\Delta v \text{ after}|$ over
        the middle half of the lattice. Nearest-neighbour coupling (two pairs per particle), gas-major:
        two sweeps reduce $\Delta v$ by {{ m.sweeps.nearest_gas_major_sweeps2_reduction | fmt(4) }}; the chain
        calculation gives exactly {{ m.sweeps.nn_theory_reduction_two_sweeps | fmt(4) }} (each sweep multiplies $\Delta v$ by
        {{ m.sweeps.nn_theory_factor_one_sweep | fmt(4) }}: it overshoots). This is the paper's "factor close to 10".
        Dust-major and distance order give the same on this chain; a random order gives a median of
        {{ m.sweeps.nearest_random_sweeps2_reduction | fmt(3) }}; the colour order (all pairs of a perfect
        matching first) equalises uniform streams in one sweep.
      - >-
        With the paper's $h = 1.5\,\mathrm{d}p$ ({{ m.sweeps.real_pairs_per_particle | fmt(2) }} pairs per particle) the result
        depends strongly on the order: gas-major (and dust-major) reduce $\Delta v$ only by
        {{ m.sweeps.real_gas_major_sweeps2_reduction | fmt(3) }} in two sweeps, because each particle meets its
        far neighbours on one side last and passes the difference along; by distance (nearest pairs first)
        {{ m.sweeps.real_distance_sweeps2_reduction | fmt(3) }}, random {{ m.sweeps.real_random_sweeps2_reduction | fmt(3) }}
        (median of 8 seeds, at least {{ m.sweeps.real_random_sweeps2_reduction_min | fmt(3) }}). The paper's order is
        not stated; our cases use gas-major, and no order gives the "close to 10": gas-major and dust-major fall short,
        distance and random overshoot by two orders of magnitude (claim perf-two-sweeps-tenfold-real:
        {{ claims['perf-two-sweeps-tenfold-real'].verdict }}).
      - >-
        What "two sweeps are satisfactory" means in numbers (table "satisfactory"): the largest error over
        every step at the paper's $\mathrm{d}t$ against the exact solution of the SPH system, per scene. Two-stage, two
        sweeps: Table I $K$ = 0.01 {{ m.sweeps.single_dust_K0p01_two_stage_error_sweeps2 | fmt(2) }},
        $K$ = 0.1 {{ m.sweeps.single_dust_K0p1_two_stage_error_sweeps2 | fmt(2) }},
        $K$ = 1 {{ m.sweeps.single_dust_K1_two_stage_error_sweeps2 | fmt(2) }}; two streams $K$ = 10
        {{ m.sweeps.two_streams_K10_two_stage_error_sweeps2 | fmt(2) }}, $K$ = 1000
        {{ m.sweeps.two_streams_K1000_two_stage_error_sweeps2 | fmt(2) }} (BE:
        {{ m.sweeps.two_streams_K1000_backward_euler_error_sweeps2 | fmt(2) }}). {{ m.sweeps.two_stage_two_sweeps_scenes_satisfactory }}
        of {{ m.sweeps.two_stage_scenes }} scenes are within 1 % of the velocity spread at every step; at $K$ = 1000
        the first step leaves {{ m.sweeps.two_streams_K1000_two_stage_error_sweeps2 | fmt(2) }} of the spread, and by
        the last frame every scene is within {{ m.sweeps.two_stage_two_sweeps_error_final_max_over_scenes | fmt(2) }}.
        The claim is about every step, so it is not reproduced; with the pairs taken nearest first the largest
        error over every step and scene falls to {{ m.sweeps.two_stage_two_sweeps_error_max_over_scenes_cf | fmt(2) }},
        still above 1 %. Going from two to eight sweeps
        cuts the two-stream $K$ = 10 error by a factor {{ m.sweeps.two_streams_K10_two_stage_two_over_eight | fmt(2) }}, at four
        times the cost. For the wave see the work–precision section: its error is dominated by the
        pressure stepping, not by the sweeps.
    figures:
      - {path: results/figures/sweeps_orders.svg, caption: "Infinite drag: remaining velocity difference after $n$ sweeps, every pair order; left nearest neighbours (dotted: $3^{-n}$), right $h = 1.5\\,\\mathrm{d}p$; band: 8 random orders."}
    tables:
      - {path: results/tables/sweeps_satisfactory.csv, caption: "Error of 1, 2, 4, 8 sweeps at the paper's $\\mathrm{d}t$, every drag scene, with its time-stepping and pair-splitting parts."}
