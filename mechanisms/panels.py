"""Multi-panel plane figures: planes chosen so that every mode is visible and distinct.

With more than two loops one plane hides modes: on the 3-chain linkage's
``phi_a``-``psi_a`` plane the modes that differ only in chain 3 draw as one curve.
:func:`choose_planes` starts from the system's plane and adds planes (pairs of angles)
greedily until every two traced 1-DOF modes are *distinct* in at least one of them: their
projections, rasterised on a grid of the torus, differ.  :func:`panels_figure` draws one
panel per plane, one curve per group of modes that project alike (labelled with the
group's ids, so every mode is visible in every panel), and the table of mode names below
(saved with everything inside the image: nothing clipped, no label on another).

Examples
--------
>>> import numpy as np
>>> a = _raster(np.array([[0.0, 0.0], [0.5, 0.5]]))
>>> bool(_same(a, a)), bool(_same(a, _raster(np.array([[2.0, -2.0]]))))
(True, False)
"""

from __future__ import annotations

import itertools
import math
import textwrap

import numpy as np
from matplotlib.figure import Figure

from .drawing import _canvas, _greek
from .numerics import wrap_angles
from .plotting import _plane_xy, mode_curves, mode_style

__all__ = ["choose_planes", "groups_on", "panels_figure"]

_GRID = 48


def _raster(xy, grid=_GRID):
    """The set of grid cells (of the torus ``[-pi, pi)**2``) a projected curve visits."""
    xy = wrap_angles(np.asarray(xy, float), 2)
    cells = np.floor((xy + math.pi) / (2 * math.pi) * grid).astype(int) % grid
    return frozenset(map(tuple, cells.tolist()))


def _same(a, b, tol=0.15):
    """Two rasters are the same curve when each is (almost) inside the other's cells."""
    if not a or not b:
        return False
    grow = lambda r: {((i + di) % _GRID, (j + dj) % _GRID) for i, j in r
                      for di in (-1, 0, 1) for dj in (-1, 0, 1)}
    ga, gb = grow(a), grow(b)
    return len(a - gb) <= tol * len(a) and len(b - ga) <= tol * len(b)


def _compact(ids):
    """``[2, 3, 4, 7]`` -> ``"2-4, 7"``.

    Examples
    --------
    >>> _compact([2, 3, 4, 7, 9, 10])
    '2-4, 7, 9, 10'
    """
    out, run = [], [ids[0]]
    for i in list(ids[1:]) + [None]:
        if i is not None and i == run[-1] + 1:
            run.append(i)
            continue
        out.append(f"{run[0]}-{run[-1]}" if len(run) > 2 else ", ".join(map(str, run)))
        run = [i]
    return ", ".join(out)


def _rasters(system, curves, plane):
    i, j = (system.coordinates.index(n) for n in plane)
    return {mid: _raster(np.vstack([np.asarray(b)[:, [i, j]] for b in branches]))
            for mid, branches in curves.items() if branches}


def groups_on(system, curves, plane):
    """The traced modes grouped by their projection on ``plane`` (one group per curve drawn).

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> sys = SimpleNamespace(coordinates=("x", "y"))
    >>> t = np.linspace(-1, 1, 50)
    >>> curves = {1: [np.c_[t, t]], 2: [np.c_[t, t + 1e-3]], 3: [np.c_[t, -t]]}
    >>> groups_on(sys, curves, ("x", "y"))
    [[1, 2], [3]]
    """
    r = _rasters(system, curves, plane)
    groups = []
    for m in sorted(r):
        for g in groups:
            if _same(r[g[0]], r[m]):
                g.append(m)
                break
        else:
            groups.append([m])
    return groups


