"""Shared pytest set-up, the ``cli_main`` fixture (the CLI run in this interpreter) and the
``project_snakemake`` fixture (Snakemake's command line in the project, one interpreter for all).

Hypothesis runs derandomized by default, so CI draws the same examples every
time and a red run can be replayed; set HYPOTHESIS_PROFILE=explore to draw
fresh random examples when hunting for failures.
"""

import os
from pathlib import Path

import pytest
from hypothesis import settings

settings.register_profile("deterministic", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "deterministic"))


def pytest_sessionstart(session):
    """The package's bytecode, once for every interpreter the tests start (dustysph.process.compile_package)."""
    from dustysph import process

    process.compile_package()


@pytest.fixture
def cli_main(capsys):
    """Run ``dustysph`` in this interpreter: argv -> (exit status, stdout, stderr), never a traceback."""
    from dustysph import cli

    def run(argv):
        try:
            rc = cli.main(argv)
        except SystemExit as exc:  # argparse: --help, --version, usage errors
            rc = exc.code
        out, err = capsys.readouterr()
        assert "Traceback" not in err
        return rc, out, err

    return run


@pytest.fixture(scope="session")
def project_snakemake():
    """``snakemake ARGS`` in the project with its own package (``src`` first on PYTHONPATH), as
    ``subprocess.run(..., capture_output=True, text=True)`` returns it; the command lines of a
    worker all run in one interpreter, so that Snakemake starts once (tests/snakemake_session.py)."""
    from snakemake_session import Session

    root = Path(__file__).resolve().parents[1]
    session = Session(root, env={**os.environ, "PYTHONPATH": str(root / "src")})
    yield session.run
    session.close()


@pytest.fixture(autouse=True)
def _fresh_case_check(tmp_path_factory, monkeypatch):
    """In process, the workflow's case check runs every time (tests change what it reads by
    monkeypatching, which its digest of files cannot see): its record is kept in a folder that does
    not exist, so it is never written nor read; a test of the cache sets its own."""
    from dustysph import workflow

    monkeypatch.setattr(workflow, "CHECKED", str(tmp_path_factory.getbasetemp() / "no-such-folder" / "checked"))


# The files that take longest, longest first (wall seconds on two loaded cores, 2026-12: processes of
# their own, killed runs and workflows, the SLURM stand-in's polling, dry runs that validate every case).
# pytest-xdist's --dist loadfile keeps a file on one worker and, with --no-loadscope-reorder
# (pyproject.toml), hands out files in this order: the long ones start first, the many short files fill
# in behind them, and the two workers end together. With xdist's own order (most tests first) these
# files, which hold few tests, came last, and one worker ran the last of them alone: 50 s of a 250 s run
# with the other idle.
LONGEST_FIRST = ("test_hardening_atomic.py", "test_slurm_standin.py", "test_replanning.py", "test_reproducible_bytes.py",
                 "test_hardening_verdicts.py", "test_hardening_inputs.py", "test_hardening_outputs.py",
                 "test_report_build.py", "test_report_text.py")


def pytest_collection_modifyitems(config, items):
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))  # stable: the rest as collected
