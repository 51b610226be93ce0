"""Scenes: one module per test of the paper, discovered from this package.

Each scene module provides
    NAME                                 the value of ``scene.name``
    PARAMS                               schema properties of its own ``scene.*`` keys
    check(doc)                           cross-key validation (raises case.CaseError)
    build(case) -> common.Setup          initial state, model, dt and steps
    metrics(case, setup, frames) -> dict figures of merit of a finished run
and keeps its exact solution beside its initial conditions.  A scene whose metrics include exact
references dearer than the run itself (the frozen exact solution of the SPH drag system, a dense
eigendecomposition or expm_multiply of every unknown) names them in ``REFERENCES`` and takes
``metrics(..., references=False)``, which leaves them unmeasured with the reason; :func:`measure`
asks that of it.
"""

import importlib
import pkgutil
import re
from collections.abc import Mapping
from pathlib import Path

_NAME_LINE = re.compile(r'^NAME = "([a-z0-9_]+)"$', re.MULTILINE)


class _Registry(Mapping):
    """The scene modules by NAME, each imported when first asked for.

    A module of this package is a scene when it states ``NAME = "<its module name>"`` (read from its
    source, without importing it); a process that runs one scene imports that one and what it needs, not
    every scene's theory (scipy's optimisers and integrators among them: about half a second a process).
    Iterating over the values imports them all."""

    def __init__(self, folder: Path):
        self._modules = {}
        self._names = []
        for info in sorted(pkgutil.iter_modules([str(folder)]), key=lambda i: i.name):
            found = _NAME_LINE.search((folder / f"{info.name}.py").read_text(encoding="utf-8"))
            if found is not None:
                if found.group(1) != info.name:
                    raise ImportError(f"{__name__}.{info.name}: NAME = {found.group(1)!r}, the module's name expected")
                self._names.append(info.name)

    def __getitem__(self, name):
        if name not in self._names:
            raise KeyError(name)
        module = self._modules.get(name)
        if module is None:
            module = self._modules[name] = importlib.import_module(f"{__name__}.{name}")
        return module

    def __contains__(self, name) -> bool:
        return name in self._names

    def __iter__(self):
        return iter(self._names)

    def __len__(self) -> int:
        return len(self._names)


SCENES = _Registry(Path(__file__).parent)


def measure(case, setup, frames, references: bool = True, why: str | None = None) -> dict:
    """``case.scene.metrics(case, setup, frames)``, without the scene's ``REFERENCES`` unless ``references``
    (the studies ask per run, ``studies.declaration.references``; ``dustysph run`` with --references).

    A reference skipped is unmeasured with the scene's reason (a study's words), or ``why`` when given
    (the caller's: ``dustysph run``'s)."""
    scene = case.scene
    names = getattr(scene, "REFERENCES", ())
    if references or not names:
        return scene.metrics(case, setup, frames)
    out = scene.metrics(case, setup, frames, references=False)
    if why is not None:
        from .drag_only import NOT_ASKED

        for key in names:
            if out.get(f"{key}__unmeasured") == NOT_ASKED:  # (not another reason: the law (2.14) has no frozen system)
                out[f"{key}__unmeasured"] = why
    return out
