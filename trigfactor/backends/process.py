"""Running the reference programs: discovery, process groups, timeouts, result records.

Every back-end script prints ``@@TAG payload`` records and ends with ``@@END``
(:func:`read_records`); a program runs in its own session so that a timeout kills it
and whatever it started (:func:`run_program`).
"""

import functools
import os
import re
import shutil
import signal
import subprocess
from fractions import Fraction

from trigfactor.backends.polytext import multiply_terms
from trigfactor.errors import (BackendError, BackendUnavailableError, IdealError,
                               TimeoutExceeded, VerificationError)

__all__ = ["ExternalProgram", "run_program", "read_records", "check_factorization",
           "order_blocks"]


class ExternalProgram:
    """An installed reference program: where it is, whether it answers, its version.

    Parameters
    ----------
    program : str
        The executable's name on ``PATH`` (``"Singular"``, ``"M2"``).
    version_pattern : str
        A regular expression whose first group is the version in the output of
        ``program --version`` (standard output and error together).
    display : str
        The system's name in messages.
    install : str
        How to install it, for the error raised by :meth:`require`.

    Examples
    --------
    >>> p = ExternalProgram("no-such-program-xyz", r"(\\d+)", "Nothing", "no way")
    >>> p.available()
    False
    >>> p.require()
    Traceback (most recent call last):
    ...
    trigfactor.errors.BackendUnavailableError: Nothing is not installed (no working 'no-such-program-xyz' on PATH); no way
    """

    def __init__(self, program, version_pattern, display, install):
        self.program = program
        self.display = display
        self.install = install
        self._pattern = re.compile(version_pattern)

    def path(self):
        """The executable's path, or None."""
        return shutil.which(self.program)

    @functools.lru_cache(maxsize=None)  # noqa: B019 - a handful of long-lived instances
    def _probe(self, path):
        try:
            out = subprocess.run([path, "--version"], capture_output=True, text=True,
                                 timeout=60, stdin=subprocess.DEVNULL)
        except (OSError, subprocess.SubprocessError):
            return None
        m = self._pattern.search(out.stdout + out.stderr)
        return m.group(1) if m else None

    def available(self):
        """Whether the program is on ``PATH`` and reports a version."""
        path = self.path()
        return bool(path) and self._probe(path) is not None

    def require(self):
        """The executable's path; raise BackendUnavailableError when it is missing or mute."""
        path = self.path()
        if not path or self._probe(path) is None:
            raise BackendUnavailableError(
                f"{self.display} is not installed (no working '{self.program}' on PATH); "
                f"{self.install}")
        return path

    def version(self):
        """The version string (raises BackendUnavailableError when missing)."""
        return self._probe(self.require())


def _kill(proc):
    """Kill the process group we created for ``proc`` (the program and any child), then reap it."""
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    proc.communicate()


def run_program(argv, text, timeout, name):
    """Run ``argv`` with ``text`` on standard input; return (exit status, stdout, stderr).

    The program runs in a new session (its own process group) so that a timeout or an
    interrupt kills it together with whatever it started, and nothing else.
    """
    proc = subprocess.Popen(argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        out, err = proc.communicate(text, timeout=timeout)
    except subprocess.TimeoutExpired:
        _kill(proc)
        raise TimeoutExceeded(f"{name} did not finish within {timeout} s", text) from None
    except BaseException:
        _kill(proc)
        raise
    return proc.returncode, out, err


def read_records(out, name, script):
    """The ``@@TAG payload`` lines a back-end script printed, checked for the final ``@@END``."""
    records = []
    for line in out.splitlines():
        if line.startswith("@@"):
            tag, _, payload = line[2:].partition(" ")
            records.append((tag, payload))
    if not records or records[-1][0] != "END":
        raise BackendError(f"{name} stopped before the end of the script; it printed "
                           f"{out[-500:]!r}", script)
    return records


def check_factorization(constant, factors, terms, n, poly, name):
    """Raise VerificationError unless ``constant * prod(f**k)`` equals ``terms`` exactly."""
    product = {(0,) * n: Fraction(constant)} if constant else {}
    for f, k in factors:
        for _ in range(k):
            product = multiply_terms(product, f)
    if product != terms:
        raise VerificationError(f"{name}'s factors do not multiply back to the input", poly)


def order_blocks(order, n, accepted):
    """An order spec as ``[(name, size), ...]`` covering ``n`` variables, names in ``accepted``.

    A spec is one name (the whole ring), a string of blocks ``"(dp(2),lp(2))"``, or a
    sequence of ``(name, size)`` pairs.  Raises IdealError naming what is accepted.
    """
    blocks = None
    if isinstance(order, str):
        spec = order.strip()
        if spec in accepted:
            return [(spec, n)]
        found = re.findall(r"(\w+)\((\d+)\)", spec)
        if found and re.sub(r"[\s()]", "", spec) == ",".join(f"{b}{k}" for b, k in found):
            blocks = [(b, int(k)) for b, k in found]
    else:
        try:
            blocks = [(str(b), int(k)) for b, k in order]
        except (TypeError, ValueError):
            blocks = None
    if not blocks or not all(b in accepted and k > 0 for b, k in blocks):
        raise IdealError(
            f"Argument 'order' must be one of {', '.join(map(repr, accepted))} or blocks such "
            f"as '(dp(2),lp(2))' or [('dp', 2), ('lp', 2)], not {order!r}.", order)
    if sum(k for _, k in blocks) != n:
        raise IdealError(f"order {order!r} covers {sum(k for _, k in blocks)} variables, "
                         f"the ring has {n}", order)
    return blocks
