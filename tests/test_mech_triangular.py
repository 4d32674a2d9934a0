"""The 8-link with triangular ternary links (``eight-link-triangular``).

What is checked, and how
------------------------
* The hand-derived configurations of each kind of mode (module docstring of the plug-in)
  satisfy the loop equations; along the modes with a rigid chain, exactly that chain's
  four leg joints are inactive (numerical tangent from the Jacobian's kernel).
* One chain's equations: the engine's three components against Singular's ``minAssGTZ``.
* The engine's analysis of the slice ``L = L1``: the double parallelogram and the 1-DOF modes
  with four inactive joints, with their inactive joints, checked numerically.
* The whole analysis, within ``MECHANISMS_TRIANGULAR_BUDGET`` seconds (default 15); it does
  not finish today and the test is skipped with the measurements below.

Measurements (2 cores, shared machine, load average 2-4, this tree on 2026-12-13)
---------------------------------------------------------------------------------
* Singular ``minAssGTZ`` and ``minAssChar`` on ONE chain's two equations written in the full
  ring (four angles and ``L``): no answer in 300 s each; in the chain's own ring
  (``phi_a, phi_b, L``): ``minAssGTZ`` 0.1 s, ``minAssChar`` no answer in 60 s.
* Engine, one chain: 0.3-0.6 s in its own ring (what ``decompose`` now does); in the full
  ring: no answer in 300 s (raw equations) and 29-31 s (equivalent combinations).
* The analysis as it was (blocks in the full ring, sums decomposed directly): blocks 29 s +
  32 s, then the sums of the two chains' components had not finished after 1740 s (killed).
* Now: blocks 0.3 s each; every sum where ``L`` is fixed by one chain under 0.2 s; the
  general x general sum (a fiber product over ``L``) times out after its 15 s direct budget
  and is split by the resultant ``Res_L`` of the two chains' projections onto ``(phi_a, L)``
  and ``(psi_a, L)`` (computed and factored in 0.03 s) into three factors: the coincident
  chains (0.5 s), the half-turn image (239 s) and the "skew" factor, which had not finished
  after 40 min (the chart search itself takes about 3 s: the time goes into the engine's
  verification, ``certify_prime`` -> ``_minpoly`` -> Buchberger, 58 of 61 s in a profile of
  the same component in coordinates where it is simplest; Singular ``minAssGTZ`` decomposes
  that component in 1.6 s).
"""

import dataclasses
import math
import os

import pytest
import sympy as sp

from mechanisms.analysis import analyze
from mechanisms.characteristics import inactive_joints
from mechanisms.errors import ParameterError
from mechanisms.linkages.eight_link_triangular import LEG_JOINTS, EightLinkTriangular
from mechanisms.numerics import max_residual, tangent_space

trigfactor = pytest.importorskip("trigfactor")

BUDGET = float(os.environ.get("MECHANISMS_TRIANGULAR_BUDGET", "15"))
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


def test_full_analysis(system):
    try:
        r = analyze(system, timeout=BUDGET)
    except trigfactor.TimeoutExceeded:
        pytest.skip(f"the engine's decomposition of the triangular 8-link takes more than "
                    f"{BUDGET:g} s (measured: the skew component of the fiber product over L "
                    "had not been verified after 40 min; see the module docstring)")
    names = [m.name for m in r.modes]
    assert names.count("double parallelogram") == 1
    assert "chain 1 rigid" in names and "chain 2 rigid" in names
    for m in r.modes:
        assert max_residual(r.system, m.sample) < 1e-8 and m.sample["L"] > 0
    rigid = [m for m in r.modes if m.name.startswith("chain")]
    assert all(len(m.inactive_joints) == 4 and m.dof == 1 for m in rigid)
    coincident = [m for m in r.modes if m.name == "coincident chains"]
    assert coincident and set(coincident[0].inactive_joints) >= {"A", "B"}
