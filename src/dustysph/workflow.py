"""Helpers of the Snakefile (workflow/rules/*.smk): the configuration and the variants it asks for.

Kept out of the .smk files so that each of those holds rules only (snakemake --lint), and out of
the solver's source (``dustysph.chain.NOT_SOLVER``): editing them replans no simulation run (the
studies that import them list them as their code, :func:`study_code`).

* :func:`typed` reads the strings of ``--config`` as YAML scalars, so numbers are numbers;
* :func:`config_error` names the first key a config breaks the schema at, in one line;
* :func:`cases_to_check` lists (case, overrides, where) for every run the config asks for (and every
  case a declared study's config names, :func:`config_cases`), so the Snakefile validates each when it
  is parsed and a bad value fails ``snakemake -n`` with one line;
  :func:`variations_to_check` does the same for the declared studies' robustness variations;
* :func:`study_config` is the JSON a study's ``--config`` takes;
* :func:`declarations` reads the study declarations (``workflow/studies/*.yaml``): what each
  declared study runs, the files it writes, and the report sections it brings.  The rules of
  ``workflow/rules/studies.smk`` are made from them, so a new study (a new scene's) changes no rule.
* :func:`every_core` is the thread count of a rule that must run alone (the timing rules);
* :func:`study_code` is a rule's code: its module and every dustysph module it imports.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import jsonschema
import yaml

from . import paths
from .codebase import measure_code, plot_code, study_code  # noqa: F401 (the rules name them here)


# The largest --config a workflow takes: a list of more values than this, or more scalars in all, is
# refused when the Snakefile is parsed (2,002 K values took over 2 GB and 10 minutes to plan).
MAX_CONFIG_LIST = 64
MAX_CONFIG_SCALARS = 2000


class ConfigValueError(ValueError):
    """A --config value that cannot be read (one line, naming the key)."""


def typed(node, where: str = ""):
    """--config values arrive as strings ('10': Snakemake reads them with YAML's BaseLoader); read each
    string leaf as a YAML 1.2 scalar, as case files and --set values are (``config.parse_yaml``): numbers
    are numbers, '010' is refused (YAML 1.1 would read 8), '1:30' and 'on' stay text (the schema then
    refuses a word where a number belongs)."""
    from .case import CaseError
    from .config import parse_yaml

    if isinstance(node, dict):
        return {k: typed(v, f"{where}.{k}" if where else str(k)) for k, v in node.items()}
    if isinstance(node, list):
        return [typed(v, f"{where}[{i}]") for i, v in enumerate(node)]
    if isinstance(node, str) and node.strip():
        try:
            value = parse_yaml(node, what=where)
        except CaseError as e:
            raise ConfigValueError(f"config {where}: {e.problem}") from None
        return value if isinstance(value, (bool, int, float)) or value is None else node
    return node


def config_overrides(config: dict, defaults_path=None) -> dict:
    """The config keys (dotted) whose values differ from config/config.yaml's: what a run's --config or
    --configfile changed, recorded in the provenance and shown in the report's header."""
    defaults_path = Path(defaults_path) if defaults_path is not None else paths.ROOT / "config" / "config.yaml"
    defaults = typed(yaml.safe_load(defaults_path.read_text(encoding="utf-8")) or {})

    def flat(node, prefix=""):
        if isinstance(node, dict):
            out = {}
            for k, v in node.items():
                out.update(flat(v, f"{prefix}{k}."))
            return out
        return {prefix[:-1]: node}

    have, base = flat(dict(config)), flat(defaults)
    return {k: v for k, v in sorted(have.items()) if k not in base or base[k] != v}


def config_size_problem(config: dict) -> str:
    """Why a configuration is too large to plan ('' if it is not): a list longer than MAX_CONFIG_LIST
    or more than MAX_CONFIG_SCALARS scalars in all."""
    count = 0

    def walk(node, where):
        nonlocal count
        if isinstance(node, dict):
            for k, v in node.items():
                problem = walk(v, f"{where}.{k}" if where else str(k))
                if problem:
                    return problem
        elif isinstance(node, list):
            if len(node) > MAX_CONFIG_LIST:
                return f"config {where}: a list of {len(node)} values; at most {MAX_CONFIG_LIST}"
            for i, v in enumerate(node):
                problem = walk(v, f"{where}[{i}]")
                if problem:
                    return problem
        else:
            count += 1
            if count > MAX_CONFIG_SCALARS:
                return f"config: more than {MAX_CONFIG_SCALARS} values in all"
        return ""

    return walk(config, "")


def config_error(config: dict, schema_path) -> str:
    """One line naming the first key at which ``config`` breaks the schema ('' if it does not)."""
    schema = yaml.safe_load(open(schema_path, encoding="utf-8"))
    errors = jsonschema.Draft202012Validator(schema).iter_errors(config)
    # the most specific error (deepest key) first: 'K[0]: ten is not a number', not 'K: lacks 10'
    err = min(errors, key=lambda x: (-len(x.absolute_path), list(map(str, x.absolute_path))), default=None)
    if err is None:
        return ""
    where = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in err.absolute_path).lstrip(".")
    message = err.message
    if err.validator == "contains" and "const" in err.validator_value:  # the values the claims need
        message = f"{err.instance!r} must contain {err.validator_value['const']!r}"
    return f"config {where or '(top level)'}: {message}"


