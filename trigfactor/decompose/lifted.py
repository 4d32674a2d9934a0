"""Fiber products of many blocks over one shared variable: graphs lifted from a pair.

The ``"blocks"`` strategy (:mod:`trigfactor.decompose.blocks`) adds blocks one at a
time.  With ``k`` identical chains sharing the frame length ``L`` (the ``k-chains``
linkages), every curve component of chains ``1..i`` found so far is a *graph* over a
block prime ``B`` of chain 1: ``K = B + <y - rho(x)>`` with ``x`` the coordinates of
``B`` and ``rho`` a polynomial map (a signed permutation of each circle's ``(c, s)``,
:mod:`trigfactor.decompose.graphs`).  This module uses that structure three times:

1. **Lifted graphs** (:func:`lifted_graphs`).  ``Q[x, y, z, v]/(K + Q)`` is
   ``Q[x, z, v]/(B + Q)`` (the ``y`` are eliminated by ``rho``), a ring isomorphism over
   ``Q[x, z, v]``.  So the minimal primes of ``K + Q`` are the ``K + R`` for the
   minimal primes ``R`` of the *pair* sum ``B + Q`` (chain 1 against the new chain),
   and when ``R`` is a graph ``z = sigma(x)`` over ``B``, ``K + R`` is the graph
   ``(y, z) = (rho, sigma)(x)`` over ``B``: prime, with a certificate over ``B``.  The
   pair sum is the same for every ``K`` over ``B`` (one decomposition per new block:
   :func:`~trigfactor.decompose.graphs.graph_components`, memoised), where the sums
   ``K + Q`` of chains ``1..i`` against chain ``i + 1`` each tried ``(16 i)**2``
   candidate maps in ``4 i + 5`` variables before.
2. **Families** (:func:`lifted_family`).  The graphs over ``B`` lifted from the
   complete graph families of the pair sums form one family over ``B`` and all the
   blocks ``Q_2..Q_i`` so far: the verification proves the radical of
   ``S = B + Q_2 + ... + Q_i`` equal to the intersection of its members by a degree
   count (:func:`~trigfactor.decompose.graphs.check_family`), instead of intersecting
   the ``4**(i-1)`` members (or one family per curve of the previous step).
3. **No redundancy test for fiber products of curves**: the variety of the sum
   ``P + Q`` of two prime curves dominant over the one variable ``v`` they share (``P``
   from the minimal list of the blocks so far, ``Q`` a minimal prime of the new block)
   lies on no component found from another sum, so those sums need no basis and no
   radical membership test against the components found so far (on the 4-chain: 580
   tests, 24 s of 45).

   Proof.  The fibres of a curve dominant over the ``v``-line are finite (a fibre is a
   proper closed subset of an irreducible curve), so every component ``W`` of
   ``V(P + Q)`` has dimension at most 1, and at least 1 (a hyperplane section of
   ``V(P) x V(Q)``, of dimension 2); its projection to the coordinates ``x`` of ``P``
   has finite fibres, so it is dense in the irreducible curve ``V(P)``, and likewise in
   ``V(Q)``.  A component ``K`` found from another sum ``P' + Q'`` contains ``P'`` and
   ``Q'``.  If ``V(P + Q)`` lay on ``V(K)``, the closure of the projection of ``W``
   would give ``V(P) ⊆ V(K ∩ Q[x]) ⊆ V(P')``, i.e. ``P' ⊆ P``, so ``P' = P`` (a minimal
   list), and ``Q' = Q`` in the same way: the same sum.

Examples
--------
>>> graph_base(None) is None, graph_base({"graph": {"base": [1], "names": ("x",),
...                                                  "maps": [], "family": None}})[1]
(True, ('x',))
"""

from __future__ import annotations

from trigfactor.decompose.graphs import graph_basis, graph_components
from trigfactor.groebner.ideal_ops import gb, keep_minimal, to_context, working_context

__all__ = ["graph_base", "lifted_graphs", "lifted_family", "dominant_over", "fixes_shared",
           "keep_minimal_primes"]


