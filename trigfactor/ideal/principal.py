"""The "factor" strategy of :meth:`TrigIdeal.minimal_primes`: the minimal primes of a
principal ideal read off the factorization of its generator (no decomposition engine).
"""

from __future__ import annotations

from trigfactor.errors import timeout_step
from trigfactor.factoring.factorization import factor
from trigfactor.groebner.contexts import check_deadline

__all__ = ["principal_primes"]


@timeout_step("factor strategy")
def principal_primes(ideal, deadline=None, progress=None):
    """Minimal primes of ``<p> + circles`` read off the factorization of ``p``, or None.

    ``A = Q[c, s, variables]/circles`` is a regular complete intersection, and
    away from ``c_k = -1`` it is the localisation ``Q[t, variables][1/(1+t^2)]``
    of the half-tangent chart.  So the minimal primes of ``p A`` are the
    closures of the ``V(F)`` for the irreducible factors ``F`` of the
    numerator, and ``<c_k + 1, s_k>`` for a factor ``cos(u_k/2)``.  When the
    factor ``F~ = F(t) prod cos(u_k/2)^e_k`` is full-angle (every ``e_k``
    even), ``F~ A`` is that prime itself: it is unmixed (a hypersurface of a
    Cohen-Macaulay ring), reduced (``F`` is square-free), and has no component
    inside ``{u_k = pi}`` (``F~`` does not vanish identically there: the top
    coefficient of ``F`` in ``t_k`` is not zero).  Half-angle factors (odd
    ``e_k``) are left to the decomposition engine: the method returns None.
    """
    if len(ideal.generators) != 1 or any(d != 1 for d in ideal.ring.denominators):
        return None
    (p,) = ideal.generators
    if p.is_constant:
        return []
    if progress is not None:
        progress(f"  factoring the generator ({len(p.fourier())} terms)")
    check_deadline(deadline, "factoring")
    fz = factor(p)      # one FLINT call: the deadline is checked before and after it
    check_deadline(deadline, "factoring")
    ring = ideal.ring
    half = ring.half_angle_ring()
    primes = []
    for f, _ in fz.factors:
        if f.ring is ring:
            primes.append(type(ideal)(ring, [f], _prime=True))
            continue
        # a cos(u_k/2) factor: the point u_k = pi of the circle
        if f.ring is half and len(f.fourier()) == 1:
            (m, which), = f.fourier().items()
            if which == "cos" and sum(abs(x) for x in m) == 1:
                k = [abs(x) for x in m].index(1)
                a = ring.angles[k]
                primes.append(type(ideal)(ring, [ring.cos(a) + 1, ring.sin(a)], _prime=True))
                continue
        return None
    for P in primes:
        # the Gröbner bases the sort key reads, each under the deadline
        P._basis(deadline=deadline)
    primes.sort(key=lambda P: (-P.dimension(), [str(g) for g in P._basis()]))
    return primes

