"""Buchberger's algorithm for :mod:`trigfactor.groebner.bases`: pair bookkeeping on packed monomials.

FLINT does the polynomial arithmetic (S-polynomials, reductions); what is left
in Python is the Gebauer–Möller pair update, run once per new basis element
against every basis element and every pending pair, and the tests that decide
which FLINT calls are needed.  On the decomposition engine's workload that
bookkeeping cost about as much as FLINT did (the tuple-wise divisibility
tests and lcms above all).  Here a monomial (in the order's own coordinates)
is one Python int, the exponents packed into fixed-width fields with a spare
top ("guard") bit each, so that

* ``a`` divides ``b``  iff  ``(b - a) & guard == 0`` (a field with ``a_i > b_i``
  borrows and sets its guard bit; the fields below it do not borrow),
* ``lcm(a, b)`` is a handful of word operations (see :meth:`_Packing.lcm`),
* a proper divisor is a smaller int, so ascending ints are a linear extension
  of divisibility and the minimal lcms come out of one sorted sweep.

The computation is the one of the tuple-based engine this replaced, pair for
pair: the same pairs survive the criteria, they are popped in the same order
(sugar, then order key, then creation count), and every polynomial kept is
the same; cheaper tests only stand in for FLINT calls whose outcome they
decide (``tests/test_groebner.py`` runs both engines side by side).
"""

import heapq
import struct
import time

import flint

from trigfactor.errors import TimeoutExceeded

__all__ = ["buchberger", "interreduce", "naive_reduced_basis", "reducers", "NAIVE_LIMITS"]


_MIN_BITS = 16   # field width to start from (tests lower it to exercise repacking)

# (basis length, terms of a polynomial, coefficient bits) past which FLINT's
# naive Buchberger is abandoned for :func:`buchberger`.  FLINT's pair loop runs
# in C, without criteria: on the ~120 small bases the decomposition of the
# paper's Eq. (1) asks for it is 2-4x faster than this module, on the few with
# long polynomials (a 4-generator elimination reaching degree 8, the full
# 12-generator system) 2-3x slower, and on katsura6 6x slower.  These limits
# keep the first kind and stop the others early (the decomposition of Eq. (1)
# went 211-299 ms -> 180-244 ms; limits of (40, 400, 512) gave 177-265 ms).
# Those measurements paid for FLINT's ``autoreduction(groebner=True)`` of the answer,
# which is slow on long bases (8.5 ms for the 26 elements of the full Eq. (1), whose
# naive basis took 2 ms); reduced otherwise (now by the plain ``autoreduction``, see
# :func:`naive_reduced_basis`), larger limits are worth it.  (40, 40, 400): Eq. (1) 64 -> 60 ms, the 530 fuzzed circle ideals
# 0.86 of the time (geometric mean).  (60, 60, 800) on top: the same there, katsura6
# 100 -> 71 ms, and the full Eq. (1) with ``L`` first in the order (whose naive
# basis passes 40 elements on the way) 13 ms -> 4 ms.
NAIVE_LIMITS = (60, 60, 800)


