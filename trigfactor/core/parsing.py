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

from fractions import Fraction

import flint
import sympy

from trigfactor.core.grammar import TRIG_FUNCTIONS, _short, decimal_value, parse_text
from trigfactor.core.limits import DEFAULT_LIMITS, bounded_power, check_product
from trigfactor.core.scalars import as_fmpq
from trigfactor.errors import IncompatibleRingError, SizeLimitError, TrigParseError
from trigfactor.core.element import TrigPoly
from trigfactor.core.multiple_angle import cis, coarsen

__all__ = ["FloatLiteral", "parse", "parse_all", "to_expr"]

_TRIG = (sympy.cos, sympy.sin)
_FORMS, _UNITS = "linear forms", "multiples of the units"     # keys of parse_all's memos

# cos(m*u) is expanded by the addition theorem into a polynomial of degree m:
# about 0.3 s at m = 1000, and quadratic beyond.  Larger multiples (such as the
# 2**55 of the exact binary value of 0.1) are refused rather than attempted.
# The default of SizeLimits.max_multiple; a ring's own limit is ring.limits.
MAX_MULTIPLE = DEFAULT_LIMITS.max_multiple


class FloatLiteral(sympy.Symbol):
    """A float literal of parsed text, kept unevaluated; its name is the literal as written.

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> R = TrigRing(["phi"])
    >>> print(R.parse("0.1*cos(phi) + 0.2*cos(phi)", floats="decimal"))
    3*cos(phi)/10
    """

    def value(self, floats, limits=DEFAULT_LIMITS):
        """The exact rational the literal stands for in mode ``floats`` ("exact" or "decimal")."""
        if floats == "exact":
            return Fraction(float(self.name))
        q = decimal_value(self.name, limits)
        return Fraction(int(q.p), int(q.q))


def to_expr(ring, x):
    """sympy expression of a string (ring names become Symbols); other inputs pass through.

    Text is read by :func:`trigfactor.core.grammar.parse_text`, never evaluated;
    float literals become :class:`FloatLiteral` symbols (see the module docstring).
    """
    if not isinstance(x, str):
        return x
    text = x.strip()
    if not text:
        raise TrigParseError("empty input: expected a trigonometric polynomial", x)
    names = ring.memo("parse_names", lambda: _names(ring))
    return parse_text(text, names=names, functions=TRIG_FUNCTIONS, floats=_literal,
                      limits=ring.limits)


def _names(ring):
    names = {n: sympy.Symbol(n) for n in ring.angles + ring.variables}
    names.setdefault("pi", sympy.pi)
    return names


def _literal(text, pos):
    return FloatLiteral(text)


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
        raise TrigParseError(f"{_short(expr)} is not an expression (an equation or a boolean?)", expr)
    memos = _memos if _memos is not None else {}
    # the cos/sin nodes' linear forms and their multiples of the ring's units, shared by
    # the expressions of one parse_all (a joint's cos(phi_a) is read once, not per joint)
    forms = memos.setdefault(_FORMS, {})
    # Most inputs need no finer angle unit: one walk in the ring, each cos/sin node checked
    # as it is met (integer multiples of the units, within the limits), spares the
    # traversal of the whole tree that collects the nodes first (``atoms``, a sympy
    # generator: most of the time of parsing a linkage's equations).  The walk returns
    # only a success; anything else (a finer unit needed, an error) is redone by the
    # general route below, so errors and their order are the general route's.
    try:
        return ring._element(_Walker(ring, floats, forms, memos.setdefault(ring, {}),
                                     units_only=True).walk(expr))
    except Exception:   # noqa: BLE001 - redone below, which raises what it raises
        pass
    extra = _extra_denominators(ring, expr, floats, forms, memos.setdefault((_UNITS, ring), {}))
    if all(e == 1 for e in extra):
        return ring._element(_Walker(ring, floats, forms, memos.setdefault(ring, {})).walk(expr))
    fine = ring.with_denominators(extra)
    p = fine._element(_Walker(fine, floats, forms, memos.setdefault(fine, {})).walk(expr))
    try:
        return coarsen(p, ring)
    except TrigParseError:
        need = {a: d * e for a, d, e in zip(ring.angles, ring.denominators, extra) if e != 1}
        raise TrigParseError(
            f"{_short(expr)} is not a trigonometric polynomial in the angle units of {ring!r}; "
            f"use a ring with finer angle units, e.g. TrigRing({list(ring.angles)!r}, "
            f"{list(ring.variables)!r}, denominators={need!r})", expr) from None


def _float_value(e, floats, limits=DEFAULT_LIMITS):
    """Exact value of a float (a :class:`FloatLiteral` or a sympy Float) in mode ``floats``, a Fraction."""
    try:
        if isinstance(e, FloatLiteral):
            return e.value(floats, limits)
        return Fraction(float(e)) if floats == "exact" else Fraction(repr(float(e)))
    except SizeLimitError:
        raise
    except (OverflowError, ValueError):          # inf or nan as a double
        raise TrigParseError(f"floating-point number {e} is not finite as a double", e) from None


