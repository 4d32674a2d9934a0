"""Reduced Gröbner bases over Q of python-flint ``fmpq_mpoly`` polynomials.

The engine is Buchberger's algorithm with the Gebauer–Möller criteria and the
sugar selection strategy (:mod:`trigfactor.groebner.buchberger`).  The pair
bookkeeping is Python, on packed monomials; every polynomial operation
(S-polynomials, reductions, the final inter-reduction) is one call into FLINT,
on integer polynomials (``fmpz_mpoly``) kept primitive, which controls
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
made monic over Q, in the caller's context; changes of variables between
contexts are FLINT compositions, not loops over terms.
"""

import itertools
import operator
import threading
import time

import flint

from trigfactor.errors import IdealError, TimeoutExceeded, deadline_for
from trigfactor.groebner.buchberger import buchberger as _buchberger
from trigfactor.groebner.buchberger import interreduce as _interreduce
from trigfactor.groebner.buchberger import naive_reduced_basis as _naive_reduced_basis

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
        self._images()

    @classmethod
    def get(cls, order, names):
        names = tuple(names)
        key = ("real", names)
        real = order._cache.get(key)
        if real is None:
            # Callers build equal orders afresh on every call (the decomposition
            # engine does hundreds), so share realisations across equal orders.
            real = _REALISATIONS.get((order, names))
            if real is None:
                if len(_REALISATIONS) >= 1024:
                    _REALISATIONS.clear()
                real = _REALISATIONS[(order, names)] = cls(order, names)
            order._cache[key] = real
        return real

    def _images(self):
        # The embedding as a substitution: FLINT applies monomial substitutions
        # in C, where a Python loop over the terms was a large share of small
        # computations.  ``oimages[k]`` is the image of order coordinate k;
        # ``uimages[i]`` that of user generator i (unlisted ones go to 1, after
        # a check that they do not occur).
        k = len(self.perm)
        if self.native:
            self.oimages = tuple(self.ctx.gens())
        else:
            self.oimages = tuple(self.ctx.term(exp_vec=self.embed([int(i == j) for j in range(k)]))
                                 for i in range(k))
        uimages = [self.ctx.constant(1)] * len(self.names)
        for c, i in enumerate(self.perm):
            uimages[i] = self.oimages[c]
        self.uimages = tuple(uimages)
        # Work and user coordinates coincide: terms go into the working
        # context as they are.
        self.identity = self.native and self.perm == tuple(range(len(self.names)))
        self.octx = (self.ctx if self.native
                     else flint.fmpz_mpoly_ctx.get(self.order.variables, "lex"))
        self._user = {}

    def user_images(self, user_ctx):
        """``(zctx, images)``: the integer context with ``user_ctx``'s names and
        ordering, and the images there of the working generators (weights go
        to 1, variables to themselves, a generator past the user's, like a
        homogenising one, to 1)."""
        cached = self._user.get(user_ctx)
        if cached is None:
            zctx = flint.fmpz_mpoly_ctx.get(tuple(user_ctx.names()), user_ctx.ordering())
            images = [zctx.constant(1)] * self.ctx.nvars()
            gens = zctx.gens()
            for c, i in enumerate(self.perm):
                if i < len(gens):
                    images[self.xpos[c]] = gens[i]
            cached = self._user[user_ctx] = (zctx, images)
        return cached

    def to_user(self, w, user_ctx, images=None):
        """The working ``fmpz_mpoly`` ``w`` as an ``fmpq_mpoly`` of ``user_ctx``.

        FLINT composes integer polynomials at twice the speed of rational ones,
        so the change of variables happens before the change of coefficients.
        ``images`` overrides those of :meth:`user_images` (with its context).
        """
        zctx, default = self.user_images(user_ctx)
        if w.context() is not zctx:
            w = w.compose(*(images or default), ctx=zctx)
        q = flint.fmpq_mpoly(w)
        if q.context() is not user_ctx:
            # (a context made outside the cache of ``get``: equal, not the same)
            q = user_ctx.from_dict(q.to_dict())
        return q

    # -- monomials ---------------------------------------------------------
    def _make_work_key(self):
        if not self.native:
            return tuple  # lex on the working variables
        kind = self.order.blocks[0][0]
        if kind == "lex":
            return tuple
        if kind == "deglex":
            return lambda e: (sum(e), tuple(e))
        return lambda e: (sum(e), tuple(map(operator.neg, reversed(e))))

    def embed(self, a):
        """Working exponents of the monomial with order-coordinates ``a``."""
        if self.native:
            return tuple(a)
        out = []
        for lo, hi, cuts in self.plan:
            block = a[lo:hi]
            if cuts:
                # weights are prefix sums of the block (cuts are absolute ends)
                sums = list(itertools.accumulate(block))
                out.extend([sums[c - lo - 1] for c in cuts])
            out.extend(block)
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
        return tuple([w[p] for p in self.xpos])

    def user_key(self, e):
        for i in self.unlisted:
            if e[i]:
                raise IdealError(
                    f"generator {self.names[i]!r} occurs but the order "
                    f"{self.order!r} does not list it", self.names[i])
        return self.work_key(self.embed(tuple(e[i] for i in self.perm)))

    # -- polynomials -------------------------------------------------------
    def _check_listed(self, p):
        if self.unlisted:
            degrees = p.degrees()
            for i in self.unlisted:
                if degrees[i]:
                    raise IdealError(
                        f"generator {self.names[i]!r} occurs in {p} but the order "
                        f"{self.order!r} does not list it", p)

    @staticmethod
    def _integer_terms(p):
        """``(monoms, coeffs, den)``: ``den * p`` has the integer ``coeffs``."""
        coeffs = p.coeffs()
        den = flint.fmpz(1)
        if isinstance(p, flint.fmpq_mpoly) and coeffs:
            # an fmpq_poly keeps its coefficients over their least common denominator:
            # FLINT finds it in C (a quarter of this conversion's time in Python)
            line = flint.fmpq_poly(coeffs)
            den, coeffs = line.denom(), line.numer().coeffs()
        return p.monoms(), coeffs, den

    def to_work_scaled(self, p):
        """``(w, s)``: the primitive working ``fmpz_mpoly`` ``w = s * p`` of the
        user polynomial ``p`` (``fmpq_mpoly`` or ``fmpz_mpoly``), ``s`` rational."""
        if not len(p):
            return self.ctx.from_dict({}), flint.fmpq(1)
        self._check_listed(p)
        den = flint.fmpz(1)
        if isinstance(p, flint.fmpq_mpoly):
            monoms, coeffs, den = self._integer_terms(p)
            if self.identity:
                w = self.ctx.from_dict(dict(zip(monoms, coeffs)))
            else:
                zctx = flint.fmpz_mpoly_ctx.get(self.names, "lex")
                w = zctx.from_dict(dict(zip(monoms, coeffs))).compose(*self.uimages, ctx=self.ctx)
        elif p.context() is self.ctx:
            w = p
        else:
            w = p.compose(*self.uimages, ctx=self.ctx)
        content, w = w.primitive()
        return w, flint.fmpq(den) / flint.fmpq(content)

    def to_work(self, p):
        """The primitive working ``fmpz_mpoly`` of ``p`` (see :meth:`to_work_scaled`)."""
        return self.to_work_scaled(p)[0]

    def from_order_terms(self, monoms, coeffs):
        """The working ``fmpz_mpoly`` with the given terms, exponents in order
        coordinates (not made primitive)."""
        w = self.octx.from_dict(dict(zip(monoms, coeffs)))
        return w if self.native else w.compose(*self.oimages, ctx=self.ctx)

    def from_work(self, w, user_ctx, monic=True):
        """Working ``fmpz_mpoly`` -> ``fmpq_mpoly`` of ``user_ctx`` (monic)."""
        if not len(w):
            return user_ctx.from_dict({})
        q = self.to_user(w, user_ctx)
        return q / flint.fmpq(w.leading_coefficient()) if monic else q


