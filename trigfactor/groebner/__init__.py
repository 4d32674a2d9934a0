"""Polynomial engine: monomial orders, reduction, Buchberger, FGLM and ideal operations
on FLINT polynomials over Q.  It knows nothing of trig: angles are only variable names.

Modules: :mod:`~trigfactor.groebner.orders` (:class:`MonomialOrder`),
:mod:`~trigfactor.groebner.reduction`, :mod:`~trigfactor.groebner.buchberger`,
:mod:`~trigfactor.groebner.fglm`, :mod:`~trigfactor.groebner.bases` (:func:`groebner`)
and the ideal toolkit :mod:`~trigfactor.groebner.ideal_ops`.  The names of the old flat
module ``trigfactor.groebner`` are re-exported here, with the exact integer form of a
polynomial (:func:`integer_multiple`) and the repeated membership test
(:class:`BasisMembership`); :func:`clear_memos` empties the engine's memos of polynomial
values (:mod:`~trigfactor.groebner.memos`).
"""

from trigfactor.groebner.bases import groebner
from trigfactor.groebner.membership import BasisMembership
from trigfactor.groebner.memos import clear_memos
from trigfactor.groebner.orders import MonomialOrder
from trigfactor.groebner.reduction import (integer_multiple, is_groebner, leading_monomial,
                                           leading_term, reduce)

__all__ = ["MonomialOrder", "groebner", "reduce", "leading_monomial", "leading_term",
           "is_groebner", "integer_multiple", "BasisMembership", "clear_memos"]
