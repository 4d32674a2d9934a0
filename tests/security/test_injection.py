"""Input must never run as code (issue 15).

Every text a user gives -- to ``R.parse``, ``R(...)``, ``R.from_cs``, the
half-tangent reader, both command lines, and description files in TOML and
JSON (``[angles]`` entries, coordinates, parameters, ``--set``) -- is read by
our own grammar.  Each payload below would create a marker file if it were
evaluated as Python (as sympy's ``parse_expr``/``sympify`` did: the first one
is the issue's own report); the tests assert that a clear project error is
raised and that the marker does not exist.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from mechanisms.errors import LinkageError, ParameterError
from mechanisms.files import loads
from trigfactor import TrigFactorError, TrigParseError, TrigRing

ROOT = Path(__file__).resolve().parents[2]          # the checkout (tests/security/../..)


def _chr_chain(text):
    """``chr(116)+chr(111)+...``: a string without quotes, as an injection would build it."""
    return "+".join(f"chr({ord(ch)})" for ch in text)


def payloads(marker):
    """Texts that create ``marker`` when evaluated as Python (with or without sympy's names)."""
    cmd = f"touch {marker}"
    chained = _chr_chain(cmd)
    return [
        f"__import__('os').system('{cmd}')",
        f"__import__({_chr_chain('os')}).system({chained}) + phi",
        f"cos(phi) + __import__({_chr_chain('os')}).system({chained})",
        f"(lambda: __import__('os').system('{cmd}'))()",
        f"exec(\"import os; os.system('{cmd}')\")",
        f"getattr(__import__({_chr_chain('os')}), {_chr_chain('system')})({chained})",
        f"Integer(1).__class__.__mro__[-1].__subclasses__() and __import__('os').system('{cmd}')",
        f"cos(phi).func.__globals__['__builtins__']['__import__']('os').system('{cmd}')",
        f"[__import__('os').system('{cmd}') for _ in (1,)]",
        f"open({_chr_chain(str(marker))}, chr(119))",
    ]


@pytest.fixture
def marker(tmp_path):
    path = tmp_path / "PWNED"
    yield path
    assert not path.exists(), "an input ran as code"


R = TrigRing(["phi", "psi"], ["L"])


def test_payloads_through_the_api(marker):
    for text in payloads(marker):
        for read in (R.parse, R, R.from_cs, lambda t: R.parse(t, floats="decimal"),
                     lambda t: R.parse_all([t]), lambda t: R.from_half_tangent(t, {"phi": 1}),
                     lambda t: R.ideal([t])):
            with pytest.raises(TrigFactorError) as info:
                read(text)
            assert isinstance(info.value, ValueError) and "\n" not in str(info.value)
        assert not marker.exists(), text


def test_python_semantics_do_not_leak():
    # Python's operators and literals outside the grammar are errors, never silently evaluated
    for text, piece in [("cos(phi) + 7//2", "'//'"), ("cos(phi) % 2", "'%'"), ("L @ L", "'@'"),
                        ("cos(phi) if L else 1", "unexpected 'if'"), ("L.real", "'.'"),
                        ("[L][0]", "'['"), ("L ^ 2", "write ** for powers"), ("0x10*L", "malformed"),
                        ("1j*L", "malformed"), ("cos(phi, psi)", "one argument"), ("not L", "unexpected"),
                        ("L; L", "';'"), ("~L", "'~'"), ("L**-1**", "expected a number")]:
        with pytest.raises(TrigParseError, match="cannot read") as info:
            R.parse(text)
        assert piece in str(info.value), (text, str(info.value))
    # ... and what the grammar does accept means what it says
    assert R.parse("cos(phi) + 7/2") == R.cos("phi") + R.constant(7) / 2
    assert R.parse("-2**2") == R.constant(-4) and R.parse("2**-1") == R.constant(1) / 2
    assert R.parse("2**3**2") == R.constant(512)


@pytest.mark.parametrize("names", [["lambda", "None"], ["Integer", "E"], ["I", "S"], ["N", "True"],
                                   ["Symbol", "oo"]])
def test_python_and_sympy_names_are_plain_names(names):
    a, b = names
    ring = TrigRing([a], [b])
    p = ring.parse(f"cos({a})**2*{b} - sin(2*{a}) + {b}**2")
    # against the ring's own generators, built without any text
    c, s, v = ring.cos(a), ring.sin(a), ring.var(b)
    assert p == c * c * v - 2 * s * c + v * v
    assert ring.parse(str(p)) == p and ring.from_cs(str(p.to_cs())) == p


@pytest.mark.parametrize("name", ["cos", "sin", "pi"])
def test_grammar_words_are_refused_as_names(name):
    with pytest.raises(TrigParseError, match=f"'{name}' clashes with a word of the input grammar"):
        TrigRing([name])
    with pytest.raises(TrigParseError, match="clashes"):
        TrigRing(["x"], [name])


def _run(module, *args, cwd):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", module, *args], capture_output=True, text=True,
                          cwd=cwd, env=env, timeout=120)


