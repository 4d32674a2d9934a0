"""Singular scripts: the text of each job and the parsing of its answer.

:mod:`trigfactor.backends.singular` runs them.  A job (:class:`_Job`) is the script
text and the function that reads its ``@@`` records; the caller's variables are
``x(1)...x(n)`` in the ring, and polynomials come back through :func:`_parse_singular`
exactly (no ``eval``).
"""

import re
from fractions import Fraction

from trigfactor.backends.polytext import check_variables, format_poly, parse_poly, parse_polys
from trigfactor.backends.process import check_factorization, order_blocks
from trigfactor.errors import BackendError, IdealError, TrigParseError

PROGRAM = "Singular"

__all__ = ["ORDERS"]

#: Global orders accepted in an order spec, Singular's names first; the aliases are
#: the names :class:`trigfactor.groebner.bases.MonomialOrder` uses.
ORDERS = {"dp": "dp", "Dp": "Dp", "lp": "lp", "rp": "rp",
          "grevlex": "dp", "deglex": "Dp", "lex": "lp"}

_MINIMAL_PRIMES = {"GTZ": "minAssGTZ", "Char": "minAssChar", "SY": "primdecSY"}
_PRIMARY = {"GTZ": "primdecGTZ", "SY": "primdecSY"}
_GB_ALGORITHMS = ("std", "slimgb", "groebner")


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
    blocks = order_blocks(order, n, ORDERS)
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
                polys=parse_polys(polys, names), repeat=repeat)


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
                polys=parse_polys(polys, names), repeat=repeat)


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
                polys=parse_polys(polys, names), repeat=repeat)


def _dimension_job(polys, variables, repeat=1):
    names = check_variables(variables)
    setup = ["int tf_d;"]
    compute = ["  tf_d = dim(std(tf_I));"]
    output = ['print("@@INT " + string(tf_d));']

    def read(records):
        return int(next(p for t, p in records if t == "INT"))

    return _Job((setup, compute, output), read, len(names), polys=parse_polys(polys, names),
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
            check_factorization(c, factors, terms, n, poly, PROGRAM)
        return format_poly({zero: c}, names), [(format_poly(f, names), k) for f, k in factors]

    return _Job((setup, compute, output), read, n, repeat=repeat)


_JOBS = {
    "groebner": _groebner_job,
    "factorize": _factorize_job,
    "minimal_primes": _minimal_primes_job,
    "primary_decomposition": _primary_decomposition_job,
    "dimension": _dimension_job,
}
