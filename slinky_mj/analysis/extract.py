"""Plain data out of a recorded run, and every continuum model evaluated on that run's geometry and times.

Two halves, both free of file I/O (a :class:`slinky_mj.runfile.Run` is read by the caller):

* **Extraction.** :func:`rotation_profile` (theta(x, t) of the wire vertices or of the coil markers),
  :func:`side_view` (what the ``side`` camera sees), :func:`top_angle`, and :func:`run_geometry` (the
  spring the theory should describe: free turns, wire length S, axial length L and twist Theta at
  release).  Times are release-relative: t = 0 at release, only released frames are kept.
* **Models.** :func:`predict_seed`, :func:`predict_linear`, :func:`predict_nonlinear` and
  :func:`predict_fe3d` evaluate :mod:`slinky_mj.analysis.continuum` on the run's points and times and return a
  :class:`ModelPrediction`: the top angle theta_top(t), theta(x, t) on the run's points, the wave speed
  along the wire, the axial front speed and f1.

Coordinates.  s is the wire coordinate of a point, 0 at the theory's fixed base (the first vertex above
any ``fixed_base_turns``) and S at the free top; vertices of the chain are evenly spaced in s (the helix
is cut into equal arcs, :mod:`slinky_mj.model.helix`).  The *axial coordinate* x = s L / S is the height that
point would have on a uniformly pitched helix of the run's axial length L at release.  The models are
evaluated at x (or s), not at the measured heights, because a short twisted spring tilts its coils: the
measured heights of successive vertices need not even increase (3 turns twisted half a turn), while the
1D theories need one height per material point.  The measured heights are kept in the profile.

Side view.  The ``side`` camera looks along +y, so a point's lateral image coordinate is its world x.
Markers sit at azimuth 3 pi / 2 (the -y side) at rest, so a marker turned by theta is seen at
x = R cos(3 pi / 2 + theta) = R sin(theta) (PHYSICS.md §3, last bullet; seed eq. 10 is its small-angle
form R theta).
"""

from __future__ import annotations

import dataclasses
import json
import math
from typing import Optional

import numpy as np
import scipy.interpolate

from slinky_mj.model import derived, helix as helix_lib
from slinky_mj.analysis import coils, measures
from slinky_mj.analysis.continuum import coupled, fe3d, fitting, linear, nonlinear, seed
from slinky_mj.analysis.continuum import section as section_lib
from slinky_mj.analysis.continuum._modal import released_mode_response
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import CircularSection, Material, ModelOptions, RibbonSection, Slinky

__all__ = [
    "MODEL_NAMES",
    "SEED_MODES",
    "LINEAR_MODES",
    "NONLINEAR_CELLS_PER_TURN",
    "NONLINEAR_MIN_CELLS",
    "NONLINEAR_COURANT",
    "FE3D_ELEMENTS_PER_TURN",
    "FE3D_MODES",
    "RunGeometry",
    "RotationProfile",
    "SideView",
    "TopAngle",
    "ModelPrediction",
    "slinky_from_run",
    "options_from_run",
    "run_geometry",
    "rotation_profile",
    "side_view",
    "top_angle",
    "integrator_kelvin_voigt_time_s",
    "predict_seed",
    "predict_linear",
    "predict_nonlinear",
    "predict_fe3d",
    "predict_coupled",
    "predict_seed_coupled",
]

MODEL_NAMES = ("seed", "linear", "nonlinear", "fe3d", "seed_coupled", "coupled")
"""The continuum models, in the order reports list them."""

SEED_MODES = 200
"""Terms of seed eq. 11/19; its coefficients fall like 1/k, so the tail is Gibbs ringing at any count."""
LINEAR_MODES = 400
"""Terms of the damped linear series; truncation error <= 2 Theta / (pi^2 400) = 5e-4 Theta."""
NONLINEAR_CELLS_PER_TURN = 40
"""Cells of the 1D nonlinear solver per free turn: 9 mm cells on the seed's coil, finer than the chain
(24 segments per turn at most in practice), and a 10-turn release runs in about a second."""
NONLINEAR_MIN_CELLS = 100
"""Floor on the cell count for short springs, where the top's strain jump needs resolving."""
NONLINEAR_COURANT = 0.5
"""Leapfrog needs c dt / h <= 1 at all times; the speed changes with the strain after release."""
FE3D_ELEMENTS_PER_TURN = 24
"""Frame elements per turn: the rotational modes move by 0.15-0.2 % from 48 to 96 per turn
(tests/test_continuum_fe3d.py) and 24 stays within about 1 %, for a model that solves in well under a
second at 10 turns."""
FE3D_MODES = 30
"""Modes kept in the fe3d release: 30 carry 95.8 % of a 10-turn top's response (fe3d tests)."""


# ----------------------------------------------------------------------------------------------------
# Extraction


def slinky_from_run(run) -> Slinky:
    """The :class:`~slinky_mj.model.params.Slinky` a run simulated, rebuilt from ``run.params["slinky"]``.

    Raises SlinkyInputError if the run's parameters do not describe a spring (a foreign or damaged file).
    """
    try:
        data = dict(run.params["slinky"])
        section_data = dict(data.pop("section"))
        kind = section_data.pop("kind")
        material = Material(**data.pop("material"))
    except (KeyError, TypeError) as exc:
        raise SlinkyInputError(
            f"run {str(run.dir)!r} does not record its spring parameters ({exc}); rerun it with this slinky_mj version"
        ) from exc
    sections = {"CircularSection": CircularSection, "RibbonSection": RibbonSection}
    if kind not in sections:
        raise SlinkyInputError(
            f"run {str(run.dir)!r} has an unknown wire section {kind!r}; rerun it with this slinky_mj version"
        )
    return Slinky(section=sections[kind](**section_data), material=material, **data)


def options_from_run(run) -> ModelOptions:
    """The :class:`~slinky_mj.model.params.ModelOptions` a run was built with, from ``run.params["options"]``."""
    try:
        return ModelOptions(**run.params["options"])
    except (KeyError, TypeError) as exc:
        raise SlinkyInputError(
            f"run {str(run.dir)!r} does not record its model options ({exc}); rerun it with this slinky_mj version"
        ) from exc


