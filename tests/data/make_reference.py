#!/usr/bin/env python3
"""Build the committed reference data of the test suite with Singular (independent of trigfactor).

Run from the repository root (Singular 4.3 on PATH; Macaulay2 optional)::

    python tests/data/make_reference.py            # writes the two JSON files beside this script
    python tests/data/make_reference.py --check    # recompute, compare with the committed files

It writes

``reference_ideals.json``
    A family of trigonometric ideals: the circle relations ``c_k**2 + s_k**2 - 1``
    of 1 to 4 angles, plus structured or random (fixed seed) polynomial equations
    in the ``c_k, s_k`` and in ordinary variables -- the paper's Appendix B ideal,
    products of trig polynomials, non-reduced and embedded components,
    mechanism loop equations.  For each: Singular's ``minAssGTZ``, ``primdecGTZ``,
    ``std`` (degree reverse lex), ``dim`` and ``factorize`` of every generator.
``reference_factor.json``
    Half-tangent-style polynomials (products in ``t_k = tan(theta_k/2)``, including
    half-tangent numerators of trig polynomials) with Singular's ``factorize``.

Only :mod:`trigfactor.backends` (text in and out of Singular) is used here, never
trigfactor's own algebra: the data must stay an independent reference.  Every
ideal is given with its variables in ring order; every ideal in an answer is its
reduced, monic Gröbner basis in ``dp`` on that order (Singular's term order,
leading term first), and lists of components are sorted by (size, text), so a
test compares plain data after computing the same canonical form.  Polynomials
are text as :func:`trigfactor.backends.format_poly` writes it (``**`` powers,
``p/q`` coefficients), parsed by :func:`trigfactor.backends.parse_poly` or by
``sympy.parse_expr`` with the variables in ``local_dict``.

The generator refuses to write when a case takes Singular more than
``--max-seconds`` (2 s) of CPU, so the suite's reference stays fast to rebuild;
when Macaulay2 is installed, every ``minAssGTZ`` answer is also checked against
Macaulay2's ``minimalPrimes``.
"""

import argparse
import json
import random
import sys
import time
from fractions import Fraction
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent.parent))      # run from a checkout without installing

from trigfactor.backends import format_poly, multiply_terms, parse_poly  # noqa: E402
from trigfactor.backends import macaulay2, singular  # noqa: E402
from trigfactor.errors import TimeoutExceeded  # noqa: E402

SEED = 20240613
FORMAT_VERSION = 1
IDEALS_FILE = HERE / "reference_ideals.json"
FACTOR_FILE = HERE / "reference_factor.json"

APPENDIX_B_F = ("72900*ca**4 - 5940*ca**3*cb - 215280*ca**2*cb**2 - 5940*ca*cb**3 + 72900*cb**4"
                " + 63661*ca**2 + 12122*ca*cb + 63661*cb**2 - 57600")


# ------------------------------------------------------------------------ building blocks

def angle_vars(angles):
    """``{"a": ("ca", "sa"), ...}`` for angle names."""
    return {a: (f"c{a}", f"s{a}") for a in angles}


def circle(a):
    return f"c{a}**2 + s{a}**2 - 1"


def case(name, description, angles, polys, extra=(), tags=()):
    """One ideal: circle relations of ``angles`` first, then ``polys``."""
    pairs = angle_vars(angles)
    variables = [v for a in angles for v in pairs[a]] + list(extra)
    return {
        "name": name,
        "description": description,
        "tags": sorted(tags),
        "angles": {a: list(pairs[a]) for a in angles},
        "variables": variables,
        "polys": [circle(a) for a in angles] + list(polys),
    }


def normal(text, variables):
    """Expanded canonical text of a polynomial (so the data holds no unexpanded input)."""
    return format_poly(parse_poly(text, variables), variables)


