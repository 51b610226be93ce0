"""Study declarations: what a study runs, measures, varies, writes and shows (``workflow/studies/<name>.yaml``).

Every study of the suite is one declaration, served by one engine (``dustysph.studies.engine``) and by
rules the Snakefile generates from it (``workflow/rules/studies.smk``).  A declaration says:

``description``, ``order``
    what the study is, and where its report sections go among the others;
``measure``
    the module that measures (default ``dustysph.studies.scene``, the generic study of a scene): its
    ``measure(study)`` takes the study's runs (``study.runs``) and returns the declared metrics, its
    ``metric_names(decl)`` the names it writes;
``plots``
    the module that draws its figures from the metrics and tables it wrote (default: none; plots live
    apart from measurements, so restyling a figure reruns no run);
``case``, ``runs``, ``grids``, ``large_runs``
    the runs: each a label and the ``--set`` overrides of a case file.  ``runs`` lists them by label;
    a grid is the product of named axes, each axis setting one key (``key:``, its values a list or a
    mapping label -> value, ``null`` for the case's own value, or ``{config: name}`` for a list of the
    study's config) or several (``values:`` a mapping label -> overrides); the label of a grid run is its
    template (``label: "K{K}_{scheme}"``) filled with the axes' labels.  Under ``--config
    'studies={large: true}'`` each ``large_runs`` entry replaces the run of the same label, and the
    runs of ``large_added_runs`` (a finer level of a series, for a measurement that takes every level
    it is given) are added, with the glasses of ``large_glasses`` they start on;
``glasses``
    relaxed particle sets (``dustysph.glass``) its runs start on: name -> the ``--set`` overrides of
    ``case`` that say which (``layout.kind: glass``, n, h/dx, seed); each is made once, by a rule of its
    own, into ``results/glass/<study>/<name>.glass`` (``paths.glass_file``), and a run names it as its
    ``layout.glass_file``;
``cases``
    case files the measurement reads besides the runs' (their scenes are part of the study's code);
``files``
    other files it reads that are neither cases nor results (the claims an economy check takes its
    tolerance from): inputs of its rules, so that an edit to one replans it;
``inputs``
    the studies whose metrics it reads (a study derived from others);
``paper``
    the topics of the paper's reported numbers it (or its figures) reads (``data/paper_<topic>.yaml``);
``config``, ``config_schema``
    the study's parameters, overridden by ``--config '<name>={...}'`` (merged key by key), and the JSON
    schema they are validated against;
``metrics``, ``table``, ``figures``
    for the scene study: the scene's figures of merit to keep per run, the columns of its table, and its
    figures (runs and series, or ``snapshot: {run, time, field}``: a picture of one run's particles);
    ``tables`` and ``figures`` name what another module writes;
``resources``
    what its jobs ask for: ``mem_mb``, ``runtime``; ``exclusive`` for a study whose timings are
    published (it runs alone, with every core); ``threads_env``, the environment its measure and vary
    steps run in (``{OMP_NUM_THREADS: 1}``; ``threads`` for the job's thread count), for a study whose
    timings depend on the threads the libraries start;
``robustness``
    the variations its measurement is rerun under (``dustysph.studies.variations``);
``report``
    its report sections.

:func:`load` validates one file (one-line ``ValueError`` naming the key) and expands its runs;
:func:`declarations` reads them all.
"""

from __future__ import annotations

import fnmatch
import itertools
import string
from pathlib import Path

import jsonschema

from .. import paths

SCENE_STUDY = "dustysph.studies.scene"

