"""Decomposition benchmark: trigfactor.decompose against Singular and Macaulay2, side by side.

Cases (issue 4): the Appendix B ideal J, the paper's Eq. (1) at two parameter
sets.  Our side is timed in this process (CPU, median after a warm-up) with the
mandatory verification included, and separately without it (``verify=False``,
the search alone); the peers (Singular ``minAssGTZ`` and ``minAssChar``, Macaulay2
``minimalPrimes``) by their own CPU clocks around the computation, each under a
timeout (see :mod:`benchmarks._peers`).  Ratios above 1 mean the peer was slower.

Run ``python benchmarks/decompose.py [--repeat N] [--timeout S] [--quick]``.
Machines are noisy: compare the ratios of one run, never absolute times across runs.
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))   # run from a checkout

import flint  # noqa: E402

from benchmarks._peers import Case, peer, print_table, run_cases  # noqa: E402
from trigfactor.decompose import minimal_primes  # noqa: E402

__all__ = ["appendix_b", "eq1", "cases", "main"]


def appendix_b():
    """``(ctx, polys, circles)`` of J (variable order ``sa > ca > sb > cb``)."""
    ctx = flint.fmpq_mpoly_ctx.get(("sa", "ca", "sb", "cb"), "degrevlex")
    sa, ca, sb, cb = ctx.gens()
    f = (72900*ca**4 - 5940*ca**3*cb - 215280*ca**2*cb**2 - 5940*ca*cb**3 + 72900*cb**4
         + 63661*ca**2 + 12122*ca*cb + 63661*cb**2 - 57600)
    return ctx, [f], [("ca", "sa"), ("cb", "sb")]


def eq1(a1, a2, L1):
    """``(ctx, polys, circles)`` of Eq. (1): ``a_i cos(x+y) + L (cos x + cos y)
    + (L^2 - L1^2)/(2 a_i) + a_i = 0`` for ``(x, y) = (phi_a, phi_b), (psi_a, psi_b)``."""
    names = ("L", "cpa", "spa", "cpb", "spb", "cqa", "sqa", "cqb", "sqb")
    ctx = flint.fmpq_mpoly_ctx.get(names, "degrevlex")
    L, cpa, spa, cpb, spb, cqa, sqa, cqb, sqb = ctx.gens()
    eqs = [2*a*(a*(cx*cy - sx*sy) + L*(cx + cy) + a) + L**2 - L1**2
           for cx, sx, cy, sy in [(cpa, spa, cpb, spb), (cqa, sqa, cqb, sqb)] for a in (a1, a2)]
    return ctx, eqs, [("cpa", "spa"), ("cpb", "spb"), ("cqa", "sqa"), ("cqb", "sqb")]


def _peer_input(ctx, polys, circles):
    g = dict(zip(ctx.names(), ctx.gens()))
    full = list(polys) + [g[c]**2 + g[s]**2 - 1 for c, s in circles]
    return [str(p).replace("^", "**") for p in full], list(ctx.names())


def cases(timeout=120.0, quick=False):
    """The benchmark cases (see the module docstring)."""
    out = []
    problems = [("Appendix B J (4 vars)", appendix_b(), 10),
                ("Eq. (1) a=45,75 L1=25 (9 vars)", eq1(45, 75, 25), 3),
                ("Eq. (1) a=40,70 L1=20 (9 vars)", eq1(40, 70, 20), 3)]
    for label, (ctx, polys, circles), inner in problems:
        text, names = _peer_input(ctx, polys, circles)
        peers = {"Sing GTZ": peer("singular", "minimal_primes", text, names, "GTZ",
                                  inner=inner, timeout=timeout)}
        if not quick:
            peers["Sing Char"] = peer("singular", "minimal_primes", text, names, "Char",
                                      inner=1, timeout=timeout)
            peers["M2"] = peer("macaulay2", "minimal_primes", text, names, inner=1,
                               timeout=timeout)
        out.append(Case(label + ", verified",
                        ours=lambda p=polys, c=circles: minimal_primes(p, c), peers=peers))
        out.append(Case(label + ", search only",
                        ours=lambda p=polys, c=circles: minimal_primes(p, c, verify=False),
                        peers={"Sing GTZ": peers["Sing GTZ"]}))
    return out


def main(argv=None):
    """Run the benchmark and print the table."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="timed runs of ours (median)")
    ap.add_argument("--peer-repeat", type=int, default=1, help="peer processes (median)")
    ap.add_argument("--timeout", type=float, default=120.0, help="seconds per peer process")
    ap.add_argument("--quick", action="store_true", help="Singular minAssGTZ only")
    args = ap.parse_args(argv)
    rows = run_cases(cases(args.timeout, args.quick), repeat=args.repeat,
                     peer_repeat=args.peer_repeat)
    print_table(rows)
    for label, (ctx, polys, circles) in [("J", appendix_b()), ("Eq1", eq1(45, 75, 25))]:
        dec = minimal_primes(polys, circles)
        print(f"{label}: strategy {dec.strategy}, {len(dec)} components, dims "
              f"{dec.dimensions()}, search {dec.stats['search_seconds'] * 1e3:.1f} ms, "
              f"verify {dec.stats['verify_seconds'] * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
