"""Concurrent use from threads: the engine's shared caches (keyed by object identity) must not
mix computations.  Decompositions and analyses run in several threads at once, on fresh
rings and on one shared ring, and every result must equal the one computed alone."""

import json
from concurrent.futures import ThreadPoolExecutor

from mechanisms.analysis import analyze
from mechanisms.linkages.four_bar import FourBar
from trigfactor import TrigRing

SYSTEMS = [
    ["cos(x) + cos(y) - 1", "sin(x) - sin(y)"],
    ["(cos(x) - cos(y))*(sin(x) + 1/2)", "cos(2*x) - cos(y)"],
    ["cos(x)*cos(y) - 1/4", "sin(x + y)"],
    ["L*cos(x) - cos(y)", "L**2 - 2", "sin(x - y) - L*sin(y)"],
]


def _primes(gens, ring=None):
    R = ring or TrigRing(["x", "y"], ["L"])
    comps = R.ideal(gens).minimal_primes()
    return sorted(tuple(sorted(str(g) for g in P.trig_generators())) for P in comps)


def _report(kind):
    params = {"crossed": dict(ground=4, crank=1, coupler=4, rocker=1),
              "grashof": dict(ground=4, crank=2, coupler=3, rocker=4)}[kind]
    r = analyze(FourBar().build(**params))
    d = r.to_dict()
    d.pop("timings", None)
    return json.dumps(d, sort_keys=True)


def test_decompositions_from_threads_match_sequential():
    alone = [_primes(g) for g in SYSTEMS]
    shared = TrigRing(["x", "y"], ["L"])
    jobs = [(g, None) for g in SYSTEMS] * 2 + [(g, shared) for g in SYSTEMS] * 2
    with ThreadPoolExecutor(max_workers=6) as pool:
        got = list(pool.map(lambda job: _primes(*job), jobs))
    assert got == alone * 4


def test_analyses_from_threads_match_sequential():
    kinds = ["crossed", "grashof"]
    alone = {k: _report(k) for k in kinds}
    with ThreadPoolExecutor(max_workers=4) as pool:
        got = list(pool.map(_report, kinds * 2))
    assert got == [alone[k] for k in kinds * 2]
