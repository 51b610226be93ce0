"""A dust layer settling through an isothermal atmosphere.

Monaghan (1997), section 7, "The fall of a layer of dust": the isothermal
atmosphere (7.8) and equal-mass particle placement in it; the terminal
(steady, drag-balanced) state of a dust layer (7.4)-(7.11); and the
kinematic (Kynch) theory of the layer (7.12), both as the paper states it
(relative velocity held constant) and for the constant drag coefficient K the
paper's simulations actually use. A first-order Godunov finite-volume solver
for theta_t + f(theta)_x = 0 between rigid walls is the reference the
analytic Kynch solutions are checked against.

Conventions
-----------
x is the vertical coordinate; gravity has magnitude ``g > 0`` and points
towards -x, so the continuum momentum equations (2.12)-(2.13) read, in 1D,

    dv_g/dt = -P_x/rho_g - (K/rhohat_g) (v_g - v_d) - g,
    dv_d/dt = -P_x/rho_d - (K/rhohat_d) (v_d - v_g) - g,

with rho the intrinsic densities, rhohat = theta rho the bulk densities,
theta_g + theta_d = 1 (2.4) and P = c^2 rho_g (isothermal gas). SPEC.md writes
the same equations with ``+ g`` for a gravity *vector*; here ``g`` is its
magnitude. DeltaV = v_g - v_d is positive when dust falls relative to gas.

In the Kynch theory theta means the dust volume fraction theta_d.
"""

from __future__ import annotations

from dataclasses import dataclass
from collections.abc import Callable

import numpy as np

# Inflection point of the constant-K Kynch flux theta^2 (1 - theta)^2 on [0, 1/2]:
# f'' = 0 where 6 theta^2 - 6 theta + 1 = 0.
THETA_INFLECTION_CONSTANT_K = (3.0 - np.sqrt(3.0)) / 6.0


# ---------------------------------------------------------------------------
# Isothermal atmosphere, eq. (7.8)
# ---------------------------------------------------------------------------


def _scale_height(g, c):
    g = float(g)
    if not g > 0.0:
        raise ValueError(f"gravity magnitude g must be positive, got {g}")
    return float(c) ** 2 / g


def hydrostatic_gas_density(x, g, c, rho0=1.0):
    """rho_g(x) = rho0 exp(-g x / c^2), Monaghan (1997), eq. (7.8).

    Isothermal gas (P = c^2 rho_g) in hydrostatic equilibrium, dP/dx = -g rho_g,
    under gravity of magnitude g towards x = 0; rho0 is the density at x = 0.

    Parameters
    ----------
    x : array_like
        Heights.
    g : float
        Gravity magnitude, > 0.
    c : float
        Isothermal sound speed.
    rho0 : float
        Gas density at x = 0.

    Returns
    -------
    ndarray
        Intrinsic gas density at x (dust neglected, as in the paper).
    """
    H = _scale_height(g, c)
    return rho0 * np.exp(-np.asarray(x, dtype=float) / H)


def hydrostatic_column_mass(x, g, c, rho0=1.0, x0=0.0):
    """M(x) = int_{x0}^{x} rho_g dx' = rho0 H (e^{-x0/H} - e^{-x/H}), H = c^2/g; from (7.8).

    Mass per unit area (1D: mass) of the isothermal atmosphere (7.8) between
    x0 and x. Written with ``expm1`` so it stays accurate when x - x0 << H.

    Parameters
    ----------
    x : array_like
        Upper limits.
    g, c, rho0 : float
        As in :func:`hydrostatic_gas_density`.
    x0 : float
        Lower limit.

    Returns
    -------
    ndarray
        Column mass, negative for x < x0.
    """
    H = _scale_height(g, c)
    x = np.asarray(x, dtype=float)
    return -rho0 * H * np.exp(-x0 / H) * np.expm1(-(x - x0) / H)


def hydrostatic_height(M, g, c, rho0=1.0, x0=0.0):
    """x = x0 - H ln(1 - M e^{x0/H} / (rho0 H)), the inverse of :func:`hydrostatic_column_mass`; from (7.8).

    The height below which the isothermal atmosphere above x0 holds mass M
    (``log1p`` keeps small M accurate).
    """
    H = _scale_height(g, c)
    return x0 - H * np.log1p(-np.asarray(M, dtype=float) * np.exp(x0 / H) / (rho0 * H))


