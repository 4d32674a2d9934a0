"""Decomposition benchmark: trigfactor.decompose.dispatch against Singular and Macaulay2, side by side.

Cases (issue 4): the Appendix B ideal J, the paper's Eq. (1) at two parameter
sets.  Our side is timed in this process (CPU, median after a warm-up) with the
mandatory verification included, and separately without it (``verify=False``,
the search alone); the peers (Singular ``minAssGTZ`` and ``minAssChar``, Macaulay2
``minimalPrimes``) by their own CPU clocks around the computation, each under a
timeout (see :mod:`benchmarks._peers`).  Ratios above 1 mean the peer was slower.

Each problem is timed along two paths: the engine call
(:func:`trigfactor.decompose.dispatch.minimal_primes` on flint polynomials, strategy
``"auto"``) and the public API (``R.ideal(...).minimal_primes()``, which builds the
ideal from trig polynomials -- parsed from text once, before the clock starts, as
Singular reads its input before its ``timer`` -- and takes the ``"factor"`` strategy
for the principal J and ``"blocks"`` for Eq. (1)).  For Eq. (1) the direct ``"halftangent"`` strategy
(what ``"auto"`` did before ``"blocks"``) is timed too.

The 8-link with triangular ternary links (``--triangular``; Singular's ``minAssChar``
did not finish it in 5 minutes here) is timed through the public API, once.  The small
linkages of issue 16 (parallelogram and kite four-bars, the 3-RR parallelogram) are timed
through the public API against ``minAssGTZ`` with ``inner`` repetitions.

Singular's time depends on the variable order, often by 10x or more, so each problem has
a column "Sing GTZ best order" (:func:`benchmarks._peers.best_order` over
:func:`peer_orders`: the ring's order, reversed, and ``L`` first), the times of every order
listed below the table: comparing against one order only can flatter us (Appendix B's J:
620 ms in the order ``sa, ca, sb, cb``, 28 ms reversed).

Run ``python benchmarks/decompose.py [--repeat N] [--timeout S] [--quick] [--triangular]``.
Machines are noisy: compare the ratios of one run, never absolute times across runs.
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))   # run from a checkout

import flint  # noqa: E402

from benchmarks._peers import Case, best_order, peer, print_table, run_cases  # noqa: E402
from trigfactor import TrigRing  # noqa: E402
from trigfactor.decompose.dispatch import minimal_primes  # noqa: E402

__all__ = ["appendix_b", "eq1", "appendix_b_trig", "eq1_trig", "triangular_trig", "small_trig",
           "peer_orders", "cases", "main"]

#: printed above the table: what each side's time covers
CLOCKS = ("ours: CPU time in this process, median of the timed runs after a warm-up (the engine's "
          "memos of polynomial values emptied before each run), the "
          "mandatory verification included;\npeers: their own CPU clock around the "
          "computation alone (process start-up, library loading and input parsing "
          "excluded),\nmedian over fresh processes; 'best order' = the fastest of several "
          "variable orders (listed below the table).")

G_TRIG = ("72900*cos(phi_a)**4 - 5940*cos(phi_a)**3*cos(psi_a) - 215280*cos(phi_a)**2*cos(psi_a)**2"
          " - 5940*cos(phi_a)*cos(psi_a)**3 + 72900*cos(psi_a)**4 + 63661*cos(phi_a)**2"
          " + 12122*cos(phi_a)*cos(psi_a) + 63661*cos(psi_a)**2 - 57600")


def appendix_b_trig():
    """``(ring, [g])`` of J for the public API (generators ``ca, sa, cb, sb``)."""
    R = TrigRing(["phi_a", "psi_a"], cs_names={"phi_a": ("ca", "sa"), "psi_a": ("cb", "sb")})
    return R, [G_TRIG]


def eq1_trig(a1, a2, L1):
    """``(ring, equations)`` of Eq. (1) for the public API, as in the paper."""
    R = TrigRing(["phi_a", "phi_b", "psi_a", "psi_b"], ["L"])
    eqs = [f"{a}*cos({x} + {y}) + L*(cos({x}) + cos({y})) + (L**2 - {L1 ** 2})/(2*{a}) + {a}"
           for a in (a1, a2) for x, y in [("phi_a", "phi_b"), ("psi_a", "psi_b")]]
    return R, eqs


def triangular_trig():
    """``(ring, equations, peer text, peer names)`` of the triangular 8-link (plug-in defaults)."""
    from mechanisms.linkages.eight_link_triangular import EightLinkTriangular
    system = EightLinkTriangular().build()
    R = TrigRing(list(system.coordinates[:4]), ["L"])
    eqs = [R.parse(str(e)) for e in system.equations]
    text = [e.to_cs_text() for e in eqs] + [f"{c}**2 + {s}**2 - 1" for c, s in R.cs_pairs]
    return R, eqs, text, list(R.generator_names)


def _linkage_trig(name, **params):
    from mechanisms.registry import get_linkage
    system = get_linkage(name).build(**params)
    R = TrigRing(list(system.angles), variables=list(system.variables))
    eqs = R.parse_all(system.equations)
    text = [e.to_cs_text() for e in eqs] + [f"{c}**2 + {s}**2 - 1" for c, s in R.cs_pairs]
    return R, eqs, text, list(R.generator_names)


def small_trig():
    """``[(label, ring, equations, peer text, peer names)]``: the small linkages of issue 16
    (parallelogram and kite four-bars, the n-RR parallelogram at its defaults)."""
    return [(label, *_linkage_trig(name, **params)) for label, name, params in [
        ("parallelogram four-bar 4,2,4,2", "four-bar", {}),
        ("kite four-bar 2,2,4,4", "four-bar", {"ground": 2, "crank": 2, "coupler": 4,
                                                "rocker": 4}),
        ("3-RR parallelogram (defaults)", "rr-parallelogram", {})]]


def peer_orders(names):
    """Variable orders a peer is tried in: the ring's, reversed, and each variable
    ``L, ...`` moved first (the order Singular prefers on the 8-links)."""
    orders = [list(names), list(names)[::-1]]
    plain = [n for n in names if not n.startswith(("c_", "s_"))]
    if plain:
        orders.append(plain + [n for n in names if n not in plain])
    return orders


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


def cases(timeout=120.0, quick=False, triangular=False):
    """The benchmark cases (see the module docstring)."""
    out = []
    if triangular:
        R, eqs, text, names = triangular_trig()
        peers = {"Sing GTZ": peer("singular", "minimal_primes", text, names, "GTZ",
                                  timeout=timeout),
                 "Sing GTZ best order": best_order("singular", "minimal_primes", text,
                                                   peer_orders(names), "GTZ",
                                                   timeout=timeout)}
        if not quick:
            peers["Sing Char"] = peer("singular", "minimal_primes", text, names, "Char",
                                      timeout=timeout)
            peers["M2"] = peer("macaulay2", "minimal_primes", text, names, timeout=timeout)
        out.append(Case("triangular 8-link (9 vars), public API",
                        ours=lambda R=R, t=eqs: R.ideal(list(t)).minimal_primes(), peers=peers))
    for label, R, eqs, text, names in small_trig():
        # a new ideal every run from elements parsed once (Singular reads its input
        # before its timer starts)
        out.append(Case(label + ", public API",
                        ours=lambda R=R, t=eqs: R.ideal(list(t)).minimal_primes(),
                        peers={"Sing GTZ": peer("singular", "minimal_primes", text, names,
                                                "GTZ", inner=20, timeout=timeout),
                               "Sing GTZ best order": best_order(
                                   "singular", "minimal_primes", text, peer_orders(names),
                                   "GTZ", inner=20, timeout=timeout)}))
    problems = [("Appendix B J (4 vars)", appendix_b(), appendix_b_trig(), 10),
                ("Eq. (1) a=45,75 L1=25 (9 vars)", eq1(45, 75, 25), eq1_trig(45, 75, 25), 3),
                ("Eq. (1) a=40,70 L1=20 (9 vars)", eq1(40, 70, 20), eq1_trig(40, 70, 20), 3)]
    for label, (ctx, polys, circles), (ring, trig), inner in problems:
        text, names = _peer_input(ctx, polys, circles)
        peers = {"Sing GTZ": peer("singular", "minimal_primes", text, names, "GTZ",
                                  inner=inner, timeout=timeout),
                 "Sing GTZ best order": best_order("singular", "minimal_primes", text,
                                                   peer_orders(names), "GTZ", inner=inner,
                                                   timeout=timeout)}
        if not quick:
            peers["Sing Char"] = peer("singular", "minimal_primes", text, names, "Char",
                                      inner=1, timeout=timeout)
            peers["M2"] = peer("macaulay2", "minimal_primes", text, names, inner=1,
                               timeout=timeout)
        out.append(Case(label + ", engine, verified",
                        ours=lambda p=polys, c=circles: minimal_primes(p, c), peers=peers))
        out.append(Case(label + ", engine, search only",
                        ours=lambda p=polys, c=circles: minimal_primes(p, c, verify=False),
                        peers={k: peers[k] for k in ("Sing GTZ", "Sing GTZ best order")}))
        # a new ideal every run (a TrigIdeal caches its Groebner bases) from ring elements
        # parsed once: Singular's clock, too, starts after its ideal is read
        elements = [ring.parse(x) for x in trig]
        out.append(Case(label + ", public API R.ideal(...).minimal_primes()",
                        ours=lambda R=ring, t=elements: R.ideal(t).minimal_primes(),
                        peers={k: peers[k] for k in ("Sing GTZ", "Sing GTZ best order")}))
        if len(circles) > 2:
            out.append(Case(label + ", engine, halftangent (before blocks)",
                            ours=lambda p=polys, c=circles: minimal_primes(
                                p, c, strategy="halftangent"),
                            peers={k: peers[k] for k in ("Sing GTZ", "Sing GTZ best order")}))
    return out


def main(argv=None):
    """Run the benchmark and print the table."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="timed runs of ours (median)")
    ap.add_argument("--peer-repeat", type=int, default=3,
                    help="peer processes (median; this machine's speed drifts)")
    ap.add_argument("--timeout", type=float, default=120.0, help="seconds per peer process")
    ap.add_argument("--quick", action="store_true", help="Singular minAssGTZ only")
    ap.add_argument("--triangular", action="store_true",
                    help="also the triangular 8-link (peers run to their timeout)")
    args = ap.parse_args(argv)
    rows = run_cases(cases(args.timeout, args.quick, args.triangular), repeat=args.repeat,
                     peer_repeat=args.peer_repeat)
    print(CLOCKS)
    print_table(rows)
    for label, (ctx, polys, circles) in [("J", appendix_b()), ("Eq1", eq1(45, 75, 25))]:
        dec = minimal_primes(polys, circles)
        print(f"{label}: strategy {dec.strategy}, {len(dec)} components, dims "
              f"{dec.dimensions()}, search {dec.stats['search_seconds'] * 1e3:.1f} ms, "
              f"verify {dec.stats['verify_seconds'] * 1e3:.1f} ms")
        if dec.strategy == "blocks":
            print(f"  blocks: {dec.stats['block_seconds'] * 1e3:.1f} ms, sums "
                  f"{dec.stats['sum_seconds'] * 1e3:.1f} ms ({dec.stats['sums']} decomposed, "
                  f"{dec.stats['sums_skipped']} skipped, {dec.stats['fiber_splits']} fiber splits)")
    for label, (R, trig) in [("J public", appendix_b_trig()), ("Eq1 public", eq1_trig(45, 75, 25))]:
        primes = R.ideal(trig).minimal_primes()
        print(f"{label}: strategy {primes.strategy}, {len(primes)} components")


if __name__ == "__main__":
    main()
