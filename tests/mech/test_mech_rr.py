"""The n-RR planar parallelogram: motion mode and structure modes ([42]).

(Components and DOF against Singular's ``minAssGTZ``: ``test_mech_singular.py``.)

Expected from the geometry (module docstring of ``rr_parallelogram``): the translation
mode always; with triangular (concyclic) platforms of circumradius ``r0`` two rigid
configurations at ``phi = +-phi0``, ``2 sin(phi0/2) = leg / r0``, when ``leg < 2 r0``, one
(``phi = pi``) at ``leg = 2 r0``, none beyond; with collinear platforms none.
"""

import json
import math

import numpy as np
import pytest
import sympy as sp

from mechanisms.analysis import analyze
from mechanisms.cli import main
from mechanisms.errors import ParameterError
from mechanisms.linkages.rr_parallelogram import (RRParallelogram, circumradius, platform_points,
                                                  structure_angle)
from mechanisms.numerics import max_residual
from test_mech_analysis import _svd_dof

trigfactor = pytest.importorskip("trigfactor")


def run(**params):
    return analyze(RRParallelogram().build(**params))


def _phi0(leg, width=4, height=4):
    r0 = float(circumradius(width, height))
    return 2 * math.asin(leg / (2 * r0))


def test_platform_geometry():
    for n in range(3, 7):
        pts = platform_points(n, 4, 4)
        centre = np.array([2.0, 1.5])                       # circumcentre of (0,0), (4,0), (2,4)
        assert np.allclose([np.hypot(*(np.array(p, float) - centre)) for p in pts], 2.5)
        assert len(set(pts)) == n
    assert all(y == 0 for _, y in platform_points(5, 4, 0))
    assert structure_angle(3, 4, 4) == (sp.Rational(7, 25), sp.Rational(24, 25))
    assert structure_angle(6, 4, 4) is None and structure_angle(3, 4, 0) is None


def test_triangular_default_two_structure_modes():
    r = run()
    assert [(m.id, m.dof, m.name) for m in r.modes] == [
        (1, 1, "motion (translation)"), (2, 0, "structure, platform at +73.7 deg"),
        (3, 0, "structure, platform at -73.7 deg")]
    motion = r.mode(1)
    assert set(motion.characteristics["chains"].values()) == {"parallelogram"}
    assert motion.inactive_joints == () and motion.equations == ("phi",)
    assert _svd_dof(r.system, motion.sample) == 1          # over-constrained, yet mobile
    rows = r.section("structure_configurations").data
    phis = sorted(row["configuration"]["phi"] for row in rows)
    assert np.allclose(phis, [-_phi0(3), _phi0(3)], atol=1e-9)
    for m in r.modes[1:]:
        assert len(m.inactive_joints) == len(r.system.joints)     # a structure: all inactive
        assert max_residual(r.system, m.sample) < 1e-9
        assert _svd_dof(r.system, m.sample) == 0                  # isolated and rigid
        assert m.sample["phi"] in (pytest.approx(_phi0(3)), pytest.approx(-_phi0(3)))
    assert not r.transitions and len(r.no_transitions) == 3


@pytest.mark.parametrize("n", [3, 4])
def test_collinear_platforms_have_no_structure_mode(n):
    r = run(n=n, height=0)
    assert [(m.dof, m.name) for m in r.modes] == [(1, "motion (translation)")]
    assert r.section("structure_configurations").data == []


@pytest.mark.parametrize("leg, count", [(2, 2), (5, 1), (6, 0)])
def test_structure_configurations_follow_the_circumradius(leg, count):
    r = run(leg=leg)
    rows = r.section("structure_configurations").data
    assert len(rows) == count
    for row in rows:
        x = row["configuration"]
        assert abs(abs(x["phi"]) - _phi0(leg)) < 1e-9 and max_residual(r.system, x) < 1e-9
    if leg == 2:                      # irrational phi0: one component over Q, two real points
        assert [m.dof for m in r.modes] == [1, 0]
    if leg == 6:
        assert [d["dof"] for d in r.discarded] == [0]


@pytest.mark.parametrize("n", [4, 5])
def test_more_legs_on_the_circle(n):
    r = run(n=n)
    assert [m.dof for m in r.modes] == [1, 0, 0]
    assert len(r.mode(1).characteristics["chains"]) == n * (n - 1) // 2


def test_two_legs_is_a_four_bar():
    r = run(n=2)
    assert sorted(m.name for m in r.modes) == ["anti-parallelogram", "motion (translation)"]
    assert len(r.transitions) == 2 and all(t.instantaneous_dof == 2 for t in r.transitions)


def test_bad_parameters():
    for bad in ({"n": 7}, {"n": "5/2"}, {"leg": 0}, {"width": -1}):
        with pytest.raises(ParameterError):
            RRParallelogram().build(**bad)


def test_cli_json(capsys):
    assert main(["analyze", "rr-parallelogram", "--json", "--set", "leg=2"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["mechanism"] == "rr-parallelogram" and doc["parameters"]["leg"] == "2"
    assert len(doc["structure_configurations"]) == 2
    assert [m["dof"] for m in doc["modes"]] == [1, 0]
