# The paper's reported numbers for the wave test: Monaghan (1997), section 7, "Waves", and Fig. 3.
# These are THE PAPER'S values, typed from its text, for comparison only; nothing here is computed.
source: "Monaghan (1997), J. Comput. Phys. 138, 801, section 7 (Waves), eqs. (7.1)-(7.3), Fig. 3"
stated_parameters:
  # "The parameters of the gas are theta_g = 0.9, rho_g = 1, rho_d = 100, and K = 500."
  theta_g: 0.9
  rho_g: 1.0
  rho_d: 100.0
  K: 500.0
  c0: 1.0
  amplitude: 0.05        # v = 0.05 c0 exp(-x^2/d^2), (7.3)
  width_in_dx: 10        # d = 10 dx, dx the spacing of particles of the same type
  h_over_dx: 1.3         # "for the results of Fig. 3 we take h = 1.3 dx"
  dt_courant: 0.3        # dt = 0.3 h / c0
  particles: 100         # "We use 100 particles in the domain"
reported:
  theory_speed: 0.707    # "the theoretical speed of wave propagation is 0.707"
  sph_speed: 0.712       # "The SPH calculation gives 0.712"
  h_variation: 0.01      # "with variations of 1% depending on the ratio of h to the particle spacing"
