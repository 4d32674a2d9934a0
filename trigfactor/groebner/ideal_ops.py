"""Operations on polynomial ideals over Q: the one toolkit of the engine.

An ideal is given by generators, python-flint ``fmpq_mpoly`` of one context ``ctx``
(passed explicitly, so that an empty list is still an ideal of a known ring); an
operation that needs a Gröbner basis it is not given computes the reduced grevlex
basis with :func:`gb`, and one whose argument is named ``basis`` takes that known
basis as it is (no second Gröbner basis of a Gröbner basis).  Results that are ideals
are reduced grevlex bases in ``ctx`` (grevlex on its generators in context order,
sorted by leading monomial ascending), so two equal ideals give equal lists.

Contents, by module (all re-exported here):

- :mod:`~trigfactor.groebner.contexts`: working contexts, orders, deadlines
  (:func:`working_context`, :func:`to_context`, :func:`fresh_name`,
  :func:`grevlex_of`, :func:`block_order`, :func:`check_deadline`, :func:`is_unit`);
- this module: :func:`gb` and the constructions with one auxiliary variable
  (:func:`saturate`, :func:`quotient`, :func:`intersect`, :func:`eliminate`,
  :func:`radical_contains`);
- :mod:`~trigfactor.groebner.membership`: zero tests against a known basis
  (:func:`reduces_to_zero`, :func:`contains_all`, :func:`same_ideal`,
  :func:`small_power_in`, :func:`keep_minimal`, :class:`IntegerGrevlex`,
  :class:`BasisMembership`,
  :func:`integer_basis`);
- :mod:`~trigfactor.groebner.dimension`: :func:`dimension_of`,
  :func:`independent_set`, :func:`maximal_independent_set`,
  :func:`vector_space_dimension`, :func:`leading_exponents`.

Every function that computes a basis takes ``deadline=`` (a :func:`time.monotonic`
value) and raises :class:`~trigfactor.errors.TimeoutExceeded` past it.

Examples
--------
>>> ctx = working_context(["x", "y"])
>>> x, y = ctx.gens()
>>> I = gb([x**2 + y**2 - 1, x - y], ctx)
>>> contains_all(I, [2*y**2 - 1], ctx), dimension_of(I, ctx), vector_space_dimension(I, ctx)
(True, 0, 2)
>>> eliminate([x**2 + y**2 - 1, x - y], ["x"], ctx)
[y^2 - 1/2]
"""

import threading

import flint

from trigfactor.errors import IdealError, VerificationError, timeout_step
from trigfactor.groebner.bases import _groebner_pair, groebner
from trigfactor.groebner.contexts import (block_order, check_deadline, fresh_name, grevlex_of,
                                          is_unit, to_context, working_context)
from trigfactor.groebner.flintctx import names_of
from trigfactor.groebner.dimension import (dimension_of, independent_set, leading_exponents,
                                           maximal_independent_set, vector_space_dimension)
from trigfactor.groebner.membership import (BasisMembership, IntegerGrevlex, _remember_integer_basis,
                                            contains_all, integer_basis, keep_minimal,
                                            reduces_to_zero, same_ideal, basis_key,
                                            small_power_in)

__all__ = [
    "working_context", "to_context", "fresh_name", "grevlex_of", "block_order",
    "check_deadline", "is_unit",
    "gb", "saturate", "quotient", "intersect", "eliminate", "radical_contains",
    "integer_basis", "reduces_to_zero", "contains_all", "same_ideal", "basis_key",
    "small_power_in",
    "keep_minimal", "IntegerGrevlex", "BasisMembership",
    "leading_exponents", "independent_set", "dimension_of", "maximal_independent_set",
    "vector_space_dimension",
]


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
        key = ("gb", names_of(ctx), order) + tuple(id(p) for p in polys)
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
    with _REDUCED_LOCK:
        if len(_REDUCED) >= 2048:
            _REDUCED.clear()
        _REDUCED[(ctx,) + tuple(id(p) for p in basis)] = tuple(basis)
    return basis


#: Reduced grevlex bases :func:`gb` returned, by the identities of their elements (the
#: entry keeps them alive, so an identity is not reused while it is there; a hit is
#: taken only when the stored objects *are* the inputs).  Shared by threads: lookups
#: are single dict reads, and the lock makes "clear when full, then insert" one step.
_REDUCED = {}
_REDUCED_LOCK = threading.Lock()


def _extended(ctx, extra, first=True):
    names = list(ctx.names())
    new = []
    for base in extra:
        n = fresh_name(base, names + new)
        new.append(n)
    big = working_context(new + names if first else names + new)
    return big, new


