"""Robustness checks of issue 15: no ``assert`` guards a result (it vanishes under
``python -O``), and ideals are unhashable because ``==`` is equality of ideals."""

import ast
import pathlib
import subprocess
import sys

import pytest

from trigfactor import TrigRing

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("package", ["trigfactor", "mechanisms"])
def test_no_assert_statements_in_the_packages(package):
    found = []
    for path in sorted((ROOT / package).rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Assert):
                found.append(f"{path.relative_to(ROOT)}:{node.lineno}")
    assert not found, f"assert used as a check (raise VerificationError instead): {found}"


def test_ideal_equality_is_mathematical_and_ideals_are_unhashable():
    R = TrigRing(["x"])
    I, J = R.ideal(["cos(x) - 1"]), R.ideal(["sin(x)**2", "cos(x) - 1"])
    assert I == J and I.generators != J.generators
    with pytest.raises(TypeError, match="unhashable"):
        hash(I)
    assert len({tuple(I.generators), tuple(J.generators)}) == 2     # structural keys work


def test_decomposition_verifies_under_python_O():
    code = ("from trigfactor import TrigRing; R = TrigRing(['x', 'y'], ['L']); "
            "P = R.ideal(['cos(x) - L*cos(y)', 'L**2 - 2', 'sin(x) - sin(y)']).minimal_primes(); "
            "print(len(P), P.strategy)")
    out = subprocess.run([sys.executable, "-O", "-c", code], capture_output=True, text=True,
                         timeout=300, cwd=ROOT)
    assert out.returncode == 0, out.stderr[-800:]
    n, strategy = out.stdout.split()
    ref = TrigRing(["x", "y"], ["L"]).ideal(["cos(x) - L*cos(y)", "L**2 - 2",
                                              "sin(x) - sin(y)"]).minimal_primes()
    assert int(n) == len(ref) and strategy == ref.strategy
