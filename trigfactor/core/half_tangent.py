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
same degrees recur, as one integer matrix product (:func:`numerator_normal_factor`).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import flint
import sympy

from trigfactor.errors import TrigParseError

__all__ = ["HalfTangentForm", "to_half_tangent", "from_half_tangent", "tangent_context",
           "numerator", "integer_numerator", "numerator_to_half_angles", "numerator_to_full_angles", "numerator_fourier",
           "numerator_element_fourier", "numerator_normal_factor", "numerator_normal_factors"]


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

    def to_sympy(self):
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
    from trigfactor.core.multiple_angle import homogenised, trig_degrees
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
    from trigfactor.core.cs_form import flint_to_sympy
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


def _half_element(ring, P):
    half = ring.half_angle_ring()
    if isinstance(P, dict):
        P = half.ctx.from_dict(P) if P else half.ctx.constant(0)
    return half.from_flint(P)


def _full_element(ring, P):
    return ring._element(P.compose(*_even_context(ring)[1], ctx=ring.ctx))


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
        from trigfactor.core.multiple_angle import series_context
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
    from trigfactor.core.multiple_angle import collect_fourier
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


def numerator_normal_factor(ring, N, e):
    """``(lam, q)``: ``q = lam * N(t) prod cos(u_k/2)**e_k`` normalised, with its terms (internal).

    The factorization's per-factor step; ``lam`` (an fmpq) makes the
    multiple-angle coefficients integers with gcd 1 and the leading term
    positive, and ``q`` carries its terms.  ``N`` must be nonzero.  An integer
    ``N`` (fmpz, as factorization gives) of small degrees goes through the
    memoised linear map of :func:`_factor_map`; otherwise one homogeneous
    rewriting of ``N``, one ``compose`` for the multiple-angle terms, from
    which ``lam`` is read, and one ``compose`` of ``lam`` times the rewriting
    for the element.
    """
    return numerator_normal_factors(ring, [N], e)[0][:2]


def numerator_normal_factors(ring, Ns, e):
    """``[(lam, q, key)]``: :func:`numerator_normal_factor` of polynomials of the same degrees ``e`` (internal).

    Integer ones of small degrees go through :func:`_factor_map`, which also
    gives ``key``, the sort key ``trigfactor.factoring.factorization._factor_key(q)`` without
    its last part (the text); ``key`` is None otherwise.
    """
    fmap = None
    if ring.nangles and all(isinstance(N, flint.fmpz_mpoly) for N in Ns):
        # Build a map (a few milliseconds, and numpy's import the first time) only
        # once factors of these degrees keep coming: a single factorization, as
        # from the command line, converts its factors by the composes instead.
        seen = ring.memo("factor_map_uses", dict)
        seen[tuple(e)] = seen.get(tuple(e), 0) + len(Ns)
        if seen[tuple(e)] > _MAP_AFTER:
            fmap = _factor_map(ring, e)
    if fmap is not None:
        return _apply_map(fmap, ring, Ns)
    return [_normal_by_compose(ring, N, e) + (None,) for N in Ns]


def _normal_by_compose(ring, N, e):
    """:func:`numerator_normal_factor` by rewriting and two composes (any size, fmpz or fmpq)."""
    if isinstance(N, flint.fmpz_mpoly):
        N = flint.fmpq_mpoly(N, tangent_context(ring))
    full, poly = _numerator_poly(ring, N, e)
    terms, lam = _series_terms(ring, full, poly, e, normalise=True)
    lam = flint.fmpq(lam.numerator, lam.denominator)
    if lam != 1:
        poly = poly * lam
    element = _full_element(ring, poly) if full else _half_element(ring, poly)
    element._fourier = terms
    return lam, element


# The rewriting N -> (canonical form, multiple-angle terms) of N(t) prod cos(u_k/2)^e_k
# is linear in the coefficients of N.  For small degrees the images of all monomials
# t^j (j_k <= e_k) are memoised as an integer matrix, and a factor costs one matrix
# product instead of a rewriting and two composes (about 4x faster for Appendix B's
# factors); beyond _MAP_BASIS monomials the composes are cheaper than the matrix.
_MAP_BASIS = 128
_MAP_AFTER = 4               # factors of the same degrees converted before a map is built
_INT64_SAFE = 2 ** 62        # numpy int64 products below this bound are exact


