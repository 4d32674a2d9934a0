"""Fiber products of many blocks over one variable (:mod:`trigfactor.decompose.lifted`).

References: Singular's ``minAssGTZ`` (random one-angle blocks over ``v``, Hypothesis; sums
that are prime, sums that split into graphs, and sums that split but not into graphs, like
``x**2 - 2``, ``y**2 - 2``), the committed Singular counts of the 4-chain
(``tests/data/k_chains_reference.json``), and the hand-derived degree count of a family
(``2**m`` graphs over ``c = v`` for ``m`` more blocks; one fewer is not all of it).
"""

import json
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from ideal_helpers import assert_match, needs_singular, singular_primes

from trigfactor import TrigRing, VerificationError
from trigfactor.decompose.dispatch import minimal_primes, verify_minimal_primes
from trigfactor.decompose.graphs import check_family
from trigfactor.decompose.lifted import keep_minimal_primes, lifted_graphs
from trigfactor.groebner.ideal_ops import gb, keep_minimal, to_context, working_context

NAMES = ("c1", "s1", "c2", "s2", "c3", "s3", "v")
CIRCLES = [("c1", "s1"), ("c2", "s2"), ("c3", "s3")]
REFERENCE = json.loads((Path(__file__).resolve().parents[1] / "data"
                        / "k_chains_reference.json").read_text())


def _block(i, poly):
    """The prime of block ``i`` (``c_i, s_i, v``) cut by ``poly(c, s, v)`` and the circle."""
    names = (f"c{i}", f"s{i}", "v")
    ctx = working_context(names)
    c, s, v = ctx.gens()
    return gb([poly(c, s, v), c**2 + s**2 - 1], ctx), names


def test_lifted_graphs_make_one_family_that_check_family_counts():
    """Three blocks ``c_i = v``: the four graphs ``s2 = ±s1, s3 = ±s1`` lifted from the pair
    sums are one family over block 1 whose count (2 * 2) proves their intersection."""
    B, bn = _block(1, lambda c, s, v: c - v)
    Q2, qn2 = _block(2, lambda c, s, v: c - v)
    Q3, qn3 = _block(3, lambda c, s, v: c - v)
    ctx = working_context(NAMES)
    memo = {}
    fam2 = {"P": B, "pnames": bn, "Q": Q2, "qnames": qn2, "v": "v"}
    c1, s1, c2, s2, c3, s3, v = ctx.gens()
    members = []
    for sign in (1, -1):
        maps = [c2 - c1, s2 - sign * s1]
        K = gb([to_context(p, ctx) for p in B] + maps, ctx)
        cert = {"graph": {"base": B, "names": bn, "maps": maps, "family": fam2}}
        found, complete = lifted_graphs(ctx, K, cert, Q3, qn3, [("c3", "s3")], CIRCLES, "v",
                                        memo=memo)
        assert complete and len(found) == 2
        members += found
    fams = {id(c["graph"]["family"]) for _, _, c in members}
    assert len(fams) == 1                       # one family object for all four
    fam = members[0][2]["graph"]["family"]
    bases = [G for G, _, _ in members]
    S = check_family(bases, fam, ctx)
    assert S is not None
    assert check_family(bases[:3], fam, ctx) is None         # three of four: not all of it
    assert check_family(bases[:3] + bases[:1], fam, ctx) is None   # a repeated member
    # and the four are Singular's minimal primes of the sum
    ref = singular_primes([to_context(p, ctx) for p in B + Q2 + Q3], NAMES) \
        if _singular() else None
    if ref is not None:
        assert_match(bases, ref, NAMES)


def _singular():
    from trigfactor.backends import singular
    return singular.available()


# one-angle blocks over v: a curve c = p(v), c**2 = p(v) or c*s = p(v) with small p
_POLY = st.tuples(st.sampled_from(["c", "c2", "cs"]), st.integers(-3, 3), st.integers(-3, 3),
                  st.sampled_from([3, 5]))


def _poly(kind, a, b, q):
    def f(c, s, v):
        p = (a * v + b) / q if a else (v + b) / q
        return {"c": c - p, "c2": c**2 - p, "cs": c * s - p}[kind]
    return f


