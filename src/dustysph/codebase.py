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
import re
from pathlib import Path

from . import paths

_IMPORT = re.compile(r"^[ \t]*(?:import[ \t]+(?P<names>[\w., \t]+)|from[ \t]+(?P<module>\.*[\w.]*)[ \t]+import[ \t]+"
                     r"(?P<what>\((?:[^)#]|#[^\n]*)*\)|[^\n#;]+))", re.MULTILINE)


def _import_statements(text: str) -> list[tuple[int, str | None, list[str]]]:
    """(level, module, names) of every import statement of a module's source, read line by line.

    A statement is found at the start of a line at any indentation, so imports inside functions count;
    a line of a docstring that reads like an import counts too, which only adds a dependency.  Checked
    against the syntax tree (:func:`_import_statements_ast`) on every file of the package by the tests:
    the tree costs 25 ms a file to build and walk, which every step of the workflow paid for its code.
    """
    found = []
    for m in _IMPORT.finditer(text):
        if m.group("names") is not None:
            for name in m.group("names").split(","):
                name = name.split()[0] if name.split() else ""
                if name:
                    found.append((0, name, []))
            continue
        module = m.group("module")
        level = len(module) - len(module.lstrip("."))
        what = re.sub(r"#[^\n]*", "", m.group("what")).strip("() \t\n")
        names = [n.split()[0] for n in what.split(",") if n.split()]
        found.append((level, module[level:] or None, names))
    return found


def _import_statements_ast(text: str) -> list[tuple[int, str | None, list[str]]]:
    """The oracle of :func:`_import_statements`: the same triples from the syntax tree."""
    import ast

    found = []
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Import):
            found += [(0, alias.name, []) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            found.append((node.level, node.module, [alias.name for alias in node.names]))
    return found


@functools.lru_cache(maxsize=None)
def _imported_files(path: Path) -> frozenset[Path]:
    """The dustysph modules one file imports (at the top or inside functions), as files."""
    package_root = paths.ROOT / "src"
    inside = path.resolve().is_relative_to(package_root)  # report/build.py is not: no relative imports there
    here = path.resolve().relative_to(package_root).with_suffix("").parts if inside else ()
    found = set()

    def add(dotted: tuple[str, ...]) -> None:
        for candidate in (package_root.joinpath(*dotted).with_suffix(".py"), package_root.joinpath(*dotted, "__init__.py")):
            if candidate.is_file():
                found.add(candidate)
                return

    for level, module, names in _import_statements(path.read_text(encoding="utf-8")):
        if not names:  # import a.b.c
            if module.split(".")[0] == "dustysph":
                add(tuple(module.split(".")))
            continue
        if level:
            if not inside:
                continue
            dotted = here[:-level] + (tuple(module.split(".")) if module else ())
        elif module and module.split(".")[0] == "dustysph":
            dotted = tuple(module.split("."))
        else:
            continue
        add(dotted)
        for name in names:  # `from . import base`: the names may be modules too
            add(dotted + (name,))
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
