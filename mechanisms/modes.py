"""Data of one motion mode: characteristics, inactive joints, concise equations, id and name.

For a component with an admissible real point (:mod:`mechanisms.sampling`): characteristics
(:mod:`mechanisms.characteristics`) found at sample points and confirmed exactly with
``contains`` on the component; inactive joints (relative angle stationary along the
tangent space, a rational constant confirmed exactly); concise equations (``projection``
onto the system's plane, else the linear angle relations and the trig generators they do
not imply); the id and name from the system's ``mode_namer`` (never from a list position).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from . import characteristics as ch
from .conditions import RingConditions
from .numerics import TrigFunctions, coordinate_scales, length_scale, tangent_space
from .relations import relation_elements, relation_polys
from .report import Mode
from .sampling import more_samples

__all__ = ["mode_data", "assign_ids", "joint_functions", "RIGID"]

#: How a mode whose real points are isolated (real dimension 0) is described.
RIGID = "rigid (isolated real configurations)"


def _strs(polys):
    return tuple(str(p) for p in polys)


def mode_data(system, R, P, dof, gens, relations, sol, admissible, samples, rng, joints=None,
              *, contains=None, conditions=None, real_dimension=None, functions=None,
              slice_dimensions=None):
    """The fields of a :class:`~mechanisms.report.Mode` (``id`` None unless the system names it).

    ``relations`` are the component's linear angle relations
    (:func:`~mechanisms.relations.linear_relations`), ``sol`` its admissible real point;
    ``joints`` the joints' ``(cos, sin)`` as :class:`~mechanisms.numerics.TrigFunctions` of
    ``R`` (:func:`joint_functions`, built once per analysis; default: built here).
    ``contains`` is ``P``'s membership test (default ``P.contains``) and ``conditions`` the exact
    conditions of characteristics in ``R`` (a :class:`~mechanisms.conditions.RingConditions`,
    shared by the modes of one analysis; default: built here).  ``real_dimension`` is the
    local dimension of the real locus (:class:`~mechanisms.sampling.RealSearch`): 0 for a
    component whose real points are isolated (a rigid configuration, nothing moves: no
    tangent directions, every joint inactive), ``None`` when undecided.  ``functions`` are
    ``gens`` compiled (``TrigFunctions(R, gens)``) when the caller has them;
    ``slice_dimensions`` the dimensions of the slices of ``gens`` the search for real
    points solved (:func:`~mechanisms.sampling.real_points`), reused by the projection test.
    """
    if joints is None:
        joints = joint_functions(system, R)
    contains = contains or P.contains
    conditions = conditions or RingConditions(system, R)
    # compiled from the ring: no sympy round trip
    gfun = TrigFunctions(R, gens) if functions is None else functions
    gjac = gfun.jacobian
    x0 = np.array([float(sol[n]) for n in system.coordinates])
    # one unit of length for the mode (its sample's size): every numeric step below is
    # taken in coordinates scaled by it, so nothing depends on the unit of length
    length = length_scale(system, x0)
    scales, sizes = coordinate_scales(system, x0, length), gfun.sizes(length)
    # a rigid component (isolated real points) has no real tangent directions
    moving = dof if real_dimension is None else real_dimension
    pts = [x0] + more_samples(system, gfun, gjac, x0, moving, admissible, samples, rng,
                              scales=scales, sizes=sizes)
    tangents = [tangent_space(gjac, x, dim=moving, scales=scales, sizes=sizes) for x in pts]
    chars = _intersect_chars([ch.configuration_characteristics(system, x) for x in pts])
    chars = _confirm(chars, contains, conditions)
    inactive, inactive_exact = _inactive(system, pts, tangents, joints, contains, conditions)
    chars["exact"].update({f"inactive {k}": v for k, v in inactive_exact.items()})
    generators = _strs(gens)        # printed once: the concise equations reuse the texts
    equations = (_plane_equations(system, P, dof, relations, gens, slice_dimensions)
                 or _concise(R, gens, relations, generators))
    info = {"dof": dof, "characteristics": chars, "inactive_joints": list(inactive),
            "equations": list(equations), "relations": [r for _, r in relations],
            "real_dimension": real_dimension,
            "sample": dict(zip(system.coordinates, (float(v) for v in x0)))}
    mid, name = system.mode_namer(info) if system.mode_namer else (None, None)
    if name is None:
        name = _generic_name(chars, inactive)
    desc = ch.describe(system, chars)
    if real_dimension == 0 and dof > 0:
        desc = f"{RIGID} (complex dimension {dof}); {desc}"
    elif real_dimension is None:
        desc = f"real dimension undecided; {desc}"
    if inactive:
        desc += f"; inactive joints {', '.join(inactive)}"
    sample = dict(zip(system.coordinates, (float(v) for v in x0)))
    return dict(id=mid, name=name, dof=dof, real_dimension=real_dimension, equations=equations,
                generators=generators, relations=tuple(r[0] for r in relations),
                inactive_joints=tuple(inactive), characteristics=chars,
                description=desc, sample=sample,
                samples=tuple(dict(zip(system.coordinates, map(float, x))) for x in pts[1:]),
                ideal=P)


def joint_functions(system, R):
    """The joints' ``(cos, sin)`` (in joint order) as :class:`TrigFunctions` of ``R``."""
    # parsed together: the joints' expressions share most of their subexpressions
    return TrigFunctions(R, R.parse_all([e for j in system.joints for e in (j.cos, j.sin)]))


