"""TrigRing and TrigPoly: construction, identity, immutability, arithmetic, evaluation.

References are independent of trigfactor where possible: trigonometric identities
are checked exactly against the textbook formula, numeric values against numpy's
own ``cos``/``sin`` and sympy's ``lambdify`` of the input expression.
"""

import copy
import math
import pickle
from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import fourier_polys, rings, trig_exprs
from trigfactor import (IncompatibleRingError, TrigFactorError, TrigParseError, TrigPoly, TrigRing,
                        factor, gcd)


# ------------------------------------------------------------------------ rings

def test_rings_are_interned_and_immutable():
    R = TrigRing(["phi", "psi"], ["L"])
    assert R is TrigRing(("phi", "psi"), ("L",))
    assert R is TrigRing(["phi", "psi"], variables=["L"], denominators=(1, 1))
    assert R is not TrigRing(["psi", "phi"], ["L"])
    assert R is not TrigRing(["phi", "psi"])
    assert R is not TrigRing(["phi", "psi"], ["L"], denominators={"phi": 2})
    assert R == TrigRing(["phi", "psi"], ["L"]) and hash(R) == hash(TrigRing(["phi", "psi"], ["L"]))
    assert R.angles == ("phi", "psi") and R.variables == ("L",)
    assert R.cs_names == ("c_phi", "s_phi", "c_psi", "s_psi")
    assert R.generator_names == ("s_phi", "c_phi", "s_psi", "c_psi", "L")
    assert R.nangles == 2 and R.denominators == (1, 1)
    assert repr(R) == "TrigRing(['phi', 'psi'], variables=['L'])"
    with pytest.raises(AttributeError):
        R.angles = ("x",)
    assert pickle.loads(pickle.dumps(R)) is R
    assert copy.deepcopy(R) is R or copy.deepcopy(R) == R


def test_ring_from_a_single_string_and_variables_only():
    assert TrigRing("x").angles == ("x",)
    V = TrigRing([], ["x", "y"])
    p = V("x**2 - y")
    assert p.degree("x") == 2 and V.nangles == 0
    assert str(p) == "x**2 - y"


@pytest.mark.parametrize("args, kwargs, piece", [
    ((["phi", "phi"],), {}, "repeated"),
    ((["phi"], ["phi"]), {}, "repeated"),
    (([],), {}, "at least one"),
    ((["2x"],), {}, "identifier"),
    ((["cos"],), {}, "clashes"),
    ((["pi"],), {}, "clashes"),
    ((["phi"],), {"denominators": {"psi": 2}}, "unknown angles"),
    ((["phi"],), {"denominators": (0,)}, "positive integers"),
    ((["phi"],), {"denominators": (1, 2)}, "2 denominators for 1 angles"),
    ((["phi"],), {"cs_names": {"phi": ("c", "c")}}, "clash"),
    ((["phi", "psi"],), {"cs_names": {"phi": ("c_psi", "s")}}, "clash"),
])
def test_bad_rings(args, kwargs, piece):
    with pytest.raises(TrigParseError, match=piece) as info:
        TrigRing(*args, **kwargs)
    assert isinstance(info.value, TrigFactorError) and isinstance(info.value, ValueError)


def test_custom_generator_names_and_derived_rings():
    R = TrigRing(["phi_a"], cs_names={"phi_a": ("ca", "sa")})
    assert R.cs_names == ("ca", "sa")
    assert str(R("cos(phi_a)**2").to_cs()) == "ca**2"
    H = R.half_angle_ring()
    assert H.denominators == (2,) and H.cs_names == ("c_phi_a_d2", "s_phi_a_d2")
    assert H is R.with_denominators({"phi_a": 2}) and H.unit_ring() is TrigRing(["phi_a"])
    assert H.half_angle_ring().denominators == (4,)


# ------------------------------------------------------------------------ elements

