"""Crashes, hangs and limits found with hostile input (issue 15): each gives the right
answer or one clear line, through the API and the command lines."""

import json
import pickle
import random

import pytest
import sympy

from mechanisms.errors import LinkageError, LinkageSizeError
from mechanisms.files import load_linkage_file, loads
from mechanisms.model import Link, Linkage
from trigfactor import (SizeLimitError, SizeLimits, TrigFactorError, TrigParseError, TrigRing,
                        factor)
from trigfactor.cli import NO_SOLUTIONS, main as trigfactor_main
from trigfactor.core.printing import expr_str

X = TrigRing(["x"])
XYZ = TrigRing(["x", "y", "z"])


def _cli(capsys, *args):
    code = trigfactor_main(list(args))
    out = capsys.readouterr()
    return code, out.out, out.err


def _one_line_error(capsys, *args, contains=()):
    code, out, err = _cli(capsys, *args)
    assert code == 2 and out == "", (out, err)
    assert err.count("\n") == 1 and len(err) < 1200, err
    for piece in contains:
        assert piece in err, (piece, err)
    return err


# ------------------------------------------------------------------ big coefficients

def test_factor_past_python_flints_overflow(capsys):
    p = X("(cos(x) - 2**62)*(cos(x) + 2)")
    f = factor(p)
    # hand-derived: two distinct linear factors in cos(x), content 1
    assert f.constant == 1 and sorted(str(g) for g, _ in f.factors) == \
        ["cos(x) + 2", "cos(x) - 4611686018427387904"]
    assert X("cos(x) - 2**62") * X("cos(x) + 2") == p
    big = XYZ("(cos(x) + 2**70*cos(y))*(cos(x) - 2**70*cos(y) + 1)*(cos(z) - 3**50)**2")
    assert {str(g): m for g, m in factor(big).factors} == {
        "cos(x) + 1180591620717411303424*cos(y)": 1,
        "cos(x) - 1180591620717411303424*cos(y) + 1": 1, "cos(z) - 717897987691852588770249": 2}
    code, out, _ = _cli(capsys, "factor", "(cos(x) - 2**62)*(cos(x) + 2)", "--angles", "x")
    assert code == 0 and out.strip() == "(cos(x) + 2)*(cos(x) - 4611686018427387904)"


def test_decompose_past_python_flints_overflow(capsys):
    code, out, _ = _cli(capsys, "decompose", "(cos(x) - 2**62)*(cos(x) + 2)", "cos(y) - 1",
                        "--angles", "x,y", "--json")
    assert code == 0
    gens = sorted(tuple(sorted(c["trig_generators"])) for c in json.loads(out)["components"])
    # one component per factor in x, each with cos(y) = 1 (complex points for cos(x) = 2**62)
    assert len(gens) == 2 and all("cos(y) - 1" in g for g in gens) and any("cos(x) + 2" in g for g in gens) and \
        any("cos(x) - 4611686018427387904" in g for g in gens)


def test_integers_of_more_than_4300_digits_print(capsys):
    p = X("10**5000*cos(x)")
    assert str(p) == "1" + "0" * 5000 + "*cos(x)"
    assert str(X("cos(x)/10**5000 + 1")) == "cos(x)/1" + "0" * 5000 + " + 1"
    assert X.parse(str(p)) == p and X.from_cs(expr_str(p.to_cs())) == p
    for to in ("multiple-angle", "cs", "half-tangent"):
        code, out, _ = _cli(capsys, "convert", "10**5000*cos(x)", "--angles", "x", "--to", to)
        assert code == 0 and "1" + "0" * 5000 in out
    code, out, _ = _cli(capsys, "factor", "10**5000*(cos(x) + 1)*cos(x)", "--angles", "x", "--json")
    # 1 + cos(x) = 2*cos(x/2)**2 (half angles by default)
    assert code == 0 and json.loads(out)["constant"] == "2" + "0" * 5000


# ------------------------------------------------------------------ size limits

