"""Issue 15's long runs through the API: each would take far more than 10 s (1200 real
points; the 5-angle loop ran past 120 s), with ``timeout=1`` each stops well before 8 s and
reports progress on the way.  No test times the machine: 8 s is a generous bound."""

import time

import pytest

from trigfactor import TimeoutExceeded, TrigRing

BOUND = 8.0


def _stops(call):
    messages = []
    t0 = time.monotonic()
    with pytest.raises(TimeoutExceeded) as info:
        call(messages.append)
    assert time.monotonic() - t0 < BOUND
    assert info.value.limit == 1 and messages
    return info.value, messages


def test_real_solutions_of_1200_points_stop():
    I = TrigRing(["x", "y"]).ideal(["cos(20*x)", "cos(15*y)"])     # 40 * 30 real points
    exc, messages = _stops(lambda say: I.real_solutions(timeout=1, progress=say))
    assert exc.steps[0] == "real_solutions"
    assert any("shape position of 1200 points" in m for m in messages)


def test_five_angle_loop_stops():
    R = TrigRing(["a", "b", "c", "d", "e"])
    I = R.ideal(["cos(a) + cos(b) + cos(c) + cos(d) + cos(e) - 1",
                 "sin(a) + sin(b) + sin(c) + sin(d) + sin(e)"])
    exc, messages = _stops(lambda say: I.minimal_primes(timeout=1, progress=say))
    assert exc.steps[0] == "minimal_primes"
    assert any("half-tangent chart 1 of" in m for m in messages)
