"""The output directory of a sweep: ``manifest.json`` and ``results.jsonl``.

``manifest.json`` names the linkage (and the hash of its definition) and the grid; a
directory holding another linkage's or another grid's results is refused, never
overwritten.  Records are appended to ``results.jsonl`` one line each, flushed and synced
as they arrive, so a crash loses only the points in flight.  :meth:`ResultStore.finalize`
rewrites the file sorted by grid index, keeping the last record of each point (the file is
replaced atomically).

Examples
--------
>>> import tempfile
>>> d = tempfile.mkdtemp()
>>> st = ResultStore(d, {"linkage": "four-bar", "definition": "x", "grid": "g"})
>>> st.append({"index": 1, "key": "k1", "status": "ok"})
>>> st.append({"index": 0, "key": "k0", "status": "error"})
>>> st.finalize(); [r["index"] for r in st.records()]
[0, 1]
>>> ResultStore(d, {"linkage": "four-bar", "definition": "x", "grid": "other"})
Traceback (most recent call last):
...
mechanisms.errors.ParameterError: ... holds the results of another grid (use another --out, or remove it)
"""

from __future__ import annotations

import json
import os

from ..errors import ParameterError

__all__ = ["ResultStore", "RESULTS", "MANIFEST"]

RESULTS = "results.jsonl"
MANIFEST = "manifest.json"


class ResultStore:
    """Records of one sweep, in memory and (with a directory) on disk.

    Parameters
    ----------
    directory : str or None
        ``None``: records are kept in memory only.
    manifest : dict
        ``linkage``, ``definition`` (hash), ``grid`` (digest) and anything else to store.

    Raises
    ------
    ParameterError
        If the directory is a file, or holds results of another linkage or grid.
    """

    def __init__(self, directory, manifest):
        self.directory = directory
        self.manifest = dict(manifest)
        self._records = []
        if directory is None:
            return
        if os.path.exists(directory) and not os.path.isdir(directory):
            raise ParameterError(f"--out {directory}: exists and is not a directory",
                                 piece=directory)
        mpath = os.path.join(directory, MANIFEST)
        rpath = os.path.join(directory, RESULTS)
        if os.path.exists(mpath):
            try:
                with open(mpath, encoding="utf-8") as fh:
                    old = json.load(fh)
            except (OSError, ValueError) as exc:
                raise ParameterError(f"--out {directory}: unreadable {MANIFEST} ({exc}); "
                                     "use another --out", piece=directory) from None
            for what, field in (("linkage", "linkage"), ("linkage definition", "definition"),
                                ("grid", "grid")):
                if old.get(field) != self.manifest.get(field):
                    raise ParameterError(
                        f"--out {directory}: holds the results of another {what} (use another "
                        "--out, or remove it)", piece=directory)
        elif os.path.exists(rpath):
            raise ParameterError(f"--out {directory}: holds a {RESULTS} without {MANIFEST} "
                                 "(use another --out)", piece=directory)
        os.makedirs(directory, exist_ok=True)
        if not os.path.exists(mpath):
            self._write_atomic(mpath, json.dumps(self.manifest, indent=2) + "\n")
        if os.path.exists(rpath):
            self._records = self._read(rpath)

    @staticmethod
    def _read(path):
        out = []
        with open(path, encoding="utf-8") as fh:
            for line in fh:
                line = line.strip()
                if not line:
                    continue
                try:
                    out.append(json.loads(line))
                except ValueError:      # a line cut by a crash: its point is recomputed
                    continue
        return out

    @staticmethod
    def _write_atomic(path, text):
        tmp = path + ".tmp"
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)

    def path(self, name=RESULTS):
        """Path of a file in the directory."""
        return None if self.directory is None else os.path.join(self.directory, name)

    def records(self):
        """Every stored record, in file order."""
        return list(self._records)

    def latest(self):
        """``{key: record}``: the last record of each point."""
        return {r.get("key"): r for r in self._records}

    def append(self, record):
        """Store a record (appended to the file at once)."""
        self._records.append(record)
        if self.directory is None:
            return
        with open(self.path(), "a", encoding="utf-8") as fh:
            fh.write(json.dumps(record, sort_keys=True) + "\n")
            fh.flush()
            os.fsync(fh.fileno())

    def finalize(self):
        """Keep the last record of each point and sort by grid index (atomic rewrite)."""
        latest = self.latest()
        self._records = sorted(latest.values(), key=lambda r: r.get("index", -1))
        if self.directory is not None:
            self._write_atomic(self.path(), "".join(json.dumps(r, sort_keys=True) + "\n"
                                                     for r in self._records))

    def write_json(self, name, data):
        """Write ``name`` (JSON) in the directory, atomically."""
        if self.directory is not None:
            self._write_atomic(self.path(name), json.dumps(data, indent=2) + "\n")
