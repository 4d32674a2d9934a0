"""Certified real solving of zero-dimensional trig ideals.

Method: split the ideal into its minimal primes; put each prime in shape
position with a linear form ``z = sum lam_i x_i`` (lex basis
``{x_i - g_i(z), q(z)}``, ``q`` irreducible); isolate the real roots of ``q``
with FLINT's certified complex root finder (real roots come with an exactly
zero imaginary part); evaluate the ``g_i`` in ball arithmetic (``arb``) until
every coordinate is known to the requested number of digits.  A sign that
the balls cannot decide is decided exactly: ``h(g(z))`` vanishes at one root
of the irreducible ``q`` exactly when ``q`` divides it.  Floats appear only in
the returned values.
"""

from __future__ import annotations

import math
import random

import flint

from .cs_form import coefficient_of
from .errors import IdealError, VerificationError

__all__ = ["real_solutions", "RealPoint"]


class RealPoint(dict):
    """``{name: float}`` of one real solution; ``.balls`` holds the certified ``arb`` enclosures."""

    def __init__(self, values, balls):
        super().__init__(values)
        self.balls = balls


def _shape_position(ring, basis, rng):
    """``(q, [g_i])`` with ``x_i = g_i(z)`` on ``V(prime)`` and ``q`` the minimal polynomial of ``z``."""
    from .groebner import MonomialOrder, groebner
    names = list(ring.generator_names)
    zname = "_z_shape"
    ectx = flint.fmpq_mpoly_ctx.get(tuple(names) + (zname,), "lex")
    embed = [ectx.gens()[i] for i in range(len(names))]
    z = ectx.gens()[-1]
    polys = [p.compose(*embed, ctx=ectx) for p in basis]
    order = MonomialOrder.lex(names + [zname])
    for attempt in range(12):
        lam = [rng.randint(-9, 9) or 1 for _ in names] if attempt else [1 + i for i in range(len(names))]
        form = sum((l * g for l, g in zip(lam, embed)), ectx.constant(0))
        gb = groebner(polys + [z - form], order)
        zi = len(names)
        univariate = [g for g in gb if all(int(e) == 0 for e in g.degrees()[:zi])]
        if len(univariate) != 1 or len(gb) != len(names) + 1:
            continue
        q = univariate[0]
        sols = []
        ok = True
        for i in range(len(names)):
            lin = [g for g in gb if int(g.degrees()[i]) == 1 and all(
                int(g.degrees()[j]) == 0 for j in range(len(names)) if j != i)]
            if len(lin) != 1:
                ok = False
                break
            g = lin[0]
            coeff_x = coefficient_of(g, i, 1)
            if not coeff_x.is_constant():
                ok = False
                break
            sols.append(-coefficient_of(g, i, 0) / coeff_x.leading_coefficient())
        if ok:
            return _univariate(q, zi), [_univariate(s, zi) for s in sols]
    raise VerificationError("could not put a zero-dimensional prime in shape position", basis)


def _univariate(p, zi):
    coeffs = {}
    for e, c in p.to_dict().items():
        coeffs[int(e[zi])] = c
    n = max(coeffs) if coeffs else 0
    return flint.fmpq_poly([coeffs.get(k, 0) for k in range(n + 1)])


def _horner(poly, x):
    acc = flint.arb(0)
    for c in reversed(poly.coeffs()):
        acc = acc * x + flint.arb(c)
    return acc


def _real_roots(q):
    den = q.denom()
    qz = flint.fmpz_poly([int(c * den) for c in q.coeffs()])
    return [r.real for r, _ in qz.complex_roots() if r.imag.is_exact() and r.imag == 0]


def real_solutions(ideal, inequalities=(), *, digits=10, strict=True):
    """Real points of a zero-dimensional :class:`~trigfactor.TrigIdeal` (see the module doc).

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> R = TrigRing(["x"], ["L"])
    >>> I = R.ideal(["L**2 - 2", "cos(x) - L/2"])
    >>> sols = I.real_solutions([R("L")], digits=12)
    >>> sorted(round(s["x"], 12) for s in sols)
    [-0.785398163397, 0.785398163397]
    """
    ring = ideal.ring
    if ideal.is_unit():
        return []
    dim = ideal.dimension()
    if dim != 0:
        raise IdealError(f"real_solutions needs a zero-dimensional ideal; this one has dimension {dim}", ideal)
    if not isinstance(digits, int) or digits < 1 or digits > 1000:
        raise IdealError(f"digits must be an integer from 1 to 1000, not {digits!r}", digits)
    rng = random.Random(20230415)
    names = list(ring.generator_names)
    out = []
    for prime in ideal.minimal_primes():
        q, sols = _shape_position(ring, prime._basis(), rng)
        ineq_polys = [_compose_univariate(h._poly, sols, q) for h in inequalities]
        for k, root0 in enumerate(_real_roots(q)):
            point = _refine_point(q, k, sols, ineq_polys, digits, strict, names, ring.nangles)
            if point is None:
                continue
            out.append(_to_point(ring, point))
    out.sort(key=lambda p: tuple(p[n] for n in ring.angles + ring.variables))
    return out


def _compose_univariate(h, sols, q):
    """``h(g(z)) mod q`` as an fmpq_poly (exact)."""
    acc = flint.fmpq_poly([0])
    for e, c in h.to_dict().items():
        term = flint.fmpq_poly([c])
        for i, k in enumerate(e):
            k = int(k)
            if k:
                term = (term * sols[i] ** k) % q
        acc = (acc + term) % q
    return acc


def _refine_point(q, k, sols, ineq_polys, digits, strict, names, ring_angles):
    tol = flint.arb(10) ** (-digits) / 2
    prec = max(64, int(digits * 3.33) + 32)
    while prec < 200000:
        with flint.ctx.workprec(prec):
            roots = _real_roots(q)
            z = roots[k]
            vals = [_horner(s, z) for s in sols]
            if all(v.rad() < tol for v in vals) and _angles_certain(vals, sols, q, ring_angles):
                keep = True
                decided = True
                for h in ineq_polys:
                    if h.is_zero():
                        keep = keep and not strict
                        continue
                    v = _horner(h, z)
                    if v > 0:
                        continue
                    if v < 0:
                        keep = False
                        continue
                    decided = False
                if decided:
                    return {n: v for n, v in zip(names, vals)} if keep else None
        prec *= 2
    raise VerificationError("real root refinement did not converge", q)


def _angles_certain(vals, sols, q, nangles):
    """Balls of ``s`` around zero with ``c < 0`` leave atan2 between -pi and pi.

    Such an ``s`` is either exactly zero (``q`` divides ``g_s``: the angle is
    exactly pi) or needs more precision.
    """
    for k in range(nangles):
        s, c = vals[2 * k], vals[2 * k + 1]
        if s.contains(0) and not (c > 0) and not (sols[2 * k] % q).is_zero():
            return False
    return True


def _to_point(ring, point):
    values, balls = {}, {}
    for a, (c, s), d in zip(ring.angles, ring.cs_pairs, ring.denominators):
        cb, sb = point[c], point[s]
        if sb.contains(0) and cb < 0:
            ang = flint.arb.pi()  # s is exactly zero here (settled by _angles_certain)
        else:
            ang = flint.arb.atan2(sb, cb)
        ang = ang * d
        balls[a] = ang
        v = float(ang.mid())
        v = math.remainder(v, 2 * math.pi)
        if v <= -math.pi:
            v += 2 * math.pi
        values[a] = v
    for v in ring.variables:
        balls[v] = point[v]
        values[v] = float(point[v].mid())
    return RealPoint(values, balls)