def hydrostatic_positions(n, x0, x1, g, c, rho0=1.0, centre="median"):
    """Place n equal-mass particles in the isothermal atmosphere (7.8) on [x0, x1].

    The column [x0, x1] of mass M_tot (see :func:`hydrostatic_column_mass`) is
    cut into n cells of equal mass m = M_tot/n, with edges e_k where
    M(e_k) = k m, k = 0..n. Particle k sits at the mass-centre of cell k,
    in one of two exactly stated senses:

    ``centre="median"`` (default)
        M(x_k) = (k + 1/2) m: the particle halves its cell's mass. Then the
        mass between neighbouring particles is exactly m and between the end
        particles and the walls exactly m/2, the SPH-natural placement.
    ``centre="centroid"``
        x_k = int_cell x rho dx / int_cell rho dx, the cell's centre of mass,
        which for rho proportional to e^{-x/H} on [a, b] is
        x_k = H + (a e^{-a/H} - b e^{-b/H}) / (e^{-a/H} - e^{-b/H}).
        Density falls with height, so it lies above the median, by
        (b - a)^2 / (24 H) to leading order.

    Parameters
    ----------
    n : int
        Number of particles.
    x0, x1 : float
        Column bounds, x0 < x1.
    g, c, rho0 : float
        As in :func:`hydrostatic_gas_density`.
    centre : {"median", "centroid"}
        Which mass-centre of the cell the particle occupies.

    Returns
    -------
    positions : ndarray, shape [n]
        Increasing positions.
    m : float
        Particle mass (per unit area), M_tot / n.
    """
    if n < 1 or not x1 > x0:
        raise ValueError("need n >= 1 and x1 > x0")
    m = float(hydrostatic_column_mass(x1, g, c, rho0, x0)) / n
    k = np.arange(n, dtype=float)
    if centre == "median":
        return hydrostatic_height((k + 0.5) * m, g, c, rho0, x0), m
    if centre == "centroid":
        H = _scale_height(g, c)
        edges = hydrostatic_height(np.arange(n + 1) * m, g, c, rho0, x0)
        edges[0], edges[-1] = x0, x1
        a, b = edges[:-1], edges[1:]
        # The centroid formula with e^{-a/H} factored out, using expm1 so that
        # thin cells (b - a << H) keep full precision.
        return H + b - (b - a) / -np.expm1(-(b - a) / H), m
    raise ValueError(f"centre must be 'median' or 'centroid', got {centre!r}")


# ---------------------------------------------------------------------------
# Terminal state of a dust layer, eqs. (7.4)-(7.11)
# ---------------------------------------------------------------------------


def drag_velocity_scale(g, rho_d, rho_g, K):
    """A = g (rho_d - rho_g) / K, so that DeltaV = A theta_g theta_d (7.6).

    The settling-velocity scale of the constant-K drag law.
    """
    return g * (rho_d - rho_g) / K


def terminal_relative_velocity(theta_d, g, rho_d, rho_g, K):
    """DeltaV = v_g - v_d = g (rho_d - rho_g) theta_g theta_d / K, Monaghan (1997), eq. (7.6).

    Steady state of the 1D continuum equations with constant K (see module
    notes): multiplying the gas equation by rhohat_g = theta_g rho_g gives
    0 = -theta_g P_x - K DeltaV - g rhohat_g; with P_x from (7.7) this is
    K DeltaV = g theta_g (theta_g rho_g + theta_d rho_d - rho_g)
    = g theta_g theta_d (rho_d - rho_g).

    Parameters
    ----------
    theta_d : array_like
        Dust volume fraction; theta_g = 1 - theta_d.
    g : float
        Gravity magnitude (gravity towards -x).
    rho_d, rho_g : float or array_like
        Intrinsic dust and gas densities.
    K : float
        Drag coefficient.

    Returns
    -------
    ndarray
        DeltaV; positive when dust is heavier than gas (dust falls relative to gas).

    Notes
    -----
    The extracted text reads "DV = -g(rg - rd) ug ud / K", the same expression
    with its minus sign extracted as "2".
    """
    theta_d = np.asarray(theta_d, dtype=float)
    return drag_velocity_scale(g, rho_d, rho_g, K) * (1.0 - theta_d) * theta_d


