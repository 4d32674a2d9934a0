"""The time limit of one analysis, passed down into its Python loops and engine calls.

``analyze(system, timeout=T)`` builds one :class:`Deadline` and hands it to the steps after
the decomposition (real points, characteristics, transitions, symmetries).  They call
:meth:`Deadline.check` in every loop (per slice, per pair of modes, per symmetry...), pass
:meth:`Deadline.remaining` as ``timeout=`` to the engine calls that take one
(``dimension``, ``real_solutions``, ``projection``), and wrap each unit of work in
:meth:`Deadline.step`, which names it in the :class:`~trigfactor.errors.TimeoutExceeded`
raised inside (by a check or by the engine) and records the user's limit.  So a timeout
names the step (``analyze > transitions between modes 3 and 7 > real_solutions``) and
fires within one slice, one pair or one engine check of the limit; a single FLINT call
that does not look at the clock may still run on (see docs/ideals.md, "Time limits and
progress").

Examples
--------
>>> import time
>>> from trigfactor.errors import TimeoutExceeded
>>> Deadline(None).remaining() is None       # no limit: every check passes
True
>>> d = Deadline(0.0)
>>> time.sleep(0.01)
>>> try:
...     with d.step("analyze"), d.step("transitions between modes 1 and 2"):
...         d.check()
... except TimeoutExceeded as exc:
...     print(exc)
time limit of 0 s exceeded in analyze > transitions between modes 1 and 2: the analysis ran past its deadline
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager

from trigfactor.errors import TimeoutExceeded

__all__ = ["Deadline", "as_deadline"]


class Deadline:
    """A :func:`time.monotonic` deadline ``timeout`` seconds from now (None: no limit).

    Parameters
    ----------
    timeout : float or None
        The user's limit in seconds, recorded in every exception raised through it.
    """

    def __init__(self, timeout: float | None) -> None:
        self.limit = timeout
        self.at = None if timeout is None else time.monotonic() + timeout

    def remaining(self) -> float | None:
        """Seconds left (0 once passed) for an engine call's ``timeout=``; None without limit."""
        if self.at is None:
            return None
        return max(0.0, self.at - time.monotonic())

    def check(self) -> None:
        """Raise :class:`~trigfactor.errors.TimeoutExceeded` once the deadline has passed."""
        if self.at is not None and time.monotonic() > self.at:
            exc = TimeoutExceeded("the analysis ran past its deadline")
            exc.limit = self.limit
            raise exc

    @contextmanager
    def step(self, name: str) -> Iterator[None]:
        """Run the block; a timeout leaving it names ``name`` (outermost first).

        No check on entry: the innermost step checks (:meth:`check`), so a deadline passed
        on entering nested steps names all of them.
        """
        try:
            yield
        except TimeoutExceeded as exc:
            if not exc.steps or exc.steps[0] != name:
                exc.steps.insert(0, name)
            if self.limit is not None:
                exc.limit = self.limit          # the user's limit, not the part left of it
            raise


def as_deadline(deadline: Deadline | None) -> Deadline:
    """``deadline``, or a :class:`Deadline` without limit when it is None.

    >>> as_deadline(None).remaining() is None
    True
    """
    return deadline if deadline is not None else Deadline(None)
