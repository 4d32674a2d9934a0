"""The plug-in protocol: a linkage plug-in builds a :class:`MechanismSystem`.

A :class:`MechanismSystem` is everything the analysis, the numerics and the plotting need:
coordinate names, trig-polynomial equations (sympy expressions in ``cos``/``sin`` of the
angles and in ordinary variables), inequalities (``expr > 0``), the joints with their
relative angles, the world position of every point, the links (for drawing), and optional
hooks that name motion modes from their computed characteristics.

Examples
--------
>>> from mechanisms.model import Link, Linkage
>>> lk = Linkage("four-bar", [Link("g", {"O": (0, 0), "C": (4, 0)}),
...     Link("crank", {"O": (0, 0), "P": (2, 0)}), Link("coupler", {"P": (0, 0), "Q": (4, 0)}),
...     Link("rocker", {"C": (0, 0), "Q": (2, 0)})], frame={"ground": "g"})
>>> sys = system_from_linkage(lk, distances=True)
>>> sys.coordinates
('theta_crank', 'theta_coupler')
>>> [round(float(r), 12) for r in sys.residuals({"theta_crank": 0, "theta_coupler": 0})]
[0.0]
>>> sys.positions({"theta_crank": 0, "theta_coupler": 0})["Q"].tolist()
[6.0, 0.0]
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Callable, Mapping

import numpy as np
import sympy as sp

from .errors import ParameterError
from .model import JointSpec, Linkage, exact_number
from .errors import LinkageError

__all__ = ["MechanismSystem", "LinkagePlugin", "JointSpec", "system_from_linkage",
           "numeric_function", "compiled_function", "numeric_jacobian"]


def numeric_function(exprs, angles, variables):
    """Compile sympy expressions in cos/sin of ``angles`` and ``variables`` for numpy.

    Parameters
    ----------
    exprs : sequence of sympy.Expr
    angles, variables : sequence of str

    Returns
    -------
    callable
        ``f(values) -> numpy.ndarray`` where ``values`` is a sequence in the order
        ``angles + variables``.

    Examples
    --------
    >>> f = numeric_function([sp.cos(sp.Symbol("t")) * sp.Symbol("L")], ["t"], ["L"])
    >>> f([0.0, 2.0]).tolist()
    [2.0]
    """
    symbols = [sp.Symbol(n) for n in list(angles) + list(variables)]
    # the numpy module itself, not the name "numpy": the same printer and the same code,
    # without lambdify's ``from numpy import *`` (which loads numpy's lazy submodules,
    # about 0.2 s on the first call in a process)
    try:
        # no docstring: lambdify would print every expression once more for it (str() of
        # the whole list, a third of its time); the generated code is the same
        fn = sp.lambdify(symbols, list(exprs), modules=[np], docstring_limit=0)
    except TypeError:  # pragma: no cover - sympy < 1.13 has no docstring_limit
        fn = sp.lambdify(symbols, list(exprs), modules=[np])

    def call(values):
        return np.array(fn(*[float(v) for v in values]), dtype=float)

    return call


def compiled_function(exprs, angles, variables):
    """:func:`numeric_function` compiled by a direct walk of the trees, without lambdify.

    For the expressions a linkage's geometry is made of (sums, products, integer powers,
    rationals, ``cos``/``sin`` of the angles, ``pi``): each node is printed once (shared
    subexpressions are one text) in the order of its arguments, and the whole list is
    compiled as one function, a small fraction of lambdify's printing (which sorts every
    sum's terms and every product's factors for display).  The values agree with
    :func:`numeric_function`'s to rounding, not bit for bit (the operations come in the
    order of the trees, not of the printed form): used where only tolerance tests read
    them (positions for the characteristics and the length scale, the inequalities'
    signs), never for a printed number.  Any other node falls back to
    :func:`numeric_function`.

    Examples
    --------
    >>> t, L = sp.symbols("t L")
    >>> f = compiled_function([L * sp.cos(t) + sp.Rational(1, 2), L**2 * sp.sin(2 * t)],
    ...                       ["t"], ["L"])
    >>> [round(float(v), 12) for v in f([0.0, 2.0])]
    [2.5, 0.0]
    """
    names = list(angles) + list(variables)
    memo = {}
    try:
        # strict: sympy objects and numbers only, never a string (which sympify evaluates)
        texts = [_source(sp.sympify(e, strict=True), memo) for e in exprs]
    except _Unsupported:
        return numeric_function(exprs, angles, variables)
    args = [f"_{i}" for i in range(len(names))]
    rename = {n: a for n, a in zip(names, args)}
    try:
        body = ", ".join(texts).format(**rename)
    except KeyError:              # a symbol that is not a coordinate: lambdify's message
        return numeric_function(exprs, angles, variables)
    code = f"def _compiled({', '.join(args)}):\n    return [{body}]\n"
    space = {"cos": np.cos, "sin": np.sin}
    exec(compile(code, "<compiled_function>", "exec"), space)     # our own text only
    fn = space["_compiled"]

    def call(values):
        return np.array(fn(*[float(v) for v in values]), dtype=float)

    return call


class _Unsupported(Exception):
    pass


def _source(e, memo):
    """Python text of ``e`` (symbols as ``{name}`` fields), or :class:`_Unsupported`."""
    hit = memo.get(e)
    if hit is not None:
        return hit
    if e.is_Integer:
        text = f"({int(e)})"
    elif e.is_Rational:
        text = f"({int(e.p)}/{int(e.q)})"
    elif e is sp.pi:
        text = repr(float(sp.pi))
    elif isinstance(e, sp.Symbol):
        if not e.name.isidentifier():
            raise _Unsupported(e)
        text = "{" + e.name + "}"
    elif isinstance(e, sp.Add):
        text = "(" + " + ".join(_source(a, memo) for a in e.args) + ")"
    elif isinstance(e, sp.Mul):
        text = "(" + "*".join(_source(a, memo) for a in e.args) + ")"
    elif isinstance(e, sp.Pow) and e.args[1].is_Integer and int(e.args[1]) >= 0:
        text = f"({_source(e.args[0], memo)}**{int(e.args[1])})"
    elif isinstance(e, (sp.cos, sp.sin)):
        text = f"{type(e).__name__}({_source(e.args[0], memo)})"
    else:
        raise _Unsupported(e)
    memo[e] = text
    return text


def numeric_jacobian(exprs, angles, variables):
    """Compile the exact Jacobian of ``exprs`` w.r.t. ``angles + variables`` for numpy.

    Returns
    -------
    callable
        ``J(values) -> numpy.ndarray`` of shape ``(len(exprs), len(angles) + len(variables))``.

    Examples
    --------
    >>> J = numeric_jacobian([sp.cos(sp.Symbol("t")) * sp.Symbol("L")], ["t"], ["L"])
    >>> J([0.0, 2.0]).tolist()
    [[-0.0, 1.0]]
    """
    names = list(angles) + list(variables)
    symbols = [sp.Symbol(n) for n in names]
    rows = [[sp.diff(e, s) for s in symbols] for e in exprs]
    flat = numeric_function([d for row in rows for d in row], angles, variables)
    shape = (len(rows), len(names))

    def call(values):
        return flat(values).reshape(shape)

    return call


@dataclass(frozen=True)
class MechanismSystem:
    """Equations and geometry of one linkage at fixed parameters.

    Attributes
    ----------
    name : str
        Linkage name (``"eight-link"``).
    parameters : tuple of (str, sympy.Rational)
        Exact parameter values used.
    angles, variables : tuple of str
        Coordinates: angles enter through cos/sin, variables polynomially.
    equations : tuple of sympy.Expr
        Loop-closure trig polynomials (each vanishes on every configuration).
    inequalities : tuple of sympy.Expr
        Each is positive on admissible configurations (``L`` means ``L > 0``).
    joints : tuple of JointSpec
        Relative angle (cos, sin) of each pair of links at each joint.
    points : tuple of (str, (sympy.Expr, sympy.Expr))
        World position of every named point.
    links : tuple of (str, tuple of str)
        Links and their points, for drawing (binary links included).
    chains : tuple of tuple of str
        4R sub-chains to classify (points in cyclic order); empty: detect them.
    frame_points : tuple of str
        Two points defining the reference line (``("A", "B")``) for symmetry tests.
    plane : tuple of str or None
        Two angles onto which 1-DOF modes are projected and plotted.
    mode_namer : callable or None
        ``mode_namer(mode_dict) -> (id or None, name or None)``; ``mode_dict`` has keys
        ``dof``, ``characteristics``, ``inactive_joints``, ``equations``,
        ``relations`` (the linear angle relations ``(angles, op, c)``, proved on the
        component: ``angles[0] op angles[1] = c`` with ``c`` 0 or pi), ``real_dimension``
        and ``sample`` (a generic real configuration of the mode, ``{coordinate: float}``).
    characteristic_hook : callable or None
        ``hook(system, coords) -> dict`` of extra characteristics at a configuration.
    description : str
    guides : tuple
        The sliders' guides, for drawing: ``(name, point, (x, y), (dx, dy), locked)`` with
        the world point of the line (displacement 0) and its world direction.
    """

    name: str
    parameters: tuple
    angles: tuple
    variables: tuple
    equations: tuple
    inequalities: tuple = ()
    joints: tuple = ()
    points: tuple = ()
    links: tuple = ()
    chains: tuple = ()
    frame_points: tuple = ()
    plane: tuple | None = None
    mode_namer: Callable | None = None
    characteristic_hook: Callable | None = None
    description: str = ""
    guides: tuple = ()

    @property
    def coordinates(self):
        """All coordinate names, angles first."""
        return tuple(self.angles) + tuple(self.variables)

    @property
    def parameter_dict(self):
        """``{name: Rational}``."""
        return dict(self.parameters)

    def vector(self, coords):
        """Coordinate dict -> numpy vector in :attr:`coordinates` order."""
        try:
            return np.array([float(coords[n]) for n in self.coordinates], dtype=float)
        except KeyError as exc:
            raise ParameterError(f"configuration lacks coordinate {exc.args[0]!r} (needs "
                                 f"{', '.join(self.coordinates)})", piece=exc.args[0]) from None

    @cached_property
    def _residual_fn(self):
        return numeric_function(self.equations, self.angles, self.variables)

    @cached_property
    def _position_fn(self):
        # read by tolerance tests only (characteristics, length scales): compiled directly
        exprs = [c for _, xy in self.points for c in xy]
        return compiled_function(exprs, self.angles, self.variables)

    @cached_property
    def _joint_fn(self):
        exprs = [e for j in self.joints for e in (j.cos, j.sin)]
        return numeric_function(exprs, self.angles, self.variables)

    @cached_property
    def _joint_grad_fn(self):
        exprs = [e for j in self.joints for e in (j.cos, j.sin)]
        return numeric_jacobian(exprs, self.angles, self.variables)

    @cached_property
    def _size_fn(self):
        # each equation's natural size: the sum over its terms of |coefficient| times the
        # length scale to the term's degree in the variables (sines and cosines count 1),
        # for unit-free row scaling; unlike a row's norm it never vanishes at a point
        trig = lambda f: isinstance(f, (sp.sin, sp.cos))
        exprs = [sum((abs(t.replace(trig, lambda f: sp.Integer(1)))
                      for t in sp.Add.make_args(sp.expand(e))), sp.Integer(0))
                 for e in self.equations]
        return numeric_function(exprs, self.angles, self.variables)

    @cached_property
    def _guide_fn(self):
        # each slider's line: world point and direction (drawing only)
        exprs = [c for g in self.guides for xy in (g[2], g[3]) for c in xy]
        return numeric_function(exprs, self.angles, self.variables)

    @cached_property
    def _jacobian_fn(self):
        return numeric_jacobian(self.equations, self.angles, self.variables)

    def jacobian(self, coords):
        """Constraint Jacobian (equations x coordinates) at a configuration, exact derivatives."""
        x = coords if not isinstance(coords, Mapping) else self.vector(coords)
        return self._jacobian_fn(x)

    def equation_sizes(self, length):
        """Each equation's natural size for a length scale (see :func:`~mechanisms.numerics.scaled_jacobian`).

        The sum over its terms of ``|coefficient| * length**k`` (``k`` the term's degree in
        the variables; sines and cosines count 1).
        """
        x = np.array([0.0] * len(self.angles) + [float(length)] * len(self.variables))
        return np.asarray(self._size_fn(x), float)

    def residuals(self, coords):
        """Values of the equations at a configuration (a dict or a vector)."""
        x = coords if not isinstance(coords, Mapping) else self.vector(coords)
        return self._residual_fn(x)

    def positions(self, coords):
        """``{point: numpy.array([x, y])}`` at a configuration (a dict or a vector)."""
        x = coords if not isinstance(coords, Mapping) else self.vector(coords)
        flat = self._position_fn(x)
        return {name: flat[2 * i:2 * i + 2] for i, (name, _) in enumerate(self.points)}

    def point_expressions(self):
        """``{point: (x, y)}`` sympy expressions."""
        return dict(self.points)


class LinkagePlugin:
    """Base class of linkage plug-ins.

    Subclasses set :attr:`name`, :attr:`description`, :attr:`parameters` (defaults as
    exact numbers) and implement :meth:`build`.  The analysis reads only the
    :class:`MechanismSystem` that :meth:`build` returns: to name modes or add
    characteristics, pass :meth:`name_mode` / :meth:`characteristics` (overridden) as its
    ``mode_namer`` / ``characteristic_hook`` (nothing calls them by itself).

    Examples
    --------
    >>> class Demo(LinkagePlugin):
    ...     name, description, parameters = "demo", "a demo", {"a": 2}
    ...     def build(self, **params):
    ...         p = self.resolve(params)
    ...         return MechanismSystem("demo", tuple(p.items()), ("t",), (),
    ...                                (sp.cos(sp.Symbol("t")) - 1 / p["a"],))
    >>> Demo().build(a="7/2").equations
    (cos(t) - 2/7,)
    >>> Demo().build(b=1)
    Traceback (most recent call last):
    ...
    mechanisms.errors.ParameterError: demo: unknown parameter 'b' (parameters: a)
    """

    name: str = ""
    description: str = ""
    parameters: Mapping = {}

    def defaults(self):
        """Default parameter values as ``{name: sympy.Rational}``."""
        return {k: exact_number(v, f"{self.name}: parameter '{k}'")
                for k, v in dict(self.parameters).items()}

    def resolve(self, overrides=None):
        """Defaults updated with ``overrides`` (strings like ``"7/2"`` accepted).

        Raises
        ------
        ParameterError
            For an unknown name or a value that is not an exact number.
        """
        values = self.defaults()
        for key, val in dict(overrides or {}).items():
            if key not in values:
                raise ParameterError(f"{self.name}: unknown parameter '{key}' (parameters: "
                                     f"{', '.join(values) or 'none'})", piece=key)
            try:
                values[key] = exact_number(val, f"{self.name}: parameter '{key}'")
            except LinkageError as exc:
                raise ParameterError(str(exc), piece=val) from None
        return values

    def build(self, **params):  # pragma: no cover - abstract
        """Return the :class:`MechanismSystem` at the given parameters."""
        raise NotImplementedError

    def name_mode(self, mode):
        """``(id, name)`` of a motion mode from its computed data, or ``(None, None)``."""
        return None, None

    def characteristics(self, system, coords):
        """Extra characteristics at a configuration (``{}`` by default)."""
        return {}


def system_from_linkage(linkage: Linkage, *, distances=True, angle_map=None, angles=None,
                        plane=None, mode_namer=None, characteristic_hook=None,
                        chains=(), description=""):
    """Build a :class:`MechanismSystem` from a :class:`~mechanisms.model.Linkage`.

    Parameters
    ----------
    linkage : Linkage
    distances : bool
        Binary links become distance equations where possible.
    angle_map, angles
        Passed to :meth:`Linkage.constraints`.
    plane : tuple of two str, optional
        Angles for the projection and the plane plot; default: the first two angles.

    Returns
    -------
    MechanismSystem
    """
    con = linkage.constraints(distances=distances, angle_map=angle_map, angles=angles)
    frame = linkage.frame
    frame_points = ((frame.origin, frame.x_axis) if hasattr(frame, "origin") else
                    tuple(p for p, ks in linkage.point_links().items()
                          if frame.link in ks and len(ks) > 1)[:2])
    if plane is None and len(con.angles) >= 2:
        plane = tuple(con.angles[:2])
    elif plane is not None and len(set(plane)) != len(tuple(plane)):
        raise LinkageError(f"plane {list(plane)} names the same angle twice; a plot plane needs two "
                           "different angles", piece=tuple(plane))
    return MechanismSystem(
        name=linkage.name, parameters=linkage.parameters, angles=con.angles,
        variables=con.variables, equations=con.equations, inequalities=con.inequalities,
        joints=con.joints, points=con.points, links=con.links, chains=tuple(chains),
        frame_points=frame_points, plane=plane, mode_namer=mode_namer,
        characteristic_hook=characteristic_hook, description=description, guides=con.guides)
