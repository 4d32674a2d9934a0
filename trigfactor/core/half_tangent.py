"""The half-tangent representation.

With ``t_k = tan(u_k/2)`` (``u_k`` the ring's angle unit) the circle is
rational over Q: ``c_k = (1 - t_k^2)/(1 + t_k^2)``, ``s_k = 2 t_k/(1 + t_k^2)``.
An element of trig degree ``d_k`` in ``u_k`` is ``N / prod (1 + t_k^2)^d_k``
with ``N`` a polynomial of degree at most ``2 d_k`` in ``t_k``; its degree is
smaller exactly when the element vanishes at ``u_k = pi`` (where the chart
``t_k`` is infinite) to the corresponding order.

The numerator is built natively in flint, over Z with a separate rational
scale (:func:`integer_numerator`; FLINT factors over Z a little faster than
over Q): a small element maps each monomial ``s^b c^a`` to its memoised image
``(2t)^b (1-t^2)^a (1+t^2)^(d-a-b)``; a large one is homogenised to degree
``d_k`` with a third generator ``h_k`` and substituted by one ``compose``
``s -> 2t, c -> 1 - t^2, h -> 1 + t^2``.  The way back uses the half-angle
ring: ``t^j / (1 + t^2)^(e/2)`` is ``sin(u/2)^j cos(u/2)^(e-j)``; for the
factors of a factorization it is a linear map, applied, once factors of the
same degrees recur, as one integer matrix product
(:func:`trigfactor.core.normal_factors.numerator_normal_factor`).
"""

from __future__ import annotations

from dataclasses import dataclass

import flint
import sympy

from trigfactor.errors import TrigParseError
from trigfactor.core.multiple_angle import collect_fourier, homogenised, series_context, trig_degrees
from trigfactor.core.cs_form import flint_to_sympy, read_polynomial_text, sympy_to_flint

__all__ = ["HalfTangentForm", "to_half_tangent", "from_half_tangent", "tangent_context",
           "numerator", "integer_numerator", "numerator_to_half_angles", "numerator_to_full_angles", "numerator_fourier",
           "numerator_element_fourier"]


@dataclass(frozen=True)
class HalfTangentForm:
    """``element = numerator / prod_k (1 + t_k**2)**exponents[angle_k]``.

    Attributes
    ----------
    numerator : sympy.Expr
        Polynomial in the ``t_*`` names and the ring's variables.
    exponents : dict
        ``{angle: d_k}``, the trig degree of each angle.
    t_names : tuple of str
        The half-tangent variable of each angle.
    """

    numerator: sympy.Expr
    exponents: dict
    t_names: tuple

    def to_sympy(self) -> sympy.Expr:
        """The rational function ``numerator / prod (1 + t**2)**d`` as a sympy expression."""
        den = sympy.Mul(*[(1 + sympy.Symbol(t) ** 2) ** d
                          for t, d in zip(self.t_names, self.exponents.values())])
        return self.numerator / den


def default_t_names(ring):
    out = []
    for a, d in zip(ring.angles, ring.denominators):
        out.append(f"t_{a}" if d == 1 else f"t_{a}_d{d}")
    return tuple(out)


def tangent_context(ring):
    """flint context ``(t_1, ..., t_n, variables)`` of half-tangent numerators."""
    return ring.memo("tctx", lambda: flint.fmpq_mpoly_ctx.get(
        default_t_names(ring) + tuple(ring.variables), "lex"))


def integer_tangent_context(ring):
    """The fmpz twin of :func:`tangent_context`: integer numerators and their factors (internal)."""
    return ring.memo("tctx_z", lambda: flint.fmpz_mpoly_ctx.get(
        default_t_names(ring) + tuple(ring.variables), "lex"))


