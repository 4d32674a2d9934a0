"""The graph certificates proved by substitution (``verify._substituted_graph``) instead of
division (``graphs.check_graph``).

References: hand-derived ideals (equal or not to ``<base> + <maps>``, written out below)
and ``check_graph``'s verdict by division, which must agree whenever the substitution
proof claims equality.
"""

import pytest

from trigfactor.decompose.graphs import check_graph, graph_components
from trigfactor.decompose.verify import _graph_proved, _substituted_graph
from trigfactor.groebner.ideal_ops import gb, working_context

NAMES = ("x1", "x2", "y1", "y2")


def _rings():
    ctx, bctx = working_context(NAMES), working_context(NAMES[:2])
    return ctx, bctx, ctx.gens(), bctx.gens()


def test_a_symmetric_base_renamed_by_a_swap():
    # base x1 = -x2, x2^2 = 2 (prime over Q), maps y1 = x2, y2 = x1: the ideal is
    # <y1 + y2, y2^2 - 2> with the maps, written in the y's by the order-preserving
    # renaming x1 -> y1, x2 -> y2 (sigma = the swap, a symmetry of the base)
    ctx, bctx, (x1, x2, y1, y2), (b1, b2) = _rings()
    base = gb([b1 + b2, b2**2 - 2], bctx)
    maps = [y1 - x2, y2 - x1]
    P = [y1 - x2, y2 - x1, y1 + y2, y2**2 - 2]
    assert _substituted_graph(P, base, NAMES[:2], maps, ctx, {})
    assert check_graph(P, base, NAMES[:2], maps, ctx)
    assert _graph_proved(P, {"base": base, "names": NAMES[:2], "maps": maps}, ctx)


def test_a_base_without_the_symmetry_is_not_renamed():
    # base x1 = 1, x2^2 = 2 with the swap: the true ideal has y2 = 1, y1^2 = 2, not the
    # renamed y1 = 1, y2^2 = 2 below (sigma(base) = <x2 - 1, x1^2 - 2> is not in <base>)
    ctx, bctx, (x1, x2, y1, y2), (b1, b2) = _rings()
    base = gb([b1 - 1, b2**2 - 2], bctx)
    maps = [y1 - x2, y2 - x1]
    wrong = [y1 - x2, y2 - x1, y1 - 1, y2**2 - 2]
    assert not _substituted_graph(wrong, base, NAMES[:2], maps, ctx, {})
    assert not _graph_proved(wrong, {"base": base, "names": NAMES[:2], "maps": maps}, ctx)
    right = [y1 - x2, y2 - x1, y2 - 1, y1**2 - 2]
    assert _graph_proved(right, {"base": base, "names": NAMES[:2], "maps": maps}, ctx)


@pytest.mark.parametrize("drop", range(4))
def test_a_missing_generator_is_no_proof(drop):
    ctx, bctx, (x1, x2, y1, y2), (b1, b2) = _rings()
    base = gb([b1 + b2, b2**2 - 2], bctx)
    maps = [y1 - x2, y2 - x1]
    P = [y1 - x2, y2 - x1, y1 + y2, y2**2 - 2]
    del P[drop]
    assert not _substituted_graph(P, base, NAMES[:2], maps, ctx, {})
    assert not _graph_proved(P, {"base": base, "names": NAMES[:2], "maps": maps}, ctx)


def test_the_graphs_the_search_finds_are_proved_by_substitution():
    # two curves cos = v over the v-line: their fiber product is the graphs s2 = s1 and
    # s2 = -s1 (with c2 = c1), as the search builds them; division agrees
    ctx = working_context(("c1", "s1", "c2", "s2", "v"))

    def curve(names):
        k = working_context(names)
        c, s, v = k.gens()
        return gb([c - v, c**2 + s**2 - 1], k)
    P, Q = curve(("c1", "s1", "v")), curve(("c2", "s2", "v"))
    found, complete = graph_components(ctx, P, Q, ("c1", "s1", "v"), ("c2", "s2", "v"),
                                       [(0, 1)], [(2, 3)], "v")
    assert complete and len(found) == 2
    for G, maps in found:
        assert _substituted_graph(G, P, ("c1", "s1", "v"), maps, ctx, {})
        assert check_graph(G, P, ("c1", "s1", "v"), maps, ctx)


def test_a_base_that_is_not_prime_fails_either_way():
    # x1 = 3/5 on the circle: x2^2 = 16/25, two points, no prime
    ctx, bctx, (x1, x2, y1, y2), (b1, b2) = _rings()
    base = gb([b1**2 + b2**2 - 1, 5 * b1 - 3], bctx)
    maps = [y1 - x1, y2 + x2]
    P = [y1 - x1, y2 + x2, 5 * y1 - 3, 25 * y2**2 - 16]
    assert _substituted_graph(P, base, NAMES[:2], maps, ctx, {})
    assert not _graph_proved(P, {"base": base, "names": NAMES[:2], "maps": maps}, ctx)


def test_maps_linked_through_a_chain_of_binomials():
    # x^2 = 2 with two copies y1 = x, y2 = -x: the graph written in the last copy y2 is
    # <x + y2, y1 + y2, y2^2 - 2>; the map y1 - x is y1 + y2 less x + y2, no generator
    ctx = working_context(("x", "y1", "y2"))
    x, y1, y2 = ctx.gens()
    bctx = working_context(("x",))
    base = gb([bctx.gens()[0]**2 - 2], bctx)
    maps = [y1 - x, y2 + x]
    P = [x + y2, y1 + y2, y2**2 - 2]
    assert _substituted_graph(P, base, ("x",), maps, ctx, {})
    assert check_graph(P, base, ("x",), maps, ctx)
    # with y2 = +x in the basis the maps are not in it (y1 = -x there): no proof
    wrong = [x - y2, y1 + y2, y2**2 - 2]
    assert not _substituted_graph(wrong, base, ("x",), maps, ctx, {})
    assert not check_graph(wrong, base, ("x",), maps, ctx)
