"""Verification of decompositions: every result is checked before it is returned.

:func:`verify_minimal_primes` (each prime certified, none redundant, nothing missed:
the product of the primes' separators lies in the radical), :func:`verify_primary`
(each component primary to its prime, their intersection the input ideal) and
:func:`check_lift_certificate` (a chart prime's closure).  A failed check raises
:class:`~trigfactor.errors.VerificationError`.
"""

from __future__ import annotations

from trigfactor.decompose.certify import certified_prime, certify_prime, normalize
from trigfactor.decompose.graphs import check_family, check_graph, signed_maps
from trigfactor.decompose.primary import is_primary_to
from trigfactor.factoring.flint_factor import factor as flint_factor
from trigfactor.errors import VerificationError, timeout_step
from trigfactor.groebner.ideal_ops import (basis_key, check_deadline, contains_all, dimension_of, gb,
                                           intersect, is_unit, radical_contains,
                                           reduces_to_zero, saturate, small_power_in,
                                           to_context, working_context)  # noqa: F401 (doctests)

__all__ = ["verify_minimal_primes", "verify_primary", "check_lift_certificate", "intersect_all"]


def check_lift_certificate(cert, ctx, deadline=None):
    """Whether a chart certificate proves its closure basis prime.

    The certificate holds the chart, the chart prime ``tbasis`` (a principal
    irreducible or a GTZ-certified prime of the chart ring, containing no
    ``1 + t_k**2``) and the closure basis ``basis``.  With ``A`` the lift
    generators: ``forward(basis) ⊆ tbasis`` gives ``P ⊆ C`` (``C`` the closure
    prime), ``A ⊆ P``, and ``A`` saturated -- as a complete intersection with
    ``dim(A + <1 + c_k>) < dim`` or by a saturation check -- gives ``C ⊆ P``.

    Examples
    --------
    >>> from trigfactor.decompose.charts import Chart
    >>> ctx = working_context(["c", "s"]); c, s = ctx.gens()
    >>> ch = Chart(ctx, [(0, 1)])
    >>> Pt = [ch.forward(c)]           # c = 0: t**2 = 1, two points over Q
    >>> Pt
    [-t_c^2 + 1]
    >>> check_lift_certificate({"basis": gb([c, s**2 - 1], ctx), "dim": 0, "chart": ch,
    ...                         "tbasis": Pt}, ctx)
    False
    """
    chart, P, Pt, dim = cert["chart"], cert["basis"], cert["tbasis"], cert["dim"]
    tctx = chart.tctx
    if not Pt:
        return False
    # the chart prime
    if len(Pt) == 1:
        facs = flint_factor(Pt[0])[1]
        if len(facs) != 1 or facs[0][1] != 1 or Pt[0].is_constant():
            return False
        Ptb = [normalize(Pt[0])]
        tdim = tctx.nvars() - 1
    else:
        Ptb = gb(Pt, tctx, deadline=deadline)
        if not certify_prime(Ptb, tctx, deadline):
            return False
        tdim = dimension_of(Ptb, tctx)
    if tdim != dim:
        return False
    for q in chart.inequations():
        if reduces_to_zero(q, Ptb, tctx):
            return False
    # P ⊆ C
    if not all(reduces_to_zero(chart.forward(p), Ptb, tctx) for p in P):
        return False
    # A ⊆ P
    A = chart.lift_generators(Ptb)
    if not contains_all(P, A, ctx):
        return False
    # C ⊆ P: A (or P) saturated by the 1 + c_k of the free angles
    g = ctx.gens()
    N = ctx.nvars()
    if len(A) == N - dim:
        ok = True
        for k in chart.free:
            sub = gb(chart.at_pi_substitution(A, k), ctx, deadline=deadline)
            if not is_unit(sub) and dimension_of(sub, ctx) - 2 >= dim:
                ok = False
                break
        if ok:
            return True
    # modulo the linear angle relations (which P must contain) the check runs in
    # fewer variables: P is h-saturated iff its image P' is h'-saturated
    rel = chart.angle_relations(Ptb)
    subs = chart._substitution(rel) if rel else None
    lin = []
    for k, (ce, se) in rel.items():
        lin += [g[chart.circles[k][0]] - ce, g[chart.circles[k][1]] - se]
    if not contains_all(P, lin, ctx):
        return False
    Pr = gb([p.compose(*subs) for p in P], ctx, deadline=deadline) if rel else P
    # Pr lives in the N - 2 len(rel) variables the relations keep: with that many minus
    # its dimension generators it is a complete intersection, unmixed (Macaulay), and an
    # h with dim(Pr + h) < dim Pr lies in none of its associated primes, a nonzerodivisor
    # (the line components of Eq. (1)'s chain blocks: three saturations saved)
    kept = N - 2 * len(rel)
    dim_r = dimension_of(Pr, ctx) - 2 * len(rel)
    ci_r = len(Pr) == kept - dim_r
    for k in chart.free:
        check_deadline(deadline, "verification")
        h = g[chart.circles[k][0]] + 1
        if rel:
            h = h.compose(*subs)
        if h.is_constant():
            continue
        if len(Pr) == 1 and Pr[0].gcd(h).is_constant():
            # <f> : h^oo = <f> when f and h are coprime (Q[x] is a UFD: f | h g gives
            # f | g), a gcd instead of a saturation basis (the four-bars' lines)
            continue
        Ph = gb(list(Pr) + [h], ctx, deadline=deadline)
        if is_unit(Ph):
            continue                        # h is a unit modulo P
        if ci_r and dimension_of(Ph, ctx) - 2 * len(rel) < dim_r:
            continue                        # h a nonzerodivisor modulo the complete intersection
        if not contains_all(Pr, saturate(Pr, h, ctx, deadline), ctx):
            return False
    return True


