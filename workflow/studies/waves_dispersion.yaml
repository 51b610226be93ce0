# The periodic dusty wave at every drag strength (goes past Monaghan 1997, which checks only the limits
# (7.1), (7.2)): cases/dustywave.yaml, one travelling Fourier mode, for every K of the config at each
# resolution, measured by dustysph.studies.waves_dispersion against the exact roots of the cubic, the
# linearised SPH operator and the drag-smoothed continuum, drawn by dustysph.plots.waves. Beside them
# the time stepping's share of the error (K = 10 over dt) and a long run at the strongest drag (its
# stability). Every run to t = 0.6 (0.6 to 0.85 of a period at c = 1 to 0.71) but the stability runs.
# About 9 s in all on one core.
order: 35                # its report sections' place among the declared studies
description: "The dusty wave at every drag strength: phase speed and damping against K at three resolutions, against the exact dispersion relation, the linearised SPH operator and the drag-smoothed continuum."
measure: dustysph.studies.waves_dispersion
plots: dustysph.plots.waves
case: cases/dustywave.yaml
paper: [waves]                # the paper's reported numbers it reads (src/dustysph/data/)
tables: [waves_dispersion, waves_dispersion_summary, waves_dispersion_theory]
figures: {waves_dispersion: {}, waves_overdamping: {}}
grids:
  dispersion:            # every K of the config at each resolution
    label: "{resolution}_K{K}"
    set: {time.t_end: 0.6}
    axes:
      resolution:
        values:
          n32_h1: {gas.n: 32, dust.n: 32, kernel.h_factor: 1}
          # the case's own: 64 per wavelength, h = dx (the claims' resolution, so a variation's N or h applies)
          n64_h1: {}
          n64_h1p3: {kernel.h_factor: 1.3}   # the paper's h / dx
      K: {key: drag.K, values: {config: K}}
  zero_drag:             # K = 0 at each resolution (the same resolutions as grid dispersion): (7.1)
    label: "{resolution}_K0"
    set: {time.t_end: 0.6, drag.K: 0, physics.drag: false}
    axes:
      resolution:
        values:
          n32_h1: {gas.n: 32, dust.n: 32, kernel.h_factor: 1}
          n64_h1: {}
          n64_h1p3: {kernel.h_factor: 1.3}
  dt_check:              # time stepping's share of the error: K = 10 at n32_h1 over dt, and an exact frozen drag solve
    label: "dt_check_{step}"
    set: {gas.n: 32, dust.n: 32, kernel.h_factor: 1, time.t_end: 0.6, drag.K: 10}
    axes:
      step:
        values:
          c0p3: {time.courant: 0.3}
          c0p15: {time.courant: 0.15}
          c0p075: {time.courant: 0.075}
          exact: {time.courant: 0.3, drag.scheme: exact}
  stability:             # a long run at the strongest drag (dt/t_s ~ 190), n32_h1: does the section-6 step stay bounded?
    label: "stability_{scheme}"
    set: {gas.n: 32, dust.n: 32, kernel.h_factor: 1, drag.K: 10000, time.t_end: 1.5}
    axes:
      scheme: {key: drag.scheme, values: [two_stage, exact]}
config:
  K: [0.01, 0.1, 1, 3, 10, 30, 100, 1000, 10000]
  K_line: [0.01, 10000, 121]           # dense grid of the exact curves: from, to, points
  quality_bar_rel: 0.02                # the issue's target where h < c t_s
  K_overdamping_example: 100           # a K past h = c t_s quoted in the report
  reference_resolution: n64_h1         # the one whose drag-smoothed theory gives the predicted threshold
config_schema:
  type: object
  additionalProperties: false
  required: [K, K_line, quality_bar_rel, K_overdamping_example, reference_resolution]
  properties:
    K: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, uniqueItems: true}
    K_line:
      type: array
      prefixItems: [{type: number, exclusiveMinimum: 0}, {type: number, exclusiveMinimum: 0}, {type: integer, minimum: 1}]
      minItems: 3
      maxItems: 3
    quality_bar_rel: {type: number, exclusiveMinimum: 0}
    K_overdamping_example: {type: number, exclusiveMinimum: 0}
    reference_resolution: {enum: [n32_h1, n64_h1, n64_h1p3]}   # a resolution of grid dispersion
