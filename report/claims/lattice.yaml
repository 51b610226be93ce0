# Claims of the lattice studies (issue 20), beyond the paper: does the method converge with N at a
# fixed h/dx, and what on the lattice makes it stall where it does not. Not in the paper, which reads
# its results as converged; a referee asks it of any SPH result. One verdict per h/dx. The model is the
# linearised SPH equations on the same lattice (theory.lattice): computed from the run's initial state
# and frame times alone, without the solver's time stepping, so it can refute a claim of convergence
# where it predicts the run's stall.

- id: lattice-1d-phase-h1p0
  section: lattice
  statement: "On a 1D lattice at $h/\\Delta x$ = 1 the dusty wave's phase-speed error converges with $N$ (the case's medium, $\\theta_\\mathrm{d}$ = 0.01, $K$ = 1, $h < c\\,t_\\mathrm{s}$; $N$ = 32 to 256 per wavelength)."
  paper: {value: null, text: "Not in the paper, which reads its results as converged at a fixed $h/\\Delta x$"}
  reference: zero
  ours: lattice.d1case_n256_h1p0__phase_speed_rel_error
  compare: abs
  tolerance: 0.005
  tolerance_why: "At 256 per wavelength a converging phase error of the M4 kernel is below 0.1 % (second order: 0.36 % at 32 per wavelength and $h = \\Delta x$, measured); 0.5 % leaves that five times over and fails a stall of the lattice's own error (+3.8 % at $h = 1.2\\Delta x$) seven times over."
  model:
    name: "the linearised SPH equations on the lattice"
    statement: "The linearised SPH equations on the same lattice, without time stepping, predict the run's error at 256 per wavelength: it is the lattice's (the kernel's transform at the reciprocal-lattice wavenumbers, which vanishes only at whole $h/\\Delta x$), not the time stepping's, and it does not shrink with $N$."
    predicts: lattice.d1case_n256_h1p0__phase_speed_rel_error_model
    inputs: computed
    compare: abs
    tolerance: 0.005
    tolerance_why: "The time stepping's share, first order in dt and halving with each doubling of N: at 256 per wavelength 0.06 percentage points at h = Δx and up to 0.44 where the lattice error is large (h = 1.5Δx), measured over the grid; 0.5 leaves the largest a margin."
  note: "Phase error {{ m.lattice.d1case_n32_h1p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n64_h1p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n128_h1p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n256_h1p0__phase_speed_rel_error | fmt(3) }} at $N$ = 32, 64, 128, 256 (model {{ m.lattice.d1case_n32_h1p0__phase_speed_rel_error_model | fmt(3) }} to {{ m.lattice.d1case_n256_h1p0__phase_speed_rel_error_model | fmt(3) }}); the model's limit as $N$ grows {{ m.lattice.d1case_h1p0__phase_speed_rel_error_model_limit | fmt(3) }}."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [model]

- id: lattice-1d-phase-h1p1
  section: lattice
  statement: "On a 1D lattice at $h/\\Delta x$ = 1.1 the dusty wave's phase-speed error converges with $N$ (the case's medium, $\\theta_\\mathrm{d}$ = 0.01, $K$ = 1, $h < c\\,t_\\mathrm{s}$; $N$ = 32 to 256 per wavelength)."
  paper: {value: null, text: "Not in the paper, which reads its results as converged at a fixed $h/\\Delta x$"}
  reference: zero
  ours: lattice.d1case_n256_h1p1__phase_speed_rel_error
  compare: abs
  tolerance: 0.005
  tolerance_why: "At 256 per wavelength a converging phase error of the M4 kernel is below 0.1 % (second order: 0.36 % at 32 per wavelength and $h = \\Delta x$, measured); 0.5 % leaves that five times over and fails a stall of the lattice's own error (+3.8 % at $h = 1.2\\Delta x$) seven times over."
  model:
    name: "the linearised SPH equations on the lattice"
    statement: "The linearised SPH equations on the same lattice, without time stepping, predict the run's error at 256 per wavelength: it is the lattice's (the kernel's transform at the reciprocal-lattice wavenumbers, which vanishes only at whole $h/\\Delta x$), not the time stepping's, and it does not shrink with $N$."
    predicts: lattice.d1case_n256_h1p1__phase_speed_rel_error_model
    inputs: computed
    compare: abs
    tolerance: 0.005
    tolerance_why: "The time stepping's share, first order in dt and halving with each doubling of N: at 256 per wavelength 0.06 percentage points at h = Δx and up to 0.44 where the lattice error is large (h = 1.5Δx), measured over the grid; 0.5 leaves the largest a margin."
  note: "Phase error {{ m.lattice.d1case_n32_h1p1__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n64_h1p1__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n128_h1p1__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n256_h1p1__phase_speed_rel_error | fmt(3) }} at $N$ = 32, 64, 128, 256 (model {{ m.lattice.d1case_n32_h1p1__phase_speed_rel_error_model | fmt(3) }} to {{ m.lattice.d1case_n256_h1p1__phase_speed_rel_error_model | fmt(3) }}); the model's limit as $N$ grows {{ m.lattice.d1case_h1p1__phase_speed_rel_error_model_limit | fmt(3) }}."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [model]

