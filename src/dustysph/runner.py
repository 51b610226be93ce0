"""Running a case: the step loop, divergence detection, progress, outputs.

Divergence (``divergence``) is checked after every step, and the run stops
at the first step that fails a check:

* a non-finite position, velocity, density or volume fraction;
* a speed beyond ``run.runaway_factor`` times the reference speed (the
  largest initial speed, or c when pressure is on, or 1);
* in drag-only runs, kinetic energy growing by more than ``run.energy_rtol``
  in one step (drag must dissipate it).

The state that failed is not kept: the frames end with the last good step,
and the summary records ``diverged``, ``diverged_step`` (the step that
failed) and the reason.  A diverged run is a result (exit status 3 from the
CLI), not an error.
"""

from __future__ import annotations

import hashlib
import json
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .chain import source_digest
from .config import Case, CaseError, Limits
from .integrators import STEPPERS
from .io import (atomic_write_bytes, atomic_write_text, canonical_json, particle_rows, provenance,
                 remove_stale_temporaries)


@dataclass
class RunResult:
    """What a run produced.  ``frames`` holds (step, t, State) for every output step."""

    frames: list
    diverged: bool = False
    diverged_step: int | None = None
    reason: str = ""
    wall_time: float = 0.0
    counters: dict = field(default_factory=dict)


def reference_speed(setup) -> float:
    s = setup.state
    v = s.max_speed()
    if setup.model.pressure:
        v = max(v, setup.model.c)
    return v if v > 0 else 1.0


def divergence(prev, new, setup, factor: float, energy_rtol: float, ke_check: bool) -> str:
    """Why ``new`` is a divergence, or '' if it is not."""
    if not new.finite():
        return f"non-finite value at step {new.step}"
    vmax = new.max_speed()
    vref = reference_speed(setup)
    if vmax > factor * vref:
        return f"speed {vmax:.3g} exceeds {factor:g} x the reference speed {vref:.3g} at step {new.step}"
    if ke_check:
        ke0, ke1 = prev.kinetic_energy(), new.kinetic_energy()
        if ke1 > ke0 * (1.0 + energy_rtol) + 1e-300:
            return (f"kinetic energy grew by a factor {ke1 / ke0:.6g} at step {new.step}; "
                    "drag alone must dissipate it")
    return ""


def check_setup(case: Case, setup, limits: Limits | None = None) -> None:
    """Refuse a built setup that cannot run, or that asks for more than ``limits``.

    These are the checks that need the scene's numbers (the particle spacing,
    the smoothing length, dt from a Courant number).
    """
    t = case["time"]
    dt_key = "time.dt" if t["dt"] is not None else "time.courant"
    if not (math.isfinite(setup.dt) and setup.dt > 0.0):
        raise CaseError(dt_key, f"gives the time step dt = {setup.dt!r}, which must be finite and > 0")
    h = setup.model.h
    if not (math.isfinite(h) and h > 0.0):
        raise CaseError("kernel.h_factor", f"gives the smoothing length h = {h!r}, which must be finite and > 0")
    box = setup.model.box
    if box is not None and box.periodic and np.any(2.0 * setup.model.radius >= box.length):
        raise CaseError("kernel.h_factor", f"the kernel support 2h = {setup.model.radius:.6g} must be less than "
                                           f"half the periodic box, {float(np.min(box.length)):.6g}/2")
    if limits is not None:
        key_steps = "time.steps" if t["steps"] is not None else "time.t_end"
        n_g, n_d = setup.state.gas.n, setup.state.dust.n
        limits.check(n_g + n_d, setup.steps, case["output.every"],
                     key_n="gas.n" if n_g >= n_d else "dust.n", key_steps=key_steps)


def prepare(case: Case, limits: Limits | None = None):
    """Build a case's setup and check it (``check_setup``); bad values raise CaseError."""
    try:
        setup = case.scene.build(case)
    except (ZeroDivisionError, OverflowError) as exc:
        raise CaseError("time", f"the time step or the step count is out of range ({exc})") from None
    except MemoryError:
        raise CaseError("gas.n", "the initial state does not fit in memory; lower the particle counts "
                                 "or the limits (--max-particles)") from None
    check_setup(case, setup, limits)
    return setup


