"""Minimal primes of polynomial ideals over Q: factor-first splitting finished by GTZ.

This is the engine behind :mod:`trigfactor.decompose.dispatch`; it knows nothing about
circles.  It works in one working context (see :mod:`trigfactor.groebner.ideal_ops`)
and finds the minimal primes of ``I : (prod of inequations)^oo``:

1. **Factor splitting.**  Every generator is factored with FLINT; inequation
   factors (polynomials known to be nonzero on every wanted component, such as
   ``1 + t**2`` in a half-tangent chart) are dropped, powers are reduced to the
   radical.  A generator with several factors splits the ideal,
   ``sqrt(I) = ∩ sqrt(I + p_i)``; in branch ``i`` the earlier factors become
   inequations (a prime containing ``p_j``, ``j < i``, is found in branch ``j``).
2. **Linear substitution.**  A generator ``a*x + b`` with ``a`` constant and ``x``
   absent from ``b`` eliminates ``x`` from the other generators.
3. **Resultants** (in rings of at least :data:`RESULTANT_MIN_VARS` variables).  FLINT
   resultants of pairs of generators are elements of the ideal in fewer variables;
   they are factored and split on like generators, and an irreducible new one is kept
   as a generator.
4. **Gröbner basis**, factoring its elements and splitting again.
5. **GTZ finish** on a leaf whose basis elements are all irreducible: a maximal
   independent set ``U`` makes the ideal zero-dimensional over ``K = Q(U)``; the
   minimal polynomial over ``K`` of a variable or of a random linear form is
   factored (over ``Q[U][z]``, by Gauss' lemma), its factors split the ideal,
   and an irreducible one of degree ``dim_K K[x]/I^e`` proves ``I^e`` maximal,
   so that its contraction ``I : h^oo`` (``h`` the product of the leading
   coefficients in ``Q[U]``) is prime.  The rest lies in ``I + h`` (recursion,
   pruned by the primes already found).

References: Gianni, Trager, Zacharias, *Gröbner bases and primary decomposition
of polynomial ideals* (1988); Becker, Weispfenning, *Gröbner Bases* ch. 8.
"""

import random
import time

from trigfactor.groebner.ideal_ops import (check_deadline, contains_all, gb, is_unit, independent_set,
                                      keep_minimal,
                                      leading_exponents, radical_contains, reduces_to_zero,
                                      to_context, working_context)  # noqa: F401 (doctests)
from trigfactor.decompose.certify import (field_by_fiber, irreducible_z_factors, minimal_polynomial,
                                          normalize, poly_key, zero_dim_data)
from trigfactor.factoring.flint_factor import factor as flint_factor
from trigfactor.errors import IdealError, timeout_step
from trigfactor.groebner.hilbert import saturation
from trigfactor.groebner.membership import small_power_in

__all__ = ["RESULTANT_MIN_VARS", "SplitEngine", "variables_of"]

#: Resultant splitting (step 3) runs in rings of at least this many variables.  In
#: smaller ones a Gröbner basis (FLINT's, in C) costs less than factoring the resultants
#: it would replace: the chart ring ``(t_phi_a, t_phi_b, L)`` of a 4R chain of the paper's
#: Eq. (1) took 27 ms with resultants (25 nodes, 11 ms of them factoring resultants) and
#: 15 ms without (9 nodes).  Measured over the 530 fuzzed circle ideals, with the same
#: primes: no resultants below five variables was faster on most (geometric mean of the
#: time ratios 0.88) and on the triangular 8-link (1.7 s either way); none at all made
#: the direct half-tangent search of Eq. (1) (chart rings of five variables) 5x slower.
RESULTANT_MIN_VARS = 5


def variables_of(p):
    """Indices of the generators that occur in ``p``.

    >>> ctx = working_context(["x", "y", "z"]); x, y, z = ctx.gens()
    >>> variables_of(x*z + 1)
    (0, 2)
    """
    return tuple(i for i, d in enumerate(p.degrees()) if d)


