"""The algebraic ``(c, s)`` representation: polynomials in ``c_k = cos u_k``, ``s_k = sin u_k``.

``to_cs`` prints the canonical form (degree at most one in every ``s_k``);
``from_cs`` reads any polynomial in the generators and the variables and
reduces it modulo the circle relations.
"""

from __future__ import annotations

import re

import flint
import sympy
from sympy.parsing.sympy_parser import parse_expr, standard_transformations

from trigfactor.core.scalars import as_fmpq
from trigfactor.errors import TrigParseError
from trigfactor.core.element import TrigPoly

__all__ = ["to_cs", "to_cs_text", "from_cs", "flint_to_sympy", "sympy_to_flint", "parse_long_expr"]

_FLOAT_MANTISSA = re.compile(r"(?:\d+\.?\d*|\.\d+)[eE]\Z")


def parse_long_expr(text, local_dict, transformations=standard_transformations):
    """``parse_expr`` that also reads sums of thousands of terms.

    Python's compiler recurses once per ``+`` of a flat sum, so ``parse_expr``
    (and ``sympify``) fail with ``RecursionError`` beyond about 3000 terms --
    the size of the ``(c, s)`` or half-tangent text of a modest trig polynomial
    in four angles.  Long texts are split at their top-level ``+``/``-`` signs
    and read in chunks; short ones go to ``parse_expr`` unchanged.
    """
    if text.count("+") + text.count("-") < 400:
        return parse_expr(text, local_dict=local_dict, transformations=transformations)
    parts, depth, start, prev = [], 0, 0, ""
    for i, ch in enumerate(text):
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth -= 1
        elif ch in "+-" and depth == 0 and i > start and (prev.isalnum() or prev in "_)]."):
            word = re.search(r"[\w.]*\Z", text[start:i]).group(0)
            if not _FLOAT_MANTISSA.match(word):          # not the exponent of 1e-3
                parts.append(text[start:i])
                start = i
        if not ch.isspace():
            prev = ch
    parts.append(text[start:])
    chunks = ["".join(parts[k:k + 200]) for k in range(0, len(parts), 200)]
    return sympy.Add(*[parse_expr(chunk, local_dict=local_dict, transformations=transformations)
                       for chunk in chunks])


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
        raise TrigParseError(f"{expr} is not a {what} in {list(names)} over Q: {exc}", expr) from None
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
        local = {n: sympy.Symbol(n) for n in ring.generator_names}
        try:
            expr = parse_long_expr(text, local)
        except Exception as exc:
            raise TrigParseError(f"cannot read {text!r}: {exc}", text) from None
    if not isinstance(expr, sympy.Expr):
        raise TrigParseError(f"cannot read {expr!r} as a polynomial", expr)
    if expr.has(sympy.Float):
        raise TrigParseError(f"floating-point coefficient in {expr}; give exact rationals", expr)
    unknown = {s.name for s in expr.free_symbols} - set(ring.generator_names)
    if unknown:
        raise TrigParseError(
            f"unknown symbols {sorted(unknown)} in {expr}; expected {list(ring.generator_names)}", expr)
    return ring.from_flint(sympy_to_flint(expr, ring.ctx, "polynomial"))
