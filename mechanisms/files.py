"""Linkage description files: analyse a new linkage by writing TOML or JSON, not Python.

A description file holds one linkage.  TOML and JSON use the same schema (the JSON file
is the same tree of tables, arrays and values)::

    name = "four-bar"                      # required: the mechanism's name in the report
    description = "..."                    # optional
    frame = { ground = "ground" }          # or { origin = "A", x_axis = "B" } (floating)
    overconstrained = false                # optional: mobile only by special geometry
    plane = ["theta_crank", "theta_coupler"]   # optional: the two angles plotted
    [parameters]                           # optional: exact defaults ("--set" overrides)
    a = 4
    [angles]                               # optional: a link's orientation in your own
    crank = "phi"                          #   angles ("pi - phi_a"); default theta_<link>
    [[links]]                              # at least two
    name = "ground"
    points = { O = [0, 0], C = ["a", 0] }  # local coordinates
    [[sliders]]                            # optional: prismatic joints
    name = "piston"                        # optional (default: the point's name + "_slide")
    point = "B"                            # the moving point (on a link other than the guide)
    guide = "ground"                       # the link carrying the line
    line = ["O", "C"]                      # two points of the guide, or instead:
    # through = "O" and direction = [1, 0]  (a point of the guide and a local direction)
    locked = false                         # optional: true keeps the guide's orientation (P pair)
    moving = "coupler"                     # optional: the moving link (when B is on several)
    min = -3                               # optional stroke limits: min < s < max
    max = 3
    variable = "x"                         # optional: the displacement's name (s_<name>)

Coordinates are numbers (floats are read exactly by their decimal form), rationals as
strings (``"7/2"``) or expressions in parameter names (``"a/2 + 1"``).  A point name on
several links is a revolute joint.  With a floating frame the joint ``origin`` sits at
``(0, 0)`` and the joint ``x_axis`` at ``(L, 0)``, ``L > 0`` an extra coordinate
(``variable`` renames it).  Binary links whose two joints are placed by the other links
become distance equations, as in the paper's Eq. (1).  A slider's displacement ``s``
is an ordinary coordinate: the moving point is at ``A + s d``, ``A`` the first point of
``line`` (or ``through``) and ``d`` the line's direction in the guide's frame (the second
point minus the first, or ``direction``), turned with the guide.

Every problem raises :class:`~mechanisms.errors.LinkageError` (a
:class:`~mechanisms.errors.MechanismError` and a :class:`ValueError`) whose message is
``FILE: ENTRY: PROBLEM``, the entry written as a path into the file (``links[3]``,
``frame.ground``, ``parameters.b``).  ``--set`` overrides raise
:class:`~mechanisms.errors.ParameterError`, as they do for plug-ins.

TOML is read with :mod:`tomllib` (Python 3.11+) or ``tomli`` (Python 3.10).

Examples
--------
>>> text = '''
... name = "four-bar"
... frame = { ground = "ground" }
... [parameters]
... a = 4
... b = 2
... [[links]]
... name = "ground"
... points = { O = [0, 0], C = ["a", 0] }
... [[links]]
... name = "crank"
... points = { O = [0, 0], P = ["b", 0] }
... [[links]]
... name = "coupler"
... points = { P = [0, 0], Q = ["a", 0] }
... [[links]]
... name = "rocker"
... points = { C = [0, 0], Q = ["b", 0] }
... '''
>>> lf = loads(text, source="fb.toml")
>>> lf.name, lf.parameters
('four-bar', {'a': 4, 'b': 2})
>>> lf.build(b="5/2").coordinates
('theta_crank', 'theta_coupler')
>>> loads(text.replace('ground = "ground"', 'ground = "base"'), source="fb.toml")
Traceback (most recent call last):
...
mechanisms.errors.LinkageError: fb.toml: frame.ground: unknown link 'base' (links: ground, crank, coupler, rocker)
"""

from __future__ import annotations

import difflib
import json
import os
import re
import sys
from typing import Mapping

from .base import LinkagePlugin, system_from_linkage
from trigfactor import DEFAULT_LIMITS
from trigfactor.errors import SizeLimitError

from .errors import LinkageError, LinkageSizeError, ParameterError
from .model import Link, Linkage, Slider, exact_number
from .naming import ModeRules

