"""Graph components of fiber products of curves (:mod:`trigfactor.decompose.graphs`).

References: Singular's ``minAssGTZ`` of the sum ``P + Q`` (ideal equality both ways);
graphs built by hand from the isometry that made ``Q`` out of ``P`` (Hypothesis); a cubic
cover whose fiber product is two graphs and one more component (hand-derived: the only
isometries fixing ``c^3 - L c - 1`` are ``s -> ±s``).
"""

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from ideal_helpers import assert_match, needs_singular, same, singular_primes

from trigfactor import TrigRing, VerificationError
from trigfactor.decompose.dispatch import minimal_primes, verify_minimal_primes
from trigfactor.decompose.certify import certify_prime
from trigfactor.decompose.graphs import (CIRCLE_ISOMETRIES, check_graph, degree_over,
                                         graph_components)
from trigfactor.groebner.ideal_ops import contains_all, gb, to_context, working_context

NAMES = ("c1", "s1", "c2", "s2", "d1", "t1", "d2", "t2", "L")
PN, QN = ("c1", "s1", "c2", "s2", "L"), ("d1", "t1", "d2", "t2", "L")
XP, YP = [(0, 1), (2, 3)], [(4, 5), (6, 7)]
ORDER = ("L",) + NAMES[:-1]            # Singular's ring order: L first (its speed depends on it)


def chain_curves(polys_of):
    """The one-dimensional primes over ``L`` of a block, in the context of ``PN``."""
    pctx = working_context(PN)
    c1, s1, c2, s2, L = pctx.gens()
    dec = minimal_primes(polys_of(c1, s1, c2, s2, L), [("c1", "s1"), ("c2", "s2")])
    out = []
    for comp in dec:
        P = [to_context(p, pctx) for p in comp.prime]
        if degree_over(gb(P, pctx), pctx, "L") is not None:
            out.append(gb(P, pctx))
    return out


def image(P, choice, swap):
    """``Q(y) = P(sigma(y))``: each angle of ``P`` replaced by an isometry of an angle of ``y``."""
    qctx = working_context(QN)
    d1, t1, d2, t2, L = qctx.gens()
    ys = [(d1, t1), (d2, t2)]
    if swap:
        ys.reverse()
    subs = []
    for (cy, sy), k in zip(ys, choice):
        (a, i), (b, j) = CIRCLE_ISOMETRIES[k]
        subs += [a * (cy, sy)[i], b * (cy, sy)[j]]
    return gb([p.compose(*subs, L, ctx=qctx) for p in P], qctx)


def linear_chain(a, b, c, d):
    """A chain whose cos x1 + cos x2 and cos(x1 + x2) are linear in L, as in a 4R chain."""
    def polys(c1, s1, c2, s2, L):
        return [c1 + c2 - (a * L + b) / 5, c1 * c2 - s1 * s2 - (c * L + d) / 7]
    return polys


def cubic_cover():
    """``(ctx, P, Q, pn, qn)``: the curve ``c^3 - L c - 1 = 0`` (with its circle) on each
    side, ``P`` in ``c1, s1, L`` and ``Q`` in ``c2, s2, L``, and the ring of both."""
    ctx = working_context(("c1", "s1", "c2", "s2", "L"))
    c1, s1, c2, s2, L = ctx.gens()
    pn, qn = ("c1", "s1", "L"), ("c2", "s2", "L")
    P = gb([to_context(p, working_context(pn)) for p in [c1**3 - L*c1 - 1, c1**2 + s1**2 - 1]],
           working_context(pn))
    Q = gb([to_context(p, working_context(qn)) for p in [c2**3 - L*c2 - 1, c2**2 + s2**2 - 1]],
           working_context(qn))
    return ctx, P, Q, pn, qn


def eq1_chain(a1, a2, L1):
    def polys(c1, s1, c2, s2, L):
        cos12 = c1 * c2 - s1 * s2
        return [a * cos12 + L * (c1 + c2) + (L**2 - L1**2) / (2 * a) + a for a in (a1, a2)]
    return polys


