"""Reduction modulo a Gröbner basis, leading terms, and integer forms of polynomials.

Every zero test and normal form of the engine goes through FLINT's division of
integer polynomials (``reduction_primitive_part``), in the working context of a
:class:`~trigfactor.groebner.orders.MonomialOrder`.
"""

import operator
import threading

import flint

from trigfactor.errors import IdealError
from trigfactor.groebner.flintctx import names_of
from trigfactor.groebner.orders import (_FLINT_ORDERING, MonomialOrder, _Realisation,  # noqa: F401 (doctests)
                                        as_order, context_of)

__all__ = ["reduce", "reduce_many", "BasisReducer", "leading_monomial", "leading_term",
           "is_groebner", "integer_multiple"]



# map() over C operators: these run once per pair and dominate small inputs.
def _divides(a, b):
    return all(map(operator.le, a, b))


def _lcm(a, b):
    return tuple(map(max, a, b))


def _disjoint(a, b):
    return not any(map(min, a, b))


#: id(p) -> (p, primitive integer multiple), for inputs met again.  Safe across threads:
#: an entry keeps ``p`` alive (its id is not reused while it is there) and a hit is taken
#: only when the stored object *is* ``p``.  Inserts are single dict stores; the lock only
#: keeps two threads from clearing the full cache at once (a clear between the inserts of
#: another thread can lose entries, never make a wrong one).
_INTEGERS = {}
_INTEGERS_LOCK = threading.Lock()
_INTEGERS_LIMIT = 4096


def integer_multiple(p, zctx):
    """The primitive ``fmpz_mpoly`` of ``zctx`` (``p``'s generators) that is a positive
    rational multiple of the ``fmpq_mpoly`` ``p``; memoised by identity.

    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "degrevlex")
    >>> x, y = ctx.gens()
    >>> integer_multiple(x / 2 - y / 3, flint.fmpz_mpoly_ctx.get(("x", "y"), "degrevlex"))
    3*x - 2*y
    """
    if isinstance(p, flint.fmpz_mpoly) and p.context() is zctx:
        return p.primitive()[1]
    hit = _INTEGERS.get(id(p))
    if hit is not None and hit[0] is p and hit[1].context() is zctx:
        return hit[1]
    w = _Realisation._integer_form(p, zctx)[0].primitive()[1]
    if len(_INTEGERS) >= _INTEGERS_LIMIT:
        _clear_integers(1)
    _INTEGERS[id(p)] = (p, w)
    return w


def _clear_integers(room):
    with _INTEGERS_LOCK:
        if len(_INTEGERS) + room > _INTEGERS_LIMIT:
            _INTEGERS.clear()


def _remember_integers(pairs):
    """Remember ``(p, w)`` pairs (``w`` the integer form of ``p``): a basis at once."""
    if len(_INTEGERS) + len(pairs) > _INTEGERS_LIMIT:
        _clear_integers(len(pairs))
    for p, w in pairs:
        _INTEGERS[id(p)] = (p, w)


def reduce(p, basis, order):
    """Normal form of ``p`` modulo the Gröbner basis ``basis``, exactly over Q.

    If ``basis`` is not a Gröbner basis for ``order`` the result is a remainder
    of multivariate division, which need not be unique.

    Examples
    --------
    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> from trigfactor.groebner.bases import groebner
    >>> G = groebner([x**2 + y**2 - 1, x - y], "lex")
    >>> reduce(3*x**2 + x, G, "lex")
    y + 3/2
    """
    ctx = context_of([p] + list(basis))
    order = as_order(order, ctx)
    return reduce_many([p], basis, order, ctx)[0]


def reduce_many(ps, basis, order, ctx):
    """Exact normal forms of several polynomials of ``ctx`` modulo one basis (one setup).

    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> reduce_many([x**2, x*y], [x - y, y**2 - 1], MonomialOrder.lex(["x", "y"]), ctx)
    [1, 1]
    """
    nf = BasisReducer(basis, order, ctx)
    return [nf(p) for p in ps]


class BasisReducer:
    """Exact normal forms of polynomials of ``ctx`` modulo one basis, its conversion to
    FLINT's integers made once (an ideal keeps one for all its normal forms).

    If ``basis`` is not a Gröbner basis for ``order`` the results are remainders of
    multivariate division, which need not be unique.

    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> from trigfactor.groebner.bases import groebner
    >>> nf = BasisReducer(groebner([x**2 + y**2 - 1, x - y], "grevlex"),
    ...                   MonomialOrder.grevlex(["x", "y"]), ctx)
    >>> nf(3*x**2 + x), nf(x - y), nf(ctx.constant(5))
    (y + 3/2, 0, 5)
    """

    __slots__ = ("_ctx", "_state")

    def __init__(self, basis, order, ctx):
        self._ctx = ctx
        basis = [g for g in basis if not g.is_zero()]
        if not basis or any(g.is_constant() for g in basis):
            # nothing to reduce by, or the unit ideal (every normal form zero)
            self._state = bool(basis)
            return
        real = _Realisation.get(order, names_of(ctx))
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
        if real.identity and all(type(g) is flint.fmpq_mpoly for g in basis):
            # (the working generators are the caller's: read straight into ectx)
            work = [_Realisation._integer_form(g, ectx)[0].primitive()[1] for g in basis]
        else:
            work = [real.to_work(g).compose(*up, ctx=ectx) for g in basis]
        vec = flint.fmpz_mpoly_vec(work, ectx)
        self._state = (real, up, ectx, vec, ectx.gen(n), (0,) * n + (1,), down)

    def __call__(self, p):
        """The normal form of ``p``."""
        state = self._state
        if state is True:
            return self._ctx.from_dict({})
        if state is False or p.is_zero():
            return p
        real, up, ectx, vec, ugen, uexp, down = state
        if real.identity and type(p) is flint.fmpq_mpoly:
            # the working generators are p's, in p's order: p read straight into the
            # extended context (one parse, no composition)
            w, den = _Realisation._integer_form(p, ectx)
            content, w = w.primitive()
            lam = flint.fmpq(den) / flint.fmpq(content)      # w = lam * p
        else:
            w, lam = real.to_work_scaled(p)
            w = w.compose(*up, ctx=ectx)
        r = (w - ugen).reduction_primitive_part(vec)
        kappa = r[uexp]                          # r = (lam*NF(p) - u) * (-kappa)
        nf = real.to_user(r - kappa * ugen, self._ctx, down)
        return nf / (-flint.fmpq(kappa) * lam)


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
    order = as_order(order, ctx)
    real = _Realisation.get(order, names_of(ctx))
    if real.identity and _FLINT_ORDERING.get(order.kind) == ctx.ordering().value:
        return p.monomial(0)            # FLINT stores the leading term first
    return max(p.monoms(), key=real.lead_key())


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
    ctx = context_of(polys)
    order = as_order(order, ctx)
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
