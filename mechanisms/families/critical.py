"""The critical locus: polynomials in the varied parameters off which the structure is locally
constant (see ``docs/families.md`` for what is proven and what is not).

The loop equations with the varied parameters as ring variables
(:func:`~mechanisms.families.parametric.parametric_equations`) are split into blocks of
equations sharing angles (the 8-link's two chains share only ``L``).  Each block is
decomposed over ``Q[parameters, coordinates]`` by the engine's ``minimal_primes``; then,
by elimination onto the parameters (``TrigIdeal.projection``):

``exceptional``
    a component whose projection onto the parameters is not the whole plane lives only
    over its projection (the 8-link chain with ``a1 = a2``): every factor is critical.
``singular``
    for each dominant component ``P`` of codimension ``c`` in its block's coordinates,
    ``P`` plus the ``c x c`` minors of the Jacobian of its generators: where its fibres are
    singular (the real discriminant: real branches join or vanish, as at the four-bar's
    change points ``s + l = p + q``).
``meet``
    ``P_i + P_j`` for two dominant components of a block: where they meet, if only over a
    curve.
``inequality``
    ``P + (g)`` for each inequality ``g > 0`` of the system (``L > 0``): where real points
    may cross its boundary.
``leading coefficient``
    the leading coefficients in the parameters of the reduced Gröbner basis of each
    dominant component for a block order (coordinates >> parameters): that basis is a
    Gröbner basis over ``Q(parameters)``, and it specialises to one at every parameter
    point where no leading coefficient vanishes.
``denominator``
    the denominators the plug-in divided its equations by.

Every nonzero polynomial found is factored over Q; the critical set is the set of distinct
irreducible factors (up to sign).  (:func:`~mechanisms.families.classify.classify` sets
apart those of one sign on the whole box.)  For the four-bar the leading coefficients add
``crank`` and ``coupler`` (a link of length zero) to the change-point lines.

Examples
--------
>>> import sympy as sp
>>> b, c, x, y = sp.symbols("crank coupler theta_crank theta_coupler")
>>> F = (b*sp.cos(x) + c*sp.cos(y) - 4)**2 + (b*sp.sin(x) + c*sp.sin(y))**2 - 9
>>> crit = critical_polynomials([sp.expand(F)], ["theta_crank", "theta_coupler"], [], [],
...                             ["crank", "coupler"], [1])
>>> sorted(str(f) for f, _ in crit)   # doctest: +NORMALIZE_WHITESPACE
['-coupler + crank + 1', '-coupler + crank + 7', '-coupler + crank - 1',
 '-coupler + crank - 7', 'coupler', 'coupler + crank + 1', 'coupler + crank + 7',
 'coupler + crank - 1', 'coupler + crank - 7', 'crank']
"""

from __future__ import annotations

import itertools

import sympy as sp

__all__ = ["critical_polynomials", "normal_factor"]


def normal_factor(f, names):
    """A factor with a positive leading coefficient (for de-duplication up to sign)."""
    p = sp.Poly(f, *[sp.Symbol(n) for n in names])
    if p.LC() < 0:
        p = -p
    return p.as_expr()


def _factors(expr, names, reason, out):
    if expr == 0 or not (sp.sympify(expr, strict=True).free_symbols & {sp.Symbol(n) for n in names}):
        return
    _, facs = sp.factor_list(sp.expand(expr), *[sp.Symbol(n) for n in names])
    for f, _ in facs:
        if sp.Poly(f, *[sp.Symbol(n) for n in names]).total_degree() < 1:
            continue
        key = normal_factor(f, names)
        out.setdefault(key, [])
        if reason not in out[key]:
            out[key].append(reason)


def _diff(expr, name):
    return sp.diff(expr, sp.Symbol(name))