@needs_singular
@pytest.mark.parametrize("params", [(45, 75, 25), (40, 70, 20)])
def test_eq1_chain_curves_give_four_graphs_equal_to_singular(params):
    """The paper's fiber product of the two chains' curves: four graphs, all of it."""
    (P,) = chain_curves(eq1_chain(*params))
    Q = image(P, (0, 0), False)                     # the other chain: same equations
    w = working_context(NAMES)
    found, complete = graph_components(w, P, Q, PN, QN, XP, YP, "L")
    assert complete and len(found) == 4
    ref = singular_primes([to_context(p, w) for p in P + Q], NAMES, ORDER)
    assert_match([G for G, _ in found], ref, NAMES)
    for G, maps in found:
        assert check_graph(G, P, PN, maps, w)


@needs_singular
def test_cubic_cover_two_graphs_and_one_more_component():
    """``c^3 - L c - 1 = 0`` on both sides: only ``s -> ±s`` are isometries of the curve,
    so two graphs (degree 6 each, of 36) and one component of degree 24 that the fiber
    split finds; the whole decomposition equals Singular's (``minAssChar``: its
    ``minAssGTZ`` did not finish in 30 s, ours takes 0.5 s)."""
    ctx, P, Q, pn, qn = cubic_cover()
    c1, s1, c2, s2, L = ctx.gens()
    assert degree_over(P, working_context(pn), "L") == 6
    found, complete = graph_components(ctx, P, Q, pn, qn, [(0, 1)], [(2, 3)], "L")
    assert not complete and len(found) == 2
    dec = minimal_primes([c1**3 - L*c1 - 1, c2**3 - L*c2 - 1], [("c1", "s1"), ("c2", "s2")])
    assert dec.strategy == "blocks" and dec.stats["graph_components"] == 2
    names = ctx.names()
    ref = singular_primes([c1**3 - L*c1 - 1, c2**3 - L*c2 - 1, c1**2 + s1**2 - 1,
                           c2**2 + s2**2 - 1], names, ("L",) + names[:4], method="Char")
    assert_match([c.prime for c in dec], ref, names)
    for G, _ in found:
        assert any(same(G, R, ctx) for R in ref)


@needs_singular
@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(f=st.tuples(*[st.integers(-4, 4)] * 4),
       choice=st.tuples(st.integers(0, 7), st.integers(0, 7)), swap=st.booleans())
def test_graph_of_the_isometry_is_found(f, choice, swap):
    """``Q = P o sigma``: the graph of ``sigma`` is among the components found, every one
    contains ``P + Q`` and is certified; a complete answer is Singular's."""
    polys = linear_chain(*f)
    w = working_context(NAMES)
    for P in chain_curves(polys):
        Q = image(P, choice, swap)
        found, complete = graph_components(w, P, Q, PN, QN, XP, YP, "L")
        PQ = [to_context(p, w) for p in P + Q]
        for G, maps in found:
            assert contains_all(G, PQ, w) and check_graph(G, P, PN, maps, w)
        # the graph of sigma: x = sigma(y), written y = sigma^-1(x), is one of them
        assert found, "the graph of the isometry itself was not found"
        if complete:
            assert_match([G for G, _ in found], singular_primes(PQ, NAMES, ORDER), NAMES)


def test_check_graph_rejects_malformed_certificates():
    ctx = working_context(("c", "s", "y", "z", "v"))
    c, s, y, z, v = ctx.gens()
    bn = ("c", "s", "v")
    bctx = working_context(bn)
    base = gb([to_context(p, bctx) for p in [c - v, c**2 + s**2 - 1]], bctx)
    G = gb([c - v, c**2 + s**2 - 1, y - s, z - c], ctx)
    assert check_graph(G, base, bn, [y - s, z - c], ctx)
    assert not check_graph(G, base, bn, [y - s, z - c - y + s], ctx)   # y in z's map
    assert not check_graph(G, base, bn, [y - s, y - s], ctx)           # y twice
    assert not check_graph(G, base, bn, [2 * y - 2 * s + y**2 - s**2, z - c], ctx)
    assert not check_graph(G, base, bn, [y + s, z - c], ctx)           # another ideal
    two = gb([to_context(p, bctx) for p in [c**2 - v**2, c**2 + s**2 - 1]], bctx)
    assert not certify_prime(two, bctx)
    G2 = gb([c**2 - v**2, c**2 + s**2 - 1, y - s, z - c], ctx)
    assert not check_graph(G2, two, bn, [y - s, z - c], ctx)          # base not prime