@timeout_step("saturate")
def saturate(polys, h, ctx, deadline=None):
    """Reduced grevlex basis of ``I : h**oo`` (``I`` generated by ``polys``).

    For ``h`` of degree one, Bayer's homogenisation trick (:func:`_saturate_linear`: one
    homogeneous grevlex basis in the same number of variables); otherwise
    ``I : h^oo = (I + <1 - y h>) ∩ Q[x]`` with an elimination order for ``y``.  The zero
    polynomial saturates to the unit ideal.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> saturate([x*y, x**2], x, ctx)
    [1]
    >>> saturate([x*y - y, y**2], x - 1, ctx)
    [y]
    """
    if h.is_zero():
        return [ctx.constant(1)]
    if h.is_constant():
        return gb(polys, ctx, deadline=deadline)
    if h.total_degree() == 1:
        return _saturate_linear(polys, h, ctx, deadline)
    big, (y,) = _extended(ctx, ["_y"])
    yv = big.gen(0)
    lifted = [to_context(p, big) for p in polys] + [1 - yv * to_context(h, big)]
    order = block_order([[y], list(ctx.names())])
    G = groebner(lifted, order, deadline=deadline)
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
    # the power of v dividing each element: the monomial gcd of its terms (one C call)
    powers = [p.term_content().degrees()[vi] for p in H]
    if not any(powers):
        return G                                   # J : v^oo = J, so I : h^oo = I
    # divide out v, dehomogenise and undo the change of coordinates
    out = []
    back = [gens[names.index(n)] if n != w else ctx.constant(1) for n in hnames]
    back[vi] = h
    v = hctx.gen(vi)
    for p, k in zip(H, powers):
        q = p // v**k if k else p                  # exact: v**k divides every term
        out.append(q.compose(*back, ctx=ctx))
    return gb(out, ctx, deadline=deadline)


@timeout_step("intersect")
def intersect(a, b, ctx, deadline=None):
    """Reduced grevlex basis of the intersection of the ideals generated by ``a`` and ``b``.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> intersect([x], [y], ctx)
    [x*y]
    """
    a = [p for p in a if not p.is_zero()]
    b = [p for p in b if not p.is_zero()]
    if not a or not b:
        return []
    big, (t,) = _extended(ctx, ["_t"])
    tv = big.gen(0)
    polys = [tv * to_context(p, big) for p in a] + [(1 - tv) * to_context(p, big) for p in b]
    order = block_order([[t], list(ctx.names())])
    # the homogenised generators completed directly when FLINT cannot give their grevlex
    # basis at once (see bases._groebner_work): on the triangular 8-link's larger
    # intersections 93 -> 65 ms, 320 -> 140 ms, 1350 -> 880 ms (one, 630 -> 800 ms)
    check_deadline(deadline, "Gröbner basis computation")
    G = _groebner_pair(polys, order, big, deadline, direct=True)[0]
    return [to_context(g, ctx) for g in G if g.degrees()[0] == 0]


@timeout_step("quotient")
def quotient(polys, h, ctx, deadline=None):
    """Reduced grevlex basis of ``I : h`` for one polynomial ``h`` (``I`` generated by
    ``polys``); the unit ideal for ``h = 0``.

    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> quotient([x**2, x*y], x, ctx)
    [y, x]
    """
    if h.is_zero():
        return [ctx.constant(1)]
    if h.is_constant():
        return gb(polys, ctx, deadline=deadline)
    inter = intersect(polys, [h], ctx, deadline=deadline)
    out = []
    for g in inter:
        q, r = divmod(g, h)
        if not r.is_zero():   # a real check (an assert would vanish under python -O)
            raise VerificationError("ideal quotient: an element of I ∩ (h) is not divisible by h")
        out.append(q)
    return gb(out, ctx, deadline=deadline)


@timeout_step("eliminate")
def eliminate(polys, names, ctx, deadline=None):
    """Reduced grevlex basis of the elimination ideal ``I ∩ Q[other generators]``.

    Parameters
    ----------
    polys : sequence of flint.fmpq_mpoly
        Generators of ``I``, in ``ctx``.
    names : sequence of str
        The generators of ``ctx`` to eliminate.
    ctx : flint.fmpq_mpoly_ctx

    Returns
    -------
    list of flint.fmpq_mpoly
        In ``ctx``, reduced for grevlex on the remaining generators (context order),
        sorted by leading monomial ascending; ``[1]`` if ``I`` is the unit ideal, ``[]``
        if the elimination ideal is zero.

    Raises
    ------
    IdealError
        A name that is not a generator of the context.

    Examples
    --------
    >>> ctx = working_context(["t", "x", "y"]); t, x, y = ctx.gens()
    >>> eliminate([x - t**2, y - t**3], ["t"], ctx)
    [x^3 - y^2]
    """
    names = [str(n) for n in names]
    unknown = [n for n in names if n not in ctx.names()]
    if unknown:
        raise IdealError(f"cannot eliminate {unknown!r}: not generators of {ctx.names()!r}",
                         unknown)
    drop = set(names)
    rest = [n for n in ctx.names() if n not in drop]
    elim = [n for n in ctx.names() if n in drop]
    if not elim:
        return gb(polys, ctx, deadline=deadline)
    if not rest:
        basis = gb(polys, ctx, deadline=deadline)
        return basis if is_unit(basis) else []
    polys = [p for p in polys if not p.is_zero()]
    if not polys:
        return []
    basis = groebner(polys, block_order([elim, rest]), deadline=deadline)
    idx = [i for i, n in enumerate(ctx.names()) if n in drop]
    return [g for g in basis if not any(g.degrees()[i] for i in idx)]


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
    yv = big.gen(0)
    lifted = [to_context(p, big) for p in basis] + [1 - yv * to_context(f, big)]
    return is_unit(gb(lifted, big, deadline=deadline))