if sys.version_info >= (3, 11):
    import tomllib as _toml
else:  # pragma: no cover - Python 3.10
    import tomli as _toml

__all__ = ["TOP_KEYS", "LINK_KEYS", "SLIDER_KEYS", "FRAME_KEYS", "LinkageFile", "load_linkage_file", "loads",
           "linkage_from_data"]

#: Keys accepted at the top level of a description file (``name``, ``frame``, ``links``
#: are required).
TOP_KEYS = ("name", "description", "frame", "parameters", "links", "angles", "plane",
            "overconstrained", "sliders", "modes")
#: Keys of one ``[[links]]`` entry.
LINK_KEYS = ("name", "points")
#: Keys of one ``[[sliders]]`` entry (``point``, ``guide`` and a line are required).
SLIDER_KEYS = ("name", "point", "guide", "line", "through", "direction", "locked", "moving",
               "min", "max", "variable")
#: Keys of the ``frame`` table: ``ground``, or ``origin`` and ``x_axis`` (and ``variable``).
FRAME_KEYS = ("ground", "origin", "x_axis", "variable")


def _err(source, entry, problem, piece=None, cls=LinkageError):
    return cls(f"{source}: {entry}: {problem}" if entry else f"{source}: {problem}", piece=piece)


def _cls(exc):
    """The class a re-raised error keeps: a size error stays one."""
    return LinkageSizeError if isinstance(exc, SizeLimitError) else LinkageError


def _number_error(source, exc):
    return _err(source, "", f"a number in the file is too large to read ({str(exc).split(';')[0]}); "
                            "write large values as exact strings such as \"7/2\"",
                cls=LinkageSizeError)


def _check_size(source, entry, what, value, limit):
    """Refuse an entry past a size limit of :data:`trigfactor.DEFAULT_LIMITS` (``value``: the
    angles, variables or characters it makes), before any work on it."""
    if value > getattr(DEFAULT_LIMITS, limit):
        raise _err(source, entry, f"{what} {value} {_UNITS[limit]}, above the limit {limit} = "
                                  f"{getattr(DEFAULT_LIMITS, limit)} (see trigfactor.SizeLimits)",
                   cls=LinkageSizeError)


_UNITS = {"max_text": "characters", "max_angles": "angles", "max_variables": "variables"}


def _after_slider(msg):
    """A model message without its ``slider 'NAME': `` prefix (the entry names the slider)."""
    return re.sub(r"^slider '[^']+'(: )?", "", msg) or msg


def _kind(value):
    return {dict: "a table", list: "an array", str: "a string", bool: "a boolean",
            int: "an integer", float: "a number"}.get(type(value), type(value).__name__)


def loads(text, format="toml", source="<string>"):
    """Read a description from text.

    Parameters
    ----------
    text : str
    format : {"toml", "json"}
    source : str
        Name used in error messages (the file name).

    Returns
    -------
    LinkageFile

    Raises
    ------
    LinkageError
        Invalid TOML/JSON or an invalid description.

    Examples
    --------
    >>> loads('name = "x"\\nframe = [', source="bad.toml")
    Traceback (most recent call last):
    ...
    mechanisms.errors.LinkageError: bad.toml: invalid TOML: Invalid value (at end of document)
    """
    if text.startswith("\ufeff"):
        text = text[1:]                      # a byte-order mark, as some editors write it
    _check_size(source, "", "a description of", len(text), "max_text")
    if format == "toml":
        try:
            data = _toml.loads(text)
        except _toml.TOMLDecodeError as exc:
            raise _err(source, "", f"invalid TOML: {exc}") from None
        except ValueError as exc:             # an integer past Python's 4300 digits
            raise _number_error(source, exc) from None
    elif format == "json":
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise _err(source, "", f"invalid JSON: {exc.msg} (at line {exc.lineno}, column "
                                   f"{exc.colno})") from None
        except ValueError as exc:
            raise _number_error(source, exc) from None
    else:
        raise _err(source, "", f"format must be 'toml' or 'json', not {format!r}")
    return LinkageFile(data, source)


