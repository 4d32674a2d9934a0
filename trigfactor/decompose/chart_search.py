"""The half-tangent chart search of one sum, for the ``"blocks"`` strategy.

:func:`chart_primes` is the ``"halftangent"`` strategy of
:func:`trigfactor.decompose.dispatch.minimal_primes` with the dimension bound of the whole
problem and the components known from other sums as filters of the search
(:mod:`trigfactor.decompose.blocks` calls it for the sums it cannot split otherwise).
"""

from trigfactor.decompose.charts import charts
from trigfactor.decompose.split import SplitEngine
from trigfactor.groebner.ideal_ops import check_deadline, dimension_of, gb, is_unit, keep_minimal

__all__ = ["chart_primes", "chart_image"]


def chart_primes(ctx, pairs, gens, e, known, deadline, stats, images=None):
    """Minimal primes of dimension ``>= e`` of ``<gens>`` by half-tangent charts.

    As the ``"halftangent"`` strategy, with the dimension bound ``e`` of the whole
    problem (stronger than the sum's own Krull bound) and the components ``known``
    from other sums as filters.  ``images`` memoises the chart images of the filters
    (:func:`chart_image`) across the sums of one combination step.
    """
    found = []
    for chart in charts(ctx, pairs):
        check_deadline(deadline)
        if chart.tctx.nvars() < e:
            continue
        T = [q for q in (chart.forward(p) for p in gens) if not q.is_zero()]
        if any(q.is_constant() for q in T):
            continue
        if chart.at_pi and T and e > 0 and dimension_of(gb(T, chart.tctx, deadline=deadline),
                                                        chart.tctx) < e:
            # V(T) holds the chart's points: no prime of dimension >= e here.  The search
            # would find that out too, but only after splitting (on the paper's Eq. (1)
            # the seven charts of the largest sum took 70 ms, their bases 10 ms)
            stats["charts_skipped"] = stats.get("charts_skipped", 0) + 1
            continue
        filters = []
        for K in [K for K, *_ in known] + [K for K, *_ in found]:
            img = chart_image(chart, K, images)
            if img is not None:
                filters.append(img)
        eng = SplitEngine(chart.tctx, chart.inequations(), filters, deadline, min_dim=e)
        for Pt, d in eng.run(T) if T else [([], chart.tctx.nvars())]:
            B, _ = chart.lift(Pt, d, deadline)
            if not is_unit(B):
                # the chart data let the verification prove B prime without certify_prime
                found.append((B, d, {"chart": chart, "tbasis": Pt}))
        for k, v in eng.stats.items():
            stats[k] = stats.get(k, 0) + v
    return keep_minimal(found, ctx)


def chart_image(chart, K, images=None):
    """The nonzero chart images of the basis ``K`` (a filter of the search), ``None`` when
    one is a nonzero constant (``K`` does not meet the chart).

    Every sum of a combination step filters by the components found so far, in each of
    the same charts: ``images`` (a dict, keyed by chart and basis identity) memoises the
    images; an entry keeps its basis alive, so the identity cannot be reused.
    """
    key = (chart.circles, chart.at_pi, id(K))
    hit = images.get(key) if images is not None else None
    if hit is not None and hit[0] is K and hit[1] is chart.ctx:
        return hit[2]
    img = [q for q in (chart.forward(p) for p in K) if not q.is_zero()]
    img = img if img and not any(q.is_constant() for q in img) else None
    if images is not None:
        images[key] = (K, chart.ctx, img)
    return img
