"""Curves from their fibres, and degrees from Hilbert series (for the fibre-product split).

:func:`curve_from_fibers` finds the prime of a one-dimensional ideal ``G`` whose only
one-dimensional component it is, without any elimination basis of ``G``: the fibres
``G + <u - u0>`` over a few dozen rational values of an independent variable ``u`` are
zero-dimensional and cheap; Buchberger-Moeller on their union (modulo primes, with
rational reconstruction) gives the low-degree part of the ideal of the curve (Bezout: a
polynomial of degree ``k`` that vanishes at more than ``k e`` points of an irreducible
curve of degree ``e`` vanishes on it).  Nothing of this is trusted.  The candidate ``C``
is returned only when ``G ⊆ C``, ``dim C = dim G = 1`` and ``degree(C) = degree(G)``
(:func:`degree`: the leading coefficient of the Hilbert polynomial, which for ``G``
counts every top-dimensional component with its multiplicity); once the caller has
proved ``C`` prime, ``C`` is the only one-dimensional minimal prime of ``G`` (a prime
between ``G`` and ``C`` is top-dimensional, and the degrees leave room for no other
top-dimensional component, nor for a multiplicity above one).

:func:`fiber_product_curve` does the same for the curve of a fibre product ``P + Q`` over
``v`` on which extra polynomials vanish, from the fibres of ``P`` and ``Q`` alone, and
:func:`last_curve` accepts it when it completes the count of the product's degree over
``Q(v)`` (the members found so far, graphs, plus it: proved prime, a curve over ``v``).

Measured on the fibre products of the triangular 8-link's two chains (9 variables,
bases of 33-41 elements): 0.3-0.4 s per component, where the chart search took 71 s
(half-turn image) and did not finish in 40 minutes (the "skew" component).

References: Marinari, Moeller, Mora, *Gröbner bases of ideals defined by functionals*
(1993); Bayer, Stillman, *Computation of Hilbert functions* (1992); Becker, Weispfenning,
*Gröbner Bases*, 9.3.
"""

import heapq
import math
import time

import flint
import numpy as np

from trigfactor.groebner.ideal_ops import (basis_key, check_deadline, contains_all, dimension_of, gb,
                                           grevlex_of, is_unit, leading_exponents, to_context,
                                           working_context)
from trigfactor.decompose.certify import (certified_prime, certify_prime,  # noqa: F401 (doctests)
                                          independent_sets)
from trigfactor.decompose.graphs import curve_degree
from trigfactor.errors import IdealError, timeout_step
from trigfactor.groebner.fglm import is_zero_dimensional, multiplication_maps, standard_monomials
from trigfactor.groebner.hilbert import hilbert_numerator

__all__ = ["curve_from_fibers", "fiber_product_curve", "last_curve", "degree", "hilbert_numerator"]


def degree(basis, ctx):
    """``(e, d)``: dimension ``d`` and degree ``e`` of the ideal of a reduced grevlex basis.

    ``e`` is the leading coefficient (times ``d!``) of the affine Hilbert polynomial, read
    off the leading monomials: the sum, over the ``d``-dimensional primary components,
    of their multiplicity times the degree of their closure.  ``(0, -1)`` for the unit
    ideal.

    Examples
    --------
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> degree(gb([y**2 - x**3], ctx), ctx), degree(gb([x**2], ctx), ctx)   # a double line: 2
    ((3, 1), (2, 1))
    """
    if is_unit(basis):
        return 0, -1
    n = ctx.nvars()
    d = dimension_of(basis, ctx)
    if not basis:
        return 1, n
    num = hilbert_numerator(leading_exponents(basis, ctx), n)
    q, r = divmod(num, flint.fmpz_poly([1, -1]) ** (n - d))
    if not r.is_zero():
        raise IdealError("Hilbert numerator not divisible by (1 - t)^codim", basis)
    return int(q(1)), d


# --------------------------------------------------------------------------- curves from fibres

# Primes below 2**20: a product of two residues fits 40 bits, a D-term dot product int64.
_BM_PRIMES = (1048573, 1048571, 1048559, 1048549, 1048517, 1048507, 1048447, 1048433,
              1048423, 1048391, 1048387, 1048367)


