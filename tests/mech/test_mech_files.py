"""Linkage description files (TOML and JSON): the examples, --set, and the error messages.

The four-bar and the 8-link written as files must give the same modes, DOF and
transitions as their plug-ins.  The file 8-link uses the generic coordinates
``theta_<link>`` (``theta_AA1 = pi - phi_a`` ...), so its configurations are compared with
the plug-in's through the world positions of the joints, which do not depend on the
coordinates.
"""

import json
import math
import os
import sys
import textwrap

import numpy as np
import pytest

from mechanisms.analysis import analyze
from mechanisms.cli import main
from mechanisms.errors import LinkageError, ParameterError
from mechanisms.files import load_linkage_file, loads
from mechanisms.linkages.four_bar import FourBar
from mechanisms.linkages.rr_parallelogram import RRParallelogram
from mechanisms.linkages.slider_crank import SliderCrank
from mechanisms.numerics import max_residual
from test_mech_analysis import _svd_dof, plugin_report

trigfactor = pytest.importorskip("trigfactor")

EXAMPLES = os.path.join(os.path.dirname(__file__), os.pardir, os.pardir, "examples")
FOUR_BAR = os.path.join(EXAMPLES, "four_bar.toml")
BUDGET = float(os.environ.get("MECHANISMS_TEST_BUDGET", "240"))   # fails, never skips, past it

BASE = textwrap.dedent('''\
    name = "four-bar"
    frame = { ground = "ground" }
    [parameters]
    a = 4
    b = 2
    c = 4
    d = 2
    [[links]]
    name = "ground"
    points = { O = [0, 0], C = ["a", 0] }
    [[links]]
    name = "crank"
    points = { O = [0, 0], P = ["b", 0] }
    [[links]]
    name = "coupler"
    points = { P = [0, 0], Q = ["c", 0] }
    [[links]]
    name = "rocker"
    points = { C = [0, 0], Q = ["d", 0] }
    ''')


def test_issue_example_is_the_example_file():
    with open(FOUR_BAR) as fh:
        body = [ln for ln in fh.read().splitlines() if ln and not ln.startswith("#")]
    assert [ln.split("#")[0].rstrip() for ln in body] == BASE.splitlines()


def _same_report(a, b, positions=False):
    """Same DOF, characteristics and transitions (by coordinates, or by joint positions)."""
    key = lambda m: (m.dof, tuple(sorted(set(m.characteristics["chains"].values()))),
                     tuple(sorted(m.characteristics["symmetries"])), m.inactive_joints)
    assert sorted(map(key, a.modes)) == sorted(map(key, b.modes))
    ids = {ma.id: next(mb.id for mb in b.modes if key(mb) == key(ma)) for ma in a.modes}
    assert len(set(ids.values())) == len(ids)

    def where(report, t):
        if not positions:
            return np.array([t.configuration[n] for n in report.coordinates])
        pos = report.system.positions(t.configuration)
        return np.concatenate([pos[p] for p in sorted(pos)])
    left = sorted((tuple(sorted(ids[i] for i in t.modes)), t.instantaneous_dof,
                   tuple(np.round(where(a, t), 6))) for t in a.transitions)
    right = sorted((t.modes, t.instantaneous_dof, tuple(np.round(where(b, t), 6)))
                   for t in b.transitions)
    assert len(left) == len(right)
    for (m1, d1, x1), (m2, d2, x2) in zip(left, right):
        assert m1 == m2 and d1 == d2
        assert np.allclose(np.sin(np.subtract(x1, x2) / 2) if not positions else
                           np.subtract(x1, x2), 0, atol=1e-6)
    assert sorted(tuple(sorted((ids[p], ids[q]))) for p, q in a.no_transitions) == sorted(
        tuple(sorted(p)) for p in b.no_transitions)


