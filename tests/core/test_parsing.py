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
from trigfactor import SizeLimitError, TrigFactorError, TrigParseError, TrigRing

R = TrigRing(["phi", "psi"], ["L"])


def _refused(text, *pieces, ring=R, kind=TrigParseError, **kwargs):
    with pytest.raises(kind) as info:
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
    ("1/0", ["division by zero"]),
    ("0**(-1)", ["division by zero"]),
    ("cos(phi)/(1 - 1)", ["division by zero"]),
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
    # a float exponent is refused whatever ``floats`` says; a float multiple of an
    # angle is read like any other float (below), refused by default
    for mode in ("error", "exact", "decimal"):
        _refused("L**2.0", "exponent 2.0", floats=mode)
        _refused("2**0.5", "exponent 0.5", floats=mode)
    _refused("cos(0.5*phi)", "cos(0.5*phi)", "floating-point number 0.5", "floats='exact'")


def test_float_literals_are_read_from_their_text():
    """Each literal is converted before sympy does any arithmetic (sympy would add 0.1 + 0.2 in binary)."""
    p = R.parse("0.1*cos(phi) + 0.2*cos(phi)", floats="decimal")
    assert p == R("3*cos(phi)/10") and str(p) == "3*cos(phi)/10"
    assert R.parse("0.1 + 0.2", floats="decimal") == R("3/10")
    assert R.parse("0.1*L*0.2", floats="decimal") == R("L/50")
    # "exact": the binary value of each literal, then exact sums (not the binary value of the float sum)
    want = R(Fraction(0.1)) * R("cos(phi)") + R(Fraction(0.2)) * R("cos(phi)")
    assert R.parse("0.1*cos(phi) + 0.2*cos(phi)", floats="exact") == want
    assert want != R(Fraction(0.1 + 0.2)) * R("cos(phi)")
    # the decimal as written, in every spelling Python accepts
    for text, value in [("0.10000000000000001", Fraction("0.10000000000000001")), ("1e-3", Fraction(1, 1000)),
                        ("2.", Fraction(2)), (".5", Fraction(1, 2)), ("1_000.5", Fraction(2001, 2)),
                        ("2.5E+2", Fraction(250))]:
        assert R.parse(f"{text}*L", floats="decimal") == R(value) * R("L"), text
        assert R.parse(f"{text}*L", floats="exact") == R(Fraction(float(text))) * R("L"), text
    assert R.parse("1/0.5", floats="decimal") == 2 and R.parse("0.5**2", floats="exact") == R("1/4")
    _refused("1/0.0", "division by zero", floats="decimal")
    _refused("cos(phi)/(0.5*L)", "division by the non-constant", floats="decimal")
    # refused by default, naming the literal as written
    _refused("0.1*cos(phi) + 0.2*cos(phi)", "floating-point number 0.1")
    _refused("cos(phi) + 1e-3", "floating-point number 1e-3")
    # sympy expressions carry sympy Floats: "decimal" takes the shortest decimal that prints them
    phi = sympy.Symbol("phi")
    assert R.parse(sympy.Float(0.1) * sympy.cos(phi), floats="decimal") == R("cos(phi)/10")


def test_float_multiples_of_angles():
    """cos(0.5*phi) is cos(phi/2) in the float modes: read where the ring has half angles, refused
    with the message of cos(phi/2) elsewhere."""
    H = TrigRing(["phi", "psi"], ["L"], denominators={"phi": 2})
    for mode in ("exact", "decimal"):
        assert H.parse("cos(0.5*phi)", floats=mode) == H("cos(phi/2)")
        assert H.parse("sin(0.5*phi + 2*psi) - L", floats=mode) == H("sin(phi/2 + 2*psi) - L")
        assert R.parse("cos(0.5*phi)**2", floats=mode) == R("cos(phi/2)**2") == R("(1 + cos(phi))/2")
        assert R.parse("sin(1.0*phi)", floats=mode) == R("sin(phi)")
        half = _refused("cos(0.5*phi)", "cos(0.5*phi)", "not a trigonometric polynomial in the angle units",
                        "denominators={'phi': 2}", floats=mode)
        text = _refused("cos(phi/2)", "cos(phi/2)", "not a trigonometric polynomial in the angle units",
                        "denominators={'phi': 2}")
        assert str(half).replace("0.5*phi", "phi/2") == str(text)
        _refused("cos(0.5*L)", "variable 'L' inside cos/sin", floats=mode)
        _refused("cos(phi + 1.5)", "no rational cosine", floats=mode)
    # 0.1 is 1/10 as a decimal, and 3602879701896397/2**55 in binary: too fine a unit to expand
    _refused("cos(0.1*phi)", "denominators={'phi': 10}", floats="decimal")
    T = TrigRing(["phi"], denominators={"phi": 10})
    assert T.parse("cos(0.1*phi)", floats="decimal") == T.cos("phi")
    _refused("cos(0.1*phi)", "cos(0.1*phi)", "too large a multiple", "floats='decimal'", floats="exact",
             kind=SizeLimitError)
    # sympy Floats inside an argument are read the same way
    phi = sympy.Symbol("phi")
    assert H.parse(sympy.cos(sympy.Float(0.5) * phi), floats="exact") == H("cos(phi/2)")
    _refused(sympy.cos(sympy.Float(0.5) * phi), "floating-point number", ring=H)


def test_large_multiples_are_refused_not_crashed():
    # expanding cos(m*phi) is a polynomial of degree m; beyond MAX_MULTIPLE it is refused
    from trigfactor.core.parsing import MAX_MULTIPLE
    _refused(f"cos({MAX_MULTIPLE + 1}*phi)", f"{MAX_MULTIPLE + 1} times the angle unit phi", "too large",
             f"max_multiple = {MAX_MULTIPLE}", kind=SizeLimitError)
    _refused("sin(phi/5000)", "denominators={'phi': 5000}", ring=TrigRing(["phi"]))    # a multiple of 1
    p = R.parse("cos(120*phi)")
    assert p.degree("phi") == 120 and p.fourier() == {((120, 0), "cos"): 1}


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


# -- shortcuts of the parser against the general route ------------------------------------

@settings(max_examples=60, deadline=None)
@given(st.data())
def test_parse_all_is_parse_of_each(data):
    """parse_all (one memo of subexpressions) gives each expression's own parse."""
    ring = data.draw(rings(denominators=True))
    exprs = data.draw(st.lists(trig_exprs(ring), min_size=1, max_size=4))
    exprs = exprs + [e * 2 for e in exprs]          # shared subexpressions
    assert ring.parse_all(exprs) == [ring.parse(e) for e in exprs]


def test_plain_linear_forms_match_the_expanded_route():
    from trigfactor.core import parsing
    R2 = TrigRing(["x", "y"], ["L"])
    x, y, L = sympy.symbols("x y L")
    args = [x, x + y, x - y, 2 * x - 3 * y, sympy.Rational(1, 2) * x + y, -x, 3 * x]
    for arg in args:
        plain = parsing._plain_linear_form(R2, arg)
        assert plain is not None
        coeffs = {}
        for term in sympy.Add.make_args(sympy.expand(arg)):
            c, rest = term.as_coeff_Mul()
            coeffs[rest.name] = coeffs.get(rest.name, 0) + c
        assert plain == coeffs
    # not plain: the general route (and its errors) takes them
    for arg in (sympy.Mul(2, x + y, evaluate=False), x + sympy.pi, L * x, x + 1, sympy.Symbol("z")):
        assert parsing._plain_linear_form(R2, arg) is None
