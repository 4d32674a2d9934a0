"""Transition configurations: the real admissible points on two or more motion modes.

For every pair of modes the sum ``P_i + P_j`` is considered; a zero-dimensional sum is solved
by the engine's certified real solving, after the linear angle relations of both modes
are substituted (:class:`~mechanisms.relations.Reduced`: the same points, in the angles
that stay free; for the 8-link one or two angles instead of four).  Points found for
several pairs are merged (a point on three modes is found in each of its three pairs);
each gets the instantaneous DOF (kernel dimension of the constraint Jacobian) and a
label ``T(2^4) I``, ``T(2^4) II``... (points of one set of modes ordered by their
coordinates mapped to [0, 2 pi)).  Pairs meeting in a positive-dimensional set are
listed, not solved; pairs with no common admissible real point are reported as such.

Pairs are taken in orbits of the loop equations' exact symmetries
(:mod:`mechanisms.symmetry`: chain exchanges, swaps and negations, each verified on the
equations and inequalities): the first pair of an orbit is solved, a later pair gets its
dimension and the images of its points, and is solved itself only when an image is a
point not found yet.  The result is the one of solving every pair (the same points, from
the same pairs, in the same order).
"""

from __future__ import annotations

import itertools
import math
import time

import numpy as np

from . import characteristics as ch
from .deadline import as_deadline
from .numerics import (TrigFunctions, coordinate_scales, instantaneous_dof, max_residual,
                       wrap_angles)
from .relations import Reduced
from .report import Transition, roman
from .sampling import base_substitution

__all__ = ["transitions", "order_key"]


