"""The multiple-angle (Fourier) representation.

An element is written as ``sum a_m cos(m.u) + b_m sin(m.u)`` over integer
vectors ``m`` whose first nonzero entry is positive, ``u`` the ring's angle
units, the coefficients polynomials in the ordinary variables.

The conversion from the canonical ``(c, s)`` form goes through complex
exponentials without sympy: with ``z_k = exp(i u_k)``, ``c_k = (z_k^2+1)/(2 z_k)``
and ``s_k = -i (z_k^2-1)/(2 z_k)``.  Homogenising every monomial to the trig
degree ``d_k`` of its angle (with a third generator ``h_k -> 2 z_k``) and
letting one more generator ``I`` stand for ``i`` turns the substitution into
one flint ``compose`` followed by one division by ``I^2 + 1``; the terms free
of ``I`` are the cosine part, those with ``I`` the sine part.
"""

from __future__ import annotations

import flint

from trigfactor.core.scalars import as_fmpq
from trigfactor.errors import TrigParseError

__all__ = ["fourier_terms", "to_sympy", "from_fourier", "coarsen", "refine", "variable_context", "term_key"]


def variable_context(ring):
    """flint context of the ring's ordinary variables (possibly with no generators)."""
    return ring.memo("vctx", lambda: flint.fmpq_mpoly_ctx.get(ring.variables, "lex"))


def series_context(ring):
    """``(zctx, I^2 + 1)``: flint context ``(z_1..z_n, variables, I)`` of Fourier series (internal).

    ``z_k = exp(i u_k)`` and ``I`` stands for the imaginary unit; lex order with
    the ``z`` first, so the terms of a series come in decreasing lex order of
    their frequencies.
    """
    def build():
        names = [f"_z{k}" for k in range(ring.nangles)]
        names += [f"_v{j}" for j in range(len(ring.variables))]
        zctx = flint.fmpq_mpoly_ctx.get(tuple(names + ["_I"]), "lex")
        unit = zctx.gens()[-1]
        return zctx, unit * unit + 1
    return ring.memo("series_ctx", build)


def _contexts(ring):
    def build():
        n = ring.nangles
        hnames = []
        for k in range(n):
            hnames += [f"_s{k}", f"_c{k}", f"_h{k}"]
        vnames = [f"_v{j}" for j in range(len(ring.variables))]
        hctx = flint.fmpq_mpoly_ctx.get(tuple(hnames + vnames), "lex")
        zctx, _ = series_context(ring)
        zg = zctx.gens()
        unit = zg[-1]
        subs = []
        for k in range(n):
            z = zg[k]
            subs += [-unit * (z * z - 1), z * z + 1, 2 * z]
        subs += list(zg[n:-1])
        return hctx, subs
    return ring.memo("fourier_hom_ctx", build)


def _exponents(poly):
    """Exponent vectors of a flint polynomial as tuples of Python ints (faster than ``to_dict``)."""
    return [tuple(map(int, e)) for e in poly.monoms()]


def trig_degrees(ring, poly):
    """Trig degree of each angle of a canonical form (internal; ``poly`` nonzero).

    In the canonical form ``s_k`` has degree at most one, so the degree in
    angle ``k`` -- the largest ``deg(s_k) + deg(c_k)`` of a term -- is
    ``max(deg_c(poly), 1 + deg_c(d poly / d s_k))``: flint calls, no loop over
    the terms.
    """
    degs = poly.degrees()
    out = []
    for k in range(ring.nangles):
        d = int(degs[2 * k + 1])
        if degs[2 * k]:
            d = max(d, 1 + int(poly.derivative(2 * k).degrees()[2 * k + 1]))
        out.append(d)
    return out


