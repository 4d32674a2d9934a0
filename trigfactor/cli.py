"""Command line: ``trigfactor convert|factor|decompose|example``.

Errors of the package become one line on stderr and exit status 2, never a
traceback; ``--json`` prints exactly one JSON document on stdout.  ``factor`` and
``decompose`` take ``--timeout S`` (seconds from the start of the command: past it, one
line naming the step that ran out, exit status 3; a hard limit, see
:mod:`trigfactor.timelimit`) and print progress lines on stderr once a run has taken more
than :data:`PROGRESS_AFTER` seconds (``--progress``: from the start).
"""

from __future__ import annotations

import argparse
import json
import sys

from trigfactor.core.printing import expr_str
from trigfactor.errors import TimeoutExceeded, TrigFactorError
from trigfactor.progress import ProgressPrinter
from trigfactor.timelimit import CommandTimeLimit
from trigfactor.isolation import in_process
from trigfactor.core.ring import TrigRing
from trigfactor.factoring.factorization import factor

__all__ = ["main", "APPENDIX_B_G", "NO_SOLUTIONS", "PROGRESS_AFTER"]

#: Seconds after which ``factor`` and ``decompose`` print their progress lines on stderr
#: (a short run stays quiet; a long one is never silent).
PROGRESS_AFTER = 2.0

#: Eq. (8) of the paper: g(phi_a, psi_a) whose factorization is Appendix B's result.
APPENDIX_B_G = ("72900*cos(phi_a)**4 - 5940*cos(phi_a)**3*cos(psi_a) - 215280*cos(phi_a)**2*cos(psi_a)**2"
                " - 5940*cos(phi_a)*cos(psi_a)**3 + 72900*cos(psi_a)**4 + 63661*cos(phi_a)**2"
                " + 12122*cos(phi_a)*cos(psi_a) + 63661*cos(psi_a)**2 - 57600")


#: What ``decompose`` prints for an inconsistent system (exit status 0: it is an answer).
NO_SOLUTIONS = "no solutions: the equations are inconsistent (1 is in the ideal), even over C"


def _names(text):
    return [x.strip() for x in text.split(",") if x.strip()] if text else []


def _ring(args):
    angles = _names(args.angles)
    if not angles and not _names(args.vars):
        raise TrigFactorError("give the angles with --angles (comma-separated)")
    return TrigRing(angles, _names(args.vars))


def _cmd_convert(args):
    ring = _ring(args)
    p = ring.parse(args.expr, floats=args.floats)
    if args.to == "multiple-angle":
        result = {"form": "multiple-angle", "expr": str(p)}
    elif args.to == "cs":
        result = {"form": "cs", "expr": expr_str(p.to_cs()), "generators": list(ring.cs_names)}
    else:
        h = p.to_half_tangent()
        result = {"form": "half-tangent", "numerator": expr_str(h.numerator),
                  "exponents": h.exponents, "t": list(h.t_names)}
    if args.json:
        return result
    if args.to == "half-tangent":
        den = " * ".join(f"(1 + {t}**2)**{d}" for t, d in zip(result["t"], result["exponents"].values()) if d)
        return f"({result['numerator']}) / ({den or 1})"
    return result["expr"]


def _progress(args):
    printer = ProgressPrinter(quiet_for=0.0 if args.progress else PROGRESS_AFTER)
    return printer, args.limit.noting(printer)


def _cmd_factor(args):
    ring = _ring(args)
    p = ring.parse(args.expr, floats=args.floats)
    printer, say = _progress(args)
    with printer:
        say("factoring")
        f = factor(p, half_angles=not args.full_angles, timeout=args.limit.remaining())
    return f.to_json() if args.json else str(f)


def _cmd_decompose(args):
    ring = _ring(args)
    ideal = ring.ideal([ring.parse(e, floats=args.floats) for e in args.exprs])
    printer, say = _progress(args)
    with printer:
        kw = {"timeout": args.limit.remaining(), "progress": say}
        comps = ideal.primary_decomposition(**kw) if args.primary else ideal.minimal_primes(**kw)
        say(f"{len(comps)} components; writing their generators")
    out = []
    for comp in comps:
        prime = comp[1] if args.primary else comp
        entry = {"dimension": prime.dimension(),
                 "groebner_basis": [expr_str(g.to_cs()) for g in prime.groebner()],
                 "trig_generators": [str(g) for g in prime.trig_generators()]}
        if args.primary:
            entry["primary_groebner_basis"] = [expr_str(g.to_cs()) for g in comp[0].groebner()]
        out.append(entry)
    if args.json:
        doc = {"components": out, "strategy": getattr(comps, "strategy", None)}
        if not out:
            doc["message"] = NO_SOLUTIONS
        return doc
    if not out:
        return NO_SOLUTIONS
    lines = []
    for i, entry in enumerate(out, 1):
        lines.append(f"component {i}: dimension {entry['dimension']}")
        lines += [f"    {g} = 0" for g in entry["trig_generators"]]
    return "\n".join(lines)


