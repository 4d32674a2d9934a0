"""Reduced Gröbner bases over Q of python-flint ``fmpq_mpoly`` polynomials.

The engine is Buchberger's algorithm with the Gebauer–Möller criteria and the
sugar selection strategy.  The pair bookkeeping is Python; every polynomial
operation (S-polynomials, reductions, the final inter-reduction) is one call into
FLINT, on integer polynomials (``fmpz_mpoly``) kept primitive, which controls
coefficient growth far better than monic rational arithmetic.

FLINT knows three monomial orders (lex, deglex, degrevlex) on its own variable
order.  Any order that is one of these on a permutation of the generators is
realised by a permuted FLINT context.  A block (product) order is realised
exactly in a larger FLINT *lex* context: each block contributes weight
variables carrying the linear forms that decide its inner order (the block
degree, and the partial sums ``a_1 + ... + a_k`` whose lexicographic comparison
is reverse-lex), followed by the block's own variables.  The embedding
``x_i -> x_i * prod(w_k ** M[k][i])`` keeps divisibility (the original
variables are still there) and quotients of images are images, so FLINT's
division stays inside the image; only S-polynomials need a monomial
correction, since FLINT's lcm of two images is not the image of the lcm.

Inputs are converted once into the working context and the result once back,
made monic over Q, in the caller's context.
"""

import heapq
import operator
import time

import flint

from trigfactor.errors import IdealError, TimeoutExceeded, VerificationError

__all__ = [
    "MonomialOrder",
    "groebner",
    "reduce",
    "leading_monomial",
    "leading_term",
    "is_groebner",
]

_KINDS = ("lex", "deglex", "grevlex")
_FLINT_ORDERING = {"lex": "lex", "deglex": "deglex", "grevlex": "degrevlex"}


def _check_names(variables, what):
    names = tuple(str(v) for v in variables)
    if not names:
        raise IdealError(f"{what} needs at least one variable, got none", variables)
    if len(set(names)) != len(names):
        raise IdealError(f"{what} lists a variable twice: {names!r}", variables)
    return names


