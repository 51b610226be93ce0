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
# a letter (h², Δv₀, tₛ; 10⁻⁴ after a digit is a number), and dt or c0 as words.
_ASCII_MATHS = re.compile(r"(?<![\w.])(?:[A-Za-zα-ωΑ-Ω]\u0302?|rho|theta|tau|eta|lambda|Delta)_(?:\{|[A-Za-z0-9]+(?![\w.]))"
                          r"|\^|[α-ωΑ-Ωϑϕϵ]"
                          r"|(?<=[A-Za-z)\u0302])[⁰¹²³⁴⁵⁶⁷⁸⁹⁻ⁿ₀₁₂₃₄₅₆₇₈₉ₛₐⱼₖ]|\b(?:dt|c0)\b")


def report_texts():
    """(where, text, prose_only) for every text the report prints through its inline markup: the
    introduction and each section's paragraphs and captions (report.yaml with the declared studies'
    report blocks), the claims' fields the cards show (statement, the paper's text, tolerance_why, note,
    the counterfactual's and the evidence's choice, the model's name and statement, robustness: none)
    and the table notes. prose_only: a text the maths check below does not hold to the ASCII patterns
    (robustness: none, which sits in the robustness block)."""
    from dustysph.claims import load_claims, load_yaml

    manifest = build.expand_includes(load_yaml(REPO / "report" / "report.yaml"), REPO / "report" / "report.yaml")
    for i, text in enumerate(manifest["introduction"]):
        yield f"introduction {i + 1}", text, False
    for s in manifest["sections"]:
        for i, text in enumerate(s.get("paragraphs", [])):
            yield f"section {s['id']} paragraph {i + 1}", text, False
        for kind in ("figures", "tables"):
            for i, item in enumerate(s.get(kind, [])):
                yield f"section {s['id']} {kind[:-1]} {i + 1}", item["caption"], False
    for row in load_claims(REPO / "report" / "claims"):
        cid = row["id"]
        fields = {"statement": row["statement"], "paper": row["paper"]["text"], "tolerance_why": row["tolerance_why"],
                  "note": row.get("note"), "counterfactual": row.get("counterfactual", {}).get("choice"),
                  "model": row.get("model", {}).get("name"), "model statement": row.get("model", {}).get("statement"),
                  **{f"evidence {i + 1}": e["choice"] for i, e in enumerate(row.get("evidence", []))}}
        for name, text in fields.items():
            if text is not None:
                yield f"claim {cid} {name}", text, False
        if "none" in row["robustness"]:
            yield f"claim {cid} robustness", row["robustness"]["none"], True
    layout = build.load_layout(REPO / "report" / "tables.yaml")
    for path, spec in layout["tables"].items():
        if "note" in spec:
            yield f"table {path} note", spec["note"], False


def maths_problems(text: str, prose_only: bool = False) -> list[str]:
    """What is wrong with the maths of one report text: a formula that does not convert to Typst or
    MathML, maths left as ASCII outside $...$, or an emphasis *...* that a formula cuts in two (the
    builder splits the maths first: its asterisks would print)."""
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
    if not prose_only:
        found += [f"ASCII maths {m.group()!r} in '...{prose[max(0, m.start() - 20):m.end() + 20]}...'"
                  for m in _ASCII_MATHS.finditer(prose)]
    whole = len(build._EMPHASIS.findall(_CODE_SPAN.sub("", re.sub(r"(?<!\\)\$(?:[^$\\]|\\.)+?\$", "x", text))))
    if sum(len(build._EMPHASIS.findall(_CODE_SPAN.sub("", p))) for p in pieces[0::2]) != whole:
        found.append("a formula inside *...* (close the emphasis before it: *The* $\\eta$ *clipping*)")
    return found


def test_every_text_of_the_report_writes_its_maths_as_maths():
    found = [f"{where}: {p}" for where, text, prose_only in report_texts() for p in maths_problems(text, prose_only)]
    assert not found, f"{len(found)} problems:\n" + "\n".join(found[:40])


def test_titles_and_table_headers_hold_no_maths():
    """The builder prints section titles and table headers as text, with no maths: a $...$ there would print
    as it is written (their symbols are Unicode: ΔV, h / (c tₛ))."""
    from dustysph.claims import load_yaml

    manifest = build.expand_includes(load_yaml(REPO / "report" / "report.yaml"), REPO / "report" / "report.yaml")
    layout = build.load_layout(REPO / "report" / "tables.yaml")
    texts = [manifest["title"], *(s["title"] for s in manifest["sections"]), *layout["headers"].values(),
             *(h for spec in layout["tables"].values() for h in spec.get("headers", {}).values())]
    assert len(texts) > 100 and [t for t in texts if "$" in t] == []


@pytest.mark.parametrize("text", [
    "the stopping time t_s", "θ_d = 0.01", "$\\theta_\\mathrm{d}$ and rho_g", "relaxes as e^(-t/τ)", "h^2",
    "at 10^-4", "the η clipping", "h² and", "Δv₀ away", "a step dt/t_s", "c0 = 1", "$t_\\foo$",
    "*The $\\eta$ clipping of the drag.*", "at $t = 1",
])
def test_the_maths_check_finds_ascii_maths_and_bad_formulas(text):
    assert maths_problems(text)


@pytest.mark.parametrize("text", [
    "the stopping time $t_\\mathrm{s}$ and {{ m.dustybox.d1_lattice_rest_paper__summed_rate | fmt(4) }}",
    "*The* $\\eta$ *clipping of the drag.* at 10⁻⁴ on 32² lattices",
    "drag.eta2 in `drag.eta2: 1e-6` and results/tables/sedimentation_runs.csv, [mass/length²]",
    "$\\Delta V$ = (7.6) = {{ m.sedimentation.kynch_delta_v | fmt(4) }} for $\\theta_\\mathrm{d}$ = 0.001",
])
def test_the_maths_check_passes_maths_and_prose(text):
    assert maths_problems(text) == []