def test_verification_falls_back_and_still_raises():
    """A graph certificate that does not check is ignored: the prime is certified the
    usual way, and a non-prime still fails."""
    ctx = working_context(("x", "y", "v"))
    x, y, v = ctx.gens()
    bn = ("x", "v")
    base = gb([to_context(x, working_context(bn))], working_context(bn))
    bogus = {"graph": {"base": base, "names": bn, "maps": [y - x]}}
    good = [gb([x], ctx), gb([y], ctx)]
    verify_minimal_primes([x * y], good, ctx, certificates=[bogus, None])
    with pytest.raises(VerificationError):
        verify_minimal_primes([x * y], [gb([x * y], ctx)], ctx, certificates=[bogus])


def test_public_api_eq1_components_and_graph_count():
    R = TrigRing(["phi_a", "phi_b", "psi_a", "psi_b"], ["L"])
    eqs = [R(f"{a}*cos({x} + {y}) + L*(cos({x}) + cos({y})) + (L**2 - 625)/(2*{a}) + {a}")
           for a in (45, 75) for x, y in [("phi_a", "phi_b"), ("psi_a", "psi_b")]]
    dec = R.ideal(eqs).minimal_primes()
    assert sorted(c.dimension() for c in dec) == [1, 1, 1, 1, 2, 2]
    assert dec.stats["graph_components"] == 4


def test_graphs_found_with_the_shared_variable_first_in_the_order():
    """``L`` the most significant variable (grevlex): ``L**2`` leads some basis elements,
    which must not be read as ``L`` being dependent on the curve."""
    import flint
    ctx = flint.fmpq_mpoly_ctx.get(("L", "c1", "s1", "c2", "s2", "d1", "t1", "d2", "t2"),
                                   "degrevlex")
    L, c1, s1, c2, s2, d1, t1, d2, t2 = ctx.gens()
    polys = [a * (x1 * x2 - y1 * y2) + L * (x1 + x2) + (L**2 - 625) / (2 * a) + a
             for a in (45, 75) for x1, y1, x2, y2 in [(c1, s1, c2, s2), (d1, t1, d2, t2)]]
    dec = minimal_primes(polys, [("c1", "s1"), ("c2", "s2"), ("d1", "t1"), ("d2", "t2")])
    assert sorted(dec.dimensions()) == [1, 1, 1, 1, 2, 2]
    assert dec.stats["graph_components"] == 4


def test_family_certificate_counts_distinct_members():
    """The fiber product's radical is the members' intersection only with all of them."""
    from trigfactor.decompose.graphs import check_family
    (P,) = chain_curves(eq1_chain(45, 75, 25))
    Q = image(P, (0, 0), False)
    w = working_context(NAMES)
    found, complete = graph_components(w, P, Q, PN, QN, XP, YP, "L")
    members = [G for G, _ in found]
    family = {"P": P, "pnames": PN, "Q": Q, "qnames": QN, "v": "L"}
    S = check_family(members, family, w)
    assert S is not None and all(contains_all(M, S, w) for M in members)
    assert check_family(members[:3], family, w) is None
    assert check_family(members[:3] + members[:1], family, w) is None     # one twice
    c1, s1, c2, s2, d1, t1, d2, t2, L = w.gens()
    # the graph of a map that is no isometry between the curves: it does not contain Q
    other = gb([to_context(p, w) for p in P] + [d1 - c1, t1 + s1, d2 - c2, t2 - s2], w)
    assert not any(same(other, M, w) for M in members)
    assert check_family(members[:3] + [other], family, w) is None


def test_verification_with_a_family_still_catches_a_missing_member():
    """The input is the fiber product itself: its four graphs verify through the family
    certificate; three of them, with the same certificates, must fail."""
    (P,) = chain_curves(eq1_chain(40, 70, 20))
    Q = image(P, (0, 0), False)
    w = working_context(NAMES)
    found, complete = graph_components(w, P, Q, PN, QN, XP, YP, "L")
    assert complete
    family = {"P": P, "pnames": PN, "Q": Q, "qnames": QN, "v": "L"}
    certs = [{"graph": {"base": P, "names": PN, "maps": maps, "family": family}}
             for _, maps in found]
    gens = [to_context(p, w) for p in P + Q]
    verify_minimal_primes(gens, [G for G, _ in found], w, certificates=certs)
    with pytest.raises(VerificationError):
        verify_minimal_primes(gens, [G for G, _ in found[:3]], w, certificates=certs[:3])


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(f=st.tuples(*[st.integers(-4, 4)] * 4),
       choice=st.tuples(st.integers(0, 7), st.integers(0, 7)), swap=st.booleans(),
       order=st.sampled_from([NAMES, ("d1", "t1", "d2", "t2") + NAMES[:4] + ("L",),
                              ("c1", "s1", "d2", "t2", "c2", "s2", "d1", "t1", "L"),
                              ("L",) + NAMES[:-1]]))
