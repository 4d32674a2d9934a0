"""Exact factorization (issue 3): the paper's cases, properties, and Singular as a reference.

Independent references used here:

* Eq. (2) of the paper is derived again from the loop equations, both by
  eliminating ``phi_b`` with resultants (python-flint's ``resultant``) and by the
  linear solve of Appendix A, before trigfactor factors it;
* numerical evaluation (numpy, and sympy's ``lambdify`` of the printed factors);
* Singular's ``factorize`` of the half-tangent numerator, live when Singular is
  installed and from the committed ``tests/data/reference_factor.json``;
* the half-tangent numerator recomputed with sympy's substitution and ``cancel``.
"""

import dataclasses
import itertools
import json
import math
from collections import Counter
from fractions import Fraction
from pathlib import Path

import flint
import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import fourier_polys, parity_polys
from trigfactor import (Factorization, IncompatibleRingError, TrigFactorError, TrigRing,
                        VerificationError, factor, gcd, sqf_list)
from trigfactor.factoring.factorization import _factor_key, normalize
from trigfactor.core.half_tangent import numerator
from trigfactor.core.multiple_angle import coarsen, refine

DATA = Path(__file__).resolve().parents[1] / "data" / "reference_factor.json"

APPENDIX_B_G = ("72900*cos(phi_a)**4 - 5940*cos(phi_a)**3*cos(psi_a) - 215280*cos(phi_a)**2*cos(psi_a)**2"
                " - 5940*cos(phi_a)*cos(psi_a)**3 + 72900*cos(psi_a)**4 + 63661*cos(phi_a)**2"
                " + 12122*cos(phi_a)*cos(psi_a) + 63661*cos(psi_a)**2 - 57600")


def _factors(F):
    """``{str(factor): multiplicity}`` of a Factorization."""
    return {str(f): m for f, m in F.factors}


def _check_normalised(F):
    """Every factor has integer multiple-angle coefficients, content 1, positive leading term."""
    for f, _ in F.factors:
        terms = f.fourier()
        coeffs = [c for coef in terms.values() for c in coef.coeffs()]
        assert all(c.q == 1 for c in coeffs)
        assert math.gcd(*[int(c.p) for c in coeffs]) == 1
        assert next(iter(terms.values())).leading_coefficient() > 0
        assert normalize(f) == (1, f)
    keys = [_factor_key(f) for f, _ in F.factors]
    assert keys == sorted(keys)


def _value(F, point):
    """Numeric value of a factorization from its printed factors, read by sympy (not trigfactor)."""
    symbols = {n: sympy.Symbol(n) for n in point}
    total = float(F.constant)
    for f, m in F.factors:
        expr = sympy.parse_expr(str(f), local_dict=symbols)
        total *= float(expr.subs({symbols[n]: v for n, v in point.items()})) ** m
    return total


# ------------------------------------------------------------------------ issue 3 examples

def test_issue_examples():
    R = TrigRing(["phi", "psi"])
    F = factor(R("cos(phi) - cos(psi)"))
    assert str(F) == "-2*sin(phi/2 - psi/2)*sin(phi/2 + psi/2)"
    assert F.constant == -2 and _factors(F) == {"sin(phi/2 - psi/2)": 1, "sin(phi/2 + psi/2)": 1}
    assert all(f.ring is R.half_angle_ring() for f, _ in F.factors)
    assert str(factor(R("1 - cos(phi)"))) == "2*sin(phi/2)**2"
    assert str(factor(R("sin(phi)"))) == "2*sin(phi/2)*cos(phi/2)"
    assert str(factor(R("1 + cos(phi)"))) == "2*cos(phi/2)**2"
    for text in ["cos(phi) - cos(psi)", "1 - cos(phi)", "sin(phi)", "1 + cos(phi)"]:
        p = R(text)
        F = factor(p)
        assert F.expand() == p and F.check(p)
        _check_normalised(F)


def test_factors_vanishing_at_pi():
    R = TrigRing(["phi", "psi"], ["L"])
    # one angle, a drop of the numerator degree in t_phi
    F = factor(R("(1 + cos(phi))*(L + cos(psi))"))
    assert _factors(F) == {"cos(phi/2)": 2, "L + cos(psi)": 1} and F.constant == 2
    # both angles at once
    F = factor(R("(1 + cos(phi))*(1 + cos(psi))"))
    assert _factors(F) == {"cos(phi/2)": 2, "cos(psi/2)": 2} and F.constant == 4
    # a factor through pi that mixes the angles: 1 + cos(phi + psi) = 2 cos(phi/2 + psi/2)^2
    F = factor(R("1 + cos(phi + psi)"))
    assert _factors(F) == {"cos(phi/2 + psi/2)": 2} and F.constant == 2
    # vanishing at phi = pi to third order, times a factor that does not
    p = R("sin(phi)**3*(cos(phi) - cos(psi))")
    F = factor(p)
    assert _factors(F) == {"sin(phi/2)": 3, "cos(phi/2)": 3, "sin(phi/2 - psi/2)": 1,
                           "sin(phi/2 + psi/2)": 1} and F.constant == -16
    assert F.check(p)
    # L*sin(phi) + sin(phi)*cos(psi): the variable factor and both half-angle factors
    F = factor(R("L*sin(phi) + sin(phi)*cos(psi)"))
    assert _factors(F) == {"sin(phi/2)": 1, "cos(phi/2)": 1, "L + cos(psi)": 1}


