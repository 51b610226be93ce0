"""An edit replans exactly what it can change (issue 19, items 3 and 4).

On a copy of the project whose every output is present and up to date (each output file created
and dated after every source file, as a finished build leaves them), one file is edited and
`snakemake -n` lists what it would run:

* an edit of a scene module plans the studies whose cases run that scene (their measurement,
  robustness and figures), the studies that read their metrics, and the claims and report after
  them, and no other study;
* an edit of a plotting module plans figure jobs and the report only: no simulation, no
  measurement, no verdict.

The studies that run a scene are read from the declarations' case files (``scene.name``), not from
the rules, so a rule that lists too little code (nothing replanned) or too much (another scene's
studies replanned) fails here.
"""

from __future__ import annotations

import csv
import io
import os
import re
import shutil
import subprocess
import time

import pytest
from snakemake_session import Session

import dustysph.scenes
from dustysph import paths
from dustysph.config import read_case_file
from dustysph.studies.declaration import case_files, declarations

ROOT = paths.ROOT
SCENES = sorted(m.__name__.rsplit(".", 1)[1] for m in dustysph.scenes.SCENES.values())  # modules with a NAME
AFTER_EVERY_STUDY = {"claims", "provenance", "report", "all"}

pytestmark = pytest.mark.skipif(shutil.which("snakemake") is None or shutil.which("git") is None
                                or not (ROOT / ".git").exists(), reason="needs snakemake and the project's git checkout")


def _snakemake(session: Session, *args) -> str:
    res = session.run("--cores", "1", *args, timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    return res.stdout


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """A copy of the project's tracked files with every output of the workflow present and newer
    than every source (what Snakemake sees after a build: 'Nothing to be done'), and Snakemake there
    with the copy's own package, its command lines in one interpreter (tests/snakemake_session.py)."""
    copy = tmp_path_factory.mktemp("project") / "p"
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True).stdout
    for name in filter(None, listed.decode().split("\0")):
        if name.startswith(("tests/", "docs/")) or not (ROOT / name).is_file():
            continue
        (copy / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, copy / name)
    session = Session(copy, env={**os.environ, "PYTHONPATH": str(copy / "src")})
    try:
        summary = _snakemake(session, "--summary")
        outputs = [row["output_file"] for row in csv.DictReader(io.StringIO(summary), delimiter="\t")]
        assert len(outputs) > 100
        now = time.time_ns()
        for p in copy.rglob("*"):
            if p.is_file():
                os.utime(p, ns=(now - 10**12, now - 10**12))
        for name in outputs:
            (copy / name).parent.mkdir(parents=True, exist_ok=True)
            (copy / name).touch()
            os.utime(copy / name, ns=(now - 10**11, now - 10**11))
        yield copy, session  # (that it plans nothing as it is, the plotting test below shows: it plans figures only)
    finally:
        session.close()


def _planned_after_editing(finished, edited: str) -> set[str]:
    """The rules `snakemake -n` plans after a comment line is appended to ``edited``; the file is put
    back as it was (its bytes and its time) afterwards, so the copy is finished again for the next edit."""
    copy, session = finished
    path = copy / edited
    text, times = path.read_bytes(), path.stat()
    try:
        with open(path, "a", encoding="utf-8") as f:
            f.write("# an edit\n")
        out = _snakemake(session, "-n")
    finally:
        path.write_bytes(text)
        os.utime(path, ns=(times.st_atime_ns, times.st_mtime_ns))
    stats = out[out.index("Job stats:"):].split("\n\n")[0] if "Job stats:" in out else ""
    return set(re.findall(r"^(\w+)\s+\d+$", stats, flags=re.M)) - {"total"}


def _studies_of_scene(scene: str) -> set[str]:
    """The studies whose cases run the scene, and those that read their metrics (``inputs``)."""
    decls = declarations()
    out = {name for name, decl in decls.items()
           if any((read_case_file(ROOT / c).get("scene") or {}).get("name") == scene for c in case_files(decl))}
    while True:
        more = {name for name, decl in decls.items() if set(decl["inputs"]) & out} - out
        if not more:
            return out
        out |= more


def _study_of(rule: str, studies) -> str | None:
    for prefix in ("study_", "figures_", "robustness_", "glass_"):
        if rule.startswith(prefix):
            rest = rule[len(prefix):]
            return max((s for s in studies if rest == s or rest.startswith(s + "_")), key=len, default=rest)
    return None


def test_an_edit_of_a_scene_module_replans_that_scenes_studies_and_no_other(finished):
    studies = set(declarations())
    plans = {scene: _planned_after_editing(finished, f"src/dustysph/scenes/{scene}.py") for scene in SCENES}
    for scene, planned in plans.items():
        expected = _studies_of_scene(scene)
        assert expected, f"no study runs the scene {scene}"
        measured = {_study_of(r, studies) for r in planned if r.startswith(("study_", "robustness_"))}
        assert measured == expected, (scene, sorted(measured ^ expected))
        assert {f"study_{s}" for s in expected} <= planned, scene
        others = {r for r in planned if _study_of(r, studies) is None}
        assert others <= AFTER_EVERY_STUDY, (scene, sorted(others))


def test_an_edit_of_a_plotting_module_replans_figures_and_the_report_only(finished):
    planned = _planned_after_editing(finished, "src/dustysph/plots/table1.py")
    assert "figures_table1" in planned
    assert all(r.startswith("figures_") or r in {"provenance", "report", "all"} for r in planned), sorted(planned)
    assert not any(r.startswith("figures_") and r != "figures_table1" for r in planned), sorted(planned)
