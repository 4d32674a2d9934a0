"""Minimal primes block by block: the ``"blocks"`` strategy of :func:`trigfactor.decompose.dispatch.minimal_primes`.

When the generators of a circle ideal fall into groups that share no angle -- only
ordinary variables, like the two 4R chains of the paper's 8-link, which share the
frame length ``L`` -- each group is decomposed alone, in the ring of its own angles
and variables, and the results are combined.

Algorithm
---------
1. **Blocks** (:func:`~trigfactor.decompose.block_plan.plan_blocks`): generators are
   grouped by shared angles (:func:`~trigfactor.decompose.block_plan.angle_blocks`); a generator in the ordinary variables alone (``L - 25``)
   joins every group.  Fewer than two groups: the strategy does not apply.
2. **Each block in its own ring** ``Q[c, s of its angles, its variables]``, by the
   default engine (half-tangent charts), with the ordinary variables first (the search's
   cost depends on the order, its primes do not: they are brought back by their reduced
   bases).  Blocks that are equal up to a renaming of their angles (the two chains of a
   symmetric linkage) are decomposed once, and the tests on one block's primes hold for
   the others' (:func:`~trigfactor.decompose.sum_tests.block_origin`).  A prime
   of a block stays prime in the whole ring: adding the other circles and variables
   is a tensor product with a geometrically integral ring.
3. **Sums.**  With ``I = I_1 + I_2`` and ``I_k`` in disjoint angles,
   ``V(I) = U V(P + Q)`` over the minimal primes ``P`` of ``I_1`` and ``Q`` of ``I_2``,
   so the minimal primes of ``I`` are the minimal ones among the minimal primes of the
   sums ``P + Q``.  A sum is *not* prime in general, even in disjoint variables
   (``x**2 - 2`` and ``y**2 - 2``), so every sum is decomposed again.  Blocks are
   added one at a time.  Three cuts keep this cheap, each exact:

   * Krull's bound of the ideal combined so far (``N - r`` for ``r`` generators in
     ``N`` variables) is a lower bound on the dimension of its minimal primes, so sums
     (and search branches) of smaller dimension are dropped;
   * a sum whose variety lies on a component already found adds nothing: it contains
     the component's ideal, or (not radical) the component's generators are in its
     radical; found components prune the search of the next sums;
   * sums are taken in order of decreasing dimension, so large components come first;
   * a curve's sum with a component over a fixed value ``m(v) = 0`` lies on another
     sum when the curve's points over it lie on a component fixing ``v``
     (:func:`~trigfactor.decompose.sum_tests.points_on_fixed`).

   A sum that one fibre proves prime (:mod:`trigfactor.decompose.certify`, no
   saturation needed) is its own minimal prime, without a search.  A sum of which one
   side fixes ``v`` is decomposed from the other side's points over that value.
4. **Fiber products.**  A sum of two components that share exactly one variable
   ``v`` is a fiber product over ``v``.  When both are curves over ``v``, its
   components that are graphs of circle isometries (``psi_a = -phi_a``, ...) come
   first (:mod:`trigfactor.decompose.graphs`); when they account for the whole degree
   over ``Q(v)`` they are all its minimal primes, otherwise the rest is split as below.
   Other fiber products get a direct decomposition; when it takes more than
   ``fiber_budget`` seconds the sum is split by the irreducible (trig) factors ``F`` of
   ``Res_v(h_P, h_Q)``, where ``h_P`` and ``h_Q`` are elements of the projections of
   ``P`` and ``Q`` onto one angle each and ``v``.  The resultant lies in ``P + Q``, so
   every point of ``P + Q`` lies on some ``F = 0``: the minimal primes of ``P + Q``
   are among those of the ``P + Q + F``.
   From the third block on, the graphs of ``K + Q`` for ``K`` a graph over a block prime
   ``B`` are lifted from the pair sum ``B + Q`` (:mod:`trigfactor.decompose.lifted`).
5. **Minimal set**: components containing another are dropped.

The caller (:func:`trigfactor.decompose.dispatch.minimal_primes`) verifies the final list with
:func:`~trigfactor.decompose.dispatch.verify_minimal_primes` like every other strategy.

Examples
--------
>>> from trigfactor.groebner.ideal_ops import working_context
>>> ctx = working_context(["c1", "s1", "c2", "s2", "L"])
>>> c1, s1, c2, s2, L = ctx.gens()
>>> gens = [c1 - L, c2 - L, 4*L**2 - 1, c1**2 + s1**2 - 1, c2**2 + s2**2 - 1]
>>> plan = plan_blocks(ctx, [(0, 1), (2, 3)], gens)
>>> [b.equations for b in plan.blocks], [b.names for b in plan.blocks]
([(0, 2), (1, 2)], [('c1', 's1', 'L'), ('c2', 's2', 'L')])
>>> from trigfactor.decompose.dispatch import minimal_primes
>>> from trigfactor.factoring.circles import circle_factor_ideals
>>> found = blocks_minimal_primes(ctx, [(0, 1), (2, 3)], gens, decompose=minimal_primes,
...                               circle_factors=circle_factor_ideals)
>>> [c["dim"] for c in found]          # L = +-1/2, s1 = +-s2 with s2**2 = 3/4: 2 x 2
[0, 0, 0, 0]
"""

