"""Macaulay2 (https://macaulay2.com) as a second, independent reference system.

Same interface as :mod:`trigfactor.backends.singular`, for the operations people
compare us with in Macaulay2: ``minimalPrimes``, ``gb``, ``factor`` and ``dim``.
Each helper runs ``M2 --script /dev/stdin`` in a fresh process.  Macaulay2 takes
about 0.3 s to start, so :func:`timed` reads its own clocks (``cpuTime()`` and
``elapsedTiming``) around the computation alone.

The script works in ``QQ[x_1..x_n]`` (the caller's variables renamed in their
order) and prints each polynomial from ``listForm`` as one line
``@@P c:e1,...,en;c:e1,...,en;...`` (coefficient, then exponent vector, per
term, in Macaulay2's term order), so nothing depends on Macaulay2's pretty
printer.  Answers come back in the caller's names, as
:func:`trigfactor.backends.format_poly` writes them; with ``canonical=True``
primes are reduced monic ``GRevLex`` Gröbner bases, sorted, as in the Singular
module, so the two systems' answers compare directly.

Examples
--------
>>> import pytest
>>> from trigfactor.backends import macaulay2
>>> if not macaulay2.available(): pytest.skip("Macaulay2 is not installed")
>>> macaulay2.minimal_primes(["x*y", "x*(x - 1)"], ["x", "y"])
[['x'], ['y', 'x - 1']]
"""

from fractions import Fraction

from trigfactor.backends import DEFAULT_TIMEOUT, BackendError, TimedResult
from trigfactor.backends.polytext import check_variables, format_poly, parse_poly, parse_polys
from trigfactor.backends.process import (ExternalProgram, check_factorization, order_blocks,
                                         read_records, run_program)
from trigfactor.errors import IdealError, TrigParseError

__all__ = [
    "available",
    "version",
    "run",
    "groebner",
    "factorize",
    "minimal_primes",
    "dimension",
    "timed",
    "script",
    "ORDERS",
]

PROGRAM = "M2"
_PROGRAM = ExternalProgram(PROGRAM, r"^\s*(\d[\w.]*)", "Macaulay2",
                           "on Debian: apt-get install -y macaulay2")
FLAGS = ("--script", "/dev/stdin")

#: Order names accepted (Singular's, and trigfactor's aliases) and Macaulay2's name for each.
ORDERS = {"dp": "GRevLex", "Dp": "GLex", "lp": "Lex",
          "grevlex": "GRevLex", "deglex": "GLex", "lex": "Lex"}


