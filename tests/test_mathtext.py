"""dustysph.mathtext: the report's inline maths ($...$) as Typst maths (PDF) and MathML (HTML), and
the fixture report carrying it into both."""

import re
import shutil
import unicodedata
from pathlib import Path

import pytest

from dustysph import mathtext

REPO = Path(__file__).resolve().parents[1]
FIXTURE = REPO / "tests" / "data" / "report"

from report_module import build  # noqa: E402  (report/build.py, loaded once)


@pytest.mark.parametrize("tex, typst", [
    (r"t_\mathrm{s}", 't_"s"'),
    (r"e^{-t/\tau}", r"e^(- t \/ tau)"),            # a LaTeX / is a slash, not a Typst fraction
    (r"\hat\rho_\mathrm{d}", 'hat(rho)_"d"'),
    (r"\hat{\rho}_a", "hat(rho)_a"),
    (r"e^{ikx}", "e^(i k x)"),                       # three variables, not Typst's one name "ikx"
    (r"h/(c\,t_\mathrm{s})", r'h \/ \( c thin t_"s" \)'),
    (r"\Delta v_0", "Delta v_0"),
    (r"\theta_{aj}", "theta_(a j)"),
    (r"\frac{1}{2} K", "(1)/(2) K"),
    (r"10^{-13}", "10^(- 13)"),
    (r"0.1 \times \omega \approx \epsilon", "0.1 times omega approx epsilon.alt"),
    (r"\bar v \sim \sqrt{c^2}", "macron(v) tilde.op sqrt(c^2)"),
    (r"\text{N s}", '"N s"'),
    (r"c\,\mathrm{d}t/h", 'c thin"d"t \\/ h'),    # no space beside an upright string: Typst would print it
    (r"\sum m|v| + |r||v|", "sum m|v|+|r| |v|"),  # nor beside a bar (spaced bars print spaced); || is ‖
])
def test_each_form_of_the_subset_becomes_typst_maths(tex, typst):
    assert mathtext.to_typst(tex) == typst


@pytest.mark.parametrize("tex, inside", [
    (r"t_\mathrm{s}", "<mtext>s</mtext>"),    # upright: a one-letter <mi> would be italic
    (r"e^{-t/\tau}", "&#x003C4;"),
    (r"\hat\rho_\mathrm{d}", "<mover"),
])
def test_each_form_becomes_mathml(tex, inside):
    mathml = mathtext.to_mathml(tex)
    assert mathml.startswith("<math ") and mathml.endswith("</math>") and inside in mathml


def test_every_command_of_the_table_converts_both_ways(tmp_path):
    import typst

    formulas = []
    for cmd in mathtext.COMMANDS:
        tex = (f"\\{cmd}{{x}}{{y}}" if cmd == "frac" else f"\\{cmd}{{x}}" if cmd in mathtext.ACCENTS
               or cmd in mathtext.UPRIGHT else f"\\{cmd}")
        assert mathtext.to_mathml(tex).startswith("<math")
        formulas.append(mathtext.to_typst(tex))
    source = tmp_path / "all.typ"  # Typst knows every name the table gives (an unknown one fails to compile)
    source.write_text("".join(f"${f}$\n\n" for f in formulas), encoding="utf-8")
    assert typst.compile(str(source)).startswith(b"%PDF-")


@pytest.mark.parametrize("tex, expected", [
    (r"t_\foo", r"unknown command \foo in '$t_\foo$'"),
    (r"x_{a", "a '{' never closed"),
    (r"^2", "'^' with nothing before it"),
    (r"\mathrm{\tau}", r"a command inside \mathrm{...}"),
])
def test_outside_the_subset_is_an_error_naming_the_formula(tex, expected):
    with pytest.raises(mathtext.MathError, match=re.escape(expected)):
        mathtext.to_typst(tex)
    with pytest.raises(mathtext.MathError):
        mathtext.to_mathml(tex)


def test_prose_splits_from_maths_and_a_literal_dollar_is_escaped():
    assert mathtext.split_maths(r"costs \$5; $x_a$ and $y$.") == ["costs $5; ", "x_a", " and ", "y", "."]
    with pytest.raises(mathtext.MathError, match="unpaired"):
        mathtext.split_maths("costs $5")


def _build(data: Path, out: Path) -> int:
    return build.main(["--manifest", str(data / "report.yaml"), "--claims", str(data / "claims.yaml"),
                       "--metrics", str(data / "metrics"), "--provenance", str(data / "provenance.json"),
                       "--root", str(data), "--html", str(out / "r.html"), "--pdf", str(out / "r.pdf"),
                       "--build-dir", str(out / "build")])


