"""The analysis report: :class:`Mode`, :class:`Transition`, :class:`Section`, :class:`Report`.

:meth:`Report.to_json` follows the schema of issue 5 (documented in ``docs/mechanisms.md``);
:meth:`Report.text` prints Table 1 (modes) and Table 2 (transitions) and the sections a
linkage contributes; in a notebook a report displays the same tables as HTML
(:meth:`Report._repr_html_`) and :meth:`Report.plot` returns its figures.
"""

from __future__ import annotations

import html
import json
import textwrap
from dataclasses import dataclass, field

from .errors import AnalysisError

__all__ = ["Mode", "Transition", "Section", "Report", "roman"]


def roman(n):
    """Roman numeral of a small positive integer.

    Examples
    --------
    >>> [roman(k) for k in (1, 2, 3, 4, 9, 14)]
    ['I', 'II', 'III', 'IV', 'IX', 'XIV']
    """
    out = ""
    for value, sym in ((10, "X"), (9, "IX"), (5, "V"), (4, "IV"), (1, "I")):
        while n >= value:
            out += sym
            n -= value
    return out


@dataclass(frozen=True)
class Mode:
    """One motion mode of a linkage.

    Attributes
    ----------
    id, name, dof
    equations : tuple of str
        Concise equations, each meaning ``= 0``: on the system's plane when the projection
        is not zero (``phi_a + psi_a`` for the kite), else linear angle relations (mod 2 pi)
        followed by the trig generators they do not imply.
    generators : tuple of str
        Trig generators of the whole component (exact, from ``trig_generators``).
    relations : tuple of str
        Linear angle relations ``a +- b - c`` (``c`` in {0, pi}) holding on the component.
    inactive_joints : tuple of str
    characteristics : dict
        ``chains`` (name -> shape), ``symmetries`` (kinds), ``coincident`` (pairs),
        ``exact`` (the characteristics confirmed on the component by ideal membership).
    description : str
    sample : dict
        An admissible real configuration on the mode (from the engine).
    samples : tuple of dict
        Further sample configurations (numerical, on the component).
    real_dimension : int or None
        Local dimension of the mode's real locus: ``dof`` for a mobile mode, 0 when its
        real points are isolated (a rigid configuration: a four-bar that can only be
        stretched), ``None`` when undecided.
    ideal : TrigIdeal
        The component itself (a minimal prime of the loop equations, in the system's ring).
    """

    id: int
    name: str
    dof: int
    equations: tuple
    generators: tuple
    inactive_joints: tuple
    characteristics: dict
    description: str
    sample: dict
    samples: tuple = ()
    relations: tuple = ()
    ideal: object = field(default=None, compare=False, repr=False)
    real_dimension: int | None = None


@dataclass(frozen=True)
class Transition:
    """A real configuration on two or more modes.

    Attributes
    ----------
    label : str
        ``T(2^4) I``: the ids of all modes through the point, then a roman numeral when
        several points share these modes (ordered by coordinates mapped to [0, 2 pi)).
    modes : tuple of int
    configuration : dict
        Certified values (``digits`` correct digits), angles in (-pi, pi].
    instantaneous_dof : int
        Kernel dimension of the constraint Jacobian (:func:`~mechanisms.numerics.instantaneous_dof`).
    characteristics : dict
        As :func:`~mechanisms.characteristics.configuration_characteristics`.
    description : str
    residual : float
        Largest loop-equation residual at the configuration (a float check).
    """

    label: str
    modes: tuple
    configuration: dict
    instantaneous_dof: int
    characteristics: dict
    description: str
    residual: float


@dataclass(frozen=True)
class Section:
    """An extra part of a report contributed by the system (``report_sections``).

    Attributes
    ----------
    key : str
        Its JSON key (must not be one of the standard keys).
    title : str
        Heading of its text block.
    data : object
        JSON-ready value.
    text : str
        Human-readable block.

    Examples
    --------
    >>> Section("circuits", "Circuits", [], "none").key
    'circuits'
    """

    key: str
    title: str
    data: object
    text: str


