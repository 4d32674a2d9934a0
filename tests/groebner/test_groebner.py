"""Tests of :mod:`trigfactor.groebner.bases`: reduced bases against Singular, and
Hypothesis properties of the basis (membership, reducedness, the GB criterion)."""

import re
import shutil
import subprocess
import time

import flint
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from trigfactor.errors import IdealError, TimeoutExceeded
from trigfactor.groebner.bases import (
    MonomialOrder,
    groebner,
    is_groebner,
    leading_monomial,
    leading_term,
    reduce,
)

SINGULAR = shutil.which("Singular") or ("/usr/bin/Singular"
                                        if shutil.which("/usr/bin/Singular") else None)
needs_singular = pytest.mark.skipif(
    SINGULAR is None, reason="Singular is not installed (looked for Singular on PATH "
                             "and /usr/bin/Singular); the reference bases come from it")


# ---------------------------------------------------------------------------
# Example ideals
# ---------------------------------------------------------------------------

def _zero(ctx):
    return ctx.from_dict({})


def katsura(n):
    names = tuple(f"x{i}" for i in range(n + 1))
    ctx = flint.fmpq_mpoly_ctx.get(names, "degrevlex")
    X = ctx.gens()

    def u(i):
        i = abs(i)
        return X[i] if i <= n else _zero(ctx)

    polys = [sum((u(i) for i in range(-n, n + 1)), _zero(ctx)) - 1]
    for m in range(n):
        polys.append(sum((u(k) * u(m - k) for k in range(-n, n + 1)), _zero(ctx)) - u(m))
    return ctx, polys


def cyclic(n):
    names = tuple(f"z{i}" for i in range(n))
    ctx = flint.fmpq_mpoly_ctx.get(names, "degrevlex")
    X = ctx.gens()
    polys = []
    for d in range(1, n):
        s = _zero(ctx)
        for i in range(n):
            t = ctx.constant(1)
            for k in range(d):
                t = t * X[(i + k) % n]
            s += t
        polys.append(s)
    prod = ctx.constant(1)
    for x in X:
        prod *= x
    polys.append(prod - 1)
    return ctx, polys


def circles():
    """Two unit circles (cos/sin of two angles) and a loop-closure equation."""
    ctx = flint.fmpq_mpoly_ctx.get(("sa", "ca", "sb", "cb"), "degrevlex")
    sa, ca, sb, cb = ctx.gens()
    return ctx, [ca**2 + sa**2 - 1, cb**2 + sb**2 - 1,
                 2 * ca + 3 * cb - 4, 2 * sa + 3 * sb - 1]


def circles_positive_dim():
    ctx = flint.fmpq_mpoly_ctx.get(("sa", "ca", "sb", "cb", "s"), "degrevlex")
    sa, ca, sb, cb, s = ctx.gens()
    return ctx, [ca**2 + sa**2 - 1, cb**2 + sb**2 - 1,
                 ca * cb - sa * sb - s, 3 * sa + sb * s - 2]


def twisted_cubic():
    ctx = flint.fmpq_mpoly_ctx.get(("t", "x", "y", "z"), "degrevlex")
    t, x, y, z = ctx.gens()
    return ctx, [x - t, y - t**2, z - t**3]


# ---------------------------------------------------------------------------
# Singular reference
# ---------------------------------------------------------------------------

def _singular_ordering(order):
    code = {"lex": "lp", "deglex": "Dp", "grevlex": "dp"}
    if len(order.blocks) == 1:
        return code[order.blocks[0][0]]
    return "(" + ",".join(f"{code[k]}({len(v)})" for k, v in order.blocks) + ")"


def _parse(text, ctx):
    env = dict(zip(ctx.names(), ctx.gens()))
    env["Q"] = flint.fmpq
    src = re.sub(r"(?<![\w*])(\d+)", r"Q(\1)", text.replace("^", "**"))
    return eval(src, {"__builtins__": {}}, env)   # Singular's own output, trusted


