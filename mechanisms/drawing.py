"""Drawings of a linkage in a configuration (the paper's Figures 2 and 5).

Binary links as bars, collinear ternary links as long bars, other links as filled
polygons, joints as circles labelled ``A``, ``B``, ``A11``...; labels placed so that they
overlap neither each other nor the links.  Figures use matplotlib's object API with the
Agg canvas (no pyplot state, no display).
"""

from __future__ import annotations

import math
import re

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Polygon

from .plotting_sliders import draw_guides


__all__ = ["draw_mechanism", "configurations_figure", "point_label"]

_LINK_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#17becf", "#bcbd22"]


def point_label(name):
    """Math-text label of a point name: ``A11`` -> ``A$_{11}$``.

    Examples
    --------
    >>> point_label("A11"), point_label("B")
    ('A$_{11}$', 'B')
    """
    m = re.match(r"^([A-Za-z]+)(\d+)$", name)
    return f"{m.group(1)}$_{{{m.group(2)}}}$" if m else name


def _canvas(fig):
    FigureCanvasAgg(fig)
    return fig


def _greek(name):
    m = re.match(r"^(phi|psi|chi|eta|zeta|rho|sigma|tau|omega|theta|alpha|beta|gamma)_?(\w*)$", name)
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


# -- animation ---------------------------------------------------------------------------
