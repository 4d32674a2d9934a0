"""Benchmark: trigfactor.factoring.factorization beside raw FLINT, the sympy route and Singular, in one run.

    python benchmarks/factor.py            # full run (a few minutes)
    python benchmarks/factor.py --quick    # fewer repetitions, smaller scaling table

Part 1, the paper's Appendix B polynomial g (Eq. (8)):

* ``factor(g)``: trigfactor, conversion to the half-tangent numerator, FLINT's
  factorization, conversion of the factors back to multiple-angle form,
  normalisation and the exact verification of the product;
* the raw python-flint ``factor()`` of the same numerator (``fmpq_mpoly`` and
  ``fmpz_mpoly``): the floor any trig factorization through FLINT pays;
* the sympy route a sympy user would take from the same ``g``: substitute
  ``c = (1 - t^2)/(1 + t^2)``, ``s = 2t/(1 + t^2)`` into its ``(c, s)`` form,
  ``together``, take the numerator, make it a ``Poly`` in the ``t`` and
  ``factor_list`` it.  ``Poly`` expands faster than ``expand`` (which the
  first version of this benchmark used) and ``factor_list`` skips rebuilding
  an expression, so this is the fastest of the plain routes tried
  (``expand`` + ``factor_list``, ``factor_list(num, *t)``, ``sympy.factor`` of
  the rational function).  It is timed two ways: with sympy's cache cleared
  before every run, the cost of factoring ``g`` once -- the honest comparison,
  since ``factor(g)`` keeps no results between calls either -- and repeated
  on the same ``g`` with the cache warm, where sympy's cache hands back the
  substitution, ``together`` and expansion of the previous run;
* Singular's ``factorize`` of the numerator and ``minAssGTZ`` of
  ``J = <f, ca^2 + sa^2 - 1, cb^2 + sb^2 - 1>`` (the paper's Maple route), timed by
  Singular's own clock around the computation alone (``trigfactor.backends``).

Our side and the raw FLINT call are timed interleaved (one call of each per round,
medians of per-thread CPU time), so machine load hits both alike; Singular's CPU
clock is read inside Singular (repetitions inside one process for short runs).
Targets (issue 3): factor(g) within 2x of raw FLINT, >= 50x faster than the sympy
route, >= 100x faster than Singular's minAssGTZ(J); the sympy ratio is shown for
both timings of the route.

Part 2, a scaling table over the number of angles (2-5) and the trig degree
(1-8): products of two random sparse trig polynomials (seeded) of total trig
degree d, times ``cos(theta_1) - cos(theta_2)`` (which brings half-angle factors).
Cells whose numerator grows past a size budget are skipped and marked.

Machines are noisy: compare ratios from one run, not absolute times across runs.
"""

import argparse
import random
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))   # run from a checkout

import flint  # noqa: E402
import sympy  # noqa: E402

from trigfactor import TrigRing, factor  # noqa: E402
from trigfactor.core.half_tangent import numerator  # noqa: E402

CLOCK = time.thread_time

APPENDIX_B_G = ("72900*cos(phi_a)**4 - 5940*cos(phi_a)**3*cos(psi_a) - 215280*cos(phi_a)**2*cos(psi_a)**2"
                " - 5940*cos(phi_a)*cos(psi_a)**3 + 72900*cos(psi_a)**4 + 63661*cos(phi_a)**2"
                " + 12122*cos(phi_a)*cos(psi_a) + 63661*cos(psi_a)**2 - 57600")
APPENDIX_B_F = ("72900*ca**4 - 5940*ca**3*cb - 215280*ca**2*cb**2 - 5940*ca*cb**3 + 72900*cb**4"
                " + 63661*ca**2 + 12122*ca*cb + 63661*cb**2 - 57600")


def fmt(seconds):
    if seconds is None:
        return "-"
    if seconds < 1e-3:
        return f"{seconds * 1e6:.0f} us"
    if seconds < 1:
        return f"{seconds * 1e3:.2f} ms"
    return f"{seconds:.2f} s"


def interleaved(fns, rounds, warmup=20):
    """Median CPU seconds of each callable, calling them in turn ``rounds`` times."""
    for _ in range(warmup):
        for f in fns.values():
            f()
    runs = {k: [] for k in fns}
    for _ in range(rounds):
        for k, f in fns.items():
            t0 = CLOCK()
            f()
            runs[k].append(CLOCK() - t0)
    return {k: statistics.median(v) for k, v in runs.items()}


def median_of(f, repeat):
    runs = []
    for _ in range(repeat):
        t0 = CLOCK()
        f()
        runs.append(CLOCK() - t0)
    return statistics.median(runs)


