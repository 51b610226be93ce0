# Beyond the paper (issue 14): a remedy for each failure the suite found, measured on the test where
# the paper's scheme fails (dustysph.studies.remedies). The paper's scheme stays the default
# everywhere; every remedy is a case key. Resolutions: the 1D runs are those of the failures
# themselves (the dispersion study's 64 per wavelength with h = dx, the pulse at the consistent
# parameters); the 3D dustybox is the dustybox study's 8^3 lattice; the 2D/3D waves are the
# dustywave_dims runs. About 25 s on one core.
order: 160               # its report section's place among the declared studies
priority: 10              # the Snakemake priority of its job: long chains start first
description: "The remedies beyond the paper: midpoint reconstruction, Strang coupling, the symmetric sweep and the drag law (2.14), each on the test where the paper's scheme fails."
measure: dustysph.studies.remedies
plots: dustysph.plots.remedies
cases: [cases/dustywave.yaml, cases/waves.yaml, cases/dustybox.yaml, cases/two_streams.yaml]
inputs: [dustywave_dims]
tables: [remedies_damping, remedies_order, remedies_quadratic, remedies_quadratic_curves, remedies_dims]
figures: {remedies_damping: {}, remedies_order: {}, remedies_quadratic: {}}
robustness:
  split: 2       # two variations a job (each job's start-up, a second or two, paid half as often)
  # Each part rerun with the variation on top of every run it makes (runs: the parts a variation
  # reruns). The pair order is varied only in the drag law's runs: elsewhere the order is the remedy.
  # The self-convergence (order) is itself a study in dt. About 50 s in all on one core.
  priority: 10               # the end of the longest chain (dustywave_dims, its robustness, this)
  variations:
    h_plus: {kernel.h_factor: {add: 0.1}}
    dt_half: {time.dt: {scale: 0.5}, time.courant: {scale: 0.5}, time.steps: {scale: 2}}
    n_double: {gas.n: {scale: 2}, dust.n: {scale: 2}}
    order_random: {drag.order: random}
    h1p0: {kernel.h_factor: {replace: 1.0}}
    h1p2: {kernel.h_factor: {replace: 1.2}}
    h1p5: {kernel.h_factor: {replace: 1.5}}
    h2p0: {kernel.h_factor: {replace: 2.0}}
  # The h/dx scan (the claims' scans): each part at h/dx = 1, 1.2, 1.5, 2 where that is not its own h
  # (the damping and order parts' 1, the pulse's 1.3, the dustyboxes' 1.2, the two streams' 1.5). The
  # drag law's runs are not rerun at h = 2 dx: the 3D dustybox needs 10 per side there (the support
  # under half the box) and its quadratic-law runs then cost 38 s. The 2D/3D part is not scanned:
  # its paper-scheme runs are, in the dustywave_dims study.
  runs:
    h1p0: [pulse, quadratic]
    h1p2: [damping, order, pulse, quadratic]
    h1p5: [damping, order, pulse, quadratic]
    h2p0: [damping, order, pulse]
    h_plus: [damping, order, pulse, quadratic, dims]
    dt_half: [damping, pulse, quadratic]
    n_double: [damping]
    order_random: [quadratic]
  labels: {h_plus: "$h/\\Delta x + 0.1$", dt_half: "$\\mathrm{d}t/2$", n_double: "$2N$", order_random: "order=random",
           h1p0: "$h/\\Delta x = 1$", h1p2: "$h/\\Delta x = 1.2$", h1p5: "$h/\\Delta x = 1.5$", h2p0: "$h/\\Delta x = 2$"}
