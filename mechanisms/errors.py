"""Exceptions raised by :mod:`mechanisms`.

Every exception derives from :class:`MechanismError`, a :class:`ValueError` of its
own hierarchy, *not* a :class:`trigfactor.errors.TrigFactorError`: an
``except TrigFactorError`` around engine calls does not swallow a linkage error, and
``except MechanismError`` catches exactly this package's errors (``except ValueError``
catches both).  Each carries the offending entry in ``.piece``.

Examples
--------
>>> from mechanisms.errors import LinkageError, MechanismError
>>> from trigfactor.errors import TrigFactorError
>>> issubclass(LinkageError, MechanismError) and issubclass(LinkageError, ValueError)
True
>>> issubclass(LinkageError, TrigFactorError)
False
>>> str(LinkageError("link 'crank': no points", piece="crank"))
"link 'crank': no points"
"""

from trigfactor.errors import SizeLimitError

__all__ = [
    "MechanismError",
    "LinkageError",
    "LinkageSizeError",
    "ParameterError",
    "PluginError",
    "NumericsError",
    "AnalysisError",
]


class MechanismError(ValueError):
    """Base class of every error :mod:`mechanisms` raises on purpose.

    Parameters
    ----------
    message : str
        What went wrong, naming the offending entry.
    piece : object, optional
        The offending entry (a link, a point, a parameter name), kept for callers.
    """

    def __init__(self, message, piece=None):
        super().__init__(message)
        self.piece = piece


class LinkageError(MechanismError):
    """A linkage description is invalid (unknown link, dangling joint, rigid structure...).

    The message names the entry (link, point, coordinate) that is wrong.
    """


class LinkageSizeError(LinkageError, SizeLimitError):
    """A description's number or expression is past a documented size limit
    (:class:`trigfactor.SizeLimits`): a :class:`LinkageError` and a
    :class:`~trigfactor.errors.SizeLimitError`."""


class ParameterError(MechanismError):
    """A parameter name or value is not accepted (unknown name, not an exact number...)."""


class PluginError(MechanismError):
    """A linkage plug-in cannot be loaded, fails validation, or is not registered."""


class NumericsError(MechanismError):
    """A numerical step (continuation, root finding) did not converge."""


class AnalysisError(MechanismError):
    """The reconfiguration analysis cannot proceed (engine missing, unexpected result)."""