- id: lattice-1d-phase-h1p2
  section: lattice
  statement: "On a 1D lattice at $h/\\Delta x$ = 1.2 the dusty wave's phase-speed error converges with $N$ (the case's medium, $\\theta_\\mathrm{d}$ = 0.01, $K$ = 1, $h < c\\,t_\\mathrm{s}$; $N$ = 32 to 256 per wavelength)."
  paper: {value: null, text: "Not in the paper, which reads its results as converged at a fixed $h/\\Delta x$"}
  reference: zero
  ours: lattice.d1case_n256_h1p2__phase_speed_rel_error
  compare: abs
  tolerance: 0.005
  tolerance_why: "At 256 per wavelength a converging phase error of the M4 kernel is below 0.1 % (second order: 0.36 % at 32 per wavelength and $h = \\Delta x$, measured); 0.5 % leaves that five times over and fails a stall of the lattice's own error (+3.8 % at $h = 1.2\\Delta x$) seven times over."
  model:
    name: "the linearised SPH equations on the lattice"
    statement: "The linearised SPH equations on the same lattice, without time stepping, predict the run's error at 256 per wavelength: it is the lattice's (the kernel's transform at the reciprocal-lattice wavenumbers, which vanishes only at whole $h/\\Delta x$), not the time stepping's, and it does not shrink with $N$."
    predicts: lattice.d1case_n256_h1p2__phase_speed_rel_error_model
    inputs: computed
    compare: abs
    tolerance: 0.005
    tolerance_why: "The time stepping's share, first order in dt and halving with each doubling of N: at 256 per wavelength 0.06 percentage points at h = Δx and up to 0.44 where the lattice error is large (h = 1.5Δx), measured over the grid; 0.5 leaves the largest a margin."
  note: "Phase error {{ m.lattice.d1case_n32_h1p2__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n64_h1p2__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n128_h1p2__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n256_h1p2__phase_speed_rel_error | fmt(3) }} at $N$ = 32, 64, 128, 256 (model {{ m.lattice.d1case_n32_h1p2__phase_speed_rel_error_model | fmt(3) }} to {{ m.lattice.d1case_n256_h1p2__phase_speed_rel_error_model | fmt(3) }}); the model's limit as $N$ grows {{ m.lattice.d1case_h1p2__phase_speed_rel_error_model_limit | fmt(3) }}."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [model]

