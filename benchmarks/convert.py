"""Benchmark: conversions of trig polynomials with a few hundred terms, trigfactor beside sympy.

    python benchmarks/convert.py            # full run
    python benchmarks/convert.py --quick    # fewer repetitions, sympy cut off sooner

For each input (seeded random products, 2-3 angles, with and without a
variable, a few hundred terms in the (c, s) normal form) it times, in one run:

=========================  ==============================================  =============================================
conversion                 trigfactor (flint)                              sympy route
=========================  ==============================================  =============================================
to multiple-angle form     ``fourier_terms`` (flint dict); ``to_sympy``     (c, s) form with ``c -> cos``, ``s -> sin``,
                           (the same as a sympy expression)                 then ``fu``'s ``TR8`` (products and powers to
                                                                            sums) and ``expand``
to half-tangent form       ``numerator`` (flint); ``to_half_tangent``       ``subs(c = (1-t^2)/(1+t^2), s = 2t/(1+t^2))``,
                           (sympy expression)                               ``together``, numerator, ``expand``
from text                  ``R.parse(str(p))``: multiple-angle text to      ``parse_expr``, ``expand_trig``, ``expand``,
                           the normal form                                  ``cos -> c, sin -> s``, reduction modulo
                                                                            ``s^2 + c^2 - 1`` (``reduced``)
=========================  ==============================================  =============================================

Every sympy result is checked against trigfactor's (so both sides compute the
same thing).  Times are medians of per-thread CPU time; a sympy step that runs
past its budget is reported as ``> budget``.  Machines are noisy: compare ratios
from one run, not absolute times across runs.
"""

import argparse
import random
import signal
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))   # run from a checkout

import flint  # noqa: E402
import sympy  # noqa: E402
from sympy.simplify.fu import TR8  # noqa: E402

from trigfactor import TrigRing  # noqa: E402
from trigfactor.core.half_tangent import numerator  # noqa: E402
from trigfactor.core.multiple_angle import fourier_terms  # noqa: E402

CLOCK = time.thread_time


class Budget(Exception):
    pass


def _alarm(signum, frame):
    raise Budget


def timed(fn, repeat, budget=None):
    """``(median CPU seconds, last result)`` over ``repeat`` runs; ``(None, None)`` past ``budget``."""
    runs, result = [], None
    for _ in range(repeat):
        if budget:
            signal.signal(signal.SIGALRM, _alarm)
            signal.setitimer(signal.ITIMER_REAL, budget)
        try:
            t0 = CLOCK()
            result = fn()
            runs.append(CLOCK() - t0)
        except Budget:
            return None, None
        finally:
            if budget:
                signal.setitimer(signal.ITIMER_REAL, 0)
    return statistics.median(runs), result


def fmt(seconds, budget=None):
    if seconds is None:
        return f"> {budget:g} s"
    if seconds < 1e-3:
        return f"{seconds * 1e6:.0f} us"
    if seconds < 1:
        return f"{seconds * 1e3:.2f} ms"
    return f"{seconds:.2f} s"


def make_input(n, variables, seed, factors=3, terms=4, freq=2):
    """A seeded product of random trig polynomials: a few hundred terms in (c, s) form."""
    rng = random.Random(seed)
    R = TrigRing(["a", "b", "c"][:n], variables)
    p = R.one()
    for _ in range(factors):
        dct = {}
        for _ in range(terms):
            m = tuple(rng.randint(-freq, freq) for _ in range(n))
            coef = rng.randint(-9, 9) or 1
            if variables and rng.random() < 0.5:
                coef = R.var(variables[0]) * coef
            dct[(m, rng.choice(("cos", "sin")))] = coef
        p = p * R.from_fourier(dct)
    return R, p


# -------------------------------------------------------------------------- sympy routes

def sympy_multiple_angle(R, cs):
    subs = {}
    for a, (c, s) in zip(R.angles, R.cs_pairs):
        subs[sympy.Symbol(c)] = sympy.cos(sympy.Symbol(a))
        subs[sympy.Symbol(s)] = sympy.sin(sympy.Symbol(a))
    return sympy.expand(TR8(cs.xreplace(subs)))