class MonomialOrder:
    """A monomial order on named generators; immutable and hashable.

    An order is a sequence of blocks, each a tuple of variable names with an
    inner order ``"lex"``, ``"deglex"`` or ``"grevlex"``; monomials are compared
    block by block (a product order), the first block most significant.  The
    representation is canonical: one-variable blocks count as lex and
    consecutive lex blocks merge, so equal orders compare equal.

    Build orders with the class methods :meth:`lex`, :meth:`deglex`,
    :meth:`grevlex` and :meth:`block`.  Maple's ``tdeg(sa, ca, sb, cb)`` is
    ``MonomialOrder.grevlex(["sa", "ca", "sb", "cb"])``.

    Examples
    --------
    >>> o = MonomialOrder.block([["sa", "ca"], ["sb", "cb"]])
    >>> o
    MonomialOrder.block([['sa', 'ca'], ['sb', 'cb']], inner='grevlex')
    >>> o.variables
    ('sa', 'ca', 'sb', 'cb')
    >>> MonomialOrder.block([["x"], ["y"]]) == MonomialOrder.lex(["x", "y"])
    True
    """

    __slots__ = ("_blocks", "_variables", "_cache")

    def __init__(self, blocks):
        canon = []
        for kind, names in blocks:
            if kind not in _KINDS:
                raise IdealError(
                    f"inner order must be one of {_KINDS!r}, not {kind!r}", kind)
            names = tuple(names)
            if len(names) == 1:
                kind = "lex"
            if canon and kind == "lex" and canon[-1][0] == "lex":
                canon[-1] = ("lex", canon[-1][1] + names)
            else:
                canon.append((kind, names))
        object.__setattr__(self, "_blocks", tuple(canon))
        variables = tuple(v for _, names in canon for v in names)
        _check_names(variables, "a monomial order")
        object.__setattr__(self, "_variables", variables)
        # Per-context realisations and sort keys; derived data only, so the
        # order stays immutable in every observable way.
        object.__setattr__(self, "_cache", {})

    def __setattr__(self, name, value):
        raise AttributeError("MonomialOrder is immutable")

    @classmethod
    def lex(cls, variables):
        """Lexicographic order, ``variables[0]`` most significant.

        >>> MonomialOrder.lex(["x", "y"]).blocks
        (('lex', ('x', 'y')),)
        """
        return cls([("lex", _check_names(variables, "lex"))])

    @classmethod
    def deglex(cls, variables):
        """Total degree, ties broken by lex (Singular ``Dp``).

        >>> MonomialOrder.deglex(["x", "y", "z"]).kind
        'deglex'
        """
        return cls([("deglex", _check_names(variables, "deglex"))])

    @classmethod
    def grevlex(cls, variables):
        """Graded reverse lexicographic order (Singular ``dp``, Maple ``tdeg``).

        >>> MonomialOrder.grevlex(["x", "y", "z"]).kind
        'grevlex'
        """
        return cls([("grevlex", _check_names(variables, "grevlex"))])

    @classmethod
    def block(cls, blocks, inner="grevlex"):
        """Product order of blocks; an elimination order for the first block.

        Parameters
        ----------
        blocks : sequence of sequences of str
            The blocks, most significant first.
        inner : str or sequence of str
            The order inside every block (``"lex"``, ``"deglex"``,
            ``"grevlex"``), or one such name per block.

        Examples
        --------
        >>> MonomialOrder.block([["a", "b"], ["c"]], inner=["lex", "grevlex"]).blocks
        (('lex', ('a', 'b', 'c')),)
        """
        blocks = [_check_names(b, "a block") for b in blocks]
        if not blocks:
            raise IdealError("a block order needs at least one block", blocks)
        inners = [inner] * len(blocks) if isinstance(inner, str) else list(inner)
        if len(inners) != len(blocks):
            raise IdealError(
                f"got {len(inners)} inner orders for {len(blocks)} blocks", inner)
        return cls(list(zip(inners, blocks)))

    @property
    def blocks(self):
        """The canonical blocks, a tuple of ``(inner_kind, names)``."""
        return self._blocks

    @property
    def variables(self):
        """All variable names, most significant first."""
        return self._variables

    @property
    def kind(self):
        """``"lex"``, ``"deglex"``, ``"grevlex"`` for one block, else ``"block"``."""
        return self._blocks[0][0] if len(self._blocks) == 1 else "block"

    def __eq__(self, other):
        return isinstance(other, MonomialOrder) and self._blocks == other._blocks

    def __hash__(self):
        return hash(("MonomialOrder", self._blocks))

    def __repr__(self):
        if len(self._blocks) == 1:
            kind, names = self._blocks[0]
            return f"MonomialOrder.{kind}({list(names)!r})"
        kinds = {k for k, _ in self._blocks}
        inner = repr(kinds.pop()) if len(kinds) == 1 else repr([k for k, _ in self._blocks])
        return (f"MonomialOrder.block({[list(n) for _, n in self._blocks]!r}, "
                f"inner={inner})")

    def sort_key(self, names):
        """A key function on exponent tuples in the generator order ``names``.

        Larger keys are larger monomials.  Generators of ``names`` that the
        order does not list must have exponent zero.

        >>> key = MonomialOrder.grevlex(["x", "y", "z"]).sort_key(("x", "y", "z"))
        >>> key((1, 0, 1)) > key((0, 2, 0))
        False
        """
        names = tuple(names)
        cached = self._cache.get(("key", names))
        if cached is None:
            cached = _Realisation.get(self, names).user_key
            self._cache[("key", names)] = cached
        return cached


