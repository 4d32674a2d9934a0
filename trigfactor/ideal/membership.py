"""Membership and normal forms modulo an ideal's reduced grevlex basis.

:class:`Membership` holds the methods of
:class:`~trigfactor.ideal.trig_ideal.TrigIdeal` that test polynomials against its basis
(``contains``, ``reduce``, ``constant_modulo``, ``issubset``); ``TrigIdeal`` inherits
them, as it inherits :class:`~trigfactor.ideal.generators.GeneratorChoice`.  The basis
goes to FLINT's integers once per ideal, so the many tests of one analysis on one
component are one reduction in C each.
"""

from __future__ import annotations

from fractions import Fraction
from typing import TYPE_CHECKING, Any

import flint

from trigfactor.core.element import TrigPoly
from trigfactor.groebner.bases import MonomialOrder
from trigfactor.groebner.membership import BasisMembership, integer_basis
from trigfactor.groebner.reduction import BasisReducer, integer_multiple

if TYPE_CHECKING:
    from trigfactor.ideal.trig_ideal import TrigIdeal

__all__ = ["Membership"]


class Membership:
    """Membership tests and normal forms of :class:`~trigfactor.TrigIdeal`.

    A base class only: it works on the attributes a ``TrigIdeal`` sets up.
    """

    if TYPE_CHECKING:       # what TrigIdeal provides, declared for the type checker only
        _ring: Any
        _gens: Any
        _member: Any
        _reducer: Any

        def _coerce(self, p: object) -> TrigPoly: ...

        def _basis(self, *args: Any, **kwargs: Any) -> Any: ...

        def is_unit(self, *args: Any, **kwargs: Any) -> bool: ...

    def contains(self, p: object) -> bool:
        """True when ``p`` lies in the ideal.

        The reduced basis is converted to FLINT's integer form once per ideal
        (:class:`~trigfactor.groebner.membership.BasisMembership`); each test is then one
        reduction in C, so many tests on one ideal are cheap.

        Parameters
        ----------
        p : TrigPoly or anything ``ring.parse`` reads

        Returns
        -------
        bool

        Examples
        --------
        >>> from trigfactor import TrigRing
        >>> R = TrigRing(["x", "y"])
        >>> P = R.ideal(["cos(x) - cos(y)", "sin(x) + sin(y)"])
        >>> P.contains(R("sin(x + y)")), P.contains("sin(x - y)"), "0" in P
        (True, False, True)
        """
        q = p if isinstance(p, TrigPoly) and p._ring is self._ring else self._coerce(p)
        member = self._member
        if member is None:
            member = self._member = BasisMembership(self._basis(), self._ring.generator_names)
        return member(q._poly)

    def __contains__(self, p):
        return self.contains(p)

    def reduce(self, p: object) -> TrigPoly:
        """Normal form of ``p`` modulo the grevlex basis, as a ring element."""
        q = self._coerce(p)
        if self._reducer is None:       # the basis in FLINT's integers once per ideal
            names = list(self._ring.generator_names)
            self._reducer = BasisReducer(self._basis(), MonomialOrder.grevlex(names),
                                         self._ring.ctx)
        return self._ring.from_flint(self._reducer(q._poly))

    def constant_modulo(self, p: object) -> Fraction | None:
        """The rational ``c`` with ``p - c`` in the ideal, or None when there is none.

        ``p`` is then the constant ``c`` at every complex point of the ideal: its normal
        form (:meth:`reduce`) is ``c``.  The remainder of ``p`` modulo the basis in
        FLINT's integers (the basis converted once per ideal, as for :meth:`contains`) is
        that normal form up to a nonzero factor, so it decides first whether the normal
        form is a constant; only then is the normal form computed, for its value.  The
        unit ideal contains every ``p - 0``: 0.

        Parameters
        ----------
        p : TrigPoly or anything ``ring.parse`` reads

        Returns
        -------
        Fraction or None

        Examples
        --------
        >>> from trigfactor import TrigRing
        >>> R = TrigRing(["x"], ["L"])
        >>> P = R.ideal(["L + 25", "cos(x)"])
        >>> P.constant_modulo("L"), P.constant_modulo("L*sin(x)**2 + 1/2")
        (Fraction(-25, 1), Fraction(-49, 2))
        >>> P.constant_modulo("sin(x)") is None, R.ideal(["2"]).constant_modulo("L")
        (True, Fraction(0, 1))
        """
        q = self._coerce(p)
        basis = self._basis()
        if self.is_unit() or q.is_zero:
            return Fraction(0)
        ring = self._ring
        zctx = flint.fmpz_mpoly_ctx.get(tuple(ring.generator_names), "degrevlex")
        rest = integer_multiple(q._poly, zctx).reduction_primitive_part(
            integer_basis(basis, ring.ctx))
        if not rest.is_constant():
            return None
        return self.reduce(q).constant_value()

    def issubset(self, other: TrigIdeal) -> bool:
        """True when every generator of ``self`` lies in ``other``."""
        self._ring.check_same(other._ring)
        return all(other.contains(g) for g in self._gens)
