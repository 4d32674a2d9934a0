"""All exceptions raised by :mod:`trigfactor` (and reused by :mod:`mechanisms`).

Every exception derives from :class:`TrigFactorError` and from :class:`ValueError`,
so ``except ValueError`` keeps working for callers that do not know this package.
Each carries the offending object in ``.piece`` where there is one.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable

__all__ = [
    "TrigFactorError",
    "TrigParseError",
    "IncompatibleRingError",
    "VerificationError",
    "IdealError",
    "SizeLimitError",
    "TimeoutExceeded",
    "IsolationError",
    "timeout_step",
    "report_steps_to",
    "deadline_for",
    "BackendError",
    "BackendUnavailableError",
]


class TrigFactorError(ValueError):
    """Base class of every error this package raises on purpose.

    Parameters
    ----------
    message : str
        What went wrong, naming the offending piece.
    piece : object, optional
        The offending input (a sub-expression, a name, a polynomial), kept for callers.
    """

    def __init__(self, message, piece=None):
        super().__init__(message)
        self.piece = piece


class TrigParseError(TrigFactorError):
    """An input is not a trigonometric polynomial of the ring it was given to."""


class IncompatibleRingError(TrigFactorError):
    """Elements of two different rings were combined."""


class VerificationError(TrigFactorError):
    """A result failed its own exactness check; it is never returned."""


class IdealError(TrigFactorError):
    """An ideal operation got an argument it cannot work with (wrong dimension, empty system...)."""


class SizeLimitError(TrigFactorError):
    """An input exceeds a documented size limit."""


class TimeoutExceeded(TrigFactorError):
    """A computation ran past the time it was allowed.

    Attributes
    ----------
    steps : list of str
        The named steps the computation was in when the time ran out, outermost
        first (``["minimal_primes", "certify_prime", "saturate"]``); ``str()``
        names them, so a user sees which step ran out.
    limit : float or None
        The limit in seconds, when the entry point that set it recorded it.

    Examples
    --------
    >>> exc = TimeoutExceeded("Gröbner basis computation ran past its deadline")
    >>> exc.steps = ["minimal_primes", "saturate"]; exc.limit = 2
    >>> str(exc)
    'time limit of 2 s exceeded in minimal_primes > saturate: Gröbner basis computation ran past its deadline'
    """

    def __init__(self, message, piece=None):
        super().__init__(message, piece)
        self.steps = []
        self.limit = None

    def __str__(self):
        base = super().__str__()
        if not self.steps and self.limit is None:
            return base
        head = "time limit" if self.limit is None else f"time limit of {self.limit:g} s"
        where = f" in {' > '.join(self.steps)}" if self.steps else ""
        return f"{head} exceeded{where}: {base}"


class IsolationError(TrigFactorError):
    """The process an isolated call ran in (:mod:`trigfactor.isolation`) died without an
    answer (killed from outside, out of memory, a crash of a C library)."""


def deadline_for(timeout, deadline=None):
    """The :func:`time.monotonic` deadline of a ``timeout`` in seconds (the earlier of the two
    when an internal ``deadline`` is given too); None when neither is.

    >>> deadline_for(None) is None
    True
    >>> deadline_for(-1)
    Traceback (most recent call last):
    ...
    trigfactor.errors.IdealError: Argument 'timeout' must be a number of seconds >= 0 or None, not -1.
    """
    if timeout is None:
        return deadline
    if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or not timeout >= 0:
        raise IdealError(f"Argument 'timeout' must be a number of seconds >= 0 or None, not "
                         f"{timeout!r}.", timeout)
    mine = time.monotonic() + timeout
    return mine if deadline is None else min(mine, deadline)


def timeout_step(name, limit=None):
    """Decorator: a :class:`TimeoutExceeded` leaving the function records ``name`` as a step.

    The steps read outermost first; a recursive step is named once.  ``limit`` names
    the keyword argument holding the time limit in seconds of a public entry point
    (``"timeout"``): the exception then records it in :attr:`TimeoutExceeded.limit`.

    >>> @timeout_step("inner")
    ... def inner():
    ...     raise TimeoutExceeded("ran past its deadline")
    >>> @timeout_step("outer")
    ... def outer():
    ...     inner()
    >>> try:
    ...     outer()
    ... except TimeoutExceeded as exc:
    ...     exc.steps
    ['outer', 'inner']
    """
    def wrap(fn):
        @functools.wraps(fn)
        def run(*args, **kwargs):
            listener = _listener
            if listener is not None:
                listener(name, True)
            try:
                return fn(*args, **kwargs)
            except TimeoutExceeded as exc:
                if not exc.steps or exc.steps[0] != name:
                    exc.steps.insert(0, name)
                if limit is not None and kwargs.get(limit) is not None:
                    exc.limit = kwargs[limit]
                raise
            finally:
                if listener is not None:
                    listener(name, False)
        return run
    return wrap


#: ``listener(step, entering)`` of the process, told of every step entered and left; set
#: only in the child process of an isolated call (:mod:`trigfactor.isolation`), which
#: streams the steps to its server so a kill can name them.
_listener: Callable[[str, bool], None] | None = None


def report_steps_to(listener: Callable[[str, bool], None] | None) -> None:
    """Have ``listener(step, entering)`` told of every :func:`timeout_step` entered and left
    in this process (None: no one); for the child of an isolated call.

    >>> seen = []
    >>> report_steps_to(lambda name, entering: seen.append((name, entering)))
    >>> timeout_step("outer")(lambda: None)()
    >>> report_steps_to(None)
    >>> seen
    [('outer', True), ('outer', False)]
    """
    global _listener
    _listener = listener


class BackendError(TrigFactorError):
    """A reference system (Singular, Macaulay2) failed: it printed an error, crashed,
    or its output was unreadable.  ``.piece`` holds the script that was run."""


class BackendUnavailableError(BackendError):
    """The reference system is not installed (its program is not on ``PATH``)."""
