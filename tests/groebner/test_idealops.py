"""Tests of :mod:`trigfactor.groebner.ideal_ops` against Singular, and Hypothesis properties.

The toolkit takes the context explicitly and a known basis where its argument is named
``basis``; the helpers below state each question on generators the way a user asks it.
"""

import re
import shutil
import subprocess

import flint
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from trigfactor.errors import IdealError
from trigfactor.groebner.bases import MonomialOrder, groebner
from trigfactor.groebner import ideal_ops as ops


def _ctx(*groups):
    return next(p for g in groups for p in g).context()


def contains_all(polys, ps):
    ctx = _ctx(polys, ps)
    return ops.contains_all(ops.gb(polys, ctx), list(ps), ctx)


def contains(polys, p):
    return contains_all(polys, [p])


def ideal_equal(A, B):
    ctx = _ctx(A, B)
    return ops.gb(A, ctx) == ops.gb(B, ctx)


def radical_contains(polys, p):
    return ops.radical_contains(polys, p, _ctx(polys, [p]))


def eliminate(polys, names):
    return ops.eliminate(polys, names, _ctx(polys))


def saturate(polys, f):
    return ops.saturate(polys, f, _ctx(polys, [f]))


def quotient(polys, f):
    return ops.quotient(polys, f, _ctx(polys, [f]))


def intersect(A, B):
    return ops.intersect(A, B, _ctx(A, B))


def dimension(polys):
    return ops.dimension_of(ops.gb(polys, _ctx(polys)), _ctx(polys))


def maximal_independent_set(polys):
    return ops.maximal_independent_set(ops.gb(polys, _ctx(polys)), _ctx(polys))


def vector_space_dimension(polys):
    return ops.vector_space_dimension(ops.gb(polys, _ctx(polys)), _ctx(polys))

SINGULAR = shutil.which("Singular") or ("/usr/bin/Singular"
                                        if shutil.which("/usr/bin/Singular") else None)
needs_singular = pytest.mark.skipif(
    SINGULAR is None, reason="Singular is not installed (looked for Singular on PATH "
                             "and /usr/bin/Singular); the reference results come from it")


def _text(p):
    return str(p).replace("**", "^")


def _parse(text, ctx):
    env = dict(zip(ctx.names(), ctx.gens()))
    env["Q"] = flint.fmpq
    src = re.sub(r"(?<![\w*])(\d+)", r"Q(\1)", text.replace("^", "**"))
    return eval(src, {"__builtins__": {}}, env)   # Singular's own output, trusted


def singular(ctx, ideals, body):
    """Run ``body`` in Singular over ``ring r=0,(ctx names),dp`` with the ideals
    ``ideals`` (name -> generator list) defined; ``body`` leaves its result in
    ``out`` (an ideal, printed as a reduced basis, or an int)."""
    lines = [f"ring r=0,({','.join(ctx.names())}),dp;", "short=0; option(redSB); option(redTail);",
             'LIB "elim.lib";']
    for name, gens in ideals.items():
        lines.append(f"ideal {name} = {','.join(_text(g) for g in gens) or '0'};")
    lines += [body,
              'if (typeof(out) == "ideal") { out = std(out); int k; '
              'for (k=1; k<=size(out); k++) { print(out[k]); } } else { print(out); }',
              "quit;"]
    out = subprocess.run([SINGULAR, "-q", "--no-rc"], input="\n".join(lines) + "\n",
                         capture_output=True, text=True, timeout=60, check=True).stdout
    lines = [line.strip() for line in out.splitlines() if line.strip()]
    errors = [line for line in lines if line.startswith("?")]
    assert not errors, f"Singular failed: {errors}"
    return lines


def singular_ideal(ctx, ideals, body):
    order = MonomialOrder.grevlex(ctx.names())
    polys = [_parse(line, ctx) for line in singular(ctx, ideals, body)]
    return groebner(polys, order)


# ---------------------------------------------------------------------------
# Examples
# ---------------------------------------------------------------------------