def available():
    """Whether a working ``M2`` program is on ``PATH``.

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
    """Macaulay2's version, e.g. ``"1.21"``.

    Returns
    -------
    str

    Raises
    ------
    BackendUnavailableError

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Macaulay2 is not installed")
    >>> version().count(".") >= 1
    True
    """
    return _PROGRAM.version()


def run(script, timeout=DEFAULT_TIMEOUT):
    """Run a Macaulay2 script in a fresh process and return what it printed.

    Parameters
    ----------
    script : str
        Macaulay2 code (run as ``M2 --script``: no banner, stops at the first error).
    timeout : float or None, optional
        Seconds to wait; the process (and any child) is killed after.

    Returns
    -------
    str
        Standard output.

    Raises
    ------
    BackendUnavailableError
        Macaulay2 is not installed.
    TimeoutExceeded
        The script ran past ``timeout``.
    BackendError
        Macaulay2 stopped on an error (its message is in the exception).

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Macaulay2 is not installed")
    >>> run('R = QQ[x, y]; print toString((x + y)^2)')
    'x^2+2*x*y+y^2\\n'
    """
    path = _PROGRAM.require()
    code, out, err = run_program([path, *FLAGS], script + "\n", timeout, "Macaulay2")
    if code != 0:
        lines = [ln for ln in err.splitlines() if "error" in ln] or err.strip().splitlines()
        detail = lines[0].strip() if lines else f"exit status {code}"
        raise BackendError(f"Macaulay2 failed: {detail}", script)
    return out


# --------------------------------------------------------------------------- text and scripts

def _m2_text(terms, n):
    return format_poly(terms, [f"x_{i}" for i in range(1, n + 1)], power="^", spaced=False)


def _parse_list_form(payload, n):
    terms = {}
    if not payload.strip():
        return terms
    for item in payload.split(";"):
        coef, sep, exps = item.partition(":")
        try:
            key = tuple(int(e) for e in exps.split(","))
            value = Fraction(coef)
        except ValueError:
            key, value = None, None
        if not sep or key is None or len(key) != n or key in terms:
            raise BackendError(f"cannot read Macaulay2's polynomial {payload!r}", payload)
        terms[key] = value
    return terms


def _ring_order(order, n):
    """Macaulay2 ``MonomialOrder`` value for an order spec (see :func:`groebner`)."""
    blocks = order_blocks(order, n, ORDERS)
    return "{" + ", ".join(f"{ORDERS[b]} => {k}" for b, k in blocks) + "}"


_PRELUDE = r"""
tfTerm = t -> toString(t#1) | ":" | demark(",", apply(t#0, toString));
tfLine = g -> demark(";", apply(listForm g, tfTerm));
tfPut = L -> (
    L = select(L, g -> g != 0);
    print("@@IDEAL " | toString(#L));
    scan(L, g -> print("@@P " | tfLine g)));
tfMonic = L -> apply(L, g -> (1 / leadCoefficient g) * g);
tfCanon = I -> tfMonic flatten entries gens gb I;
"""


class _Job:
    def __init__(self, compute, output, read, n, order="dp", polys=(), repeat=1, setup=()):
        self.n = n
        self.read = read
        gens = ", ".join(_m2_text(p, n) for p in polys if p) or "0"
        lines = [f"tfR = QQ[x_1..x_{n}, MonomialOrder => {_ring_order(order, n)}];",
                 _PRELUDE,
                 # promote: a constant generator would otherwise be an integer, not in tfR
                 f"tfGens = apply({{{gens}}}, g -> promote(g, tfR));",
                 # a fresh ideal on every repetition: Macaulay2 caches results on the ideal
                 "tfMake = () -> ideal tfGens;",
                 *setup,
                 "tfValue = null;",
                 "tfC0 = cpuTime();",
                 f"tfE = elapsedTiming (for tfK from 1 to {int(repeat)} do tfValue = {compute});",
                 "tfC = cpuTime() - tfC0;",
                 'print("@@TIME " | toString(tfC) | " " | toString(tfE#0));',
                 *output,
                 'print "@@END";']
        self.text = "\n".join(lines) + "\n"


def _take_ideals(records, n):
    ideals, i = [], 0
    while i < len(records):
        tag, payload = records[i]
        if tag == "IDEAL":
            k = int(payload)
            block = records[i + 1:i + 1 + k]
            if len(block) != k or any(t != "P" for t, _ in block):
                raise BackendError("malformed ideal in Macaulay2's output", records)
            ideals.append([_parse_list_form(p, n) for _, p in block])
            i += k + 1
        else:
            i += 1
    return ideals


def _seconds(text):
    # Macaulay2 prints reals like ".0895104" or "1.2e-05"
    return float(text)


def _timing(records):
    for tag, payload in records:
        if tag == "TIME":
            cpu, wall = payload.split()
            return _seconds(cpu), _seconds(wall)
    raise BackendError("no timing in Macaulay2's output", records)


def _groebner_job(polys, variables, order="dp", reduced=True, repeat=1):
    names = check_variables(variables)
    n = len(names)
    _ring_order(order, n)       # validate before building anything
    output = ["tfG = flatten entries gens tfValue;",
              "tfPut(tfMonic tfG);" if reduced else "tfPut tfG;"]

    def read(records):
        (basis,) = _take_ideals(records, n)
        return [format_poly(t, names) for t in basis]

    return _Job("gb tfMake()", output, read, n, order, parse_polys(polys, names), repeat)


def _minimal_primes_job(polys, variables, canonical=True, repeat=1):
    names = check_variables(variables)
    n = len(names)
    output = ["scan(tfValue, P -> tfPut(%s));" % ("tfCanon P" if canonical else
                                                    "flatten entries gens P")]

    def read(records):
        comps = [[format_poly(t, names) for t in c] for c in _take_ideals(records, n)]
        comps = [c for c in comps if c != ["1"]]
        if canonical:
            comps.sort(key=lambda c: (len(c), c))
        return comps

    return _Job("minimalPrimes tfMake()", output, read, n, "dp", parse_polys(polys, names), repeat)


def _dimension_job(polys, variables, repeat=1):
    names = check_variables(variables)
    output = ['print("@@INT " | toString(dim tfValue));']

    def read(records):
        return int(next(p for t, p in records if t == "INT"))

    return _Job("tfMake()", output, read, len(names), "dp", parse_polys(polys, names), repeat)


def _factorize_job(poly, variables, verify=True, repeat=1):
    names = check_variables(variables)
    n = len(names)
    if isinstance(poly, (list, tuple)):
        raise TrigParseError("factorize takes one polynomial, not a sequence", poly)
    terms = parse_poly(poly, names)
    f = _m2_text(terms, n)
    output = ["scan(toList tfValue, p -> print(\"@@FACTOR \" | toString(p#1) | \" \" | "
              "tfLine(p#0)));"]

    def read(records):
        zero = (0,) * n
        constant, factors = Fraction(1), []
        for tag, payload in records:
            if tag != "FACTOR":
                continue
            mult, _, text = payload.partition(" ")
            base, k = _parse_list_form(text, n), int(mult)
            if not base or set(base) == {zero}:       # Macaulay2 lists constants as factors
                constant *= base.get(zero, Fraction(0)) ** k
            else:
                factors.append((base, k))
        if verify:
            check_factorization(constant, factors, terms, n, poly, "Macaulay2")
        return format_poly({zero: constant}, names), [(format_poly(b, names), k)
                                                      for b, k in factors]

    setup = [f"tfF = promote({f}, tfR);"]
    return _Job("factor tfF", output, read, n, "dp", (), repeat, setup=setup)


_JOBS = {
    "groebner": _groebner_job,
    "factorize": _factorize_job,
    "minimal_primes": _minimal_primes_job,
    "dimension": _dimension_job,
}


def _execute(job, timeout):
    out = run(job.text, timeout)
    records = read_records(out, "Macaulay2", job.text)
    return TimedResult(job.read(records), *_timing(records))


def _job(operation, args, kwargs):
    name = getattr(operation, "__name__", operation)
    if name not in _JOBS:
        raise IdealError(f"Argument 'operation' must be one of {', '.join(map(repr, _JOBS))}, "
                         f"not {operation!r}.", operation)
    return _JOBS[name](*args, **kwargs)


# --------------------------------------------------------------------------- public helpers

def groebner(polys, variables, order="dp", reduced=True, *, timeout=DEFAULT_TIMEOUT):
    """Gröbner basis over Q computed by Macaulay2's ``gb``.

    Parameters
    ----------
    polys : sequence of str
    variables : sequence of str
        Their order is the variable order (the first is largest).
    order : str or sequence of (str, int), optional
        ``"dp"`` (``GRevLex``, default), ``"Dp"`` (``GLex``), ``"lp"`` (``Lex``),
        the aliases ``"grevlex"``, ``"deglex"``, ``"lex"``, or blocks written as for
        :func:`trigfactor.backends.singular.groebner`.
    reduced : bool, optional
        Macaulay2's basis is always auto-reduced; True also makes it monic, which
        makes it *the* reduced Gröbner basis.
    timeout : float or None, optional

    Returns
    -------
    list of str
        In Macaulay2's order; ``["1"]`` for the unit ideal, ``[]`` for the zero ideal.

    Raises
    ------
    TrigParseError, IdealError, BackendUnavailableError, BackendError, TimeoutExceeded

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Macaulay2 is not installed")
    >>> groebner(["x**2 + y**2 - 1", "x - y"], ["x", "y"], order="lp")
    ['y**2 - 1/2', 'x - y']
    """
    return _execute(_groebner_job(polys, variables, order, reduced), timeout).value


def factorize(poly, variables, *, verify=True, timeout=DEFAULT_TIMEOUT):
    """Factorization over Q by Macaulay2's ``factor``.

    Parameters
    ----------
    poly : str
    variables : sequence of str
    verify : bool, optional
        Check exactly, in Python, that the factors multiply back to the input.
    timeout : float or None, optional

    Returns
    -------
    (str, list of (str, int))
        ``(constant, [(factor, multiplicity), ...])`` as for
        :func:`trigfactor.backends.singular.factorize` (Macaulay2's own factor order
        and normalisation; its constant factors are multiplied into ``constant``).

    Raises
    ------
    TrigParseError, VerificationError, BackendUnavailableError, BackendError, TimeoutExceeded

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Macaulay2 is not installed")
    >>> factorize("x**2/2 - x + 1/2", ["x"])
    ('1/2', [('x - 1', 2)])
    """
    return _execute(_factorize_job(poly, variables, verify), timeout).value


def minimal_primes(polys, variables, *, canonical=True, timeout=DEFAULT_TIMEOUT):
    """Minimal associated primes over Q by Macaulay2's ``minimalPrimes``.

    Parameters
    ----------
    polys : sequence of str
    variables : sequence of str
    canonical : bool, optional
        Reduced monic ``GRevLex`` bases, list sorted (by size, then text).
    timeout : float or None, optional

    Returns
    -------
    list of list of str
        ``[]`` for the unit ideal, ``[[]]`` for the zero ideal.

    Raises
    ------
    TrigParseError, BackendUnavailableError, BackendError, TimeoutExceeded

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Macaulay2 is not installed")
    >>> minimal_primes(["x*y"], ["x", "y"])
    [['x'], ['y']]
    """
    return _execute(_minimal_primes_job(polys, variables, canonical), timeout).value


def dimension(polys, variables, *, timeout=DEFAULT_TIMEOUT):
    """Krull dimension of the quotient ring (``dim``); ``-1`` for the unit ideal.

    Parameters
    ----------
    polys : sequence of str
    variables : sequence of str
    timeout : float or None, optional

    Returns
    -------
    int

    Raises
    ------
    TrigParseError, BackendUnavailableError, BackendError, TimeoutExceeded

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Macaulay2 is not installed")
    >>> dimension(["ca**2 + sa**2 - 1"], ["ca", "sa", "x"])
    2
    """
    return _execute(_dimension_job(polys, variables), timeout).value


def timed(operation, *args, repeat=1, timeout=DEFAULT_TIMEOUT, **kwargs):
    """A helper's answer with Macaulay2's own timing of the computation alone.

    CPU time is the difference of ``cpuTime()`` and wall time comes from
    ``elapsedTiming``, both read inside Macaulay2 around the computation (and the
    construction of a fresh ideal, a few microseconds): start-up (about 0.3 s),
    canonicalisation and printing are excluded.

    Parameters
    ----------
    operation : str or callable
        ``"groebner"``, ``"factorize"``, ``"minimal_primes"``, ``"dimension"`` or the
        helper itself.
    *args, **kwargs
        The helper's arguments.
    repeat : int, optional
        Repetitions inside the one process (on a fresh ideal each, so no cached
        answer is reused); the mean is reported.
    timeout : float or None, optional

    Returns
    -------
    TimedResult
        ``(value, cpu, wall)`` in seconds.

    Raises
    ------
    IdealError
        Unknown operation or ``repeat < 1``.
    TrigParseError, BackendUnavailableError, BackendError, TimeoutExceeded

    Examples
    --------
    >>> import pytest
    >>> if not available(): pytest.skip("Macaulay2 is not installed")
    >>> r = timed("minimal_primes", ["x*y"], ["x", "y"], repeat=3)
    >>> r.value, r.cpu > 0, r.wall > 0
    ([['x'], ['y']], True, True)
    """
    if not isinstance(repeat, int) or repeat < 1:
        raise IdealError(f"Argument 'repeat' must be a positive integer, not {repeat!r}.", repeat)
    result = _execute(_job(operation, args, dict(kwargs, repeat=repeat)), timeout)
    return TimedResult(result.value, result.cpu / repeat, result.wall / repeat)


def script(operation, *args, **kwargs):
    """The Macaulay2 script a helper would run.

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
    >>> print(script("minimal_primes", ["x*y"], ["x", "y"]).splitlines()[0])
    tfR = QQ[x_1..x_2, MonomialOrder => {GRevLex => 2}];
    """
    return _job(operation, args, kwargs).text
