"""Loading, overriding and validating case files.

A case is a YAML mapping validated against the schema (``schema``) with
its scene's parameters merged in.  Everything that can go wrong with an input
raises :class:`CaseError`, which names the key and the problem; the CLI turns
it into a one-line ``error:`` and exit status 2.

The YAML reader is strict: UTF-8 only, no anchors or aliases (so no alias
bombs), no duplicate keys, no tags beyond the plain scalars, a size limit.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path

import jsonschema
import yaml

from . import schema as schema_mod

MAX_CASE_BYTES = 256 * 1024


class CaseError(ValueError):
    """Bad input: ``key`` is the dotted key (or 'case' for the file as a whole)."""

    def __init__(self, key: str, problem: str):
        super().__init__(f"{key}: {problem}")
        self.key = key
        self.problem = problem


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that refuses aliases and duplicate keys."""

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise CaseError("case", f"YAML aliases are not allowed (line {event.start_mark.line + 1})")
        event = self.peek_event()
        if getattr(event, "anchor", None):
            raise CaseError("case", f"YAML anchors are not allowed (line {event.start_mark.line + 1})")
        return super().compose_node(parent, index)

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if not isinstance(key, str):
                raise CaseError("case", f"keys must be strings, got {key!r} (line {key_node.start_mark.line + 1})")
            if key in seen:
                raise CaseError(key, f"duplicate key (line {key_node.start_mark.line + 1})")
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


def parse_yaml(text: str, what: str = "case"):
    try:
        return yaml.load(text, Loader=_StrictLoader)
    except CaseError:
        raise
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise CaseError(what, f"YAML does not parse{where}: {problem}") from None
    except RecursionError:
        raise CaseError(what, "YAML nesting too deep") from None


