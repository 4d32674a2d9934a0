"""Reading strings and sympy expressions into elements of a :class:`~trigfactor.TrigRing`.

Only :func:`parse` touches sympy expressions on the way in; it walks the
expression tree once and builds the canonical form with flint arithmetic, so
no sympy ``expand``/``simplify`` runs on the input.

Float literals in text are read as :class:`FloatLiteral` symbols named by
their text, before sympy evaluates anything: sympy would otherwise add
``0.1 + 0.2`` in binary floating point before the ``floats`` mode could read
either number.  The walker then takes each literal's exact binary value
(``floats="exact"``) or the decimal it is written as (``floats="decimal"``),
or refuses it (``floats="error"``).
"""

from __future__ import annotations

import tokenize
from fractions import Fraction

import flint
import sympy
from sympy.parsing.sympy_parser import auto_number, standard_transformations

from trigfactor.core.cs_form import parse_long_expr
from trigfactor.core.scalars import as_fmpq
from trigfactor.errors import IncompatibleRingError, TrigParseError
from trigfactor.core.element import TrigPoly
from trigfactor.core.multiple_angle import cis, coarsen

__all__ = ["FloatLiteral", "parse", "parse_all", "to_expr"]

_TRIG = (sympy.cos, sympy.sin)

# cos(m*u) is expanded by the addition theorem into a polynomial of degree m:
# about 0.3 s at m = 1000, and quadratic beyond.  Larger multiples (such as the
# 2**55 of the exact binary value of 0.1) are refused rather than attempted.
MAX_MULTIPLE = 1000


class FloatLiteral(sympy.Symbol):
    """A float literal of parsed text, kept unevaluated; its name is the literal as written.

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> R = TrigRing(["phi"])
    >>> print(R.parse("0.1*cos(phi) + 0.2*cos(phi)", floats="decimal"))
    3*cos(phi)/10
    """

    def value(self, floats):
        """The exact rational the literal stands for in mode ``floats`` ("exact" or "decimal")."""
        return Fraction(float(self.name)) if floats == "exact" else Fraction(self.name)


def _float_literals(tokens, local_dict, global_dict):
    """sympy parser transformation: float literals become :class:`FloatLiteral` symbols."""
    out = []
    for toknum, tokval in tokens:
        if toknum == tokenize.NUMBER and not tokval.endswith(("j", "J")) \
                and not tokval.startswith(("0x", "0X")) and ("." in tokval or "e" in tokval or "E" in tokval):
            out += [(tokenize.NAME, "_FloatLiteral_"), (tokenize.OP, "("),
                    (tokenize.STRING, repr(tokval)), (tokenize.OP, ")")]
        else:
            out.append((toknum, tokval))
    return out


_AT = standard_transformations.index(auto_number)
_TRANSFORMATIONS = standard_transformations[:_AT] + (_float_literals,) + standard_transformations[_AT:]


def to_expr(ring, x):
    """sympy expression of a string (ring names become Symbols); other inputs pass through.

    Float literals become :class:`FloatLiteral` symbols (see the module docstring).
    """
    if not isinstance(x, str):
        return x
    text = x.strip()
    if not text:
        raise TrigParseError("empty input: expected a trigonometric polynomial", x)
    names = {n: sympy.Symbol(n) for n in ring.angles + ring.variables}
    names.update(cos=sympy.cos, sin=sympy.sin, _FloatLiteral_=FloatLiteral)
    try:
        return parse_long_expr(text, names, _TRANSFORMATIONS)
    except (SyntaxError, TypeError, ValueError, AttributeError, sympy.SympifyError) as exc:
        raise TrigParseError(f"cannot read {text!r}: {type(exc).__name__}: {exc}", x) from None
    except Exception as exc:  # tokenizer errors and the like
        raise TrigParseError(f"cannot read {text!r}: {exc}", x) from None


def parse_all(ring, xs, *, floats="error"):
    """Elements of ``ring`` from each of ``xs`` (see :meth:`TrigRing.parse_all`).

    The same as ``[parse(ring, x) for x in xs]``; the walks share their memo of
    subexpressions (canonical forms depend only on the node and the ring).
    """
    memos = {}
    return [parse(ring, x, floats=floats, _memos=memos) for x in xs]


