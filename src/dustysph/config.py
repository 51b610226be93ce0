"""Loading, overriding and validating case files.

A case is a YAML mapping validated against the schema (``schema``) with
its scene's parameters merged in.  Everything that can go wrong with an input
raises :class:`CaseError`, which names the key and the problem; the CLI turns
it into a one-line ``error:`` and exit status 2.

The YAML reader is strict: UTF-8 only, no anchors, aliases or merge keys (so
no alias bombs), no explicit tags, no duplicate keys, string keys only, a
size limit.  Integers are integers (``50.0`` is not a particle count), every
number must be finite, and the cross-key rules (``_check_common`` and each
scene's ``check``) hold before anything is built.

The same entry point serves the CLI, the studies and the Snakefile:
``load_case(path, overrides)`` returns a validated :class:`Case` or raises
:class:`CaseError`; ``overrides`` are ``"key=value"`` strings or a dict.

Resource limits (:class:`Limits`) are set by whoever runs a case (CLI flags
or environment variables), never by the case itself.

:class:`Case`, :class:`CaseError` and the helpers that read a case's keys live in ``case``, below
the scenes, which this module reads (each scene's parameters and checks) and which read them.
"""

from __future__ import annotations

import copy
import math
import os
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import jsonschema
import yaml
from yaml.nodes import MappingNode, ScalarNode

from . import schema as schema_mod
from .case import SPECIES_KEYS, Case, CaseError, get, one_line, per_axis, species, step_count

MAX_CASE_BYTES = 256 * 1024
CASE_SUFFIXES = (".yaml", ".yml")
_STR_TAG = "tag:yaml.org,2002:str"
_MERGE_TAG = "tag:yaml.org,2002:merge"


def _short(value) -> str:
    return one_line(repr(value), 80)


def plain_copy(value):
    """A copy of a document of mappings, lists and scalars (what YAML and JSON give), as
    ``copy.deepcopy`` makes it but five times faster: validating the workflow's thousand planned
    runs spent a quarter of its time in deepcopy."""
    if isinstance(value, dict):
        return {k: plain_copy(v) for k, v in value.items()}
    if isinstance(value, list):
        return [plain_copy(v) for v in value]
    if isinstance(value, (str, int, float, bool, type(None))):
        return value
    return copy.deepcopy(value)


