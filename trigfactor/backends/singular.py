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
from fractions import Fraction

from trigfactor.backends import (DEFAULT_TIMEOUT, BackendError, ExternalProgram, TimedResult,
                                 _check_factorization, _order_blocks, _polys, _read_records,
                                 _run_program, check_variables, format_poly, parse_poly)
from trigfactor.errors import IdealError, TrigParseError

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

PROGRAM = "Singular"
_PROGRAM = ExternalProgram(PROGRAM, r"version (\d[\w.]*)", "Singular",
                           "on Debian: apt-get install -y singular")
#: ``--random`` fixes the seed of Singular's random generator, which otherwise comes
#: from the clock (in seconds): its randomised algorithms then take the same path on
#: every run.  With the clock's seed ``minAssGTZ`` of the Appendix B ideal, 0.5-0.9 s
#: in 20 runs, once ran past the tests' 60 s timeout.
FLAGS = ("-q", "--no-warn", "--no-rc", "--random=1")

#: Global orders accepted in an order spec, Singular's names first; the aliases are
#: the names :class:`trigfactor.groebner.bases.MonomialOrder` uses.
ORDERS = {"dp": "dp", "Dp": "Dp", "lp": "lp", "rp": "rp",
          "grevlex": "dp", "deglex": "Dp", "lex": "lp"}

_MINIMAL_PRIMES = {"GTZ": "minAssGTZ", "Char": "minAssChar", "SY": "primdecSY"}
_PRIMARY = {"GTZ": "primdecGTZ", "SY": "primdecSY"}
_GB_ALGORITHMS = ("std", "slimgb", "groebner")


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
    code, out, err = _run_program([path, *FLAGS], script + "\nquit;\n", timeout, PROGRAM)
    errors = [line.strip() for line in out.splitlines() if _ERROR_LINE.match(line)]
    if errors or code != 0 or err.strip():
        detail = "; ".join(errors) or err.strip() or f"exit status {code}"
        raise BackendError(f"{PROGRAM} failed: {detail}", script)
    return out


# --------------------------------------------------------------------------- text

def _singular_text(terms, n):
    return format_poly(terms, [f"x({i})" for i in range(1, n + 1)], power="^", spaced=False)


_FACTOR = re.compile(r"x\((\d+)\)(?:\^(\d+))?\Z")
_NUMBER = re.compile(r"\d+(?:/\d+)?\Z")
_SPLIT = re.compile(r"(?=[+-])")


def _parse_singular(text, n):
    """Terms of one polynomial printed by Singular with ``short = 0`` in ``x(1..n)``."""
    text = text.strip()
    if text == "0":
        return {}
    terms = {}
    for chunk in _SPLIT.split(text):
        if not chunk:
            continue
        sign = -1 if chunk[0] == "-" else 1
        body = chunk[1:] if chunk[0] in "+-" else chunk
        coef = Fraction(sign)
        exps = [0] * n
        for k, factor in enumerate(body.split("*")):
            if k == 0 and _NUMBER.match(factor):
                coef *= Fraction(factor)
                continue
            m = _FACTOR.match(factor)
            if not m or not 1 <= int(m.group(1)) <= n:
                raise BackendError(f"cannot read Singular's polynomial {text!r}", text)
            exps[int(m.group(1)) - 1] += int(m.group(2) or 1)
        key = tuple(exps)
        if key in terms:
            raise BackendError(f"Singular printed a term twice in {text!r}", text)
        terms[key] = coef
    return terms


# --------------------------------------------------------------------------- scripts

def _ring_order(order, n):
    """Singular ring-order text for an order spec (see :func:`groebner`)."""
    blocks = _order_blocks(order, n, ORDERS)
    if len(blocks) == 1:
        return ORDERS[blocks[0][0]]
    return "(" + ",".join(f"{ORDERS[b]}({k})" for b, k in blocks) + ")"