@dataclasses.dataclass(frozen=True)
class RunGeometry:
    """The spring the continuum theories should describe, as the run left it at release.

    Attributes:
        slinky: the simulated spring, all of it.
        options: the model options of the run.
        free_turns: turns above the fixed base, N0 of the theories.
        wire_length_m: S of those turns (m); constant under twist.
        axial_length_m: L, height of the top vertex above the base vertex at release (m).
        twist_rad: Theta, the top angle at release (rad); the commanded twist up to the servo's lag.
        twist_turns_commanded: the protocol's twist (turns).
        radius_at_release_m: mean distance of the free vertices from the axis at release (m).
        base_vertex: index of the vertex at s = 0 (the first free one).
        num_segments: segments of the chain (vertices - 1).
        segments_per_turn: of the chain.
        timestep_s: the simulation step (s), or None if the run does not record it.
        integrator: MuJoCo integrator name, or None.
    """

    slinky: Slinky
    options: ModelOptions
    free_turns: float
    wire_length_m: float
    axial_length_m: float
    twist_rad: float
    twist_turns_commanded: float
    radius_at_release_m: float
    base_vertex: int
    num_segments: int
    segments_per_turn: int
    timestep_s: Optional[float]
    integrator: Optional[str]

    @property
    def free_slinky(self) -> Slinky:
        """The free part as a spring of its own (``free_turns`` turns), the one the models describe."""
        return dataclasses.replace(self.slinky, turns=self.free_turns)

    @property
    def twist_turns(self) -> float:
        """Theta / (2 pi), the measured twist (turns)."""
        return self.twist_rad / (2.0 * math.pi)

    @property
    def wire_wave_speed_m_s(self) -> float:
        """c_wire = sqrt(E I_inplane / (rho A)) / R0 (m/s), the untwisted linear speed (PHYSICS.md §3)."""
        return self.slinky.wire_wave_speed_m_s

    @property
    def linear_period_s(self) -> float:
        """4 S / c_wire (s): the period of the linear model's fundamental (`derived.rotational_frequency_hz`)."""
        return 1.0 / derived.rotational_frequency_hz(wire_wave_speed_m_s=self.wire_wave_speed_m_s,
                                                    wire_length_m=self.wire_length_m)

    def wire_coordinate_m(self, vertex_index) -> np.ndarray:
        """s (m) of vertices, same shape; 0 at ``base_vertex``."""
        arc = self.slinky.wire_length_m / self.num_segments
        return (np.asarray(vertex_index, dtype=float) - self.base_vertex) * arc

    def axial_coordinate_m(self, wire_coordinate_m) -> np.ndarray:
        """x = s L / S (m): the height on a uniformly pitched helix of the release length L."""
        return linear.axial_position_m(
            wire_coordinate_m, axial_length_m=self.axial_length_m, wire_length_m=self.wire_length_m
        )


def _released(run) -> np.ndarray:
    mask = run.released
    if not mask.any():
        raise SlinkyInputError(
            f"run {str(run.dir)!r} has no frames after release (interrupted while preparing?); rerun it"
        )
    return mask


def run_geometry(run) -> RunGeometry:
    """Geometry and twist of a twist-and-release run at release.

    Raises SlinkyInputError for any other protocol (a drop run has no twist to release).
    """
    protocol = run.params.get("protocol", {})
    if protocol.get("name") != "twist":
        raise SlinkyInputError(
            f"run {str(run.dir)!r} is a {protocol.get('name')!r} run; the continuum comparison needs a "
            "twist-and-release run (`slinky-mj simulate --protocol twist`)"
        )
    slinky = slinky_from_run(run)
    options = options_from_run(run)
    released = _released(run)
    first = int(np.flatnonzero(released)[0])
    heights = run["wire_height_m"][first]
    num_segments = heights.size - 1
    num_fixed = fixed_segments(slinky, fixed_base_turns=options.fixed_base_turns, num_segments=num_segments)
    free_turns = slinky.turns * (num_segments - num_fixed) / num_segments
    step = _step_choice(run)
    timestep = step.get("timestep_s", run.summary.get("timestep_s"))
    return RunGeometry(
        slinky=slinky, options=options, free_turns=free_turns,
        wire_length_m=free_wire_length_m(slinky, fixed_base_turns=options.fixed_base_turns, num_segments=num_segments),
        axial_length_m=float(heights[-1] - heights[num_fixed]),
        twist_rad=float(run["top_angle_rad"][first]),
        twist_turns_commanded=float(protocol.get("twist_turns", float("nan"))),
        radius_at_release_m=float(np.mean(run["wire_radius_m"][first][num_fixed + 1:])),
        base_vertex=num_fixed, num_segments=num_segments, segments_per_turn=options.segments_per_turn,
        timestep_s=None if timestep is None else float(timestep),
        integrator=step.get("integrator", run.summary.get("integrator")),
    )


def fixed_segments(slinky: Slinky, *, fixed_base_turns: float, num_segments: int) -> int:
    """The chain's segments in the taped base turns (`ModelOptions.fixed_base_turns`), below the free part."""
    return int(round(fixed_base_turns / slinky.turns * num_segments))


def free_wire_length_m(slinky: Slinky, *, fixed_base_turns: float, num_segments: int) -> float:
    """S of the free part (m): the wire above the taped base turns, on a chain of `num_segments` segments
    (`RunGeometry.wire_length_m`; the live run's early end reads the same, `protocols.TwistRelease`)."""
    fixed = fixed_segments(slinky, fixed_base_turns=fixed_base_turns, num_segments=num_segments)
    return slinky.wire_length_m * (num_segments - fixed) / num_segments


def _step_choice(run) -> dict:
    """The recorded time-step choice (``step_json``), or {} for a run that does not carry it."""
    text = getattr(run, "attrs", {}).get("step_json")
    if not text:
        return run.summary.get("step_choice") or {}
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise SlinkyInputError(f"run {str(run.dir)!r} has an unreadable step record ({exc}); rerun it") from exc