class _Realisation:
    """How one order is computed on one generator tuple: the working FLINT context
    and the conversions in and out of it."""

    def __init__(self, order, names):
        index = {n: i for i, n in enumerate(names)}
        missing = [v for v in order.variables if v not in index]
        if missing:
            raise IdealError(
                f"order variables {missing!r} are not generators of the context "
                f"{names!r}", missing)
        self.names = names
        self.order = order
        self.perm = tuple(index[v] for v in order.variables)
        self.unlisted = tuple(i for i in range(len(names)) if i not in set(self.perm))
        blocks = order.blocks
        k = len(self.perm)
        if len(blocks) == 1:
            kind = blocks[0][0]
            self.native = True
            self.ctx = flint.fmpz_mpoly_ctx.get(order.variables, _FLINT_ORDERING[kind])
            self.xpos = tuple(range(k))
        else:
            # One lex context: for each block its weight variables, then its
            # own.  Every weight is a prefix sum a_1 + ... + a_c of the block:
            # the block degree, and for grevlex s_{n-1}, ..., s_2 (reverse lex
            # at equal degree is lex on these; s_1 = a_1 is the first variable).
            self.native = False
            xpos, work_names, col, plan = [], [], 0, []
            taken = set(order.variables)
            for kind, bnames in blocks:
                width = len(bnames)
                cuts = [width] if kind in ("deglex", "grevlex") else []
                if kind == "grevlex":
                    cuts += list(range(width - 1, 1, -1))
                plan.append((col, col + width, tuple(col + c for c in cuts)))
                for _ in cuts:
                    name = f"_w{len(work_names)}"
                    while name in taken:
                        name = "_" + name
                    taken.add(name)
                    work_names.append(name)
                for v in bnames:
                    xpos.append(len(work_names))
                    work_names.append(v)
                col += width
            self.plan = tuple(plan)
            self.xpos = tuple(xpos)
            self.ctx = flint.fmpz_mpoly_ctx.get(tuple(work_names), "lex")
        self.work_key = self._make_work_key()

    @classmethod
    def get(cls, order, names):
        key = ("real", tuple(names))
        real = order._cache.get(key)
        if real is None:
            real = cls(order, tuple(names))
            order._cache[key] = real
        return real

    # -- monomials ---------------------------------------------------------
    def _make_work_key(self):
        if not self.native:
            return tuple  # lex on the working variables
        kind = self.order.blocks[0][0]
        if kind == "lex":
            return tuple
        if kind == "deglex":
            return lambda e: (sum(e), tuple(e))
        return lambda e: (sum(e), tuple(-x for x in reversed(e)))

    def embed(self, a):
        """Working exponents of the monomial with order-coordinates ``a``."""
        if self.native:
            return tuple(a)
        out = []
        for lo, hi, cuts in self.plan:
            out.extend(sum(a[lo:c]) for c in cuts)
            out.extend(a[lo:hi])
        return tuple(out)

    def total_degree(self, w):
        """Total degree, in the original variables, of a working polynomial."""
        if self.native:
            return w.total_degree()
        xpos = self.xpos
        return max(sum(e[p] for p in xpos) for e in w.monoms())

    def xpart(self, w):
        """Order-coordinates of the working exponent tuple ``w``."""
        if self.native:
            return tuple(w)
        return tuple(w[p] for p in self.xpos)

    def user_key(self, e):
        for i in self.unlisted:
            if e[i]:
                raise IdealError(
                    f"generator {self.names[i]!r} occurs but the order "
                    f"{self.order!r} does not list it", self.names[i])
        return self.work_key(self.embed(tuple(e[i] for i in self.perm)))

    # -- polynomials -------------------------------------------------------
    def to_work_scaled(self, p):
        """``(w, s)``: the primitive working ``fmpz_mpoly`` ``w = s * p`` of the
        user polynomial ``p`` (``fmpq_mpoly`` or ``fmpz_mpoly``), ``s`` rational."""
        if not len(p):
            return self.ctx.from_dict({}), flint.fmpq(1)
        monoms, coeffs = p.monoms(), p.coeffs()
        den = flint.fmpz(1)
        if isinstance(p, flint.fmpq_mpoly):
            for c in coeffs:
                if c.q != 1:
                    den = den * c.q // den.gcd(c.q)
            coeffs = [(c * den).p for c in coeffs]
        for i in self.unlisted:
            if any(e[i] for e in monoms):
                raise IdealError(
                    f"generator {self.names[i]!r} occurs in {p} but the order "
                    f"{self.order!r} does not list it", p)
        perm = self.perm
        if perm != tuple(range(len(perm))) or len(perm) != len(self.names):
            monoms = [tuple([e[i] for i in perm]) for e in monoms]
        if not self.native:
            monoms = [self.embed(e) for e in monoms]
        content, w = self.ctx.from_dict(dict(zip(monoms, coeffs))).primitive()
        return w, flint.fmpq(den) / flint.fmpq(content)

    def to_work(self, p):
        """The primitive working ``fmpz_mpoly`` of ``p`` (see :meth:`to_work_scaled`)."""
        return self.to_work_scaled(p)[0]

    def from_work(self, w, user_ctx, monic=True):
        """Working ``fmpz_mpoly`` -> ``fmpq_mpoly`` of ``user_ctx`` (monic)."""
        if not len(w):
            return user_ctx.from_dict({})
        lc = flint.fmpq(w.leading_coefficient()) if monic else flint.fmpq(1)
        monoms = w.monoms()
        if not self.native:
            xpos = self.xpos
            monoms = [tuple([e[i] for i in xpos]) for e in monoms]
        n, perm = len(self.names), self.perm
        if perm != tuple(range(n)):
            placed = []
            for x in monoms:
                u = [0] * n
                for i, v in zip(perm, x):
                    u[i] = v
                placed.append(tuple(u))
            monoms = placed
        return user_ctx.from_dict({e: flint.fmpq(c) / lc for e, c in zip(monoms, w.coeffs())})