def singular_std(polys, ctx, order, command="std"):
    """Singular's reduced basis (``option(redSB)``), made monic, as strings.

    ``command="stdfglm"`` for zero-dimensional ideals under lex or block orders,
    where Singular's own ``std`` takes minutes."""
    gens = ",".join(str(p).replace("**", "^") for p in polys)
    script = (f"ring r=0,({','.join(order.variables)}),{_singular_ordering(order)};\n"
              f"short=0; option(redSB); option(redTail);\nideal i = {gens};\nideal g = {command}(i);\n"
              "int k; for (k=1; k<=size(g); k++) { print(g[k]); }\nquit;\n")
    out = subprocess.run([SINGULAR, "-q", "--no-rc"], input=script, capture_output=True,
                         text=True, timeout=60, check=True).stdout
    basis = [_parse(line.strip(), ctx) for line in out.splitlines() if line.strip()]
    return sorted(str(g / leading_term(g, order)[0]) for g in basis)


def _orders(names):
    h = len(names) // 2
    return [
        MonomialOrder.grevlex(names),
        MonomialOrder.grevlex(names[::-1]),
        MonomialOrder.deglex(names),
        MonomialOrder.block([names[:h], names[h:]]),
        MonomialOrder.block([names[:1], names[1:]]),
        MonomialOrder.block([names[:h], names[h:]], inner=["lex", "grevlex"]),
        MonomialOrder.block([names[:h], names[h:]], inner=["deglex", "grevlex"]),
    ]


CASES = {
    "katsura4": katsura(4),
    "katsura5": katsura(5),
    "cyclic4": cyclic(4),
    "cyclic5": cyclic(5),
    "circles": circles(),
    "circles-pos-dim": circles_positive_dim(),
    "twisted-cubic": twisted_cubic(),
}

# All orders on the small cases; katsura-5 and cyclic-5 only under graded
# orders, since Singular's own std needs 30 s for katsura-5 under (dp(3),dp(3)).
_SMALL = ["katsura4", "cyclic4", "circles", "circles-pos-dim", "twisted-cubic"]
_REFERENCE_CASES = [(name, i) for name in _SMALL for i in range(7)] + [
    (name, i) for name in ("katsura5", "cyclic5") for i in range(3)] + [
    (name, "lex") for name in _SMALL]


@needs_singular
@pytest.mark.parametrize("method", ["auto", "buchberger"])
@pytest.mark.parametrize("name,which", _REFERENCE_CASES)
def test_reduced_basis_matches_singular(name, which, method):
    ctx, polys = CASES[name]
    names = ctx.names()
    order = MonomialOrder.lex(names) if which == "lex" else _orders(names)[which]
    basis = groebner(polys, order, deadline=time.monotonic() + 20, method=method)
    assert sorted(str(g) for g in basis) == singular_std(polys, ctx, order)
    # The documented shape: monic, ascending leading monomials, same context.
    key = order.sort_key(names)
    lms = [leading_monomial(g, order) for g in basis]
    assert lms == sorted(lms, key=key)
    assert all(leading_term(g, order)[0] == 1 for g in basis)
    assert all(g.context() is ctx for g in basis)


@needs_singular
@pytest.mark.parametrize("name", ["katsura5", "cyclic5", "circles"])
@pytest.mark.parametrize("which", ["lex", 3, 5])
def test_fglm_path_matches_singular_stdfglm(name, which):
    ctx, polys = CASES[name]
    names = ctx.names()
    order = MonomialOrder.lex(names) if which == "lex" else _orders(names)[which]
    basis = groebner(polys, order, deadline=time.monotonic() + 20)
    assert sorted(str(g) for g in basis) == singular_std(polys, ctx, order, "stdfglm")


# ---------------------------------------------------------------------------
# Interface
# ---------------------------------------------------------------------------

def test_unit_and_zero_ideals():
    ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    x, y = ctx.gens()
    assert groebner([x * y - 1, x], "grevlex") == [ctx.constant(1)]
    assert groebner([ctx.constant(3)], "lex") == [ctx.constant(1)]
    assert groebner([_zero(ctx), _zero(ctx)], "lex") == []
    assert groebner([], "lex") == []


