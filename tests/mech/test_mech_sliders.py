"""Prismatic joints (sliders): modes, transitions and inactive joints derived by hand, the
components against Singular's ``minAssGTZ`` on the same loop equations, configurations
found by Newton's method on the loop equations classified by the hand-derived modes,
and the description-file errors.

Hand derivations (``r`` crank, ``l`` coupler, ``e`` offset):

* slider-crank: ``x = r cos(phi) + l cos(psi)``, ``e = r sin(phi) + l sin(psi)``.  With
  ``r = l``, ``e = 0``: ``sin(psi) = -sin(phi)``, so ``psi = -phi`` (``x = 2 r cos(phi)``)
  or ``psi = phi + pi`` (``x = 0``); both at ``cos(phi) = 0``, where the Jacobian
  ``[[-r sin(phi), -l sin(psi), -1], [r cos(phi), l cos(psi), 0]]`` has rank 1 (DOF 2).
* elliptic trammel (bar ``A-B`` of length 3, ``A`` on the x-axis, ``B`` on the y-axis):
  ``s_A = -3 cos(theta)``, ``s_B = 3 sin(theta)``: one irreducible curve, the Jacobian of
  rank 2 everywhere (no transition).
* inverted slider-crank RRPR (crank ``O-P`` of length ``a``, rocker pivot ``C = (d, 0)``,
  a block at ``P`` sliding on the rocker): ``a cos(phi) - d = s cos(psi)``, ``a sin(phi)
  = s sin(psi)``.  For ``a != d`` one curve (``s**2 = a**2 + d**2 - 2 a d cos(phi)`` is
  not a square).  For ``a = d``: ``P - C = 2 a sin(phi/2) (-sin(phi/2), cos(phi/2))``,
  so ``phi = 2 psi + pi`` with ``s = -2 a cos(psi)``, or ``s = 0``, ``phi = 0`` with the
  rocker free; they meet at ``psi = +-pi/2`` (``cos(psi) = 0``), where the Jacobian
  ``[[0, 0, -cos(psi)], [a, 0, -sin(psi)]]`` has rank 1 (DOF 2).
"""

import math

import numpy as np
import pytest

from mechanisms.analysis import analyze
from mechanisms.base import system_from_linkage
from mechanisms.errors import LinkageError
from mechanisms.files import loads
from mechanisms.linkages.slider_crank import SliderCrank
from mechanisms.model import Link, Linkage, Slider

trigfactor = pytest.importorskip("trigfactor")


def trammel():
    lk = Linkage("elliptic trammel", [
        Link("ground", {"O": (0, 0), "X": (1, 0), "Y": (0, 1)}),
        Link("bar", {"A": (0, 0), "B": (3, 0)})], frame={"ground": "ground"},
        sliders=[Slider("sA", point="A", guide="ground", through="O", to="X"),
                 Slider("sB", point="B", guide="ground", through="O", to="Y")])
    return system_from_linkage(lk, plane=None)


def rrpr(a=2, d=3):
    lk = Linkage("inverted slider-crank", [
        Link("ground", {"O": (0, 0), "C": (d, 0)}),
        Link("crank", {"O": (0, 0), "P": (a, 0)}),
        Link("block", {"P": (0, 0), "Q": (1, 0)}),
        Link("rocker", {"C": (0, 0), "D": (1, 0)})], frame={"ground": "ground"},
        sliders=[Slider("slot", point="P", guide="rocker", through="C", to="D", locked=True,
                        moving="block", variable="s")])
    return system_from_linkage(lk, distances=False)


def locked_slider_crank(r=2, l=2):
    """The slider-crank with a piston block locked on the ground (a P pair): coupler
    ``P-B`` becomes the distance equation ``(s - r cos(phi))**2 + (r sin(phi))**2 = l**2``."""
    lk = Linkage("slider-crank, block", [
        Link("ground", {"O": (0, 0), "X": (1, 0)}),
        Link("crank", {"O": (0, 0), "P": (r, 0)}),
        Link("coupler", {"P": (0, 0), "B": (l, 0)}),
        Link("block", {"B": (0, 0), "B2": (1, 0)})], frame={"ground": "ground"},
        sliders=[Slider("piston", point="B", guide="ground", through="O", to="X",
                        locked=True, moving="block", variable="s")])
    return system_from_linkage(lk)


