"""Matplotlib figures without pyplot: the one way stairkit makes and writes a picture.

Every picture (``plan.png``, ``gait.png``, ``elevation.png``, the on-line summaries, the
regression and campaign plots) is a :class:`matplotlib.figure.Figure` on its own Agg canvas.
Nothing goes through :mod:`matplotlib.pyplot`: no global figure manager to leak figures into,
no ``matplotlib.use`` call that would switch the backend of a user's notebook or GUI session
when it imports stairkit, and figures are freed like any other object.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from stairkit.errors import ExportError

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["new_figure", "save_figure"]


def new_figure(**kwargs: Any) -> Figure:
    """A figure attached to its own Agg canvas.

    Args:
        **kwargs: Passed to :class:`matplotlib.figure.Figure` (``figsize`` [in], ``dpi``,
            ``layout``...).

    Returns:
        The figure, ready to draw on and to :func:`save_figure`.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(**kwargs)
    FigureCanvasAgg(fig)
    return fig


def save_figure(fig: Figure, path: Path | str, what: str, **kwargs: Any) -> Path:
    """Write a figure, turning a file-system failure into one clear error.

    Args:
        fig: The figure.
        path: Output file; the format follows its suffix unless ``format`` is given.
        what: What the picture is, for the error message ("plan image").
        **kwargs: Passed to :meth:`matplotlib.figure.Figure.savefig` (``dpi``,
            ``bbox_inches``...).

    Returns:
        The path written.

    Raises:
        ExportError: The file cannot be written.
    """
    try:
        fig.savefig(path, **kwargs)
    except OSError as exc:
        raise ExportError(f"{path}: cannot write {what}: {exc.strerror or exc}") from exc
    return Path(path)
