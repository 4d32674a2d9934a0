"""Singular (https://www.singular.uni-kl.de) as an independent reference system.

Every helper builds one Singular script, runs ``Singular -q --no-warn --no-rc
--random=1`` on it (a fixed seed: the same path every run) in a fresh process
(start-up is about 20 ms, loading ``primdec.lib`` a little more), and parses the
answer back.  The script

* creates ``ring tf_r = 0, (x(1..n)), <order>;`` -- the caller's variables are
  renamed ``x(1)...x(n)`` in their given order, so any identifier is allowed --
  and sets ``short = 0`` so powers print as ``x(1)^2``, never ``x(1)2``;
* brackets the computation alone by ``timer``/``rtimer`` after
  ``system("--ticks-per-sec", 1000)`` (milliseconds of CPU / wall time; the CPU
  clock moves in 10 ms steps, the kernel's tick, so short runs need ``repeat``);
* prints every answer on lines starting with ``@@`` (``@@TIME cpu wall``,
  ``@@IDEAL k`` followed by ``k`` lines ``@@P <poly>``, ``@@CONST``, ``@@FACTOR``,
  ``@@INT``) and ends with ``@@END``.  Anything Singular reports as an error (a
  line starting with ``?``) raises :class:`~trigfactor.backends.BackendError`,
  and so does a script that stopped before ``@@END``.

Polynomials come back in Singular's own term order and are rewritten in the
caller's names by :func:`trigfactor.backends.format_poly` (``**`` powers, ``p/q``
coefficients).  Ideals are lists of generator strings; the zero ideal is ``[]``
and the unit ideal ``["1"]``.  With ``canonical=True`` (the default) each ideal in
a decomposition is replaced by its reduced, monic Gröbner basis in the ring's
order (``dp`` on the given variable order) and components are sorted, so answers
compare as plain data.

Examples
--------
>>> import pytest
>>> from trigfactor.backends import singular
>>> if not singular.available(): pytest.skip("Singular is not installed")
>>> singular.minimal_primes(["x*y", "x*(x - 1)"], ["x", "y"])
[['x'], ['y', 'x - 1']]
"""

import re

from trigfactor.backends import DEFAULT_TIMEOUT, BackendError, TimedResult
from trigfactor.backends.process import ExternalProgram, read_records, run_program
from trigfactor.backends.singular_scripts import (ORDERS, PROGRAM, _JOBS, _dimension_job,
                                                  _factorize_job, _groebner_job,
                                                  _minimal_primes_job,
                                                  _primary_decomposition_job, _timing)
from trigfactor.errors import IdealError

__all__ = [
    "available",
    "version",
    "run",
    "groebner",
    "factorize",
    "minimal_primes",
    "primary_decomposition",
    "dimension",
    "timed",
    "script",
    "ORDERS",
]

_PROGRAM = ExternalProgram(PROGRAM, r"version (\d[\w.]*)", "Singular",
                           "on Debian: apt-get install -y singular")
#: ``--random`` fixes the seed of Singular's random generator, which otherwise comes
#: from the clock (in seconds): its randomised algorithms then take the same path on
#: every run.  With the clock's seed ``minAssGTZ`` of the Appendix B ideal, 0.5-0.9 s
#: in 20 runs, once ran past the tests' 60 s timeout.
FLAGS = ("-q", "--no-warn", "--no-rc", "--random=1")

# --------------------------------------------------------------------------- running

def available():
    """Whether a working ``Singular`` program is on ``PATH``.

    Returns
    -------
    bool

    Examples
    --------
    >>> available() in (True, False)
    True
    """
    return _PROGRAM.available()


def version():
    """Singular's version, e.g. ``"4.3.1"``.

    Returns
    -------
    str

    Raises
    ------
    BackendUnavailableError
        Singular is not installed.

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Singular is not installed")
    >>> version().count(".") >= 1
    True
    """
    return _PROGRAM.version()


_ERROR_LINE = re.compile(r"^\s*\?", re.M)


def run(script, timeout=DEFAULT_TIMEOUT):
    """Run a Singular script in a fresh process and return what it printed.

    Parameters
    ----------
    script : str
        Singular commands; ``quit;`` is appended.
    timeout : float or None, optional
        Seconds to wait; the process (and any child it started) is killed after.

    Returns
    -------
    str
        Standard output.

    Raises
    ------
    BackendUnavailableError
        Singular is not installed.
    TimeoutExceeded
        The script ran past ``timeout``.
    BackendError
        Singular reported an error (it prints ``? ...`` and carries on, so any
        such line counts), wrote to standard error, or exited abnormally.

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Singular is not installed")
    >>> run('ring r = 0, (x, y), dp; short = 0; print(string((x + y)^2));')
    'x^2+2*x*y+y^2\\n'
    """
    path = _PROGRAM.require()
    code, out, err = run_program([path, *FLAGS], script + "\nquit;\n", timeout, PROGRAM)
    errors = [line.strip() for line in out.splitlines() if _ERROR_LINE.match(line)]
    if errors or code != 0 or err.strip():
        detail = "; ".join(errors) or err.strip() or f"exit status {code}"
        raise BackendError(f"{PROGRAM} failed: {detail}", script)
    return out


