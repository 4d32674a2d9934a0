"""Fibre methods of the decomposition engine: prime certificates by one fibre
(``decompose_certify``), curves from their fibres and Hilbert degrees (``decompose_curves``),
and saturation by a linear form (``ideal_ops._saturate_linear``).

References: Singular's ``minAssGTZ`` (an ideal is prime iff it is its only minimal prime),
hand-derived primality (``x^2 = a u, y^2 = b u`` is prime iff ``b / a`` is not a square),
the elimination-order saturation, and Singular on the paper's Eq. (1) decomposed with every
fibre product split.
"""

import json
from fractions import Fraction
from pathlib import Path

import flint
import pytest
from hypothesis import given, settings, strategies as st

from ideal_helpers import from_text, needs_singular, same, text
from trigfactor import TrigRing
from trigfactor.backends import singular
from trigfactor.factoring.circles import circle_factor_ideals
from trigfactor.decompose.blocks import blocks_minimal_primes
from trigfactor.decompose.dispatch import minimal_primes
from trigfactor.decompose.certify import certify_prime, field_by_fiber, zero_dim_data
from trigfactor.decompose.curves import curve_from_fibers, degree
from trigfactor.groebner.ideal_ops import (_extended, _saturate_linear, block_order, contains_all, gb,
                                      intersect, to_context, working_context)
from trigfactor.groebner.bases import groebner

DATA = Path(__file__).resolve().parents[1] / "data"


# --------------------------------------------------------------------------- certificates

def _family():
    """Prime and non-prime ideals in x, y, z, u: curves, surfaces, unions, embedded points."""
    ctx = working_context(["x", "y", "z", "u"])
    x, y, z, u = ctx.gens()
    cubic = gb([y - x**2, z - x**3], ctx)                          # twisted cubic x u-free: prime
    out = {
        "twisted cubic": cubic,
        "cubic and a line": intersect(cubic, gb([x - 1, y - 2], ctx), ctx),
        "x^2 - 2u^2 (two planes over Q(sqrt 2))": gb([x**2 - 2 * u**2], ctx),
        "x^2 - 2u (prime)": gb([x**2 - 2 * u, y - z * u], ctx),
        "sqrt 2 and sqrt 3 over Q(u)": gb([x**2 - 2 * u, y**2 - 3 * u, z - u], ctx),
        "sqrt 2 twice": gb([x**2 - 2 * u, y**2 - 8 * u, z - u], ctx),
        "embedded point": gb([x * y, x**2, z - u], ctx),
        "a point": gb([x - 1, y**3 - 2, z - y, u + 1], ctx),
        "two conjugate points": gb([x**2 - 2, y - x, z, u], ctx),
        "conic times line": gb([(x**2 + y**2 - u) * (x - z), z * u - 1], ctx),
        "radical curve of degree 4": gb([x**2 + y**2 - 1, z**2 + u**2 - 1, x * z - y * u - 1 / flint.fmpq(2)], ctx),
    }
    return ctx, out


@needs_singular
def test_certify_prime_agrees_with_singular():
    ctx, fam = _family()
    names = list(ctx.names())
    for label, G in fam.items():
        ref = singular.minimal_primes([text(p) for p in G], names, "GTZ", timeout=60)
        prime = len(ref) == 1 and same(from_text(ref[0], names), G, ctx)
        assert certify_prime(G, ctx) == prime, label


@settings(max_examples=25, deadline=None)
@given(a=st.integers(-6, 6).filter(bool), b=st.integers(-6, 6).filter(bool))
def test_certificate_of_two_square_roots(a, b):
    """``<x^2 - a u, y^2 - b u>`` over ``Q(u)``: a field iff ``b / a`` is not a square."""
    ctx = working_context(["x", "y", "u"])
    x, y, u = ctx.gens()
    G = gb([x**2 - a * u, y**2 - b * u], ctx)
    r = Fraction(b, a)
    square = r > 0 and all(int(v ** 0.5 + 0.5) ** 2 == v for v in (r.numerator, r.denominator))
    B, _, D, hs = zero_dim_data(G, ctx, (2,))
    assert D == 4
    if field_by_fiber(B, ctx, (2,), D, hs):
        assert not square                       # a fibre proof is never wrong
    assert certify_prime(G, ctx) == (not square)


def test_skew_component_of_the_triangular_8link_is_certified():
    """The component whose certificate by minimal polynomials did not finish in 40 min
    (no variable primitive over Q(L), D = 8); with a point added it is not prime."""
    r = json.loads((DATA / "triangular_skew.json").read_text())
    ctx = working_context(r["names"])
    G = [ctx.from_dict({tuple(e): flint.fmpq(*map(int, c.split("/"))) for e, c in p})
         for p in r["basis"]]
    assert certify_prime(G, ctx)
    B, _, D, _ = zero_dim_data(G, ctx, (4,))
    assert D == 8
    # the union with a rational point off the curve
    point = [g - v for g, v in zip(ctx.gens(), (1, 2, 3, 4, 5))]
    assert not contains_all(G, point, ctx)
    assert not certify_prime(intersect(G, gb(point, ctx), ctx), ctx)


