# Speed against accuracy (issue 6), the benchmark: time per step against N in 1D and 3D, the threaded
# colour-group sweep, the symmetric order, against a single-core gcc -O3 C loop (dustysph bench drag:
# src/dustysph/bench.py; dustysph.studies.performance, drawn by dustysph.plots.performance). Not a set of
# case runs: the benchmark builds its lattices itself (the 1D one from cases/two_streams.yaml). Its
# timings are published: it runs alone, and the colour-group sweep may use every core (numba threads).
order: 106               # its report section's place among the declared studies
description: "Time per step against N (1D to 1e6, 3D to 1e5 per phase), threads, the C loop (dustysph bench drag)."
measure: dustysph.studies.performance
plots: dustysph.plots.performance
cases: [cases/two_streams.yaml]
tables: [scaling]
figures: {scaling: {}}
resources:
  # the published timings: run alone (every core); the colour-group sweep may use them all
  exclusive: true
  threads_env: {OMP_NUM_THREADS: threads, OPENBLAS_NUM_THREADS: 1, NUMBA_NUM_THREADS: threads}
  mem_mb: 3000
config:
  # dustysph bench drag at each N (particles per phase): medians of `repeat` samples, each the
  # mean of `steps_per_sample` steps (small N: many steps, so a sample is well above the clock's grain)
  n: [1000, 10000, 100000, 1000000]
  scheme: two_stage
  sweeps: 2
  K: 1000.0
  # keyed by N as text (the case reader takes string keys only, as JSON does)
  repeat: {"1000": 7, "10000": 7, "100000": 5, "1000000": 5}
  steps_per_sample: {"1000": 50, "10000": 10, "100000": 1, "1000000": 1}
  coloured_up_to: 1000000       # the numpy colour-group sweep is measured up to this N
  three_d:                      # --dim 3: periodic cubic lattices, round(N^(1/3))^3 per phase, h = 1.2 dp
    n: [1000, 10000, 100000]    # 1e6 per phase (58M pairs, ~7 GB) only by hand: dustysph bench drag --dim 3 --n 1e6
    repeat: {"1000": 7, "10000": 5, "100000": 3}
    steps_per_sample: {"1000": 20, "10000": 2, "100000": 1}
  symmetric:                    # --order symmetric (issue 14: forward, then the same pairs backward) against
    n: 100000                   # gas-major, the same step one after the other (a few hundredths of a second each)
    repeat: 7
  colour_threads:               # --order colour --threads T against one thread, at the largest 1D N
    n: 1000000
    threads: 2
    repeat: 5
  goals:                        # the speed issue's goals, and the earlier quality bars
    step_over_sweeps: 2.0       # a whole 1D step at the largest N, at most this many times its sweeps
    spread: 0.2                 # ... with (max - min) / median of the step samples below this
    pair_finding_over_sweeps_3d: 3.0   # 3D, largest N
    step_over_sweeps_3d: 5.0
    thread_speedup: 1.5         # the colour-group sweep on `threads` threads against one
    slope_tolerance: 0.05       # log-log slope of time per step against N within 1 +- this
    rate_ratio_to_c: 0.8        # our sweep's rate over the gcc -O3 loop's, at the largest N
config_schema:
  type: object
  additionalProperties: false
  required: [n, scheme, sweeps, K, repeat, steps_per_sample, coloured_up_to, three_d, symmetric, colour_threads, goals]
  $defs:
    count: {type: integer, minimum: 1}
    per_n: {type: object, propertyNames: {pattern: "^[1-9][0-9]*$"}, additionalProperties: {type: integer, minimum: 1}}   # N -> a count
  properties:
    n: {type: array, items: {$ref: "#/$defs/count"}, minItems: 1}
    scheme: {enum: [explicit, backward_euler, two_stage, exponential]}
    sweeps: {$ref: "#/$defs/count"}
    K: {type: number, exclusiveMinimum: 0}
    repeat: {$ref: "#/$defs/per_n"}
    steps_per_sample: {$ref: "#/$defs/per_n"}
    coloured_up_to: {$ref: "#/$defs/count"}
    three_d:
      type: object
      additionalProperties: false
      required: [n, repeat, steps_per_sample]
      properties:
        n: {type: array, items: {$ref: "#/$defs/count"}}
        repeat: {$ref: "#/$defs/per_n"}
        steps_per_sample: {$ref: "#/$defs/per_n"}
    symmetric:
      type: object
      additionalProperties: false
      required: [n, repeat]
      properties: {n: {$ref: "#/$defs/count"}, repeat: {$ref: "#/$defs/count"}}
    colour_threads:
      type: object
      additionalProperties: false
      required: [n, threads, repeat]
      properties: {n: {$ref: "#/$defs/count"}, threads: {$ref: "#/$defs/count"}, repeat: {$ref: "#/$defs/count"}}
    goals: {type: object, additionalProperties: {type: number, exclusiveMinimum: 0}}