def _intersect_chars(list_of_chars):
    first = list_of_chars[0]
    chains = {}
    for name in first["chains"]:
        # "folded" is the common limit of parallelograms and anti-parallelograms: a sample
        # where a chain happens to be folded does not contradict the others (the shape is
        # then confirmed exactly on the component by _confirm)
        seen = {c["chains"][name] for c in list_of_chars}
        proper = seen - {"folded"}
        chains[name] = (proper.pop() if len(proper) == 1 else "folded" if not proper
                        else "general")
    syms = {k: v for k, v in first["symmetries"].items()
            if all(k in c["symmetries"] for c in list_of_chars)}
    coinc = [p for p in first["coincident"] if all(p in c["coincident"] for c in list_of_chars)]
    extra = {k: v for k, v in first.items() if k not in ("chains", "symmetries", "coincident")
             and all(c.get(k) == v for c in list_of_chars)}
    return {"chains": chains, "symmetries": syms, "coincident": coinc, **extra}


def _confirm(chars, contains, conditions):
    """Keep the characteristics whose exact conditions lie in the component; record them.

    ``contains`` is the component's membership test, ``conditions`` a
    :class:`~mechanisms.conditions.RingConditions` (the conditions as ring elements).
    """
    holds = lambda polys: all(contains(p) for p in polys)
    exact = {}
    chains = {}
    for name, shape in chars["chains"].items():
        conds = conditions.chain(tuple(name.split("-")), shape)
        ok = bool(conds) and holds(conds)
        chains[name] = shape if ok or not conds else "general"
        exact[f"chain {name}"] = ok
    syms = {}
    for kind, perm in chars["symmetries"].items():
        ok = holds(conditions.symmetry(kind, perm))
        exact[f"symmetry {kind}"] = ok
        if ok:
            syms[kind] = perm
    coinc = []
    for pair in chars["coincident"]:
        ok = holds(conditions.coincidence(pair))
        exact[f"coincident {pair[0]}={pair[1]}"] = ok
        if ok:
            coinc.append(pair)
    return {**chars, "chains": chains, "symmetries": syms, "coincident": coinc, "exact": exact}


def _inactive(system, samples, tangents, joints, contains, conditions):
    names = None
    for x, T in zip(samples, tangents):
        found = set(ch.inactive_joints(system, x, T, joints=joints, scaled=True))
        names = found if names is None else names & found
    names = names or set()
    vals = joints(samples[0])
    exact = {}
    for i, j in enumerate(system.joints):
        if j.name not in names:
            continue
        c0, s0 = (Fraction(float(v)).limit_denominator(1000) for v in vals[2 * i:2 * i + 2])
        if abs(float(c0) - vals[2 * i]) < 1e-9 and abs(float(s0) - vals[2 * i + 1]) < 1e-9:
            cos_j, sin_j = conditions.joint(i)
            exact[j.name] = contains(cos_j - c0) and contains(sin_j - s0)
    return [j.name for j in system.joints if j.name in names], exact


