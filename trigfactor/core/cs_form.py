"""The algebraic ``(c, s)`` representation: polynomials in ``c_k = cos u_k``, ``s_k = sin u_k``.

``to_cs`` prints the canonical form (degree at most one in every ``s_k``);
``from_cs`` reads any polynomial in the generators and the variables and
reduces it modulo the circle relations.
"""

from __future__ import annotations

import flint
import sympy

from trigfactor.core.grammar import _short, parse_text
from trigfactor.core.limits import DEFAULT_LIMITS
from trigfactor.core.scalars import as_fmpq
from trigfactor.errors import TrigParseError
from trigfactor.core.element import TrigPoly

__all__ = ["to_cs", "to_cs_text", "from_cs", "flint_to_sympy", "sympy_to_flint",
           "read_polynomial_text"]


def read_polynomial_text(text, names, *, what="polynomial", caret=False, limits=DEFAULT_LIMITS):
    """A sympy expression of polynomial text in ``names`` (by :mod:`trigfactor.core.grammar`).

    No function calls; a float literal is refused (these forms are exact), ``^``
    is a power when ``caret`` is set.  Sums of any length are read flat (the
    grammar does not recurse per ``+``).

    Examples
    --------
    >>> read_polynomial_text("c_x**2 + 2*s_x/3", ["s_x", "c_x"])
    c_x**2 + 2*s_x/3
    """
    def refuse(val, pos):
        raise TrigParseError(f"floating-point coefficient {val} in {_short(text)}; give exact "
                             "rationals", val)
    return parse_text(text, names={n: sympy.Symbol(n) for n in names}, floats=refuse,
                      caret=caret, limits=limits)


def flint_to_sympy(poly, names):
    """A flint polynomial as a sympy expression in Symbols ``names`` (flint generator order)."""
    syms = [sympy.Symbol(n) for n in names]
    terms = []
    for e, c in poly.to_dict().items():
        t = sympy.Rational(int(c.p), int(c.q))
        factors = [s ** k for s, k in zip(syms, e) if k]
        terms.append(sympy.Mul(t, *factors))
    return sympy.Add(*terms)


def coefficient_of(poly, i, k):
    """Coefficient of ``x_i**k`` in a flint polynomial, as a polynomial of the same context
    (free of ``x_i``).

    Examples
    --------
    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> coefficient_of(3*x**2*y + x**2 + y, 0, 2)
    3*y + 1
    """
    ctx = poly.context()
    data = {}
    for e, c in poly.to_dict().items():
        if int(e[i]) == k:
            e = list(e)
            e[i] = 0
            data[tuple(e)] = c
    return ctx.from_dict(data) if data else ctx.constant(0)


def sympy_to_flint(expr, ctx, what="polynomial"):
    """A sympy polynomial in the generator names of ``ctx`` as a flint polynomial, checking it is one."""
    names = ctx.names()
    syms = [sympy.Symbol(n) for n in names]
    try:
        poly = sympy.Poly(expr, *syms, domain="QQ")
    except (sympy.PolynomialError, sympy.GeneratorsNeeded, sympy.CoercionFailed) as exc:
        raise TrigParseError(f"{_short(expr)} is not a {what} in {list(names)} over Q: {_short(exc)}",
                             expr) from None
    data = {}
    for monom, coeff in poly.terms():
        q = sympy.Rational(coeff)
        data[tuple(monom)] = flint.fmpq(int(q.p), int(q.q))
    return ctx.from_dict(data) if data else ctx.constant(0)


def _names(ring, names):
    """Generator names in flint order, with optional per-angle renaming."""
    names = dict(names or {})
    out = []
    for a, (c, s) in zip(ring.angles, ring.cs_pairs):
        c2, s2 = names.get(a, (c, s))
        out += [s2, c2]
    return out + list(ring.variables)


def to_cs(p, names=None):
    """``p`` as a sympy polynomial in ``c_*``, ``s_*`` and the variables (canonical form)."""
    return flint_to_sympy(p._poly, _names(p.ring, names))


def to_cs_text(p):
    """The canonical ``(c, s)`` form as sympy-parsable text."""
    return str(to_cs(p))


def from_cs(ring, expr):
    """Element of ``ring`` from a polynomial in its ``c_*``/``s_*`` generators and variables."""
    if isinstance(expr, TrigPoly):
        ring.check_same(expr.ring)
        return expr
    q = as_fmpq(expr)
    if q is not None:
        return ring._element(ring.ctx.constant(q))
    if isinstance(expr, str):
        text = expr.strip()
        if not text:
            raise TrigParseError("empty input: expected a polynomial in the c/s generators", expr)
        expr = read_polynomial_text(text, ring.generator_names, limits=ring.limits)
    if not isinstance(expr, sympy.Expr):
        raise TrigParseError(f"cannot read {_short(expr)!r} as a polynomial", expr)
    if expr.has(sympy.Float):
        raise TrigParseError(f"floating-point coefficient in {_short(expr)}; give exact rationals", expr)
    unknown = {s.name for s in expr.free_symbols} - set(ring.generator_names)
    if unknown:
        raise TrigParseError(
            f"unknown symbols {sorted(unknown)} in {_short(expr)}; expected {list(ring.generator_names)}",
            expr)
    return ring.from_flint(sympy_to_flint(expr, ring.ctx, "polynomial"))
