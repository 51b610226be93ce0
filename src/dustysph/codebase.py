"""The code each step of the workflow runs, as the files its rule lists as inputs.

A rule's code is its entry module and every dustysph module it imports, transitively (read from the
imports' syntax, at the top or inside functions), so that an edit replans exactly what it can change:

* :func:`measure_code`: a study's measurement (the engine, its measurement module, the scene modules
  of the cases it runs, and what they import, the solver among it);
* :func:`plot_code`: a study's figures (the plotting entry, its plotting module, the figure style);
* :func:`study_code`: any list of files with their imports.

The chain of digests records the same files for each step (``dustysph.chain``), so a result made
with other code is caught even where a rule was not rerun.
"""

from __future__ import annotations

import functools
from pathlib import Path

from . import paths

@functools.lru_cache(maxsize=None)
def _imported_files(path: Path) -> frozenset[Path]:
    """The dustysph modules one file imports (at the top or inside functions), as files."""
    import ast

    package_root = paths.ROOT / "src"
    inside = path.resolve().is_relative_to(package_root)  # report/build.py is not: no relative imports there
    here = path.resolve().relative_to(package_root).with_suffix("").parts if inside else ()
    found = set()

    def add(dotted: tuple[str, ...]) -> None:
        for candidate in (package_root.joinpath(*dotted).with_suffix(".py"), package_root.joinpath(*dotted, "__init__.py")):
            if candidate.is_file():
                found.add(candidate)
                return

    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "dustysph":
                    add(tuple(alias.name.split(".")))
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                module = here[:-node.level] + (tuple(node.module.split(".")) if node.module else ())
            elif node.module and node.module.split(".")[0] == "dustysph":
                module = tuple(node.module.split("."))
            else:
                continue
            add(module)
            for alias in node.names:  # `from . import base`: the names may be modules too
                add(module + (alias.name,))
    return frozenset(found)


def scene_files(case_path) -> list[str]:
    """The scene module a case file runs (``scene.name``), as a file the rules name."""
    from .config import read_case_file

    name = (read_case_file(case_path).get("scene") or {}).get("name")
    return [paths.rel(paths.ROOT / "src" / "dustysph" / "scenes" / f"{name}.py")]


STUDY_ENTRY = "src/dustysph/studies/__main__.py"  # python -m dustysph.studies
PLOT_ENTRY = "src/dustysph/plots/__main__.py"     # python -m dustysph.plots


def module_file(module: str) -> str:
    return paths.rel(Path("src", *module.split(".")).with_suffix(".py"))


def measure_code(decl: dict) -> list[str]:
    """The code a study's measure and vary steps run: the engine, its measurement module, and the
    scene modules of the cases it reads, with every dustysph module they import (the solver among
    them). The other scenes and the plotting modules are not in it, so an edit there replans nothing
    of this study's measurement."""
    files = [STUDY_ENTRY, module_file(decl["measure"])]
    from .studies.declaration import case_files

    for case in case_files(decl):
        files += scene_files(paths.ROOT / case)
    return study_code(*files)


def plot_code(decl: dict) -> list[str]:
    """The code a study's figures step runs: the plotting entry and the study's plotting module."""
    return study_code(PLOT_ENTRY, module_file(decl["plots"]))


def study_code(*files) -> list[str]:
    """The given files and every dustysph module they import, transitively, as the rules name them.

    A study rule lists this as its code, so that an edit to a shared helper (``studies/base.py``,
    ``studies/frozen.py``, ``workflow.py``...) makes every result that ran it stale; the solver's own
    modules are in every rule already (``SOLVER``) and come along here too.
    """
    todo = [(paths.ROOT / f).resolve() for f in files]
    seen: set[Path] = set()
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        todo += sorted(_imported_files(path) - seen)
    return sorted(paths.rel(p) for p in seen)
