"""The architecture's rules, read off the code (see docs/architecture.md).

* import-linter's contracts in ``pyproject.toml``: the layers, the independence of the
  polynomial engine and of the back-ends, ``mechanisms`` on the public API, no cycles
  but the facade methods (``lint-imports`` reads every import, inside functions too);
* every import a cycle contract excuses is a facade: inside a method of ``TrigRing`` or
  ``TrigPoly``;
* no module imports an underscore name from outside its own subpackage, and
  ``mechanisms`` imports from trigfactor only names of ``trigfactor.__all__`` and
  ``trigfactor.errors.__all__`` (import-linter does not see names: an AST walk).
"""

import ast
import os
import subprocess
import sys
from pathlib import Path

import pytest

try:
    import tomllib
except ImportError:  # Python 3.10
    import tomli as tomllib

import trigfactor
import trigfactor.errors

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ("trigfactor", "mechanisms")


def _modules():
    """``(dotted name, path)`` of every module of the two packages."""
    for pkg in PACKAGES:
        for path in sorted((ROOT / pkg).rglob("*.py")):
            parts = path.relative_to(ROOT).with_suffix("").parts
            if parts[-1] == "__init__":
                parts = parts[:-1]
            yield ".".join(parts), path


def _imports(name, path):
    """``(imported module, imported name or None, line, enclosing (class, function) or ())``
    of every ``import``/``from ... import`` in the module, nested ones included (not those
    under ``if TYPE_CHECKING:``, which never run)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = []

    def visit(node, where):
        for child in ast.iter_child_nodes(node):
            if (isinstance(child, ast.If) and isinstance(child.test, ast.Name)
                    and child.test.id == "TYPE_CHECKING"):
                continue            # annotations only, never run
            if isinstance(child, ast.ClassDef):
                visit(child, (child.name,))
            elif isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
                visit(child, (where[0] if where else None, child.name))
            elif isinstance(child, ast.Import):
                out.extend((a.name, None, child.lineno, where) for a in child.names)
            elif isinstance(child, ast.ImportFrom):
                base = child.module or ""
                if child.level:
                    anchor = package.split(".")
                    anchor = anchor[:len(anchor) - child.level + 1]
                    base = ".".join(anchor + ([base] if base else []))
                out.extend((base, a.name, child.lineno, where) for a in child.names)
            else:
                visit(child, where)

    visit(tree, ())
    return out


def _subpackage(module):
    """``trigfactor.groebner`` for ``trigfactor.groebner.bases``; the package itself for
    its top-level modules (``trigfactor.errors`` -> ``trigfactor``)."""
    parts = module.split(".")
    if parts[0] not in PACKAGES:
        return None
    top = ROOT.joinpath(*parts[:2])
    return ".".join(parts[:2]) if len(parts) > 1 and top.is_dir() else parts[0]


def _config():
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))


def test_import_contracts_hold():
    """``lint-imports`` on the contracts of pyproject.toml (layers, independence, cycles)."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(ROOT)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]))
    exe = Path(sys.executable).with_name("lint-imports")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "importlinter.cli"]
    run = subprocess.run(cmd + ["--no-cache", str(ROOT / "pyproject.toml")], cwd=ROOT,
                         env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout[-4000:] + run.stderr[-2000:]
    contracts = _config()["tool"]["importlinter"]["contracts"]
    assert f"Contracts: {len(contracts)} kept, 0 broken." in run.stdout


def test_excused_imports_are_facade_methods():
    """Each import a contract ignores is made only inside a method of TrigRing or TrigPoly."""
    excused = set()
    for contract in _config()["tool"]["importlinter"]["contracts"]:
        for expr in contract.get("ignored_imports", ()):
            importer, imported = (s.strip() for s in expr.split("->"))
            excused.add((importer, imported))
    assert excused, "the contracts excuse no import: update this test"
    paths = dict(_modules())
    for importer, imported in sorted(excused):
        found = [(line, where) for mod, _, line, where in _imports(importer, paths[importer])
                 if mod == imported]
        assert found, f"{importer} no longer imports {imported}: drop it from the contracts"
        for line, where in found:
            assert len(where) == 2 and where[0] in ("TrigRing", "TrigPoly"), (
                f"{importer}:{line} imports {imported} outside a facade method")


def test_no_underscore_names_across_subpackages():
    """A private name (``_x``, not ``__x__``) is imported only inside its own subpackage."""
    bad = []
    for name, path in _modules():
        mine = _subpackage(name)
        for module, imported, line, _ in _imports(name, path):
            if imported is None or not imported.startswith("_") or imported.startswith("__"):
                continue
            theirs = _subpackage(module)
            if theirs is not None and theirs != mine:
                bad.append(f"{path.relative_to(ROOT)}:{line}: {imported} from {module}")
    assert not bad, "private names imported across subpackages:\n" + "\n".join(bad)


def test_mechanisms_imports_only_documented_names():
    """mechanisms takes from trigfactor only what trigfactor documents as public."""
    public = {"trigfactor": set(trigfactor.__all__) | {"__version__"},
              "trigfactor.errors": set(trigfactor.errors.__all__)}
    bad = []
    for name, path in _modules():
        if not name.startswith("mechanisms"):
            continue
        for module, imported, line, _ in _imports(name, path):
            if not module.startswith("trigfactor"):
                continue
            where = f"{path.relative_to(ROOT)}:{line}"
            if module not in public:
                bad.append(f"{where}: imports {module} (not a public module)")
            elif imported is not None and imported not in public[module]:
                bad.append(f"{where}: {imported} is not in {module}.__all__")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("names", [["trigfactor.groebner", "trigfactor.decompose",
                                    "trigfactor.ideal"]])
def test_every_public_name_exists(names):
    """``__all__`` of the package and of its layers names real objects."""
    import importlib
    for module in ["trigfactor", "trigfactor.errors", "trigfactor.core", "trigfactor.factoring",
                   *names]:
        mod = importlib.import_module(module)
        missing = [n for n in mod.__all__ if not hasattr(mod, n)]
        assert not missing, f"{module}.__all__ lists missing names {missing}"
