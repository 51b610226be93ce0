"""The command line as its users expect it (issue 12, item 5): --version, defaults in --help, any
writable --out (tested with the path corpus in test_hardening_inputs.py), and no warnings in normal runs.
"""

from __future__ import annotations

import subprocess
import sys
import warnings

import pytest

import dustysph
from dustysph.paths import CASES


def test_version(cli_main):
    rc, out, err = cli_main(["--version"])
    assert rc == 0 and out == f"dustysph {dustysph.__version__}\n" and err == ""


def test_version_of_the_installed_command():
    p = subprocess.run([sys.executable, "-m", "dustysph", "--version"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0 and p.stdout.strip() == f"dustysph {dustysph.__version__}"


@pytest.mark.parametrize("argv,shown", [
    (["run", "--help"], ["(default: $DUSTYSPH_MAX_PARTICLES, else 200000)", "(default: $DUSTYSPH_MAX_SECONDS, else 600)",
                         "(default: a bar on a terminal", "(default: none)", "(required)"]),
    (["check", "--help"], ["(default: $DUSTYSPH_MAX_STEPS, else 1000000)"]),
    (["schema", "--help"], ["(default: the JSON schema)"]),
    (["bench", "drag", "--help"], ["(default: two_stage)", "(default: 2)", "(default: gas_major)", "(default: 3)"]),
])
def test_help_shows_the_defaults(argv, shown, cli_main):
    """Before, the bench options without a help text showed nothing, and no option its default."""
    rc, out, _ = cli_main(argv)
    text = " ".join(out.split())  # argparse wraps lines
    assert rc == 0
    for words in shown:
        assert words in text, words


CASE_FILES = sorted(CASES.glob("*.yaml"))


@pytest.mark.parametrize("case", CASE_FILES, ids=lambda p: p.stem)
def test_normal_runs_print_no_runtime_warning(case, tmp_path, cli_main, monkeypatch):
    """Every case as shipped, through the CLI, with NumPy's RuntimeWarnings turned into errors."""
    monkeypatch.chdir(tmp_path)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        rc, _, err = cli_main(["run", str(case), "--out", "out", "--no-progress", "--max-rows", "10000000"])
    assert rc == 0, err
    assert "Warning" not in err


def test_a_layer_that_has_piled_up_warns_of_nothing(tmp_path, cli_main, monkeypatch):
    """A layer thinner than two kernel supports has no interior: its interior figures are null with a
    reason, where they were the mean of an empty slice (a RuntimeWarning per figure, late in long runs)."""
    import json

    monkeypatch.chdir(tmp_path)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        rc, _, err = cli_main(["run", str(CASES / "sedimentation.yaml"), "--out", "out", "--no-progress",
                          "--set", "scene.layer_top=0.63", "--set", "time.t_end=0.002"])
    assert rc == 0, err
    fom = json.loads((tmp_path / "out" / "summary.json").read_text())["figures_of_merit"]
    final = fom["final"] if "final" in fom else fom
    assert final["delta_v_interior"] is None and "inside the layer" in final["delta_v_interior__unmeasured"]
