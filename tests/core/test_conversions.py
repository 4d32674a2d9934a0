"""Conversions between the representations: multiple-angle, ``(c, s)`` and half-tangent forms.

Round trips run over random trig polynomials in 1-4 angles, with and without
ordinary variables and finer angle units.  Independent references: the
half-tangent numerator recomputed by sympy's own substitution
``c = (1 - t^2)/(1 + t^2)``, ``s = 2t/(1 + t^2)`` and ``cancel``; numeric values
from numpy; the shape of the multiple-angle form read off sympy's tree.
"""

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import fourier_polys, rings, trig_exprs
from trigfactor import TrigParseError, TrigRing
from trigfactor.core.half_tangent import numerator, numerator_fourier, numerator_to_full_angles, \
    numerator_to_half_angles, tangent_context
from trigfactor.core.multiple_angle import coarsen, fourier_terms, refine


def _draw_poly(data, **ring_kwargs):
    ring = data.draw(rings(**ring_kwargs))
    if data.draw(st.booleans()):
        return ring, ring.parse(data.draw(trig_exprs(ring)))
    return ring, data.draw(fourier_polys(ring))


# ------------------------------------------------------------------------ (c, s) form

@settings(max_examples=60)
@given(st.data())
def test_cs_round_trip(data):
    ring, p = _draw_poly(data, denominators=data.draw(st.booleans()))
    cs = p.to_cs()
    if len(p.poly.monoms()) < 150:      # sympy reads long expressions slowly
        assert ring.from_cs(cs) == p
        assert ring.from_cs(p.to_cs_text()) == p
    # normal form: degree at most one in every s_k
    for term in sympy.Add.make_args(cs):
        powers = term.as_powers_dict()
        for c, s in ring.cs_pairs:
            assert powers.get(sympy.Symbol(s), 0) <= 1


def test_cs_form_examples_and_errors():
    R = TrigRing(["a", "b"], ["L"])
    assert str(R("sin(a)**2").to_cs()) == "1 - c_a**2"
    assert str(R("L*sin(a + b)").to_cs(names={"a": ("x", "y")})) == "L*c_b*y + L*s_b*x"
    assert R.from_cs("s_a**3") == R("sin(a)**3")
    assert R.from_cs(sympy.Rational(1, 2)) == R("1/2")
    for bad, piece in [("c_a + q", "unknown symbols ['q']"), ("c_a**(1/2)", "not a polynomial"),
                       ("1/c_a", "not a polynomial"), ("0.5*c_a", "floating-point"),
                       ("", "empty input"), ("c_a +", "cannot read")]:
        with pytest.raises(TrigParseError, match=piece.replace("(", r"\(").replace("[", r"\[")):
            R.from_cs(bad)


# ------------------------------------------------------------------------ half-tangent form

def _t_symbols(ring):
    return [sympy.Symbol(f"t_{a}" if d == 1 else f"t_{a}_d{d}")
            for a, d in zip(ring.angles, ring.denominators)]


def _sympy_numerator(p):
    """Half-tangent numerator by sympy's substitution, ``together`` and ``cancel`` (slow, small inputs)."""
    ring = p.ring
    cs = p.to_cs()
    subs = {}
    tsyms = _t_symbols(ring)
    for (c, s), t in zip(ring.cs_pairs, tsyms):
        subs[sympy.Symbol(c)] = (1 - t ** 2) / (1 + t ** 2)
        subs[sympy.Symbol(s)] = 2 * t / (1 + t ** 2)
    degs = p.degrees() if not p.is_zero else (0,) * ring.nangles
    den = sympy.Mul(*[(1 + t ** 2) ** d for t, d in zip(tsyms, degs)])
    return sympy.expand(sympy.cancel(sympy.together(cs.subs(subs)) * den)), tsyms


def _sympy_ring_numerator(p):
    """The same numerator with sympy's sparse polynomials: s^b c^a -> (2t)^b (1-t^2)^a (1+t^2)^(d-a-b)."""
    ring = p.ring
    tsyms = _t_symbols(ring)
    gens = tsyms + [sympy.Symbol(v) for v in ring.variables]
    P, *tg = sympy.polys.rings.ring(gens, sympy.QQ)
    if p.is_zero:
        return P.zero
    cs_syms = [sympy.Symbol(x) for pair in ring.cs_pairs for x in pair]
    cs = sympy.Poly(p.to_cs(), *cs_syms, *gens[ring.nangles:])
    d = p.degrees()
    n = ring.nangles
    total = P.zero
    for monom, coef in cs.terms():
        term = P(coef)
        for k in range(n):
            a, b = monom[2 * k], monom[2 * k + 1]
            t = tg[k]
            term *= (2 * t) ** b * (1 - t ** 2) ** a * (1 + t ** 2) ** (d[k] - a - b)
        for j, e in enumerate(monom[2 * n:]):
            term *= tg[n + j] ** e
        total += term
    return total


