"""Tests of the reference-system wrappers (trigfactor.backends) and of the committed reference data.

Tests that need Singular or Macaulay2 skip, with the reason, when the program is absent
-- except Singular under CI (``CI`` set), where a missing Singular is a failure, since
``.ci/run`` installs it.
"""

import json
import os
import subprocess
import time
from fractions import Fraction
from pathlib import Path

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

import trigfactor.backends as backends
from trigfactor.backends import singular_scripts
from trigfactor.backends import (BackendError, BackendUnavailableError, TimedResult,
                                 format_poly, macaulay2, multiply_terms, parse_poly,
                                 singular, to_sympy)
from trigfactor.errors import (IdealError, TimeoutExceeded, TrigFactorError, TrigParseError,
                               VerificationError)

DATA = Path(__file__).resolve().parents[1] / "data"
IN_CI = bool(os.environ.get("CI"))


def _need(system, name, install):
    if system.available():
        return
    if system is singular and IN_CI:
        pytest.fail(f"{name} is missing under CI; .ci/run should have installed it ({install})")
    pytest.skip(f"{name} is not installed ({install})")


@pytest.fixture
def need_singular():
    _need(singular, "Singular", "apt-get install -y singular")


@pytest.fixture
def need_m2():
    _need(macaulay2, "Macaulay2", "apt-get install -y macaulay2")


F_APPENDIX_B = ("72900*ca**4 - 5940*ca**3*cb - 215280*ca**2*cb**2 - 5940*ca*cb**3 + 72900*cb**4"
                " + 63661*ca**2 + 12122*ca*cb + 63661*cb**2 - 57600")
J = [F_APPENDIX_B, "ca**2 + sa**2 - 1", "cb**2 + sb**2 - 1"]
V = ["ca", "sa", "cb", "sb"]


# ----------------------------------------------------------------------------- text format

NAMES = ["x", "y", "ca", "S"]
exponents = st.tuples(*[st.integers(0, 4)] * len(NAMES))
coefficients = st.fractions(max_denominator=10**6).filter(bool) | \
    st.integers(-10**30, 10**30).filter(bool).map(Fraction)
term_dicts = st.dictionaries(exponents, coefficients, max_size=12)


@given(term_dicts)
def test_format_parse_round_trip(terms):
    text = format_poly(terms, NAMES)
    assert parse_poly(text, NAMES) == terms


@given(term_dicts)
@settings(max_examples=50, deadline=None)
def test_format_is_sympy_parsable(terms):
    text = format_poly(terms, NAMES)
    symbols = {n: sympy.Symbol(n) for n in NAMES}
    expected = sympy.parse_expr(text, local_dict=symbols)
    assert sympy.expand(expected - to_sympy(text, NAMES)) == 0


@given(term_dicts)
def test_singular_text_round_trip(terms):
    text = singular_scripts._singular_text(terms, len(NAMES))
    assert "**" not in text
    assert singular_scripts._parse_singular(text, len(NAMES)) == terms


@given(term_dicts, term_dicts)
@settings(max_examples=50, deadline=None)
def test_multiply_terms_matches_sympy(a, b):
    product = format_poly(multiply_terms(a, b), NAMES)
    expected = to_sympy(format_poly(a, NAMES), NAMES) * to_sympy(format_poly(b, NAMES), NAMES)
    assert sympy.expand(to_sympy(product, NAMES) - expected) == 0


@pytest.mark.parametrize("text, expected", [
    ("0", {}),
    ("x - x", {}),
    ("-x**2", {(2, 0): Fraction(-1)}),
    ("2**3*x", {(1, 0): Fraction(8)}),
    ("x**2**2", {(4, 0): Fraction(1)}),
    ("(x + y)**2 - 2*x*y", {(2, 0): Fraction(1), (0, 2): Fraction(1)}),
    ("x/2/3", {(1, 0): Fraction(1, 6)}),
    ("3/(1 + 1)*y", {(0, 1): Fraction(3, 2)}),
    ("  x*  y ", {(1, 1): Fraction(1)}),
    ("--x", {(1, 0): Fraction(1)}),
])
def test_parse_poly_values(text, expected):
    assert parse_poly(text, ["x", "y"]) == expected