@pytest.mark.parametrize("name", ["four_bar.toml", "four_bar.json"])
def test_four_bar_file_matches_plugin(name):
    lf = load_linkage_file(os.path.join(EXAMPLES, name))
    system = lf.build()
    plug = FourBar().build()
    assert system.coordinates == plug.coordinates
    assert [str(e) for e in system.equations] == [str(e) for e in plug.equations]
    r, p = analyze(system), analyze(plug)
    assert sorted(m.name for m in r.modes) == ["anti-parallelogram", "parallelogram"]
    _same_report(r, p)
    for t in r.transitions:
        assert max_residual(r.system, t.configuration) < 1e-9
        assert t.instantaneous_dof == _svd_dof(r.system, t.configuration) == 2


def test_set_overrides_with_rationals():
    lf = load_linkage_file(FOUR_BAR)
    system = lf.build(a="5", d="7/2")
    assert system.parameter_dict == {"a": 5, "b": 2, "c": 4, "d": trigfactor_rational(7, 2)}
    r = analyze(system)
    assert len(r.modes) == 1 and r.modes[0].dof == 1 and not r.transitions
    with pytest.raises(ParameterError, match=r"four_bar.toml: --set e: unknown parameter"):
        lf.build(e=1)
    with pytest.raises(ParameterError, match=r"--set a: expected an exact number"):
        lf.build(a="x")


def trigfactor_rational(p, q):
    import sympy as sp
    return sp.Rational(p, q)


@pytest.fixture(scope="module")
def eight_link_reports():
    lf = load_linkage_file(os.path.join(EXAMPLES, "eight_link.toml"))
    try:
        return analyze(lf.build(), timeout=BUDGET), plugin_report()   # the plug-in's: shared
    except trigfactor.TimeoutExceeded as exc:   # never a skip: it would hide the paper's results
        pytest.fail(f"the 8-link decomposition took more than {BUDGET:g} s ({exc}); "
                    "set MECHANISMS_TEST_BUDGET to wait longer", pytrace=False)


def test_eight_link_file_matches_plugin(eight_link_reports):
    r, p = eight_link_reports
    assert r.coordinates == ("theta_AA1", "theta_AA2", "theta_BB1", "theta_BB2", "L")
    assert [m.dof for m in r.modes] == [2, 1, 1, 1, 1]
    assert [m.inactive_joints for m in r.modes].count(("A", "B")) == 1
    _same_report(r, p, positions=True)
    assert sorted(t.instantaneous_dof for t in r.transitions) == [2, 2, 2, 2, 4, 4, 4, 4]
    for t in r.transitions:
        assert max_residual(r.system, t.configuration) < 1e-8
        assert t.instantaneous_dof == _svd_dof(r.system, t.configuration)
        assert t.configuration["L"] in (pytest.approx(25), pytest.approx(100))


def test_rr_parallelogram_file_matches_plugin():
    lf = load_linkage_file(os.path.join(EXAMPLES, "rr_parallelogram.toml"))
    r, p = analyze(lf.build()), analyze(RRParallelogram().build())
    assert r.coordinates == ("theta_leg1", "theta_platform")
    assert [m.dof for m in r.modes] == [m.dof for m in p.modes] == [1, 0, 0]
    key = lambda m: (m.dof, tuple(sorted(set(m.characteristics["chains"].values()))),
                     m.inactive_joints)
    assert sorted(map(key, r.modes)) == sorted(map(key, p.modes))
    assert not r.transitions and not p.transitions and len(r.no_transitions) == 3
    # the structure modes are the same rigid configurations (platform turned by +-acos(7/25))
    where = lambda rep, m: np.concatenate([v for _, v in sorted(rep.system.positions(m.sample)
                                                                .items())])
    mine = sorted(tuple(np.round(where(r, m), 9)) for m in r.modes if m.dof == 0)
    theirs = sorted(tuple(np.round(where(p, m), 9)) for m in p.modes if m.dof == 0)
    assert np.allclose(mine, theirs, atol=1e-9)
    turns = sorted(m.sample["theta_platform"] for m in r.modes if m.dof == 0)
    assert np.allclose(turns, [-math.acos(7 / 25), math.acos(7 / 25)], atol=1e-9)
    for m in r.modes:
        assert max_residual(r.system, m.sample) < 1e-9
        assert _svd_dof(r.system, m.sample) == m.dof
    # --set: a leg too long for the circumcircle leaves only the motion mode
    assert [m.dof for m in analyze(lf.build(leg=6)).modes] == [1]