def _context_of(polys):
    ctx = None
    for p in polys:
        if not isinstance(p, (flint.fmpq_mpoly, flint.fmpz_mpoly)):
            raise IdealError(f"expected fmpq_mpoly polynomials, got {type(p).__name__}", p)
        if ctx is None:
            ctx = p.context()
        elif p.context() is not ctx:
            raise IdealError(
                f"polynomials of different contexts: {ctx} and {p.context()}", p)
    return ctx


def _as_order(order, ctx):
    if isinstance(order, MonomialOrder):
        return order
    if isinstance(order, str) and order in _KINDS:
        return MonomialOrder([(order, tuple(ctx.names()))])
    raise IdealError(
        f"order must be a MonomialOrder or one of {_KINDS!r}, not {order!r}", order)


# ---------------------------------------------------------------------------
# Buchberger with Gebauer–Möller and sugar, on working-context fmpz_mpoly.
# ---------------------------------------------------------------------------

# map() over C operators: these run once per pair and dominate small inputs.
def _divides(a, b):
    return all(map(operator.le, a, b))


def _lcm(a, b):
    return tuple(map(max, a, b))


def _disjoint(a, b):
    return not any(map(min, a, b))


def _reducers(basis, ctx):
    """The basis as a FLINT vector, short polynomials first.

    FLINT's division takes the first divisor whose leading monomial divides;
    reducing by short polynomials first keeps coefficient growth down.
    """
    return flint.fmpz_mpoly_vec(sorted(basis, key=len), ctx)


def _buchberger(real, work_polys, sugars, deadline):
    """Gröbner basis (not reduced) of primitive working polynomials.

    Returns a list of working polynomials, or ``None`` for the unit ideal.
    """
    ctx = real.ctx
    key = real.work_key
    polys, lms, sug = [], [], []      # every polynomial ever kept, by index
    active = []                        # indices of the current basis G
    pairs = []                         # heap of (sugar, lcm key, n, i, j, lcm)
    counter = 0
    vec = None

    def add(h, s):
        nonlocal counter, vec
        # Reduction can raise the total degree under a non-graded order, and
        # sugar must bound the degree from above.
        s = max(s, real.total_degree(h))
        t = real.xpart(h.monomial(0))
        idx = len(polys)
        polys.append(h)
        lms.append(t)
        sug.append(s)
        # Gebauer–Möller update (Becker–Weispfenning, UPDATE).
        cand = [(g, _lcm(lms[g], t)) for g in active]
        kept = []
        for pos, (g1, l1) in enumerate(cand):
            if _disjoint(lms[g1], t):
                kept.append((g1, l1, True))
                continue
            if any(_divides(l2, l1) for _, l2 in cand[pos + 1:]):
                continue
            if any(_divides(l2, l1) for _, l2, _ in kept):
                continue
            kept.append((g1, l1, False))
        new_pairs = []
        for g1, l1, disjoint in kept:
            if disjoint:
                continue
            s1 = max(sug[g1] + sum(l1) - sum(lms[g1]), s + sum(l1) - sum(t))
            counter += 1
            new_pairs.append((s1, key(real.embed(l1)), counter, g1, idx, l1))
        survivors = []
        for pr in pairs:
            l12 = pr[5]
            if (_divides(t, l12) and _lcm(lms[pr[3]], t) != l12
                    and _lcm(lms[pr[4]], t) != l12):
                continue
            survivors.append(pr)
        survivors.extend(new_pairs)
        # Min-heap on (sugar, -lcm key): smallest lcm first needs an ascending key.
        pairs[:] = survivors
        heapq.heapify(pairs)
        active[:] = [g for g in active if not _divides(t, lms[g])] + [idx]
        vec = None
        # Tail-reduce the basis by h.  Reductions with stale tails breed huge
        # coefficients (a 4-variable Rabinowitsch ideal went through 10**6-bit
        # coefficients to a 4-bit answer).  A replaced g keeps its leading
        # term and differs by multiples with smaller leading monomials, so
        # the pairs and criteria already applied stay valid.
        only_h = flint.fmpz_mpoly_vec([h], ctx)
        for pos, g in enumerate(active[:-1]):
            p = polys[g]
            if p.reduction_primitive_part(only_h) != p:
                rest = [polys[k] for k in active if k != g]
                polys[g] = p.reduction_primitive_part(_reducers(rest, ctx))

    for h, s in sorted(zip(work_polys, sugars), key=lambda hs: (hs[1], key(hs[0].monomial(0)))):
        if vec is None:
            vec = _reducers([polys[g] for g in active], ctx)
        h = h.reduction_primitive_part(vec) if len(vec) else h
        if h.is_zero():
            continue
        if h.is_constant():
            return None
        add(h, s)

    while pairs:
        if deadline is not None and time.monotonic() > deadline:
            raise TimeoutExceeded("Gröbner basis computation ran past its deadline")
        s, _, _, i, j, l = heapq.heappop(pairs)
        f, g = polys[i], polys[j]
        sp = f.spoly(g)
        if not real.native:
            big = _lcm(real.embed(lms[i]), real.embed(lms[j]))
            corr = tuple(a - b for a, b in zip(real.embed(l), big))
            if any(corr):
                sp = sp * ctx.term(exp_vec=corr)
        if sp.is_zero():
            continue
        if vec is None:
            vec = _reducers([polys[g] for g in active], ctx)
        h = sp.reduction_primitive_part(vec)
        if h.is_zero():
            continue
        if h.is_constant():
            return None
        add(h, s)
    return [polys[g] for g in active]


