# The falling dust layer of Monaghan (1997), section 7, Figs 4-7 (cases/sedimentation.yaml), measured by
# dustysph.studies.sedimentation from each run's figures of merit (dustysph.scenes.sedimentation.metrics),
# drawn by dustysph.plots.sedimentation. The walls' test (the dust-free atmosphere) is its own study,
# workflow/studies/sedimentation_walls.yaml; both bring the report sections below (this file holds them
# all, the walls' included).
#
# The runs: the paper's start (the atmosphere (7.8) with the dust neglected, everything at rest) with the
# dust density by continuity (2.6, the paper's) and by summation; the terminal state as the start (the
# gas column (7.7) carrying the layer) with the gas at (7.10) or at the quasi-static compressible
# velocity, and with summation; eta^2 = 1e-6 h^2, which removes the r^2/(r^2 + eta^2) bias of the drag
# (2.17) (the paper's is 0.001 h^2); and the section-5 smoothing length h = 1.5 dp. Every run measures the
# gas density gradient at Fig. 7's time, t = 0.161 (scene.gradient_time; the figures' Fig. 7 snapshot,
# config times[0], must be the same time). The Godunov reference of the constant-K kinematic theory uses
# the scene's scene.kynch_cells (4000 cells, checked against the analytic solution before its waves
# interact: godunov_vs_exact_constant_k_max).
order: 40                # its report sections' place among the declared studies (after the drag and wave tests)
description: "The falling dust layer (Figs 4-7): every variant of the start, the dust density and eta, against (7.6)-(7.11), (7.7) and both kinematic (Kynch) theories."
measure: dustysph.studies.sedimentation
plots: dustysph.plots.sedimentation
case: cases/sedimentation.yaml
paper: [sedimentation]                # the paper's reported numbers it reads (src/dustysph/data/)
tables: [sedimentation_runs, sedimentation_summary, sedimentation_frames, sedimentation_series, sedimentation_kynch,
         sedimentation_profiles, sedimentation_gradient]
figures: {sedimentation_fig4: {}, sedimentation_fig5: {}, sedimentation_fig6: {}, sedimentation_fig7: {},
          sedimentation_kynch: {}, sedimentation_gradient: {}}
config:
  times: [0.161, 0.166, 0.433]   # the figures' snapshots: Fig. 7 close-up, Fig. 4, Figs 5 and 6 (the end)
  velocity_offset: 1.0           # Fig. 5: the paper adds 1.0 to the velocities; 0 for the true values
config_schema:
  type: object
  additionalProperties: false
  required: [times, velocity_offset]
  properties:
    times: {type: array, items: {type: number, minimum: 0}, minItems: 3, maxItems: 3}
    velocity_offset: {type: number}
grids:
  layer:                          # the runs in this order (the first gives the kinematic theories' tables)
    label: "{run}"
    set: {scene.gradient_time: 0.161}
    axes:
      run:
        values:
          rest: {}
          rest_summation: {dust.density: summation}
          equilibrium: {scene.start: equilibrium}
          equilibrium_quasi_static: {scene.start: equilibrium, scene.equilibrium_gas_velocity: quasi_static}
          equilibrium_summation: {scene.start: equilibrium, dust.density: summation}
          rest_eta_small: {drag.eta2: 1.0e-6}
          equilibrium_eta_small: {scene.start: equilibrium, drag.eta2: 1.0e-6}
          rest_h_alt: {kernel.h_factor: 1.5}
