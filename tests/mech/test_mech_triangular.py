"""The 8-link with triangular ternary links (``eight-link-triangular``).

What is checked, and how
------------------------
* The hand-derived configurations of each kind of mode (module docstring of the plug-in)
  satisfy the loop equations; along the modes with a rigid chain, exactly that chain's
  four leg joints are inactive (numerical tangent from the Jacobian's kernel).
* One chain's equations, and all four: the engine's components against Singular's ``minAssGTZ``.
* The engine's analysis of the slice ``L = L1``: the double parallelogram and the 1-DOF modes
  with four inactive joints, with their inactive joints, checked numerically.
* The whole analysis (within ``MECHANISMS_TRIANGULAR_BUDGET`` seconds, default 120): six
  modes, DOF 2,1,1,1,1,1 by the Jacobian's kernel at the samples, the rigid chains' inactive
  joints, the half-turn and coincident relations, every transition's residual and
  instantaneous DOF.
* Completeness, independently of the engine: at ``L = 20`` and ``L = 45`` every real solution
  of the loop equations (each chain solved by Newton from a 40 x 40 grid: four per chain) lies
  on a reported mode (4 coincident, 4 half-turn, 8 skew).

Measurements (2 cores, this tree on 2026-12-13)
-----------------------------------------------
* Singular on the four equations (ring order ``c, s`` per angle, then ``L``): ``minAssGTZ``
  4.5 s (its nine primes are the engine's: ``test_whole_decomposition_against_singular``),
  ``minAssChar`` no answer in 300 s (``python benchmarks/decompose.py --triangular``).
  In the chain's own ring (``phi_a, phi_b, L``): ``minAssGTZ`` 0.1 s, ``minAssChar`` no
  answer in 60 s.
* Engine: the whole decomposition 2.6 s (blocks 0.3 s, fiber product over ``L`` split by the
  resultant into three factors, each curve found from its fibres in 0.3-0.4 s and certified in
  0.02-0.05 s); the analysis about 5 s.  Before the fibre methods: the half-turn component
  took 71-239 s and the skew component had not been verified after 40 min.
"""

import dataclasses
import itertools
import math
import os

import numpy as np
import pytest
import sympy as sp

from mechanisms.analysis import analyze
from mechanisms.characteristics import inactive_joints
from mechanisms.errors import ParameterError
from mechanisms.linkages.eight_link_triangular import LEG_JOINTS, EightLinkTriangular
from mechanisms.numerics import max_residual, tangent_space

trigfactor = pytest.importorskip("trigfactor")

BUDGET = float(os.environ.get("MECHANISMS_TRIANGULAR_BUDGET", "120"))
A1, A2, L1, CA, SA = 45.0, 75.0, 25.0, 0.6, 0.8


@pytest.fixture(scope="module")
def system():
    return EightLinkTriangular().build()


def chain_angles(u, v):
    """Paper angles ``(phi, phi_b)`` of a chain with ``theta = pi - phi = u - v``, ``theta' = u + v``."""
    return math.pi - (u - v), u + v


def structure_configuration():
    """A rigid chain at ``L = L1``: ``a2 sin u = a1 sin(u + alpha)``, ``sin v = L1 sin u / a1``."""
    u = math.atan2(A1 * SA, A2 - A1 * CA)
    v = math.asin(L1 * math.sin(u) / A1)
    return u, v


def test_structure_configuration_is_tan_3_4():
    u, v = structure_configuration()
    assert math.isclose(math.tan(u), 3 / 4) and math.isclose(math.sin(v), 1 / 3)


def _config(chain1, chain2, L):
    (pa, pb), (qa, qb) = chain1, chain2
    return {"phi_a": pa, "phi_b": pb, "psi_a": qa, "psi_b": qb, "L": L}


def test_hand_derived_modes(system):
    u, v = structure_configuration()
    par = lambda t: (t, math.pi - t)                   # a parallelogram chain (phi_b = pi - phi)
    # double parallelogram: 2-DOF, no inactive joint
    x = system.vector(_config(par(0.7), par(-1.9), L1))
    assert max_residual(system, x) < 1e-9
    assert inactive_joints(system, x, tangent_space(system.jacobian, x, dim=2)) == []
    # chain 1 rigid in either structure configuration, chain 2 a moving parallelogram
    for vv in (v, math.pi - v):
        for t in (0.4, 2.2):
            x = system.vector(_config(chain_angles(u, vv), par(t), L1))
            assert max_residual(system, x) < 1e-9
            T = tangent_space(system.jacobian, x, dim=1)
            assert abs(T[4, 0]) < 1e-9                   # L stays L1
            assert sorted(inactive_joints(system, x, T)) == sorted(LEG_JOINTS[1])
            y = system.vector(_config(par(t), chain_angles(u, vv), L1))
            assert sorted(inactive_joints(system, y, tangent_space(system.jacobian, y, dim=1))
                          ) == sorted(LEG_JOINTS[2])


