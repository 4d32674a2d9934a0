"""Parameter grids of a sweep: exact rational values, products of axes or random samples.

An axis is given as ``name=lo:hi:n`` (``n`` equally spaced rationals from ``lo`` to ``hi``
inclusive), or as a list ``name=30,35,81/2``.  A grid is the product of its axes, or
``sample`` random rational points in the box of the axes' ranges (with a seed).  Points
are numbered in grid order (the last axis varies fastest): that index orders the results
file after finalisation.

Examples
--------
>>> parse_axis("a1=30:40:3")
('a1', (30, 35, 40))
>>> parse_axis("L1 = 30,35,81/2")
('L1', (30, 35, 81/2))
>>> g = Grid.build({"a1": "30:40:3", "L1": "1,2"}, {"a2": 75}, {"a1": 45, "a2": 70, "L1": 25})
>>> len(g), g.point(1)
(6, {'a1': 30, 'a2': 75, 'L1': 2})
>>> parse_axis("a1=40:30:3")
Traceback (most recent call last):
...
mechanisms.errors.ParameterError: --vary a1=40:30:3: the range is empty or inverted (lo must be below hi)
"""

from __future__ import annotations

import hashlib
import itertools
import json
import random
from dataclasses import dataclass

import sympy as sp

from ..errors import LinkageError, ParameterError
from ..model import exact_number
from ..settings import parse_settings

__all__ = ["MAX_POINTS", "parse_axis", "parse_box", "parse_settings", "Grid"]

#: Grids above this many points need an explicit confirmation (``--yes`` / ``confirm=True``):
#: at ~0.3 s per 8-link analysis and per worker, 20000 points are about an hour on 2 cores.
MAX_POINTS = 20000


def _number(text, where):
    """An exact rational by the project's number reader (never sympy's ``Rational(str)``, which
    reads ``1e999999999`` digit by digit), a :class:`ParameterError` naming ``where``."""
    try:
        return exact_number(text.strip() if isinstance(text, str) else text, where)
    except LinkageError as exc:
        raise ParameterError(str(exc), piece=text) from None


def parse_range(name, spec, where):
    """``"lo:hi:n"`` or ``"v1,v2,..."`` -> tuple of sympy Rationals.

    Raises
    ------
    ParameterError
        For a malformed spec, ``n < 1``, ``lo >= hi`` with ``n > 1``, or an empty list.
    """
    spec = spec.strip()
    if ":" in spec:
        parts = spec.split(":")
        if len(parts) != 3:
            raise ParameterError(f"{where}: expected lo:hi:n, not {spec!r}", piece=spec)
        lo, hi = _number(parts[0], where), _number(parts[1], where)
        try:
            n = int(parts[2])
        except ValueError:
            raise ParameterError(f"{where}: the number of points must be an integer, not "
                                 f"{parts[2]!r}", piece=parts[2]) from None
        if n < 1:
            raise ParameterError(f"{where}: the range is empty (n = {n})", piece=spec)
        if hi < lo or (hi == lo and n > 1):
            raise ParameterError(f"{where}: the range is empty or inverted (lo must be below "
                                 "hi)", piece=spec)
        if n == 1:
            return (lo,)
        return tuple(lo + (hi - lo) * sp.Rational(k, n - 1) for k in range(n))
    items = [s for s in spec.split(",")]
    if not spec or any(not s.strip() for s in items):
        raise ParameterError(f"{where}: empty value in the list {spec!r}", piece=spec)
    values = tuple(_number(s, where) for s in items)
    if len(set(values)) != len(values):
        raise ParameterError(f"{where}: a value is listed twice in {spec!r}", piece=spec)
    return values


def parse_axis(item):
    """``"name=spec"`` -> ``(name, values)`` (see :func:`parse_range`)."""
    name, sep, spec = item.partition("=")
    name = name.strip()
    if not sep or not name or not spec.strip():
        raise ParameterError(f"--vary expects name=lo:hi:n or name=v1,v2,..., not {item!r}",
                             piece=item)
    return name, parse_range(name, spec, f"--vary {item.strip().replace(' ', '')}")


def parse_box(text):
    """``"a1=20:70,L1=1:50"`` -> ``{"a1": (20, 70), "L1": (1, 50)}``.

    Examples
    --------
    >>> parse_box("a1=20:70,L1=1:50")
    {'a1': (20, 70), 'L1': (1, 50)}
    """
    out = {}
    for part in (text or "").split(","):
        if not part.strip():
            continue
        name, sep, rng = part.partition("=")
        name = name.strip()
        bounds = rng.split(":")
        if not sep or not name or len(bounds) != 2:
            raise ParameterError(f"--box expects name=lo:hi[,name=lo:hi], not {part!r}",
                                 piece=part)
        lo, hi = (_number(b, f"--box {part.strip()}") for b in bounds)
        if not lo < hi:
            raise ParameterError(f"--box {part.strip()}: the range is empty or inverted",
                                 piece=part)
        if name in out:
            raise ParameterError(f"--box gives {name!r} twice", piece=name)
        out[name] = (lo, hi)
    return out


