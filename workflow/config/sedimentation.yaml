# Parameters of the falling-layer study (Monaghan 1997, section 7, Figs 4-7).
sedimentation:
  case: cases/sedimentation.yaml
  times: [0.161, 0.166, 0.433]   # Fig. 7 close-up, Fig. 4, Figs 5 and 6
  eta2_small: 1.0e-6             # drag.eta2 of the variant that removes the r^2/(r^2 + eta^2) bias
  h_factor_alt: 1.5              # the section-5 smoothing length, a variant
  godunov_cells: 4000            # reference solution of the constant-K Kynch equation
  velocity_offset: 1.0           # Fig. 5: the paper adds 1.0 to the velocities; 0 for the true values
