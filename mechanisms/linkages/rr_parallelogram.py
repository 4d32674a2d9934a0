"""The n-RR planar parallelogram, plug-in ``rr-parallelogram`` (Kong 2022, the seed's [42]).

Geometry
--------
Two congruent platforms with ``n`` joints each -- the fixed ``base`` ``A1 ... An`` and the
moving ``platform`` ``B1 ... Bn``, same local coordinates -- joined by ``n`` equal legs
``Ak Bk`` of length ``leg``; in the reference configuration the legs are parallel.  The
platform points are ``A1 = (0, 0)``, ``A2 = (width, 0)`` and

* ``height != 0`` (triangular platforms): ``A3 = (width/2, height)`` and, for ``n > 3``,
  further rational points of the circle through ``A1, A2, A3`` (the second intersections
  with the lines through ``A1`` of slopes ``-1/2, -1, -3/2, ...``);
* ``height = 0`` (collinear platforms): ``Ak = (width/(k - 1), 0)`` for ``k >= 3``.

Coordinates: ``theta`` (leg 1, from the x-axis) and ``phi`` (the platform's rotation);
legs 2..n are distance equations.  The Grübler count ``3 - n`` is not positive for
``n >= 3``: the linkage is mobile by its special geometry (``overconstrained``).

Modes
-----
In complex numbers, ``Bk - Ak = (w - 1) ak + t`` with ``w = exp(i phi)`` and ``|Bk - Ak| =
leg`` for every ``k``.  ``w = 1`` is the **motion mode** (1-DOF circular translation, every
4R sub-chain a parallelogram).  For ``w != 1`` the points ``ak`` must lie on a circle of
radius ``r = leg / |w - 1|`` (its centre ``-t/(w - 1)``): with collinear platforms this is
impossible, so there is no other mode; with triangular (concyclic) ones, ``r`` is the
circumradius ``r0`` and ``|2 sin(phi/2)| = leg / r0`` has two solutions ``+-phi0`` when
``leg < 2 r0``: two isolated, rigid configurations, the **structure modes** (0-DOF, every
joint inactive).  With the defaults (``width = height = 4``: ``r0 = 5/2``; ``leg = 3``),
``cos phi0 = 7/25`` and ``sin phi0 = 24/25`` are rational, so the two structure modes are
two components over Q; at other parameters they may be one component over Q holding two
real configurations -- the report's ``structure_configurations`` section lists every real
configuration of every 0-DOF mode.

Examples
--------
>>> s = RRParallelogram().build()
>>> s.coordinates, len(s.equations)
(('theta', 'phi'), 2)
>>> platform_points(3, 4, 4)
[(0, 0), (4, 0), (2, 4)]
>>> platform_points(4, 4, 0)
[(0, 0), (4, 0), (2, 0), (4/3, 0)]
>>> circumradius(4, 4), structure_angle(3, 4, 4)
(5/2, (7/25, 24/25))
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import sympy as sp

from ..base import LinkagePlugin, MechanismSystem, system_from_linkage
from ..errors import ParameterError
from ..model import Link, Linkage

__all__ = ["RRParallelogram", "RRParallelogramSystem", "rr_parallelogram_linkage",
           "platform_points", "circumradius", "structure_angle", "MAX_LEGS"]

#: Largest number of legs accepted (the equations stay small: n - 1 distance equations).
MAX_LEGS = 6


def platform_points(n, width, height):
    """Local coordinates of the ``n`` joints of a platform (see the module docstring).

    Returns
    -------
    list of (sympy.Rational, sympy.Rational)
    """
    w, h = sp.Rational(width), sp.Rational(height)
    pts = [(sp.Integer(0), sp.Integer(0)), (w, sp.Integer(0))]
    if h == 0:
        pts += [(w / (k - 1), sp.Integer(0)) for k in range(3, n + 1)]
        return pts[:n]
    kc = (h ** 2 - w ** 2 / 4) / (2 * h)              # circle x^2 + y^2 - w x - 2 kc y = 0
    pts.append((w / 2, h))
    for j in range(1, n - 2):
        m = -sp.Rational(j, 2)
        x = (w + 2 * kc * m) / (1 + m ** 2)
        pts.append((x, m * x))
    return pts[:n]


def circumradius(width, height):
    """Radius of the circle through the joints of a triangular platform (``None`` if collinear)."""
    w, h = sp.Rational(width), sp.Rational(height)
    if h == 0:
        return None
    kc = (h ** 2 - w ** 2 / 4) / (2 * h)
    return sp.sqrt(w ** 2 / 4 + kc ** 2)


def structure_angle(leg, width, height):
    """``(cos phi0, sin phi0)`` of the structure modes' platform rotation, or ``None``.

    ``2 sin(phi0/2) = leg / r0``: real when ``leg <= 2 r0`` (one configuration ``phi0 = pi``
    at equality); ``None`` for collinear platforms or longer legs.
    """
    r0 = circumradius(width, height)
    leg = sp.Rational(leg)
    if r0 is None or leg > 2 * r0:
        return None
    c = 1 - leg ** 2 / (2 * r0 ** 2)
    return sp.nsimplify(c), sp.sqrt(1 - c ** 2)


def rr_parallelogram_linkage(n=3, leg=3, width=4, height=4):
    """The n-RR parallelogram as a :class:`~mechanisms.model.Linkage` (ground = the base).

    Examples
    --------
    >>> lk = rr_parallelogram_linkage()
    >>> lk.generic_dof(), [k.name for k in lk.links]
    (0, ['base', 'leg1', 'platform', 'leg2', 'leg3'])
    """
    pts = platform_points(n, width, height)
    links = [Link("base", {f"A{k + 1}": xy for k, xy in enumerate(pts)}),
             Link("leg1", {"A1": (0, 0), "B1": ("leg", 0)}),
             Link("platform", {f"B{k + 1}": xy for k, xy in enumerate(pts)})]
    links += [Link(f"leg{k}", {f"A{k}": (0, 0), f"B{k}": ("leg", 0)}) for k in range(2, n + 1)]
    return Linkage(f"{n}-RR parallelogram", links, frame={"ground": "base"},
                   parameters={"leg": leg}, overconstrained=n >= 3)


@dataclass(frozen=True)
class RRParallelogramSystem(MechanismSystem):
    """The n-RR parallelogram's system; its report lists every real structure configuration."""

    def report_sections(self, report):
        """The ``structure_configurations`` section: real points of the 0-DOF modes."""
        from ..analysis import Section
        rows = []
        for mode in report.modes:
            if mode.dof != 0:
                continue
            for sol in mode.ideal.real_solutions(digits=10):
                conf = {n: float(sol[n]) for n in self.coordinates}
                rows.append({"mode": mode.id, "configuration": conf,
                             "platform_rotation_deg": round(math.degrees(conf["phi"]), 6)})
        text = (f"{len(rows)} rigid configuration(s) besides the motion mode"
                + "".join(f"\n  mode {r['mode']}: phi = {r['configuration']['phi']:.6f} "
                          f"({r['platform_rotation_deg']:.4f} deg), theta = "
                          f"{r['configuration']['theta']:.6f}" for r in rows))
        return [Section("structure_configurations", "Structure configurations", rows, text)]


