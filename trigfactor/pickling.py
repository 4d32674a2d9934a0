"""Exact pickles for the isolated calls (:mod:`trigfactor.isolation`).

python-flint's polynomials, balls and matrices have no pickling of their own; a pickler
of this module reduces them exactly (terms with ``fmpq`` coefficients in an interned
context; an ``arb`` as mantissa-exponent pairs of its midpoint and radius), without
registering anything globally (a dispatch table of its own pickler class).  The rest
(:class:`~trigfactor.TrigRing`, :class:`~trigfactor.TrigPoly`,
:class:`~trigfactor.TrigIdeal` and its caches) pickles by its own ``__reduce__`` /
``__getstate__``.
"""

from __future__ import annotations

import collections
import copyreg
import functools
import io
import pickle

__all__ = ["dumps"]


def _flint_table():
    # python-flint's polynomials and balls have no pickling of their own: exact
    # reductions (terms with fmpq coefficients; an arb as mantissa-exponent pairs)
    import flint
    table = {flint.fmpq_mpoly: _reduce_mpoly, flint.fmpz_mpoly: _reduce_mpoly,
             flint.arb: _reduce_arb,
             flint.acb: lambda z: (flint.acb, (z.real, z.imag)),
             flint.fmpz_poly: lambda p: (flint.fmpz_poly, ([int(c) for c in p.coeffs()],)),
             flint.fmpq_poly: lambda p: (flint.fmpq_poly, (p.coeffs(),))}
    for mat in (flint.fmpz_mat, flint.fmpq_mat):
        table[mat] = lambda m: (type(m), (m.nrows(), m.ncols(), m.entries()))
    return table


def _reduce_mpoly(p):
    ctx = p.context()
    return (_rebuild_mpoly, (type(p).__name__, ctx.names(), ctx.ordering().value,
                             tuple(p.to_dict().items())))


def _rebuild_mpoly(kind, names, ordering, terms):
    import flint
    ctx = getattr(flint, kind + "_ctx").get(names, ordering)   # contexts are interned
    return ctx.from_dict(dict(terms))


def _reduce_arb(x):
    if not x.is_finite():
        return (_rebuild_arb, (x.str(radius=True),))
    return (_rebuild_arb, (x.mid().man_exp(), x.rad().man_exp()))


def _rebuild_arb(mid, rad=None):
    import flint
    return flint.arb(mid) if rad is None else flint.arb(mid, rad)


@functools.lru_cache(maxsize=1)
def _pickler_class():
    try:
        import cloudpickle
        base = cloudpickle.Pickler
    except ImportError:  # pragma: no cover - the [sweep] extra brings it
        base = pickle.Pickler
    # a class attribute: the C pickler reads its table when it is made
    table = collections.ChainMap(_flint_table(),
                                 getattr(base, "dispatch_table", copyreg.dispatch_table))
    inherited = getattr(base, "reducer_override", None)

    def reducer_override(self, obj):
        # a type's own exact reduction for these pickles (TrigPoly: its flint polynomial)
        own = getattr(type(obj), "__reduce_flint__", None)
        if own is not None:
            return own(obj)
        return NotImplemented if inherited is None else inherited(self, obj)
    return type("_Pickler", (base,), {"dispatch_table": table,
                                      "reducer_override": reducer_override})


def dumps(obj):
    """Pickle ``obj`` for the point server: cloudpickle (functions of ``__main__`` by value)
    when installed, and python-flint's polynomials, balls and matrices exactly.

    >>> import flint, pickle
    >>> p = flint.fmpq_mpoly_ctx.get(("a", "b"), "lex").gens()[0] / 3 + 1
    >>> pickle.loads(dumps([p, flint.arb(1) / 3]))[0] == p
    True
    """
    out = io.BytesIO()
    _pickler_class()(out, protocol=pickle.HIGHEST_PROTOCOL).dump(obj)
    return out.getvalue()