@dataclasses.dataclass(frozen=True)
class RotationProfile:
    """theta(x, t): rotation about the spring axis of points along the wire, after release.

    Attributes:
        time_s: release-relative times (s), shape (nt,), time_s[0] = 0.
        theta_rad: rotation from rest, unwrapped (rad), shape (nt, n).
        height_m: measured axial height above the base vertex (m), shape (nt, n).
        wire_coordinate_m: s of each point (m), shape (n,), increasing, 0 at the fixed base.
        axial_coordinate_m: x = s L / S (m), shape (n,) (module docstring).
        vertex_index: the chain vertex of each point, shape (n,).
        points: "wire" (every free vertex) or "coils" (the coil markers' vertices).
    """

    time_s: np.ndarray
    theta_rad: np.ndarray
    height_m: np.ndarray
    wire_coordinate_m: np.ndarray
    axial_coordinate_m: np.ndarray
    vertex_index: np.ndarray
    points: str


def rotation_profile(run, *, points: str = "coils", geometry: Optional[RunGeometry] = None) -> RotationProfile:
    """theta(x, t) of a run, per coil marker (``points="coils"``) or per wire vertex (``"wire"``).

    ``"coils"`` gives one point per coil, as the seed's markings; ``"wire"`` keeps every vertex from the
    fixed base up (the base vertex, theta = 0, included), so a kymograph or a front has the chain's
    resolution.  Both are azimuths about the fixed axis; ``"wire_about_centres"`` gives every vertex's
    rotation about its own coil centre instead (:mod:`slinky_mj.analysis.coils`), the twist without the
    coils' sideways motion.  ``geometry`` saves recomputing :func:`run_geometry`.
    """
    geometry = geometry or run_geometry(run)
    released = _released(run)
    base_height = run["wire_height_m"][released][0, geometry.base_vertex]
    if points in ("wire", "wire_about_centres"):
        theta = run["wire_theta_rad"][released]
        heights = run["wire_height_m"][released]
        if points == "wire_about_centres":
            wire = wire_points_m(run, geometry=geometry)
            theta = coils.rotation_about_centres_rad(
                wire, coils.coil_centres_m(wire, geometry.segments_per_turn), rest_azimuth_rad(geometry))
        index = np.arange(geometry.base_vertex, theta.shape[1])
        theta, heights = theta[:, index], heights[:, index]
    elif points == "coils":
        index = helix_lib.marker_vertex_indices(geometry.slinky, geometry.segments_per_turn)
        theta = run["coil_theta_rad"][released]
        heights = run["coil_height_m"][released]
        if theta.shape[1] != index.size:
            raise SlinkyInputError(
                f"run {str(run.dir)!r} records {theta.shape[1]} coil markers where its spring has {index.size}; "
                "rerun it with this slinky_mj version"
            )
        free = index >= geometry.base_vertex
        index, theta, heights = index[free], theta[:, free], heights[:, free]
    else:
        raise ValueError(f"points must be 'wire', 'wire_about_centres' or 'coils', got {points!r}.")
    s = geometry.wire_coordinate_m(index)
    return RotationProfile(
        time_s=run["time_s"][released] - run["time_s"][released][0], theta_rad=theta, height_m=heights - base_height,
        wire_coordinate_m=s, axial_coordinate_m=geometry.axial_coordinate_m(s), vertex_index=index, points=points,
    )


@dataclasses.dataclass(frozen=True)
class SideView:
    """What the ``side`` camera (looking along +y) sees after release: lateral image coordinate = world x.

    Attributes:
        time_s: release-relative times (s), shape (nt,).
        marker_lateral_m: world x of each coil marker (m), shape (nt, ncoil); R sin(theta) for a
            marker at azimuth 3 pi / 2 at rest.
        marker_height_m: marker heights above the base vertex (m), shape (nt, ncoil).
        wire_lateral_m: world x of every wire vertex (m), r cos(phi_rest + theta), shape (nt, nvert).
        wire_height_m: vertex heights above the base vertex (m), shape (nt, nvert).
    """

    time_s: np.ndarray
    marker_lateral_m: np.ndarray
    marker_height_m: np.ndarray
    wire_lateral_m: np.ndarray
    wire_height_m: np.ndarray


def wire_points_m(run, *, geometry: Optional[RunGeometry] = None) -> np.ndarray:
    """World positions of every wire vertex after release (m), shape (nt, nvert, 3), from the recorded
    rotation from rest, distance from the axis and height (the rest azimuth is the helix's, evenly spaced
    in s: :mod:`slinky_mj.model.helix`)."""
    geometry = geometry or run_geometry(run)
    released = _released(run)
    height = run["wire_height_m"][released]
    phi = rest_azimuth_rad(geometry)[None, :] + run["wire_theta_rad"][released]
    r = run["wire_radius_m"][released]
    return np.stack([r * np.cos(phi), r * np.sin(phi), height], axis=-1)


def rest_azimuth_rad(geometry: RunGeometry) -> np.ndarray:
    """Every vertex's azimuth at rest (rad), shape (num_segments + 1,): the helix is cut into equal arcs."""
    return 2.0 * math.pi * geometry.slinky.turns * np.arange(geometry.num_segments + 1) / geometry.num_segments


def axisymmetry(run, *, geometry: Optional[RunGeometry] = None) -> dict:
    """`coils.axisymmetry` of a run's dance: its free coils' centres against the mean coil radius at rest, and
    the free part's largest axial extent (its highest vertex above the base vertex) against its length at
    release, over the frames from release to the top's stop (`measures.motion_window`: all of them where it
    never stops). Over the whole record the rms and the 95th percentile would weigh in the spring at rest
    after the stop, and so change with the record's length (a record that ends when the top stops,
    `protocols.TwistRelease.stop_margin_s`, would read otherwise than a longer one)."""
    geometry = geometry or run_geometry(run)
    top = top_angle(run)
    stop = measures.stopping_time_for_s(top.time_s, top.angle_rad, twist_rad=geometry.twist_rad,
                                        wave_speed_wire_m_s=geometry.wire_wave_speed_m_s,
                                        wire_length_m=geometry.wire_length_m)
    dance = measures.motion_window(top.time_s, stop)
    wire = wire_points_m(run, geometry=geometry)[dance]
    free = wire[:, geometry.base_vertex:]
    centres = coils.coil_centres_m(wire, geometry.segments_per_turn)[:, geometry.base_vertex:]
    extent = free[..., 2].max(axis=1) - wire[0, geometry.base_vertex, 2]
    return coils.axisymmetry(centres, geometry.slinky.mean_radius_m, axial_length_m=extent,
                             length_at_release_m=geometry.axial_length_m)


