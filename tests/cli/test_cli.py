"""The trigfactor command line: outputs parse back, errors are one line with exit status 2."""

import json
import subprocess
import sys

import pytest
import sympy

from trigfactor import TrigRing
from trigfactor.cli import main


def run(argv, capsys):
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


def test_factor_json_is_parsable_and_multiplies_back(capsys):
    code, out, err = run(["factor", "cos(phi_a) - cos(psi_a)", "--angles", "phi_a,psi_a", "--json"], capsys)
    assert code == 0 and not err
    doc = json.loads(out)
    assert doc["constant"] == "-2"
    exprs = sorted(f["expr"] for f in doc["factors"])
    assert exprs == ["sin(phi_a/2 + psi_a/2)", "sin(phi_a/2 - psi_a/2)"]
    # the product of the parsed factors equals the input numerically
    phi, psi = sympy.symbols("phi_a psi_a")
    prod = sympy.Rational(doc["constant"])
    for f in doc["factors"]:
        prod *= sympy.sympify(f["expr"], locals={"phi_a": phi, "psi_a": psi}) ** f["multiplicity"]
    val = prod.subs({phi: 0.7, psi: -1.3}).evalf()
    assert abs(val - (sympy.cos(0.7) - sympy.cos(-1.3))) < 1e-12


def test_convert_forms_round_trip(capsys):
    R = TrigRing(["phi"], ["L"])
    code, out, _ = run(["convert", "L*cos(phi)**3", "--angles", "phi", "--vars", "L", "--to", "cs", "--json"], capsys)
    doc = json.loads(out)
    assert R.from_cs(doc["expr"]) == R("L*cos(phi)**3")
    code, out, _ = run(["convert", "L*cos(phi)**3", "--angles", "phi", "--vars", "L", "--json"], capsys)
    assert R(json.loads(out)["expr"]) == R("L*cos(phi)**3")
    code, out, _ = run(["convert", "L*cos(phi)**3", "--angles", "phi", "--vars", "L",
                        "--to", "half-tangent", "--json"], capsys)
    doc = json.loads(out)
    assert R.from_half_tangent(doc["numerator"], doc["exponents"]) == R("L*cos(phi)**3")


@pytest.mark.parametrize("argv, piece", [
    (["factor", "tan(phi)", "--angles", "phi"], "tan"),
    (["convert", "cos(phi**2)", "--angles", "phi"], "phi**2"),
    (["factor", "cos(x)", "--angles", "phi"], "'x'"),
    (["factor", "0.5*cos(phi)", "--angles", "phi"], "floating-point"),
    (["factor", "", "--angles", "phi"], "empty"),
])
def test_bad_input_is_one_line_and_status_2(argv, piece, capsys):
    code, out, err = run(argv, capsys)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and piece in err and "Traceback" not in err


def test_default_command_is_appendix_b(capsys):
    code, out, _ = run([], capsys)
    assert code == 0
    assert "135*cos(2*phi_a) + 135*cos(2*psi_a) - 306*cos(phi_a - psi_a) + 295*cos(phi_a + psi_a) - 281" in out


def test_console_script_runs_without_traceback():
    proc = subprocess.run([sys.executable, "-m", "trigfactor.cli", "factor", "exp(phi)", "--angles", "phi"],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "exp" in proc.stderr and "Traceback" not in proc.stderr


def test_decompose_json_components_contain_the_input(capsys):
    code, out, _ = run(["decompose", "cos(x) - cos(y)", "--angles", "x,y", "--json"], capsys)
    assert code == 0
    doc = json.loads(out)
    R = TrigRing(["x", "y"])
    assert [c["dimension"] for c in doc["components"]] == [1, 1]
    for comp in doc["components"]:
        ideal = R.ideal(comp["trig_generators"])
        assert ideal.contains(R("cos(x) - cos(y)"))
        assert "c_y**2 + s_y**2 - 1" in comp["groebner_basis"]
    # the two components are x = y and x = -y
    signs = sorted(R.ideal(c["trig_generators"]).contains("sin(x) - sin(y)") for c in doc["components"])
    assert signs == [False, True]