def terminal_pressure_gradient(theta_d, g, rho_d, rho_g):
    """dP/dx = -g (rhohat_g + rhohat_d), Monaghan (1997), eq. (7.7).

    The sum of the steady gas and dust equations, each multiplied by its bulk
    density: the pressure gradient carries the weight of the whole mixture,
    since theta_g + theta_d = 1 and the drag terms cancel.

    Parameters
    ----------
    theta_d : array_like
        Dust volume fraction; rhohat_g = (1 - theta_d) rho_g, rhohat_d = theta_d rho_d.
    g, rho_d, rho_g : float or array_like
        As in :func:`terminal_relative_velocity`.

    Returns
    -------
    ndarray
        dP/dx (negative: pressure falls with height).
    """
    theta_d = np.asarray(theta_d, dtype=float)
    return -g * ((1.0 - theta_d) * rho_g + theta_d * rho_d)


def terminal_gas_density_gradient(theta_d, g, c, rho_d, rho_g):
    """d rho_g/dx = (dP/dx) / c^2 = -g (rhohat_g + rhohat_d) / c^2, from (7.7) with P = c^2 rho_g.

    rho_g is the intrinsic gas density (P = c^2 rho_g). Outside the layer
    (theta_d = 0) this is the hydrostatic -g rho_g / c^2 of (7.8); inside, the
    dust's weight steepens it. With the paper's parameters it is about -0.1
    outside and -0.2 inside the layer (paper, Fig. 7: 0.1 and 0.22 measured,
    0.20 quoted from theory).

    Parameters
    ----------
    theta_d : array_like
        Dust volume fraction.
    g, c : float
        Gravity magnitude and isothermal sound speed.
    rho_d, rho_g : float or array_like
        Intrinsic dust density and the local intrinsic gas density.

    Returns
    -------
    ndarray
        d rho_g / dx.
    """
    return terminal_pressure_gradient(theta_d, g, rho_d, rho_g) / float(c) ** 2


def terminal_gas_velocity(theta_d, g, rho_d, rho_g, K):
    """v_g = g (rho_d - rho_g) theta_d^2 theta_g / K = theta_d DeltaV, Monaghan (1997), eq. (7.10).

    From zero net volume flux theta_g v_g + theta_d v_d = 0 (7.9 with rigid
    walls) and v_g - v_d = DeltaV (7.6). Positive: the gas displaced by the
    falling dust rises.

    Notes
    -----
    The extracted text's (7.9) reads "ud vd + ug vd = F(t)"; the second term
    must be theta_g v_g (the gas volume flux). Its (7.10) and (7.11) agree with
    the signs here once "2" is read as a minus.
    """
    theta_d = np.asarray(theta_d, dtype=float)
    return theta_d * terminal_relative_velocity(theta_d, g, rho_d, rho_g, K)


def terminal_dust_velocity(theta_d, g, rho_d, rho_g, K):
    """v_d = -g (rho_d - rho_g) theta_g^2 theta_d / K = -theta_g DeltaV, Monaghan (1997), eq. (7.11).

    From zero net volume flux theta_g v_g + theta_d v_d = 0 and
    v_g - v_d = DeltaV (7.6). Negative: the dust falls.
    """
    theta_d = np.asarray(theta_d, dtype=float)
    return -(1.0 - theta_d) * terminal_relative_velocity(theta_d, g, rho_d, rho_g, K)


# ---------------------------------------------------------------------------
# Kynch fluxes, eq. (7.12)
# ---------------------------------------------------------------------------


def kynch_flux_constant_dv(theta, delta_v):
    """f(theta) = -DeltaV theta (1 - theta), the flux behind Monaghan (1997), eq. (7.12).

    Dust volume flux theta v_d with v_d = -(1 - theta) DeltaV (7.11) and
    DeltaV held at one constant value (the paper takes its value in the
    initial layer). Convex, minimum -DeltaV/4 at theta = 1/2.
    """
    theta = np.asarray(theta, dtype=float)
    return -delta_v * theta * (1.0 - theta)


def kynch_speed_constant_dv(theta, delta_v):
    """f'(theta) = DeltaV (2 theta - 1), the advection speed of Monaghan (1997), eq. (7.12)."""
    return delta_v * (2.0 * np.asarray(theta, dtype=float) - 1.0)


