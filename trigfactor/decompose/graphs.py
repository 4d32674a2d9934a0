"""Components of a fiber product of two curves that are graphs of circle isometries.

The two 4R chains of a symmetric linkage give block primes ``P`` (angles ``x``) and ``Q``
(angles ``y``) that are curves over the one variable ``v`` they share (the frame length
``L``).  Their sum ``P + Q`` is the fiber product over the ``v``-line; its components are
often *graphs*: ``y = rho(x)`` for a map ``rho`` that sends each angle of ``Q`` to an angle
of ``P`` by an isometry of the circle with rational matrix (``theta -> ±theta + k pi/2``:
the eight signed permutations of ``(c, s)``).  The kite and parallelogram modes of the
paper's 8-link are such graphs (``psi_a = -phi_a``, ...).

For such a map, ``Gamma = P + <y - rho(x)>`` has ``Q[x, y, v]/Gamma ≅ Q[x, v]/P``, a
domain: ``Gamma`` is prime of dimension 1, and it contains ``P + Q`` as soon as every
generator of ``Q`` composed with ``rho`` lies in ``P``.  Every component of ``P + Q`` has
dimension at least ``1 + 1 - 1`` (a hyperplane section of ``V(P) x V(Q)``), and no more
(the fibres of a curve over a line are finite), so such a ``Gamma`` is a minimal prime.

Completeness is counted over ``K = Q(v)``: ``K[x]/P^e`` and ``K[y]/Q^e`` are fields of
degrees ``D_P`` and ``D_Q``, their tensor product is reduced of degree ``D_P D_Q``, and its
primes are the (dominant, hence all) minimal primes of ``P + Q``.  A graph's field is
``K_P``, of degree ``D_P``; so ``D_Q`` distinct graphs are all the minimal primes.  With
fewer, the graphs found are still minimal primes and the caller searches for the rest.

Measured on the paper's Eq. (1) (the sum of the two chains' curve components, four
graphs): 0.33 s by the half-tangent chart search, about 3 ms here (one block basis for
the degrees, 8 of the 256 candidate maps tried, likely ones first: :func:`candidate_order`,
the graphs from renamings of ``P``: :func:`_graph_basis`).

Examples
--------
>>> from trigfactor.groebner.ideal_ops import working_context, gb
>>> ctx = working_context(("c1", "s1", "c2", "s2", "v"))
>>> def curve(names):                                  # cos = v on a circle
...     k = working_context(names); c, s, v = k.gens()
...     return gb([c - v, c**2 + s**2 - 1], k)
>>> P, Q = curve(("c1", "s1", "v")), curve(("c2", "s2", "v"))
>>> found, complete = graph_components(ctx, P, Q, ("c1", "s1", "v"), ("c2", "s2", "v"),
...                                    [(0, 1)], [(2, 3)], "v")
>>> complete, [str(G[:2]) for G, _ in found]       # s2 = s1 and s2 = -s1 (and c2 = c1)
(True, ['[c2 - v, s1 - s2]', '[c2 - v, s1 + s2]'])
"""

from functools import lru_cache
from itertools import product

from trigfactor.groebner.ideal_ops import (block_order, check_deadline, contains_all, dimension_of, gb,
                                      integer_basis, is_unit, reduces_to_zero,
                                      same_ideal, basis_key, to_context, working_context)
from trigfactor.groebner.dimension import independent_set, leading_exponents
from trigfactor.groebner.fglm import is_zero_dimensional, standard_monomials
from trigfactor.groebner.bases import integer_multiple, leading_monomial
from trigfactor.decompose.certify import certify_prime

__all__ = ["graph_components", "graph_basis", "check_graph", "check_family", "degree_over",
           "curve_degree", "candidate_order", "signed_maps",
           "CIRCLE_ISOMETRIES", "MAX_MAPS"]

#: ``(c', s')`` as ``((sign, 0 or 1), (sign, 0 or 1))``: ``c' = sign * (c, s)[index]``; the
#: eight isometries of the circle with rational matrices (rotations by multiples of pi/2
#: and the reflections through the axes and diagonals).
CIRCLE_ISOMETRIES = tuple(((a, i), (b, 1 - i)) for i in (0, 1) for a in (1, -1) for b in (1, -1))

