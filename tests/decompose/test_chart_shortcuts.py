"""The shortcuts of the half-tangent search on one chain block of the paper's Eq. (1).

Two proofs replace computations (issue 16): a chart lift whose reduced basis has
codimension-many elements is a complete intersection, unmixed, so a ``1 + c_k`` cutting
it in smaller dimension needs no saturation; and a GTZ leaf whose ideal holds a power of
an inequation is empty on the chart.  References: Singular's ``minAssGTZ`` of the block,
and the line components and the empty leaf derived by hand.
"""

import pytest
from ideal_helpers import assert_match, needs_singular, singular_primes

from trigfactor.decompose.charts import Chart
from trigfactor.decompose.dispatch import minimal_primes
from trigfactor.decompose.split import SplitEngine
from trigfactor.groebner.ideal_ops import gb, working_context

NAMES = ("L", "c0", "s0", "c1", "s1")


def _block(a1=45, a2=75, L1=25):
    """The two equations of one chain of Eq. (1) (angles 0 and 1, shared length L)."""
    ctx = working_context(NAMES)
    L, c0, s0, c1, s1 = ctx.gens()
    eqs = [2 * a * (a * (c0 * c1 - s0 * s1) + L * (c0 + c1) + a) + L ** 2 - L1 ** 2
           for a in (a1, a2)]
    return ctx, eqs


@needs_singular
@pytest.mark.parametrize("params", [(45, 75, 25), (40, 70, 20)])
def test_chain_block_primes_equal_singular(params):
    """The block's minimal primes (both shortcuts run on it) are Singular's."""
    ctx, eqs = _block(*params)
    L, c0, s0, c1, s1 = ctx.gens()
    ours = [c.prime for c in minimal_primes(eqs, [("c0", "s0"), ("c1", "s1")],
                                            strategy="halftangent")]
    circles = [c0 ** 2 + s0 ** 2 - 1, c1 ** 2 + s1 ** 2 - 1]
    assert_match(ours, singular_primes(eqs + circles, NAMES), NAMES)


@pytest.mark.parametrize("sign", [1, -1])
def test_line_component_lifts_without_saturation(sign):
    """Hand-derived: on the main chart ``t0 t1 = 1`` is ``theta1 = pi - theta0``
    (``c1 = -c0``, ``s1 = s0``); with ``L = 25 sign`` the closure is that line of the
    torus.  Its reduced basis modulo the relation has two elements in three variables
    (a complete intersection), and ``1 + c0``, ``1 - c0`` cut it in points: the lift
    reports the complete-intersection argument and gives the hand basis."""
    ctx, _ = _block()
    L, c0, s0, c1, s1 = ctx.gens()
    chart = Chart(ctx, [(1, 2), (3, 4)])
    tL, t0, t1 = chart.tctx.gens()
    basis, ci = chart.lift(gb([tL - 25 * sign, t0 * t1 - 1], chart.tctx), 1)
    assert ci
    assert basis == gb([L - 25 * sign, c1 + c0, s1 - s0, c0 ** 2 + s0 ** 2 - 1], ctx)


def test_leaf_inside_an_inequation_is_empty():
    """Hand-derived: ``t0^2 + t1^2 + 2 = (t0 + t1)^2 - 2 (t0 t1 - 1)``, so on ``V`` the
    point has ``t0 = -t1`` and ``t1^2 = -1``: inside ``1 + t1^2 = 0``, off the chart.  A
    point of ``V`` with ``1 + t1^2 != 0`` would be a prime; there is none."""
    ctx = working_context(("L", "t0", "t1"))
    L, t0, t1 = ctx.gens()
    eng = SplitEngine(ctx, [1 + t0 ** 2, 1 + t1 ** 2], min_dim=1)
    assert eng.run([t0 * t1 - 1, t0 ** 2 + t1 ** 2 + 2, t1 ** 3 + t0 + 2 * t1]) == []
    # the same ideal without the inequations is the line pair t0 = -t1 = +-i over L
    # (irreducible over Q): one prime of dimension 1
    assert [d for _, d in SplitEngine(ctx, [], min_dim=1).run(
        [t0 * t1 - 1, t0 ** 2 + t1 ** 2 + 2, t1 ** 3 + t0 + 2 * t1])] == [1]
