"""Numerics on linkage configurations: Jacobians, instantaneous DOF, residuals, curves.

Numbers here are floats (numpy); exact results come from :mod:`trigfactor`.  The Jacobian
is exact (``sympy.diff`` of the trig polynomials, compiled with ``lambdify``; for elements
of the engine's ring, :class:`TrigFunctions` differentiates the flint polynomials instead).

Rank tolerance and units
------------------------
Every decision here is independent of the unit of length.  The ordinary variables of a
linkage (the floating frame's ``L``) are lengths and the angles are not, so the numerics
work in *scaled coordinates*: angles as they are, variables divided by the configuration's
length scale (:func:`length_scale`, the largest distance of a point from the origin).  The
Jacobian in these coordinates has its variable columns multiplied by that scale and each
row divided by its norm (:func:`scaled_jacobian`): scaling every length by ``s`` leaves it
unchanged.  :func:`instantaneous_dof` counts its singular values that exceed
``rtol * max(1, sigma_max)`` with ``rtol = 1e-6`` by default (the rows are divided by the
equations' natural sizes, so the entries are of order 1 and a row of noise stays small).  Configurations from the engine carry
10 correct digits, which perturbs a zero singular value by about ``1e-10 * sigma_max``; the
smallest non-zero singular values at the 8-link's transitions are about
``1e-2 * sigma_max``.  ``1e-6`` sits between the two with four orders of magnitude to spare
on either side.

Examples
--------
>>> from mechanisms.linkages.eight_link import EightLink
>>> import math
>>> s = EightLink().build()
>>> t123 = {"phi_a": 0.0, "phi_b": math.pi, "psi_a": 0.0, "psi_b": math.pi, "L": 25.0}
>>> float(max_residual(s, t123)) < 1e-12, instantaneous_dof(s, t123)
(True, 4)
"""

from __future__ import annotations

import math
from typing import Mapping

import numpy as np

from .base import numeric_function, numeric_jacobian
from .errors import NumericsError

__all__ = [
    "DEFAULT_RTOL",
    "length_scale",
    "coordinate_scales",
    "scaled_jacobian",
    "loop_residuals",
    "max_residual",
    "singular_values",
    "instantaneous_dof",
    "tangent_space",
    "wrap_angles",
    "newton_project",
    "CurveTracer",
    "trace_curve",
    "TrigFunctions",
]

DEFAULT_RTOL = 1e-6


def _vec(system, coords):
    return system.vector(coords) if isinstance(coords, Mapping) else np.asarray(coords, float)


def loop_residuals(system, coords):
    """Values of the system's loop equations at a configuration."""
    return system.residuals(_vec(system, coords))


def max_residual(system, coords):
    """Largest absolute loop residual at a configuration."""
    r = loop_residuals(system, coords)
    return float(np.max(np.abs(r))) if r.size else 0.0


def singular_values(system, coords):
    """Singular values of the constraint Jacobian, largest first."""
    return np.linalg.svd(system.jacobian(_vec(system, coords)), compute_uv=False)


def length_scale(system, coords):
    """The configuration's size: the largest distance of a point from the origin.

    Scaling every length of the linkage by ``s`` scales it by ``s``.  Without points (or
    with all of them at the origin) it is the largest absolute variable, else 1.

    Examples
    --------
    >>> from mechanisms.linkages.four_bar import FourBar
    >>> s = FourBar().build()
    >>> length_scale(s, {"theta_crank": 0.0, "theta_coupler": 0.0})
    6.0
    >>> length_scale(FourBar().build(ground=4000, crank=2000, coupler=4000, rocker=2000),
    ...              {"theta_crank": 0.0, "theta_coupler": 0.0})
    6000.0
    """
    x = _vec(system, coords)
    sizes = []
    if system.points:
        arr = np.asarray(system._position_fn(x), float).reshape(-1, 2)
        sizes = np.hypot(arr[:, 0], arr[:, 1]).tolist()
    sizes += [abs(float(v)) for v in x[len(system.angles):]]
    big = max(sizes, default=0.0)
    return big if big > 0 and math.isfinite(big) else 1.0


def coordinate_scales(system, coords, length=None):
    """Unit of each coordinate in scaled coordinates: 1 for angles, the length scale for variables."""
    length = length_scale(system, coords) if length is None else length
    n = len(system.angles)
    return np.array([1.0] * n + [float(length)] * len(system.variables))