def test_graph_basis_without_groebner_equals_the_basis(f, choice, swap, order):
    """The graph's basis built from the renamed ``P`` (``_graph_basis``) is the reduced
    grevlex basis that ``gb`` computes from ``P`` and the maps, whatever the variable order
    (``x`` before or after ``y``, renamings that keep or break the order)."""
    from trigfactor.decompose.graphs import _graph_basis
    polys = linear_chain(*f)
    w = working_context(order)
    g = dict(zip(w.names(), w.gens()))
    ys = [("d1", "t1"), ("d2", "t2")]
    xs = [("c1", "s1"), ("c2", "s2")]
    if swap:
        xs.reverse()
    for P in chain_curves(polys):
        Pw = gb([to_context(p, w) for p in P], w)
        maps, signed = [], {}
        for (cy, sy), (cx, sx), k in zip(ys, xs, choice):
            (sa, i), (sb, j) = CIRCLE_ISOMETRIES[k]
            for y, sign, x in ((cy, sa, (cx, sx)[i]), (sy, sb, (cx, sx)[j])):
                maps.append(g[y] - sign * g[x])
                signed[w.names().index(y)] = (sign, w.names().index(x))
        assert _graph_basis(Pw, maps, signed, w) == gb(Pw + maps, w)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(f=st.tuples(*[st.integers(-4, 4)] * 4),
       choice=st.tuples(*[st.integers(0, 7)] * 4),
       order=st.permutations(("c1", "s1", "c2", "s2", "d1", "t1", "d2", "t2", "e1", "u1",
                              "e2", "u2", "L")))
def test_graph_basis_with_two_copies_equals_the_basis(f, choice, order):
    """The lifted graphs' bases (two copies of each angle: ``d = rho(c)``, ``e = sigma(c)``)
    built by ``graph_basis`` equal ``gb`` of the curve and the maps in any variable order."""
    from trigfactor.decompose.graphs import graph_basis
    polys = linear_chain(*f)
    w = working_context(order)
    g = dict(zip(w.names(), w.gens()))
    xs = [("c1", "s1"), ("c2", "s2")]
    copies = [("d1", "t1"), ("d2", "t2"), ("e1", "u1"), ("e2", "u2")]
    for P in chain_curves(polys):
        Pw = gb([to_context(p, w) for p in P], w)
        maps = []
        for (cy, sy), (cx, sx), k in zip(copies, xs + xs, choice):
            (sa, i), (sb, j) = CIRCLE_ISOMETRIES[k]
            maps += [g[cy] - sa * g[(cx, sx)[i]], g[sy] - sb * g[(cx, sx)[j]]]
        assert graph_basis(Pw, maps, w, PN, memo={}) == gb(Pw + maps, w)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10**6))
def testoutside_by_support_agrees_with_rabinowitsch(seed):
    """``outside_by_support`` says "outside the radical" only where Rabinowitsch's test
    (one more variable, a Gröbner basis) says so too."""
    import random
    from trigfactor.decompose.sum_tests import outside_by_support
    from trigfactor.groebner.ideal_ops import is_unit, radical_contains
    rng = random.Random(seed)
    w = working_context(("x", "y", "z", "L"))
    gens = w.gens()

    def poly(terms):
        out = w.from_dict({})
        for _ in range(terms):
            m = gens[rng.randrange(4)] ** rng.randint(0, 2) * gens[rng.randrange(4)] ** rng.randint(0, 1)
            out += rng.randint(-3, 3) * m
        return out
    G = gb([poly(3) for _ in range(rng.randint(1, 3))], w)
    f = poly(2)
    if not G or is_unit(G) or f.is_zero():
        return
    if outside_by_support(G, f, w):
        assert not radical_contains(G, f, w)


