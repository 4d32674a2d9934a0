"""Reading strings and sympy expressions into elements of a :class:`~trigfactor.TrigRing`.

Only :func:`parse` touches sympy expressions on the way in; it walks the
expression tree once and builds the canonical form with flint arithmetic, so
no sympy ``expand``/``simplify`` runs on the input.
"""

from __future__ import annotations

from fractions import Fraction

import flint
import sympy

from .cs_form import parse_long_expr
from .errors import IncompatibleRingError, TrigParseError

__all__ = ["parse", "to_expr"]

_TRIG = (sympy.cos, sympy.sin)


def to_expr(ring, x):
    """sympy expression of a string (ring names become Symbols); other inputs pass through."""
    if not isinstance(x, str):
        return x
    text = x.strip()
    if not text:
        raise TrigParseError("empty input: expected a trigonometric polynomial", x)
    names = {n: sympy.Symbol(n) for n in ring.angles + ring.variables}
    names.update(cos=sympy.cos, sin=sympy.sin)
    try:
        return parse_long_expr(text, names)
    except (SyntaxError, TypeError, ValueError, AttributeError, sympy.SympifyError) as exc:
        raise TrigParseError(f"cannot read {text!r}: {type(exc).__name__}: {exc}", x) from None
    except Exception as exc:  # tokenizer errors and the like
        raise TrigParseError(f"cannot read {text!r}: {exc}", x) from None


def parse(ring, x, *, floats="error"):
    """Element of ``ring`` from ``x`` (see :meth:`TrigRing.parse`)."""
    from .element import TrigPoly, _as_fmpq
    from .multiple_angle import coarsen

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
        q = _as_fmpq(x)
        if q is not None:
            return ring._element(ring.ctx.constant(q))
    expr = to_expr(ring, x)
    if not isinstance(expr, sympy.Basic):
        raise TrigParseError(f"cannot read an object of type {type(expr).__name__} as a trig polynomial", x)
    if not isinstance(expr, sympy.Expr):
        raise TrigParseError(f"{expr} is not an expression (an equation or a boolean?)", expr)
    extra = _extra_denominators(ring, expr)
    if all(e == 1 for e in extra):
        return ring._element(_Walker(ring, floats).walk(expr))
    fine = ring.with_denominators(extra)
    p = fine._element(_Walker(fine, floats).walk(expr))
    try:
        return coarsen(p, ring)
    except TrigParseError:
        need = {a: d * e for a, d, e in zip(ring.angles, ring.denominators, extra) if e != 1}
        raise TrigParseError(
            f"{expr} is not a trigonometric polynomial in the angle units of {ring!r}; "
            f"use a ring with finer angle units, e.g. TrigRing({list(ring.angles)!r}, "
            f"{list(ring.variables)!r}, denominators={need!r})", expr) from None


def _linear_form(ring, func):
    """``({angle: Rational}, quarter_turns)`` of the argument of a cos/sin node."""
    arg = func.args[0]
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


def _extra_denominators(ring, expr):
    """Further division of each angle unit that the cos/sin arguments of ``expr`` need."""
    extra = {a: 1 for a in ring.angles}
    for func in expr.atoms(*_TRIG):
        coeffs, _ = _linear_form(ring, func)
        for name, r in coeffs.items():
            d = ring.denominators[ring.angle_index(name)]
            q = Fraction(int((r * d).p), int((r * d).q))
            extra[name] = extra[name] * q.denominator // _gcd(extra[name], q.denominator)
    return tuple(extra[a] for a in ring.angles)


def _gcd(a, b):
    while b:
        a, b = b, a % b
    return a


class _Walker:
    """One pass over a sympy tree, producing the canonical flint form."""

    def __init__(self, ring, floats):
        self.ring = ring
        self.ctx = ring.ctx
        self.floats = floats

    def walk(self, e):
        ring, ctx = self.ring, self.ctx
        if e.is_Rational:
            return ctx.constant(flint.fmpq(int(e.p), int(e.q)))
        if e.is_Float:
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
            raise TrigParseError(
                f"floating-point number {e} where an exact rational is needed "
                "(write it as a fraction, or pass floats='exact' or floats='decimal')", e)
        if self.floats == "exact":
            f = Fraction(float(e))
        else:
            f = Fraction(repr(float(e)))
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
        from .multiple_angle import cis
        ring = self.ring
        coeffs, quarter = _linear_form(ring, e)
        m = []
        for a, d in zip(ring.angles, ring.denominators):
            r = coeffs.get(a, 0) * d
            m.append(int(r))
        re, im = cis(ring, m)
        # cos(x + q*pi/2), sin(x + q*pi/2) for the constant part of the argument
        cos_v, sin_v = [(re, im), (-im, re), (-re, -im), (im, -re)][quarter]
        return cos_v if isinstance(e, sympy.cos) else sin_v
