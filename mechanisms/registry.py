"""Registry of linkage plug-ins: built-ins plus the entry-point group ``mechanisms.linkages``.

Plug-ins are loaded lazily (the first time the registry is listed or asked for a name),
validated when registered, and problems are collected instead of raised: a broken
plug-in or a duplicate name is reported by name in :meth:`Registry.problems` and does not
stop the others.

A third-party package declares, in its ``pyproject.toml``::

    [project.entry-points."mechanisms.linkages"]
    my-linkage = "my_package.linkage:MyLinkage"

where ``MyLinkage`` is a :class:`~mechanisms.base.LinkagePlugin` subclass (or instance, or a
zero-argument factory returning one) whose ``name`` is ``my-linkage``.

Examples
--------
>>> reg = Registry(entry_points=())
>>> "eight-link" in reg.names()
True
>>> reg.get("eight-link").parameters
{'a1': 45, 'a2': 75, 'L1': 25}
>>> reg.get("nine-link")
Traceback (most recent call last):
...
mechanisms.errors.PluginError: unknown linkage 'nine-link' (available: eight-link, eight-link-triangular, four-bar, rr-parallelogram, slider-crank)
"""

from __future__ import annotations

import importlib
import re
from dataclasses import dataclass
from importlib.metadata import entry_points as _entry_points

from .base import LinkagePlugin
from .errors import PluginError
from .model import exact_number

__all__ = ["ENTRY_POINT_GROUP", "BUILTINS", "PluginInfo", "Registry", "default_registry",
           "get_linkage", "validate_plugin"]

ENTRY_POINT_GROUP = "mechanisms.linkages"
BUILTINS = {
    "eight-link": "mechanisms.linkages.eight_link:EightLink",
    "eight-link-triangular": "mechanisms.linkages.eight_link_triangular:EightLinkTriangular",
    "four-bar": "mechanisms.linkages.four_bar:FourBar",
    "slider-crank": "mechanisms.linkages.slider_crank:SliderCrank",
    "rr-parallelogram": "mechanisms.linkages.rr_parallelogram:RRParallelogram",
}
_NAME = re.compile(r"^[a-z][a-z0-9]*(-[a-z0-9]+)*$")


@dataclass(frozen=True)
class PluginInfo:
    """One registered plug-in: its name, description, origin and instance."""

    name: str
    description: str
    origin: str
    plugin: LinkagePlugin


def _load_target(spec):
    module, _, attr = spec.partition(":")
    obj = importlib.import_module(module)
    for part in attr.split(".") if attr else []:
        obj = getattr(obj, part)
    return obj


def validate_plugin(obj, origin):
    """Instantiate and check a plug-in object; return the instance.

    Raises
    ------
    PluginError
        Naming ``origin``, when the object is not a usable plug-in.
    """
    if isinstance(obj, type):
        if not issubclass(obj, LinkagePlugin):
            raise PluginError(f"{origin}: {obj.__name__} is not a LinkagePlugin subclass", piece=obj)
        obj = obj()
    elif callable(obj) and not isinstance(obj, LinkagePlugin):
        obj = obj()
    if not isinstance(obj, LinkagePlugin):
        raise PluginError(f"{origin}: expected a LinkagePlugin, got {type(obj).__name__}", piece=obj)
    name = getattr(obj, "name", None)
    if not isinstance(name, str) or not _NAME.match(name):
        raise PluginError(f"{origin}: plug-in name {name!r} must be lower-case words joined by "
                          "'-'", piece=name)
    if not isinstance(getattr(obj, "description", ""), str):
        raise PluginError(f"{origin}: description must be a string", piece=obj)
    params = getattr(obj, "parameters", {})
    if not hasattr(params, "items"):
        raise PluginError(f"{origin}: parameters must be a mapping of defaults", piece=params)
    for key, val in params.items():
        if not isinstance(key, str) or not re.match(r"^[A-Za-z_]\w*$", key):
            raise PluginError(f"{origin}: parameter name {key!r} is not an identifier", piece=key)
        try:
            exact_number(val, f"{origin}: parameter '{key}'")
        except ValueError as exc:
            raise PluginError(str(exc), piece=val) from None
    if type(obj).build is LinkagePlugin.build:
        raise PluginError(f"{origin}: plug-in does not implement build()", piece=obj)
    return obj