def test_trivial_inputs():
    R = TrigRing(["x"], ["L"])
    F = factor(R.zero())
    assert F.constant == 0 and F.factors == () and F.expand() == 0 and str(F) == "0"
    F = factor(R("-7/3"))
    assert F.constant == sympy.Rational(-7, 3) and F.factors == () and F.expand() == R("-7/3")
    F = factor(R("2*L**2"))
    assert _factors(F) == {"L": 2} and F.constant == 2
    F = factor(R("cos(x)"))
    assert _factors(F) == {"-sin(x/2) + cos(x/2)": 1, "sin(x/2) + cos(x/2)": 1}
    assert str(factor(R("cos(x)"), half_angles=False)) == "cos(x)"
    with pytest.raises(TrigFactorError, match="expects a TrigPoly"):
        factor("cos(x)")


def test_result_shape_and_text():
    R = TrigRing(["phi_a", "psi_a"])
    F = factor(R("cos(phi_a) - cos(psi_a)"))
    constant, factors = F
    assert constant == -2 and isinstance(constant, sympy.Rational) and len(factors) == 2
    assert isinstance(F, Factorization) and F.ring is R
    assert repr(F) == "Factorization('-2*sin(phi_a/2 - psi_a/2)*sin(phi_a/2 + psi_a/2)')"
    assert F.to_json() == {"constant": "-2", "factors": [
        {"expr": "sin(phi_a/2 - psi_a/2)", "multiplicity": 1, "half_angle": True},
        {"expr": "sin(phi_a/2 + psi_a/2)", "multiplicity": 1, "half_angle": True}]}
    json.dumps(F.to_json())
    for f, _ in F.factors:                      # each expr is sympy-parsable multiple-angle text
        names = {n: sympy.Symbol(n) for n in R.angles}
        assert f.ring.parse(sympy.parse_expr(str(f), local_dict=names)) == f
    assert sympy.simplify(F.to_sympy() - (sympy.cos(sympy.Symbol("phi_a"))
                                         - sympy.cos(sympy.Symbol("psi_a")))) == 0
    assert F._repr_latex_().startswith("$") and "\\sin" in F._repr_latex_()


def test_factors_of_parameters_and_variables():
    R = TrigRing(["x"], ["a", "b"])
    p = R("(a**2 - b**2)*(a*cos(x) + b)**2")
    F = factor(p)
    assert _factors(F) == {"a - b": 1, "a + b": 1, "a*cos(x) + b": 2}
    assert F.check(p)
    _check_normalised(F)
    # normalisation with variables: flint's leading monomial of the leading coefficient is positive
    F = factor(R("-2*a*cos(x) + 4*b"))
    assert F.constant == -2 and _factors(F) == {"a*cos(x) - 2*b": 1}


# ------------------------------------------------------------------------ the paper: Eq. (2) -> (3)

def _loop_equation(ctx, a, L1):
    """2a * (a cos(pa + pb) + L (cos pb + cos pa) + (L^2 - L1^2)/(2a) + a), in (sb, cb, sa, ca, L, ...)."""
    g = dict(zip(ctx.names(), ctx.gens()))
    sb, cb, sa, ca, L = g["sb"], g["cb"], g["sa"], g["ca"], g["L"]
    return 2 * a * a * (ca * cb - sa * sb) + 2 * a * L * (cb + ca) + (L * L - L1 * L1) + 2 * a * a


def _eliminate_phi_b(params):
    """Resultant elimination of (cb, sb) from the two loop equations and cb^2 + sb^2 = 1."""
    names = ("sb", "cb", "sa", "ca", "L") + tuple(n for n in ("a1", "a2", "L1") if params[n] is None)
    ctx = flint.fmpq_mpoly_ctx.get(names, "lex")
    g = dict(zip(names, ctx.gens()))
    a1, a2, L1 = (params[n] if params[n] is not None else g[n] for n in ("a1", "a2", "L1"))
    E1, E2 = _loop_equation(ctx, a1, L1), _loop_equation(ctx, a2, L1)
    circle = g["sb"] ** 2 + g["cb"] ** 2 - 1
    r1 = E1.resultant(E2, "sb")            # linear in cb
    r2 = E1.resultant(circle, "sb")        # quadratic in cb
    return r1.resultant(r2, "cb"), names


def _to_ring(poly, names, ring):
    """A flint polynomial in (sb, cb, sa, ca, L, ...) as an element of ``ring`` (sb, cb absent)."""
    g = dict(zip(ring.generator_names, ring.ctx.gens()))
    zero = ring.ctx.constant(0)
    subs = [zero, zero] + [g[n] for n in names[2:]]
    return ring.from_flint(poly.compose(*subs, ctx=ring.ctx))


def _eq2(ring, a1, a2, L1):
    """(2 L a1 a2)^2 times the left side of Eq. (2), with k1, k2 from the linear solve of Appendix A."""
    C = ring.cos("phi_a")
    L = ring.var("L")
    D = 2 * L * a1 * a2
    K1 = L * (L ** 2 - L1 ** 2 - 2 * a1 * a2)          # D * k1, k1 = (L^2 - L1^2)/(2 a1 a2) - 1
    K2 = -(a1 + a2) * (L ** 2 - L1 ** 2)                # D * k2, k2 = -(a1 + a2)(L^2 - L1^2)/(2 L a1 a2)
    return (1 - C ** 2) * (D ** 2 - (K2 - D * C) ** 2) - (K1 - C * (K2 - D * C)) ** 2