config:
  damping:
    # The over-damping at 64 per wavelength, h = dx (h / (c t_s) = 0.03, 0.94, 3.1 at K = 1, 30, 100),
    # at the paper's dt c/h = 0.3; t_end = 0.6 as the dispersion study (0.6 to 0.85 of a period).
    case: cases/dustywave.yaml
    set: {gas.n: 64, dust.n: 64, kernel.h_factor: 1.0, time.t_end: 0.6}
    K: [1, 30, 100]
    K_unchanged: 1          # "K = 1 unchanged": the reconstruction's change of the damping there
    bar: 0.03               # the issue's goal: damping within 3 % of the exact mode
    configurations:
      paper: {}
      reconstruction: {drag.reconstruction: limited}
      strang: {integrator: strang, drag.order: symmetric}
      remedies: {drag.reconstruction: limited, integrator: strang, drag.order: symmetric}
      remedies_dt_half: {drag.reconstruction: limited, integrator: strang, drag.order: symmetric, time.courant: 0.15}
  order:
    # Self-convergence in dt at K = 10, at the damping part's 64 per wavelength with h = dx: six levels,
    # dt c/h = 0.4 to 0.0125 (10 to 320 steps). What is compared is the mode's a(t_end)/a(0), whose
    # observed orders are those of the step's own amplification of the mode, not of the run's length
    # (tests/test_remedies.py::test_the_observed_orders_do_not_depend_on_t_end): a short t_end keeps
    # the finest levels cheap.
    case: cases/dustywave.yaml
    set: {gas.n: 64, dust.n: 64, kernel.h_factor: 1.0, drag.K: 10, time.t_end: 0.0625, output.every: 100000}
    courant: [0.4, 0.2, 0.1, 0.05, 0.025, 0.0125]
    configurations:
      paper: {}
      strang_gas_major: {integrator: strang}
      strang: {integrator: strang, drag.order: symmetric}
      strang_exponential: {integrator: strang, drag.order: symmetric, drag.scheme: exponential}
      remedies: {integrator: strang, drag.order: symmetric, drag.reconstruction: limited}
  pulse:
    # Fig. 3 at the consistent parameters (theta_g = 0.99), where the gas-major pulse is lopsided.
    case: cases/waves.yaml
    set: {gas.theta: 0.99, dust.theta: 0.01, time.t_end: 1.1}
    configurations:
      gas_major: {}
      symmetric: {drag.order: symmetric}
  quadratic:
    # The law (2.14), K = rho_g theta_d C_D |dv| / r_d, by backward Euler solved exactly per pair.
    # rest: dv0 = 1e-4 with C_D / r_d = 5000, so a |dv0| = 1 (a = 4 rho_g theta_d C_D / r_d here):
    # the dust moves 0.005 (1D) and 0.001 (3D) of a spacing, the lattice's arrangement is frozen; stream: dv0 = 1 with
    # C_D / r_d = 0.5, the same a |dv0| = 1, the dust streaming 44 (1D) and 11 (3D) spacings.
    dustybox:
      case: cases/dustybox.yaml
      set: {drag.law: quadratic, drag.scheme: backward_euler, drag.cd: 1.0}
      runs:
        d1_rest: {domain.dim: 1, gas.n: 32, dust.n: 32, dust.v0: 1.0e-4, drag.grain_radius: 2.0e-4}
        d3_rest: {domain.dim: 3, gas.n: 8, dust.n: 8, dust.v0: 1.0e-4, drag.grain_radius: 2.0e-4}
        d1_stream_paper: {domain.dim: 1, gas.n: 32, dust.n: 32, dust.v0: 1.0, drag.grain_radius: 2.0}
        d1_stream_dh: {domain.dim: 1, gas.n: 32, dust.n: 32, dust.v0: 1.0, drag.grain_radius: 2.0, drag.kernel: double_hump}
        d3_stream_paper: {domain.dim: 3, gas.n: 8, dust.n: 8, dust.v0: 1.0, drag.grain_radius: 2.0}
        d3_stream_dh: {domain.dim: 3, gas.n: 8, dust.n: 8, dust.v0: 1.0, drag.grain_radius: 2.0, drag.kernel: double_hump}
    two_streams:
      # Fig. 1 with (2.14): rho_g theta_d C_D / r_d = 10, the paper's K = 10 at the initial dv0 = 1.
      case: cases/two_streams.yaml
      set: {drag.law: quadratic, drag.cd: 1.0, drag.grain_radius: 0.05}
      runs:
        two_streams_paper: {}
        two_streams_dh: {drag.kernel: double_hump}
  dims:
    # The K = 30 waves of the 2D/3D study with both remedies (its own runs' overrides, read from it).
    study: dustywave_dims
    runs:
      d1_axis_k30: {run: d1_axis_k30, set: {drag.reconstruction: limited, integrator: strang, drag.order: symmetric}}
      d2_axis_k30: {run: d2_axis_k30, set: {drag.reconstruction: limited, integrator: strang, drag.order: symmetric}}
      d2_axis_k30_dt_half: {run: d2_axis_k30, set: {drag.reconstruction: limited, integrator: strang, drag.order: symmetric, time.courant: 0.15}}
      d2_diagonal_k30: {run: d2_diagonal_k30, set: {drag.reconstruction: limited, integrator: strang, drag.order: symmetric}}
      d3_axis_k30: {run: d3_axis_k30, set: {drag.reconstruction: limited, integrator: strang, drag.order: symmetric}}