def test_the_fixture_report_shows_its_maths_in_both_formats(tmp_path):
    pdfium = pytest.importorskip("pypdfium2")
    assert _build(FIXTURE, tmp_path) == 0
    html = (tmp_path / "r.html").read_text(encoding="utf-8")
    assert html.count("<math ") >= 2 and r"\tau" not in html and "$t_" not in html
    typ = (tmp_path / "build" / "r.typ").read_text(encoding="utf-8")
    assert '$t_"s"$ the stopping time' in typ
    doc = pdfium.PdfDocument(str(tmp_path / "r.pdf"))
    text = unicodedata.normalize("NFKC", "".join(doc[i].get_textpage().get_text_range() for i in range(len(doc))))
    assert re.search(r"with\s*t\s*s\s*the stopping time", text)   # Typst's italic 𝑡 reads as t
    assert re.search(r"e\s*−\s*t\s*/\s*τ", text)


def test_a_formula_outside_the_subset_stops_the_build_naming_the_text(tmp_path, capsys):
    data = tmp_path / "data"
    shutil.copytree(FIXTURE, data)
    manifest = data / "report.yaml"
    manifest.write_text(manifest.read_text(encoding="utf-8").replace("$t_\\mathrm{s}$", "$t_\\mathbf{s}$"),
                        encoding="utf-8")
    assert _build(data, tmp_path / "out") == 2
    err = capsys.readouterr().err
    assert err.startswith("error: section 'drag-one-particle' paragraph 1: unknown command \\mathbf in '$t_\\mathbf{s}$'")
    assert err.count("\n") == 1 and not (tmp_path / "out" / "r.html").exists()


# ---------------------------------------------------------------- the report's own texts

_PLACEHOLDER = re.compile(r"\{\{.*?\}\}|\{%.*?%\}", re.S)  # a Jinja expression: rendered before the maths is split
_CODE_SPAN = re.compile(r"`[^`\n]+`")                      # code: the builder sets it as it is, no maths
_UNITS = re.compile(r"\[(?:mass|length|time|[/²³ ])+\]")    # a unit in brackets ([mass/length²]) is text
# ASCII (or Unicode) maths outside $...$: a letter with an underscore subscript (t_s, ρ_g, v_j; not an
# identifier such as rest_v_gas), any ^ (e^(-t/τ), h^2, 10^-4), a Greek letter, a super- or subscript after
# a letter (h², Δv₀, tₛ; 10⁻⁴ after a digit is a number), dt or c0 as words, and K or N (2N, N/2) as a word
# of their own: the symbols the report's texts always set as maths.
_ASCII_MATHS = re.compile(r"(?<![\w.])(?:[A-Za-zα-ωΑ-Ω]\u0302?|rho|theta|tau|eta|lambda|Delta)_(?:\{|[A-Za-z0-9]+(?![\w.]))"
                          r"|\^|[α-ωΑ-Ωϑϕϵ]"
                          r"|(?<=[A-Za-z)\u0302])[⁰¹²³⁴⁵⁶⁷⁸⁹⁻ⁿ₀₁₂₃₄₅₆₇₈₉ₛₐⱼₖ]|\b(?:dt|c0)\b"
                          r"|(?<![\w.'’-])\d*[KN](?![\w'’-])")
# In a text the code writes, a metric reference (robustness_waves.waves.c_ours@h_plus) or a variation's
# key (dt_quarter) names a file's entry: an identifier, not maths.
_IDENTIFIER = re.compile(r"(?<![\w.])[A-Za-z_][\w-]*(?:\.[\w@\[\]-]+)+|\b[a-z0-9]+(?:_[a-z0-9]+)+\b")


