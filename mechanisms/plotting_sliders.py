"""Sliders in the mechanism drawings: each one a block on its guide line.

:func:`draw_guides` draws, for every slider of a system, its line (dash-dotted, through
the line's point and the moving point, a little beyond both) and a block centred on the
moving point and turned along the line; :func:`~mechanisms.plotting.draw_mechanism` calls
it.  The block's size is a fraction of the drawing's extent, so it reads the same at any
scale.

Examples
--------
>>> from matplotlib.figure import Figure
>>> from mechanisms.linkages.slider_crank import SliderCrank
>>> s = SliderCrank().build()
>>> ax = Figure().add_subplot()
>>> x = {"theta_crank": 0.0, "theta_coupler": 0.2013579208, "x": 6.899}
>>> p, a, u = guide_geometry(s, s.vector(x))[0]
>>> [round(float(v), 3) for v in p], a.tolist(), u.tolist()
([6.899, 1.0], [0.0, 1.0], [1.0, 0.0])
>>> draw_guides(s, s.vector(x), s.positions(x), ax)
1
"""

from __future__ import annotations

import numpy as np
from matplotlib.patches import Polygon

__all__ = ["guide_geometry", "draw_guides"]


def guide_geometry(system, x):
    """``[(moving point, line point, unit direction), ...]`` of the sliders at vector ``x``."""
    vals = system._guide_fn(x)
    pos = system.positions(x)
    out = []
    for k, (_, point, _, _, _) in enumerate(system.guides):
        a, d = vals[4 * k:4 * k + 2], vals[4 * k + 2:4 * k + 4]
        out.append((pos[point], a, d / max(np.hypot(*d), 1e-300)))
    return out


def draw_guides(system, x, pos, ax):
    """Draw every slider of ``system`` at vector ``x`` into ``ax``; returns how many."""
    if not system.guides:
        return 0
    pts = np.array(list(pos.values()))
    span = max(1.0, float(np.max(np.ptp(pts, axis=0))))
    w, h = 0.16 * span, 0.08 * span
    for (_, _, _, _, locked), (p, a, u) in zip(system.guides, guide_geometry(system, x)):
        ts = [0.0, float((p - a) @ u)]
        t0, t1 = min(ts) - 0.35 * span, max(ts) + 0.35 * span
        line = np.array([a + t0 * u, a + t1 * u])
        ax.plot(line[:, 0], line[:, 1], "-.", color="0.45", lw=1.1, zorder=1)
        n = np.array([-u[1], u[0]])
        corners = [p + sx * w / 2 * u + sy * h / 2 * n for sx, sy in
                   ((-1, -1), (1, -1), (1, 1), (-1, 1))]
        ax.add_patch(Polygon(corners, closed=True, fc="#c9d6e3" if locked else "#e3d9c9",
                             ec="0.2", lw=1.2, zorder=3.5))
    return len(system.guides)