def parse(ring, x, *, floats="error", _memos=None):
    """Element of ``ring`` from ``x`` (see :meth:`TrigRing.parse`)."""

    if floats not in ("error", "exact", "decimal"):
        raise TrigParseError(f"floats must be 'error', 'exact' or 'decimal', not {floats!r}", floats)
    if isinstance(x, TrigPoly):
        if x.ring is not ring:
            raise IncompatibleRingError(f"{x} belongs to {x.ring!r}, not to {ring!r}", x)
        return x
    if isinstance(x, bool):
        raise TrigParseError(f"not a trigonometric polynomial: {x!r}", x)
    if isinstance(x, float):
        x = sympy.Float(x)
    else:
        q = as_fmpq(x)
        if q is not None:
            return ring._element(ring.ctx.constant(q))
    expr = to_expr(ring, x)
    if not isinstance(expr, sympy.Basic):
        raise TrigParseError(f"cannot read an object of type {type(expr).__name__} as a trig polynomial", x)
    if not isinstance(expr, sympy.Expr):
        raise TrigParseError(f"{expr} is not an expression (an equation or a boolean?)", expr)
    forms = {}
    memos = _memos if _memos is not None else {}
    extra = _extra_denominators(ring, expr, floats, forms)
    if all(e == 1 for e in extra):
        return ring._element(_Walker(ring, floats, forms, memos.setdefault(ring, {})).walk(expr))
    fine = ring.with_denominators(extra)
    p = fine._element(_Walker(fine, floats, forms, memos.setdefault(fine, {})).walk(expr))
    try:
        return coarsen(p, ring)
    except TrigParseError:
        need = {a: d * e for a, d, e in zip(ring.angles, ring.denominators, extra) if e != 1}
        raise TrigParseError(
            f"{expr} is not a trigonometric polynomial in the angle units of {ring!r}; "
            f"use a ring with finer angle units, e.g. TrigRing({list(ring.angles)!r}, "
            f"{list(ring.variables)!r}, denominators={need!r})", expr) from None


def _float_value(e, floats):
    """Exact value of a float (a :class:`FloatLiteral` or a sympy Float) in mode ``floats``, a Fraction."""
    try:
        if isinstance(e, FloatLiteral):
            return e.value(floats)
        return Fraction(float(e)) if floats == "exact" else Fraction(repr(float(e)))
    except (OverflowError, ValueError):          # inf or nan as a double
        raise TrigParseError(f"floating-point number {e} is not finite as a double", e) from None


def _float_refused(e, where=""):
    return TrigParseError(
        f"{where}floating-point number {e} where an exact rational is needed "
        "(write it as a fraction, or pass floats='exact' or floats='decimal')", e)


def _rationalize(expr, floats):
    """``expr`` with its floats replaced by their exact values, or the error naming the first one."""
    found = expr.atoms(FloatLiteral, sympy.Float)
    if not found:
        return expr
    if floats == "error":
        raise _float_refused(min(found, key=str))
    return expr.xreplace({f: sympy.Rational(_float_value(f, floats)) for f in found})


