"""The ring of trigonometric polynomials: :class:`TrigRing`.

A :class:`TrigRing` owns the names of its angles and ordinary variables, the
names of the algebraic generators ``c_<angle>``, ``s_<angle>`` that stand for
``cos`` and ``sin`` of each angle, and the python-flint context in which its
elements live.  Rings are interned: equal arguments give the same object.

The canonical form of an element (see ``docs/concepts.md``) is a polynomial
over Q in ``s_1, c_1, ..., s_n, c_n`` and the variables, of degree at most one
in every ``s_k``: the remainder modulo the circle relations
``s_k**2 + c_k**2 - 1``, which form a Gröbner basis for any order with
``s_k**2 > c_k**2``.  Two elements are equal exactly when their canonical
forms are.
"""

from __future__ import annotations

import threading
from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

import flint

from trigfactor.core.limits import DEFAULT_LIMITS, SizeLimits
from trigfactor.core.scalars import as_fmpq
from trigfactor.errors import IncompatibleRingError, TrigParseError

if TYPE_CHECKING:  # annotations only: the element and the ideal import this module
    from collections.abc import Callable, Hashable, Mapping, Sequence

    import sympy

    from trigfactor.core.element import TrigPoly
    from trigfactor.ideal.trig_ideal import TrigIdeal

__all__ = ["TrigRing"]

_NAME_OK = set("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_")


def _check_name(name, what):
    if not isinstance(name, str) or not name or not set(name) <= _NAME_OK or name[0].isdigit():
        raise TrigParseError(
            f"{what} name must be an identifier (letters, digits, '_'), not {name!r}", name)
    # Text is read by our own grammar (trigfactor.core.grammar), where only these three
    # words mean something; Python's and sympy's names (lambda, None, Integer, E, I, S,
    # N...) are plain names there.
    if name in _RESERVED:
        raise TrigParseError(
            f"{what} name {name!r} clashes with a word of the input grammar ({', '.join(_RESERVED)}); "
            "pick another", name)
    return name


_RESERVED = ("cos", "sin", "pi")


