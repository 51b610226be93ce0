# Speed against accuracy (issue 6): the parameters of the performance studies.
# Each study reads its own section; rules in workflow/rules/performance.smk.
# Everything under one key, so no other topic's configfile can collide with it.
performance:
  work_precision:
    # Drag alone on the case frozen at its initial positions (pairs and s_aj fixed),
    # against its exact solution exp(-A t) v0.  Errors: max over particles and over
    # every step up to t_end, in units of the initial velocity spread.
    t_end: 0.048                  # 16 steps of the paper's dt = 0.003
    steps: [2, 4, 8, 16, 32, 64, 128, 256, 512, 1024]   # dt = t_end / steps
    exact_be_max_steps: 64        # a sparse LU per step (~1 ms): finer dt would cost seconds
    tolerances: [1.0e-2, 1.0e-4]
    paper_steps: 16               # the row at the paper's dt = 0.003
    scenes:
      - {name: single_dust_K0p1, label: "single dust, K = 0.1 (Table I)", case: cases/single_dust.yaml,
         set: {drag.K: 0.1}}
      - {name: two_streams_K10, label: "two streams, K = 10 (Fig. 1)", case: cases/two_streams.yaml,
         set: {drag.K: 10}}
      - {name: two_streams_K1000, label: "two streams, K = 1000 (Fig. 2)", case: cases/two_streams.yaml,
         set: {drag.K: 1000}}
    # The wave: the whole predictor-corrector step (pressure, continuity, drag) against the exact
    # linear solution; its error includes the SPH discretisation, which the dt ladder cannot remove.
    wave:
      name: dustywave_K100
      label: "dusty wave, K = 100"
      case: cases/dustywave.yaml
      set: {drag.K: 100, gas.n: 32, dust.n: 32, time.t_end: 0.5, time.courant: null, output.every: 1}
      steps: [8, 16, 32, 64]           # dt = t_end / steps (dt c / h from 1.5 to 0.19)
      reference_steps: 128             # the same particles, exact frozen drag, dt / 2 of the finest
      methods: [[explicit, 1], [backward_euler, 2], [two_stage, 1], [two_stage, 2], [two_stage, 8], [exact, 1]]

  stability:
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
    same_dt:
      # explicit against implicit at the paper's dt on two streams, K = 1000 (divergence is data)
      case: cases/two_streams.yaml
      set: {drag.K: 1000}
      runs:
        - {scheme: explicit, sweeps: 1, dt: 0.003}
        - {scheme: explicit, sweeps: 6, dt: 0.003}
        - {scheme: explicit, sweeps: 7, dt: 0.003}
        - {scheme: explicit, sweeps: 1, dt: 0.0005}
        - {scheme: explicit, sweeps: 1, dt: 0.000375}
        - {scheme: backward_euler, sweeps: 2, dt: 0.003}
        - {scheme: two_stage, sweeps: 2, dt: 0.003}
        - {scheme: exact_be, sweeps: 1, dt: 0.003}
        - {scheme: exact, sweeps: 1, dt: 0.003}
    courant:
      # the predictor-corrector on the wave: largest stable dt c / h, drag implicit and explicit
      case: cases/dustywave.yaml
      set: {gas.n: 32, dust.n: 32, time.t_end: null, time.steps: 40, output.every: 100000}   # 40 steps: a 10-fold growth is 1.06 per step
      K: [1, 100]
      courant_hi: 3.0             # bisection bracket [0, courant_hi]
      bisections: 6

  sweeps:
    # infinite drag: every pair update sets the pair to its centre-of-mass velocity (3.10)
    case: cases/two_streams.yaml
    set: {gas.n: 64, dust.n: 64, domain.periodic: true, drag.K: 1.0e16, drag.scheme: backward_euler}
    couplings:
      - {name: nearest, label: "nearest neighbours (h = 0.5 dp)", h_factor: 0.5}
      - {name: real, label: "the paper's h = 1.5 dp", h_factor: 1.5}
    orders: [gas_major, dust_major, distance, random, colour]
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

  scaling:
    # dustysph bench drag at each N (particles per phase): medians of `repeat` samples, each the
    # mean of `steps_per_sample` steps (small N: many steps, so a sample is well above the clock's grain)
    n: [1000, 10000, 100000, 1000000]
    scheme: two_stage
    sweeps: 2
    K: 1000.0
    repeat: {1000: 7, 10000: 7, 100000: 5, 1000000: 5}
    steps_per_sample: {1000: 50, 10000: 10, 100000: 1, 1000000: 1}
    coloured_up_to: 1000000       # the numpy colour-group sweep is measured up to this N
    three_d:                      # --dim 3: periodic cubic lattices, round(N^(1/3))^3 per phase, h = 1.2 dp
      n: [1000, 10000, 100000]    # 1e6 per phase (58M pairs, ~7 GB) only by the CLI: dustysph bench drag --dim 3 --n 1e6
      repeat: {1000: 7, 10000: 5, 100000: 3}
      steps_per_sample: {1000: 20, 10000: 2, 100000: 1}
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

  economy:
    # Model no more than a scene needs.  Every case in cases/ is run once as it stands (physics on,
    # particle counts, wall time).  For the cases below, the configurations of the knob lists are
    # tried from the least work (particles x steps, then sweeps) up, and the first one that passes
    # every check is the cheapest.  A check compares a figure of merit of the scene with theory
    # (another figure of merit), with the same configuration run with the exact drag ("exact_scheme")
    # or with the case's own value as it stands ("default"), within the
    # tolerance of the claim it stands for (read from report/claims/*.yaml when the claim is there).
    claims_dir: report/claims
    cases:
      - name: single_dust
        case: cases/single_dust.yaml
        set: {drag.K: 0.1}
        knobs: {resolution: [0.25, 0.5, 1.0], dt: [4.0, 2.0, 1.0], sweeps: [1, 2]}
        checks:
          - {claim: table1-two-stage-accuracy, kind: max_abs_diff, a: [v_dust], b: [v_dust], reference: exact_scheme,
             tolerance: 0.0015, why: "Table I's precision (three decimals plus 0.001), against the exact-drag run"}
      - name: two_streams
        case: cases/two_streams.yaml
        set: {drag.K: 10}
        knobs: {resolution: [0.25, 0.5, 1.0], dt: [4.0, 2.0, 1.0], sweeps: [1, 2]}
        checks:
          - {claim: two-streams-k10, kind: max_abs_diff, a: [v_gas_interior, v_dust_interior],
             b: [v_gas_interior, v_dust_interior], reference: exact_scheme, tolerance: 0.005,
             why: "Fig. 1 (interior velocities) against the exact-drag run"}
      - name: dustywave
        case: cases/dustywave.yaml
        set: {}
        knobs: {resolution: [0.5, 1.0], dt: [2.0, 1.0], sweeps: [1, 2]}
        checks:
          - {kind: rel_diff, a: phase_speed, reference: default, tolerance: 0.01,
             why: "the phase speed to 1 %, the precision the paper gives its wave speed (0.712 against 0.707)"}
      - name: sedimentation
        case: cases/sedimentation.yaml
        set: {}
        knobs: {resolution: [1.0], dt: [2.0, 1.0], sweeps: [1, 2]}
        checks:
          - {claim: sed-relative-velocity, kind: rel_diff, a: delta_v_interior, reference: default,
             tolerance: 0.02, why: "the relative velocity of Fig. 5 as the case gives it, to the claim's tolerance"}
