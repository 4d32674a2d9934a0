"""Polynomial text: one exact parser and one formatter shared by every back-end.

A polynomial is a dict ``{exponent tuple: Fraction}``, no zero coefficients; its
insertion order is the order of the terms (a back-end's monomial order).  Text is read
by a recursive-descent parser over Python's grammar for ``+ - * / **`` and
parentheses, never by ``eval``.

>>> parse_poly("(ca - 1)**2 + sa**2/2", ["ca", "sa"])
{(2, 0): Fraction(1, 1), (1, 0): Fraction(-2, 1), (0, 0): Fraction(1, 1), (0, 2): Fraction(1, 2)}
"""

import keyword
import re
from fractions import Fraction

from trigfactor.errors import TrigParseError

__all__ = ["check_variables", "parse_poly", "format_poly", "to_sympy", "multiply_terms",
           "parse_polys"]

# insertion order is the order of the terms (a back-end's monomial order).

_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def check_variables(variables):
    """Validate variable names and return them as a tuple.

    Parameters
    ----------
    variables : sequence of str
        Distinct Python identifiers (not keywords), at least one.

    Returns
    -------
    tuple of str

    Raises
    ------
    TrigParseError
        A name is not an identifier, is repeated, or there are none.

    Examples
    --------
    >>> check_variables(["ca", "sa"])
    ('ca', 'sa')
    >>> check_variables(["x", "x"])
    Traceback (most recent call last):
    ...
    trigfactor.errors.TrigParseError: variable 'x' is listed twice in ('x', 'x')
    """
    if isinstance(variables, str):
        raise TrigParseError(f"variables must be a sequence of names, not the string "
                             f"{variables!r}", variables)
    names = tuple(variables)
    if not names:
        raise TrigParseError("at least one variable is needed, got none", variables)
    seen = set()
    for name in names:
        if not isinstance(name, str) or not _IDENT.match(name) or keyword.iskeyword(name):
            raise TrigParseError(f"variable names must be Python identifiers, not {name!r}",
                                 name)
        if name in seen:
            raise TrigParseError(f"variable {name!r} is listed twice in {names!r}", name)
        seen.add(name)
    return names


_TOKEN = re.compile(r"\s*(?:(?P<num>\d+(?![.\dA-Za-z_]))|(?P<name>[A-Za-z_][A-Za-z0-9_]*)"
                    r"|(?P<op>\*\*|[-+*/()]))")


def _add(a, b):
    out = dict(a)
    for m, c in b.items():
        c = out.get(m, 0) + c
        if c:
            out[m] = c
        else:
            out.pop(m, None)
    return out


def multiply_terms(a, b):
    """Product of two polynomials given as term dicts ``{exponents: Fraction}``.

    Parameters
    ----------
    a, b : dict
        Term dicts with exponent tuples of one length.

    Returns
    -------
    dict

    Examples
    --------
    >>> x_plus_1 = {(1,): Fraction(1), (0,): Fraction(1)}
    >>> x_minus_1 = {(1,): Fraction(1), (0,): Fraction(-1)}
    >>> multiply_terms(x_plus_1, x_minus_1)
    {(2,): Fraction(1, 1), (0,): Fraction(-1, 1)}
    """
    out = {}
    for ma, ca in a.items():
        for mb, cb in b.items():
            m = tuple(x + y for x, y in zip(ma, mb))
            c = out.get(m, 0) + ca * cb
            if c:
                out[m] = c
            else:
                out.pop(m, None)
    return out


def _power(a, k, n):
    result = {(0,) * n: Fraction(1)}
    while k:
        if k & 1:
            result = multiply_terms(result, a)
        k >>= 1
        if k:
            a = multiply_terms(a, a)
    return result


