"""``mechanisms classify``: regions of equal mode structure over one or two parameters.

1. the loop equations with the varied parameters as variables
   (:mod:`~mechanisms.families.parametric`);
2. the critical polynomials (:mod:`~mechanisms.families.critical`);
3. the cells of the box (:mod:`~mechanisms.families.cells`), one exact analysis at each
   rational sample (as sweep points: children of point servers, one per pool thread);
4. regions: adjacent cells with the same signature merged (same column, consecutive in
   the stack; or neighbouring columns with the same sign vector of the critical
   polynomials); cells on critical curves and points stay their own rows;
5. the self-check: a sweep grid of the box, each grid point off the critical curves
   located (no analysis) and compared with its own analysis; a disagreement is an error.

What is proven and what is not is spelled out in ``docs/families.md``.
"""

from __future__ import annotations

import json
import os
import sys
from concurrent.futures import ThreadPoolExecutor

import sympy as sp

from ..errors import AnalysisError, ParameterError
from .cells import cells_1d, cells_2d, locate_cell
from .critical import critical_polynomials
from .grid import _number, parse_box
from .parametric import parametric_equations
from .labels import record_label
from .runner import source_for
from .store import ResultStore
from .worker import package_version, point_key, run_point

__all__ = ["classify", "Classification", "Region", "classify_command"]


class Region:
    """A union of adjacent cells with one signature."""

    def __init__(self, index, cells, critical_names):
        self.index = index
        self.cells = cells
        first = next((c for c in cells if c.record is not None), cells[0])
        self.record = first.record
        self.dim = max(c.dim for c in cells)
        self.sample = first.sample
        self.label = record_label(first.record) if first.record else "not analysed"
        signs = {}
        for c in cells:
            for k, s in enumerate(c.signs):
                signs.setdefault(k, set()).add(s)
        self.conditions = [f"{critical_names[k]} {'>' if s == 1 else '<' if s == -1 else '='} 0"
                           for k, ss in sorted(signs.items()) for s in ss if len(ss) == 1]

    def to_dict(self):
        """JSON-ready (the contract's keys)."""
        rec = self.record or {}
        return {"index": self.index, "dimension": self.dim, "label": self.label,
                "signature": rec.get("signature"), "modes": rec.get("modes"),
                "status": rec.get("status", "not analysed"),
                "sample": {k: (None if v is None else str(v)) for k, v in self.sample.items()},
                "conditions": self.conditions, "cells": len(self.cells)}


class Classification:
    """Critical polynomials, cells and regions of a classification; :meth:`locate`."""

    def __init__(self, linkage, names, fixed, box, critical, reasons, cells, xs, regions):
        self.linkage, self.names, self.fixed, self.box = linkage, names, fixed, box
        self.critical, self.reasons, self.cells, self.xs = critical, reasons, cells, xs
        self.regions = regions
        self._where = {c.position: r for r in regions for c in r.cells}

    def locate(self, point):
        """``(region, signature record)`` of a rational point, without an analysis.

        Raises
        ------
        ParameterError
            For a point outside the open box or missing a varied parameter.
        """
        p = {}
        for n in self.names:
            if n not in point:
                raise ParameterError(f"--locate needs {', '.join(self.names)}", piece=point)
            v = _number(point[n], f"--locate {n}")
            lo, hi = self.box[n]
            if not lo < v < hi:
                raise ParameterError(f"--locate {n}={v} is outside the box ({lo}, {hi})",
                                     piece=v)
            p[n] = v
        pos = locate_cell(p, self.names, self.critical, self.xs, self.box)
        if pos not in self._where:
            raise AnalysisError(f"--locate: no cell at {pos} (a decomposition error)", piece=pos)
        return self._where[pos]

    def to_dict(self):
        """The ``--json`` document."""
        return {"linkage": self.linkage, "varied": list(self.names),
                "fixed": {k: str(v) for k, v in self.fixed.items()},
                "box": {n: [str(a), str(b)] for n, (a, b) in self.box.items()},
                "critical": [str(f) for f in self.critical],
                "critical_reasons": {str(f): r for f, r in zip(self.critical, self.reasons)},
                "critical_outside_box": [str(f) for f in getattr(self, "outside", ())],
                "cells": len(self.cells),
                "regions": [r.to_dict() for r in self.regions]}

    def table(self):
        """The regions as text, one row each."""
        lines = [f"{self.linkage}: {len(self.regions)} regions from {len(self.cells)} cells; "
                 f"critical polynomials: " + ", ".join(str(f) for f in self.critical)]
        for r in self.regions:
            sample = ", ".join(f"{k} = {v}" for k, v in r.sample.items())
            lines.append(f"  {r.index:3d}  dim {r.dim}  {r.label}  |  sample {sample}  |  "
                         f"{' and '.join(r.conditions) or '(no sign condition)'}  |  "
                         f"{len(r.cells)} cell(s)")
        return "\n".join(lines)