@timeout_step("verify_minimal_primes")
def verify_minimal_primes(gens, primes, ctx, deadline=None, certificates=None, memo=None):
    """Check a list of minimal primes of the ideal generated by ``gens``.

    Checks that every prime is prime (:func:`~trigfactor.decompose.certify.certify_prime`),
    contains the input, that none contains another, and that their intersection lies
    in the radical of the input (:func:`_outside_radical`).

    Parameters
    ----------
    gens : list of fmpq_mpoly
        Generators of the ideal, in the working context ``ctx``.
    primes : list of list of fmpq_mpoly
        Reduced grevlex bases in ``ctx``.
    certificates : list of dict, optional
        One per prime or ``None``: chart certificates (:func:`check_lift_certificate`)
        or graph certificates (key ``"graph"``: :func:`~trigfactor.decompose.graphs.check_graph`);
        a prime whose certificate fails is checked by
        :func:`~trigfactor.decompose.certify.certify_prime`.
    memo : dict, optional
        The search's memo of values that depend only on their arguments (degrees and
        block bases of curves): those are not computed twice.  It holds no claim of the
        search's, only function values and the primality proofs the search made with
        :func:`~trigfactor.decompose.certify.certify_prime` (by ring and reduced basis:
        :func:`~trigfactor.decompose.certify.certified_prime`), so the proof is the same.

    Raises
    ------
    VerificationError
        Naming the failed check.

    Examples
    --------
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> verify_minimal_primes([x*y], [gb([x], ctx), gb([y], ctx)], ctx)
    >>> verify_minimal_primes([x*y], [gb([x], ctx)], ctx)
    Traceback (most recent call last):
    ...
    trigfactor.errors.VerificationError: the intersection of the components is not in the radical of the input (x)
    """
    G = gb(gens, ctx, deadline=deadline)
    if is_unit(G):
        if primes:
            raise VerificationError("the unit ideal has no component", primes)
        return
    if not primes:
        raise VerificationError("a proper ideal has at least one minimal prime", gens)
    certificates = certificates or [None] * len(primes)
    proved = {} if memo is None else memo        # graph bases proved prime, by identity
    # id -> (family, indices of proved graphs over its P, indices of other proved primes)
    families = {}
    for index, (P, cert) in enumerate(zip(primes, certificates)):
        check_deadline(deadline, "verification")
        if not contains_all(P, gens, ctx):
            raise VerificationError(f"component {P} does not contain the input", P)
        graph = cert.get("graph") if cert is not None else None
        # a member of a fiber product whose graphs are not all of it (the curves of the
        # triangular 8-link's chains): counted with the others by check_family
        fiber = cert.get("fiber") if cert is not None else None
        if cert is not None and cert.get("chart") is not None and cert["basis"] is P \
                and check_lift_certificate(cert, ctx, deadline):
            pass
        elif graph is not None and _graph_proved(P, graph, ctx, deadline, proved):
            fam = graph.get("family") or fiber
            if fam is not None and fam["P"] is graph["base"]:
                families.setdefault(id(fam), (fam, [], []))[1].append(index)
                continue
        elif not certified_prime(P, ctx, deadline, memo):
            raise VerificationError(f"component {P} could not be proved prime", P)
        if fiber is not None:
            families.setdefault(id(fiber), (fiber, [], []))[2].append(index)
    # all proved prime now: a prime P containing a prime Q has dim P <= dim Q, with
    # equality only for P = Q (equal reduced bases), so only Q of larger dimension are
    # tested (258 components of the 5-chain: 512 tests instead of 66,000)
    dims = [dimension_of(P, ctx) for P in primes]
    seen = {}
    for i, P in enumerate(primes):
        key = basis_key(P)
        if key in seen:
            raise VerificationError(f"component {P} is redundant: it contains "
                                    f"{primes[seen[key]]}", P)
        seen[key] = i
    for i, P in enumerate(primes):
        for j, Q in enumerate(primes):
            if i != j and dims[j] > dims[i] and contains_all(P, Q, ctx):
                raise VerificationError(f"component {P} is redundant: it contains {Q}", P)
    # a complete family of graphs has the radical of its fiber product S: S stands for
    # the intersection of its members (no elimination; decompose_graphs.check_family)
    sums, covered = [], set()
    for fam, members, others in families.values():
        S = check_family([primes[i] for i in members], fam, ctx, deadline, proved,
                         others=[primes[i] for i in others])
        if S is not None:
            sums.append(S)
            covered.update(members + others)
    if sums:
        rest = [P for i, P in enumerate(primes) if i not in covered]
        q = _outside_radical(primes, G, ctx, deadline, split=(sums, rest))
    else:
        q = _outside_radical(primes, G, ctx, deadline)
    if q is not None:
        raise VerificationError(
            f"the intersection of the components is not in the radical of the input ({q})", q)