class _Parser:
    """Recursive descent over Python's grammar for +, -, *, /, ** and parentheses."""

    def __init__(self, text, variables):
        self.text = text
        self.index = {v: i for i, v in enumerate(variables)}
        self.n = len(variables)
        self.tokens = []
        pos = 0
        stripped = text.rstrip()
        while pos < len(stripped):
            m = _TOKEN.match(stripped, pos)
            if not m:
                self.fail(pos, self._hint(stripped[pos:].lstrip()))
            kind = m.lastgroup
            self.tokens.append((kind, m.group(kind), m.start(kind)))
            pos = m.end()
        self.tokens.append(("end", "", len(stripped)))
        self.i = 0

    @staticmethod
    def _hint(rest):
        if rest.startswith("^"):
            return "write powers as '**', not '^'"
        if re.match(r"\d*\.\d", rest) or re.match(r"\d+[eE]", rest):
            return "coefficients must be exact: write 3/2, not 1.5"
        return "unexpected character"

    def fail(self, pos, why):
        raise TrigParseError(f"cannot read polynomial {self.text!r} at position {pos}: {why}",
                             self.text)

    def peek(self):
        return self.tokens[self.i]

    def take(self):
        tok = self.tokens[self.i]
        self.i += 1
        return tok

    def const(self, c):
        return {(0,) * self.n: Fraction(c)} if c else {}

    def parse(self):
        result = self.expr()
        kind, value, pos = self.peek()
        if kind != "end":
            self.fail(pos, f"unexpected {value!r}")
        return result

    def expr(self):
        result = self.term()
        while self.peek()[1] in ("+", "-") and self.peek()[0] == "op":
            _, op, _ = self.take()
            rhs = self.term()
            if op == "-":
                rhs = {m: -c for m, c in rhs.items()}
            result = _add(result, rhs)
        return result

    def term(self):
        result = self.unary()
        while self.peek()[0] == "op" and self.peek()[1] in ("*", "/"):
            _, op, pos = self.take()
            rhs = self.unary()
            if op == "*":
                result = multiply_terms(result, rhs)
            else:
                c = self.constant_of(rhs, pos, "can only divide by a nonzero rational number")
                if c == 0:
                    self.fail(pos, "division by zero")
                result = {m: v / c for m, v in result.items()}
        return result

    def unary(self):
        kind, value, _ = self.peek()
        if kind == "op" and value in ("+", "-"):
            self.take()
            inner = self.unary()
            return inner if value == "+" else {m: -c for m, c in inner.items()}
        return self.power()

    def power(self):
        base = self.atom()
        kind, value, pos = self.peek()
        if kind == "op" and value == "**":
            self.take()
            exponent = self.unary()     # Python: -x**2 == -(x**2), x**-1 is an exponent -1
            k = self.constant_of(exponent, pos, "exponents must be integers")
            if k.denominator != 1 or k < 0:
                self.fail(pos, f"exponents must be nonnegative integers, not {k}")
            return _power(base, int(k), self.n)
        return base

    def atom(self):
        kind, value, pos = self.take()
        if kind == "num":
            return self.const(int(value))
        if kind == "name":
            if value not in self.index:
                self.fail(pos, f"{value!r} is not one of the variables "
                               f"{tuple(self.index)!r}")
            exps = [0] * self.n
            exps[self.index[value]] = 1
            return {tuple(exps): Fraction(1)}
        if kind == "op" and value == "(":
            inner = self.expr()
            kind, value, pos = self.take()
            if value != ")":
                self.fail(pos, "missing ')'")
            return inner
        self.fail(pos, f"unexpected {value!r}" if value else "unexpected end")

    def constant_of(self, terms, pos, why):
        zero = (0,) * self.n
        if any(m != zero for m in terms):
            self.fail(pos, why)
        return terms.get(zero, Fraction(0))


def parse_poly(poly, variables):
    """Read a polynomial with rational coefficients exactly, without ``eval``.

    Parameters
    ----------
    poly : str or sympy.Expr or int or Fraction
        Python/sympy syntax: numbers, the variables, ``+ - * /``, ``**`` with a
        nonnegative integer exponent, parentheses.  Division only by nonzero
        rational constants.  A sympy expression is read through ``str``.
    variables : sequence of str
        The variables, in the order of the exponent tuples.

    Returns
    -------
    dict
        ``{exponent tuple: Fraction}`` with no zero coefficient, terms in order of
        first appearance.  The zero polynomial is ``{}``.

    Raises
    ------
    TrigParseError
        The text is not such a polynomial in ``variables`` (the message names the
        position and the reason: unknown name, ``^`` for powers, a float...).

    Examples
    --------
    >>> parse_poly("x**2/3 - (x - y)*(x + y)", ["x", "y"])
    {(2, 0): Fraction(-2, 3), (0, 2): Fraction(1, 1)}
    >>> parse_poly("x^2", ["x"])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    trigfactor.errors.TrigParseError: ... position 1: write powers as '**', not '^'
    >>> parse_poly("cos(a)", ["ca"])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    trigfactor.errors.TrigParseError: ... 'cos' is not one of the variables ('ca',)
    """
    variables = check_variables(variables)
    if isinstance(poly, bool):
        raise TrigParseError(f"a polynomial is expected, not {poly!r}", poly)
    if isinstance(poly, (int, Fraction)):
        return {(0,) * len(variables): Fraction(poly)} if poly else {}
    if not isinstance(poly, str):
        if type(poly).__module__.split(".")[0] != "sympy":
            raise TrigParseError(f"a polynomial is expected as text or a sympy expression, "
                                 f"not {type(poly).__name__}", poly)
        poly = str(poly)
    return _Parser(poly, variables).parse()


