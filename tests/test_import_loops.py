"""No import loops among the modules of src/dustysph (issue 19, item 7).

The module graph is read from the syntax of every file, without importing anything:

* every ``import`` and ``from ... import`` statement counts, at the top of a module or inside a
  function (an import deferred into a function still ties the two modules together);
* a package counts as its ``__init__``; relative imports are resolved from the importing module;
  ``from P import name`` depends on the module ``P.name`` when there is one, else on ``P``;
* importing ``P.sub`` from outside the package ``P`` also runs ``P/__init__``, so it depends on ``P``
  too (from inside ``P`` the package is initialised already; a name taken from ``P/__init__`` itself,
  ``from . import NAME``, still counts);
* ``importlib.import_module`` with a literal or f-string name under dustysph counts: an f-string's
  ``{__name__}`` / ``{__package__}`` are the importing module's, and any other field stands for one
  dotted component, so ``f"{__name__}.{name}"`` in a package depends on every module directly in it.
  A name computed otherwise (read from a declaration) cannot be resolved from the syntax and is
  not counted.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
PACKAGE = "dustysph"


def modules(src: Path = SRC, package: str = PACKAGE) -> dict[str, tuple[Path, bool]]:
    """{dotted name: (file, is a package)} of every module of the package."""
    found = {}
    for path in sorted((src / package).rglob("*.py")):
        parts = path.relative_to(src).with_suffix("").parts
        is_package = parts[-1] == "__init__"
        found[".".join(parts[:-1] if is_package else parts)] = (path, is_package)
    return found


def _ancestors(name: str) -> list[str]:
    parts = name.split(".")
    return [".".join(parts[:k]) for k in range(1, len(parts))]


def _module_of(dotted: str, known) -> str:
    """The module a dotted name is or lies in (``pkg.x.f`` of a name f in pkg.x: pkg.x); '' if none."""
    while dotted and dotted not in known:
        dotted = dotted.rpartition(".")[0]
    return dotted


def _dynamic_targets(node: ast.expr, here: str, package: str, known) -> list[str]:
    """The modules an ``import_module`` argument can name: a literal, or an f-string as a pattern."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return [node.value] if node.value in known else []
    if not isinstance(node, ast.JoinedStr):
        return []
    pattern = ""
    for part in node.values:
        if isinstance(part, ast.Constant):
            pattern += re.escape(str(part.value))
        elif isinstance(part, ast.FormattedValue) and isinstance(part.value, ast.Name) \
                and part.value.id in ("__name__", "__package__"):
            pattern += re.escape(here if part.value.id == "__name__" else package)
        else:
            pattern += r"[A-Za-z_]\w*"
    return [name for name in known if re.fullmatch(pattern, name)]


def _import_nodes(tree: ast.Module, calls: bool):
    """The import statements of a module at any depth (in functions, classes, branches, try blocks),
    and with ``calls`` every call too.  Imports are statements, so without calls only the statement
    tree is walked, not the expressions: a fifth of the nodes, which keeps the test well under 1 s."""
    if calls:
        yield from ast.walk(tree)
        return
    todo = list(tree.body)
    while todo:
        node = todo.pop()
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            yield node
            continue
        for name in ("body", "orelse", "finalbody", "handlers", "cases"):
            todo.extend(getattr(node, name, ()))


def graph(src: Path = SRC, package: str = PACKAGE) -> dict[str, set[str]]:
    """{module: the dustysph modules it imports}."""
    known = modules(src, package)
    edges: dict[str, set[str]] = {name: set() for name in known}
    for here, (path, is_package) in known.items():
        own_package = here if is_package else here.rpartition(".")[0]
        targets: list[str] = []
        text = path.read_text(encoding="utf-8")
        for node in _import_nodes(ast.parse(text, filename=str(path)), "import_module" in text):
            if isinstance(node, ast.Import):
                for alias in node.names:
                    if alias.name.split(".")[0] == package:
                        targets.append(_module_of(alias.name, known))
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = own_package.split(".")
                    base = base[:len(base) - (node.level - 1)]
                    base = ".".join(base + (node.module.split(".") if node.module else []))
                elif node.module and node.module.split(".")[0] == package:
                    base = node.module
                else:
                    continue
                for alias in node.names:
                    sub = f"{base}.{alias.name}"
                    targets.append(_module_of(sub, known))
            elif isinstance(node, ast.Call) and node.args and (
                    (isinstance(node.func, ast.Attribute) and node.func.attr == "import_module")
                    or (isinstance(node.func, ast.Name) and node.func.id == "import_module")):
                targets += _dynamic_targets(node.args[0], here, own_package, known)
        mine = set(_ancestors(here)) | ({here} if is_package else set())
        for target in targets:
            implied = [p for p in _ancestors(target) if p not in mine]  # the packages the import initialises
            edges[here].update(p for p in [target, *implied] if p in known)
        edges[here].discard(here)
    return edges


