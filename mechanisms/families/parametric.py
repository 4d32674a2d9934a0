"""Loop equations with parameters as variables, recovered from a plug-in's ``build``.

A plug-in builds its system at rational parameter values only.  Its equations depend on
the varied parameters rationally (lengths enter polynomially; a plug-in may divide an
equation by a length, as the 8-link divides by ``2 a_j``).  For each equation we find
polynomials ``D(p)`` and ``N_m(p)`` of total degree at most ``d`` (``d = 0, 1, ...``) with
``N_m(p) = c_m(p) D(p)`` for every monomial ``m`` of the cos/sin of the angles and the
variables (the equation written in the normal form ``sin(x)**2 -> 1 - cos(x)**2``, so that
every build is compared in one canonical form), by exact linear algebra over Q on builds at
random rational points of the box.  ``sum_m N_m(p) m`` is then the equation times ``D``.

What this proves: the recovered equations agree with the plug-in's exactly at every
interpolation point and at ``checks`` further random points (a failure is an error).  A
rational dependence of higher degree than ``max_degree`` is reported, never guessed.  Two
rational functions of degree ``<= d`` agreeing on enough points in general position are
equal, so the check is a proof when the plug-in's dependence is rational of degree
``<= d``; the degree bound itself is the heuristic.

Examples
--------
>>> from mechanisms.registry import get_linkage
>>> eqs, den = parametric_equations(get_linkage("four-bar"), ["crank", "coupler"],
...                                 {"ground": 4, "rocker": 3}, {"crank": (1, 6),
...                                 "coupler": (1, 6)})
>>> b, c, x, y = sp.symbols("crank coupler theta_crank theta_coupler")
>>> hand = (b*sp.cos(x) + c*sp.cos(y) - 4)**2 + (b*sp.sin(x) + c*sp.sin(y))**2 - 9
>>> sp.expand(sp.expand_trig(eqs[0] - hand)).subs(sp.sin(x)**2, 1 - sp.cos(x)**2).subs(
...     sp.sin(y)**2, 1 - sp.cos(y)**2).expand()
0
>>> den
[1]
"""

from __future__ import annotations

import itertools
import random

import sympy as sp

from ..errors import AnalysisError, ParameterError

__all__ = ["parametric_equations", "canonical_poly"]


def canonical_poly(expr, angles, variables):
    """``{monomial exponents: Rational}`` of an equation in ``c_a, s_a`` (s_a**2 -> 1 - c_a**2).

    Monomials are over the generators ``c_a, s_a`` of each angle, then the variables.
    """
    cs = {a: (sp.Symbol(f"__c_{a}"), sp.Symbol(f"__s_{a}")) for a in angles}
    subs = {}
    for a in angles:
        t = sp.Symbol(a)
        subs[sp.cos(t)] = cs[a][0]
        subs[sp.sin(t)] = cs[a][1]
    e = sp.expand(sp.expand_trig(expr)).xreplace(subs)
    gens = [g for a in angles for g in cs[a]] + [sp.Symbol(v) for v in variables]
    poly = sp.Poly(e, *gens)
    terms = {}
    for mono, coef in poly.terms():           # s**2 -> 1 - c**2, angle by angle
        parts = [{mono: coef}]
        for i in range(len(angles)):
            nxt = {}
            for m, c in parts[-1].items():
                q, r = divmod(m[2 * i + 1], 2)
                for j in range(q + 1):        # (1 - c**2)**q = sum binom(q, j) (-c**2)**j
                    mm = list(m)
                    mm[2 * i + 1] = r
                    mm[2 * i] += 2 * j
                    mm = tuple(mm)
                    nxt[mm] = nxt.get(mm, 0) + c * sp.binomial(q, j) * (-1) ** j
            parts.append(nxt)
        for m, c in parts[-1].items():
            terms[m] = terms.get(m, 0) + c
    poly = sp.Poly.from_dict({m: c for m, c in terms.items() if c != 0} or {(0,) * len(gens): 0},
                             *gens)
    leftover = poly.free_symbols - set(gens)
    if leftover:
        raise AnalysisError(f"an equation depends on {sorted(map(str, leftover))} beyond the "
                            "angles and variables", piece=expr)
    return dict(poly.terms()), gens, cs


def _param_monomials(n, d):
    return [e for k in range(d + 1) for e in itertools.product(range(k + 1), repeat=n)
            if sum(e) == k]


def _ev(mono, point):
    out = sp.Integer(1)
    for e, v in zip(mono, point):
        out *= v ** e
    return out


def _nullspace(rows, ncols):
    import flint
    if not rows:
        return None
    M = flint.fmpq_mat(len(rows), ncols, [x for r in rows for x in
                                          (flint.fmpq(int(v.p), int(v.q)) for v in r)])
    R, rank = M.rref()
    if rank >= ncols:
        return None
    pivots, k = [], 0
    for i in range(rank):
        while R[i, k] == 0:
            k += 1
        pivots.append(k)
    free = [j for j in range(ncols) if j not in pivots][0]
    vec = [sp.Integer(0)] * ncols
    vec[free] = sp.Integer(1)
    for i, p in enumerate(pivots):
        q = R[i, free]
        vec[p] = -sp.Rational(int(q.p), int(q.q))
    return vec


