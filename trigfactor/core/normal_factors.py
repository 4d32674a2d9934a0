"""Normalised trig factors from half-tangent numerators: the way back for a factorization.

A factorization factors the half-tangent numerator ``N(t)`` of an element
(:mod:`trigfactor.core.half_tangent`); each factor becomes the trig polynomial
``lam * N(t) prod cos(u_k/2)**e_k``, normalised (integer multiple-angle coefficients
with gcd 1, leading term positive) and built with its multiple-angle terms.  The
rewriting is linear in the coefficients of ``N``: once factors of the same degrees
recur it is applied as one memoised integer matrix product (:func:`_factor_map`),
otherwise by one homogeneous rewriting and two composes.
"""

from __future__ import annotations

import itertools
import math

import flint

from trigfactor.core.half_tangent import (_full_element, _half_element, _numerator_poly,
                                          _series_terms, numerator, numerator_element_fourier,
                                          tangent_context)
from trigfactor.core.multiple_angle import fourier_terms, variable_context
from trigfactor.core.ring import TrigRing
from trigfactor.errors import VerificationError

__all__ = ["numerator_normal_factor", "numerator_normal_factors"]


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
    element = _full_element(ring, poly, terms) if full else _half_element(ring, poly, terms)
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
    element = fmap.target._element(poly, terms)
    degs = tuple(map(max, *[fmap.row_abs[r] for r in nonzero])) if len(nonzero) > 1 \
        else fmap.row_abs[nonzero[0]]
    rows = set(nonzero)
    freqs = tuple([fmap.row_freq[r] for r in fmap.row_order if r in rows])
    return flint.fmpq(fmap.scale, g), element, (sum(degs), degs, vdeg, len(terms), freqs)
