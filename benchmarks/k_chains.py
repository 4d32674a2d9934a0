"""k chains between A and B: our decomposition and whole analysis beside Singular's minAssGTZ.

For each ``k`` (default 2, 3, 4): our ``minimal_primes`` of the loop equations (the trig
ring, public API) and the whole analysis, against Singular's ``minAssGTZ`` of the same
equations in the cosines and sines with the circle relations, in two variable orders (the
ring's own, ``s_phi_a > c_phi_a > ... > L``, and reversed, ``L`` first: Singular's best of
those tried).  Both sides timed in one run (see ``benchmarks/_peers.py``).  The component
counts are checked against ``tests/data/k_chains_reference.json`` (written by
``benchmarks/k_chains_reference.py`` with Singular).  Below the table: the analysis's
per-step seconds.

Usage: ``python benchmarks/k_chains.py [--k 2 3 4] [--repeat 1] [--timeout 600]
[--ring-timeout S]`` (``--ring-timeout``: seconds for Singular in the ring's order, which
has not finished in 60 s for any ``k >= 2``; default ``--timeout``).
"""

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))   # run from a checkout

from benchmarks._peers import Case, peer, print_table, run_cases  # noqa: E402
from benchmarks.analysis import format_steps  # noqa: E402


def _problem(k):
    import trigfactor
    from mechanisms.linkages.k_chains import KChains
    system = KChains().build(k=k)
    R = trigfactor.TrigRing(list(system.angles), variables=list(system.variables))
    eqs = [R.parse(str(e)) for e in system.equations]
    text = [e.to_cs_text() for e in eqs] + [f"{c}**2 + {s}**2 - 1" for c, s in R.cs_pairs]
    return system, R, eqs, text, list(R.generator_names)


def _once(measure):
    """A peer measurement run once and shown on both rows of its ``k`` (Singular's
    decomposition is the reference for our decomposition and for our whole analysis)."""
    memo = {}

    def run(repeat, clock):
        if (repeat, clock) not in memo:
            memo[repeat, clock] = measure(repeat, clock)
        return memo[repeat, clock]
    return run


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--k", type=int, nargs="+", default=[2, 3, 4])
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--peer-repeat", type=int, default=1,
                    help="Singular processes per order (median; this machine's speed drifts, "
                         "so 3 where the ratio matters)")
    ap.add_argument("--timeout", type=float, default=120.0,
                    help="seconds per Singular process (a timeout is reported, not raised)")
    ap.add_argument("--ring-timeout", type=float, default=None,
                    help="seconds for Singular in the ring's order (default: --timeout)")
    ap.add_argument("--analysis", type=int, nargs="*", default=None,
                    help="k whose whole analysis is timed too (default: those up to 4; the "
                         "5-chain's 258 components make its transitions the long step)")
    args = ap.parse_args(argv)
    whole = [k for k in args.k if k <= 4] if args.analysis is None else args.analysis
    from mechanisms.analysis import analyze
    ref = json.loads((ROOT / "tests" / "data" / "k_chains_reference.json").read_text())
    cases, steps, counts = [], {}, {}
    for k in args.k:
        system, R, eqs, text, names = _problem(k)
        peers = {"Sing GTZ (L first)": _once(peer("singular", "minimal_primes", text,
                                                  names[::-1], "GTZ", timeout=args.timeout)),
                 "Sing GTZ (ring order)": _once(peer("singular", "minimal_primes", text, names,
                                                     "GTZ",
                                                     timeout=args.ring_timeout or args.timeout))}

        def ours(R=R, eqs=eqs, k=k):
            primes = R.ideal(eqs).minimal_primes()
            counts[k] = len(primes)
            return primes

        runs = steps[k] = []
        cases.append(Case(f"{k} chains: minimal primes", ours=ours, peers=peers))
        if k in whole:
            cases.append(Case(f"{k} chains: whole analysis", peers=peers,
                              ours=lambda s=system, r=runs: r.append(analyze(s).timings)))
    print_table(run_cases(cases, repeat=args.repeat, peer_repeat=args.peer_repeat))
    print("\nsteps of our analysis (median wall-clock seconds):")
    for k, runs in steps.items():
        if runs:
            print("  " + format_steps(f"{k} chains", runs))
    print("\ncomponents (ours / Singular reference / derived 2 + 4**(k-1)):")
    for k, n in counts.items():
        theirs = ref.get(str(k), {}).get("components")
        derived = 2 + 4 ** (k - 1)
        print(f"  k = {k}: {n} / {theirs} / {derived}"
              + ("" if n == derived and theirs in (n, None) else "  MISMATCH"))
        if theirs is not None and n != theirs:
            raise SystemExit(f"k = {k}: {n} components, Singular's reference has {theirs}")


if __name__ == "__main__":
    main()
