"""Exact factorization of trig polynomials: :func:`factor`, :func:`sqf_list`, :func:`gcd`.

Semantics (``docs/factorization.md``): the circle is rational over Q through
``t = tan(u/2)``, so an element ``p`` of trig degrees ``d`` is
``N(t) / prod (1 + t_k^2)^d_k`` and factors as ``N`` does over Q.  An
irreducible factor ``F`` of ``N`` of degree ``e_k`` in ``t_k`` gives the
half-angle trig polynomial ``F(tan(u/2)) * prod cos(u_k/2)^e_k``; when every
``e_k`` is even it lies in the full-angle ring and is printed in full angles.
A drop of ``deg_t N`` below ``2 d_k`` is the factor ``cos(u_k/2)`` (the point
``u_k = pi``, which the chart misses) to that power.

Normalisation: every factor has, in multiple-angle form, integer
coefficients with greatest common divisor 1, and its leading term (highest
total frequency, then largest frequency vector, cosine before sine, then
flint's leading monomial of the coefficient) positive; factors are sorted by
total trig degree, then trig degrees, variable degree, number of terms,
frequencies and text (:func:`_factor_key`).

Cost: for Appendix B's ``g`` the FLINT factorization of the numerator is
about two thirds of the time.  The rest is kept small by working over Z
(:func:`~trigfactor.core.half_tangent.integer_numerator`), memoised per-ring
conversion data (monomial images one way; the other way integer matrices of
the linear back-conversion, built and checked once factors of the same
degrees recur) and by printing a factor for the sort only when its other keys
tie.  Nothing depending on the input is kept between calls.
"""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import dataclass
from fractions import Fraction

import flint
import sympy

from trigfactor.core.element import TrigPoly
from trigfactor.core.half_tangent import (integer_numerator, numerator, numerator_to_half_angles,
                                          tangent_context)
from trigfactor.core.multiple_angle import coarsen, refine
from trigfactor.core.printing import expr_str
from trigfactor.factoring.flint_factor import factor as flint_factor
from trigfactor.factoring.flint_factor import factor_squarefree as flint_factor_squarefree
from trigfactor.core.normal_factors import numerator_normal_factors
from typing import Any

from trigfactor.isolation import hard_limit

from trigfactor.errors import (TimeoutExceeded, TrigFactorError, VerificationError, deadline_for,
                               timeout_step)

__all__ = ["Factorization", "factor", "sqf_list", "gcd", "normalize"]


