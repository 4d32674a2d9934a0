"""Reconfiguration analysis of a linkage, built on :mod:`trigfactor`'s public API only.

:func:`analyze` takes a :class:`~mechanisms.base.MechanismSystem` and returns a
:class:`Report`:

1. **Motion modes** -- the minimal primes of the loop equations (``minimal_primes``) that
   have a real point satisfying the inequalities.  Real points are found exactly: the
   component is cut by rational points of the circle in ``dof`` of its angles
   (``cos a = (1 - t**2)/(1 + t**2)``, ``sin a = 2t/(1 + t**2)``, ``t = 1, -1, 1/2, ...``)
   and the zero-dimensional slice is solved by ``real_solutions`` with the inequalities.
   A component is discarded when no slice out of ``slice_budget`` has an admissible real
   point (its reason is kept in :attr:`Report.discarded`).
2. For each mode: DOF (``dimension``); concise equations (``projection`` onto the system's
   plane, else ``trig_generators``); characteristics (:mod:`mechanisms.characteristics`)
   found at sample points and confirmed exactly with ``contains`` on the component;
   inactive joints (relative angle stationary along the tangent space of the component);
   the id and name from the system's ``mode_namer`` (never from the list position).
3. **Transitions** -- the real admissible points of ``P_i + P_j`` for every pair of modes
   (zero-dimensional sums), merged over pairs, with the instantaneous DOF (kernel dimension
   of the constraint Jacobian) and labels ``T(2^4) I``, ``T(2^4) II``... (points of one set
   of modes ordered by their coordinates mapped to [0, 2 pi)).  Pairs with no common
   admissible real point are listed in :attr:`Report.no_transitions`.

4. **Sections** -- a system may contribute extra parts of the report through a method
   ``report_sections(report) -> [Section, ...]`` (the four-bar's real circuits, the n-RR
   parallelogram's structure configurations).  Each :class:`Section` is its own JSON key and
   its own titled text block, never mixed into the modes.

The engine is imported when :func:`analyze` runs, so the rest of the package works without it.
"""

from __future__ import annotations

import itertools
import json
import math
import textwrap
import time
from dataclasses import dataclass, field, replace
from fractions import Fraction

import numpy as np
import sympy as sp

from . import characteristics as ch
from .base import numeric_function, numeric_jacobian
from .errors import AnalysisError, NumericsError
from .numerics import instantaneous_dof, max_residual, newton_project, tangent_space, wrap_angles

__all__ = ["Mode", "Transition", "Section", "Report", "analyze", "decompose", "angle_blocks",
           "SLICE_VALUES", "DIRECT_BUDGET", "roman"]

#: Seconds a fiber-product sum of two blocks gets before it is split by a resultant
#: (see :func:`decompose`).
DIRECT_BUDGET = 15.0

#: Half-tangents ``t = tan(a/2)`` of the rational circle points used to slice components.
SLICE_VALUES = (Fraction(1), Fraction(-1), Fraction(1, 2), Fraction(-2), Fraction(2),
                Fraction(-1, 2), Fraction(1, 3), Fraction(-3), Fraction(3, 2), Fraction(-2, 3))


def roman(n):
    """Roman numeral of a small positive integer.

    Examples
    --------
    >>> [roman(k) for k in (1, 2, 3, 4, 9, 14)]
    ['I', 'II', 'III', 'IV', 'IX', 'XIV']
    """
    out = ""
    for value, sym in ((10, "X"), (9, "IX"), (5, "V"), (4, "IV"), (1, "I")):
        while n >= value:
            out += sym
            n -= value
    return out


