"""FLINT's multivariate factorization, with a route around python-flint's overflow.

python-flint 0.9's ``fmpz_mpoly.factor`` (and ``factor_squarefree``) sorts the
factors it found with a key that converts coefficients to C longs: two factors
with the same monomials and a coefficient of 2**62 or more, as in
``(x - 2**62)*(x + 2)``, raise ``OverflowError`` after FLINT has factored.
``fmpq_mpoly.factor`` does not have the problem, so on that error the same
polynomial is factored over Q and the factors are scaled back to primitive
integer polynomials; the result is the same factorization (checked by
multiplying it out).

Examples
--------
>>> import flint
>>> ctx = flint.fmpz_mpoly_ctx.get(("x", "y"), "lex")
>>> x, y = ctx.gens()
>>> c, facs = factor(2 * (x - 2**62) * (x + 2))
>>> c, sorted(str(f) for f, _ in facs)
(2, ['x + 2', 'x - 4611686018427387904'])
"""

from __future__ import annotations

import math

import flint

from trigfactor.errors import VerificationError

__all__ = ["factor", "factor_squarefree"]


def factor(poly):
    """``poly.factor()`` for an ``fmpz_mpoly`` or ``fmpq_mpoly``, also past python-flint's overflow."""
    try:
        return poly.factor()
    except OverflowError:
        return _over_q(poly, squarefree=False)


def factor_squarefree(poly):
    """``poly.factor_squarefree()``, also past python-flint's overflow (see the module docstring)."""
    try:
        return poly.factor_squarefree()
    except OverflowError:
        return _over_q(poly, squarefree=True)


def _over_q(poly, squarefree):
    if not isinstance(poly, flint.fmpz_mpoly):   # pragma: no cover - only fmpz_mpoly overflows
        raise OverflowError(f"python-flint overflowed factoring a {type(poly).__name__}")
    zctx = poly.context()
    qctx = flint.fmpq_mpoly_ctx.get(zctx.names(), zctx.ordering())
    q = qctx.from_dict({e: flint.fmpq(c) for e, c in poly.to_dict().items()})
    _, qfacs = q.factor_squarefree() if squarefree else q.factor()
    facs = []
    product = zctx.constant(1)
    for f, m in qfacs:
        items = f.to_dict().items()
        den = 1
        for _, c in items:
            den = den * int(c.q) // math.gcd(den, int(c.q))
        nums = {e: int(c.p) * (den // int(c.q)) for e, c in items}
        g = 0
        for v in nums.values():
            g = math.gcd(g, v)
        fz = zctx.from_dict({e: v // g for e, v in nums.items()})
        if fz.leading_coefficient() < 0:
            fz = -fz
        facs.append((fz, int(m)))
        product *= fz ** int(m)
    content, rem = divmod(poly.leading_coefficient(), product.leading_coefficient())
    if rem != 0 or product * content != poly:
        raise VerificationError("factorization over Q does not multiply back to the polynomial", poly)
    return flint.fmpz(content), facs