def test_trigfactor_cli_runs_nothing(marker, tmp_path, capsys):
    from trigfactor.cli import main
    texts = payloads(marker)
    # the issue's own reproduction, in a fresh process
    out = _run("trigfactor.cli", "convert", texts[0], "--angles", "phi", cwd=tmp_path)
    assert out.returncode == 2 and out.stdout == "", out
    assert out.stderr.startswith("trigfactor convert: error: cannot read"), out.stderr
    assert out.stderr.count("\n") == 1 and "Traceback" not in out.stderr
    for text in texts:
        for cmd in (["convert", text, "--angles", "phi", "--to", "cs"],
                    ["factor", text, "--angles", "phi", "--floats", "decimal"],
                    ["decompose", "cos(phi)", text, "--angles", "phi,psi", "--vars", "L"]):
            assert main(cmd) == 2
            err = capsys.readouterr().err
            assert err.startswith(f"trigfactor {cmd[0]}: error: ") and err.count("\n") == 1, err


FOUR_BAR = {
    "name": "four-bar", "frame": {"ground": "ground"}, "parameters": {"a": 4, "b": 2},
    "links": [{"name": "ground", "points": {"O": [0, 0], "C": ["a", 0]}},
              {"name": "crank", "points": {"O": [0, 0], "P": ["b", 0]}},
              {"name": "coupler", "points": {"P": [0, 0], "Q": ["a", 0]}},
              {"name": "rocker", "points": {"C": [0, 0], "Q": ["b", 0]}}],
}


def _variants(marker):
    """Description files (as data) with a payload in each entry that text reaches."""
    for text in payloads(marker)[:3]:
        d = json.loads(json.dumps(FOUR_BAR))
        d["angles"] = {"crank": text}
        yield "angles", d
        d = json.loads(json.dumps(FOUR_BAR))
        d["links"][1]["points"]["P"] = [text, 0]
        yield "coordinate", d
        d = json.loads(json.dumps(FOUR_BAR))
        d["parameters"]["a"] = text
        yield "parameter", d


def _toml(data):
    """A minimal TOML writer for the description above (strings, ints, tables, arrays)."""
    def value(v):
        if isinstance(v, str):
            return json.dumps(v)               # a TOML basic string is JSON-escaped
        if isinstance(v, list):
            return "[" + ", ".join(value(x) for x in v) + "]"
        if isinstance(v, dict):
            return "{ " + ", ".join(f"{k} = {value(x)}" for k, x in v.items()) + " }"
        return str(v)
    lines = [f"{k} = {value(v)}" for k, v in data.items() if k not in ("links",)]
    for link in data["links"]:
        lines += ["[[links]]", f"name = {value(link['name'])}", f"points = {value(link['points'])}"]
    return "\n".join(lines) + "\n"


def test_description_files_run_nothing(marker):
    for entry, data in _variants(marker):
        for fmt, text in (("json", json.dumps(data)), ("toml", _toml(data))):
            with pytest.raises(LinkageError) as info:
                loads(text, fmt, source=f"evil.{fmt}").build()
            msg = str(info.value)
            assert msg.startswith(f"evil.{fmt}: ") and "\n" not in msg, msg
            assert not marker.exists(), (entry, fmt)