def side_view(run, *, geometry: Optional[RunGeometry] = None) -> SideView:
    """The side-view image of a run's markers and wire (see :class:`SideView`)."""
    geometry = geometry or run_geometry(run)
    released = _released(run)
    points = wire_points_m(run, geometry=geometry)
    base = points[0, geometry.base_vertex, 2]
    markers = run["marker_pos_m"][released]
    return SideView(
        time_s=run["time_s"][released] - run["time_s"][released][0],
        marker_lateral_m=markers[:, :, 0], marker_height_m=markers[:, :, 2] - base,
        wire_lateral_m=points[..., 0], wire_height_m=points[..., 2] - base,
    )


@dataclasses.dataclass(frozen=True)
class TopAngle:
    """Rotation of the top end about the axis after release.

    Attributes:
        time_s: release-relative times (s), shape (nt,).
        angle_rad: unwrapped top angle (rad), shape (nt,); angle_rad[0] is the twist Theta.
    """

    time_s: np.ndarray
    angle_rad: np.ndarray


def top_angle(run) -> TopAngle:
    """The top angle theta_top(t) of a run after release."""
    released = _released(run)
    t = run["time_s"][released]
    return TopAngle(time_s=t - t[0], angle_rad=run["top_angle_rad"][released])


# ----------------------------------------------------------------------------------------------------
# Models


@dataclasses.dataclass(frozen=True)
class ModelPrediction:
    """One continuum model evaluated on a run's points and times.

    Attributes:
        name: one of :data:`MODEL_NAMES`.
        time_s: times (s), shape (nt,).
        top_angle_rad: theta_top(t) (rad), shape (nt,), or None where the model does not cover the run.
        theta_rad: theta at the requested points (rad), shape (nt, n), or None.
        radius_m: the model's local coil radius at the points (m), shape (nt, n), or None where the model
            has a constant radius.
        c_wire_m_s: speed of the released front along the wire (m/s), the model's closed-form prediction;
            None where the model has none (fe3d).
        front_speed_axial_m_s: the same front's speed along the spring axis (m/s), or None.
        f1_hz: the model's fundamental (Hz).
        damping: the damping the model was run with (name -> value, SI).
        notes: plain-language caveats, e.g. why a model was not evaluated.
        extra: further model numbers (name -> float), for the report.
        axial_length_m: the free part's axial length over time (m), shape (nt,), for the models with an
            axial motion (the coupled ones); None for the others.
    """

    name: str
    time_s: np.ndarray
    top_angle_rad: Optional[np.ndarray]
    theta_rad: Optional[np.ndarray]
    radius_m: Optional[np.ndarray]
    c_wire_m_s: Optional[float]
    front_speed_axial_m_s: Optional[float]
    f1_hz: Optional[float]
    damping: dict
    notes: tuple
    extra: dict
    axial_length_m: Optional[np.ndarray] = None

    @property
    def available(self) -> bool:
        """True if the model produced a time history for this run."""
        return self.top_angle_rad is not None


def integrator_kelvin_voigt_time_s(geometry: RunGeometry) -> float:
    """Kelvin-Voigt time (s) equivalent to the integrator's numerical damping; 0 if it has none.

    MuJoCo's ``discrete`` integrator puts joint stiffness into its implicit metric, which damps a
    resolved mode of angular frequency w at about w^2 h / 2 per second, backward-Euler like
    (:mod:`slinky_mj.model.timestep`).  Kelvin-Voigt damping tau decays it at tau w^2 / 2, so tau = h.  The
    explicit and semi-implicit integrators have no such term.  It is an estimate: on the mini spring at
    h = 2e-4 s the energy it predicts lost was 17 % by 1.2 s on 10 turns (simulated 14 %) and 38 % by
    0.5 s on 3 turns at half a turn of twist (simulated 50 %).
    """
    if geometry.integrator == "discrete" and geometry.timestep_s is not None:
        return geometry.timestep_s
    return 0.0


def _check_points(time_s, wire_coordinate_m, geometry: RunGeometry):
    t = np.asarray(time_s, dtype=float)
    s = np.asarray(wire_coordinate_m, dtype=float)
    if t.ndim != 1 or s.ndim != 1:
        raise ValueError("time_s and wire_coordinate_m must be 1-D arrays.")
    if np.any(s < -1e-12) or np.any(s > geometry.wire_length_m * (1 + 1e-9)):
        raise ValueError(f"wire coordinates must lie in [0, S] = [0, {geometry.wire_length_m:.6g}] m.")
    return t, np.clip(s, 0.0, geometry.wire_length_m)


def _section_moments(slinky: Slinky):
    i_inplane, _, torsion = slinky.section.second_moments_m4
    return slinky.section.area_m2, i_inplane, torsion


