"""The whole 8-link analysis (no figures) beside Singular's minAssGTZ of Eq. (1) alone.

Issue 5's target: the whole analysis faster than Singular's decomposition alone.
Both sides are timed in one run: ours in this process (CPU time, median), Singular by
its own clock around ``minAssGTZ`` (start-up excluded).  Ours twice: building the
system (sympy loop equations) included, and with each run's system built before the
clock starts, as Singular reads its input before its ``timer`` starts.  Below the table, the median
wall-clock seconds of each step of our analysis (``Report.timings`` of the timed runs):
decomposition, real points, characteristics, transitions.

Usage: ``python benchmarks/analysis.py [--repeat 3] [--timeout 600]``.
"""

import argparse
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))   # run from a checkout

from benchmarks._peers import Case, peer, print_table, run_cases  # noqa: E402
from benchmarks.decompose import _peer_input, eq1  # noqa: E402


def whole_analysis(params, steps=None):
    """The analysis of the 8-link at ``params``; its step timings are appended to ``steps``."""
    from mechanisms.analysis import analyze
    from mechanisms.registry import get_linkage
    system = get_linkage("eight-link").build(**params)
    report = analyze(system)
    if steps is not None:
        steps.append(report.timings)
    return report


def prebuilt_analysis(params, count, steps=None):
    """A callable analysing, at each call, a fresh 8-link built beforehand (``count`` of them).

    Singular's clock starts after it has read its input; so does this one: the loop
    equations are built (sympy) before the clock starts, and each run gets a system of
    its own, so nothing the analysis caches on a system (compiled numeric functions)
    carries over from one run to the next.
    """
    from mechanisms.registry import get_linkage
    systems = [get_linkage("eight-link").build(**params) for _ in range(count)]

    def run():
        from mechanisms.analysis import analyze
        report = analyze(systems.pop())
        if steps is not None:
            steps.append(report.timings)
        return report

    return run


def format_steps(label, runs):
    """``label: decomposition 2.01 s, real points 0.25 s, ...`` (medians over ``runs``)."""
    keys = [k for k in runs[0] if k != "total"] + ["total"]
    parts = [f"{k} {statistics.median(r.get(k, 0.0) for r in runs):.2f} s" for k in keys]
    return f"{label}: " + ", ".join(parts)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=600.0, help="seconds for the Singular run")
    args = ap.parse_args(argv)
    cases, steps = [], {}
    for a1, a2, L1 in [(45, 75, 25), (40, 70, 20)]:
        ctx, polys, circles = eq1(a1, a2, L1)
        text, names = _peer_input(ctx, polys, circles)
        label = f"8-link analysis a1={a1} a2={a2} L1={L1}"
        runs = steps[label] = []
        params = {"a1": a1, "a2": a2, "L1": L1}
        sing = peer("singular", "minimal_primes", text, names, "GTZ", inner=3,
                    timeout=args.timeout)
        cases.append(Case(label + ", build included",
                          ours=lambda p=params, r=runs: whole_analysis(p, r),
                          peers={"Sing minAssGTZ(Eq. 1)": sing}))
        cases.append(Case(label + ", system built before the clock",
                          ours=prebuilt_analysis(params, args.repeat + 1),
                          peers={"Sing minAssGTZ(Eq. 1)": sing}))
    # Singular's clock moves in 10 ms steps and this machine's speed drifts: the mean of
    # three runs in a process, the median of three processes
    print("ours: CPU time in this process (median after a warm-up); Singular: its own CPU clock "
          "around minAssGTZ alone\n(start-up, library loading and input parsing excluded), "
          "mean of 3 runs in a process, median of 3 processes.")
    print_table(run_cases(cases, repeat=args.repeat, peer_repeat=3))
    print("\nsteps of our analysis (median wall-clock seconds of the timed runs):")
    for label, runs in steps.items():
        print(format_steps(label, runs[1:] or runs))      # runs[0] is the warm-up


if __name__ == "__main__":
    main()
