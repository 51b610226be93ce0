# The paper's reported numbers for the drag-only tests: Monaghan (1997), section 5.
# These are THE PAPER'S values, typed from its Table I and text, for comparison only.
source: "Monaghan (1997), J. Comput. Phys. 138, 801, Table I and section 5"
table1:
  # "The velocity of a single dust particle with initial value 1.0"; A = two-stage, B = backward Euler.
  steps: [1, 3, 5, 7, 15]
  K:
    "0.01":
      exact: [0.970, 0.912, 0.858, 0.807, 0.632]
      A: [0.970, 0.913, 0.858, 0.807, 0.632]
      B: [0.945, 0.845, 0.755, 0.676, 0.433]
    "0.1":
      exact: [0.736, 0.399, 0.216, 0.117, 0.010]
      A: [0.737, 0.401, 0.218, 0.118, 0.019]
      B: [0.577, 0.192, 0.064, 0.022, 0.000]
    "1":
      # the table stops after t/dt = 5 for K = 1
      exact: [0.047, 0.000, 0.000, null, null]
      A: [0.047, 0.005, 0.004, null, null]
      B: [0.011, 0.000, 0.000, null, null]
two_streams:
  v_gas0: 1.5
  v_dust0: 0.5
  expected_velocity: 1.0          # "converge to the expected value of 1.0"
  explicit_dt_ratio_K1000: 6      # "the explicit Euler scheme requires a time step 6 times smaller"
  frames_steps: [1, 3, 7, 15]
