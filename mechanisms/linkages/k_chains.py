"""k parallelogram chains between A and B, plug-in ``k-chains``.

Geometry
--------
The paper's 8-link (:mod:`mechanisms.linkages.eight_link`) with ``k`` 4R sub-chains
instead of two.  Chain ``i`` (``i = 1..k``) has two ternary links ``A-Ai1-Ai2`` and
``B-Bi1-Bi2`` and two binary links ``Ai1 Bi1``, ``Ai2 Bi2`` of length ``L1``; ``A`` is at
the origin and ``B = (L, 0)``, ``L > 0``, shared by all the chains.  On a ternary link
``Xi1`` is at distance ``a1`` along the link and ``Xi2`` at distance ``a2`` at the angle
``alpha`` to it (local coordinates ``(a1, 0)``, ``(a2 cos alpha, a2 sin alpha)``, exact
parameters ``cos_alpha``, ``sin_alpha``): ``sin_alpha = 0, cos_alpha = 1`` (the defaults)
is the collinear 8-link family, other rational points of the circle the triangular family
of the seed's [41] (:mod:`mechanisms.linkages.eight_link_triangular` for ``k = 2``).

Coordinates
-----------
Chain ``i`` has the angles ``<g>_a`` and ``<g>_b`` with ``<g>`` the ``i``-th of
:data:`CHAIN_ANGLES` (``phi, psi, chi, eta, ...``), in the paper's conventions: ``<g>_a``
from the negative x-axis to ``A Ai1`` clockwise, ``<g>_b`` from the positive x-axis to
``B Bi1`` anticlockwise.  So ``k = 2`` has the paper's ``phi_a, phi_b, psi_a, psi_b, L``.
For collinear links the equations are the paper's Eq. (1) for every chain (each distance
equation divided by ``2 a_j``); for ``k = 2`` the system is exactly ``eight-link``'s
(``eight-link-triangular``'s for triangular links), and so are the modes, transitions
and names.

Mode names
----------
``k = 2`` uses the 8-link's own names.  For other ``k`` a mode is named by
:meth:`KChains.name_mode` from its computed data: the chains that are parallelograms
(``P{..}``), rigid (``R{..}``: their four leg joints inactive) or moving
anti-parallelograms (``AP{..}``), and how chains are placed against each other (``2=1``
coincident, ``2 kite 1``, ``2 turn 1``, ``2 trap 1``, ``2 free``), read off the mode's proved
linear angle relations, e.g. ``2-DOF P{1,3} R{2}``, ``AP{1,2,3}: 2=1, 3 kite 1``,
``P{2}; R{1,3}: 3 turn 1``.  The names are distinct for every case measured (collinear
``k = 3, 4``, triangular ``k = 3``; see docs/mechanisms.md).

Examples
--------
>>> s = KChains().build(k=3)
>>> s.coordinates
('phi_a', 'phi_b', 'psi_a', 'psi_b', 'chi_a', 'chi_b', 'L')
>>> len(s.equations), s.chains[2]
(6, ('A31', 'B31', 'B32', 'A32'))
>>> s.equations == __import__("mechanisms.linkages.eight_link",
...     fromlist=["EightLink"]).EightLink().build().equations + s.equations[4:]
True
"""

from __future__ import annotations

import sympy as sp

from ..base import LinkagePlugin, MechanismSystem
from ..errors import LinkageError, ParameterError
from ..model import Link, Linkage

__all__ = ["KChains", "k_chains_linkage", "CHAIN_ANGLES", "chain_coordinates", "leg_joints"]

#: Angle stems of the chains, in order (chain 1 is ``phi``, chain 2 ``psi`` as in the paper).
CHAIN_ANGLES = ("phi", "psi", "chi", "eta", "zeta", "rho", "sigma", "tau", "omega")
_L = sp.Symbol("L")


def chain_coordinates(k):
    """The coordinates ``(phi_a, phi_b, psi_a, psi_b, ..., L)`` of ``k`` chains.

    Examples
    --------
    >>> chain_coordinates(2)
    ('phi_a', 'phi_b', 'psi_a', 'psi_b', 'L')
    """
    return tuple(f"{g}_{s}" for g in CHAIN_ANGLES[:k] for s in "ab") + ("L",)


def leg_joints(i):
    """The joints of chain ``i``'s legs (all inactive when the chain is rigid).

    Examples
    --------
    >>> leg_joints(3)
    ('A31', 'A32', 'B31', 'B32')
    """
    return (f"A{i}1", f"A{i}2", f"B{i}1", f"B{i}2")


def _angle_map(k):
    out = {}
    for i in range(1, k + 1):
        ga, gb = (sp.Symbol(f"{CHAIN_ANGLES[i - 1]}_{s}") for s in "ab")
        out[f"AA{i}"], out[f"BB{i}"] = sp.pi - ga, gb
    return out