def _leading_coefficients(ring, P, params):
    """Leading coefficients (in the parameters) of P's basis for coordinates >> parameters."""
    from trigfactor import MonomialOrder
    names = list(ring.generator_names)
    xs = [n for n in names if n not in params]
    order = MonomialOrder.block([xs, list(params)])
    xi = [names.index(n) for n in xs]
    pi = [names.index(n) for n in params]
    psyms = [sp.Symbol(n) for n in params]
    out = []
    for g in P.groebner(order, names):
        terms = {}
        for exps, coef in g.poly.to_dict().items():
            xe = tuple(int(exps[i]) for i in xi)
            mono = sp.Mul(*[s ** int(exps[i]) for s, i in zip(psyms, pi)])
            terms[xe] = terms.get(xe, 0) + sp.Rational(int(coef.p), int(coef.q)) * mono
        # grevlex on the coordinates' part: total degree, then the smallest last exponent
        lead = max(terms, key=lambda e: (sum(e), tuple(-v for v in reversed(e))))
        out.append(sp.expand(terms[lead]))
    return out


def critical_polynomials(equations, angles, variables, inequalities, params, denominators,
                         *, timeout=None, progress=None):
    """``[(factor, [reasons])]``: the critical polynomials in ``params``.

    Parameters
    ----------
    equations : list of sympy.Expr
        In the angles (through cos/sin), the variables and the parameters.
    angles, variables : list of str
        Coordinates.
    inequalities : list of sympy.Expr
        ``g > 0`` on admissible configurations.
    params : list of str
        The varied parameters (ring variables here).
    denominators : list of sympy.Expr
    """
    import trigfactor as tf
    from trigfactor import angle_blocks
    say = progress or (lambda msg: None)
    out = {}
    for d in denominators:
        _factors(d, params, "denominator", out)
    ring = tf.TrigRing(list(angles), variables=list(variables) + list(params))
    polys = ring.parse_all(equations)
    ineqs = ring.parse_all(inequalities) if inequalities else []
    blocks = angle_blocks([{a for a in angles if p.degree(a) > 0} for p in polys])
    for bk, idx in enumerate(blocks):
        gens = [polys[i] for i in idx]
        b_angles = [a for a in angles if any(g.degree(a) > 0 for g in gens)]
        b_vars = [v for v in variables if any(g.degree(v) > 0 for g in gens)]
        coords = b_angles + b_vars
        say(f"block {bk + 1}/{len(blocks)}: equations {[i + 1 for i in idx]} in "
            f"{', '.join(coords)}; decomposing over Q[{', '.join(params)}]")
        primes = ring.ideal(gens).minimal_primes(timeout=timeout)
        dominant = []
        for k, P in enumerate(primes):
            proj = P.projection(list(params))
            pg = [g.to_sympy() for g in proj.trig_generators()]
            if any(g != 0 for g in pg):
                for g in pg:
                    _factors(g, params, f"exceptional component (block {bk + 1})", out)
                continue
            dominant.append(P)
            for lc in _leading_coefficients(ring, P, params):
                _factors(lc, params, f"leading coefficient over Q(params) (block {bk + 1})",
                         out)
            dof = P.dimension() - len(params) - (len(angles) + len(variables) - len(coords))
            codim = len(coords) - dof
            pgens = [g.to_sympy() for g in P.trig_generators()]
            if codim <= 0:
                continue
            jac = [[_diff(g, c) for c in coords] for g in pgens]
            minors = []
            for rows in itertools.combinations(range(len(pgens)), codim):
                for cols in itertools.combinations(range(len(coords)), codim):
                    m = sp.Matrix([[jac[r][c] for c in cols] for r in rows]).det()
                    m = sp.expand(m)
                    if m != 0:
                        minors.append(m)
            if minors:
                sing = (P + ring.parse_all(minors)).projection(list(params))
                for g in sing.trig_generators():
                    _factors(g.to_sympy(), params, f"singular fibres (block {bk + 1})", out)
            for g in ineqs:
                if any(g.degree(c) > 0 for c in coords):
                    cut = (P + [g]).projection(list(params))
                    for h in cut.trig_generators():
                        _factors(h.to_sympy(), params, f"inequality {g} = 0 (block {bk + 1})",
                                 out)
        for P, Q in itertools.combinations(dominant, 2):
            meet = (P + Q).projection(list(params))
            for g in meet.trig_generators():
                _factors(g.to_sympy(), params, f"components meet (block {bk + 1})", out)
    return sorted(out.items(), key=lambda kv: (sp.Poly(kv[0], *[sp.Symbol(n) for n in params])
                                               .total_degree(), str(kv[0])))