_PROCS = r"""
proc tf_put(string tag, ideal J)
{
  int tf_i; int tf_n = 0;
  for (tf_i = 1; tf_i <= ncols(J); tf_i++) { if (J[tf_i] != 0) { tf_n++; } }
  print("@@" + tag + " " + string(tf_n));
  for (tf_i = 1; tf_i <= ncols(J); tf_i++)
  {
    if (J[tf_i] != 0) { print("@@P " + string(J[tf_i])); }
  }
}
proc tf_canon(ideal J)
{
  return(simplify(std(J), 1 + 2));
}
proc tf_minimal(list P)
{
  int tf_i; int tf_j; int tf_keep; list tf_S; list tf_M;
  for (tf_i = 1; tf_i <= size(P); tf_i++) { tf_S[tf_i] = std(P[tf_i]); }
  for (tf_i = 1; tf_i <= size(P); tf_i++)
  {
    tf_keep = 1;
    for (tf_j = 1; tf_j <= size(P); tf_j++)
    {
      if (tf_j != tf_i)
      {
        if (size(reduce(tf_S[tf_j], tf_S[tf_i])) == 0)
        {
          if (size(reduce(tf_S[tf_i], tf_S[tf_j])) != 0 or tf_j < tf_i) { tf_keep = 0; }
        }
      }
    }
    if (tf_keep) { tf_M[size(tf_M) + 1] = P[tf_i]; }
  }
  return(tf_M);
}
"""


class _Job:
    """A script and the function reading its ``@@`` records."""

    def __init__(self, body, read, n, libs=(), order="dp", polys=(), repeat=1):
        self.n = n
        self.read = read
        self.text = _script(body, n, libs, order, polys, repeat)


def _script(body, n, libs, order, polys, repeat):
    setup, compute, output = body
    lines = [f'LIB "{lib}";' for lib in libs]
    lines += ['system("--ticks-per-sec", 1000);',
              f"ring tf_r = 0, (x(1..{n})), {order};",
              "short = 0;",
              _PROCS,
              "int tf_c; int tf_i;"]
    gens = ",\n  ".join(_singular_text(p, n) for p in polys if p) or "0"
    lines.append(f"ideal tf_I = {gens};")
    lines += setup
    lines += ["int tf_t0 = timer; int tf_w0 = rtimer; int tf_k;",
              f"for (tf_k = 1; tf_k <= {int(repeat)}; tf_k++)", "{", *compute, "}",
              "int tf_t = timer - tf_t0; int tf_w = rtimer - tf_w0;",
              'print("@@TIME " + string(tf_t) + " " + string(tf_w));']
    lines += output
    lines.append('print("@@END");')
    return "\n".join(lines) + "\n"


def _take_ideals(records, n):
    """All ``@@IDEAL`` blocks, in order, as lists of term dicts."""
    ideals, i = [], 0
    while i < len(records):
        tag, payload = records[i]
        if tag == "IDEAL":
            k = int(payload)
            block = records[i + 1:i + 1 + k]
            if len(block) != k or any(t != "P" for t, _ in block):
                raise BackendError("malformed ideal in Singular's output", records)
            ideals.append([_parse_singular(p, n) for _, p in block])
            i += k + 1
        else:
            i += 1
    return ideals


def _strings(ideal, variables):
    return [format_poly(t, variables) for t in ideal]


def _timing(records):
    for tag, payload in records:
        if tag == "TIME":
            cpu, wall = payload.split()
            return int(cpu) / 1000.0, int(wall) / 1000.0
    raise BackendError("no timing in Singular's output", records)


def _check_method(method, table):
    if method not in table:
        raise IdealError(f"Argument 'method' must be one of "
                         f"{', '.join(map(repr, table))}, not {method!r}.", method)
    return table[method]


# --------------------------------------------------------------------------- jobs

def _groebner_job(polys, variables, order="dp", reduced=True, algorithm="std", repeat=1):
    names = check_variables(variables)
    n = len(names)
    ring_order = _ring_order(order, n)
    if algorithm not in _GB_ALGORITHMS:
        raise IdealError(f"Argument 'algorithm' must be one of "
                         f"{', '.join(map(repr, _GB_ALGORITHMS))}, not {algorithm!r}.", algorithm)
    setup = ["option(redSB);" if reduced else "option(noredSB);", "ideal tf_G;"]
    compute = [f"  tf_G = {algorithm}(tf_I);"]
    output = [f"tf_G = simplify(tf_G, {1 + 2 if reduced else 2});", 'tf_put("IDEAL", tf_G);']

    def read(records):
        (basis,) = _take_ideals(records, n)
        return _strings(basis, names)

    return _Job((setup, compute, output), read, n, order=ring_order,
                polys=_polys(polys, names), repeat=repeat)


def _decomposition_output(canonical, primary):
    lines = ["option(redSB);", 'print("@@COUNT " + string(size(tf_L)));',
             "for (tf_c = 1; tf_c <= size(tf_L); tf_c++)", "{"]
    if primary:
        for part in (1, 2):
            ideal = f"tf_canon(tf_L[tf_c][{part}])" if canonical else f"tf_L[tf_c][{part}]"
            lines.append(f'  tf_put("IDEAL", {ideal});')
    else:
        ideal = "tf_canon(tf_L[tf_c])" if canonical else "tf_L[tf_c]"
        lines.append(f'  tf_put("IDEAL", {ideal});')
    lines.append("}")
    return lines


