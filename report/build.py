"""Build the dustysph report, HTML and PDF, from generated files only.

Inputs: a manifest (title, introduction and sections, whose paragraphs are
Jinja2 templates over the metrics ``m['study']['key']``), the claims file, the
metrics directory and the workflow's provenance JSON. Every number in the
text is read from those files. Outputs are written atomically; the PDF is
compiled by the Typst compiler in the ``typst`` wheel, with its bundled fonts
only and no document date, so equal inputs give byte-identical files.

Usage::

    python report/build.py --manifest report/report.yaml --claims report/claims.yaml \
        --metrics results/metrics --provenance results/provenance.json \
        --html report/dustysph.html --pdf report/dustysph.pdf \
        [--root .] [--build-dir report/build]

Bad input (a missing file, bad YAML, a missing metric, ...) exits with status
2 and one ``error: ...`` line on stderr, leaving no output behind.
"""

from __future__ import annotations

import argparse
import base64
import csv
import io
import json
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

import jinja2
import typst
from markupsafe import Markup, escape

from dustysph.claims import (SLUG, VERDICTS, ClaimResult, ClaimsError, evaluate, load_claims,
                             load_metrics, load_yaml, validate, write_atomic)
from dustysph.claims import fmt as claims_fmt

TEMPLATES = Path(__file__).resolve().parent / "templates"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

_CAPTIONED = {
    "type": "object", "additionalProperties": False, "required": ["path", "caption"],
    "properties": {"path": {"type": "string", "minLength": 1}, "caption": {"type": "string"}},
}
_TEXTS = {"type": "array", "items": {"type": "string"}}
MANIFEST_SCHEMA = {
    "type": "object", "additionalProperties": False,
    "required": ["title", "introduction", "sections"],
    "properties": {
        "title": {"type": "string", "minLength": 1},
        "introduction": _TEXTS,
        "sections": {"type": "array", "items": {
            "type": "object", "additionalProperties": False, "required": ["id", "title"],
            "properties": {
                "id": {"type": "string", "pattern": SLUG},
                "title": {"type": "string", "minLength": 1},
                "paragraphs": _TEXTS,
                "figures": {"type": "array", "items": _CAPTIONED},
                "tables": {"type": "array", "items": _CAPTIONED},
            },
        }},
    },
}


class BuildError(Exception):
    """Input the report cannot be built from."""


# ---------------------------------------------------------------- numbers in text

def fmt(x, sig: int = 3) -> str:
    """``x`` to ``sig`` significant figures: 0.000123, 0.700, 1.23×10⁶ (``dustysph.claims.fmt``,
    which the claims' notes use too)."""
    if isinstance(x, jinja2.Undefined):
        x._fail_with_undefined_error()
    return claims_fmt(x, sig)


def num(x, sig: int = 4) -> str:
    """A table cell: ``fmt`` to 4 figures, a dash for no value."""
    return "—" if x is None else fmt(x, sig)


def given(x) -> str:
    """A number typed in the claims file (paper value, tolerance), in short %g form."""
    return "—" if x is None else f"{x:g}"


class Metrics(dict):
    """All metrics, {study: Study}; a missing study or key fails loudly."""


class Study(dict):
    """One study's metrics, {key: value}, knowing its own name for error messages."""

    def __init__(self, name: str, values: dict):
        super().__init__(values)
        self.study_name = name


class MetricUndefined(jinja2.StrictUndefined):
    """StrictUndefined whose message names the missing study or metric."""

    @property
    def _undefined_message(self) -> str:
        obj, name = self._undefined_obj, self._undefined_name
        if isinstance(obj, Study):
            return f"no metric '{obj.study_name}.{name}'"
        if isinstance(obj, Metrics):
            return f"no metrics file for study '{name}'"
        return super()._undefined_message


# Booleans print as in the JSON files (true/false), not as Python's True/False.
_TEXT_ENV = jinja2.Environment(undefined=MetricUndefined, autoescape=False,
                               finalize=lambda v: str(v).lower() if isinstance(v, bool) else v)
_TEXT_ENV.filters["fmt"] = fmt


def render_text(template: str, context: dict, where: str) -> str:
    """Render one manifest text (a Jinja2 template); whitespace collapses."""
    try:
        text = _TEXT_ENV.from_string(template).render(**context)
    except (jinja2.TemplateError, TypeError, ValueError) as e:
        raise BuildError(f"{where}: {getattr(e, 'message', None) or e}") from None
    return " ".join(text.split())


# ---------------------------------------------------------------- document model

@dataclass
class Figure:
    number: int
    name: str  # file name inside the Typst build directory
    caption: str
    png: bytes


@dataclass
class Table:
    number: int
    caption: str
    header: list[str]
    rows: list[list[str]]


