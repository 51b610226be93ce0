"""What the scenes share: lattices, phases, and the model a case switches on."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..config import Case, step_count
from ..model import DragModel, Model, ViscosityModel
from ..pairs import Box
from ..state import Phase, State


@dataclass(frozen=True)
class Setup:
    """Everything a run needs: the initial state, the model, dt and the step count."""

    state: State
    model: Model
    dt: float
    steps: int
    stepper: str
    dp: float  # gas particle spacing


def lattice(xmin: float, xmax: float, n: int, placement: str) -> tuple[np.ndarray, float]:
    """n sites with spacing (xmax - xmin)/n: cell centres, or starting on xmin."""
    dp = (xmax - xmin) / n
    offset = 0.5 if placement == "cell_centred" else 0.0
    return xmin + (np.arange(n) + offset) * dp, dp


def phase(x: np.ndarray, v: np.ndarray | float, m: np.ndarray | float, rhohat, theta) -> Phase:
    n = x.size
    return Phase(
        x=x.reshape(n, 1).astype(float),
        v=np.broadcast_to(np.asarray(v, dtype=float), (n,)).reshape(n, 1).copy(),
        m=np.broadcast_to(np.asarray(m, dtype=float), (n,)).copy(),
        rhohat=np.broadcast_to(np.asarray(rhohat, dtype=float), (n,)).copy(),
        theta=np.broadcast_to(np.asarray(theta, dtype=float), (n,)).copy(),
    )


def uniform_phases(case: Case, x_g: np.ndarray, x_d: np.ndarray, dp_g: float, dp_d: float) -> State:
    """Both phases uniform with the case's densities, fractions and velocities; m = rhohat dp."""
    rh_g = case["gas.rho"] * case["gas.theta"]
    rh_d = case["dust.rho"] * case["dust.theta"]
    gas = phase(x_g, case["gas.v0"], rh_g * dp_g, rh_g, case["gas.theta"])
    dust = phase(x_d, case["dust.v0"], rh_d * dp_d, rh_d, case["dust.theta"])
    return State(gas, dust)


def build_model(case: Case, dp: float, boundary=None) -> Model:
    """The model the case's ``physics`` section switches on."""
    ph = case["physics"]
    dom = case["domain"]
    box = Box(np.array([dom["xmin"]]), np.array([dom["xmax"]]), periodic=dom["periodic"])
    drag = None
    if ph["drag"]:
        d = case["drag"]
        drag = DragModel(K=d["K"], scheme=d["scheme"], sweeps=d["sweeps"], order=d["order"], seed=d["seed"],
                         eta2=d["eta2"], sweep_dt=d["sweep_dt"], fast=case["run.fast"])
    visc = None
    if ph["viscosity"]:
        v = case["viscosity"]
        visc = ViscosityModel(alpha=v["alpha"], beta=v["beta"], eta2=v["eta2"])
    return Model(
        dim=1,
        h=case["kernel.h_factor"] * dp,
        rho_d=case["dust.rho"],
        box=box if dom["periodic"] else None,
        drag=drag,
        pressure=ph["pressure"],
        c=case["gas.c"],
        viscosity=visc,
        gravity=np.array([-case["gravity.g"]]) if ph["gravity"] else None,
        continuity=ph["continuity"],
        void_fraction=case["density.void_fraction"],
        dust_density=case["dust.density"],
        boundary=boundary,
    )


def time_grid(case: Case, model: Model) -> tuple[float, int]:
    t = case["time"]
    dt = t["dt"] if t["dt"] is not None else t["courant"] * model.h / model.c
    steps = t["steps"] if t["steps"] is not None else step_count(t["t_end"], dt)
    return float(dt), int(steps)


def stepper_name(case: Case) -> str:
    if case["integrator"] != "auto":
        return case["integrator"]
    ph = case["physics"]
    only_drag = not (ph["pressure"] or ph["viscosity"] or ph["gravity"] or ph["continuity"] or ph["walls"])
    return "drag_only" if only_drag else "predictor_corrector"


def make_setup(case: Case, state: State, dp: float, boundary=None) -> Setup:
    model = build_model(case, dp, boundary)
    dt, steps = time_grid(case, model)
    return Setup(state, model, dt, steps, stepper_name(case), dp)