class _Packing:
    """Exponent tuples of length ``n`` packed ``bits`` bits a field (low field first).

    Exponents of leading monomials, and so of their lcms, must stay below
    ``limit = 2**(bits - 1)``; degree vectors (which bound whole polynomials)
    are clamped to ``limit - 1``, which keeps "``t`` divides it" unchanged for
    every ``t`` below the limit.
    """

    __slots__ = ("n", "bits", "limit", "guard", "ones", "shift", "_struct")

    def __init__(self, n, largest):
        bits = _MIN_BITS
        while largest >= 1 << (bits - 1):
            bits *= 2
        self.n, self.bits, self.limit = n, bits, 1 << (bits - 1)
        self.guard = sum(1 << (bits * i + bits - 1) for i in range(n))
        self.ones = sum(1 << (bits * i) for i in range(n))
        self.shift = bits - 1
        # Packing through a machine struct is one C call; other widths fall
        # back to shifts.
        code = {16: "H", 32: "I", 64: "Q"}.get(bits)
        self._struct = struct.Struct(f"<{n}{code}") if code else None

    @classmethod
    def get(cls, n, largest):
        """A (shared, immutable) packing for ``n`` exponents up to ``largest``."""
        bits = _MIN_BITS
        while largest >= 1 << (bits - 1):
            bits *= 2
        pk = _PACKINGS.get((n, bits))
        if pk is None:
            pk = _PACKINGS[(n, bits)] = cls(n, largest)
        return pk

    def pack(self, e):
        if self._struct is not None:
            return int.from_bytes(self._struct.pack(*e), "little")
        v, bits = 0, self.bits
        for i, x in enumerate(e):
            v |= x << (bits * i)
        return v

    def pack_clamped(self, e):
        cap = self.limit - 1
        if max(e, default=0) > cap:
            e = [x if x < cap else cap for x in e]
        return self.pack(e)

    def support(self, a):
        """Guard bits of the fields where ``a`` is nonzero: disjoint supports
        (Buchberger's first criterion) are one AND of these."""
        return ((a | self.guard) - self.ones) & self.guard

    def lcm(self, a, b):
        # Per field a_i + 2**(bits-1) - b_i cannot borrow, so its guard bit says
        # a_i >= b_i; widen those guard bits to field masks and select.
        g = ((a | self.guard) - b) & self.guard
        return b ^ ((a ^ b) & (g - (g >> self.shift)))


_PACKINGS = {}   # (n, bits) -> _Packing: built once, they are only read


def reducers(basis, ctx):
    """The basis as a FLINT vector, short polynomials first.

    FLINT's division takes the first divisor whose leading monomial divides;
    reducing by short polynomials first keeps coefficient growth down.
    """
    return flint.fmpz_mpoly_vec(sorted(basis, key=len), ctx)


def _minimal(values, guard):
    """The elements of ``values`` (distinct packed monomials, guard mask ``guard``)
    that no other divides.

    Ascending ints put every proper divisor first, so testing against the
    minimal elements found so far suffices: a divisor has a minimal divisor.
    The cost is ``len(values) * len(result)``, and the result is usually short.
    """
    mins = []
    for u in sorted(values):
        for m in mins:
            if not (u - m) & guard:
                break
        else:
            mins.append(u)
    return mins


def _select(last, coprime, guard):
    """The new pairs of the Gebauer–Möller update (Becker–Weispfenning, UPDATE).

    ``last`` maps each lcm ``lcm(LM(g), t)`` (packed) over the basis to the
    last position of a ``g`` giving it, ``coprime`` holds the lcms of the
    ``g`` coprime to ``t``.  The sequential rule (drop ``(g1, h)`` if a later
    candidate's or an already kept candidate's lcm divides its lcm; coprime
    kept candidates make no pair) keeps exactly the last candidate of each
    minimal lcm, unless some candidate with that lcm is coprime to ``t``.
    Returns ``[(position, lcm)]`` by position.
    """
    return sorted([(last[u], u) for u in _minimal(last, guard) if u not in coprime])


