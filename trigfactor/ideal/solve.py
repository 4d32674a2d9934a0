"""Certified real solving of zero-dimensional trig ideals.

Method: put the ideal in shape position with a linear form ``z = sum lam_i x_i``
(lex basis ``{x_i - g_i(z), q(z)}``); its minimal primes are then
``{x_i - g_i(z) mod q_j, q_j(z)}`` for the irreducible factors ``q_j`` of ``q``
(an exact factorization over Q stands in for a decomposition).  An ideal that has
no shape position (a non-curvilinear multiple point, or an unlucky form) is split
into its minimal primes first, and each prime put in shape position.  Then
isolate the real roots of each ``q_j``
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
import time
from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

import flint

from trigfactor.factoring.flint_factor import factor as flint_factor
from trigfactor.errors import IdealError, VerificationError, timeout_step
from trigfactor.groebner.contexts import check_deadline
from trigfactor.groebner.fglm import form_matrix, multiplication_maps, standard_monomials
from trigfactor.groebner.bases import MonomialOrder

if TYPE_CHECKING:
    from collections.abc import Callable, Mapping

__all__ = ["real_solutions", "RealPoint", "grevlex_key"]


class RealPoint(dict):
    """``{name: float}`` of one real solution; ``.balls`` holds the certified ``arb`` enclosures."""

    def __init__(self, values: Mapping[str, float], balls: Mapping[str, Any]) -> None:
        super().__init__(values)
        self.balls = balls


def _shape_position(ring, basis, rng, attempts=12, deadline=None, progress=None):
    """``(q, [g_i])``: ``x_i = g_i(z)`` on ``V(ideal)``, ``q`` the minimal polynomial of ``z``.

    ``basis`` is the reduced grevlex basis of a zero-dimensional ideal ``I``.  The
    form ``z`` puts ``I`` in shape position exactly when ``1, z, ..., z**(D-1)`` span
    ``Q[x]/I`` (``D`` its dimension): then ``q`` is the monic relation of degree ``D``
    between the powers of ``z`` and ``g_i`` the coordinates of ``x_i`` in that basis,
    the lex basis ``{x_i - g_i(z), q(z)}`` of ``I + <z - form>`` read off by linear
    algebra on the multiplication maps (exact, over Q), without a lex Gröbner basis.
    For a prime ``q`` is irreducible.  ``attempts`` linear forms are tried (the first
    fixed, the others drawn from ``rng``).
    """
    names = tuple(ring.generator_names)
    n = len(names)
    order = MonomialOrder.grevlex(list(names))
    key = grevlex_key      # the order's own sort key, without its general realisation
    std = standard_monomials([max(g.monoms(), key=key) for g in basis], n)
    dim = len(std)
    one = std.index((0,) * n)
    columns = _reduced_multiplication_maps(basis, key, std)
    if columns is None:
        columns = multiplication_maps(basis, order, ring.ctx, std)
    # x_i in the standard basis: the normal form of x_i * 1
    coords = [[columns[i][one].get(r, 0) for r in range(dim)] for i in range(n)]
    for attempt in range(attempts):
        check_deadline(deadline, "shape position")
        if progress is not None and dim > 50:
            progress(f"shape position of {dim} points (linear form {attempt + 1})")
        lam = [rng.randint(-9, 9) or 1 for _ in names] if attempt else [1 + i for i in range(n)]
        mz = form_matrix(columns, dict(enumerate(lam)), dim)
        powers = [flint.fmpq_mat(dim, 1, [int(r == one) for r in range(dim)])]
        for _ in range(dim):
            check_deadline(deadline, "shape position")
            powers.append(mz * powers[-1])
        krylov = flint.fmpq_mat([p.entries() for p in powers[:dim]]).transpose()
        if krylov.rank() < dim:
            continue                  # z takes one value at two points: another form
        rhs = flint.fmpq_mat([powers[dim].entries()] + coords).transpose()
        sol = krylov.solve(rhs)
        q = flint.fmpq_poly([-sol[k, 0] for k in range(dim)] + [1])
        sols = [flint.fmpq_poly([sol[k, i + 1] for k in range(dim)]) for i in range(n)]
        return q, sols
    raise VerificationError("could not put a zero-dimensional prime in shape position", basis)


def grevlex_key(e):
    """Sort key of the exponent tuple ``e`` in grevlex with the variables in tuple order.

    The same order as ``MonomialOrder.grevlex(names).sort_key(names)`` (total degree,
    then the smaller exponent of the last variable that differs is the larger monomial),
    computed directly: the order's key goes through its general realisation (variable
    permutation, blocks, checks of unlisted generators), a third of the time of solving
    the small systems of a linkage's slices and transitions, where every generator is
    listed in ring order.

    >>> names = ("x", "y", "z")
    >>> general = MonomialOrder.grevlex(list(names)).sort_key(names)
    >>> import itertools
    >>> es = list(itertools.product(range(3), repeat=3))
    >>> sorted(es, key=grevlex_key) == sorted(es, key=general)
    True
    """
    # exponents from flint come as fmpz: one conversion to int, then int arithmetic
    t = [-int(x) for x in reversed(e)]
    return (-sum(t), tuple(t))


def _reduced_multiplication_maps(basis, key, std):
    """The maps of :func:`trigfactor.groebner.fglm.multiplication_maps` from a reduced basis, or None.

    ``basis`` is a reduced Gröbner basis (monic, every tail standard) for the order of
    the sort ``key``, ``std`` its standard monomials.  Normal forms are unique, so they
    may be found by linear algebra instead of division: a border monomial (``x_j``
    times a standard one) that leads an element ``g`` has the normal form ``m - g``;
    any other has a variable ``x_i`` with ``m / x_i`` non-standard, itself on the border
    (``m = x_j s`` with ``i != j``: ``m / x_i = x_j (s / x_i)``), and
    ``NF(m) = sum c_t NF(x_i t)`` over the terms ``c_t t`` of ``NF(m / x_i)``, where every
    ``x_i t`` is standard or a border monomial below ``m`` (``t < m / x_i``).  So the
    border is walked in increasing order, each normal form from earlier ones, with no
    polynomial division (the small quotients of real solving: a few dozen rational
    operations instead of a batch reduction).  None when the basis is not reduced.
    """
    n = len(std[0]) if std else 0
    col = {m: k for k, m in enumerate(std)}
    border = sorted({m[:j] + (m[j] + 1,) + m[j + 1:] for m in std for j in range(n)} - set(col),
                    key=key)
    lead = {}
    for g in basis:
        terms = dict(zip(g.monoms(), g.coeffs()))
        lead[max(terms, key=key)] = terms
    nf = {}
    for m in border:
        terms = lead.get(m)
        if terms is not None:
            c0 = terms[m]
            vec = {}
            for e, c in terms.items():
                if e == m:
                    continue
                r = col.get(e)
                if r is None:
                    return None          # a tail that is not standard: not reduced
                vec[r] = -c / c0
            nf[m] = vec
            continue
        for i in range(n):
            d = m[:i] + (m[i] - 1,) + m[i + 1:] if m[i] else None
            if d is not None and d not in col:
                break
        else:
            return None                  # a minimal non-standard monomial that leads nothing
        below = nf.get(d)
        if below is None:
            return None
        vec = {}
        for r, c in below.items():
            t = std[r]
            u = t[:i] + (t[i] + 1,) + t[i + 1:]
            k = col.get(u)
            if k is not None:
                vec[k] = vec.get(k, 0) + c
                continue
            w = nf.get(u)
            if w is None:
                return None
            for k, c2 in w.items():
                vec[k] = vec.get(k, 0) + c * c2
        nf[m] = {k: c for k, c in vec.items() if c != 0}

    def vector(e):
        if e in col:
            return {col[e]: flint.fmpq(1)}
        return {k: flint.fmpq(c) for k, c in nf[e].items()}

    return [[vector(m[:j] + (m[j] + 1,) + m[j + 1:]) for m in std] for j in range(n)]


def _horner(poly, x):
    acc = flint.arb(0)
    for c in reversed(poly.coeffs()):
        acc = acc * x + flint.arb(c)
    return acc


def _real_roots(q):
    den = q.denom()
    qz = flint.fmpz_poly([int(c * den) for c in q.coeffs()])
    return [r.real for r, _ in qz.complex_roots() if r.imag.is_exact() and r.imag == 0]


@timeout_step("real_solutions")
def real_solutions(ideal: Any, inequalities: Iterable = (), *, digits: int = 10,
                   strict: bool = True, deadline: float | None = None,
                   progress: Callable[[str], None] | None = None) -> list[RealPoint]:
    """Real points of a zero-dimensional :class:`~trigfactor.TrigIdeal` (see the module doc).

    ``deadline`` (a :func:`time.monotonic` value; ``TrigIdeal.real_solutions`` takes
    ``timeout=`` in seconds) raises :class:`~trigfactor.errors.TimeoutExceeded` past it;
    ``progress(message)`` is called at each long step.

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
    say = progress or (lambda message: None)
    say("Gröbner basis for real solving")
    ideal._basis(deadline=deadline)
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
    for q, sols in _prime_shapes(ideal, rng, deadline, progress):
        check_deadline(deadline, "real_solutions")
        ineq_polys = [_compose_univariate(h._poly, sols, q) for h in inequalities]
        # the roots at the first precision of _refine_point, isolated once for all of
        # them: the same balls it would compute (the root finder is deterministic), and
        # the same count as at any precision (real roots are certified, in ascending order)
        say(f"isolating the real roots of a polynomial of degree {q.degree()}")
        with flint.ctx.workprec(_start_precision(digits)):
            roots = _real_roots(q)
        if len(roots) > 50:
            say(f"refining {len(roots)} real points to {digits} digits")
        for k in range(len(roots)):
            check_deadline(deadline, "refining real points")
            point = _refine_point(q, k, sols, ineq_polys, digits, strict, names, ring.nangles,
                                  roots=roots)
            if point is None:
                continue
            out.append(_to_point(ring, point))
    out.sort(key=lambda p: tuple(p[n] for n in ring.angles + ring.variables))
    return out


