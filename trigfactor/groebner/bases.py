"""Reduced Gröbner bases over Q of python-flint ``fmpq_mpoly`` polynomials.

The engine is Buchberger's algorithm with the Gebauer–Möller criteria and the
sugar selection strategy (:mod:`trigfactor.groebner.buchberger`).  The pair
bookkeeping is Python, on packed monomials; every polynomial operation
(S-polynomials, reductions, the final inter-reduction) is one call into FLINT,
on integer polynomials (``fmpz_mpoly``) kept primitive, which controls
coefficient growth far better than monic rational arithmetic.

Orders and their realisation in FLINT contexts are in
:mod:`trigfactor.groebner.orders`, reduction and leading terms in
:mod:`trigfactor.groebner.reduction` (both re-exported here).

Inputs are converted once into the working context and the result once back,
made monic over Q, in the caller's context; changes of variables between
contexts are FLINT compositions, not loops over terms.
"""

import time

import flint

from trigfactor.errors import IdealError, TimeoutExceeded, deadline_for
from trigfactor.isolation import hard_limit
from trigfactor.groebner.buchberger import buchberger as _buchberger
from trigfactor.groebner.buchberger import interreduce as _interreduce
from trigfactor.groebner.buchberger import naive_reduced_basis as _naive_reduced_basis
from trigfactor.groebner.fglm import fglm, is_zero_dimensional
from trigfactor.groebner.flintctx import rational_twin
from trigfactor.groebner.orders import MonomialOrder, _Realisation, as_order, context_of
from trigfactor.groebner.reduction import (_remember_integers, integer_multiple, is_groebner,
                                           leading_monomial, leading_term, reduce)

__all__ = [
    "MonomialOrder",
    "groebner",
    "reduce",
    "leading_monomial",
    "leading_term",
    "is_groebner",
]


_METHODS = ("auto", "buchberger")


@hard_limit()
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
    ctx = context_of(polys)
    polys = [p for p in polys if not p.is_zero()]
    if not polys:
        return []
    if isinstance(polys[0], flint.fmpz_mpoly):
        ctx = flint.fmpq_mpoly_ctx.get(ctx.names(), ctx.ordering())
    order = as_order(order, ctx)
    return _groebner_pair(polys, order, ctx, deadline, method)[0]


def _groebner_pair(polys, order, ctx, deadline, method="auto", direct=False):
    """``(basis, integer)``: the reduced basis of nonzero ``polys`` in ``ctx`` and, when
    the computation ran in FLINT's own order on ``ctx``'s generators, the same
    elements as primitive ``fmpz_mpoly`` of that working context (else ``None``).

    ``direct`` (for a lex or block order): when FLINT's naive run cannot give the
    grevlex basis within its limits, complete the homogenised inputs themselves rather
    than the homogenised grevlex basis (:func:`_groebner_work`)."""
    real, work = _groebner_work(polys, order, ctx, deadline, method, direct)
    if real is None:
        return work, None        # FGLM's answer, already in ctx
    if work is None:
        return [ctx.constant(1)], None
    # (a homogenised computation's context has one generator more: not ctx's)
    own = real.identity and real.ctx.nvars() == ctx.nvars()
    if own and real.user_images(ctx)[0] is real.ctx:
        # the working context is ctx's integer twin: a change of coefficients only
        basis = [_monic(rational_twin(w, ctx), w.leading_coefficient()) for w in work]
    else:
        basis = [real.from_work(w, ctx) for w in work]
    if own:
        _remember_integers(list(zip(basis, work)))
        return basis, work
    return basis, None


def _reversed_exponents(item):
    return item[0][::-1]


def _degree(item):
    return sum(item[0])


def _by_leading(real, work):
    """The working polynomials ``work`` sorted by leading monomial, ascending (stable).

    Ascending grevlex is ascending degree, and at equal degree *descending* reversed
    exponent tuples: two stable sorts on plain tuples, a quarter faster than one sort
    on the negated key of :meth:`~trigfactor.groebner.orders._Realisation.work_key`
    (a 74-element basis in 13 variables: 220 against 300 us, half of it reading the
    leading monomials)."""
    if real.native and real.order.kind == "grevlex":
        keyed = [(w.monomial(0), w) for w in work]
        keyed.sort(key=_reversed_exponents, reverse=True)
        keyed.sort(key=_degree)
        return [w for _, w in keyed]
    key = real.work_key
    return sorted(work, key=lambda w: key(w.monomial(0)))


