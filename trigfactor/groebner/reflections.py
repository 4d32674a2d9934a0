"""Reflections: negating some generators (``s_a -> -s_a``, the angle ``a -> -a``).

Negating generators keeps every monomial, so it keeps every monomial order: it maps a
reduced Gröbner basis to one of the image ideal, each element up to the sign of its
leading coefficient.  :func:`reflection_between` finds such a map between two bases.
"""

__all__ = ["reflect", "reflection_between"]


def reflect(poly, flips):
    """``poly`` with the generators at the indices ``flips`` negated.

    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> reflect(x**2*y + x*y + 3, [0])
    x^2*y - x*y + 3
    """
    if not flips:
        return poly
    ctx = poly.context()
    images = list(ctx.gens())
    for i in flips:
        images[i] = -images[i]
    return poly.compose(*images, ctx=ctx)      # one C call (a loop over the terms: 2x slower)


def reflection_between(A, B, candidates):
    """Indices among ``candidates`` whose negation maps ``A`` onto ``B``, or ``None``.

    ``A`` and ``B`` are lists of polynomials of one context; the answer ``F`` (the one
    with fewest indices, then the smallest bitmask) has ``B[i] = lam_i * reflect(A[i], F)``
    for every ``i`` with nonzero rationals ``lam_i``.  Term by term that says
    ``B_e / A_e = lam (-1)**<F, e>``: the same supports, ratios ``+-r`` of one element's
    first ratio ``r``, and a parity equation ``<F, e + e0> = [ratio = -r]`` per term
    (``e0`` the first term), solved by trying the subsets of ``candidates``.

    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> reflection_between([x + y, y**2 - 1], [x - y, y**2 - 1], [0, 1])
    (0,)
    >>> reflection_between([x + y], [x + 2*y], [0, 1]) is None
    True
    """
    if len(A) != len(B):
        return None
    k = len(candidates)
    eqs = {}
    for g, h in zip(A, B):
        dg = dict(zip(g.monoms(), g.coeffs()))
        dh = dict(zip(h.monoms(), h.coeffs()))
        if dg.keys() != dh.keys():
            return None
        if not dg:
            continue
        e0 = next(iter(dg))
        r0 = dh[e0] / dg[e0]
        for e, c in dg.items():
            r = dh[e] / c
            if r == r0:
                bit = 0
            elif r == -r0:
                bit = 1
            else:
                return None
            v = 0
            for j, i in enumerate(candidates):
                if (e[i] + e0[i]) & 1:
                    v |= 1 << j
            if eqs.setdefault(v, bit) != bit:
                return None
    for m in sorted(range(1 << k), key=lambda m: (m.bit_count(), m)):
        if all((m & v).bit_count() & 1 == bit for v, bit in eqs.items()):
            return tuple(candidates[j] for j in range(k) if m >> j & 1)
    return None