def scaled_jacobian(J, scales, sizes=None):
    """``J`` in scaled coordinates: columns times ``scales``, rows divided by ``sizes``.

    ``sizes`` are the equations' natural sizes (the sum over the terms of ``|coefficient|``
    times the length scale to the term's degree in the variables:
    :meth:`MechanismSystem.equation_sizes`, :meth:`TrigFunctions.sizes`), which scale
    with the unit of length as the rows do but, unlike a row's own norm, do not vanish
    where its gradient does.  Neither
    operation changes the rank; together they make the singular values independent of the
    units of the equations and of the length variables.

    Examples
    --------
    >>> scaled_jacobian(np.array([[3e6, 4.0], [1e-4, 0.0]]), np.array([1.0, 1e6]),
    ...                 sizes=np.array([1e6, 1e6])).tolist()
    [[3.0, 4.0], [1e-10, 0.0]]
    """
    J = np.atleast_2d(np.asarray(J, float)) * np.asarray(scales, float)[None, :]
    if J.size == 0 or sizes is None:
        return J
    sizes = np.asarray(sizes, float)
    sizes = np.where(sizes > 0, sizes, 1.0)
    return J / sizes[:, None]


def _rank(sv, rtol):
    if sv.size == 0:
        return 0
    # against at least 1, not only sigma_max: a Jacobian that is all noise (a folded
    # four-bar's single equation) has rank 0.  Unit-free on a scaled_jacobian with sizes.
    return int(np.sum(sv > rtol * max(1.0, float(sv[0]))))


def instantaneous_dof(system, coords, rtol=DEFAULT_RTOL, jacobian=None, sizes=None):
    """Kernel dimension of the constraint Jacobian (the instantaneous DOF).

    The rank is taken in scaled coordinates (:func:`scaled_jacobian`), so the answer does
    not depend on the unit of length.

    Parameters
    ----------
    system : MechanismSystem
    coords : dict or array
    rtol : float
        See the module docstring.
    jacobian : callable, optional
        The constraint Jacobian ``J(x)`` (the analysis passes the loop equations compiled
        from the engine's ring, :class:`TrigFunctions`); default :meth:`MechanismSystem.jacobian`.
    sizes : callable, optional
        ``sizes(length)``: the equations' natural sizes for the row scaling
        (:meth:`TrigFunctions.sizes` of the same equations); default
        :meth:`MechanismSystem.equation_sizes`.

    Returns
    -------
    int
    """
    x = _vec(system, coords)
    jac = system.jacobian if jacobian is None else jacobian
    length = length_scale(system, x)
    rows = (system.equation_sizes if sizes is None else sizes)(length)
    J = scaled_jacobian(jac(x), coordinate_scales(system, x, length), rows)
    return len(x) - _rank(np.linalg.svd(J, compute_uv=False), rtol)


def tangent_space(jac, x, dim=None, rtol=DEFAULT_RTOL, scales=None, sizes=None):
    """Basis (columns) of the kernel of ``jac(x)``.

    Parameters
    ----------
    jac : callable
        Jacobian function (``MechanismSystem.jacobian`` or :func:`numeric_jacobian`).
    x : array
    dim : int, optional
        Kernel dimension to return (default: from the rank with ``rtol``).
    scales : array, optional
        Units of the coordinates (:func:`coordinate_scales`).  Given, the kernel is computed
        in scaled coordinates (the columns of :func:`scaled_jacobian`) and its orthonormal
        basis there is returned in the original coordinates (columns of unit length in
        scaled coordinates); default: orthonormal in the original coordinates.
    sizes : array, optional
        With ``scales``: the equations' natural sizes (:meth:`TrigFunctions.sizes`),
        dividing the rows, so that equations of different degrees in the lengths weigh alike.
    """
    J = np.atleast_2d(jac(np.asarray(x, float)))
    n = J.shape[1]
    if J.size == 0:
        return np.eye(n) if scales is None else np.diag(np.asarray(scales, float))
    if scales is not None:
        J = scaled_jacobian(J, scales, sizes)
    _, sv, vt = np.linalg.svd(J)
    if dim is None:
        dim = n - _rank(sv, rtol)
    T = vt[n - dim:].T if dim else np.zeros((n, 0))
    return T if scales is None else T * np.asarray(scales, float)[:, None]


