"""Parameter sweeps: :func:`sweep` runs one exact analysis per grid point on an executor.

The executor is a Dask ``Client`` (a local cluster of ``workers`` processes with one
thread each by default, or an existing cluster's ``scheduler`` address) or any
``concurrent.futures``-style executor (``submit(fn, *args)`` returning futures).  Points
already stored in the output directory under the same key (linkage definition,
parameters, package version) are not recomputed; ``retry_failed`` reruns the failed ones.

Workers that die: on Dask the scheduler reschedules the point of a dead worker once
(``distributed.scheduler.allowed-failures = 1`` on the local cluster; on an existing
cluster its own setting applies), the nanny replaces the worker, and a point that kills a
second worker is recorded as ``error``.  On a ``concurrent.futures`` executor a future
that fails is resubmitted once, then recorded as ``error``.

Examples
--------
>>> from concurrent.futures import ThreadPoolExecutor
>>> with ThreadPoolExecutor(2) as ex:
...     res = sweep("four-bar", {"crank": "2,3"}, {"coupler": 4, "rocker": 2},
...                 executor=ex, progress=False)
>>> [r["modes"] for r in res.records]
[[1, 1], [1]]
>>> res.signatures()[0]["count"]
1
"""

from __future__ import annotations

import os
import sys
import time
from concurrent.futures import as_completed as cf_as_completed

from ..errors import ParameterError
from .grid import Grid
from .store import ResultStore
from .labels import record_label, signature_text
from .worker import LinkageSource, package_version, point_key, run_point

__all__ = ["sweep", "sweep_finalize", "SweepResult", "need_extra", "source_for"]

_EXTRA = "pip install 'trigfactor[sweep]'"


def need_extra(*modules):
    """Import the optional ``[sweep]`` modules or raise one line saying how to install them."""
    import importlib
    for name in modules:
        try:
            importlib.import_module(name)
        except ImportError:
            raise ParameterError(f"sweeps need the optional package {name.split('.')[0]!r}: "
                                 f"{_EXTRA}", piece=name) from None


def source_for(linkage, registry=None):
    """A :class:`LinkageSource` from a name, a ``.toml``/``.json`` path or a plug-in."""
    if isinstance(linkage, LinkageSource):
        return linkage
    if isinstance(linkage, str):
        if linkage.lower().endswith((".toml", ".json")):
            return LinkageSource.from_file(linkage)
        plugin = (registry or _registry()).get(linkage)   # unknown names fail here
        if registry is not None and registry is not _registry():
            return LinkageSource("plugin", linkage, plugin=plugin)
        return LinkageSource.named(linkage)
    return LinkageSource("plugin", getattr(linkage, "name", "plugin"), plugin=linkage)


def _registry():
    from ..registry import default_registry
    return default_registry()


class SweepResult:
    """Records of a sweep, sorted by grid index.

    Attributes
    ----------
    records : list of dict
    grid : Grid
    directory : str or None
    computed, resumed, failed, invalid : int
        Points analysed in this run, found already stored, not ``ok`` at the end for a
        failure of the computation (an error or a timeout), and not ``ok`` because the
        linkage cannot be assembled there (an answer, not a failure: never retried).
    default : dict
        The plug-in's default parameters (the paper's point for the 8-link).
    """

    def __init__(self, records, grid, directory, computed, resumed, default=None):
        self.records = sorted(records, key=lambda r: r["index"])
        self.grid = grid
        self.directory = directory
        self.computed, self.resumed = computed, resumed
        self.invalid = sum(_is_invalid(r) for r in self.records)
        self.failed = sum(r["status"] != "ok" and not _is_invalid(r) for r in self.records)
        self.default = dict(default or {})

    def signatures(self):
        """``[{"signature", "count", "label"}]`` of the ``ok`` records, most frequent first."""
        counts = {}
        for r in self.records:
            if r["status"] == "ok":
                key = repr(r["signature"])
                counts.setdefault(key, [r["signature"], 0])[1] += 1
        out = [{"signature": s, "count": n, "label": signature_text(s)}
               for s, n in counts.values()]
        return sorted(out, key=lambda d: (-d["count"], d["label"]))

    def summary(self):
        """The ``--json`` document: counts, signatures with an example and parameter ranges."""
        by = {}
        for r in self.records:
            label = record_label(r)
            entry = by.setdefault(label, {"label": label, "signature": r.get("signature"),
                                          "status": r["status"], "count": 0,
                                          "example": r["parameters"], "ranges": {}})
            entry["count"] += 1
            for name in self.grid.names:
                v = _fraction(r["parameters"][name])
                lo, hi = entry["ranges"].get(name, (v, v))
                entry["ranges"][name] = (min(lo, v), max(hi, v))
        classes = []
        for e in sorted(by.values(), key=lambda e: (-e["count"], e["label"])):
            e["ranges"] = {n: [_text(a), _text(b)] for n, (a, b) in e["ranges"].items()}
            classes.append(e)
        return {"points": len(self.grid), "computed": self.computed, "resumed": self.resumed,
                "failed": self.failed, "invalid": self.invalid,
                "signatures": [{"signature": s["signature"], "count": s["count"],
                                "label": s["label"]} for s in self.signatures()],
                "classes": classes, "varied": list(self.grid.names),
                "directory": self.directory}

    def to_dataframe(self):
        """One row per point: the parameters (exact strings), status, label, counts, seconds."""
        need_extra("pandas")
        import pandas as pd
        rows = []
        for r in self.records:
            row = {"index": r["index"], **r["parameters"], "status": r["status"],
                   "signature": record_label(r),
                   "modes": None if r.get("modes") is None else tuple(r["modes"]),
                   "components": r.get("components"), "transitions": r.get("transitions"),
                   "seconds": r.get("seconds"), "message": r.get("message", "")}
            rows.append(row)
        return pd.DataFrame(rows).set_index("index")

    def plot(self, path=None):
        """The region map (two varied parameters) or strip chart (one); saved to ``path``."""
        from .maps import sweep_figure
        return sweep_figure(self, path)


