"""Helpers shared by the decomposition tests: ideals in text, equality both ways, Singular.

``same(A, B, w)`` is ideal equality by membership both ways (reduced grevlex bases in the
working context ``w``); ``assert_match`` pairs two lists of primes one to one;
``singular_primes`` runs Singular's ``minAssGTZ`` (skip the test with ``needs_singular``
when it is not installed).
"""

import flint
import pytest

from trigfactor.backends import parse_poly, singular
from trigfactor.groebner.ideal_ops import contains_all, gb, to_context, working_context

__all__ = ["needs_singular", "text", "from_text", "same", "assert_match", "singular_primes"]

needs_singular = pytest.mark.skipif(not singular.available(),
                                    reason="Singular is not installed (apt-get install singular)")


def text(p):
    """A flint polynomial as text Singular and sympy read (``**`` for powers)."""
    return str(p).replace("^", "**")


def from_text(strings, names):
    """Polynomials (text) as ``fmpq_mpoly`` of the working context on ``names``."""
    ctx = working_context(names)
    return [ctx.from_dict({e: flint.fmpq(c.numerator, c.denominator)
                           for e, c in parse_poly(s, list(names)).items()}) for s in strings]


def same(A, B, w):
    """Ideal equality, both ways, of two lists of polynomials (any contexts with w's names)."""
    A = gb([to_context(p, w) for p in A], w)
    B = gb([to_context(p, w) for p in B], w)
    return contains_all(A, B, w) and contains_all(B, A, w)


def assert_match(ours, theirs, names):
    """The two lists of primes are equal as sets of ideals (one to one)."""
    w = working_context(names)
    assert len(ours) == len(theirs), (len(ours), len(theirs))
    left = list(range(len(theirs)))
    for P in ours:
        hits = [j for j in left if same(P, theirs[j], w)]
        assert len(hits) == 1, f"no unique match for {P}"
        left.remove(hits[0])


def singular_primes(polys, names, order=None, method="GTZ", timeout=120):
    """Singular's ``minAssGTZ`` (or ``minAssChar``, ...) of the polynomials (any context on
    ``names``), as lists of ``fmpq_mpoly`` in the working context on ``names``; ``order`` is
    Singular's ring order (its speed depends on it)."""
    ref = singular.minimal_primes([text(p) for p in polys], list(order or names), method,
                                  timeout=timeout)
    return [from_text(P, names) for P in ref]