def _default_box(plugin, names, fixed):
    vals = [abs(v) for v in list(plugin.defaults().values()) + list(fixed.values())]
    hi = 2 * max(vals + [sp.Integer(1)])
    return {n: (sp.Integer(0), hi) for n in names}


def _signs(critical, names, sample):
    if any(v is None for v in sample.values()):
        return ()
    sub = {sp.Symbol(n): sample[n] for n in names}
    return tuple(int(sp.sign(f.xreplace(sub))) for f in critical)


def _analyse(source, samples, workers, timeout, progress, store):
    """Records of the samples (stored by key), on a process pool."""
    from .runner import _run
    version = package_version()
    definition = source.definition()
    keys, todo = {}, []
    stored = store.latest()
    for k, p in enumerate(samples):
        keys[k] = point_key(definition, p, version)
        if stored.get(keys[k], {}).get("status") != "ok":
            todo.append((k, p))
    if todo:
        # threads suffice: each thread's points run in its own point server's children
        # (never a fork of this possibly multi-threaded process)
        with ThreadPoolExecutor(max_workers=workers or os.cpu_count() or 1) as ex:
            _run(ex, source, todo, keys, timeout, version, store, progress, None)
    latest = store.latest()
    return [latest.get(keys[k]) for k in range(len(samples))]