def homogenised(ring, poly, d, coeffs=None):
    """``{(b_1, a_1, d_1-a_1-b_1, ..., variables): coefficient}`` of a canonical form (internal).

    Every term ``s^b c^a`` is homogenised to degree ``d_k`` in each angle with a
    third exponent; per-angle tables (memoised) are indexed by flint's
    exponents directly.  ``coeffs`` replaces ``poly.coeffs()`` (the integer
    coefficients of a scaled copy, say), in the same order.
    """
    n = ring.nangles
    key = ("hom_tables", tuple(d))
    tables = ring.memo(key, lambda: [
        [[(b, a, dk - a - b) for a in range(dk + 1)] for b in (0, 1)] for dk in d])
    monoms = poly.monoms()
    if coeffs is None:
        coeffs = poly.coeffs()
    n2 = 2 * n
    if ring.variables:
        rests = [tuple(map(int, e[n2:])) for e in monoms]
    else:
        rests = [()] * len(monoms)
    hom = {}
    if n == 1:
        (t0,) = tables
        for e, rest, coef in zip(monoms, rests, coeffs):
            hom[t0[e[0]][e[1]] + rest] = coef
    elif n == 2:
        t0, t1 = tables
        for e, rest, coef in zip(monoms, rests, coeffs):
            hom[t0[e[0]][e[1]] + t1[e[2]][e[3]] + rest] = coef
    elif n == 3:
        t0, t1, t2 = tables
        for e, rest, coef in zip(monoms, rests, coeffs):
            hom[t0[e[0]][e[1]] + t1[e[2]][e[3]] + t2[e[4]][e[5]] + rest] = coef
    else:
        for e, rest, coef in zip(monoms, rests, coeffs):
            he = ()
            for k in range(n):
                he += tables[k][e[2 * k]][e[2 * k + 1]]
            hom[he + rest] = coef
    return hom


def fourier_terms(p):
    """``{(m, "cos"|"sin"): coefficient}`` of ``p`` (see :meth:`TrigPoly.fourier`)."""
    ring = p.ring
    n = ring.nangles
    poly = p._poly
    vctx = variable_context(ring)
    if poly.is_zero():
        return {}
    if n == 0:
        return {((), "cos"): vctx.from_dict(poly.to_dict())}
    d = trig_degrees(ring, poly)
    hctx, subs = _contexts(ring)
    series = hctx.from_dict(homogenised(ring, poly, d)).compose(*subs, ctx=series_context(ring)[0])
    return collect_fourier(ring, series, d, 1, flint.fmpq(1, 2 ** sum(d)))


def collect_fourier(ring, series, shift, step, scale, normalise=False):
    """Fourier terms of the real trig polynomial ``scale * series`` (internal).

    ``series`` is a flint polynomial of :func:`series_context` of any degree in
    ``I``; it is reduced by ``I^2 + 1`` here, and is then ``R + I*Q`` with the
    exponent ``K`` of ``z`` the frequency ``m = step*K - shift`` in the ring's
    angle units.  A real function's series is conjugate-symmetric, so only
    canonical ``m`` are read: the cosine coefficient is ``2*scale*R_K``
    (``scale*R_K`` at ``m = 0``), the sine coefficient ``-2*scale*Q_K``.
    Returns the dict of :func:`fourier_terms`, sorted the same way; with
    ``normalise``, ``(terms, lam)`` where ``lam`` makes the terms integer with
    gcd 1 and a positive leading term (``terms`` are then those of ``lam`` times
    the series, see :func:`trigfactor.factoring.factorization.normalize`).
    """
    n = ring.nangles
    nv = len(ring.variables)
    vctx = variable_context(ring)
    if series.degrees()[-1] >= 2:
        series = series % series_context(ring)[1]
    factors = (2 * scale, -2 * scale)
    grouped = {}
    rng = range(n)
    # Terms come in decreasing lex order of (z, variables, I) and m is
    # increasing in z, so the canonical terms are a prefix: stop at the first
    # m < 0 (its conjugate -m, already read, carries the same information).
    for e, coef in zip(series.monoms(), series.coeffs()):
        m = tuple([step * int(e[k]) - shift[k] for k in rng])
        for x in m:
            if x:
                break
        else:
            x = 0
        if x < 0:
            break
        is_sin = int(e[-1])
        if x == 0:
            if is_sin:
                continue
            value = coef * scale
        else:
            value = coef * factors[is_sin]
        key = (m, "sin" if is_sin else "cos")
        if nv:
            grouped.setdefault(key, {})[tuple(map(int, e[n:-1]))] = value
        else:
            grouped[key] = value
    keys = sorted(grouped, key=term_key, reverse=True)
    lam = None
    if normalise and keys:
        lam = _normaliser(grouped, keys[0], nv)
        factor = flint.fmpq(lam.numerator, lam.denominator)
        if nv:
            grouped = {k: {e: c * factor for e, c in v.items()} for k, v in grouped.items()}
        else:
            grouped = {k: v * factor for k, v in grouped.items()}
    out = {}
    for key in keys:
        out[key] = vctx.from_dict(grouped[key]) if nv else vctx.constant(grouped[key])
    return (out, lam) if normalise else out