def _interreduce(real, basis):
    """The reduced basis (primitive, not monic) from a Gröbner basis."""
    lms = [real.xpart(g.monomial(0)) for g in basis]
    keep = []
    for i, t in enumerate(lms):
        # Drop g_i if another leading monomial divides its own (keep the
        # first of equal ones).
        if any(j != i and _divides(lms[j], t) and (lms[j] != t or j < i)
               for j in range(len(lms))):
            continue
        keep.append(basis[i])
    out = []
    for i, g in enumerate(keep):
        others = keep[:i] + keep[i + 1:]
        if others:
            g = g.reduction_primitive_part(flint.fmpz_mpoly_vec(others, real.ctx))
        out.append(g)
    return out


def groebner(polys, order, *, deadline=None):
    """Reduced Gröbner basis over Q.

    Parameters
    ----------
    polys : sequence of flint.fmpq_mpoly
        Generators, all in one context.
    order : MonomialOrder or str
        The monomial order; a string ``"lex"``, ``"deglex"`` or ``"grevlex"``
        means that order on the context's generators in context order.
    deadline : float, optional
        A :func:`time.monotonic` value; past it the computation stops.

    Returns
    -------
    list of flint.fmpq_mpoly
        The reduced basis in the input context: monic, sorted by leading
        monomial ascending.  ``[1]`` for the unit ideal, ``[]`` for the zero
        ideal (and for empty input).

    Raises
    ------
    IdealError
        Mixed contexts, or a generator used by ``polys`` that ``order`` does not list.
    TimeoutExceeded
        The deadline passed.

    Examples
    --------
    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> groebner([x**2 + y**2 - 1, x - y], MonomialOrder.lex(["x", "y"]))
    [y^2 - 1/2, x - y]
    >>> groebner([x**2 + y**2 - 1, x - y], "grevlex")
    [x - y, y^2 - 1/2]
    >>> groebner([x, 1 - x], "lex")
    [1]
    """
    polys = [p for p in polys]
    ctx = _context_of(polys)
    polys = [p for p in polys if not p.is_zero()]
    if not polys:
        return []
    if isinstance(polys[0], flint.fmpz_mpoly):
        ctx = flint.fmpq_mpoly_ctx.get(ctx.names(), ctx.ordering())
    order = _as_order(order, ctx)
    names = tuple(ctx.names())
    if order.kind in ("lex", "block") and len(order.variables) > 1:
        # (with one variable every order is the same and Buchberger runs as is)
        # Not graded: Buchberger run directly in such an order wanders into
        # huge degrees and coefficients (a one-variable elimination that
        # Singular does in 1 ms did not finish in 60 s).  So: a grevlex basis
        # first; for a zero-dimensional ideal FGLM converts it, otherwise the
        # homogenised basis is completed, where every step keeps its degree.
        from trigfactor.fglm import _fglm, _is_zero_dimensional
        source = MonomialOrder.grevlex(order.variables)
        polys = groebner(polys, source, deadline=deadline)
        if len(polys) == 1 and polys[0].is_constant():
            return polys
        positions = [names.index(v) for v in order.variables]
        lms = [max(g.monoms(), key=source.sort_key(names)) for g in polys]
        if _is_zero_dimensional(lms, positions) and len(positions) == len(names):
            return _fglm(polys, source, order, ctx, deadline)
        real, work = _homogenised_basis(polys, order, ctx, deadline)
    elif not all(_is_homogeneous(p) for p in polys):
        # Homogeneous computations keep every reduction inside one degree; run
        # directly, sugar or not, small random 4-variable ideals went through
        # 10**5-bit coefficients (and past any deadline) to 100-bit answers.
        real, work = _homogenised_basis(polys, order, ctx, deadline)
        if any(w.is_constant() for w in work):
            return [ctx.constant(1)]
    else:
        real = _Realisation.get(order, names)
        work = _buchberger(real, [real.to_work(p) for p in polys],
                           [p.total_degree() for p in polys], deadline)
        if work is None:
            return [ctx.constant(1)]
    if deadline is not None and time.monotonic() > deadline:
        raise TimeoutExceeded("Gröbner basis computation ran past its deadline")
    reduced = sorted(_interreduce(real, work), key=lambda w: real.work_key(w.monomial(0)))
    return [real.from_work(w, ctx) for w in reduced]


