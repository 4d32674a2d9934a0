"""Planar linkages with revolute and prismatic joints, and their loop-closure equations.

A :class:`Link` is a rigid body with named points in exact local coordinates.  A point
name shared by two or more links is a revolute joint; a :class:`Slider` moves a point
of one link along a line of another (a prismatic joint).  A :class:`Linkage` joins links,
sliders, a frame and exact parameter values; :meth:`Linkage.constraints` turns it into trig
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
along a spanning tree; a joint reached twice gives two closure equations (x and y).  A
slider's displacement is an ordinary variable (``s_<slider>``); its line gives two
equations, or places a link of the tree (:mod:`mechanisms.loops`).  With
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

from dataclasses import dataclass, replace
from typing import Mapping

import sympy as sp

from .errors import LinkageError
from .loops import JointSpec, LoopConstraints, _substituted, build_constraints, locked_groups
from .parts import _IDENT, FloatingFrame, GroundFrame, Link, Slider, _frame, exact_number

__all__ = [
    "Link",
    "GroundFrame",
    "FloatingFrame",
    "Slider",
    "Linkage",
    "JointSpec",
    "LoopConstraints",
    "exact_number",
]


@dataclass(frozen=True)
class Linkage:
    """A planar linkage with revolute joints and sliders.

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
    sliders : sequence of Slider, optional
        Prismatic joints; each one's ``moving`` link is filled in when the point is on
        one link besides the guide.

    Raises
    ------
    LinkageError
        Naming the entry: unknown link in the frame, a dangling point where a joint was
        meant, disconnected links, a rigid or over-determined structure, unknown parameters,
        a slider naming an unknown link or point, a line on its moving point's own link or
        given by two coincident points (or a zero direction).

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
    sliders: tuple = ()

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
        object.__setattr__(self, "sliders", self._resolve_sliders(tuple(self.sliders)))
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
            slid = sum((s.guide == link.name) + (s.moving == link.name) for s in self.sliders)
            if len(joints) + slid < 2:
                lonely = [p for p in link.point_names if p not in joints]
                raise LinkageError(
                    f"link '{link.name}' is attached by {len(joints) + slid} joint(s) "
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

    def _is_frame_point(self, p):
        return isinstance(self.frame, FloatingFrame) and p in (self.frame.origin, self.frame.x_axis)

    def _check_lengths(self):
        """A link whose points all coincide (at the parameter values) has zero length."""
        subs = self.parameter_values()

        def same(a, b):
            d = _substituted(a, subs) - _substituted(b, subs)
            return d == 0 or (d.free_symbols and sp.cancel(d) == 0)

        # a slider's line points are references on its guide, not joints: the guide may
        # carry one at its pivot (the slider-crank's line through the crank pivot)
        refs = {(s.guide, p) for s in self.sliders for p in (s.through, s.to) if p is not None}
        for link in self.links:
            points = [(p, xy) for p, xy in link.points if (link.name, p) not in refs]
            if len(points) < 2:
                continue
            fx, fy = first = points[0][1]
            if all(same(x, fx) and same(y, fy) for _, (x, y) in points[1:]):
                first = [_substituted(c, subs) for c in first]
                raise LinkageError(
                    f"link '{link.name}' has zero length: its points "
                    f"{', '.join(link.point_names)} are all at ({first[0]}, {first[1]})",
                    piece=link.name)

    def _check_connected(self, owners):
        start = (self.frame.link if isinstance(self.frame, GroundFrame)
                 else owners[self.frame.origin][0])
        seen, todo = {start}, [start]
        by_name = {k.name: k for k in self.links}
        while todo:
            link = by_name[todo.pop()]
            near = [o for p in link.point_names for o in owners[p]]
            near += [o for s in self.sliders for o in (s.guide, s.moving) if link.name in
                     (s.guide, s.moving)]
            for other in near:
                if other not in seen:
                    seen.add(other)
                    todo.append(other)
        missing = [k.name for k in self.links if k.name not in seen]
        if missing:
            raise LinkageError(f"linkage '{self.name}' is disconnected: link(s) "
                               f"{', '.join(missing)} share no joint or slider with the frame's "
                               "part",
                               piece=missing)

    # -- sliders --------------------------------------------------------------------------
    def _resolve_sliders(self, sliders):
        """Check every slider against the links; fill in its moving link."""
        by_name = {k.name: k for k in self.links}
        owners = self.point_links()
        seen, out = set(), []
        for s in sliders:
            if not isinstance(s, Slider):
                raise LinkageError(f"linkage '{self.name}': {s!r} is not a Slider", piece=s)
            where = f"slider '{s.name}'"
            if s.name in seen:
                raise LinkageError(f"{where} defined twice", piece=s.name)
            seen.add(s.name)
            if s.name in owners and len(owners[s.name]) > 1:
                raise LinkageError(f"{where}: the name is already a revolute joint's",
                                   piece=s.name)
            if s.guide not in by_name:
                raise LinkageError(f"{where}: guide: unknown link '{s.guide}' (links: "
                                   f"{', '.join(by_name)})", piece=s.guide)
            guide = by_name[s.guide]
            for key in ("through", "to"):
                p = getattr(s, key)
                if p is not None and p not in guide.point_names:
                    raise LinkageError(f"{where}: {key}: '{p}' is not a point of the guide "
                                       f"'{s.guide}' (points: {', '.join(guide.point_names)})",
                                       piece=p)
            if s.point not in owners:
                raise LinkageError(f"{where}: point: unknown point '{s.point}'", piece=s.point)
            if s.point in guide.point_names:
                raise LinkageError(f"{where}: the moving point '{s.point}' is on the guide "
                                   f"'{s.guide}' itself; the line must be on another link",
                                   piece=s.point)
            holders = [k for k in owners[s.point] if k != s.guide]
            moving = s.moving
            if moving is not None:
                if moving not in by_name:
                    raise LinkageError(f"{where}: moving: unknown link '{moving}' (links: "
                                       f"{', '.join(by_name)})", piece=moving)
                if moving not in holders:
                    raise LinkageError(f"{where}: moving: link '{moving}' has no point "
                                       f"'{s.point}'", piece=moving)
            elif len(holders) == 1 or not s.locked:
                moving = holders[0]
            else:
                raise LinkageError(f"{where}: point '{s.point}' is on links "
                                   f"{', '.join(holders)}: name the locked one (moving)",
                                   piece=s.point)
            self._check_line(s)
            out.append(replace(s, moving=moving))
        names = [p for p, _ in self.parameters]
        if isinstance(self.frame, FloatingFrame):
            names.append(self.frame.variable)
        for s in out:
            if s.displacement in names or not _IDENT.match(s.displacement):
                raise LinkageError(f"slider '{s.name}': variable '{s.displacement}' is already "
                                   "a parameter's or another variable's name", piece=s.displacement)
            names.append(s.displacement)
        return tuple(out)

    def _check_line(self, s):
        """The line's direction must not vanish at the parameter values."""
        subs = self.parameter_values()
        guide = next(k for k in self.links if k.name == s.guide)
        if s.to is not None:
            a, b = guide.local(s.through), guide.local(s.to)
            d = tuple(sp.sympify(q - p, strict=True).subs(subs) for p, q in zip(a, b))
            what = f"line through '{s.through}' and '{s.to}': two coincident points"
        else:
            d = tuple(sp.sympify(c, strict=True).subs(subs) for c in s.direction)
            what = f"direction ({s.direction[0]}, {s.direction[1]}) is zero"
        if all(sp.expand(c) == 0 for c in d):
            raise LinkageError(f"slider '{s.name}': {what}", piece=s.name)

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
        """Grübler-Kutzbach count ``3(n - 1) - 2 j - c`` (ground) or ``3n - 3 - 2 j - c``.

        A joint shared by ``k`` links counts as ``k - 1`` revolute joints; ``c`` counts
        the sliders' constraints, 2 for a locked slider (a P pair), 1 for a pin in a slot.
        """
        n = len(self.links)
        j = sum(len(ks) - 1 for _, ks in self.joints())
        c = sum(2 if s.locked else 1 for s in self.sliders)
        return (3 * (n - 1) if isinstance(self.frame, GroundFrame) else 3 * n - 3) - 2 * j - c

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
        angle_map = dict(angle_map or {})
        groups = locked_groups(self.sliders)
        fixed = self.frame.link if isinstance(self.frame, GroundFrame) else None
        for name in angle_map:
            same = [k for k in groups if k != name and groups.get(name) == groups[k]]
            if same and (fixed in same or any(k in angle_map for k in same)):
                raise LinkageError(f"angle_map['{name}']: the link turns with "
                                   f"{', '.join(same)} (locked sliders): one angle for them "
                                   "all, and none for links locked to the ground", piece=name)
        return build_constraints(self, distances, angle_map, angles, substitute)
