"""Shared test helpers: Hypothesis strategies for random trig polynomials and a Singular fixture.

Strategies
----------
``rings(...)``
    A :class:`~trigfactor.TrigRing` with 1-4 angles, optionally ordinary
    variables and finer angle units (``denominators``).
``trig_exprs(ring, ...)``
    A random *sympy* expression that is a trig polynomial of ``ring``: sums of
    rational multiples of products of powers of ``cos``/``sin`` of integer
    combinations of the angle units and of powers of the variables.  Tests
    compare trigfactor against sympy's own reading of these expressions.
``fourier_polys(ring, ...)``
    A random element built from multiple-angle terms (fast, higher degrees).
``parity_polys(ring, parity, ...)``
    A random element of ``ring`` whose frequency vectors are all congruent to
    ``parity`` mod 2: in a half-angle ring, a "pure" half-angle polynomial such
    as ``sin(x/2 - y/2)``, whose square and whose products with others of the
    same parity lie in the full-angle ring.

Fixtures
--------
``singular``
    Session-scoped: an object with ``factorize(poly, variables)`` returning
    ``(constant, [(factor, multiplicity), ...])`` as text.  It is
    :mod:`trigfactor.backends.singular` when that module imports and answers a
    self-test, otherwise a small local subprocess helper; tests using it are
    skipped, with the reason, when Singular is not installed.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from fractions import Fraction

import pytest
import sympy
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

from trigfactor import TrigRing

settings.register_profile(
    "trigfactor", deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
# CI: the same examples on every run (derandomized, a fixed number, no example
# database), so that a red or green CI run means the same thing on a fast and on a
# slow machine; there is no deadline, since a timing says nothing about correctness.
settings.register_profile(
    "ci", parent=settings.get_profile("trigfactor"), derandomize=True, max_examples=100,
    database=None, print_blob=True)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE")
                      or ("ci" if os.environ.get("CI", "").lower() in ("1", "true", "yes") else "trigfactor"))

ANGLES = ("phi", "psi", "theta", "chi")
VARIABLES = ("L", "a")


# ----------------------------------------------------------------------------- strategies

@st.composite
def rings(draw, min_angles=1, max_angles=4, max_variables=2, denominators=False):
    """A ring with ``min_angles..max_angles`` angles and up to ``max_variables`` variables."""
    n = draw(st.integers(min_angles, max_angles))
    nv = draw(st.integers(0, max_variables))
    dens = None
    if denominators:
        dens = tuple(draw(st.sampled_from((1, 1, 2, 3))) for _ in range(n))
    return TrigRing(ANGLES[:n], VARIABLES[:nv], denominators=dens)


def rationals(max_num=12, max_den=4, nonzero=False):
    """Small exact rationals as sympy Rationals."""
    out = st.builds(sympy.Rational, st.integers(-max_num, max_num), st.integers(1, max_den))
    return out.filter(lambda q: q != 0) if nonzero else out


def angle_argument(ring, m):
    """sympy expression of ``sum m_k * angle_k / den_k``."""
    return sympy.Add(*[sympy.Rational(mk, dk) * sympy.Symbol(a)
                       for mk, dk, a in zip(m, ring.denominators, ring.angles)])


@st.composite
def trig_exprs(draw, ring, max_terms=4, max_freq=2, max_factors=2, max_power=2, max_vdeg=2):
    """A random sympy expression that is a trig polynomial of ``ring`` (see the module docstring)."""
    n = ring.nangles
    terms = []
    for _ in range(draw(st.integers(0, max_terms))):
        coef = draw(rationals(nonzero=True))
        factors = [coef]
        for _ in range(draw(st.integers(0, max_factors))):
            m = draw(st.lists(st.integers(-max_freq, max_freq), min_size=n, max_size=n))
            func = draw(st.sampled_from((sympy.cos, sympy.sin)))
            power = draw(st.integers(1, max_power))
            factors.append(func(angle_argument(ring, m)) ** power)
        for v in ring.variables:
            k = draw(st.integers(0, max_vdeg))
            if k:
                factors.append(sympy.Symbol(v) ** k)
        terms.append(sympy.Mul(*factors))
    return sympy.Add(*terms)


@st.composite
def fourier_polys(draw, ring, max_terms=4, max_freq=2, max_vdeg=1, nonzero=False, coef_max=9):
    """A random element of ``ring`` from ``{(m, "cos"|"sin"): coefficient}`` terms."""
    n = ring.nangles
    terms = {}
    count = draw(st.integers(1 if nonzero else 0, max_terms))
    for _ in range(count):
        m = tuple(draw(st.lists(st.integers(-max_freq, max_freq), min_size=n, max_size=n)))
        kind = draw(st.sampled_from(("cos", "sin")))
        coef = draw(st.integers(-coef_max, coef_max).filter(bool))
        if ring.variables and max_vdeg:
            v = draw(st.sampled_from(ring.variables))
            coef = ring.var(v) ** draw(st.integers(0, max_vdeg)) * coef
        terms[(m, kind)] = coef
    p = ring.from_fourier(terms) if terms else ring.zero()
    if nonzero and p.is_zero:
        p = ring.one()
    return p


@st.composite
def parity_polys(draw, ring, parity, max_terms=3, max_freq=2, coef_max=5):
    """A nonzero element of ``ring`` whose frequency vectors are all ``parity`` mod 2."""
    n = ring.nangles
    terms = {}
    for _ in range(draw(st.integers(1, max_terms))):
        m = tuple(2 * draw(st.integers(-max_freq, max_freq)) + parity[k] for k in range(n))
        kind = draw(st.sampled_from(("cos", "sin")))
        terms[(m, kind)] = draw(st.integers(-coef_max, coef_max).filter(bool))
    p = ring.from_fourier(terms)
    if p.is_zero:
        p = ring.from_fourier({(tuple(parity), "cos"): 1})
    return p


# ----------------------------------------------------------------------------- Singular

class LocalSingular:
    """Minimal Singular ``factorize`` through a subprocess (fallback for the backend module)."""

    def __init__(self, program):
        self.program = program

    def factorize(self, poly, variables):
        names = [f"x({i + 1})" for i in range(len(variables))]
        syms = [sympy.Symbol(v) for v in variables]
        expr = sympy.sympify(str(poly), locals=dict(zip(variables, syms)))
        parts = []
        for monom, coef in sympy.Poly(expr, *syms, domain="QQ").terms():
            factors = [f"({sympy.Rational(coef)})"]
            factors += [f"{x}^{k}" for x, k in zip(names, monom) if k]
            parts.append("*".join(factors))
        text = " + ".join(parts) or "0"
        script = (f"ring r = 0, (x(1..{len(names)})), dp; short = 0;\n"
                  f"poly f = {text};\nlist F = factorize(f);\n"
                  'print("@@CONST " + string(F[1][1]));\n'
                  'int i; for (i = 2; i <= ncols(F[1]); i++) '
                  '{ print("@@FACTOR " + string(F[2][i]) + " " + string(F[1][i])); }\nquit;\n')
        # (a fixed seed, as in trigfactor.backends.singular: the same path every run)
        out = subprocess.run([self.program, "-q", "--no-rc", "--no-warn", "--random=1"],
                             input=script, capture_output=True, text=True, timeout=120).stdout
        back = {f"x({i + 1})": v for i, v in enumerate(variables)}

        def rename(s):
            return re.sub(r"x\((\d+)\)", lambda m: back[m.group(0)], s).replace("^", "**")
        const, factors = None, []
        for line in out.splitlines():
            if line.startswith("@@CONST "):
                const = rename(line[8:].strip())
            elif line.startswith("@@FACTOR "):
                mult, _, text = line[9:].partition(" ")
                factors.append((rename(text.strip()), int(mult)))
        if const is None:
            raise RuntimeError(f"Singular gave no answer: {out[-300:]!r}")
        return const, factors


def _working_backend():
    try:
        from trigfactor.backends import singular as backend
    except Exception:  # the backend is written by another engineer; fall back quietly
        return None
    try:
        if not backend.available():
            return None
        const, factors = backend.factorize("x**2 - y**2", ["x", "y"])
        if abs(Fraction(const)) != 1 or sorted(k for _, k in factors) != [1, 1]:
            return None
    except Exception:
        return None
    return backend


@pytest.fixture(scope="session")
def singular():
    """Singular's ``factorize`` (backend module or local helper); skip when Singular is absent."""
    backend = _working_backend()
    if backend is not None:
        return backend
    program = shutil.which("Singular")
    if program is None:
        pytest.skip("Singular is not installed (Debian: apt-get install -y singular); "
                    "cross-checks against Singular's factorize are skipped")
    return LocalSingular(program)