def read_case_file(path: str | Path) -> dict:
    path = Path(path)
    try:
        if not path.is_file():
            raise CaseError("case", f"no such case file: {path}")
        if path.stat().st_size > MAX_CASE_BYTES:
            raise CaseError("case", f"case file larger than {MAX_CASE_BYTES} bytes: {path}")
        raw = path.read_bytes()
    except OSError as exc:
        raise CaseError("case", f"cannot read {path}: {exc.strerror}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise CaseError("case", f"{path} is not valid UTF-8 (byte {exc.start})") from None
    doc = parse_yaml(text)
    if not isinstance(doc, dict):
        raise CaseError("case", f"{path} must hold a mapping of sections, got {type(doc).__name__}")
    return doc


def apply_override(doc: dict, assignment: str) -> None:
    """Apply one ``--set KEY=VALUE``; VALUE is read as a YAML scalar."""
    if "=" not in assignment:
        raise CaseError(assignment or "--set", "expected KEY=VALUE")
    key, _, text = assignment.partition("=")
    key = key.strip()
    parts = key.split(".")
    if not key or any(not p for p in parts):
        raise CaseError(key or "--set", "empty key in --set")
    value = parse_yaml(text, what=key) if text.strip() else None
    if isinstance(value, (dict, list)):
        raise CaseError(key, "--set takes a scalar value")
    node = doc
    for i, part in enumerate(parts[:-1]):
        nxt = node.get(part)
        if nxt is None:
            nxt = node[part] = {}
        if not isinstance(nxt, dict):
            raise CaseError(".".join(parts[: i + 1]), "is not a section")
        node = nxt
    node[parts[-1]] = value


def _path(error: jsonschema.ValidationError) -> str:
    return ".".join(str(p) for p in error.absolute_path)


def _format(error: jsonschema.ValidationError) -> CaseError:
    path = _path(error)
    if error.validator == "additionalProperties":
        allowed = set(error.schema.get("properties", {}))
        extra = sorted(k for k in error.instance if k not in allowed)
        key = ".".join(filter(None, [path, extra[0]])) if extra else path
        return CaseError(key, f"unknown key; allowed here: {', '.join(sorted(allowed))}")
    if error.validator == "required":
        missing = [k for k in error.validator_value if k not in error.instance]
        return CaseError(".".join(filter(None, [path, missing[0]])), "is required")
    if error.validator == "type":
        want = error.validator_value
        want = " or ".join(want) if isinstance(want, list) else want
        return CaseError(path or "case", f"must be of type {want}, got {error.instance!r}")
    if error.validator == "enum":
        return CaseError(path, f"must be one of {', '.join(map(str, error.validator_value))}, got {error.instance!r}")
    bounds = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=", "exclusiveMaximum": "<"}
    if error.validator in bounds:
        return CaseError(path, f"must be {bounds[error.validator]} {error.validator_value}, got {error.instance!r}")
    return CaseError(path or "case", error.message)


def _check_finite(node, prefix=""):
    if isinstance(node, dict):
        for k, v in node.items():
            _check_finite(v, f"{prefix}{k}.")
    elif isinstance(node, float) and not math.isfinite(node):
        raise CaseError(prefix[:-1], f"must be finite, got {node}")


def _merge(defaults: dict, doc: dict) -> dict:
    out = copy.deepcopy(defaults)
    for k, v in doc.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = _merge(out[k], v)
        elif v is not None or k not in out:
            out[k] = v
    return out


def get(doc: dict, key: str):
    node = doc
    for part in key.split("."):
        node = node[part]
    return node


@dataclass(frozen=True)
class Case:
    """A validated case: the resolved document (defaults filled in) and its scene."""

    doc: dict
    scene: object  # the scene module
    source: str

    def __getitem__(self, key: str):
        return get(self.doc, key)

    @property
    def hash(self) -> str:
        """SHA-256 of the resolved case as canonical JSON."""
        return hashlib.sha256(json.dumps(self.doc, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def validate(doc: dict, source: str = "<case>") -> Case:
    from . import scenes

    if not isinstance(doc, dict):
        raise CaseError("case", "must be a mapping")
    scene = doc.get("scene")
    if not isinstance(scene, dict) or "name" not in scene:
        raise CaseError("scene.name", "is required")
    name = scene["name"]
    if name not in scenes.SCENES:
        raise CaseError("scene.name", f"unknown scene {name!r}; expected one of {', '.join(sorted(scenes.SCENES))}")
    module = scenes.SCENES[name]
    full = schema_mod.build_schema(module.PARAMS)
    validator = jsonschema.Draft202012Validator(full)
    errors = sorted(validator.iter_errors(doc), key=lambda e: (len(e.absolute_path), _path(e), str(e.validator)))
    if errors:
        raise _format(errors[0])
    _check_finite(doc)
    resolved = _merge(schema_mod.defaults(full), doc)
    _check_common(resolved)
    module.check(resolved)
    return Case(resolved, module, source)


def _check_common(doc: dict) -> None:
    tg, td = doc["gas"]["theta"], doc["dust"]["theta"]
    if abs(tg + td - 1.0) > 1e-12:
        raise CaseError("dust.theta", f"gas.theta + dust.theta must be 1, got {tg} + {td} = {tg + td}")
    if not doc["domain"]["xmax"] > doc["domain"]["xmin"]:
        raise CaseError("domain.xmax", "must be greater than domain.xmin")
    t = doc["time"]
    if (t["dt"] is None) == (t["courant"] is None):
        raise CaseError("time.dt", "give exactly one of time.dt and time.courant")
    if t["steps"] is not None and t["t_end"] is not None:
        raise CaseError("time.steps", "give at most one of time.steps and time.t_end")
    if t["steps"] is None and t["t_end"] is None:
        raise CaseError("time.steps", "give one of time.steps and time.t_end")
    if t["courant"] is not None and not doc["physics"]["pressure"]:
        raise CaseError("time.courant", "needs physics.pressure (dt = courant h / c)")


def load_case(path: str | Path, overrides: list[str] | tuple = ()) -> Case:
    """Read, override (``--set``) and validate a case file."""
    doc = read_case_file(path)
    for assignment in overrides:
        apply_override(doc, assignment)
    return validate(doc, source=str(path))
