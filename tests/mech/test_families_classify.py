"""Classification: parametric equations, critical polynomials, cells, regions, locate.

References are hand-derived: the four-bar's loop equation with lengths a, b, c, d is
``|P + c e(y) - C|**2 = d**2`` with ``P = b e(x)``, ``C = (a, 0)``; its configuration
curve is singular exactly at the change points ``+-a +- b +- c +- d = 0`` (all four joints
collinear); the 8-link chain with ``a1 = a2`` has an extra component (its equations
coincide) and its equations are ``|A_ij B_ij|**2 = L1**2`` (the paper's Eq. (1) times
``2 a_j``).
"""

import json

import pytest
import sympy as sp

from mechanisms.cli import main
from mechanisms.errors import ParameterError
from mechanisms.families.cells import cells_1d, cells_2d, locate_cell, simplest_between
from mechanisms.families.critical import critical_polynomials
from mechanisms.families.parametric import parametric_equations
from mechanisms.registry import get_linkage

b, c, x, y, L, a1, L1 = sp.symbols("crank coupler theta_crank theta_coupler L a1 L1")


def _same_zero_set(f, g):
    return sp.simplify(f - g) == 0 or sp.simplify(f + g) == 0


def test_parametric_four_bar_matches_hand_derivation():
    eqs, dens = parametric_equations(get_linkage("four-bar"), ["crank", "coupler"],
                                     {"ground": 4, "rocker": 3}, {"crank": (1, 6),
                                                                  "coupler": (1, 6)})
    hand = (b * sp.cos(x) + c * sp.cos(y) - 4) ** 2 + (b * sp.sin(x) + c * sp.sin(y)) ** 2 - 9
    diff = sp.simplify(sp.expand_trig(sp.expand(eqs[0] - hand)))
    assert diff == 0 and dens == [1]


def test_critical_polynomials_four_bar_are_change_point_lines():
    a, d = 4, 3
    F = sp.expand((b * sp.cos(x) + c * sp.cos(y) - a) ** 2 + (b * sp.sin(x) + c * sp.sin(y))
                  ** 2 - d ** 2)
    crit = [f for f, _ in critical_polynomials([F], ["theta_crank", "theta_coupler"], [], [],
                                               ["crank", "coupler"], [1])]
    hand = [s1 * a + s2 * b + s3 * c + d for s1 in (1, -1) for s2 in (1, -1) for s3 in (1, -1)]
    for h in hand:
        assert sum(_same_zero_set(h, f) for f in crit) == 1, h
    # besides: the leading coefficients of the basis over Q(crank, coupler), links of length 0
    assert {str(f) for f in crit if not any(_same_zero_set(h, f) for h in hand)} == {
        "crank", "coupler"}


def test_critical_polynomials_eight_link_chain():
    pa, pb = sp.symbols("phi_a phi_b")

    def eq(a, u, v):     # |A B|**2 - L1**2 for the chain A-a(-cos u, sin u), B + a(cos v, sin v)
        return sp.expand((L + a * sp.cos(v) + a * sp.cos(u)) ** 2 +
                         (a * sp.sin(v) - a * sp.sin(u)) ** 2 - L1 ** 2)

    crit = critical_polynomials([eq(a1, pa, pb), eq(75, pa, pb)], ["phi_a", "phi_b"], ["L"],
                                [L], ["a1", "L1"], [a1, 1])
    found = {str(f): r for f, r in crit}
    assert any("exceptional" in s for f, r in crit if _same_zero_set(f, a1 - 75) for s in r)
    assert any(_same_zero_set(f, a1 + L1 - 75) for f, _ in crit)     # a1 + L1 = a2
    assert "denominator" in found["a1"]


def test_cells_exact():
    assert simplest_between(sp.Rational(1, 3), sp.Rational(1, 2)) == sp.Rational(2, 5)
    cells = cells_1d([x ** 2 - 2], "theta_crank", (0, 2))
    assert [cl.sample["theta_crank"] for cl in cells] == [1, None, sp.Rational(3, 2)]
    # two lines crossing at (1, 1) in (0, 2)^2: 3 columns; 5 + 4 + 5 cells
    X, Y = sp.symbols("p q")
    cells, xs = cells_2d([X - Y, X + Y - 2], ["p", "q"], {"p": (0, 2), "q": (0, 2)})
    assert xs == [1] and len(cells) == 5 + 3 + 5
    on_both = [cl for cl in cells if cl.sample == {"p": 1, "q": 1}]
    assert len(on_both) == 1 and on_both[0].dim == 0
    assert locate_cell({"p": sp.Rational(1, 2), "q": sp.Rational(1, 10)}, ["p", "q"],
                       [X - Y, X + Y - 2], xs, {"p": (0, 2), "q": (0, 2)}) == (0, 0)


def test_classify_one_parameter_end_to_end(tmp_path, capsys):
    # ground 4, coupler 4, rocker 3: in crank (2, 4) the only critical value is crank = 3
    # (a = c, b = d: the parallelogram linkage, two modes); on both sides one mode
    out = str(tmp_path / "c")
    assert main(["classify", "four-bar", "--vary", "crank", "--set", "coupler=4", "--set",
                 "ground=4", "--set", "rocker=3", "--box", "crank=2:4", "--check", "2",
                 "--workers", "2", "--json", "--no-progress", "--locate", "crank=7/2",
                 "--out", out]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["critical"] == ["crank - 3"]
    rows = {r["sample"]["crank"]: r for r in doc["regions"]}
    assert rows["3"]["modes"] == [1, 1] and rows["3"]["dimension"] == 0
    assert {n for _, n, _ in rows["3"]["signature"][:2]} == {"parallelogram",
                                                            "anti-parallelogram"}
    assert len(doc["regions"]) == 3 and doc["self_check"]["checked"] == 2
    assert doc["located"]["modes"] == [1] and doc["located"]["region"] != rows["3"]["index"]
    for r in doc["regions"]:
        assert {"signature", "modes", "sample", "conditions"} <= set(r)


@pytest.mark.parametrize("argv, words", [
    (["--vary", "zz"], "unknown parameter"),
    (["--vary", "crank", "--set", "crank=2"], "both fixed"),
    (["--vary", "crank", "--box", "crank=3:1"], "inverted"),
    (["--vary", "crank", "--box", "coupler=1:3"], "not varied"),
    (["--vary", "crank", "--vary", "coupler", "--vary", "rocker"], "one or two"),
])
def test_classify_bad_input(argv, words, capsys):
    assert main(["classify", "four-bar", *argv, "--check", "0"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert words in err[-1] and err[-1].startswith("mechanisms: error:")
