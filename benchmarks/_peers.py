"""Time our functions and the reference systems side by side, and print ratios.

Our side is timed in this process (median of ``repeat`` runs after a warm-up);
each peer (Singular, Macaulay2) is timed by *its own* clock around the
computation alone (:func:`trigfactor.backends.singular.timed`), median over
``repeat`` fresh processes, so a peer's start-up (20 ms for Singular, 0.3 s for
Macaulay2) is never counted.  Both sides use CPU time by default; pass
``clock="wall"`` for wall-clock time.  Singular's CPU clock advances in 10 ms
steps (its wall clock in 1 ms): for computations shorter than some 100 ms give
the peer an ``inner`` repetition count, and it reports the mean over that many
runs in one process.  On a loaded machine prefer CPU time: wall time then
includes waiting for a core.

Machines are noisy: compare ratios from one run, never absolute times across runs.

Usage from a benchmark script::

    from benchmarks._peers import Case, peer, run_cases, print_table

    rows = run_cases([
        Case("Appendix B, minimal primes",
             ours=lambda: ideal.minimal_primes(),
             peers={"Singular GTZ": peer("singular", "minimal_primes", polys, names),
                    "M2": peer("macaulay2", "minimal_primes", polys, names)}),
    ], repeat=5)
    print_table(rows)

``python -m benchmarks._peers`` runs a small demonstration on the paper's
Appendix B example.
"""

import statistics
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))   # run from a checkout

from trigfactor.backends import BackendError, get  # noqa: E402
from trigfactor.errors import TimeoutExceeded  # noqa: E402
from trigfactor.groebner import clear_memos  # noqa: E402

__all__ = ["Measurement", "Case", "Row", "time_call", "peer", "best_order", "run_cases",
           "format_table", "print_table"]

_CLOCKS = {"cpu": time.process_time, "wall": time.perf_counter}


@dataclass(frozen=True)
class Measurement:
    """Seconds of one side of a comparison: the median and every run.

    ``note`` explains a missing measurement (program not installed, timeout...);
    ``median`` is then ``None``.
    """

    median: float = None
    runs: tuple = ()
    note: str = ""

    @classmethod
    def of(cls, runs):
        return cls(statistics.median(runs), tuple(runs))


@dataclass
class Case:
    """One line of the table: our callable and the peers' (each returns a Measurement)."""

    label: str
    ours: object = None                 # zero-argument callable, or None (peers only)
    peers: dict = field(default_factory=dict)


@dataclass
class Row:
    label: str
    ours: Measurement
    peers: dict


def _check_clock(clock):
    if clock not in _CLOCKS:
        raise ValueError(f"Argument 'clock' must be 'cpu' or 'wall', not {clock!r}.")
    return clock


def time_call(fn, *args, repeat=5, warmup=1, clock="cpu", setup=None, **kwargs):
    """Median time of ``fn(*args, **kwargs)`` in this process.

    Parameters
    ----------
    fn : callable
    repeat : int, optional
        Timed runs (after ``warmup`` untimed ones, which load modules and build contexts).
    clock : {"cpu", "wall"}, optional
        ``time.process_time`` or ``time.perf_counter``.
    setup : callable, optional
        Called before each timed run, off the clock.  :func:`run_cases` passes
        :func:`trigfactor.groebner.clear_memos`: the engine remembers polynomial values
        across calls, and the same computation run again would find the previous run's
        answers there, which the peers never get.

    Returns
    -------
    Measurement
    """
    tick = _CLOCKS[_check_clock(clock)]
    for _ in range(warmup):
        fn(*args, **kwargs)
    runs = []
    for _ in range(repeat):
        if setup is not None:
            setup()
        t0 = tick()
        fn(*args, **kwargs)
        runs.append(tick() - t0)
    return Measurement.of(runs)


