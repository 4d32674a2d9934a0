"""The whole 8-link analysis (no figures) beside Singular's minAssGTZ of Eq. (1) alone.

Issue 5's target: the whole analysis faster than Singular's decomposition alone.
Both sides are timed in one run: ours in this process (CPU time, median), Singular by
its own clock around ``minAssGTZ`` (start-up excluded).

Usage: ``python benchmarks/analysis.py [--repeat 3] [--timeout 600]``.
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))   # run from a checkout

from benchmarks._peers import Case, peer, print_table, run_cases  # noqa: E402
from benchmarks.decompose import _peer_input, eq1  # noqa: E402


def whole_analysis(params):
    from mechanisms.analysis import analyze
    from mechanisms.registry import get_linkage
    system = get_linkage("eight-link").build(**params)
    return analyze(system)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=600.0, help="seconds for the Singular run")
    args = ap.parse_args(argv)
    cases = []
    for a1, a2, L1 in [(45, 75, 25), (40, 70, 20)]:
        ctx, polys, circles = eq1(a1, a2, L1)
        text, names = _peer_input(ctx, polys, circles)
        cases.append(Case(f"8-link analysis a1={a1} a2={a2} L1={L1}",
                          ours=lambda p={"a1": a1, "a2": a2, "L1": L1}: whole_analysis(p),
                          peers={"Sing minAssGTZ(Eq. 1)": peer("singular", "minimal_primes", text, names,
                                                               "GTZ", timeout=args.timeout)}))
    print_table(run_cases(cases, repeat=args.repeat, peer_repeat=1))


if __name__ == "__main__":
    main()