def buchberger(real, work_polys, sugars, deadline, homogeneous=False):
    """Gröbner basis (not reduced) of primitive working polynomials.

    Parameters
    ----------
    real : trigfactor.groebner.orders._Realisation
        The order's realisation: working FLINT context, coordinates, sort key.
    work_polys : list of flint.fmpz_mpoly
        Primitive generators in ``real.ctx``.
    sugars : list of int
        Their sugar degrees (total degrees in the order's variables).
    deadline : float or None
        A :func:`time.monotonic` value; past it the computation stops.
    homogeneous : bool
        Whether the generators are homogeneous in the order's variables; then
        so is everything computed, and a polynomial's total degree is that of
        its leading monomial (no scan of its terms in non-native contexts).

    Returns
    -------
    list of flint.fmpz_mpoly or None
        The basis, or ``None`` for the unit ideal.
    """
    ctx = real.ctx
    key = real.work_key
    embed = real.embed
    native = real.native
    xpart = real.xpart
    xpos = real.xpos
    # (a total degree bounds the exponents; a larger leading exponent repacks)
    pk = _Packing.get(len(xpos), max(sugars, default=0))
    # Per polynomial ever kept, by index: the polynomial; its leading monomial
    # (order coordinates) as a tuple, its degree, packed, its support bits;
    # its degree vector, as a tuple and packed; whether its leading
    # coefficient is positive; its working leading exponent; its sugar.
    polys, lmt, lmd, lmp, supp, degt, degp, poslc, wlm, sug = ([] for _ in range(10))
    active = []                        # indices of the current basis G
    pairs = []                         # heap of (sugar, lcm key, n, i, j, packed lcm)
    state = {"counter": 0, "vec": None}

    def degree_vector(p):
        d = p.degrees()
        return tuple(d) if native else tuple([d[i] for i in xpos])

    def repack(largest):
        nonlocal pk
        pk = _Packing.get(len(xpos), largest)
        lmp[:] = [pk.pack(t) for t in lmt]
        supp[:] = [pk.support(a) for a in lmp]
        degp[:] = [pk.pack_clamped(d) for d in degt]
        pairs[:] = [pr[:5] + (pk.lcm(lmp[pr[3]], lmp[pr[4]]),) for pr in pairs]

    def add(h, s):
        w = h.monomial(0)
        tt = xpart(w)
        if max(tt) >= pk.limit:
            repack(max(tt))
        guard, shift = pk.guard, pk.shift
        # Reduction can raise the total degree under a non-graded order, and
        # sugar must bound the degree from above.
        dt = sum(tt)
        if native:
            s = max(s, h.total_degree())
        elif homogeneous:
            s = max(s, dt)
        else:
            s = max(s, max(sum([e[p] for p in xpos]) for e in h.monoms()))
        t = pk.pack(tt)
        st = pk.support(t)
        d = degree_vector(h)
        idx = len(polys)
        polys.append(h)
        lmt.append(tt)
        lmd.append(dt)
        lmp.append(t)
        supp.append(st)
        degt.append(d)
        degp.append(pk.pack_clamped(d))
        poslc.append(h.leading_coefficient() > 0)
        wlm.append(w)
        sug.append(s)

        # One pass over the basis: lcm(g, t) for every g (inlined: this loop
        # is the hot spot of small computations), coprimality, whether t
        # divides LM(g) (g leaves the basis) and whether h may reduce g's tail.
        tg = t | guard
        last, coprime, leaving, tails = {}, set(), False, []
        for pos, g in enumerate(active):
            a = lmp[g]
            m = (tg - a) & guard                      # guard bits where t_i >= a_i
            u = a ^ ((a ^ t) & (m - (m >> shift)))    # lcm(LM(g), t)
            last[u] = pos
            if not supp[g] & st:
                coprime.add(u)
            if u == a:
                leaving = True
            elif not poslc[g] or not (degp[g] - t) & guard:
                tails.append(g)

        chosen = _select(last, coprime, guard)
        # Old pairs: the chain criterion, t | lcm(i, j) with both lcm(i, t) and
        # lcm(j, t) different from lcm(i, j).
        hit = [pr for pr in pairs if not (pr[5] - t) & guard]
        if hit:
            lcm = pk.lcm
            dead = {pr[2] for pr in hit
                    if lcm(lmp[pr[3]], t) != pr[5] and lcm(lmp[pr[4]], t) != pr[5]}
            if dead:
                pairs[:] = [pr for pr in pairs if pr[2] not in dead]
                heapq.heapify(pairs)
        # Min-heap on (sugar, lcm key, count): the count is unique, so the pop
        # order is that of the sorted keys however the heap is built.
        for pos, u in chosen:
            g1 = active[pos]
            l1 = tuple(map(max, lmt[g1], tt))
            dl = sum(l1)
            state["counter"] += 1
            heapq.heappush(pairs, (max(sug[g1] + dl - lmd[g1], s + dl - dt), key(embed(l1)),
                                   state["counter"], g1, idx, u))
        if leaving:
            active[:] = [g for g in active if (lmp[g] - t) & guard]
        active.append(idx)
        state["vec"] = None
        # Tail-reduce the basis by h.  Reductions with stale tails breed huge
        # coefficients (a 4-variable Rabinowitsch ideal went through 10**6-bit
        # coefficients to a 4-bit answer).  A replaced g keeps its leading
        # term and differs by multiples with smaller leading monomials, so
        # the pairs and criteria already applied stay valid.  FLINT's
        # reduction by h changes g (primitive) iff LM(h) divides a term of g
        # or g's leading coefficient is negative (it returns a positive
        # primitive part).  The first needs t | (degree vector of g), which
        # rules out most g above without a call into FLINT; for the rest the
        # quotient of g by the monomial LM(h) (the divisible terms) decides,
        # at half the cost of that reduction.
        if tails:
            lm_h = ctx.term(exp_vec=w)
            for g in tails:
                p = polys[g]
                if not poslc[g] or not (p // lm_h).is_zero():
                    rest = [polys[k] for k in active if k != g]
                    q = p.reduction_primitive_part(reducers(rest, ctx))
                    polys[g] = q
                    d = degree_vector(q)
                    degt[g] = d
                    degp[g] = pk.pack_clamped(d)
                    poslc[g] = True

    def basis_vec():
        if state["vec"] is None:
            state["vec"] = reducers([polys[g] for g in active], ctx)
        return state["vec"]

    for h, s in sorted(zip(work_polys, sugars), key=lambda hs: (hs[1], key(hs[0].monomial(0)))):
        vec = basis_vec()
        h = h.reduction_primitive_part(vec) if len(vec) else h
        if h.is_zero():
            continue
        if h.is_constant():
            return None
        add(h, s)

    while pairs:
        if deadline is not None and time.monotonic() > deadline:
            raise TimeoutExceeded("Gröbner basis computation ran past its deadline")
        s, lkey, _, i, j, _ = heapq.heappop(pairs)
        sp = polys[i].spoly(polys[j])
        if not native:
            # FLINT's lcm of two images is not the image of the lcm; the key
            # of a pair under a block order is the embedded lcm itself.
            corr = tuple([a - max(b, c) for a, b, c in zip(lkey, wlm[i], wlm[j])])
            if any(corr):
                sp = sp * ctx.term(exp_vec=corr)
        if sp.is_zero():
            continue
        h = sp.reduction_primitive_part(basis_vec())
        if h.is_zero():
            continue
        if h.is_constant():
            return None
        add(h, s)
    return [polys[g] for g in active]


def naive_reduced_basis(real, work_polys, limits=NAIVE_LIMITS):
    """The reduced basis by FLINT's naive Buchberger, or ``None`` past ``limits``.

    Only for a native realisation (FLINT's own order on the working context).
    Returns primitive working polynomials with positive leading coefficients,
    unsorted: ``[1]`` for the unit ideal.
    """
    basis, done = flint.fmpz_mpoly_vec(work_polys, real.ctx).buchberger_naive(limits=limits)
    if not done:
        return None
    # FLINT's ``autoreduction`` (not its ``groebner=True`` variant, 40x slower on the
    # 24-element bases of Eq. (1)) makes every element primitive with a positive
    # leading coefficient and reduces it by the others until nothing changes: the
    # reduced basis, in C.  On the 64 naive bases of one decomposition of Eq. (1) it
    # took 1.5 ms against 7 ms for :func:`interreduce` plus the sign loop in Python.
    out = list(basis.autoreduction())
    if any(g.is_constant() for g in out):
        return [real.ctx.constant(1)]
    return out


def interreduce(real, basis):
    """The reduced basis (primitive, positive leading coefficients) from a Gröbner basis.

    FLINT's ``autoreduction`` on the working context of ``real``, which holds
    ``basis``: every element made primitive, duplicates and zeros dropped, each reduced
    by the others until nothing changes (an element whose leading monomial another one
    divides reduces to zero and goes).  On the 59 bases the Gebauer–Möller engine
    returns for Eq. (1) and the triangular 8-link it took 21-34 ms against 45-74 ms for
    the packed-monomial divisibility tests and per-element reductions of Python that it
    replaced, with the same answers; FLINT's order on the working context *is* the
    order realised (a block order's lex context too).
    """
    if len(basis) == 1:
        g = basis[0].primitive()[1]
        return [-g if g.leading_coefficient() < 0 else g]
    return list(flint.fmpz_mpoly_vec(basis, real.ctx).autoreduction())