def test_parameters_are_checked():
    with pytest.raises(ParameterError, match=r"cos_alpha\*\*2 \+ sin_alpha\*\*2 must be 1"):
        EightLinkTriangular().build(cos_alpha="1/2")
    with pytest.raises(ParameterError, match="need a1, a2, L1 > 0"):
        EightLinkTriangular().build(L1=0)
    s = EightLinkTriangular().build(cos_alpha="5/13", sin_alpha="12/13")
    assert s.parameter_dict["sin_alpha"] == sp.Rational(12, 13)


def test_one_chain_against_singular(system):
    from trigfactor.backends import singular
    R = trigfactor.TrigRing(["phi_a", "phi_b"], variables=["L"])
    eqs = [R.parse(str(e)) for e in system.equations[:2]]
    primes = R.ideal(eqs).minimal_primes(timeout=60)
    mine = sorted(P.dimension() for P in primes)
    assert mine == [1, 1, 1]
    gens = [str(g) for P in primes for g in P.trig_generators()]
    assert "L - 25" in gens and "L + 25" in gens          # the two parallelogram branches
    if not singular.available():
        pytest.skip("Singular is not installed")
    names = list(R.generator_names)
    polys = [e.to_cs_text() for e in eqs] + [f"{c}**2 + {s}**2 - 1" for c, s in R.cs_pairs]
    theirs = singular.minimal_primes(polys, names, method="GTZ", timeout=60)
    assert sorted(singular.dimension(p, names) for p in theirs) == mine


def test_whole_decomposition_against_singular(system):
    """The engine's nine minimal primes (six modes, three without real admissible points)
    are Singular's ``minAssGTZ`` primes, ideal by ideal (membership both ways)."""
    from ideal_helpers import from_text
    from trigfactor.backends import singular
    from trigfactor.groebner.ideal_ops import contains_all, gb, to_context, working_context
    R = trigfactor.TrigRing(list(system.coordinates[:4]), variables=["L"])
    eqs = [R.parse(str(e)) for e in system.equations]
    primes = R.ideal(eqs).minimal_primes(timeout=120)
    assert sorted(P.dimension() for P in primes) == [1, 1, 1, 1, 1, 1, 1, 2, 2]
    if not singular.available():
        pytest.skip("Singular is not installed")
    names = list(R.generator_names)
    polys = [e.to_cs_text() for e in eqs] + [f"{c}**2 + {s}**2 - 1" for c, s in R.cs_pairs]
    theirs = singular.minimal_primes(polys, names, method="GTZ", timeout=300)
    w = working_context(names)

    def basis(strings):
        return gb(from_text(strings, names), w)

    theirs = [basis(P) for P in theirs]
    ours = [gb([to_context(g, w) for g in P.flint_generators()], w) for P in primes]
    assert len(theirs) == len(ours)
    for A in ours:
        hits = [k for k, B in enumerate(theirs) if contains_all(A, B, w) and contains_all(B, A, w)]
        assert len(hits) == 1
        theirs.pop(hits[0])


def test_slice_L_equals_L1(system):
    """The engine's analysis of the configurations with ``L = L1``."""
    sliced = dataclasses.replace(system, equations=tuple(system.equations) + (sp.Symbol("L") - 25,))
    r = analyze(sliced, timeout=60)
    one = [m for m in r.modes if m.dof == 1]
    assert [(m.id, m.dof, m.name) for m in r.modes if m.dof == 2] == [(1, 2, "double parallelogram")]
    assert r.mode(1).inactive_joints == ()
    assert sorted((m.name, m.inactive_joints) for m in one) == [
        ("chain 1 rigid", LEG_JOINTS[1]), ("chain 2 rigid", LEG_JOINTS[2])]
    u, v = structure_configuration()
    for m in r.modes:
        for x in (m.sample,) + m.samples:
            assert max_residual(system, x) < 1e-8 and abs(x["L"] - 25) < 1e-9
    for m in one:                                       # the rigid chain is in a structure pose
        k = 1 if m.name == "chain 1 rigid" else 2
        phi, phib = (m.sample["phi_a"], m.sample["phi_b"]) if k == 1 else (
            m.sample["psi_a"], m.sample["psi_b"])
        uu, vv = (math.pi - phi + phib) / 2, (phib - math.pi + phi) / 2
        assert abs(math.sin(uu) ** 2 - math.sin(u) ** 2) < 1e-9
        assert abs(abs(math.sin(vv)) - 1 / 3) < 1e-9
    # the isolated points of the slice: both chains rigid (they lie on 1-DOF modes of the
    # whole linkage, where the slice cuts them)
    assert sorted(m.dof for m in r.modes) == [0, 0, 1, 1, 2]