# --------------------------------------------------------------------------- saturation

def _saturate_by_elimination(basis, h, ctx):
    big, (y,) = _extended(ctx, ["_y"])
    yv = big.gens()[0]
    polys = [to_context(p, big) for p in basis] + [1 - yv * to_context(h, big)]
    G = groebner(polys, block_order([[y], list(ctx.names())]))
    return [to_context(g, ctx) for g in G if g.degrees()[0] == 0]


_terms = st.lists(st.tuples(st.integers(-3, 3), st.integers(0, 2), st.integers(0, 2),
                            st.integers(0, 1)), min_size=1, max_size=3)


@settings(max_examples=40, deadline=None)
@given(polys=st.lists(_terms, min_size=1, max_size=3),
       lin=st.tuples(st.integers(-2, 2), st.integers(-2, 2), st.integers(-2, 2),
                     st.integers(-2, 2)).filter(lambda t: any(t[:3])),
       times=st.integers(0, 2))
def test_linear_saturation_equals_elimination(polys, lin, times):
    ctx = working_context(["a", "b", "c"])
    a, b, c = ctx.gens()
    h = lin[0] * a + lin[1] * b + lin[2] * c + lin[3]
    gens = []
    for terms in polys:
        p = sum((k * a**i * b**j * c**m for k, i, j, m in terms), ctx.from_dict({}))
        gens.append(p * h**times + (a * b - 1 if len(gens) == 2 else 0))
    gens = [g for g in gens if not g.is_zero()]
    if not gens:
        return
    G = gb(gens, ctx)
    assert same(_saturate_linear(G, h, ctx), gb(_saturate_by_elimination(G, h, ctx), ctx), ctx)


# --------------------------------------------------------------------------- curves, degrees

def test_degrees_by_hand():
    ctx = working_context(["x", "y", "z"])
    x, y, z = ctx.gens()
    assert degree(gb([y - x**2, z - x**3], ctx), ctx) == (3, 1)       # twisted cubic
    assert degree(gb([x**2, y], ctx), ctx) == (2, 1)                   # a double line
    assert degree(gb([x * y * z - 1], ctx), ctx) == (3, 2)             # a cubic surface
    assert degree(gb([x - 1, y - 2, z - 3], ctx), ctx) == (1, 0)


def test_curve_from_fibers_only_with_one_curve():
    ctx = working_context(["x", "y", "z"])
    x, y, z = ctx.gens()
    P = gb([y**2 - x**3 - x, z - x * y + 1], ctx)
    C = curve_from_fibers(intersect(P, gb([x - 2, y - 5, z - 7], ctx), ctx), ctx)
    assert C is not None and same(C, P, ctx) and certify_prime(C, ctx)
    # a second curve: no candidate, or one that is not prime
    two = intersect(P, gb([x - y, z], ctx), ctx)
    C2 = curve_from_fibers(two, ctx)
    assert C2 is None or not certify_prime(C2, ctx)
    # a double line: the fibres are not reduced, and neither is the candidate
    C3 = curve_from_fibers(gb([x**2, y - z], ctx), ctx)
    assert C3 is None or not certify_prime(C3, ctx)


@needs_singular
@pytest.mark.parametrize("params", [(45, 75, 25), (40, 70, 20)])
def test_eq1_with_every_fiber_product_split_matches_singular(params):
    """No graphs and no direct budget: the fibre products are split by the resultant and
    their curves come from fibres; the primes are Singular's."""
    a1, a2, L1 = params
    R = TrigRing(["phi_a", "phi_b", "psi_a", "psi_b"], ["L"])
    eqs = [R(f"{a}*cos({x} + {y}) + L*(cos({x}) + cos({y})) + (L**2 - {L1 ** 2})/(2*{a}) + {a}")
           for a in (a1, a2) for x, y in [("phi_a", "phi_b"), ("psi_a", "psi_b")]]
    I = R.ideal(eqs)
    gens, circles, ctx = I.flint_generators(), I.circles(), R.ctx
    w = working_context(ctx.names())
    pairs = [(w.names().index(c), w.names().index(s)) for c, s in circles]
    stats = {}
    found = blocks_minimal_primes(w, pairs, [to_context(p, w) for p in gens], stats=stats,
                                  decompose=minimal_primes, circle_factors=circle_factor_ideals,
                                  fiber_budget=0, graphs=False)
    assert stats["fiber_splits"] >= 1 and stats.get("fiber_curves", 0) >= 1
    names = list(ctx.names())
    pair_names = [n for cs in circles for n in cs]
    order = [n for n in names if n not in pair_names] + pair_names
    ref = singular.minimal_primes([text(p) for p in gens], order, "GTZ", timeout=120)
    assert len(found) == len(ref) == 6
    left = [from_text(P, names) for P in ref]
    for comp in found:
        hits = [k for k, Q in enumerate(left) if same(comp["basis"], Q, w)]
        assert len(hits) == 1
        left.pop(hits[0])