def transitions(system, R, modes, ineqs, digits, known=None, equations=None, others=None,
                stats=None, deadline=None, functions=None):
    """``(transitions, pairs without transition, positive-dimensional intersections)``.

    Parameters
    ----------
    system : MechanismSystem
    R : TrigRing
        The ring of the modes' ideals.
    modes : sequence of Mode
    ineqs : sequence of TrigPoly
        Inequalities ``q > 0`` of admissible configurations.
    digits : int
        Certified digits of the configurations.
    known : dict, optional
        ``{mode id: (trig generators, relation tuples)}`` already computed for the modes
        (by default they are computed from the modes' ideals).
    equations : sequence of TrigPoly, optional
        The loop equations as elements of ``R`` (parsed from the system by default), for
        the Jacobian of the instantaneous DOF.
    others : list, optional
        ``(dof, relation tuples)`` of every minimal prime of the equations that is not a
        mode (discarded, undecided): with them a symmetry's image of a mode may be proved
        by its linear relations alone (:func:`~mechanisms.symmetry.mode_permutations`).
    stats : dict, optional
        Filled with ``pairs`` (of modes), ``symmetries`` (verified, mapping modes onto
        modes), ``orbits`` (of pairs), ``pairs intersected`` and ``symmetry seconds``.
    deadline : Deadline, optional
        Checked at every pair of modes (and symmetry, and transition described), its
        remaining time passed to the engine; a timeout names the pair
        (``transitions between modes 3 and 7``).
    functions : TrigFunctions, optional
        ``equations`` compiled (:class:`~mechanisms.numerics.TrigFunctions`), when the
        caller has them (the analysis compiles the loop equations once).
    """
    dl = as_deadline(deadline)
    from .relations import linear_relations
    known = dict(known or {})
    for m in modes:
        if m.id not in known:
            gens = list(m.ideal.trig_generators())
            known[m.id] = (gens, [r for _, r in linear_relations(R, m.ideal, system.angles)])
    if equations is None:
        equations = [R.parse(e) for e in system.equations]
    # compiled from the ring: no sympy differentiation and printing of the equations
    if functions is None:
        functions = TrigFunctions(R, equations)
    jacobian, sizes = functions.jacobian, functions.sizes
    found = []                 # (vector, set of mode ids)
    # configurations are compared in scaled coordinates (variables divided by the
    # configuration's length scale): the same merging in any unit of length
    posdim = []

    stack = []                 # the found vectors as one array (rebuilt when one is added)

    def match(x):
        """The first found entry within the tolerance of ``x`` (None if there is none)."""
        if not found:
            return None
        if len(stack) != 1 or len(stack[0]) != len(found):
            stack[:] = [np.array([e[0] for e in found])]
        D = coordinate_scales(system, x)
        diff = wrap_angles(stack[0] - x, len(system.angles)) / D
        near = np.flatnonzero(np.max(np.abs(diff), axis=1) < 1e-7 * (1 + np.max(np.abs(x / D))))
        return found[near[0]] if len(near) else None

    def solve(a, b):
        solved[0] += 1
        (ga, ra), (gb, rb) = known[a.id], known[b.id]
        # a generator the two modes share (the same object: one decomposition normalises
        # each basis element once) is substituted once; the ideal is the same
        polys = list(ga) + [g for g in gb if not any(g is h for h in ga)]
        S = Reduced(R, polys, base_substitution(R, list(ra) + list(rb)))
        d = S.dimension(timeout=dl.remaining())
        if d != 0:
            return d, []
        return d, [np.array([float(sol[n]) for n in system.coordinates])
                   for sol in S.real_solutions(ineqs, digits=digits, timeout=dl.remaining())]

    # pairs in one orbit of the system's exact symmetries meet in images of each other:
    # only the first pair of each orbit is intersected, and a later one only when the
    # images of the first one's points include a point not found yet (then it is solved
    # itself, so every configuration reported comes from the first pair that has it)
    t0 = time.perf_counter()
    with dl.step("transitions: symmetries"):
        orbits, nsym = _orbits(system, R, modes, ineqs, known, equations, others, dl)
    seconds = time.perf_counter() - t0
    solved = [0]
    first = {}                 # first pair of an orbit -> (dimension, its points)
    for a, b in itertools.combinations(modes, 2):
        rep, (index, signs) = orbits.get((a.id, b.id), ((a.id, b.id), (None, None)))
        with dl.step(f"transitions between modes {a.id} and {b.id}"):
            dl.check()
            if rep in first:
                d, pts = first[rep]
                images = [signs * x[index] for x in pts]
                if d == 0 and any(match(y) is None for y in images):
                    d, images = solve(a, b)
            else:
                d, images = first[(a.id, b.id)] = solve(a, b)
        if d < 0:
            continue
        if d > 0:
            posdim.append(((a.id, b.id), d))
            continue
        for x in images:
            entry = match(x)
            if entry is not None:
                entry[1].update((a.id, b.id))
            else:
                found.append((x, {a.id, b.id}))
    if stats is not None:
        npairs = len(modes) * (len(modes) - 1) // 2
        stats.update({"pairs": npairs, "symmetries": nsym,
                      "orbits": len({rep for rep, _ in orbits.values()}) if orbits else npairs,
                      "pairs intersected": solved[0], "symmetry seconds": seconds})
    groups = {}
    for x, ids in found:
        groups.setdefault(tuple(sorted(ids)), []).append(x)
    out = []
    for key in sorted(groups, key=lambda k: (len(k), k)):
        pts = sorted(groups[key], key=lambda x: order_key(system, x))
        for n, x in enumerate(pts, 1):
            dl.check()
            label = f"T({'^'.join(map(str, key))})" + (f" {roman(n)}" if len(pts) > 1 else "")
            conf = dict(zip(system.coordinates, (float(v) for v in x)))
            chars = ch.configuration_characteristics(system, x)
            dof = instantaneous_dof(system, x, jacobian=jacobian, sizes=sizes)
            out.append(Transition(label=label, modes=key, configuration=conf,
                                  instantaneous_dof=dof,
                                  characteristics=chars, description=ch.describe(system, chars),
                                  residual=max_residual(system, x)))
    linked = {frozenset(p) for t in out for p in itertools.combinations(t.modes, 2)}
    linked |= {frozenset(m) for m, _ in posdim}
    none = [(a.id, b.id) for a, b in itertools.combinations(modes, 2)
            if frozenset((a.id, b.id)) not in linked]
    return out, none, posdim


def _orbits(system, R, modes, ineqs, known, equations, others=None, deadline=None):
    """``(pair_orbits, number of symmetries)`` of the modes under the verified symmetries."""
    from .symmetry import block_symmetries, mode_permutations, pair_orbits
    syms = block_symmetries(R, system.angles, list(equations), list(ineqs))
    perms = mode_permutations(syms, system.angles, modes, known, others,
                              deadline=deadline) if syms else []
    if not perms:
        return {}, 0
    return pair_orbits([m.id for m in modes], perms, system.angles), len(perms)


def order_key(system, x):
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