def wrap_angles(x, n_angles):
    """Angles (the first ``n_angles`` entries of the last axis) reduced to (-pi, pi].

    Examples
    --------
    >>> wrap_angles([4.0, -3.5, 7.0], 2).round(4).tolist()
    [-2.2832, 2.7832, 7.0]
    >>> wrap_angles([[math.pi, 0.0], [-math.pi, 1.0]], 1).tolist()
    [[3.141592653589793, 0.0], [3.141592653589793, 1.0]]
    """
    y = np.array(x, float)
    a = np.mod(y[..., :n_angles] + math.pi, 2 * math.pi) - math.pi
    # np.isclose(a, -pi, rtol=0, atol=1e-12) is |a - (-pi)| <= 1e-12 + 0 * pi for finite a
    # and False for inf/nan, as this is: the same test without isclose's overhead
    a = np.where(np.abs(a + math.pi) <= 1e-12, math.pi, a)
    y[..., :n_angles] = a
    return y


class TrigFunctions:
    """Trig polynomials of a ``TrigRing`` compiled for floats, with their exact Jacobian.

    The counterpart of :func:`~mechanisms.base.numeric_function` and
    :func:`~mechanisms.base.numeric_jacobian` for elements of the engine's ring: the
    polynomials in ``sin``/``cos`` of the angle units and the variables are evaluated as a
    matrix of rational coefficients times a vector of monomials, and the Jacobian comes
    from exact derivatives of the flint polynomials (``d/da`` of ``p(s, c)`` is
    ``(c dp/ds - s dp/dc) / d`` for the unit ``a / d``).  No sympy expression is built,
    differentiated or printed: the analysis compiles the generators of every mode.

    Parameters
    ----------
    R : TrigRing
    polys : sequence of TrigPoly
        Elements of ``R``.

    Examples
    --------
    >>> from trigfactor import TrigRing
    >>> R = TrigRing(["t"], ["L"])
    >>> f = TrigFunctions(R, [R("L*cos(t)"), R("sin(2*t)")])
    >>> f([0.0, 2.0]).tolist(), f.jacobian([0.0, 2.0]).tolist()
    ([2.0, 0.0], [[0.0, 1.0], [2.0, 0.0]])
    """

    def __init__(self, R, polys):
        names = list(R.generator_names)
        self._units = []                   # (denominator, index of s, index of c)
        for a, d, (c, s) in zip(R.angles, R.denominators, R.cs_pairs):
            self._units.append((d, names.index(s), names.index(c)))
        self._vars = [names.index(v) for v in R.variables]
        self.polys = tuple(polys)          # the elements compiled, for exact use elsewhere
        flint_polys = [p.poly for p in polys]
        self._values = _MonomialTable(flint_polys, len(names))
        # the derivatives, for each angle d/ds then d/dc, then each variable, as a second
        # table made from the first: d/dx_i of c x^e is (c e_i) x^(e - e_i) (no flint
        # derivative, no second walk over the terms)
        cols = [i for _, i_s, i_c in self._units for i in (i_s, i_c)] + self._vars
        self._derivs = _MonomialTable.derivatives(self._values, cols)
        self._shape = (len(flint_polys), len(R.angles) + len(R.variables))
        self._denominators = np.array([d for d, _, _ in self._units], float)
        self._s_index = np.array([i_s for _, i_s, _ in self._units], dtype=np.int64)
        self._c_index = np.array([i_c for _, _, i_c in self._units], dtype=np.int64)

    def _bases(self, x):
        x = np.asarray(x, float)
        n = len(self._units)
        bases = np.empty(self._values.nvars)
        for (d, i_s, i_c), a in zip(self._units, x[:n]):
            bases[i_s], bases[i_c] = math.sin(a / d), math.cos(a / d)
        for i, v in zip(self._vars, x[n:]):
            bases[i] = v
        return bases

    def __call__(self, x):
        """Values at ``x`` (angles then variables, in the ring's order)."""
        return self._values(self._bases(x))

    def sizes(self, length=1.0):
        """Each polynomial's natural size for a length scale (:func:`scaled_jacobian`).

        The sum over its terms of ``|coefficient| * length**k``, ``k`` the term's degree in
        the variables (the angles' sines and cosines count 1).

        >>> from trigfactor import TrigRing
        >>> R = TrigRing(["t"], ["L"])
        >>> TrigFunctions(R, [R("L**2*cos(t) - 3*L + 1")]).sizes(10.0).tolist()
        [131.0]
        """
        bases = np.ones(self._values.nvars)
        for i in self._vars:
            bases[i] = float(length)
        return self._values.magnitudes(bases)

    def jacobian(self, x):
        """Jacobian at ``x``: shape ``(len(polys), len(angles) + len(variables))``."""
        bases = self._bases(x)
        m, _ = self._shape
        k = len(self._units)
        if not m:
            return np.empty(self._shape)
        # (cols, polys): d/ds, d/dc of each angle, then d/dv of each variable
        grads = self._derivs(bases).reshape(-1, m).T
        J = np.empty(self._shape)
        # d/da p(s, c) = (c dp/ds - s dp/dc) / d for the unit a / d
        J[:, :k] = (grads[:, 0:2 * k:2] * bases[self._c_index]
                    - grads[:, 1:2 * k:2] * bases[self._s_index]) / self._denominators
        J[:, k:] = grads[:, 2 * k:]
        return J