# -- the strict YAML reader ---------------------------------------------------------


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that refuses anchors, aliases, merge keys, explicit tags,
    non-string and duplicate keys, naming the dotted key where it can."""

    def __init__(self, stream):
        super().__init__(stream)
        self._keys: list[str] = []

    def _where(self) -> str:
        return ".".join(self._keys) or "case"

    def compose_node(self, parent, index):
        event = self.peek_event()
        line = event.start_mark.line + 1
        if self.check_event(yaml.AliasEvent):
            raise CaseError(self._where(), f"YAML aliases are not allowed (line {line})")
        if getattr(event, "anchor", None) is not None:
            raise CaseError(self._where(), f"YAML anchors are not allowed (line {line})")
        if getattr(event, "tag", None) not in (None, "!"):
            raise CaseError(self._where(), f"YAML tags are not allowed, found {event.tag!r} (line {line})")
        return super().compose_node(parent, index)

    def compose_scalar_node(self, anchor):
        node = super().compose_scalar_node(anchor)
        problem = _number_problem(node.tag, node.value) if node.style in (None, "") else ""  # plain (libyaml: '')
        if problem:
            raise CaseError(self._where(), f"{problem} (line {node.start_mark.line + 1})")
        return node

    def compose_sequence_node(self, anchor):
        start = self.get_event()
        node = yaml.SequenceNode(self.resolve(yaml.SequenceNode, None, start.implicit), [],
                                 start.start_mark, None, flow_style=start.flow_style)
        while not self.check_event(yaml.SequenceEndEvent):
            self._keys.append(str(len(node.value)))
            node.value.append(self.compose_node(node, len(node.value)))
            self._keys.pop()
        node.end_mark = self.get_event().end_mark
        return node

    def compose_mapping_node(self, anchor):
        start = self.get_event()
        node = MappingNode(self.resolve(MappingNode, None, start.implicit), [],
                           start.start_mark, None, flow_style=start.flow_style)
        seen = set()
        while not self.check_event(yaml.MappingEndEvent):
            key = self.compose_node(node, None)
            line = key.start_mark.line + 1
            if key.tag == _MERGE_TAG:
                raise CaseError(self._where(), f"YAML merge keys (<<) are not allowed (line {line})")
            if not isinstance(key, ScalarNode) or key.tag != _STR_TAG:
                shown = key.value if isinstance(key, ScalarNode) else "[a collection]"
                raise CaseError(".".join(self._keys + [shown]),
                                f"keys must be strings, got {key.tag.rsplit(':', 1)[-1]} {_short(shown)} (line {line})")
            self._keys.append(key.value)
            if key.value in seen:
                raise CaseError(self._where(), f"duplicate key (line {line})")
            seen.add(key.value)
            value = self.compose_node(node, key)
            self._keys.pop()
            node.value.append((key, value))
        node.end_mark = self.get_event().end_mark
        return node


# -- numbers as YAML 1.2 reads them -------------------------------------------------------
#
# PyYAML implements YAML 1.1, which reads 010 as 8 (octal), 1:30 as 90 (base 60),
# 1_000 as 1000, yes/no/on/off as booleans and 2020-01-01 as a date, and reads
# 1e-3 as text.  Case files and --set values are read with the YAML 1.2 core
# schema instead (https://yaml.org/spec/1.2.2/#1032-tag-resolution): null, true/
# false, decimal, 0o octal and 0x hex integers, floats with a dot or an exponent,
# .inf and .nan.  Everything else is text, so 1:30 or on given for a number is a
# type error naming the key.  One form is refused outright because the two YAML
# versions disagree on it: an integer with a leading zero (010 is 8 in YAML 1.1
# and 10 in YAML 1.2).  Numbers that no float holds are refused where they are
# read, naming the key: integers of more than MAX_INT_DIGITS digits (Python
# refuses to convert 4300 digits and more; floats end at 1.8e308), and literals
# like 1e-400 that underflow to 0 or to a subnormal float.

MAX_INT_DIGITS = 309  # the largest float, 1.8e308, has 309 digits

_NULL = re.compile(r"^(?:~|null|Null|NULL|)$")
_BOOL = re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$")
_INT = re.compile(r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$")
_FLOAT = re.compile(r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
                    r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$")
_LEADING_ZERO = re.compile(r"^[-+]?0[0-9]")
_CORE_RESOLVERS = [  # (tag, pattern, first characters); the int pattern is tried before the float one
    ("tag:yaml.org,2002:null", _NULL, ["~", "n", "N", ""]),
    ("tag:yaml.org,2002:bool", _BOOL, list("tTfF")),
    ("tag:yaml.org,2002:int", _INT, list("-+0123456789")),
    ("tag:yaml.org,2002:float", _FLOAT, list("-+0123456789.")),
    (_MERGE_TAG, re.compile(r"^<<$"), ["<"]),  # recognised only to be refused with a clear message
]
_StrictLoader.yaml_implicit_resolvers = {}
for _tag, _pattern, _first in _CORE_RESOLVERS:
    _StrictLoader.add_implicit_resolver(_tag, _pattern, _first)


# What YAML 1.1 alone reads as a number, a boolean or a date: base 60, underscores, 0b, yes/no/on/off, dates.
_YAML11_ONLY = re.compile(r"^(?:[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+(?:\.[0-9_]*)?|[-+]?[0-9][0-9_]*_[0-9_]*(?:\.[0-9_]*)?"
                          r"|[-+]?0b[01_]+|yes|Yes|YES|no|No|NO|on|On|ON|off|Off|OFF|y|Y|n|N"
                          r"|[0-9]{4}-[0-9]{1,2}-[0-9]{1,2}.*)$")


def _number_problem(tag: str, text: str) -> str:
    """Why a plain scalar resolved as a number cannot be read as one ('' if it can)."""
    if tag == "tag:yaml.org,2002:int":
        digits = text.lstrip("+-")
        body = digits[2:] if digits[:2] in ("0x", "0o") else digits
        if len(body) > MAX_INT_DIGITS:
            return f"an integer of {len(body)} digits is too large to be a number of this program"
        if _LEADING_ZERO.match(text):
            sign = "-" if text.startswith("-") else ""
            octal = f"octal {sign}{int(digits, 8)}" if set(digits) <= set("01234567") else "invalid octal"
            octal_form = "" if sign else f" (or 0o{digits.lstrip('0') or '0'} for octal)"
            return (f"the integer {_short(text)} has a leading zero: YAML 1.1 reads it as {octal}, YAML 1.2 "
                    f"as {sign}{int(digits)}; write {sign}{int(digits)}{octal_form}")
    elif tag == "tag:yaml.org,2002:float" and not text.lstrip("+-").startswith("."):
        value = float(text)
        if value != 0.0 and abs(value) < sys.float_info.min:
            return f"{_short(text)} is below the smallest normal float {sys.float_info.min:.3g} (it would lose " \
                   "precision or become 0)"
        if value == 0.0 and re.search(r"[1-9]", re.split(r"[eE]", text)[0]):
            return f"{_short(text)} underflows to 0"
    return ""


def _construct_int(loader, node) -> int:
    text = loader.construct_scalar(node)
    sign = -1 if text.startswith("-") else 1
    digits = text.lstrip("+-")
    if digits.startswith("0x"):
        return sign * int(digits[2:], 16)
    if digits.startswith("0o"):
        return sign * int(digits[2:], 8)
    return sign * int(digits, 10)


_StrictLoader.add_constructor("tag:yaml.org,2002:int", _construct_int)


class _FastStrictLoader(_StrictLoader):
    """:class:`_StrictLoader` on libyaml's events: its scanning and parsing (in C) were four fifths of
    reading a file in Python (3 s of a dry run's 11 went to the 28 declarations and cases); composing,
    resolving (YAML 1.2) and constructing are the strict loader's own."""

    def __init__(self, stream):
        super().__init__(stream)
        self._events = yaml.cyaml.CParser(stream)

    def check_event(self, *choices):
        return self._events.check_event(*choices)

    def peek_event(self):
        return self._events.peek_event()

    def get_event(self):
        return self._events.get_event()

    def dispose(self):
        self._events.dispose()


if getattr(yaml, "__with_libyaml__", False):
    import yaml.cyaml  # libyaml's parser: importing it fails where PyYAML was built without libyaml
else:  # pragma: no cover - PyYAML built without libyaml: the Python reader alone
    _FastStrictLoader = None


def parse_yaml(text: str, what: str = "case"):
    """Parse YAML text strictly; errors name ``what`` (the file, or a --set key).

    Read with libyaml's parser where PyYAML has it, then (for a text that does not parse, so that the
    message is the same everywhere) with PyYAML's own; the documents are the same (a test reads every
    YAML file of the project both ways).
    """
    if _FastStrictLoader is not None:
        try:
            return yaml.load(text, Loader=_FastStrictLoader)
        except (yaml.YAMLError, RecursionError, ValueError):  # ValueError: a CaseError too
            pass  # said below as the Python reader says it
    try:
        return yaml.load(text, Loader=_StrictLoader)
    except CaseError as exc:
        if what != "case":  # a --set value: name the key being set
            raise CaseError(what, exc.problem) from None
        raise
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise CaseError(what, f"YAML does not parse{where}: {problem}") from None
    except RecursionError:
        raise CaseError(what, "YAML nesting too deep") from None


def read_case_file(path: str | Path) -> dict:
    """The raw case document of a file: a regular ``.yaml``/``.yml`` file of at
    most MAX_CASE_BYTES bytes of UTF-8 holding a mapping.

    Each file is parsed once per process while it is unchanged (the Snakefile
    validates hundreds of runs of a few case files); every call gets its own copy.
    """
    path = Path(path)
    try:
        st = path.resolve().stat()
        key = (str(path.resolve()), st.st_mtime_ns, st.st_size, st.st_ino)
    except (OSError, RuntimeError):
        key = None
    if key is not None and key in _CASE_FILES:
        return plain_copy(_CASE_FILES[key])
    doc = _read_case_file(path)
    if key is not None:
        _CASE_FILES[key] = plain_copy(doc)
    return doc


_CASE_FILES: dict[tuple, dict] = {}


def _read_case_file(path: Path) -> dict:
    if path.suffix not in CASE_SUFFIXES:  # the name given, not a link's target (which may be any name)
        raise CaseError("case", f"a case file must end in .yaml or .yml: {path}")
    try:
        real = path.resolve()
        if not real.exists():
            raise CaseError("case", f"no such case file: {path}")
        if not real.is_file() or real.parts[1:2] in (("proc",), ("sys",), ("dev",)):
            raise CaseError("case", f"not a regular file: {path}")
        with open(real, "rb") as fh:  # never trust st_size: read at most one byte too many
            raw = fh.read(MAX_CASE_BYTES + 1)
    except OSError as exc:
        raise CaseError("case", f"cannot read {path}: {exc.strerror or exc}") from None
    except RuntimeError as exc:  # a symlink loop (Python < 3.13)
        raise CaseError("case", f"cannot resolve {path}: {exc}") from None
    if len(raw) > MAX_CASE_BYTES:
        raise CaseError("case", f"case file larger than {MAX_CASE_BYTES} bytes: {path}")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise CaseError("case", f"{path} is not valid UTF-8 (byte {exc.start})") from None
    if "\x00" in text:
        raise CaseError("case", f"{path} contains a NUL byte")
    doc = parse_yaml(text)
    if not isinstance(doc, dict):
        raise CaseError("case", f"{path} must hold a mapping of sections, got {type(doc).__name__}")
    return doc


_OVERRIDE_VALUES: dict[str, object] = {}


def _override_value(text: str, key: str):
    """A --set value read as YAML (each distinct text parsed once per process; a copy each call)."""
    if text not in _OVERRIDE_VALUES:
        try:
            _OVERRIDE_VALUES[text] = ("ok", parse_yaml(text, what="value"))
        except CaseError as exc:
            _OVERRIDE_VALUES[text] = ("error", exc.problem)
    kind, value = _OVERRIDE_VALUES[text]
    if kind == "error":
        raise CaseError(key, value)
    return plain_copy(value)


def apply_override(doc: dict, assignment: str) -> None:
    """Apply one ``--set KEY=VALUE``; VALUE is read as a YAML scalar."""
    if not isinstance(assignment, str) or "=" not in assignment:
        raise CaseError("--set", f"expected KEY=VALUE, got {_short(assignment)}")
    key, _, text = assignment.partition("=")
    key = key.strip()
    parts = key.split(".")
    if not key or any(not p.strip() for p in parts):
        raise CaseError("--set", f"empty key in {_short(assignment)}")
    value = _override_value(text, key) if text.strip() else None
    if isinstance(value, dict) or (isinstance(value, list) and any(isinstance(v, (dict, list)) for v in value)):
        raise CaseError(key, "--set takes a scalar value or a flat list of them (e.g. dust.v0=[1, 0, 0])")
    node = doc
    for i, part in enumerate(parts[:-1]):
        nxt = node.get(part)
        if nxt is None:
            nxt = node[part] = {}
        if not isinstance(nxt, dict):
            raise CaseError(".".join(parts[: i + 1]), "is not a section")
        node = nxt
    node[parts[-1]] = value


# -- schema validation ----------------------------------------------------------------


def _is_integer(checker, instance) -> bool:
    """Integers are ints; JSON Schema would also accept 50.0, which no count should be."""
    return isinstance(instance, int) and not isinstance(instance, bool)


_Validator = jsonschema.validators.extend(
    jsonschema.Draft202012Validator,
    type_checker=jsonschema.Draft202012Validator.TYPE_CHECKER.redefine("integer", _is_integer),
)


def schema_for(scene_name: str) -> dict:
    """The full JSON Schema of a scene's cases (for ``snakemake.utils.validate`` or any other tool)."""
    from . import scenes

    return schema_mod.build_schema(scenes.SCENES[scene_name].PARAMS)


def _path(error: jsonschema.ValidationError) -> str:
    """The dotted key of an error (a component of a per-axis list is named by its key)."""
    return ".".join(str(p) for p in error.absolute_path if not isinstance(p, int))


def _format(error: jsonschema.ValidationError) -> CaseError:
    found = _format_key(error)
    index = [p for p in error.absolute_path if isinstance(p, int)]
    path = list(error.absolute_path)
    if path[:2] == ["dust", "species"] and len(path) > 2 and isinstance(path[2], int):  # a species' key
        return CaseError(found.key, f"species {path[2] + 1}: {found.problem}")
    if index:
        return CaseError(found.key, f"component {index[-1] + 1}: {found.problem}")
    return found


def _format_key(error: jsonschema.ValidationError) -> CaseError:
    path = _path(error)
    if error.validator == "additionalProperties":
        allowed = set(error.schema.get("properties", {}))
        extra = sorted(str(k) for k in error.instance if k not in allowed)
        key = ".".join(filter(None, [path, extra[0]])) if extra else path
        return CaseError(key, f"unknown key; allowed here: {', '.join(sorted(allowed))}")
    if error.validator == "required":
        missing = [k for k in error.validator_value if k not in error.instance]
        return CaseError(".".join(filter(None, [path, missing[0]])), "is required")
    if error.validator == "type":
        want = error.validator_value
        want = " or ".join(want) if isinstance(want, list) else want
        hint = ""
        if isinstance(error.instance, str) and _YAML11_ONLY.match(error.instance):
            hint = " (YAML 1.2 reads it as text; only YAML 1.1 reads it as a number, a switch or a date)"
        return CaseError(path or "case", f"must be of type {want}, got {_short(error.instance)}{hint}")
    if error.validator == "enum":
        return CaseError(path, f"must be one of {', '.join(map(str, error.validator_value))}, "
                               f"got {_short(error.instance)}")
    bounds = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=", "exclusiveMaximum": "<"}
    if error.validator in bounds:
        return CaseError(path, f"must be {bounds[error.validator]} {error.validator_value}, "
                               f"got {_short(error.instance)}")
    return CaseError(path or "case", error.message)


def _check_finite(node, prefix=""):
    """Every number finite and representable as a float (NaN, inf, 10**400 are refused)."""
    if isinstance(node, dict):
        for k, v in node.items():
            _check_finite(v, f"{prefix}{k}.")
    elif isinstance(node, list):  # a per-axis value: the error names the key
        for v in node:
            _check_finite(v, prefix)
    elif isinstance(node, float) and not math.isfinite(node):
        raise CaseError(prefix[:-1], f"must be finite, got {node}")
    elif isinstance(node, int) and not isinstance(node, bool):
        try:
            float(node)
        except OverflowError:
            raise CaseError(prefix[:-1], "is too large to be a number of this program") from None


def _merge(defaults: dict, doc: dict) -> dict:
    out = plain_copy(defaults)
    for k, v in doc.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = _merge(out[k], v)
        elif v is not None or k not in out:
            out[k] = v
    return out


_SCENE_SCHEMAS: dict[str, tuple] = {}


def _scene_schema(name: str) -> tuple:
    """(schema, validator, default document) of a scene's cases, built once per process."""
    from . import scenes

    if name not in _SCENE_SCHEMAS:
        full = schema_mod.build_schema(scenes.SCENES[name].PARAMS)
        _SCENE_SCHEMAS[name] = (full, _Validator(full), schema_mod.defaults(full))
    return _SCENE_SCHEMAS[name]


def validate(doc: dict, source: str = "<case>", limits: "Limits | None" = None) -> Case:
    """Validate a raw case document against its scene's schema and the cross-key rules.

    With ``limits`` the particle, step and output-row counts that can be read
    from the document are checked too (before anything is allocated).
    """
    from . import scenes

    if not isinstance(doc, dict):
        raise CaseError("case", "must be a mapping")
    doc = _species_form(doc)
    scene = doc.get("scene")
    if scene is None:
        raise CaseError("scene.name", "is required")
    if not isinstance(scene, dict):
        raise CaseError("scene", f"must be a mapping with a name, got {_short(scene)}")
    if "name" not in scene:
        raise CaseError("scene.name", "is required")
    name = scene["name"]
    if not isinstance(name, str) or name not in scenes.SCENES:
        raise CaseError("scene.name", f"unknown scene {_short(name)}; "
                                      f"expected one of {', '.join(sorted(scenes.SCENES))}")
    module = scenes.SCENES[name]
    full, validator, defaults = _scene_schema(name)
    errors = sorted(validator.iter_errors(doc), key=lambda e: (len(e.absolute_path), _path(e), str(e.validator)))
    if errors:
        raise _format(errors[0])
    _check_finite(doc)
    resolved = _merge(defaults, doc)  # _merge copies
    _resolve_species(resolved, getattr(module, "SPECIES", False), name)
    _check_common(resolved)
    dims = getattr(module, "DIMS", (1,))
    if resolved["domain"]["dim"] not in dims:
        raise CaseError("domain.dim", f"the {name} scene runs in {', '.join(f'{d}D' for d in dims)}, "
                                      f"got {resolved['domain']['dim']}")
    layouts = getattr(module, "LAYOUTS", ("lattice",))
    if resolved["layout"]["kind"] not in layouts:
        raise CaseError("layout.kind", f"the {name} scene builds {' or '.join(layouts)} layouts, "
                                       f"got {resolved['layout']['kind']}")
    laws = getattr(module, "LAWS", ("constant",))
    if resolved["drag"]["law"] not in laws:
        raise CaseError("drag.law", f"the {name} scene's exact solution needs drag.law {' or '.join(laws)}, "
                                    f"got {resolved['drag']['law']}")
    module.check(resolved)
    if limits is not None:
        limits.check_document(resolved)
    return Case(resolved, module, source)


def _species_form(doc):
    """A case whose ``dust`` is a list of species, as ``dust.species`` (a copy; anything else as it is)."""
    if isinstance(doc, dict) and isinstance(doc.get("dust"), list):
        doc = dict(doc)
        doc["dust"] = {"species": doc["dust"]}
    return doc


def _resolve_species(doc: dict, supported: bool, scene: str) -> None:
    """Several dust species (``dust.species``, or one dust mapping with a list of N drag.K: N species sharing
    its theta equally): every species' keys filled in from the dust section, drag.K one per species, and
    dust.theta their sum (for gas.theta + dust.theta = 1).  With one species the keys of several species
    (dust.species, drag.species_order) leave the resolved case, and a list drag.K of one is its number: a
    case of one species resolves as it did before they existed (the same hash, the same bytes)."""
    dust, drag_ = doc["dust"], doc["drag"]
    listed, K = dust.get("species"), drag_["K"]
    key = "dust.species"
    if listed is None and isinstance(K, list) and len(K) > 1:
        listed, key = [{"theta": dust["theta"] / len(K)} for _ in K], "drag.K"
    if listed is None or len(listed) == 1:
        if listed:
            for k, v in listed[0].items():
                dust[k] = v
        dust.pop("species", None)
        drag_.pop("species_order", None)
        if isinstance(K, list):
            if len(K) != 1:
                raise CaseError("drag.K", f"has {len(K)} coefficients but the dust is one species")
            drag_["K"] = K[0]
        return
    if not supported:
        raise CaseError(key, f"the {scene} scene takes one dust species, got {len(listed)}")
    if not isinstance(K, list):
        K = [K] * len(listed)
    if len(K) != len(listed):
        raise CaseError("drag.K", f"has {len(K)} coefficients but the dust has {len(listed)} species")
    drag_["K"] = [float(k) for k in K]
    dust["species"] = [{k: sp.get(k, dust[k]) for k in SPECIES_KEYS} for sp in listed]
    dust["theta"] = sum(sp["theta"] for sp in dust["species"])


def _check_common(doc: dict) -> None:
    tg, td = doc["gas"]["theta"], doc["dust"]["theta"]
    several = doc["dust"].get("species") is not None
    if abs(tg + td - 1.0) > 1e-12:
        if several:
            terms = " + ".join(str(sp["theta"]) for sp in doc["dust"]["species"])
            raise CaseError("dust.species.theta", f"gas.theta + the species' theta must be 1, got {tg} + {terms} "
                                                  f"= {tg + td}")
        raise CaseError("dust.theta", f"gas.theta + dust.theta must be 1, got {tg} + {td} = {tg + td}")
    dom = doc["domain"]
    dim = dom["dim"]
    for sp in doc["dust"].get("species") or ():
        if isinstance(sp["v0"], list) and len(sp["v0"]) != dim:
            raise CaseError("dust.species.v0", f"has {len(sp['v0'])} components but domain.dim is {dim}: give a "
                                               f"single value or a list of {dim}")
        if isinstance(sp["v0"], list) and dim == 1:
            sp["v0"] = sp["v0"][0]
    for key in ("domain.xmin", "domain.xmax", "domain.periodic", "gas.v0", "dust.v0", "layout.offset"):
        value = get(doc, key)
        if isinstance(value, list) and len(value) != dim:
            raise CaseError(key, f"has {len(value)} components but domain.dim is {dim}: give a single value or a "
                                 f"list of {dim}")
        if isinstance(value, list) and dim == 1:  # 1D: one component is the number itself
            section, name = key.split(".")
            doc[section][name] = value[0]
    lo, hi = per_axis(dom["xmin"], dim), per_axis(dom["xmax"], dim)
    for axis, (a, b) in enumerate(zip(lo, hi)):
        where = "" if dim == 1 else f" (axis {axis})"
        if not b > a:
            raise CaseError("domain.xmax", f"must be greater than domain.xmin{where}")
        if not math.isfinite(b - a):
            raise CaseError("domain.xmax", f"domain.xmax - domain.xmin must be a finite length{where}")
    _check_layout(doc)
    t = doc["time"]
    if (t["dt"] is None) == (t["courant"] is None):
        raise CaseError("time.dt", "give exactly one of time.dt and time.courant")
    if t["steps"] is not None and t["t_end"] is not None:
        raise CaseError("time.steps", "give at most one of time.steps and time.t_end")
    if t["steps"] is None and t["t_end"] is None:
        raise CaseError("time.steps", "give one of time.steps and time.t_end")
    if t["courant"] is not None and not doc["physics"]["pressure"]:
        raise CaseError("time.courant", "needs physics.pressure (dt = courant h / c)")
    if t["dt"] is not None and t["t_end"] is not None and not math.isfinite(t["t_end"] / t["dt"]):
        raise CaseError("time.t_end", f"time.t_end / time.dt = {t['t_end']} / {t['dt']} is not a finite step count")
    ph = doc["physics"]
    if ph["viscosity"] and not ph["pressure"]:
        raise CaseError("physics.viscosity", "needs physics.pressure (the viscosity enters the pressure terms)")
    others = [k for k in ("pressure", "viscosity", "gravity", "continuity", "walls") if ph[k]]
    if doc["integrator"] == "drag_only" and others:
        raise CaseError("integrator", f"drag_only integrates drag alone, but physics.{others[0]} is on")
    _check_drag(doc["drag"])


def _check_layout(doc: dict) -> None:
    """The layout options that go together: a glass is 2D or 3D, periodic, and takes no lattice offset or jitter."""
    lay, dom = doc["layout"], doc["domain"]
    if lay["kind"] != "glass":
        if lay["glass_file"] is not None:
            raise CaseError("layout.glass_file", "a glass file needs layout.kind glass")
        return
    if dom["dim"] < 2:
        raise CaseError("layout.kind", "a glass needs domain.dim 2 or 3 (in 1D relaxed particles are a lattice)")
    if not all(per_axis(dom["periodic"], dom["dim"])):
        raise CaseError("layout.kind", "a glass needs a periodic domain on every axis")
    if lay["offset"] is not None:
        raise CaseError("layout.offset", "is a lattice offset: it does not apply to layout.kind glass")
    if lay["jitter"] != 0.0:
        raise CaseError("layout.jitter", "displaces lattice sites: it does not apply to layout.kind glass")
    f = lay["glass_file"]
    if f is not None and (not f.strip() or not f.endswith(".glass")):
        raise CaseError("layout.glass_file", f"a glass file's name ends in .glass, got {_short(f)}")


def _check_drag(d: dict) -> None:
    """The drag options that go together (the remedies beyond the paper are options of the pair sweeps)."""
    from .drag import LAW_SCHEMES, PAIRWISE

    if d["scheme"] not in LAW_SCHEMES[d["law"]]:
        raise CaseError("drag.scheme", f"drag.law {d['law']} is solved by {' or '.join(LAW_SCHEMES[d['law']])}, "
                                       f"got {d['scheme']}")
    if d["reconstruction"] != "none" and d["scheme"] not in (*PAIRWISE, "explicit"):
        raise CaseError("drag.reconstruction", f"acts inside the pair updates: it needs a pairwise scheme "
                                               f"({', '.join(PAIRWISE)}) or explicit, got {d['scheme']}")
    if d["order"] == "colour" and (d["reconstruction"] != "none" or d["law"] != "constant"):
        key = "drag.reconstruction" if d["reconstruction"] != "none" else "drag.law"
        raise CaseError(key, "the colour-group sweep (drag.order colour) runs the paper's pair updates only")
    if d["order"] == "colour" and d.get("species_order", "interleaved") != "interleaved":
        raise CaseError("drag.species_order", "the colour-group sweep (drag.order colour) visits the species "
                                              "interleaved, as its colour groups hold them")
    if d["order"] == "symmetric" and d["sweeps"] % 2:
        raise CaseError("drag.sweeps", f"drag.order symmetric sweeps forward then backward: it needs an even "
                                       f"number of sweeps, got {d['sweeps']}")


# -- resource limits --------------------------------------------------------------------


def machine_memory_mb() -> int:
    """The memory this process may use, in MB (10^6 bytes): the physical memory, or less where a cgroup
    (a container, a CI runner, a batch job) limits it."""
    try:
        total = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):  # no sysconf (not POSIX): assume a small machine
        total = 4_000_000_000
    for path in ("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"):
        try:
            text = Path(path).read_text().strip()
        except OSError:
            continue
        if text.isdigit():
            total = min(total, int(text))
    return max(1, total // 1_000_000)


MEMORY_FRACTION = 0.5  # of the machine's memory by default: room for the system and a second job


@dataclass(frozen=True)
class Limits:
    """What one run may ask for: particles, steps, rows of particles.csv
    (particles x output frames), estimated computing time, which bounds time
    (the ``exact`` scheme at 3000 unknowns takes seconds per step), and estimated
    peak memory (``runner.estimate_bytes``: pair lists, frames, the exact
    solutions' matrices), checked before anything large is allocated.

    Set by whoever runs the case: ``dustysph run --max-particles N --max-steps N
    --max-rows N --max-seconds N --max-memory N``, or the environment variables in
    ``ENV``; never by the case.  The defaults are far above every test of the paper
    (at most a few hundred particles, a few thousand steps, a few seconds) and far
    below what exhausts a laptop or an afternoon; memory defaults to MEMORY_FRACTION
    of this machine's (``machine_memory_mb``).
    """

    particles: int = 200_000
    steps: int = 1_000_000
    rows: int = 2_000_000
    seconds: int = 600
    memory: int = max(1, int(MEMORY_FRACTION * machine_memory_mb()))  # MB

    ENV = {"particles": "DUSTYSPH_MAX_PARTICLES", "steps": "DUSTYSPH_MAX_STEPS", "rows": "DUSTYSPH_MAX_ROWS",
           "seconds": "DUSTYSPH_MAX_SECONDS", "memory": "DUSTYSPH_MAX_MEMORY"}
    FLAGS = {"particles": "--max-particles", "steps": "--max-steps", "rows": "--max-rows",
             "seconds": "--max-seconds", "memory": "--max-memory"}
    WHAT = {"particles": "particles", "steps": "steps", "rows": "rows of particles.csv (particles x frames)",
            "seconds": "estimated seconds of computing (runner.estimate_seconds)",
            "memory": "estimated megabytes of memory at the peak (runner.estimate_bytes)"}
    # how the documentation states a default that depends on the machine
    DEFAULT_TEXT = {"memory": f"{MEMORY_FRACTION:.0%} of the machine's memory"}

    @classmethod
    def from_env(cls, environ=None, **given) -> "Limits":
        """Limits from explicit values (None: not given), else the environment, else the defaults."""
        environ = os.environ if environ is None else environ
        values = {}
        for name, var in cls.ENV.items():
            if given.get(name) is not None:
                values[name] = _positive(given[name], cls.FLAGS[name])
            elif environ.get(var, "").strip():
                values[name] = _positive(environ[var], var)
        return cls(**values)

    def _raise(self, key: str, what: str, value: int, name: str) -> None:
        limit = getattr(self, name)
        if value > limit:
            raise CaseError(key, f"asks for {what} = {value}, more than the limit {limit} "
                                 f"(raise it with {self.FLAGS[name]} or {self.ENV[name]})")

    def check(self, n_particles: int, steps: int, every: int, key_n: str = "gas.n",
              key_steps: str = "time.steps") -> None:
        """Refuse counts beyond the limits; the error names the case key that sets them."""
        self._raise(key_n, "particles", n_particles, "particles")
        self._raise(key_steps, "steps", steps, "steps")
        frames = steps // every + 2
        self._raise("output.every", f"output rows ({n_particles} particles x {frames} frames)",
                    n_particles * frames, "rows")

    def check_seconds(self, seconds: float, key: str) -> None:
        """Refuse a run whose estimated computing time is beyond the limit; ``key`` is what dominates it."""
        if seconds > self.seconds:
            raise CaseError(key, f"asks for about {seconds:.3g} s of computing (estimated), more than the limit "
                                 f"{self.seconds} s (raise it with {self.FLAGS['seconds']} or {self.ENV['seconds']})")

    def check_memory(self, n_bytes: float, key: str) -> None:
        """Refuse a run whose estimated peak memory is beyond the limit; ``key`` is what dominates it."""
        from .memory import megabytes

        if n_bytes > self.memory * 1e6:
            raise CaseError(key, f"asks for about {megabytes(n_bytes)} of memory (estimated peak), more than the "
                                 f"limit {self.memory} MB (raise it with {self.FLAGS['memory']} or {self.ENV['memory']})")

    def check_document(self, doc: dict) -> None:
        """The counts a resolved document states (scenes size their phases by gas.n and dust.n).

        In 2D and 3D gas.n and dust.n count particles per side (of the longest side), so a phase has at
        most n^dim particles: that bound is checked before anything is allocated, and so is the memory
        the outputs alone need (``memory.output_bytes``: the frames in memory and every frame's own bytes;
        the particles themselves are built only after it; ``runner.check_setup`` then checks the whole
        estimate before any pair list).
        """
        from . import memory

        dim = doc["domain"]["dim"]
        n_g, n_d = doc["gas"]["n"] ** dim, sum(sp["n"] ** dim for sp in species(doc))
        t = doc["time"]
        key_steps = "time.steps" if t["steps"] is not None else "time.t_end"
        steps = t["steps"]
        if steps is None and t["dt"] is not None:
            steps = step_count(t["t_end"], t["dt"])
        key_n = "gas.n" if n_g >= n_d else "dust.n"
        self.check(n_g + n_d, steps or 0, doc["output"]["every"], key_n=key_n, key_steps=key_steps)
        frames = (steps or 0) // doc["output"]["every"] + 2
        held = memory.frame_bytes(memory.FRAMES_HELD * (n_g + n_d), dim)
        self.check_memory(memory.BASE_BYTES["numpy"] + memory.output_bytes(n_g + n_d, frames, dim),
                          "output.every" if memory.FRAME_BYTES * frames > held else key_n)


def _positive(value, name: str) -> int:
    try:
        n = int(str(value).strip())
    except ValueError:
        raise CaseError(name, f"must be a positive integer, got {_short(value)}") from None
    if n < 1:
        raise CaseError(name, f"must be a positive integer, got {n}")
    return n


def load_case(path: str | Path, overrides: list[str] | tuple | dict = (), limits: Limits | None = None) -> Case:
    """Read, override (``--set``) and validate a case file.

    ``overrides`` are ``"key=value"`` strings, or a dict {key: value} (values
    are written out and read back as YAML scalars, exactly like ``--set``;
    None clears a key back to its default).  Raises
    :class:`CaseError` naming the key.  The Snakefile calls this at parse time
    for every case and variant it will run, so a bad variant stops the
    workflow before any job starts.
    """
    doc = _species_form(read_case_file(path))
    if isinstance(overrides, dict):
        overrides = [f"{k}={'' if v is None else v}" for k, v in overrides.items()]  # None: back to the default
    for assignment in overrides:
        apply_override(doc, assignment)
    return validate(doc, source=str(path), limits=limits)