def loop_groups(edges: dict[str, set[str]]) -> list[set[str]]:
    """The strongly connected groups of more than one module (each module of one reaches every other)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    groups: list[set[str]] = []

    def visit(v: str) -> None:  # Tarjan's algorithm (about a hundred modules: recursion is fine)
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(edges[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = set()
            while True:
                w = stack.pop()
                on_stack.discard(w)
                group.add(w)
                if w == v:
                    break
            if len(group) > 1:
                groups.append(group)

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return sorted(groups, key=min)


def shortest_loop(edges: dict[str, set[str]], group: set[str]) -> list[str]:
    """The shortest loop from the group's first module back to it, [a, b, ..., a] (breadth first)."""
    start = min(group)
    parent: dict[str, str | None] = {start: None}
    frontier, last = [start], None
    while last is None:
        following = []
        for v in frontier:
            if start in edges[v]:
                last = v
                break
            for w in sorted(edges[v] & group):
                if w not in parent:
                    parent[w] = v
                    following.append(w)
        frontier = following
    path = [last]
    while parent[path[-1]] is not None:
        path.append(parent[path[-1]])
    return [*reversed(path), start]


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """One shortest loop through each group of modules that import each other."""
    return [shortest_loop(edges, group) for group in loop_groups(edges)]


def test_no_module_of_dustysph_imports_itself_through_others():
    edges = graph()
    found = [f"{' -> '.join(shortest_loop(edges, group))} (a loop among {', '.join(sorted(group))})"
             for group in loop_groups(edges)]
    assert not found, "import loops: " + "; ".join(found)


# The graph reader on small packages of its own, so that a loop the reader misses fails here.
FIXTURES = {
    "top-level": {"a.py": "from . import b\n", "b.py": "from .a import f\n"},
    "in a function": {"a.py": "def f():\n    from .b import g\n", "b.py": "import pkg.a\n"},
    "through a package": {"sub/__init__.py": "from .. import a\n", "sub/x.py": "", "a.py": "from .sub import x\n"},
    "importlib literal": {"a.py": "import importlib\nm = importlib.import_module('pkg.b')\n", "b.py": "from .a import f\n"},
    "importlib f-string": {"sub/__init__.py": "import importlib\nfor n in 'xy':\n    importlib.import_module(f'{__name__}.{n}')\n",
                           "sub/y.py": "from ..c import f\n", "c.py": "from . import sub\n"},
    "from package import name": {"sub/__init__.py": "from ..a import f\n", "a.py": "from .sub import NAME\n"},
    "a name of its own package": {"sub/__init__.py": "from . import x\nNAME = 1\n", "sub/x.py": "from . import NAME\n"},
}


@pytest.mark.parametrize("kind", sorted(FIXTURES))
def test_the_reader_finds_a_loop(tmp_path, kind):
    for name, text in {"__init__.py": "", **FIXTURES[kind]}.items():
        (tmp_path / "pkg" / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / "pkg" / name).write_text(text)
    loops = cycles(graph(tmp_path, "pkg"))
    assert len(loops) == 1 and loops[0][0] == loops[0][-1], loops


def test_the_reader_sees_no_loop_where_there_is_none(tmp_path):
    # siblings importing each other through the package they are in, a package importing its own
    # submodules, and a dynamic name it cannot resolve
    files = {"__init__.py": "", "a.py": "from . import b\nfrom .sub import x\n", "b.py": "import pkg.c\n", "c.py": "",
             "sub/__init__.py": "from . import x\nimport importlib\nimportlib.import_module(NAME)\n",
             "sub/x.py": "from . import y\nfrom .. import c\n", "sub/y.py": ""}
    for name, text in files.items():
        (tmp_path / "pkg" / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / "pkg" / name).write_text(text)
    edges = graph(tmp_path, "pkg")
    assert cycles(edges) == []
    assert edges["pkg.a"] == {"pkg.b", "pkg.sub", "pkg.sub.x"}
    assert edges["pkg.sub"] == {"pkg.sub.x"}
    assert edges["pkg.sub.x"] == {"pkg.sub.y", "pkg.c"}
