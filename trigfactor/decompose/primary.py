"""Primary decomposition over Q by the Gianni–Trager–Zacharias algorithm.

For an ideal ``I`` with a maximal independent set ``U`` (so ``I^e`` is
zero-dimensional in ``K[x']``, ``K = Q(U)``):

1. the minimal polynomial ``mu`` of a variable or linear form ``l`` over ``K``
   is factored, ``mu = prod f_j**e_j``;
2. ``l`` separates the points of ``V(I^e)`` when every ``R_j``, the radical over
   ``K`` of ``I + <f_j(l)>`` (Seidenberg: add the square-free parts of the
   minimal polynomials of the variables), has ``dim_K = deg f_j``; then
   ``I^e = ∩ (I^e + <f_j(l)**e_j>)`` is the primary decomposition of ``I^e``
   with primes ``R_j^e`` (the Chinese remainder theorem);
3. contractions are saturations by the leading coefficients in ``Q[U]``;
4. ``I = (I : h^oo) ∩ (I + h^s)`` with ``h`` the product of the leading
   coefficients of the block basis and ``s`` the first exponent with
   ``I : h^s = I : h^oo``; the second ideal is decomposed recursively;
5. components with equal primes are intersected and redundant embedded
   components dropped.

References: Gianni, Trager, Zacharias (1988); Becker, Weispfenning,
*Gröbner Bases*, §8.7; Decker, Greuel, Pfister, *Primary decomposition:
algorithms and comparisons* (1999).
"""

import random

from trigfactor.groebner.ideal_ops import (check_deadline, contains_all, gb, independent_set,
                                      intersect, is_unit, leading_exponents, quotient,
                                      radical_contains, reduces_to_zero, same_ideal, saturate)
from trigfactor.decompose.certify import (irreducible_z_factors, minimal_polynomial,
                                          normalize, zero_dim_data)
from trigfactor.errors import IdealError, timeout_step

__all__ = ["gtz_primary", "is_primary_to", "contract"]


def contract(polys, ctx, U, deadline=None):
    """``I^e ∩ Q[x]`` for the extension of ``I`` to ``Q(U)[x']``: saturation by the
    leading coefficients of the block basis.

    >>> from trigfactor.groebner.ideal_ops import working_context
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> contract([x*y, x**2], ctx, (1,))
    [x]
    """
    _, _, _, hs = zero_dim_data(polys, ctx, U, deadline)
    P = gb(polys, ctx, deadline=deadline)
    for h in hs:
        P = saturate(P, h, ctx, deadline)
    return P


def _power(p, e):
    out = p
    for _ in range(e - 1):
        out = out * p
    return out


def _radical_over_k(polys, ctx, U, xs, deadline):
    """Seidenberg: add the square-free parts (over K) of the minimal polynomials of
    the variables ``xs``; returns a reduced grevlex basis."""
    G = gb(polys, ctx, deadline=deadline)
    extra = []
    for i in xs:
        mu, zctx, zi = minimal_polynomial(G, ctx, U, xs, i, deadline)
        facs = irreducible_z_factors(mu, zi)
        if any(e > 1 for _, e in facs):
            prod = facs[0][0]
            for f, _ in facs[1:]:
                prod = prod * f
            extra.append(prod)
    return gb(list(G) + extra, ctx, deadline=deadline) if extra else G


def _form_poly(ctx, form):
    g = ctx.gens()
    if isinstance(form, int):
        return g[form]
    return sum((c * g[i] for i, c in form.items()), ctx.from_dict({}))


