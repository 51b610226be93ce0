"""Model no more than a scene needs: what each case switches on, what it costs, and the
cheapest configuration that still passes its checks.

The declaration is ``workflow/studies/economy.yaml``.  Every case file it declares (``cases:``,
every file of ``cases/``) is run once as it stands, in process, through the study: the
physics it switches on, the particle counts, the steps, the pair updates of
the drag and the wall time.  For the cases listed in the configuration the
knobs -- resolution (particle counts times a factor), dt (times a factor, at
the same end time), sweeps and, beyond the paper (issue 14), the remedies
(named sets of case keys, the paper's scheme first) -- are tried from the
least work up (particles x steps, then sweeps, then the remedies in order),
and the first configuration whose checks all pass is the cheapest that still
does the job.  A check compares a
figure of merit of the scene (``scene.metrics``) with theory (another
figure of merit), with the same configuration run with the exact frozen
drag (scheme ``exact``), or with the value the case gives as it stands, within the
tolerance of the claim it stands for, read from the claims files the declaration
names (``files:``), so the two cannot drift apart (a check naming a claim none of
them holds is an error).  Writes results/metrics/economy.json and the tables
economy_cases, economy_trials and economy_cheapest.  Wall times are of this machine.
"""

from __future__ import annotations

import itertools
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from ..case import CaseError
from ..claims import CHOICES_FILE, load_claims
from ..paths import ROOT
from . import base


def claim_tolerances(files) -> dict:
    """{claim id: tolerance} of every claim of the claims files among ``files`` (strict reader); the paper's
    choices, which the reader checks the claims against, are among them as an input, not as claims."""
    claims = [f for f in files if (ROOT / f).resolve() != CHOICES_FILE.resolve()]
    return {row["id"]: float(row["tolerance"]) for path in claims for row in load_claims(path)}


class CaseRuns:
    """Each distinct run of the study made once: (case, setup, result, figures of merit)."""

    def __init__(self, study):
        self.study = study
        self._made: dict = {}

    def __call__(self, case_path, overrides: dict):
        key = (str(Path(case_path).resolve()), tuple(sorted((k, str(v)) for k, v in overrides.items())))
        if key not in self._made:
            run = self.study.run(case_path, overrides)
            case, setup, result = run.case, run.setup, run.result
            with np.errstate(all="ignore"), warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)  # e.g. a coarse lattice with no interior: NaN, a failed check
                fom = case.scene.metrics(case, setup, result.frames) if not result.diverged else {}
            self._made[key] = (case, setup, result, fom)
        return self._made[key]


def describe(case, setup, result) -> dict:
    physics = [k for k, v in case["physics"].items() if v]
    return {"physics": "+".join(physics), "n_gas": setup.state.gas.n, "n_dust": setup.state.dust.n,
            "steps": setup.steps, "dt": setup.dt, "stepper": setup.stepper,
            "scheme": case["drag.scheme"] if case["physics.drag"] else "", "sweeps": case["drag.sweeps"],
            "pair_updates": result.counters.get("pair_updates", 0), "wall_seconds": result.wall_time,
            "diverged": result.diverged}


def knob_overrides(case, resolution: float, dt_factor: float, sweeps: int) -> dict:
    """--set values for one configuration, at the case's own end time."""
    out = {"drag.sweeps": sweeps}
    if resolution != 1.0:
        out["gas.n"] = max(2, int(round(case["gas.n"] * resolution)))
        if case["dust.n"] > 1:
            out["dust.n"] = max(2, int(round(case["dust.n"] * resolution)))
    t = case["time"]
    if dt_factor != 1.0:
        if t["dt"] is not None:
            out["time.dt"] = t["dt"] * dt_factor
        else:
            out["time.courant"] = t["courant"] * dt_factor
        if t["steps"] is not None:
            out["time.steps"] = max(1, int(round(t["steps"] / dt_factor)))
    return out


def evaluate(check: dict, fom: dict, default_fom: dict, exact_fom: dict | None, tolerance: float):
    """(error, passed) of one check; a missing or non-finite error fails."""
    if not fom:
        return float("inf"), False
    kind = check["kind"]
    if kind == "max_abs_diff":  # lists of the run against lists of theory, or of the exact-drag run
        ref = exact_fom if check.get("reference") == "exact_scheme" else fom
        if not ref:
            return float("inf"), False
        with np.errstate(all="ignore"):
            err = max(float(np.abs(np.subtract(fom[a], ref[b])).max()) for a, b in zip(check["a"], check["b"]))
    elif kind in ("abs_diff", "rel_diff"):
        ref = default_fom[check["a"]] if check["reference"] == "default" else fom[check["reference"]]
        err = abs(fom[check["a"]] - ref)
        if kind == "rel_diff":
            err /= abs(ref)
    else:
        raise ValueError(f"economy: unknown check kind {kind!r}")
    err = float(err) if np.isfinite(err) else float("inf")
    return err, bool(err <= tolerance)


PAPER = {"paper": {}}  # the remedies knob when a case names none: the paper's scheme only


