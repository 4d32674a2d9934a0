"""Tests of the ``"blocks"`` strategy (:mod:`trigfactor.decompose.blocks`).

Every result is compared with the direct strategy (``"halftangent"``) and, where Singular
is installed, with its ``minAssGTZ`` (run through :mod:`trigfactor.backends.singular`):
the components must match one to one as ideals, each containment checked both ways.
"""

import re
import time

import pytest

from ideal_helpers import assert_match, from_text, text
from trigfactor import TimeoutExceeded, TrigRing
from trigfactor.backends import singular
from trigfactor.decompose.dispatch import minimal_primes
from trigfactor.factoring.circles import circle_factor_ideals
from trigfactor.decompose.block_plan import angle_blocks, plan_blocks
from trigfactor.decompose.blocks import blocks_minimal_primes
from trigfactor.groebner.ideal_ops import to_context, working_context


# --------------------------------------------------------------------------- helpers

def eq1(a1, a2, L1):
    """The paper's Eq. (1) as ``(ring, trig polys)``: two 4R chains sharing ``L``."""
    R = TrigRing(["phi_a", "phi_b", "psi_a", "psi_b"], ["L"])
    eqs = [R(f"{a}*cos({x} + {y}) + L*(cos({x}) + cos({y})) + (L**2 - {L1 ** 2})/(2*{a}) + {a}")
           for a in (a1, a2) for x, y in [("phi_a", "phi_b"), ("psi_a", "psi_b")]]
    return R, eqs


def flint_input(R, polys):
    I = R.ideal(polys)
    return I.flint_generators(), I.circles(), R.ctx


def compare_all(R, polys, with_singular=True):
    """Blocks against direct and (optionally) Singular; returns the blocks result."""
    gens, circles, ctx = flint_input(R, polys)
    names = ctx.names()
    blocks = minimal_primes(gens, circles, strategy="blocks")
    assert blocks.strategy == "blocks" and blocks.verified
    direct = minimal_primes(gens, circles, strategy="halftangent")
    assert_match([c.prime for c in blocks], [c.prime for c in direct], names)
    assert sorted(blocks.dimensions()) == sorted(direct.dimensions())
    if with_singular and singular.available():
        # Singular's own speed depends on the variable order: the ordinary variables
        # first, then c before s (the order of benchmarks/decompose.py)
        pairs = [n for cs in circles for n in cs]
        order = [n for n in names if n not in pairs] + pairs
        ref = singular.minimal_primes([text(p) for p in gens], order, "GTZ", timeout=120)
        assert_match([c.prime for c in blocks], [from_text(P, names) for P in ref], names)
    return blocks


# --------------------------------------------------------------------------- planning

def test_angle_blocks_groups_by_shared_angles():
    assert angle_blocks([{"x", "y"}, {"z"}, {"y"}, set()]) == [[0, 2], [1], [3]]
    assert angle_blocks([]) == []


def test_plan_of_eq1_two_chains_sharing_L():
    R, eqs = eq1(45, 75, 25)
    I = R.ideal(eqs)
    w = working_context(R.ctx.names())
    gens = [to_context(p, w) for p in I.flint_generators()]
    pairs = [(w.names().index(c), w.names().index(s)) for c, s in I.circles()]
    plan = plan_blocks(w, pairs, gens)
    assert len(plan.equations) == 4                  # the circles are left out
    assert [b.equations for b in plan.blocks] == [(0, 2), (1, 3)]
    assert [b.names for b in plan.blocks] == [
        ("s_phi_a", "c_phi_a", "s_phi_b", "c_phi_b", "L"),
        ("s_psi_a", "c_psi_a", "s_psi_b", "c_psi_b", "L")]
    # one group of angles: the strategy does not apply
    assert plan_blocks(w, pairs, gens[:1] + [to_context(R("cos(phi_a) - cos(psi_a)").poly, w)]) is None


def test_auto_takes_blocks_and_one_block_is_direct():
    R, eqs = eq1(45, 75, 25)
    primes = R.ideal(eqs).minimal_primes()
    assert primes.strategy == "blocks" and primes.stats["blocks"] == 2
    assert primes.stats["same_blocks"] == 1          # the two chains are decomposed once
    S = TrigRing(["x", "y"])
    one = S.ideal(["cos(x) - cos(y)", "sin(x)*sin(y)"]).minimal_primes(strategy="blocks")
    assert one.strategy == "halftangent"


