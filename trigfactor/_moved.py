"""Clear errors for the module paths of the flat layout before the subpackages.

Until version 0.1 every module sat directly in ``trigfactor/`` (``trigfactor.fglm``,
``trigfactor.decompose_ops``, ...).  Importing one of those paths now raises a
:class:`ImportError` that names the new place, instead of Python's bare "No module
named" (not a :class:`ModuleNotFoundError`: ``from trigfactor import fglm`` would turn
that one into a bare "cannot import name").  ``trigfactor.decompose``, ``trigfactor.groebner`` and
``trigfactor.ideal`` are packages now and keep their public names.

Examples
--------
>>> import trigfactor.fglm
Traceback (most recent call last):
...
ImportError: trigfactor.fglm has moved to trigfactor.groebner.fglm (trigfactor is organised in layers now; see docs/architecture.md)
"""

import importlib.abc
import sys

__all__ = ["MOVED", "MovedModuleFinder", "register"]

#: Old flat module -> its new place.
MOVED = {
    "trigfactor.ring": "trigfactor.core.ring",
    "trigfactor.element": "trigfactor.core.element",
    "trigfactor.cs_form": "trigfactor.core.cs_form",
    "trigfactor.multiple_angle": "trigfactor.core.multiple_angle",
    "trigfactor.half_tangent": "trigfactor.core.half_tangent",
    "trigfactor.parsing": "trigfactor.core.parsing",
    "trigfactor.printing": "trigfactor.core.printing",
    "trigfactor.numeric": "trigfactor.core.numeric",
    "trigfactor.factor": "trigfactor.factoring.factorization (the function is trigfactor.factor)",
    "trigfactor.resultant": "trigfactor.factoring.resultants (the function is trigfactor.resultant)",
    "trigfactor.groebner_pairs": "trigfactor.groebner.buchberger",
    "trigfactor.fglm": "trigfactor.groebner.fglm",
    "trigfactor.idealops": "trigfactor.groebner.ideal_ops",
    "trigfactor.decompose_ops": "trigfactor.groebner.ideal_ops",
    "trigfactor.decompose_blocks": "trigfactor.decompose.blocks",
    "trigfactor.decompose_certify": "trigfactor.decompose.certify",
    "trigfactor.decompose_charts": "trigfactor.decompose.charts",
    "trigfactor.decompose_curves": "trigfactor.decompose.curves",
    "trigfactor.decompose_graphs": "trigfactor.decompose.graphs",
    "trigfactor.decompose_primary": "trigfactor.decompose.primary",
    "trigfactor.decompose_split": "trigfactor.decompose.split",
    "trigfactor.solve": "trigfactor.ideal.solve",
}


class MovedModuleFinder(importlib.abc.MetaPathFinder):
    """A finder that answers only for the names of :data:`MOVED`, with an error.

    It sits at the end of ``sys.meta_path``: every real module is found before it is
    asked, and for any other name it returns ``None`` (not found here).
    """

    def find_spec(self, fullname, path=None, target=None):
        new = MOVED.get(fullname)
        if new is None:
            return None
        raise ImportError(
            f"{fullname} has moved to {new} (trigfactor is organised in layers now; "
            f"see docs/architecture.md)", name=fullname)


def register():
    """Append the finder to ``sys.meta_path`` once (a reload does not add a second)."""
    if not any(isinstance(f, MovedModuleFinder) for f in sys.meta_path):
        sys.meta_path.append(MovedModuleFinder())