- id: lattice-1d-phase-h1p3
  section: lattice
  statement: "On a 1D lattice at $h/\\Delta x$ = 1.3 the dusty wave's phase-speed error converges with $N$ (the case's medium, $\\theta_\\mathrm{d}$ = 0.01, $K$ = 1, $h < c\\,t_\\mathrm{s}$; $N$ = 32 to 256 per wavelength)."
  paper: {value: null, text: "Not in the paper, which reads its results as converged at a fixed $h/\\Delta x$"}
  reference: zero
  ours: lattice.d1case_n256_h1p3__phase_speed_rel_error
  compare: abs
  tolerance: 0.005
  tolerance_why: "At 256 per wavelength a converging phase error of the M4 kernel is below 0.1 % (second order: 0.36 % at 32 per wavelength and $h = \\Delta x$, measured); 0.5 % leaves that five times over and fails a stall of the lattice's own error (+3.8 % at $h = 1.2\\Delta x$) seven times over."
  model:
    name: "the linearised SPH equations on the lattice"
    statement: "The linearised SPH equations on the same lattice, without time stepping, predict the run's error at 256 per wavelength: it is the lattice's (the kernel's transform at the reciprocal-lattice wavenumbers, which vanishes only at whole $h/\\Delta x$), not the time stepping's, and it does not shrink with $N$."
    predicts: lattice.d1case_n256_h1p3__phase_speed_rel_error_model
    inputs: computed
    compare: abs
    tolerance: 0.005
    tolerance_why: "The time stepping's share, first order in dt and halving with each doubling of N: at 256 per wavelength 0.06 percentage points at h = Δx and up to 0.44 where the lattice error is large (h = 1.5Δx), measured over the grid; 0.5 leaves the largest a margin."
  note: "Phase error {{ m.lattice.d1case_n32_h1p3__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n64_h1p3__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n128_h1p3__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n256_h1p3__phase_speed_rel_error | fmt(3) }} at $N$ = 32, 64, 128, 256 (model {{ m.lattice.d1case_n32_h1p3__phase_speed_rel_error_model | fmt(3) }} to {{ m.lattice.d1case_n256_h1p3__phase_speed_rel_error_model | fmt(3) }}); the model's limit as $N$ grows {{ m.lattice.d1case_h1p3__phase_speed_rel_error_model_limit | fmt(3) }}."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [model]

- id: lattice-1d-phase-h1p5
  section: lattice
  statement: "On a 1D lattice at $h/\\Delta x$ = 1.5 the dusty wave's phase-speed error converges with $N$ (the case's medium, $\\theta_\\mathrm{d}$ = 0.01, $K$ = 1, $h < c\\,t_\\mathrm{s}$; $N$ = 32 to 256 per wavelength)."
  paper: {value: null, text: "Not in the paper, which reads its results as converged at a fixed $h/\\Delta x$"}
  reference: zero
  ours: lattice.d1case_n256_h1p5__phase_speed_rel_error
  compare: abs
  tolerance: 0.005
  tolerance_why: "At 256 per wavelength a converging phase error of the M4 kernel is below 0.1 % (second order: 0.36 % at 32 per wavelength and $h = \\Delta x$, measured); 0.5 % leaves that five times over and fails a stall of the lattice's own error (+3.8 % at $h = 1.2\\Delta x$) seven times over."
  model:
    name: "the linearised SPH equations on the lattice"
    statement: "The linearised SPH equations on the same lattice, without time stepping, predict the run's error at 256 per wavelength: it is the lattice's (the kernel's transform at the reciprocal-lattice wavenumbers, which vanishes only at whole $h/\\Delta x$), not the time stepping's, and it does not shrink with $N$."
    predicts: lattice.d1case_n256_h1p5__phase_speed_rel_error_model
    inputs: computed
    compare: abs
    tolerance: 0.005
    tolerance_why: "The time stepping's share, first order in dt and halving with each doubling of N: at 256 per wavelength 0.06 percentage points at h = Δx and up to 0.44 where the lattice error is large (h = 1.5Δx), measured over the grid; 0.5 leaves the largest a margin."
  note: "Phase error {{ m.lattice.d1case_n32_h1p5__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n64_h1p5__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n128_h1p5__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n256_h1p5__phase_speed_rel_error | fmt(3) }} at $N$ = 32, 64, 128, 256 (model {{ m.lattice.d1case_n32_h1p5__phase_speed_rel_error_model | fmt(3) }} to {{ m.lattice.d1case_n256_h1p5__phase_speed_rel_error_model | fmt(3) }}); the model's limit as $N$ grows {{ m.lattice.d1case_h1p5__phase_speed_rel_error_model_limit | fmt(3) }}."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [model]

