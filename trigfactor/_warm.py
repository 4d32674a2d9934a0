"""The warm-up of an isolation server (:mod:`trigfactor.isolation`): one small call of each
kind, so that the lazy imports and first-use set-up are done once in the server and not
again in every child forked from it (a small ``factor`` in a child: 72 ms from a cold
server, 37 ms from a warm one)."""

from __future__ import annotations

__all__ = ["run"]


def run() -> None:
    """Factor, decompose, eliminate and solve one small system (in the server itself)."""
    from trigfactor import TrigRing, factor, resultant
    R = TrigRing(["u", "v"], ["M"])
    factor(R("cos(u)**2 - cos(v)**2"))
    resultant(R("M - cos(u)"), R("M**2 - 1/4"), "M")
    I = R.ideal(["cos(u) - M", "cos(v) - M", "4*M**2 - 1"])
    for P in I.minimal_primes():
        P.trig_generators()
    I.primary_decomposition()
    I.eliminate("M")
    (I + ["sin(u) - sin(v)"]).real_solutions()
