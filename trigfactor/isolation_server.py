"""The point server's side of :mod:`trigfactor.isolation`, and the protocol of both ends.

The server (:func:`main`, a fresh interpreter) reads length-prefixed pickles on its stdin:
``("point", func, args, timeout, key)`` (a sweep point: the first call of a key in the
server itself, later ones in forked children, JSON answers) or ``("isolated", blob,
deadline)`` (an isolated call: always a forked child, whose steps and progress lines come
back as tagged frames -- ``S`` steps, ``P`` progress, acknowledged by the caller with
``A``; then ``D`` the result, ``R`` the exception, ``K`` killed at the limit, ``X`` died).
Stray output goes to stderr; the server exits when its caller closes the pipe or dies.
"""

from __future__ import annotations

import json
import os
import pickle
import select
import signal
import struct
import time
import traceback

from trigfactor.errors import IsolationError, TrigFactorError, report_steps_to
from trigfactor.pickling import dumps

__all__ = ["main", "ServerDied", "IN_SERVER", "KILL_AFTER"]

#: Seconds a new server may take to import and warm up before it is called dead.
START_SECONDS = 120.0
#: Seconds past a call's timeout the caller waits for the server's reply (the server
#: kills the child at the timeout itself; this only catches a server that stopped).
GRACE_SECONDS = 30.0
#: Seconds past the limit at which the server kills an isolated call's child.
KILL_AFTER = 0.5
_HEADER = struct.Struct(">Q")
_TAG = struct.Struct(">cQ")

#: True in a point server and its children: calls there run in the process (no nesting).
IN_SERVER = False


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


# ---------------------------------------------------------------------- the server side

def _fork(keep_closed):
    """Fork this single-threaded server; in the child close the protocol's pipes."""
    global IN_SERVER
    rfd, wfd = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(rfd)
        for fd in keep_closed:
            os.close(fd)
        _die_with_parent()
        IN_SERVER = True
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
    """The server's loop (run by :class:`~trigfactor.isolation.PointServer` in a fresh
    interpreter)."""
    global IN_SERVER
    IN_SERVER = True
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
            blob, deadline = request
            if not _isolated(blob, deadline, proto_in, proto_out):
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
