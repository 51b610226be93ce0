"""Running a case: the checks before a run, the step loop, divergence detection, progress, outputs.

Before anything is computed (``check_setup``, called by ``prepare``), a
built setup is refused with a CaseError naming the key (exit status 2) when
it cannot give a meaningful run: a non-finite dt or h; a kernel wider than the
domain (or than half a periodic box); positions too far from the origin for
floats to resolve the particle spacing; an unphysical initial state (see
``unphysical``); drag switched on with no gas-dust pair within the kernel, or
pressure with no gas-gas pair; coincident gas and dust particles with
``drag.eta2 = 0`` (3.3 divides by zero); drag coefficients that overflow;
the ``exact`` scheme where its cost is unbounded; and anything beyond the
resource limits, including the estimated computing time (``estimate_seconds``).

After every step the run stops at the first step that fails a check
(``divergence``), in every stepper alike:

* a non-finite position, velocity, density or volume fraction, or an
  arithmetic failure inside the step;
* an unphysical state: a density rhohat <= 0, a gas void fraction outside
  (0, 1 + VOID_FRACTION_SLACK], a dust volume fraction outside (0, 1];
* a speed beyond ``run.runaway_factor`` times the reference speed (the
  largest initial speed, c when pressure is on, g t_end when gravity is on);
* kinetic energy gained in the drag update by more than ``run.energy_rtol``
  relative (drag must dissipate it; ``drag.energy_gain`` computes it on
  velocities scaled by their own maximum, so it is the same at any scale).

The state that failed is not kept: the frames end with the last good step,
and the summary records ``diverged``, ``diverged_step`` (the step that
failed) and the reason.  A diverged run is a result (exit status 3 from the
CLI), not an error.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import sys
import time
from array import array
from collections.abc import Sequence
from dataclasses import astuple, dataclass, field
from pathlib import Path
from typing import NamedTuple

import numpy as np

from . import ahead, drag, memory
from .case import Case, CaseError
from .chain import source_digest
from .config import Limits
from .integrators import STEPPERS
from .lattice import domain as lattice_domain
from .io import OutputDir, canonical_json, json_safe, particle_chunks, provenance
from .pairs import SKIN_MAX_CANDIDATES, expand
from .pairs import count_pairs as pair_count
from .pairs import self_pairs
from .state import Phase, State

try:  # the compiled check is an optional extra; the numpy pass is its oracle
    import numba

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised on machines without numba
    HAVE_NUMBA = False

# The rate form (2.11) of the gas void fraction does not keep theta_g <= 1 exactly where dust leaves a
# region: the paper's falling layer overshoots 1 by 2e-8.  A thousandth of the volume is far beyond that
# round-off of the method and still a small fraction of any dust fraction that matters.
VOID_FRACTION_SLACK = 1e-3
# Positions are resolved when a float step at the largest |x| is at most this fraction of the particle spacing.
POSITION_RESOLUTION = 1e-8


class Frame(NamedTuple):
    """One output of a run: its step number, its time and the state then (``for step, t, state in frames``)."""

    step: int
    t: float
    state: State


class SpilledFrames(Sequence):
    """A run's output frames with all but the first and the last in a file: a sequence of :class:`Frame`,
    each read back when asked for, with the same bits (raw float64).

    The frames of a long run are the largest thing it holds (3D: 48 bytes a particle and frame, 13
    frames at 32^3 per phase 41 MB), and the outputs are formed from them only at the end, so
    ``dustysph run`` keeps them in an unlinked temporary file of its output directory
    (``OutputDir.scratch``): in memory stay the first frame (the setup's state), the last, the one
    read last, and 26 bytes of every other (its step, time, place in the file and which arrays it
    wrote).  Arrays that are the first frame's own (the masses; drag alone holds rhohat and theta)
    are not written again.  A run's phases keep their sizes, so every frame's arrays have the
    first frame's shapes.
    """

    FIELDS = ("x", "v", "m", "rhohat", "theta")

    def __init__(self, fd: int):
        self._fd, self._end = fd, 0
        self._first: Frame | None = None
        self._last: Frame | None = None
        self._step, self._t, self._offset, self._written = (array("q"), array("d"), array("q"), array("H"))
        self._read: tuple[int, Frame] | None = None

    def __len__(self) -> int:
        return len(self._step) + (self._first is not None) + (self._last is not None)

    def _arrays(self, state):
        return [getattr(p, name) for p in (state.gas, state.dust) for name in self.FIELDS]

    def append(self, frame: Frame) -> None:
        if self._first is None:
            self._first = frame
            return
        if self._last is not None:  # the last one goes to the file
            self._spill(self._last)
        self._last = frame

    def _spill(self, frame: Frame) -> None:
        mask, offset = 0, self._end
        for k, (a, a0) in enumerate(zip(self._arrays(frame.state), self._arrays(self._first.state))):
            if a is a0:
                continue  # the first frame's array itself
            if a.shape != a0.shape or a.dtype != a0.dtype:
                raise ValueError("SpilledFrames: a frame's arrays must have the first frame's shapes")
            data = memoryview(np.ascontiguousarray(a)).cast("B")
            while data:
                data = data[os.pwrite(self._fd, data, self._end + a.nbytes - len(data)):]
            self._end += a.nbytes
            mask |= 1 << k
        self._step.append(frame.step)
        self._t.append(frame.t)
        self._offset.append(offset)
        self._written.append(mask)

    def __getitem__(self, k):
        if isinstance(k, slice):
            return [self[i] for i in range(*k.indices(len(self)))]
        k = range(len(self))[k]  # (negative indices, and IndexError)
        if k == 0:
            return self._first
        if k == len(self) - 1:
            return self._last
        if self._read is not None and self._read[0] == k:
            return self._read[1]
        q, offset, mask = k - 1, self._offset[k - 1], self._written[k - 1]
        arrays = []
        for bit, a0 in enumerate(self._arrays(self._first.state)):
            if not mask >> bit & 1:
                arrays.append(a0)
                continue
            a = np.empty(a0.shape, a0.dtype)
            view = memoryview(a).cast("B")
            while view:
                got = os.preadv(self._fd, [view], offset + a.nbytes - len(view))
                if not got:
                    raise OSError(f"the frames' file ended early at frame {k}")
                view = view[got:]
            offset += a.nbytes
            arrays.append(a)
        f = len(self.FIELDS)
        gas, dust = Phase(*arrays[:f]), Phase(*arrays[f:])
        frame = Frame(self._step[q], self._t[q], State(gas, dust, self._t[q], self._step[q]))
        self._read = (k, frame)
        return frame


@dataclass
class RunResult:
    """What a run produced.  ``frames``: a :class:`Frame` for every output step, the first at t = 0 (a list,
    or :class:`SpilledFrames`)."""

    frames: list[Frame]
    diverged: bool = False
    diverged_step: int | None = None
    reason: str = ""
    wall_time: float = 0.0
    counters: dict = field(default_factory=dict)


# -- the checks of a state ---------------------------------------------------------------------


def reference_speed(setup) -> float:
    """The speed scale of a run: the largest initial speed, c when pressure is on, g t_end with gravity.

    Zero when nothing can move (no initial velocity, no pressure, no gravity):
    then drag can create no motion either, which the energy check enforces.
    """
    v = setup.state.max_speed()
    model = setup.model
    if model.pressure:
        v = max(v, model.c)
    if model.gravity is not None:
        v = max(v, float(np.abs(model.gravity).max()) * setup.dt * setup.steps)
    return v


def _where(p, i: int) -> str:
    return f"particle {i} (x = {', '.join(f'{c:.6g}' for c in p.x[i])})"


def _physical(p, top: float) -> bool:
    """Whether every value of the phase is finite, m > 0, rhohat > 0 and 0 < theta <= top: the checks of
    :func:`unphysical`, in one compiled pass when numba is present (a step's few microseconds).  The numpy
    pass may also fail a physical state whose sums overflow; :func:`unphysical` then looks closer."""
    if HAVE_NUMBA and p.x.dtype == np.float64 and p.v.dtype == np.float64 and p.x.ndim == 2:
        return _physical_compiled(p.x, p.v, np.asarray(p.m, dtype=float), np.asarray(p.rhohat, dtype=float),
                                  np.asarray(p.theta, dtype=float), float(top))
    with np.errstate(all="ignore"):
        return bool(np.isfinite(p.x.sum() + p.v.sum() + p.m.sum() + p.rhohat.sum() + p.theta.sum())
                    and p.m.min() > 0.0 and p.rhohat.min() > 0.0 and p.theta.min() > 0.0 and p.theta.max() <= top)


if HAVE_NUMBA:

    @numba.njit(cache=True)
    def _physical_compiled(x, v, m, rhohat, theta, top):  # pragma: no cover - compiled
        for a in range(x.shape[0]):
            for d in range(x.shape[1]):
                if not (np.isfinite(x[a, d]) and np.isfinite(v[a, d])):
                    return False
            if not (m[a] > 0.0 and rhohat[a] > 0.0 and theta[a] > 0.0 and theta[a] <= top
                    and np.isfinite(m[a]) and np.isfinite(rhohat[a])):
                return False
        return True


def unphysical(state) -> tuple[str, str]:
    """(kind, what) for a state that is not physical, kind 'non-finite value' or 'unphysical state'; ('', '') if it is.

    Every position, velocity, mass, density and fraction must be finite;
    masses and densities rhohat > 0; the gas void fraction in
    (0, 1 + VOID_FRACTION_SLACK]; the dust volume fraction in (0, 1].
    """
    phases = [(name, p) for name, p in (("gas", state.gas), ("dust", state.dust)) if p.n]
    if all(_physical(p, 1.0 + VOID_FRACTION_SLACK if name == "gas" else 1.0) for name, p in phases):
        return "", ""  # (one cheap pass; only a state that fails it is examined particle by particle)
    for name, p in phases:
        for label, values in (("position", p.x), ("velocity", p.v), ("mass", p.m), ("density rhohat", p.rhohat),
                              ("volume fraction", p.theta)):
            ok = np.isfinite(values) if values.ndim == 1 else np.isfinite(values).all(axis=1)
            bad = np.flatnonzero(~ok)
            if bad.size:
                i = int(bad[0])
                return "non-finite value", f"{name} {label} of particle {i} is not finite ({bad.size} particles)"
    for name, p in phases:
        top = 1.0 + VOID_FRACTION_SLACK if name == "gas" else 1.0
        fraction = "void fraction theta_g" if name == "gas" else "volume fraction theta_d"
        for label, values, ok, rule in (  # the fraction first: masses and densities follow from it
                (fraction, p.theta, (p.theta > 0.0) & (p.theta <= top), f"must lie in (0, {top:g}]"),
                ("density rhohat", p.rhohat, p.rhohat > 0.0, "must be > 0"),
                ("mass", p.m, p.m > 0.0, "must be > 0")):
            bad = np.flatnonzero(~ok)
            if bad.size:
                i = int(bad[0])
                return "unphysical state", (f"{name} {label} = {values[i]:.6g} at {_where(p, i)}, which {rule} "
                                            f"({bad.size} {name} particles)")
    return "", ""


def divergence(new, setup, factor: float, energy_rtol: float, drag_gain: float = 0.0,
               vref: float | None = None) -> str:
    """Why the state ``new`` is a divergence, or '' if it is not.

    ``drag_gain`` is the relative kinetic energy gained in the step's drag
    update (``drag.energy_gain``, recorded by ``Model.implicit_drag``);
    ``vref`` the reference speed (``reference_speed(setup)`` when not given).
    """
    kind, what = unphysical(new)
    if kind:
        return f"{kind} at step {new.step}: {what}"
    vmax = new.max_speed()
    vref = reference_speed(setup) if vref is None else vref
    if vref > 0.0 and vmax > factor * vref:
        return f"speed {vmax:.3g} exceeds {factor:g} x the reference speed {vref:.3g} at step {new.step}"
    if drag_gain > energy_rtol:
        return (f"kinetic energy grew by a factor {1.0 + drag_gain:.6g} in the drag update at step {new.step}; "
                "drag alone must dissipate it")
    return ""


def advance(setup, state, factor: float, energy_rtol: float, vref: float | None = None):
    """One step of the run's stepper and its checks: (new state, '') or (None, why it diverged)."""
    model = setup.model
    model.counters.pop("drag_energy_gain", None)
    try:
        new = STEPPERS[setup.stepper](model, state, setup.dt)
    except ArithmeticError as exc:  # drag.DragError, a division by zero in compiled code, an overflow
        return None, f"arithmetic failure at step {state.step + 1}: {exc}"
    reason = divergence(new, setup, factor, energy_rtol, model.counters.pop("drag_energy_gain", 0.0), vref)
    return (None, reason) if reason else (new, "")


# -- the checks before a run ---------------------------------------------------------------------


def _spacing(x: np.ndarray, within: float = math.inf) -> float:
    """The smallest distance between distinct positions of one phase (inf for fewer than two); with
    ``within`` finite, inf when none is closer than that (the pair search's distances: with numba no
    kd-tree, and scipy.spatial is half a second to import)."""
    if x.shape[1] == 1 or x.shape[0] < 2:
        xs = np.unique(x[:, 0]) if x.size else x[:, 0]
        return float(np.diff(xs).min()) if xs.size > 1 else math.inf
    if math.isfinite(within):
        r = self_pairs(x, within).r
        r = r[r > 0.0]
        return float(r.min()) if r.size else math.inf
    from scipy.spatial import cKDTree

    xs = np.unique(x, axis=0)
    if xs.shape[0] < 2:
        return math.inf
    return float(cKDTree(xs).query(xs, k=2)[0][:, 1].min())


def _check_geometry(case: Case, setup) -> None:
    model, state = setup.model, setup.state
    dom = lattice_domain(case.doc)
    length = dom.length
    periodic = dom.periodic
    if np.any(periodic & (2.0 * model.radius >= length)):
        raise CaseError("kernel.h_factor", f"the kernel support 2h = {model.radius:.6g} must be less than "
                                           f"half the periodic box, {float(np.min(length[periodic])):.6g}/2")
    if np.any(~periodic & (model.radius >= length)):
        raise CaseError("kernel.h_factor", f"the kernel support 2h = {model.radius:.6g} is wider than the domain, "
                                           f"xmax - xmin = {float(np.min(length[~periodic])):.6g}")
    xmin, xmax = float(np.max(np.abs(dom.lo))), float(np.max(np.abs(dom.hi)))
    far = max(xmin, xmax)
    step = float(np.spacing(far))
    if model.species is None:
        dust_spacing = _spacing(state.dust.x, model.h)  # (only a spacing under h matters below)
    else:  # several species may share sites (they do not interact): each species' own spacing
        dust_spacing = min(_spacing(state.dust.x[model.species == k], model.h) for k in np.unique(model.species))
    spacing = min(setup.dp, dust_spacing, model.h)
    if step > POSITION_RESOLUTION * spacing:
        key = "domain.xmin" if xmin >= xmax else "domain.xmax"
        raise CaseError(key, f"at |x| = {far:.6g} floats are {step:.3g} apart, more than {POSITION_RESOLUTION:g} of "
                             f"the particle spacing {spacing:.6g}: the positions would lose their precision; "
                             "move the domain towards 0")


def _check_initial_state(setup) -> None:
    kind, what = unphysical(setup.state)
    if not kind:
        return
    key = "dust.theta" if "fraction" in what else ("gas" if what.startswith("gas") else "dust")
    dust = setup.state.dust
    hint = ""
    if what.startswith("gas void") and dust.n:
        hint = (f"; the SPH sum (2.10) over {dust.n} dust particles {_spacing(dust.x):.3g} apart, with h = "
                f"{setup.model.h:.3g}, concentrates the dust: more dust particles (dust.n) or less dust avoid it")
    raise CaseError(key, f"the initial state is unphysical: {what}{hint}")


CHECK_CHUNK = 1 << 16  # pairs at a time in the finiteness check of the first step's coefficients (2.6 MB a piece by rows)


def _check_interactions(setup) -> int:
    """The pairs the first step will use exist and give finite coefficients; returns the gas-dust pair count."""
    model, state = setup.model, setup.state
    d = model.drag
    n_pairs = 0
    if d is not None and d.active and state.gas.n and state.dust.n:
        # the list the first step will use (by rows where the step takes them so, ``Model.compact_drag``)
        rows = model.compact_drag()
        pairs = model.gas_dust_rows(state.gas.x, state.dust.x) if rows else model.gas_dust_pairs(state.gas.x,
                                                                                                 state.dust.x)
        if not len(pairs):
            raise CaseError("kernel.h_factor", f"no gas-dust pair lies within the kernel support 2h = "
                                               f"{model.radius:.6g}, so the drag would do nothing")

        def chunks():  # (start, the pairs from there as a PairList): temporaries of a chunk, not of the whole list
            for lo in range(0, len(pairs), CHECK_CHUNK):
                yield lo, (expand(pairs, state.gas.x, state.dust.x, model.box, lo, lo + CHECK_CHUNK) if rows else
                           pairs.take(slice(lo, lo + CHECK_CHUNK)))

        if d.kernel == "paper" and d.eta2 == 0.0:
            for _, piece in chunks():
                if np.any(piece.r == 0.0):
                    p = int(np.flatnonzero(piece.r == 0.0)[0])
                    where = ", ".join(f"{c:.6g}" for c in state.gas.x[piece.i[p]])
                    raise CaseError("drag.eta2", f"is 0 while gas particle {piece.i[p]} and dust particle "
                                                 f"{piece.j[p]} coincide (x = {where}), so (3.3) divides by zero;"
                                                 " use drag.eta2 > 0 (or layout.interleave: staggered)")
        with np.errstate(all="ignore"):  # the coefficients the first step will use (the law (2.14) at |dv| = 1)
            s = model.drag_coefficients(state.gas, state.dust, pairs)
            finite, s_max, beta_max = True, np.nan, np.nan
            for lo, piece in chunks():
                sl = slice(lo, lo + CHECK_CHUNK)
                # beta = dt (m_a + m_j) s r^2, in place (finite or not alike in any order of the products)
                beta = state.gas.m[piece.i]
                beta += state.dust.m[piece.j]
                for factor in (setup.dt, s[sl], piece.r, piece.r):
                    beta *= factor
                finite = finite and bool(np.isfinite(s[sl]).all() and np.isfinite(beta).all())
                s_max, beta_max = np.fmax(s_max, np.fmax.reduce(s[sl])), np.fmax(beta_max, np.fmax.reduce(beta))
        if not finite:  # (the largest values, NaN left out, as np.nanmax gives them)
            key, value = ("drag.K", d.K) if d.law == "constant" else ("drag.cd", d.cd)
            value = ", ".join(f"{k:g}" for k in np.atleast_1d(value))
            raise CaseError(key, f"= {value} makes the drag coefficients (3.3) overflow (largest s_aj = "
                                 f"{s_max:.3g}, dt (m_a + m_j) s_aj r^2 = {beta_max:.3g})")
        n_pairs = len(pairs)
        unknowns = (state.gas.n + state.dust.n) * model.dim
        if d.scheme == "exact" and unknowns > drag.DENSE_EXACT_MAX:
            norm = drag.drag_matrix_norm1(pairs, s, state.gas.m, state.dust.m) * setup.dt  # (A itself not built)
            if not norm <= drag.EXPM_NORM_MAX:
                raise CaseError("drag.scheme", f"exact on {unknowns} unknowns (more than {drag.DENSE_EXACT_MAX}, the "
                                               f"dense limit) needs expm_multiply with ||A dt||_1 = {norm:.3g} every "
                                               f"step, beyond {drag.EXPM_NORM_MAX:g} (its cost grows with it); use "
                                               "a pairwise scheme, exact_be, a smaller time.dt or fewer particles")
    if model.pressure and not len(model.same_phase_pairs(state.gas.x)):
        raise CaseError("kernel.h_factor", f"no gas-gas pair lies within the kernel support 2h = "
                                           f"{model.radius:.6g}, so the pressure would do nothing")
    return n_pairs


def _compiled(model) -> tuple[bool, bool]:
    """(compiled pair search, compiled pair sweeps): numba present, and ``run.fast`` for the sweeps."""
    return drag.HAVE_NUMBA, drag.HAVE_NUMBA and (model.drag is None or model.drag.fast)


def _post_hook(case: Case, name: str, references: bool):
    """The scene's cost hook ``name`` (``metrics_seconds``, ``metrics_bytes``) of its metrics, or None.

    A scene with exact references (``REFERENCES``) estimates those in its hooks: they count only
    when the run computes them (``references``, ``dustysph run --references``)."""
    if getattr(case.scene, "REFERENCES", ()) and not references:
        return None
    return getattr(case.scene, name, None)


def estimate_seconds(case: Case, setup, n_pairs: int, references: bool = False) -> tuple[float, str]:
    """Estimated computing time of a run, and the key that dominates it.

    A cost model, not a measurement: seconds per step measured on the
    development machine (2 shared cores, numba present), within a factor of
    about 2 of the runs it was fitted to: drag_only 1e-4 + 3e-8 n + 1e-8 u + 2.5e-7 p,
    predictor_corrector 8e-4 + 6e-7 n + 1e-8 u + 1.5e-6 p (n particles, p gas-dust pairs, u pair updates
    per step: two_streams 0.10 ms at n = 100, 9.1 ms at 1e5; waves 0.75 ms at
    200, 7.3 ms at 1e4); the ``strang`` stepper solves the drag twice a step, and
    ``drag.reconstruction`` adds its gradient sums, about 1.5e-6 per pair and drag
    solve (as the pressure's); the explicit scheme 2.5e-8 per pair and substep;
    exact_be 4e-7 per unknown and (1 + substeps) for the solves and one sparse LU
    factorization a drag solve (``drag.lu_seconds``, which grows as k^2.6 in 3D); exact
    ``drag.exact_seconds`` per step; plus the scene's post-processing
    (``metrics_seconds`` of the scene, if it has one; that of its exact references only
    with ``references``).

    Without numba (or with ``run.fast: false``) the sweeps are the Python loop:
    2e-6 (1 + dim) s per pair update more (measured on the loaded machine 2.7 us in 1D,
    4.1 in 2D, 5.6 to 9.6 us in 3D from 30,000 to 240,000 pairs as the lists outgrow the
    caches, where the compiled sweep takes 0.01 us), the colour order's colouring 4e-6 s
    per pair and drag solve (its groups are swept by numpy), and the pair search 1e-6 s
    per pair more; the rest is numpy on both paths.
    """
    model, state = setup.model, setup.state
    n = state.gas.n + state.dust.n
    d = model.drag
    sweeps = d.sweeps if d is not None else 0
    drags = 2 if setup.stepper == "strang" else 1  # the Strang stepper solves the drag twice a step
    updates = drags * sweeps * n_pairs
    if setup.stepper == "drag_only":
        # + the pair search and the coefficients, about 2.5e-7 s per gas-dust pair (the dustybox in 3D)
        per_step = 1e-4 + 3e-8 * n + 1e-8 * updates + 2.5e-7 * n_pairs
    else:
        # + the pressure, viscosity and continuity sums over the pair lists, about 1.5e-6 s per gas-dust pair
        # and step (measured on the dusty wave in 2D and 3D, where h = 2 dx gives 50 and 270 neighbours)
        per_step = 8e-4 + 6e-7 * n + 1e-8 * updates + 1.5e-6 * n_pairs
    if d is not None and d.reconstruction != "none":  # the velocity gradients: sums over pairs like the pressure's
        per_step += drags * 1.5e-6 * n_pairs
    search_compiled, sweeps_compiled = _compiled(model)
    if not search_compiled:
        per_step += 1e-6 * n_pairs
    scheme = 0.0
    if d is not None and n_pairs:
        k = n * model.dim
        if d.scheme == "explicit":
            scheme = 2.5e-8 * n_pairs * sweeps * drags
        elif d.scheme == "exact_be":
            scheme = (4e-7 * k * (1 + sweeps) + drag.lu_seconds(k, model.dim)) * drags
        elif d.scheme == "exact":
            scheme = drag.exact_seconds(k, 4 * n_pairs * model.dim**2) * drags
        elif d.order == "colour":  # numpy sweeps its colour groups; the colouring is a Python loop without numba
            per_step += 0.0 if search_compiled else 4e-6 * n_pairs * drags
        elif not sweeps_compiled:
            per_step += 2e-6 * (1 + model.dim) * updates
    post = (_post_hook(case, "metrics_seconds", references) or (lambda c, s: 0.0))(case, setup)
    total = setup.steps * (per_step + scheme) + post
    key = "drag.scheme" if scheme > per_step else ("time.steps" if case["time.steps"] is not None else "time.t_end")
    return total, key


@dataclass(frozen=True)
class PairCounts:
    """The pairs a run lists, counted before any list is built (``count_pairs``)."""

    gas_dust: int = 0
    gas_gas: int = 0
    dust_dust: int = 0


def count_pairs(setup) -> PairCounts:
    """How many pairs of each kind the model will list at the initial positions (``pairs.count_pairs``:
    memory proportional to the particles, not to the pairs): gas-dust for drag or pressure, gas-gas
    for pressure or continuity, dust-dust for the dust density (continuity).  Wall ghosts are not
    counted (a layer of particles a wall)."""
    model, st = setup.model, setup.state
    d = model.drag

    def count(xa, xb=None):
        return pair_count(xa, xb, model.radius, model.box)

    drag_on = d is not None and d.active
    gd = count(st.gas.x, st.dust.x) if st.gas.n and st.dust.n and (drag_on or model.pressure or model.continuity) else 0
    gg = count(st.gas.x) if model.pressure or model.continuity else 0
    dd = count(st.dust.x) if model.continuity and st.dust.n else 0
    return PairCounts(gd, gg, dd)


def estimate_bytes(case: Case, setup, counts: PairCounts, references: bool = False) -> tuple[float, str]:
    """Estimated peak memory of ``dustysph run`` in bytes, and the key that dominates it (the model of
    ``memory``).

    peak = base + particles + frames + pair lists + the largest transient: a piece of particles.csv
    as it is written, the exact schemes' matrices (a dense or sparse exp(-A dt) every step, exact_be's
    LU factors), the scene's exact solution (``metrics_bytes`` of the scene; of its exact references
    only with ``references``), the colour order's regrouped list, a skin list's candidate search, the
    Python loop's lists without numba.
    """
    model, st = setup.model, setup.state
    n, dim = st.gas.n + st.dust.n, model.dim
    d = model.drag
    search_compiled, sweeps_compiled = _compiled(model)
    frames = setup.steps // case["output.every"] + 2
    key_n = "gas.n" if st.gas.n >= st.dust.n else "dust.n"
    summed = (model.pressure or model.continuity) and counts.gas_gas  # the lists the force and density sums use
    rows = model.compact_drag()  # the gas-dust pairs by rows: no separations held (Model.compact_drag)
    listed = memory.pair_bytes(dim) * (counts.gas_gas + counts.dust_dust)
    listed += (memory.rows_pair_bytes() if rows else memory.pair_bytes(dim)) * counts.gas_dust
    listed += memory.FORCE_PAIR_BYTES * (counts.gas_dust + counts.gas_gas + counts.dust_dust) if summed else 0.0
    # a skin list (pairs.SkinList) keeps its candidates' indices, and searched them, where there are at most
    # SKIN_MAX_CANDIDATES (beyond, it only counts them, and tries the narrowest skin, at least a candidate a
    # pair): at least 1.25^dim a pair (the volume ratio), up to SKIN_CANDIDATES times that (2.43 measured in 3D)
    # (by rows, the gas-dust candidates are their partners, 4 bytes each, searched by rows: no list of them)
    candidates = {kind: min(SKIN_MAX_CANDIDATES, c * memory.SKIN_CANDIDATES * 1.25**dim)
                  for kind, c in zip(("gas_dust", "gas_gas", "dust_dust"), astuple(counts)) if c <= SKIN_MAX_CANDIDATES}
    by_rows = {kind: rows and kind == "gas_dust" for kind in candidates}
    held = {key_n: memory.PARTICLE_BYTES[dim] * n + listed
            + sum((4.0 if by_rows[k] else 8.0) * c for k, c in candidates.items()),
            "output.every": memory.output_bytes(n, frames, dim) - memory.csv_bytes(n * frames, dim)}
    transient = {"output.every": memory.csv_bytes(n * frames, dim),
                 key_n: max([8.0 * c if by_rows[k] else memory.skin_bytes(c, dim) for k, c in candidates.items()],
                            default=0.0)}
    if rows and counts.gas_dust:  # the rows expanded a piece at a time; in 1D the list a search makes first
        whole = memory.pair_bytes(dim) * counts.gas_dust if dim == 1 else 0.0
        transient[key_n] = max(transient[key_n], memory.piece_bytes(counts.gas_dust, dim), whole)
    if d is not None and d.active and counts.gas_dust:
        k = n * dim
        entries = drag.matrix_entries(counts.gas_dust, dim, n)
        if d.scheme == "exact":
            transient["drag.scheme"] = drag.exact_bytes(k, entries)
        elif d.scheme == "exact_be":
            transient["drag.scheme"] = drag.lu_bytes(k, dim, entries)
        elif d.order == "colour":  # the pairs regrouped colour by colour, and the colouring
            transient["drag.order"] = (memory.pair_bytes(dim) + memory.COLOUR_PAIR_BYTES) * counts.gas_dust
        elif d.scheme in drag.PAIRWISE and not sweeps_compiled:
            transient[key_n] = max(transient[key_n], memory.SWEEP_LIST_BYTES * counts.gas_dust)
    post = _post_hook(case, "metrics_bytes", references)
    if post is not None:
        transient["metrics"] = post(case, setup, counts.gas_dust)
    top = max(transient, key=transient.get)
    # numba's runtime starts only where a loop runs through its JIT: without the compiled-ahead modules, or in
    # the colour order (numba's threads; dustysph.ahead)
    jit = search_compiled and (not ahead.status()["modules"] or (d is not None and d.active and d.order == "colour"))
    total = memory.BASE_BYTES["jit" if jit else ("ahead" if search_compiled else "numpy")] + sum(held.values()) \
        + transient[top]
    parts = dict(held)
    parts[top] = parts.get(top, 0.0) + transient[top]
    key = max(parts, key=parts.get)
    return total, key_n if key == "metrics" else key


def check_setup(case: Case, setup, limits: Limits | None = None, references: bool = False) -> float:
    """Refuse a built setup that cannot run, or that asks for more than ``limits``.

    These are the checks that need the scene's numbers (the particle spacing,
    the smoothing length, dt from a Courant number, the pairs).  The memory
    estimate (``estimate_bytes``, from pair counts) is checked before any pair
    list is built.  Returns the estimated computing time in seconds
    (``estimate_seconds``).  ``references``: whether the run's summary will compute the scene's exact
    references (``summary``), whose cost then counts.
    """
    t = case["time"]
    dt_key = "time.dt" if t["dt"] is not None else "time.courant"
    if not (math.isfinite(setup.dt) and setup.dt > 0.0):
        raise CaseError(dt_key, f"gives the time step dt = {setup.dt!r}, which must be finite and > 0")
    h = setup.model.h
    if not (math.isfinite(h) and h > 0.0):
        raise CaseError("kernel.h_factor", f"gives the smoothing length h = {h!r}, which must be finite and > 0")
    _check_geometry(case, setup)
    _check_initial_state(setup)
    key_steps = "time.steps" if t["steps"] is not None else "time.t_end"
    n_g, n_d = setup.state.gas.n, setup.state.dust.n
    if limits is not None:
        limits.check(n_g + n_d, setup.steps, case["output.every"],
                     key_n="gas.n" if n_g >= n_d else "dust.n", key_steps=key_steps)
        limits.check_memory(*estimate_bytes(case, setup, count_pairs(setup), references))
    n_pairs = _check_interactions(setup)
    seconds, key = estimate_seconds(case, setup, n_pairs, references)
    if limits is not None:
        limits.check_seconds(seconds, key)
    return seconds


def build(case: Case):
    """Build a case's setup (the particles only: no pair list); a build out of range raises CaseError."""
    try:
        return case.scene.build(case)
    except (ZeroDivisionError, OverflowError) as exc:
        raise CaseError("time", f"the time step or the step count is out of range ({exc})") from None
    except MemoryError:
        raise CaseError("gas.n", "the initial state does not fit in memory; lower the particle counts "
                                 "(gas.n, dust.n) or the limits (--max-particles, --max-memory)") from None


def prepare(case: Case, limits: Limits | None = None, references: bool = False):
    """Build a case's setup and check it (``check_setup``); bad values raise CaseError."""
    setup = build(case)
    check_setup(case, setup, limits, references)
    return setup


# -- the run ------------------------------------------------------------------------------------------


def simulate(case: Case, setup=None, progress: bool | None = None, frames=None) -> tuple[object, RunResult]:
    """Run a validated case in memory.  Returns (setup, result).

    ``result.wall_time`` is kept in memory only: the files a run writes
    depend on nothing but the case, the code and the libraries.  ``frames``: an empty sequence to
    keep the output frames in (:class:`SpilledFrames`: on disk), else a list.
    """
    setup = setup or prepare(case)
    every = case["output.every"]
    factor, rtol = case["run.runaway_factor"], case["run.energy_rtol"]
    if progress is None:
        progress = sys.stderr.isatty()
    state = setup.state
    frames = [] if frames is None else frames
    frames.append(Frame(0, 0.0, state))
    result = RunResult(frames)
    t0 = time.perf_counter()
    bar = None
    if progress and setup.steps >= 50:
        from tqdm import tqdm

        bar = tqdm(total=setup.steps, desc=case.scene.NAME, unit="step", file=sys.stderr, leave=False)
    try:
        with np.errstate(all="ignore"):  # what goes wrong inside a step is judged by divergence()
            vref = reference_speed(setup)
            for n in range(setup.steps):
                new, reason = advance(setup, state, factor, rtol, vref)
                if reason:
                    result.diverged, result.diverged_step, result.reason = True, state.step + 1, reason
                    break
                state = new
                if state.step % every == 0 or n == setup.steps - 1:
                    frames.append(Frame(state.step, state.t, state))
                if bar is not None:
                    bar.update(1)
    finally:
        if bar is not None:
            bar.close()
    if frames[-1].state is not state:
        frames.append(Frame(state.step, state.t, state))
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
    if isinstance(x, np.bool_):
        return bool(x)
    return x


def source_name(source: str) -> str:
    """The case file a run was made from, as its summary names it whatever way the path was typed
    (relative, ``./``, absolute, from another folder): relative to the project when the file is in it,
    else its file name, so the summary holds no absolute path; a source that is no file (``<case>``) as it is."""
    from .paths import ROOT

    path = Path(source)
    if not path.is_file():
        return source
    real = path.resolve()
    return real.relative_to(ROOT).as_posix() if real.is_relative_to(ROOT) else real.name


NOT_ASKED = "not asked for: dustysph run computes it only with --references (see the summary's references)"


def references_note(case: Case, setup, references: bool) -> str:
    """One line on the scene's exact references (``REFERENCES``): 'none' (it has none), 'computed', or
    'skipped: ...' with what they are, what they would cost (``metrics_bytes``) and how to ask for them."""
    names = getattr(case.scene, "REFERENCES", ())
    if not names:
        return "none"
    if references:
        return "computed"
    st, model = setup.state, setup.model
    unknowns = (st.gas.n + st.dust.n) * model.dim
    how = "a dense eigendecomposition" if unknowns <= drag.DENSE_EXACT_MAX else "expm_multiply"
    cost = ""
    hook = getattr(case.scene, "metrics_bytes", None)
    if hook is not None and st.gas.n and st.dust.n:
        need = hook(case, setup, pair_count(st.gas.x, st.dust.x, model.radius, model.box))
        cost = f", about {memory.megabytes(need)}" if need > 0 else ""
    what = getattr(case.scene, "REFERENCE", "the scene's exact references")
    return (f"skipped: {', '.join(names)} ({what}: {how} of {unknowns} unknowns{cost}, dearer than the run); "
            "dustysph run --references computes them")


def summary(case: Case, setup, result: RunResult, references: bool = False) -> dict:
    """The run summary (strict JSON: a non-finite figure of merit is null with its reason, ``io.json_safe``).

    The scene's exact references (``REFERENCES``: the frozen exact solution, dearer than the run) are
    computed only with ``references`` (``dustysph run --references``); ``references`` in the summary
    says whether, and why not (``references_note``)."""
    from .scenes import measure

    setup.model.clear_pairs()  # the run is over: its pair lists and the pool's idle storage are freed (the
    setup.model.pool.release()  # last coefficients, ...), before the metrics make their own
    fom = {}
    if result.frames:
        try:
            fom = measure(case, setup, result.frames, references, why=NOT_ASKED)
        except (ArithmeticError, ValueError, np.linalg.LinAlgError) as exc:  # a diverged run may have none
            fom = {"error": str(exc)}
    return json_safe(_jsonable({
        "case": case.doc,
        "case_hash": case.hash,
        "source": source_name(case.source),  # not as typed: the same bytes from any path to it
        "scene": case.scene.NAME,
        "stepper": setup.stepper,
        "physics": {k: v for k, v in case["physics"].items() if v},
        "dt": setup.dt,
        "steps": setup.steps,
        "steps_done": result.frames[-1].step,
        "t_final": result.frames[-1].t,
        "h": setup.model.h,
        "dp": setup.dp,
        "n_gas": setup.state.gas.n,
        "n_dust": setup.state.dust.n,
        "diverged": result.diverged,
        "diverged_step": result.diverged_step,
        "divergence_reason": result.reason,
        "pair_updates": result.counters.get("pair_updates", 0),
        "figures_of_merit": fom,
        "references": references_note(case, setup, references),
        "provenance": provenance(),
        "source_sha256": source_digest(),  # the solver source the run was made with (dustysph.chain)
    }))


# -- outputs ------------------------------------------------------------------------------------------

OUTPUTS = ("particles.csv", "summary.json")
BYTES_PER_ROW_AT_LEAST = 60  # a particles.csv row: 9 numbers (17 digits for the 6 floats)


def _open(out_dir) -> tuple[OutputDir, bool]:
    if isinstance(out_dir, OutputDir):
        return out_dir, False
    return OutputDir.open(Path(out_dir)), True


def invalidate(out_dir) -> None:
    """Before a run starts: remove the previous run's outputs (and stale temporaries), so a run
    killed midway never leaves the old outputs looking like its own, or an old particles.csv behind."""
    od, own = _open(out_dir)
    try:
        od.remove_temporaries(OUTPUTS)
        od.remove("summary.json")  # the completion mark first
        od.remove("particles.csv")
    finally:
        if own:
            od.close()


def finished(out_dir: str | Path) -> bool:
    """Whether ``out_dir`` holds a finished run: a summary.json whose particles_sha256 is that of particles.csv."""
    out = Path(out_dir)
    try:
        summ = json.loads((out / "summary.json").read_text())
        rows = (out / "particles.csv").read_bytes()
    except (OSError, ValueError):
        return False
    return summ.get("particles_sha256") == hashlib.sha256(rows).hexdigest()


def write_outputs(out_dir, case: Case, setup, result: RunResult, references: bool = False) -> dict:
    """Write particles.csv, then summary.json, each atomically (temporary file + rename).

    summary.json is the mark of a finished run: it is removed first and
    written last, and it records the SHA-256 of the particles.csv it belongs
    to.  particles.csv is formed a piece at a time as it is written (``io.particle_chunks``), and
    hashed on the way: its text is never whole in memory (at 32^3 per phase and 14 frames it
    was 174 MB, held two to three times over while written).  ``out_dir`` is an open :class:`io.OutputDir` (the CLI's, locked) or a
    path.  If anything fails (a full disk, a signal), what this call wrote is
    removed again: the directory holds the whole run or none of it.  ``references``: compute the
    scene's exact references in the summary (``summary``).
    """
    summ = summary(case, setup, result, references)
    digest = hashlib.sha256()

    def rows():
        for text in particle_chunks(result.frames, setup.model.species):
            data = text.encode("utf-8")
            digest.update(data)
            yield data

    od, own = _open(out_dir)
    try:
        invalidate(od)
        try:
            od.write_bytes("particles.csv", rows())
            summ["particles_sha256"] = digest.hexdigest()
            od.write_bytes("summary.json", canonical_json(summ).encode("utf-8"))
        except BaseException:
            od.remove("summary.json")
            od.remove("particles.csv")
            raise
    finally:
        if own:
            od.close()
    return summ

if HAVE_NUMBA:  # the paper schemes' loops compiled ahead of time, where built (dustysph.ahead)
    from . import ahead

    ahead.install(globals())
