"""Minimal primes and primary decomposition of circle ideals over Q.

A *circle ideal* is an ideal of ``Q[x_1..x_n]`` (python-flint ``fmpq_mpoly``)
that contains the circle relations ``c_k**2 + s_k**2 - 1`` of declared pairs
``(c_k, s_k)``; the other generators are ordinary variables.  It is the
algebraic form of a system of trigonometric polynomial equations.

Strategies
----------
``"halftangent"`` (default for circle ideals)
    The ``2**n`` half-tangent charts (:mod:`trigfactor.decompose.charts`): in the
    chart where every angle has a finite ``t_k = tan(θ_k/2)`` the system is
    polynomial in ``t`` with no circle relations (half as many variables); the
    other charts fix some angles at ``θ_k = π``.  Each chart is decomposed by the
    factor-first engine (:class:`trigfactor.decompose.split.SplitEngine`: FLINT
    factorisation, resultants, Gröbner bases, GTZ finish), each chart prime is
    lifted to the prime of its closure, and closures that contain another
    component are dropped.
``"gtz"``
    The same engine directly on the ``(c, s)`` ideal (no charts).
``"blocks"``
    For generators that fall into groups sharing no angle (only ordinary variables,
    like the two chains of the paper's 8-link sharing ``L``):
    :mod:`trigfactor.decompose.blocks` decomposes each group in the ring of its own
    angles, then the sums of group components (decomposed again: over Q a sum of
    primes need not be prime), splitting a hard fiber product over a shared
    variable by the factors of a resultant.
``"auto"``
    ``"blocks"`` when the generators form at least two such groups, else
    ``"halftangent"`` when circles are declared, otherwise ``"gtz"``.

:func:`primary_decomposition` uses GTZ (:mod:`trigfactor.decompose.primary`).

Every result is verified before it is returned (:func:`verify_minimal_primes`,
:func:`verify_primary`); a failed check raises
:class:`~trigfactor.errors.VerificationError`.

Examples
--------
>>> import flint
>>> ctx = flint.fmpq_mpoly_ctx.get(("c", "s"), "degrevlex")
>>> c, s = ctx.gens()
>>> dec = minimal_primes([s**2], [("c", "s")])
>>> [comp.prime for comp in dec], dec.strategy, dec.verified
([[s, c + 1], [s, c - 1]], 'halftangent', True)
"""

from __future__ import annotations

import time

import flint

from trigfactor.decompose.block_plan import plan_blocks
from trigfactor.decompose.blocks import blocks_minimal_primes
from trigfactor.decompose.charts import charts
from trigfactor.decompose.primary import gtz_primary
from trigfactor.decompose.results import Component, Decomposition
from trigfactor.decompose.split import SplitEngine
from trigfactor.decompose.verify import (check_lift_certificate, intersect_all,
                                         verify_minimal_primes, verify_primary)
from trigfactor.errors import IdealError, TimeoutExceeded, deadline_for, timeout_step
from trigfactor.factoring.circles import circle_factor_ideals
from trigfactor.isolation import hard_limit
from trigfactor.groebner.ideal_ops import (check_deadline, contains_all, gb, is_unit,
                                           keep_minimal, to_context, working_context)

__all__ = ["minimal_primes", "primary_decomposition", "krull_bound", "STRATEGIES",
           "RADICAL_SHARE", "RADICAL_SECONDS"]

#: Strategies accepted by :func:`minimal_primes`.
STRATEGIES = ("auto", "halftangent", "gtz", "blocks")


# --------------------------------------------------------------------------- input


