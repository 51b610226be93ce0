# Report sections of the wave test (Monaghan 1997, section 7, Fig. 3) and of the dusty-wave
# dispersion study, which goes past the paper. Every number is read from results/metrics.
- id: waves
  title: "Waves: the Gaussian pulse (Fig. 3)"
  paragraphs:
    - >-
      *Set-up.* A uniform dusty gas at rest, c0 = {{ m.waves.c0 }}, ρ_g = {{ m.waves.rho_g }}, ρ_d = {{ m.waves.rho_d | fmt }},
      K = {{ m.waves.K | fmt }}, is given the velocity pulse (7.3), v = {{ m.waves.amplitude }} c0 exp(−x²/d²) with
      d = {{ m.waves.width_in_dx | fmt }}Δx, in both phases; h = {{ m.waves.h_over_dx }}Δx,
      dt = {{ m.waves.courant }} h/c0, {{ m.waves.n_particles_per_phase }} particles of each phase, pressure by (2.18)–(2.19),
      densities by (2.5)–(2.6), θ_g by (2.11), the section-6 predictor–corrector with the two-stage two-sweep
      drag, pairs gas-major. The paper does not state the domain, the boundaries or how the phases interleave.
      We use the periodic box [−1, 1) (length {{ m.waves.box_length | fmt }}, so Δx = {{ m.waves.dx | fmt }}: the
      interval of the section-5 tests, and periodic so that the pulses travel through uniform gas with no
      wall to reflect from), gas on cell centres and dust half a spacing from the gas (so both lattices are
      mirror-symmetric about the pulse centre), and no artificial viscosity (a pulse this weak forms no
      shock). These choices are in cases/waves.yaml.
    - >-
      *How the speed is measured.* At every output time the peak of each half-pulse of the gas velocity is
      located as the vertex of a least-squares parabola through the particles within d/2 of the fastest particle
      of that half (right half in (0, L/2), left half in (−L/2, 0)). The speed is the slope of a straight-line fit
      of the half-separation of the two peaks against time, over the frames in which both peaks are at least
      {{ m.waves.fit_from_widths }} d from the origin and from its antipode (for the consistent run
      t = {{ m.waves.t_fit_first_consistent | fmt(2) }} to {{ m.waves.t_fit_last_consistent | fmt(2) }}). The same
      measurement is applied to two references: the exact linear solution of the continuum equations at the
      run's finite K (every Fourier mode of the box advanced by expm(M t)), and the exact solution of the
      *linearised SPH equations* on the same lattice (studies/waves_linear.py: the Bloch matrix of the SPH
      rates, no time stepping). The first says what the physics should do, the second what the kernel
      discretisation does.
    - >-
      *The open question: which parameters give 0.707 and 0.712?* With the parameters as stated
      (θ_g = {{ m.waves.theta_g_stated }}, dust-to-gas mass ratio {{ m.waves.mass_ratio_stated | fmt }}), (7.2) gives
      {{ m.waves.c_infinite_drag_stated | fmt(4) }} and (7.1) {{ m.waves.c_no_drag_stated | fmt(4) }}; neither is
      near 0.707. Our run with the stated parameters moves its pulses at {{ m.waves.pulse_speed_stated | fmt(4) }}
      (exact linear theory {{ m.waves.pulse_speed_stated_linear_theory | fmt(4) }}, linearised SPH
      {{ m.waves.pulse_speed_stated_sph_linear | fmt(4) }}), so the paper's numbers cannot come from the stated
      medium. Two computed values match the paper's: (7.2) in the limit θ_d → 0 at a dust-to-gas mass ratio of 1
      is 1/√2 = {{ m.waves.c_infinite_drag_dilute_mass_ratio_1 | fmt(4) }} (the paper's "theory 0.707"), and (7.2)
      with θ_g = {{ m.waves.theta_g_consistent }} (ρ_d = {{ m.waves.rho_d | fmt }}, mass ratio
      {{ m.waves.mass_ratio_consistent | fmt(3) }}) is {{ m.waves.c_infinite_drag_consistent | fmt(4) }} (the
      paper's "SPH {{ m.waves.paper_sph_speed }}"). Our answer: the paper's run most likely had
      θ_g = {{ m.waves.theta_g_consistent }} rather than {{ m.waves.theta_g_stated }}, its SPH speed agreed with the full (7.2), and its
      quoted theory value is the dilute-limit formula c0/√(1 + f) at a mass ratio f of one.
      The solver supports this: with θ_g = {{ m.waves.theta_g_consistent }} and everything else as in the paper it gives
      {{ m.waves.pulse_speed_consistent | fmt(4) }}, {{ (m.waves.rel_error_consistent_vs_7_2 * 100) | fmt(2) }} %
      from (7.2) and {{ (m.waves.rel_error_consistent_vs_paper_sph * 100) | fmt(2) }} % from the paper's {{ m.waves.paper_sph_speed }}.
    - >-
      *Why that agreement is partly luck.* Three effects of comparable size are at work, each measured.
      (1) The kernel at h = 1.3Δx: the M4 lattice sums are exact only at h/Δx = 1 and 2 (the B-spline
      partition of unity); at 1.3 the long-wave sound speed of continuity SPH is
      {{ m.waves.lattice_sound_speed_ratio_h1p3 | fmt(4) }} c (from the lattice sums), and the dust volume fraction
      that the second sum of (2.18) sees ripples by {{ m.waves.lattice_ripple_h1p3 | fmt(2) }} with the offset
      from the dust lattice. (2) Over-damping: here h/(c t_s) = {{ m.waves.h_over_c_ts_consistent | fmt(3) }}, far
      beyond the h ≲ c t_s that strong drag needs (section "Where the scheme over-damps"), so the pulses spread
      like a diffusing wave: at t = {{ m.waves.t_end_consistent }} the right pulse's peak is
      {{ m.waves.amp_ratio_consistent_to_linear_theory | fmt(2) }} of the exact linear one, and the linearised SPH
      operator predicts the same peak ({{ m.waves.amp_right_end_consistent_sph_linear | fmt(3) }} against
      {{ m.waves.amp_right_end_consistent | fmt(3) }} run). The peak of such a pulse does not move at a sound
      speed: the linearised SPH operator puts it at {{ m.waves.pulse_speed_consistent_sph_linear | fmt(4) }}.
      (3) Time stepping: the run differs from the linearised SPH by
      {{ (m.waves.rel_error_consistent_vs_sph_linear * 100) | fmt(2) }} %, and its right and left half-pulses differ
      by {{ (m.waves.half_pulse_asymmetry_consistent * 100) | fmt(2) }} % (the same at amplitude
      {{ m.waves.small_amplitude }}: {{ (m.waves.half_pulse_asymmetry_small_amplitude * 100) | fmt(2) }} %, so not
      nonlinearity). The asymmetry comes from the Gauss–Seidel pair order: with the random order, the edge
      colouring and an exact coupled solve it is {{ (m.waves.drag_variant_asymmetry[0] * 100) | fmt(2) }},
      {{ (m.waves.drag_variant_asymmetry[1] * 100) | fmt(2) }} and {{ (m.waves.drag_variant_asymmetry[2] * 100) | fmt(2) }} %,
      and the mean speed moves by up to {{ (m.waves.drag_variant_speed_spread * 100) | fmt(2) }} %.
    - >-
      *Dependence on h/Δx.* The paper reports variations of {{ (m.waves.paper_h_variation * 100) | fmt(1) }} % with h/Δx. Over h/Δx = {{ m.waves.h_factors[0] }} to
      {{ m.waves.h_factors[-1] }} our speed varies by up to {{ (m.waves.h_spread_max_rel * 100) | fmt(2) }} % about the
      h = 1.3Δx value; the linearised SPH operator predicts a spread of
      {{ (m.waves.h_spread_sph_linear_max_rel * 100) | fmt(2) }} % and follows the runs to within
      {{ (m.waves.h_sim_vs_sph_linear_max_rel * 100) | fmt(2) }} % at every h. We therefore do not reproduce the
      paper's ±{{ (m.waves.paper_h_variation * 100) | fmt(1) }} %; the spread is the kernel's lattice error combined with the over-damping of an under-resolved
      stopping length, both properties of the SPH equations (2.17)–(2.19) and not of our implementation.
    - >-
      *Resolving the stopping length.* Shrinking the box (still 100 particles per phase) lowers h/(c t_s):
      at h/(c t_s) = {{ m.waves.box_h_over_c_ts[1] | fmt(2) }} and {{ m.waves.box_h_over_c_ts[2] | fmt(2) }} the runs follow the
      linearised SPH operator to {{ (m.waves.box_rel_error_vs_sph_linear[1] * 100) | fmt(2) }} and
      {{ (m.waves.box_rel_error_vs_sph_linear[2] * 100) | fmt(2) }} %, and both sit
      {{ (m.waves.box_rel_error_vs_linear_theory[1] * 100) | fmt(2) }} and
      {{ (m.waves.box_rel_error_vs_linear_theory[2] * 100) | fmt(2) }} % from the exact linear theory: once the
      drag is resolved, what remains is the h = 1.3Δx lattice error. (In the smallest box the pulse is no longer
      in the infinite-drag limit: its exact linear speed is {{ m.waves.resolved_speed_linear_theory | fmt(4) }}.)
      With {{ m.waves.n_particles_per_phase }} particles per phase and d = {{ m.waves.width_in_dx | fmt }}Δx, the pulse cannot be both
      resolved (h < c t_s) and effectively at infinite drag (k c t_s ≪ 1), since d/h is only
      {{ m.waves.width_over_h | fmt(2) }}.
    - >-
      *Zero drag.* With K = 0 the gas pulses move at {{ m.waves.pulse_speed_consistent_zero_drag | fmt(4) }}
      against (7.1) = {{ m.waves.c_no_drag_consistent | fmt(4) }}, {{ (m.waves.rel_error_zero_drag_vs_7_1 * 100) | fmt(2) }} %;
      the linearised SPH operator accounts for all but {{ (m.waves.rel_error_zero_drag_vs_sph_linear * 100) | fmt(2) }} %
      (the lattice error of h = 1.3Δx again).
  figures:
    - path: results/figures/waves_fig3.svg
      caption: >-
        Fig. 3 regenerated: gas (dots) and dust (crosses) velocity at several times, with the exact linear
        solution (dashed). Top: the parameters as stated (θ_g = {{ m.waves.theta_g_stated }}); bottom: θ_g = {{ m.waves.theta_g_consistent }}.
        The pulse splits into two; at h/(c t_s) = {{ m.waves.h_over_c_ts_consistent | fmt(2) }} (bottom) the SPH pulses
        spread far more than the physics allows.
    - path: results/figures/waves_pulse_speed.svg
      caption: >-
        Measured pulse speed against h/Δx (left) and against h/(c t_s) by shrinking the box (right), beside (7.2),
        the exact linear solution and the linearised SPH operator measured the same way.
  tables:
    - path: results/tables/waves_pulse_summary.csv
      caption: "Every pulse run: parameters, the references and the measured speeds (half-separation, right, left)."

- id: waves-dispersion
  title: "Dusty waves at every drag strength"
  paragraphs:
    - >-
      The paper checks only the two limits of the drag. We check the whole range against the exact linear theory
      of the same two-fluid model (src/dustysph/theory/waves.py: the cubic dispersion relation and expm(M t) y0).
      Medium: θ_g = {{ m.waves_dispersion.theta_g }}, ρ_d = {{ m.waves_dispersion.rho_d | fmt }}, c0 = {{ m.waves_dispersion.c0 }}, for which (7.1) is
      {{ m.waves_dispersion.c_no_drag | fmt(4) }} and (7.2) {{ m.waves_dispersion.c_infinite_drag | fmt(4) }}.
      {{ m.waves_dispersion.wavelengths }} wavelength in a periodic box of length {{ m.waves_dispersion.box_length | fmt }}
      (k = {{ m.waves_dispersion.wavenumber | fmt(4) }}), gas and dust staggered, the exact right-moving eigenmode at
      gas-velocity amplitude {{ m.waves_dispersion.amplitude | fmt }} c0 in all four fields: positions displaced by the Lagrangian
      displacement of continuity and ρ̂, θ_g set by summation over the displaced particles (so that the static
      modes continuity SPH adds are not excited), then run for t = {{ m.waves_dispersion.t_end }}.
      Resolutions: {{ m.waves_dispersion.n_n32_h1 }} and {{ m.waves_dispersion.n_n64_h1 }} particles per phase with h = Δx,
      and {{ m.waves_dispersion.n_n64_h1p3 }} with the paper's h = 1.3Δx. h = Δx is chosen because the M4 lattice sums are
      exact there (section "Waves"); at 1.3Δx they are not, and the rows below show what that costs.
    - >-
      *Measurement.* At every output the fields of each phase are projected on e^{ikx} over its particles, giving
      y(t) = [δρ̂_g, δρ̂_d, v_g, v_d]; the component along the right-moving eigenvector (left eigenvector of M)
      removes the other three modes exactly; a straight-line fit of log a(t) gives the damping rate (real part)
      and the phase speed (imaginary part over k). Fed the exact solution the method returns the root of the
      cubic to the precision of the particle sampling (tests/test_waves_dustywave.py).
    - >-
      *Quality bar: phase speed and damping within {{ (m.waves_dispersion.quality_bar_rel * 100) | fmt(1) }} % of exact
      where h < c t_s.* With {{ m.waves_dispersion.n_n32_h1 }} per wavelength (K ≤ {{ m.waves_dispersion.K_max_resolved_n32_h1 | fmt }})
      the largest errors are {{ (m.waves_dispersion.max_abs_phase_rel_error_resolved_n32_h1 * 100) | fmt(2) }} % in phase speed and
      {{ (m.waves_dispersion.max_abs_damping_rel_error_resolved_n32_h1 * 100) | fmt(2) }} % in damping
      (bar met: {{ m.waves_dispersion.meets_bar_n32_h1 }} of 1). With {{ m.waves_dispersion.n_n64_h1 }} (K ≤ {{ m.waves_dispersion.K_max_resolved_n64_h1 | fmt }})
      they are {{ (m.waves_dispersion.max_abs_phase_rel_error_resolved_n64_h1 * 100) | fmt(2) }} % and
      {{ (m.waves_dispersion.max_abs_damping_rel_error_resolved_n64_h1 * 100) | fmt(2) }} % (bar met:
      {{ m.waves_dispersion.meets_bar_n64_h1 }} of 1), the damping error largest at K =
      {{ m.waves_dispersion.K_of_max_damping_error_resolved_n64_h1 | fmt }}. At h = 1.3Δx: {{ (m.waves_dispersion.max_abs_phase_rel_error_resolved_n64_h1p3 * 100) | fmt(2) }} %
      and {{ (m.waves_dispersion.max_abs_damping_rel_error_resolved_n64_h1p3 * 100) | fmt(3) }} % (not met).
    - >-
      *Why, with numbers.* Two errors of opposite sign set the damping. The kernel over-damps (next section):
      the linearised SPH operator, which has no time stepping, is already
      {{ (m.waves_dispersion.max_abs_damping_rel_error_sph_linear_resolved_n64_h1 * 100) | fmt(2) }} % above exact at the
      largest resolved K with {{ m.waves_dispersion.n_n64_h1 }} per wavelength. The time stepping under-damps: section 6
      applies the explicit pressure kick and then the implicit drag, a sequential splitting whose error is first
      order in dt/t_s. At K = {{ m.waves_dispersion.dt_check_K | fmt }} ({{ m.waves_dispersion.dt_check_resolution }}) the run's
      damping error minus the operator's is {{ (m.waves_dispersion.dt_check_time_stepping_share[0] * 100) | fmt(2) }},
      {{ (m.waves_dispersion.dt_check_time_stepping_share[1] * 100) | fmt(2) }} and
      {{ (m.waves_dispersion.dt_check_time_stepping_share[2] * 100) | fmt(2) }} % at dt/t_s =
      {{ m.waves_dispersion.dt_check_dt_over_ts[0] | fmt(2) }}, {{ m.waves_dispersion.dt_check_dt_over_ts[1] | fmt(2) }},
      {{ m.waves_dispersion.dt_check_dt_over_ts[2] | fmt(2) }} (order {{ m.waves_dispersion.dt_check_order | fmt(2) }}), and an exact
      frozen drag solve exp(−A dt) in place of the two sweeps gives {{ (m.waves_dispersion.dt_check_time_stepping_share_exact_drag * 100) | fmt(2) }} %:
      the Gauss–Seidel sweeps add almost nothing, the pressure/drag splitting is the error. The coarser run meets
      the bar partly because the two errors cancel. The phase speed is robust: within
      {{ (m.waves_dispersion.max_abs_phase_rel_error_resolved_n32_h1 * 100) | fmt(2) }} % everywhere h < c t_s with h = Δx.
    - >-
      *h = 1.3Δx.* With no drag the {{ m.waves_dispersion.n_n64_h1p3 }}-per-wavelength wave moves at
      {{ m.waves_dispersion.zero_drag_phase_speed_n64_h1p3 | fmt(4) }} against (7.1) = {{ m.waves_dispersion.c_no_drag | fmt(4) }}.
      At small K the damping is several times too large
      ({{ (m.waves_dispersion.max_abs_damping_rel_error_resolved_n64_h1p3 * 100) | fmt(3) }} % at K = {{ m.waves_dispersion.K_of_max_damping_error_resolved_n64_h1p3 | fmt }}): the lattice ripple of the
      dust volume fraction seen through the second sum of (2.18) couples the gas lattice to the dust lattice with a
      stiffness that grows as 1/Δx² at fixed h/Δx, so this error does not converge with resolution. At h = Δx the
      ripple vanishes and the runs converge (tests/test_waves_dustywave.py measures order 2 for the linearised
      operator).
  figures:
    - path: results/figures/waves_dispersion.svg
      caption: >-
        Phase speed (top) and damping rate (bottom) of the dusty wave against K: exact roots of the cubic (black),
        SPH runs at three resolutions (symbols), and the drag-smoothed continuum theory of each (dashed).
  tables:
    - path: results/tables/waves_dispersion_summary.csv
      caption: "Every dusty-wave run: the exact root, the linearised SPH operator and the run."

- id: waves-overdamping
  title: "Where the scheme over-damps"
  paragraphs:
    - >-
      Later work reports that two-fluid SPH over-damps strong drag unless h ≲ c_s t_s. This scheme does, and the
      cause can be written down. With exact lattice sums the SPH drag (2.17) acts on a Fourier mode as
      K (v_g − Ŵ(kh) v_d)/ρ̂_g (and likewise for the dust), Ŵ = sinc⁴(kh/2) the kernel's transform: the pairs
      couple velocities a kernel width apart, so to O(k²) the drag carries a viscosity K h²/6 on each phase and
      the wave damps at an extra ν k²/2 with ν = K h²/(3(ρ̂_g + ρ̂_d)). Since the physical damping falls as 1/K,
      the relative excess grows as (h/(c t_s))². This "drag-smoothed" continuum (studies/waves_linear.py)
      predicts that the damping exceeds the exact value by {{ (m.waves_dispersion.quality_bar_rel * 100) | fmt(1) }} % from
      h/(c t_s) = {{ m.waves_dispersion.predicted_h_over_c_ts_at_bar | fmt(2) }} on.
    - >-
      The runs follow it. At K = {{ m.waves_dispersion.example_K | fmt }} (h/(c t_s) = {{ m.waves_dispersion.example_K_h_over_c_ts_n64_h1 | fmt(2) }}
      with {{ m.waves_dispersion.n_n64_h1 }} per wavelength) the wave damps {{ m.waves_dispersion.example_K_damping_ratio_n64_h1 | fmt(3) }} times
      faster than exact (linearised SPH {{ m.waves_dispersion.example_K_damping_ratio_sph_linear_n64_h1 | fmt(3) }}, drag-smoothed theory
      {{ m.waves_dispersion.example_K_damping_ratio_smoothed_n64_h1 | fmt(3) }}); with {{ m.waves_dispersion.n_n32_h1 }} per wavelength
      (h/(c t_s) = {{ m.waves_dispersion.example_K_h_over_c_ts_n32_h1 | fmt(2) }}) {{ m.waves_dispersion.example_K_damping_ratio_n32_h1 | fmt(3) }} times
      (theory {{ m.waves_dispersion.example_K_damping_ratio_smoothed_n32_h1 | fmt(3) }}). At K = {{ m.waves_dispersion.K[-1] | fmt }} the measured damping is
      {{ m.waves_dispersion.largest_K_damping_ratio_n64_h1 | fmt(2) }} times the exact and the phase speed has fallen to
      {{ m.waves_dispersion.largest_K_phase_speed_n64_h1 | fmt(3) }} (exact {{ m.waves_dispersion.c_infinite_drag | fmt(4) }}); the
      smoothed theory has no propagating wave there at all. The paper's own wave test, at
      h/(c t_s) = {{ m.waves.h_over_c_ts_consistent | fmt(3) }} (with our box), is deep in this regime, which is why its pulses
      spread (Fig. 3) and why their speed depends on h/Δx.
    - >-
      *Stability at extreme drag.* Each two-stage pair update is dissipative by itself, but inside the section-6
      step the two sweeps do not keep every mode bounded when dt ≫ t_s: at K = {{ m.waves_dispersion.stability_K | fmt }}
      ({{ m.waves_dispersion.stability_resolution }}, dt/t_s = {{ m.waves_dispersion.stability_dt_over_ts_two_stage | fmt(3) }}) the largest
      speed grows by a factor {{ m.waves_dispersion.stability_growth_two_stage | fmt(3) }} by t = {{ m.waves_dispersion.stability_t_end }}
      (a short-wave mode), while the exact frozen drag exp(−A dt) in the same step keeps it at
      {{ m.waves_dispersion.stability_growth_exact | fmt(3) }} of its initial value. The dispersion points at the largest K
      are measured over t = {{ m.waves_dispersion.t_end }}, before this mode matters.
  figures:
    - path: results/figures/waves_overdamping.svg
      caption: >-
        |γ_SPH/γ_exact − 1| against h/(c t_s): runs (symbols), the linearised SPH operator (dotted), the
        drag-smoothed theory (dashed), the {{ (m.waves_dispersion.quality_bar_rel * 100) | fmt(1) }} % bar and h = c t_s.
