"""Numerics: exact Jacobian against finite differences, SVD ranks, Newton, tracing."""

import math

import numpy as np
import pytest
import sympy as sp

from mechanisms.errors import NumericsError
from mechanisms.linkages.eight_link import EightLink
from mechanisms.numerics import (CurveTracer, instantaneous_dof, loop_residuals, max_residual,
                                 newton_project, singular_values, tangent_space, trace_curve,
                                 wrap_angles)


@pytest.fixture(scope="module")
def system():
    return EightLink().build()


def test_jacobian_matches_finite_differences(system):
    x = np.array([0.4, 1.3, -2.0, 0.2, 37.0])
    J = system.jacobian(x)
    h = 1e-6
    for k in range(5):
        e = np.zeros(5)
        e[k] = h
        fd = (system.residuals(x + e) - system.residuals(x - e)) / (2 * h)
        assert np.allclose(J[:, k], fd, rtol=1e-6, atol=1e-6)


def test_hand_derived_jacobian_entry(system):
    # d/dL of eq1 = cos(phi_a) + cos(phi_b) + 2L/90
    x = np.array([0.4, 1.3, -2.0, 0.2, 37.0])
    assert math.isclose(system.jacobian(x)[0, 4], math.cos(0.4) + math.cos(1.3) + 74 / 90)


def test_residuals_mode_1(system):
    x = {"phi_a": 0.3, "phi_b": math.pi - 0.3, "psi_a": 1.1, "psi_b": math.pi - 1.1, "L": 25}
    assert max_residual(system, x) < 1e-12
    assert loop_residuals(system, x).shape == (4,)
    x["L"] = 26
    assert max_residual(system, x) > 0.1


def test_dof_and_singular_values(system):
    t = [0.0, math.pi, 0.0, math.pi, 25.0]            # T(1^2^3) I: rank 1
    sv = singular_values(system, t)
    assert np.sum(sv > 1e-9) == 1 and instantaneous_dof(system, t) == 4
    phi = math.pi - math.acos(7 / 18) / 2             # T(2^4) I
    t24 = [phi, phi, -phi, -phi, 100.0]
    assert max_residual(system, t24) < 1e-9 and instantaneous_dof(system, t24) == 2
    # a 10-digit perturbation keeps the count (the documented tolerance)
    assert instantaneous_dof(system, np.round(t24, 10)) == 2


def test_wrap():
    assert wrap_angles([-math.pi, 3 * math.pi, 7.0], 2).tolist() == [math.pi, math.pi, 7.0]


def test_newton_project_and_failure():
    t = sp.Symbol("t")
    from mechanisms.base import numeric_function, numeric_jacobian
    f = numeric_function([sp.cos(t) - sp.Rational(1, 2)], ["t"], [])
    J = numeric_jacobian([sp.cos(t) - sp.Rational(1, 2)], ["t"], [])
    assert math.isclose(newton_project(f, J, [1.0])[0], math.pi / 3)
    g = numeric_function([sp.cos(t) - 2], ["t"], [])
    G = numeric_jacobian([sp.cos(t) - 2], ["t"], [])
    with pytest.raises(NumericsError):
        newton_project(g, G, [0.5], maxit=10)


def test_trace_circle_with_variable():
    u, r = sp.symbols("u r")
    pts, closed = trace_curve([r - 2 - sp.cos(u)], ["u"], ["r"], [0.1, 3.0], step=0.05)
    assert closed and np.allclose(pts[:, 1], 2 + np.cos(pts[:, 0]), atol=1e-9)
    assert np.ptp(pts[:, 0]) > 2 * math.pi - 0.1


def test_tangent_space_mode_1(system):
    x = [0.3, math.pi - 0.3, 1.1, math.pi - 1.1, 25.0]
    T = tangent_space(system.jacobian, x)
    assert T.shape == (5, 2)
    assert np.allclose(system.jacobian(x) @ T, 0, atol=1e-9)
    # mode 1 moves with phi_b = pi - phi_a: the tangents satisfy dphi_a + dphi_b = 0, dL = 0
    assert np.allclose(T[0] + T[1], 0, atol=1e-9) and np.allclose(T[4], 0, atol=1e-9)


def test_open_curve_stops_at_inequality():
    x, y = sp.symbols("x y")
    tracer = CurveTracer([sp.cos(x) + sp.cos(y)], ["x", "y"], [],
                         admissible=lambda p: math.cos(p[0]) > 0.5)
    pts, closed = tracer.trace(np.array([0.5, math.pi - 0.5]), step=0.05)
    assert not closed and np.all(np.cos(pts[:, 0]) > 0.5)
    assert pts[:, 0].max() > math.pi / 3 - 0.06 and pts[:, 0].min() < -math.pi / 3 + 0.06


def test_unique_rows_is_numpy_unique():
    # the compiled Jacobians' monomials: the rows and inverse of numpy's own np.unique(axis=0)
    from mechanisms.numerics import _unique_rows
    rng = np.random.default_rng(7)
    shapes = [(1, 1), (5, 3), (40, 9), (60, 4)]
    for rows, cols in shapes:
        for top in (1, 2, 5, 40):
            r = rng.integers(0, top, size=(rows, cols))
            want, inverse = np.unique(r, axis=0, return_inverse=True)
            got, got_inverse = _unique_rows(r)
            assert got.tolist() == want.tolist()
            assert got_inverse.tolist() == np.asarray(inverse).reshape(-1).tolist()
    wide = np.array([[2 ** 40, 1], [0, 2 ** 40], [2 ** 40, 1]])    # past 63 bits: numpy's path
    assert _unique_rows(wide)[0].tolist() == [[0, 2 ** 40], [2 ** 40, 1]]