def _is_unit(strings):
    return len(strings) == 1 and strings[0] == "1"


def _minimal_primes_job(polys, variables, method="GTZ", canonical=True, repeat=1):
    names = check_variables(variables)
    n = len(names)
    proc = _check_method(method, _MINIMAL_PRIMES)
    if method == "SY":
        compute = ["  tf_L = primdecSY(tf_I); tf_P = list();",
                   "  for (tf_c = 1; tf_c <= size(tf_L); tf_c++) { tf_P[tf_c] = tf_L[tf_c][2]; }",
                   "  tf_L = tf_minimal(tf_P);"]
        setup = ["list tf_L; list tf_P;"]
    else:
        compute = [f"  tf_L = {proc}(tf_I);"]
        setup = ["list tf_L;"]
    output = _decomposition_output(canonical, primary=False)

    def read(records):
        comps = [_strings(c, names) for c in _take_ideals(records, n)]
        comps = [c for c in comps if not _is_unit(c)]
        if canonical:
            comps.sort(key=lambda c: (len(c), c))
        return comps

    return _Job((setup, compute, output), read, n, libs=("primdec.lib",),
                polys=_polys(polys, names), repeat=repeat)


def _primary_decomposition_job(polys, variables, method="GTZ", canonical=True, repeat=1):
    names = check_variables(variables)
    n = len(names)
    proc = _check_method(method, _PRIMARY)
    setup = ["list tf_L;"]
    compute = [f"  tf_L = {proc}(tf_I);"]
    output = _decomposition_output(canonical, primary=True)

    def read(records):
        ideals = [_strings(c, names) for c in _take_ideals(records, n)]
        pairs = [(ideals[i], ideals[i + 1]) for i in range(0, len(ideals), 2)]
        pairs = [(q, p) for q, p in pairs if not _is_unit(p)]
        if canonical:
            pairs.sort(key=lambda qp: (len(qp[1]), qp[1], len(qp[0]), qp[0]))
        return pairs

    return _Job((setup, compute, output), read, n, libs=("primdec.lib",),
                polys=_polys(polys, names), repeat=repeat)


def _dimension_job(polys, variables, repeat=1):
    names = check_variables(variables)
    setup = ["int tf_d;"]
    compute = ["  tf_d = dim(std(tf_I));"]
    output = ['print("@@INT " + string(tf_d));']

    def read(records):
        return int(next(p for t, p in records if t == "INT"))

    return _Job((setup, compute, output), read, len(names), polys=_polys(polys, names),
                repeat=repeat)


def _factorize_job(poly, variables, verify=True, repeat=1):
    names = check_variables(variables)
    n = len(names)
    if isinstance(poly, (list, tuple)):
        raise TrigParseError("factorize takes one polynomial, not a sequence", poly)
    terms = parse_poly(poly, names)
    setup = [f"poly tf_f = {_singular_text(terms, n)};", "list tf_F;"]
    compute = ["  tf_F = factorize(tf_f);"]
    output = ['print("@@CONST " + string(tf_F[1][1]));',
              "for (tf_i = 2; tf_i <= ncols(tf_F[1]); tf_i++)",
              '{ print("@@FACTOR " + string(tf_F[2][tf_i]) + " " + string(tf_F[1][tf_i])); }']

    def read(records):
        const, factors = None, []
        for tag, payload in records:
            if tag == "CONST":
                const = _parse_singular(payload, n)
            elif tag == "FACTOR":
                mult, _, text = payload.partition(" ")
                factors.append((_parse_singular(text, n), int(mult)))
        zero = (0,) * n
        if const is None or any(m != zero for m in const):
            raise BackendError("Singular's factorization has no constant first", records)
        c = const.get(zero, Fraction(0))
        if verify:
            _check_factorization(c, factors, terms, n, poly, PROGRAM)
        return format_poly({zero: c}, names), [(format_poly(f, names), k) for f, k in factors]

    return _Job((setup, compute, output), read, n, repeat=repeat)


_JOBS = {
    "groebner": _groebner_job,
    "factorize": _factorize_job,
    "minimal_primes": _minimal_primes_job,
    "primary_decomposition": _primary_decomposition_job,
    "dimension": _dimension_job,
}


def _execute(job, timeout):
    out = run(job.text, timeout)
    records = _read_records(out, PROGRAM, job.text)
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