def k_chains_linkage(k=2, a1=45, a2=75, L1=25, cos_alpha=1, sin_alpha=0):
    """``k`` chains between A and B as a :class:`~mechanisms.model.Linkage` (floating frame).

    The ternary links are named ``AAi``, ``BBi`` and the binary links ``AijBij`` as in the
    8-link.

    Examples
    --------
    >>> lk = k_chains_linkage(3)
    >>> lk.generic_dof(), len(lk.joints())
    (1, 14)
    """
    params = {"a1": a1, "a2": a2, "L1": L1, "cos_alpha": cos_alpha, "sin_alpha": sin_alpha}
    a2s, ca, sa = sp.Symbol("a2"), sp.Symbol("cos_alpha"), sp.Symbol("sin_alpha")
    links = [Link(f"{X}{X}{i}", {X: (0, 0), f"{X}{i}1": ("a1", 0),
                                 f"{X}{i}2": (a2s * ca, a2s * sa)})
             for X in "AB" for i in range(1, k + 1)]
    links += [Link(f"A{i}{j}B{i}{j}", {f"A{i}{j}": (0, 0), f"B{i}{j}": ("L1", 0)})
              for i in range(1, k + 1) for j in (1, 2)]
    return Linkage("k-chains", links, frame={"origin": "A", "x_axis": "B", "variable": "L"},
                   parameters=params)