@dataclass(frozen=True)
class Mode:
    """One motion mode of a linkage.

    Attributes
    ----------
    id, name, dof
    equations : tuple of str
        Concise equations, each meaning ``= 0``: on the system's plane when the projection
        is not zero (``phi_a + psi_a`` for the kite), else linear angle relations (mod 2 pi)
        followed by the trig generators they do not imply.
    generators : tuple of str
        Trig generators of the whole component (exact, from ``trig_generators``).
    relations : tuple of str
        Linear angle relations ``a +- b - c`` (``c`` in {0, pi}) holding on the component.
    inactive_joints : tuple of str
    characteristics : dict
        ``chains`` (name -> shape), ``symmetries`` (kinds), ``coincident`` (pairs),
        ``exact`` (the characteristics confirmed on the component by ideal membership).
    description : str
    sample : dict
        An admissible real configuration on the mode (from the engine).
    samples : tuple of dict
        Further sample configurations (numerical, on the component).
    """

    id: int
    name: str
    dof: int
    equations: tuple
    generators: tuple
    inactive_joints: tuple
    characteristics: dict
    description: str
    sample: dict
    samples: tuple = ()
    relations: tuple = ()
    ideal: object = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Transition:
    """A real configuration on two or more modes.

    Attributes
    ----------
    label : str
        ``T(2^4) I``: the ids of all modes through the point, then a roman numeral when
        several points share these modes (ordered by coordinates mapped to [0, 2 pi)).
    modes : tuple of int
    configuration : dict
        Certified values (``digits`` correct digits), angles in (-pi, pi].
    instantaneous_dof : int
        Kernel dimension of the constraint Jacobian (:func:`~mechanisms.numerics.instantaneous_dof`).
    characteristics : dict
        As :func:`~mechanisms.characteristics.configuration_characteristics`.
    description : str
    residual : float
        Largest loop-equation residual at the configuration (a float check).
    """

    label: str
    modes: tuple
    configuration: dict
    instantaneous_dof: int
    characteristics: dict
    description: str
    residual: float


@dataclass(frozen=True)
class Section:
    """An extra part of a report contributed by the system (``report_sections``).

    Attributes
    ----------
    key : str
        Its JSON key (must not be one of the standard keys).
    title : str
        Heading of its text block.
    data : object
        JSON-ready value.
    text : str
        Human-readable block.

    Examples
    --------
    >>> Section("circuits", "Circuits", [], "none").key
    'circuits'
    """

    key: str
    title: str
    data: object
    text: str


