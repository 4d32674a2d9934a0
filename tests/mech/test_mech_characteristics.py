"""Characteristics of the 8-link's modes at points traced on hand-derived mode equations."""

import math

import numpy as np
import pytest
import sympy as sp

from test_mech_reference import MODE_GENERATORS, SAMPLES
from mechanisms.characteristics import (chain_conditions, chain_shape, coincident_pairs,
                                        configuration_characteristics, describe,
                                        find_symmetries, four_bar_loops, inactive_joints,
                                        joint_angles, symmetry_conditions)
from mechanisms.linkages.eight_link import EightLink
from mechanisms.numerics import CurveTracer, tangent_space


@pytest.fixture(scope="module")
def system():
    return EightLink().build()


@pytest.fixture(scope="module")
def curves(system):
    out = {}
    for mid in (2, 3, 4, 5):
        exprs = [sp.sympify(g) for g in MODE_GENERATORS[mid]]
        tracer = CurveTracer(exprs, system.angles, system.variables, admissible=lambda x: x[4] > 0)
        pts, closed = tracer.trace(np.array(SAMPLES[mid]), step=0.05)
        assert closed
        out[mid] = (pts, tracer)
    return out


def test_four_bar_loops(system):
    assert four_bar_loops(system) == (("A11", "B11", "B12", "A12"), ("A21", "B21", "B22", "A22"))
    from dataclasses import replace
    found = four_bar_loops(replace(system, chains=()))      # detected from the links
    cyc = lambda c: {tuple(c[k:] + c[:k]) for k in range(4)} | {tuple((c[::-1])[k:] + (c[::-1])[:k])
                                                                 for k in range(4)}
    assert len(found) == 2
    for loop in four_bar_loops(system):
        assert any(tuple(f) in cyc(list(loop)) for f in found)


def test_chain_shapes():
    sq = {"P1": np.array([0., 0.]), "P2": np.array([1., 0.]), "P3": np.array([1., 1.]),
          "P4": np.array([0., 1.])}
    assert chain_shape(sq, ("P1", "P2", "P3", "P4")) == "parallelogram"
    line = {k: np.array([float(i), 0.0]) for i, k in enumerate(["P1", "P2", "P3", "P4"])}
    assert chain_shape(line, ("P1", "P2", "P3", "P4")) == "folded"
    kite = {"P1": np.array([0., 0.]), "P2": np.array([2., 0.]), "P3": np.array([3., 2.]),
            "P4": np.array([0., 1.])}
    assert chain_shape(kite, ("P1", "P2", "P3", "P4")) == "general"


EXPECTED = {2: ("anti-parallelogram", {"line"}, False, set()),
            3: ("anti-parallelogram", set(), True, {"A", "B"}),
            4: ("anti-parallelogram", {"half-turn"}, False, set()),
            5: ("anti-parallelogram", {"bisector"}, False, set())}


@pytest.mark.parametrize("mid", [2, 3, 4, 5])
def test_mode_characteristics_along_curve(system, curves, mid):
    pts, tracer = curves[mid]
    shape, syms, coincident, inactive = EXPECTED[mid]
    for x in pts[17::97]:
        if x[4] < 25.5:            # stay away from the folded transitions with mode 1
            continue
        chars = configuration_characteristics(system, x)
        assert set(chars["chains"].values()) == {shape}
        assert set(chars["symmetries"]) == syms
        assert bool(chars["coincident"]) == coincident
        T = tangent_space(tracer.jac, x, dim=1)
        assert set(inactive_joints(system, x, T)) == inactive
        T_sys = tangent_space(system.jacobian, x)
        assert T_sys.shape[1] == 1 and abs(abs(float(T[:, 0] @ T_sys[:, 0])) - 1) < 1e-6


def test_mode_1_characteristics(system):
    x = [0.7, math.pi - 0.7, -2.1, math.pi + 2.1, 25.0]
    chars = configuration_characteristics(system, x)
    assert set(chars["chains"].values()) == {"parallelogram"} and not chars["symmetries"]
    T = tangent_space(system.jacobian, x)
    assert T.shape[1] == 2 and inactive_joints(system, x, T) == []


def test_exact_conditions_vanish(system, curves):
    pts, _ = curves[4]
    x = pts[50]
    pos = system.positions(x)
    perm = find_symmetries(system, pos)["half-turn"]
    assert perm["A"] == "B" and perm["A11"] == "B21"
    conds = symmetry_conditions(system, "half-turn", perm)
    f = sp.lambdify([sp.Symbol(n) for n in system.coordinates], conds)
    assert np.max(np.abs(f(*x))) < 1e-8
    conds = chain_conditions(system, ("A11", "B11", "B12", "A12"), "anti-parallelogram")
    f = sp.lambdify([sp.Symbol(n) for n in system.coordinates], conds)
    assert np.max(np.abs(f(*x))) < 1e-8


def test_joint_angles_mode_3(system, curves):
    pts, _ = curves[3]
    angles = joint_angles(system, pts[40])
    assert abs(angles["A"]) < 1e-9 and abs(angles["B"]) < 1e-9
    assert coincident_pairs(system, system.positions(pts[40])) == [
        ("A11", "A21"), ("A12", "A22"), ("B11", "B21"), ("B12", "B22")]


def test_describe(system):
    chars = configuration_characteristics(system, SAMPLES[2])
    text = describe(system, chars)
    assert "anti-parallelograms" in text and "symmetric about line AB" in text
