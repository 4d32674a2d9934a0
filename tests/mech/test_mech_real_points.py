"""Real points of the components, independent of the plot plane; real dimension (rigid modes).

* The ladder of two stacked parallelograms (``tests/data/ladder.toml``, default plane
  ``theta_leg1, theta_leg2``: two angles tied on every component) has four 2-DOF modes.
  Checked against Singular's ``minAssGTZ`` of its loop equations (the same four prime
  ideals) and against real configurations built here by intersecting circles (every one
  lies on a mode, every mode gets some).
* A four-bar with ground 3 and three links of length 1 can only be stretched: its one
  component is a complex curve whose single real point is isolated (hand-derived: ``|OQ| <=
  2`` and ``|QC| = 1`` reach ``|OC| = 3`` only with ``O, P, Q, C`` in a row), so the mode has
  real dimension 0 and is reported as rigid.  With a rocker of 7/10 no configuration is
  real at all (``1 + 1 + 7/10 < 3``): the component is discarded with a proof.
* Components where nothing is found and nothing is proved are kept as undecided.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from mechanisms.analysis import analyze
from mechanisms.base import MechanismSystem
from mechanisms.files import load_linkage_file
from mechanisms.linkages.four_bar import FourBar
from mechanisms.modes import RIGID
from mechanisms.sampling import amplitude_certificate

from trigfactor import TrigRing

DATA = Path(__file__).resolve().parent.parent / "data"
EXAMPLES = Path(__file__).resolve().parent.parent.parent / "examples"


@pytest.fixture(scope="module")
def ladder():
    return analyze(load_linkage_file(DATA / "ladder.toml").build())


def _circle_meet(c1, r1, c2, r2):
    """The two intersection points of two circles (hand geometry, no engine)."""
    d = np.linalg.norm(c2 - c1)
    a = (r1 ** 2 - r2 ** 2 + d ** 2) / (2 * d)
    h = math.sqrt(max(r1 ** 2 - a ** 2, 0.0))
    mid = c1 + a * (c2 - c1) / d
    perp = np.array([c1[1] - c2[1], c2[0] - c1[0]]) / d
    return mid + h * perp, mid - h * perp


def _ladder_configurations(rng, count):
    """Real configurations of the ladder (leg 3, width 4) from random leg1, leg3 angles."""
    out = []
    A2 = np.array([4.0, 0.0])
    for _ in range(count):
        t1, t3 = rng.uniform(-math.pi, math.pi, size=2)
        B1 = 3 * np.array([math.cos(t1), math.sin(t1)])
        C1 = B1 + 3 * np.array([math.cos(t3), math.sin(t3)])
        for B2 in _circle_meet(A2, 3.0, B1, 4.0):
            t2 = math.atan2(*(B2 - A2)[::-1])
            for C2 in _circle_meet(B2, 3.0, C1, 4.0):
                t4 = math.atan2(*(C2 - B2)[::-1])
                out.append({"theta_leg1": t1, "theta_leg2": t2, "theta_leg3": t3,
                            "theta_leg4": t4})
    return out


def test_ladder_has_four_real_two_dof_modes(ladder):
    assert ladder.system.plane == ("theta_leg1", "theta_leg2")      # the default plane
    assert [(m.dof, m.real_dimension) for m in ladder.modes] == [(2, 2)] * 4
    assert ladder.discarded == () and ladder.undecided == ()
    shapes = sorted(tuple(sorted(m.characteristics["chains"].values())) for m in ladder.modes)
    assert shapes == sorted([("parallelogram", "parallelogram"),
                             ("anti-parallelogram", "parallelogram"),
                             ("anti-parallelogram", "parallelogram"),
                             ("anti-parallelogram", "anti-parallelogram")])
    data = json.loads(ladder.to_json())
    assert [m["real_dimension"] for m in data["modes"]] == [2, 2, 2, 2]
    assert data["undecided_components"] == []


def test_ladder_modes_hold_every_real_configuration(ladder):
    """Configurations built from circles: each on exactly one mode, every mode reached."""
    R = ladder.modes[0].ideal.ring
    gens = [[R.parse(g) for g in m.generators] for m in ladder.modes]
    hit = set()
    for conf in _ladder_configurations(np.random.default_rng(7), 6):
        assert max(abs(r) for r in ladder.system.residuals(conf)) < 1e-9
        on = [k for k, gs in enumerate(gens)
              if max(abs(float(g.evaluate(conf))) for g in gs) < 1e-8]
        assert len(on) == 1, conf
        hit.update(on)
    assert hit == {0, 1, 2, 3}


def test_ladder_components_against_singular(ladder):
    """Singular's minAssGTZ, in two stages (all at once it runs past 300 s, as does
    minAssChar): the lower square's equation gives two primes (parallelogram and
    anti-parallelogram); the parallelogram one plus the upper square's equation gives two
    primes, which must be two of the engine's modes.  (The anti-parallelogram branch also
    runs past 200 s in Singular; its two modes are checked by the real configurations.)"""
    from trigfactor.backends import singular
    if not singular.available():
        pytest.skip("Singular is not installed (apt-get install -y singular)")
    system = ladder.system
    R = ladder.modes[0].ideal.ring
    names = list(R.generator_names)
    lower, upper = [R.parse(str(e)).to_cs_text() for e in system.equations]
    circles = [f"{c}**2 + {s}**2 - 1" for c, s in R.cs_pairs]
    assert R.parse(str(system.equations[0])).degree("theta_leg3") == 0
    first = singular.minimal_primes([lower] + circles, names, method="GTZ", timeout=60)
    assert len(first) == 2
    (para,) = [Q for Q in first if "c_theta_leg1 - c_theta_leg2" in Q]
    theirs = singular.minimal_primes(list(para) + [upper] + circles, names, method="GTZ",
                                     timeout=60)
    assert sorted(singular.dimension(g, names) for g in theirs) == [2, 2]
    ours = [m.ideal for m in ladder.modes]
    for gens in theirs:
        ideal = R.ideal([R.from_cs(g) for g in gens])
        assert sum(P == ideal for P in ours) == 1, gens


def test_stretched_four_bar_is_rigid():
    report = analyze(FourBar().build(ground=3, crank=1, coupler=1, rocker=1))
    (mode,) = report.modes
    assert (mode.dof, mode.real_dimension) == (1, 0)
    # the only real configuration: every link along the ground
    assert all(abs(v) < 1e-9 for v in mode.sample.values())
    assert set(mode.inactive_joints) == {"O", "C", "P", "Q"}     # nothing moves
    assert mode.description.startswith(RIGID)
    data = json.loads(report.to_json())
    assert data["modes"][0]["real_dimension"] == 0 and data["modes"][0]["dof"] == 1
    table = report.table1()
    assert "0*" in table and "rigid (isolated real configurations)" in table
    assert "0 real circuit(s) (mode 1: rigid)" in report.text()


def test_mobile_four_bar_unchanged():
    report = analyze(FourBar().build())
    assert [(m.dof, m.real_dimension) for m in report.modes] == [(1, 1), (1, 1)]
    assert "rigid" not in report.text() and "0*" not in report.table1()
    assert [t.instantaneous_dof for t in report.transitions] == [2, 2]


def test_unassemblable_four_bar_discarded_with_proof():
    system = load_linkage_file(EXAMPLES / "four_bar.toml").build(a=3, b=1, c=1, d="7/10")
    report = analyze(system)
    assert report.modes == () and report.undecided == ()
    (entry,) = report.discarded
    assert entry["dof"] == 1 and "empty" in entry["proof"]


def test_constant_term_outweighing_the_rest_proves_no_real_point():
    """cos x + cos y + cos z + 4 >= 1: discarded with that proof, not left undecided."""
    x, y, z = sp.symbols("x y z")
    system = MechanismSystem(name="no real point", parameters=(), angles=("x", "y", "z"),
                             variables=(), equations=(sp.cos(x) + sp.cos(y) + sp.cos(z) + 4,))
    report = analyze(system)
    assert report.modes == () and report.undecided == ()
    (entry,) = report.discarded
    assert entry["dof"] == 2 and "constant term 4 exceeds 3" in entry["proof"]


def test_amplitude_bound_only_when_it_holds():
    R = TrigRing(["x", "y"], variables=["L"])
    # 2 + cos(x) - cos(x + y): |2| = 1 + 1 is not a strict bound (zero at x = pi, y = pi)
    assert amplitude_certificate([R("2 + cos(x) - cos(x + y)")]) is None
    assert amplitude_certificate([R("L + 3 + cos(x)")]) is None        # depends on L
    assert "exceeds 3/2" in amplitude_certificate([R("cos(2*x)/2 - sin(x + y) + 2")])
    f = R("(1 + cos(x))*(1 + cos(y)) + 1/2")  # > 0, but 3/2 < 1 + 1 + 1/2 + 1/2
    assert amplitude_certificate([f]) is None


def test_component_without_proof_is_undecided_not_dropped():
    """(1 + cos x)(1 + cos y)(1 + cos z) + 1/2 > 0 has no real point, but no argument here
    proves it (its constant term 3/2 is less than the sum of the others)."""
    x, y, z = sp.symbols("x y z")
    f = (1 + sp.cos(x)) * (1 + sp.cos(y)) * (1 + sp.cos(z)) + sp.Rational(1, 2)
    system = MechanismSystem(name="no real point", parameters=(), angles=("x", "y", "z"),
                             variables=(), equations=(f,))
    report = analyze(system)
    assert report.modes == () and report.discarded == ()
    (entry,) = report.undecided
    assert entry["dof"] == 2
    assert json.loads(report.to_json())["undecided_components"][0]["dof"] == 2
    assert "Undecided: 1 component(s) of DOF 2" in report.table1()