@dataclass(frozen=True)
class Report:
    """Result of :func:`~mechanisms.analysis.analyze`; :meth:`to_json` follows the schema of issue 5.

    Attributes
    ----------
    mechanism, parameters, coordinates
    modes : tuple of Mode
        Sorted by id.
    transitions : tuple of Transition
        Two-mode transitions first, then by mode ids and numeral.
    no_transitions : tuple of (int, int)
        Pairs of modes sharing no admissible real point.
    discarded : tuple of dict
        Components proved to have no admissible real point (``dof``, ``generators``,
        ``reason``, ``proof``: the exact argument).
    undecided : tuple of dict
        Components where no admissible real point was found and none was proved absent
        (``dof``, ``generators``, ``reason``): reported, not dropped.
    positive_dimensional_intersections : tuple of ((int, int), int)
        Pairs of modes meeting in a set of positive dimension (not solved for points).
    timings : dict
        Seconds per step.
    strategy, components
        How the loop equations were decomposed, and into how many minimal primes.
    system : MechanismSystem
    sections : tuple of Section
        Extra parts contributed by the system (a JSON key and a text block each).
    transition_stats : dict
        How the transitions were found (:func:`~mechanisms.transitions.transitions`'
        ``stats``: pairs of modes, symmetries, orbits, pairs intersected); not in the JSON.
    """

    mechanism: str
    parameters: dict
    coordinates: tuple
    modes: tuple
    transitions: tuple
    no_transitions: tuple
    discarded: tuple = ()
    positive_dimensional_intersections: tuple = ()
    undecided: tuple = ()
    timings: dict = field(default_factory=dict)
    system: object = field(default=None, compare=False, repr=False)
    strategy: str = ""
    components: int = 0
    sections: tuple = ()
    transition_stats: dict = field(default_factory=dict, compare=False, repr=False)

    def section(self, key):
        """The :class:`Section` with a given JSON key."""
        for sec in self.sections:
            if sec.key == key:
                return sec
        raise KeyError(key)

    def mode(self, mode_id):
        """The mode with a given id."""
        for m in self.modes:
            if m.id == mode_id:
                return m
        raise KeyError(mode_id)

    def to_dict(self):
        """JSON-ready dict (configuration values as floats, angles in (-pi, pi])."""
        out = {
            "mechanism": self.mechanism,
            "parameters": {k: str(v) for k, v in self.parameters.items()},
            "coordinates": list(self.coordinates),
            "modes": [{
                "id": m.id, "dof": m.dof, "real_dimension": m.real_dimension,
                "name": m.name, "equations": list(m.equations),
                "generators": list(m.generators), "relations": list(m.relations),
                "inactive_joints": list(m.inactive_joints),
                "characteristics": m.description,
                "chains": dict(m.characteristics.get("chains", {})),
                "symmetries": list(m.characteristics.get("symmetries", ())),
                "coincident_points": [list(p) for p in m.characteristics.get("coincident", ())],
                "exact_checks": dict(m.characteristics.get("exact", {})),
                "sample_configuration": {k: float(v) for k, v in m.sample.items()},
            } for m in self.modes],
            "transitions": [{
                "label": t.label, "modes": list(t.modes),
                "configuration": {k: float(v) for k, v in t.configuration.items()},
                "instantaneous_dof": t.instantaneous_dof, "characteristics": t.description,
                "loop_residual": t.residual,
            } for t in self.transitions],
            "no_transitions": [list(p) for p in self.no_transitions],
            "positive_dimensional_intersections": [
                {"modes": list(m), "dimension": d} for m, d in self.positive_dimensional_intersections],
            "discarded_components": [dict(d) for d in self.discarded],
            "undecided_components": [dict(d) for d in self.undecided],
            "decomposition": {"strategy": self.strategy, "components": self.components},
            "timings": {k: round(v, 3) for k, v in self.timings.items()},
        }
        for sec in self.sections:
            if sec.key in out:
                raise AnalysisError(f"report section key {sec.key!r} clashes with a standard key")
            out[sec.key] = sec.data
        return out

    def to_json(self, indent=2):
        """The report as one JSON document."""
        return json.dumps(self.to_dict(), indent=indent)

    _TABLE1 = ("Mode", "DOF", "Name", "Equations", "Inactive joints", "Characteristics")
    _TABLE2 = ("Transition", "Modes", "Configuration", "Inst. DOF", "Characteristics")

    def _table1_rows(self):
        return [(str(m.id), _dof_cell(m), m.name, "; ".join(f"{e} = 0" for e in m.equations),
                 ", ".join(m.inactive_joints) or "none", m.description) for m in self.modes]

    def _table2_rows(self):
        names = list(self.coordinates)
        return [(t.label, ",".join(map(str, t.modes)),
                 "  ".join(f"{n}={t.configuration[n]:.4f}" for n in names),
                 str(t.instantaneous_dof), t.description) for t in self.transitions]

    def _no_transitions_text(self):
        pairs = ", ".join(f"{a} and {b}" for a, b in self.no_transitions)
        return f"No transition configurations between modes {pairs}."

    def _header(self):
        params = ", ".join(f"{k} = {v}" for k, v in self.parameters.items())
        return f"{self.mechanism} ({params}); coordinates {', '.join(self.coordinates)}"

    def table1(self, width=150):
        """Table 1: the motion modes, as text."""
        table = _table(self._TABLE1, self._table1_rows(), (4, 3, 20, 50, 9, 50), width)
        if any(m.real_dimension == 0 and m.dof > 0 for m in self.modes):
            table += ("\nDOF 0*: the component has positive dimension but its real points are "
                      "isolated: a rigid configuration, not a motion mode.")
        if any(m.real_dimension is None for m in self.modes):
            table += "\nDOF ?: the real dimension of the mode is undecided."
        if self.undecided:
            table += (f"\nUndecided: {len(self.undecided)} component(s) of DOF "
                      f"{', '.join(str(d['dof']) for d in self.undecided)} with no real point "
                      "found and none proved absent (see undecided_components).")
        return table

    def table2(self, width=150):
        """Table 2: the transition configurations, as text."""
        table = _table(self._TABLE2, self._table2_rows(), (15, 7, 45, 5, 55), width)
        if self.no_transitions:
            table += "\n" + self._no_transitions_text()
        return table

    def text(self):
        """Human-readable report: header, Table 1, Table 2."""
        parts = [self._header(), "Table 1. Motion modes", self.table1(),
                 "Table 2. Transition configurations", self.table2()]
        for sec in self.sections:
            parts += [sec.title, sec.text]
        return "\n\n".join(parts)

    def _repr_html_(self):
        """Tables 1 and 2 (and the sections) as HTML, for notebooks.

        The cells are those of :meth:`table1` and :meth:`table2`, unwrapped and escaped.
        """
        parts = [f"<p><b>{html.escape(self._header())}</b></p>",
                 _html_table("Table 1. Motion modes", self._TABLE1, self._table1_rows()),
                 _html_table("Table 2. Transition configurations", self._TABLE2,
                             self._table2_rows())]
        if self.no_transitions:
            parts.append(f"<p>{html.escape(self._no_transitions_text())}</p>")
        for sec in self.sections:
            parts.append(f"<p><b>{html.escape(sec.title)}</b></p>"
                         f"<pre>{html.escape(sec.text)}</pre>")
        return "<div class=\"mechanisms-report\">\n" + "\n".join(parts) + "\n</div>"

    def plot(self, kind="plane", path=None):
        """A figure of the analysis, as a :class:`matplotlib.figure.Figure`.

        Parameters
        ----------
        kind : {"plane", "modes", "transitions"}
            ``"plane"``: the 1-DOF mode curves and the transitions on the system's plane
            (the paper's Figures 4 and 6); ``"modes"``: each mode in its sample
            configuration (Figure 2); ``"transitions"``: each transition configuration
            (Figure 5).
        path : str, optional
            Also write the figure there (PNG).

        Raises
        ------
        AnalysisError
            Unknown ``kind``, a report without its system, ``"plane"`` for a system without
            a plane, ``"transitions"`` for a report without transitions.
        """
        from . import plotting
        kinds = ("plane", "modes", "transitions")
        if kind not in kinds:
            raise AnalysisError(f"unknown figure {kind!r}: use one of {', '.join(kinds)}")
        if self.system is None:
            raise AnalysisError(f"{self.mechanism}: the report has no system to draw")
        if kind == "plane":
            if not self.system.plane:
                raise AnalysisError(f"{self.mechanism}: the system has no plane to draw on")
            return plotting.plane_figure(self, path)
        if kind == "modes":
            return plotting.modes_figure(self, path)
        if not self.transitions:
            raise AnalysisError(f"{self.mechanism}: no transition configurations to draw")
        return plotting.transitions_figure(self, path)


