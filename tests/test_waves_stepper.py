"""The section-6 predictor-corrector: each stage against its definition, periodic wrapping, and its
measured order against the exact solution of the linearised SPH equations (studies.waves_linear)."""

import numpy as np

from dustysph.integrators import STEPPERS, predictor_corrector_step
from dustysph.theory.waves import propagate
from dustysph.state import State
from dustysph.studies import base, waves_linear as wl

CASE = "cases/dustywave.yaml"


def wave_setup(**over):
    o = {"gas.n": 32, "dust.n": 32, "scene.amplitude": "1.0e-6"}  # linear: nonlinear terms ~1e-6 relative
    o.update(over)
    case = base.load(CASE, {k: str(v) for k, v in o.items()})
    return case, case.scene.build(case)


def test_predictor_corrector_stages_follow_section_6():
    # Rebuild one step by hand from the model's rates and compare: identical arithmetic, 1e-14.
    case, setup = wave_setup(**{"drag.K": 3.0})
    m, s, dt = setup.model, setup.state, setup.dt
    r0 = m.explicit_rates(s)
    gh = s.gas.with_(x=s.gas.x + 0.5 * dt * s.gas.v, v=s.gas.v + 0.5 * dt * r0.a_g,
                     rhohat=s.gas.rhohat + 0.5 * dt * r0.R_g, theta=s.gas.theta + 0.5 * dt * r0.T_g)
    rh_d = s.dust.rhohat + 0.5 * dt * r0.R_d
    dh = s.dust.with_(x=s.dust.x + 0.5 * dt * s.dust.v, v=s.dust.v + 0.5 * dt * r0.a_d, rhohat=rh_d,
                      theta=rh_d / m.rho_d)
    L = m.box.length
    gh, dh = gh.with_(x=m.box.lo + np.mod(gh.x - m.box.lo, L)), dh.with_(x=m.box.lo + np.mod(dh.x - m.box.lo, L))
    rh = m.explicit_rates(State(gh, dh))
    vg, vd = s.gas.v + dt * rh.a_g, s.dust.v + dt * rh.a_d                   # v' = v0 + dt f_1/2
    vg, vd = m.implicit_drag(gh, dh, vg, vd, dt)                             # drag from the midpoint state
    x_g = m.box.lo + np.mod(s.gas.x + 0.5 * dt * (s.gas.v + vg) - m.box.lo, L)
    x_d = m.box.lo + np.mod(s.dust.x + 0.5 * dt * (s.dust.v + vd) - m.box.lo, L)
    r1 = m.explicit_rates(State(s.gas.with_(x=x_g, v=vg), s.dust.with_(x=x_d, v=vd)), accelerations=False)
    out = predictor_corrector_step(m, s, dt)
    assert np.allclose(out.gas.v, vg, rtol=0, atol=1e-14)
    assert np.allclose(out.gas.x, x_g, rtol=0, atol=1e-14)
    assert np.allclose(out.dust.x, x_d, rtol=0, atol=1e-14)
    # the trapezoidal end of step, rhohat1 = rhohat0 + dt/2 (R0 + R1) (SPEC: not rhohat0 + dt/2 R1)
    assert np.allclose(out.gas.rhohat, s.gas.rhohat + 0.5 * dt * (r0.R_g + r1.R_g), rtol=0, atol=1e-14)
    assert np.allclose(out.gas.theta, s.gas.theta + 0.5 * dt * (r0.T_g + r1.T_g), rtol=0, atol=1e-14)
    assert np.allclose(out.dust.rhohat, s.dust.rhohat + 0.5 * dt * (r0.R_d + r1.R_d), rtol=0, atol=1e-14)
    assert np.allclose(out.dust.theta, out.dust.rhohat / m.rho_d, rtol=1e-15, atol=0)


def test_periodic_wrap_keeps_every_particle_in_the_box():
    case, setup = wave_setup(**{"scene.amplitude": "0.05", "drag.K": 1.0})
    s = setup.state
    s = State(s.gas.with_(v=s.gas.v + 3.0), s.dust.with_(v=s.dust.v - 2.0))  # everything streams across the ends
    for _ in range(20):
        s = predictor_corrector_step(setup.model, s, setup.dt)
        for p in (s.gas, s.dust):
            assert np.all(p.x >= setup.model.box.lo) and np.all(p.x < setup.model.box.hi)
    assert s.finite()


def test_momentum_is_conserved_by_a_full_step():
    # Pressure and drag both act pairwise: total momentum changes by round-off only (1e-14 of |p|).
    case, setup = wave_setup(**{"scene.amplitude": "0.05", "drag.K": 30.0})
    s = setup.state
    s = State(s.gas.with_(v=s.gas.v + 0.2), s.dust)
    p0 = s.momentum()
    for _ in range(10):
        s = predictor_corrector_step(setup.model, s, setup.dt)
    assert np.abs(s.momentum() - p0).max() < 1e-14 * np.abs(p0).max() * 10


