"""FGLM: change of monomial order for zero-dimensional ideals (used by :func:`trigfactor.groebner.bases.groebner`).

The walk over monomials in the target order decides linear dependencies modulo a
prime, then the coefficients come from one exact rational solve, and the result is
checked; see :func:`fglm`.
"""

import heapq
import time

import flint

from trigfactor.errors import IdealError, TimeoutExceeded, VerificationError, timeout_step
from trigfactor.groebner.reduction import _divides, reduce_many

__all__ = ["fglm", "standard_monomials", "multiplication_maps", "form_matrix",
           "is_zero_dimensional"]


def standard_monomials(lms, n, limit=None):
    """The monomials outside the monomial ideal of ``lms`` (a finite order ideal),
    breadth first from 1; ``[]`` for the unit ideal.  Past ``limit`` monomials the
    quotient is taken for infinite (:class:`~trigfactor.errors.IdealError`)."""
    start = (0,) * n
    if any(not any(t) for t in lms):
        return []
    seen, out, queue = {start}, [], [start]
    for m in queue:
        out.append(m)
        for j in range(n):
            c = m[:j] + (m[j] + 1,) + m[j + 1:]
            if c not in seen and not any(_divides(t, c) for t in lms):
                seen.add(c)
                queue.append(c)
        if limit is not None and len(seen) > limit:
            raise IdealError("the quotient is not zero-dimensional (too many standard monomials)")
    return out


def multiplication_maps(basis, order, ctx, std):
    """Exact multiplication maps of ``Q[x]/<basis>`` (zero-dimensional) on the standard
    monomials ``std``: ``columns[j][k]`` is the normal form of ``x_j * std[k]`` as
    ``{row: fmpq}``, the border monomials reduced in one batch."""
    n = ctx.nvars()
    col = {m: k for k, m in enumerate(std)}
    border = sorted({m[:j] + (m[j] + 1,) + m[j + 1:] for m in std for j in range(n)} - set(col))
    nf = dict(zip(border, reduce_many([ctx.from_dict({e: 1}) for e in border], basis, order,
                                       ctx)))

    def vector(e):
        if e in col:
            return {col[e]: flint.fmpq(1)}
        return {col[t]: flint.fmpq(c) for t, c in zip(nf[e].monoms(), nf[e].coeffs())}

    return [[vector(m[:j] + (m[j] + 1,) + m[j + 1:]) for m in std] for j in range(n)]


def form_matrix(columns, coeffs, dim):
    """The matrix (``fmpq_mat``, ``dim x dim``) of multiplication by ``sum c_j x_j`` on the
    standard monomials, from the columns of :func:`multiplication_maps`;
    ``coeffs`` is ``{j: c_j}``."""
    M = flint.fmpq_mat(dim, dim)
    for j, c in coeffs.items():
        for k, vec in enumerate(columns[j]):
            for r, v in vec.items():
                M[r, k] += c * v
    return M


def is_zero_dimensional(lms, positions):
    """Whether a power of each variable at ``positions`` is among the leading monomials ``lms``
    (for those of a Gröbner basis: the quotient is finite in these variables).

    >>> is_zero_dimensional([(2, 0), (1, 1), (0, 3)], [0, 1]), is_zero_dimensional([(1, 1)], [0])
    (True, False)
    """
    return all(any(t[i] and sum(t) == t[i] for t in lms) for i in positions)


# Primes below 2**20: products of two residues stay below 2**40, so a product
# of a D x D matrix by a vector fits int64 for D < 2**23.
_FGLM_PRIMES = (1048573, 1048571, 1048559, 1048549, 1048517)


