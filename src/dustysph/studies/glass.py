"""The dusty wave on relaxed (glass) particles, and where an M4 glass exists (issue 20).

The runs (``workflow/studies/glass.yaml``) start on glasses the workflow relaxed once
(``glasses:``, ``dustysph glass``); they are measured as the lattice study measures its runs
(``studies.lattice``: the phase and damping errors against the exact dispersion relation, their
slopes in N, the glass's summed drag rate), and beside them:

* ``glass_<name>__density_rms``, ``__density_max``, ``__iterations``: how uniform each glass is (the
  relative rms and largest deviation of its summation density, ``glass.relax``) and what it took;
* ``pairing_h<H>__paired_fraction``, ``__density_rms``: the relaxation of ``config.pairing`` (n^2
  particles, one seed) at each h/dx of the list without refusing a paired result: the fraction of
  particles with a neighbour closer than ``glass.PAIR_BAR`` dx (the M4 pairing instability,
  Dehnen & Aly 2012), zero where a glass exists.
"""

from __future__ import annotations

from .. import glass, paths
from . import lattice

GLASS_KEYS = ("density_rms", "density_max", "iterations")
PAIRING_KEYS = ("paired_fraction", "density_rms")


def metric_names(decl: dict) -> set[str]:
    names = lattice.declared_names(decl["runs"])
    names |= {f"glass_{g}__{k}" for g in decl["glasses"] for k in GLASS_KEYS}
    pairing = decl["config"]["pairing"]
    names |= {f"pairing_h{lattice.h_slug(h)}__{k}" for h in pairing["h_over_dx"] for k in PAIRING_KEYS}
    return names


def measure(study) -> dict:
    m = lattice.lattice_study_metrics(lattice.runs_of(study))
    for name in study.decl["glasses"]:
        meta = glass.read_glass(paths.glass_file(study.name, name, study.out)).meta
        for key in GLASS_KEYS:
            m[f"glass_{name}__{key}"] = meta[key]
    if study.wants("pairing"):
        p = study.config["pairing"]
        for h in p["h_over_dx"]:
            g = glass.relax(p["n"], h, p["seed"], 2, refuse=False)
            for key in PAIRING_KEYS:
                m[f"pairing_h{lattice.h_slug(h)}__{key}"] = g.meta[key]
    return m