_NAME = {"type": "string", "pattern": r"^[a-z0-9]+(?:_[a-z0-9]+)*$"}
_LABEL = {"type": "string", "pattern": r"^[A-Za-z0-9]+(?:_[A-Za-z0-9]+)*$"}  # a run's, an axis's or a value's
_MODULE = {"type": "string", "pattern": r"^dustysph\.(?:studies|plots)\.[a-z0-9_]+$"}
_VALUE = {"type": ["number", "string", "boolean", "null", "array"]}
_SETS = {"type": "object", "additionalProperties": _VALUE}
_VARY = {"oneOf": [  # a value, a change of the run's resolved value, or a value even where the run sets the key
    _VALUE,
    {"type": "object", "additionalProperties": False, "minProperties": 1, "maxProperties": 1,
     "properties": {"scale": {"type": "number", "exclusiveMinimum": 0}, "add": {"type": "number"},
                    "at_least": {"type": "number"}, "replace": _VALUE}},
]}
_AXIS = {
    "type": "object", "additionalProperties": False,
    "properties": {
        "key": {"type": "string", "minLength": 1},
        "values": {"anyOf": [  # {config: name} is also a mapping of one label: read as the config's list
            {"type": "array", "minItems": 1, "items": _VALUE},
            {"type": "object", "minProperties": 1, "propertyNames": _LABEL,
             "not": {"required": ["config"], "maxProperties": 1}},  # {config: name} is the next form
            {"type": "object", "additionalProperties": False, "required": ["config"],
             "properties": {"config": {"type": "string"}}},
        ]},
    },
    "required": ["values"],
}
_GRID = {
    "type": "object", "additionalProperties": False, "required": ["label", "axes"],
    "properties": {
        "label": {"type": "string", "minLength": 1},
        "set": _SETS,
        "axes": {"type": "object", "minProperties": 1, "propertyNames": _LABEL, "additionalProperties": _AXIS},
    },
}
ROBUSTNESS_SCHEMA = {  # see dustysph.studies.variations
    "type": "object",
    "additionalProperties": False,
    "required": ["variations"],
    "properties": {
        "variations": {"oneOf": [
            {"type": "object", "minProperties": 1, "propertyNames": _NAME,
             "additionalProperties": {"type": "object", "minProperties": 1, "additionalProperties": _VARY}},
            {"type": "array", "minItems": 1, "uniqueItems": True, "items": _NAME},
        ]},
        "labels": {"type": "object", "propertyNames": _NAME, "additionalProperties": {"type": "string", "minLength": 1}},
        "runs": {"type": "object", "propertyNames": _NAME,
                 "additionalProperties": {"type": "array", "items": {"type": "string", "pattern": r"^[A-Za-z0-9_*?]+$"}}},
        "large_only": {"type": "array", "items": _NAME, "uniqueItems": True},
        "references": {"type": "array", "items": {"type": "string", "pattern": r"^[A-Za-z0-9_*?]+$"},
                       "description": "the runs (labels or patterns) whose exact references the variations recompute (a scene's REFERENCES, such as the frozen exact solution: dearer than the run); the others' are unmeasured. Default: every run's"},
        "split": {"oneOf": [{"type": "boolean"}, {"type": "integer", "minimum": 2}],
                  "description": "one job per variation, then one joining them (true, the default); k variations a job, in the declared order, then one joining them (an integer k >= 2); or one job that reruns all and joins them (false: cheap studies)"},
        "priority": {"type": "integer", "description": "Snakemake priority of its jobs (long chains first)"},
    },
}
SCHEMA = {
    "type": "object",
    "additionalProperties": False,
    "required": ["description"],
    "properties": {
        "description": {"type": "string", "minLength": 1},
        "order": {"type": "integer", "description": "where its report sections go among the others (then by name)"},
        "measure": _MODULE,
        "plots": _MODULE,
        "case": {"type": "string"},
        "cases": {"type": "array", "items": {"type": "string"}, "uniqueItems": True},
        "files": {"type": "array", "items": {"type": "string"}, "uniqueItems": True},
        "inputs": {"type": "array", "items": _NAME, "uniqueItems": True},
        "paper": {"type": "array", "items": {"enum": ["drag", "waves", "sedimentation"]}, "uniqueItems": True,
                  "description": "the paper's reported numbers it reads (src/dustysph/data/paper_<topic>.yaml)"},
        "runs": {"type": "object", "additionalProperties": _SETS, "propertyNames": _LABEL},
        "grids": {"type": "object", "propertyNames": _NAME, "additionalProperties": _GRID},
        "large_runs": {"type": "object", "additionalProperties": _SETS, "propertyNames": _LABEL},
        "large_added_runs": {"type": "object", "additionalProperties": _SETS, "propertyNames": _LABEL,
                             "description": "runs only a large build makes (a finer level), beside the others"},
        "large_glasses": {"type": "object", "additionalProperties": _SETS, "propertyNames": _LABEL,
                          "description": "glasses only a large build relaxes (for large_added_runs)"},
        "glasses": {"type": "object", "additionalProperties": _SETS, "propertyNames": _LABEL,
                    "description": "relaxed particle sets its runs start on, each made once by a rule of its own"},
        "metrics": {"type": "array", "items": _NAME, "minItems": 1},
        "table": {"type": "array", "items": {"type": "string"}, "minItems": 1},
        "tables": {"type": "array", "items": _LABEL, "uniqueItems": True},  # file stems: two_streams_K
        "figures": {"type": "object", "propertyNames": _LABEL, "additionalProperties": {
            "type": "object", "additionalProperties": False,
            "properties": {"runs": {"type": "array", "items": _NAME, "minItems": 1},
                           "series": {"type": "array", "items": _NAME, "minItems": 1},
                           "once": {"type": "array", "items": _NAME},
                           "labels": {"type": "object", "additionalProperties": {"type": "string"}},
                           "x": _NAME, "xlabel": {"type": "string"}, "ylabel": {"type": "string"},
                           "yscale": {"enum": ["linear", "log"]}, "title": {"type": "string"},
                           # a picture of the particles instead of series: one run's frame nearest `time`,
                           # coloured by `field` (a 3D run: a slice through the middle; plots.particles)
                           "snapshot": {"type": "object", "additionalProperties": False,
                                        "required": ["run", "time", "field"],
                                        "properties": {"run": _NAME, "time": {"type": "number", "minimum": 0},
                                                       "field": {"enum": ["speed", "vx", "vy", "vz", "rhohat",
                                                                          "theta"]},
                                                       # coloured by the difference from the phase's mean
                                                       "deviation": {"type": "boolean"}}}}}},
        "config": {"type": "object"},
        "config_schema": {"type": "object"},
        "priority": {"type": "integer", "description": "Snakemake priority of the study's job (long chains first)"},
        "resources": {"type": "object", "additionalProperties": False,
                      "properties": {"mem_mb": {"type": "integer", "minimum": 1},
                                     "runtime": {"type": "integer", "minimum": 1},
                                     "exclusive": {"type": "boolean", "description": "run alone (its timings are published)"},
                                     "threads_env": {
                                         "type": "object", "propertyNames": {"pattern": "^[A-Z][A-Z0-9_]*$"},
                                         "additionalProperties": {"oneOf": [{"type": "integer", "minimum": 1},
                                                                            {"const": "threads"}]},
                                         "description": "environment of its measure and vary steps: a thread "
                                                        "count, or 'threads' (the job's)"}}},
        "report": {"type": "array", "items": {"type": "object", "required": ["id", "title"]}},
        "robustness": ROBUSTNESS_SCHEMA,
    },
}