def random_linear(rng, angles, extra=(), width=2, low=-2, high=2):
    """A random affine form in the (c, s) of at most ``width`` of ``angles`` (and ``extra``).

    Sparse on purpose: dense random forms in three or more angles make ideals whose
    decomposition takes Singular minutes (see shared/PEERS.md), useless as test data.
    """
    chosen = rng.sample(list(angles), min(width, len(angles)))
    names = [v for a in sorted(chosen) for v in (f"c{a}", f"s{a}")] + list(extra)
    while True:
        coeffs = [rng.randint(low, high) for _ in range(len(names) + 1)]
        if any(coeffs[:-1]):
            break
    terms = [f"({c})*{v}" for c, v in zip(coeffs, names) if c]
    return " + ".join(terms + [f"({coeffs[-1]})"])


def random_sparse(rng, variables, degree, nterms, low=-5, high=5):
    """A random polynomial with ``nterms`` monomials of total degree <= ``degree``."""
    monos = set()
    while len(monos) < nterms:
        exps = [0] * len(variables)
        for _ in range(rng.randint(0, degree)):
            exps[rng.randrange(len(variables))] += 1
        monos.add(tuple(exps))
    terms = {}
    for m in sorted(monos):
        c = 0
        while c == 0:
            c = rng.randint(low, high)
        terms[m] = Fraction(c)
    return format_poly(terms, variables)


# ------------------------------------------------------------------------ the ideal family