robustness:
  # The claims' runs (64 per wavelength, h = dx: no drag, and K = 30, the strongest K of the config with
  # h < c t_s there) rerun in each pair order, at h/dx = 0.9, 1.1 and the paper's 1.3, at 2dt, dt/2, N/2
  # and 2N. The runs do not set N or h themselves (the case's own), so each variation's value applies.
  # The h/dx scan of the claims (issue 20): h/dx = 1.2, 1.3 (h_paper), 1.5, 2 besides their own 1; the
  # strongest resolved K stays the declared resolution's (K = 30), whatever h the scan sets.
  # About 6 s in all on one core: one job.
  split: false
  variations:
    order_dust_major: {drag.order: dust_major}
    order_distance: {drag.order: distance}
    order_random: {drag.order: random}
    h_minus: {kernel.h_factor: 0.9}
    h_plus: {kernel.h_factor: 1.1}
    h_paper: {kernel.h_factor: 1.3}
    h1p2: {kernel.h_factor: 1.2}
    h1p5: {kernel.h_factor: 1.5}
    h2p0: {kernel.h_factor: 2.0}
    dt_double: {time.courant: 0.6}
    dt_half: {time.courant: 0.15}
    n_half: {gas.n: 32, dust.n: 32}
    n_double: {gas.n: 128, dust.n: 128}
  runs:
    default: [n64_h1_K0, n64_h1_K30]
  labels: {order_dust_major: "order=dust-major", order_distance: "order=distance", order_random: "order=random",
           h_minus: "$h/\\Delta x - 0.1$", h_plus: "$h/\\Delta x + 0.1$", h_paper: "$h/\\Delta x = 1.3$ (the paper's)", dt_double: "$2\\,\\mathrm{d}t$",
           dt_half: "$\\mathrm{d}t/2$", n_half: "$N/2$", n_double: "$2N$", h1p2: "$h/\\Delta x = 1.2$", h1p5: "$h/\\Delta x = 1.5$", h2p0: "$h/\\Delta x = 2$"}
