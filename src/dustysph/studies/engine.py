"""The one engine every study runs through: its runs, its measurement, its robustness, its figures.

A study is a declaration (``dustysph.studies.declaration``) and a measurement module, whose

    metric_names(decl) -> set[str]      the names its metrics file holds
    measure(study: Study) -> dict       the metrics, from ``study.runs`` (and ``study.run`` / ``study.load``)

are all the engine asks of it.  :class:`Study` hands the module its runs, made in this process on first
use; under a robustness variation (``dustysph.studies.variations``) the same ``measure`` is called on a
:class:`Study` whose every run and every loaded case has the variation applied, so a variation is the
same measurement with one choice changed, never a copy of it.  Four verbs (``python -m dustysph.studies``):

``measure``   the study's metrics (``results/metrics/<name>.json``) and tables;
``vary``      its metrics under one variation (``results/robustness/<name>_<variation>.json``);
``merge``     the variations joined (``results/metrics/robustness_<name>.json``, where a claim's
              ``robustness: {from: robustness_<name>}`` finds ``<name>.<key>@<variation>``);

Its figures are drawn apart, by its ``plots`` module from the metrics and tables alone
(``python -m dustysph.plots``), so that restyling one reruns nothing here.

Each verb seals what it read and wrote (``results/digests/``, ``dustysph.chain``).
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path

from .. import paths, records
from . import base, declaration, variations


class NotRerun(KeyError):
    """A run a variation does not rerun (``robustness.runs``): its metrics are unmeasured."""


@dataclass
class Run:
    """One finished run: its validated case, the setup it was built into, and what it produced."""

    label: str
    case: object   # case.Case
    setup: object  # scenes.common.Setup
    result: object  # runner.RunResult
    references: bool = True  # whether its metrics include the scene's exact references (declaration.references)
    _metrics: dict | None = field(default=None, repr=False)

    @property
    def frames(self) -> list:
        return self.result.frames

    @property
    def diverged(self) -> bool:
        return bool(self.result.diverged)

    @property
    def metrics(self) -> dict:
        """The scene's figures of merit of this run (``scene.metrics(case, setup, frames)``), computed once;
        without the scene's exact references (``REFERENCES``) where the study does not ask for them."""
        if self._metrics is None:
            from ..scenes import measure

            self._metrics = measure(self.case, self.setup, self.result.frames, self.references)
        return self._metrics

    def summary(self) -> dict:
        """The run's summary.json as ``dustysph run`` writes it (with ``--references`` where the study asks for them)."""
        from ..runner import summary

        return summary(self.case, self.setup, self.result, references=self.references)


class Runs(Mapping):
    """The declared runs of a study, by label, each made on first use (and kept).

    Under a variation only the runs it reruns are present; asking for another raises :class:`NotRerun`.
    """

    def __init__(self, study: "Study"):
        self._study = study
        self._plan = study.plan()
        self._made: dict[str, Run] = {}

    def __getitem__(self, label: str) -> Run:
        if label not in self._plan:
            if label in self._study.decl["runs"]:
                raise NotRerun(label)
            raise KeyError(f"{self._study.name}: no run '{label}'")
        if label not in self._made:
            self._made[label] = self._study.run(self._study.decl["case"], self._plan[label], label=label)
        return self._made[label]

    def __iter__(self) -> Iterator[str]:
        return iter(self._plan)

    def __len__(self) -> int:
        return len(self._plan)


class Study:
    """What a measurement module sees: the declaration, its config, its runs, and a way to make more.

    ``variation`` is None for the study itself, else the label of the robustness variation it is
    measured under; :meth:`load` and :meth:`run` apply it to every case, so a module that makes its own
    runs is varied like one that uses ``runs``.
    """

    def __init__(self, decl: dict, out: Path, variation: str | None = None):
        self.decl = decl
        self.name = decl["name"]
        self.config = decl["config"]
        self.out = Path(out)
        self.variation = variation
        rob = variations.spec(decl) if variation is not None else None
        if variation is not None and variation not in rob["variations"]:
            raise ValueError(f"{decl['path']}: robustness: no variation '{variation}'")
        self.change = rob["variations"][variation] if rob is not None else None
        self._rerun = None if rob is None else declaration.rerun(decl, variation)
        self._tables: dict[str, object] = {}
        self.runs = Runs(self)

    # -- runs ------------------------------------------------------------------------------------

    def plan(self) -> dict[str, dict]:
        """{label: overrides} of the runs this measurement makes (under a variation: those it reruns)."""
        runs = self.decl["runs"]
        return dict(runs) if self._rerun is None else {k: v for k, v in runs.items() if k in self._rerun}

    def wants(self, part: str) -> bool:
        """Whether this measurement includes ``part`` (a run label, or a part the module names):
        always for the study itself; under a variation, when ``robustness.runs`` lists it (or lists nothing)."""
        return self._rerun is None or part in self._rerun

    def overrides(self, case_path, overrides: dict | None = None) -> dict:
        """The overrides a run is made with: its own, and the variation's (``variations.apply``)."""
        overrides = dict(overrides or {})
        return overrides if self.change is None else variations.apply(case_path, overrides, self.change)

    def load(self, case_path, overrides: dict | None = None):
        """A validated case with the overrides (and the variation)."""
        return base.load(case_path, self.overrides(case_path, overrides))

    def run(self, case_path, overrides: dict | None = None, label: str = "") -> Run:
        """A run made in this process (the variation applied)."""
        from ..runner import simulate

        case = self.load(case_path, overrides)
        setup, result = simulate(case, progress=False)
        return Run(label, case, setup, result, declaration.references(self.decl, self.variation, label))

    # -- other studies, tables ---------------------------------------------------------------------

    def metrics_of(self, study: str) -> dict:
        """The metrics of a study this one reads (``inputs``); under a variation, that study's own
        metrics under the same variation (unmeasured where it does not define it)."""
        if study not in self.decl["inputs"]:
            raise KeyError(f"{self.decl['path']}: reads '{study}', which is not among its inputs")
        if self.variation is None:
            return base.read_json(paths.metrics_file(study, self.out))
        rerun = base.read_json(paths.metrics_file(f"robustness_{study}", self.out))
        return variations.under(study, rerun, self.variation)

    def table(self, name: str, frame) -> None:
        """Keep a table to write with the metrics (a variation writes none)."""
        if name not in self.decl["tables"]:
            raise KeyError(f"{self.decl['path']}: table '{name}' is not declared (tables:)")
        self._tables[name] = frame


