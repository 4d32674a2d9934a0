"""Prime certificates (GTZ's criterion) with a specialisation test for the field step.

:func:`certify_prime` proves that a reduced grevlex basis ``P`` generates a prime ideal.
``U`` is a maximal independent set, ``K = Q(U)``, ``x'`` the other variables, ``B`` the
reduced basis of ``P`` for a block order ``x' > U`` and ``H`` the product of the leading
coefficients (in ``Q[U]``) of its elements.  ``P`` is prime when

1. ``K[x']/P^e`` is a field, and
2. ``P = P : H^oo`` (then ``P`` is the contraction of the maximal ideal ``P^e``).

Step 1 is proved by **one fibre** (:func:`field_by_fiber`): over ``R = Q[U][1/H]`` the
basis ``B`` has unit leading coefficients, so ``M = R[x']/P`` is a free ``R``-module on the
``D`` standard monomials; at a rational point ``u0`` with ``H(u0) != 0`` the fibre
``M/m M = Q[x']/B(u0)`` has dimension ``D``, and if it is a field then ``M_m`` is a finite
free algebra over the regular local ring ``R_m`` whose closed fibre is a field: a regular
local ring, hence a domain, and ``K[x']/P^e``, a localisation of it of finite dimension
over ``K``, is a field.  The fibre is a field when the characteristic polynomial of a
linear form on it is irreducible of degree ``D`` (FLINT, univariate over Q).  By Hilbert's
irreducibility theorem a field ``K[x']/P^e`` has such fibres at most rational points, so a
few tries suffice; only when they all fail does the certificate fall back to a minimal
polynomial over ``K`` (:func:`minimal_polynomial`, a block basis with one more variable),
which can also *disprove* primality.

Measured on the "skew" component of the triangular 8-link (5 variables, ``D = 8``, no
variable primitive over ``K = Q(L)``): the minimal-polynomial route did not finish in
40 minutes, the fibre test takes milliseconds.

References: Gianni, Trager, Zacharias (1988); Kalkbrener, *On the stability of Gröbner
bases under specializations* (1997); Matsumura, *Commutative Ring Theory*, Thm. 14.3.
"""

import random
import time

import flint

from trigfactor.groebner.ideal_ops import (basis_key, block_order, check_deadline, contains_all,
                                           fresh_name, gb,
                                      grevlex_of, independent_set, is_unit, leading_exponents,
                                      to_context, working_context)
from trigfactor.errors import IdealError, TimeoutExceeded, timeout_step
from trigfactor.groebner.fglm import form_matrix, multiplication_maps, standard_monomials
from trigfactor.groebner.hilbert import saturation
from trigfactor.groebner.reduction import leading_monomial, reduce_many
from trigfactor.factoring.flint_factor import factor as flint_factor

__all__ = ["certify_prime", "certified_prime", "is_graph_over_circles", "zero_dim_data", "field_by_fiber",
           "minimal_polynomial", "irreducible_z_factors", "independent_sets", "normalize",
           "poly_key"]


def poly_key(p):
    """A hashable key of a polynomial (its text); equal polynomials, equal keys.

    >>> ctx = working_context(["x"]); x, = ctx.gens()
    >>> poly_key(2*x + 1) == poly_key(1 + x + x)
    True
    """
    return str(p)


def normalize(p):
    """``p`` divided by its leading coefficient (context order), ``0`` stays ``0``.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> normalize(3*x - 6*y)
    x - 2*y
    """
    if p.is_zero():
        return p
    return p / p.leading_coefficient()


def _lc_in(g, order, xs):
    """Leading ``x'``-monomial exponents of ``g`` (block order, ``x'`` first) and its
    coefficient, a polynomial in the remaining variables."""
    lm = leading_monomial(g, order)
    xpart = tuple(lm[i] for i in xs)
    ctx = g.context()
    terms = {}
    for e, c in zip(g.monoms(), g.coeffs()):
        if tuple(e[i] for i in xs) == xpart:
            e2 = list(e)
            for i in xs:
                e2[i] = 0
            terms[tuple(e2)] = c
    return xpart, ctx.from_dict(terms)