def test_order_variables_subset_and_errors():
    ctx = flint.fmpq_mpoly_ctx.get(("x", "y", "z"), "lex")
    x, y, z = ctx.gens()
    # z is a generator of the context but unused: an order on x, y is enough.
    assert groebner([x - y**2, y**3 - 1], MonomialOrder.lex(["x", "y"])) == \
        groebner([x - y**2, y**3 - 1], MonomialOrder.lex(["x", "y", "z"]))
    with pytest.raises(IdealError, match="does not list"):
        groebner([x - z], MonomialOrder.lex(["x", "y"]))
    with pytest.raises(IdealError, match="not generators"):
        groebner([x], MonomialOrder.lex(["x", "w"]))
    other = flint.fmpq_mpoly_ctx.get(("x", "y"), "lex")
    with pytest.raises(IdealError, match="different contexts"):
        groebner([x, other.gen(0)], "lex")
    with pytest.raises(IdealError, match="twice"):
        MonomialOrder.lex(["x", "x"])
    with pytest.raises(IdealError, match="inner order"):
        MonomialOrder.block([["x"], ["y"]], inner="revlex")
    with pytest.raises(IdealError):
        groebner([x], "revlex")


def test_order_value_semantics():
    a = MonomialOrder.block([["x", "y"], ["z"]])
    b = MonomialOrder.block([["x", "y"], ["z"]], inner="grevlex")
    assert a == b and hash(a) == hash(b) and len({a, b}) == 1
    assert MonomialOrder.block([["x", "y"]]) == MonomialOrder.grevlex(["x", "y"])
    assert MonomialOrder.grevlex(["x"]) == MonomialOrder.lex(["x"])
    assert MonomialOrder.lex(["x", "y"]) != MonomialOrder.lex(["y", "x"])
    with pytest.raises(AttributeError):
        a.foo = 1
    assert eval(repr(a), {"MonomialOrder": MonomialOrder}) == a


def test_grevlex_is_maple_tdeg():
    # tdeg(sa, ca, sb, cb): total degree, then reverse lex with cb least.
    ctx = flint.fmpq_mpoly_ctx.get(("sa", "ca", "sb", "cb"), "lex")
    sa, ca, sb, cb = ctx.gens()
    o = MonomialOrder.grevlex(["sa", "ca", "sb", "cb"])
    assert leading_monomial(sa * cb + ca * sb + ca**2, o) == (0, 2, 0, 0)
    assert leading_monomial(sa * cb + ca * sb, o) == (0, 1, 1, 0)
    assert leading_monomial(sb**3 + sa * ca, o) == (0, 0, 3, 0)


def test_block_order_is_a_product_order():
    ctx = flint.fmpq_mpoly_ctx.get(("a", "b", "c", "d"), "lex")
    a, b, c, d = ctx.gens()
    o = MonomialOrder.block([["a", "b"], ["c", "d"]])
    # the first block decides, whatever the degree in the second
    assert leading_monomial(b + c**5 * d**5, o) == (0, 1, 0, 0)
    # then grevlex inside the first block: a*b^2 < a^2*b ... both degree 3
    assert leading_monomial(a * b**2 * c**4 + a**2 * b, o) == (2, 1, 0, 0)
    # grevlex, not deglex: a*c^2 (rev-lex bigger) vs b^2 is decided in block 1
    assert leading_monomial(b * c * d + b * c**2, o) == (0, 1, 2, 0)


def test_reduce_is_exact_normal_form():
    ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "degrevlex")
    x, y = ctx.gens()
    for order in ("grevlex", "lex", MonomialOrder.block([["x"], ["y"]]),
                  MonomialOrder.block([["y"], ["x"]])):
        G = groebner([2 * x**2 + 3 * y - 1, x * y - 5], order)
        f = 7 * x**3 * y / 3 + x**2 - y**4 + 1
        r = reduce(f, G, order)
        # f - r is in the ideal, r is irreducible, and the result is linear.
        assert reduce(f - r, G, order).is_zero()
        assert reduce(r, G, order) == r
        assert reduce(5 * f, G, order) == 5 * r
        lms = [leading_monomial(g, order) for g in G]
        assert not any(all(a <= b for a, b in zip(m, t)) for t in r.monoms() for m in lms)
    assert reduce(x, [ctx.constant(2)], "lex").is_zero()
    assert reduce(x, [], "lex") == x


