"""The parameter model: frozen, validated dataclasses in SI units.

A `Slinky` is the physical spring (coil geometry, wire section, material). `ModelOptions` are the
choices made when turning it into a MuJoCo model (discretisation, gravity, contact, damping, backend,
time step). Both validate on construction and raise `SlinkyInputError` with a message that says how
to fix the input. Sweeps vary them with `dataclasses.replace`, which re-validates.
"""

import dataclasses
import math
from typing import Optional, Union

from slinky_mj.model import derived, dissipation, loss
from slinky_mj.errors import SlinkyInputError

# A segment that spans more than 1/6 of a turn no longer approximates the circle: its chord is 5 %
# shorter than the arc and the bending springs see a polygon, not a coil.
MIN_SEGMENTS_PER_TURN = 6


def _positive(name: str, value: float, flag: str) -> None:
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
        shown = f"{value * 1e3:g} mm" if flag.endswith("-mm") and isinstance(value, (int, float)) else repr(value)
        raise SlinkyInputError(f"{name} must be a positive number (got {shown}); pass a value > 0 to {flag}")


@dataclasses.dataclass(frozen=True)
class CircularSection:
    """Round wire of diameter `wire_diameter_m`."""

    wire_diameter_m: float

    def __post_init__(self):
        _positive("wire diameter", self.wire_diameter_m, "--wire-diameter-mm")

    @property
    def radial_width_m(self) -> float:
        return self.wire_diameter_m

    @property
    def axial_thickness_m(self) -> float:
        return self.wire_diameter_m

    @property
    def area_m2(self) -> float:
        return math.pi * self.wire_diameter_m**2 / 4.0

    @property
    def second_moments_m4(self) -> tuple[float, float, float]:
        """(I_inplane, I_out, J) in m^4."""
        return derived.circle_second_moments(self.wire_diameter_m)

    @property
    def polar_radius_of_gyration_m(self) -> float:
        """sqrt((I1 + I2) / A): the section's radius of gyration about the wire tangent."""
        return self.wire_diameter_m / (2.0 * math.sqrt(2.0))


@dataclasses.dataclass(frozen=True)
class RibbonSection:
    """Flat ribbon (as real Slinkys are made): radial width b, axial thickness h."""

    radial_width_m: float
    axial_thickness_m: float

    def __post_init__(self):
        _positive("ribbon width", self.radial_width_m, "--ribbon-width-mm")
        _positive("ribbon thickness", self.axial_thickness_m, "--ribbon-thickness-mm")

    @property
    def area_m2(self) -> float:
        return self.radial_width_m * self.axial_thickness_m

    @property
    def second_moments_m4(self) -> tuple[float, float, float]:
        """(I_inplane, I_out, J) in m^4."""
        return derived.ribbon_second_moments(self.radial_width_m, self.axial_thickness_m)

    @property
    def polar_radius_of_gyration_m(self) -> float:
        return math.sqrt((self.radial_width_m**2 + self.axial_thickness_m**2) / 12.0)


Section = Union[CircularSection, RibbonSection]


# A material named by its moduli alone (`--young-pa`) keeps the loss factor and restitution of the material it
# replaces (the CLI passes them on); these are the values for a `Material` built with neither: a polymer's
# order of magnitude (`presets.MATERIALS` gives each material's with its source).
DEFAULT_LOSS_FACTOR = 0.05
DEFAULT_RESTITUTION = 0.6