def _hom_context(ring):
    """``(hctx, subs)``: homogenised monomials ``s, c, h`` per angle and their fmpz images."""
    def build():
        names = []
        for k in range(ring.nangles):
            names += [f"_s{k}", f"_c{k}", f"_h{k}"]
        names += [f"_v{j}" for j in range(len(ring.variables))]
        hctx = flint.fmpz_mpoly_ctx.get(tuple(names), "lex")
        tg = integer_tangent_context(ring).gens()
        subs = []
        for k in range(ring.nangles):
            t = tg[k]
            subs += [2 * t, 1 - t * t, 1 + t * t]
        subs += list(tg[ring.nangles:])
        return hctx, subs
    return ring.memo("tangent_hom_z", build)


# The memoised monomial images pay off for small elements: one flint product and
# sum per term instead of building the homogenised polynomial and a ``compose``
# (about twice as fast for Appendix B's g).  Bounds keep the memo small.
_IMAGE_KEYS = 512        # at most this many monomials s^b c^a of trig degree <= d
_IMAGE_TERMS = 96        # and at most this many terms in the element


def _monomial_images(ring, d):
    """``(tables, products)`` for degrees ``d`` (memoised per ring).

    ``tables[k][b][a]`` is ``(2t_k)^b (1 - t_k^2)^a (1 + t_k^2)^(d_k-a-b)`` in
    :func:`integer_tangent_context`; ``products`` caches their products over
    the angles, keyed by the angle part of a monomial's exponent vector.
    """
    def build():
        gens = integer_tangent_context(ring).gens()
        tables = []
        for k, dk in enumerate(d):
            t = gens[k]
            two_t, minus, plus = 2 * t, 1 - t * t, 1 + t * t
            tables.append([[two_t ** b * minus ** a * plus ** (dk - a - b) if a + b <= dk else None
                            for a in range(dk + 1)] for b in (0, 1)])
        return tables, {}
    return ring.memo(("tangent_images", tuple(d)), build)


