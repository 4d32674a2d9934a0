"""Notebook display of a report: ``Report._repr_html_`` (Tables 1 and 2) and ``Report.plot``.

The HTML is parsed with the standard library and its cells compared with the paper's
Tables 1 and 2 (mode ids, DOF, names, the inactive joints A and B of mode 3, transition labels,
instantaneous DOF 2 and 4) and with the hand-derived transition values: at ``T(2^4)`` and
``T(3^5)`` the binary links are parallel to AB, so ``cos(phi_a) = -L1 / (a2 - a1) = -5/6``
(``phi_a = ±2.5559``) and ``L = L1 (a1 + a2) / (a2 - a1) = 100``; at the three-mode
transitions ``L = L1 = 25`` and the angles are 0 or pi.
"""

import math
from html.parser import HTMLParser

import pytest
from matplotlib.figure import Figure

from mechanisms import AnalysisError, analyze, get_linkage
from mechanisms.plotting import mode_color
from mechanisms.report import Report


class _Tables(HTMLParser):
    """Tables as ``{caption: [[cell, ...], ...]}`` (the header row first)."""

    def __init__(self):
        super().__init__()
        self.tables, self._rows, self._cell, self._caption = {}, None, None, None

    def handle_starttag(self, tag, attrs):
        if tag == "table":
            self._rows = []
        elif tag == "tr":
            self._rows.append([])
        elif tag in ("td", "th"):
            self._cell = ""
        elif tag == "caption":
            self._caption = ""

    def handle_endtag(self, tag):
        if tag in ("td", "th"):
            self._rows[-1].append(self._cell)
            self._cell = None
        elif tag == "caption":
            self._caption_done = self._caption
            self._caption = None
        elif tag == "table":
            self.tables[self._caption_done] = self._rows

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data
        elif self._caption is not None:
            self._caption += data


@pytest.fixture(scope="module")
def report():
    return analyze(get_linkage("eight-link").build())


@pytest.fixture(scope="module")
def tables(report):
    parser = _Tables()
    parser.feed(report._repr_html_())
    return parser.tables


def test_html_table1_is_the_papers(tables):
    rows = tables["Table 1. Motion modes"]
    assert rows[0] == ["Mode", "DOF", "Name", "Equations", "Inactive joints", "Characteristics"]
    body = rows[1:]
    assert [(r[0], r[1], r[2]) for r in body] == [
        ("1", "2", "double parallelogram"), ("2", "1", "kite"), ("3", "1", "planar 4R"),
        ("4", "1", "parallelogram"), ("5", "1", "isosceles trapezium")]
    assert [r[4] for r in body] == ["none", "none", "A, B", "none", "none"]
    assert "L - 25 = 0" in body[0][3]                                   # Eq. (4)
    assert body[1][3] == "phi_a + psi_a = 0" and body[2][3] == "phi_a - psi_a = 0"   # (9), (10)
    # Eqs. (12) and (13): the paper's g1, g2 (leading -281), the cos(phi_a -+ psi_a) terms
    assert "- 306*cos(phi_a - psi_a) + 295*cos(phi_a + psi_a) - 281 = 0" in body[3][3]
    assert "+ 295*cos(phi_a - psi_a) - 306*cos(phi_a + psi_a) - 281 = 0" in body[4][3]
    assert "are parallelograms" in body[0][5]
    assert all("anti-parallelograms" in r[5] for r in body[1:])
    assert "symmetric about line AB" in body[1][5]
    assert "rotationally symmetric" in body[3][5]
    assert "perpendicular bisector" in body[4][5]


def _config(cell):
    return {k: float(v) for k, v in (item.split("=") for item in cell.split())}