@dataclasses.dataclass(frozen=True)
class Material:
    """Linear elastic, isotropic material, with the two numbers that say how it loses energy.

    loss_factor: eta, the energy dissipated per radian of a cycle over the energy stored (tan delta), taken
      as independent of frequency (`slinky_mj.model.dissipation`).
    restitution: e, the rebound speed over the approach speed when two wires of it meet.
    """

    name: str
    young_pa: float
    shear_pa: float
    density_kg_m3: float
    loss_factor: float = DEFAULT_LOSS_FACTOR
    restitution: float = DEFAULT_RESTITUTION

    def __post_init__(self):
        _positive("Young's modulus", self.young_pa, "--young-pa")
        _positive("shear modulus", self.shear_pa, "--shear-pa")
        _positive("density", self.density_kg_m3, "--density-kg-m3")
        dissipation.check_loss_factor(self.loss_factor, "--loss-factor")
        dissipation.check_restitution(self.restitution, "--restitution")
        nu = self.poisson
        if not 0.0 <= nu < 0.5:
            raise SlinkyInputError(
                f"E = {self.young_pa:.4g} Pa and G = {self.shear_pa:.4g} Pa imply Poisson's ratio {nu:.3f}, "
                "outside [0, 0.5); give G between E/3 and E/2, or pass --poisson instead of --shear-pa")

    @classmethod
    def from_poisson(cls, *, name: str, young_pa: float, poisson: float, density_kg_m3: float,
                     **losses) -> "Material":
        """G = E / (2 (1 + nu)); `losses`: loss_factor, restitution."""
        if not (isinstance(poisson, (int, float)) and 0.0 <= poisson < 0.5):
            raise SlinkyInputError(f"Poisson's ratio must be in [0, 0.5) (got {poisson!r}); fix --poisson")
        _positive("Young's modulus", young_pa, "--young-pa")
        return cls(name=name, young_pa=young_pa, shear_pa=young_pa / (2.0 * (1.0 + poisson)),
                   density_kg_m3=density_kg_m3, **losses)

    @property
    def poisson(self) -> float:
        return self.young_pa / (2.0 * self.shear_pa) - 1.0


@dataclasses.dataclass(frozen=True)
class Slinky:
    """A helical spring: mean coil radius, turns, pitch, wire section and material.

    `pitch_m=None` means a stacked slinky whose coils touch: pitch = axial thickness of the wire.
    """

    name: str
    mean_radius_m: float
    turns: float
    section: Section
    material: Material
    pitch_m: Optional[float] = None

    def __post_init__(self):
        _positive("mean coil radius", self.mean_radius_m, "--mean-radius-mm")
        _positive("number of turns", self.turns, "--turns")
        if self.pitch_m is not None:
            _positive("pitch", self.pitch_m, "--pitch-mm")
            if self.pitch_m < self.section.axial_thickness_m * (1 - 1e-9):
                raise SlinkyInputError(
                    f"pitch {self.pitch_m * 1e3:.3g} mm is smaller than the wire's axial thickness "
                    f"{self.section.axial_thickness_m * 1e3:.3g} mm, so coils would overlap; "
                    "raise --pitch-mm or omit it for a stacked slinky")
        if self.section.radial_width_m >= self.mean_radius_m:
            raise SlinkyInputError(
                f"wire radial width {self.section.radial_width_m * 1e3:.3g} mm is not smaller than the mean coil "
                f"radius {self.mean_radius_m * 1e3:.3g} mm; the coil would close on its axis. "
                "Use a thinner wire or a larger radius")

    @classmethod
    def from_diameters(cls, *, name: str, outer_diameter_m: float, inner_diameter_m: float, turns: float,
                       section: Section, material: Material, pitch_m: Optional[float] = None) -> "Slinky":
        """Mean radius from outer and inner diameter: R = (OD + ID) / 4."""
        _positive("outer diameter", outer_diameter_m, "--outer-diameter-mm")
        _positive("inner diameter", inner_diameter_m, "--inner-diameter-mm")
        if inner_diameter_m >= outer_diameter_m:
            raise SlinkyInputError(
                f"inner diameter {inner_diameter_m * 1e3:.4g} mm must be smaller than outer diameter "
                f"{outer_diameter_m * 1e3:.4g} mm; swap or fix --inner-diameter-mm/--outer-diameter-mm")
        return cls(name=name, mean_radius_m=(outer_diameter_m + inner_diameter_m) / 4.0, turns=turns,
                   section=section, material=material, pitch_m=pitch_m)

    # Derived quantities; each defers to a cited pure function in `derived`.
    @property
    def effective_pitch_m(self) -> float:
        return self.section.axial_thickness_m if self.pitch_m is None else self.pitch_m

    @property
    def stacked(self) -> bool:
        return self.pitch_m is None or math.isclose(self.pitch_m, self.section.axial_thickness_m, rel_tol=1e-9)

    @property
    def axial_length_m(self) -> float:
        """Axial extent of the wire centreline, N p (the seed's L0 for a stacked slinky)."""
        return self.turns * self.effective_pitch_m

    @property
    def outer_diameter_m(self) -> float:
        """Across the coils' outer rims, 2 R + the section's radial width (the stack's footprint)."""
        return 2.0 * self.mean_radius_m + self.section.radial_width_m

    @property
    def wire_length_m(self) -> float:
        return derived.wire_length_m(mean_radius_m=self.mean_radius_m, pitch_m=self.effective_pitch_m,
                                     turns=self.turns)

    @property
    def helix_angle_rad(self) -> float:
        return derived.helix_angle_rad(mean_radius_m=self.mean_radius_m, pitch_m=self.effective_pitch_m)

    @property
    def mass_kg(self) -> float:
        return derived.mass_kg(density_kg_m3=self.material.density_kg_m3, area_m2=self.section.area_m2,
                               wire_length_m=self.wire_length_m)

    @property
    def torsion_rate_n_m_per_rad(self) -> float:
        return derived.torsion_rate_n_m_per_rad(
            young_pa=self.material.young_pa, inplane_second_moment_m4=self.section.second_moments_m4[0],
            wire_length_m=self.wire_length_m)

    @property
    def axial_rate_n_per_m(self) -> float:
        return derived.axial_rate_n_per_m(
            shear_pa=self.material.shear_pa, torsion_constant_m4=self.section.second_moments_m4[2],
            wire_length_m=self.wire_length_m, mean_radius_m=self.mean_radius_m)

    @property
    def wire_wave_speed_m_s(self) -> float:
        return derived.wire_wave_speed_m_s(
            young_pa=self.material.young_pa, inplane_second_moment_m4=self.section.second_moments_m4[0],
            density_kg_m3=self.material.density_kg_m3, area_m2=self.section.area_m2,
            mean_radius_m=self.mean_radius_m)

    def twisted_radius_m(self, twist_turns: float) -> float:
        return derived.twisted_radius_m(radius_m=self.mean_radius_m, turns=self.turns, twist_turns=twist_turns)

    def twisted_length_m(self, twist_turns: float) -> float:
        return derived.twisted_length_m(length_m=self.axial_length_m, turns=self.turns, twist_turns=twist_turns)


