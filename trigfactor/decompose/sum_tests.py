"""Tests on a sum of block components that need no decomposition of it (the ``"blocks"``
strategy, :mod:`trigfactor.decompose.blocks`): whether its variety lies on a component
found (:func:`on_variety`, with the cheap negative :func:`outside_by_support` first), and
whether a curve's sum with a component over a fixed value of the shared variable lies on
another sum (:func:`points_on_fixed`).
"""

from trigfactor.decompose.lifted import fixes_shared, graph_base
from trigfactor.groebner.ideal_ops import (contains_all, gb, is_unit, leading_exponents,
                                           radical_contains, to_context, working_context)

__all__ = ["on_variety", "outside_by_support", "points_on_fixed", "block_origin"]


def points_on_fixed(P, pnames, Q, qnames, others, v, deadline, memo, pcert=None):
    """Whether the sum of the dominant curve ``P`` with ``Q``, which holds an element
    ``m(v)`` of the shared variable alone, lies on the sum of another ``P'`` of ``others``
    (same ring as ``P``, holding an element of ``v`` alone) with ``Q``: then it adds no
    minimal prime, and needs no basis.

    ``V(P + Q) = V(P + <m>) x V(Q)`` over the points ``m = 0``; if ``V(P + <m>)`` lies
    on ``V(P')`` (a test in ``P``'s ring), ``V(P + Q)`` lies on ``V(P' + Q)``, another sum,
    whose components are found or proved not minimal (below Krull's bound, or on a
    component found) -- never by this test, as ``P'`` is no dominant curve.  On the
    paper's Eq. (1): a chain's curve over ``L = ±25`` lies on its ``L = ±25`` component
    (4 sums with bases and radical tests in 9 variables before).

    When ``P`` is a graph ``B + <y - r(x)>`` over a block prime ``B`` (its certificate
    ``pcert``, :func:`~trigfactor.decompose.lifted.graph_base`), the test runs in ``B``'s
    ring: ``y -> r(x)`` maps ``Q[x, y, v]/(P + <m>)`` onto ``Q[x, v]/(B + <m>)``, so
    ``P'`` lies in the radical of ``P + <m>`` iff ``P'(x, r(x))`` lies in that of
    ``B + <m>`` (the 3-chain's 8 tests of graphs: 0.8 ms each in 9 variables).
    ``memo`` is the run's: answers by ``P``, ``m`` and ``others`` (identities), and by
    the block origins of them all (:func:`block_origin`).
    """
    vi = list(qnames).index(v)
    m = next((q for q in Q if not q.is_constant()
              and all(d == 0 for i, d in enumerate(q.degrees()) if i != vi)), None)
    if m is None:
        return False
    against = [K for K, *_ in others]
    key = ("points on fixed", id(P), str(m))
    hit = memo.get(key)
    if hit is not None and hit[0] is P and len(hit[1]) == len(against) \
            and all(a is b for a, b in zip(hit[1], against)):
        return hit[2]
    # the same test on a renamed block prime against its own block's primes
    origins = [block_origin(K, memo) for K in [P] + against]
    shape = None if None in origins else ("points on fixed by origin", str(m), tuple(origins))
    if shape is not None and shape in memo:
        memo[key] = (P, against, memo[shape])
        return memo[shape]
    base = graph_base(pcert)
    images = None if base is None or v not in base[1] else _graph_images(base[2], pnames,
                                                                         base[1])
    pctx = working_context(pnames)
    if images is not None:
        B, bnames, _, _ = base
        hctx = working_context(bnames)

        def into(K):
            return [to_context(to_context(k, pctx).compose(*images), hctx) for k in K]
        # (B + <m> once per base and value: the graphs over B share it)
        hkey = ("points over", id(B), str(m))
        hit = memo.get(hkey)
        if hit is None or hit[0] is not B:
            hit = memo[hkey] = (B, gb([to_context(b, hctx) for b in B] + [to_context(m, hctx)],
                                      hctx, deadline=deadline))
        H = hit[1]
    else:
        hctx = pctx

        def into(K):
            return [to_context(k, hctx) for k in K]
        H = gb([to_context(p, hctx) for p in P] + [to_context(m, hctx)], hctx, deadline=deadline)
    # a K over other values of v (its element in v alone coprime to m) misses V(H)
    # entirely: no radical membership test (Rabinowitsch's, 1 ms, for L + 25 against
    # the points over L = 25 on Eq. (1))
    found = is_unit(H) or any(
        fixes_shared(K, v, pnames) and not _apart(K, m, v, pnames)
        and (contains_all(H, Ku, hctx) or on_variety(H, Ku, hctx, deadline))
        for K, *_ in others if K is not P
        for Ku in [into(K)])
    memo[key] = (P, against, found)
    if shape is not None:
        memo[shape] = found
    return found