- id: lattice-1d-phase-h2p0
  section: lattice
  statement: "On a 1D lattice at $h/\\Delta x$ = 2 the dusty wave's phase-speed error converges with $N$ (the case's medium, $\\theta_\\mathrm{d}$ = 0.01, $K$ = 1, $h < c\\,t_\\mathrm{s}$; $N$ = 32 to 256 per wavelength)."
  paper: {value: null, text: "Not in the paper, which reads its results as converged at a fixed $h/\\Delta x$"}
  reference: zero
  ours: lattice.d1case_n256_h2p0__phase_speed_rel_error
  compare: abs
  tolerance: 0.005
  tolerance_why: "At 256 per wavelength a converging phase error of the M4 kernel is below 0.1 % (second order: 0.36 % at 32 per wavelength and $h = \\Delta x$, measured); 0.5 % leaves that five times over and fails a stall of the lattice's own error (+3.8 % at $h = 1.2\\Delta x$) seven times over."
  model:
    name: "the linearised SPH equations on the lattice"
    statement: "The linearised SPH equations on the same lattice, without time stepping, predict the run's error at 256 per wavelength: it is the lattice's (the kernel's transform at the reciprocal-lattice wavenumbers, which vanishes only at whole $h/\\Delta x$), not the time stepping's, and it does not shrink with $N$."
    predicts: lattice.d1case_n256_h2p0__phase_speed_rel_error_model
    inputs: computed
    compare: abs
    tolerance: 0.005
    tolerance_why: "The time stepping's share, first order in dt and halving with each doubling of N: at 256 per wavelength 0.06 percentage points at h = Δx and up to 0.44 where the lattice error is large (h = 1.5Δx), measured over the grid; 0.5 leaves the largest a margin."
  note: "Phase error {{ m.lattice.d1case_n32_h2p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n64_h2p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n128_h2p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d1case_n256_h2p0__phase_speed_rel_error | fmt(3) }} at $N$ = 32, 64, 128, 256 (model {{ m.lattice.d1case_n32_h2p0__phase_speed_rel_error_model | fmt(3) }} to {{ m.lattice.d1case_n256_h2p0__phase_speed_rel_error_model | fmt(3) }}); the model's limit as $N$ grows {{ m.lattice.d1case_h2p0__phase_speed_rel_error_model_limit | fmt(3) }}."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [model]

- id: lattice-1d-dilute-h1p1
  section: lattice
  statement: "On a 1D lattice at $h/\\Delta x$ = 1.1 the dilute dusty wave ($\\theta_\\mathrm{d}$ = 10⁻⁴) stalls at the gas's own lattice sound-speed error, at every $N$."
  paper: {value: null, text: "Not in the paper"}
  reference: theory
  theory: lattice.d1dilute_h1p1__gas_sound_speed_error
  theory_from: {computed: "the long-wave sound speed of the gas alone on the lattice against c, from its kernel sums (studies.lattice.gas_sound_speed_error)"}
  ours: lattice.d1dilute_n256_h1p1__phase_speed_rel_error
  compare: abs
  tolerance: 0.003
  tolerance_why: "The dust's share of the lattice error scales with $\\theta_\\mathrm{d}$ (10⁻⁴ here) and the time stepping's is 0.06 percentage points at 256 per wavelength: 0.3 percentage points is their sum five times over."
  note: "At $N$ = 32 the error is {{ m.lattice.d1dilute_n32_h1p1__phase_speed_rel_error | fmt(3) }}; slope in $N$ {{ m.lattice.d1dilute_h1p1__phase_speed_rel_error_slope | fmt(2) }}."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [theory]

