"""One point of a sweep: an exact analysis in a child process, recorded as a JSON-ready dict.

Dask (and ``concurrent.futures``) cannot stop a running task, so :func:`run_point` runs
the analysis in a child process, forked not from the (multi-threaded) worker but from a
warm single-threaded point server the worker thread starts once
(:mod:`mechanisms.families.zygote`); the server waits at most ``timeout`` seconds for the
child's answer and kills it otherwise (the point is recorded as ``timeout`` and the worker
is free at once).  The child's caches die with it, so a point's result does not depend on
which points the worker analysed before.  Where ``fork`` is missing the analysis runs in
the worker itself (no timeout).

A record (one line of ``results.jsonl``)::

    index, key, linkage, parameters {name: "exact"}, status ("ok" | "timeout" | "error"),
    message, invalid (the linkage cannot be built there), signature, modes (DOFs),
    components, discarded, transitions, transition_dofs, seconds, version

Examples
--------
>>> src = LinkageSource.named("four-bar")
>>> rec = run_point(src, 0, {"ground": "4", "crank": "2", "coupler": "4", "rocker": "2"})
>>> rec["status"], rec["modes"], rec["signature"][-1]
('ok', [1, 1], ['circuits', 2])
>>> run_point(src, 1, {"ground": "9", "crank": "1", "coupler": "1", "rocker": "1"})["invalid"]
True
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from dataclasses import dataclass
from functools import lru_cache

__all__ = ["LinkageSource", "run_point", "signature_of", "package_version", "point_key"]


def package_version():
    """The package's version, ``trigfactor.__version__`` (part of every resume key)."""
    from trigfactor import __version__
    return __version__


@dataclass(frozen=True)
class LinkageSource:
    """What to build at each point, in a form that pickles to any worker.

    ``kind`` is ``"name"`` (a registered plug-in), ``"file"`` (the text of a description
    file, so workers need not see the file) or ``"plugin"`` (a plug-in object).
    """

    kind: str
    name: str
    text: str = ""
    fmt: str = ""
    plugin: object = None

    @classmethod
    def named(cls, name):
        """A registered plug-in by name."""
        return cls("name", name)

    @classmethod
    def from_file(cls, path):
        """A ``.toml``/``.json`` description file, read now (its text travels)."""
        from ..files import load_linkage_file
        plugin = load_linkage_file(path)          # validates it here, with its own errors
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
        return cls("file", plugin.name, text, os.path.splitext(path)[1][1:].lower())

    def load(self):
        """The plug-in (memoised per process)."""
        return _load(self)

    def definition(self):
        """Hash of what defines the linkage (its file's text, or its plug-in and defaults)."""
        if self.kind == "file":
            text = self.text
        else:
            plugin = self.load()
            text = json.dumps({"name": self.name, "class": type(plugin).__module__ + "." +
                               type(plugin).__qualname__,
                               "defaults": {k: str(v) for k, v in plugin.defaults().items()}},
                              sort_keys=True)
        return hashlib.sha256(f"{self.kind}\n{text}".encode()).hexdigest()[:16]


@lru_cache(maxsize=8)
def _load(source):
    if source.kind == "plugin":
        return source.plugin
    if source.kind == "file":
        from ..files import loads
        return loads(source.text, source.fmt, source=f"{source.name}.{source.fmt}")
    from ..registry import default_registry
    return default_registry().get(source.name)


def point_key(definition, parameters, version):
    """Resume key: a hash of the linkage definition, the exact parameters and the version.

    Examples
    --------
    >>> point_key("d", {"a": "1"}, "0.1") == point_key("d", {"a": "1"}, "0.1")
    True
    >>> point_key("d", {"a": "1"}, "0.1") == point_key("d", {"a": "1"}, "0.2")
    False
    """
    text = json.dumps([definition, {k: str(v) for k, v in parameters.items()}, version],
                      sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def signature_of(report):
    """Sorted ``[dof, name, [inactive joints]]`` of the modes, then the real-picture sections.

    The four-bar's ``circuits`` section adds ``["circuits", n]`` (its number of real
    circuits: one algebraic mode may have one or two).
    """
    sig = sorted([m.dof, m.name, sorted(m.inactive_joints)] for m in report.modes)
    for sec in report.sections:
        if sec.key == "circuits":
            sig.append(["circuits", len(sec.data)])
    return sig


def _analyse(source, parameters):
    from ..analysis import analyze
    from ..errors import ParameterError
    plugin = source.load()
    try:
        system = plugin.build(**parameters)
    except ParameterError as exc:
        return {"status": "error", "message": _line(exc), "invalid": True}
    report = analyze(system)
    return {"status": "ok", "message": "", "invalid": False,
            "signature": signature_of(report),
            "modes": sorted((m.dof for m in report.modes), reverse=True),
            "components": report.components, "discarded": len(report.discarded),
            "transitions": len(report.transitions),
            "transition_dofs": [t.instantaneous_dof for t in report.transitions]}


def _line(exc):
    text = str(exc).splitlines()[0] if str(exc) else ""
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _safe(source, parameters):
    try:
        return _analyse(source, parameters)
    except Exception as exc:  # recorded, never raised: one bad point must not stop a sweep
        return {"status": "error", "message": _line(exc), "invalid": False}


@lru_cache(maxsize=1)
def _warm_engine():
    """Run one small analysis (the bare four-bar loop, about 0.2 s) in this process.

    The first analysis in a process pays for imports and first-call set-up (about 0.4 s
    of a 0.6 s 8-link point); the point server pays it once, and every child forked from
    it starts warm.
    """
    from ..analysis import analyze
    from ..base import system_from_linkage
    from ..linkages.four_bar import four_bar_linkage
    try:
        analyze(system_from_linkage(four_bar_linkage(4, 3, 2, 3)))
    except Exception:  # pragma: no cover - only a warm-up: the points report their own errors
        pass
    return True


def run_point(source, index, parameters, timeout=None, key="", version=None, isolate=True):
    """Analyse one parameter point and return its record (never raises for the point).

    Parameters
    ----------
    source : LinkageSource
    index : int
        Position in the grid.
    parameters : dict of str -> str
        Every parameter, exact.
    timeout : float, optional
        Seconds before the analysis is killed (status ``timeout``).
    key, version : str
        Stored with the record (the resume key, the package version).
    isolate : bool
        Run the analysis in a child forked from this thread's point server
        (:mod:`mechanisms.families.zygote`; default, needed for ``timeout``).
    """
    version = version or package_version()
    params = {k: str(v) for k, v in parameters.items()}
    t0 = time.perf_counter()
    if isolate and hasattr(os, "fork"):
        from .zygote import thread_server
        result, problem = thread_server(_warm_engine).run(
            _safe, (source, params), timeout, key=(source.kind, source.name, source.text))
        if result is None:
            result = {"status": "timeout" if problem == "timeout" else "error",
                      "message": (f"no answer within {timeout} s" if problem == "timeout"
                                  else problem), "invalid": False}
    else:
        result = _safe(source, params)
    record = {"index": index, "key": key, "linkage": source.name, "parameters": params,
              "status": result["status"], "message": result.get("message", ""),
              "invalid": result.get("invalid", False),
              "signature": result.get("signature"), "modes": result.get("modes"),
              "components": result.get("components"), "discarded": result.get("discarded"),
              "transitions": result.get("transitions"),
              "transition_dofs": result.get("transition_dofs"),
              "seconds": round(time.perf_counter() - t0, 4), "version": version}
    return record