class _MonomialTable:
    """Polynomials as a coefficient matrix (floats) times the monomials they use.

    The monomials are products of entries of a table of powers (``bases[i]**k`` by
    repeated multiplication, ``k`` up to the largest exponent), gathered by one flat
    index: a generic ``pow`` per entry is most of the cost of evaluating a few dozen
    monomials.  Up to the square the powers are the correctly rounded ones ``pow``
    gives; higher ones agree to rounding.
    """

    def __init__(self, polys, nvars):
        self.nvars = nvars
        index, rows = {}, []
        for q in polys:
            row = {}
            # the terms in their order (as to_dict gives them): the same columns; the
            # exponents are converted to Python ints once per distinct monomial
            for e, c in zip(q.monoms(), q.coeffs()):
                row[index.setdefault(e, len(index))] = int(c.p) / int(c.q)
            rows.append(row)
        self.exponents = np.array([tuple(map(int, e)) for e in index],
                                  dtype=np.int64).reshape(len(index), nvars)
        self.coefficients = np.zeros((len(rows), len(index)))
        for r, row in enumerate(rows):
            for j, c in row.items():
                self.coefficients[r, j] = c
        self.top = int(self.exponents.max()) if self.exponents.size else 0
        self._index = self.gather(self.exponents)

    @classmethod
    def derivatives(cls, table, cols):
        """The table of the derivatives of ``table``'s polynomials by the generators
        ``cols``, stacked (all polynomials by ``cols[0]``, then by ``cols[1]``...).

        ``d/dx_i`` of ``c x^e`` is ``(c e_i) x^(e - e_i)``; within one generator the
        shifted monomials stay distinct, so each block is an assignment.
        """
        E, C = table.exponents, table.coefficients
        m = C.shape[0]
        blocks = []
        for i in cols:
            used = np.flatnonzero(E[:, i])
            shifted = E[used].copy()
            shifted[:, i] -= 1
            blocks.append((used, shifted, E[used, i]))
        shifted = np.concatenate([b[1] for b in blocks]) if blocks else np.zeros((0, table.nvars))
        shifted = shifted.astype(np.int64).reshape(-1, table.nvars)
        if len(shifted):
            monoms, inverse = _unique_rows(shifted)
        else:
            monoms, inverse = shifted, np.zeros(0, dtype=np.int64)
        out = cls.__new__(cls)
        out.nvars = table.nvars
        out.exponents = monoms.reshape(-1, table.nvars)
        out.coefficients = np.zeros((m * len(cols), len(out.exponents)))
        start = 0
        for k, (used, _, e) in enumerate(blocks):
            where = inverse[start:start + len(used)]
            start += len(used)
            # exact rational c times the integer e_i: the float product rounds once more
            # than the exact derivative's coefficient (rank tests only read these values)
            out.coefficients[k * m:(k + 1) * m, where] = C[:, used] * e
        out.top = int(out.exponents.max()) if out.exponents.size else 0
        out._index = out.gather(out.exponents)
        return out

    def gather(self, exponents):
        """Flat indices into :meth:`powers` of the entries of an array of exponents."""
        return np.arange(self.nvars, dtype=np.int64) * (self.top + 1) + exponents

    def powers(self, bases):
        """``table[i, k] = bases[i]**k`` (flattened), ``k`` up to the largest exponent."""
        table = np.empty((self.nvars, self.top + 1))
        table[:, 0] = 1.0
        for k in range(1, self.top + 1):
            table[:, k] = table[:, k - 1] * bases
        return table.ravel()

    def monomials(self, bases):
        return np.prod(self.powers(bases)[self._index], axis=1)

    def __call__(self, bases):
        return self.coefficients @ self.monomials(bases)

    def magnitudes(self, bases):
        return np.abs(self.coefficients) @ np.abs(self.monomials(bases))


