"""Resultants: the paper's Eq. (5) -> (6) and Appendix A, checked against independent derivations."""

import random

import sympy
from fractions import Fraction

from trigfactor import TrigRing, factor, resultant
from trigfactor.factoring.resultants import angle_resultant

A1, A2, L1 = 45, 75, 25


def loop_equation(R, a, x, y):
    """a cos(x + y) + L (cos x + cos y) + (L^2 - L1^2)/(2a) + a: |A B11|^2 = L1^2 divided by 2a."""
    return R(f"{a}*cos({x} + {y}) + L*(cos({x}) + cos({y})) + (L**2 - {L1 ** 2})/(2*{a}) + {a}")


def test_variable_resultant_matches_sympy():
    R = TrigRing(["x"], ["L"])
    p, q = R("L**2 - cos(x)*L + 1"), R("L - sin(x)")
    ours = resultant(p, q, "L")
    c, s, L = sympy.symbols("c_x s_x L")
    ref = sympy.resultant(L**2 - c*L + 1, L - s, L)
    assert ours == R.from_cs(sympy.expand(ref))


def test_eq6_constant_and_factors():
    R = TrigRing(["phi_a", "psi_a"], ["L"])
    f = "L**4 + 240*L**3*cos({0}) + 6750*cos(2*{0})*L**2 + 7025*L**2 - 150000*L*cos({0}) - 9000000"
    r = resultant(R(f.format("phi_a")), R(f.format("psi_a")), "L")
    g = R("72900*cos(phi_a)**4 - 5940*cos(phi_a)**3*cos(psi_a) - 215280*cos(phi_a)**2*cos(psi_a)**2"
          " - 5940*cos(phi_a)*cos(psi_a)**3 + 72900*cos(psi_a)**4 + 63661*cos(phi_a)**2"
          " + 12122*cos(phi_a)*cos(psi_a) + 63661*cos(psi_a)**2 - 57600")
    expected = 36905625000000000000000000 * g * R("cos(phi_a) - cos(psi_a)") ** 4
    assert r == expected


def test_appendix_a_eliminates_phi_b():
    """Eliminating phi_b from the first two loop equations gives Eq. (2)'s first equation."""
    R = TrigRing(["phi_a", "phi_b"], ["L"])
    e1 = loop_equation(R, A1, "phi_a", "phi_b")
    e2 = loop_equation(R, A2, "phi_a", "phi_b")
    res = angle_resultant(e1, e2, "phi_b")
    assert not res.misses_pi
    value = res.value
    # Eq. (2), derived by hand (Appendix A): solving Eq. (1) linearly for
    # cos(phi_a + phi_b) = k1 and cos(phi_a) + cos(phi_b) = k2 gives
    # k1 = (L^2 - L1^2)/(2 a1 a2) - 1 and k2 = -(a1 + a2)(L^2 - L1^2)/(2 L a1 a2)
    # (the seed lost this minus sign); then (1 - c^2)(1 - (k2 - c)^2) - (k1 - c (k2 - c))^2 = 0.
    L, c = sympy.symbols("L c")
    k1 = (L**2 - L1**2) / (2 * A1 * A2) - 1
    k2 = -(A1 + A2) * (L**2 - L1**2) / (2 * L * A1 * A2)
    eq2 = (1 - c**2) * (1 - (k2 - c)**2) - (k1 - c * (k2 - c))**2
    num = sympy.numer(sympy.together(eq2))
    Rs = value.ring
    ref = Rs.from_cs(sympy.expand(num.subs(c, sympy.Symbol("c_phi_a"))))
    # equal up to a nonzero rational constant
    q = _constant_ratio(value, ref, ["phi_a", "L"], random.Random(1))
    assert value == ref * q


def test_eq3_factorization_from_resultant():
    R = TrigRing(["phi_a", "phi_b"], ["L"])
    value = resultant(loop_equation(R, A1, "phi_a", "phi_b"), loop_equation(R, A2, "phi_a", "phi_b"), "phi_b")
    fz = factor(value)
    texts = [str(f) for f, _ in fz.factors]
    assert "L - 25" in texts and "L + 25" in texts
    Rs = value.ring
    f1 = Rs("L**4 + 240*L**3*cos(phi_a) + 6750*cos(2*phi_a)*L**2 + 7025*L**2 - 150000*L*cos(phi_a) - 9000000")
    assert any(f == f1 for f, _ in fz.factors)


def _constant_ratio(a, b, names, rng):
    ratio = None
    for _ in range(5):
        point = {n: rng.uniform(-3, 3) for n in names}
        x, y = float(a.evaluate(point)), float(b.evaluate(point))
        ratio = x / y if ratio is None else ratio
        assert abs(x / y - ratio) < 1e-9 * abs(ratio)
    return Fraction(ratio).limit_denominator(10**12)


def test_angle_resultant_sees_theta_pi():
    R = TrigRing(["x", "y"])
    # common zeros: sin x = 0 and cos x = cos y, so x in {0, pi} and cos y = +-1;
    # x = pi is where the half-tangent chart of x is infinite
    r = resultant(R("cos(x) - cos(y)"), R("sin(x)"), "x")
    ref = r.ring("cos(y)**2 - 1")
    k = _constant_ratio(r, ref, ["y"], random.Random(2))
    assert r == ref * k
