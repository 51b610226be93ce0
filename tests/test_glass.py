"""Relaxed particle sets (dustysph.glass): determinism, uniformity, periodicity, the equilibrium they
give the dusty medium, the pairing refusal, the file format, and layout.kind glass in cases and the CLI."""

import numpy as np
import pytest

from dustysph import glass, kernel
from dustysph.cli import main
from dustysph.config import CaseError
from dustysph.pairs import HAVE_NUMBA, Box, brute_force_pairs
from dustysph.scenes import dustywave
from dustysph.state import State
from dustysph.studies import base

CASE = "cases/dustywave.yaml"
GLASS = {"domain.dim": 2, "layout.kind": "glass", "layout.interleave": "coincident", "kernel.h_factor": 1.2,
         "gas.n": 12, "dust.n": 12}


@pytest.fixture(scope="module")
def g12():
    return glass.relax(12, 1.2, seed=3)


def test_the_same_seed_gives_the_same_bytes_and_another_seed_another_glass(g12):
    again = glass.relax(12, 1.2, seed=3)
    assert glass.glass_bytes(again) == glass.glass_bytes(g12)
    other = glass.relax(12, 1.2, seed=4)
    assert not np.array_equal(other.x, g12.x)


def test_the_glass_is_uniform_and_in_equilibrium(g12):
    # The density measure: rms of sum_b dx^D W_ab over its mean, 1 % the bar (DENSITY_RMS_BAR);
    # the residual of (**), max_a |sum_b dx^D grad_a W_ab| h, below force_tol (1e-9); nobody paired.
    m = g12.meta
    assert m["density_rms"] <= glass.DENSITY_RMS_BAR
    assert m["force_residual"] <= m["force_tol"] == glass.DEFAULT_FORCE_TOL
    assert m["paired_fraction"] == 0.0 and m["nearest_min"] > 0.5
    rho = glass.summation_density(g12.x, 1.2 / 12, 1.0 / 12)
    assert np.sqrt(np.mean((rho / rho.mean() - 1.0) ** 2)) == pytest.approx(m["density_rms"], rel=1e-12)
    assert np.all((g12.x >= 0.0) & (g12.x < 1.0))


def test_the_energy_is_periodic_and_its_gradient_is_the_pair_sum():
    # Brute force over all pairs at the minimum image (the oracle of the candidate list and of the
    # compiled path): equal to round-off (1e-13 of U); U and grad U unchanged (1e-12) when every
    # particle is shifted by the same vector and wrapped; the gradient is -d/dx of U (central
    # differences, 1e-6 relative: the step 1e-7 of the box, O(step^2) truncation).
    rng = np.random.default_rng(0)
    n, h = 10, 0.13
    x = rng.uniform(0.0, 1.0, (n * n, 2))
    box = Box(np.zeros(2), np.ones(2), periodic=True)
    p = brute_force_pairs(x, x, kernel.SUPPORT * h, box)
    keep = p.i < p.j
    U_bf = 0.01 * float(np.sum(kernel.W(p.r[keep], h, 2)))
    cand = glass._Candidates(h, 2)
    U, g = glass.energy_numpy(x, *cand.pairs(x), h, 0.1)
    assert U == pytest.approx(U_bf, rel=1e-13)
    if HAVE_NUMBA:
        U2, g2 = glass.energy(x, *cand.pairs(x), h, 0.1)
        assert U2 == pytest.approx(U, rel=1e-13) and np.abs(g2 - g).max() < 1e-12 * np.abs(g).max()
    xs = np.mod(x + np.array([0.37, 0.81]), 1.0)
    Us, gs = glass.energy_numpy(xs, *glass._Candidates(h, 2).pairs(xs), h, 0.1)
    assert Us == pytest.approx(U, rel=1e-12) and np.abs(gs - g).max() < 1e-10 * np.abs(g).max()
    e = 1e-7
    for a, c in ((0, 0), (5, 1), (77, 0)):
        xp, xm = x.copy(), x.copy()
        xp[a, c] += e
        xm[a, c] -= e
        fd = (glass.energy_numpy(xp, *cand.pairs(xp), h, 0.1)[0] - glass.energy_numpy(xm, *cand.pairs(xm), h, 0.1)[0]) / (2 * e)
        assert fd == pytest.approx(g[a, c], rel=1e-6, abs=1e-9 * np.abs(g).max())