def ideal_family(rng):
    cases = [
        case("appendix_b_J",
             "The paper's Appendix B ideal J = <f, ca^2+sa^2-1, cb^2+sb^2-1>.",
             "ab", [APPENDIX_B_F], tags={"paper", "irreducible-generator"}),
        case("cos_difference_times_line",
             "(cos a - cos b)*(sin a + 2 cos b - 1) = 0: a product of trig polynomials.",
             "ab", ["(ca - cb)*(sa + 2*cb - 1)"], tags={"product"}),
        case("two_products",
             "(cos a - cos b)*(sin a + 2 cos b - 1) = 0 and (sin a - sin b)*(cos a + cos b) = 0.",
             "ab", ["(ca - cb)*(sa + 2*cb - 1)", "(sa - sb)*(ca + cb)"], tags={"product"}),
        case("sine_difference_squared",
             "(sin a - sin b)**2 = 0: a non-reduced ideal (every component doubled).",
             "ab", ["(sa - sb)**2"], tags={"non-reduced", "product"}),
        case("cos_double_angle_vs_cos",
             "cos 2a = cos b, written 2 ca^2 - 1 - cb.",
             "ab", ["2*ca**2 - 1 - cb"], tags={"multiple-angle"}),
        case("triple_angle_points",
             "cos 3a = 1/2: one prime of degree 6 over Q.",
             "a", ["4*ca**3 - 3*ca - 1/2"], tags={"one-angle", "zero-dimensional"}),
        case("sine_times_half_cos",
             "sin a * (2 cos a - 1) = 0: rational and quadratic points.",
             "a", ["sa*(2*ca - 1)"], tags={"one-angle", "zero-dimensional", "product"}),
        case("double_points",
             "sin a ** 2 = 0: the points a = 0, pi, each with multiplicity 2.",
             "a", ["sa**2"], tags={"one-angle", "non-reduced", "zero-dimensional"}),
        case("tangent_double_point",
             "(cos a - 1)**2 = 0: the circle meets cos a = 1 tangentially (multiplicity 4).",
             "a", ["(ca - 1)**2"], tags={"one-angle", "non-reduced", "zero-dimensional"}),
        case("embedded_points",
             "sin a ** 2 = 0 and sin a * (cos b - 1) = 0: the circles a = 0, pi (reduced: "
             "sin a = 0 wherever cos b != 1) with embedded non-reduced points at b = 0.",
             "ab", ["sa**2", "sa*(cb - 1)"], tags={"embedded", "non-reduced"}),
        case("embedded_line_point",
             "x*(cos a - 1) = 0 and x**2 = 0: the double trig curve x = 0 "
             "with an embedded component at a = 0.",
             "a", ["x*(ca - 1)", "x**2"], extra="x",
             tags={"embedded", "non-reduced", "mixed"}),
        case("parallelogram_fourbar",
             "Four-bar with ground 2, crank 1, coupler 2, rocker 1 (a parallelogram): "
             "loop equations have a parallelogram and an anti-parallelogram mode.",
             "abc", ["ca + 2*cb - cc - 2", "sa + 2*sb - sc"],
             tags={"mechanism", "reconfiguration"}),
        case("rhombus_fourbar",
             "Four-bar with all links 1 (a rhombus): three motion modes.",
             "abc", ["ca + cb - cc - 1", "sa + sb - sc"], tags={"mechanism", "reconfiguration"}),
        case("two_link_arm_on_circle",
             "A two-link arm (lengths 1, 1) whose end point (x, y) lies on the unit circle.",
             "ab", ["x - ca - cb", "y - sa - sb", "x**2 + y**2 - 1"], extra="xy",
             tags={"mechanism", "mixed"}),
        case("tangent_is_sqrt3",
             "x*cos a = sin a with x**2 = 3: tan a = +-sqrt 3.",
             "a", ["x*ca - sa", "x**2 - 3"], extra="x", tags={"mixed", "zero-dimensional"}),
        case("four_angles_chain",
             "cos a = cos b, cos c = cos d, (sin a + sin b)*(sin c - sin d) = 0.",
             "abcd", ["ca - cb", "cc - cd", "(sa + sb)*(sc - sd)"],
             tags={"four-angle", "product"}),
        case("four_angles_points",
             "Each of four angles at a multiple of pi/2 with cos a + cos b = cos c + cos d.",
             "abcd", ["ca*sa", "cb*sb", "cc*sc", "cd*sd", "ca + cb - cc - cd"],
             tags={"four-angle", "zero-dimensional"}),
    ]

    # random families, fixed seed.  Shapes kept sparse: products of dense affine forms in
    # three or four angles, or of forms in two angles and x, take Singular's GTZ minutes.
    for n, angles, width in [(1, "a", 1), (2, "ab", 2), (3, "abc", 2), (4, "abcd", 1)]:
        eqs = [f"({random_linear(rng, angles, width=width)})*"
               f"({random_linear(rng, angles, width=width)})" for _ in range(max(1, n - 1))]
        cases.append(case(f"random_products_{n}", f"Random products of two affine forms "
                          f"(each in at most {width} angle(s)), {n} angle(s), seed {SEED}.",
                          angles, eqs, tags={"random", "product"}))
    for n, angles in enumerate(["a", "ab"], start=1):
        names = [v for a in angles for v in (f"c{a}", f"s{a}")]
        eqs = [random_sparse(rng, names, 2, 4) for _ in range(n)]
        cases.append(case(f"random_quadrics_{n}", f"Random sparse quadrics, {n} angle(s), "
                          f"seed {SEED}.", angles, eqs, tags={"random", "zero-dimensional"}))
    eqs = [f"x*({random_linear(rng, 'a')}) - ({random_linear(rng, 'b')})",
           f"({random_linear(rng, 'ab', width=1)})*({random_linear(rng, 'ab', width=1)})"]
    cases.append(case("random_mixed", f"Random equations in two angles and x, seed {SEED}.",
                      "ab", eqs, extra="x", tags={"random", "mixed", "product"}))
    eqs = [f"({random_linear(rng, 'abc', width=1)})**2", random_linear(rng, "abc")]
    cases.append(case("random_squared_form", f"A squared random affine form (non-reduced), "
                      f"3 angles, seed {SEED}.", "abc", eqs, tags={"random", "non-reduced"}))
    for c in cases:
        c["polys"] = [normal(p, c["variables"]) for p in c["polys"]]
    return cases


