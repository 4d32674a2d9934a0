"""Working contexts, orders on them and deadlines: the vocabulary of the ideal operations.

The ideal operations (:mod:`trigfactor.groebner.ideal_ops`) work in *working
contexts*: ``fmpq_mpoly`` contexts whose FLINT ordering is ``degrevlex`` on the
working generator order, so that the first term FLINT stores is the grevlex leading
term and a grevlex basis needs no realisation of the order.  Polynomials move between
contexts by generator name (:func:`to_context`).
"""

import time
from functools import lru_cache

import flint

from trigfactor.errors import TimeoutExceeded
from trigfactor.groebner.flintctx import names_of, plain_names, rational_context, remember
from trigfactor.groebner.orders import MonomialOrder

__all__ = ["check_deadline", "working_context", "to_context", "fresh_name", "block_order",
           "grevlex_of", "is_unit"]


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
    return rational_context(names, "degrevlex")


#: Polynomials up to this many terms go between contexts through FLINT's printer and
#: parser: python-flint's ``project_to_context`` first infers the generator mapping in
#: Python (about 7 us), which the parser's C beats on short polynomials (4 terms in 9
#: variables: 8 against 11 us); from about 10 terms on, the projection is the faster.
_SHORT = 6


def to_context(p, ctx):
    """``p`` rewritten in ``ctx``, generators matched by name (absent ones must not occur).

    The answer is remembered by the identity of ``p`` (and ``ctx``): the decomposition
    moves the same polynomials into the same few contexts again and again (on the
    3-chain, half of its 1600 moves repeat one made before).

    >>> a = working_context(["x", "y"]); b = working_context(["z", "y", "x"])
    >>> x, y = a.gens()
    >>> to_context(x**2 + y, b)
    x^2 + y
    >>> to_context((x + y)**9, b) == (b.gens()[2] + b.gens()[1])**9
    True
    """
    pctx = p.context()
    if pctx is ctx:
        return p
    key = (id(p), ctx)
    hit = _MOVED.get(key)
    if hit is not None and hit[0] is p:
        return hit[1]
    q = None
    if (len(p) <= _SHORT and type(p) is flint.fmpq_mpoly and type(ctx) is flint.fmpq_mpoly_ctx
            and plain_names(pctx) and plain_names(ctx)):
        try:
            q = flint.fmpq_mpoly(p.str(), ctx)
        except ValueError:
            pass    # a generator that ctx lacks: the projection's own answer
    if q is None:
        q = p.project_to_context(ctx)
    remember(_MOVED, key, (p, q))     # (the entry keeps p alive: its id is not reused meanwhile)
    return q


#: (id(p), ctx) -> (p, p moved to ctx); a hit is taken only when the stored p *is* p.
#: Single dict operations, so concurrent threads can at worst lose an entry.
_MOVED: dict = {}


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


_GREVLEX: dict = {}   # context -> its grevlex order (lru_cache hashes the names tuple)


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
    """The grevlex :class:`~trigfactor.groebner.orders.MonomialOrder` on ``ctx``'s generator order.

    >>> grevlex_of(working_context(["a", "b"]))
    MonomialOrder.grevlex(['a', 'b'])
    """
    got = _GREVLEX.get(ctx)
    return got if got is not None else remember(_GREVLEX, ctx, _grevlex(names_of(ctx)), 1024)


def is_unit(basis):
    """Whether a reduced basis is that of the unit ideal.

    >>> ctx = working_context(["x"]); x, = ctx.gens()
    >>> is_unit([ctx.constant(1)]), is_unit([x])
    (True, False)
    """
    return len(basis) == 1 and basis[0].is_constant() and not basis[0].is_zero()
