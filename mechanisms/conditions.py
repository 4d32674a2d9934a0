"""Exact conditions of characteristics, built in the engine's ring.

The analysis asks each component ``P`` a few dozen membership questions (its linear angle
relations, the exact conditions of its characteristics, its inactive joints); they go to
``P.contains``, which converts ``P``'s Gröbner basis to FLINT's integers once per ideal.

:class:`RingConditions` builds the exact conditions of :mod:`mechanisms.characteristics`
directly as elements of the engine's ring, from the point coordinates parsed once per
analysis: no sympy ``expand``/``together`` and no parse per condition.  The elements are
those of the sympy conditions up to nonzero rational factors (the same membership answers);
where that cannot be guaranteed (a symmetry relative to frame points whose difference is
not a rational vector or an axis-parallel one) the sympy conditions are parsed as before.

Examples
--------
>>> from trigfactor import TrigRing
>>> R = TrigRing(["x", "y"])
>>> P = R.ideal(["cos(x) - cos(y)", "sin(x) + sin(y)"])
>>> P.contains(R("sin(x + y)")), P.contains(R("sin(x - y)")), P.contains(R("0"))
(True, False, True)
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp

from . import characteristics as ch

__all__ = ["RingConditions"]


class RingConditions:
    """The exact conditions of characteristics, as elements of ``R`` (see the module doc).

    Parameters
    ----------
    system : MechanismSystem
    R : TrigRing
        The ring of the analysis (the system's angles and variables).
    joints : sequence of TrigPoly, optional
        The joints' ``cos``, ``sin`` as elements of ``R`` (in joint order), when parsed
        already (:func:`~mechanisms.modes.joint_functions`).

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> from mechanisms.linkages.four_bar import FourBar
    >>> s = FourBar().build()
    >>> conds = RingConditions(s, TrigRing(s.angles, s.variables))
    >>> [str(e) for e in conds.coincidence(("O", "P"))]
    ['-2*cos(theta_crank)', '-2*sin(theta_crank)']
    """

    def __init__(self, system, R, joints=None):
        self.system, self.R = system, R
        self._exprs = system.point_expressions()
        self._points = {}
        self._joints = {}
        if joints is not None:      # the joints' (cos, sin) already parsed, in joint order
            self._joints = {i: tuple(joints[2 * i:2 * i + 2]) for i in range(len(joints) // 2)}
        # conditions already built, per question: the modes of one analysis ask the same
        # ones, and the same objects convert once for every membership test
        self._built = {}

    def _memo(self, key, build):
        if key not in self._built:
            self._built[key] = build()
        return self._built[key]

    def _point(self, name):
        if not self._points:
            # every point at once: their coordinates share subexpressions (parse_all)
            names = list(self._exprs)
            flat = self.R.parse_all([c for n in names for c in self._exprs[n]])
            self._points = {n: tuple(flat[2 * i:2 * i + 2]) for i, n in enumerate(names)}
        return self._points[name]

    def joint(self, index):
        """``(cos, sin)`` of the relative angle of joint ``index`` of the system."""
        if index not in self._joints:
            j = self.system.joints[index]
            self._joints[index] = (self.R.parse(j.cos), self.R.parse(j.sin))
        return self._joints[index]

    def chain(self, chain, shape):
        """:func:`~mechanisms.characteristics.chain_conditions` (``[]`` for other shapes)."""
        return list(self._memo(("chain", tuple(chain), shape), lambda: ch.chain_polynomials(
            [self._point(n) for n in chain], shape)))

    def coincidence(self, pair):
        """:func:`~mechanisms.characteristics.coincidence_conditions`, zeros dropped."""
        def build():
            a, b = (self._point(n) for n in pair)
            return [e for e in (a[0] - b[0], a[1] - b[1]) if not e.is_zero]
        return list(self._memo(("coincidence", tuple(pair)), build))

    def symmetry(self, kind, perm):
        """:func:`~mechanisms.characteristics.symmetry_conditions`, zeros dropped."""
        key = ("symmetry", kind, tuple(perm.items()))
        return list(self._memo(key, lambda: self._symmetry(kind, perm)))

    def _symmetry(self, kind, perm):
        m = self._matrix(kind)
        if m is None:      # the sympy numerators may carry a factor of |OX|^2: parse them
            return [self.R.parse(e) for e in ch.symmetry_conditions(self.system, kind, perm)]
        o, x = (self._point(n) for n in self.system.frame_points[:2])
        half = Fraction(1, 2)
        anchor = o if kind == "line" else ((o[0] + x[0]) * half, (o[1] + x[1]) * half)
        v = (anchor[0] - _combination(anchor, m[0]), anchor[1] - _combination(anchor, m[1]))
        out = []
        for p, q in perm.items():
            (px, py), (qx, qy) = self._point(p), self._point(q)
            for e in (_combination((px, py), m[0]) + v[0] - qx,
                      _combination((px, py), m[1]) + v[1] - qy):
                if not e.is_zero:
                    out.append(e)
        return out

    def _matrix(self, kind):
        """The isometry's rational matrix when sympy's is the same constant matrix, else None.

        :func:`~mechanisms.characteristics._isometry` divides by ``|X - O|^2``; sympy
        cancels it (leaving polynomial conditions) exactly when ``X - O`` is a rational
        vector or has a literal zero component (the floating frame's ``(L, 0)``).
        """
        pts = self._exprs
        o, x = (pts[n] for n in self.system.frame_points[:2])
        d = (sp.sympify(x[0] - o[0], strict=True), sp.sympify(x[1] - o[1], strict=True))
        if all(c.is_Rational for c in d) and any(c != 0 for c in d):
            d0, d1 = (Fraction(int(sp.numer(c)), int(sp.denom(c))) for c in d)
            n2 = d0 * d0 + d1 * d1
            refl = ((d0 * d0 - d1 * d1) / n2, 2 * d0 * d1 / n2)
        elif d[1] == 0 and d[0] != 0:
            refl = (Fraction(1), Fraction(0))
        elif d[0] == 0 and d[1] != 0:
            refl = (Fraction(-1), Fraction(0))
        else:
            return None
        if kind == "line":
            return ((refl[0], refl[1]), (refl[1], -refl[0]))
        if kind == "bisector":
            return ((-refl[0], -refl[1]), (-refl[1], refl[0]))
        if kind == "half-turn":
            return ((Fraction(-1), Fraction(0)), (Fraction(0), Fraction(-1)))
        raise ValueError(f"symmetry kind must be one of {ch.SYMMETRY_KINDS}, not {kind!r}")


def _combination(point, row):
    """``row[0] * x + row[1] * y`` of a point ``(x, y)`` of ring elements, exactly.

    Zero coefficients are skipped and coefficients 1, -1 add or subtract the coordinate:
    the same polynomial (exact arithmetic), without a product for each (the isometries'
    matrices are mostly 0 and +-1).
    """
    total = None
    for coord, r in zip(point, row):
        if r == 0:
            continue
        term = coord if r == 1 else -coord if r == -1 else coord * r
        total = term if total is None else total + term
    return total if total is not None else point[0] * 0