def test_multiples_are_bounded_jointly_across_angles(capsys):
    with pytest.raises(SizeLimitError, match="max_terms = 2000000") as info:
        XYZ("cos(300*x + 300*y + 300*z)")
    assert isinstance(info.value, TrigFactorError) and isinstance(info.value, ValueError)
    _one_line_error(capsys, "convert", "cos(300*x+300*y+300*z)", "--angles", "x,y,z",
                    contains=["max_terms = 2000000", "SizeLimitError" * 0])
    # within the limits it is computed: checked numerically at a random point
    p = XYZ("cos(20*x + 20*y - 20*z)")
    rng = random.Random(7)
    pt = {a: rng.uniform(-3, 3) for a in "xyz"}
    assert abs(p.evaluate(pt) - sympy.cos(20 * (pt["x"] + pt["y"] - pt["z"]))) < 1e-9


@pytest.mark.parametrize("text, floats, piece", [
    ("9**9**9", "error", "max_digits = 100000"),
    ("1e999999999", "decimal", "max_digits = 100000"),
    ("1e-999999999*cos(x)", "decimal", "max_digits"),
    ("cos(x)**1000000000", "error", "max_exponent = 1000"),
    ("(cos(x) + 1)**-1000000000", "error", "max_exponent"),
    ("(1 + cos(x))**(10**9/2)", "error", "max_exponent"),
    ("2**(-10**9)*cos(x)", "error", "max_digits"),
    ("(2**99999)*(2**99999)*(2**99999)*(2**99999)", "error", "max_digits"),
    ("(" * 300 + "cos(x)" + ")" * 300, "error", "max_depth = 100"),
    ("0" + "-" * 300 + "cos(x)", "error", "max_depth"),
    ("cos(1001*x)", "error", "max_multiple = 1000"),
])
def test_size_limits(capsys, text, floats, piece):
    with pytest.raises(SizeLimitError, match=piece.replace("(", r"\(")):
        X.parse(text, floats=floats)
    _one_line_error(capsys, "factor", text, "--angles", "x", "--floats", floats, contains=[piece])


def test_powers_of_elements_are_bounded():
    c = X.cos("x")
    assert c ** 3 == X("cos(x)**3")
    with pytest.raises(SizeLimitError, match="max_exponent = 1000"):
        c ** 1_000_000_000
    with pytest.raises(SizeLimitError, match="max_digits = 100000"):
        X.constant(3) ** 1_000_000_000
    with pytest.raises(SizeLimitError, match="max_exponent"):
        X.parse(sympy.cos(sympy.Symbol("x")) ** 1_000_000_000)      # a sympy caller's input


def test_exact_float_mode_and_overflowing_literals():
    with pytest.raises(TrigParseError, match="not finite as a double"):
        X.parse("1e999999999", floats="exact")
    assert X.parse("1e-3*cos(x)", floats="decimal") == X("cos(x)/1000")


def test_limits_belong_to_the_ring():
    small = SizeLimits(max_exponent=10, max_terms=50)
    R = TrigRing(["x", "y"], limits=small)
    assert R is not TrigRing(["x", "y"]) and R is TrigRing(["x", "y"], limits=SizeLimits(
        max_exponent=10, max_terms=50))
    assert str(R("cos(x)**10")) == str(TrigRing(["x", "y"])("cos(x)**10"))
    with pytest.raises(SizeLimitError, match="max_exponent = 10"):
        R("cos(x)**11")
    with pytest.raises(SizeLimitError, match="max_terms = 50"):
        R("cos(10*x + 10*y)")
    with pytest.raises(SizeLimitError, match="max_text = 40"):
        TrigRing(["x"], limits=SizeLimits(max_text=40))("cos(x)" + " + cos(x)" * 10)
    with pytest.raises(SizeLimitError, match="max_terms = 50"):
        R("(1 + cos(x) + sin(y))**4*(1 + cos(2*y) + sin(3*x))**4")
    # derived rings and pickles keep the limits
    assert R.half_angle_ring().limits is small and R.unit_ring().limits is small
    assert pickle.loads(pickle.dumps(R)) is R
    with pytest.raises(SizeLimitError, match="max_angles = 64"):
        TrigRing([f"a{i}" for i in range(65)])
    with pytest.raises(TrigParseError, match="positive integer"):
        SizeLimits(max_terms=0)


