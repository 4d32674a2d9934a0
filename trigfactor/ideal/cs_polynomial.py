"""Gröbner-basis elements as written: :class:`CSPolynomial` (re-exported by
:mod:`trigfactor.ideal.trig_ideal`)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from trigfactor.core.cs_form import flint_to_sympy

if TYPE_CHECKING:
    import flint
    import sympy

    from trigfactor.core.element import TrigPoly
    from trigfactor.core.ring import TrigRing

__all__ = ["CSPolynomial"]


class CSPolynomial:
    """A polynomial in the ``(c, s)`` generators and variables, kept as written.

    Gröbner-basis elements are polynomials of ``Q[c, s, variables]`` that need
    not be in the canonical form of the trig ring (the circle relation itself
    is one, and is zero as a trig polynomial); this class keeps them intact.

    Attributes
    ----------
    ring : TrigRing
    poly : flint.fmpq_mpoly
        The polynomial, in ``ring.ctx``.
    """

    __slots__ = ("ring", "poly")

    def __init__(self, ring: TrigRing, poly: flint.fmpq_mpoly) -> None:
        self.ring = ring
        self.poly = poly

    def to_cs(self) -> sympy.Expr:
        """The polynomial as a sympy expression in ``c_*``, ``s_*`` and the variables."""
        return flint_to_sympy(self.poly, self.ring.generator_names)

    def to_trig(self) -> TrigPoly:
        """The trig polynomial it defines (canonical form; zero for a circle relation)."""
        return self.ring.from_flint(self.poly)

    def to_sympy(self) -> sympy.Expr:
        """Multiple-angle form of :meth:`to_trig`."""
        return self.to_trig().to_sympy()

    def __eq__(self, other):
        if isinstance(other, CSPolynomial):
            return self.ring is other.ring and self.poly == other.poly
        return NotImplemented

    def __hash__(self):
        return hash((self.ring, str(self.poly)))

    def __str__(self):
        return str(self.to_cs())

    def __repr__(self):
        return f"CSPolynomial({str(self)!r})"