def _html_table(caption, headers, rows):
    esc = html.escape
    head = "".join(f"<th>{esc(h)}</th>" for h in headers)
    body = "\n".join("<tr>" + "".join(f"<td>{esc(c)}</td>" for c in row) + "</tr>" for row in rows)
    return (f"<table>\n<caption>{esc(caption)}</caption>\n<thead><tr>{head}</tr></thead>\n"
            f"<tbody>\n{body}\n</tbody>\n</table>")


def _dof_cell(m):
    """The DOF column: the dimension, ``0*`` for a rigid component, ``?`` when undecided."""
    if m.real_dimension is None:
        return f"{m.dof}?"
    if m.real_dimension != m.dof:
        return f"{m.real_dimension}*"
    return str(m.dof)


def _table(headers, rows, widths, total):
    widths = [max(w, len(h)) for w, h in zip(widths, headers)]
    cells = [[textwrap.wrap(c, w) or [""] for c, w in zip(row, widths)] for row in rows]
    line = lambda parts: " | ".join(p.ljust(w) for p, w in zip(parts, widths)).rstrip()
    out = [line(headers), "-+-".join("-" * w for w in widths)]
    for row in cells:
        for k in range(max(len(c) for c in row)):
            out.append(line([c[k] if k < len(c) else "" for c in row]))
    return "\n".join(out)
