"""Hard time limits for library calls: the call runs in a child process killed at its limit.

``timeout=`` is checked at points of the engine (docs/ideals.md, "Time limits and
progress"); between two checks one FLINT call keeps the GIL and cannot be stopped from
its own process.  So a public call given ``timeout=`` (decorated with :func:`hard_limit`)
runs *isolated*: in a child forked from this thread's *point server*, killed at the limit.

The point server is a fresh interpreter (:mod:`subprocess`: fork and exec at once, safe
from any thread; the caller's own flags such as ``-O`` passed on) that imports the
engine and then only ever has one thread, so forking it is safe (a fork of the caller,
whose other threads may hold locks, is never made).  For each call it forks a child that
unpickles the call, runs it with the time left, and streams back what it does: the
``progress=`` lines (given to the caller's ``progress`` in the calling thread; the child
waits for it to return, as in the process) and the steps it enters
(:func:`~trigfactor.errors.timeout_step`); then its result or its exception, pickled
(flint polynomials and balls exactly, :func:`trigfactor.pickling.dumps`).  Half a second
past the limit (:data:`KILL_AFTER`: the child's own checks, which name their steps,
have the first word) the server kills the child and the caller gets
:class:`~trigfactor.errors.TimeoutExceeded` naming the steps the child was in and its last
progress line.  Inside a child (or a point server, or :func:`in_process`, or a call made
by another decorated call) calls run in the process: limits never nest.

The server's side and the protocol are :mod:`trigfactor.isolation_server`.  It also runs the sweep
points of :mod:`mechanisms.families` (:meth:`PointServer.run`: the first call of a key in
the server itself, to keep its caches warm, later ones in forked children; JSON results).

Without ``os.fork`` (Windows) calls run in the process with the cooperative checks only.

Examples
--------
>>> import math
>>> server = PointServer()
>>> server.run(math.gcd, (12, 18), key="gcd")      # the first call of a key: in the server
(6, None)
>>> server.run(math.gcd, (12, 20), key="gcd")      # later ones: in a forked child
(4, None)
>>> server.call(math.gcd, (12, 20), {}, None)     # an isolated call: always a child
4
>>> server.close()
"""

from __future__ import annotations

import contextlib
import functools
import json
import os
import pickle
import subprocess
import sys
import threading
import time
import weakref
from collections.abc import Callable, Hashable, Iterator
from typing import Any

import trigfactor.isolation_server as _server
from trigfactor.errors import IsolationError, TimeoutExceeded, deadline_for
from trigfactor.isolation_server import (GRACE_SECONDS, KILL_AFTER, START_SECONDS, ServerDied,
                                         _read_frame, _read_tagged, _write_frame,
                                         _write_tagged)
from trigfactor.pickling import dumps

__all__ = ["PointServer", "ServerDied", "thread_server", "start", "hard_limit", "in_process",
           "isolating", "KILL_AFTER", "CAN_ISOLATE"]

#: Forking (of the point server) is possible here; elsewhere calls run in the process.
CAN_ISOLATE = hasattr(os, "fork") and sys.platform != "win32"


# ------------------------------------------------------------------- the caller's end

