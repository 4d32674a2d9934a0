"""Independent reference systems (Singular, Macaulay2) for cross-checks and benchmarks.

Nothing in :mod:`trigfactor` needs these systems: they are *references*, run as
separate processes, used to produce the committed test data under ``tests/data/``
and to time our algorithms against peers (``benchmarks/``).  Each system is one
module with the same small interface:

``available()``
    True when the program is installed and answers.
``version()``
    Its version string.
``run(script, timeout)``
    Run a script, return its standard output; raise :class:`BackendError` on an
    error message, :class:`~trigfactor.errors.TimeoutExceeded` on timeout.
``groebner``, ``minimal_primes``, ``factorize``, ``dimension``, ...
    High-level helpers that take polynomials as text and return text.
``timed(operation, *args, **kwargs)``
    The same helpers, returning a :class:`TimedResult` with the system's *own*
    measured CPU and wall time of the computation, not of its start-up.

Polynomials cross this boundary as text in one exact, sympy-parsable format
(:func:`format_poly`): an expanded sum of terms, rational coefficients written
``p/q``, powers written ``**``, e.g. ``"2/3*ca**2*sb - ca + 1"``.  Inputs may be any
polynomial expression in that syntax (parentheses, products, integer powers,
division by rational constants); :func:`parse_poly` reads them exactly without
``eval``.  Inside each system the variables are renamed (``x(1)``, ``x(2)``, ...),
so any Python identifier is a valid variable name.

A system is chosen by argument (:func:`get`), never by a global switch.

Examples
--------
>>> from trigfactor.backends import parse_poly, format_poly
>>> terms = parse_poly("(ca - 1)**2 + sa**2/2", ["ca", "sa"])
>>> terms
{(2, 0): Fraction(1, 1), (1, 0): Fraction(-2, 1), (0, 0): Fraction(1, 1), (0, 2): Fraction(1, 2)}
>>> format_poly(terms, ["ca", "sa"])
'ca**2 - 2*ca + 1 + 1/2*sa**2'
>>> sorted(REFERENCE_SYSTEMS)
['macaulay2', 'singular']
"""

import importlib
from collections import namedtuple

from trigfactor.errors import TrigFactorError

__all__ = [
    "BackendError",
    "BackendUnavailableError",
    "TimedResult",
    "REFERENCE_SYSTEMS",
    "get",
    "available_systems",
    "check_variables",
    "parse_poly",
    "format_poly",
    "to_sympy",
    "multiply_terms",
    "ExternalProgram",
]

#: Names accepted by :func:`get`, mapped to their modules.
REFERENCE_SYSTEMS = {
    "singular": "trigfactor.backends.singular",
    "macaulay2": "trigfactor.backends.macaulay2",
}

DEFAULT_TIMEOUT = 60.0
"""Seconds a helper waits for a reference system unless told otherwise (``None``: no limit)."""


from trigfactor.errors import BackendError, BackendUnavailableError  # noqa: E402  (re-exported)
# the polynomial text format and the running of external programs, re-exported
from trigfactor.backends.polytext import (check_variables, format_poly, multiply_terms,  # noqa: E402
                                          parse_poly, to_sympy)
from trigfactor.backends.process import ExternalProgram  # noqa: E402


class TimedResult(namedtuple("TimedResult", ["value", "cpu", "wall"])):
    """A helper's answer with the reference system's own timing of the computation.

    Attributes
    ----------
    value : object
        What the untimed helper returns.
    cpu, wall : float
        CPU and wall-clock seconds measured *inside* the system around the
        computation alone (no start-up, parsing or printing), averaged over the
        ``repeat`` in-process repetitions.  Singular reports milliseconds, but its CPU
        clock only advances in 10 ms steps (the kernel's tick; its wall clock in 1 ms):
        time short computations with ``repeat``.
    """

    __slots__ = ()


def get(name):
    """Return the module of the reference system ``name``.

    Parameters
    ----------
    name : str
        ``"singular"`` or ``"macaulay2"``.

    Returns
    -------
    module
        The back-end module (it imports even when the program is absent; call its
        ``available()``).

    Raises
    ------
    TrigFactorError
        ``name`` is not a known system.

    Examples
    --------
    >>> get("singular").__name__
    'trigfactor.backends.singular'
    >>> get("maple")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    trigfactor.errors.TrigFactorError: ... must be one of 'macaulay2', 'singular', not 'maple'.
    """
    try:
        module = REFERENCE_SYSTEMS[name]
    except (KeyError, TypeError):
        known = ", ".join(repr(k) for k in sorted(REFERENCE_SYSTEMS))
        raise TrigFactorError(f"Argument 'name' must be one of {known}, not {name!r}.",
                              name) from None
    return importlib.import_module(module)


def available_systems():
    """Names of the reference systems installed on this machine.

    Returns
    -------
    list of str
        A sub-list of ``sorted(REFERENCE_SYSTEMS)``.

    Examples
    --------
    >>> set(available_systems()) <= set(REFERENCE_SYSTEMS)
    True
    """
    return [name for name in sorted(REFERENCE_SYSTEMS) if get(name).available()]
