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
``progress=`` lines (given to the caller's ``progress`` in the calling thread) and the
steps it enters (:func:`~trigfactor.errors.timeout_step`); then its result or its
exception, pickled (flint polynomials and balls exactly, :func:`dumps`).  Half a second
past the limit (:data:`KILL_AFTER`: the child's own checks, which name their steps,
have the first word) the server kills the child and the caller gets
:class:`~trigfactor.errors.TimeoutExceeded` naming the steps the child was in and its last
progress line.  Inside a child (or a point server, or :func:`in_process`, or a call made
by another decorated call) calls run in the process: limits never nest.

The server speaks length-prefixed pickles on its stdin and stdout (stray output goes to
stderr) and exits when its caller closes the pipe or dies.  It also runs the sweep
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
import select
import signal
import struct
import subprocess
import sys
import threading
import time
import traceback
import weakref
from collections.abc import Callable, Hashable, Iterator
from typing import Any

from trigfactor.pickling import dumps
from trigfactor.errors import (IsolationError, TimeoutExceeded, TrigFactorError,
                               deadline_for, report_steps_to)

__all__ = ["PointServer", "ServerDied", "thread_server", "start", "hard_limit", "in_process",
           "isolating", "main", "KILL_AFTER", "CAN_ISOLATE"]

#: Seconds a new server may take to import and warm up before it is called dead.
START_SECONDS = 120.0
#: Seconds past a call's timeout the caller waits for the server's reply (the server
#: kills the child at the timeout itself; this only catches a server that stopped).
GRACE_SECONDS = 30.0
#: Seconds past the limit at which the server kills an isolated call's child.
KILL_AFTER = 0.5
#: Forking (of the point server) is possible here; elsewhere calls run in the process.
CAN_ISOLATE = hasattr(os, "fork") and sys.platform != "win32"

_HEADER = struct.Struct(">Q")
_TAG = struct.Struct(">cQ")


class ServerDied(RuntimeError):
    """The point server stopped answering (it is killed and restarted on the next call)."""


def _write_all(fd, data):
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


def _write_frame(fd, obj):
    data = dumps(obj)
    _write_all(fd, _HEADER.pack(len(data)) + data)


def _read_exact(fd, n, deadline):
    chunks, need = [], n
    while need:
        if deadline is not None:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([fd], [], [], left)[0]:
                raise ServerDied("no answer in time")
        chunk = os.read(fd, min(need, 1 << 20))
        if not chunk:
            raise ServerDied("the server closed its pipe")
        chunks.append(chunk)
        need -= len(chunk)
    return b"".join(chunks)


def _read_raw(fd, deadline=None):
    (size,) = _HEADER.unpack(_read_exact(fd, _HEADER.size, deadline))
    return _read_exact(fd, size, deadline)


def _read_frame(fd, deadline=None):
    return pickle.loads(_read_raw(fd, deadline))


def _write_tagged(fd, tag, payload):
    _write_all(fd, _TAG.pack(tag, len(payload)) + payload)


def _read_tagged(fd, deadline=None):
    tag, size = _TAG.unpack(_read_exact(fd, _TAG.size, deadline))
    return tag, _read_exact(fd, size, deadline)


def _die_with_parent():
    """Linux: this process is killed when the process (thread) that started it dies."""
    try:
        import ctypes
        ctypes.CDLL(None).prctl(1, signal.SIGKILL)          # PR_SET_PDEATHSIG
    except Exception:  # pragma: no cover - not Linux
        pass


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
                "from trigfactor.isolation import main; main()")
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
        None; the call gets ``timeout=`` the time left when the child starts, and
        ``progress=`` a callable streaming to ``progress`` when that is given.  Returns
        the result or raises the call's exception; :data:`KILL_AFTER` past ``deadline``
        (past the child's start if that is later) the child is killed and :class:`TimeoutExceeded` raised
        naming its steps and last progress line (``limit``: the seconds it records;
        ``name``: a first step).
        """
        blob = dumps((func, args, kwargs, deadline, progress is not None))
        try:
            # a first call waits for the start-up (about a second) even past its limit:
            # the child then stops at its own first check, which names its step
            proc = self._ready()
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

#: True in a point server and its children: calls there run in the process (no nesting).
_IN_SERVER = False


def isolating() -> bool:
    """True when a call given ``timeout=`` here would run isolated (see the module doc).

    >>> isolating() == CAN_ISOLATE
    True
    >>> with in_process():
    ...     isolating()
    False
    """
    return CAN_ISOLATE and not _IN_SERVER and not getattr(_local, "depth", 0)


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


# ---------------------------------------------------------------------- the server side

def _fork(keep_closed):
    """Fork this single-threaded server; in the child close the protocol's pipes."""
    global _IN_SERVER
    rfd, wfd = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(rfd)
        for fd in keep_closed:
            os.close(fd)
        _die_with_parent()
        _IN_SERVER = True
        return 0, wfd
    os.close(wfd)
    return pid, rfd


def _status(status):
    return (f"signal {os.WTERMSIG(status)}" if os.WIFSIGNALED(status)
            else f"exit status {os.WEXITSTATUS(status)}")


def _call_in_child(func, args, timeout, keep_closed):
    """A sweep point: fork, call in the child, wait at most ``timeout``; JSON answer."""
    pid, fd = _fork(keep_closed)
    if pid == 0:                                    # the child: analyse, answer, leave
        code = 0
        try:
            data = json.dumps(func(*args)).encode()
            with os.fdopen(fd, "wb") as fh:
                fh.write(data)
        except BaseException:
            code = 1
        os._exit(code)
    chunks, deadline = [], None if timeout is None else time.monotonic() + float(timeout)
    try:
        while True:
            wait = None if deadline is None else max(0.0, deadline - time.monotonic())
            if not select.select([fd], [], [], wait)[0]:
                os.kill(pid, signal.SIGKILL)
                return None, "timeout"
            chunk = os.read(fd, 1 << 16)
            if not chunk:
                break
            chunks.append(chunk)
    finally:
        os.close(fd)
        _, status = os.waitpid(pid, 0)
    if not chunks:
        return None, f"the analysis process died ({_status(status)})"
    return json.loads(b"".join(chunks)), None


def _child_exception(exc):
    """The exception as bytes for the caller: itself, else its type and text."""
    try:
        if not isinstance(exc, TrigFactorError):      # a bug: keep where it was raised
            exc.add_note("(raised in the isolated process:\n"
                         + "".join(traceback.format_exception(exc)) + ")")
        return dumps(exc)
    except Exception:
        pass
    try:
        return dumps(type(exc)(str(exc)))
    except Exception:
        return dumps(IsolationError(f"{type(exc).__name__}: {exc}"))


def _run_isolated(request, out, ack):
    """In the forked child: run the call, stream its steps and progress, answer.

    A progress line waits for the caller's ``progress`` to return (its acknowledgement on
    ``ack``), as in the process: a callback that waits holds the computation, one that
    raises ends it (the caller then closes the server, which kills this child)."""
    func, args, kwargs, deadline, streamed = request
    stack = []

    def step(name, entering):
        if entering:
            stack.append(name)
        elif stack:
            stack.pop()
        _write_tagged(out, b"S", json.dumps(stack).encode())

    report_steps_to(step)
    def progress(message):
        _write_tagged(out, b"P", str(message).encode())
        if not os.read(ack, 1):
            os._exit(1)                      # the server is gone

    if streamed:
        kwargs["progress"] = progress
    if deadline is not None:
        kwargs["timeout"] = max(0.0, deadline - time.monotonic())
    try:
        result = func(*args, **kwargs)
    except Exception as exc:                 # the caller re-raises it
        _write_tagged(out, b"R", _child_exception(exc))
        return
    _write_tagged(out, b"D", dumps(result))


def _isolated(blob, deadline, proto_in, proto_out):
    """Fork a child for one isolated call; relay its progress; kill it :data:`KILL_AFTER`
    past ``deadline`` or past its start, whichever is later (its own checks first)."""
    # unpickled here, not in the child: the modules it needs are imported and its rings
    # made once, and the children of later calls in the same rings start warm
    try:
        request = pickle.loads(blob)
    except Exception as exc:
        _write_tagged(proto_out, b"R", _child_exception(IsolationError(
            f"the call could not be unpickled in the point server "
            f"({type(exc).__name__}: {exc})")))
        return True
    ack_r, ack_w = os.pipe()
    pid, fd = _fork((proto_in, proto_out, ack_w))
    if pid == 0:
        code = 0
        try:
            _run_isolated(request, fd, ack_r)
        except BaseException:
            code = 1
        os._exit(code)
    os.close(ack_r)
    kill_at = None if deadline is None else max(deadline, time.monotonic()) + KILL_AFTER
    steps, last, answer, pending = [], "", None, False
    try:
        while answer is None:
            wait = None if kill_at is None else max(0.0, kill_at - time.monotonic())
            ready = select.select([fd, proto_in], [], [], wait)[0]
            if proto_in in ready:           # the caller's progress returned, or it left
                try:
                    _read_tagged(proto_in)
                    pending = False
                    os.write(ack_w, b"a")
                    continue
                except (ServerDied, OSError):
                    os.kill(pid, signal.SIGKILL)
                    return False
            if not ready:
                os.kill(pid, signal.SIGKILL)
                answer = (b"K", json.dumps([steps, last]).encode())
                break
            try:
                tag, payload = _read_tagged(fd)
            except ServerDied:
                break
            if tag == b"S":
                steps = json.loads(payload)
            elif tag == b"P":
                last = " ".join(payload.decode().split())
                _write_tagged(proto_out, tag, payload)
                pending = True              # the caller acknowledges once it returns
            else:
                answer = (tag, payload)
    finally:
        os.close(fd)
        os.close(ack_w)
        _, status = os.waitpid(pid, 0)
    if pending:                     # the child was killed while the caller's progress ran
        try:
            _read_tagged(proto_in)
        except ServerDied:
            return False
    _write_tagged(proto_out, *(answer or (b"X", _status(status).encode())))
    return True


def _first_call(func, args, timeout):
    """Make a key's first call (a linkage's first point) in the server itself.

    Its children then start with the plug-in loaded and the engine's caches filled for
    this linkage (an 8-link point in a child: 0.42 s from a server warmed with the
    four-bar only, 0.34 s from one that analysed an 8-link point).  Returns ``(reply,
    still_usable)``: a server interrupted at the timeout may hold half-updated caches, so
    it answers and exits (its caller starts a new one for the next call).
    """
    if timeout is not None:         # the point's own limit, as for a child
        signal.signal(signal.SIGALRM, _alarm)
        signal.setitimer(signal.ITIMER_REAL, max(float(timeout), 1e-3))
    try:
        return (json.loads(json.dumps(func(*args))), None), True
    except _WarmTimeout:
        return (None, "timeout"), False
    finally:
        if timeout is not None:
            signal.setitimer(signal.ITIMER_REAL, 0)


class _WarmTimeout(BaseException):
    """Raised by the alarm in the server's first call (a BaseException: no handler of the
    analysis takes it for its own error)."""


def _alarm(signum, frame):
    raise _WarmTimeout


def main() -> None:
    """The server's loop (run by :class:`PointServer` in a fresh interpreter)."""
    global _IN_SERVER
    _IN_SERVER = True
    proto_in, proto_out = os.dup(0), os.dup(1)
    devnull = os.open(os.devnull, os.O_RDONLY)
    os.dup2(devnull, 0)
    os.close(devnull)
    os.dup2(2, 1)                   # stray prints of a call never enter the protocol
    _die_with_parent()
    warm = _read_frame(proto_in)
    if warm is not None:
        warm()
    _write_frame(proto_out, ("ready", os.getpid()))
    warmed = set()
    while True:
        try:
            raw = _read_raw(proto_in)
        except ServerDied:          # the caller closed the pipe: done
            return
        try:
            kind, *request = pickle.loads(raw)
        except Exception as exc:    # e.g. a plug-in class this interpreter cannot import
            _write_frame(proto_out, (None, f"the point could not be unpickled in the point "
                                           f"server ({type(exc).__name__}: {exc})"))
            continue
        if kind == "isolated":
            if not _isolated(*request, proto_in, proto_out):
                return
            continue
        func, args, timeout, key = request
        if key not in warmed:
            warmed.add(key)
            reply, usable = _first_call(func, args, timeout)
            _write_frame(proto_out, reply)
            if not usable:
                return
            continue
        _write_frame(proto_out, _call_in_child(func, args, timeout, (proto_in, proto_out)))
