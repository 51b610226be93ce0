"""Convergence as an asymptotic order: the one definition the claims engine judges by and the
studies that measure an order use (``dustysph.claims``'s docstring, "Convergence", says it for the
report).

Levels q_1 ... q_k of a value, coarse to fine, each refining by 2: the observed orders
p_i = log2(|q_i - q_{i+1}| / |q_{i+1} - q_{i+2}|); an order is asymptotic only over at least
``MIN_ORDER_LEVELS`` levels, and a claimed order holds only if the last two observed orders meet it.
A module of its own, so that a study computing an order (the remedies' Strang coupling) does not
rerun at every edit of the claims engine.
"""

from __future__ import annotations

import math
from itertools import pairwise

MIN_ORDER_LEVELS = 5  # an observed order is asymptotic only over at least this many levels


def _differences(values: list[float]) -> list[float]:
    """q_i − q_{i+1} of successive levels."""
    return [a - b for a, b in pairwise(values)]


def observed_orders(values: list[float]) -> list[float]:
    """p_i = log2(|q_i − q_{i+1}| / |q_{i+1} − q_{i+2}|) of levels q_1 … q_k, coarse to fine (ratio 2).

    ∞ where the finer difference is zero, −∞ where the coarser one is, nan where both are.
    """
    orders = []
    for coarse, fine in pairwise(_differences(values)):
        if fine == 0.0:
            orders.append(math.nan if coarse == 0.0 else math.inf)
        elif coarse == 0.0:
            orders.append(-math.inf)
        else:
            orders.append(math.log2(abs(coarse / fine)))
    return orders


def order_holds(values: list[float], order: float) -> bool:
    """A claimed order holds only if the last two observed orders meet it: at least
    ``MIN_ORDER_LEVELS`` levels, coarse to fine at ratio 2, whose last three differences keep one sign."""
    if len(values) < MIN_ORDER_LEVELS:
        return False
    if any(x * y < 0 for x, y in pairwise(_differences(values)[-3:])):
        return False
    return all(p >= order for p in observed_orders(values)[-2:])  # nan (no change at all) meets nothing


def _p(x: float) -> str:
    return "0/0" if math.isnan(x) else "∞" if x == math.inf else "−∞" if x == -math.inf else f"{x:.2f}".replace("-", "−")


# How the convergence column names a refinement: in the report's maths markup (dustysph.mathtext), as its
# texts write dt and N.
AXES = {"dt": r"$\mathrm{d}t$", "N": "$N$"}


def axis_text(axis: str) -> str:
    """A refinement's name as the convergence column writes it: dt -> $\\mathrm{d}t$, N -> $N$."""
    return AXES.get(axis, axis)


def convergence_text(axis: str, values: list[float]) -> str:
    """One axis of the convergence column (module docstring): observed orders, or the change of two levels,
    its symbols in the report's maths markup ("$\\mathrm{d}t$: $p$ = 2.01, 1.99, 2.00 (5 levels)")."""
    k, name = len(values), axis_text(axis)
    if k == 2:
        d = values[1] - values[0]
        if d == 0.0:
            return f"{name}: $\\Delta$ = 0 (2 levels)"
        rel = f", {fmt(abs(d / values[0]), 2)} relative" if values[0] else ""
        return f"{name}: $\\Delta$ = {fmt(d).replace('-', '−', 1)}{rel} (2 levels)"  # (a minus sign, not a hyphen)
    notes = [f"{k} levels"]
    if k < MIN_ORDER_LEVELS:
        notes.append("too few for an asymptotic order")
    flips = [i + 1 for i, (x, y) in enumerate(pairwise(_differences(values))) if x * y < 0]
    if flips:
        notes.append("differences change sign at " + ", ".join(f"$p_{i}$" for i in flips))
    return f"{name}: $p$ = {', '.join(_p(p) for p in observed_orders(values))} ({'; '.join(notes)})"


def fmt(x, sig: int = 3) -> str:
    """``x`` to ``sig`` significant figures (0.000123, 0.700, 1.23e+06 as 1.23×10⁶)."""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise TypeError(f"fmt needs a number, got {x!r}")
    if not math.isfinite(x):
        return str(x)
    mantissa, _, exponent = f"{x:#.{sig}g}".partition("e")
    mantissa = mantissa.rstrip(".")
    sup = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")
    return f"{mantissa}×10{str(int(exponent)).translate(sup)}" if exponent else mantissa