from __future__ import annotations

import time

from trigfactor.decompose.block_plan import plan_blocks
from trigfactor.decompose.certify import certified_prime
from trigfactor.decompose.chart_search import chart_primes
from trigfactor.decompose.curves import curve_from_fibers, last_curve
from trigfactor.decompose.lifted import (dominant_over, fixes_shared, keep_minimal_primes,
                                         lifted_graphs)
from trigfactor.decompose.graphs import curve_degree, graph_components
from trigfactor.groebner.ideal_ops import (basis_key, block_order, check_deadline, contains_all, dimension_of,
                                      keep_minimal,
                                      fresh_name, gb, is_unit,
                                      to_context, working_context)
from trigfactor.decompose.short_generators import short_generators
from trigfactor.decompose.sum_tests import on_variety, points_on_fixed
from trigfactor.errors import TimeoutExceeded, timeout_step

__all__ = ["FIBER_BUDGET", "blocks_minimal_primes"]

#: Seconds the direct decomposition of a fiber product ``P + Q`` (one shared variable)
#: gets before it is split by a resultant (see the module docstring), unless graphs were
#: found (then the rest is split at once).  Measured before the graphs: the direct search
#: won on the paper's Eq. (1) (0.3-0.5 s against 1.1 s split; wall time, so it has a margin
#: for loaded machines), the split everywhere it is slow: the triangular 8-link took 17.3 s
#: with 15 s here, 3 s with 1 s.
FIBER_BUDGET = 1.0


