"""Resultants of trig polynomials: eliminating a variable or an angle.

``resultant(p, q, "L")`` is the Sylvester resultant in an ordinary variable,
computed by flint on the canonical forms.  ``resultant(p, q, "phi")``
eliminates an angle through the half-tangent chart: it is the resultant in
``t = tan(phi/2)`` of the two numerators, turned back into a trig polynomial
in the remaining angles.  The numerators are taken with their formal degrees
``2 d`` (``d`` the trig degree in ``phi``), so the point ``phi = pi`` (``t``
infinite) is not missed: the resultant vanishes at a value of the other
names exactly when ``p`` and ``q`` have a common zero in ``phi`` there,
``phi = pi`` included.  When both vanish identically at ``phi = pi`` that is
every value, and the resultant is 0; :func:`angle_resultant` then also gives
the resultant of the chart ``phi != pi`` in :attr:`Resultant.chart`.
"""

from __future__ import annotations

from dataclasses import dataclass

import time

from trigfactor.errors import (TimeoutExceeded, TrigFactorError, TrigParseError, deadline_for,
                               timeout_step)
from trigfactor.isolation import hard_limit
from trigfactor.core.element import TrigPoly
from trigfactor.core.cs_form import coefficient_of
from trigfactor.core.half_tangent import numerator, numerator_to_full_angles, tangent_context
from trigfactor.core.ring import TrigRing

__all__ = ["resultant", "angle_resultant", "Resultant"]


@dataclass(frozen=True)
class Resultant:
    """Result of eliminating an angle: ``value`` in the ring without that angle.

    Attributes
    ----------
    value : TrigPoly
        The resultant with the formal degrees: it vanishes exactly where the
        inputs have a common zero in the angle, ``angle = pi`` included (so it
        is 0 when both vanish identically at ``angle = pi``).
    misses_pi : bool
        True when both inputs vanish identically at ``angle = pi``: then
        ``value`` is 0 and only ``chart`` carries information.
    chart : TrigPoly
        The resultant on the half-tangent chart ``angle != pi`` (the numerators
        with their actual degrees): it vanishes where the inputs have a common
        zero with ``angle != pi``.  Equal to ``value`` unless ``misses_pi``.
    """

    value: object
    misses_pi: bool
    chart: object = None


def check_deadline(deadline, what):
    # in the process the limit is checked once the (uninterruptible) FLINT call returns
    if deadline is not None and time.monotonic() > deadline:
        raise TimeoutExceeded(f"{what} ran past its deadline")


@hard_limit()
@timeout_step("resultant", limit="timeout")
def resultant(p: TrigPoly, q: TrigPoly, name: str, *, timeout: float | None = None) -> TrigPoly:
    """Resultant of ``p`` and ``q`` with respect to a variable or an angle.

    Parameters
    ----------
    p, q : TrigPoly
        Elements of one ring.
    name : str
        An ordinary variable (result in the same ring) or an angle (result in
        the ring of the other angles and the variables, via ``t = tan(name/2)``).
    timeout : float, optional
        Seconds; a hard limit (:mod:`trigfactor.isolation`: the resultant is one FLINT
        call, which only an isolated process can stop), past them
        :class:`~trigfactor.errors.TimeoutExceeded` is raised.

    Returns
    -------
    TrigPoly

    Examples
    --------
    >>> from trigfactor import TrigRing, resultant
    >>> R = TrigRing(["x"], ["L"])
    >>> print(resultant(R("L - cos(x)"), R("L**2 - 1/4"), "L"))
    cos(2*x)/2 + 1/4
    >>> R2 = TrigRing(["x", "y"])
    >>> print(resultant(R2("cos(x) - cos(y)"), R2("sin(x)"), "x"))
    2*cos(2*y) - 2

    Both vanish at ``x = pi`` whatever ``y`` is, so the resultant is 0:

    >>> print(resultant(R2("1 + cos(x)"), R2("sin(x)*cos(y)"), "x"))
    0
    """
    for x in (p, q):
        if not isinstance(x, TrigPoly):
            raise TrigFactorError(f"resultant expects TrigPoly arguments, not {type(x).__name__}", x)
    p.ring.check_same(q.ring)
    ring = p.ring
    deadline = deadline_for(timeout)
    if name in ring.variables:
        j = ring.variable_index(name)
        var = ring.generator_names[j]
        res = p._poly.resultant(q._poly, var)
        check_deadline(deadline, "resultant")
        return ring.from_flint(res)
    if name in ring.angles:
        return _angle_resultant(p, q, name, deadline).value
    raise TrigParseError(f"unknown name {name!r}; the ring has angles {list(ring.angles)} "
                         f"and variables {list(ring.variables)}", name)