def zero_dim_data(G, ctx, U, deadline=None, memo=None):
    """Block basis of ``I`` for ``x' > U``, ``dim_K K[x']/I^e`` and the leading coefficients.

    Parameters
    ----------
    G : list of fmpq_mpoly
        Generators (any basis) of ``I`` in ``ctx``.
    U : tuple of int
        A maximal independent set of variable indices.
    memo : dict, optional
        Remembers the block basis (see :func:`~trigfactor.groebner.ideal_ops.gb`).

    Returns
    -------
    (list, MonomialOrder, int, list)
        The reduced block basis, its order, the ``K``-dimension and the distinct
        normalised irreducible factors of the leading coefficients (in ``Q[U]``).

    Examples
    --------
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> B, order, D, h = zero_dim_data([x**2*y - 1], ctx, (1,))
    >>> D, h
    (2, [y])
    """
    names = ctx.names()
    xs = tuple(i for i in range(ctx.nvars()) if i not in U)
    if U:
        order = block_order([[names[i] for i in xs], [names[i] for i in U]])
    else:
        order = grevlex_of(ctx)
    B = gb(G, ctx, order, deadline=deadline, memo=memo)
    leads, hfac = [], {}
    for g in B:
        xpart, lc = _lc_in(g, order, xs)
        leads.append(xpart)
        if not lc.is_constant():
            for f, _ in flint_factor(lc)[1]:
                f = normalize(f)
                hfac.setdefault(poly_key(f), f)
    D = len(standard_monomials(leads, len(xs), limit=100000))
    return B, order, D, list(hfac.values())


def field_by_fiber(B, ctx, U, D, hs, rng=None, tries=12, deadline=None):
    """``True`` if a fibre proves ``K[x']/I^e`` a field (module docstring); else ``None``.

    ``B``, ``D`` and ``hs`` are what :func:`zero_dim_data` returned for ``U``.  ``None``
    is no disproof: no fibre tried was a field.

    Examples
    --------
    >>> ctx = working_context(["x", "y", "u"]); x, y, u = ctx.gens()
    >>> B, _, D, hs = zero_dim_data([x**2 - u, y**2 - 2], ctx, (2,))
    >>> field_by_fiber(B, ctx, (2,), D, hs)           # y - x is primitive, degree 4
    True
    >>> B, _, D, hs = zero_dim_data([x**2 - u, y**2 - 4*u], ctx, (2,))
    >>> field_by_fiber(B, ctx, (2,), D, hs) is None   # (y - 2x)(y + 2x): never a field
    True
    """
    if D == 1:
        return True
    rng = rng or random.Random(1)
    names = ctx.names()
    xs = [i for i in range(ctx.nvars()) if i not in U]
    fctx = working_context([names[i] for i in xs])
    for attempt in range(tries):
        check_deadline(deadline, "prime certificate")
        spread = 3 + 4 * attempt
        u0 = {names[i]: flint.fmpq(rng.randint(-spread, spread)) for i in U}
        # H(u0) = 0 for H the product of the hs, tested factor by factor: the product
        # itself can be too large to form (one uninterruptible FLINT product ran for
        # minutes on a 5-angle loop)
        if U and any(h.subs(u0).is_zero() for h in hs):
            continue
        fiber = [g.subs(u0).project_to_context(fctx) if U else to_context(g, fctx) for g in B]
        F = gb(fiber, fctx, deadline=deadline)
        if is_unit(F):
            continue
        std = standard_monomials([p.monoms()[0] for p in F], len(xs))
        if len(std) != D:
            continue                       # cannot happen when H(u0) != 0; be safe
        form = fctx.from_dict({tuple(int(j == k) for j in range(len(xs))): rng.randint(1, 9)
                               for k in range(len(xs))})
        index = {m: k for k, m in enumerate(std)}
        images = reduce_many([form * fctx.from_dict({m: 1}) for m in std], F,
                              grevlex_of(fctx), fctx)
        M = flint.fmpq_mat(D, D)
        for col, img in enumerate(images):
            for e, c in zip(img.monoms(), img.coeffs()):
                M[index[tuple(e)], col] = c
        chi = M.charpoly()
        _, facs = flint_factor(chi)
        if len(facs) == 1 and facs[0][1] == 1:
            return True
    return None