def singular_components(system):
    from trigfactor.backends import singular
    if not singular.available():
        pytest.skip("Singular is not installed (apt-get install -y singular)")
    R = trigfactor.TrigRing(list(system.angles), variables=list(system.variables))
    names = list(R.generator_names)
    polys = [R.parse(str(e)).to_cs_text() for e in system.equations]
    polys += [f"{c}**2 + {s}**2 - 1" for c, s in R.cs_pairs]
    comps = singular.minimal_primes(polys, names, method="GTZ", timeout=60)
    return R, [(gens, singular.dimension(gens, names)) for gens in comps]


def check_against_singular(report):
    """Every engine component is one Singular component (same ideal, same dimension)."""
    R, theirs = singular_components(report.system)
    ours = [(m.dof, m.ideal) for m in report.modes]
    ours += [(d["dof"], R.ideal(d["generators"])) for d in report.discarded]
    assert len(ours) == len(theirs) == report.components
    matched = set()
    for gens, dim in theirs:
        hits = [k for k, (d, P) in enumerate(ours) if P == R.ideal([R.from_cs(g) for g in gens])]
        assert len(hits) == 1 and hits[0] not in matched and ours[hits[0]][0] == dim, gens
        matched.add(hits[0])


def newton_points(system, count, seed=1):
    """Configurations on the loop equations: Gauss-Newton from random starts."""
    rng = np.random.default_rng(seed)
    n = len(system.coordinates)
    out = []
    while len(out) < count:
        x = rng.uniform(-3, 3, n)
        for _ in range(60):
            f = system.residuals(x)
            if np.max(np.abs(f)) < 1e-12:
                break
            x = x - np.linalg.lstsq(system.jacobian(x), f, rcond=None)[0]
        if np.max(np.abs(system.residuals(x))) < 1e-10:
            out.append(dict(zip(system.coordinates, x)))
    return out


def on_mode(mode, point):
    return all(abs(float(g.evaluate(point))) < 1e-7 for g in mode.ideal.generators)


def wrapped(a):
    return math.remainder(a, 2 * math.pi)


def test_generic_slider_crank_one_mode():
    report = analyze(SliderCrank().build())
    assert [m.dof for m in report.modes] == [1] and not report.transitions
    check_against_singular(report)
    for pt in newton_points(report.system, 20):
        assert on_mode(report.modes[0], pt)


def test_isosceles_slider_crank():
    report = analyze(SliderCrank().build(crank=2, coupler=2, offset=0))
    check_against_singular(report)
    assert sorted(m.dof for m in report.modes) == [1, 1]
    (ordinary,) = [m for m in report.modes if "piston" not in m.inactive_joints]
    (rest,) = [m for m in report.modes if "piston" in m.inactive_joints]
    assert rest.name == "slider at rest" and ordinary.name == "slider-crank motion"
    # the hand-derived modes, on each mode's sample and on Newton points of the equations
    hits = {ordinary.id: 0, rest.id: 0}
    for pt in newton_points(report.system, 30):
        phi, psi, x = pt["theta_crank"], pt["theta_coupler"], pt["x"]
        if abs(wrapped(psi + phi)) < 1e-6:
            assert abs(x - 4 * math.cos(phi)) < 1e-8 and on_mode(ordinary, pt)
            hits[ordinary.id] += 1
        else:
            assert abs(wrapped(psi - phi - math.pi)) < 1e-6 and abs(x) < 1e-8 and on_mode(rest, pt)
            hits[rest.id] += 1
    assert min(hits.values()) > 0
    sample = {k: float(v) for k, v in rest.sample.items()}
    assert abs(sample["x"]) < 1e-9
    # transitions at crank angles +-pi/2, x = 0, instantaneous DOF 2
    assert sorted(round(t.configuration["theta_crank"], 9) for t in report.transitions) == \
        [round(-math.pi / 2, 9), round(math.pi / 2, 9)]
    for t in report.transitions:
        assert t.instantaneous_dof == 2 and abs(t.configuration["x"]) < 1e-9
        assert set(t.modes) == {ordinary.id, rest.id}


def test_locked_block_slider_crank_same_modes():
    """With a locked piston block the coupler is a distance equation: ``s (s - 4 cos phi)``."""
    system = locked_slider_crank()
    assert system.coordinates == ("theta_crank", "s")
    assert [(j.name, j.kind) for j in system.joints][-1] == ("piston", "P")
    report = analyze(system)
    check_against_singular(report)
    assert sorted(m.dof for m in report.modes) == [1, 1]
    assert sum("piston" in m.inactive_joints for m in report.modes) == 1
    for t in report.transitions:
        assert t.instantaneous_dof == 2
    assert sorted(abs(round(t.configuration["theta_crank"], 9)) for t in report.transitions) == \
        [round(math.pi / 2, 9)] * 2