def kynch_flux_constant_k(theta, A):
    """f(theta) = -A theta^2 (1 - theta)^2, the Kynch flux for constant K; (7.6), (7.11).

    Dust volume flux theta v_d with v_d = -(1 - theta) DeltaV(theta) and
    DeltaV(theta) = A theta (1 - theta), A = g (rho_d - rho_g)/K
    (:func:`drag_velocity_scale`), rho_g treated as constant as in the paper.
    Not convex: concave on [0, theta_i] and [1 - theta_i, 1], convex between,
    theta_i = (3 - sqrt 3)/6 ~ 0.211; minimum -A/16 at theta = 1/2.
    """
    theta = np.asarray(theta, dtype=float)
    return -A * (theta * (1.0 - theta)) ** 2


def kynch_speed_constant_k(theta, A):
    """f'(theta) = -2 A theta (1 - theta) (1 - 2 theta), for :func:`kynch_flux_constant_k`."""
    theta = np.asarray(theta, dtype=float)
    return -2.0 * A * theta * (1.0 - theta) * (1.0 - 2.0 * theta)


def _inverse_speed_constant_dv(delta_v):
    def theta_of_speed(xi):
        return 0.5 * (1.0 + np.asarray(xi, dtype=float) / delta_v)

    return theta_of_speed


def _inverse_speed_constant_k(A, branch):
    """theta(xi) solving f'(theta) = xi for the constant-K flux, xi in [-A/(3 sqrt 3), 0].

    With w = 1/2 - theta, f'(theta) = -A (w - 4 w^3), so w solves the depressed
    cubic w^3 - w/4 - xi/(4A) = 0, whose trigonometric roots are
    w_k = cos(phi/3 - 2 pi k/3)/sqrt 3, phi = arccos(3 sqrt(3) xi / A).
    Branch "dilute" (k = 0) is theta in [0, theta_i], branch "middle" (k = 1)
    is theta in [theta_i, 1/2].
    """
    shift = {"dilute": 0.0, "middle": 2.0 * np.pi / 3.0}[branch]

    def theta_of_speed(xi):
        arg = np.clip(3.0 * np.sqrt(3.0) * np.asarray(xi, dtype=float) / A, -1.0, 1.0)
        return 0.5 - np.cos(np.arccos(arg) / 3.0 - shift) / np.sqrt(3.0)

    return theta_of_speed


def _tangent_point_constant_k(theta_b):
    """The theta_a != theta_b where the chord from (theta_b, f(theta_b)) touches f = -A theta^2 (1-theta)^2.

    In w = 1/2 - theta the tangency f[theta_a, theta_b] = f'(theta_a) is, after
    removing the trivial root w_a = w_b, 3 w_a^2 + 2 w_b w_a - (1/2 - w_b^2) = 0,
    so w_a = (-w_b + sqrt(3/2 - 2 w_b^2))/3. From theta_b = 0 it gives 1/3.
    Independent of A.
    """
    w_b = 0.5 - theta_b
    return 0.5 - (-w_b + np.sqrt(1.5 - 2.0 * w_b * w_b)) / 3.0


# ---------------------------------------------------------------------------
# Exact Riemann structures and the top-hat layer
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Shock:
    """A kinematic shock moving at ``speed`` from ``theta_left`` (lower x) to ``theta_right``.

    Its speed is the Rankine-Hugoniot value (f(theta_right) - f(theta_left)) /
    (theta_right - theta_left).
    """

    speed: float
    theta_left: float
    theta_right: float


@dataclass(frozen=True)
class Fan:
    """A centred rarefaction: theta = theta_of_speed(xi) for speed_left <= xi <= speed_right.

    xi = (x - x_edge)/t, and theta_of_speed inverts f'(theta) = xi on the
    branch of theta between ``theta_left`` (at speed_left) and ``theta_right``.
    """

    speed_left: float
    speed_right: float
    theta_left: float
    theta_right: float
    theta_of_speed: Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class RiemannSolution:
    """Self-similar solution theta(xi), xi = (x - x_edge)/t, of one edge of the layer.

    ``waves`` are ordered from lower to higher x; the state is ``theta_left``
    below the first wave and ``theta_right`` above the last.
    """

    theta_left: float
    theta_right: float
    waves: tuple

    @property
    def slowest(self) -> float:
        """Speed of the lowest (left-most) wave edge."""
        w = self.waves[0]
        return w.speed if isinstance(w, Shock) else w.speed_left

    @property
    def fastest(self) -> float:
        """Speed of the highest (right-most) wave edge."""
        w = self.waves[-1]
        return w.speed if isinstance(w, Shock) else w.speed_right

    def theta(self, xi):
        """theta at similarity coordinate xi (array)."""
        xi = np.asarray(xi, dtype=float)
        theta = np.full(xi.shape, float(self.theta_left))
        for w in self.waves:  # each wave overrides everything above it
            if isinstance(w, Shock):
                theta[xi > w.speed] = w.theta_right
            else:
                above = xi >= w.speed_left
                inside = above & (xi <= w.speed_right)
                theta[above] = w.theta_right
                theta[inside] = w.theta_of_speed(xi[inside])
        return theta


