"""The cheaper self-checks of small systems (issue 16), against Singular and by hand.

Two fast paths: a linear leading coefficient ``h`` is saturated by directly (Bayer's
trick) instead of the Hilbert-series non-zero-divisor test, in the GTZ leaves of the
splitting search and in ``certify_prime``; and a principal chart component ``<f>`` is
``h``-saturated when ``gcd(f, h) = 1`` (``check_lift_certificate``).  References:
Singular's ``minAssGTZ`` of the same ideals, and primality decided by hand.
"""

import pytest
from ideal_helpers import assert_match, needs_singular, singular_primes

from trigfactor.decompose.certify import certify_prime
from trigfactor.decompose.dispatch import minimal_primes
from trigfactor.groebner.ideal_ops import gb, working_context

NAMES = ("x", "y", "z")


def _ideal(build, names=NAMES):
    ctx = working_context(names)
    return ctx, build(*ctx.gens())


@pytest.mark.parametrize("build, prime", [
    (lambda x, y, z: [x * y - 1], True),                  # h = y, a non-zero-divisor
    (lambda x, y, z: [x * y - z, x * z - y ** 2], False),  # x (y^2 - z^2) ... : not prime
    (lambda x, y, z: [x * y, x ** 2], False),              # y kills x, x not in it
    (lambda x, y, z: [x * (y - 1), x ** 2], False),        # the same with h = y - 1
    (lambda x, y, z: [(y + z) * x - 1, z ** 2 - 2], True),  # h = y + z: x = 1/(y + z)
])
def test_certify_prime_with_linear_leading_coefficients(build, prime):
    """Hand-derived: each ideal's block basis has linear leading coefficients, so the
    saturation decides; a zero-divisor ``h`` must still disprove (``False``)."""
    ctx, polys = _ideal(build)
    assert certify_prime(gb(polys, ctx), ctx) is prime


GTZ_CASES = [
    lambda x, y, z: [x * y - x, x * z - x],
    lambda x, y, z: [x ** 2 * y - x * y, x * y ** 2 - x * y, z * x - z],
    lambda x, y, z: [(x - y) * (y + z - 1), (x + z) * (x - 1)],
    lambda x, y, z: [x * y * z - 1 + x, (y - 2) * (x - z)],
]


@needs_singular
@pytest.mark.parametrize("build", GTZ_CASES)
def test_gtz_leaves_with_linear_saturations_equal_singular(build):
    """No circles: the splitting search's GTZ leaves run (with linear leading
    coefficients of their block bases); the primes are Singular's."""
    ctx, polys = _ideal(build)
    ours = [c.prime for c in minimal_primes(polys, strategy="gtz")]
    assert_match(ours, singular_primes(polys, NAMES), NAMES)


CIRCLE_NAMES = ("c1", "s1", "c2", "s2")
CIRCLE_CASES = [
    # parallelogram four-bar 4, 2, 4, 2 (crank angle 1, coupler angle 2)
    lambda c1, s1, c2, s2: [c2 * c1 - 2 * c2 - c1 + s2 * s1 + 2],
    # kite 2, 2, 4, 4
    lambda c1, s1, c2, s2: [2 * c1 * c2 + 2 * s1 * s2 - 2 * c1 - 4 * c2 + 3],
    # a component with a factor 1 + c1 beside one coprime to it
    lambda c1, s1, c2, s2: [(c1 + 1) * (c1 - c2)],
    lambda c1, s1, c2, s2: [(c1 + 1) * (s2 - s1), c2 * (c1 + 1) - c1 - 1],
]


@needs_singular
@pytest.mark.parametrize("build", CIRCLE_CASES)
def test_principal_chart_components_equal_singular(build):
    """Half-tangent charts whose components are principal: the gcd certificate and the
    saturation path give the minimal primes Singular gives (with the circles)."""
    ctx, polys = _ideal(build, CIRCLE_NAMES)
    c1, s1, c2, s2 = ctx.gens()
    ours = [c.prime for c in minimal_primes(polys, [("c1", "s1"), ("c2", "s2")])]
    circles = [c1 ** 2 + s1 ** 2 - 1, c2 ** 2 + s2 ** 2 - 1]
    assert_match(ours, singular_primes(polys + circles, CIRCLE_NAMES), CIRCLE_NAMES)
