"""``mechanisms sweep`` and ``mechanisms classify``: their arguments and what they print.

::

    mechanisms sweep eight-link --vary a1=30:60:31 --vary L1=5:40:36 --set a2=75 --out sweep/
    mechanisms sweep --file my.toml --vary b=1:6:51 --out sweep/ --workers 8
    mechanisms sweep eight-link --vary L1=5:40:351 --scheduler tcp://HOST:8786 --out sweep/
    mechanisms sweep ... --finalize          # only sort the stored results by grid index
    mechanisms classify four-bar --vary crank --vary coupler --set ground=4 --set rocker=3
"""

from __future__ import annotations

import json
import os
import sys

from ..errors import ParameterError

__all__ = ["add_parsers", "run_command", "COMMANDS"]

COMMANDS = ("sweep", "classify")


def _common(p):
    p.add_argument("name", nargs="?", help="linkage name, or a .toml/.json description file")
    p.add_argument("--file", metavar="PATH", help="a linkage description file instead")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="fix a parameter (exact numbers: 40, 7/2)")
    p.add_argument("--json", action="store_true", help="print one JSON document on stdout")
    p.add_argument("--out", metavar="DIR", help="output directory")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def add_parsers(sub):
    """Add the ``sweep`` and ``classify`` sub-commands to an argparse sub-parser group."""
    s = sub.add_parser("sweep", help="analyse a linkage over a grid of parameter values")
    _common(s)
    s.add_argument("--vary", action="append", default=[], metavar="NAME=LO:HI:N|V1,V2,...",
                   help="a varied parameter: N equally spaced rationals, or a list")
    s.add_argument("--sample", type=int, metavar="N",
                   help="N random rational points in the box of the --vary ranges")
    s.add_argument("--seed", type=int, default=0, help="seed of --sample (default 0)")
    s.add_argument("--workers", type=int, metavar="N",
                   help="local Dask worker processes (default: the machine's cores)")
    s.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask scheduler")
    s.add_argument("--timeout", type=float, metavar="S", help="seconds per point")
    s.add_argument("--retry-failed", action="store_true", help="rerun failed points")
    s.add_argument("--finalize", action="store_true",
                   help="only sort the stored results by grid index (no analysis)")
    s.add_argument("--yes", action="store_true", help="accept a grid over the size limit")
    c = sub.add_parser("classify", help="exact regions of equal mode structure over "
                                        "parameters")
    _common(c)
    c.add_argument("--vary", action="append", default=[], metavar="NAME",
                   help="a parameter treated as a variable (one or two)")
    c.add_argument("--box", metavar="NAME=LO:HI,...", help="the parameter box")
    c.add_argument("--locate", metavar="NAME=V,...", help="the region of a parameter point")
    c.add_argument("--check", type=int, default=5, metavar="N",
                   help="self-check on an N x N sweep grid of the box (0: none; default 5)")
    c.add_argument("--workers", type=int, metavar="N", help="local processes for the check")
    c.add_argument("--timeout", type=float, metavar="S", help="seconds per analysis")


def _linkage(args):
    from .grid import parse_settings
    if (args.name is None) == (args.file is None):
        raise ParameterError(f"{args.command} needs a linkage NAME or --file PATH (one of "
                             "them, not both)", piece=(args.name, args.file))
    return args.file or args.name, parse_settings(args.set)


def _vary(items):
    from .grid import parse_axis
    out = {}
    for item in items:
        name, values = parse_axis(item)
        if name in out:
            raise ParameterError(f"--vary gives {name!r} twice", piece=name)
        out[name] = values
    return out


def _sweep(args, registry):
    from .runner import need_extra, sweep
    need_extra("distributed", "tqdm", "pandas")
    linkage, settings = _linkage(args)
    vary = _vary(args.vary)
    if args.finalize and not args.out:
        raise ParameterError("--finalize needs --out DIR", piece=None)
    if args.timeout is not None and args.timeout <= 0:
        raise ParameterError(f"--timeout must be positive, not {args.timeout}",
                             piece=args.timeout)
    if args.workers is not None and args.workers < 1:
        raise ParameterError(f"--workers must be at least 1, not {args.workers}",
                             piece=args.workers)
    if args.finalize:
        from .runner import sweep_finalize
        result = sweep_finalize(linkage, vary, settings, out=args.out, sample=args.sample,
                                seed=args.seed, confirm=args.yes, registry=registry)
    else:
        result = sweep(linkage, vary, settings, out=args.out, workers=args.workers,
                       scheduler=args.scheduler, timeout=args.timeout, sample=args.sample,
                       seed=args.seed, retry_failed=args.retry_failed, confirm=args.yes,
                       progress=not args.no_progress, registry=registry)
    if args.out:
        path = os.path.join(args.out, "map.png")
        result.plot(path)
        print(f"mechanisms: wrote {path}", file=sys.stderr)
    summary = result.summary()
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"{summary['points']} points: {summary['computed']} computed, "
              f"{summary['resumed']} resumed, {summary['failed']} failed, "
              f"{summary['invalid']} cannot be assembled")
        for c in summary["classes"]:
            print(f"  {c['count']:6d}  {c['label']}")
    return 0


def _classify(args, registry):
    from .classify import classify_command
    return classify_command(args, registry)


def run_command(args, registry):
    """Run ``sweep`` or ``classify``; returns the exit status."""
    if args.command == "sweep":
        return _sweep(args, registry)
    return _classify(args, registry)