def _execute(job, timeout):
    out = run(job.text, timeout)
    records = read_records(out, PROGRAM, job.text)
    return TimedResult(job.read(records), *_timing(records))


# --------------------------------------------------------------------------- public helpers

def groebner(polys, variables, order="dp", reduced=True, *, algorithm="std",
             timeout=DEFAULT_TIMEOUT):
    """Gröbner basis over Q computed by Singular.

    Parameters
    ----------
    polys : sequence of str
        Generators (see :func:`trigfactor.backends.parse_poly`).
    variables : sequence of str
        Ring variables; their order is the variable order (the first is largest).
    order : str or sequence of (str, int), optional
        ``"dp"`` (degree reverse lex, default), ``"Dp"`` (degree lex), ``"lp"``
        (lex), ``"rp"``, the aliases ``"grevlex"``, ``"deglex"``, ``"lex"``, or a
        block (product) order such as ``"(dp(2),lp(2))"`` or ``[("dp", 2), ("lp", 2)]``
        whose sizes add up to the number of variables.
    reduced : bool, optional
        With True (``option(redSB)``), the reduced Gröbner basis, every element
        monic: unique for the ideal and order.  With False, Singular's standard
        basis as it comes (integer content removed).
    algorithm : {"std", "slimgb", "groebner"}, optional
        Singular's command.
    timeout : float or None, optional
        Seconds (see :func:`run`).

    Returns
    -------
    list of str
        The basis in Singular's order (increasing leading monomials).  The unit
        ideal gives ``["1"]``, the zero ideal ``[]``.

    Raises
    ------
    TrigParseError
        A generator is not a polynomial in ``variables``.
    IdealError
        ``order`` or ``algorithm`` is not one of the accepted values.
    BackendUnavailableError, BackendError, TimeoutExceeded
        See :func:`run`.

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Singular is not installed")
    >>> groebner(["x**2 + y**2 - 1", "x - y"], ["x", "y"], order="lp")
    ['y**2 - 1/2', 'x - y']
    """
    job = _groebner_job(polys, variables, order, reduced, algorithm)
    return _execute(job, timeout).value


def factorize(poly, variables, *, verify=True, timeout=DEFAULT_TIMEOUT):
    """Factorization over Q by Singular's ``factorize``.

    Parameters
    ----------
    poly : str
        The polynomial.
    variables : sequence of str
    verify : bool, optional
        Check (in Python, exactly) that ``constant * prod(f**k)`` is the input.
    timeout : float or None, optional

    Returns
    -------
    (str, list of (str, int))
        ``(constant, [(factor, multiplicity), ...])``: the factors are irreducible,
        primitive with integer coefficients, distinct, in Singular's order; the
        constant is a rational number (``"0"`` for the zero polynomial, with no
        factors).

    Raises
    ------
    TrigParseError, VerificationError, BackendUnavailableError, BackendError, TimeoutExceeded

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Singular is not installed")
    >>> factorize("3*x**3 - 3*x*y**2", ["x", "y"])
    ('-3', [('x', 1), ('-x + y', 1), ('x + y', 1)])
    >>> factorize("x**2/2 - x + 1/2", ["x"])
    ('1/2', [('x - 1', 2)])
    """
    return _execute(_factorize_job(poly, variables, verify), timeout).value


def minimal_primes(polys, variables, method="GTZ", *, canonical=True, timeout=DEFAULT_TIMEOUT):
    """Minimal associated primes over Q (``primdec.lib``).

    Parameters
    ----------
    polys : sequence of str
    variables : sequence of str
    method : {"GTZ", "Char", "SY"}, optional
        ``minAssGTZ`` (Gianni–Trager–Zacharias, default), ``minAssChar``
        (characteristic sets), or the primes of ``primdecSY`` (Shimoyama–Yokoyama)
        keeping only the minimal ones.
    canonical : bool, optional
        Give each prime as its reduced monic ``dp`` Gröbner basis and sort the list
        (by size, then text); otherwise Singular's generators and order.
    timeout : float or None, optional

    Returns
    -------
    list of list of str
        One generator list per prime; ``[]`` for the unit ideal (no component),
        ``[[]]`` for the zero ideal.

    Raises
    ------
    TrigParseError, IdealError, BackendUnavailableError, BackendError, TimeoutExceeded

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Singular is not installed")
    >>> minimal_primes(["x*y"], ["x", "y"])
    [['x'], ['y']]
    >>> minimal_primes(["c**2 + s**2 - 1", "s**2"], ["c", "s"], method="Char")
    [['s', 'c + 1'], ['s', 'c - 1']]
    """
    job = _minimal_primes_job(polys, variables, method, canonical)
    return _execute(job, timeout).value


