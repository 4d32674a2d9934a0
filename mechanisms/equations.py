"""The loop equations as polynomials, for cross-checking in another system.

``mechanisms equations NAME --format F`` prints a linkage's loop equations in the cosines
and sines of its angles (``c_x = cos x``, ``s_x = sin x``) with the circle relations
``c_x**2 + s_x**2 - 1``, ready for Singular, Macaulay2, sympy or as JSON.  The conversion
is sympy's own (``expand_trig``, then the numerator over Q made primitive), independent of
the trigfactor engine, so that the other system checks the engine and not a copy of it.
The ring's variables are ``L`` (the ordinary variables) first, then the angles' ``c, s``
in reverse order: the order in which Singular's ``minAssGTZ`` was fastest on the k-chain
linkages (in the angles' own order it ran past 60 s on three chains).

Examples
--------
>>> from mechanisms.linkages.four_bar import FourBar
>>> print(render(FourBar().build(), "singular"))  # doctest: +NORMALIZE_WHITESPACE
// four-bar (ground=4, crank=2, coupler=4, rocker=2): 1 loop equation in the cosines and
// sines of the angles, with the circle relations
ring r = 0, (c_theta_coupler, s_theta_coupler, c_theta_crank, s_theta_crank), dp;
ideal I =
  c_theta_coupler*c_theta_crank - 2*c_theta_coupler - c_theta_crank + s_theta_coupler*s_theta_crank + 2,
  c_theta_crank^2 + s_theta_crank^2 - 1,
  c_theta_coupler^2 + s_theta_coupler^2 - 1;
"""

from __future__ import annotations

import json

import sympy as sp

from .errors import ParameterError

__all__ = ["FORMATS", "cs_variables", "cs_equations", "render"]

FORMATS = ("singular", "macaulay2", "sympy", "json")


def cs_variables(system):
    """The polynomial ring's variables: the ordinary variables, then ``c_x, s_x`` reversed.

    Examples
    --------
    >>> from mechanisms.linkages.eight_link import EightLink
    >>> cs_variables(EightLink().build())[:5]
    ('L', 'c_psi_b', 's_psi_b', 'c_psi_a', 's_psi_a')
    """
    return tuple(system.variables) + tuple(v for a in reversed(system.angles)
                                           for v in (f"c_{a}", f"s_{a}"))


def cs_equations(system):
    """``(equations, circle relations)`` as sympy polynomials over Z in :func:`cs_variables`.

    Each loop equation is expanded in ``cos``/``sin`` of the single angles
    (``sympy.expand_trig``), written in ``c_x``, ``s_x`` and multiplied by the common
    denominator, the content removed.
    """
    subs = {}
    for a in system.angles:
        x = sp.Symbol(a)
        subs[sp.cos(x)] = sp.Symbol(f"c_{a}")
        subs[sp.sin(x)] = sp.Symbol(f"s_{a}")
    gens = [sp.Symbol(v) for v in cs_variables(system)]
    out = []
    for e in system.equations:
        poly = sp.expand(sp.expand_trig(sp.expand(e))).xreplace(subs)
        num, _ = sp.fraction(sp.together(poly))
        p = sp.Poly(sp.expand(num), *gens, domain="QQ")
        if p.free_symbols_in_domain or not p.as_expr().free_symbols <= set(gens):
            raise ParameterError(f"{system.name}: equation {e} is not a polynomial in the "
                                 "cosines and sines of the angles", piece=e)
        _, p = p.clear_denoms()
        p = p.primitive()[1]
        out.append(p.as_expr())
    circles = [sp.Symbol(f"c_{a}") ** 2 + sp.Symbol(f"s_{a}") ** 2 - 1 for a in system.angles]
    return out, circles


def _m2_names(gens):
    """Variable names without underscores (Macaulay2's subscripts), checked distinct.

    Examples
    --------
    >>> _m2_names(("L", "c_phi_a", "s_phi_a"))
    ('L', 'cphia', 'sphia')
    """
    names = tuple(g.replace("_", "") for g in gens)
    if len(set(names)) != len(names):
        names = tuple(f"{n}{i}" for i, n in enumerate(names))
    return names


def _header(system, n, comment):
    params = ", ".join(f"{k}={v}" for k, v in system.parameters)
    word = "equation" if n == 1 else "equations"
    return (f"{comment} {system.name} ({params}): {n} loop {word} in the cosines and\n"
            f"{comment} sines of the angles, with the circle relations")


def _power(text):
    return text.replace("**", "^")


def render(system, fmt):
    """The loop equations of ``system`` in format ``fmt`` (one of :data:`FORMATS`).

    Raises
    ------
    ParameterError
        For an unknown format.
    """
    if fmt not in FORMATS:
        raise ParameterError(f"unknown format {fmt!r} (formats: {', '.join(FORMATS)})",
                             piece=fmt)
    eqs, circles = cs_equations(system)
    gens = cs_variables(system)
    polys = [sp.sstr(p, order="lex") for p in eqs + circles]
    if fmt == "singular":
        body = ",\n".join(f"  {_power(p)}" for p in polys)
        return (f"{_header(system, len(eqs), '//')}\nring r = 0, ({', '.join(gens)}), dp;\n"
                f"ideal I =\n{body};")
    if fmt == "macaulay2":
        # Macaulay2 reads "c_phi" as a subscript: its names drop the underscores
        names = _m2_names(gens)
        rename = {sp.Symbol(g): sp.Symbol(n) for g, n in zip(gens, names)}
        body = ",\n".join(f"  {_power(sp.sstr(p.xreplace(rename), order='lex'))}"
                           for p in eqs + circles)
        note = ", ".join(f"{n} = {g}" for g, n in zip(gens, names) if g != n)
        return (f"{_header(system, len(eqs), '--')}\n-- variables: {note}\n"
                f"R = QQ[{', '.join(names)}];\nI = ideal(\n{body}\n);")
    if fmt == "sympy":
        lines = [_header(system, len(eqs), "#"), "from sympy import symbols", "",
                 f"{', '.join(gens)} = symbols({' '.join(gens)!r})",
                 "equations = ["] + [f"    {p}," for p in polys[:len(eqs)]] + [
                 "]", "circle_relations = ["] + [f"    {p}," for p in polys[len(eqs):]] + ["]"]
        return "\n".join(lines)
    return json.dumps({
        "mechanism": system.name,
        "parameters": {k: str(v) for k, v in system.parameters},
        "angles": list(system.angles), "variables": list(system.variables),
        "ring_variables": list(gens),
        "trig_equations": [str(e) for e in system.equations],
        "equations": polys[:len(eqs)], "circle_relations": polys[len(eqs):],
        "inequalities": [f"{e} > 0" for e in system.inequalities]}, indent=1)