def graph_base(cert):
    """``(base, base_names, maps, family)`` of a graph certificate, ``None`` for another one.

    ``cert`` is the certificate the blocks strategy carries with a component: a graph
    ``{"graph": {"base", "names", "maps", "family"}}`` over ``base`` (a reduced basis in
    the context of ``names``), a chart certificate or ``None``.
    """
    g = cert.get("graph") if isinstance(cert, dict) else None
    if g is None:
        return None
    return g["base"], tuple(g["names"]), list(g["maps"]), g.get("family")


def dominant_over(K, kcert, names, v, curve_degree, deadline=None, memo=None):
    """Whether ``K`` (basis in the context of ``names``) is a curve dominant over ``v``.

    A graph over ``B`` is isomorphic to ``B`` over ``Q[v]`` (when ``v`` is a coordinate
    of ``B``): it is a dominant curve iff ``B`` is, and ``B``'s degree is memoised by
    shape (one block basis for all the graphs over it, instead of one each in more
    variables).  ``curve_degree`` is :func:`~trigfactor.decompose.graphs.curve_degree`.
    """
    base = graph_base(kcert)
    if base is not None and v in base[1]:
        return curve_degree(base[0], base[1], v, deadline, memo) is not None
    return curve_degree(K, tuple(names), v, deadline, memo) is not None


def fixes_shared(Q, v, names):
    """Whether the basis ``Q`` (context of ``names``) has a nonconstant element in ``v``
    alone (``L - 25``): ``V(Q)`` lies over finitely many values of ``v``.

    >>> ctx = working_context(["c", "L"]); c, L = ctx.gens()
    >>> fixes_shared([c, L - 25], "L", ("c", "L")), fixes_shared([c - L], "L", ("c", "L"))
    (True, False)
    """
    if v not in names:
        return False
    vi = list(names).index(v)
    return any(not q.is_constant() and all(d == 0 for i, d in enumerate(q.degrees()) if i != vi)
               for q in Q)


def lifted_family(old, Q, qnames, qshort, memo):
    """The family of the graphs lifted from a complete family ``old`` by the block
    prime ``Q`` (one dict for all of them, memoised in ``memo``), or ``None``.

    ``old`` is a family of :func:`~trigfactor.decompose.graphs.check_family` (keys
    ``P, pnames, Q, qnames, v, pshort, qshort`` and, for more than one block over
    ``P``, ``more``: further ``(Q, qnames, qshort)``).
    """
    if old is None:
        return None
    key = ("lifted family", id(old), id(Q))
    hit = memo.get(key)
    if hit is not None and hit[0] is old and hit[1] is Q:
        return hit[2]
    fam = dict(old, more=tuple(old.get("more", ())) + ((Q, tuple(qnames), qshort),))
    memo[key] = (old, Q, fam)
    return fam


