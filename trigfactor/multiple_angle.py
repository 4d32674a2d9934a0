"""The multiple-angle (Fourier) representation.

An element is written as ``sum a_m cos(m.u) + b_m sin(m.u)`` over integer
vectors ``m`` whose first nonzero entry is positive, ``u`` the ring's angle
units, the coefficients polynomials in the ordinary variables.

The conversion from the canonical ``(c, s)`` form goes through complex
exponentials without sympy: with ``z_k = exp(i u_k)``, ``c_k = (z_k^2+1)/(2 z_k)``
and ``s_k = (z_k^2-1)/(2 i z_k)``.  Homogenising every monomial to the trig
degree ``d_k`` of its angle (with a third generator ``h_k -> 2 z_k``) turns the
substitution into one flint ``compose`` per parity class of the total
``s``-degree, which fixes the power of ``i``.
"""

from __future__ import annotations

import flint

from .errors import TrigParseError

__all__ = ["fourier_terms", "to_sympy", "from_fourier", "coarsen", "refine", "variable_context"]


def variable_context(ring):
    """flint context of the ring's ordinary variables (possibly with no generators)."""
    return ring.memo("vctx", lambda: flint.fmpq_mpoly_ctx.get(ring.variables, "lex"))


def _contexts(ring):
    def build():
        n = ring.nangles
        hnames, znames = [], []
        for k in range(n):
            hnames += [f"_s{k}", f"_c{k}", f"_h{k}"]
            znames.append(f"_z{k}")
        vnames = [f"_v{j}" for j in range(len(ring.variables))]
        hctx = flint.fmpq_mpoly_ctx.get(tuple(hnames + vnames), "lex")
        zctx = flint.fmpq_mpoly_ctx.get(tuple(znames + vnames), "lex")
        zg = zctx.gens()
        subs = []
        for k in range(n):
            z = zg[k]
            subs += [z * z - 1, z * z + 1, 2 * z]
        subs += list(zg[n:])
        return hctx, zctx, subs
    return ring.memo("fourier_ctx", build)


def _canonical(m):
    """Sign that makes the first nonzero entry of ``m`` positive (0 for m = 0)."""
    for x in m:
        if x:
            return 1 if x > 0 else -1
    return 0


def fourier_terms(p):
    """``{(m, "cos"|"sin"): coefficient}`` of ``p`` (see :meth:`TrigPoly.fourier`)."""
    ring = p.ring
    n = ring.nangles
    nv = len(ring.variables)
    vctx = variable_context(ring)
    raw = p._poly.to_dict()
    if not raw:
        return {}
    if n == 0:
        return {((), "cos"): vctx.from_dict(raw)}
    terms = {tuple(map(int, e)): c for e, c in raw.items()}
    d = [0] * n
    for e in terms:
        for k in range(n):
            t = e[2 * k] + e[2 * k + 1]
            if t > d[k]:
                d[k] = t
    hctx, zctx, subs = _contexts(ring)
    classes = [{}, {}, {}, {}]
    for e, coef in terms.items():
        he = []
        sdeg = 0
        for k in range(n):
            b, a = e[2 * k], e[2 * k + 1]
            sdeg += b
            he += [b, a, d[k] - a - b]
        he += e[2 * n:]
        classes[sdeg % 4][tuple(he)] = coef
    parts = [hctx.from_dict(cl).compose(*subs, ctx=zctx) if cl else zctx.constant(0) for cl in classes]
    real = parts[0] - parts[2]
    imag = parts[3] - parts[1]
    scale = flint.fmpq(1, 2 ** sum(d))
    grouped = {}
    for which, poly in (("cos", real), ("sin", imag)):
        for e, coef in poly.to_dict().items():
            e = tuple(map(int, e))
            m = tuple(e[k] - d[k] for k in range(n))
            sign = _canonical(m)
            if sign < 0:
                continue  # the conjugate term m -> -m carries the same information
            if sign == 0:
                if which == "sin":
                    continue
                factor = scale
            else:
                factor = 2 * scale if which == "cos" else -2 * scale
            grouped.setdefault((m, which), {})[tuple(e[n:])] = coef * factor
    out = {}
    for key in sorted(grouped, key=_term_key, reverse=True):
        out[key] = vctx.from_dict(grouped[key]) if nv else vctx.constant(grouped[key][()])
    return out


def _term_key(key):
    m, which = key
    return (sum(abs(x) for x in m), m, which == "cos")


def _coefficient_to_sympy(coef, ring):
    import sympy
    syms = [sympy.Symbol(v) for v in ring.variables]
    out = sympy.Integer(0)
    for e, c in coef.to_dict().items():
        term = sympy.Rational(int(c.p), int(c.q))
        for s, k in zip(syms, e):
            if k:
                term *= s ** k
        out += term
    return out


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
    """``(cos(n*u_k), sin(n*u_k))`` as canonical flint polynomials, ``n >= 0``."""
    table = _power_table(ring)
    key = (k, n)
    if key in table:
        return table[key]
    ctx = ring.ctx
    if n == 0:
        val = (ctx.constant(1), ctx.constant(0))
    else:
        gens = ctx.gens()
        s, c = gens[2 * k], gens[2 * k + 1]
        cp, sp = _cis(ring, k, n - 1)
        val = (ring._reduce(cp * c - sp * s), ring._reduce(sp * c + cp * s))
    table[key] = val
    return val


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
    from .element import _as_fmpq
    ctx = ring.ctx
    q = _as_fmpq(coef)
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
