"""Ideal membership: zero tests modulo Gröbner bases in FLINT's integer contexts.

FLINT reduces by integer polynomials only (``reduction_primitive_part``, one C call):
a polynomial is in the ideal of a grevlex Gröbner basis exactly when the primitive
remainder of an integer multiple is zero.  :func:`reduces_to_zero` and
:func:`contains_all` test against a known basis (cached in integer form by identity);
:class:`IntegerGrevlex` serves many tests, and growing bases, in one integer context.
"""

import threading

import flint

from trigfactor.groebner.buchberger import NAIVE_LIMITS
from trigfactor.groebner.contexts import grevlex_of, is_unit
from trigfactor.groebner.flintctx import integer_context, names_of
from trigfactor.groebner.reduction import integer_multiple
from trigfactor.groebner.reduction import reduce as _gb_reduce

__all__ = ["integer_basis", "reduces_to_zero", "contains_all", "same_ideal", "basis_key", "small_power_in",
           "keep_minimal", "IntegerGrevlex", "BasisMembership"]

#: Integer bases by the identity of the basis list (the entry keeps it alive); the lock
#: makes "clear when full, then insert" one step for concurrent threads.
_ZCACHE = {}
_ZCACHE_LOCK = threading.Lock()


def integer_basis(basis, ctx):
    """FLINT integer vector of a grevlex basis in the working context (cached by identity).

    FLINT reduces by integer polynomials only (``reduction_primitive_part``, one C call):
    membership tests modulo ``basis`` run there.

    >>> from trigfactor.groebner.ideal_ops import gb, working_context
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> [str(w) for w in integer_basis(gb([x - y/2, y**2 - 1], ctx), ctx)]
    ['2*x - y', 'y^2 - 1']
    """
    hit = _ZCACHE.get(id(basis))
    if hit is not None and hit[0] is basis:
        return hit[1]
    zctx = integer_context(names_of(ctx))
    vec = flint.fmpz_mpoly_vec([integer_multiple(g, zctx) for g in basis], zctx)
    _remember_integer_basis(basis, vec)
    return vec


def _remember_integer_basis(basis, vec):
    with _ZCACHE_LOCK:
        if len(_ZCACHE) > 512:
            _ZCACHE.clear()
        _ZCACHE[id(basis)] = (basis, vec)


def reduces_to_zero(p, basis, ctx, order=None):
    """Whether ``p`` lies in the ideal of the Gröbner basis ``basis`` (for ``order``).

    >>> from trigfactor.groebner.ideal_ops import gb, working_context
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> G = gb([x - y, y**2 - 1], ctx)
    >>> reduces_to_zero(x**2 - 1, G, ctx), reduces_to_zero(x - 1, G, ctx)
    (True, False)
    """
    if p.is_zero():
        return True
    if not basis:
        return False
    if is_unit(basis):
        return True
    if order is None and ctx.ordering() == flint.Ordering.degrevlex and p.context() is ctx:
        vec = integer_basis(basis, ctx)
        return integer_multiple(p, vec[0].context() if len(vec) else None).reduction_primitive_part(vec).is_zero()
    return _gb_reduce(p, basis, order if order is not None else grevlex_of(ctx)).is_zero()


def contains_all(basis, polys, ctx, order=None):
    """Whether every polynomial of ``polys`` lies in the ideal of ``basis``.

    >>> from trigfactor.groebner.ideal_ops import gb, working_context
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> contains_all(gb([x, y], ctx), [x*y, x + y], ctx)
    True
    """
    return all(reduces_to_zero(p, basis, ctx, order) for p in polys)


def same_ideal(a, b):
    """Whether two reduced bases (same order, same context) are equal as ideals.

    >>> from trigfactor.groebner.ideal_ops import gb, working_context
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> same_ideal(gb([x + y, x - y], ctx), gb([x, y], ctx))
    True
    """
    if len(a) != len(b):
        return False
    if all(p == q for p, q in zip(a, b)):
        return True     # (reduced bases sorted alike: no printing needed)
    # Equal sets sort alike under a key that is one-to-one on them: the leading
    # monomials (FLINT's first terms) usually are, and cost less than printing.
    ka = {p.monomial(0): p for p in a}
    if len(ka) == len(a):
        kb = {}
        for q in b:
            m = q.monomial(0)
            p = ka.get(m)
            if p is None or m in kb or p != q:
                return False
            kb[m] = q
        return True
    return all(p == q for p, q in zip(sorted(a, key=str), sorted(b, key=str)))