def _is_homogeneous(p):
    degrees = {sum(e) for e in p.monoms()}
    return len(degrees) <= 1


def _homogenised_basis(polys, order, ctx, deadline):
    """A Gröbner basis (not reduced) of the ideal of ``polys`` for ``order``,
    from a basis of their homogenisations.

    The homogenising variable h comes last, after all of ``order``: the terms
    of a homogeneous polynomial differ in their x-part, so its leading term is
    ``LT(f|h=1) * h^k``; hence dehomogenising a basis of ``<f^h>`` gives a
    basis of ``<f>`` (if ``f`` is in the ideal, ``h^k f^h`` is in ``<f^h>``).
    With ``polys`` a grevlex basis, ``<f^h>`` is the full homogenisation.
    """
    names = tuple(ctx.names())
    h = "_h"
    while h in names:
        h = "_" + h
    hctx = flint.fmpq_mpoly_ctx.get(names + (h,), ctx.ordering())
    if order.kind == "grevlex":
        # the same order on homogeneous polynomials, and native to FLINT
        horder = MonomialOrder.grevlex(order.variables + (h,))
    else:
        horder = MonomialOrder(list(order.blocks) + [("lex", (h,))])
    hreal = _Realisation.get(horder, names + (h,))
    work, degrees = [], []
    for p in polys:
        d = p.total_degree()
        hp = hctx.from_dict({e + (d - sum(e),): c for e, c in p.to_dict().items()})
        work.append(hreal.to_work(hp))
        degrees.append(d)
    basis = _buchberger(hreal, work, degrees, deadline)
    real = _Realisation.get(order, names)
    if basis is None:
        return real, [real.ctx.constant(1)]
    wnames = tuple(real.ctx.names())
    if tuple(hreal.ctx.names()) == wnames + (hreal.ctx.names()[-1],):
        # h is the last working variable and the rest match: set h = 1 in C.
        down = list(real.ctx.gens()) + [real.ctx.constant(1)]
        return real, [w.compose(*down, ctx=real.ctx).primitive()[1] for w in basis]
    out = []
    for w in basis:
        hp = hreal.from_work(w, hctx, monic=False)
        out.append(real.to_work(hp.compose(*ctx.gens(), ctx.constant(1), ctx=ctx)))
    return real, out