def _normaliser(grouped, lead, nv):
    """``lam`` making the (rational) values of ``grouped`` integers with gcd 1, the lead positive."""
    import math
    from fractions import Fraction
    num, den = 0, 1
    for value in grouped.values():
        for c in (value.values() if nv else (value,)):
            num = math.gcd(num, int(c.p))
            q = int(c.q)
            if q != 1:
                den = den * q // math.gcd(den, q)
    lam = Fraction(den, num)
    first = grouped[lead]
    if nv:
        first = first[max(first)]         # flint's (lex) leading monomial of the coefficient
    return -lam if first < 0 else lam


def term_key(key):
    """Sort key of a multiple-angle term ``(m, "cos"|"sin")``: :meth:`TrigPoly.fourier
    <trigfactor.TrigPoly.fourier>` lists its terms by this key, largest first.

    >>> sorted([((1, 0), "sin"), ((0, 0), "cos"), ((1, 0), "cos"), ((1, -1), "cos")],
    ...        key=term_key, reverse=True)[0]
    ((1, -1), 'cos')
    """
    m, which = key
    return (sum(map(abs, m)), m, which == "cos")


def _coefficient_to_sympy(coef, ring):
    import sympy
    syms = [sympy.Symbol(v) for v in ring.variables]
    terms = []
    # one Add at the end: adding term by term is quadratic in sympy
    for e, c in zip(coef.monoms(), coef.coeffs()):
        factors = [s ** int(k) for s, k in zip(syms, e) if k]
        terms.append(sympy.Mul(sympy.Rational(int(c.p), int(c.q)), *factors))
    return sympy.Add(*terms)


def angle_argument(ring, m):
    """sympy expression of ``m . u`` in the ring's angle symbols (units included)."""
    import sympy
    return sympy.Add(*[sympy.Rational(mk, dk) * sympy.Symbol(a)
                       for mk, dk, a in zip(m, ring.denominators, ring.angles) if mk])


def to_sympy(p):
    """The multiple-angle form of ``p`` as a sympy expression."""
    import sympy
    ring = p.ring
    out = []
    for (m, which), coef in p.fourier().items():
        c = _coefficient_to_sympy(coef, ring)
        if not any(m):
            out.append(c)
            continue
        arg = angle_argument(ring, m)
        out.append(c * (sympy.cos(arg) if which == "cos" else sympy.sin(arg)))
    return sympy.Add(*out)


def _power_table(ring):
    """Memo of ``(cos(n u_k), sin(n u_k))`` canonical forms, built by the addition theorem."""
    return ring.memo("cis_powers", dict)


def _cis(ring, k, n):
    """``(cos(n*u_k), sin(n*u_k))`` as canonical flint polynomials, ``n >= 0``.

    Built up from the largest memoised multiple below ``n`` by the addition
    theorem, in a loop (a recursion would stop at Python's recursion limit
    near ``n = 1000``).
    """
    table = _power_table(ring)
    key = (k, n)
    if key in table:
        return table[key]
    ctx = ring.ctx
    if (k, 0) not in table:
        table[(k, 0)] = (ctx.constant(1), ctx.constant(0))
    j = n
    while (k, j) not in table:
        j -= 1
    gens = ctx.gens()
    s, c = gens[2 * k], gens[2 * k + 1]
    cp, sp = table[(k, j)]
    for i in range(j + 1, n + 1):
        cp, sp = ring._reduce(cp * c - sp * s), ring._reduce(sp * c + cp * s)
        table[(k, i)] = (cp, sp)
    return table[key]