def test_stroke_limit_discards_the_rest_mode():
    lk = SliderCrank().build(crank=2, coupler=2, offset=0)
    from mechanisms.linkages.slider_crank import slider_crank_linkage
    from dataclasses import replace
    base = slider_crank_linkage(2, 2, 0)
    lk = replace(base, sliders=[replace(base.sliders[0], stroke=(0, None))])
    system = system_from_linkage(lk, distances=False)
    assert system.inequalities == (system.joints[-2].cos,)
    report = analyze(system)
    assert [m.dof for m in report.modes] == [1] and len(report.discarded) == 1
    assert "piston" not in report.modes[0].inactive_joints


def test_elliptic_trammel():
    report = analyze(trammel())
    check_against_singular(report)
    assert [m.dof for m in report.modes] == [1] and not report.transitions
    (mode,) = report.modes
    for pt in newton_points(report.system, 15) + [{k: float(v) for k, v in mode.sample.items()}]:
        th = pt["theta_bar"]
        assert abs(pt["s_sA"] + 3 * math.cos(th)) < 1e-8
        assert abs(pt["s_sB"] - 3 * math.sin(th)) < 1e-8
        assert on_mode(mode, pt)
        assert np.linalg.matrix_rank(report.system.jacobian(pt), tol=1e-8) == 2


def test_trammel_with_locked_blocks_moves_only_displacements():
    """Blocks locked on the guides remove the bar's angle: the one mode moves only the
    displacements, ``s_sA**2 + s_sB**2 = 9`` (the bar ``A-B`` of length 3 with ``A`` on
    the x axis and ``B`` on the y axis), and is found by slicing a displacement."""
    lk = Linkage("trammel, blocks", [
        Link("ground", {"O": (0, 0), "X": (1, 0), "Y": (0, 1)}),
        Link("bar", {"A": (0, 0), "B": (3, 0)}),
        Link("blockA", {"A": (0, 0), "A2": (1, 0)}),
        Link("blockB", {"B": (0, 0), "B2": (1, 0)})], frame={"ground": "ground"},
        sliders=[Slider("sA", point="A", guide="ground", through="O", to="X", locked=True,
                        moving="blockA"),
                 Slider("sB", point="B", guide="ground", through="O", to="Y", locked=True,
                        moving="blockB")])
    system = system_from_linkage(lk, distances=True, plane=None)
    assert system.angles == () and system.variables == ("s_sA", "s_sB")
    report = analyze(system)
    assert not report.undecided and [m.dof for m in report.modes] == [1]
    check_against_singular(report)
    (mode,) = report.modes
    R = trigfactor.TrigRing([], variables=["s_sA", "s_sB"])
    assert mode.ideal == R.ideal(["s_sA**2 + s_sB**2 - 9"])
    sample = {k: float(v) for k, v in mode.sample.items()}
    assert abs(sample["s_sA"] ** 2 + sample["s_sB"] ** 2 - 9) < 1e-9
    # generic: the Jacobian kernel has dimension 1 (rank 1 in two coordinates)
    assert np.linalg.matrix_rank(system.jacobian(sample), tol=1e-8) == 1
    for pt in newton_points(system, 10) + [sample]:
        assert abs(math.hypot(pt["s_sA"], pt["s_sB"]) - 3) < 1e-8 and on_mode(mode, pt)


def test_generic_inverted_slider_crank():
    report = analyze(rrpr(2, 3))
    check_against_singular(report)
    assert [m.dof for m in report.modes] == [1] and not report.transitions
    assert not report.modes[0].inactive_joints


