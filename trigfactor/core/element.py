"""Elements of a :class:`~trigfactor.TrigRing`: :class:`TrigPoly`.

A :class:`TrigPoly` is immutable and hashable.  It holds its ring and its
canonical form, a python-flint ``fmpq_mpoly`` of degree at most one in every
``s_k``.  Arithmetic works on the canonical form directly (a product is
reduced by ``s_k**2 -> 1 - c_k**2``); conversions to the other
representations live in their own modules and are reached through the
methods here.
"""

from __future__ import annotations

from fractions import Fraction
from numbers import Integral
from typing import TYPE_CHECKING, Any

from trigfactor.core.scalars import as_fmpq
from trigfactor.errors import IncompatibleRingError, TrigParseError, VerificationError

if TYPE_CHECKING:  # annotations only: the ring imports this module
    from collections.abc import Mapping

    import sympy

    from trigfactor.core.half_tangent import HalfTangentForm
    from trigfactor.core.ring import TrigRing

__all__ = ["TrigPoly"]


class TrigPoly:
    """A trigonometric polynomial: an element of a :class:`~trigfactor.TrigRing`.

    Create elements with :meth:`TrigRing.parse` (or ``R(...)``), never directly.

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> R = TrigRing(["a", "b"])
    >>> p = R("cos(a + b)")
    >>> print(p.to_cs())
    c_a*c_b - s_a*s_b
    >>> p == R("cos(a)*cos(b) - sin(a)*sin(b)")
    True
    >>> (R("cos(a)")**2 + R("sin(a)")**2 - 1).is_zero
    True
    >>> p.degree("a"), (p * p).degree("b")
    (1, 2)
    """

    __slots__ = ("_ring", "_poly", "_hash", "_fourier")
    _ring: Any                  # the TrigRing (not imported here: the ring imports this module)
    _poly: Any                  # flint.fmpq_mpoly of _ring.ctx (FLINT ships no stubs)
    _hash: int | None
    _fourier: dict | None

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        raise TypeError("create TrigPoly elements through a TrigRing: R.parse(...) or R(...)")

    @classmethod
    def _new(cls, ring, poly, fourier=None):
        # ``fourier``: the multiple-angle terms of ``poly`` when the caller already has
        # them (see fourier()); an element is complete once built, never written after
        self = object.__new__(cls)
        self._ring = ring
        self._poly = poly
        self._hash = None
        self._fourier = fourier
        return self

    # -- attributes -----------------------------------------------------------
    @property
    def ring(self) -> TrigRing:
        """The :class:`~trigfactor.TrigRing` this element belongs to."""
        return self._ring

    @property
    def poly(self) -> Any:
        """A copy of the canonical form, a flint ``fmpq_mpoly`` in ``ring.ctx``."""
        return self._poly * 1

    @property
    def is_zero(self) -> bool:
        """True when the element is zero."""
        return self._poly.is_zero()

    @property
    def is_constant(self) -> bool:
        """True when the element is a rational constant."""
        return self._poly.is_constant()

    def constant_value(self) -> Fraction:
        """The rational value of a constant element, as a Fraction."""
        if not self._poly.is_constant():
            raise TrigParseError(f"{self} is not a constant", self)
        if self._poly.is_zero():
            return Fraction(0)
        q = self._poly.leading_coefficient()
        return Fraction(int(q.p), int(q.q))

    def degree(self, name: str) -> int:
        """Trig degree in an angle, or polynomial degree in a variable.

        For an angle this is the largest ``|m|`` such that ``cos(m*u)`` or
        ``sin(m*u)`` occurs in the multiple-angle form, ``u`` the ring's unit
        of that angle; ``-1`` for the zero element.
        """
        if self._poly.is_zero():
            return -1
        if name in self._ring.angles:
            k = self._ring.angle_index(name)
            return int(max(e[2 * k] + e[2 * k + 1] for e in self._poly.monoms()))
        return int(self._poly.degrees()[self._ring.variable_index(name)])

    def degrees(self) -> tuple[int, ...]:
        """Trig degrees of all angles, as a tuple in ring order."""
        if self._poly.is_zero():
            return (-1,) * self._ring.nangles
        from trigfactor.core.multiple_angle import trig_degrees
        # the largest deg(s_k) + deg(c_k) of a term, read with flint calls (the
        # canonical form has deg(s_k) <= 1), not a loop over the terms
        return tuple(trig_degrees(self._ring, self._poly))

    def free_names(self) -> tuple[str, ...]:
        """Names of the angles and variables the element depends on."""
        used = self._poly.degrees()
        out = [a for k, a in enumerate(self._ring.angles) if used[2 * k] or used[2 * k + 1]]
        n = 2 * self._ring.nangles
        out += [v for j, v in enumerate(self._ring.variables) if used[n + j]]
        return tuple(out)

    # -- arithmetic ---------------------------------------------------------
    def _coerce(self, other):
        """flint polynomial of ``other`` in this ring, or None when it is not coercible."""
        if isinstance(other, TrigPoly):
            if other._ring is not self._ring:
                raise IncompatibleRingError(
                    f"cannot combine elements of {self._ring!r} and {other._ring!r}", other)
            return other._poly
        if isinstance(other, float):
            raise TrigParseError(f"floating-point number {other!r} where an exact rational is needed", other)
        q = as_fmpq(other)
        if q is None:
            return None
        return self._ring.ctx.constant(q)

    def __add__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return TrigPoly._new(self._ring, self._poly + o)

    __radd__ = __add__

    def __sub__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return TrigPoly._new(self._ring, self._poly - o)

    def __rsub__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return TrigPoly._new(self._ring, o - self._poly)

    def __neg__(self):
        return TrigPoly._new(self._ring, -self._poly)

    def __pos__(self):
        return self

    def __mul__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return TrigPoly._new(self._ring, self._ring._reduce(self._poly * o))

    __rmul__ = __mul__

    def scale(self, c: object) -> TrigPoly:
        """``c * self`` for a rational ``c``, keeping the multiple-angle form if it is known.

        Parameters
        ----------
        c : int, Fraction, sympy.Rational or flint.fmpq

        Returns
        -------
        TrigPoly

        Examples
        --------
        >>> from trigfactor import TrigRing
        >>> R = TrigRing(["x"])
        >>> p = R("cos(2*x)/2")
        >>> q = p.scale(4)
        >>> str(q), q == 4 * p
        ('2*cos(2*x)', True)
        """
        q = as_fmpq(c)
        if q is None:
            raise TrigParseError(f"not an exact rational: {c!r}", c)
        fourier = (None if self._fourier is None or q == 0
                   else {key: coef * q for key, coef in self._fourier.items()})
        return TrigPoly._new(self._ring, self._poly * q, fourier)

    def __truediv__(self, other):
        if isinstance(other, TrigPoly):
            if not other.is_constant:
                raise TrigParseError(f"division by the non-constant {other}", other)
            other = other.constant_value()
        if isinstance(other, float):
            raise TrigParseError(f"floating-point number {other!r} where an exact rational is needed", other)
        q = as_fmpq(other)
        if q is None:
            return NotImplemented
        if q == 0:
            raise ZeroDivisionError("division of a trig polynomial by zero")
        return TrigPoly._new(self._ring, self._poly / q)

    def __pow__(self, n):
        if isinstance(n, bool) or not isinstance(n, Integral):
            try:
                import sympy
                if isinstance(n, sympy.Integer):
                    n = int(n)
                else:
                    raise TypeError
            except TypeError:
                raise TrigParseError(f"exponent must be a non-negative integer, not {n!r}", n) from None
        if n < 0:
            raise TrigParseError(f"exponent must be a non-negative integer, not {n!r}", n)
        from trigfactor.core.limits import bounded_power, number_digits
        limits = self._ring.limits
        base = self._poly
        if not base.is_constant() and n > limits.max_exponent:
            raise limits.exceeded("max_exponent", n, f"({self})**{n}"[:200])
        if base.is_constant() and base != 0:
            import sympy
            c = base.leading_coefficient()
            digits = n * number_digits(sympy.Rational(int(c.p), int(c.q)))
            if digits > limits.max_digits:
                raise limits.exceeded("max_digits", f"about {digits} digits", f"({self})**{n}"[:200])
        result = bounded_power(base, n, self._ring.ctx.constant(1), self._ring._reduce,
                               limits, self)
        return TrigPoly._new(self._ring, result)

    def __eq__(self, other):
        if isinstance(other, TrigPoly):
            return other._ring is self._ring and self._poly == other._poly
        if isinstance(other, float):
            return False
        q = as_fmpq(other)
        if q is None:
            return NotImplemented
        return self._poly == self._ring.ctx.constant(q)

    def __ne__(self, other):
        eq = self.__eq__(other)
        return eq if eq is NotImplemented else not eq

    def __hash__(self):
        if self._hash is None:
            if self._poly.is_constant():
                self._hash = hash(self.constant_value())
            else:
                self._hash = hash((self._ring, tuple(self._poly.monoms()),
                                   tuple(str(c) for c in self._poly.coeffs())))
        return self._hash

    def __bool__(self):
        return not self._poly.is_zero()

    def __reduce__(self):
        return (_rebuild_element, (self._ring, self.to_cs_text()))

    def __reduce_flint__(self):
        # the reduction of trigfactor.pickling (isolated calls), which pickles flint
        # polynomials exactly: the canonical polynomial itself, no printing and parsing
        return (_element_from_flint, (self._ring, self._poly))

    # -- substitution and evaluation ---------------------------------------------
    def subs(self, values: Mapping[str, object] | None = None, **kwargs: object) -> TrigPoly:
        """Substitute exact values (or elements of the ring) for ordinary variables.

        Examples
        --------
        >>> from trigfactor import TrigRing
        >>> R = TrigRing(["phi"], ["L"])
        >>> print(R("L*cos(phi) + L**2").subs(L=2))
        2*cos(phi) + 4
        """
        values = dict(values or {}, **kwargs)
        gens = list(self._ring.ctx.gens())
        for name, value in values.items():
            if name in self._ring.angles:
                raise TrigParseError(f"subs replaces variables; {name!r} is an angle", name)
            j = self._ring.variable_index(name)
            gens[j] = self._coerce_value(value, name)
        return self._ring.from_flint(self._poly.compose(*gens, ctx=self._ring.ctx))

    def _coerce_value(self, value, name):
        if isinstance(value, TrigPoly):
            self._ring.check_same(value._ring)
            return value._poly
        if isinstance(value, float):
            raise TrigParseError(f"floating-point value {value!r} for {name!r}; give an exact rational", value)
        q = as_fmpq(value)
        if q is None:
            try:
                return self._ring.parse(value)._poly
            except TrigParseError:
                raise TrigParseError(f"value for {name!r} is not exact: {value!r}", value) from None
        return self._ring.ctx.constant(q)

    def evaluate(self, values: Mapping[str, Any] | None = None, **kwargs: Any) -> Any:
        """Numeric value at given angles (radians) and variable values; vectorised over numpy arrays.

        Examples
        --------
        >>> from trigfactor import TrigRing
        >>> import numpy as np
        >>> R = TrigRing(["phi"], ["L"])
        >>> p = R("L*cos(2*phi)")
        >>> float(p.evaluate(phi=0.0, L=3))
        3.0
        >>> p.evaluate(phi=np.array([0.0, np.pi / 2]), L=1).round(12).tolist()
        [1.0, -1.0]
        """
        from trigfactor.core.numeric import evaluate
        return evaluate(self, dict(values or {}, **kwargs))

    # -- conversions ---------------------------------------------------------------
    def fourier(self) -> dict[tuple[tuple[int, ...], str], Any]:
        """Multiple-angle terms ``{(m, "cos"|"sin"): coefficient}``.

        ``m`` is a tuple of integers (multiples of the ring's angle units) whose
        first nonzero entry is positive (``m = 0`` only with ``"cos"``); each
        coefficient is a flint polynomial in the ring's variables (a rational
        when the ring has none), never zero.
        """
        if self._fourier is None:
            from trigfactor.core.multiple_angle import fourier_terms
            self._fourier = fourier_terms(self)
        return self._fourier

    def to_sympy(self) -> sympy.Expr:
        """The multiple-angle form as a sympy expression.

        A linear combination of ``cos``/``sin`` of integer combinations of the
        angles, with coefficients polynomial in the variables.
        """
        from trigfactor.core.multiple_angle import to_sympy
        return to_sympy(self)

    def to_cs(self, names: Mapping[str, tuple[str, str]] | None = None) -> sympy.Expr:
        """The canonical form as a sympy polynomial in ``c_*``, ``s_*`` and the variables.

        ``names`` may map angle -> ``(c_name, s_name)`` to print other generator names.
        """
        from trigfactor.core.cs_form import to_cs
        return to_cs(self, names)

    def to_cs_text(self) -> str:
        """The canonical form as sympy-parsable text (``**`` for powers)."""
        from trigfactor.core.cs_form import to_cs_text
        return to_cs_text(self)

    def to_half_tangent(self, names: Mapping[str, str] | None = None) -> HalfTangentForm:
        """The half-tangent form: a :class:`~trigfactor.core.half_tangent.HalfTangentForm`.

        ``numerator`` is a sympy polynomial ``N`` in ``t_<angle>`` = tan(angle/2)
        (in the ring's angle unit) and the variables, ``exponents`` the ``d_k``
        with ``self = N / prod (1 + t_k**2)**d_k``.
        """
        from trigfactor.core.half_tangent import to_half_tangent
        return to_half_tangent(self, names)

    def __str__(self):
        # sympy's text of to_sympy(), written directly (trigfactor.core.printing)
        from trigfactor.core.printing import trig_str
        return trig_str(self)

    def __repr__(self):
        return f"TrigPoly({str(self)!r}, ring={self._ring!r})"

    def _repr_latex_(self):
        import sympy
        return "$" + sympy.latex(self.to_sympy()) + "$"

    def _sympy_(self):
        return self.to_sympy()


def _rebuild_element(ring, cs_text):
    return ring.from_cs(cs_text)


def _element_from_flint(ring, poly):
    if poly.context() is not ring.ctx:
        raise VerificationError("a pickled element's polynomial is not in its ring's context",
                                poly)
    return TrigPoly._new(ring, poly)