@dataclass(frozen=True)
class LayerWavePositions:
    """Positions at time t of the outer and inner wave edges of a top-hat layer.

    The front (lower edge) waves span [front_lower, front_upper] and the rear
    (upper edge) waves span [rear_lower, rear_upper]; a lone shock has
    lower == upper. The plateau theta = theta_hat is [front_upper, rear_lower].
    """

    front_lower: float
    front_upper: float
    rear_lower: float
    rear_upper: float


@dataclass(frozen=True)
class TopHatLayer:
    """Exact Kynch solution for theta(x, 0) = theta_hat on [x_front0, x_rear0], 0 elsewhere.

    ``front`` solves the Riemann problem 0 | theta_hat at x_front0 and ``rear``
    the problem theta_hat | 0 at x_rear0. The sum of the two is exact until the
    front's highest wave meets the rear's lowest, at ``t_interaction``; walls
    are not part of it (see :meth:`t_valid`).
    """

    theta_hat: float
    x_front0: float
    x_rear0: float
    front: RiemannSolution
    rear: RiemannSolution

    @property
    def t_interaction(self) -> float:
        """t* = (x_rear0 - x_front0) / (front.fastest - rear.slowest); inf if they never meet."""
        closing = self.front.fastest - self.rear.slowest
        return (self.x_rear0 - self.x_front0) / closing if closing > 0.0 else np.inf

    def t_valid(self, x_min=0.0, x_max=1.0) -> float:
        """Earliest of t_interaction and the first wave reaching a wall at x_min or x_max."""
        t = [self.t_interaction]
        if self.front.slowest < 0.0:
            t.append((self.x_front0 - x_min) / -self.front.slowest)
        if self.rear.fastest > 0.0:
            t.append((x_max - self.x_rear0) / self.rear.fastest)
        return min(t)

    def wave_positions(self, t) -> LayerWavePositions:
        """Front and rear wave-edge positions at time t (see :class:`LayerWavePositions`)."""
        return LayerWavePositions(
            front_lower=self.x_front0 + self.front.slowest * t,
            front_upper=self.x_front0 + self.front.fastest * t,
            rear_lower=self.x_rear0 + self.rear.slowest * t,
            rear_upper=self.x_rear0 + self.rear.fastest * t,
        )

    def theta(self, x, t):
        """theta(x, t), valid for 0 <= t <= t_interaction (walls ignored)."""
        x = np.asarray(x, dtype=float)
        if t > self.t_interaction * (1.0 + 1e-12):
            raise ValueError(f"t = {t} is past the wave interaction at {self.t_interaction}")
        if t == 0.0:
            return np.where((x >= self.x_front0) & (x <= self.x_rear0), self.theta_hat, 0.0)
        p = self.wave_positions(t)
        split = 0.5 * (p.front_upper + p.rear_lower)
        return np.where(
            x < split,
            self.front.theta((x - self.x_front0) / t),
            self.rear.theta((x - self.x_rear0) / t),
        )