report:
  - id: waves-dispersion
    title: "Dusty waves at every drag strength"
    paragraphs:
      - >-
        The paper checks only the two limits of the drag. We check the whole range against the exact linear theory
        of the same two-fluid model (the dusty wave of @laibe2011; src/dustysph/theory/waves.py: the cubic dispersion relation and $\exp(M t)\,y_0$).
        Medium: $\theta_\mathrm{g}$ = {{ m.waves_dispersion.theta_g }}, $\rho_\mathrm{d}$ = {{ m.waves_dispersion.rho_d | fmt }}, $c_0$ = {{ m.waves_dispersion.c0 }}, for which (7.1) is
        {{ m.waves_dispersion.c_no_drag | fmt(4) }} and (7.2) {{ m.waves_dispersion.c_infinite_drag | fmt(4) }}.
        {{ m.waves_dispersion.wavelengths }} wavelength in a periodic box of length {{ m.waves_dispersion.box_length | fmt }}
        ($k$ = {{ m.waves_dispersion.wavenumber | fmt(4) }}), gas and dust staggered, the exact right-moving eigenmode at
        gas-velocity amplitude {{ m.waves_dispersion.amplitude | fmt }} $c_0$ in all four fields: positions displaced by the Lagrangian
        displacement of continuity and $\hat\rho$, $\theta_\mathrm{g}$ set by summation over the displaced particles (so that the static
        modes continuity SPH adds are not excited), then run for $t$ = {{ m.waves_dispersion.t_end }}.
        Resolutions: {{ m.waves_dispersion.n_n32_h1 }} and {{ m.waves_dispersion.n_n64_h1 }} particles per phase with $h = \Delta x$,
        and {{ m.waves_dispersion.n_n64_h1p3 }} with the paper's $h = 1.3\Delta x$. $h = \Delta x$ is chosen because the M4 lattice sums are
        exact there (section "Waves"); at $1.3\Delta x$ they are not, and the rows below show what that costs.
      - >-
        *Measurement.* At every output the fields of each phase are projected on $e^{ikx}$ over its particles, giving
        $y(t) = [\delta\hat\rho_\mathrm{g}, \delta\hat\rho_\mathrm{d}, v_\mathrm{g}, v_\mathrm{d}]$; the component along the right-moving eigenvector (left eigenvector of $M$)
        removes the other three modes exactly; a straight-line fit of $\log a(t)$ gives the damping rate (real part)
        and the phase speed (imaginary part over $k$). Fed the exact solution the method returns the root of the
        cubic to the precision of the particle sampling (tests/test_waves_dustywave.py).
      - >-
        *Quality bar: phase speed and damping within {{ (m.waves_dispersion.quality_bar_rel * 100) | fmt(1) }} % of exact
        where* $h < c\,t_\mathrm{s}$*.* With {{ m.waves_dispersion.n_n32_h1 }} per wavelength ($K$ ≤ {{ m.waves_dispersion.K_max_resolved_n32_h1 | fmt }})
        the largest errors are {{ (m.waves_dispersion.max_abs_phase_rel_error_resolved_n32_h1 * 100) | fmt(2) }} % in phase speed and
        {{ (m.waves_dispersion.max_abs_damping_rel_error_resolved_n32_h1 * 100) | fmt(2) }} % in damping
        (bar met: {{ m.waves_dispersion.meets_bar_n32_h1 }} of 1). With {{ m.waves_dispersion.n_n64_h1 }} ($K$ ≤ {{ m.waves_dispersion.K_max_resolved_n64_h1 | fmt }})
        they are {{ (m.waves_dispersion.max_abs_phase_rel_error_resolved_n64_h1 * 100) | fmt(2) }} % and
        {{ (m.waves_dispersion.max_abs_damping_rel_error_resolved_n64_h1 * 100) | fmt(2) }} % (bar met:
        {{ m.waves_dispersion.meets_bar_n64_h1 }} of 1), the damping error largest at $K$ =
        {{ m.waves_dispersion.K_of_max_damping_error_resolved_n64_h1 | fmt }}. At $h = 1.3\Delta x$: {{ (m.waves_dispersion.max_abs_phase_rel_error_resolved_n64_h1p3 * 100) | fmt(2) }} %
        and {{ (m.waves_dispersion.max_abs_damping_rel_error_resolved_n64_h1p3 * 100) | fmt(3) }} % (not met).
      - >-
        *Why, with numbers.* Two errors of opposite sign set the damping. The kernel over-damps (next section):
        the linearised SPH operator, which has no time stepping, is already
        {{ (m.waves_dispersion.max_abs_damping_rel_error_sph_linear_resolved_n64_h1 * 100) | fmt(2) }} % above exact at the
        largest resolved $K$ with {{ m.waves_dispersion.n_n64_h1 }} per wavelength. The time stepping under-damps: section 6
        applies the explicit pressure kick and then the implicit drag, a sequential splitting whose error is first
        order in $\mathrm{d}t/t_\mathrm{s}$. At $K$ = {{ m.waves_dispersion.dt_check_K | fmt }} ({{ m.waves_dispersion.dt_check_resolution | words }}) the run's
        damping error minus the operator's is {{ (m.waves_dispersion.dt_check_time_stepping_share[0] * 100) | fmt(2) }},
        {{ (m.waves_dispersion.dt_check_time_stepping_share[1] * 100) | fmt(2) }} and
        {{ (m.waves_dispersion.dt_check_time_stepping_share[2] * 100) | fmt(2) }} % at $\mathrm{d}t/t_\mathrm{s}$ =
        {{ m.waves_dispersion.dt_check_dt_over_ts[0] | fmt(2) }}, {{ m.waves_dispersion.dt_check_dt_over_ts[1] | fmt(2) }},
        {{ m.waves_dispersion.dt_check_dt_over_ts[2] | fmt(2) }} (order {{ m.waves_dispersion.dt_check_order | fmt(2) }}), and an exact
        frozen drag solve $\exp(-A\,\mathrm{d}t)$ in place of the two sweeps gives {{ (m.waves_dispersion.dt_check_time_stepping_share_exact_drag * 100) | fmt(2) }} %:
        the Gauss–Seidel sweeps add almost nothing, the pressure/drag splitting is the error. The coarser run meets
        the bar partly because the two errors cancel. The phase speed is robust: within
        {{ (m.waves_dispersion.max_abs_phase_rel_error_resolved_n32_h1 * 100) | fmt(2) }} % everywhere $h < c\,t_\mathrm{s}$ with $h = \Delta x$.
      - >-
        $h = 1.3\Delta x$*.* With no drag the {{ m.waves_dispersion.n_n64_h1p3 }}-per-wavelength wave moves at
        {{ m.waves_dispersion.zero_drag_phase_speed_n64_h1p3 | fmt(4) }} against (7.1) = {{ m.waves_dispersion.c_no_drag | fmt(4) }}.
        At small $K$ the damping is several times too large
        ({{ (m.waves_dispersion.max_abs_damping_rel_error_resolved_n64_h1p3 * 100) | fmt(3) }} % at $K$ = {{ m.waves_dispersion.K_of_max_damping_error_resolved_n64_h1p3 | fmt }}): the lattice ripple of the
        dust volume fraction seen through the second sum of (2.18) couples the gas lattice to the dust lattice with a
        stiffness that grows as $1/\Delta x^2$ at fixed $h/\Delta x$, so this error does not converge with resolution. At $h = \Delta x$ the
        ripple vanishes and the runs converge (tests/test_waves_dustywave.py measures order 2 for the linearised
        operator).
    figures:
      - path: results/figures/waves_dispersion.svg
        caption: >-
          Phase speed (top) and damping rate (bottom) of the dusty wave against $K$: exact roots of the cubic (black),
          SPH runs at three resolutions (symbols), and the drag-smoothed continuum theory of each (dashed).
    tables:
      - path: results/tables/waves_dispersion_summary.csv
        caption: "Every dusty-wave run: the exact root, the linearised SPH operator and the run."

  - id: waves-overdamping
    title: "Where the scheme over-damps"
    paragraphs:
      - >-
        Later work reports that two-fluid SPH over-damps strong drag unless $h \lesssim c_\mathrm{s} t_\mathrm{s}$. This scheme does, and the
        cause can be written down. With exact lattice sums the SPH drag (2.17) acts on a Fourier mode as
        $K (v_\mathrm{g} - \hat W(kh)\,v_\mathrm{d})/\hat\rho_\mathrm{g}$ (and likewise for the dust), $\hat W = \mathrm{sinc}^4(kh/2)$ the kernel's transform: the pairs
        couple velocities a kernel width apart, so to $O(k^2)$ the drag carries a viscosity $K h^2/6$ on each phase and
        the wave damps at an extra $\nu k^2/2$ with $\nu = K h^2/(3(\hat\rho_\mathrm{g} + \hat\rho_\mathrm{d}))$. Since the physical damping falls as $1/K$,
        the relative excess grows as $(h/(c\,t_\mathrm{s}))^2$. This "drag-smoothed" continuum (`studies.waves_linear`)
        predicts that the damping exceeds the exact value by {{ (m.waves_dispersion.quality_bar_rel * 100) | fmt(1) }} % from
        $h/(c\,t_\mathrm{s})$ = {{ m.waves_dispersion.predicted_h_over_c_ts_at_bar | fmt(2) }} on.
      - >-
        The runs follow it. At $K$ = {{ m.waves_dispersion.example_K | fmt }} ($h/(c\,t_\mathrm{s})$ = {{ m.waves_dispersion.example_K_h_over_c_ts_n64_h1 | fmt(2) }}
        with {{ m.waves_dispersion.n_n64_h1 }} per wavelength) the wave damps {{ m.waves_dispersion.example_K_damping_ratio_n64_h1 | fmt(3) }} times
        faster than exact (linearised SPH {{ m.waves_dispersion.example_K_damping_ratio_sph_linear_n64_h1 | fmt(3) }}, drag-smoothed theory
        {{ m.waves_dispersion.example_K_damping_ratio_smoothed_n64_h1 | fmt(3) }}); with {{ m.waves_dispersion.n_n32_h1 }} per wavelength
        ($h/(c\,t_\mathrm{s})$ = {{ m.waves_dispersion.example_K_h_over_c_ts_n32_h1 | fmt(2) }}) {{ m.waves_dispersion.example_K_damping_ratio_n32_h1 | fmt(3) }} times
        (theory {{ m.waves_dispersion.example_K_damping_ratio_smoothed_n32_h1 | fmt(3) }}). At $K$ = {{ m.waves_dispersion.K[-1] | fmt }} the measured damping is
        {{ m.waves_dispersion.largest_K_damping_ratio_n64_h1 | fmt(2) }} times the exact and the phase speed has fallen to
        {{ m.waves_dispersion.largest_K_phase_speed_n64_h1 | fmt(3) }} (exact {{ m.waves_dispersion.c_infinite_drag | fmt(4) }}); the
        smoothed theory has no propagating wave there at all. The paper's own wave test, at
        $h/(c\,t_\mathrm{s})$ = {{ m.waves.h_over_c_ts_consistent | fmt(3) }} (with our box), is deep in this regime, which is why its pulses
        spread (Fig. 3) and why their speed depends on $h/\Delta x$.
      - >-
        *Stability at extreme drag.* Each two-stage pair update is dissipative by itself, but inside the section-6
        step the two sweeps do not keep every mode bounded when $\mathrm{d}t \gg t_\mathrm{s}$: at $K$ = {{ m.waves_dispersion.stability_K | fmt }}
        ({{ m.waves_dispersion.stability_resolution | words }}, $\mathrm{d}t/t_\mathrm{s}$ = {{ m.waves_dispersion.stability_dt_over_ts_two_stage | fmt(3) }}) the largest
        speed grows by a factor {{ m.waves_dispersion.stability_growth_two_stage | fmt(3) }} by $t$ = {{ m.waves_dispersion.stability_t_end }}
        (a short-wave mode), while the exact frozen drag $\exp(-A\,\mathrm{d}t)$ in the same step keeps it at
        {{ m.waves_dispersion.stability_growth_exact | fmt(3) }} of its initial value. The dispersion points at the largest $K$
        are measured over $t$ = {{ m.waves_dispersion.t_end }}, before this mode matters.
    figures:
      - path: results/figures/waves_overdamping.svg
        caption: >-
          $|\gamma_\mathrm{SPH}/\gamma_\mathrm{exact} - 1|$ against $h/(c\,t_\mathrm{s})$: runs (symbols), the linearised SPH operator (dotted), the
          drag-smoothed theory (dashed), the {{ (m.waves_dispersion.quality_bar_rel * 100) | fmt(1) }} % bar and $h = c\,t_\mathrm{s}$.