def _float_refused(e, where=""):
    return TrigParseError(
        f"{where}floating-point number {e} where an exact rational is needed "
        "(write it as a fraction, or pass floats='exact' or floats='decimal')", e)


def _rationalize(expr, floats, limits=DEFAULT_LIMITS):
    """``expr`` with its floats replaced by their exact values, or the error naming the first one."""
    found = expr.atoms(FloatLiteral, sympy.Float)
    if not found:
        return expr
    if floats == "error":
        raise _float_refused(min(found, key=str))
    return expr.xreplace({f: sympy.Rational(_float_value(f, floats, limits)) for f in found})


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
        arg = _rationalize(arg, floats, ring.limits)
    except SizeLimitError:
        raise
    except TrigParseError as exc:
        raise _float_refused(exc.piece, f"{func}: ") from None
    coeffs = {}
    quarter = 0
    for term in _linear_terms(func, arg):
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


def _linear_terms(func, arg):
    """The terms of ``arg`` distributed as far as a linear form needs, without ``expand``.

    Constant factors are multiplied into the terms of the one non-constant factor of
    a product; a product of two non-constant factors, or a power of a non-constant,
    is returned whole (it is the offending term).  ``expand`` would multiply out
    ``cos((x + y)**1000)`` or a product of many sums before refusing it.
    """
    if isinstance(arg, sympy.Add):
        out = []
        for a in arg.args:
            out += _linear_terms(func, a)
        return out
    if isinstance(arg, sympy.Mul):
        const, rest = [], []
        for f in arg.args:
            (rest if f.free_symbols else const).append(f)
        if len(rest) == 1:
            c = sympy.Mul(*const)
            return [c * t for t in _linear_terms(func, rest[0])]
    return [arg]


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
    angles = ring.angles
    for term in terms:
        if type(term) is sympy.Symbol:
            coeff, rest = sympy.S.One, term
        elif (type(term) is sympy.Mul and len(term.args) == 2 and term.args[0].is_Rational
              and type(term.args[1]) is sympy.Symbol):
            coeff, rest = term.args
        else:
            return None
        name = rest.name
        if name not in angles:
            return None
        # a sympy sum only for a repeated angle (sympy's flattened Add has none)
        coeffs[name] = coeffs[name] + coeff if name in coeffs else coeff
    return coeffs


def _extra_denominators(ring, expr, floats="error", memo=None, units=None):
    """Further division of each angle unit that the cos/sin arguments of ``expr`` need.

    Refuses a multiple of the resulting unit above :data:`MAX_MULTIPLE`
    before any ring with that unit is made.  ``memo``, a dict, receives the
    :func:`_linear_form` of every cos/sin node, for the walker (a node already in it
    is not read again); ``units``, a dict for ``ring`` only, the coefficients of each
    node's form in the ring's angle units (exact Fractions), so that a node shared by
    several expressions is converted once.
    """
    memo = memo if memo is not None else {}
    units = units if units is not None else {}
    extra = {a: 1 for a in ring.angles}
    forms = []
    for func in expr.atoms(*_TRIG):
        scaled = units.get(func)
        if scaled is None:
            form = memo.get(func)
            if form is None:
                form = memo[func] = _linear_form(ring, func, floats)
            scaled = units[func] = []
            for name, r in form[0].items():
                rd = r * ring.denominators[ring.angle_index(name)]
                scaled.append((name, Fraction(int(rd.p), int(rd.q))))
        forms.append((func, scaled))
        for name, q in scaled:
            if q.denominator != 1:
                extra[name] = extra[name] * q.denominator // _gcd(extra[name], q.denominator)
    limits = ring.limits
    for func, scaled in forms:
        terms = 1
        for name, q in scaled:
            e = extra[name]
            unit = ring.denominators[ring.angle_index(name)] * e
            m = abs(q * e)                  # the multiple of the unit: |r| * d * e
            if m > limits.max_multiple:
                hint = ""
                if floats == "exact" and func.has(FloatLiteral, sympy.Float):
                    hint = "; floats='exact' takes a float's binary value, floats='decimal' its decimal"
                raise SizeLimitError(
                    f"{_short(func)}: {_short(m)} times the angle unit "
                    f"{name if unit == 1 else f'{name}/{_short(unit)}'} is too large a multiple to "
                    f"expand (at most max_multiple = {limits.max_multiple}, see SizeLimits){hint}",
                    _short(func))
            terms *= int(m) + 1
        if terms > limits.max_terms:
            # each angle's multiple is within its limit, but cos of the combination
            # expands into the product of their expansions
            raise SizeLimitError(
                f"{_short(func)}: the expansion has up to {terms} terms (the product of |multiple| + 1 "
                f"over the angles), above the limit max_terms = {limits.max_terms} (see SizeLimits)",
                _short(func))
    return tuple(extra[a] for a in ring.angles)