# ------------------------------------------------------------------ messages

def test_errors_do_not_repeat_a_huge_input(capsys):
    huge = "cos(x) + " * 100_000 + "cos(x)@2"
    with pytest.raises(TrigParseError) as info:
        X.parse(huge)
    msg = str(info.value)
    assert len(msg) < 400 and "'@'" in msg and "(900008 characters)" in msg
    for text, piece in [("cos(x) + " * 5_000 + "q", "unknown symbol 'q'"),
                        ("1/(" + "cos(x) + " * 2_000 + "1)", "division by the non-constant"),
                        ("tan(" + "x + " * 5_000 + "x)", "the function tan")]:
        with pytest.raises(TrigParseError, match=piece) as info:
            X.parse(text)
        assert len(str(info.value)) < 600, str(info.value)[:200]
    err = _one_line_error(capsys, "convert", "cos(x) + " * 5_000 + "q", "--angles", "x")
    assert "unknown symbol 'q'" in err


def test_division_by_zero_says_so(capsys):
    for text in ("1/0", "cos(x)/(cos(x) - cos(x))", "0**(-1)", "1/0.0"):
        with pytest.raises(TrigParseError, match="division by zero"):
            X.parse(text, floats="decimal")
    with pytest.raises(TrigParseError, match="division by zero"):
        X.parse(sympy.Integer(1) / 0)              # sympy's zoo from a Python caller
    _one_line_error(capsys, "convert", "1/0", "--angles", "x", contains=["division by zero"])


def test_inconsistent_system_says_it_has_no_solutions(capsys):
    code, out, err = _cli(capsys, "decompose", "cos(x) - 1", "cos(x) + 1", "--angles", "x")
    assert code == 0 and out.strip() == NO_SOLUTIONS and "no solutions" in NO_SOLUTIONS
    code, out, _ = _cli(capsys, "decompose", "cos(x)**2 + sin(x)**2 - 2", "--angles", "x", "--json")
    doc = json.loads(out)
    assert code == 0 and doc["components"] == [] and doc["message"] == NO_SOLUTIONS


# ------------------------------------------------------------------ mechanisms

FOUR_BAR = """
name = "four-bar"
frame = { ground = "ground" }
[parameters]
a = 4
b = 2
[[links]]
name = "ground"
points = { O = [0, 0], C = ["a", 0] }
[[links]]
name = "crank"
points = { O = [0, 0], P = ["b", 0] }
[[links]]
name = "coupler"
points = { P = [0, 0], Q = ["a", 0] }
[[links]]
name = "rocker"
points = { C = [0, 0], Q = ["b", 0] }
"""


@pytest.mark.parametrize("old, new, piece", [
    ("a = 4", 'a = "1e999999999"', "max_digits"),
    ("a = 4", 'a = "9" ', None),
    ('P = ["b", 0]', 'P = ["b**999999999", 0]', "max_exponent"),
    ('P = ["b", 0]', 'P = ["9**9**9", 0]', "max_digits"),
    ('P = ["b", 0]', 'P = ["1e999999999", 0]', "max_digits"),
    ("a = 4", "a = " + "9" * 5000, "too large to read"),
])
def test_size_limits_inside_description_files(old, new, piece):
    text = FOUR_BAR.replace(old, new, 1)
    if piece is None:
        assert loads(text, source="fb.toml").parameters["a"] == 9
        return
    with pytest.raises(LinkageSizeError, match=piece) as info:
        loads(text, source="fb.toml").build()
    assert str(info.value).startswith("fb.toml: ") and isinstance(info.value, SizeLimitError)
    assert len(str(info.value)) < 400