def _plane_equations(system, P, dof, relations, gens=None, known=None):
    """Generators of the projection onto the system's plane (its linear relations if enough).

    ``gens`` are generators of ``P`` (its trig generators), for :func:`_relation_is_projection`
    (``known``: slice dimensions already computed, as there).
    """
    if not system.plane or dof >= len(system.plane):
        return ()
    mine = [(t, r) for t, r in relations if set(r[0]) <= set(system.plane)]
    if mine and gens is not None and _relation_is_projection(system, P, dof, gens, relations,
                                                              mine, known):
        return tuple(t for t, _ in mine)
    Pp = P.projection(list(system.plane))
    if mine:
        polys = [q for _, r in mine for q in relation_polys(r)]
        if Pp.ring.ideal(polys) == Pp:
            return tuple(t for t, _ in mine)
    proj = [p for p in Pp.trig_generators() if not p.is_zero]
    if proj and not (len(proj) == 1 and proj[0].is_constant):
        return _strs(proj)
    return ()


def _relation_is_projection(system, P, dof, gens, relations, mine, known=None):
    """True when one linear relation of the plane generates the projection ``Pp`` (proved).

    For a curve (``dof`` 1) in a plane of two angles and one relation ``u = c`` of the
    plane (``u`` one angle or a sum or difference of two): its ideal ``Q`` is prime of
    dimension 1 (the coordinate ring is that of a circle), and ``Q`` lies in ``Pp``, a
    prime (``P`` is).  So ``Pp = Q`` unless ``Pp`` is a point, i.e. both plane angles take
    finitely many values on ``P``.  A plane angle ``a`` takes infinitely many when ``P``
    cut by ``a = pi/2`` is zero-dimensional: a constant angle gives either the empty set
    or all of ``P`` (dimension 1).  The slice is solved with the component's relations
    substituted (:class:`~mechanisms.relations.Reduced`, the same dimension), much cheaper
    than the elimination; False (the caller eliminates) when no slice decides.  ``known``
    holds dimensions of slices of ``gens`` with the same relations already solved
    (``{((angle,), (t,)): dimension}``, ``t`` the half-tangent: ``a = pi/2`` is ``t = 1``,
    the real-points search's first slice of a plane angle), reused instead of solved again.
    """
    plane = list(system.plane)
    R = P.ring
    if dof != 1 or len(plane) != 2 or len(mine) != 1 or any(d != 1 for d in R.denominators):
        return False
    from .relations import Reduced
    from .sampling import base_substitution
    for a in plane:
        dim = (known or {}).get(((a,), (Fraction(1),)))
        if dim is None:
            sub = base_substitution(R, [r for _, r in relations])
            sub.add_point(a, 0, 1)
            dim = Reduced(R, list(gens), sub).dimension()
        if dim == 0:
            return True
    return False


def _concise(R, gens, relations, texts=None):
    """Linear relations first, then only the generators they do not already imply.

    ``texts`` are the generators printed (``str``), when the caller has them.
    """
    texts = texts if texts is not None else _strs(gens)
    kept = [text for text, _ in relations]
    polys = [q for _, r in relations for q in relation_elements(R, r)]
    ideal = R.ideal(polys) if polys else None        # rebuilt only when a generator is kept
    for g, text in zip(gens, texts):
        if ideal is not None and ideal.contains(g):
            continue
        polys.append(g)
        kept.append(text)
        ideal = None if g is gens[-1] else R.ideal(polys)
    return tuple(kept)


def _generic_name(chars, inactive):
    """A name from the characteristics when the system has no mode namer (or it abstains)."""
    shapes = sorted(set(chars.get("chains", {}).values()) - {"general"})
    parts = []
    if len(shapes) == 1:
        parts.append(shapes[0] if len(chars["chains"]) == 1 else f"all {shapes[0]}s")
    parts += [f"{k} symmetric" for k in chars.get("symmetries", {})]
    if chars.get("coincident"):
        parts.append("coincident links")
    if inactive:
        parts.append("inactive " + ",".join(inactive))
    return ", ".join(parts) or None


def assign_ids(modes):
    """:class:`~mechanisms.report.Mode` objects sorted by id; unnamed modes get the next free ids."""
    used = {m["id"] for m in modes if m["id"] is not None}
    taken, out = set(), []
    nxt = max(used, default=0) + 1
    for m in sorted(modes, key=lambda m: (m["id"] is None, m["id"] or 0, -m["dof"],
                                          m["equations"])):
        if m["id"] is None or m["id"] in taken:
            m = {**m, "id": nxt, "name": m["name"] or f"mode {nxt}"}
            nxt += 1
        taken.add(m["id"])
        out.append(Mode(**m))
    return sorted(out, key=lambda m: m.id)