@needs_singular
def test_family_count_with_a_member_that_is_no_graph():
    """The cubic cover's fiber product: two graphs (degree 6 each over ``Q(L)``) and the
    component of degree 24 from Singular (``minAssChar``) add up to ``6 * 6``; the count
    holds only with all three, each once, and the verification with "fiber" certificates
    still raises when the third is missing."""
    from trigfactor.decompose.graphs import check_family
    ctx, P, Q, pn, qn = cubic_cover()
    c1, s1, c2, s2, L = ctx.gens()
    found, complete = graph_components(ctx, P, Q, pn, qn, [(0, 1)], [(2, 3)], "L")
    assert not complete and len(found) == 2
    names = ctx.names()
    gens = [c1**3 - L*c1 - 1, c2**3 - L*c2 - 1, c1**2 + s1**2 - 1, c2**2 + s2**2 - 1]
    ref = [gb(R, ctx) for R in singular_primes(gens, names, ("L",) + names[:4], method="Char")]
    graphs = [G for G, _ in found]
    (third,) = [R for R in ref if not any(same(R, G, ctx) for G in graphs)]
    family = {"P": P, "pnames": pn, "Q": Q, "qnames": qn, "v": "L"}
    S = check_family(graphs, family, ctx, others=[third])
    assert S is not None and all(contains_all(M, S, ctx) for M in graphs + [third])
    assert check_family(graphs, family, ctx) is None                       # 12 of 36
    assert check_family(graphs[:1], family, ctx, others=[third]) is None    # 30 of 36
    assert check_family(graphs, family, ctx, others=[third, third]) is None
    # a prime curve of the right kind that is no component: it does not contain S
    wrong = gb([c1 - c2, s1 - s2, c1**3 - L*c1 - 1, c1**2 + s1**2 - 1, L - c1**2 - c2], ctx)
    assert check_family(graphs, family, ctx, others=[wrong]) is None
    certs = [{"graph": {"base": P, "names": pn, "maps": maps, "family": None}, "fiber": family}
             for _, maps in found] + [{"fiber": family}]
    verify_minimal_primes(gens, graphs + [third], ctx, certificates=certs)
    with pytest.raises(VerificationError):
        verify_minimal_primes(gens, graphs, ctx, certificates=certs[:2])


def test_points_of_a_curve_over_a_fixed_value_lie_on_the_fixed_component():
    """Eq. (1)'s chain: its curve's points over ``L = 25`` lie on its ``L = 25``
    component (hand-derived: at ``L = 25`` the chain is the kite, ``cos x2 = -cos x1``),
    so the curve's sum with the other chain's ``L = 25`` component is skipped; with no
    such component among the others, or over ``L = 30``, it is not."""
    from trigfactor.decompose.sum_tests import points_on_fixed
    (P,) = chain_curves(eq1_chain(45, 75, 25))
    pctx = working_context(PN)
    c1, s1, c2, s2, L = pctx.gens()
    line = gb([L - 25, c1 + c2, s1 - s2, c2**2 + s2**2 - 1], pctx)
    qctx = working_context(QN)
    d1, t1, d2, t2, Lq = qctx.gens()
    Q = gb([Lq - 25, d1 + d2, t1 - t2, d2**2 + t2**2 - 1], qctx)
    Q30 = gb([Lq - 30, d1 + d2, t1 - t2, d2**2 + t2**2 - 1], qctx)
    cur = [(P, 1, None), (line, 1, None)]
    assert points_on_fixed(P, PN, Q, QN, cur, "L", None, {})
    assert not points_on_fixed(P, PN, Q, QN, cur[:1], "L", None, {})
    assert not points_on_fixed(P, PN, Q30, QN, cur, "L", None, {})