#: Candidate maps tried at most (``(8 |angles of P|) ** |angles of Q|``): 256 for two
#: angles on each side; larger blocks are left to the search.
MAX_MAPS = 4096


def degree_over(P, ctx, v, deadline=None, memo=None):
    """``dim_K K[x]/P^e`` over ``K = Q(v)`` for a curve ``P`` (reduced grevlex basis in
    ``ctx``, ``v`` the name of one generator); ``None`` unless ``{v}`` is a maximal
    independent set (``P`` one-dimensional and meeting ``Q[v]`` in zero).  ``memo``
    remembers the block basis (:func:`~trigfactor.groebner.ideal_ops.gb`; the primality
    certificate of ``P`` computes the same one).

    >>> from trigfactor.groebner.ideal_ops import working_context, gb
    >>> ctx = working_context(("c", "s", "v")); c, s, v = ctx.gens()
    >>> degree_over(gb([c - v, c**2 + s**2 - 1], ctx), ctx, "v")
    2
    >>> degree_over(gb([v - 1, c**2 + s**2 - 1], ctx), ctx, "v") is None
    True

    With ``v`` first in grevlex a leading monomial may be a power of ``v`` alone
    (``v**2 - c`` here): independence is read off the block basis instead.

    >>> ctx = working_context(("v", "c", "s")); v, c, s = ctx.gens()
    >>> degree_over(gb([v**2 - c, c**2 + s**2 - 1], ctx), ctx, "v")
    2
    """
    names = ctx.names()
    vi = names.index(v)
    if any(all(d == 0 for j, d in enumerate(p.degrees()) if j != vi) for p in P) \
            or dimension_of(P, ctx) != 1:
        return None                    # an element in v alone (L - 25), or not a curve
    xs = [i for i in range(ctx.nvars()) if i != vi]
    order = block_order([[names[i] for i in xs], [v]])
    B = gb(P, ctx, order, deadline=deadline, memo=memo)
    if any(all(g.degrees()[i] == 0 for i in xs) for g in B):
        return None                    # P meets Q[v]: v is not independent
    # dimension one and v independent: K[x]/P^e is finite, of the staircase's size
    leads = [tuple(leading_monomial(g, order)[i] for i in xs) for g in B]
    if not is_zero_dimensional(leads, range(len(xs))):
        return None
    return len(standard_monomials(leads, len(xs)))


def _signed_images(x_pairs):
    """For every angle ``(c, s)`` of ``x_pairs`` (indices in the context), its eight images
    ``(c', s')`` under :data:`CIRCLE_ISOMETRIES`, as ``((sign, index), (sign, index))``:
    ``c' = sign * x_index``."""
    out = []
    for pair in x_pairs:
        for (a, i), (b, j) in CIRCLE_ISOMETRIES:
            out.append(((a, pair[i]), (b, pair[j])))
    return out


