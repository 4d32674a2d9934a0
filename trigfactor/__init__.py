"""trigfactor: exact algebraic geometry of trigonometric polynomials.

The ring :class:`TrigRing` owns angle and variable names; its elements
:class:`TrigPoly` are exact, immutable trig polynomials with conversions to the
multiple-angle, ``(c, s)`` and half-tangent forms.  See ``docs/`` for the concepts and
``docs/architecture.md`` for the layers (:mod:`trigfactor.core`,
:mod:`trigfactor.factoring`, :mod:`trigfactor.groebner`, :mod:`trigfactor.decompose`,
:mod:`trigfactor.ideal`).

Everything a user receives is exported here: the ring and its elements, ideals and
their component lists, factorizations, resultants, real points, decompositions of
polynomial ideals, monomial orders, and the errors.

>>> import trigfactor
>>> R = trigfactor.TrigRing(["x"])
>>> F = trigfactor.factor(R("sin(2*x)"))
>>> type(F).__name__, type(R("cos(x)").to_half_tangent()).__name__
('Factorization', 'HalfTangentForm')
"""

__version__ = "0.1.0"

from trigfactor import _moved
from trigfactor.core.element import TrigPoly
from trigfactor.core.grammar import TRIG_FUNCTIONS, decimal_value, parse_text
from trigfactor.core.limits import DEFAULT_LIMITS, SizeLimits
from trigfactor.core.half_tangent import HalfTangentForm
from trigfactor.core.ring import TrigRing
from trigfactor.decompose.block_plan import angle_blocks
from trigfactor.decompose.results import Component, Decomposition
from trigfactor.errors import (IdealError, IncompatibleRingError, SizeLimitError, TimeoutExceeded,
                               TrigFactorError, TrigParseError, VerificationError)
from trigfactor.factoring.factorization import Factorization, factor, gcd, sqf_list
from trigfactor.factoring.resultants import Resultant, angle_resultant, resultant
from trigfactor.groebner.orders import MonomialOrder
from trigfactor.ideal.solve import RealPoint, real_solutions
from trigfactor.ideal.trig_ideal import ComponentList, CSPolynomial, TrigIdeal
from trigfactor.progress import ProgressPrinter
from trigfactor.timelimit import CommandTimeLimit
from trigfactor.isolation import PointServer, hard_limit, in_process, thread_server

__all__ = [
    # the ring, its elements and their representations
    "TrigRing", "TrigPoly", "HalfTangentForm",
    # factoring
    "Factorization", "factor", "gcd", "sqf_list", "Resultant", "resultant", "angle_resultant",
    # ideals
    "TrigIdeal", "CSPolynomial", "ComponentList", "RealPoint", "real_solutions",
    "MonomialOrder", "Decomposition", "Component", "angle_blocks",
    # errors
    "TrigFactorError", "TrigParseError", "IncompatibleRingError", "VerificationError",
    "IdealError", "SizeLimitError", "TimeoutExceeded",
    # reading text (never as Python) and its size limits
    "SizeLimits", "DEFAULT_LIMITS", "parse_text", "decimal_value", "TRIG_FUNCTIONS",
    # progress lines of long computations (both command lines print through it)
    "ProgressPrinter",
    # the hard --timeout of both command lines (library checks + SIGALRM + watchdog)
    "CommandTimeLimit",
    # timeout= of the library is a hard limit (a call in an isolated process, killed at
    # its limit); in_process opts out; the point server also runs the sweeps' points
    "in_process", "hard_limit", "PointServer", "thread_server",
]

_moved.register()
