"""Shortcuts of TrigIdeal against the slow routes: reflections, peers, minimal bases, degrees."""

import random

import flint
import pytest

from trigfactor import TrigRing
from trigfactor.groebner.bases import MonomialOrder, groebner
from trigfactor.ideal.trig_ideal import TrigIdeal, _substituted
from trigfactor.groebner.membership import IntegerGrevlex
from trigfactor.groebner.reflections import reflect, reflection_between


@pytest.fixture(scope="module")
def eq1():
    """The minimal primes of the 8-link's Eq. (1) (curves related by reflections)."""
    from mechanisms.registry import get_linkage
    s = get_linkage("eight-link").build()
    R = TrigRing(list(s.angles), variables=list(s.variables))
    return R, list(R.ideal([R.parse(e) for e in s.equations]).minimal_primes())


def _fresh(R, P):
    return TrigIdeal(R, list(P.generators), _basis=list(P._basis()), _prime=True)


def test_mirrored_trig_generators_and_projections_match_slow_route(eq1):
    R, primes = eq1
    fast = [_fresh(R, P) for P in primes]
    slow = [_fresh(R, P) for P in primes]
    related = 0
    for k, P in enumerate(fast):
        related += P.reflection_of(fast[:k]) is not None
        assert [str(g) for g in P.trig_generators()] == [str(g) for g in slow[k].trig_generators()]
    assert related >= 3                # the L -> -L pair and two phi-reflected curves
    plane = ["phi_a", "psi_a"]
    for P, Q in zip(fast, slow):
        if P.dimension() != 1:
            continue
        fp, sp_ = P.projection(plane), Q.projection(plane)
        assert [str(g) for g in fp.generators] == [str(g) for g in sp_.generators]
        assert [str(g) for g in fp.trig_generators()] == [str(g) for g in sp_.trig_generators()]
        assert P.projection(plane) is fp                  # per-object memo


def test_peer_choice_over_a_permutation(eq1):
    R, primes = eq1
    fast = [_fresh(R, P) for P in primes]
    for k, P in enumerate(fast):
        P._peers = tuple(fast[:k])                      # peers only: no reflections
        slow = _fresh(R, primes[k])
        assert [str(g) for g in P.trig_generators()] == [str(g) for g in slow.trig_generators()]


def test_projection_basis_is_the_groebner_basis(eq1):
    R, primes = eq1
    for P in primes:
        for names in (["phi_a", "psi_a"], ["psi_a", "psi_b", "L"], ["L"], ["phi_b"]):
            Pp = _fresh(R, P).projection(names)
            again = TrigIdeal(Pp.ring, list(Pp.generators))
            assert Pp._basis() == again._basis()


def test_projection_with_substituted_binomials_is_the_plain_elimination(eq1):
    """Projections that first replace eliminated generators by their linear binomials of
    the basis (``c_psi_b -> c_phi_a`` on a curve): the reduced elimination basis of the
    unsubstituted generators, element for element, for every set of kept names."""
    import itertools

    from trigfactor.groebner.ideal_ops import eliminate
    R, primes = eq1
    names = list(R.angles) + list(R.variables)
    substituted = 0
    for P in primes:
        for k in (1, 2, 3):
            for keep in itertools.combinations(names, k):
                Pp = _fresh(R, P).projection(list(keep))
                drop = [g for a, (c, s) in zip(R.angles, R.cs_pairs) if a not in keep
                        for g in (s, c)] + [v for v in R.variables if v not in keep]
                plain = eliminate(P.flint_generators(), drop, R.ctx)
                kept = [i for i, n in enumerate(R.generator_names) if n in Pp.ring.generator_names]
                assert [{tuple(e[i] for i in kept): c for e, c in g.to_dict().items()}
                        for g in plain] == [g.to_dict() for g in Pp._basis()]
                substituted += _substituted(P._basis(), drop, R.ctx) is not None
    assert substituted > 20          # the curves' binomials were used