def test_k1_k2_solve_the_loop_equations():
    """X = cos(pa + pb) = k1 and Y = cos(pb) + cos(pa) = k2 solve both loop equations exactly."""
    a1, a2, L, L1 = sympy.symbols("a1 a2 L L1", positive=True)
    k1 = (L ** 2 - L1 ** 2) / (2 * a1 * a2) - 1
    k2 = -(a1 + a2) * (L ** 2 - L1 ** 2) / (2 * L * a1 * a2)
    for a in (a1, a2):
        assert sympy.simplify(a * k1 + L * k2 + (L ** 2 - L1 ** 2) / (2 * a) + a) == 0


def test_eq2_to_eq3_numeric_parameters():
    R = TrigRing(["phi_a"], ["L"], cs_names={"phi_a": ("ca", "sa")})
    res, names = _eliminate_phi_b({"a1": 45, "a2": 75, "L1": 25})
    res = _to_ring(res, names, R)
    lhs = _eq2(R, R(45), R(75), R(25))
    F = factor(lhs)
    f1 = R("L**4 + 240*L**3*cos(phi_a) + 6750*cos(2*phi_a)*L**2 + 7025*L**2"
           " - 150000*L*cos(phi_a) - 9000000")
    assert _factors(F) == {"L - 25": 1, "L + 25": 1, str(f1): 1}
    assert [f for f, _ in F.factors if f.degree("phi_a") > 0] == [f1]
    assert F.check(lhs) and F.constant == -1
    # the resultant is Eq. (2) times the extraneous sin(phi_a)^2 that eliminating sb brings
    Fr = factor(res)
    assert _factors(Fr) == {"L - 25": 1, "L + 25": 1, str(f1): 1, "sin(phi_a/2)": 2, "cos(phi_a/2)": 2}
    quotient = Fr.constant / F.constant
    assert res == lhs * R("sin(phi_a)**2") * quotient / 4
    # and f1 vanishes where the mechanism closes: L = 70, cos(phi_a) from f1 = 0 (numerical spot check)
    c = sympy.Symbol("c")
    for root in sympy.Poly(f1.subs(L=70).to_cs().subs(sympy.Symbol("ca"), c), c).nroots():
        if abs(sympy.im(root)) < 1e-12 and abs(root) <= 1:
            phi = math.acos(float(sympy.re(root)))
            assert abs(float(lhs.evaluate(phi_a=phi, L=70))) < 1e-3 * 70 ** 8


def test_eq2_factors_with_symbolic_link_lengths():
    R = TrigRing(["phi_a"], ["L", "a1", "a2", "L1"], cs_names={"phi_a": ("ca", "sa")})
    a1, a2, L1 = R.var("a1"), R.var("a2"), R.var("L1")
    lhs = _eq2(R, a1, a2, L1)
    F = factor(lhs)
    assert F.check(lhs)
    facs = _factors(F)
    assert facs.pop("L - L1") == 1 and facs.pop("L + L1") == 1
    (rest, m), = facs.items()
    f = R(rest)
    assert m == 1 and f.degree("phi_a") == 2 and f.degree("L") == 4
    # specialised, the symbolic factor is Eq. (3)'s f1 (up to the constant)
    f1 = R("L**4 + 240*L**3*cos(phi_a) + 6750*cos(2*phi_a)*L**2 + 7025*L**2"
           " - 150000*L*cos(phi_a) - 9000000")
    special = f.subs(a1=45, a2=75, L1=25)
    assert normalize(special)[1] == f1
    # and it agrees with the resultant elimination done symbolically, whose extra factors
    # sin(phi_a)^2 (a1 - a2)^2 (times powers of a1, a2) come from eliminating sb
    res, names = _eliminate_phi_b({"a1": None, "a2": None, "L1": None})
    extra = {"sin(phi_a/2)", "cos(phi_a/2)", "a1 - a2", "a1", "a2"}
    facs = _factors(factor(_to_ring(res, names, R)))
    assert {k: v for k, v in facs.items() if k not in extra} == _factors(F)
    assert facs["a1 - a2"] == 2 and facs["sin(phi_a/2)"] == facs["cos(phi_a/2)"] == 2


# ------------------------------------------------------------------------ the paper: Appendix B

def test_appendix_b_two_factors():
    R = TrigRing(["phi_a", "psi_a"])
    g = R(APPENDIX_B_G)
    F = factor(g)
    assert len(F.factors) == 2 and all(m == 1 and f.ring is R for f, m in F.factors)
    _check_normalised(F)
    # Eqs. (12), (13) of the paper with their minus signs restored
    g1 = R("-281 + 135*cos(2*phi_a) - 306*cos(phi_a - psi_a) + 295*cos(phi_a + psi_a) + 135*cos(2*psi_a)")
    g2 = R("-281 + 135*cos(2*phi_a) + 295*cos(phi_a - psi_a) - 306*cos(phi_a + psi_a) + 135*cos(2*psi_a)")
    assert [f for f, _ in F.factors] == [g1, g2]
    assert F.constant == 1 and g == g1 * g2          # the paper's g / (g1 g2) = 1
    # independently: evaluate g (numpy, from the paper's text) and the printed factors (sympy)
    rng = np.random.default_rng(8)
    for _ in range(20):
        a, b = rng.uniform(-np.pi, np.pi, 2)
        ca, cb = np.cos(a), np.cos(b)
        want = (72900 * ca**4 - 5940 * ca**3 * cb - 215280 * ca**2 * cb**2 - 5940 * ca * cb**3
                + 72900 * cb**4 + 63661 * ca**2 + 12122 * ca * cb + 63661 * cb**2 - 57600)
        got = _value(F, {"phi_a": a, "psi_a": b})
        assert abs(got - want) <= 1e-9 * max(1.0, abs(want))
    assert F.to_json()["constant"] == "1"
    # in the variables c = cos: g1*g2 is the polynomial f of Appendix B (sympy, exactly)
    ca, cb = sympy.symbols("c_phi_a c_psi_a")
    f = sympy.expand((g1 * g2).to_cs())
    assert sympy.expand(f - sympy.sympify(APPENDIX_B_G.replace("cos(phi_a)", "c_phi_a")
                                          .replace("cos(psi_a)", "c_psi_a"))) == 0


