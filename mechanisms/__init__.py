"""mechanisms: reconfiguration analysis of variable-DOF (kinematotropic) planar linkages.

Modules
-------
model            links, joints, frames, loop-closure equations (:class:`Linkage`)
base             the plug-in protocol (:class:`LinkagePlugin`, :class:`MechanismSystem`)
registry         built-in plug-ins and the ``mechanisms.linkages`` entry-point group
linkages         one module per built-in linkage (``eight_link``)
characteristics  parallelograms, anti-parallelograms, symmetries, inactive joints
numerics         Jacobians, instantaneous DOF, residuals, curve tracing
analysis         :func:`analyze` on top of :mod:`trigfactor` (imported lazily)
report           the report: :class:`Mode`, :class:`Transition`, :class:`Section`, JSON, tables
relations        linear angle relations; exact real solving in the angles they leave free
sampling         real points of a component: rational slices, critical points, samples
modes            per-mode data: characteristics, inactive joints, equations, ids and names
transitions      transition configurations of pairs of modes
plotting         the angle-plane figure, mechanism drawings, the animation
families         parameter sweeps (:func:`sweep`, on Dask) and :func:`classify`
cli              ``mechanisms list`` / ``analyze`` / ``sweep`` / ``classify``

Examples
--------
>>> import mechanisms
>>> system = mechanisms.get_linkage("eight-link").build(a1="40", a2=70, L1=20)
>>> system.parameter_dict
{'a1': 40, 'a2': 70, 'L1': 20}
"""

from .errors import (AnalysisError, LinkageError, MechanismError, NumericsError,
                     ParameterError, PluginError)
from .model import FloatingFrame, GroundFrame, JointSpec, Link, Linkage, LoopConstraints, Slider
from .base import LinkagePlugin, MechanismSystem, system_from_linkage
from .registry import Registry, default_registry, get_linkage

__all__ = [
    "AnalysisError", "LinkageError", "MechanismError", "NumericsError", "ParameterError",
    "PluginError",
    "Link", "Linkage", "GroundFrame", "FloatingFrame", "Slider", "JointSpec", "LoopConstraints",
    "LinkagePlugin", "MechanismSystem", "system_from_linkage",
    "Registry", "default_registry", "get_linkage",
    "analyze", "sweep", "SweepResult", "classify",
]


def __getattr__(name):
    """Lazy access to :func:`mechanisms.analysis.analyze` (it needs the engine) and to
    ``__version__``, the distribution's one version, :data:`trigfactor.__version__`.

    >>> import mechanisms, trigfactor
    >>> mechanisms.__version__ == trigfactor.__version__
    True
    """
    if name == "analyze":
        from .analysis import analyze
        return analyze
    if name in ("sweep", "SweepResult", "classify"):     # parameter families
        from . import families
        return getattr(families, name)
    if name == "__version__":
        from trigfactor import __version__
        return __version__
    raise AttributeError(f"module 'mechanisms' has no attribute {name!r}")