def minimal_polynomial(B, ctx, U, xs, form, deadline=None):
    """Minimal polynomial over ``Q(U)`` of ``form`` (a variable index or a dict of
    coefficients ``{index: int}``) modulo the ideal of ``B``.

    Returns ``(mu, zctx, zvar)``: ``mu`` in ``zctx`` (primitive over ``Q[U]``),
    where the form is the generator ``zvar`` of ``zctx``.
    """
    names = ctx.names()
    if not U:
        fast = _minimal_polynomial_by_matrix(B, ctx, form, deadline)
        if fast is not None:
            return fast
    if isinstance(form, int):
        rest = [names[i] for i in xs if i != form]
        blocks = ([rest] if rest else []) + [[names[form]]] + ([[names[i] for i in U]] if U else [])
        order = block_order(blocks)
        polys = gb(B, ctx, order, deadline=deadline)
        zctx, zi = ctx, form
    else:
        z = fresh_name("_z", names)
        zctx = working_context(list(names) + [z])
        zi = ctx.nvars()
        zg = zctx.gens()
        lin = zg[zi] - sum((c * zg[i] for i, c in form.items()), zctx.from_dict({}))
        blocks = [[names[i] for i in xs], [z]] + ([[names[i] for i in U]] if U else [])
        order = block_order(blocks)
        polys = gb([to_context(g, zctx) for g in B] + [lin], zctx, order, deadline=deadline)
    xother = [i for i in xs if i != zi]
    best = None
    for g in polys:
        d = g.degrees()
        if any(d[i] for i in xother):
            continue
        if d[zi] == 0:
            raise IdealError("the ideal meets Q[U]: U is not independent", g)
        if best is None or d[zi] < best.degrees()[zi]:
            best = g
    if best is None:
        raise IdealError("no univariate element: the ideal is not zero-dimensional over K", B)
    return best, zctx, zi


#: Largest quotient dimension for which a minimal polynomial over Q comes from the matrix
#: of the form (exact linear algebra) rather than from an elimination basis.
MATRIX_MINPOLY_LIMIT = 400


def _minimal_polynomial_by_matrix(B, ctx, form, deadline=None):
    """:func:`minimal_polynomial` for a zero-dimensional ideal over Q: the minimal
    polynomial of the multiplication matrix of the form on the standard monomials
    (FLINT, exact); ``None`` past :data:`MATRIX_MINPOLY_LIMIT` monomials.

    The elimination basis with one more variable that it replaces took seconds on
    zero-dimensional circle ideals that Singular decomposes in 0.2 s.
    """
    G = gb(B, ctx, deadline=deadline)
    if is_unit(G):
        raise IdealError("the ideal meets Q[U]: U is not independent", G)
    order = grevlex_of(ctx)
    try:
        std = standard_monomials(leading_exponents(G, ctx), ctx.nvars(),
                                  limit=MATRIX_MINPOLY_LIMIT)
    except IdealError:
        return None
    check_deadline(deadline, "minimal polynomial")
    cols = multiplication_maps(G, order, ctx, std)
    coeffs = {form: 1} if isinstance(form, int) else form
    mp = form_matrix(cols, coeffs, len(std)).minpoly()
    if isinstance(form, int):
        zctx, zi = ctx, form
    else:
        zctx = working_context(list(ctx.names()) + [fresh_name("_z", ctx.names())])
        zi = ctx.nvars()
    n = zctx.nvars()
    mu = zctx.from_dict({tuple(k if j == zi else 0 for j in range(n)): c
                         for k, c in enumerate(mp.coeffs()) if c != 0})
    return mu, zctx, zi


def irreducible_z_factors(mu, zi):
    """Distinct irreducible factors of ``mu`` of positive degree in generator ``zi``,
    with multiplicities."""
    out = []
    for f, e in flint_factor(mu)[1]:
        if f.degrees()[zi] > 0:
            out.append((normalize(f), int(e)))
    return out


def independent_sets(lead_exps, nvars):
    """All independent sets of the largest size (their size is the dimension).

    >>> independent_sets([(1, 1, 0), (0, 0, 2)], 3)
    [(0,), (1,)]
    """
    from itertools import combinations
    first = independent_set(lead_exps, nvars)
    if first is None:
        return []                                   # the unit ideal
    supports = [frozenset(i for i, e in enumerate(m) if e) for m in lead_exps]
    return [U for U in combinations(range(nvars), len(first))
            if not any(s <= set(U) for s in supports)]


