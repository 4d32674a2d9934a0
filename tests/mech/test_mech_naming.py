"""Mode names from a description file's ``[[modes]]`` rule table (``mechanisms.naming``)."""

import pathlib

import pytest

from mechanisms.analysis import analyze
from mechanisms.errors import LinkageError
from mechanisms.files import loads
from mechanisms.linkages.eight_link import EightLink

EXAMPLE = pathlib.Path(__file__).resolve().parents[2] / "examples" / "eight_link.toml"

RULES = '''
[[modes]]
name = "double parallelogram"
dof = 2
chains = "parallelogram"
[[modes]]
name = "planar 4R"
inactive = ["A", "B"]
[[modes]]
name = "kite"
symmetry = "line"
[[modes]]
name = "parallelogram"
symmetry = "half-turn"
[[modes]]
name = "isosceles trapezium"
symmetry = "bisector"
'''


def test_rules_give_the_paper_names():
    text = EXAMPLE.read_text()
    report = analyze(loads(text + RULES, source="eight.toml").build())
    paper = analyze(EightLink().build())
    # the same modes in other coordinates: matched by DOF and inactive joints and symmetry
    ours = sorted((m.dof, m.name, tuple(m.inactive_joints)) for m in report.modes)
    theirs = sorted((m.dof, m.name, tuple(m.inactive_joints)) for m in paper.modes)
    assert ours == theirs
    assert [m.name for m in analyze(loads(text, source="e.toml").build()).modes] != \
        [m.name for m in report.modes]


@pytest.mark.parametrize("rule, entry", [
    ('name = "x"\nsymmetry = "glide"', "modes[0].symmetry"),
    ('name = "x"\ndof = -1', "modes[0].dof"),
    ('dof = 1', "modes[0].name"),
    ('name = "x"\nchains = "kite"', "modes[0].chains"),
    ('name = "x"\ninactive = "A"', "modes[0].inactive"),
    ('name = "x"\ncolour = "red"', "modes[0].colour"),
])
def test_bad_rules_are_named(rule, entry):
    with pytest.raises(LinkageError, match=rf"bad\.toml: {entry.replace('[', '.').replace(']', '.')}"):
        loads(EXAMPLE.read_text() + "\n[[modes]]\n" + rule + "\n", source="bad.toml")