robustness:
  # Every run of the layer claims rerun in each pair order, at h/dx -+ 0.1, with equal gas masses, without
  # the viscosity, at dt/2, dt/4, and with 2N particles (c dt/h kept at 0.5); the N levels of the
  # convergence order are N/2, N and 2N, all at dt/2. The counterfactual runs (eta^2 = 1e-6 h^2) are not
  # rerun at the convergence levels only the claims' own runs need (dt/4, N/2); the equilibrium start with
  # the (7.10) gas velocity only for the quasi-static run, whose gas velocity it replaces ({replace:}: the
  # run sets that key itself). The equilibrium start by summation is not rerun (no claim reads it); the h/dx
  # scan at 1, 1.2 and 1.5 reruns the claims' own runs. About 95 s of one core for the fifteen (dt/4 and 2N the longest).
  split: false   # one job for all fifteen (each process's start-up and the scheduler's bookkeeping cost a second or more a job)
  priority: 11   # a long job, started first so that it does not run alone at the end; beside the dustywave chain
                 # (10): on a fresh clone the first two jobs compile numba's code, and two dustywave jobs compiled
                 # the same 3D search and sweeps twice (this one's 1D functions are about half of theirs)
  variations:
    order_dust_major: {drag.order: dust_major}
    order_distance: {drag.order: distance}
    order_random: {drag.order: random}
    h_minus: {kernel.h_factor: 1.9}
    h_plus: {kernel.h_factor: 2.1}
    placement_equal_mass: {scene.gas_lattice: equal_mass}
    viscosity_off: {physics.viscosity: false}
    dt_half: {time.dt: 0.0005}
    dt_quarter: {time.dt: 0.00025}
    n_double: {gas.n: 200, dust.n: 50, time.dt: 0.0005}       # c dt/h kept at 0.5
    # the N levels at one dt (dt/2): N/2 (12 dust particles, 12.5 would be half), N (= dt_half), 2N
    n_half_dt_half: {gas.n: 50, dust.n: 12, time.dt: 0.0005}
    start_710: {scene.equilibrium_gas_velocity: {replace: incompressible}}
    # the h/dx scan (the claims' scans) besides the case's h = 2 dx: the claims' own runs
    h1p0: {kernel.h_factor: {replace: 1.0}}
    h1p2: {kernel.h_factor: {replace: 1.2}}
    h1p5: {kernel.h_factor: {replace: 1.5}}
  runs:
    default: [rest, rest_eta_small, equilibrium, equilibrium_eta_small, equilibrium_quasi_static, rest_summation]
    dt_quarter: [rest, equilibrium, equilibrium_quasi_static, rest_summation]   # convergence: the claims' own runs
    n_half_dt_half: [rest, equilibrium, equilibrium_quasi_static, rest_summation]
    start_710: [equilibrium_quasi_static]
    h1p0: [rest, equilibrium, equilibrium_quasi_static, rest_summation]
    h1p2: [rest, equilibrium, equilibrium_quasi_static, rest_summation]
    h1p5: [rest, equilibrium, equilibrium_quasi_static, rest_summation]
  labels: {order_dust_major: "order=dust-major", order_distance: "order=distance", order_random: "order=random",
           h_minus: "$h/\\Delta x - 0.1$", h_plus: "$h/\\Delta x + 0.1$", placement_equal_mass: "gas lattice=equal masses",
           viscosity_off: "viscosity off", dt_half: "$\\mathrm{d}t/2$", dt_quarter: "$\\mathrm{d}t/4$", n_double: "$2N$",
           n_half_dt_half: "$N/2$ at $\\mathrm{d}t/2$", start_710: "equilibrium start with the (7.10) gas velocity",
           h1p0: "$h/\\Delta x = 1$", h1p2: "$h/\\Delta x = 1.2$", h1p5: "$h/\\Delta x = 1.5$"}
