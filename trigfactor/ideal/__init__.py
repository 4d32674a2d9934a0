"""Ideal layer: :class:`TrigIdeal` (ideals of trig polynomials, their decompositions and
the reuse of symmetries between components) and certified real solving.
"""

from trigfactor.ideal.solve import RealPoint, real_solutions
from trigfactor.ideal.trig_ideal import ComponentList, CSPolynomial, TrigIdeal

__all__ = ["TrigIdeal", "CSPolynomial", "ComponentList", "real_solutions", "RealPoint"]