def test_method_choice_and_flint_limits():
    """FLINT's naive Buchberger answers within its limits and gives way past them."""
    ctx, polys = CASES["katsura5"]
    order = MonomialOrder.grevlex(ctx.names())
    real = _Realisation.get(order, ctx.names())
    work = [real.to_work(p) for p in polys]
    assert groebner_pairs.naive_reduced_basis(real, work, limits=(2, 2, 2)) is None
    expected = groebner(polys, order, method="buchberger")
    assert groebner(polys, order) == expected
    with pytest.raises(IdealError, match="method"):
        groebner(polys, order, method="f4")


def test_deadline():
    """A deadline already passed must stop the first pass of the pair loop: independent of
    the machine's speed (katsura(6) in lex takes far longer than one pass anywhere)."""
    ctx, polys = katsura(6)
    with pytest.raises(TimeoutExceeded, match="Gröbner"):
        groebner(polys, MonomialOrder.lex(ctx.names()), deadline=time.monotonic() - 1)


def test_rational_coefficients_and_fmpz_input():
    ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "degrevlex")
    x, y = ctx.gens()
    G = groebner([x**2 / 3 - y / 7, x * y - flint.fmpq(2, 5)], "grevlex")
    assert is_groebner(G, "grevlex")
    zctx = flint.fmpz_mpoly_ctx.get(("x", "y"), "degrevlex")
    X, Y = zctx.gens()
    Gz = groebner([7 * X**2 - 3 * Y, 5 * X * Y - 2], "grevlex")
    assert [str(g) for g in Gz] == [str(g) for g in G]


# ---------------------------------------------------------------------------
# Properties
# ---------------------------------------------------------------------------

_PCTX = flint.fmpq_mpoly_ctx.get(("x", "y", "z"), "degrevlex")

_terms = st.dictionaries(
    st.tuples(*[st.integers(0, 2)] * 3),
    st.integers(-3, 3).filter(bool),
    min_size=1, max_size=3)
_polys = st.lists(_terms.map(_PCTX.from_dict), min_size=1, max_size=3)
_orders_st = st.sampled_from([
    MonomialOrder.grevlex(["x", "y", "z"]),
    MonomialOrder.grevlex(["z", "x", "y"]),
    MonomialOrder.deglex(["y", "z", "x"]),
    MonomialOrder.lex(["x", "y", "z"]),
    MonomialOrder.block([["x"], ["y", "z"]]),
    MonomialOrder.block([["z", "y"], ["x"]]),
])
_PROP = settings(max_examples=60, deadline=None,
                 suppress_health_check=[HealthCheck.too_slow])


@_PROP
@given(_polys, _orders_st)
def test_property_basis_is_reduced_groebner_basis_of_the_ideal(polys, order):
    G = groebner(polys, order)
    assert G, "nonzero generators give a nonzero ideal"
    # every generator reduces to zero
    assert all(reduce(p, G, order).is_zero() for p in polys)
    # the Buchberger criterion holds, and the basis is reduced and monic
    assert is_groebner(G, order)
    lms = [leading_monomial(g, order) for g in G]
    for i, g in enumerate(G):
        assert leading_term(g, order)[0] == 1
        for j, m in enumerate(lms):
            if i != j:
                assert not any(all(a <= b for a, b in zip(m, t)) for t in g.monoms())
    # basis elements lie in the ideal: they reduce to zero modulo a basis of
    # the generators for an unrelated order
    other = MonomialOrder.grevlex(["y", "z", "x"])
    H = groebner(polys, other)
    assert all(reduce(g, H, other).is_zero() for g in G)


@_PROP
@given(_polys, _orders_st)
def test_property_flint_and_own_buchberger_agree(polys, order):
    assert groebner(polys, order) == groebner(polys, order, method="buchberger")


@_PROP
@given(_polys, _orders_st, st.randoms(use_true_random=False))
def test_property_generators_do_not_matter(polys, order, rnd):
    G = groebner(polys, order)
    shuffled = list(polys)
    rnd.shuffle(shuffled)
    x, y, z = _PCTX.gens()
    combo = shuffled + [shuffled[0] * (x - 2 * z) + shuffled[-1] * 3]
    assert groebner(combo, order) == G
    assert groebner(G, order) == G


