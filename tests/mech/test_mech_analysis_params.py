"""The 8-link at a second parameter set (a1, a2, L1 = 40, 70, 20) against closed forms.

Closed forms derived from the geometry: at T(2^4) and T(3^5) the four binary links are
parallel to AB, the two binary links of a chain point opposite ways, so
``L + 2 a1 cos(phi_a) = L1`` and ``L + 2 a2 cos(phi_a) = -L1``: ``cos(phi_a) = -L1/(a2 - a1)``
and ``L = L1 (a1 + a2)/(a2 - a1)`` (100 at the paper's parameters).  Transitions with mode 1
are the folded configurations with ``L = L1``.
"""

import json
import math
import os

import numpy as np
import pytest

from mechanisms.analysis import analyze
from mechanisms.linkages.eight_link import EightLink

trigfactor = pytest.importorskip("trigfactor")
BUDGET = float(os.environ.get("MECHANISMS_TEST_BUDGET", "240"))   # fails, never skips, past it
A1, A2, L1 = 40, 70, 20


@pytest.fixture(scope="module")
def report():
    try:
        return analyze(EightLink().build(a1=A1, a2=A2, L1=L1), timeout=BUDGET)
    except trigfactor.TimeoutExceeded as exc:   # never a skip: it would hide the result
        pytest.fail(f"the engine's decomposition took more than {BUDGET:g} s ({exc}); "
                    "set MECHANISMS_TEST_BUDGET to wait longer", pytrace=False)


def test_modes(report):
    assert [(m.id, m.dof) for m in report.modes] == [(1, 2), (2, 1), (3, 1), (4, 1), (5, 1)]
    assert report.mode(1).sample["L"] == pytest.approx(L1, abs=1e-9)
    assert report.mode(3).inactive_joints == ("A", "B")
    assert report.parameters == {"a1": 40, "a2": 70, "L1": 20}


def test_transitions_closed_forms(report):
    phi = math.acos(-L1 / (A2 - A1))
    L = L1 * (A1 + A2) / (A2 - A1)
    by_label = {t.label: t for t in report.transitions}
    assert len(by_label) == 8
    for label, (pa, qa) in {"T(2^4) I": (phi, -phi), "T(2^4) II": (-phi, phi),
                            "T(3^5) I": (phi, phi), "T(3^5) II": (-phi, -phi)}.items():
        c = by_label[label].configuration
        assert (c["phi_a"], c["psi_a"], c["L"]) == pytest.approx((pa, qa, L), abs=1e-8)
        assert c["phi_b"] == pytest.approx(pa, abs=1e-8)
        assert by_label[label].instantaneous_dof == 2
    for label in ("T(1^2^3) I", "T(1^2^3) II", "T(1^4^5) I", "T(1^4^5) II"):
        t = by_label[label]
        assert t.configuration["L"] == pytest.approx(L1, abs=1e-9) and t.instantaneous_dof == 4
        for name in ("phi_a", "psi_a"):
            assert abs(math.sin(t.configuration[name])) < 1e-9
    assert sorted(report.no_transitions) == [(2, 5), (3, 4)]
    doc = json.loads(report.to_json())
    assert doc["parameters"] == {"a1": "40", "a2": "70", "L1": "20"}
    assert np.isclose(doc["transitions"][0]["configuration"]["L"], L)