@dataclass(frozen=True)
class Factorization:
    """``constant * prod factor**multiplicity``, exact.

    Attributes
    ----------
    ring : TrigRing
        Ring of the factored element.
    constant : sympy.Rational
        The rational constant.
    factors : tuple of (TrigPoly, int)
        Normalised factors (see the module docstring) with multiplicities; a
        factor lies in ``ring`` when it is a full-angle trig polynomial, and in
        ``ring.half_angle_ring()`` otherwise.
    """

    ring: object
    constant: sympy.Rational
    factors: tuple

    def expand(self) -> TrigPoly:
        """The product, as an element of :attr:`ring` (equal to the factored input)."""
        return coarsen(self._expand_half(), self.ring)

    def _expand_half(self):
        half = self.ring.half_angle_ring()
        acc = half.constant(self.constant)
        for f, m in self.factors:
            g = f if f.ring is half else refine(f, half)
            acc = acc * g ** m
        return acc

    def check(self, p: TrigPoly) -> bool:
        """True when the product equals ``p`` exactly.

        The product is formed in :attr:`ring`.  Half-angle factors are
        multiplied in the half-angle ring; then either their product is
        brought to :attr:`ring` (:func:`~trigfactor.core.multiple_angle.coarsen`,
        which fails unless it lies there) or ``p`` and the full-angle part are
        brought to the half-angle ring (:func:`~trigfactor.core.multiple_angle.refine`,
        an injective ring map, so equality there is equality in :attr:`ring`).
        Coarsening goes through the multiple-angle form (tens of microseconds
        per term of the product), refining is one ``compose`` whose cost grows
        with ``p``: a ``p`` small beside the half-angle product is refined.
        """
        ring = self.ring
        if not isinstance(p, TrigPoly):
            return self.expand() == p
        if p.ring is not ring:
            return False              # elements of different rings are never equal
        acc = ring.ctx.constant(flint.fmpq(int(self.constant.p), int(self.constant.q)))
        half = None
        for f, m in self.factors:
            if f.ring is ring:
                acc = acc * (f._poly if m == 1 else f._poly ** m)
                continue
            if half is None:
                H = ring.half_angle_ring()
                half = H.one()
            try:
                g = f if f.ring is H else refine(f, H)
            except TrigFactorError:
                return False
            half = half * (g if m == 1 else g ** m)
        if half is None:
            return ring._reduce(acc) == p._poly
        if len(p._poly) <= 32 * len(half._poly):
            return refine(ring._element(ring._reduce(acc)), H) * half == refine(p, H)
        try:
            acc = acc * coarsen(half, ring)._poly
        except TrigFactorError:
            return False          # the half-angle factors do not multiply to a full-angle one
        return ring._reduce(acc) == p._poly

    def to_sympy(self) -> sympy.Expr:
        """The product as a sympy expression (factors unexpanded)."""
        return sympy.Mul(self.constant, *[sympy.Pow(f.to_sympy(), m) for f, m in self.factors])

    def __str__(self):
        parts = []
        c = self.constant
        alone = len(self.factors) == 1 and self.factors[0][1] == 1 and c == 1
        for f, m in self.factors:
            text = str(f)
            if not alone and (len(sympy.Add.make_args(f.to_sympy())) > 1 or text.startswith("-")):
                text = f"({text})"
            parts.append(text if m == 1 else f"{text}**{m}")
        if not parts:
            return expr_str(c)
        if c == 1:
            return "*".join(parts)
        if c == -1:
            return "-" + "*".join(parts)
        return f"{expr_str(c)}*" + "*".join(parts)

    def __repr__(self):
        return f"Factorization({str(self)!r})"

    def _repr_latex_(self):
        return "$" + sympy.latex(self.to_sympy()) + "$"

    def __iter__(self):
        return iter((self.constant, list(self.factors)))

    def to_json(self) -> dict[str, Any]:
        """``{"constant": "-2", "factors": [{"expr": ..., "multiplicity": 1}, ...]}``."""
        return {"constant": expr_str(self.constant),
                "factors": [{"expr": str(f), "multiplicity": m,
                             "half_angle": f.ring is not self.ring} for f, m in self.factors]}


def _normaliser(terms):
    """The rational ``lam`` that makes the multiple-angle terms ``terms`` normalised."""
    num, den = 0, 1
    for coef in terms.values():
        for c in coef.coeffs():
            num = math.gcd(num, int(c.p))
            q = int(c.q)
            if q != 1:
                den = den * q // math.gcd(den, q)
    lam = Fraction(den, num)
    if next(iter(terms.values())).leading_coefficient() < 0:
        lam = -lam
    return lam


def normalize(p: TrigPoly) -> tuple[Fraction, TrigPoly]:
    """``(lam, q)`` with ``q = lam * p`` normalised: integer multiple-angle coefficients
    with gcd 1 and a positive leading term.

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> R = TrigRing(["x"])
    >>> lam, q = normalize(R("-cos(x)/2 + 1/4"))
    >>> lam, str(q)
    (Fraction(-4, 1), '2*cos(x) - 1')
    """
    terms = p.fourier()
    if not terms:
        raise TrigFactorError("cannot normalise zero", p)
    lam = _normaliser(terms)
    if lam == 1:
        return lam, p
    return lam, p.scale(lam)


def _factor_key(f):
    """Sort key of a factor: total trig degree, trig degrees, variable degree, terms, frequencies, text.

    Degrees and frequencies are in units of half the ring's angle units, so
    factors of a ring and of its half-angle ring compare.
    """
    return _key_prefix(f) + (str(f._poly),)