class RRParallelogram(LinkagePlugin):
    """n-RR planar parallelogram: parameters ``n``, ``leg``, ``width``, ``height``.

    ``height = 0`` gives collinear platforms (motion mode only), ``height != 0`` triangular
    ones (the motion mode and up to two structure modes).
    """

    name = "rr-parallelogram"
    description = ("n-RR planar parallelogram (Kong 2022): motion mode and structure modes; "
                   "parameters n, leg, width, height (0: collinear platforms)")
    parameters = {"n": 3, "leg": 3, "width": 4, "height": 4}

    def build(self, **params):
        """The system in ``theta`` (leg 1) and ``phi`` (platform rotation).

        Raises
        ------
        ParameterError
            ``n`` not an integer in 2..6, or a non-positive ``leg`` or ``width``.
        """
        p = self.resolve(params)
        n = p["n"]
        if not n.is_integer or not 2 <= n <= MAX_LEGS:
            raise ParameterError(f"rr-parallelogram: n must be an integer from 2 to {MAX_LEGS}, "
                                 f"got {n}", piece=n)
        if p["leg"] <= 0 or p["width"] <= 0:
            raise ParameterError(f"rr-parallelogram: leg and width must be positive, got "
                                 f"leg={p['leg']}, width={p['width']}", piece=p)
        lk = rr_parallelogram_linkage(int(n), p["leg"], p["width"], p["height"])
        base = system_from_linkage(lk, distances=True,
                                   angle_map={"leg1": "theta", "platform": "phi"},
                                   angles=("theta", "phi"), plane=("theta", "phi"),
                                   mode_namer=self.name_mode, description=self.description)
        base = MechanismSystem(**{**{f.name: getattr(base, f.name) for f in fields(base)},
                                  "name": self.name, "parameters": tuple(p.items())})
        return RRParallelogramSystem(**{f.name: getattr(base, f.name) for f in fields(base)})

    def name_mode(self, mode):
        """``(1, "motion (translation)")`` for the 1-DOF mode whose sub-chains are all
        parallelograms; a 0-DOF mode is a ``structure``, named by the platform's rotation
        (the two structure modes turn it by ``+phi0`` and ``-phi0``: names stay unique).

        Examples
        --------
        >>> RRParallelogram().name_mode({"dof": 0, "characteristics": {"chains": {}},
        ...                              "sample": {"theta": -0.28, "phi": 1.287}})
        (None, 'structure, platform at +73.7 deg')
        """
        shapes = set(mode.get("characteristics", {}).get("chains", {}).values())
        if mode.get("dof") == 1 and shapes == {"parallelogram"}:
            return 1, "motion (translation)"
        if mode.get("dof") == 0:
            phi = mode.get("sample", {}).get("phi")
            if phi is None:
                return None, "structure"
            return None, f"structure, platform at {math.degrees(phi):+.1f} deg"
        return None, None
