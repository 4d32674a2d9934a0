"""``str`` of ring elements: the direct printer against sympy's printing of ``to_sympy()``.

:func:`trigfactor.core.printing.trig_str` must give exactly sympy's text (the tests, the
documentation and the JSON reports compare text), on any element: random ones from the
shared strategies, with angle names whose alphabetical order differs from the ring's (the
sign sympy chooses for ``sin(b - a)`` depends on it), several variables and finer angle
units, and the special cases sympy's term ordering has.
"""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import fourier_polys, rings, trig_exprs
from trigfactor import TrigRing
from trigfactor.core.printing import _terms, sympy_str, trig_str


@settings(max_examples=300)
@given(st.data())
def test_trig_str_is_sympys_text(data):
    ring = data.draw(rings(denominators=data.draw(st.booleans())))
    if data.draw(st.booleans()):
        p = ring.parse(data.draw(trig_exprs(ring)))
    else:
        p = data.draw(fourier_polys(ring, max_vdeg=2, max_freq=3))
    assert str(p) == trig_str(p) == sympy_str(p)


# angles out of alphabetical order, variables too, mixed-case names and finer units
_ODD_RINGS = [TrigRing(["psi", "phi"], ["L"]), TrigRing(["b", "a", "c"], ["y", "L"]),
              TrigRing(["zz", "a1", "B"], ["Q1", "c"], denominators=(1, 3, 2)),
              TrigRing(["phi_a", "phi_b", "psi_a", "psi_b"], ["L"])]


@settings(max_examples=300)
@given(st.data())
def test_trig_str_with_unsorted_names(data):
    ring = data.draw(st.sampled_from(_ODD_RINGS))
    p = data.draw(fourier_polys(ring, max_terms=6, max_freq=3, max_vdeg=2, coef_max=40))
    if data.draw(st.booleans()):
        p = p * data.draw(fourier_polys(ring, max_terms=2, max_freq=1, max_vdeg=1)) \
            - data.draw(st.integers(-3, 3))
    assert trig_str(p) == sympy_str(p)


@pytest.mark.parametrize("text", [
    "0", "5", "-5/3", "L", "-L", "L**2 - 1", "1 - L*L", "2 - L", "-L**2/2 + 1",
    "1 - cos(x)", "-1 + cos(x)", "1/2 - cos(x)/2", "3 - sin(x)", "1 - 2*L*cos(x)",
    "-cos(x) + L", "sin(y - x)", "-sin(x - y)", "cos(y - x) + sin(y - x)",
    "sin(2*y - x - z)", "sin(x - y - z) + 1", "L*cos(x)*cos(y)", "sin(x)**3",
    "cos(x)**2*L - L", "7*L**2*w*sin(x + y - z)/3 - 1", "w - L", "1 - w*cos(x)",
])
def test_trig_str_special_cases(text):
    p = TrigRing(["y", "x", "z"], ["L", "w"])(text)
    assert trig_str(p) == sympy_str(p)


def test_trig_str_falls_back_on_sum_coefficients():
    R = TrigRing(["x"], ["L"])
    p = R("(L + 1)*cos(x) + L")
    assert _terms(p) is None                  # sympy prints the sum as one factor
    assert trig_str(p) == sympy_str(p) == "L + (L + 1)*cos(x)"
