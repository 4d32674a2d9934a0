"""Loop-closure equations of a :class:`~mechanisms.model.Linkage` (revolute and prismatic joints).

Each placed link ``k`` gets an orientation angle ``theta_k`` (or a plug-in's own angle
expression, see ``angle_map``); a link locked to its guide by a slider takes the guide's
angle.  A point ``q`` of link ``k`` placed from its point ``p`` is at
``P_p + R(theta_k) (q_local - p_local)``.  Links are placed from the frame along a
spanning tree whose edges are shared points (revolute joints) and sliders: a slider places
its moving point at ``A + s R(theta_guide) d`` (``A`` the guide's point on the line, ``d``
the line's local direction, ``s`` the slider's displacement variable), or its guide from the
moving point.  A joint reached twice gives two closure equations (x and y); a slider
that is not an edge of the tree gives the two equations ``P - A - s R d``.

Joints (:class:`JointSpec`): each pair of links at a shared point (kind ``"R"``, its
relative angle); each slider (kind ``"P"``, its displacement) and, when not locked, the
turning of its moving link on the guide (kind ``"R"``, named ``<slider>_R``).

Examples
--------
An offset slider-crank: crank ``O-P`` of length 1, coupler ``P-B`` of length 2, ``B`` on the
ground's line ``y = 1/2``:

>>> from mechanisms.model import Link, Linkage
>>> from mechanisms.parts import Slider
>>> sc = Linkage("slider-crank", [Link("ground", {"O": (0, 0), "E": (0, "1/2")}),
...     Link("crank", {"O": (0, 0), "P": (1, 0)}), Link("coupler", {"P": (0, 0), "B": (2, 0)})],
...     frame={"ground": "ground"},
...     sliders=[Slider("piston", point="B", guide="ground", through="E", direction=(1, 0))])
>>> con = sc.constraints()
>>> con.angles, con.variables
(('theta_crank', 'theta_coupler'), ('s_piston',))
>>> con.equations
(-s_piston + 2*cos(theta_coupler) + cos(theta_crank), 2*sin(theta_coupler) + sin(theta_crank) - 1/2)
>>> [(j.name, j.kind) for j in con.joints]
[('O', 'R'), ('P', 'R'), ('piston', 'P'), ('piston_R', 'R')]
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import sympy as sp
from trigfactor import DEFAULT_LIMITS

from .errors import LinkageError, LinkageSizeError
from .parts import _SAFE_EXPR, GroundFrame, _read

__all__ = ["JointSpec", "LoopConstraints", "build_constraints", "locked_groups"]


@dataclass(frozen=True)
class JointSpec:
    """Relative motion of ``links[1]`` with respect to ``links[0]`` at joint ``name``.

    A revolute entry (``kind`` ``"R"``) holds the relative angle's ``cos`` and ``sin``; a
    prismatic one (``kind`` ``"P"``) holds the slider's displacement in ``cos`` and ``0`` in
    ``sin``, so that every joint gives two functions in the same arrays.  All are
    polynomial sympy expressions in the coordinates.
    """

    name: str
    links: tuple
    cos: sp.Expr
    sin: sp.Expr
    kind: str = "R"


@dataclass(frozen=True)
class LoopConstraints:
    """Loop-closure equations of a linkage and the expressions derived with them.

    Attributes
    ----------
    angles, variables : tuple of str
        Coordinate names (angles enter through cos/sin only; the variables are the
        floating frame's ``L`` and the sliders' displacements).
    equations : tuple of sympy.Expr
        Trig polynomials that vanish on every configuration.
    inequalities : tuple of sympy.Expr
        Expressions that are positive on admissible configurations.
    points : tuple of (str, (Expr, Expr))
        World position of every point.
    links : tuple of (str, tuple of str)
        Every link with its point names (for drawing).
    joints : tuple of JointSpec
        Relative angle of each pair of links meeting at a joint, then the sliders.
    distance_links : tuple of str
        Binary links turned into distance equations.
    guides : tuple of (str, str, (Expr, Expr), (Expr, Expr), bool)
        Each slider's name, moving point, world point of its line (displacement 0), world
        direction and whether it is locked (for drawing).
    """

    angles: tuple
    variables: tuple
    equations: tuple
    inequalities: tuple
    points: tuple
    links: tuple
    joints: tuple
    distance_links: tuple
    guides: tuple = ()


def build_constraints(lk, distances, angle_map, angle_order, substitute):
    """The :class:`LoopConstraints` of a validated linkage (see :meth:`Linkage.constraints`)."""
    by_name = {k.name: k for k in lk.links}
    owners = lk.point_links()
    subs = lk.parameter_values() if substitute else {}
    # (subs only where a parameter occurs: most local coordinates are plain numbers)
    loc = {(k.name, p): tuple(_substituted(c, subs) for c in xy)
           for k in lk.links for p, xy in k.points}
    frame = lk.frame
    sliders = lk.sliders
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
    disp = {s.name: sp.Symbol(s.displacement) for s in sliders}
    variables += tuple(s.displacement for s in sliders)
    for s in sliders:
        lo, hi = s.stroke
        inequalities += tuple(e for e in ((disp[s.name] - lo) if lo is not None else None,
                                          (hi - disp[s.name]) if hi is not None else None)
                              if e is not None)
    # which binary links become distance equations (a slider's links keep their angle: the
    # slider's equations need the guide's direction and place the moving link's point)
    on_slider = {s.guide for s in sliders} | {s.moving for s in sliders}
    candidates = [k.name for k in lk.links if distances and k.name not in fixed_links
                  and k.name not in angle_map and k.name not in on_slider
                  and len(k.points) == 2 and all(len(owners[p]) > 1 or p in fixed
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
    thetas = _angles(tree, by_name, angle_map, sliders, fixed_links)
    _check_own_angles(thetas, locked_groups(sliders))
    dirs = {name: _dir(t) for name, t in thetas.items()}
    for name in fixed_links:
        dirs[name] = (sp.Integer(1), sp.Integer(0))
    local_dir = {s.name: _local_direction(s, loc, subs) for s in sliders}

    def line(s):
        """World point (displacement 0) and world direction of a slider's line."""
        (c, sn), (dx, dy) = dirs[s.guide], local_dir[s.name]
        return pos[s.through], (sp.expand(c * dx - sn * dy), sp.expand(sn * dx + c * dy))

    pos = dict(fixed)
    equations = []
    tree_sliders = set()
    for name, (base, via) in tree.items():
        c, s = dirs[name]
        bx, by = loc[(name, base)]
        if via is None:
            px, py = pos[base]
        else:
            tree_sliders.add(via.name)
            if via.moving == name:        # the moving point on the placed guide's line
                (ax, ay), (ux, uy) = line(via)
                px, py = ax + disp[via.name] * ux, ay + disp[via.name] * uy
            else:                         # the guide (this link) from the placed moving point
                dx, dy = local_dir[via.name]
                ux, uy = c * dx - s * dy, s * dx + c * dy
                px, py = (pos[via.point][0] - disp[via.name] * ux,
                          pos[via.point][1] - disp[via.name] * uy)
        for p in by_name[name].point_names:
            qx, qy = loc[(name, p)]
            dx, dy = qx - bx, qy - by
            new = (sp.expand(px + c * dx - s * dy), sp.expand(py + s * dx + c * dy))
            if p in pos:
                if p != base:         # (a base placed by a slider is never placed before)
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
    guides = []
    for sl in sliders:
        (ax, ay), (ux, uy) = line(sl)
        if sl.name not in tree_sliders:
            equations += [sp.expand(pos[sl.point][0] - ax - disp[sl.name] * ux),
                          sp.expand(pos[sl.point][1] - ay - disp[sl.name] * uy)]
        guides.append((sl.name, sl.point, (ax, ay), (ux, uy), sl.locked))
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
            joints.append(_relative(p if len(ks) == 2 else f"{p}:{other}", ks[0], other, dirs))
    for sl in sliders:
        joints.append(JointSpec(sl.name, (sl.guide, sl.moving), disp[sl.name], sp.Integer(0), "P"))
        if not sl.locked:
            joints.append(_relative(f"{sl.name}_R", sl.guide, sl.moving, dirs))
    return LoopConstraints(
        angles=tuple(angle_order), variables=variables, equations=tuple(equations),
        inequalities=inequalities,
        points=_unique_points(lk, pos),
        links=tuple((k.name, k.point_names) for k in lk.links),
        joints=tuple(joints), distance_links=tuple(converted), guides=tuple(guides))