def integer_numerator(p, degrees=None):
    """``(Nz, den, d)``: the half-tangent numerator ``N = Nz / den`` with ``Nz`` over Z (internal).

    ``Nz`` lives in :func:`integer_tangent_context`, ``den`` is a positive
    fmpz (the lcm of the denominators of the canonical form) and ``d`` the
    degrees, as for :func:`numerator`.
    """
    ring = p.ring
    n = ring.nangles
    zctx = integer_tangent_context(ring)
    poly = p._poly
    one = flint.fmpz(1)
    if poly.is_zero():
        d = [0] * n
    else:
        d = trig_degrees(ring, poly)
    if degrees is not None:
        for k, x in enumerate(degrees):
            if x < d[k]:
                raise TrigParseError(f"degree {x} below the trig degree {d[k]} of {ring.angles[k]!r}", x)
            d[k] = x
    d = tuple(d)
    if poly.is_zero():
        return zctx.constant(0), one, d
    coeffs = poly.coeffs()
    den = one
    for c in coeffs:
        q = c.q
        if q != 1:
            den = den * q // den.gcd(q)
    ints = [c.p for c in coeffs] if den == 1 else [c.p * (den // c.q) for c in coeffs]
    if n == 0:
        return zctx.from_dict(dict(zip(map(tuple, poly.monoms()), ints))), den, d
    keys = 1
    for x in d:
        keys *= 2 * (x + 1)
    if keys > _IMAGE_KEYS or len(ints) > _IMAGE_TERMS:
        hctx, subs = _hom_context(ring)
        hom = homogenised(ring, poly, d, ints)
        return hctx.from_dict(hom).compose(*subs, ctx=zctx), den, d
    tables, products = _monomial_images(ring, d)
    n2 = 2 * n
    nv = len(ring.variables)
    terms = []
    for e, c in zip(poly.monoms(), ints):
        key = tuple(e[:n2]) if nv else tuple(e)
        img = products.get(key)
        if img is None:
            img = tables[0][e[0]][e[1]]
            for k in range(1, n):
                img = img * tables[k][e[2 * k]][e[2 * k + 1]]
            products[key] = img
        if nv and any(e[n2:]):
            terms.append(img * zctx.term(c, (0,) * n + tuple(e[n2:])))
        else:
            terms.append(img * c)
    acc = terms[0]
    for t in terms[1:]:
        acc = acc + t
    return acc, den, d


def numerator(p, degrees=None):
    """``(N, d)``: the half-tangent numerator of ``p`` as a flint polynomial and the degrees ``d``.

    ``degrees`` may raise the ``d_k`` above the trig degrees (never lower them).

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> N, d = numerator(TrigRing(["x"])("cos(x)/2"))
    >>> N, d
    (-1/2*t_x^2 + 1/2, (1,))
    """
    Nz, den, d = integer_numerator(p, degrees)
    N = flint.fmpq_mpoly(Nz, tangent_context(p.ring))
    return (N if den == 1 else N / den), d


def to_half_tangent(p, names=None):
    """The :class:`HalfTangentForm` of ``p``; ``names`` maps angles to other ``t`` names."""
    ring = p.ring
    N, d = numerator(p)
    t_names = list(default_t_names(ring))
    for k, a in enumerate(ring.angles):
        if names and a in names:
            t_names[k] = names[a]
    expr = flint_to_sympy(N, t_names + list(ring.variables))
    return HalfTangentForm(expr, dict(zip(ring.angles, d)), tuple(t_names))


def _check_degrees(ring, N, e):
    if N.is_zero():
        return
    degs = N.degrees()
    for k in range(ring.nangles):
        if degs[k] > e[k]:
            raise TrigParseError(f"numerator degree {degs[k]} in t_{ring.angles[k]} exceeds {e[k]}", N)


def _tables(ring, e, full):
    """Per angle, the exponent block that ``t^j`` becomes, for ``j = 0..e_k`` (memoised).

    Half-angle form: ``(j, e-j)`` (``sin^j cos^(e-j)`` of the half angle);
    full-angle form (``e`` even): ``(b, e/2-b-o, o)`` in ``X, Y, W`` for ``j = 2b+o``.
    """
    key = ("numerator_tables", tuple(e), full)

    def build():
        out = []
        for ek in e:
            if full:
                out.append([(j // 2, ek // 2 - j // 2 - j % 2, j % 2) for j in range(ek + 1)])
            else:
                out.append([(j, ek - j) for j in range(ek + 1)])
        return out
    return ring.memo(key, build)


def _numerator_poly(ring, N, e):
    """``(full, P)``: ``N`` rewritten homogeneously, before the substitution (internal).

    With every ``e_k`` even (``full``) ``P`` lives in the ``X, Y, W`` context of
    :func:`_even_context` (``sin^2``, ``cos^2``, ``sin cos`` of the half angle);
    otherwise ``P`` is the half-angle ring's ``sin^j cos^(e-j)`` polynomial,
    not yet reduced by the circle relations.  (A loop-free variant in flint --
    ``t -> w/y``, then division by ``w^2 - x y`` and ``y v - 1`` -- measured
    slower here, right after a factorization, than this table walk.)
    """
    n = ring.nangles
    full = all(x % 2 == 0 for x in e)
    _check_degrees(ring, N, e)
    ctx = _even_context(ring)[0] if full else ring.half_angle_ring().ctx
    if N.is_zero():
        return full, ctx.constant(0)
    tables = _tables(ring, e, full)
    out = {}
    monoms, coeffs = N.monoms(), N.coeffs()
    # flint exponents are fmpz, which index lists directly (__index__)
    if ring.variables:
        rests = [tuple(map(int, te[n:])) for te in monoms]
    else:
        rests = [()] * len(monoms)
    if n == 1:
        (tab,) = tables
        for te, rest, coef in zip(monoms, rests, coeffs):
            out[tab[te[0]] + rest] = coef
    elif n == 2:
        tab0, tab1 = tables
        for te, rest, coef in zip(monoms, rests, coeffs):
            out[tab0[te[0]] + tab1[te[1]] + rest] = coef
    else:
        for te, rest, coef in zip(monoms, rests, coeffs):
            he = ()
            for k in range(n):
                he += tables[k][te[k]]
            out[he + rest] = coef
    return full, ctx.from_dict(out)


def numerator_to_half_angles(ring, N, e):
    """``N(t) * prod cos(u_k/2)**e_k`` as a canonical flint polynomial of ``ring.half_angle_ring()``.

    ``N`` is a flint polynomial of :func:`tangent_context`; ``e_k`` must be at
    least the degree of ``N`` in ``t_k``.  The result is homogeneous of degree
    ``e_k`` in ``(cos(u_k/2), sin(u_k/2))``: ``t^j`` becomes ``sin^j cos^(e-j)``.
    """
    n = ring.nangles
    _check_degrees(ring, N, e)
    tables = _tables(ring, e, False)
    out = {}
    for te, coef in zip(N.monoms(), N.coeffs()):
        he = ()
        for k in range(n):
            he += tables[k][te[k]]
        out[he + tuple(map(int, te[n:]))] = coef
    return _half_element(ring, out)


def _half_element(ring, P, fourier=None):
    half = ring.half_angle_ring()
    if isinstance(P, dict):
        P = half.ctx.from_dict(P) if P else half.ctx.constant(0)
    if fourier is None:
        return half.from_flint(P)
    return half._element(half._reduce(P), fourier)


def _full_element(ring, P, fourier=None):
    return ring._element(P.compose(*_even_context(ring)[1], ctx=ring.ctx), fourier)


def _even_context(ring):
    def build():
        names = []
        for k in range(ring.nangles):
            names += [f"_x{k}", f"_y{k}", f"_w{k}"]
        names += [f"_v{j}" for j in range(len(ring.variables))]
        ectx = flint.fmpq_mpoly_ctx.get(tuple(names), "lex")
        gens = ring.ctx.gens()
        half = flint.fmpq(1, 2)
        subs = []
        for k in range(ring.nangles):
            s, c = gens[2 * k], gens[2 * k + 1]
            subs += [(1 - c) * half, (1 + c) * half, s * half]
        subs += list(gens[2 * ring.nangles:])
        return ectx, subs
    return ring.memo("even_ctx", build)


def numerator_to_full_angles(ring, N, e):
    """``N(t) * prod cos(u_k/2)**e_k`` as an element of ``ring`` itself, for even ``e_k``.

    The homogeneous half-angle monomials regroup into full angles without any
    Fourier transform: ``sin^2(u/2) = (1-c)/2``, ``cos^2(u/2) = (1+c)/2`` and
    ``sin(u/2) cos(u/2) = s/2``, so ``t^j`` maps to ``X^b Y^(e/2-b)`` for
    ``j = 2b`` and to ``W X^b Y^(e/2-b-1)`` for ``j = 2b+1``; one flint
    ``compose`` then substitutes ``X, Y, W``, and the result is already in
    canonical form (``W`` occurs at most once per angle).
    """
    if any(x % 2 for x in e):
        raise TrigParseError(f"degrees {tuple(e)} are not all even: not a full-angle element", e)
    _, poly = _numerator_poly(ring, N, e)
    return _full_element(ring, poly)


def _series_subs(ring, full):
    """Substitutions taking :func:`_numerator_poly` to the Fourier series (internal).

    Full angles, ``z = exp(i u)``: ``X = sin^2(u/2) = -(z-1)^2/(4z)``,
    ``Y = cos^2(u/2) = (z+1)^2/(4z)``, ``W = sin(u)/2 = -i (z^2-1)/(4z)``.
    Half angles, ``W = exp(i u)`` again but frequencies in units of ``u/2``:
    ``T = sin(u/2) = -i (W-1)/(2w)``, ``H = cos(u/2) = (W+1)/(2w)`` with
    ``w^2 = W``.  The denominators ``(4z)^(e/2)``, ``(2w)^e`` become the scale
    ``2^-sum(e)`` and the shift of the frequencies.
    """
    def build():
        zctx, _ = series_context(ring)
        zg = zctx.gens()
        unit = zg[-1]
        n = ring.nangles
        subs = []
        for k in range(n):
            z = zg[k]
            if full:
                subs += [-(z - 1) ** 2, (z + 1) ** 2, -unit * (z * z - 1)]
            else:
                subs += [-unit * (z - 1), z + 1]
        subs += list(zg[n:-1])
        return zctx, subs
    return ring.memo(("series_subs", full), build)


def _series_terms(ring, full, poly, e, normalise=False):
    zctx, subs = _series_subs(ring, full)
    series = poly.compose(*subs, ctx=zctx)
    if full:
        target, shift, step = ring, [x // 2 for x in e], 1
    else:
        target, shift, step = ring.half_angle_ring(), list(e), 2
    return collect_fourier(target, series, shift, step, flint.fmpq(1, 2 ** sum(e)), normalise)


def numerator_fourier(ring, N, e):
    """Multiple-angle terms of ``N(t) * prod cos(u_k/2)**e_k``, straight from ``N`` (internal).

    The element lies in ``ring`` when every ``e_k`` is even and in
    ``ring.half_angle_ring()`` otherwise; the result is the dict
    :meth:`TrigPoly.fourier` of that element, in that ring's angle units.
    One flint ``compose`` (:func:`_series_subs`) of the homogeneous form gives
    the whole series; no element and no ``(c, s)`` form is built on the way.
    """
    if N.is_zero():
        return {}
    full, poly = _numerator_poly(ring, N, e)
    return _series_terms(ring, full, poly, e)


def numerator_element_fourier(ring, N, e):
    """``(element, terms)`` of ``N(t) * prod cos(u_k/2)**e_k`` from one walk over ``N`` (internal).

    ``element`` is :func:`numerator_to_full_angles` (every ``e_k`` even) or
    :func:`numerator_to_half_angles` as a :class:`TrigPoly`; ``terms`` is
    :func:`numerator_fourier`, the element's multiple-angle terms.  The
    factorization calls this once per factor: one homogeneous rewriting of
    ``N``, then one flint ``compose`` for the element and one for its series.
    """
    full, poly = _numerator_poly(ring, N, e)
    element = _full_element(ring, poly) if full else _half_element(ring, poly)
    if N.is_zero():
        return element, {}
    return element, _series_terms(ring, full, poly, e)


def from_half_tangent(ring, numerator_expr, exponents):
    """Element ``numerator / prod (1 + t_k**2)**d_k`` of ``ring``.

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> R = TrigRing(["phi"])
    >>> print(R.from_half_tangent("2*t_phi", {"phi": 1}))
    sin(phi)
    """
    tctx = tangent_context(ring)
    if isinstance(exponents, dict):
        unknown = set(exponents) - set(ring.angles)
        if unknown:
            raise TrigParseError(f"exponents given for unknown angles {sorted(unknown)}", unknown)
        d = tuple(int(exponents.get(a, 0)) for a in ring.angles)
    else:
        d = tuple(int(x) for x in exponents)
    if isinstance(numerator_expr, flint.fmpq_mpoly):
        N = numerator_expr
    else:
        if isinstance(numerator_expr, str):
            numerator_expr = read_polynomial_text(numerator_expr.strip() or "0", tctx.names(),
                                                  caret=True, limits=ring.limits)
        N = sympy_to_flint(numerator_expr, tctx, "half-tangent numerator")
    degs = N.degrees()
    for k, a in enumerate(ring.angles):
        if degs[k] > 2 * d[k]:
            raise TrigParseError(
                f"numerator has degree {degs[k]} in t_{a}, more than 2*{d[k]}: not a trig polynomial", N)
    return numerator_to_full_angles(ring, N, tuple(2 * x for x in d))