# ------------------------------------------------------------------------ half_angles=False

def test_full_angle_grouping_rule():
    R = TrigRing(["phi", "psi"])
    cases = {
        "cos(phi) - cos(psi)": {"cos(phi) - cos(psi)": 1},
        "1 - cos(phi)": {"cos(phi) - 1": 1},            # leading term positive: -(cos(phi) - 1)
        "sin(phi)": {"sin(phi)": 1},
        "1 - sin(phi)": {"sin(phi) - 1": 1},            # (cos(phi/2) - sin(phi/2))^2 only
        # cos^2 = (1 - sin)(1 + sin) = cos*cos: the grouping with fewest terms wins
        "cos(phi)**2": {"cos(phi)": 2},
        # half factors sin(phi/2)^4 cos(phi/2)^3 sin(phi/2 - psi/2) sin(phi/2 + psi/2):
        # sin(phi/2)^2 (one term fewer than sin(phi/2) cos(phi/2)? no: 1 - cos(phi) has two)
        "sin(phi)**3*(cos(phi) - cos(psi))": {"sin(phi)": 3, "cos(phi) - cos(psi)": 1},
        "sin(phi)*(1 - cos(phi))": {"sin(phi)": 1, "cos(phi) - 1": 1},
    }
    for text, want in cases.items():
        p = R(text)
        F = factor(p, half_angles=False)
        assert all(f.ring is R for f, _ in F.factors), text
        assert F.expand() == p and F.check(p)
        assert str(F) == str(factor(p, half_angles=False))          # deterministic
        assert _factors(F) == want, (text, str(F))


@settings(max_examples=25)
@given(st.data())
def test_full_angle_grouping_properties(data):
    R = TrigRing(["x", "y"])
    H = R.half_angle_ring()
    pieces = [data.draw(fourier_polys(R, max_terms=2, max_freq=1, nonzero=True))]
    for _ in range(data.draw(st.integers(1, 2))):
        parity = data.draw(st.sampled_from([(1, 0), (0, 1), (1, 1)]))
        h = data.draw(parity_polys(H, parity, max_terms=2, max_freq=1))
        pieces.append(coarsen(h * h, R))
    p = R.one()
    for q in pieces:
        p = p * q
    F = factor(p, half_angles=False)
    assert all(f.ring is R for f, _ in F.factors)
    assert F.check(p) and F.expand() == p
    _check_normalised(F)
    assert factor(p, half_angles=False) == F


# ------------------------------------------------------------------------ products factor back

def _merged(*pairs):
    """Sum of multiplicities of several Factorizations, each raised to a power: {str: mult}."""
    out = Counter()
    for F, k in pairs:
        for f, m in F.factors:
            out[str(f)] += m * k
    return dict(out)


@settings(max_examples=30)
@given(st.data())
def test_products_factor_back(data):
    n = data.draw(st.integers(2, 4))
    R = TrigRing(["phi", "psi", "theta", "chi"][:n], data.draw(st.sampled_from([(), ("L",)])))
    H = R.half_angle_ring()
    pieces = []                                   # (element of R, power)
    size = [1] * n                                # trig degrees of the product so far

    def fits(f, k):
        """Keep the numerator small (prod (2 d_k + 1) <= 2000) so that every example is fast."""
        degs = [s + k * x for s, x in zip(size, f.degrees())]
        return math.prod(2 * x + 1 for x in degs) <= 2000
    for _ in range(data.draw(st.integers(1, 3))):
        f = data.draw(fourier_polys(R, max_terms=3, max_freq=1, nonzero=True))
        k = data.draw(st.integers(1, 3))
        if f.is_constant or not fits(f, k):
            continue
        pieces.append((f, k))
        size = [s + k * x for s, x in zip(size, f.degrees())]
    # half-angle factors: pure-parity elements of the half-angle ring, squared or in pairs
    parity = tuple(data.draw(st.lists(st.integers(0, 1), min_size=n, max_size=n)))
    if any(parity):
        h1 = data.draw(parity_polys(H, parity, max_terms=2, max_freq=1))
        h2 = data.draw(parity_polys(H, parity, max_terms=2, max_freq=1))
        if data.draw(st.booleans()):
            pieces.append((coarsen(h1 * h1, R), 1))
        else:
            pieces.append((coarsen(h1 * h2, R), 1))
    pieces.append((coarsen(H("sin(phi/2 - psi/2)") ** 2, R), 1))
    p = R.one()
    for f, k in pieces:
        p = p * f ** k
    F = factor(p)
    assert F.check(p) and F.expand() == p
    _check_normalised(F)
    # the factorization of a product is the union of the factorizations of the pieces
    assert _factors(F) == _merged(*[(factor(f), k) for f, k in pieces])
    # irreducible pieces come back as they are, up to a constant
    for f, k in pieces:
        Ff = factor(f)
        if len(Ff.factors) == 1 and Ff.factors[0][1] == 1:
            assert _factors(F)[str(normalize(f)[1])] >= k
    assert _factors(F)["sin(phi/2 - psi/2)"] >= 2
    # numerically, the printed factorization (read by sympy) is the product
    rng = np.random.default_rng(data.draw(st.integers(0, 10**6)))
    point = {a: float(rng.uniform(-3, 3)) for a in R.angles + R.variables}
    want = float(p.evaluate(point))
    # tolerance on the scale of p's terms (sum of |coefficients| bounds |p|): cancellation
    scale = sum(abs(float(c)) for coef in p.fourier().values() for c in coef.coeffs())
    scale *= max(1.0, abs(point.get("L", 0.0))) ** max(p.degree("L") if R.variables else 0, 0)
    assert abs(_value(F, point) - want) <= 1e-9 * scale