def _fiber(G, ctx, ui, u0):
    """``(basis, fctx)`` of ``G + <x_ui - u0>`` in the other variables, or ``None`` when it
    is empty or not zero-dimensional."""
    names = ctx.names()
    fctx = working_context([nm for i, nm in enumerate(names) if i != ui])
    F = [g.subs({names[ui]: flint.fmpq(u0)}) for g in G]
    F = [p.project_to_context(fctx) for p in F if not p.is_zero()]
    B = gb(F, fctx)
    if not B or is_unit(B):
        return None
    if not is_zero_dimensional([g.monoms()[0] for g in B], range(fctx.nvars())):
        return None
    return B, fctx


def _fiber_algebra(B, fctx):
    """Standard monomials and exact multiplication maps of ``Q[x]/<B>`` (zero-dimensional):
    ``(std, maps, one)`` with ``maps[j][k]`` the normal form of ``x_j * std[k]`` as a dict
    ``{row: fmpq}`` and ``std[one] = 1``."""
    std = standard_monomials([g.monoms()[0] for g in B], fctx.nvars())
    return std, multiplication_maps(B, grevlex_of(fctx), fctx, std), 0


def _mod(c, p):
    q = int(c.q) % p
    if not q:
        raise ZeroDivisionError
    return int(c.p) % p * pow(q, -1, p) % p


def _bm_walk(fibers, ui, n, p, kmax, deadline):
    """Buchberger-Moeller modulo ``p`` on the union of the fibres, grevlex on all ``n``
    variables (``x_ui`` acts on the fibre over ``u0`` as ``u0``), up to degree ``kmax``.

    Returns ``(stair, relations)``: the standard monomials in walk order, and for each
    new leading monomial ``m`` the residues ``{b: c}`` with ``m = sum c b`` on the fibres.
    """
    blocks = []
    for u0, (std, maps, one) in fibers:
        D = len(std)
        mats = []
        for cols in maps:
            a = np.zeros((D, D), dtype=np.int64)
            for k, v in enumerate(cols):
                for r, c in v.items():
                    a[r, k] = _mod(c, p)
            mats.append(a)
        blocks.append((D, mats, _mod(flint.fmpq(u0), p), one))
    offs = [0]
    for b in blocks:
        offs.append(offs[-1] + b[0])
    xpos = {j: k for k, j in enumerate(j for j in range(n) if j != ui)}

    def times(v, j):
        out = np.empty_like(v)
        for (D, mats, u0p, _), o in zip(blocks, offs):
            seg = v[o:o + D]
            out[o:o + D] = seg * u0p % p if j == ui else mats[xpos[j]] @ seg % p
        return out

    key = lambda m: (sum(m), tuple(-x for x in reversed(m)))      # grevlex
    v0 = np.zeros(offs[-1], dtype=np.int64)
    for (_, _, _, one), o in zip(blocks, offs):
        v0[o + one] = 1
    start = (0,) * n
    heap = [(key(start), start, None, None)]
    seen, stair, vecs, rows, lms, rels = set(), [], {}, [], [], {}
    while heap:
        _, m, j, pred = heapq.heappop(heap)
        if m in seen or any(all(a <= b for a, b in zip(l, m)) for l in lms):
            continue
        if sum(m) > kmax:
            break
        check_deadline(deadline)
        seen.add(m)
        v = v0.copy() if pred is None else times(vecs[pred], j)
        # rows hold (pivot, reduced vector, its combination of stair vectors)
        w, comb = v.copy(), np.zeros(len(stair) + 1, dtype=np.int64)
        for piv, row, c in rows:
            f = w[piv]
            if f:
                w = (w - f * row) % p
                comb[:len(c)] = (comb[:len(c)] - f * c) % p
        nz = np.flatnonzero(w)
        if not len(nz):
            rels[m] = {stair[b]: int(-comb[b] % p) for b in range(len(stair)) if comb[b]}
            lms.append(m)
            continue
        comb[len(stair)] = 1
        inv = pow(int(w[nz[0]]), -1, p)
        rows.append((int(nz[0]), w * inv % p, comb * inv % p))
        stair.append(m)
        vecs[m] = v
        for i in range(n):
            c = m[:i] + (m[i] + 1,) + m[i + 1:]
            if c not in seen:
                heapq.heappush(heap, (key(c), c, i, m))
    return stair, rels


