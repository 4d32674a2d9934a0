"""Small ideal operations used by the decomposition engine.

Everything here is a thin layer over :func:`trigfactor.groebner.bases.groebner`: no
Gröbner engine of its own.  The decomposition works in *working contexts*:
``fmpq_mpoly`` contexts whose FLINT ordering is ``degrevlex`` on the working
generator order, so that the first term FLINT stores is the grevlex leading
term and a grevlex basis needs no realisation of the order.

Functions
---------
working_context, to_context
    Contexts and conversions by generator name.
gb, grevlex_of, is_unit, reduces_to_zero, contains_all
    Gröbner bases in the working order and membership.
saturate, quotient, intersect, radical_contains
    The classical constructions with one auxiliary variable.
independent_set, dimension_of
    Krull dimension and a maximal independent set from leading monomials.

These helpers are internal to :mod:`trigfactor.decompose.dispatch` (they assume their
inputs are already in one working context) but documented and tested like the
rest.
"""

import threading
import time
from functools import lru_cache

import flint

from trigfactor.errors import TimeoutExceeded, VerificationError, timeout_step
from trigfactor.groebner.bases import (MonomialOrder, _groebner_pair, groebner, integer_multiple,
                                  leading_monomial)
from trigfactor.groebner.bases import reduce as _gb_reduce

__all__ = [
    "working_context", "to_context", "fresh_name", "grevlex_of", "gb", "is_unit",
    "reduces_to_zero", "contains_all", "saturate", "quotient", "intersect",
    "radical_contains", "independent_set", "dimension_of", "check_deadline",
    "leading_exponents", "same_ideal", "block_order", "integer_basis",
]


def check_deadline(deadline, what="decomposition"):
    """Raise :class:`~trigfactor.errors.TimeoutExceeded` once ``deadline`` has passed.

    >>> check_deadline(None)
    >>> check_deadline(time.monotonic() + 60)
    """
    if deadline is not None and time.monotonic() > deadline:
        raise TimeoutExceeded(f"{what} ran past its deadline")


def working_context(names):
    """The interned ``degrevlex`` ``fmpq_mpoly`` context on ``names``.

    >>> working_context(["x", "y"]).ordering()
    <Ordering.degrevlex: 'degrevlex'>
    """
    return flint.fmpq_mpoly_ctx.get(tuple(names), "degrevlex")


def to_context(p, ctx):
    """``p`` rewritten in ``ctx``, generators matched by name (absent ones must not occur).

    >>> a = working_context(["x", "y"]); b = working_context(["z", "y", "x"])
    >>> x, y = a.gens()
    >>> to_context(x**2 + y, b)
    x^2 + y
    """
    if p.context() is ctx:
        return p
    return p.project_to_context(ctx)


def fresh_name(base, taken):
    """A name starting with ``base`` that is not in ``taken``.

    >>> fresh_name("z", ["z", "_z"])
    '__z'
    """
    name = base
    taken = set(taken)
    while name in taken:
        name = "_" + name
    return name


@lru_cache(maxsize=256)
def _grevlex(names):
    return MonomialOrder.grevlex(list(names))


@lru_cache(maxsize=1024)
def _block(blocks):
    return MonomialOrder.block([list(b) for b in blocks])


def block_order(blocks):
    """The (cached) block order of name blocks, grevlex inside every block.

    >>> block_order([["x"], ["y", "z"]]) is block_order((("x",), ("y", "z")))
    True
    """
    return _block(tuple(tuple(b) for b in blocks))


def grevlex_of(ctx):
    """The grevlex :class:`~trigfactor.groebner.bases.MonomialOrder` on ``ctx``'s generator order.

    >>> grevlex_of(working_context(["a", "b"]))
    MonomialOrder.grevlex(['a', 'b'])
    """
    return _grevlex(tuple(ctx.names()))


