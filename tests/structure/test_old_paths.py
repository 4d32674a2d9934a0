"""Old import paths: the flat modules fail with a message naming the new place; the old
``trigfactor.decompose``, ``trigfactor.groebner`` and ``trigfactor.ideal`` keep working."""

import importlib
import subprocess
import sys

import pytest

from trigfactor._moved import MOVED


@pytest.mark.parametrize("old", sorted(MOVED))
def test_flat_modules_name_their_new_place(old):
    with pytest.raises(ImportError) as info:
        importlib.import_module(old)
    new = MOVED[old].split()[0]
    assert old in str(info.value) and new in str(info.value)
    assert info.value.name == old
    importlib.import_module(new)                # the new place exists


def test_from_import_of_an_old_module_fails_clearly():
    # in a fresh interpreter: nothing imported before
    code = "from trigfactor import idealops"
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120)
    assert run.returncode != 0
    assert "trigfactor.idealops has moved to trigfactor.groebner.ideal_ops" in run.stderr


def test_functions_named_like_old_modules_are_still_functions():
    import trigfactor
    R = trigfactor.TrigRing(["x"], ["L"])
    assert callable(trigfactor.factor) and callable(trigfactor.resultant)
    p = R("1 - cos(x)**2")
    F = trigfactor.factor(p)
    assert isinstance(F, trigfactor.Factorization) and F.check(p)
    # cos(x) = L and sin(x) = 0 meet where L = 1 or L = -1: Res_x = c (L**2 - 1), c != 0
    res = trigfactor.angle_resultant(R("cos(x) - L"), R("sin(x)"), "x")
    assert isinstance(res, trigfactor.Resultant)
    value = res.value
    assert value.ring.variables == ("L",)
    assert value.evaluate(L=1) == 0 and value.evaluate(L=-1) == 0 and value.evaluate(L=2) != 0
    assert trigfactor.resultant(R("cos(x) - L"), R("sin(x)"), "x") == value


def test_old_subpackage_paths_keep_their_names():
    from trigfactor.decompose import Component, Decomposition, minimal_primes  # noqa: F401
    from trigfactor.groebner import MonomialOrder, groebner, reduce  # noqa: F401
    from trigfactor.ideal import CSPolynomial, RealPoint, TrigIdeal, real_solutions  # noqa: F401
    import flint
    ctx = flint.fmpq_mpoly_ctx.get(("c", "s"), "degrevlex")
    c, s = ctx.gens()
    dec = minimal_primes([s**2], [("c", "s")])
    assert [comp.prime for comp in dec] == [[s, c + 1], [s, c - 1]]
    assert groebner([c**2 + s**2 - 1, c - s], MonomialOrder.lex(["c", "s"])) == [s**2 - flint.fmpq(1, 2), c - s]
