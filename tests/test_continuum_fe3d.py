"""The 3D frame model: beam closed forms, the helix's static couple, and its dominant rotational mode."""

import math

import numpy as np
import pytest
import scipy.sparse.linalg
from numpy.testing import assert_allclose

from slinky_mj.analysis.continuum import fe3d, seed
from slinky_mj.analysis.continuum.section import circle_section, ribbon_section

E, NU, RHO = 1.2e9, 0.4, 900.0
"""PP copolymer (PHYSICS.md §6)."""
G = E / (2 * (1 + NU))
D, R = 2.93e-3, 36.715e-3
"""The seed's mini slinky: wire and mean radius; stacked coils have pitch = D."""
ROUND = circle_section(diameter_m=D)
OPEN_PITCH = 3.5 * D
"""An open-coiled helix, to show how the nearby lateral modes move the rotational one."""

EXACT_RTOL = 1e-9
"""Cubic Hermite beams are exact for end loads on a straight beam; only round-off remains."""
CANTILEVER_F1_RTOL = 1e-4
"""10 consistent-mass elements put the first bending frequency ~5e-6 above 1.8751^2 sqrt(EI/(m L^4))."""
TORSION_F1_RTOL = 2e-3
"""Linear torsion elements, 10 per length: the quarter wave is high by ~(pi/20)^2/24 = 1e-3."""
CHORD_RTOL = 0.05
"""The static error at 24 elements/turn is the chords' shortening (d phi / 2)^2 / 6 to within a few %."""
TABLE_SHARE_TOL = 0.02
"""Shares converge fast under refinement (0.732 at 24, 48 and 96 elements/turn)."""
RIGID_BODY_RTOL = 1e-9
"""K times a rigid motion vanishes to round-off relative to K's largest entry."""
SMALL_HELIX_ANGLE_RTOL = 1e-4
"""Castigliano differs from T S / (E I) by nu sin^2 a = 6.5e-5 for the stacked helix."""
STEEP_HELIX_RTOL = 3 * (math.pi / 48) ** 2 / 6
"""Three times the chord shortening at 48 elements/turn (the measured error is about one)."""
ORDER_RATIO_RTOL = 0.05
"""Error ratios under halving of a second-order method: 4 up to the next term, ~1-3 % here."""
CHORD_OFFSET_RTOL = 0.1
"""(d phi)^2 / 8 is the leading term; the next, O((d phi)^4), is ~5 % of it at 24 elements/turn."""
MIN_CAPTURED_SHARE = 0.95
"""30 modes carry 95.8 % of the 10-turn top's response (measured); the rest is in high modes."""
MODE_ATOL = 0.003
"""Refining 48 -> 96 elements/turn moves the deviations by 0.15-0.2 points; 0.3 catches model changes."""
PHYSICS_MD_QUOTE_ATOL = 0.01
"""PHYSICS.md quotes whole percents from an unstated geometry and discretisation."""
THREE_TURN_VEERING_ATOL = 0.025
"""At 3 turns the rotational mode veers with a lateral one: -4.4 % (pitch 2 d) to -9 % (4 d) at 48/turn."""

ABOUT_HALF_ATOL = 0.05
""""About half" read as 0.45-0.55."""
ARPACK_RTOL = 1e-8
"""Two ARPACK runs start from different random vectors; their modes agree to ~1e-10."""

AXIAL_MODE_RTOL = 0.01
"""Chords at 24/turn shift modes by ~0.9 %; lateral-axial coupling of a 10-turn helix adds ~0.3 %."""
PHYSICS_MD_FORCE_RATIO = 1.75
"""PHYSICS.md §2: tangential force vs couple rotation, 3-turn helix."""
FORCE_RATIO_ATOL = 0.05
"""PHYSICS.md quotes two decimals from an unstated pitch; 24 -> 48 elements/turn moves the ratio by 0.004."""