class _FactorMap:
    """Images of the monomials ``t^j``, as sparse integer columns (internal).

    Rows ``0 .. ncs-1`` are the coefficients of the canonical form at the
    exponents ``cs_keys``, the other rows the multiple-angle coefficients at
    ``terms_keys`` (sorted as :func:`~trigfactor.core.multiple_angle.collect_fourier`
    sorts them, so the first nonzero row is the leading term);
    ``columns[index[j]]`` lists the ``(row, value)`` pairs of the image of
    ``t^j``, every value ``scale`` times the exact rational entry.  Plain
    Python integers: a factor touches a few hundred entries, and creating
    flint objects for them would cost more than the arithmetic.  ``dense`` is
    the same matrix in numpy ``int64`` and ``bound`` its largest row sum of
    absolute values: with coefficients below ``2**62 / bound`` one exact
    ``int64`` product replaces the Python loop.  The map is checked once, when
    it is built, against the independent conversions (:func:`_check_map`).
    ``row_freq``, ``row_abs`` and ``row_order`` (the multiple-angle rows'
    frequencies in half units, their absolute values, the rows in frequency
    order) give a factor's sort key without looking at its terms again.
    """

    __slots__ = ("bound", "columns", "cs_keys", "dense", "index", "ncs", "nrows", "row_abs", "row_freq",
                 "row_order", "scale", "target", "terms_keys", "vctx")


