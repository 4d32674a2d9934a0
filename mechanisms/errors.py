"""Exceptions raised by :mod:`mechanisms`.

Every exception derives from :class:`trigfactor.errors.TrigFactorError` (itself a
:class:`ValueError`), so one ``except TrigFactorError`` catches engine and linkage
errors alike.  Each carries the offending entry in ``.piece``.

Examples
--------
>>> from mechanisms.errors import LinkageError
>>> from trigfactor.errors import SizeLimitError, TrigFactorError
>>> issubclass(LinkageError, TrigFactorError) and issubclass(LinkageError, ValueError)
True
>>> str(LinkageError("link 'crank': no points", piece="crank"))
"link 'crank': no points"
"""

from trigfactor.errors import SizeLimitError, TrigFactorError

__all__ = [
    "MechanismError",
    "LinkageError",
    "LinkageSizeError",
    "ParameterError",
    "PluginError",
    "NumericsError",
    "AnalysisError",
]


class MechanismError(TrigFactorError):
    """Base class of every error :mod:`mechanisms` raises on purpose."""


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
