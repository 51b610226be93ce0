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

SCENES = {}
for _info in sorted(pkgutil.iter_modules(__path__), key=lambda i: i.name):
    if _info.name == "common":
        continue
    _module = importlib.import_module(f"{__name__}.{_info.name}")
    if hasattr(_module, "NAME"):
        SCENES[_module.NAME] = _module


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
