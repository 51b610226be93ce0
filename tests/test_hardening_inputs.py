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

from dustysph import cli, runner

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
    classes = {header(p, "class") for p in FILES} | {e["class"] for e in OVERRIDES if "class" in e}
    assert len(FILES) + len(OVERRIDES) + len(UNDECODABLE) + len(PATHS) + len(LIMITS) >= 50
    assert {"wrong type", "missing section", "unknown key", "nan/inf", "zero/negative size", "huge count",
            "yaml hostile", "non-UTF-8", "duplicate key", "cross-key",
            # issue 10
            "yaml 1.1 number", "huge number", "underflow", "degenerate", "precision", "unphysical", "cost"} <= classes
    assert any(b"\xff" in p.read_bytes() or b"\xe9" in p.read_bytes() for p in FILES)


YAML12 = [  # (value in a case file and in --set, what it must read as)
    ("description: 2020-01-01", "description", "2020-01-01"),  # text in YAML 1.2 (a date, refused, in 1.1)
    ("description: yes", "description", "yes"),
    ("gas: {n: 0o24}", "gas.n", 20),  # YAML 1.2 octal (a ValueError traceback before)
    ("gas: {n: 0x14}", "gas.n", 20),
    ("gas: {n: 20}", "gas.n", 20),
    ("gas: {v0: 1e-3}", "gas.v0", 0.001),
    ("gas: {v0: -0.0}", "gas.v0", 0.0),
    ("gas: {v0: 2.2250738585072014e-308}", "gas.v0", 2.2250738585072014e-308),  # the smallest normal float
    ("gas: {v0: 007.5}", "gas.v0", 7.5),  # a float: no octal reading in either version
    ("physics: {drag: True}", "physics.drag", True),
]


@pytest.mark.parametrize("line,key,want", YAML12, ids=[y[0] for y in YAML12])
def test_numbers_are_read_as_yaml_1_2_does(line, key, want, project):
    """The controls of the YAML 1.1 corpus entries: the same values in a case file's text and through --set."""
    from dustysph.config import load_case, parse_yaml

    doc = parse_yaml(line)  # the reader of case files
    section, _, leaf = key.partition(".")
    got = doc[section][leaf] if leaf else doc[section]
    assert got == want and type(got) is type(want)
    text = line.split(": ", 1)[1].strip("{}").split(": ")[-1] if leaf else line.split(": ", 1)[1]
    merged = load_case(project / "base.yaml", [f"{key}={text}"])
    assert merged[key] == want and type(merged[key]) is type(want)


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


@pytest.mark.parametrize("entry", OVERRIDES, ids=lambda e: " ".join(e["set"])[:80])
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


def _out_under_file(proj):
    (proj / "taken").write_text("not a directory\n")
    return "base.yaml", ["--out", "taken/run"]


def _out_output_is_dir(name):
    def make(proj):
        (proj / "out" / "x" / name).mkdir(parents=True)
        return "base.yaml", ["--out", "out/x"]
    return make


_HELD: list = []  # file descriptors holding a lock for the length of one test


def _out_locked(proj):
    """Another run holds the lock of the output directory (the lock lives as long as the test's fd)."""
    import fcntl

    (proj / "busy").mkdir()
    fd = os.open(proj / "busy", os.O_RDONLY | os.O_DIRECTORY)
    fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    _HELD.append(fd)
    return "base.yaml", ["--out", "busy"]


def _case_named_txt(proj):
    """The suffix is checked on the name given, not on a link's target."""
    (proj / "case.txt").symlink_to(proj / "base.yaml")
    return "case.txt", ["--out", "out/x"]


