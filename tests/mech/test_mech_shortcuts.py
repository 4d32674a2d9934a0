"""Faster numeric and exact helpers of the analysis against the routes they replaced."""

import itertools
import math
import random
from fractions import Fraction

import numpy as np
import pytest

import mechanisms.characteristics as ch
from mechanisms import numerics, relations
from mechanisms.registry import get_linkage
from trigfactor import TrigRing

# -- the previous (point-by-point) characteristics, kept as references -------------------

def _ref_scale(positions):
    return max([1.0] + [float(np.hypot(*p)) for p in positions.values()])


def _ref_chain_shape(positions, chain, rtol=1e-7):
    p1, p2, p3, p4 = (np.asarray(positions[n], float) for n in chain)
    tol = rtol * _ref_scale(positions)
    sides = [p2 - p1, p3 - p2, p4 - p3, p1 - p4]
    cross = lambda u, v: u[0] * v[1] - u[1] * v[0]
    lengths = [np.hypot(*s) for s in sides]
    collinear = all(abs(cross(sides[0], s)) < tol * max(1.0, lengths[0]) for s in sides[1:])
    if collinear and min(lengths) > tol:
        return "folded"
    if np.hypot(*(p1 - p2 + p3 - p4)) < tol:
        return "parallelogram"
    equal = abs(lengths[0] - lengths[2]) < tol and abs(lengths[1] - lengths[3]) < tol
    if equal and abs(cross(p3 - p1, p4 - p2)) < tol * _ref_scale(positions):
        return "anti-parallelogram"
    return "general"


def _ref_find_symmetries(system, positions, rtol=1e-7):
    if len(system.frame_points) < 2:
        return {}
    o, x = (positions[n] for n in system.frame_points[:2])
    if np.hypot(*(x - o)) < rtol * _ref_scale(positions):
        return {}
    names = [p for p, _ in system.points]
    arr = np.array([positions[n] for n in names])
    tol = rtol * _ref_scale(positions)
    link_sets = {frozenset(pts) for _, pts in system.links}
    out = {}
    for kind in ch.SYMMETRY_KINDS:
        m, v = ch._isometry(kind, o, x)
        m = np.array(m, float)
        images = arr @ m.T + np.array(v, float)
        cands = [list(np.nonzero(np.hypot(*(arr - img).T) < tol)[0]) for img in images]
        perm = ch._match(names, cands, link_sets)
        if perm is not None:
            out[kind] = perm
    return out


def _ref_coincident(system, positions, rtol=1e-7):
    names = [p for p, _ in system.points]
    tol = rtol * _ref_scale(positions)
    return [(a, b) for a, b in itertools.combinations(names, 2)
            if np.hypot(*(positions[a] - positions[b])) < tol]


def _configurations(system, rng, count=150):
    """Random configurations, and special ones (angles 0, pi, +-pi/2, equal angles)."""
    n, nv = len(system.angles), len(system.variables)
    out = []
    for _ in range(count):
        angles = rng.choice([rng.uniform(-math.pi, math.pi) for _ in range(n)],
                            size=n) if rng.random() < 0.3 else rng.uniform(-math.pi, math.pi, n)
        if rng.random() < 0.4:
            angles = rng.choice([0.0, math.pi, math.pi / 2, -math.pi / 2], size=n)
        out.append(np.concatenate([angles, rng.uniform(0.5, 120.0, nv)]))
    return out


@pytest.mark.parametrize("name", ["eight-link", "four-bar", "rr-parallelogram",
                                  "eight-link-triangular"])
def test_characteristics_match_the_point_by_point_route(name):
    system = get_linkage(name).build()
    rng = np.random.default_rng(4)
    for x in _configurations(system, rng):
        pos = system.positions(x)
        for rtol in (1e-7, 1e-2):
            assert ch._scale(pos) == _ref_scale(pos)
            for c in ch.four_bar_loops(system):
                assert ch.chain_shape(pos, c, rtol) == _ref_chain_shape(pos, c, rtol)
            assert ch.find_symmetries(system, pos, rtol) == _ref_find_symmetries(system, pos, rtol)
            assert ch.coincident_pairs(system, pos, rtol) == _ref_coincident(system, pos, rtol)


def test_wrap_angles_matches_isclose():
    rng = np.random.default_rng(0)
    x = np.concatenate([rng.uniform(-20, 20, 5000), -math.pi + rng.uniform(-3e-12, 3e-12, 5000),
                        [math.pi, -math.pi, 3 * math.pi, -1e-13 - math.pi]])
    y = np.array(x, float)
    a = np.mod(y + math.pi, 2 * math.pi) - math.pi
    ref = np.where(np.isclose(a, -math.pi, rtol=0, atol=1e-12), math.pi, a)
    np.testing.assert_array_equal(numerics.wrap_angles(x, len(x)), ref)


def test_monomial_table_columns_are_those_of_to_dict():
    R = TrigRing(["a", "b"], ["L"])
    polys = [R(f"{k}*L*cos(a + b) + sin(a)*L**2/{k + 1} - cos(2*b) + {k}") for k in range(1, 5)]
    table = numerics._MonomialTable([p.poly for p in polys], len(R.generator_names))
    index = {}
    for p in polys:
        for e in p.poly.to_dict():
            index.setdefault(tuple(int(k) for k in e), len(index))
    assert [tuple(r) for r in table.exponents.tolist()] == list(index)


def test_unit_powers_and_images_match_ring_arithmetic():
    R2 = TrigRing(["x", "y"], ["L"])
    rng = random.Random(2)
    for _ in range(30):
        form = {b: rng.choice([-2, -1, 1, 2, 3]) for b in rng.sample(["x", "y"], rng.randint(0, 2))}
        z = (R2.one(), R2.zero())
        for b, e in form.items():
            w = (R2.cos(b), R2.sin(b) if e > 0 else -R2.sin(b))
            for _ in range(abs(e)):
                z = (z[0] * w[0] - z[1] * w[1], z[0] * w[1] + z[1] * w[0])
        C, S = relations._unit_power(R2, form)
        assert (C, S) == (z[0].poly, z[1].poly)


def test_circle_point_products_match_the_general_formula():
    pts = [(Fraction(1), Fraction(0)), (Fraction(-1), Fraction(0)), (Fraction(3, 5), Fraction(4, 5)),
           (Fraction(0), Fraction(1)), (Fraction(-5, 13), Fraction(-12, 13))]
    general = lambda z, w: (z[0] * w[0] - z[1] * w[1], z[0] * w[1] + z[1] * w[0])
    for z, w in itertools.product(pts, repeat=2):
        assert relations._mul(z, w) == general(z, w)
    for z in pts:
        for k in range(-4, 5):
            zz, kk = (z[0], -z[1]) if k < 0 else z, abs(k)
            ref = (Fraction(1), Fraction(0))
            for _ in range(kk):
                ref = general(ref, zz)
            assert relations._power(z, k) == ref
