"""Figures with matplotlib's object API on the Agg canvas: no global pyplot state, no display needed.

The helpers every workflow's figures share; the figures themselves are in `compare_figures` and
`reproduce_figures`.
"""

import io

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

#: Resolution of every figure the workflows write.
DPI = 110


def new_figure(width_in: float, height_in: float) -> Figure:
    """An empty figure on its own Agg canvas, with constrained layout."""
    figure = Figure(figsize=(width_in, height_in), dpi=DPI, layout="constrained")
    FigureCanvasAgg(figure)
    return figure


def png(figure: Figure) -> bytes:
    """The figure as PNG bytes."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png")
    return buffer.getvalue()
