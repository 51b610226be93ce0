"""The particle state: one dataclass per phase, arrays shaped [n, dim] or [n]."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Phase:
    """One fluid's SPH particles.

    x, v   : [n, dim] positions and velocities
    m      : [n] masses
    rhohat : [n] bulk density (mass per unit volume of the mixture), eq. (2.3)
    theta  : [n] volume fraction of this phase
    rho    : intrinsic density of the material, for the dust a constant
    """

    x: np.ndarray
    v: np.ndarray
    m: np.ndarray
    rhohat: np.ndarray
    theta: np.ndarray

    @property
    def n(self) -> int:
        return int(self.m.size)

    @property
    def rho(self) -> np.ndarray:
        """Intrinsic density rho = rhohat / theta (2.3)."""
        return self.rhohat / self.theta

    def with_(self, **changes) -> "Phase":
        """dataclasses.replace(self, **changes), without its per-call field introspection (a step makes dozens)."""
        for key in changes:
            if key not in _PHASE_FIELDS:
                raise TypeError(f"Phase has no field {key!r}")
        get = changes.get
        return Phase(get("x", self.x), get("v", self.v), get("m", self.m), get("rhohat", self.rhohat),
                     get("theta", self.theta))


_PHASE_FIELDS = ("x", "v", "m", "rhohat", "theta")


@dataclass(frozen=True)
class State:
    """Gas (indices a, b) and dust (indices j, k) at time t after ``step`` steps."""

    gas: Phase
    dust: Phase
    t: float = 0.0
    step: int = 0

    @property
    def dim(self) -> int:
        return int(self.gas.x.shape[1])

    def momentum(self) -> np.ndarray:
        """Total linear momentum [dim]."""
        return (self.gas.m[:, None] * self.gas.v).sum(0) + (self.dust.m[:, None] * self.dust.v).sum(0)

    def kinetic_energy(self) -> float:
        return 0.5 * float((self.gas.m * (self.gas.v**2).sum(1)).sum() + (self.dust.m * (self.dust.v**2).sum(1)).sum())

    def max_speed(self) -> float:
        speeds = [np.sqrt((p.v**2).sum(1).max()) for p in (self.gas, self.dust) if p.n]  # (sqrt is monotone)
        return float(max(speeds)) if speeds else 0.0

    def finite(self) -> bool:
        return all(np.all(np.isfinite(a)) for p in (self.gas, self.dust) for a in (p.x, p.v, p.rhohat, p.theta))