@settings(max_examples=20)
@given(st.data())
def test_half_angle_factors_come_back(data):
    """An irreducible pure half-angle element h of the half ring: h*h' and h^2 factor through h."""
    R = TrigRing(["x", "y", "z"][:data.draw(st.integers(2, 3))])
    H = R.half_angle_ring()
    parity = tuple(data.draw(st.lists(st.integers(0, 1), min_size=R.nangles, max_size=R.nangles)))
    if not any(parity):
        parity = (1,) + parity[1:]
    h = data.draw(parity_polys(H, parity, max_terms=3, max_freq=1))
    g = data.draw(parity_polys(H, parity, max_terms=3, max_freq=1))
    square = coarsen(h * h, R)
    Fh = factor(square)
    if len(Fh.factors) == 1 and Fh.factors[0][1] == 2:           # h irreducible in R's sense
        q = normalize(h)[1]
        assert Fh.factors[0][0] == q and q.ring is H
        prod = coarsen(h * g, R)
        assert str(q) in _factors(factor(prod))
        G = gcd(square, prod)
        assert refine(G, H) == q or refine(G, H) == normalize(refine(coarsen(q * q, R), H))[1]


# ------------------------------------------------------------------------ Singular as a reference

def _sympy_numerator(p):
    """The half-tangent numerator, by sympy's own polynomial arithmetic, with its t symbols.

    Each term ``s^b c^a`` of the (c, s) form becomes ``(2t)^b (1 - t^2)^a (1 + t^2)^(d - a - b)``
    (``d`` the trig degree): sympy's sparse polynomials, no flint, no trigfactor conversion.
    """
    ring = p.ring
    ts = [sympy.Symbol(f"t_{a}") for a in ring.angles]
    gens = ts + [sympy.Symbol(v) for v in ring.variables]
    P, *tg = sympy.polys.rings.ring(gens, sympy.QQ)
    cs_syms = [sympy.Symbol(x) for pair in ring.cs_pairs for x in pair]       # c1, s1, c2, s2...
    cs = sympy.Poly(p.to_cs(), *cs_syms, *gens[ring.nangles:]) if not p.is_zero else None
    d = p.degrees()
    total = P.zero
    n = ring.nangles
    for monom, coef in (cs.terms() if cs is not None else []):
        term = P(coef)
        for k in range(n):
            a, b = monom[2 * k], monom[2 * k + 1]
            t = tg[k]
            term *= (2 * t) ** b * (1 - t ** 2) ** a * (1 + t ** 2) ** (d[k] - a - b)
        for j, e in enumerate(monom[2 * n:]):
            term *= tg[n + j] ** e
        total += term
    return total.as_expr(), ts


def _numerator_of_factor(f, ring):
    """sympy numerator (in the t of ``ring``) of a factor, squared first when it is a half-angle one."""
    g = f if f.ring is ring else coarsen(f * f, ring)
    N, _ = numerator(g)
    from trigfactor.core.cs_form import flint_to_sympy
    return flint_to_sympy(N, [f"t_{a}" for a in ring.angles] + list(ring.variables)), f.ring is not ring


def _compare_with_singular(p, const_text, sing_factors):
    """trigfactor's factors of p match Singular's factors of the numerator (exactly, up to sign)."""
    ring = p.ring
    gens = [sympy.Symbol(f"t_{a}") for a in ring.angles] + [sympy.Symbol(v) for v in ring.variables]
    local = {str(s): s for s in gens}
    sing = [(sympy.Poly(sympy.parse_expr(f, local_dict=local), *gens), m) for f, m in sing_factors]
    F = factor(p)
    used = Counter()
    pi = Counter()
    for f, m in F.factors:
        expr, squared = _numerator_of_factor(f, ring)
        P = sympy.Poly(expr, *gens)
        if P.is_ground:                       # cos(u_k/2): a degree drop, no Singular factor
            assert f.ring is not ring and len(f.fourier()) == 1
            pi[str(f)] += m
            continue
        matches = [i for i, (S, _) in enumerate(sing) if (P - (S ** 2 if squared else S) * (
            P.LC() / (S ** 2 if squared else S).LC())).is_zero]
        assert len(matches) == 1, (str(f), sing_factors)
        used[matches[0]] += m
    assert dict(used) == {i: m for i, (_, m) in enumerate(sing)}
    # the pi factors account exactly for the numerator's degree drops
    N, ts = _sympy_numerator(p)
    NP = sympy.Poly(N, *gens)
    for k, (a, t) in enumerate(zip(ring.angles, ts)):
        drop = 2 * p.degrees()[k] - NP.degree(t)
        assert pi.get(f"cos({a}/2)", 0) == drop
    return F


