# Claims of the falling dust layer (Monaghan 1997, section 7, Figs 4-7), checked by the studies
# sedimentation and sedimentation_walls (workflow/studies/sedimentation.yaml, sedimentation_walls.yaml)
# and, for robustness and convergence, by their robustness blocks: every layer run rerun in each pair
# order, at h/dx -+ 0.1, with equal gas masses, without the viscosity, at dt/2, dt/4, and with 2N
# particles (c dt/h kept at 0.5); the N levels of the convergence order are N/2, N and 2N, all at dt/2.
- id: sed-walls-at-rest
  section: sedimentation-walls
  statement: "With no dust, the isothermal atmosphere (7.8) set up at rest between the rigid walls stays at rest until $t$ = 0.433 (largest gas speed)."
  paper: {value: null, text: "the gas is at rest under gravity in (7.8), between rigid walls (the test's premise)"}
  reference: zero
  ours: sedimentation_walls.hydrostatic_v_max
  compare: abs
  tolerance: 1.0e-5
  tolerance_why: "The only force left on the atmosphere is the kernel-smoothing bias $g((\\mathrm{sinh}\\,u/u)^4 - 1)$ = 6.7e-6, $u = gh/(2c^2)$ (tested to 1e-9); it can drive at most 6.7e-6 × 0.433 = 2.9e-6. 1e-5 leaves a factor three."
  robustness:
    from: robustness_sedimentation_walls
    scans:   # the h/Δx scan: the walls' own h is 2 Δx (h = 2 dp)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}
    variations: [h_minus, h_plus, placement_equal_mass, dt_half, n_double]
    convergence: {dt: [base, dt_half, dt_quarter], N: [n_half_dt_half, dt_half, n_double]}
  checked_in: "study sedimentation_walls; tests/test_sedimentation_walls.py"

- id: sed-momentum-budget
  section: sedimentation-walls
  statement: "The momentum budget closes: change of total momentum = gravity impulse + wall impulse (relative residual, largest over every layer run)."
  paper: {value: null, text: "drag and pressure act pairwise, so linear momentum is conserved (sections 2 and 3)"}
  reference: zero
  ours: sedimentation.momentum_budget_rel_max
  compare: abs
  tolerance: 1.0e-12
  tolerance_why: "Every force except gravity and the ghosts' is a pair force, and the wall impulse is summed from the same midpoint forces that move the particles; only round-off on ~1000 steps of sums of order 10 remains (1e-15 per step)."
  # no convergence order: the residual is round-off at every dt and N
  robustness:
    from: robustness_sedimentation
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_equal_mass, viscosity_off, dt_half, n_double]
  checked_in: "study sedimentation; tests/test_sedimentation_layer.py::test_momentum_budget_closes"

- id: sed-relative-velocity
  section: sedimentation-velocity
  statement: "Fig. 5: at $t$ = 0.433 the relative velocity of gas and dust in the layer is close to the theoretical value 1.0 of (7.6)."
  paper: {value: 1.0, text: "The relative velocity is close to the theoretical value of 1.0"}
  reference: theory
  theory: sedimentation.kynch_delta_v
  theory_from: {formula: "(7.6) with the layer's $\\hat\\theta_\\mathrm{d}$ and $\\rho_\\mathrm{g}$ of (7.8) at its centre"}
  ours: sedimentation.rest_delta_v
  compare: rel
  tolerance: 0.02
  tolerance_why: "From rest the relative velocity relaxes as $1 - e^{-t/\\tau}$, $\\tau = \\hat\\rho_\\mathrm{d}/K$ = 0.1, which still leaves 1.3 % at $t$ = 0.433; 'close to' is read as that plus 0.7 % for the particle scatter."
  evidence:   # was the counterfactual: it changes a rule the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: drag.eta2
      choice: "$\\eta^2 = 10^{-6} h^2$ instead of $0.001\\,h^2$ (the $r^2/(r^2 + \\eta^2)$ clipping of (2.17) nearly removed)"
      ours: sedimentation.rest_eta_small_delta_v
  note: "The excess is the $\\eta$ clipping (the mean drag sum of a dust particle passing the gas lattice is 1/{{ m.sedimentation.eta_bias_sph | fmt(4) }} of $K$); with $\\eta^2 = 10^{-6} h^2$ $\\Delta V$ is {{ (100 * (m.sedimentation.rest_eta_small_delta_v / m.sedimentation.kynch_delta_v - 1)) | fmt(2) }} % from (7.6), the relaxation deficit plus the thinning of the layer, just outside the 2 %."
  robustness:
    from: robustness_sedimentation
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_equal_mass, viscosity_off, dt_half, n_double]
    convergence: {dt: [base, dt_half, dt_quarter], N: [n_half_dt_half, dt_half, n_double]}
  checked_in: "study sedimentation; tests/test_sedimentation_layer.py::test_terminal_relative_velocity_against_7_6"