def predict_seed(
    geometry: RunGeometry, *, time_s, wire_coordinate_m, damping_per_s: float = 0.0, n_modes: int = SEED_MODES
) -> ModelPrediction:
    """The seed paper's model as printed, on the run's axial coordinates x = s L / S.

    * Speed: eq. 9, c = (N0 + n) / (N0 R0) sqrt(G d^2 / (8 rho)), i.e. sqrt(G J / (rho A R^2)) at the
      eq. 3 twisted radius R = N0 R0 / (N0 + n), n the measured twist in turns; a ribbon uses eq. 8
      in that reading with its torsion constant J.  The seed's wave equation (eq. 7) runs along the
      axis, so this is its axial front speed; it has no separate speed along the wire, and
      ``c_wire_m_s`` carries the same number.
    * theta(x, t): eq. 19 from eq. 11's initial state (a uniform angle Theta), with
      ``damping_per_s`` gamma (eq. 21 envelope; the seed fits gamma to data, §7.3); top = theta(L, t).
    * f1: eq. 22, c / (4 L), with L the run's axial length at release.  ``extra`` also holds eq. 4's
      L = (1 + n / N0) L0 and the f1 it would give, and eq. 3's radius against the measured one.
    """
    t, s = _check_points(time_s, wire_coordinate_m, geometry)
    slinky = geometry.free_slinky
    area, _, torsion = _section_moments(slinky)
    n, n0, r0 = geometry.twist_turns, geometry.free_turns, slinky.mean_radius_m
    notes = []
    radius_eq3 = float(seed.radius_eq3_m(radius0_m=r0, turns0=n0, extra_turns=n))
    if radius_eq3 <= 0:
        return _unavailable("seed", t, (f"eq. 3 gives a non-positive radius for n = {n:.3g} turns on N0 = {n0:.3g}",))
    speed = float(seed.wave_speed_eq8(
        shear_modulus_pa=slinky.material.shear_pa, polar_moment_m4=torsion, density_kg_m3=slinky.material.density_kg_m3,
        inertia_term=area * radius_eq3**2,
    ))
    if isinstance(slinky.section, RibbonSection):
        notes.append("the seed's eq. 9 is for round wire; this ribbon uses eq. 8 as sqrt(G J / (rho A R^2))")
    length = geometry.axial_length_m
    x = geometry.axial_coordinate_m(s)
    theta = seed.theta_eq19_rad(
        x, t, theta0_rad=geometry.twist_rad, wave_speed_m_s=speed, axial_length_m=length,
        damping_per_s=damping_per_s, n_modes=n_modes,
    )
    top = seed.theta_eq19_rad(
        length, t, theta0_rad=geometry.twist_rad, wave_speed_m_s=speed, axial_length_m=length,
        damping_per_s=damping_per_s, n_modes=n_modes,
    )
    length_eq4 = float(seed.axial_length_eq4_m(length0_m=slinky.axial_length_m, turns0=n0, extra_turns=n))
    f1 = float(seed.frequencies_eq22_hz(wave_speed_m_s=speed, axial_length_m=length)[0])
    extra = {
        "radius_eq3_m": radius_eq3,
        "radius_measured_m": geometry.radius_at_release_m,
        "axial_length_eq4_m": length_eq4,
        "f1_eq22_with_eq4_length_hz": float(
            seed.frequencies_eq22_hz(wave_speed_m_s=speed, axial_length_m=length_eq4)[0]),
    }
    return ModelPrediction(
        name="seed", time_s=t, top_angle_rad=np.asarray(top), theta_rad=np.atleast_2d(theta).reshape(t.size, s.size),
        radius_m=None, c_wire_m_s=speed, front_speed_axial_m_s=speed, f1_hz=f1,
        damping={"damping_per_s": damping_per_s}, notes=tuple(notes), extra=extra,
    )


def predict_linear(
    geometry: RunGeometry, *, time_s, wire_coordinate_m, damping_per_s: float = 0.0,
    kelvin_voigt_time_s: float = 0.0, n_modes: int = LINEAR_MODES
) -> ModelPrediction:
    """The consistent small-twist model (PHYSICS.md §3, :mod:`slinky_mj.analysis.continuum.linear`).

    c_wire = sqrt(E I_inplane / (rho A)) / R0, the front along the axis at c_wire L / S,
    f1 = c_wire / (4 S), uniform-strain initial state theta = Theta s / S.  Undamped, theta is the exact
    d'Alembert solution and the top angle the triangle wave of period 4 S / c_wire; with
    ``damping_per_s`` (absolute, seed eq. 19) or ``kelvin_voigt_time_s`` (internal) the damped modal
    series with ``n_modes`` terms.
    """
    t, s = _check_points(time_s, wire_coordinate_m, geometry)
    speed = geometry.wire_wave_speed_m_s
    length = geometry.wire_length_m
    kw = dict(
        twist_rad=geometry.twist_rad, wire_length_m=length, wave_speed_wire_m_s=speed,
        damping_per_s=damping_per_s, kelvin_voigt_time_s=kelvin_voigt_time_s, n_modes=n_modes,
    )
    theta = linear.theta_rad(s, t, **kw)
    top = linear.theta_rad(np.array([length]), t, **kw)[:, 0]
    return ModelPrediction(
        name="linear", time_s=t, top_angle_rad=top, theta_rad=theta, radius_m=None, c_wire_m_s=speed,
        front_speed_axial_m_s=float(linear.wave_speed_axis_m_s(
            wave_speed_wire_m_s=speed, axial_length_m=geometry.axial_length_m, wire_length_m=length)),
        f1_hz=float(linear.frequencies_hz(wave_speed_wire_m_s=speed, wire_length_m=length)[0]),
        damping={"damping_per_s": damping_per_s, "kelvin_voigt_time_s": kelvin_voigt_time_s}, notes=(),
        extra={"period_s": 4.0 * length / speed},
    )


def _unavailable(name, t, notes, **values) -> ModelPrediction:
    return ModelPrediction(
        name=name, time_s=t, top_angle_rad=None, theta_rad=None, radius_m=None,
        c_wire_m_s=values.get("c_wire_m_s"), front_speed_axial_m_s=values.get("front_speed_axial_m_s"),
        f1_hz=values.get("f1_hz"), damping=values.get("damping", {}), notes=tuple(notes), extra=values.get("extra", {}),
    )


