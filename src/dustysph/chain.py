"""The chain of evidence from the solver's source to the verdicts: digests, and their check.

Every link records the SHA-256 of what it rests on, and :func:`verify` checks
every recorded digest against the files as they are now:

* a run's ``summary.json`` records ``source_sha256`` (:func:`source_digest`,
  the solver's source) and ``particles_sha256`` (its ``particles.csv``);
* each study writes a sidecar ``results/digests/<study>.json``
  (:func:`write_sidecar`) with the digests of the run outputs it read, of the
  files it wrote (metrics, tables, figures) and of the solver source;
* the claims, provenance and report steps call :func:`verify` first, which
  fails with one line naming the file when a metrics file was hand-edited, a
  ``particles.csv`` was truncated, a run output changed after a study read it,
  a figure is truncated or ill-formed (even as its step wrote it), or a result
  was made with another solver source (a stale result); ``snakemake --report``
  runs it first, so it never embeds such a file.

The Snakefile makes the same solver source (:func:`solver_sources`) an input
of every rule that runs the solver, so an edit of the solver replans the runs,
the studies, the claims and the report; :func:`verify` catches whatever a
rerun did not (a hand edit, ``--touch``, a copied results directory).

CLI::

    python -m dustysph.chain verify results     # one 'error:' line and exit 2 on a broken link
        [--measurements | --before-report]      # only what the claims / the report rest on
    python -m dustysph.chain sources            # the solver source files, one per line
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import json
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent
# Not the solver: the studies (each study rule lists its own module), the verdict and report
# machinery, the schema documentation, the benchmark (the performance study's code lists bench.py) and the
# Snakefile's helpers.
NOT_SOLVER = ("studies", "claims.py", "chain.py", "docs.py", "bench.py", "workflow.py", "paths.py")
DIGESTS = "digests"  # results/digests/<study>.json
# Snakemake does not regenerate a file whose dependants look up to date, so say how to force it.
REGENERATE = "regenerate it with `snakemake --cores 2 --force {path}`, then rerun the workflow"


class ChainError(ValueError):
    """A link of the chain that does not match (one line, naming the file)."""


def solver_sources(package: Path = PACKAGE) -> list[Path]:
    """The solver's source files: every ``.py`` of the package except :data:`NOT_SOLVER`, sorted."""
    files = []
    for p in sorted(package.rglob("*.py")):
        rel = p.relative_to(package)
        if "__pycache__" in rel.parts or rel.parts[0] in NOT_SOLVER:
            continue
        files.append(p)
    return files