def value_text(value) -> str:
    """A value as text with every digit kept (the shortest text that reads back as the same float):
    10.0 -> 10, 1234.5678 -> 1234.5678, 100.00001 -> 100.00001, 1e-05 -> 1e-05, True -> true."""
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float):
        return repr(int(value)) if value.is_integer() and abs(value) < 1e16 else repr(value)
    return str(value)


def slug(value) -> str:
    """A value as a label shows it, every digit kept: 0.01 -> 0p01, -1 -> m1, 1e+16 -> 1e16, 10.0 -> 10,
    100.00001 -> 100p00001, True -> true (two values never share a label)."""
    return value_text(value).replace("+", "").replace(".", "p").replace("-", "m")


def _axis_values(path, grid: str, axis: str, spec: dict, config: dict) -> dict[str, dict]:
    """{label: overrides} of one grid axis."""
    values = spec["values"]
    key = spec.get("key")
    if isinstance(values, dict) and set(values) == {"config"} and isinstance(values["config"], str):
        name = values["config"]
        if name not in config or not isinstance(config[name], list) or not config[name]:
            raise ValueError(f"{path}: grids.{grid}.axes.{axis}: config '{name}' is not a non-empty list")
        values = config[name]
    if isinstance(values, list):
        if key is None:
            raise ValueError(f"{path}: grids.{grid}.axes.{axis}: a list of values needs a 'key'")
        labelled = {slug(v): v for v in values}
        if len(labelled) != len(values):
            raise ValueError(f"{path}: grids.{grid}.axes.{axis}: two values share the label of one")
        return {label: ({} if v is None else {key: v}) for label, v in labelled.items()}
    if key is not None:
        return {label: ({} if v is None else {key: v}) for label, v in values.items()}
    for label, over in values.items():
        if not isinstance(over, dict):
            raise ValueError(f"{path}: grids.{grid}.axes.{axis}.values.{label}: without a 'key', each value "
                             "is a mapping of overrides")
    return {label: dict(over) for label, over in values.items()}


