"""The planar four-bar linkage, plug-in ``four-bar``.

Geometry
--------
Ground ``O C`` on the x-axis (``O`` at the origin, length ``ground``), crank ``O P``
(``crank``) at ``O``, coupler ``P Q`` (``coupler``), rocker ``C Q`` (``rocker``) at ``C``.
Coordinates: the crank and coupler angles ``theta_crank``, ``theta_coupler`` (from the
positive x-axis, anticlockwise); the rocker is the distance equation
``|Q - C|**2 = rocker**2``.  Defaults 4, 2, 4, 2: a parallelogram linkage.

Motion modes (the algebraic components over Q with real points)
---------------------------------------------------------------
Writing ``a, b, c, d`` for ground, crank, coupler, rocker:

========================== ============================================================
linkage                    modes (ids in this order)
========================== ============================================================
parallelogram ``a=c, b=d`` 1 parallelogram (coupler parallel to the ground),
                           2 anti-parallelogram; they meet at the two folded positions
rhombus ``a=b=c=d``        1 parallelogram, 2 folded crank (``P = C``: the crank lies on
                           the ground, the coupler on the rocker), 3 folded rocker
                           (``Q = O``)
kite ``a=b, c=d``          1 kite (symmetric about the diagonal ``O Q``), 2 folded crank
kite ``a=d, b=c``          1 kite (symmetric about the diagonal ``P C``), 2 folded rocker
any other                  1 general (the configuration curve is irreducible)
========================== ============================================================

Each mode is named by :meth:`FourBar.name_mode` from the characteristics the analysis
computes on it (chain shape, coincident points, the kite's diagonal symmetry reported by
:func:`kite_axes`), never from its position in a list.

Circuits (real assembly branches)
---------------------------------
A mode is an algebraic object; a *circuit* is a connected component of its real points.
A generic Grashof linkage (``s + l < p + q``) has one algebraic mode but two circuits; a
non-Grashof one has one circuit.  The report keeps them apart: the modes in ``modes``,
the circuits in a separate ``circuits`` section (and JSON key), with the Grashof
classification in ``grashof``.  Circuits are counted by :func:`real_circuits`: the real
points over a fine grid of crank angles (roots of the trig polynomial in the coupler
angle), joined between neighbouring crank angles (turning points join the two roots that
meet; the grid is refined where the root count jumps by more than two).

Examples
--------
>>> s = FourBar().build()
>>> s.coordinates, len(s.equations)
(('theta_crank', 'theta_coupler'), 1)
>>> float(abs(s.residuals({"theta_crank": 1.0, "theta_coupler": 0.0})[0])) < 1e-12
True
>>> linkage_type(4, 2, 4, 2), grashof(4, 2, 4, 2)["type"]
('parallelogram', 'change point')
>>> grashof(5, 2, 4, "7/2")["type"]
'crank-rocker'
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, fields

import numpy as np
import sympy as sp

from ..base import LinkagePlugin, MechanismSystem, numeric_function, system_from_linkage
from ..errors import ParameterError
from ..model import Link, Linkage, exact_number

__all__ = ["FourBar", "FourBarSystem", "four_bar_linkage", "linkage_type", "grashof",
           "kite_axes", "real_circuits", "MODE_KINDS"]

#: Mode kinds in id order, by linkage type (see the module docstring).
MODE_KINDS = {
    "rhombus": ("parallelogram", "folded crank", "folded rocker"),
    "parallelogram": ("parallelogram", "anti-parallelogram"),
    "kite OQ": ("kite", "folded crank"),
    "kite PC": ("kite", "folded rocker"),
    "generic": ("general",),
}
_X, _Y = "theta_crank", "theta_coupler"


def four_bar_linkage(ground=4, crank=2, coupler=4, rocker=2):
    """The four-bar as a :class:`~mechanisms.model.Linkage` with a ground frame.

    Examples
    --------
    >>> four_bar_linkage().generic_dof()
    1
    """
    return Linkage("four-bar", [
        Link("ground", {"O": (0, 0), "C": ("ground", 0)}),
        Link("crank", {"O": (0, 0), "P": ("crank", 0)}),
        Link("coupler", {"P": (0, 0), "Q": ("coupler", 0)}),
        Link("rocker", {"C": (0, 0), "Q": ("rocker", 0)})],
        frame={"ground": "ground"},
        parameters={"ground": ground, "crank": crank, "coupler": coupler, "rocker": rocker})


def linkage_type(ground, crank, coupler, rocker):
    """``"rhombus"``, ``"parallelogram"``, ``"kite OQ"``, ``"kite PC"`` or ``"generic"``.

    Examples
    --------
    >>> [linkage_type(*x) for x in ((3, 3, 3, 3), (5, 5, 2, 2), (5, 2, 2, 5), (5, 2, 4, 3))]
    ['rhombus', 'kite OQ', 'kite PC', 'generic']
    """
    a, b, c, d = (exact_number(v) for v in (ground, crank, coupler, rocker))
    if a == b == c == d:
        return "rhombus"
    if a == c and b == d:
        return "parallelogram"
    if a == b and c == d:
        return "kite OQ"
    if a == d and b == c:
        return "kite PC"
    return "generic"


def grashof(ground, crank, coupler, rocker):
    """Grashof classification from the link lengths.

    Returns
    -------
    dict
        ``type``: ``"crank-rocker"``, ``"double-crank"``, ``"rocker-crank"``,
        ``"double-rocker"`` (Grashof, ``s + l < p + q``, named by the shortest link:
        crank, ground, rocker, coupler), ``"change point"`` (``s + l = p + q``),
        ``"triple-rocker"`` (non-Grashof) or ``"not assemblable"`` (``l > s + p + q``);
        ``condition``: the comparison as text; ``shortest``, ``longest``: link names;
        ``expected_circuits``: 2 for a strict Grashof linkage, else 1 (0 if not
        assemblable; ``None`` for a change point, whose circuits meet at a singular point).

    Examples
    --------
    >>> grashof(5, 2, 4, 4)["condition"]
    's + l = 7 < p + q = 8'
    """
    names = ("ground", "crank", "coupler", "rocker")
    vals = dict(zip(names, (exact_number(v) for v in (ground, crank, coupler, rocker))))
    order = sorted(names, key=lambda n: (vals[n], names.index(n)))
    s, l = vals[order[0]], vals[order[-1]]
    p_q = sum(vals.values()) - s - l
    rel = "<" if s + l < p_q else ("=" if s + l == p_q else ">")
    if l > sum(vals.values()) - l:
        kind, circuits = "not assemblable", 0
    elif rel == "<":
        kind = {"crank": "crank-rocker", "ground": "double-crank", "rocker": "rocker-crank",
                "coupler": "double-rocker"}[order[0]]
        circuits = 2
    elif rel == "=":
        kind, circuits = "change point", None
    else:
        kind, circuits = "triple-rocker", 1
    return {"type": kind, "condition": f"s + l = {s + l} {rel} p + q = {p_q}",
            "shortest": order[0], "longest": order[-1], "expected_circuits": circuits}


def kite_axes(system, coords, rtol=1e-7):
    """Characteristic hook: the diagonals of ``O P Q C`` about which it is symmetric.

    Returns ``{"kite": "axis OQ"}`` when the reflection in line ``O Q`` swaps ``P`` and
    ``C`` (``P != C``), ``{"kite": "axis PC"}`` for the reflection in ``P C`` swapping
    ``O`` and ``Q``, else ``{}``.

    Examples
    --------
    >>> s = FourBar().build(ground=5, crank=5, coupler=2, rocker=2)
    >>> x = {"theta_crank": 0.4, "theta_coupler": 0.0}
    >>> import math; q = s.positions(x)
    >>> x["theta_coupler"] = math.atan2(*(np.array([5, 0]) - q["P"])[::-1]) + math.acos(
    ...     np.hypot(*(np.array([5, 0]) - q["P"])) / 4)
    >>> kite_axes(s, x)
    {'kite': 'axis OQ'}
    """
    pos = system.positions(coords)
    # the configuration's size (not at least 1): the same axes in any unit of length
    scale = max([float(np.hypot(*p)) for p in pos.values()], default=0.0) or 1.0
    tol = rtol * scale

    def mirror(p, a, b):
        d = b - a
        n2 = d @ d
        if n2 < tol * tol:
            return None
        t = (p - a) @ d / n2
        foot = a + t * d
        return 2 * foot - p

    out = {}
    for (a, b), (p, q) in ((("O", "Q"), ("P", "C")), (("P", "C"), ("O", "Q"))):
        if np.hypot(*(pos[p] - pos[q])) < tol:
            continue
        img = mirror(pos[p], pos[a], pos[b])
        if img is not None and np.hypot(*(img - pos[q])) < tol:
            out["kite"] = f"axis {a}{b}"
    return out


@dataclass(frozen=True)
class FourBarSystem(MechanismSystem):
    """A four-bar :class:`~mechanisms.base.MechanismSystem` whose report has two more sections.

    ``grashof`` (the classification from the lengths) and ``circuits`` (the real assembly
    branches of every 1-DOF mode, from :func:`real_circuits`).
    """

    def report_sections(self, report):
        """The ``grashof`` and ``circuits`` sections of an analysis report."""
        from ..analysis import Section
        p = self.parameter_dict
        g = grashof(p["ground"], p["crank"], p["coupler"], p["rocker"])
        gtext = (f"{g['type']} ({g['condition']}; shortest link {g['shortest']}, longest "
                 f"{g['longest']})")
        circuits = []
        for mode in report.modes:
            if mode.dof != 1:
                continue
            for c in real_circuits(self, mode):
                circuits.append({"id": len(circuits) + 1, "mode": mode.id, **c})
        lines = []
        for c in circuits:
            crank = c["crank"] if isinstance(c["crank"], str) else (
                f"{c['crank'][0]:.4f} .. {c['crank'][1]:.4f}")
            rocker = c["rocker"] if isinstance(c["rocker"], str) else (
                f"{c['rocker'][0]:.4f} .. {c['rocker'][1]:.4f}")
            lines.append(f"circuit {c['id']} of mode {c['mode']}: crank {crank}; rocker {rocker}")
        # a rigid component (real points isolated) has no circuit to count: say what it is
        per_mode = {m.id: "rigid" if m.real_dimension == 0 else
                    sum(1 for c in circuits if c["mode"] == m.id) for m in report.modes}
        summary = ", ".join(f"mode {k}: {v}" for k, v in per_mode.items())
        text = "\n".join([f"{len(circuits)} real circuit(s) ({summary}); the algebraic modes "
                          "are in Table 1"] + lines)
        return [Section("grashof", "Grashof classification", g, gtext),
                Section("circuits", "Real assembly branches (circuits)", circuits, text)]


# -- circuits -------------------------------------------------------------------------------

def _roots_in_y(gfun, gdeg, x, tol=1e-7):
    """Real roots ``y`` in (-pi, pi] of the generator ``gfun(x, y)`` (a trig poly of degree
    ``gdeg`` in ``y``): Fourier coefficients from ``2 gdeg + 1`` samples, roots of
    ``z**gdeg g`` on the unit circle.  ``None`` when ``g(x, .)`` vanishes identically."""
    n = gdeg
    m = 2 * n + 1
    ys = 2 * math.pi * np.arange(m) / m
    vals = np.array([gfun([x, y])[0] for y in ys])
    coef = np.fft.fft(vals) / m                      # coef[k] ~ z**k, k mod m
    scale = max(1.0, float(np.max(np.abs(vals))))
    laurent = np.array([coef[k % m] for k in range(-n, n + 1)])   # z**-n .. z**n
    if np.max(np.abs(laurent)) < 1e-12 * scale:
        return None
    poly = laurent[::-1]                             # highest power first
    while len(poly) > 1 and abs(poly[0]) < 1e-14 * scale:
        poly = poly[1:]
    roots = np.roots(poly) if len(poly) > 1 else np.array([])
    out = []
    for z in roots:
        if abs(abs(z) - 1) < max(tol, 1e-4):
            y = float(np.angle(z))
            out.append(y)
    return out


def _refine(fun, jac, x, y):
    """Newton on ``y`` alone (``x`` fixed): a few steps on the first generator."""
    for _ in range(8):
        f = fun([x, y])[0]
        d = jac([x, y])[0][1]
        if abs(d) < 1e-14:
            break
        step = f / d
        y -= step
        if abs(step) < 1e-13:
            break
    return y


def _cdist(a, b):
    d = abs(a - b) % (2 * math.pi)
    return min(d, 2 * math.pi - d)


def _match(ys, zs):
    """Best one-to-one matching (total circular distance) of two equally long root lists."""
    if not ys:
        return []
    if len(ys) > 6:        # sort-based cyclic matching for long lists
        best = min(range(len(zs)), key=lambda s: sum(_cdist(ys[i], zs[(i + s) % len(zs)])
                                                     for i in range(len(ys))))
        return [(i, (i + best) % len(zs)) for i in range(len(ys))]
    perm = min(itertools.permutations(range(len(zs))),
               key=lambda p: sum(_cdist(ys[i], zs[p[i]]) for i in range(len(ys))))
    return list(enumerate(perm))


class _UnionFind:
    def __init__(self):
        self.parent = {}

    def find(self, a):
        self.parent.setdefault(a, a)
        while self.parent[a] != a:
            self.parent[a] = self.parent[self.parent[a]]
            a = self.parent[a]
        return a

    def union(self, a, b):
        self.parent[self.find(a)] = self.find(b)


def _circle_range(values, full_tol):
    """``"full rotation"`` or ``[lo, hi]`` (radians, lo may exceed pi when it wraps)."""
    v = np.sort(np.mod(np.asarray(values) + math.pi, 2 * math.pi) - math.pi)
    if len(v) == 0:
        return []
    gaps = np.diff(np.concatenate([v, [v[0] + 2 * math.pi]]))
    k = int(np.argmax(gaps))
    if gaps[k] <= full_tol:
        return "full rotation"
    lo, hi = v[(k + 1) % len(v)], v[k]
    if hi < lo:
        hi += 2 * math.pi
    return [round(float(lo), 4), round(float(hi), 4)]


def real_circuits(system, mode, grid=720, max_depth=6):
    """Connected components of the real points of a 1-DOF mode of a two-angle system.

    Parameters
    ----------
    system : MechanismSystem
        With exactly two coordinates, both angles (``theta_crank``, ``theta_coupler``).
    mode : mechanisms.analysis.Mode
        A 1-DOF mode (its ``ideal`` and ``generators`` are used).
    grid : int
        Crank angles sampled on the circle (refined where roots appear or vanish in
        numbers other than two).
    max_depth : int
        Bisection depth of the refinement.

    Returns
    -------
    list of dict
        One per circuit: ``crank`` and ``rocker`` (``"full rotation"`` or ``[lo, hi]`` in
        radians), ``sample_configuration`` and ``points`` (grid points on it).
    """
    if len(system.coordinates) != 2 or system.variables:
        raise ValueError(f"real_circuits needs a system in two angles, not "
                         f"{system.coordinates}")
    gens = [g for g in mode.ideal.trig_generators() if not g.is_constant]
    xname, yname = system.coordinates
    by_y = sorted((g for g in gens if g.degree(yname) > 0), key=lambda g: g.degree(yname))
    rocker = _rocker_angle_fn(system)
    if not by_y:                  # x is constant along the mode: vertical circles
        proj = mode.ideal.projection([xname])
        xs = [s[xname] for s in proj.real_solutions()]
        out = []
        for x in xs:
            ys = np.linspace(-math.pi, math.pi, 73)[:-1]
            rk = [rocker([x, y]) for y in ys]
            out.append({"crank": [round(float(x), 4), round(float(x), 4)],
                        "rocker": _circle_range(rk, 0.2),
                        "sample_configuration": {xname: float(x), yname: 0.0},
                        "points": len(ys)})
        return out
    g0 = by_y[0]
    others = [numeric_function([g.to_sympy()], system.angles, ()) for g in by_y[1:]]
    gsym = g0.to_sympy()
    fun = numeric_function([gsym], system.angles, ())
    jac_expr = [[sp.diff(gsym, sp.Symbol(n)) for n in system.angles]]
    jfun = numeric_function(jac_expr[0], system.angles, ())
    jac = lambda v: [jfun(v)]
    deg = g0.degree(yname)

    def roots(x):
        ys = _roots_in_y(fun, deg, x)
        if ys is None:
            return None
        ys = [_refine(fun, jac, x, y) for y in ys]
        keep = []
        for y in ys:
            if any(abs(h([x, y])[0]) > 1e-6 * max(1.0, float(np.max(np.abs(jfun([x, y])))))
                   for h in others):
                continue
            y = float(np.mod(y + math.pi, 2 * math.pi) - math.pi)
            if all(_cdist(y, z) > 1e-9 for z in keep):
                keep.append(y)
        return sorted(keep)

    xs = list(np.linspace(-math.pi, math.pi, grid + 1)[:-1] + math.pi / grid * 0.37)
    samples = []
    for x in xs:
        r = roots(x)
        if r is None:                       # g(x, .) == 0: nudge the sample
            x += 1e-3 * 2 * math.pi / grid
            r = roots(x) or []
        samples.append((x, r))
    uf = _UnionFind()
    nodes = {(k, j): (x, y) for k, (x, ys) in enumerate(samples) for j, y in enumerate(ys)}
    values = dict(nodes)          # grid and refinement nodes -> (x, y)
    edges = []
    for node in nodes:
        uf.find(node)

    def join(a, b):
        uf.union(a, b)
        edges.append((a, b))

    def connect(ka, a, kb, b, depth):
        """Join the roots ``a = (x, ys)`` of node ``ka`` with those of ``kb``."""
        (xa, ya), (xb, yb) = a, b
        if len(ya) == len(yb):
            for i, j in _match(ya, yb):
                join(_key(ka, i), _key(kb, j))
            return
        more, fewer, km, kf = (ya, yb, ka, kb) if len(ya) > len(yb) else (yb, ya, kb, ka)
        diff = len(more) - len(fewer)
        if (diff == 2 or depth >= max_depth) and diff % 2 == 0:
            # turning points in between: the closest pairs on the side with more roots meet
            rest = list(range(len(more)))
            for _ in range(diff // 2):
                i, j = min(itertools.combinations(rest, 2),
                           key=lambda p: _cdist(more[p[0]], more[p[1]]))
                join(_key(km, i), _key(km, j))
                rest.remove(i)
                rest.remove(j)
            for i, j in _match(fewer, [more[r] for r in rest]):
                join(_key(kf, i), _key(km, rest[j]))
            return
        if depth >= max_depth:             # odd jump (tangency): join each to its nearest
            for i, y in enumerate(fewer):
                j = min(range(len(more)), key=lambda r: _cdist(y, more[r]))
                join(_key(kf, i), _key(km, j))
            return
        xm = 0.5 * (xa + xb)
        ym = roots(xm) or []
        kmid = ("mid", ka, kb, depth)
        for j, y in enumerate(ym):
            uf.find(_key(kmid, j))
            values[_key(kmid, j)] = (xm, y)
        connect(ka, (xa, ya), kmid, (xm, ym), depth + 1)
        connect(kmid, (xm, ym), kb, (xb, yb), depth + 1)

    for k in range(len(samples)):
        k2 = (k + 1) % len(samples)
        xa, ya = samples[k]
        xb, yb = samples[k2]
        if k2 == 0:
            xb += 2 * math.pi
        connect(k, (xa, ya), k2, (xb, yb), 0)
    groups, jumps = {}, {}
    for node, (x, y) in nodes.items():
        groups.setdefault(uf.find(node), []).append((x, y))
    rk_of = {}
    for a, b in edges:           # largest rocker step between joined points, per circuit
        for n in (a, b):
            if n not in rk_of:
                rk_of[n] = rocker(values[n])
        root = uf.find(a)
        jumps[root] = max(jumps.get(root, 0.0), _cdist(rk_of[a], rk_of[b]))
    out = []
    step = 2 * math.pi / grid
    for root, pts in sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[1][0])):
        arr = np.array(pts)
        rk = [rocker(p) for p in arr]
        mid = arr[len(arr) // 2]
        out.append({"crank": _circle_range(arr[:, 0], 2.5 * step),
                    "rocker": _circle_range(rk, 1.5 * jumps.get(root, 0.0) + 1e-3),
                    "sample_configuration": {xname: float(mid[0]), yname: float(mid[1])},
                    "points": len(pts)})
    return out


def _key(k, j):
    return (k, j)


def _rocker_angle_fn(system):
    pts = dict(system.points)
    if "Q" in pts and "C" in pts:
        f = numeric_function([pts["Q"][0] - pts["C"][0], pts["Q"][1] - pts["C"][1]],
                             system.angles, system.variables)
        return lambda v: float(math.atan2(*f(v)[::-1]))
    return lambda v: 0.0


class FourBar(LinkagePlugin):
    """Four-bar with link lengths ``ground``, ``crank``, ``coupler``, ``rocker``.

    Modes are named and numbered by :meth:`name_mode` (see the module docstring); the
    report adds the ``grashof`` and ``circuits`` sections.
    """

    name = "four-bar"
    description = ("planar four-bar linkage (ground, crank, coupler, rocker lengths): modes "
                   "and real circuits")
    parameters = {"ground": 4, "crank": 2, "coupler": 4, "rocker": 2}

    def build(self, **params):
        """The system in ``theta_crank, theta_coupler``.

        Raises
        ------
        ParameterError
            For a non-positive length, or lengths that cannot be assembled (the longest
            link longer than the three others together).
        """
        p = self.resolve(params)
        if min(p.values()) <= 0:
            raise ParameterError(f"four-bar: link lengths must be positive, got "
                                 f"{ {k: str(v) for k, v in p.items()} }", piece=p)
        if grashof(**p)["type"] == "not assemblable":
            raise ParameterError(f"four-bar: the longest link is longer than the three others "
                                 f"together, the linkage cannot be assembled "
                                 f"({ {k: str(v) for k, v in p.items()} })", piece=p)
        kinds = MODE_KINDS[linkage_type(**p)]
        namer = lambda mode: self.name_mode(mode, kinds)
        base = system_from_linkage(four_bar_linkage(**p), distances=True, mode_namer=namer,
                                   characteristic_hook=kite_axes,
                                   description=self.description)
        return FourBarSystem(**{f.name: getattr(base, f.name) for f in fields(base)})

    def name_mode(self, mode, kinds=None):
        """``(id, name)`` of a mode from its computed characteristics.

        Parameters
        ----------
        mode : dict
            ``dof``, ``characteristics`` (``chains``, ``coincident``, ``kite``) and
            ``inactive_joints`` as computed by the analysis.
        kinds : sequence of str, optional
            Mode kinds of this linkage in id order (:data:`MODE_KINDS`); the id is the
            position of the recognised kind in it (``None`` when absent).

        Examples
        --------
        >>> FourBar().name_mode({"dof": 1, "characteristics": {"chains": {"O-P-Q-C":
        ...     "anti-parallelogram"}, "coincident": [("C", "P")]}}, MODE_KINDS["rhombus"])
        (2, 'folded crank')
        """
        chars = mode.get("characteristics", {})
        pairs = {frozenset(p) for p in chars.get("coincident", ())}
        shapes = set(chars.get("chains", {}).values())
        if mode.get("dof") != 1:
            return None, None
        if frozenset(("P", "C")) in pairs:
            kind = "folded crank"
        elif frozenset(("O", "Q")) in pairs:
            kind = "folded rocker"
        elif shapes == {"parallelogram"}:
            kind = "parallelogram"
        elif shapes == {"anti-parallelogram"}:
            kind = "anti-parallelogram"
        elif chars.get("kite"):
            kind = "kite"
        else:
            kind = "general"
        kinds = tuple(kinds or ())
        return (kinds.index(kind) + 1 if kind in kinds else None), kind