def sha256_bytes(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def sha256_file(path: str | Path) -> str:
    return sha256_bytes(Path(path).read_bytes())


@functools.lru_cache(maxsize=None)
def source_digest(package: Path = PACKAGE) -> str:
    """SHA-256 over the solver's source files (relative path and content of each, in order)."""
    h = hashlib.sha256()
    for p in solver_sources(package):
        h.update(p.relative_to(package).as_posix().encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()


# ---------------------------------------------------------------- sidecars

def code_digests(files) -> dict[str, str]:
    """{repository-relative file: SHA-256} of the code a step ran."""
    from .paths import ROOT

    return {f: sha256_file(ROOT / f) for f in sorted(files)}


def write_sidecar(results: Path, name: str, inputs: dict[str, str], outputs: dict[str, str],
                  code: list[str] | None = None, sources: dict[str, str] | None = None) -> Path:
    """Write ``results/digests/<name>.json``: the digests a step read and wrote, and of the code it ran.

    ``inputs`` and ``outputs`` map paths relative to ``results`` to SHA-256 digests; ``code`` lists the
    repository-relative source files the step ran (``dustysph.codebase``; without it, the whole solver
    source is recorded as one digest); ``sources`` maps the other project files it read (case files,
    declarations, the paper's data) to their digests.
    """
    from .io import atomic_write_text, git_commit

    doc = {"study": name, "git_commit": git_commit(),
           "inputs": dict(sorted(inputs.items())), "outputs": dict(sorted(outputs.items()))}
    if code is None:
        doc["source_sha256"] = source_digest()
    else:
        doc["code"] = code_digests(code)
    if sources is not None:
        doc["sources"] = dict(sorted(sources.items()))
    path = Path(results) / DIGESTS / f"{name}.json"
    atomic_write_text(path, json.dumps(doc, indent=1, sort_keys=True) + "\n")
    return path


def _load(path: Path) -> dict:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ChainError(f"{path}: unreadable ({e})") from None
    if not isinstance(data, dict):
        raise ChainError(f"{path}: must hold one JSON object")
    return data


def check_run(run_dir: Path, source: str | None = None) -> dict:
    """A finished run: its summary, whose ``particles_sha256`` is that of its ``particles.csv``."""
    summary_path = run_dir / "summary.json"
    summ = _load(summary_path)
    particles = run_dir / "particles.csv"
    try:
        digest = sha256_file(particles)
    except OSError:
        raise ChainError(f"{particles}: missing; {REGENERATE.format(path=particles)}") from None
    if summ.get("particles_sha256") != digest:
        raise ChainError(f"{particles}: does not match the particles_sha256 of its summary.json "
                         f"(truncated or edited); {REGENERATE.format(path=particles)}")
    if source is not None and summ.get("source_sha256") != source:
        raise ChainError(f"{summary_path}: made with solver source {_short(summ.get('source_sha256'))}, "
                         f"the solver is now {_short(source)}: a stale result; rerun the workflow")
    return summ


def _check_code(sidecar: Path, code) -> None:
    """Every source file a step ran must be as it is now: else its result is stale."""
    from .paths import ROOT

    if not isinstance(code, dict):
        raise ChainError(f"{sidecar}: 'code' must map source files to digests")
    for rel, digest in code.items():
        try:
            now = sha256_file(ROOT / rel)
        except OSError:
            now = None
        if now != digest:
            raise ChainError(f"{sidecar}: made with another {rel} ({'missing now' if now is None else 'edited since'}): "
                             "a stale result; rerun the workflow")


def _check_report_digest(results: Path, doc: dict) -> None:
    """The digest the report prints is that of the inputs its sidecar lists (which verify checked)."""
    import hashlib

    text = "".join(f"{k}\0{v}\0" for d in (doc.get("inputs", {}), doc.get("sources", {})) for k, v in sorted(d.items()))
    printed = "sha256:" + hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]
    for rel in doc.get("outputs", {}):
        path = results / rel
        if path.suffix == ".html" and printed not in path.read_text(encoding="utf-8", errors="replace"):
            raise ChainError(f"{path}: does not print the digest of its inputs ({printed}); "
                             f"{REGENERATE.format(path=path)}")


PNG_END = b"\x00\x00\x00\x00IEND\xaeB`\x82"  # a PNG's last chunk


def figure_problem(data: bytes, suffix: str) -> str:
    """Why a figure file is not whole ('' if it is): an SVG must parse as XML with an <svg> root (a
    truncated one leaves its elements open), a PNG end with its IEND chunk."""
    if suffix == ".png":
        return "" if data.endswith(PNG_END) else "a PNG without its end chunk (truncated?)"
    import xml.etree.ElementTree as ET

    try:
        root = ET.fromstring(data)
    except ET.ParseError as e:
        return f"not a well-formed SVG ({e}): truncated?"
    if root.tag.rsplit("}", 1)[-1] != "svg":
        return f"its root element is <{root.tag}>, not <svg>"
    return ""


def _check_figures(results: Path, sidecar: Path, outputs) -> None:
    """Every figure a step wrote is a whole file (its digest proves only that it is what the step wrote)."""
    for rel in outputs:
        path = results / rel
        if path.suffix in (".svg", ".png"):
            problem = figure_problem(path.read_bytes(), path.suffix)
            if problem:
                raise ChainError(f"{path}: {problem} (written by the step of {sidecar}); "
                                 f"{REGENERATE.format(path=path)}")


def _short(digest) -> str:
    return f"sha256:{digest[:12]}" if isinstance(digest, str) else "none recorded"




# The last steps, each sealed like a study: the verdicts (results/claims.csv) and the built report.
CLAIMS_STEP, REPORT_STEP = "claims", "report"


def expected_steps(config: dict | None = None, figures: bool = True, claims: bool = False,
                   report: bool = False) -> list[str]:
    """The sidecar names the workflow's steps write: for every declared study (``workflow/studies``)
    ``study_<name>``, its robustness steps, and ``figures_<name>`` when it has figures (with ``figures``:
    the claims rest on the measurements alone); then the claims step and the report's (``claims``,
    ``report``)."""
    from .studies import declaration

    steps = [CLAIMS_STEP] * claims + [REPORT_STEP] * report
    for name, decl in declaration.declarations(config=config).items():
        steps.append(f"study_{name}")
        if decl["figures"] and figures:
            steps.append(f"figures_{name}")
        if "robustness" in decl:
            steps += [f"robustness_{name}"] + [declaration.job_step(name, job) for job in declaration.jobs(decl) or []]
    return sorted(steps)


def verify(results: str | Path, source: str | None = None, steps=None) -> dict:
    """Check every link under ``results``; return {'runs': {...}, 'studies': {...}} as recorded.

    The sidecars checked are those of the workflow's steps (``steps``, default :func:`expected_steps`):
    each must be there, and what it recorded reading and writing must be as it is now; a sidecar of a
    step the workflow no longer has is not part of the results, but every metrics file must have been
    written by one of its steps, and every figure one wrote must be a whole SVG or PNG
    (:func:`figure_problem`).  The runs checked are those a step recorded reading.

    ``source`` is the solver source digest that a sidecar without its own code digests must have been
    made with (default: :func:`source_digest` of the installed package).  Raises :class:`ChainError` at
    the first link that does not match.
    """
    results = Path(results)
    source = source_digest() if source is None else source
    runs, studies, covered = {}, {}, set()
    steps = expected_steps() if steps is None else list(steps)
    for step in sorted(steps):
        sidecar = results / DIGESTS / f"{step}.json"
        if not sidecar.is_file():
            raise ChainError(f"{sidecar}: missing (the step {step} has not run); rerun the workflow")
        doc = _load(sidecar)
        if "code" in doc:
            _check_code(sidecar, doc["code"])
        if "sources" in doc:
            _check_code(sidecar, doc["sources"])
        elif doc.get("source_sha256") != source:
            raise ChainError(f"{sidecar}: study made with solver source {_short(doc.get('source_sha256'))}, "
                             f"the solver is now {_short(source)}: a stale result; rerun the workflow")
        for rel in doc.get("inputs", {}):
            parts = Path(rel).parts
            if len(parts) == 4 and parts[0] == "runs" and f"{parts[1]}/{parts[2]}" not in runs:
                runs[f"{parts[1]}/{parts[2]}"] = check_run(results / parts[0] / parts[1] / parts[2], source)
        for kind, verb in (("inputs", "changed since the study read it"),
                           ("outputs", "differs from what the study wrote (hand-edited?)")):
            for rel, digest in doc.get(kind, {}).items():
                path = results / rel
                try:
                    now = sha256_file(path)
                except OSError:
                    raise ChainError(f"{path}: missing, recorded in {sidecar}; rerun the workflow") from None
                if now != digest:
                    raise ChainError(f"{path}: {verb} (recorded in {sidecar}); {REGENERATE.format(path=path)}")
        _check_figures(results, sidecar, doc.get("outputs", {}))
        covered |= set(doc.get("outputs", {}))
        studies[sidecar.stem] = doc
        if step == REPORT_STEP:
            _check_report_digest(results, doc)
    for metrics in sorted(results.glob("metrics/*.json")):
        rel = metrics.relative_to(results).as_posix()
        if rel not in covered:
            raise ChainError(f"{metrics}: no step of the workflow recorded writing it (a left-over of another "
                             f"version? no entry in {results / DIGESTS}); delete it or rerun the workflow")
    return {"runs": runs, "studies": studies}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m dustysph.chain", description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    v = sub.add_parser("verify", help="check every digest under a results directory")
    v.add_argument("results", type=Path)
    v.add_argument("--measurements", action="store_true",
                   help="only the measurement steps (what the claims rest on), not the figures")
    v.add_argument("--before-report", action="store_true",
                   help="every step the report rests on: the measurements, the figures and the claims")
    sub.add_parser("sources", help="list the solver source files")
    a = p.parse_args(argv)
    if a.command == "sources":
        print("\n".join(str(s) for s in solver_sources()))
        return 0
    try:
        if a.measurements:
            steps = expected_steps(figures=False)
        elif a.before_report:
            steps = expected_steps(claims=True)
        else:
            steps = expected_steps(claims=True, report=(a.results / DIGESTS / f"{REPORT_STEP}.json").exists())
        found = verify(a.results, steps=steps)
    except ChainError as e:
        print("error: " + " ".join(str(e).split()), file=sys.stderr)
        return 2
    print(f"chain verified: {len(found['studies'])} steps, {len(found['runs'])} run folders read")
    return 0


if __name__ == "__main__":
    sys.exit(main())
