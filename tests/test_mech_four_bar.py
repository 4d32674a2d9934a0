"""The four-bar plug-in and the generic analysis on it (modes named from characteristics)."""

import json
import math

import pytest

from mechanisms.analysis import analyze
from mechanisms.cli import main
from mechanisms.linkages.four_bar import FourBar
from mechanisms.numerics import max_residual
from test_mech_analysis import _check_schema, _svd_dof

trigfactor = pytest.importorskip("trigfactor")


@pytest.fixture(scope="module")
def four_bar_report():
    return analyze(FourBar().build())


def test_four_bar_parallelogram(four_bar_report):
    r = four_bar_report
    assert sorted(m.name for m in r.modes) == ["anti-parallelogram", "parallelogram"]
    assert all(m.dof == 1 for m in r.modes)
    par = next(m for m in r.modes if m.name == "parallelogram")
    assert par.equations == ("theta_coupler",)          # coupler parallel to the ground
    assert [t.label for t in r.transitions] == ["T(1^2) I", "T(1^2) II"]
    for t in r.transitions:
        assert max_residual(r.system, t.configuration) < 1e-9
        assert t.instantaneous_dof == _svd_dof(r.system, t.configuration) == 2
        assert abs(math.sin(t.configuration["theta_crank"])) < 1e-9     # folded on the ground line
        assert t.characteristics.get("collinear")
    _check_schema(json.loads(r.to_json()), r.coordinates)


def test_four_bar_generic_lengths():
    r = analyze(FourBar().build(ground=5, crank=2, coupler=4, rocker="7/2"))
    assert len(r.modes) == 1 and r.modes[0].dof == 1 and not r.transitions


def test_cli_json_document(capsys):
    assert main(["analyze", "four-bar", "--json", "--set", "crank=2"]) == 0
    out, err = capsys.readouterr()
    doc = json.loads(out)                              # exactly one JSON document
    assert doc["mechanism"] == "four-bar" and len(doc["modes"]) == 2
    assert "decomposing" in err


def test_cli_out_dir(tmp_path, capsys):
    assert main(["analyze", "four-bar", "--out", str(tmp_path), "--no-gif"]) == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["modes.png", "plane.png", "report.json", "tables.txt", "transitions.png"]
    assert "Table 1" in capsys.readouterr().out
