"""Text of a trig polynomial's multiple-angle form, written without building sympy objects.

``str(p)`` of a :class:`~trigfactor.TrigPoly` is, by definition, sympy's ``str`` of
``p.to_sympy()`` (what the documentation, the tests and the JSON reports show).  Building
that expression and running sympy's printer costs about 1 ms an element, most of it in
sympy's term ordering, and the analysis of a linkage prints a few hundred elements.
:func:`trig_str` writes the same text straight from the Fourier terms, for the elements
whose every non-constant frequency has a one-term coefficient (a rational times a monomial
in the variables: all the elements the analyses print); for others (``(L + 1)*cos(x)``,
where sympy keeps the sum as one factor) it returns sympy's text itself.

What sympy does with such an expression, and what is reproduced here:

* ``cos(-u)`` becomes ``cos(u)`` and ``sin(-u)`` becomes ``-sin(u)`` when sympy prefers
  ``-u`` (:func:`_flips`): more negative than positive coefficients, or as many and a
  negative coefficient on the angle whose name sorts first;
* the terms of a sum are ordered by their exponent vectors over the "generators" (the
  variables and the ``cos``/``sin`` factors) sorted by sympy's ``default_sort_key``,
  largest vector first (:func:`_generator_key`): variables by name, then every ``sin``,
  then every ``cos``; among one function, arguments in one angle before sums, one-angle
  arguments by name then coefficient, sums by their number of terms then their
  ``(name, coefficient)`` sequence;
* a positive constant and one negative one-factor term are printed constant first
  (``1 - cos(x)``), as sympy's ``as_ordered_terms`` special-cases;
* a product prints its sign, the numerator of its coefficient unless 1, its variables by
  name (``L**2``), its trig factor and ``/q`` for a denominator ``q``; an argument
  prints its terms by angle name (``phi/2 - psi/2``, ``3*a/2``).

``tests/test_printing.py`` compares the two texts on random elements (Hypothesis).

Examples
--------
>>> from trigfactor import TrigRing
>>> R = TrigRing(["psi", "phi"], ["L"])
>>> p = R("L**2*sin(psi - phi) - cos(psi)/2 + 1")
>>> trig_str(p)
'-L**2*sin(phi - psi) - cos(psi)/2 + 1'
>>> trig_str(p) == sympy_str(p)
True
"""

from __future__ import annotations

from fractions import Fraction

import sympy

import flint
from sympy.printing.str import StrPrinter

__all__ = ["trig_str", "sympy_str", "expr_str"]


class _Printer(StrPrinter):
    """sympy's ``str`` printer, with integers past Python's 4300-digit ``str`` limit
    printed by flint (the limit guards ``int(text)``, not our output)."""

    def _print_Integer(self, expr):
        return _int_text(expr.p)

    def _print_Rational(self, expr):
        if expr.q == 1:
            return _int_text(expr.p)
        return f"{_int_text(expr.p)}/{_int_text(expr.q)}"


_PRINTER = _Printer()


def _int_text(n):
    n = int(n)
    return str(n) if n.bit_length() < 10000 else str(flint.fmpz(n))


def expr_str(expr):
    """``str(expr)`` of a sympy expression, also with integers of more than 4300 digits.

    Examples
    --------
    >>> import sympy
    >>> len(expr_str(sympy.Integer(10)**5000 * sympy.Symbol("x")))
    5003
    """
    if not any(abs(int(a.p)).bit_length() >= 10000 or int(a.q).bit_length() >= 10000
               for a in expr.atoms(sympy.Rational)):
        return str(expr)
    return _PRINTER.doprint(expr)


def sympy_str(p):
    """sympy's ``str`` of ``p.to_sympy()``: the definition :func:`trig_str` reproduces."""
    return expr_str(p.to_sympy())


def trig_str(p):
    """``str(p.to_sympy())`` of a :class:`~trigfactor.TrigPoly` (see the module docstring)."""
    terms = _terms(p)
    if terms is None:
        return sympy_str(p)
    if not terms:
        return "0"
    if len(terms) == 1:
        return _term_text(terms[0])
    terms = _ordered(terms)
    parts = []
    for i, term in enumerate(terms):
        text = _term_text(term)
        negative = text.startswith("-")
        if negative:
            text = text[1:]
        if i == 0:
            parts.append("-" + text if negative else text)
        else:
            parts.append(("- " if negative else "+ ") + text)
    return " ".join(parts)


