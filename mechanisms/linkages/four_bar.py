"""The planar four-bar linkage, plug-in ``four-bar``.

Ground ``O C`` on the x-axis (``O`` at the origin), crank ``O P`` at ``O``, coupler ``P Q``,
rocker ``C Q`` at ``C``.  Coordinates: the crank and coupler angles (from the positive
x-axis, anticlockwise); the rocker becomes the distance equation ``|Q - C|**2 = rocker**2``.
Defaults 4, 2, 4, 2: a parallelogram linkage, whose two modes (parallelogram and
anti-parallelogram) meet at the two folded configurations.

Examples
--------
>>> s = FourBar().build()
>>> s.coordinates, len(s.equations)
(('theta_crank', 'theta_coupler'), 1)
>>> float(abs(s.residuals({"theta_crank": 1.0, "theta_coupler": 0.0})[0])) < 1e-12
True
"""

from __future__ import annotations

from ..base import LinkagePlugin, system_from_linkage
from ..errors import ParameterError
from ..model import Link, Linkage

__all__ = ["FourBar", "four_bar_linkage"]


def four_bar_linkage(ground=4, crank=2, coupler=4, rocker=2):
    """The four-bar as a :class:`~mechanisms.model.Linkage` with a ground frame."""
    return Linkage("four-bar", [
        Link("ground", {"O": (0, 0), "C": ("ground", 0)}),
        Link("crank", {"O": (0, 0), "P": ("crank", 0)}),
        Link("coupler", {"P": (0, 0), "Q": ("coupler", 0)}),
        Link("rocker", {"C": (0, 0), "Q": ("rocker", 0)})],
        frame={"ground": "ground"},
        parameters={"ground": ground, "crank": crank, "coupler": coupler, "rocker": rocker})


class FourBar(LinkagePlugin):
    """Four-bar with link lengths ``ground``, ``crank``, ``coupler``, ``rocker``.

    Modes are named generically from their characteristics (parallelogram,
    anti-parallelogram, ...).  Assembly branches (circuits) of Grashof linkages are not
    reported yet.
    """

    name = "four-bar"
    description = "planar four-bar linkage (ground, crank, coupler, rocker lengths)"
    parameters = {"ground": 4, "crank": 2, "coupler": 4, "rocker": 2}

    def build(self, **params):
        """The system in ``theta_crank, theta_coupler``.

        Raises
        ------
        ParameterError
            For a non-positive length.
        """
        p = self.resolve(params)
        if min(p.values()) <= 0:
            raise ParameterError(f"four-bar: link lengths must be positive, got {p}", piece=p)
        return system_from_linkage(four_bar_linkage(**p), distances=True,
                                   description=self.description)
