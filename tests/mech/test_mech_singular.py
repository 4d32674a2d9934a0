"""Mode counts and DOF of the four-bar family and the n-RR parallelogram against Singular.

For each linkage the loop equations of the plug-in (in the ``(c, s)`` form, with the
circle relations ``c**2 + s**2 - 1`` added) are decomposed by Singular's ``minAssGTZ``.
The engine's components (the motion modes and the discarded components) must be the same
prime ideals: the same number, the same dimensions, and every Singular component equal to
one engine component (reduced Gröbner bases compared in the trig ring).  Each mode's DOF
is its Singular component's dimension, each mode's sample configuration lies on its
Singular component (evaluated here, numerically), and the number of modes is the one
derived from the geometry (the tables of ``docs/mechanisms.md``).
"""

import math

import pytest

from mechanisms.analysis import analyze
from mechanisms.linkages.four_bar import FourBar
from mechanisms.linkages.rr_parallelogram import RRParallelogram

trigfactor = pytest.importorskip("trigfactor")

#: (case, plug-in, parameters, DOF of the motion modes, components over Q)
CASES = [
    ("four-bar parallelogram", FourBar, {}, [1, 1], 2),
    ("four-bar kite OQ", FourBar, dict(ground=5, crank=5, coupler=2, rocker=2), [1, 1], 2),
    ("four-bar kite PC", FourBar, dict(ground=5, crank=2, coupler=2, rocker=5), [1, 1], 2),
    ("four-bar rhombus", FourBar, dict(ground=3, crank=3, coupler=3, rocker=3), [1, 1, 1], 3),
    ("four-bar generic", FourBar, dict(ground=5, crank=2, coupler=4, rocker="7/2"), [1], 1),
    ("four-bar generic non-Grashof", FourBar, dict(ground=5, crank=3, coupler=4, rocker="7/2"),
     [1], 1),
    ("3-RR triangular platforms", RRParallelogram, {}, [1, 0, 0], 3),
    ("4-RR triangular platforms", RRParallelogram, dict(n=4), [1, 0, 0], 3),
    ("3-RR triangular, leg 2 (irrational structure angle)", RRParallelogram, dict(leg=2),
     [1, 0], 2),
    ("3-RR collinear platforms", RRParallelogram, dict(height=0), [1], 1),
    ("4-RR collinear platforms", RRParallelogram, dict(n=4, height=0), [1], 1),
    ("2-RR (a parallelogram four-bar)", RRParallelogram, dict(n=2), [1, 1], 2),
]


@pytest.fixture(scope="module")
def singular():
    from trigfactor.backends import singular
    if not singular.available():
        pytest.skip("Singular is not installed: the cross-check needs it on PATH "
                    "(on Debian: apt-get install -y singular)")
    return singular


def _singular_components(singular, system):
    """Singular's minimal primes of the loop equations, as ideals of the engine's ring."""
    R = trigfactor.TrigRing(list(system.angles), variables=list(system.variables))
    names = list(R.generator_names)
    polys = [R.parse(str(e)).to_cs_text() for e in system.equations]
    polys += [f"{c}**2 + {s}**2 - 1" for c, s in R.cs_pairs]
    comps = singular.minimal_primes(polys, names, method="GTZ", timeout=60)
    return R, [(gens, singular.dimension(gens, names)) for gens in comps]


@pytest.mark.parametrize("case, plugin, params, mode_dofs, ncomp", CASES,
                         ids=[c[0] for c in CASES])
def test_components_against_singular(singular, case, plugin, params, mode_dofs, ncomp):
    report = analyze(plugin().build(**params))
    R, theirs = _singular_components(singular, report.system)
    # the number of components and their dimensions
    ours = [(m.dof, m.ideal) for m in report.modes]
    ours += [(d["dof"], R.ideal(d["generators"])) for d in report.discarded]
    assert report.components == len(ours) == len(theirs) == ncomp, case
    assert sorted(d for d, _ in ours) == sorted(d for _, d in theirs), case
    # the same prime ideals, one to one
    matched = {}
    for gens, dim in theirs:
        ideal = R.ideal([R.from_cs(g) for g in gens])
        hits = [k for k, (d, P) in enumerate(ours) if P.ring is R and P == ideal]
        assert len(hits) == 1, f"{case}: Singular component {gens} is not one engine component"
        k = hits[0]
        assert k not in matched and ours[k][0] == dim, case
        matched[k] = gens
    # the motion modes: DOF as derived, each sample on its Singular component
    assert sorted((m.dof for m in report.modes), reverse=True) == mode_dofs, case
    for k, m in enumerate(report.modes):
        values = {n: float(v) for n, v in m.sample.items()}
        for g in matched[k]:
            assert abs(float(R.from_cs(g).evaluate(values))) < 1e-8, (case, m.name, g)
    if plugin is FourBar:
        circuits = report.section("circuits").data
        assert {c["mode"] for c in circuits} <= {m.id for m in report.modes}


def test_structure_angle_is_on_singular_component(singular):
    """3-RR, leg 2: one component over Q, two real structure configurations (phi = +-phi0)."""
    report = analyze(RRParallelogram().build(leg=2))
    rows = report.section("structure_configurations").data
    assert len(rows) == 2
    R, theirs = _singular_components(singular, report.system)
    (zero,) = [gens for gens, dim in theirs if dim == 0]
    for row in rows:
        values = {n: float(v) for n, v in row["configuration"].items()}
        assert all(abs(float(R.from_cs(g).evaluate(values))) < 1e-8 for g in zero)
    phis = sorted(row["configuration"]["phi"] for row in rows)
    assert math.isclose(phis[0], -phis[1], abs_tol=1e-12)