@dataclass
class Section:
    number: int
    id: str
    title: str
    paragraphs: list[str]
    figures: list[Figure] = field(default_factory=list)
    tables: list[Table] = field(default_factory=list)
    claims: list[ClaimResult] = field(default_factory=list)

    @property
    def counts(self) -> dict[str, int]:
        return {v: sum(c.verdict == v for c in self.claims) for v in VERDICTS}


@dataclass
class Report:
    title: str
    introduction: list[str]
    sections: list[Section]
    provenance: list[tuple[str, str]]

    @property
    def figures(self) -> list[Figure]:
        return [f for s in self.sections for f in s.figures]

    @property
    def counts(self) -> dict[str, int]:
        return {v: sum(s.counts[v] for s in self.sections) for v in VERDICTS}


def _read(path: Path, what: str) -> bytes:
    try:
        return path.read_bytes()
    except OSError as e:
        raise BuildError(f"{what} {path}: {e.strerror or e}") from None


def read_csv_table(path: Path) -> tuple[list[str], list[list[str]]]:
    """Header and rows of a CSV file, cells as written."""
    try:
        rows = list(csv.reader(io.StringIO(_read(path, "table").decode("utf-8"))))
    except (UnicodeDecodeError, csv.Error) as e:
        raise BuildError(f"table {path}: {e}") from None
    if not rows:
        raise BuildError(f"table {path}: empty file")
    return rows[0], rows[1:]


def flatten(obj, prefix: str = "") -> list[tuple[str, str]]:
    """Nested JSON as (dotted key, value) rows, in file order."""
    if isinstance(obj, dict) and obj:
        return [row for k, v in obj.items() for row in flatten(v, f"{prefix}.{k}" if prefix else str(k))]
    if isinstance(obj, list) and obj:
        return [row for i, v in enumerate(obj) for row in flatten(v, f"{prefix}[{i}]")]
    return [(prefix, obj if isinstance(obj, str) else json.dumps(obj))]


def load_provenance(path: Path) -> list[tuple[str, str]]:
    try:
        data = json.loads(_read(path, "provenance").decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise BuildError(f"provenance {path}: invalid JSON: {e}") from None
    if not isinstance(data, dict):
        raise BuildError(f"provenance {path}: must be a JSON object")
    return flatten(data)


def expand_includes(manifest, manifest_path: Path):
    """Replace each ``{include: FILE}`` entry of ``sections`` by the list of sections in FILE.

    Each topic keeps its sections in report/sections/<topic>.yaml; the
    manifest only orders them.
    """
    if not isinstance(manifest, dict) or not isinstance(manifest.get("sections"), list):
        return manifest
    out = []
    for entry in manifest["sections"]:
        if isinstance(entry, dict) and set(entry) == {"include"}:
            path = manifest_path.parent / str(entry["include"])
            included = load_yaml(path)
            if not isinstance(included, list):
                raise BuildError(f"{path}: must hold a list of sections")
            out.extend(included)
        else:
            out.append(entry)
    return {**manifest, "sections": out}


def assemble(manifest_path, claims_path, metrics_dir, provenance_path, root=".") -> Report:
    """Read every input and render the manifest's texts: the format-free report."""
    root = Path(root)
    manifest = expand_includes(load_yaml(manifest_path), Path(manifest_path))
    validate(manifest, MANIFEST_SCHEMA, str(manifest_path), "section")
    raw = load_metrics(metrics_dir)
    results = evaluate(load_claims(claims_path), raw)
    metrics = Metrics({name: Study(name, values) for name, values in raw.items()})
    context = {"m": metrics, "claims": {r.id: r for r in results}}

    ids = [s["id"] for s in manifest["sections"]]
    if len(set(ids)) != len(ids):
        raise BuildError(f"{manifest_path}: duplicate section id")
    for r in results:
        if r.section not in ids:
            raise BuildError(f"claim '{r.id}': section '{r.section}' is not in {manifest_path}")

    intro = [render_text(t, context, f"introduction paragraph {i + 1}")
             for i, t in enumerate(manifest["introduction"])]
    sections, n_fig, n_tab = [], 0, 0
    for number, spec in enumerate(manifest["sections"], start=1):
        sid = spec["id"]
        section = Section(number, sid, spec["title"],
                          [render_text(t, context, f"section '{sid}' paragraph {i + 1}")
                           for i, t in enumerate(spec.get("paragraphs", []))],
                          claims=[r for r in results if r.section == sid])
        for fig in spec.get("figures", []):
            png = _read(root / fig["path"], "figure")
            if not png.startswith(PNG_SIGNATURE):
                raise BuildError(f"figure {root / fig['path']}: not a PNG file")
            n_fig += 1
            section.figures.append(Figure(n_fig, f"figure-{n_fig:02d}.png",
                                          render_text(fig["caption"], context, f"section '{sid}' figure {n_fig}"),
                                          png))
        for tab in spec.get("tables", []):
            n_tab += 1
            header, rows = read_csv_table(root / tab["path"])
            section.tables.append(Table(n_tab, render_text(tab["caption"], context, f"section '{sid}' table {n_tab}"),
                                        header, rows))
        sections.append(section)
    return Report(manifest["title"], intro, sections, load_provenance(Path(provenance_path)))


# ---------------------------------------------------------------- HTML

_EMPHASIS = re.compile(r"\*([^*\n]+?)\*")


def _inline(text: str, escape, emph) -> str:
    """Escape plain text for a target, turning *word* into emphasis."""
    parts = _EMPHASIS.split(text)  # even indices plain, odd emphasised
    return "".join(emph(escape(p)) if i % 2 else escape(p) for i, p in enumerate(parts))


def render_html(report: Report) -> str:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), autoescape=True,
                             undefined=jinja2.StrictUndefined, trim_blocks=True, lstrip_blocks=True)
    env.filters.update(
        num=num, given=given,
        inline=lambda t: Markup(_inline(t, lambda s: str(escape(s)), lambda s: f"<em>{s}</em>")),
        b64=lambda b: base64.b64encode(b).decode("ascii"),
    )
    return env.get_template("report.html.j2").render(report=report, verdicts=VERDICTS)


