"""The pictures of README.md's Gallery, regenerated from the demo: dance stills, kymograph, top angle, replay.

    python examples/gallery.py                      # runs `slinky-mj demo --out renders/demo` first if needed
    python examples/gallery.py --demo renders/demo  # from an existing demo folder
    python examples/gallery.py --stairs renders/stairs/walk   # also the stairs strip, from a stairs run

Writes a few compressed PNGs into renders/gallery/ (kept in git, unlike the rest of renders/), the pictures
of README.md's "Gallery" and "Walking down stairs":

* dance_side.png: the side camera at six moments of the first second after release, in one strip;
* kymograph.png: theta(x, t) of the simulation and of each continuum model (compare's figure);
* top_angle.png: the top's angle, simulation against every model (compare's figure);
* replay.png: the 3D replay of report.html at `REPLAY_TIME_S`, a headless Chromium's screenshot of its
  canvas (skipped, with a note, where no Chromium is installed);
* stairs_walk.png (with --stairs): the side camera at moments of a walk down the stairs, and
  stairs_<name>.png for every regime map `<name>.png` (from `slinky-mj sweep --regime-map`) in the stairs
  run's parent folder.

About half a minute on 2 shared cores from an existing demo folder (six rendered stills, a page screenshot);
the demo it runs when the folder is missing takes about 3.5 minutes more (BENCHMARKS.md, "The main job's targets on 0.4.0").
"""

import argparse
import io
import os
import pathlib
import subprocess
import sys

import numpy as np
from PIL import Image

ROOT = pathlib.Path(__file__).resolve().parent.parent
STILL_TIMES_S = (0.0, 0.1, 0.2, 0.35, 0.6, 1.0)
"""Moments after release: the front leaving the top, reaching the base, the first swing, and later."""
STAIRS_TIMES_S = (-0.6, 0.0, 0.25, 0.5, 0.8, 1.1)
"""Moments of the walk: the hand tipping the top coils over, the release, and the steps after."""
STILL_SIZE = (480, 360)
"""Pixels of each still: small enough that six fit a README column."""
MAX_WIDTH = 1400
"""Figures wider than this are scaled down (README columns are about 900 px; this keeps labels legible)."""
REPLAY_TIME_S = 0.2
"""The replay's still: the first swing, when the front has reached the base and the coils are spread."""
REPLAY_READY_MS = 60_000
PALETTE_COLOURS = 128
"""PNGs are quantised to this many colours: a figure or a rendered still keeps its look at a third the size."""


def compressed_png(image: Image.Image, path: pathlib.Path) -> None:
    if image.width > MAX_WIDTH:
        image = image.resize((MAX_WIDTH, round(image.height * MAX_WIDTH / image.width)), Image.LANCZOS)
    image = image.convert("RGB").quantize(colors=PALETTE_COLOURS, method=Image.Quantize.MEDIANCUT)
    buffer = io.BytesIO()
    image.save(buffer, format="PNG", optimize=True)
    tmp = path.with_suffix(".png.partial")
    tmp.write_bytes(buffer.getvalue())
    os.replace(tmp, path)
    print(f"{path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}: {len(buffer.getvalue()) / 1024:.0f} KiB")


def side_strip(run_dir: pathlib.Path, times_s=STILL_TIMES_S) -> Image.Image:
    from slinky_mj.sim import recording
    from slinky_mj.viz import render

    run = recording.Run(run_dir)
    start, end = float(run["time_s"][0]), float(run["time_s"][-1])
    times = [t for t in times_s if start <= t <= end]
    frames = render.render_frames(run, views="side", width=STILL_SIZE[0], height=STILL_SIZE[1], times_s=times)
    return Image.fromarray(np.concatenate(list(frames), axis=1))


def replay_still(page_path: pathlib.Path, time_s: float = REPLAY_TIME_S) -> Image.Image:
    """The replay canvas of a report.html at the recorded frame nearest `time_s` (s after release)."""
    from slinky_mj.viz import browser

    with browser.open_page(page_path) as (page, _):
        page.wait_for_selector("#replay-canvas[data-state=ready]", timeout=REPLAY_READY_MS)
        times = np.array(page.evaluate("JSON.parse(document.getElementById('replay-data').textContent).time_s"))
        page.fill("#replay-slider", str(int(np.argmin(np.abs(times - time_s)))))
        page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        return Image.open(io.BytesIO(page.locator("#replay-canvas").screenshot()))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--demo", type=pathlib.Path, default=ROOT / "renders" / "demo",
                        help="a `slinky-mj demo --out` folder (made if missing)")
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "renders" / "gallery")
    parser.add_argument("--stairs", type=pathlib.Path,
                        help="a `slinky-mj simulate --protocol stairs --out` folder: also draw stairs_walk.png")
    args = parser.parse_args(argv)
    demo = args.demo
    if not (demo / "report" / "kymograph.png").exists():
        subprocess.run([sys.executable, "-m", "slinky_mj.cli", "demo", "--out", str(demo)], check=True)
    args.out.mkdir(parents=True, exist_ok=True)
    compressed_png(side_strip(demo / "run"), args.out / "dance_side.png")
    for name in ("kymograph", "top_angle"):
        compressed_png(Image.open(demo / "report" / f"{name}.png"), args.out / f"{name}.png")
    from slinky_mj.viz import browser

    if browser.executable() is None:
        print("replay.png: skipped, no Chromium (Debian: apt-get install -y chromium)")
    else:
        compressed_png(replay_still(demo / "report" / "report.html"), args.out / "replay.png")
    if args.stairs:
        compressed_png(side_strip(args.stairs, STAIRS_TIMES_S), args.out / "stairs_walk.png")
        for regime_map in sorted(args.stairs.parent.glob("*_map.png")):
            compressed_png(Image.open(regime_map), args.out / f"stairs_{regime_map.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
