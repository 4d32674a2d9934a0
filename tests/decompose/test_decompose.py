"""Tests of :mod:`trigfactor.decompose.dispatch` (minimal primes, primary decomposition of circle ideals).

References come from Singular (``minAssGTZ``, ``primdecGTZ``) run in the test through
:mod:`trigfactor.backends.singular`; those tests skip when Singular is not installed.
Ideal equality against a reference is checked both ways (each generator of one side
reduces to zero modulo the other's Gröbner basis).
"""

import time

import flint
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from trigfactor.backends import parse_poly
from trigfactor.backends import singular
from trigfactor.decompose.dispatch import (Decomposition, minimal_primes, primary_decomposition,
                                  verify_minimal_primes, verify_primary)
from trigfactor.groebner.ideal_ops import (contains_all, dimension_of, gb, intersect, radical_contains,
                                      to_context, working_context)
from trigfactor.decompose.certify import certify_prime
from trigfactor.errors import IdealError, TimeoutExceeded, VerificationError

needs_singular = pytest.mark.skipif(not singular.available(),
                                    reason="Singular is not installed (apt-get install singular)")


# --------------------------------------------------------------------------- helpers

def text(p):
    return str(p).replace("^", "**")


def from_text(s, ctx):
    terms = parse_poly(s, list(ctx.names()))
    return ctx.from_dict({e: flint.fmpq(c.numerator, c.denominator) for e, c in terms.items()})


def same_ideal(ours, ref_strings, ctx):
    """Both-ways containment of the ideal of ``ours`` (polys) and of ``ref_strings``."""
    w = working_context(ctx.names())
    A = gb([to_context(p, w) for p in ours], w)
    B = gb([from_text(s, w) for s in ref_strings], w)
    return contains_all(A, B, w) and contains_all(B, A, w)


def match_components(ours, refs, ctx):
    """Each of our prime bases equals exactly one reference ideal, and vice versa."""
    if len(ours) != len(refs):
        return False
    used = set()
    for P in ours:
        hit = [i for i, R in enumerate(refs) if i not in used and same_ideal(P, R, ctx)]
        if len(hit) != 1:
            return False
        used.add(hit[0])
    return True


def appendix_b():
    ctx = flint.fmpq_mpoly_ctx.get(("sa", "ca", "sb", "cb"), "degrevlex")
    sa, ca, sb, cb = ctx.gens()
    f = (72900*ca**4 - 5940*ca**3*cb - 215280*ca**2*cb**2 - 5940*ca*cb**3 + 72900*cb**4
         + 63661*ca**2 + 12122*ca*cb + 63661*cb**2 - 57600)
    return ctx, [f], [("ca", "sa"), ("cb", "sb")]


def eq1(a1, a2, L1):
    """The paper's Eq. (1): loop closures of the 8-link, cos(x+y) = c_x c_y - s_x s_y."""
    names = ("L", "cpa", "spa", "cpb", "spb", "cqa", "sqa", "cqb", "sqb")
    ctx = flint.fmpq_mpoly_ctx.get(names, "degrevlex")
    L, cpa, spa, cpb, spb, cqa, sqa, cqb, sqb = ctx.gens()
    eqs = []
    for cx, sx, cy, sy in [(cpa, spa, cpb, spb), (cqa, sqa, cqb, sqb)]:
        for a in (a1, a2):
            # a*cos(x+y) + L*(cos x + cos y) + (L^2 - L1^2)/(2a) + a = 0, times 2a
            eqs.append(2*a*(a*(cx*cy - sx*sy) + L*(cx + cy) + a) + L**2 - L1**2)
    circles = [("cpa", "spa"), ("cpb", "spb"), ("cqa", "sqa"), ("cqb", "sqb")]
    return ctx, eqs, circles


def with_circles(polys, circles, ctx):
    g = dict(zip(ctx.names(), ctx.gens()))
    return list(polys) + [g[c]**2 + g[s]**2 - 1 for c, s in circles]


