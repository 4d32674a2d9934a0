"""Real solving's shortcuts against the slow routes: multiplication maps, shared roots."""

import random

import flint

from trigfactor import TrigRing
from trigfactor.ideal import solve
from trigfactor.groebner.fglm import multiplication_maps, standard_monomials
from trigfactor.groebner.bases import MonomialOrder


def _zero_dimensional(rng, R):
    while True:
        gens = [f"{rng.randint(1, 4)}*cos(x) - {rng.randint(-3, 3)}*sin(y) + L - {rng.randint(-2, 2)}",
                f"{rng.randint(1, 3)}*sin(x)*cos(y) + {rng.randint(-2, 2)}*L**2 - 1",
                f"L**2 - {rng.randint(1, 9)}*cos(y) - {rng.randint(0, 3)}"]
        I = R.ideal(gens)
        if I.dimension() == 0:
            return I


def test_reduced_multiplication_maps_match_division():
    rng = random.Random(7)
    R = TrigRing(["x", "y"], ["L"])
    names = tuple(R.generator_names)
    order = MonomialOrder.grevlex(list(names))
    key = order.sort_key(names)
    for _ in range(8):
        basis = _zero_dimensional(rng, R)._basis()
        std = standard_monomials([max(g.monoms(), key=key) for g in basis], len(names))
        fast = solve._reduced_multiplication_maps(basis, key, std)
        assert fast is not None
        assert fast == multiplication_maps(basis, order, R.ctx, std)


def test_reduced_multiplication_maps_refuse_a_basis_that_is_not_reduced():
    ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    x, y = ctx.gens()
    key = MonomialOrder.grevlex(["x", "y"]).sort_key(("x", "y"))
    # both lead with y^2 (grevlex): not a reduced basis
    basis = [x - y - y**2 + 1, y**2 - 1]
    std = standard_monomials([(1, 0), (0, 2)], 2)
    assert solve._reduced_multiplication_maps(basis, key, std) is None


def test_shared_roots_give_the_same_points():
    rng = random.Random(11)
    R = TrigRing(["x", "y"], ["L"])
    names = list(R.generator_names)
    for _ in range(6):
        I = _zero_dimensional(rng, R)
        for q, sols in solve._prime_shapes(I, random.Random(20230415)):
            with flint.ctx.workprec(solve._start_precision(10)):
                roots = solve._real_roots(q)
            assert len(roots) == len(solve._real_roots(q))      # the count at 53 bits
            for k in range(len(roots)):
                a = solve._refine_point(q, k, sols, [], 10, True, names, R.nangles, roots=roots)
                b = solve._refine_point(q, k, sols, [], 10, True, names, R.nangles)
                assert {n: (v.mid().str(30), v.rad().str(5)) for n, v in a.items()} == \
                    {n: (v.mid().str(30), v.rad().str(5)) for n, v in b.items()}