@hard_limit()
@timeout_step("angle_resultant", limit="timeout")
def angle_resultant(p: TrigPoly, q: TrigPoly, name: str, *,
                    timeout: float | None = None) -> Resultant:
    """Like :func:`resultant` for an angle, returning a :class:`Resultant` with the chart's resultant too.

    ``timeout`` (seconds) as for :func:`resultant`.

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> R = TrigRing(["x"], ["L"])
    >>> res = angle_resultant(R("cos(x) - L"), R("sin(x)"), "x")
    >>> print(res.value)
    4*L**2 - 4
    >>> res.misses_pi
    False
    >>> R2 = TrigRing(["x", "y"])
    >>> r = angle_resultant(R2("1 + cos(x)"), R2("sin(x)*cos(y)"), "x")
    >>> r.misses_pi, str(r.value), str(r.chart)
    (True, '0', '2')
    """
    return _angle_resultant(p, q, name, deadline_for(timeout))


def _angle_resultant(p, q, name, deadline=None):
    ring = p.ring
    k = ring.angle_index(name)
    Np, dp = numerator(p)
    Nq, dq = numerator(q)
    tctx = tangent_context(ring)
    t = tctx.names()[k]
    res = Np.resultant(Nq, t)
    check_deadline(deadline, "resultant")
    drop_p = 2 * dp[k] - int(Np.degrees()[k])
    drop_q = 2 * dq[k] - int(Nq.degrees()[k])
    misses = bool(drop_p and drop_q)
    if not misses:
        # The resultant of the numerators with their formal degrees 2*d also
        # sees the point name = pi (t infinite): multiply by the top coefficient
        # of the other numerator (its value at pi) to the power of the drop.
        if drop_p:
            res = res * coefficient_of(Nq, k, 2 * dq[k]) ** drop_p
        if drop_q:
            res = res * coefficient_of(Np, k, 2 * dp[k]) ** drop_q
    others = [a for a in ring.angles if a != name]
    sub = TrigRing(others, ring.variables,
                   denominators=tuple(d for a, d in zip(ring.angles, ring.denominators) if a != name) or None)
    sctx = tangent_context(sub)
    data = {}
    for e, c in res.to_dict().items():
        e = tuple(int(x) for x in e)
        data[e[:k] + e[k + 1:]] = c
    N = sctx.from_dict(data) if data else sctx.constant(0)
    # Res is homogeneous: Res(N_p / D_p, N_q / D_q) = Res(N_p, N_q) / (D_p^(2 d_q) D_q^(2 d_p))
    # in the formal degrees 2*d of the eliminated t, so each remaining angle
    # carries the exponent d_p,j * 2 d_q,k + d_q,j * 2 d_p,k.
    ek_p = 2 * dp[k] if not misses else int(Np.degrees()[k])
    ek_q = 2 * dq[k] if not misses else int(Nq.degrees()[k])
    e = []
    for j in range(ring.nangles):
        if j == k:
            continue
        e.append(2 * (dp[j] * ek_q + dq[j] * ek_p))
    chart = numerator_to_full_angles(sub, N, tuple(e))
    # Both vanish identically at name = pi: a common zero there for every value
    # of the others, so the resultant with the formal degrees is 0.
    value = sub.zero() if misses else chart
    return Resultant(value, misses, chart)
