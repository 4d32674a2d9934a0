"""The engine's value memos: used, emptied by clear_memos, and never part of an answer."""

from trigfactor.groebner import clear_memos
from trigfactor.groebner.ideal_ops import gb, working_context
from trigfactor.groebner.membership import reduces_to_zero
from trigfactor.groebner.memos import memo_sizes


def _chain_block():
    """One block of the paper's Eq. (1) (a1, a2, L1 = 45, 75, 25) with its circles."""
    ctx = working_context(["L", "c", "s", "d", "t"])
    L, c, s, d, t = ctx.gens()
    return ctx, [2 * a * (a * (c * d - s * t) + L * (c + d) + a) + L**2 - 625 for a in (45, 75)] + [
        c**2 + s**2 - 1, d**2 + t**2 - 1]


def test_memos_fill_and_empty_and_answers_do_not_depend_on_them():
    ctx, polys = _chain_block()
    clear_memos()
    first = [str(g) for g in gb(polys, ctx)]
    assert sum(memo_sizes().values()) > 0            # the run remembered something
    again = [str(g) for g in gb(polys, ctx)]          # the same objects: memo hits
    clear_memos()
    assert set(memo_sizes().values()) == {0}
    cold = [str(g) for g in gb([p * 1 for p in polys], ctx)]   # new objects, empty memos
    assert first == again == cold
    # the hand-derived consequence of the block: a1 a2 (cos(x+y) + 1) = (L^2 - L1^2) / 2
    L, c, s, d, t = ctx.gens()
    G = gb(polys, ctx)
    assert reduces_to_zero(2 * 45 * 75 * (c * d - s * t + 1) - (L**2 - 625), G, ctx)
    assert not reduces_to_zero(c * d - s * t + 1, G, ctx)