def _graph_proved(P, graph, ctx, deadline=None, proved=None):
    """:func:`~trigfactor.decompose.graphs.check_graph` of ``P`` with its graph certificate,
    by substitution when :func:`_substituted_graph` proves ``<P> = <base> + <maps>``: then
    only the base's primality is left, :func:`check_graph` of the base with no maps (the
    same memo of proofs by shape as the families').  On 3 chains (16 graphs): 3 ms a
    graph by division, a fraction of that so.

    >>> ctx = working_context(("c", "s", "y", "v")); c, s, y, v = ctx.gens()
    >>> bctx = working_context(("c", "s", "v")); bc, bs, bv = bctx.gens()
    >>> base = gb([bc - bv, bc**2 + bs**2 - 1], bctx)
    >>> P = gb([c - v, c**2 + s**2 - 1, y + s], ctx)
    >>> _graph_proved(P, {"base": base, "names": ("c", "s", "v"), "maps": [y + s]}, ctx)
    True
    >>> _graph_proved(P, {"base": base, "names": ("c", "s", "v"), "maps": [y - s]}, ctx)
    False
    """
    base, names, maps = graph["base"], graph["names"], graph["maps"]
    proved = {} if proved is None else proved
    if _substituted_graph(P, base, names, maps, ctx, proved):
        # the base's primality, once per base: check_graph of the base itself, no maps
        key = ("prime graph base", tuple(names), _base_key(base, proved))
        if key not in proved:
            proved[key] = check_graph([to_context(g, ctx) for g in base], base, names, [], ctx,
                                      deadline, proved)
        return proved[key]
    return check_graph(P, base, names, maps, ctx, deadline, proved)


