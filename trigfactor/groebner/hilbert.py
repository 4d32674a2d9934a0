"""Hilbert series of monomial ideals, and a non-zero-divisor test built on them.

:func:`is_nonzerodivisor` proves ``I : h^oo = I`` without a saturation: for a homogeneous
ideal ``J`` and a homogeneous ``f`` of degree ``d``, the exact sequence
``0 -> ((J : f)/J)(-d) -> (S/J)(-d) -> S/J -> S/(J + f) -> 0`` gives
``HS(S/(J + f)) = (1 - t^d) HS(S/J) + t^d HS((J : f)/J)``, so ``f`` is a non-zero-divisor
modulo ``J`` exactly when ``HS(S/(J + f)) = (1 - t^d) HS(S/J)``; Hilbert series are read
off leading monomials.  With ``J`` the homogenisation of ``I`` and ``f`` that of ``h``,
``g h in I`` gives ``g^h f in J``, so ``g^h in J`` and ``g in I``: ``h`` is a
non-zero-divisor modulo ``I`` and ``I : h^oo = I``.  (The converse can fail through
components at infinity; the test then answers ``False`` and the caller saturates.)
On the GTZ leaf of issue 15's first hanging ideal the six saturations by leading
coefficients of degree up to 6 took 20 s; the six tests take 1 s.
"""

import operator

import flint

from trigfactor.groebner.contexts import check_deadline, fresh_name, working_context
from trigfactor.groebner.dimension import leading_exponents
from trigfactor.groebner.ideal_ops import gb, saturate

__all__ = ["hilbert_numerator", "minimal_monomials", "is_nonzerodivisor", "saturation"]


def minimal_monomials(ms):
    """The minimal elements (for divisibility) of the exponent tuples ``ms``, as a frozenset."""
    out = []
    le = operator.le
    for m in sorted(set(ms), key=sum):
        # (map over the C comparison: this test runs tens of thousands of times in the
        # Hilbert series of one non-zero-divisor test)
        for o in out:
            if all(map(le, o, m)):
                break
        else:
            out.append(m)
    return frozenset(out)


def hilbert_numerator(lead_exps, nvars):
    """``K(t)`` with Hilbert series ``K(t) / (1 - t)**nvars`` of ``Q[x]/M``, ``M`` the
    monomial ideal of the exponent tuples ``lead_exps``.

    Pivots on a variable ``x``: ``K(M) = K(M + <x>) + t K(M : x)`` (the exact sequence
    of multiplication by ``x``).

    Examples
    --------
    >>> print(hilbert_numerator([(2, 0), (1, 1)], 2))     # Q[x, y]/(x^2, x y): 1 + 2t + t^2 + ...
    x^3 + (-2)*x^2 + 1
    """
    t, one = flint.fmpz_poly([0, 1]), flint.fmpz_poly([1])
    memo = {}

    def K(M):
        got = memo.get(M)
        if got is not None:
            return got
        if not M:
            out = one
        elif any(sum(m) == 0 for m in M):
            out = flint.fmpz_poly([])
        elif all(sum(m) == 1 for m in M):
            out = (one - t) ** len(M)
        else:
            # the variable in the most nonlinear generators: both branches shrink fastest
            counts = [sum(1 for m in M if m[i] and sum(m) > 1) for i in range(nvars)]
            i = max(range(nvars), key=lambda j: counts[j])
            xi = tuple(int(j == i) for j in range(nvars))
            quot = minimal_monomials(m[:i] + (max(m[i] - 1, 0),) + m[i + 1:] for m in M)
            out = K(minimal_monomials(list(M) + [xi])) + t * K(quot)
        memo[M] = out
        return out

    return K(minimal_monomials(tuple(int(v) for v in m) for m in lead_exps))



def _homogenised(polys, hctx):
    out = []
    for p in polys:
        d = p.total_degree()
        out.append(hctx.from_dict({tuple(e) + (d - sum(e),): c
                                   for e, c in zip(p.monoms(), p.coeffs())}))
    return out


def is_nonzerodivisor(basis, h, ctx, deadline=None, memo=None):
    """Whether ``h`` is proved a non-zero-divisor modulo the ideal of ``basis`` (so that
    ``I : h^oo = I``); ``False`` means "not proved", never "a zero divisor".

    ``basis`` must be a Gröbner basis for a degree-compatible order (the engine's
    reduced grevlex bases are): its homogenisation then generates the homogenised ideal.
    ``memo`` (a dict) keeps the homogenised basis and its Hilbert numerator between calls
    with the same ``basis``.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> is_nonzerodivisor(gb([x*y - 1], ctx), x, ctx)
    True
    >>> is_nonzerodivisor(gb([x*y, y**2], ctx), x, ctx)       # x*y = 0 with y not in I
    False
    """
    if h.is_constant():
        return not h.is_zero()
    names = list(ctx.names())
    key = ("homogenised", tuple(id(g) for g in basis))
    hit = memo.get(key) if memo is not None else None
    if hit is None or any(a is not b for a, b in zip(hit[0], basis)):
        hctx = working_context(names + [fresh_name("_w", names)])
        J = _homogenised(basis, hctx)
        base = hilbert_numerator(leading_exponents(gb(J, hctx, deadline=deadline), hctx),
                                 hctx.nvars())
        hit = (list(basis), hctx, J, base)
        if memo is not None:
            memo[key] = hit
    _, hctx, J, base = hit
    check_deadline(deadline, "non-zero-divisor test")
    H = gb(J + _homogenised([h], hctx), hctx, deadline=deadline)
    num = hilbert_numerator(leading_exponents(H, hctx), hctx.nvars())
    one = flint.fmpz_poly([1])
    return num == base * (one - flint.fmpz_poly([0] * h.total_degree() + [1]))


def saturation(basis, h, ctx, deadline=None, memo=None):
    """``I : h^oo`` for the reduced grevlex ``basis`` of ``I``: ``basis`` itself (the same
    list) when :func:`is_nonzerodivisor` proves ``h`` a non-zero-divisor, else computed by
    :func:`~trigfactor.groebner.ideal_ops.saturate`.

    A linear ``h`` is saturated at once: Bayer's trick takes one basis, which is ``I``
    itself when ``h`` is a non-zero-divisor, 1.5-2x faster than the Hilbert series test
    (on the components of Eq. (1)).  ``memo`` as for :func:`is_nonzerodivisor`.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> I = gb([x*y - 1], ctx)
    >>> saturation(I, x**2, ctx) is I                 # proved: no basis computed
    True
    >>> saturation(gb([x*y, y**2], ctx), x, ctx)      # y is killed by a power of x
    [y]
    """
    if h.total_degree() != 1 and is_nonzerodivisor(basis, h, ctx, deadline, memo):
        return basis
    return saturate(basis, h, ctx, deadline)