- id: sed-bar-delta-v
  section: sedimentation-velocity
  statement: "Quality bar (not a paper claim): $\\Delta V$ in the interior of the layer within 1 % of (7.6), in the terminal state (equilibrium start, paper's $\\eta^2 = 0.001\\,h^2$, mean over $t$ > 0.22)."
  paper: {value: null, text: "the paper says 'close to 1.0'"}
  reference: theory
  theory: sedimentation.equilibrium_delta_v_76_late
  theory_from: {measured: "(7.6) with the run's $\\theta_\\mathrm{d}$ and SPH $\\rho_\\mathrm{g}$ at the dust particles, mean over $t > 0.22$"}
  ours: sedimentation.equilibrium_delta_v_late
  compare: rel
  tolerance: 0.01
  tolerance_why: "The target set for the suite: the drag balance (7.6) is what the terminal state solves, so a consistent discretisation should meet it to the particle scatter."
  evidence:   # was the counterfactual: it changes a rule the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: drag.eta2
      choice: "$\\eta^2 = 10^{-6} h^2$"
      ours: sedimentation.equilibrium_eta_small_delta_v_late
      theory: sedimentation.equilibrium_eta_small_delta_v_76_late
  note: "Missed by the $\\eta$ clipping of (2.17): bias 1/⟨$S$⟩ = {{ m.sedimentation.eta_bias_sph | fmt(4) }}, computed from the gas lattice."
  robustness:
    from: robustness_sedimentation
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_equal_mass, viscosity_off, dt_half, n_double]
    convergence: {dt: [base, dt_half, dt_quarter], N: [n_half_dt_half, dt_half, n_double]}
  checked_in: "study sedimentation"

- id: sed-gas-velocity
  section: sedimentation-velocity
  statement: "Fig. 5: the gas velocity in the layer at $t$ = 0.433 is the small value (7.10) predicts, $\\theta_\\mathrm{d} \\Delta V$."
  paper: {value: null, text: "the gas velocity ... is close to zero; although small, larger than predicted by a few percentages"}
  reference: theory
  theory: sedimentation.rest_v_gas_710
  theory_from: {measured: "(7.10) with the run's $\\theta_\\mathrm{d}$ and $\\rho_\\mathrm{g}$ at the gas particles in the layer"}
  ours: sedimentation.rest_v_gas_layer
  compare: abs
  tolerance: 0.001
  tolerance_why: "(7.10) itself is 0.001: 'predicted' is read as within its own size; anything larger is an order of magnitude the formula does not contain."
  model:
    name: "quasi-static compressible gas column (`scenes.sedimentation.quasi_static_gas_flux`)"
    inputs: measured
    statement: "Keeping every gas column in the balance (7.7) as the layer falls gives the gas flux of a compressible gas; (7.10) neglects the compressibility."
    predicts: sedimentation.rest_v_gas_quasi_static
    compare: abs
    tolerance: 0.001
    tolerance_why: "The same precision as the claim's: the model must account for the excess over (7.10) to the size of (7.10)."
  note: "The paper itself finds the gas faster than predicted. From rest the gas also oscillates acoustically (up to {{ m.sedimentation.rest_v_gas_max_run | fmt(2) }} during the run), which the quasi-static model does not contain."
  robustness:
    from: robustness_sedimentation
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_equal_mass, viscosity_off, dt_half, n_double]
    convergence: {dt: [base, dt_half, dt_quarter], N: [n_half_dt_half, dt_half, n_double]}
  checked_in: "study sedimentation"

- id: sed-gas-velocity-equilibrium
  section: sedimentation-velocity
  statement: "The gas velocity exceeds (7.10) because the initial state is not in exact equilibrium: started in the terminal state (the (7.7) gas column carrying the layer, its quasi-static gas velocity, the dust at (7.11)), the gas velocity in the layer at $t$ = 0.433 would be (7.10)."
  paper: {value: null, text: "this is due to the initial state not being in exact equilibrium"}
  reference: theory
  theory: sedimentation.equilibrium_quasi_static_v_gas_710
  theory_from: {measured: "(7.10) with the run's $\\theta_\\mathrm{d}$ and $\\rho_\\mathrm{g}$ at the gas particles in the layer"}
  ours: sedimentation.equilibrium_quasi_static_v_gas_layer
  compare: abs
  tolerance: 0.001
  tolerance_why: "As for sed-gas-velocity: within the size of (7.10) itself."
  model:
    name: "quasi-static compressible gas column"
    inputs: measured
    statement: "The compressible column predicts the gas velocity of the equilibrium start, so the excess is not a start-up effect: the paper's stated cause is contradicted."
    predicts: sedimentation.equilibrium_quasi_static_v_gas_quasi_static
    compare: abs
    tolerance: 0.001
    tolerance_why: "The same precision as the claim's: the model must account for the excess over (7.10) to the size of (7.10)."
  note: "Started with the gas at (7.10) instead the gas moves at {{ m.sedimentation.equilibrium_v_gas_layer | fmt(2) }} at $t$ = 0.433, {{ m.sedimentation.equilibrium_v_gas_over_710 | fmt(2) }} times (7.10)."
  robustness:
    from: robustness_sedimentation
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_equal_mass, viscosity_off, dt_half, n_double, start_710]
    convergence: {dt: [base, dt_half, dt_quarter], N: [n_half_dt_half, dt_half, n_double]}
  checked_in: "study sedimentation; tests/test_sedimentation_layer.py"