def _linear_form(ring, func, floats="error"):
    """``({angle: Rational}, quarter_turns)`` of the argument of a cos/sin node.

    Floats in the argument are read as ``floats`` says, like anywhere else:
    ``cos(0.5*phi)`` is ``cos(phi/2)`` with ``floats="exact"`` or ``"decimal"``.
    """
    arg = func.args[0]
    plain = _plain_linear_form(ring, arg)
    if plain is not None:
        return plain, 0
    try:
        arg = _rationalize(arg, floats)
    except TrigParseError as exc:
        raise _float_refused(exc.piece, f"{func}: ") from None
    coeffs = {}
    quarter = 0
    for term in sympy.Add.make_args(sympy.expand(arg)):
        if term.is_Rational:
            if term != 0:
                raise TrigParseError(
                    f"{func}: the constant {term} in the argument has no rational cosine", func)
            continue
        coeff, rest = term.as_coeff_Mul()
        if rest is sympy.pi:
            turns = coeff * 2
            if not (coeff.is_Rational and turns.is_Integer):
                raise TrigParseError(
                    f"{func}: the constant {term} in the argument is not a multiple of pi/2", func)
            quarter += int(turns)
            continue
        if not (coeff.is_Rational and isinstance(rest, sympy.Symbol)):
            raise TrigParseError(
                f"{func}: the argument is not an integer linear combination of the angles "
                f"(offending term {term})", func)
        name = rest.name
        if name not in ring.angles:
            what = "variable" if name in ring.variables else "symbol"
            raise TrigParseError(
                f"{func}: {what} {name!r} inside cos/sin is not an angle of the ring "
                f"(angles: {list(ring.angles)})", func)
        coeffs[name] = coeffs.get(name, 0) + coeff
    return coeffs, quarter % 4


def _plain_linear_form(ring, arg):
    """The ``{angle: Rational}`` of an argument that is already a plain linear form, or None.

    An angle, or a sum of angles and rational multiples of angles (sympy's flattened
    ``Add`` of ``Symbol`` and ``Mul(Rational, Symbol)``): ``expand`` leaves such an
    argument as it is, so :func:`_linear_form` would read exactly these terms; the
    expansion is skipped (it was most of the time of parsing a joint's ``cos``).
    Anything else (floats, ``pi``, products of sums, unknown names) returns None and
    takes the general route, with its errors.
    """
    terms = arg.args if isinstance(arg, sympy.Add) else (arg,)
    coeffs = {}
    for term in terms:
        if type(term) is sympy.Symbol:
            coeff, rest = sympy.S.One, term
        elif (type(term) is sympy.Mul and len(term.args) == 2 and term.args[0].is_Rational
              and type(term.args[1]) is sympy.Symbol):
            coeff, rest = term.args
        else:
            return None
        if rest.name not in ring.angles:
            return None
        coeffs[rest.name] = coeffs.get(rest.name, 0) + coeff
    return coeffs


def _extra_denominators(ring, expr, floats="error", memo=None):
    """Further division of each angle unit that the cos/sin arguments of ``expr`` need.

    Refuses a multiple of the resulting unit above :data:`MAX_MULTIPLE`
    before any ring with that unit is made.  ``memo``, a dict, receives the
    :func:`_linear_form` of every cos/sin node, for the walker.
    """
    extra = {a: 1 for a in ring.angles}
    forms = []
    for func in expr.atoms(*_TRIG):
        coeffs, quarter = _linear_form(ring, func, floats)
        if memo is not None:
            memo[func] = (coeffs, quarter)
        forms.append((func, coeffs))
        for name, r in coeffs.items():
            d = ring.denominators[ring.angle_index(name)]
            q = Fraction(int((r * d).p), int((r * d).q))
            extra[name] = extra[name] * q.denominator // _gcd(extra[name], q.denominator)
    for func, coeffs in forms:
        for name, r in coeffs.items():
            unit = ring.denominators[ring.angle_index(name)] * extra[name]
            m = abs(r * unit)
            if m > MAX_MULTIPLE:
                hint = ""
                if floats == "exact" and func.has(FloatLiteral, sympy.Float):
                    hint = "; floats='exact' takes a float's binary value, floats='decimal' its decimal"
                raise TrigParseError(
                    f"{func}: {m} times the angle unit {name if unit == 1 else f'{name}/{unit}'} is "
                    f"too large a multiple to expand (at most {MAX_MULTIPLE}){hint}", func)
    return tuple(extra[a] for a in ring.angles)


def _gcd(a, b):
    while b:
        a, b = b, a % b
    return a