def _circles():
    ctx = flint.fmpq_mpoly_ctx.get(("sa", "ca", "sb", "cb", "s"), "degrevlex")
    sa, ca, sb, cb, s = ctx.gens()
    return ctx, [ca**2 + sa**2 - 1, cb**2 + sb**2 - 1, ca * cb - sa * sb - s,
                 3 * sa + sb * s - 2]


def _fourbar():
    """Coupler-angle closure of a planar four-bar: two circle constraints."""
    ctx = flint.fmpq_mpoly_ctx.get(("s1", "c1", "s2", "c2", "s3", "c3"), "degrevlex")
    s1, c1, s2, c2, s3, c3 = ctx.gens()
    return ctx, [s1**2 + c1**2 - 1, s2**2 + c2**2 - 1, s3**2 + c3**2 - 1,
                 2 * c1 + 3 * c2 - 3 * c3 - 1, 2 * s1 + 3 * s2 - 3 * s3]


def _katsura3():
    ctx = flint.fmpq_mpoly_ctx.get(("x0", "x1", "x2", "x3"), "degrevlex")
    x0, x1, x2, x3 = ctx.gens()
    return ctx, [x0 + 2 * x1 + 2 * x2 + 2 * x3 - 1,
                 x0**2 + 2 * x1**2 + 2 * x2**2 + 2 * x3**2 - x0,
                 2 * x0 * x1 + 2 * x1 * x2 + 2 * x2 * x3 - x1,
                 x1**2 + 2 * x0 * x2 + 2 * x1 * x3 - x2]


def _monomial3():
    ctx = flint.fmpq_mpoly_ctx.get(("x", "y", "z"), "degrevlex")
    x, y, z = ctx.gens()
    return ctx, [x * y * z, x**2 * (y - 1), y * z**2 - x * z]


EXAMPLES = {"circles": _circles(), "fourbar": _fourbar(), "katsura3": _katsura3(),
            "mixed3": _monomial3()}


@needs_singular
@pytest.mark.parametrize("name,elim", [
    ("circles", ["sa", "ca"]), ("circles", ["s"]), ("fourbar", ["s3", "c3"]),
    ("fourbar", ["s1", "c1", "s2"]), ("katsura3", ["x0", "x1"]), ("mixed3", ["x"])])
def test_eliminate_matches_singular(name, elim):
    ctx, polys = EXAMPLES[name]
    ours = eliminate(polys, elim)
    prod = "*".join(elim)
    ref = singular_ideal(ctx, {"i": polys}, f"ideal out = eliminate(i, {prod});")
    assert ours == ref
    idx = [ctx.names().index(v) for v in elim]
    assert all(not any(g.degrees()[i] for i in idx) for g in ours)


@needs_singular
@pytest.mark.parametrize("name,fi", [("circles", 0), ("circles", 4), ("fourbar", 0),
                                     ("mixed3", 0), ("mixed3", 2), ("katsura3", 1)])
def test_saturate_and_quotient_match_singular(name, fi):
    ctx, polys = EXAMPLES[name]
    f = ctx.gens()[fi] if name != "fourbar" else ctx.gens()[0] - ctx.gens()[3]
    if name == "circles" and fi == 4:
        f = ctx.gens()[1] * ctx.gens()[4] - 1
    ref_sat = singular_ideal(
        ctx, {"i": polys, "f": [f]},
        'def s = sat(i, f[1]); ideal out; '
        'if (typeof(s) == "list") { out = s[1]; } else { out = s; }')
    assert saturate(polys, f) == ref_sat
    ref_quo = singular_ideal(ctx, {"i": polys, "f": [f]}, "ideal out = quotient(i, f);")
    assert quotient(polys, f) == ref_quo


