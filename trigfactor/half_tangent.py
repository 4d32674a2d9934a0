"""The half-tangent representation.

With ``t_k = tan(u_k/2)`` (``u_k`` the ring's angle unit) the circle is
rational over Q: ``c_k = (1 - t_k^2)/(1 + t_k^2)``, ``s_k = 2 t_k/(1 + t_k^2)``.
An element of trig degree ``d_k`` in ``u_k`` is ``N / prod (1 + t_k^2)^d_k``
with ``N`` a polynomial of degree at most ``2 d_k`` in ``t_k``; its degree is
smaller exactly when the element vanishes at ``u_k = pi`` (where the chart
``t_k`` is infinite) to the corresponding order.

The numerator is built natively in flint: every monomial is homogenised to
degree ``d_k`` with a third generator ``h_k``, then one ``compose`` maps
``s -> 2t, c -> 1 - t^2, h -> 1 + t^2``.  The way back uses the half-angle
ring: ``t^j / (1 + t^2)^(e/2)`` is ``sin(u/2)^j cos(u/2)^(e-j)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import flint
import sympy

from .errors import TrigParseError

__all__ = ["HalfTangentForm", "to_half_tangent", "from_half_tangent", "tangent_context",
           "numerator", "numerator_to_half_angles", "numerator_to_full_angles"]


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


def _hom_context(ring):
    def build():
        names = []
        for k in range(ring.nangles):
            names += [f"_s{k}", f"_c{k}", f"_h{k}"]
        names += [f"_v{j}" for j in range(len(ring.variables))]
        hctx = flint.fmpq_mpoly_ctx.get(tuple(names), "lex")
        tctx = tangent_context(ring)
        tg = tctx.gens()
        subs = []
        for k in range(ring.nangles):
            t = tg[k]
            subs += [2 * t, 1 - t * t, 1 + t * t]
        subs += list(tg[ring.nangles:])
        return hctx, subs
    return ring.memo("tangent_hom", build)


def numerator(p, degrees=None):
    """``(N, d)``: the half-tangent numerator of ``p`` as a flint polynomial and the degrees ``d``.

    ``degrees`` may raise the ``d_k`` above the trig degrees (never lower them).
    """
    ring = p.ring
    n = ring.nangles
    tctx = tangent_context(ring)
    terms = [(tuple(map(int, e)), c) for e, c in p._poly.to_dict().items()]
    d = [0] * n
    for e, _ in terms:
        for k in range(n):
            t = e[2 * k] + e[2 * k + 1]
            if t > d[k]:
                d[k] = t
    if degrees is not None:
        for k, x in enumerate(degrees):
            if x < d[k]:
                raise TrigParseError(f"degree {x} below the trig degree {d[k]} of {ring.angles[k]!r}", x)
            d[k] = x
    if not terms:
        return tctx.constant(0), tuple(d)
    if n == 0:
        return tctx.from_dict(dict(terms)), ()
    hctx, subs = _hom_context(ring)
    hom = {}
    for e, coef in terms:
        he = []
        for k in range(n):
            b, a = e[2 * k], e[2 * k + 1]
            he += [b, a, d[k] - a - b]
        he += e[2 * n:]
        hom[tuple(he)] = coef
    return hctx.from_dict(hom).compose(*subs, ctx=tctx), tuple(d)


def to_half_tangent(p, names=None):
    """The :class:`HalfTangentForm` of ``p``; ``names`` maps angles to other ``t`` names."""
    from .cs_form import flint_to_sympy
    ring = p.ring
    N, d = numerator(p)
    t_names = list(default_t_names(ring))
    for k, a in enumerate(ring.angles):
        if names and a in names:
            t_names[k] = names[a]
    expr = flint_to_sympy(N, t_names + list(ring.variables))
    return HalfTangentForm(expr, dict(zip(ring.angles, d)), tuple(t_names))


def numerator_to_half_angles(ring, N, e):
    """``N(t) * prod cos(u_k/2)**e_k`` as a canonical flint polynomial of ``ring.half_angle_ring()``.

    ``N`` is a flint polynomial of :func:`tangent_context`; ``e_k`` must be at
    least the degree of ``N`` in ``t_k``.  The result is homogeneous of degree
    ``e_k`` in ``(cos(u_k/2), sin(u_k/2))``: ``t^j`` becomes ``sin^j cos^(e-j)``.
    """
    half = ring.half_angle_ring()
    n = ring.nangles
    out = {}
    for te, coef in N.to_dict().items():
        he = []
        for k in range(n):
            j = te[k]
            if j > e[k]:
                raise TrigParseError(f"numerator degree {j} in t_{ring.angles[k]} exceeds {e[k]}", N)
            he += [j, e[k] - j]
        he += te[n:]
        out[tuple(he)] = coef
    poly = half.ctx.from_dict(out) if out else half.ctx.constant(0)
    return half.from_flint(poly)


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
    n = ring.nangles
    if any(x % 2 for x in e):
        raise TrigParseError(f"degrees {tuple(e)} are not all even: not a full-angle element", e)
    ectx, subs = _even_context(ring)
    out = {}
    for te, coef in N.to_dict().items():
        he = []
        for k in range(n):
            j = int(te[k])
            if j > e[k]:
                raise TrigParseError(f"numerator degree {j} in t_{ring.angles[k]} exceeds {e[k]}", N)
            b, odd = divmod(j, 2)
            he += [b, e[k] // 2 - b - odd, odd]
        he += te[n:]
        out[tuple(he)] = coef
    poly = ectx.from_dict(out) if out else ectx.constant(0)
    return ring._element(poly.compose(*subs, ctx=ring.ctx))


def from_half_tangent(ring, numerator_expr, exponents):
    """Element ``numerator / prod (1 + t_k**2)**d_k`` of ``ring``.

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> R = TrigRing(["phi"])
    >>> print(R.from_half_tangent("2*t_phi", {"phi": 1}))
    sin(phi)
    """
    from .cs_form import sympy_to_flint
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
            local = {nm: sympy.Symbol(nm) for nm in tctx.names()}
            try:
                numerator_expr = sympy.sympify(numerator_expr, locals=local)
            except Exception as exc:
                raise TrigParseError(f"cannot read {numerator_expr!r}: {exc}", numerator_expr) from None
        N = sympy_to_flint(numerator_expr, tctx, "half-tangent numerator")
    degs = N.degrees()
    for k, a in enumerate(ring.angles):
        if degs[k] > 2 * d[k]:
            raise TrigParseError(
                f"numerator has degree {degs[k]} in t_{a}, more than 2*{d[k]}: not a trig polynomial", N)
    return numerator_to_full_angles(ring, N, tuple(2 * x for x in d))