def _prepare(polys, circles):
    polys = list(polys)
    if not polys:
        raise IdealError("Argument 'polys' must hold at least one polynomial, got none.", polys)
    ctx = None
    conv = []
    for p in polys:
        if isinstance(p, flint.fmpz_mpoly):
            pctx = p.context()
            qctx = flint.fmpq_mpoly_ctx.get(pctx.names(), pctx.ordering())
            p = qctx.from_dict({e: flint.fmpq(c) for e, c in p.to_dict().items()})
        if not isinstance(p, flint.fmpq_mpoly):
            raise IdealError(f"Argument 'polys' must hold fmpq_mpoly polynomials, not "
                             f"{type(p).__name__}.", p)
        if ctx is None:
            ctx = p.context()
        elif p.context() is not ctx:
            raise IdealError(f"All polynomials must share one context: {ctx} and {p.context()}.", p)
        conv.append(p)
    names = ctx.names()
    pairs, seen = [], set()
    for pair in circles:
        if len(pair) != 2:
            raise IdealError(f"A circle must be a (c_name, s_name) pair, not {pair!r}.", pair)
        c, s = (str(x) for x in pair)
        for x in (c, s):
            if x not in names:
                raise IdealError(f"Circle generator {x!r} is not a generator of the context "
                                 f"{names!r}.", pair)
            if x in seen:
                raise IdealError(f"Generator {x!r} occurs in two circles.", pair)
            seen.add(x)
        if c == s:
            raise IdealError(f"A circle needs two distinct generators, got {pair!r}.", pair)
        pairs.append((names.index(c), names.index(s)))
    wctx = working_context(names)
    gens = [to_context(p, wctx) for p in conv]
    g = wctx.gens()
    gens += [g[c] ** 2 + g[s] ** 2 - 1 for c, s in pairs]
    # (a TrigIdeal's generators include its circle relations: each once, so that no
    # basis computation pairs a polynomial with its copy)
    unique = {}
    for p in gens:
        if not p.is_zero():
            unique.setdefault(str(p), p)
    return ctx, wctx, pairs, list(unique.values())


def _deadline_ok(deadline):
    if deadline is not None and not isinstance(deadline, (int, float)):
        raise IdealError(f"Argument 'deadline' must be a time.monotonic() value or None, not "
                         f"{deadline!r}.", deadline)


# --------------------------------------------------------------------------- strategies


def krull_bound(nvars, ngens):
    """Every minimal prime of an ideal with ``ngens`` generators in ``nvars`` variables
    has dimension at least ``nvars - ngens`` (Krull's height theorem).

    >>> krull_bound(4, 3)
    1
    """
    return max(nvars - ngens, 0)


@timeout_step("half-tangent charts")
def _halftangent(wctx, pairs, gens, deadline, stats, progress=None):
    found = []                     # certificates: dicts with basis, dim, chart, tbasis, ci
    e = krull_bound(wctx.nvars(), len(gens))
    nodes = 0
    all_charts = charts(wctx, pairs)
    for number, chart in enumerate(all_charts, 1):
        if progress is not None:
            progress(f"  half-tangent chart {number} of {len(all_charts)}: "
                     f"{len(found)} components so far")
        check_deadline(deadline, "half-tangent charts")
        if chart.tctx.nvars() < e:
            continue
        T = [chart.forward(p) for p in gens]
        T = [q for q in T if not q.is_zero()]
        if any(q.is_constant() for q in T):
            continue
        filters = []
        for cert in found:
            img = [chart.forward(q) for q in cert["basis"]]
            img = [q for q in img if not q.is_zero()]
            if img and not any(q.is_constant() for q in img):
                filters.append(img)
        eng = SplitEngine(chart.tctx, chart.inequations(), filters, deadline, min_dim=e,
                          progress=progress)
        for Pt, d in eng.run(T) if T else [([], chart.tctx.nvars())]:
            P, ci = chart.lift(Pt, d, deadline)
            if not is_unit(P):
                found.append({"basis": P, "dim": d, "chart": chart, "tbasis": Pt, "ci": ci})
        for k, v in eng.stats.items():
            stats[k] = stats.get(k, 0) + v
        nodes += 1
    stats["charts"] = nodes
    keep = keep_minimal([(c["basis"], c["dim"]) for c in found], wctx)
    kept = {id(P) for P, _ in keep}
    return [c for c in found if id(c["basis"]) in kept]


@timeout_step("GTZ")
def _gtz(wctx, gens, deadline, stats, progress=None):
    eng = SplitEngine(wctx, (), (), deadline, min_dim=krull_bound(wctx.nvars(), len(gens)),
                      progress=progress)
    out = eng.run(gens)
    stats.update(eng.stats)
    return [{"basis": P, "dim": d} for P, d in out]