_REALISATIONS = {}   # (order, names) -> _Realisation, shared by equal orders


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


_METHODS = ("auto", "buchberger")


def groebner(polys, order, *, deadline=None, method="auto", timeout=None):
    """Reduced Gröbner basis over Q.

    Parameters
    ----------
    polys : sequence of flint.fmpq_mpoly
        Generators, all in one context.
    order : MonomialOrder or str
        The monomial order; a string ``"lex"``, ``"deglex"`` or ``"grevlex"``
        means that order on the context's generators in context order.
    deadline : float, optional
        Internal: a :func:`time.monotonic` value; past it the computation stops.
    method : {"auto", "buchberger"}
        ``"auto"`` first lets FLINT's naive Buchberger (``buchberger_naive``)
        try a graded or native order, within the size limits
        :data:`trigfactor.groebner.buchberger.NAIVE_LIMITS`; small bases come 2-4x
        faster from it.  Past the limits, and for block orders, the
        Gebauer–Möller engine of :mod:`trigfactor.groebner.buchberger` computes the
        basis, which ``"buchberger"`` asks for from the start.
    timeout : float, optional
        Seconds (the public spelling of the time limit); the earlier of it and
        ``deadline`` counts.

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
    >>> groebner([x**2 + y**2 - 1, x - y], "grevlex", method="buchberger")
    [x - y, y^2 - 1/2]
    """
    if method not in _METHODS:
        raise IdealError(f"method must be one of {_METHODS!r}, not {method!r}", method)
    if timeout is not None:
        deadline = deadline_for(timeout, deadline)
    if deadline is not None and time.monotonic() > deadline:
        # before FLINT's naive run too, which cannot be stopped once started
        raise TimeoutExceeded("Gröbner basis computation ran past its deadline")
    polys = [p for p in polys]
    ctx = _context_of(polys)
    polys = [p for p in polys if not p.is_zero()]
    if not polys:
        return []
    if isinstance(polys[0], flint.fmpz_mpoly):
        ctx = flint.fmpq_mpoly_ctx.get(ctx.names(), ctx.ordering())
    order = _as_order(order, ctx)
    return _groebner_pair(polys, order, ctx, deadline, method)[0]