def _substituted_graph(P, base, names, maps, ctx, memo):
    """Whether ``<P> = <base> + <maps>`` is proved by substitutions (else ``False``: no
    disproof).

    ``maps`` must be ``y_i - s_i x_i`` (signs ``s_i``, distinct ``y_i`` outside ``names``,
    ``x_i`` in ``names``: the circle isometries of :func:`check_graph`'s maps), ``phi``
    the substitution ``y_i -> s_i x_i``, so ``b - phi(b)`` lies in ``<maps>`` for every
    ``b``.  ``tau`` renames the variables of ``base`` that occur in it, in order, to the
    last variables ``W`` (in order) of their groups (a variable and its copies), and
    ``sigma = phi o tau`` must be a signed permutation of the base's variables (an
    automorphism of finite order of ``Q[names]``).  The proof:

    * every ``b`` of ``P`` has ``phi(b) = 0`` (then ``b`` is in ``<maps>``), or is a
      nonzero multiple of some ``tau(g)``, ``g`` in ``base`` (then ``phi(b)`` is a
      multiple of ``phi(tau(g)) = sigma(g)``), or ``phi(b)`` is a multiple of some
      ``sigma(g)``; and every ``tau(g)`` is one of the ``b``;
    * every ``sigma(g)`` lies in ``<base>`` (divisions in the ring of the base, once per
      ``sigma``: ``memo``); for an automorphism of finite order ``sigma(I) ⊆ I`` gives
      ``sigma(I) = I`` (``sigma^-1`` is a power of ``sigma``);
    * so ``P ⊆ <base> + <maps>`` (``b ≡ phi(b)`` modulo the maps), and ``<base> =
      <sigma(base)> ⊆ <P> + <maps>`` (``sigma(g) ≡ tau(g)``), which is ``<P>`` when every
      map reduces to zero modulo ``P`` (checked).

    The graph bases the search makes (the base renamed, with the linear relations;
    ``sigma`` the identity or a symmetry of the base) pass it with no division of the
    large generators in the whole ring (``check_graph`` divides every one both ways).
    """
    cnames = ctx.names()
    if not base or tuple(base[0].context().names()) != tuple(names):
        return False
    bctx = base[0].context()
    bvars = [cnames.index(n) for n in names]          # the base's variables, in ctx
    inside = set(bvars)
    gens = ctx.gens()
    signed = signed_maps(maps, inside)
    if signed is None:
        return False
    phi, images = {}, list(gens)
    for y, (sign, x) in signed.items():
        phi[y] = (x, sign)
        images[y] = sign * gens[x]
    monic = lambda f: f * (1 / f.leading_coefficient())
    # tau: the base's variables that occur in it, in order, onto the last variables of
    # their groups (a variable and its copies y_i = s_i x_i), in order
    occurring = sorted({i for g in base for i, k in enumerate(g.degrees()) if k})
    last = {x: x for x in bvars}
    for y, (x, _) in phi.items():
        last[x] = max(last[x], y)
    W = sorted(last[bvars[x]] for x in occurring)
    bkey = _base_key(base, memo)
    memo_key = ("renamed base", tuple(names), bkey, tuple(W), cnames)
    if memo_key not in memo:
        renamed = list(gens[i] for i in bvars)
        for x, w in zip(occurring, W):
            renamed[x] = gens[w]
        memo[memo_key] = [monic(g.compose(*renamed, ctx=ctx)) for g in base]
    taus = memo[memo_key]
    # sigma = phi o tau on the base's variables (positions in the base's ring)
    sigma = list(bctx.gens())
    for x, w in zip(occurring, W):
        j, sign = phi.get(w, (w, 1))
        if j not in inside:
            return False
        sigma[x] = sign * bctx.gens()[bvars.index(j)]
    targets = [next(i for i, k in enumerate(t.degrees()) if k) for t in sigma]
    if sorted(targets) != list(range(len(sigma))):
        return False                       # not a permutation
    sym_key = ("base symmetry", tuple(names), bkey, tuple(map(str, sigma)), cnames)
    if sym_key not in memo:
        moved = [g.compose(*sigma) for g in base]
        memo[sym_key] = [monic(to_context(m, ctx)) for m in moved] if all(
            reduces_to_zero(m, base, bctx) for m in moved) else None
    sigmas = memo[sym_key]
    if sigmas is None:
        return False
    # every b: phi(b) = 0, or b a multiple of some tau(g) (phi(b) one of sigma(g)), or
    # phi(b) a multiple of some sigma(g); every tau(g) among the b
    hit = set()
    links = {}                             # signed union-find of P's linear binomials

    def root(i):
        sign = 1
        while i in links:
            i, s = links[i]
            sign *= s
        return i, sign
    for b in P:
        # (a b with phi(b) = 0 is no multiple of a tau(g): phi(tau(g)) = sigma(g) != 0)
        if len(b) == 2 and b.total_degree() == 1 and all(sum(e) == 1 for e in b.monoms()):
            (e1, e2), (c1, c2) = b.monoms(), b.coeffs()
            u, w = e1.index(1), e2.index(1)
            (ru, su), (rw, sw) = root(u), root(w)
            if ru != rw:                   # c1 u + c2 w: u = -(c2 / c1) w; sign 0 (never
                # used) when that is no sign
                links[ru] = (rw, su * sw * (-1 if c2 == c1 else 1)) if c1 * c1 == c2 * c2 \
                    else (rw, 0)
            (xu, tu), (xw, tw) = phi.get(u, (u, 1)), phi.get(w, (w, 1))
            if xu == xw and c1 * tu + c2 * tw == 0:
                continue                   # phi(b) = 0: b is a relation of the maps
        mb = monic(b)
        k = next((k for k, t in enumerate(taus) if mb == t), None)
        if k is not None:
            hit.add(k)
            continue
        f = b.compose(*images)
        if not f.is_zero():
            mf = monic(f)
            if not any(mf == t for t in sigmas):
                return False
    if len(hit) != len(taus):
        return False
    # each map y - s x in P: y and x linked by P's binomials with the sign s (a chain
    # of binomials sums to it), else by division
    for y, (x, sign) in phi.items():
        (ry, sy), (rx, sx) = root(y), root(x)
        if ry == rx and sy * sx == sign and 0 not in (sy, sx):
            continue
        q = next(q for q in maps if q.degrees()[y])
        if not reduces_to_zero(q, P, ctx):
            return False
    return True


