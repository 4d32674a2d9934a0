"""The parts of a linkage: exact numbers, links with named points, frames, sliders.

:func:`exact_number` reads the exact rational values a description may give; a
:class:`Link` is a rigid body with named points in exact local coordinates; a frame
fixes the linkage in the plane (:class:`GroundFrame`, :class:`FloatingFrame`); a
:class:`Slider` is a prismatic joint (a point of one link moving along a line fixed in
another).  :class:`~mechanisms.model.Linkage` joins them and checks them against each other.

Examples
--------
>>> Slider("piston", point="B", guide="ground", through="O", direction=(1, 0)).line
('O', (1, 0))
>>> Slider("piston", point="B", guide="ground", through="O")
Traceback (most recent call last):
...
mechanisms.errors.LinkageError: slider 'piston': give the line by a second point (to) or a direction, exactly one of them
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from fractions import Fraction
from math import isfinite
from typing import Mapping

import sympy as sp

from trigfactor import DEFAULT_LIMITS, decimal_value, parse_text
from trigfactor.errors import SizeLimitError, TrigFactorError

from .errors import LinkageError, LinkageSizeError

__all__ = ["Link", "GroundFrame", "FloatingFrame", "Slider", "exact_number"]

_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_SAFE_EXPR = re.compile(r"^[A-Za-z0-9_+\-*/(). ]+$")
_RATIONAL = re.compile(r"^\s*[+-]?\d+(\s*/\s*\d+)?\s*$")
_DECIMAL = re.compile(r"^\s*[+-]?(\d+\.\d*|\.\d+|\d+)([eE][+-]?\d+)?\s*$")


def exact_number(value, where="value"):
    """Convert a number given as int, Fraction, finite float, sympy Rational or ``"7/2"``.

    Parameters
    ----------
    value : int, Fraction, float, str or sympy.Rational
        The number.  Floats are read by their shortest decimal form (``0.1`` is 1/10).
    where : str
        What the value is, for the error message.

    Returns
    -------
    sympy.Rational

    Raises
    ------
    LinkageError
        If the value is not an exact finite rational number.

    Examples
    --------
    >>> exact_number("7/2"), exact_number(0.25), exact_number(3)
    (7/2, 1/4, 3)
    >>> exact_number("x")
    Traceback (most recent call last):
    ...
    mechanisms.errors.LinkageError: value: expected an exact number such as 3 or 7/2, not 'x'
    """
    if isinstance(value, bool):
        raise LinkageError(f"{where}: expected an exact number, not {value!r}", piece=value)
    if isinstance(value, int):
        return sp.Integer(value)
    if isinstance(value, Fraction):
        return sp.Rational(value.numerator, value.denominator)
    if isinstance(value, float):
        if not isfinite(value):
            raise LinkageError(f"{where}: expected a finite number, not {value!r}", piece=value)
        return sp.Rational(repr(value))
    if isinstance(value, str) and len(value) > DEFAULT_LIMITS.max_digits:
        raise LinkageSizeError(f"{where}: a number of {len(value)} characters is above the limit "
                               f"max_digits = {DEFAULT_LIMITS.max_digits} (see "
                               "trigfactor.SizeLimits)", piece=value[:40])
    if isinstance(value, str) and _RATIONAL.match(value):
        num, _, den = value.replace(" ", "").partition("/")
        if den and int(den) == 0:
            raise LinkageError(f"{where}: division by zero in {value!r}", piece=value)
        return sp.Rational(decimal_value(num), decimal_value(den or "1"))
    if isinstance(value, str) and _DECIMAL.match(value):
        try:                                       # exact decimal: "2.5" is 5/2
            return decimal_value(value.strip().lstrip("+"))
        except SizeLimitError as exc:
            raise LinkageSizeError(f"{where}: {exc}", piece=value[:40]) from None
    if isinstance(value, sp.Basic) and value.is_Rational:
        return sp.Rational(value)
    return _fail(value, where)


def _read(text, where, what, names=None):
    """sympy expression of ``text`` by trigfactor's grammar (never evaluated as Python)."""
    try:
        return parse_text(text, names=names or {})
    except SizeLimitError as exc:
        raise LinkageSizeError(f"{where}: {exc}", piece=text[:40]) from None
    except TrigFactorError as exc:
        raise LinkageError(f"{where}: {what}: {exc}", piece=text[:80]) from None


def _shown(value):
    """``repr`` of a value for a message, cut when long (a message never repeats a huge input)."""
    text = repr(value)
    return text if len(text) <= 100 else f"{text[:60]}...({len(text)} characters)"


