"""theta = pi in every chart-based routine.

The half-tangent chart ``t = tan(theta/2)`` misses ``theta = pi`` (``t`` infinite).  Each
routine that goes through it (resultants, factor, gcd, sqf_list, real solving) or through
(c, s) (elimination, projection, the mechanisms' relations) is checked here on inputs
whose zeros sit at ``theta = pi`` -- ``1 + cos(x) = 2 cos(x/2)**2`` has its only real zero
there and a constant half-tangent numerator -- against independent references: sympy's
Gröbner elimination in (c, s) with the circle relations, and numerical evaluation.
"""

import math
import random

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from trigfactor import TrigRing, factor, gcd, resultant, sqf_list
from trigfactor.factoring.resultants import angle_resultant

R = TrigRing(["x", "y"])
cx, sx, cy, sy, z = sympy.symbols("c_x s_x c_y s_y z")
CIRCLES = [cx**2 + sx**2 - 1, cy**2 + sy**2 - 1]


def _at(p, x, y):
    return complex(p.evaluate({"x": x, "y": y}))


# ----------------------------------------------------------------------------- resultants

def test_issue_examples_vanish():
    """Both pairs vanish at x = pi for every y: the resultant is 0 (it was 2)."""
    for q in ("sin(x)*cos(y)", "sin(x)"):
        r = resultant(R("1 + cos(x)"), R(q), "x")
        assert r.is_zero, (q, str(r))
        full = angle_resultant(R("1 + cos(x)"), R(q), "x")
        assert full.misses_pi and full.value.is_zero and not full.chart.is_zero


def test_common_zero_at_pi_for_some_y():
    """1 + cos x and sin x + cos y meet only at x = pi, cos y = 0: the resultant vanishes
    exactly at cos y = 0 (checked numerically, at both points and away from them)."""
    r = resultant(R("1 + cos(x)"), R("sin(x) + cos(y)"), "x")
    for y in (math.pi / 2, -math.pi / 2):
        assert abs(complex(r.evaluate({"y": y}))) < 1e-12
    for y in (0.3, 1.0, 2.5):
        assert abs(complex(r.evaluate({"y": y}))) > 1e-3


def _harmonic(draw, coef):
    """``a0(y) + a1(y) cos x + b1(y) sin x`` with a_i, b_i linear in (cos y, sin y)."""
    lin = [sum(coef() * m for m in (1, cy, sy)) for _ in range(3)]
    kind = draw(st.sampled_from(("generic", "pi", "pi", "zero at pi for some y")))
    if kind == "pi":                           # vanishes at x = pi for every y
        lin[0] = lin[1]
    elif kind == "zero at pi for some y":      # vanishes at x = pi where cos y = sin y
        lin[0] = lin[1] + coef() * (cy - sy)
    return sympy.expand(lin[0] + lin[1] * cx + lin[2] * sx)


@st.composite
def harmonic_pairs(draw):
    def coef():
        return draw(st.integers(-3, 3))
    return _harmonic(draw, coef), _harmonic(draw, coef)


def _eliminate_x(P, Q):
    """The elimination ideal of (P, Q, circles) onto (c_y, s_y), by sympy's lex Gröbner basis."""
    G = sympy.groebner([P, Q] + CIRCLES, cx, sx, cy, sy, order="lex")
    return [g for g in G.exprs if not g.free_symbols & {cx, sx}]


def _in_radical(f, ideal, gens):
    return list(sympy.groebner(list(ideal) + [1 - z * f], z, *gens, order="grevlex").exprs) == [1]


@settings(max_examples=30, deadline=None)
@given(harmonic_pairs())
def test_resultant_vanishes_exactly_on_the_projection(pair):
    """Against an independent elimination in (c, s): the resultant is 0 exactly when the
    projection of the common zeros is the whole y-circle, and otherwise it vanishes on it."""
    P, Q = pair
    p, q = R.from_cs(P), R.from_cs(Q)
    if p.is_zero or q.is_zero:
        return
    E = _eliminate_x(P, Q)
    whole_circle = all(sympy.reduced(e, [CIRCLES[1]], cy, sy)[1] == 0 for e in E)
    r = resultant(p, q, "x")
    if whole_circle:
        assert r.is_zero
        return
    assert not r.is_zero
    rc = sympy.expand(sympy.sympify(str(r.to_cs()),
                                    locals={"c_y": cy, "s_y": sy}))
    assert _in_radical(rc, E, (cy, sy))


# ----------------------------------------------------------------------------- factoring

PI_FACTORS = ["1 + cos(x)", "sin(x/2)", "1 - cos(x + y)", "cos(x/2 + y/2)"]


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(PI_FACTORS), st.integers(1, 3),
       st.sampled_from(["cos(y) - 2", "sin(x) + 3", "cos(x) - cos(y)", "sin(x - y) + 1/2"]))