def basis_key(basis):
    """A hashable key of a reduced basis: equal keys exactly when :func:`same_ideal` (same
    order, same context), for finding equal ideals among many by a set or a dict.

    >>> from trigfactor.groebner.ideal_ops import gb, working_context
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> basis_key(gb([x + y, x - y], ctx)) == basis_key(gb([y, x], ctx))
    True
    """
    return tuple(sorted(str(p) for p in basis))


def keep_minimal(items, ctx, primes=False):
    """The minimal ideals among ``items``, duplicates dropped: "keep the minimal primes".

    Parameters
    ----------
    items : iterable of tuple
        ``(basis, dim, ...)``: a reduced grevlex basis in ``ctx``, the dimension of its
        ideal, and anything else the caller carries along (a certificate...).
    ctx : flint.fmpq_mpoly_ctx
    primes : bool
        The ideals are prime: one containing another of equal dimension equals it, so
        only items of larger dimension are tested (the 258 components of the 5-chain:
        33,000 containment tests of curves against curves otherwise, 4 s).

    Returns
    -------
    list of tuple
        The items whose ideal contains no other's, by decreasing dimension (ties in input
        order); an ideal given twice is kept once (its first item).  An ideal of larger
        dimension cannot contain one of smaller dimension, so only those are tested.

    Examples
    --------
    >>> from trigfactor.groebner.ideal_ops import gb, working_context
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> X, XY = gb([x], ctx), gb([x, y], ctx)
    >>> keep_minimal([(XY, 0), (X, 1), (X, 1)], ctx)
    [([x], 1)]
    """
    uniq = {}
    for item in items:
        uniq.setdefault(basis_key(item[0]), item)
    keep = []
    for item in sorted(uniq.values(), key=lambda it: -it[1]):
        P, d = item[0], item[1]
        # a prime containing a prime of equal dimension equals it (dropped as a
        # duplicate above): for primes only larger dimensions need a containment test
        if not any((kept[1] > d if primes else kept[1] >= d)
                   and contains_all(P, kept[0], ctx) for kept in keep):
            keep.append(item)
    return keep


def small_power_in(q, G, ctx, powers=3, max_terms=2000):
    """Whether ``q**k`` reduces to zero modulo the Gröbner basis ``G`` for some ``k <= powers``
    (a cheap sufficient test for ``q`` in the radical: no Gröbner basis).

    A power of more than ``max_terms`` terms is not tried (``False``): cubes of products of
    intersection generators reached 72,000 terms and 13 s of reductions where the
    elimination they were to spare takes 0.3 s.

    >>> from trigfactor.groebner.ideal_ops import gb, working_context
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> small_power_in(x, gb([x**2, y], ctx), ctx), small_power_in(x, gb([x**4], ctx), ctx)
    (True, False)
    """
    if q.is_zero() or is_unit(G):
        return True
    if not G:
        return False
    if ctx.ordering() == flint.Ordering.degrevlex and q.context() is ctx:
        # In FLINT's integers, each power from the remainder of the one before:
        # a remainder is c * q**k modulo the ideal for an integer c != 0, so a zero
        # one proves membership whatever G is, and the products stay small.
        vec = integer_basis(G, ctx)
        z = integer_multiple(q, vec[0].context())
        power = z
        for k in range(powers):
            if k and len(power) > max_terms:
                return False
            power = power.reduction_primitive_part(vec)
            if power.is_zero():
                return True
            power = power * z
        return False
    power = q
    for k in range(powers):
        if k and len(power) > max_terms:
            return False
        if reduces_to_zero(power, G, ctx):
            return True
        power = power * q
    return False



