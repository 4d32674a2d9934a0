"""Real points of a component: exact rational slices, critical points, numerical samples.

A component of dimension ``dof`` is cut by rational points of the circle in ``dof`` of its
angles (``cos a = (1 - t**2)/(1 + t**2)``, ``sin a = 2t/(1 + t**2)``, ``t`` in
:data:`SLICE_VALUES`) and the zero-dimensional slice is solved by the engine's certified
real solving, with the inequalities.  The slice and the component's linear angle relations
are substituted before solving (:class:`~mechanisms.relations.Reduced`): the engine works
in the angles that stay free, and every point keeps its certified digits.  When no angles
cut a component (a mode moving only slider displacements), ordinary variables are sliced
at rational values too (:func:`variable_slice_points`).  Further sample
points (for the characteristics) are numerical: tangent steps projected back by Newton.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import sympy as sp

from .base import compiled_function
from .deadline import as_deadline
from .errors import NumericsError
from .numerics import (DEFAULT_RTOL, TrigFunctions, coordinate_scales, length_scale,
                       newton_project, scaled_jacobian, tangent_space, wrap_angles)
from .relations import Reduced, Substitution

__all__ = ["SLICE_VALUES", "VARIABLE_SLICE_VALUES", "RealSearch", "real_points", "slice_points",
           "variable_slice_points", "critical_points", "is_dependent", "one_dof_real_locus",
           "is_smooth", "admissible_fn", "more_samples", "inequality_certificate",
           "amplitude_certificate"]

#: Half-tangents ``t = tan(a/2)`` of the rational circle points used to slice components.
SLICE_VALUES = (Fraction(1), Fraction(-1), Fraction(1, 2), Fraction(-2), Fraction(2),
                Fraction(-1, 2), Fraction(1, 3), Fraction(-3), Fraction(3, 2), Fraction(-2, 3))

#: Values, in units of the linkage's length scale, at which ordinary variables (slider
#: displacements, lengths) are sliced when no angles cut a component.  A variable may be
#: unbounded while the component's real points lie in a bounded range of it, so the values
#: spread over small and large ones of both signs; 0 comes late (often a special position).
VARIABLE_SLICE_VALUES = (Fraction(1, 2), Fraction(-1, 2), Fraction(1, 3), Fraction(-1, 3),
                         Fraction(1), Fraction(-1), Fraction(2), Fraction(-2), Fraction(0),
                         Fraction(1, 5), Fraction(-1, 5), Fraction(5), Fraction(-5))


@dataclass(frozen=True)
class RealSearch:
    """What the search for admissible real points of a component found.

    Attributes
    ----------
    points : list of CertifiedPoint
        Admissible real points (the first is the mode's sample); empty when none was found.
    real_dimension : int or None
        Local dimension of the real locus at its points: the component's dimension when a
        smooth real point is known, 0 when its real points are proved isolated (a rigid
        configuration), ``None`` when undecided.
    proof : str or None
        Without points: why the component has no admissible real point (an exact
        argument), or ``None`` when nothing was proved (the component is undecided).
    """

    points: list
    real_dimension: int | None = None
    proof: str | None = None


def real_points(system, R, P, dof, ineqs, budget, digits, gens=None, relations=(),
                accept=None, functions=None, deadline=None, dimensions=None):
    """Admissible real points of ``P``, their real dimension, or a proof that there are none.

    0. An inequality constant and ``<= 0`` on ``P`` (``L + 25`` in ``P`` against
       ``L > 0``), or a generator whose constant term outweighs all its other terms
       (:func:`amplitude_certificate`), proves first that there is no admissible point
       (no slice is tried).
    1. Rational slices in angles free on ``P`` (:func:`slice_points`), then, when they
       find nothing, in ordinary variables (:func:`variable_slice_points`).
    2. The real dimension: ``dof`` when a point found is smooth (:func:`is_smooth`: the
       real locus is then a manifold of that dimension near it); else, for a 1-DOF
       component in angles only and without inequalities, decided exactly by
       :func:`one_dof_real_locus` (which also finds points the slices missed).
    3. Without points, a proof that there are none: certified real solving of a
       zero-dimensional ``P``, or :func:`one_dof_real_locus`.  Otherwise the component is
       undecided (``proof`` is ``None``): never silently dropped.

    ``functions`` are the generators compiled (``TrigFunctions(R, gens)``) when the caller
    has them (the analysis builds them once per component, for the mode's samples too).
    ``deadline`` (a :class:`~mechanisms.deadline.Deadline`) is checked at every slice and
    its remaining time passed to the engine calls.  ``dimensions`` (a dict, optional)
    receives the dimension of every angle slice solved (:func:`slice_points`).
    """
    dl = as_deadline(deadline)
    gens = list(gens if gens is not None else P.trig_generators())
    # an inequality constant and <= 0 on P leaves no admissible point on any slice: the
    # proof first spares the slices (and the variable slices after them) that would all fail
    proof = inequality_certificate(P, ineqs) or amplitude_certificate(gens)
    if proof:
        return RealSearch([], None, proof)
    pts = slice_points(system, R, P, dof, ineqs, budget, digits, gens=gens,
                       relations=relations, accept=accept, deadline=dl, dimensions=dimensions)
    compact = not system.variables and not ineqs
    if pts:
        if dof == 0 or any(is_smooth(system, R, gens, dof, p, functions=functions)
                           for p in pts):
            return RealSearch(pts, dof)
        locus = one_dof_real_locus(system, R, P, gens, relations, digits, deadline=dl) if (
            dof == 1 and compact) else None
        if locus is None:
            return RealSearch(pts, None)
        found, rdim, _ = locus
        return RealSearch(found if rdim == 1 else pts, rdim)
    if dof == 0:
        return RealSearch([], None, "certified real solving of the zero-dimensional "
                                    "component finds no admissible real point")
    if dof == 1 and compact:
        locus = one_dof_real_locus(system, R, P, gens, relations, digits, deadline=dl)
        if locus is not None:
            found, rdim, proof = locus
            return RealSearch(found, rdim, proof)
    return RealSearch([], None, None)


def inequality_certificate(P, ineqs):
    """A reason why no point of ``P`` is admissible: an inequality ``q > 0`` with ``q``
    congruent to a constant ``<= 0`` modulo ``P``; ``None`` when there is none."""
    for q in ineqs:
        # the normal form is computed only where it is a constant (constant_modulo decides
        # that on the basis converted for the membership tests)
        c = P.constant_modulo(q)
        if c is not None and c <= 0:
            return f"{q} = {P.reduce(q)} on the whole component, against the inequality {q} > 0"
    return None


def amplitude_certificate(gens):
    """A reason why the generators have no common real zero: one generator in the angles
    alone whose constant term exceeds, in absolute value, the sum of the absolute values of
    its other multiple-angle coefficients (each ``|cos|, |sin| <= 1``, so it never
    vanishes); ``None`` when no generator is so.

    >>> from trigfactor import TrigRing
    >>> R = TrigRing(["x", "y", "z"])
    >>> amplitude_certificate([R("cos(x) + cos(y) + cos(z) + 4")])
    'cos(x) + cos(y) + cos(z) + 4 has no real zero: its constant term 4 exceeds 3, the sum of the absolute values of its other multiple-angle coefficients'
    >>> amplitude_certificate([R("cos(x) + cos(y) + 2")]) is None   # zero at x = y = pi
    True
    """
    for g in gens:
        constant, others = Fraction(0), Fraction(0)
        for (m, _), c in g.fourier().items():
            if not c.is_constant():
                break               # a coefficient depending on a variable: no bound here
            value = abs(Fraction(str(c.leading_coefficient())))
            if any(m):
                others += value
            else:
                constant = value
        else:
            if constant > others:
                return (f"{g} has no real zero: its constant term {constant} exceeds "
                        f"{others}, the sum of the absolute values of its other "
                        f"multiple-angle coefficients")
    return None


def is_smooth(system, R, gens, dof, point, rtol=DEFAULT_RTOL, functions=None):
    """True when the generators' Jacobian has rank ``n - dof`` at ``point`` (a smooth point).

    Computed in scaled coordinates (:func:`~mechanisms.numerics.scaled_jacobian`), so the
    answer does not depend on the unit of length.  At a smooth real point of a component
    defined over the rationals the real locus is a manifold of dimension ``dof``.
    ``functions`` is ``TrigFunctions(R, gens)`` when the caller has it.
    """
    x = np.array([float(point[n]) for n in system.coordinates])
    f = TrigFunctions(R, gens) if functions is None else functions
    length = length_scale(system, x)
    J = scaled_jacobian(f.jacobian(x), coordinate_scales(system, x, length), f.sizes(length))
    sv = np.linalg.svd(np.atleast_2d(J), compute_uv=False)
    rank = int(np.sum(sv > rtol * max(1.0, float(sv[0])))) if sv.size else 0
    return rank == len(x) - dof


def one_dof_real_locus(system, R, P, gens, relations, digits, max_minors=40, deadline=None):
    """The real locus of a 1-DOF component in angles only, decided exactly.

    Returns ``(points, real_dimension, proof)``, or ``None`` when no angle gives a
    zero-dimensional critical set (or the gaps between critical values are too narrow to
    place a rational slice in them).

    The argument: the real locus ``V`` lies in the torus, so it is compact.  Take an angle
    ``a`` not constant on ``P`` and its critical points (:func:`_critical_ideal`: the
    singular points and those where the tangent is orthogonal to ``a``), solved exactly.
    Over an open arc ``I`` of the circle holding no critical value, ``a`` restricted to
    ``V`` is a local diffeomorphism (so its image is open) and proper (``V`` is compact, so
    its image is closed): ``I`` is covered entirely or not at all.  One rational slice
    inside each arc therefore decides: a real point there is smooth (not critical) and the
    real dimension is 1; when no arc is covered, the real points are the critical ones
    (real dimension 0: isolated configurations) or there are none.
    """
    dl = as_deadline(deadline)
    constant = {}
    sub0 = base_substitution(R, relations)
    for a in system.angles:
        dl.check()
        if is_constant(P, a, constant, dl):
            continue
        S = _critical_ideal(system, P, a, max_minors)
        if S is None or S.dimension(timeout=dl.remaining()) != 0:
            continue
        crit = S.real_solutions((), digits=digits, timeout=dl.remaining())
        values = sorted(float(p[a]) for p in crit)
        arcs = _arcs(values)
        if arcs is None:
            return None
        for lo, hi in arcs:
            point = _rational_point_between(lo, hi)
            if point is None:
                return None
            sub = sub0.copy()
            sub.add_point(a, *point)
            dl.check()
            Sl = Reduced(R, gens, sub)
            if Sl.dimension(timeout=dl.remaining()) != 0:
                return None
            pts = Sl.real_solutions((), digits=digits, timeout=dl.remaining())
            if pts:
                return pts, 1, None
        if crit:
            return crit, 0, None
        return [], None, (f"no real critical point of {a} and no real point on a slice "
                          f"of {a}: the compact real locus is empty")
    return None


def _arcs(values, gap=1e-7):
    """Open arcs of the circle between consecutive critical values (``None``: too close)."""
    if not values:
        return [(-math.pi, math.pi)]
    merged = [values[0]]
    for v in values[1:]:
        if v - merged[-1] > 1e-9:
            merged.append(v)
    ends = merged + [merged[0] + 2 * math.pi]
    arcs = [(lo, hi) for lo, hi in zip(ends, ends[1:]) if hi - lo > 1e-9]
    if any(hi - lo < gap for lo, hi in arcs):
        return None
    return arcs


def _rational_point_between(lo, hi, margin=1e-8):
    """An exact rational point ``(cos, sin)`` of the circle strictly inside the arc (lo, hi)."""
    mid = (lo + hi) / 2
    if abs(math.cos(mid / 2)) < 1e-6:               # mid near pi: tan(mid/2) is huge
        if lo + margin < math.pi < hi - margin or lo + margin < -math.pi < hi - margin:
            return Fraction(-1), Fraction(0)
        return None
    for den in (10 ** 4, 10 ** 8, 10 ** 12):
        t = Fraction(math.tan(mid / 2)).limit_denominator(den)
        theta = 2 * math.atan(float(t))
        # the arc may pass through pi: compare on the branch of the arc
        while theta < lo:
            theta += 2 * math.pi
        while theta > hi:
            theta -= 2 * math.pi
        if lo + margin < theta < hi - margin:
            return (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
    return None


def base_substitution(R, relations):
    """The :class:`~mechanisms.relations.Substitution` of a component's relation tuples."""
    sub = Substitution(R)
    for rel in relations:
        sub.add_relation(rel)
    return sub


def slice_points(system, R, P, dof, ineqs, budget, digits, gens=None, relations=(),
                 accept=None, deadline=None, dimensions=None):
    """Admissible real points of ``P`` on rational slices; ``[]`` if none within budget.

    ``gens`` are trig generators of ``P`` and ``relations`` its linear angle relations
    (tuples of :func:`~mechanisms.relations.linear_relations`), used to solve in fewer
    angles.  Angles constant on the component (a slice gives no complex point and the
    projection onto the angle is finite) are skipped without using the budget.  A 1-DOF
    component whose rational slices all miss its real points (a short arc) gets a second
    chance at its critical points (:func:`critical_points`).

    ``accept(point) -> bool`` (optional) keeps only the points it accepts (the analysis
    accepts generic points of the component: Jacobian kernel of dimension ``dof``, so never
    a transition); a slice whose points it all rejects does not end the search, and when
    no slice in the budget has an accepted point the first points found are returned.
    ``deadline`` (:class:`~mechanisms.deadline.Deadline`) is checked at every slice.
    ``dimensions`` (a dict, optional) receives ``{(angles, half-tangents): dimension}``
    of every slice of ``polys`` (with the relations) whose dimension was computed.
    """
    dl = as_deadline(deadline)
    polys = list(gens if gens is not None else P.trig_generators())
    sub0 = base_substitution(R, relations)
    if dof == 0:
        return Reduced(R, polys, sub0).real_solutions(ineqs, digits=digits,
                                                      timeout=dl.remaining())
    prefer = list(system.plane or ()) + [a for a in system.angles if a not in (system.plane or ())]
    tries = 0
    fallback = []          # points found that ``accept`` rejected (returned if nothing better)
    constant = {a: True for a, (f, _) in sub0.forms.items() if not f}
    for combo in itertools.combinations(prefer, dof):
        # only angles free on the component are sliced (a transcendence basis): angles
        # tied on it (two legs of a parallelogram) meet its real points on no slice of
        # independent rational values, and would spend the budget for nothing
        if not _independent(sub0, combo):
            continue           # the relations tie these angles: their slices are empty
        values = itertools.permutations(SLICE_VALUES, dof) if dof > 1 else (
            (t,) for t in SLICE_VALUES)
        for ts in values:
            if tries >= budget:
                break
            dl.check()
            sub = sub0.copy()
            for a, t in zip(combo, ts):
                sub.add_point(a, (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t))
            S = Reduced(R, polys, sub)
            dim = S.dimension(timeout=dl.remaining())
            if dimensions is not None:
                dimensions[(tuple(combo), tuple(ts))] = dim
            if dim > 0:
                break          # these angles do not cut the component: try others
            if dim < 0 and (any(is_constant(P, a, constant, dl) for a in combo)
                            or is_dependent(P, combo, constant, dl)):
                break          # the angles are not independent on the component
            tries += 1
            if dim < 0:
                continue
            pts = S.real_solutions(ineqs, digits=digits, timeout=dl.remaining())
            good = [p for p in pts if accept(p)] if accept is not None and pts else pts
            if good:
                return good
            fallback = fallback or pts
    if fallback:
        return fallback
    if dof == 1:
        pts = critical_points(system, P, prefer, ineqs, digits, constant, deadline=dl)
        if pts:
            return pts
    # only when the angles found nothing (so no analysis that found points changes): the
    # free directions may need ordinary variables (a mode moving only slider displacements)
    return variable_slice_points(system, R, polys, sub0, prefer, dof, ineqs, digits, accept,
                                 deadline=dl)


def variable_slice_points(system, R, polys, sub0, angles, dof, ineqs, digits, accept=None,
                          deadline=None):
    """Admissible real points on slices fixing at least one ordinary variable.

    Each combination of ``dof`` coordinates holding at least one variable of the system is
    sliced at rational values: angles at the circle points of :data:`SLICE_VALUES`,
    variables at :data:`VARIABLE_SLICE_VALUES` times the linkage's length scale (rounded
    to a rational), so the slices do not depend on the unit of length.  Coordinates that
    do not cut the component (a zero-dimensional slice is needed) are skipped.  ``accept``
    and ``deadline`` as in :func:`slice_points`; ``[]`` when no slice has a real admissible
    point.

    Examples
    --------
    >>> import trigfactor as tf
    >>> from mechanisms.base import MechanismSystem
    >>> x, y = sp.symbols("x y")
    >>> s = MechanismSystem("circle", (), (), ("x", "y"), (x**2 + y**2 - 4,))
    >>> R = tf.TrigRing([], variables=["x", "y"])
    >>> pts = variable_slice_points(s, R, R.parse_all(s.equations), Substitution(R), [], 1,
    ...                             (), 10)
    >>> p = pts[0]                   # x sliced at 1/2 of the scale 4/3 (sqrt(2), rounded)
    >>> round(p["x"], 6), round(p["x"] ** 2 + p["y"] ** 2, 9)
    (0.666667, 4.0)
    """
    if not system.variables or dof == 0:
        return []
    dl = as_deadline(deadline)
    scale = _variable_scale(system)
    fallback = []
    coords = list(angles) + list(system.variables)
    for combo in itertools.combinations(coords, dof):
        if not any(c in system.variables for c in combo):
            continue
        if not _independent(sub0, [c for c in combo if c not in system.variables]):
            continue
        choices = [SLICE_VALUES if c not in system.variables else
                   tuple(v * scale for v in VARIABLE_SLICE_VALUES) for c in combo]
        # a bounded number of slices per combination (several, since an unbounded
        # variable meets the real points only on some of them)
        for ts in itertools.islice(itertools.product(*choices), 2 * len(VARIABLE_SLICE_VALUES)):
            dl.check()
            sub = sub0.copy()
            fixed = []
            for c, t in zip(combo, ts):
                if c in system.variables:
                    fixed.append(R.var(c) - R.parse(sp.Rational(t.numerator, t.denominator)))
                else:
                    sub.add_point(c, (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t))
            S = Reduced(R, list(polys) + fixed, sub)
            dim = S.dimension(timeout=dl.remaining())
            if dim > 0:
                break          # these coordinates do not cut the component: try others
            if dim < 0:
                continue       # this value misses the component (or its complex points)
            pts = S.real_solutions(ineqs, digits=digits, timeout=dl.remaining())
            good = [p for p in pts if accept(p)] if accept is not None and pts else pts
            if good:
                return good
            fallback = fallback or pts
    return fallback


def _variable_scale(system):
    """A rational length scale for the variables: where the equations' terms balance.

    For each equation, a polynomial in the variables (sines and cosines count 1), the
    size ``(c_0 / c_d)**(1/d)`` at which its constant terms (total absolute coefficient
    ``c_0``) and its terms of top degree ``d`` (``c_d``) are of one size: 3 for
    ``s**2 + u**2 - 9``.  The largest of these and of the configuration's size with every
    coordinate 0 (:func:`~mechanisms.numerics.length_scale`), rounded to a rational.
    """
    names = [sp.Symbol(v) for v in system.variables]
    sizes = [length_scale(system, {n: 0.0 for n in system.coordinates})]
    for eq in system.equations:
        terms = sp.Poly(sp.expand(eq), *names).terms()
        by_degree = {}
        for monom, coeff in terms:
            size = sum(abs(float(t.as_coeff_Mul()[0])) for t in sp.Add.make_args(coeff))
            by_degree[sum(monom)] = by_degree.get(sum(monom), 0.0) + size
        top = max(by_degree, default=0)
        if top > 0 and by_degree.get(0):
            sizes.append((by_degree[0] / by_degree[top]) ** (1.0 / top))
    big = max(s for s in sizes if math.isfinite(s))
    return Fraction(big).limit_denominator(4) or Fraction(1)


def _independent(sub, combo):
    """False when the linear relations of ``sub`` make the angles of ``combo`` dependent.

    Each angle is a form in the free angles (itself when free); slicing dependent angles
    at independent rational points gives the empty set (``phi_b = pi - phi_a`` sliced in
    both ``phi_a`` and ``phi_b``), which would spend the whole budget on one combination.
    """
    rows = []
    for a in combo:
        form = sub.forms[a][0] if a in sub.forms else {a: 1}
        rows.append(form)
    cols = sorted({b for f in rows for b in f})
    if len(cols) < len(rows):
        return False
    M = sp.Matrix([[f.get(b, 0) for b in cols] for f in rows])
    return M.rank() == len(rows)


def is_constant(P, angle, cache, deadline=None):
    """True when ``angle`` takes finitely many values on ``P`` (cached per angle)."""
    if angle not in cache:
        left = as_deadline(deadline).remaining()
        cache[angle] = any(not g.is_zero and not g.is_constant
                           for g in P.projection([angle], timeout=left).generators)
    return cache[angle]


def is_dependent(P, angles, cache, deadline=None):
    """True when the ``angles`` are algebraically dependent on ``P`` (cached per set).

    They are when the projection of ``P`` onto them is not the whole torus of these
    angles: some non-zero polynomial in them alone lies in ``P``.  One angle: as
    :func:`is_constant`.
    """
    key = tuple(angles)
    if len(key) == 1:
        return is_constant(P, key[0], cache, deadline)
    if key not in cache:
        left = as_deadline(deadline).remaining()
        cache[key] = any(not g.is_zero and not g.is_constant
                         for g in P.projection(list(key), timeout=left).generators)
    return cache[key]


def _critical_ideal(system, P, angle, max_minors):
    """``P`` plus the ``(n-1)``-minors of its generators' Jacobian without ``angle``'s column.

    Its points are the singular points of ``P`` and the smooth points where the tangent has
    no component along ``angle``; ``None`` when the minors are too many.
    """
    gens = [g for g in P.trig_generators() if not g.is_constant]
    names = list(system.coordinates)
    size = len(names) - 1
    if len(gens) < size or math.comb(len(gens), size) > max_minors:
        return None
    exprs = [g.to_sympy() for g in gens]
    cols = [sp.Symbol(v) for v in names if v != angle]
    J = sp.Matrix([[sp.diff(e, v) for v in cols] for e in exprs])
    minors = [sp.expand(J.extract(list(rows), list(range(size))).det())
              for rows in itertools.combinations(range(len(exprs)), size)]
    return P + [str(m) for m in minors if m != 0]


def critical_points(system, P, prefer, ineqs, digits, constant, max_minors=40, deadline=None):
    """Real admissible points of a 1-DOF component where its tangent is orthogonal to an angle.

    On a real curve an angle that does not wind around has extreme values, at points
    where the tangent has no component along it (or at singular points): there the
    ``(n-1)``-minors of the generators' Jacobian without that angle's column vanish.  The
    zero-dimensional ideal of those points is solved exactly; ``[]`` when no angle gives
    one (or the minors are too many).
    """
    dl = as_deadline(deadline)
    for a in prefer:
        dl.check()
        if is_constant(P, a, constant, dl):
            continue
        S = _critical_ideal(system, P, a, max_minors)
        if S is None:
            return []
        if S.dimension(timeout=dl.remaining()) != 0:
            continue
        pts = S.real_solutions(ineqs, digits=digits, timeout=dl.remaining())
        if pts:
            return pts
    return []


def admissible_fn(system):
    """``f(x) -> bool``: every inequality of the system positive at the vector ``x``."""
    if not system.inequalities:
        return lambda x: True
    # signs only: compiled directly (base.compiled_function), not by lambdify
    f = compiled_function(system.inequalities, system.angles, system.variables)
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
    T = None
    for k in range(count * 4):
        if len(out) >= count:
            break
        if T is None:           # the tangent space at y0: the same for every step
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
