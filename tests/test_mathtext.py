"""dustysph.mathtext: the report's inline maths ($...$) as Typst maths (PDF) and MathML (HTML), and
the fixture report carrying it into both."""

import importlib.util
import re
import shutil
import sys
import unicodedata
from pathlib import Path

import pytest

from dustysph import mathtext

REPO = Path(__file__).resolve().parents[1]
FIXTURE = REPO / "tests" / "data" / "report"

if "report_build" not in sys.modules:
    _spec = importlib.util.spec_from_file_location("report_build", REPO / "report" / "build.py")
    sys.modules["report_build"] = importlib.util.module_from_spec(_spec)
    _spec.loader.exec_module(sys.modules["report_build"])
build = sys.modules["report_build"]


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