@pytest.mark.parametrize("text, message", [
    ("x^2", "'**'"),
    ("1.5*x", "exact"),
    ("x + 1e3", "exact"),
    ("z", "not one of the variables"),
    ("cos(x)", "not one of the variables"),
    ("x/y", "nonzero rational"),
    ("x/0", "division by zero"),
    ("x**-1", "nonnegative"),
    ("x**(1/2)", "nonnegative"),
    ("x**y", "integers"),
    ("(x + 1", "missing ')'"),
    ("x +", "unexpected end"),
    ("", "unexpected end"),
    ("2x", "unexpected"),
    ("x y", "unexpected"),
])
def test_parse_poly_errors(text, message):
    with pytest.raises(TrigParseError, match=message.replace("(", r"\(").replace(")", r"\)")
                       .replace("*", r"\*")) as info:
        parse_poly(text, ["x", "y"])
    assert info.value.piece == text
    assert isinstance(info.value, ValueError)


def test_parse_poly_other_inputs():
    x, y = sympy.symbols("x y")
    assert parse_poly((x + y)**2, ["x", "y"]) == parse_poly("x**2 + 2*x*y + y**2", ["x", "y"])
    assert parse_poly(3, ["x"]) == {(0,): Fraction(3)}
    assert parse_poly(Fraction(0), ["x"]) == {}
    for bad in (True, 1.5, None):
        with pytest.raises(TrigParseError):
            parse_poly(bad, ["x"])


@pytest.mark.parametrize("variables", [[], "xy", ["x", "x"], ["1x"], ["lambda"], ["x-y"], [3]])
def test_bad_variables(variables):
    with pytest.raises(TrigParseError):
        backends.check_variables(variables)


def test_names_that_are_sympy_constants_stay_symbols():
    expr = to_sympy("E*I - S*N", ["E", "I", "S", "N"])
    assert expr.free_symbols == set(sympy.symbols("E I S N"))


def test_singular_parse_rejects_garbage():
    for text in ["x(3)", "x(1)^", "2*y", "x(1)2", "x(1)+x(1)"]:
        with pytest.raises(BackendError):
            singular_scripts._parse_singular(text, 2)


def test_macaulay2_list_form_parse():
    assert macaulay2._parse_list_form("2/3:2,0;-7:0,0", 2) == {(2, 0): Fraction(2, 3),
                                                                (0, 0): Fraction(-7)}
    assert macaulay2._parse_list_form("", 2) == {}
    for bad in ["2/3:2", "x:1,1", "1;2", "1:0,0;2:0,0"]:
        with pytest.raises(BackendError):
            macaulay2._parse_list_form(bad, 2)


# ----------------------------------------------------------------------------- arguments

@pytest.mark.parametrize("order, ring", [
    ("dp", "dp"), ("lex", "lp"), ("Dp", "Dp"),
    ("(dp(2),lp(2))", "(dp(2),lp(2))"), ("dp(1), lp(3)", "(dp(1),lp(3))"),
    ([("grevlex", 3), ("lp", 1)], "(dp(3),lp(1))"),
])
def test_order_specs(order, ring):
    assert singular_scripts._ring_order(order, 4) == ring


@pytest.mark.parametrize("order", ["xx", "dp(2),lp(3)", "(dp(2)lp(2))", "ds",
                                   [("dp", 0), ("lp", 4)], [("dp",)], 3])
def test_bad_order_specs(order):
    with pytest.raises(IdealError, match="order"):
        singular_scripts._ring_order(order, 4)
    with pytest.raises(IdealError, match="order"):
        macaulay2._ring_order(order, 4)


def test_argument_errors_before_running_anything():
    with pytest.raises(IdealError, match="'method'"):
        singular.script("minimal_primes", J, V, method="foo")
    with pytest.raises(IdealError, match="'algorithm'"):
        singular.script("groebner", J, V, algorithm="buchberger")
    with pytest.raises(IdealError, match="'operation'"):
        singular.timed("solve", J, V)
    with pytest.raises(IdealError, match="'repeat'"):
        singular.timed("dimension", J, V, repeat=0)
    with pytest.raises(TrigParseError, match="wrap it in a list"):
        singular.script("groebner", "x*y", ["x", "y"])
    with pytest.raises(TrigParseError):
        singular.script("factorize", ["x"], ["x"])
    with pytest.raises(TrigFactorError, match="'name'"):
        backends.get("maple")


