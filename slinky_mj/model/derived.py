"""Derived quantities of a helical spring, as small pure functions in SI units.

Equation numbers "seed eq. N" refer to the dancing-slinky paper (`shared/seed/`); "PHYSICS §N" to
`shared/PHYSICS.md`. The seed's own (inconsistent) formulas for torque and wave speed live in
`slinky_mj.analysis.continuum.seed`; the ones here are the consistent small-helix-angle results.
"""

import math


def circle_second_moments(wire_diameter_m: float) -> tuple[float, float, float]:
    """Second moments of a round wire, (I_inplane, I_out, J) in m^4.

    I = pi d^4 / 64 about either diameter, J = pi d^4 / 32 (PHYSICS §2).
    """
    i = math.pi * wire_diameter_m**4 / 64.0
    return i, i, 2.0 * i


def ribbon_second_moments(radial_width_m: float, axial_thickness_m: float) -> tuple[float, float, float]:
    """Second moments of a flat ribbon of radial width b and axial thickness h, (I_inplane, I_out, J) in m^4.

    I_inplane = h b^3 / 12 bends the wire in the coil plane (axis parallel to the spring axis);
    I_out = b h^3 / 12; Saint-Venant torsion constant J ~= (t^3 w / 3)(1 - 0.63 t / w) with
    t = min(b, h), w = max(b, h) (Roark, table 10.7, thin rectangle; PHYSICS §2).
    """
    b, h = radial_width_m, axial_thickness_m
    i_inplane = h * b**3 / 12.0
    i_out = b * h**3 / 12.0
    thin, wide = min(b, h), max(b, h)
    j = wide * thin**3 / 3.0 * (1.0 - 0.63 * thin / wide)
    return i_inplane, i_out, j


def wire_length_m(*, mean_radius_m: float, pitch_m: float, turns: float) -> float:
    """Length of wire in the helix, S = N sqrt((2 pi R)^2 + p^2) (seed eq. 1)."""
    return turns * math.hypot(2.0 * math.pi * mean_radius_m, pitch_m)


def helix_angle_rad(*, mean_radius_m: float, pitch_m: float) -> float:
    """Helix angle alpha with tan(alpha) = p / (2 pi R) (seed §3.2.2)."""
    return math.atan2(pitch_m, 2.0 * math.pi * mean_radius_m)


def mass_kg(*, density_kg_m3: float, area_m2: float, wire_length_m: float) -> float:
    """Mass of the wire, rho A S."""
    return density_kg_m3 * area_m2 * wire_length_m


def twisted_radius_m(*, radius_m: float, turns: float, twist_turns: float) -> float:
    """Coil radius after n extra turns at constant wire length, R = R0 N0 / (N0 + n) (seed eq. 3)."""
    return radius_m * turns / (turns + twist_turns)


def twisted_length_m(*, length_m: float, turns: float, twist_turns: float) -> float:
    """Axial length of a stacked spring after n extra turns, L = (1 + n / N0) L0 (seed eq. 4).

    Holds only while the coils stay in contact (PHYSICS §1).
    """
    return length_m * (1.0 + twist_turns / turns)


def torsion_rate_n_m_per_rad(*, young_pa: float, inplane_second_moment_m4: float, wire_length_m: float) -> float:
    """Static end-couple rate about the spring axis, k = E I_inplane / S (PHYSICS §2).

    Rotating one end about the axis bends the wire in the coil plane, so E (not G) governs it.
    For round wire this is the handbook torsion-spring rate E d^4 / (64 D N).
    """
    return young_pa * inplane_second_moment_m4 / wire_length_m


def axial_rate_n_per_m(*, shear_pa: float, torsion_constant_m4: float, wire_length_m: float,
                       mean_radius_m: float) -> float:
    """Axial rate of an open-coiled spring, k = G J / (S R^2) (PHYSICS §2).

    For round wire this is the handbook G d^4 / (8 D^3 N).
    """
    return shear_pa * torsion_constant_m4 / (wire_length_m * mean_radius_m**2)


def wire_wave_speed_m_s(*, young_pa: float, inplane_second_moment_m4: float, density_kg_m3: float,
                        area_m2: float, mean_radius_m: float) -> float:
    """Speed of small rotational waves along the wire, c = sqrt(E I / (rho A)) / R (PHYSICS §3)."""
    return math.sqrt(young_pa * inplane_second_moment_m4 / (density_kg_m3 * area_m2)) / mean_radius_m


def rotational_frequency_hz(*, wire_wave_speed_m_s: float, wire_length_m: float, mode: int = 1) -> float:
    """Fixed-base, free-top rotational mode frequency f_k = (2k - 1) c / (4 S) (PHYSICS §3)."""
    return (2 * mode - 1) * wire_wave_speed_m_s / (4.0 * wire_length_m)


def polygon_twisted_radius_m(*, radius_m: float, turns: float, twist_turns: float, segments: int) -> float:
    """Seed eq. 3 for a chain of `segments` rigid chords: the chords keep their length 2 R0 sin(pi N0 / nseg)
    while the polygon winds N0 + n times, so R = R0 sin(pi N0 / nseg) / sin(pi (N0 + n) / nseg).

    Tends to eq. 3 as nseg grows; the difference is the discretisation error of a segment model.
    """
    return radius_m * math.sin(math.pi * turns / segments) / math.sin(math.pi * (turns + twist_turns) / segments)