# --------------------------------------------------------------------------- public API


def _to_input(basis, ctx):
    return [to_context(p, ctx) for p in basis]


def _sorted_components(items):
    return sorted(items, key=lambda c: (-c.dimension, len(c.prime), [str(p) for p in c.prime]))


@hard_limit()
@timeout_step("minimal_primes", limit="timeout")
def minimal_primes(polys, circles=(), *, strategy="auto", deadline=None, verify=True,
                   progress=None, timeout=None):
    """Minimal primes over Q of the ideal generated by ``polys`` and the circle relations.

    Parameters
    ----------
    polys : sequence of flint.fmpq_mpoly
        Generators, all in one context.
    circles : sequence of (str, str)
        ``(c_name, s_name)`` pairs of generators of the context; their relations
        ``c**2 + s**2 - 1`` are added to the ideal.
    strategy : {"auto", "halftangent", "gtz", "blocks"}
        See the module docstring.  ``"blocks"``
        (:mod:`trigfactor.decompose.blocks`) decomposes groups of generators that
        share no angle (only ordinary variables) each in its own ring and combines
        the components; ``"auto"`` takes it when the generators form at least two
        such groups.  ``"blocks"`` on generators that form one group decomposes
        them directly (and reports the strategy used).
    deadline : float, optional
        Internal: a :func:`time.monotonic` value; past it :class:`TimeoutExceeded` is raised.
    verify : bool
        Run :func:`verify_minimal_primes` (default).  Only benchmarks that time the
        search alone turn it off; such a result has ``verified=False``.
    progress : callable, optional
        ``progress(message)`` after each block and combination step of ``"blocks"``,
        at each half-tangent chart, every few seconds of the splitting search and
        before the verification.
    timeout : float, optional
        Seconds (the public spelling of the time limit); the earlier of it and
        ``deadline`` counts.  :class:`TimeoutExceeded` names the step that ran out.

    Returns
    -------
    Decomposition
        Components with ``prime`` (reduced grevlex basis in the input context, its
        generator order) and ``dimension``; ``[]`` for the unit ideal.

    Raises
    ------
    IdealError
        Bad arguments (mixed contexts, unknown circle names, unknown strategy).
    VerificationError
        The result failed its check.
    TimeoutExceeded
        The deadline passed.

    Examples
    --------
    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("c1", "s1", "c2", "s2"), "degrevlex")
    >>> c1, s1, c2, s2 = ctx.gens()
    >>> dec = minimal_primes([c1 - c2], [("c1", "s1"), ("c2", "s2")])
    >>> [comp.prime for comp in dec]
    [[s1 + s2, c1 - c2, c2^2 + s2^2 - 1], [s1 - s2, c1 - c2, c2^2 + s2^2 - 1]]
    >>> dec.dimensions()
    [1, 1]
    """
    if strategy not in STRATEGIES:
        raise IdealError(f"Argument 'strategy' must be one of {', '.join(map(repr, STRATEGIES))}, "
                         f"not {strategy!r}.", strategy)
    _deadline_ok(deadline)
    deadline = deadline_for(timeout, deadline)
    ctx, wctx, pairs, gens = _prepare(polys, circles)
    reduced = _without_free_circles(wctx, pairs, gens)
    if reduced is not None:
        return _with_free_circles(ctx, wctx, reduced, deadline, verify, strategy, progress)
    plan = None
    if strategy in ("auto", "blocks"):
        plan = plan_blocks(wctx, pairs, gens)
        strategy = "blocks" if plan is not None else "halftangent" if pairs else "gtz"
    stats, memo = {}, {}
    t0 = time.perf_counter()
    if strategy == "blocks":
        found = blocks_minimal_primes(wctx, pairs, gens, deadline, stats, plan=plan,
                                      progress=progress, memo=memo, decompose=minimal_primes,
                                      circle_factors=circle_factor_ideals)
    elif strategy == "halftangent":
        found = _halftangent(wctx, pairs, gens, deadline, stats, progress)
    else:
        found = _gtz(wctx, gens, deadline, stats, progress)
    stats["search_seconds"] = time.perf_counter() - t0
    if verify:
        t1 = time.perf_counter()
        if progress is not None and strategy != "blocks":
            progress(f"  verifying {len(found)} minimal primes")
        verify_minimal_primes(gens, [c["basis"] for c in found], wctx, deadline, found, memo)
        stats["verify_seconds"] = time.perf_counter() - t1
    comps = [Component(_to_input(c["basis"], ctx), c["dim"]) for c in found]
    return Decomposition(_sorted_components(comps), strategy, bool(verify), "minimal_primes", stats)