def cis(ring, m):
    """``(cos(m.u), sin(m.u))`` as canonical flint polynomials of ``ring``."""
    ctx = ring.ctx
    re, im = ctx.constant(1), ctx.constant(0)
    for k, mk in enumerate(m):
        if not mk:
            continue
        cr, ci = _cis(ring, k, abs(mk))
        if mk < 0:
            ci = -ci
        re, im = ring._reduce(re * cr - im * ci), ring._reduce(re * ci + im * cr)
    return re, im


def _embed_coefficient(ring, coef):
    """A coefficient (rational, flint poly in the variables, or sympy) as a flint poly of ``ring.ctx``."""
    ctx = ring.ctx
    q = as_fmpq(coef)
    if q is not None:
        return ctx.constant(q)
    if isinstance(coef, flint.fmpq_mpoly):
        n2 = 2 * ring.nangles
        out = {}
        for e, c in coef.to_dict().items():
            out[(0,) * n2 + tuple(e)] = c
        return ctx.from_dict(out) if out else ctx.constant(0)
    poly = ring.parse(coef)
    if poly.ring.nangles and any(poly.degrees()):
        raise TrigParseError(f"coefficient {coef} depends on an angle", coef)
    return poly._poly


def from_fourier(ring, terms):
    """Element of ``ring`` from ``{(m, "cos"|"sin"): coefficient}``.

    ``m`` may be any integer vector (not only canonical ones).
    """
    acc = ring.ctx.constant(0)
    for (m, which), coef in terms.items():
        m = tuple(int(x) for x in m)
        if len(m) != ring.nangles:
            raise TrigParseError(f"frequency vector {m} has {len(m)} entries for {ring.nangles} angles", m)
        if which not in ("cos", "sin"):
            raise TrigParseError(f"term kind must be 'cos' or 'sin', not {which!r}", which)
        re, im = cis(ring, m)
        basis = re if which == "cos" else im
        acc = acc + ring._reduce(basis * _embed_coefficient(ring, coef))
    return ring._element(acc)


def coarsen(p, target):
    """``p`` (in a ring with finer angle units) as an element of ``target``.

    Raises :class:`TrigParseError` when ``p`` does not lie in ``target``.
    """
    src = p.ring
    ratios = []
    for a, d_src, d_tgt in zip(src.angles, src.denominators, target.denominators):
        if d_src % d_tgt:
            raise TrigParseError(f"angle unit of {a!r} in {target!r} is not a multiple of the one in {src!r}")
        ratios.append(d_src // d_tgt)
    terms = {}
    for (m, which), coef in p.fourier().items():
        if any(mk % r for mk, r in zip(m, ratios)):
            raise TrigParseError(
                f"{which}({angle_argument(src, m)}) has no expression in the angle units of {target!r}", m)
        terms[(tuple(mk // r for mk, r in zip(m, ratios)), which)] = coef
    return from_fourier(target, terms)


def refine(p, target):
    """``p`` as an element of ``target``, a ring whose angle units divide those of ``p.ring``."""
    src = p.ring
    ctx = target.ctx
    gens = []
    for k, (a, d_src, d_tgt) in enumerate(zip(src.angles, src.denominators, target.denominators)):
        if d_tgt % d_src:
            raise TrigParseError(f"angle unit of {a!r} in {target!r} does not divide the one in {src!r}")
        cos_r, sin_r = _cis(target, k, d_tgt // d_src)
        gens += [sin_r, cos_r]
    gens += list(ctx.gens()[2 * target.nangles:])
    return target.from_flint(p._poly.compose(*gens, ctx=ctx))
