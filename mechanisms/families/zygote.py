"""A warm, single-threaded process that forks one child per sweep point.

A sweep point must be killable at its timeout, so its analysis runs in a child process.
Forking the *worker* for that is unsafe: a Dask worker, or a thread of a
``concurrent.futures`` pool, shares its process with other threads, and a child forked
while another thread holds a lock (an import lock, a library's or the allocator's) can
block on it forever -- the sweep then hangs on a point that never answers.  So each worker
thread starts, once, a *point server*: a fresh interpreter (``subprocess``: fork and exec
at once, safe from any thread) that imports the engine, runs one small analysis to warm
its caches, and then only ever has one thread.  The server analyses the first point of
each linkage itself (so its caches are warm for that linkage); every later point is a
child forked from it: it starts warm, its state dies with it (a point's result does not
depend on the points before it), and the server kills it at its timeout.

The server speaks length-prefixed pickles on its stdin and stdout (stray output of the
analysis goes to stderr); it exits when its worker closes the pipe or dies.

The server knows nothing of linkages: it runs the functions it is sent (pickled by
reference), a warm-up once at its start and then one call per point, whose result must be
JSON-ready.

Examples
--------
>>> import math
>>> server = PointServer()
>>> server.run(math.gcd, (12, 18), key="gcd")      # the first call of a key: in the server
(6, None)
>>> server.run(math.gcd, (12, 20), key="gcd")      # later ones: in a forked child
(4, None)
>>> server.close()
"""

from __future__ import annotations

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
import weakref

__all__ = ["PointServer", "thread_server", "main"]

#: Seconds a new server may take to import and warm up before it is called dead.
START_SECONDS = 120.0
#: Seconds past a point's timeout the worker waits for the server's reply (the server
#: kills the child at the timeout itself; this only catches a server that stopped).
GRACE_SECONDS = 30.0

_HEADER = struct.Struct(">Q")


class ServerDied(RuntimeError):
    """The point server stopped answering (it is killed and restarted on the next point)."""


def _dumps(obj):
    # cloudpickle (a Dask dependency) also sends plug-ins defined in a script's __main__
    try:
        import cloudpickle
    except ImportError:  # pragma: no cover - the [sweep] extra brings it
        return pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)
    return cloudpickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)


def _write_frame(fd, obj):
    data = _dumps(obj)
    view = memoryview(_HEADER.pack(len(data)) + data)
    while view:
        view = view[os.write(fd, view):]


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


def _die_with_parent():
    """Linux: this process is killed when the process (thread) that started it dies."""
    try:
        import ctypes
        ctypes.CDLL(None).prctl(1, signal.SIGKILL)          # PR_SET_PDEATHSIG
    except Exception:  # pragma: no cover - not Linux
        pass


class PointServer:
    """The worker's end of one point server (started on first use, restarted if it dies).

    One server answers one point at a time: use one per worker thread
    (:func:`thread_server`).

    Parameters
    ----------
    warm : callable, optional
        Run once in each new server before its first point (importable by name).
    """

    def __init__(self, warm=None):
        self._warm = warm
        self._proc = None
        self._finalizer = None

    def _start(self):
        env = dict(os.environ)
        # one thread per point: the worker pool is the parallelism, not BLAS
        for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
            env.setdefault(name, "1")
        boot = (f"import sys; sys.path[:] = {sys.path!r}; "
                "from mechanisms.families.zygote import main; main()")
        proc = subprocess.Popen([sys.executable, "-c", boot], stdin=subprocess.PIPE,
                                stdout=subprocess.PIPE, env=env, close_fds=True)
        self._proc = proc
        self._finalizer = weakref.finalize(self, _stop, proc)
        try:
            _write_frame(proc.stdin.fileno(), self._warm)
            _read_frame(proc.stdout.fileno(), time.monotonic() + START_SECONDS)
        except (ServerDied, OSError, EOFError, pickle.UnpicklingError):
            self.close()
            raise ServerDied("the point server did not start") from None

    def run(self, func, args, timeout=None, key=None):
        """``(func(*args), None)`` or ``(None, "timeout" | why the call failed)``.

        The first call of each ``key`` runs in the server itself (its caches stay warm for
        the calls after it), later ones in children forked from it; ``timeout`` seconds
        bound either.
        """
        for attempt in (0, 1):
            try:
                if self._proc is None or self._proc.poll() is not None:
                    self._start()
                proc = self._proc
                _write_frame(proc.stdin.fileno(), (func, args, timeout, key))
                deadline = None if timeout is None else (
                    time.monotonic() + float(timeout) + GRACE_SECONDS)
                return _read_frame(proc.stdout.fileno(), deadline)
            except (ServerDied, OSError, EOFError, pickle.UnpicklingError) as exc:
                self.close()
                if attempt:
                    return None, f"the point server died ({exc})"
        raise AssertionError("unreachable")  # pragma: no cover

    def close(self):
        """Stop the server (idempotent)."""
        if self._finalizer is not None:
            self._finalizer()
        self._proc = self._finalizer = None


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


