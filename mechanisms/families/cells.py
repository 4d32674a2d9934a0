"""Cells of the parameter box cut by critical polynomials: exact, with rational samples.

One parameter: the open box interval cut at the real roots of the critical polynomials
(isolated exactly by sympy's real-root isolation); a rational sample in each open interval,
and each root as its own cell (sampled when it is rational).

Two parameters ``(x, y)``: a cylindrical decomposition.  The projection set in ``x`` is the
leading coefficients and discriminants in ``y`` of the critical polynomials and their
pairwise resultants in ``y`` (and the factors free of ``y``); its real roots cut the
``x``-interval into columns (open intervals and critical values).  Over a rational ``x`` in
a column, the real roots in ``y`` of the critical polynomials cut the ``y``-interval into a
stack: sectors (sampled at simple rationals) and sections (on a root).  A section's sample
is rational when the root is; otherwise, when the curve is of degree 1 in ``x``, a rational
``y`` in the section's range is taken and ``x`` solved for (accepted only when it stays in
the column and on the same root index).  Cells without a rational sample are kept, and
reported as not analysed.

Examples
--------
>>> x = sp.Symbol("x")
>>> [str(c.sample["x"]) for c in cells_1d([x**2 - 2, x - 1], "x", (0, 3))]
['1/2', '1', '4/3', 'None', '2']
>>> y = sp.Symbol("y")   # the line x + y = 3 enters the box (0, 2)**2 at x = 1
>>> cells, xs = cells_2d([x + y - 3], ["x", "y"], {"x": (0, 2), "y": (0, 2)})
>>> xs, len(cells)
([1], 5)
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

__all__ = ["Cell", "cells_1d", "cells_2d", "simplest_between", "locate_cell"]


def simplest_between(lo, hi):
    """The rational with the smallest denominator (then numerator) in the open ``(lo, hi)``.

    Examples
    --------
    >>> simplest_between(sp.Rational(1, 3), sp.Rational(1, 2)), simplest_between(0, 10)
    (2/5, 1)
    """
    lo, hi = sp.Rational(lo), sp.Rational(hi)
    fl = sp.floor(lo)
    if fl + 1 < hi:
        return sp.Integer(fl + 1) if fl + 1 > lo else sp.Integer(fl + 2)
    if lo == fl:                          # lo an integer, hi <= lo + 1
        pass
    a, b = lo - fl, hi - fl               # in [0, 1]
    # Stern-Brocot descent
    pl, ql, pr, qr = 0, 1, 1, 1
    while True:
        pm, qm = pl + pr, ql + qr
        m = sp.Rational(pm, qm)
        if m <= a:
            pl, ql = pm, qm
        elif m >= b:
            pr, qr = pm, qm
        else:
            return fl + m


@dataclass
class Cell:
    """A cell: ``position`` (column index, stack index), dimension, sample or ``None``."""

    position: tuple
    dim: int
    sample: dict
    on: tuple = ()                       # indices of the critical polynomials vanishing
    signs: tuple = ()
    record: dict = field(default=None, repr=False)


def _roots(poly_exprs, var, lo, hi):
    """Sorted distinct real roots in the open (lo, hi): exact (Rational or CRootOf)."""
    v = sp.Symbol(var) if isinstance(var, str) else var
    out = []
    for f in poly_exprs:
        p = sp.Poly(f, v)
        if p.degree() < 1:
            continue
        for r in sp.real_roots(p):
            if lo < r < hi and all(r != q for q in out):
                out.append(r)
    return sorted(out, key=lambda r: sp.Float(r.evalf(40), 40) if not r.is_Rational else r)


def _sorted_exact(roots):
    return sorted(roots, key=lambda r: r if r.is_Rational else sp.Float(r.evalf(50), 50))


def _between(a, b):
    """A simple rational strictly between two exact reals."""
    ia = a if a.is_Rational else sp.Rational(sp.Float(a.evalf(60), 60)) + sp.Rational(1, 10**40)
    ib = b if b.is_Rational else sp.Rational(sp.Float(b.evalf(60), 60)) - sp.Rational(1, 10**40)
    return simplest_between(ia, ib)


def _stack(roots, lo, hi):
    """``[(kind, value or (a, b))]``: sectors and sections from lo to hi."""
    pts = [sp.Rational(lo)] + list(roots) + [sp.Rational(hi)]
    out = []
    for k in range(len(pts) - 1):
        out.append(("sector", (pts[k], pts[k + 1])))
        if k + 1 < len(pts) - 1:
            out.append(("section", pts[k + 1]))
    return out


def cells_1d(critical, name, box):
    """Cells of a 1-parameter box (see the module docstring)."""
    lo, hi = box
    roots = _roots(critical, name, lo, hi)
    out = []
    for j, (kind, val) in enumerate(_stack(roots, lo, hi)):
        if kind == "sector":
            out.append(Cell((0, j), 1, {name: _between(*val)}))
        else:
            out.append(Cell((0, j), 0, {name: val if val.is_Rational else None}))
    return out


def projection_set(critical, x, y, box_y=None):
    """Univariate polynomials in ``x`` whose roots bound the columns.

    With ``box_y = (lo, hi)``, also the curves' traces ``f(x, lo)``, ``f(x, hi)`` on the
    box's edges (where a curve enters or leaves the box).
    """
    X, Y = sp.Symbol(x), sp.Symbol(y)
    out = []
    for f in critical:
        for edge in box_y or ():
            out.append(sp.expand(f.subs(Y, edge)))
    polys = [sp.Poly(f, Y) for f in critical]
    for p, f in zip(polys, critical):
        if p.degree() < 1:
            out.append(f)
            continue
        out.append(p.LC())
        if p.degree() >= 2:
            out.append(sp.discriminant(f, Y))
    for i in range(len(critical)):
        for j in range(i + 1, len(critical)):
            if polys[i].degree() >= 1 and polys[j].degree() >= 1:
                out.append(sp.resultant(critical[i], critical[j], Y))
    res = []
    for f in out:
        f = sp.expand(f)
        if f.free_symbols & {X}:
            for g, _ in sp.factor_list(f, X)[1]:
                if sp.Poly(g, X).degree() >= 1 and all(sp.expand(g - h) != 0 and
                                                       sp.expand(g + h) != 0 for h in res):
                    res.append(g)
    return res


def _stack_at(critical, x, y, x0, box_y):
    Y = sp.Symbol(y)
    fs = [sp.expand(f.subs(sp.Symbol(x), x0)) for f in critical]
    return _roots([f for f in fs if f != 0 and f.free_symbols], Y, *box_y), fs


def cells_2d(critical, names, box):
    """Cells of a 2-parameter box (see the module docstring)."""
    x, y = names
    X, Y = sp.Symbol(x), sp.Symbol(y)
    xs = _roots(projection_set(critical, x, y, box[y]), x, *box[x])
    out = []
    for k, (kind, val) in enumerate(_stack(xs, *box[x])):
        if kind == "sector":
            x0 = _between(*val)
        else:
            x0 = val if val.is_Rational else None
        if x0 is None:                  # an irrational critical x: one unsampled cell
            out.append(Cell((k, 0), 1, {x: None, y: None}))
            continue
        roots, fs = _stack_at(critical, x, y, x0, box[y])
        col_dim = 1 if kind == "sector" else 0
        for j, (sk, sv) in enumerate(_stack(roots, *box[y])):
            if sk == "sector":
                out.append(Cell((k, j), col_dim + 1, {x: x0, y: _between(*sv)}))
                continue
            if sv.is_Rational:
                out.append(Cell((k, j), col_dim, {x: x0, y: sv}))
                continue
            sample = None
            if kind == "sector":
                sample = _rational_on_section(critical, x, y, val, j, sv, box)
            out.append(Cell((k, j), col_dim, sample or {x: None, y: None}))
    return out, xs


def _rational_on_section(critical, x, y, column, j, root, box):
    """A rational point of the j-th stack position over the open column, if one is easy."""
    X, Y = sp.Symbol(x), sp.Symbol(y)
    for f in critical:
        if sp.Poly(f, X).degree() != 1:
            continue
        rv = sp.Float(root.evalf(30), 30)
        for den in (1, 2, 4, 8, 16, 64, 256, 1024):
            y0 = sp.Rational(round(rv * den), den)
            p = sp.Poly(f.subs(Y, y0), X)
            if p.degree() != 1:
                continue
            x0 = -p.nth(0) / p.nth(1)
            if not (column[0] < x0 < column[1]):
                continue
            roots, _ = _stack_at(critical, x, y, x0, box[y])
            if j % 2 == 1 and j // 2 < len(roots) and roots[j // 2] == y0:
                return {x: x0, y: y0}
    return None


def locate_cell(point, names, critical, xs, box):
    """``(column, stack index)`` of a rational point (2 parameters) or ``(0, index)`` (1)."""
    if len(names) == 1:
        (n,) = names
        roots = _roots(critical, n, *box[n])
        return (0, _position(point[n], roots))
    x, y = names
    k = _position(point[x], xs)
    roots, _ = _stack_at(critical, x, y, point[x], box[y])
    return (k, _position(point[y], roots))


def _position(v, roots):
    v = sp.Rational(v)
    for i, r in enumerate(roots):
        if v == r:
            return 2 * i + 1
        if v < r:
            return 2 * i
    return 2 * len(roots)