def block_origin(P, memo):
    """``(block decomposition, position)`` of a block prime recorded in the run's ``memo``
    (:mod:`trigfactor.decompose.blocks`), ``None`` for another basis.

    Block primes of one origin are renamings of one another that keep the position of
    every name (and the shared variables themselves), so a test on one block's primes
    and a value of the shared variable holds for the other block's.

    >>> block_origin([], {}) is None
    True
    """
    hit = memo.get(("block origin", id(P)))
    return hit[1] if hit is not None and hit[0] is P else None


def _graph_images(maps, pnames, bnames):
    """Images of the generators of ``pnames``'s ring under ``y -> r(x)`` for the maps
    ``y - r(x)`` of a graph over a base in ``bnames`` (the others map to themselves);
    ``None`` unless every generator outside ``bnames`` is such a ``y``."""
    pctx = working_context(pnames)
    g = pctx.gens()
    images, outside = list(g), {i for i, n in enumerate(pnames) if n not in bnames}
    for q in maps:
        q = to_context(q, pctx)
        ys = [i for i, d in enumerate(q.degrees()) if d and i in outside]
        if len(ys) != 1 or (g[ys[0]] - q).degrees()[ys[0]] != 0:
            return None
        images[ys[0]] = g[ys[0]] - q
        outside.discard(ys[0])
    return None if outside else images


def _apart(K, m, v, names):
    """Whether the basis ``K`` (context of ``names``) holds an element in ``v`` alone that
    is coprime to ``m`` (in ``v`` alone too): then ``V(K)`` and ``V(m)`` are disjoint.

    >>> ctx = working_context(["c", "L"]); c, L = ctx.gens()
    >>> _apart([c, L + 25], L - 25, "L", ("c", "L")), _apart([c, L**2 - 625], L - 25, "L", ("c", "L"))
    (True, False)
    """
    vi = list(names).index(v)
    univariate = working_context([v])
    mv = to_context(m, univariate)
    return any(not k.is_constant()
               and all(d == 0 for i, d in enumerate(k.degrees()) if i != vi)
               and to_context(k, univariate).gcd(mv).is_constant() for k in K)


def on_variety(G, K, ctx, deadline):
    """Whether ``V(G)`` lies in ``V(K)``: every element of ``K`` in the radical of ``G``
    (``G`` a reduced grevlex basis).

    On the paper's Eq. (1) the sums of a chain's curve with the other chain's ``L = 25``
    component lie on the component ``L = 25`` of both chains, but are not radical: the
    ideal containment that comes first does not see it.  A small power of each generator
    in the sum usually shows it (0.1 ms); Rabinowitsch's test decides otherwise (5 ms).

    Most answers are no, and most of those are seen first without a basis: an element of
    ``K`` whose variables hold no leading monomial of ``G`` is outside the radical
    (:func:`outside_by_support`; the big sum of Eq. (1) against ``L = 25`` took two
    Rabinowitsch bases, 9 ms, for ``L + 25`` and ``L - 25``).
    """
    if G and not is_unit(G):
        # (the supports of G's leading monomials once, not once per element of K)
        leads = [{i for i, d in enumerate(e) if d} for e in leading_exponents(G, ctx)]
        if any(outside_by_support(G, k, ctx, leads) for k in K):
            return False
    return all(radical_contains(G, k, ctx, deadline) for k in K)


def outside_by_support(G, f, ctx, leads=None):
    """True when the nonzero ``f`` is provably outside the radical of the proper ideal with
    Gröbner basis ``G``: its variables ``U`` support no leading monomial of ``G``
    (``leads``: the supports of those, when the caller has them).

    Then ``<G> ∩ Q[U] = 0`` (the leading monomial of a nonzero element of it would be a
    multiple of a leading monomial of ``G``, hence in ``Q[U]``), so no power of ``f`` in
    ``Q[U]`` lies in ``<G>``.  A constant ``f`` is the case ``U = {}``.

    >>> ctx = working_context(["x", "y", "L"]); x, y, L = ctx.gens()
    >>> G = gb([x**2 - L, y - x], ctx)
    >>> outside_by_support(G, L + 1, ctx), outside_by_support(G, x*L, ctx)
    (True, False)
    """
    if f.is_zero() or not G or is_unit(G):
        return False
    support = {i for i, d in enumerate(f.degrees()) if d}
    if leads is None:
        leads = [{i for i, d in enumerate(e) if d} for e in leading_exponents(G, ctx)]
    return all(not lead <= support for lead in leads)
