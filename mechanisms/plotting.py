"""Figures of an analysis: the mode curves on the angle plane, mechanism drawings, a GIF.

Figures use matplotlib's object API with the Agg canvas (no pyplot state, no display).

* :func:`plane_figure` -- the 1-DOF mode curves on the system's plane (``phi_a``-``psi_a``)
  in distinct colours (ids 2, 3, 4, 5 in the paper's green, pink, red, blue), the
  transition points marked and labelled (the paper's Figures 4 and 6).
* :func:`draw_mechanism` / :func:`configurations_figure` -- the linkage in a configuration:
  binary links as bars, collinear ternary links as long bars, other links as filled
  polygons, joints as circles labelled ``A``, ``B``, ``A11``... (Figures 2 and 5).
* :func:`modes_figure` / :func:`transitions_figure` -- every mode in its sample
  configuration, every transition configuration (``modes.png``, ``transitions.png``).
* :func:`animate` -- a GIF moving the mechanism through the modes via the transitions.
* :func:`write_figures` -- all of them into a directory.

Curves are traced numerically (:class:`~mechanisms.numerics.CurveTracer`) on each mode's
generators from the engine's certified sample and transition points.
"""

from __future__ import annotations

import math
import os
import re

import numpy as np
import sympy as sp
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon
from matplotlib.transforms import IdentityTransform

from .errors import NumericsError
from .numerics import CurveTracer, newton_project, wrap_angles
from .plotting_sliders import draw_guides

__all__ = ["MODE_COLORS", "mode_color", "mode_curves", "plane_figure", "draw_mechanism",
           "configurations_figure", "modes_figure", "transitions_figure", "itinerary", "animate",
           "write_figures", "point_label"]

#: Colours by mode id (the paper's Figure 6 for modes 2-5).
MODE_COLORS = {1: "0.45", 2: "tab:green", 3: "hotpink", 4: "red", 5: "blue"}
_EXTRA = ["tab:orange", "tab:purple", "tab:brown", "tab:cyan", "tab:olive", "gold"]
_LINK_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#17becf", "#bcbd22"]


def mode_color(mode_id):
    """Colour of a mode id (paper colours for 1-5, then a fixed cycle).

    Examples
    --------
    >>> mode_color(2), mode_color(9)
    ('tab:green', 'tab:brown')
    """
    return MODE_COLORS.get(mode_id, _EXTRA[(mode_id - 1) % len(_EXTRA)])


def point_label(name):
    """Math-text label of a point name: ``A11`` -> ``A$_{11}$``.

    Examples
    --------
    >>> point_label("A11"), point_label("B")
    ('A$_{11}$', 'B')
    """
    m = re.match(r"^([A-Za-z]+)(\d+)$", name)
    return f"{m.group(1)}$_{{{m.group(2)}}}$" if m else name


def _sym(system, text):
    # by trigfactor's grammar, never sympify: the names come from a description file
    from trigfactor import TRIG_FUNCTIONS, parse_text
    names = {n: sp.Symbol(n) for n in system.coordinates}
    names.setdefault("pi", sp.pi)
    return parse_text(text, names=names, functions=TRIG_FUNCTIONS)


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


def _plane_xy(system, pts):
    i, j = (system.coordinates.index(n) for n in system.plane)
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


def _canvas(fig):
    FigureCanvasAgg(fig)
    return fig