# ---------------------------------------------------------------------------
# The packed pair bookkeeping (trigfactor.groebner.buchberger) against the
# tuple-based engine it replaced: same primitives, same pair selection, and
# pair for pair the same computation.
# ---------------------------------------------------------------------------

import heapq  # noqa: E402

from trigfactor.groebner import buchberger as groebner_pairs  # noqa: E402
from trigfactor.groebner.orders import _Realisation  # noqa: E402
from trigfactor.groebner.reduction import _disjoint, _divides, _lcm  # noqa: E402
from trigfactor.groebner.buchberger import _Packing, _select, buchberger  # noqa: E402


def _t_reducers(basis, ctx):
    return flint.fmpz_mpoly_vec(sorted(basis, key=len), ctx)


def _reference_buchberger(real, work_polys, sugars):
    """The tuple-based Buchberger that groebner_pairs.buchberger replaced,
    verbatim but for the deadline (the reference for pair-for-pair equality)."""
    ctx = real.ctx
    key = real.work_key
    polys, lms, sug = [], [], []
    active = []
    pairs = []
    counter = 0
    vec = None

    def add(h, s):
        nonlocal counter, vec
        s = max(s, real.total_degree(h))
        t = real.xpart(h.monomial(0))
        idx = len(polys)
        polys.append(h)
        lms.append(t)
        sug.append(s)
        cand = [(g, _lcm(lms[g], t)) for g in active]
        kept = []
        for pos, (g1, l1) in enumerate(cand):
            if _disjoint(lms[g1], t):
                kept.append((g1, l1, True))
                continue
            if any(_divides(l2, l1) for _, l2 in cand[pos + 1:]):
                continue
            if any(_divides(l2, l1) for _, l2, _ in kept):
                continue
            kept.append((g1, l1, False))
        new_pairs = []
        for g1, l1, disjoint in kept:
            if disjoint:
                continue
            s1 = max(sug[g1] + sum(l1) - sum(lms[g1]), s + sum(l1) - sum(t))
            counter += 1
            new_pairs.append((s1, key(real.embed(l1)), counter, g1, idx, l1))
        survivors = []
        for pr in pairs:
            l12 = pr[5]
            if (_divides(t, l12) and _lcm(lms[pr[3]], t) != l12
                    and _lcm(lms[pr[4]], t) != l12):
                continue
            survivors.append(pr)
        survivors.extend(new_pairs)
        pairs[:] = survivors
        heapq.heapify(pairs)
        active[:] = [g for g in active if not _divides(t, lms[g])] + [idx]
        vec = None
        only_h = flint.fmpz_mpoly_vec([h], ctx)
        for g in active[:-1]:
            p = polys[g]
            if p.reduction_primitive_part(only_h) != p:
                rest = [polys[k] for k in active if k != g]
                polys[g] = p.reduction_primitive_part(_t_reducers(rest, ctx))

    for h, s in sorted(zip(work_polys, sugars), key=lambda hs: (hs[1], key(hs[0].monomial(0)))):
        if vec is None:
            vec = _t_reducers([polys[g] for g in active], ctx)
        h = h.reduction_primitive_part(vec) if len(vec) else h
        if h.is_zero():
            continue
        if h.is_constant():
            return None
        add(h, s)
    while pairs:
        s, _, _, i, j, l = heapq.heappop(pairs)
        sp = polys[i].spoly(polys[j])
        if not real.native:
            big = _lcm(real.embed(lms[i]), real.embed(lms[j]))
            corr = tuple(a - b for a, b in zip(real.embed(l), big))
            if any(corr):
                sp = sp * ctx.term(exp_vec=corr)
        if sp.is_zero():
            continue
        if vec is None:
            vec = _t_reducers([polys[g] for g in active], ctx)
        h = sp.reduction_primitive_part(vec)
        if h.is_zero():
            continue
        if h.is_constant():
            return None
        add(h, s)
    return [polys[g] for g in active]


_exponents = st.integers(1, 9).flatmap(
    lambda n: st.lists(st.lists(st.integers(0, 40), min_size=n, max_size=n).map(tuple),
                       min_size=2, max_size=12))