class TrigRing:
    """Trigonometric polynomials in some angles, polynomial in some variables, over Q.

    Parameters
    ----------
    angles : sequence of str
        Names of the angle symbols, e.g. ``["phi_a", "psi_a"]``.
    variables : sequence of str, optional
        Names of ordinary polynomial variables (link lengths, ``L``, ...).
    denominators : dict or sequence of int, optional
        Angle unit of each angle: with ``{"phi": 2}`` the generators stand for
        ``cos(phi/2)`` and ``sin(phi/2)``, so half-angle expressions such as
        ``sin(phi/2)`` are elements.  Default 1 for every angle.
    cs_names : dict, optional
        ``{angle: (c_name, s_name)}`` to rename the algebraic generators
        (default ``c_<angle>``, ``s_<angle>``, with ``_d<k>`` appended when the
        angle unit is ``angle/k``).
    limits : SizeLimits, optional
        Size limits of the input the ring reads (default
        :data:`~trigfactor.core.limits.DEFAULT_LIMITS`); rings derived by a change
        of angle units keep them.  Past one, :class:`~trigfactor.errors.SizeLimitError`.

    Examples
    --------
    >>> R = TrigRing(["phi", "psi"], variables=["L"])
    >>> R
    TrigRing(['phi', 'psi'], variables=['L'])
    >>> R is TrigRing(["phi", "psi"], ["L"])
    True
    >>> p = R.parse("cos(phi)**2 + L*sin(phi - psi)")
    >>> print(p)
    L*sin(phi - psi) + cos(2*phi)/2 + 1/2
    >>> R.cs_names
    ('c_phi', 's_phi', 'c_psi', 's_psi')
    """

    _cache: dict = {}
    _limits: SizeLimits        # set in __new__ (declared for the type checker)
    _lock = threading.Lock()

    def __new__(cls, angles, variables=(), *, denominators=None, cs_names=None, limits=None):
        angles = tuple(angles) if not isinstance(angles, str) else (angles,)
        variables = tuple(variables) if not isinstance(variables, str) else (variables,)
        if limits is None or limits == DEFAULT_LIMITS:
            limits = DEFAULT_LIMITS
        elif not isinstance(limits, SizeLimits):
            raise TrigParseError(f"limits must be a SizeLimits, not {type(limits).__name__}", limits)
        if len(angles) > limits.max_angles:
            raise limits.exceeded("max_angles", len(angles), f"a ring of {len(angles)} angles")
        if len(variables) > limits.max_variables:
            raise limits.exceeded("max_variables", len(variables),
                                  f"a ring of {len(variables)} variables")
        for a in angles:
            _check_name(a, "angle")
        for v in variables:
            _check_name(v, "variable")
        if len(set(angles + variables)) != len(angles) + len(variables):
            raise TrigParseError(f"repeated name among angles {angles} and variables {variables}")
        if not angles and not variables:
            raise TrigParseError("a ring needs at least one angle or variable")
        dens = cls._normalise_denominators(angles, denominators)
        names = cls._generator_names(angles, dens, cs_names)
        clash = set(sum(names, ())) & set(angles + variables)
        if clash or len(set(sum(names, ()))) != 2 * len(angles):
            raise TrigParseError(f"generator names {names} clash with each other or with {sorted(clash)}")
        key = (angles, variables, dens, names) if limits is DEFAULT_LIMITS else \
            (angles, variables, dens, names, limits)
        with cls._lock:
            ring = cls._cache.get(key)
            if ring is None:
                ring = object.__new__(cls)
                ring._init(angles, variables, dens, names)
                ring._limits = limits
                cls._cache[key] = ring
        return ring

    @staticmethod
    def _normalise_denominators(angles, denominators):
        if denominators is None:
            return (1,) * len(angles)
        if isinstance(denominators, dict):
            unknown = set(denominators) - set(angles)
            if unknown:
                raise TrigParseError(f"denominators given for unknown angles {sorted(unknown)}", unknown)
            dens = tuple(denominators.get(a, 1) for a in angles)
        else:
            dens = tuple(denominators)
            if len(dens) != len(angles):
                raise TrigParseError(f"{len(dens)} denominators for {len(angles)} angles", dens)
        for d in dens:
            if not isinstance(d, int) or isinstance(d, bool) or d < 1:
                raise TrigParseError(f"angle denominators must be positive integers, not {d!r}", d)
        return dens

    @staticmethod
    def _generator_names(angles, dens, cs_names):
        cs_names = dict(cs_names or {})
        unknown = set(cs_names) - set(angles)
        if unknown:
            raise TrigParseError(f"cs_names given for unknown angles {sorted(unknown)}", unknown)
        out = []
        for a, d in zip(angles, dens):
            if a in cs_names:
                c, s = cs_names[a]
                _check_name(c, "generator")
                _check_name(s, "generator")
            else:
                suffix = "" if d == 1 else f"_d{d}"
                c, s = f"c_{a}{suffix}", f"s_{a}{suffix}"
            out.append((c, s))
        return tuple(out)

    def _init(self, angles, variables, dens, names):
        self._angles = angles
        self._variables = variables
        self._denominators = dens
        self._pairs = names
        # flint generator order: s_1, c_1, ..., s_n, c_n, variables.  With lex and
        # s_k before c_k the leading term of s_k^2 + c_k^2 - 1 is s_k^2, so flint's
        # division remainder is exactly the canonical form.
        gen_names = []
        for c, s in names:
            gen_names += [s, c]
        gen_names += list(variables)
        self._gen_names = tuple(gen_names)
        self._ctx = flint.fmpq_mpoly_ctx.get(self._gen_names, "lex")
        self._circles = None
        self._memo = {}

    # -- basic attributes -------------------------------------------------
    @property
    def angles(self) -> tuple[str, ...]:
        """Names of the angles, in ring order."""
        return self._angles

    @property
    def variables(self) -> tuple[str, ...]:
        """Names of the ordinary polynomial variables."""
        return self._variables

    @property
    def denominators(self) -> tuple[int, ...]:
        """Angle unit of each angle: generator ``k`` stands for ``cos(angle_k/denominators[k])``."""
        return self._denominators

    @property
    def cs_names(self) -> tuple[str, ...]:
        """Names of the generators, ``(c_1, s_1, c_2, s_2, ...)``."""
        return tuple(x for pair in self._pairs for x in pair)

    @property
    def cs_pairs(self) -> tuple[tuple[str, str], ...]:
        """``((c_1, s_1), ...)``, one pair of generator names per angle."""
        return self._pairs

    @property
    def generator_names(self) -> tuple[str, ...]:
        """Names of the flint generators, in flint order (``s_1, c_1, ..., variables``)."""
        return self._gen_names

    @property
    def ctx(self) -> flint.fmpq_mpoly_ctx:
        """The python-flint ``fmpq_mpoly_ctx`` of canonical forms."""
        return self._ctx

    @property
    def nangles(self) -> int:
        return len(self._angles)

    @property
    def limits(self) -> SizeLimits:
        """The :class:`~trigfactor.core.limits.SizeLimits` of the input this ring reads."""
        return self._limits

    def __repr__(self):
        parts = [repr(list(self._angles))]
        if self._variables:
            parts.append(f"variables={list(self._variables)!r}")
        if any(d != 1 for d in self._denominators):
            parts.append(f"denominators={dict(zip(self._angles, self._denominators))!r}")
        if self._limits is not DEFAULT_LIMITS:
            parts.append(f"limits={self._limits!r}")
        return f"TrigRing({', '.join(parts)})"

    def __reduce__(self):
        return (_rebuild_ring, (self._angles, self._variables, self._denominators, self._pairs,
                                self._limits))

    # -- index helpers ------------------------------------------------------
    def angle_index(self, name: str) -> int:
        """Position of angle ``name``; a :class:`TrigParseError` if it is not one."""
        try:
            return self._angles.index(name)
        except ValueError:
            raise TrigParseError(f"unknown angle {name!r}; the ring's angles are {list(self._angles)}", name) from None

    def variable_index(self, name: str) -> int:
        """Position of variable ``name`` among the flint generators."""
        try:
            return 2 * len(self._angles) + self._variables.index(name)
        except ValueError:
            raise TrigParseError(
                f"unknown variable {name!r}; the ring's variables are {list(self._variables)}", name) from None

    # -- derived rings ------------------------------------------------------
    def with_denominators(self, denominators: dict[str, int] | Sequence[int]) -> TrigRing:
        """The ring with the same names whose angle units are divided further.

        ``denominators`` multiplies the current ones: ``R.with_denominators({"phi": 2})``
        has ``cos(phi/2)`` as a generator when ``R`` has ``cos(phi)``.
        """
        extra = self._normalise_denominators(self._angles, denominators)
        return TrigRing(self._angles, self._variables,
                        denominators=tuple(a * b for a, b in zip(self._denominators, extra)),
                        limits=self._limits)

    def half_angle_ring(self) -> TrigRing:
        """The ring whose generators are cos and sin of half of this ring's angle units."""
        return self.memo("half_ring", lambda: self.with_denominators((2,) * len(self._angles)))

    def unit_ring(self) -> TrigRing:
        """The ring with the same angles and variables and angle unit 1."""
        return TrigRing(self._angles, self._variables, limits=self._limits)

    def check_same(self, other: TrigRing) -> None:
        if other is not self:
            raise IncompatibleRingError(f"cannot combine elements of {self!r} and {other!r}", other)

    # -- element construction ----------------------------------------------
    def _element(self, poly, fourier=None):
        # ``fourier``: the element's multiple-angle terms when the caller has them already
        from trigfactor.core.element import TrigPoly
        return TrigPoly._new(self, poly, fourier)

    def canonical(self, poly: flint.fmpq_mpoly) -> flint.fmpq_mpoly:
        """The canonical form of a flint polynomial of :attr:`ctx`: reduced modulo the circle
        relations (``s_k**2 -> 1 - c_k**2``), degree at most one in every ``s_k``.

        Parameters
        ----------
        poly : flint.fmpq_mpoly
            A polynomial of this ring's context (not checked: this is the fast path of
            arithmetic; :meth:`from_flint` checks and builds an element).

        Returns
        -------
        flint.fmpq_mpoly

        Examples
        --------
        >>> R = TrigRing(["a"])
        >>> s, c = R.ctx.gens()
        >>> R.canonical(s**2 + c**2 + s**3)
        -s_a*c_a^2 + s_a + 1
        """
        # degrees read once: reducing by one circle does not raise the degree in
        # another s_k (and a remainder by a circle that no longer applies is a no-op)
        degs = poly.degrees()
        for s_flint, c_flint, circle in self._circle_data():
            if degs[s_flint] >= 2:
                poly = poly % circle
        return poly

    _reduce = canonical     # the name the core modules use on their hot paths

    def _circle_data(self):
        if self._circles is None:
            gens = self._ctx.gens()
            data = []
            for k in range(len(self._angles)):
                s, c = gens[2 * k], gens[2 * k + 1]
                data.append((2 * k, 2 * k + 1, s * s + c * c - 1))
            self._circles = tuple(data)
        return self._circles

    def from_flint(self, poly: flint.fmpq_mpoly) -> TrigPoly:
        """Element from a flint polynomial in :attr:`ctx` (reduced to canonical form)."""
        if poly.context() is not self._ctx:
            raise IncompatibleRingError(f"polynomial is not in the context of {self!r}", poly)
        return self._element(self._reduce(poly))

    def constant(self, value: object) -> TrigPoly:
        """The constant element ``value`` (int, Fraction or sympy Rational)."""
        q = as_fmpq(value)
        if q is None:
            raise TrigParseError(f"not an exact rational: {value!r}", value)
        return self._element(self._ctx.constant(q))

    def zero(self) -> TrigPoly:
        return self.constant(0)

    def one(self) -> TrigPoly:
        return self.constant(1)

    def cos(self, angle: str) -> TrigPoly:
        """``cos`` of the angle unit of ``angle`` (the generator ``c_<angle>``)."""
        k = self.angle_index(angle)
        return self._element(self._ctx.gens()[2 * k + 1])

    def sin(self, angle: str) -> TrigPoly:
        """``sin`` of the angle unit of ``angle`` (the generator ``s_<angle>``)."""
        k = self.angle_index(angle)
        return self._element(self._ctx.gens()[2 * k])

    def var(self, name: str) -> TrigPoly:
        """The ordinary variable ``name`` as an element."""
        return self._element(self._ctx.gens()[self.variable_index(name)])

    def __call__(self, x: object, **kwargs: Any) -> TrigPoly:
        """Same as :meth:`parse`."""
        return self.parse(x, **kwargs)

    def parse(self, x: object, *, floats: str = "error") -> TrigPoly:
        """Element from a string, a sympy expression, a number or an element of this ring.

        Parameters
        ----------
        x : str, sympy.Expr, int, Fraction or TrigPoly
            ``cos``/``sin`` of integer linear combinations of the angles (rational
            ones where the whole expression is a trig polynomial in the angle
            units), the variables polynomially, ``+ - *``, non-negative integer
            powers and division by nonzero rationals.
        floats : {"error", "exact", "decimal"}
            What to do with floating-point numbers: raise (default), take their
            exact binary value, or take their decimal value (a literal in text as
            written, ``0.1`` -> ``1/10``, read before any arithmetic; a Python or
            sympy float as the shortest decimal that prints it).

        Raises
        ------
        TrigParseError
            Naming the offending piece, for anything that is not such an expression.

        Examples
        --------
        >>> R = TrigRing(["phi"])
        >>> print(R.parse("sin(phi/2)**2"))
        1/2 - cos(phi)/2
        >>> R.parse("tan(phi)")
        Traceback (most recent call last):
        ...
        trigfactor.errors.TrigParseError: tan(phi) is not a polynomial in cos/sin: the function tan is not supported
        """
        from trigfactor.core.parsing import parse
        return parse(self, x, floats=floats)

    def parse_all(self, xs: Iterable[object], *, floats: str = "error") -> list[TrigPoly]:
        """``[self.parse(x) for x in xs]``, sharing the work on repeated subexpressions.

        Examples
        --------
        >>> R = TrigRing(["a", "b"])
        >>> [str(p) for p in R.parse_all(["cos(a)**2*sin(b)", "cos(a)**2 - 1"])]
        ['sin(b)/2 - sin(2*a - b)/4 + sin(2*a + b)/4', 'cos(2*a)/2 - 1/2']
        """
        from trigfactor.core.parsing import parse_all
        return parse_all(self, xs, floats=floats)

    def from_cs(self, expr: str | sympy.Expr | TrigPoly) -> TrigPoly:
        """Element from a polynomial in the generators ``c_*``, ``s_*`` and the variables.

        Inverse of :meth:`TrigPoly.to_cs`.

        Examples
        --------
        >>> R = TrigRing(["phi"])
        >>> print(R.from_cs("c_phi**2 + s_phi**2"))
        1
        """
        from trigfactor.core.cs_form import from_cs
        return from_cs(self, expr)

    def from_half_tangent(self, numerator: str | sympy.Expr | flint.fmpq_mpoly,
                          exponents: dict[str, int] | Sequence[int]) -> TrigPoly:
        """Element ``numerator / prod (1 + t_k**2)**exponents[k]`` with ``t_k = tan(angle_k/2)``.

        Inverse of :meth:`TrigPoly.to_half_tangent`.
        """
        from trigfactor.core.half_tangent import from_half_tangent
        return from_half_tangent(self, numerator, exponents)

    def from_fourier(self, terms: Mapping[tuple[tuple[int, ...], str], object]) -> TrigPoly:
        """Element from ``{(m, "cos"|"sin"): coefficient}`` (see :meth:`TrigPoly.fourier`)."""
        from trigfactor.core.multiple_angle import from_fourier
        return from_fourier(self, terms)

    def ideal(self, polys: Iterable[object]) -> TrigIdeal:
        """The ideal generated by ``polys`` and the circle relations (a :class:`~trigfactor.TrigIdeal`)."""
        from trigfactor.ideal.trig_ideal import TrigIdeal
        return TrigIdeal(self, polys)

    def symbols(self) -> dict[str, sympy.Symbol]:
        """sympy Symbols of the angles and variables, as a dict name -> Symbol."""
        import sympy
        return {n: sympy.Symbol(n) for n in self._angles + self._variables}

    def memo(self, key: Hashable, build: Callable[[], Any]) -> Any:
        """Per-ring cache for conversion tables (internal)."""
        try:
            return self._memo[key]
        except KeyError:
            # threads may build the same table at once: setdefault (atomic) makes every
            # one of them return the one stored
            return self._memo.setdefault(key, build())


def _rebuild_ring(angles, variables, dens, pairs, limits=None):
    return TrigRing(angles, variables, denominators=dens,
                    cs_names={a: p for a, p in zip(angles, pairs)}, limits=limits)