def _monic(q, lc):
    """``q / lc`` (``lc`` the leading coefficient, a nonzero ``fmpz``)."""
    return q if lc == 1 else q / flint.fmpq(lc)


def _groebner_work(polys, order, ctx, deadline, method="auto", direct=False):
    """The reduced basis of nonzero ``polys`` (of ``ctx``'s generators) for ``order``.

    Returns ``(real, work)``: the realisation and the reduced basis as primitive
    working polynomials sorted by leading monomial, ``work`` being ``None`` for
    the unit ideal; or ``(None, basis)`` with FGLM's answer in ``ctx``.
    Conversions out of the working context happen once, in the caller.

    ``direct``: see :func:`_groebner_pair`.  Dehomogenising a basis of the
    homogenisations of *any* generators gives a basis of their ideal (see
    :func:`_homogenised_basis`); homogenising a grevlex basis first only keeps the
    degrees down.  For generators that are already close to bases (the
    ``t a_i, (1 - t) b_j`` of an intersection of two reduced bases) the grevlex
    basis costs about as much as the basis wanted, so it is skipped when FLINT
    cannot give it at once.
    """
    names = tuple(ctx.names())
    if order.kind in ("lex", "block") and len(order.variables) > 1:
        # (with one variable every order is the same and Buchberger runs as is)
        # Not graded: Buchberger run directly in such an order wanders into
        # huge degrees and coefficients (a one-variable elimination that
        # Singular does in 1 ms did not finish in 60 s).  So: a grevlex basis
        # first; for a zero-dimensional ideal FGLM converts it, otherwise the
        # homogenised basis is completed, where every step keeps its degree.
        source = MonomialOrder.grevlex(order.variables)
        if direct and method == "auto":
            sreal = _Realisation.get(source, names)
            inputs = [sreal.to_work(p) for p in polys]
            naive = _naive_reduced_basis(sreal, inputs)
            if naive is None:
                # (the source realisation is native on the order's variables: its
                # exponents are order coordinates)
                terms = [(w.monoms(), w.coeffs()) for w in inputs]
                real, work = _homogenised_basis(terms, order, names, deadline)
                if any(w.is_constant() for w in work):
                    return real, None
                return real, _reduced_sorted(real, work, deadline)
            swork = (None if naive[0].is_constant()
                     else _by_leading(sreal, naive))
        else:
            sreal, swork = _groebner_work(polys, source, ctx, deadline, method)
        if swork is None:
            return sreal, None
        # The signs of the monic basis; the source context is native, its
        # coordinates those of the order.
        swork = [w if w.leading_coefficient() > 0 else -w for w in swork]
        lms = [w.monomial(0) for w in swork]
        if (len(order.variables) == len(names)
                and is_zero_dimensional(lms, range(len(order.variables)))):
            return None, fglm([sreal.from_work(w, ctx) for w in swork], source, order, ctx,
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
        if method == "auto":
            # FLINT runs on the inputs as they are: its size limits, not a
            # homogenisation, keep the coefficient growth in check.
            naive = _naive_reduced_basis(real, work)
            if naive is not None:
                if naive[0].is_constant():
                    return real, None
                return real, _by_leading(real, naive)
        # graded: the first term has the largest degree, the last the smallest
        if not all(w.total_degree() == sum(w.monomial(len(w) - 1)) for w in work):
            # Homogeneous computations keep every reduction inside one degree;
            # run directly, sugar or not, small random 4-variable ideals went
            # through 10**5-bit coefficients (and past any deadline) to 100-bit
            # answers.  (The terms are read only here: most bases come from FLINT above.)
            terms = [(w.monoms(), w.coeffs()) for w in work]
            real, work = _homogenised_basis(terms, order, names, deadline)
            if any(w.is_constant() for w in work):
                return real, None
        else:
            work = _buchberger(real, work, [w.total_degree() for w in work], deadline,
                               homogeneous=True)
            if work is None:
                return real, None
    return real, _reduced_sorted(real, work, deadline)


def _reduced_sorted(real, work, deadline):
    """The reduced basis of the Gröbner basis ``work``, sorted by leading monomial."""
    if deadline is not None and time.monotonic() > deadline:
        raise TimeoutExceeded("Gröbner basis computation ran past its deadline")
    return _by_leading(real, _interreduce(real, work))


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

