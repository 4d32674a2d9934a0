"""Numeric evaluation of trig polynomials (floats appear only here and in solving/plotting)."""

from __future__ import annotations

import numpy as np

from trigfactor.errors import TrigParseError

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
    # From the multiple-angle form, not the (c, s) polynomial: powers of sin and cos up
    # to the degree cancel to a few terms (sin(A)**2*sin(B)**2 with multiples up to 8
    # lost 1e-9 of relative accuracy that way); cos(m.u) is accurate to rounding.
    units = []
    for a, d in zip(ring.angles, ring.denominators):
        units.append(np.asarray(values[a], dtype=float) / d if a in values else None)
    variables = [np.asarray(values[v], dtype=float) if v in values else None
                 for v in ring.variables]
    total = 0.0
    for (m, kind), c in p.fourier().items():
        arg = 0.0
        for k, u in zip(m, units):
            if k:
                arg = arg + int(k) * u
        wave = (np.cos(arg) if kind == "cos" else np.sin(arg)) if any(m) else 1.0
        total = total + _coefficient(c, variables) * wave
    given = [b for b in units + variables if b is not None]
    shape = np.broadcast_shapes(*[np.shape(b) for b in given]) if given else ()
    return np.broadcast_to(np.asarray(total, dtype=float), shape) if shape else np.float64(total)


def _coefficient(c, variables):
    """A Fourier coefficient (a rational, or a flint polynomial in the variables) at the
    variables' values."""
    if not hasattr(c, "to_dict"):
        return float(c.p) / float(c.q) if hasattr(c, "q") else float(c)
    total = 0.0
    for e, q in c.to_dict().items():
        term = float(q.p) / float(q.q) if hasattr(q, "q") else float(q)
        for k, x in zip(e, variables):
            if k:
                term = term * x ** int(k)
        total = total + term
    return total