CROSS_CHECK_CASES = [
    (["phi", "psi"], [], "cos(phi) - cos(psi)"),
    (["phi", "psi"], [], "sin(phi)**3*(1 + cos(psi))**2"),
    (["phi_a", "psi_a"], [], APPENDIX_B_G),
    (["x", "y", "z"], [], "(cos(x) - cos(y))*(sin(y + z) - 2*cos(x))**2*(1 - cos(x - y + z))"),
    (["x", "y"], ["L"], "(L*cos(x) + sin(y))*(L**2 - 1)*sin(x/2 - y/2)**2"),
]


@pytest.mark.parametrize("angles, variables, text", CROSS_CHECK_CASES)
def test_cross_check_with_singular(singular, angles, variables, text):
    R = TrigRing(angles, variables)
    p = R(text)
    N, ts = _sympy_numerator(p)
    assert sympy.expand(p.to_half_tangent().numerator - N) == 0
    gens = [str(t) for t in ts] + list(variables)
    const, facs = singular.factorize(str(N), gens)
    _compare_with_singular(p, const, facs)


@settings(max_examples=10)
@given(st.data())
def test_random_products_cross_check_with_singular(singular, data):
    n = data.draw(st.integers(2, 3))
    R = TrigRing(["phi", "psi", "theta"][:n])
    H = R.half_angle_ring()
    p = R.one()
    for _ in range(data.draw(st.integers(1, 3 if n == 2 else 2))):     # keep Singular's input small
        p = p * data.draw(fourier_polys(R, max_terms=3, max_freq=1, nonzero=True)) ** data.draw(
            st.integers(1, 2 if n == 2 else 1))
    parity = tuple(data.draw(st.lists(st.integers(0, 1), min_size=n, max_size=n)))
    if any(parity):
        h = data.draw(parity_polys(H, parity, max_terms=2, max_freq=1))
        p = p * coarsen(h * h, R)
    if p.is_constant:
        return
    N, ts = _sympy_numerator(p)
    const, facs = singular.factorize(str(N), [str(t) for t in ts])
    _compare_with_singular(p, const, facs)


def test_committed_singular_reference():
    """The committed Singular answers (tests/data/reference_factor.json) agree with flint's factors."""
    data = json.loads(DATA.read_text())
    by_name = {case["name"]: case for case in data["cases"]}
    case = by_name["half_tangent_appendix_b"]
    R = TrigRing(["phi_a", "psi_a"])
    g = R(APPENDIX_B_G)
    N, d = numerator(g)
    from trigfactor.core.cs_form import flint_to_sympy
    assert sympy.expand(flint_to_sympy(N, ["ta", "tb"]) - sympy.sympify(case["poly"])) == 0
    F = factor(g)
    gens = sympy.symbols("ta tb")

    def primitive(expr):
        P = sympy.Poly(expr, *gens).primitive()[1]
        return P if P.LC() > 0 else -P
    ours = sorted(str(primitive(flint_to_sympy(numerator(f)[0], ["ta", "tb"]))) for f, _ in F.factors)
    assert ours == sorted(str(primitive(sympy.sympify(f))) for f, _ in case["factors"])
    # every committed case: flint's factorization over Q equals Singular's, factor by factor
    for case in data["cases"]:
        names = case["variables"]
        ctx = flint.fmpq_mpoly_ctx.get(tuple(names), "lex")

        def read(text):
            return ctx.from_dict({m: flint.fmpq(c.numerator, c.denominator)
                                  for m, c in _read_poly(text, names).items()})
        const, facs = read(case["poly"]).factor()
        ours = Counter({str(f): int(m) for f, m in facs})
        ref, sign = Counter(), 1
        for text, m in case["factors"]:
            f = read(text)
            if f.leading_coefficient() < 0:          # flint: positive leading coefficient
                f, sign = -f, sign * (-1) ** m
            ref[str(f)] += m
        assert ours == ref, case["name"]
        assert Fraction(str(const)) == sign * Fraction(case["constant"])


def _read_poly(text, names):
    """Exact term dict of a polynomial text (the backends' parser when present, else sympy)."""
    try:
        from trigfactor.backends import parse_poly
    except ImportError:
        parse_poly = None
    if parse_poly is not None:
        return parse_poly(text, names)
    syms = [sympy.Symbol(v) for v in names]
    P = sympy.Poly(sympy.parse_expr(text, local_dict=dict(zip(names, syms))), *syms)
    return {m: Fraction(int(sympy.Rational(c).p), int(sympy.Rational(c).q)) for m, c in P.terms()}


# ------------------------------------------------------------------------ gcd and sqf_list