def expand_grid(path, name: str, grid: dict, config: dict) -> dict[str, dict]:
    """The runs of one grid: {label: overrides}, in the order of the product of its axes."""
    axes = {axis: _axis_values(path, name, axis, spec, config) for axis, spec in grid["axes"].items()}
    fields = {f for _, f, _, _ in string.Formatter().parse(grid["label"]) if f}
    if fields != set(axes):
        raise ValueError(f"{path}: grids.{name}.label: its fields {sorted(fields)} must be its axes {sorted(axes)}")
    out = {}
    for combo in itertools.product(*(axes[a].items() for a in axes)):
        labels = {a: lab for a, (lab, _) in zip(axes, combo)}
        over = dict(grid.get("set", {}))
        for _, o in combo:
            over.update(o)
        out[grid["label"].format(**labels)] = over
    return out


def merge(base: dict, over: dict) -> dict:
    """``over`` merged into a copy of ``base`` key by key (mappings recursively; anything else replaced)."""
    from ..config import plain_copy

    out = plain_copy(base)
    for k, v in over.items():
        out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else plain_copy(v)
    return out


def _error(path, errors) -> ValueError:
    e = errors[0]
    where = ".".join(map(str, e.absolute_path)) or "(top level)"
    return ValueError(f"{path}: {where}: {e.message}")


_PARSED: dict[tuple, dict] = {}


def _parsed(path: Path) -> dict:
    """A declaration file parsed and checked against :data:`SCHEMA`, once per process while unchanged."""
    from ..case import CaseError
    from ..config import parse_yaml, plain_copy

    try:
        st = path.stat()
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise ValueError(f"{path}: {e.strerror or e}") from None
    key = (str(path.resolve()), st.st_mtime_ns, st.st_size)
    if key not in _PARSED:
        try:
            doc = parse_yaml(text, what=str(path))
        except CaseError as e:
            raise ValueError(f"{path}: {e}") from None
        errors = sorted(jsonschema.Draft202012Validator(SCHEMA).iter_errors(doc),
                        key=lambda e: list(map(str, e.absolute_path)))
        if errors:
            raise _error(path, errors)
        _PARSED[key] = doc
    return plain_copy(_PARSED[key])


def _config_error(name: str, errors) -> ValueError:
    """The most specific error of a study's config (the deepest key: ``K[0]`` is not a number, rather
    than ``K`` lacks 10), a failed ``contains: {const: x}`` said as 'must contain x'."""
    e = min(errors, key=lambda x: (-len(x.absolute_path), list(map(str, x.absolute_path))))
    where = name + "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in e.absolute_path)
    message = e.message
    if e.validator == "contains" and isinstance(e.validator_value, dict) and "const" in e.validator_value:
        message = f"{e.instance!r} must contain {e.validator_value['const']!r}"  # the values the claims need
    return ValueError(f"config {where}: {message}")


