"""``timeout=`` of the public calls is a hard limit (trigfactor.isolation): the call runs in a
child of a single-threaded point server, killed at the limit.

The long call is one FLINT resultant of two dense polynomials (degree 14 in two variables,
three harmonics of the angle): in the process it runs for minutes (31 s at degree 11,
past 100 s at degree 14 on the 2-core machine), and the library's own check can only
follow it.  No test times the machine: the bounds are generous (limit + 4 s)."""

import gc
import os
import threading
import time

import pytest

from trigfactor import TimeoutExceeded, TrigRing, factor, hard_limit, in_process, resultant
from trigfactor.errors import timeout_step
from trigfactor.isolation import CAN_ISOLATE, PointServer, isolating, start
from trigfactor.pickling import dumps

pytestmark = pytest.mark.skipif(not CAN_ISOLATE, reason="no os.fork: calls run in the process")

R = TrigRing(["x"], ["a", "b"])


def _dense(d, coeff, trig):
    return R(" + ".join(f"{coeff(i, j)}*a**{i}*b**{j}*{trig}({k}*x)" for i in range(d)
                        for j in range(d) for k in range(3) if i + j + k <= d) + " + 1")


P = _dense(14, lambda i, j: (3 * i + j) % 7 + 1, "cos")
Q = _dense(14, lambda i, j: (5 * i + 2 * j) % 11 - 5, "sin")


def _children():
    """Pids of this process's children that are not yet reaped (zombies included)."""
    me = str(os.getpid())
    out = set()
    for pid in os.listdir("/proc"):
        if pid.isdigit():
            try:
                with open(f"/proc/{pid}/stat") as fh:
                    if fh.read().rsplit(")", 1)[1].split()[1] == me:
                        out.add(int(pid))
            except OSError:
                pass
    return out


def test_one_long_flint_call_is_stopped_at_its_limit_naming_the_step():
    start()                                    # the server's start-up is not what is tested
    t0 = time.monotonic()
    with pytest.raises(TimeoutExceeded) as info:
        resultant(P, Q, "a", timeout=1)
    assert time.monotonic() - t0 < 1 + 4
    assert info.value.steps == ["resultant"] and info.value.limit == 1
    assert "time limit of 1 s exceeded in resultant" in str(info.value)


@hard_limit()
@timeout_step("outer", limit="timeout")
def _nested_long_call(p, q, *, timeout=None, progress=None):
    progress("the big resultant")
    return _inner(p, q)


@timeout_step("inner")
def _inner(p, q):
    return p._poly.resultant(q._poly, "a")


def test_the_kill_names_the_steps_and_the_last_progress_line():
    # the steps entered in the child and its progress lines are streamed to the server,
    # which names them when it kills the child inside the FLINT call
    messages = []
    with pytest.raises(TimeoutExceeded) as info:
        _nested_long_call(P, Q, timeout=0.5, progress=messages.append)
    assert info.value.steps == ["outer", "inner", "the big resultant"]
    assert info.value.limit == 0.5 and messages == ["the big resultant"]


def test_isolated_results_are_those_of_the_process():
    S = TrigRing(["x", "y"], ["L"])
    gens = ["cos(x) - L", "cos(y) - L", "4*L**2 - 1"]
    with in_process():
        here = S.ideal(gens).minimal_primes()
        mine = S.ideal(["cos(x) - cos(y)"]).primary_decomposition()
    there = S.ideal(gens).minimal_primes(timeout=60)
    assert there == here and there.strategy == here.strategy
    assert [P._gb_cache for P in there] == [P._gb_cache for P in here]
    assert all(P.ring is S for P in there)          # the ring is interned again
    assert [[str(g) for g in P.trig_generators()] for P in there] == \
        [[str(g) for g in P.trig_generators()] for P in here]
    theirs = S.ideal(["cos(x) - cos(y)"]).primary_decomposition(timeout=60)
    assert theirs == mine
    p = S("cos(x)**2 - cos(y)**2")
    assert factor(p, timeout=60) == factor(p)
    # a hand-derived value: Res_L(L - cos x, L^2 - 1/4) = cos(x)^2 - 1/4
    assert resultant(S("L - cos(x)"), S("L**2 - 1/4"), "L", timeout=60) == S("cos(x)**2 - 1/4")
    pts = S.ideal(gens + ["sin(x) - sin(y)"]).real_solutions(timeout=60)
    assert sorted((round(v["x"], 9), round(v["L"], 9)) for v in pts) == \
        sorted((round(s * 1.0471975511965976 * k, 9), 0.5 if k == 1 else -0.5)
               for k in (1, 2) for s in (1, -1))
    assert [str(b) for b in pts[0].balls.values()] == \
        [str(b) for b in S.ideal(gens + ["sin(x) - sin(y)"]).real_solutions()[0].balls.values()]


