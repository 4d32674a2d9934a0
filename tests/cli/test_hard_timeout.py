"""``--timeout S`` of both command lines is a hard limit (issue 15): the library's checks,
then ``SIGALRM`` for Python code between them, then a watchdog process for one FLINT call
that runs on (python-flint keeps the GIL, so no thread of the process could act).

No test times the machine: each run would take far more than 10 s (the four-rung ladder ran
past 110 s; a 90-digit semiprime keeps FLINT's quadratic sieve busy for minutes), its limit
is 1 s, and the only bound asserted is a generous one (8 s, Python's start included).
"""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from trigfactor import CommandTimeLimit, TimeoutExceeded

ROOT = Path(__file__).resolve().parents[2]
BOUND = 8.0
#: a product of two primes of 45 and 46 digits (sympy's nextprime of 10**44 and 3*10**45):
#: FLINT's factoring takes minutes on it
SEMIPRIME = ("100000000000000000000000000000000000000000031 * "
             "3000000000000000000000000000000000000000000019")


def _run(*argv):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    t0 = time.monotonic()
    proc = subprocess.run([sys.executable, *argv], capture_output=True, text=True, env=env,
                          timeout=120)
    return proc, time.monotonic() - t0


def test_watchdog_ends_one_long_flint_call():
    script = (f"import flint\nfrom trigfactor import CommandTimeLimit\n"
              f"n = flint.fmpz({SEMIPRIME.replace(' * ', ') * flint.fmpz(')})\n"
              f"with CommandTimeLimit(1, 'demo: timeout: ') as limit:\n"
              f"    limit.note('factoring   a 90-digit\\nnumber')\n"
              f"    print(n.factor())\n")
    proc, wall = _run("-c", script)
    assert proc.returncode == -signal.SIGKILL and proc.stdout == "", proc
    assert proc.stderr == ("demo: timeout: time limit of 1 s exceeded during: factoring a "
                           "90-digit number (stopped inside one uninterruptible FLINT call)\n")
    assert wall < BOUND


def test_alarm_stops_python_code_between_checks():
    script = ("from trigfactor import CommandTimeLimit, TimeoutExceeded\n"
              "try:\n"
              "    with CommandTimeLimit(1, 'demo: ') as limit:\n"
              "        limit.note('spinning')\n"
              "        while True:\n"
              "            pass\n"
              "except TimeoutExceeded as exc:\n"
              "    print(exc, exc.limit)\n")
    proc, wall = _run("-c", script)
    assert proc.returncode == 0, proc
    assert proc.stdout == "time limit of 1 s exceeded in spinning: stopped by the command's " \
                          "time limit 1\n"
    assert wall < BOUND


def test_backstops_are_armed_and_removed_in_process():
    before = signal.getsignal(signal.SIGALRM)
    with CommandTimeLimit(600, "demo: ") as limit:
        assert signal.getsignal(signal.SIGALRM) == limit._ring
        proc = limit._proc
        assert proc is not None and proc.poll() is None       # the watchdog waits
    assert signal.getsignal(signal.SIGALRM) is before
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
    assert proc.returncode == 0                               # ended by the pipe's end of file
    with CommandTimeLimit(600, "demo: ", hard=False) as limit:  # main([...]) from Python
        assert signal.getsignal(signal.SIGALRM) is before and limit._proc is None
        assert 0 < limit.remaining() <= 600


def test_mechanisms_analyze_stops_at_its_limit():
    proc, wall = _run("-m", "mechanisms.cli", "analyze", str(ROOT / "tests/data/ladder4.toml"),
                      "--timeout", "1", "--json")
    assert proc.returncode in (1, -signal.SIGKILL) and proc.stdout == "", proc
    last = proc.stderr.strip().splitlines()[-1]
    assert last.startswith("mechanisms: error: time limit of 1 s exceeded"), proc.stderr
    assert "building" in proc.stderr and wall < BOUND


def test_trigfactor_decompose_stops_at_its_limit():
    loop = ["cos(a) + cos(b) + cos(c) + cos(d) + cos(e) - 1",
            "sin(a) + sin(b) + sin(c) + sin(d) + sin(e)"]
    proc, wall = _run("-m", "trigfactor.cli", "decompose", *loop, "--angles", "a,b,c,d,e",
                      "--timeout", "1", "--progress")
    assert proc.returncode in (3, -signal.SIGKILL) and proc.stdout == "", proc
    last = proc.stderr.strip().splitlines()[-1]
    assert last.startswith("trigfactor decompose: timeout: time limit of 1 s exceeded"), last
    assert wall < BOUND


def test_a_negative_timeout_is_one_line(capsys):
    from trigfactor.cli import main
    assert main(["factor", "cos(x)", "--angles", "x", "--timeout", "-1"]) == 2
    assert capsys.readouterr().err == ("trigfactor factor: error: --timeout must be a number "
                                       "of seconds >= 0, not -1\n")


def test_timeout_exceeded_is_what_the_alarm_raises():
    limit = CommandTimeLimit(2, "demo: ", hard=False)
    limit.note("step")
    with pytest.raises(TimeoutExceeded) as info:
        limit._ring(signal.SIGALRM, None)
    assert info.value.limit == 2 and info.value.steps == ["step"]