def fmt_value(v) -> str:
    """A variant value as its directory name shows it: 10 not 10.0."""
    return f"{v:g}" if isinstance(v, float) else str(v)


def study_config(config: dict, *path: str) -> str:
    """The config section at ``path`` as the JSON a study's --config takes: {path[0]: {path[1]: ...}}."""
    node = config
    for key in path:
        node = node[key]
    for key in reversed(path):
        node = {key: node}
    return json.dumps(node, sort_keys=True, separators=(",", ":"))


def cases_to_check(config: dict, declared: dict[str, dict] | None = None):
    """(case file, overrides, where) for every run the configuration asks for (``declared``: its
    :func:`declarations`, read here when not given)."""
    for name, decl in (declarations(config) if declared is None else declared).items():
        for run, over in decl["runs"].items():
            yield decl["case"], over, f"study {name}.runs.{run}"
        yield from config_cases(decl["config"], f"study {name}.config")


def config_cases(node, where: str):
    """(case file, overrides, where) of every ``{case: ..., set: {...}}`` of a study's config: the cases
    its computations (bisections, frozen systems, searches) load beside its declared runs."""
    if isinstance(node, dict):
        if isinstance(node.get("case"), str) and isinstance(node.get("set", {}), dict):
            yield node["case"], node.get("set") or {}, where
        for key, value in node.items():
            yield from config_cases(value, f"{where}.{key}")
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from config_cases(value, f"{where}[{i}]")


def variations_to_check(config: dict | None = None, declared: dict[str, dict] | None = None
                        ) -> Iterator[tuple[str, dict, dict, str]]:
    """(case, a run's overrides, a robustness variation, where) for every declared run a study's
    ``robustness`` block reruns (``studies.variations``; ``declared`` as for :func:`cases_to_check`)."""
    for name, decl in (declarations(config) if declared is None else declared).items():
        variations = decl.get("robustness", {}).get("variations")
        for label, change in (variations.items() if isinstance(variations, dict) else ()):
            from .studies.declaration import rerun

            for run in rerun(decl, label) or list(decl["runs"]):
                if run in decl["runs"]:  # a module's part is not a run
                    yield decl["case"], decl["runs"][run], change, f"study {name}.robustness.{label}.{run}"


CHECKED = ".snakemake/dustysph-checked"  # the digests of the inputs of the last checks that passed, one a line
CHECKED_KEPT = 16  # digests kept: the configurations one works with in turn (the tests' overrides among them)


