# The paper's reported numbers for the falling dust layer: Monaghan (1997), section 7, Figs 4-7.
# These are THE PAPER'S values, typed from its text, for comparison only.
source: "Monaghan (1997), J. Comput. Phys. 138, 801, section 7 ('The fall of a layer of dust') and Figs 4-7"
parameters:
  c: 10.0
  theta_g_layer: 0.999
  theta_d_layer: 0.001
  rho_g_at_0: 1.0
  rho_d: 1000.0
  layer: [0.6, 0.8]
  K: 10.0
  g: 10.0
  n_gas: 100
  n_dust: 25
fig4: {t: 0.166}               # caption: "The density of the gas and dust at time 0.166"
fig5:
  t: 0.433
  velocity_offset: 1.0         # "1.0 has been added to the actual velocities"
  delta_v: 1.0                 # "The relative velocity is close to the theoretical value of 1.0"
  gas_velocity: "close to zero; larger than predicted by a few percentages, due to the initial state not being in exact equilibrium"
fig6:
  t: 0.433
  layer: "moving as a unit with a discontinuous drop in density at the front and the rear"
  rear_kink: 0.04              # "The kink of 4% in the density at the rear is associated with the kinematic shock"
fig7:
  t: 0.161
  gradient_outside: 0.1        # "the isothermal atmosphere value of 0.1" (magnitude)
  gradient_inside: 0.22        # "to 0.22" (magnitude, SPH)
  gradient_inside_theory: 0.20 # "compared with the theoretical value of 0.20 deduced from the pressure gradient (7.7)"
theory_text:
  delta_v: 1.0                 # "For these parameters DV is 1.0"
  front_fan_width: "2 DV theta_d t"   # (7.12): front spreads linearly, rear is a kinematic shock