def _groebner_pair(polys, order, ctx, deadline, method="auto"):
    """``(basis, integer)``: the reduced basis of nonzero ``polys`` in ``ctx`` and, when
    the computation ran in FLINT's own order on ``ctx``'s generators, the same
    elements as primitive ``fmpz_mpoly`` of that working context (else ``None``)."""
    real, work = _groebner_work(polys, order, ctx, deadline, method)
    if real is None:
        return work, None        # FGLM's answer, already in ctx
    if work is None:
        return [ctx.constant(1)], None
    basis = [real.from_work(w, ctx) for w in work]
    # (a homogenised computation's context has one generator more: not ctx's)
    if real.identity and real.ctx.nvars() == ctx.nvars():
        for q, w in zip(basis, work):
            _remember_integer(q, w)
        return basis, work
    return basis, None


#: id(p) -> (p, primitive integer multiple), for inputs met again.  Safe across threads:
#: an entry keeps ``p`` alive (its id is not reused while it is there) and a hit is taken
#: only when the stored object *is* ``p``; the lock makes "clear when full, then insert"
#: one step, so a concurrent computation never sees a half-updated cache.
_INTEGERS = {}
_INTEGERS_LOCK = threading.Lock()


def integer_multiple(p, zctx):
    """The primitive ``fmpz_mpoly`` of ``zctx`` (``p``'s generators) that is a positive
    rational multiple of the ``fmpq_mpoly`` ``p``; memoised by identity.

    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "degrevlex")
    >>> x, y = ctx.gens()
    >>> integer_multiple(x / 2 - y / 3, flint.fmpz_mpoly_ctx.get(("x", "y"), "degrevlex"))
    3*x - 2*y
    """
    hit = _INTEGERS.get(id(p))
    if hit is not None and hit[0] is p and hit[1].context() is zctx:
        return hit[1]
    monoms, coeffs, _ = _Realisation._integer_terms(p)
    w = zctx.from_dict(dict(zip(monoms, coeffs))).primitive()[1]
    _remember_integer(p, w)
    return w


def _remember_integer(p, w):
    with _INTEGERS_LOCK:
        if len(_INTEGERS) >= 4096:
            _INTEGERS.clear()
        _INTEGERS[id(p)] = (p, w)


