"""Figures of families: the region map of a sweep (two parameters), its strip chart (one),
and the classification's map with the exact critical curves.

One colour per class (a mode signature, or a failure), a legend giving each in words, the
plug-in's default point (the paper's, for the 8-link) marked when it lies in the box.
"""

from __future__ import annotations

import textwrap
from fractions import Fraction

__all__ = ["sweep_figure", "class_colours", "mark_default"]


def _plt():
    import matplotlib
    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    return plt


def class_colours(labels):
    """``{label: colour}``: tab20 in order of first appearance, failures in greys.

    Examples
    --------
    >>> sorted(class_colours(["timeout", "1-DOF general"]).items())[1]
    ('timeout', '#9e9e9e')
    """
    plt = _plt()
    cmap = plt.get_cmap("tab10" if len(labels) <= 10 else "tab20")
    greys = {"error": "#616161", "timeout": "#9e9e9e", "cannot be assembled / invalid": "#e0e0e0",
             "not analysed": "#ffffff"}
    out, k = {}, 0
    for lab in labels:
        if lab in out:
            continue
        if lab in greys:
            out[lab] = greys[lab]
        else:
            out[lab] = cmap(k % cmap.N)
            k += 1
    return out


def mark_default(ax, default, names, box, fixed=None):
    """Mark the default point (a star) when it lies in the box and the fixed values match."""
    try:
        coords = [float(Fraction(str(default[n]))) for n in names]
    except KeyError:
        return
    if any(str(default.get(n)) != str(v) for n, v in (fixed or {}).items() if n in default):
        return
    inside = all(float(lo) <= c <= float(hi) for c, (lo, hi) in zip(coords, box))
    if not inside:
        return
    if len(coords) == 1:
        coords.append(0.5)
    ax.plot(*coords, marker="*", markersize=16, color="gold", markeredgecolor="black",
            zorder=5, label="default point (" + ", ".join(f"{n} = {default[n]}"
                                                          for n in names) + ")")


def _wrap(text, width=100):
    return "\n".join(textwrap.wrap(text, width)) or text


def sweep_figure(result, path=None):
    """The map (two varied parameters) or strip chart (one) of a :class:`SweepResult`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .runner import record_label
    plt = _plt()
    names = result.grid.names
    recs = result.records
    labels = [record_label(r) for r in recs]
    colours = class_colours(labels)
    fig, ax = plt.subplots(figsize=(8, 6) if len(names) >= 2 else (9, 3.2))
    box = [result.grid.box()[n] for n in names[:2]]
    xs = [float(Fraction(r["parameters"][names[0]])) for r in recs]
    if len(names) >= 2:
        ys = [float(Fraction(r["parameters"][names[1]])) for r in recs]
        size = max(8.0, min(120.0, 6000.0 / max(1, len(recs))))
        for lab in colours:
            pts = [(x, y) for x, y, l in zip(xs, ys, labels) if l == lab]
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=size, marker="s",
                       color=colours[lab], edgecolors="none", label=_wrap(f"{lab} ({len(pts)})"))
        ax.set_ylabel(names[1])
        extra = f" (other varied parameters: {', '.join(names[2:])})" if len(names) > 2 else ""
        ax.set_title(f"{recs[0]['linkage'] if recs else ''}: mode signatures over "
                     f"{names[0]}, {names[1]}{extra}")
    else:
        for lab in colours:
            pts = [x for x, l in zip(xs, labels) if l == lab]
            ax.scatter(pts, [0.5] * len(pts), s=80, marker="|", linewidths=6,
                       color=colours[lab], label=_wrap(f"{lab} ({len(pts)})"))
        ax.set_yticks([])
        ax.set_ylim(0, 1)
        ax.set_title(f"{recs[0]['linkage'] if recs else ''}: mode signatures along {names[0]}")
    fixed = {n: v for n, v in result.grid.fixed}
    mark_default(ax, {k: str(v) for k, v in result.default.items()}, names[:2], box,
                 {k: str(v) for k, v in fixed.items()})
    ax.set_xlabel(names[0])
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=1,
              frameon=False)
    if path is not None:
        fig.savefig(path, dpi=110, bbox_inches="tight")
        plt.close(fig)
    return fig