def _field_by_minimal_polynomials(B, ctx, U, D, rng, tries, deadline):
    """``True`` (field), ``False`` (a minimal polynomial factors: no field) or ``None``."""
    xs = tuple(i for i in range(ctx.nvars()) if i not in U)
    forms = list(xs) + [None] * tries
    for form in forms:
        if form is None:
            form = {i: rng.randint(-7, 7) or 1 for i in xs}
        mu, _, zi = minimal_polynomial(B, ctx, U, xs, form, deadline)
        facs = irreducible_z_factors(mu, zi)
        if len(facs) != 1 or facs[0][1] != 1:
            return False
        if facs[0][0].degrees()[zi] == D:
            return True
    return None


def _zero_dim_candidates(G, ctx, max_sets, deadline, memo=None):
    """:func:`zero_dim_data` for up to ``max_sets`` maximal independent sets, cheapest first.

    The cost is that of the saturations a certificate needs: the number and total degree
    of the leading coefficients.  Block bases are cheap next to saturations (on a fibre
    product of two triangular 4R chains: 0.01-0.03 s each, against one leading coefficient
    for ``U = {L}`` and four of degrees 2 to 8 for ``U`` an angle).
    """
    n = ctx.nvars()
    lead = leading_exponents(G, ctx)
    first = independent_set(lead, n)
    sets = [first] + [U for U in reversed(independent_sets(lead, n)) if U != first]
    candidates, budget = [], None
    for U in sets[:max_sets]:
        start = time.monotonic()
        if budget is None:
            B, _, D, hs = zero_dim_data(G, ctx, U, deadline, memo)
            # the other sets may cost orders of magnitude more (a 53-element basis: 0.1 s
            # for U = {L}, no answer in 270 s for an angle): they get a budget
            budget = max(0.2, 3 * (time.monotonic() - start))
        else:
            stop = start + budget if deadline is None else min(start + budget, deadline)
            try:
                B, _, D, hs = zero_dim_data(G, ctx, U, stop)
            except TimeoutExceeded:
                check_deadline(deadline)
                continue
        # total degree first: the saturations (or non-zero-divisor tests) grow with the
        # degree far faster than with the number (issue 15's first hanging ideal: degrees
        # 1, 1, 3, 3, 6, 6 over U = {L} take 3 s, degrees 2, 2, 6, 12, 14 over an angle 50 s)
        cost = (sum(h.total_degree() for h in hs), len(hs))
        candidates.append((cost, len(candidates), U, B, D, hs))
        if cost <= (2, 1):
            break                      # at most one cheap saturation: not worth a search
    candidates.sort(key=lambda c: c[:2])
    return candidates


def is_graph_over_circles(P, ctx):
    """Whether the ideal of ``P`` is, by its generators alone, a graph over circles: prime.

    The test: every generator of degree one, ``a y + t``, has a variable ``y`` that occurs
    in no other generator (and each its own); the others are, up to a scalar,
    ``u**2 + w**2 - 1`` on pairwise disjoint pairs of the remaining variables.  Then
    ``Q[x]/<P>`` is ``Q[x minus the y's]`` modulo those circle relations: a tensor product
    of circles and lines, geometrically integral each, hence a domain.  No basis is
    needed (the components ``L = +-25`` of the paper's Eq. (1), ``phi_b = pi - phi_a`` and
    ``psi_b = pi - psi_a``: about 6 ms each by the fibre certificate, 0.1 ms so).

    >>> ctx = working_context(["c1", "s1", "c2", "s2", "L"]); c1, s1, c2, s2, L = ctx.gens()
    >>> is_graph_over_circles([L - 25, c1 + c2, s1 - s2, c2**2 + s2**2 - 1], ctx)
    True
    >>> is_graph_over_circles([L - 25, c1 + c2, c2**2 + s2**2 - 1, c1**2 + s1**2 - 1], ctx)
    False
    """
    occurs = [{i for i, d in enumerate(g.degrees()) if d} for g in P]
    solved, rest = set(), []
    for k, g in enumerate(P):
        if g.total_degree() != 1:
            rest.append(k)
            continue
        elsewhere = set().union(*(occurs[j] for j in range(len(P)) if j != k))
        free = sorted(occurs[k] - elsewhere - solved)
        if not free:
            return False
        solved.add(free[0])
    used = set()
    for k in rest:
        g = P[k]
        vs = occurs[k]
        if len(vs) != 2 or vs & (used | solved) or len(g) != 3:
            return False
        u, w = (ctx.gens()[i] for i in sorted(vs))
        if g != g.leading_coefficient() * (u**2 + w**2 - 1):
            return False
        used |= vs
    return True