- id: lattice-1d-dilute-h1p2
  section: lattice
  statement: "On a 1D lattice at $h/\\Delta x$ = 1.2 the dilute dusty wave ($\\theta_\\mathrm{d}$ = 10⁻⁴) stalls at the gas's own lattice sound-speed error, at every $N$."
  paper: {value: null, text: "Not in the paper"}
  reference: theory
  theory: lattice.d1dilute_h1p2__gas_sound_speed_error
  theory_from: {computed: "the long-wave sound speed of the gas alone on the lattice against c, from its kernel sums (studies.lattice.gas_sound_speed_error)"}
  ours: lattice.d1dilute_n256_h1p2__phase_speed_rel_error
  compare: abs
  tolerance: 0.003
  tolerance_why: "The dust's share of the lattice error scales with $\\theta_\\mathrm{d}$ (10⁻⁴ here) and the time stepping's is 0.06 percentage points at 256 per wavelength: 0.3 percentage points is their sum five times over."
  note: "At $N$ = 32 the error is {{ m.lattice.d1dilute_n32_h1p2__phase_speed_rel_error | fmt(3) }}; slope in $N$ {{ m.lattice.d1dilute_h1p2__phase_speed_rel_error_slope | fmt(2) }}."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [theory]

- id: lattice-1d-damping-h1p0
  section: lattice
  statement: "On a 1D lattice at $h/\\Delta x$ = 1 the dusty wave's damping error converges with $N$ to the lattice's limit (the $\\eta$ clipping's floor)."
  paper: {value: null, text: "Not in the paper"}
  reference: theory
  theory: lattice.d1case_h1p0__damping_rate_rel_error_model_limit
  theory_from: {computed: "the acoustic branch of the linearised SPH operator on the lattice at $N = 65536$ per wavelength (theory.lattice): the error left as $N$ grows"}
  ours: lattice.d1case_n256_h1p0__damping_rate_rel_error
  compare: abs
  tolerance: 0.003
  tolerance_why: "The time stepping's share of the damping error at 256 per wavelength is 0.06 percentage points, first order in $\\mathrm{d}t$ (measured at $h = \\Delta x$: -0.50, -0.25, -0.12, -0.06 % from 32 to 256); 0.3 leaves it five times over. The limit itself is not zero: $\\eta^2 = 0.001\\,h^2$ clips the drag of close pairs (-0.36 % at $h = \\Delta x$)."
  note: "Damping error {{ m.lattice.d1case_n32_h1p0__damping_rate_rel_error | fmt(3) }} at $N$ = 32 and {{ m.lattice.d1case_n256_h1p0__damping_rate_rel_error | fmt(3) }} at 256, against the lattice's limit {{ m.lattice.d1case_h1p0__damping_rate_rel_error_model_limit | fmt(3) }}."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [theory]

- id: lattice-1d-damping-h2p0
  section: lattice
  statement: "On a 1D lattice at $h/\\Delta x$ = 2 the dusty wave's damping error converges with $N$ to the lattice's limit (the $\\eta$ clipping's floor)."
  paper: {value: null, text: "Not in the paper"}
  reference: theory
  theory: lattice.d1case_h2p0__damping_rate_rel_error_model_limit
  theory_from: {computed: "the acoustic branch of the linearised SPH operator on the lattice at $N = 65536$ per wavelength (theory.lattice): the error left as $N$ grows"}
  ours: lattice.d1case_n256_h2p0__damping_rate_rel_error
  compare: abs
  tolerance: 0.003
  tolerance_why: "The time stepping's share of the damping error at 256 per wavelength is 0.06 percentage points, first order in $\\mathrm{d}t$ (measured at $h = \\Delta x$: -0.50, -0.25, -0.12, -0.06 % from 32 to 256); 0.3 leaves it five times over. The limit itself is not zero: $\\eta^2 = 0.001\\,h^2$ clips the drag of close pairs (-0.36 % at $h = \\Delta x$)."
  note: "Damping error {{ m.lattice.d1case_n32_h2p0__damping_rate_rel_error | fmt(3) }} at $N$ = 32 and {{ m.lattice.d1case_n256_h2p0__damping_rate_rel_error | fmt(3) }} at 256, against the lattice's limit {{ m.lattice.d1case_h2p0__damping_rate_rel_error_model_limit | fmt(3) }}."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [theory]