# ---------------------------------------------------------------- Typst / PDF

_TYPST_SPECIAL = re.compile(r"([\\#*_`$<>@\[\]~=\-+/\"'])")


class TypstMarkup(str):
    """Text already in Typst markup; the template leaves it as it is."""


def typst_escape(text: str) -> str:
    """Plain text as Typst markup: every markup character backslash-escaped."""
    return _TYPST_SPECIAL.sub(r"\\\1", text)


def typst_string(text: str) -> TypstMarkup:
    """A Typst string literal (for code arguments such as file names)."""
    return TypstMarkup(json.dumps(text, ensure_ascii=False))


def render_typst(report: Report) -> str:
    # Every {{ }} output is escaped unless a filter has already made it markup.
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES), autoescape=False, undefined=jinja2.StrictUndefined,
        trim_blocks=True, lstrip_blocks=True,
        finalize=lambda v: v if isinstance(v, TypstMarkup) else typst_escape(str(v)))
    env.filters.update(
        num=lambda x, sig=4: TypstMarkup(typst_escape(num(x, sig))),
        given=lambda x: TypstMarkup(typst_escape(given(x))),
        inline=lambda t: TypstMarkup(_inline(t, typst_escape, lambda s: f"#emph[{s}];")),
        tstr=typst_string,
    )
    return env.get_template("report.typ.j2").render(report=report, verdicts=VERDICTS)


def compile_pdf(source: str, figures: list[Figure], build_dir: Path, stem: str) -> bytes:
    """Write the .typ file and figures into ``build_dir``; return the PDF bytes."""
    for fig in figures:
        write_atomic(build_dir / fig.name, fig.png)
    main = build_dir / f"{stem}.typ"
    write_atomic(main, source)
    try:
        pdf, warnings = typst.compile_with_warnings(
            str(main), root=str(build_dir), font_paths=[], ignore_system_fonts=True, format="pdf")
    except typst.TypstError as e:
        raise BuildError(f"typst ({main}): {e.message}") from None
    for w in warnings:
        print(f"warning: typst: {w.message}", file=sys.stderr)
    return pdf


# ---------------------------------------------------------------- entry point

def build(manifest, claims, metrics, provenance, html, pdf, root=".", build_dir=None) -> Report:
    """Build both outputs; neither is written unless both could be made."""
    html, pdf = Path(html), Path(pdf)
    report = assemble(manifest, claims, metrics, provenance, root)
    html_text = render_html(report)
    pdf_bytes = compile_pdf(render_typst(report), report.figures,
                            Path(build_dir) if build_dir else pdf.parent / "build", pdf.stem)
    write_atomic(html, html_text)
    write_atomic(pdf, pdf_bytes)
    return report


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python report/build.py", description=__doc__.split("\n")[0])
    parser.add_argument("--manifest", required=True, help="report manifest YAML")
    parser.add_argument("--claims", required=True, help="claims YAML file, or a directory of them")
    parser.add_argument("--metrics", required=True, help="directory of <study>.json metrics")
    parser.add_argument("--provenance", required=True, help="provenance JSON from the workflow")
    parser.add_argument("--html", required=True, help="HTML file to write")
    parser.add_argument("--pdf", required=True, help="PDF file to write")
    parser.add_argument("--root", default=".", help="base of the manifest's figure and table paths (default .)")
    parser.add_argument("--build-dir", help="where the .typ source goes (default: <pdf dir>/build)")
    args = parser.parse_args(argv)
    try:
        report = build(args.manifest, args.claims, args.metrics, args.provenance,
                       args.html, args.pdf, args.root, args.build_dir)
    except (BuildError, ClaimsError, OSError) as e:
        print("error: " + " ".join(str(e).split()), file=sys.stderr)
        return 2
    counts = report.counts
    print(f"wrote {args.html} and {args.pdf}: " + ", ".join(f"{n} {v}" for v, n in counts.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