def _prime_shapes(ideal, rng, deadline=None, progress=None):
    """``[(q_j, [g_i mod q_j]), ...]``: the shape position of each minimal prime of ``ideal``.

    One shape position of the whole ideal usually gives them all: with ``I + <z - form>``
    equal to ``<x_i - g_i(z), q(z)>``, the minimal primes are ``<x_i - g_i(z), q_j(z)>``
    for the distinct irreducible factors ``q_j`` of ``q`` (exact, so no decomposition
    and no verification of one is needed; a multiple factor is a multiple point).  Only
    when no shape position turns up in a few forms (a multiple point that is not
    curvilinear, or forms that do not separate the points) is the ideal decomposed and
    each prime put in shape position.
    """
    ring = ideal.ring
    try:
        q, sols = _shape_position(ring, ideal._basis(), rng, attempts=3, deadline=deadline,
                                  progress=progress)
    except VerificationError:
        primes = ideal.minimal_primes(timeout=None if deadline is None
                                      else max(0.0, deadline - time.monotonic()),
                                      progress=progress)
        return [_shape_position(ring, prime._basis(deadline=deadline), rng, deadline=deadline,
                                progress=progress) for prime in primes]
    out = []
    # factors in flint's order; the points are sorted at the end anyway
    for f, _ in flint_factor(q)[1]:
        f = f / f.coeffs()[-1]              # monic, as a reduced lex basis gives it
        out.append((f, [g % f for g in sols]))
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


def _start_precision(digits):
    """The working precision (bits) of the first attempt of :func:`_refine_point`."""
    return max(64, int(digits * 3.33) + 32)


def _refine_point(q, k, sols, ineq_polys, digits, strict, names, ring_angles, roots=None):
    """The ``k``-th real point, or None when an inequality fails (``roots``: those of ``q``
    at the start precision, when the caller has them)."""
    tol = flint.arb(10) ** (-digits) / 2
    prec = _start_precision(digits)
    while prec < 200000:
        with flint.ctx.workprec(prec):
            if roots is None:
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
        roots = None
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
