"""Documented size limits of the input a :class:`~trigfactor.TrigRing` accepts.

Hostile or mistyped input (``9**9**9``, ``cos(x)**1000000000``,
``cos(300*x + 300*y + 300*z)``) would otherwise run out of memory or time
before any answer could be checked.  Every limit below is checked *before* the
work it bounds, and going past one raises
:class:`~trigfactor.errors.SizeLimitError` naming the limit and its value.

The limits belong to a ring (``TrigRing(..., limits=SizeLimits(...))``); rings
derived from it by a change of angle units keep them.  The defaults are
generous for every computation this package finishes in reasonable time.

Examples
--------
>>> from trigfactor import TrigRing, SizeLimitError, SizeLimits
>>> R = TrigRing(["x"])
>>> R.limits.max_exponent
1000
>>> try:
...     R.parse("cos(x)**1000000000")
... except SizeLimitError as exc:
...     print(exc)
cos(x)**1000000000: the exponent 1000000000 is above the limit max_exponent = 1000 (see SizeLimits)
>>> small = TrigRing(["x"], limits=SizeLimits(max_exponent=10))
>>> print(small.parse("cos(x)**2"))
cos(2*x)/2 + 1/2
"""

from __future__ import annotations

from dataclasses import dataclass, fields

from trigfactor.errors import SizeLimitError

__all__ = ["SizeLimits", "DEFAULT_LIMITS", "check_product", "bounded_power", "number_digits",
           "short_text"]


@dataclass(frozen=True)
class SizeLimits:
    """Bounds on the size of parsed input (see the module docstring and ``docs/concepts.md``).

    Parameters
    ----------
    max_angles : int
        Angles of a ring.
    max_variables : int
        Ordinary variables of a ring.
    max_text : int
        Characters of one text input.
    max_depth : int
        Nesting depth of parentheses, function calls and ``**`` in one text.
    max_exponent : int
        Absolute value of an integer exponent of a non-constant base.
    max_multiple : int
        ``|m|`` of ``cos(m*u)``, ``u`` one angle unit, in each angle.
    max_terms : int
        Terms of a canonical form built while reading input: of ``cos``/``sin``
        of a combination of angles, counted as ``prod(|m_k| + 1)``, and of each
        product and power (bounded before it is formed).
    max_digits : int
        Decimal digits of a number built while reading input (a power of a
        constant, the exact value of a decimal literal such as ``1e999``).
    """

    max_angles: int = 64
    max_variables: int = 64
    max_text: int = 10_000_000
    max_depth: int = 100
    max_exponent: int = 1000
    max_multiple: int = 1000
    max_terms: int = 2_000_000
    max_digits: int = 100_000

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if not isinstance(v, int) or isinstance(v, bool) or v < 1:
                from trigfactor.errors import TrigParseError
                raise TrigParseError(f"SizeLimits.{f.name} must be a positive integer, not {v!r}", v)

    def exceeded(self, name: str, value: object, what: str) -> SizeLimitError:
        """The :class:`SizeLimitError` for ``value`` above limit ``name``, ``what`` naming the piece."""
        return SizeLimitError(
            f"{what}: {value} is above the limit {name} = {getattr(self, name)} (see SizeLimits)", what)


#: The limits of a ring made without ``limits=``.
DEFAULT_LIMITS = SizeLimits()


def short_text(e, width=120):
    """``str(e)``, cut in the middle when longer than ``width`` (a message never repeats a huge input).

    Examples
    --------
    >>> short_text("ab" * 100, width=10)
    'ababa...(200 characters)...babab'
    """
    text = str(e)
    return text if len(text) <= width else \
        f"{text[:width // 2]}...({len(text)} characters)...{text[-(width // 2):]}"


def number_digits(q):
    """Upper bound of the decimal digits of a rational (numerator or denominator) without printing it."""
    bits = max(abs(int(q.p)).bit_length(), int(q.q).bit_length())
    return bits * 30103 // 100000 + 1


def check_product(limits, a, b, what):
    """Refuse the product of two flint polynomials that could exceed ``limits.max_terms``.

    The bound is ``min(len(a) * len(b), box)``, ``box`` the number of monomials
    whose degree in each generator is at most the sum of the factors' degrees;
    it is computed from the factors alone, before the product.  ``what`` (any
    object; its text is cut) names the product in the message.
    """
    na, nb = len(a), len(b)
    if na * nb <= limits.max_terms:
        return
    box = 1
    for da, db in zip(a.degrees(), b.degrees()):
        box *= max(int(da), 0) + max(int(db), 0) + 1
        if box > limits.max_terms:
            break
    bound = min(na * nb, box)
    if bound > limits.max_terms:
        what = short_text(what)
        raise SizeLimitError(
            f"{what}: a product of {na} and {nb} terms may have up to {bound} terms, above the "
            f"limit max_terms = {limits.max_terms} (see SizeLimits)", what)


def bounded_power(base, n, one, reduce, limits, what):
    """``base**n`` by repeated squaring, each product reduced by ``reduce`` and checked by
    :func:`check_product` before it is formed (``one``: the ring's constant 1).

    Examples
    --------
    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x",), "lex")
    >>> x = ctx.gen(0)
    >>> bounded_power(x + 1, 3, ctx.constant(1), lambda p: p, DEFAULT_LIMITS, "(x + 1)**3")
    x^3 + 3*x^2 + 3*x + 1
    """
    result = one
    while n:
        if n & 1:
            check_product(limits, result, base, what)
            result = reduce(result * base)
        n >>= 1
        if n:
            check_product(limits, base, base, what)
            base = reduce(base * base)
    return result