def module(decl: dict, role: str = "measure"):
    """The module a declaration names for ``role`` (measure or plots)."""
    return importlib.import_module(decl[role])


def metric_names(decl: dict) -> set[str]:
    return set(module(decl).metric_names(decl))


def _checked(decl: dict, metrics: dict, names: set[str], variation: str | None) -> dict:
    """The metrics with every declared name present: one the measurement did not give is unmeasured."""
    extra = sorted(k for k in metrics if not k.endswith(base.UNMEASURED) and k not in names)
    if extra:
        raise RuntimeError(f"{decl['name']}: measured names it does not declare: {extra[:5]}")
    out = dict(metrics)
    for k in sorted(names - set(metrics)):
        if variation is None:
            raise RuntimeError(f"{decl['name']}: declared metric '{k}' was not measured")
        base.unmeasured(out, k, f"not rerun under {variations.label(decl, variation)}")  # as the report names it
    return out


def measure(decl: dict, out: Path) -> None:
    """The study itself: its metrics file and its tables."""
    study = Study(decl, out)
    metrics = module(decl).measure(study)
    missing = sorted(set(decl["tables"]) - set(study._tables))
    if missing:
        raise RuntimeError(f"{decl['name']}: declared table '{missing[0]}' was not written")
    for name, frame in sorted(study._tables.items()):
        base.write_csv(paths.table_file(name, out), frame)
    base.write_metrics(out, decl["name"], metrics, metric_names(decl))


def measure_under(decl: dict, variation: str, out: Path) -> dict:
    """The study's metrics under one variation, as ``<name>.<key>@<variation>`` (unmeasured with the reason
    where a run is not rerun, diverges, or the variation is ``large_only`` outside ``large``)."""
    names = metric_names(decl)
    rob = variations.spec(decl)
    if variation not in rob["variations"]:
        raise ValueError(f"{decl['path']}: robustness: no variation '{variation}'")
    m = {}
    if variation in rob.get("large_only", []) and not decl["large"]:
        for k in names:
            base.unmeasured(m, k, "rerun only with --config 'studies={large: true}' (costly)")
    else:
        # non-finite numbers as the study's own metrics file holds them (null with the reason)
        m = _checked(decl, records.finite(module(decl).measure(Study(decl, out, variation))), names, variation)
    part = {}
    for k in sorted(names):
        key = f"{decl['name']}.{k}@{variation}"
        part[key] = m.get(k)
        if m.get(k) is None:
            part[key + base.UNMEASURED] = m.get(k + base.UNMEASURED) or f"not measured under {variation}"
    return part


def robustness_names(decl: dict) -> set[str]:
    """Every name ``robustness_<name>.json`` holds: each metric of the study under each variation."""
    own = metric_names(decl)
    return {f"{decl['name']}.{k}@{v}" for k in own for v in variations.spec(decl)["variations"]} | {"variation_labels"}


def merge(decl: dict, out: Path, parts: dict | None = None) -> None:
    """robustness_<name>.json: the parts of every variation joined; ``parts`` {variation: part} when this
    step measured them itself (else each is read from its file, the output of another step)."""
    rob = variations.spec(decl)
    m = {}
    for v in rob["variations"]:
        m.update(parts[v] if parts is not None else base.read_json(paths.robustness_part(decl["name"], v, out)))
    m["variation_labels"] = {v: variations.label(decl, v) for v in rob["variations"]}
    base.write_metrics(out, f"robustness_{decl['name']}", m, robustness_names(decl))


def run_verb(verb: str, decl: dict, out: Path, variation: str | None = None) -> int:
    """One verb of the engine, sealed (its digests written); a broken link of the chain is one line, exit 2."""
    from ..codebase import measure_code

    code = measure_code(decl)
    if verb == "measure":
        return base.study_main(f"study_{decl['name']}", out, lambda: measure(decl, out), code)
    if verb == "merge":
        return base.study_main(f"robustness_{decl['name']}", out, lambda: merge(decl, out), code)
    if verb == "vary":
        # one job of a study whose robustness is split (``declaration.jobs``: one variation, or several
        # joined by commas, then `merge`), or all of them, then joined in the same step (``split: false``:
        # one job, robustness_<name>)
        every = variation == "all"
        chosen = list(variations.spec(decl)["variations"]) if every else variation.split(",")

        def action():
            parts = {}
            for v in chosen:
                print(f"{decl['name']}: under {v}", flush=True)
                parts[v] = measure_under(decl, v, out)
                base.write_json(paths.robustness_part(decl["name"], v, out), parts[v])
            if every:
                merge(decl, out, parts)

        step = f"robustness_{decl['name']}" if every else declaration.job_step(decl["name"], chosen)
        return base.study_main(step, out, action, code)
    raise ValueError(f"unknown verb {verb!r}")
