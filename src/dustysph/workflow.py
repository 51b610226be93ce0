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
* :func:`two_stream_run` is the run directory of one two-stream variant;
* :func:`declarations` reads the study declarations (``workflow/studies/*.yaml``): what each
  declared study runs, the files it writes, and the report sections it brings.  The rules of
  ``workflow/rules/studies.smk`` are made from them, so a new study (a new scene's) changes no rule.
* :func:`every_core` is the thread count of a rule that must run alone (the timing rules);
* :func:`study_code` is a rule's code: its module and every dustysph module it imports.
"""

from __future__ import annotations

import json
from collections.abc import Iterator

import jsonschema
import yaml

from . import paths
from .codebase import measure_code, plot_code, study_code  # noqa: F401 (the rules name them here)
from .paths import variant_name


def typed(node):
    """--config values arrive as strings ('10'); read each string leaf as a YAML scalar so numbers are
    numbers (a word such as 'ten' stays a string, and the schema rejects it)."""
    if isinstance(node, dict):
        return {k: typed(v) for k, v in node.items()}
    if isinstance(node, list):
        return [typed(v) for v in node]
    if isinstance(node, str) and node.strip():
        try:
            value = yaml.safe_load(node)
        except yaml.YAMLError:
            return node
        if isinstance(value, bool) or value is None:
            return value if node.strip().lower() in ("true", "false", "null") else node
        if isinstance(value, (int, float)):
            return value
        try:  # YAML 1.1 reads 1e-6 as a string; float() does not (nan and inf the schema refuses)
            return float(node)
        except ValueError:
            return node
    return node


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


def robustness_config(config: dict, topic: str) -> str:
    """The JSON of one robustness topic: the robustness section and the topic's own."""
    return json.dumps({"robustness": config["robustness"], topic: config[topic]}, sort_keys=True,
                      separators=(",", ":"))


def two_stream_run(K, scheme, explicit: bool = False, extra: dict | None = None) -> str:
    """The summary.json of one two-stream run of rule run_case."""
    over = {"drag.K": fmt_value(K), "drag.scheme": scheme, **{k: fmt_value(v) for k, v in (extra or {}).items()}}
    if explicit:
        over["drag.sweeps"] = "1"
    return str(paths.run_dir("two_streams", variant_name(over)) / "summary.json")


def cases_to_check(config: dict):
    """(case file, overrides, where) for every run the configuration asks for."""
    d, w, s, r = (config[k] for k in ("drag", "waves", "sedimentation", "robustness"))
    ts = d["two_streams"]
    for K in ts["K"]:
        for scheme in ts["schemes"]:
            yield ts["case"], {"drag.K": K, "drag.scheme": scheme}, f"drag.two_streams (K = {fmt_value(K)})"
    for K in ts["explicit"]["K"]:
        yield ts["case"], {"drag.K": K, "drag.scheme": "explicit", "drag.sweeps": 1}, "drag.two_streams.explicit"
    yield ts["case"], ts["counterfactual"], "drag.two_streams.counterfactual"
    pu = w["pulse"]
    cons = pu["consistent"]
    for where, over in [("consistent", cons), ("small_amplitude", {**cons, **pu["small_amplitude"]}),
                        ("zero_drag", {**cons, **pu["zero_drag"]})]:
        yield pu["case"], over, f"waves.pulse.{where}"
    for i, extra in enumerate(pu["drag_variants"]):
        yield pu["case"], {**cons, **extra}, f"waves.pulse.drag_variants[{i}]"
    for hf in pu["h_factors"]:
        yield pu["case"], {**cons, "kernel.h_factor": hf}, "waves.pulse.h_factors"
    di = w["dispersion"]
    for res in di["resolutions"]:
        yield di["case"], {"gas.n": res["n"], "dust.n": res["n"], "kernel.h_factor": res["h_over_dx"],
                           "time.t_end": di["t_end"]}, f"waves.dispersion.resolutions ({res['label']})"
    for K in di["K"]:
        yield di["case"], {"drag.K": K}, "waves.dispersion.K"
    yield s["case"], {"drag.eta2": s["eta2_small"]}, "sedimentation.eta2_small"
    yield s["case"], {"kernel.h_factor": s["h_factor_alt"]}, "sedimentation.h_factor_alt"
    groups = [(ts["case"], {}, r["drag"]["two_streams"], "robustness.drag.two_streams"),
              (pu["case"], {}, r["waves"]["pulse"], "robustness.waves.pulse"),
              (pu["case"], cons, r["waves"]["pulse"], "robustness.waves.pulse (consistent)"),
              (di["case"], {}, r["waves"]["dispersion"], "robustness.waves.dispersion"),
              (s["case"], {}, r["sedimentation"]["layer"], "robustness.sedimentation.layer")]
    for case, base, variations, where in groups:
        for name, over in variations.items():
            yield case, {**base, **over}, f"{where}.{name}"
    for name, decl in declarations(config).items():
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


def variations_to_check(config: dict | None = None) -> Iterator[tuple[str, dict, dict, str]]:
    """(case, a run's overrides, a robustness variation, where) for every declared run a study's
    ``robustness`` block reruns (``studies.variations``)."""
    for name, decl in declarations(config).items():
        variations = decl.get("robustness", {}).get("variations")
        for label, change in (variations.items() if isinstance(variations, dict) else ()):
            from .studies.declaration import rerun

            for run in rerun(decl, label) or list(decl["runs"]):
                if run in decl["runs"]:  # a module's part is not a run
                    yield decl["case"], decl["runs"][run], change, f"study {name}.robustness.{label}.{run}"


def undefined_variations(config: dict) -> list[str]:
    """Variations named in a robustness list that no group defines."""
    r = config["robustness"]
    return [v for v in r["waves"]["h_sweep"] if v not in r["waves"]["pulse"]] + \
        [v for v in r["sedimentation"]["walls"] if v not in r["sedimentation"]["layer"]] + \
        [v for runs in (r["sedimentation"]["runs"],) for v in runs if v not in r["sedimentation"]["layer"]]


def check_cases(config: dict) -> str:
    """Validate every case the configuration runs; one line for the first that fails ('' if none)."""
    from .config import CaseError, load_case

    missing = undefined_variations(config)
    if missing:
        return f"config robustness: variation '{missing[0]}' is not defined"
    try:
        declarations(config)
    except ValueError as e:  # a study declaration that does not parse
        return f"study declaration {' '.join(str(e).split())}"
    for case, over, where in cases_to_check(config):
        try:
            load_case(case, {k: ("null" if v is None else fmt_value(v)) for k, v in over.items()})
        except (CaseError, OSError) as e:
            return f"config {where}: {case}: {' '.join(str(e).split())}"
    from .studies.variations import VariationError, apply

    for case, over, change, where in variations_to_check(config):  # resolved against the run, then validated
        try:
            load_case(case, {k: ("null" if v is None else fmt_value(v)) for k, v in apply(case, over, change).items()})
        except VariationError as e:
            return f"{where}: {e}"
        except (CaseError, OSError) as e:
            return f"config {where}: {case}: {' '.join(str(e).split())}"
    return ""


# -- study declarations -----------------------------------------------------------------------------

SCENE_STUDY = "dustysph.studies.scene"
TOP_LEVEL = ("studies", "drag", "waves", "sedimentation", "robustness")  # not a study's parameters


def study_overrides(config: dict) -> dict[str, dict]:
    """{study: its --config overrides}: every top-level config key that names a study."""
    return {k: v for k, v in (config or {}).items() if k not in TOP_LEVEL and isinstance(v, dict)}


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
    from .studies.declaration import case_files as files

    return files(decl)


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


def every_core(workflow) -> int:
    """All the cores Snakemake was given: a rule asking for them runs with nothing beside it.

    Without --cores (``snakemake --report``, which runs nothing) Snakemake has no total: 1.
    """
    try:
        return int(workflow.cores)
    except Exception:  # snakemake's WorkflowError: no --cores given
        return 1

