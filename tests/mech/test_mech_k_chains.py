"""k parallelogram chains between A and B (plug-in ``k-chains``).

* ``k = 2`` is the paper's 8-link: the report (modes, transitions, names, samples) is
  exactly ``eight-link``'s, and with triangular links exactly ``eight-link-triangular``'s.
* ``k = 3``: the components are Singular's ``minAssGTZ`` components (count, dimensions and
  ideals, compared in the trig ring); the mode structure derived by hand (one ``k``-DOF
  mode with every chain a parallelogram, ``4**(k-1)`` one-DOF modes with every chain an
  anti-parallelogram, one for each way of placing chains 2..k relative to chain 1).
* completeness independent of the engine: at values of ``L`` every real solution of the
  loop equations, found numerically chain by chain (Newton from a grid: the chains share
  only ``L``), lies on a reported mode.
"""

import itertools
import json
import math

import numpy as np
import pytest
import sympy as sp

from mechanisms.analysis import analyze
from mechanisms.linkages.eight_link import EightLink
from mechanisms.linkages.eight_link_triangular import EightLinkTriangular
from mechanisms.linkages.k_chains import KChains, chain_coordinates
from mechanisms.errors import ParameterError

trigfactor = pytest.importorskip("trigfactor")


def _without_identity(report):
    data = json.loads(report.to_json())
    for key in ("mechanism", "parameters", "timings"):
        data.pop(key)
    return data


@pytest.fixture(scope="module")
def three_chains():
    return analyze(KChains().build(k=3))


def test_two_chains_are_the_eight_link():
    ours, paper = analyze(KChains().build(k=2)), analyze(EightLink().build())
    assert ours.system.equations == paper.system.equations
    assert _without_identity(ours) == _without_identity(paper)
    assert [m.name for m in ours.modes] == ["double parallelogram", "kite", "planar 4R",
                                            "parallelogram", "isosceles trapezium"]


def test_two_triangular_chains_are_the_triangular_eight_link():
    p = dict(cos_alpha="3/5", sin_alpha="4/5")
    ours = KChains().build(k=2, **p)
    theirs = EightLinkTriangular().build()
    assert ours.equations == theirs.equations and ours.points == theirs.points
    assert [j.name for j in ours.joints] == [j.name for j in theirs.joints]


def test_bad_parameters_are_named():
    for bad, word in ((dict(k=1), "k"), (dict(k="5/2"), "k"), (dict(a1=0), "a1"),
                      (dict(a1=75), "a1 != a2"), (dict(cos_alpha="1/2"), "cos_alpha")):
        with pytest.raises(ParameterError, match=word):
            KChains().build(**bad)


def test_three_chains_mode_structure(three_chains):
    modes = three_chains.modes
    names = [m.name for m in modes]
    assert len(set(names)) == len(names) == 1 + 4 ** 2
    assert sorted(m.dof for m in modes) == [1] * 16 + [3]
    (top,) = [m for m in modes if m.dof == 3]
    assert set(top.characteristics["chains"].values()) == {"parallelogram"}
    for m in modes:
        if m.dof == 1:
            assert set(m.characteristics["chains"].values()) == {"anti-parallelogram"}
    # the placements of chains 2 and 3 relative to chain 1: all 16 pairs of the four
    words = ("=", " kite ", " turn ", " trap ")
    placed = {tuple(next(w for w in words if f"{j}{w}1" in m.name) for j in (2, 3))
              for m in modes if m.dof == 1}
    assert placed == set(itertools.product(words, repeat=2))
    # coincident chains: their joints at A and B are inactive
    for m in modes:
        if "2=1" in m.name:
            assert {"A:AA2", "B:BB2"} <= set(m.inactive_joints), m.name


@pytest.fixture(scope="module")
def singular():
    from trigfactor.backends import singular
    if not singular.available():
        pytest.skip("Singular is not installed: the cross-check needs it on PATH "
                    "(on Debian: apt-get install -y singular)")
    return singular


def test_three_chains_against_singular(singular, three_chains):
    report = three_chains
    system = report.system
    R = trigfactor.TrigRing(list(system.angles), variables=list(system.variables))
    names = list(R.generator_names)
    polys = [R.parse(str(e)).to_cs_text() for e in system.equations]
    polys += [f"{c}**2 + {s}**2 - 1" for c, s in R.cs_pairs]
    # Singular's order: L first, the chains' variables reversed (about 4 s; in the ring's
    # own order, or with L first and the rest as they are, minAssGTZ runs past 60 s)
    theirs = singular.minimal_primes(polys, names[::-1], method="GTZ", timeout=120)
    ours = [m.ideal for m in report.modes] + [R.ideal(d["generators"]) for d in report.discarded]
    assert report.components == len(ours) == len(theirs) == 18
    matched = set()
    for gens in theirs:
        ideal = R.ideal([R.from_cs(g) for g in gens])
        hits = [k for k, P in enumerate(ours) if P == ideal]
        assert len(hits) == 1 and hits[0] not in matched, gens
        matched.add(hits[0])