def _coefficient_text(c):
    return str(c.numerator) if c.denominator == 1 else f"{c.numerator}/{c.denominator}"


def format_poly(terms, variables, *, power="**", times="*", spaced=True):
    """Write a term dict as exact polynomial text (the inverse of :func:`parse_poly`).

    Parameters
    ----------
    terms : dict
        ``{exponent tuple: Fraction or int}``; terms are written in its order.
    variables : sequence of str
        Names for the exponent positions.
    power, times : str, optional
        Power and product operators (``"^"`` gives Singular/Macaulay2 syntax).
    spaced : bool, optional
        Separate terms by ``" + "``/``" - "`` (else ``"+"``/``"-"``).

    Returns
    -------
    str
        ``"0"`` for the zero polynomial.  Coefficients are ``p/q``; with the
        defaults the text is sympy-parsable (``sympy.parse_expr`` with the
        variables in ``local_dict``) and ``parse_poly`` reads it back exactly.

    Examples
    --------
    >>> from fractions import Fraction
    >>> t = {(2, 1): Fraction(-2, 3), (1, 0): 1, (0, 0): -5}
    >>> format_poly(t, ["ca", "sb"])
    '-2/3*ca**2*sb + ca - 5'
    >>> format_poly(t, ["x(1)", "x(2)"], power="^", spaced=False)
    '-2/3*x(1)^2*x(2)+x(1)-5'
    >>> parse_poly(format_poly(t, ["ca", "sb"]), ["ca", "sb"]) == t
    True
    """
    parts = []
    for exps, c in terms.items():
        c = Fraction(c)
        if not c:
            continue
        mono = times.join(v if e == 1 else f"{v}{power}{e}"
                          for v, e in zip(variables, exps) if e)
        a = abs(c)
        if not mono:
            body = _coefficient_text(a)
        elif a == 1:
            body = mono
        else:
            body = _coefficient_text(a) + times + mono
        parts.append(("-" if c < 0 else "+", body))
    if not parts:
        return "0"
    plus, minus = (" + ", " - ") if spaced else ("+", "-")
    sign, body = parts[0]
    out = ["-" + body if sign == "-" else body]
    out += [(minus if s == "-" else plus) + b for s, b in parts[1:]]
    return "".join(out)


def to_sympy(poly, variables):
    """Polynomial text as a sympy expression, built exactly (no ``eval``, no name clashes).

    Variable names such as ``E``, ``I``, ``S`` or ``N`` become plain symbols,
    not sympy's constants.

    Parameters
    ----------
    poly : str
        As for :func:`parse_poly`.
    variables : sequence of str

    Returns
    -------
    sympy.Expr

    Examples
    --------
    >>> to_sympy("E**2 - 1/2", ["E"])
    E**2 - 1/2
    >>> to_sympy("E**2 - 1/2", ["E"]).subs("E", 1)
    1/2
    """
    import sympy

    names = check_variables(variables)
    symbols = [sympy.Symbol(v) for v in names]
    out = []
    for exps, c in parse_poly(poly, names).items():
        term = sympy.Rational(c.numerator, c.denominator)
        for s, e in zip(symbols, exps):
            if e:
                term *= s**e
        out.append(term)
    return sympy.Add(*out)


def parse_polys(polys, variables):
    """Parse a sequence of polynomial texts (one text alone is refused: it is a common slip)."""
    if isinstance(polys, str):
        raise TrigParseError(f"a sequence of polynomials is expected, not the string "
                             f"{polys!r}; wrap it in a list", polys)
    return [parse_poly(p, variables) for p in polys]
