"""End-to-end analysis on the engine, checked against independent numbers.

Every reported configuration is checked with the loop residuals and an SVD rank computed
here, and against the values derived by hand in ``mech_reference`` / the paper.
"""

import functools
import json
import math
import os

import numpy as np
import pytest

from mechanisms.analysis import analyze
from mechanisms.linkages.eight_link import EightLink
from mechanisms.numerics import max_residual

trigfactor = pytest.importorskip("trigfactor")
PHI = math.pi - math.acos(7 / 18) / 2                      # 2.5559...


def _svd_dof(system, conf):
    J = system.jacobian(system.vector(conf))
    s = np.linalg.svd(J, compute_uv=False)
    return J.shape[1] - int(np.sum(s > 1e-6 * max(1.0, s[0])))


def _check_schema(doc, coordinates):
    assert set(doc) >= {"mechanism", "parameters", "coordinates", "modes", "transitions"}
    assert doc["coordinates"] == list(coordinates)
    assert all(isinstance(v, str) for v in doc["parameters"].values())
    for m in doc["modes"]:
        assert {"id", "dof", "name", "equations", "inactive_joints", "characteristics"} <= set(m)
        assert isinstance(m["equations"], list) and isinstance(m["characteristics"], str)
    for t in doc["transitions"]:
        assert {"label", "modes", "configuration", "instantaneous_dof"} <= set(t)
        assert list(t["configuration"]) == list(coordinates)
        for name in coordinates:
            assert isinstance(t["configuration"][name], float)


#: The decomposition budget of the 8-link end-to-end tests: generous (a loaded machine
#: is slow), and running out of it fails the tests that need the report, never skips them.
BUDGET = float(os.environ.get("MECHANISMS_TEST_BUDGET", "240"))


@functools.lru_cache(maxsize=None)
def plugin_report():
    """The 8-link plug-in's report at the default parameters, computed once per test run
    (``test_mech_files`` compares the file version with it)."""
    return analyze(EightLink().build(), timeout=BUDGET)


@pytest.fixture(scope="module")
def eight_link_report():
    # A slow run fails loudly: a skip here would let the suite go green without
    # checking the paper's Table 1.
    try:
        return plugin_report()
    except trigfactor.TimeoutExceeded as exc:
        pytest.fail(f"the engine's decomposition of Eq. (1) took more than {BUDGET:g} s ({exc}); "
                    "set MECHANISMS_TEST_BUDGET to wait longer", pytrace=False)


def test_eight_link_table1(eight_link_report):
    r = eight_link_report
    assert [(m.id, m.dof, m.name) for m in r.modes] == [
        (1, 2, "double parallelogram"), (2, 1, "kite"), (3, 1, "planar 4R"),
        (4, 1, "parallelogram"), (5, 1, "isosceles trapezium")]
    assert [list(m.inactive_joints) for m in r.modes] == [[], [], ["A", "B"], [], []]
    for m in r.modes:
        assert max_residual(r.system, m.sample) < 1e-8 and m.sample["L"] > 0
        shapes = set(m.characteristics["chains"].values())
        assert shapes == ({"parallelogram"} if m.id == 1 else {"anti-parallelogram"})
    assert abs(r.mode(1).sample["L"] - 25) < 1e-9
    # the discarded components have no admissible real points (L = -25, ...)
    assert all(d["dof"] >= 1 for d in r.discarded)


def test_eight_link_table2(eight_link_report):
    r = eight_link_report
    labels = [t.label for t in r.transitions]
    assert labels == ["T(2^4) I", "T(2^4) II", "T(3^5) I", "T(3^5) II", "T(1^2^3) I",
                      "T(1^2^3) II", "T(1^4^5) I", "T(1^4^5) II"]
    expected = {"T(2^4)": (2, [(PHI, -PHI), (-PHI, PHI)], 100.0),
                "T(3^5)": (2, [(PHI, PHI), (-PHI, -PHI)], 100.0),
                "T(1^2^3)": (4, [(0.0, 0.0), (math.pi, math.pi)], 25.0),
                "T(1^4^5)": (4, [(0.0, math.pi), (math.pi, 0.0)], 25.0)}
    for t in r.transitions:
        dof, points, L = expected[t.label.split()[0]]
        c = t.configuration
        assert t.instantaneous_dof == dof == _svd_dof(r.system, c)
        assert max_residual(r.system, c) < 1e-8
        assert abs(c["L"] - L) < 1e-8
        assert any(abs(math.cos(c["phi_a"] - p)) > 1 - 1e-12 and abs(math.cos(c["psi_a"] - q)) > 1 - 1e-12
                   and math.cos(c["phi_a"] - p) > 0 and math.cos(c["psi_a"] - q) > 0 for p, q in points)
        for v in c.values():
            assert -math.pi < v <= math.pi or v == c["L"]
    assert abs(r.transitions[0].configuration["phi_a"] - 2.5559) < 1e-4
    # T(2^4): all four binary links parallel to AB (the paper's Table 2)
    assert set(r.transitions[0].characteristics["parallel"]) == {"A11B11", "A12B12", "A21B21",
                                                                 "A22B22"}
    assert r.transitions[4].characteristics.get("collinear")
    assert sorted(r.no_transitions) == [(2, 5), (3, 4)]
    _check_schema(json.loads(r.to_json()), r.coordinates)


def test_eight_link_equations(eight_link_report):
    r = eight_link_report
    assert r.mode(2).equations == ("phi_a + psi_a",) and r.mode(3).equations == ("phi_a - psi_a",)
    assert set(r.mode(1).equations) == {"phi_a + phi_b - pi", "psi_a + psi_b - pi", "L - 25"}
    # modes 4 and 5 on the plane: g1 and g2 (up to sign), evaluated against the hand forms
    g1 = lambda p, q: (281 - 135 * math.cos(2 * p) + 306 * math.cos(p - q)
                       - 295 * math.cos(p + q) - 135 * math.cos(2 * q))
    g2 = lambda p, q: (281 - 135 * math.cos(2 * p) - 295 * math.cos(p - q)
                       + 306 * math.cos(p + q) - 135 * math.cos(2 * q))
    rng = np.random.default_rng(3)
    for mid, g in ((4, g1), (5, g2)):
        (eq,) = r.mode(mid).equations
        f = eval("lambda phi_a, psi_a: " + eq, {"cos": math.cos, "sin": math.sin})
        for p, q in rng.uniform(-3, 3, size=(5, 2)):
            assert math.isclose(abs(f(p, q)), abs(g(p, q)), rel_tol=1e-9, abs_tol=1e-9)
            assert math.isclose(f(p, q), -g(p, q), rel_tol=1e-9, abs_tol=1e-9) or math.isclose(
                f(p, q), g(p, q), rel_tol=1e-9, abs_tol=1e-9)


def test_eight_link_text(eight_link_report):
    text = eight_link_report.text()
    assert "Table 1" in text and "Table 2" in text and "T(1^4^5) II" in text
    assert "No transition configurations between modes 2 and 5, 3 and 4." in text


def test_plane_relation_shortcut_matches_the_projection(eight_link_report):
    """The slice argument of modes._relation_is_projection gives what the elimination gives."""
    from mechanisms.modes import _plane_equations
    from mechanisms.relations import linear_relations
    system = eight_link_report.system
    for mode in eight_link_report.modes:
        P = mode.ideal
        rels = linear_relations(P.ring, P, system.angles)
        fast = _plane_equations(system, P, mode.dof, rels, P.trig_generators())
        slow = _plane_equations(system, P, mode.dof, rels)      # projection and comparison
        assert fast == slow
