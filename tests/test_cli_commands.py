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
    assert out == "" and err.count("\n") == 1 and "15 of 15 steps" in err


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