def _check_digest(config: dict) -> str:
    """A digest of everything :func:`check_cases` reads: the configuration, the case files, the study
    declarations and every file of the package (the validation's code and its data)."""
    import hashlib

    h = hashlib.sha256(json.dumps(config, sort_keys=True, default=str).encode())
    files = [*sorted((paths.ROOT / "cases").glob("*.yaml")), *sorted(paths.STUDY_DECLARATIONS.glob("*.yaml")),
             *sorted(p for p in (paths.ROOT / "src" / "dustysph").rglob("*") if p.is_file() and "__pycache__" not in p.parts)]
    for f in files:
        h.update(paths.rel(f).encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()


def check_cases(config: dict) -> str:
    """Validate every case the configuration runs; one line for the first that fails ('' if none).

    Every run of every study and robustness variation is validated (about a thousand cases, 5 s), so
    the digest of what it read is kept after a check that passed (``CHECKED``) and the same inputs
    are not checked again (a dry run of an unchanged, finished project: about 4.6 CPU s in all).
    The last ``CHECKED_KEPT`` digests are kept, most recent first: a dry run with a --config override
    between two without it does not make the next one check everything again.
    """
    digest = _check_digest(config)
    marker = paths.ROOT / CHECKED
    try:
        passed = marker.read_text(encoding="utf-8").split()
    except OSError:
        passed = []
    if digest in passed:
        return ""
    problem = _check_cases(config)
    if not problem and marker.parent.is_dir():
        from .io import atomic_write_bytes

        kept = [digest, *(d for d in passed if d != digest)][:CHECKED_KEPT]
        atomic_write_bytes(marker, "".join(f"{d}\n" for d in kept).encode())
    return problem


def _check_cases(config: dict) -> str:
    from .case import CaseError
    from .config import load_case

    try:
        declared = declarations(config)
    except ValueError as e:  # a study declaration that does not parse, or a study's config that does not validate
        problem = " ".join(str(e).split())
        return problem if problem.startswith("config ") else f"study declaration {problem}"
    checked = set()  # the same run is asked for by several studies and variations: validated once

    def check(case, over):
        key = (str(case), json.dumps(over, sort_keys=True, default=str))
        if key not in checked:
            load_case(case, {k: ("null" if v is None else _set_text(v)) for k, v in over.items()})
            checked.add(key)

    for case, over, where in cases_to_check(config, declared):
        try:
            check(case, over)
        except (CaseError, OSError) as e:
            return f"config {where}: {case}: {' '.join(str(e).split())}"
    from .studies.variations import VariationError, apply

    for case, over, change, where in variations_to_check(config, declared):  # resolved against the run, then validated
        try:
            check(case, apply(case, over, change))
        except VariationError as e:
            return f"{where}: {e}"
        except (CaseError, OSError) as e:
            return f"config {where}: {case}: {' '.join(str(e).split())}"
    return ""


def _set_text(v) -> str:
    """A value as --set text, every digit kept (repr of a float), so that it reads back as the same value."""
    return repr(v) if isinstance(v, float) else str(v)


# -- study declarations -----------------------------------------------------------------------------

SCENE_STUDY = "dustysph.studies.scene"
TOP_LEVEL = ("studies",)  # not a study's parameters


def study_overrides(config: dict) -> dict[str, dict]:
    """{study: its --config overrides}: every top-level config key that names a study."""
    return {k: v for k, v in (config or {}).items() if k not in TOP_LEVEL and isinstance(v, dict)}


def plain_title(title: str) -> str:
    """A report section's title as plain text (its ``$...$`` maths in Unicode, ``dustysph.mathtext.plain``):
    the category Snakemake's own report files a study's results under."""
    from .mathtext import plain

    return plain(title)


def declarations(config: dict | None = None, folder=None) -> dict[str, dict]:
    """Every study declaration (``workflow/studies/*.yaml``), by name, with the config's overrides and
    its ``studies.large`` switch."""
    from .studies import declaration

    config = config or {}
    large = bool(config.get("studies", {}).get("large", False))
    return declaration.declarations(folder, large, study_overrides(config))


def load_declaration(path, large: bool = False, config: dict | None = None) -> dict:
    from .studies import declaration

    return declaration.load(path, large, config)


def case_files(decl: dict) -> list[str]:
    """The case files a study reads, and the paper's data it reads: inputs of each of its rules."""
    from .studies.declaration import case_files as files

    return files(decl) + [paths.rel(paths.PAPER_DATA / f"paper_{t}.yaml") for t in decl["paper"]]


def study_inputs(decl: dict, declared: dict[str, dict], robustness: bool = False) -> list[str]:
    """The files a study's measure (``robustness``: vary) step reads, but its declaration and its code,
    as its rule lists them: its case files and the paper's data (:func:`case_files`), its other files
    (``files:``), the metrics of the studies it reads (under ``robustness``: their robustness metrics)
    with their declarations, and its glasses.  Every file the step opens is one of these (its sidecar's
    ``sources``, ``dustysph.records``; tests/test_hardening_verdicts.py)."""
    read = [f"robustness_{i}" if robustness else i for i in decl["inputs"]]
    return (case_files(decl) + list(decl["files"]) + [paths.rel(paths.metrics_file(i)) for i in read]
            + [declared[i]["path"] for i in decl["inputs"]]
            + [paths.rel(paths.glass_file(decl["name"], g)) for g in decl["glasses"]])


def set_options(overrides: dict) -> str:
    """``--set key=value`` options of overrides, shell-quoted, every digit of a float kept."""
    import shlex

    return " ".join(f"--set {shlex.quote(k + '=' + ('' if v is None else _set_text(v)))}"
                    for k, v in sorted(overrides.items()))


def study_params(config: dict, name: str) -> str:
    """A study's --config overrides as the JSON its steps take (``{}`` for none)."""
    return json.dumps(study_overrides(config).get(name, {}), sort_keys=True, separators=(",", ":"))


def declared_files(decl: dict) -> dict[str, list[str]]:
    """The files a study writes, as the rules name them: metrics, tables, figures (.svg and .csv),
    its digest, log and benchmark record."""
    name = decl["name"]
    return {"metrics": [paths.rel(paths.metrics_file(name))],
            "tables": [paths.rel(paths.table_file(t)) for t in decl["tables"]],
            "figures": [paths.rel(paths.figure_file(f, ext=e)) for f in sorted(decl["figures"]) for e in ("svg", "csv")],
            "digest": paths.rel(paths.digest_file(f"study_{name}")),
            "log": paths.rel(paths.log_file(f"study_{name}")),
            "benchmark": paths.rel(paths.benchmark_file(f"study_{name}"))}


def threads_env_param(spec: dict):
    """A rule's ``params`` entry for a declaration's ``threads_env`` ({variable: count or "threads"}): the
    text ``VAR=n VAR=n `` that starts its shell line, "threads" the job's own thread count."""
    items = tuple(spec.items())

    def env(wildcards, threads) -> str:
        return "".join(f"{k}={threads if v == 'threads' else v} " for k, v in items)

    return env


def every_core(workflow) -> int:
    """All the cores Snakemake was given: a rule asking for them runs with nothing beside it.

    Without --cores (``snakemake --report``, which runs nothing) Snakemake has no total: 1.
    """
    try:
        return int(workflow.cores)
    except Exception:  # snakemake's WorkflowError: no --cores given
        return 1