@settings(max_examples=30)
@given(st.data())
def test_half_tangent_numerator_matches_sympy_substitution(data):
    ring, p = _draw_poly(data, max_angles=3, max_variables=1)
    N, d = numerator(p)
    want = _sympy_ring_numerator(p)
    assert {tuple(map(int, e)): (int(c.p), int(c.q)) for e, c in N.to_dict().items()} == \
        {e: (int(c.numerator), int(c.denominator)) for e, c in want.to_dict().items()}
    if len(p.poly.monoms()) <= 30:                     # together/cancel: slow beyond that
        h = p.to_half_tangent()
        expr, _ = _sympy_numerator(p)
        assert sympy.expand(h.numerator - expr) == 0
        assert h.exponents == dict(zip(ring.angles, d))
    assert d == (p.degrees() if not p.is_zero else (0,) * ring.nangles)


@settings(max_examples=60)
@given(st.data())
def test_half_tangent_round_trip(data):
    ring, p = _draw_poly(data, denominators=data.draw(st.booleans()))
    N, d = numerator(p)
    assert ring.from_half_tangent(N, d) == p
    if len(N.monoms()) < 120:          # through sympy (expression and text): slow for long ones
        h = p.to_half_tangent()
        assert ring.from_half_tangent(h.numerator, h.exponents) == p
        assert ring.from_half_tangent(str(h.numerator), h.exponents) == p
    assert ring.from_half_tangent(N, d) == p
    # degree of the numerator: at most 2 d_k, less exactly when p vanishes at u_k = pi
    for k, a in enumerate(ring.angles):
        deg = N.degrees()[k] if not N.is_zero() else 0
        assert deg <= 2 * d[k]
    # raising the formal degrees multiplies the numerator by (1 + t^2)
    up = tuple(x + 1 for x in d)
    N2, d2 = numerator(p, up)
    assert d2 == up and ring.from_half_tangent(N2, up) == p


@settings(max_examples=30)
@given(st.data())
def test_half_tangent_form_evaluates_like_the_element(data):
    ring, p = _draw_poly(data, max_angles=3)
    h = p.to_half_tangent()
    rng = np.random.default_rng(data.draw(st.integers(0, 10**6)))
    values = {n: float(rng.uniform(-2.5, 2.5)) for n in ring.angles + ring.variables}
    point = {sympy.Symbol(t): np.tan(values[a] / d / 2)
             for t, a, d in zip(h.t_names, ring.angles, ring.denominators)}
    point.update({sympy.Symbol(v): values[v] for v in ring.variables})
    got = float(h.to_sympy().subs(point))
    want = float(p.evaluate(values))
    assert abs(got - want) <= 1e-8 * max(1.0, abs(want))


def test_half_tangent_examples_and_degree_drop():
    R = TrigRing(["phi", "psi"])
    h = R("cos(phi)").to_half_tangent()
    assert str(h.numerator) == "1 - t_phi**2" and h.exponents == {"phi": 1, "psi": 0}
    assert h.t_names == ("t_phi", "t_psi")
    # 1 + cos(phi) vanishes at phi = pi: numerator degree 0 < 2
    h = R("1 + cos(phi)").to_half_tangent()
    assert h.numerator == 2 and h.exponents["phi"] == 1
    assert str(R("sin(phi)").to_half_tangent(names={"phi": "u"}).numerator) == "2*u"
    H = R.half_angle_ring()
    assert H("sin(phi/2)").to_half_tangent().t_names[0] == "t_phi_d2"
    with pytest.raises(TrigParseError, match="more than 2"):
        R.from_half_tangent("t_phi**3", {"phi": 1})
    with pytest.raises(TrigParseError, match="unknown angles"):
        R.from_half_tangent("1", {"chi": 1})
    with pytest.raises(TrigParseError, match="below the trig degree"):
        numerator(R("cos(2*phi)"), (1, 0))


# ------------------------------------------------------------------------ multiple-angle form

def _is_multiple_angle_form(expr, ring):
    """No powers or products of cos/sin: a sum of coefficient * (at most one cos or sin)."""
    angles = {sympy.Symbol(a) for a in ring.angles}
    for term in sympy.Add.make_args(expr):
        trig = [f for f in sympy.Mul.make_args(term) if f.has(sympy.cos, sympy.sin)]
        if len(trig) > 1:
            return False
        if trig:
            f = trig[0]
            if not isinstance(f, (sympy.cos, sympy.sin)):
                return False                         # a power of cos/sin
            arg = f.args[0]
            if not arg.free_symbols <= angles or not sympy.Poly(arg, *angles).is_linear:
                return False
        rest = term.as_independent(sympy.cos, sympy.sin)[0]
        if rest.free_symbols & angles:
            return False
    return True