def test_slider_crank_file_matches_plugin(capsys):
    """The [[sliders]] example is the isosceles slider-crank plug-in (``x = 1 + s``)."""
    lf = load_linkage_file(os.path.join(EXAMPLES, "slider_crank.toml"))
    r = analyze(lf.build())
    p = analyze(SliderCrank().build(crank=2, coupler=2, offset=0))
    assert r.coordinates == ("phi", "psi", "s") and lf.build().inequalities == ()
    assert sorted(m.dof for m in r.modes) == sorted(m.dof for m in p.modes) == [1, 1]
    assert sorted(m.inactive_joints for m in r.modes) == sorted(m.inactive_joints
                                                                for m in p.modes)
    for rep, (phi, x, shift) in ((r, ("phi", "s", 1)), (p, ("theta_crank", "x", 0))):
        assert sorted(round(t.configuration[phi], 9) for t in rep.transitions) == [
            round(-math.pi / 2, 9), round(math.pi / 2, 9)]
        for t in rep.transitions:
            assert abs(t.configuration[x] + shift) < 1e-9      # B at the crank pivot
            assert t.instantaneous_dof == _svd_dof(rep.system, t.configuration) == 2
    assert [m.dof for m in analyze(lf.build(l=5, e=1)).modes] == [1]
    path = os.path.join(EXAMPLES, "slider_crank.toml")
    assert main(["analyze", "--file", path, "--json"]) == 0
    doc = json.loads(capsys.readouterr()[0])
    assert sorted(m["inactive_joints"] for m in doc["modes"]) == [[], ["P", "piston"]]


#: Every file under examples/ and the test that analyses it.
EXAMPLE_TESTS = {
    "eight_link.toml": "test_eight_link_file_matches_plugin",
    "four_bar.json": "test_four_bar_file_matches_plugin",
    "four_bar.toml": "test_four_bar_file_matches_plugin",
    "rr_parallelogram.toml": "test_rr_parallelogram_file_matches_plugin",
    "slider_crank.toml": "test_slider_crank_file_matches_plugin",
}


def test_every_example_file_is_analysed():
    # description files; the notebooks beside them are run by test_paper_notebook
    files = [f for f in os.listdir(EXAMPLES) if not f.endswith(".ipynb")]
    assert sorted(files) == sorted(EXAMPLE_TESTS)
    assert all(callable(globals()[t]) for t in EXAMPLE_TESTS.values())


def test_cli_file_json(capsys):
    assert main(["analyze", "--file", os.path.join(EXAMPLES, "four_bar.json"), "--json"]) == 0
    out, err = capsys.readouterr()
    doc = json.loads(out)
    assert doc["mechanism"] == "four-bar" and [m["dof"] for m in doc["modes"]] == [1, 1]
    assert len(doc["transitions"]) == 2 and "building" in err


def test_cli_file_given_as_the_name(capsys):
    """``mechanisms analyze examples/four_bar.toml``: a description file where a name goes."""
    assert main(["analyze", os.path.join(EXAMPLES, "four_bar.toml"), "--json"]) == 0
    doc = json.loads(capsys.readouterr()[0])
    assert doc["mechanism"] == "four-bar" and [m["dof"] for m in doc["modes"]] == [1, 1]
    assert main(["analyze", "no-such-file.toml"]) == 1
    assert "no-such-file.toml: cannot read the file" in capsys.readouterr()[1]