def load_linkage_file(path):
    """Read a ``.toml`` or ``.json`` description file.

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    LinkageFile
        A plug-in-like object: ``.build(**overrides)`` gives the
        :class:`~mechanisms.base.MechanismSystem`.

    Raises
    ------
    LinkageError
        Unreadable file, unknown extension, invalid syntax or description.
    """
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    if ext not in (".toml", ".json"):
        raise _err(path, "", f"unknown file type {ext or '(none)'!r}; a linkage description is "
                             "a .toml or a .json file")
    try:
        with open(path, "rb") as fh:        # UTF-8: at most 4 bytes a character
            _check_size(path, "", "a file of at least", os.fstat(fh.fileno()).st_size // 4, "max_text")
            data = fh.read()
    except OSError as exc:
        raise _err(path, "", f"cannot read the file: {exc.strerror or exc}") from None
    try:
        text = data.decode("utf-8-sig")      # a byte-order mark is accepted
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        raise _err(path, "", f"not UTF-8 text: byte 0x{data[exc.start]:02x} at offset {exc.start} "
                             f"(line {line}); save the file as UTF-8") from None
    return loads(text, ext[1:], source=path)


def linkage_from_data(data, source="<data>"):
    """A :class:`LinkageFile` from an already parsed description (a dict).

    Examples
    --------
    >>> linkage_from_data({"name": "x", "frame": {"ground": "g"}, "links": []})
    Traceback (most recent call last):
    ...
    mechanisms.errors.LinkageError: <data>: links: expected at least two links, got 0
    """
    return LinkageFile(data, source)


class LinkageFile(LinkagePlugin):
    """A linkage read from a description file; used like a plug-in.

    Parameters
    ----------
    data : dict
        The parsed file.
    source : str
        The file name (for messages).

    Attributes
    ----------
    name, description : str
    parameters : dict
        Defaults as exact numbers.
    source : str
    """

    def __init__(self, data, source="<data>"):
        self.source = str(source)
        if not isinstance(data, Mapping):
            raise _err(self.source, "", f"expected a table of keys at the top level, not "
                                        f"{_kind(data)}")
        unknown = [k for k in data if k not in TOP_KEYS]
        if unknown:
            raise _err(self.source, unknown[0], f"unknown key (allowed: {', '.join(TOP_KEYS)})",
                       unknown[0])
        for key in ("name", "frame", "links"):
            if key not in data:
                raise _err(self.source, key, "missing (a description needs name, frame and links)",
                           key)
        self.name = self._string(data["name"], "name")
        self.description = (self._string(data["description"], "description")
                            if "description" in data else f"linkage from {self.source}")
        self.parameters = self._parameters(data.get("parameters", {}))
        self._links = self._read_links(data["links"])
        self._sliders = self._read_sliders(data.get("sliders", []))
        self._frame = self._read_frame(data["frame"])
        self._angles = self._read_angles(data.get("angles", {}))
        self._plane = self._read_plane(data.get("plane"))
        over = data.get("overconstrained", False)
        if not isinstance(over, bool):
            raise _err(self.source, "overconstrained", f"expected true or false, not {over!r}", over)
        self._overconstrained = over
        # [[modes]]: a rule table naming the modes (mechanisms.naming)
        self._mode_rules = ModeRules(data.get("modes", []), self.source)
        self.linkage()                        # validate the structure now

    # -- reading -------------------------------------------------------------------------
    def _string(self, value, entry):
        if not isinstance(value, str) or not value.strip():
            raise _err(self.source, entry, f"expected a non-empty string, not {value!r}", value)
        return value

    def _parameters(self, table):
        if not isinstance(table, Mapping):
            raise _err(self.source, "parameters", f"expected a table of name = value, not "
                                                  f"{_kind(table)}", table)
        out = {}
        for key, value in table.items():
            if not re.match(r"^[A-Za-z_][A-Za-z0-9_]*$", key):
                raise _err(self.source, f"parameters.{key}", "a parameter name must be an "
                                                             "identifier", key)
            try:
                out[key] = exact_number(value, "value")
            except LinkageSizeError as exc:
                raise _err(self.source, f"parameters.{key}", str(exc), key,
                           cls=LinkageSizeError) from None
            except LinkageError:
                raise _err(self.source, f"parameters.{key}", "expected an exact number such as 3 "
                                                             f"or \"7/2\", not {value!r}",
                           value) from None
        return out

    def _read_links(self, links):
        if not isinstance(links, list):
            raise _err(self.source, "links", f"expected an array of link tables ([[links]]), "
                                             f"not {_kind(links)}", links)
        if len(links) < 2:
            raise _err(self.source, "links", f"expected at least two links, got {len(links)}")
        _check_size(self.source, "links", f"{len(links)} links give", len(links) - 1, "max_angles")
        out, seen = [], {}
        for i, entry in enumerate(links):
            where = f"links[{i}]"
            if not isinstance(entry, Mapping):
                raise _err(self.source, where, f"expected a table with name and points, not "
                                               f"{_kind(entry)}", entry)
            unknown = [k for k in entry if k not in LINK_KEYS]
            if unknown:
                raise _err(self.source, f"{where}.{unknown[0]}", "unknown key (a link has name "
                                                                 "and points)", unknown[0])
            if "name" not in entry:
                raise _err(self.source, where, "missing name")
            name = self._string(entry["name"], f"{where}.name")
            where = f"links[{i}] ({name})"
            if name in seen:
                raise _err(self.source, where, f"link name '{name}' already used by "
                                               f"links[{seen[name]}]", name)
            seen[name] = i
            points = entry.get("points")
            if not isinstance(points, Mapping):
                raise _err(self.source, f"{where}.points", "expected a table of point = [x, y]"
                           + ("" if points is None else f", not {_kind(points)}"), points)
            for pname, xy in points.items():
                if not isinstance(xy, list) or len(xy) != 2:
                    raise _err(self.source, f"{where}.points.{pname}",
                               f"expected two coordinates [x, y], not {xy!r}", xy)
                for axis, c in zip("xy", xy):
                    if isinstance(c, bool) or not isinstance(c, (int, float, str)):
                        raise _err(self.source, f"{where}.points.{pname}",
                                   f"{axis}: non-numeric coordinate {c!r} (use numbers, rationals "
                                   "like \"7/2\", or expressions in parameter names)", c)
            try:
                out.append(Link(name, {p: tuple(xy) for p, xy in points.items()}))
            except LinkageError as exc:
                raise _err(self.source, where, str(exc), exc.piece, cls=_cls(exc)) from None
        return out

    def _read_sliders(self, sliders):
        if not isinstance(sliders, list):
            raise _err(self.source, "sliders", "expected an array of slider tables ([[sliders]]), "
                                               f"not {_kind(sliders)}", sliders)
        _check_size(self.source, "sliders", f"{len(sliders)} sliders give", len(sliders),
                    "max_variables")
        out = []
        for i, entry in enumerate(sliders):
            where = f"sliders[{i}]"
            if not isinstance(entry, Mapping):
                raise _err(self.source, where, f"expected a table with point, guide and line, "
                                               f"not {_kind(entry)}", entry)
            unknown = [k for k in entry if k not in SLIDER_KEYS]
            if unknown:
                raise _err(self.source, f"{where}.{unknown[0]}", "unknown key (allowed: "
                                                                 f"{', '.join(SLIDER_KEYS)})",
                           unknown[0])
            for key in ("point", "guide"):
                if key not in entry:
                    raise _err(self.source, where, f"missing {key} (a slider needs point, guide "
                                                   "and line)", key)
            for key in ("name", "point", "guide", "through", "moving", "variable"):
                if key in entry:
                    self._string(entry[key], f"{where}.{key}")
            name = entry.get("name", f"{entry['point']}_slide")
            where = f"sliders[{i}] ({name})"
            if ("line" in entry) == ("through" in entry or "direction" in entry):
                raise _err(self.source, where, "give the line as line = [POINT, POINT], or as "
                                               "through = POINT with direction = [dx, dy]", name)
            if "line" in entry:
                line = entry["line"]
                if (not isinstance(line, list) or len(line) != 2
                        or not all(isinstance(p, str) for p in line)):
                    raise _err(self.source, f"{where}.line", "expected two point names of the "
                                                             f"guide, not {line!r}", line)
                through, to, direction = line[0], line[1], None
            else:
                if "through" not in entry or "direction" not in entry:
                    raise _err(self.source, where, "through and direction go together", name)
                through, to, direction = entry["through"], None, entry["direction"]
                if (not isinstance(direction, list) or len(direction) != 2 or any(
                        isinstance(c, bool) or not isinstance(c, (int, float, str))
                        for c in direction)):
                    raise _err(self.source, f"{where}.direction", "expected two coordinates "
                                                                  f"[dx, dy], not {direction!r}",
                               direction)
            locked = entry.get("locked", False)
            if not isinstance(locked, bool):
                raise _err(self.source, f"{where}.locked", f"expected true or false, not "
                                                           f"{locked!r}", locked)
            stroke = []
            for key in ("min", "max"):
                value = entry.get(key)
                if value is not None and (isinstance(value, bool)
                                          or not isinstance(value, (int, float, str))):
                    raise _err(self.source, f"{where}.{key}", "expected an exact number such as "
                                                              f"3 or \"7/2\", not {value!r}", value)
                stroke.append(value)
            try:
                out.append(Slider(name, point=entry["point"], guide=entry["guide"],
                                  through=through, to=to, direction=direction,
                                  moving=entry.get("moving"), locked=locked,
                                  stroke=tuple(stroke), variable=entry.get("variable")))
            except LinkageError as exc:
                raise _err(self.source, where, _after_slider(str(exc)), exc.piece) from None
        return out

    def _link_names(self):
        return [k.name for k in self._links]

    def _read_frame(self, frame):
        if not isinstance(frame, Mapping):
            raise _err(self.source, "frame", "expected { ground = LINK } or { origin = JOINT, "
                                             f"x_axis = JOINT }}, not {_kind(frame)}", frame)
        keys = set(frame)
        unknown = sorted(keys - set(FRAME_KEYS))
        if unknown:
            raise _err(self.source, f"frame.{unknown[0]}", "unknown key (use ground, or origin "
                                                           "and x_axis)", unknown[0])
        for key, value in frame.items():
            self._string(value, f"frame.{key}")
        if keys == {"ground"}:
            if frame["ground"] not in self._link_names():
                raise _err(self.source, "frame.ground", f"unknown link '{frame['ground']}' "
                                                        f"(links: {', '.join(self._link_names())})",
                           frame["ground"])
            return dict(frame)
        if {"origin", "x_axis"} <= keys and "ground" not in keys:
            points = {p for k in self._links for p in k.point_names}
            for key in ("origin", "x_axis"):
                if frame[key] not in points:
                    lower = {q.lower(): q for q in sorted(points)}
                    hint = [lower[h] for h in difflib.get_close_matches(frame[key].lower(),
                                                                        list(lower), n=1)]
                    raise _err(self.source, f"frame.{key}", f"'{frame[key]}' is not a point of any "
                               "link" + (f" (did you mean '{hint[0]}'?)" if hint else ""),
                               frame[key])
            return dict(frame)
        raise _err(self.source, "frame", "expected { ground = LINK } or { origin = JOINT, "
                                         f"x_axis = JOINT }}, got keys {sorted(keys)}", frame)

    def _read_angles(self, table):
        if not isinstance(table, Mapping):
            raise _err(self.source, "angles", f"expected a table of link = \"angle expression\", "
                                              f"not {_kind(table)}", table)
        for link, expr in table.items():
            if link not in self._link_names():
                raise _err(self.source, f"angles.{link}", f"unknown link '{link}' (links: "
                                                          f"{', '.join(self._link_names())})", link)
            if not isinstance(expr, str):
                raise _err(self.source, f"angles.{link}", f"expected an expression such as "
                                                          f"\"pi - phi\", not {expr!r}", expr)
            if len(expr) > 1000:
                raise _err(self.source, f"angles.{link}", f"an angle expression of {len(expr)} "
                           "characters is above the limit of 1000", expr[:40], cls=LinkageSizeError)
        return dict(table)

    def _read_plane(self, plane):
        if plane is None:
            return None
        if (not isinstance(plane, list) or len(plane) != 2
                or not all(isinstance(a, str) for a in plane)):
            raise _err(self.source, "plane", f"expected two angle names, not {plane!r}", plane)
        if plane[0] == plane[1]:
            raise _err(self.source, "plane", f"names the angle '{plane[0]}' twice; a plot plane "
                                             "needs two different angles", plane)
        return tuple(plane)

    # -- building ------------------------------------------------------------------------
    def resolve(self, overrides=None):
        """Defaults updated with ``overrides`` (``--set``); see :meth:`LinkagePlugin.resolve`.

        Raises
        ------
        ParameterError
            Naming the file, for an unknown parameter or a value that is not exact.
        """
        values = dict(self.parameters)
        for key, val in dict(overrides or {}).items():
            if key not in values:
                raise ParameterError(f"{self.source}: --set {key}: unknown parameter (parameters: "
                                     f"{', '.join(values) or 'none'})", piece=key)
            try:
                values[key] = exact_number(val, "value")
            except LinkageSizeError as exc:
                raise _err(self.source, f"--set {key}", str(exc), key, cls=LinkageSizeError) from None
            except LinkageError:
                raise ParameterError(f"{self.source}: --set {key}: expected an exact number such "
                                     f"as 3 or 7/2, not {val!r}", piece=val) from None
        return values

    def linkage(self, **overrides):
        """The :class:`~mechanisms.model.Linkage` at the given parameter values.

        Raises
        ------
        LinkageError
            For a structural problem (dangling point, disconnected links, rigid structure),
            naming the file and the entry.
        """
        params = self.resolve(overrides)
        try:
            return Linkage(self.name, self._links, frame=self._frame, parameters=params,
                           overconstrained=self._overconstrained, sliders=self._sliders)
        except LinkageError as exc:
            raise self._structure_error(exc) from None

    def _structure_error(self, exc):
        msg = str(exc)
        index = {k.name: i for i, k in enumerate(self._links)}
        m = re.match(r"^link '([^']+)'", msg)
        if m and m.group(1) in index:
            name = m.group(1)
            entry = f"links[{index[name]}] ({name})"
            if "on this link only" in msg:
                msg += self._joint_hint(name)
            return _err(self.source, entry, msg, exc.piece)
        m = re.match(r"^slider '([^']+)'", msg)
        names = [s.name for s in self._sliders]
        if m and m.group(1) in names:
            entry = f"sliders[{names.index(m.group(1))}] ({m.group(1)})"
            return _err(self.source, entry, _after_slider(msg), exc.piece)
        if msg.startswith("frame:"):
            return _err(self.source, "frame", msg[len("frame:"):].strip(), exc.piece)
        if "rigid or over-determined" in msg:
            msg = msg.replace("set overconstrained", "add overconstrained = true")
        return _err(self.source, "links", msg, exc.piece)

    def _joint_hint(self, name):
        owners = {}
        for k in self._links:
            for p in k.point_names:
                owners.setdefault(p, []).append(k.name)
        link = self._links[[k.name for k in self._links].index(name)]
        hints = []
        for p in link.point_names:
            if len(owners[p]) > 1:
                continue
            others = sorted(q for q in owners if q != p and name not in owners[q])
            lower = {q.lower(): q for q in others}
            close = [lower[c] for c in difflib.get_close_matches(p.lower(), list(lower), n=1,
                                                                 cutoff=0.5)]
            if close:
                hints.append(f"'{p}' is on link '{name}' only: did you mean '{close[0]}' (on "
                             f"{', '.join(owners[close[0]])})?")
        return ("; " + "; ".join(hints)) if hints else ""

    def build(self, **params):
        """The :class:`~mechanisms.base.MechanismSystem` of the linkage (``--set`` overrides).

        Raises
        ------
        LinkageError, ParameterError
        """
        linkage = self.linkage(**params)
        try:
            system = system_from_linkage(linkage, distances=True, angle_map=self._angles or None,
                                         plane=self._plane, description=self.description,
                                         mode_namer=self._mode_rules or None)
        except LinkageError as exc:
            entry = "angles" if "angle" in str(exc) else "links"
            raise _err(self.source, entry, str(exc), exc.piece, cls=_cls(exc)) from None
        if self._plane is not None and not set(self._plane) <= set(system.angles):
            raise _err(self.source, "plane", f"{list(self._plane)} are not two of the angles "
                                             f"{', '.join(system.angles)}", self._plane)
        return system