def _paper_form(model_eqs, k, a1, a2, L1):
    """The paper's Eq. (1) for every chain, checked against the model's distance equations.

    The model orders the distance equations ``Ai1Bi1, Ai2Bi2`` chain by chain; divided by
    ``2 a_j`` they are Eq. (1) in eight-link's printed form (so ``k = 2`` is eight-link's
    system exactly, to the last printed residual).
    """
    out = []
    for n, geo in enumerate(model_eqs):
        g = CHAIN_ANGLES[n // 2]
        x, y = sp.Symbol(f"{g}_a"), sp.Symbol(f"{g}_b")
        a = a1 if n % 2 == 0 else a2
        eq = a * sp.cos(x + y) + _L * (sp.cos(x) + sp.cos(y)) + (_L ** 2 - L1 ** 2) / (2 * a) + a
        if sp.expand(sp.expand_trig(geo / (2 * a) - eq)) != 0:  # pragma: no cover - derivation
            raise LinkageError(f"k-chains: model equation {geo} does not match Eq. (1) {eq}",
                               piece=geo)
        out.append(eq)
    return tuple(out)


def _chain_set(chains):
    return "{" + ",".join(str(i) for i in chains) + "}"


class KChains(LinkagePlugin):
    """``k`` parallelogram chains between A and B: ``k, a1, a2, L1, cos_alpha, sin_alpha``.

    See the module docstring for the geometry, the coordinates and the mode names.
    """

    name = "k-chains"
    description = ("k parallelogram chains between A and B (k = 2: the 8-link); collinear "
                   "or triangular ternary links; parameters k, a1, a2, L1, cos_alpha, sin_alpha")
    parameters = {"k": 3, "a1": 45, "a2": 75, "L1": 25, "cos_alpha": 1, "sin_alpha": 0}

    def build(self, **params):
        """The system: two distance equations per chain, in the paper's coordinates.

        Raises
        ------
        ParameterError
            ``k`` not an integer in 2..9, non-positive lengths, ``a1 = a2`` with collinear
            links, or ``cos_alpha**2 + sin_alpha**2 != 1``.
        """
        p = self.resolve(params)
        k = p.pop("k")
        if not (k.is_integer and 2 <= k <= len(CHAIN_ANGLES)):
            raise ParameterError(f"k-chains: k must be an integer from 2 to {len(CHAIN_ANGLES)}, "
                                 f"got k={k}", piece=k)
        k = int(k)
        if min(p["a1"], p["a2"], p["L1"]) <= 0:
            raise ParameterError(f"k-chains: need a1, a2, L1 > 0, got a1={p['a1']}, "
                                 f"a2={p['a2']}, L1={p['L1']}", piece=p)
        if p["cos_alpha"] ** 2 + p["sin_alpha"] ** 2 != 1:
            raise ParameterError(f"k-chains: cos_alpha**2 + sin_alpha**2 must be 1, got "
                                 f"{p['cos_alpha']}, {p['sin_alpha']} (use a rational point "
                                 "of the circle such as 3/5, 4/5)", piece=p)
        collinear = p["sin_alpha"] == 0 and p["cos_alpha"] == 1
        if collinear and p["a1"] == p["a2"]:
            raise ParameterError(f"k-chains: collinear links need a1 != a2, got a1 = a2 = "
                                 f"{p['a1']}", piece=p)
        coords = chain_coordinates(k)
        con = k_chains_linkage(k, **p).constraints(distances=True, angle_map=_angle_map(k),
                                                   angles=coords[:-1])
        eqs = con.equations
        if collinear:
            eqs = _paper_form(con.equations, k, p["a1"], p["a2"], p["L1"])
        plugin_params = {"k": sp.Integer(k), **p}
        return MechanismSystem(
            name=self.name, parameters=tuple(plugin_params.items()), angles=coords[:-1],
            variables=("L",), equations=eqs, inequalities=(_L,),
            joints=con.joints, points=con.points, links=con.links,
            chains=tuple((f"A{i}1", f"B{i}1", f"B{i}2", f"A{i}2") for i in range(1, k + 1)),
            frame_points=("A", "B"), plane=("phi_a", "psi_a"),
            mode_namer=self._namer(k, collinear), description=self.description)

    def _namer(self, k, collinear):
        if k == 2 and collinear:
            from .eight_link import EightLink
            return EightLink().name_mode
        if k == 2:
            from .eight_link_triangular import EightLinkTriangular
            return EightLinkTriangular().name_mode
        return lambda mode: self.name_mode(mode, k)

    def name_mode(self, mode, k=None):
        """``(None, name)`` of a mode of ``k`` chains from its computed data.

        The name lists the parallelogram chains ``P{..}``, the chains rigid on their
        general branch ``R{..}`` (four leg joints inactive), the moving anti-parallelogram
        chains ``AP{..}`` and, within the rigid and within the moving ones, how each is
        placed relative to the others,
        read off the mode's proved linear relations (chain ``y`` against the first earlier
        moving chain ``x`` it has relations with):
        ``y=x`` coincident (``y_a = x_a, y_b = x_b``; joints ``A``, ``B`` between them
        inactive), ``y kite x`` (mirrored in AB: ``y_a = -x_a, y_b = -x_b``), ``y turn x``
        (the half-turn about the midpoint of AB: ``y_a = -x_b, y_b = -x_a``), ``y trap x``
        (mirrored in the bisector of AB: ``y_a = x_b, y_b = x_a``), ``y free`` (no linear
        relation: a skew branch of the triangular family).  ``2-DOF`` etc. is prefixed when
        the DOF is not 1.

        Examples
        --------
        >>> KChains().name_mode({"dof": 1, "characteristics": {"chains": {
        ...     "A11-B11-B12-A12": "anti-parallelogram", "A21-B21-B22-A22": "anti-parallelogram",
        ...     "A31-B31-B32-A32": "anti-parallelogram"}}, "inactive_joints": [],
        ...     "relations": [(("phi_a", "psi_a"), "+", False), (("phi_b", "psi_b"), "+", False),
        ...                   (("phi_a", "chi_b"), "+", False), (("phi_b", "chi_a"), "+", False)]})
        (None, 'AP{1,2,3}: 2 kite 1, 3 turn 1')
        """
        chars = mode.get("characteristics", {})
        shapes = {int(n.split("-")[0][1:-1]): s for n, s in chars.get("chains", {}).items()}
        k = k or len(shapes)
        inactive = set(mode.get("inactive_joints", ()))
        par = [i for i in range(1, k + 1) if shapes.get(i) == "parallelogram"]
        rigid = [i for i in range(1, k + 1) if i not in par and set(leg_joints(i)) <= inactive]
        moving = [i for i in range(1, k + 1) if i not in par + rigid]
        rels = {}
        for names, op, c in mode.get("relations", ()):
            if len(names) == 2 and not c:
                rels[frozenset(names)] = op
        parts = [] if mode.get("dof", 1) == 1 else [f"{mode.get('dof')}-DOF"]
        parts += [f"P{_chain_set(par)}"] if par else []
        for tag, chains in (("R", rigid), ("AP", moving)):
            if chains:
                text = f"{tag}{_chain_set(chains)}"
                places = [_placement(rels, chains[:n], j) for n, j in enumerate(chains) if n]
                if places:
                    text += ": " + ", ".join(places)
                parts.append(text)
        sep = "; " if any(":" in p for p in parts) else " "
        return None, sep.join(parts) or None


def _placement(rels, earlier, j):
    """How chain ``j`` sits against the first chain of ``earlier`` it has relations with."""
    ya, yb = (f"{CHAIN_ANGLES[j - 1]}_{s}" for s in "ab")
    rel = lambda a, b: rels.get(frozenset((a, b)))
    for i in earlier:
        xa, xb = (f"{CHAIN_ANGLES[i - 1]}_{s}" for s in "ab")
        for word, (p, q, op) in (("=", (ya, yb, "-")), (" kite ", (ya, yb, "+")),
                                 (" turn ", (yb, ya, "+")), (" trap ", (yb, ya, "-"))):
            if rel(xa, p) == op and rel(xb, q) == op:
                return f"{j}{word}{i}"
    return f"{j} free"