def lifted_graphs(uctx, K, kcert, Q, qnames, qpairs, circles, v, deadline=None, memo=None,
                  qshort=None):
    """The minimal primes of ``K + Q`` lifted from the pair sum ``B + Q`` (module
    docstring), for ``K`` a graph over the block prime ``B`` (certificate ``kcert``).

    Parameters
    ----------
    uctx : flint.fmpq_mpoly_ctx
        The context of the sum.
    K : list of fmpq_mpoly
        A reduced grevlex basis (any context whose names are in ``uctx``).
    kcert : dict
        Its graph certificate over ``B`` (:func:`graph_base`).
    Q : list of fmpq_mpoly
        A prime of the new block, reduced basis in the context of ``qnames``.
    qpairs : list of (str, str)
        The ``(c, s)`` names of the angles of ``Q``.
    circles : list of (str, str)
        The ``(c, s)`` names of all the circles (those of ``B`` among them).
    v : str
        The one variable ``B`` and ``Q`` share.
    memo : dict, optional
        The run's memo (pair decompositions, degrees, families).
    qshort : list, optional
        Short generators of ``Q`` (kept in the family for the verification).

    Returns
    -------
    (list, bool) or None
        ``[(basis, 1, certificate)]`` for the graphs found and whether they are all the
        minimal primes of ``K + Q``; ``None`` when ``kcert`` is no graph over a prime
        sharing only ``v`` with ``Q``.

    Examples
    --------
    >>> def curve(names):                                  # cos = v on a circle
    ...     k = working_context(names); c, s, v = k.gens()
    ...     return gb([c - v, c**2 + s**2 - 1], k)
    >>> B, Q = curve(("c1", "s1", "v")), curve(("c3", "s3", "v"))
    >>> ctx = working_context(("c1", "s1", "c2", "s2", "c3", "s3", "v"))
    >>> c1, s1, c2, s2, c3, s3, v = ctx.gens()
    >>> K = gb([c1 - v, c1**2 + s1**2 - 1, c2 - c1, s2 + s1], ctx)
    >>> cert = {"graph": {"base": B, "names": ("c1", "s1", "v"), "maps": [c2 - c1, s2 + s1],
    ...                   "family": None}}
    >>> found, complete = lifted_graphs(ctx, K, cert, Q, ("c3", "s3", "v"), [("c3", "s3")],
    ...                                 [("c1", "s1"), ("c2", "s2"), ("c3", "s3")], "v")
    >>> complete, [str(G) for G, _, _ in found]
    (True, ['[c3 - v, s2 + s3, c2 - v, s1 - s3, c1 - v, s3^2 + v^2 - 1]', '[c3 - v, s2 - s3, c2 - v, s1 + s3, c1 - v, s3^2 + v^2 - 1]'])
    """
    memo = {} if memo is None else memo
    base = graph_base(kcert)
    if base is None:
        return None
    B, bnames, kmaps, old = base
    if v not in bnames or set(bnames) & set(qnames) != {v}:
        return None
    unames = uctx.names()
    pnames = tuple(n for n in unames if n in bnames or n in qnames)
    key = ("pair graphs", id(B), id(Q), pnames)
    hit = memo.get(key)
    if hit is None or hit[0] is not B or hit[1] is not Q:
        pctx = working_context(pnames)
        pix = {n: i for i, n in enumerate(pnames)}
        xp = [(pix[c], pix[s]) for c, s in circles if c in bnames and s in bnames]
        yp = [(pix[c], pix[s]) for c, s in qpairs]
        found, complete = graph_components(pctx, B, Q, bnames, qnames, xp, yp, v, deadline,
                                           memo=memo)
        hit = memo[key] = (B, Q, found, complete)
    _, _, found, complete = hit
    fam = lifted_family(old, Q, qnames, qshort, memo) if complete and old is not None \
        and old.get("P") is B else None
    # K is <B> + <kmaps> (a graph over B): the lifted graph's basis is built from B's by
    # renaming (graph_basis), not computed (16 bases in 13 variables on the 3-chain)
    # (one list each per ring: the renamings of B are memoised by its identity)
    Bu, Qimage = (_in_ring(X, uctx, memo) for X in (B, Q))   # Q: the renamed B
    kmaps = [to_context(m, uctx) for m in kmaps]
    out = []
    for _, maps in found:
        mR = [to_context(m, uctx) for m in maps]
        G = graph_basis(Bu, kmaps + mR, uctx, bnames, deadline, memo, target=Qimage)
        out.append((G, 1, {"graph": {"base": B, "names": bnames, "maps": kmaps + mR,
                                     "family": fam}}))
    return out, complete


def _in_ring(B, ctx, memo):
    """``B`` converted to ``ctx``, one list per basis and ring (memoised in ``memo``)."""
    key = ("in ring", id(B), ctx.names())
    hit = memo.get(key)
    if hit is None or hit[0] is not B:
        hit = memo[key] = (B, [to_context(p, ctx) for p in B])
    return hit[1]


def keep_minimal_primes(items, ctx):
    """:func:`~trigfactor.groebner.ideal_ops.keep_minimal` for *prime* ideals: the same
    list, with fewer containment tests.

    A prime ``P`` containing a prime ``Q`` has ``dim P <= dim Q``, with equality only
    for ``P = Q`` (dropped as a duplicate first, by its reduced basis): only kept items
    of larger dimension are tested (the 258 components of the 5-chain: 33,000 tests of
    curves against curves before, 4 s).

    >>> from trigfactor.groebner.ideal_ops import gb
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> X, Y, XY = gb([x], ctx), gb([y], ctx), gb([x, y], ctx)
    >>> keep_minimal_primes([(XY, 0), (X, 1), (Y, 1), (X, 1)], ctx)
    [([x], 1), ([y], 1)]
    """
    return keep_minimal(items, ctx, primes=True)
