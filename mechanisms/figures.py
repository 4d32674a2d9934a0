"""All the figures of an analysis into a directory (``mechanisms analyze --out DIR``).

``plane.png`` (one plane, or the panels of :mod:`mechanisms.panels` for more than two
loops), ``modes.png``, ``transitions.png`` and, on request, ``reconfiguration.gif``
(:mod:`mechanisms.animation`).
"""

from __future__ import annotations

import os

from .animation import animate

from .panels import choose_planes, panels_figure
from .plotting import mode_curves, modes_figure, plane_figure, transitions_figure

__all__ = ["write_figures"]


def write_figures(report, out_dir, gif=True, progress=None):
    """Write ``plane.png``, ``modes.png``, ``transitions.png`` and ``reconfiguration.gif``.

    ``plane.png`` has one panel per plane of :func:`~mechanisms.panels.choose_planes` when
    the system has more than two loops (every mode distinct in one panel); the GIF is
    written only with ``gif=True``.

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
        if len(system.chains) > 2:
            # more than two loops: one plane hides modes, so as many planes as it takes
            planes, alike = choose_planes(system, curves)
            if alike:
                say(f"{len(alike)} pairs of modes project alike on every plane tried")
            panels_figure(report, planes, p, curves=curves)
        else:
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