def _groebner_work(polys, order, ctx, deadline, method="auto"):
    """The reduced basis of nonzero ``polys`` (of ``ctx``'s generators) for ``order``.

    Returns ``(real, work)``: the realisation and the reduced basis as primitive
    working polynomials sorted by leading monomial, ``work`` being ``None`` for
    the unit ideal; or ``(None, basis)`` with FGLM's answer in ``ctx``.
    Conversions out of the working context happen once, in the caller.
    """
    names = tuple(ctx.names())
    if order.kind in ("lex", "block") and len(order.variables) > 1:
        # (with one variable every order is the same and Buchberger runs as is)
        # Not graded: Buchberger run directly in such an order wanders into
        # huge degrees and coefficients (a one-variable elimination that
        # Singular does in 1 ms did not finish in 60 s).  So: a grevlex basis
        # first; for a zero-dimensional ideal FGLM converts it, otherwise the
        # homogenised basis is completed, where every step keeps its degree.
        from trigfactor.groebner.fglm import _fglm, _is_zero_dimensional
        source = MonomialOrder.grevlex(order.variables)
        sreal, swork = _groebner_work(polys, source, ctx, deadline, method)
        if swork is None:
            return sreal, None
        # The signs of the monic basis; the source context is native, its
        # coordinates those of the order.
        swork = [w if w.leading_coefficient() > 0 else -w for w in swork]
        lms = [w.monomial(0) for w in swork]
        if (len(order.variables) == len(names)
                and _is_zero_dimensional(lms, range(len(order.variables)))):
            return None, _fglm([sreal.from_work(w, ctx) for w in swork], source, order, ctx,
                               deadline)
        # (the source context may carry a homogenising variable, unused, last)
        k = len(order.variables)
        terms = [(w.monoms(), w.coeffs()) for w in swork]
        if sreal.ctx.nvars() > k:
            terms = [([e[:k] for e in monoms], coeffs) for monoms, coeffs in terms]
        real, work = _homogenised_basis(terms, order, names, deadline)
    else:
        # Native to FLINT and graded (or univariate).
        real = _Realisation.get(order, names)
        if real.identity:
            # Order coordinates are the user's; inputs are often the outputs of
            # earlier bases, whose integer forms are remembered.
            work = [integer_multiple(p, real.ctx) for p in polys]
        else:
            work = [real.to_work(p) for p in polys]
        # graded: the first term has the largest degree, the last the smallest
        homogeneous = all(sum(w.monomial(0)) == sum(w.monomial(len(w) - 1)) for w in work)
        if not homogeneous:
            terms = [(w.monoms(), w.coeffs()) for w in work]
        if method == "auto":
            # FLINT runs on the inputs as they are: its size limits, not a
            # homogenisation, keep the coefficient growth in check.
            naive = _naive_reduced_basis(real, work)
            if naive is not None:
                if naive[0].is_constant():
                    return real, None
                return real, sorted(naive, key=lambda w: real.work_key(w.monomial(0)))
        if not homogeneous:
            # Homogeneous computations keep every reduction inside one degree;
            # run directly, sugar or not, small random 4-variable ideals went
            # through 10**5-bit coefficients (and past any deadline) to 100-bit
            # answers.
            real, work = _homogenised_basis(terms, order, names, deadline)
            if any(w.is_constant() for w in work):
                return real, None
        else:
            work = _buchberger(real, work, [w.total_degree() for w in work], deadline,
                               homogeneous=True)
            if work is None:
                return real, None
    if deadline is not None and time.monotonic() > deadline:
        raise TimeoutExceeded("Gröbner basis computation ran past its deadline")
    return real, sorted(_interreduce(real, work), key=lambda w: real.work_key(w.monomial(0)))


def _is_homogeneous(p):
    degrees = {sum(e) for e in p.monoms()}
    return len(degrees) <= 1


def _homogenised_basis(terms, order, names, deadline):
    """A Gröbner basis (not reduced) of the ideal of some polynomials for ``order``,
    from a basis of their homogenisations.

    The polynomials are given by their terms ``(monoms, coeffs)``, exponents in
    order coordinates and integer coefficients; ``names`` are the generators of
    the caller's context.  Returns ``(hreal, basis)``: the realisation of the
    homogenised order and the dehomogenised basis in its working context (h
    set to 1, so unused: on polynomials free of h the homogenised order *is*
    ``order``).

    The homogenising variable h comes last, after all of ``order``: the terms
    of a homogeneous polynomial differ in their x-part, so its leading term is
    ``LT(f|h=1) * h^k``; hence dehomogenising a basis of ``<f^h>`` gives a
    basis of ``<f>`` (if ``f`` is in the ideal, ``h^k f^h`` is in ``<f^h>``).
    With the polynomials a grevlex basis, ``<f^h>`` is the full homogenisation.
    """
    h = "_h"
    while h in names:
        h = "_" + h
    if order.kind == "grevlex":
        # the same order on homogeneous polynomials, and native to FLINT
        horder = MonomialOrder.grevlex(order.variables + (h,))
    else:
        horder = MonomialOrder(list(order.blocks) + [("lex", (h,))])
    hreal = _Realisation.get(horder, names + (h,))
    work, degrees = [], []
    for monoms, coeffs in terms:
        d = max(map(sum, monoms))
        hw = hreal.from_order_terms([e + (d - sum(e),) for e in monoms], coeffs)
        work.append(hw.primitive()[1])
        degrees.append(d)
    basis = _buchberger(hreal, work, degrees, deadline, homogeneous=True)
    if basis is None:
        return hreal, [hreal.ctx.constant(1)]
    # Setting h = 1 in place is one cheap C call; moving to the context of
    # ``order`` would be a composition per element.
    hpos = hreal.xpos[len(order.variables)]
    return hreal, [w.subs({hpos: 1}).primitive()[1] for w in basis]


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
    # straight from the extended working context to the caller's (u is gone)
    zctx, images = real.user_images(ctx)
    down = list(images) + [zctx.constant(0)]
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
        kappa = r[uexp]                          # r = (lam*NF(p) - u) * (-kappa)
        nf = real.to_user(r - kappa * ugen, ctx, down)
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