def _origin(ep):
    """``entry point NAME = VALUE (from DIST VERSION)`` for messages and ``mechanisms list``."""
    text = f"entry point {ep.name} = {getattr(ep, 'value', '?')}"
    dist = getattr(ep, "dist", None)
    try:
        if dist is not None:
            text += f" (from {dist.metadata['Name']} {dist.version})"
    except Exception:  # pragma: no cover - incomplete metadata
        pass
    return text


class Registry:
    """Linkage plug-ins by name.

    Parameters
    ----------
    builtins : mapping of name -> "module:attribute", optional
    entry_points : iterable, optional
        Entry-point objects (with ``name``, ``value`` and ``load()``); default: the
        installed ones of group :data:`ENTRY_POINT_GROUP`.
    """

    def __init__(self, builtins=None, entry_points=None):
        self._builtins = dict(BUILTINS if builtins is None else builtins)
        self._entry_points = entry_points
        self._plugins = None
        self._problems = {}

    def _load(self):
        if self._plugins is not None:
            return
        self._plugins = {}
        for name, spec in self._builtins.items():
            self._register(name, f"built-in {spec}", lambda spec=spec: _load_target(spec))
        eps = self._entry_points
        if eps is None:
            try:
                eps = _entry_points(group=ENTRY_POINT_GROUP)
            except Exception as exc:  # pragma: no cover - broken metadata
                self._problems["<entry points>"] = f"cannot read entry points: {exc}"
                eps = ()
        for ep in eps:
            self._register(ep.name, _origin(ep), ep.load)

    def _register(self, name, origin, loader):
        try:
            plugin = validate_plugin(loader(), origin)
        except Exception as exc:
            self._problems[name] = f"{origin}: {type(exc).__name__}: {exc}" if not isinstance(
                exc, PluginError) else str(exc)
            return
        if plugin.name != name:
            self._problems[name] = (f"{origin}: registered as '{name}' but the plug-in is named "
                                    f"'{plugin.name}'")
            return
        if name in self._plugins:
            self._problems[f"{name} (duplicate)"] = (
                f"{origin}: duplicate linkage name '{name}', already provided by "
                f"{self._plugins[name].origin}; ignored")
            return
        self._plugins[name] = PluginInfo(name, plugin.description, origin, plugin)

    def names(self):
        """Registered names, sorted."""
        self._load()
        return sorted(self._plugins)

    def infos(self):
        """:class:`PluginInfo` of every registered plug-in, sorted by name."""
        self._load()
        return [self._plugins[n] for n in sorted(self._plugins)]

    def problems(self):
        """``{name: message}`` for plug-ins that failed to load or were rejected."""
        self._load()
        return dict(self._problems)

    def get(self, name):
        """The plug-in instance registered as ``name``.

        Raises
        ------
        PluginError
            If the name is unknown (or its plug-in is broken, with the reason).
        """
        self._load()
        if name in self._plugins:
            return self._plugins[name].plugin
        if name in self._problems:
            raise PluginError(f"linkage '{name}' is unavailable: {self._problems[name]}", piece=name)
        raise PluginError(f"unknown linkage '{name}' (available: {', '.join(self.names())})",
                          piece=name)


_DEFAULT = None


def default_registry():
    """The process-wide registry (built-ins and installed entry points)."""
    global _DEFAULT
    if _DEFAULT is None:
        _DEFAULT = Registry()
    return _DEFAULT


def get_linkage(name):
    """Shortcut: ``default_registry().get(name)``."""
    return default_registry().get(name)
