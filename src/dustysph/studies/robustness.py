"""Robustness of the verdicts: every claim's measurement rerun under the unstated choices and refinement.

    python -m dustysph.studies.robustness run   waves --part choices --config CFG --out results
    python -m dustysph.studies.robustness merge waves --config CFG --out results

(topics sedimentation (Table I, the two streams and the waves are declared studies, varied
by the engine: workflow/studies/*.yaml); parts ``choices`` (pair order, h/dx,
placement, viscosity, start) and ``refinement`` (dt and N), run as separate
jobs so that the two cores share them; ``merge`` joins a topic's parts.)

CFG is the workflow's config as JSON (``{"robustness": ..., "waves": ..., ...}``)
or a YAML file.  For each group of ``config["robustness"]`` (the variations
are data: --set overrides per variation), the topic's own measurement
function is called with the variation's overrides applied on top of every
run it makes: ``sedimentation.compute_layer`` and ``sedimentation.compute_walls``.  So a variation is the same measurement with
one choice changed, never a copy of it.  The value of metric ``study.key``
under variation ``v`` is written as ``"study.key@v"`` in
results/metrics/robustness_<topic>.json, where the claims (``robustness:`` of
report/claims/*.yaml) find it; a run that diverges under a variation makes its
metrics unmeasured, with the reason.

Cheaper reruns where they still test the dependence: the layer's
counterfactual runs (eta^2 = 1e-6 h^2, summation) only under the variations
that ``runs`` does not restrict; the walls' dust-free atmosphere only under
``walls``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from .. import paths
from . import base, sedimentation

TOPICS = ("sedimentation",)
PARTS = ("choices", "refinement")


def part_of(variation: str) -> str:
    """Refinement (dt and N levels) or an unstated choice."""
    return "refinement" if variation.startswith(("dt_", "n_")) else "choices"


def _in(part, variations):
    return {v: o for v, o in variations.items() if part_of(v) == part} if isinstance(variations, dict) \
        else [v for v in variations if part_of(v) == part]


def _put(out: dict, study: str, values: dict, variation: str, keys=None) -> None:
    for key in (values if keys is None else keys):
        if key.endswith(base.UNMEASURED):
            continue
        name = f"{study}.{key}@{variation}"
        value = values.get(key)
        out[name] = value
        reason = values.get(key + base.UNMEASURED)
        if value is None:
            out[name + base.UNMEASURED] = reason or "not measured under this variation"


def _refused(out: dict, study: str, keys, variation: str, reason: str) -> None:
    for key in keys:
        base.unmeasured(out, f"{study}.{key}@{variation}", reason)


# ---------------------------------------------------------------- what each group writes

def _layer_runs(cfg: dict, variation: str) -> list[str]:
    runs = cfg["robustness"]["sedimentation"]["runs"]
    return runs.get(variation, LAYER_RUNS)


LAYER_RUNS = ["rest", "rest_eta_small", "equilibrium", "equilibrium_eta_small", "equilibrium_quasi_static",
              "rest_summation"]


def _layer_keys(names) -> list[str]:
    keys = [f"{r}_{k}" for r in names for k in sedimentation.ROW_KEYS + sedimentation.PER_RUN_DERIVED]
    keys += [f"{r}_{k}" for r in names if r in sedimentation.GRADIENT_RUNS for k in sedimentation.GRADIENT_DERIVED]
    return keys + ["kynch_delta_v", "momentum_budget_rel_max"]


def declared_metrics(config: dict) -> dict[str, set[str]]:
    """The names each robustness file holds: the topic's keys under each variation of its groups
    (for the topics whose section ``config`` holds beside config["robustness"])."""
    r = config["robustness"]
    labels = {"variation_labels"}

    def under(study, keys, variations):
        names = set()
        for v in variations:
            names |= {f"{study}.{k}@{v}" for k in keys}
        return names

    out = {}
    if "sedimentation" in config:
        sed = set(labels)
        for v in r["sedimentation"]["layer"]:
            sed |= {f"sedimentation.{k}@{v}" for k in _layer_keys(_layer_runs(config, v))}
        sed |= under("sedimentation_walls", [f"hydrostatic_{k}" for k in sedimentation.WALL_PER_RUN],
                     r["sedimentation"]["walls"])
        out["robustness_sedimentation"] = sed
    return out


# ---------------------------------------------------------------- the reruns

    return out


def run_sedimentation(config: dict, part: str) -> dict:
    r, out = config["robustness"]["sedimentation"], {}
    cfg = config["sedimentation"]
    for v, over in _in(part, r["layer"]).items():
        names = _layer_runs(config, v)
        print(f"robustness: layer under {v} ({', '.join(names)})", flush=True)
        keys = _layer_keys(names)
        try:
            _put(out, "sedimentation", sedimentation.compute_layer(cfg, names, over)["metrics"], v, keys)
        except RuntimeError as e:
            _refused(out, "sedimentation", keys, v, str(e))
    for v in _in(part, r["walls"]):
        M, _ = sedimentation.compute_walls(cfg, ["hydrostatic"], r["layer"][v])
        _put(out, "sedimentation_walls", M, v, [f"hydrostatic_{k}" for k in sedimentation.WALL_PER_RUN])
    return out


def part_path(out: Path, topic: str, part: str) -> Path:
    return paths.robustness_part(topic, part, out)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m dustysph.studies.robustness")
    p.add_argument("action", choices=("run", "merge"))
    p.add_argument("topic", choices=TOPICS)
    p.add_argument("--part", choices=PARTS, help="run: which variations (default: all parts, one after the other)")
    p.add_argument("--config", required=True, help="the workflow config as JSON, or a YAML file holding it")
    p.add_argument("--out", default="results", type=Path)
    a = p.parse_args(argv)
    config = base.load_config(a.config)
    run = {"sedimentation": run_sedimentation}[a.topic]
    stem = f"robustness_{a.topic}"

    def write(m):
        m["variation_labels"] = dict(config["robustness"]["labels"])
        base.write_metrics(a.out, stem, m, declared_metrics(config)[stem])

    if a.action == "run" and a.part:
        return base.study_main(f"{stem}_{a.part}", a.out,
                               lambda: base.write_json(part_path(a.out, a.topic, a.part), run(config, a.part)))
    if a.action == "run":
        return base.study_main(stem, a.out, lambda: write({k: v for part in PARTS for k, v in run(config, part).items()}))
    return base.study_main(stem, a.out, lambda: write(
        {k: v for part in PARTS for k, v in base.read_json(part_path(a.out, a.topic, part)).items()}))


if __name__ == "__main__":
    raise SystemExit(main())