@needs_singular
@pytest.mark.parametrize("name", list(EXAMPLES))
def test_intersect_dimension_vdim_match_singular(name):
    ctx, polys = EXAMPLES[name]
    g = ctx.gens()
    other = [g[0] - 1, g[1] * g[2] - g[0]]
    assert intersect(polys, other) == singular_ideal(
        ctx, {"i": polys, "j": other}, "ideal out = intersect(i, j);")
    dim = int(singular(ctx, {"i": polys}, "int out = dim(std(i));")[0])
    assert dimension(polys) == dim
    mis = maximal_independent_set(polys)
    assert len(mis) == dim
    # independent: the ideal meets Q[mis] in zero
    assert eliminate(polys, [n for n in ctx.names() if n not in mis]) == []
    if dim == 0:
        vdim = int(singular(ctx, {"i": polys}, "int out = vdim(std(i));")[0])
        assert vector_space_dimension(polys) == vdim
    else:
        with pytest.raises(IdealError, match="not zero-dimensional"):
            vector_space_dimension(polys)


def test_special_ideals():
    ctx = flint.fmpq_mpoly_ctx.get(("x", "y"), "degrevlex")
    x, y = ctx.gens()
    zero, one = ctx.from_dict({}), ctx.constant(1)
    assert dimension([zero]) == 2 and maximal_independent_set([zero]) == ("x", "y")
    assert dimension([one]) == -1 and vector_space_dimension([x, one]) == 0
    with pytest.raises(IdealError, match="unit ideal"):
        maximal_independent_set([x, x - 1])
    assert eliminate([x - 1, y - 2], ["x", "y"]) == []
    assert eliminate([x, x - 1], ["x", "y"]) == [one]
    assert eliminate([x - 1, y - 2], []) == groebner([x - 1, y - 2], "grevlex")
    with pytest.raises(IdealError, match="not generators"):
        eliminate([x], ["w"])
    assert saturate([x * y], zero) == [one] and saturate([x * y], 3 * one) == [x * y]
    assert quotient([x * y], x * y) == [one]
    assert intersect([x], [zero]) == [] and intersect([one], [x]) == [x]
    assert contains([zero], zero) and not contains([zero], x)
    assert radical_contains([x**2], zero)


def test_radical_membership():
    ctx, polys = EXAMPLES["circles"]
    sa, ca, sb, cb, s = ctx.gens()
    squared = [p**2 for p in polys]
    assert not contains(squared, polys[0]) and radical_contains(squared, polys[0])
    assert not radical_contains(squared, sa)


# ---------------------------------------------------------------------------
# Properties
# ---------------------------------------------------------------------------

_PCTX = flint.fmpq_mpoly_ctx.get(("x", "y", "z"), "degrevlex")
_terms = st.dictionaries(st.tuples(*[st.integers(0, 2)] * 3), st.integers(-3, 3).filter(bool),
                         min_size=1, max_size=3)
_poly = _terms.map(_PCTX.from_dict)
_ideal = st.lists(_poly, min_size=1, max_size=3)
_PROP = settings(max_examples=40, deadline=None,
                 suppress_health_check=[HealthCheck.too_slow])


@_PROP
@given(_ideal, st.randoms(use_true_random=False), _poly)
def test_property_membership_and_equality(polys, rnd, h):
    shuffled = list(polys)
    rnd.shuffle(shuffled)
    assert ideal_equal(polys, shuffled + [h * shuffled[0]])
    assert contains_all(polys, [h * p for p in polys])
    assert contains(polys, sum((p * h**k for k, p in enumerate(polys)), _PCTX.from_dict({})))
    assert ideal_equal(polys, polys + [h]) == contains(polys, h)


@_PROP
@given(_ideal, _ideal, _poly)
def test_property_intersection_quotient_saturation(A, B, f):
    meet = intersect(A, B)
    assert contains_all(A, meet) and contains_all(B, meet)
    assert contains_all(meet, [a * b for a in A for b in B])
    if f.is_zero():
        return
    q = quotient(A, f)
    assert contains_all(q, A) and contains_all(A, [g * f for g in q])
    s = saturate(A, f)
    assert contains_all(s, q)
    assert radical_contains(A, f) == (s == [_PCTX.constant(1)])


@_PROP
@given(_ideal)
def test_property_dimension_bounds(polys):
    d = dimension(polys)
    assert -1 <= d <= 2   # nonzero generators: at most a hypersurface
    if d >= 0:
        S = maximal_independent_set(polys)
        assert len(S) == d
        assert eliminate(polys, [n for n in _PCTX.names() if n not in S]) == []