def report_texts():
    """(where, text) for every text the report prints through its inline markup: the introduction and
    each section's paragraphs and captions (report.yaml with the declared studies' report blocks), the
    claims' fields the cards show (statement, the paper's text, tolerance_why, note, the counterfactual's
    and the evidence's choice, the model's name and statement, robustness: none) and the fields
    claims.csv carries (theory_from), and the table notes."""
    from dustysph.claims import load_claims, load_yaml

    manifest = build.expand_includes(load_yaml(REPO / "report" / "report.yaml"), REPO / "report" / "report.yaml")
    for i, text in enumerate(manifest["introduction"]):
        yield f"introduction {i + 1}", text
    for s in manifest["sections"]:
        for i, text in enumerate(s.get("paragraphs", [])):
            yield f"section {s['id']} paragraph {i + 1}", text
        for kind in ("figures", "tables"):
            for i, item in enumerate(s.get(kind, [])):
                yield f"section {s['id']} {kind[:-1]} {i + 1}", item["caption"]
    for row in load_claims(REPO / "report" / "claims"):
        cid = row["id"]
        fields = {"statement": row["statement"], "paper": row["paper"]["text"], "tolerance_why": row["tolerance_why"],
                  "note": row.get("note"), "counterfactual": row.get("counterfactual", {}).get("choice"),
                  "model": row.get("model", {}).get("name"), "model statement": row.get("model", {}).get("statement"),
                  "robustness": row["robustness"].get("none"),
                  **{f"theory_from {k}": v for k, v in row.get("theory_from", {}).items()},
                  **{f"evidence {i + 1}": e["choice"] for i, e in enumerate(row.get("evidence", []))}}
        for name, text in fields.items():
            if text is not None:
                yield f"claim {cid} {name}", text
    layout = build.load_layout(REPO / "report" / "tables.yaml")
    for path, spec in layout["tables"].items():
        if "note" in spec:
            yield f"table {path} note", spec["note"]


def maths_problems(text: str, generated: bool = False) -> list[str]:
    """What is wrong with the maths of one report text: a formula that does not convert to Typst or
    MathML, maths left as ASCII outside $...$, or an emphasis *...* that a formula cuts in two (the
    builder splits the maths first: its asterisks would print). ``generated``: a text the code writes,
    whose identifiers (metric references, variation keys) are no maths."""
    text = _CODE_SPAN.sub("`code`", _PLACEHOLDER.sub("1.5", text))
    try:
        pieces = mathtext.split_maths(text)
    except mathtext.MathError as e:
        return [str(e)]
    found = []
    for formula in pieces[1::2]:
        try:
            mathtext.to_typst(formula)
            mathtext.to_mathml(formula)
        except Exception as e:  # noqa: BLE001 - latex2mathml's own errors too
            found.append(f"${formula}$: {e}")
    prose = " ".join(_UNITS.sub("", _CODE_SPAN.sub("", p)) for p in pieces[0::2])
    if generated:
        prose = _IDENTIFIER.sub("id", prose)
    found += [f"ASCII maths {m.group()!r} in '...{prose[max(0, m.start() - 20):m.end() + 20]}...'"
              for m in _ASCII_MATHS.finditer(prose)]
    whole = len(build._EMPHASIS.findall(_CODE_SPAN.sub("", re.sub(r"(?<!\\)\$(?:[^$\\]|\\.)+?\$", "x", text))))
    if sum(len(build._EMPHASIS.findall(_CODE_SPAN.sub("", p))) for p in pieces[0::2]) != whole:
        found.append("a formula inside *...* (close the emphasis before it: *The* $\\eta$ *clipping*)")
    return found


def test_every_text_of_the_report_writes_its_maths_as_maths():
    found = [f"{where}: {p}" for where, text in report_texts() for p in maths_problems(text)]
    assert not found, f"{len(found)} problems:\n" + "\n".join(found[:40])


def test_titles_and_table_headers_write_their_maths_as_maths():
    """The builder prints section titles and table headers through the same maths path as the texts
    ($\\Delta V$ in a title, $h/(c\\,t_\\mathrm{s})$ in a header): held to the same check."""
    from dustysph.claims import load_yaml

    manifest = build.expand_includes(load_yaml(REPO / "report" / "report.yaml"), REPO / "report" / "report.yaml")
    layout = build.load_layout(REPO / "report" / "tables.yaml")
    texts = [manifest["title"], *(s["title"] for s in manifest["sections"]), *layout["headers"].values(),
             *(h for spec in layout["tables"].values() for h in spec.get("headers", {}).values())]
    found = [f"{t!r}: {p}" for t in texts for p in maths_problems(t)]
    assert len(texts) > 100 and not found, "\n".join(found[:40])
    assert sum(mathtext.has_maths(t) for t in texts) > 50  # they do carry maths (3 titles, 60-odd headers)


# ---------------------------------------------------------------- the texts the code writes

