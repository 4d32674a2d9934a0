"""Hand-derived reference data (and its self-test) for the 8-link at the paper's parameters (no engine needed).

Used by the tests of characteristics, numerics and plotting.  Everything here is derived
from the geometry independently of :mod:`trigfactor`:

* mode 1: ``L = 25``, ``phi_b = pi - phi_a``, ``psi_b = pi - psi_a``;
* modes 2-5: Eq. (1) with ``psi = -phi`` (kite), ``psi = phi`` (planar 4R), both with
  ``f1 = 0``; ``phi_b = -psi_a, psi_b = -phi_a`` with ``g1 = 0`` (parallelogram) and
  ``phi_b = psi_a, psi_b = phi_a`` with ``g2 = 0`` (isosceles trapezium); the extra
  equation removes the part of mode 1 that the symmetry relations alone would include;
* transitions: ``cos(2 phi_a) = 7/18`` (T(2^4), T(3^5), ``L = 100``) and ``L = 25`` with
  ``phi_a, psi_a`` in ``{0, pi}`` (T(1^2^3), T(1^4^5)).
"""

import math

import numpy as np

from mechanisms.analysis import Mode, Report, Transition
from mechanisms.characteristics import configuration_characteristics, describe
from mechanisms.linkages.eight_link import EightLink
from mechanisms.numerics import instantaneous_dof, max_residual

EQ1 = ["45*cos(phi_a + phi_b) + L*(cos(phi_a) + cos(phi_b)) + (L**2 - 625)/90 + 45",
       "75*cos(phi_a + phi_b) + L*(cos(phi_a) + cos(phi_b)) + (L**2 - 625)/150 + 75",
       "45*cos(psi_a + psi_b) + L*(cos(psi_a) + cos(psi_b)) + (L**2 - 625)/90 + 45",
       "75*cos(psi_a + psi_b) + L*(cos(psi_a) + cos(psi_b)) + (L**2 - 625)/150 + 75"]
F1 = ("L**4 + 240*L**3*cos(phi_a) + 6750*cos(2*phi_a)*L**2 + 7025*L**2 - 150000*L*cos(phi_a)"
      " - 9000000")
G1 = "281 - 135*cos(2*phi_a) + 306*cos(phi_a - psi_a) - 295*cos(phi_a + psi_a) - 135*cos(2*psi_a)"
G2 = "281 - 135*cos(2*phi_a) - 295*cos(phi_a - psi_a) + 306*cos(phi_a + psi_a) - 135*cos(2*psi_a)"
MODE_GENERATORS = {
    1: ["L - 25", "sin(phi_a + phi_b)", "cos(phi_a + phi_b) + 1", "sin(psi_a + psi_b)",
        "cos(psi_a + psi_b) + 1"],
    2: EQ1 + [F1, "cos(psi_a) - cos(phi_a)", "sin(psi_a) + sin(phi_a)",
              "cos(psi_b) - cos(phi_b)", "sin(psi_b) + sin(phi_b)"],
    3: EQ1 + [F1, "cos(psi_a) - cos(phi_a)", "sin(psi_a) - sin(phi_a)",
              "cos(psi_b) - cos(phi_b)", "sin(psi_b) - sin(phi_b)"],
    4: EQ1 + [G1, "cos(phi_b) - cos(psi_a)", "sin(phi_b) + sin(psi_a)",
              "cos(psi_b) - cos(phi_a)", "sin(psi_b) + sin(phi_a)"],
    5: EQ1 + [G2, "cos(phi_b) - cos(psi_a)", "sin(phi_b) - sin(psi_a)",
              "cos(psi_b) - cos(phi_a)", "sin(psi_b) - sin(phi_a)"],
}
NAMES = {1: "double parallelogram", 2: "kite", 3: "planar 4R", 4: "parallelogram",
         5: "isosceles trapezium"}
PI = math.pi
PHI = PI - math.acos(7 / 18) / 2          # 2.5559...
SAMPLES = {1: [PI / 2, PI / 2, -PI / 2, 3 * PI / 2, 25.0],
           2: [PHI, PHI, -PHI, -PHI, 100.0], 3: [PHI, PHI, PHI, PHI, 100.0],
           4: [1.0, 2.5548573704065833, -2.5548573704065833, -1.0, 34.543472761617835],
           5: [1.0, 2.5548573704065833, 2.5548573704065833, 1.0, 34.543472761617835]}
TRANSITIONS = [("T(2^4) I", (2, 4), [PHI, PHI, -PHI, -PHI, 100.0], 2),
               ("T(2^4) II", (2, 4), [-PHI, -PHI, PHI, PHI, 100.0], 2),
               ("T(3^5) I", (3, 5), [PHI, PHI, PHI, PHI, 100.0], 2),
               ("T(3^5) II", (3, 5), [-PHI, -PHI, -PHI, -PHI, 100.0], 2),
               ("T(1^2^3) I", (1, 2, 3), [0.0, PI, 0.0, PI, 25.0], 4),
               ("T(1^2^3) II", (1, 2, 3), [PI, 0.0, PI, 0.0, 25.0], 4),
               ("T(1^4^5) I", (1, 4, 5), [0.0, PI, PI, 0.0, 25.0], 4),
               ("T(1^4^5) II", (1, 4, 5), [PI, 0.0, 0.0, PI, 25.0], 4)]


def reference_report():
    """A :class:`Report` for the default 8-link built from the hand derivations above."""
    system = EightLink().build()
    coords = system.coordinates
    modes = []
    for mid in range(1, 6):
        sample = dict(zip(coords, SAMPLES[mid]))
        chars = configuration_characteristics(system, sample)
        modes.append(Mode(id=mid, name=NAMES[mid], dof=2 if mid == 1 else 1,
                          equations=tuple(MODE_GENERATORS[mid][-4:]),
                          generators=tuple(MODE_GENERATORS[mid]), inactive_joints=(),
                          characteristics=chars, description=describe(system, chars),
                          sample=sample))
    trans = []
    for label, ids, x, _ in TRANSITIONS:
        conf = dict(zip(coords, x))
        chars = configuration_characteristics(system, conf)
        trans.append(Transition(label, ids, conf, instantaneous_dof(system, conf), chars,
                                describe(system, chars), max_residual(system, conf)))
    return Report(mechanism="eight-link", parameters=dict(system.parameters),
                  coordinates=coords, modes=tuple(modes), transitions=tuple(trans),
                  no_transitions=((2, 5), (3, 4)), system=system)


def test_reference_data_is_consistent():
    """The hand-derived samples and transitions satisfy the loop equations and their DOF."""
    system = EightLink().build()
    for mid, x in SAMPLES.items():
        assert max_residual(system, x) < 1e-9, mid
    for label, ids, x, dof in TRANSITIONS:
        assert max_residual(system, x) < 1e-9, label
        assert instantaneous_dof(system, x) == dof, label
    report = reference_report()
    assert [t.instantaneous_dof for t in report.transitions] == [2, 2, 2, 2, 4, 4, 4, 4]
    assert abs(PHI - 2.5559) < 1e-4 and not np.isnan(PHI)