def test_angle_entries_are_bounded():
    text = FOUR_BAR + '[angles]\ncrank = "999999999*phi"\n'
    with pytest.raises(LinkageSizeError, match="max_multiple = 1000"):
        loads(text.replace("[[links]]", "[[links]]", 1), source="fb.toml").build()
    with pytest.raises(LinkageError, match="integer combination"):
        loads(FOUR_BAR + '[angles]\ncrank = "(phi + psi)**1000"\n', source="fb.toml").build()


def test_set_past_the_limits():
    lf = loads(FOUR_BAR, source="fb.toml")
    with pytest.raises(LinkageSizeError, match="fb.toml: --set a: .*max_digits"):
        lf.build(a="1e999999999")


def test_out_is_checked_before_the_analysis(tmp_path, capsys, monkeypatch):
    from mechanisms.cli import main
    (tmp_path / "fb.toml").write_text(FOUR_BAR)
    (tmp_path / "taken").write_text("x")
    monkeypatch.chdir(tmp_path)
    for out, piece in (("taken", "exists and is not a directory"),
                       ("taken/sub", "cannot write there")):
        assert main(["analyze", "fb.toml", "--out", out]) == 1
        err = capsys.readouterr().err
        assert err == f"mechanisms: error: --out {out}: {piece}" + err.split(piece, 1)[1], err
        assert "building" not in err and err.count("\n") == 1


def test_encodings_name_the_file(tmp_path):
    bad = tmp_path / "latin.toml"
    bad.write_bytes(FOUR_BAR.replace('"four-bar"', '"f\xf6ur-bar"').encode("latin-1"))
    with pytest.raises(LinkageError, match=r"latin\.toml: not UTF-8 text: byte 0xf6 at offset \d+ "
                                           r"\(line 2\)"):
        load_linkage_file(bad)
    bom = tmp_path / "bom.json"
    plain = loads(FOUR_BAR, source="fb.toml").linkage()
    data = {"name": "four-bar", "frame": {"ground": "ground"}, "parameters": {"a": 4, "b": 2},
            "links": [{"name": k.name, "points": {p: [str(c) for c in xy] for p, xy in k.points}}
                      for k in plain.links]}
    bom.write_bytes(b"\xef\xbb\xbf" + json.dumps(data).encode())
    assert load_linkage_file(bom).linkage() == plain
    bom_toml = tmp_path / "bom.toml"
    bom_toml.write_bytes(b"\xef\xbb\xbf" + FOUR_BAR.encode())
    assert load_linkage_file(bom_toml).linkage() == plain
    assert loads("\ufeff" + FOUR_BAR, source="fb.toml").linkage() == plain


def test_zero_length_link():
    with pytest.raises(LinkageError, match="link 'crank' has zero length: its points O, P are all "
                                           r"at \(0, 0\)"):
        Linkage("x", [Link("ground", {"O": (0, 0), "C": (4, 0)}), Link("crank", {"O": (0, 0), "P": (0, 0)}),
                      Link("coupler", {"P": (0, 0), "Q": (4, 0)}), Link("rocker", {"C": (0, 0), "Q": (2, 0)})],
                frame={"ground": "ground"})
    # also when the parameters make it so, and in a file (naming the entry)
    with pytest.raises(LinkageError, match=r"fb.toml: links\[1\] \(crank\): link 'crank' has zero length"):
        loads(FOUR_BAR.replace("b = 2", "b = 0"), source="fb.toml")


def test_plane_naming_one_angle_twice():
    text = 'plane = ["theta_crank", "theta_crank"]\n' + FOUR_BAR
    with pytest.raises(LinkageError, match="fb.toml: plane: names the angle 'theta_crank' twice"):
        loads(text, source="fb.toml")
    from mechanisms.base import system_from_linkage
    with pytest.raises(LinkageError, match="names the same angle twice"):
        system_from_linkage(loads(FOUR_BAR, source="fb.toml").linkage(),
                            plane=("theta_crank", "theta_crank"))


