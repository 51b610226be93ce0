"""Running a case: the step loop, divergence detection, progress, outputs."""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .config import Case
from .integrators import STEPPERS
from .io import atomic_write_text, canonical_json, particle_rows, provenance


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


def simulate(case: Case, setup=None, progress: bool | None = None) -> tuple[object, RunResult]:
    """Run a validated case in memory.  Returns (setup, result)."""
    setup = setup or case.scene.build(case)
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
        "wall_time_s": result.wall_time,
        "figures_of_merit": fom,
        "provenance": provenance(),
    })


def write_outputs(out_dir: str | Path, case: Case, setup, result: RunResult) -> dict:
    out = Path(out_dir)
    summ = summary(case, setup, result)
    atomic_write_text(out / "particles.csv", particle_rows(result.frames))
    atomic_write_text(out / "summary.json", canonical_json(summ))
    return summ
