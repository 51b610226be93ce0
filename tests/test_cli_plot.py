"""``dustysph plot RUN_DIR``: pictures of a run's particles.csv (1D profiles, 2D scatter renders),
deterministic bytes, and bad input refused with one line, exit 2, nothing written."""

from __future__ import annotations

import re

import pytest

from dustysph import cli
from dustysph.paths import CASES

# Small dusty waves: 1D with 16 particles a phase over 0.3 (5 frames), 2D on 10^2 lattices at h = 2 dx
# (the smallest lattice whose kernel support 4 dx is under half the box), 2 steps (3 frames).
RUNS = {
    "d1": ["--set", "gas.n=16", "--set", "dust.n=16", "--set", "time.t_end=0.3"],
    "d2": ["--set", "domain.dim=2", "--set", "gas.n=10", "--set", "dust.n=10", "--set", "kernel.h_factor=2.0",
           "--set", "time.t_end=0.1", "--set", "output.every=1"],
}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("plot_runs")
    for name, sets in RUNS.items():
        assert cli.main(["run", str(CASES / "dustywave.yaml"), *sets, "--out", str(root / name), "--no-progress"]) == 0
    return root


def _texts(svg: bytes) -> list[str]:
    """The SVG's texts: a plain one whole, one set as maths (mathtext: a <tspan> a glyph) read glyph by
    glyph from left to right, with its spaces (a maths space is a gap, no glyph: "t=0.3" for $t = 0.3$)."""
    out = []
    for inner in re.findall(r"<text\b[^>]*>(.*?)</text>", svg.decode(), re.S):
        spans = re.findall(r'<tspan x="([-\d.]+)"[^>]*>([^<]*)</tspan>', inner)
        text = "".join(t for _, t in sorted(spans, key=lambda s: float(s[0]))) if spans else inner
        out.append(text.replace("\xa0", " "))
    return out


def test_a_1d_run_is_drawn_as_profiles_with_time_on_a_ramp(runs, cli_main):
    rc, out, err = cli_main(["plot", str(runs / "d1")])
    assert rc == 0, err
    svg = (runs / "d1" / "particles.svg").read_bytes()
    texts = _texts(svg)
    # v and rhohat against x in code units; the gas and the dust distinguished; four frames of the five
    assert {"x (code units)", "v (code units)", "gas", "dust"} <= set(texts)
    assert any(t.startswith("ρ") and t.endswith("(code units)") for t in texts)  # ρ̂: the hat a glyph of its own
    assert sum(t.startswith("t=") for t in texts) == 4 and "t=0" in texts and "t=0.3" in texts
    assert (runs / "d1" / "particles.csv").stat().st_size > 0  # the run's own csv is left alone
    rc, _, err = cli_main(["plot", str(runs / "d1"), "--out", str(runs / "again.svg")])
    assert rc == 0, err
    assert (runs / "again.svg").read_bytes() == svg  # deterministic bytes
    rc, _, err = cli_main(["plot", str(runs / "d1"), "--frame", "-1", "--field", "theta",
                           "--out", str(runs / "d1_last.png")])
    assert rc == 0, err
    assert (runs / "d1_last.png").read_bytes().startswith(b"\x89PNG")


def test_a_2d_run_is_drawn_as_particles_coloured_by_a_field(runs, cli_main):
    rc, _, err = cli_main(["plot", str(runs / "d2")])
    assert rc == 0, err
    texts = _texts((runs / "d2" / "particles.svg").read_bytes())
    assert "gas (100 particles)" in texts and "dust (100 particles)" in texts
    assert "|v| (code units)" in texts and "y (code units)" in texts
    assert any(t.startswith("d2: t=") and t.endswith("step 2") for t in texts)  # the last frame by default
    rc, _, err = cli_main(["plot", str(runs / "d2"), "--field", "rhohat", "--frame", "0",
                           "--out", str(runs / "d2_first.svg")])
    assert rc == 0, err
    texts = _texts((runs / "d2_first.svg").read_bytes())
    assert any(t.startswith("ρ") and t.endswith("(code units)") for t in texts) and "d2: t=0, step 0" in texts


@pytest.mark.parametrize("args, says", [
    (["plot", "{root}/none"], "error: RUN_DIR: no such directory"),
    (["plot", "{root}/empty"], "error: RUN_DIR: {root}/empty holds no particles.csv"),
    (["plot", "{root}/d2", "--field", "pressure"], "error: --field: unknown field 'pressure'; this run has speed"),
    (["plot", "{root}/d2", "--frame", "3"], "error: --frame: 3 is out of range: the run has 3 frames"),
    (["plot", "{root}/d2", "--frame", "-4"], "error: --frame: -4 is out of range"),
    (["plot", "{root}/d2", "--out", "{root}/d2/picture.pdf"], "error: --out: a picture's name ends in .svg or .png"),
    (["plot", "{root}/d2", "--out", "{root}/nowhere/p.svg"], "error: --out: no such directory"),
    (["plot", "{root}/d2", "--frame", "last"], "error: argument --frame: invalid int value"),
])
def test_bad_input_is_one_line_exit_2_and_nothing_written(runs, cli_main, args, says):
    (runs / "empty").mkdir(exist_ok=True)
    before = sorted(p.relative_to(runs) for p in runs.rglob("*"))
    rc, out, err = cli_main([a.format(root=runs) for a in args])
    assert rc == 2 and out == ""
    assert err.startswith(says.format(root=runs)) and err.count("\n") == 1, err
    assert sorted(p.relative_to(runs) for p in runs.rglob("*")) == before