def _relative(name, first, second, dirs):
    (c1, s1), (c2, s2) = dirs[first], dirs[second]
    return JointSpec(name, (first, second), sp.expand(c1 * c2 + s1 * s2),
                     sp.expand(c1 * s2 - s1 * c2))


def locked_groups(sliders):
    """``{link: group}``: links joined by locked sliders turn together (one angle per group).

    Examples
    --------
    >>> from mechanisms.parts import Slider
    >>> g = locked_groups([Slider("a", point="P", guide="k", through="O", to="X", locked=True,
    ...                           moving="m"), Slider("b", point="Q", guide="m", through="O",
    ...                                               to="X", locked=True, moving="n")])
    >>> g["k"] == g["m"] == g["n"]
    True
    """
    parent = {}

    def find(a):
        while parent.setdefault(a, a) != a:
            a = parent[a]
        return a

    for sl in sliders:
        if sl.locked:
            parent[find(sl.guide)] = find(sl.moving)
    return {link: find(link) for link in parent}


def _angles(tree, by_name, angle_map, sliders, fixed_links):
    """Each placed link's angle.  Links of a locked group share one: 0 when the group holds
    a fixed link, else its member's ``angle_map`` entry, else ``theta_<guide>`` of the
    group's first guide that moves with no other link (the moving links follow their guides).
    """
    groups = locked_groups(sliders)
    shared = {groups[k]: sp.Integer(0) for k in fixed_links if k in groups}
    for name in groups:
        if name in angle_map and groups[name] not in shared:
            shared[groups[name]] = _link_angle(by_name[name], angle_map)
    movers = {sl.moving for sl in sliders if sl.locked}
    for name in by_name:               # the links' order: the first free guide names the angle
        g = groups.get(name)
        if g is not None and g not in shared and name not in movers:
            shared[g] = _link_angle(by_name[name], angle_map)
    thetas = {}
    for name in tree:
        g = groups.get(name)
        if g is None:
            thetas[name] = _link_angle(by_name[name], angle_map)
        else:                          # (a cycle of locks has no free guide: its first link)
            thetas[name] = shared.setdefault(g, _link_angle(by_name[name], angle_map))
    return thetas