- id: lattice-2d-phase-h1p0
  section: lattice
  statement: "On a 2D lattice at $h/\\Delta x$ = 1 the dusty wave along $x$ moves within 1 % of the exact phase speed at every $N$ up to 64 per side ($K$ = 1, $h < c\\,t_\\mathrm{s}$)."
  paper: {value: null, text: "Not in the paper (1D only)"}
  reference: zero
  ours: lattice.d2axis_n64_h1p0__phase_speed_rel_error
  compare: abs
  tolerance: 0.01
  tolerance_why: "Twice the 1D bar: in 2D the finest lattice has 64 per side (four times fewer particles per wavelength than 1D's 256 would need for the same cost) and the time stepping's share is 0.3 percentage points there (the model's residual); 1 % fails the lattice errors of 3 to 13 % at non-whole $h/\\Delta x$."
  model:
    name: "the linearised SPH equations on the lattice"
    statement: "The linearised SPH equations on the same 2D lattice predict the run's error: in 2D the radial M4 kernel's transform is zero at no reciprocal-lattice wavenumber, so the error is the lattice's, at every $h/\\Delta x$."
    predicts: lattice.d2axis_n64_h1p0__phase_speed_rel_error_model
    inputs: computed
    compare: abs
    tolerance: 0.007
    tolerance_why: "The time stepping's share at 64 per side: up to 0.7 percentage points over the 2D runs (measured), first order in dt."
  note: "Along $x$ {{ m.lattice.d2axis_n16_h1p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2axis_n32_h1p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2axis_n64_h1p0__phase_speed_rel_error | fmt(3) }} at 16, 32, 64 per side; along the diagonal {{ m.lattice.d2diagonal_n16_h1p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2diagonal_n32_h1p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2diagonal_n64_h1p0__phase_speed_rel_error | fmt(3) }}. The lattice's largest linear growth rate at 64 per side: {{ m.lattice.d2axis_h1p0__max_growth_rate | fmt(3) }} $c/L$."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [model]

- id: lattice-2d-phase-h1p2
  section: lattice
  statement: "On a 2D lattice at $h/\\Delta x$ = 1.2 the dusty wave along $x$ moves within 1 % of the exact phase speed at every $N$ up to 64 per side ($K$ = 1, $h < c\\,t_\\mathrm{s}$)."
  paper: {value: null, text: "Not in the paper (1D only)"}
  reference: zero
  ours: lattice.d2axis_n64_h1p2__phase_speed_rel_error
  compare: abs
  tolerance: 0.01
  tolerance_why: "Twice the 1D bar: in 2D the finest lattice has 64 per side (four times fewer particles per wavelength than 1D's 256 would need for the same cost) and the time stepping's share is 0.3 percentage points there (the model's residual); 1 % fails the lattice errors of 3 to 13 % at non-whole $h/\\Delta x$."
  model:
    name: "the linearised SPH equations on the lattice"
    statement: "The linearised SPH equations on the same 2D lattice predict the run's error: in 2D the radial M4 kernel's transform is zero at no reciprocal-lattice wavenumber, so the error is the lattice's, at every $h/\\Delta x$."
    predicts: lattice.d2axis_n64_h1p2__phase_speed_rel_error_model
    inputs: computed
    compare: abs
    tolerance: 0.007
    tolerance_why: "The time stepping's share at 64 per side: up to 0.7 percentage points over the 2D runs (measured), first order in dt."
  note: "Along $x$ {{ m.lattice.d2axis_n16_h1p2__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2axis_n32_h1p2__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2axis_n64_h1p2__phase_speed_rel_error | fmt(3) }} at 16, 32, 64 per side; along the diagonal {{ m.lattice.d2diagonal_n16_h1p2__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2diagonal_n32_h1p2__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2diagonal_n64_h1p2__phase_speed_rel_error | fmt(3) }}. The lattice's largest linear growth rate at 64 per side: {{ m.lattice.d2axis_h1p2__max_growth_rate | fmt(3) }} $c/L$."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [model]

