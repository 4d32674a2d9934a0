"""The 8-link variable-DOF planar mechanism of Kong and Wang (2023), plug-in ``eight-link``.

X. Kong and J. Wang, Machines 11(5):529 (2023).  ``docs/paper.md`` walks through the paper's
method on this model, equation by equation.

Geometry
--------
Four collinear ternary links ``A-A11-A12``, ``A-A21-A22``, ``B-B11-B12``, ``B-B21-B22``
(``|A Ai1| = |B Bi1| = a1``, ``|A Ai2| = |B Bi2| = a2``) and four binary links
``Aij Bij`` of length ``L1``.  ``A`` is at the origin and ``B = (L, 0)`` with ``L > 0``.

Coordinates (the paper's)
-------------------------
``phi_a`` (``psi_a``): angle from the negative x-axis to ``A A11`` (``A A21``), measured
clockwise, so ``A11 = a1 (-cos phi_a, sin phi_a)`` and ``A21 = a1 (-cos psi_a, sin psi_a)``
(both A-side links use the same convention).  ``phi_b`` (``psi_b``): angle from the
positive x-axis to ``B B11`` (``B B21``), anticlockwise: ``B11 = (L, 0) + a1 (cos phi_b,
sin phi_b)``.  In the model these are the link orientations ``pi - phi_a``, ``pi - psi_a``,
``phi_b``, ``psi_b``.

Equations, with the signs derived from the geometry
---------------------------------------------------
``|Aij Bij|**2 = L1**2`` divided by ``2 a_j`` gives Eq. (1)::

    a_j cos(phi_a + phi_b) + L (cos phi_a + cos phi_b) + (L**2 - L1**2) / (2 a_j) + a_j = 0

(and the same in ``psi_a``, ``psi_b``).  Eliminating ``phi_b`` (Eq. (2))::

    (1 - c**2) (1 - (k2 - c)**2) - (k1 - c (k2 - c))**2 = 0,   c = cos phi_a,
    k1 = (L**2 - L1**2) / (2 a1 a2) - 1,   k2 = -(a1 + a2) (L**2 - L1**2) / (2 L a1 a2).

At ``a1, a2, L1 = 45, 75, 25`` this is ``-(L - 25)(L + 25) f1 / (45562500 L**2)`` with
(Eq. (3))::

    f1 = L**4 + 240 L**3 cos(phi_a) + 6750 cos(2 phi_a) L**2 + 7025 L**2
         - 150000 L cos(phi_a) - 9000000

and ``Res_L(f1, f2) = 36905625000000000000000000 g (cos phi_a - cos psi_a)**4`` (Eq. (6))
with ``g = g1 g2`` where (Eqs. (12), (13); ``g1`` is mode 4, ``g2`` mode 5)::

    g1 = 281 - 135 cos(2 phi_a) + 306 cos(phi_a - psi_a) - 295 cos(phi_a + psi_a) - 135 cos(2 psi_a)
    g2 = 281 - 135 cos(2 phi_a) - 295 cos(phi_a - psi_a) + 306 cos(phi_a + psi_a) - 135 cos(2 psi_a)

On the ``L > 0`` branch of ``g1 = 0`` one has ``phi_b = -psi_a``, ``psi_b = -phi_a``: the
half-turn about the midpoint of AB maps the mechanism onto itself (mode 4, parallelogram);
on ``g2 = 0``, ``phi_b = psi_a``, ``psi_b = phi_a``: mirror symmetry in the perpendicular
bisector of AB (mode 5, isosceles trapezium).  These functions are in :func:`paper_equations`.
The seed's ``g1 = 281 + 135 C(2 phi_a) ...`` lost the leading minus sign: with it restored,
``-g1 = -281 + 135 cos(2 phi_a) - 306 cos(phi_a - psi_a) + 295 cos(phi_a + psi_a) +
135 cos(2 psi_a)``, which is how the engine prints mode 4.

Transitions (derived from the geometry, confirmed by the analysis): at ``T(2^4)`` and
``T(3^5)`` the four binary links are parallel to AB with opposite directions in each chain,
``L + 2 a1 cos(phi_a) = L1`` and ``L + 2 a2 cos(phi_a) = -L1``, so ``cos(phi_a) = -L1 / (a2 -
a1)`` (``phi_a = +-2.5559``, ``cos(2 phi_a) = 7/18``) and ``L = L1 (a1 + a2) / (a2 - a1) = 100``;
the other roots ``phi_a = +-0.5857`` of ``cos(2 phi_a) = 7/18`` give ``L = -100``.  With mode 1
they are the folded configurations ``L = L1``, ``phi_a, psi_a`` in ``{0, pi}``.

Examples
--------
>>> sys = EightLink().build()
>>> sys.coordinates
('phi_a', 'phi_b', 'psi_a', 'psi_b', 'L')
>>> sys.equations[0]
L**2/90 + L*(cos(phi_a) + cos(phi_b)) + 45*cos(phi_a + phi_b) + 685/18
>>> [float(abs(r)) < 1e-12 for r in sys.residuals(
...     {"phi_a": 1, "phi_b": 3.14159265358979 - 1, "psi_a": 2, "psi_b": 3.14159265358979 - 2,
...      "L": 25})]
[True, True, True, True]
"""