def gb(polys, ctx, order=None, deadline=None, memo=None):
    """Reduced Gröbner basis of ``polys`` (in ``ctx``), grevlex unless ``order`` is given.

    ``memo``, a dict, remembers the answer by the identity of the polynomials (the
    entry keeps them alive) and the order: one verification asks for the same block
    basis of a curve for its degree and for its primality certificate.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> gb([x**2 - y, x*y - 1], ctx)
    [y^2 - x, x*y - 1, x^2 - y]
    """
    if memo is not None:
        polys = list(polys)
        key = ("gb", tuple(ctx.names()), order) + tuple(id(p) for p in polys)
        hit = memo.get(key)
        if hit is None or any(a is not b for a, b in zip(hit[0], polys)):
            hit = memo[key] = (polys, gb(polys, ctx, order, deadline))
        return list(hit[1])
    check_deadline(deadline)
    polys = [p for p in polys if not p.is_zero()]
    if not polys:
        return []
    if ctx.nvars() == 1:
        # univariate: the monic gcd.  (Also works around groebner() recursing
        # forever on one-variable contexts, where grevlex is canonically lex.)
        g = polys[0]
        for p in polys[1:]:
            g = g.gcd(p)
        return [g / g.leading_coefficient()]
    if order is not None:
        return groebner(polys, order, deadline=deadline)
    key = (ctx,) + tuple(id(p) for p in polys)
    hit = _REDUCED.get(key)
    if hit is not None and all(a is b for a, b in zip(hit, polys)):
        # the input is an earlier answer, element for element: it is its own basis
        # (callers hand reduced bases back, to saturations and certificates)
        return list(hit)
    basis, integer = _groebner_pair(polys, grevlex_of(ctx), ctx, deadline)
    if integer is not None and integer[0].context().ordering() == flint.Ordering.degrevlex:
        # the integer basis FLINT reduces by in reduces_to_zero, for free
        _remember_integer_basis(basis, flint.fmpz_mpoly_vec(integer, integer[0].context()))
    with _CACHE_LOCK:
        if len(_REDUCED) >= 2048:
            _REDUCED.clear()
        _REDUCED[(ctx,) + tuple(id(p) for p in basis)] = tuple(basis)
    return basis


#: Reduced grevlex bases :func:`gb` returned, by the identities of their elements (the
#: entry keeps them alive, so an identity is not reused while it is there; a hit is
#: taken only when the stored objects *are* the inputs).  Shared by threads: lookups
#: are single dict reads, and ``_CACHE_LOCK`` makes "clear when full, then insert" one step.
_REDUCED = {}
_CACHE_LOCK = threading.Lock()


def is_unit(basis):
    """Whether a reduced basis is that of the unit ideal.

    >>> ctx = working_context(["x"]); x, = ctx.gens()
    >>> is_unit(gb([x, x - 1], ctx)), is_unit(gb([x], ctx))
    (True, False)
    """
    return len(basis) == 1 and basis[0].is_constant() and not basis[0].is_zero()


_ZCACHE = {}


def integer_basis(basis, ctx):
    """FLINT integer vector of a grevlex basis in the working context (cached by identity).

    FLINT reduces by integer polynomials only (``reduction_primitive_part``, one C call):
    membership tests modulo ``basis`` run there.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> [str(w) for w in integer_basis(gb([x - y/2, y**2 - 1], ctx), ctx)]
    ['2*x - y', 'y^2 - 1']
    """
    hit = _ZCACHE.get(id(basis))
    if hit is not None and hit[0] is basis:
        return hit[1]
    zctx = flint.fmpz_mpoly_ctx.get(tuple(ctx.names()), "degrevlex")
    vec = flint.fmpz_mpoly_vec([integer_multiple(g, zctx) for g in basis], zctx)
    _remember_integer_basis(basis, vec)
    return vec


def _remember_integer_basis(basis, vec):
    with _CACHE_LOCK:
        if len(_ZCACHE) > 512:
            _ZCACHE.clear()
        _ZCACHE[id(basis)] = (basis, vec)


def reduces_to_zero(p, basis, ctx, order=None):
    """Whether ``p`` lies in the ideal of the Gröbner basis ``basis`` (for ``order``).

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

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> contains_all(gb([x, y], ctx), [x*y, x + y], ctx)
    True
    """
    return all(reduces_to_zero(p, basis, ctx, order) for p in polys)


def same_ideal(a, b):
    """Whether two reduced bases (same order, same context) are equal as ideals.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> same_ideal(gb([x + y, x - y], ctx), gb([x, y], ctx))
    True
    """
    return len(a) == len(b) and all(p == q for p, q in zip(sorted(a, key=str), sorted(b, key=str)))


def leading_exponents(basis, ctx, order=None):
    """Exponent tuples (context order) of the leading monomials of ``basis``.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> leading_exponents([x + y**2, y], ctx)
    [(0, 2), (0, 1)]
    """
    if order is None and ctx.ordering() == flint.Ordering.degrevlex:
        return [p.monoms()[0] for p in basis if not p.is_zero()]
    order = order if order is not None else grevlex_of(ctx)
    return [leading_monomial(p, order) for p in basis if not p.is_zero()]