def test_set_overrides_run_nothing(marker):
    lf = loads(json.dumps(FOUR_BAR), "json", source="fb.json")
    for text in payloads(marker)[:3]:
        with pytest.raises(ParameterError, match="fb.json: --set a: expected an exact number"):
            lf.build(a=text)
    assert not marker.exists()


def test_mechanisms_cli_runs_nothing(marker, tmp_path, capsys, monkeypatch):
    from mechanisms.cli import main
    texts = payloads(marker)
    d = json.loads(json.dumps(FOUR_BAR))
    d["angles"] = {"crank": texts[1]}
    (tmp_path / "evil.toml").write_text(_toml(d))
    d = json.loads(json.dumps(FOUR_BAR))
    d["links"][1]["points"]["P"] = [texts[2], 0]
    (tmp_path / "evil.json").write_text(json.dumps(d))
    (tmp_path / "good.json").write_text(json.dumps(FOUR_BAR))
    # the description-file report, in a fresh process
    out = _run("mechanisms.cli", "analyze", "evil.toml", cwd=tmp_path)
    assert out.returncode == 1, out
    last = out.stderr.splitlines()[-1]
    assert last.startswith("mechanisms: error: evil.toml: angles: "), out.stderr
    assert "Traceback" not in out.stderr and out.stdout == ""
    monkeypatch.chdir(tmp_path)
    for args in (["analyze", "--file", "evil.json"], ["analyze", "good.json", "--set", f"a={texts[0]}"],
                 ["analyze", "good.json", "--set", f"b={texts[1]}"]):
        assert main(args) == 1
        err = capsys.readouterr().err.splitlines()
        assert err[-1].startswith("mechanisms: error: ") and "internal error" not in err[-1], err


def _family_commands(text):
    """``mechanisms classify`` and ``sweep`` with a payload in each argument that takes text."""
    return [
        ["classify", "four-bar", "--vary", text],
        ["classify", "four-bar", "--vary", "crank", "--set", f"rocker={text}"],
        ["classify", "four-bar", "--vary", "crank", "--box", f"crank={text}:3"],
        ["classify", "four-bar", "--vary", "crank", "--box", f"crank=1:{text}"],
        ["classify", "four-bar", "--vary", "crank", "--locate", f"crank={text}"],
        ["sweep", "four-bar", "--vary", f"crank={text}:3:3"],
        ["sweep", "four-bar", "--vary", f"crank=1,{text}"],
        ["sweep", "four-bar", "--vary", "crank=1:3:3", "--set", f"rocker={text}"],
        ["sweep", "four-bar", "--vary", text],
    ]


def test_family_commands_run_nothing(marker, tmp_path, capsys, monkeypatch):
    """--vary, --set, --box and --locate of ``classify`` and ``sweep``: refused, one line, no
    code run (the families' own sympify calls are strict: they never see text)."""
    from mechanisms.cli import main
    monkeypatch.chdir(tmp_path)
    for text in payloads(marker)[:4]:
        for args in _family_commands(text):
            assert main(args + ["--out", str(tmp_path / "out")]) != 0, args
            err = capsys.readouterr().err.strip().splitlines()
            assert err and err[-1].startswith("mechanisms: error: "), (args, err)
            assert "internal error" not in err[-1] and "Traceback" not in err[-1], (args, err)
            assert not marker.exists(), args


def test_plot_generators_are_read_by_the_grammar(marker):
    """A mode's generator text reaches the curve tracer through trigfactor's grammar."""
    from mechanisms.plotting import _sym
    from mechanisms.registry import get_linkage
    system = get_linkage("four-bar").build()
    assert str(_sym(system, "cos(theta_crank)**2 - 1/2")) == "cos(theta_crank)**2 - 1/2"
    for text in payloads(marker):
        with pytest.raises(TrigFactorError):
            _sym(system, text)
