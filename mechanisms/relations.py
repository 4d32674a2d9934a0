"""Linear angle relations of a component, and exact real solving in the angles they leave free.

A prime of the loop equations often contains linear relations between its angles
(``phi_a + psi_a = 0`` on the kite, ``phi_a + phi_b = pi`` on the double parallelogram).
:func:`linear_relations` finds the relations ``a = c``, ``a +- b = c`` (``c`` in
``{0, pi}``) by ideal membership.

Such relations, and the rational slices ``cos a = c, sin a = s`` of the real-point search,
let the engine solve in fewer angles.  When an ideal ``S`` contains ``x = e.y + theta``
(``e`` integer, ``y`` the remaining angles, ``theta`` a rational point of the circle), its
points are the graph of that map over the points of ``S'``, the ideal of the other angles
obtained by substituting ``cos x = cos(e.y) cos theta - sin(e.y) sin theta`` and
``sin x = ...`` in every generator: ``V(S) -> V(S')`` is one-to-one, so ``S'`` has the same
dimension and ``S'.real_solutions`` gives every real point of ``S``.  The eliminated angles
are then ``e.y + theta`` evaluated on the engine's certified enclosures (``arb`` balls), so
every value keeps certified digits.

Examples
--------
>>> from trigfactor import TrigRing
>>> R = TrigRing(["x", "y"], ["L"])
>>> sub = Substitution(R)
>>> sub.add_relation((("x", "y"), "+", 1))      # x + y = pi
True
>>> S = Reduced(R, [R("L - 2*cos(y)"), R("cos(x) + cos(y)"), R("sin(x) - sin(y)"),
...                 R("cos(y) - sin(y)")], sub)
>>> S.ring.angles, S.dimension()
(('x',), 0)
>>> [(round(p["x"], 9), round(p["y"], 9), round(p["L"], 9)) for p in S.real_solutions([R("L")])]
[(2.35619449, 0.785398163, 1.414213562)]
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

from .deadline import Deadline

__all__ = ["linear_relations", "reflected_relations", "relation_polys", "relation_elements", "Substitution", "Reduced",
           "CertifiedPoint"]


class CertifiedPoint(dict):
    """``{name: float}`` of one real point; ``.balls`` holds certified ``arb`` enclosures."""

    def __init__(self, values, balls):
        super().__init__(values)
        self.balls = balls


def relation_polys(rel):
    """The two trig polynomials (sin, cos - cos c) of a relation tuple ``(angles, op, c)``.

    Examples
    --------
    >>> relation_polys((("a", "b"), "+", 1))
    ['sin(a + b)', 'cos(a + b) - (-1)']
    """
    angles, op, c = rel
    u = angles[0] if len(angles) == 1 else f"{angles[0]} {op} {angles[1]}"
    return [f"sin({u})", f"cos({u}) - ({1 if c == 0 else -1})"]


def relation_elements(R, rel):
    """The two polynomials of :func:`relation_polys` as elements of ``R``.

    Taken from the candidates :func:`linear_relations` parsed for ``R`` (cached on the
    ring), so a relation it found is not parsed again.

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> [str(p) for p in relation_elements(TrigRing(["a", "b"]), (("a", "b"), "+", 1))]
    ['sin(a + b)', 'cos(a + b) + 1']
    """
    names, op, c = rel
    for cand_names, cand_op, _, sin_u, coss in _candidates(R, tuple(R.angles)):
        if cand_names == tuple(names) and (cand_op == op or len(names) == 1):
            return [sin_u] + [poly for cc, _, poly in coss if cc == c]
    return [R.parse(q) for q in relation_polys(rel)]


def _candidates(R, angles):
    """Parsed candidate relations, cached on the ring (the same for every component)."""
    def build():
        out = []
        cands = [((a,), "") for a in angles]
        cands += [((a, b), op) for a, b in itertools.combinations(angles, 2) for op in ("+", "-")]
        one = R.constant(1)
        for names, op in cands:
            u = names[0] if len(names) == 1 else f"{names[0]} {op} {names[1]}"
            # sin and cos of u by the addition formulas in the ring (the canonical forms the
            # parser gives, without parsing 2 k**2 texts through sympy)
            sin_u, cos_u = R.sin(names[0]), R.cos(names[0])
            if len(names) == 2:
                sb, cb = R.sin(names[1]), R.cos(names[1])
                if op == "-":
                    sb = -sb
                sin_u, cos_u = sin_u * cb + cos_u * sb, cos_u * cb - sin_u * sb
            coss = [(c, tail, cos_u - one if c == 0 else cos_u + one)
                    for c, tail in ((0, ""), (1, " - pi"))]
            out.append((names, op, u, sin_u, coss))
        return out
    return R.memo(("mechanisms.relations", tuple(angles)), build)


def linear_relations(R, P, angles, contains=None):
    """Relations ``a = c``, ``a + b = c``, ``a - b = c`` (mod 2 pi, ``c`` in {0, pi}) on ``P``.

    Returns ``[(text, (angles, op, c)), ...]`` with ``text`` the expression that vanishes
    (``"phi_a + psi_a"``, ``"phi_a + phi_b - pi"``, ``"theta"``).  ``contains`` is the
    membership test of ``P`` to use (default ``P.contains``, which converts ``P``'s basis
    to FLINT's integers once).
    """
    contains = contains or P.contains
    out = []
    for names, op, u, sin_u, coss in _candidates(R, tuple(angles)):
        if not contains(sin_u):
            continue
        for c, tail, poly in coss:
            if contains(poly):
                out.append((u + tail, (names, op, c)))
    return out


def reflected_relations(R, angles, relations, flipped):
    """The linear relations of ``sigma(P)`` from those of ``P`` (:func:`linear_relations`).

    ``sigma`` negates the angles ``flipped`` (the reflection of
    :meth:`TrigIdeal.reflection_of <trigfactor.TrigIdeal.reflection_of>`, which may also
    name ordinary variables: they are not in any relation).  ``a = c`` stays ``a = c``
    (``c`` in ``{0, pi}`` is its own negative mod ``2 pi``); ``a +- b = c`` keeps its sign
    when both or neither angle is negated and changes it when one is.  ``sigma(P)`` has
    exactly the images (``sigma`` is an automorphism), listed in the order
    :func:`linear_relations` finds them.

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> R = TrigRing(["x", "y", "z"])
    >>> rels = [("x + y", (("x", "y"), "+", 0)), ("z - pi", (("z",), "", 1))]
    >>> reflected_relations(R, ["x", "y", "z"], rels, ("y",))
    [('z - pi', (('z',), '', 1)), ('x - y', (('x', 'y'), '-', 0))]
    """
    flipped = set(flipped)
    images = set()
    for _, (names, op, c) in relations:
        if len(names) == 2 and (names[0] in flipped) != (names[1] in flipped):
            op = "-" if op == "+" else "+"
        images.add((tuple(names), op, c))
    out = []
    for names, op, u, _, coss in _candidates(R, tuple(angles)):
        for c, tail, _ in coss:
            if (names, op, c) in images:
                out.append((u + tail, (names, op, c)))
    return out


def _mul(z, w):
    # a factor 1 (the relations' theta = 0) returns the other one: the same Fractions
    if w[1] == 0 and w[0] == 1:
        return z
    if z[1] == 0 and z[0] == 1:
        return w
    return (z[0] * w[0] - z[1] * w[1], z[0] * w[1] + z[1] * w[0])


def _power(z, k):
    """``z**k`` on the unit circle (``k < 0``: powers of the conjugate)."""
    if z[1] == 0 and (z[0] == 1 or z[0] == -1):
        # +-1 (theta = 0 or pi): its own conjugate, the power read off the parity
        return (Fraction(-1 if z[0] == -1 and k % 2 else 1), Fraction(0))
    if k < 0:
        z, k = (z[0], -z[1]), -k
    out = (Fraction(1), Fraction(0))
    for _ in range(k):
        out = _mul(out, z)
    return out


class Substitution:
    """Angles expressed as ``sum e_b b + theta`` in the angles that stay free.

    ``forms[x] = ({b: e_b}, (cos theta, sin theta))`` with integer ``e_b`` and a rational
    point ``theta`` of the circle.  :meth:`add` returns False when the relations added so far
    have no common point (then every ideal containing them is the unit ideal).
    """

    def __init__(self, ring):
        self.ring = ring
        self.forms = {}
        self.consistent = True

    def copy(self):
        new = Substitution(self.ring)
        new.forms = {a: (dict(f), z) for a, (f, z) in self.forms.items()}
        new.consistent = self.consistent
        return new

    def add(self, lin, point):
        """Add ``sum lin[a] a = theta`` (``point = (cos theta, sin theta)``, rationals)."""
        if not self.consistent:
            return False
        z = (Fraction(point[0]), Fraction(point[1]))
        free = {}
        for a, e in lin.items():
            if a in self.forms:
                f, za = self.forms[a]
                for b, v in f.items():
                    free[b] = free.get(b, 0) + e * v
                z = _mul(z, _power(za, -e))
            else:
                free[a] = free.get(a, 0) + e
        free = {b: v for b, v in free.items() if v}
        if not free:
            self.consistent = z == (1, 0)
            return self.consistent
        order = list(self.ring.angles)
        units = [b for b in free if abs(free[b]) == 1]
        if not units:
            return True             # 2 a = theta: not used (the generators still hold it)
        pivot = max(units, key=order.index)   # eliminate late angles: the plane stays free
        e = free.pop(pivot)
        form = ({b: -e * v for b, v in free.items()}, _power(z, e))
        for a, (f, za) in list(self.forms.items()):
            m = f.pop(pivot, 0)
            if m:
                for b, v in form[0].items():
                    f[b] = f.get(b, 0) + m * v
                self.forms[a] = ({b: v for b, v in f.items() if v}, _mul(za, _power(form[1], m)))
        self.forms[pivot] = form
        return True

    def add_relation(self, rel):
        """Add a relation tuple ``(angles, op, c)`` of :func:`linear_relations`."""
        names, op, c = rel
        lin = {names[0]: 1}
        if len(names) > 1:
            lin[names[1]] = lin.get(names[1], 0) + (1 if op == "+" else -1)
        return self.add(lin, (-1 if c else 1, 0))

    def add_point(self, angle, cos_value, sin_value):
        """Add ``cos(angle) = cos_value, sin(angle) = sin_value`` (a rational circle point)."""
        return self.add({angle: 1}, (cos_value, sin_value))

    def free_angles(self):
        return [a for a in self.ring.angles if a not in self.forms]


class Reduced:
    """The ideal of ``polys`` (which must imply the relations of ``sub``) in the free angles.

    Attributes
    ----------
    ring : TrigRing or None
        The ring of the free angles and the variables (None when nothing stays free).
    ideal : TrigIdeal or None
        The substituted ideal ``S'`` (None when nothing stays free or ``sub`` has no point).
    """

    def __init__(self, R, polys, sub):
        self.R, self.sub = R, sub
        self.ring = self.ideal = None
        self._args = None
        self._constants = None
        if not sub.consistent:
            return
        free = sub.free_angles()
        if not free and not R.variables:
            self._constants = [self._constant_value(p) for p in polys]
            return
        import flint

        import trigfactor as tf
        # one ring per set of free angles, kept on R: the slices and pairs of modes of an
        # analysis share it, and with it its tables (powers of cos/sin, unit powers)
        R2 = self.ring = R.memo(("mechanisms.relations", "ring", tuple(free)),
                                lambda: tf.TrigRing(free, variables=list(R.variables)))
        gens2 = dict(zip(R2.generator_names, R2.ctx.gens()))
        images = {}
        for a, (c, s) in zip(R.angles, R.cs_pairs):
            if a not in sub.forms:
                continue
            f, (zc, zs) = sub.forms[a]
            # exact and canonical: the same polynomials whenever the form is the same
            C, S = R2.memo(("mechanisms.relations", "unit power", tuple(f.items())),
                           lambda f=f: _unit_power(R2, f))
            zc = flint.fmpq(zc.numerator, zc.denominator)
            zs = flint.fmpq(zs.numerator, zs.denominator)
            # products by constants and sums of canonical forms stay canonical: the
            # polynomials the ring's elements would give, without building them
            images[c] = C * zc - S * zs
            images[s] = S * zc + C * zs
        self._args = [images[n] if n in images else gens2[n] for n in R.generator_names]
        self.ideal = R2.ideal(self.substitute(polys))

    def substitute(self, polys):
        """The polynomials of ``R`` with the substitution applied (elements of :attr:`ring`)."""
        R2 = self.ring
        return [R2.from_flint(p.poly.compose(*self._args, ctx=R2.ctx)) for p in polys]

    def _constant_value(self, p):
        """Exact value of ``p`` when every angle is fixed (the ring has no variables)."""
        values = {}
        for a, (c, s) in zip(self.R.angles, self.R.cs_pairs):
            _, (values[c], values[s]) = self.sub.forms[a]
        total = Fraction(0)
        for e, coeff in p.poly.to_dict().items():
            term = Fraction(int(coeff.p), int(coeff.q))
            for name, k in zip(self.R.generator_names, e):
                term *= values[name] ** int(k)
            total += term
        return total

    def dimension(self, *, timeout=None):
        """Dimension of the ideal (the same as before the substitution; -1: no point).

        ``timeout`` (seconds, or None) bounds the engine's Gröbner basis."""
        if not self.sub.consistent:
            return -1
        if self.ideal is None:
            return 0 if all(v == 0 for v in self._constants) else -1
        return self.ideal.dimension(timeout=timeout)

    def real_solutions(self, inequalities=(), *, digits=10, timeout=None):
        """Certified real points of the (zero-dimensional) ideal in all the angles of ``R``.

        Points violating an inequality (``q > 0``) are dropped; they come sorted like
        ``TrigIdeal.real_solutions`` sorts them (by the angles, then the variables).
        ``timeout`` (seconds, or None) is passed to the engine's ``real_solutions``.
        """
        import flint
        dl = Deadline(timeout)          # one limit for the dimension and the solving
        if self.dimension(timeout=dl.remaining()) < 0:
            return []
        R, sub = self.R, self.sub
        extra = 2 + max([int(math.log10(1 + sum(map(abs, f.values()))))
                         for f, _ in sub.forms.values()] or [0])
        if self.ideal is None:
            if any(self._constant_value(q) <= 0 for q in inequalities):
                return []
            points = [{}]
        else:
            found = self.ideal.real_solutions(self.substitute(inequalities), digits=digits + extra,
                                              timeout=dl.remaining())
            points = [p.balls for p in found]
        snap = 10.0 ** -(digits + 1)
        out = []
        with flint.ctx.workprec(max(64, int((digits + extra) * 3.33) + 40)):
            two_pi = 2 * flint.arb.pi()
            for balls in points:
                values, enclosures = {}, dict(balls)
                for a in R.angles:
                    if a not in sub.forms:
                        values[a] = _wrap(float(balls[a].mid()))
                        continue
                    f, (zc, zs) = sub.forms[a]
                    ball = flint.arb.atan2(flint.arb(flint.fmpq(zs.numerator, zs.denominator)),
                                           flint.arb(flint.fmpq(zc.numerator, zc.denominator)))
                    for b, v in f.items():
                        ball += v * balls[b]
                    v = _wrap(float(ball.mid()))
                    # within the certified resolution of 0 or pi: the exact value
                    v = 0.0 if abs(v) < snap else math.pi if abs(abs(v) - math.pi) < snap else v
                    values[a] = v
                    enclosures[a] = ball + round((v - float(ball.mid())) / (2 * math.pi)) * two_pi
                for v in R.variables:
                    values[v] = float(balls[v].mid())
                out.append(CertifiedPoint(values, enclosures))
        out.sort(key=lambda p: tuple(p[n] for n in list(R.angles) + list(R.variables)))
        return out


def _unit_power(R2, form):
    """``(cos u, sin u)`` of ``u = sum form[b] b``: canonical flint polynomials of ``R2``.

    ``cos u + i sin u`` is the product of the ``(cos b + i sin b)**e_b``, multiplied out
    in the ring's context and put in canonical form after every product (as the ring's
    elements multiply), so no expression text is built and parsed: a substitution is
    made for every slice and pair of modes.  The first factor is taken as it is (the
    product of ``1`` and a canonical form is that form).
    """
    ctx, reduce = R2.ctx, R2.canonical
    z = None
    for b, e in form.items():
        cos_b, sin_b = R2.cos(b).poly, R2.sin(b).poly
        w = (cos_b, sin_b if e > 0 else -sin_b)
        for _ in range(abs(e)):
            z = w if z is None else (reduce(z[0] * w[0]) - reduce(z[1] * w[1]),
                                     reduce(z[0] * w[1]) + reduce(z[1] * w[0]))
    return z if z is not None else (ctx.constant(1), ctx.constant(0))


def _wrap(v):
    """An angle in (-pi, pi]."""
    v = math.remainder(v, 2 * math.pi)
    return v + 2 * math.pi if v <= -math.pi else v