def independent_set(lead_exps, nvars, among=None):
    """A largest set of variable indices containing the support of no leading monomial.

    Its size is the Krull dimension of ``Q[x]/I`` when ``lead_exps`` are the leading
    monomials of a Gröbner basis of ``I``.  Variables of ``among`` (default: all)
    are tried, latest first, so the set prefers the least significant variables.

    >>> independent_set([(2, 0, 0), (0, 1, 1)], 3)
    (2,)
    >>> independent_set([(1, 0), (0, 1)], 2)
    ()
    """
    supports = [frozenset(i for i, e in enumerate(m) if e) for m in lead_exps]
    if any(not s for s in supports):
        return None                       # unit ideal
    cand = list(range(nvars)) if among is None else list(among)
    cand.reverse()
    best = ()

    def ok(chosen):
        return all(not s <= chosen for s in supports)

    def dfs(start, chosen):
        nonlocal best
        if len(chosen) > len(best):
            best = tuple(sorted(chosen))
        if len(chosen) + (len(cand) - start) <= len(best):
            return
        for pos in range(start, len(cand)):
            nxt = chosen | {cand[pos]}
            if ok(nxt):
                dfs(pos + 1, nxt)

    dfs(0, frozenset())
    return best


def dimension_of(basis, ctx):
    """Krull dimension of ``Q[x]/I`` from a grevlex basis; ``-1`` for the unit ideal.

    >>> ctx = working_context(["x", "y", "z"]); x, y, z = ctx.gens()
    >>> dimension_of(gb([x*y, x*z], ctx), ctx)
    2
    """
    if not basis:
        return ctx.nvars()
    if is_unit(basis):
        return -1
    return len(independent_set(leading_exponents(basis, ctx), ctx.nvars()))


def _extended(ctx, extra, first=True):
    names = list(ctx.names())
    new = []
    for base in extra:
        n = fresh_name(base, names + new)
        new.append(n)
    big = working_context(new + names if first else names + new)
    return big, new


@timeout_step("saturate")
def saturate(basis, h, ctx, deadline=None):
    """Reduced grevlex basis of ``I : h**oo`` (``I`` given by generators ``basis``).

    Uses ``I : h^oo = (I + <1 - y h>) ∩ Q[x]`` with an elimination order for ``y``.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> saturate([x*y, x**2], x, ctx)
    [1]
    >>> saturate([x*y - y, y**2], x - 1, ctx)
    [y]
    """
    if h.is_constant():
        return gb(basis, ctx, deadline=deadline)
    if h.total_degree() == 1:
        return _saturate_linear(basis, h, ctx, deadline)
    big, (y,) = _extended(ctx, ["_y"])
    yv = big.gens()[0]
    polys = [to_context(p, big) for p in basis] + [1 - yv * to_context(h, big)]
    order = block_order([[y], list(ctx.names())])
    G = groebner(polys, order, deadline=deadline)
    # the y-free part of a reduced block basis is the reduced grevlex basis of the
    # elimination ideal
    return [to_context(g, ctx) for g in G if g.degrees()[0] == 0]