report:
  - id: remedies
    title: "Beyond the paper: remedies for the failures, on the same tests"
    paragraphs:
      - >-
        Every remedy below is a case key whose default is the paper's scheme, and every claim in this section is the suite's
        own, beyond the paper: the paper proposes none of them. They answer the four failures found above: the over-damping of
        strongly coupled waves where $h > c\,t_\mathrm{s}$, the first-order coupling of pressure and drag in the section-6 step, the
        lopsided pulse of the gas-major sweep, and the velocity-dependent drag (2.14) that no test of the paper uses.
      - >-
        *Over-damping.* The pair drag acts on $(v_a - v_j) \cdot r_{aj}$, the velocities of particles a distance $r$ apart; where the
        velocity varies, that difference holds the change of the field across the pair, which the drag damps as if the phases
        slipped. `drag.reconstruction: limited` takes both velocities at the pair's midpoint, $v_a - G_a r/2$ and $v_j + G_j r/2$,
        with the gradients of each phase (linearly exact SPH gradients) and the MC limiter of van Leer applied to the two
        slopes along $r$, after @price2020; the pair update is unchanged otherwise, so momentum stays exact. On the
        linearised SPH equations (no time stepping) of the dusty wave at 64 per wavelength with $h = \Delta x$ it removes the
        over-damping: the damping error is {{ m.remedies.operator_paper_k30 | fmt(3) }} and {{ m.remedies.operator_paper_k100 | fmt(3) }}
        at $K$ = 30 and 100 without it, {{ m.remedies.operator_reconstruction_k30 | fmt(2) }} and
        {{ m.remedies.operator_reconstruction_k100 | fmt(2) }} with it. In the runs at the paper's $\mathrm{d}t$ the picture is different:
        with the paper's section-6 step the reconstruction gives {{ m.remedies.damping_reconstruction_k30 | fmt(3) }} and
        {{ m.remedies.damping_reconstruction_k100 | fmt(3) }}, under-damped, where the paper's scheme gave
        {{ m.remedies.damping_paper_k30 | fmt(3) }} and {{ m.remedies.damping_paper_k100 | fmt(3) }}. The paper's scheme at
        $K$ = 30 is close only because two errors cancel: the spatial over-damping and the first-order time splitting, which at
        $b = \mathrm{d}t/t_\mathrm{s}$ = {{ m.remedies.b_paper_k30 | fmt(2) }} and {{ m.remedies.b_paper_k100 | fmt(2) }} carries the phases'
        relative drift at $b/(e^b - 1)$ of the exact (a split step's steady drift, `theory.drag.lie_drift_factor`):
        {{ m.remedies.drift_lie_k30 | fmt(3) }} and {{ m.remedies.drift_lie_k100 | fmt(3) }}, which with the reconstructed
        operator predicts {{ m.remedies.model_reconstruction_k30 | fmt(3) }} and {{ m.remedies.model_reconstruction_k100 | fmt(3) }}.
      - >-
        *Second-order coupling.* `integrator: strang` is half a drag step at the start state, the section-6 step without its drag,
        and half a drag step at the end state; with `drag.order: symmetric` each drag half-step is itself symmetric (a forward
        sweep, then the same pairs backward). The Strang split was chosen over a pairwise exponential update carrying the other
        forces [@loren2014] because it composes the paper's own pieces unchanged (its predictor–corrector and
        any drag scheme, with the drag's implicit sweeps intact), and because such an exponential update drives each pair to
        its own terminal velocity, set by that pair's share of the drag, while in a Gauss–Seidel sweep over many pairs per
        particle the right terminal velocity is the collective one. Its order is measured by self-convergence in $\mathrm{d}t$ on the
        dusty wave at $K$ = 10, 64 per wavelength with $h = \Delta x$: $\mathrm{d}t\,c/h$ from {{ m.remedies.order_courant[0] | fmt(1) }} down to
        {{ m.remedies.order_courant[-1] | fmt(3) }}, each level's $\mathrm{d}t$ half the one before ($b = \mathrm{d}t/t_\mathrm{s}$ from
        {{ m.remedies.order_b[0] | fmt(2) }} to {{ m.remedies.order_b[-1] | fmt(2) }}). What converges is the wave: the
        right-moving mode's decay $|a(t)/a(0)|$ and phase $\arg a(t)/a(0)$ at the end of the run, each a ladder of values whose
        observed orders are the report's one definition of convergence (that of the claims' convergence column: $p_i =
        \log_2(|q_i - q_{i+1}| / |q_{i+1} - q_{i+2}|)$, and a claimed order holds only if the last two meet it). With symmetric
        sweeps of the paper's two-stage update: decay {{ m.remedies.order_strang_amplitude_convergence }}, phase
        {{ m.remedies.order_strang_phase_convergence }}. The orders fall from level to level, as a first-order term does
        beside a second-order one once $\mathrm{d}t$ is small enough for it to dominate. That term is the two-stage update's own: its
        local error $0.01\,b^2$ of (4.4) makes it first order in the end, with a constant small enough that the coarse levels
        show nearly 2; an error $A\,\mathrm{d}t^2 + B\,\mathrm{d}t$ fitted to the first order (`studies.remedies.two_term_orders`) predicts the
        decay's next orders as {{ m.remedies.order_strang_amplitude_two_term[1:] | map('fmt', 3) | join(', ') }}. With the
        exact pair update (`drag.scheme: exponential`): decay {{ m.remedies.order_strang_exponential_amplitude_convergence }},
        phase {{ m.remedies.order_strang_exponential_phase_convergence }}, second order at every level. The paper's step:
        decay {{ m.remedies.order_paper_amplitude_convergence }}, first order. Strang with gas-major sweeps: decay
        {{ m.remedies.order_strang_gas_major_amplitude_convergence }}, phase {{ m.remedies.order_strang_gas_major_phase_convergence }},
        falling faster than with the symmetric sweep (a one-directional sweep is a first-order splitting of the pairs).
        With the reconstruction added to Strang and symmetric two-stage sweeps: decay
        {{ m.remedies.order_remedies_amplitude_convergence }}. Strang's steady drift is $(b/2) \coth(b/2)$ of
        the exact (`theory.drag.strang_drift_factor`), second order but still {{ m.remedies.drift_strang_k100 | fmt(2) }} at
        $b$ = {{ m.remedies.b_paper_k100 | fmt(2) }}.
      - >-
        *Both together* (reconstruction, Strang, symmetric sweeps) at the paper's $\mathrm{d}t$ the damping error is
        {{ m.remedies.damping_remedies_k1 | fmt(2) }}, {{ m.remedies.damping_remedies_k30 | fmt(2) }} and
        {{ m.remedies.damping_remedies_k100 | fmt(2) }} at $K$ = 1, 30 and 100 (paper: {{ m.remedies.damping_paper_k1 | fmt(2) }},
        {{ m.remedies.damping_paper_k30 | fmt(3) }}, {{ m.remedies.damping_paper_k100 | fmt(3) }}); the drift model with the
        reconstructed operator predicts {{ m.remedies.model_remedies_k30 | fmt(2) }} and {{ m.remedies.model_remedies_k100 | fmt(2) }}.
        At $\mathrm{d}t/2$ the $K$ = 100 error is {{ m.remedies.damping_remedies_dt_half_k100 | fmt(2) }} (predicted
        {{ m.remedies.model_remedies_dt_half_k100 | fmt(2) }}). At $K$ = 1, where $h \ll c\,t_\mathrm{s}$, the reconstruction changes the damping
        error by {{ m.remedies.k1_change_reconstruction | fmt(2) }}. In 2D and 3D (the $K$ = 30 waves of the 2D/3D section) the
        remedies take the damping error from {{ m.remedies.dims_d2_axis_k30_damping_paper | fmt(3) }} to
        {{ m.remedies.dims_d2_axis_k30_damping | fmt(2) }} (2D, along $x$; {{ m.remedies.dims_d2_axis_k30_dt_half_damping | fmt(2) }}
        at $\mathrm{d}t/2$), from {{ m.remedies.dims_d2_diagonal_k30_damping_paper | fmt(3) }} to {{ m.remedies.dims_d2_diagonal_k30_damping | fmt(2) }}
        (2D, diagonal) and from {{ m.remedies.dims_d3_axis_k30_damping_paper | fmt(3) }} to {{ m.remedies.dims_d3_axis_k30_damping | fmt(3) }}
        (3D): at 32 per side with $h = 2\Delta x$ ($kh$ = 0.39) the reconstruction's second-order residual is larger than at 64 per
        wavelength with $h = \Delta x$, and the 3D lattice of 12 per side ($kh$ = 1.05) resolves the wave with neither scheme.
      - >-
        *The symmetric sweep.* At the consistent parameters the gas-major pulse's two halves move at
        {{ m.remedies.pulse_speed_right_gas_major | fmt(4) }} and {{ m.remedies.pulse_speed_left_gas_major | fmt(4) }}, an asymmetry of
        {{ m.remedies.pulse_asymmetry_gas_major | fmt(2) }}; with `drag.order: symmetric` they move at
        {{ m.remedies.pulse_speed_right_symmetric | fmt(4) }} and {{ m.remedies.pulse_speed_left_symmetric | fmt(4) }}
        ({{ m.remedies.pulse_asymmetry_symmetric | fmt(2) }}), with the same pair updates
        ({{ m.remedies.pulse_pair_updates_symmetric }} against {{ m.remedies.pulse_pair_updates_gas_major }}). The benchmark at
        {{ m.performance.symmetric_n }} particles per phase times its two sweeps at {{ m.performance.symmetric_sweeps_over_gas_major | fmt(3) }}
        of two gas-major sweeps (the best of interleaved samples of each, in CPU time; the backward sweep walks the
        pair list downwards).
      - >-
        *The drag law (2.14).* `drag.law: quadratic` sets $K_{aj} = \rho_\mathrm{g} \theta_\mathrm{d} C_\mathrm{D} |v_a - v_j| / r_\mathrm{d}$ for each pair (the full relative
        speed, of which the pair update changes only the part along $r$); backward Euler then solves $x_1 (1 + c\,|\Delta v_1|) = x_0$ exactly
        for the pair (a quadratic in 1D, Newton's method, monotone from an upper bound, otherwise). In a dustybox nearly at rest
        it follows $\Delta v = \Delta v_0/(1 + a|\Delta v_0|\,t)$: the fitted decay over the continuum's is
        {{ m.remedies.quad_d1_rest_decay_over_continuum | fmt(4) }} in 1D and {{ m.remedies.quad_d3_rest_decay_over_continuum | fmt(4) }}
        in 3D (the lattices' summed rates {{ m.remedies.quad_d1_rest_summed_rate | fmt(4) }} and {{ m.remedies.quad_d3_rest_summed_rate | fmt(4) }}),
        largest deviation of $\Delta v/\Delta v_0$ from the exact solution {{ m.remedies.quad_d1_rest_deviation | fmt(2) }} and
        {{ m.remedies.quad_d3_rest_deviation | fmt(2) }}. Streaming, the paper's kernel decays at {{ m.remedies.quad_d1_stream_paper_decay_over_continuum | fmt(3) }}
        (1D) and {{ m.remedies.quad_d3_stream_paper_decay_over_continuum | fmt(3) }} (3D) of the continuum's, as the constant-$K$
        dustybox does (the drag averages over the particles' arrangements), the double hump at
        {{ m.remedies.quad_d1_stream_dh_decay_over_continuum | fmt(4) }} and {{ m.remedies.quad_d3_stream_dh_decay_over_continuum | fmt(4) }}.
        The two streams of Fig. 1 under (2.14) ($K$ = 10 at the initial $\Delta v_0$ = 1) end with $\Delta v$ = {{ m.remedies.quad_two_streams_paper_relative_velocity_final | fmt(3) }}
        against the continuum's {{ m.remedies.quad_two_streams_paper_relative_velocity_continuum_final | fmt(3) }}
        (double hump: {{ m.remedies.quad_two_streams_dh_relative_velocity_final | fmt(3) }}).
      - >-
        *How far the remedies hold.* Rerun at $h = 1.1\,\Delta x$ (the robustness variation $h/\Delta x + 0.1$, a non-integer ratio at which the
        two staggered lattices couple through the kernel sums, as in the pulse and layer studies), the over-damping remedy loses
        most of what it gains at $h = \Delta x$: the reconstructed operator damps the $K$ = 30 and $K$ = 100 modes by
        {{ m.robustness_remedies["remedies.operator_reconstruction_k30@h_plus"] | fmt(2) }} and {{ m.robustness_remedies["remedies.operator_reconstruction_k100@h_plus"] | fmt(2) }}
        (the paper's operator: {{ m.robustness_remedies["remedies.operator_paper_k100@h_plus"] | fmt(3) }} at $K$ = 100), the runs with both remedies by
        {{ m.robustness_remedies["remedies.damping_remedies_k30@h_plus"] | fmt(2) }} and {{ m.robustness_remedies["remedies.damping_remedies_k100@h_plus"] | fmt(2) }}.
        The orders of the mode's decay there: with symmetric two-stage sweeps
        {{ m.robustness_remedies["remedies.order_strang_amplitude_convergence@h_plus"] }}, with the exact pair update
        {{ m.robustness_remedies["remedies.order_strang_exponential_amplitude_convergence@h_plus"] }}, the paper's step
        {{ m.robustness_remedies["remedies.order_paper_amplitude_convergence@h_plus"] }}.
        (Every level of the self-convergence ends at the same time, the coarsest level's: run each to the step nearest $t_\mathrm{end}$
        and, where $\mathrm{d}t$ does not divide $t_\mathrm{end}$, the levels end up to $\mathrm{d}t/2$ apart, a first-order difference of the measurement
        that hides the scheme's order at non-integer $h/\Delta x$.) Refined to 128 per wavelength
        ($2N$, $h = \Delta x$) the remedies improve: {{ m.robustness_remedies["remedies.damping_remedies_k30@n_double"] | fmt(2) }} and
        {{ m.robustness_remedies["remedies.damping_remedies_k100@n_double"] | fmt(2) }}. The claims of this section carry these reruns in their
        robustness column; the suite has not yet separated the lattice coupling from the reconstruction's own error at
        non-integer $h/\Delta x$.
    figures:
      - path: results/figures/remedies_damping.svg
        caption: "The dusty wave at 64 per wavelength, $h = \\Delta x$, $\\mathrm{d}t\\,c/h$ = 0.3: |damping error| against $K$ for the paper's scheme and each remedy, with the linearised SPH operators (no time stepping) with and without the reconstruction."
      - path: results/figures/remedies_order.svg
        caption: "Self-convergence in $\\mathrm{d}t$ on the dusty wave at $K$ = 10 (64 per wavelength, $h = \\Delta x$): the change of the right-moving mode's decay $|a(t)/a(0)|$ and phase $\\arg a(t)/a(0)$ at $t_\\mathrm{end}$ when $\\mathrm{d}t$ is halved, against $\\mathrm{d}t$, for the paper's step and the Strang splits; the legend gives each ladder's last two observed orders, on which an order is judged."
      - path: results/figures/remedies_quadratic.svg
        caption: "The dustybox under the drag law (2.14) in 1D and 3D, nearly at rest and streaming, with both drag kernels, against the exact $\\Delta v_0/(1 + a|\\Delta v_0|\\,t)$ (lines)."
    tables:
      - path: results/tables/remedies_damping.csv
        caption: "The dusty wave at 64 per wavelength: damping and phase errors of the paper's scheme and of each remedy, and of the linearised SPH operators."
      - path: results/tables/remedies_order.csv
        caption: "Self-convergence at $K$ = 10: per level the mode's decay and phase at $t_\\mathrm{end}$, their change when $\\mathrm{d}t$ is halved and the observed order $p_i$ from that level."
      - path: results/tables/remedies_quadratic.csv
        caption: "The drag law (2.14): dustyboxes and the two streams against the exact solution."
      - path: results/tables/remedies_dims.csv
        caption: "The remedies in the $K$ = 30 waves of the 2D/3D study, beside the paper's scheme."
