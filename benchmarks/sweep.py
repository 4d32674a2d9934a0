"""Sweep throughput on the 8-link: analyses per second per worker, parallel efficiency,
and the cost of Dask and of the per-point child process against the analysis itself.

Measured side by side in one run, wall clock, on the same ``N`` generic points (off the
exceptional line a1 + L1 = a2):

- ``in process``: the analyses in a loop in this process (no child, no Dask);
- ``forked child``: :func:`run_point` in a loop (each analysis in a child forked from
  the thread's warm point server, as every sweep point runs, so it can be killed at its
  timeout; the server is started before the clock, its start-up is printed apart);
- ``Dask, 1 worker`` and ``Dask, 2 workers``: :func:`mechanisms.families.sweep` on local
  clusters started before the clock.

Efficiency with 2 workers = rate(2 workers) / (2 x rate(1 worker)); the Dask overhead per
point = (Dask 1-worker seconds per point) - (forked-child seconds per point); the
utilisation (seconds spent inside the points / (workers x wall)) is the part of the
workers' time Dask keeps busy, which the load of other processes does not bias much.  The load
average is printed: on a shared machine a second core is often not free, and the
efficiency measures the machine as much as the code.

Usage: ``python benchmarks/sweep.py [--points 12]``.
"""

import argparse
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))   # run from a checkout


def _points(n):
    # a1 in 36..54, L1 in 14..34: off a1 + L1 = 75 (the slow exceptional line)
    pts = []
    a1, L1 = 36, 14
    while len(pts) < n:
        if a1 + L1 != 75:
            pts.append({"a1": str(a1), "a2": "75", "L1": str(L1)})
        a1, L1 = 36 + (a1 - 36 + 2) % 19, 14 + (L1 - 14 + 3) % 21
    return pts


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=12)
    args = ap.parse_args(argv)
    import dask
    from distributed import Client, LocalCluster
    from mechanisms.analysis import analyze
    from mechanisms.families.worker import LinkageSource, run_point
    from mechanisms.registry import get_linkage

    pts = _points(args.points)
    plugin = get_linkage("eight-link")
    analyze(plugin.build(**pts[0]))                     # warm-up: imports, compiled code
    t0 = time.perf_counter()
    for p in pts:
        analyze(plugin.build(**p))
    inproc = (time.perf_counter() - t0) / len(pts)
    src = LinkageSource.named("eight-link")
    warm = {"a1": "50", "a2": "75", "L1": "10"}        # not one of the timed points
    t0 = time.perf_counter()
    assert run_point(src, -1, warm)["status"] == "ok"  # starts this thread's point server
    start = time.perf_counter() - t0
    t0 = time.perf_counter()
    for k, p in enumerate(pts):
        assert run_point(src, k, p)["status"] == "ok"
    forked = (time.perf_counter() - t0) / len(pts)

    rates, busy = {}, {}
    for workers in (1, 2):
        with dask.config.set({"logging.distributed": "error"}):
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                   dashboard_address=":0", silence_logs=40)
            client = Client(cluster)
        # warm each worker before the clock (its point server starts at its first point),
        # then the timed sweep of the points
        client.gather([client.submit(run_point, src, -1, warm, workers=[w], pure=False)
                       for w in client.scheduler_info()["workers"]])
        t0 = time.perf_counter()
        futs = [client.submit(run_point, src, k, p, None, "", None, pure=False)
                for k, p in enumerate(pts)]
        recs = client.gather(futs)
        wall = time.perf_counter() - t0
        assert all(r["status"] == "ok" for r in recs)
        rates[workers] = len(pts) / wall
        busy[workers] = sum(r["seconds"] for r in recs) / (workers * wall)
        client.close()
        cluster.close()
    eff = rates[2] / (2 * rates[1])
    load = os.getloadavg() if hasattr(os, "getloadavg") else ("?",) * 3
    print(f"8-link, {len(pts)} generic points at a2 = 75; {os.cpu_count()} cores; load "
          f"average {load[0]:.1f} {load[1]:.1f} {load[2]:.1f} (other processes compete)")
    print(f"{'':28s} {'s/point':>8s} {'points/s':>9s} {'per worker':>11s}")
    print(f"{'in process (no child)':28s} {inproc:8.3f} {1 / inproc:9.2f} {1 / inproc:11.2f}")
    print(f"{'forked child per point':28s} {forked:8.3f} {1 / forked:9.2f} {1 / forked:11.2f}")
    for w in (1, 2):
        print(f"{f'Dask, {w} worker(s)':28s} {1 / rates[w]:8.3f} {rates[w]:9.2f} "
              f"{rates[w] / w:11.2f}")
    print(f"efficiency with 2 workers: {eff:.2f} (target >= 0.8 on 2 free cores)")
    print("worker utilisation (time inside the points / workers x wall): "
          + ", ".join(f"{w} worker(s) {busy[w]:.2f}" for w in (1, 2))
          + " -- what Dask itself loses, whatever the load")
    print(f"a worker's point server starts (and warms on its first point) once: "
          f"{start:.2f} s, not counted above")
    print(f"per point: analysis {inproc:.3f} s, child process {forked - inproc:+.3f} s, "
          f"Dask {1 / rates[1] - forked:+.3f} s "
          f"({(1 / rates[1] - forked) / inproc:+.1%} of the analysis)")


if __name__ == "__main__":
    main()