def test_elements_are_immutable_and_hashable():
    R = TrigRing(["x", "y"], ["L"])
    p = R("L*cos(x) + sin(x - y)")
    with pytest.raises(TypeError):
        TrigPoly()
    with pytest.raises(AttributeError):
        p.foo = 1
    with pytest.raises(AttributeError):
        p.ring = TrigRing(["x"])
    copy_of_form = p.poly
    copy_of_form += 1                 # the flint polynomial handed out is a copy
    assert p == R("L*cos(x) + sin(x - y)")
    h = hash(p)
    _ = p * p + p, p.to_cs(), str(p), p.fourier(), p.to_half_tangent()
    assert hash(p) == h
    q = R("sin(x)*cos(y) - cos(x)*sin(y) + cos(x)*L")
    assert p == q and hash(p) == hash(q) and len({p, q, p + 0}) == 1
    assert {p: 1}[q] == 1
    # constants hash like the numbers they equal
    assert R(3) == 3 and hash(R(3)) == hash(3) and hash(R("1/2")) == hash(Fraction(1, 2))
    assert pickle.loads(pickle.dumps(p)) == p
    assert copy.deepcopy(p) == p


def test_equality_is_exact_and_never_mixes_rings():
    R, S = TrigRing(["x"]), TrigRing(["x", "y"])
    H = R.half_angle_ring()
    assert R("cos(x)") != S("cos(x)")          # same text, different rings: not equal
    assert R("cos(x)") != H("cos(x)")
    assert R("cos(x)") != 0.5 and R(1) != 1.0  # floats are never equal to exact elements
    assert R("1/3") == Fraction(1, 3) == R(sympy.Rational(1, 3))
    assert (R("cos(x)") == "cos(x)") is False


@pytest.mark.parametrize("op", [
    lambda p, q: p + q, lambda p, q: p - q, lambda p, q: p * q,
    lambda p, q: q + p, lambda p, q: q * p,
])
def test_rings_never_mix_in_arithmetic(op):
    R, S = TrigRing(["x"]), TrigRing(["y"])
    with pytest.raises(IncompatibleRingError) as info:
        op(R("cos(x)"), S("cos(y)"))
    assert isinstance(info.value, TrigFactorError) and isinstance(info.value, ValueError)


def test_rings_never_mix_elsewhere():
    R, S = TrigRing(["x"], ["L"]), TrigRing(["x"])
    p, q = R("cos(x)"), S("cos(x)")
    for call in (lambda: R.parse(q), lambda: R.from_cs(q), lambda: gcd(p, q),
                 lambda: p.subs(L=q), lambda: R.from_flint(q.poly)):
        with pytest.raises(IncompatibleRingError):
            call()
    with pytest.raises(TrigFactorError):
        factor("cos(x)")


def test_arithmetic_with_exact_scalars():
    R = TrigRing(["x"])
    c = R("cos(x)")
    assert c + 1 == 1 + c == R("cos(x) + 1")
    assert c - Fraction(1, 2) == R("cos(x) - 1/2") and 1 - c == R("1 - cos(x)")
    assert c * sympy.Rational(2, 3) == R("2*cos(x)/3") == sympy.Rational(2, 3) * c
    assert c / 3 == R("cos(x)/3") and c / Fraction(1, 3) == 3 * c and c / R(2) == R("cos(x)/2")
    assert -c == R("-cos(x)") and +c is c
    assert c ** 0 == 1 and c ** sympy.Integer(2) == R("cos(x)**2")
    for bad in (lambda: c + 0.5, lambda: c * 2.0, lambda: c / 0.5):
        with pytest.raises(TrigParseError, match="floating-point"):
            bad()
    with pytest.raises(ZeroDivisionError):
        c / 0
    with pytest.raises(TrigParseError, match="non-constant"):
        c / c
    for e in (-1, Fraction(1, 2), 0.5, sympy.Rational(1, 2)):
        with pytest.raises(TrigParseError, match="non-negative integer"):
            c ** e
    for other in ("x", object(), [1]):
        with pytest.raises(TypeError):
            c + other