# ------------------------------------------------------------------------ half-tangent polynomials

def half_tangent_numerator(text, variables, angles):
    """Numerator of a (c, s) polynomial after c = (1-t^2)/(1+t^2), s = 2t/(1+t^2), per angle.

    ``angles`` maps an angle to its (c, s) names; each angle's t takes the place of its
    (c, s) pair.  The denominator cleared is prod (1+t_k^2)^(d_k), d_k the degree in (c_k, s_k).
    """
    terms = parse_poly(text, variables)
    pairs = list(angles.values())
    index = {v: i for i, v in enumerate(variables)}
    others = [v for v in variables if not any(v in p for p in pairs)]
    out_vars = [f"t{a}" for a in angles] + others
    n = len(out_vars)

    def unit(i, e=1):
        m = [0] * n
        m[i] = e
        return tuple(m)

    degrees = [max(e[index[c]] + e[index[s]] for e in terms) for c, s in pairs]
    result = {}
    for exps, coef in terms.items():
        term = {(0,) * n: coef}
        for k, (c, s) in enumerate(pairs):
            i, j = exps[index[c]], exps[index[s]]
            num_c = {unit(k, 0): Fraction(1), unit(k, 2): Fraction(-1)}
            num_s = {unit(k, 1): Fraction(2)}
            den = {unit(k, 0): Fraction(1), unit(k, 2): Fraction(1)}
            for factor, e in ((num_c, i), (num_s, j), (den, degrees[k] - i - j)):
                for _ in range(e):
                    term = multiply_terms(term, factor)
        for v in others:
            e = exps[index[v]]
            if e:
                term = multiply_terms(term, {unit(out_vars.index(v), e): Fraction(1)})
        for m, c in term.items():
            c = result.get(m, 0) + c
            if c:
                result[m] = c
            else:
                result.pop(m, None)
    return format_poly(result, out_vars), out_vars


def factor_family(rng):
    cases = []
    ab = {"a": ("ca", "sa"), "b": ("cb", "sb")}
    for name, text, description in [
        ("half_tangent_appendix_b", APPENDIX_B_F,
         "Half-tangent numerator of the Appendix B polynomial f."),
        ("half_tangent_cos_difference_times_line", "(ca - cb)*(sa + 2*cb - 1)",
         "Half-tangent numerator of (cos a - cos b)*(sin a + 2 cos b - 1)."),
        ("half_tangent_cos_difference", "ca - cb",
         "Half-tangent numerator of cos a - cos b = 2 (tb^2 - ta^2)/((1+ta^2)(1+tb^2))."),
        ("half_tangent_double_angle", "2*ca**2 - 1 - cb",
         "Half-tangent numerator of cos 2a - cos b."),
        ("half_tangent_sine_squared_difference", "(sa - sb)**2",
         "Half-tangent numerator of (sin a - sin b)**2 (a square)."),
    ]:
        poly, names = half_tangent_numerator(text, ["ca", "sa", "cb", "sb"], ab)
        cases.append({"name": name, "description": description, "variables": names,
                      "poly": poly})

    # random products with repeated factors and rational content, 1-5 variables
    shapes = [(1, 3, 2), (2, 3, 3), (2, 4, 3), (3, 3, 3), (3, 4, 4), (4, 2, 4), (4, 3, 3),
              (5, 2, 4)]
    for k, (nvars, degree, nfactors) in enumerate(shapes, start=1):
        names = [f"t{i}" for i in range(1, nvars + 1)]
        factors, mults = [], []
        for _ in range(nfactors):
            factors.append(random_sparse(rng, names, degree, rng.randint(2, 5)))
            mults.append(rng.choice([1, 1, 1, 2, 3] if nvars < 4 else [1, 1, 2]))
        if rng.random() < 0.5:                      # a half-tangent denominator factor
            t = rng.choice(names)
            factors.append(f"{t}**2 + 1")
            mults.append(1)
        content = Fraction(rng.choice([1, -1, 2, 3, -6]), rng.choice([1, 1, 4, 5]))
        text = f"({content})*" + "*".join(f"({f})**{m}" for f, m in zip(factors, mults))
        poly = normal(text, names)
        cases.append({"name": f"random_product_{k}",
                      "description": f"Content {content} times {len(factors)} random "
                                     f"factors in {nvars} variable(s), seed {SEED}.",
                      "variables": names, "poly": poly,
                      "construction": [[normal(f, names), m] for f, m in zip(factors, mults)]})

    # one benchmark-sized input, like the 5-angle, ~3000-term products of shared/PEERS.md
    names = [f"t{i}" for i in range(1, 6)]
    big = "*".join(f"({random_sparse(rng, names, 3, 5, -3, 3)})" for _ in range(5))
    cases.append({"name": "random_product_large",
                  "description": f"Product of five random sparse cubics (5 terms each) in 5 "
                                 f"variables, seed {SEED}: a benchmark-sized input.",
                  "variables": names, "poly": normal(big, names)})
    return cases


