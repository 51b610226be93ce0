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