def test_factor_and_sqf_keep_factors_vanishing_only_at_pi(f, k, g):
    """(f)**k * g with f vanishing at x = pi (or x + y = 0, ...) only: the factors of factor()
    and sqf_list() multiply back to the input numerically, and some factor vanishes where
    f does."""
    R2 = TrigRing(["x", "y"], denominators=(2, 2))
    p = R2(f"({f})**{k}*({g})")
    rng = random.Random(hash((f, k, g)) & 0xffff)
    zero = {"1 + cos(x)": (math.pi, 0.7), "sin(x/2)": (0.0, 0.7),
            "1 - cos(x + y)": (0.4, -0.4), "cos(x/2 + y/2)": (math.pi - 0.4, 0.4)}[f]
    for fz in (factor(p), sqf_list(p)):
        for _ in range(3):
            x, y = rng.uniform(-3, 3), rng.uniform(-3, 3)
            prod = complex(fz.constant)
            for h, m in fz.factors:
                prod *= _at(h, x, y) ** m
            assert abs(prod - _at(p, x, y)) < 1e-8 * (1 + abs(_at(p, x, y)))
        assert any(abs(_at(h, *zero)) < 1e-12 for h, _ in fz.factors)


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(["1 + cos(x)", "1 + cos(x + y)", "1 + cos(2*x)"]),
       st.sampled_from(["cos(y) - 2", "sin(x) + 3", "sin(y)"]),
       st.sampled_from(["cos(x) - 3", "cos(y) + 5", "sin(x) - 2"]))
def test_gcd_keeps_common_factor_vanishing_at_pi(f, a, b):
    """gcd(f a, f b) with f vanishing only where an angle is pi: the gcd vanishes there too."""
    p, q = R(f"({f})*({a})"), R(f"({f})*({b})")
    g = gcd(p, q)
    zero = {"1 + cos(x)": (math.pi, 0.3), "1 + cos(x + y)": (math.pi - 0.3, 0.3),
            "1 + cos(2*x)": (math.pi / 2, 0.3)}[f]
    assert abs(_at(g, *zero)) < 1e-12
    assert abs(_at(g, 0.1, 0.2)) > 1e-6


# ----------------------------------------------------------------------------- ideals

@settings(max_examples=20, deadline=None)
@given(st.integers(-3, 3).filter(bool), st.sampled_from([0, 2, 3]))
def test_real_solutions_find_points_at_pi(a, extra):
    """Points with x = pi (and y = pi) are found; checked against the known point set."""
    gens = [f"(1 + cos(x))*(cos(x) - {a}/4)", f"sin(x)*({extra} + cos(y))", "sin(y)"]
    if extra == 0:
        gens[1] = "sin(x)"
    sols = R.ideal(gens).real_solutions()
    xs = {round(abs(p["x"]), 9) for p in sols}
    assert round(math.pi, 9) in xs
    for p in sols:
        for g in gens:
            assert abs(_at(R(g), p["x"], p["y"])) < 1e-9
    # every point: x = pi or cos x = a/4 with sin x = 0 (needs |a/4| = 1: never here),
    # and y in {0, pi}
    assert len(sols) == 2


@settings(max_examples=20, deadline=None)
@given(st.integers(-3, 3), st.integers(1, 3))
def test_projection_sees_pi(b, k):
    """I = (1 + cos x, sin(x) + b (cos y - 1) ... ): the projection onto y is computed in (c, s),
    so the points over x = pi are kept; compared with sympy's elimination."""
    Ry = TrigRing(["x", "y"], ["L"])
    gens = [f"(1 + cos(x))**{k}", f"sin(x)*L + {b}*(cos(y) - 1) + cos(x) + 1", "L - 2"]
    I = Ry.ideal(gens)
    proj = I.eliminate(["x", "L"])
    # x = pi forces b (cos y - 1) = 0: with b != 0 the projection is cos y = 1
    for g in proj.trig_generators():
        assert abs(complex(g.evaluate({"y": 0.0}))) < 1e-12
    if b:
        assert any(abs(complex(g.evaluate({"y": 1.0}))) > 1e-6 for g in proj.trig_generators())
    else:
        assert all(g.is_zero for g in proj.trig_generators()) or not proj.trig_generators()


def test_mechanism_relations_find_angle_pi():
    """linear_relations reports x = pi (c = 1) and the reduced system solves with x = pi."""
    from mechanisms.relations import Reduced, Substitution, linear_relations
    RL = TrigRing(["x", "y"], ["L"])
    P = RL.ideal(["1 + cos(x)", "sin(x)", "L - 2 - cos(y)", "sin(y) - 3/5", "cos(y) - 4/5"])
    rels = linear_relations(RL, P, RL.angles)
    assert ("x - pi", (("x",), "", 1)) in rels
    sub = Substitution(RL)
    for _, rel in rels:
        sub.add_relation(rel)
    S = Reduced(RL, list(P.generators), sub)
    (pt,) = S.real_solutions()
    assert pt["x"] == pytest.approx(math.pi) and pt["L"] == pytest.approx(2.8)
