# The walls of the falling-layer test (Monaghan 1997, section 7: "we assume the boundaries are rigid"):
# cases/sedimentation.yaml without dust, the isothermal atmosphere (7.8) set up at rest between the
# walls, which must hold it at rest; measured by dustysph.studies.sedimentation_walls from each run's
# figures of merit (dustysph.scenes.sedimentation.metrics), drawn by dustysph.plots.sedimentation. Its
# report section is among the layer's (workflow/studies/sedimentation.yaml).
#
# The runs: the walls and lattice used (hydrostatic mirror ghosts, a uniform lattice with unequal
# masses, h = 2 dp) and the alternatives, each one choice changed: plain mirror ghosts, the paper's
# equal masses, the section-5 smoothing length h = 1.5 dp.
order: 41                # no report section of its own (the layer's declaration holds it)
description: "The walls of the falling-layer test: the dust-free atmosphere (7.8) at rest between them, with the walls and lattice used and the alternatives."
measure: dustysph.studies.sedimentation_walls
plots: dustysph.plots.sedimentation
case: cases/sedimentation.yaml
tables: [sedimentation_walls]
figures:
  sedimentation_walls:
    labels: {hydrostatic: "hydrostatic ghosts, uniform lattice, $h = 2\\,\\mathrm{d}p$ (used)", mirror: "plain mirror ghosts",
             equal_mass: "equal masses ($h = 2\\,\\mathrm{d}p$ mean spacing)", h_alt: "$h = 1.5\\,\\mathrm{d}p$"}
runs:                    # dust.n = 0 in each: a variation of the layer's particle counts puts no dust here
  hydrostatic: {dust.n: 0}
  mirror: {dust.n: 0, scene.wall_ghosts: mirror}
  equal_mass: {dust.n: 0, scene.gas_lattice: equal_mass}
  h_alt: {dust.n: 0, kernel.h_factor: 1.5}
robustness:
  # The walls used (hydrostatic) rerun under the layer's variations that change them: h/dx -+ 0.1, equal
  # gas masses, dt/2, dt/4, 2N and N/2 at dt/2 (the convergence levels of claim sed-walls-at-rest); the
  # same overrides as the layer's. A second each: one job.
  split: false
  variations:
    h_minus: {kernel.h_factor: 1.9}
    h_plus: {kernel.h_factor: 2.1}
    placement_equal_mass: {scene.gas_lattice: equal_mass}
    dt_half: {time.dt: 0.0005}
    dt_quarter: {time.dt: 0.00025}
    n_double: {gas.n: 200, dust.n: 50, time.dt: 0.0005}
    n_half_dt_half: {gas.n: 50, dust.n: 12, time.dt: 0.0005}
    # the h/dx scan besides the case's 2 (the claims' scans)
    h1p0: {kernel.h_factor: 1.0}
    h1p2: {kernel.h_factor: 1.2}
    h1p5: {kernel.h_factor: 1.5}
  runs:
    default: [hydrostatic]
  labels: {h_minus: "$h/\\Delta x - 0.1$", h_plus: "$h/\\Delta x + 0.1$", placement_equal_mass: "gas lattice=equal masses", dt_half: "$\\mathrm{d}t/2$",
           dt_quarter: "$\\mathrm{d}t/4$", n_double: "$2N$", n_half_dt_half: "$N/2$ at $\\mathrm{d}t/2$", h1p0: "$h/\\Delta x = 1$", h1p2: "$h/\\Delta x = 1.2$",
           h1p5: "$h/\\Delta x = 1.5$"}
