"""Reading text and sympy expressions: what is accepted, what is refused and how.

Every bad input of issue 2 raises :class:`TrigParseError` (a ``TrigFactorError``
and a ``ValueError``) whose message names the offending piece.  Accepted input is
checked against sympy's own evaluation of the same expression.
"""

from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import fourier_polys, rings, trig_exprs
from trigfactor import TrigFactorError, TrigParseError, TrigRing

R = TrigRing(["phi", "psi"], ["L"])


def _refused(text, *pieces, ring=R, **kwargs):
    with pytest.raises(TrigParseError) as info:
        ring.parse(text, **kwargs)
    err = info.value
    assert isinstance(err, TrigFactorError) and isinstance(err, ValueError)
    message = str(err)
    for piece in pieces:
        assert piece in message, f"{piece!r} not named in {message!r}"
    assert "\n" not in message
    return err


# ------------------------------------------------------------------------ refused input

@pytest.mark.parametrize("text, pieces", [
    ("tan(phi)", ["tan(phi)", "tan"]),
    ("sec(phi) + 1", ["sec(phi)", "sec"]),
    ("exp(phi)", ["exp(phi)", "exp"]),
    ("L*exp(L)", ["exp(L)"]),
    ("sqrt(L)", ["sqrt(L)", "exponent 1/2"]),
    ("sqrt(cos(phi))", ["sqrt(cos(phi))"]),
    ("abs(cos(phi))", ["Abs(cos(phi))", "Abs"]),
    ("log(L) + 1", ["log(L)", "log"]),
    ("cot(psi)", ["cot(psi)", "cot"]),
    ("asin(L)", ["asin(L)", "asin"]),
    ("cosh(phi)", ["cosh(phi)", "cosh"]),
    ("f(phi)", ["f(phi)", "f"]),
])
def test_functions_other_than_cos_and_sin(text, pieces):
    _refused(text, *pieces)


@pytest.mark.parametrize("text, pieces", [
    ("cos(phi**2)", ["cos(phi**2)", "phi**2", "not an integer linear combination"]),
    ("cos(L*phi)", ["cos(L*phi)", "L*phi"]),
    ("sin(sqrt(2)*phi)", ["sin(sqrt(2)*phi)", "sqrt(2)*phi"]),
    ("cos(phi*psi)", ["cos(phi*psi)", "phi*psi"]),
    ("cos(L)", ["cos(L)", "variable 'L'", "not an angle"]),
    ("sin(q)", ["sin(q)", "symbol 'q'"]),
    ("cos(phi + 1)", ["cos(phi + 1)", "constant 1"]),
    ("cos(phi + pi/3)", ["pi/3", "multiple of pi/2"]),
    ("cos(cos(phi))", ["cos(cos(phi))"]),
])
def test_cos_and_sin_of_bad_arguments(text, pieces):
    _refused(text, *pieces)


@pytest.mark.parametrize("text, pieces", [
    ("q + cos(phi)", ["unknown symbol 'q'", "phi", "L"]),
    ("phi + cos(phi)", ["angle 'phi'", "outside cos/sin"]),
    ("L*x", ["unknown symbol 'x'"]),
])
def test_unknown_symbols_and_bare_angles(text, pieces):
    _refused(text, *pieces)


@pytest.mark.parametrize("text, pieces", [
    ("1/cos(phi)", ["cos(phi)", "division by the non-constant"]),
    ("cos(psi)/(1 + L)", ["L + 1", "division by the non-constant"]),
    ("1/L", ["division by the non-constant L"]),
    ("cos(phi)**(-2)", ["division by the non-constant cos(phi)"]),
    ("L**(-1)*2", ["division by the non-constant L"]),
    ("1/0", ["zoo"]),
    ("0**(-1)", ["zoo"]),
])
def test_division_by_non_constants_and_negative_powers(text, pieces):
    _refused(text, *pieces)


