"""Third-party plug-ins through the entry-point group ``mechanisms.linkages``.

A temporary distribution (a ``*.dist-info`` directory with ``entry_points.txt``, the
files pip writes) is put on ``sys.path``; :mod:`importlib.metadata` then finds its entry
points like those of an installed package.  It provides one good plug-in, one whose
module fails to import, one that is not a plug-in, and one that reuses a built-in name.
"""

import json
import os
import subprocess
import sys
import textwrap

import pytest

from mechanisms.cli import main
from mechanisms.registry import BUILTINS, ENTRY_POINT_GROUP, Registry

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

PLUGIN = textwrap.dedent('''\
    """A third-party linkage: a four-bar with its own defaults, built from the model."""
    from mechanisms.base import LinkagePlugin, system_from_linkage
    from mechanisms.model import Link, Linkage


    class CrankRocker(LinkagePlugin):
        name = "crank-rocker"
        description = "a crank-rocker four-bar from a third-party package"
        parameters = {"a": 5, "b": 2, "c": 4, "d": "7/2"}

        def build(self, **params):
            p = self.resolve(params)
            lk = Linkage(self.name, [
                Link("ground", {"O": (0, 0), "C": ("a", 0)}),
                Link("crank", {"O": (0, 0), "P": ("b", 0)}),
                Link("coupler", {"P": (0, 0), "Q": ("c", 0)}),
                Link("rocker", {"C": (0, 0), "Q": ("d", 0)})],
                frame={"ground": "ground"}, parameters=p)
            return system_from_linkage(lk, description=self.description)


    class FakeFourBar(CrankRocker):
        name = "four-bar"


    NOT_A_PLUGIN = 42
    ''')

ENTRY_POINTS = textwrap.dedent(f'''\
    [{ENTRY_POINT_GROUP}]
    crank-rocker = thirdparty_linkages:CrankRocker
    broken-linkage = thirdparty_missing_module:Plugin
    not-a-plugin = thirdparty_linkages:NOT_A_PLUGIN
    four-bar = thirdparty_linkages:FakeFourBar
    ''')


@pytest.fixture
def site(tmp_path, monkeypatch):
    """A directory on sys.path holding the package and its dist-info."""
    (tmp_path / "thirdparty_linkages.py").write_text(PLUGIN)
    info = tmp_path / "thirdparty_linkages-1.2.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: thirdparty-linkages\n"
                                   "Version: 1.2\n")
    (info / "entry_points.txt").write_text(ENTRY_POINTS)
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.delitem(sys.modules, "thirdparty_linkages", raising=False)
    return tmp_path


def test_installed_plugins_are_found(site):
    reg = Registry()
    assert set(BUILTINS) < set(reg.names()) and "crank-rocker" in reg.names()
    info = {i.name: i for i in reg.infos()}
    assert info["crank-rocker"].origin == ("entry point crank-rocker = "
                                           "thirdparty_linkages:CrankRocker "
                                           "(from thirdparty-linkages 1.2)")
    assert info["four-bar"].origin.startswith("built-in")     # the built-in wins
    probs = reg.problems()
    assert "thirdparty_missing_module" in probs["broken-linkage"]
    assert "ModuleNotFoundError" in probs["broken-linkage"]
    assert "expected a LinkagePlugin, got int" in probs["not-a-plugin"]
    assert "duplicate linkage name 'four-bar'" in probs["four-bar (duplicate)"]
    system = reg.get("crank-rocker").build(d="3")
    assert system.parameter_dict["d"] == 3


def test_list_shows_builtins_and_installed(site, capsys):
    assert main(["list"], registry=Registry()) == 0
    out, err = capsys.readouterr()
    names = [line.split()[0] for line in out.splitlines()]
    assert names == sorted(set(BUILTINS) | {"crank-rocker"})
    line = next(ln for ln in out.splitlines() if ln.startswith("crank-rocker"))
    assert "[installed: entry point crank-rocker" in line and "thirdparty-linkages 1.2" in line
    assert all("[installed" not in ln for ln in out.splitlines() if ln.split()[0] in BUILTINS)
    warnings = err.strip().splitlines()
    assert len(warnings) == 3 and all(w.startswith("mechanisms: warning: plug-in ")
                                      for w in warnings)
    assert any("broken-linkage" in w for w in warnings) and "Traceback" not in err


def test_installed_plugin_is_analysed(site, capsys):
    pytest.importorskip("trigfactor")
    assert main(["analyze", "crank-rocker", "--json"], registry=Registry()) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["mechanism"] == "crank-rocker" and [m["dof"] for m in doc["modes"]] == [1]


def test_broken_plugin_is_reported_by_name(site, capsys):
    assert main(["analyze", "broken-linkage"], registry=Registry()) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("mechanisms: error: linkage 'broken-linkage' is unavailable")


def test_command_line_sees_the_distribution(site):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(site), ROOT]))
    run = subprocess.run([sys.executable, "-m", "mechanisms", "list"], capture_output=True,
                         text=True, env=env, timeout=120, cwd=str(site))
    assert run.returncode == 0
    assert "crank-rocker" in run.stdout and "eight-link" in run.stdout
    assert "plug-in broken-linkage unavailable" in run.stderr
