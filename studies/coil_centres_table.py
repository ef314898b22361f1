"""VALIDATION.md's "Axial symmetry" table: coil centres and wavelength ratios of ensembles' members, from run.h5.

    python studies/coil_centres_table.py ENSEMBLE_OUT [ENSEMBLE_OUT ...]

For each `slinky-mj ensemble` output folder: the members' mean, standard deviation and range of the coil
centres' rms and 95th-percentile offset from the axis over R, the free part's largest axial extent over its
length at release (`extract.axisymmetry`), and the top-to-bottom wavelength ratio from every point's
rotation about its own coil centre and, as before, about the fixed axis (`measures.checked_wavelength_ratio`
over the motion before the stop). Members recorded before summary.json carried `axisymmetry` are measured
the same way. Prints Markdown.

It reads recorded runs and simulates nothing: about a second or two a member on 2 shared cores, so under a
minute for the table's three ensembles (32 members). The ensembles themselves are `slinky-mj ensemble` runs.
"""

import argparse
import pathlib
import sys

import numpy as np

from slinky_mj.analysis import extract, measures
from slinky_mj.errors import SlinkyInputError
from slinky_mj.sim import recording

COLUMNS = ("offset rms / R", "offset p95 / R", "largest extent / release length", "wavelength ratio, about centres",
           "wavelength ratio, about the axis")


def member_row(run_dir: pathlib.Path) -> list:
    run = recording.Run(run_dir)
    geometry = extract.run_geometry(run)
    axi = extract.axisymmetry(run, geometry=geometry)
    top = extract.top_angle(run)
    stop = measures.stopping_time_for_s(top.time_s, top.angle_rad, twist_rad=geometry.twist_rad,
                                        wave_speed_wire_m_s=geometry.wire_wave_speed_m_s,
                                        wire_length_m=geometry.wire_length_m)
    moving = measures.motion_window(top.time_s, stop)
    ratios = []
    for points in ("wire_about_centres", "wire"):
        profile = extract.rotation_profile(run, points=points, geometry=geometry)
        ratio, _ = measures.checked_wavelength_ratio(profile.theta_rad[moving], profile.axial_coordinate_m)
        ratios.append(np.nan if ratio is None else ratio)
    return [axi["centre_offset_rms_over_r"], axi["centre_offset_p95_over_r"], axi["lift_max_over_release_length"],
            *ratios]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("ensembles", nargs="+", type=pathlib.Path)
    args = parser.parse_args(argv)
    print("| ensemble | members | " + " | ".join(COLUMNS) + " |")
    print("| --- | --- |" + " --- |" * len(COLUMNS))
    for folder in args.ensembles:
        members = sorted(p for p in (folder / "members").glob("*") if (p / recording.RUN_FILE).exists())
        if not members:
            print(f"error: {folder} has no members/*/run.h5; give an `slinky-mj ensemble` output folder", file=sys.stderr)
            return 2
        try:
            rows = np.array([member_row(m) for m in members], dtype=float)
        except SlinkyInputError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        cells = []
        for col in rows.T:
            ok = col[np.isfinite(col)]
            cells.append("-" if ok.size == 0 else
                         f"{ok.mean():.3g} +- {ok.std(ddof=1) if ok.size > 1 else 0.0:.2g} ({ok.min():.3g}-{ok.max():.3g})")
        print(f"| {folder.name} | {len(members)} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
