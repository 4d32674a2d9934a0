"""Planar linkages with revolute joints, and their loop-closure equations.

A :class:`Link` is a rigid body with named points in exact local coordinates.  A point
name shared by two or more links is a revolute joint.  A :class:`Linkage` joins links,
a frame and exact parameter values; :meth:`Linkage.constraints` turns it into trig
polynomial equations (sympy expressions in ``cos``/``sin`` of link angles and in ordinary
variables) ready for ``TrigRing.parse``.

Frames
------
* :class:`GroundFrame` -- one link is fixed, its local frame is the world frame.
* :class:`FloatingFrame` -- no link is fixed; joint ``origin`` sits at ``(0, 0)`` and joint
  ``x_axis`` at ``(X, 0)`` with ``X`` an ordinary variable (``L`` by default) and ``X > 0``,
  as ``A`` and ``B`` in the 8-link paper.

Coordinates
-----------
Each placed link ``k`` gets an orientation angle ``theta_k`` (or a plug-in's own angle
expression, see ``angle_map``).  A point ``q`` of link ``k`` placed from its point ``p``
is at ``P_p + R(theta_k) (q_local - p_local)``.  Positions are propagated from the frame
along a spanning tree; a joint reached twice gives two closure equations (x and y).  With
``distances=True``, binary links whose two joints are placed by the other links become
distance equations ``|P_p - P_q|**2 - d**2`` (the paper's Eq. (1) before division).

Examples
--------
A four-bar (ground 4, crank 2, coupler 4, rocker 2):

>>> fb = Linkage("four-bar", [
...     Link("ground", {"O": (0, 0), "C": ("a", 0)}),
...     Link("crank", {"O": (0, 0), "P": ("b", 0)}),
...     Link("coupler", {"P": (0, 0), "Q": ("c", 0)}),
...     Link("rocker", {"C": (0, 0), "Q": ("d", 0)})],
...     frame={"ground": "ground"}, parameters={"a": 4, "b": 2, "c": 4, "d": 2})
>>> fb.generic_dof()
1
>>> con = fb.constraints(distances=True)
>>> con.angles, con.distance_links
(('theta_crank', 'theta_coupler'), ('rocker',))
>>> con.equations[0]
16*sin(theta_coupler)*sin(theta_crank) + 16*cos(theta_coupler)*cos(theta_crank) - 32*cos(theta_coupler) - 16*cos(theta_crank) + 32
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from fractions import Fraction
from math import isfinite
from typing import Mapping

import sympy as sp

from trigfactor import DEFAULT_LIMITS, decimal_value, parse_text
from trigfactor.errors import SizeLimitError, TrigFactorError

from .errors import LinkageError, LinkageSizeError

__all__ = [
    "Link",
    "GroundFrame",
    "FloatingFrame",
    "Linkage",
    "JointSpec",
    "LoopConstraints",
    "exact_number",
]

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
class JointSpec:
    """Relative angle of ``links[1]`` with respect to ``links[0]`` at joint ``name``.

    ``cos`` and ``sin`` are polynomial sympy expressions in the coordinates.
    """

    name: str
    links: tuple
    cos: sp.Expr
    sin: sp.Expr


@dataclass(frozen=True)
class LoopConstraints:
    """Loop-closure equations of a linkage and the expressions derived with them.

    Attributes
    ----------
    angles, variables : tuple of str
        Coordinate names (angles enter through cos/sin only).
    equations : tuple of sympy.Expr
        Trig polynomials that vanish on every configuration.
    inequalities : tuple of sympy.Expr
        Expressions that are positive on admissible configurations.
    points : tuple of (str, (Expr, Expr))
        World position of every point.
    links : tuple of (str, tuple of str)
        Every link with its point names (for drawing).
    joints : tuple of JointSpec
        Relative angle of each pair of links meeting at a joint.
    distance_links : tuple of str
        Binary links turned into distance equations.
    """

    angles: tuple
    variables: tuple
    equations: tuple
    inequalities: tuple
    points: tuple
    links: tuple
    joints: tuple
    distance_links: tuple


@dataclass(frozen=True)
class Linkage:
    """A planar linkage with revolute joints.

    Parameters
    ----------
    name : str
    links : sequence of Link
    frame : GroundFrame, FloatingFrame or dict
        ``{"ground": LINK}`` or ``{"origin": JOINT, "x_axis": JOINT}``.
    parameters : mapping, optional
        ``{name: exact value}`` for every symbol used in the coordinates.
    overconstrained : bool, optional
        Accept a generic DOF count <= 0 (a linkage mobile only by special geometry,
        such as an n-RR parallelogram).

    Raises
    ------
    LinkageError
        Naming the entry: unknown link in the frame, a dangling point where a joint was
        meant, disconnected links, a rigid or over-determined structure, unknown parameters.

    Examples
    --------
    >>> Linkage("x", [Link("g", {"O": (0, 0), "C": (1, 0)}), Link("k", {"O": (0, 0), "P": (1, 0)})],
    ...         frame={"ground": "base"})
    Traceback (most recent call last):
    ...
    mechanisms.errors.LinkageError: frame: unknown link 'base' (links: g, k)
    """

    name: str
    links: tuple
    frame: object
    parameters: tuple = ()
    overconstrained: bool = False

    def __post_init__(self):
        links = tuple(self.links)
        if not links:
            raise LinkageError(f"linkage '{self.name}': no links", piece=self.name)
        for link in links:
            if not isinstance(link, Link):
                raise LinkageError(f"linkage '{self.name}': {link!r} is not a Link", piece=link)
        names = [k.name for k in links]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise LinkageError(f"link '{dup[0]}' defined twice", piece=dup[0])
        params = self.parameters.items() if isinstance(self.parameters, Mapping) else self.parameters
        pvals = []
        for pname, value in params:
            if not isinstance(pname, str) or not _IDENT.match(pname):
                raise LinkageError(f"parameter name {pname!r} must be an identifier", piece=pname)
            pvals.append((pname, exact_number(value, f"parameter '{pname}'")))
        object.__setattr__(self, "links", links)
        object.__setattr__(self, "parameters", tuple(pvals))
        object.__setattr__(self, "frame", _frame(self.frame))
        self._validate()

    # -- validation -----------------------------------------------------------------------
    def _validate(self):
        pnames = {p for p, _ in self.parameters}
        for link in self.links:
            if len(link.points) < 2:
                raise LinkageError(f"link '{link.name}' has {len(link.points)} point(s); a link "
                                   "needs at least two", piece=link.name)
            for pt, xy in link.points:
                for axis, c in zip("xy", xy):
                    unknown = sorted(str(s) for s in c.free_symbols if str(s) not in pnames)
                    if unknown:
                        raise LinkageError(f"link '{link.name}', point '{pt}', {axis}: non-numeric "
                                           f"coordinate {c} (unknown parameter "
                                           f"'{unknown[0]}')", piece=c)
        owners = self.point_links()
        frame = self.frame
        if isinstance(frame, GroundFrame):
            if frame.link not in {k.name for k in self.links}:
                raise LinkageError(f"frame: unknown link '{frame.link}' (links: "
                                   f"{', '.join(k.name for k in self.links)})", piece=frame.link)
        else:
            for key in ("origin", "x_axis"):
                pt = getattr(frame, key)
                if pt not in owners:
                    raise LinkageError(f"frame: {key} '{pt}' is not a point of any link",
                                       piece=pt)
            if frame.origin == frame.x_axis:
                raise LinkageError("frame: origin and x_axis must be different joints",
                                   piece=frame.origin)
            if not _IDENT.match(frame.variable) or frame.variable in pnames:
                raise LinkageError(f"frame: variable name {frame.variable!r} must be an identifier "
                                   "distinct from the parameters", piece=frame.variable)
        for link in self.links:
            if isinstance(frame, GroundFrame) and link.name == frame.link:
                continue
            joints = [p for p in link.point_names if len(owners[p]) > 1 or self._is_frame_point(p)]
            if len(joints) < 2:
                lonely = [p for p in link.point_names if p not in joints]
                raise LinkageError(
                    f"link '{link.name}' is attached by {len(joints)} joint(s) "
                    f"({', '.join(joints) or 'none'}); point(s) {', '.join(lonely)} are on this "
                    "link only: a joint needs the same point name on every link it connects",
                    piece=link.name)
        self._check_connected(owners)
        self._check_lengths()
        dof = self.generic_dof()
        if dof <= 0 and not self.overconstrained:
            raise LinkageError(
                f"linkage '{self.name}': rigid or over-determined structure (generic DOF count "
                f"{dof}); set overconstrained if it is mobile by special geometry", piece=dof)

    def _check_lengths(self):
        """A link whose points all coincide (at the parameter values) has zero length."""
        subs = self.parameter_values()

        def same(a, b):
            d = _substituted(a, subs) - _substituted(b, subs)
            return d == 0 or (d.free_symbols and sp.cancel(d) == 0)

        for link in self.links:
            fx, fy = first = link.points[0][1]
            if all(same(x, fx) and same(y, fy) for _, (x, y) in link.points[1:]):
                first = [_substituted(c, subs) for c in first]
                raise LinkageError(
                    f"link '{link.name}' has zero length: its points "
                    f"{', '.join(link.point_names)} are all at ({first[0]}, {first[1]})",
                    piece=link.name)

    def _is_frame_point(self, p):
        return isinstance(self.frame, FloatingFrame) and p in (self.frame.origin, self.frame.x_axis)

    def _check_connected(self, owners):
        start = (self.frame.link if isinstance(self.frame, GroundFrame)
                 else owners[self.frame.origin][0])
        seen, todo = {start}, [start]
        by_name = {k.name: k for k in self.links}
        while todo:
            link = by_name[todo.pop()]
            for p in link.point_names:
                for other in owners[p]:
                    if other not in seen:
                        seen.add(other)
                        todo.append(other)
        missing = [k.name for k in self.links if k.name not in seen]
        if missing:
            raise LinkageError(f"linkage '{self.name}' is disconnected: link(s) "
                               f"{', '.join(missing)} share no joint with the frame's part",
                               piece=missing)

    # -- structure ------------------------------------------------------------------------
    def point_links(self):
        """``{point: (link names...)}`` for every point name."""
        out = {}
        for link in self.links:
            for p in link.point_names:
                out.setdefault(p, []).append(link.name)
        return {p: tuple(v) for p, v in out.items()}

    def joints(self):
        """``((joint, (link, link, ...)), ...)`` for points shared by two or more links."""
        return tuple((p, ks) for p, ks in self.point_links().items() if len(ks) > 1)

    def generic_dof(self):
        """Grübler-Kutzbach count ``3(n - 1) - 2 j`` (ground) or ``3n - 3 - 2 j`` (floating).

        A joint shared by ``k`` links counts as ``k - 1`` revolute joints.
        """
        n = len(self.links)
        j = sum(len(ks) - 1 for _, ks in self.joints())
        return 3 * (n - 1) - 2 * j if isinstance(self.frame, GroundFrame) else 3 * n - 3 - 2 * j

    def parameter_values(self):
        """``{Symbol: Rational}`` for substitution."""
        return {sp.Symbol(p): v for p, v in self.parameters}

    def with_parameters(self, **values):
        """A copy with some parameter values replaced (names must exist)."""
        known = dict(self.parameters)
        for k in values:
            if k not in known:
                raise LinkageError(f"linkage '{self.name}': unknown parameter '{k}' (known: "
                                   f"{', '.join(known) or 'none'})", piece=k)
        known.update(values)
        return replace(self, parameters=tuple(known.items()))

    # -- equations ------------------------------------------------------------------------
    def constraints(self, distances=False, angle_map=None, angles=None, substitute=True):
        """Loop-closure equations as trig polynomials.

        Parameters
        ----------
        distances : bool
            Turn binary links into distance equations where both joints are placed by the
            remaining links (links named in ``angle_map`` keep their angle).
        angle_map : mapping, optional
            ``{link: expression}`` giving a link's orientation in the plug-in's own angles,
            an integer combination of angle symbols plus a multiple of pi/2
            (``"pi - phi_a"``).  Other links get ``theta_<link>``.
        angles : sequence of str, optional
            Order of the angle names in the result.
        substitute : bool
            Substitute the parameter values (otherwise keep parameter symbols).

        Returns
        -------
        LoopConstraints
        """
        return _build_constraints(self, distances, dict(angle_map or {}), angles, substitute)


def _link_angle(link, angle_map):
    expr = angle_map.get(link.name)
    if expr is None:
        return sp.Symbol("theta_" + re.sub(r"\W", "_", link.name))
    if isinstance(expr, str):
        if not _SAFE_EXPR.match(expr):
            raise LinkageError(f"angle_map['{link.name}']: cannot read {expr[:80]!r}", piece=expr[:80])
        expr = _read(expr, f"angle_map['{link.name}']", "angle", names={"pi": sp.pi})
    _check_linear(link, expr)
    poly = sp.Poly(sp.expand(expr), *sorted(expr.free_symbols, key=str)) if expr.free_symbols else None
    ok = poly is not None and poly.total_degree() <= 1 and all(
        c.is_integer for m, c in poly.terms() if sum(m) == 1)
    const = expr.subs({s: 0 for s in expr.free_symbols})
    if not ok or not (2 * const / sp.pi).is_integer:
        raise LinkageError(f"angle_map['{link.name}']: {expr} must be an integer combination of "
                           "angles plus a multiple of pi/2", piece=expr)
    return expr


def _linear_terms(expr):
    """The terms of ``expr`` with constant factors distributed, never ``expand``ed: a product
    of two non-constant factors, or a power of one, stays whole (it is not linear)."""
    if isinstance(expr, sp.Add):
        return [t for a in expr.args for t in _linear_terms(a)]
    if isinstance(expr, sp.Mul):
        rest = [f for f in expr.args if f.free_symbols]
        if len(rest) == 1:
            const = sp.Mul(*[f for f in expr.args if not f.free_symbols])
            return [const * t for t in _linear_terms(rest[0])]
    return [expr]


def _check_linear(link, expr):
    """Refuse a non-linear angle expression, or a multiple past the limit, before ``expand``
    (which would multiply out ``(a + b)**1000``) and ``expand_trig`` (``cos(10**9*phi)``)."""
    limit = DEFAULT_LIMITS.max_multiple
    for term in _linear_terms(expr):
        coeff, rest = term.as_coeff_Mul()
        if isinstance(rest, sp.Symbol) and coeff.is_Rational and abs(coeff) > limit:
            raise LinkageSizeError(
                f"angle_map['{link.name}']: the multiple {coeff} of {rest} is above the limit "
                f"max_multiple = {limit} (see trigfactor.SizeLimits)", piece=str(term))
        if not (isinstance(rest, sp.Symbol) or not rest.free_symbols):
            raise LinkageError(f"angle_map['{link.name}']: {str(expr)[:80]} must be an integer "
                               "combination of angles plus a multiple of pi/2", piece=expr)


def _check_own_angles(thetas):
    """Refuse one angle given to two links: it would tie their orientations silently."""
    owner = {}
    for name, t in thetas.items():
        for sym in sorted(t.free_symbols, key=str):
            if sym in owner:
                raise LinkageError(
                    f"angle '{sym}' is given to links '{owner[sym]}' and '{name}'; each link needs "
                    "its own angle (two links are parallel only by the geometry, not by a name)",
                    piece=str(sym))
            owner[sym] = name


def _dir(theta):
    c, s = sp.expand_trig(sp.cos(theta)), sp.expand_trig(sp.sin(theta))
    return sp.expand(c), sp.expand(s)


def _build_constraints(lk, distances, angle_map, angle_order, substitute):
    by_name = {k.name: k for k in lk.links}
    owners = lk.point_links()
    subs = lk.parameter_values() if substitute else {}
    # (subs only where a parameter occurs: most local coordinates are plain numbers)
    loc = {(k.name, p): tuple(_substituted(c, subs) for c in xy)
           for k in lk.links for p, xy in k.points}
    frame = lk.frame
    fixed = {}
    if isinstance(frame, GroundFrame):
        fixed_links = {frame.link}
        for p, xy in by_name[frame.link].points:
            fixed[p] = loc[(frame.link, p)]
        variables = ()
        inequalities = ()
    else:
        fixed_links = set()
        X = sp.Symbol(frame.variable)
        fixed[frame.origin] = (sp.Integer(0), sp.Integer(0))
        fixed[frame.x_axis] = (X, sp.Integer(0))
        variables = (frame.variable,)
        inequalities = (X,)
    # which binary links become distance equations
    candidates = [k.name for k in lk.links if distances and k.name not in fixed_links
                  and k.name not in angle_map and len(k.points) == 2 and all(len(owners[p]) > 1 or p in fixed
                                                 for p in k.point_names)]
    converted = list(candidates)
    while True:
        try:
            placed, tree = _propagate(lk, fixed, fixed_links, set(converted))
        except LinkageError:
            if not converted:
                raise
            converted.pop(0)        # a link is only reachable through a binary link: keep it
            continue
        unplaced = [p for name in converted for p in by_name[name].point_names if p not in placed]
        if not unplaced:
            break
        restore = next(name for name in converted if unplaced[0] in by_name[name].point_names)
        converted.remove(restore)
    thetas = {name: _link_angle(by_name[name], angle_map) for name in tree}
    _check_own_angles(thetas)
    dirs = {name: _dir(t) for name, t in thetas.items()}
    pos = dict(fixed)
    equations = []
    for name, base in tree.items():
        c, s = dirs[name]
        bx, by = loc[(name, base)]
        px, py = pos[base]
        for p in by_name[name].point_names:
            qx, qy = loc[(name, p)]
            dx, dy = qx - bx, qy - by
            new = (sp.expand(px + c * dx - s * dy), sp.expand(py + s * dx + c * dy))
            if p in pos:
                if p != base:
                    equations += [sp.expand(new[0] - pos[p][0]), sp.expand(new[1] - pos[p][1])]
            else:
                pos[p] = new
    for name in converted:
        p, q = by_name[name].point_names
        (px, py), (qx, qy) = loc[(name, p)], loc[(name, q)]
        d2 = (qx - px) ** 2 + (qy - py) ** 2
        equations.append(sp.expand((pos[q][0] - pos[p][0]) ** 2 + (pos[q][1] - pos[p][1]) ** 2 - d2))
        v = (qx - px, qy - py)
        w = (pos[q][0] - pos[p][0], pos[q][1] - pos[p][1])
        dirs[name] = (sp.expand((v[0] * w[0] + v[1] * w[1]) / d2),
                      sp.expand((v[0] * w[1] - v[1] * w[0]) / d2))
    for name in fixed_links:
        dirs[name] = (sp.Integer(1), sp.Integer(0))
    symbols = set()
    for t in thetas.values():
        symbols |= {s for s in t.free_symbols}
    equations = [e for e in (_reduce_circle(e, symbols) for e in equations) if e != 0]
    symbols = {str(s) for s in symbols}
    if angle_order is None:
        angle_order = []
        for t in thetas.values():
            angle_order += [str(s) for s in sorted(t.free_symbols, key=str)
                            if str(s) not in angle_order]
    elif set(angle_order) != symbols:
        raise LinkageError(f"angles {tuple(angle_order)} do not match the link angles "
                           f"{tuple(sorted(symbols))}", piece=tuple(angle_order))
    joints = []
    for p, ks in lk.joints():
        for other in ks[1:]:
            (c1, s1), (c2, s2) = dirs[ks[0]], dirs[other]
            joints.append(JointSpec(p if len(ks) == 2 else f"{p}:{other}", (ks[0], other),
                                    sp.expand(c1 * c2 + s1 * s2), sp.expand(c1 * s2 - s1 * c2)))
    return LoopConstraints(
        angles=tuple(angle_order), variables=variables, equations=tuple(equations),
        inequalities=inequalities,
        points=_unique_points(lk, pos),
        links=tuple((k.name, k.point_names) for k in lk.links),
        joints=tuple(joints), distance_links=tuple(converted))


def _substituted(c, subs):
    c = sp.sympify(c, strict=True)      # numbers and sympy objects only: never text
    return c.subs(subs) if subs and c.free_symbols else c


def _reduce_circle(expr, angles):
    """Replace ``sin(a)**2`` by ``1 - cos(a)**2`` for every angle symbol ``a``."""
    expr = sp.expand(expr)
    if not any(isinstance(p.base, sp.sin) for p in expr.atoms(sp.Pow)):
        return expr        # no power of a sine: the expanded polynomial is already the answer
    gens = [f(a) for a in angles for f in (sp.cos, sp.sin)]
    gens = [g for g in gens if expr.has(g)]
    if not gens:
        return expr
    poly = sp.Poly(expr, *gens)
    out = sp.Integer(0)
    for monom, coeff in poly.terms():
        term = coeff
        for g, k in zip(gens, monom):
            if isinstance(g, sp.sin) and k >= 2:
                term *= g ** (k % 2) * (1 - sp.cos(g.args[0]) ** 2) ** (k // 2)
            else:
                term *= g ** k
        out += term
    return sp.expand(out)


def _unique_points(lk, pos):
    out, seen = [], set()
    for k in lk.links:
        for p in k.point_names:
            if p not in seen:
                seen.add(p)
                out.append((p, pos[p]))
    return tuple(out)


def _propagate(lk, fixed, fixed_links, skip):
    """Spanning tree: ``{link: base point}`` in placement order, and the placed points."""
    placed = set(fixed)
    tree = {}
    pending = [k for k in lk.links if k.name not in fixed_links and k.name not in skip]
    progress = True
    while pending and progress:
        progress = False
        for link in list(pending):
            base = next((p for p in link.point_names if p in placed), None)
            if base is not None:
                tree[link.name] = base
                placed.update(link.point_names)
                pending.remove(link)
                progress = True
    if pending:
        raise LinkageError(f"linkage '{lk.name}' is disconnected: link(s) "
                           f"{', '.join(k.name for k in pending)} cannot be placed from the frame",
                           piece=[k.name for k in pending])
    return placed, tree