- id: lattice-2d-phase-h1p5
  section: lattice
  statement: "On a 2D lattice at $h/\\Delta x$ = 1.5 the dusty wave along $x$ moves within 1 % of the exact phase speed at every $N$ up to 64 per side ($K$ = 1, $h < c\\,t_\\mathrm{s}$)."
  paper: {value: null, text: "Not in the paper (1D only)"}
  reference: zero
  ours: lattice.d2axis_n64_h1p5__phase_speed_rel_error
  compare: abs
  tolerance: 0.01
  tolerance_why: "Twice the 1D bar: in 2D the finest lattice has 64 per side (four times fewer particles per wavelength than 1D's 256 would need for the same cost) and the time stepping's share is 0.3 percentage points there (the model's residual); 1 % fails the lattice errors of 3 to 13 % at non-whole $h/\\Delta x$."
  model:
    name: "the linearised SPH equations on the lattice"
    statement: "The linearised SPH equations on the same 2D lattice predict the run's error: in 2D the radial M4 kernel's transform is zero at no reciprocal-lattice wavenumber, so the error is the lattice's, at every $h/\\Delta x$."
    predicts: lattice.d2axis_n64_h1p5__phase_speed_rel_error_model
    inputs: computed
    compare: abs
    tolerance: 0.007
    tolerance_why: "The time stepping's share at 64 per side: up to 0.7 percentage points over the 2D runs (measured), first order in dt."
  note: "Along $x$ {{ m.lattice.d2axis_n16_h1p5__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2axis_n32_h1p5__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2axis_n64_h1p5__phase_speed_rel_error | fmt(3) }} at 16, 32, 64 per side; along the diagonal {{ m.lattice.d2diagonal_n16_h1p5__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2diagonal_n32_h1p5__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2diagonal_n64_h1p5__phase_speed_rel_error | fmt(3) }}. The lattice's largest linear growth rate at 64 per side: {{ m.lattice.d2axis_h1p5__max_growth_rate | fmt(3) }} $c/L$."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [model]

- id: lattice-2d-phase-h2p0
  section: lattice
  statement: "On a 2D lattice at $h/\\Delta x$ = 2 the dusty wave along $x$ moves within 1 % of the exact phase speed at every $N$ up to 64 per side ($K$ = 1, $h < c\\,t_\\mathrm{s}$)."
  paper: {value: null, text: "Not in the paper (1D only)"}
  reference: zero
  ours: lattice.d2axis_n64_h2p0__phase_speed_rel_error
  compare: abs
  tolerance: 0.01
  tolerance_why: "Twice the 1D bar: in 2D the finest lattice has 64 per side (four times fewer particles per wavelength than 1D's 256 would need for the same cost) and the time stepping's share is 0.3 percentage points there (the model's residual); 1 % fails the lattice errors of 3 to 13 % at non-whole $h/\\Delta x$."
  model:
    name: "the linearised SPH equations on the lattice"
    statement: "The linearised SPH equations on the same 2D lattice predict the run's error: in 2D the radial M4 kernel's transform is zero at no reciprocal-lattice wavenumber, so the error is the lattice's, at every $h/\\Delta x$."
    predicts: lattice.d2axis_n64_h2p0__phase_speed_rel_error_model
    inputs: computed
    compare: abs
    tolerance: 0.007
    tolerance_why: "The time stepping's share at 64 per side: up to 0.7 percentage points over the 2D runs (measured), first order in dt."
  note: "Along $x$ {{ m.lattice.d2axis_n16_h2p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2axis_n32_h2p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2axis_n64_h2p0__phase_speed_rel_error | fmt(3) }} at 16, 32, 64 per side; along the diagonal {{ m.lattice.d2diagonal_n16_h2p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2diagonal_n32_h2p0__phase_speed_rel_error | fmt(3) }}, {{ m.lattice.d2diagonal_n64_h2p0__phase_speed_rel_error | fmt(3) }}. The lattice's largest linear growth rate at 64 per side: {{ m.lattice.d2axis_h2p0__max_growth_rate | fmt(3) }} $c/L$."
  checked_in: "study lattice"
  robustness:
    from: robustness_lattice
    variations: [dt_half]
    fixed: [model]