def test_one_angle_given_to_two_links():
    text = FOUR_BAR.replace('name = "four-bar"', 'name = "four-bar"\nangles = { crank = "phi", '
                                                 'coupler = "pi - phi" }')
    with pytest.raises(LinkageError, match="fb.toml: angles: angle 'phi' is given to links 'crank' "
                                           "and 'coupler'"):
        loads(text, source="fb.toml").build()
    ok = FOUR_BAR.replace('name = "four-bar"', 'name = "four-bar"\nangles = { crank = "phi", '
                                               'coupler = "pi - psi" }')
    assert loads(ok, source="fb.toml").build().coordinates == ("phi", "psi")


def _ladder(rungs):
    """A ladder of ``rungs`` stacked parallelograms as description data: 3 rungs + 1 links."""
    d = {"name": "ladder", "frame": {"ground": "ground"}, "parameters": {"leg": 3, "width": 4},
         "links": [{"name": "ground", "points": {"A0": [0, 0], "B0": ["width", 0]}}]}
    for k in range(1, rungs + 1):
        d["links"] += [{"name": f"legA{k}", "points": {f"A{k-1}": [0, 0], f"A{k}": ["leg", 0]}},
                       {"name": f"legB{k}", "points": {f"B{k-1}": [0, 0], f"B{k}": ["leg", 0]}},
                       {"name": f"rung{k}", "points": {f"A{k}": [0, 0], f"B{k}": ["width", 0]}}]
    return d


def test_description_files_obey_the_angle_and_variable_limits():
    """SizeLimits.max_angles (64) bounds the links before any work (73 links ran for minutes
    in the loop builder); max_variables the sliders; the entry is named."""
    limit = SizeLimits().max_angles
    assert len(_ladder(21)["links"]) - 1 <= limit < len(_ladder(22)["links"]) - 1
    loads(json.dumps(_ladder(21)), "json", source="l.json")          # 63 angles: read
    with pytest.raises(LinkageSizeError) as info:
        loads(json.dumps(_ladder(24)), "json", source="l.json")
    assert str(info.value) == ("l.json: links: 73 links give 72 angles, above the limit "
                               "max_angles = 64 (see trigfactor.SizeLimits)")
    assert isinstance(info.value, SizeLimitError)
    sliders = "".join(f'[[sliders]]\nname = "s{i}"\npoint = "P"\nguide = "ground"\n'
                      f'through = "O"\ndirection = [1, 0]\n'
                      for i in range(SizeLimits().max_variables + 1))
    with pytest.raises(LinkageSizeError, match=r"^fb\.toml: sliders: 65 sliders give 65 "
                                               r"variables, above the limit max_variables = 64"):
        loads(FOUR_BAR + sliders, source="fb.toml")


def test_description_text_obeys_max_text(tmp_path):
    limit = SizeLimits().max_text
    with pytest.raises(LinkageSizeError, match=rf"^fb\.toml: a description of {limit + 1} "
                                               rf"characters, above the limit max_text"):
        loads(FOUR_BAR + " " * (limit + 1 - len(FOUR_BAR)), source="fb.toml")
    big = tmp_path / "big.json"
    with open(big, "wb") as fh:                   # refused from its size, before reading it
        fh.seek(4 * limit + 8)
        fh.write(b"{}")
    with pytest.raises(LinkageSizeError, match=r"big\.json: a file of at least \d+ characters"):
        load_linkage_file(big)


def test_mechanisms_cli_names_a_size_limit_in_one_line(tmp_path, capsys):
    from mechanisms.cli import main
    path = tmp_path / "ladder.json"
    path.write_text(json.dumps(_ladder(24)))
    assert main(["analyze", str(path)]) == 1
    err = capsys.readouterr().err
    assert err == f"mechanisms: error: {path}: links: 73 links give 72 angles, above the limit " \
                  "max_angles = 64 (see trigfactor.SizeLimits)\n"