def test_gcd_examples():
    R = TrigRing(["phi", "psi"], ["L"])
    assert str(gcd(R("cos(phi) - cos(psi)"), R("sin(phi) - sin(psi)"))) == "sin(phi/2 - psi/2)"
    assert gcd(R("sin(phi)"), R("1 - cos(phi)")) == R.half_angle_ring()("sin(phi/2)")
    assert gcd(R("sin(phi)"), R("1 + cos(phi)")) == R.half_angle_ring()("cos(phi/2)")
    assert gcd(R("sin(phi)**2"), R("1 - cos(phi)**2")) == R("cos(2*phi) - 1")  # -2 sin^2, normalised
    assert gcd(R("cos(phi)"), R("cos(psi)")) == 1
    assert gcd(R("L*cos(phi) - L"), R("L**2")) == R("L")
    assert gcd(R.zero(), R("-2*cos(phi)")) == R("cos(phi)")
    assert gcd(R("3 - 3*cos(phi)"), R.zero()) == R("cos(phi) - 1")
    assert gcd(R.zero(), R.zero()) == 0
    with pytest.raises(IncompatibleRingError):
        gcd(R("cos(phi)"), TrigRing(["phi"])("cos(phi)"))
    with pytest.raises(TrigFactorError, match="expects TrigPoly"):
        gcd(R("cos(phi)"), 3)


def _common_product(P, Q):
    """gcd by definition: the common factors of factor(P) and factor(Q), smaller multiplicities."""
    ring = P.ring
    H = ring.half_angle_ring()
    fp = {str(f): (f, m) for f, m in factor(P).factors}
    fq = {str(f): m for f, m in factor(Q).factors}
    acc = H.one()
    for key, (f, m) in fp.items():
        if key in fq:
            acc = acc * (f if f.ring is H else refine(f, H)) ** min(m, fq[key])
    return normalize(acc)[1]


@settings(max_examples=25)
@given(st.data())
def test_gcd_of_products(data):
    R = TrigRing(["x", "y"], data.draw(st.sampled_from([(), ("L",)])))
    H = R.half_angle_ring()
    a, b, c = (data.draw(fourier_polys(R, max_terms=2, max_freq=1, nonzero=True)) for _ in range(3))
    P, Q = a * b, a * c
    G = gcd(P, Q)
    assert (G if G.ring is H else refine(G, H)) == _common_product(P, Q)
    assert gcd(Q, P) == G and gcd(P, P) == normalize(P)[1]
    if not a.is_constant:
        assert not G.is_constant


def test_sqf_list():
    R = TrigRing(["x", "y"])
    p = R("(1 - cos(x))**2*cos(x)*(cos(x) - cos(y))**3")
    S = sqf_list(p)
    assert S.check(p) and S.expand() == p
    mults = [m for _, m in S.factors]
    assert mults == sorted(mults) and len(set(mults)) == len(mults)
    # each part is square-free and the parts are pairwise coprime
    for f, m in S.factors:
        assert all(k == 1 for _, k in factor(f).factors)
    for (f, _), (g, _) in itertools.combinations(S.factors, 2):
        ring = f.ring if f.ring is g.ring else R.half_angle_ring()
        f2 = f if f.ring is ring else refine(f, ring)
        g2 = g if g.ring is ring else refine(g, ring)
        assert gcd(f2, g2) == 1
    assert {m: str(f) for f, m in S.factors} == {1: "cos(x)", 3: "cos(x) - cos(y)", 4: "sin(x/2)"}
    assert str(sqf_list(R("(1 - cos(x))**2*cos(x)"))) == "4*cos(x)*sin(x/2)**4"
    assert sqf_list(R.zero()).constant == 0
    with pytest.raises(TrigFactorError):
        sqf_list(3)


@settings(max_examples=20)
@given(st.data())
def test_sqf_list_matches_factor(data):
    R = TrigRing(["x", "y"], ["L"])
    p = R.one()
    for _ in range(data.draw(st.integers(1, 3))):
        p = p * data.draw(fourier_polys(R, max_terms=2, max_freq=1, nonzero=True)) ** data.draw(
            st.integers(1, 3))
    S, F = sqf_list(p), factor(p)
    assert S.check(p)
    by_mult = Counter()
    for _, m in F.factors:
        by_mult[m] += 1
    assert sorted({m for _, m in S.factors}) == sorted(by_mult)


# ------------------------------------------------------------------------ fast paths agree with the general ones

def _same_factorization(F, G):
    """Equal constants, factors (in order, ring and multiple-angle terms included)."""
    assert F.constant == G.constant
    assert [(f.ring, f, m) for f, m in F.factors] == [(g.ring, g, m) for g, m in G.factors]
    assert [f.fourier() for f, _ in F.factors] == [g.fourier() for g, _ in G.factors]


def _general_paths(monkeypatch):
    """Force the composing conversions: no memoised images, no factor maps."""
    import trigfactor.core.half_tangent as ht
    import trigfactor.core.normal_factors as nf
    monkeypatch.setattr(ht, "_IMAGE_TERMS", 0)
    monkeypatch.setattr(nf, "_factor_map", lambda ring, e: None)


@pytest.fixture
def maps_at_once(monkeypatch):
    """Factor maps from the first factor on (normally built once degrees recur)."""
    import trigfactor.core.normal_factors as nf
    monkeypatch.setattr(nf, "_MAP_AFTER", 0)