def _unique_rows(rows):
    """``np.unique(rows, axis=0, return_inverse=True)`` for non-negative integer rows.

    The same rows in the same (lexicographic) order and the same inverse, from one
    integer per row (the exponents as digits of a number, the first most significant):
    sorting a one-dimensional array, not rows of a structured view, most of the time of
    compiling a mode's generators.  Falls back to ``np.unique`` when the numbers would
    not fit in 63 bits.

    >>> rows = np.array([[1, 0, 2], [0, 3, 1], [1, 0, 2], [0, 0, 0]])
    >>> monoms, inverse = _unique_rows(rows)
    >>> monoms.tolist(), inverse.tolist()
    ([[0, 0, 0], [0, 3, 1], [1, 0, 2]], [2, 1, 2, 0])
    """
    rows = np.asarray(rows, dtype=np.int64)
    width = rows.shape[1]
    base = int(rows.max()) + 1 if rows.size else 1
    if rows.size and int(rows.min()) >= 0 and width * math.log2(base) < 62:
        weights = base ** np.arange(width - 1, -1, -1, dtype=np.int64)
        _, first, inverse = np.unique(rows @ weights, return_index=True, return_inverse=True)
        return rows[first], np.asarray(inverse).reshape(-1)
    monoms, inverse = np.unique(rows, axis=0, return_inverse=True)
    return monoms, np.asarray(inverse).reshape(-1)


def _row_scales(jac, x, unit_free=False, J=None):
    # J: jac(x) when the caller has it
    J = np.atleast_2d(jac(x)) if J is None else J
    if not J.size:
        return np.ones(0)
    norms = np.linalg.norm(J, axis=1)
    if not unit_free:            # at least 1: the plots' weights, as they were
        return np.maximum(1.0, norms)
    # relative to the largest row (not to 1): the same weights in any unit of length
    floor = max(float(np.max(norms)), 1e-300) * 1e-12
    return np.maximum(norms, floor)


def newton_project(fun, jac, x0, tol=1e-11, maxit=30, unit_free=False):
    """Gauss-Newton (minimal-norm steps) from ``x0`` onto ``fun = 0``.

    Each equation is divided by the norm of its gradient at ``x0`` (at least 1, unless
    ``unit_free``), so equations of very different sizes (``L**4`` next to ``cos(phi)``)
    weigh alike.  With ``unit_free`` (and ``fun``, ``jac`` in scaled coordinates) the
    scaled residual is a distance in those coordinates and the result does not depend on
    the unit of length.
    Converged when the scaled residual is below ``tol * (1 + |x|)`` or the step is below
    ``tol * (1 + |x|)`` with a residual below ``1e-6``.

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    NumericsError
        If Newton does not converge within ``maxit`` steps.
    """
    x = np.array(x0, float)
    # the values and the Jacobian at a point are computed once each: the Jacobian at x0
    # gives the row scales and the first step, the values after a short step both the
    # convergence test and the next residual (the same numbers as computed again)
    J = np.atleast_2d(jac(x))
    w = _row_scales(jac, x, unit_free, J=J)
    f = None
    for _ in range(maxit):
        r = (fun(x) if f is None else f) / w
        size = tol * (1 + np.max(np.abs(x)))
        if r.size == 0 or np.max(np.abs(r)) < size:
            return x
        J = np.atleast_2d(jac(x)) if J is None else J
        dx = np.linalg.lstsq(J / w[:, None], -r, rcond=None)[0]
        x = x + dx
        J = f = None
        if np.linalg.norm(dx) < size:
            f = fun(x)
            if np.max(np.abs(f / w)) < 1e-6:
                return x
    raise NumericsError(f"Newton projection did not converge from {np.round(x0, 6).tolist()}",
                        piece=x0)