def _write(tmp_path, text, name="bad.toml"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


BAD_CASES = [
    # (what, edit of BASE, expected entry and problem)
    ("unknown link in frame", lambda s: s.replace('ground = "ground" }', 'ground = "base" }'),
     r"bad.toml: frame.ground: unknown link 'base' \(links: ground, crank, coupler, rocker\)"),
    ("point on one link only", lambda s: s.replace('C = [0, 0], Q = ["d", 0]',
                                                    'C = [0, 0], Q2 = ["d", 0]'),
     r"bad.toml: links\[\d\] \((coupler|rocker)\): link '(coupler|rocker)' is attached by 1 "
     r"joint.*did you mean"),
    ("non-numeric coordinate", lambda s: s.replace('P = ["b", 0]', 'P = ["b!", 0]'),
     r"bad.toml: links\[1\] \(crank\): link 'crank', point 'P', x: non-numeric coordinate"),
    ("boolean coordinate", lambda s: s.replace('P = ["b", 0]', 'P = [true, 0]'),
     r"bad.toml: links\[1\] \(crank\).points.P: x: non-numeric coordinate True"),
    ("unknown parameter in a coordinate", lambda s: s.replace('Q = ["c", 0] }', 'Q = ["e", 0] }'),
     r"bad.toml: links\[2\] \(coupler\): .*unknown parameter 'e'"),
    ("one coordinate", lambda s: s.replace('P = ["b", 0]', 'P = ["b"]'),
     r"bad.toml: links\[1\] \(crank\).points.P: expected two coordinates"),
    ("disconnected", lambda s: s + '[[links]]\nname = "e1"\npoints = { X = [0, 0], Y = [1, 0] }\n'
                                   '[[links]]\nname = "e2"\npoints = { X = [0, 0], Y = [0, 1] }\n',
     r"bad.toml: links: linkage 'four-bar' is disconnected: link\(s\) e1, e2"),
    ("rigid", lambda s: s.split("[[links]]\nname = \"rocker\"")[0].replace(
        'Q = ["c", 0] }', 'C = ["c", 0] }'),
     r"bad.toml: links: linkage 'four-bar': rigid or over-determined structure \(generic DOF "
     r"count 0\); add overconstrained = true"),
    ("over-determined", lambda s: s + '[[links]]\nname = "diagonal"\n'
                                      'points = { O = [0, 0], Q = [5, 0] }\n',
     r"bad.toml: links: .*rigid or over-determined structure \(generic DOF count 0\)"),
    ("non-numeric parameter", lambda s: s.replace("b = 2", 'b = "two"'),
     r"bad.toml: parameters.b: expected an exact number"),
    ("unknown key", lambda s: "colour = 3\n" + s,
     r"bad.toml: colour: unknown key \(allowed: name, description, frame"),
    ("missing links", lambda s: s.split("[[links]]")[0],
     r"bad.toml: links: missing"),
    ("duplicate link", lambda s: s.replace('name = "rocker"', 'name = "crank"'),
     r"bad.toml: links\[3\] \(crank\): link name 'crank' already used by links\[1\]"),
    ("floating frame point", lambda s: s.replace('{ ground = "ground" }',
                                                 '{ origin = "O", x_axis = "c" }'),
     r"bad.toml: frame.x_axis: 'c' is not a point of any link \(did you mean 'C'\?\)"),
    ("invalid TOML", lambda s: s.replace("a = 4", "a = "),
     r"bad.toml: invalid TOML: .*line 4"),
]


@pytest.mark.parametrize("what, edit, message", BAD_CASES, ids=[c[0] for c in BAD_CASES])
def test_bad_files_name_file_entry_problem(tmp_path, capsys, what, edit, message):
    path = _write(tmp_path, edit(BASE))
    with pytest.raises(LinkageError, match=message) as info:
        load_linkage_file(path)
    assert isinstance(info.value, ValueError) and not isinstance(info.value, trigfactor.TrigFactorError)
    assert main(["analyze", "--file", path]) == 1
    out, err = capsys.readouterr()
    lines = [ln for ln in err.strip().splitlines() if not ln.startswith("[")]
    assert out == "" and len(lines) == 1 and lines[0].startswith("mechanisms: error: ")
    assert "bad.toml" in lines[0]


@pytest.mark.parametrize("what, edit, message", [c for c in BAD_CASES if c[0] != "invalid TOML"],
                         ids=[c[0] for c in BAD_CASES if c[0] != "invalid TOML"])
def test_bad_json_files_name_file_entry_problem(tmp_path, what, edit, message):
    """The same problems written in JSON (same schema): the same entries and messages."""
    toml = pytest.importorskip("tomllib" if sys.version_info >= (3, 11) else "tomli")
    doc = toml.loads(edit(BASE))
    path = _write(tmp_path, json.dumps(doc, indent=1), "bad.json")
    with pytest.raises(LinkageError, match=message.replace("bad.toml", "bad.json")):
        load_linkage_file(path)


def test_bad_json_and_paths(tmp_path):
    path = _write(tmp_path, '{"name": "x", "frame": {"ground": "g"},', "bad.json")
    with pytest.raises(LinkageError, match=r"bad.json: invalid JSON: .*line 1"):
        load_linkage_file(path)
    with pytest.raises(LinkageError, match=r"nope.toml: cannot read the file"):
        load_linkage_file(str(tmp_path / "nope.toml"))
    with pytest.raises(LinkageError, match=r"x.yaml: unknown file type '.yaml'"):
        load_linkage_file(_write(tmp_path, "", "x.yaml"))
    doc = json.loads(json.dumps({"name": "j", "frame": {"ground": "g"}, "links": [
        {"name": "g", "points": {"O": [0, 0], "C": [4, 0]}},
        {"name": "k", "points": {"O": [0, 0], "P": [2, "x"]}}]}))
    with pytest.raises(LinkageError, match=r"j.json: links\[1\] \(k\): .*unknown parameter 'x'"):
        loads(json.dumps(doc), "json", source="j.json")


def test_cli_name_or_file(capsys):
    assert main(["analyze"]) == 1
    assert main(["analyze", "four-bar", "--file", FOUR_BAR]) == 1
    err = capsys.readouterr().err
    assert err.count("needs a linkage NAME or --file PATH") == 2


def test_floating_file_with_own_angles_and_plane(tmp_path):
    text = textwrap.dedent('''\
        name = "floating four-bar"
        frame = { origin = "O", x_axis = "C", variable = "X" }
        plane = ["phi", "psi"]
        [angles]
        crank = "pi - phi"
        rocker = "psi"
        [[links]]
        name = "crank"
        points = { O = [0, 0], P = [2, 0] }
        [[links]]
        name = "coupler"
        points = { P = [0, 0], Q = ["7/2", 0] }
        [[links]]
        name = "rocker"
        points = { C = [0, 0], Q = [2.5, 0] }
        [[links]]
        name = "ground"
        points = { O = [0, 0], C = [5, 0] }
        ''')
    system = load_linkage_file(_write(tmp_path, text)).build()
    assert system.coordinates == ("phi", "psi", "X") and system.plane == ("phi", "psi")
    assert system.inequalities and str(system.inequalities[0]) == "X"
    x = np.array([math.pi - 1.0, 0.0, 5.0])
    pos = system.positions(x)
    assert np.allclose(pos["P"], [2 * math.cos(1.0), 2 * math.sin(1.0)])
    with pytest.raises(LinkageError, match=r"bad.toml: plane: \['phi', 'chi'\] are not two of"):
        load_linkage_file(_write(tmp_path, text.replace('"psi"]', '"chi"]'))).build()
    with pytest.raises(LinkageError, match=r"angles.crank2: unknown link"):
        load_linkage_file(_write(tmp_path, text.replace("crank = ", "crank2 = ")))
