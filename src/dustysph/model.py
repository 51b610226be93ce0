"""The physical model of one run: which terms are on, and their parameters.

The integrators see only two operations of a model (see ``integrators``):

* :meth:`Model.explicit_rates` - pressure and viscosity accelerations and
  the density and void-fraction rates, everything except drag and gravity;
* :meth:`Model.implicit_drag` - advance the velocities under drag alone.

Nothing that is switched off is computed: a drag-only model finds no
gas-gas pairs and evaluates no pressure.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from . import continuity, drag, kernel, pressure, reconstruction, viscosity
from .colouring import colour_order
from .drag import DragModel, coloured_drag
from .kernel import SUPPORT
from .pairs import Box, CompactPairs, PairList, SkinList, expand, order_pairs, same_values
from .state import Phase, State
from .storage import ArrayPool, empty


@dataclass(frozen=True)
class ViscosityModel:
    """Monaghan artificial viscosity parameters (see ``viscosity``)."""

    alpha: float = 1.0
    beta: float = 2.0
    eta2: float = 0.01  # eta^2 / h^2 in mu_ab


@dataclass(frozen=True)
class Rates:
    """Explicit rates at one state.  Arrays are None where the term is off.

    a_g, a_d : [n, dim] pressure + viscosity accelerations (no drag, no gravity)
    R_g, R_d : [n] d rhohat/dt by continuity (2.5), (2.6)
    T_g      : [n] d theta_g/dt by (2.11)
    """

    a_g: np.ndarray
    a_d: np.ndarray
    R_g: np.ndarray | None = None
    R_d: np.ndarray | None = None
    T_g: np.ndarray | None = None
    wall_force: np.ndarray | None = None  # [dim] total force of the walls on the gas


@dataclass
class _CacheEntry:
    """One cached pair list: the positions it was found for (copies), and F of (2.8) once computed."""

    xa: np.ndarray
    xb: np.ndarray | None
    pairs: PairList
    F: np.ndarray | None = None
    rates: dict = field(default_factory=dict)  # name -> (copies of the inputs, the rate): see Model.pair_rate

    def holds(self, xa: np.ndarray, xb: np.ndarray | None) -> bool:
        # np.array_equal's test (equal shapes, every element ==), without its conversions
        return same_values(self.xa, xa) and (xb is None or (self.xb is not None and same_values(self.xb, xb)))


def _copy(x: np.ndarray, old: np.ndarray | None) -> np.ndarray:
    """A copy of x, written into ``old`` (the evicted entry's copy) when it has the same shape."""
    if old is not None and old.shape == x.shape:
        np.copyto(old, x)
        return old
    return x.copy()


@dataclass(frozen=True)
class Model:
    """Everything a step needs besides the state.

    h              : smoothing length (one value for all particles, as in the paper)
    rho_d          : intrinsic dust density (constant); with several species [n_dust], that of each
                     particle's species
    species        : None (one dust species), or [n_dust] the species index (0, 1, ...) of every dust
                     particle (beyond the paper, its section 9): the dust is one phase whose particles
                     carry a species, each species' density summed over its own particles only
                     (``dust_pairs``), K and rho_d per particle's species
    c              : isothermal sound speed of the gas, used when ``pressure``
    gravity        : [dim] constant acceleration, or None
    gravity_on     : the phases it acts on: 'both', 'gas' or 'dust' (``gravity_of``)
    continuity     : evolve rhohat and theta (False: held fixed, section 5)
    void_fraction  : 'rate' (2.11) or 'summation' (2.10)
    dust_density   : 'continuity' (2.6) or 'summation'
    boundary       : an object with ``extend(gas) -> (Phase, n_real)`` adding
                     ghost gas particles (walls), or None
    """

    dim: int
    h: float
    rho_d: float
    box: Box | None = None
    drag: DragModel | None = None
    pressure: bool = False
    c: float = 1.0
    viscosity: ViscosityModel | None = None
    gravity: np.ndarray | None = None
    gravity_on: str = "both"
    continuity: bool = False
    void_fraction: str = "rate"
    dust_density: str = "continuity"
    boundary: object | None = None
    species: np.ndarray | None = None
    counters: dict = field(default_factory=lambda: {"pair_updates": 0, "steps": 0}, compare=False)
    _pair_cache: dict = field(default_factory=dict, init=False, compare=False, repr=False)  # fresh per model
    _skin_lists: dict = field(default_factory=dict, init=False, compare=False, repr=False)  # see _cached_pairs
    pool: ArrayPool = field(default_factory=ArrayPool, init=False, compare=False, repr=False)  # see ``storage``
    # the colour-group sweep's thread count, chosen call by call by its timings (``drag.ThreadChoice``; the
    # numbers do not depend on it)
    thread_choice: dict = field(default_factory=dict, init=False, compare=False, repr=False)

    @property
    def radius(self) -> float:
        return SUPPORT * self.h

    def gravity_of(self, phase: str):
        """The constant acceleration of one phase ('gas' or 'dust'): ``gravity`` where it acts on that
        phase (``gravity_on``), else 0.0."""
        if self.gravity is None or self.gravity_on not in ("both", phase):
            return 0.0
        return self.gravity

    # -- pairs ---------------------------------------------------------------
    # A step asks for the pairs of the same positions more than once: the
    # midpoint rates and the drag; the end-of-step rates and the start of the
    # next step.  Between two such requests no other positions of the same
    # kind are searched, so one list per kind (gas-dust, gas-gas, dust-dust, and
    # with several species the dust-dust pairs within a species) is all a step
    # can reuse, and all that is kept.  It is keyed by the
    # positions themselves (compared by value, so it is never stale).  Its
    # storage comes from the model's pool (``storage``): once a list is dropped
    # from the cache (and nobody else holds it) the next search reuses its arrays.
    #
    # The new positions' pairs come from a ``pairs.SkinList`` of each kind: the candidates of a search
    # with a skin, filtered, the same list as a new search (see there), a filter instead of a search
    # while the particles move less than half the skin (and plain searches where they move faster).

    def _cached_pairs(self, kind: str, xa: np.ndarray, xb: np.ndarray | None, rows: bool = False):
        """The pairs of one kind at these positions: a PairList, or with ``rows`` ``pairs.CompactPairs`` by
        rows of xa (cross pairs)."""
        entry = self._pair_cache.get(kind)
        if entry is not None and entry.holds(xa, xb):
            return entry.pairs
        old_xa, old_xb = (entry.xa, entry.xb) if entry is not None else (None, None)
        self._pair_cache.pop(kind, None)  # drop the old list before the search, so that its storage is reused
        entry = None
        skin = self._skin_lists.get(kind)
        if skin is None:
            skin = self._skin_lists[kind] = SkinList(self.radius, self.box, xb is None, pool=self.pool, rows=rows)
        pairs = skin(xa, xb)
        self._pair_cache[kind] = _CacheEntry(_copy(xa, old_xa), None if xb is None else _copy(xb, old_xb), pairs)
        return pairs

    def clear_pairs(self) -> None:
        """Forget the cached pair lists (for a timing that must include the search)."""
        self._pair_cache.clear()
        self._skin_lists.clear()

    def kernel_F(self, pairs: PairList) -> np.ndarray:
        """F_ab = W'(r_ab)/r_ab of (2.8) for a pair list, computed once per cached list."""
        for entry in self._pair_cache.values():
            if entry.pairs is pairs:
                if entry.F is None:
                    entry.F = kernel.F(pairs.r, self.h, self.dim)
                return entry.F
        return kernel.F(pairs.r, self.h, self.dim)

    def pair_rate(self, pairs: PairList, name: str, inputs: tuple, compute):
        """``compute()``, a pair sum over ``pairs`` of ``inputs`` (arrays), or its value from the last call of
        that name on the same cached list (the same positions) with inputs equal by value: a step's end and
        the next step's start ask for the same density rates.  The value is kept with the list (and goes
        with it); callers do not write into it."""
        entry = next((e for e in self._pair_cache.values() if e.pairs is pairs), None)
        if entry is None:
            return compute()
        old = entry.rates.get(name)
        if old is not None and all(same_values(a, b) for a, b in zip(old[0], inputs)):
            return old[1]
        value = compute()
        kept = old[0] if old is not None else (None,) * len(inputs)  # (the old copies' storage, reused)
        entry.rates[name] = (tuple(_copy(x, k) for x, k in zip(inputs, kept)), value)
        return value

    def gas_dust_pairs(self, x_g, x_d) -> PairList:
        return self._cached_pairs("gas-dust", x_g, x_d)

    def compact_drag(self) -> bool:
        """Whether ``implicit_drag`` takes its gas-dust pairs by rows (``gas_dust_rows``) instead of a PairList.

        With numba, for drag alone (no pressure, no continuity: no other sum asks for the gas-dust list), one
        dust species, the paper's kernel, one constant K, a pairwise scheme without reconstruction, in the
        orders gas_major, dust_major and symmetric: the same numbers as the list (the separations are taken
        from the positions by the search's arithmetic, ``drag.rows_sweeps``) in 12 bytes a pair (partner,
        s_aj) where the list and s took 48 in 3D.
        """
        d = self.drag
        return (drag.HAVE_NUMBA and d is not None and d.fast and not self.pressure and not self.continuity
                and self.species is None and d.kernel == "paper" and d.law == "constant" and np.ndim(d.K) == 0
                and d.reconstruction == "none" and d.scheme in drag.PAIRWISE
                and d.order in ("gas_major", "dust_major", "symmetric"))

    def gas_dust_rows(self, x_g, x_d) -> CompactPairs:
        """The gas-dust pairs by rows in the drag's order (``compact_drag``): rows of gas particles (gas_major,
        symmetric), or of dust particles (dust_major, searched as dust-gas pairs: the same pairs)."""
        if self.drag.order == "dust_major":
            return replace(self._cached_pairs("dust-gas-rows", x_d, x_g, rows=True), by_first=False)
        return self._cached_pairs("gas-dust-rows", x_g, x_d, rows=True)

    def same_phase_pairs(self, x, phase: str = "gas") -> PairList:
        """Pairs i < j within one phase ('gas', ghosts included, or 'dust')."""
        return self._cached_pairs(f"{phase}-{phase}", x, None)

    def dust_pairs(self, x) -> PairList:
        """The dust-dust pairs of one species each: ``same_phase_pairs(x, 'dust')``, with several species only
        the pairs of two particles of the same species (a species' density is a sum over its own particles).
        That list is cached as a kind of its own ('dust-species', keyed by the positions like the others), so
        that its kernel factors and kept rates (``kernel_F``, ``pair_rate``) serve every request of a step."""
        dd = self.same_phase_pairs(x, "dust")
        if self.species is None:
            return dd
        own = self._pair_cache.get("dust-species")
        if own is None or not own.holds(x, None):
            self._pair_cache.pop("dust-species", None)
            kept = dd.take(np.flatnonzero(self.species[dd.i] == self.species[dd.j]))
            own = self._pair_cache["dust-species"] = _CacheEntry(_copy(x, None if own is None else own.xa), None,
                                                                 kept)
        return own.pairs

    def _dust_volume(self, m_d):
        """(m_d, rho_d) for the sums of (2.10), (2.11) over m_j / rho_d: with several species (rho_d per
        particle) (m_j / rho_j, 1.0), the same sums term by term."""
        if np.ndim(self.rho_d):
            return m_d / self.rho_d, 1.0
        return m_d, self.rho_d

    def _gas_with_ghosts(self, gas: Phase) -> tuple[Phase, int]:
        if self.boundary is None:
            return gas, gas.n
        return self.boundary.extend(gas)

    # -- explicit part ---------------------------------------------------------
    def explicit_rates(self, state: State, accelerations: bool = True) -> Rates:
        """Pressure/viscosity accelerations and density rates at ``state``.

        With ``accelerations=False`` only the density and void-fraction rates
        are computed (the end of a predictor-corrector step needs no more).
        """
        gas, dust = state.gas, state.dust
        dim, h = self.dim, self.h
        zero_g = np.zeros_like(gas.v)
        zero_d = np.zeros_like(dust.v)
        with_pressure = self.pressure and accelerations
        need_gg = with_pressure or self.continuity
        need_gd = with_pressure or (self.continuity and self.void_fraction == "rate")
        need_dd = self.continuity and self.dust_density == "continuity"

        a_g, a_d, R_g, R_d, T_g, wall_force = zero_g, zero_d, None, None, None, None
        gd = self.gas_dust_pairs(gas.x, dust.x) if need_gd and dust.n else None
        if need_gg:
            full, n_real = self._gas_with_ghosts(gas)
            gg = self.same_phase_pairs(full.x)
            if with_pressure:
                P = pressure.isothermal_pressure(full.rhohat, full.theta, self.c)
                Pi = None
                if self.viscosity is not None:
                    Pi = viscosity.monaghan_pi(gg, full.v, full.rhohat, self.c, h,
                                               self.viscosity.alpha, self.viscosity.beta, self.viscosity.eta2)
                acc = pressure.gas_gas_acceleration(gg, full.m, full.rhohat, full.theta, P, h, dim, Pi,
                                                    F=self.kernel_F(gg))
                a_g = acc[:n_real]
                if n_real < full.n:  # real-real pairs cancel, what remains is the walls' force
                    wall_force = (full.m[:n_real, None] * a_g).sum(0)
                if gd is not None:
                    ag2, a_d = pressure.gas_dust_acceleration(gd, gas.m, dust.m, gas.rhohat, dust.rhohat,
                                                              dust.theta, P[:n_real], h, dim, F=self.kernel_F(gd))
                    a_g = a_g + ag2
            if self.continuity:
                R_g = self.pair_rate(gg, "continuity", (full.m, full.v), lambda: continuity.continuity_rate(
                    gg, full.m, full.v, h, dim, F=self.kernel_F(gg)))[:n_real]
        if self.continuity:
            if need_dd:
                dd = self.dust_pairs(dust.x)
                R_d = self.pair_rate(dd, "continuity", (dust.m, dust.v), lambda: continuity.continuity_rate(
                    dd, dust.m, dust.v, h, dim, F=self.kernel_F(dd)))
            if self.void_fraction == "rate":
                if gd is not None:
                    m_d, rho_d = self._dust_volume(dust.m)  # (from dust.m and the fixed species: dust.m the key)
                    T_g = self.pair_rate(gd, "void_fraction", (dust.m, gas.v, dust.v), lambda: (
                        continuity.void_fraction_rate(gd, m_d, gas.v, dust.v, rho_d, h, dim, gas.n,
                                                      F=self.kernel_F(gd))))
                else:
                    T_g = np.zeros(gas.n)
        return Rates(a_g, a_d, R_g, R_d, T_g, wall_force)

    def summation_fields(self, gas: Phase, dust: Phase) -> tuple[Phase, Phase]:
        """Replace the fields that are defined by summation ((2.10), dust summation density)."""
        if not self.continuity:
            return gas, dust
        if self.dust_density == "summation" and dust.n:
            dd = self.dust_pairs(dust.x)
            rhohat = continuity.summation_density(dd, dust.m, self.h, self.dim)
            dust = dust.with_(rhohat=rhohat, theta=rhohat / self.rho_d)
        if self.void_fraction == "summation":
            gd = self.gas_dust_pairs(gas.x, dust.x)
            gas = gas.with_(theta=continuity.void_fraction_summation(gd, *self._dust_volume(dust.m), self.h, self.dim,
                                                                     gas.n))
        return gas, dust

    # -- implicit part ---------------------------------------------------------
    def reconstruction_offsets(self, gas: Phase, dust: Phase, v_g, v_d, pairs: PairList,
                               limiter: str = "mc") -> np.ndarray:
        """chi of ``reconstruction.midpoint_offsets`` for the gas-dust pairs, from the velocities v_g, v_d.

        The gradients use the same-phase pair lists the explicit rates use (gas with its wall
        ghosts, whose velocities mirror v_g), so a step searches no extra pairs where those are needed anyway.
        """
        full, n_real = self._gas_with_ghosts(gas.with_(v=v_g))
        gg = self.same_phase_pairs(full.x)
        fast = self.drag is None or self.drag.fast
        G_g = reconstruction.velocity_gradient(gg, full.m, full.rhohat, full.v, self.kernel_F(gg), full.n,
                                               fast)[:n_real]
        dd = self.dust_pairs(dust.x)
        G_d = reconstruction.velocity_gradient(dd, dust.m, dust.rhohat, v_d, self.kernel_F(dd), dust.n, fast)
        return reconstruction.midpoint_offsets(pairs, G_g, G_d, limiter, fast)

    def drag_coefficients(self, gas: Phase, dust: Phase, pairs: PairList | CompactPairs) -> np.ndarray:
        """s_aj of (3.3) for the pairs (``drag.coefficients``, by rows ``drag.rows_coefficients``), into the model's
        reused storage."""
        if isinstance(pairs, CompactPairs):
            return drag.rows_coefficients(self.drag, pairs, gas, dust, self.h, self.dim, self.box,
                                          out=self.pool.take(len(pairs)))
        return drag.coefficients(self.drag, pairs, gas, dust, self.h, self.dim, out=self.pool.take(len(pairs)),
                                 species=self.species)

    def implicit_drag(self, gas: Phase, dust: Phase, v_g, v_d, dt: float, step: int = 0):
        """Velocities after drag alone over dt, with coefficients from (gas, dust) (3.3)."""
        d = self.drag
        if d is None or not d.active or not dust.n or not gas.n:
            return v_g, v_d
        if self.compact_drag():
            return self._rows_drag(gas, dust, v_g, v_d, dt)
        pairs = self.gas_dust_pairs(gas.x, dust.x)
        if d.order == "colour":  # colour groups: the sweep in that order, on d.threads threads
            pairs, bounds = colour_order(pairs, self.pool)
        elif d.order == "random":
            pairs = order_pairs(pairs, d.order, seed=int(np.random.SeedSequence([d.seed, step]).generate_state(1)[0]))
        else:
            pairs = order_pairs(pairs, d.order)
        if self.species is not None:  # the species in the sweep's order (colour: interleaved only, config)
            pairs = drag.species_ordered(pairs, self.species, d.species_order)
        s = self.drag_coefficients(gas, dust, pairs)
        self._check_coefficients(s, pairs)
        chi = self.reconstruction_offsets(gas, dust, v_g, v_d, pairs) if d.reconstruction == "limited" else None
        dt_total = dt * d.sweeps if d.sweep_dt == "full" else dt
        self.counters["pair_updates"] += d.sweeps * len(pairs)
        out = empty(self.pool, v_g.shape), empty(self.pool, v_d.shape)
        if d.order == "colour":
            choice = None
            if d.threads > 1:
                choice = self.thread_choice.setdefault(d.threads, drag.ThreadChoice(d.threads))
            v1_g, v1_d = coloured_drag(d.scheme, pairs, bounds, s, gas.m, dust.m, v_g, v_d, dt_total, d.sweeps,
                                       threads=d.threads, fast=d.fast, out=out, choice=choice)
        else:
            v1_g, v1_d = drag.implicit_drag(d.scheme, pairs, s, gas.m, dust.m, v_g, v_d, dt_total, d.sweeps,
                                            fast=d.fast, out=out, chi=chi, alternate=d.order == "symmetric",
                                            law=d.law)
        return self._dissipated(gas, dust, v_g, v_d, v1_g, v1_d)

    def _rows_drag(self, gas: Phase, dust: Phase, v_g, v_d, dt: float):
        """``implicit_drag`` on the pairs by rows (``compact_drag``): the same numbers as on the list."""
        d = self.drag
        rows = self.gas_dust_rows(gas.x, dust.x)
        s = self.drag_coefficients(gas, dust, rows)
        self._check_coefficients(s, rows, gas.x, dust.x)
        dt_total = dt * d.sweeps if d.sweep_dt == "full" else dt
        self.counters["pair_updates"] += d.sweeps * len(rows)
        out = empty(self.pool, v_g.shape), empty(self.pool, v_d.shape)
        v1_g, v1_d = drag.rows_sweeps(rows, gas.x, dust.x, self.box, s, gas.m, dust.m, v_g, v_d, dt_total, d.sweeps,
                                      d.scheme, out=out, alternate=d.order == "symmetric")
        return self._dissipated(gas, dust, v_g, v_d, v1_g, v1_d)

    def _check_coefficients(self, s, pairs, x_g=None, x_d=None) -> None:
        """Raise DragError when a coefficient of (3.3) is not finite (by rows: that pair's separation from x_g, x_d)."""
        if np.isfinite(np.sum(s)):  # (a sum, not a mask: nothing as long as the pairs per step)
            return
        bad = np.flatnonzero(~np.isfinite(s))
        if bad.size:
            p = int(bad[0])
            one = expand(pairs, x_g, x_d, self.box, p, p + 1) if isinstance(pairs, CompactPairs) else pairs.take([p])
            raise drag.DragError(f"the drag coefficient (3.3) of gas particle {one.i[0]} and dust particle "
                                 f"{one.j[0]} is {s[p]} (r = {one.r[0]:.3g}, eta^2 = {self.drag.eta2:g} h^2)")

    def _dissipated(self, gas: Phase, dust: Phase, v_g, v_d, v1_g, v1_d):
        """(v1_g, v1_d), with the energy gain of the update recorded: drag must dissipate (the largest gain since
        the runner last looked, runner.divergence)."""
        gain = drag.energy_gain(gas.m, dust.m, v_g, v_d, v1_g, v1_d)
        self.counters["drag_energy_gain"] = max(self.counters.get("drag_energy_gain", gain), gain)
        return v1_g, v1_d
