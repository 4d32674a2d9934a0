"""Time limits: one spelling, ``timeout=`` in seconds, honoured by every strategy and named in
the error; progress reported when asked.

Two kinds of test, neither timing the machine: ``timeout=0`` (the limit has passed before
the first step, so the first check must raise, whatever the machine's speed), and a small
limit on an input that is slow everywhere (the ideals of issue 15 that Singular does not
finish either), where the only bound on the wall time is a generous one.
"""

import subprocess
import sys
import time

import flint
import pytest

from trigfactor import TimeoutExceeded, TrigRing, factor
from trigfactor.decompose import minimal_primes, primary_decomposition
from trigfactor.groebner import MonomialOrder, groebner

R = TrigRing(["x", "y"], variables=["L"])
#: issue 15: Singular's minAssGTZ does not finish either
SLOW = ["5*sin(y)*L + 6*cos(y) + 9*cos(x + y)*L + 5*sin(x - y)",
        "-2*cos(2*x - y)*L - 5*cos(2*x) - cos(2*y)*L"]
GENEROUS = 30.0      # seconds: "raised", not "raised fast"


def _raises_within(call, limit):
    t0 = time.monotonic()
    with pytest.raises(TimeoutExceeded) as info:
        call()
    assert time.monotonic() - t0 < limit + GENEROUS
    return info.value


@pytest.mark.parametrize("strategy", ["auto", "halftangent", "gtz"])
def test_slow_ideal_honours_timeout_with_every_strategy(strategy):
    exc = _raises_within(lambda: R.ideal(SLOW).minimal_primes(strategy=strategy, timeout=0.5), 0.5)
    assert exc.limit == 0.5 and exc.steps[0] == "minimal_primes"
    assert str(exc).startswith("time limit of 0.5 s exceeded in minimal_primes > ")


@pytest.mark.parametrize("strategy", ["auto", "gtz"])
def test_primary_decomposition_honours_timeout(strategy):
    exc = _raises_within(lambda: R.ideal(SLOW).primary_decomposition(strategy=strategy,
                                                                     timeout=0.5), 0.5)
    assert exc.steps[0] == "primary_decomposition"


def test_factor_strategy_honours_timeout():
    """The "factor" strategy ignored the limit before: a passed limit stops it at once."""
    I = R.ideal(["(cos(x) - 2*L)*(L**2 - 2)*(cos(y) + 3*sin(x))"])
    assert I.minimal_primes(strategy="factor").strategy == "factor"
    exc = _raises_within(lambda: I.minimal_primes(strategy="factor", timeout=0), 0)
    assert exc.steps[:2] == ["minimal_primes", "factor strategy"]


def test_blocks_strategy_honours_timeout():
    I = R.ideal(["cos(x) - L", "cos(y) - L", "4*L**2 - 1"])
    assert I.minimal_primes().strategy == "blocks"
    exc = _raises_within(lambda: I.minimal_primes(strategy="blocks", timeout=0), 0)
    assert "blocks" in exc.steps


def test_engine_entry_points_take_timeout():
    ctx = flint.fmpq_mpoly_ctx.get(R.generator_names, "degrevlex")
    polys = [ctx.from_dict(R(p).poly.to_dict()) for p in SLOW]
    circles = [("c_x", "s_x"), ("c_y", "s_y")]
    for call in (lambda: minimal_primes(polys, circles, timeout=0.3),
                 lambda: primary_decomposition(polys, circles, timeout=0.3)):
        exc = _raises_within(call, 0.3)
        assert exc.limit == 0.3


def test_groebner_buchberger_and_ideal_operations_take_timeout():
    ctx = flint.fmpq_mpoly_ctx.get(tuple(f"x{i}" for i in range(7)), "degrevlex")
    x = ctx.gens()
    n = 6    # katsura(6): far longer than one pass of the pair loop anywhere
    u = lambda i: x[abs(i)] if abs(i) <= n else 0
    polys = [sum(u(j) for j in range(-n, n + 1)) - 1]
    polys += [sum(u(j) * u(i - j) for j in range(-n, n + 1)) - u(i) for i in range(n)]
    with pytest.raises(TimeoutExceeded, match="Gröbner"):
        groebner(polys, MonomialOrder.lex(ctx.names()), timeout=0, method="buchberger")
    I = R.ideal(SLOW)
    for call in (lambda: I.groebner(order="lex", timeout=0), lambda: I.dimension(timeout=0),
                 lambda: I.saturate("L", timeout=0), lambda: I.eliminate("L", timeout=0),
                 lambda: I.quotient("L", timeout=0),
                 lambda: I.intersect(R.ideal(["L"]), timeout=0)):
        _raises_within(call, 0)


def test_real_solutions_honour_timeout_and_report_progress():
    I = TrigRing(["x"], ["L"]).ideal(["L**2 - 2", "cos(x) - L/2"])
    messages = []
    sols = I.real_solutions(progress=messages.append, timeout=60)
    assert len(sols) == 4 and messages          # L = +-sqrt(2), cos(x) = L/2, sin(x) = +-...
    exc = _raises_within(lambda: TrigRing(["x"], ["L"]).ideal(["L**3 - 2", "cos(x) - L/2"])
                         .real_solutions(timeout=0), 0)
    assert exc.steps[0] == "real_solutions"


def test_factor_takes_timeout():
    p = R("(cos(x) - 2*L)**3*(sin(x + y) - L)")
    assert len(factor(p, timeout=60).factors) == 2
    exc = _raises_within(lambda: factor(p, timeout=0), 0)
    assert exc.steps == ["factor"]


def test_bad_timeouts_are_rejected():
    for bad in (-1, "5", float("nan")):
        with pytest.raises(ValueError, match="timeout"):
            R.ideal(SLOW).minimal_primes(timeout=bad)


def test_progress_reports_charts_and_verification():
    messages = []
    R.ideal(["cos(x) + cos(y) - L", "sin(x) - sin(y)", "L**2 - 1"]).minimal_primes(
        strategy="halftangent", progress=messages.append)
    assert any("half-tangent chart 1 of" in m for m in messages)
    assert any(m.strip().startswith("verifying") for m in messages)


def _cli(module, *args):
    return subprocess.run([sys.executable, "-m", module, *args], capture_output=True, text=True,
                          timeout=120)


def test_trigfactor_cli_timeout_names_the_step():
    proc = _cli("trigfactor.cli", "decompose", *SLOW, "--angles", "x,y", "--vars", "L",
                "--timeout", "0.5", "--progress")
    assert proc.returncode == 3 and proc.stdout == ""
    last = proc.stderr.strip().splitlines()[-1]
    assert last.startswith("trigfactor decompose: timeout: time limit of 0.5 s exceeded in "
                           "minimal_primes > ")
    assert "half-tangent chart 1 of 4" in proc.stderr         # --progress: lines from the start
    proc = _cli("trigfactor.cli", "factor", "cos(x)**2 - cos(y)**2", "--angles", "x,y",
                "--timeout", "0")
    assert proc.returncode == 3 and "exceeded in factor" in proc.stderr


def test_mechanisms_cli_timeout_names_the_step():
    proc = _cli("mechanisms.cli", "analyze", "four-bar", "--timeout", "0")
    assert proc.returncode == 1 and proc.stdout == ""
    last = proc.stderr.strip().splitlines()[-1]
    assert last.startswith("mechanisms: error: time limit of 0 s exceeded in ")
