"""The engine's process-wide memos of polynomial values, and a way to empty them.

A few conversions are remembered across calls because one decomposition meets the same
polynomials many times: integer forms by identity (:mod:`~trigfactor.groebner.reduction`)
and by printed text (:mod:`~trigfactor.groebner.orders`), moves between contexts
(:mod:`~trigfactor.groebner.contexts`), reduced bases and integer bases by the identity of
their inputs (:mod:`~trigfactor.groebner.ideal_ops`, :mod:`~trigfactor.groebner.membership`).
Answers never depend on them; only the time does.  A benchmark that runs one computation
again and again would find them full of the previous run's answers, which a peer system
never gets: :func:`clear_memos` empties them before each timed run, so the time measured
is that of a first call.  Caches of FLINT contexts and monomial orders (structure, not
values, like a peer's ring declared before its clock starts) are kept.
"""

from trigfactor.groebner import contexts, ideal_ops, membership, orders, reduction

__all__ = ["clear_memos", "memo_sizes"]

_MEMOS = {
    "integer forms by identity": (reduction, "_INTEGERS"),
    "integer forms by printed text": (orders, "_PARSED"),
    "moves between contexts": (contexts, "_MOVED"),
    "reduced bases": (ideal_ops, "_REDUCED"),
    "integer bases": (membership, "_ZCACHE"),
}


def memo_sizes():
    """``{memo: entries}`` of the engine's value memos.

    >>> sorted(memo_sizes())[0]
    'integer bases'
    """
    return {name: len(getattr(module, attr)) for name, (module, attr) in _MEMOS.items()}


def clear_memos():
    """Empty the engine's memos of polynomial values (results are unchanged; a first call
    pays its conversions again).

    >>> import flint
    >>> from trigfactor.groebner.ideal_ops import gb, working_context
    >>> ctx = working_context(["x", "y"]); x, y = ctx.gens()
    >>> _ = gb([x - y, y**2 - 1], ctx)
    >>> clear_memos()
    >>> set(memo_sizes().values())
    {0}
    """
    for module, attr in _MEMOS.values():
        getattr(module, attr).clear()