PHYSICS_MD_DEVIATION = {3: -0.05, 5: 0.02, 10: 0.01}
"""PHYSICS.md §3: the dominant rotational mode vs c_wire / (4 S)."""
PHYSICS_MD_SHARE = {3: 0.5, 10: 0.8}
"""PHYSICS.md §3: "about half" at 3 turns, 80 % at 10."""
SEED_STACKED_DEVIATION_48 = {3: -0.0434, 5: -0.0179, 10: -0.0105}
"""This model, seed geometry, 48 elements/turn (96/turn: -0.0449, -0.0195, -0.0120)."""
SEED_STACKED_SHARE = {3: 0.732, 5: 0.760, 10: 0.690}


def model(turns, elements_per_turn, pitch=D, section=ROUND):
    return fe3d.helix_model(
        radius_m=R, pitch_m=pitch, turns=turns, elements_per_turn=elements_per_turn, youngs_modulus_pa=E,
        shear_modulus_pa=G, density_kg_m3=RHO, section=section,
    )


def dominant(turns, elements_per_turn, pitch=D):
    response = fe3d.release_response(model(turns, elements_per_turn, pitch), couple_n_m=1.0, t_s=[0.0], n_modes=30)
    f_1d = fe3d.one_d_frequency_hz(radius_m=R, pitch_m=pitch, turns=turns, youngs_modulus_pa=E, density_kg_m3=RHO, section=ROUND)
    return response.dominant_frequency_hz / f_1d - 1.0, response.dominant_share


def straight_cantilever(n_elements, section, length=1.0):
    nodes = np.column_stack([np.linspace(0, length, n_elements + 1), np.zeros(n_elements + 1), np.zeros(n_elements + 1)])
    normals = np.tile([0.0, 1.0, 0.0], (n_elements, 1))
    return fe3d.assemble(
        nodes_m=nodes, normals=normals, youngs_modulus_pa=E, shear_modulus_pa=G, density_kg_m3=RHO, section=section
    )


def test_helix_nodes_lie_on_the_helix():
    nodes = fe3d.helix_nodes_m(radius_m=R, pitch_m=D, turns=3, elements_per_turn=24)
    assert nodes.shape == (73, 3)
    assert_allclose(np.hypot(nodes[:, 0], nodes[:, 1]), R, rtol=1e-12)
    phi = np.unwrap(np.arctan2(nodes[:, 1], nodes[:, 0]))
    assert_allclose(nodes[:, 2], D * phi / (2 * math.pi), atol=1e-15)
    assert_allclose(nodes[-1], [R, 0.0, 3 * D], atol=1e-15)
    normals = fe3d.helix_inplane_normals(nodes)
    lengths, frames = fe3d.element_frames(nodes, normals)
    # e2 points to the axis; e3 is close to +z (the helix angle is 0.7 degrees).
    mid = 0.5 * (nodes[1:] + nodes[:-1])
    assert np.all(np.einsum("ij,ij->i", frames[:, 1], mid) < 0)
    assert np.all(frames[:, 2, 2] > math.cos(2 * fe3d.helix_angle_rad(radius_m=R, pitch_m=D)))
    assert_allclose(np.einsum("nij,nkj->nik", frames, frames), np.broadcast_to(np.eye(3), frames.shape), atol=1e-12)


def test_free_helix_has_six_rigid_body_modes_and_its_mass():
    nodes = fe3d.helix_nodes_m(radius_m=R, pitch_m=OPEN_PITCH, turns=2, elements_per_turn=12)
    free = fe3d.assemble(
        nodes_m=nodes, normals=fe3d.helix_inplane_normals(nodes), youngs_modulus_pa=E, shear_modulus_pa=G,
        density_kg_m3=RHO, section=ROUND, clamped_nodes=(),
    )
    k = free.stiffness.toarray()
    scale = np.abs(k).max()
    for axis in range(3):
        translation = np.zeros((nodes.shape[0], 6))
        translation[:, axis] = 1.0
        rotation = np.zeros((nodes.shape[0], 6))
        omega = np.eye(3)[axis]
        rotation[:, :3] = np.cross(omega, nodes)
        rotation[:, 3 + axis] = 1.0
        for mode in (translation, rotation):
            assert np.abs(k @ mode.ravel()).max() < RIGID_BODY_RTOL * scale * np.abs(mode).max()
        m_trans = translation.ravel() @ (free.mass @ translation.ravel())
        assert_allclose(m_trans, RHO * ROUND.area_m2 * free.wire_length_m, rtol=1e-12)


