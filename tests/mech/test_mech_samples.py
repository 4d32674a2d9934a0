"""Sample configurations are generic points of their mode.

At each mode's sample the constraint Jacobian's kernel has the mode's dimension (so the
sample is no transition: there the kernel is larger, the tangent spaces of two modes
adding up), the loop equations and the mode's own generators vanish there, and no two
modes share a sample.  eight-link-triangular used to give modes 1 and 2 one sample (a
transition), and modes 4 and 5 another.
"""

import numpy as np
import pytest

from mechanisms.analysis import analyze
from mechanisms.linkages.eight_link import EightLink
from mechanisms.linkages.eight_link_triangular import EightLinkTriangular
from mechanisms.linkages.four_bar import FourBar
from mechanisms.linkages.rr_parallelogram import RRParallelogram

CASES = [("eight-link", EightLink, {}), ("eight-link-triangular", EightLinkTriangular, {}),
         ("four-bar", FourBar, {}), ("four-bar rhombus", FourBar,
                                     dict(ground=3, crank=3, coupler=3, rocker=3)),
         ("rr-parallelogram", RRParallelogram, {})]


def _kernel_dim(jac):
    sv = np.linalg.svd(jac, compute_uv=False)
    scale = max(1.0, float(sv[0])) if len(sv) else 1.0
    return jac.shape[1] - int(np.sum(sv > 1e-8 * scale))


@pytest.mark.parametrize("case, plugin, params", CASES, ids=[c[0] for c in CASES])
def test_samples_are_generic_and_distinct(case, plugin, params):
    report = analyze(plugin().build(**params))
    system = report.system
    seen = []
    for m in report.modes:
        x = system.vector(m.sample)
        assert np.max(np.abs(system.residuals(x))) < 1e-8, (case, m.name)
        assert abs(float(m.ideal.trig_generators()[0].evaluate(m.sample))) < 1e-6
        # numpy's SVD of the Jacobian (independent of the analysis's own DOF routine)
        assert _kernel_dim(system.jacobian(x)) == m.dof, (case, m.id, m.name, m.sample)
        assert all(np.max(np.abs(np.angle(np.exp(1j * (x - y))))) > 1e-6 for y in seen), \
            (case, m.id)
        seen.append(x)
