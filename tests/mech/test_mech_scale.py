"""The analysis does not depend on the unit of length.

Every built-in linkage with its lengths multiplied by ``10**6`` and by ``10**-6`` gives the
same modes (id, DOF, real dimension, name, inactive joints, characteristics), the same
transitions (label, modes, instantaneous DOF, characteristics), the same pairs without
transition and the same sample angles as at its default parameters.  The default reports
themselves are pinned against the paper and hand derivations in the other tests (a few
facts are repeated here so that this test cannot pass on a uniformly wrong report).
"""

from fractions import Fraction

import pytest

from mechanisms.analysis import analyze
from mechanisms.registry import get_linkage

pytest.importorskip("trigfactor")

#: the length parameters of each built-in (the others, as cos_alpha, are unit-free)
LENGTHS = {
    "eight-link": ("a1", "a2", "L1"),
    "eight-link-triangular": ("a1", "a2", "L1"),
    "four-bar": ("ground", "crank", "coupler", "rocker"),
    "rr-parallelogram": ("leg", "width", "height"),
}


def _summary(report):
    angles = report.system.angles
    return {
        "modes": [(m.id, m.dof, m.real_dimension, m.name, m.inactive_joints, m.description,
                   tuple(round(m.sample[a], 8) for a in angles)) for m in report.modes],
        "transitions": [(t.label, t.modes, t.instantaneous_dof, t.description,
                         tuple(round(t.configuration[a], 8) for a in angles))
                        for t in report.transitions],
        "none": report.no_transitions,
        "discarded": len(report.discarded),
    }


def _scaled(name, power):
    plugin = get_linkage(name)
    factor = Fraction(10) ** power
    return analyze(plugin.build(**{p: Fraction(str(plugin.parameters[p])) * factor
                                   for p in LENGTHS[name]}))


@pytest.fixture(scope="module")
def eight_link_scaled():
    return {power: _scaled("eight-link", power) for power in (0, 6, -6)}


#: the triangular 8-link's modes (docs/mechanisms.md, from the plug-in's derivation)
TRIANGULAR = [(1, 2, "double parallelogram", ()), (2, 1, "half-turn", ()),
              (3, 1, "chain 1 rigid", ("A11", "A12", "B11", "B12")),
              (4, 1, "chain 2 rigid", ("A21", "A22", "B21", "B22")),
              (5, 1, "all anti-parallelograms", ()), (6, 1, "coincident chains", ("A", "B"))]


def test_triangular_independent_of_the_unit_of_length():
    """Its decomposition is the slow part (about 2 s): the two scaled reports are
    compared with each other and with the documented table, not with a third run."""
    big, small = (_scaled("eight-link-triangular", power) for power in (6, -6))
    assert _summary(big) == _summary(small)
    assert [(m.id, m.dof, m.name, m.inactive_joints) for m in big.modes] == TRIANGULAR
    assert len(big.transitions) == 20
    assert {t.instantaneous_dof for t in big.transitions} == {2, 3}


@pytest.mark.parametrize("name", sorted(set(LENGTHS) - {"eight-link", "eight-link-triangular"}))
def test_report_independent_of_the_unit_of_length(name):
    base = _summary(_scaled(name, 0))
    for power in (6, -6):
        assert _summary(_scaled(name, power)) == base, (name, power)


def test_eight_link_independent_of_the_unit_of_length(eight_link_scaled):
    base = _summary(eight_link_scaled[0])
    for power in (6, -6):
        assert _summary(eight_link_scaled[power]) == base, power


@pytest.mark.parametrize("power", [0, 6, -6])
def test_scaled_eight_link_keeps_the_papers_results(eight_link_scaled, power):
    report = eight_link_scaled[power]
    assert [(m.id, m.dof, m.name) for m in report.modes] == [
        (1, 2, "double parallelogram"), (2, 1, "kite"), (3, 1, "planar 4R"),
        (4, 1, "parallelogram"), (5, 1, "isosceles trapezium")]
    assert [m.inactive_joints for m in report.modes] == [(), (), ("A", "B"), (), ()]
    assert [(t.label, t.instantaneous_dof) for t in report.transitions] == [
        ("T(2^4) I", 2), ("T(2^4) II", 2), ("T(3^5) I", 2), ("T(3^5) II", 2),
        ("T(1^2^3) I", 4), ("T(1^2^3) II", 4), ("T(1^4^5) I", 4), ("T(1^4^5) II", 4)]
    # the L = -L1 component is discarded with a proof: L > 0 fails on all of it
    (entry,) = report.discarded
    assert entry["proof"].startswith("L = -") and entry["proof"].endswith("against the "
                                                                           "inequality L > 0")
    assert report.undecided == ()