report:
  - id: performance-fast-sweep
    title: "A fast sweep, and the benchmark"
    paragraphs:
      - >-
        The pair-by-pair update is sequential. Two ways to make it fast were built and measured on the
        two-stream lattice: (a) an edge colouring of the bipartite gas–dust pair graph with exactly $\Delta$
        colours ($\Delta$ = {{ m.performance.max_degree }} here, {{ m.performance.colours }} colours used; alternating-path method,
        König's theorem), whose colour groups numpy updates at once, exactly a sequential sweep in the
        colour order (largest difference {{ m.performance.coloured_max_abs_difference | fmt(2) }}); (b) the loop
        compiled by numba, the same arithmetic in the same order as the Python oracle. At
        $N$ = {{ m.performance.n_max | fmt(2) }} per phase ({{ m.performance.n_pairs_max | fmt(3) }} pairs) the compiled sweep does
        {{ m.performance.pair_updates_per_s | fmt(3) }} pair updates per second, {{ m.performance.ratio_to_reference_c | fmt(3) }}
        times a single-core C loop compiled with gcc -O3 in the same run
        ({{ m.performance.reference_c_pair_updates_per_s | fmt(3) }}/s, identical results to
        {{ m.performance.reference_c_max_abs_difference | fmt(2) }}); the numpy colour sweep does
        {{ m.performance.coloured_pair_updates_per_s | fmt(3) }}/s, {{ m.performance.coloured_over_reference_c | fmt(2) }} of C,
        and its colouring costs {{ m.performance.colouring_seconds_max_n | fmt(2) }} s. So the compiled loop is the
        fast path (numba an optional extra; without it the Python loop runs, and the colour order with the
        numpy sweep is the vectorised alternative).
      - >-
        A whole drag-only step at $N$ = {{ m.performance.n_max | fmt(2) }} takes {{ m.performance.seconds_per_step_max_n | fmt(3) }} s:
        sweeps {{ m.performance.sweeps_seconds_max_n | fmt(3) }} s, pair finding (a compiled sorted search)
        {{ m.performance.pair_finding_seconds_max_n | fmt(3) }} s ({{ m.performance.pair_finding_in_sweeps_max_n | fmt(2) }} sweeps' worth),
        coefficients (3.3) {{ m.performance.coefficients_seconds_max_n | fmt(3) }} s; the per-step overhead beyond the
        sweeps is {{ m.performance.overhead_seconds_per_step_max_n | fmt(3) }} s ({{ m.performance.overhead_in_sweeps_max_n | fmt(2) }}
        sweeps' worth). Time per step against $N$ = 10³ … 10⁶ has a log–log slope of
        {{ m.performance.slope_seconds_per_step | fmt(3) }} (sweeps alone {{ m.performance.slope_sweeps | fmt(3) }}). All of these are timings of
        the machine that ran the workflow; `dustysph bench drag --n 1e6` repeats them.
      - >-
        The whole step against its sweeps (medians of {{ m.performance.repeat_max_n }} steps; the timing rules run
        alone). In 1D at $N$ = {{ m.performance.n_max | fmt(2) }} a step costs {{ m.performance.step_over_sweeps_max_n | fmt(3) }}
        times its sweeps (bar: at most 2), its samples {{ (m.performance.seconds_per_step_spread_max_n * 100) | fmt(2) }} % apart
        (bar: under 20 %): nothing is allocated per step, the model's reused storage holding
        {{ (m.performance.pair_storage_bytes_max_n / 1e6) | fmt(3) }} MB against {{ (m.performance.pair_list_bytes_max_n / 1e6) | fmt(3) }} MB
        for one pair list. In 3D (periodic lattice, {{ m.performance.n_max_3d }} particles per phase,
        {{ m.performance.pairs_per_particle_3d | fmt(3) }} pairs each) the compiled cell-list search costs
        {{ m.performance.pair_finding_over_sweeps_max_n_3d | fmt(3) }} times the sweeps (bar: at most 3) and the whole step
        {{ m.performance.step_over_sweeps_max_n_3d | fmt(3) }} times (bar: at most 5); time per step against $N$ has slope
        {{ m.performance.slope_seconds_per_step_3d | fmt(3) }} in 3D up to that $N$ (1e6 per phase: `dustysph bench drag --dim 3 --n 1e6`).
        {% if m.performance.thread_speedup is not none %}The colour-group sweep on {{ m.performance.threads }} threads runs
        {{ m.performance.thread_speedup | fmt(3) }} times as fast as on one at $N$ = {{ m.performance.n_threads_row | fmt(2) }},
        with the same velocities (largest difference {{ m.performance.threads_max_abs_difference | fmt(2) }}). The thread
        count is chosen call by call from the sweep's own timings, so that a loaded machine, where a thread held off its
        core stalls every colour group, falls back to one thread: it kept {{ m.performance.threads_chosen }} here, and
        every call forced onto {{ m.performance.threads }} threads ran {{ m.performance.forced_thread_speedup | fmt(3) }}
        times as fast as one (under a competing process: `dustysph bench drag --order colour --threads 2 --compete 1`). Its colouring
        costs {{ m.performance.colour_ordering_seconds | fmt(2) }} s a step. Its accuracy, a different sweep order from
        gas-major, is on the work–precision charts (open markers).{% else %}The colour-group sweep on threads was not
        measured: the machine that ran the workflow offered one thread.{% endif %}
    figures:
      - {path: results/figures/scaling.svg, caption: "Time per step and its pieces against $N$ (left) and pair updates per second (right): ours, the gcc -O3 loop, the numpy colour sweep."}
    tables:
      - {path: results/tables/scaling.csv, caption: "The benchmark at each $N$ (JSON fields of dustysph bench drag)."}
