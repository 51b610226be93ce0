"""Scenes: one module per test of the paper, discovered from this package.

Each scene module provides
    NAME                                 the value of ``scene.name``
    PARAMS                               schema properties of its own ``scene.*`` keys
    check(doc)                           cross-key validation (raises case.CaseError)
    build(case) -> common.Setup          initial state, model, dt and steps
    metrics(case, setup, frames) -> dict figures of merit of a finished run
and keeps its exact solution beside its initial conditions.
"""

import importlib
import pkgutil

SCENES = {}
for _info in sorted(pkgutil.iter_modules(__path__), key=lambda i: i.name):
    if _info.name == "common":
        continue
    _module = importlib.import_module(f"{__name__}.{_info.name}")
    if hasattr(_module, "NAME"):
        SCENES[_module.NAME] = _module
