"""The split of a circle ideal into blocks of generators that share no angle.

The first step of the ``"blocks"`` strategy (:mod:`trigfactor.decompose.blocks`):
:func:`angle_blocks` groups equations by shared angles (a union-find over the angle
sets), :func:`plan_blocks` turns a circle ideal's generators into a
:class:`BlockPlan` of at least two :class:`Block` s, or says the strategy does not
apply.  :func:`angle_blocks` is public (``trigfactor.angle_blocks``): the mechanisms
group a linkage's loop equations with it.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import dataclass

from trigfactor.groebner.ideal_ops import working_context  # noqa: F401 (doctests)

__all__ = ["Block", "BlockPlan", "angle_blocks", "plan_blocks"]


@dataclass(frozen=True)
class Block:
    """One group of generators sharing angles.

    Attributes
    ----------
    equations : tuple of int
        Positions (in :attr:`BlockPlan.equations`) of its generators, the generators in
        the ordinary variables alone included.
    angles : tuple of int
        Positions of its angles in the circle list.
    names : tuple of str
        Generator names of its ring (its ``c``, ``s`` and the variables its generators
        use; the last block also has the angles and variables no generator uses), in
        the order of the working context.
    """

    equations: tuple
    angles: tuple
    names: tuple


@dataclass(frozen=True)
class BlockPlan:
    """The split of a circle ideal into blocks (:func:`plan_blocks`).

    Attributes
    ----------
    equations : tuple of fmpq_mpoly
        The generators other than the circle relations, in input order.
    blocks : tuple of Block
        At least two.
    free_angles : tuple of int
        Angles that no generator uses (they are in the last block).
    """

    equations: tuple
    blocks: tuple
    free_angles: tuple = ()


def angle_blocks(angle_sets: Sequence[Collection[str]]) -> list[list[int]]:
    """Group equations that share angles (ordinary variables may be shared between groups).

    Parameters
    ----------
    angle_sets : sequence of sets
        The angles (any hashable labels) occurring in each equation.

    Returns
    -------
    list of list of int
        Indices of the equations of each group, in order of first appearance; an
        equation with no angle is a group of its own.

    Examples
    --------
    >>> angle_blocks([{"x", "y"}, {"z"}, {"y"}, set()])
    [[0, 2], [1], [3]]
    """
    parent = list(range(len(angle_sets)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    owner: dict[str, int] = {}
    for i, angles in enumerate(angle_sets):
        for a in angles:
            if a in owner:
                parent[find(i)] = find(owner[a])
            else:
                owner[a] = i
    groups: dict[int, list[int]] = {}
    for i in range(len(angle_sets)):
        groups.setdefault(find(i), []).append(i)
    return sorted(groups.values(), key=min)


def plan_blocks(ctx, pairs, gens):
    """The blocks of a circle ideal, or ``None`` when its generators form fewer than two.

    Parameters
    ----------
    ctx : flint.fmpq_mpoly_ctx
        The working context.
    pairs : sequence of (int, int)
        Generator indices ``(c_k, s_k)`` of the circles.
    gens : sequence of fmpq_mpoly
        Generators in ``ctx``; the circle relations among them are recognised and left
        out (every block ring has its own).

    Returns
    -------
    BlockPlan or None

    Examples
    --------
    >>> from trigfactor.groebner.ideal_ops import working_context
    >>> ctx = working_context(["c1", "s1", "c2", "s2"]); c1, s1, c2, s2 = ctx.gens()
    >>> plan_blocks(ctx, [(0, 1), (2, 3)], [c1 - c2]) is None
    True
    >>> [b.names for b in plan_blocks(ctx, [(0, 1), (2, 3)], [c1, s2]).blocks]
    [('c1', 's1'), ('c2', 's2')]
    """
    if len(pairs) < 2:
        return None
    g = ctx.gens()
    circles = [g[c] ** 2 + g[s] ** 2 - 1 for c, s in pairs]
    eqs = [p for p in gens if not p.is_zero() and not any(p == q for q in circles)]
    sets = []
    for p in eqs:
        d = p.degrees()
        sets.append({k for k, (c, s) in enumerate(pairs) if d[c] or d[s]})
    shared = [i for i, s in enumerate(sets) if not s]
    groups = [grp for grp in angle_blocks(sets) if sets[grp[0]]]
    if len(groups) < 2:
        return None
    names = ctx.names()
    angle_gens = {i for pair in pairs for i in pair}
    blocks, seen, free = [], set(), set()
    for n, grp in enumerate(groups):
        members = tuple(sorted(set(grp) | set(shared)))
        angles = set().union(*(sets[i] for i in grp))
        used = {i for k in angles for i in pairs[k]}
        for i in members:
            used |= {j for j, e in enumerate(eqs[i].degrees()) if e and j not in angle_gens}
        seen |= used
        if n == len(groups) - 1:
            # angles and variables that no generator uses go with the last block, so that
            # the last sums are decomposed in the whole working ring
            free = {k for k, pair in enumerate(pairs) if not set(pair) & seen}
            angles |= free
            used |= {i for k in free for i in pairs[k]}
            used |= {j for j in range(len(names)) if j not in angle_gens and j not in seen}
        blocks.append(Block(members, tuple(sorted(angles)),
                            tuple(n for j, n in enumerate(names) if j in used)))
    return BlockPlan(tuple(eqs), tuple(blocks), tuple(sorted(free)))