def top_hat_constant_dv(theta_hat, delta_v, x_front0, x_rear0) -> TopHatLayer:
    """Kynch solution of a top-hat layer with constant DeltaV, Monaghan (1997), eq. (7.12).

    theta_t + [DeltaV (2 theta - 1)] theta_x = 0, f = -DeltaV theta (1 - theta)
    convex, dust falling towards -x. With DV = DeltaV > 0:

    * front (x_front0, 0 below, theta_hat above): a rarefaction fan,
      theta = (1 + xi/DV)/2 for xi = (x - x_front0)/t in
      [-DV, DV (2 theta_hat - 1)]; leading edge x_front0 - DV t, trailing edge
      x_front0 + DV (2 theta_hat - 1) t, so the front spreads over
      2 DV theta_hat t, as the paper says;
    * rear (x_rear0): a kinematic shock at x_rear0 - DV (1 - theta_hat) t
      (Rankine-Hugoniot speed f(theta_hat)/theta_hat, the dust velocity (7.11));
    * the shock overtakes the fan's trailing edge at
      t* = (x_rear0 - x_front0) / (DV theta_hat).

    Parameters
    ----------
    theta_hat : float
        Dust volume fraction in the layer, 0 < theta_hat <= 1.
    delta_v : float
        The constant relative velocity, > 0 (the paper: (7.6) at theta_hat).
    x_front0, x_rear0 : float
        Initial lower and upper edges, x_front0 < x_rear0.
    """
    if not (0.0 < theta_hat <= 1.0 and delta_v > 0.0 and x_front0 < x_rear0):
        raise ValueError("need 0 < theta_hat <= 1, delta_v > 0, x_front0 < x_rear0")
    dv = float(delta_v)
    fan = Fan(-dv, dv * (2.0 * theta_hat - 1.0), 0.0, theta_hat, _inverse_speed_constant_dv(dv))
    shock = Shock(-dv * (1.0 - theta_hat), theta_hat, 0.0)
    return TopHatLayer(
        theta_hat,
        x_front0,
        x_rear0,
        front=RiemannSolution(0.0, theta_hat, (fan,)),
        rear=RiemannSolution(theta_hat, 0.0, (shock,)),
    )


def top_hat_constant_k(theta_hat, A, x_front0, x_rear0) -> TopHatLayer:
    """Kynch solution of a top-hat layer with constant K: f = -A theta^2 (1 - theta)^2; (7.6), (7.11).

    DeltaV(theta) = A theta (1 - theta), A = g (rho_d - rho_g)/K. The flux is
    concave on [0, theta_i], theta_i = (3 - sqrt 3)/6 ~ 0.211, and convex on
    [theta_i, 1/2], so the entropy solution of each edge follows the convex
    hull (front, 0 | theta_hat) or concave hull (rear, theta_hat | 0) of f
    on [0, theta_hat]. Speeds: f'(theta) = -2 A theta (1 - theta)(1 - 2 theta).

    Front (lower edge, x_front0):

    * theta_hat <= 1/3: a shock at speed s = f(theta_hat)/theta_hat
      = -A theta_hat (1 - theta_hat)^2 (the dust velocity in the layer);
    * 1/3 < theta_hat <= 1/2: a shock 0 -> 1/3 at speed f'(1/3) = -4A/27
      (where the chord from theta = 0 is tangent to f), followed by a fan
      1/3 -> theta_hat over xi in [-4A/27, f'(theta_hat)].

    Rear (upper edge, x_rear0):

    * theta_hat <= theta_i: a fan theta_hat -> 0 over
      xi in [f'(theta_hat), 0]: its upper edge stays at x_rear0 (dilute dust
      barely settles under constant K) and its lower edge moves at
      f'(theta_hat) = -2 A theta_hat (1 - theta_hat)(1 - 2 theta_hat);
    * theta_i < theta_hat <= 1/2: a shock theta_hat -> a at speed f'(a),
      followed by a fan a -> 0 over [f'(a), 0], with the tangent point
      a = 1/2 - w_a, w_a = (sqrt(3/2 - 2 w_b^2) - w_b)/3, w_b = 1/2 - theta_hat.

    In a fan theta(xi) = 1/2 - cos(phi/3 - 2 pi k/3)/sqrt 3,
    phi = arccos(3 sqrt(3) xi/A), k = 0 for theta < theta_i and k = 1 above.
    For theta_hat <= theta_i the rear fan's lower edge overtakes the front
    shock at t* = (x_rear0 - x_front0) / (s - f'(theta_hat))
    = (x_rear0 - x_front0) / (A theta_hat (1 - theta_hat)(1 - 3 theta_hat)),
    about 0.2 for the paper's layer; in general see
    :attr:`TopHatLayer.t_interaction`.

    Parameters
    ----------
    theta_hat : float
        Dust volume fraction in the layer, 0 < theta_hat <= 1/2.
    A : float
        g (rho_d - rho_g)/K, > 0 (:func:`drag_velocity_scale`).
    x_front0, x_rear0 : float
        Initial lower and upper edges, x_front0 < x_rear0.
    """
    if not (0.0 < theta_hat <= 0.5 and A > 0.0 and x_front0 < x_rear0):
        raise ValueError("need 0 < theta_hat <= 1/2, A > 0, x_front0 < x_rear0")
    A = float(A)

    def fprime(th):
        return float(kynch_speed_constant_k(th, A))

    if theta_hat <= 1.0 / 3.0:
        s = -A * theta_hat * (1.0 - theta_hat) ** 2
        front_waves = (Shock(s, 0.0, theta_hat),)
    else:
        s = fprime(1.0 / 3.0)
        front_waves = (
            Shock(s, 0.0, 1.0 / 3.0),
            Fan(s, fprime(theta_hat), 1.0 / 3.0, theta_hat, _inverse_speed_constant_k(A, "middle")),
        )
    dilute = _inverse_speed_constant_k(A, "dilute")
    if theta_hat <= THETA_INFLECTION_CONSTANT_K:
        rear_waves = (Fan(fprime(theta_hat), 0.0, theta_hat, 0.0, dilute),)
    else:
        a = float(_tangent_point_constant_k(theta_hat))
        rear_waves = (Shock(fprime(a), theta_hat, a), Fan(fprime(a), 0.0, a, 0.0, dilute))
    return TopHatLayer(
        theta_hat,
        x_front0,
        x_rear0,
        front=RiemannSolution(0.0, theta_hat, front_waves),
        rear=RiemannSolution(theta_hat, 0.0, rear_waves),
    )


