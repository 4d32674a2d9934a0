"""The 8-link: equations derived from the geometry, checked against the paper's numbers.

Independent of the engine: sympy for the algebra, numpy for the numbers.  The seed text of
the paper lost its minus signs; every sign asserted here is derived from the geometry.
"""

import math

import numpy as np
import pytest
import sympy as sp

from mechanisms.errors import ParameterError
from mechanisms.linkages.eight_link import COORDINATES, EightLink, eight_link_linkage, paper_equations
from mechanisms.numerics import instantaneous_dof, max_residual

PA, PB, QA, QB, L = sp.symbols(COORDINATES)
CA, CB = sp.symbols("c_a c_b")


def geometric_points(a1, a2, L1):
    """Joint positions written directly from the paper's angle definitions."""
    ua = lambda t: (-sp.cos(t), sp.sin(t))       # from the negative x-axis, clockwise
    ub = lambda t: (sp.cos(t), sp.sin(t))        # from the positive x-axis, anticlockwise
    pts = {"A": (0, 0), "B": (L, 0)}
    for i, (ta, tb) in ((1, (PA, PB)), (2, (QA, QB))):
        for j, a in ((1, a1), (2, a2)):
            pts[f"A{i}{j}"] = (a * ua(ta)[0], a * ua(ta)[1])
            pts[f"B{i}{j}"] = (L + a * ub(tb)[0], a * ub(tb)[1])
    return pts


@pytest.mark.parametrize("params", [(45, 75, 25), (40, 70, 20), (sp.Rational(7, 2), 9, 2)])
def test_equations_equal_geometric_distances(params):
    a1, a2, L1 = params
    sys = EightLink().build(a1=a1, a2=a2, L1=L1)
    pts = geometric_points(*map(sp.Rational, params))
    model_pts = sys.point_expressions()
    for name, (x, y) in pts.items():
        assert sp.simplify(model_pts[name][0] - x) == 0 and sp.simplify(model_pts[name][1] - y) == 0
    k = 0
    for i in (1, 2):
        for j, a in ((1, a1), (2, a2)):
            (ax, ay), (bx, by) = pts[f"A{i}{j}"], pts[f"B{i}{j}"]
            dist = (bx - ax) ** 2 + (by - ay) ** 2 - sp.Rational(L1) ** 2
            diff = sp.expand(sp.expand_trig(dist / (2 * sp.Rational(a)) - sys.equations[k]))
            assert sp.simplify(diff) == 0
            k += 1


def test_eq2_and_eq3_signs():
    eqs = paper_equations()
    k1, k2 = eqs["k1"], eqs["k2"]
    assert sp.simplify(k1 - ((L ** 2 - 625) / (2 * 45 * 75) - 1)) == 0
    assert sp.simplify(k2 + (45 + 75) * (L ** 2 - 625) / (2 * L * 45 * 75)) == 0    # k2 < 0 sign
    c = sp.Symbol("c")
    e2 = eqs["eq2"][0].subs(sp.cos(PA), c)
    f1 = sp.expand(sp.expand_trig(eqs["f1"]).subs(sp.cos(PA), c))
    assert sp.expand(f1 - (L ** 4 + 240 * L ** 3 * c + 13500 * L ** 2 * c ** 2 + 275 * L ** 2
                           - 150000 * L * c - 9000000)) == 0
    assert sp.simplify(e2 * 45562500 * L ** 2 + (L - 25) * (L + 25) * f1) == 0


def test_eq2_from_eq1_elimination():
    """Eq. (2) vanishes wherever Eq. (1) holds (random real points of Eq. (1))."""
    rng = np.random.default_rng(1)
    e2 = sp.lambdify([PA, L], paper_equations()["eq2"][0])
    for _ in range(5):
        Lv = rng.uniform(30, 90)
        k1 = (Lv ** 2 - 625) / 6750 - 1
        k2 = -120 * (Lv ** 2 - 625) / (6750 * Lv)
        # pick phi_b, then phi_a from cos(pa+pb) = k1, cos pa + cos pb = k2 (Appendix A)
        for pa in np.linspace(-3, 3, 4001):
            pb_cands = [math.acos(np.clip(k2 - math.cos(pa), -1, 1))]
            pb_cands.append(-pb_cands[0])
            hit = [pb for pb in pb_cands if abs(math.cos(pa + pb) - k1) < 1e-3
                   and abs(k2 - math.cos(pa)) <= 1]
            if hit:
                assert abs(e2(pa, Lv)) < 5e-3
                break