def test_degrees_and_predicates():
    R = TrigRing(["x", "y"], ["L"])
    p = R("L**3*cos(2*x - y) + sin(y)**4")
    assert p.degree("x") == 2 and p.degree("y") == 4 and p.degree("L") == 3
    assert p.degrees() == (2, 4)
    assert p.free_names() == ("x", "y", "L")
    assert R.zero().is_zero and R.zero().degree("x") == -1 and R.zero().degrees() == (-1, -1)
    assert not R.zero() and bool(p)
    assert R("cos(x)**2 + sin(x)**2").is_constant
    assert R("7/2").constant_value() == Fraction(7, 2)
    with pytest.raises(TrigParseError, match="not a constant"):
        p.constant_value()
    with pytest.raises(TrigParseError, match="unknown"):
        p.degree("z")
    assert R("cos(x)*L").subs(L=2) == R("2*cos(x)")
    assert R("L**2").subs(L=R("cos(x)")) == R("cos(x)**2")
    with pytest.raises(TrigParseError, match="angle"):
        p.subs(x=1)
    with pytest.raises(TrigParseError, match="floating-point"):
        p.subs(L=0.5)


# ------------------------------------------------------------------------ identities

def test_pythagoras_and_addition_theorems():
    R = TrigRing(["a", "b"])
    assert (R("cos(a)**2 + sin(a)**2 - 1")).is_zero
    assert R("cos(a)")**2 + R("sin(a)")**2 - 1 == 0
    assert R("cos(a + b)") == R("cos(a)*cos(b) - sin(a)*sin(b)")
    assert R("sin(a + b)") == R("sin(a)*cos(b) + cos(a)*sin(b)")
    assert R("cos(a - b)") == R("cos(a)")*R("cos(b)") + R("sin(a)")*R("sin(b)")
    assert R("cos(3*a)") == 4 * R("cos(a)")**3 - 3 * R("cos(a)")
    assert R("sin(3*a)") == 3 * R("sin(a)") - 4 * R("sin(a)")**3
    assert R("sin(2*a)") == 2 * R("sin(a)") * R("cos(a)")
    assert R("cos(a)**2") == R("(1 + cos(2*a))/2")
    assert R("cos(a + pi/2)") == -R("sin(a)") and R("sin(a - pi)") == -R("sin(a)")
    assert str(R("cos(a)**2")) == "cos(2*a)/2 + 1/2"


def test_half_angle_rings_through_denominators():
    R = TrigRing(["x", "y"])
    H = TrigRing(["x", "y"], denominators={"x": 2, "y": 2})
    assert H is R.half_angle_ring()
    assert H("cos(x/2)**2") == H("(1 + cos(x))/2")
    assert H("sin(x/2)*cos(x/2)") == H("sin(x)/2")
    assert H("sin(x/2 - y/2)*sin(x/2 + y/2)") == H("(cos(y) - cos(x))/2")
    assert H("cos(x)") == 2 * H("cos(x/2)")**2 - 1
    # generators of H stand for the half angles
    assert H.cos("x") == H("cos(x/2)") and H.sin("y") == H("sin(y/2)")
    assert str(H.sin("x")) == "sin(x/2)"
    T = TrigRing(["x"], denominators={"x": 3})
    assert T("cos(x)") == 4 * T("cos(x/3)")**3 - 3 * T("cos(x/3)")


@settings(max_examples=40)
@given(st.data())
def test_cos_of_multiple_angle_is_chebyshev(data):
    R = TrigRing(["x"])
    n = data.draw(st.integers(0, 12))
    # T_n(c) by the three-term recurrence, independent of trigfactor's own tables
    t0, t1 = sympy.Integer(1), sympy.Symbol("c_x")
    for _ in range(n):
        t0, t1 = t1, sympy.expand(2 * sympy.Symbol("c_x") * t1 - t0)
    assert R(f"cos({n}*x)") == R.from_cs(t0)