def primary_decomposition(polys, variables, method="GTZ", *, canonical=True,
                          timeout=DEFAULT_TIMEOUT):
    """Primary decomposition over Q (``primdecGTZ`` or ``primdecSY``), embedded components included.

    Parameters
    ----------
    polys : sequence of str
    variables : sequence of str
    method : {"GTZ", "SY"}, optional
    canonical : bool, optional
        Reduced monic ``dp`` bases, pairs sorted by prime (see :func:`minimal_primes`).
    timeout : float or None, optional

    Returns
    -------
    list of (list of str, list of str)
        ``[(primary_generators, prime_generators), ...]``; ``[]`` for the unit ideal.

    Raises
    ------
    TrigParseError, IdealError, BackendUnavailableError, BackendError, TimeoutExceeded

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Singular is not installed")
    >>> primary_decomposition(["x**2", "x*y"], ["x", "y"])
    [(['x'], ['x']), (['y', 'x**2'], ['y', 'x'])]
    """
    job = _primary_decomposition_job(polys, variables, method, canonical)
    return _execute(job, timeout).value


def dimension(polys, variables, *, timeout=DEFAULT_TIMEOUT):
    """Krull dimension of the quotient ring, ``dim(std(I))``.

    Parameters
    ----------
    polys : sequence of str
    variables : sequence of str
    timeout : float or None, optional

    Returns
    -------
    int
        ``-1`` for the unit ideal.

    Raises
    ------
    TrigParseError, BackendUnavailableError, BackendError, TimeoutExceeded

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Singular is not installed")
    >>> dimension(["ca**2 + sa**2 - 1"], ["ca", "sa", "x"])
    2
    >>> dimension(["x", "x - 1"], ["x"])
    -1
    """
    return _execute(_dimension_job(polys, variables), timeout).value


def timed(operation, *args, repeat=1, timeout=DEFAULT_TIMEOUT, **kwargs):
    """Run a helper and return its answer with Singular's own timing of the computation.

    The clocks (``timer`` for CPU, ``rtimer`` for wall time, in milliseconds) are read
    inside Singular just around the computation: start-up, library loading, input
    parsing, canonicalisation and printing are excluded.

    Parameters
    ----------
    operation : str or callable
        ``"groebner"``, ``"factorize"``, ``"minimal_primes"``,
        ``"primary_decomposition"``, ``"dimension"`` or the helper itself.
    *args, **kwargs
        The helper's arguments (``timeout`` excepted).
    repeat : int, optional
        Run the computation this many times in the one process and report the
        mean: use it when one run is short, since ``timer`` advances in 10 ms steps
        and ``rtimer`` in 1 ms steps.
    timeout : float or None, optional
        For the whole script.

    Returns
    -------
    TimedResult
        ``(value, cpu, wall)``, times in seconds.

    Raises
    ------
    IdealError
        Unknown operation or ``repeat < 1``.
    TrigParseError, BackendUnavailableError, BackendError, TimeoutExceeded

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Singular is not installed")
    >>> r = timed("dimension", ["x*y"], ["x", "y"], repeat=10)
    >>> r.value, r.cpu >= 0, r.wall >= 0
    (1, True, True)
    """
    name = getattr(operation, "__name__", operation)
    if name not in _JOBS:
        raise IdealError(f"Argument 'operation' must be one of {', '.join(map(repr, _JOBS))}, "
                         f"not {operation!r}.", operation)
    if not isinstance(repeat, int) or repeat < 1:
        raise IdealError(f"Argument 'repeat' must be a positive integer, not {repeat!r}.", repeat)
    result = _execute(_JOBS[name](*args, repeat=repeat, **kwargs), timeout)
    return TimedResult(result.value, result.cpu / repeat, result.wall / repeat)


def script(operation, *args, **kwargs):
    """The Singular script a helper would run, for reading or for running by hand.

    Parameters
    ----------
    operation : str or callable
        As for :func:`timed`.
    *args, **kwargs
        The helper's arguments.

    Returns
    -------
    str

    Examples
    --------
    >>> text = script("dimension", ["x*y"], ["x", "y"])
    >>> print(text[text.index("ideal tf_I"):].splitlines()[0])
    ideal tf_I = x(1)*x(2);
    >>> "ring tf_r = 0, (x(1..2)), dp;" in text
    True
    """
    name = getattr(operation, "__name__", operation)
    if name not in _JOBS:
        raise IdealError(f"Argument 'operation' must be one of {', '.join(map(repr, _JOBS))}, "
                         f"not {operation!r}.", operation)
    return _JOBS[name](*args, **kwargs).text