def _graph_basis(P, maps, signed, ctx, deadline=None, memo=None, target=None):
    """Reduced grevlex basis of ``<P> + <maps>``, the graph ``y = rho(x)`` over the reduced
    basis ``P`` (in ``ctx``), ``signed[y] = (sign, x)`` for ``y - sign * x`` in ``maps``.

    Each ``x`` and its copies ``y`` (one for a pair sum, one per further block for the
    lifted graphs of :mod:`trigfactor.decompose.lifted`) form a group; ``w`` is the group's
    last variable in the order.  The basis is ``{u - sign w}`` for the others ``u`` of each
    group together with the reduced basis ``B`` of ``P`` written in the ``w``
    (``x = sign w`` substituted): their leading monomials are coprime, so the S-pairs
    between them reduce to zero, and no term of one is divisible by a leading monomial of
    another when ``B`` has none of degree one.  When the renaming of ``P``'s variables is
    order-preserving, ``P`` written in the ``w`` is already ``B`` (up to signs that leave
    the leading monomials in place), and so it is when the renamed ``P`` is the
    order-preserving renaming of ``P`` (a symmetric ``P``).  On the paper's Eq. (1): 4
    bases in 9 variables (6 ms) replaced by renamings.  Otherwise (or when a check
    fails) the basis is computed -- unless ``target`` (a reduced basis in ``ctx`` of a prime
    of the same dimension as ``P``: the other block's prime ``Q`` of a fiber product
    ``P + Q`` whose graph this is) contains the renamed ``P``.  The renamed ``P`` is the
    image of ``P`` under the automorphism swapping each ``x`` with its ``w``, a prime of
    the dimension of ``P``; a prime inside a prime of the same dimension is that prime, so
    the reduced basis is ``target``'s (the graphs of Eq. (1) and of the k-chains: the
    renamed basis is the new block's curve, ``Q = Gamma ∩ Q[y, v]``).

    >>> ctx = working_context(("c1", "s1", "c2", "s2", "v")); c1, s1, c2, s2, v = ctx.gens()
    >>> P = gb([c1 - v, c1**2 + s1**2 - 1], ctx)
    >>> maps = [c2 - c1, s2 + s1]
    >>> _graph_basis(P, maps, {2: (1, 0), 3: (-1, 1)}, ctx) == gb(P + maps, ctx)
    True
    >>> ctx = working_context(("c1", "s1", "c2", "s2", "c3", "s3", "v"))
    >>> c1, s1, c2, s2, c3, s3, v = ctx.gens()
    >>> P = gb([c1 - v, c1**2 + s1**2 - 1], ctx)
    >>> maps = [c2 - c1, s2 + s1, c3 + c1, s3 - s1]          # two copies of each
    >>> _graph_basis(P, maps, {2: (1, 0), 3: (-1, 1), 4: (-1, 0), 5: (1, 1)},
    ...              ctx) == gb(P + maps, ctx)
    True
    """
    groups = {}
    for y, (sign, x) in signed.items():
        groups.setdefault(x, [(1, x)]).append((sign, y))
    used = sorted({i for p in P for i, d in enumerate(p.degrees()) if d})
    if any(i in signed for i in used) or any(x in signed for x in groups):
        return gb(list(P) + list(maps), ctx, deadline=deadline)
    g = ctx.gens()
    back, last, linear = list(g), {}, []
    for x, members in groups.items():
        sw, w = max(members, key=lambda m: m[1])      # x = sw * w
        last[x] = (sw, w)
        back[x] = sw * g[w]
        linear += [g[u] - su * sw * g[w] for su, u in members if u != w]
    # the renamed P depends on P and the renaming alone: the lifted graphs over P share
    # it (16 graphs of the 3-chain, 4 renamings)
    key = ("renamed", id(P), id(target), tuple(sorted(last.items())))
    hit = memo.get(key) if memo is not None else None
    if hit is not None and hit[0] is P and hit[1] is target:
        moved = hit[2]
    else:
        moved = _renamed(P, back, used, {x: w for x, (_, w) in last.items()}, ctx, deadline,
                         memo, target)
        if memo is not None:
            memo[key] = (P, target, moved)
    if any(p.total_degree() <= 1 for p in moved):
        return gb(list(P) + list(maps), ctx, deadline=deadline)
    # sorted as gb() sorts: by leading monomial (FLINT's first term in the degrevlex
    # context), ascending in grevlex
    return sorted(moved + linear, key=lambda p: _grevlex_key(p.monomial(0)))


def _renamed(P, back, used, last, ctx, deadline, memo, target):
    """The reduced basis of ``P`` with ``x = back[x]`` substituted (:func:`_graph_basis`;
    ``last[x]`` is the variable ``x`` goes to, ``used`` the variables of ``P``)."""
    g = ctx.gens()
    moved = [p.compose(*back) for p in P]
    moved = [p / p.leading_coefficient() for p in moved]
    image = [last.get(i, i) for i in used]
    if image != sorted(image) or len(set(image)) != len(image):
        # not order-preserving; but when P is symmetric (the two joints of a 4R chain
        # swapped) its renamed basis is the order-preserving renaming of P, reduced
        straight = list(g)
        for x, w in zip(sorted(last), sorted(last.values())):
            straight[x] = g[w]
        keys = {str(p.compose(*straight)) for p in P}
        if len(keys) != len(moved) or any(str(p) not in keys for p in moved):
            moved = _renamed_basis(moved, P, ctx, deadline, memo, target)
    return moved


