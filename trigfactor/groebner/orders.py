"""Monomial orders and their realisation in FLINT contexts.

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
"""

from __future__ import annotations

import itertools
import operator
from typing import TYPE_CHECKING

import flint

from trigfactor.errors import IdealError
from trigfactor.groebner.flintctx import (integer_context, names_of, plain_names, rational_twin,
                                          remember)

if TYPE_CHECKING:
    from collections.abc import Callable, Iterable, Sequence

__all__ = ["MonomialOrder", "context_of", "as_order"]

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
    # set once in __init__ through object.__setattr__ (declared for the type checker)
    _blocks: tuple[tuple[str, tuple[str, ...]], ...]
    _variables: tuple[str, ...]
    _cache: dict

    def __init__(self, blocks: Iterable[tuple[str, Sequence[str]]]) -> None:
        canon: list[tuple[str, tuple[str, ...]]] = []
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

    def __reduce__(self):
        # rebuilt from its blocks (the per-context cache is derived data)
        return (MonomialOrder, (self._blocks,))

    @classmethod
    def lex(cls, variables: Sequence[str]) -> MonomialOrder:
        """Lexicographic order, ``variables[0]`` most significant.

        >>> MonomialOrder.lex(["x", "y"]).blocks
        (('lex', ('x', 'y')),)
        """
        return cls([("lex", _check_names(variables, "lex"))])

    @classmethod
    def deglex(cls, variables: Sequence[str]) -> MonomialOrder:
        """Total degree, ties broken by lex (Singular ``Dp``).

        >>> MonomialOrder.deglex(["x", "y", "z"]).kind
        'deglex'
        """
        return cls([("deglex", _check_names(variables, "deglex"))])

    @classmethod
    def grevlex(cls, variables: Sequence[str]) -> MonomialOrder:
        """Graded reverse lexicographic order (Singular ``dp``, Maple ``tdeg``).

        >>> MonomialOrder.grevlex(["x", "y", "z"]).kind
        'grevlex'
        """
        return cls([("grevlex", _check_names(variables, "grevlex"))])

    @classmethod
    def block(cls, blocks: Sequence[Sequence[str]],
              inner: str | Sequence[str] = "grevlex") -> MonomialOrder:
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
    def blocks(self) -> tuple[tuple[str, tuple[str, ...]], ...]:
        """The canonical blocks, a tuple of ``(inner_kind, names)``."""
        return self._blocks

    @property
    def variables(self) -> tuple[str, ...]:
        """All variable names, most significant first."""
        return self._variables

    @property
    def kind(self) -> str:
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

    def sort_key(self, names: Sequence[str]) -> Callable[[Sequence[int]], tuple]:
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
        self._lead_key = None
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
            zctx = integer_context(names_of(user_ctx), user_ctx.ordering())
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
        return rational_twin(w, user_ctx)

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

    def lead_key(self):
        """A key on user exponent tuples that orders them as :meth:`user_key` does, built
        for speed: per block, ``operator.itemgetter`` picks the exponents and the key is
        the block degree (graded blocks) and the exponents, negated and reversed for
        grevlex (the embedding's prefix sums compare in the same way; the tests check
        the two keys against each other).  Unlisted generators are checked as there."""
        cached = self._lead_key
        if cached is not None:
            return cached
        index = {n: i for i, n in enumerate(self.names)}
        parts = []
        for kind, bnames in self.order.blocks:
            idx = [index[v] for v in bnames]
            if kind == "grevlex":
                idx.reverse()
            get = operator.itemgetter(*idx)
            parts.append((kind, get if len(idx) > 1 else (lambda e, g=get: (g(e),))))
        unlisted, user_key = self.unlisted, self.user_key

        def key(e):
            if unlisted:
                user_key(e)     # (raises for an unlisted generator that occurs)
            out = ()
            for kind, get in parts:
                vals = get(e)
                if kind == "lex":
                    out += vals
                elif kind == "deglex":
                    out += (sum(vals),) + vals
                else:
                    out += (sum(vals),) + tuple([-v for v in vals])
            return out
        self._lead_key = key
        return key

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
    def _integer_form(p, zctx):
        """``(w, den)``: the ``fmpz_mpoly`` ``w = den * p`` of ``zctx`` for the
        ``fmpq_mpoly`` ``p``, generators matched by name (``p``'s must all be in ``zctx``).

        Through FLINT's own printer and parser, both in C and exact: the exponent
        tuples and coefficients of the terms, built as Python objects and handed to
        ``from_dict``, cost 2.8x as much (376 against 135 us on a 74-term
        polynomial in 9 variables), and this conversion runs hundreds of times in a
        small decomposition.  Most polynomials met have integer coefficients already
        (no ``/`` in the printed form): the denominator is looked for only otherwise.
        The answers are remembered by the printed form: the decomposition builds equal
        polynomials afresh (half of the 1200 converted on the 3-chain were met before),
        and printing costs a third of printing and parsing.

        >>> import flint
        >>> q = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
        >>> x, y = q.gens()
        >>> _Realisation._integer_form(x / 2 - y / 3, flint.fmpz_mpoly_ctx.get(("y", "x"), "lex"))
        (-2*y + 3*x, 6)
        >>> _Realisation._integer_form(4*x - y, flint.fmpz_mpoly_ctx.get(("x", "y"), "lex"))
        (4*x - y, 1)
        """
        if plain_names(p.context()) and plain_names(zctx):
            text = p.str()
            key = (zctx, text)
            hit = _PARSED.get(key)
            if hit is not None:
                return hit
            den = _ONE
            if "/" in text:
                den = flint.fmpq_poly(p.coeffs()).denom()
                text = (p * den).str()
            w = flint.fmpz_mpoly(text, zctx)
            if len(w) == len(p):
                return remember(_PARSED, key, (w, den))     # (w is never changed in place)
        # A name that is not an identifier (``x+y``) would be read as an expression.
        coeffs = p.coeffs()
        den = flint.fmpq_poly(coeffs).denom() if coeffs else flint.fmpz(1)
        q = p * den if den != 1 else p
        names = tuple(p.context().names())
        own = zctx if tuple(zctx.names()) == names else flint.fmpz_mpoly_ctx.get(names, "lex")
        w = own.from_dict(dict(zip(q.monoms(), [int(c) for c in q.coeffs()])))
        return (w if own is zctx else w.project_to_context(zctx)), den

    def to_work_scaled(self, p):
        """``(w, s)``: the primitive working ``fmpz_mpoly`` ``w = s * p`` of the
        user polynomial ``p`` (``fmpq_mpoly`` or ``fmpz_mpoly``), ``s`` rational."""
        if not len(p):
            return self.ctx.from_dict({}), flint.fmpq(1)
        self._check_listed(p)
        den = flint.fmpz(1)
        if isinstance(p, flint.fmpq_mpoly):
            if self.identity:
                w, den = self._integer_form(p, self.ctx)
            else:
                zctx = integer_context(self.names, "lex")
                w, den = self._integer_form(p, zctx)
                w = w.compose(*self.uimages, ctx=self.ctx)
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


_REALISATIONS: dict = {}   # (order, names) -> _Realisation, shared by equal orders

_ONE = flint.fmpz(1)

#: (integer context, printed rational polynomial) -> its integer form and denominator
_PARSED: dict = {}


def context_of(polys):
    """The one FLINT context of ``polys`` (IdealError for mixed contexts or other types)."""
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


def as_order(order, ctx):
    """``order`` as a :class:`MonomialOrder` (a name ``"lex"``, ``"deglex"``, ``"grevlex"`` means
    that order on ``ctx``'s generators in context order)."""
    if isinstance(order, MonomialOrder):
        return order
    if isinstance(order, str) and order in _KINDS:
        return MonomialOrder([(order, names_of(ctx))])
    raise IdealError(
        f"order must be a MonomialOrder or one of {_KINDS!r}, not {order!r}", order)


# ---------------------------------------------------------------------------
# Buchberger with Gebauer–Möller and sugar, on working-context fmpz_mpoly.