def simulate(case: Case, setup=None, progress: bool | None = None) -> tuple[object, RunResult]:
    """Run a validated case in memory.  Returns (setup, result).

    ``result.wall_time`` is kept in memory only: the files a run writes
    depend on nothing but the case, the code and the libraries.
    """
    setup = setup or prepare(case)
    step = STEPPERS[setup.stepper]
    every = case["output.every"]
    factor, rtol = case["run.runaway_factor"], case["run.energy_rtol"]
    ke_check = setup.stepper == "drag_only"
    if progress is None:
        progress = sys.stderr.isatty()
    state = setup.state
    frames = [(0, 0.0, state)]
    result = RunResult(frames)
    t0 = time.perf_counter()
    bar = None
    if progress and setup.steps >= 50:
        from tqdm import tqdm

        bar = tqdm(total=setup.steps, desc=case.scene.NAME, unit="step", file=sys.stderr, leave=False)
    with np.errstate(all="ignore"):
        for n in range(setup.steps):
            new = step(setup.model, state, setup.dt)
            reason = divergence(state, new, setup, factor, rtol, ke_check)
            if reason:
                result.diverged, result.diverged_step, result.reason = True, new.step, reason
                break
            state = new
            if state.step % every == 0 or n == setup.steps - 1:
                frames.append((state.step, state.t, state))
            if bar is not None:
                bar.update(1)
    if bar is not None:
        bar.close()
    if frames[-1][2] is not state:
        frames.append((state.step, state.t, state))
    result.wall_time = time.perf_counter() - t0
    result.counters = dict(setup.model.counters)
    return setup, result


def _jsonable(x):
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    if isinstance(x, (np.floating,)):
        return float(x)
    if isinstance(x, (np.integer,)):
        return int(x)
    return x


def summary(case: Case, setup, result: RunResult) -> dict:
    fom = {}
    if result.frames:
        try:
            fom = case.scene.metrics(case, setup, result.frames)
        except (FloatingPointError, ValueError, np.linalg.LinAlgError) as exc:  # a diverged run may have none
            fom = {"error": str(exc)}
    return _jsonable({
        "case": case.doc,
        "case_hash": case.hash,
        "source": case.source,
        "scene": case.scene.NAME,
        "stepper": setup.stepper,
        "physics": {k: v for k, v in case["physics"].items() if v},
        "dt": setup.dt,
        "steps": setup.steps,
        "steps_done": result.frames[-1][0],
        "h": setup.model.h,
        "dp": setup.dp,
        "n_gas": setup.state.gas.n,
        "n_dust": setup.state.dust.n,
        "diverged": result.diverged,
        "diverged_step": result.diverged_step,
        "divergence_reason": result.reason,
        "pair_updates": result.counters.get("pair_updates", 0),
        "figures_of_merit": fom,
        "provenance": provenance(),
        "source_sha256": source_digest(),  # the solver source the run was made with (dustysph.chain)
    })


OUTPUTS = ("particles.csv", "summary.json")


def invalidate(out_dir: str | Path) -> None:
    """Before a run starts: remove the previous run's completion mark (and stale temporaries),
    so a run killed midway never leaves the old outputs looking like its own."""
    out = Path(out_dir)
    remove_stale_temporaries(out, OUTPUTS)
    marker = out / "summary.json"
    if marker.is_file():
        marker.unlink()


def finished(out_dir: str | Path) -> bool:
    """Whether ``out_dir`` holds a finished run: a summary.json whose particles_sha256 is that of particles.csv."""
    out = Path(out_dir)
    try:
        summ = json.loads((out / "summary.json").read_text())
        rows = (out / "particles.csv").read_bytes()
    except (OSError, ValueError):
        return False
    return summ.get("particles_sha256") == hashlib.sha256(rows).hexdigest()


def write_outputs(out_dir: str | Path, case: Case, setup, result: RunResult) -> dict:
    """Write particles.csv, then summary.json, each atomically (temporary file + rename).

    summary.json is the mark of a finished run: it is removed first and
    written last, and it records the SHA-256 of the particles.csv it belongs
    to, so an interrupted rewrite never leaves an old summary beside new
    particles.
    """
    out = Path(out_dir)
    summ = summary(case, setup, result)
    marker = out / "summary.json"
    invalidate(out)
    rows = particle_rows(result.frames).encode("utf-8")
    summ["particles_sha256"] = hashlib.sha256(rows).hexdigest()
    atomic_write_bytes(out / "particles.csv", rows)
    atomic_write_text(marker, canonical_json(summ))
    return summ