def plane_figure(report, path=None, curves=None, ax=None, marker=None):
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

    Returns
    -------
    matplotlib.figure.Figure
        (or, when drawing into ``ax``, the marker's Line2D or None).
    """
    system = report.system
    if not system.plane:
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
            for k, seg in enumerate(_plane_xy(system, pts)):
                ax.plot(seg[:, 0], seg[:, 1], color=mode_color(mid), lw=2,
                        label=f"mode {mid}: {mode.name}" if b == 0 and k == 0 else None)
    i, j = (system.coordinates.index(n) for n in system.plane)
    ax.set_xlim(-math.pi - 0.1, math.pi + 0.1)
    ax.set_ylim(-math.pi - 0.1, math.pi + 0.1)
    ax.set_aspect("equal")
    placed = []
    for t in report.transitions:
        x, y = t.configuration[system.plane[0]], t.configuration[system.plane[1]]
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
    ax.set_xlabel(_greek(system.plane[0]))
    ax.set_ylabel(_greek(system.plane[1]))
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2, fontsize=8,
              frameon=False)
    if fig is None:
        return marker_line
    ax.set_title(f"{report.mechanism}: motion modes and transitions on the "
                 f"{_greek(system.plane[0])}\u2013{_greek(system.plane[1])} plane", fontsize=10)
    fig.tight_layout()
    if path:
        fig.savefig(path, dpi=120)
    return fig


def _greek(name):
    m = re.match(r"^(phi|psi|theta|alpha|beta|gamma)_?(\w*)$", name)
    return rf"$\{m.group(1)}_{{{m.group(2)}}}$" if m and m.group(2) else (
        rf"$\{m.group(1)}$" if m else name)


def _pixels_per_unit(ax, extent):
    """Screen pixels per data unit of an equal-aspect axes showing ``extent``."""
    fig = ax.figure
    box = ax.get_position(original=True)     # not the aspect-adjusted box of the current data
    w = box.width * fig.get_figwidth() * fig.dpi
    h = box.height * fig.get_figheight() * fig.dpi
    (x0, x1), (y0, y1) = extent
    return min(w / max(x1 - x0, 1e-12), h / max(y1 - y0, 1e-12))


def _text_half_size(text, fontsize, dpi, ppu):
    """Half width and half height (data units) of a label (math-text subscripts count less)."""
    subs = "".join(re.findall(r"\$_\{(\w+)\}\$", text))
    main = re.sub(r"\$_\{\w+\}\$", "", text)
    px = fontsize * dpi / 72.0
    return 0.31 * px * (len(main) + 0.7 * len(subs)) / ppu, 0.62 * px / ppu


def _segment_samples(segments, step):
    """Points every ``step`` along the segments (``[(p, q), ...]``), ends included."""
    out = []
    for p, q in segments:
        n = max(1, int(np.ceil(np.hypot(*(q - p)) / max(step, 1e-12))))
        out += [p + (q - p) * t for t in np.linspace(0, 1, n + 1)]
    return np.array(out).reshape(-1, 2)


def _place_boxes(anchors, half, centre, obstacles, radii, bounds=None, iterations=120):
    """Centres of label boxes near their anchors, overlapping no other box or obstacle.

    ``half`` holds each box's half width and height; ``obstacles`` are points (the joints,
    samples along the links) with a clearance radius each.  Boxes start just outside their
    joint, away from ``centre``, and are pushed apart along the axis of least overlap.
    """
    anchors = np.asarray(anchors, float).reshape(-1, 2)
    half = np.asarray(half, float).reshape(-1, 2)
    n = len(anchors)
    dirs = anchors - centre
    norms = np.hypot(dirs[:, 0], dirs[:, 1])
    dirs = np.where(norms[:, None] > 1e-9, dirs / np.maximum(norms, 1e-9)[:, None], [0.0, 1.0])
    r0 = radii[:n] if len(radii) >= n else np.zeros(n)
    with np.errstate(divide="ignore"):
        t = np.minimum((half[:, 0] + r0) / np.abs(dirs[:, 0]), (half[:, 1] + r0) / np.abs(dirs[:, 1]))
    spots = anchors + dirs * t[:, None] * 1.05
    margin = 0.15 * float(np.min(half[:, 1])) if n else 0.0
    obstacles = np.asarray(obstacles, float).reshape(-1, 2)
    radii = np.asarray(radii, float).reshape(-1)
    idx = np.arange(n)
    tie = np.where(idx[:, None] > idx[None, :], 1.0, -1.0)[:, :, None]   # coincident boxes split
    own = np.where(dirs != 0, np.sign(dirs), 1.0)[:, None, :]
    for _ in range(iterations):
        push = np.zeros((n, 2))
        for other, size, gain, fallback in ((spots, half, 0.5, tie), (obstacles, None, 0.6, own)):
            if not len(other):
                continue
            d = spots[:, None, :] - other[None, :, :]
            reach = half[:, None, :] + (size[None, :, :] + margin if size is not None
                                        else radii[None, :, None])
            over = reach - np.abs(d)
            hit = np.all(over > 0, axis=2)
            if size is not None:
                hit[idx, idx] = False
            if not hit.any():
                continue
            axis = np.argmin(over, axis=2)                     # push along the least overlap
            sign = np.where(d != 0, np.sign(d), np.broadcast_to(fallback, d.shape))
            for k in (0, 1):
                sel = hit & (axis == k)
                push[:, k] += gain * np.sum(np.where(sel, over[:, :, k] * sign[:, :, k], 0.0),
                                            axis=1)
        if not push.any():
            break
        spots += np.clip(push, -half, half)       # at most a box size per step
        if bounds is not None:
            (x0, x1), (y0, y1) = bounds
            spots[:, 0] = np.clip(spots[:, 0], x0 + half[:, 0], np.maximum(x0 + half[:, 0],
                                                                            x1 - half[:, 0]))
            spots[:, 1] = np.clip(spots[:, 1], y0 + half[:, 1], np.maximum(y0 + half[:, 1],
                                                                            y1 - half[:, 1]))
    return spots


def _spread_1d(xs, gap, iterations=200):
    """Positions near ``xs`` (sorted order kept) at least ``gap`` apart."""
    order = np.argsort(xs)
    want = np.asarray(xs, float)[order]
    out = want.copy()
    for _ in range(iterations):
        moved = False
        for k in range(1, len(out)):
            short = gap - (out[k] - out[k - 1])
            if short > 1e-12:
                out[k - 1] -= short / 2
                out[k] += short / 2
                moved = True
        if not moved:
            break
    res = np.empty_like(out)
    res[order] = out
    return res


def _collinear(pos):
    pts = np.array(list(pos.values()))
    sv = np.linalg.svd(pts - pts.mean(axis=0), compute_uv=False)
    return sv[0] > 0 and sv[-1] < 1e-7 * sv[0]


def _draw_layered(system, pos, ax, title, plain):
    """A collinear configuration: each link on its own layer, pins joining the layers."""
    pts = np.array(list(pos.values()))
    centre = pts.mean(axis=0)
    u = np.linalg.svd(pts - centre)[2][0]
    if u[0] < 0 or (abs(u[0]) < 1e-12 and u[1] < 0):
        u = -u
    s = {p: float((xy - centre) @ u) for p, xy in pos.items()}
    span = max(1.0, max(s.values()) - min(s.values()))
    n = len(system.links)
    gap = 0.055 * span
    layer = {name: (n - 1 - 2 * k) * gap / 2 for k, (name, _) in enumerate(system.links)}
    owners = {}
    colour = 0
    for name, lp in system.links:
        y = layer[name]
        xs = [s[p] for p in lp]
        if len(lp) == 2:
            ax.plot([min(xs), max(xs)], [y, y], color="0.15", lw=2.5, solid_capstyle="round")
        else:
            ax.plot([min(xs), max(xs)], [y, y], color=_LINK_COLORS[colour % len(_LINK_COLORS)],
                    lw=6, alpha=0.85, solid_capstyle="round")
            colour += 1
        for p in lp:
            owners.setdefault(p, []).append(y)
    groups = []
    for p in pos:
        ys = owners.get(p, [])
        if len(ys) < 2 and p not in system.frame_points:
            continue
        ax.plot([s[p], s[p]], [min(ys), max(ys)], ":", color="0.4", lw=1, zorder=3)
        ax.plot([s[p]] * len(ys), ys, "o", ms=5, mfc="white", mec="black", mew=1.1, zorder=4)
        for g in groups:
            if abs(g[0] - s[p]) < 1e-6 * span:
                g[1].append(p)
                g[2] = max(g[2], max(ys))
                break
        else:
            groups.append([s[p], [p], max(ys)])
    top = max(layer.values())
    extent = ((min(s.values()) - 0.08 * span, max(s.values()) + 0.08 * span),
              (-top - 0.45 * span, top + 0.55 * span))
    groups = sorted(groups)
    texts = ["=".join(n if plain else point_label(n) for n in g[1]) for g in groups]
    # rotated labels: their height runs along the line; neighbours closer than that are
    # moved apart and joined to their pin by a thin leader
    _, hh = _text_half_size("A", 7.5, ax.figure.dpi, _pixels_per_unit(ax, extent))
    xs = _spread_1d([g[0] for g in groups], 2.3 * hh) if groups else []
    for g, text, x in zip(groups, texts, xs):
        y = top + gap * 0.6
        if abs(x - g[0]) > 0.2 * hh:
            ax.plot([g[0], g[0], x], [top + gap * 0.15, top + gap * 0.35, y - gap * 0.05],
                    color="0.55", lw=0.6, zorder=3)
        ax.annotate(text, (x, y), fontsize=7.5, rotation=90, ha="center", va="bottom")
    ax.set_xlim(*extent[0])
    ax.set_ylim(*extent[1])
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.text(0.5, 0.02, "collinear: links drawn on separate layers, pins dotted",
            transform=ax.transAxes, ha="center", fontsize=7, color="0.35")
    if title:
        ax.set_title(title, fontsize=9)


def draw_mechanism(system, coords, ax, title=None, labels=True, limits=None, plain=False,
                   layered=None):
    """Draw the linkage at a configuration into ``ax`` (bars, polygons, labelled joints).

    ``plain=True`` writes labels without math text (faster, for animations).  A collinear
    configuration is drawn with each link on its own layer unless ``layered=False``.
    """
    pos = system.positions(coords)
    # sliders are drawn as blocks on their guides, in the plane (never on layers)
    if layered or (layered is None and not system.guides and _collinear(pos)):
        return _draw_layered(system, pos, ax, title, plain)
    draw_guides(system, system.vector(coords) if isinstance(coords, dict) else coords, pos, ax)
    owners = {}
    for name, pts in system.links:
        for p in pts:
            owners.setdefault(p, []).append(name)
    centre = np.mean(np.array(list(pos.values())), axis=0)
    if len(system.frame_points) >= 2:
        a, b = (pos[n] for n in system.frame_points[:2])
        ax.plot([a[0], b[0]], [a[1], b[1]], "--", color="0.6", lw=1, zorder=1)
    colour = 0
    for k, (name, pts) in enumerate(system.links):
        xy = np.array([pos[p] for p in pts])
        if len(pts) == 2:
            ax.plot(xy[:, 0], xy[:, 1], color="0.15", lw=2.5, solid_capstyle="round", zorder=3)
            continue
        c = _LINK_COLORS[colour % len(_LINK_COLORS)]
        colour += 1
        d = xy - xy[0]
        span = np.max(np.linalg.norm(d, axis=1))
        u = d[np.argmax(np.linalg.norm(d, axis=1))] / max(span, 1e-12)
        off = np.abs(d[:, 0] * u[1] - d[:, 1] * u[0])
        if np.max(off) < 1e-9 * max(1.0, span):
            order = np.argsort(d @ u)
            ax.plot(xy[order, 0], xy[order, 1], color=c, lw=6.5 if colour % 2 else 4, alpha=0.85,
                    solid_capstyle="round", zorder=2)
        else:
            ax.add_patch(Polygon(xy, closed=True, fc=c, ec=c, alpha=0.45, lw=2, zorder=2))
    drawn, segments = [], []
    slid = {g[1] for g in system.guides}
    for name, pts in system.links:
        xy = np.array([pos[p] for p in pts])
        if len(pts) == 2:
            segments.append((xy[0], xy[1]))
            continue
        d = xy - xy[0]
        u = d[np.argmax(np.linalg.norm(d, axis=1))]
        if np.max(np.abs(d[:, 0] * u[1] - d[:, 1] * u[0])) < 1e-9 * max(1.0, np.hypot(*u) ** 2):
            order = np.argsort(d @ u)
            segments.append((xy[order[0]], xy[order[-1]]))
        else:
            segments += [(xy[i], xy[(i + 1) % len(xy)]) for i in range(len(xy))]
    for p, xy in pos.items():
        if len(owners.get(p, ())) < 2 and p not in system.frame_points and p not in slid:
            continue
        ax.plot([xy[0]], [xy[1]], "o", ms=5.5, mfc="white", mec="black", mew=1.2, zorder=4)
        if not labels:
            continue
        for entry in drawn:
            if np.hypot(*(entry[0] - xy)) < 1e-6 * (1 + np.hypot(*xy)):
                entry[1].append(p)
                break
        else:
            drawn.append((xy, [p]))
    if labels and drawn:
        _label_joints(ax, drawn, segments, centre, pos, limits, plain)
    ax.set_aspect("equal")
    if limits is not None:
        ax.set_xlim(*limits[0])
        ax.set_ylim(*limits[1])
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=9)


def _label_joints(ax, drawn, segments, centre, pos, limits, plain, fontsize=8):
    """Labels of the joints, each next to its joint, clear of the other labels, joints, links."""
    pts = np.array(list(pos.values()))
    if limits is None:
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        pad = 0.1 * max(1e-9, float(np.max(hi - lo)))
        limits = ((lo[0] - pad, hi[0] + pad), (lo[1] - pad, hi[1] + pad))
    ppu = _pixels_per_unit(ax, limits)
    dpi = ax.figure.dpi
    texts = ["=".join(n if plain else point_label(n) for n in names) for _, names in drawn]
    half = [_text_half_size(t, fontsize, dpi, ppu) for t in texts]
    anchors = np.array([xy for xy, _ in drawn])
    joint_r = 4.5 / ppu * dpi / 72.0 * 1.2
    line_pts = _segment_samples(segments, min(h for _, h in half))
    obstacles = np.vstack([anchors, line_pts]) if len(line_pts) else anchors
    radii = np.concatenate([np.full(len(anchors), joint_r),
                            np.full(len(line_pts), 2.2 / ppu * dpi / 72.0)])
    spots = _place_boxes(anchors, half, centre, obstacles, radii, bounds=limits)
    for (xy, _), text, spot, (hw, hh) in zip(drawn, texts, spots, half):
        far = np.hypot(*(spot - xy)) > 1.8 * (max(hw, hh) + joint_r)
        ax.annotate(text, xy, spot, fontsize=fontsize, ha="center", va="center", zorder=6,
                    bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.7),
                    arrowprops=dict(arrowstyle="-", lw=0.5, color="0.5",
                                    shrinkA=0, shrinkB=2) if far else None)


def _limits(system, configs, pad=0.12):
    pts = np.array([p for c in configs for p in system.positions(c).values()])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    span = max(hi - lo) * (1 + 2 * pad)
    mid = (lo + hi) / 2
    return (mid[0] - span / 2, mid[0] + span / 2), (mid[1] - span / 2, mid[1] + span / 2)


def configurations_figure(system, items, path=None, ncols=3):
    """A grid of mechanism drawings: ``items`` is ``[(title, configuration), ...]``."""
    n = len(items)
    ncols = min(ncols, n)
    nrows = math.ceil(n / ncols)
    fig = _canvas(Figure(figsize=(4.6 * ncols, 4.6 * nrows)))
    for k, (title, conf) in enumerate(items):
        ax = fig.add_subplot(nrows, ncols, k + 1)
        draw_mechanism(system, conf, ax, title=title, limits=_limits(system, [conf]))
    fig.tight_layout()
    if path:
        fig.savefig(path, dpi=110)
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


# -- animation ---------------------------------------------------------------------------

def itinerary(report):
    """Order of visits for the animation: ``[(mode id, start transition, end transition)]``.

    A walk over the transition graph that starts at the first transition and, from the
    current mode, moves to the nearest unvisited transition, preferring transitions that
    lead to unvisited modes, until every mode has been visited.
    """
    trans = list(report.transitions)
    if not trans:
        return []
    toured, used = set(), set()
    cur_t = trans[0]
    cur_mode = cur_t.modes[0]
    legs = []
    for _ in range(4 * len(trans) + 2):
        if len(toured) == len(report.modes):
            break
        options = [t for t in trans if cur_mode in t.modes and t is not cur_t
                   and t.label not in used]
        if not options:
            break
        nxt = min(options, key=lambda t: (all(m in toured or m == cur_mode for m in t.modes),
                                          _dist(report.system, cur_t, t)))
        legs.append((cur_mode, cur_t, nxt))
        toured.add(cur_mode)
        used.add(nxt.label)
        new = [m for m in nxt.modes if m not in toured] or [m for m in nxt.modes
                                                            if m != cur_mode]
        cur_mode, cur_t = new[0], nxt
    return legs


def _dist(system, a, b):
    x, y = system.vector(a.configuration), system.vector(b.configuration)
    return float(np.linalg.norm(wrap_angles(x - y, len(system.angles))[:len(system.angles)]))


def _leg_points(report, curves, mode_id, a, b, frames):
    system = report.system
    mode = report.mode(mode_id)
    xa, xb = system.vector(a.configuration), system.vector(b.configuration)
    na = len(system.angles)
    if mode.dof == 1:
        for pts in curves.get(mode_id, []):
            da = np.linalg.norm(wrap_angles(pts - xa, na)[:, :na], axis=1)
            db = np.linalg.norm(wrap_angles(pts - xb, na)[:, :na], axis=1)
            ia, ib = int(np.argmin(da)), int(np.argmin(db))
            if da[ia] > 0.1 or db[ib] > 0.1:
                continue
            closed = np.linalg.norm(wrap_angles(pts[0] - pts[-1], na)[:na]) < 0.1
            if closed:
                m = len(pts) - 1
                ia, ib = ia % m, ib % m
                fwd, back = (ib - ia) % m, (ia - ib) % m
                idx = (np.array([(ia + k) % m for k in range(fwd + 1)]) if fwd <= back else
                       np.array([(ia - k) % m for k in range(back + 1)]))
            else:
                idx = np.arange(ia, ib + (1 if ib >= ia else -1), 1 if ib >= ia else -1)
            sel = idx[np.linspace(0, len(idx) - 1, max(2, frames)).astype(int)]
            return [pts[i] for i in sel]
        return []
    fun_exprs = [_sym(system, g) for g in mode.generators]
    from .base import numeric_function, numeric_jacobian
    f = numeric_function(fun_exprs, system.angles, system.variables)
    J = numeric_jacobian(fun_exprs, system.angles, system.variables)
    delta = wrap_angles(xb - xa, na)
    out, x = [], xa
    for s in np.linspace(0, 1, frames):
        try:
            x = newton_project(f, J, xa + s * delta)
        except NumericsError:
            continue
        out.append(x)
    return out


def animate(report, path, curves=None, frames_per_leg=20, hold=4, fps=10):
    """Write a GIF moving the mechanism through the modes via the transitions.

    Returns
    -------
    int
        Number of frames written.
    """
    from matplotlib.animation import PillowWriter
    system = report.system
    curves = mode_curves(report) if curves is None else curves
    frames = []
    for mode_id, a, b in itinerary(report):
        pts = _leg_points(report, curves, mode_id, a, b, frames_per_leg)
        if not pts:
            continue
        mode = report.mode(mode_id)
        frames += [(pts[0], a.label)] * hold
        frames += [(p, f"mode {mode.id}: {mode.name} ({mode.dof}-DOF)") for p in pts[1:-1]]
        frames += [(pts[-1], b.label)] * hold
    if not frames:
        raise NumericsError(f"{system.name}: no path through the transitions to animate")
    limits = _limits(system, [f[0] for f in frames[::3]])
    dpi = 72
    fig = _canvas(Figure(figsize=(11, 5.6), dpi=dpi))
    ax1 = fig.add_axes([0.01, 0.02, 0.48, 0.92])
    marker, to_pixel = None, None
    if system.plane:
        # the plane panel is static: render it once, paste it with figimage, move a marker
        pf = _canvas(Figure(figsize=(5.6, 5.6), dpi=dpi))
        pax = pf.add_subplot(1, 1, 1)
        plane_figure(report, curves=curves, ax=pax)
        pax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2, fontsize=7,
                   frameon=False)
        pf.tight_layout()
        pf.canvas.draw()
        image = np.asarray(pf.canvas.buffer_rgba()).copy()
        x_off = int(fig.bbox.width) - image.shape[1]
        fig.figimage(image, xo=x_off, yo=0, origin="upper")
        trans = pax.transData

        def to_pixel(p):
            u, v = trans.transform(p)
            return u + x_off, v

        marker = Line2D([], [], marker="*", ms=15, color="black", ls="none",
                        transform=IdentityTransform())
        fig.add_artist(marker)
    i, j = ((system.coordinates.index(n) for n in system.plane) if system.plane else (0, 0))

    def draw(k):
        x, label = frames[k]
        ax1.clear()
        draw_mechanism(system, x, ax1, title=label, limits=limits, plain=True, layered=False)
        if marker is not None:
            u, v = to_pixel(wrap_angles(np.asarray(x)[[i, j]], 2))
            marker.set_data([u], [v])
        return []

    writer = PillowWriter(fps=fps)
    with writer.saving(fig, path, dpi):
        for k in range(len(frames)):
            draw(k)
            writer.grab_frame()
    return len(frames)


def write_figures(report, out_dir, gif=True, progress=None):
    """Write ``plane.png``, ``modes.png``, ``transitions.png`` and ``reconfiguration.gif``.

    Returns
    -------
    list of str
        Paths written.
    """
    say = progress or (lambda m: None)
    os.makedirs(out_dir, exist_ok=True)
    system = report.system
    written = []
    say("tracing mode curves")
    curves = mode_curves(report)
    if system.plane:
        p = os.path.join(out_dir, "plane.png")
        plane_figure(report, p, curves=curves)
        written.append(p)
    p = os.path.join(out_dir, "modes.png")
    modes_figure(report, p)
    written.append(p)
    if report.transitions:
        p = os.path.join(out_dir, "transitions.png")
        transitions_figure(report, p)
        written.append(p)
        if gif:
            say("rendering the animation")
            p = os.path.join(out_dir, "reconfiguration.gif")
            animate(report, p, curves=curves)
            written.append(p)
    return written