def test_the_dusty_medium_at_rest_on_a_glass_is_an_equilibrium_of_the_solvers_forces(g12, tmp_path):
    # With uniform rhohat and theta and the dust on the gas's sites every pressure sum of (2.18),
    # (2.19) is sum_b grad W over the glass's sites: its residual (**) 1e-9 h^-1 gives gas
    # accelerations 2 c^2 (1 + theta_d/(2 theta_g)) of it and dust ones c^2 rhohat_g/(theta_g rho_d)
    # of it: below 3e-9 c^2/h.  A dust glass of its own gives 1e-4 c^2/h and more (the module
    # docstring): the bar separates them by five decades.
    f = tmp_path / "g.glass"
    glass.write_glass(f, g12)
    case = base.load(CASE, {**GLASS, "layout.seed": 3, "layout.glass_file": str(f)})
    setup = dustywave.build(case)
    m = case.scene.medium(case)
    s = setup.state
    gas = s.gas.with_(x=g12.x.copy(), v=np.zeros_like(s.gas.v), rhohat=np.full(s.gas.n, m.rhohat_g),
                      theta=np.full(s.gas.n, m.theta_g))
    dust = s.dust.with_(x=g12.x.copy(), v=np.zeros_like(s.dust.v), rhohat=np.full(s.dust.n, m.rhohat_d),
                        theta=np.full(s.dust.n, m.theta_d))
    h = setup.model.h
    r = setup.model.explicit_rates(State(gas, dust))
    assert np.abs(r.a_g).max() * h < 3e-9 and np.abs(r.a_d).max() * h < 3e-9
    other = dust.with_(x=glass.relax(12, 1.2, seed=4).x)   # the dust on a glass of its own
    r = setup.model.explicit_rates(State(gas, other))
    assert np.abs(r.a_d).max() * h > 1e-5


def test_pairing_is_refused():
    # h = 1.5 dx in 2D: the M4 pairing instability; the minimiser pairs most particles (98 % at 16^2).
    with pytest.raises(RuntimeError, match="paired"):
        glass.relax(12, 1.5, seed=0)


def test_a_glass_file_reads_back_bit_for_bit_and_bad_files_are_refused(g12, tmp_path):
    f = tmp_path / "g.glass"
    glass.write_glass(f, g12)
    back = glass.read_glass(f)
    assert np.array_equal(back.x, g12.x) and back.meta == g12.meta
    text = f.read_text()
    bad = {"first line": "nonsense\n" + text,
           "count": text + "0.5,0.5\n",
           "range": text.replace("\n0.", "\n1.", 1),
           "number": text.replace("\n0.", "\nx.", 1)}
    for name, t in bad.items():
        p = tmp_path / f"{name.replace(' ', '_')}.glass"
        p.write_text(t)
        with pytest.raises(glass.GlassFileError) as err:
            glass.read_glass(p)
        assert "\n" not in str(err.value), name


@pytest.mark.parametrize("over, key", [
    ({"domain.dim": 1}, "layout.kind"),
    ({"domain.periodic": [True, False]}, "layout.kind"),
    ({"layout.jitter": 0.1}, "layout.jitter"),
    ({"layout.offset": 0.5}, "layout.offset"),
    ({"layout.interleave": "staggered"}, "layout.interleave"),
    ({"layout.glass_file": "a.txt"}, "layout.glass_file"),
])
def test_bad_glass_layouts_are_one_line_errors(over, key):
    with pytest.raises(CaseError) as err:
        base.load(CASE, {**GLASS, **over})
    assert err.value.key == key


def test_a_glass_file_on_a_lattice_or_of_another_case_is_refused(g12, tmp_path):
    with pytest.raises(CaseError) as err:
        base.load(CASE, {"layout.glass_file": "x.glass"})
    assert err.value.key == "layout.glass_file"
    f = tmp_path / "g.glass"
    glass.write_glass(f, g12)
    case = base.load(CASE, {**GLASS, "layout.seed": 3, "layout.glass_file": str(f), "kernel.h_factor": 1.1})
    with pytest.raises(CaseError, match="kernel.h_factor") as err:
        dustywave.build(case)
    assert err.value.key == "layout.glass_file"


def test_the_cli_writes_the_glass_a_run_reads(tmp_path, capsys):
    f = tmp_path / "w.glass"
    sets = [f"{k}={v}" for k, v in {**GLASS, "gas.n": 10, "dust.n": 10}.items()]
    args = ["glass", CASE, "--out", str(f)]
    for s in sets:
        args += ["--set", s]
    assert main(args) == 0
    assert glass.read_glass(f).meta["n"] == 10
    assert main(["glass", CASE, "--out", str(tmp_path / "w.txt")]) == 2
    assert capsys.readouterr().err.strip().splitlines()[-1].startswith("error: --out")
    run = ["run", CASE, "--out", str(tmp_path / "run"), "--no-progress", "--set", "time.t_end=0.02",
           "--set", f"layout.glass_file={f}"]
    for s in sets:
        run += ["--set", s]
    assert main(run) == 0