def integer_numerator(N):
    zctx = flint.fmpz_mpoly_ctx.get(N.context().names(), "lex")
    return zctx.from_dict({e: int(c) for e, c in N.to_dict().items()})


def sympy_route(g_cs, names):
    """c = (1 - t^2)/(1 + t^2), s = 2t/(1 + t^2), together, numerator, Poly, factor_list.

    ``names`` lists ``(c, s, t)`` per angle.
    """
    subs, ts = {}, []
    for c, s, t in names:
        t = sympy.Symbol(t)
        subs[sympy.Symbol(c)] = (1 - t ** 2) / (1 + t ** 2)
        subs[sympy.Symbol(s)] = 2 * t / (1 + t ** 2)
        ts.append(t)
    num, _ = sympy.fraction(sympy.together(g_cs.subs(subs)))
    return sympy.factor_list(sympy.Poly(num, *ts))


def median_cold(f, repeat):
    """Median CPU seconds of ``f`` with sympy's cache cleared before each run (not timed)."""
    from sympy.core.cache import clear_cache
    runs = []
    for _ in range(repeat):
        clear_cache()
        t0 = CLOCK()
        f()
        runs.append(CLOCK() - t0)
    return statistics.median(runs)


def singular_times(numer_text, tnames, quick):
    """Singular's own CPU time of factorize(numerator) and minAssGTZ(J), or notes."""
    try:
        from trigfactor.backends import singular
    except Exception as exc:  # the backend is optional
        return {"factorize": f"backend unavailable ({exc})", "minAssGTZ": "-"}
    if not singular.available():
        return {"factorize": "Singular not installed", "minAssGTZ": "Singular not installed"}
    out = {}
    runs = []
    for _ in range(3 if quick else 5):
        runs.append(singular.timed("factorize", numer_text, tnames, repeat=200).cpu)
    out["factorize"] = statistics.median(runs)
    J = [APPENDIX_B_F, "ca**2 + sa**2 - 1", "cb**2 + sb**2 - 1"]
    runs = []
    for _ in range(3 if quick else 5):
        runs.append(singular.timed("minimal_primes", J, ["sa", "ca", "sb", "cb"], repeat=2).cpu)
    out["minAssGTZ"] = statistics.median(runs)
    return out


def appendix_b(quick):
    R = TrigRing(["phi_a", "psi_a"])
    g = R(APPENDIX_B_G)
    F = factor(g)
    assert F.check(g) and len(F.factors) == 2
    N, d = numerator(g)
    Nz = integer_numerator(N)
    rounds = 600 if quick else 3000
    t = interleaved({"factor(g)": lambda: factor(g), "flint fmpq": lambda: N.factor(),
                     "flint fmpz": lambda: Nz.factor(),
                     "factor(g, verify=False)": lambda: factor(g, verify=False)}, rounds)
    cs = g.to_cs()
    names = [("c_phi_a", "s_phi_a", "t_phi_a"), ("c_psi_a", "s_psi_a", "t_psi_a")]
    _, sfacs = sympy_route(cs, names)            # the same two factors as FLINT's
    assert sorted(str(f.as_expr()) for f, _ in sfacs) == sorted(
        str(sympy.Poly(sympy.sympify(str(F).replace("^", "**")), *[sympy.Symbol(x[2]) for x in names])
            .as_expr()) for F, _ in N.factor()[1])
    t["sympy route"] = median_cold(lambda: sympy_route(cs, names), 5 if quick else 9)
    sympy_route(cs, names)
    t["sympy route, warm"] = median_of(lambda: sympy_route(cs, names), 5 if quick else 9)
    from trigfactor.core.cs_form import flint_to_sympy
    numer_text = str(flint_to_sympy(N, ["ta", "tb"]))
    peers = singular_times(numer_text, ["ta", "tb"], quick)

    ours = t["factor(g)"]
    print(f"Appendix B: g = {F}")
    print(f"  half-tangent numerator: {len(N.monoms())} terms, degrees {tuple(int(x) for x in N.degrees())}")
    print()
    rows = [("factor(g)  [trigfactor, verified]", ours, "1.0x"),
            ("factor(g, verify=False)", t["factor(g, verify=False)"], None),
            ("raw FLINT fmpq_mpoly.factor(N)", t["flint fmpq"], None),
            ("raw FLINT fmpz_mpoly.factor(N)", t["flint fmpz"], None),
            ("sympy route, sympy cache cleared", t["sympy route"], None),
            ("sympy route, repeated (cache warm)", t["sympy route, warm"], None)]
    for name in ("factorize", "minAssGTZ"):
        label = {"factorize": "Singular factorize(N) (own clock)",
                 "minAssGTZ": "Singular minAssGTZ(J) (own clock)"}[name]
        rows.append((label, peers[name], None))
    width = max(len(r[0]) for r in rows)
    print(f"  {'':{width}}  {'median CPU':>11}  {'time / factor(g)':>17}")
    for label, value, _ in rows:
        if isinstance(value, str):
            print(f"  {label:{width}}  {value:>11}")
            continue
        print(f"  {label:{width}}  {fmt(value):>11}  {value / ours:>16.2f}x")
    print()
    raw = min(t["flint fmpq"], t["flint fmpz"])
    print("  targets:")
    print(f"    factor(g) / raw FLINT          = {ours / t['flint fmpq']:.2f}x (fmpq), "
          f"{ours / t['flint fmpz']:.2f}x (fmpz)   target <= 2x   "
          f"{'ok' if ours <= 2 * raw else 'MISSED'}")
    print(f"    sympy route / factor(g)        = {t['sympy route'] / ours:.0f}x (cache cleared)   "
          f"target >= 50x   {'ok' if t['sympy route'] >= 50 * ours else 'MISSED'}")
    # Not a target: with the cache warm sympy hands back the previous identical call's
    # substitution and expansion, a cross-call memo that factor(g) deliberately lacks.
    print(f"    (sympy route repeated on the same g, cache warm: "
          f"{t['sympy route, warm'] / ours:.0f}x; memoised, for reference)")
    if not isinstance(peers["minAssGTZ"], str):
        print(f"    Singular minAssGTZ / factor(g) = {peers['minAssGTZ'] / ours:.0f}x   target >= 100x   "
              f"{'ok' if peers['minAssGTZ'] >= 100 * ours else 'MISSED'}")
    if not isinstance(peers["factorize"], str):
        print(f"    (Singular factorize of the same numerator / factor(g) = "
              f"{peers['factorize'] / ours:.2f}x)")
    print()


