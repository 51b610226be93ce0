"""The Courant limit of the predictor-corrector (section 6) on the dusty wave, drag implicit and explicit.

The declaration is ``workflow/studies/stability_courant.yaml``.  Every term on; for each K the
largest dt c / h for which the wave survives its steps (no divergence and no growth of the largest
speed beyond GROWTH_LIMIT times its initial value), by bisection on runs made through the study,
with the drag implicit (two-stage, two sweeps) and explicit, beside the explicit drag limit
2 / lambda_max in the same units (lambda_max of the SPH drag matrix at the initial positions).
Writes results/metrics/stability_courant.json and the table stability_courant.
"""

from __future__ import annotations

import pandas as pd

from . import base, frozen
from .declaration import slug
from .stability import bisect

GROWTH_LIMIT = 10.0  # a wave whose largest speed grows 10-fold has gone unstable (the physical wave decays)
DRAG = (("implicit", "two_stage", 2), ("explicit", "explicit", 1))  # (label, scheme, sweeps)


def _k(K) -> str:
    """K as it appears in metric names, every digit kept: K1, K100, K1234p5678."""
    return f"K{slug(K)}"


def measure(study) -> dict:
    c = study.config
    rows, m = [], {}
    for K in c["K"]:
        sets = {**c["set"], "drag.K": K}
        case = study.load(c["case"], sets)
        setup = case.scene.build(case)
        lam = frozen.freeze(setup).lambda_max
        h, cs = setup.model.h, case["gas.c"]
        m[f"{_k(K)}_drag_limit_courant"] = 2.0 / lam * cs / h  # explicit drag alone: dt < 2 / lambda_max
        v0 = setup.state.max_speed()
        for label, scheme, sweeps in DRAG:
            def stable(courant):
                res = study.run(c["case"], {**sets, "time.courant": courant, "drag.scheme": scheme,
                                            "drag.sweeps": sweeps}).result
                grown = res.frames[-1].state.max_speed() > GROWTH_LIMIT * v0
                rows.append({"K": K, "drag": label, "courant": courant, "steps": res.frames[-1].step,
                             "diverged": res.diverged, "grown": bool(grown)})
                return not (res.diverged or grown)

            lo, hi = bisect(stable, 0.0, c["courant_hi"], c["bisections"])
            m[f"{_k(K)}_{label}_courant_limit"] = lo
            m[f"{_k(K)}_{label}_courant_limit_upper"] = hi
        m[f"{_k(K)}_explicit_over_min_of_limits"] = (m[f"{_k(K)}_explicit_courant_limit"]
                                                    / min(m[f"{_k(K)}_implicit_courant_limit"],
                                                          m[f"{_k(K)}_drag_limit_courant"]))
    m["bisection_resolution"] = c["courant_hi"] / 2 ** c["bisections"]
    study.table("stability_courant", pd.DataFrame(rows))
    return m


def metric_names(decl: dict) -> set[str]:
    """The names this module writes, for each K of the declaration's config."""
    ks = [_k(K) for K in decl["config"]["K"]]
    names = base.declare("{k}_drag_limit_courant", "{k}_explicit_over_min_of_limits", k=ks)
    names |= base.declare("{k}_{d}_courant_limit", "{k}_{d}_courant_limit_upper", k=ks, d=[d for d, _, _ in DRAG])
    return names | {"bisection_resolution"}