def test_resultant_eq6():
    f = lambda c: L ** 4 + 240 * L ** 3 * c + 13500 * L ** 2 * c ** 2 + 275 * L ** 2 - 150000 * L * c - 9000000
    const, factors = sp.factor_list(sp.resultant(f(CA), f(CB), L))
    eqs = paper_equations()
    assert const == eqs["resultant_constant"] == 36905625000000000000000000
    as_dict = {sp.expand(p): m for p, m in factors}
    assert as_dict[sp.expand(CA - CB)] == 4
    assert as_dict[sp.expand(eqs["g"])] == 1


def test_g_is_g1_times_g2():
    eqs = paper_equations()
    s, t = sp.symbols("s t")
    prod = sp.expand(sp.expand_trig(eqs["g1"] * eqs["g2"]))
    prod = prod.subs({sp.sin(PA): s, sp.sin(QA): t, sp.cos(PA): CA, sp.cos(QA): CB})
    prod = sp.expand(prod).subs({s ** 2: 1 - CA ** 2, t ** 2: 1 - CB ** 2})
    assert sp.expand(prod - eqs["g"]) == 0
    # the seed's "+281 + 135 cos 2phi..." would not factor g: the constant's sign is opposite
    wrong = 281 + 135 * sp.cos(2 * PA) - 306 * sp.cos(PA - QA) + 295 * sp.cos(PA + QA) + 135 * sp.cos(2 * QA)
    assert sp.simplify(sp.expand_trig(wrong + eqs["g1"])) != 0


def _solve_branch(p, q, a1=45., a2=75., L1=25.):
    """Common L > 0 of f(p), f(q) and the matching phi_b, psi_b (Appendix A)."""
    fco = lambda c: [1, 240 * c, 13500 * c ** 2 + 275, -150000 * c, -9000000]
    ra, rb = np.roots(fco(math.cos(p))), np.roots(fco(math.cos(q)))
    out = []
    for Lv in ra:
        if abs(Lv.imag) > 1e-7 or min(abs(rb - Lv)) > 1e-5:
            continue
        Lv = Lv.real
        k1 = (Lv ** 2 - L1 ** 2) / (2 * a1 * a2) - 1
        k2 = -(a1 + a2) * (Lv ** 2 - L1 ** 2) / (2 * Lv * a1 * a2)
        bs = []
        for t in (p, q):
            cb = k2 - math.cos(t)
            sb = (math.cos(t) * cb - k1) / math.sin(t)
            bs.append(math.atan2(sb, cb))
        out.append([p, bs[0], q, bs[1], Lv])
    return out


def _bisect(f, lo, hi):
    for _ in range(80):
        mid = (lo + hi) / 2
        if np.sign(f(mid)) == np.sign(f(lo)):
            lo = mid
        else:
            hi = mid
    return lo


def test_modes_4_and_5_from_g1_g2():
    sys = EightLink().build()
    g1 = sp.lambdify([PA, QA], paper_equations()["g1"])
    g2 = sp.lambdify([PA, QA], paper_equations()["g2"])
    p = 1.0
    for g, relation in ((g1, "half-turn"), (g2, "bisector")):
        qs = np.linspace(-math.pi, math.pi, 200001)
        v = g(p, qs)
        roots = qs[np.nonzero(np.sign(v[:-1]) != np.sign(v[1:]))[0]]
        found_positive = False
        for q in roots:
            q = _bisect(lambda t: g(p, t), q, q + 2 * math.pi / 200000)
            for x in _solve_branch(p, q):
                assert max_residual(sys, x) < 1e-7
                if x[4] > 0:
                    found_positive = True
                    if relation == "half-turn":         # mode 4: phi_b = -psi_a, psi_b = -phi_a
                        assert np.allclose([x[1], x[3]], [-x[2], -x[0]], atol=1e-6)
                    else:                               # mode 5: phi_b = psi_a, psi_b = phi_a
                        assert np.allclose([x[1], x[3]], [x[2], x[0]], atol=1e-6)
        assert found_positive