class PointServer:
    """The caller's end of one point server (started on first use, restarted if it dies).

    One server answers one call at a time: use one per thread (:func:`thread_server`).

    Parameters
    ----------
    warm : callable, optional
        Run once in each new server before its first call (importable by name).
    """

    def __init__(self, warm: Callable[[], object] | None = None) -> None:
        self._warm = warm
        self._proc = None
        self._pid = os.getpid()
        self._finalizer = None

    def _start(self, deadline=None):
        env = dict(os.environ)
        # one thread per call: the callers are the parallelism, not BLAS
        for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
            env.setdefault(name, "1")
        boot = (f"import sys; sys.path[:] = {sys.path!r}; "
                "from trigfactor.isolation_server import main; main()")
        # the caller's -O, -X and warning flags: the same interpreter behaviour
        flags = subprocess._args_from_interpreter_flags()
        proc = subprocess.Popen([sys.executable, *flags, "-c", boot], stdin=subprocess.PIPE,
                                stdout=subprocess.PIPE, env=env, close_fds=True)
        self._proc, self._pid = proc, os.getpid()
        self._finalizer = weakref.finalize(self, _stop, proc)
        limit = time.monotonic() + START_SECONDS
        try:
            _write_frame(proc.stdin.fileno(), self._warm)
            _read_frame(proc.stdout.fileno(), limit if deadline is None else min(limit, deadline))
        except (ServerDied, OSError, EOFError, pickle.UnpicklingError):
            self.close()
            raise ServerDied("the point server did not start") from None

    def _ready(self, deadline=None):
        if self._proc is not None and self._pid != os.getpid():
            # a forked copy of the caller (multiprocessing): the server is its parent's
            if self._finalizer is not None:
                self._finalizer.detach()
            self._proc = self._finalizer = None
        if self._proc is None or self._proc.poll() is not None:
            self._start(deadline)
        return self._proc

    def run(self, func: Callable[..., Any], args: tuple, timeout: float | None = None,
            key: Hashable = None) -> tuple[Any, str | None]:
        """``(func(*args), None)`` or ``(None, "timeout" | why the call failed)``.

        The first call of each ``key`` runs in the server itself (its caches stay warm for
        the calls after it), later ones in children forked from it; ``timeout`` seconds
        bound either.  ``func(*args)`` must be JSON-ready.
        """
        for attempt in (0, 1):
            try:
                proc = self._ready()
                _write_frame(proc.stdin.fileno(), ("point", func, args, timeout, key))
                deadline = None if timeout is None else (
                    time.monotonic() + float(timeout) + GRACE_SECONDS)
                return _read_frame(proc.stdout.fileno(), deadline)
            except (ServerDied, OSError, EOFError, pickle.UnpicklingError) as exc:
                self.close()
                if attempt:
                    return None, f"the point server died ({exc})"
        raise AssertionError("unreachable")  # pragma: no cover

    def call(self, func: Callable[..., Any], args: tuple, kwargs: dict[str, Any],
             deadline: float | None, *, progress: Callable[[str], object] | None = None,
             limit: float | None = None, name: str | None = None) -> Any:
        """``func(*args, **kwargs)`` in a child forked from the server, killed at ``deadline``.

        ``deadline`` is a :func:`time.monotonic` value (one clock for both processes) or
        None (moved on by the server's start-up, when this call starts it); the call gets
        ``timeout=`` the time left when the child starts, and
        ``progress=`` a callable streaming to ``progress`` when that is given.  Returns
        the result or raises the call's exception; :data:`KILL_AFTER` past ``deadline``
        (past the child's start if that is later) the child is killed and :class:`TimeoutExceeded` raised
        naming its steps and last progress line (``limit``: the seconds it records;
        ``name``: a first step).
        """
        try:
            # a first call waits for the start-up (about a second), which its limit does
            # not count: the call gets the time it would have in the process
            started = time.monotonic()
            proc = self._ready()
            if deadline is not None:
                deadline += time.monotonic() - started
            blob = dumps((func, args, kwargs, deadline, progress is not None))
            _write_frame(proc.stdin.fileno(), ("isolated", blob, deadline))
            wait = None if deadline is None else (
                max(deadline, time.monotonic()) + KILL_AFTER + GRACE_SECONDS)
            while True:
                tag, payload = _read_tagged(proc.stdout.fileno(), wait)
                if tag == b"P":
                    if progress is not None:
                        progress(payload.decode())
                    _write_tagged(proc.stdin.fileno(), b"A", b"")     # go on
                    continue
                break
        except BaseException:
            # a dead server, or the caller interrupted (KeyboardInterrupt, an exception
            # of its progress callable): the server and its child die with the pipe
            self.close()
            raise
        if tag == b"D":
            return pickle.loads(payload)
        if tag == b"R":
            exc = pickle.loads(payload)
            if isinstance(exc, TimeoutExceeded) and limit is not None:
                exc.limit = limit           # the caller's limit, not the part the child got
            raise exc
        if tag == b"K":
            steps, last = json.loads(payload)
            if name and steps[:1] != [name]:
                steps.insert(0, name)
            elif not steps:             # killed before its first step: the call's name
                steps = [getattr(func, "__name__", str(func))]
            raise _killed(steps, last, limit)
        raise IsolationError(f"the isolated process of {getattr(func, '__name__', func)} "
                             f"died ({payload.decode()}) without an answer", func)

    def close(self) -> None:
        """Stop the server (idempotent)."""
        if self._finalizer is not None:
            self._finalizer()
        self._proc = self._finalizer = None


