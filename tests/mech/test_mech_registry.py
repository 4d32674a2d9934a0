"""Plug-in registry and the command line (paths that do not need the engine)."""


import pytest
import sympy as sp

from mechanisms.base import LinkagePlugin, MechanismSystem
from mechanisms.cli import main, parse_settings
from mechanisms.errors import ParameterError, PluginError
from mechanisms.registry import Registry, validate_plugin


class Good(LinkagePlugin):
    name = "good-one"
    description = "a test linkage"
    parameters = {"a": 2}

    def build(self, **params):
        p = self.resolve(params)
        t = sp.Symbol("t")
        return MechanismSystem(self.name, tuple(p.items()), ("t",), (), (sp.cos(t) - 1 / p["a"],))


class FakeEP:
    def __init__(self, name, loader, value="pkg:obj"):
        self.name, self._loader, self.value = name, loader, value

    def load(self):
        return self._loader()


def _boom():
    raise ImportError("No module named 'missing_dependency'")


def make_registry():
    eps = [FakeEP("good-one", lambda: Good),
           FakeEP("broken", _boom),
           FakeEP("eight-link", lambda: type("Dup", (Good,), {"name": "eight-link"})),
           FakeEP("not-a-plugin", lambda: object),
           FakeEP("renamed", lambda: Good)]
    return Registry(entry_points=eps)


def test_registry_collects_problems():
    reg = make_registry()
    assert reg.names() == ["eight-link", "eight-link-triangular", "four-bar", "good-one",
                           "rr-parallelogram", "slider-crank"]
    probs = reg.problems()
    assert "missing_dependency" in probs["broken"]
    assert "duplicate linkage name 'eight-link'" in probs["eight-link (duplicate)"]
    assert "not a LinkagePlugin" in probs["not-a-plugin"]
    assert "named 'good-one'" in probs["renamed"]
    assert reg.infos()[0].origin.startswith("built-in")
    with pytest.raises(PluginError, match="unavailable: .*missing_dependency"):
        reg.get("broken")
    with pytest.raises(PluginError, match="unknown linkage 'nope'"):
        reg.get("nope")
    assert reg.get("good-one").build(a="1/3").equations == (sp.cos(sp.Symbol("t")) - 3,)


def test_lazy_loading():
    calls = []
    reg = Registry(entry_points=[FakeEP("good-one", lambda: calls.append(1) or Good)])
    assert calls == []
    reg.names()
    reg.names()
    assert calls == [1]


def test_validate_plugin():
    class NoBuild(LinkagePlugin):
        name = "no-build"
    with pytest.raises(PluginError, match="does not implement build"):
        validate_plugin(NoBuild, "test")
    class BadName(Good):
        name = "Bad Name"
    with pytest.raises(PluginError, match="lower-case"):
        validate_plugin(BadName, "test")
    class BadParam(Good):
        parameters = {"a": "x"}
    with pytest.raises(PluginError, match="exact number"):
        validate_plugin(BadParam, "test")
    assert validate_plugin(Good(), "test").name == "good-one"


def test_parse_settings():
    assert parse_settings(["a=7/2"]) == {"a": "7/2"}
    for bad in (["a"], ["=3"], ["a=1", "a=2"]):
        with pytest.raises(ParameterError):
            parse_settings(bad)


def test_cli_list(capsys):
    assert main(["list"], registry=make_registry()) == 0
    out, err = capsys.readouterr()
    assert out.splitlines()[0].startswith("eight-link") and "good-one" in out
    assert "plug-in broken unavailable" in err and "Traceback" not in err


@pytest.mark.parametrize("argv, message", [
    (["analyze", "nope"], "unknown linkage 'nope'"),
    (["analyze", "eight-link", "--set", "a3=1"], "unknown parameter 'a3'"),
    (["analyze", "eight-link", "--set", "a1=abc"], "expected an exact number"),
    (["analyze", "eight-link", "--set", "L1=-1"], "need a1, a2, L1 > 0"),
    (["analyze", "broken"], "unavailable"),
])
def test_cli_errors_one_line(capsys, argv, message):
    assert main(argv, registry=make_registry()) == 1
    out, err = capsys.readouterr()
    assert out == ""
    lines = [ln for ln in err.strip().splitlines() if not ln.startswith("[")]   # "[t] progress"
    assert len(lines) == 1 and message in lines[0] and lines[0].startswith("mechanisms: error:")


def test_cli_usage_error(capsys):
    assert main(["frobnicate"]) == 2
    assert "usage" in capsys.readouterr().err


def test_cli_internal_error_is_one_line(capsys, monkeypatch):
    import mechanisms.analysis as analysis
    monkeypatch.setattr(analysis, "analyze", lambda *a, **k: (_ for _ in ()).throw(RuntimeError("x\ny")))
    assert main(["analyze", "good-one"], registry=make_registry()) == 1
    err = capsys.readouterr().err
    assert err.strip().splitlines()[-1] == "mechanisms: error: internal error (RuntimeError): x"
    assert "Traceback" not in err
