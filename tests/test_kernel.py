"""The cubic-spline kernel: normalisation and gradient by quadrature (kernel.py)."""

import numpy as np
import pytest
from scipy import integrate

from dustysph import kernel


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("h", [0.06, 1.0, 3.7])
def test_normalisation(dim, h):
    # integral of W over R^dim = 1; surface factors 2, 2 pi r, 4 pi r^2
    shell = {1: lambda r: 2.0, 2: lambda r: 2 * np.pi * r, 3: lambda r: 4 * np.pi * r * r}[dim]
    val, _ = integrate.quad(lambda r: kernel.W(r, h, dim) * shell(r), 0, 2 * h, points=[h], epsabs=1e-14)
    assert val == pytest.approx(1.0, abs=1e-12)  # quadrature of a piecewise cubic is exact to round-off


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_derivative_matches_finite_difference(dim):
    h = 0.7
    r = np.linspace(0.01, 2.2 * h, 301)
    eps = 1e-6
    fd = (kernel.W(r + eps, h, dim) - kernel.W(r - eps, h, dim)) / (2 * eps)
    # central differences of a C2 function: error O(eps^2 W''') ~ 1e-12, plus round-off 1e-16/eps ~ 1e-10
    assert np.allclose(kernel.dWdr(r, h, dim), fd, atol=1e-8)
    assert np.allclose(kernel.F(r, h, dim), kernel.dWdr(r, h, dim) / r, rtol=1e-13, atol=1e-15)


def test_gradient_integrates_to_minus_one_first_moment():
    # int x dW/dx dx = -int W dx = -1 in 1D (integration by parts): checks the sign and scale of F
    h = 0.3
    val, _ = integrate.quad(lambda x: x * x * kernel.F(abs(x), h, 1), -2 * h, 2 * h, points=[-h, 0, h])
    assert val == pytest.approx(-1.0, abs=1e-12)


def test_support_and_limits():
    h = 1.0
    assert kernel.W(np.array([2.0, 2.5]), h, 1).tolist() == [0.0, 0.0]
    assert kernel.F(np.array([0.0]), h, 1)[0] == pytest.approx(-3.0 * kernel.SIGMA[1])
    assert np.all(kernel.F(np.linspace(0, 2, 50), h, 3) <= 0)  # F <= 0 (2.8)
    with pytest.raises(ValueError):
        kernel.W(np.array([0.1]), h, 4)