def load(path, large: bool = False, config: dict | None = None) -> dict:
    """One study declaration, validated, with its runs expanded and its config merged with ``config``
    (the workflow's ``--config '<name>={...}'``); a problem is a one-line ValueError naming the key.

    ``large``: the runs of ``large_runs`` (larger resolutions) replace the runs of the same label, so
    every metric keeps its name; those of ``large_added_runs`` are added (with ``large_glasses``).
    """
    path = Path(path)
    doc = _parsed(path)
    name = path.stem
    cfg = merge(doc.get("config", {}), config or {})
    if "config_schema" in doc:
        errors = list(jsonschema.Draft202012Validator(doc["config_schema"]).iter_errors(cfg))
        if errors:
            raise _config_error(name, errors)
    elif config:
        unknown = sorted(set(config) - set(doc.get("config", {})))
        if unknown:
            raise ValueError(f"config {name}.{unknown[0]}: not a parameter of the study "
                             f"(its parameters: {', '.join(sorted(doc.get('config', {}))) or 'none'})")
    runs = dict(doc.get("runs", {}))
    for grid_name, grid in doc.get("grids", {}).items():
        for label, over in expand_grid(path, grid_name, grid, cfg).items():
            if label in runs:
                raise ValueError(f"{path}: grids.{grid_name}: run '{label}' is declared twice")
            runs[label] = over
    if (runs or "grids" in doc) and "case" not in doc:
        raise ValueError(f"{path}: runs need a 'case'")
    extra = sorted(set(doc.get("large_runs", {})) - set(runs))
    if extra:
        raise ValueError(f"{path}: large_runs: '{extra[0]}' replaces no run of the same label")
    again = sorted(set(doc.get("large_added_runs", {})) & set(runs))
    if again:
        raise ValueError(f"{path}: large_added_runs: '{again[0]}' is a run already (large_runs replaces one)")
    twice = sorted(set(doc.get("large_glasses", {})) & set(doc.get("glasses", {})))
    if twice:
        raise ValueError(f"{path}: large_glasses: '{twice[0]}' is a glass already")
    measure = doc.get("measure", SCENE_STUDY)
    if measure == SCENE_STUDY:
        for key in ("case", "metrics"):
            if key not in doc:
                raise ValueError(f"{path}: the scene study needs '{key}'")
        if not runs:
            raise ValueError(f"{path}: the scene study needs 'runs' or 'grids'")
    if (rob := doc.get("robustness")) is not None:
        labels = set(rob["variations"])
        for key in ("labels", "runs", "large_only"):
            unknown = sorted(set(rob.get(key, [])) - labels - ({"default"} if key == "runs" else set()))
            if unknown:
                raise ValueError(f"{path}: robustness.{key}: '{unknown[0]}' is not one of its variations")
        if isinstance(rob["variations"], list) and not doc.get("inputs"):
            raise ValueError(f"{path}: robustness.variations: a list of labels is for a study derived from "
                             "others (inputs); give the overrides of each variation")
        for variation, listed in rob.get("runs", {}).items():
            unknown = [p for p in listed if not fnmatch.filter(runs, p)]
            if unknown and (measure == SCENE_STUDY or any(c in unknown[0] for c in "*?")):
                raise ValueError(f"{path}: robustness.runs.{variation}: '{unknown[0]}' matches none of its runs")
        unknown = [p for p in rob.get("references", []) if not fnmatch.filter(runs, p)]
        if unknown:
            raise ValueError(f"{path}: robustness.references: '{unknown[0]}' matches none of its runs")
    if large:
        runs = {run: doc.get("large_runs", {}).get(run, over) for run, over in runs.items()}
        runs.update(doc.get("large_added_runs", {}))
    figures = doc.get("figures", {})
    decl = dict(doc, name=name, path=paths.rel(path), measure=measure, config=cfg, runs=runs, large=large)
    decl.setdefault("inputs", [])
    decl.setdefault("cases", [])
    decl.setdefault("paper", [])
    decl["glasses"] = dict(doc.get("glasses", {}), **(doc.get("large_glasses", {}) if large else {}))
    made = {paths.rel(paths.glass_file(name, g)) for g in decl["glasses"]}
    for run, over in runs.items():
        wanted = over.get("layout.glass_file")
        if isinstance(wanted, str) and wanted.startswith("results/") and wanted not in made:
            raise ValueError(f"{path}: runs.{run}: layout.glass_file {wanted} is none of its glasses "
                             f"({', '.join(sorted(made)) or 'none declared'})")
    decl.setdefault("files", [])
    decl["figures"] = figures
    pictures = [f for f, spec in figures.items() if "snapshot" in spec]
    for f in pictures:
        if figures[f]["snapshot"]["run"] not in runs:
            raise ValueError(f"{path}: figures.{f}.snapshot.run: '{figures[f]['snapshot']['run']}' is none of its runs")
    decl["tables"] = list(doc.get("tables", [])) + ([f"{name}_runs"] if "table" in doc else []) + \
        ([f"{name}_series"] if measure == SCENE_STUDY and len(pictures) < len(figures) else []) + \
        ([f"{name}_snapshots"] if measure == SCENE_STUDY and pictures else [])
    if figures and "plots" not in doc:
        decl["plots"] = "dustysph.plots.scene" if measure == SCENE_STUDY else None
        if decl["plots"] is None:
            raise ValueError(f"{path}: figures need a 'plots' module")
    return decl