def predict_nonlinear(
    geometry: RunGeometry, *, time_s, wire_coordinate_m, damping_per_s: float = 0.0,
    kelvin_voigt_time_s: float = 0.0, n_cells: Optional[int] = None
) -> ModelPrediction:
    """The 1D large-twist model rho A theta_tt / kappa^2 = E I theta_ss (PHYSICS.md §3), released from
    the run's twist by :func:`slinky_mj.analysis.continuum.nonlinear.solve_release`.

    Front speed: the rarefaction front, c(kappa0 + Theta / S) along the wire (times L / S on the
    axis; for Theta < 0 the release is a shock, and the linear speed c(kappa0) is given).  f1: the
    dominant spectral peak of the model's own top angle over the run's window (the release is not a
    small oscillation, so there is no closed form); ``extra`` holds c(kappa0) / (4 S).

    A twist beyond :func:`~slinky_mj.analysis.continuum.nonlinear.max_reflectable_twist_rad` (its base reflection
    would drive the curvature to zero) or a solver stop is reported in ``notes`` with no time history,
    not raised.  ``n_cells`` defaults to :data:`NONLINEAR_CELLS_PER_TURN` per free turn.
    """
    t, s = _check_points(time_s, wire_coordinate_m, geometry)
    slinky = geometry.free_slinky
    area, i_inplane, _ = _section_moments(slinky)
    material = dict(
        youngs_modulus_pa=slinky.material.young_pa, second_moment_inplane_m4=i_inplane, area_m2=area,
        density_kg_m3=slinky.material.density_kg_m3,
    )
    r0, length, twist = slinky.mean_radius_m, geometry.wire_length_m, geometry.twist_rad
    speed0 = float(nonlinear.wave_speed_m_s(curvature_per_m=1.0 / r0, **material))
    if twist > 0:
        front = float(nonlinear.rarefaction_front_speeds_m_s(
            radius0_m=r0, wire_length_m=length, twist_rad=twist, **material)[0])
    else:
        front = speed0
    damping = {"damping_per_s": damping_per_s, "kelvin_voigt_time_s": kelvin_voigt_time_s}
    extra = {
        "f1_small_oscillation_hz": float(nonlinear.frequencies_hz(
            curvature_per_m=1.0 / r0, wire_length_m=length, **material)[0]),
        "max_reflectable_twist_turns": nonlinear.max_reflectable_twist_rad(radius0_m=r0, wire_length_m=length)
        / (2.0 * math.pi),
        "tail_speed_wire_m_s": speed0,
    }
    values = dict(
        c_wire_m_s=front, front_speed_axial_m_s=front * geometry.axial_length_m / length, damping=damping, extra=extra,
    )
    limit = nonlinear.max_reflectable_twist_rad(radius0_m=r0, wire_length_m=length)
    if 1.0 / r0 + twist / length <= 0.0:
        return _unavailable("nonlinear", t, (
            f"twist {geometry.twist_turns:.3g} turns unwinds the {geometry.free_turns:.3g} free turns completely "
            "(zero curvature): outside the 1D nonlinear model; no time history",), **values)
    if twist > limit:
        return _unavailable("nonlinear", t, (
            f"twist {geometry.twist_turns:.3g} turns exceeds the 1D nonlinear model's range "
            f"({limit / (2 * math.pi):.3g} turns on {geometry.free_turns:.3g} free turns): its base reflection "
            "would drive the coil curvature to zero; no time history",), **values)
    cells = n_cells or max(NONLINEAR_MIN_CELLS, int(round(NONLINEAR_CELLS_PER_TURN * geometry.free_turns)))
    interval = fitting.sample_interval_s(t)
    notes = []

    def solve(tau):
        return nonlinear.solve_release(
            wire_length_m=length, radius0_m=r0, twist_rad=twist, duration_s=float(t[-1]) + interval,
            output_interval_s=interval, n_cells=cells, courant=NONLINEAR_COURANT, damping_per_s=damping_per_s,
            kelvin_voigt_time_s=tau, **material,
        )

    try:
        solution = solve(kelvin_voigt_time_s)
    except (ValueError, FloatingPointError) as exc:
        # The wave the free top reflects steepens into a strain shock, where the undamped scheme rings
        # until a cell's curvature or Courant number leaves the valid range; Kelvin-Voigt damping of a
        # cell's crossing time is the regularisation the solver documents.
        regular = length / cells / max(front, speed0)
        if kelvin_voigt_time_s >= regular:
            return _unavailable("nonlinear", t, (f"the 1D nonlinear solver stopped: {exc}",), **values)
        try:
            solution = solve(regular)
        except (ValueError, FloatingPointError) as again:
            return _unavailable("nonlinear", t, (
                f"the 1D nonlinear solver stopped ({exc}), and again with Kelvin-Voigt regularisation "
                f"{regular:.3g} s ({again})",), **values)
        notes.append(
            f"solved with Kelvin-Voigt time {regular:.3g} s (one cell's crossing time) instead of "
            f"{kelvin_voigt_time_s:.3g} s, to carry it past shock formation ({exc})")
        damping = {**damping, "kelvin_voigt_time_s": regular}
    on_points = scipy.interpolate.interp1d(solution.t_s, nonlinear.theta_at_rad(solution, s), axis=0)(t)
    top = np.interp(t, solution.t_s, solution.top_angle_rad)
    radius_nodes = nonlinear.radius_nodes_m(solution)
    radius = scipy.interpolate.interp1d(
        solution.t_s, np.stack([np.interp(s, solution.s_m, row) for row in radius_nodes]), axis=0)(t)
    f1 = fitting.dominant_frequency_hz(top - top.mean(), sample_interval_s=interval) if t.size >= 4 else None
    extra["cells"] = float(cells)
    return ModelPrediction(
        name="nonlinear", time_s=t, top_angle_rad=top, theta_rad=on_points, radius_m=radius,
        c_wire_m_s=front, front_speed_axial_m_s=values["front_speed_axial_m_s"], f1_hz=f1, damping=damping,
        notes=tuple(notes), extra=extra,
    )


def _continuum_section(slinky: Slinky) -> section_lib.Section:
    if isinstance(slinky.section, CircularSection):
        return section_lib.circle_section(diameter_m=slinky.section.wire_diameter_m)
    return section_lib.ribbon_section(
        width_m=slinky.section.radial_width_m, thickness_m=slinky.section.axial_thickness_m)


