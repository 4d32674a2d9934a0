"""Exact rational scalars: the one conversion of a user's number to FLINT's ``fmpq``.

Every layer that accepts a rational constant (arithmetic, parsing, the
representations) converts it here, so that ``int``, ``Fraction``, FLINT's and
sympy's rationals are accepted alike and a float never slips through.
"""

from __future__ import annotations

from fractions import Fraction
from numbers import Integral

import flint

__all__ = ["as_fmpq"]


def as_fmpq(x: object) -> flint.fmpq | None:
    """An exact rational scalar as ``flint.fmpq``, or ``None`` when ``x`` is not one.

    Parameters
    ----------
    x : object
        ``bool``, any ``numbers.Integral``, ``Fraction``, ``flint.fmpz``/``fmpq`` or a
        ``sympy.Rational``.  Floats and everything else give ``None``.

    Returns
    -------
    flint.fmpq or None

    Examples
    --------
    >>> from fractions import Fraction
    >>> import sympy
    >>> as_fmpq(3), as_fmpq(Fraction(-1, 2)), as_fmpq(sympy.Rational(2, 3))
    (3, -1/2, 2/3)
    >>> as_fmpq(0.5) is None, as_fmpq("1") is None
    (True, True)
    """
    if isinstance(x, bool):
        return flint.fmpq(int(x))
    if isinstance(x, Integral):
        return flint.fmpq(int(x))
    if isinstance(x, Fraction):
        return flint.fmpq(x.numerator, x.denominator)
    if isinstance(x, (flint.fmpq, flint.fmpz)):
        return flint.fmpq(x)
    try:
        import sympy
    except ImportError:  # pragma: no cover - sympy is a dependency
        return None
    if isinstance(x, sympy.Rational):
        return flint.fmpq(int(x.p), int(x.q))
    return None
