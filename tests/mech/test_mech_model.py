"""Tests of mechanisms.model: validation errors, loop equations, immutability."""

import dataclasses
import math

import numpy as np
import pytest
import sympy as sp

from mechanisms.base import system_from_linkage
from mechanisms.errors import LinkageError, MechanismError
from mechanisms.model import FloatingFrame, GroundFrame, Link, Linkage, exact_number
from trigfactor.errors import TrigFactorError


def four_bar(a=4, b=2, c=4, d=2, **kw):
    return Linkage("four-bar", [
        Link("ground", {"O": (0, 0), "C": ("a", 0)}),
        Link("crank", {"O": (0, 0), "P": ("b", 0)}),
        Link("coupler", {"P": (0, 0), "Q": ("c", 0)}),
        Link("rocker", {"C": (0, 0), "Q": ("d", 0)})],
        frame={"ground": "ground"}, parameters={"a": a, "b": b, "c": c, "d": d}, **kw)


def test_exact_numbers():
    assert exact_number("7/2") == sp.Rational(7, 2)
    assert exact_number(0.1) == sp.Rational(1, 10)
    assert exact_number(" -3 ") == -3
    for bad in (True, float("nan"), "1/0", "abc", None, [1]):
        with pytest.raises(LinkageError):
            exact_number(bad)


def test_errors_are_their_own_hierarchy():
    """Linkage errors are ValueErrors of mechanisms' own hierarchy: an ``except
    TrigFactorError`` around engine calls does not swallow them."""
    assert issubclass(LinkageError, MechanismError) and issubclass(LinkageError, ValueError)
    assert not issubclass(MechanismError, TrigFactorError)
    try:
        try:
            raise LinkageError("link 'x': no points", piece="x")
        except TrigFactorError:  # pragma: no cover - must not be taken
            raise AssertionError("a TrigFactorError handler caught a linkage error")
    except LinkageError as exc:
        assert exc.piece == "x"


def test_unknown_link_in_frame():
    with pytest.raises(LinkageError, match=r"frame: unknown link 'base'"):
        Linkage("x", four_bar().links, frame={"ground": "base"}, parameters=four_bar().parameters)


def test_bad_frame_spec():
    with pytest.raises(LinkageError, match="frame: expected"):
        Linkage("x", four_bar().links, frame={"fixed": "ground"}, parameters=four_bar().parameters)


def test_point_on_one_link_only():
    links = list(four_bar().links)
    links[3] = Link("rocker", {"C": (0, 0), "q": ("d", 0)})      # typo: q for Q
    with pytest.raises(LinkageError, match=r"link '(coupler|rocker)' is attached by 1 joint"):
        Linkage("x", links, frame={"ground": "ground"}, parameters=four_bar().parameters)


def test_disconnected():
    links = list(four_bar().links) + [Link("e1", {"X": (0, 0), "Y": (1, 0)}),
                                      Link("e2", {"X": (0, 0), "Y": (0, 1)})]
    with pytest.raises(LinkageError, match=r"disconnected: link\(s\) e1, e2"):
        Linkage("x", links, frame={"ground": "ground"}, parameters=four_bar().parameters)


def test_rigid_structure():
    tri = [Link("g", {"O": (0, 0), "C": (4, 0)}), Link("u", {"O": (0, 0), "P": (2, 2)}),
           Link("v", {"C": (0, 0), "P": (-2, 2)})]
    with pytest.raises(LinkageError, match=r"rigid or over-determined structure \(generic DOF "
                                           r"count 0\)"):
        Linkage("triangle", tri, frame={"ground": "g"})
    assert Linkage("triangle", tri, frame={"ground": "g"}, overconstrained=True).generic_dof() == 0


def test_non_numeric_coordinates():
    with pytest.raises(LinkageError, match=r"link 'crank', point 'P', x: non-numeric "
                                           r"coordinate b \(unknown parameter 'b'\)"):
        Linkage("x", [Link("ground", {"O": (0, 0), "C": (4, 0)}),
                      Link("crank", {"O": (0, 0), "P": ("b", 0)}),
                      Link("coupler", {"P": (0, 0), "Q": (4, 0)}),
                      Link("rocker", {"C": (0, 0), "Q": (2, 0)})], frame={"ground": "ground"})
    for bad in ("import os", None, "2**x; 1", {"x": 1}):
        with pytest.raises(LinkageError, match="link 'k', point 'P'"):
            Link("k", {"P": (0, bad)})


