"""The coils as rings (`analysis.coils`): coil centres, the rotation about them and the axial-symmetry
measure, against exact helices."""

import math

import numpy as np
import pytest

from slinky_mj.analysis import coils

SEGMENTS_PER_TURN = 24
TURNS = 5
RADIUS_M = 0.0367
PITCH_M = 0.003
EXACT = 1e-11
"""Points on one circle fit it up to rounding (coordinates of order 1e-2 m in moments of order 1e-6 to 1e-8,
solved in float64: 1e-11 m is under 1e-9 of the radius)."""


def _helix(twist_rad=0.0, shift_m=(0.0, 0.0), spin_rad=0.0, frames=1):
    """Vertices of a helix: rest azimuth plus a twist growing linearly along the wire, the whole helix
    spun by `spin_rad` about its own axis and shifted sideways by `shift_m`; (frames, nvert, 3)."""
    n = TURNS * SEGMENTS_PER_TURN
    rest = 2.0 * math.pi * TURNS * np.arange(n + 1) / n
    phi = rest + twist_rad * np.arange(n + 1) / n + spin_rad
    points = np.stack([RADIUS_M * np.cos(phi) + shift_m[0], RADIUS_M * np.sin(phi) + shift_m[1],
                       PITCH_M * rest / (2.0 * math.pi)], axis=-1)
    return np.repeat(points[None], frames, axis=0), rest


def test_centres_of_an_upright_helix_are_on_its_axis_to_both_ends():
    points, _ = _helix(twist_rad=1.0)
    centres = coils.coil_centres_m(points, SEGMENTS_PER_TURN)
    assert np.max(np.hypot(centres[..., 0], centres[..., 1])) < EXACT
    assert np.max(coils.centre_offset_over_radius(centres, RADIUS_M)) < EXACT / RADIUS_M


def test_a_sideways_shift_is_the_centres_offset():
    shift = (0.3 * RADIUS_M, -0.4 * RADIUS_M)
    points, _ = _helix(shift_m=shift)
    offset = coils.centre_offset_over_radius(coils.coil_centres_m(points, SEGMENTS_PER_TURN), RADIUS_M)
    assert np.allclose(offset, 0.5, atol=EXACT / RADIUS_M)


def test_rotation_about_centres_is_the_twist_wherever_the_coils_stand():
    """A helix twisted by 2 turns along its wire, spun by 0.3 rad and shifted 1.5 R sideways (its axis
    outside every coil): about the coil centres the rotation is the twist plus the spin exactly; about
    the fixed axis it is not."""
    twist, spin = 4.0 * math.pi, 0.3
    points, rest = _helix(twist_rad=twist, shift_m=(1.5 * RADIUS_M, 0.0), spin_rad=spin, frames=2)
    centres = coils.coil_centres_m(points, SEGMENTS_PER_TURN)
    theta = coils.rotation_about_centres_rad(points, centres, rest)
    expected = twist * np.arange(rest.size) / (rest.size - 1) + spin
    assert np.allclose(theta, expected[None], atol=1e-9)
    about_axis = np.unwrap(np.arctan2(points[0, :, 1], points[0, :, 0])) - rest
    assert np.max(np.abs(about_axis - expected)) > 1.0


def test_the_axisymmetry_measure_and_its_limit():
    upright, _ = _helix()
    c = coils.coil_centres_m(upright, SEGMENTS_PER_TURN)
    sym = coils.axisymmetry(c, RADIUS_M, axial_length_m=[0.02, 0.03, 0.025], length_at_release_m=0.02)
    assert sym["axially_symmetric"] and sym["centre_offset_p95_over_r"] < 1e-9
    assert sym["lift_max_over_release_length"] == pytest.approx(1.5)
    off, _ = _helix(shift_m=(2.0 * coils.AXISYMMETRIC_RMS_OFFSET * RADIUS_M, 0.0))
    asym = coils.axisymmetry(coils.coil_centres_m(off, SEGMENTS_PER_TURN), RADIUS_M, axial_length_m=[0.02],
                             length_at_release_m=0.02)
    assert not asym["axially_symmetric"]
    assert asym["centre_offset_rms_over_r"] == pytest.approx(2.0 * coils.AXISYMMETRIC_RMS_OFFSET)


def test_bad_arguments_are_refused():
    points, _ = _helix()
    with pytest.raises(ValueError, match="at least 3"):
        coils.coil_centres_m(points, 2)
    with pytest.raises(ValueError, match="whole turn"):
        coils.coil_centres_m(points[:, :10], SEGMENTS_PER_TURN)
    with pytest.raises(ValueError, match="positive"):
        coils.centre_offset_over_radius(points, 0.0)
