"""Exact symmetries of the loop equations, and the orbits of pairs of modes they give.

A linkage made of identical blocks (the chains of :mod:`mechanisms.linkages.k_chains`,
grouped by :func:`trigfactor.angle_blocks`: equations sharing angles, the blocks sharing
only ordinary variables such as ``L``) has symmetries that map its configuration space to
itself: exchanging two blocks (renaming one block's angles as the other's), exchanging two
angles of one block, negating every angle of one block.  Each candidate is an involution
``T`` of the coordinates (``x[g(a)] <- s_a x[a]``, ordinary variables fixed) and is
*verified exactly*: ``f o T`` of every loop equation is an equation of the system (up to
sign) and ``q o T`` of every inequality is an inequality, compared as canonical polynomials.
A verified ``T`` maps every component ``P`` of the equations onto a component ``T(P)``;
``T(P)`` is identified with a mode ``Q`` by ideal membership (``g o T`` in ``Q`` for every
generator ``g`` of ``P``: then ``T(P)`` is contained in ``Q``, both are minimal primes of the
same ideal, so they are equal).  A symmetry that maps some mode outside the list of modes
is not used.

Pairs of modes in one orbit of the group generated meet in sets mapped onto each other by
the group: the same dimension, and points mapped by ``T``.  :func:`pair_orbits` returns, for
every pair, the first pair of its orbit (in the order of ``itertools.combinations``) and the
coordinate map taking that pair's points to its own.

Examples
--------
>>> from trigfactor import TrigRing
>>> R = TrigRing(["x", "y"], ["L"])
>>> eqs = [R("L - 2*cos(x)"), R("L - 2*cos(y)")]        # two blocks sharing L
>>> [str(t) for t in block_symmetries(R, ["x", "y"], eqs, [R("L")])]
['blocks 1<->2', 'negate x']
>>> [str(t) for t in block_symmetries(R, ["x", "y"], eqs, [R("L"), R("sin(y)")])]
['negate x']
"""

from __future__ import annotations

import itertools

import numpy as np

from .deadline import as_deadline

__all__ = ["Symmetry", "block_symmetries", "mode_permutations", "pair_orbits"]


class Symmetry:
    """An involution of the coordinates: angle ``a`` goes to ``(image[a], sign[a])``.

    The point ``x`` is mapped to ``y`` with ``y[image[a]] = sign[a] * x[a]`` for every angle
    ``a`` and the ordinary variables unchanged; :meth:`compose` of polynomials is
    ``f o T`` (as ``T`` is an involution, also ``f o T^-1``).
    """

    def __init__(self, R, image, sign, text):
        self.R, self.image, self.sign, self.text = R, dict(image), dict(sign), text
        import flint
        gens = dict(zip(R.generator_names, R.ctx.gens()))
        args = dict(gens)
        for a, (c, s) in zip(R.angles, R.cs_pairs):
            # (f o T)(x) = f(T x): cos of T(x)[b] is cos x[a] for b = image[a]; sin gets the sign
            cb, sb = dict(zip(R.angles, R.cs_pairs))[self.image[a]]
            args[cb] = gens[c]
            args[sb] = gens[s] * flint.fmpq(self.sign[a])
        self._args = [args[n] for n in R.generator_names]

    def __str__(self):
        return self.text

    def compose(self, p):
        """``p o T`` as an element of the ring (canonical)."""
        R = self.R
        return R.from_flint(p.poly.compose(*self._args, ctx=R.ctx))

    def point_map(self, angles):
        """``(index, signs)`` with ``y = signs * x[index]`` over ``angles`` + variables."""
        n = len(angles)
        index = list(range(n + len(self.R.variables)))
        signs = np.ones(len(index))
        pos = {a: i for i, a in enumerate(angles)}
        for a in angles:
            index[pos[self.image[a]]] = pos[a]
            signs[pos[self.image[a]]] = self.sign[a]
        return np.array(index), signs


def _same_up_to_sign(mapped, targets):
    """True when every polynomial of ``mapped`` is one of ``targets`` or its negative."""
    polys = {str(t.poly) for t in targets} | {str(-t.poly) for t in targets}
    return all(str(m.poly) in polys for m in mapped)