@timeout_step("blocks")
def blocks_minimal_primes(ctx, pairs, gens, deadline=None, stats=None, *, decompose,
                          circle_factors, plan=None, fiber_budget=FIBER_BUDGET, graphs=True,
                          progress=None, memo=None):
    """Minimal primes of a circle ideal that splits into blocks (see the module docstring).

    Parameters
    ----------
    ctx : flint.fmpq_mpoly_ctx
        The working context (``degrevlex``).
    pairs : sequence of (int, int)
        Generator indices of the circles.
    gens : sequence of fmpq_mpoly
        Generators in ``ctx`` (circle relations may be among them).
    deadline : float, optional
        :func:`time.monotonic` deadline; past it :class:`TimeoutExceeded` is raised.
    decompose : callable
        The dispatcher that decomposes one block,
        :func:`trigfactor.decompose.dispatch.minimal_primes` (passed in, not imported:
        a strategy does not import the layer that calls it).
    circle_factors : callable
        ``circle_factors(r, ctx, two_pairs, names)``: the generator lists of the trig
        factors of a polynomial ``r`` on two circles,
        :func:`trigfactor.factoring.circles.circle_factor_ideals` (the trig
        factorization stays out of the polynomial engine).
    stats : dict, optional
        Filled with counters and timings (``blocks``, ``same_blocks``, ``sums``,
        ``sums_skipped``, ``fiber_splits``, ``block_seconds``, ``sum_seconds`` and the
        search counters of the engine).
    plan : BlockPlan, optional
        From :func:`plan_blocks` (computed when not given).
    fiber_budget : float
        Seconds of direct decomposition a fiber product gets before the resultant split.
    graphs : bool
        Look for the components of a fiber product of two curves that are graphs of
        circle isometries first (:mod:`trigfactor.decompose.graphs`; default).  The
        tests turn it off to exercise the other paths on the same inputs.
    progress : callable, optional
        ``progress(message)`` after each block and each combination step.
    memo : dict, optional
        The run's memo of values that depend only on their arguments (chart images of
        filters, degrees and block bases of curves); the caller hands the same dict to
        the verification, which then does not compute them again.

    Returns
    -------
    list of dict
        ``{"basis": reduced grevlex basis in ctx, "dim": int}``, the minimal primes
        (unverified: the caller verifies).

    Raises
    ------
    ValueError
        The generators do not split into two blocks.
    TimeoutExceeded
        The deadline passed.
    """
    stats = {} if stats is None else stats
    say = progress or (lambda msg: None)
    plan = plan if plan is not None else plan_blocks(ctx, pairs, gens)
    if plan is None:
        raise ValueError("the generators do not split into two blocks of angles")
    names = ctx.names()
    for key in ("same_blocks", "sums", "sums_skipped", "fiber_splits"):
        stats.setdefault(key, 0)
    stats["blocks"] = len(plan.blocks)
    t0 = time.perf_counter()
    cache, parts = {}, []
    for blk in plan.blocks:
        comps = _block_primes(ctx, pairs, plan, blk, cache, deadline, stats, decompose,
                              {} if memo is None else memo)
        parts.append(comps)
        say(f"  equations {[i + 1 for i in blk.equations]}: {len(comps)} components")
        if not comps:
            stats["block_seconds"] = time.perf_counter() - t0
            return []                      # a block is the unit ideal: so is the whole
    stats["block_seconds"] = time.perf_counter() - t0
    t1 = time.perf_counter()
    first = plan.blocks[0]
    cur, cur_names, cur_eqs = parts[0], first.names, set(first.equations)
    cur_angles = set(first.angles)
    for k, (blk, comps) in enumerate(zip(plan.blocks[1:], parts[1:]), 2):
        unames = tuple(n for n in names if n in cur_names or n in blk.names)
        uctx = working_context(unames)
        shared = [n for n in cur_names if n in blk.names]
        cur_eqs |= set(blk.equations)
        cur_angles |= set(blk.angles)
        upairs = [(unames.index(names[pairs[a][0]]), unames.index(names[pairs[a][1]]))
                  for a in sorted(cur_angles)]
        # Krull: the minimal primes of the ideal combined so far have at least this dimension
        e = max(uctx.nvars() - len(cur_eqs) - len(upairs), 0)
        side = {"p": (cur_names, sorted(cur_angles - set(blk.angles))),
                "q": (blk.names, list(blk.angles))}
        cur = _combine(uctx, upairs, cur, comps, cur_names, blk.names, shared, e, side,
                       pairs, names, deadline, stats, fiber_budget, say, graphs,
                       {} if memo is None else memo, circle_factors=circle_factors)
        cur_names = unames
        say(f"  combined with group {k}: {len(cur)} components")
    stats["sum_seconds"] = time.perf_counter() - t1
    return _to_full(ctx, cur, bool(plan.free_angles))


# --------------------------------------------------------------------------- blocks