from __future__ import annotations

import sympy as sp

from ..base import LinkagePlugin, MechanismSystem
from ..errors import ParameterError, LinkageError
from ..model import Link, Linkage

__all__ = ["EightLink", "eight_link_linkage", "paper_equations", "COORDINATES"]

COORDINATES = ("phi_a", "phi_b", "psi_a", "psi_b", "L")
_PA, _PB, _QA, _QB, _L = (sp.Symbol(n) for n in COORDINATES)
ANGLE_MAP = {"AA1": sp.pi - _PA, "AA2": sp.pi - _QA, "BB1": _PB, "BB2": _QB}


def eight_link_linkage(a1=45, a2=75, L1=25):
    """The 8-link as a generic :class:`~mechanisms.model.Linkage` (floating frame A, B).

    Examples
    --------
    >>> lk = eight_link_linkage()
    >>> lk.generic_dof(), len(lk.joints())
    (1, 10)
    """
    params = {"a1": a1, "a2": a2, "L1": L1}
    links = [Link(f"{X}{X}{i}", {X: (0, 0), f"{X}{i}1": ("a1", 0), f"{X}{i}2": ("a2", 0)})
             for X in "AB" for i in (1, 2)]
    links += [Link(f"A{i}{j}B{i}{j}", {f"A{i}{j}": (0, 0), f"B{i}{j}": ("L1", 0)})
              for i in (1, 2) for j in (1, 2)]
    return Linkage("eight-link", links, frame={"origin": "A", "x_axis": "B", "variable": "L"},
                   parameters=params)


def _eq1(a1, a2, L1):
    """The four Eq. (1) expressions (sympy) at rational parameters."""
    L = _L
    return [a * sp.cos(x + y) + L * (sp.cos(x) + sp.cos(y)) + (L ** 2 - L1 ** 2) / (2 * a) + a
            for x, y in ((_PA, _PB), (_QA, _QB)) for a in (a1, a2)]


def paper_equations(a1=45, a2=75, L1=25):
    """The paper's equations at the given parameters (sympy, signs derived and checked).

    Returns
    -------
    dict
        ``"eq1"``: the four Eq. (1) expressions; ``"k1"``, ``"k2"``; ``"eq2"``: the two
        Eq. (2) expressions; ``"f1"``, ``"f2"`` (Eq. (3) quartics, in ``cos(phi_a)`` and
        ``cos(2 phi_a)``; only at the default parameters); ``"g"``, ``"g1"``, ``"g2"``
        (Eqs. (6), (12), (13), default parameters only, ``g`` in ``c_a = cos phi_a``,
        ``c_b = cos psi_a``).

    Examples
    --------
    >>> eqs = paper_equations()
    >>> eqs["k1"], eqs["k2"]
    (L**2/6750 - 59/54, -4*(L - 25)*(L + 25)/(225*L))
    """
    a1, a2, L1 = (sp.Rational(v) for v in (a1, a2, L1))
    L = _L
    out = {"eq1": _eq1(a1, a2, L1)}
    k1 = (L ** 2 - L1 ** 2) / (2 * a1 * a2) - 1
    k2 = -(a1 + a2) * (L ** 2 - L1 ** 2) / (2 * L * a1 * a2)
    out["k1"], out["k2"] = sp.expand(k1), sp.factor(k2)
    out["eq2"] = [(1 - sp.cos(t) ** 2) * (1 - (k2 - sp.cos(t)) ** 2) - (k1 - sp.cos(t) * (k2 - sp.cos(t))) ** 2
                  for t in (_PA, _QA)]
    if (a1, a2, L1) == (45, 75, 25):
        out["f1"], out["f2"] = (L ** 4 + 240 * L ** 3 * sp.cos(t) + 6750 * sp.cos(2 * t) * L ** 2
                                + 7025 * L ** 2 - 150000 * L * sp.cos(t) - 9000000 for t in (_PA, _QA))
        ca, cb = sp.symbols("c_a c_b")
        out["g"] = (72900 * ca ** 4 - 5940 * ca ** 3 * cb - 215280 * ca ** 2 * cb ** 2
                    - 5940 * ca * cb ** 3 + 72900 * cb ** 4 + 63661 * ca ** 2 + 12122 * ca * cb
                    + 63661 * cb ** 2 - 57600)
        out["resultant_constant"] = sp.Integer(36905625000000000000000000)
        out["g1"] = (281 - 135 * sp.cos(2 * _PA) + 306 * sp.cos(_PA - _QA)
                     - 295 * sp.cos(_PA + _QA) - 135 * sp.cos(2 * _QA))
        out["g2"] = (281 - 135 * sp.cos(2 * _PA) - 295 * sp.cos(_PA - _QA)
                     + 306 * sp.cos(_PA + _QA) - 135 * sp.cos(2 * _QA))
    return out