@dataclass(frozen=True)
class Report:
    """Result of :func:`analyze`; :meth:`to_json` follows the schema of issue 5.

    Attributes
    ----------
    mechanism, parameters, coordinates
    modes : tuple of Mode
        Sorted by id.
    transitions : tuple of Transition
        Two-mode transitions first, then by mode ids and numeral.
    no_transitions : tuple of (int, int)
        Pairs of modes sharing no admissible real point.
    discarded : tuple of dict
        Components without an admissible real point (``dof``, ``generators``, ``reason``).
    positive_dimensional_intersections : tuple of ((int, int), int)
        Pairs of modes meeting in a set of positive dimension (not solved for points).
    timings : dict
        Seconds per step.
    strategy, components
        How the loop equations were decomposed, and into how many minimal primes.
    system : MechanismSystem
    sections : tuple of Section
        Extra parts contributed by the system (a JSON key and a text block each).
    """

    mechanism: str
    parameters: dict
    coordinates: tuple
    modes: tuple
    transitions: tuple
    no_transitions: tuple
    discarded: tuple = ()
    positive_dimensional_intersections: tuple = ()
    timings: dict = field(default_factory=dict)
    system: object = field(default=None, compare=False, repr=False)
    strategy: str = ""
    components: int = 0
    sections: tuple = ()

    def section(self, key):
        """The :class:`Section` with a given JSON key."""
        for sec in self.sections:
            if sec.key == key:
                return sec
        raise KeyError(key)

    def mode(self, mode_id):
        """The mode with a given id."""
        for m in self.modes:
            if m.id == mode_id:
                return m
        raise KeyError(mode_id)

    def to_dict(self):
        """JSON-ready dict (configuration values as floats, angles in (-pi, pi])."""
        out = {
            "mechanism": self.mechanism,
            "parameters": {k: str(v) for k, v in self.parameters.items()},
            "coordinates": list(self.coordinates),
            "modes": [{
                "id": m.id, "dof": m.dof, "name": m.name, "equations": list(m.equations),
                "generators": list(m.generators), "relations": list(m.relations),
                "inactive_joints": list(m.inactive_joints),
                "characteristics": m.description,
                "chains": dict(m.characteristics.get("chains", {})),
                "symmetries": list(m.characteristics.get("symmetries", ())),
                "coincident_points": [list(p) for p in m.characteristics.get("coincident", ())],
                "exact_checks": dict(m.characteristics.get("exact", {})),
                "sample_configuration": {k: float(v) for k, v in m.sample.items()},
            } for m in self.modes],
            "transitions": [{
                "label": t.label, "modes": list(t.modes),
                "configuration": {k: float(v) for k, v in t.configuration.items()},
                "instantaneous_dof": t.instantaneous_dof, "characteristics": t.description,
                "loop_residual": t.residual,
            } for t in self.transitions],
            "no_transitions": [list(p) for p in self.no_transitions],
            "positive_dimensional_intersections": [
                {"modes": list(m), "dimension": d} for m, d in self.positive_dimensional_intersections],
            "discarded_components": [dict(d) for d in self.discarded],
            "decomposition": {"strategy": self.strategy, "components": self.components},
            "timings": {k: round(v, 3) for k, v in self.timings.items()},
        }
        for sec in self.sections:
            if sec.key in out:
                raise AnalysisError(f"report section key {sec.key!r} clashes with a standard key")
            out[sec.key] = sec.data
        return out

    def to_json(self, indent=2):
        """The report as one JSON document."""
        return json.dumps(self.to_dict(), indent=indent)

    def table1(self, width=150):
        """Table 1: the motion modes, as text."""
        rows = [(str(m.id), str(m.dof), m.name, "; ".join(f"{e} = 0" for e in m.equations),
                 ", ".join(m.inactive_joints) or "none", m.description) for m in self.modes]
        return _table(("Mode", "DOF", "Name", "Equations", "Inactive joints", "Characteristics"),
                      rows, (4, 3, 20, 50, 9, 50), width)

    def table2(self, width=150):
        """Table 2: the transition configurations, as text."""
        names = list(self.coordinates)
        rows = [(t.label, ",".join(map(str, t.modes)),
                 "  ".join(f"{n}={t.configuration[n]:.4f}" for n in names),
                 str(t.instantaneous_dof), t.description) for t in self.transitions]
        table = _table(("Transition", "Modes", "Configuration", "Inst. DOF", "Characteristics"),
                       rows, (15, 7, 45, 5, 55), width)
        if self.no_transitions:
            pairs = ", ".join(f"{a} and {b}" for a, b in self.no_transitions)
            table += f"\nNo transition configurations between modes {pairs}."
        return table

    def text(self):
        """Human-readable report: header, Table 1, Table 2."""
        params = ", ".join(f"{k} = {v}" for k, v in self.parameters.items())
        head = f"{self.mechanism} ({params}); coordinates {', '.join(self.coordinates)}"
        parts = [head, "Table 1. Motion modes", self.table1(),
                 "Table 2. Transition configurations", self.table2()]
        for sec in self.sections:
            parts += [sec.title, sec.text]
        return "\n\n".join(parts)


def _table(headers, rows, widths, total):
    widths = [max(w, len(h)) for w, h in zip(widths, headers)]
    cells = [[textwrap.wrap(c, w) or [""] for c, w in zip(row, widths)] for row in rows]
    line = lambda parts: " | ".join(p.ljust(w) for p, w in zip(parts, widths)).rstrip()
    out = [line(headers), "-+-".join("-" * w for w in widths)]
    for row in cells:
        for k in range(max(len(c) for c in row)):
            out.append(line([c[k] if k < len(c) else "" for c in row]))
    return "\n".join(out)


# -- engine helpers -----------------------------------------------------------------------

def _engine():
    try:
        import trigfactor
        return trigfactor
    except ImportError as exc:  # pragma: no cover - depends on the installation
        raise AnalysisError(f"the trigfactor engine is not available: {exc}") from None


def _to_ring(R, expr):
    return R.parse(str(expr))


def _strs(polys):
    return tuple(str(p) for p in polys)


def _point_vector(system, sol):
    return np.array([float(sol[n]) for n in system.coordinates])


