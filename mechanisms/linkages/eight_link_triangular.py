"""The 8-link with triangular ternary links (the seed's [41] family), plug-in ``eight-link-triangular``.

Geometry
--------
The paper's 8-link (:mod:`mechanisms.linkages.eight_link`) with each collinear ternary link
replaced by one and the same triangle: on link ``X Xi`` (``X`` = ``A`` or ``B``), ``Xi1`` is
at distance ``a1`` along the link and ``Xi2`` at distance ``a2`` at the angle ``alpha`` to
it (local coordinates ``(a1, 0)`` and ``(a2 cos alpha, a2 sin alpha)``, exact parameters
``cos_alpha``, ``sin_alpha``).  The B-side triangles are translates of the A-side ones
(same local coordinates), so that with ``L = L1`` both 4R sub-chains can be
parallelograms: the double-parallelogram mode exists.  Coordinates and frame are the
paper's (``phi_a, phi_b, psi_a, psi_b, L``; ``A`` at the origin, ``B = (L, 0)``,
``L > 0``).

What to expect (derived by hand)
--------------------------------
With ``u = (theta + theta')/2``, ``v = (theta' - theta)/2`` for the orientations
``theta = pi - phi_a``, ``theta' = phi_b`` of a chain's two triangles, the chain's
equations are ``L**2 - L1**2 + 4 a1**2 sin(v)**2 - 4 L a1 sin(v) sin(u) = 0`` and the same
with ``a2`` and ``u + alpha``.  So a chain is either a parallelogram (``v = 0``, ``L = L1``)
or on its *general* branch; at ``L = L1`` the general branch passes through two rigid
configurations with ``v != 0`` (``a2 sin u = a1 sin(u + alpha)``): the 3-RR parallelogram
formed by the two triangles, the two legs and ``AB`` is then in a structure mode
(:mod:`mechanisms.linkages.rr_parallelogram`).  For collinear links (``sin alpha = 0``)
these do not exist.  The 8-link's modes are therefore

* the 2-DOF double parallelogram (``L = L1``);
* 1-DOF modes with **four inactive joints**: one chain rigid in a structure configuration
  (joints ``Ai1, Ai2, Bi1, Bi2`` inactive), the other a parallelogram moving with
  ``L = L1``; two real configurations per chain, conjugate over ``Q(sqrt 2)`` with the
  defaults, so one component over Q per chain holding two real modes;
* 1-DOF modes with both chains on their general branches: the two chains coincident
  (inactive ``A``, ``B``, as the paper's mode 3), the half-turn image of each other (as
  mode 4), and, since the triangle has no mirror symmetry, no kite or trapezium but
  "skew" modes where ``u_2 = -u_1 - beta`` (``q(u) = L1**2 / L**2`` is symmetric about
  ``-beta/2``).

Engine status
-------------
The hardest case for the engine (Singular: ``minAssGTZ`` 4.5 s, ``minAssChar`` no answer
in 300 s; the engine's decomposition 2.6 s).  :func:`~mechanisms.analysis.decompose` decomposes
the two chains in their own rings (under a second each), the sums of their components, and
splits the fiber product of the two general branches over ``L`` by the factors of a
resultant; the curve over each factor comes from its fibres
(:mod:`trigfactor.decompose.curves`) and is proved prime with one fibre that is a field
(:mod:`trigfactor.decompose.certify`).  The whole analysis takes about 5 s; see
``tests/test_mech_triangular.py`` for the checks.

Examples
--------
>>> s = EightLinkTriangular().build()
>>> s.coordinates
('phi_a', 'phi_b', 'psi_a', 'psi_b', 'L')
>>> [round(float(abs(r)), 9) for r in s.residuals(
...     {"phi_a": 1, "phi_b": 3.14159265358979 - 1, "psi_a": 2, "psi_b": 3.14159265358979 - 2,
...      "L": 25})]
[0.0, 0.0, 0.0, 0.0]
"""

from __future__ import annotations

import sympy as sp

from ..base import LinkagePlugin, MechanismSystem
from ..errors import ParameterError
from ..model import Link, Linkage
from .eight_link import ANGLE_MAP, COORDINATES

__all__ = ["EightLinkTriangular", "triangular_linkage", "LEG_JOINTS"]

_L = sp.Symbol("L")
#: The joints of each 4R sub-chain's legs (inactive when that chain is rigid).
LEG_JOINTS = {1: ("A11", "A12", "B11", "B12"), 2: ("A21", "A22", "B21", "B22")}


