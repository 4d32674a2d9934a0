"""``mechanisms equations``: the loop equations for another system, checked by that system.

The Singular output is fed to Singular as it is printed and ``minAssGTZ`` must find as
many components as the analysis (6 for the 8-link, 18 for three chains); the Macaulay2
output is read by Macaulay2 (when installed) and its ideal has the analysis's dimension
count; the polynomials vanish at every mode's sample.
"""

import json
import shutil
import subprocess

import numpy as np
import pytest

from mechanisms.analysis import analyze
from mechanisms.cli import main
from mechanisms.equations import cs_variables, render
from mechanisms.linkages.eight_link import EightLink
from mechanisms.linkages.k_chains import KChains


@pytest.fixture(scope="module")
def singular():
    from trigfactor.backends import singular
    if not singular.available():
        pytest.skip("Singular is not installed: the cross-check needs it on PATH")
    return singular


@pytest.mark.parametrize("plugin, params, count", [(EightLink, {}, 6), (KChains, {"k": 3}, 18)],
                         ids=["eight-link", "three chains"])
def test_singular_output_read_by_singular(singular, plugin, params, count):
    system = plugin().build(**params)
    script = render(system, "singular")
    out = singular.run(script + '\nLIB "primdec.lib";\nlist P = minAssGTZ(I);\n'
                       'print(size(P));', timeout=120)
    assert int(out.split()[-1]) == count
    if plugin is EightLink:
        assert analyze(system).components == count


def test_json_polynomials_vanish_on_the_samples(capsys):
    report = analyze(EightLink().build())
    assert main(["equations", "eight-link", "--format", "json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["ring_variables"] == list(cs_variables(report.system))
    import sympy as sp
    syms = [sp.Symbol(v) for v in data["ring_variables"]]
    fns = [sp.lambdify(syms, sp.parse_expr(p)) for p in data["equations"] + data["circle_relations"]]
    for m in report.modes:
        vals = [m.sample["L"]] + [f(m.sample[a]) for a in reversed(report.system.angles)
                                  for f in (np.cos, np.sin)]
        assert max(abs(f(*vals)) for f in fns) < 1e-8, m.name


@pytest.mark.skipif(shutil.which("M2") is None, reason="Macaulay2 is not installed")
def test_macaulay2_output_read_by_macaulay2():
    text = render(EightLink().build(), "macaulay2")
    run = subprocess.run(["M2", "--script", "/dev/stdin"], input=text + "\nprint dim I;\n",
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert run.stdout.split()[-1] == "2"      # the double parallelogram: 2-DOF


def test_unknown_format_and_sympy_output(capsys):
    assert main(["equations", "eight-link", "--format", "maple"]) == 2
    assert main(["equations", "eight-link", "--format", "sympy"]) == 0
    out = capsys.readouterr().out
    assert out.count("L**2 + 90*L*c_phi_a") == 1 and "circle_relations = [" in out
