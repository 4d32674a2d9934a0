"""Short generator lists of reduced bases, for the search of the ``"blocks"`` strategy.

The search engine (:class:`~trigfactor.decompose.split.SplitEngine`) splits on factors of
its generators, so the sums of :mod:`trigfactor.decompose.blocks` are searched from a few
sparse generators of each summand rather than from whole reduced bases; the
verification multiplies those of a family (:func:`~trigfactor.decompose.graphs.check_family`).
"""

from trigfactor.groebner.ideal_ops import contains_all, dimension_of, gb, to_context, working_context

__all__ = ["short_generators", "short_indices"]


def short_generators(basis, names, memo=None):
    """A few elements of the reduced grevlex ``basis`` (context of ``names``) generating it.

    The search engine splits on factors of its generators, so a sum is searched from
    short generator lists: the sparsest elements first, each kept only when the ones
    kept before do not generate it, until they generate the whole basis.

    ``memo`` (a dict) remembers the choice by the basis' exponents and coefficients,
    which a positional renaming keeps: the second chain of a symmetric linkage is the
    first one renamed, and its components need no bases of their own.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> B = gb([x - y, y**2 - 1], ctx)
    >>> B, short_generators(B, ("x", "y"))       # a complete intersection: all of it
    ([x - y, y^2 - 1], [x - y, y^2 - 1])
    """
    ctx = working_context(names)
    basis = [to_context(p, ctx) for p in basis]
    if memo is None:
        return [basis[k] for k in short_indices(basis, ctx)]
    key = (len(names),) + tuple(tuple((e, str(c)) for e, c in zip(p.monoms(), p.coeffs()))
                                for p in basis)
    if key not in memo:
        memo[key] = short_indices(basis, ctx)
    return [basis[k] for k in memo[key]]


def short_indices(basis, ctx):
    """Positions in ``basis`` of the elements :func:`short_generators` keeps."""
    # fewer elements than the height generate no ideal of that height (Krull): the first
    # ones are kept without a basis each
    height = ctx.nvars() - dimension_of(basis, ctx) if basis else 0
    if len(basis) <= height:
        return list(range(len(basis)))  # a complete intersection: none is redundant
    kept, current = [], []
    order = sorted(range(len(basis)),
                   key=lambda k: (len(basis[k]), basis[k].total_degree(), str(basis[k])))
    for k in order:
        p = basis[k]
        if current and contains_all(current, [p], ctx):
            continue
        kept.append(k)
        if len(kept) < height:
            continue
        current = gb([basis[j] for j in kept], ctx)
        if len(current) == len(basis) and contains_all(current, basis, ctx):
            break
    return kept