def thread_server(warm=None):
    """This thread's :class:`PointServer` (one per thread: a server runs one point at a time).

    ``warm`` is used when the thread's server is first made.
    """
    server = getattr(_local, "server", None)
    if server is None:
        server = _local.server = PointServer(warm)
    return server


# ----------------------------------------------------------------------- the server side

def _call_in_child(func, args, timeout, keep_closed):
    """Fork (from this single-threaded server), call in the child, wait at most ``timeout``."""
    rfd, wfd = os.pipe()
    pid = os.fork()
    if pid == 0:                                    # the child: analyse, answer, leave
        code = 0
        try:
            os.close(rfd)
            for fd in keep_closed:
                os.close(fd)
            _die_with_parent()
            data = json.dumps(func(*args)).encode()
            with os.fdopen(wfd, "wb") as fh:
                fh.write(data)
        except BaseException:
            code = 1
        os._exit(code)
    os.close(wfd)
    chunks, deadline = [], None if timeout is None else time.monotonic() + float(timeout)
    try:
        while True:
            wait = None if deadline is None else max(0.0, deadline - time.monotonic())
            if not select.select([rfd], [], [], wait)[0]:
                os.kill(pid, signal.SIGKILL)
                return None, "timeout"
            chunk = os.read(rfd, 1 << 16)
            if not chunk:
                break
            chunks.append(chunk)
    finally:
        os.close(rfd)
        _, status = os.waitpid(pid, 0)
    if not chunks:
        how = (f"signal {os.WTERMSIG(status)}" if os.WIFSIGNALED(status)
               else f"exit status {os.WEXITSTATUS(status)}")
        return None, f"the analysis process died ({how})"
    return json.loads(b"".join(chunks)), None


def _first_call(func, args, timeout):
    """Make a key's first call (a linkage's first point) in the server itself.

    Its children then start with the plug-in loaded and the engine's caches filled for
    this linkage (an 8-link point in a child: 0.42 s from a server warmed with the
    four-bar only, 0.34 s from one that analysed an 8-link point).  Returns ``(reply,
    still_usable)``: a server interrupted at the timeout may hold half-updated caches, so
    it answers and exits (its worker starts a new one for the next point).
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
    """Raised by the alarm in the server's warm-up (a BaseException: ``_safe`` lets it by)."""


def _alarm(signum, frame):
    raise _WarmTimeout


def main():
    """The server's loop (run by :class:`PointServer` in a fresh interpreter)."""
    proto_in, proto_out = os.dup(0), os.dup(1)
    devnull = os.open(os.devnull, os.O_RDONLY)
    os.dup2(devnull, 0)
    os.close(devnull)
    os.dup2(2, 1)                   # stray prints of an analysis never enter the protocol
    _die_with_parent()
    warm = _read_frame(proto_in)
    if warm is not None:
        warm()
    _write_frame(proto_out, ("ready", os.getpid()))
    warmed = set()
    while True:
        try:
            raw = _read_raw(proto_in)
        except ServerDied:          # the worker closed the pipe: done
            return
        try:
            func, args, timeout, key = pickle.loads(raw)
        except Exception as exc:    # e.g. a plug-in class this interpreter cannot import
            _write_frame(proto_out, (None, f"the point could not be unpickled in the point "
                                           f"server ({type(exc).__name__}: {exc})"))
            continue
        if key not in warmed:
            warmed.add(key)
            reply, usable = _first_call(func, args, timeout)
            _write_frame(proto_out, reply)
            if not usable:
                return
            continue
        _write_frame(proto_out,
                     _call_in_child(func, args, timeout, (proto_in, proto_out)))