def _fail(value, where):
    raise LinkageError(f"{where}: expected an exact number such as 3 or 7/2, not {_shown(value)}",
                       piece=value)


def _coordinate(value, where):
    """A local coordinate: an exact number or an expression in parameter symbols."""
    if isinstance(value, sp.Expr):
        if value.has(sp.Float) or not value.is_rational_function():
            raise LinkageError(f"{where}: coordinate {value} is not a rational expression of "
                               "parameters (use exact numbers)", piece=value)
        return value
    if isinstance(value, str) and not _RATIONAL.match(value):
        if not _SAFE_EXPR.match(value):
            raise LinkageError(f"{where}: non-numeric coordinate {_shown(value)} (use numbers, "
                               "rationals like 7/2, or expressions in parameter names)",
                               piece=value)
        expr = _read(value, where, "coordinate")
        if not isinstance(expr, sp.Expr) or not expr.is_rational_function():
            raise LinkageError(f"{where}: non-numeric coordinate {_shown(value)}", piece=value)
        return expr
    try:
        return exact_number(value, where)
    except LinkageSizeError:
        raise
    except LinkageError:
        raise LinkageError(f"{where}: non-numeric coordinate {_shown(value)} (use numbers, rationals "
                           "like 7/2, or expressions in parameter names)", piece=value) from None


@dataclass(frozen=True)
class Link:
    """A rigid link: named points in exact local coordinates.

    Parameters
    ----------
    name : str
        Link name, unique in its linkage.
    points : mapping or sequence of pairs
        ``{point_name: (x, y)}``; coordinates are ints, rationals (``"7/2"``), finite floats
        (read exactly by their decimal form) or expressions in parameter names (``"a"``,
        ``sympy.Symbol("a1")``).

    Examples
    --------
    >>> Link("AA1", {"A": (0, 0), "A11": ("a1", 0), "A12": ("a2", 0)}).local("A11")
    (a1, 0)
    >>> Link("bad", {"P": (0, None)})
    Traceback (most recent call last):
    ...
    mechanisms.errors.LinkageError: link 'bad', point 'P', y: non-numeric coordinate None (use numbers, rationals like 7/2, or expressions in parameter names)
    """

    name: str
    points: tuple = field(default=())

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise LinkageError(f"link name must be a non-empty string, not {self.name!r}",
                               piece=self.name)
        items = self.points.items() if isinstance(self.points, Mapping) else self.points
        out, seen = [], set()
        for item in items:
            try:
                pname, xy = item
            except (TypeError, ValueError):
                raise LinkageError(f"link '{self.name}': point entry {item!r} is not "
                                   "a (name, (x, y)) pair", piece=item) from None
            if not isinstance(pname, str) or not _IDENT.match(pname):
                raise LinkageError(f"link '{self.name}': point name {pname!r} must be an "
                                   "identifier", piece=pname)
            if pname in seen:
                raise LinkageError(f"link '{self.name}': point '{pname}' given twice", piece=pname)
            seen.add(pname)
            if isinstance(xy, (str, bytes)) or not hasattr(xy, "__len__") or len(xy) != 2:
                raise LinkageError(f"link '{self.name}', point '{pname}': expected two "
                                   f"coordinates [x, y], not {xy!r}", piece=xy)
            where = f"link '{self.name}', point '{pname}'"
            out.append((pname, (_coordinate(xy[0], where + ", x"),
                                _coordinate(xy[1], where + ", y"))))
        object.__setattr__(self, "points", tuple(out))

    @property
    def point_names(self):
        """Names of the points, in the given order."""
        return tuple(p for p, _ in self.points)

    def local(self, point):
        """Local coordinates ``(x, y)`` of ``point``."""
        for p, xy in self.points:
            if p == point:
                return xy
        raise LinkageError(f"link '{self.name}' has no point '{point}'", piece=point)


@dataclass(frozen=True)
class GroundFrame:
    """The link ``link`` is fixed; its local frame is the world frame."""

    link: str


@dataclass(frozen=True)
class FloatingFrame:
    """Joint ``origin`` at ``(0, 0)``, joint ``x_axis`` at ``(variable, 0)``, ``variable > 0``."""

    origin: str
    x_axis: str
    variable: str = "L"


def _frame(spec):
    if isinstance(spec, (GroundFrame, FloatingFrame)):
        return spec
    if isinstance(spec, Mapping):
        keys = set(spec)
        if keys == {"ground"}:
            return GroundFrame(str(spec["ground"]))
        if keys in ({"origin", "x_axis"}, {"origin", "x_axis", "variable"}):
            return FloatingFrame(str(spec["origin"]), str(spec["x_axis"]),
                                 str(spec.get("variable", "L")))
    raise LinkageError(f"frame: expected {{ground = LINK}} or {{origin = JOINT, x_axis = JOINT}}, "
                       f"not {spec!r}", piece=spec)


