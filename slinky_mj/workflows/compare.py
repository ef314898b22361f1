"""`slinky-mj compare`: a twist-and-release run against the continuum models, as metrics.json, figures,
report.md and report.html (the same report as one page, with a 3D replay of the run).

The analysis is :mod:`slinky_mj.analysis.comparison` (what is measured, and how each model is judged) and
:mod:`slinky_mj.analysis.against_seed` (the seed's numbers beside the run's, the table the report opens with),
the figures :mod:`slinky_mj.viz.compare_figures`, the text :mod:`slinky_mj.workflows.compare_markdown`,
the page :mod:`slinky_mj.workflows.html_report` (from that text) and :mod:`slinky_mj.viz.replay`; this module runs them and writes the files.
"""

from __future__ import annotations

import dataclasses
import json
import pathlib

from slinky_mj import atomic, runfile
from slinky_mj.analysis import against_seed
from slinky_mj.analysis.comparison import analyse, predictability_entry
from slinky_mj.errors import SlinkyInputError
from slinky_mj.viz.compare_figures import FIGURES
from slinky_mj.viz import replay
from slinky_mj.viz.figures import png
from slinky_mj.workflows import html_report
from slinky_mj.workflows.compare_markdown import render_markdown

METRICS_FILE = "metrics.json"
REPORT_FILE = "report.md"
HTML_FILE = "report.html"
#: Figure name -> its file in the output folder.
FIGURE_FILES = {name: f"{name}.png" for name in FIGURES}


@dataclasses.dataclass(frozen=True)
class Report:
    """A comparison computed and not yet written: `metrics` (what metrics.json holds) and `files`, each
    file's name in the output folder and its bytes. Plain data, so a process pool can hand it back."""

    metrics: dict
    files: dict


def compare(run_dir, out_dir, *, integrator_damping: bool = True, ensemble_dir=None, video=None) -> dict:
    """Compare the run in ``run_dir`` with the continuum models; write the report into ``out_dir``.

    Everything is computed and every figure rendered before the first file is written (`report`); each
    file is then written to a temporary name and renamed (`write`), so a reader never sees a half-written
    file and a failed comparison leaves ``out_dir`` as it was.

    Args:
        run_dir: the ``--out`` folder of ``slinky-mj simulate --protocol twist``.
        out_dir: folder for metrics.json, report.md, report.html and the PNG figures (created if needed).
        integrator_damping: see :func:`analyse`.
        ensemble_dir: the --out of `slinky-mj ensemble` for the same experiment: quantities past its
            horizon are reported as its distribution (`slinky_mj.analysis.predict`).
        video: a video of the run (`slinky-mj render`) for report.html to link by relative path, or None.
            Only its path is used: the video may be written before or after the report.

    Returns:
        the metrics dict, as written to metrics.json.

    Raises:
        SlinkyInputError: missing or corrupt run, a run of another protocol, too few released frames, or an
            output folder that cannot be created.
    """
    computed = report(run_dir, out_dir, integrator_damping=integrator_damping, ensemble_dir=ensemble_dir,
                      video=video)
    write(computed, out_dir)
    return computed.metrics


def report(run_dir, out_dir, *, integrator_damping: bool = True, ensemble_dir=None, video=None) -> Report:
    """The comparison of `compare`, computed in memory; nothing is written. `out_dir` is where it will be
    written (the page links the video relative to it)."""
    out = pathlib.Path(out_dir)
    if out.exists() and not out.is_dir():
        raise SlinkyInputError(f"cannot create output folder {str(out)!r}: a file is in the way; choose another --out")
    run = runfile.Run(run_dir)
    comparison = analyse(run, integrator_damping=integrator_damping)
    comparison.metrics["predictability"] = predictability_entry(run, ensemble_dir)
    comparison.metrics["against_seed"] = against_seed.table(comparison.metrics)
    figures = {key: png(draw(comparison)) for key, draw in FIGURES.items()}
    markdown = render_markdown(comparison.metrics, FIGURE_FILES)
    page = html_report.render_html(
        markdown, figures={FIGURE_FILES[key]: data for key, data in figures.items()},
        video_src=None if video is None else html_report.relative_link(video, page_dir=out),
        video_caption="The run from the side camera", replay_html=replay.html(replay.pack(replay.from_run(run))),
        lead_sections=1)
    metrics_text = json.dumps(comparison.metrics, indent=2, sort_keys=False) + "\n"
    files = {FIGURE_FILES[key]: data for key, data in figures.items()}
    files.update({METRICS_FILE: metrics_text.encode(), REPORT_FILE: markdown.encode(), HTML_FILE: page.encode()})
    return Report(metrics=comparison.metrics, files=files)


def write(computed: Report, out_dir) -> None:
    """Writes a computed comparison into `out_dir` (created if needed), each file whole or not at all."""
    out = pathlib.Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SlinkyInputError(f"cannot create output folder {str(out)!r}: {exc.strerror}; choose another --out") \
            from exc
    for name, data in computed.files.items():
        atomic.write_bytes(out / name, data)
