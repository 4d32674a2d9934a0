"""Command line: ``mechanisms list``, ``analyze NAME``, ``analyze --file PATH``, ``equations``.

::

    mechanisms list
    mechanisms analyze eight-link [--set a1=40 --set L1=7/2 ...] [--json] [--out DIR [--gif]]
                                  [--plane phi_a,phi_b] [--timeout S]
    mechanisms analyze --file examples/four_bar.toml [--set b=3 ...] [--json] [--out DIR]
    mechanisms equations eight-link|--file F [--set ...] --format singular|macaulay2|sympy|json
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

``analyze --timeout S`` counts S seconds from the start of the command (building, analysis
and figures) and stops within about a second of them, with the one-line error naming the
step; when the limit passes inside one FLINT call, a watchdog prints that line and ends
the process (:mod:`trigfactor.timelimit`; from ``main([...])`` in Python only the
library's checks apply).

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
from .settings import parse_settings

__all__ = ["main", "parse_settings", "with_plane"]


def with_plane(system, text):
    """The system with its plane set to ``"A,B"`` (two of its angles).

    Raises
    ------
    ParameterError
        Naming the piece that is not one of the system's angles.

    Examples
    --------
    >>> from mechanisms.linkages.eight_link import EightLink
    >>> with_plane(EightLink().build(), "phi_a, phi_b").plane
    ('phi_a', 'phi_b')
    >>> with_plane(EightLink().build(), "phi_a,L")
    Traceback (most recent call last):
    ...
    mechanisms.errors.ParameterError: --plane: 'L' is not an angle of eight-link (angles: phi_a, phi_b, psi_a, psi_b)
    """
    from dataclasses import replace
    names = [n.strip() for n in text.split(",")]
    if len(names) != 2 or names[0] == names[1]:
        raise ParameterError(f"--plane expects two different angles A,B, not {text!r}",
                             piece=text)
    for n in names:
        if n not in system.angles:
            raise ParameterError(f"--plane: {n!r} is not an angle of {system.name} (angles: "
                                 f"{', '.join(system.angles)})", piece=n)
    return replace(system, plane=tuple(names))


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
    a.add_argument("--timeout", type=float, default=None, metavar="S",
                   help="stop after S seconds with a message naming the step that ran out")
    a.add_argument("--plane", metavar="A,B",
                   help="the two angles of the plane figure and of the modes' projected "
                        "equations (default: the linkage's own)")
    a.add_argument("--gif", action="store_true",
                   help="with --out: also render the reconfiguration animation (slow)")
    a.add_argument("--no-gif", action="store_true",
                   help="with --out: no animation (the default; kept for old scripts)")
    e = sub.add_parser("equations", help="the loop equations as polynomials, for another "
                                         "computer algebra system")
    e.add_argument("name", nargs="?", help="linkage name, or a .toml/.json description file")
    e.add_argument("--file", metavar="PATH", help="a linkage description file instead")
    e.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a parameter (exact numbers: 40, 7/2)")
    e.add_argument("--format", choices=("singular", "macaulay2", "sympy", "json"),
                   default="singular", help="output format (default: singular)")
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


def _plugin(args, registry):
    """The plug-in named by ``args.name`` or the description file ``args.file``."""
    if (args.name is None) == (args.file is None):
        raise ParameterError(f"{args.command} needs a linkage NAME or --file PATH (one of "
                             "them, not both)", piece=(args.name, args.file))
    path = args.file
    if path is None and args.name.lower().endswith((".toml", ".json")):
        # a description file given where a name goes: what a new user types first
        path, args.name = args.name, None
    if path is not None:
        from .files import load_linkage_file
        args.file = path
        return load_linkage_file(path)
    return registry.get(args.name)


def _equations(args, registry):
    from .equations import render
    system = _plugin(args, registry).build(**parse_settings(args.set))
    print(render(system, args.format))
    return 0


def _analyze(args, registry):
    from trigfactor import CommandTimeLimit, TimeoutExceeded
    if args.timeout is not None and not args.timeout >= 0:
        raise ParameterError(f"--timeout must be a number of seconds >= 0, not {args.timeout:g}",
                             piece=args.timeout)
    # the limit counts from here, building and figures included; a hard one when the
    # command runs as the program (see trigfactor.timelimit)
    with CommandTimeLimit(args.timeout, "mechanisms: error: ", hard=args.hard_limit) as limit:
        try:
            report, say = _analyze_within(args, registry, limit)
        except TimeoutExceeded as exc:
            exc.limit = args.timeout            # the user's limit, not the part left of it
            raise
    if args.json:
        print(report.to_json())
    else:
        print(report.text())
    say(f"done in {report.timings.get('total', 0):.2f}s (analysis)")
    return 0


def _analyze_within(args, registry, limit):
    from trigfactor import in_process

    from .analysis import analyze
    printer = _progress(time.perf_counter())
    say = limit.noting(printer)
    plugin = _plugin(args, registry)
    settings = parse_settings(args.set)
    if args.out:
        _check_out(args.out)
    say(f"building {args.name or args.file}")
    system = plugin.build(**settings)
    if args.plane:
        system = with_plane(system, args.plane)
    # the command's own hard limit governs (CommandTimeLimit): the analysis in the process
    with printer, in_process():
        report = analyze(system, progress=say, timeout=limit.remaining())
    if args.out:
        from .figures import write_figures
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, "report.json"), "w") as fh:
            fh.write(report.to_json() + "\n")
        with open(os.path.join(args.out, "tables.txt"), "w") as fh:
            fh.write(report.text() + "\n")
        gif = args.gif and not args.no_gif
        for path in write_figures(report, args.out, gif=gif, progress=say):
            say(f"wrote {path}")
    return report, printer


def main(argv=None, registry=None):
    """Entry point of the ``mechanisms`` command; returns the exit status."""
    from .registry import default_registry
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    registry = registry or default_registry()
    args.hard_limit = argv is None      # main([...]) from Python: no watchdog ends the caller
    try:
        if args.command == "list":
            return _list(registry)
        if args.command in ("sweep", "classify"):
            from .families.commands import run_command
            return run_command(args, registry)
        if args.command == "equations":
            return _equations(args, registry)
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
