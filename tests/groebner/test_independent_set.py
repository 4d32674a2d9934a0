"""independent_set against a brute-force reference: the first largest independent set,
the candidates taken latest first (the order the docstring promises)."""

from itertools import combinations

from hypothesis import given, settings
from hypothesis import strategies as st

from trigfactor.groebner.dimension import independent_set


def _reference(leads, nvars, among=None):
    if any(not any(m) for m in leads):
        return None
    cand = list(range(nvars))[::-1] if among is None else list(among)[::-1]
    supports = [{i for i, e in enumerate(m) if e} for m in leads]
    for size in range(len(cand), -1, -1):
        # combinations() of the candidates in search order come in the search's order
        for chosen in combinations(cand, size):
            if all(not s <= set(chosen) for s in supports):
                return tuple(sorted(chosen))
    return ()


exponents = st.integers(min_value=2, max_value=9).flatmap(
    lambda n: st.tuples(st.just(n), st.lists(
        st.tuples(*[st.integers(min_value=0, max_value=2)] * n), min_size=1, max_size=6)))


@settings(max_examples=300)
@given(exponents)
def test_independent_set_is_the_first_largest_set(case):
    n, leads = case
    assert independent_set(leads, n) == _reference(leads, n)


@settings(max_examples=100)
@given(exponents, st.data())
def test_independent_set_among_a_subset(case, data):
    n, leads = case
    among = sorted(data.draw(st.sets(st.integers(min_value=0, max_value=n - 1), min_size=1)))
    assert independent_set(leads, n, among) == _reference(leads, n, among)


def test_free_variables_cost_nothing_and_join_the_set():
    # 13 variables, leading monomials in the first three only: the set is the ten others
    # plus one of the three (by hand: x0*x1, x1*x2, x0*x2 leave one of them free)
    leads = [(1, 1) + (0,) * 11, (0, 1, 1) + (0,) * 10, (1, 0, 1) + (0,) * 10]
    found = independent_set(leads, 13)
    assert len(found) == 11 and set(range(3, 13)) <= set(found)
