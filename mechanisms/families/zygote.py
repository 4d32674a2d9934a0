"""The point server of the sweeps: :mod:`trigfactor.isolation`, used from here.

A sweep point must be killable at its timeout, so its analysis runs in a child process.
Forking the *worker* for that is unsafe: a Dask worker, or a thread of a
``concurrent.futures`` pool, shares its process with other threads, and a child forked
while another thread holds a lock (an import lock, a library's or the allocator's) can
block on it forever -- the sweep then hangs on a point that never answers.  So each worker
thread starts, once, a *point server* (:class:`~trigfactor.isolation.PointServer`): a fresh
interpreter that imports the engine, runs one small analysis to warm its caches, and then
only ever has one thread.  The server analyses the first point of each linkage itself (so
its caches are warm for that linkage); every later point is a child forked from it: it
starts warm, its state dies with it (a point's result does not depend on the points before
it), and the server kills it at its timeout.  The same server runs the library's isolated
calls (``timeout=`` of the engine's entry points, :func:`trigfactor.isolation.hard_limit`);
an analysis inside a point runs in the process (limits never nest).

The server knows nothing of linkages: it runs the functions it is sent (pickled by
reference), a warm-up once at its start and then one call per point, whose result must be
JSON-ready (examples: :mod:`trigfactor.isolation`).

>>> PointServer is __import__("trigfactor.isolation").isolation.PointServer
True
"""

from __future__ import annotations

from trigfactor import PointServer, thread_server

__all__ = ["PointServer", "thread_server"]
