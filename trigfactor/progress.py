"""Progress lines for long computations: ``[  12.3s] message`` on a stream.

Both command lines (``trigfactor``, ``mechanisms``) print their progress through
:class:`ProgressPrinter`, so the format is one; library calls take any callable
``progress(message)``.
"""

from __future__ import annotations

import sys
import threading
import time
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from typing import TextIO

__all__ = ["ProgressPrinter"]


class ProgressPrinter:
    """A ``progress(message)`` callable printing ``[  12.3s] message`` lines on a stream.

    Lines come once ``quiet_for`` seconds have passed (0: from the start), so a short run
    stays quiet; and while a step runs longer than ``heartbeat`` seconds without a new
    message, a ``still working`` line repeats the last one (a daemon thread; it cannot
    speak during a single long FLINT call, but does right after it).  Use it as a
    context manager, which stops the thread.

    >>> import io
    >>> out = io.StringIO()
    >>> with ProgressPrinter(out, quiet_for=0) as say:
    ...     say("factoring")
    >>> out.getvalue().split("] ")[1].strip()
    'factoring'
    """

    def __init__(self, stream: TextIO | None = None, *, quiet_for: float = 0.0,
                 heartbeat: float = 5.0) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.quiet_for, self.heartbeat = quiet_for, heartbeat
        self.start = self._last = time.perf_counter()
        self._message = "starting"
        self._done = threading.Event()
        self._lock = threading.Lock()
        self._thread = None

    def __call__(self, message: str) -> None:
        with self._lock:
            self._message, self._last = message, time.perf_counter()
            self._print(message)

    def _print(self, message):
        elapsed = time.perf_counter() - self.start
        if elapsed >= self.quiet_for:
            print(f"[{elapsed:6.1f}s] {message}", file=self.stream, flush=True)

    def _beat(self):
        while not self._done.wait(self.heartbeat / 5):
            with self._lock:
                if time.perf_counter() - self._last >= self.heartbeat:
                    self._last = time.perf_counter()
                    self._print(f"still working: {self._message}")

    def __enter__(self):
        if self.heartbeat:
            self._thread = threading.Thread(target=self._beat, daemon=True)
            self._thread.start()
        return self

    def __exit__(self, *exc):
        self._done.set()
        if self._thread is not None:
            self._thread.join()
        return False
