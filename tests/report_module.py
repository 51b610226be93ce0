"""report/build.py as a module for the tests that call its functions (it is the report's script, not part
of the package): loaded once per process and registered as ``report_build``, the name its dataclasses
look their module up by."""

import importlib.util
import sys
from pathlib import Path

if "report_build" not in sys.modules:
    _spec = importlib.util.spec_from_file_location("report_build", Path(__file__).resolve().parents[1] / "report" / "build.py")
    sys.modules["report_build"] = importlib.util.module_from_spec(_spec)
    _spec.loader.exec_module(sys.modules["report_build"])
build = sys.modules["report_build"]


def typst_pdf(folder: Path, source: str, name: str = "bad") -> Path:
    """``source`` compiled by Typst with its own fonts only (no system fonts, so the same glyphs on any
    machine): ``folder/<name>.typ`` and the PDF ``folder/<name>.pdf``, returned (the layout checks' cases)."""
    import typst

    typ = Path(folder) / f"{name}.typ"
    typ.write_text(source, encoding="utf-8")
    pdf = typ.with_suffix(".pdf")
    pdf.write_bytes(typst.compile(str(typ), font_paths=[], ignore_system_fonts=True))
    return pdf