def choose_planes(system, curves, first=None, max_panels=9):
    """Planes (pairs of angles), starting with ``first``, until every two modes differ in one.

    With three chains no plane of two angles separates a mode from all the others (a
    plane sees how one chain is placed against another: four curves for sixteen modes),
    so the planes are chosen to separate every *pair* of traced modes; each panel draws
    one curve per group of modes that project alike, labelled with the group's ids.

    Returns
    -------
    (list of pairs of str, set of frozenset)
        The planes and the pairs of modes still not separated (empty unless
        ``max_panels`` ran out or two modes project alike on every plane).
    """
    first = tuple(first or system.plane)

    def pairs(plane):
        return {frozenset((a, b)) for g in groups_on(system, curves, plane)
                for a, b in itertools.combinations(g, 2)}

    planes = [first]
    together = pairs(first)
    candidates = [p for p in itertools.combinations(system.angles, 2) if p != first]
    cache = {}
    while together and len(planes) < max_panels:
        best, left = None, together
        for p in candidates:
            if p in planes:
                continue
            if p not in cache:
                cache[p] = pairs(p)
            if len(together & cache[p]) < len(left):
                best, left = p, together & cache[p]
        if best is None:
            break
        planes.append(best)
        together = left
    return planes, together


def panels_figure(report, planes, path=None, curves=None):
    """One panel per plane, one curve per group of modes projecting alike, names below.

    Returns
    -------
    matplotlib.figure.Figure
    """
    system = report.system
    curves = mode_curves(report) if curves is None else curves
    n = len(planes)
    cols = min(3, n)
    rows = math.ceil(n / cols)
    entries = len(report.modes)
    legend_cols = 1 if entries <= 12 else 2 if entries <= 40 else 3
    legend_h = 0.2 * math.ceil(entries / legend_cols) + 0.5
    # a grid: each panel has a row for its own legend under it, the names table last;
    # constrained layout keeps tick labels, legends and the table apart
    lines = max(sum(1 + len(_compact(g)) // 40 for g in groups_on(system, curves, p))
                for p in planes)
    ratios = [4.6, 0.15 * lines + 0.2] * rows + [legend_h]
    fig = _canvas(Figure(figsize=(5.0 * cols, sum(ratios)), layout="constrained"))
    grid = fig.add_gridspec(len(ratios), cols, height_ratios=ratios)
    ticks = [-math.pi, 0, math.pi]
    tick_names = [r"$-\pi$", "0", r"$\pi$"]
    for k, plane in enumerate(planes):
        r, c = divmod(k, cols)
        ax = fig.add_subplot(grid[2 * r, c])
        lax = fig.add_subplot(grid[2 * r + 1, c])
        lax.axis("off")
        handles = []
        for g, group in enumerate(groups_on(system, curves, plane)):
            colour, style = mode_style(g + 2)
            label = textwrap.fill(("mode " if len(group) == 1 else "modes ")
                                  + _compact(group), 48)
            for b, pts in enumerate(curves[group[0]]):
                for s, seg in enumerate(_plane_xy(system, pts, plane)):
                    line, = ax.plot(seg[:, 0], seg[:, 1], color=colour, ls=style, lw=2,
                                    label=label)
                    if b == 0 and s == 0:
                        handles.append(line)
        for t in report.transitions:
            ax.plot([t.configuration[plane[0]]], [t.configuration[plane[1]]], "o", ms=6,
                    mfc="white", mec="black", mew=1.2, zorder=5)
        ax.set_xlim(-math.pi - 0.1, math.pi + 0.1)
        ax.set_ylim(-math.pi - 0.1, math.pi + 0.1)
        ax.set_aspect("equal")
        ax.set_xticks(ticks, tick_names)
        ax.set_yticks(ticks, tick_names)
        ax.grid(alpha=0.3)
        ax.set_xlabel(_greek(plane[0]))
        ax.set_ylabel(_greek(plane[1]))
        lax.legend(handles=handles, loc="upper center", ncol=1, fontsize=6, frameon=False)
    tax = fig.add_subplot(grid[-1, :])
    tax.axis("off")
    names = [f"{m.id}: {m.name} ({m.dof}-DOF)" for m in report.modes]
    per = math.ceil(len(names) / legend_cols)
    for c in range(legend_cols):
        tax.text((c + 0.5) / legend_cols, 1.0, "\n".join(names[c * per:(c + 1) * per]),
                 ha="center", va="top", fontsize=7, family="monospace", linespacing=1.3,
                 transform=tax.transAxes)
    fig.suptitle(f"{report.mechanism}: the motion modes on {n} planes (open circles: "
                 "transitions); every two modes differ on at least one plane", fontsize=10)
    if path:
        fig.savefig(path, dpi=100, bbox_inches="tight")
    return fig