@settings(max_examples=30)
@given(st.data())
def test_ring_axioms_on_random_elements(data):
    R = data.draw(rings(1, 3))
    p, q, r = (data.draw(fourier_polys(R, max_terms=3)) for _ in range(3))
    assert (p + q) * r == p * r + q * r
    assert (p * q) * r == p * (q * r) and p * q == q * p
    assert p - p == 0 and p + R.zero() == p and p * R.one() == p
    assert (p + q) ** 2 == p * p + 2 * p * q + q * q
    if not p.is_zero and not q.is_zero:
        assert (p * q).degrees() == tuple(a + b for a, b in zip(p.degrees(), q.degrees()))


# ------------------------------------------------------------------------ evaluation

@settings(max_examples=40)
@given(st.data())
def test_evaluate_matches_sympy_lambdify(data):
    R = data.draw(rings(1, 4, denominators=True))
    expr = data.draw(trig_exprs(R))
    p = R.parse(expr)
    names = R.angles + R.variables
    rng = np.random.default_rng(data.draw(st.integers(0, 2**32 - 1)))
    values = {n: rng.uniform(-3, 3, size=5) for n in names}
    reference = sympy.lambdify([sympy.Symbol(n) for n in names], expr, "numpy")(
        *[values[n] for n in names])
    got = p.evaluate(values)
    assert got.shape == (5,)
    np.testing.assert_allclose(got, np.broadcast_to(reference, (5,)), rtol=1e-9, atol=1e-9)
    # scalar evaluation agrees with sympy's own evalf at one point (50 digits)
    point = {sympy.Symbol(n): sympy.Rational(int(values[n][0] * 1000), 1000) for n in names}
    exact = sympy.N(expr.subs(point), 30)
    approx = p.evaluate({n: float(point[sympy.Symbol(n)]) for n in names})
    assert abs(float(approx) - float(exact)) <= 1e-9 * max(1.0, abs(float(exact)))


def test_evaluate_vectorised_and_broadcasting():
    R = TrigRing(["phi", "psi"], ["L"])
    p = R("L*cos(phi - psi) + sin(2*phi)")
    phi = np.linspace(0, 2 * np.pi, 7)
    psi = np.linspace(-1, 1, 3)[:, None]
    got = p.evaluate(phi=phi, psi=psi, L=2.5)
    assert got.shape == (3, 7)
    np.testing.assert_allclose(got, 2.5 * np.cos(phi - psi) + np.sin(2 * phi), atol=1e-12)
    value = p.evaluate(phi=0.3, psi=0.1, L=1)
    assert isinstance(value, float) and math.isclose(value, math.cos(0.2) + math.sin(0.6))
    assert R("cos(phi)").evaluate(phi=0.0, psi=1.0) == 1.0       # extra ring names are fine
    assert float(R(5).evaluate()) == 5.0
    with pytest.raises(TrigParseError, match="no value"):
        p.evaluate(phi=1.0)
    with pytest.raises(TrigParseError, match="unknown"):
        p.evaluate(phi=1, psi=1, L=1, q=2)
    H = R.half_angle_ring()
    np.testing.assert_allclose(H("sin(phi/2)").evaluate(phi=phi), np.sin(phi / 2), atol=1e-12)


def test_latex_repr():
    R = TrigRing(["phi"], ["L"])
    p = R("L*cos(phi)**2")
    text = p._repr_latex_()
    assert text.startswith("$") and text.endswith("$")
    assert text[1:-1] == sympy.latex(p.to_sympy())
    assert "\\cos" in text and "2 \\phi" in text
    assert factor(R("1 - cos(phi)"))._repr_latex_().startswith("$")
    assert repr(p) == "TrigPoly('L*cos(2*phi)/2 + L/2', ring=TrigRing(['phi'], variables=['L']))"