- id: sed-moves-as-unit
  section: sedimentation-layer
  statement: "Fig. 6: with the dust density by continuity (2.6), as in the paper, the layer moves as a unit with sharp front and rear (thickness within 5 % of the initial one, edges no wider than 1.5 particle spacings)."
  paper: {value: 1, text: "the layer is moving as a unit with a discontinuous drop in density at the front and the rear"}
  reference: paper
  ours: sedimentation.rest_moves_as_unit
  compare: abs
  tolerance: 0
  tolerance_why: "A yes/no property measured by the two thresholds in the statement (a rear fan spreading at $2\\Delta V t$ would double the thickness by $t$ = 0.1)."
  robustness:
    from: robustness_sedimentation
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_equal_mass, viscosity_off, dt_half, n_double]
    convergence: {dt: [base, dt_half, dt_quarter], N: [n_half_dt_half, dt_half, n_double]}
  checked_in: "study sedimentation"

- id: sed-rear-kink
  section: sedimentation-layer
  statement: "Fig. 6: a kink of 4 % in the dust density at the rear of the layer at $t$ = 0.433 (largest excess of the five rearmost particles over the interior median, measured only where it stands out of the interior scatter)."
  paper: {value: 0.04, text: "The kink of 4% in the density at the rear is associated with the kinematic shock"}
  reference: paper
  ours: sedimentation.rest_rear_kink_clean
  compare: abs
  tolerance: 0.02
  tolerance_why: "Read off a figure; a kink between 2 % and 6 % is 'a 4 % kink'."
  robustness:
    from: robustness_sedimentation
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_equal_mass, viscosity_off, dt_half, n_double]
    convergence: {dt: [base, dt_half, dt_quarter], N: [n_half_dt_half, dt_half, n_double]}
  checked_in: "study sedimentation"

- id: sed-theory-continuity
  section: sedimentation-kynch
  statement: "With the dust density by continuity (2.6) the layer follows the paper's kinematic theory (7.12) with constant $\\Delta V$ (rear shock), not the constant-$K$ theory (rear fan): the highest dust particle at $t$ = 0.433 against the constant-$\\Delta V$ rear."
  paper: {value: null, text: "in agreement with the approximate theory: front fan of width $2\\Delta V \\hat\\theta t$, rear kinematic shock"}
  reference: theory
  theory: sedimentation.rest_rear_constant_dv
  theory_from: {formula: "(7.12) with constant $\\Delta V$ (7.6) for the top-hat layer, its rear at the run's kinematic time"}
  ours: sedimentation.rest_rear
  compare: abs
  tolerance: 0.03
  tolerance_why: "An eighth of the 0.26 between the two theories' rears at $t$ = 0.433, so agreement tells them apart; a dust particle spacing is 0.008."
  note: "The constant-$K$ rear is {{ m.sedimentation.rest_rear_constant_k | fmt(3) }}."
  robustness:
    from: robustness_sedimentation
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_equal_mass, viscosity_off, dt_half, n_double]
    convergence: {dt: [base, dt_half, dt_quarter], N: [n_half_dt_half, dt_half, n_double]}
  checked_in: "study sedimentation"

- id: sed-theory-summation
  section: sedimentation-kynch
  statement: "With the dust density by summation the layer also follows (7.12) with constant $\\Delta V$ (the paper ran continuity; this is the same claim for the other density option)."
  paper: {value: null, text: "(the paper ran continuity; this is the same claim for the other density option)"}
  reference: theory
  theory: sedimentation.rest_summation_rear_constant_dv
  theory_from: {formula: "(7.12) with constant $\\Delta V$ (7.6) for the top-hat layer, its rear at the run's kinematic time"}
  ours: sedimentation.rest_summation_rear
  compare: abs
  tolerance: 0.03
  tolerance_why: "As for continuity: an eighth of the separation of the two theories' rears."
  model:
    name: "constant-$K$ Kynch theory (front shock, rear fan; Godunov)"
    inputs: computed
    statement: "With summation the edge particles start with partial kernel sums, so intermediate $\\theta_\\mathrm{d}$ exist, and with constant $K$ ($\\Delta V \\propto \\theta_\\mathrm{d}$) the dilute rear opens into a fan."
    predicts: sedimentation.rest_summation_rear_constant_k
  note: "The summation layer's rear is nearer the constant-$K$ rear, but its top particle keeps a quarter of $\\hat\\theta_\\mathrm{d}$ and does not reach the fan's edge."
  robustness:
    from: robustness_sedimentation
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_equal_mass, viscosity_off, dt_half, n_double]
    convergence: {dt: [base, dt_half, dt_quarter], N: [n_half_dt_half, dt_half, n_double]}
  checked_in: "study sedimentation"

