"""The curve of a fibre product over ``v`` cut out by extra polynomials, from the blocks'
fibres (:func:`trigfactor.decompose.curves.fiber_product_curve`).

References: hand-derived decompositions.  Over ``K = Q(v)``, ``x^2 = v`` and ``y^4 = v``
give ``K(sqrt v)[y]/(y^4 - v)``, which splits as ``(y^2 - sqrt v)(y^2 + sqrt v)``: the fibre
product is the two curves ``x = y^2`` and ``x = -y^2`` (each ``y^4 = v``), 4 points over
``v`` each.
"""

from trigfactor.decompose.curves import fiber_product_curve
from trigfactor.groebner.ideal_ops import gb, working_context


def _blocks():
    bx, by = working_context(["x", "v"]), working_context(["y", "v"])
    (x1, v1), (y2, v2) = bx.gens(), by.gens()
    return [(gb([x1**2 - v1], bx), ("x", "v")), (gb([y2**4 - v2], by), ("y", "v"))]


def test_the_curve_on_which_the_extra_polynomial_vanishes():
    ctx = working_context(["x", "y", "v"])
    x, y, v = ctx.gens()
    G = gb([x**2 - v, y**4 - v], ctx)
    for sign in (1, -1):
        C = fiber_product_curve(G, _blocks(), [x - sign * y**2], ctx, "v", 4, 8)
        assert C == gb([x - sign * y**2, y**4 - v], ctx)


def test_no_candidate_when_the_fibres_are_not_of_the_size_asked():
    ctx = working_context(["x", "y", "v"])
    x, y, v = ctx.gens()
    G = gb([x**2 - v, y**4 - v], ctx)
    # x^2 - y^4 lies in G: its fibres are both curves' 8 points, not the 4 asked for
    assert fiber_product_curve(G, _blocks(), [x**2 - y**4], ctx, "v", 4, 8) is None
    # asked for 8 points: the candidate is the whole fibre product, which is G itself
    assert fiber_product_curve(G, _blocks(), [x**2 - y**4], ctx, "v", 8, 8) == G