def test_straight_cantilever_end_loads_are_exact():
    ribbon = ribbon_section(width_m=3e-3, thickness_m=1e-3)
    cantilever = straight_cantilever(4, ribbon)
    cases = [
        (1, 1, 1 / (3 * E * ribbon.second_moment_inplane_m4)),  # force along e2: in-plane bending
        (2, 2, 1 / (3 * E * ribbon.second_moment_out_m4)),  # force along e3: out-of-plane bending
        (3, 3, 1 / (G * ribbon.torsion_constant_m4)),  # couple about the tangent: torsion
        (0, 0, 1 / (E * ribbon.area_m2)),  # axial
    ]
    for load_dof, read_dof, expected in cases:
        load = np.zeros(cantilever.stiffness.shape[0])
        load[cantilever.dof(-1, load_dof)] = 1.0
        u = scipy.sparse.linalg.spsolve(cantilever.stiffness, load)
        assert_allclose(u[cantilever.dof(-1, read_dof)], expected, rtol=EXACT_RTOL)


def test_straight_cantilever_frequencies():
    cantilever = straight_cantilever(10, ROUND)
    frequencies, _ = fe3d.modes(cantilever, n_modes=None)
    bending = 1.875104**2 / (2 * math.pi) * math.sqrt(E * ROUND.second_moment_inplane_m4 / (RHO * ROUND.area_m2))
    assert_allclose(frequencies[:2], bending, rtol=CANTILEVER_F1_RTOL)
    torsion = math.sqrt(G * ROUND.torsion_constant_m4 / (RHO * ROUND.polar_moment_m4)) / 4.0
    assert np.min(np.abs(frequencies / torsion - 1)) < TORSION_F1_RTOL


def test_static_couple_rotation_converges_to_castigliano_and_to_s_over_ei():
    wire_length = fe3d.helix_wire_length_m(radius_m=R, pitch_m=D, turns=3)
    exact = fe3d.couple_rotation_exact_rad(
        couple_n_m=1.0, wire_length_m=wire_length, helix_angle_rad=fe3d.helix_angle_rad(radius_m=R, pitch_m=D),
        youngs_modulus_pa=E, shear_modulus_pa=G, section=ROUND,
    )
    # Small helix angle: exact = T S / (E I) (1 + nu sin^2 a), sin^2 a = 1.6e-4.
    assert_allclose(exact, wire_length / (E * ROUND.second_moment_inplane_m4), rtol=SMALL_HELIX_ANGLE_RTOL)
    errors = []
    for per_turn in (24, 48):
        helix = model(3, per_turn)
        u = fe3d.static_couple_response(helix, couple_n_m=1.0)
        errors.append(u[helix.dof(-1, 5)] / exact - 1)
    chord_shortening = (math.pi / 24) ** 2 / 6
    assert_allclose(-errors[0], chord_shortening, rtol=CHORD_RTOL)
    assert_allclose(errors[0] / errors[1], 4.0, rtol=ORDER_RATIO_RTOL)


def test_steep_helix_needs_the_torsion_term():
    pitch = 2 * math.pi * R * math.tan(math.radians(20))
    wire_length = fe3d.helix_wire_length_m(radius_m=R, pitch_m=pitch, turns=2)
    exact = fe3d.couple_rotation_exact_rad(
        couple_n_m=1.0, wire_length_m=wire_length, helix_angle_rad=math.radians(20), youngs_modulus_pa=E,
        shear_modulus_pa=G, section=ROUND,
    )
    helix = model(2, 48, pitch=pitch)
    rotation = fe3d.static_couple_response(helix, couple_n_m=1.0)[helix.dof(-1, 5)]
    assert_allclose(rotation, exact, rtol=STEEP_HELIX_RTOL)
    # nu sin^2(20 deg) = 4.7 %: the bending-only formula misses it.
    assert rotation / (wire_length / (E * ROUND.second_moment_inplane_m4)) - 1 > 0.04


