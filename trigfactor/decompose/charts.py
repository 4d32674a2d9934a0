"""Half-tangent charts of a circle ideal.

A circle pair ``(c, s)`` with ``c**2 + s**2 = 1`` is parametrised over Q by
``t = tan(theta/2)``: ``c = (1 - t**2)/(1 + t**2)``, ``s = 2 t/(1 + t**2)``.
This misses one point, ``theta = pi`` (``c = -1, s = 0``).  With ``n`` declared
circles the ambient space splits into ``2**n`` locally closed *charts*: for a
subset ``S`` of the angles, ``theta_k = pi`` for ``k`` in ``S`` and ``t_k``
finite otherwise.  On a chart the coordinate ring is
``Q[t_k (k not in S), y][1/(1 + t_k**2)]`` -- half as many variables as
``(c, s)`` and no circle relations, which is what makes factor-first splitting
strong.

Maps
----
* :meth:`Chart.forward` sends ``p(c, s, y)`` to the numerator
  ``(1 + t**2)**d * p(c(t), s(t), y)`` (``d`` the degree of ``p`` in ``(c, s)``),
  or substitutes ``c = -1, s = 0`` for angles of ``S``.
* :meth:`Chart.backward` sends a numerator ``g(t, y)`` of ``t``-degree ``<= 2d``
  to ``F(c, s, y)`` with ``F(c(t), s(t), y) = g / (1 + t**2)**d`` exactly, using the
  half-angle identities ``t**j/(1 + t**2)**d = sin(θ/2)**j cos(θ/2)**(2d-j)`` and
  ``sin(θ/2)**2 = (1 - c)/2``, ``cos(θ/2)**2 = (1 + c)/2``, ``sin cos = s/2``.
* :meth:`Chart.lift` turns a prime of the chart into the prime of its closure:
  ``<backward(P), circles, c_k + 1, s_k (k in S)> : (prod_{k not in S} (1 + c_k))**oo``.
"""

import flint

from trigfactor.groebner.ideal_ops import (check_deadline, dimension_of, fresh_name, gb, is_unit,
                                      saturate, working_context)

__all__ = ["Chart", "charts"]


