"""Core layer: the ring, its elements and their representations.

:class:`~trigfactor.core.ring.TrigRing` owns the names and the FLINT contexts;
:class:`~trigfactor.core.element.TrigPoly` is the immutable element.  One module per
representation: ``cs_form`` (the ``(c, s)`` normal form), ``multiple_angle`` (Fourier
terms), ``half_tangent`` (``t = tan(angle/2)`` numerators); ``parsing`` and ``printing``
read and write text, ``numeric`` evaluates.  This layer imports only
:mod:`trigfactor.errors`.
"""

from trigfactor.core.element import TrigPoly
from trigfactor.core.ring import TrigRing

__all__ = ["TrigRing", "TrigPoly"]