@hard_limit()
@timeout_step("primary_decomposition", limit="timeout")
def primary_decomposition(polys, circles=(), *, strategy="auto", deadline=None, verify=True,
                          progress=None, timeout=None):
    """Primary decomposition over Q (embedded components included), GTZ.

    Parameters
    ----------
    polys, circles, deadline, verify, progress, timeout
        As for :func:`minimal_primes`.
    strategy : {"auto", "gtz"}
        ``"auto"`` first tests whether the ideal is radical, the intersection of its
        minimal primes (under a share :data:`RADICAL_SHARE` of the time left), and
        then returns them (strategy ``"radical"``); otherwise, and with ``"gtz"``,
        the GTZ algorithm runs.

    Returns
    -------
    Decomposition
        ``kind="primary"``; each component has ``primary`` and ``prime`` (reduced
        grevlex bases in the input context) and ``dimension``; an irredundant
        decomposition with distinct associated primes.

    Raises
    ------
    IdealError, VerificationError, TimeoutExceeded
        As for :func:`minimal_primes`.

    Examples
    --------
    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "degrevlex")
    >>> x, y = ctx.gens()
    >>> [(c.primary, c.prime) for c in primary_decomposition([x**2, x*y])]
    [([x], [x]), ([y, x^2], [y, x])]
    """
    if strategy not in ("auto", "gtz"):
        raise IdealError(f"Argument 'strategy' must be 'auto' or 'gtz', not {strategy!r}.", strategy)
    _deadline_ok(deadline)
    deadline = deadline_for(timeout, deadline)
    ctx, wctx, pairs, gens = _prepare(polys, circles)
    reduced = _without_free_circles(wctx, pairs, gens)
    if reduced is not None:
        return _with_free_circles(ctx, wctx, reduced, deadline, verify)
    primes = None
    say = progress or (lambda message: None)
    if strategy == "auto":
        say("  testing whether the ideal is radical")
        dec, primes = _radical_primary(polys, circles, gens, wctx, deadline, verify)
        if dec is not None:
            return dec
    say("  GTZ primary decomposition")
    stats = {}
    t0 = time.perf_counter()
    names = wctx.names()
    found = gtz_primary(gens, wctx, deadline, stats,
                        circles=[(names[c], names[s]) for c, s in pairs], primes=primes,
                        minimal_primes=minimal_primes)
    stats["search_seconds"] = time.perf_counter() - t0
    if verify:
        t1 = time.perf_counter()
        say(f"  verifying {len(found)} primary components")
        verify_primary(gens, [(Q, P) for Q, P, _ in found], wctx, deadline)
        stats["verify_seconds"] = time.perf_counter() - t1
    comps = [Component(_to_input(P, ctx), d, _to_input(Q, ctx)) for Q, P, d in found]
    return Decomposition(_sorted_components(comps), "gtz", bool(verify), "primary", stats)


#: Share of the time left (seconds without a deadline) that the radical test of
#: :func:`primary_decomposition` may take before GTZ runs instead.
RADICAL_SHARE, RADICAL_SECONDS = 0.25, 10.0