@needs_singular
@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(blocks=st.lists(_POLY, min_size=3, max_size=3), same=st.booleans())
def test_blocks_over_one_variable_against_singular(blocks, same):
    """Three one-angle blocks sharing ``v`` (the same curve on all when ``same``: graphs,
    lifted on the third block), decomposed and verified, equal to Singular's.  (Mixed
    blocks keep to ``c = p``: with ``c**2 = p`` or ``c s = p`` among others Singular took
    from 3 s to minutes.)"""
    if same:
        blocks = [blocks[0]] * 3
    else:
        blocks = [("c",) + tuple(rest) for _, *rest in blocks]
    ctx = working_context(NAMES)
    g = ctx.gens()
    polys = [_poly(*spec)(g[2 * i], g[2 * i + 1], g[6]) for i, spec in enumerate(blocks)]
    dec = minimal_primes(polys, CIRCLES)
    assert dec.verified
    circles = [g[2 * i] ** 2 + g[2 * i + 1] ** 2 - 1 for i in range(3)]
    ref = singular_primes(polys + circles, NAMES, ("v",) + NAMES[:-1], timeout=60)
    assert_match([c.prime for c in dec], ref, NAMES)


@needs_singular
def test_sums_that_split_but_not_into_graphs():
    """``c1 = v``, ``c2 = 2 v**2 - 1`` (``theta_2 = 2 theta_1``): ``s2 = ±2 v s1`` splits the
    pair sum (``x**2 - 2``, ``y**2 - 2`` style: ``s2**2 = 4 v**2 s1**2``) but is no
    isometry, so nothing is lifted; ``c1 = v``, ``c2 = v``, ``c3 = -v``: graphs
    (``c3 = -c1``) lifted on the third block.  Both equal Singular's."""
    ctx = working_context(NAMES)
    c1, s1, c2, s2, c3, s3, v = ctx.gens()
    circles = [c1**2 + s1**2 - 1, c2**2 + s2**2 - 1, c3**2 + s3**2 - 1]
    for polys, lifted in (([c1 - v, c2 - 2 * v**2 + 1, c3 - v], False),
                          ([c1 - v, c2 - v, c3 + v], True)):
        dec = minimal_primes(polys, CIRCLES)
        assert len(dec) == 4 and (dec.stats.get("lifted_graphs", 0) > 0) == lifted
        assert_match([c.prime for c in dec], singular_primes(polys + circles, NAMES, timeout=60),
                     NAMES)


def test_four_chains_against_the_singular_reference():
    """The 4-chain (16 links): Singular's 66 components (2 of dimension 4, 64 curves), by
    lifted graphs (one pair decomposition per new chain) and verified."""
    from mechanisms.linkages.k_chains import KChains
    system = KChains().build(k=4)
    R = TrigRing(list(system.angles), variables=list(system.variables))
    primes = R.ideal([R.parse(str(e)) for e in system.equations]).minimal_primes()
    assert len(primes) == REFERENCE["4"]["components"]
    assert sorted(P.dimension() for P in primes) == REFERENCE["4"]["dimensions"]


def test_keep_minimal_primes_is_keep_minimal_on_primes():
    ctx = working_context(("x", "y", "z"))
    x, y, z = ctx.gens()
    items = [(gb(P, ctx), d) for P, d in (([x], 2), ([y], 2), ([x, y], 1), ([x, z], 1),
                                          ([y], 2), ([x - 1, y, z], 0), ([y, z], 1))]
    assert keep_minimal_primes(items, ctx) == keep_minimal(items, ctx)


def test_verification_still_rejects_duplicates_and_containments():
    ctx = working_context(("x", "y"))
    x, y = ctx.gens()
    X, XY = gb([x], ctx), gb([x, y], ctx)
    with pytest.raises(VerificationError, match="redundant"):
        verify_minimal_primes([x * y], [X, gb([y], ctx), X], ctx)
    with pytest.raises(VerificationError, match="redundant"):
        verify_minimal_primes([x * y], [X, gb([y], ctx), XY], ctx)


@needs_singular
def test_points_of_a_curve_times_a_fixed_fibre_are_kept():
    """``c1 = v`` against ``(2 v - 1)(c2 - v) = 0``: the curve's two points over ``v = 1/2``
    times the whole circle of ``c2`` is a component of dimension 1 (a sum of a curve and
    a component with ``v`` fixed is not finite when that component is not); Singular's."""
    ctx = working_context(("c1", "s1", "c2", "s2", "v"))
    c1, s1, c2, s2, v = ctx.gens()
    polys = [c1 - v, (2 * v - 1) * (c2 - v)]
    dec = minimal_primes(polys, CIRCLES[:2])
    assert dec.strategy == "blocks"
    ref = singular_primes(polys + [c1**2 + s1**2 - 1, c2**2 + s2**2 - 1], ctx.names())
    assert sorted(c.dimension for c in dec) == [1, 1, 1]
    assert_match([c.prime for c in dec], ref, ctx.names())
