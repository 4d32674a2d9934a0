"""The whole 8-link analysis (no figures) beside Singular's minAssGTZ of Eq. (1) alone.

Issue 5's target: the whole analysis faster than Singular's decomposition alone.
Both sides are timed in one run: ours in this process (CPU time, median), Singular by
its own clock around ``minAssGTZ`` (start-up excluded), in the best of the variable orders
of :func:`benchmarks.decompose.peer_orders`.  Ours twice: building the
system (sympy loop equations) included, and with each run's system built before the
clock starts, as Singular reads its input before its ``timer`` starts.  Below the table, the median
wall-clock seconds of each step of our analysis (``Report.timings`` of the timed runs):
decomposition, real points, characteristics, transitions.

With ``--k-chains K ...`` it prints instead the per-step costs of the analysis of the
``k-chains`` linkage (CPU seconds of this process per step, which a loaded machine does
not inflate as it does wall-clock seconds, medians over ``--repeat``) and how the
transitions were found: pairs of modes, verified symmetries, orbits of pairs, pairs
actually intersected (:mod:`mechanisms.symmetry`).

Usage: ``python benchmarks/analysis.py [--repeat 3] [--timeout 600]``,
``python benchmarks/analysis.py --k-chains 2 3 4 [--repeat 1]``.
"""

import argparse
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))   # run from a checkout

from benchmarks._peers import Case, best_order, print_table, run_cases  # noqa: E402
from benchmarks.decompose import _peer_input, eq1, peer_orders  # noqa: E402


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


STEPS = ("decomposition", "real points", "characteristics", "transitions")


def cpu_steps(system):
    """``(CPU seconds per step, Report)``: the step boundaries are the progress messages."""
    import time

    from mechanisms.analysis import analyze
    marks = []

    def say(msg):
        # one top-level message starts each step (indented ones are the engine's)
        if not msg.startswith((" ", "still")):
            marks.append(time.process_time())
    from trigfactor.groebner import clear_memos
    clear_memos()       # a first call's conversions, as run_cases measures (benchmarks._peers)
    t0 = time.process_time()
    report = analyze(system, progress=say)
    ends = marks[1:len(STEPS)] + [time.process_time()]
    cpu = {name: b - a for name, a, b in zip(STEPS, [t0] + ends, ends)}
    cpu["total"] = ends[-1] - t0
    return cpu, report


def k_chain_steps(ks, repeat):
    """Print the per-step costs of the ``k-chains`` analysis for each ``k``."""
    from mechanisms.linkages.k_chains import KChains
    print("k-chains analysis, CPU seconds per step (median of the runs), and the transitions")
    for k in ks:
        runs, stats = [], {}
        for _ in range(repeat):
            cpu, report = cpu_steps(KChains().build(k=k))
            runs.append(cpu)
            stats = report.transition_stats
        print("  " + format_steps(f"{k} chains (CPU)", runs))
        print(f"    {len(report.modes)} modes, {stats.get('pairs')} pairs: "
              f"{stats.get('symmetries')} symmetries, {stats.get('orbits')} orbits of pairs, "
              f"{stats.get('pairs intersected')} pairs intersected "
              f"(symmetries found in {stats.get('symmetry seconds', 0.0):.2f} s wall)")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=None,
                    help="runs per case (default 3 for the 8-link table, 1 for --k-chains)")
    ap.add_argument("--timeout", type=float, default=600.0, help="seconds for the Singular run")
    ap.add_argument("--k-chains", type=int, nargs="+", metavar="K",
                    help="per-step costs of the k-chains analysis instead of the 8-link table")
    args = ap.parse_args(argv)
    if args.k_chains:
        k_chain_steps(args.k_chains, args.repeat or 1)
        return
    args.repeat = args.repeat or 3
    cases, steps = [], {}
    for a1, a2, L1 in [(45, 75, 25), (40, 70, 20)]:
        ctx, polys, circles = eq1(a1, a2, L1)
        text, names = _peer_input(ctx, polys, circles)
        label = f"8-link analysis a1={a1} a2={a2} L1={L1}"
        runs = steps[label] = []
        params = {"a1": a1, "a2": a2, "L1": L1}
        # Singular in the best of its variable orders, or the ratio flatters us
        sing = best_order("singular", "minimal_primes", text, peer_orders(names), "GTZ",
                          inner=3, timeout=args.timeout)
        cases.append(Case(label + ", build included",
                          ours=lambda p=params, r=runs: whole_analysis(p, r),
                          peers={"Sing minAssGTZ(Eq. 1) best order": sing}))
        cases.append(Case(label + ", system built before the clock",
                          ours=prebuilt_analysis(params, args.repeat + 1),
                          peers={"Sing minAssGTZ(Eq. 1) best order": sing}))
    # Singular's clock moves in 10 ms steps and this machine's speed drifts: the mean of
    # three runs in a process, the median of three processes
    print("ours: CPU time in this process (median after a warm-up, the engine's memos emptied "
          "before each run); Singular: its own CPU clock "
          "around minAssGTZ alone\n(start-up, library loading and input parsing excluded), "
          "mean of 3 runs in a process, median of 3 processes.")
    print_table(run_cases(cases, repeat=args.repeat, peer_repeat=3))
    print("\nsteps of our analysis (median wall-clock seconds of the timed runs):")
    for label, runs in steps.items():
        print(format_steps(label, runs[1:] or runs))      # runs[0] is the warm-up


if __name__ == "__main__":
    main()