def classify(linkage, vary, fixed=None, *, box=None, workers=None, timeout=None, out=None,
             progress=True, registry=None, say=None):
    """Classify the mode structure of a linkage over one or two parameters.

    Returns
    -------
    Classification
    """
    say = say or (lambda msg: None)
    source = source_for(linkage, registry)
    plugin = source.load()
    defaults = plugin.defaults()
    names = list(vary)
    fixed = dict(fixed or {})
    if not 1 <= len(names) <= 2:
        raise ParameterError(f"classify varies one or two parameters, not {len(names)}",
                             piece=names)
    for n in names + list(fixed):
        if n not in defaults:
            raise ParameterError(f"unknown parameter {n!r} (parameters: "
                                 f"{', '.join(defaults)})", piece=n)
    for n in names:
        if n in fixed:
            raise ParameterError(f"parameter {n!r} is both fixed (--set) and varied (--vary)",
                                 piece=n)
    if len(set(names)) != len(names):
        raise ParameterError("--vary names a parameter twice", piece=names)
    box = dict(box or {})
    for n in box:
        if n not in names:
            raise ParameterError(f"--box names {n!r}, which is not varied", piece=n)
    fixed = {k: _number(v, f"--set {k}") for k, v in fixed.items()}
    full = _default_box(plugin, names, fixed)
    full.update({n: (_number(a, f"--box {n}"), _number(b, f"--box {n}"))
                 for n, (a, b) in box.items()})
    fixed_all = {k: v for k, v in defaults.items() if k not in names}
    fixed_all.update(fixed)
    say("recovering the loop equations with " + ", ".join(names) + " as variables")
    eqs, dens = parametric_equations(plugin, names, fixed_all, full)
    system = plugin.build(**fixed_all, **{n: (a + b) / 2 for n, (a, b) in full.items()})
    # sympy objects the plug-in built (strict: a string would be refused, never evaluated)
    ineqs = [sp.sympify(g, strict=True) for g in system.inequalities]
    say("critical polynomials by elimination")
    crit = critical_polynomials(eqs, list(system.angles), list(system.variables), ineqs,
                                names, dens, timeout=timeout, progress=say)
    critical = [f for f, _ in crit]
    reasons = [r for _, r in crit]
    if len(names) == 1:
        cells, xs = cells_1d(critical, names[0], full[names[0]]), []
    else:
        cells, xs = cells_2d(critical, names, full)
    say(f"{len(critical)} critical polynomials, {len(cells)} cells; analysing the samples")
    manifest = {"linkage": source.name, "definition": source.definition(),
                "grid": "classify " + json.dumps({"vary": names, "fixed": {
                    k: str(v) for k, v in fixed_all.items()}, "box": {
                    n: [str(a), str(b)] for n, (a, b) in full.items()}}, sort_keys=True)}
    store = ResultStore(out, manifest)
    todo = [c for c in cells if all(v is not None for v in c.sample.values())]
    samples = [{**{k: v for k, v in fixed_all.items()}, **c.sample} for c in todo]
    samples = [{n: str(p[n]) for n in defaults} for p in samples]
    records = _analyse(source, samples, workers, timeout, progress, store)
    for c, rec in zip(todo, records):
        c.record = rec
    for c in cells:
        c.signs = _signs(critical, names, c.sample)
    # a critical polynomial of one sign at every sample has no zero in the open box (every
    # curve through the box cuts a column's stack, where a section sample lies on it or
    # the sectors on its two sides differ in sign); unless a section has no rational sample
    unsampled = any(not c.signs for c in cells)
    inside = [k for k in range(len(critical))
              if unsampled or len({c.signs[k] for c in cells if c.signs}) > 1]
    outside = [critical[k] for k in range(len(critical)) if k not in inside]
    for c in cells:
        c.signs = tuple(c.signs[k] for k in inside) if c.signs else ()
    critical = [critical[k] for k in inside]
    reasons = [reasons[k] for k in inside]
    regions = _regions(cells, critical, names)
    if out:
        store.finalize()
    result = Classification(source.name, names, fixed_all, full, critical, reasons, cells, xs,
                            regions)
    result.outside = outside
    result.defaults = defaults
    return result


def _regions(cells, critical, names):
    parent = {c.position: c.position for c in cells}
    by = {c.position: c for c in cells}

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    def label(c):
        return record_label(c.record) if c.record else None

    def union(a, b):
        parent[find(a)] = find(b)

    # same column: consecutive stack cells with the same signature (the curve between them
    # does not change the structure there: they form one region with it)
    for (k, j), c in by.items():
        nxt = by.get((k, j + 1))
        if nxt is not None and label(c) is not None and label(c) == label(nxt):
            union(c.position, nxt.position)
    # neighbouring columns: same sign vector (the same side of every critical curve) and the
    # same signature, and the same kind of cell (both sectors, or sections of one curve)
    cols = sorted({k for k, _ in by})
    for k in cols:
        left = [c for c in cells if c.position[0] == k]
        right = [c for c in cells if c.position[0] == k + 1]
        for a in left:
            for b in right:
                if (label(a) is not None and label(a) == label(b) and a.signs and
                        a.signs == b.signs):
                    union(a.position, b.position)
    groups = {}
    for c in cells:
        groups.setdefault(find(c.position), []).append(c)
    names_c = [str(f) for f in critical]
    ordered = sorted(groups.values(), key=lambda g: (-max(c.dim for c in g),
                                                     min(c.position for c in g)))
    return [Region(i + 1, g, names_c) for i, g in enumerate(ordered)]


