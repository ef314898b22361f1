"""A flight of stairs for the walking slinky: its geometry, its checks, and its boxes in a model.

The spring stands stacked on the top step with its base on z = 0 (where the generator builds it), its
axis on the world z axis. The flight descends along -x, so that the top segment (which the generator
puts at azimuth 0, on +x) is at the back of the stack, where a hand lifts the top coils over. Along the
walk coordinate u = -x, the top step's edge is at `edge_u_m`, step k (k = 1 .. steps - 1) runs from
edge_u_m + (k - 1) depth to edge_u_m + k depth with its top at -k height, and the floor, at -steps
height, runs on from the last step's edge. So the floor is the `steps`-th landing, and a spring that
reaches it has descended the whole flight.
"""

import dataclasses
import math

import mujoco
import numpy as np

from slinky_mj.errors import SlinkyInputError
from slinky_mj.model import generator
from slinky_mj.model.params import Slinky

# How far the top step runs back behind the spring, in outer diameters (it only has to hold the stack).
TOP_STEP_BACK_DIAMETERS = 2.0
# The flight's width across the walk, in outer diameters: a spring whose centre of mass leaves it has
# slid off sideways.
WIDTH_DIAMETERS = 4.0
# The stack's front rim stands this fraction of the coil radius behind the top step's edge.
SETBACK_RADIUS_FRACTION = 0.1
STAIR_RGBA = (0.55, 0.45, 0.35, 1.0)


@dataclasses.dataclass(frozen=True)
class Stairs:
    """`steps` steps of `height_m` and `depth_m`, below a top step whose edge is at u = `edge_u_m`."""

    height_m: float
    depth_m: float
    steps: int
    edge_u_m: float
    width_m: float
    back_m: float

    @classmethod
    def for_spring(cls, slinky: Slinky, *, height_m: float, depth_m: float, steps: int) -> "Stairs":
        """Stairs the stacked spring stands on, checked against it (one-line errors naming the flag)."""
        if not (isinstance(steps, int) and steps >= 1):
            raise SlinkyInputError(f"a flight needs at least one step (got --steps {steps!r}); pass --steps 1 or more")
        if not (math.isfinite(height_m) and height_m > 0):
            raise SlinkyInputError(f"step height must be > 0 (got {1e3 * height_m:g} mm); fix --step-height-mm")
        outer = slinky.outer_diameter_m
        if not (math.isfinite(depth_m) and depth_m >= outer):
            raise SlinkyInputError(
                f"a {1e3 * depth_m:g} mm step is shallower than the stacked spring ({1e3 * outer:.4g} mm across); "
                f"use --step-depth-mm {math.ceil(1e3 * outer)} or more")
        edge = 0.5 * outer + SETBACK_RADIUS_FRACTION * slinky.mean_radius_m
        return cls(height_m=height_m, depth_m=depth_m, steps=steps, edge_u_m=edge,
                   width_m=WIDTH_DIAMETERS * outer, back_m=TOP_STEP_BACK_DIAMETERS * outer)

    def landing_height_m(self, k: int) -> float:
        """The top surface of landing k (0: the top step, `steps`: the floor)."""
        return -k * self.height_m

    def landing_of(self, x_m: np.ndarray) -> np.ndarray:
        """The landing under each world x (0 .. steps)."""
        k = np.floor((-np.asarray(x_m) - self.edge_u_m) / self.depth_m).astype(int) + 1
        return np.clip(k, 0, self.steps)

    def add_to(self, spec: mujoco.MjSpec, *, friction: float, contact=None, floor: str = "floor") -> None:
        """The step boxes, and the floor moved down to the last landing. The boxes get the floor's
        friction and the spring's contact (`contact.ContactChoice`): a contact takes the larger friction
        and mixes the solref of its two geoms."""
        half_w = 0.5 * self.width_m
        total = self.steps * self.height_m
        top_len = self.back_m + self.edge_u_m
        boxes = [(self.edge_u_m - 0.5 * top_len, 0.5 * top_len, total)]
        boxes += [(self.edge_u_m + (k - 0.5) * self.depth_m, 0.5 * self.depth_m, total - k * self.height_m)
                  for k in range(1, self.steps)]
        for k, (cu, half_x, tall) in enumerate(boxes):
            spec.worldbody.add_geom(name=f"step_{k}", type=mujoco.mjtGeom.mjGEOM_BOX,
                                    pos=[-cu, 0.0, -total + 0.5 * tall], size=[half_x, half_w, 0.5 * tall],
                                    rgba=list(STAIR_RGBA), contype=1, conaffinity=1,
                                    friction=[friction, 0.0, 0.0])
            if contact is not None:
                geom = spec.geom(f"step_{k}")
                geom.solref, geom.solimp, geom.condim = contact.solref, list(contact.solimp), contact.condim
        spec.geom(floor).pos = [0.0, 0.0, -total]

    def aim_cameras(self, spec: mujoco.MjSpec, slinky: Slinky) -> None:
        """The cameras re-aimed at the flight: from the back of the stack to a step's depth and a diameter
        past the last step's edge (where a spring that walked the flight lands), and from the top of the
        stack to the floor."""
        outer = slinky.outer_diameter_m
        u_back, u_front = -0.5 * outer, self.edge_u_m + self.steps * self.depth_m + outer
        z_top, z_floor = slinky.axial_length_m, -self.steps * self.height_m
        centre = np.array([-0.5 * (u_back + u_front), 0.0, 0.5 * (z_top + z_floor)])
        generator.aim_cameras(spec, centre_m=centre, extent_m=max(u_front - u_back, z_top - z_floor),
                              depth_m=0.5 * outer, height_m=z_top - z_floor)

    def as_dict(self) -> dict:
        return {"step_height_m": self.height_m, "step_depth_m": self.depth_m, "steps": self.steps,
                "edge_u_m": self.edge_u_m, "width_m": self.width_m}