def _same(e1, e2):
    return sp.expand(sp.expand_trig(e1 - e2)) == 0


class EightLink(LinkagePlugin):
    """The paper's 8-link mechanism with parameters ``a1``, ``a2``, ``L1``.

    Mode names follow the paper and are assigned by :meth:`name_mode` from the computed
    characteristics: 1 double parallelogram (2-DOF, both 4R sub-chains parallelograms),
    2 kite (symmetric about AB), 3 planar 4R (inactive joints A and B, sub-chains
    coincident), 4 parallelogram (half-turn symmetric), 5 isosceles trapezium (symmetric
    about the perpendicular bisector of AB).
    """

    name = "eight-link"
    description = ("8-link variable-DOF planar mechanism with five motion modes "
                   "(X. Kong and J. Wang, Machines 11(5):529, 2023); parameters a1 < a2, L1")
    parameters = {"a1": 45, "a2": 75, "L1": 25}

    def build(self, **params):
        """The system: the paper's Eq. (1) in ``phi_a, phi_b, psi_a, psi_b, L`` (``L > 0``).

        The equations are generated from the geometry by the generic model and checked
        to equal the paper's Eq. (1) exactly (each distance equation divided by ``2 a_j``).

        Raises
        ------
        ParameterError
            Unknown parameter, or a non-positive length.
        """
        p = self.resolve(params)
        a1, a2, L1 = p["a1"], p["a2"], p["L1"]
        if min(a1, a2, L1) <= 0 or a1 == a2:
            raise ParameterError(f"eight-link: need a1, a2, L1 > 0 and a1 != a2, got "
                                 f"a1={a1}, a2={a2}, L1={L1}", piece=p)
        con = eight_link_linkage(a1, a2, L1).constraints(
            distances=True, angle_map=ANGLE_MAP, angles=COORDINATES[:4])
        # Eq. (1) only: the other equations of paper_equations are not needed here
        paper = _eq1(*(sp.Rational(v) for v in (a1, a2, L1)))
        # the model orders the distance equations A11B11, A12B12, A21B21, A22B22
        scales = (2 * a1, 2 * a2, 2 * a1, 2 * a2)
        for geo, eq, k in zip(con.equations, paper, scales):
            if not _same(geo / k, eq):  # pragma: no cover - a derivation error
                raise LinkageError(f"eight-link: model equation {geo} does not match Eq. (1) "
                                   f"{eq}", piece=geo)
        return MechanismSystem(
            name=self.name, parameters=tuple(p.items()), angles=COORDINATES[:4],
            variables=("L",), equations=tuple(paper), inequalities=(_L,),
            joints=con.joints, points=con.points, links=con.links,
            chains=(("A11", "B11", "B12", "A12"), ("A21", "B21", "B22", "A22")),
            frame_points=("A", "B"), plane=("phi_a", "psi_a"),
            mode_namer=self.name_mode, description=self.description)

    def name_mode(self, mode):
        """Paper id and name of a mode from its computed data (see the class docstring).

        Parameters
        ----------
        mode : dict
            ``dof``, ``characteristics`` (``chains``, ``symmetries``, ``coincident``) and
            ``inactive_joints`` as computed by the analysis.

        Examples
        --------
        >>> EightLink().name_mode({"dof": 1, "inactive_joints": [],
        ...     "characteristics": {"chains": {}, "symmetries": {"line": {}}, "coincident": []}})
        (2, 'kite')
        """
        chars = mode.get("characteristics", {})
        shapes = set(chars.get("chains", {}).values())
        syms = chars.get("symmetries", {})
        inactive = set(mode.get("inactive_joints", ()))
        if mode.get("dof") == 2 and shapes == {"parallelogram"}:
            return 1, "double parallelogram"
        if mode.get("dof") != 1:
            return None, None
        if {"A", "B"} <= inactive:
            return 3, "planar 4R"
        if "line" in syms:
            return 2, "kite"
        if "half-turn" in syms:
            return 4, "parallelogram"
        if "bisector" in syms:
            return 5, "isosceles trapezium"
        return None, None
