"""Figures of families: the region map of a sweep (two parameters), its strip chart (one),
and the classification's map with the exact critical curves.

One colour per class (a mode signature, or a failure), a legend giving each in words, the
plug-in's default point (the paper's, for the 8-link) marked when it lies in the box.
"""

from __future__ import annotations

import textwrap
from fractions import Fraction

__all__ = ["sweep_figure", "classification_figure", "class_colours", "mark_default"]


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
    from .labels import record_label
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


def _stack_position(ys_roots, y):
    k = 0
    for r in ys_roots:
        if y > r:
            k += 1
    return 2 * k


def classification_figure(result, path=None, pixels=160):
    """The region map of a :class:`~mechanisms.families.classify.Classification`.

    Two parameters: every pixel is coloured by the region of its cell (column and stack
    position found numerically, for drawing only); the exact critical curves are drawn on
    top; regions of lower dimension (on curves, at points) are marked at their samples.
    One parameter: a strip with the critical values as vertical lines.
    """
    import numpy as np
    import sympy as sp
    plt = _plt()
    names = result.names
    labels = [r.label for r in result.regions]
    colours = class_colours(labels)
    where = {c.position: r for r in result.regions for c in r.cells}
    fig, ax = plt.subplots(figsize=(8.5, 6.5) if len(names) == 2 else (9, 3.2))
    (x,) = names[:1]
    xlo, xhi = (float(v) for v in result.box[x])
    seen = set()
    if len(names) == 2:
        y = names[1]
        ylo, yhi = (float(v) for v in result.box[y])
        X, Y = sp.Symbol(x), sp.Symbol(y)
        xsf = [float(r.evalf(20)) for r in result.xs]
        img = np.ones((pixels, pixels, 4))
        gx = np.linspace(xlo, xhi, pixels + 2)[1:-1]
        gy = np.linspace(ylo, yhi, pixels + 2)[1:-1]
        polys = [sp.Poly(f, Y) for f in result.critical]
        for i, xv in enumerate(gx):
            col = 2 * sum(xv > c for c in xsf)
            roots = []
            for p in polys:
                coeffs = [float(sp.sympify(c, strict=True).subs(X, xv)) for c in p.all_coeffs()]
                if len(coeffs) < 2:
                    continue
                for r in np.roots(coeffs):
                    if abs(r.imag) < 1e-9 and ylo < r.real < yhi:
                        roots.append(r.real)
            roots = sorted(roots)
            for j, yv in enumerate(gy):
                reg = where.get((col, _stack_position(roots, yv)))
                if reg is not None:
                    img[j, i] = _rgba(colours[reg.label])
        ax.imshow(img, origin="lower", extent=(xlo, xhi, ylo, yhi), aspect="auto",
                  interpolation="nearest")
        mx, my = np.meshgrid(np.linspace(xlo, xhi, 400), np.linspace(ylo, yhi, 400))
        for f in result.critical:
            fn = sp.lambdify((X, Y), f, "numpy")
            val = np.asarray(fn(mx, my), dtype=float) * np.ones_like(mx)
            if val.min() < 0 < val.max():
                ax.contour(mx, my, val, levels=[0], colors="black", linewidths=1.0)
        for r in result.regions:
            if r.dim < 2 and all(v is not None for v in r.sample.values()):
                for c in r.cells:
                    if all(v is not None for v in c.sample.values()):
                        ax.plot(float(c.sample[x]), float(c.sample[y]),
                                marker="o" if r.dim == 1 else "D", markersize=5,
                                color=colours[r.label], markeredgecolor="black")
        ax.set_ylabel(y)
    else:
        for c in result.cells:
            reg = where.get(c.position)
            if reg is None or c.dim != 1:
                continue
            s = c.sample[x]
            ax.axvspan(*_cell_span(result, c.position[1], xlo, xhi), color=colours[reg.label])
        for r in result.xs or []:
            pass
        for f in result.critical:
            for r in sp.real_roots(sp.Poly(f, sp.Symbol(x))):
                if xlo < float(r) < xhi:
                    ax.axvline(float(r), color="black", linewidth=1.2)
        ax.set_yticks([])
    for r in result.regions:
        if r.label in seen:
            continue
        seen.add(r.label)
        ax.plot([], [], marker="s", linestyle="", markersize=10, color=colours[r.label],
                label=_wrap(f"{r.label}"))
    defaults = {k: str(v) for k, v in getattr(result, "defaults", {}).items()}
    mark_default(ax, defaults, names, [result.box[n] for n in names],
                 {k: str(v) for k, v in result.fixed.items()})
    ax.set_xlabel(x)
    ax.set_title(f"{result.linkage}: regions over {', '.join(names)} "
                 f"({len(result.regions)} regions, black: critical curves)")
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.12), frameon=False)
    if path is not None:
        fig.savefig(path, dpi=110, bbox_inches="tight")
        plt.close(fig)
    return fig


def _rgba(colour):
    from matplotlib.colors import to_rgba
    return to_rgba(colour)


def _cell_span(result, j, lo, hi):
    import sympy as sp
    roots = []
    for f in result.critical:
        roots += [float(r) for r in sp.real_roots(sp.Poly(f, sp.Symbol(result.names[0])))
                  if lo < float(r) < hi]
    roots = sorted(set(roots))
    pts = [lo] + roots + [hi]
    k = j // 2
    return pts[k], pts[k + 1]