def sympy_half_tangent(R, cs, degrees):
    subs, ts = {}, []
    for a, (c, s) in zip(R.angles, R.cs_pairs):
        t = sympy.Symbol(f"t_{a}")
        ts.append(t)
        subs[sympy.Symbol(c)] = (1 - t ** 2) / (1 + t ** 2)
        subs[sympy.Symbol(s)] = 2 * t / (1 + t ** 2)
    num, den = sympy.fraction(sympy.together(cs.xreplace(subs)))
    # rescale to the denominator prod (1 + t^2)^d of the half-tangent form
    target = sympy.Mul(*[(1 + t ** 2) ** d for t, d in zip(ts, degrees)])
    return sympy.expand(num * sympy.cancel(target / den))


def sympy_from_text(R, text):
    names = {n: sympy.Symbol(n) for n in R.angles + R.variables}
    expr = sympy.expand(sympy.expand_trig(sympy.parse_expr(text, local_dict=names)))
    subs, circles, gens = {}, [], []
    for a, (c, s) in zip(R.angles, R.cs_pairs):
        C, S = sympy.Symbol(c), sympy.Symbol(s)
        subs[sympy.cos(names[a])] = C
        subs[sympy.sin(names[a])] = S
        circles.append(S ** 2 + C ** 2 - 1)
        gens += [S, C]
    gens += [names[v] for v in R.variables]
    poly = sympy.expand(expr.xreplace(subs))
    return sympy.reduced(poly, circles, *gens, order="lex")[1]


# -------------------------------------------------------------------------- main

def run_case(label, R, p, repeat, budget):
    cs = p.to_cs()
    text = str(p)
    fresh = lambda: R._element(p._poly)          # noqa: E731 -- no cached multiple-angle terms
    terms_cs = len(p.poly.monoms())
    N, d = numerator(p)
    print(f"{label}: {terms_cs} terms in (c, s) form, {len(p.fourier())} multiple-angle terms, "
          f"numerator {len(N.monoms())} terms, trig degrees {p.degrees()}")

    rows = []
    ours_ma, _ = timed(lambda: fourier_terms(fresh()), repeat)
    ours_ma_sympy, _ = timed(lambda: fresh().to_sympy(), repeat)
    theirs, expr = timed(lambda: sympy_multiple_angle(R, cs), min(repeat, 3), budget)
    if expr is not None:
        assert R.parse(expr) == p
    rows.append(("to multiple-angle form", ours_ma, ours_ma_sympy, theirs))

    ours_ht, _ = timed(lambda: numerator(fresh()), repeat)
    ours_ht_sympy, h = timed(lambda: fresh().to_half_tangent(), repeat)
    theirs, expr = timed(lambda: sympy_half_tangent(R, cs, d), min(repeat, 3), budget)
    if expr is not None:
        assert sympy.expand(expr - h.numerator) == 0
    rows.append(("to half-tangent form", ours_ht, ours_ht_sympy, theirs))

    ours_txt, q = timed(lambda: R.parse(text), max(1, repeat // 5))
    assert q == p
    theirs, expr = timed(lambda: sympy_from_text(R, text), 1, budget)
    if expr is not None:
        assert R.from_cs(expr) == p
    rows.append(("from multiple-angle text", ours_txt, None, theirs))

    print(f"  {'conversion':26}{'trigfactor':>12}{'(sympy out)':>13}{'sympy route':>14}"
          f"{'sympy / ours':>14}")
    for name, ours, ours_sympy, theirs in rows:
        ratio = f"{theirs / ours:.0f}x" if theirs is not None else f"> {budget / ours:.0f}x"
        extra = fmt(ours_sympy) if ours_sympy is not None else ""
        print(f"  {name:26}{fmt(ours):>12}{extra:>13}{fmt(theirs, budget):>14}{ratio:>14}")
    print()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions, 30 s sympy budget")
    args = parser.parse_args(argv)
    repeat = 5 if args.quick else 21
    budget = 30.0 if args.quick else 120.0
    print(f"python-flint {flint.__version__}, sympy {sympy.__version__}; CPU time (thread_time); "
          f"sympy budget {budget:g} s per step\n")
    cases = [
        ("2 angles", *make_input(2, (), seed=1, factors=3, terms=4, freq=2)),
        ("2 angles, variable L", *make_input(2, ("L",), seed=2, factors=3, terms=4, freq=2)),
        ("3 angles", *make_input(3, (), seed=3, factors=2, terms=4, freq=2)),
        ("3 angles, variable L (larger)", *make_input(3, ("L",), seed=4, factors=3, terms=3, freq=2)),
    ]
    for label, R, p in cases:
        run_case(label, R, p, repeat, budget)


if __name__ == "__main__":
    main()