def _fraction(text):
    from fractions import Fraction
    return Fraction(text)


def _text(q):
    return str(q)


def _local_client(workers):
    import dask
    from distributed import Client, LocalCluster
    n = int(workers or os.cpu_count() or 1)
    if n < 1:
        raise ParameterError(f"--workers must be at least 1, not {n}", piece=n)
    # one retry of a point whose worker died (the nanny restarts the worker), then KilledWorker
    with dask.config.set({"distributed.scheduler.allowed-failures": 1,
                          "distributed.worker.daemon": False,
                          "logging.distributed": "error"}):
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                               dashboard_address=":0", silence_logs=40)
        return Client(cluster), cluster


def _remote_client(address, timeout=5):
    from distributed import Client
    try:
        return Client(address, timeout=f"{timeout}s")
    except (OSError, TimeoutError) as exc:
        raise ParameterError(f"cannot reach the Dask scheduler at {address} within {timeout} s "
                             f"({type(exc).__name__})", piece=address) from None
    except ValueError as exc:
        raise ParameterError(f"--scheduler {address}: {str(exc).splitlines()[0]}",
                             piece=address) from None


def _is_dask(executor):
    try:
        from distributed import Client
    except ImportError:
        return False
    return isinstance(executor, Client)


def sweep(linkage, vary, fixed=None, *, out=None, executor=None, workers=None,
          scheduler=None, timeout=None, sample=None, seed=0, retry_failed=False,
          confirm=False, progress=True, on_record=None, registry=None):
    """Analyse a linkage at every point of a grid.

    Parameters
    ----------
    linkage : str or LinkagePlugin
        A registered name, a ``.toml``/``.json`` description file, or a plug-in object.
    vary : dict
        ``{name: "lo:hi:n" | "v1,v2" | [values]}``.
    fixed : dict, optional
        ``{name: value}`` for parameters kept fixed (others keep their defaults).
    out : str, optional
        Output directory (results.jsonl, summary.json, manifest.json; the map is drawn by
        the command line or :meth:`SweepResult.plot`).  Without it nothing is stored.
    executor : dask Client or concurrent.futures.Executor, optional
        Default: a local Dask cluster of ``workers`` processes (or ``scheduler``'s).
    timeout : float, optional
        Seconds per point (the point is recorded ``timeout``).
    sample, seed : int, optional
        ``sample`` random rational points in the box instead of the product grid.
    retry_failed : bool
        Rerun stored points whose status is not ``ok`` (except those that cannot be
        assembled: that answer is final).
    confirm : bool
        Accept grids above :data:`~mechanisms.families.grid.MAX_POINTS`.
    progress : bool
        A tqdm progress bar on stderr.
    on_record : callable, optional
        Called with each record as it is stored.

    Returns
    -------
    SweepResult

    Raises
    ------
    ParameterError
        Bad grid, output directory of another sweep, unreachable scheduler.
    """
    source, defaults, grid, version, store, points, keys = _prepare(
        linkage, vary, fixed, out, sample, seed, confirm, registry)
    stored = store.latest()
    todo, resumed = [], 0
    for k, p in points:
        rec = stored.get(keys[k])
        if rec is not None and (rec.get("status") == "ok" or _is_invalid(rec)
                                or not retry_failed):
            resumed += 1
            continue
        todo.append((k, p))
    own = []
    if todo and executor is None:
        need_extra("distributed")
        if scheduler:
            executor = _remote_client(scheduler)
            own = [executor]
        else:
            client, cluster = _local_client(workers)
            executor, own = client, [client, cluster]
    try:
        _run(executor, source, todo, keys, timeout, version, store, progress, on_record)
    finally:
        for obj in own:
            obj.close()
    return _finish(store, keys, grid, out, len(todo), resumed, defaults)