# --------------------------------------------------------------------------- against direct and Singular

@pytest.mark.parametrize("a1, a2, L1", [(45, 75, 25), (40, 70, 20)])
def test_eq1_blocks_equal_direct_and_singular(a1, a2, L1):
    R, eqs = eq1(a1, a2, L1)
    dec = compare_all(R, eqs)
    assert sorted(dec.dimensions()) == [1, 1, 1, 1, 2, 2]


def test_sums_in_disjoint_angles_are_not_prime():
    """cos(2x) = 0 and cos(2y) = 0: each angle has two primes over Q (s = +-c, 2c**2 = 1),
    and each of the four sums splits again (c_x = +-c_y), as x**2 - 2 and y**2 - 2 do."""
    R = TrigRing(["x", "y"])
    dec = compare_all(R, ["cos(2*x)", "cos(2*y)"])
    assert dec.dimensions() == [0] * 8
    assert dec.stats["sums"] == 4


def test_shared_variable_fixed_by_an_equation_in_it_alone():
    """``4 L**2 - 1`` joins both blocks; s_x = +-s_y splits every sum."""
    R = TrigRing(["x", "y"], ["L"])
    dec = compare_all(R, ["cos(x) - L", "cos(y) - L", "4*L**2 - 1"])
    assert dec.dimensions() == [0, 0, 0, 0]


def test_three_blocks_fiber_products_over_L():
    R = TrigRing(["x", "y", "z"], ["L"])
    dec = compare_all(R, ["cos(x) - L", "cos(y) - L", "cos(z) - L"])
    assert dec.dimensions() == [1, 1, 1, 1]
    assert dec.stats["blocks"] == 3 and dec.stats["same_blocks"] == 2


def test_blocks_with_private_variables_and_a_free_angle():
    """``M`` joins both blocks through ``M**2 - 2``; the angle ``u`` is in no generator.

    One component of dimension 2 (``L`` and ``u``): over ``Q(L, M)`` the two square roots
    ``sin x = sqrt(1 - 2 L**2)`` and ``cos y = sqrt(1 - L**2)`` generate a field.  The
    free angle goes with the last block, and the chart certificates of the last sums
    keep its verification fast (``certify_prime`` alone took 15 s here).
    """
    R = TrigRing(["x", "y", "u"], ["L", "M"])
    t0 = time.monotonic()
    dec = compare_all(R, ["cos(x) - L*M", "M**2 - 2", "sin(y) - L"])
    assert dec.dimensions() == [2]
    assert time.monotonic() - t0 < 10


def test_unit_ideal_has_no_component():
    R = TrigRing(["x", "y"], ["L"])
    dec = minimal_primes(*flint_input(R, ["cos(x) - L", "cos(y) + L", "L**2 + 1", "L - 1"])[:2],
                         strategy="blocks")
    assert list(dec) == [] and dec.verified


# --------------------------------------------------------------------------- fiber split


def test_fiber_split_by_resultant_gives_the_same_primes():
    """With no direct budget every fiber product is split by ``Res_L`` of the projections.

    ``cos y = cos 2x``: two components, ``y = ±2x``, neither prime sum nor graph of an
    isometry (the paths tried before the split)."""
    R = TrigRing(["x", "y"], ["L"])
    gens, circles, ctx = flint_input(R, ["cos(x) - L", "cos(y) - 2*L**2 + 1"])
    w = working_context(ctx.names())
    G = [to_context(p, w) for p in gens]
    pairs = [(w.names().index(c), w.names().index(s)) for c, s in circles]
    stats = {}
    found = blocks_minimal_primes(w, pairs, G, stats=stats, fiber_budget=0,
                                  decompose=minimal_primes, circle_factors=circle_factor_ideals)
    assert stats["fiber_splits"] == 1
    direct = minimal_primes(gens, circles, strategy="halftangent")
    assert len(direct) == 2
    assert_match([c["basis"] for c in found], [c.prime for c in direct], ctx.names())


# --------------------------------------------------------------------------- timeouts


def test_timeout_raises():
    R, eqs = eq1(45, 75, 25)
    with pytest.raises(TimeoutExceeded):
        R.ideal(eqs).minimal_primes(strategy="blocks", timeout=0.05)
    gens, circles, _ = flint_input(R, eqs)
    with pytest.raises(TimeoutExceeded):
        minimal_primes(gens, circles, strategy="blocks", deadline=time.monotonic() - 1)