class CurveTracer:
    """Pseudo-arclength continuation along a 1-dimensional solution set.

    Parameters
    ----------
    equations : sequence of sympy.Expr
        Equations whose real solutions near the start form a curve (for example the
        trig generators of a 1-DOF motion mode).
    angles, variables : sequence of str
        Coordinate names (angles first).
    admissible : callable, optional
        ``admissible(x) -> bool``; tracing stops when it turns False (``L > 0`` ...).
    """

    def __init__(self, equations, angles, variables, admissible=None):
        self.n_angles = len(angles)
        self.fun = numeric_function(equations, angles, variables)
        self.jac = numeric_jacobian(equations, angles, variables)
        self.admissible = admissible or (lambda x: True)

    def _tangent(self, x, w, prev=None):
        J = np.atleast_2d(self.jac(x)) / w / self._rows[:, None]
        t = np.linalg.svd(J)[2][-1]
        if prev is not None and t @ prev < 0:
            t = -t
        return t

    def _correct(self, y_pred, t, w):
        y = y_pred.copy()
        rows = self._rows
        for it in range(12):
            x = y / w
            r = np.concatenate([self.fun(x) / rows, [t @ (y - y_pred)]])
            J = np.vstack([np.atleast_2d(self.jac(x)) / w / rows[:, None], t])
            dy = np.linalg.lstsq(J, -r, rcond=None)[0]
            y = y + dy
            if np.linalg.norm(dy) < 1e-10 * (1 + np.linalg.norm(y)):
                if np.max(np.abs(self.fun(y / w) / rows)) < 1e-7:
                    return y, it
                return None, it
        return None, 12

    def trace(self, x0, step=0.04, max_points=3000, both_ways=True):
        """Points of the curve through ``x0``.

        Returns
        -------
        (numpy.ndarray, bool)
            Points (rows, unwrapped angles) and whether the curve closed up.
        """
        x0 = newton_project(self.fun, self.jac, x0)
        self._rows = _row_scales(self.jac, x0)
        w = np.ones(len(x0))
        w[self.n_angles:] = 1.0 / np.maximum(1.0, np.abs(x0[self.n_angles:]))
        t0 = self._tangent(x0, w)
        fwd, closed = self._walk(x0, t0, w, step, max_points)
        if closed or not both_ways:
            return np.array(fwd), closed
        back, _ = self._walk(x0, -t0, w, step, max_points)
        return np.array(back[::-1][:-1] + fwd), False

    def _walk(self, x0, t, w, step, max_points):
        y0 = x0 * w
        pts, y, h = [x0], y0.copy(), step
        travelled = 0.0
        while len(pts) < max_points:
            y_new, its = self._correct(y + h * t, t, w)
            if y_new is None or np.linalg.norm(y_new - y) > 2.5 * h:
                h /= 2
                if h < step * 1e-4:
                    break
                continue
            x_new = y_new / w
            if not self.admissible(x_new):
                break
            travelled += np.linalg.norm(y_new - y)
            t = self._tangent(x_new, w, t)
            y = y_new
            pts.append(x_new)
            na = self.n_angles
            delta = x_new - x0
            d = wrap_angles(delta, na)
            d[na:] *= w[na:]
            if travelled > 4 * step and np.linalg.norm(d) < 0.75 * step:
                x_close = x0.copy()
                x_close[:na] = x0[:na] + (delta[:na] - d[:na])
                pts.append(x_close)
                return pts, True
            h = min(step, h * 1.5) if its <= 4 else h
        return pts, False


def trace_curve(equations, angles, variables, x0, admissible=None, step=0.04, max_points=3000):
    """Trace the curve through ``x0`` (see :class:`CurveTracer`).

    Examples
    --------
    >>> import sympy as sp
    >>> t = sp.Symbol("t"); u = sp.Symbol("u")
    >>> pts, closed = trace_curve([sp.cos(t) - sp.cos(u)], ["t", "u"], [], [0.3, 0.3], step=0.1)
    >>> closed, bool(np.allclose(pts[:, 0], pts[:, 1]))
    (True, True)
    """
    return CurveTracer(equations, angles, variables, admissible).trace(
        np.asarray(x0, float), step=step, max_points=max_points)
