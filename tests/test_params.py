"""The parameter model: validation, derived quantities against closed forms worked by hand."""

import dataclasses
import math

import pytest

from slinky_mj.model import derived, presets
from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import CircularSection, Material, ModelOptions, RibbonSection, Slinky

# Hand-worked values are quoted to 4 significant figures.
HAND_REL = 5e-4


def test_mini_preset_matches_the_seed_dimensions():
    s = presets.preset("mini")
    assert s.mean_radius_m == pytest.approx((76.36e-3 + 70.5e-3) / 4)
    assert s.turns == 10
    assert s.axial_length_m == pytest.approx(29.3e-3)  # seed: 29.29 mm stacked height
    assert s.stacked
    # S = 10 sqrt((2 pi 36.715 mm)^2 + 2.93^2) = 2.3071 m (seed eq. 1, by hand).
    assert s.wire_length_m == pytest.approx(2.3071, rel=HAND_REL)
    # alpha = atan(2.93 / 230.69) = 0.012701 rad.
    assert s.helix_angle_rad == pytest.approx(0.012701, rel=HAND_REL)


def test_second_moments_by_hand():
    i, i2, j = derived.circle_second_moments(2e-3)
    assert i == i2 == pytest.approx(math.pi * 16e-12 / 64)
    assert j == pytest.approx(2 * i)
    i_in, i_out, j = derived.ribbon_second_moments(3e-3, 1e-3)
    assert i_in == pytest.approx(1e-3 * 27e-9 / 12)
    assert i_out == pytest.approx(3e-3 * 1e-9 / 12)
    # (b h^3 / 3)(1 - 0.63 h / b) = 1e-12 (1 - 0.21) = 0.79e-12.
    assert j == pytest.approx(0.79e-12, rel=HAND_REL)


def test_mass_is_rho_a_s():
    s = presets.preset("mini")
    assert s.mass_kg == pytest.approx(900 * math.pi * 2.93e-3**2 / 4 * s.wire_length_m)


def test_twisted_radius_and_length_seed_eqs_3_4():
    s = presets.preset("mini")
    assert s.twisted_radius_m(2) == pytest.approx(s.mean_radius_m * 10 / 12)
    assert s.twisted_length_m(2) == pytest.approx(s.axial_length_m * 1.2)


def test_rates_reduce_to_the_handbook_forms_for_round_wire():
    s = presets.preset("mini")
    d, dmean, n = 2.93e-3, 2 * s.mean_radius_m, s.turns
    e, g = s.material.young_pa, s.material.shear_pa
    # Handbook forms use the wire length pi D N, i.e. zero helix angle.
    cos_alpha = math.cos(s.helix_angle_rad)
    assert s.torsion_rate_n_m_per_rad / cos_alpha == pytest.approx(e * d**4 / (64 * dmean * n), rel=1e-9)
    assert s.axial_rate_n_per_m / cos_alpha == pytest.approx(g * d**4 / (8 * dmean**3 * n), rel=1e-9)


def test_wave_speed_for_round_wire_is_d_over_4r_sqrt_e_over_rho():
    s = presets.preset("mini")
    assert s.wire_wave_speed_m_s == pytest.approx(2.93e-3 / (4 * s.mean_radius_m) * math.sqrt(1.2e9 / 900))


def test_material_from_poisson():
    m = Material.from_poisson(name="x", young_pa=2.6e9, poisson=0.3, density_kg_m3=1000)
    assert m.shear_pa == pytest.approx(1e9)
    assert m.poisson == pytest.approx(0.3)


@pytest.mark.parametrize("make, match", [
    (lambda: CircularSection(wire_diameter_m=0.0), "wire diameter"),
    (lambda: CircularSection(wire_diameter_m=-1e-3), "wire diameter"),
    (lambda: RibbonSection(radial_width_m=2e-3, axial_thickness_m=float("nan")), "ribbon thickness"),
    (lambda: Material(name="x", young_pa=1e9, shear_pa=0.2e9, density_kg_m3=900), "Poisson"),
    (lambda: Material.from_poisson(name="x", young_pa=1e9, poisson=0.5, density_kg_m3=900), "Poisson"),
    (lambda: Material.from_poisson(name="x", young_pa=1e9, poisson=-0.1, density_kg_m3=900), "Poisson"),
    (lambda: Slinky.from_diameters(name="x", outer_diameter_m=70e-3, inner_diameter_m=70e-3, turns=3,
                                   section=CircularSection(wire_diameter_m=1e-3), material=presets.material("pp")),
     "inner diameter"),
    (lambda: dataclasses.replace(presets.preset("mini"), section=CircularSection(wire_diameter_m=40e-3)),
     "radial width"),
    (lambda: dataclasses.replace(presets.preset("mini"), pitch_m=1e-3), "pitch"),
    (lambda: dataclasses.replace(presets.preset("mini"), turns=0), "turns"),
    (lambda: ModelOptions(segments_per_turn=5), "segments per turn"),
    (lambda: ModelOptions(friction=-0.1), "friction"),
    (lambda: ModelOptions(backend="nope"), "backend"),
    (lambda: presets.preset("nope"), "unknown preset"),
    (lambda: presets.material("nope"), "unknown material"),
])
def test_bad_input_raises_a_fixable_message(make, match):
    with pytest.raises(SlinkyInputError, match=match):
        make()


def test_every_preset_states_a_material_from_the_table():
    for name in presets.PRESETS:
        assert presets.preset(name).material in presets.MATERIALS.values()