def test_duplicate_and_short_links():
    with pytest.raises(LinkageError, match="link 'g' defined twice"):
        Linkage("x", [Link("g", {"O": (0, 0), "C": (1, 0)})] * 2, frame={"ground": "g"})
    with pytest.raises(LinkageError, match="has 1 point"):
        Linkage("x", [Link("g", {"O": (0, 0)})], frame={"ground": "g"})


def test_immutable_and_hashable():
    lk = four_bar()
    with pytest.raises(dataclasses.FrozenInstanceError):
        lk.name = "y"
    with pytest.raises(dataclasses.FrozenInstanceError):
        lk.links[0].name = "z"
    assert hash(lk) == hash(four_bar()) and lk == four_bar()
    assert isinstance(lk.frame, GroundFrame)
    assert lk.with_parameters(b=3).parameter_values()[sp.Symbol("b")] == 3
    with pytest.raises(LinkageError, match="unknown parameter 'z'"):
        lk.with_parameters(z=1)


def _assembled(t1, b=2.0, c=4.0, d=2.0, a=4.0, branch=1):
    """Closed-form four-bar assembly: crank angle t1 -> coupler angle (circle intersection)."""
    P = np.array([b * math.cos(t1), b * math.sin(t1)])
    C = np.array([a, 0.0])
    dist = np.linalg.norm(C - P)
    x = (c * c - d * d + dist * dist) / (2 * dist)
    h = math.sqrt(max(0.0, c * c - x * x))
    e = (C - P) / dist
    Q = P + x * e + branch * h * np.array([-e[1], e[0]])
    t2 = math.atan2(Q[1] - P[1], Q[0] - P[0])
    t3 = math.atan2(Q[1] - C[1], Q[0] - C[0])
    return t2, t3, Q


@pytest.mark.parametrize("distances", [False, True])
def test_four_bar_residuals(distances):
    sys = system_from_linkage(four_bar(b=2, c=5, d=3), distances=distances)
    for t1 in (0.3, 1.7, -2.2):
        t2, t3, Q = _assembled(t1, c=5.0, d=3.0)
        coords = {"theta_crank": t1, "theta_coupler": t2, "theta_rocker": t3}
        coords = {k: v for k, v in coords.items() if k in sys.coordinates}
        assert np.max(np.abs(sys.residuals(coords))) < 1e-12
        assert np.allclose(sys.positions(coords)["Q"], Q)
        bad = dict(coords, theta_coupler=coords["theta_coupler"] + 0.1)
        assert np.max(np.abs(sys.residuals(bad))) > 1e-3
    assert len(sys.equations) == (1 if distances else 2)
    assert sys.coordinates == (("theta_crank", "theta_coupler") if distances else
                               ("theta_crank", "theta_coupler", "theta_rocker"))


def test_joint_relative_angles():
    sys = system_from_linkage(four_bar(b=2, c=5, d=3), distances=False)
    t1 = 0.8
    t2, t3, _ = _assembled(t1, c=5.0, d=3.0)
    coords = {"theta_crank": t1, "theta_coupler": t2, "theta_rocker": t3}
    vals = sys._joint_fn(sys.vector(coords))
    by_name = {j.name: (vals[2 * i], vals[2 * i + 1]) for i, j in enumerate(sys.joints)}
    assert [j.links for j in sys.joints] == [("ground", "crank"), ("ground", "rocker"),
                                            ("crank", "coupler"), ("coupler", "rocker")]
    assert np.allclose(by_name["P"], (math.cos(t2 - t1), math.sin(t2 - t1)))
    assert np.allclose(by_name["O"], (math.cos(t1), math.sin(t1)))


def test_floating_frame_and_angle_map():
    lk = Linkage("f", [Link("AB1", {"A": (0, 0), "P": (1, 0)}), Link("BB1", {"B": (0, 0), "P": (1, 0)}),
                       Link("AC", {"A": (0, 0), "Q": (1, 0)}), Link("BC", {"B": (0, 0), "Q": (1, 0)})],
                 frame=FloatingFrame("A", "B", "d"))
    assert lk.generic_dof() == 1
    con = lk.constraints(angle_map={"AB1": "pi - u"})
    assert con.variables == ("d",) and con.inequalities == (sp.Symbol("d"),)
    assert "u" in con.angles and dict(con.points)["B"] == (sp.Symbol("d"), 0)
    assert dict(con.points)["P"] == (-sp.cos(sp.Symbol("u")), sp.sin(sp.Symbol("u")))
    with pytest.raises(LinkageError, match="integer combination"):
        lk.constraints(angle_map={"AB1": "u/2"})
    with pytest.raises(LinkageError, match="x_axis 'Z' is not a point"):
        Linkage("f", lk.links, frame={"origin": "A", "x_axis": "Z"})