def mode_error(courant, K, scheme="two_stage", t_end=0.25):
    """Max over the gas velocities of |run - exp(B t) y0| at t_end, B the linearised SPH operator."""
    over = {"time.courant": courant, "time.t_end": t_end, "drag.K": K, "drag.scheme": scheme,
            "output.every": 1000}
    if scheme == "exact_be":
        over["drag.sweeps"] = 1
    if K == 0:
        over["physics.drag"] = "false"
    case, setup = wave_setup(**over)
    from dustysph.runner import simulate

    _, res = simulate(case, setup, progress=False)
    s0, s1 = setup.state, res.frames[-1].state
    J = wl.cell_response(setup)
    n, dp = s0.gas.n, setup.dp
    k = 2 * np.pi * np.fft.fftfreq(n, d=dp)
    B = np.array([wl.bloch_matrix(J, kk, dp) for kk in k])
    L = n * dp
    xi_g, xi_d = ((p.x[:, 0] - wl._snapped(p.x, dp)[:, 0] + L / 2) % L - L / 2 for p in (s0.gas, s0.dust))
    y0 = np.stack([np.fft.fft(f) / n for f in (xi_g, s0.gas.v[:, 0], s0.gas.rhohat - np.median(s0.gas.rhohat),
                                                 s0.gas.theta - np.median(s0.gas.theta), xi_d, s0.dust.v[:, 0],
                                                 s0.dust.rhohat - np.median(s0.dust.rhohat))], axis=1)
    y = propagate(B, y0, np.array([res.frames[-1].t]))[:, 0, :]
    v_exact = np.fft.ifft(y[:, 1] * n).real
    return np.abs(s1.gas.v[:, 0] - v_exact).max() / np.abs(s0.gas.v).max()


def test_pressure_stepping_converges_at_second_order_to_the_linearised_sph_solution():
    # No drag: the scheme is second order in dt (SPEC section 6); measured order within 0.25 of 2.
    e = [mode_error(c, 0.0) for c in (0.3, 0.15)]
    order = np.log2(e[0] / e[1])
    assert 1.75 < order < 2.3, (e, order)


def test_pressure_then_drag_splitting_is_first_order():
    # Section 6 applies the explicit pressure kick and then the implicit drag: a sequential (Lie)
    # splitting, whose error is dt^2 A f / 2 per step, so first order overall whatever solves the
    # drag.  Measured against the linearised SPH solution at K = 10 (dt / t_s = 0.19 to 0.05):
    # order within 0.3 of 1 for the paper's two-stage sweeps and for the exact frozen drag
    # exp(-A dt), and the two differ by under 5 % (the pair-by-pair sweeps add little).
    e = {sch: [mode_error(c, 10.0, sch) for c in (0.3, 0.15, 0.075)] for sch in ("two_stage", "exact")}
    for sch, err in e.items():
        orders = np.log2(np.array(err[:-1]) / np.array(err[1:]))
        assert np.all((orders > 0.7) & (orders < 1.3)), (sch, err, orders)
    assert abs(e["two_stage"][0] / e["exact"][0] - 1.0) < 0.05, e


def test_drag_only_stepper_is_unchanged_by_the_gas_dynamics():
    # The section-5 stepper never looks at pressure or densities: same velocities with them on or off.
    case, setup = wave_setup(**{"drag.K": 5.0})
    m0 = setup.model
    from dataclasses import replace

    s = setup.state
    a = STEPPERS["drag_only"](m0, s, setup.dt)
    b = STEPPERS["drag_only"](replace(m0, pressure=False, continuity=False), s, setup.dt)
    assert np.array_equal(a.gas.v, b.gas.v) and np.array_equal(a.gas.rhohat, s.gas.rhohat)


def test_two_stage_sweeps_in_the_predictor_corrector_lose_stability_at_extreme_drag():
    # K = 1e4 with 32 particles per wavelength: dt / t_s ~ 190.  Each two-stage pair update is
    # dissipative on its own (test_drag_schemes), but inside the section-6 step the two sweeps let a
    # short-wave mode grow: the largest speed rises more than tenfold by t = 1.5, while the exact
    # frozen drag exp(-A dt) keeps it bounded by its initial value (report: waves-overdamping).
    growth = {}
    for scheme in ("two_stage", "exact"):
        case, setup = wave_setup(**{"drag.K": 10000.0, "time.t_end": 1.5, "drag.scheme": scheme,
                                    "scene.amplitude": "1.0e-4"})
        from dustysph.runner import simulate

        _, res = simulate(case, setup, progress=False)
        v = [max(np.abs(f.state.gas.v).max(), np.abs(f.state.dust.v).max()) for f in res.frames]
        growth[scheme] = max(v) / v[0]
    assert growth["two_stage"] > 10.0, growth
    assert growth["exact"] <= 1.0 + 1e-9, growth