def declarations(folder=None, large: bool = False, config: dict | None = None) -> dict[str, dict]:
    """Every study declaration of ``folder`` (``workflow/studies``), by name, in name order; ``config``
    maps a study's name to its ``--config`` overrides."""
    folder = paths.STUDY_DECLARATIONS if folder is None else Path(folder)
    config = config or {}
    out = {p.stem: load(p, large, config.get(p.stem)) for p in sorted(Path(folder).glob("*.yaml"))}
    unknown = sorted(set(config) - set(out))
    if unknown:  # e.g. a study's parameters under a name it no longer has: never ignored in silence
        raise ValueError(f"config {unknown[0]}: not a study (the studies: {', '.join(out)})")
    for name, decl in out.items():
        missing = sorted(set(decl["inputs"]) - set(out))
        if missing:
            raise ValueError(f"{decl['path']}: inputs: '{missing[0]}' is not a study")
    return out


def rerun(decl: dict, variation: str) -> list[str] | None:
    """The runs (or the module's parts) a variation reruns: ``robustness.runs`` of the variation (else
    its ``default``), each entry a label or a pattern (``*_cell_centred_*``); None: every run."""
    listed = decl["robustness"].get("runs", {})
    listed = listed.get(variation, listed.get("default"))
    if listed is None:
        return None
    out = []
    for entry in listed:
        matched = fnmatch.filter(decl["runs"], entry) if any(c in entry for c in "*?") else [entry]
        out += [m for m in matched if m not in out]
    return out


def jobs(decl: dict) -> list[tuple[str, ...]] | None:
    """The robustness jobs of a declaration, each the variations it reruns, in the declared order: one a job
    (``split: true``, the default), ``split: k`` a job (k >= 2: fewer start-ups, each a second or more);
    None for ``split: false``, one job that reruns them all and joins them (``robustness_<name>``)."""
    split = decl["robustness"].get("split", True)
    if split is False:
        return None
    per_job = 1 if split is True else int(split)
    names = list(decl["robustness"]["variations"])
    return [tuple(names[k:k + per_job]) for k in range(0, len(names), per_job)]


def job_step(name: str, variations) -> str:
    """The step (rule, log and sidecar name) of the robustness job of study ``name`` that reruns ``variations``."""
    return f"robustness_{name}_" + "__".join(variations)


def references(decl: dict, variation: str | None, run: str) -> bool:
    """Whether ``run`` computes its exact references (a scene's ``REFERENCES``): always in the study itself;
    under a variation where ``robustness.references`` lists it (or lists nothing)."""
    listed = decl.get("robustness", {}).get("references") if variation is not None else None
    return listed is None or any(fnmatch.fnmatchcase(run, p) for p in listed)


def case_files(decl: dict) -> list[str]:
    """Every case file a study reads: its runs' and its ``cases``."""
    return sorted(set(([decl["case"]] if "case" in decl else []) + list(decl["cases"])))