def _block_primes(ctx, pairs, plan, blk, cache, deadline, stats, decompose, memo):
    """Minimal primes of one block, as ``(basis in the block's context, dim)``, by the
    dispatcher ``decompose`` (:func:`~trigfactor.decompose.dispatch.minimal_primes`).

    The block is rewritten with its angles renamed by position (``_c0, _s0, ...``), so
    that blocks equal up to renaming share one decomposition (``cache``).  The run's
    ``memo`` records each prime's origin (:func:`~trigfactor.decompose.sum_tests.block_origin`):
    the tests on one block's primes hold for their renamings in the others.
    """
    names = ctx.names()
    taken = set(names)
    generic = list(blk.names)
    gpairs = []
    for j, k in enumerate(blk.angles):
        c, s = (fresh_name(f"_{x}{j}", taken) for x in ("c", "s"))
        generic[blk.names.index(names[pairs[k][0]])] = c
        generic[blk.names.index(names[pairs[k][1]])] = s
        gpairs.append((c, s))
    sub, gctx = working_context(blk.names), working_context(generic)
    # same positions in both contexts: the exponent vectors carry over unchanged
    polys = [gctx.from_dict(to_context(plan.equations[i], sub).to_dict()) for i in blk.equations]
    key = (tuple(generic), tuple(sorted(str(p) for p in polys)))
    if key in cache:
        stats["same_blocks"] += 1
    else:
        cache[key] = (len(cache), _decompose_block(polys, gpairs, gctx, deadline, stats,
                                                   decompose))
    number, primes = cache[key]
    out = [([sub.from_dict(p.to_dict()) for p in P], d, None) for P, d in primes]
    for i, (P, *_) in enumerate(out):
        # (the renaming keeps the position of every name, the shared variables' included)
        memo[("block origin", id(P))] = (P, (number, i))
    return out


def _decompose_block(polys, gpairs, gctx, deadline, stats, decompose):
    """``[(prime, dim)]`` of a block (generators ``polys`` in ``gctx``, circles ``gpairs``),
    in the order the dispatcher sorts them, decomposed with the ordinary variables first.

    The search's cost depends on the variable order, the minimal primes do not: each is
    brought back to ``gctx`` by its reduced basis there, and sorted as
    :func:`~trigfactor.decompose.dispatch.minimal_primes` sorts.  A 4R chain's block of
    the k-chains and of Eq. (1) through the public API (``L`` last): 31 ms, 18 ms with
    ``L`` first; the triangular 8-link's block takes 47 ms against 31, one step of a
    decomposition that takes seconds.
    """
    angles = {n for pair in gpairs for n in pair}
    names = gctx.names()
    order = [n for n in names if n not in angles] + [n for n in names if n in angles]
    fctx = working_context(order) if list(names) != order else gctx
    dec = decompose([to_context(p, fctx) for p in polys], gpairs, deadline=deadline,
                    verify=False)
    for name, value in dec.stats.items():
        if isinstance(value, (int, float)) and not name.endswith("seconds"):
            stats[name] = stats.get(name, 0) + value
    if fctx is gctx:
        return [(c.prime, c.dimension) for c in dec.components]
    comps = [(gb([to_context(p, gctx) for p in c.prime], gctx, deadline=deadline), c.dimension)
             for c in dec.components]
    return sorted(comps, key=lambda c: (-c[1], len(c[0]), [str(p) for p in c[0]]))


def _to_full(ctx, comps, certificates):
    """``{"basis", "dim"}`` dicts, with the chart certificates of the last sums if asked.

    The last block's ring holds the angles and variables no generator uses, so the
    combined ring is the working ring itself.  The verification proves a prime either
    by ``certify_prime`` or by its chart certificate: the first is much faster on the
    paper's Eq. (1) (0.05 s against 1 s for the six components), the second when an
    angle is free (no generator uses it: ``certify_prime`` then works over a field
    extension of twice the degree per free circle, 15 s against 0.1 s in the tests).
    """
    out = []
    for P, d, cert in comps:
        if P and P[0].context() is not ctx:
            P = [to_context(p, ctx) for p in P]
        c = {"basis": P, "dim": d}
        if cert is not None and "graph" in cert:
            g = cert["graph"]
            c["graph"] = dict(g, maps=[to_context(q, ctx) for q in g["maps"]])
        elif certificates and cert is not None and cert.get("chart") is not None \
                and cert["chart"].ctx is ctx:
            c.update(chart=cert["chart"], tbasis=cert["tbasis"])
        if cert is not None and cert.get("fiber") is not None:
            c["fiber"] = cert["fiber"]
        out.append(c)
    # the verification intersects neighbours first: components of like dimension together
    out.sort(key=lambda c: c["dim"])
    return out


