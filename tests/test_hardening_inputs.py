"""Hostile input: every bad case file, --set value, path and limit gets exit 2,
one line ``error: KEY: ...`` naming the key, no traceback, nothing written.

The corpus is data: tests/data/bad_cases/files/* (each file says in its
first line which key the error must name, and in its second line its class),
tests/data/bad_cases/overrides.yaml (hostile --set values applied to
base.yaml), plus the path and limit inputs below, which need the test's own
directories.  Almost all go through ``cli.main`` in this interpreter (fast);
a handful go through the real command in subprocesses.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from dustysph import cli

CORPUS = Path(__file__).parent / "data" / "bad_cases"
FILES = sorted((CORPUS / "files").iterdir())
OVERRIDES = yaml.safe_load((CORPUS / "overrides.yaml").read_text())


def header(path: Path, field: str) -> str:
    return re.search(rf"^# {field}: (.*)$".encode(), path.read_bytes(), re.M).group(1).decode()


def tree(root: Path) -> set:
    return {p.relative_to(root) for p in root.rglob("*")}


@pytest.fixture
def project(tmp_path, monkeypatch):
    """A project directory (the working directory) holding a valid case."""
    proj = tmp_path / "proj"
    proj.mkdir()
    (proj / "base.yaml").write_bytes((CORPUS / "base.yaml").read_bytes())
    monkeypatch.chdir(proj)
    for var in ("DUSTYSPH_MAX_PARTICLES", "DUSTYSPH_MAX_STEPS", "DUSTYSPH_MAX_ROWS"):
        monkeypatch.delenv(var, raising=False)
    return proj


def run_main(argv, capsys):
    try:
        rc = cli.main(argv)
    except SystemExit as exc:  # argparse errors
        rc = exc.code
    out, err = capsys.readouterr()
    return rc, out, err


def assert_refused(rc, out, err, key, written: list[Path], before=None, root=None):
    assert "Traceback" not in err
    assert rc == 2, err
    assert out == ""
    assert err.endswith("\n") and err.count("\n") == 1, f"not one line: {err!r}"
    assert err.startswith(f"error: {key}: "), f"expected the key {key!r}: {err!r}"
    for path in written:
        assert not os.path.lexists(path), f"{path} was written"
    if root is not None:
        assert tree(root) == before, "something was written in the project"


def test_corpus_is_large_and_covers_every_class():
    classes = {header(p, "class") for p in FILES}
    assert len(FILES) + len(OVERRIDES) + len(UNDECODABLE) + len(PATHS) + len(LIMITS) >= 50
    assert {"wrong type", "missing section", "unknown key", "nan/inf", "zero/negative size", "huge count",
            "yaml hostile", "non-UTF-8", "duplicate key", "cross-key"} <= classes
    assert any(b"\xff" in p.read_bytes() or b"\xe9" in p.read_bytes() for p in FILES)


def test_the_base_case_is_valid(project, capsys):
    """The control: without the hostile change the base case runs."""
    rc, _, err = run_main(["run", "base.yaml", "--out", "out", "--no-progress"], capsys)
    assert rc == 0, err
    assert (project / "out" / "summary.json").is_file()


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_bad_case_file(path, project, capsys):
    before = tree(project)
    rc, out, err = run_main(["run", str(path), "--out", "out/x", "--no-progress"], capsys)
    assert_refused(rc, out, err, header(path, "error-key"), [project / "out"], before, project)


@pytest.mark.parametrize("entry", OVERRIDES, ids=lambda e: " ".join(e["set"]))
def test_bad_set_value(entry, project, capsys):
    before = tree(project)
    argv = ["run", "base.yaml", "--out", "out/x", "--no-progress"]
    for s in entry["set"]:
        argv += ["--set", s]
    rc, out, err = run_main(argv, capsys)
    assert_refused(rc, out, err, entry["key"], [project / "out"], before, project)


# Command-line bytes that are not UTF-8 reach Python as lone surrogates (os.fsdecode).
UNDECODABLE = [
    (os.fsdecode(b"description=caf\xe9"), "description"),
    (os.fsdecode(b"drag.K=1\xff"), "drag.K"),
    (os.fsdecode(b"dr\xffag.K=1"), "dr\\udcffag"),
]


@pytest.mark.parametrize("assignment,key", UNDECODABLE, ids=["latin1-value", "ff-in-number", "ff-in-key"])
def test_set_value_with_undecodable_bytes(assignment, key, project, capsys):
    before = tree(project)
    rc, out, err = run_main(["run", "base.yaml", "--out", "out/x", "--set", assignment], capsys)
    assert_refused(rc, out, err, key, [project / "out"], before, project)


# -- paths: what a run reads (the case) and where it writes (--out) ------------------------


def _outside(proj: Path) -> Path:
    return proj.parent / "outside"


def out(*args):
    """A bad --out (and flags) with the valid case."""
    return lambda proj: ("base.yaml", list(args))


def case(path):
    """A bad case path with a good --out."""
    return lambda proj: (path, ["--out", "out/x"])


def _out_outside(proj):
    return "base.yaml", ["--out", str(_outside(proj) / "run")]


def _out_symlink(target):
    def make(proj):
        (proj / "link").symlink_to(target(proj) if callable(target) else target)
        return "base.yaml", ["--out", "link/run"]
    return make


def _out_file(proj):
    (proj / "taken").write_text("not a directory\n")
    return "base.yaml", ["--out", "taken"]


def _case_link(target):
    def make(proj):
        (proj / "evil.yaml").symlink_to(target)
        return "evil.yaml", ["--out", "out/x"]
    return make


def _case_fifo(proj):
    os.mkfifo(proj / "pipe.yaml")  # opening it would block for ever
    return "pipe.yaml", ["--out", "out/x"]


def _case_big(proj):
    (proj / "big.yaml").write_text((CORPUS / "base.yaml").read_text() + "# " + "x" * (300 * 1024) + "\n")
    return "big.yaml", ["--out", "out/x"]


def _case_loop(proj):
    (proj / "loop.yaml").symlink_to("loop.yaml")
    return "loop.yaml", ["--out", "out/x"]


def _case_dir(proj):
    (proj / "dir.yaml").mkdir()
    return "dir.yaml", ["--out", "out/x"]


# (id, builder(project) -> (case path, argv after it), the key the error names)
PATHS = [
    ("out-etc", out("--out", "/etc/dustysph-test"), "--out"),
    ("out-etc-even-with-flag", out("--out", "/etc/dustysph-test", "--allow-outside-project"), "--out"),
    ("out-usr-with-flag", out("--out", "/usr/local/dustysph-test", "--allow-outside-project"), "--out"),
    ("out-root-with-flag", out("--out", "/", "--allow-outside-project"), "--out"),
    ("out-proc-with-flag", out("--out", "/proc/self/dustysph-test", "--allow-outside-project"), "--out"),
    ("out-dotdot", out("--out", "../outside/run"), "--out"),
    ("out-dotdot-hidden", out("--out", "sub/../../outside/run"), "--out"),
    ("out-absolute-outside", _out_outside, "--out"),
    ("out-home-tilde", out("--out", "~/dustysph-test-out"), "--out"),
    ("out-symlink-outside", _out_symlink(_outside), "--out"),
    ("out-symlink-etc", _out_symlink("/etc"), "--out"),
    ("out-project-itself", out("--out", "."), "--out"),
    ("out-empty", out("--out", ""), "--out"),
    ("out-is-a-file", _out_file, "--out"),
    ("case-etc-passwd", case("/etc/passwd"), "case"),
    ("case-dev-zero", case("/dev/zero"), "case"),
    ("case-symlink-dev-zero", _case_link("/dev/zero"), "case"),
    ("case-symlink-proc-environ", _case_link("/proc/self/environ"), "case"),
    ("case-fifo", _case_fifo, "case"),
    ("case-directory", _case_dir, "case"),
    ("case-symlink-loop", _case_loop, "case"),
    ("case-missing", case("nowhere.yaml"), "case"),
    ("case-too-big", _case_big, "case"),
]


@pytest.mark.parametrize("name,make,key", PATHS, ids=[p[0] for p in PATHS])
def test_bad_path(name, make, key, project, capsys):
    case_path, rest = make(project)
    before = tree(project)
    rc, out_, err = run_main(["run", case_path, *rest, "--no-progress"], capsys)
    written = [project / "out", _outside(project), Path("/etc/dustysph-test"), Path("/usr/local/dustysph-test"),
               Path("~/dustysph-test-out").expanduser()]
    assert_refused(rc, out_, err, key, written, before, project)


def test_outside_the_project_with_the_flag(project, capsys):
    """The control of the path policy: the flag lets a run write outside the project."""
    target = _outside(project) / "run"
    rc, _, err = run_main(["run", "base.yaml", "--out", str(target), "--allow-outside-project",
                           "--no-progress"], capsys)
    assert rc == 0, err
    assert (target / "summary.json").is_file()


# -- limits: set by whoever runs the case ------------------------------------------------

LIMITS = [
    ("flag-particles", {}, ["--max-particles", "39"], "gas.n"),
    ("flag-steps", {}, ["--max-steps", "4"], "time.steps"),
    ("flag-rows", {}, ["--max-rows", "200"], "output.every"),
    ("env-particles", {"DUSTYSPH_MAX_PARTICLES": "39"}, [], "gas.n"),
    ("env-steps", {"DUSTYSPH_MAX_STEPS": "4"}, [], "time.steps"),
    ("env-rows", {"DUSTYSPH_MAX_ROWS": "239"}, [], "output.every"),
    ("env-not-a-number", {"DUSTYSPH_MAX_STEPS": "lots"}, [], "DUSTYSPH_MAX_STEPS"),
    ("env-zero", {"DUSTYSPH_MAX_PARTICLES": "0"}, [], "DUSTYSPH_MAX_PARTICLES"),
    ("flag-negative", {}, ["--max-steps", "-3"], "--max-steps"),
    ("flag-not-a-number", {}, ["--max-rows", "many"], "argument --max-rows"),
    ("flag-beats-env", {"DUSTYSPH_MAX_STEPS": "1000"}, ["--max-steps", "4"], "time.steps"),
]


@pytest.mark.parametrize("name,env,flags,key", LIMITS, ids=[x[0] for x in LIMITS])
def test_limits_refuse(name, env, flags, key, project, capsys, monkeypatch):
    for var, value in env.items():
        monkeypatch.setenv(var, value)
    before = tree(project)
    rc, out, err = run_main(["run", "base.yaml", "--out", "out/x", "--no-progress", *flags], capsys)
    assert_refused(rc, out, err, key, [project / "out"], before, project)
    if name.startswith(("flag-p", "flag-s", "flag-r", "env-p", "env-s", "env-r", "flag-beats")):
        assert "more than the limit" in err


def test_limits_at_the_boundary_pass(project, capsys, monkeypatch):
    """base.yaml has 40 particles, 5 steps, 40 x 7 = 280 output rows: exactly at the limits it runs."""
    monkeypatch.setenv("DUSTYSPH_MAX_ROWS", "280")
    rc, _, err = run_main(["run", "base.yaml", "--out", "out/x", "--no-progress",
                           "--max-particles", "40", "--max-steps", "5"], capsys)
    assert rc == 0, err


def test_a_huge_case_is_refused_before_anything_is_allocated(project, capsys, monkeypatch):
    """The particle limit is checked on the document, before the scene builds any array."""
    from dustysph.scenes import two_streams

    def explode(case):
        raise AssertionError("build() was called for a case beyond the limits")

    monkeypatch.setattr(two_streams, "build", explode)
    rc, out, err = run_main(["run", "base.yaml", "--out", "out/x", "--set", "gas.n=1000000000000"], capsys)
    assert_refused(rc, out, err, "gas.n", [project / "out"])


def test_check_subcommand_uses_the_same_rules(project, capsys):
    rc, out, err = run_main(["check", "base.yaml", "--set", "drag.K=.nan"], capsys)
    assert_refused(rc, out, err, "drag.K", [])
    rc, out, err = run_main(["check", "base.yaml"], capsys)
    assert rc == 0 and out.startswith("ok: base.yaml")


# -- the real command, in a few subprocesses ---------------------------------------------

REAL = [
    (["run", str(CORPUS / "files" / "yaml_billion_laughs.yaml")], "lol0"),
    (["run", "base.yaml", "--set", os.fsdecode(b"description=caf\xe9")], "description"),
    (["run", str(CORPUS / "files" / "bytes_latin1.yaml")], "case"),
    (["run", "base.yaml", "--set", "drag.K=nan"], "drag.K"),
    (["run", "base.yaml", "--out", "/etc/dustysph-test", "--allow-outside-project"], "--out"),
]


@pytest.mark.parametrize("argv,key", REAL, ids=["anchor-bomb", "set-latin1-bytes", "latin1-file", "set-nan", "out-etc"])
def test_real_command(argv, key, project):
    if "--out" not in argv:
        argv = argv + ["--out", "out/x"]
    before = tree(project)
    p = subprocess.run([sys.executable, "-m", "dustysph", *map(os.fsencode, argv), "--no-progress"], cwd=project,
                       capture_output=True, timeout=60)
    p.stdout, p.stderr = p.stdout.decode("utf-8", "backslashreplace"), p.stderr.decode("utf-8", "backslashreplace")
    assert_refused(p.returncode, p.stdout, p.stderr, key, [project / "out", Path("/etc/dustysph-test")],
                   before, project)
