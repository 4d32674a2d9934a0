"""Real points of a component: exact rational slices, critical points, numerical samples.

A component of dimension ``dof`` is cut by rational points of the circle in ``dof`` of its
angles (``cos a = (1 - t**2)/(1 + t**2)``, ``sin a = 2t/(1 + t**2)``, ``t`` in
:data:`SLICE_VALUES`) and the zero-dimensional slice is solved by the engine's certified
real solving, with the inequalities.  The slice and the component's linear angle relations
are substituted before solving (:class:`~mechanisms.relations.Reduced`): the engine works
in the angles that stay free, and every point keeps its certified digits.  Further sample
points (for the characteristics) are numerical: tangent steps projected back by Newton.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import numpy as np
import sympy as sp

from .base import numeric_function
from .errors import NumericsError
from .numerics import newton_project, tangent_space, wrap_angles
from .relations import Reduced, Substitution

__all__ = ["SLICE_VALUES", "slice_points", "critical_points", "admissible_fn", "more_samples"]

#: Half-tangents ``t = tan(a/2)`` of the rational circle points used to slice components.
SLICE_VALUES = (Fraction(1), Fraction(-1), Fraction(1, 2), Fraction(-2), Fraction(2),
                Fraction(-1, 2), Fraction(1, 3), Fraction(-3), Fraction(3, 2), Fraction(-2, 3))


def base_substitution(R, relations):
    """The :class:`~mechanisms.relations.Substitution` of a component's relation tuples."""
    sub = Substitution(R)
    for rel in relations:
        sub.add_relation(rel)
    return sub


def slice_points(system, R, P, dof, ineqs, budget, digits, gens=None, relations=()):
    """Admissible real points of ``P`` on rational slices; ``[]`` if none within budget.

    ``gens`` are trig generators of ``P`` and ``relations`` its linear angle relations
    (tuples of :func:`~mechanisms.relations.linear_relations`), used to solve in fewer
    angles.  Angles constant on the component (a slice gives no complex point and the
    projection onto the angle is finite) are skipped without using the budget.  A 1-DOF
    component whose rational slices all miss its real points (a short arc) gets a second
    chance at its critical points (:func:`critical_points`).
    """
    polys = list(gens if gens is not None else P.trig_generators())
    sub0 = base_substitution(R, relations)
    if dof == 0:
        return Reduced(R, polys, sub0).real_solutions(ineqs, digits=digits)
    prefer = list(system.plane or ()) + [a for a in system.angles if a not in (system.plane or ())]
    tries = 0
    constant = {a: True for a, (f, _) in sub0.forms.items() if not f}
    for combo in itertools.combinations(prefer, dof):
        values = itertools.permutations(SLICE_VALUES, dof) if dof > 1 else (
            (t,) for t in SLICE_VALUES)
        for ts in values:
            if tries >= budget:
                break
            sub = sub0.copy()
            for a, t in zip(combo, ts):
                sub.add_point(a, (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t))
            S = Reduced(R, polys, sub)
            dim = S.dimension()
            if dim > 0:
                break          # these angles do not cut the component: try others
            if dim < 0 and any(is_constant(P, a, constant) for a in combo):
                break          # an angle of the combination is constant on the component
            tries += 1
            if dim < 0:
                continue
            pts = S.real_solutions(ineqs, digits=digits)
            if pts:
                return pts
    if dof == 1:
        return critical_points(system, P, prefer, ineqs, digits, constant)
    return []


def is_constant(P, angle, cache):
    """True when ``angle`` takes finitely many values on ``P`` (cached per angle)."""
    if angle not in cache:
        cache[angle] = any(not g.is_zero and not g.is_constant
                           for g in P.projection([angle]).generators)
    return cache[angle]


def critical_points(system, P, prefer, ineqs, digits, constant, max_minors=40):
    """Real admissible points of a 1-DOF component where its tangent is orthogonal to an angle.

    On a real curve an angle that does not wind around has extreme values, at points
    where the tangent has no component along it (or at singular points): there the
    ``(n-1)``-minors of the generators' Jacobian without that angle's column vanish.  The
    zero-dimensional ideal of those points is solved exactly; ``[]`` when no angle gives
    one (or the minors are too many).
    """
    gens = [g for g in P.trig_generators() if not g.is_constant]
    names = list(system.coordinates)
    size = len(names) - 1
    if len(gens) < size or math.comb(len(gens), size) > max_minors:
        return []
    exprs = [g.to_sympy() for g in gens]
    for a in prefer:
        if is_constant(P, a, constant):
            continue
        cols = [sp.Symbol(v) for v in names if v != a]
        J = sp.Matrix([[sp.diff(e, v) for v in cols] for e in exprs])
        minors = [sp.expand(J.extract(list(rows), list(range(size))).det())
                  for rows in itertools.combinations(range(len(exprs)), size)]
        S = P + [str(m) for m in minors if m != 0]
        if S.dimension() != 0:
            continue
        pts = S.real_solutions(ineqs, digits=digits)
        if pts:
            return pts
    return []


def admissible_fn(system):
    """``f(x) -> bool``: every inequality of the system positive at the vector ``x``."""
    if not system.inequalities:
        return lambda x: True
    f = numeric_function(system.inequalities, system.angles, system.variables)
    return lambda x: bool(np.all(f(x) > 0))


def more_samples(system, gens_fn, gens_jac, x0, dof, admissible, count, rng, scales=None,
                 sizes=None):
    """Nearby points on the component: random tangent steps projected back.

    Steps and Newton's projection are taken in scaled coordinates (variables divided by
    ``scales``, :func:`~mechanisms.numerics.coordinate_scales`; the generators divided by
    their natural ``sizes``, :meth:`~mechanisms.numerics.TrigFunctions.sizes`), so the
    samples are the same configurations in any unit of length.
    """
    D = np.ones(len(x0)) if scales is None else np.asarray(scales, float)
    w = (np.ones(len(np.atleast_1d(gens_fn(x0)))) if sizes is None
         else np.where(np.asarray(sizes, float) > 0, sizes, 1.0))
    fun_w = lambda y: gens_fn(y * D) / w
    jac = lambda y: np.atleast_2d(gens_jac(y * D)) * D[None, :] / w[:, None]
    y0 = np.asarray(x0, float) / D
    out = []
    for k in range(count * 4):
        if len(out) >= count:
            break
        T = tangent_space(jac, y0, dim=dof)
        step = T @ rng.normal(size=dof)
        step *= (0.25 + 0.25 * k) / max(1e-12, np.linalg.norm(step))
        try:
            y = newton_project(fun_w, jac, y0 + step, unit_free=True)
        except NumericsError:
            continue
        x = y * D
        if admissible(x) and np.linalg.norm(y - y0) > 1e-3:
            out.append(wrap_angles(x, len(system.angles)))
    return out