def _saturate_linear(basis, h, ctx, deadline=None):
    """``I : h^oo`` for a polynomial ``h`` of degree one, by Bayer's trick.

    A linear change of coordinates makes ``h`` a variable ``v``; it keeps degrees, so the
    image of a grevlex basis still has the standard representations that make its
    homogenisation (by ``w``) generate the homogenised ideal ``J``.  For homogeneous ``J``
    and grevlex with ``v`` last, ``J : v^oo`` is generated by the basis elements divided
    by their largest power of ``v``; setting ``w = 1`` and going back gives ``I : h^oo``.
    One homogeneous grevlex basis replaces an elimination order with one more variable
    (on 50-element bases of curves in five variables: 4 s for ``L - 50`` that way).

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> _saturate_linear(gb([x*y - y, y**2], ctx), x - 1, ctx)
    [y]
    >>> _saturate_linear(gb([(x + y - 1)*x, (x + y - 1)*y], ctx), x + y - 1, ctx)
    [y, x]
    """
    G = gb(basis, ctx, deadline=deadline)
    if not G or is_unit(G):
        return G
    names = list(ctx.names())
    lin = {e.index(1): c for e, c in zip(h.monoms(), h.coeffs()) if sum(e) == 1}
    i = max(lin)                                   # the least significant variable of h
    gens = ctx.gens()
    # x_i = (v - (h - c x_i)) / c, with v in x_i's slot
    rest = h - lin[i] * gens[i]
    sub = list(gens)
    sub[i] = (gens[i] - rest) / lin[i]
    moved = [g.compose(*sub, ctx=ctx) for g in G]
    w = fresh_name("_w", names)
    hnames = [n for k, n in enumerate(names) if k != i] + [w, names[i]]
    hctx = working_context(hnames)
    wi, vi = len(hnames) - 2, len(hnames) - 1
    homog = []
    for g in (to_context(g, hctx) for g in moved):
        d = g.total_degree()
        homog.append(hctx.from_dict({e[:wi] + (d - sum(e),) + e[wi + 1:]: c
                                     for e, c in zip(g.monoms(), g.coeffs())}))
    H = gb(homog, hctx, deadline=deadline)        # hctx is grevlex with v last
    if not any(p.degrees()[vi] and all(e[vi] for e in p.monoms()) for p in H):
        return G                                   # J : v^oo = J, so I : h^oo = I
    # divide out v, dehomogenise and undo the change of coordinates
    out = []
    back = [ctx.gens()[names.index(n)] if n != w else ctx.constant(1) for n in hnames]
    back[vi] = h
    for p in H:
        k = min(e[vi] for e in p.monoms())
        q = hctx.from_dict({tuple(c - (k if j == vi else 0) for j, c in enumerate(e)): a
                            for e, a in zip(p.monoms(), p.coeffs())})
        out.append(q.compose(*back, ctx=ctx))
    return gb(out, ctx, deadline=deadline)


@timeout_step("intersect")
def intersect(a, b, ctx, deadline=None):
    """Reduced grevlex basis of the intersection of the ideals generated by ``a`` and ``b``.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> intersect([x], [y], ctx)
    [x*y]
    """
    if not a or not b:
        return []
    big, (t,) = _extended(ctx, ["_t"])
    tv = big.gens()[0]
    polys = [tv * to_context(p, big) for p in a] + [(1 - tv) * to_context(p, big) for p in b]
    order = block_order([[t], list(ctx.names())])
    G = groebner(polys, order, deadline=deadline)
    return [to_context(g, ctx) for g in G if g.degrees()[0] == 0]


@timeout_step("quotient")
def quotient(basis, h, ctx, deadline=None):
    """Reduced grevlex basis of ``I : h`` for one polynomial ``h``.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> quotient([x**2, x*y], x, ctx)
    [y, x]
    """
    if h.is_constant():
        return gb(basis, ctx, deadline=deadline)
    inter = intersect(basis, [h], ctx, deadline=deadline)
    out = []
    for g in inter:
        q, r = divmod(g, h)
        if not r.is_zero():   # a real check (an assert would vanish under python -O)
            raise VerificationError("ideal quotient: an element of I ∩ (h) is not divisible by h")
        out.append(q)
    return gb(out, ctx, deadline=deadline)


def small_power_in(q, G, ctx, powers=3, max_terms=2000):
    """Whether ``q**k`` reduces to zero modulo the Gröbner basis ``G`` for some ``k <= powers``
    (a cheap sufficient test for ``q`` in the radical: no Gröbner basis).

    A power of more than ``max_terms`` terms is not tried (``False``): cubes of products of
    intersection generators reached 72,000 terms and 13 s of reductions where the
    elimination they were to spare takes 0.3 s.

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


@timeout_step("radical_contains")
def radical_contains(basis, f, ctx, deadline=None):
    """Whether ``f`` lies in the radical of the ideal generated by ``basis``.

    A small power of ``f`` reducing to zero (:func:`small_power_in`; a zero remainder
    proves membership whatever ``basis`` is, a Gröbner basis makes it likely) answers
    first; otherwise Rabinowitsch's test decides (one basis with one more variable).

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> radical_contains([x**2, y], x, ctx), radical_contains([x**2], y, ctx)
    (True, False)
    """
    if f.is_zero() or small_power_in(f, basis, ctx):
        return True
    big, (y,) = _extended(ctx, ["_r"])
    yv = big.gens()[0]
    polys = [to_context(p, big) for p in basis] + [1 - yv * to_context(f, big)]
    return is_unit(gb(polys, big, deadline=deadline))