def _slice_points(system, R, P, dof, ineqs, budget, digits):
    """Admissible real points of ``P`` on rational slices; ``[]`` if none within budget.

    Angles constant on the component (a slice gives no complex point and the projection
    onto the angle is finite) are skipped without using the budget.  A 1-DOF component
    whose rational slices all miss its real points (a short arc) gets a second chance at
    its critical points (:func:`_critical_points`).
    """
    if dof == 0:
        return list(P.real_solutions(ineqs, digits=digits))
    prefer = list(system.plane or ()) + [a for a in system.angles if a not in (system.plane or ())]
    tries = 0
    constant = {}
    for combo in itertools.combinations(prefer, dof):
        values = itertools.permutations(SLICE_VALUES, dof) if dof > 1 else (
            (t,) for t in SLICE_VALUES)
        for ts in values:
            if tries >= budget:
                break
            eqs = []
            for a, t in zip(combo, ts):
                c, s = (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
                eqs += [f"cos({a}) - ({c})", f"sin({a}) - ({s})"]
            S = P + eqs
            dim = S.dimension()
            if dim > 0:
                break          # these angles do not cut the component: try others
            if dim < 0 and any(_is_constant(P, a, constant) for a in combo):
                break          # an angle of the combination is constant on the component
            tries += 1
            if dim < 0:
                continue
            pts = S.real_solutions(ineqs, digits=digits)
            if pts:
                return pts
    if dof == 1:
        return _critical_points(system, P, prefer, ineqs, digits, constant)
    return []


def _fixes(P, name):
    """True when the coordinate ``name`` takes finitely many values on the prime ``P``."""
    return any(not g.is_zero and not g.is_constant for g in P.projection([name]).generators)


def _is_constant(P, angle, cache):
    """True when ``angle`` takes finitely many values on ``P`` (cached per angle)."""
    if angle not in cache:
        cache[angle] = _fixes(P, angle)
    return cache[angle]


def _critical_points(system, P, prefer, ineqs, digits, constant, max_minors=40):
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
        if _is_constant(P, a, constant):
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


def _admissible_fn(system):
    if not system.inequalities:
        return lambda x: True
    f = numeric_function(system.inequalities, system.angles, system.variables)
    return lambda x: bool(np.all(f(x) > 0))


def _more_samples(system, gens_fn, gens_jac, x0, dof, admissible, count, rng):
    """Nearby points on the component: random tangent steps projected back."""
    out = []
    for k in range(count * 4):
        if len(out) >= count:
            break
        T = tangent_space(gens_jac, x0, dim=dof)
        step = T @ rng.normal(size=dof)
        step *= (0.25 + 0.25 * k) / max(1e-12, np.linalg.norm(step))
        try:
            x = newton_project(gens_fn, gens_jac, x0 + step)
        except NumericsError:
            continue
        if admissible(x) and np.linalg.norm(x - x0) > 1e-3:
            out.append(wrap_angles(x, len(system.angles)))
    return out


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


def _confirm(system, R, P, chars):
    """Keep the characteristics whose exact conditions lie in ``P``; record them."""
    contains = lambda exprs: all(P.contains(_to_ring(R, e)) for e in exprs)
    exact = {}
    chains = {}
    for name, shape in chars["chains"].items():
        conds = ch.chain_conditions(system, tuple(name.split("-")), shape)
        ok = bool(conds) and contains(conds)
        chains[name] = shape if ok or not conds else "general"
        exact[f"chain {name}"] = ok
    syms = {}
    for kind, perm in chars["symmetries"].items():
        ok = contains(ch.symmetry_conditions(system, kind, perm))
        exact[f"symmetry {kind}"] = ok
        if ok:
            syms[kind] = perm
    coinc = []
    for pair in chars["coincident"]:
        ok = contains(ch.coincidence_conditions(system, pair))
        exact[f"coincident {pair[0]}={pair[1]}"] = ok
        if ok:
            coinc.append(pair)
    return {**chars, "chains": chains, "symmetries": syms, "coincident": coinc, "exact": exact}


def _inactive(system, R, P, samples, tangents):
    names = None
    for x, T in zip(samples, tangents):
        found = set(ch.inactive_joints(system, x, T))
        names = found if names is None else names & found
    names = names or set()
    vals = system._joint_fn(samples[0])
    exact = {}
    for i, j in enumerate(system.joints):
        if j.name not in names:
            continue
        c0, s0 = (Fraction(float(v)).limit_denominator(1000) for v in vals[2 * i:2 * i + 2])
        if abs(float(c0) - vals[2 * i]) < 1e-9 and abs(float(s0) - vals[2 * i + 1]) < 1e-9:
            exact[j.name] = (P.contains(_to_ring(R, j.cos - sp.Rational(c0.numerator, c0.denominator)))
                             and P.contains(_to_ring(R, j.sin - sp.Rational(s0.numerator,
                                                                             s0.denominator))))
    return [j.name for j in system.joints if j.name in names], exact


def _order_key(system, x):
    """Sort key of a configuration: angles mapped to [0, 2 pi) (to 6 decimals), then variables."""
    na = len(system.angles)
    key = []
    for i, v in enumerate(x):
        if i < na:
            a = round(float(v) % (2 * math.pi), 6)
            key.append(0.0 if a >= round(2 * math.pi, 6) else a)
        else:
            key.append(round(float(v), 6))
    return tuple(key)


def angle_blocks(polys, angles):
    """Group equations that share angles (ordinary variables may be shared between groups).

    Parameters
    ----------
    polys : sequence of TrigPoly
    angles : sequence of str

    Returns
    -------
    list of list of int
        Indices of the equations of each group, in order of first appearance.

    Examples
    --------
    >>> class P:
    ...     def __init__(self, *names): self.names = names
    ...     def degree(self, a): return int(a in self.names)
    >>> angle_blocks([P("x", "y"), P("z"), P("y"), P()], ["x", "y", "z"])
    [[0, 2], [1], [3]]
    """
    parent = list(range(len(polys)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    owner = {}
    for i, p in enumerate(polys):
        for a in angles:
            if p.degree(a) > 0:
                if a in owner:
                    parent[find(i)] = find(owner[a])
                else:
                    owner[a] = i
    groups = {}
    for i in range(len(polys)):
        groups.setdefault(find(i), []).append(i)
    return sorted(groups.values(), key=min)


def _prune(primes):
    """Drop primes that contain another one (keep the minimal ones, no duplicates)."""
    kept = []
    for P in sorted(primes, key=lambda P: -P.dimension()):
        if not any(K.issubset(P) for K in kept):
            kept.append(P)
    return kept


def decompose(R, polys, angles, timeout=None, progress=None, plane=()):
    """Minimal primes of the equations, block by block when they split into groups.

    When the equations fall into groups sharing no angle (only ordinary variables, such
    as the two chains of the 8-link sharing ``L``), each group is decomposed alone, in the
    ring of its own angles (the other angles are free: a prime there stays prime with them
    added), and the minimal primes of ``I`` are the minimal ones among the minimal primes
    of the sums ``P_1 + P_2 + ...`` of group components (``V(I) = U V(P_1 + P_2 ...)``);
    equations in the ordinary variables alone (``L - 25``) join every group.  A sum of two components that share one free variable ``v`` is a fiber product over
    ``v``; when its direct decomposition takes more than :data:`DIRECT_BUDGET` seconds, it
    is split by the factors ``F`` of ``Res_v(h_P, h_Q)``, where ``h_P`` and
    ``h_Q`` generate the projections of ``P`` and ``Q`` onto one angle each (preferably
    the ``plane``) and ``v``: every point of ``P + Q`` lies on some ``F = 0``, so the
    minimal primes of ``P + Q`` are the minimal ones among those of the ``P + Q + F``.
    Uses only the public API (``minimal_primes``, ``projection``, ``resultant``, ``factor``,
    ``+``, ``is_unit``, ``issubset``).

    Returns
    -------
    (list of TrigIdeal, str)
        The minimal primes and the strategy used (``"direct"`` or ``"blocks k"``).
    """
    say = progress or (lambda m: None)
    deadline = None if timeout is None else time.monotonic() + timeout
    left = lambda: None if deadline is None else max(1e-3, deadline - time.monotonic())
    primes_of = lambda I: I.minimal_primes(timeout=left()) if deadline else I.minimal_primes()
    blocks = angle_blocks(polys, angles)
    free = [i for b in blocks for i in b if not any(polys[i].degree(a) > 0 for a in angles)]
    blocks = [b + free for b in blocks if not set(b) <= set(free)] or [free]
    if len(blocks) < 2:
        return list(primes_of(R.ideal(list(polys)))), "direct"
    parts, owned = [], []
    for b in blocks:
        mine = [a for a in angles if any(polys[i].degree(a) > 0 for i in b)]
        sub = type(R)(mine, variables=list(R.variables)) if mine else R
        comps = primes_of(sub.ideal([str(polys[i]) for i in b]))
        parts.append([R.ideal([str(g) for g in P.trig_generators()]) for P in comps])
        owned.append(mine)
        say(f"  equations {[i + 1 for i in b]}: {len(parts[-1])} components")
    current, cur_angles = parts[0], owned[0]
    for k, comps in enumerate(parts[1:], 2):
        combined = []
        for P in current:
            for Q in comps:
                S = P + Q
                if not S.is_unit():
                    combined += _fiber_split(R, S, P, Q, cur_angles, owned[k - 1], plane,
                                             primes_of, left)
        current, cur_angles = _prune(combined), cur_angles + owned[k - 1]
        say(f"  combined with group {k}: {len(current)} components")
    return current, f"blocks {len(blocks)}"


def _fiber_split(R, S, P, Q, angles_p, angles_q, plane, primes_of, left):
    """Minimal primes of ``S = P + Q`` (see :func:`decompose`), split by a resultant."""
    tf = _engine()
    if len(R.variables) != 1 or not angles_p or not angles_q:
        return list(primes_of(S))
    v = R.variables[0]
    if _fixes(P, v) or _fixes(Q, v):
        return list(primes_of(S))                  # v is fixed by one side: an easy sum
    budget = DIRECT_BUDGET if left() is None else min(DIRECT_BUDGET, left())
    try:
        return list(S.minimal_primes(timeout=budget))
    except tf.TimeoutExceeded:
        if left() is not None and left() <= 1e-3:
            raise
    pick = lambda own: next((a for a in plane if a in own), own[0])
    a, b = pick(angles_p), pick(angles_q)
    hp = [g for g in P.projection([a, v]).trig_generators() if g.degree(v) > 0]
    hq = [g for g in Q.projection([b, v]).trig_generators() if g.degree(v) > 0]
    if not hp or not hq:
        return list(primes_of(S))
    R2 = tf.TrigRing([a, b], variables=[v])
    r = tf.resultant(R2.parse(str(min(hp, key=lambda g: len(g.fourier())))),
                     R2.parse(str(min(hq, key=lambda g: len(g.fourier())))), v)
    if r.is_zero or r.is_constant:
        return list(primes_of(S)) if r.is_zero else []
    out = []
    for f, _ in tf.factor(r).factors:
        if f.ring is R2:
            extra = [str(f)]
        else:                 # a half-angle factor: f cos(w), f sin(w) are full-angle
            m, _ = next(iter(f.fourier()))
            w = " + ".join(f"{k % 2}*{x}/2" for k, x in zip(m, f.ring.angles))
            extra = [str((f * f.ring.parse(f"{fn}({w})")).to_sympy()) for fn in ("cos", "sin")]
        T = S + extra
        if not T.is_unit():
            out += list(primes_of(T))
    return _prune(out)


def analyze(system, *, progress=None, digits=10, slice_budget=6, samples=2, timeout=None,
            seed=0):
    """Reconfiguration analysis of a linkage (see the module docstring).

    Parameters
    ----------
    system : MechanismSystem
    progress : callable, optional
        ``progress(message)`` is called before each long step.
    digits : int
        Certified digits of the real solutions.
    slice_budget : int
        Rational slices tried per component when looking for a real admissible point.
    samples : int
        Extra numerical sample points per mode for the characteristics.
    timeout : float, optional
        Passed to ``minimal_primes``.
    seed : int
        Seed of the random tangent steps (results do not depend on it; samples do).

    Returns
    -------
    Report

    Raises
    ------
    AnalysisError
        If the engine is missing or returns something unusable.
    """
    tf = _engine()
    say = progress or (lambda msg: None)
    rng = np.random.default_rng(seed)
    timings = {}
    t0 = time.perf_counter()
    R = tf.TrigRing(list(system.angles), variables=list(system.variables))
    eqs = [_to_ring(R, e) for e in system.equations]
    ineqs = [_to_ring(R, q) for q in system.inequalities]
    say(f"decomposing {len(system.equations)} loop equations in {', '.join(system.coordinates)}")
    primes, strategy = decompose(R, eqs, system.angles, timeout=timeout, progress=say,
                                  plane=tuple(system.plane or ()))
    timings["decomposition"] = time.perf_counter() - t0
    say(f"{len(primes)} components; looking for real admissible points")
    admissible = _admissible_fn(system)
    raw, discarded = [], []
    t1 = time.perf_counter()
    for P in primes:
        dof = P.dimension()
        gens = P.trig_generators()
        if dof < 0:
            continue
        pts = _slice_points(system, R, P, dof, ineqs, slice_budget, digits)
        if not pts:
            discarded.append({"dof": dof, "generators": list(_strs(gens)),
                              "reason": "no real point satisfying the inequalities on "
                                        f"{slice_budget} rational slices"})
            continue
        raw.append((P, dof, gens, pts[0]))
    timings["real points"] = time.perf_counter() - t1
    say(f"{len(raw)} motion modes; computing characteristics")
    t2 = time.perf_counter()
    modes = [_mode_data(system, R, P, dof, gens, sol, admissible, samples, rng)
             for P, dof, gens, sol in raw]
    modes = _assign_ids(modes)
    timings["characteristics"] = time.perf_counter() - t2
    say("intersecting pairs of modes for transition configurations")
    t3 = time.perf_counter()
    transitions, none, posdim = _transitions(system, R, modes, ineqs, digits)
    timings["transitions"] = time.perf_counter() - t3
    report = Report(mechanism=system.name, parameters=dict(system.parameters),
                    coordinates=system.coordinates, modes=tuple(modes),
                    transitions=tuple(transitions), no_transitions=tuple(none),
                    discarded=tuple(discarded), positive_dimensional_intersections=tuple(posdim),
                    timings=timings, system=system, strategy=strategy,
                    components=len(primes))
    hook = getattr(system, "report_sections", None)
    if callable(hook):
        say("computing the linkage's own report sections")
        t4 = time.perf_counter()
        report = replace(report, sections=tuple(hook(report)))
        timings["sections"] = time.perf_counter() - t4
    timings["total"] = time.perf_counter() - t0
    return report


def _mode_data(system, R, P, dof, gens, sol, admissible, samples, rng):
    gens_sympy = [g.to_sympy() for g in gens]
    gfun = numeric_function(gens_sympy, system.angles, system.variables)
    gjac = numeric_jacobian(gens_sympy, system.angles, system.variables)
    x0 = _point_vector(system, sol)
    pts = [x0] + _more_samples(system, gfun, gjac, x0, dof, admissible, samples, rng)
    tangents = [tangent_space(gjac, x, dim=dof) for x in pts]
    chars = _intersect_chars([ch.configuration_characteristics(system, x) for x in pts])
    chars = _confirm(system, R, P, chars)
    inactive, inactive_exact = _inactive(system, R, P, pts, tangents)
    chars["exact"].update({f"inactive {k}": v for k, v in inactive_exact.items()})
    relations = _linear_relations(R, P, system.angles)
    equations = _plane_equations(system, P, dof, relations)
    generators = _strs(gens)
    concise = _concise(R, gens, relations)
    info = {"dof": dof, "characteristics": chars, "inactive_joints": list(inactive),
            "equations": list(equations or concise)}
    mid, name = system.mode_namer(info) if system.mode_namer else (None, None)
    if name is None:
        name = _generic_name(chars, inactive)
    desc = ch.describe(system, chars)
    if inactive:
        desc += f"; inactive joints {', '.join(inactive)}"
    sample = dict(zip(system.coordinates, (float(v) for v in x0)))
    return dict(id=mid, name=name, dof=dof, equations=equations or concise,
                generators=generators, relations=tuple(r[0] for r in relations), inactive_joints=tuple(inactive), characteristics=chars,
                description=desc, sample=sample,
                samples=tuple(dict(zip(system.coordinates, map(float, x))) for x in pts[1:]),
                ideal=P)


def _relation_polys(rel):
    """The two trig polynomials (sin, cos - cos c) of a relation tuple."""
    angles, op, c = rel
    u = angles[0] if len(angles) == 1 else f"{angles[0]} {op} {angles[1]}"
    return [f"sin({u})", f"cos({u}) - ({1 if c == 0 else -1})"]


def _linear_relations(R, P, angles):
    """Relations ``a = c``, ``a + b = c``, ``a - b = c`` (mod 2 pi, ``c`` in {0, pi}) on ``P``.

    Returns ``[(text, (angles, op, c)), ...]`` with ``text`` the expression that vanishes
    (``"phi_a + psi_a"``, ``"phi_a + phi_b - pi"``, ``"theta"``).
    """
    out = []
    cands = [((a,), "") for a in angles]
    cands += [((a, b), op) for a, b in itertools.combinations(angles, 2) for op in ("+", "-")]
    for names, op in cands:
        u = names[0] if len(names) == 1 else f"{names[0]} {op} {names[1]}"
        if not P.contains(R.parse(f"sin({u})")):
            continue
        for c, tail in ((0, ""), (1, " - pi")):
            if P.contains(R.parse(_relation_polys((names, op, c))[1])):
                out.append((u + tail, (names, op, c)))
    return out


def _plane_equations(system, P, dof, relations):
    """Generators of the projection onto the system's plane (its linear relations if enough)."""
    if not system.plane or dof >= len(system.plane):
        return ()
    Pp = P.projection(list(system.plane))
    mine = [(t, r) for t, r in relations if set(r[0]) <= set(system.plane)]
    if mine:
        polys = [q for _, r in mine for q in _relation_polys(r)]
        if Pp.ring.ideal(polys) == Pp:
            return tuple(t for t, _ in mine)
    proj = [p for p in Pp.trig_generators() if not p.is_zero]
    if proj and not (len(proj) == 1 and proj[0].is_constant):
        return _strs(proj)
    return ()


def _concise(R, gens, relations):
    """Linear relations first, then only the generators they do not already imply."""
    kept = [text for text, _ in relations]
    polys = [R.parse(q) for _, r in relations for q in _relation_polys(r)]
    for g in gens:
        if polys and R.ideal(polys).contains(g):
            continue
        polys.append(g)
        kept.append(str(g))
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


def _assign_ids(modes):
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


def _transitions(system, R, modes, ineqs, digits):
    found = []                 # (vector, set of mode ids)
    posdim = []
    for a, b in itertools.combinations(modes, 2):
        S = a.ideal + b.ideal
        d = S.dimension()
        if d < 0:
            continue
        if d > 0:
            posdim.append(((a.id, b.id), d))
            continue
        for sol in S.real_solutions(ineqs, digits=digits):
            x = _point_vector(system, sol)
            for entry in found:
                diff = wrap_angles(entry[0] - x, len(system.angles))
                if np.max(np.abs(diff)) < 1e-7 * (1 + np.max(np.abs(x))):
                    entry[1].update((a.id, b.id))
                    break
            else:
                found.append((x, {a.id, b.id}))
    # a point on three modes is found in each of the three pairs and merged above
    groups = {}
    for x, ids in found:
        groups.setdefault(tuple(sorted(ids)), []).append(x)
    out = []
    for key in sorted(groups, key=lambda k: (len(k), k)):
        pts = sorted(groups[key], key=lambda x: _order_key(system, x))
        for n, x in enumerate(pts, 1):
            label = f"T({'^'.join(map(str, key))})" + (f" {roman(n)}" if len(pts) > 1 else "")
            conf = dict(zip(system.coordinates, (float(v) for v in x)))
            chars = ch.configuration_characteristics(system, x)
            out.append(Transition(label=label, modes=key, configuration=conf,
                                  instantaneous_dof=instantaneous_dof(system, x),
                                  characteristics=chars, description=ch.describe(system, chars),
                                  residual=max_residual(system, x)))
    linked = {frozenset(p) for t in out for p in itertools.combinations(t.modes, 2)}
    linked |= {frozenset(m) for m, _ in posdim}
    none = [(a.id, b.id) for a, b in itertools.combinations(modes, 2)
            if frozenset((a.id, b.id)) not in linked]
    return out, none, posdim
