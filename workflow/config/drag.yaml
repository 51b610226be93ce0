# Variants of the drag-only tests (Monaghan 1997, section 5).
two_streams:
  K: [10, 1000]                       # Fig. 1 and Fig. 2
  schemes: [backward_euler, two_stage, exact]   # exact = exp(-A dt), the reference
  explicit:                           # explicit Euler at the paper's dt: K = 1000 is past its limit
    K: [1000]