@settings(max_examples=200, deadline=None)
@given(_exponents, st.sampled_from([0, 50, 40000, 2**40]))
def test_packed_monomials_match_tuples(monos, largest):
    pk = _Packing(len(monos[0]), largest)
    packed = [pk.pack(a) for a in monos]
    for a, pa in zip(monos, packed):
        for b, pb in zip(monos, packed):
            assert (not (pb - pa) & pk.guard) == _divides(a, b)
            assert pk.lcm(pa, pb) == pk.pack(_lcm(a, b))
            assert (not pk.support(pa) & pk.support(pb)) == _disjoint(a, b)
            # a proper divisor is a smaller int: ascending order sees divisors first
            if _divides(a, b) and a != b:
                assert pa < pb
    # clamping a degree vector keeps "t divides it" for every t below the limit
    cap = 7
    clamped = _Packing(len(monos[0]), cap)
    for d in monos:
        dp = clamped.pack_clamped(d)
        for t in monos:
            t = tuple(min(x, clamped.limit - 1) for x in t)
            assert (not (dp - clamped.pack(t)) & clamped.guard) == _divides(t, d)


@settings(max_examples=300, deadline=None)
@given(_exponents)
def test_gebauer_moeller_selection_matches_sequential_rule(monos):
    # the last monomial is the new leading monomial t, the others the basis
    *lms, t = monos
    pk = _Packing(len(t), 40)
    cand = [(pos, _lcm(a, t)) for pos, a in enumerate(lms)]
    kept = []
    for pos, l1 in cand:
        if _disjoint(lms[pos], t):
            kept.append((pos, l1, True))
        elif not (any(_divides(l2, l1) for _, l2 in cand[pos + 1:])
                  or any(_divides(l2, l1) for _, l2, _ in kept)):
            kept.append((pos, l1, False))
    expected = [(pos, pk.pack(l1)) for pos, l1, disjoint in kept if not disjoint]
    last, coprime = {}, set()
    for pos, a in enumerate(lms):
        u = pk.lcm(pk.pack(a), pk.pack(t))
        last[u] = pos
        if _disjoint(a, t):
            coprime.add(u)
    assert _select(last, coprime, pk.guard) == expected


_HCTX = ("x", "y", "z", "w")
_hterm = st.tuples(st.integers(0, 3), st.integers(0, 3), st.integers(0, 3))
_REF_ORDERS = [
    MonomialOrder.grevlex(_HCTX),
    MonomialOrder.deglex(_HCTX[::-1]),
    MonomialOrder.lex(_HCTX),
    MonomialOrder.block([["x", "y"], ["z", "w"]]),
    MonomialOrder.block([["z"], ["x", "y", "w"]], inner=["lex", "deglex"]),
    MonomialOrder.block([["y", "w"], ["x"], ["z"]]),
]


@st.composite
def _homogeneous_system(draw):
    """Homogeneous integer polynomials in x, y, z, w (w fills the degree)."""
    out = []
    for _ in range(draw(st.integers(1, 4))):
        d = draw(st.integers(1, 4))
        exps = draw(st.lists(_hterm.filter(lambda e: sum(e) <= d), min_size=1, max_size=4,
                             unique=True))
        coeffs = draw(st.lists(st.integers(-5, 5).filter(bool), min_size=len(exps),
                               max_size=len(exps)))
        out.append({e + (d - sum(e),): c for e, c in zip(exps, coeffs)})
    return out


