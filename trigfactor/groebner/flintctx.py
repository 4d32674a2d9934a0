"""FLINT contexts looked up once, and the cheap conversions between twin contexts.

python-flint builds the tuple of generator names anew on every ``ctx.names()`` call and
looks contexts up by name and ordering in ``fmpz_mpoly_ctx.get``; each costs 1-4 us, a
conversion ``fmpq_mpoly(w)`` of an integer polynomial about 5 us of which the lookup of
its rational context is most.  The engine makes these calls by the thousand in a
small decomposition (the paper's Eq. (1) converts about 500 integer polynomials back to
Q), on a few dozen contexts: here each answer is computed once per context.

Contexts from ``get`` are interned by python-flint and live as long as the process; the
caches below hold at most a few thousand entries and are cleared when full.  Every
entry is a pure function of its key, so concurrent threads can only recompute one.
"""

import re

import flint

from trigfactor.errors import IdealError

__all__ = ["names_of", "integer_context", "rational_context", "rational_twin", "plain_names",
           "remember"]

_LIMIT = 4096

_NAMES: dict = {}
_INTEGER: dict = {}
_RATIONAL: dict = {}
_TWINS: dict = {}
_PLAIN: dict = {}


def remember(cache, key, value, limit=_LIMIT):
    """``cache[key] = value``, the dict emptied first when it holds ``limit`` entries (the
    engine's caches are bounded so, not by recency); returns ``value``.

    >>> c = {}
    >>> remember(c, "a", 1, limit=1), remember(c, "b", 2, limit=1), c
    (1, 2, {'b': 2})
    """
    if len(cache) >= limit:
        cache.clear()
    cache[key] = value
    return value


def names_of(ctx):
    """The generator names of the FLINT context ``ctx``, a tuple.

    >>> names_of(flint.fmpq_mpoly_ctx.get(("x", "y"), "lex"))
    ('x', 'y')
    """
    got = _NAMES.get(ctx)
    return got if got is not None else remember(_NAMES, ctx, tuple(ctx.names()))


def integer_context(names, ordering="degrevlex"):
    """``flint.fmpz_mpoly_ctx.get(tuple(names), ordering)``, looked up once.

    >>> integer_context(("x", "y")) is flint.fmpz_mpoly_ctx.get(("x", "y"), "degrevlex")
    True
    """
    key = (tuple(names), ordering)
    got = _INTEGER.get(key)
    return got if got is not None else remember(_INTEGER, key, flint.fmpz_mpoly_ctx.get(*key))


def rational_context(names, ordering="degrevlex"):
    """``flint.fmpq_mpoly_ctx.get(tuple(names), ordering)``, looked up once.

    >>> rational_context(["x", "y"], "lex") is flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    True
    """
    key = (tuple(names), ordering)
    got = _RATIONAL.get(key)
    return got if got is not None else remember(_RATIONAL, key, flint.fmpq_mpoly_ctx.get(*key))


def rational_twin(w, qctx):
    """The ``fmpz_mpoly`` ``w`` as an ``fmpq_mpoly`` of ``qctx``, whose generator names
    and ordering must be those of ``w``'s context (its rational twin).

    With the context given, python-flint copies the polynomial in C (1 us) instead of
    looking its rational context up first (5 us).  The copy is positional: the contexts
    are compared here once per pair (a rational context made outside the cache of
    ``get`` is equal to the interned one, not the same; each is checked).

    >>> z = flint.fmpz_mpoly_ctx.get(("x", "y"), "lex"); x, y = z.gens()
    >>> rational_twin(3*x - y, flint.fmpq_mpoly_ctx.get(("x", "y"), "lex"))
    3*x - y
    >>> rational_twin(x, flint.fmpq_mpoly_ctx.get(("y", "x"), "lex"))
    Traceback (most recent call last):
    ...
    trigfactor.errors.IdealError: fmpq_mpoly_ctx(2, '<Ordering.lex: 'lex'>', ('y', 'x')) is not the rational twin of fmpz_mpoly_ctx(2, '<Ordering.lex: 'lex'>', ('x', 'y'))
    """
    zctx = w.context()
    if _TWINS.get((zctx, qctx)) is None:
        if zctx.names() != qctx.names() or zctx.ordering() != qctx.ordering():
            raise IdealError(f"{qctx} is not the rational twin of {zctx}", qctx)
        remember(_TWINS, (zctx, qctx), True)
    return flint.fmpq_mpoly(w, qctx)


_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def plain_names(ctx):
    """Whether every generator name of ``ctx`` is an identifier, so that FLINT's printer
    and parser round-trip its polynomials.

    >>> plain_names(flint.fmpq_mpoly_ctx.get(("x", "y1"), "lex"))
    True
    >>> plain_names(flint.fmpq_mpoly_ctx.get(("x+y",), "lex"))
    False
    """
    got = _PLAIN.get(ctx)
    if got is None:
        got = remember(_PLAIN, ctx, all(_IDENTIFIER.match(n) for n in names_of(ctx)))
    return got