# --------------------------------------------------------------------------- sums


@timeout_step("combining blocks")
def _combine(uctx, upairs, cur, comps, pnames, qnames, shared, e, side, pairs, names,
             deadline, stats, fiber_budget, say=None, graphs=True, images=None, *,
             circle_factors):
    """Minimal primes of ``I_cur + I_block`` from the components of both (in ``uctx``);
    ``say(message)`` after each sum decomposed; ``images`` is the run's memo."""
    say = say or (lambda msg: None)
    sums = []
    memo = {}
    images = {} if images is None else images
    # short generators of a summand, only for the sums that need a basis (the curves'
    # fiber products over v need none: 21 lists on the 3-chain, 9 of them used)
    shorts = {}

    def short(B, names):
        hit = shorts.get(id(B))
        if hit is None or hit[0] is not B:
            hit = shorts[id(B)] = (B, [to_context(p, uctx)
                                       for p in short_generators(B, names, memo)])
        return hit[1]
    # curves over the one shared variable v (a graph through its base; memoised)
    dom = lambda B, cert, bnames: len(shared) == 1 and dominant_over(
        B, cert, bnames, shared[0], curve_degree, deadline, images)
    qdoms = [dom(Q, None, qnames) for Q, *_ in comps]
    for P, dP, pcert in cur:
        pdom = dom(P, pcert, pnames)
        for (Q, dQ, *_), qdom in zip(comps, qdoms):
            if (pdom and fixes_shared(Q, shared[0], qnames) and dQ < e) \
                    or (qdom and fixes_shared(P, shared[0], pnames) and dP < e):
                # finitely many points of a curve over the v-line times V(Q): below Krull
                stats["sums_skipped"] += 1
                continue
            if (pdom and points_on_fixed(P, pnames, Q, qnames, cur, shared[0], deadline, images,
                                         pcert)) \
                    or (qdom and points_on_fixed(Q, qnames, P, pnames, comps, shared[0],
                                                  deadline, images)):
                stats["sums_skipped"] += 1
                continue
            if pdom and qdom:
                # a fiber product of two curves over the line of v: finite fibres and
                # cofinite images make it a curve; its basis waits until it is needed
                # (graphs that are all of it need none: 3.4 ms on the paper's Eq. (1))
                d, G = 1, None
            else:
                G = gb(short(P, pnames) + short(Q, qnames), uctx, deadline=deadline)
                if is_unit(G):
                    continue
                d = dimension_of(G, uctx)
            if d < e:
                stats["sums_skipped"] += 1          # below Krull's bound: no minimal prime
                continue
            sums.append((d, G, P, Q, pcert))
    sums.sort(key=lambda x: -x[0])
    found = []
    for k, (d, G, P, Q, pcert) in enumerate(sums, 1):
        check_deadline(deadline)
        # V(P + Q) lies on a component found (only one of at least its dimension can hold
        # it); a fiber product of two dominant curves (G not computed) lies on none found
        # from another sum: no test (proof in trigfactor.decompose.lifted, item 3)
        if G is not None and any(dK >= d and (contains_all(G, K, uctx)
                                              or on_variety(G, K, uctx, deadline))
                                 for K, dK, *_ in found):
            stats["sums_skipped"] += 1
            continue
        stats["sums"] += 1
        start, splits = time.perf_counter(), stats["fiber_splits"]
        # the search starts from the reduced basis of the sum: of the generator lists
        # tried (both bases, short ones) the least sensitive to the variable order
        new = _sum_primes(uctx, upairs, G, P, Q, pnames, qnames, shared, e, found, side,
                          pairs, names, deadline, stats, fiber_budget, images, graphs, memo,
                          lambda P=P, Q=Q: short(P, pnames) + short(Q, qnames),
                          circle_factors=circle_factors, pcert=pcert)
        found += new
        how = ", fiber product split by a resultant" if stats["fiber_splits"] > splits else ""
        say(f"    sum {k}/{len(sums)} (dimension {d}): {len(new)} "
            f"component{'' if len(new) == 1 else 's'} in {time.perf_counter() - start:.1f} s{how}")
    return keep_minimal_primes(found, uctx)      # all found are primes of the sums


