"""pairs.scatter_add (np.bincount) against its oracle pairs.scatter_add_at (np.add.at), bit for bit.

The pair sums of the model go through scatter_add; the outputs of every case must not change by a
byte when it replaces np.add.at, so equality here is exact (no tolerance): same additions, same order.
"""

import numpy as np
import pytest

from dustysph.pairs import scatter_add, scatter_add_at


@pytest.mark.parametrize("shape", [(), (1,), (2,), (3,)])
def test_scatter_add_is_add_at_bit_for_bit(shape):
    rng = np.random.default_rng(7)
    n, p = 50, 2000
    terms = []
    for _ in range(2):  # two terms, as the symmetric sums of (2.5) and (2.18) have
        idx = np.sort(rng.integers(0, n, p))  # repeated indices, in pair-list order
        w = rng.standard_normal((p,) + shape) * 10.0 ** rng.integers(-8, 8, (p,) + shape)
        w[::97] = -0.0
        terms.append((idx, w))
    for k in (1, 2):
        fast, slow = scatter_add(n, *terms[:k]), scatter_add_at(n, *terms[:k])
        assert fast.shape == slow.shape
        assert fast.tobytes() == slow.tobytes()


def test_scatter_add_of_no_pairs_is_zero():
    idx = np.zeros(0, np.int64)
    assert scatter_add(4, (idx, np.zeros((0, 2)))).tobytes() == np.zeros((4, 2)).tobytes()
    assert scatter_add(0, (idx, np.zeros(0))).shape == (0,)


def test_phase_with_is_dataclasses_replace():
    import dataclasses

    from dustysph.state import Phase

    p = Phase(*(np.arange(3.0).reshape(3, 1),) * 2, *(np.arange(3.0),) * 3)
    assert [f.name for f in dataclasses.fields(Phase)] == ["x", "v", "m", "rhohat", "theta"]
    for changes in ({}, {"x": np.zeros((3, 1))}, {"rhohat": np.ones(3), "theta": np.ones(3)}):
        a, b = p.with_(**changes), dataclasses.replace(p, **changes)
        assert all(getattr(a, f) is getattr(b, f) for f in ("x", "v", "m", "rhohat", "theta"))
    with pytest.raises(TypeError):
        p.with_(rho=np.ones(3))
