"""The four-bar plug-in: modes of the special linkages and real circuits.

Every reported configuration is checked with the loop residuals and an SVD rank; the
circuit counts with the Grashof theorem.  Mode counts and DOF against Singular's
``minAssGTZ`` of the same equations: ``test_mech_singular.py``.
"""

import json
import math

import numpy as np
import pytest

from mechanisms.analysis import analyze
from mechanisms.cli import main
from mechanisms.linkages.four_bar import FourBar, grashof, linkage_type
from mechanisms.numerics import max_residual
from test_mech_analysis import _check_schema, _svd_dof

trigfactor = pytest.importorskip("trigfactor")

PARALLELOGRAM = {}
KITE_O = dict(ground=5, crank=5, coupler=2, rocker=2)
KITE_C = dict(ground=5, crank=2, coupler=2, rocker=5)
RHOMBUS = dict(ground=3, crank=3, coupler=3, rocker=3)
GENERIC = dict(ground=5, crank=2, coupler=4, rocker="7/2")


@pytest.fixture(scope="module")
def reports():
    cases = {"parallelogram": PARALLELOGRAM, "kite OQ": KITE_O, "kite PC": KITE_C,
             "rhombus": RHOMBUS, "generic": GENERIC}
    return {k: analyze(FourBar().build(**p)) for k, p in cases.items()}


def _check_configurations(r):
    for m in r.modes:
        assert max_residual(r.system, m.sample) < 1e-8
    for t in r.transitions:
        assert max_residual(r.system, t.configuration) < 1e-9
        assert t.instantaneous_dof == _svd_dof(r.system, t.configuration)


def test_linkage_types():
    assert [linkage_type(**p) if p else linkage_type(4, 2, 4, 2)
            for p in (PARALLELOGRAM, KITE_O, KITE_C, RHOMBUS, GENERIC)] == [
        "parallelogram", "kite OQ", "kite PC", "rhombus", "generic"]


def test_parallelogram(reports):
    r = reports["parallelogram"]
    assert [(m.id, m.dof, m.name) for m in r.modes] == [(1, 1, "parallelogram"),
                                                        (2, 1, "anti-parallelogram")]
    assert r.mode(1).equations == ("theta_coupler",)          # coupler parallel to the ground
    assert [t.label for t in r.transitions] == ["T(1^2) I", "T(1^2) II"]
    for t in r.transitions:                                     # the folded configurations
        assert t.instantaneous_dof == 2
        assert abs(math.sin(t.configuration["theta_crank"])) < 1e-9
        assert t.characteristics.get("collinear")
    _check_configurations(r)
    _check_schema(json.loads(r.to_json()), r.coordinates)


@pytest.mark.parametrize("case, folded, inactive", [("kite OQ", "folded crank", ("O", "Q")),
                                                    ("kite PC", "folded rocker", ("C", "P"))])
def test_kites(reports, case, folded, inactive):
    r = reports[case]
    assert [(m.id, m.dof, m.name) for m in r.modes] == [(1, 1, "kite"), (2, 1, folded)]
    assert r.mode(1).characteristics["kite"] == ("axis OQ" if case == "kite OQ" else "axis PC")
    assert r.mode(1).inactive_joints == ()
    assert r.mode(2).inactive_joints == inactive
    assert [t.modes for t in r.transitions] == [(1, 2), (1, 2)]
    _check_configurations(r)


def test_rhombus(reports):
    r = reports["rhombus"]
    assert [(m.id, m.dof, m.name) for m in r.modes] == [
        (1, 1, "parallelogram"), (2, 1, "folded crank"), (3, 1, "folded rocker")]
    assert [t.label for t in r.transitions] == ["T(1^2)", "T(1^3)", "T(2^3)"]
    _check_configurations(r)


def test_generic_grashof_circuits_are_separate(reports):
    r = reports["generic"]
    assert [(m.id, m.dof, m.name) for m in r.modes] == [(1, 1, "general")]
    assert not r.transitions
    doc = json.loads(r.to_json())
    assert len(doc["modes"]) == 1                              # circuits do not become modes
    assert doc["grashof"]["type"] == "crank-rocker"
    circuits = doc["circuits"]
    assert len(circuits) == 2 and {c["mode"] for c in circuits} == {1}
    assert all(c["crank"] == "full rotation" for c in circuits)
    lo = [c["rocker"] for c in circuits]
    assert all(isinstance(x, list) for x in lo)
    assert max(lo[0][0], lo[1][0]) > min(lo[0][1], lo[1][1])   # disjoint rocker ranges
    for c in circuits:
        assert max_residual(r.system, c["sample_configuration"]) < 1e-8
    assert "Real assembly branches (circuits)" in r.text()


@pytest.mark.parametrize("lengths, kind", [
    ((5, 2, 4, "7/2"), "crank-rocker"), ((2, 4, 5, "9/2"), "double-crank"),
    ((5, 4, "9/2", 2), "rocker-crank"), ((5, 4, 2, "9/2"), "double-rocker"),
    ((5, 3, 4, "7/2"), "triple-rocker")])
def test_circuits_follow_grashof(lengths, kind):
    g = grashof(*lengths)
    assert g["type"] == kind
    r = analyze(FourBar().build(**dict(zip(("ground", "crank", "coupler", "rocker"), lengths))))
    assert len(r.modes) == 1
    circuits = r.section("circuits").data
    assert len(circuits) == g["expected_circuits"]
    full = [c["crank"] == "full rotation" for c in circuits]
    assert all(full) == (kind in ("crank-rocker", "double-crank"))


def test_bad_lengths():
    with pytest.raises(ValueError, match="positive"):
        FourBar().build(crank=0)
    with pytest.raises(ValueError, match="cannot be assembled"):
        FourBar().build(ground=20)


def test_cli_json_document(capsys):
    assert main(["analyze", "four-bar", "--json", "--set", "crank=2"]) == 0
    out, err = capsys.readouterr()
    doc = json.loads(out)                              # exactly one JSON document
    assert doc["mechanism"] == "four-bar" and len(doc["modes"]) == 2
    assert [c["mode"] for c in doc["circuits"]] == [1, 2]
    assert "decomposing" in err


def test_cli_out_dir(tmp_path, capsys):
    assert main(["analyze", "four-bar", "--out", str(tmp_path), "--no-gif"]) == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["modes.png", "plane.png", "report.json", "tables.txt", "transitions.png"]
    out = capsys.readouterr().out
    assert "Table 1" in out and "Grashof classification" in out
    assert np.isfinite(json.loads((tmp_path / "report.json").read_text())["circuits"][0]
                       ["sample_configuration"]["theta_crank"])