# (id, builder(project) -> (case path, argv after it), the key the error names)
PATHS = [
    ("out-etc", out("--out", "/etc/dustysph-test"), "--out"),
    ("out-etc-even-with-flag", out("--out", "/etc/dustysph-test", "--allow-outside-project"), "--out"),
    ("out-usr-with-flag", out("--out", "/usr/local/dustysph-test", "--allow-outside-project"), "--out"),
    ("out-root-with-flag", out("--out", "/", "--allow-outside-project"), "--out"),
    ("out-proc-with-flag", out("--out", "/proc/self/dustysph-test", "--allow-outside-project"), "--out"),
    ("out-var-lib", out("--out", "/var/lib/dustysph-test"), "--out"),
    ("out-dotdot-into-etc", out("--out", "/tmp/../etc/dustysph-test"), "--out"),
    ("out-symlink-etc", _out_symlink("/etc"), "--out"),
    ("out-symlink-usr-local", _out_symlink("/usr/local"), "--out"),
    ("out-empty", out("--out", ""), "--out"),
    ("out-is-a-file", _out_file, "--out"),
    ("out-under-a-file", _out_under_file, "--out"),
    ("out-name-too-long", out("--out", "out/" + "x" * 300), "--out"),
    ("out-path-too-long", out("--out", "/".join(["d" * 200] * 25)), "--out"),
    ("out-too-deep", out("--out", "out/a/b/c/d/run"), "--out"),
    ("out-particles-is-a-directory", _out_output_is_dir("particles.csv"), "--out"),
    ("out-summary-is-a-directory", _out_output_is_dir("summary.json"), "--out"),
    ("out-locked-by-another-run", _out_locked, "--out"),
    ("case-etc-passwd", case("/etc/passwd"), "case"),
    ("case-dev-zero", case("/dev/zero"), "case"),
    ("case-symlink-dev-zero", _case_link("/dev/zero"), "case"),
    ("case-symlink-proc-environ", _case_link("/proc/self/environ"), "case"),
    ("case-fifo", _case_fifo, "case"),
    ("case-directory", _case_dir, "case"),
    ("case-symlink-loop", _case_loop, "case"),
    ("case-missing", case("nowhere.yaml"), "case"),
    ("case-too-big", _case_big, "case"),
    ("case-txt-name-linked-to-yaml", _case_named_txt, "case"),
]


@pytest.mark.parametrize("name,make,key", PATHS, ids=[p[0] for p in PATHS])
def test_bad_path(name, make, key, project, capsys):
    case_path, rest = make(project)
    before = tree(project)
    try:
        rc, out_, err = run_main(["run", case_path, *rest, "--no-progress"], capsys)
    finally:
        while _HELD:
            os.close(_HELD.pop())
    written = [_outside(project), Path("/etc/dustysph-test"), Path("/usr/local/dustysph-test"),
               Path("/var/lib/dustysph-test")]  # and, by the tree, nothing in the project
    assert_refused(rc, out_, err, key, written, before, project)


# Any directory the user can write to is allowed (issue 12, item 5); all but the last were refused before.
ALLOWED_OUT = [
    ("dotdot", lambda proj: "../outside/run"),
    ("dotdot-hidden", lambda proj: "sub/../../outside/run"),
    ("absolute-outside", lambda proj: str(_outside(proj) / "run")),
    ("home-tilde", lambda proj: "~/dustysph-out"),
    ("symlink-outside", lambda proj: ((proj / "link").symlink_to(_outside(proj)), "link/run")[1]),
    ("the-working-directory", lambda proj: "."),
    ("absolute-outside-with-the-old-flag", lambda proj: str(_outside(proj) / "old")),
]


@pytest.mark.parametrize("name,where", ALLOWED_OUT, ids=[a[0] for a in ALLOWED_OUT])
def test_out_may_be_any_writable_directory(name, where, project, capsys, monkeypatch):
    home, outside = project.parent / "home", _outside(project)
    home.mkdir()
    outside.mkdir()
    monkeypatch.setenv("HOME", str(home))
    target = where(project)
    flags = ["--allow-outside-project"] if name.endswith("old-flag") else []
    rc, _, err = run_main(["run", "base.yaml", "--out", target, "--no-progress", *flags], capsys)
    assert rc == 0, err
    final = (project / Path(target).expanduser()).resolve()
    assert runner.finished(final)
    assert err.rstrip().endswith(str(final))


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
    # issue 10: the estimated computing time is a limit too
    ("flag-seconds", {}, ["--max-seconds", "1", "--set", "time.steps=100000", "--set", "output.every=100000"],
     "time.steps"),
    ("env-seconds", {"DUSTYSPH_MAX_SECONDS": "1"}, ["--set", "time.steps=100000", "--set", "output.every=100000"],
     "time.steps"),
    ("env-seconds-not-a-number", {"DUSTYSPH_MAX_SECONDS": "soon"}, [], "DUSTYSPH_MAX_SECONDS"),
]


@pytest.mark.parametrize("name,env,flags,key", LIMITS, ids=[x[0] for x in LIMITS])
def test_limits_refuse(name, env, flags, key, project, capsys, monkeypatch):
    for var, value in env.items():
        monkeypatch.setenv(var, value)
    before = tree(project)
    rc, out, err = run_main(["run", "base.yaml", "--out", "out/x", "--no-progress", *flags], capsys)
    assert_refused(rc, out, err, key, [project / "out"], before, project)
    if name.startswith(("flag-p", "flag-s", "flag-r", "env-p", "env-s", "env-r", "flag-beats")) \
            and not name.endswith("not-a-number"):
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