class Chart:
    """The chart of the angles ``at_pi`` fixed at ``pi``, the others in half-tangent form.

    Parameters
    ----------
    ctx : flint.fmpq_mpoly_ctx
        Working context of the ``(c, s, y)`` ring.
    circles : sequence of (int, int)
        Generator indices ``(c_k, s_k)`` of the declared circles.
    at_pi : iterable of int
        The angles (positions in ``circles``) at ``pi``.

    Examples
    --------
    >>> from trigfactor.groebner.ideal_ops import working_context
    >>> ctx = working_context(["c", "s", "x"]); c, s, x = ctx.gens()
    >>> ch = Chart(ctx, [(0, 1)], ())
    >>> ch.tctx.names()
    ('t_c', 'x')
    >>> ch.forward(c - x)
    -t_c^2*x - t_c^2 - x + 1
    >>> ch.backward(ch.forward(c - x))
    c - x
    >>> Chart(ctx, [(0, 1)], (0,)).forward(c - x + s)
    -x - 1
    """

    def __init__(self, ctx, circles, at_pi=()):
        names = ctx.names()
        self.ctx = ctx
        self.circles = tuple(tuple(p) for p in circles)
        self.at_pi = frozenset(at_pi)
        self.free = tuple(k for k in range(len(self.circles)) if k not in self.at_pi)
        used = {i for pair in self.circles for i in pair}
        self.others = tuple(i for i in range(len(names)) if i not in used)
        # t_k takes the place of the more significant of (c_k, s_k)
        first = {min(pair): k for k, pair in enumerate(self.circles)}
        self.tindex, order = {}, []
        taken = list(names)
        for i in range(len(names)):
            if i in first and first[i] in self.free:
                k = first[i]
                t = fresh_name("t_" + names[self.circles[k][0]], taken)
                taken.append(t)
                self.tindex[k] = len(order)
                order.append(t)
            elif i not in used:
                order.append(names[i])
        self.tnames = tuple(order)
        self.tctx = working_context(order)
        # homogenising context: per free angle (c, s, h), then the other variables
        hn = []
        for k in self.free:
            hn += [f"_c{k}", f"_s{k}", f"_h{k}"]
        hn += [f"_y{i}" for i in self.others]
        self._hctx = flint.fmpq_mpoly_ctx.get(tuple(hn), "lex")
        tg = self.tctx.gens()
        subs = []
        for k in self.free:
            t = tg[self.tindex[k]]
            subs += [1 - t * t, 2 * t, 1 + t * t]
        subs += [tg[self.tnames.index(names[i])] for i in self.others]
        self._fsubs = subs
        # half-angle context: per free angle (u = sin^2, v = cos^2, w = sin cos)
        bn = []
        for k in self.free:
            bn += [f"_u{k}", f"_v{k}", f"_w{k}"]
        bn += [f"_y{i}" for i in self.others]
        self._bctx = flint.fmpq_mpoly_ctx.get(tuple(bn), "lex")
        g = ctx.gens()
        half = flint.fmpq(1, 2)
        bsubs = []
        for k in self.free:
            c, s = g[self.circles[k][0]], g[self.circles[k][1]]
            bsubs += [(1 - c) * half, (1 + c) * half, s * half]
        bsubs += [g[i] for i in self.others]
        self._bsubs = bsubs
        self._tpos_other = [self.tnames.index(names[i]) for i in self.others]

    def __repr__(self):
        return f"Chart(at_pi={sorted(self.at_pi)}, tctx={self.tnames})"

    def inequations(self):
        """``1 + t_k**2`` for the free angles: nonzero on the chart.

        >>> from trigfactor.groebner.ideal_ops import working_context
        >>> ctx = working_context(["c", "s"])
        >>> Chart(ctx, [(0, 1)]).inequations()
        [t_c^2 + 1]
        """
        tg = self.tctx.gens()
        return [1 + tg[self.tindex[k]] ** 2 for k in self.free]

    def forward(self, p):
        """The chart numerator of ``p`` (a polynomial of ``ctx``), in ``tctx``."""
        d = p.to_dict()
        if not d:
            return self.tctx.from_dict({})
        circ = self.circles
        degs = {k: max(e[circ[k][0]] + e[circ[k][1]] for e in d) for k in self.free}
        out = {}
        for e, co in d.items():
            skip = False
            for k in self.at_pi:
                ci, si = circ[k]
                if e[si]:
                    skip = True
                    break
                if e[ci] % 2:
                    co = -co
            if skip:
                continue
            ne = []
            for k in self.free:
                ci, si = circ[k]
                ne += [e[ci], e[si], degs[k] - e[ci] - e[si]]
            ne += [e[i] for i in self.others]
            ne = tuple(ne)
            out[ne] = out.get(ne, 0) + co
        out = {k: v for k, v in out.items() if v != 0}
        if not self.free:
            # pure substitution: the homogenising context has only the other variables
            pass
        return self._hctx.from_dict(out).compose(*self._fsubs, ctx=self.tctx)

    def backward(self, g):
        """``F`` in ``ctx`` with ``F(c(t), s(t), y) = g / prod (1 + t_k**2)**d_k``."""
        d = g.to_dict()
        if not d:
            return self.ctx.from_dict({})
        tpos = [self.tindex[k] for k in self.free]
        half = {k: (max(e[tpos[j]] for e in d) + 1) // 2 for j, k in enumerate(self.free)}
        out = {}
        for e, co in d.items():
            ne = []
            for j, k in enumerate(self.free):
                a = e[tpos[j]]
                b = 2 * half[k] - a
                r = a % 2
                ne += [(a - r) // 2, (b - r) // 2, r]
            ne += [e[p] for p in self._tpos_other]
            out[tuple(ne)] = co
        return self._bctx.from_dict(out).compose(*self._bsubs, ctx=self.ctx)

    def circle_part(self):
        """The generators every closure of this chart contains: circles of the free
        angles, ``c_k + 1`` and ``s_k`` for the angles at ``pi``."""
        g = self.ctx.gens()
        out = []
        for k, (ci, si) in enumerate(self.circles):
            if k in self.at_pi:
                out += [g[ci] + 1, g[si]]
            else:
                out.append(g[ci] ** 2 + g[si] ** 2 - 1)
        return out

    def at_pi_substitution(self, polys, k):
        """``polys`` with ``c_k = -1, s_k = 0`` (same context)."""
        g = list(self.ctx.gens())
        ci, si = self.circles[k]
        g[ci] = self.ctx.from_dict({}) - 1
        g[si] = self.ctx.from_dict({})
        out = [p.compose(*g) for p in polys]
        return [p for p in out if not p.is_zero()]

    def angle_relations(self, basis):
        """Linear ``(c, s)`` relations implied by chart-basis elements that fix an angle
        (``t_i - m``) or relate two angles by a rotation or reflection of the circle
        (``t_j = (t_i + m)/(1 - m t_i)``: ``θ_j = θ_i + α``; ``t_j = (m - t_i)/(1 + m t_i)``:
        ``θ_j = α - θ_i``; ``m = tan(α/2)``, ``α = π`` when ``m`` is infinite).

        Returns ``{angle: (c_expr, s_expr)}``: eliminated angles expressed in the
        remaining ones (or constants), all in ``ctx``.

        Examples
        --------
        >>> from trigfactor.groebner.ideal_ops import working_context
        >>> ctx = working_context(["c1", "s1", "c2", "s2"])
        >>> ch = Chart(ctx, [(0, 1), (2, 3)])
        >>> t1, t2 = ch.tctx.gens()
        >>> ch.angle_relations([t1*t2 - 1])       # θ2 = π - θ1
        {1: (-c1, s1)}
        """
        g = self.ctx.gens()
        tpos = {self.tindex[k]: k for k in self.free}
        one = self.ctx.from_dict({}) + 1
        out = {}
        for q in basis:
            degs = q.degrees()
            occ = [i for i, d in enumerate(degs) if d]
            if not occ or any(i not in tpos for i in occ) or any(degs[i] != 1 for i in occ):
                continue
            d = q.to_dict()
            if len(occ) == 1:
                k = tpos[occ[0]]
                if k in out:
                    continue
                e1 = tuple(1 if i == occ[0] else 0 for i in range(len(degs)))
                m = -d.get((0,) * len(degs), 0) / d[e1]
                out[k] = ((1 - m * m) / (1 + m * m) * one, 2 * m / (1 + m * m) * one)
                continue
            if len(occ) != 2:
                continue
            i, j = occ
            ki, kj = tpos[i], tpos[j]
            if kj in out or ki in out:
                continue
            n = len(degs)

            def co(*idx):
                return d.get(tuple(1 if v in idx else 0 for v in range(n)), flint.fmpq(0))

            P, Q, R, S = co(i, j), co(j), co(i), co()
            ci, si = g[self.circles[ki][0]], g[self.circles[ki][1]]
            if Q == -R and S == P:            # rotation θ_j = θ_i + α
                ca, sa = _cos_sin(-S, Q)
                out[kj] = (ca * ci - sa * si, sa * ci + ca * si)
            elif Q == R and S == -P:          # reflection θ_j = α - θ_i
                ca, sa = _cos_sin(-S, Q)
                out[kj] = (ca * ci + sa * si, sa * ci - ca * si)
        # an angle expressed through an eliminated one: substitute (one pass suffices
        # because expressions only use angles that are not keys)
        for k in list(out):
            ce, se = out[k]
            if any(ce.degrees()[self.circles[j][0]] or ce.degrees()[self.circles[j][1]]
                   or se.degrees()[self.circles[j][0]] or se.degrees()[self.circles[j][1]]
                   for j in out if j != k):
                del out[k]
        return out

    def _substitution(self, rel):
        subs = list(self.ctx.gens())
        for k, (ce, se) in rel.items():
            subs[self.circles[k][0]] = ce
            subs[self.circles[k][1]] = se
        return subs

    def lift(self, basis, dim, deadline=None):
        """Reduced grevlex basis (``ctx``) of the closure of the chart prime ``basis``.

        ``A = <backward(basis), circles, c_k + 1, s_k (k at pi)>`` is saturated by
        ``prod (1 + c_k)`` over the free angles, except where the saturation is
        provably trivial: ``A`` is a complete intersection and ``dim(A + <1 + c_k>) <
        dim``.  Complete intersection: ``A`` (or its reduced basis ``G``, the same
        ideal) has ``N - dim`` generators, ``N`` the number of variables left, and
        ``dim G = dim``.  Proof that ``1 + c_k`` is then a nonzerodivisor: an ideal of
        height ``r`` generated by ``r`` elements of a polynomial ring is unmixed
        (Macaulay), so every associated prime has dimension ``dim`` and none contains
        ``1 + c_k``, whose zero set in ``V(A)`` is smaller.
        (On the paper's Eq. (1) the two line components of a chain block have a
        four-element ``A`` and a two-element ``G``: four saturations, 12 ms, saved.)
        The saturations that remain start with the factors whose zero set in ``V(A)``
        has dimension ``>= dim`` (a whole component to remove, which shrinks the basis
        the next saturation works on); the result does not depend on the order.

        Returns
        -------
        (list, bool)
            The basis and whether the complete-intersection argument applied.
        """
        A = self.lift_generators(list(basis) + self._parity_partners(basis))
        rel = self.angle_relations(basis)
        g = self.ctx.gens()
        lin = []
        if rel:
            # work modulo the linear angle relations: fewer variables, and the
            # factor 1 + c_j of an eliminated angle becomes a linear form
            subs = self._substitution(rel)
            A = [p.compose(*subs) for p in A]
            A = [p for p in A if not p.is_zero()]
            for k, (ce, se) in rel.items():
                lin += [g[self.circles[k][0]] - ce, g[self.circles[k][1]] - se]
        G = gb(A, self.ctx, deadline=deadline)
        if is_unit(G):
            return G, False
        N = self.ctx.nvars() - 2 * len(rel)
        ci_ok = (min(len(A), len(G)) == N - dim
                 and dimension_of(G, self.ctx) - 2 * len(rel) == dim)
        hs = []
        for k in self.free:
            h = g[self.circles[k][0]] + 1
            if rel:
                h = h.compose(*subs)
            if h.is_constant():
                continue
            hs.append((k, h))
        bad = []
        for k, h in hs:
            check_deadline(deadline)
            if k in rel:
                sub = gb(list(G) + [h], self.ctx, deadline=deadline)
                extra = 0
            else:
                sub = gb(self.at_pi_substitution(G, k), self.ctx, deadline=deadline)
                extra = 2
            if is_unit(sub):
                continue
            excess = dimension_of(sub, self.ctx) - extra - 2 * len(rel) >= dim
            if ci_ok and not excess:
                continue
            bad.append((not excess, len(bad), h))
        for *_, h in sorted(bad):           # one factor at a time: each step shrinks G
            G = saturate(G, h, self.ctx, deadline)
        if lin:
            G = gb(list(G) + lin, self.ctx, deadline=deadline)
        return G, not bad

    def _parity_partners(self, basis):
        """``t_k q`` for the elements ``q`` of ``basis`` of odd degree in ``t_k``.

        ``backward(q)`` divides by ``(1 + t_k**2)**ceil(m/2)``, ``m`` the ``t_k``-degree:
        for odd ``m`` it vanishes on all of ``c_k = -1, s_k = 0``, so ``A`` can hold a
        whole extra component there that a saturation must remove.  ``t_k q`` lies in
        the chart prime, so its backward image lies in the closure prime too (it
        vanishes on the chart's points of ``V(basis)``, dense in the closure); its
        ``t_k``-degree is even and its value at ``c_k = -1`` the leading coefficient of
        ``q``.  Adding these keeps ``A`` inside the closure and the saturation equal,
        and on the paper's Eq. (1) the curve of a chain block gets a 7-element ``A``
        basis (the closure itself) instead of 14: its two saturations 6 -> 3.5 ms.
        """
        out = []
        tg = self.tctx.gens()
        for q in basis:
            degs = q.degrees()
            for k in self.free:
                i = self.tindex[k]
                if degs[i] % 2:
                    out.append(q * tg[i])
        return out

    def lift_generators(self, basis):
        """``backward(basis)`` and :meth:`circle_part`: generators whose saturation is the closure."""
        return [self.backward(q) for q in basis] + self.circle_part()


def _cos_sin(u, q):
    """``(cos α, sin α)`` for ``m = tan(α/2) = u/q`` (``α = π`` when ``q = 0``)."""
    if q == 0:
        return flint.fmpq(-1), flint.fmpq(0)
    m = flint.fmpq(u) / flint.fmpq(q)
    return (1 - m * m) / (1 + m * m), 2 * m / (1 + m * m)


def charts(ctx, circles):
    """All ``2**n`` charts, the main one (no angle at ``pi``) first, then by size of ``S``.

    >>> from trigfactor.groebner.ideal_ops import working_context
    >>> ctx = working_context(["c1", "s1", "c2", "s2"])
    >>> [sorted(ch.at_pi) for ch in charts(ctx, [(0, 1), (2, 3)])]
    [[], [0], [1], [0, 1]]
    """
    from itertools import combinations
    n = len(circles)
    out = []
    for size in range(n + 1):
        for S in combinations(range(n), size):
            out.append(Chart(ctx, circles, S))
    return out