def _grevlex_key(e):
    """Sort key of an exponent tuple, ascending in grevlex on the context's order: the
    total degree, then the smaller exponent of the last variable where they differ.

    >>> sorted([(1, 0), (0, 2), (0, 1), (1, 1)], key=_grevlex_key)
    [(0, 1), (1, 0), (0, 2), (1, 1)]
    """
    return (sum(e), tuple(-d for d in reversed(e)))


def _renamed_basis(moved, P, ctx, deadline, memo, target):
    """The reduced basis of ``<moved>``, the renamed prime ``P`` (:func:`_graph_basis`):
    ``target`` when it holds ``moved`` and has the dimension of ``P``, else computed
    (``memo``: the lifted graphs over ``P`` with the same last block share it)."""
    if target is not None:
        used = {i for p in moved for i, d in enumerate(p.degrees()) if d}
        inside = {i for p in target for i, d in enumerate(p.degrees()) if d}
        on = inside | {i for p in P for i, d in enumerate(p.degrees()) if d}
        if used <= inside and _dimension_on(P, ctx, on) == _dimension_on(target, ctx, on) \
                and contains_all(target, moved, ctx):
            return list(target)
    key = ("renamed basis", tuple(ctx.names())) + tuple(sorted(str(p) for p in moved))
    hit = memo.get(key) if memo is not None else None
    if hit is None:
        hit = gb(moved, ctx, deadline=deadline)
        if memo is not None:
            memo[key] = hit
    return list(hit)


def _dimension_on(B, ctx, on):
    """The dimension of the ideal of the grevlex basis ``B`` (in ``ctx``) in the ring of the
    variables ``on`` (indices, a superset of those ``B`` uses): the variables in no leading
    monomial are independent, the others are searched (the search over all of them is
    exponential: 4 ms in the 13 variables of the 3-chain, 0.1 ms so)."""
    leads = leading_exponents(B, ctx)
    held = sorted({i for e in leads for i, d in enumerate(e) if d})
    found = independent_set([tuple(e[i] for i in held) for e in leads], len(held))
    return -1 if found is None else len(on) - len(held) + len(found)


def graph_basis(base, maps, ctx, base_names, deadline=None, memo=None, target=None):
    """Reduced grevlex basis (in ``ctx``) of ``<base> + <maps>`` for maps ``y - sign * x``
    (``x`` a generator of ``base_names``, ``y`` one outside), built from ``base`` (a
    reduced basis in ``ctx``) as :func:`_graph_basis` builds it; other maps: computed.
    ``memo`` (a dict) keeps the bases of renamed ``base`` by their generators; ``target``
    is a prime the renamed ``base`` may be (:func:`_graph_basis`).

    >>> ctx = working_context(("c1", "s1", "c2", "s2", "v")); c1, s1, c2, s2, v = ctx.gens()
    >>> P = gb([c1 - v, c1**2 + s1**2 - 1], ctx)
    >>> graph_basis(P, [c2 - c1, s2 + s1], ctx, ("c1", "s1", "v")) == gb(P + [c2 - c1, s2 + s1], ctx)
    True
    """
    names = ctx.names()
    signed = signed_maps(maps, {names.index(n) for n in base_names})
    if signed is None:
        return gb(list(base) + list(maps), ctx, deadline=deadline)
    return _graph_basis(base, maps, signed, ctx, deadline, memo, target)


def signed_maps(maps, inside):
    """``{y: (sign, x)}`` (variable indices) when every map is ``y - sign * x`` up to a
    factor, ``sign`` = +-1, ``x`` in the index set ``inside``, distinct ``y`` outside it;
    else ``None``.

    >>> ctx = working_context(("c1", "s1", "c2", "s2")); c1, s1, c2, s2 = ctx.gens()
    >>> signed_maps([c2 - c1, -s2 - s1], {0, 1})
    {2: (1, 0), 3: (-1, 1)}
    >>> signed_maps([c2 - 2 * c1], {0, 1}) is None
    True
    """
    signed = {}
    for q in maps:
        monoms, coeffs = q.monoms(), q.coeffs()
        if len(monoms) != 2 or any(sum(e) != 1 for e in monoms):
            return None
        (i, a), (j, b) = ((e.index(1), c) for e, c in zip(monoms, coeffs))
        if i in inside:
            (i, a), (j, b) = (j, b), (i, a)
        if i in inside or j not in inside or i in signed or a * a != 1 or b * b != 1:
            return None
        signed[i] = (-int(b / a), j)                 # y - sign x, up to the factor a
    return signed