def _factor_map(ring, e):
    """The memoised :class:`_FactorMap` of degrees ``e``, or None beyond ``_MAP_BASIS`` monomials."""
    e = tuple(e)

    def build():
        from trigfactor.core.multiple_angle import variable_context
        from trigfactor.core.ring import TrigRing
        size = 1
        for x in e:
            size *= x + 1
        if size > _MAP_BASIS:
            return None
        n, nv = ring.nangles, len(ring.variables)
        index = {j: i for i, j in enumerate(itertools.product(*[range(x + 1) for x in e]))}
        # All columns at once: convert sum_j t^j y^(column of j) in a ring with one
        # more variable y; the exponent of y in the result names the column.
        name = "_tf_basis"
        while name in ring.variables:
            name += "_"
        aux = TrigRing(ring.angles, ring.variables + (name,), denominators=ring.denominators)
        generic = tangent_context(aux).from_dict({j + (0,) * nv + (i,): 1 for j, i in index.items()})
        element, terms = numerator_element_fourier(aux, generic, e)
        _check_map(aux, generic, e, element, terms)
        entries, cs_rows = [], {}
        for ex, v in element._poly.to_dict().items():
            row = cs_rows.setdefault(tuple(int(x) for x in ex[:2 * n]), len(cs_rows))
            entries.append((row, int(ex[-1]), v))
        ncs = len(cs_rows)
        for row, coef in enumerate(terms.values(), ncs):
            for ex, v in coef.to_dict().items():
                entries.append((row, int(ex[-1]), v))
        scale = 1
        for _, _, v in entries:
            q = int(v.q)
            scale = scale * q // math.gcd(scale, q)
        columns = [[] for _ in range(size)]
        for row, col, v in sorted(entries, key=lambda x: x[:2]):
            columns[col].append((row, int(v.p) * (scale // int(v.q))))
        fmap = _FactorMap()
        fmap.target = ring if all(x % 2 == 0 for x in e) else ring.half_angle_ring()
        fmap.index, fmap.ncs, fmap.scale = index, ncs, scale
        fmap.columns = [tuple(c) for c in columns]
        fmap.nrows = ncs + len(terms)
        rowsum = [0] * fmap.nrows
        for col in fmap.columns:
            for row, v in col:
                rowsum[row] += abs(v)
        fmap.bound = max(rowsum)
        fmap.dense = None
        if fmap.bound < _INT64_SAFE:
            import numpy as np
            fmap.dense = np.zeros((fmap.nrows, size), dtype=np.int64)
            for col, pairs in enumerate(fmap.columns):
                for row, v in pairs:
                    fmap.dense[row, col] = v
        fmap.cs_keys, fmap.terms_keys = list(cs_rows), list(terms)
        fmap.vctx = variable_context(fmap.target)
        dens = fmap.target.denominators
        fmap.row_freq = [(tuple([x * 2 // dk for x, dk in zip(m, dens)]), w == "cos") for m, w in terms]
        fmap.row_abs = [tuple([abs(x) * 2 // dk for x, dk in zip(m, dens)]) for m, _ in terms]
        fmap.row_order = sorted(range(len(terms)), key=fmap.row_freq.__getitem__)
        return fmap
    return ring.memo(("factor_map", e), build)


def _check_map(aux, generic, e, element, terms):
    """Prove a map exact once: convert its images back by the other routes (internal).

    ``element`` must be ``generic(t) prod cos(u_k/2)^e_k``.  Its multiple-angle
    terms are recomputed from its canonical form
    (:func:`~trigfactor.core.multiple_angle.fourier_terms`), and its canonical form
    is mapped forward to a half-tangent numerator: in the chart ``t`` itself
    for even ``e`` (``cos^2(u/2) = 1/(1 + t^2)``), in the chart
    ``w = tan(u/4)`` of the half-angle ring otherwise, where ``t = 2w/(1 - w^2)``
    and ``cos(u/2) = (1 - w^2)/(1 + w^2)`` make the numerator
    ``sum_j f_j (2w)^j (1 - w^2)^(e - j)``.
    """
    from trigfactor.errors import VerificationError
    from trigfactor.core.multiple_angle import fourier_terms
    n = aux.nangles
    if all(x % 2 == 0 for x in e):
        want, got = generic, numerator(element, [x // 2 for x in e])[0]
    else:
        got = numerator(element, list(e))[0]
        wg = tangent_context(element.ring).gens()
        want = got.context().constant(0)
        for ex, c in zip(generic.monoms(), generic.coeffs()):
            term = got.context().constant(c)
            for k in range(n):
                w = wg[k]
                term = term * (2 * w) ** int(ex[k]) * (1 - w * w) ** (e[k] - int(ex[k]))
            for j, x in enumerate(ex[n:]):
                term = term * wg[n + j] ** int(x)
            want = want + term
    if got != want or fourier_terms(element) != terms:
        raise VerificationError(f"the factor map of degrees {e} failed its check", e)


def _apply_map(fmap, ring, Ns):
    """:func:`numerator_normal_factor` of fmpz polynomials ``Ns`` through ``fmap`` (internal)."""
    n = ring.nangles
    index, columns, nrows = fmap.index, fmap.columns, fmap.nrows
    out = []
    for N in Ns:
        monoms, coeffs = N.monoms(), [int(c) for c in N.coeffs()]
        fast = fmap.dense is not None and max(map(abs, coeffs)) * fmap.bound < _INT64_SAFE
        if not ring.variables:
            if fast:
                import numpy as np
                vec = np.zeros(len(columns), dtype=np.int64)
                vec[[index[ex] for ex in monoms]] = coeffs
                acc = (fmap.dense @ vec).tolist()
            else:
                acc = [0] * nrows
                for ex, c in zip(monoms, coeffs):
                    for r, v in columns[index[ex]]:
                        acc[r] += c * v
            out.append(_normal_image(fmap, acc))
            continue
        # one image per monomial in the variables
        place = {}
        slots = [place.setdefault(tuple([int(x) for x in ex[n:]]), len(place)) for ex in monoms]
        if fast:
            import numpy as np
            rhs = np.zeros((len(columns), len(place)), dtype=np.int64)
            rhs[[index[ex[:n]] for ex in monoms], slots] = coeffs
            accs = dict(zip(place, (fmap.dense @ rhs).T.tolist()))
        else:
            accs = {rest: [0] * nrows for rest in place}
            lists = list(accs.values())
            for ex, k, c in zip(monoms, slots, coeffs):
                acc = lists[k]
                for r, v in columns[index[ex[:n]]]:
                    acc[r] += c * v
        out.append(_normal_images(fmap, accs))
    return out


def _normal_image(fmap, acc):
    """``(lam, q, key)`` from the image ``acc`` (rows of ``fmap``) of a factor, no variables (internal).

    ``lam = scale / g`` with ``g`` the gcd of the multiple-angle values, signed
    by the leading one: the normalised values are ``value / g``, and so are the
    canonical form's coefficients.
    """
    ncs = fmap.ncs
    fvals = acc[ncs:]
    g = math.gcd(*fvals)
    lead = next(v for v in fvals if v)
    if lead < 0:
        g = -g
    vctx = fmap.vctx
    terms = {key: vctx.constant(v // g) for key, v in zip(fmap.terms_keys, fvals) if v}
    target = fmap.target
    poly = target.ctx.from_dict({key: v for key, v in zip(fmap.cs_keys, acc) if v})
    return _finish(fmap, poly, g, terms, [r for r in range(len(fvals)) if fvals[r]], 0)


def _normal_images(fmap, accs):
    """:func:`_normal_image` with variables: ``accs`` maps a monomial in them to its image."""
    ncs = fmap.ncs
    g = 0
    lead = None
    for r in range(ncs, fmap.nrows):
        best = None           # the first nonzero row is the leading term; in it, the
        for rest, acc in accs.items():   # coefficient's lex leading monomial (flint's)
            v = acc[r]
            if v:
                g = math.gcd(g, v)
                if lead is None and (best is None or rest > best[0]):
                    best = (rest, v)
        if best is not None:
            lead = best[1]
    if lead < 0:
        g = -g
    vctx = fmap.vctx
    terms = {}
    for r, key in enumerate(fmap.terms_keys, ncs):
        coef = {rest: acc[r] // g for rest, acc in accs.items() if acc[r]}
        if coef:
            terms[key] = vctx.from_dict(coef)
    data = {}
    vdeg = None
    for r, key in enumerate(fmap.cs_keys):
        for rest, acc in accs.items():
            if acc[r]:
                data[key + rest] = acc[r]
                vdeg = rest if vdeg is None else tuple(map(max, vdeg, rest))
    nonzero = [r for r in range(fmap.nrows - ncs) if any(acc[ncs + r] for acc in accs.values())]
    return _finish(fmap, fmap.target.ctx.from_dict(data), g, terms, nonzero, sum(vdeg))


def _finish(fmap, poly, g, terms, nonzero, vdeg):
    """``(lam, q, key)``; ``key`` is ``trigfactor.factoring.factorization._factor_key(q)`` without the text."""
    if g != 1:
        poly = poly / g
    element = fmap.target._element(poly)
    element._fourier = terms
    degs = tuple(map(max, *[fmap.row_abs[r] for r in nonzero])) if len(nonzero) > 1 \
        else fmap.row_abs[nonzero[0]]
    rows = set(nonzero)
    freqs = tuple([fmap.row_freq[r] for r in fmap.row_order if r in rows])
    return flint.fmpq(fmap.scale, g), element, (sum(degs), degs, vdeg, len(terms), freqs)


def from_half_tangent(ring, numerator_expr, exponents):
    """Element ``numerator / prod (1 + t_k**2)**d_k`` of ``ring``.

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> R = TrigRing(["phi"])
    >>> print(R.from_half_tangent("2*t_phi", {"phi": 1}))
    sin(phi)
    """
    from trigfactor.core.cs_form import sympy_to_flint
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
            from trigfactor.core.cs_form import read_polynomial_text
            numerator_expr = read_polynomial_text(numerator_expr.strip() or "0", tctx.names(),
                                                  caret=True, limits=ring.limits)
        N = sympy_to_flint(numerator_expr, tctx, "half-tangent numerator")
    degs = N.degrees()
    for k, a in enumerate(ring.angles):
        if degs[k] > 2 * d[k]:
            raise TrigParseError(
                f"numerator has degree {degs[k]} in t_{a}, more than 2*{d[k]}: not a trig polynomial", N)
    return numerator_to_full_angles(ring, N, tuple(2 * x for x in d))
