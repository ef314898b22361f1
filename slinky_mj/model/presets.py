"""Named materials and slinkies, with where their numbers come from."""

from slinky_mj.errors import SlinkyInputError
from slinky_mj.model.params import CircularSection, Material, RibbonSection, Slinky

# Handbook values (PHYSICS §6): mid-range of the quoted spans. Check them against your own wire.
#
# Loss factor eta (tan delta) near room temperature and 1-100 Hz, from the loss-coefficient charts of
# M. F. Ashby, Materials Selection in Mechanical Design (4th ed., 2011, ch. 4): carbon and spring steels
# 1e-4 to 1e-3 (3e-4 here), polypropylene and other semicrystalline or glassy thermoplastics 1e-2 to 1e-1;
# dynamic mechanical data for PP copolymer above its glass transition (about 0 degC) give tan delta 0.05-0.1
# at 1 Hz, 23 degC (0.05 here), and for styrene-butadiene block copolymers (K-Resin) about 0.02-0.05 at room
# temperature (0.03 here).
#
# Coefficient of restitution: normal impacts of spheres at 0.3-3 m/s, W. Goldsmith, Impact (1960, ch. 7):
# hardened steel on steel 0.8-0.95 (0.8 here: the ribbon's edge meets the next coil, not a sphere); polymer
# spheres (PP, PS, nylon) on a plate of the same 0.5-0.8 (0.6 here). No source gives e for two wires of a
# slinky meeting along a line; the seed gives none. `calibrate --example seed-joint --restitutions ...`
# fits it to the seed's 1080 degree record instead.
MATERIALS = {
    # Spring steel / 65Mn: E 200-210 GPa, G 79-81 GPa, nu 0.28-0.30, rho 7850 kg/m^3.
    "steel": Material(name="steel", young_pa=205e9, shear_pa=80e9, density_kg_m3=7850.0, loss_factor=3e-4,
                      restitution=0.8),
    # PP copolymer: E 1.0-1.5 GPa, nu ~0.4, rho ~900 kg/m^3; G from nu = 0.4.
    "pp": Material.from_poisson(name="pp", young_pa=1.2e9, poisson=0.4, density_kg_m3=900.0, loss_factor=0.05,
                                restitution=0.6),
    # Styrene-butadiene copolymer (K-Resin), the plastic Slinky: E ~1.8 GPa, G ~0.65 GPa, rho ~1010 kg/m^3.
    "sbc": Material(name="sbc", young_pa=1.8e9, shear_pa=0.65e9, density_kg_m3=1010.0, loss_factor=0.03,
                    restitution=0.6),
}
HANDBOOK_RANGES = {
    "steel": {"young_pa": (200e9, 210e9), "loss_factor": (1e-4, 1e-3), "restitution": (0.8, 0.95)},
    "pp": {"young_pa": (1.0e9, 1.5e9), "loss_factor": (0.05, 0.1), "friction": (0.2, 0.4), "restitution": (0.5, 0.8)},
}
"""Each material's handbook span of every parameter a calibration fits (the sources above; the coil friction of PP
on PP dry: `calibrate_joint.FRICTIONS`). A parameter without a span has none stated here (steel on steel's coil
friction), and a fit's value of it is reported, not judged. `reproduce` judges a joint fit's best set by these."""
MATERIAL_ALIASES = {"65mn": "steel", "spring-steel": "steel", "pp-copolymer": "pp", "k-resin": "sbc",
                    "styrene-butadiene": "sbc"}


def material(name: str) -> Material:
    key = MATERIAL_ALIASES.get(name.lower(), name.lower())
    if key not in MATERIALS:
        names = ", ".join(sorted(MATERIALS) + sorted(MATERIAL_ALIASES))
        raise SlinkyInputError(f"unknown material {name!r}; choose one of: {names}")
    return MATERIALS[key]


def _mini() -> Slinky:
    # The seed's slinky (§2.1): OD 76.36 mm, ID 70.5 mm, stacked height 29.29 mm, wire 2.93 mm,
    # so N0 = 29.29 / 2.93 = 10 stacked turns (PHYSICS §1). The seed does not state its material and names
    # PP copolymer and 65Mn; PP is the default here, `--material steel` gives the other.
    return Slinky.from_diameters(name="mini", outer_diameter_m=76.36e-3, inner_diameter_m=70.5e-3, turns=10,
                                 section=CircularSection(wire_diameter_m=2.93e-3), material=MATERIALS["pp"])


def _metal() -> Slinky:
    # Classic metal Slinky: a flat steel ribbon. Commonly quoted figures (toy packaging and the falling-
    # slinky literature, e.g. Cross & Wheatland, Am. J. Phys. 80, 1051 (2012)): about 80 turns, OD ~70 mm,
    # stacked height ~53 mm, mass ~0.22 kg. Ribbon 2.6 mm x 0.66 mm is chosen so that the stacked height
    # (80 x 0.66 = 53 mm) and rho A S (0.23 kg) match those figures. Measure your own before relying on it.
    return Slinky(name="metal", mean_radius_m=33.5e-3, turns=80,
                  section=RibbonSection(radial_width_m=2.6e-3, axial_thickness_m=0.66e-3),
                  material=MATERIALS["steel"])


def _plastic() -> Slinky:
    # Plastic (K-Resin) Slinky: 39 turns, OD ~75 mm, ribbon ~5 mm x 1.4 mm, stacked height ~55 mm, mass
    # ~60 g. Approximate figures for the common rainbow toy; again, measure your own.
    return Slinky(name="plastic", mean_radius_m=35.0e-3, turns=39,
                  section=RibbonSection(radial_width_m=5.0e-3, axial_thickness_m=1.4e-3),
                  material=MATERIALS["sbc"])


PRESETS = {"mini": _mini, "metal": _metal, "plastic": _plastic}


def preset(name: str) -> Slinky:
    if name not in PRESETS:
        raise SlinkyInputError(f"unknown preset {name!r}; choose one of: {', '.join(PRESETS)}")
    return PRESETS[name]()
