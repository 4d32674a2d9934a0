"""Krull dimension, independent sets and the vector-space dimension, from leading monomials.

Everything is read off the leading monomials of a known Gröbner basis (grevlex on the
context's generators in context order): no Gröbner basis is computed here.
"""

import flint

from trigfactor.errors import IdealError
from trigfactor.groebner.contexts import grevlex_of, is_unit
from trigfactor.groebner.reduction import leading_monomial

__all__ = ["leading_exponents", "independent_set", "dimension_of", "maximal_independent_set",
           "vector_space_dimension"]


def leading_exponents(basis, ctx, order=None):
    """Exponent tuples (context order) of the leading monomials of ``basis``.

    >>> from trigfactor.groebner.ideal_ops import gb, working_context
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> leading_exponents([x + y**2, y], ctx)
    [(0, 2), (0, 1)]
    """
    if order is None and ctx.ordering() == flint.Ordering.degrevlex:
        # (the first term FLINT stores; ``monoms()`` would build every exponent tuple)
        return [p.monomial(0) for p in basis if not p.is_zero()]
    order = order if order is not None else grevlex_of(ctx)
    return [leading_monomial(p, order) for p in basis if not p.is_zero()]


def independent_set(lead_exps, nvars, among=None):
    """A largest set of variable indices containing the support of no leading monomial.

    Its size is the Krull dimension of ``Q[x]/I`` when ``lead_exps`` are the leading
    monomials of a Gröbner basis of ``I``.  Variables of ``among`` (default: all)
    are tried, latest first, so the set prefers the least significant variables.

    >>> independent_set([(2, 0, 0), (0, 1, 1)], 3)
    (2,)
    >>> independent_set([(1, 0), (0, 1)], 2)
    ()
    """
    # supports and candidate sets as bit masks: "s is inside chosen" is one AND
    supports = []
    for m in lead_exps:
        bits = 0
        for i, e in enumerate(m):
            if e:
                bits |= 1 << i
        if not bits:
            return None                   # unit ideal
        supports.append(bits)
    supports = list(set(supports))
    cand = list(range(nvars)) if among is None else list(among)
    cand.reverse()
    # A variable in no leading monomial belongs to every largest set, and the first
    # largest set in the search's order is that of the others with these added: searching
    # only the others keeps the answer and removes the exponential cost of the free ones.
    held = 0
    for bits in supports:
        held |= bits
    free = 0
    for c in cand:
        if not held >> c & 1:
            free |= 1 << c
    cand = [c for c in cand if held >> c & 1]
    masks = [1 << c for c in cand]
    best_bits, best_len = 0, 0

    def dfs(start, chosen, size):
        nonlocal best_bits, best_len
        if size > best_len:
            best_bits, best_len = chosen, size
        if size + (len(cand) - start) <= best_len:
            return
        for pos in range(start, len(cand)):
            nxt = chosen | masks[pos]
            if all(s & ~nxt for s in supports):
                dfs(pos + 1, nxt, size + 1)

    dfs(0, 0, 0)
    best_bits |= free
    return tuple(i for i in range(best_bits.bit_length()) if best_bits >> i & 1)


def dimension_of(basis, ctx):
    """Krull dimension of ``Q[x]/I`` from a grevlex basis; ``-1`` for the unit ideal.

    >>> from trigfactor.groebner.ideal_ops import gb, working_context
    >>> ctx = working_context(["x", "y", "z"]); x, y, z = ctx.gens()
    >>> dimension_of(gb([x*y, x*z], ctx), ctx)
    2
    """
    if not basis:
        return ctx.nvars()
    if is_unit(basis):
        return -1
    return len(independent_set(leading_exponents(basis, ctx), ctx.nvars()))




def maximal_independent_set(basis, ctx):
    """Names of a largest set of generators independent modulo the ideal of ``basis``.

    ``S`` is independent when ``I ∩ Q[S] = 0``; a largest one has :func:`dimension_of`
    elements (:func:`independent_set` on the leading monomials of the grevlex basis).

    Raises
    ------
    IdealError
        For the unit ideal, which has no independent set.

    Examples
    --------
    >>> from trigfactor.groebner.ideal_ops import gb, working_context
    >>> ctx = working_context(["x", "y", "z"]); x, y, z = ctx.gens()
    >>> maximal_independent_set(gb([x*y, x*z], ctx), ctx)
    ('y', 'z')
    """
    if is_unit(basis):
        raise IdealError("the unit ideal has no independent set of variables", basis)
    found = independent_set(leading_exponents(basis, ctx), ctx.nvars())
    return tuple(ctx.names()[i] for i in found)


def vector_space_dimension(basis, ctx):
    """Dimension of ``Q[x] / I`` as a Q-vector space, for zero-dimensional ``I``.

    Counts the standard monomials of the grevlex basis ``basis``; ``0`` for the unit ideal.

    Raises
    ------
    IdealError
        The ideal is not zero-dimensional (the quotient is infinite-dimensional).

    Examples
    --------
    >>> from trigfactor.groebner.ideal_ops import gb, working_context
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> vector_space_dimension(gb([x**2 - 1, y**3 - x], ctx), ctx)
    6
    """
    if is_unit(basis):
        return 0
    lms = leading_exponents(basis, ctx)
    n = ctx.nvars()
    for i in range(n):
        if not any(m[i] and sum(m) == m[i] for m in lms):
            raise IdealError(
                f"the ideal is not zero-dimensional (no leading monomial is a power of "
                f"{ctx.names()[i]!r})", basis)
    return _count_standard(frozenset(lms), n, {})


def _count_standard(lms, n, memo):
    """Number of monomials in the first ``n`` variables outside the monomial
    ideal generated by ``lms`` (which must contain a power of each of them)."""
    if any(not any(m[:n]) for m in lms):
        return 0          # 1 is in the ideal
    if n == 0:
        return 1
    hit = memo.get((lms, n))
    if hit is not None:
        return hit
    last = n - 1
    bound = min(m[last] for m in lms if m[last] and not any(m[:last]))
    total = 0
    for k in range(bound):
        # Monomials x' * x_last^k outside the ideal: x' outside {m / x_last^k}
        # restricted to generators with exponent of x_last at most k.
        sub = frozenset(m[:last] + (0,) * (len(m) - last) for m in lms if m[last] <= k)
        total += _count_standard(sub, last, memo)
    memo[(lms, n)] = total
    return total
