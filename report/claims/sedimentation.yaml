# Claims of the falling dust layer (Monaghan 1997, section 7, Figs 4-7), checked by rules
# sedimentation_layer and sedimentation_walls (workflow/rules/sedimentation.smk).
- id: sed-walls-at-rest
  section: sedimentation-walls
  statement: "With no dust, the isothermal atmosphere (7.8) set up at rest between the rigid walls stays at rest until t = 0.433 (largest gas speed)."
  paper: {value: 0.0, text: "the gas is at rest under gravity in (7.8), between rigid walls (the test's premise)"}
  reference: paper
  ours: sedimentation_walls.hydrostatic_v_max
  compare: abs
  tolerance: 1.0e-5
  tolerance_why: "The only force left on the atmosphere is the kernel-smoothing bias g((sinh u/u)^4 − 1) = 6.7e-6, u = gh/(2c²) (tested to 1e-9); it can drive at most 6.7e-6 × 0.433 = 2.9e-6. 1e-5 leaves a factor three."
  checked_in: "rule sedimentation_walls; tests/test_sedimentation_walls.py"

- id: sed-momentum-budget
  section: sedimentation-walls
  statement: "The momentum budget closes: change of total momentum = gravity impulse + wall impulse (relative residual, largest over every layer run)."
  paper: {value: 0.0, text: "drag and pressure act pairwise, so linear momentum is conserved (sections 2 and 3)"}
  reference: paper
  ours: sedimentation.momentum_budget_rel_max
  compare: abs
  tolerance: 1.0e-12
  tolerance_why: "Every force except gravity and the ghosts' is a pair force, and the wall impulse is summed from the same midpoint forces that move the particles; only round-off on ~1000 steps of sums of order 10 remains (1e-15 per step)."
  checked_in: "rule sedimentation_layer; tests/test_sedimentation_layer.py::test_momentum_budget_closes"

- id: sed-relative-velocity
  section: sedimentation-velocity
  statement: "Fig. 5: at t = 0.433 the relative velocity of gas and dust in the layer is close to the theoretical value 1.0 of (7.6)."
  paper: {value: 1.0, text: "The relative velocity is close to the theoretical value of 1.0"}
  reference: theory
  theory: sedimentation.kynch_delta_v
  ours: sedimentation.rest_delta_v
  compare: rel
  tolerance: 0.02
  tolerance_why: "From rest the relative velocity relaxes as 1 − e^(−t/τ), τ = ρ̂_d/K = 0.1, which still leaves 1.3 % at t = 0.433; 'close to' is read as that plus 0.7 % for the particle scatter."
  explanation:
    statement: "The excess is the r²/(r² + η²) clipping of the drag (2.17): in 1D a dust particle that passes a gas particle loses that pair's drag, so the mean drag sum is <S> = 0.936 for η² = 0.001 h² and the terminal ΔV is (7.6)/<S>. With η² = 1e-6 h² (bias 0.2 %) the terminal ΔV of an equilibrium start, averaged over t > 0.22, is within 1 % of (7.6)."
    metric: sedimentation.equilibrium_eta_small_delta_v_late_rel_error
    expect: 0.0
    atol: 0.01
  checked_in: "rule sedimentation_layer; tests/test_sedimentation_layer.py::test_terminal_relative_velocity_against_7_6"

- id: sed-bar-delta-v
  section: sedimentation-velocity
  statement: "Quality bar (not a paper claim): ΔV in the interior of the layer within 1 % of (7.6), in the terminal state (equilibrium start, paper's η² = 0.001 h², mean over t > 0.22)."
  paper: {value: null, text: "the issue's target; the paper says 'close to 1.0'"}
  reference: theory
  theory: sedimentation.equilibrium_delta_v_76_late
  ours: sedimentation.equilibrium_delta_v_late
  compare: rel
  tolerance: 0.01
  tolerance_why: "The target set for the suite: the drag balance (7.6) is what the terminal state solves, so a consistent discretisation should meet it to the particle scatter."
  explanation:
    statement: "Missed by the η clipping of (2.17) (bias 1/<S> = 1.068 computed from the gas lattice); with η² = 1e-6 h² the same measurement is within 1 % of (7.6)."
    metric: sedimentation.equilibrium_eta_small_delta_v_late_rel_error
    expect: 0.0
    atol: 0.01
  checked_in: "rule sedimentation_layer"

