"""Geometric characteristics of linkage configurations and motion modes.

Everything here is generic: it works from a :class:`~mechanisms.base.MechanismSystem`
(points, links, joints, frame points) and a configuration.

* 4R sub-chains (four joints, consecutive ones on a common link, four distinct links) are
  detected by :func:`four_bar_loops` and classified by :func:`chain_shape` as
  ``parallelogram``, ``anti-parallelogram``, ``folded`` (all four joints collinear, the
  common limit of both) or ``general``.
* Symmetries (:func:`find_symmetries`) relative to the frame points ``O``, ``X``:
  ``line`` (reflection in line OX), ``bisector`` (reflection in the perpendicular bisector
  of OX) and ``half-turn`` (rotation by pi about the midpoint of OX).  A symmetry holds when
  the isometry maps every point onto a point and every link onto a link.
* Coincident points (:func:`coincident_pairs`), e.g. two sub-chains lying on each other.
* Inactive joints (:func:`inactive_joints`): joints whose relative angle has zero derivative
  along every tangent direction of the motion mode.

Each characteristic found numerically also has an exact polynomial form
(:func:`chain_conditions`, :func:`symmetry_conditions`, :func:`coincidence_conditions`)
that the analysis checks with ``TrigIdeal.contains`` on the whole component.

Tolerances: lengths are compared with ``rtol * scale`` where ``scale`` is the largest
distance of a point from the origin, so no test depends on the unit of length (scaling
the linkage by ``10**6`` or ``10**-6`` gives the same characteristics).

Examples
--------
>>> import numpy as np
>>> pts = {"P1": np.array([0., 0.]), "P2": np.array([2., 0.]),
...        "P3": np.array([3., 1.]), "P4": np.array([1., 1.])}
>>> chain_shape(pts, ("P1", "P2", "P3", "P4"))
'parallelogram'
>>> pts["P4"] = np.array([-1., 1.]); pts["P3"] = np.array([3., 1.])
>>> chain_shape(pts, ("P1", "P3", "P2", "P4"))
'anti-parallelogram'
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Mapping

import numpy as np
import sympy as sp

__all__ = [
    "SYMMETRY_KINDS",
    "four_bar_loops",
    "chain_shape",
    "chain_conditions",
    "chain_polynomials",
    "find_symmetries",
    "symmetry_conditions",
    "coincident_pairs",
    "coincidence_conditions",
    "joint_angles",
    "parallel_links",
    "inactive_joints",
    "configuration_characteristics",
    "describe",
]

SYMMETRY_KINDS = ("line", "bisector", "half-turn")


def _scale(positions):
    # numpy's hypot of the whole column: the same values as point by point (math.hypot
    # may differ in the last bit)
    arr = np.array(list(positions.values()), float).reshape(-1, 2)
    big = max(np.hypot(arr[:, 0], arr[:, 1]).tolist(), default=0.0)
    return big if big > 0 else 1.0     # every point at the origin: any unit will do


def four_bar_loops(system):
    """4R sub-chains of a system: tuples of four joints in cyclic order.

    Consecutive joints share a link, the four links are distinct, and every joint is on
    two or more links.  Each loop is reported once, starting from its smallest rotation
    in the order of :attr:`MechanismSystem.points`.

    Examples
    --------
    >>> from mechanisms.linkages.eight_link import EightLink
    >>> four_bar_loops(EightLink().build())
    (('A11', 'B11', 'B12', 'A12'), ('A21', 'B21', 'B22', 'A22'))
    """
    if system.chains:
        return tuple(tuple(c) for c in system.chains)
    order = [p for p, _ in system.points]
    owners = {}
    for link, pts in system.links:
        for p in pts:
            owners.setdefault(p, set()).add(link)
    joints = [p for p in order if len(owners.get(p, ())) > 1]
    found, seen = [], set()
    for cyc in itertools.permutations(joints, 4):
        if cyc[0] != min(cyc, key=order.index):
            continue
        links = []
        for a, b in zip(cyc, cyc[1:] + cyc[:1]):
            common = sorted(owners[a] & owners[b])
            if not common:
                break
            links.append(common[0])
        else:
            key = frozenset(cyc)
            if len(set(links)) == 4 and key not in seen:
                seen.add(key)
                found.append(cyc)
    return tuple(found)


def chain_shape(positions, chain, rtol=1e-7, *, scale=None):
    """Shape of a closed 4R chain at a configuration.

    Parameters
    ----------
    positions : dict of str -> numpy.ndarray
    chain : tuple of four point names, in cyclic order
    rtol : float
        Relative tolerance (times the configuration's size).
    scale : float, optional
        The configuration's size (``_scale(positions)``), when the caller has it.

    Returns
    -------
    str
        ``"parallelogram"``, ``"anti-parallelogram"``, ``"folded"`` or ``"general"``.
    """
    # coordinates as Python floats: the same IEEE operations as on numpy's 2-vectors
    # (component by component), without the small-array overhead; hypot stays numpy's
    (x1, y1), (x2, y2), (x3, y3), (x4, y4) = (
        [float(v) for v in np.asarray(positions[n], float)] for n in chain)
    scale = _scale(positions) if scale is None else scale
    tol = rtol * scale
    sides = [(x2 - x1, y2 - y1), (x3 - x2, y3 - y2), (x4 - x3, y4 - y3), (x1 - x4, y1 - y4)]
    cross = lambda u, v: u[0] * v[1] - u[1] * v[0]
    lengths = [np.hypot(*s) for s in sides]
    collinear = all(abs(cross(sides[0], s)) < tol * max(tol, lengths[0]) for s in sides[1:])
    if collinear and min(lengths) > tol:
        return "folded"
    if np.hypot(x1 - x2 + x3 - x4, y1 - y2 + y3 - y4) < tol:
        return "parallelogram"
    equal = abs(lengths[0] - lengths[2]) < tol and abs(lengths[1] - lengths[3]) < tol
    if equal and abs(cross((x3 - x1, y3 - y1), (x4 - x2, y4 - y2))) < tol * scale:
        return "anti-parallelogram"
    return "general"


def chain_conditions(system, chain, shape):
    """Exact polynomial conditions (sympy) that define ``shape`` for ``chain``.

    ``parallelogram``: both coordinates of ``P1 - P2 + P3 - P4``; ``anti-parallelogram``:
    the cross product of ``P3 - P1`` and ``P4 - P2`` (with equal opposite sides, which the
    analysis assumes from the link lengths); ``folded``: the three cross products of the
    sides with the first side.  Other shapes: ``[]``.
    """
    pts = system.point_expressions()
    return [sp.expand(e) for e in chain_polynomials([pts[n] for n in chain], shape)]


def chain_polynomials(points, shape):
    """The conditions of :func:`chain_conditions` from the chain's four points ``(x, y)``,
    in whatever arithmetic their coordinates have (sympy expressions, ring elements).

    >>> chain_polynomials([(0, 0), (1, 0), (1, 1), (0, 1)], "parallelogram")   # a square
    [0, 0]
    >>> chain_polynomials([(0, 0), (1, 0), (2, 1), (0, 1)], "parallelogram")
    [1, 0]
    """
    p1, p2, p3, p4 = points
    sub = lambda u, v: (u[0] - v[0], u[1] - v[1])
    cross = lambda u, v: u[0] * v[1] - u[1] * v[0]
    if shape == "parallelogram":
        return [p1[i] - p2[i] + p3[i] - p4[i] for i in (0, 1)]
    if shape == "anti-parallelogram":
        return [cross(sub(p3, p1), sub(p4, p2))]
    if shape == "folded":
        s1 = sub(p2, p1)
        return [cross(s1, sub(p3, p2)), cross(s1, sub(p4, p3))]
    return []


def _isometry(kind, o, x):
    """``(matrix, vector)`` with ``q = M p + v`` (numpy or sympy entries)."""
    d = (x[0] - o[0], x[1] - o[1])
    mid = ((o[0] + x[0]) / 2, (o[1] + x[1]) / 2)
    n2 = d[0] ** 2 + d[1] ** 2
    refl = ((d[0] ** 2 - d[1] ** 2) / n2, 2 * d[0] * d[1] / n2)
    if kind == "line":
        m = ((refl[0], refl[1]), (refl[1], -refl[0]))
        anchor = o
    elif kind == "bisector":
        m = ((-refl[0], -refl[1]), (-refl[1], refl[0]))
        anchor = mid
    elif kind == "half-turn":
        m = ((-1, 0), (0, -1))
        anchor = mid
    else:
        raise ValueError(f"symmetry kind must be one of {SYMMETRY_KINDS}, not {kind!r}")
    v = (anchor[0] - m[0][0] * anchor[0] - m[0][1] * anchor[1],
         anchor[1] - m[1][0] * anchor[0] - m[1][1] * anchor[1])
    return m, v


def _apply(m, v, p):
    return (m[0][0] * p[0] + m[0][1] * p[1] + v[0], m[1][0] * p[0] + m[1][1] * p[1] + v[1])


def find_symmetries(system, positions, rtol=1e-7, *, scale=None, points=None):
    """Symmetries of a configuration relative to the frame points.

    ``points``, optional: the positions as an array (rows in the order of
    :attr:`MechanismSystem.points`), when the caller has it.

    Returns
    -------
    dict
        ``{kind: {point: image point}}`` for each kind in :data:`SYMMETRY_KINDS` that holds.
    """
    if len(system.frame_points) < 2:
        return {}
    o, x = (positions[n] for n in system.frame_points[:2])
    scale = _scale(positions) if scale is None else scale
    if np.hypot(*(x - o)) < rtol * scale:
        return {}
    names = [p for p, _ in system.points]
    arr = np.array([positions[n] for n in names]) if points is None else points
    tol = rtol * scale
    link_sets = None
    out = {}
    for kind in SYMMETRY_KINDS:
        m, v = _isometry(kind, o, x)
        m = np.array(m, float)
        images = arr @ m.T + np.array(v, float)
        # distances of every image to every point at once (row i: image of point i),
        # elementwise the same differences and hypot as one image at a time
        near = np.hypot(arr[None, :, 0] - images[:, None, 0],
                        arr[None, :, 1] - images[:, None, 1]) < tol
        if not near.any(axis=1).all():
            continue           # a point with no image near it: _match would find no candidate
        if link_sets is None:
            link_sets = {frozenset(pts) for _, pts in system.links}
        cands = [[] for _ in names]
        for r, c in zip(*(k.tolist() for k in np.nonzero(near))):   # row-major: c ascending
            cands[r].append(c)
        perm = _match(names, cands, link_sets)
        if perm is not None:
            out[kind] = perm
    return out


def _match(names, cands, link_sets):
    if any(not c for c in cands):
        return None
    n = len(names)
    for choice in itertools.islice(itertools.product(*cands), 4096):
        if len(set(choice)) != n:
            continue
        perm = {names[i]: names[j] for i, j in enumerate(choice)}
        if all(frozenset(perm[p] for p in s) in link_sets for s in link_sets):
            return perm
    return None


def symmetry_conditions(system, kind, perm):
    """Exact conditions (numerators of ``sigma(P_j) - P_perm(j)``) for a symmetry."""
    pts = system.point_expressions()
    o, x = (pts[n] for n in system.frame_points[:2])
    m, v = _isometry(kind, o, x)
    out = []
    for p, q in perm.items():
        img = _apply(m, v, pts[p])
        for i in (0, 1):
            num = sp.numer(sp.together(sp.expand(img[i] - pts[q][i])))
            num = sp.expand(num)
            if num != 0:
                out.append(num)
    return out


def coincident_pairs(system, positions, rtol=1e-7, *, scale=None, points=None):
    """Pairs of distinct points at the same position, in point order.

    ``points`` as in :func:`find_symmetries`."""
    names = [p for p, _ in system.points]
    tol = rtol * (_scale(positions) if scale is None else scale)
    if len(names) < 2:
        return []
    arr = np.array([positions[n] for n in names], float) if points is None else points
    # all pairs i < j in the order of itertools.combinations, in one hypot call
    i, j = _pairs(len(names))
    close = np.hypot(arr[i, 0] - arr[j, 0], arr[i, 1] - arr[j, 1]) < tol
    return [(names[a], names[b]) for a, b in zip(i[close].tolist(), j[close].tolist())]


def coincidence_conditions(system, pair):
    """Exact conditions ``P_a - P_b`` (both coordinates)."""
    pts = system.point_expressions()
    a, b = pair
    return [e for e in (sp.expand(pts[a][i] - pts[b][i]) for i in (0, 1)) if e != 0]


def joint_angles(system, coords):
    """Relative angle (radians, in (-pi, pi]) of each joint entry; a slider's displacement."""
    vals = {}
    fn = system._joint_fn
    flat = fn(system.vector(coords) if isinstance(coords, dict) else coords)
    for i, j in enumerate(system.joints):
        vals[j.name] = (float(flat[2 * i]) if getattr(j, "kind", "R") == "P"
                        else float(np.arctan2(flat[2 * i + 1], flat[2 * i])))
    return vals


def inactive_joints(system, coords, tangents, rtol=1e-7, joints=None, scaled=False):
    """Joints whose relative angle (a slider's displacement) is stationary along every tangent.

    Parameters
    ----------
    system : MechanismSystem
    coords : dict or numpy.ndarray
        A smooth point of the motion mode.
    tangents : numpy.ndarray
        Columns spanning the tangent space of the mode at ``coords`` (in coordinate order).
    rtol : float
        A joint is inactive when the derivative of its relative angle along every unit
        tangent is below ``rtol`` (radians per unit step).
    joints : TrigFunctions, optional
        The joints' ``(cos, sin)`` compiled from the engine's ring
        (:class:`~mechanisms.numerics.TrigFunctions`, values and Jacobian), as the analysis
        builds them once; default: the system's own (sympy-compiled) functions.
    scaled : bool
        The tangents have unit length in scaled coordinates (variables divided by the
        configuration's length scale, as :func:`~mechanisms.numerics.tangent_space` with
        ``scales`` returns them): used as they are, so the test does not depend on the
        unit of length.  Default: each is normalised in the coordinates themselves.

    Returns
    -------
    list of str
        Joint names (for joints of more than two links: ``"P:link"``).
    """
    x = system.vector(coords) if isinstance(coords, dict) else np.asarray(coords, float)
    if joints is None:
        grads = system._joint_grad_fn(x)      # (2 * njoints, ncoords)
        vals = system._joint_fn(x)
    else:
        grads, vals = joints.jacobian(x), joints(x)
    t = np.asarray(tangents, float).reshape(len(x), -1)
    if t.size == 0:
        return [j.name for j in system.joints]
    if not scaled:
        t = t / np.linalg.norm(t, axis=0)
    # every joint's derivatives along every tangent at once: rows of d(cos), d(sin)
    g = np.asarray(grads, float) @ t
    vals = np.asarray(vals, float)
    # d(theta) = c ds - s dc for theta = atan2(s, c), c^2 + s^2 = 1
    dtheta = vals[0::2, None] * g[1::2] - vals[1::2, None] * g[0::2]
    # every revolute joint's largest rate at once (a maximum is exact: the same test)
    still = (np.max(np.abs(dtheta), axis=1) < rtol).tolist()
    length = None
    out = []
    for i, j in enumerate(system.joints):
        if getattr(j, "kind", "R") == "P":
            row = g[2 * i]                  # a slider: its displacement is stationary
            if scaled:                      # a length: relative to the configuration's size
                if length is None:
                    from .numerics import length_scale
                    length = length_scale(system, x)
                row = row / length
            if np.max(np.abs(row)) < rtol:
                out.append(j.name)
        elif still[i]:
            out.append(j.name)
    return out


@functools.lru_cache(maxsize=64)
def _pairs(n):
    """``np.triu_indices(n, 1)`` (a pure function of ``n``, memoised; read-only arrays)."""
    i, j = np.triu_indices(n, 1)
    i.flags.writeable = j.flags.writeable = False
    return i, j


def _all_collinear(pos, rtol, points=None):
    pts = np.array(list(pos.values())) if points is None else points
    sv = np.linalg.svd(pts - pts.mean(axis=0), compute_uv=False)
    return bool(sv[0] > 0 and sv[-1] < rtol * sv[0])


def parallel_links(system, positions, rtol=1e-7):
    """Binary links parallel to the frame line (``AB``) at a configuration.

    The link that carries both frame points (a ground link) is not reported.
    """
    o, x = (positions[n] for n in system.frame_points[:2])
    d = x - o
    frame = set(system.frame_points[:2])
    links = [(name, pts) for name, pts in system.links if len(pts) == 2 and not frame <= set(pts)]
    if not links:
        return []
    # every link at once: elementwise the same products, differences and hypot as one
    # link at a time
    v = np.array([positions[b] - positions[a] for _, (a, b) in links], float)
    cross = np.abs(d[0] * v[:, 1] - d[1] * v[:, 0])
    # relative to both lengths (not at least 1): the same answer in any unit
    near = cross < rtol * np.hypot(*d) * np.hypot(v[:, 0], v[:, 1])
    return [name for (name, _), ok in zip(links, near.tolist()) if ok]


def configuration_characteristics(system, coords, rtol=1e-7):
    """Chain shapes, symmetries and coincident points at one configuration.

    Returns
    -------
    dict
        ``{"chains": {"A11-B11-B12-A12": shape, ...}, "symmetries": {kind: perm},
        "coincident": [(a, b), ...]}`` plus whatever the system's characteristic hook adds.
    """
    x = system.vector(coords) if isinstance(coords, Mapping) else coords
    # the positions once, as one array (rows in point order) and as the dict of its rows
    arr = np.asarray(system._position_fn(x), float).reshape(-1, 2)
    pos = {name: arr[i] for i, (name, _) in enumerate(system.points)}
    scale = _scale(pos)          # the configuration's size, computed once for every test
    out = {
        "chains": {"-".join(c): chain_shape(pos, c, rtol, scale=scale)
                   for c in four_bar_loops(system)},
        "symmetries": find_symmetries(system, pos, rtol, scale=scale, points=arr),
        "coincident": coincident_pairs(system, pos, rtol, scale=scale, points=arr),
    }
    collinear = _all_collinear(pos, rtol, points=arr)
    if collinear:
        out["collinear"] = True
    elif len(system.frame_points) >= 2:
        par = parallel_links(system, pos, rtol)
        if par:
            out["parallel"] = par
    if system.characteristic_hook is not None:
        out.update(system.characteristic_hook(system, coords))
    return out


_SYM_TEXT = {"line": "symmetric about line {o}{x}",
             "bisector": "symmetric about the perpendicular bisector of {o}{x}",
             "half-turn": "rotationally symmetric about the midpoint of {o}{x}"}


def describe(system, chars):
    """One-line human description of characteristics (as built by the analysis).

    Examples
    --------
    >>> from mechanisms.linkages.eight_link import EightLink
    >>> describe(EightLink().build(), {"chains": {"A11-B11-B12-A12": "parallelogram",
    ...          "A21-B21-B22-A22": "parallelogram"}, "symmetries": {}, "coincident": []})
    'both 4R sub-chains A11B11B12A12 and A21B21B22A22 are parallelograms'
    """
    parts = []
    chains = chars.get("chains", {})
    shapes = set(chains.values())
    names = [c.replace("-", "") for c in chains]
    if len(chains) > 1 and len(shapes) == 1:
        shape = shapes.pop()
        word = "both" if len(chains) == 2 else "all"
        plural = {"parallelogram": "parallelograms", "anti-parallelogram": "anti-parallelograms",
                  "folded": "folded", "general": "general quadrilaterals"}[shape]
        parts.append(f"{word} 4R sub-chains {' and '.join(names)} are {plural}")
    else:
        art = lambda s: "" if s == "folded" else ("an " if s[0] in "aeiou" else "a ")
        parts += [f"4R sub-chain {n} is {art(s)}{s}" for n, s in zip(names, chains.values())]
    pairs = chars.get("coincident", [])
    if pairs:
        parts.append("coincident points " + ", ".join(f"{a}={b}" for a, b in pairs))
    o, x = (system.frame_points + ("O", "X"))[:2]
    if chars.get("collinear"):
        parts.append("all joints collinear")
    if chars.get("parallel"):
        parts.append(f"links {', '.join(chars['parallel'])} parallel to {o}{x}")
    for kind in SYMMETRY_KINDS:
        if kind in chars.get("symmetries", {}):
            parts.append(_SYM_TEXT[kind].format(o=o, x=x))
    for key, val in chars.items():
        if key not in ("chains", "symmetries", "coincident", "exact", "collinear",
                       "parallel") and val:
            parts.append(f"{key}: {val}")
    return "; ".join(parts) if parts else "no special geometry"