def test_isosceles_inverted_slider_crank():
    report = analyze(rrpr(2, 2))
    check_against_singular(report)
    assert sorted(m.dof for m in report.modes) == [1, 1]
    (pivot,) = [m for m in report.modes if "slot" in m.inactive_joints]
    (ordinary,) = [m for m in report.modes if m is not pivot]
    assert "O" in pivot.inactive_joints and not ordinary.inactive_joints
    hits = 0
    for pt in newton_points(report.system, 30):
        phi, psi, s = pt["theta_crank"], pt["theta_rocker"], pt["s"]
        if abs(s) < 1e-7:
            assert abs(wrapped(phi)) < 1e-6 and on_mode(pivot, pt)
        else:
            assert abs(wrapped(phi - 2 * psi - math.pi)) < 1e-6
            assert abs(s + 4 * math.cos(psi)) < 1e-8 and on_mode(ordinary, pt)
            hits += 1
    assert 0 < hits < 30
    assert sorted(round(t.configuration["theta_rocker"], 9) for t in report.transitions) == \
        [round(-math.pi / 2, 9), round(math.pi / 2, 9)]
    for t in report.transitions:
        assert t.instantaneous_dof == 2 and abs(t.configuration["s"]) < 1e-9


FILE = '''
name = "slider-crank"
frame = {{ ground = "ground" }}
[[links]]
name = "ground"
points = {{ O = [0, 0], E = [1, 0], F = [1, 0] }}
[[links]]
name = "crank"
points = {{ O = [0, 0], P = [2, 0] }}
[[links]]
name = "coupler"
points = {{ P = [0, 0], B = [5, 0] }}
[[sliders]]
name = "piston"
{slider}
'''


def test_file_slider_builds():
    system = loads(FILE.format(slider='point = "B"\nguide = "ground"\nline = ["O", "E"]\n'
                                      'max = 8\nvariable = "x"'), source="sc.toml").build()
    assert system.variables == ("x",)
    assert [str(e) for e in system.inequalities] == ["8 - x"]


@pytest.mark.parametrize("slider, problem", [
    ('point = "B"\nguide = "ground"\nline = ["E", "F"]', "two coincident points"),
    ('point = "B"\nguide = "ground"\nline = ["O", "O"]', "two coincident points"),
    ('point = "B"\nguide = "ground"\nthrough = "O"\ndirection = [0, 0]', "is zero"),
    ('point = "B"\nguide = "base"\nline = ["O", "E"]', "unknown link 'base'"),
    ('point = "Z"\nguide = "ground"\nline = ["O", "E"]', "unknown point 'Z'"),
    ('point = "B"\nguide = "ground"\nline = ["O", "Q"]', "'Q' is not a point of the guide"),
    ('point = "B"\nguide = "coupler"\nthrough = "P"\ndirection = [1, 0]',
     "the moving point 'B' is on the guide 'coupler' itself"),
    ('point = "B"\nguide = "ground"\nline = ["O", "E"]\nmoving = "crank"',
     "link 'crank' has no point 'B'"),
    ('point = "B"\nguide = "ground"\nline = ["O", "E"]\nspeed = 3', "unknown key"),
])
def test_file_slider_errors(slider, problem):
    with pytest.raises(LinkageError) as err:
        loads(FILE.format(slider=slider), source="sc.toml")
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith("sc.toml: sliders[0]"), msg
    assert "(piston)" in msg or "unknown key" in msg, msg
    assert problem in msg, msg


def test_drawing_has_a_block_on_the_guide():
    from matplotlib.figure import Figure
    from matplotlib.patches import Polygon
    from mechanisms.plotting import draw_mechanism
    system = SliderCrank().build()
    conf = {"theta_crank": 0.0, "theta_coupler": math.asin(1 / 5),
            "x": 2 + 5 * math.cos(math.asin(1 / 5))}
    ax = Figure().add_subplot()
    draw_mechanism(system, conf, ax)
    (block,) = [p for p in ax.patches if isinstance(p, Polygon)]
    centre = block.get_xy()[:4].mean(axis=0)
    assert np.allclose(centre, [conf["x"], 1.0])
    guide = [ln for ln in ax.lines if ln.get_linestyle() == "-."]
    assert len(guide) == 1 and np.allclose(guide[0].get_ydata(), 1.0)


def scotch_yoke(order):
    """Crank ``O-P`` (length 2) whose pin ``P`` slides in the vertical slot of a yoke, the
    yoke translating on the ground's x-axis (a locked slider): ``s_yoke = 2 cos(phi)``,
    ``s_slot = 2 sin(phi)``.  The yoke shares no point with another link: it is placed by
    the slider listed first (from its moving point, or from its guide)."""
    sliders = {"slot": Slider("slot", point="P", guide="yoke", through="Y", to="Z"),
               "yoke": Slider("yoke", point="Y", guide="ground", through="O", to="G",
                              locked=True)}
    lk = Linkage("Scotch yoke", [
        Link("ground", {"O": (0, 0), "G": (1, 0)}), Link("crank", {"O": (0, 0), "P": (2, 0)}),
        Link("yoke", {"Y": (0, 0), "Z": (0, 1)})], frame={"ground": "ground"},
        sliders=[sliders[k] for k in order])
    return system_from_linkage(lk)