# ---------------------------------------------------------------------------
# Measuring a layer
# ---------------------------------------------------------------------------


def layer_edges(theta_profile, x, threshold, theta_hat=None):
    """Front and rear of a layer: the first and last x where theta crosses threshold * theta_hat.

    The crossing is linearly interpolated between the two samples that bracket
    it (front: last sample at or below the level and the first above it; rear
    likewise from above), so the same function measures SPH particle
    profiles, finite-volume cell values and sampled exact solutions alike.

    Parameters
    ----------
    theta_profile : array_like, shape [n]
        Dust volume fraction (or any layer density) at positions x.
    x : array_like, shape [n]
        Sample positions, in any order (they are sorted).
    threshold : float
        Level as a fraction of theta_hat, 0 < threshold < 1.
    theta_hat : float, optional
        Reference layer value; defaults to the profile's maximum.

    Returns
    -------
    front, rear : float
        Lowest and highest crossing positions; (nan, nan) if theta never
        exceeds the level.
    """
    x = np.asarray(x, dtype=float)
    theta = np.asarray(theta_profile, dtype=float)
    order = np.argsort(x, kind="stable")
    x, theta = x[order], theta[order]
    if theta_hat is None:
        theta_hat = theta.max()
    level = threshold * theta_hat
    above = np.flatnonzero(theta > level)
    if above.size == 0:
        return np.nan, np.nan

    def crossing(i_out, i_in):
        return x[i_out] + (level - theta[i_out]) / (theta[i_in] - theta[i_out]) * (x[i_in] - x[i_out])

    i, j = above[0], above[-1]
    front = x[i] if i == 0 else crossing(i - 1, i)
    rear = x[j] if j == x.size - 1 else crossing(j + 1, j)
    return float(front), float(rear)


# ---------------------------------------------------------------------------
# Godunov finite-volume reference solver
# ---------------------------------------------------------------------------


def godunov_flux_unimodal(theta_left, theta_right, flux, theta_min=0.5):
    """Exact Godunov flux for a flux with a single minimum at theta_min.

    F(theta_L, theta_R) = min_{[theta_L, theta_R]} f if theta_L <= theta_R,
    max_{[theta_R, theta_L]} f otherwise, which for f decreasing below
    theta_min and increasing above it is
    F = max(f(max(theta_L, theta_min)), f(min(theta_R, theta_min))).
    Both Kynch fluxes have this form on [0, 1] with theta_min = 1/2
    (:func:`kynch_flux_constant_dv`, :func:`kynch_flux_constant_k`),
    though the second is not convex.
    """
    theta_left = np.asarray(theta_left, dtype=float)
    theta_right = np.asarray(theta_right, dtype=float)
    return np.maximum(
        flux(np.maximum(theta_left, theta_min)), flux(np.minimum(theta_right, theta_min))
    )