@pytest.mark.parametrize("text, pieces", [
    ("L**(1/2)", ["exponent 1/2", "not an integer"]),
    ("cos(phi)**(3/2)", ["exponent 3/2"]),
    ("L**L", ["exponent L"]),
    ("2**L", ["exponent L"]),
])
def test_fractional_and_symbolic_powers(text, pieces):
    _refused(text, *pieces)


@pytest.mark.parametrize("text", ["cos(phi", "cos(phi))", "2 +* 3", "cos phi", "L^^2", "@",
                                  "cos(phi) = 1", "1 +", "import os"])
def test_syntax_errors(text):
    err = _refused(text, "cannot read")
    assert err.piece == text or isinstance(err.piece, (str, sympy.Basic))


@pytest.mark.parametrize("text", ["", "   ", "\n\t"])
def test_empty_input(text):
    _refused(text, "empty input")


def test_equations_and_non_expressions():
    _refused(sympy.Eq(sympy.Symbol("L"), 1), "not an expression")
    _refused(True, "not a trigonometric polynomial")
    _refused([1, 2], "cannot read an object of type list")
    _refused("L > 1", "not an expression")


# ------------------------------------------------------------------------ floats

@pytest.mark.parametrize("x", ["0.5*cos(phi)", "cos(phi) + 1e-3", "L*2.", 1.5, sympy.Float(2.5)])
def test_floats_refused_by_default(x):
    err = _refused(x, "floating-point")
    assert "floats='exact'" in str(err)


def test_floats_accepted_on_request():
    assert R.parse("0.5*cos(phi)", floats="exact") == R("cos(phi)/2")
    assert R.parse("0.1", floats="decimal") == R("1/10")
    assert R.parse("0.1", floats="exact") == R(Fraction(0.1))
    assert R.parse("0.1", floats="exact") != R("1/10")
    assert R.parse(0.25, floats="decimal") == R("1/4")
    _refused("cos(phi)", "floats must be", floats="fast")
    # a float inside an argument or an exponent is refused whatever ``floats`` says
    for mode in ("error", "exact"):
        _refused("cos(0.5*phi)", "0.5*phi", floats=mode)
        _refused("L**2.0", "exponent 2.0", floats=mode)


# ------------------------------------------------------------------------ accepted input

def test_accepted_forms():
    assert R.parse("cos(2*phi - psi)") == R("cos(2*phi)*cos(psi) + sin(2*phi)*sin(psi)")
    assert R.parse("cos(-phi)") == R("cos(phi)") and R.parse("sin(-phi)") == -R("sin(phi)")
    assert R.parse("(L + cos(phi))**3 / 6") == (R.var("L") + R.cos("phi")) ** 3 / 6
    assert R.parse("cos(phi)*3/4") == R.parse(sympy.Rational(3, 4) * sympy.cos(sympy.Symbol("phi")))
    assert R.parse(3) == 3 and R.parse(Fraction(1, 3)) == Fraction(1, 3)
    assert R.parse(sympy.Integer(0)).is_zero
    p = R.parse("L*cos(phi)")
    assert R.parse(p) is p and R(p) is p
    assert R.parse("sin(phi/2)**2") == R("(1 - cos(phi))/2")
    assert R.parse("sin(phi/2)*cos(phi/2)") == R("sin(phi)/2")
    assert R.parse("cos(phi/3)**3 - 3*cos(phi/3)/4") == R("cos(phi)/4")
    assert R.parse("cos(phi + pi)") == -R("cos(phi)") and R.parse("sin(pi/2 - phi)") == R("cos(phi)")
    assert R.parse("cos(phi + 2*pi)") == R("cos(phi)")
    assert R.parse("cos(0)") == 1 and R.parse("sin(pi)") == 0


def test_half_angles_need_a_finer_ring():
    err = _refused("sin(phi/2)", "sin(phi/2)", "not a trigonometric polynomial in the angle units",
                   "denominators={'phi': 2}")
    assert "TrigRing(['phi', 'psi'], ['L'], denominators={'phi': 2})" in str(err)
    H = TrigRing(["phi", "psi"], ["L"], denominators={"phi": 2})
    assert str(H("sin(phi/2)")) == "sin(phi/2)"
    _refused("cos(phi/4)", "denominators={'phi': 4}", ring=H)


