"""Trig factors of a polynomial on two circles, as generator lists of circle ideals.

The decomposition engine works with polynomials in the ``(c, s)`` generators of its
circles and knows nothing of trig; when it splits a fiber product by a resultant ``r``
(:mod:`trigfactor.decompose.blocks`) it needs the *trig* factorization of ``r``, whose
half-angle factors are not polynomials in ``(c, s)``.  :func:`circle_factor_ideals`
turns each factor into generators of ``(c, s)`` polynomials with the same zeros on the
circles; the dispatcher hands it to the strategy.
"""

from trigfactor.core.multiple_angle import coarsen
from trigfactor.core.ring import TrigRing
from trigfactor.factoring.factorization import factor

__all__ = ["circle_factor_ideals"]


def _fresh(base, taken):
    name = base
    while name in taken:
        name = "_" + name
    return name


def _to_context(p, ctx):
    return p if p.context() is ctx else p.project_to_context(ctx)


def circle_factor_ideals(r, ctx, two_pairs, names):
    """Generator lists ``F`` (in ``ctx``) with ``V(r) = U V(F)`` on the circles, from the
    trig factorization of ``r`` in the two angles of ``two_pairs``.

    A full-angle factor ``f`` gives ``[f]``; a half-angle factor gives
    ``[f cos w, f sin w]`` (both full-angle, with the zeros of ``f``), ``w`` the
    half-angle that makes them so.

    Parameters
    ----------
    r : flint.fmpq_mpoly
        A polynomial of ``ctx`` in the generators of the two circles.
    ctx : flint.fmpq_mpoly_ctx
    two_pairs : sequence of (int, int)
        The generator positions ``(c, s)`` of the two circles in ``ctx``.
    names : sequence of str
        ``ctx``'s generator names.

    Returns
    -------
    list of list of flint.fmpq_mpoly

    Examples
    --------
    >>> import flint
    >>> ctx = flint.fmpq_mpoly_ctx.get(("c1", "s1", "c2", "s2"), "degrevlex")
    >>> c1, s1, c2, s2 = ctx.gens()
    >>> for F in circle_factor_ideals(c1 - c2, ctx, [(0, 1), (2, 3)], ctx.names()):
    ...     print(F)                # cos(a) = cos(b): sin((a - b)/2) = 0 or sin((a + b)/2) = 0
    [1/2*s1 - 1/2*s2, -1/2*c1 + 1/2*c2]
    [1/2*s1*c2 + 1/2*c1*s2, -1/2*c1*c2 + 1/2*s1*s2 + 1/2]
    """
    taken = set(names)
    angles = [_fresh(f"_u{j}", taken) for j in range(2)]
    ring = TrigRing(angles, cs_names={a: (names[c], names[s])
                                      for a, (c, s) in zip(angles, two_pairs)})
    out = []
    for f, _ in factor(ring.from_flint(_to_context(r, ring.ctx))).factors:
        if f.is_constant:
            continue
        if f.ring is ring:
            polys = [f]
        else:
            (m, _), *_ = f.fourier()
            w = " + ".join(f"{k % 2}*{x}/2" for k, x in zip(m, f.ring.angles))
            polys = [coarsen(f * f.ring.parse(f"{fn}({w})"), ring) for fn in ("cos", "sin")]
        out.append([_to_context(p.poly, ctx) for p in polys])
    return out
