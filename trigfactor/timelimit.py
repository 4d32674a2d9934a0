"""The hard time limit of a command line (``--timeout S`` of ``trigfactor`` and ``mechanisms``).

The library's ``timeout=`` is checked at points of the engine (see docs/ideals.md, "Time
limits and progress"): between two checks a pure-Python stretch or one FLINT call may run
on.  A command line must stop at its limit whatever runs, so :class:`CommandTimeLimit`
adds two backstops around the library's own checks:

1. ``SIGALRM`` (:func:`signal.setitimer`) ``alarm_after`` seconds past the limit raises
   :class:`~trigfactor.errors.TimeoutExceeded` in the main thread; Python runs the handler
   between two bytecodes, so it stops any Python code, and a FLINT call as soon as it
   returns.  The message names the last progress line as the innermost step, and the
   steps decorated with :func:`~trigfactor.errors.timeout_step` add their names on the
   way out.
2. A watchdog *process* (``python -I -S -c ...``, the standard library only, started with
   :mod:`subprocess`: fork and exec in C, no Python code runs in a forked copy of this
   multi-threaded process) reads
   the progress lines from a pipe and, ``grace`` seconds past the limit, prints one line
   naming the last of them and ends the process with ``SIGKILL``.  A watchdog *thread*
   could not: python-flint keeps the GIL during its calls, so no other thread of the
   process runs until the call returns.  The pipe's end of file (the command finished,
   or died) ends the watchdog.

So a command stops within ``grace`` seconds of its limit (1 s by default): with exit
status 3 (``trigfactor``) or 1 (``mechanisms``) and its usual one-line message in cases 1
and at the library's checks, or killed (status 137 in a shell, ``-9`` from
:mod:`subprocess`) after the watchdog's line in case 2.

Examples
--------
The limit without its backstops (``hard=False``, as for ``main([...])`` called from
Python): only :meth:`remaining` and :meth:`note`.

>>> with CommandTimeLimit(60, "trigfactor decompose", hard=False) as limit:
...     limit.note("factoring")
...     0 < limit.remaining() <= 60
True
>>> with CommandTimeLimit(None, "trigfactor decompose") as limit:
...     limit.remaining() is None
True
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable

from trigfactor.errors import TimeoutExceeded

__all__ = ["CommandTimeLimit"]

# The watchdog: argv = parent pid, monotonic time to act at, prefix of its message, limit.
# CLOCK_MONOTONIC is one clock for both processes, so the time needs no translation.
_WATCHDOG = r"""
import os, select, signal, sys, time
pid, at, prefix, limit = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3], sys.argv[4]
buf, last = b"", ""
while True:
    left = at - time.monotonic()
    if left <= 0:
        break
    if select.select([0], [], [], left)[0]:
        chunk = os.read(0, 65536)
        if not chunk:
            sys.exit(0)
        buf += chunk
        *lines, buf = buf.split(b"\n")
        if lines:
            last = lines[-1].decode("utf-8", "replace")
step = f" during: {last}" if last else ""
os.write(2, (f"{prefix}time limit of {limit} s exceeded{step} (stopped inside one "
             "uninterruptible FLINT call)\n").encode())
os.kill(pid, signal.SIGKILL)
"""


class CommandTimeLimit:
    """``--timeout S`` of a command: the library's limit plus the backstops of the module doc.

    Parameters
    ----------
    seconds : float or None
        The limit, counted from the construction (None: no limit, nothing armed).
    prefix : str
        Start of the watchdog's line (``"trigfactor decompose: timeout: "``).
    hard : bool
        Arm the backstops (``SIGALRM`` in the main thread, the watchdog process).  The
        command lines arm them when they run as the program, not when ``main([...])``
        is called from Python (the watchdog would end the caller).
    grace : float
        Seconds past the limit at which the watchdog ends the process.
    alarm_after : float
        Seconds past the limit at which ``SIGALRM`` raises, leaving the library's own
        checks (which name their steps) the first word.
    """

    def __init__(self, seconds: float | None, prefix: str, *, hard: bool = True,
                 grace: float = 1.0, alarm_after: float = 0.5) -> None:
        self.seconds, self.prefix, self.hard = seconds, prefix, hard
        self.grace, self.alarm_after = grace, alarm_after
        self.deadline = None if seconds is None else time.monotonic() + seconds
        self.last = ""
        self._proc: subprocess.Popen[bytes] | None = None
        self._old_handler: object = None
        self._alarm = False

    def remaining(self) -> float | None:
        """Seconds left of the limit (0 once passed), None without a limit."""
        if self.deadline is None:
            return None
        return max(0.0, self.deadline - time.monotonic())

    def note(self, message: str) -> None:
        """Record ``message`` (a progress line) as the step the watchdog names."""
        self.last = " ".join(str(message).split())
        proc = self._proc
        if proc is not None and proc.stdin is not None:
            try:
                os.write(proc.stdin.fileno(), (self.last + "\n").encode())
            except (BlockingIOError, BrokenPipeError, OSError):
                pass                     # never let the watchdog's pipe stop the work

    def noting(self, say: Callable[[str], object]) -> Callable[[str], None]:
        """``say`` (a progress printer) that also records each line with :meth:`note`: the
        step the watchdog names if a FLINT call runs past the limit."""
        def noted(message: str) -> None:
            self.note(message)
            say(message)
        return noted

    def _ring(self, signum, frame):
        # the last progress line is the innermost step known; the decorated steps the
        # exception leaves add their names before it
        exc = TimeoutExceeded("stopped by the command's time limit")
        exc.steps = [self.last] if self.last else []
        exc.limit = self.seconds
        raise exc

    def __enter__(self) -> CommandTimeLimit:
        if self.deadline is None or self.seconds is None or not self.hard:
            return self
        if threading.current_thread() is threading.main_thread() and hasattr(signal, "setitimer"):
            self._old_handler = signal.signal(signal.SIGALRM, self._ring)
            first = self.deadline - time.monotonic() + self.alarm_after
            signal.setitimer(signal.ITIMER_REAL, max(1e-3, first))
            self._alarm = True
        try:
            self._proc = subprocess.Popen(
                [sys.executable, "-I", "-S", "-c", _WATCHDOG, str(os.getpid()),
                 repr(self.deadline + self.grace), self.prefix, f"{self.seconds:g}"],
                stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, close_fds=True)
            if self._proc.stdin is not None:
                os.set_blocking(self._proc.stdin.fileno(), False)
        except OSError:
            self._proc = None            # no watchdog: the alarm and the checks remain
        return self

    def __exit__(self, *exc: object) -> None:
        if self._alarm:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, self._old_handler)  # type: ignore[arg-type]
            self._alarm = False
        proc, self._proc = self._proc, None
        if proc is not None:
            if proc.stdin is not None:
                proc.stdin.close()       # end of file: the watchdog exits
            try:
                proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
