"""Transitions from orbits of the exact block symmetries (mechanisms.symmetry).

* the structured transitions equal every pair of modes intersected blindly (the reference
  loop is written here: ``Reduced`` of ``P_i + P_j`` for every pair, points merged), on the
  8-link and on three chains (the report of ``test_mech_k_chains``' size, recomputed);
* symmetries that do not hold are never used: chains of different lengths are not
  exchanged, an inequality in ``sin`` forbids negating its block, and a symmetry mapping a
  mode outside the list of modes maps no pair.
"""

import itertools

import numpy as np
import pytest

from mechanisms.analysis import analyze
from mechanisms.linkages.eight_link import EightLink
from mechanisms.linkages.k_chains import KChains
from mechanisms.numerics import coordinate_scales, instantaneous_dof, wrap_angles
from mechanisms.relations import Reduced, linear_relations
from mechanisms.sampling import base_substitution

trigfactor = pytest.importorskip("trigfactor")
from mechanisms.symmetry import block_symmetries, mode_permutations, pair_orbits  # noqa: E402


def _blind(report):
    """Every pair of modes intersected: ``({modes: [points]}, pairs without a point)``."""
    system = report.system
    R = report.modes[0].ideal.ring
    ineqs = R.parse_all(system.inequalities)
    known = {m.id: (m.ideal.trig_generators(),
                    [r for _, r in linear_relations(R, m.ideal, system.angles)])
             for m in report.modes}
    found, posdim = [], []
    for a, b in itertools.combinations(report.modes, 2):
        (ga, ra), (gb, rb) = known[a.id], known[b.id]
        S = Reduced(R, list(ga) + list(gb), base_substitution(R, list(ra) + list(rb)))
        d = S.dimension()
        if d > 0:
            posdim.append(((a.id, b.id), d))
        if d != 0:
            continue
        for sol in S.real_solutions(ineqs, digits=10):
            x = np.array([float(sol[n]) for n in system.coordinates])
            D = coordinate_scales(system, x)
            for entry in found:
                if np.max(np.abs(wrap_angles(entry[0] - x, len(system.angles)) / D)) < 1e-7 * (
                        1 + np.max(np.abs(x / D))):
                    entry[1].update((a.id, b.id))
                    break
            else:
                found.append((x, {a.id, b.id}))
    met = {frozenset(p) for _, ids in found for p in itertools.combinations(sorted(ids), 2)}
    met |= {frozenset(p) for p, _ in posdim}
    none = [(a.id, b.id) for a, b in itertools.combinations(report.modes, 2)
            if frozenset((a.id, b.id)) not in met]
    return found, none, posdim


def _check_against_blind(report):
    system = report.system
    found, none, posdim = _blind(report)
    assert list(report.no_transitions) == none
    assert list(report.positive_dimensional_intersections) == posdim
    assert len(report.transitions) == len(found)
    for t in report.transitions:
        x = system.vector(t.configuration)
        same = [ids for y, ids in found
                if np.max(np.abs(wrap_angles(y - x, len(system.angles)))) < 1e-8 * (
                    1 + np.max(np.abs(x)))]
        assert same == [set(t.modes)], t.label
        assert t.instantaneous_dof == instantaneous_dof(system, x), t.label


def test_eight_link_transitions_equal_every_pair_intersected():
    report = analyze(EightLink().build())
    assert len(report.transitions) == 8
    _check_against_blind(report)


def test_three_chain_transitions_equal_every_pair_intersected():
    report = analyze(KChains().build(k=3))
    assert len(report.transitions) == 16
    _check_against_blind(report)


def _chain(R, x, y, a, L1=25):
    return R(f"{a}*cos({x} + {y}) + L*(cos({x}) + cos({y})) + (L**2 - {L1 ** 2})/{2 * a} + {a}")


def test_unequal_chains_are_not_exchanged():
    R = trigfactor.TrigRing(["x1", "y1", "x2", "y2"], ["L"])
    same = [_chain(R, "x1", "y1", 45), _chain(R, "x2", "y2", 45)]
    texts = {str(t) for t in block_symmetries(R, R.angles, same, [R("L")])}
    # chain 2's swap and negation are chain 1's conjugated by the exchange: not listed
    assert texts == {"blocks 1<->2", "negate x1,y1", "swap x1<->y1"}
    unequal = [_chain(R, "x1", "y1", 45), _chain(R, "x2", "y2", 40)]
    texts = {str(t) for t in block_symmetries(R, R.angles, unequal, [R("L")])}
    assert texts == {"negate x1,y1", "swap x1<->y1", "negate x2,y2", "swap x2<->y2"}
    # an inequality in sin(x1) is not kept by negating chain 1 (nor by swapping in it)
    texts = {str(t) for t in block_symmetries(R, R.angles, same, [R("L"), R("sin(x1)")])}
    assert not texts & {"negate x1,y1", "swap x1<->y1", "blocks 1<->2"}
    assert "negate x2,y2" in texts


def test_symmetry_with_a_mode_outside_the_list_maps_no_pair():
    report = analyze(EightLink().build())
    system, R = report.system, report.modes[0].ideal.ring
    eqs, ineqs = R.parse_all(system.equations), R.parse_all(system.inequalities)
    syms = block_symmetries(R, system.angles, eqs, ineqs)
    known = {m.id: (m.ideal.trig_generators(),
                    [r for _, r in linear_relations(R, m.ideal, system.angles)])
             for m in report.modes}
    perms = mode_permutations(syms, system.angles, report.modes, known)
    assert perms
    for T, perm in perms:
        # each image is proved: its generators lie in the image mode and vice versa
        for m in report.modes:
            image = next(q for q in report.modes if q.id == perm[m.id])
            assert all(image.ideal.contains(T.compose(g)) for g in known[m.id][0])
            assert all(m.ideal.contains(T.compose(g)) for g in known[image.id][0])
    # the images read off the linear relations (no other component: others=[]) are the
    # ones proved by membership
    by_relations = mode_permutations(syms, system.angles, report.modes, known, others=[])
    assert [(str(T), p) for T, p in by_relations] == [(str(T), p) for T, p in perms]
    moved = [(T, perm) for T, perm in perms if any(perm[i] != i for i in perm)]
    assert moved
    T, perm = moved[0]
    mover = next(i for i in perm if perm[i] != i)
    kept = [m for m in report.modes if m.id != perm[mover]]
    assert all(str(t) != str(T) for t, _ in mode_permutations([T], system.angles, kept, known))
    # without symmetries every pair is its own orbit, mapped by the identity
    orbits = pair_orbits([m.id for m in kept], [], system.angles)
    assert all(rep == pair for pair, (rep, _) in orbits.items())


def test_triangular_chains_are_exchanged_but_not_mirrored():
    """A triangle is oriented: mirroring a chain (negating its angles) is no symmetry."""
    system = KChains().build(k=3, cos_alpha="3/5", sin_alpha="4/5")
    R = trigfactor.TrigRing(list(system.angles), variables=list(system.variables))
    eqs = R.parse_all(system.equations)
    texts = [str(t) for t in block_symmetries(R, system.angles, eqs, R.parse_all(
        system.inequalities))]
    assert texts == ["blocks 1<->2", "blocks 1<->3"]
    # the mirror fails on the equations themselves (checked here independently of the
    # verification): cos of a negated angle is unchanged, sin changes sign
    import sympy as sp
    flip = {sp.Symbol(a): -sp.Symbol(a) for a in ("phi_a", "phi_b")}
    assert any(sp.simplify(e.subs(flip) - e) != 0 and sp.simplify(e.subs(flip) + e) != 0
               for e in system.equations)
