"""Robustness of the verdicts: every claim's measurement rerun under the unstated choices and refinement.

    python -m dustysph.studies.robustness run   drag --part choices --config CFG --out results
    python -m dustysph.studies.robustness merge drag --config CFG --out results

(topics drag, waves; parts ``choices`` (pair order, h/dx,
placement, viscosity, start) and ``refinement`` (dt and N), run as separate
jobs so that the two cores share them; ``merge`` joins a topic's parts.)

CFG is the workflow's config as JSON (``{"robustness": ..., "drag": ..., ...}``)
or a YAML file.  For each group of ``config["robustness"]`` (the variations
are data: --set overrides per variation), the topic's own measurement
function is called with the variation's overrides applied on top of every
run it makes: ``table1.compute``, ``two_streams.measure``,
``waves.pulse_claim_metrics`` and ``waves.dispersion_claim_metrics``.  So a
variation is the same measurement with one choice changed, never a copy of
it.  The value of metric ``study.key`` under variation ``v`` is written as
``"study.key@v"`` in results/metrics/robustness_<topic>.json, where the
claims (``robustness:`` of report/claims/*.yaml) find it; a run that
diverges under a variation makes its metrics unmeasured, with the reason.

Cheaper reruns where they still test the dependence: Table I only with the
stated gas placement (the lattice is a variation of its own); the h/dx
sweep of the wave test only under the variations listed in ``h_sweep``, and
under ``convergence_only`` (4N) only the claims' own runs, no
counterfactual.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from .. import paths
from . import base, two_streams, waves

TOPICS = ("drag", "waves")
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
    if "drag" in config:
        drag = labels | under("two_streams", two_streams.declared_metrics(config)["two_streams"], r["drag"]["two_streams"])
        out["robustness_drag"] = drag
    if "waves" in config:
        only = set(r["waves"]["convergence_only"])
        wv = labels | under("waves", PULSE_KEYS, [v for v in r["waves"]["pulse"] if v not in only])
        wv |= under("waves", PULSE_OWN_KEYS, [v for v in r["waves"]["pulse"] if v in only])
        wv |= under("waves", H_SWEEP_KEYS, r["waves"]["h_sweep"])
        out["robustness_waves"] = wv | under("waves_dispersion", DISPERSION_KEYS, r["waves"]["dispersion"])
    return out


PULSE_OWN_KEYS = ("pulse_speed_stated", "pulse_speed_consistent", "c_infinite_drag_consistent", "amp_asymmetry_stated",
                  "amp_asymmetry_consistent", "relative_velocity_max_stated", "relative_velocity_max_consistent")
PULSE_KEYS = PULSE_OWN_KEYS + ("amp_asymmetry_stated_cf",)  # with the counterfactual run
H_SWEEP_KEYS = ("h_spread_max_rel", "h_spread_sph_linear_max_rel")
DISPERSION_KEYS = (f"zero_drag_phase_speed_{waves.CLAIM_RESOLUTION}", "c_no_drag",
                   f"strong_resolved_phase_speed_{waves.CLAIM_RESOLUTION}", "c_infinite_drag")


# ---------------------------------------------------------------- the reruns

def run_drag(config: dict, part: str) -> dict:
    r, out = config["robustness"]["drag"], {}
    ts_cfg, ts_keys = config["drag"]["two_streams"], two_streams.declared_metrics(config)["two_streams"]
    for v, over in _in(part, r["two_streams"]).items():
        print(f"robustness: two streams under {v}", flush=True)
        _put(out, "two_streams", two_streams.measure(ts_cfg, over), v, ts_keys)
    return out


def run_waves(config: dict, part: str) -> dict:
    r, out = config["robustness"]["waves"], {}
    pulse = config["waves"]["pulse"]
    for v, over in _in(part, r["pulse"]).items():
        print(f"robustness: pulse under {v}", flush=True)
        h_sweep, own = v in r["h_sweep"], v in r["convergence_only"]
        keys = (PULSE_OWN_KEYS if own else PULSE_KEYS) + (H_SWEEP_KEYS if h_sweep else ())
        try:
            _put(out, "waves", waves.pulse_claim_metrics(pulse, over, h_sweep=h_sweep, counterfactuals=not own), v, keys)
        except RuntimeError as e:
            _refused(out, "waves", keys, v, str(e))
    for v, over in _in(part, r["dispersion"]).items():
        print(f"robustness: dusty wave under {v}", flush=True)
        _put(out, "waves_dispersion", waves.dispersion_claim_metrics(config["waves"]["dispersion"], over), v,
             DISPERSION_KEYS)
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
    run = {"drag": run_drag, "waves": run_waves}[a.topic]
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