def _radical_primary(polys, circles, gens, wctx, deadline, verify):
    """``(decomposition, primes)``: the minimal primes as the primary decomposition if the
    ideal is radical, else ``None``; and the minimal primes as ``(basis, dimension)`` in
    ``wctx`` (``None`` past the budget), which GTZ's first step then takes over.

    A radical ideal is the intersection of its minimal primes, and they are then an
    irredundant primary decomposition (none contains another, so none is embedded).  GTZ
    reaches it through minimal polynomials over ``Q(U)``, which may cost far more:
    ``9 cos(x)^2 - 1, 2 cos(y) + 1, sin(z) + L^2 - 2`` ran past 30 s, against 0.2 s so.
    The test is the intersection of the (verified) minimal primes compared with the ideal,
    under a budget; past it, or for an ideal that is not radical, ``None``.
    """
    now = time.monotonic()
    budget = now + (RADICAL_SECONDS if deadline is None else RADICAL_SHARE * (deadline - now))
    try:
        dec = minimal_primes(polys, circles, deadline=budget, verify=verify)
    except TimeoutExceeded:
        return None, None
    primes = [([to_context(p, wctx) for p in c.prime], c.dimension) for c in dec.components]
    try:
        G = gb(gens, wctx, deadline=budget)
        if not primes:
            return (dec if is_unit(G) else None), primes
        full = intersect_all([P for P, _ in primes], wctx, budget)
    except TimeoutExceeded:
        return None, primes
    if not (contains_all(G, full, wctx) and contains_all(full, G, wctx)):
        return None, primes
    comps = [Component(c.prime, c.dimension, c.prime) for c in dec.components]
    return Decomposition(comps, "radical", dec.verified, "primary", dict(dec.stats)), primes


def _without_free_circles(wctx, pairs, gens):
    """``(sub_gens, sub_circles, circle_polys)`` without the circles whose generators occur
    in no other generator, or ``None`` when there are none (or nothing else)."""
    g = wctx.gens()
    circle = {str(g[c] ** 2 + g[s] ** 2 - 1): (c, s) for c, s in pairs}
    others = [p for p in gens if str(p) not in circle]
    used = {i for p in others for i, d in enumerate(p.degrees()) if d}
    free = [(c, s) for c, s in pairs if c not in used and s not in used]
    if not free or not used:
        return None                    # nothing free, or only constants (the unit ideal)
    names = wctx.names()
    gone = {i for pair in free for i in pair}
    sub = working_context([n for i, n in enumerate(names) if i not in gone])
    sub_gens = [to_context(p, sub) for p in others]
    sub_circles = [(names[c], names[s]) for c, s in pairs if (c, s) not in free]
    return sub_gens, sub_circles, [g[c] ** 2 + g[s] ** 2 - 1 for c, s in free]


def _with_free_circles(ctx, wctx, reduced, deadline, verify, strategy=None, progress=None):
    """The primary decomposition (``strategy`` ``None``) or the minimal primes with the
    free circles left out, then put back.

    ``A = Q[c, s]/<c^2 + s^2 - 1>`` is flat over Q with geometrically integral fibres,
    so for ``Q'`` primary to ``P'`` in the other generators ``Q' ⊗ A`` is primary to the
    prime ``P' ⊗ A`` (Matsumura, Thm. 23.2: the associated primes of ``M ⊗ A`` lie over
    those of ``M``, one per fibre, a domain), and intersections, radicals and
    irredundancy carry over: the decomposition of the smaller ideal (verified there)
    with the circles added is that of the whole.  Without this, one unused angle took
    the primary decomposition of a two-angle ideal from 2 s to beyond 150 s, and two
    unused angles made the minimal primes of one 4R chain's equations search 16
    half-tangent charts instead of 4 (0.27 s against 0.06 s).
    """
    sub_gens, sub_circles, circle_polys = reduced
    if strategy is None:
        dec = primary_decomposition(sub_gens, sub_circles, deadline=deadline, verify=verify)
    else:
        dec = minimal_primes(sub_gens, sub_circles, strategy=strategy, deadline=deadline,
                             verify=verify, progress=progress)
    comps = []
    for c in dec.components:
        P = gb([to_context(p, wctx) for p in c.prime] + circle_polys, wctx, deadline=deadline)
        Q = None
        if c.primary is not None:
            Q = gb([to_context(p, wctx) for p in c.primary] + circle_polys, wctx,
                   deadline=deadline)
        comps.append(Component(_to_input(P, ctx), c.dimension + len(circle_polys),
                               None if Q is None else _to_input(Q, ctx)))
    stats = dict(dec.stats, free_circles=len(circle_polys))
    return Decomposition(_sorted_components(comps), dec.strategy, dec.verified, dec.kind, stats)
