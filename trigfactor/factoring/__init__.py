"""Factoring layer: exact factorization (with half-angle factors), gcd, square-free
decomposition and resultants of trig polynomials, on top of :mod:`trigfactor.core`.
"""

from trigfactor.factoring.factorization import Factorization, factor, gcd, sqf_list
from trigfactor.factoring.resultants import Resultant, angle_resultant, resultant

__all__ = ["Factorization", "factor", "gcd", "sqf_list", "Resultant", "resultant", "angle_resultant"]