def block_symmetries(R, angles, equations, inequalities):
    """The verified involutions: block exchanges, angle swaps in a block, block negations.

    Parameters
    ----------
    R : TrigRing
    angles : sequence of str
        The system's angles, in order.
    equations, inequalities : sequence of TrigPoly
        Loop equations (``= 0``) and inequalities (``> 0``) as elements of ``R``.

    Returns
    -------
    list of Symmetry
        Each verified exactly (see the module docstring); empty for rings with half angles.
    """
    if any(d != 1 for d in R.denominators):
        return []
    from trigfactor import angle_blocks
    groups = angle_blocks([{a for a in angles if p.degree(a) > 0} for p in equations])
    blocks = []
    for g in groups:
        used = {a for i in g for a in angles if equations[i].degree(a) > 0}
        if used:
            blocks.append([a for a in angles if a in used])
    ident = {a: a for a in angles}
    plus = {a: 1 for a in angles}
    ineq_text = {str(q.poly) for q in inequalities}

    def holds(T):
        return (_same_up_to_sign([T.compose(e) for e in equations], equations)
                and all(str(T.compose(q).poly) in ineq_text for q in inequalities))

    out = []
    exchanged = set()          # blocks verified exchangeable with the first one
    for j in range(1, len(blocks)):
        if len(blocks[j]) == len(blocks[0]):
            image = dict(ident)
            for a, b in zip(blocks[0], blocks[j]):
                image[a], image[b] = b, a
            T = Symmetry(R, image, plus, f"blocks 1<->{j + 1}")
            if holds(T):
                out.append(T)
                exchanged.add(j)
    first = []
    for n, blk in enumerate(blocks):
        cands = [Symmetry(R, {**ident, a: b, b: a}, plus, f"swap {a}<->{b}")
                 for a, b in itertools.combinations(blk, 2)]
        cands.append(Symmetry(R, ident, {**plus, **{a: -1 for a in blk}},
                              f"negate {','.join(blk)}"))
        for i, T in enumerate(cands):
            # in a block exchanged with the first one, a symmetry that holds in the first
            # block is its conjugate by the exchange: generated already
            if n in exchanged and i in first:
                continue
            if holds(T):
                out.append(T)
                if n == 0:
                    first.append(i)
    return out


def _relation_image(T, angles, rel):
    """The relation tuple ``(names, op, c)`` of the image points (normalised as found)."""
    names, op, c = rel
    coeff = {names[0]: 1}
    if len(names) > 1:
        coeff[names[1]] = 1 if op == "+" else -1
    # on x: sum e_a x[a] = c; x[a] = sign[a] y[image[a]]
    new = {T.image[a]: e * T.sign[a] for a, e in coeff.items()}
    order = sorted(new, key=list(angles).index)
    if len(order) == 1:
        return ((order[0],), "", c)
    e0, e1 = new[order[0]], new[order[1]]
    # c in {0, pi}: -c = c modulo 2 pi, so a relation may be negated freely
    return ((order[0], order[1]), "+" if e0 == e1 else "-", c)


def mode_permutations(symmetries, angles, modes, known, others=None, deadline=None):
    """``[(T, {mode id: image mode id}), ...]`` for the symmetries mapping modes onto modes.

    ``known[id] = (trig generators, relation tuples)`` of each mode.  ``T(P)`` is a minimal
    prime of the equations whose linear relations are exactly the images of ``P``'s (``T``
    is a bijection of the points, and a relation holds on a prime's points exactly when it
    is in the prime).  When ``others`` lists ``(dof, relation tuples)`` of every other
    minimal prime (those that are not modes) and one mode alone has that dimension and
    those relations, it is ``T(P)``; otherwise ``T(P)`` is proved to be a candidate ``Q``
    by membership of every ``g o T`` in ``Q`` (see the module docstring).  ``deadline``
    (:class:`~mechanisms.deadline.Deadline`) is checked for every mode and symmetry.
    """
    dl = as_deadline(deadline)
    by_rels = {}
    for m in modes:
        by_rels.setdefault((m.dof, frozenset(known[m.id][1])), []).append(m)
    taken = None
    if others is not None:
        taken = {(d, frozenset(r)) for d, r in others}
    out = []
    for T in symmetries:
        perm = {}
        for m in modes:
            dl.check()
            gens, rels = known[m.id]
            key = (m.dof, frozenset(_relation_image(T, angles, r) for r in rels))
            cands = by_rels.get(key, [])
            if taken is not None and len(cands) == 1 and key not in taken:
                perm[m.id] = cands[0].id
                continue
            mapped = next((c.id for c in cands
                           if all(c.ideal.contains(T.compose(g)) for g in gens)), None)
            if mapped is None:
                break
            perm[m.id] = mapped
        else:
            if len(set(perm.values())) == len(perm):
                out.append((T, perm))
    return out


def pair_orbits(ids, perms, angles):
    """For each pair ``(a, b)`` of ``ids``: ``(first pair of its orbit, (index, signs))``.

    ``perms`` are :func:`mode_permutations`' ``(T, perm)``; ``y = signs * x[index]`` maps a
    point of the first pair's intersection to one of ``(a, b)``'s.
    """
    pos = {m: n for n, m in enumerate(ids)}
    order = {p: n for n, p in enumerate(itertools.combinations(ids, 2))}
    key = lambda a, b: (a, b) if pos[a] < pos[b] else (b, a)
    maps = [(perm, T.point_map(angles)) for T, perm in perms]
    out = {}
    for pair in order:
        if pair in out:
            continue
        n = len(angles) + len(perms[0][0].R.variables) if perms else 0
        start = (np.arange(n), np.ones(n))
        out[pair] = (pair, start)
        todo = [pair]
        while todo:
            p = todo.pop()
            idx, sg = out[p][1]
            for perm, (i2, s2) in maps:
                q = key(perm[p[0]], perm[p[1]])
                if q not in out:
                    # y = s2 * z[i2] with z = sg * x[idx]
                    out[q] = (pair, (idx[i2], s2 * sg[i2]))
                    todo.append(q)
    return out
