"""Cross-section properties of the wire: circle or flat ribbon (PHYSICS.md §2).

Axes of the section, as the continuum models use them:

* ``in-plane`` bending is bending in the plane of a coil, about an axis parallel to the spring axis.
  It governs the rotational wave (PHYSICS.md §2, first bullet).
* ``out-of-plane`` bending is about the in-plane normal (the radial direction of the coil).
* ``torsion`` is twist about the wire tangent; it governs axial stretching of the spring.

A ribbon has radial width ``b`` (in the coil plane) and axial thickness ``h`` (along the spring axis);
real Slinkys have ``b >= h``, an edge-wound spring ``b < h``. The formulas are `slinky_mj.model.derived`'s, the
same the MuJoCo model is tuned from: one section model for the simulation and every continuum model.
"""

from __future__ import annotations

import dataclasses
import math

from slinky_mj.model import derived

__all__ = ["Section", "circle_section", "ribbon_section"]

@dataclasses.dataclass(frozen=True)
class Section:
    """Geometric properties of a wire section, SI units.

    Attributes:
        area_m2: cross-section area A (m^2).
        second_moment_inplane_m4: I for bending in the coil plane (m^4); about the axis parallel to
            the spring axis.
        second_moment_out_m4: I for bending out of the coil plane (m^4); about the in-plane normal.
        torsion_constant_m4: Saint-Venant torsion constant J (m^4).
    """

    area_m2: float
    second_moment_inplane_m4: float
    second_moment_out_m4: float
    torsion_constant_m4: float

    def __post_init__(self) -> None:
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(
                    f"Section.{field.name} must be a positive finite number, got {value!r}; "
                    "build sections with circle_section() or ribbon_section()."
                )

    @property
    def polar_moment_m4(self) -> float:
        """Polar second moment I_inplane + I_out (m^4); rho times it is the torsional mass per length."""
        return self.second_moment_inplane_m4 + self.second_moment_out_m4


def circle_section(*, diameter_m: float) -> Section:
    """Solid circle of diameter d (m): A = pi d^2/4, I = pi d^4/64 about either axis, J = pi d^4/32."""
    if not (math.isfinite(diameter_m) and diameter_m > 0.0):
        raise ValueError(f"diameter_m must be positive, got {diameter_m!r} (wire diameter in metres).")
    i_in, i_out, j = derived.circle_second_moments(diameter_m)
    return Section(area_m2=math.pi * diameter_m**2 / 4.0, second_moment_inplane_m4=i_in,
                   second_moment_out_m4=i_out, torsion_constant_m4=j)


def ribbon_section(*, width_m: float, thickness_m: float) -> Section:
    """Flat ribbon of radial width b and axial thickness h (m), either the larger (PHYSICS.md §2).

    I_inplane = h b^3 / 12, I_out = b h^3 / 12, J ~= (w t^3 / 3)(1 - 0.63 t / w) with t, w the thinner and
    wider side (`derived.ribbon_second_moments`).
    """
    if not (math.isfinite(width_m) and math.isfinite(thickness_m) and width_m > 0 and thickness_m > 0):
        raise ValueError(
            f"width_m and thickness_m must be positive, got {width_m!r} and {thickness_m!r} (metres)."
        )
    i_in, i_out, j = derived.ribbon_second_moments(width_m, thickness_m)
    return Section(area_m2=width_m * thickness_m, second_moment_inplane_m4=i_in, second_moment_out_m4=i_out,
                   torsion_constant_m4=j)