def triangular_linkage(a1=45, a2=75, L1=25, cos_alpha="3/5", sin_alpha="4/5"):
    """The triangular 8-link as a :class:`~mechanisms.model.Linkage` (floating frame A, B).

    Examples
    --------
    >>> lk = triangular_linkage()
    >>> lk.generic_dof(), len(lk.joints()), lk.links[0].local("A12")
    (1, 10, (a2*cos_alpha, a2*sin_alpha))
    """
    params = {"a1": a1, "a2": a2, "L1": L1, "cos_alpha": cos_alpha, "sin_alpha": sin_alpha}
    a2s, ca, sa = sp.Symbol("a2"), sp.Symbol("cos_alpha"), sp.Symbol("sin_alpha")
    links = [Link(f"{X}{X}{i}", {X: (0, 0), f"{X}{i}1": ("a1", 0),
                                 f"{X}{i}2": (a2s * ca, a2s * sa)})
             for X in "AB" for i in (1, 2)]
    links += [Link(f"A{i}{j}B{i}{j}", {f"A{i}{j}": (0, 0), f"B{i}{j}": ("L1", 0)})
              for i in (1, 2) for j in (1, 2)]
    return Linkage("eight-link-triangular", links,
                   frame={"origin": "A", "x_axis": "B", "variable": "L"}, parameters=params)


class EightLinkTriangular(LinkagePlugin):
    """The 8-link with identical triangular ternary links: ``a1, a2, L1, cos_alpha, sin_alpha``.

    Modes are named by :meth:`name_mode` from their computed data: 1 double
    parallelogram; ``chain i rigid`` for the 1-DOF modes whose chain ``i`` legs' joints are
    all inactive; ``coincident chains`` (inactive ``A`` and ``B``); ``half-turn`` (rotation
    symmetric about the midpoint of AB); other modes get the analysis's generic names.
    """

    name = "eight-link-triangular"
    description = ("the 8-link with triangular ternary links ([41] family): modes with four "
                   "inactive joints; parameters a1, a2, L1, cos_alpha, sin_alpha")
    parameters = {"a1": 45, "a2": 75, "L1": 25, "cos_alpha": "3/5", "sin_alpha": "4/5"}

    def build(self, **params):
        """The system: four distance equations in the paper's coordinates (``L > 0``).

        Raises
        ------
        ParameterError
            Non-positive lengths, or ``cos_alpha**2 + sin_alpha**2 != 1``.
        """
        p = self.resolve(params)
        if min(p["a1"], p["a2"], p["L1"]) <= 0:
            raise ParameterError(f"eight-link-triangular: need a1, a2, L1 > 0, got a1={p['a1']}, "
                                 f"a2={p['a2']}, L1={p['L1']}", piece=p)
        if p["cos_alpha"] ** 2 + p["sin_alpha"] ** 2 != 1:
            raise ParameterError(f"eight-link-triangular: cos_alpha**2 + sin_alpha**2 must be 1, "
                                 f"got {p['cos_alpha']}, {p['sin_alpha']} (use a rational point "
                                 "of the circle such as 3/5, 4/5)", piece=p)
        con = triangular_linkage(**p).constraints(distances=True, angle_map=ANGLE_MAP,
                                                  angles=COORDINATES[:4])
        return MechanismSystem(
            name=self.name, parameters=tuple(p.items()), angles=COORDINATES[:4],
            variables=("L",), equations=con.equations, inequalities=(_L,),
            joints=con.joints, points=con.points, links=con.links,
            chains=(("A11", "B11", "B12", "A12"), ("A21", "B21", "B22", "A22")),
            frame_points=("A", "B"), plane=("phi_a", "psi_a"),
            mode_namer=self.name_mode, description=self.description)

    def name_mode(self, mode):
        """``(id, name)`` of a mode from its computed data (see the class docstring).

        Examples
        --------
        >>> EightLinkTriangular().name_mode({"dof": 1, "characteristics": {"chains": {}},
        ...     "inactive_joints": ["A11", "A12", "B11", "B12"]})
        (None, 'chain 1 rigid')
        """
        chars = mode.get("characteristics", {})
        shapes = set(chars.get("chains", {}).values())
        inactive = set(mode.get("inactive_joints", ()))
        if mode.get("dof") == 2 and shapes == {"parallelogram"}:
            return 1, "double parallelogram"
        if mode.get("dof") != 1:
            return None, None
        rigid = [i for i, js in LEG_JOINTS.items() if set(js) <= inactive]
        if len(rigid) == 1:
            return None, f"chain {rigid[0]} rigid"
        if {"A", "B"} <= inactive:
            return None, "coincident chains"
        if "half-turn" in chars.get("symmetries", {}):
            return None, "half-turn"
        return None, None