- id: glass-2d-phase-axis
  section: glass
  statement: "On a relaxed 2D glass ($h = 1.2\\Delta x$) the dusty wave along $x$ converges in phase speed with $N$ (32 and 64 per side)."
  paper: {value: null, text: "Not in the paper, which runs on lattices; relaxed glasses are what SPH users run on"}
  reference: zero
  ours: glass.d2glassaxis_n64_h1p2__phase_speed_rel_error
  compare: abs
  tolerance: 0.01
  tolerance_why: "The 2D lattice bar (1 %): a disordered set has no lattice error to stall at, so a converging error should be within it at 64 per side; the seed-to-seed scatter of the phase error is ±0.2 percentage points (three seeds, measured)."
  note: "Phase error {{ m.glass.d2glassaxis_n32_h1p2__phase_speed_rel_error | fmt(3) }} at 32 per side and {{ m.glass.d2glassaxis_n64_h1p2__phase_speed_rel_error | fmt(3) }} at 64; damping error {{ m.glass.d2glassaxis_n32_h1p2__damping_rate_rel_error | fmt(3) }} and {{ m.glass.d2glassaxis_n64_h1p2__damping_rate_rel_error | fmt(3) }}. The coincident partner carries no drag: the summed drag rate is {{ m.glass.d2glassaxis_n64_h1p2__drag_sum | fmt(3) }} of the continuum's."
  checked_in: "study glass"
  robustness:
    from: robustness_glass
    variations: [dt_half]

- id: glass-2d-phase-diagonal
  section: glass
  statement: "On a relaxed 2D glass ($h = 1.2\\Delta x$) the dusty wave along the diagonal converges in phase speed with $N$ (32 and 64 per side)."
  paper: {value: null, text: "Not in the paper, which runs on lattices; relaxed glasses are what SPH users run on"}
  reference: zero
  ours: glass.d2glassdiagonal_n64_h1p2__phase_speed_rel_error
  compare: abs
  tolerance: 0.01
  tolerance_why: "The 2D lattice bar (1 %): a disordered set has no lattice error to stall at, so a converging error should be within it at 64 per side; the seed-to-seed scatter of the phase error is ±0.2 percentage points (three seeds, measured)."
  note: "Phase error {{ m.glass.d2glassdiagonal_n32_h1p2__phase_speed_rel_error | fmt(3) }} at 32 per side and {{ m.glass.d2glassdiagonal_n64_h1p2__phase_speed_rel_error | fmt(3) }} at 64; damping error {{ m.glass.d2glassdiagonal_n32_h1p2__damping_rate_rel_error | fmt(3) }} and {{ m.glass.d2glassdiagonal_n64_h1p2__damping_rate_rel_error | fmt(3) }}. The coincident partner carries no drag: the summed drag rate is {{ m.glass.d2glassdiagonal_n64_h1p2__drag_sum | fmt(3) }} of the continuum's."
  checked_in: "study glass"
  robustness:
    from: robustness_glass
    variations: [dt_half]

- id: glass-2d-pairing
  section: glass
  statement: "A relaxed M4 glass (no particle pairs) exists in 2D at $h/\\Delta x$ = 1.5, where the 2D lattice's error is −10 to −13 %."
  paper: {value: null, text: "Not in the paper"}
  reference: zero
  ours: glass.pairing_h1p5__paired_fraction
  compare: abs
  tolerance: 0.0
  tolerance_why: "A glass has no pair: any paired particle (a neighbour within $0.5\\Delta x$) is the M4 pairing instability [@dehnen2012], not a relaxed uniform set."
  note: "Fraction of particles paired after the minimisation: {{ m.glass.pairing_h1p2__paired_fraction | fmt(2) }} at $h/\\Delta x$ = 1.2, {{ m.glass.pairing_h1p3__paired_fraction | fmt(2) }} at 1.3, {{ m.glass.pairing_h1p5__paired_fraction | fmt(2) }} at 1.5, {{ m.glass.pairing_h2p0__paired_fraction | fmt(2) }} at 2."
  checked_in: "study glass"
  robustness: {none: "a minimisation of a fixed energy from a seeded start: no time step, no pair order and no choice of the paper enters; the seed's effect is the scatter of the glass runs"}