def test_transitions_2_4_and_3_5():
    # psi_a = -phi_a in g1 (and psi_a = phi_a in g2) gives 36 cos(2 phi_a) - 14 = 0
    eqs = paper_equations()
    assert sp.simplify(sp.expand_trig(eqs["g1"].subs(QA, -PA) - (36 * sp.cos(2 * PA) - 14))) == 0
    assert sp.simplify(sp.expand_trig(eqs["g2"].subs(QA, PA) - (36 * sp.cos(2 * PA) - 14))) == 0
    assert sp.simplify(sp.expand_trig(eqs["g2"].subs(QA, -PA) - (587 - 565 * sp.cos(2 * PA)))) == 0
    phi = math.acos(7 / 18) / 2
    # the paper prints 0.5856 (truncated: 0.585686) and 2.5559 (2.555907)
    assert abs(phi - 0.5856) < 1e-4 and round(math.pi - phi, 4) == 2.5559
    sys = EightLink().build()
    for p, sign_q in ((math.pi - phi, -1), (-(math.pi - phi), -1), (math.pi - phi, 1)):
        xs = _solve_branch(p, sign_q * p)
        big = [x for x in xs if abs(x[4] - 100) < 1e-6]
        assert big, xs
        assert np.isclose(big[0][1], p)                 # phi_b = phi_a: A_i1 B_i1 parallel to AB
        assert instantaneous_dof(sys, big[0]) == 2
    for x in _solve_branch(phi, -phi) + _solve_branch(phi, phi):
        assert abs(abs(x[4]) - 100) > 1e-6 or x[4] < 0  # phi_a = 0.5856 only with L = -100


def test_transitions_with_mode_1():
    sys = EightLink().build()
    f1 = sp.lambdify([PA, L], paper_equations()["f1"])
    assert abs(f1(0.0, 25.0)) < 1e-6 and abs(f1(math.pi, 25.0)) < 1e-6
    assert abs(f1(1.0, 25.0)) > 1                     # L = 25 on f1 only for phi_a in {0, pi}
    for pa, qa in ((0, 0), (math.pi, math.pi), (0, math.pi), (math.pi, 0)):
        x = [pa, math.pi - pa, qa, math.pi - qa, 25.0]
        assert max_residual(sys, x) < 1e-12
        assert instantaneous_dof(sys, x) == 4


def test_generic_dofs():
    sys = EightLink().build()
    assert instantaneous_dof(sys, [1.0, math.pi - 1.0, -2.0, math.pi + 2.0, 25.0]) == 2
    x = _solve_branch(1.0, -1.0)
    assert x and all(instantaneous_dof(sys, y) == 1 for y in x if y[4] > 0)


def test_other_parameters_mode_1():
    sys = EightLink().build(a1=40, a2=70, L1=20)
    assert sys.parameter_dict == {"a1": 40, "a2": 70, "L1": 20}
    assert max_residual(sys, [0.4, math.pi - 0.4, 2.0, math.pi - 2.0, 20.0]) < 1e-12
    with pytest.raises(ParameterError, match="unknown parameter 'a3'"):
        EightLink().build(a3=1)
    with pytest.raises(ParameterError, match="need a1, a2, L1 > 0"):
        EightLink().build(L1=0)
    with pytest.raises(ParameterError, match="exact number"):
        EightLink().build(a1="x")


def test_model_structure():
    lk = eight_link_linkage()
    assert lk.generic_dof() == 1
    assert sorted(p for p, _ in lk.joints()) == sorted(
        ["A", "B"] + [f"{X}{i}{j}" for X in "AB" for i in (1, 2) for j in (1, 2)])
    sys = EightLink().build()
    assert sorted(j.name for j in sys.joints) == sorted(p for p, _ in lk.joints())
    joint_a = next(j for j in sys.joints if j.name == "A")
    assert sp.simplify(joint_a.cos - sp.cos(PA - QA)) == 0       # relative angle phi_a - psi_a
    assert sp.simplify(joint_a.sin - sp.sin(PA - QA)) == 0