@pytest.fixture(scope="module")
def report(system):
    return analyze(system, timeout=BUDGET)


def test_full_analysis(report):
    r = report
    assert sorted(m.dof for m in r.modes) == [1, 1, 1, 1, 1, 2]
    names = [m.name for m in r.modes]
    assert names.count("double parallelogram") == 1
    assert "chain 1 rigid" in names and "chain 2 rigid" in names
    for m in r.modes:
        assert max_residual(r.system, m.sample) < 1e-8 and m.sample["L"] > 0
        for x in m.samples:           # numerical samples (equations with terms ~ 1e4)
            assert max_residual(r.system, x) < 1e-6 and x["L"] > 0
        # the DOF from the Jacobian's kernel (SVD), not from the engine: its generic value,
        # the smallest over the samples (a sample may sit on another mode)
        kernels = [tangent_space(r.system.jacobian, r.system.vector(x)).shape[1]
                   for x in (m.sample,) + m.samples]
        assert min(kernels) == m.dof
    rigid = [m for m in r.modes if m.name.startswith("chain")]
    assert sorted(m.inactive_joints for m in rigid) == sorted([LEG_JOINTS[1], LEG_JOINTS[2]])
    assert all(m.dof == 1 for m in rigid)
    coincident = [m for m in r.modes if m.name == "coincident chains"]
    assert coincident and set(coincident[0].inactive_joints) >= {"A", "B"}
    # the half-turn image (psi_a = -phi_b, psi_b = -phi_a) and the coincident chains
    # (psi = phi), from the geometry
    half = [m for m in r.modes if m.name == "half-turn"][0]
    for x in (half.sample,) + half.samples:
        assert abs(math.sin((x["psi_a"] + x["phi_b"]) / 2)) < 1e-8
        assert abs(math.sin((x["psi_b"] + x["phi_a"]) / 2)) < 1e-8
    for x in (coincident[0].sample,) + coincident[0].samples:
        assert abs(math.sin((x["psi_a"] - x["phi_a"]) / 2)) < 1e-8
    for t in r.transitions:
        x = r.system.vector(t.configuration)
        assert max_residual(r.system, t.configuration) < 1e-8
        assert tangent_space(r.system.jacobian, x).shape[1] == t.instantaneous_dof
        assert t.instantaneous_dof > max(r.mode(k).dof for k in t.modes) or len(t.modes) > 2


def _chain_solutions(eqs, x, y, L0):
    """All real solutions of one chain's two equations at ``L = L0``: Newton from a grid."""
    F = sp.lambdify((x, y), [e.subs(sp.Symbol("L"), L0) for e in eqs], "numpy")
    J = sp.lambdify((x, y), sp.Matrix([e.subs(sp.Symbol("L"), L0) for e in eqs]).jacobian([x, y]),
                    "numpy")
    sols = []
    grid = np.linspace(-math.pi, math.pi, 40, endpoint=False)
    for z0 in itertools.product(grid, grid):
        z = np.array(z0)
        for _ in range(30):
            try:
                dz = np.linalg.solve(np.array(J(*z), dtype=float), -np.array(F(*z), dtype=float))
            except np.linalg.LinAlgError:
                break
            z = z + dz
            if np.linalg.norm(dz) < 1e-13:
                break
        if np.max(np.abs(F(*z))) < 1e-9:
            z = (z + math.pi) % (2 * math.pi) - math.pi
            if not any(np.max(np.abs(np.angle(np.exp(1j * (z - s))))) < 1e-7 for s in sols):
                sols.append(z)
    return sols


@pytest.mark.parametrize("L0", [20.0, 45.0])
def test_every_real_configuration_is_on_a_mode(report, L0):
    """Completeness, independently of the engine: at ``L = L0`` every real solution of the
    loop equations (each chain solved by Newton from a grid) lies on a reported mode."""
    pa, pb, qa, qb, L = sp.symbols("phi_a phi_b psi_a psi_b L")
    syms = dict(phi_a=pa, phi_b=pb, psi_a=qa, psi_b=qb, L=L)
    fns = [(m.id, sp.lambdify((pa, pb, qa, qb, L), [sp.sympify(g, locals=syms) for g in m.generators],
                              "numpy")) for m in report.modes]
    eqs = report.system.equations
    S1, S2 = _chain_solutions(eqs[:2], pa, pb, L0), _chain_solutions(eqs[2:], qa, qb, L0)
    assert len(S1) == len(S2) == 4
    hits = {}
    for s1, s2 in itertools.product(S1, S2):
        on = [k for k, f in fns if max(abs(v) for v in f(*s1, *s2, L0)) < 1e-6]
        assert on, (s1, s2)
        for k in on:
            hits[report.mode(k).name] = hits.get(report.mode(k).name, 0) + 1
    assert hits == {"coincident chains": 4, "half-turn": 4, "all anti-parallelograms": 8}