def godunov_flux_sampled(theta_left, theta_right, flux, n_samples=65):
    """Godunov flux for an arbitrary flux: the min/max over n_samples points of the interval.

    F = min_{[theta_L, theta_R]} f if theta_L <= theta_R, else max_{[theta_R, theta_L]} f,
    each extremum taken over n_samples equally spaced points including both
    ends, so it is exact when the extremum is at an end and otherwise within
    max|f''| (Delta theta / (n_samples - 1))^2 / 8 of it.
    """
    theta_left = np.asarray(theta_left, dtype=float)
    theta_right = np.asarray(theta_right, dtype=float)
    s = np.linspace(0.0, 1.0, n_samples)[:, None]
    f = flux(theta_left + s * (theta_right - theta_left))
    return np.where(theta_left <= theta_right, f.min(axis=0), f.max(axis=0))


@dataclass(frozen=True)
class GodunovResult:
    """Finite-volume solution at time t.

    x : ndarray, shape [n]   cell centres
    theta : ndarray, shape [n]   cell averages
    t : float   final time
    n_steps : int   number of time steps taken
    """

    x: np.ndarray
    theta: np.ndarray
    t: float
    n_steps: int


def top_hat_cell_averages(n_cells, theta_hat, x_front0, x_rear0, x_min=0.0, x_max=1.0):
    """Exact cell averages of theta_hat on [x_front0, x_rear0], 0 elsewhere, on n uniform cells."""
    edges = np.linspace(x_min, x_max, n_cells + 1)
    overlap = np.clip(np.minimum(edges[1:], x_rear0) - np.maximum(edges[:-1], x_front0), 0.0, None)
    return theta_hat * overlap / np.diff(edges)


def solve_godunov(
    theta0,
    t_end,
    flux,
    speed,
    *,
    x_min=0.0,
    x_max=1.0,
    cfl=0.9,
    theta_min=0.5,
    numerical_flux=None,
):
    """First-order Godunov scheme for theta_t + f(theta)_x = 0 between rigid walls.

    theta_i^{n+1} = theta_i^n - (dt/dx) (F_{i+1/2} - F_{i-1/2}), with the
    Godunov flux F at interior faces and F = 0 at x_min and x_max (no dust
    crosses a rigid wall). dt = cfl dx / max|f'|, the maximum taken over the
    cell values and 257 points spanning [min theta, max theta], since for a
    non-convex f the fastest wave in a Riemann fan can be faster than f' at
    either state. The last step is shortened to land on t_end.

    Parameters
    ----------
    theta0 : array_like, shape [n]
        Initial cell averages on n uniform cells of [x_min, x_max].
    t_end : float
        Final time.
    flux, speed : callable
        f(theta) and f'(theta), vectorised.
    x_min, x_max : float
        Wall positions.
    cfl : float
        Courant number, <= 1.
    theta_min : float
        Location of the flux's single minimum, for :func:`godunov_flux_unimodal`.
    numerical_flux : callable, optional
        F(theta_L, theta_R) replacing the unimodal Godunov flux, e.g. a
        closure over :func:`godunov_flux_sampled` for a flux of other shape.

    Returns
    -------
    GodunovResult
    """
    theta = np.array(theta0, dtype=float)
    n = theta.size
    dx = (x_max - x_min) / n
    if numerical_flux is None:

        def numerical_flux(tl, tr):
            return godunov_flux_unimodal(tl, tr, flux, theta_min)

    s = np.linspace(0.0, 1.0, 257)
    face_flux = np.zeros(n + 1)
    t, n_steps = 0.0, 0
    while t < t_end:
        lo, hi = theta.min(), theta.max()
        s_max = max(np.abs(speed(theta)).max(), np.abs(speed(lo + s * (hi - lo))).max())
        dt = t_end - t if s_max == 0.0 else min(cfl * dx / s_max, t_end - t)
        face_flux[1:-1] = numerical_flux(theta[:-1], theta[1:])
        theta -= (dt / dx) * np.diff(face_flux)
        t += dt
        n_steps += 1
        if t_end - t <= 1e-14 * t_end:
            t = t_end
    x = x_min + (np.arange(n) + 0.5) * dx
    return GodunovResult(x=x, theta=theta, t=t, n_steps=n_steps)
