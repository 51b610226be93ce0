"""Regression baselines for the headline numbers of the drag-only tests."""

from pathlib import Path

import numpy as np
import pytest

from dustysph.paths import STUDY_DECLARATIONS
from dustysph.studies import declaration, engine, table1

CASES = Path(__file__).resolve().parents[1] / "cases"


@pytest.fixture(scope="module")
def table1_results(tmp_path_factory):
    """Table I measured through the engine, from its declaration's runs (workflow/studies/table1.yaml)."""
    decl = declaration.load(STUDY_DECLARATIONS / "table1.yaml")
    return table1.compute(engine.Study(decl, tmp_path_factory.mktemp("table1")).runs)


def test_table1(table1_results, num_regression):
    table, _, _ = table1_results
    # Velocities of order 1 after <= 15 steps of a deterministic code: anything beyond a few ulps of
    # drift is a change of method. atol covers the 1e-20 tail of exp(-K t) at K = 1.
    num_regression.check({c: table[c].to_numpy(dtype=float) for c in ("exact_continuum", "exact_sph", "A", "B")},
                         default_tolerance=dict(rtol=1e-10, atol=1e-14))


def test_table1_findings(table1_results, num_regression):
    _, _, m = table1_results
    keys = ("paper_exact_implied_rate", "summed_rate_cell_centred", "summed_rate_lattice",
            "B_full_dt_vs_paper_B_max", "A_vs_exact_sph_max", "B_vs_exact_sph_max",
            "A_K1_floor_bulk_mass", "A_K1_floor_intrinsic_mass")
    num_regression.check({k: np.array([m[k]]) for k in keys}, default_tolerance=dict(rtol=1e-9, atol=1e-14))
    # what the report says about them, checked in words
    assert m["best_B_sweep_dt"] == "full" and m["best_A_sweep_dt"] == "split"
    assert m["best_A_placement"] == "cell_centred"


def test_two_stage_follows_exact_decay(table1_results):
    table, _, _ = table1_results
    small = table[table["K"] <= 0.1]
    # (4.4): per-step error 0.01 b^2 with b = K dt/rhohat_d <= 0.3, i.e. < 1e-3 relative over 15 steps
    assert np.abs(small["A"] - small["exact_sph"]).max() < 1e-3
    # backward Euler's error is 0.5 b^2 per step: an order of magnitude larger
    assert np.abs(small["B"] - small["exact_sph"]).max() > 10 * np.abs(small["A"] - small["exact_sph"]).max()