def _sum_primes(uctx, upairs, G, P, Q, pnames, qnames, shared, e, known, side, pairs, names,
                deadline, stats, fiber_budget, images=None, use_graphs=True, shorts=None,
                gens=None, *, circle_factors, pcert=None):
    """Minimal primes (of dimension >= e) of the sum with reduced basis ``G`` (``None``:
    not computed yet, from ``gens()``, its generators, when needed); ``shorts`` is the memo of
    :func:`short_generators`; ``pcert`` is ``P``'s certificate (for lifted_graphs)."""
    fiber = len(shared) == 1 and side["p"][1] and side["q"][1]
    graphs = []
    lifted = incomplete = None
    if fiber and e <= 1 and use_graphs and pcert is not None:
        lifted = lifted_graphs(uctx, P, pcert, Q, qnames,
                               [(names[pairs[a][0]], names[pairs[a][1]]) for a in side["q"][1]],
                               [(names[c], names[s]) for c, s in pairs], shared[0], deadline,
                               images, short_generators(Q, qnames, shorts))
    if lifted is not None:
        graphs, complete = lifted
        stats["lifted_graphs"] = stats.get("lifted_graphs", 0) + len(graphs)
        if complete:
            return graphs
        known = list(known) + graphs
    elif fiber and e <= 1 and use_graphs:
        uix = {n: i for i, n in enumerate(uctx.names())}
        xp, yp = ([(uix[names[pairs[a][0]]], uix[names[pairs[a][1]]]) for a in side[k][1]]
                  for k in ("p", "q"))
        # (``images`` is the run's memo: chart images of filters, degrees of curves)
        graphs, complete = graph_components(uctx, P, Q, pnames, qnames, xp, yp, shared[0],
                                            deadline, memo=images)
        stats["graph_components"] = stats.get("graph_components", 0) + len(graphs)
        # the verification proves a graph prime through its base, and a complete family's
        # intersection by its count (decompose_graphs)
        # (with short generators of P and Q: the verification multiplies those of P + Q)
        # the same family when the graphs are not all of it: the verification counts the
        # other members' degrees with the graphs' (check_family), a "fiber" certificate
        family = {"P": P, "pnames": tuple(pnames), "Q": Q, "qnames": tuple(qnames),
                  "v": shared[0], "pshort": short_generators(P, pnames, shorts),
                  "qshort": short_generators(Q, qnames, shorts)} if graphs else None
        incomplete = None if complete else family
        graphs = [(Gr, 1, {"graph": {"base": P, "names": tuple(pnames), "maps": maps,
                                     "family": family if complete else None},
                           "fiber": incomplete})
                  for Gr, maps in graphs]
        if complete:
            return graphs
        known = list(known) + graphs
    fixed = None if graphs or not fiber else _over_fixed_values(
        uctx, upairs, P, Q, pnames, qnames, shared[0], e, known, side, pairs, names, deadline,
        stats, images)
    if fixed is not None:
        return fixed
    if G is None:
        G = gb(gens(), uctx, deadline=deadline)
    if not graphs and G and certified_prime(G, uctx, deadline, images, max_sets=1,
                                            fiber_tries=3, minimal_polynomials=False):
        # one fibre that is a field and the saturations: the sum is prime (the two L = 25
        # components of Eq. (1): 30-50 ms each by the chart search, ~5 ms so); no minimal
        # polynomials over Q(U), which may cost far more than the search
        stats["prime_sums"] = stats.get("prime_sums", 0) + 1
        return [(G, dimension_of(G, uctx), None)]
    if not fiber:
        return chart_primes(uctx, upairs, G, e, known, deadline, stats, images)
    if graphs:
        # two curves over v (the graph test checked it) whose fiber product is not all
        # graphs: the rest is what the split by a resultant and the curves from fibres
        # are for (on the triangular 8-link the chart search used up its budget, 1 s)
        count = None
        if incomplete is not None:
            # the degrees over Q(v) of the members found, against D_P D_Q (check_family)
            DP, DQ = (curve_degree(B, tuple(n), shared[0], deadline, images)
                      for B, n in ((P, pnames), (Q, qnames)))
            count = {"total": DP * DQ, "have": DP * len(graphs),
                     "keys": {basis_key(Gr) for Gr, *_ in graphs}}
        rest = _fiber_split(uctx, upairs, G, P, Q, pnames, qnames, shared[0], e, known, side,
                            pairs, names, deadline, stats, images, circle_factors, count)
        rest = [(B, d, dict(cert or {}, fiber=incomplete)) for B, d, cert in rest]
        return keep_minimal(graphs + rest, uctx)
    budget = time.monotonic() + fiber_budget
    try:
        return chart_primes(uctx, upairs, G, e, known,
                             budget if deadline is None else min(budget, deadline), stats, images)
    except TimeoutExceeded:
        if deadline is not None and time.monotonic() >= deadline:
            raise
    return _fiber_split(uctx, upairs, G, P, Q, pnames, qnames, shared[0], e, known, side,
                        pairs, names, deadline, stats, images, circle_factors)