def _zero_dim_primary(G, ctx, U, deadline, rng, depth=0, max_forms=40):
    """Pairs ``(Q', R)`` (generator lists in ``Q[x]``) whose extensions are the primary
    components of ``I^e`` and their primes.

    A form whose minimal polynomial ``mu = prod f_j**e_j`` has several factors splits
    ``I^e = ∩ (I^e + <f_j(l)**e_j>)`` (Chinese remainder theorem) whether or not it
    separates the points: a piece it does not separate (its radical over ``K`` larger
    than ``deg f_j``) is decomposed again with other forms.  Random forms get wider
    coefficients at every try: points with coordinates in ``{-1, 0, 1}`` (twelve of
    them on one ideal of a circle system) made every form with coefficients up to 9
    that was tried take one value at two of them.
    """
    n = ctx.nvars()
    xs = tuple(i for i in range(n) if i not in U)
    B, _, D, _ = zero_dim_data(G, ctx, U, deadline)
    forms = sorted(xs, key=lambda i: -i)
    forms += [{i: 1, j: c} for c in (1, -1, 2) for i in xs for j in xs if i < j]
    forms = forms[:3 * len(xs) + 3]
    forms += [None] * max(max_forms - len(forms), 6)
    for attempt, form in enumerate(forms):
        check_deadline(deadline)
        if form is None:
            spread = 9 + 10 * attempt
            form = {i: rng.randint(-spread, spread) or 1 for i in xs}
        mu, zctx, zi = minimal_polynomial(B, ctx, U, xs, form, deadline)
        facs = irreducible_z_factors(mu, zi)
        lin = _form_poly(ctx, form)
        pieces, unseparated = [], []
        for f, e in facs:
            fl = f if zctx is ctx else f.compose(*(list(ctx.gens()) + [lin]), ctx=ctx)
            fl = normalize(fl)
            R = _radical_over_k(list(G) + [fl], ctx, U, xs, deadline)
            if is_unit(R):
                continue                   # cannot happen for a factor of mu; be safe
            _, _, DR, _ = zero_dim_data(R, ctx, U, deadline)
            if DR == f.degrees()[zi]:
                pieces.append((list(G) + [_power(fl, e)], R))
            else:
                unseparated.append(list(G) + [_power(fl, e)])
        if not unseparated and pieces:
            return pieces
        if len(facs) > 1:
            for piece in unseparated:
                pieces += _zero_dim_primary(gb(piece, ctx, deadline=deadline), ctx, U, deadline,
                                            rng, depth + 1, max_forms)
            return pieces
    raise IdealError("GTZ primary decomposition: no separating linear form found", G)


def _by_separators(G, ctx, U, primes, deadline):
    """The primary components ``(Q, P)`` of ``I`` whose primes meet ``Q[U]`` only in 0,
    from the minimal primes of ``I`` (Shimoyama–Yokoyama).

    Those primes are the minimal primes ``P_i`` of dimension ``|U|`` with ``P_i^e``
    proper: the primes of the zero-dimensional ``I^e``, all maximal, hence minimal.
    For ``s`` in every other minimal prime but not in ``P_i`` (a product of one
    element of each), ``I^e : s^oo`` is the ``P_i^e``-primary component of ``I^e``, so
    ``Q_i = (I : s^oo)^e ∩ Q[x]``, a saturation and a contraction: no minimal
    polynomial over ``Q(U)``, which GTZ needs and which may cost far more.
    """
    out = []
    for i, (P, dim) in enumerate(primes):
        if dim != len(U):
            continue
        J = G
        for j, (P2, _) in enumerate(primes):
            if j != i:
                # P2 is not inside P (distinct minimal primes): one of its elements is
                # outside; the shortest keeps the saturation small
                g = min((g for g in P2 if not reduces_to_zero(g, P, ctx)), key=len)
                J = saturate(J, g, ctx, deadline)
        Q = contract(J, ctx, U, deadline)
        if not is_unit(Q):            # P^e is the unit ideal: P meets Q[U]
            out.append((Q, P))
    return out


def _top_components(G, ctx, U, deadline, rng, circles, separators=True, primes=None,
                    minimal_primes=None):
    """``(Q, P)`` for the primary components of ``I^e`` (``I = <G>``): by separators
    from the minimal primes (``primes``, ``(basis, dimension)`` pairs in ``ctx``, when the
    caller has them, else from the dispatcher ``minimal_primes``) when they are found,
    else by GTZ's forms."""
    if separators and primes is None and minimal_primes is not None:
        try:
            primes = [(c.prime, c.dimension)
                      for c in minimal_primes(G, circles, deadline=deadline, verify=False)]
        except IdealError:
            pass
    if separators and primes:
        return _by_separators(G, ctx, U, primes, deadline)
    return [(contract(Qg, ctx, U, deadline), contract(Rg, ctx, U, deadline))
            for Qg, Rg in _zero_dim_primary(G, ctx, U, deadline, rng)]