def _key_prefix(f):
    """:func:`_factor_key` without the text, which is only needed to break ties."""
    terms = f.fourier()
    ring = f.ring
    n = ring.nangles
    dens = ring.denominators
    ms = [m for m, _ in terms]
    degs = tuple([max([abs(m[k]) for m in ms], default=0) * 2 // dens[k] for k in range(n)])
    freqs = sorted([(tuple([x * 2 // d for x, d in zip(m, dens)]), w == "cos") for m, w in terms])
    vdeg = sum(map(int, f._poly.degrees()[2 * n:])) if ring.variables else 0
    return (sum(degs), degs, vdeg, len(terms), tuple(freqs))


def _sort_factors(factors, prefixes):
    """``factors`` (pairs ``(f, m)``) sorted by :func:`_factor_key`; ``prefixes`` are their :func:`_key_prefix`.

    A factor is printed only when its prefix ties with another's.
    """
    if len(set(prefixes)) < len(prefixes):
        prefixes = [k + (str(f._poly),) for k, (f, _) in zip(prefixes, factors)]
    order = sorted(range(len(factors)), key=prefixes.__getitem__)
    return [factors[i] for i in order]


def _numerator_factors(p, squarefree=False):
    """``(content, [(F, mult, e)], pi_mult, d)`` of the half-tangent numerator of ``p``.

    The numerator is factored over Z (:func:`~trigfactor.core.half_tangent.integer_numerator`;
    FLINT is a little faster there than over Q): ``content`` is an fmpq, ``F``
    are flint's primitive integer factors (fmpz_mpoly), ``e`` their degrees in
    the ``t_k``; ``pi_mult[k]`` is the drop of the numerator's ``t_k``-degree
    below ``2 d_k`` (the power of ``cos(u_k/2)``).  The product is checked
    exactly here, in the chart (a few microseconds), and again on the trig
    side by :func:`_assemble`.
    """
    Nz, den, d = integer_numerator(p)
    cz, facs = flint_factor_squarefree(Nz) if squarefree else flint_factor(Nz)
    n = p.ring.nangles
    used = [0] * n
    out = []
    prod = Nz.context().constant(cz)
    for F, m in facs:
        m = int(m)
        e = tuple([int(x) for x in F.degrees()[:n]])
        for k in range(n):
            used[k] += m * e[k]
        out.append((F, m, e))
        prod = prod * (F if m == 1 else F ** m)
    pi_mult = [2 * d[k] - used[k] for k in range(n)]
    # Exact check in the half-tangent chart: content * prod F^m == N.
    if any(x < 0 for x in pi_mult) or prod != Nz:
        raise VerificationError(f"half-tangent factorization of {p} failed its product check", p)
    return flint.fmpq(cz) / den, out, pi_mult, d


def _normal_factors(ring, Fs, e):
    """``[(lam, q, key)]``: the normalised factors ``q = lam * F(t) prod cos(u_k/2)^e_k`` (see :func:`normalize`).

    Each element and its multiple-angle terms come from one rewriting of ``F``
    (:func:`~trigfactor.core.half_tangent.numerator_normal_factors`: for small
    degrees one matrix product for all ``Fs``), so normalising needs no second
    conversion; ``q`` carries its terms, ``lam`` is an fmpq and ``key`` is
    :func:`_key_prefix` of ``q`` or None.
    """
    return numerator_normal_factors(ring, Fs, e)


def _cos_half(ring, k):
    """``cos(u_k/2)``, the factor of a degree drop in ``t_k`` (a zero at ``u_k = pi``)."""
    return ring.half_angle_ring().cos(ring.angles[k])


def _assemble(p, content, facs, pi_mult, half_angles, verify):
    ring = p.ring
    n = ring.nangles
    constant = content                 # an fmpq: cheaper than Fraction on this path
    factors = []
    items = []
    by_degrees = {}
    for F, m, e in facs:
        if half_angles or not any(x % 2 for x in e):
            by_degrees.setdefault(e, []).append((F, m))
        else:
            parity = tuple(x % 2 for x in e)
            F = flint.fmpq_mpoly(F, tangent_context(ring))
            items.append((numerator_to_half_angles(ring, F, e), m, parity))
    prefixes = []
    for e, group in by_degrees.items():
        # factors of the same degrees share one conversion
        for (_, m), (lam, q, key) in zip(group, _normal_factors(ring, [F for F, _ in group], e)):
            constant = constant / (lam if m == 1 else lam ** m)
            factors.append((q, m))
            prefixes.append(key if key is not None else _key_prefix(q))
    for k, r in enumerate(pi_mult):
        if r:
            items.append((_cos_half(ring, k), r, tuple(int(j == k) for j in range(n))))
    if items and not half_angles:
        items = _group_full_angle(ring, items)
    for elem, m, _ in items:
        lam, q = normalize(elem)
        constant = constant / flint.fmpq(lam.numerator, lam.denominator) ** m
        factors.append((q, m))
        prefixes.append(_key_prefix(q))
    if len(factors) > 1:
        factors = _sort_factors(factors, prefixes)
    result = Factorization(ring, sympy.Rational(int(constant.p), int(constant.q)), tuple(factors))
    if verify and not result.check(p):
        raise VerificationError(f"factorization of {p} failed its product check: {result}", p)
    return result


def _group_full_angle(ring, items):
    """Group half-angle factors into full-angle products.

    Rule: the half-angle factors are taken in sorted order; the first one is
    grouped with the smallest set of partners (itself included, when its
    multiplicity allows a square) whose half-angle parities cancel its own,
    choosing among those the product with the fewest multiple-angle terms
    (then the earliest partners); the group is used as often as the
    multiplicities allow, and the process repeats.
    """
    half = ring.half_angle_ring()
    full, rest = [], []
    for elem, m, parity in items:
        if not any(parity):
            full.append((elem, m, parity))
        else:
            rest.append([elem if elem.ring is half else refine(elem, half), parity, m])
    rest.sort(key=lambda r: _factor_key(r[0]))
    zero = (0,) * ring.nangles
    while rest:
        g0, p0, m0 = rest[0]
        # candidate partner sets: the smallest whose parities cancel p0; the
        # factor itself counts as a partner when its multiplicity allows a square
        pool = list(range(1 if m0 < 2 else 0, len(rest)))
        best = None
        for size in range(1, len(pool) + 1):
            for combo in itertools.combinations(pool, size):
                par = list(p0)
                for i in combo:
                    par = [(a + b) % 2 for a, b in zip(par, rest[i][1])]
                if any(par):
                    continue
                prod = g0
                for i in combo:
                    prod = prod * rest[i][0]
                prod = coarsen(prod, ring)
                score = (len(prod.fourier()), 0 in combo)
                if best is None or score < best[0]:
                    best = (score, combo, prod)
            if best is not None:
                break
        if best is None:
            raise VerificationError("half-angle factors do not group into full-angle ones", g0)
        _, combo, prod = best
        uses = {0: 1}
        for i in combo:
            uses[i] = uses.get(i, 0) + 1
        k = min(rest[i][2] // u for i, u in uses.items())
        full.append((prod, k, zero))
        for i, u in uses.items():
            rest[i][2] -= k * u
        rest = [r for r in rest if r[2] > 0]
    return full


@hard_limit()
@timeout_step("factor", limit="timeout")
def factor(p: TrigPoly, *, half_angles: bool = True, verify: bool = True,
           timeout: float | None = None) -> Factorization:
    """Factor a trig polynomial over Q.

    Parameters
    ----------
    p : TrigPoly
        The element to factor (its ring's variables may occur).
    half_angles : bool
        With True (default) factors are irreducible and may be half-angle trig
        polynomials; with False half-angle factors are grouped into full-angle
        ones by the rule of :func:`_group_full_angle`.
    verify : bool
        Check ``constant * prod f**m == p`` exactly before returning (default;
        a failure raises :class:`VerificationError`).
    timeout : float, optional
        Seconds; :class:`~trigfactor.errors.TimeoutExceeded` is raised when they have
        passed after the half-tangent factorization (one FLINT call, which cannot be
        interrupted) or the rewriting of the factors.

    Returns
    -------
    Factorization

    Examples
    --------
    >>> from trigfactor import TrigRing, factor
    >>> R = TrigRing(["phi", "psi"])
    >>> print(factor(R("cos(phi) - cos(psi)")))
    -2*sin(phi/2 - psi/2)*sin(phi/2 + psi/2)
    >>> print(factor(R("1 - cos(phi)")))
    2*sin(phi/2)**2
    >>> print(factor(R("sin(phi)")))
    2*sin(phi/2)*cos(phi/2)
    >>> print(factor(R("cos(phi) - cos(psi)"), half_angles=False))
    cos(phi) - cos(psi)
    """
    if not isinstance(p, TrigPoly):
        raise TrigFactorError(f"factor expects a TrigPoly, not {type(p).__name__}; parse it with a TrigRing", p)
    ring = p.ring
    deadline = deadline_for(timeout)
    if p.is_zero:
        return Factorization(ring, sympy.Integer(0), ())
    content, facs, pi_mult, _ = _numerator_factors(p)
    if deadline is not None and time.monotonic() > deadline:
        raise TimeoutExceeded("the half-tangent factorization ran past the time limit")
    out = _assemble(p, content, facs, pi_mult, half_angles, verify)
    if deadline is not None and time.monotonic() > deadline:
        raise TimeoutExceeded("rewriting the factors ran past the time limit")
    return out


def sqf_list(p: TrigPoly, *, verify: bool = True) -> Factorization:
    """Square-free decomposition: ``constant * prod g_i**i`` with the ``g_i`` square-free and coprime.

    Each ``g_i`` is the product of the irreducible factors of multiplicity ``i``
    (half-angle ones included); the result is a :class:`Factorization`.

    Examples
    --------
    >>> from trigfactor import TrigRing, sqf_list
    >>> R = TrigRing(["x"])
    >>> print(sqf_list(R("(1 - cos(x))**2*cos(x)")))
    4*cos(x)*sin(x/2)**4
    """
    if not isinstance(p, TrigPoly):
        raise TrigFactorError(f"sqf_list expects a TrigPoly, not {type(p).__name__}", p)
    ring = p.ring
    if p.is_zero:
        return Factorization(ring, sympy.Integer(0), ())
    content, facs, pi_mult, _ = _numerator_factors(p, squarefree=True)
    # fold the cos(u/2) powers into the square-free part of their multiplicity
    result = _assemble(p, content, facs, pi_mult, True, False)
    by_mult: dict = {}
    for f, m in result.factors:
        by_mult.setdefault(m, []).append(f)
    half = ring.half_angle_ring()
    constant = Fraction(int(result.constant.p), int(result.constant.q))
    merged = []
    for m in sorted(by_mult):
        acc = half.one()
        for f in by_mult[m]:
            acc = acc * (f if f.ring is half else refine(f, half))
        try:
            acc = coarsen(acc, ring)
        except TrigFactorError:
            pass
        lam, q = normalize(acc)
        constant /= lam ** m
        merged.append((q, m))
    out = Factorization(ring, sympy.Rational(constant.numerator, constant.denominator), tuple(merged))
    if verify and not out.check(p):
        raise VerificationError(f"square-free decomposition of {p} failed its product check", p)
    return out


def gcd(p: TrigPoly, q: TrigPoly) -> TrigPoly:
    """Greatest common divisor: the product of the common irreducible factors, minimal multiplicities.

    The result is normalised like a factor; it lies in the full-angle ring when
    it can, in the half-angle ring otherwise.

    Examples
    --------
    >>> from trigfactor import TrigRing, gcd
    >>> R = TrigRing(["phi", "psi"])
    >>> print(gcd(R("cos(phi) - cos(psi)"), R("sin(phi) - sin(psi)")))
    sin(phi/2 - psi/2)
    """
    for x in (p, q):
        if not isinstance(x, TrigPoly):
            raise TrigFactorError(f"gcd expects TrigPoly arguments, not {type(x).__name__}", x)
    p.ring.check_same(q.ring)
    ring = p.ring
    if p.is_zero:
        return q if q.is_zero else normalize(q)[1]
    if q.is_zero:
        return normalize(p)[1]
    Np, dp = numerator(p)
    Nq, dq = numerator(q)
    G = Np.gcd(Nq)
    n = ring.nangles
    e = [int(x) for x in G.degrees()[:n]]
    # common zeros at u_k = pi: the smaller degree drop of the two numerators
    drop = [min(2 * dp[k] - int(Np.degrees()[k]), 2 * dq[k] - int(Nq.degrees()[k])) for k in range(n)]
    elem = numerator_to_half_angles(ring, G, tuple(e))
    half = ring.half_angle_ring()
    for k, r in enumerate(drop):
        if r:
            elem = elem * _cos_half(ring, k) ** r
            e[k] += r
    if all(x % 2 == 0 for x in e):
        elem = coarsen(elem, ring)
    elif elem.ring is not half:
        elem = refine(elem, half)
    return normalize(elem)[1]
