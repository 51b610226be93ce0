"""Storage reused from one time step to the next: a pool of large arrays.

A step makes arrays as long as the number of pairs (the pair list, its
coefficients, search scratch) and as long as the number of particles (the
shifted positions, the new velocities).  Fresh memory for each of them
costs page faults, and with transparent huge pages sometimes a stall while
the kernel compacts memory: at N = 1e6 per phase these made the step several
times the cost of its sweeps, and its time unstable.  A model therefore
keeps an :class:`ArrayPool` and takes its large arrays from it.

Safety comes from reference counts: :meth:`ArrayPool.take` hands out a view
of a pooled array only when nothing outside the pool refers to that array.
Every numpy view holds a reference to the array that owns its memory, so as
long as any part of an earlier result is alive (in a cache, a caller's
variable, a frame kept for output, a study's frozen system) its storage is
not handed out again; a busy pool simply allocates.  Results therefore stay
plain values, exactly as if they had been freshly allocated.
"""

from __future__ import annotations

import sys

import numpy as np

MIN_BYTES = 1 << 16  # smaller arrays come from numpy directly: malloc serves them without page faults

try:  # numpy asks the kernel for transparent huge pages on large arrays (madvise); see _fresh
    from numpy._core.multiarray import _set_madvise_hugepage
except ImportError:  # pragma: no cover - numpy < 2
    try:
        from numpy.core.multiarray import _set_madvise_hugepage
    except ImportError:
        _set_madvise_hugepage = None


def _fresh(n: int, dtype) -> np.ndarray:
    """np.empty for the pool, without numpy's madvise(MADV_HUGEPAGE).

    Where the kernel compacts memory to serve madvised huge pages (THP
    defrag=madvise, as here), first touching a fresh 192 MB pair list took
    0.55 s (measured, N = 1e6 per phase, 1D), against 0.08 s in small pages;
    the steps that reuse the array run at the same speed either way (the
    sweeps 0.092 s with and without).  Arrays outside the pool are left to numpy.
    """
    if _set_madvise_hugepage is None:
        return np.empty(n, dtype)
    previous = _set_madvise_hugepage(False)
    try:
        return np.empty(n, dtype)
    finally:
        _set_madvise_hugepage(previous)


class ArrayPool:
    """Large arrays kept for reuse; see the module docstring."""

    LIMIT = 48  # pooled arrays kept at most (a step of every kind uses a few dozen)

    def __init__(self):
        self._pool: list[np.ndarray] = []
        self.hints: dict = {}  # users' notes for their next call (e.g. the last pair count of a search)

    def _idle(self, k: int) -> bool:
        return sys.getrefcount(self._pool[k]) == 2  # the pool's list and getrefcount's own argument

    def take(self, n: int, dtype=float) -> np.ndarray:
        """An uninitialised array of n elements of ``dtype``: a view of an idle pooled array."""
        n = int(n)
        if n < MIN_BYTES // 8:  # (every dtype used here has 8 bytes; smaller ones only pool later)
            return np.empty(n, dtype)
        dtype = np.dtype(dtype)
        if n * dtype.itemsize < MIN_BYTES:
            return np.empty(n, dtype)
        best, small, outgrown = -1, -1, []
        for k in range(len(self._pool)):  # (no local name for a pooled array: it would count as a user)
            if self._pool[k].dtype != dtype or not self._idle(k):
                continue
            size = self._pool[k].size
            if n <= size <= 2 * n and (best < 0 or size < self._pool[best].size):
                best = k  # (a much larger array is kept for a request of its own size)
            elif size < n:
                small = k
                if 2 * size >= n:
                    outgrown.append(k)
        if best >= 0:
            return self._pool[best][:n]
        buf = _fresh(n + n // 16, dtype)  # a little room, so that a slowly growing count still fits
        if outgrown:  # idle arrays of half the request or more: the earlier storage of a list that grew, all dropped
            self._pool[outgrown[0]] = buf  # (dropping only one would leave one behind at each growth)
            for k in reversed(outgrown[1:]):
                del self._pool[k]
        elif small >= 0:
            self._pool[small] = buf  # the idle array that was too small is dropped
        else:
            self._pool.append(buf)
            if len(self._pool) > self.LIMIT:  # forget an idle array, else the oldest (its users keep it)
                drop = next((k for k in range(len(self._pool) - 1) if self._idle(k)), 0)
                del self._pool[drop]
        return buf[:n]

    def release(self) -> None:
        """Forget every idle array (its memory is freed); those in use stay, for reuse once they are idle."""
        self._pool = [self._pool[k] for k in range(len(self._pool)) if not self._idle(k)]

    @property
    def nbytes(self) -> int:
        """Bytes held by the pool (idle or in use)."""
        return int(sum(b.nbytes for b in self._pool))


def empty(pool: ArrayPool | None, shape, dtype=float) -> np.ndarray:
    """np.empty(shape, dtype), from ``pool`` when one is given."""
    if pool is None:
        return np.empty(shape, dtype)
    if isinstance(shape, (int, np.integer)):
        return pool.take(shape, dtype)
    n = 1
    for k in shape:
        n *= int(k)
    return pool.take(n, dtype).reshape(shape)