@settings(max_examples=40)
@given(st.data())
def test_fast_paths_agree_with_composing_ones(data):
    """Memoised monomial images and factor maps (matrix products) give what the composes give."""
    n = data.draw(st.integers(1, 3))
    dens = tuple(data.draw(st.sampled_from((1, 1, 2))) for _ in range(n))
    R = TrigRing(["phi", "psi", "theta"][:n], data.draw(st.sampled_from([(), ("L",), ("L", "a")])),
                 denominators=dens)
    p = R.one()
    for _ in range(data.draw(st.integers(1, 3))):
        p = p * data.draw(fourier_polys(R, max_terms=3, max_freq=2, nonzero=True))
    import trigfactor.core.normal_factors as nf
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(nf, "_MAP_AFTER", 0)
        fast = [factor(p), factor(p, half_angles=False), sqf_list(p)]
    Nz_fast = numerator(p)
    with pytest.MonkeyPatch.context() as mp:
        _general_paths(mp)
        slow = [factor(p), factor(p, half_angles=False), sqf_list(p)]
        assert numerator(p) == Nz_fast
    for F, G in zip(fast, slow):
        assert F.check(p)
        _same_factorization(F, G)
    _check_normalised(fast[0])


def test_fast_paths_examples(maps_at_once, monkeypatch):
    R = TrigRing(["phi_a", "psi_a"])
    g = R(APPENDIX_B_G)
    F = factor(g)
    S = TrigRing(["x", "y"], ["L"])
    with_variables = S("(L**2 - 2)*(L*cos(x) + 3*sin(y) + L**2)*(cos(x - y) + L)**2*sin(x)")
    # coefficients beyond int64 take the exact Python loop instead of numpy's int64 product
    big = S("(cos(x) + 10**30*cos(y) - 3)*(10**25*L*sin(x) + cos(2*y) + L**3)")
    fast = [factor(g), factor(with_variables), factor(big), factor(big, half_angles=False)]
    _general_paths(monkeypatch)
    for F, G in zip(fast, [factor(g), factor(with_variables), factor(big), factor(big, half_angles=False)]):
        _same_factorization(F, G)
    assert [str(f) for f, _ in fast[2].factors] == ["cos(x) + 1000000000000000000000000000000*cos(y) - 3",
                                                     "L**3 + 10000000000000000000000000*L*sin(x) + cos(2*y)"]


def test_factor_maps_are_checked_when_built(maps_at_once, monkeypatch):
    """A map whose images disagree with the independent conversions is never used."""
    import trigfactor.core.normal_factors as nf
    real = nf.numerator_element_fourier

    def wrong(ring, N, e):
        element, terms = real(ring, N, e)
        return element + ring.one(), terms          # an image off by a constant
    monkeypatch.setattr(nf, "numerator_element_fourier", wrong)
    R = TrigRing(["phi", "psi"], ["_check_map_test"])
    with pytest.raises(VerificationError, match="factor map"):
        factor(R("(cos(phi) + 2)*(cos(psi) - 3*cos(phi))"))
    assert ("factor_map", (2, 0)) not in R._memo


def test_factor_maps_are_built_once_degrees_recur():
    """A single factorization converts by the composes; maps come once the degrees recur."""
    import trigfactor.core.normal_factors as nf
    R = TrigRing(["phi", "psi"], ["_recur_test"])
    p = R("(cos(phi) + 2*cos(psi))*(cos(psi) - 3*cos(phi) + 1)")
    F = factor(p)
    assert ("factor_map", (2, 2)) not in R._memo
    for _ in range(nf._MAP_AFTER):
        assert factor(p) == F
    assert R._memo[("factor_map", (2, 2))] is not None and factor(p) == F


# ------------------------------------------------------------------------ verification

def test_corrupted_factorizations_are_caught():
    R = TrigRing(["phi_a", "psi_a"])
    g = R(APPENDIX_B_G)
    F = factor(g)
    assert F.check(g)
    (f1, m1), (f2, m2) = F.factors
    corrupted = [
        dataclasses.replace(F, constant=F.constant * 2),
        dataclasses.replace(F, factors=((f1, m1),)),
        dataclasses.replace(F, factors=((f1, m1 + 1), (f2, m2))),
        dataclasses.replace(F, factors=((f1 + 1, m1), (f2, m2))),
        dataclasses.replace(F, factors=((f1, m1), (f1, m2))),
    ]
    for bad in corrupted:
        assert not bad.check(g)
        assert bad.expand() != g
    # with a half-angle factor, the check runs in the half-angle ring
    p = R("cos(phi_a) - cos(psi_a)")
    F = factor(p)
    (h1, k1), (h2, k2) = F.factors
    assert F.check(p)
    assert not dataclasses.replace(F, factors=((h1, 2), (h2, k2))).check(p)
    assert not dataclasses.replace(F, factors=((h1 * h1.ring("cos(phi_a)"), k1), (h2, k2))).check(p)
    assert not dataclasses.replace(F, constant=-F.constant).check(p)
    assert not F.check(R("cos(phi_a) + cos(psi_a)"))
    assert not F.check(TrigRing(["phi_a", "psi_a"], ["L"])("cos(phi_a) - cos(psi_a)"))
    # a large p beside its half-angle factors: checked by bringing their product down
    big = p * R("(3*cos(2*phi_a) - 5*sin(psi_a) + cos(phi_a + 2*psi_a) + 7)**3")
    assert len(big.poly.monoms()) > 32 * 2
    F = factor(big)
    assert F.check(big) and any(f.ring is R.half_angle_ring() for f, _ in F.factors)
    half = [i for i, (f, _) in enumerate(F.factors) if f.ring is not R]
    bad = list(F.factors)
    bad[half[0]] = (bad[half[0]][0] * bad[half[0]][0].ring("cos(phi_a/2)"), bad[half[0]][1])
    assert not dataclasses.replace(F, factors=tuple(bad)).check(big)
    assert not dataclasses.replace(F, constant=3 * F.constant).check(big)
    assert issubclass(VerificationError, TrigFactorError)