def _random_rational(rng, lo, hi, den=1000):
    """A rational in [lo, hi] with denominator ``den`` (before reduction)."""
    return lo + (hi - lo) * sp.Rational(rng.randint(0, den), den)


@dataclass(frozen=True)
class Grid:
    """The points of a sweep.

    Attributes
    ----------
    varied : tuple of (str, tuple of Rational)
        The axes, in the order given.
    fixed : tuple of (str, Rational)
        Every other parameter (defaults and ``--set`` values).
    order : tuple of str
        All parameter names, in the plug-in's order.
    sample, seed : int or None
        ``sample`` random points in the box of the axes instead of their product.
    """

    varied: tuple
    fixed: tuple
    order: tuple
    sample: int | None = None
    seed: int | None = None

    @classmethod
    def build(cls, varied, fixed, defaults, *, sample=None, seed=0, confirm=False):
        """A grid from ``{name: spec or values}``, ``--set`` values and the defaults.

        ``defaults`` is the plug-in's ``{name: default}`` (or only the names, in order):
        the parameters that are neither varied nor set keep their default.

        Raises
        ------
        ParameterError
            For an unknown parameter, one both fixed and varied, no varied parameter, a
            bad range, or more than :data:`MAX_POINTS` points without ``confirm``.
        """
        order = tuple(defaults)
        base = dict(defaults) if hasattr(defaults, "items") else {}
        axes = []
        for name, spec in dict(varied).items():
            if name not in order:
                raise ParameterError(f"unknown parameter {name!r} (parameters: "
                                     f"{', '.join(order)})", piece=name)
            if name in dict(fixed):
                raise ParameterError(f"parameter {name!r} is both fixed (--set) and varied "
                                     "(--vary)", piece=name)
            values = (parse_range(name, spec, f"--vary {name}={spec}") if isinstance(spec, str)
                      else tuple(_number(str(v), f"--vary {name}") for v in spec))
            axes.append((name, values))
        if not axes:
            raise ParameterError("a sweep needs at least one --vary parameter", piece=None)
        for name in fixed:
            if name not in order:
                raise ParameterError(f"unknown parameter {name!r} (parameters: "
                                     f"{', '.join(order)})", piece=name)
        base.update(fixed)
        fixed_t = tuple((n, _number(str(base[n]), f"--set {n}")) for n in order
                        if n in base and n not in dict(axes))
        if sample is not None:
            if int(sample) < 1:
                raise ParameterError(f"--sample must be a positive number of points, not "
                                     f"{sample}", piece=sample)
            if any(len(v) < 2 for _, v in axes):
                raise ParameterError("--sample needs a range lo:hi:n (or a list) for every "
                                     "varied parameter: the box is their [min, max]",
                                     piece=sample)
        grid = cls(tuple(axes), fixed_t, order, None if sample is None else int(sample),
                   None if sample is None else int(seed or 0))
        if len(grid) > MAX_POINTS and not confirm:
            raise ParameterError(f"the grid has {len(grid)} points, over the limit of "
                                 f"{MAX_POINTS}: pass --yes to run it anyway", piece=len(grid))
        return grid

    def __len__(self):
        if self.sample is not None:
            return self.sample
        n = 1
        for _, values in self.varied:
            n *= len(values)
        return n

    @property
    def names(self):
        """Names of the varied parameters."""
        return tuple(n for n, _ in self.varied)

    def box(self):
        """``{name: (min, max)}`` of the varied parameters."""
        return {n: (min(v), max(v)) for n, v in self.varied}

    def _varied_points(self):
        if self.sample is None:
            yield from itertools.product(*[v for _, v in self.varied])
            return
        rng = random.Random(self.seed)
        box = self.box()
        for _ in range(self.sample):
            yield tuple(_random_rational(rng, *box[n]) for n in self.names)

    def points(self):
        """``[(index, {name: Rational})]`` with every parameter, in the plug-in's order."""
        fixed = dict(self.fixed)
        out = []
        for k, values in enumerate(self._varied_points()):
            allv = dict(fixed)
            allv.update(zip(self.names, values))
            out.append((k, {n: allv[n] for n in self.order if n in allv}))
        return out

    def point(self, index):
        """The parameters of point ``index``."""
        return self.points()[index][1]

    def describe(self):
        """JSON-ready description (stored in the output directory's manifest)."""
        return {"varied": {n: [str(x) for x in v] for n, v in self.varied},
                "fixed": {n: str(v) for n, v in self.fixed},
                "sample": self.sample, "seed": self.seed}

    def digest(self):
        """Hash of :meth:`describe` (two grids with the same digest have the same points)."""
        text = json.dumps(self.describe(), sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:16]