- id: sed-gas-velocity
  section: sedimentation-velocity
  statement: "Fig. 5: the gas velocity in the layer at t = 0.433 is close to zero, i.e. to (7.10) (θ_d ΔV = 0.001), on the scale of ΔV = 1."
  paper: {value: null, text: "the gas velocity ... is close to zero; although small, larger than predicted by a few percentages"}
  reference: theory
  theory: sedimentation.rest_v_gas_710
  ours: sedimentation.rest_v_gas_layer
  compare: abs
  tolerance: 0.03
  tolerance_why: "'Close to zero' on the scale of Fig. 5, where ΔV = 1; the paper itself allows 'a few percentages' of it."
  checked_in: "rule sedimentation_layer"

- id: sed-gas-velocity-equilibrium
  section: sedimentation-velocity
  statement: "The gas velocity exceeds (7.10) because the initial state is not in exact equilibrium: started in the terminal state ((7.7) gas column, (7.10)/(7.11) velocities), the gas velocity in the layer at t = 0.433 is (7.10)."
  paper: {value: null, text: "this is due to the initial state not being in exact equilibrium"}
  reference: theory
  theory: sedimentation.equilibrium_v_gas_710
  ours: sedimentation.equilibrium_v_gas_layer
  compare: abs
  tolerance: 0.002
  tolerance_why: "If the excess were a start-up transient, an equilibrium start would leave a residue no larger than (7.10) itself (0.001); twice that allows for the particle noise."
  explanation:
    statement: "Not a start-up effect: (7.10) neglects the gas's compressibility. As the layer falls, its weight (ΔP = g M_d = 2) is handed from the gas below to the gas above, and the quasi-static compressible column (scenes.sedimentation.quasi_static_gas_flux) predicts the measured gas velocity of an equilibrium start to within 0.002."
    metric: sedimentation.equilibrium_quasi_static_v_gas_minus_quasi_static
    expect: 0.0
    atol: 0.002
  checked_in: "rule sedimentation_layer; tests/test_sedimentation_layer.py"

- id: sed-moves-as-unit
  section: sedimentation-layer
  statement: "Fig. 6: with the dust density by continuity (2.6), as in the paper, the layer moves as a unit with sharp front and rear (thickness within 5 % of the initial one, edges no wider than 1.5 particle spacings)."
  paper: {value: 1, text: "the layer is moving as a unit with a discontinuous drop in density at the front and the rear"}
  reference: paper
  ours: sedimentation.rest_moves_as_unit
  compare: abs
  tolerance: 0
  tolerance_why: "A yes/no property measured by the two thresholds in the statement (a rear fan spreading at 2ΔVt would double the thickness by t = 0.1)."
  checked_in: "rule sedimentation_layer"

- id: sed-rear-kink
  section: sedimentation-layer
  statement: "Fig. 6: a kink of 4 % in the dust density at the rear of the layer at t = 0.433 (largest excess of the five rearmost particles over the interior median)."
  paper: {value: 0.04, text: "The kink of 4% in the density at the rear is associated with the kinematic shock"}
  reference: paper
  ours: sedimentation.rest_rear_kink
  compare: abs
  tolerance: 0.02
  tolerance_why: "Read off a figure; a kink between 2 % and 6 % is 'a 4 % kink'."
  checked_in: "rule sedimentation_layer"