@dataclass(frozen=True)
class Slider:
    """A prismatic joint: the point ``point`` moves along a line fixed in the link ``guide``.

    The displacement along the line is an ordinary variable of the loop equations (no
    circle relation): ``P = A + s d`` with ``A`` the guide's point ``through`` and ``d``
    the line's direction (``to - through``, or ``direction``), both in the guide's local
    frame turned with the guide.  So ``s`` is 0 at ``through`` and 1 at ``to``, or counts
    lengths of ``direction``.

    Parameters
    ----------
    name : str
        Joint name, an identifier distinct from the revolute joints' point names.
    point : str
        The moving point, a point of the moving link (never of the guide).
    guide : str
        The link that carries the line (the ground for a block sliding on a fixed line).
    through : str
        A point of ``guide`` on the line.
    to : str, optional
        A second point of ``guide`` on the line (the line by two points).
    direction : pair, optional
        The line's direction in the guide's local coordinates (instead of ``to``): numbers,
        rationals or parameter expressions, as point coordinates.
    moving : str, optional
        The link whose point moves; needed only when ``point`` is on several links besides
        the guide and the slider is ``locked``.
    locked : bool
        The moving link keeps the guide's orientation (its local axes stay parallel to the
        guide's): the usual P pair, one relative freedom.  Unlocked, the moving link may
        also turn about ``point`` (a pin in a slot, two relative freedoms).
    stroke : pair, optional
        ``(low, high)`` exact bounds ``low < s < high``, either one ``None``; they become
        inequalities of the system like ``L > 0``.
    variable : str, optional
        Name of the displacement (default ``s_<name>``).

    Raises
    ------
    LinkageError
        Naming the slider: a name that is not an identifier, neither or both of ``to`` and
        ``direction``, a bound that is not exact, an empty stroke.
    """

    name: str
    point: str
    guide: str
    through: str
    to: str | None = None
    direction: tuple | None = None
    moving: str | None = None
    locked: bool = False
    stroke: tuple = (None, None)
    variable: str | None = None

    def __post_init__(self):
        if not isinstance(self.name, str) or not _IDENT.match(self.name):
            raise LinkageError(f"slider name {self.name!r} must be an identifier", piece=self.name)
        where = f"slider '{self.name}'"
        for key in ("point", "guide", "through", "to", "moving", "variable"):
            value = getattr(self, key)
            if value is not None and (not isinstance(value, str) or not value):
                raise LinkageError(f"{where}: {key} must be a name, not {value!r}", piece=value)
        if self.variable is not None and not _IDENT.match(self.variable):
            raise LinkageError(f"{where}: variable {self.variable!r} must be an identifier",
                               piece=self.variable)
        if (self.to is None) == (self.direction is None):
            raise LinkageError(f"{where}: give the line by a second point (to) or a direction, "
                               "exactly one of them", piece=self.name)
        if self.direction is not None:
            d = self.direction
            if isinstance(d, (str, bytes)) or not hasattr(d, "__len__") or len(d) != 2:
                raise LinkageError(f"{where}: direction must be two coordinates [dx, dy], not "
                                   f"{d!r}", piece=d)
            object.__setattr__(self, "direction", (_coordinate(d[0], where + ", direction x"),
                                                   _coordinate(d[1], where + ", direction y")))
        if not isinstance(self.locked, bool):
            raise LinkageError(f"{where}: locked must be true or false, not {self.locked!r}",
                               piece=self.locked)
        st = self.stroke
        if isinstance(st, (str, bytes)) or not hasattr(st, "__len__") or len(st) != 2:
            raise LinkageError(f"{where}: stroke must be a pair (low, high), not {st!r}", piece=st)
        lo, hi = (None if v is None else exact_number(v, f"{where}, stroke") for v in st)
        if lo is not None and hi is not None and not lo < hi:
            raise LinkageError(f"{where}: empty stroke, low {lo} is not below high {hi}",
                               piece=st)
        object.__setattr__(self, "stroke", (lo, hi))

    @property
    def line(self):
        """``(through, to)`` or ``(through, direction)``."""
        return (self.through, self.to if self.to is not None else self.direction)

    @property
    def displacement(self):
        """Name of the displacement variable."""
        return self.variable or f"s_{self.name}"