def _decompose(gens, ctx, deadline, rng, stats, depth=0, circles=(), separators=True,
               primes=None, minimal_primes=None):
    check_deadline(deadline)
    G = gb(gens, ctx, deadline=deadline)
    if is_unit(G):
        return []
    stats["primary_nodes"] = stats.get("primary_nodes", 0) + 1
    n = ctx.nvars()
    U = independent_set(leading_exponents(G, ctx), n)
    _, _, _, hs = zero_dim_data(G, ctx, U, deadline)
    out = [(Q, P, len(U))
           for Q, P in _top_components(G, ctx, U, deadline, rng, circles, separators, primes,
                                       minimal_primes)]
    if not hs:
        return out
    h = hs[0]
    for q in hs[1:]:
        h = h * q
    sat = saturate(G, h, ctx, deadline)
    s, hp = 1, h
    while True:
        check_deadline(deadline)
        if same_ideal(quotient(G, hp, ctx, deadline), sat):
            break
        s += 1
        hp = hp * h
    rest = _decompose(list(G) + [hp], ctx, deadline, rng, stats, depth + 1, circles,
                      separators, minimal_primes=minimal_primes)
    return out + rest


def _clean(items, ctx, deadline):
    # 1. equal primes: intersect their primaries
    groups = {}
    for Q, P, d in items:
        key = str(P)
        if key in groups:
            Q0, P0, d0 = groups[key]
            groups[key] = (intersect(Q0, Q, ctx, deadline), P0, d0)
        else:
            groups[key] = (Q, P, d)
    comps = list(groups.values())
    # 2. drop redundant components (only embedded ones can be)
    changed = True
    while changed and len(comps) > 1:
        changed = False
        for i, (Q, P, d) in enumerate(comps):
            embedded = any(j != i and contains_all(P, P2, ctx) for j, (_, P2, _) in enumerate(comps))
            if not embedded:
                continue
            rest = None
            for j, (Q2, _, _) in enumerate(comps):
                if j != i:
                    rest = list(Q2) if rest is None else intersect(rest, Q2, ctx, deadline)
            if contains_all(Q, rest, ctx):
                del comps[i]
                changed = True
                break
    return comps


@timeout_step("GTZ primary decomposition")
def gtz_primary(gens, ctx, deadline=None, stats=None, seed=1, circles=(), separators=True,
                primes=None, *, minimal_primes=None):
    """Irredundant primary decomposition ``[(primary, prime, dim), ...]`` of ``<gens>``.

    Bases are reduced grevlex bases in the working context ``ctx``; ``circles`` are
    the ``(c, s)`` name pairs of its circles (for the minimal primes of each step).
    ``separators=False`` takes the top components by GTZ's linear forms and minimal
    polynomials over ``Q(U)`` rather than by separators from the minimal primes
    (:func:`_by_separators`), which is also the fallback when those cannot be found.
    ``primes`` are the minimal primes of ``<gens>`` as ``(basis, dimension)`` pairs in
    ``ctx`` when the caller has computed them (the radical test has); the minimal primes
    of the later steps come from ``minimal_primes``, the dispatcher
    :func:`trigfactor.decompose.dispatch.minimal_primes` passed in by its caller (a
    strategy does not import the layer above it; without it, GTZ's forms are used).

    Examples
    --------
    >>> from trigfactor.groebner.ideal_ops import working_context
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> from trigfactor.decompose.dispatch import minimal_primes
    >>> [(Q, P) for Q, P, d in gtz_primary([x**2, x*y], ctx, minimal_primes=minimal_primes)]
    [([x], [x]), ([y, x^2], [y, x])]
    """
    stats = {} if stats is None else stats
    rng = random.Random(seed)
    items = _decompose(list(gens), ctx, deadline, rng, stats, circles=tuple(circles),
                       separators=separators, primes=primes, minimal_primes=minimal_primes)
    return _clean(items, ctx, deadline)


def is_primary_to(Q, P, ctx, deadline=None):
    """Whether the ideal of the basis ``Q`` is primary with radical the prime ``P``.

    ``Q ⊆ P ⊆ sqrt(Q)``, and with ``U`` a maximal independent set of ``P``,
    ``Q = Q^e ∩ Q[x]`` (``Q^e`` in ``Q(U)[x']`` has the maximal radical ``P^e``,
    so it is primary, and so is its contraction).

    Examples
    --------
    >>> from trigfactor.groebner.ideal_ops import working_context
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> is_primary_to(gb([y, x**2], ctx), gb([x, y], ctx), ctx)
    True
    >>> is_primary_to(gb([x**2, x*y], ctx), gb([x], ctx), ctx)
    False
    """
    if not contains_all(P, Q, ctx):
        return False
    if not all(radical_contains(Q, p, ctx, deadline) for p in P):
        return False
    U = independent_set(leading_exponents(P, ctx), ctx.nvars())
    return contains_all(Q, contract(Q, ctx, U, deadline), ctx)