- id: sed-gradient-inside
  section: sedimentation-gradient
  statement: "Fig. 7 and quality bar: at $t$ = 0.161 the gas density gradient inside the layer is that of the pressure gradient (7.7), within 5 % (the paper's rest start)."
  paper: {value: 0.22, text: "the gradient changes ... to 0.22, compared with the theoretical value of 0.20 deduced from (7.7)"}
  reference: theory
  theory: sedimentation.rest_grad_inside_theory_magnitude
  theory_from: {measured: "(7.7), $-g\\,(\\hat\\rho_\\mathrm{g} + \\hat\\rho_\\mathrm{d})/c^2$, with the run's $\\hat\\rho_\\mathrm{g}$ and SPH $\\hat\\rho_\\mathrm{d}$ at the gas inside the layer at $t = 0.161$"}
  ours: sedimentation.rest_grad_inside_magnitude
  compare: rel
  tolerance: 0.05
  tolerance_why: "5 % (the paper itself was 10 % off): the SPH gradient of a smooth density on 12 particles is exact to far better than 1 %, so 5 % leaves room for the layer's own scatter."
  evidence:   # was the counterfactual: it changes a rule the paper states (src/dustysph/data/choices.yaml), so it cannot explain
    - changes: scene.start
      choice: "start in the terminal state (scene.start = equilibrium, quasi-static gas velocity)"
      ours: sedimentation.equilibrium_quasi_static_grad_inside_magnitude
      theory: sedimentation.equilibrium_quasi_static_grad_inside_theory_magnitude
  note: "At $t$ = 0.161 the rest start is not in its terminal state: the mixture's momentum balance with the measured accelerations gives the SPH gradient to {{ (100 * m.sedimentation.rest_grad_inside_vs_dynamic) | fmt(2) }} %."
  robustness:
    from: robustness_sedimentation
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_equal_mass, viscosity_off, dt_half, n_double]
    convergence: {dt: [base, dt_half, dt_quarter], N: [n_half_dt_half, dt_half, n_double]}
  checked_in: "study sedimentation"

- id: sed-gradient-outside
  section: sedimentation-gradient
  statement: "Fig. 7: outside the layer the gas density gradient is the isothermal atmosphere's, about 0.1 $(g \\rho_\\mathrm{g}/c^2)$."
  paper: {value: 0.1, text: "the isothermal atmosphere value of 0.1"}
  reference: theory
  theory: sedimentation.rest_grad_outside_theory_magnitude
  theory_from: {measured: "$-g\\,\\hat\\rho_\\mathrm{g}/c^2$ with the run's $\\hat\\rho_\\mathrm{g}$ outside the layer at $t = 0.161$"}
  ours: sedimentation.rest_grad_outside_magnitude
  compare: rel
  tolerance: 0.05
  tolerance_why: "The paper states the value to one significant figure, 0.1: half a unit of its last digit is 5 %."
  robustness:
    from: robustness_sedimentation
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_equal_mass, viscosity_off, dt_half, n_double]
    convergence: {dt: [base, dt_half, dt_quarter], N: [n_half_dt_half, dt_half, n_double]}
  checked_in: "study sedimentation"

- id: sed-gradient-paper-value
  section: sedimentation-gradient
  statement: "Fig. 7: the paper's SPH value of the gradient inside the layer, 0.22, against ours."
  paper: {value: 0.22, text: "the gradient changes ... to 0.22"}
  reference: paper
  ours: sedimentation.rest_grad_inside_magnitude
  compare: rel
  tolerance: 0.05
  tolerance_why: "The same 5 % as against (7.7)."
  robustness:
    from: robustness_sedimentation
    scans:   # the h/Δx scan: the layer's own h is 2 Δx (h = 2 dp)
      kernel.h_factor: {at: {h1p0: 1.0, h1p2: 1.2, h1p5: 1.5, base: 2.0}}
    variations: [order_dust_major, order_distance, order_random, h_minus, h_plus, placement_equal_mass, viscosity_off, dt_half, n_double]
    convergence: {dt: [base, dt_half, dt_quarter], N: [n_half_dt_half, dt_half, n_double]}
  checked_in: "study sedimentation"
