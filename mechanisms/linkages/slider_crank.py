"""The slider-crank, plug-in ``slider-crank``: the simplest linkage with a prismatic joint.

Geometry
--------
The ground carries the crank pivot ``O = (0, 0)`` and the slider's line ``y = offset``
(through ``E = (0, offset)``, direction ``(1, 0)``).  The crank ``O-P`` has length
``crank``, the coupler ``P-B`` length ``coupler``; ``B`` slides along the line (a pin in a
slot: the coupler turns about ``B``, as on a piston).  Coordinates: ``theta_crank``,
``theta_coupler`` and the slider's displacement ``x`` (the abscissa of ``B``)::

    x = crank cos(theta_crank) + coupler cos(theta_coupler)
    offset = crank sin(theta_crank) + coupler sin(theta_coupler)

Modes
-----
Generically one 1-DOF mode (the curve is irreducible).  In the isosceles case
``crank = coupler``, ``offset = 0`` the second equation says ``sin theta_coupler =
-sin theta_crank``, so ``theta_coupler = -theta_crank`` (the ordinary motion, ``x = 2 crank
cos theta_crank``) or ``theta_coupler = theta_crank + pi`` (``B`` stays at the crank pivot,
``x = 0`` for every crank angle: the slider is an inactive joint).  The two meet where
``cos theta_crank = 0``: at crank angles ``+-pi/2``, with ``x = 0`` and instantaneous DOF 2.

Examples
--------
>>> s = SliderCrank().build()
>>> s.coordinates
('theta_crank', 'theta_coupler', 'x')
>>> s.equations
(-x + 5*cos(theta_coupler) + 2*cos(theta_crank), 5*sin(theta_coupler) + 2*sin(theta_crank) - 1)
>>> [(j.name, j.kind) for j in s.joints]
[('O', 'R'), ('P', 'R'), ('piston', 'P'), ('piston_R', 'R')]
"""

from __future__ import annotations

from ..base import LinkagePlugin, system_from_linkage
from ..model import Link, Linkage, Slider

__all__ = ["SliderCrank", "slider_crank_linkage"]


def slider_crank_linkage(crank=2, coupler=5, offset=1):
    """The slider-crank as a :class:`~mechanisms.model.Linkage` (ground fixed).

    Examples
    --------
    >>> lk = slider_crank_linkage()
    >>> lk.generic_dof(), [s.name for s in lk.sliders], lk.sliders[0].moving
    (1, ['piston'], 'coupler')
    """
    links = [Link("ground", {"O": (0, 0), "E": (0, "offset")}),
             Link("crank", {"O": (0, 0), "P": ("crank", 0)}),
             Link("coupler", {"P": (0, 0), "B": ("coupler", 0)})]
    piston = Slider("piston", point="B", guide="ground", through="E", direction=(1, 0),
                    variable="x")
    return Linkage("slider-crank", links, frame={"ground": "ground"},
                   parameters={"crank": crank, "coupler": coupler, "offset": offset},
                   sliders=[piston])


class SliderCrank(LinkagePlugin):
    """Slider-crank: parameters ``crank``, ``coupler``, ``offset`` (see the module docstring).

    ``crank = coupler`` with ``offset = 0`` is the isosceles slider-crank (two modes).
    """

    name = "slider-crank"
    description = ("slider-crank (crank O-P, coupler P-B, B sliding on the line y = offset); "
                   "parameters crank, coupler, offset (crank = coupler, offset = 0: two modes)")
    parameters = {"crank": 2, "coupler": 5, "offset": 1}

    def build(self, **params):
        """The :class:`~mechanisms.base.MechanismSystem` (plane: crank and coupler angles)."""
        p = self.resolve(params)
        lk = slider_crank_linkage(p["crank"], p["coupler"], p["offset"])
        # both angles kept (no distance equation): the plane plot is crank against coupler
        return system_from_linkage(lk, distances=False, plane=("theta_crank", "theta_coupler"),
                                   mode_namer=self.name_mode, description=self.description)

    def name_mode(self, mode):
        """``"slider at rest"`` when the slider is an inactive joint, else ``"slider-crank
        motion"`` (ids by position)."""
        if "piston" in mode.get("inactive_joints", ()):
            return None, "slider at rest"
        return None, "slider-crank motion"