@pytest.mark.parametrize("min_bits", [16, 2])
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_homogeneous_system(), st.sampled_from(_REF_ORDERS))
def test_buchberger_is_pair_for_pair_the_tuple_engine(min_bits, system, order):
    # With 2-bit fields the packing overflows and repacks along the way.
    saved = groebner_pairs._MIN_BITS
    groebner_pairs._MIN_BITS = min_bits
    try:
        ctx = flint.fmpq_mpoly_ctx.get(_HCTX, "lex")
        real = _Realisation.get(order, _HCTX)
        work = [real.to_work(ctx.from_dict(d)) for d in system]
        work = [w for w in work if not w.is_zero()]
        sugars = [real.total_degree(w) for w in work]
        expected = _reference_buchberger(real, work, sugars)
        got = buchberger(real, work, sugars, None, homogeneous=True)
        assert (None if got is None else [str(g) for g in got]) == \
            (None if expected is None else [str(g) for g in expected])
    finally:
        groebner_pairs._MIN_BITS = saved


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 10**6), ordering=st.sampled_from(["degrevlex", "deglex", "lex"]))
def test_naive_basis_reduction_equals_flint_autoreduction(seed, ordering):
    """``groebner_pairs.naive_reduced_basis`` (FLINT's naive basis and its ``autoreduction``)
    gives FLINT's ``autoreduction(groebner=True)`` of the same naive basis (the variant that
    first drops the elements whose leading monomial another one divides), element for
    element up to sign."""
    import random
    from trigfactor.groebner.orders import _Realisation
    from trigfactor.groebner.buchberger import naive_reduced_basis
    rng = random.Random(seed)
    names = ("x", "y", "z")
    make = {"lex": MonomialOrder.lex, "deglex": MonomialOrder.deglex,
            "degrevlex": MonomialOrder.grevlex}[ordering]
    real = _Realisation.get(make(list(names)), names)
    ctx = real.ctx
    assert ctx.ordering() == getattr(flint.Ordering, ordering)
    gens = ctx.gens()

    def poly():
        out = ctx.from_dict({})
        for _ in range(rng.randint(1, 4)):
            m = ctx.constant(rng.randint(-5, 5))
            for g in gens:
                m = m * g ** rng.randint(0, 2)
            out += m
        return out
    polys = [p for p in (poly() for _ in range(rng.randint(1, 4))) if not p.is_zero()]
    if not polys:
        return
    limits = (30, 30, 200)
    basis, done = flint.fmpz_mpoly_vec(polys, ctx).buchberger_naive(limits=limits)
    ours = naive_reduced_basis(real, polys, limits)
    assert (ours is None) == (not done)
    if not done:
        return

    def norm(ps):
        out = []
        for p in ps:
            p = p.primitive()[1]
            out.append(str(-p if p.leading_coefficient() < 0 else p))
        return sorted(out)
    if any(p.is_constant() for p in ours):
        assert any(p.is_constant() for p in basis.autoreduction(groebner=True))
        return
    assert norm(ours) == norm(basis.autoreduction(groebner=True))


@settings(max_examples=60, deadline=None)
@given(names=st.sampled_from([("x", "y", "x1"), ("x", "xx", "_h"), ("x+y", "z", "w"),
                              ("a.b", "c", "d")]),
       terms=st.lists(st.tuples(st.tuples(*[st.integers(0, 3)] * 3),
                                st.integers(-50, 50), st.integers(1, 12)),
                      min_size=1, max_size=6))
def test_integer_multiple_matches_term_arithmetic(names, terms):
    """``integer_multiple`` (FLINT's printer and parser for identifier names, the terms
    otherwise, a name like ``x+y`` included) is the primitive positive multiple obtained
    from the terms by hand: clear the denominators with their lcm, divide by the gcd of
    the numerators."""
    import math
    from fractions import Fraction
    from trigfactor.groebner.reduction import integer_multiple
    qctx = flint.fmpq_mpoly_ctx.get(names, "degrevlex")
    zctx = flint.fmpz_mpoly_ctx.get(names, "degrevlex")
    rational = {}
    for e, a, b in terms:
        rational[e] = rational.get(e, Fraction(0)) + Fraction(a, b)
    rational = {e: c for e, c in rational.items() if c}
    if not rational:
        return
    p = qctx.from_dict({e: flint.fmpq(c.numerator, c.denominator) for e, c in rational.items()})
    den = math.lcm(*(c.denominator for c in rational.values()))
    ints = {e: int(c * den) for e, c in rational.items()}
    g = math.gcd(*ints.values())
    expected = {e: c // g for e, c in ints.items()}
    got = integer_multiple(p, zctx)
    assert got.context() is zctx
    assert {tuple(int(x) for x in e): int(c) for e, c in zip(got.monoms(), got.coeffs())} == expected
