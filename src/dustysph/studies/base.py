"""Shared plumbing of the studies: in-process runs, and (from ``dustysph.records``) what they read and
write, each recorded for the chain of digests.

The runs: :func:`load` a case with overrides, :func:`run` it in memory.  The rest
(:func:`write_metrics`, :func:`read_json`, :func:`seal`, ...) is ``dustysph.records``, re-exported
here for the studies.
"""

from __future__ import annotations

import json
from pathlib import Path

import yaml

from ..config import apply_override, plain_copy, read_case_file, validate
from ..records import (UNMEASURED, declare, paper, read_bytes, read_json, read_particles,  # noqa: F401 (re-exported)
                       read_summary, seal, study_main, unmeasured, write_bytes, write_csv, write_json,
                       write_metrics)


_DOCUMENTS: dict[tuple, dict] = {}  # (name, resolved path, mtime, size) -> the parsed case file


def load(case_path, overrides: dict | None = None):
    """A validated case with ``--set``-style overrides given as a dict.

    The file is read and parsed once per process while it is unchanged (the strict YAML reader is
    the slow part: a study that loads one case a few hundred times spent most of its time there)."""
    try:
        st = Path(case_path).stat()
        key = (str(case_path), str(Path(case_path).resolve()), st.st_mtime_ns, st.st_size)
    except OSError:  # read_case_file says what is wrong with it
        key = None
    if key is None or key not in _DOCUMENTS:
        doc = read_case_file(case_path)
        if key is None:
            return _validated(doc, case_path, overrides)
        _DOCUMENTS[key] = doc
    return _validated(plain_copy(_DOCUMENTS[key]), case_path, overrides)


def _validated(doc: dict, case_path, overrides: dict | None):
    for key, value in (overrides or {}).items():
        apply_override(doc, f"{key}={'' if value is None else value}")  # None: back to the default
    return validate(doc, source=str(case_path))


def run(case_path, overrides: dict | None = None):
    """Run a case in memory: (case, setup, result)."""
    from ..runner import simulate  # the solver, imported where a run is made: merging and drawing need none of it

    case = load(case_path, overrides)
    setup, result = simulate(case, progress=False)
    return case, setup, result


# ---------------------------------------------------------------- figures
#
# Figures are drawn by the plotting modules (dustysph.plots) from what the studies wrote; a study's
# measurement imports none of them (its rules list the code it imports: restyling a figure, or the
# maths its labels are set in, reruns no measurement).

TEXT_WIDTH = 6.5      # inches: a full-width figure (dustysph.plots.style)
WIDE = (TEXT_WIDTH, 2.7)
SINGLE = (4.6, 3.0)


def out_path(p) -> Path:
    p = Path(p)
    p.parent.mkdir(parents=True, exist_ok=True)
    return p


# ---------------------------------------------------------------- configuration

def load_config(value: str) -> dict:
    """A study's configuration: JSON text as the workflow passes it (``--config '{...}'``, from
    Snakemake's config), or the path of a YAML file (for a study run by hand)."""
    if value.lstrip().startswith("{"):
        return json.loads(value)
    return yaml.safe_load(Path(value).read_text(encoding="utf-8"))