def generated_texts():
    """(where, text) for every text the code writes that the report prints, from the sources that make
    them (no results needed): the variations' labels (dustysph.studies.variations and each declaration's
    robustness labels), the choices' symbols, the convergence column's forms, the figures' texts of the
    declarations, and the columns the claims engine writes for the claims of the fixture report (the
    fixture's own texts are test data, not the report's)."""
    import yaml

    from dustysph import claims as cl
    from dustysph.studies import variations

    for key, label in variations.LABELS.items():
        yield f"variations.LABELS {key}", label
    for path in sorted((REPO / "workflow" / "studies").glob("*.yaml")):
        decl = yaml.safe_load(path.read_text(encoding="utf-8"))
        for key, label in (decl.get("robustness") or {}).get("labels", {}).items():
            yield f"{path.name} robustness label {key}", label
        for name, spec in (decl.get("figures") or {}).items():
            for key in ("xlabel", "ylabel", "title"):
                if key in spec:
                    yield f"{path.name} figure {name} {key}", spec[key]
            for key, label in spec.get("labels", {}).items():
                yield f"{path.name} figure {name} label {key}", label
    for key, (_, entry) in cl.load_choices().entries.items():
        if "symbol" in entry:
            yield f"choices {key} symbol", entry["symbol"]
    for axis in ("dt", "N"):
        for levels in ([1.0, 1.1], [1.0, 1.0], [1.0, 0.5, 0.75, 0.6, 0.62], [1.0, 0.5, 0.5]):
            yield f"convergence_text {axis} {levels}", cl.convergence_text(axis, levels)
    for r in cl.evaluate(cl.load_claims(FIXTURE / "claims.yaml"), FIXTURE / "metrics"):
        for name in ("robustness", "convergence", "scans", "holds_for"):  # the claims engine's own words
            if getattr(r, name):
                yield f"fixture claim {r.id} {name}", getattr(r, name)


# claims.csv's columns of text the code writes or carries from the claims files (the others are ids,
# numbers, verdicts and keywords)
CSV_TEXT_COLUMNS = ("statement", "paper_text", "note", "tolerance_why", "counterfactual", "model", "robustness",
                    "convergence", "evidence", "scans", "holds_for", "theory_from")
RESULTS = REPO / "results"


def test_every_text_the_code_writes_writes_its_maths_as_maths():
    texts = list(generated_texts())
    found = [f"{where}: {p}" for where, text in texts for p in maths_problems(text, generated=True)]
    assert len(texts) > 150 and not found, f"{len(found)} problems:\n" + "\n".join(found[:40])
    assert sum(mathtext.has_maths(t) for _, t in texts) > 100


def _strings(node, where):
    if isinstance(node, str):
        yield where, node
    elif isinstance(node, dict):
        for k, v in node.items():
            yield from _strings(v, f"{where}.{k}")
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _strings(v, f"{where}[{i}]")


@pytest.mark.skipif(not (RESULTS / "claims.csv").is_file(), reason="no results/claims.csv (run the workflow)")
def test_the_built_verdicts_and_metrics_write_their_maths_as_maths():
    """The texts of a built results/ folder: claims.csv's text columns (its labels, where a verdict holds,
    its convergence orders, the notes that quote the metrics), every string of the metrics files (the
    places a largest deviation is, the reasons a value is unmeasured, the variations' labels) and the
    text cells of the tables the report shows."""
    import csv
    import json

    from dustysph.claims import load_yaml

    texts = [(f"claims.csv {row['id']} {name}", row[name])
             for row in csv.DictReader((RESULTS / "claims.csv").open(encoding="utf-8"))
             for name in CSV_TEXT_COLUMNS if row.get(name)]
    for path in sorted((RESULTS / "metrics").glob("*.json")):
        texts += list(_strings(json.loads(path.read_text(encoding="utf-8")), path.name))
    manifest = build.expand_includes(load_yaml(REPO / "report" / "report.yaml"), REPO / "report" / "report.yaml")
    for table in (t["path"] for s in manifest["sections"] for t in s.get("tables", [])):
        if (REPO / table).is_file():
            rows = list(csv.reader((REPO / table).open(encoding="utf-8")))
            texts += [(f"{table} {rows[0][j]}", c) for r in rows[1:] for j, c in enumerate(r)
                      if c and not build._is_number(c)]
    distinct = {t: where for where, t in texts}
    found = [f"{where}: {p}" for t, where in distinct.items() for p in maths_problems(t, generated=True)]
    assert not found, f"{len(found)} problems:\n" + "\n".join(found[:40])


@pytest.mark.skipif(not list((RESULTS / "figures").glob("*.svg")), reason="no results/figures (run the workflow)")
def test_the_figures_set_their_maths_with_mathtext():
    """A figure's text set as plain text (one SVG <text> of the whole string; mathtext sets a formula
    glyph by glyph, in <tspan>s) holds no ASCII maths: its symbols are in $...$ for matplotlib's mathtext."""
    import html

    found, plain, maths = [], 0, 0
    for path in sorted((RESULTS / "figures").glob("*.svg")):
        for m in re.finditer(r"<text\b[^>]*>(.*?)</text>", path.read_text(encoding="utf-8"), re.S):
            if "<tspan" in m.group(1):
                maths += 1
                continue
            text = html.unescape(m.group(1)).strip()
            plain += 1
            found += [f"{path.name}: {text!r}: {p}" for p in maths_problems(text.replace("$", "\\$"), generated=True)]
    assert not found, f"{len(found)} problems:\n" + "\n".join(found[:40])
    assert maths > 0 and plain > 0