@timeout_step("certify_prime")
def certify_prime(P, ctx, deadline=None, tries=6, rng=None, max_sets=4, fiber_tries=12,
                  minimal_polynomials=True, memo=None):
    """Prove that the ideal of the reduced grevlex basis ``P`` is prime; ``False`` if no proof found.

    The proof (module docstring): for a maximal independent set ``U``, ``K[x']/P^e`` is a
    field (one fibre, or a minimal polynomial over ``K``) and ``P = P : h^oo`` for the
    leading coefficients ``h`` of the block basis.  Up to ``max_sets`` independent sets
    are looked at (their block bases are cheap) and the one with the fewest, lowest
    degree leading coefficients is used: those are the saturations to pay for.
    ``fiber_tries`` fibres are tried per set; ``minimal_polynomials=False`` gives up
    (``False``) when none is a field instead of computing minimal polynomials over ``K``,
    which can cost far more than the rest (450 s on a non-prime fiber product of Eq. (1)).
    ``memo`` (a dict) remembers the first block basis (:func:`zero_dim_data`).

    Examples
    --------
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> certify_prime(gb([x**2 - 2, y], ctx), ctx), certify_prime(gb([x**2 - 1], ctx), ctx)
    (True, False)
    >>> certify_prime(gb([x**2 - 2, y**2 - 2], ctx), ctx)     # (x - y)(x + y) is in it
    False
    >>> certify_prime(gb([x*y, x**2], ctx), ctx)               # embedded point at the origin
    False
    """
    rng = rng or random.Random(1)
    if not P or is_unit(P):
        return bool(not P)
    if is_graph_over_circles(P, ctx):
        return True
    candidates = _zero_dim_candidates(P, ctx, max_sets, deadline, memo)
    for _, _, U, B, D, hs in candidates:
        field = field_by_fiber(B, ctx, U, D, hs, rng, tries=fiber_tries, deadline=deadline)
        if field:
            break
    else:
        if not minimal_polynomials:
            return False
        # no fibre was a field: the minimal polynomials decide (and may disprove)
        _, _, U, B, D, hs = candidates[0]
        field = _field_by_minimal_polynomials(B, ctx, U, D, rng, tries, deadline)
    if not field:
        return False
    nzd_memo = {}
    for h in hs:
        # P : h^oo = P, proved by a Hilbert series comparison when h is a non-zero-divisor
        # modulo P (P itself comes back), else by the saturation itself
        S = saturation(P, h, ctx, deadline, nzd_memo)
        if S is not P and not contains_all(P, S, ctx):
            return False
    return True


def certified_prime(P, ctx, deadline=None, memo=None, **options):
    """:func:`certify_prime` of the reduced grevlex basis ``P`` (``options`` passed on),
    remembering each proof in the dict ``memo`` by the ring's names and the basis.

    A ``True`` of :func:`certify_prime`, with any options, is a proof that the ideal is
    prime; the reduced basis and the ring determine the ideal.  So a prime the search
    proved (the blocks strategy's prime sums and curves from fibres) is not proved again
    by the verification, which is handed the run's memo (the triangular 8-link's curve of
    degree 8: 40 ms).  ``False`` is not remembered (other options may still succeed).

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> memo = {}
    >>> certified_prime(gb([x**2 - 2, y], ctx), ctx, memo=memo)
    True
    >>> sum(key[0] == "certified prime" for key in memo)       # the proof, remembered
    1
    >>> certified_prime(gb([x**2 - 2, y], ctx), ctx, memo=memo, max_sets=0)   # remembered
    True
    """
    if memo is None:
        return certify_prime(P, ctx, deadline, **options)
    key = ("certified prime", tuple(ctx.names()), basis_key(P))
    if memo.get(key) is True:
        return True
    # (the memo also keeps the block basis: a curve's degree over v computes the same one)
    ok = certify_prime(P, ctx, deadline, **dict({"memo": memo}, **options))
    if ok:
        memo[key] = True
    return ok