def _local_direction(sl, loc, subs):
    """The line's direction in the guide's local frame (parameters substituted)."""
    if sl.to is not None:
        (ax, ay), (bx, by) = loc[(sl.guide, sl.through)], loc[(sl.guide, sl.to)]
        return sp.expand(bx - ax), sp.expand(by - ay)
    return tuple(_substituted(c, subs) for c in sl.direction)


def _propagate(lk, fixed, fixed_links, skip):
    """Spanning tree ``{link: (base point, slider or None)}`` in placement order, placed points.

    A link is placed from a point shared with a placed link when it has one, else by a
    slider whose other link is placed.
    """
    placed = set(fixed)
    done = set(fixed_links)
    tree = {}
    pending = [k for k in lk.links if k.name not in fixed_links and k.name not in skip]
    progress = True
    while pending and progress:
        progress = False
        for link in list(pending):
            base = next((p for p in link.point_names if p in placed), None)
            via = None
            if base is None:
                for sl in lk.sliders:
                    if sl.moving == link.name and sl.guide in done:
                        base, via = sl.point, sl
                        break
                    if sl.guide == link.name and sl.moving in done:
                        base, via = sl.through, sl
                        break
            if base is not None:
                tree[link.name] = (base, via)
                placed.update(link.point_names)
                done.add(link.name)
                pending.remove(link)
                progress = True
    if pending:
        raise LinkageError(f"linkage '{lk.name}' is disconnected: link(s) "
                           f"{', '.join(k.name for k in pending)} cannot be placed from the frame",
                           piece=[k.name for k in pending])
    return placed, tree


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


def _check_own_angles(thetas, groups):
    """Refuse one angle given to two links: it would tie their orientations silently.  Links
    of one locked slider group share their angle by design (``groups``: link -> group)."""
    owner = {}
    for name, t in thetas.items():
        for sym in sorted(t.free_symbols, key=str):
            if sym in owner and (groups.get(owner[sym]) is None
                                 or groups.get(owner[sym]) != groups.get(name)):
                raise LinkageError(
                    f"angle '{sym}' is given to links '{owner[sym]}' and '{name}'; each link needs "
                    "its own angle (two links are parallel only by the geometry, not by a name)",
                    piece=str(sym))
            owner[sym] = name


def _dir(theta):
    c, s = sp.expand_trig(sp.cos(theta)), sp.expand_trig(sp.sin(theta))
    return sp.expand(c), sp.expand(s)


def _substituted(c, subs):
    c = sp.sympify(c, strict=True)      # numbers and sympy objects only: never text
    # parameter symbols -> exact numbers: replaced all at once and the tree rebuilt
    # (xreplace), the expression subs gives without its per-key search and sorting
    return c.xreplace(subs) if subs and c.free_symbols else c


def _reduce_circle(expr, angles):
    """Replace ``sin(a)**2`` by ``1 - cos(a)**2`` for every angle symbol ``a``.

    Each power ``sin(a)**k`` (``k >= 2``) of the expanded expression becomes
    ``sin(a)**(k % 2) * (1 - cos(a)**2)**(k // 2)`` and the result is expanded again:
    the canonical expanded form of the same polynomial as reading it term by term in
    the generators ``cos(a), sin(a)`` (a sympy ``Poly``, whose domain construction was
    most of the cost of building a linkage), so the same expression.

    >>> a, L = sp.symbols("a L")
    >>> _reduce_circle(L * sp.sin(a)**3 + sp.sin(a)**2 * sp.cos(a) + sp.sin(2 * a)**2, {a})
    -L*sin(a)*cos(a)**2 + L*sin(a) + sin(2*a)**2 - cos(a)**3 + cos(a)
    """
    expr = sp.expand(expr)
    names = set(angles)
    powers = {}
    for p in expr.atoms(sp.Pow):
        base, k = p.args
        if (isinstance(base, sp.sin) and base.args[0] in names and k.is_Integer
                and int(k) >= 2):
            a = base.args[0]
            powers[p] = base ** (int(k) % 2) * (1 - sp.cos(a) ** 2) ** (int(k) // 2)
    if not powers:
        return expr        # no power of a sine: the expanded polynomial is already the answer
    return sp.expand(expr.xreplace(powers))


def _unique_points(lk, pos):
    out, seen = [], set()
    for k in lk.links:
        for p in k.point_names:
            if p not in seen:
                seen.add(p)
                out.append((p, pos[p]))
    return tuple(out)