@pytest.mark.parametrize("text", [
    "the stopping time t_s", "θ_d = 0.01", "$\\theta_\\mathrm{d}$ and rho_g", "relaxes as e^(-t/τ)", "h^2",
    "at 10^-4", "the η clipping", "h² and", "Δv₀ away", "a step dt/t_s", "c0 = 1", "$t_\\foo$",
    "*The $\\eta$ clipping of the drag.*", "at $t = 1", "2N: reproduced", "largest at K = 0.1", "N/2 at $\\mathrm{d}t/2$",
])
def test_the_maths_check_finds_ascii_maths_and_bad_formulas(text):
    assert maths_problems(text)


@pytest.mark.parametrize("text", [
    "the stopping time $t_\\mathrm{s}$ and {{ m.dustybox.d1_lattice_rest_paper__summed_rate | fmt(4) }}",
    "*The* $\\eta$ *clipping of the drag.* at 10⁻⁴ on 32² lattices",
    "drag.eta2 in `drag.eta2: 1e-6` and results/tables/sedimentation_runs.csv, [mass/length²]",
    "$\\Delta V$ = (7.6) = {{ m.sedimentation.kynch_delta_v | fmt(4) }} for $\\theta_\\mathrm{d}$ = 0.001",
    "Table I, the paper's A and B, the 2D glass", "$2N$: reproduced; $h/\\Delta x + 0.1$: not reproduced",
])
def test_the_maths_check_passes_maths_and_prose(text):
    assert maths_problems(text) == []


def test_a_generated_text_may_name_identifiers():
    text = "robustness_waves.waves.c_ours@h_minus unmeasured: not rerun under $N/2$; dt_quarter: too costly"
    assert maths_problems(text, generated=True) == [] and maths_problems(text)  # an identifier, not maths


# ---------------------------------------------------------------- the same formulas as plain text

@pytest.mark.parametrize("text, plain", [
    (r"$h/\Delta x \in \{1, 1.2\}$", "h/Δx ∈ {1, 1.2}"),
    (r"$\mathrm{d}t$: $p$ = 2.01 (5 levels; differences change sign at $p_2$)",
     "dt: p = 2.01 (5 levels; differences change sign at p₂)"),
    (r"$h/\Delta x - 0.1$ and $2\,\mathrm{d}t$ and $N/2$", "h/Δx − 0.1 and 2\u2009dt and N/2"),  # \, a thin space
    (r"$t_\mathrm{s}$, $\theta_\mathrm{g}$, $e^{-t/\tau}$, $10^{-13}$", "tₛ, θ_g, e^(−t/τ), 10⁻¹³"),
    (r"$\hat\rho_\mathrm{d}$, $|v_\mathrm{SPH}/v_\mathrm{exact} - 1|$", "ρ̂_d, |v_SPH/v_exact − 1|"),
    (r"$\frac{1}{2} K$, $(b/2) \coth(b/2)$, $\sqrt{c^2}$", "1/2 K, (b/2) coth(b/2), √(c²)"),
    (r"costs \$5 at $x \le 1$", "costs $5 at x ≤ 1"),
])
def test_a_formula_reads_as_plain_text(text, plain):
    assert mathtext.plain(text) == plain


def test_every_command_of_the_table_reads_as_plain_text():
    for cmd in mathtext.COMMANDS:
        tex = (f"\\{cmd}{{x}}{{y}}" if cmd == "frac" else f"\\{cmd}{{x}}" if cmd in mathtext.ACCENTS
               or cmd in mathtext.UPRIGHT else f"\\{cmd}")
        assert "\\" not in mathtext.formula_plain(tex).replace("\\$", ""), cmd
    with pytest.raises(mathtext.MathError, match=r"unknown command \\foo"):
        mathtext.plain(r"$t_\foo$")


def test_matplotlib_takes_every_formula_of_the_subset():
    from matplotlib.mathtext import MathTextParser

    parser = MathTextParser("path")
    for cmd in mathtext.COMMANDS:
        tex = (f"\\{cmd}{{x}}{{y}}" if cmd == "frac" else f"\\{cmd}{{x}}" if cmd in mathtext.ACCENTS
               or cmd in mathtext.UPRIGHT else f"\\{cmd}")
        parser.parse(mathtext.to_matplotlib(f"${tex}$"))  # \le and \ge as \leq and \geq
