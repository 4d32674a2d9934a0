"""Repeated exact normal forms modulo one ideal's grevlex basis: :class:`BasisReducer`.

:func:`trigfactor.groebner.reduction.reduce` converts the basis to FLINT's integers at
every call; :meth:`TrigIdeal.reduce <trigfactor.ideal.trig_ideal.TrigIdeal.reduce>`
keeps one :class:`BasisReducer` per ideal instead, so each normal form after the first
is one reduction in C.  The normal form modulo a Gröbner basis is unique: the answers
are those of the engine's reduction.
"""

from __future__ import annotations

import math

import flint

from trigfactor.groebner.reduction import integer_multiple

__all__ = ["BasisReducer"]


class BasisReducer:
    """Normal forms modulo a grevlex Gröbner basis, the basis converted to integers once.

    FLINT reduces integer polynomials only, up to a scalar
    (``reduction_primitive_part``).  As in the engine's reduction, the polynomial ``w -
    u`` is reduced instead of ``w`` (``u`` a fresh, least significant generator that no
    leading monomial divides): the coefficient of ``u`` in the remainder gives the scalar.

    Parameters
    ----------
    basis : sequence of flint.fmpq_mpoly
        A grevlex Gröbner basis for the generators of the polynomials' context, in their
        order (the ring order ``s_1, c_1, ..., variables``).
    ctx : flint.fmpq_mpoly_ctx
        The context of the polynomials reduced (and of the normal forms returned).

    Examples
    --------
    >>> import flint

from trigfactor.groebner.reduction import integer_multiple
    >>> from trigfactor.groebner.bases import groebner
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> nf = BasisReducer(groebner([x**2 + y**2 - 1, x - y], "grevlex"), ctx)
    >>> nf(3*x**2 + x), nf(x - y), nf(ctx.constant(5))
    (y + 3/2, 0, 5)
    """

    __slots__ = ("_ctx", "_ectx", "_n", "_unit", "_vec", "_u")

    def __init__(self, basis, ctx):
        names = tuple(ctx.names())
        u = "_u"
        while u in names:
            u = "_" + u
        self._ctx = ctx
        self._n = len(names)
        self._ectx = flint.fmpz_mpoly_ctx.get(names + (u,), "degrevlex")
        self._u = self._ectx.gen(self._n)
        # the basis's integer forms are those of the membership tests (memoised by
        # identity, so usually converted already), lifted by one compose each
        zctx = flint.fmpz_mpoly_ctx.get(names, "degrevlex")
        up = [self._ectx.gen(i) for i in range(self._n)]
        ints = [integer_multiple(g, zctx).compose(*up, ctx=self._ectx) for g in basis if not g.is_zero()]
        self._unit = any(w.is_constant() for w in ints)
        self._vec = flint.fmpz_mpoly_vec(ints, self._ectx) if ints else None

    def _integral(self, p):
        """``(den * p, den)`` in the integer context, ``den`` the lcm of the denominators."""
        terms = p.to_dict()
        den = 1
        for c in terms.values():
            q = int(c.q)
            if q != 1:
                den = den * q // math.gcd(den, q)
        return self._ectx.from_dict({tuple(e) + (0,): int(c * den) for e, c in terms.items()}), den

    def __call__(self, p):
        """The normal form of ``p`` (a polynomial of ``ctx``), exactly over Q."""
        ctx = self._ctx
        if p.is_zero() or self._unit:
            return ctx.from_dict({})
        if self._vec is None:
            return p
        w, den = self._integral(p)
        r = (w - self._u).reduction_primitive_part(self._vec)
        n = self._n
        uexp = (0,) * n + (1,)
        kappa = int(r[uexp])                 # r = (den * NF(p) - u) * (-kappa)
        scale = flint.fmpq(-1, kappa * den)
        return ctx.from_dict({tuple(e)[:n]: flint.fmpq(int(c)) * scale
                              for e, c in zip(r.monoms(), r.coeffs()) if tuple(e) != uexp})