class _Walker:
    """One pass over a sympy tree, producing the canonical flint form."""

    def __init__(self, ring, floats, forms=None, memo=None):
        self.ring = ring
        self.ctx = ring.ctx
        self.floats = floats
        # the linear forms of the cos/sin nodes, read once by _extra_denominators (they
        # do not depend on the angle units, so they serve a finer ring as well)
        self.forms = forms if forms is not None else {}
        # canonical forms of the subexpressions walked so far (in this ring): a node met
        # again (sin(a)**2 in several joints' expressions) is not walked twice
        self.memo = memo if memo is not None else {}

    def walk(self, e):
        if e.is_Atom:
            return self._walk(e)
        hit = self.memo.get(e)
        if hit is None:
            hit = self.memo[e] = self._walk(e)
        return hit

    def _walk(self, e):
        ring, ctx = self.ring, self.ctx
        if e.is_Rational:
            return ctx.constant(flint.fmpq(int(e.p), int(e.q)))
        if e.is_Float or isinstance(e, FloatLiteral):
            return ctx.constant(self._float(e))
        if isinstance(e, sympy.Symbol):
            if e.name in ring.variables:
                return ctx.gens()[ring.variable_index(e.name)]
            if e.name in ring.angles:
                raise TrigParseError(
                    f"angle {e.name!r} appears outside cos/sin; a trig polynomial uses angles only "
                    "inside cos and sin", e)
            raise TrigParseError(
                f"unknown symbol {e.name!r}; the ring has angles {list(ring.angles)} "
                f"and variables {list(ring.variables)}", e)
        if isinstance(e, sympy.Add):
            acc = ctx.constant(0)
            for a in e.args:
                acc = acc + self.walk(a)
            return acc
        if isinstance(e, sympy.Mul):
            acc = ctx.constant(1)
            for a in e.args:
                acc = ring._reduce(acc * self.walk(a))
            return acc
        if isinstance(e, sympy.Pow):
            return self._power(e)
        if isinstance(e, _TRIG):
            return self._trig(e)
        if isinstance(e, sympy.Function) or isinstance(e, sympy.core.function.Application):
            name = getattr(e.func, "__name__", str(e.func))
            raise TrigParseError(
                f"{e} is not a polynomial in cos/sin: the function {name} is not supported", e)
        if e.is_number:
            raise TrigParseError(f"{e} is not an exact rational number", e)
        raise TrigParseError(f"{e} ({type(e).__name__}) is not part of a trigonometric polynomial", e)

    def _float(self, e):
        if self.floats == "error":
            raise _float_refused(e)
        f = _float_value(e, self.floats)
        return flint.fmpq(f.numerator, f.denominator)

    def _power(self, e):
        base, exp = e.args
        if not exp.is_Integer:
            raise TrigParseError(f"{e}: the exponent {exp} is not an integer", e)
        n = int(exp)
        if n < 0:
            if base.is_Rational and base != 0:
                b = flint.fmpq(int(base.p), int(base.q))
                return self.ctx.constant(b ** n)
            if base == 0:
                raise TrigParseError(f"{e}: division by zero", e)
            if base.has(FloatLiteral):
                # a float literal sympy could not evaluate, as in 1/0.5
                b = self.walk(base)
                if b.is_constant() and not b.is_zero():
                    return self.ctx.constant(b.leading_coefficient() ** n)
                if b.is_zero():
                    raise TrigParseError(f"{e}: division by zero", e)
            raise TrigParseError(f"{e}: division by the non-constant {base} is not a trig polynomial", e)
        b = self.walk(base)
        result = self.ctx.constant(1)
        reduce = self.ring._reduce
        while n:
            if n & 1:
                result = reduce(result * b)
            n >>= 1
            if n:
                b = reduce(b * b)
        return result

    def _trig(self, e):
        ring = self.ring
        form = self.forms.get(e)
        coeffs, quarter = form if form is not None else _linear_form(ring, e, self.floats)
        m = []
        for a, d in zip(ring.angles, ring.denominators):
            r = coeffs.get(a, 0) * d
            m.append(int(r))
        re, im = cis(ring, m)
        # cos(x + q*pi/2), sin(x + q*pi/2) for the constant part of the argument
        cos_v, sin_v = [(re, im), (-im, re), (-re, -im), (im, -re)][quarter]
        return cos_v if isinstance(e, sympy.cos) else sin_v
