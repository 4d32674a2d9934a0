"""Figures of an analysis: the mode curves on the angle plane, mechanism drawings, a GIF.

The drawings of a configuration live in :mod:`mechanisms.drawing` (re-exported here), the
animation in :mod:`mechanisms.animation`, the multi-panel figure in :mod:`mechanisms.panels`
and :func:`~mechanisms.figures.write_figures` in :mod:`mechanisms.figures`.  Figures use matplotlib's object API with the Agg canvas (no pyplot state, no display).

* :func:`plane_figure` -- the 1-DOF mode curves on the system's plane (``phi_a``-``psi_a``)
  in distinct colours (ids 2, 3, 4, 5 in the paper's green, pink, red, blue), the
  transition points marked and labelled (the paper's Figures 4 and 6).
* :func:`draw_mechanism` / :func:`configurations_figure` -- the linkage in a configuration:
  binary links as bars, collinear ternary links as long bars, other links as filled
  polygons, joints as circles labelled ``A``, ``B``, ``A11``... (Figures 2 and 5).
* :func:`animate` -- a GIF moving the mechanism through the modes via the transitions.
* :func:`mechanisms.figures.write_figures` -- all of them into a directory.

Curves are traced numerically (:class:`~mechanisms.numerics.CurveTracer`) on each mode's
generators from the engine's certified sample and transition points.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp
from matplotlib.figure import Figure

from .drawing import _canvas, _greek, configurations_figure, draw_mechanism, point_label
from .errors import NumericsError
from .numerics import CurveTracer, wrap_angles

__all__ = ["MODE_COLORS", "mode_color", "mode_style", "mode_curves", "plane_figure",
           "draw_mechanism", "configurations_figure", "modes_figure", "transitions_figure",
           "point_label"]

#: Colours by mode id (the paper's Figure 6 for modes 2-5).
MODE_COLORS = {1: "0.45", 2: "tab:green", 3: "hotpink", 4: "red", 5: "blue"}
_EXTRA = ["tab:orange", "tab:purple", "tab:brown", "tab:cyan", "tab:olive", "gold"]


_PALETTE = [_EXTRA[(i + 5) % len(_EXTRA)] for i in range(len(_EXTRA))] + [
    "#1f77b4", "#d62728", "#2ca02c", "#8c564b", "#e377c2", "#7f7f7f", "#17becf", "#000080"]
_STYLES = ["-", "--", ":", "-.", (0, (6, 2, 1, 2, 1, 2))]


def mode_style(mode_id):
    """``(colour, line style)`` of a mode id: distinct for the first 75 ids.

    Ids 1-5 have the paper's colours, solid; then 14 colours, solid, then the same
    colours dashed, dotted, dash-dotted and dash-dot-dotted.

    Examples
    --------
    >>> mode_style(2), mode_style(9), mode_style(20)
    (('tab:green', '-'), ('tab:brown', '-'), ('gold', '--'))
    >>> len({str(mode_style(i)) for i in range(1, 76)})
    75
    """
    if mode_id in MODE_COLORS:
        return MODE_COLORS[mode_id], "-"
    n = mode_id - 1 - len(MODE_COLORS)
    return _PALETTE[n % len(_PALETTE)], _STYLES[(n // len(_PALETTE)) % len(_STYLES)]


def mode_color(mode_id):
    """Colour of a mode id (paper colours for 1-5, then :func:`mode_style`'s palette).

    Examples
    --------
    >>> mode_color(2), mode_color(9)
    ('tab:green', 'tab:brown')
    """
    return mode_style(mode_id)[0]


def _sym(system, text):
    """A mode's generator text (ours, but a Mode may be built by hand) read by trigfactor's
    grammar, never by sympy's eval-based ``sympify``."""
    from trigfactor import TRIG_FUNCTIONS, parse_text
    return parse_text(str(text), names={n: sp.Symbol(n) for n in system.coordinates},
                      functions=TRIG_FUNCTIONS)


def _admissible(system):
    if not system.inequalities:
        return lambda x: True
    from .base import numeric_function
    f = numeric_function(system.inequalities, system.angles, system.variables)
    return lambda x: bool(np.all(f(x) > 0))


def mode_curves(report, step=0.03):
    """Traced real admissible branches of every 1-DOF mode.

    Returns
    -------
    dict
        ``{mode id: [array of points (rows, unwrapped coordinates), ...]}``.
    """
    system = report.system
    ok = _admissible(system)
    out = {}
    for mode in report.modes:
        if mode.dof != 1:
            continue
        tracer = CurveTracer([_sym(system, g) for g in mode.generators], system.angles,
                             system.variables, admissible=ok)
        seeds = [mode.sample] + list(mode.samples) + [t.configuration for t in report.transitions
                                                      if mode.id in t.modes]
        branches = []
        for seed in seeds:
            x = system.vector(seed)
            if any(_near_curve(system, x, b) for b in branches):
                continue
            try:
                pts, _ = tracer.trace(x, step=step)
            except NumericsError:
                continue
            if len(pts) > 2:
                branches.append(pts)
        out[mode.id] = branches
    return out


def _near_curve(system, x, pts, tol=0.05):
    d = wrap_angles(pts - x, len(system.angles))
    d[:, len(system.angles):] /= max(1.0, float(np.max(np.abs(x[len(system.angles):] if
                                                          len(x) > len(system.angles) else 1))))
    return bool(np.min(np.linalg.norm(d, axis=1)) < tol)


def _plane_xy(system, pts, plane=None):
    i, j = (system.coordinates.index(n) for n in (plane or system.plane))
    xy = wrap_angles(np.asarray(pts)[:, [i, j]], 2)
    jumps = np.nonzero(np.max(np.abs(np.diff(xy, axis=0)), axis=1) > math.pi)[0]
    return np.split(xy, jumps + 1)


def _place_label(ax, text, x, y, placed, fontsize=8):
    """Annotate ``(x, y)`` at the first of four offsets whose box hits no earlier label."""
    scale = ax.figure.dpi / 72.0
    w, h = 0.62 * fontsize * len(text) * scale, 1.3 * fontsize * scale
    px, py = ax.transData.transform((x, y))
    lo, hi = ax.transData.transform((-math.pi, -math.pi)), ax.transData.transform((math.pi, math.pi))
    options = []
    for dx, dy in ((7, 7), (-7, 7), (7, -9), (-7, -9), (7, 16), (-7, -18)):
        x0 = px + dx * scale - (w if dx < 0 else 0)
        y0 = py + dy * scale - (h if dy < 0 else 0)
        box = (x0, y0, x0 + w, y0 + h)
        inside = box[0] >= lo[0] - 4 and box[2] <= hi[0] + 4 and box[1] >= lo[1] - 4 and box[3] <= hi[1] + 4
        clash = sum(max(0.0, min(box[2], b[2]) - max(box[0], b[0])) *
                    max(0.0, min(box[3], b[3]) - max(box[1], b[1])) for b in placed)
        options.append((not inside, clash, len(options), dx, dy, box))
    # the first free spot inside the plot; else the inside spot with the least overlap
    _, _, _, dx, dy, box = min(options)
    placed.append(box)
    ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points", fontsize=fontsize,
                zorder=6, ha="right" if dx < 0 else "left", va="top" if dy < 0 else "bottom",
                bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.85))