def _killed(steps, last, limit):
    exc = TimeoutExceeded("stopped inside one uninterruptible computation (its isolated "
                          "process was killed)")
    # a recursive step (or one entry point calling its namesake) is named once, as in
    # the process (timeout_step)
    named = [s for k, s in enumerate(steps) if not k or steps[k - 1] != s]
    exc.steps = named + ([last] if last and last not in named else [])
    exc.limit = limit
    return exc


def _stop(proc):
    try:
        proc.stdin.close()
    except OSError:
        pass
    try:
        proc.wait(timeout=2)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
    proc.stdout.close()


_local = threading.local()


def _call_by_name(module, name):
    import importlib
    return getattr(importlib.import_module(module), name)()


#: The warm-up of the servers of isolated calls (:mod:`trigfactor._warm`, named, not
#: imported: the engine's layers import this module).
WARM = functools.partial(_call_by_name, "trigfactor._warm", "run")


def start() -> None:
    """Start this thread's point server now (it starts on the first isolated call
    otherwise, which then waits for it: about a second)."""
    thread_server(WARM)._ready()


def thread_server(warm: Callable[[], object] | None = None) -> PointServer:
    """This thread's :class:`PointServer` (one per thread: a server runs one call at a time).

    ``warm`` is used when the thread's server is first made.
    """
    server = getattr(_local, "server", None)
    if server is None:
        server = _local.server = PointServer(warm)
    return server


# --------------------------------------------------------------- the public entry points

def isolating() -> bool:
    """True when a call given ``timeout=`` here would run isolated (see the module doc).

    >>> isolating() == CAN_ISOLATE
    True
    >>> with in_process():
    ...     isolating()
    False
    """
    return CAN_ISOLATE and not _server.IN_SERVER and not getattr(_local, "depth", 0)


@contextlib.contextmanager
def in_process() -> Iterator[None]:
    """Within it, calls of this thread given ``timeout=`` run in the process, with the
    cooperative checks only (the command lines, which have their own hard limit, use it)."""
    _local.depth = getattr(_local, "depth", 0) + 1
    try:
        yield
    finally:
        _local.depth -= 1


def hard_limit(quick: Callable[..., bool] | None = None,
               name: str | None = None) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Decorator of a public entry point taking ``timeout=`` (and maybe ``progress=``):
    given a timeout, the call runs isolated when :func:`isolating` (see the module doc).

    ``quick(*args, **kwargs)`` true: the call is known to be cheap (a cached answer) and
    runs in the process.  ``name``: the outermost step a kill names (the entry points
    decorated with :func:`~trigfactor.errors.timeout_step` name their own).  Calls made while a decorated call runs in the process are in
    the process too.
    """
    def wrap(fn):
        @functools.wraps(fn)
        def run(*args, **kwargs):
            timeout = kwargs.get("timeout")
            if timeout is not None and isolating() and not (quick and quick(*args, **kwargs)):
                deadline = deadline_for(timeout)           # checks the value, here
                progress = kwargs.get("progress")
                kwargs = dict(kwargs, progress=None) if progress is not None else kwargs
                return thread_server(WARM).call(run, args, kwargs, deadline, progress=progress,
                                            limit=timeout, name=name)
            with in_process():
                return fn(*args, **kwargs)
        return run
    return wrap