@lru_cache(maxsize=64)
def candidate_order(nx, ny):
    """The candidate maps of :func:`graph_components` for ``nx`` angles of ``P`` and ``ny``
    of ``Q``, as tuples ``(8 a + k, ...)`` (one per angle of ``Q``: angle ``a`` of ``P``
    under the isometry ``k`` of :data:`CIRCLE_ISOMETRIES`), the likely ones first: those
    sending distinct angles to distinct angles, then by their largest and their total
    isometry index (the identity and the reflection ``s -> -s`` are 0 and 1).

    The graphs found are the same in any order; the search stops once they are all the
    minimal primes.  On the paper's Eq. (1) the four graphs (two permutations, each with
    the identity or both reflections) are the 1st, 2nd, 7th and 8th of this order, the
    9th, 26th, 129th and 146th of the plain product.

    >>> candidate_order(2, 2)[:4]          # y0 -> x0, y1 -> x1 and swapped, then reflections
    ((0, 8), (8, 0), (0, 9), (1, 8))
    """
    def key(choice):
        angles, isometries = [k // 8 for k in choice], [k % 8 for k in choice]
        return (len(angles) - len(set(angles)), max(isometries), sum(isometries), choice)
    return tuple(sorted(product(range(8 * nx), repeat=ny), key=key))


def curve_degree(P, names, v, deadline=None, memo=None):
    """:func:`degree_over` in the context of ``names``, memoised in the dict ``memo`` by
    shape (positional renamings keep it: the second chain of a symmetric linkage)."""
    if memo is None:
        return degree_over(P, working_context(names), v, deadline)
    # by identity first: the shape is a renaming and a printout of the whole basis
    fast = ("degree of", id(P), names, v)
    hit = memo.get(fast)
    if hit is not None and hit[0] is P:
        return hit[1]
    key = ("degree", names.index(v)) + _shape(P, len(names))
    if key not in memo:
        memo[key] = degree_over(P, working_context(names), v, deadline, memo)
    memo[fast] = (P, memo[key])
    return memo[key]


def graph_components(ctx, P, Q, pnames, qnames, x_pairs, y_pairs, v, deadline=None, memo=None):
    """Minimal primes of ``P + Q`` that are graphs ``y = rho(x)`` (module docstring).

    Parameters
    ----------
    ctx : flint.fmpq_mpoly_ctx
        The working context of the sum (all names of ``pnames`` and ``qnames``).
    P, Q : list of fmpq_mpoly
        Reduced grevlex bases of two primes in the contexts of ``pnames`` and ``qnames``.
    x_pairs, y_pairs : list of (int, int)
        Indices in ``ctx`` of ``(c, s)`` of the angles of ``P`` and of ``Q``.
    v : str
        The one generator both share.
    memo : dict, optional
        A memo for the run (degrees of curves by shape).

    Returns
    -------
    (list, bool)
        ``(basis, maps)`` for the distinct graphs found: the reduced grevlex basis (in
        ``ctx``) and the polynomials ``y_i - rho_i(x)`` (see :func:`check_graph`), and
        whether they are all the minimal primes of ``P + Q``.  ``([], False)`` when the
        method does not apply (not two curves over ``v``, too many candidate maps).
    """
    if len(x_pairs) == 0 or len(y_pairs) == 0 or (8 * len(x_pairs)) ** len(y_pairs) > MAX_MAPS:
        return [], False
    DP = curve_degree(P, tuple(pnames), v, deadline, memo)
    DQ = curve_degree(Q, tuple(qnames), v, deadline, memo)
    if DP is None or DQ is None or DQ > DP:
        # a graph's field is K_P and contains K_Q: DQ divides DP
        return [], False
    Pu = [to_context(p, ctx) for p in P]
    g = ctx.gens()
    circles = {str(g[c] ** 2 + g[s] ** 2 - 1) for c, s in y_pairs}
    # cheapest test first; the circles of y map to circles of x (in P): no test
    Qfull = [to_context(q, ctx) for q in Q]
    Qu = sorted((q for q in Qfull if str(q) not in circles), key=len)
    signs = _signed_images(x_pairs)
    gens = ctx.gens()
    images = [tuple(sign * gens[i] for sign, i in pair) for pair in signs]
    ycoords = [i for pair in y_pairs for i in pair]
    # the candidate test in FLINT's integers: compositions there need no conversion
    # before the reduction (256 candidates, one or two generators each)
    vec = integer_basis(Pu, ctx)
    zctx = vec[0].context()
    Qz = [integer_multiple(q, zctx) for q in Qu]
    zg = zctx.gens()                   # (the working context's names, in its order)
    zimages = [tuple(sign * zg[i] for sign, i in pair) for pair in signs]
    found, keys = [], set()
    for choice in candidate_order(len(x_pairs), len(y_pairs)):
        check_deadline(deadline)
        zsubs = list(zctx.gens())
        for (c, s), k in zip(y_pairs, choice):
            zsubs[c], zsubs[s] = zimages[k]
        if not all(q.compose(*zsubs, ctx=zctx).reduction_primitive_part(vec).is_zero()
                   for q in Qz):
            continue
        subs = list(ctx.gens())
        signed = {}
        for (c, s), k in zip(y_pairs, choice):
            subs[c], subs[s] = images[k]
            signed[c], signed[s] = signs[k]
        maps = [ctx.gens()[i] - subs[i] for i in ycoords]
        G = _graph_basis(Pu, maps, signed, ctx, deadline, target=Qfull)
        if is_unit(G) or basis_key(G) in keys:
            continue                   # two maps that agree on V(P)
        keys.add(basis_key(G))
        found.append((G, maps))
        if len(found) == DQ:
            return found, True
    return found, False


def check_graph(basis, base, base_names, maps, ctx, deadline=None, proved=None):
    """Whether ``basis`` (reduced grevlex, ``ctx``) is proved prime as a graph over ``base``.

    ``base`` is a reduced grevlex basis in the context of ``base_names`` (names of
    ``ctx``) and ``maps`` are polynomials ``y_i - r_i`` with distinct generators ``y_i``
    outside ``base_names`` and ``r_i`` in ``Q[base_names]``.  If ``base`` is prime
    (:func:`~trigfactor.decompose.certify.certify_prime`, memoised in the dict ``proved``
    by identity) and ``basis`` generates ``<base> + <maps>``, then ``ctx``'s ring modulo
    it is ``Q[base_names]/<base>`` with free variables adjoined: a domain.

    >>> ctx = working_context(("c", "s", "y", "v")); c, s, y, v = ctx.gens()
    >>> bctx = working_context(("c", "s", "v"))
    >>> base = gb([bctx.gens()[0] - bctx.gens()[2], bctx.gens()[0]**2 + bctx.gens()[1]**2 - 1], bctx)
    >>> G = gb([c - v, c**2 + s**2 - 1, y + s], ctx)
    >>> check_graph(G, base, ("c", "s", "v"), [y + s], ctx)
    True
    >>> check_graph(G, base, ("c", "s", "v"), [y + s*c], ctx)   # not the ideal of G
    False
    """
    names = ctx.names()
    inside = {names.index(n) for n in base_names}
    ys = set()
    for q in maps:
        d = q.degrees()
        y = [i for i, e in enumerate(d) if e and i not in inside]
        if len(y) != 1 or d[y[0]] != 1 or y[0] in ys:
            return False
        ys.add(y[0])
        if (q - ctx.gens()[y[0]]).degrees()[y[0]] != 0:
            return False                   # y_i - r_i with r_i free of y_i (and of the others)
    proved = {} if proved is None else proved
    if not _proved_prime(base, base_names, deadline, proved):
        return False
    # (one list of base in ctx for all the graphs over it: FLINT's integer forms of its
    # elements and of the basis they form are cached by identity)
    key = ("base in", id(base), tuple(names))
    hit = proved.get(key)
    if hit is None or hit[0] is not base:
        hit = proved[key] = (base, [to_context(p, ctx) for p in base])
    based = hit[1]
    gens = based + list(maps)
    # Equality by zero remainders, which prove membership whatever the divisors
    # are: <base> + <maps> in <basis>, and basis in it, because modulo the maps
    # b(x, y) is b(x, r(x)), which must lie in <base>.  (A Gröbner basis of the
    # graph, as the search computes, only when a remainder is not zero.)
    images = list(ctx.gens())
    for q in maps:
        y = next(i for i, e in enumerate(q.degrees()) if e and i not in inside)
        images[y] = ctx.gens()[y] - q
    if contains_all(basis, gens, ctx) and _composed_in(basis, images, based, ctx):
        return True
    return same_ideal(gb(gens, ctx, deadline=deadline), basis)


def _composed_in(basis, images, base, ctx):
    """Whether ``b(images)`` lies in the ideal of the grevlex basis ``base`` for every ``b``
    of ``basis`` (all in ``ctx``).

    With integer images the compositions run in FLINT's integers, on the integer
    multiples of ``basis`` that the membership tests cache: no conversion of each
    composed polynomial (a third of :func:`check_graph` on the 3-chain).

    >>> ctx = working_context(("x", "y")); x, y = ctx.gens()
    >>> base = gb([x**2 - 1], ctx)
    >>> _composed_in([y**2 - 1, x - y], [x, x], base, ctx), _composed_in([y - 1], [x, x], base, ctx)
    (True, False)
    """
    if not base or not basis or is_unit(base):
        return all(reduces_to_zero(b.compose(*images), base, ctx) for b in basis)
    vec = integer_basis(base, ctx)
    zctx = vec[0].context()
    zimages = []
    for im in images:
        terms = im.to_dict()
        if any(c.q != 1 for c in terms.values()):
            return all(reduces_to_zero(b.compose(*images), base, ctx) for b in basis)
        zimages.append(zctx.from_dict({e: int(c.p) for e, c in terms.items()}))
    return all(z.compose(*zimages, ctx=zctx).reduction_primitive_part(vec).is_zero()
               for z in integer_basis(basis, ctx))


def _proved_prime(base, names, deadline, proved):
    """``certify_prime`` of a reduced basis in the context of ``names``, memoised by
    identity and by shape.

    The shape is the basis with its generators renamed by position.  Equal shapes
    mean that renaming the generators maps one ideal onto the other, a ring
    isomorphism: the second chain of a symmetric linkage is the first one renamed,
    and its curve needs no certificate of its own.
    """
    hit = proved.get(id(base))
    if hit is None or hit[0] is not base:
        shape = _shape(base, len(names))
        known = proved.get(shape)
        if known is None:
            known = proved[shape] = certify_prime(base, working_context(names), deadline,
                                                  memo=proved)
        hit = proved[id(base)] = (base, known)
    return hit[1]


def _shape(base, n):
    positional = working_context([f"_x{i}" for i in range(n)])
    return ("shape",) + tuple(sorted(str(p.compose(*positional.gens(), ctx=positional))
                                     for p in base))


def check_family(members, family, ctx, deadline=None, proved=None, others=()):
    """The generators (in ``ctx``) of ``S = P + Q`` if ``sqrt(S)`` is proved to be the
    intersection of ``members`` and ``others``, else ``None``.

    ``family`` holds ``P``, ``Q`` (reduced bases in the contexts of ``pnames``,
    ``qnames``) and the shared generator ``v``; ``members`` are reduced bases in ``ctx``,
    each already proved a graph over ``P`` (:func:`check_graph`), and ``others`` reduced
    bases in ``ctx`` already proved prime some other way.  The proof is the count of the
    module docstring: ``P`` and ``Q`` prime curves over ``v``, distinct members, each
    containing ``S``, whose degrees over ``K = Q(v)`` add up to ``D_P D_Q``.  A graph's
    degree is ``D_P`` (so ``D_Q`` graphs are all of it); another member's is read off
    its own block basis (:func:`degree_over`: it must be a curve with ``v``
    independent).  A prime containing ``S`` with ``v`` independent is a prime of the
    reduced algebra ``K[x]/P^e ⊗ K[y]/Q^e``, whose residue field has that degree; the
    degrees of distinct primes add up to at most ``D_P D_Q``, with equality only when
    they are all of its primes (a product of fields), i.e. all the minimal primes of
    ``S`` (each is a curve over ``v``: lifted, item 3).  The verification then needs no
    intersection of the members: ``S`` stands for it.

    >>> ctx = working_context(("c1", "s1", "c2", "s2", "v"))
    >>> def curve(names):
    ...     k = working_context(names); c, s, v = k.gens()
    ...     return gb([c - v, c**2 + s**2 - 1], k)
    >>> P, Q = curve(("c1", "s1", "v")), curve(("c2", "s2", "v"))
    >>> family = {"P": P, "pnames": ("c1", "s1", "v"), "Q": Q, "qnames": ("c2", "s2", "v"),
    ...           "v": "v"}
    >>> found, _ = graph_components(ctx, P, Q, family["pnames"], family["qnames"],
    ...                             [(0, 1)], [(2, 3)], "v")
    >>> S = check_family([G for G, _ in found], family, ctx)
    >>> len(S), check_family([found[0][0]], family, ctx)       # one graph is not all of it
    (4, None)
    """
    proved = {} if proved is None else proved
    P, pn, v = (family[k] for k in ("P", "pnames", "v"))
    # more blocks over P (the lifted graphs of trigfactor.decompose.lifted): the tensor
    # product of the fields K_P, K_Q1, ..., K_Qm is reduced of degree DP * DQ1 * ... * DQm,
    # its primes are all the minimal primes of S (a fiber product of curves over the
    # v-line has only curves over it as components), and each graph has degree DP
    blocks = [(P, pn, family.get("pshort"))] + [(family["Q"], family["qnames"],
                                                 family.get("qshort"))]
    blocks += [tuple(b) for b in family.get("more", ())]
    total, DP = 1, None
    for n, (B, bn, _) in enumerate(blocks):
        D = curve_degree(B, tuple(bn), v, deadline, proved)
        if D is None or v not in bn or any(set(bn) & set(blocks[m][1]) != {v}
                                           for m in range(n)):
            return None
        total *= D
        DP = D if n == 0 else DP
    others = list(others)
    if len(members) * DP > total or (not others and len(members) * DP != total):
        return None
    if not all(_proved_prime(B, bn, deadline, proved) for B, bn, _ in blocks):
        return None
    S = [to_context(p, ctx) for B, _, _ in blocks for p in B]
    everyone = list(members) + others
    if not all(contains_all(M, S, ctx) for M in everyone):
        return None
    # distinct: reduced bases of one order are equal iff the ideals are
    if len({basis_key(M) for M in everyone}) != len(everyone):
        return None
    if others:
        names = tuple(ctx.names())
        degrees = [curve_degree(M, names, v, deadline, proved) for M in others]
        if any(d is None for d in degrees) or len(members) * DP + sum(degrees) != total:
            return None
    # fewer generators of S when the family has some that generate P and Q (the
    # verification multiplies them with the other components': 20 x 7 products on the
    # paper's Eq. (1), 8 x 7 so)
    short = []
    for basis, names, sub in blocks:
        if not sub or not _generates(sub, basis, names, deadline, proved):
            sub = basis
        short += [to_context(p, ctx) for p in sub]
    return short


def _generates(polys, basis, names, deadline, proved):
    """Whether ``polys`` generate the ideal of the reduced grevlex ``basis`` (context of
    ``names``); memoised in ``proved`` by shape (positional renamings keep the answer)."""
    if not all(p.context() is basis[0].context() for p in polys):
        return False
    key = ("generates", _shape(polys, len(names))) + _shape(basis, len(names))
    if key not in proved:
        wctx = working_context(names)
        proved[key] = same_ideal(gb([to_context(p, wctx) for p in polys], wctx,
                                    deadline=deadline), [to_context(p, wctx) for p in basis])
    return proved[key]