def plane_figure(report, path=None, curves=None, ax=None, marker=None, plane=None,
                 legend=True):
    """The mode curves and transitions on the system's plane (Figures 4 and 6).

    Parameters
    ----------
    report : Report
    path : str, optional
        Write a PNG there.
    curves : dict, optional
        Output of :func:`mode_curves` (traced when omitted).
    ax : matplotlib Axes, optional
        Draw into this axes instead of a new figure.
    marker : sequence of float, optional
        A configuration vector to mark (used by the animation).
    plane : pair of str, optional
        The two angles (default: the system's plane).
    legend : bool
        Draw the legend below the axes (the multi-panel figure draws one for all).

    Returns
    -------
    matplotlib.figure.Figure
        (or, when drawing into ``ax``, the marker's Line2D or None).
    """
    system = report.system
    plane = tuple(plane or system.plane or ())
    if len(plane) != 2:
        raise NumericsError(f"{system.name} has no plane to plot on")
    curves = mode_curves(report) if curves is None else curves
    fig = None
    if ax is None:
        fig = _canvas(Figure(figsize=(7.5, 8)))
        ax = fig.add_subplot(1, 1, 1)
    for mode in report.modes:
        if mode.dof >= 2:
            ax.set_facecolor("#f3f3f3")
            ax.fill([], [], color="#f3f3f3", ec="0.6",
                    label=f"mode {mode.id}: {mode.name} ({mode.dof}-DOF, the whole plane)")
    for mid, branches in curves.items():
        mode = report.mode(mid)
        for b, pts in enumerate(branches):
            for k, seg in enumerate(_plane_xy(system, pts, plane)):
                colour, style = mode_style(mid)
                ax.plot(seg[:, 0], seg[:, 1], color=colour, ls=style, lw=2,
                        label=f"mode {mid}: {mode.name}" if b == 0 and k == 0 else None)
    i, j = (system.coordinates.index(n) for n in plane)
    ax.set_xlim(-math.pi - 0.1, math.pi + 0.1)
    ax.set_ylim(-math.pi - 0.1, math.pi + 0.1)
    ax.set_aspect("equal")
    placed = []
    for t in report.transitions:
        x, y = t.configuration[plane[0]], t.configuration[plane[1]]
        xs = [x] + ([-x] if abs(abs(x) - math.pi) < 1e-9 else [])
        ys = [y] + ([-y] if abs(abs(y) - math.pi) < 1e-9 else [])
        for u in xs:
            for v in ys:       # a point on the boundary is drawn at every equivalent corner
                ax.plot([u], [v], "o", ms=8, mfc="white", mec="black", mew=1.5, zorder=5)
        _place_label(ax, t.label, x, y, placed)
    marker_line = None
    if marker is not None:
        p = wrap_angles(np.asarray(marker)[[i, j]], 2)
        marker_line, = ax.plot([p[0]], [p[1]], "*", ms=16, color="black", zorder=7)
    ticks = [-math.pi, -math.pi / 2, 0, math.pi / 2, math.pi]
    names = [r"$-\pi$", r"$-\pi/2$", "0", r"$\pi/2$", r"$\pi$"]
    ax.set_xticks(ticks, names)
    ax.set_yticks(ticks, names)
    ax.grid(alpha=0.3)
    ax.set_xlabel(_greek(plane[0]))
    ax.set_ylabel(_greek(plane[1]))
    if legend:
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2, fontsize=8,
                  frameon=False)
    if fig is None:
        return marker_line
    ax.set_title(f"{report.mechanism}: motion modes and transitions on the "
                 f"{_greek(plane[0])}\u2013{_greek(plane[1])} plane", fontsize=10)
    fig.tight_layout()
    if path:
        # the legend below the axes is part of the saved image, never clipped
        fig.savefig(path, dpi=120, bbox_inches="tight")
    return fig


def modes_figure(report, path=None):
    """Every mode of ``report`` drawn in its sample configuration (the paper's Figure 2).

    Returns
    -------
    matplotlib.figure.Figure
    """
    items = [(f"mode {m.id}: {m.name} ({m.dof}-DOF)", m.sample) for m in report.modes]
    return configurations_figure(report.system, items, path)


def transitions_figure(report, path=None):
    """Every transition configuration of ``report`` (the paper's Figure 5).

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    NumericsError
        When the report has no transition configuration to draw.
    """
    if not report.transitions:
        raise NumericsError(f"{report.mechanism}: no transition configurations to draw")
    items = [(f"{t.label} (inst. DOF {t.instantaneous_dof})", t.configuration)
             for t in report.transitions]
    return configurations_figure(report.system, items, path, ncols=4)