def scaling_input(n, d, seed=2024):
    """Product of two seeded sparse trig polynomials of total degree d, times cos(t1) - cos(t2)."""
    rng = random.Random(seed * 1000 + 10 * n + d)
    R = TrigRing([f"t{k + 1}" for k in range(n)])

    def sparse():
        terms = {}
        for j in range(3):
            # a frequency vector with |m|_1 = d (the first term) or < d, spread over the angles
            size = d if j == 0 else rng.randint(0, d)
            m = [0] * n
            for _ in range(size):
                m[rng.randrange(n)] += rng.choice((1, -1))
            terms[(tuple(m), rng.choice(("cos", "sin")))] = rng.randint(1, 9) * rng.choice((1, -1))
        return R.from_fourier(terms)
    f, g = sparse(), sparse()
    while f.is_constant:
        f = sparse()
    while g.is_constant:
        g = sparse()
    return R, f * g * R("cos(t1) - cos(t2)")


def scaling(quick, max_terms, max_seconds):
    angles = range(2, 6)
    degrees = range(1, 9) if not quick else (1, 2, 4, 8)
    print("Scaling: factor(p) for p = f * g * (cos t1 - cos t2), f, g sparse of total trig degree d")
    print(f"  cell: numerator terms / factor(p) median / factor(p) / raw FLINT; "
          f"skipped: numerator > {max_terms} terms or a run > {max_seconds:g} s")
    header = "  n\\d " + "".join(f"{d:>24}" for d in degrees)
    print(header)
    for n in angles:
        cells = []
        for d in degrees:
            R, p = scaling_input(n, d)
            N, _ = numerator(p)
            terms = len(N.monoms())
            if terms > max_terms:
                cells.append(f"{terms} terms: skipped")
                continue
            t0 = CLOCK()
            F = factor(p)
            first = CLOCK() - t0
            if first > max_seconds:
                cells.append(f"{terms}/{fmt(first)}/(1 run)")
                continue
            rounds = max(1, min(200 if not quick else 40, int(0.5 / max(first, 1e-6))))
            t = interleaved({"ours": lambda: factor(p), "raw": lambda: N.factor()}, rounds,
                            warmup=1)
            assert F.check(p)
            cells.append(f"{terms}/{fmt(t['ours'])}/{t['ours'] / t['raw']:.2f}x")
        print(f"  {n:<4}" + "".join(f"{c:>24}" for c in cells), flush=True)
    print()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions, smaller table")
    parser.add_argument("--max-terms", type=int, default=60000,
                        help="skip scaling cells whose numerator has more terms")
    parser.add_argument("--max-seconds", type=float, default=10.0,
                        help="time scaling cells once when a run takes longer")
    args = parser.parse_args(argv)
    print(f"python-flint {flint.__version__}, sympy {sympy.__version__}; CPU time (thread_time)\n")
    appendix_b(args.quick)
    scaling(args.quick, args.max_terms, args.max_seconds)


if __name__ == "__main__":
    main()