def _rational(a, M):
    """The fraction ``r/s`` with ``r = a s mod M`` and ``|r|, |s| <= sqrt(M/2)``, or ``None``."""
    bound = math.isqrt(M // 2)
    r0, r1, s0, s1 = M, a % M, 0, 1
    while r1 > bound:
        q = r0 // r1
        r0, r1, s0, s1 = r1, r0 - q * r1, s1, s0 - q * s1
    if s1 == 0 or abs(s1) > bound or math.gcd(r1, abs(s1)) != 1:
        return None
    return flint.fmpq(r1, s1) if s1 > 0 else flint.fmpq(-r1, -s1)


def _bm_candidates(fibers, ui, ctx, kmax, deadline):
    """Polynomials of degree ``<= kmax`` vanishing on the fibres: the walk modulo several
    primes, combined by CRT (primes whose staircase differs from the majority's are
    unlucky and dropped) and lifted by rational reconstruction; ``None`` when the lift
    does not settle within the primes available."""
    n = ctx.nvars()
    groups, last = {}, {}
    for p in _BM_PRIMES:
        try:
            stair, rels = _bm_walk(fibers, ui, n, p, kmax, deadline)
        except ZeroDivisionError:
            continue                                # p divides a denominator
        sig = (tuple(stair), tuple(sorted((m, tuple(sorted(r))) for m, r in rels.items())))
        acc = groups.get(sig)
        if acc is None:
            groups[sig] = [p, {m: dict(r) for m, r in rels.items()}]
        else:
            M, vals = acc
            inv = pow(M, -1, p)
            for m, r in rels.items():
                for b, c in r.items():
                    a = vals[m][b]
                    vals[m][b] = a + M * ((c - a) * inv % p)
            acc[0] = M * p
        M, vals = groups[sig]
        polys = []
        for m, r in vals.items():
            d = {m: flint.fmpq(1)}
            for b, c in r.items():
                q = _rational(c, M)
                if q is None:
                    break
                d[b] = -q
            else:
                polys.append(ctx.from_dict(d))
                continue
            polys = None
            break
        if polys is not None:
            text = sorted(str(q) for q in polys)
            if last.get(sig) == text:
                return polys                        # two primes agree: settled
            last[sig] = text
    return None


@timeout_step("curve from fibres")
def curve_from_fibers(G, ctx, deadline=None, max_fibers=150):
    """The prime of the one-dimensional part of ``G``, when that part is one prime of
    multiplicity one; ``None`` otherwise (or when the fibres do not show it).

    Parameters
    ----------
    G : list of fmpq_mpoly
        A reduced grevlex basis of a one-dimensional ideal in ``ctx``.
    max_fibers : int
        Most fibres computed.

    Returns
    -------
    list of fmpq_mpoly or None
        A reduced grevlex basis ``C`` with ``G ⊆ C``, ``dim C = 1`` and
        ``degree(C) = degree(G)``.  The caller still has to prove ``C`` prime (then
        ``C`` is the only one-dimensional minimal prime of ``G``, see the module
        docstring); with several one-dimensional components ``C`` (if found) is
        their intersection, which is not prime.

    Examples
    --------
    >>> from trigfactor.groebner.ideal_ops import intersect
    >>> ctx = working_context(["x", "y", "z"]); x, y, z = ctx.gens()
    >>> P = gb([y**2 - x**3, z - x*y], ctx)
    >>> G = intersect(P, [x - 2, y - 5, z - 7], ctx)     # the curve and a point off it
    >>> C = curve_from_fibers(G, ctx)
    >>> C == P, certify_prime(C, ctx)
    (True, True)
    >>> C2 = curve_from_fibers(intersect(P, [x - 2*y, z], ctx), ctx)   # and a line
    >>> C2 is None or not certify_prime(C2, ctx)
    True
    """
    e, d = degree(G, ctx)
    if d != 1:
        return None
    n = ctx.nvars()
    lead = leading_exponents(G, ctx)
    sets = [U[0] for U in independent_sets(lead, n)]
    # the variable whose fibres are cheapest (a fibre costs from ms to 0.3 s here)
    probe, best = 7, None
    for ui in sets:
        check_deadline(deadline)
        t0 = time.perf_counter()
        F = _fiber(G, ctx, ui, probe)
        if F is not None and (best is None or time.perf_counter() - t0 < best[0]):
            best = (time.perf_counter() - t0, ui, F)
    if best is None:
        return None
    _, ui, F = best
    C = _interpolated_curve(lambda u0: _fiber(G, ctx, ui, u0), ui, ctx, e, G,
                            max(g.total_degree() for g in G) + 2, deadline, max_fibers,
                            first=(probe, F))
    if C is None:
        return None
    return C if degree(C, ctx)[0] == e else None


def _interpolated_curve(fiber, ui, ctx, e, G, kcap, deadline, max_fibers, first=None,
                        size=None):
    """The reduced basis ``C`` of the polynomials of degree ``<= k`` (``k = 2 ..
    kcap``) vanishing on the fibres ``fiber(u0)`` (``(basis, fctx)`` or ``None``) over
    enough values ``u0`` of ``x_ui``, for a curve of degree at most ``e``: the first
    with ``dim C = 1`` and ``G ⊆ C``, else ``None``.  ``size``: the fibre size the
    curve must have (generic fibres of another size: ``None``).  Nothing is proved here."""
    fibers, sizes = [], {}
    if first is not None:
        alg = _fiber_algebra(*first[1])
        fibers.append((first[0], alg))
        sizes[len(alg[0])] = 1
    skip = None if first is None else first[0]
    u0s = (u0 for u0 in (k // 2 * (1 if k % 2 else -1) for k in range(2, 4 * max_fibers))
           if u0 != skip)
    for k in range(2, kcap + 1):
        while True:
            if sizes:
                D = max(sizes, key=sizes.get)       # the generic fibre: the most common size
                have = [f for f in fibers if len(f[1][0]) == D]
                if len(fibers) >= 5 and D * len(have) > k * e + D:
                    if size is not None and D != size:
                        return None
                    break
            if len(fibers) >= max_fibers:
                return None
            check_deadline(deadline)
            u0 = next(u0s)
            F = fiber(u0)
            if F is None:
                continue
            alg = _fiber_algebra(*F)
            sizes[len(alg[0])] = sizes.get(len(alg[0]), 0) + 1
            fibers.append((u0, alg))
        polys = _bm_candidates(have, ui, ctx, k, deadline)
        if not polys:
            continue
        C = gb(polys, ctx, deadline=deadline)
        if is_unit(C) or dimension_of(C, ctx) != 1 or not contains_all(C, G, ctx):
            continue
        return C
    return None


@timeout_step("curve from fibres")
def fiber_product_curve(G, blocks, extra, ctx, v, size, e, deadline=None, max_fibers=150):
    """A candidate for the curve of the fiber product ``S = B_1 + ... + B_m`` over ``v``
    on which the polynomials ``extra`` vanish: ``None`` or a reduced basis ``C`` with
    ``dim C = 1`` and ``G ⊆ C`` (``G`` a reduced basis of ``S``).

    ``blocks`` are ``(basis, names)``: curves over ``v`` in the rings of ``names``,
    sharing only ``v``.  The fibre of ``S + <extra>`` over ``v = u0`` is the union of
    the blocks' fibres (disjoint variables) plus ``extra``: small bases, where
    :func:`curve_from_fibers` needs the basis of ``S + <extra>`` first (160 ms on the
    triangular 8-link, its fibres 22 ms each against 12 ms here).  ``size`` is the
    number of points the curve has over a generic ``u0`` (its degree over ``Q(v)``), ``e``
    a bound on its degree (Bezout's bound on the points needed).  Nothing is proved:
    the caller proves ``C`` prime and counts it (the fiber product's degrees).

    Examples
    --------
    >>> ctx = working_context(["x", "y", "v"]); x, y, v = ctx.gens()
    >>> bx, by = working_context(["x", "v"]), working_context(["y", "v"])
    >>> P, Q = gb([bx.gens()[0]**2 - bx.gens()[1]], bx), gb([by.gens()[0]**2 - by.gens()[1]], by)
    >>> G = gb([x**2 - v, y**2 - v], ctx)          # y = x and y = -x over Q(v)
    >>> fiber_product_curve(G, [(P, ("x", "v")), (Q, ("y", "v"))], [x + y], ctx, "v", 2, 2)
    [x + y, y^2 - v]
    """
    names = ctx.names()
    ui = names.index(v)
    fctx = working_context([nm for nm in names if nm != v])
    rings = []
    for B, bn in blocks:
        bctx = working_context(tuple(bn))
        sub = working_context([nm for nm in bn if nm != v])
        rings.append(([to_context(p, bctx) for p in B], sub))

    def fiber(u0):
        value = {v: flint.fmpq(u0)}
        F = []
        for B, sub in rings:
            part = [p.subs(value) for p in B]
            # (the union of reduced bases in disjoint variables is one: no pair to form)
            F += [to_context(g, fctx) for g in
                  gb([p.project_to_context(sub) for p in part if not p.is_zero()], sub)]
        F += [p.subs(value).project_to_context(fctx) for p in extra]
        B = gb([p for p in F if not p.is_zero()], fctx, deadline=deadline)
        if not B or is_unit(B) or not is_zero_dimensional([g.monoms()[0] for g in B],
                                                          range(fctx.nvars())):
            return None
        return B, fctx

    return _interpolated_curve(fiber, ui, ctx, e, G, max(g.total_degree() for g in G) + 2,
                               deadline, max_fibers, size=size)


def last_curve(ctx, G, blocks, v, extra, known, out, count, deadline=None, memo=None):
    """Whether the curve of ``S + <extra>`` completes ``count`` (then appended to ``out``).

    ``S = P + Q`` is a fiber product over ``v`` of the two prime curves ``blocks``
    (``[(P, pnames), (Q, qnames)]``), ``G`` its reduced basis in ``ctx``; ``count`` is
    :func:`~trigfactor.decompose.blocks._fiber_split`'s (``total = D_P D_Q``, ``have``
    the degrees over ``Q(v)`` of the members ``keys`` found, which are among ``known``,
    ``(basis, dim, ...)`` like ``out``), updated on success; ``memo`` the run's.

    The candidate comes from the fibres of ``P`` and ``Q`` over ``v`` with ``extra``
    (:func:`fiber_product_curve`), no basis of ``S + <extra>``.  Why its acceptance is sound: ``C`` contains ``G`` (the sum), is proved
    prime, is a curve over ``v`` (``v`` independent: a prime of ``K[x]/P^e ⊗ K[y]/Q^e``,
    ``K = Q(v)``, hence a minimal prime of the sum), distinct from the members found, and
    its degree over ``K`` fills ``D_P D_Q``: then the members are all the minimal primes
    of the sum (:func:`~trigfactor.decompose.graphs.check_family`, which the verification
    runs again).  Anything short of that: ``False``, and the factor is split the general
    way.  Bezout's bound on the points needed takes the curve's degree to be at most
    ``degree(G)`` less the degrees of the members found, each a component of the sum
    (on the triangular 8-link: 0.2 s instead of 0.35 s for the basis of the sum with
    ``extra`` and its fibres).

    Examples
    --------
    >>> ctx = working_context(["x", "y", "v"]); x, y, v = ctx.gens()
    >>> bx, by = working_context(["x", "v"]), working_context(["y", "v"])
    >>> P, Q = gb([bx.gens()[0]**2 - bx.gens()[1]], bx), gb([by.gens()[0]**4 - by.gens()[1]], by)
    >>> G = gb([x**2 - v, y**4 - v], ctx)           # x = y^2 and x = -y^2, 4 points each
    >>> C1 = gb([x - y**2, y**4 - v], ctx)
    >>> count, out = {"total": 8, "have": 4, "keys": {basis_key(C1)}}, []
    >>> last_curve(ctx, G, [(P, ("x", "v")), (Q, ("y", "v"))], "v", [x + y**2], [(C1, 1)],
    ...            out, count), out[0][0], count["have"]
    (True, [y^2 + x, x^2 - v], 8)
    """
    missing = count["total"] - count["have"]
    members = [K for K, *_ in known if basis_key(K) in count["keys"]]
    if missing <= 0 or len(members) != len(count["keys"]):
        return False
    bound = degree(G, ctx)[0] - sum(degree(K, ctx)[0] for K in members)
    if bound < 1:
        return False
    # (at most 60 fibres: on failure the general split runs after this, so a bound far
    # above the curve's degree must not cost much first; the triangular 8-link needs 6)
    C = fiber_product_curve(G, blocks, extra, ctx, v, missing, bound, deadline, max_fibers=60)
    if C is None or basis_key(C) in count["keys"] \
            or any(contains_all(C, K, ctx) for K, *_ in list(known) + out):
        return False
    if curve_degree(C, tuple(ctx.names()), v, deadline, memo) != missing \
            or not certified_prime(C, ctx, deadline, memo):
        return False
    out.append((C, 1, None))
    count["keys"].add(basis_key(C))
    count["have"] += missing
    return True
