"""The scene protocol: every registered scene runs in every dimension it supports.

A scene is one module of ``dustysph.scenes`` (NAME, DIMS, PARAMS, QUICK, check, build, metrics) plus
its case file ``cases/<NAME>.yaml``; nothing here names a scene, so a new scene is tested by being
registered (docs/adding-a-scene.md).
"""

from __future__ import annotations

import hashlib
import numpy as np
import pytest

from dustysph.config import CaseError, load_case
from dustysph.io import particle_columns
from dustysph.paths import CASES
from dustysph.runner import Frame, reference_speed, simulate, write_outputs
from dustysph.scenes import SCENES

RUNS = [(name, dim) for name, module in sorted(SCENES.items()) for dim in module.DIMS]


def quick_case(name: str, dim: int):
    module = SCENES[name]
    extra = getattr(module, "QUICK_BY_DIM", {}).get(dim, {})  # e.g. the periodic axes of a 2D layer
    return load_case(CASES / f"{name}.yaml", {**module.QUICK, **extra, "domain.dim": dim})


def test_the_registry_imports_a_scene_when_asked_and_refuses_a_name_not_its_module_s(tmp_path):
    """scenes.SCENES knows the scenes from their NAME lines and imports one when asked for: validating a
    dustybox case imports no other scene (a fresh interpreter); a NAME that is not the module's is refused."""
    import subprocess
    import sys

    from dustysph import scenes

    code = ("import sys; from dustysph.config import load_case; from dustysph.paths import CASES; "
            "load_case(CASES / 'dustybox.yaml'); "
            "print(sorted(m for m in sys.modules if m.startswith('dustysph.scenes.')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert eval(out) == ["dustysph.scenes.common", "dustysph.scenes.drag_only", "dustysph.scenes.dustybox"]
    (tmp_path / "good.py").write_text('NAME = "good"\n')
    (tmp_path / "helper.py").write_text("X = 1\n")
    assert list(scenes._Registry(tmp_path)) == ["good"]
    (tmp_path / "bad.py").write_text('NAME = "other"\n')
    with pytest.raises(ImportError, match="bad: NAME = 'other'"):
        scenes._Registry(tmp_path)


def test_every_scene_follows_the_protocol():
    for name, module in SCENES.items():
        assert (CASES / f"{name}.yaml").is_file(), f"scene {name} has no case file cases/{name}.yaml"
        assert set(module.DIMS) <= {1, 2, 3} and module.DIMS, name
        for attr in ("PARAMS", "QUICK", "check", "build", "metrics"):
            assert hasattr(module, attr), f"scene {name} lacks {attr}"
        assert (module.__doc__ or "").strip(), f"scene {name} has no docstring (the case reference quotes it)"


@pytest.mark.parametrize("name, dim", RUNS, ids=[f"{n}-{d}d" for n, d in RUNS])
def test_every_scene_runs_in_every_dimension_it_supports(name, dim, tmp_path):
    case = quick_case(name, dim)
    setup, result = simulate(case, progress=False)
    assert not result.diverged, result.reason
    # the frames as docs/adding-a-scene.md describes them: runner.Frame(step, t, state), from t = 0 to the last step
    assert all(isinstance(f, Frame) for f in result.frames)
    assert (result.frames[0].step, result.frames[0].t, result.frames[-1].step) == (0, 0.0, setup.steps)
    last = result.frames[-1].state
    assert last.gas.x.shape[1] == dim and last.gas.v.shape[1] == dim and last.dust.x.shape[1] == dim
    assert setup.model.dim == dim
    if setup.model.gravity is None and setup.model.boundary is None:  # nothing but pair forces
        # Momentum is conserved to round-off of its own scale: the largest sum of m|v| over the run, or,
        # for a scene at rest, the total mass times the speed a run of it can reach (c with pressure):
        # a scene at rest holds its momentum to round-off too, not exactly.
        p = np.array([f.state.momentum() for f in result.frames])
        moving = max(float((s.gas.m * np.linalg.norm(s.gas.v, axis=1)).sum()
                           + (s.dust.m * np.linalg.norm(s.dust.v, axis=1)).sum()) for _, _, s in result.frames)
        s0 = result.frames[0].state
        scale = max(moving, float(s0.gas.m.sum() + s0.dust.m.sum()) * reference_speed(setup))
        assert np.abs(p - p[0]).max() <= 1e-12 * scale
    summ = write_outputs(tmp_path / "a", case, setup, result)
    fom = summ["figures_of_merit"]  # the scene's metrics, in strict JSON: a figure is a number or null
    assert "error" not in fom, fom.get("error")
    for key, value in fom.items():
        if value is None:
            assert f"{key}__unmeasured" in fom, f"{name} {dim}D: {key} is null without a reason"
    head = (tmp_path / "a" / "particles.csv").read_text().splitlines()[0]
    assert tuple(head.split(",")) == particle_columns(dim)
    assert summ["n_gas"] == last.gas.n
    # determinism: the same case gives the same bytes
    setup2, result2 = simulate(quick_case(name, dim), progress=False)
    write_outputs(tmp_path / "b", case, setup2, result2)
    for f in ("particles.csv", "summary.json"):
        a, b = ((tmp_path / d / f).read_bytes() for d in ("a", "b"))
        assert hashlib.sha256(a).digest() == hashlib.sha256(b).digest(), f"{name} {dim}D: {f} differs"


@pytest.mark.parametrize("name", sorted(SCENES))
def test_a_dimension_a_scene_does_not_support_is_refused_by_key(name):
    module = SCENES[name]
    for dim in {1, 2, 3} - set(module.DIMS):
        with pytest.raises(CaseError) as err:
            quick_case(name, dim)
        assert err.value.key == "domain.dim"
