"""The two random pairs of issue 15 that ran past 60 s (Singular's minAssGTZ does not finish
them either): they finish, verified, and their components are checked numerically.

Each is one prime curve.  Independent checks, by numpy alone: solutions of the input found
by Newton's method from random starts (at random values of ``L``) lie on a component, and
points of each component (solved from the component's own generators) satisfy the input.
The engine's own verification already proves the decomposition exactly.
"""

import numpy as np
import pytest
import sympy

from trigfactor import TrigRing

R = TrigRing(["x", "y"], variables=["L"])
HARD = {
    "first": ["5*sin(y)*L + 6*cos(y) + 9*cos(x + y)*L + 5*sin(x - y)",
              "-2*cos(2*x - y)*L - 5*cos(2*x) - cos(2*y)*L"],
    "second": ["cos(y) - 3*cos(x)*L - 2*cos(x + y)*L**2 - sin(y)*L",
               "-2*sin(x + y)*L + sin(x - y) - 3*cos(y)*L - 2*sin(x - 2*y)*L + 2*sin(y)*L + 5"],
}


X, Y, LL = sympy.symbols("x y L")


def _f(polys, L):
    fs = [sympy.lambdify((X, Y, LL), p.to_sympy(), "numpy") for p in polys]
    return lambda v: np.array([float(f(v[0], v[1], L)) for f in fs])


def _newton(F, v, steps=60, h=1e-7):
    for _ in range(steps):
        f = F(v)
        if np.linalg.norm(f) < 1e-13:
            return v
        J = np.column_stack([(F(v + h * e) - f) / h for e in np.eye(2)])
        try:
            v = v - np.linalg.lstsq(J, f, rcond=None)[0]
        except np.linalg.LinAlgError:
            return None
    return v if np.linalg.norm(F(v)) < 1e-10 else None


def _solutions(polys, rng, want=6):
    """Numerical points ``(x, y, L)`` of ``V(polys)``, ``L`` drawn at random."""
    found = []
    for _ in range(400):
        L = rng.uniform(-2, 2)
        v = _newton(_f(polys, L), rng.uniform(-np.pi, np.pi, 2))
        if v is not None:
            found.append((v[0], v[1], L))
            if len(found) >= want:
                break
    return found


@pytest.mark.parametrize("name", sorted(HARD))
def test_hard_pair_finishes_verified_and_numerically_right(name):
    gens = [R(g) for g in HARD[name]]
    primes = R.ideal(gens).minimal_primes(timeout=600)
    assert [P.dimension() for P in primes] == [1]
    rng = np.random.default_rng(7)
    # solutions of the input lie on a component
    pts = _solutions(gens, rng)
    assert len(pts) >= 3
    for x, y, L in pts:
        assert min(max(abs(float(g.evaluate({"x": x, "y": y, "L": L})))
                       for g in P.trig_generators()) for P in primes) < 1e-7
    # points of each component satisfy the input
    for P in primes:
        comp = list(P.trig_generators())
        for x, y, L in _solutions(comp[:2], rng, want=3):
            if max(abs(float(g.evaluate({"x": x, "y": y, "L": L}))) for g in comp) < 1e-8:
                assert max(abs(float(g.evaluate({"x": x, "y": y, "L": L}))) for g in gens) < 1e-7