def _over_fixed_values(uctx, upairs, P, Q, pnames, qnames, v, e, known, side, pairs, names,
                       deadline, stats, images):
    """Minimal primes of ``P + Q`` when exactly one side holds an element ``m(v)`` of the
    shared variable alone (``L - 25``), from the points of the other side over ``m = 0``;
    ``None`` otherwise.

    With ``m`` in ``P``, ``P + Q = P + (Q + <m>)`` and ``V(Q + <m>)`` is the union of the
    ``V(R)`` over the minimal primes ``R`` of ``Q + <m>`` (in ``Q``'s own ring, where they
    are points of a curve over ``v``): the minimal primes of ``P + Q`` are the minimal
    ones among those of the ``P + R``, each usually prime at once (one fibre,
    :func:`~trigfactor.decompose.certify.certify_prime`).  On the triangular 8-link the
    four sums of a chain's ``L = ±25`` component with the other chain's curve, not
    radical, took 85 ms each by the chart search (495 nodes).
    """
    fixed = [fixes_shared(B, v, n) for B, n in ((P, pnames), (Q, qnames))]
    if fixed[0] == fixed[1]:
        return None
    A, anames, B, bnames, bside = (P, pnames, Q, qnames, "q") if fixed[0] else \
        (Q, qnames, P, pnames, "p")
    vi = list(anames).index(v)
    m = next(a for a in A if not a.is_constant()
             and all(d == 0 for i, d in enumerate(a.degrees()) if i != vi))
    bctx = working_context(bnames)
    bpairs = [(bnames.index(names[pairs[a][0]]), bnames.index(names[pairs[a][1]]))
              for a in side[bside][1]]
    BR = gb([to_context(b, bctx) for b in B] + [to_context(m, bctx)], bctx, deadline=deadline)
    if is_unit(BR):
        return []
    stats["fixed_value_sums"] = stats.get("fixed_value_sums", 0) + 1
    Au = [to_context(a, uctx) for a in A]
    out = []
    for R, _, _ in chart_primes(bctx, bpairs, BR, 0, [], deadline, stats):
        T = gb(Au + [to_context(r, uctx) for r in R], uctx, deadline=deadline)
        d = -1 if is_unit(T) else dimension_of(T, uctx)
        if d < e or any(dK >= d and contains_all(T, K, uctx) for K, dK, *_ in list(known) + out):
            continue                       # below Krull's bound, or on a component known
        if certified_prime(T, uctx, deadline, images, max_sets=1, fiber_tries=3,
                           minimal_polynomials=False):
            out.append((T, d, None))
        else:
            out += chart_primes(uctx, upairs, T, e, list(known) + out, deadline, stats, images)
    return keep_minimal(out, uctx)


