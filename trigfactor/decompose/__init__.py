"""Decomposition layer: prime and primary decomposition of polynomial ideals.

:mod:`trigfactor.decompose.dispatch` holds the public entry points and the result types;
each strategy has its own module (``charts``, ``split``, ``blocks``, ``graphs``,
``curves``, ``certify``, ``primary``).  The names of the old flat module
``trigfactor.decompose`` are re-exported here.
"""

from trigfactor.decompose.dispatch import (RADICAL_SECONDS, RADICAL_SHARE, STRATEGIES, Component,
                                           Decomposition, check_lift_certificate, krull_bound,
                                           minimal_primes, primary_decomposition,
                                           verify_minimal_primes, verify_primary)

__all__ = ["Component", "Decomposition", "minimal_primes", "primary_decomposition",
           "verify_minimal_primes", "verify_primary", "check_lift_certificate", "krull_bound",
           "STRATEGIES", "RADICAL_SHARE", "RADICAL_SECONDS"]
