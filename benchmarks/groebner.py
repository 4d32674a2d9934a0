"""Reduced Gröbner bases: trigfactor vs Singular ``std`` vs ``sympy.groebner``, one run.

Usage::

    python benchmarks/groebner.py [--repeat 3] [--timeout 60] [--quick] [--decompose]

``--decompose`` adds the workload the decomposition engine puts on the Gröbner
engine: ``minimal_primes`` of the paper's Eq. (1) (hundreds of small bases),
with and without verification, ours only (CPU time, median).

Each case is timed on our side in this process (median wall time of ``repeat``
runs after a warm-up), on Singular's side by Singular's own ``rtimer`` around the
computation alone (start-up excluded), and for sympy in a child process (import
excluded) killed after ``timeout`` seconds.  All three answers are compared.
Machines are noisy (and shared): compare ratios from one run, not absolute times
across runs.
"""

import argparse
import json
import shutil
import statistics
import subprocess
import sys
import textwrap
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))   # run from a checkout

import flint  # noqa: E402

from trigfactor.groebner.bases import MonomialOrder, groebner  # noqa: E402

SINGULAR = shutil.which("Singular")


def katsura(n):
    names = tuple(f"x{i}" for i in range(n + 1))
    ctx = flint.fmpq_mpoly_ctx.get(names, "degrevlex")
    X = ctx.gens()
    zero = ctx.from_dict({})

    def u(i):
        return X[abs(i)] if abs(i) <= n else zero

    polys = [sum((u(i) for i in range(-n, n + 1)), zero) - 1]
    for m in range(n):
        polys.append(sum((u(k) * u(m - k) for k in range(-n, n + 1)), zero) - u(m))
    return ctx, polys


def cyclic(n):
    names = tuple(f"z{i}" for i in range(n))
    ctx = flint.fmpq_mpoly_ctx.get(names, "degrevlex")
    X = ctx.gens()
    polys = []
    for d in range(1, n):
        s = ctx.from_dict({})
        for i in range(n):
            t = ctx.constant(1)
            for k in range(d):
                t *= X[(i + k) % n]
            s += t
        polys.append(s)
    prod = ctx.constant(1)
    for x in X:
        prod *= x
    return ctx, polys + [prod - 1]


def fourbar_chain():
    """Two coupled four-bar loops on the unit circles of five angles (1 dof)."""
    names = ("s1", "c1", "s2", "c2", "s3", "c3", "s4", "c4", "s5", "c5")
    ctx = flint.fmpq_mpoly_ctx.get(names, "degrevlex")
    s1, c1, s2, c2, s3, c3, s4, c4, s5, c5 = ctx.gens()
    return ctx, [s1**2 + c1**2 - 1, s2**2 + c2**2 - 1, s3**2 + c3**2 - 1,
                 s4**2 + c4**2 - 1, s5**2 + c5**2 - 1,
                 2 * c1 + 3 * c2 - 3 * c3 - 1, 2 * s1 + 3 * s2 - 3 * s3,
                 c2 + 2 * c4 - 2 * c5 - 1, s2 + 2 * s4 - 2 * s5]


def _singular_ordering(order):
    code = {"lex": "lp", "deglex": "Dp", "grevlex": "dp"}
    if len(order.blocks) == 1:
        return code[order.blocks[0][0]]
    return "(" + ",".join(f"{code[k]}({len(v)})" for k, v in order.blocks) + ")"


def _text(p):
    return str(p).replace("**", "^")


def time_singular(polys, order, command, repeat, timeout):
    """Median milliseconds of Singular's ``command`` by its own clock, and the
    basis size; ``(None, note)`` when Singular is missing or too slow."""
    if SINGULAR is None:
        return None, "Singular not installed"
    script = textwrap.dedent(f"""\
        system("--ticks-per-sec", 1000000);
        ring r=0,({','.join(order.variables)}),{_singular_ordering(order)};
        option(redSB); option(redTail);
        ideal i = {','.join(_text(p) for p in polys)};
        int k; int t; ideal g;
        for (k = 1; k <= {repeat}; k++) {{ t = rtimer; g = {command}(i); print(rtimer - t); }}
        print("size " + string(size(g)));
        quit;
        """)
    try:
        out = subprocess.run([SINGULAR, "-q", "--no-rc"], input=script, capture_output=True,
                             text=True, timeout=timeout * repeat).stdout.split()
    except subprocess.TimeoutExpired:
        return None, f"> {timeout} s"
    times = [int(x) / 1e6 for x in out[:repeat]]
    return statistics.median(times), int(out[-1])


_SYMPY_CHILD = """
import sys, json, time, sympy
data = json.loads(sys.stdin.read())
gens = sympy.symbols(data["gens"])
env = dict(zip(data["gens"], gens))
polys = [sympy.sympify(p, locals=env) for p in data["polys"]]
t = time.perf_counter()
G = sympy.groebner(polys, *gens, order=data["order"])
print(time.perf_counter() - t, len(G.exprs))
"""