def test_scotch_yoke_placed_through_either_slider():
    reports = [analyze(scotch_yoke(order)) for order in (("slot", "yoke"), ("yoke", "slot"))]
    # placed from the crank's pin (the slot's guide from its moving point), or on the ground
    import sympy as sp
    slot_origin = {r.system.guides[0][0]: r.system.guides[0][2] for r in reports}
    assert sp.Symbol("s_slot") in slot_origin["slot"][1].free_symbols
    assert slot_origin["yoke"] == (0, 0)
    for report in reports:
        assert set(report.system.coordinates) == {"theta_crank", "s_slot", "s_yoke"}
        check_against_singular(report)
        assert [m.dof for m in report.modes] == [1] and not report.transitions
        assert report.modes[0].inactive_joints == ()
        for pt in newton_points(report.system, 10):
            phi = pt["theta_crank"]
            assert abs(pt["s_yoke"] - 2 * math.cos(phi)) < 1e-8
            assert abs(pt["s_slot"] - 2 * math.sin(phi)) < 1e-8


def test_model_errors_name_the_slider():
    links = [Link("ground", {"O": (0, 0), "G": (1, 0)}), Link("crank", {"O": (0, 0), "P": (2, 0)}),
             Link("yoke", {"Y": (0, 0), "Z": (0, 1)})]
    ok = Slider("slot", point="P", guide="yoke", through="Y", to="Z")
    bad = [(Slider("yoke", point="Y", guide="ground", through="O", direction=(0, 0)),
            "slider 'yoke': direction (0, 0) is zero"),
           (Slider("yoke", point="Y", guide="ground", through="O", to="G", variable="s_slot"),
            "slider 'yoke': variable 's_slot' is already"),
           (Slider("O", point="Y", guide="ground", through="O", to="G"),
            "slider 'O': the name is already a revolute joint's")]
    for slider, message in bad:
        with pytest.raises(LinkageError, match=message.replace("(", r"\(").replace(")", r"\)")):
            Linkage("x", links, frame={"ground": "ground"}, sliders=[ok, slider])
    with pytest.raises(LinkageError, match="rigid or over-determined"):
        Linkage("x", links, frame={"ground": "ground"},
                sliders=[replace_locked(ok), Slider("yoke", point="Y", guide="ground",
                                                    through="O", to="G", locked=True)])
    with pytest.raises(LinkageError, match="attached by 1 joint"):
        Linkage("x", links, frame={"ground": "ground"}, sliders=[])


def replace_locked(slider):
    from dataclasses import replace
    return replace(slider, locked=True)


def test_yoke_riding_on_a_ground_pin():
    """The ground's pin ``G = (5, 0)`` slides in the yoke's horizontal rail, locked: the yoke
    keeps the ground's orientation (the lock seen from the ground's side) and is placed from
    the pin; the crank's pin slides in the yoke's vertical slot: ``s_rail = 5 - 2 cos(phi)``,
    ``s_slot = 2 sin(phi)``."""
    lk = Linkage("yoke on a pin", [
        Link("ground", {"O": (0, 0), "G": (5, 0)}), Link("crank", {"O": (0, 0), "P": (2, 0)}),
        Link("yoke", {"Y": (0, 0), "Z": (0, 1), "W": (1, 0)})], frame={"ground": "ground"},
        sliders=[Slider("rail", point="G", guide="yoke", through="Y", to="W", locked=True),
                 Slider("slot", point="P", guide="yoke", through="Y", to="Z")])
    assert lk.sliders[0].moving == "ground" and lk.generic_dof() == 1
    report = analyze(system_from_linkage(lk))
    assert report.system.angles == ("theta_crank",)
    check_against_singular(report)
    assert [m.dof for m in report.modes] == [1]
    for pt in newton_points(report.system, 10):
        assert abs(pt["s_rail"] - 5 + 2 * math.cos(pt["theta_crank"])) < 1e-8
        assert abs(pt["s_slot"] - 2 * math.sin(pt["theta_crank"])) < 1e-8
    with pytest.raises(LinkageError, match=r"angle_map\['yoke'\]: the link turns with ground"):
        lk.constraints(angle_map={"yoke": "phi"})
