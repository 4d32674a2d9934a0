"""Figures from the hand-derived reference report (no engine needed)."""


import numpy as np
import pytest
from PIL import Image

from test_mech_reference import reference_report
from mechanisms.plotting import (animate, configurations_figure, itinerary, mode_color,
                                 mode_curves, plane_figure, point_label)


@pytest.fixture(scope="module")
def report():
    return reference_report()


@pytest.fixture(scope="module")
def curves(report):
    return mode_curves(report, step=0.06)


def test_curves_closed_and_on_modes(report, curves):
    assert set(curves) == {2, 3, 4, 5}
    sys = report.system
    for mid, branches in curves.items():
        assert len(branches) == 1
        pts = branches[0]
        assert np.all(pts[:, 4] > 0) and pts[:, 4].max() > 99 and pts[:, 4].min() < 25.5
        for x in pts[::50]:
            assert np.max(np.abs(sys.residuals(x))) < 1e-6
    kite = curves[2][0]
    assert np.allclose(np.cos(kite[:, 0]), np.cos(kite[:, 2])) and np.allclose(
        np.sin(kite[:, 0]), -np.sin(kite[:, 2]))


def test_plane_figure(report, curves, tmp_path):
    path = tmp_path / "plane.png"
    fig = plane_figure(report, str(path), curves=curves)
    img = Image.open(path)
    assert img.format == "PNG" and img.size[0] > 600
    ax = fig.axes[0]
    colours = {line.get_color() for line in ax.get_lines() if len(line.get_xdata()) > 10}
    assert {mode_color(k) for k in (2, 3, 4, 5)} <= colours
    texts = {t.get_text() for t in ax.texts}
    assert {t.label for t in report.transitions} <= texts


def test_configurations_figure(report, tmp_path):
    items = [(t.label, t.configuration) for t in report.transitions[:2]]
    items += [(t.label, t.configuration) for t in report.transitions[4:5]]   # collinear: layered
    path = tmp_path / "t.png"
    fig = configurations_figure(report.system, items, str(path))
    assert Image.open(path).format == "PNG" and len(fig.axes) == 3
    labels = " ".join(t.get_text() for t in fig.axes[0].texts)
    assert "A$_{11}$" in labels and "B" in labels
    assert "separate layers" in " ".join(t.get_text() for t in fig.axes[2].texts)


def test_itinerary_visits_every_mode(report):
    legs = itinerary(report)
    assert {m for m, _, _ in legs} == {1, 2, 3, 4, 5}
    for mode_id, a, b in legs:
        assert mode_id in a.modes and mode_id in b.modes


def test_animation(report, curves, tmp_path):
    path = tmp_path / "a.gif"
    n = animate(report, str(path), curves=curves, frames_per_leg=4, hold=1)
    img = Image.open(path)
    assert img.format == "GIF" and n >= 10 and img.n_frames >= 5


def test_labels():
    assert point_label("A11") == "A$_{11}$" and point_label("Q") == "Q"
    assert mode_color(4) == "red" and mode_color(5) == "blue"