# ------------------------------------------------------------------------ running Singular

class Budget:
    """Collect Singular's own CPU time per case; refuse cases over the limit."""

    def __init__(self, limit):
        self.limit = limit
        self.rows = []

    def run(self, label, operation, *args, **kwargs):
        try:
            result = singular.timed(operation, *args, timeout=max(30.0, 10 * self.limit),
                                    **kwargs)
        except TimeoutExceeded as exc:
            raise SystemExit(f"{label}: Singular {operation}: {exc}; simplify the case") from None
        self.rows.append((label, operation, result.cpu))
        if result.cpu > self.limit:
            raise SystemExit(f"{label}: Singular {operation} took {result.cpu:.2f} s CPU, more "
                             f"than --max-seconds {self.limit}; simplify the case")
        return result.value


def compute_ideal_case(c, budget, check_m2):
    polys, names = c["polys"], c["variables"]
    out = dict(c)
    out["dimension"] = budget.run(c["name"], "dimension", polys, names)
    out["std_dp"] = budget.run(c["name"], "groebner", polys, names, order="dp")
    out["min_ass_gtz"] = budget.run(c["name"], "minimal_primes", polys, names, method="GTZ")
    out["primdec_gtz"] = [{"primary": q, "prime": p} for q, p in
                          budget.run(c["name"], "primary_decomposition", polys, names,
                                     method="GTZ")]
    out["factorize"] = []
    for p in polys:
        const, factors = budget.run(c["name"], "factorize", p, names)
        out["factorize"].append({"poly": p, "constant": const,
                                 "factors": [[f, k] for f, k in factors]})
    # internal consistency: the isolated primes of primdecGTZ are exactly minAssGTZ
    primes = {tuple(pd["prime"]) for pd in out["primdec_gtz"]}
    if not {tuple(p) for p in out["min_ass_gtz"]} <= primes:
        raise SystemExit(f"{c['name']}: minAssGTZ primes missing from primdecGTZ")
    if check_m2:
        m2 = macaulay2.minimal_primes(polys, names, timeout=120)
        if m2 != out["min_ass_gtz"]:
            raise SystemExit(f"{c['name']}: Macaulay2 minimalPrimes disagrees with minAssGTZ:\n"
                             f"{m2}\n{out['min_ass_gtz']}")
    return out


def up_to_sign(factors, names):
    """Factors as a sorted list of (terms with a positive largest-monomial coefficient, k)."""
    out = []
    for f, k in factors:
        terms = parse_poly(f, names)
        if terms[max(terms)] < 0:
            terms = {m: -c for m, c in terms.items()}
        out.append((sorted(terms.items()), k))
    return sorted(out)


