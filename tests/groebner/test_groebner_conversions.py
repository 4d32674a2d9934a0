"""Tests of the engine's cheap paths between FLINT contexts and orders
(:mod:`trigfactor.groebner.flintctx`, integer forms, ``to_context``, leading monomials,
independent sets), each against a reference built term by term from its definition."""

import itertools

import flint
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from trigfactor.errors import IdealError
from trigfactor.groebner.bases import _by_leading
from trigfactor.groebner.contexts import to_context, working_context
from trigfactor.groebner.dimension import independent_set
from trigfactor.groebner.flintctx import integer_context, names_of, rational_twin
from trigfactor.groebner.orders import MonomialOrder, _Realisation
from trigfactor.groebner.reduction import integer_multiple, leading_monomial

NAMES = ("a", "b", "c", "d")
_terms = st.dictionaries(st.tuples(*[st.integers(0, 3)] * 4),
                         st.fractions(min_value=-50, max_value=50, max_denominator=12)
                         .filter(lambda f: f != 0), max_size=14)


def _rational(ctx, terms):
    return ctx.from_dict({e: flint.fmpq(c.numerator, c.denominator) for e, c in terms.items()})


def _by_name(p, ctx):
    """Reference: ``p`` rebuilt in ``ctx`` term by term, exponents moved by name."""
    src = names_of(p.context())
    pos = [src.index(n) if n in src else -1 for n in names_of(ctx)]
    out = {}
    for e, c in zip(p.monoms(), p.coeffs()):
        assert all(e[i] == 0 for i, n in enumerate(src) if n not in names_of(ctx))
        out[tuple(e[i] if i >= 0 else 0 for i in pos)] = c
    return ctx.from_dict(out)


@settings(max_examples=50, deadline=None)
@given(_terms, st.sampled_from(["lex", "deglex", "degrevlex"]))
def test_integer_forms_and_rational_twins_are_exact(terms, ordering):
    q = flint.fmpq_mpoly_ctx.get(NAMES, ordering)
    p = _rational(q, terms)
    for zctx in (integer_context(NAMES, ordering), integer_context(NAMES[::-1], "lex")):
        w = integer_multiple(p, zctx)
        back = rational_twin(w, flint.fmpq_mpoly_ctx.get(names_of(zctx), zctx.ordering()))
        if p.is_zero():
            assert w.is_zero()
            continue
        # a positive rational multiple, primitive
        ratio = flint.fmpq(w.leading_coefficient()) / _by_name(p, back.context()).leading_coefficient()
        assert ratio > 0 and back == _by_name(p, back.context()) * ratio
        assert w.content() == 1
        # the twin copy equals the term-by-term conversion
        assert back == back.context().from_dict(dict(zip(w.monoms(), w.coeffs())))


def test_rational_twin_refuses_other_contexts():
    w = integer_context(("x", "y")).gen(0)
    with pytest.raises(IdealError, match="not the rational twin"):
        rational_twin(w, flint.fmpq_mpoly_ctx.get(("y", "x"), "degrevlex"))
    with pytest.raises(IdealError, match="not the rational twin"):
        rational_twin(w, flint.fmpq_mpoly_ctx.get(("x", "y"), "lex"))


@settings(max_examples=50, deadline=None)
@given(_terms, st.permutations(NAMES + ("e",)))
def test_to_context_moves_terms_by_name(terms, names):
    p = _rational(working_context(NAMES), terms)
    ctx = working_context(names)
    q = to_context(p, ctx)
    assert q.context() is ctx and q == _by_name(p, ctx)
    assert to_context(p, ctx) == q                       # remembered, same answer
    assert to_context(q, working_context(NAMES)) == p    # and back


def _block_key(order, names):
    """Reference key from the definition of a product of lex/deglex/grevlex blocks."""
    def key(e):
        out = []
        for kind, bnames in order.blocks:
            v = [e[names.index(n)] for n in bnames]
            if kind == "lex":
                out.append(tuple(v))
            elif kind == "deglex":
                out.append((sum(v), tuple(v)))
            else:   # larger degree, then the smaller last differing exponent
                out.append((sum(v), tuple(-x for x in reversed(v))))
        return tuple(out)
    return key


_orders = st.builds(
    lambda perm, cuts, kinds: MonomialOrder.block(
        [list(perm[i:j]) for i, j in zip((0,) + cuts, cuts + (4,)) if i < j],
        inner=[kinds[k] for k, (i, j) in enumerate(zip((0,) + cuts, cuts + (4,))) if i < j]),
    st.permutations(NAMES), st.lists(st.integers(1, 3), unique=True, max_size=3)
    .map(lambda c: tuple(sorted(c))), st.lists(st.sampled_from(["lex", "deglex", "grevlex"]),
                                               min_size=4, max_size=4))


@settings(max_examples=60, deadline=None)
@given(_terms.filter(bool), _orders, st.sampled_from(["lex", "deglex", "degrevlex"]))
def test_leading_monomial_is_the_largest_term(terms, order, ordering):
    p = _rational(flint.fmpq_mpoly_ctx.get(NAMES, ordering), terms)
    assert tuple(leading_monomial(p, order)) == max(map(tuple, p.monoms()),
                                                   key=_block_key(order, NAMES))


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(*[st.integers(0, 3)] * 4), unique=True, min_size=1, max_size=12))
def test_bases_sort_by_leading_monomial_ascending(lms):
    real = _Realisation.get(MonomialOrder.grevlex(NAMES), NAMES)
    ws = [real.ctx.from_dict({e: 1}) for e in lms]
    got = [tuple(w.monomial(0)) for w in _by_leading(real, ws)]
    assert got == sorted(lms, key=_block_key(MonomialOrder.grevlex(NAMES), NAMES))


@settings(max_examples=200, deadline=None)
@given(st.integers(1, 6).flatmap(lambda n: st.tuples(
    st.just(n), st.lists(st.tuples(*[st.integers(0, 2)] * n), max_size=7))))
def test_independent_set_is_a_largest_one(case):
    n, lms = case
    got = independent_set(lms, n)
    supports = [frozenset(i for i, e in enumerate(m) if e) for m in lms]
    if any(not s for s in supports):
        assert got is None
        return

    def free(S):
        return not any(s <= set(S) for s in supports)
    assert free(got) and list(got) == sorted(got)
    best = max((len(S) for k in range(n + 1) for S in itertools.combinations(range(n), k)
                if free(S)), default=0)
    assert len(got) == best


def test_independent_set_prefers_late_variables():
    # hand-derived: x0*x1 and x1*x2 lead; {x0, x2} is the only independent pair
    assert independent_set([(1, 1, 0), (0, 1, 1)], 3) == (0, 2)
    # nothing leads with x3: the last variables are taken first
    assert independent_set([(1, 1, 1, 0)], 4) == (1, 2, 3)