def check_properties(polys, circles, dec, ctx):
    """Independent checks: primes, containment, radical of the intersection."""
    w = working_context(ctx.names())
    gens = [to_context(p, w) for p in with_circles(polys, circles, ctx)]
    primes = [[to_context(p, w) for p in c.prime] for c in dec]
    for P in primes:
        assert contains_all(P, gens, w)
        assert certify_prime(P, w)
    if not primes:
        assert gb(gens, w) == [w.from_dict({(0,) * w.nvars(): 1})]
        return
    inter = primes[0]
    for P in primes[1:]:
        inter = intersect(inter, P, w)
    assert all(radical_contains(gens, q, w) for q in inter)
    for i, P in enumerate(primes):
        for j, Q in enumerate(primes):
            assert i == j or not contains_all(P, Q, w)


# --------------------------------------------------------------------------- acceptance (issue 4)

PAPER_J1 = ["cb**2 + sb**2 - 1", "270*ca**2 - 11*ca*cb + 270*cb**2 - 601*sa*sb - 551",
            "11*ca*cb - 270*cb**2 + 270*sa**2 + 601*sa*sb + 281"]
PAPER_J2 = ["cb**2 + sb**2 - 1", "270*ca**2 - 11*ca*cb + 270*cb**2 + 601*sa*sb - 551",
            "11*ca*cb - 270*cb**2 + 270*sa**2 - 601*sa*sb + 281"]


def test_appendix_b_two_primes_match_the_paper():
    ctx, polys, circles = appendix_b()
    dec = minimal_primes(polys, circles)
    assert isinstance(dec, Decomposition) and dec.verified
    assert dec.strategy == "halftangent"
    assert dec.dimensions() == [1, 1]
    assert match_components([c.prime for c in dec], [PAPER_J1, PAPER_J2], ctx)
    # the reduced grevlex bases (tdeg(sa, ca, sb, cb)) have three elements, as in Maple
    assert [len(c.prime) for c in dec] == [3, 3]


@needs_singular
def test_appendix_b_bases_equal_singular_minassgtz():
    ctx, polys, circles = appendix_b()
    dec = minimal_primes(polys, circles)
    ref = singular.minimal_primes([text(p) for p in with_circles(polys, circles, ctx)],
                                  list(ctx.names()), "GTZ")
    ours = sorted(sorted(text(p) for p in c.prime) for c in dec)
    theirs = sorted(sorted(from_text(s, ctx) and text(from_text(s, ctx)) for s in R) for R in ref)
    assert ours == theirs                     # identical reduced bases
    assert match_components([c.prime for c in dec], ref, ctx)


@pytest.mark.parametrize("params,L1", [((45, 75), 25), ((40, 70), 20)])
def test_eq1_six_minimal_primes(params, L1):
    ctx, polys, circles = eq1(*params, L1)
    dec = minimal_primes(polys, circles)
    assert dec.verified and len(dec) == 6
    assert sorted(dec.dimensions()) == [1, 1, 1, 1, 2, 2]
    L = ctx.gens()[0]
    w = working_context(ctx.names())
    found = set()
    for comp in dec:
        if comp.dimension == 2:
            P = gb([to_context(p, w) for p in comp.prime], w)
            found |= {v for v in (L1, -L1) if contains_all(P, [to_context(L - v, w)], w)}
    assert found == {L1, -L1}


@needs_singular
def test_eq1_equals_singular_minassgtz():
    ctx, polys, circles = eq1(45, 75, 25)
    dec = minimal_primes(polys, circles)
    ref = singular.minimal_primes([text(p) for p in with_circles(polys, circles, ctx)],
                                  list(ctx.names()), "GTZ", timeout=60)
    assert match_components([c.prime for c in dec], ref, ctx)


# --------------------------------------------------------------------------- against Singular