def parametric_equations(plugin, varied, fixed, box, *, max_degree=4, checks=4, seed=1):
    """The system's equations as sympy expressions in the angles, variables and ``varied``.

    Parameters
    ----------
    plugin : LinkagePlugin
    varied : sequence of str
    fixed : dict
        Values of the other parameters (defaults otherwise).
    box : dict name -> (lo, hi)
        Where the interpolation points are drawn.

    Returns
    -------
    (list of sympy.Expr, list of sympy.Expr)
        The equations times their denominators, and the denominators ``D``.

    Raises
    ------
    AnalysisError
        If no rational dependence of degree ``<= max_degree`` reproduces the builds.
    """
    rng = random.Random(seed)
    names = list(varied)
    pool = []

    def pooled(i):
        while len(pool) <= i:
            pool.append(draw())
        return pool[i]

    syms = [sp.Symbol(n) for n in names]

    def draw():
        return tuple(lo + (hi - lo) * sp.Rational(rng.randint(1, 997), 998)
                     for lo, hi in (box[n] for n in names))

    cache = {}

    def build(point):
        if point not in cache:
            try:
                system = plugin.build(**dict(fixed), **dict(zip(names, point)))
            except ParameterError:
                cache[point] = None
            else:
                polys = [canonical_poly(e, system.angles, system.variables)
                         for e in system.equations]
                cache[point] = (system, polys)
        return cache[point]

    first = None
    for _ in range(200):
        first = build(draw())
        if first is not None:
            break
    if first is None:
        raise ParameterError("classify: the linkage cannot be built anywhere in the box",
                             piece=box)
    system0 = first[0]
    neq = len(system0.equations)
    out, dens = [], []
    for k in range(neq):
        done = None
        for d in range(max_degree + 1):
            pm = _param_monomials(len(names), d)
            pts, rows = [], []
            monos = None
            need = 2 * len(pm) + 4                # points: about twice the unknowns in rows
            tries = 0
            while len(pts) < need and tries < 40 * need:
                p = pooled(tries)
                tries += 1
                b = build(p)
                if b is None:
                    continue
                terms = b[1][k][0]
                if monos is None:
                    monos = sorted(terms)
                for m in terms:
                    if m not in monos:
                        monos.append(m)
                pts.append((p, terms))
            rows = _rows(pts, monos, pm) if monos else []
            vec = _nullspace(rows, len(pm) * (len(monos) + 1)) if monos else None
            if vec is None:
                continue
            D = sum(c * _ev(e, syms) for c, e in zip(vec[:len(pm)], pm))
            if D == 0:
                continue
            N = {m: sum(c * _ev(e, syms) for c, e in zip(vec[len(pm) * (j + 1):
                                                             len(pm) * (j + 2)], pm))
                 for j, m in enumerate(monos)}
            fresh = (pooled(tries + i) for i in itertools.count())  # points not interpolated
            if _verified(N, D, k, build, fresh, syms, checks, len(rows),
                         len(pm) * (len(monos) + 1)):
                done = (N, D, first[1][k][1], first[1][k][2])
                break
        if done is None:
            raise AnalysisError(f"classify: equation {k + 1} of {plugin.name} is not a rational "
                                f"function of degree <= {max_degree} in {', '.join(names)}",
                                piece=k)
        N, D, gens, cs = done
        back = {}
        for a, (c, s) in cs.items():
            back[c], back[s] = sp.cos(sp.Symbol(a)), sp.sin(sp.Symbol(a))
        expr = sum(coef * sp.Mul(*[g ** e for g, e in zip(gens, m)]) for m, coef in N.items())
        expr = sp.expand(expr.xreplace(back))
        # clear the rational coefficients' denominators (the zero set is the same)
        num, _ = sp.fraction(sp.together(expr))
        out.append(sp.expand(num))
        dens.append(sp.factor(D) if D.free_symbols else sp.Integer(1))
    return out, dens


def _rows(pts, monos, pm):
    rows = []
    width = len(pm) * (len(monos) + 1)
    for p, terms in pts:
        vals = [_ev(e, p) for e in pm]
        for j, m in enumerate(monos):
            c = terms.get(m, sp.Integer(0))
            row = [sp.Integer(0)] * width
            for i, v in enumerate(vals):
                row[i] = -c * v                          # - c_m(p) D(p)
                row[len(pm) * (j + 1) + i] = v           # + N_m(p)
            rows.append(row)
    return rows


def _verified(N, D, k, build, fresh, syms, checks, nrows, nunknowns):
    if nrows < nunknowns:
        return False
    ok = 0
    for _, p in zip(range(50 * checks), fresh):
        b = build(p)
        if b is None:
            continue
        terms = b[1][k][0]
        sub = dict(zip(syms, p))
        Dp = D.xreplace(sub)
        if Dp == 0:
            continue
        if set(terms) - set(N):
            return False
        for m, n in N.items():
            if sp.expand(n.xreplace(sub)) != terms.get(m, 0) * Dp:
                return False
        ok += 1
        if ok >= checks:
            return True
    return False