def _cmd_example(args):
    ring = TrigRing(["phi_a", "psi_a"])
    g = ring.parse(APPENDIX_B_G)
    f = factor(g)
    if args.json:
        return {"input": str(g), "factorization": f.to_json()}
    lines = ["Appendix B of the 8-link paper: factor g(phi_a, psi_a) of Eq. (8)", "",
             f"g = {g}", "", "g = " + str(f)]
    for i, (h, m) in enumerate(f.factors, 1):
        lines.append(f"  g{i} = {h}")
    return "\n".join(lines)


def build_parser():
    parser = argparse.ArgumentParser(prog="trigfactor", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command")

    def common(p):
        p.add_argument("--angles", default="", help="comma-separated angle names, e.g. phi,psi")
        p.add_argument("--vars", default="", help="comma-separated polynomial variables, e.g. L")
        p.add_argument("--json", action="store_true", help="print one JSON document")
        p.add_argument("--floats", choices=["error", "exact", "decimal"], default="error",
                       help="how to read floating-point numbers (default: refuse them)")

    p = sub.add_parser("convert", help="convert a trig polynomial between representations")
    p.add_argument("expr")
    p.add_argument("--to", choices=["multiple-angle", "cs", "half-tangent"], default="multiple-angle")
    common(p)
    def limits(p):
        p.add_argument("--timeout", type=float, default=None, metavar="S",
                       help="stop after S seconds with a message naming the step that ran out")
        p.add_argument("--progress", action="store_true",
                       help=f"progress lines on stderr from the start (default: after "
                            f"{PROGRESS_AFTER:g} s)")

    p = sub.add_parser("factor", help="factor a trig polynomial exactly over Q")
    p.add_argument("expr")
    p.add_argument("--full-angles", action="store_true", help="group half-angle factors into full-angle ones")
    common(p)
    limits(p)
    p = sub.add_parser("decompose", help="minimal primes (or primary decomposition) of a trig ideal")
    p.add_argument("exprs", nargs="+")
    p.add_argument("--primary", action="store_true", help="primary decomposition instead of minimal primes")
    common(p)
    limits(p)
    p = sub.add_parser("example", help="factor the paper's Appendix B example (the default command)")
    p.add_argument("--json", action="store_true")
    return parser


def main(argv=None):
    """Entry point of the ``trigfactor`` console script.

    ``--timeout`` is a hard limit (:class:`~trigfactor.timelimit.CommandTimeLimit`) when
    the command runs as the program (``argv`` None); ``main([...])`` called from Python
    keeps the library's checks only, so no watchdog can end the caller.
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        args = parser.parse_args(["example"] + (argv if argv is not None else sys.argv[1:]))
    handler = {"convert": _cmd_convert, "factor": _cmd_factor,
               "decompose": _cmd_decompose, "example": _cmd_example}[args.command]
    seconds = getattr(args, "timeout", None)
    try:
        if seconds is not None and not seconds >= 0:
            raise TrigFactorError(f"--timeout must be a number of seconds >= 0, not {seconds:g}")
        # the command's own limit (in_process: no isolated library calls inside it, whose
        # kill would end the computation with another message than the command's)
        with CommandTimeLimit(seconds, f"trigfactor {args.command}: timeout: ",
                              hard=argv is None) as args.limit, in_process():
            result = handler(args)
    except TimeoutExceeded as exc:
        exc.limit = seconds                  # the user's limit, not the part left of it
        print(f"trigfactor {args.command}: timeout: {' '.join(str(exc).split())}",
              file=sys.stderr)
        return 3
    except TrigFactorError as exc:
        msg = " ".join(str(exc).split("\n"))
        if len(msg) > 1000:                    # never repeat a huge input
            msg = f"{msg[:600]} ...({len(msg)} characters)... {msg[-300:]}"
        print(f"trigfactor {args.command}: error: {msg}", file=sys.stderr)
        return 2
    if getattr(args, "json", False):
        print(json.dumps(result, indent=2))
    else:
        print(result)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