def _terms(p):
    """``[(coefficient, ((variable, exponent), ...), atom or None), ...]``, or None.

    ``atom`` is ``(which, ((angle, Fraction), ...))`` with the argument's terms by angle
    name, after sympy's sign choice; None when a non-constant frequency has a
    coefficient of several terms (sympy prints it as a parenthesised factor).
    """
    ring = p.ring
    variables = ring.variables
    out = []
    for (m, which), coef in p.fourier().items():
        monoms = coef.monoms()
        coeffs = coef.coeffs()
        # integers where they are integers (the usual unit 1): Python ints compare, print
        # and negate as the Fractions would, without a gcd per number
        nonzero = [(a, mk if dk == 1 else Fraction(mk, dk))
                   for a, mk, dk in zip(ring.angles, m, ring.denominators) if mk]
        if nonzero and len(monoms) != 1:
            return None
        atom = None
        sign = 1
        if nonzero:
            arg = tuple(sorted(nonzero))
            if _flips(arg):
                arg = tuple((a, -r) for a, r in arg)
                if which == "sin":
                    sign = -1
            atom = (which, arg)
        for e, c in zip(monoms, coeffs):
            powers = tuple(sorted((v, int(k)) for v, k in zip(variables, e) if k)) if variables else ()
            num, den = int(c.p), int(c.q)
            out.append((sign * (num if den == 1 else Fraction(num, den)), powers, atom))
    return out


def _flips(arg):
    """True when sympy rewrites ``f(u)`` as ``f(-u)`` (``Add.could_extract_minus_sign``).

    ``arg`` holds the terms of ``u`` by angle name.  One term: never (canonical
    frequencies are positive).  Several: when most coefficients are negative; on a tie,
    when ``u`` sorts before ``-u``, which is decided by the first term's coefficient.
    """
    if len(arg) == 1:
        return False
    negative = sum(1 for _, r in arg if r < 0)
    positive = len(arg) - negative
    if positive != negative:
        return negative > positive
    return arg[0][1] < 0


def _generator_key(gen):
    """sympy's ``default_sort_key`` order on the generators of a sum (see the module doc)."""
    if isinstance(gen, str):                   # a variable: Symbol, class key (2, 0)
        return (0, gen)
    which, arg = gen                           # sin: class key (4, 20); cos: (4, 21)
    rank = 0 if which == "sin" else 1
    if len(arg) == 1:                          # r*a sorts as the Symbol a, coefficient r
        return (1, rank, 0, arg[0][0], arg[0][1])
    return (1, rank, 1, len(arg), arg)         # an Add: class key (3, 1), after Symbols


def _ordered(terms):
    """The terms in the order sympy's ``Expr.as_ordered_terms`` prints a sum in."""
    if len(terms) == 2:
        const = [t for t in terms if not t[1] and t[2] is None]
        other = [t for t in terms if t[1] or t[2] is not None]
        if const and other:
            (c0, _, _), (c1, powers, atom) = const[0], other[0]
            # Add(Number, Mul(Number, x)): a positive number first, then the negative term
            if c0 > 0 and c1 < 0 and len(powers) + (atom is not None) == 1:
                return [const[0], other[0]]
    gens = set()
    for _, powers, atom in terms:
        gens.update(v for v, _ in powers)
        if atom is not None:
            gens.add(atom)
    gens = sorted(gens, key=_generator_key)
    index = {g: i for i, g in enumerate(gens)}

    def key(term):
        monom = [0] * len(gens)
        _, powers, atom = term
        for v, k in powers:
            monom[index[v]] = k
        if atom is not None:
            monom[index[atom]] = 1
        return tuple(-k for k in monom)         # largest exponent vector first

    return sorted(terms, key=key)


def _rational_text(r):
    return _int_text(r.numerator) if r.denominator == 1 else \
        f"{_int_text(r.numerator)}/{_int_text(r.denominator)}"


def _product_text(coeff, factors):
    """sympy's text of ``coeff * factors`` (factor texts in sympy's order, at least one)."""
    sign = "-" if coeff < 0 else ""
    coeff = abs(coeff)
    head = [_int_text(coeff.numerator)] if coeff.numerator != 1 else []
    text = sign + "*".join(head + factors)
    return text if coeff.denominator == 1 else f"{text}/{_int_text(coeff.denominator)}"


def _argument_text(arg):
    parts = []
    for i, (a, r) in enumerate(arg):
        text = _product_text(r, [a])
        if i == 0:
            parts.append(text)
        elif text.startswith("-"):
            parts.append("- " + text[1:])
        else:
            parts.append("+ " + text)
    return " ".join(parts)


def _term_text(term):
    coeff, powers, atom = term
    factors = [v if k == 1 else f"{v}**{k}" for v, k in powers]
    if atom is not None:
        factors.append(f"{atom[0]}({_argument_text(atom[1])})")
    if not factors:
        return _rational_text(coeff)
    return _product_text(coeff, factors)