- id: sed-theory-continuity
  section: sedimentation-kynch
  statement: "With the dust density by continuity (2.6) the layer follows the paper's kinematic theory (7.12) with constant ΔV (rear shock), not the constant-K theory (rear fan): the highest dust particle at t = 0.433 is nearer the constant-ΔV rear."
  paper: {value: 1, text: "in agreement with the approximate theory: front fan of width 2ΔVθ̂t, rear kinematic shock"}
  reference: paper
  ours: sedimentation.rest_follows_constant_dv
  compare: abs
  tolerance: 0
  tolerance_why: "A yes/no comparison: the two theories' rears are 0.26 apart at t = 0.433, far more than the 0.02 either front is off."
  checked_in: "rule sedimentation_layer"

- id: sed-theory-summation
  section: sedimentation-kynch
  statement: "With the dust density by summation the layer also follows (7.12) with constant ΔV."
  paper: {value: 1, text: "(the paper ran continuity; this is the same claim for the other density option)"}
  reference: paper
  ours: sedimentation.rest_summation_follows_constant_dv
  compare: abs
  tolerance: 0
  tolerance_why: "A yes/no comparison of the rear, as for continuity."
  explanation:
    statement: "With summation the edge particles start with a partial kernel sum, so intermediate θ_d exist; with constant K, ΔV ∝ θ_d (7.6), dilute dust falls slowly and the rear opens into the fan of the constant-K Kynch solution (front shock, rear fan), which the layer follows."
    metric: sedimentation.rest_summation_follows_constant_k
    expect: 1
    atol: 0
  checked_in: "rule sedimentation_layer"

- id: sed-gradient-inside
  section: sedimentation-gradient
  statement: "Fig. 7 and quality bar: at t = 0.161 the gas density gradient inside the layer is that of the pressure gradient (7.7), within 5 %."
  paper: {value: 0.22, text: "the gradient changes ... to 0.22, compared with the theoretical value of 0.20 deduced from (7.7)"}
  reference: theory
  theory: sedimentation.rest_grad_inside_theory_magnitude
  ours: sedimentation.rest_grad_inside_magnitude
  compare: rel
  tolerance: 0.05
  tolerance_why: "The issue's target (the paper itself was 10 % off): the SPH gradient of a smooth density on 12 particles is exact to far better than 1 %, so 5 % leaves room for the layer's own scatter."
  explanation:
    statement: "At t = 0.161 the rest start is not in its terminal state: the dust is still accelerating (ΔV is 80 % of terminal) and the gas oscillates. The mixture's momentum balance with the measured accelerations, c² dρ_g/dx = −g(ρ̂_g + ρ̂_d) − ρ̂_g a_g − ρ̂_d a_d, gives the SPH gradient within 2 %; from an equilibrium start (7.7) itself holds within 5 % (see the text)."
    metric: sedimentation.rest_grad_inside_vs_dynamic
    expect: 0.0
    atol: 0.02
  checked_in: "rule sedimentation_layer"

- id: sed-gradient-outside
  section: sedimentation-gradient
  statement: "Fig. 7: outside the layer the gas density gradient is the isothermal atmosphere's, about 0.1 (g ρ_g/c²)."
  paper: {value: 0.1, text: "the isothermal atmosphere value of 0.1"}
  reference: theory
  theory: sedimentation.rest_grad_outside_theory_magnitude
  ours: sedimentation.rest_grad_outside_magnitude
  compare: rel
  tolerance: 0.05
  tolerance_why: "The same 5 % as inside, for the same reasons."
  checked_in: "rule sedimentation_layer"

- id: sed-gradient-paper-value
  section: sedimentation-gradient
  statement: "Fig. 7: the paper's SPH value of the gradient inside the layer, 0.22, against ours."
  paper: {value: 0.22, text: "the gradient changes ... to 0.22"}
  reference: paper
  ours: sedimentation.rest_grad_inside_magnitude
  compare: rel
  tolerance: 0.05
  tolerance_why: "The same 5 % as against (7.7)."
  checked_in: "rule sedimentation_layer"