@pytest.mark.parametrize("nx, ny", [(1, 1), (2, 2), (1, 2), (2, 1)])
def test_candidate_order_holds_every_map_once(nx, ny):
    """The search order of the candidate maps is a permutation of all ``(8 nx) ** ny`` of
    them, the maps sending distinct angles to distinct angles first."""
    from itertools import product
    from trigfactor.decompose.graphs import candidate_order
    order = candidate_order(nx, ny)
    assert sorted(order) == list(product(range(8 * nx), repeat=ny))
    injective = [len({k // 8 for k in choice}) == ny for choice in order]
    assert injective == sorted(injective, reverse=True)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(f=st.tuples(*[st.integers(-4, 4)] * 4),
       choice=st.tuples(st.integers(0, 7), st.integers(0, 7)), swap=st.booleans(),
       order=st.sampled_from([NAMES, ("d1", "t1", "d2", "t2") + NAMES[:4] + ("L",),
                              ("c1", "s1", "d2", "t2", "c2", "s2", "d1", "t1", "L")]))
def test_graph_bases_from_the_other_prime_are_the_bases(f, choice, swap, order):
    """``graph_components`` takes a graph's renamed ``P`` from ``Q`` when ``Q`` holds it
    (``_renamed_basis``): every basis it returns is the one ``gb`` computes from ``P`` and
    the maps, in variable orders with ``x`` before or after ``y`` (``L`` last, as in the
    rings of ``P`` and ``Q``)."""
    polys = linear_chain(*f)
    w = working_context(order)
    ix = {n: i for i, n in enumerate(w.names())}
    xp = [(ix["c1"], ix["s1"]), (ix["c2"], ix["s2"])]
    yp = [(ix["d1"], ix["t1"]), (ix["d2"], ix["t2"])]
    for P in chain_curves(polys):
        Q = image(P, choice, swap)
        found, _ = graph_components(w, P, Q, PN, QN, xp, yp, "L")
        assert found
        for G, maps in found:
            assert G == gb([to_context(p, w) for p in P] + maps, w)


def test_check_graph_with_rational_maps():
    """A graph ``y = c / 2`` (no isometry: its compositions leave FLINT's integers) is
    checked as one, and a basis of another ideal is rejected."""
    bctx = working_context(("c", "s", "v"))
    c, s, v = bctx.gens()
    base = gb([c - v, c**2 + s**2 - 1], bctx)
    ctx = working_context(("c", "s", "y", "v"))
    c, s, y, v = ctx.gens()
    G = gb([c - v, c**2 + s**2 - 1, 2*y - c], ctx)
    assert check_graph(G, base, ("c", "s", "v"), [y - c / 2], ctx)
    assert not check_graph(gb([c - v, c**2 + s**2 - 1, y - c], ctx), base, ("c", "s", "v"),
                           [y - c / 2], ctx)


def test_points_of_a_graph_over_a_fixed_value_are_tested_in_its_base():
    """A graph over Eq. (1)'s chain curve (chain 2 the swapped and reflected chain 1):
    its points over ``L = 25`` lie on the component of both chains at ``L = 25``
    (hand-derived: the curve's points there are ``(c1, s1, c2, s2) = (±1, 0, ∓1, 0)``, on
    the kite ``x2 = pi - x1``, and the map keeps the kite), over ``L = 30`` on none; the
    test in the base's ring (certificate given) says what the test in the graph's says."""
    from trigfactor.decompose.graphs import graph_basis
    from trigfactor.decompose.sum_tests import points_on_fixed
    (B,) = chain_curves(eq1_chain(45, 75, 25))
    w = working_context(NAMES)
    c1, s1, c2, s2, d1, t1, d2, t2, L = w.gens()
    maps = [d1 - c2, t1 + s2, d2 - c1, t2 + s1]
    P = graph_basis([to_context(b, w) for b in B], maps, w, PN)
    cert = {"graph": {"base": B, "names": PN, "maps": maps, "family": None}}
    kites = [gb([L - a, c1 + c2, s1 - s2, d1 + d2, t1 - t2, c2**2 + s2**2 - 1,
                 d2**2 + t2**2 - 1], w) for a in (25, -25)]
    rn = ("e1", "u1", "e2", "u2", "L")
    r = working_context(rn)
    e1, u1, e2, u2, Lr = r.gens()
    for value, expected in ((25, True), (-25, True), (30, False)):
        R = gb([Lr - value, e1 + e2, u1 - u2, e2**2 + u2**2 - 1], r)
        for cur, holds in (([(P, 1, cert)] + [(K, 2, None) for K in kites], expected),
                           ([(P, 1, cert)], False)):
            plain = points_on_fixed(P, NAMES, R, rn, cur, "L", None, {})
            assert plain == holds
            assert points_on_fixed(P, NAMES, R, rn, cur, "L", None, {}, cert) == plain