def reduce(p, basis, order):
    """Normal form of ``p`` modulo the Gröbner basis ``basis``, exactly over Q.

    If ``basis`` is not a Gröbner basis for ``order`` the result is a remainder
    of multivariate division, which need not be unique.

    Examples
    --------
    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> G = groebner([x**2 + y**2 - 1, x - y], "lex")
    >>> reduce(3*x**2 + x, G, "lex")
    y + 3/2
    """
    ctx = _context_of([p] + list(basis))
    order = _as_order(order, ctx)
    return _reduce_many([p], basis, order, ctx)[0]


def _reduce_many(ps, basis, order, ctx):
    """Exact normal forms of several polynomials modulo one basis."""
    basis = [g for g in basis if not g.is_zero()]
    if not basis:
        return list(ps)
    if any(g.is_constant() for g in basis):
        return [ctx.from_dict({}) for _ in ps]
    real = _Realisation.get(order, tuple(ctx.names()))
    # FLINT's remainder is a primitive part, so known only up to a scalar.
    # Reducing w - u for a fresh variable u fixes the scalar: the term u is
    # irreducible (no leading monomial divides it) and keeps coefficient -1
    # times the scale FLINT applied.
    wctx = real.ctx
    n = wctx.nvars()
    u = "_u"
    while u in wctx.names():
        u = "_" + u
    ectx = flint.fmpz_mpoly_ctx.get(tuple(wctx.names()) + (u,), wctx.ordering())
    up = [ectx.gen(i) for i in range(n)]
    down = [wctx.gen(i) for i in range(n)] + [wctx.constant(0)]
    vec = flint.fmpz_mpoly_vec([real.to_work(g).compose(*up, ctx=ectx) for g in basis], ectx)
    ugen = ectx.gen(n)
    uexp = (0,) * n + (1,)
    out = []
    for p in ps:
        if p.is_zero():
            out.append(p)
            continue
        w, lam = real.to_work_scaled(p)          # w = lam * p
        r = (w.compose(*up, ctx=ectx) - ugen).reduction_primitive_part(vec)
        kappa = r.to_dict()[uexp]                # r = (lam*NF(p) - u) * (-kappa)
        rest = (r - kappa * ugen).compose(*down, ctx=wctx)
        nf = real.from_work(rest, ctx, monic=False)
        out.append(nf / (-flint.fmpq(kappa) * lam))
    return out


def leading_monomial(p, order):
    """Exponent tuple (in the context's generator order) of the leading monomial.

    Examples
    --------
    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> leading_monomial(x + y**2, MonomialOrder.grevlex(["x", "y"]))
    (0, 2)
    >>> leading_monomial(x + y**2, MonomialOrder.lex(["x", "y"]))
    (1, 0)
    """
    if p.is_zero():
        raise IdealError("the zero polynomial has no leading monomial", p)
    ctx = p.context()
    order = _as_order(order, ctx)
    return max(p.monoms(), key=order.sort_key(tuple(ctx.names())))


def leading_term(p, order):
    """``(coefficient, exponent tuple)`` of the leading term of ``p``.

    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> leading_term(3*x + y**2, "grevlex")
    (1, (0, 2))
    """
    e = leading_monomial(p, order)
    return p.coefficient(p.monoms().index(e)), e


def is_groebner(polys, order):
    """Whether ``polys`` is a Gröbner basis (not necessarily reduced) for ``order``.

    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> is_groebner([x - y, y**2 - 1], "lex"), is_groebner([x**2 - y, x*y - 1], "lex")
    (True, False)
    """
    polys = [p for p in polys if not p.is_zero()]
    if not polys:
        return True
    ctx = _context_of(polys)
    order = _as_order(order, ctx)
    real = _Realisation.get(order, tuple(ctx.names()))
    work = [real.to_work(p) for p in polys]
    vec = flint.fmpz_mpoly_vec(work, real.ctx)
    lms = [real.xpart(w.monomial(0)) for w in work]
    for i in range(len(work)):
        for j in range(i + 1, len(work)):
            if _disjoint(lms[i], lms[j]):
                continue
            sp = work[i].spoly(work[j])
            if not real.native:
                l = _lcm(lms[i], lms[j])
                big = _lcm(real.embed(lms[i]), real.embed(lms[j]))
                corr = tuple(a - b for a, b in zip(real.embed(l), big))
                if any(corr):
                    sp = sp * real.ctx.term(exp_vec=corr)
            if not sp.reduction_primitive_part(vec).is_zero():
                return False
    return True