def _position_angles_rad(model: fe3d.FrameModel, displacements) -> np.ndarray:
    """Linearised change of each node's azimuth, (x u_y - y u_x) / (x^2 + y^2), shape (nt, n_nodes)."""
    u = fe3d.node_positions_m(model, displacements) - model.nodes_m[None]
    x, y = model.nodes_m[:, 0], model.nodes_m[:, 1]
    return (x * u[:, :, 1] - y * u[:, :, 0]) / (x * x + y * y)


def predict_fe3d(
    geometry: RunGeometry, *, time_s, wire_coordinate_m, damping_per_s: float = 0.0,
    kelvin_voigt_time_s: float = 0.0, elements_per_turn: int = FE3D_ELEMENTS_PER_TURN, n_modes: int = FE3D_MODES
) -> ModelPrediction:
    """The linear 3D frame model of the free turns (:mod:`slinky_mj.analysis.continuum.fe3d`).

    Released from the static state under a pure couple about the axis at the top, scaled so that the
    top's position angle at t = 0 is the run's twist Theta (the observable the simulation records:
    each vertex's azimuth), by superposition of ``n_modes`` modes.  Damping is Rayleigh,
    C = gamma M + tau K, which keeps the modes uncoupled and gives mode j the coefficient
    gamma + tau omega_j^2: absolute damping ``damping_per_s`` (seed eq. 19) and Kelvin-Voigt
    ``kelvin_voigt_time_s``, as in the 1D models.  theta(s, t) is the linearised azimuth change of each
    node, interpolated to the run's s.  f1 is the dominant mode of the top's position angle.  The frame
    model has no closed-form front, so ``c_wire_m_s`` and ``front_speed_axial_m_s`` are None (the report
    tracks the front on theta(s, t) instead); ``extra`` holds the speed 4 S f1 a 1D model would need for
    the dominant mode, that mode's share of the response and the share the kept modes capture.
    """
    t, s = _check_points(time_s, wire_coordinate_m, geometry)
    slinky = geometry.free_slinky
    section = _continuum_section(slinky)
    model = fe3d.helix_model(
        radius_m=slinky.mean_radius_m, pitch_m=slinky.effective_pitch_m, turns=geometry.free_turns,
        elements_per_turn=elements_per_turn, youngs_modulus_pa=slinky.material.young_pa,
        shear_modulus_pa=slinky.material.shear_pa, density_kg_m3=slinky.material.density_kg_m3, section=section,
    )
    unit = fe3d.release_response(model, couple_n_m=1.0, t_s=[0.0], n_modes=n_modes, observable="position")
    couple = geometry.twist_rad / unit.static_angle_rad
    frequencies, shapes = fe3d.modes(model, n_modes=n_modes)
    omega = 2.0 * math.pi * frequencies
    load = np.zeros(model.stiffness.shape[0])
    load[model.dof(-1, 5)] = couple
    gammas = linear.modal_damping_per_s(omega, damping_per_s=damping_per_s, kelvin_voigt_time_s=kelvin_voigt_time_s)
    # u(t) = sum_j phi_j (phi_j . f / omega_j^2) q_j(t): the static state K^-1 f in modal form, released.
    amplitudes = (load @ shapes) / omega**2
    displacements = (released_mode_response(t[:, None], omega[None, :], gammas[None, :]) * amplitudes) @ shapes.T
    angles = _position_angles_rad(model, displacements)
    node_s = fe3d.node_arc_length_m(model)
    node_s = node_s * geometry.wire_length_m / node_s[-1]
    theta = np.stack([np.interp(s, node_s, row) for row in angles])
    f1 = unit.dominant_frequency_hz
    return ModelPrediction(
        name="fe3d", time_s=t, top_angle_rad=angles[:, -1], theta_rad=theta, radius_m=None, c_wire_m_s=None,
        front_speed_axial_m_s=None, f1_hz=f1,
        damping={"damping_per_s": damping_per_s, "kelvin_voigt_time_s": kelvin_voigt_time_s}, notes=(),
        extra={
            "equivalent_wave_speed_m_s": 4.0 * geometry.wire_length_m * f1,
            "dominant_share": unit.dominant_share, "captured_share": unit.captured_share,
            "elements_per_turn": float(elements_per_turn), "modes": float(n_modes),
            "one_d_f1_hz": fe3d.one_d_frequency_hz(
                radius_m=slinky.mean_radius_m, pitch_m=slinky.effective_pitch_m, turns=geometry.free_turns,
                youngs_modulus_pa=slinky.material.young_pa, density_kg_m3=slinky.material.density_kg_m3,
                section=section),
        },
    )


COUPLED_ELEMENTS = 60
"""Elements of the coupled models along the free part: the smooth waves' error is 2e-4 at 32 and falls as
1 / n^2 (tests/test_continuum_coupled.py), below the simulation's own discretisation here."""
COUPLED_MAX_STEP_S = 1e-3
"""Largest time step of the coupled models: 300 steps a fundamental period of the mini slinky."""
COUPLED_STACK_ETA = 0.6
"""The time weight with the stack's contact. Crank-Nicolson (0.5) diverged at the contact in a trial (mini
slinky, 3 turns, dt 1e-4 s, 100 elements); 0.6 runs and damps least of those that do: first swing -2.85
turns at 0.6, -2.76 at 0.75, -2.67 at 1 (backward Euler), from 2.97 at release (dt 1e-3 s, 60 elements)."""


def _coupled_grid(t: np.ndarray) -> tuple:
    """(dt, steps between records) so that the records fall on the run's (uniform) frame times."""
    interval = fitting.sample_interval_s(t, default=COUPLED_MAX_STEP_S)
    every = max(1, int(math.ceil(interval / COUPLED_MAX_STEP_S)))
    return interval / every, every


def _on_points(sol: coupled.Solution, t: np.ndarray, x_of_s: np.ndarray, *, scale_u: float = 1.0) -> tuple:
    """(theta at the run's points (nt, n), top angle (nt,), axial length (nt,)) on the run's times."""
    v = sol.rotation_rad()
    rows = np.array([np.interp(x_of_s, sol.x_m, row) for row in v])
    grid = sol.time_s
    theta = np.stack([np.interp(t, grid, rows[:, k]) for k in range(rows.shape[1])], axis=1)
    top = np.interp(t, grid, v[:, -1])
    length = sol.x_m[-1] + scale_u * (sol.axial_length_m - sol.x_m[-1])
    return theta, top, np.interp(t, grid, length)