@settings(max_examples=60)
@given(st.data())
def test_multiple_angle_form(data):
    ring, p = _draw_poly(data, denominators=data.draw(st.booleans()))
    expr = p.to_sympy()
    assert _is_multiple_angle_form(expr, ring)
    assert ring.parse(expr) == p and str(p) == str(expr)
    terms = p.fourier()
    assert ring.from_fourier(terms) == p
    assert fourier_terms(p) == terms
    for (m, kind), coef in terms.items():
        assert not coef.is_zero()
        first = next((x for x in m if x), 0)
        assert first > 0 or (not any(m) and kind == "cos")
    if not p.is_zero:
        assert p.degrees() == tuple(max(abs(m[k]) for m, _ in terms) for k in range(ring.nangles))


def test_multiple_angle_examples():
    R = TrigRing(["phi", "psi"], ["L"])
    assert str(R("cos(phi)**2")) == "cos(2*phi)/2 + 1/2"
    assert str(R("sin(phi)**3")) == "3*sin(phi)/4 - sin(3*phi)/4"
    assert str(R("L*cos(phi)*cos(psi)")) == "L*cos(phi - psi)/2 + L*cos(phi + psi)/2"
    assert str(R("(L**2 + 1)*sin(psi - phi)")) == "(-L**2 - 1)*sin(phi - psi)"
    assert R("cos(phi - psi)").fourier() == {((1, -1), "cos"): 1}
    assert str(R.zero()) == "0" and R.zero().fourier() == {}
    H = TrigRing(["x"], denominators={"x": 2})
    assert str(H("cos(x/2)**3")) == "3*cos(x/2)/4 + cos(3*x/2)/4"


@settings(max_examples=40)
@given(st.data())
def test_refine_and_coarsen(data):
    ring, p = _draw_poly(data, max_angles=3)
    H = ring.half_angle_ring()
    q = refine(p, H)
    assert coarsen(q, ring) == p
    assert str(q) == str(p) or ring.parse(str(q)) == p        # same function, other units
    T = ring.with_denominators((3,) * ring.nangles)
    assert coarsen(refine(p, T), ring) == p


def test_coarsen_refuses_true_half_angle_elements():
    R = TrigRing(["x"])
    with pytest.raises(TrigParseError, match="no expression in the angle units"):
        coarsen(R.half_angle_ring()("sin(x/2)"), R)


# ------------------------------------------------------------------------ numerator helpers

@settings(max_examples=40)
@given(st.data())
def test_numerator_back_to_trig_forms(data):
    ring = data.draw(rings(1, 3))
    tctx = tangent_context(ring)
    n = ring.nangles
    e = tuple(data.draw(st.integers(0, 4)) for _ in range(n))
    terms = {}
    for _ in range(data.draw(st.integers(1, 5))):
        ex = tuple(data.draw(st.integers(0, x)) for x in e)
        ex += tuple(data.draw(st.integers(0, 2)) for _ in ring.variables)
        terms[ex] = data.draw(st.integers(-9, 9).filter(bool))
    F = tctx.from_dict(terms)
    half = numerator_to_half_angles(ring, F, e)
    # N(t) prod cos(u/2)^e at a random point, evaluated by numpy
    rng = np.random.default_rng(data.draw(st.integers(0, 10**6)))
    values = {nm: float(rng.uniform(-2.5, 2.5)) for nm in ring.angles + ring.variables}
    point = [np.tan(values[a] / 2) for a in ring.angles] + [values[v] for v in ring.variables]
    want = sum(float(c) * np.prod([x ** int(k) for x, k in zip(point, ex)])
               for ex, c in F.to_dict().items())
    want *= np.prod([np.cos(values[a] / 2) ** k for a, k in zip(ring.angles, e)])
    assert abs(float(half.evaluate(values)) - want) <= 1e-8 * max(1.0, abs(want))
    terms_direct = numerator_fourier(ring, F, e)
    if all(x % 2 == 0 for x in e):
        full = numerator_to_full_angles(ring, F, e)
        assert refine(full, ring.half_angle_ring()) == half
        assert terms_direct == full.fourier()
    else:
        assert terms_direct == half.fourier()


def test_long_texts_are_read():
    """Flat sums beyond ~3000 terms overflow Python's compiler in sympy's parser (regression)."""
    R = TrigRing(["phi"], ["L"])
    n = 3050
    total = n * (n - 1) // 2
    long_sum = " + ".join(f"{i}*L" for i in range(n))
    assert R.parse(long_sum + " - 1e-3*cos(phi)", floats="decimal") == R(f"{total}*L - cos(phi)/1000")
    assert R.from_cs(long_sum.replace("L", "c_phi")) == R(f"{total}*cos(phi)")
    assert R.from_half_tangent(long_sum.replace("L", "t_phi"), {"phi": 1}) == R(f"{total}*sin(phi)/2")