SMALL = [
    (("c", "s", "x"), ["s**2*x", "x**2 - c*x"], [("c", "s")]),
    (("c", "s"), ["s**2"], [("c", "s")]),
    (("c1", "s1", "c2", "s2"), ["c1 - c2"], [("c1", "s1"), ("c2", "s2")]),
    (("c1", "s1", "c2", "s2"), ["c1*c2 - s1*s2", "s1 + s2"], [("c1", "s1"), ("c2", "s2")]),
    (("c1", "s1", "c2", "s2", "x"), ["x*(c1 + c2)", "x**2 - s1*s2"], [("c1", "s1"), ("c2", "s2")]),
    (("x", "y", "z"), ["x*y - z", "x*z - y", "y*z - x"], []),
    (("c", "s", "x"), ["(c + 1)*x", "s*x**2"], [("c", "s")]),
]


@needs_singular
@pytest.mark.parametrize("names,polys,circles", SMALL)
@pytest.mark.parametrize("strategy", ["auto", "gtz"])
def test_minimal_primes_match_singular(names, polys, circles, strategy):
    ctx = flint.fmpq_mpoly_ctx.get(names, "degrevlex")
    P = [from_text(p, ctx) for p in polys]
    dec = minimal_primes(P, circles, strategy=strategy)
    ref = singular.minimal_primes([text(p) for p in with_circles(P, circles, ctx)], list(names))
    assert match_components([c.prime for c in dec], ref, ctx)


@needs_singular
def test_verification_with_large_products_matches_singular_char():
    """Found by differential fuzzing (three angles and L, 23 primes): the radical test's
    cubes of products reached 72,000 terms (19 s); with large powers left to the
    intersection it takes seconds.  Singular's minAssGTZ does not finish in 30 s, its
    minAssChar is the reference."""
    names = ("s_x", "c_x", "s_y", "c_y", "s_z", "c_z", "L")
    ctx = flint.fmpq_mpoly_ctx.get(names, "degrevlex")
    polys = ["(-2*c_y - 2*s_y + 2*L - 1)**2*(c_z - c_x)",
             "(-c_x - s_x - c_y - s_y)*(2*c_x**2 - 1 - c_z)",
             "(-s_y - c_z + s_z - 2)*L"]
    circles = [("c_x", "s_x"), ("c_y", "s_y"), ("c_z", "s_z")]
    P = [from_text(p, ctx) for p in polys]
    dec = minimal_primes(P, circles)
    assert dec.verified and len(dec) == 23
    ref = singular.minimal_primes([text(p) for p in with_circles(P, circles, ctx)],
                                  ["L"] + list(names[:-1]), "Char", timeout=120)
    assert match_components([c.prime for c in dec], ref, ctx)


FREE_CIRCLES = [
    # one 4R chain of the paper's Eq. (1) in the ring of both chains: psi_a, psi_b occur
    # in no generator (left out, then put back; 16 half-tangent charts before, 4 now)
    (("s_phi_a", "c_phi_a", "s_phi_b", "c_phi_b", "s_psi_a", "c_psi_a", "s_psi_b",
      "c_psi_b", "L"),
     ["4050*c_phi_a*c_phi_b - 4050*s_phi_a*s_phi_b + 90*L*(c_phi_a + c_phi_b) + L**2 + 3425",
      "11250*c_phi_a*c_phi_b - 11250*s_phi_a*s_phi_b + 150*L*(c_phi_a + c_phi_b) + L**2"
      " + 10625"],
     [("c_phi_a", "s_phi_a"), ("c_phi_b", "s_phi_b"), ("c_psi_a", "s_psi_a"),
      ("c_psi_b", "s_psi_b")], 3, "Char"),     # (minAssGTZ takes > 120 s here)
    (("s_x", "c_x", "s_y", "c_y", "s_z", "c_z"),
     ["(s_z - s_x)*(-2*c_z + s_z - 2)*(s_z + c_z + 1)"],
     [("c_x", "s_x"), ("c_y", "s_y"), ("c_z", "s_z")], 5, "GTZ"),
]