def peer(system, operation, *args, inner=1, timeout=120.0, **kwargs):
    """A peer measurement to put in :class:`Case.peers`.

    Parameters
    ----------
    system : str
        ``"singular"`` or ``"macaulay2"``.
    operation : str
        A helper of that back-end (``"minimal_primes"``, ``"factorize"``, ...).
    *args, **kwargs
        The helper's arguments.
    inner : int, optional
        Repetitions inside one process (the mean is taken); use it for computations
        shorter than some 100 ms (Singular's CPU clock moves in 10 ms steps).
    timeout : float, optional
        Per process; a timeout is reported in the table, not raised.

    Returns
    -------
    callable
        ``f(repeat, clock) -> Measurement``, the median over ``repeat`` processes of
        the system's own timing; a missing program gives a Measurement with a note.
    """
    def measure(repeat, clock):
        backend = get(system)
        if not backend.available():
            return Measurement(note=f"{system} not installed")
        runs = []
        for _ in range(repeat):
            try:
                r = backend.timed(operation, *args, repeat=inner, timeout=timeout, **kwargs)
            except TimeoutExceeded:
                return Measurement(note=f"> {timeout:g} s")
            except BackendError as exc:
                return Measurement(note=f"error: {str(exc)[:40]}")
            runs.append(r.cpu if clock == "cpu" else r.wall)
        return Measurement.of(runs)

    return measure


def best_order(system, operation, polys, orders, *args, **kwargs):
    """A peer measurement in the best of several variable orders.

    A Gröbner-basis system's time depends on the order of the variables, often by
    10x or more: comparing against one order only can flatter us.  Each order in
    ``orders`` (lists of the variable names) is measured as by :func:`peer`, with the
    same arguments; the fastest one is kept and its note names it (``"order 2 of 3"``,
    counting from 1, and the others' times), so the table can say which it was.

    Returns
    -------
    callable
        ``f(repeat, clock) -> Measurement``, like :func:`peer`'s.
    """
    def measure(repeat, clock):
        # an order other than the first gets at most 30 s: a bad order can take hours
        first = kwargs.get("timeout", 120.0)
        results = [peer(system, operation, polys, list(o), *args,
                        **dict(kwargs, timeout=first if k == 0 else min(first, 30.0)))(
                            repeat, clock)
                   for k, o in enumerate(orders)]
        timed = [(m.median, k) for k, m in enumerate(results) if m.median is not None]
        if not timed:
            return results[0]
        best = min(timed)[1]
        others = ", ".join(_fmt(m.median) if m.median is not None else m.note
                           for m in results)
        return Measurement(results[best].median, results[best].runs,
                           note=f"order {best + 1} of {len(orders)} ({others})")

    return measure


def run_cases(cases, repeat=5, clock="cpu", peer_repeat=3):
    """Measure every case; returns the rows for :func:`format_table`.

    Parameters
    ----------
    cases : sequence of Case
    repeat : int, optional
        Runs of our callables.
    clock : {"cpu", "wall"}, optional
    peer_repeat : int, optional
        Processes per peer measurement.

    Returns
    -------
    list of Row
    """
    _check_clock(clock)
    rows = []
    done = {}       # one measurement per peer callable, however many cases show it
    for case in cases:
        ours = time_call(case.ours, repeat=repeat, clock=clock,
                         setup=clear_memos) if case.ours else Measurement(
            note="-")
        peers = {}
        for name, measure in case.peers.items():
            if id(measure) not in done:
                done[id(measure)] = (measure, measure(peer_repeat, clock))
            peers[name] = done[id(measure)][1]
        rows.append(Row(case.label, ours, peers))
    return rows


def _fmt(seconds):
    if seconds is None:
        return "-"
    if seconds < 1e-3:
        return f"{seconds * 1e6:.0f} us"
    if seconds < 1:
        return f"{seconds * 1e3:.1f} ms"
    return f"{seconds:.2f} s"


def _ratio(peer, ours):
    if peer.median is None or ours.median is None:
        return ""
    if ours.median == 0:
        return "inf" if peer.median > 0 else ""
    return f"{peer.median / ours.median:.1f}x"