class SplitEngine:
    """Minimal primes over Q of ``I : (prod inequations)^oo`` in one working context.

    Parameters
    ----------
    ctx : flint.fmpq_mpoly_ctx
        A working (``degrevlex``) context.
    inequations : sequence of fmpq_mpoly
        Irreducible polynomials that vanish on no wanted component.
    filters : sequence of list of fmpq_mpoly
        Ideals (generator lists) whose over-ideals are not wanted: a branch whose
        ideal contains one of them is dropped (used for components already known).
    deadline : float, optional
        :func:`time.monotonic` deadline.
    resultants : bool or "auto"
        Use resultant splitting (step 3): always, never, or (``"auto"``, the default)
        in rings of at least :data:`RESULTANT_MIN_VARS` variables.
    min_dim : int
        Primes of smaller dimension are not wanted (a Krull bound: every minimal
        prime of an ideal with ``r`` generators in ``N`` variables has dimension
        at least ``N - r``); nodes of smaller dimension are dropped.

    Examples
    --------
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> eng = SplitEngine(ctx)
    >>> sorted(str(P) for P, d in eng.run([x**2 - y**2, x*y - 1]))
    ['[x + y, y^2 + 1]', '[y + 1, x + 1]', '[y - 1, x - 1]']
    """

    #: Entries of the polynomial memos (objects they keep alive) before they are reset.
    _MEMO_SIZE = 200000

    #: Seconds between two progress lines of the search (when a ``progress`` is given).
    PROGRESS_EVERY = 2.0

    def __init__(self, ctx, inequations=(), filters=(), deadline=None, resultants="auto",
                 seed=1, min_dim=0, progress=None):
        self.ctx = ctx
        self.progress = progress
        self._last_report = time.monotonic()
        self.min_dim = min_dim
        self.ineqs = {}
        for q in inequations:
            for f, _ in flint_factor(q)[1]:
                f = normalize(f)
                self.ineqs[poly_key(f)] = f
        self.filters = [list(F) for F in filters]
        self.deadline = deadline
        if resultants == "auto":
            resultants = ctx.nvars() >= RESULTANT_MIN_VARS
        self.use_resultants = bool(resultants)
        self.rng = random.Random(seed)
        # Memo tables.  fmpq_mpoly is unhashable and its text (poly_key) costs microseconds,
        # while the search meets the same polynomial objects over and over (every node
        # re-cleans its generators), so keys and factorizations are also memoised by
        # object identity; the entry holds the object itself, which keeps it alive, so its
        # id is not reused while the engine lives.
        self._ids = {}                  # id(p) -> (p, key, factors or None)
        self._fcache = {}               # key -> normalised irreducible factors
        self._composed = {}             # (key(g), i, key(h)) -> h with x_i eliminated by g
        self._resultants = {}           # (key(a), key(b), i) -> Res_{x_i}(a, b)
        self.primes = []
        self._leaf_filters = []
        self.stats = {"nodes": 0, "gb": 0, "factor_splits": 0, "resultant_splits": 0,
                      "gtz_leaves": 0, "pruned": 0}

    # -- helpers ---------------------------------------------------------------------
    def _key(self, p):
        """``poly_key(p)``, memoised by identity."""
        hit = self._ids.get(id(p))
        if hit is not None and hit[0] is p:
            return hit[1]
        k = poly_key(p)
        self._remember(p, k, None)
        return k

    def _remember(self, p, k, factors):
        if len(self._ids) + len(self._composed) + len(self._resultants) >= self._MEMO_SIZE:
            # only memos: resetting them bounds the memory of a long search
            self._ids.clear()
            self._composed.clear()
            self._resultants.clear()
        self._ids[id(p)] = (p, k, factors)

    def _factors(self, p):
        """Normalised irreducible factors of ``p`` with their keys, memoised."""
        hit = self._ids.get(id(p))
        if hit is not None and hit[0] is p and hit[2] is not None:
            return hit[2]
        k = hit[1] if hit is not None and hit[0] is p else poly_key(p)
        got = self._fcache.get(k)
        if got is None:
            got = [(f, self._key(f)) for f in (normalize(f) for f, _ in flint_factor(p)[1])
                   if not f.is_constant()]
            self._fcache[k] = got
            for f, kf in got:
                # an irreducible factor is its own factorization: the search meets the
                # factors again as generators of the nodes it split into
                self._fcache.setdefault(kf, [(f, kf)])
        self._remember(p, k, got)
        return got

    def _clean(self, p, local):
        """Distinct non-inequation irreducible factors of ``p`` (``[]``: p is a unit here)."""
        return [f for f, k in self._factors(p) if k not in self.ineqs and k not in local]

    def _dedupe(self, polys):
        seen, out = set(), []
        for p in polys:
            k = self._key(p)
            if k not in seen:
                seen.add(k)
                out.append(p)
        return out

    def _pruned(self, G, local):
        for q in list(self.ineqs.values()) + list(local.values()):
            if reduces_to_zero(q, G, self.ctx):
                return True
        for F in self.filters + self._leaf_filters:
            if contains_all(G, F, self.ctx):
                return True
        return False

    # -- driver ----------------------------------------------------------------------
    @timeout_step("decompose_split")
    def run(self, gens):
        """All minimal primes as ``[(reduced grevlex basis, dimension), ...]``."""
        gens = [to_context(g, self.ctx) for g in gens]
        gens = [g for g in gens if not g.is_zero()]
        if not gens:
            # The zero ideal: prime of dimension n unless an inequation is zero.
            self.primes.append(([], self.ctx.nvars()))
        else:
            self._node(gens, {}, frozenset())
        return keep_minimal(self.primes, self.ctx)

    def _split(self, base, factors, local, tried, raw=True):
        for i, f in enumerate(factors):
            loc = dict(local)
            for g in factors[:i]:
                loc[self._key(g)] = g
            self._node(base + [f], loc, tried, raw)

    def _node(self, gens, local, tried, raw=True):
        """Search below the ideal of ``gens``; ``raw=False`` after a Gröbner basis on the
        path: the generators are a basis plus one new polynomial, so go to step 4."""
        check_deadline(self.deadline)
        self.stats["nodes"] += 1
        if self.progress is not None and time.monotonic() - self._last_report > self.PROGRESS_EVERY:
            self._last_report = time.monotonic()
            self.progress(f"  splitting: {self.stats['nodes']} nodes, {self.stats['gb']} Gröbner "
                          f"bases, {self.stats['gtz_leaves']} GTZ leaves, {len(self.primes)} primes")
        if not raw:
            self._after_gb(gens, local, tried)
            return
        # 1. factor the generators
        cleaned, best = [], None
        for g in gens:
            fs = self._clean(g, local)
            if not fs:
                return                      # a unit on the wanted open set
            cleaned.append(fs)
            if len(fs) > 1 and (best is None or (len(fs), sum(f.total_degree() for f in fs))
                                < (len(cleaned[best]), sum(f.total_degree() for f in cleaned[best]))):
                best = len(cleaned) - 1
        if best is not None:
            self.stats["factor_splits"] += 1
            rest = [fs[0] if len(fs) == 1 else _prod(fs)
                    for j, fs in enumerate(cleaned) if j != best]
            self._split(rest, cleaned[best], local, tried)
            return
        gens = self._dedupe([fs[0] for fs in cleaned])
        if self.ctx.nvars() - 1 < self.min_dim:
            self.stats["pruned"] += 1
            return
        # 2. linear substitution
        gens, changed = self._substitute(gens)
        if changed is None:
            return
        if changed:
            self._node(gens, local, tried)
            return
        if len(gens) == 1:
            # a principal prime: no Gröbner basis needed
            g = gens[0]
            for F in self.filters + self._leaf_filters:
                if all(_divisible(f, g) for f in F):
                    self.stats["pruned"] += 1
                    return
            self._record([g], self.ctx.nvars() - 1, local)
            return
        # 3. resultants
        if self.use_resultants and len(gens) > 1:
            res = self._resultant_step(gens, local, tried)
            if res is not None:
                kind, payload, tried2 = res
                if kind == "split":
                    self.stats["resultant_splits"] += 1
                    self._split(gens, payload, local, tried2)
                else:
                    self._node(gens + [payload], local, tried2)
                return
        self._after_gb(gens, local, tried)

    def _after_gb(self, gens, local, tried):
        # 4. Gröbner basis and its factors
        self.stats["gb"] += 1
        G = gb(gens, self.ctx, deadline=self.deadline)
        if is_unit(G) or self._pruned(G, local):
            self.stats["pruned"] += 1
            return
        if self.min_dim > 0:
            lead = leading_exponents(G, self.ctx)
            if len(independent_set(lead, self.ctx.nvars())) < self.min_dim:
                self.stats["pruned"] += 1
                return
        for j, g in enumerate(G):
            fs = self._clean(g, local)
            if not fs:
                return
            if len(fs) > 1:
                self.stats["factor_splits"] += 1
                self._split([h for i, h in enumerate(G) if i != j], fs, local, tried, False)
                return
            if fs[0] != normalize(g):
                # g was a power of an irreducible: replace it by its radical
                self._node([h for i, h in enumerate(G) if i != j] + fs, local, tried, False)
                return
        # 5. GTZ finish
        self._gtz(G, local, tried)

    def _substitute(self, gens):
        """Eliminate variables that occur linearly with a constant coefficient."""
        ctx = self.ctx
        n = ctx.nvars()
        # degree vectors once per call: the loops below ask for them O(len(gens)**2) times
        degs = [g.degrees() for g in gens]
        for k, g in enumerate(gens):
            # only the most significant variable of g: no substitution can undo another
            i = next((i for i in range(n) if degs[k][i]), None)
            if i is None or degs[k][i] != 1:
                continue
            if not any(degs[j][i] for j in range(len(gens)) if j != k):
                continue
            coeff = g.derivative(i)
            if not coeff.is_constant():
                continue
            # x_i = -(g - a x_i)/a
            subs = None
            gkey = self._key(g)
            out = []
            for j, h in enumerate(gens):
                if j == k or degs[j][i] == 0:
                    out.append(h)
                    continue
                # sibling branches substitute the same g into the same h: memoised, which
                # also hands the same object (known key and factors) to the next node
                ck = (gkey, i, self._key(h))
                h2 = self._composed.get(ck)
                if h2 is None:
                    if subs is None:
                        gi = ctx.gens()
                        subs = list(gi)
                        subs[i] = gi[i] - g / coeff.leading_coefficient()
                    h2 = self._composed[ck] = h.compose(*subs)
                if h2.is_zero():
                    continue
                if h2.is_constant():
                    return None, None
                out.append(h2)
            return out, True
        return gens, False

    def _resultant_step(self, gens, local, tried, max_terms=400, max_deg=36, per_node=6,
                        per_path=24):
        """The most useful resultant of a pair of generators.

        Returns ``("split", factors, tried)`` (a resultant with several factors;
        ``[]`` when it is a unit on the wanted set), ``("add", poly, tried)`` (a new
        irreducible eliminant) or ``None``.  ``tried`` bounds the work along a path.
        """
        if len(tried) >= per_path:
            return None
        names = self.ctx.names()
        cands = []
        vs = [set(variables_of(g)) for g in gens]
        keys = [self._key(g) for g in gens]
        degs = [g.degrees() for g in gens]
        lens = [len(g) for g in gens]
        for a in range(len(gens)):
            for b in range(a + 1, len(gens)):
                common = vs[a] & vs[b]
                # eliminating v gains a variable only if one support contains the other
                # (|A u B| - 1 < max(|A|, |B|))
                if not common or lens[a] * lens[b] > max_terms * 20 \
                        or not (vs[a] <= vs[b] or vs[b] <= vs[a]):
                    continue
                rest = len(vs[a] | vs[b]) - 1
                for v in common:
                    key = (keys[a], keys[b], v)
                    if key in tried:
                        continue
                    dd = degs[a][v] * degs[b][v]
                    if dd > max_deg:
                        continue
                    cands.append((rest, dd, lens[a] + lens[b], a, b, v, key))
        if not cands:
            return None
        cands.sort(key=lambda c: c[:3])
        tried = set(tried)
        known = set(keys)
        splits, adds = [], []
        for *_, a, b, v, key in cands[:min(per_node, per_path - len(tried))]:
            check_deadline(self.deadline)
            tried.add(key)
            # sibling branches share most generators, hence most resultants: memoised, so
            # that the same object (known key and factors) comes back
            r = self._resultants.get(key)
            if r is None:
                r = self._resultants[key] = gens[a].resultant(gens[b], names[v])
            if r.is_zero():
                continue
            fs = self._clean(r, local)
            if not fs:
                return ("split", [], frozenset(tried))      # unit: the branch is empty
            if not [f for f in fs if self._key(f) not in known]:
                continue
            if len(fs) > 1:
                splits.append(fs)
            elif len(fs[0]) <= max_terms:
                adds.append(fs[0])
        if splits:
            best = max(splits, key=lambda fs: (len(fs), -sum(f.total_degree() for f in fs)))
            return ("split", best, frozenset(tried))
        if adds:
            # fewest variables, then the most connected (sharing variables with the
            # most generators: it feeds the next elimination), then the smallest
            def score(f):
                fv = set(variables_of(f))
                return (len(fv), -sum(1 for v in vs if v & fv), len(f))
            best = min(adds, key=score)
            return ("add", best, frozenset(tried))
        return None

    # -- GTZ -------------------------------------------------------------------------
    def _gtz(self, G, local, tried):
        ctx, n = self.ctx, self.ctx.nvars()
        self.stats["gtz_leaves"] += 1
        for q in list(self.ineqs.values()) + list(local.values()):
            if small_power_in(q, G, ctx):
                # q**k in <G>: V(G) lies in V(q), where no wanted point is (on the paper's
                # Eq. (1) the main chart meets <t0 t1 - 1, t0^2 + t1^2 + 2, ...> inside
                # 1 + t1^2 = 0: one GTZ leaf of 40% of the chart's search, spared)
                self.stats["pruned"] += 1
                return
        for F in self._leaf_filters:
            if all(radical_contains(G, f, ctx, self.deadline) for f in F):
                self.stats["pruned"] += 1
                return
        if len(G) == 1:
            self._record(G, n - 1, local)
            return
        U = independent_set(leading_exponents(G, ctx), n)
        B, _, D, all_hs = zero_dim_data(G, ctx, U, self.deadline)
        xs = tuple(i for i in range(n) if i not in U)
        hs = [h for h in all_hs if poly_key(h) not in self.ineqs]
        pieces = None
        # one fibre that is a field proves I^e maximal (decompose_certify); the fibre must
        # avoid the zeros of every leading coefficient, inequations included
        prime_ext = bool(field_by_fiber(B, ctx, U, D, all_hs, self.rng, tries=4,
                                        deadline=self.deadline))
        if not prime_ext:
            forms = sorted(xs, key=lambda i: -i)
            forms += [{i: 1, j: c} for c in (1, -1, 2) for i in xs for j in xs if i < j]
            forms = forms[:3 * len(xs) + 3] + [None] * 6
            for form in forms:
                check_deadline(self.deadline)
                if form is None:
                    form = {i: self.rng.randint(-9, 9) or 1 for i in xs}
                mu, zctx, zi = minimal_polynomial(B, ctx, U, xs, form, self.deadline)
                facs = irreducible_z_factors(mu, zi)
                if len(facs) > 1:
                    pieces = [self._back(f, zctx, form) for f, _ in facs]
                    break
                f, e = facs[0]
                if e > 1:
                    pieces = [self._back(f, zctx, form)]      # the radical over K
                    break
                if f.degrees()[zi] == D:
                    prime_ext = True
                    break
            else:
                raise IdealError("GTZ: no separating linear form found", G)
        start = len(self.primes)
        if prime_ext:
            P, memo = G, {}
            for h in hs:
                # a leading coefficient that is a non-zero-divisor modulo P leaves it
                # saturated: a Hilbert series comparison instead of an elimination
                P = saturation(P, h, ctx, self.deadline, memo)
            self._record(P, len(U), local)
        else:
            self.stats["gtz_splits"] = self.stats.get("gtz_splits", 0) + 1
            loc_h = dict(local)
            for h in hs:
                loc_h[poly_key(h)] = h
            for i, p in enumerate(pieces):
                loc = dict(loc_h)
                for q in pieces[:i]:
                    loc[poly_key(q)] = q
                self._node(list(G) + [p], loc, tried, False)
        # the part where a leading coefficient vanishes, pruned by what was just found.
        # If G was prime already, every h is a nonzerodivisor and the minimal primes of
        # G + <h> have smaller dimension than G: not wanted when below min_dim.
        if hs and prime_ext and len(U) <= self.min_dim and contains_all(G, P, ctx):
            hs = []
        if hs:
            found = [P for P, _ in self.primes[start:]]
            self._leaf_filters.extend(found)
            for i, h in enumerate(hs):
                loc = dict(local)
                for q in hs[:i]:
                    loc[poly_key(q)] = q
                self._node(list(G) + [h], loc, tried, False)
            if found:
                del self._leaf_filters[-len(found):]

    def _back(self, f, zctx, form):
        """A factor of a minimal polynomial, with the form substituted back, in ``ctx``."""
        if zctx is self.ctx:
            return normalize(f)
        subs = list(self.ctx.gens()) + [self._form_poly(form)]
        return normalize(f.compose(*subs, ctx=self.ctx))

    def _form_poly(self, form):
        g = self.ctx.gens()
        if isinstance(form, int):
            return g[form]
        return sum((c * g[i] for i, c in form.items()), self.ctx.from_dict({}))

    def _record(self, P, dim, local=None):
        if dim < self.min_dim:
            return
        for q in list(self.ineqs.values()) + list((local or {}).values()):
            if reduces_to_zero(q, P, self.ctx):
                return
        self.primes.append((list(P), dim))


def _divisible(f, g):
    """Whether ``g`` divides ``f`` exactly."""
    if f.is_zero():
        return True
    q, r = divmod(f, g)
    return r.is_zero()


def _prod(fs):
    out = fs[0]
    for f in fs[1:]:
        out = out * f
    return out
