"""Mode names from a small rule table (the ``[[modes]]`` entries of a description file).

Each rule has a ``name`` (required), an optional ``id`` (a positive integer) and
conditions, all of which must hold for a mode; the first rule that matches names the mode
(modes no rule matches get the analysis's generic names):

=============  ============================================================================
key            holds when
=============  ============================================================================
``dof``        the mode's DOF is this integer
``chains``     every 4R sub-chain has this shape (``"parallelogram"``,
               ``"anti-parallelogram"``, ``"general"``, ``"folded"``), or a table
               ``{ "A11-B11-B12-A12" = "parallelogram", ... }`` for the chains named
``inactive``   every joint of this list is inactive
``active``     no joint of this list is inactive
``symmetry``   the mode has this symmetry (``"line"``, ``"bisector"``, ``"half-turn"``)
=============  ============================================================================

Examples
--------
>>> rules = ModeRules([{"name": "folded pair", "dof": 1, "inactive": ["A", "B"]},
...                    {"name": "mirror", "symmetry": "line", "id": 7}], "f.toml")
>>> rules({"dof": 1, "inactive_joints": ["A", "B"], "characteristics": {}})
(None, 'folded pair')
>>> rules({"dof": 1, "inactive_joints": [], "characteristics": {"symmetries": {"line": {}}}})
(7, 'mirror')
>>> rules({"dof": 2, "inactive_joints": [], "characteristics": {}})
(None, None)
>>> ModeRules([{"name": "x", "symmetry": "glide"}], "f.toml")
Traceback (most recent call last):
...
mechanisms.errors.LinkageError: f.toml: modes[0].symmetry: expected one of line, bisector, half-turn, not 'glide'
"""

from __future__ import annotations

from collections.abc import Mapping

from .errors import LinkageError

__all__ = ["ModeRules", "RULE_KEYS"]

RULE_KEYS = ("name", "id", "dof", "chains", "inactive", "active", "symmetry")
_SHAPES = ("parallelogram", "anti-parallelogram", "general", "folded")
_SYMMETRIES = ("line", "bisector", "half-turn")


def _error(source, entry, problem, piece=None):
    return LinkageError(f"{source}: {entry}: {problem}", piece=piece)


class ModeRules:
    """A mode namer from rule entries (see the module docstring); validated on creation.

    Parameters
    ----------
    entries : sequence of mapping
    source : str
        The file name, for messages (``FILE: modes[i].KEY: PROBLEM``).
    """

    def __init__(self, entries, source="<data>"):
        if not isinstance(entries, (list, tuple)):
            raise _error(source, "modes", "expected an array of tables ([[modes]])", entries)
        self.rules = tuple(self._check(r, f"modes[{i}]", source) for i, r in enumerate(entries))

    @staticmethod
    def _check(rule, entry, source):
        if not isinstance(rule, Mapping):
            raise _error(source, entry, "expected a table with a name and conditions", rule)
        unknown = [k for k in rule if k not in RULE_KEYS]
        if unknown:
            raise _error(source, f"{entry}.{unknown[0]}", f"unknown key (allowed: "
                                                          f"{', '.join(RULE_KEYS)})", unknown[0])
        name = rule.get("name")
        if not isinstance(name, str) or not name.strip():
            raise _error(source, f"{entry}.name", f"expected a non-empty string, not {name!r}",
                         name)
        for key in ("id", "dof"):
            v = rule.get(key)
            if v is not None and (not isinstance(v, int) or isinstance(v, bool)
                                  or v < (1 if key == "id" else 0)):
                raise _error(source, f"{entry}.{key}", f"expected an integer "
                                                       f"{'>= 1' if key == 'id' else '>= 0'}, "
                                                       f"not {v!r}", v)
        chains = rule.get("chains")
        if chains is not None:
            shapes = chains.values() if isinstance(chains, Mapping) else [chains]
            for s in shapes:
                if s not in _SHAPES:
                    raise _error(source, f"{entry}.chains", f"expected one of "
                                                            f"{', '.join(_SHAPES)}, not {s!r}", s)
        for key in ("inactive", "active"):
            v = rule.get(key)
            if v is not None and (not isinstance(v, list) or
                                  not all(isinstance(j, str) for j in v)):
                raise _error(source, f"{entry}.{key}", f"expected a list of joint names, not "
                                                       f"{v!r}", v)
        sym = rule.get("symmetry")
        if sym is not None and sym not in _SYMMETRIES:
            raise _error(source, f"{entry}.symmetry", f"expected one of "
                                                      f"{', '.join(_SYMMETRIES)}, not {sym!r}", sym)
        return dict(rule)

    @staticmethod
    def _holds(rule, mode):
        chars = mode.get("characteristics", {})
        shapes = chars.get("chains", {})
        inactive = set(mode.get("inactive_joints", ()))
        if "dof" in rule and mode.get("dof") != rule["dof"]:
            return False
        chains = rule.get("chains")
        if isinstance(chains, Mapping):
            if any(shapes.get(c) != s for c, s in chains.items()):
                return False
        elif chains is not None and (not shapes or set(shapes.values()) != {chains}):
            return False
        if not set(rule.get("inactive", ())) <= inactive:
            return False
        if set(rule.get("active", ())) & inactive:
            return False
        if "symmetry" in rule and rule["symmetry"] not in chars.get("symmetries", {}):
            return False
        return True

    def __call__(self, mode):
        """``(id, name)`` of the first rule that holds for ``mode``, else ``(None, None)``."""
        for rule in self.rules:
            if self._holds(rule, mode):
                return rule.get("id"), rule["name"]
        return None, None

    def __bool__(self):
        return bool(self.rules)