def format_table(rows, clock="cpu"):
    """The rows as a plain-text table: our time, then each peer's time and its ratio to ours.

    A ratio above 1 means the peer took longer than we did.  A peer whose Singular
    clock read 0 (under one 10 ms tick) shows ``0 us``: measure it with ``inner``.
    Below the table, the notes of timed peer measurements (the order
    :func:`best_order` chose); the peers' process start-up is never in their times.
    """
    peer_names = []
    for row in rows:
        peer_names += [n for n in row.peers if n not in peer_names]
    header = ["case", f"ours ({clock})"]
    for name in peer_names:
        header += [name, "/ours"]
    lines = [header]
    for row in rows:
        line = [row.label, _fmt(row.ours.median) if row.ours.median is not None
                else row.ours.note]
        for name in peer_names:
            m = row.peers.get(name, Measurement(note=""))
            line += [_fmt(m.median) if m.median is not None else m.note, _ratio(m, row.ours)]
        lines.append(line)
    widths = [max(len(str(line[i])) for line in lines) for i in range(len(header))]
    out = []
    for k, line in enumerate(lines):
        cells = [str(c).ljust(w) if i == 0 else str(c).rjust(w)
                 for i, (c, w) in enumerate(zip(line, widths))]
        out.append("  ".join(cells).rstrip())
        if k == 0:
            out.append("  ".join("-" * w for w in widths))
    # notes of measurements that have a time (best_order's choice of order)
    shown = set()
    for row in rows:
        for name, m in row.peers.items():
            if m.median is not None and m.note and id(m) not in shown:
                shown.add(id(m))
                out.append(f"  {row.label}, {name}: {m.note}")
    return "\n".join(out)


def print_table(rows, clock="cpu", file=None):
    """Print :func:`format_table` (to stdout by default)."""
    print(format_table(rows, clock), file=file or sys.stdout)


def _demo():
    import json

    from trigfactor import TrigRing, factor

    names = ["ca", "sa", "cb", "sb"]
    f = ("72900*ca**4 - 5940*ca**3*cb - 215280*ca**2*cb**2 - 5940*ca*cb**3 + 72900*cb**4"
         " + 63661*ca**2 + 12122*ca*cb + 63661*cb**2 - 57600")
    J = [f, "ca**2 + sa**2 - 1", "cb**2 + sb**2 - 1"]
    R = TrigRing(["a", "b"])
    trig_f = R.parse(f.replace("ca", "cos(a)").replace("cb", "cos(b)"))
    data = json.loads((Path(__file__).resolve().parent.parent / "tests" / "data" /
                       "reference_factor.json").read_text())
    numerator = next(c for c in data["cases"] if c["name"] == "half_tangent_appendix_b")
    large = next(c for c in data["cases"] if c["name"] == "random_product_large")
    cases = [
        Case("Appendix B J: minimal primes (peers only)",
             peers={"Singular GTZ": peer("singular", "minimal_primes", J, names, inner=10),
                    "Singular Char": peer("singular", "minimal_primes", J, names,
                                          method="Char"),
                    "M2": peer("macaulay2", "minimal_primes", J, names, inner=5)}),
        Case("Appendix B f: trig factor vs peers' half-tangent factorize",
             ours=lambda: factor(trig_f),
             peers={"Singular": peer("singular", "factorize", numerator["poly"],
                                         numerator["variables"], inner=200),
                    "M2": peer("macaulay2", "factorize", numerator["poly"],
                               numerator["variables"], inner=200)}),
        Case(f"{large['terms']}-term product in 5 variables: factorize (peers only)",
             peers={"Singular": peer("singular", "factorize", large["poly"],
                                         large["variables"], inner=20),
                    "M2": peer("macaulay2", "factorize", large["poly"], large["variables"],
                               inner=20)}),
    ]
    print_table(run_cases(cases, repeat=7))


if __name__ == "__main__":
    _demo()