def _random_ideal(rng, R):
    terms = []
    for _ in range(3):
        m = [rng.randint(-2, 2) for _ in R.angles]
        f = rng.choice(["cos", "sin"])
        arg = " + ".join(f"{c}*{a}" for c, a in zip(m, R.angles))
        terms.append(f"{rng.randint(-3, 3)}*{f}({arg}) + {rng.randint(-3, 3)}*L")
    return R.ideal([terms[0] + " + " + terms[1], terms[2] + " - 1"])


def test_reflection_of_random_ideals():
    rng = random.Random(5)
    R = TrigRing(["x", "y"], ["L"])
    names = R.generator_names
    for _ in range(12):
        I = _random_ideal(rng, R)
        if I.is_unit():
            continue
        flips = sorted(rng.sample([names.index("s_x"), names.index("s_y"), names.index("L")],
                                  rng.randint(1, 2)))
        image = TrigIdeal(R, [R.from_flint(reflect(g.poly, flips)) for g in I.generators])
        found = image.reflection_of([I])
        assert found is not None and found[0] is I
        # the reflected basis (reused through the mirror) is the computed one
        fresh = TrigIdeal(R, list(image.generators))
        assert image._basis() == fresh._basis()
        assert [str(g) for g in image.trig_generators()] == [str(g) for g in fresh.trig_generators()]


def test_reflection_between_rejects_other_ratios():
    ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    x, y = ctx.gens()
    assert reflection_between([x * y + x], [x * y + 2 * x], [0, 1]) is None   # not +-1 ratios
    assert reflection_between([x * y + 1], [x * y - 1], [0, 1]) == (0,)        # -1 * (-xy + 1)
    assert reflection_between([x * y + x + 1], [x * y - x + 1], [1]) is None   # needs x negated
    assert reflection_between([x * y + x], [-x * y + x], [0, 1]) == (1,)
    assert reflection_between([x], [x, y], [0]) is None


def test_minimal_extension_matches_reduced():
    rng = random.Random(3)
    names = ("s", "c", "t", "d", "L")
    ctx = flint.fmpq_mpoly_ctx.get(names, "lex")
    s, c, t, d, L = ctx.gens()
    work = IntegerGrevlex(names)
    circles = [work.integral(g) for g in groebner([s**2 + c**2 - 1, t**2 + d**2 - 1],
                                                 MonomialOrder.grevlex(list(names)))]
    for _ in range(10):
        basis_r = basis_m = circles
        for _ in range(3):
            w = work.integral(rng.randint(1, 3) * s * d - rng.randint(-2, 2) * c * L
                              + rng.randint(-3, 3) * t + L**2 - rng.randint(0, 4))
            basis_r = work.extend(basis_r, w)
            basis_m = work.extend(basis_m, w, reduced=False)
            if basis_r is None or basis_m is None:
                break
            assert work.leading_monomials(basis_r) == work.leading_monomials(basis_m)
            assert len(basis_m) == len(basis_r)
            assert all(work.contains(basis_m, g) for g in basis_r)
            assert all(work.contains(basis_r, g) for g in basis_m)


def test_degrees_match_the_term_loop():
    rng = random.Random(1)
    R = TrigRing(["a", "b", "c"], ["L"])
    for _ in range(300):
        terms = []
        for _ in range(rng.randint(1, 5)):
            m = [rng.randint(-3, 3) for _ in range(3)]
            f = rng.choice(["cos", "sin"])
            terms.append(f"{rng.randint(-5, 5)}*L**{rng.randint(0, 2)}*{f}({m[0]}*a + {m[1]}*b + {m[2]}*c)")
        p = R(" + ".join(terms))
        if p.is_zero:
            continue
        monoms = p.poly.monoms()
        assert p.degrees() == tuple(int(max(e[2 * k] + e[2 * k + 1] for e in monoms))
                                    for k in range(3))


def test_shared_normalisation_gives_the_unshared_generators(eq1):
    R, primes = eq1
    assert len({id(P._normal) for P in primes}) == 1      # one table for the decomposition
    for P in primes:
        assert [str(g) for g in P.trig_generators()] == [str(g) for g in _fresh(R, P).trig_generators()]