def test_progress_messages():
    R, eqs = eq1(45, 75, 25)
    said = []
    R.ideal(eqs).minimal_primes(progress=said.append)
    assert said[:2] == ["  equations [1, 3]: 3 components", "  equations [2, 4]: 3 components"]
    assert said[-1] == "  combined with group 2: 6 components"
    sums = said[2:-1]
    assert sums and all(re.fullmatch(r"    sum \d+/\d+ \(dimension [12]\): \d+ components? in "
                                     r"\d+\.\d s(, fiber product split by a resultant)?", m)
                        for m in sums), sums


@pytest.mark.parametrize("a1, a2, L1", [(45, 75, 25), (40, 70, 20)])
def test_chart_search_with_and_without_resultants_agree(a1, a2, L1):
    """The chart ring of a 4R chain has three variables: ``"auto"`` takes no resultants
    there (:data:`~trigfactor.decompose.split.RESULTANT_MIN_VARS`); forcing them on gives
    the same primes by another path (resultant splits)."""
    from trigfactor.decompose.charts import charts
    from trigfactor.decompose.split import RESULTANT_MIN_VARS, SplitEngine
    ctx = working_context(["c0", "s0", "c1", "s1", "L"])
    c0, s0, c1, s1, L = ctx.gens()
    eqs = [2*a*(a*(c0*c1 - s0*s1) + L*(c0 + c1) + a) + L**2 - L1**2 for a in (a1, a2)]
    chart = charts(ctx, [(0, 1), (2, 3)])[0]
    T = [chart.forward(p) for p in eqs]
    assert chart.tctx.nvars() < RESULTANT_MIN_VARS
    runs = {}
    for flag in ("auto", True, False):
        eng = SplitEngine(chart.tctx, chart.inequations(), min_dim=1, resultants=flag)
        runs[flag] = (sorted(str(P) for P, _ in eng.run(T)), eng.stats["resultant_splits"])
    assert runs["auto"] == runs[False] and runs["auto"][1] == 0
    assert runs[True][0] == runs["auto"][0] and runs[True][1] > 0
    assert len(runs["auto"][0]) == 3          # L = 25, L = -25 and the curve


def test_sum_over_fixed_values_of_the_shared_variable():
    """Block 1 fixes ``L`` (``L = ±1`` with ``sin x = 0``), block 2 is a curve over ``L``:
    its sums come from the curve's points over ``L = ±1`` (``fixed_value_sums``), and the
    whole equals the direct search and Singular's."""
    R = TrigRing(["x", "y", "z"], ["L"])
    polys = ["cos(x)*L - 1", "sin(x)", "cos(y)**2 + cos(y) - L + sin(z)*cos(y)", "cos(z) - L/2"]
    dec = compare_all(R, polys)
    assert dec.stats.get("fixed_value_sums", 0) >= 1


@pytest.mark.parametrize("order", [("_s0", "_c0", "_s1", "_c1", "L"),
                                   ("_c0", "L", "_s0", "_c1", "_s1")])
def test_block_decomposed_with_its_variables_first_is_the_direct_answer(order):
    """A block is decomposed with its ordinary variables first and its primes brought back
    (``_decompose_block``): the dispatcher's own answer in the block's order, bases and
    order of the list alike (Eq. (1)'s 4R chain and the triangular 8-link's chain)."""
    from trigfactor.decompose.blocks import _decompose_block
    ctx = working_context(order)
    g = dict(zip(order, ctx.gens()))
    L, c0, s0, c1, s1 = (g[n] for n in ("L", "_c0", "_s0", "_c1", "_s1"))
    pairs = [("_c0", "_s0"), ("_c1", "_s1")]
    chains = [[2*a*(a*(c0*c1 - s0*s1) + L*(c0 + c1) + a) + L**2 - 625 for a in (45, 75)],
              [-4050*s0*s1 + 4050*c0*c1 + 90*c0*L + 90*c1*L + L**2 + 3425,
               -11250*s0*s1 + 11250*c0*c1 + 120*s0*L + 90*c0*L - 120*s1*L + 90*c1*L + L**2
               + 10625]]
    for polys in chains:
        direct = minimal_primes(polys, pairs, verify=False)
        got = _decompose_block(polys, pairs, ctx, None, {}, minimal_primes)
        assert got == [(c.prime, c.dimension) for c in direct]