def time_sympy(polys, order, timeout):
    """Seconds of ``sympy.groebner`` (one run, in a child process), or a note."""
    if len(order.blocks) != 1:
        return None, "no block orders"
    kind, gens = order.blocks[0]
    data = {"gens": list(gens), "order": {"grevlex": "grevlex", "lex": "lex",
                                          "deglex": "grlex"}[kind],
            "polys": [str(p) for p in polys]}
    try:
        out = subprocess.run([sys.executable, "-c", _SYMPY_CHILD], input=json.dumps(data),
                             capture_output=True, text=True, timeout=timeout).stdout.split()
    except subprocess.TimeoutExpired:
        return None, f"> {timeout} s"
    return float(out[0]), int(out[1])


def time_ours(polys, order, repeat):
    groebner(polys, order)
    runs = []
    for _ in range(repeat):
        t = time.perf_counter()
        basis = groebner(polys, order)
        runs.append(time.perf_counter() - t)
    return statistics.median(runs), len(basis)


def cases(quick):
    k5, k6, k7, c5, fb = katsura(5), katsura(6), katsura(7), cyclic(5), fourbar_chain()
    grev = lambda c: MonomialOrder.grevlex(c[0].names())  # noqa: E731
    out = [("katsura5 grevlex", k5, grev(k5), "std"),
           ("katsura6 grevlex", k6, grev(k6), "std"),
           ("cyclic5 grevlex", c5, grev(c5), "std"),
           ("fourbar chain grevlex", fb, grev(fb), "std"),
           ("fourbar chain elim (s3,c3,s4,c4,s5,c5)", fb,
            MonomialOrder.block([fb[0].names()[4:], fb[0].names()[:4]]), "std"),
           ("katsura5 lex (FGLM)", k5, MonomialOrder.lex(k5[0].names()), "stdfglm"),
           ("cyclic5 lex (FGLM)", c5, MonomialOrder.lex(c5[0].names()), "stdfglm")]
    if not quick:
        out.insert(2, ("katsura7 grevlex", k7, grev(k7), "std"))
    return out


def _fmt(seconds, note=""):
    return f"{seconds * 1e3:10.1f} ms" if seconds is not None else f"{note:>13}"


def _ratio(ours, other):
    return f"{other / ours:8.2f}x" if other is not None and ours else "        -"


def time_decomposition(repeat):
    """Median CPU seconds of ``minimal_primes`` on Eq. (1) (a=45, 75, L1=25), with
    and without verification, and the number and CPU time of its Gröbner calls."""
    import trigfactor.groebner.bases as engine
    from benchmarks.decompose import eq1
    from trigfactor.decompose.dispatch import minimal_primes

    ctx, polys, circles = eq1(45, 75, 25)
    out = {}
    for verify in (True, False):
        minimal_primes(polys, circles, verify=verify)
        runs = []
        for _ in range(repeat):
            t = time.process_time()
            minimal_primes(polys, circles, verify=verify)
            runs.append(time.process_time() - t)
        out[verify] = statistics.median(runs)
    # Count the calls by wrapping the engine's entry point where callers look it up.
    calls, spent, inner = [0], [0.0], [False]

    def counted(*args, **kwargs):
        if inner[0]:
            return original(*args, **kwargs)
        inner[0] = True
        t = time.process_time()
        try:
            return original(*args, **kwargs)
        finally:
            spent[0] += time.process_time() - t
            calls[0] += 1
            inner[0] = False

    original = engine.groebner
    holders = [m for m in list(sys.modules.values())
               if getattr(m, "groebner", None) is original and m.__name__.startswith("trigfactor")]
    for m in holders:
        m.groebner = counted
    try:
        minimal_primes(polys, circles)
    finally:
        for m in holders:
            m.groebner = original
    return out[True], out[False], calls[0], spent[0]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--quick", action="store_true", help="skip katsura7")
    ap.add_argument("--decompose", action="store_true",
                    help="also time the decomposition workload (Eq. (1), ours only)")
    args = ap.parse_args(argv)
    print(f"{'case':40} {'ours':>13} {'Singular':>13} {'sympy':>13} "
          f"{'Sing/ours':>9} {'sympy/ours':>10}  sizes")
    for name, (ctx, polys), order, command in cases(args.quick):
        ours, n_ours = time_ours(polys, order, args.repeat)
        sing, n_sing = time_singular(polys, order, command, args.repeat, args.timeout)
        symp, n_sym = time_sympy(polys, order, args.timeout)
        sizes = f"{n_ours}/{n_sing if sing is not None else '-'}/{n_sym if symp is not None else '-'}"
        print(f"{name:40} {_fmt(ours)} {_fmt(sing, n_sing)} {_fmt(symp, n_sym)} "
              f"{_ratio(ours, sing):>9} {_ratio(ours, symp):>10}  {sizes}", flush=True)
    print("ratios > 1: ours faster; Singular timed by its own rtimer, sympy in a child process")
    if args.decompose:
        verified, search, ncalls, spent = time_decomposition(args.repeat)
        print(f"Eq. (1) minimal_primes: verified {verified * 1e3:.0f} ms, search only "
              f"{search * 1e3:.0f} ms (CPU, median of {args.repeat}); one verified run made "
              f"{ncalls} groebner() calls taking {spent * 1e3:.0f} ms")


if __name__ == "__main__":
    main()