def test_reduce_matches_the_engine_and_known_remainders(eq1):
    """TrigIdeal.reduce (a basis kept in FLINT's integers) against the engine's reduction,
    and against remainders known by construction: ``g*h + c`` with ``g`` in the ideal."""
    from fractions import Fraction

    from trigfactor.groebner.reduction import reduce
    R, primes = eq1
    rng = random.Random(3)
    pool = [R(t) for t in ("L", "cos(phi_a)", "sin(psi_b) - L/3", "cos(phi_a - psi_a)", "7/5")]
    for P in primes:
        gens = list(P.generators)
        order = MonomialOrder.grevlex(list(R.generator_names))
        for _ in range(6):
            q = rng.choice(pool) * rng.choice(pool + gens) + rng.choice(pool)
            assert P.reduce(q) == R.from_flint(reduce(q._poly, P._basis(), order))
            c = Fraction(rng.randint(-9, 9), rng.randint(1, 9))
            assert P.reduce(rng.choice(gens) * rng.choice(pool) + R.constant(c)) == R.constant(c)
        assert P.reduce(R.constant(0)).is_zero and P.reduce(R.constant(2)) == R.constant(2)


def test_constant_modulo_against_known_constants_and_the_engine(eq1):
    """constant_modulo: ``g*h + c`` (``g`` in the ideal) gives ``c``; on the 8-link's primes
    it is a constant exactly when the engine's normal form is; hand-derived values."""
    from fractions import Fraction

    from trigfactor.groebner.reduction import reduce
    R, primes = eq1
    rng = random.Random(5)
    pool = [R(t) for t in ("L", "cos(phi_a)", "sin(psi_b) - L/3", "cos(phi_a - psi_a)", "7/5")]
    order = MonomialOrder.grevlex(list(R.generator_names))
    for P in primes:
        gens = list(P.generators)
        for _ in range(6):
            c = Fraction(rng.randint(-9, 9), rng.randint(1, 9))
            assert P.constant_modulo(rng.choice(gens) * rng.choice(pool) + R.constant(c)) == c
            q = rng.choice(pool) * rng.choice(pool + gens) + rng.choice(pool)
            nf = reduce(q._poly, P._basis(), order)
            want = None if not nf.is_constant() else (
                Fraction(0) if nf.is_zero() else Fraction(int(nf.leading_coefficient().p),
                                                          int(nf.leading_coefficient().q)))
            assert P.constant_modulo(q) == want
    # L = -25 and L = 25 on the double parallelograms (the paper's L1 = 25)
    assert sorted(P.constant_modulo("L") for P in primes if P.dimension() == 2) == [-25, 25]
    S = TrigRing(["x"], ["L"])
    Q = S.ideal(["2*cos(x) - 1", "L - 3"])
    assert Q.constant_modulo("L*cos(x)") == Fraction(3, 2)
    assert Q.constant_modulo("sin(x)**2") == Fraction(3, 4)
    assert Q.constant_modulo("sin(x)") is None            # sin(x) = +-sqrt(3)/2
    assert S.ideal(["1"]).constant_modulo("sin(x)") == 0


def test_reflected_normal_forms_are_the_converted_ones(eq1):
    """A mirrored ideal's normalised candidates (from its mirror's, no Fourier conversion)
    against the conversion itself: the same element, the same multiple-angle terms in order."""
    from trigfactor.core.multiple_angle import fourier_terms
    from trigfactor.factoring.factorization import normalize
    R, primes = eq1
    fresh = [_fresh(R, P) for P in primes]
    used = 0
    for k, P in enumerate(fresh):
        P.reflection_of(fresh[:k])
        P.trig_generators()
        if P._mirror is None:
            continue
        for g in P._basis():
            t = R.from_flint(g)
            if t.is_zero:
                continue
            mine = P._reflected_normal(t)
            if mine is None:
                continue
            used += 1
            ref = normalize(t)[1]
            assert mine._poly == ref._poly
            assert list(mine.fourier().items()) == list(fourier_terms(ref).items())
    assert used >= 10          # the phi- and the L-reflected curves
