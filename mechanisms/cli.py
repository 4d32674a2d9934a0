"""Command line: ``mechanisms list``, ``mechanisms analyze NAME`` and ``analyze --file PATH``.

::

    mechanisms list
    mechanisms analyze eight-link [--set a1=40 --set L1=7/2 ...] [--json] [--out DIR]
    mechanisms analyze --file examples/four_bar.toml [--set b=3 ...] [--json] [--out DIR]
    mechanisms sweep NAME --vary a1=30:60:31 [--set a2=75] [--out DIR] [--workers N] ...
    mechanisms classify NAME --vary a1 --vary L1 [--set a2=75] [--box ...] [--out DIR]

``sweep`` and ``classify`` live in :mod:`mechanisms.families` (``sweep`` needs the
optional ``[sweep]`` extra).

``--file`` reads a linkage description (``.toml`` or ``.json``, see
:mod:`mechanisms.files`) instead of a registered plug-in; a NAME ending in ``.toml`` or
``.json`` is taken for such a file (``mechanisms analyze examples/four_bar.toml``).

``--json`` prints exactly one JSON document on stdout; progress goes to stderr; errors are
one line on stderr with exit status 1 (2 for usage errors), never a traceback (set
``MECHANISMS_DEBUG=1`` to see one).

Examples
--------
>>> main(["list"])  # doctest: +ELLIPSIS, +NORMALIZE_WHITESPACE
eight-link  8-link variable-DOF planar mechanism ...
0
>>> main(["analyze", "eight-link", "--set", "a1"])  # message on stderr
1
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time

from .errors import ParameterError

__all__ = ["main", "parse_settings"]


def parse_settings(items):
    """``["a1=40", "L1=7/2"]`` -> ``{"a1": "40", "L1": "7/2"}``.

    Raises
    ------
    ParameterError
        For an item without ``=`` or a name given twice.

    Examples
    --------
    >>> parse_settings(["a1=40", "L1 = 7/2"])
    {'a1': '40', 'L1': '7/2'}
    """
    out = {}
    for item in items or ():
        key, sep, value = item.partition("=")
        key, value = key.strip(), value.strip()
        if not sep or not key or not value:
            raise ParameterError(f"--set expects key=value, not {item!r}", piece=item)
        if key in out:
            raise ParameterError(f"--set gives {key!r} twice", piece=key)
        out[key] = value
    return out


def _parser():
    p = argparse.ArgumentParser(prog="mechanisms",
                                description="Reconfiguration analysis of variable-DOF planar "
                                            "linkages.")
    sub = p.add_subparsers(dest="command", required=True)
    sub.add_parser("list", help="list the available linkages")
    a = sub.add_parser("analyze", help="motion modes and transitions of a linkage")
    a.add_argument("name", nargs="?", help="linkage name (see 'mechanisms list'), or a "
                   ".toml/.json description file")
    a.add_argument("--file", metavar="PATH",
                   help="analyse a linkage description file (.toml or .json) instead")
    a.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a parameter (exact numbers: 40, 7/2)")
    a.add_argument("--json", action="store_true", help="print one JSON document on stdout")
    a.add_argument("--out", metavar="DIR", help="write report.json, tables.txt and figures here")
    a.add_argument("--no-gif", action="store_true", help="with --out: skip the animation")
    a.add_argument("--timeout", type=float, default=None, metavar="S",
                   help="stop after S seconds with a message naming the step that ran out")
    from .families.commands import add_parsers     # sweep, classify
    add_parsers(sub)
    return p


def _check_out(out):
    """Refuse an ``--out`` directory that cannot be written, before the analysis runs."""
    if os.path.exists(out) and not os.path.isdir(out):
        raise ParameterError(f"--out {out}: exists and is not a directory", piece=out)
    try:
        os.makedirs(out, exist_ok=True)
        with tempfile.TemporaryFile(dir=out):
            pass
    except OSError as exc:
        raise ParameterError(f"--out {out}: cannot write there ({exc.strerror or exc})",
                             piece=out) from None


def _progress(start):
    """Progress lines on stderr from ``start``, and a ``still working`` line when a step
    runs more than 5 s without one (trigfactor's printer: one format for both commands)."""
    from trigfactor import ProgressPrinter
    say = ProgressPrinter(sys.stderr, quiet_for=0.0)
    say.start = start
    return say


def _list(registry):
    infos = registry.infos()
    width = max([len(i.name) for i in infos] + [4])
    for info in infos:
        where = "" if info.origin.startswith("built-in") else f"  [installed: {info.origin}]"
        print(f"{info.name.ljust(width)}  {info.description}{where}")
    for name, msg in registry.problems().items():
        print(f"mechanisms: warning: plug-in {name} unavailable: {msg}", file=sys.stderr)
    return 0


def _analyze(args, registry):
    from .analysis import analyze
    say = _progress(time.perf_counter())
    if (args.name is None) == (args.file is None):
        raise ParameterError("analyze needs a linkage NAME or --file PATH (one of them, not "
                             "both)", piece=(args.name, args.file))
    path = args.file
    if path is None and args.name.lower().endswith((".toml", ".json")):
        # a description file given where a name goes: what a new user types first
        path, args.name = args.name, None
    if path is not None:
        from .files import load_linkage_file
        plugin = load_linkage_file(path)
        args.file = path
    else:
        plugin = registry.get(args.name)
    settings = parse_settings(args.set)
    if args.out:
        _check_out(args.out)
    say(f"building {args.name or args.file}")
    system = plugin.build(**settings)
    if args.timeout is not None and not args.timeout >= 0:
        raise ParameterError(f"--timeout must be a number of seconds >= 0, not {args.timeout:g}",
                             piece=args.timeout)
    with say:
        report = analyze(system, progress=say, timeout=args.timeout)
    if args.out:
        from .plotting import write_figures
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, "report.json"), "w") as fh:
            fh.write(report.to_json() + "\n")
        with open(os.path.join(args.out, "tables.txt"), "w") as fh:
            fh.write(report.text() + "\n")
        for path in write_figures(report, args.out, gif=not args.no_gif, progress=say):
            say(f"wrote {path}")
    if args.json:
        print(report.to_json())
    else:
        print(report.text())
    say(f"done in {report.timings.get('total', 0):.2f}s (analysis)")
    return 0


def main(argv=None, registry=None):
    """Entry point of the ``mechanisms`` command; returns the exit status."""
    from .registry import default_registry
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    registry = registry or default_registry()
    try:
        if args.command == "list":
            return _list(registry)
        if args.command in ("sweep", "classify"):
            from .families.commands import run_command
            return run_command(args, registry)
        return _analyze(args, registry)
    except Exception as exc:  # one line, no traceback, unless debugging
        if os.environ.get("MECHANISMS_DEBUG"):
            raise
        kind = "" if isinstance(exc, ValueError) else f"internal error ({type(exc).__name__}): "
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        if len(msg) > 1000:                    # never repeat a huge input
            msg = f"{msg[:600]} ...({len(msg)} characters)... {msg[-300:]}"
        print(f"mechanisms: error: {kind}{msg}", file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