def compute_factor_case(c, budget, check_m2):
    const, factors = budget.run(c["name"], "factorize", c["poly"], c["variables"])
    out = dict(c)
    out["terms"] = len(parse_poly(c["poly"], c["variables"]))
    out["constant"] = const
    out["factors"] = [[f, k] for f, k in factors]
    if check_m2:
        m2const, m2factors = macaulay2.factorize(c["poly"], c["variables"], timeout=120)
        # both products were verified exactly; the two systems normalise signs differently
        if up_to_sign(factors, c["variables"]) != up_to_sign(m2factors, c["variables"]):
            raise SystemExit(f"{c['name']}: Macaulay2 factor disagrees with Singular")
    return out


def build(max_seconds, check_m2):
    rng = random.Random(SEED)
    budget = Budget(max_seconds)
    version = singular.version()
    common = {"generator": "tests/data/make_reference.py", "format_version": FORMAT_VERSION,
              "seed": SEED, "singular_version": version,
              "cross_checked_with": f"Macaulay2 {macaulay2.version()}" if check_m2 else None}
    ideals = dict(common)
    ideals["description"] = (
        "Trigonometric ideals (circle relations first) with Singular's minAssGTZ, primdecGTZ, "
        "std (dp), dim and factorize. Ideals in answers are reduced monic dp Groebner bases "
        "on the listed variable order; component lists are sorted by (size, text).")
    ideals["cases"] = [compute_ideal_case(c, budget, check_m2) for c in ideal_family(rng)]
    factors = dict(common)
    factors["description"] = (
        "Half-tangent-style polynomials with Singular's factorize: (constant, [[factor, "
        "multiplicity], ...]), factors primitive over Z in Singular's normalisation and order.")
    factors["cases"] = [compute_factor_case(c, budget, check_m2) for c in factor_family(rng)]
    return ideals, factors, budget


def dumps(data):
    return json.dumps(data, indent=1, ensure_ascii=False) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true",
                        help="recompute and compare with the committed files; write nothing")
    parser.add_argument("--max-seconds", type=float, default=2.0,
                        help="refuse a case whose Singular CPU time exceeds this (default 2)")
    parser.add_argument("--no-m2", action="store_true", help="skip the Macaulay2 cross-check")
    parser.add_argument("--quiet", action="store_true", help="do not print the timing table")
    args = parser.parse_args(argv)
    if not singular.available():
        raise SystemExit("Singular is not installed: apt-get install -y singular")
    start = time.perf_counter()
    ideals, factors, budget = build(args.max_seconds, macaulay2.available() and not args.no_m2)
    if not args.quiet:
        per_case = {}
        for label, op, cpu in budget.rows:
            per_case.setdefault(label, {}).setdefault(op, 0.0)
            per_case[label][op] += cpu
        ops = ["minimal_primes", "primary_decomposition", "groebner", "dimension", "factorize"]
        print(f"{'case':40s}" + "".join(f"{o[:12]:>14s}" for o in ops) + "   (Singular CPU, ms)")
        for label, row in per_case.items():
            print(f"{label:40s}" + "".join(f"{1000 * row[o]:14.0f}" if o in row else f"{'':14s}"
                                            for o in ops))
        print(f"total wall time {time.perf_counter() - start:.1f} s")
    outputs = {IDEALS_FILE: dumps(ideals), FACTOR_FILE: dumps(factors)}
    if args.check:
        def content(text):          # which cross-check ran does not make data stale
            data = json.loads(text)
            data.pop("cross_checked_with", None)
            return data

        stale = [p.name for p, text in outputs.items()
                 if not p.exists() or content(p.read_text(encoding="utf-8")) != content(text)]
        if stale:
            raise SystemExit(f"out of date: {', '.join(stale)}; rerun tests/data/make_reference.py")
        print("reference data up to date")
        return
    for path, text in outputs.items():
        path.write_text(text, encoding="utf-8")
        print(f"wrote {path.relative_to(HERE.parent.parent)} ({len(text) // 1024} KiB)")


if __name__ == "__main__":
    main()