def _prepare(linkage, vary, fixed, out, sample, seed, confirm, registry):
    source = source_for(linkage, registry)
    defaults = source.load().defaults()
    grid = Grid.build(vary, dict(fixed or {}), defaults, sample=sample, seed=seed,
                      confirm=confirm)
    version = package_version()
    definition = source.definition()
    manifest = {"linkage": source.name, "definition": definition, "grid": grid.digest(),
                "grid_description": grid.describe(), "version": version}
    store = ResultStore(out, manifest)
    points = grid.points()
    keys = {k: point_key(definition, p, version) for k, p in points}
    return source, defaults, grid, version, store, points, keys


def _finish(store, keys, grid, out, computed, resumed, defaults):
    store.finalize()
    wanted = set(keys.values())
    records = [r for r in store.records() if r.get("key") in wanted]
    result = SweepResult(records, grid, out, computed, resumed, defaults)
    store.write_json("summary.json", result.summary())
    return result


def sweep_finalize(linkage, vary, fixed=None, *, out, sample=None, seed=0, confirm=False,
                   registry=None):
    """Sort the stored results of a sweep by grid index (no analysis); its SweepResult."""
    if out is None or not os.path.isdir(out):
        raise ParameterError(f"--finalize: no sweep directory {out!r}", piece=out)
    source, defaults, grid, version, store, points, keys = _prepare(
        linkage, vary, fixed, out, sample, seed, confirm, registry)
    have = set(store.latest())
    return _finish(store, keys, grid, out, 0, sum(k in have for k in keys.values()), defaults)


def _is_invalid(rec):
    """Whether a record says the linkage cannot be built at its point (a final answer)."""
    return rec["status"] != "ok" and bool(rec.get("invalid"))


def _bar(total, progress):
    if not progress:
        return None
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is part of the [sweep] extra
        return None
    return tqdm(total=total, file=sys.stderr, unit="pt", dynamic_ncols=True,
                desc="sweep", smoothing=0.1)


def _run(executor, source, todo, keys, timeout, version, store, progress, on_record):
    if not todo:
        return
    bar = _bar(len(todo), progress)
    failures = 0
    params = {k: {n: str(v) for n, v in p.items()} for k, p in todo}
    dask = _is_dask(executor)

    def submit(k):
        args = (run_point, source, k, params[k], timeout, keys[k], version)
        if dask:
            return executor.submit(*args, pure=False, key=f"point-{keys[k]}-{time.time_ns()}")
        return executor.submit(*args)

    def failed_record(k, exc):
        text = str(exc).splitlines()[0] if str(exc) else ""
        msg = (f"the worker died running this point, twice ({type(exc).__name__})"
               if type(exc).__name__ == "KilledWorker" else f"{type(exc).__name__}: {text}")
        return {"index": k, "key": keys[k], "linkage": source.name, "parameters": params[k],
                "status": "error", "message": msg, "invalid": False, "signature": None,
                "modes": None, "components": None, "discarded": None, "transitions": None,
                "transition_dofs": None, "seconds": None, "version": version}

    futures = {submit(k): k for k, _ in todo}
    retried = set()
    if dask:
        from distributed import as_completed
        pending = as_completed(list(futures))
    else:
        pending = None
    while futures:
        batch = pending if dask else cf_as_completed(list(futures))
        for fut in batch:
            k = futures.pop(fut)
            try:
                rec = fut.result()
            except Exception as exc:
                if not dask and k not in retried:
                    retried.add(k)
                    try:
                        new = submit(k)
                    except Exception:       # a broken pool: record the point instead
                        rec = failed_record(k, exc)
                    else:
                        futures[new] = k
                        continue
                else:
                    rec = failed_record(k, exc)
            store.append(rec)
            failures += rec["status"] != "ok" and not _is_invalid(rec)
            if on_record is not None:
                on_record(rec)
            if bar is not None:
                bar.set_postfix(failed=failures, refresh=False)
                bar.update(1)
            if not dask:
                break           # futures changed (retries): restart as_completed
        if dask:
            break
    if bar is not None:
        bar.close()