def test_scripts_rename_variables():
    text = singular.script("groebner", ["E*lambda_ + 1/2"], ["E", "lambda_"], order="lp")
    assert "ring tf_r = 0, (x(1..2)), lp;" in text
    assert "ideal tf_I = x(1)*x(2)+1/2;" in text
    assert "short = 0;" in text and "--ticks-per-sec" in text and "option(redSB);" in text
    m2 = macaulay2.script("groebner", ["E*lambda_ + 1/2"], ["E", "lambda_"], order="lp")
    assert "QQ[x_1..x_2, MonomialOrder => {Lex => 2}]" in m2 and "x_1*x_2+1/2" in m2


def test_missing_program(monkeypatch):
    monkeypatch.setenv("PATH", "/nonexistent")
    for system in (singular, macaulay2):
        assert system.available() is False
        with pytest.raises(BackendUnavailableError, match="not installed"):
            system.run("1")
        with pytest.raises(BackendUnavailableError):
            system.minimal_primes(["x"], ["x"])
    assert backends.available_systems() == []


def test_timeout_kills_the_whole_process_group(monkeypatch):
    started = []
    real_popen = subprocess.Popen

    def recording_popen(*args, **kwargs):
        proc = real_popen(*args, **kwargs)
        started.append(proc)
        return proc

    monkeypatch.setattr(backends.process.subprocess, "Popen", recording_popen)
    t0 = time.monotonic()
    with pytest.raises(TimeoutExceeded, match="within 0.5 s"):
        backends.process.run_program(["sh", "-c", "sleep 30 & sleep 30"], "", 0.5, "sh")
    assert time.monotonic() - t0 < 10
    (proc,) = started
    assert proc.returncode is not None
    # the group (sh and its background sleep) is gone: nothing left in it but unreaped zombies
    deadline = time.monotonic() + 5
    while _live_members(proc.pid) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert _live_members(proc.pid) == []


def _live_members(pgid):
    """Processes of group ``pgid`` that are not zombies, from /proc."""
    live = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        state, group = fields[0], int(fields[2])
        if group == pgid and state != "Z":
            live.append(int(stat.parent.name))
    return live


# ----------------------------------------------------------------------------- Singular

def test_singular_minimal_primes_of_xy(need_singular):
    assert singular.minimal_primes(["x*y"], ["x", "y"]) == [["x"], ["y"]]
    for method in ("Char", "SY"):
        assert singular.minimal_primes(["x*y"], ["x", "y"], method=method) == [["x"], ["y"]]


def test_singular_unit_and_zero_ideals(need_singular):
    assert singular.minimal_primes(["1"], ["x"]) == []
    assert singular.minimal_primes(["x", "x - 1"], ["x"]) == []
    assert singular.minimal_primes(["0"], ["x"]) == [[]]
    assert singular.minimal_primes([], ["x"]) == [[]]
    assert singular.primary_decomposition(["1"], ["x"]) == []
    assert singular.groebner(["2"], ["x"]) == ["1"]
    assert singular.groebner([], ["x"]) == []
    assert singular.dimension(["1"], ["x"]) == -1
    assert singular.dimension([], ["x", "y"]) == 2


def test_singular_appendix_b(need_singular):
    primes = singular.minimal_primes(J, V)
    assert len(primes) == 2
    assert singular.dimension(J, V) == 1
    assert singular.factorize(F_APPENDIX_B, V) == ("1", [(F_APPENDIX_B, 1)])
    # each prime contains J: the generators reduce to 0 modulo the prime's basis
    for prime in primes:
        assert singular.groebner(prime + J, V) == prime


def test_singular_primary_decomposition_embedded(need_singular):
    pd = singular.primary_decomposition(["x**2", "x*y"], ["x", "y"])
    assert pd == [(["x"], ["x"]), (["y", "x**2"], ["y", "x"])]
    assert singular.primary_decomposition(["x**2", "x*y"], ["x", "y"], method="SY") == pd
    for method in ("GTZ", "Char", "SY"):      # the embedded prime <x, y> is not minimal
        assert singular.minimal_primes(["x**2", "x*y"], ["x", "y"], method=method) == [["x"]]
    raw = singular.primary_decomposition(["x**2", "x*y"], ["x", "y"], canonical=False)
    assert {frozenset(p) for _, p in raw} == {frozenset(p) for _, p in pd}


