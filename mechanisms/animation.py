"""The reconfiguration animation: a GIF moving the mechanism through the modes.

The itinerary visits every mode through the transitions (:func:`itinerary`); each leg is
a sequence of configurations on the mode's curve (:func:`animate`), drawn beside the
static plane figure with a moving marker.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.transforms import IdentityTransform

from .drawing import _canvas, _limits, draw_mechanism
from .errors import NumericsError
from .numerics import newton_project, wrap_angles
from .plotting import _sym, mode_curves, plane_figure

__all__ = ["itinerary", "animate"]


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
