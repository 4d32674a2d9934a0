"""Reconfiguration analysis of a linkage, built on :mod:`trigfactor`'s public API only.

:func:`analyze` takes a :class:`~mechanisms.base.MechanismSystem` and returns a
:class:`Report`:

1. **Motion modes** -- the minimal primes of the loop equations (``minimal_primes``) that
   have a real point satisfying the inequalities.  Real points are found exactly: the
   component is cut by rational points of the circle in ``dof`` of its angles
   (``cos a = (1 - t**2)/(1 + t**2)``, ``sin a = 2t/(1 + t**2)``, ``t = 1, -1, 1/2, ...``)
   and the zero-dimensional slice is solved by ``real_solutions`` with the inequalities,
   after the slice and the component's linear angle relations (``phi_a + psi_a = 0``...)
   are substituted, so the engine solves in the angles that stay free
   (:mod:`mechanisms.sampling`, :mod:`mechanisms.relations`).  Only angles free on the
   component are sliced (a transcendence basis: angles tied on it, as two legs of a
   parallelogram, are never sliced at independent values).  A component is discarded
   only with a proof that it has no admissible real point (an inequality that is a
   constant ``<= 0`` on it, certified real solving of a zero-dimensional one, the exact
   1-DOF argument of :func:`~mechanisms.sampling.one_dof_real_locus`), kept with its proof
   in :attr:`Report.discarded`; a component where no slice out of ``slice_budget`` finds a
   point and nothing proves it empty is *undecided* (:attr:`Report.undecided`), reported,
   never dropped.  Each mode gets its **real dimension** (the local dimension of its real
   locus): its DOF when a smooth real point is known, 0 when its real points are proved
   isolated (a rigid configuration, as a four-bar that can only be stretched).
2. For each mode (:mod:`mechanisms.modes`): DOF (``dimension``); concise equations
   (``projection`` onto the system's plane, else ``trig_generators``); characteristics
   (:mod:`mechanisms.characteristics`) found at sample points and confirmed exactly with
   ``contains`` on the component; inactive joints (relative angle stationary along the
   tangent space of the component); the id and name from the system's ``mode_namer``
   (never from the list position).
3. **Transitions** (:mod:`mechanisms.transitions`) -- the real admissible points of
   ``P_i + P_j`` for every pair of modes (zero-dimensional sums, solved with both modes'
   linear relations substituted; only one pair per orbit of the equations' verified
   symmetries is solved, the others get its points mapped: :mod:`mechanisms.symmetry`),
   merged over pairs, with the instantaneous DOF (kernel
   dimension of the constraint Jacobian) and labels ``T(2^4) I``, ``T(2^4) II``... (points
   of one set of modes ordered by their coordinates mapped to [0, 2 pi)).  Pairs with no
   common admissible real point are listed in :attr:`Report.no_transitions`.

4. **Sections** -- a system may contribute extra parts of the report through a method
   ``report_sections(report) -> [Section, ...]`` (the four-bar's real circuits, the n-RR
   parallelogram's structure configurations).  Each :class:`Section` is its own JSON key and
   its own titled text block, never mixed into the modes.

The report classes live in :mod:`mechanisms.report`; this module re-exports them.

The engine is imported when :func:`analyze` runs, so the rest of the package works without it.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np
from trigfactor import hard_limit

from .conditions import RingConditions
from .deadline import Deadline
from .errors import AnalysisError
from .modes import assign_ids, joint_functions, mode_data
from .numerics import TrigFunctions, instantaneous_dof
from .relations import linear_relations, reflected_relations
from .report import Mode, Report, Section, Transition, roman
from .sampling import SLICE_VALUES, admissible_fn, real_points
from .transitions import transitions as find_transitions

__all__ = ["Mode", "Transition", "Section", "Report", "analyze", "decompose", "angle_blocks",
           "SLICE_VALUES", "roman"]


# -- engine helpers -----------------------------------------------------------------------

def _engine():
    try:
        import trigfactor
        return trigfactor
    except ImportError as exc:  # pragma: no cover - depends on the installation
        raise AnalysisError(f"the trigfactor engine is not available: {exc}") from None


def _strs(polys):
    return tuple(str(p) for p in polys)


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
    from trigfactor import angle_blocks as engine_blocks
    _engine()
    return engine_blocks([{a for a in angles if p.degree(a) > 0} for p in polys])


def decompose(R, polys, angles, timeout=None, progress=None, plane=()):
    """Minimal primes of the equations: the engine's ``minimal_primes``, verified.

    When the equations fall into groups sharing no angle (only ordinary variables, such
    as the two chains of the 8-link sharing ``L``), the engine's ``"blocks"`` strategy
    (``trigfactor.decompose.blocks``) decomposes each group in the ring of its own angles
    and combines the components (sums decomposed again, fiber products over a shared
    variable split by a resultant when they are slow); otherwise it decomposes them
    directly.  ``angles`` and ``plane`` are accepted for compatibility: the engine finds
    the groups from the generators themselves.

    Returns
    -------
    (list of TrigIdeal, str)
        The minimal primes and the strategy used (``"direct"`` or ``"blocks k"``).
    """
    primes = R.ideal(list(polys)).minimal_primes(timeout=timeout, progress=progress)
    if primes.strategy == "blocks":
        return list(primes), f"blocks {primes.stats.get('blocks', 0)}"
    return list(primes), "direct"


@hard_limit(name="analyze")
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
        Seconds for the whole analysis: the decomposition gets them, and every later
        step checks them inside its loops (per slice of a component, per mode, per pair
        of modes, per symmetry) and passes the time left to the engine calls that take a
        ``timeout=`` (``dimension``, ``real_solutions``, ``projection``); past them
        ``trigfactor.TimeoutExceeded`` is raised, naming the step (``analyze > transitions
        between modes 3 and 7 > real_solutions``).  Only one engine call that does not
        check the clock (a single FLINT call) can run past the limit (docs/ideals.md,
        "Time limits and progress").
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
    # one clock for the whole analysis (time.monotonic, as the engine's deadlines), handed
    # down into the loops of every step after the decomposition
    dl = Deadline(timeout)

    def check(step):
        with dl.step("analyze"), dl.step(step):
            dl.check()
    rng = np.random.default_rng(seed)
    timings = {}
    t0 = time.perf_counter()
    R = tf.TrigRing(list(system.angles), variables=list(system.variables))
    eqs = R.parse_all(system.equations)        # the sympy expressions, parsed directly
    ineqs = R.parse_all(system.inequalities)
    say(f"decomposing {len(system.equations)} loop equations in {', '.join(system.coordinates)}")
    primes, strategy = decompose(R, eqs, system.angles, timeout=timeout, progress=say,
                                  plane=tuple(system.plane or ()))
    timings["decomposition"] = time.perf_counter() - t0
    say(f"{len(primes)} components; looking for real admissible points")
    admissible = admissible_fn(system)
    raw, discarded, undecided = [], [], []
    others = []         # (dof, relations) of the components that are not modes
    t1 = time.perf_counter()
    # the loop equations compiled from the ring (the transitions' Jacobian too): no
    # sympy differentiation of the system's expressions
    loops = TrigFunctions(R, eqs)
    relations_of = {}   # id of a component -> its linear relations
    for k, P in enumerate(primes):
        # the components' own loops (slices, critical points) check the deadline too
        with dl.step("analyze"), dl.step(f"real points of component {k + 1} of {len(primes)}"):
            dl.check()
            # a component that is an earlier one reflected (a -> -a in some angles, checked on
            # the bases) reuses its trig generators' tests and its projections
            mirror = P.reflection_of(primes[:k])
            dof = P.dimension(timeout=dl.remaining())
            gens = P.trig_generators()
            if dof < 0:
                continue
            member = P.contains         # P's basis converted once for all its membership tests
            # linear angle relations: exact data of the mode, and fewer angles to solve in
            # a reflection of an earlier component has the images of its relations
            rels = (reflected_relations(R, system.angles, relations_of[id(mirror[0])], mirror[1])
                    if mirror is not None and id(mirror[0]) in relations_of
                    else linear_relations(R, P, system.angles, contains=member))
            relations_of[id(P)] = rels
            # the sample must be a generic point of its mode (kernel dimension = dof): never a
            # transition, so never shared with another mode
            generic = lambda p, dof=dof: instantaneous_dof(system, p, jacobian=loops.jacobian,
                                                          sizes=loops.sizes) == dof
            gfun = TrigFunctions(R, gens)   # for the smoothness test and the mode's samples
            dims = {}           # the slices' dimensions, for the mode's projection test
            found = real_points(system, R, P, dof, ineqs, slice_budget, digits, gens=gens,
                                relations=[r for _, r in rels], accept=generic, functions=gfun,
                                deadline=dl, dimensions=dims)
            if not found.points:
                others.append((dof, [r for _, r in rels]))
                entry = {"dof": dof, "generators": list(_strs(gens)),
                         "reason": "no real point satisfying the inequalities on "
                                   f"{slice_budget} rational slices"}
                if found.proof is None:     # nothing proves it empty: reported, not dropped
                    undecided.append(entry)
                else:
                    discarded.append({**entry, "proof": found.proof})
                continue
            raw.append((P, dof, gens, rels, found.points[0], member, found.real_dimension, gfun,
                        dims))
    timings["real points"] = time.perf_counter() - t1
    check("real points")
    say(f"{len(raw)} motion modes; computing characteristics")
    t2 = time.perf_counter()
    joints = joint_functions(system, R)       # compiled once for every mode
    conditions = RingConditions(system, R, joints.polys)   # parsed once for every mode
    modes = []
    for n, (P, dof, gens, rels, sol, member, rdim, gfun, dims) in enumerate(raw, 1):
        with dl.step("analyze"), dl.step(f"characteristics of mode {n} of {len(raw)}"):
            dl.check()
            modes.append(mode_data(system, R, P, dof, gens, rels, sol, admissible, samples,
                                   rng, joints, contains=member, conditions=conditions,
                                   real_dimension=rdim, functions=gfun,
                                   slice_dimensions=dims))
    modes = assign_ids(modes)
    timings["characteristics"] = time.perf_counter() - t2
    check("characteristics")
    say("intersecting pairs of modes for transition configurations")
    t3 = time.perf_counter()
    by_ideal = {id(P): (gens, [r for _, r in rels]) for P, _, gens, rels, *_ in raw}
    stats = {}
    with dl.step("analyze"):
        transitions, none, posdim = find_transitions(
            system, R, modes, ineqs, digits, {m.id: by_ideal[id(m.ideal)] for m in modes},
            equations=eqs, others=others, stats=stats, deadline=dl, functions=loops)
    timings["transitions"] = time.perf_counter() - t3
    # part of the transitions: finding and verifying the symmetries, the orbits of pairs
    timings["transitions: symmetries"] = stats.get("symmetry seconds", 0.0)
    check("transitions")
    report = Report(mechanism=system.name, parameters=dict(system.parameters),
                    coordinates=system.coordinates, modes=tuple(modes),
                    transitions=tuple(transitions), no_transitions=tuple(none),
                    discarded=tuple(discarded), undecided=tuple(undecided),
                    positive_dimensional_intersections=tuple(posdim),
                    timings=timings, system=system, strategy=strategy,
                    components=len(primes), transition_stats=stats)
    hook = getattr(system, "report_sections", None)
    if callable(hook):
        say("computing the linkage's own report sections")
        t4 = time.perf_counter()
        report = replace(report, sections=tuple(hook(report)))
        timings["sections"] = time.perf_counter() - t4
    timings["total"] = time.perf_counter() - t0
    return report