# --------------------------------------------------------------------------- fiber split


def _fiber_split(uctx, upairs, G, P, Q, pnames, qnames, v, e, known, side, pairs, names,
                 deadline, stats, images, circle_factors, count=None):
    """Minimal primes of the fiber product ``P + Q`` over ``v``, split by ``Res_v`` and its
    trig factors (``circle_factors``, see :func:`blocks_minimal_primes`).

    ``count`` (two prime curves over ``v`` with graphs found: ``total`` = ``D_P D_Q``,
    ``have`` = the degrees over ``Q(v)`` of the distinct primes found, by ``keys``) stops
    the split once the curves proved prime here fill the degree: they and the graphs are
    then all the minimal primes (:func:`~trigfactor.decompose.graphs.check_family`).  The
    factors that vanish on no component known yet come first: the triangular 8-link's
    first two factors gave its two graphs again (0.5 s), the third the curve missing.
    """
    a, b = side["p"][1][0], side["q"][1][0]           # the first angle of each side
    hp = _projection_element(P, pnames, [names[i] for i in pairs[a]] + [v], v, deadline)
    hq = _projection_element(Q, qnames, [names[i] for i in pairs[b]] + [v], v, deadline)
    if hp is None or hq is None:
        return chart_primes(uctx, upairs, G, e, known, deadline, stats, images)
    r = to_context(hp, uctx).resultant(to_context(hq, uctx), v)
    if r.is_zero():
        return chart_primes(uctx, upairs, G, e, known, deadline, stats, images)
    if r.is_constant():
        return []
    stats["fiber_splits"] += 1
    out = []
    factors = list(circle_factors(r, uctx, [pairs[a], pairs[b]], names))
    if count is not None:
        factors.sort(key=lambda extra: any(contains_all(K, extra, uctx) for K, *_ in known))
    for extra in factors:
        if count is not None and count["have"] == count["total"]:
            break                          # all found: the degrees add up
        check_deadline(deadline)
        if e == 1 and count is not None and last_curve(uctx, G, [(P, pnames), (Q, qnames)], v,
                                                       extra, known, out, count, deadline,
                                                       images):
            stats["fiber_curves"] = stats.get("fiber_curves", 0) + 1
            continue                       # the count is full: the loop ends
        H = gb(list(G) + extra, uctx, deadline=deadline)
        if is_unit(H) or dimension_of(H, uctx) < e:
            continue
        if any(contains_all(H, K, uctx) for K, *_ in list(known) + out):
            continue
        if e == 1:
            # Only curves are wanted: if H has one, of multiplicity one, its fibres give it
            # (decompose_curves; 0.3 s where the chart search took minutes to hours)
            C = curve_from_fibers(H, uctx, deadline)
            if C is not None and certified_prime(C, uctx, deadline, images):
                stats["fiber_curves"] = stats.get("fiber_curves", 0) + 1
                out.append((C, 1, None))
                if count is not None and basis_key(C) not in count["keys"]:
                    dC = curve_degree(C, tuple(uctx.names()), v, deadline, images)
                    if dC is None:
                        count = None       # (not a curve over v: no count)
                    else:
                        count["keys"].add(basis_key(C))
                        count["have"] += dC
                continue
        out += chart_primes(uctx, upairs, H, e, list(known) + out, deadline, stats, images)
    return keep_minimal(out, uctx)


def _projection_element(P, pnames, keep, v, deadline):
    """The sparsest element of ``P ∩ Q[keep]`` of positive degree in ``v``, or ``None``."""
    ctx = working_context(pnames)
    others = [n for n in pnames if n not in keep]
    order = block_order([others, [n for n in pnames if n in keep]]) if others else None
    E = gb([to_context(p, ctx) for p in P], ctx, order, deadline=deadline)
    idx = [pnames.index(n) for n in others]
    vi = pnames.index(v)
    cands = [p for p in E if all(p.degrees()[i] == 0 for i in idx) and p.degrees()[vi] > 0]
    return min(cands, key=len) if cands else None