def test_tangential_force_is_not_a_couple():
    """PHYSICS.md §2: a tangential end force F turns the top 1.75 times as far as the couple F R
    (3-turn helix, 3D frame model).  Here: 1.78 with an open pitch of 3.5 d, 1.52 when stacked, for
    the position angle; the top's rotational dof sees exactly the couple's value times the
    position/rotation ratio under the couple (Maxwell-Betti reciprocity).
    """
    ratios = {}
    for pitch in (D, OPEN_PITCH):
        helix = model(3, 24, pitch=pitch)
        couple = fe3d.static_couple_response(helix, couple_n_m=R)
        force = fe3d.static_tangential_force_response(helix, force_n=1.0)
        angle = {obs: (fe3d.top_angle_rad(helix, force, observable=obs), fe3d.top_angle_rad(helix, couple, observable=obs))
                 for obs in ("rotation", "position")}
        assert_allclose(angle["rotation"][0], angle["position"][1], rtol=1e-9)
        ratios[pitch] = angle["position"][0] / angle["position"][1]
    assert abs(ratios[OPEN_PITCH] - PHYSICS_MD_FORCE_RATIO) < FORCE_RATIO_ATOL
    assert abs(ratios[D] - 1.52) < FORCE_RATIO_ATOL


def test_seed_eq9_speed_is_the_axial_wave():
    """Seed eq. 9, sqrt(G d^2 / (8 rho R^2)) = sqrt(G J / (rho A R^2)), is the speed along the wire of the
    axial (stretching) wave: the helix's most axial mode sits at that speed's quarter wave, 1/sqrt(1 + nu)
    = 0.845 of c_wire / (4 S).
    """
    turns = 10
    helix = model(turns, 24)
    frequencies, shapes = fe3d.modes(helix, n_modes=12)
    axial_share = shapes[helix.dof(-1, 2)] ** 2 / frequencies**2
    f_axial = frequencies[np.argmax(axial_share)]
    wire_length = fe3d.helix_wire_length_m(radius_m=R, pitch_m=D, turns=turns)
    c_eq9 = seed.wave_speed_eq9_m_s(shear_modulus_pa=G, wire_diameter_m=D, density_kg_m3=RHO, radius0_m=R, turns0=turns, extra_turns=0)
    assert abs(f_axial / (c_eq9 / (4 * wire_length)) - 1) < AXIAL_MODE_RTOL


@pytest.mark.parametrize("observable", ["rotation", "position"])
def test_modal_shares_sum_to_one_over_all_modes(observable):
    helix = model(3, 8)
    response = fe3d.release_response(helix, couple_n_m=2.0, t_s=[0.0, 0.1], n_modes=None, observable=observable)
    assert_allclose(response.captured_share, 1.0, rtol=1e-8)
    assert_allclose(response.top_angle_rad[0], response.static_angle_rad, rtol=1e-8)
    static = fe3d.static_couple_response(helix, couple_n_m=2.0)
    assert_allclose(fe3d.top_angle_rad(helix, static, observable=observable), response.static_angle_rad, rtol=1e-12)
    if observable == "rotation":
        assert np.all(response.contributions_rad > 0)  # a_j = T phi_j[rz]^2 / omega_j^2


def test_chord_discretisation_raises_frequencies_by_dphi_squared_over_8():
    # Chords shorten the wire by (d phi)^2 / 24 and pull its mass inward by (d phi)^2 / 6 in R^2:
    # f rises by ~(d phi)^2 / 8 (0.86 % at 24 elements/turn), at second order.
    deviation = [dominant(3, per_turn)[0] for per_turn in (24, 48, 96)]
    assert_allclose((deviation[0] - deviation[1]) / (deviation[1] - deviation[2]), 4.0, rtol=ORDER_RATIO_RTOL)
    dphi = 2 * math.pi / 24
    assert_allclose((1 + deviation[0]) / (1 + deviation[2]) - 1, dphi**2 / 8 * (1 - 1 / 16), rtol=CHORD_OFFSET_RTOL)


