"""Numeric evaluation of trig polynomials (floats appear only here and in solving/plotting)."""

from __future__ import annotations

import numpy as np

from .errors import TrigParseError

__all__ = ["evaluate"]


def evaluate(p, values):
    """Value of ``p`` at ``values`` (angles in radians), broadcasting numpy arrays.

    Every angle and variable that ``p`` depends on must be given; extra names
    of the ring are accepted and ignored, names outside the ring are an error.
    """
    ring = p.ring
    known = set(ring.angles) | set(ring.variables)
    unknown = set(values) - known
    if unknown:
        raise TrigParseError(f"unknown names {sorted(unknown)}; the ring has {sorted(known)}", unknown)
    missing = [n for n in p.free_names() if n not in values]
    if missing:
        raise TrigParseError(f"no value given for {missing}", missing)
    bases = []
    for a, d in zip(ring.angles, ring.denominators):
        if a in values:
            u = np.asarray(values[a], dtype=float) / d
            bases += [np.sin(u), np.cos(u)]
        else:
            bases += [None, None]
    for v in ring.variables:
        bases.append(np.asarray(values[v], dtype=float) if v in values else None)
    powers = {}

    def power(i, k):
        key = (i, k)
        if key not in powers:
            powers[key] = bases[i] ** int(k)
        return powers[key]

    total = 0.0
    for e, c in p._poly.to_dict().items():
        term = float(c.p) / float(c.q)
        for i, k in enumerate(e):
            if k:
                term = term * power(i, k)
        total = total + term
    shape = np.broadcast_shapes(*[np.shape(b) for b in bases if b is not None]) if any(
        b is not None for b in bases) else ()
    return np.broadcast_to(np.asarray(total, dtype=float), shape) if shape else np.float64(total)