@needs_singular
@pytest.mark.parametrize("names,polys,circles,count,method", FREE_CIRCLES)
def test_minimal_primes_with_free_circles_match_singular(names, polys, circles, count, method):
    ctx = flint.fmpq_mpoly_ctx.get(names, "degrevlex")
    P = [from_text(p, ctx) for p in polys]
    dec = minimal_primes(P, circles)
    assert dec.verified and dec.stats["free_circles"] >= 1 and len(dec) == count
    ref = singular.minimal_primes([text(p) for p in with_circles(P, circles, ctx)],
                                  list(names), method, timeout=120)
    assert match_components([c.prime for c in dec], ref, ctx)
    # every component has the free circles' dimension added
    assert all(c.dimension == dimension_of(gb(c.prime, ctx), ctx) for c in dec)


PRIMARY = [
    (("x", "y"), ["x**2", "x*y"], []),
    (("x", "y", "z"), ["x*y*z", "x**2*(y - 1)"], []),
    (("x", "y", "z"), ["x**3 - y**2", "x*(y - z)**2"], []),
    (("c", "s", "x"), ["s**2*x", "x**2"], [("c", "s")]),
    (("c", "s", "x"), ["(c - 1)**2*x", "s*x"], [("c", "s")]),
    (("c1", "s1", "c2", "s2"), ["(c1 - c2)**2"], [("c1", "s1"), ("c2", "s2")]),
    # twelve points with coordinates in {-1, 0, 1} in one branch: every form with small
    # coefficients tried took one value at two of them (it raised "no separating linear
    # form" before the pieces such a form gives were decomposed again); 14 components
    (("s_x", "c_x", "s_y", "c_y"), ["c_x**2*(2*c_y**2 - 1 - c_x)", "c_x*s_y*c_y"],
     [("c_x", "s_x"), ("c_y", "s_y")]),
    # the angle y occurs in no generator: decomposed without its circle, which is put back
    # (with it the GTZ search ran past 150 s; Singular 0.03 s)
    (("s_x", "c_x", "s_y", "c_y", "s_z", "c_z"),
     ["(s_z - s_x)*(-2*c_z + s_z - 2)*(s_z + c_z + 1)"],
     [("c_x", "s_x"), ("c_y", "s_y"), ("c_z", "s_z")]),
    # radical, so its minimal primes are its decomposition (found by fuzzing: GTZ's
    # saturations over Q(L) ran past 60 s once; Singular 0.05 s)
    (("s_x", "c_x", "s_y", "c_y", "s_z", "c_z", "L"),
     ["9*c_x**2 - 1", "2*c_y + 1", "s_z + L**2 - 2"],
     [("c_x", "s_x"), ("c_y", "s_y"), ("c_z", "s_z")]),
    # not radical, a parameter: the top components come by separators from the minimal
    # primes (found by fuzzing: GTZ's minimal polynomials over Q(L) ran past 60 s)
    (("s_x", "c_x", "s_y", "c_y", "L"),
     ["(L**2 - 2)**3*(3*c_y - 1)**3*(s_x + 1 - c_x)"],
     [("c_x", "s_x"), ("c_y", "s_y")]),
    (("s_x", "c_x", "s_y", "c_y", "s_z", "c_z", "L"),
     ["(-2*c_z + 2*s_z - 2)**2*(c_x - c_y + 1)"],
     [("c_x", "s_x"), ("c_y", "s_y"), ("c_z", "s_z")]),
]