def test_sympy_expression_input_is_not_expanded_by_sympy():
    phi = sympy.Symbol("phi")
    expr = sympy.cos(phi) ** 40      # sympy would take long to expand this by hand
    p = R.parse(expr)
    assert p.degree("phi") == 40
    assert np.isclose(p.evaluate(phi=0.3), np.cos(0.3) ** 40)


# ------------------------------------------------------------------------ properties

@settings(max_examples=60)
@given(st.data())
def test_multiple_angle_text_round_trip(data):
    ring = data.draw(rings(1, 4, denominators=data.draw(st.booleans())))
    p = data.draw(fourier_polys(ring))
    text = str(p)
    assert ring.parse(text) == p
    assert ring.parse(p.to_sympy()) == p
    # and through sympy's own parser, with the ring's names as symbols
    names = {n: sympy.Symbol(n) for n in ring.angles + ring.variables}
    assert ring.parse(sympy.parse_expr(text, local_dict=names)) == p


@settings(max_examples=60)
@given(st.data())
def test_parse_agrees_with_sympy_numerically(data):
    ring = data.draw(rings(1, 4, denominators=data.draw(st.booleans())))
    expr = data.draw(trig_exprs(ring))
    p = ring.parse(expr)
    assert ring.parse(str(expr)) == p                  # text and expression read alike
    names = ring.angles + ring.variables
    f = sympy.lambdify([sympy.Symbol(n) for n in names], expr, "math")
    seed = data.draw(st.integers(0, 10**6))
    rng = np.random.default_rng(seed)
    for _ in range(3):
        point = {n: float(rng.uniform(-4, 4)) for n in names}
        want = f(*[point[n] for n in names])
        assert abs(float(p.evaluate(point)) - want) <= 1e-9 * max(1.0, abs(want))
    # the multiple-angle form printed back is the same function
    g = sympy.lambdify([sympy.Symbol(n) for n in names], p.to_sympy(), "math")
    point = {n: float(rng.uniform(-4, 4)) for n in names}
    want = f(*[point[n] for n in names])
    assert abs(g(*[point[n] for n in names]) - want) <= 1e-9 * max(1.0, abs(want))


@settings(max_examples=25)
@given(st.data())
def test_parse_agrees_with_sympy_exactly(data):
    """sympy's own rewriting (expand_trig + expand) of the difference is exactly zero."""
    ring = data.draw(rings(1, 2, max_variables=1))
    expr = data.draw(trig_exprs(ring, max_terms=3, max_freq=2, max_factors=2, max_power=2))
    p = ring.parse(expr)
    diff = sympy.expand(sympy.expand_trig(expr - p.to_sympy()))
    # expand_trig leaves cos/sin of the angles themselves: reduce modulo the circles
    subs, circles, gens = {}, [], []
    for a in ring.angles:
        c, s = sympy.Symbol(f"C_{a}"), sympy.Symbol(f"S_{a}")
        subs.update({sympy.cos(sympy.Symbol(a)): c, sympy.sin(sympy.Symbol(a)): s})
        circles.append(s ** 2 + c ** 2 - 1)
        gens += [s, c]
    gens += [sympy.Symbol(v) for v in ring.variables]
    poly = sympy.expand(diff.subs(subs))
    assert not poly.free_symbols - set(gens)
    _, remainder = sympy.reduced(poly, circles, *gens, order="lex")
    assert remainder == 0


@settings(max_examples=40)
@given(st.data())
def test_arbitrary_text_never_crashes(data):
    """Random text is either read or refused with a TrigParseError, never anything else."""
    alphabet = st.sampled_from(list("cosinphLt()+-*/ 0123456789.^") + ["cos", "sin", "phi", "**"])
    text = "".join(data.draw(st.lists(alphabet, max_size=12)))
    try:
        R.parse(text)
    except TrigParseError:
        pass