def search(study, run_case: CaseRuns, entry: dict, tolerances: dict) -> tuple[list[dict], dict]:
    """The configurations of the knobs from the least work up (particles x steps, then sweeps, then the
    remedies in their listed order, the paper's scheme first); the first that passes is the cheapest.

    ``knobs.remedies`` (beyond the paper, issue 14): named sets of overrides; a combination the case
    schema refuses (e.g. the symmetric order with one sweep) is not a configuration.  Work counts
    particles x steps only: a remedy's extra cost per step shows in the table's wall time.
    """
    sets = entry.get("set") or {}
    case0, setup0, res0, fom0 = run_case(entry["case"], sets)
    remedies = entry["knobs"].get("remedies", PAPER)
    configs = []
    for res, dtf, sw, (rank, remedy) in itertools.product(entry["knobs"]["resolution"], entry["knobs"]["dt"],
                                                           entry["knobs"]["sweeps"], enumerate(remedies)):
        over = {**sets, **knob_overrides(case0, res, dtf, sw), **remedies[remedy]}
        try:
            case = study.load(entry["case"], over)
        except CaseError:
            continue
        setup = case.scene.build(case)
        work = (setup.state.gas.n + setup.state.dust.n) * setup.steps
        configs.append((work, sw, rank, res, dtf, remedy, over))
    configs.sort(key=lambda c: (c[0], c[1], c[2], -c[3], -c[4]))
    rows, cheapest = [], None
    for work, sw, _, res, dtf, remedy, over in configs:  # from the least work up; stop at the first that passes
        case, setup, result, fom = run_case(entry["case"], over)
        exact_fom = None
        if any(c.get("reference") == "exact_scheme" for c in entry["checks"]):
            exact_fom = run_case(entry["case"], {**over, "drag.scheme": "exact", "drag.sweeps": 1})[3]
        row = {"case": entry["name"], "resolution": res, "dt_factor": dtf, "sweeps": sw, "remedy": remedy,
               "work": work, **describe(case, setup, result)}
        ok = True
        for n, check in enumerate(entry["checks"]):
            tol = tolerances[check["claim"]] if "claim" in check else check["tolerance"]
            err, passed = evaluate(check, fom, fom0, exact_fom, tol)
            row[f"check{n}_error"] = err
            row[f"check{n}_tolerance"] = tol
            ok &= passed
        row["passes"] = ok
        rows.append(row)
        if ok:
            cheapest = row
            break
    return rows, cheapest


def measure(study) -> dict:
    """Every declared case as it stands, and the cheapest configuration of each searched case; the
    tables economy_cases, economy_trials and economy_cheapest."""
    cfg, run_case = study.config, CaseRuns(study)
    tolerances = claim_tolerances(study.decl["files"])
    for entry in cfg["cases"]:
        unknown = [c["claim"] for c in entry["checks"] if "claim" in c and c["claim"] not in tolerances]
        if unknown:
            raise ValueError(f"{study.decl['path']}: a check of {entry['name']} names claim '{unknown[0]}', "
                             f"which none of its files holds ({', '.join(study.decl['files'])})")
    m, listing = {}, []
    for path in sorted(map(Path, study.decl["cases"])):
        case, setup, result, _ = run_case(path, {})
        row = {"case": path.stem, **describe(case, setup, result)}
        listing.append(row)
        for key in ("physics", "n_gas", "n_dust", "steps", "wall_seconds", "pair_updates"):
            m[f"{path.stem}_{key}"] = row[key]
    trials, cheap_rows = [], []
    for entry in cfg["cases"]:
        rows, cheapest = search(study, run_case, entry, tolerances)
        trials += rows
        n = entry["name"]
        m[f"{n}_configurations_tried"] = len(rows)
        m[f"{n}_cheapest_found"] = int(cheapest is not None)
        if cheapest is not None:
            for key in ("resolution", "dt_factor", "sweeps", "remedy", "n_gas", "n_dust", "steps", "dt",
                        "wall_seconds"):
                m[f"{n}_cheapest_{key}"] = cheapest[key]
            case0, setup0, res0, _ = run_case(entry["case"], entry.get("set") or {})
            m[f"{n}_cheapest_work_fraction"] = cheapest["work"] / ((setup0.state.gas.n + setup0.state.dust.n)
                                                                   * setup0.steps)
            m[f"{n}_cheapest_wall_fraction"] = cheapest["wall_seconds"] / res0.wall_time
        cheap_rows.append({"case": n, "checks": "; ".join(c["why"] for c in entry["checks"]),
                           **({k: cheapest[k] for k in ("resolution", "dt_factor", "sweeps", "remedy", "n_gas",
                                                          "n_dust", "steps", "dt", "wall_seconds")} if cheapest
                              else {"resolution": "none passes"})})
    study.table("economy_cases", pd.DataFrame(listing))
    study.table("economy_trials", pd.DataFrame(trials))
    study.table("economy_cheapest", pd.DataFrame(cheap_rows))
    m["cases"] = [r["case"] for r in listing]
    m["wall_seconds_all_cases"] = float(sum(r["wall_seconds"] for r in listing))
    for entry in cfg["cases"]:
        if not m[f"{entry['name']}_cheapest_found"]:
            for key in CHEAPEST:
                base.unmeasured(m, f"{entry['name']}_cheapest_{key}", "no configuration of the knobs passes every check")
    return m


CHEAPEST = ("resolution", "dt_factor", "sweeps", "remedy", "n_gas", "n_dust", "steps", "dt", "wall_seconds",
            "work_fraction", "wall_fraction")


def metric_names(decl: dict) -> set[str]:
    """The names this module writes: every declared case file, and every case the config searches."""
    searched = [e["name"] for e in decl["config"]["cases"]]
    names = base.declare("{c}_{k}", c=[Path(p).stem for p in decl["cases"]],
                         k=("physics", "n_gas", "n_dust", "steps", "wall_seconds", "pair_updates"))
    names |= base.declare("{n}_cheapest_{k}", n=searched, k=CHEAPEST)
    names |= base.declare("{n}_configurations_tried", "{n}_cheapest_found", n=searched)
    return names | {"cases", "wall_seconds_all_cases"}