def _base_key(base, memo):
    """``basis_key(base)``, remembered in ``memo`` by identity (the basis kept with it, so
    that the identity stays its own): the graphs of one family share their base."""
    hit = memo.get(("graph base", id(base)))
    if hit is None or hit[0] is not base:
        hit = memo[("graph base", id(base))] = (base, basis_key(base))
    return hit[1]


def _outside_radical(primes, G, ctx, deadline=None, max_products=1000, split=None):
    """An element of the intersection of ``primes`` outside the radical of ``<G>``, or ``None``.

    With ``A`` and ``B`` the intersections of the first ``m`` primes and of the others
    (``m`` the largest power of two below their number, the last step of
    :func:`intersect_all`; or of the two lists of ideals ``split``, whose radicals
    intersect to that of ``primes``), ``(A ∩ B)**2 ⊆ A B ⊆ A ∩ B``: the intersection lies in the
    radical iff every product ``a*b`` of generators does.  When a small power of each
    product reduces to zero modulo ``G`` (no Gröbner basis), the last and largest
    intersection is never computed (on the paper's Eq. (1): 0.01 s for 119 products,
    0.03 s for the intersection).  Otherwise it is, and each of its generators is
    checked: a small power, Rabinowitsch when that fails.

    Examples
    --------
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> G = gb([x**2*y], ctx)
    >>> _outside_radical([gb([x], ctx), gb([y], ctx)], G, ctx) is None
    True
    >>> _outside_radical([gb([x], ctx), gb([y - 1], ctx)], G, ctx)
    x*y - x
    """
    if split is not None and not split[1]:
        primes, split = [intersect_all(split[0], ctx, deadline)], None
    if split is not None or len(primes) > 1:
        if split is None:
            m = 1 << ((len(primes) - 1).bit_length() - 1)
            split = (primes[:m], primes[m:])
        A = intersect_all(split[0], ctx, deadline)
        B = intersect_all(split[1], ctx, deadline)
        if len(A) * len(B) <= max_products:
            check_deadline(deadline, "verification")
            # a generator in <G> itself (the circle relations) makes every product with
            # it one of <G>: no test (Eq. (1): 40 products of 70)
            A1 = [a for a in A if not reduces_to_zero(a, G, ctx)]
            B1 = [b for b in B if not reduces_to_zero(b, G, ctx)]
            if all(small_power_in(a * b, G, ctx) for a in A1 for b in B1):
                return None
        inter = intersect(A, B, ctx, deadline)
    else:
        inter = list(primes[0])
    for q in inter:
        if not radical_contains(G, q, ctx, deadline):
            return q
    return None