report:
  - id: sedimentation-setup
    title: "The falling dust layer: set-up and the choices the paper leaves open"
    paragraphs:
      - >-
        Gas fills $0 \le x \le 1$ between rigid walls under gravity $g$ = 10 towards $x$ = 0, $c$ = 10, $\rho_\mathrm{g}(0)$ = 1;
        25 dust particles ($\rho_\mathrm{d}$ = 1000, $\theta_\mathrm{d}$ = 0.001, so $\hat\rho_\mathrm{d}$ = 1) occupy the cell centres of
        $0.6 \le x \le 0.8$; $K$ = 10; the predictor–corrector of section 6 with the two-stage drag, two sweeps,
        gas-major pairs, $\eta^2 = 0.001\,h^2$, a Monaghan viscosity ($\alpha$ = 1, $\beta$ = 2), gas void fraction by the rate
        (2.11) starting from its summation (2.10), $\mathrm{d}t$ = 0.001 (the times the paper quotes, 0.161, 0.166
        and 0.433, are whole multiples of it; $c\,\mathrm{d}t/h$ = 0.5), 433 steps. Terminal theory: $\Delta V$ = (7.6) =
        {{ m.sedimentation.kynch_delta_v | fmt(4) }} for $\theta_\mathrm{d}$ = 0.001 and $\rho_\mathrm{g}$ at the layer's centre,
        and the dust's stopping time $\tau = \hat\rho_\mathrm{d}/K$ = {{ m.sedimentation.tau_dust | fmt(2) }}.
      - >-
        *Walls: hydrostatic mirror ghosts.* Every gas particle within $2h$ of a wall has a ghost at its
        mirror point with the opposite velocity, the same $\theta$, and density and mass multiplied by
        $e^{\pm 2gd/c^2}$ ($d$ its distance to the wall), so the ghost's pressure continues the real particle's
        hydrostatically across the wall and its volume $m/\hat\rho$ is mirrored. Ghosts enter the same pair sums
        as real particles, so the wall force is a sum of pair forces whose impulse we record; the
        momentum budget (change of momentum = gravity impulse + wall impulse) closes to
        {{ m.sedimentation.momentum_budget_rel_max | fmt(2) }} (relative) over every run. A plain mirror
        makes the pressure even about the wall, i.e. a zero gradient there: the first particle then feels
        an unbalanced {{ m.sedimentation_walls.mirror_residual_acceleration_max | fmt(2) }} ($g$ = 10).
      - >-
        *Gas particles: a uniform lattice with unequal masses, and* $h = 2\,\Delta x$*.* The paper's equal masses in
        an exponential atmosphere make the particle spacing vary by 10 % across the box, and with a fixed $h$
        the SPH pressure gradient then carries a lattice error that depends on the local $h/\Delta x$: it leaves
        {{ m.sedimentation_walls.equal_mass_residual_acceleration_max | fmt(2) }} of unbalanced
        acceleration, and the atmosphere starts to move at up to
        {{ m.sedimentation_walls.equal_mass_v_max | fmt(2) }}. This matters here because $c$ = 10 makes the
        pressure about 700 times its own change over one smoothing length. On a uniform lattice with
        masses $m_a = \hat\rho_\mathrm{g}(x_a)\,\Delta x$ the error is the same everywhere, and for $h = 2\,\Delta x$ it vanishes, because
        the cubic spline is the cubic B-spline of knot spacing $h$, whose lattice sums are then exact; what
        is left is the kernel's smoothing of $e^{-gx/c^2}$, $g((\mathrm{sinh}\,u/u)^4 - 1)$ with $u = gh/2c^2$, i.e.
        {{ m.sedimentation_walls.hydrostatic_residual_acceleration_max | fmt(2) }}. $h = 1.5\,\Delta x$ (the
        section-5 value) leaves {{ m.sedimentation_walls.h_alt_residual_acceleration_max | fmt(2) }}. The
        same lattice sums appear in the dust's pressure term (2.19), which has no $-P_j$ subtraction, so at
        $h = 1.5\,\Delta x$ each dust particle also feels a force that depends on where it sits between gas
        particles, and the layer breaks up (section "layer" below). We therefore run with $h = 2\,\Delta x$.
    figures:
      - path: results/figures/sedimentation_walls.svg
        caption: "The atmosphere without dust between the walls: largest gas speed against time for the walls and lattice used and for the alternatives."
    tables:
      - path: results/tables/sedimentation_summary.csv
        caption: "Every run of the layer (rest or equilibrium start; summation: dust density by summation; quasi static: the gas at the quasi-static compressible velocity; $\\eta$ small: $\\eta^2 = 10^{-6} h^2$; $h$ alt: the alternative $h = 1.5\\,\\Delta x$): $\\Delta V$ at $t$ = 0.433 and (7.6) for the same particles, and their ratio averaged over $t$ > 0.22; gas velocity in the layer at $t$ = 0.433 and the quasi-static compressible value; the highest dust particle against the rear of both kinematic theories, and which is nearer; thickness over the initial one; rear kink; gas density gradient inside the layer at $t$ = 0.161 and (7.7)."

  - id: sedimentation-walls
    title: "The walls hold the atmosphere at rest"
    paragraphs:
      - >-
        Without dust, the atmosphere (7.8) set up at rest stays at rest: the largest gas speed over the
        {{ m.sedimentation_walls.t_end | fmt(3) }} time units of the test is
        {{ m.sedimentation_walls.hydrostatic_v_max | fmt(2) }}
        ({{ m.sedimentation_walls.v_max_over_c | fmt(2) }} $c$), driven by the smoothing residue above.
        With a plain mirror it is {{ m.sedimentation_walls.mirror_v_max | fmt(2) }}, with equal masses
        {{ m.sedimentation_walls.equal_mass_v_max | fmt(2) }}, with $h = 1.5\,\Delta x$
        {{ m.sedimentation_walls.h_alt_v_max | fmt(2) }}; the dust's own terminal speed is 1 and the gas
        speed (7.10) predicts in the layer is 0.001, so only the chosen walls and lattice leave the gas
        velocity of the layer test free of a spurious atmosphere motion.

  - id: sedimentation-velocity
    title: "Velocities (Fig. 5): $\\Delta V$, the $\\eta$ clipping, and the gas velocity"
    paragraphs:
      - >-
        From the paper's start (the atmosphere of (7.8), dust and gas at rest) the interior relative
        velocity at $t$ = 0.433 is {{ m.sedimentation.rest_delta_v | fmt(4) }} against
        {{ m.sedimentation.rest_delta_v_76 | fmt(4) }} from (7.6) for the same particles (each particle's
        own $\theta_\mathrm{d}$) — {{ (m.sedimentation.rest_delta_v_rel_error * 100) | fmt(2) }} % high, although the
        relaxation from rest should still leave it $1 - e^{-t/\tau}$ = {{ m.sedimentation.relaxation_factor_final | fmt(4) }}
        of terminal. The dust velocity is {{ m.sedimentation.rest_v_dust | fmt(4) }} against
        {{ m.sedimentation.rest_v_dust_711 | fmt(4) }} from (7.11).
      - >-
        *The* $\eta$ *clipping of the drag.* The drag (2.17) weighs each pair by $r^2/(r^2 + \eta^2)$. In one dimension a
        falling dust particle passes right by every gas particle, and each time that pair's drag drops to
        zero over a distance $\sim\eta$. Averaged over one gas spacing, the drag sum of a dust particle is
        ⟨$S$⟩ = 1/{{ m.sedimentation.eta_bias_sph | fmt(4) }} of $K$ for $\eta^2 = 0.001\,h^2$: the drag is
        {{ (100 * (1 - 1 / m.sedimentation.eta_bias_sph)) | fmt(2) }} % weak, so
        the terminal $\Delta V$ is (7.6) × {{ m.sedimentation.eta_bias_sph | fmt(4) }}. The SPH terminal state
        (equilibrium start, mean over $t$ > 0.22) gives {{ m.sedimentation.equilibrium_delta_v_late_ratio | fmt(4) }}
        × (7.6), {{ (m.sedimentation.equilibrium_delta_v_late_vs_eta_bias * 100) | fmt(2) }} % from that
        prediction; the rest of the gap is the lag of $\Delta V$ behind the particles' slowly changing $\theta_\mathrm{d}$
        ($\Delta V \propto \theta_\mathrm{d}$ follows $\theta_\mathrm{d}$ with the stopping time $\tau$). With $\eta^2 = 10^{-6} h^2$ (bias
        {{ m.sedimentation.eta_bias_sph_small | fmt(4) }}) the same measurement is
        {{ m.sedimentation.equilibrium_eta_small_delta_v_late_ratio | fmt(4) }} × (7.6), inside the 1 %
        quality bar, and the rest start at $t$ = 0.433 gives {{ m.sedimentation.rest_eta_small_delta_v_ratio | fmt(4) }}
        × (7.6), the relaxation factor above, and {{ (100 * (m.sedimentation.rest_eta_small_delta_v / m.sedimentation.kynch_delta_v - 1)) | fmt(2) }} %
        from (7.6) at the layer's nominal $\theta_\mathrm{d}$, just outside the 2 % of claim sed-relative-velocity ({{ claims['sed-relative-velocity'].verdict }}).
        With the paper's $\eta$ the quality bar is missed, and the reason is this term of the method, not the walls or
        the time step (claim sed-bar-delta-v: {{ claims['sed-bar-delta-v'].verdict }}). The kicks the dip gives each dust particle as it passes
        a gas particle are also one source of the velocity scatter of the dust in Fig. 5.
      - >-
        *The gas velocity.* In the layer at $t$ = 0.433 the gas moves at
        {{ m.sedimentation.rest_v_gas_layer | fmt(2) }} against {{ m.sedimentation.rest_v_gas_710 | fmt(2) }}
        from (7.10) ({{ m.sedimentation.rest_v_gas_over_710 | fmt(2) }} times larger): near zero on the
        scale of Fig. 5, as the paper says, and of the order of a percent of $\Delta V$, larger than predicted as the paper
        also found, but not (7.10) (claim sed-gas-velocity: {{ claims['sed-gas-velocity'].verdict }}). To test the paper's explanation (an
        initial state not in exact equilibrium) we start in the terminal state: the gas column in the balance
        (7.7) with the layer's weight, the same gas mass, the dust at (7.11) and the gas at (7.10). The gas
        velocity in the layer at $t$ = 0.433 is then {{ m.sedimentation.equilibrium_v_gas_layer | fmt(2) }}, still
        {{ m.sedimentation.equilibrium_v_gas_over_710 | fmt(2) }} times (7.10): the start-up transient explains only
        the acoustic part of the excess (the rest start's gas oscillates at up to
        {{ m.sedimentation.rest_v_gas_max_run | fmt(2) }} during the run, the equilibrium start's at
        {{ m.sedimentation.equilibrium_v_gas_max_run | fmt(2) }}).
      - >-
        What remains is the compressibility of the gas that (7.10) neglects ("we neglect the time and
        space variations of $\rho_\mathrm{g}$ in the gas continuity equation"). The layer's weight, $g M_\mathrm{d}$ = 2, is carried
        by the gas below it; as the layer falls, that pressure step moves down with it, and gas must flow to
        keep every column in the balance (7.7). Keeping the gas in that balance at every instant gives a
        linear ODE for the gas flux with zero flux at both walls (`scenes.sedimentation.quasi_static_gas_flux`);
        its velocity is of order $g M_\mathrm{d} V/c^2 = 0.02\,V$. For the dust as it is at $t$ = 0.433 it predicts
        {{ m.sedimentation.equilibrium_quasi_static_v_gas_quasi_static | fmt(2) }} in the layer against
        the SPH {{ m.sedimentation.equilibrium_quasi_static_v_gas_layer | fmt(2) }} (equilibrium start with
        that velocity; rms difference over the whole column
        {{ m.sedimentation.equilibrium_quasi_static_v_gas_rms_vs_quasi_static | fmt(2) }}). The dashed
        lines in Fig. 5 are this prediction. Started in the compressible column's own equilibrium the gas moves at
        {{ m.sedimentation.equilibrium_quasi_static_v_gas_layer | fmt(2) }}, {{ m.sedimentation.equilibrium_quasi_static_v_gas_over_710 | fmt(2) }}
        times (7.10), and the model predicts it to {{ m.sedimentation.equilibrium_quasi_static_v_gas_minus_quasi_static | fmt(2) }}:
        the paper's cause is refuted (claim sed-gas-velocity-equilibrium). From the rest start the model is off by the
        acoustic oscillation, so there it accounts for part of the excess only.
    figures:
      - path: results/figures/sedimentation_fig5.svg
        caption: "Fig. 5 regenerated: gas and dust velocities at $t$ = 0.433 with 1.0 added, as in the paper (the study's setting `velocity_offset`), for the paper's rest start and for an equilibrium start; dashed: the quasi-static compressible gas velocity."

  - id: sedimentation-layer
    title: "The layer (Figs 4 and 6): a unit, with sharp front and rear"
    paragraphs:
      - >-
        With the dust density by continuity (2.6), as in the paper, the layer falls as a unit: at
        $t$ = 0.433 its thickness is {{ m.sedimentation.rest_thickness_ratio | fmt(4) }} of the initial one,
        and the five outermost particles at the front and at the rear span
        {{ m.sedimentation.rest_front_spread | fmt(3) }} and {{ m.sedimentation.rest_rear_spread | fmt(3) }}
        interior spacings per spacing (1 for an edge as sharp as the particles allow). Each particle keeps
        the $\theta_\mathrm{d}$ it started with unless its neighbours' velocities differ, so the drop at each edge stays
        within one particle spacing.
      - >-
        The density inside the layer is not flat, however: at $t$ = 0.433 the particles' $\hat\rho_\mathrm{d}$ spans
        {{ m.sedimentation.rest_rhohat_d_min | fmt(3) }} to {{ m.sedimentation.rest_rhohat_d_max | fmt(3) }}
        (largest interior deviation from the median {{ (m.sedimentation.rest_interior_scatter * 100) | fmt(2) }} %).
        The dust has no pressure, so every velocity difference between neighbours accumulates as a
        density difference, and with constant $K$ a denser patch falls faster ($\Delta V \propto \theta_\mathrm{d}$) and steepens. The
        seeds are the $\eta$ kicks above, the gas velocity gradient across the layer, and the one-sided
        continuity sums at its edges. The rear kink we measure (largest excess of the five rearmost
        particles over the interior median) is {{ (m.sedimentation.rest_rear_kink * 100) | fmt(2) }} %, against
        the {{ (m.sedimentation.rest_interior_scatter * 100) | fmt(2) }} % scatter inside the layer; from the equilibrium start it is
        {{ (m.sedimentation.equilibrium_rear_kink * 100) | fmt(2) }} % and with $\eta^2 = 10^{-6} h^2$
        {{ (m.sedimentation.rest_eta_small_rear_kink * 100) | fmt(2) }} % (interior scatter
        {{ (m.sedimentation.rest_eta_small_interior_scatter * 100) | fmt(2) }} %). Its sign and size change from
        run to run with the scatter, so we cannot confirm the paper's {{ (100 * m.sedimentation.paper_rear_kink) | fmt(1) }} % kink as a property of the
        kinematic shock: where the excess lies within the interior scatter the measurement refuses to give a
        number (claim sed-rear-kink: unmeasured, not reproduced). At $h = 1.5\,\Delta x$ the density spans {{ m.sedimentation.rest_h_alt_rhohat_d_min | fmt(2) }}
        to {{ m.sedimentation.rest_h_alt_rhohat_d_max | fmt(2) }} and the edges spread
        ({{ m.sedimentation.rest_h_alt_rear_spread | fmt(2) }} spacings at the rear): the lattice force of
        (2.19) breaks the layer up.
    figures:
      - path: results/figures/sedimentation_fig4.svg
        caption: "Fig. 4 regenerated: gas density $\\rho_\\mathrm{g}$ and dust bulk density $\\hat\\rho_\\mathrm{d}$ at $t$ = 0.166 (grey: $t$ = 0), dust by continuity (the paper's) and by summation."
      - path: results/figures/sedimentation_fig6.svg
        caption: "Fig. 6 regenerated: densities at $t$ = 0.433."

  - id: sedimentation-kynch
    title: "Which kinematic theory the layer follows"
    paragraphs:
      - >-
        The paper's kinematic equation (7.12), a kinematic theory of sedimentation in the sense of
        @kynch1952, holds $\Delta V$ constant: the front is a fan of width $2\Delta V \hat\theta t$
        ({{ m.sedimentation.kynch_constant_dv_fan_width_final | fmt(2) }} at $t$ = 0.433, less than a tenth of a
        particle spacing) and the rear a kinematic shock. But with the constant $K$ the paper runs, (7.6)
        makes $\Delta V \propto \theta_\mathrm{d}$: the dust flux is $f = -A \theta^2 (1 - \theta)^2$, $A = g(\rho_\mathrm{d} - \rho_\mathrm{g})/K$ =
        {{ m.sedimentation.kynch_A | fmt(4) }}, and the entropy solution of the top-hat layer is then a front
        shock and a rear fan (dilute dust barely falls), whose foot overtakes the front shock at
        $t$ = {{ m.sedimentation.kynch_t_interaction_constant_k | fmt(3) }}; after that we use a Godunov solution on
        4000 cells (checked against the analytic one to {{ m.sedimentation.godunov_vs_exact_constant_k_max | fmt(2) }}
        in every mass quantile at $t$ = {{ m.sedimentation.godunov_check_time | fmt(3) }}). Both theories assume the
        terminal velocity from $t$ = 0, so they are compared at the kinematic time $t - \tau(1 - e^{-t/\tau})$ for the
        rest start. We compare the rear (where the theories differ: at $t$ = 0.433 the constant-$\Delta V$ rear is at
        {{ m.sedimentation.rest_rear_constant_dv | fmt(3) }}, the constant-$K$ one at
        {{ m.sedimentation.rest_rear_constant_k | fmt(3) }}) with the highest dust particle.
      - >-
        *Continuity (2.6), the paper's choice:* the rear is at {{ m.sedimentation.rest_rear | fmt(3) }} and the
        layer follows the {{ m.sedimentation.rest_follows | words }} theory; from the equilibrium start the rear is at
        {{ m.sedimentation.equilibrium_rear | fmt(3) }} against {{ m.sedimentation.equilibrium_rear_constant_dv | fmt(3) }}
        ({{ m.sedimentation.equilibrium_follows | words }}). It does so not because (7.12) is the right continuum
        theory but because a Lagrangian particle that carries its $\theta_\mathrm{d}$ never creates the intermediate $\theta_\mathrm{d}$ a
        rear fan is made of: the top hat is a weak solution the particles can hold, although it is not the
        entropy solution of the drag law used. The fronts are {{ m.sedimentation.rest_front | fmt(3) }}
        (SPH) against {{ m.sedimentation.rest_front_constant_dv | fmt(3) }} (constant $\Delta V$): the layer falls
        faster by the $\eta$ bias of $\Delta V$.
      - >-
        *Summation:* the edge particles start with partial kernel sums, so intermediate $\theta_\mathrm{d}$ exist from
        the start, the dilute rear falls slowly and opens into a fan while the front steepens into a shock.
        The rear is at {{ m.sedimentation.rest_summation_rear | fmt(3) }} and the layer follows the
        {{ m.sedimentation.rest_summation_follows | words }} theory (equilibrium start: rear
        {{ m.sedimentation.equilibrium_summation_rear | fmt(3) }}, {{ m.sedimentation.equilibrium_summation_follows | words }});
        its thickness has grown by a factor {{ m.sedimentation.rest_summation_thickness_ratio | fmt(3) }}. The
        top particle does not stay at 0.8 as the fan's edge does, because its summed $\theta_\mathrm{d}$ is about a quarter
        of $\hat\theta_\mathrm{d}$, not zero. So the answer depends on how the dust density evolves: continuity follows the
        paper's constant-$\Delta V$ picture, summation the constant-$K$ theory of the drag law actually used.
    figures:
      - path: results/figures/sedimentation_kynch.svg
        caption: "Left: lowest and highest dust particle against kinematic time, continuity and summation (rest start) and continuity (equilibrium start), against the 2 % and 98 % mass quantiles of the constant-$\\Delta V$ theory (7.12) and the constant-$K$ theory. Right: $\\theta_\\mathrm{d}/\\hat\\theta_\\mathrm{d}$ of the particles at $t$ = 0.433 against both theories."

  - id: sedimentation-gradient
    title: "The gas density gradient (Fig. 7)"
    paragraphs:
      - >-
        At $t$ = 0.161 a straight-line fit to $\rho_\mathrm{g}$ over the {{ m.sedimentation.rest_n_inside }} gas particles more
        than $2h$ inside the layer gives {{ m.sedimentation.rest_grad_inside | fmt(3) }}, against
        {{ m.sedimentation.rest_grad_inside_theory | fmt(3) }} from (7.7) for the same particles
        ({{ (m.sedimentation.rest_grad_inside_rel_error * 100) | fmt(2) }} %; the paper found
        {{ m.sedimentation.paper_gradient_inside }} against {{ m.sedimentation.paper_gradient_inside_theory }});
        outside the layer {{ m.sedimentation.rest_grad_outside | fmt(3) }} against
        {{ m.sedimentation.rest_grad_outside_theory | fmt(3) }} (the paper: {{ m.sedimentation.paper_gradient_outside }}). At $t$ = 0.161 the rest start
        is not in the terminal state (7.7) describes: the dust is still accelerating and the gas oscillating.
        The mixture's momentum balance with the accelerations measured from the neighbouring frames,
        $c^2\,\mathrm{d}\rho_\mathrm{g}/\mathrm{d}x = -g(\hat\rho_\mathrm{g} + \hat\rho_\mathrm{d}) - \hat\rho_\mathrm{g} a_\mathrm{g} - \hat\rho_\mathrm{d} a_\mathrm{d}$, gives {{ m.sedimentation.rest_grad_inside_dynamic | fmt(3) }}
        inside ({{ (m.sedimentation.rest_grad_inside_vs_dynamic * 100) | fmt(2) }} % from the SPH) and
        {{ m.sedimentation.rest_grad_outside_dynamic | fmt(3) }} outside. From the equilibrium start the
        gradient inside is {{ m.sedimentation.equilibrium_quasi_static_grad_inside | fmt(3) }} against
        {{ m.sedimentation.equilibrium_quasi_static_grad_inside_theory | fmt(3) }}
        ({{ (m.sedimentation.equilibrium_quasi_static_grad_inside_rel_error * 100) | fmt(2) }} %), to be set
        against the 5 % quality bar, which it meets; the start is a condition the claim states, so this
        explains nothing (claim sed-gradient-inside: {{ claims['sed-gradient-inside'].verdict }}). We could
        not reproduce the paper's {{ m.sedimentation.paper_gradient_inside }}; we note
        without drawing a conclusion that our $h = 1.5\,\Delta x$ run gives {{ m.sedimentation.rest_h_alt_grad_inside | fmt(3) }}
        inside and {{ m.sedimentation.rest_h_alt_grad_outside | fmt(3) }} outside, the lattice error of
        section "set-up" at work.
    figures:
      - path: results/figures/sedimentation_fig7.svg
        caption: "Fig. 7 regenerated: close-up of the gas density at $t$ = 0.161 with the fitted gradient inside the layer and that of (7.7)."
      - path: results/figures/sedimentation_gradient.svg
        caption: "Local gas density gradient between neighbouring gas particles at $t$ = 0.161, rest and equilibrium starts, against (7.7) for each and the dust-free (7.8)."
