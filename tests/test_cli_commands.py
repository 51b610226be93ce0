"""The command line: subcommands, exit statuses, one-line errors, the bench hook."""

from __future__ import annotations

import json
import sys
import types

import pytest

from dustysph import cli, config
from dustysph.paths import CASES


def run(argv, capsys):
    try:
        rc = cli.main(argv)
    except SystemExit as exc:
        rc = exc.code
    out, err = capsys.readouterr()
    return rc, out, err


def test_run_writes_the_two_outputs_and_exits_0(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    rc, out, err = run(["run", str(CASES / "single_dust.yaml"), "--out", "res", "--no-progress"], capsys)
    assert rc == 0, err
    assert sorted(p.name for p in (tmp_path / "res").iterdir()) == ["particles.csv", "summary.json"]
    assert json.loads((tmp_path / "res" / "summary.json").read_text())["diverged"] is False
    assert out == "" and err.count("\n") == 2 and "15 of 15 steps" in err
    assert err.splitlines()[0].startswith("references skipped: exact_frozen (")  # one line: what, why, how to ask


def test_the_frozen_exact_solution_is_computed_only_on_request(tmp_path, monkeypatch, capsys):
    """Without --references the summary skips the scene's REFERENCES, says so in one line (what, its cost,
    how to ask), and counts nothing for them in the estimates; with it they are computed, equal to what a
    study measures (scenes.measure); particles.csv is the same bytes either way."""
    from dustysph import runner, scenes

    monkeypatch.chdir(tmp_path)
    sets = ["--set", "domain.dim=2", "--set", "gas.n=8", "--set", "dust.n=8", "--set", "time.t_end=0.5"]
    box = str(CASES / "dustybox.yaml")
    rc, _, err = run(["run", box, "--out", "plain", "--no-progress", *sets], capsys)
    assert rc == 0, err
    rc, _, err_asked = run(["run", box, "--out", "asked", "--no-progress", "--references", *sets], capsys)
    assert rc == 0 and err_asked.count("\n") == 1, err_asked
    plain, asked = (json.loads((tmp_path / d / "summary.json").read_text()) for d in ("plain", "asked"))
    note = plain["references"]
    assert note.startswith("skipped: relative_velocity_frozen, frozen_max_deviation (") and "\n" not in note
    assert "a dense eigendecomposition of 256 unknowns, about " in note and "--references" in note
    assert err.splitlines()[0] == f"references {note}"
    assert asked["references"] == "computed"
    fom, fom_asked = plain["figures_of_merit"], asked["figures_of_merit"]
    assert fom["frozen_max_deviation"] is None and "--references" in fom["frozen_max_deviation__unmeasured"]
    assert 0.0 <= fom_asked["frozen_max_deviation"] < 0.1  # measured (the study's own test bounds it closer)
    assert {k: v for k, v in fom.items() if "frozen" not in k} == \
        {k: v for k, v in fom_asked.items() if "frozen" not in k}
    assert (tmp_path / "plain" / "particles.csv").read_bytes() == (tmp_path / "asked" / "particles.csv").read_bytes()
    case = config.load_case(box, {"domain.dim": 2, "gas.n": 8, "dust.n": 8, "time.t_end": 0.5})
    setup, result = runner.simulate(case, progress=False)
    assert fom_asked["frozen_max_deviation"] == scenes.measure(case, setup, result.frames)["frozen_max_deviation"]
    counts = runner.count_pairs(setup)
    skipped, _ = runner.estimate_bytes(case, setup, counts)
    computed, _ = runner.estimate_bytes(case, setup, counts, references=True)
    assert skipped < computed <= skipped + case.scene.metrics_bytes(case, setup, counts.gas_dust)  # (the largest transient)
    # a scene without REFERENCES has nothing to skip
    rc, _, err = run(["run", str(CASES / "dustywave.yaml"), "--out", "wave", "--no-progress",
                      "--set", "time.t_end=0.01"], capsys)
    assert rc == 0 and err.count("\n") == 1, err
    assert json.loads((tmp_path / "wave" / "summary.json").read_text())["references"] == "none"


@pytest.mark.parametrize("argv", [[], ["frobnicate"], ["run"], ["run", "x.yaml"], ["run", "--out", "o"],
                                  ["run", "x.yaml", "--out", "o", "--max-steps", "lots"], ["schema", "--json"],
                                  ["run", "x.yaml", "--out", "o", "--max-seconds", "soon"], ["--frobnicate"],
                                  ["check"]])
def test_usage_errors_are_one_line_exit_2(argv, capsys):
    rc, out, err = run(argv, capsys)
    assert rc == 2
    assert err.startswith("error: ") and err.count("\n") == 1, err
    assert "Traceback" not in err and "usage:" not in err


def test_help_exits_0(capsys):
    rc, out, _ = run(["--help"], capsys)
    assert rc == 0 and "run" in out and "check" in out and "schema" in out


def test_schema_json_has_one_schema_per_scene(capsys):
    from dustysph.scenes import SCENES

    rc, out, _ = run(["schema"], capsys)
    assert rc == 0
    doc = json.loads(out)
    assert sorted(doc) == sorted(SCENES)
    for name, sch in doc.items():
        assert sch == config.schema_for(name)


def test_check_validates_without_writing(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    rc, out, err = run(["check", str(CASES / "two_streams.yaml"), "--set", "drag.K=1000"], capsys)
    assert rc == 0, err
    assert out.startswith("ok: ") and "50 gas + 50 dust" in out
    assert list(tmp_path.iterdir()) == []


def test_interrupt_is_exit_130_and_writes_nothing(tmp_path, monkeypatch, capsys):
    from dustysph import runner

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(runner, "simulate", interrupted)
    rc, _, err = run(["run", str(CASES / "single_dust.yaml"), "--out", "res"], capsys)
    assert rc == 130 and err == "error: interrupted\n"
    assert not (tmp_path / "res").exists()


def test_the_bench_hook(monkeypatch):
    """build_parser adds `bench` through dustysph.bench.add_parser when that module exists, and works without it."""
    import importlib.util

    real_find_spec = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "dustysph.bench" else real_find_spec(name, *a))
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    assert "bench" not in sub.choices

    calls = []
    fake = types.ModuleType("dustysph.bench")
    fake.add_parser = lambda subparsers: calls.append(subparsers.add_parser("bench"))
    monkeypatch.setitem(sys.modules, "dustysph.bench", fake)
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: object() if name == "dustysph.bench"
                        else real_find_spec(name, *a))
    import dustysph

    monkeypatch.setattr(dustysph, "bench", fake, raising=False)
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    assert "bench" in sub.choices and len(calls) == 1


def test_load_case_takes_overrides_as_strings_or_a_dict():
    """What the Snakefile calls at parse time: the same validation as the CLI."""
    a = config.load_case(CASES / "two_streams.yaml", ["drag.K=1000", "drag.scheme=explicit"])
    b = config.load_case(CASES / "two_streams.yaml", {"drag.K": "1000", "drag.scheme": "explicit"})
    assert a.hash == b.hash and a["drag.K"] == 1000
    with pytest.raises(config.CaseError) as err:
        config.load_case(CASES / "two_streams.yaml", {"drag.K": ".nan"})
    assert err.value.key == "drag.K"