def self_check(result, source, n, workers, timeout, progress, say):
    """Sweep an ``n x n`` (or ``n``) grid inside the box; compare with :meth:`locate`.

    Returns
    -------
    (int, int)
        Points checked, points skipped (on a critical curve).

    Raises
    ------
    AnalysisError
        At the first disagreement, naming the point, the region and both signatures.
    """
    import itertools
    axes = []
    for name in result.names:
        lo, hi = result.box[name]
        axes.append([lo + (hi - lo) * sp.Rational(k, n + 1) for k in range(1, n + 1)])
    points, skipped = [], 0
    for values in itertools.product(*axes):
        p = dict(zip(result.names, values))
        if any(s == 0 for s in _signs(result.critical, result.names, p)):
            skipped += 1
            continue
        points.append(p)
    samples = [{k: str(v) for k, v in {**result.fixed, **p}.items()} for p in points]
    store = ResultStore(None, {})
    records = _analyse(source, samples, workers, timeout, progress, store)
    for p, rec in zip(points, records):
        region = result.locate(p)
        if rec is None or rec["status"] != "ok" and not rec.get("invalid"):
            raise AnalysisError(f"self-check: the analysis at {p} failed: "
                                f"{rec and rec.get('message')}", piece=p)
        if record_label(rec) != region.label:
            raise AnalysisError(
                "self-check FAILED at " + ", ".join(f"{k} = {v}" for k, v in p.items()) +
                f": region {region.index} says '{region.label}', the analysis says "
                f"'{record_label(rec)}'", piece=p)
    return len(points), skipped


def classify_command(args, registry):
    """``mechanisms classify`` (see :mod:`mechanisms.families.commands`)."""
    from .grid import parse_settings
    from .maps import classification_figure
    if (args.name is None) == (args.file is None):
        raise ParameterError("classify needs a linkage NAME or --file PATH (one of them, not "
                             "both)", piece=(args.name, args.file))
    if args.check < 0:
        raise ParameterError(f"--check must be >= 0, not {args.check}", piece=args.check)
    say = (lambda m: None) if args.json and args.no_progress else \
        (lambda m: print(f"mechanisms: {m}", file=sys.stderr, flush=True))
    settings = parse_settings(args.set)
    box = {n: v for n, v in parse_box(args.box).items()}
    locate = parse_box_point(args.locate) if args.locate else None
    linkage = args.file or args.name
    result = classify(linkage, args.vary, settings, box=box, workers=args.workers,
                      timeout=args.timeout, out=args.out, progress=not args.no_progress,
                      registry=registry, say=say)
    doc = result.to_dict()
    if locate is not None:
        r = result.locate(locate)
        doc["located"] = {"point": {k: str(v) for k, v in locate.items()}, "region": r.index,
                          "signature": (r.record or {}).get("signature"),
                          "modes": (r.record or {}).get("modes"), "label": r.label}
    if args.check:
        source = source_for(linkage, registry)
        checked, skipped = self_check(result, source, args.check, args.workers, args.timeout,
                                      not args.no_progress, say)
        doc["self_check"] = {"checked": checked, "on_critical_curves": skipped}
        say(f"self-check: {checked} grid points agree with the classification "
            f"({skipped} on critical curves skipped)")
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, "classification.json"), "w") as fh:
            fh.write(json.dumps(doc, indent=2) + "\n")
        with open(os.path.join(args.out, "regions.txt"), "w") as fh:
            fh.write(result.table() + "\n")
        classification_figure(result, os.path.join(args.out, "map.png"))
        say(f"wrote {args.out}/classification.json, regions.txt, map.png")
    if args.json:
        print(json.dumps(doc, indent=2))
    else:
        print(result.table())
        if locate is not None:
            loc = doc["located"]
            print(f"located: region {loc['region']}: {loc['label']}")
        if args.check:
            print(f"self-check: {doc['self_check']['checked']} points checked, all agree")
    return 0


def parse_box_point(text):
    """``"a1=47,L1=13"`` -> ``{"a1": 47, "L1": 13}`` (exact)."""
    from .grid import _number
    out = {}
    for part in text.split(","):
        name, sep, val = part.partition("=")
        if not sep or not name.strip():
            raise ParameterError(f"--locate expects name=value[,name=value], not {part!r}",
                                 piece=part)
        out[name.strip()] = _number(val, f"--locate {part.strip()}")
    return out
