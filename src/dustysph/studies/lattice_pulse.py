"""The wave test's pulse over h/dx beside the linearised SPH operator on its lattice (issue 20): the
runs of ``workflow/studies/lattice_pulse.yaml``, measured by ``studies.lattice.pulse_metrics``."""

from __future__ import annotations

from . import lattice


def metric_names(decl: dict) -> set[str]:
    return lattice.pulse_declared_names(decl["runs"])


def measure(study) -> dict:
    return lattice.pulse_metrics(lattice.runs_of(study))
