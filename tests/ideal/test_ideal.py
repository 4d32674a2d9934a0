"""TrigIdeal: Appendix B and Eq. (1) against Singular, trig generators, certified real solving."""

import math

import mpmath
import pytest
import sympy

from trigfactor import TrigRing
from trigfactor.backends import singular

G = ("72900*cos(phi_a)**4 - 5940*cos(phi_a)**3*cos(psi_a) - 215280*cos(phi_a)**2*cos(psi_a)**2"
     " - 5940*cos(phi_a)*cos(psi_a)**3 + 72900*cos(psi_a)**4 + 63661*cos(phi_a)**2"
     " + 12122*cos(phi_a)*cos(psi_a) + 63661*cos(psi_a)**2 - 57600")
G1 = "135*cos(2*phi_a) + 135*cos(2*psi_a) - 306*cos(phi_a - psi_a) + 295*cos(phi_a + psi_a) - 281"
G2 = "135*cos(2*phi_a) + 135*cos(2*psi_a) + 295*cos(phi_a - psi_a) - 306*cos(phi_a + psi_a) - 281"

needs_singular = pytest.mark.skipif(not singular.available(), reason="Singular is not installed")


@pytest.fixture(scope="module")
def appendix_b():
    R = TrigRing(["phi_a", "psi_a"], cs_names={"phi_a": ("ca", "sa"), "psi_a": ("cb", "sb")})
    return R, R.ideal([G])


def test_appendix_b_two_primes_with_g1_g2(appendix_b):
    R, J = appendix_b
    primes = J.minimal_primes()
    assert len(primes) == 2 and all(P.dimension() == 1 for P in primes)
    gens = sorted(tuple(str(g) for g in P.trig_generators()) for P in primes)
    assert gens == sorted([(G1,), (G2,)])
    for P in primes:
        assert P.contains(R(G)) and P.is_prime()


@needs_singular
def test_appendix_b_bases_equal_singular(appendix_b):
    R, J = appendix_b
    order = ["sa", "ca", "sb", "cb"]
    ours = sorted(sorted(str(g.to_cs()) for g in P.groebner("tdeg", order)) for P in J.minimal_primes())
    text = [str(g.to_cs()) for g in J.groebner()] + ["ca**2 + sa**2 - 1", "cb**2 + sb**2 - 1"]
    theirs = singular.minimal_primes(text, order, method="GTZ")
    # compare as reduced monic grevlex bases, both written by sympy
    syms = sympy.symbols(order)
    norm = lambda ps: sorted(str(sympy.Poly(sympy.sympify(p), *syms).monic().as_expr()) for p in ps)
    assert sorted(norm(b) for b in ours) == sorted(norm(b) for b in theirs)


def _eq1(a1, a2, L1):
    R = TrigRing(["phi_a", "phi_b", "psi_a", "psi_b"], ["L"])
    eqs = [R(f"{a}*cos({x} + {y}) + L*(cos({x}) + cos({y})) + (L**2 - {L1 ** 2})/(2*{a}) + {a}")
           for a in (a1, a2) for x, y in [("phi_a", "phi_b"), ("psi_a", "psi_b")]]
    return R, R.ideal(eqs)


@pytest.mark.parametrize("a1, a2, L1", [(45, 75, 25), (40, 70, 20)])
def test_eq1_six_minimal_primes(a1, a2, L1):
    R, I = _eq1(a1, a2, L1)
    primes = I.minimal_primes()
    assert sorted(P.dimension() for P in primes) == [1, 1, 1, 1, 2, 2]
    two = [P for P in primes if P.dimension() == 2]
    assert sorted(str(P.projection(["L"]).trig_generators()[0]) for P in two) == [f"L + {L1}", f"L - {L1}"]
    assert all(P.contains(f"L - {L1}") or P.contains(f"L + {L1}") for P in two)