def _chain_solutions(a1, a2, L1, L, grid=16):
    """Real solutions ``(x_a, x_b)`` of one chain's two equations at ``L`` (Newton, a grid)."""
    def F(v):
        x, y = v
        return np.array([a * math.cos(x + y) + L * (math.cos(x) + math.cos(y))
                         + (L * L - L1 * L1) / (2 * a) + a for a in (a1, a2)])

    def J(v):
        x, y = v
        return np.array([[-a * math.sin(x + y) - L * math.sin(x), -a * math.sin(x + y)
                          - L * math.sin(y)] for a in (a1, a2)])

    found = []
    for x0, y0 in itertools.product(np.linspace(-math.pi, math.pi, grid, endpoint=False),
                                    repeat=2):
        v = np.array([x0, y0]) + 0.01
        for _ in range(60):
            try:
                step = np.linalg.solve(J(v), -F(v))
            except np.linalg.LinAlgError:
                break
            v = v + step
            if np.linalg.norm(step) < 1e-13:
                break
        if np.max(np.abs(F(v))) < 1e-9:
            w = np.mod(v + math.pi, 2 * math.pi) - math.pi
            if all(np.max(np.abs(np.angle(np.exp(1j * (w - u))))) > 1e-6 for u in found):
                found.append(w)
    return found


@pytest.mark.parametrize("L", [40, 60, 95])
def test_every_real_configuration_lies_on_a_mode(three_chains, L):
    a1, a2, L1 = 45, 75, 25
    per_chain = _chain_solutions(a1, a2, L1, L)
    assert per_chain, L
    modes = [[sp.lambdify([sp.Symbol(n) for n in chain_coordinates(3)], g.to_sympy())
              for g in m.ideal.trig_generators()] for m in three_chains.modes]
    for combo in itertools.product(per_chain, repeat=3):
        x = [float(v) for pair in combo for v in pair] + [float(L)]
        on = [k for k, gens in enumerate(modes) if max(abs(g(*x)) for g in gens) < 1e-6]
        assert on, (L, x)


def test_panels_separate_every_pair_of_modes(three_chains, tmp_path):
    from mechanisms.panels import choose_planes, groups_on, panels_figure
    from mechanisms.plotting import mode_curves, mode_style
    system = three_chains.system
    curves = mode_curves(three_chains, step=0.12)    # coarse: enough to tell curves apart
    assert len([m for m, b in curves.items() if b]) == 16
    # one plane of two angles sees one placement: four curves for sixteen modes
    assert sorted(map(len, groups_on(system, curves, system.plane))) == [4, 4, 4, 4]
    planes, alike = choose_planes(system, curves)
    assert not alike and len(planes) == 2
    for a, b in itertools.combinations(sorted(curves), 2):
        assert any(not any({a, b} <= set(g) for g in groups_on(system, curves, p))
                   for p in planes), (a, b)
    panels_figure(three_chains, planes, str(tmp_path / "plane.png"), curves=curves)
    assert (tmp_path / "plane.png").stat().st_size > 10000
    assert len({mode_style(i) for i in range(1, 76)}) == 75


def test_cli_plane_option(capsys):
    from mechanisms.cli import main
    assert main(["analyze", "eight-link", "--plane", "phi_a,phi_b", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    kite = next(m for m in data["modes"] if m["name"] == "kite")
    assert all("psi" not in e for e in kite["equations"]), kite["equations"]
    assert main(["analyze", "eight-link", "--plane", "phi_a,L"]) == 1
    assert "'L' is not an angle" in capsys.readouterr().err


def test_three_chain_samples_are_generic(three_chains):
    system = three_chains.system
    for m in three_chains.modes:
        sv = np.linalg.svd(system.jacobian(system.vector(m.sample)), compute_uv=False)
        assert len(system.coordinates) - int(np.sum(sv > 1e-8 * sv[0])) == m.dof, m.name


REFERENCE = json.loads((__import__("pathlib").Path(__file__).resolve().parents[1] / "data"
                        / "k_chains_reference.json").read_text())


def test_counts_against_the_singular_reference(three_chains):
    """Singular's counts (benchmarks/k_chains_reference.py) against ours and the derivation.

    Derived: one ``k``-DOF component with every chain a parallelogram for each sign of
    ``L = +-L1`` and ``4**(k-1)`` curves with every chain an anti-parallelogram; ours for
    k = 2, 3 here, k = 4 in ``benchmarks/k_chains.py`` (its decomposition alone takes tens
    of seconds).
    """
    for k in (2, 3, 4):
        assert REFERENCE[str(k)]["components"] == 2 + 4 ** (k - 1)
        assert REFERENCE[str(k)]["dimensions"] == [1] * 4 ** (k - 1) + [k, k]
    assert three_chains.components == REFERENCE["3"]["components"]
    dims = sorted([m.dof for m in three_chains.modes] + [d["dof"] for d in three_chains.discarded])
    assert dims == REFERENCE["3"]["dimensions"]
    two = analyze(KChains().build(k=2))
    assert two.components == REFERENCE["2"]["components"]