def test_progress_lines_arrive_in_the_calling_thread():
    S = TrigRing(["x", "y"])
    messages, threads = [], []

    def say(message):
        messages.append(message)
        threads.append(threading.current_thread())
    S.ideal(["cos(x) - cos(y)", "sin(x) + sin(2*y)"]).minimal_primes(timeout=60, progress=say)
    assert messages and set(threads) == {threading.current_thread()}


def test_errors_of_the_call_come_back_as_they_are():
    with pytest.raises(ValueError, match="strategy"):
        R.ideal(["a"]).minimal_primes(timeout=10, strategy="nope")
    with pytest.raises(ValueError, match="timeout"):
        R.ideal(["a"]).minimal_primes(timeout=-1)
    with pytest.raises(TimeoutExceeded) as info:          # the child's own check, named
        R.ideal([P * Q]).minimal_primes(timeout=0)
    assert info.value.steps[:2] == ["minimal_primes", "factor strategy"]


def test_a_lock_held_by_another_thread_does_not_reach_the_isolated_call():
    # the server is a fresh interpreter and its children its forks: a thread of this
    # process holding a lock (here the logging module's, taken by every handler) is
    # never copied into them
    import logging
    held, release = threading.Event(), threading.Event()

    def hold():
        with logging._lock:
            held.set()
            release.wait(60)
    holder = threading.Thread(target=hold)
    holder.start()
    held.wait(10)
    try:
        server = PointServer()                 # started while the lock is held
        assert server.call(factor, (R("cos(x)**2 - a**2"),), {"timeout": 30},
                           time.monotonic() + 30) == factor(R("cos(x)**2 - a**2"))
        server.close()
    finally:
        release.set()
        holder.join()


def test_no_nesting_and_no_process_left_behind():
    before = _children()
    server = PointServer()
    # inside an isolated call, calls run in the process
    assert server.call(isolating, (), {}, None) is False
    with pytest.raises(TimeoutExceeded):
        server.call(resultant, (P, Q, "a"), {"timeout": 0.5}, time.monotonic() + 0.5)
    server.close()
    gc.collect()
    assert _children() <= before
    with in_process():
        assert not isolating()


def test_flint_objects_round_trip_exactly():
    import pickle

    import flint
    ball = flint.arb(2).sqrt() * 10 ** 30
    back = pickle.loads(dumps([ball, flint.acb(1, ball), P._poly]))
    assert back[0].mid() == ball.mid() and back[0].rad() == ball.rad()
    assert back[1].imag.rad() == ball.rad() and back[2] == P._poly
    assert back[2].context() is P._poly.context()


def test_progress_holds_the_call_as_in_the_process():
    # the child waits for each progress line's callback: one that waits past the kill
    # leaves the server in step for the next call; one that raises ends the call
    def slow(message):
        time.sleep(1.5)
    with pytest.raises(TimeoutExceeded):
        _nested_long_call(P, Q, timeout=0.2, progress=slow)

    def stop(message):
        raise KeyboardInterrupt
    with pytest.raises(KeyboardInterrupt):
        _nested_long_call(P, Q, timeout=30, progress=stop)
    assert factor(R("cos(x)**2 - a**2"), timeout=30) == factor(R("cos(x)**2 - a**2"))