def _gcd(a, b):
    while b:
        a, b = b, a % b
    return a


class _FinerUnits(Exception):
    """A cos/sin node of the fast walk of :func:`parse` that the general route must read."""


class _Walker:
    """One pass over a sympy tree, producing the canonical flint form."""

    def __init__(self, ring, floats, forms=None, memo=None, units_only=False):
        self.ring = ring
        self.ctx = ring.ctx
        self.floats = floats
        # units_only: the cos/sin nodes were not checked by _extra_denominators; a node
        # that needs a finer unit or passes the limits raises _FinerUnits (see parse)
        self.units_only = units_only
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
            one = acc = ctx.constant(1)
            limits = ring.limits
            for a in e.args:
                x = self.walk(a)
                check_product(limits, acc, x, e)
                # the first factor is the product (1 times a canonical form is that form)
                acc = x if acc is one else ring._reduce(acc * x)
            return acc
        if isinstance(e, sympy.Pow):
            return self._power(e)
        if isinstance(e, _TRIG):
            return self._trig(e)
        if isinstance(e, sympy.Function) or isinstance(e, sympy.core.function.Application):
            name = getattr(e.func, "__name__", str(e.func))
            raise TrigParseError(
                f"{_short(e)} is not a polynomial in cos/sin: the function {name} is not supported", e)
        if e.has(sympy.zoo):
            raise TrigParseError(f"{_short(e)}: division by zero (sympy's zoo)", e)
        if e.is_number:
            raise TrigParseError(f"{_short(e)} is not an exact rational number", e)
        raise TrigParseError(
            f"{_short(e)} ({type(e).__name__}) is not part of a trigonometric polynomial", e)

    def _float(self, e):
        if self.floats == "error":
            raise _float_refused(e)
        f = _float_value(e, self.floats, self.ring.limits)
        return flint.fmpq(f.numerator, f.denominator)

    def _power(self, e):
        base, exp = e.args
        if not exp.is_Integer:
            raise TrigParseError(f"{_short(e)}: the exponent {_short(exp)} is not an integer", e)
        n = int(exp)
        limits = self.ring.limits
        if base.is_Rational:
            from trigfactor.core.limits import number_digits
            if abs(n) * number_digits(base) > limits.max_digits:
                raise SizeLimitError(
                    f"{_short(e)}: a number of about {abs(n) * number_digits(base)} digits, above "
                    f"the limit max_digits = {limits.max_digits} (see SizeLimits)", _short(e))
        elif abs(n) > limits.max_exponent:
            raise SizeLimitError(
                f"{_short(e)}: the exponent {abs(n)} is above the limit max_exponent = "
                f"{limits.max_exponent} (see SizeLimits)", _short(e))
        if n < 0:
            if base.is_Rational and base != 0:
                b = flint.fmpq(int(base.p), int(base.q))
                return self.ctx.constant(b ** n)
            if base == 0:
                raise TrigParseError(f"{_short(e)}: division by zero", e)
            if base.has(FloatLiteral):
                # a float literal sympy could not evaluate, as in 1/0.5
                b = self.walk(base)
                if b.is_constant() and not b.is_zero():
                    return self.ctx.constant(b.leading_coefficient() ** n)
                if b.is_zero():
                    raise TrigParseError(f"{_short(e)}: division by zero", e)
            raise TrigParseError(
                f"{_short(e)}: division by the non-constant {_short(base)} is not a trig polynomial", e)
        return bounded_power(self.walk(base), n, self.ctx.constant(1), self.ring._reduce,
                             limits, e)

    def _trig(self, e):
        ring = self.ring
        form = self.forms.get(e)
        if form is None:
            form = self.forms[e] = _linear_form(ring, e, self.floats)
        coeffs, quarter = form
        m = []
        for a, d in zip(ring.angles, ring.denominators):
            r = coeffs.get(a, 0) * d
            m.append(int(r))
            if self.units_only and r != m[-1]:
                raise _FinerUnits(e)
        if self.units_only:
            # the checks of _extra_denominators (every unit integral here): the general
            # route raises their errors
            limits = ring.limits
            terms = 1
            for mk in m:
                if abs(mk) > limits.max_multiple:
                    raise _FinerUnits(e)
                terms *= abs(mk) + 1
            if terms > limits.max_terms:
                raise _FinerUnits(e)
        re, im = cis(ring, m)
        # cos(x + q*pi/2), sin(x + q*pi/2) for the constant part of the argument
        cos_v, sin_v = [(re, im), (-im, re), (-re, -im), (im, -re)][quarter]
        return cos_v if isinstance(e, sympy.cos) else sin_v