def intersect_all(ideals, ctx, deadline=None):
    """Reduced grevlex basis of the intersection of the ideals (generator lists), pairwise.

    A balanced tree of pairwise intersections: neighbours first, so that every
    elimination meets two ideals of similar size rather than a growing one and a
    small one (on the paper's Eq. (1), six primes: 0.075 s against 0.10 s in a chain).

    >>> ctx = working_context(["x", "y", "z"]); x, y, z = ctx.gens()
    >>> intersect_all([[x], [y], [z]], ctx)
    [x*y*z]
    """
    items = [list(I) for I in ideals]
    while len(items) > 1:
        check_deadline(deadline, "verification")
        nxt = [intersect(items[k], items[k + 1], ctx, deadline) for k in range(0, len(items) - 1, 2)]
        if len(items) % 2:
            nxt.append(items[-1])
        items = nxt
    return items[0]


@timeout_step("verify_primary")
def verify_primary(gens, pairs, ctx, deadline=None):
    """Check a primary decomposition ``[(primary, prime), ...]`` of the ideal of ``gens``.

    Checks each prime (:func:`~trigfactor.decompose.certify.certify_prime`), each
    primary (radical equal to its prime, no embedded part:
    :func:`~trigfactor.decompose.primary.is_primary_to`), distinct primes, no
    redundant component, and that the intersection equals the input ideal.

    Examples
    --------
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> X, Y = gb([x], ctx), gb([x**2, y], ctx)
    >>> verify_primary([x**2, x*y], [(X, X), (Y, gb([x, y], ctx))], ctx)
    """
    G = gb(gens, ctx, deadline=deadline)
    if is_unit(G):
        if pairs:
            raise VerificationError("the unit ideal has no component", pairs)
        return
    keys = set()
    for Q, P in pairs:
        check_deadline(deadline, "verification")
        if not certify_prime(P, ctx, deadline):
            raise VerificationError(f"associated prime {P} could not be proved prime", P)
        if not is_primary_to(Q, P, ctx, deadline):
            raise VerificationError(f"component {Q} is not primary to {P}", Q)
        k = str(P)
        if k in keys:
            raise VerificationError(f"two components have the radical {P}", P)
        keys.add(k)
    full = intersect_all([Q for Q, _ in pairs], ctx, deadline)
    if not (contains_all(G, full, ctx) and contains_all(full, G, ctx)):
        raise VerificationError("the intersection of the primary components is not the input", full)
    # Only an embedded component can be redundant: if Q_i contained the intersection of
    # the others, its prime would contain one of theirs (prime avoidance).  The others
    # are not checked (24 isolated points of a circle ideal: 552 intersections before).
    for i, (Q, P) in enumerate(pairs):
        if not any(j != i and contains_all(P, P2, ctx) for j, (_, P2) in enumerate(pairs)):
            continue
        rest = intersect_all([Q2 for j, (Q2, _) in enumerate(pairs) if j != i], ctx, deadline)
        if contains_all(Q, rest, ctx):
            raise VerificationError(f"component {Q} is redundant", Q)