BACKENDS = ("subtree", "chain")
# `implicitfast` (default): explicit in the springs (no numerical damping) with armature on the stiff local
#   modes, implicit in damping; contacts with a restitution (`slinky_mj.model.timestep`, `contact`);
# `discrete`: implicit in joint stiffness and constraints (large steps, dissipates unresolved modes, plastic
#   contacts): the default before the dissipation was made physical, kept as the reference for that;
# `euler`: MuJoCo's semi-implicit Euler, conservative, needs a step below the explicit stability limit.
INTEGRATORS = ("implicitfast", "discrete", "euler")
# MuJoCo's XML parser (tinyxml2) refuses elements nested deeper than 500, and a serial chain nests one
# body per segment inside <mujoco><worldbody>; keep a margin for the enclosing elements.
MAX_CHAIN_SEGMENTS = 480
# Size guard: above this many segments a model is refused unless `allow_large` (--allow-large). The 80-turn
# metal Slinky at 24 per turn has 1,920. MuJoCo's arena per MjData was measured to grow as about
# bodies^1.8 (0.12 GB at 300 bodies, 1.1 GB at 1,200, 3.8 GB at 2,400, MuJoCo 4.1.0), so 5,000 segments
# (about 6,300 bodies) is already about 20 GB, near this machine's memory.
MAX_SEGMENTS = 5000
ARENA_BYTES_AT_300_BODIES = 1.24e8
ARENA_BODY_EXPONENT = 1.8


def memory_estimate_bytes(segments: int) -> float:
    """MuJoCo's arena for one MjData of a subtree model with this many segments (measured scaling)."""
    bodies = 1.25 * segments
    return ARENA_BYTES_AT_300_BODIES * (bodies / 300.0) ** ARENA_BODY_EXPONENT


