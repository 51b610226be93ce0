"""The case-key reference, generated from the schema (cases/README.md)."""

from __future__ import annotations

import json

from . import schema as schema_mod


def full_schema_json() -> str:
    from .scenes import SCENES

    doc = {name: schema_mod.build_schema(m.PARAMS) for name, m in sorted(SCENES.items())}
    return json.dumps(doc, indent=2, sort_keys=True) + "\n"


def _row(key, sub):
    typ = sub.get("type")
    typ = "/".join(typ) if isinstance(typ, list) else typ
    if "enum" in sub:
        typ = " \\| ".join(f"`{v}`" for v in sub["enum"])
    rng = []
    for k, sym in (("minimum", ">="), ("exclusiveMinimum", ">"), ("maximum", "<="), ("exclusiveMaximum", "<")):
        if k in sub:
            rng.append(f"{sym} {sub[k]}")
    default = sub.get("default", "(required)")
    default = "(none)" if default is None else default
    return f"| `{key}` | {typ} | `{default}` | {sub.get('units', '')} | {', '.join(rng)} | {sub['description']} |"


def _limits_and_paths() -> list[str]:
    from .config import CASE_SUFFIXES, MAX_CASE_BYTES, MAX_INT_DIGITS, Limits
    from .io import ALLOWED_UNDER_SYSTEM, MAX_NEW_DIRS, SYSTEM_DIRS

    rows = [f"| {Limits.WHAT[name]} | `{Limits.FLAGS[name]}` | `{Limits.ENV[name]}` | "
            f"{Limits.DEFAULT_TEXT.get(name) or format(getattr(Limits, name), ',')} |" for name in Limits.ENV]
    return [
        "## Numbers",
        "",
        "Case files and `--set` values are read as YAML 1.2 (core schema): `true`/`false`, `null`, decimal,",
        "`0o` octal and `0x` hexadecimal integers, floats with a dot or an exponent (`1e-3`), `.inf`, `.nan`.",
        "Everything else is text, so the YAML 1.1 forms `1:30` (base 60), `1_000`, `yes`/`on` or a date given",
        "for a number or a switch are type errors naming the key. An integer with a leading zero (`010`: 8 in",
        "YAML 1.1, 10 in YAML 1.2) is refused, and so are numbers no float holds: integers of more than",
        f"{MAX_INT_DIGITS} digits, NaN and infinities, and literals that underflow (`1e-400`) or would be",
        "subnormal. `time.t_end / time.dt` is rounded to the nearest whole number of steps, halves up.",
        "",
        "## Limits, paths and exit status",
        "",
        "A run is refused (exit 2, nothing computed) when it asks for more than a limit. The limits belong to",
        "whoever runs the case, never to the case: a command-line flag, else an environment variable, else the",
        "default. Output rows are particles x output frames (the size of particles.csv; the run keeps its frames",
        "on disk until it is written); the computing time is estimated from the particle, pair and step counts and the drag",
        "scheme (`runner.estimate_seconds`, for the compiled path and for the Python loop without numba), so",
        "that `check` refuses what would run for hours; the peak memory (in MB) from the same counts, the pairs",
        "counted without listing them (`runner.estimate_bytes`), before anything large is allocated.",
        "",
        "| limit | flag | environment | default |",
        "|---|---|---|---|",
        *rows,
        "",
        f"A case file is a regular file whose name ends in {' or '.join(CASE_SUFFIXES)} (a link is judged by its",
        f"own name), at most {MAX_CASE_BYTES:,} bytes.",
        "`--out` may be any directory you can write to (relative paths start at the working directory),",
        "except the filesystem root and the system directories",
        f"({', '.join(f'`{d}`' for d in SYSTEM_DIRS)}; except {', '.join(f'`{d}`' for d in ALLOWED_UNDER_SYSTEM)}),",
        "which are refused after symbolic links are resolved. Missing directories are created once, at the",
        f"start, at most {MAX_NEW_DIRS} levels deep; the run then opens the directory once and writes relative",
        "to it without following links, and locks it: a second run into the same directory at the same time",
        "is refused. `--allow-outside-project` is accepted and has no effect (it was needed before).",
        "",
        "Before anything is computed, a run is also refused when it cannot mean anything: a kernel wider",
        "than the domain, positions too far from 0 for floats to resolve the spacing, an unphysical initial",
        "state, drag or pressure with no pair to act on, coincident gas and dust with `drag.eta2: 0`, drag",
        "coefficients that overflow, or outputs whose names are taken by directories or that cannot fit on the",
        "disk.",
        "",
        "Exit status: 0 finished; 2 bad input (one line `error: KEY: problem` on stderr, nothing written; also",
        "when writing fails, e.g. a full disk, and then nothing is kept); 3 diverged or unphysical",
        "(particles.csv up to the last good step and summary.json with `diverged: true`, `diverged_step` and",
        "the reason are written: a diverged run is a result); 130 interrupted, 143 terminated (SIGTERM), with",
        "neither this run's nor the previous run's outputs left. Every file is written to a temporary name and",
        "renamed into place; summary.json, written last, marks a finished run and records the SHA-256 of its",
        "particles.csv, the resolved case, its hash and the provenance (git commit, versions). It is strict",
        "JSON: a figure that is not finite is `null`, with its reason under `<name>__unmeasured`.",
    ]


def case_reference_markdown() -> str:
    from .scenes import SCENES

    head = "| key | type | default | units | range | meaning |\n|---|---|---|---|---|---|"
    lines = [
        "# Case files",
        "",
        "<!-- generated by `dustysph schema --markdown > cases/README.md`; "
        "tests/test_hardening_docs.py checks it is current -->",
        "",
        "A case is a YAML file validated against one schema when it is loaded (by the CLI and by the",
        "Snakefile alike). Unknown keys, wrong types, values out of range, NaN or infinity, duplicate keys,",
        "YAML anchors/aliases and non-UTF-8 bytes are errors: `dustysph run` prints one line starting",
        "`error:` that names the key, exits with status 2 and writes nothing. Any key can be overridden",
        "on the command line by its dotted path: `dustysph run cases/two_streams.yaml --out DIR --set drag.K=1000`;",
        "`dustysph check CASE [--set ...]` validates without running. The Snakefile validates every case and",
        "variant it will run at parse time with the same code (`dustysph.config.load_case`).",
        "",
        *_limits_and_paths(),
        "",
        "## Keys common to every case",
        "",
        head,
    ]
    lines += [_row(k, s) for k, s in schema_mod.walk(schema_mod.BASE)]
    for name, module in sorted(SCENES.items()):
        dims = ", ".join(f"{d}D" for d in getattr(module, "DIMS", (1,)))
        lines += ["", f"## Scene `{name}`", "", (module.__doc__ or "").strip().splitlines()[0], "",
                  f"Runs in: {dims} (`domain.dim`).", ""]
        if module.PARAMS:
            lines += [head] + [_row(f"scene.{k}", s) for k, s in module.PARAMS.items()]
        else:
            lines.append("No scene-specific keys.")
    return "\n".join(lines) + "\n"
