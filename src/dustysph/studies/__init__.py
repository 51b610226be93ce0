"""Parameter studies: each module measures one topic and declares the metrics it writes
(``declared_metrics(config)``).

``STUDIES`` lists them, found without importing anything: every module of this package that
defines ``declared_metrics`` (the declared-metrics test imports each).  A study the workflow runs
from a declaration (``workflow/studies/<name>.yaml``, see ``dustysph.workflow.declarations``)
names its module there; the generic ``scene`` study serves any scene.
"""

from pathlib import Path

STUDIES = tuple(sorted(p.stem for p in Path(__file__).parent.glob("*.py")
                       if not p.stem.startswith("_") and "\ndef declared_metrics(" in p.read_text(encoding="utf-8")))