def test_real_solutions_certified_digits():
    R = TrigRing(["x"], ["L"])
    sols = R.ideal(["L**2 - 2", "cos(x) - L/2"]).real_solutions([R("L")], digits=30)
    assert len(sols) == 2
    mpmath.mp.dps = 40
    for s in sols:
        assert abs(mpmath.mpf(s.balls["L"].mid().str(35, radius=False)) - mpmath.sqrt(2)) < mpmath.mpf(10) ** -30
        assert abs(abs(s["x"]) - math.pi / 4) < 1e-15


def test_transition_kite_parallelogram_angles():
    """T(2^4): psi_a = -phi_a on g1 = 0 gives phi_a = +-2.5559 and +-0.5856 (the latter has L < 0)."""
    R = TrigRing(["phi_a", "psi_a"])
    kite = ["cos(phi_a) - cos(psi_a)", "sin(phi_a) + sin(psi_a)"]
    sols = R.ideal(kite + [G1]).real_solutions(digits=12)
    phis = sorted(round(s["phi_a"], 4) for s in sols)
    assert phis == [-2.5559, -0.5857, 0.5857, 2.5559]
    for s in sols:
        assert abs(s["psi_a"] + s["phi_a"]) < 1e-12
        # independent check: g1(phi, -phi) = 0 by mpmath at high precision
        mpmath.mp.dps = 30
        f = lambda p: 135 * mpmath.cos(2 * p) * 2 - 306 * mpmath.cos(2 * p) + 295 - 281
        root = mpmath.findroot(f, s["phi_a"])
        assert abs(float(root) - s["phi_a"]) < 1e-12


def test_real_solutions_refuses_positive_dimension():
    R = TrigRing(["x", "y"])
    with pytest.raises(ValueError, match="zero-dimensional"):
        R.ideal(["cos(x) - cos(y)"]).real_solutions()


def test_ideal_operations_agree():
    R = TrigRing(["x", "y"])
    I = R.ideal(["cos(x) - cos(y)"])
    P, Q = I.minimal_primes()
    assert P.intersect(Q) == I            # I is radical here
    assert I.contains("(cos(x) - cos(y))*sin(x)") and not I.contains("sin(x)")
    assert (P + Q).dimension() == 0
    assert I.radical_contains("cos(x) - cos(y)")


# -------------------------------------------- trig_generators against its first algorithm

def _reference_trig_generators(I):
    """The algorithm as first written: a new Gröbner basis of the kept generators per keep."""
    from trigfactor.factoring.factorization import normalize
    from trigfactor.groebner.bases import groebner, reduce
    from trigfactor.ideal.trig_ideal import _order
    ring = I.ring
    if I.is_unit():
        return [ring.one()]
    cands, seen = [], set()
    for p in list(I._basis()) + [g._poly for g in I.generators]:
        t = ring.from_flint(p)
        if t.is_zero:
            continue
        _, t = normalize(t)
        if t not in seen:
            seen.add(t)
            cands.append(t)
    cands.sort(key=lambda t: (len(t.fourier()), sum(t.degrees()), str(t._poly)))
    order = _order(ring, "grevlex", None)
    target, kept = I._basis(), []
    circles = I.circle_relations()
    current = groebner(circles, order)
    for t in cands:
        if not reduce(t._poly, current, order).is_zero():
            kept.append(t)
            current = groebner([k._poly for k in kept] + circles, order)
            if current == target:
                break
    return kept


@pytest.mark.parametrize("seed", range(12))
def test_trig_generators_match_the_reference(seed):
    """Incremental integer bases and the leading-monomial stop give the same generators."""
    import random
    rnd = random.Random(seed)
    R = TrigRing(["x", "y"], ["L"])
    terms = ["cos(x)", "sin(x)", "cos(y)", "sin(y)", "cos(x + y)", "sin(x - y)", "L", "L**2", "1"]
    gens = []
    for _ in range(rnd.randint(1, 3)):
        picked = rnd.sample(terms, rnd.randint(2, 4))
        gens.append(" + ".join(f"({rnd.randint(-3, 3) or 1})*{t}" for t in picked))
    I = R.ideal(gens)
    for P in [I] + list(I.minimal_primes()):
        assert [str(g) for g in P.trig_generators()] == \
            [str(g) for g in _reference_trig_generators(P)]
