"""trigfactor: exact algebraic geometry of trigonometric polynomials.

The ring :class:`TrigRing` owns angle and variable names; its elements
:class:`TrigPoly` are exact, immutable trig polynomials with conversions to the
multiple-angle, ``(c, s)`` and half-tangent forms.  See ``docs/`` for the concepts.
"""

from trigfactor.errors import (IdealError, IncompatibleRingError, SizeLimitError, TimeoutExceeded,
                     TrigFactorError, TrigParseError, VerificationError)
from trigfactor.core.element import TrigPoly
from trigfactor.core.limits import SizeLimits
from trigfactor.core.ring import TrigRing
from trigfactor.factoring.factorization import Factorization, factor, gcd, sqf_list
from trigfactor.factoring.resultants import resultant
from trigfactor.ideal.trig_ideal import TrigIdeal

__all__ = [
    "TrigRing", "TrigPoly", "TrigIdeal", "Factorization", "factor", "gcd", "sqf_list", "resultant",
    "TrigFactorError", "TrigParseError", "IncompatibleRingError", "VerificationError",
    "IdealError", "SizeLimitError", "TimeoutExceeded", "SizeLimits",
]

__version__ = "0.1.0"
