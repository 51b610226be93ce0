# Fixture claims file: the same format as report/claims/*.yaml. Its metrics (metrics/*.json) are invented
# for the tests; they are no result of the suite.
- id: table1-two-stage-k0p1
  section: drag-one-particle
  statement: The two-stage implicit drag reproduces Table I column A for K = 0.1 at t/dt = 3.
  paper: {value: 0.401, text: "Table I, K = 0.1, t/dt = 3, column A: 0.401"}
  reference: paper
  ours: table1.two_stage_k0p1[1]
  compare: abs
  tolerance: 0.0015
  tolerance_why: The paper prints three decimals (±0.0005); the pair order may move the fourth.
  checked_in: tests/test_drag.py::test_table1_two_stage
  robustness: {none: "a fixture row (the variations are tested in tests/test_claims.py)"}

- id: table1-two-stage-vs-exact
  section: drag-one-particle
  statement: The two-stage scheme follows the exact decay e^(−t/τ) to within its O(b²) step error.
  paper: {value: 0.399, text: "Table I, K = 0.1, t/dt = 3, Exact column: 0.399"}
  reference: theory
  theory: table1.exact_k0p1_step3
  theory_from: {formula: "(5.1) at t = 3 dt"}
  ours: table1.two_stage_k0p1[1]
  compare: rel
  tolerance: 0.02
  tolerance_why: Three steps with b = K dt/ρ̂_j = 0.3 each give 3 × 0.01 b² ≈ 0.3 % (4.4); gas motion adds about 1 %.
  checked_in: tests/test_drag.py::test_two_stage_exact_decay
  robustness: {none: "a fixture row (the variations are tested in tests/test_claims.py)"}

- id: table1-backward-euler-k0p1
  section: drag-one-particle
  statement: Backward Euler gives Table I column B for K = 0.1 at t/dt = 3.
  paper: {value: 0.192, text: "Table I, K = 0.1, t/dt = 3, column B: 0.192"}
  reference: paper
  ours: table1.backward_euler_k0p1[1]
  compare: abs
  tolerance: 0.0015
  tolerance_why: Three printed decimals; BE with dt/2 per sweep is deterministic to 1e-4.
  counterfactual:
    kind: unstated
    changes: layout.gas_placement
    choice: a gas particle on x = 0 (layout.gas_placement = lattice)
    ours: table1.be_lattice_k0p1_step3
  evidence:
    - changes: drag.sweep_dt
      choice: each of the two sweeps uses the full dt instead of dt/2
      ours: table1.be_full_dt_per_sweep_k0p1_step3
  checked_in: tests/test_drag.py::test_table1_backward_euler
  robustness: {none: "a fixture row (the variations are tested in tests/test_claims.py)"}

- id: waves-speed-stated
  section: waves
  statement: With strong drag the sound speed approaches the infinite-drag limit (7.2).
  paper: {value: 0.707, text: "Sect. 7: theory 0.707, SPH 0.712"}
  reference: theory
  theory: waves.c_theory_infinite_drag_stated
  theory_from: {formula: "(7.2) at the stated θ_g, ρ_g, ρ_d"}
  ours: waves.c_measured_stated
  compare: rel
  tolerance: 0.02
  tolerance_why: The paper quotes ±1 % with h/Δx; K = 500 is finite, so allow 2 %.
  checked_in: tests/test_waves.py::test_wave_speed_limit
  robustness: {none: "a fixture row (the variations are tested in tests/test_claims.py)"}

- id: waves-speed-paper
  section: waves
  statement: The SPH wave speed is 0.712.
  paper: {value: 0.712, text: "Sect. 7: SPH 0.712"}
  reference: paper
  ours: waves.c_measured_stated
  compare: rel
  tolerance: 0.01
  tolerance_why: The paper's own ±1 % spread with h/Δx.
  counterfactual:
    kind: unstated
    changes: layout.interleave
    choice: the dust on the gas sites (layout.interleave = coincident)
    ours: waves.c_measured_coincident
  evidence:
    - changes: [gas.theta, dust.rho]
      choice: θ_g = 0.5 and ρ_d = 1, the parameters for which (7.2) is 0.707
      ours: waves.c_measured_paper_parameters
  checked_in: tests/test_waves.py::test_wave_speed_paper_parameters
  robustness: {none: "a fixture row (the variations are tested in tests/test_claims.py)"}

- id: layer-relative-velocity
  section: dust-layer
  statement: Inside the falling layer the gas–dust velocity difference is close to 1.0 (7.6).
  paper: {value: 1.0, text: "Fig. 5: relative velocity close to 1.0 at t = 0.433"}
  reference: theory
  theory: layer.delta_v_theory
  theory_from: {formula: "(7.6) at the layer's parameters"}
  ours: layer.delta_v_t0433
  compare: rel
  tolerance: 0.02
  tolerance_why: Terminal velocity is reached after a few τ = ρ̂_d/K; the layer edges bias the mean by about 1 %.
  checked_in: tests/test_layer.py::test_relative_velocity
  robustness: {none: "a fixture row (the variations are tested in tests/test_claims.py)"}

- id: layer-rear-kink
  section: dust-layer
  statement: The rear of the layer shows a kink of about 4 % in the dust volume fraction.
  paper: {value: 0.04, text: "Fig. 6: a 4 % kink at the rear"}
  reference: paper
  ours: layer.rear_kink
  compare: abs
  tolerance: 0.01
  tolerance_why: Read off a figure; one percentage point.
  checked_in: tests/test_layer.py::test_rear_kink
  robustness: {none: "a fixture row (the variations are tested in tests/test_claims.py)"}
