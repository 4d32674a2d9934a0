"""Decomposition layer: prime and primary decomposition of polynomial ideals.

:mod:`trigfactor.decompose.dispatch` holds the public entry points,
:mod:`~trigfactor.decompose.results` the result types and
:mod:`~trigfactor.decompose.verify` the checks every answer passes; each strategy has its
own module (``charts``, ``split``, ``block_plan`` and ``blocks``, ``graphs``, ``curves``,
``certify``, ``primary``, ``lifted``).  The names of the old flat module ``trigfactor.decompose``
are re-exported here.
"""

from trigfactor.decompose.block_plan import angle_blocks
from trigfactor.decompose.dispatch import (RADICAL_SECONDS, RADICAL_SHARE, STRATEGIES,
                                           krull_bound, minimal_primes, primary_decomposition)
from trigfactor.decompose.results import Component, Decomposition
from trigfactor.decompose.verify import (check_lift_certificate, verify_minimal_primes,
                                         verify_primary)

__all__ = ["Component", "Decomposition", "minimal_primes", "primary_decomposition",
           "verify_minimal_primes", "verify_primary", "check_lift_certificate", "krull_bound",
           "STRATEGIES", "RADICAL_SHARE", "RADICAL_SECONDS", "angle_blocks"]
