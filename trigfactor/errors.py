"""All exceptions raised by :mod:`trigfactor` (and reused by :mod:`mechanisms`).

Every exception derives from :class:`TrigFactorError` and from :class:`ValueError`,
so ``except ValueError`` keeps working for callers that do not know this package.
Each carries the offending object in ``.piece`` where there is one.
"""

__all__ = [
    "TrigFactorError",
    "TrigParseError",
    "IncompatibleRingError",
    "VerificationError",
    "IdealError",
    "SizeLimitError",
    "TimeoutExceeded",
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
    """A computation ran past the time it was allowed."""


class BackendError(TrigFactorError):
    """A reference system (Singular, Macaulay2) failed: it printed an error, crashed,
    or its output was unreadable.  ``.piece`` holds the script that was run."""


class BackendUnavailableError(BackendError):
    """The reference system is not installed (its program is not on ``PATH``)."""
