"""Families of linkages: parameter sweeps (:func:`sweep`) and the exact classification of
the mode structure over the parameters (:func:`classify`).

Modules
-------
grid      exact rational grids (``lo:hi:n``, lists, random samples)
store     the output directory: manifest, ``results.jsonl``, resume keys, finalisation
worker    one point: an exact analysis in a child process that can be killed (timeouts)
runner    :func:`sweep` on any executor (Dask ``Client``, ``concurrent.futures``)
labels    signatures and records in words
maps      region maps, strip charts, ``summary.json``
classify  critical polynomials, cells, regions (:func:`classify`)
"""

from .grid import MAX_POINTS, Grid, parse_axis, parse_box

__all__ = ["Grid", "MAX_POINTS", "parse_axis", "parse_box", "sweep", "SweepResult",
           "classify"]


def __getattr__(name):
    """Lazy access to the parts that need the optional ``[sweep]`` extra or the engine."""
    if name in ("sweep", "SweepResult"):
        from . import runner
        return getattr(runner, name)
    if name == "classify":
        from .classify import classify
        return classify
    raise AttributeError(f"module 'mechanisms.families' has no attribute {name!r}")