@dataclasses.dataclass(frozen=True)
class ModelOptions:
    """How a `Slinky` becomes a MuJoCo model.

    Damping, physically:
      material_damping_s: Kelvin-Voigt internal friction of the wire, as a retardation time tau. Every
        joint spring k gets damping k * tau, so it acts on relative motion only, and a mode of angular
        frequency w loses energy at a loss factor eta = w * tau (higher modes decay faster).
      air_damping_per_s: absolute damping gamma of seed eq. 19, like air drag on each coil: a
        linear drag on each segment's velocity and angular velocity relative to the world, scaled so
        every mode of the rigid-ring rotation decays as exp(-gamma t / 2) (seed eq. 21).
      fixed_base_turns: turns at the base taped to the world (seed §2.2); 0 clamps only the base end.
      free_base: the base segment gets a free joint instead of the clamp (for hang-and-drop).
      integrator: see `INTEGRATORS` and `slinky_mj.model.timestep`.
      friction: Coulomb coefficient of coil-to-coil (and coil-to-floor) contact. Takes a fixed
        amplitude per half swing, so the envelope decays linearly (PHYSICS §4).
      closing_speed_m_s: the largest speed at which coils are expected to close on each other (m/s).
        It caps the step so that a coil moves at most a fraction of the wire's thickness per step and
        cannot pass through its neighbour (`slinky_mj.model.timestep`). The drop protocol sets it from the
        collapse's closed form; None leaves the step to the springs. It also sets the contact's time
        constant (`slinky_mj.model.contact`).
      contact_timeconst_s, contact_dampratio: the contact spring-damper of every contact (coil to coil,
        coil to floor), in seconds and as a damping ratio. None: the time constant from the wire's
        thickness and the closing speed, the damping ratio from the restitution (`slinky_mj.model.contact.
        choose`). Never scaled with the step; the step is capped to resolve it.
      restitution: the coefficient of restitution of an impact between coils, in [0, 1]; None: the
        material's (`Material.restitution`). 1 is elastic, 0 plastic.
      loss_factor: the wire's loss factor eta (>= 0, 0 turns it off); None: the material's
        (`Material.loss_factor`). How it reaches the hinges is `loss_model`.
      loss_model: "kelvin-voigt" (the default): hinge damping with the loss factor at the rotational
        fundamental, growing in proportion to the frequency above it (`slinky_mj.model.dissipation`);
        "constant": a Prony series of Maxwell branches on every hinge, the loss factor flat within a few
        percent from the fundamental to the segments' own modes (`slinky_mj.model.loss`).
      allow_large: build a model above the `MAX_SEGMENTS` size guard.

    Segments per turn: 24 by default. Each segment carries the mass distribution of the arc it stands for
    (`backends.common.SegmentProperties.inertial`), so the rotational waves converge fast: the 10-turn
    free-space f1 is within 0.17 % of `continuum.fe3d` at 24 a turn and 0.07 % at 12 (0.77 % and 2.5 % with
    chord inertia), and the seed setup's first swing at 3 turns is -2.20 turns at 8, 12, 16 and 24 a turn
    alike. 12 a turn is not the default although the seed's demo then runs 1.35x faster: its 12-gon coils
    touch 1.65x as often after release (63 against 38 contacts on average) and that run stopped at 0.73 s
    against 1.61 s (BENCHMARKS.md). The axial rate G J / (S R^2) is 2.0 % low at 12 a turn,
    0.55 % at 24.
    """

    segments_per_turn: int = 24
    gravity: bool = True
    contact: bool = True
    friction: float = 0.3
    material_damping_s: float = 0.0
    air_damping_per_s: float = 0.0
    fixed_base_turns: float = 0.0
    free_base: bool = False
    backend: str = "subtree"
    integrator: str = "implicitfast"
    timestep_s: Optional[float] = None
    closing_speed_m_s: Optional[float] = None
    contact_timeconst_s: Optional[float] = None
    contact_dampratio: Optional[float] = None
    restitution: Optional[float] = None
    loss_factor: Optional[float] = None
    loss_model: str = "kelvin-voigt"
    allow_large: bool = False

    def __post_init__(self):
        if not isinstance(self.segments_per_turn, int) or self.segments_per_turn < MIN_SEGMENTS_PER_TURN:
            raise SlinkyInputError(
                f"segments per turn must be an integer >= {MIN_SEGMENTS_PER_TURN} (got {self.segments_per_turn!r}); "
                "fewer cannot represent a coil. Raise --segments-per-turn")
        if not (math.isfinite(self.friction) and self.friction >= 0):
            raise SlinkyInputError(f"friction must be >= 0 (got {self.friction!r}); fix --friction")
        for name, value, flag in (("material damping", self.material_damping_s, "--material-damping-s"),
                                  ("air damping", self.air_damping_per_s, "--air-damping-per-s"),
                                  ("fixed base turns", self.fixed_base_turns, "--fixed-base-turns")):
            if not (math.isfinite(value) and value >= 0):
                raise SlinkyInputError(f"{name} must be >= 0 (got {value!r}); fix {flag}")
        if self.integrator not in INTEGRATORS:
            raise SlinkyInputError(f"unknown integrator {self.integrator!r}; choose one of {', '.join(INTEGRATORS)}")
        if self.backend not in BACKENDS:
            raise SlinkyInputError(f"unknown backend {self.backend!r}; choose one of {', '.join(BACKENDS)}")
        if self.timestep_s is not None:
            _positive("time step", self.timestep_s, "--timestep-s")
        if self.closing_speed_m_s is not None:
            _positive("closing speed", self.closing_speed_m_s, "--closing-speed-m-s")
        if self.contact_timeconst_s is not None:
            _positive("contact time constant", self.contact_timeconst_s, "--contact-timeconst-s")
        if self.contact_dampratio is not None:
            _positive("contact damping ratio", self.contact_dampratio, "--contact-dampratio")
        if self.restitution is not None:
            dissipation.check_restitution(self.restitution, "--restitution")
        if self.loss_factor is not None:
            dissipation.check_loss_factor(self.loss_factor, "--loss-factor")
        loss.check_loss_model(self.loss_model, "--loss-model")

    def restitution_of(self, slinky: Slinky) -> float:
        """The restitution this model uses: the option's, else the material's."""
        return slinky.material.restitution if self.restitution is None else self.restitution

    def loss_factor_of(self, slinky: Slinky) -> float:
        """The loss factor this model uses: the option's, else the material's."""
        return slinky.material.loss_factor if self.loss_factor is None else self.loss_factor

    def dissipates(self, slinky: Slinky) -> bool:
        """Whether anything physical takes energy from the spring: friction or an impact's loss (with contact),
        the loss factor, material damping or air. False makes a Hamiltonian system."""
        contact_loss = self.contact and (self.friction > 0 or self.restitution_of(slinky) < 1.0
                                         or (self.contact_dampratio or 0.0) > 0)
        return bool(contact_loss or self.loss_factor_of(slinky) > 0 or self.material_damping_s > 0
                    or self.air_damping_per_s > 0)

    def check_against(self, slinky: Slinky) -> None:
        """Validate options that depend on the spring."""
        if self.backend == "subtree" and self.integrator == "euler":
            raise SlinkyInputError("the subtree backend's welds need the discrete integrator; "
                                   "use --backend chain for --integrator euler")
        nseg = round(slinky.turns * self.segments_per_turn)
        if nseg > MAX_SEGMENTS and not self.allow_large:
            raise SlinkyInputError(
                f"{slinky.turns:g} turns at {self.segments_per_turn} segments per turn is {nseg:,} segments, above "
                f"the {MAX_SEGMENTS:,} guard (about {memory_estimate_bytes(nseg) / 1e9:.3g} GB per simulation); "
                "use fewer --turns or --segments-per-turn, or pass --allow-large to build it anyway")
        if self.backend == "chain" and nseg > MAX_CHAIN_SEGMENTS:
            raise SlinkyInputError(
                f"the chain backend nests one body per segment and MJCF allows at most {MAX_CHAIN_SEGMENTS} "
                f"(this spring needs {nseg}); choose a faster --backend or fewer --segments-per-turn")
        if self.free_base and self.fixed_base_turns > 0:
            raise SlinkyInputError("a free base cannot have --fixed-base-turns; set it to 0")
        if self.fixed_base_turns > slinky.turns - 1:
            raise SlinkyInputError(
                f"--fixed-base-turns {self.fixed_base_turns:g} leaves less than one free turn of a "
                f"{slinky.turns:g}-turn spring; use at most {slinky.turns - 1:g}")