class IntegerGrevlex:
    """Ideal membership and growing bases in FLINT's integer grevlex context.

    ``names`` are the generators, most significant first; polynomials of any rational
    context with these generators in this order are taken as integer multiples
    (:meth:`integral`).  A zero test modulo a grevlex Gröbner basis is then
    ``reduction_primitive_part`` (zero exactly when the polynomial is in the ideal), and
    :meth:`extend` completes a reduced basis by one more polynomial with FLINT's
    Buchberger, within ``limits`` (else ``None``, and the caller computes it otherwise).

    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> work = IntegerGrevlex(("x", "y"))
    >>> basis = work.extend([work.integral(x**2 + y**2 - 1)], work.integral(x/2 - y))
    >>> [str(g) for g in basis], work.contains(basis, work.integral(5*y**2 - 1))
    (['x - 2*y', '5*y^2 - 1'], True)
    """

    def __init__(self, names):
        self.ctx = integer_context(names)

    def integral(self, p):
        """An integer multiple of the rational polynomial ``p``, in :attr:`ctx`."""
        if p.is_zero():
            return self.ctx.from_dict({})
        return integer_multiple(p, self.ctx)

    def contains(self, basis, w):
        """True when ``w`` is in the ideal of the grevlex Gröbner basis ``basis``."""
        if w.is_zero():
            return True
        if not basis:
            return False
        return w.reduction_primitive_part(flint.fmpz_mpoly_vec(basis, self.ctx)).is_zero()

    def extend(self, basis, w, limits=None, *, reduced=True):
        """A grevlex Gröbner basis of ``basis + [w]`` (``basis`` one), or ``None`` past ``limits``.

        FLINT's naive Buchberger (``limits`` default
        :data:`trigfactor.groebner.buchberger.NAIVE_LIMITS`): its pair loop runs in C, faster
        here than a Buchberger with criteria written in Python that reduces only the
        new pairs.  The result is the reduced basis, or with ``reduced=False`` a minimal
        one (:meth:`minimal`): the same ideal, so the same membership answers, and the
        same leading monomials, without FLINT's autoreduction, which takes most of the
        time of a small completion (the trig generators of the 8-link's curves: 5.5 ms
        -> 2.5 ms each).

        >>> import flint
        >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
        >>> x, y = ctx.gens()
        >>> work = IntegerGrevlex(("x", "y"))
        >>> circle = work.integral(x**2 + y**2 - 1)
        >>> basis = work.extend([circle], work.integral(x - 2*y), reduced=False)
        >>> sorted(work.leading_monomials(basis)) == sorted(work.leading_monomials(
        ...     work.extend([circle], work.integral(x - 2*y))))
        True
        """
        vec = flint.fmpz_mpoly_vec(list(basis) + [w], self.ctx)
        out, done = vec.buchberger_naive(limits=limits or NAIVE_LIMITS)
        if not done:
            return None
        if not reduced:
            return self.minimal(out)
        return list(out.autoreduction(groebner=True))

    @staticmethod
    def minimal(basis):
        """The elements of a Gröbner basis whose leading monomials generate its leading ideal.

        One element per minimal leading monomial (the first of equal ones): a minimal
        Gröbner basis of the same ideal.  Taken by increasing total degree of the
        leading monomial, so every proper divisor of a leading monomial is met first
        (and is kept, or has a kept divisor of its own).
        """
        basis = list(basis)
        lms = [tuple(int(e) for e in w.monomial(0)) for w in basis]
        order = sorted(range(len(lms)), key=lambda i: sum(lms[i]))
        kept, heads = [], []
        for i in order:
            m = lms[i]
            if any(all(a <= b for a, b in zip(h, m)) for h in heads):
                continue
            heads.append(m)
            kept.append(basis[i])
        return kept

    @staticmethod
    def leading_monomials(basis):
        """The set of leading exponent vectors (grevlex) of integer polynomials.

        For a reduced or a minimal Gröbner basis: the minimal generators of its leading
        ideal, so two such bases of ideals ``J`` in ``I`` give equal sets exactly when
        ``J = I``.
        """
        return {tuple(int(e) for e in w.monomial(0)) for w in basis}


class BasisMembership:
    """A repeated membership test on one ideal: its basis converted to FLINT's integers once.

    Parameters
    ----------
    basis : sequence of flint.fmpq_mpoly
        A grevlex Gröbner basis (reduced or not) for the generators ``names`` in this
        order.
    names : sequence of str
        The generators, most significant first; the polynomials tested are of a context
        with these generators in this order (any FLINT ordering).

    Notes
    -----
    Calling the object with a polynomial ``p`` tests ``p`` in the ideal: an integer
    multiple of ``p`` (:func:`~trigfactor.groebner.reduction.integer_multiple`, memoised
    by identity) reduced by ``reduction_primitive_part``, one call into FLINT, zero
    exactly when ``p`` lies in the ideal.

    Examples
    --------
    >>> import flint
    >>> from trigfactor.groebner.bases import groebner
    >>> ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    >>> x, y = ctx.gens()
    >>> member = BasisMembership(groebner([x - y, y**2 - 1], "grevlex"), ("x", "y"))
    >>> member(x**2 - 1), member(x - 1), member(ctx.from_dict({}))
    (True, False, True)
    """

    __slots__ = ("_ctx", "_unit", "_vec")

    def __init__(self, basis, names):
        self._ctx = integer_context(names)
        ints = [integer_multiple(g, self._ctx) for g in basis if not g.is_zero()]
        self._unit = any(w.is_constant() for w in ints)
        self._vec = flint.fmpz_mpoly_vec(ints, self._ctx) if ints else None

    def __call__(self, p):
        """True when the polynomial ``p`` lies in the ideal."""
        if p.is_zero() or self._unit:
            return True
        if self._vec is None:
            return False
        return integer_multiple(p, self._ctx).reduction_primitive_part(self._vec).is_zero()