def test_singular_groebner_orders(need_singular):
    lex = singular.groebner(["x**2 + y**2 - 1", "x - y"], ["x", "y"], order="lp")
    assert lex == ["y**2 - 1/2", "x - y"]
    assert singular.groebner(["x**2 + y**2 - 1", "x - y"], ["x", "y"], order="lex") == lex
    for algorithm in ("slimgb", "groebner"):
        assert singular.groebner(J, V, algorithm=algorithm) == singular.groebner(J, V)
    block = singular.groebner(J, V, order=[("dp", 2), ("lp", 2)])
    assert set(block) >= {"ca**2 + sa**2 - 1", "cb**2 + sb**2 - 1"}
    raw = singular.groebner(["2*x - 1"], ["x"], reduced=False)
    assert raw == ["2*x - 1"]


def test_singular_factorize(need_singular):
    const, factors = singular.factorize("x**2/2 - x + 1/2", ["x"])
    assert (const, factors) == ("1/2", [("x - 1", 2)])
    assert singular.factorize("0", ["x"]) == ("0", [])
    assert singular.factorize("-3/4", ["x"]) == ("-3/4", [])
    big = "(123456789012345678901234567890*x - 1)**3*(y**2 + 1/3)"
    const, factors = singular.factorize(big, ["x", "y"])
    assert const == "1/3"
    assert sorted(factors) == [("123456789012345678901234567890*x - 1", 3), ("3*y**2 + 1", 1)]


def test_singular_factorize_verification(need_singular, monkeypatch):
    # a back-end answer that does not multiply back is never returned
    real = singular_scripts._parse_singular

    def corrupt(text, n):
        terms = real(text, n)
        return {m: c + 1 for m, c in terms.items()} if len(terms) > 1 else terms

    monkeypatch.setattr(singular_scripts, "_parse_singular", corrupt)
    with pytest.raises(VerificationError):
        singular.factorize("x**2 - 1", ["x"])


def test_singular_round_trip_through_the_program(need_singular):
    poly = "-2/3*ca**2*sb + 17636684144620811271604938270*x - 7/2"
    names = ["ca", "sb", "x"]
    terms = parse_poly(poly, names)
    out = singular.run("ring r = 0, (x(1..3)), dp; short = 0;\n"
                       f"poly f = {singular_scripts._singular_text(terms, 3)};\n"
                       'print("@@P " + string(f));')
    (line,) = [ln for ln in out.splitlines() if ln.startswith("@@P ")]
    assert singular_scripts._parse_singular(line[4:], 3) == terms


def test_singular_errors(need_singular):
    with pytest.raises(BackendError, match="expected poly-expression"):
        singular.run("ring r = 0, x, dp; poly f = x+;")
    with pytest.raises(BackendError, match="boom"):
        singular.run('ERROR("boom");')
    with pytest.raises(BackendError, match="stopped before the end"):
        singular._execute(type("Job", (), {"text": "quit;", "n": 1,
                                            "read": staticmethod(lambda r: r)})(), 10)


def test_singular_timeout(need_singular):
    t0 = time.monotonic()
    with pytest.raises(TimeoutExceeded, match="Singular did not finish within 1 s"):
        singular.run("while (1) { }", timeout=1)
    assert time.monotonic() - t0 < 10
    with pytest.raises(TimeoutExceeded):
        singular.minimal_primes(J, V, timeout=0.001)


def test_singular_timed(need_singular):
    result = singular.timed("minimal_primes", J, V)
    assert isinstance(result, TimedResult)
    assert result.value == singular.minimal_primes(J, V)
    assert 0 <= result.cpu < 30 and 0 <= result.wall < 30
    fast = singular.timed(singular.dimension, ["x*y"], ["x", "y"], repeat=20)
    assert fast.value == 1 and fast.cpu < 0.1
    assert singular.version().startswith("4.")


# ----------------------------------------------------------------------------- Macaulay2

def test_m2_minimal_primes_agree_with_singular(need_m2, need_singular):
    assert macaulay2.minimal_primes(["x*y"], ["x", "y"]) == [["x"], ["y"]]
    assert macaulay2.minimal_primes(J, V) == singular.minimal_primes(J, V)


