"""Polynomial engine: monomial orders, reduction, Buchberger, FGLM and ideal operations
on FLINT polynomials over Q.  It knows nothing of trig: angles are only variable names.

The names of the old flat module ``trigfactor.groebner`` are re-exported here.
"""

from trigfactor.groebner.bases import (MonomialOrder, groebner, is_groebner, leading_monomial,
                                       leading_term, reduce)

__all__ = ["MonomialOrder", "groebner", "reduce", "leading_monomial", "leading_term",
           "is_groebner"]