def _torsional_mode(stiffness: np.ndarray, mass: float, inertia: float) -> tuple:
    """(speed, shape) of the coupled mode that is mostly rotation (the larger share of j v_x^2)."""
    speeds, shapes = coupled.wave_speeds_m_s(stiffness, mass_per_m=mass, inertia_per_m=inertia)
    share = [inertia * shapes[1, k] ** 2 / (mass * shapes[0, k] ** 2 + inertia * shapes[1, k] ** 2) for k in range(2)]
    k = int(np.argmax(share))
    return float(speeds[k]), shapes[:, k], float(share[k])


def predict_coupled(geometry: RunGeometry, *, time_s, wire_coordinate_m) -> ModelPrediction:
    """The consistent coupled axial-torsional model (:mod:`slinky_mj.analysis.continuum.coupled`): the
    helix's elastic energy, with the stack's contact and gravity where the run has them, settled twisted
    with the top free to slide, released. Undamped. theta at a run's point of wire coordinate s is v at
    its material height X = s L0 / S on the untwisted free part; the axial length is L0 + int u_x."""
    t, s = _check_points(time_s, wire_coordinate_m, geometry)
    slinky = geometry.free_slinky
    i_in, _, j = slinky.section.second_moments_m4
    length0 = slinky.axial_length_m
    energy = coupled.HelixEnergy(radius_m=slinky.mean_radius_m, turns=slinky.turns, length_m=length0,
                                 bending_n_m2=slinky.material.young_pa * i_in,
                                 torsion_n_m2=slinky.material.shear_pa * j)
    stacked = geometry.options.contact
    model = coupled.StackedHelix(energy, slinky.section.axial_thickness_m) if stacked else energy
    mass = slinky.mass_kg / length0
    inertia = slinky.mass_kg * slinky.mean_radius_m**2 / length0
    gravity = 9.81 if geometry.options.gravity else 0.0
    dt, every = _coupled_grid(t)
    notes = ["undamped: no friction, no contact damping"]
    if stacked:
        notes.append(f"the coils' stack as an elastic one-sided contact; time weight eta = {COUPLED_STACK_ETA:g} "
                     "(Crank-Nicolson diverges at the contact), whose numerical damping takes about 4 % of the "
                     "first swing")
    try:
        sol = coupled.release(model, twist_rad=geometry.twist_rad, mass_per_m=mass, inertia_per_m=inertia,
                              t_end_s=float(t[-1]), dt_s=dt, elements=COUPLED_ELEMENTS, every=every,
                              gravity_m_s2=gravity, eta=COUPLED_STACK_ETA if stacked else 0.5)
    except SlinkyInputError as exc:
        return _unavailable("coupled", t, notes + [f"not evaluated: {exc}"])
    theta, top, length = _on_points(sol, t, s * length0 / geometry.wire_length_m)
    speed, _, share = _torsional_mode(energy.small_strain_stiffness(), mass, inertia)
    return ModelPrediction(
        name="coupled", time_s=t, top_angle_rad=top, theta_rad=theta, radius_m=None,
        c_wire_m_s=speed * geometry.wire_length_m / length0, front_speed_axial_m_s=speed,
        f1_hz=speed / (4.0 * length0), damping={}, notes=tuple(notes),
        extra={"torsional_share_of_mode": share, "elements": float(COUPLED_ELEMENTS), "dt_s": dt,
               "gravity_m_s2": gravity, "stacked": float(stacked)},
        axial_length_m=length)


def predict_seed_coupled(geometry: RunGeometry, *, time_s, wire_coordinate_m) -> ModelPrediction:
    """The seed's coupled model (Appendix B) as printed, in its linear case (a, b, c at u_x = 0, seed:
    "in the linear case a_i = a ..."), with e = M r^2 / (E I h) (the reading that balances its dimensions;
    module docstring of `continuum.coupled`) and u in units of r. No gravity, no stack: the seed's
    equations have neither. Released from the twist with no axial force (a U_x + b V_x = 0)."""
    t, s = _check_points(time_s, wire_coordinate_m, geometry)
    slinky = geometry.free_slinky
    mat = slinky.material
    i_in, _, _ = slinky.section.second_moments_m4
    length0, r = slinky.axial_length_m, slinky.mean_radius_m
    alpha = math.asin(min(1.0, length0 / slinky.wire_length_m))
    nu = mat.young_pa / (2.0 * mat.shear_pa) - 1.0
    a, b, c = (float(v) for v in coupled.printed_coefficients(0.0, helix_angle_rad=alpha, poisson=nu))
    e = slinky.mass_kg * r * r / (mat.young_pa * i_in * length0)
    k = np.array([[a, b], [b, c]])
    notes = ["as printed, linear case; undamped; no gravity and no stack (the seed's equations have neither)"]
    dt, every = _coupled_grid(t)
    solver = coupled.linear_solver(k, length_m=length0, elements=COUPLED_ELEMENTS, mass_per_m=e, inertia_per_m=e)
    v_x = geometry.twist_rad / length0
    sol = solver.run(u_x0=-b / a * v_x, v_x0=v_x, t_end_s=float(t[-1]), dt_s=dt, every=every)
    theta, top, length = _on_points(sol, t, s * length0 / geometry.wire_length_m, scale_u=r)
    speed, _, share = _torsional_mode(k, e, e)
    return ModelPrediction(
        name="seed_coupled", time_s=t, top_angle_rad=top, theta_rad=theta, radius_m=None,
        c_wire_m_s=speed * geometry.wire_length_m / length0, front_speed_axial_m_s=speed,
        f1_hz=speed / (4.0 * length0), damping={}, notes=tuple(notes),
        extra={"a": a, "b": b, "c": c, "e_s2_per_m2": e, "helix_angle_rad": alpha, "poisson": nu,
               "torsional_share_of_mode": share},
        axial_length_m=length)