@needs_singular
@pytest.mark.parametrize("names,polys,circles", PRIMARY)
@pytest.mark.parametrize("strategy", ["auto", "gtz"])
def test_primary_decomposition_matches_singular(names, polys, circles, strategy):
    # (GTZ ran past 60 s on the first case, saturating by leading coefficients; they are
    # now proved non-zero-divisors by Hilbert series, and it runs like the others)
    ctx = flint.fmpq_mpoly_ctx.get(names, "degrevlex")
    P = [from_text(p, ctx) for p in polys]
    dec = primary_decomposition(P, circles, strategy=strategy)
    assert dec.kind == "primary" and dec.verified
    if strategy == "gtz":
        assert dec.strategy == "gtz"
    elif dec.strategy == "radical":
        # the radical test answered: every component is its own prime
        assert all(comp.primary == comp.prime for comp in dec)
    ref = singular.primary_decomposition([text(p) for p in with_circles(P, circles, ctx)],
                                         list(names))
    assert len(ref) == len(dec)
    used = set()
    for comp in dec:
        hits = [i for i, (Q, R) in enumerate(ref)
                if i not in used and same_ideal(comp.prime, R, ctx)]
        assert len(hits) == 1
        used.add(hits[0])
        # embedded components are not unique; isolated ones are
        w = working_context(names)
        mine = gb([to_context(p, w) for p in comp.prime], w)
        isolated = not any(o is not comp and contains_all(mine, [to_context(p, w) for p in o.prime], w)
                           for o in dec)
        if isolated:
            assert same_ideal(comp.primary, ref[hits[0]][0], ctx)


@pytest.mark.parametrize("names,polys,circles", PRIMARY[:8])
def test_primary_by_separators_and_by_forms_agree(names, polys, circles):
    """The two ways to the top components (minimal primes and separators; GTZ's forms
    and minimal polynomials) give the same verified decomposition."""
    from trigfactor.decompose.primary import gtz_primary
    ctx = working_context(names)
    gens = [from_text(p, ctx) for p in polys]
    gens += [from_text(f"{c}**2 + {s}**2 - 1", ctx) for c, s in circles]
    results = []
    for separators in (True, False):
        found = gtz_primary(gens, ctx, circles=circles, separators=separators,
                            minimal_primes=minimal_primes)
        verify_primary(gens, [(Q, P) for Q, P, _ in found], ctx)
        results.append(sorted(str(P) for _, P, _ in found))
    assert results[0] == results[1]


def test_primary_decomposition_embedded_component():
    ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "degrevlex")
    x, y = ctx.gens()
    dec = primary_decomposition([x**2, x*y])
    assert dec.strategy == "gtz"                       # not radical: GTZ
    assert primary_decomposition([x * y]).strategy == "radical"
    assert [(c.primary, c.prime) for c in dec] == [([x], [x]), ([y, x**2], [y, x])]
    q, p = dec[1]
    assert dec[1].dimension == 0 and p == [y, x]


# --------------------------------------------------------------------------- properties

def _random_circle_ideal(draw):
    ctx = flint.fmpq_mpoly_ctx.get(("c", "s", "x"), "degrevlex")
    c, s, x = ctx.gens()
    atoms = [c - 1, c + 1, s, c, s - c, x, x - c, x - s, x**2 - 2, c*x - s, x + 1]
    k = draw(st.integers(1, 2))
    polys = []
    for _ in range(k):
        idx = draw(st.lists(st.integers(0, len(atoms) - 1), min_size=1, max_size=3))
        p = ctx.from_dict({(0, 0, 0): 1})
        for i in idx:
            p = p * atoms[i]
        polys.append(p)
    return ctx, polys


@st.composite
def circle_ideals(draw):
    return _random_circle_ideal(draw)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(circle_ideals())
def test_property_components_prime_contain_and_cover(data):
    ctx, polys = data
    dec = minimal_primes(polys, [("c", "s")])
    check_properties(polys, [("c", "s")], dec, ctx)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(circle_ideals())