def test_html_table2_is_the_papers(tables):
    rows = tables["Table 2. Transition configurations"]
    assert rows[0] == ["Transition", "Modes", "Configuration", "Inst. DOF", "Characteristics"]
    body = rows[1:]
    assert [r[0] for r in body] == ["T(2^4) I", "T(2^4) II", "T(3^5) I", "T(3^5) II",
                                    "T(1^2^3) I", "T(1^2^3) II", "T(1^4^5) I", "T(1^4^5) II"]
    assert [r[3] for r in body] == ["2"] * 4 + ["4"] * 4
    phi0 = math.acos(-25 / (75 - 45))
    assert round(phi0, 4) == 2.5559
    for r in body[:4]:
        c = _config(r[2])
        assert abs(abs(c["phi_a"]) - phi0) < 1e-4 and abs(c["L"] - 100) < 1e-4
        assert "parallel to AB" in r[4]
    kite = [_config(r[2]) for r in body[:2]]
    assert all(abs(c["psi_a"] + c["phi_a"]) < 1e-4 for c in kite)          # Eqs. (15), (16)
    for r in body[4:]:
        c = _config(r[2])
        assert abs(c["L"] - 25) < 1e-4
        assert all(min(abs(c[a]), abs(abs(c[a]) - math.pi)) < 1e-4
                   for a in ("phi_a", "phi_b", "psi_a", "psi_b"))


def test_html_escapes_and_says_what_is_missing(report, tables):
    html = report._repr_html_()
    assert "No transition configurations between modes 2 and 5, 3 and 4." in html
    odd = Report(mechanism="a<b & c", parameters={}, coordinates=("x",), modes=(),
                 transitions=(), no_transitions=())
    assert "a&lt;b &amp; c" in odd._repr_html_() and "a<b" not in odd._repr_html_()


def test_plot_returns_figures(report, tmp_path):
    plane = report.plot()
    assert isinstance(plane, Figure)
    colours = {line.get_color() for line in plane.axes[0].get_lines()
               if len(line.get_xdata()) > 10}
    assert {mode_color(k) for k in (2, 3, 4, 5)} <= colours
    assert {t.label for t in report.transitions} <= {t.get_text() for t in plane.axes[0].texts}
    modes = report.plot("modes")
    assert isinstance(modes, Figure)
    assert [ax.get_title() for ax in modes.axes] == [
        f"mode {m.id}: {m.name} ({m.dof}-DOF)" for m in report.modes]
    path = tmp_path / "t.png"
    trans = report.plot("transitions", str(path))
    assert isinstance(trans, Figure) and len(trans.axes) == 8
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert trans.axes[0].get_title() == "T(2^4) I (inst. DOF 2)"


def test_plot_rejects_what_it_cannot_draw(report):
    with pytest.raises(AnalysisError, match="unknown figure 'curves'"):
        report.plot("curves")
    bare = Report(mechanism="m", parameters={}, coordinates=("x",), modes=(), transitions=(),
                  no_transitions=())
    with pytest.raises(AnalysisError, match="no system"):
        bare.plot("modes")


def test_engine_objects_keep_their_latex():
    """Appendix B's objects display as LaTeX: g1 as an element, g = g1 g2, the prime <g1>."""
    import sympy as sp
    from trigfactor import TrigRing, factor

    R = TrigRing(["phi_a", "psi_a"])
    g1 = R("-281 + 135*cos(2*phi_a) - 306*cos(phi_a - psi_a) + 295*cos(phi_a + psi_a)"
           " + 135*cos(2*psi_a)")
    g2 = R("-281 + 135*cos(2*phi_a) + 295*cos(phi_a - psi_a) - 306*cos(phi_a + psi_a)"
           " + 135*cos(2*psi_a)")
    text = g1._repr_latex_()
    assert text.startswith("$") and text.endswith("$") and "306" in text and r"\cos" in text
    F = factor(g1 * g2)
    assert F._repr_latex_().count("281") == 2
    ideal = R.ideal([g1])._repr_latex_()
    assert ideal.startswith(r"$\left\langle ") and ideal.endswith(r" \right\rangle$")
    assert sp.latex(g1.to_sympy()) in ideal