def test_m2_groebner_factorize_dimension(need_m2):
    lex = macaulay2.groebner(["x**2 + y**2 - 1", "x - y"], ["x", "y"], order="lp")
    assert lex == ["y**2 - 1/2", "x - y"]
    const, factors = macaulay2.factorize("-6*x**3*y + 6*x*y", ["x", "y"])
    assert Fraction(const) in (6, -6) and len(factors) == 4
    assert macaulay2.factorize("-3/4", ["x"]) == ("-3/4", [])
    assert macaulay2.dimension(["1"], ["x"]) == -1
    assert macaulay2.minimal_primes(["1"], ["x"]) == []
    assert macaulay2.groebner(["1"], ["x"]) == ["1"]


def test_m2_timed_and_errors(need_m2):
    result = macaulay2.timed("minimal_primes", J, V, repeat=2)
    assert len(result.value) == 2 and 0 < result.cpu < 30
    with pytest.raises(BackendError, match="boom"):
        macaulay2.run('error "boom"')
    with pytest.raises(TimeoutExceeded):
        macaulay2.run("while true do 1", timeout=1)


# ----------------------------------------------------------------------------- reference data

def _load(name):
    return json.loads((DATA / name).read_text(encoding="utf-8"))


def test_reference_ideals_are_well_formed():
    data = _load("reference_ideals.json")
    assert data["singular_version"] and data["seed"]
    names = [c["name"] for c in data["cases"]]
    assert len(names) == len(set(names))
    tags = set().union(*(c["tags"] for c in data["cases"]))
    assert {"paper", "embedded", "non-reduced", "mixed", "product", "random"} <= tags
    assert {len(c["angles"]) for c in data["cases"]} == {1, 2, 3, 4}
    for c in data["cases"]:
        names = c["variables"]
        for a, (cv, sv) in c["angles"].items():
            assert f"{cv}**2 + {sv}**2 - 1" in c["polys"]
        everything = c["polys"] + c["std_dp"] + [g for p in c["min_ass_gtz"] for g in p]
        everything += [g for pd in c["primdec_gtz"] for g in pd["primary"] + pd["prime"]]
        for p in everything:
            assert format_poly(parse_poly(p, names), names) == p     # canonical text
        primes = [pd["prime"] for pd in c["primdec_gtz"]]
        assert all(p in primes for p in c["min_ass_gtz"])
        for entry in c["factorize"]:
            product = {(0,) * len(names): Fraction(entry["constant"])}
            for f, k in entry["factors"]:
                for _ in range(k):
                    product = multiply_terms(product, parse_poly(f, names))
            assert product == parse_poly(entry["poly"], names)
    j = next(c for c in data["cases"] if c["name"] == "appendix_b_J")
    assert parse_poly(j["polys"][-1], V) == parse_poly(F_APPENDIX_B, V)
    assert len(j["min_ass_gtz"]) == 2


def test_reference_factors_are_well_formed():
    data = _load("reference_factor.json")
    assert len(data["cases"]) >= 10
    for c in data["cases"]:
        names = c["variables"]
        terms = parse_poly(c["poly"], names)
        assert len(terms) == c["terms"]
        product = {(0,) * len(names): Fraction(c["constant"])}
        for f, k in c["factors"]:
            for _ in range(k):
                product = multiply_terms(product, parse_poly(f, names))
        assert product == terms


@pytest.mark.parametrize("name", ["appendix_b_J", "embedded_points", "parallelogram_fourbar"])
def test_reference_ideals_reproduce(need_singular, name):
    c = next(c for c in _load("reference_ideals.json")["cases"] if c["name"] == name)
    polys, names = c["polys"], c["variables"]
    assert singular.minimal_primes(polys, names) == c["min_ass_gtz"]
    pd = singular.primary_decomposition(polys, names)
    assert [{"primary": q, "prime": p} for q, p in pd] == c["primdec_gtz"]
    assert singular.groebner(polys, names) == c["std_dp"]
    assert singular.dimension(polys, names) == c["dimension"]


def test_reference_factor_reproduces(need_singular):
    c = next(c for c in _load("reference_factor.json")["cases"]
             if c["name"] == "half_tangent_appendix_b")
    const, factors = singular.factorize(c["poly"], c["variables"])
    assert [const, [list(f) for f in factors]] == [c["constant"], c["factors"]]