def test_property_strategies_agree(data):
    ctx, polys = data
    a = minimal_primes(polys, [("c", "s")], strategy="halftangent")
    b = minimal_primes(polys, [("c", "s")], strategy="gtz")
    assert sorted(str(c.prime) for c in a) == sorted(str(c.prime) for c in b)


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(circle_ideals())
def test_property_primary_intersection_is_the_ideal(data):
    ctx, polys = data
    dec = primary_decomposition(polys, [("c", "s")])
    w = working_context(ctx.names())
    gens = [to_context(p, w) for p in with_circles(polys, [("c", "s")], ctx)]
    G = gb(gens, w)
    inter = None
    for comp in dec:
        Q = [to_context(p, w) for p in comp.primary]
        assert contains_all(Q, gens, w)
        inter = Q if inter is None else intersect(inter, Q, w)
    if inter is None:
        assert G == [w.from_dict({(0, 0, 0): 1})]
    else:
        assert contains_all(G, inter, w) and contains_all(inter, G, w)


# --------------------------------------------------------------------------- edge cases, errors

def test_unit_ideal_has_no_component():
    ctx = flint.fmpq_mpoly_ctx.get(("c", "s"), "degrevlex")
    c, s = ctx.gens()
    assert len(minimal_primes([c - 2, s], [("c", "s")])) == 0
    assert len(primary_decomposition([c - 2, s], [("c", "s")])) == 0
    # a constant generator beside a circle no generator uses (found by fuzzing: the free
    # circle was split off, leaving a ring with no variables)
    ctx2 = flint.fmpq_mpoly_ctx.get(("c", "s", "d", "t"), "degrevlex")
    one = ctx2.from_dict({(0, 0, 0, 0): 3})
    assert len(primary_decomposition([one], [("c", "s"), ("d", "t")])) == 0


def test_circle_only_is_prime():
    ctx = flint.fmpq_mpoly_ctx.get(("c", "s", "x"), "degrevlex")
    c, s, x = ctx.gens()
    dec = minimal_primes([ctx.from_dict({})], [("c", "s")])
    assert [c_.prime for c_ in dec] == [[c**2 + s**2 - 1]]
    assert dec.dimensions() == [2]


def test_points_at_pi_are_found():
    # s = 0 has the two points c = 1 (t = 0) and c = -1 (theta = pi, missed by the chart)
    ctx = flint.fmpq_mpoly_ctx.get(("c", "s", "x"), "degrevlex")
    c, s, x = ctx.gens()
    dec = minimal_primes([s, x*(c + 1)], [("c", "s")])
    primes = sorted(str(p.prime) for p in dec)
    assert primes == ["[s, c + 1]", "[x, s, c - 1]"]


def test_input_context_and_order_are_kept():
    ctx = flint.fmpq_mpoly_ctx.get(("x", "c", "s"), "lex")
    x, c, s = ctx.gens()
    dec = minimal_primes([x*s], [("c", "s")])
    for comp in dec:
        assert all(p.context() is ctx for p in comp.prime)


def test_bad_arguments():
    ctx = flint.fmpq_mpoly_ctx.get(("c", "s"), "degrevlex")
    c, s = ctx.gens()
    other = flint.fmpq_mpoly_ctx.get(("u",), "degrevlex").gens()[0]
    with pytest.raises(IdealError, match="not a generator"):
        minimal_primes([c], [("c", "z")])
    with pytest.raises(IdealError, match="two circles"):
        minimal_primes([c], [("c", "s"), ("s", "c")])
    with pytest.raises(IdealError, match="strategy"):
        minimal_primes([c], [("c", "s")], strategy="magic")
    with pytest.raises(IdealError, match="one context"):
        minimal_primes([c, other])
    with pytest.raises(IdealError, match="at least one"):
        minimal_primes([])
    with pytest.raises(IdealError):
        minimal_primes(["c"])
    assert issubclass(IdealError, ValueError)


def test_deadline_raises_timeout():
    ctx, polys, circles = eq1(45, 75, 25)
    with pytest.raises(TimeoutExceeded):
        minimal_primes(polys, circles, deadline=time.monotonic() - 1)


