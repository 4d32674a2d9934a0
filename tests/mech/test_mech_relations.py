"""Solving in fewer angles (``mechanisms.relations``) gives the engine's own real points.

Every check compares :class:`~mechanisms.relations.Reduced` with ``TrigIdeal.real_solutions``
of the ideal itself (same points, same order, certified enclosures around the values), on
small ideals with linear angle relations and on sums of the 8-link's modes.
"""

import math

import numpy as np
import pytest

from mechanisms.relations import Reduced, Substitution, linear_relations, relation_polys

trigfactor = pytest.importorskip("trigfactor")


def _same_points(mine, theirs, names):
    assert len(mine) == len(theirs)
    for p, q in zip(mine, theirs):
        for n in names:
            assert math.isclose(math.cos(p[n]), math.cos(q[n]), abs_tol=1e-10), n
            assert math.isclose(math.sin(p[n]), math.sin(q[n]), abs_tol=1e-10), n
            assert -math.pi < p[n] <= math.pi or n not in ("x", "y", "z")
            assert p.balls[n].contains(p[n]) or abs(float(p.balls[n].mid()) - p[n]) < 1e-10


def _reduce(R, gens, angles):
    I = R.ideal(gens)
    sub = Substitution(R)
    rels = linear_relations(R, I, angles)
    for _, rel in rels:
        sub.add_relation(rel)
    return I, Reduced(R, [R.parse(g) for g in gens], sub), rels


def test_relations_and_points_match_the_engine():
    R = trigfactor.TrigRing(["x", "y", "z"], ["L"])
    gens = ["sin(x + y)", "cos(x + y) + 1",            # x + y = pi
            "sin(z - x)", "cos(z - x) - 1",            # z = x
            "L - 2*cos(y)", "L**2 - 2"]
    I, S, rels = _reduce(R, gens, R.angles)
    assert {t for t, _ in rels} >= {"x + y - pi", "x - z"}
    assert S.ring.angles == ("x",) and S.dimension() == I.dimension() == 0
    ineq = [R.parse("L")]
    _same_points(S.real_solutions(ineq, digits=12), I.real_solutions(ineq, digits=12),
                 ["x", "y", "z", "L"])
    assert len(S.real_solutions()) == len(I.real_solutions()) == 4


def test_every_angle_fixed_and_no_variables():
    R = trigfactor.TrigRing(["x", "y"])
    I, S, _ = _reduce(R, ["sin(x)", "cos(x) + 1", "sin(x - y)", "cos(x - y) - 1"], R.angles)
    assert S.ring is None and S.dimension() == 0
    (p,) = S.real_solutions()
    (q,) = I.real_solutions()
    assert p == q == {"x": math.pi, "y": math.pi}


def test_inconsistent_relations_have_no_point():
    R = trigfactor.TrigRing(["x", "y"], ["L"])
    sub = Substitution(R)
    assert sub.add_relation((("x", "y"), "+", 0)) and sub.add_relation((("x", "y"), "-", 0))
    assert not sub.add_relation((("x",), "", 1)) or not sub.add_point("y", 0, 1)
    S = Reduced(R, [R.parse("L - 1")], sub)
    assert S.dimension() == -1 and S.real_solutions() == []


def test_rational_slice_on_an_eliminated_angle():
    """Slicing an angle that a relation eliminated slices its image instead."""
    R = trigfactor.TrigRing(["x", "y"], ["L"])
    gens = ["sin(x + y)", "cos(x + y) - 1", "L - 3 - cos(x)"]      # y = -x, L = 3 + cos x
    sub = Substitution(R)
    sub.add_relation((("x", "y"), "+", 0))
    sub.add_point("y", "3/5", "4/5")                               # y = atan2(4, 3)
    S = Reduced(R, [R.parse(g) for g in gens], sub)
    direct = R.ideal(gens + ["cos(y) - 3/5", "sin(y) - 4/5"])
    _same_points(S.real_solutions(digits=12), direct.real_solutions(digits=12), ["x", "y", "L"])
    (p,) = S.real_solutions()
    assert math.isclose(p["x"], -math.atan2(4, 3)) and math.isclose(p["L"], 3.6)


@pytest.fixture(scope="module")
def eight_link():
    from test_mech_analysis import BUDGET, plugin_report
    try:
        return plugin_report()
    except trigfactor.TimeoutExceeded as exc:   # never a skip: it would hide the paper's results
        pytest.fail(f"the 8-link decomposition took more than {BUDGET:g} s ({exc}); "
                    "set MECHANISMS_TEST_BUDGET to wait longer", pytrace=False)


@pytest.mark.parametrize("pair", [(1, 2), (2, 4), (4, 5)])
def test_eight_link_sums_match_the_engine(eight_link, pair):
    r = eight_link
    a, b = (r.mode(k) for k in pair)
    R = a.ideal.ring
    sub = Substitution(R)
    for m in (a, b):
        for _, rel in linear_relations(R, m.ideal, r.system.angles):
            sub.add_relation(rel)
    S = Reduced(R, list(a.ideal.trig_generators()) + list(b.ideal.trig_generators()), sub)
    assert len(S.ring.angles) < len(R.angles)
    full = a.ideal + b.ideal
    assert S.dimension() == full.dimension() == 0
    ineq = [R.parse(str(q)) for q in r.system.inequalities]
    mine, theirs = S.real_solutions(ineq), full.real_solutions(ineq)
    _same_points(mine, theirs, list(r.coordinates))
    found = {tuple(np.round([t.configuration[n] for n in r.coordinates], 8))
             for t in r.transitions if set(pair) <= set(t.modes)}
    assert len(found) == len(mine) == 2


def test_candidate_relations_are_the_parsed_ones():
    """The candidates built by the addition formulas equal the parser's sin/cos of u."""
    import trigfactor
    from mechanisms.relations import _candidates
    R = trigfactor.TrigRing(["x", "y", "z"], variables=["L"])
    cands = _candidates(R, R.angles)
    assert len(cands) == 3 + 2 * 3
    for names, op, u, sin_u, coss in cands:
        assert sin_u.poly == R.parse(f"sin({u})").poly, u
        for c, _, poly in coss:
            assert poly.poly == R.parse(relation_polys((names, op, c))[1]).poly, (u, c)


def test_reflected_relations_are_the_ones_found_by_membership():
    """A component that is an earlier one reflected gets the images of its relations: the
    list linear_relations finds on it by membership, in the same order."""
    import trigfactor as tf

    from mechanisms.registry import get_linkage
    from mechanisms.relations import reflected_relations
    s = get_linkage("eight-link").build()
    R = tf.TrigRing(list(s.angles), variables=list(s.variables))
    primes = list(R.ideal(R.parse_all(s.equations)).minimal_primes())
    found, mirrored = {}, 0
    for k, P in enumerate(primes):
        mirror = P.reflection_of(primes[:k])
        found[id(P)] = linear_relations(R, P, s.angles)
        if mirror is not None:
            mirrored += 1
            assert reflected_relations(R, s.angles, found[id(mirror[0])], mirror[1]) == found[id(P)]
    assert mirrored >= 3
