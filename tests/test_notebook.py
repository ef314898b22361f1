"""examples/tutorial.ipynb runs from top to bottom at its default (small) parameters.

It is executed as a user runs it: in a fresh Jupyter kernel (ipykernel's python3), in a temporary
working folder (every file the notebook writes lands there, none in the repository), with headless EGL
rendering. The cells tagged `video` and `comparison` must show what they promise: an inline video and a
plotted figure.
"""

import os
import pathlib

import nbclient
import nbformat

NOTEBOOK = pathlib.Path(__file__).resolve().parents[1] / "examples" / "tutorial.ipynb"
CELL_TIMEOUT_S = 120
"""Per cell. The longest at the defaults, the comparison (its imports and six continuum models), took 8 s on
two cores; a shared machine can be several times slower, and a cell that hangs must still fail."""


def _outputs(nb, tag: str) -> list:
    cells = [cell for cell in nb.cells if tag in cell.get("metadata", {}).get("tags", [])]
    assert len(cells) == 1, f"the notebook needs exactly one cell tagged {tag!r} (found {len(cells)})"
    return cells[0].outputs


def test_tutorial_runs_and_shows_the_video_and_the_comparison(tmp_path):
    assert NOTEBOOK.is_file(), f"{NOTEBOOK} is missing"
    nb = nbformat.read(NOTEBOOK, as_version=4)
    assert all(not cell.get("outputs") for cell in nb.cells if cell.cell_type == "code"), \
        "the notebook is stored with outputs; clear them before committing"

    client = nbclient.NotebookClient(nb, timeout=CELL_TIMEOUT_S, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    # The cache of prepared springs goes where conftest points XDG_CACHE_HOME, inherited here.
    client.execute(env={**os.environ, "MUJOCO_GL": "egl"})

    errors = [out for cell in nb.cells for out in cell.get("outputs", []) if out.output_type == "error"]
    assert not errors, errors
    video_html = [out.data["text/html"] for out in _outputs(nb, "video") if "text/html" in out.get("data", {})]
    assert any("<video" in html for html in video_html), "the video cell showed no inline video"
    assert any("image/png" in out.get("data", {}) for out in _outputs(nb, "comparison")), \
        "the comparison cell plotted no figure"
    assert (tmp_path / "tutorial_out" / "run" / "run.h5").is_file(), "the run was not written in the working folder"