def test_verification_rejects_wrong_answers():
    w = working_context(["x", "y"])
    x, y = w.gens()
    with pytest.raises(VerificationError, match="radical"):
        verify_minimal_primes([x*y], [gb([x], w)], w)
    with pytest.raises(VerificationError, match="prime"):
        verify_minimal_primes([x**2 - 1], [gb([x**2 - 1], w)], w)
    with pytest.raises(VerificationError, match="redundant"):
        verify_minimal_primes([x*y], [gb([x], w), gb([y], w), gb([x, y], w)], w)
    with pytest.raises(VerificationError, match="contain"):
        verify_minimal_primes([x*y], [gb([x - 1], w), gb([y], w)], w)


def test_strategy_is_recorded():
    ctx, polys, circles = appendix_b()
    assert minimal_primes(polys, circles).strategy == "halftangent"
    w = flint.fmpq_mpoly_ctx.get(("x", "y"), "degrevlex")
    x, y = w.gens()
    assert minimal_primes([x*y]).strategy == "gtz"
    assert primary_decomposition([x*y]).strategy == "radical"
    assert primary_decomposition([x*y], strategy="gtz").strategy == "gtz"


# ---------------------------------------------------------------------- graphs over circles

_ISO = [(1, 0, 1), (1, 0, -1), (-1, 0, 1), (-1, 0, -1), (1, 1, 1), (1, 1, -1), (-1, 1, 1),
        (-1, 1, -1)]   # (sign of c', index of the image of c in (c, s), sign of s')


@settings(max_examples=40, deadline=None)
@given(st.lists(st.one_of(st.none(), st.tuples(st.integers(0, 2), st.integers(0, 7))),
                min_size=3, max_size=3),
       st.one_of(st.none(), st.integers(-3, 3)))
def test_property_graphs_over_circles_are_recognised_and_prime(maps, value):
    """Angles either free or an isometric image of a free angle, L free or constant: the
    reduced basis is recognised as a graph over circles, which certify_prime accepts."""
    names = ("c0", "s0", "c1", "s1", "c2", "s2", "L")
    ctx = working_context(names)
    g = ctx.gens()
    free = [k for k, m in enumerate(maps) if m is None or maps[m[0]] is not None or m[0] == k]
    polys = [g[2 * k] ** 2 + g[2 * k + 1] ** 2 - 1 for k in free]
    for k, m in enumerate(maps):
        if k in free:
            continue
        src, (a, i, b) = m[0], _ISO[m[1]]
        cs = (g[2 * src], g[2 * src + 1])
        polys += [g[2 * k] - a * cs[i], g[2 * k + 1] - b * cs[1 - i]]
    if value is not None:
        polys.append(g[6] - value)
    G = gb(polys, ctx)
    from trigfactor.decompose.certify import is_graph_over_circles
    assert is_graph_over_circles(G, ctx)
    assert certify_prime(G, ctx)
    assert dimension_of(G, ctx) == len(free) + (value is None)


def test_graphs_over_circles_reject_fibre_products_and_agree_with_singular():
    from trigfactor.decompose.certify import is_graph_over_circles
    names = ("c1", "s1", "c2", "s2", "L")
    ctx = working_context(names)
    c1, s1, c2, s2, L = ctx.gens()
    # cos(a) = -cos(b): two components (s1 = +-s2), not a graph
    split = gb([c1 + c2, c1**2 + s1**2 - 1, c2**2 + s2**2 - 1], ctx)
    assert not is_graph_over_circles(split, ctx) and not certify_prime(split, ctx)
    # a circle of radius 2 is no circle relation (still prime, by the general route)
    assert not is_graph_over_circles(gb([c1**2 + s1**2 - 4, c2, s2, L], ctx), ctx)
    if singular.available():
        graph = gb([L - 25, c1 + c2, s1 - s2, c2**2 + s2**2 - 1], ctx)
        assert is_graph_over_circles(graph, ctx)
        ref = singular.minimal_primes([text(p) for p in graph], list(names), "GTZ", timeout=60)
        assert len(ref) == 1 and same_ideal(graph, ref[0], ctx)