def test_dominant_rotational_mode_seed_geometry():
    """Stacked coils (pitch = d), 48 elements/turn, against PHYSICS.md §3's table.

    The magnitudes agree with PHYSICS.md to its whole-percent quoting, but at 5 and 10 turns the mode
    lies below c_wire / (4 S), not above, and the shares (0.73, 0.76, 0.69) are not "half" and "80 %".
    """
    results = {turns: dominant(turns, 48) for turns in (3, 5, 10)}
    for turns, (deviation, share) in results.items():
        assert abs(deviation - SEED_STACKED_DEVIATION_48[turns]) < MODE_ATOL
        assert abs(share - SEED_STACKED_SHARE[turns]) < TABLE_SHARE_TOL
        assert abs(abs(deviation) - abs(PHYSICS_MD_DEVIATION[turns])) < PHYSICS_MD_QUOTE_ATOL
        assert deviation < 0
    assert abs(results[10][0]) < abs(results[5][0]) < abs(results[3][0])


def test_dominant_rotational_mode_open_pitch_at_24_per_turn_resembles_physics_md():
    """Open coils (pitch 3.5 d), 24 elements/turn: -7.1 %, +2.4 %, +0.95 %, shares 0.52, 0.70, 0.80:
    PHYSICS.md's signs and its 5- and 10-turn values.  Of the +0.95 % at 10 turns, 0.85 % is the chord
    discretisation (test above): converged, it is +0.14 %.
    """
    results = {turns: dominant(turns, 24, pitch=OPEN_PITCH) for turns in (3, 5, 10)}
    for turns in (5, 10):
        assert abs(results[turns][0] - PHYSICS_MD_DEVIATION[turns]) < PHYSICS_MD_QUOTE_ATOL
    assert abs(results[3][0] - PHYSICS_MD_DEVIATION[3]) < THREE_TURN_VEERING_ATOL
    assert abs(results[3][1] - PHYSICS_MD_SHARE[3]) < ABOUT_HALF_ATOL
    assert abs(results[10][1] - PHYSICS_MD_SHARE[10]) < TABLE_SHARE_TOL


def test_release_field_and_equivalent_speed():
    helix = model(3, 12)
    t = np.array([0.0, 0.05, 0.31])
    u = fe3d.release_displacements(helix, couple_n_m=1.0, t_s=t, n_modes=40)
    response = fe3d.release_response(helix, couple_n_m=1.0, t_s=t, n_modes=40)
    theta = fe3d.node_rotations_z_rad(helix, u)
    assert theta.shape == (3, helix.nodes_m.shape[0])
    assert_allclose(theta[:, -1], response.top_angle_rad, rtol=ARPACK_RTOL)
    assert np.all(theta[:, 0] == 0.0)  # clamped base
    positions = fe3d.node_positions_m(helix, u)
    assert_allclose(positions[0, -1, 1] - helix.nodes_m[-1, 1], u[0, helix.dof(-1, 1)])
    assert_allclose(fe3d.node_arc_length_m(helix)[-1], helix.wire_length_m, rtol=1e-12)
    assert_allclose(response.equivalent_wave_speed_m_s, 4 * helix.wire_length_m * response.dominant_frequency_hz)


def test_release_time_series_oscillates_at_the_dominant_mode():
    helix = model(10, 24, pitch=OPEN_PITCH)
    f_1d = fe3d.one_d_frequency_hz(radius_m=R, pitch_m=OPEN_PITCH, turns=10, youngs_modulus_pa=E, density_kg_m3=RHO, section=ROUND)
    t = np.linspace(0, 40 / f_1d, 4001)
    response = fe3d.release_response(helix, couple_n_m=1.0, t_s=t, n_modes=30)
    assert response.captured_share > MIN_CAPTURED_SHARE
    spectrum = np.abs(np.fft.rfft((response.top_angle_rad - response.top_angle_rad.mean()) * np.hanning(t.size), n=8 * t.size))
    peak = np.argmax(spectrum) / (8 * t.size * (t[1] - t[0]))
    assert abs(peak / response.dominant_frequency_hz - 1) < 1 / (40 * 8) * 2


def test_bad_inputs_are_rejected():
    with pytest.raises(ValueError, match="elements_per_turn"):
        fe3d.helix_nodes_m(radius_m=R, pitch_m=D, turns=3, elements_per_turn=2)
    helix = model(1, 8)
    with pytest.raises(ValueError, match="clamped"):
        helix.dof(0, 5)
    with pytest.raises(ValueError, match="observable"):
        fe3d.top_angle_rad(helix, np.zeros(helix.stiffness.shape[0]), observable="azimuth")