@timeout_step("FGLM")
def fglm(basis, source, target, ctx, deadline):
    """Reduced basis for ``target`` from the reduced ``source`` basis of a
    zero-dimensional ideal (Faugère–Gianni–Lazard–Mora).

    The walk over monomials in ``target`` order decides, modulo a prime, which
    monomials are standard; the coefficients then come exactly from one rational
    solve against the normal forms of the new standard monomials.  The prime's
    decisions are checked: the new staircase must have the source's size and
    its normal forms must be independent over Q, which together make the result
    a Gröbner basis of the ideal.
    """
    import numpy as np

    n, names = ctx.nvars(), tuple(ctx.names())
    skey = source.sort_key(names)
    tkey = target.sort_key(names)
    old = standard_monomials([max(g.monoms(), key=skey) for g in basis], n)
    dim = len(old)
    col = {m: k for k, m in enumerate(old)}
    # Multiplication matrices of Q[x]/I on the source standard basis.
    columns = multiplication_maps(basis, source, ctx, old)

    # Exact multiplication matrices, and their nonzero entries (the matrices
    # are often sparse) for the modular images.
    qmats = [flint.fmpq_mat(dim, dim) for _ in range(n)]
    sparse = []
    for q, cols in zip(qmats, columns):
        rs, ks, cs = [], [], []
        for k, v in enumerate(cols):
            for r, c in v.items():
                q[r, k] = c
                rs.append(r)
                ks.append(k)
                cs.append(c)
        sparse.append((rs, ks, cs))
    denominators = {c.q for _, _, cs in sparse for c in cs}

    for p in _FGLM_PRIMES:
        if any(d % p == 0 for d in denominators):
            continue
        inverse = {d: pow(int(d % p), -1, p) for d in denominators}
        mats = []
        for rs, ks, cs in sparse:
            a = np.zeros((dim, dim), dtype=np.int64)
            a[rs, ks] = [int(c.p % p) * inverse[c.q] % p for c in cs]
            mats.append(a)
        stair, new_lms, rows = _fglm_walk(mats, p, dim, col[(0,) * n], n, tkey, deadline)
        if len(stair) == dim:
            break
    else:
        raise VerificationError("FGLM found no prime giving a staircase of the right size",
                                basis)

    # Exact normal forms along the same multiplication paths, in C (fmpq_mat);
    # a standard monomial of the source is its own normal form.
    vecs = {}
    units = {}

    def unit(k):
        if k not in units:
            e = [0] * dim
            e[k] = 1
            units[k] = flint.fmpq_mat(dim, 1, e)
        return units[k]

    for m, (j, pred) in list(stair.items()) + new_lms:
        vecs[m] = unit(col[m]) if m in col else qmats[j] * vecs[pred]
    sm = list(stair)
    # (rows are the vectors; transposed, they are the columns)
    S = flint.fmpq_mat([vecs[m].entries() for m in sm]).transpose()
    R = (flint.fmpq_mat([vecs[m].entries() for m, _ in new_lms]).transpose() if new_lms
         else flint.fmpq_mat(dim, 0))
    try:
        C = S.solve(R)
    except ZeroDivisionError:
        raise VerificationError("FGLM staircase is dependent over Q", basis) from None
    out = []
    for k, (m, _) in enumerate(new_lms):
        d = {m: flint.fmpq(1)}
        for i, b in enumerate(sm):
            c = C[i, k]
            if c != 0:
                d[b] = -c
        out.append(ctx.from_dict(d))
    return sorted(out, key=lambda g: tkey(max(g.monoms(), key=tkey)))


def _fglm_walk(mats, p, dim, one_col, n, tkey, deadline):
    """The modular walk of FGLM: target staircase and new leading monomials,
    each with the multiplication path ``(j, predecessor)`` that reaches it."""
    import numpy as np

    start = (0,) * n
    heap = [(tkey(start), start, None, None)]
    seen = set()
    stair, new_lms, rows, vec = {}, [], [], {}
    while heap:
        if deadline is not None and time.monotonic() > deadline:
            raise TimeoutExceeded("FGLM ran past its deadline")
        _, m, j, pred = heapq.heappop(heap)
        if m in seen or any(_divides(t, m) for t, _ in new_lms):
            continue
        seen.add(m)
        if pred is None:
            v = np.zeros(dim, dtype=np.int64)
            v[one_col] = 1
        else:
            v = mats[j] @ vec[pred] % p
        w = v.copy()
        for piv, row in rows:
            if w[piv]:
                w = (w - w[piv] * row) % p
        nz = np.flatnonzero(w)
        if not len(nz):
            new_lms.append((m, (j, pred)))
            continue
        piv = int(nz[0])
        rows.append((piv, w * pow(int(w[piv]), -1, p) % p))
        stair[m] = (j, pred)
        vec[m] = v
        for i in range(n):
            c = m[:i] + (m[i] + 1,) + m[i + 1:]
            if c not in seen:
                heapq.heappush(heap, (tkey(c), c, i, m))
    return stair, new_lms, rows


